"""Simulated aircraft for load tests, fault tests and benchmarks: synthetic RGB-D frames streamed to a
ground station over the real link (:class:`onboard.link.LinkSender`: authenticated UDP, FEC,
bandwidth cap), exactly as the onboard agent streams them.

The scene (:class:`SyntheticScene`) is analytic, so frames cost little to make and every alert
is known in advance: flat ground (local NED, ground at z = 0), a pipe along north at east = 0
raised ``pipe_height`` above the ground (the thesis's 1:50 test rig by default), and box
intruders standing on the ground. The depth camera looks straight down from ``altitude``
(image top = north), with Kinect-like depth noise (sigma = 1.425e-3 z^2 m). Each frame carries
what the aircraft sends in flight: depth, RGB, the camera pose in the world, the onboard
pipeline detection (ground plane + visible centre line, from the geometry) and telemetry.

:class:`SimulatedAircraft` pre-renders one pass along the pipe and then streams it in a loop
(back to the start after each pass: the ground station re-associates the same intruders, so a
vehicle with N boxes makes exactly N alerts however long it flies) at ``fps``, on its own thread.
"""

from __future__ import annotations

import logging
import threading
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from onboard.camera import CameraModel, DepthIntrinsics, Extrinsics, Intrinsics
from onboard.geometry import Pose
from onboard.link.auth import KeyEntry
from onboard.link.impair import Impairment
from onboard.link.sender import LinkConfig, LinkSender, StreamSettings
from onboard.mission import Mission
from onboard.perception.types import PipelineDetection, PipeSegment
from onboard.sources.base import Frame

__all__ = ["CAR", "Box", "SimulatedAircraft", "SyntheticScene", "default_boxes", "small_camera"]

log = logging.getLogger(__name__)

#: camera looking down, image top towards north: camera x = east, y = south, z = down
R_DOWN = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])


def small_camera(width: int = 320, height: int = 240) -> CameraModel:
    """The spec's Kinect-like calibration scaled to ``width`` (320 x 240 = the simulator's default)."""
    s = width / 640.0
    return CameraModel(
        depth=DepthIntrinsics(width, height, 570.3 * s, 570.3 * s, (width - 1) / 2, (height - 1) / 2, 1000.0, 0.5, 4.0),
        rgb=Intrinsics(width, height, 525.0 * s, 525.0 * s, (width - 1) / 2, (height - 1) / 2),
        depth_to_rgb=Extrinsics(np.eye(3), [0.0, 0.0, 0.0]),
    )


@dataclass(frozen=True)
class Box:
    """A box intruder on the ground: centre north / east, length (north), width (east), height; metres.

    The default size is a truck at the test rig's 1:50 scale (9 x 2.5 x 3.4 m); :data:`CAR` is a car.
    """

    north: float
    east: float
    length: float = 0.18
    width: float = 0.05
    height: float = 0.068
    colour: tuple[int, int, int] = (30, 70, 200)


#: a car at 1:50 (4.5 x 1.8 x 1.5 m): ``Box(north, east, **CAR)``
CAR = {"length": 0.09, "width": 0.036, "height": 0.029}


def default_boxes(n: int = 2, spacing: float = 1.6, first: float = 1.0, east: float = 0.10) -> list[Box]:
    """``n`` intruders in the right-of-way, ``spacing`` m apart along the pipe: trucks and cars in turn."""
    colours = [(30, 70, 200), (40, 160, 220), (200, 60, 40), (60, 200, 200)]
    return [Box(first + i * spacing, east if i % 2 == 0 else -east, colour=colours[i % len(colours)],
                **({} if i % 2 == 0 else CAR)) for i in range(n)]


