"""Closed-loop pipeline following: autopilot (MAVLink) <- navigator <- perception <- frames.

``python -m onboard fly --sim`` runs :class:`ClosedLoop`: it starts the simulated autopilot
(:mod:`onboard.sim.autopilot`, its own process, real MAVLink over UDP on 127.0.0.1), takes
off, and then runs two threads:

- the **control loop** (the thread that called :meth:`ClosedLoop.run`), at ``control_hz``:
  services the MAVLink link (which sends the companion HEARTBEAT at 1 Hz, so the heartbeat
  dies with the loop), feeds new detections to the :class:`~onboard.navigation.navigator.Navigator`,
  steps it and sends its command (GUIDED velocity + yaw, or a LOITER mode change);
- the **perception worker**: renders a frame from the vehicle's latest reported pose (the
  simulated autopilot reports its true state) and runs the detector on it, as fast as
  ``fps`` allows. Injected blackouts replace the depth image with zeros (no readings).

It ends when the vehicle has loitered ``end_hold`` s at the end of the pipeline (completed;
``end_hold=inf`` holds there until stopped), after ``max_duration`` s, when
:meth:`ClosedLoop.request_stop` is called (SIGINT/SIGTERM in ``fly``), or when the vehicle has
landed after a ground-station RTL; it writes the report JSON, a per-frame CSV and a PNG plot.

With ``FlightConfig.ground`` (``fly --gcs HOST:PORT``) a :class:`~onboard.link.LinkSender`
streams every perception frame to the ground station -- images, the pipeline detection, the
MAVLink telemetry and the navigator state (:mod:`onboard.agent`) -- submitted from the
perception worker (``submit`` never blocks, the link queues are bounded), and the ground's
commands (loiter / resume / rtl / set_offset) are applied by the control loop between two
navigator steps and acknowledged with their outcome (:class:`onboard.agent.CommandBridge`).
The same loop flies a real autopilot or ArduPilot SITL with ``connection`` and a real
``source`` (frames then come from the sensor and the pose from telemetry).
"""

from __future__ import annotations

import csv
import json
import logging
import math
import queue
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from onboard.agent import (
    CommandBridge,
    GroundControl,
    GroundLinkOptions,
    LocalOrigin,
    link_pending,
    max_cross_follow,
    navigator_snapshot,
    open_ground_link,
    telemetry_snapshot,
)
from onboard.autopilot.client import AutopilotClient, AutopilotError
from onboard.camera import CameraModel
from onboard.geometry import Pose, rotation_rpy
from onboard.navigation.course import offset_course
from onboard.navigation.navigator import LoiterReason, NavCommand, Navigator, NavigatorConfig, NavState, VehicleState
from onboard.navigation.report import corner_tads, course_errors, draw_course_plot, write_follow_plot
from onboard.navigation.state_eval import FrameState, frame_state, score_frames, score_to_dict
from onboard.perception.types import PipelineDetection
from onboard.process import die_with_parent
from onboard.sources.base import Frame

__all__ = ["ClosedLoop", "FlightConfig", "RIG_3SEG_ROUTE", "camera_pose", "make_feed"]

log = logging.getLogger(__name__)

#: The rig-3seg route (north, east), m: headings 0, 30, -30 deg, lengths 1.2, 1.0, 1.2 m (as onboard.sim).
RIG_3SEG_ROUTE = np.array([[0.0, 0.0], [1.2, 0.0], [1.2 + math.cos(math.radians(30)), 0.5],
                           [1.2 + math.cos(math.radians(30)) + 1.2 * math.cos(math.radians(30)), 0.5 - 0.6]])


def camera_pose(position: np.ndarray, roll: float, pitch: float, yaw: float, camera: CameraModel) -> Pose:
    """Depth camera pose in the world (NED) from the vehicle's NED position and attitude (rad)."""
    Rwb = rotation_rpy(roll, pitch, yaw)
    c2b = camera.camera_to_body
    return Pose.from_matrix(Rwb @ c2b.R, Rwb @ c2b.t + np.asarray(position, dtype=np.float64))


class _TruthFeedAdapter:
    def __init__(self, route: np.ndarray, height: float, camera: CameraModel, min_visible_length: float) -> None:
        from onboard.navigation.truth import TruthFeed

        self.route = np.asarray(route, dtype=np.float64)
        self.camera = camera
        self.min_visible_length = min_visible_length
        self._feed = TruthFeed(self.route, height, camera, min_visible_length)

    def render(self, vehicle: VehicleState, index: int) -> Frame:
        assert vehicle.position is not None
        return self._feed.render(camera_pose(vehicle.position, vehicle.roll, vehicle.pitch, vehicle.yaw, self.camera),
                                 vehicle.t, index)


class _SimFeed:
    """The ray-casting simulator (onboard.sim) rendering a scenario from the vehicle state."""

    def __init__(self, scenario: str, seed: int, resolution: float, noise: bool = True) -> None:
        from onboard.sim.scenarios import get_scenario
        from onboard.sim.source import Simulator

        sc = get_scenario(scenario, seed)
        self.sim = Simulator(sc, seed=seed, resolution=resolution, noise=noise)
        self.camera = self.sim.camera
        self.mission = self.sim.mission
        if not sc.scene.pipelines:
            raise ValueError(f"scenario {scenario}: no pipeline to follow")
        self.route = np.asarray(sc.scene.pipelines[0].route, dtype=np.float64)
        self.min_visible_length = float(self.mission.min_visible_length)
        self.cross_follow = float(sc.trajectory.offset)
        self.altitude = float(sc.trajectory.altitude)
        #: third-party objects (kind, north, east) -- the truth the report scores holds against
        self.intruders = [(o.kind, float(o.x), float(o.y)) for o in sc.scene.objects if o.third_party]

    def render(self, vehicle: VehicleState, index: int) -> Frame:
        from onboard.sim.trajectory import VehicleState as SimState

        assert vehicle.position is not None
        st = SimState(vehicle.t, np.asarray(vehicle.position, dtype=np.float64), vehicle.roll, vehicle.pitch,
                      vehicle.yaw)
        return self.sim.render_vehicle(st, index)