@dataclass
class SyntheticScene:
    """Analytic world of the module doc. Lengths in metres, local NED."""

    camera: CameraModel = field(default_factory=small_camera)
    mission: Mission = field(default_factory=Mission)
    altitude: float = 1.0
    pipe_height: float = 0.05
    boxes: list[Box] = field(default_factory=default_boxes)
    noise: float = 1.425e-3
    seed: int = 0

    def __post_init__(self) -> None:
        self._rng = np.random.default_rng(self.seed)
        self._rays = self.camera.pixel_rays.reshape(-1, 3).astype(np.float64)
        self._dirs = self._rays @ R_DOWN.T  # world directions of the pixel rays (level camera)
        self._cache: dict[tuple[float, float], tuple[np.ndarray, np.ndarray]] = {}

    def pose(self, north: float, east: float = 0.0) -> Pose:
        """The depth camera's pose in the world above (north, east)."""
        return Pose.from_matrix(R_DOWN, np.array([north, east, -self.altitude]))

    def _ground_and_pipe(self, east: float) -> tuple[np.ndarray, np.ndarray]:
        """Ray parameter of the first hit of ground or pipe, and the pipe mask: both independent of
        ``north`` for a level camera over a pipe running north (cached per ``east``)."""
        key = (round(east, 9), self.altitude)
        hit = self._cache.get(key)
        if hit is None:
            d = self._dirs
            oy, oz = east, -self.altitude
            t = -oz / d[:, 2]
            r = self.mission.pipe_radius
            zc = -self.pipe_height
            a = d[:, 1] ** 2 + d[:, 2] ** 2
            b = 2 * (oy * d[:, 1] + (oz - zc) * d[:, 2])
            c = oy ** 2 + (oz - zc) ** 2 - r * r
            disc = b * b - 4 * a * c
            tp = np.where(disc >= 0, (-b - np.sqrt(np.maximum(disc, 0))) / (2 * a), np.inf)
            pipe = (tp > 0) & (tp < t)
            t[pipe] = tp[pipe]
            hit = (t, pipe)
            self._cache[key] = hit
        return hit

    def render(self, north: float, east: float = 0.0) -> tuple[np.ndarray, np.ndarray, PipelineDetection, Pose]:
        """``(depth uint16 raw, rgb BGR uint8, onboard detection, camera pose)`` above (north, east)."""
        cam = self.camera
        pose = self.pose(north, east)
        d = self._dirs
        t0, pipe = self._ground_and_pipe(east)
        t = t0.copy()
        hn, he = north + t0 * d[:, 0], east + t0 * d[:, 1]
        colour = np.empty((d.shape[0], 3), np.uint8)
        colour[:] = (60, 120, 80)
        colour[((np.floor(hn * 20) + np.floor(he * 20)) % 2) == 0] = (70, 110, 90)
        colour[pipe] = (190, 190, 190)
        reach = 0.6 * max(cam.depth.width / cam.depth.fx, cam.depth.height / cam.depth.fy) * self.altitude
        for bx in self.boxes:
            if abs(bx.north - north) > reach + bx.length or abs(bx.east - east) > reach + bx.width:
                continue  # out of view
            ttop = (self.altitude - bx.height) / d[:, 2]
            pn, pe = north + ttop * d[:, 0], east + ttop * d[:, 1]
            inside = (np.abs(pn - bx.north) <= bx.length / 2) & (np.abs(pe - bx.east) <= bx.width / 2) & (ttop < t)
            t[inside] = ttop[inside]
            colour[inside] = bx.colour
        z = (t * self._rays[:, 2]).reshape(cam.depth.height, cam.depth.width)
        z = z + self.noise * z * z * self._rng.standard_normal(z.shape, dtype=np.float32)
        depth = cam.metres_to_depth(z)
        rgb = np.ascontiguousarray(colour.reshape(cam.depth.height, cam.depth.width, 3))
        inv = pose.inverse()
        n_cam = pose.R.T @ np.array([0.0, 0.0, -1.0])  # world up, in the camera frame
        plane = np.array([*n_cam, self.altitude])
        zc = -self.pipe_height
        half = 0.5 * cam.depth.height / cam.depth.fy * (self.altitude - self.pipe_height)
        ends = np.array([[north - half * 0.98, 0.0, zc], [north + half * 0.98, 0.0, zc]])
        visible = abs(east) < 0.5 * cam.depth.width / cam.depth.fx * self.altitude
        seg = PipeSegment(inv.apply(ends), self.pipe_height, 0.95)
        det = PipelineDetection(frame=0, pipeline=visible, plane=plane, segments=[seg] if visible else [])
        return depth, rgb, det, pose