def make_feed(render: str, scenario: str, seed: int = 0, resolution: float = 0.5) -> Any:
    """``"sim"``: the ray-caster on a named scenario; ``"truth"``: flat ground + the rig-3seg route."""
    if render == "sim":
        return _SimFeed(scenario, seed, resolution)
    if render == "truth":
        from onboard.camera import DepthIntrinsics, Intrinsics

        d = DepthIntrinsics(640, 480, 570.3, 570.3, 319.5, 239.5, 1000.0, 0.5, 4.0)
        if resolution != 1.0:
            s = d.scaled(resolution)
            d = DepthIntrinsics(s.width, s.height, s.fx, s.fy, s.cx, s.cy, 1000.0, 0.5, 4.0)
        cam = CameraModel(depth=d, rgb=Intrinsics(640, 480, 525.0, 525.0, 319.5, 239.5))
        return _TruthFeedAdapter(RIG_3SEG_ROUTE, 0.05, cam, 0.3)
    raise ValueError(f"unknown renderer {render!r} (use sim or truth)")


@dataclass
class FlightConfig:
    """Everything a closed-loop flight needs; lengths m, times s, speeds m/s."""

    scenario: str = "rig-3seg"
    render: str = "sim"  # "sim" (ray-caster) or "truth" (flat ground, route geometry)
    perception: str = "detector"  # "detector" (onboard.perception) or "truth" (route geometry)
    resolution: float = 0.5  # image scale of the simulated camera
    seed: int = 0
    fps: float = 15.0  # perception rate cap
    control_hz: float = 20.0
    altitude: float | None = None  # default: the scenario's
    cross_follow: float | None = None  # default: the scenario's trajectory offset
    speed: float = 0.10
    rate_of_turn: float = 0.5
    frame: str = "world"
    start_along: float = 0.15  # start this far along the first course leg
    blackouts: list[tuple[float, float]] = field(default_factory=list)  # (start after take-off, duration)
    threats: list[tuple[float, float]] = field(default_factory=list)  # GCS loiter requests (start, duration)
    max_duration: float = 150.0
    end_hold: float = 2.0
    wind: float = 0.0  # steady wind, m/s (from wind_from deg)
    wind_from: float = 270.0  # deg; 270 = from the west, a crosswind on the first (north) leg
    gust: float = 0.0  # Dryden turbulence sigma_u, m/s
    latency: float = 0.0  # camera latency, capture -> navigator, s (processing included when longer)
    response_tau: float = 0.0  # first-order lag of the autopilot's velocity response, s
    frame_drop: float = 0.0  # probability that a frame is lost
    latency_compensation: bool = True  # navigator gets the capture-time vehicle state (else the delivery-time one)
    dynamics: str = "kinematic"  # simulated autopilot's plant: "kinematic" point mass or "jsbsim" (F450)
    connection: str | None = None  # an external autopilot instead of the simulated one
    signing_key: str | None = None
    sim_log: str | None = None  # where the simulated autopilot's output goes
    comp_timeout: float = 3.0
    ground: GroundLinkOptions | None = None  # stream to a ground station and obey its commands


@dataclass
class _FrameResult:
    t: float
    index: int
    vehicle: VehicleState
    detection: PipelineDetection
    sensor_ok: bool
    visible: bool | None
    render_ms: float
    blackout: bool
    truth: dict[str, Any] | None = None
    ready_t: float = 0.0  # delivery time to the navigator (capture + latency)


def _free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _in_windows(t: float, windows: list[tuple[float, float]]) -> bool:
    return any(s <= t < s + d for s, d in windows)