@dataclass
class _Pre:
    depth: np.ndarray
    rgb: np.ndarray
    det: PipelineDetection
    pose: Pose


class SimulatedAircraft:
    """Streams a :class:`SyntheticScene` pass to a ground station at ``fps`` (module doc).

    ``key``: the vehicle's link key (None = insecure link with ``vehicle_id``). ``flight``: a
    flight id sent in every frame's metadata (None = none: the ground station decides).
    ``length``: metres flown per pass at ``speed`` m/s.
    """

    def __init__(self, gcs: tuple[str, int], key: KeyEntry | None, vehicle_id: str | None = None,
                 scene: SyntheticScene | None = None, fps: float = 15.0, speed: float = 0.25, length: float | None = None,
                 start: float = 0.0, flight: str | None = None, max_kbps: float = 20000.0,
                 impair: Impairment | None = None):
        self.scene = scene or SyntheticScene()
        self.vehicle_id = key.vehicle_id if key is not None else str(vehicle_id)
        self.fps = float(fps)
        self.speed = float(speed)
        last_box = max((b.north for b in self.scene.boxes), default=1.0)
        self.length = float(length) if length is not None else last_box + 1.0
        self.start_north = float(start)
        self.flight = flight
        cfg = LinkConfig(gcs=gcs, settings=StreamSettings(fps=max(30.0, fps), max_kbps=max_kbps), impair=impair)
        self.link = LinkSender(cfg, key, vehicle_id=None if key is not None else self.vehicle_id,
                               camera=self.scene.camera, mission=self.scene.mission)
        n = max(2, int(round(self.length / self.speed * self.fps)))
        step = self.length / n
        self._frames = [self._prerender(self.start_north + i * step) for i in range(n)]
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self.sent = 0
        self.late = 0
        self.started_at: float | None = None
        self.submit_times: list[float] = []  # wall time of each submit (bounded: last 100 000)
        self.position = self.start_north

    def _prerender(self, north: float) -> _Pre:
        depth, rgb, det, pose = self.scene.render(north)
        return _Pre(depth, rgb, det, pose)

    @property
    def frames_per_pass(self) -> int:
        return len(self._frames)

    def start(self) -> SimulatedAircraft:
        self.link.start()
        self._thread = threading.Thread(target=self._run, name=f"aircraft-{self.vehicle_id}", daemon=True)
        self._thread.start()
        return self

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=5)
            self._thread = None
        self.link.close(flush_timeout=1.0)

    def __enter__(self) -> SimulatedAircraft:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def _run(self) -> None:
        period = 1.0 / self.fps
        self.started_at = time.monotonic()
        next_t = self.started_at
        i = 0
        while not self._stop.is_set():
            now = time.monotonic()
            if now < next_t:
                self._stop.wait(next_t - now)
                continue
            if now - next_t > period:  # fell behind by more than a frame: skip, count it
                missed = int((now - next_t) / period)
                self.late += missed
                next_t += missed * period
            pre = self._frames[i % len(self._frames)]
            pre.det.frame = i
            self.position = float(pre.pose.t[0])
            frame = Frame(index=i, timestamp=time.time(), depth=pre.depth, rgb=pre.rgb, pose=pre.pose)
            telemetry: dict[str, Any] = {"mode": "GUIDED", "armed": True, "battery": 0.9,
                                         "altitude": self.scene.altitude, "ground_speed": self.speed}
            extra = {"flight": self.flight} if self.flight else None
            try:
                self.link.submit(frame, detection=pre.det, telemetry=telemetry, navigator={"state": "following"},
                                 extra=extra)
            except Exception:  # noqa: BLE001 - an aircraft never stops flying because the link failed
                log.exception("aircraft %s: submit failed", self.vehicle_id)
            self.sent += 1
            if len(self.submit_times) < 100000:
                self.submit_times.append(time.time())
            i += 1
            next_t += period

    def stats(self) -> dict[str, Any]:
        el = time.monotonic() - self.started_at if self.started_at else 0.0
        return {"vehicle_id": self.vehicle_id, "sent": self.sent, "late": self.late,
                "fps": round(self.sent / el, 2) if el > 0 else 0.0, "link": self.link.stats()}