class ClosedLoop:
    """One closed-loop flight (see the module docstring). ``run()`` returns the report dict."""

    def __init__(self, config: FlightConfig, feed: Any | None = None,
                 detector: Callable[[Frame], PipelineDetection] | None = None,
                 frames: Iterator[Frame] | None = None, camera: CameraModel | None = None) -> None:
        self.cfg = config
        self.feed = feed
        self.frames = frames
        if feed is None and frames is None:
            self.feed = make_feed(config.render, config.scenario, config.seed, config.resolution)
        self.camera: CameraModel = camera or self.feed.camera  # type: ignore[union-attr]
        self.route = None if self.feed is None else np.asarray(self.feed.route, dtype=np.float64)
        R = config.cross_follow if config.cross_follow is not None else getattr(self.feed, "cross_follow", 0.20)
        self.altitude = config.altitude if config.altitude is not None else getattr(self.feed, "altitude", 1.0)
        self.nav_config = NavigatorConfig(frame=config.frame, speed=config.speed, cross_follow=R,
                                          rate_of_turn=config.rate_of_turn, altitude=self.altitude)
        self.navigator = Navigator(self.nav_config, self.camera)
        if detector is not None:
            self.detect = detector
        elif config.perception == "truth":
            from onboard.navigation.truth import TruthPerception

            assert self.route is not None
            self.detect = TruthPerception(self.route, 0.05, self.camera).detect
        else:
            from onboard.perception.detector import PipelineDetector

            mission = getattr(self.feed, "mission", None)
            self.detect = PipelineDetector(self.camera, mission).detect
        self.results: queue.Queue[_FrameResult] = queue.Queue()
        self.state_lock = threading.Lock()
        self.latest: VehicleState | None = None
        self.stop = threading.Event()
        self.t0 = 0.0
        self.flight_t0: float | None = None
        self.proc: subprocess.Popen[bytes] | None = None
        self._sim_out: Any = None
        self.client: AutopilotClient | None = None
        self.rows: list[dict[str, Any]] = []
        self.state_rows: list[FrameState] = []  # vision state estimate vs truth, per frame (Tables 7-5..7-7)
        self.dropped_frames = 0
        self._pending: list[_FrameResult] = []  # perception results waiting out the camera latency
        self.track: list[tuple[float, float, float, str, str]] = []  # t, n, e, nav state, mode
        self.mode_changes: list[dict[str, Any]] = []
        self.worker_error: str | None = None
        self.offset = np.zeros(3)  # scene NED = autopilot local NED + offset (external autopilots)
        self.stop_requested = threading.Event()
        self.phase = "starting"  # starting, taking off, flying, finished
        self.ended: str | None = None  # completed, rtl, stopped, max duration, error
        # ground station link (FlightConfig.ground)
        self.link: Any = None
        self.bridge = CommandBridge()
        self.ground: GroundControl | None = None
        self.origin = LocalOrigin()
        self._snapshot: tuple[dict[str, Any], dict[str, Any]] = ({}, {})
        self.link_pending_max = 0
        self.link_stats: dict[str, Any] = {}
        self.offset_changes: list[dict[str, Any]] = []
        self._threat_window = False

    def request_stop(self) -> None:
        """End the flight at the next control cycle (thread- and signal-safe); the report says ``stopped``."""
        self.stop_requested.set()

    # ------------------------------------------------------------- autopilot
    def _start_autopilot(self) -> str:
        if self.cfg.connection:
            return self.cfg.connection
        ds = self._desired_start()
        assert ds is not None
        port = _free_udp_port()
        start, yaw = ds[0], math.degrees(ds[1])
        cmd = [sys.executable, "-m", "onboard.sim.autopilot", "--listen", f"udpin:127.0.0.1:{port}",
               "--start", f"{start[0]:.4f},{start[1]:.4f}", "--yaw", f"{yaw:.3f}", "--wind-speed", str(self.cfg.wind),
               "--wind-from", str(self.cfg.wind_from), "--gust", str(self.cfg.gust),
               "--gust-altitude", str(self.altitude), "--response-tau", str(self.cfg.response_tau),
               "--dynamics", self.cfg.dynamics,
               "--seed", str(self.cfg.seed), "--comp-timeout", str(self.cfg.comp_timeout),
               "--duration", str(self.cfg.max_duration + 120)]
        if self.cfg.signing_key:
            cmd += ["--signing-key", self.cfg.signing_key]
        self._sim_out = open(self.cfg.sim_log, "wb") if self.cfg.sim_log else None  # noqa: SIM115
        self.proc = subprocess.Popen(cmd, stdout=self._sim_out or subprocess.DEVNULL, stderr=subprocess.STDOUT,  # noqa: S603
                                     stdin=subprocess.DEVNULL, preexec_fn=die_with_parent())
        log.info("simulated autopilot pid %d on udp 127.0.0.1:%d", self.proc.pid, port)
        return f"udpout:127.0.0.1:{port}"

    def _stop_autopilot(self) -> None:
        if self.proc is None:
            return
        self.proc.terminate()
        try:
            self.proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait(timeout=5)
        self.proc = None
        if self._sim_out is not None:
            self._sim_out.close()
            self._sim_out = None

    def now(self) -> float:
        return time.monotonic() - self.t0

    def _vehicle_state(self) -> VehicleState | None:
        """Telemetry as a navigator state, in the scene frame (autopilot local NED + ``offset``)."""
        assert self.client is not None
        tel = self.client.telemetry
        if tel.position is None:
            return None
        return VehicleState(t=self.now(), yaw=tel.yaw, position=tel.position + self.offset,
                            velocity=tel.velocity.copy(), roll=tel.roll, pitch=tel.pitch)

    def _desired_start(self) -> tuple[np.ndarray, float] | None:
        """Start point on the first course leg and its course angle (rad), or None without a route."""
        if self.route is None:
            return None
        course = offset_course(self.route, self.nav_config.cross_follow)
        d = course[1] - course[0]
        u = d / np.linalg.norm(d)
        return course[0] + self.cfg.start_along * u, math.atan2(u[1], u[0])

    def _align(self, timeout: float = 10.0) -> None:
        """Hover and turn to the first leg's course before following (the chain is oriented by the yaw)."""
        assert self.client is not None
        start = self._desired_start()
        if start is None:
            return
        if self.cfg.connection:
            # an external vehicle starts wherever it is: map the scene so that it starts on the course
            tel = self.client.telemetry
            assert tel.position is not None
            self.offset = np.array([start[0][0] - tel.position[0], start[0][1] - tel.position[1], 0.0])
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            self.client.service()
            if abs(math.remainder(self.client.telemetry.yaw - start[1], 2 * math.pi)) < math.radians(3):
                return
            self.client.send_velocity_yaw(np.zeros(3), start[1])
            time.sleep(0.1)

    # -------------------------------------------------------------- perception
    def _perception_worker(self) -> None:
        period = 1.0 / max(self.cfg.fps, 0.1)
        index = 0
        drops = np.random.default_rng(self.cfg.seed + 104729)
        source = iter(self.frames) if self.frames is not None else None
        try:
            while not self.stop.is_set():
                tick = time.monotonic()
                with self.state_lock:
                    vehicle = self.latest
                if vehicle is None:
                    time.sleep(0.01)
                    continue
                ft = self.flight_t0 or 0.0
                t_capture = self.now()
                blackout = _in_windows(t_capture - ft, self.cfg.blackouts) if self.flight_t0 else False
                t_r = time.perf_counter()
                if source is not None:
                    frame = next(source, None)
                    if frame is None:
                        break
                else:
                    assert self.feed is not None
                    frame = self.feed.render(vehicle, index)
                render_ms = (time.perf_counter() - t_r) * 1e3
                if blackout:
                    frame.depth = np.zeros_like(frame.depth)
                valid = float(np.count_nonzero(frame.depth)) / max(frame.depth.size, 1)
                det = self.detect(frame)
                visible = None if frame.truth is None else bool(frame.truth.get("pipeline", False))
                if self.cfg.frame_drop > 0 and drops.random() < self.cfg.frame_drop:
                    self.dropped_frames += 1
                else:
                    self.results.put(_FrameResult(t_capture, index, vehicle, det, valid >= 0.05, visible, render_ms,
                                                  blackout, frame.truth, max(self.now(), t_capture + self.cfg.latency)))
                if self.link is not None:
                    self._stream(frame, det, vehicle)
                index += 1
                time.sleep(max(0.0, period - (time.monotonic() - tick)))
        except Exception as exc:  # noqa: BLE001 - reported, and the navigator loiters on the silence
            log.exception("perception worker stopped")
            self.worker_error = f"{type(exc).__name__}: {exc}"

    # ----------------------------------------------------------------- control
    def _apply(self, cmd: NavCommand) -> None:
        assert self.client is not None
        tel = self.client.telemetry
        try:
            if cmd.kind == "loiter":
                if tel.mode != 5:
                    t = self.now()
                    self.client.set_mode("LOITER")
                    self.mode_changes.append({"t": round(t, 3), "ack_t": round(self.now(), 3), "mode": "LOITER",
                                              "reason": cmd.reason})
                return
            if tel.mode != 4:
                t = self.now()
                self.client.set_mode("GUIDED")
                self.mode_changes.append({"t": round(t, 3), "ack_t": round(self.now(), 3), "mode": "GUIDED",
                                          "reason": cmd.state.value})
            v = cmd.velocity if cmd.kind == "velocity" else np.array([0.0, 0.0, cmd.velocity[2]])
            self.client.send_velocity_yaw(v, cmd.yaw)
        except AutopilotError as exc:
            log.warning("autopilot: %s", exc)

    def _record(self, r: _FrameResult, cmd: NavCommand | None) -> None:
        p = r.vehicle.position
        assert p is not None
        if r.truth is not None and not r.blackout:
            fs = frame_state(r.detection, r.truth, self.camera, r.t, (r.vehicle.roll, r.vehicle.pitch))
            if fs is not None:
                self.state_rows.append(fs)
        self.rows.append({
            "t": round(r.t, 3), "frame": r.index, "north": round(float(p[0]), 4), "east": round(float(p[1]), 4),
            "down": round(float(p[2]), 4), "yaw_deg": round(math.degrees(r.vehicle.yaw), 2),
            "state": self.navigator.state.value, "reason": self.navigator.reason or "",
            "mode": self.client.telemetry.mode_name if self.client else "",
            "sensor_ok": int(r.sensor_ok), "blackout": int(r.blackout), "detected": int(r.detection.pipeline),
            "segments": len(r.detection.segments), "visible": "" if r.visible is None else int(r.visible),
            "detect_ms": round(r.detection.ms, 2), "render_ms": round(r.render_ms, 2),
            "tad": "" if cmd is None or cmd.tad is None else round(cmd.tad, 4),
            "proximity": "" if cmd is None or cmd.proximity is None else round(cmd.proximity, 4),
            "nav_cross_track": "" if cmd is None or cmd.cross_track is None else round(cmd.cross_track, 4),
        })

    def run(self) -> dict[str, Any]:
        cfg = self.cfg
        self.t0 = time.monotonic()
        key = None
        if cfg.signing_key:
            from onboard.autopilot.signing import load_signing_key

            key = load_signing_key(cfg.signing_key)
        if cfg.ground is not None:
            # before the autopilot: a bad key or address fails the command at once
            from onboard.mission import Mission

            # the scenario's mission, else the test-rig defaults the onboard detector uses too
            mission = getattr(self.feed, "mission", None) or Mission()
            self.link = open_ground_link(cfg.ground, self.camera, mission, self.bridge.on_command)
            log.info("streaming to the ground station %s:%d as %s", *cfg.ground.gcs, self.link.vehicle_id)
        completed = False
        worker = threading.Thread(target=self._perception_worker, name="perception", daemon=True)
        try:
            conn = self._start_autopilot()
            self.client = AutopilotClient(conn, signing_key=key)
            self.client.listeners.append(self._on_mavlink)
            self.client.connect(timeout=15.0)
            self.client.request_telemetry({32: 50.0, 30: 50.0, 33: 5.0, 1: 1.0})
            self._request_home()
            self._set_phase("taking off", False)
            log.info("taking off to %.2f m", self.altitude)
            self.client.takeoff(self.altitude, timeout=30.0, tolerance=0.03)
            self._align()
            self.flight_t0 = self.now()
            with self.state_lock:
                self.latest = self._vehicle_state()
            self.ground = GroundControl(self.navigator, self.client,
                                        max_cross_follow(self.camera, self.altitude), clock=self._flight_time)
            self._set_phase("flying", True)
            self._publish(None)
            worker.start()
            completed = self._control_loop(conn)
        except KeyboardInterrupt:
            self.ended = "stopped"
            log.warning("flight interrupted")
        finally:
            self._set_phase("finished", False)
            self.stop.set()
            if worker.is_alive():
                worker.join(timeout=5)
            if self.link is not None:
                self.link_stats = self.link.stats()
                self.link.close(flush_timeout=1.0)
            if self.client is not None:
                self.client.close()
            self._stop_autopilot()
        return self.report(completed)

    def _flight_time(self) -> float:
        return self.now() - (self.flight_t0 or 0.0)

    def _set_phase(self, phase: str, active: bool) -> None:
        self.phase = phase
        self.bridge.set_phase(phase, active)

    def _control_loop(self, conn: str) -> bool:
        """The control phase (see the module docstring); True when the route was completed."""
        cfg = self.cfg
        assert self.client is not None and self.ground is not None and self.flight_t0 is not None
        period = 1.0 / cfg.control_hz
        last_cmd: NavCommand | None = None
        end_t: float | None = None
        next_stats = 0.0
        self.ended = "max duration"
        while self.now() - self.flight_t0 < cfg.max_duration:
            tick = time.monotonic()
            if self.stop_requested.is_set():
                self.ended = "stopped"
                return False
            self.client.service()
            tel = self.client.telemetry
            hb = tel.heartbeat_t
            if hb is not None and time.monotonic() - hb > 5.0:
                raise AutopilotError(f"{conn}: no autopilot HEARTBEAT for 5 s, flight aborted")
            vehicle = self._vehicle_state()
            if vehicle is None:
                time.sleep(period)
                continue
            with self.state_lock:
                self.latest = vehicle
            self._threat_windows(self.now() - self.flight_t0)
            done = [(p, *self._ground_command(p.cmd)) for p in self.bridge.take()]
            for r in self._delivered():
                if cfg.latency_compensation:
                    self.navigator.observe(self.now(), r.detection, r.vehicle, r.sensor_ok, captured_t=r.t)
                else:  # the naive pairing: the detection with the state at delivery
                    self.navigator.observe(self.now(), r.detection, vehicle, r.sensor_ok)
                self._record(r, last_cmd)
            cmd = self.navigator.step(self.now(), vehicle)
            last_cmd = cmd
            if self.ground.override is None:
                self._apply(cmd)
            for p, result, message in done:
                self.bridge.complete(p, result, f"{message}; autopilot {self.client.telemetry.mode_name}")
            self._publish(cmd)
            assert vehicle.position is not None
            self.track.append((round(self.now(), 3), float(vehicle.position[0]), float(vehicle.position[1]),
                               cmd.state.value, self.client.telemetry.mode_name))
            if self.link is not None and tick >= next_stats:
                next_stats = tick + 0.5
                self.link_pending_max = max(self.link_pending_max, link_pending(self.link.stats()))
            if self.ground.override == "rtl":
                if not self.client.telemetry.armed:
                    log.info("landed after the ground station's RTL")
                    self.ended = "rtl"
                    return False
            elif cmd.kind == "loiter" and cmd.reason == LoiterReason.END_OF_PIPELINE.value:
                end_t = end_t if end_t is not None else self.now()
                if self.now() - end_t >= cfg.end_hold:
                    self.ended = "completed"
                    return True
            time.sleep(max(0.0, period - (time.monotonic() - tick)))
        return False

    def _delivered(self) -> list[_FrameResult]:
        """Perception results whose latency has elapsed, oldest first (the rest stay pending)."""
        while True:
            try:
                self._pending.append(self.results.get_nowait())
            except queue.Empty:
                break
        now = self.now()
        ready = [r for r in self._pending if r.ready_t <= now]
        self._pending = [r for r in self._pending if r.ready_t > now]
        return ready

    def _threat_windows(self, ft: float) -> None:
        """Injected ground loiter requests (``--threat``): set and cleared on the window edges only,
        so a real ground station's loiter request is not cleared by them."""
        active = _in_windows(ft, self.cfg.threats)
        if active != self._threat_window:
            self._threat_window = active
            self.navigator.request_loiter(LoiterReason.THREAT.value, active)

    def _ground_command(self, cmd: Any) -> tuple[Any, str]:
        assert self.ground is not None
        before = float(self.nav_config.cross_follow)
        result, message = self.ground.apply(cmd)
        if float(self.nav_config.cross_follow) != before:
            self.offset_changes.append({"t": round(self._flight_time(), 3), "from": before,
                                        "to": float(self.nav_config.cross_follow)})
        return result, message

    # ------------------------------------------------------------ ground link
    def _on_mavlink(self, msg: Any) -> None:
        """AutopilotClient listener: HOME_POSITION gives the navigation frame's geodetic origin."""
        if msg.get_type() == "HOME_POSITION":
            changed = self.origin.from_reference(msg.latitude / 1e7, msg.longitude / 1e7, msg.altitude / 1000.0,
                                                 np.array([msg.x, msg.y, msg.z]), self.offset, "home_position")
            if changed:
                log.info("local NED origin at %.7f, %.7f, %.2f m (HOME_POSITION)", self.origin.lat, self.origin.lon,
                         self.origin.alt)

    def _request_home(self) -> None:
        """Ask for HOME_POSITION at 0.5 Hz (the origin for the ground station's geo-reference)."""
        assert self.client is not None
        try:
            ok = self.client.request_message_interval(242, 0.5)  # MAVLINK_MSG_ID_HOME_POSITION
        except AutopilotError as exc:
            ok = False
            log.info("HOME_POSITION not available (%s)", exc)
        if not ok:
            log.info("HOME_POSITION refused: the origin is estimated from GLOBAL_POSITION_INT")

    def _publish(self, cmd: NavCommand | None) -> None:
        """Telemetry and navigator snapshots for the perception worker to send with its frames."""
        if self.link is None:
            return
        assert self.client is not None and self.ground is not None
        tel = self.client.telemetry
        if self.origin.source is None and tel.lat is not None and tel.position is not None \
                and tel.alt_amsl is not None:
            # no HOME_POSITION: one GLOBAL_POSITION_INT + LOCAL_POSITION_NED pair (~1 cm, the 1e-7 deg units)
            self.origin.from_reference(tel.lat, tel.lon, tel.alt_amsl, tel.position, self.offset, "global_position")
        hb = None if tel.heartbeat_t is None else time.monotonic() - tel.heartbeat_t
        snap = (telemetry_snapshot(tel, self.offset, self.origin, hb),
                navigator_snapshot(self.navigator, cmd, self.ground.override, self.ground.max_offset))
        with self.state_lock:
            self._snapshot = snap

    def _stream(self, frame: Frame, det: PipelineDetection, vehicle: VehicleState) -> None:
        """Submit one perception frame to the link (never blocks); errors are logged, not raised."""
        with self.state_lock:
            tel, nav = self._snapshot
        try:
            if frame.pose is None and vehicle.position is not None:
                frame.pose = camera_pose(vehicle.position, vehicle.roll, vehicle.pitch, vehicle.yaw, self.camera)
            extra = {"flight": self.cfg.ground.flight} if self.cfg.ground and self.cfg.ground.flight else None
            self.link.submit(frame, detection=det, telemetry=tel, navigator={**nav, "pipeline": bool(det.pipeline)},
                             extra=extra)
        except Exception:  # noqa: BLE001 - the flight must not depend on the link
            log.exception("frame %d: not streamed", frame.index)

    # ------------------------------------------------------------------ report
    def report(self, completed: bool) -> dict[str, Any]:
        R = self.nav_config.cross_follow
        ft0 = self.flight_t0 or 0.0
        track = np.array([(t, n, e) for t, n, e, _, _ in self.track]) if self.track else np.zeros((0, 3))
        states = [s for *_, s, _ in self.track]
        out: dict[str, Any] = {
            "completed": bool(completed),
            "duration_s": round(float(track[-1, 0] - ft0), 2) if len(track) else 0.0,
            "scenario": self.cfg.scenario if self.frames is None else None,
            "render": self.cfg.render if self.frames is None else "source", "perception": self.cfg.perception,
            "frame": self.cfg.frame, "cross_follow_m": R, "speed_mps": self.cfg.speed, "altitude_m": self.altitude,
            "frames": len(self.rows),
        }
        if self.route is not None and len(track):
            dist, straight = self._errors_by_offset(track)
            active = np.array([s in (NavState.FOLLOWING.value, NavState.TURNING.value, NavState.LOITERING.value)
                               for s in states])
            first = int(np.argmax(active)) if active.any() else len(active)
            end_idx = next((i for i, (_, _, _, s, _) in enumerate(self.track)
                            if s == NavState.LOITERING.value and i > first and self._end_loiter_at(self.track[i][0])),
                           len(self.track))
            mask = straight & ~self._in_holds(track[:, 0])
            mask[:first] = False
            mask[end_idx:] = False
            sel = dist[mask]
            out["cross_track_rms_m"] = round(float(np.sqrt(np.mean(sel ** 2))), 4) if sel.size else None
            out["cross_track_max_m"] = round(float(sel.max()), 4) if sel.size else None
            out["cross_track_samples"] = int(sel.size)
            allsel = dist[first:end_idx]
            out["cross_track_max_all_m"] = round(float(allsel.max()), 4) if allsel.size else None
            course = offset_course(self.route, R)  # the offset in force at the end
            out["end_distance_m"] = round(float(np.linalg.norm(track[-1, 1:3] - course[-1])), 4)
        rows = [r for r in self.rows if r["t"] >= ft0]
        vis = [r["visible"] for r in rows if r["visible"] != "" and not r["blackout"]
               and r["state"] in (NavState.FOLLOWING.value, NavState.TURNING.value)]
        out["pipeline_visible_fraction"] = round(sum(vis) / len(vis), 4) if vis else None
        det = [r["detected"] for r in rows if not r["blackout"]
               and r["state"] in (NavState.FOLLOWING.value, NavState.TURNING.value)]
        out["pipeline_detected_fraction"] = round(sum(det) / len(det), 4) if det else None
        events = [(t, s, reason) for t, s, reason in self.navigator.events]
        out["loiter_events"] = [{"t": round(t - ft0, 3), "reason": reason} for t, s, reason in events
                                if s == NavState.LOITERING.value]
        out["resume_events"] = [{"t": round(t - ft0, 3)} for i, (t, s, _) in enumerate(events)
                                if s in (NavState.FOLLOWING.value,) and i > 0 and events[i - 1][1] == "loitering"]
        out["mode_changes"] = [{**m, "t": round(m["t"] - ft0, 3), "ack_t": round(m["ack_t"] - ft0, 3)}
                               for m in self.mode_changes]
        out["blackouts"] = [self._blackout_response(s, d) for s, d in self.cfg.blackouts]
        ms = [r["detect_ms"] for r in rows]
        out["detect_ms_median"] = round(float(np.median(ms)), 2) if ms else None
        out["dynamics"] = self.cfg.dynamics
        out["weather"] = {"wind_mps": self.cfg.wind, "wind_from_deg": self.cfg.wind_from, "gust_mps": self.cfg.gust,
                          "latency_s": self.cfg.latency, "response_tau_s": self.cfg.response_tau,
                          "frame_drop": self.cfg.frame_drop, "dropped_frames": self.dropped_frames,
                          "latency_compensation": self.cfg.latency_compensation}
        fr = [r["t"] for r in rows]
        out["perception_hz"] = round((len(fr) - 1) / (fr[-1] - fr[0]), 2) if len(fr) > 1 else None
        if self.worker_error:
            out["perception_error"] = self.worker_error
        out["ended"] = self.ended or ("completed" if completed else "error")
        srows = [r for r in self.state_rows if r.t >= ft0]
        if srows:
            out["vision_state"] = score_to_dict(score_frames(srows, len(rows)))
        if self.offset_changes:
            out["offset_changes"] = list(self.offset_changes)
        if self.navigator.hold_log:
            out["holds"] = self._holds_report(track)
        if self.cfg.ground is not None:
            out["ground_commands"] = list(self.ground.log) if self.ground is not None else []
            out["link"] = self._link_report(self.cfg.ground)
        return out

    def _link_report(self, ground: Any) -> dict[str, Any]:
        """The ground link's part of the report: where it streamed, and the sender's counters."""
        st = self.link_stats
        return {
            "gcs": f"{ground.gcs[0]}:{ground.gcs[1]}",
            "vehicle_id": getattr(self.link, "vehicle_id", None),
            "secure": not ground.insecure,
            "pending_max": self.link_pending_max,
            "pending_end": link_pending(st) if st else None,
            **{k: st.get(k) for k in ("frames_submitted", "metadata_records", "metadata_dropped", "images_sent",
                                      "images_skipped_rate", "images_replaced", "images_over_budget",
                                      "datagrams_sent", "bytes_sent", "send_errors", "commands_received",
                                      "acks_sent", "rx_auth_failures", "jpeg_quality", "depth_codec")},
        }

    def _errors_by_offset(self, track: np.ndarray, settle_s: float = 3.0) -> tuple[np.ndarray, np.ndarray]:
        """Cross-track distance (m) and straight-phase mask of ``track`` (t, n, e) against the course
        of the cross-follow offset in force at each sample (ground ``set_offset`` changes it);
        the ``settle_s`` s after a change, while the vehicle moves to the new course, are not straight."""
        ft0 = self.flight_t0 or 0.0
        changes = [(c["t"] + ft0, c["from"], c["to"]) for c in self.offset_changes]
        R_now = np.full(len(track), self.nav_config.cross_follow if not changes else changes[0][1])
        settling = np.zeros(len(track), dtype=bool)
        for t, _, to in changes:
            R_now[track[:, 0] >= t] = to
            settling |= (track[:, 0] >= t) & (track[:, 0] < t + settle_s)
        dist = np.zeros(len(track))
        straight = np.zeros(len(track), dtype=bool)
        for R in np.unique(R_now):
            sel = R_now == R
            course = offset_course(self.route, float(R))
            tads = corner_tads(course, self.nav_config.speed, self.nav_config.rate_of_turn)
            d, _, st = course_errors(track[sel, 1:3], course, tads, settle=self.nav_config.speed * 1.0,
                                     end_margin=0.05)
            dist[sel], straight[sel] = d, st
        return dist, straight & ~settling

    def _in_holds(self, t: np.ndarray, settle_s: float = 3.0) -> np.ndarray:
        """Samples inside a hold over a target, or within ``settle_s`` s after it (back on the course)."""
        out = np.zeros(len(t), dtype=bool)
        for h in self.navigator.hold_log:
            if h.t_start is not None:
                end = h.t_end if h.t_end is not None else np.inf
                out |= (t >= h.t_start) & (t < end + settle_s)
        return out

    def _holds_report(self, track: np.ndarray) -> list[dict[str, Any]]:
        """Each hold over a target: where it was asked to hold, where the vehicle held (mean
        horizontal position from the arrival to the end) and, in simulation, the nearest
        third-party object's true position (its placement, ``SceneObject.x/y``): ``error_m``
        is the vehicle's horizontal distance from it (the issue's "position error over the
        intruder"), split into ``target_error_m`` (the ground station's estimate of the intruder)
        and ``control_error_m`` (vehicle vs target). Lengths m, times s after take-off."""
        ft0 = self.flight_t0 or 0.0
        truth = getattr(self.feed, "intruders", None) or []
        out = []
        for h in self.navigator.hold_log:
            row: dict[str, Any] = {"alert": h.label, "target": [round(float(v), 4) for v in h.target],
                                   "hold_s": h.hold_s, "ended_by": h.ended_by or "flight end",
                                   "start": None if h.t_start is None else round(h.t_start - ft0, 3)}
            if h.t_start is None:
                out.append(row)
                continue
            end = h.t_end if h.t_end is not None else (track[-1, 0] if len(track) else h.t_start)
            row.update(end=round(end - ft0, 3),
                       arrived_after_s=None if h.arrived_t is None else round(h.arrived_t - h.t_start, 3))
            sel = track[(track[:, 0] >= (h.arrived_t or end)) & (track[:, 0] <= end)] if len(track) else track
            if len(sel):
                pos = sel[:, 1:3].mean(axis=0)
                row.update(held_s=round(float(sel[-1, 0] - sel[0, 0]), 3),
                           position=[round(float(v), 4) for v in pos],
                           control_error_m=round(float(np.hypot(*(pos - h.target))), 4),
                           control_error_max_m=round(float(np.hypot(*(sel[:, 1:3] - h.target).T).max()), 4))
                if truth:
                    kind, n, e = min(truth, key=lambda o: np.hypot(o[1] - h.target[0], o[2] - h.target[1]))
                    obj = np.array([n, e])
                    row.update(intruder={"kind": kind, "position": [round(n, 4), round(e, 4)]},
                               error_m=round(float(np.hypot(*(pos - obj))), 4),
                               target_error_m=round(float(np.hypot(*(h.target - obj))), 4))
            out.append(row)
        return out

    def _end_loiter_at(self, t: float) -> bool:
        return any(abs(et - t) < 0.11 and s == NavState.LOITERING.value and r == LoiterReason.END_OF_PIPELINE.value
                   for et, s, r in self.navigator.events)

    def _blackout_response(self, start: float, duration: float) -> dict[str, Any]:
        ft0 = self.flight_t0 or 0.0
        loiter = next((m for m in self.mode_changes if m["mode"] == "LOITER" and m["ack_t"] - ft0 >= start), None)
        resume = next((m for m in self.mode_changes if m["mode"] == "GUIDED" and m["ack_t"] - ft0 >= start + duration),
                      None)
        return {
            "start": start, "duration": duration,
            "loiter_after_s": None if loiter is None else round(loiter["ack_t"] - ft0 - start, 3),
            "loiter_reason": None if loiter is None else loiter["reason"],
            "resumed_after_end_s": None if resume is None else round(resume["ack_t"] - ft0 - start - duration, 3),
        }

    def write(self, report: dict[str, Any], path: str | Path) -> dict[str, str]:
        """Report JSON at ``path``, per-frame CSV and PNG plot beside it; returns their paths."""
        p = Path(path)
        p.parent.mkdir(parents=True, exist_ok=True)
        csv_path, png_path, track_path = p.with_suffix(".csv"), p.with_suffix(".png"), p.with_name(p.stem + "_track.csv")
        report = {**report, "frames_csv": csv_path.name, "track_csv": track_path.name, "plot_png": png_path.name}
        paths: dict[str, str] = {}
        p.write_text(json.dumps(report, indent=2) + "\n")
        if self.rows:
            with csv_path.open("w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=list(self.rows[0]))
                w.writeheader()
                w.writerows(self.rows)
        with track_path.open("w", newline="") as f:
            w2 = csv.writer(f)
            w2.writerow(["t", "north", "east", "state", "mode"])
            ft0 = self.flight_t0 or 0.0
            w2.writerows([(round(t - ft0, 3), round(n, 4), round(e, 4), s, m) for t, n, e, s, m in self.track])
        if self.state_rows:
            paths.update(self._write_follow(p))
        if self.route is not None:
            loiters = []
            for ev in report.get("loiter_events", []):
                t_abs = ev["t"] + (self.flight_t0 or 0.0)
                k = min(range(len(self.track)), key=lambda i: abs(self.track[i][0] - t_abs)) if self.track else None
                if k is not None:
                    loiters.append((self.track[k][1], self.track[k][2], ev["reason"]))
            draw_course_plot(png_path, self.route, self.nav_config.cross_follow,
                             np.array([(n, e) for _, n, e, _, _ in self.track]) if self.track else np.zeros((0, 2)),
                             loiters, title=f"{self.cfg.scenario}: flown course")
        return {"report": str(p), "csv": str(csv_path), "track": str(track_path), "png": str(png_path), **paths}

    def _write_follow(self, p: Path) -> dict[str, str]:
        """Figure 7-16 data: per-frame vision estimate and truth of d_ff, d_cf, height, attitude (CSV + PNG)."""
        ft0 = self.flight_t0 or 0.0
        rows = [r for r in self.state_rows if r.t >= ft0]
        path = p.with_name(p.stem + "_state.csv")
        keys = ("along", "cross", "height", "roll", "pitch", "yaw")
        with path.open("w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["t", "frame", *[f"{k}_est" for k in keys], *[f"{k}_truth" for k in keys]])
            for r in rows:
                w.writerow([round(r.t - ft0, 3), r.frame, *[round(getattr(r.est, k), 5) for k in keys],
                            *[round(getattr(r.truth, k), 5) for k in keys]])
        out = {"state_csv": str(path)}
        t = np.array([r.t - ft0 for r in rows])
        est = np.array([(r.est.along, r.est.cross) for r in rows]).reshape(-1, 2)
        tru = np.array([(r.truth.along, r.truth.cross) for r in rows]).reshape(-1, 2)
        png = p.with_name(p.stem + "_follow.png")
        if write_follow_plot(png, t, est, tru, self.nav_config.cross_follow,
                             title=f"{self.cfg.scenario}: forward/cross-follow distances (Figure 7-16)"):
            out["follow_png"] = str(png)
        return out

