"""The pipeline-following navigator (thesis 6.3): a pure state machine, no I/O.

Feed it detections with :meth:`Navigator.observe` (at the perception rate) and ask it for a
command with :meth:`Navigator.step` (at the control rate, >= 5 Hz). It keeps the course
``R`` metres to the right of the pipe (Eq. 6-1 and the offset-course intersections),
switches to the next leg when the proximity distance (Eq. 6-6) falls to the turn
anticipation distance (Eq. 6-5, with the course change of Eq. 6-2..6-4), turns at the
configured rate of turn, and loiters (6.3.6) when the endpoints are lost, when the sensor
goes blind, when the ground station asks (threat), and at the end of the pipeline.

Two navigation frames (see :mod:`onboard.navigation.course`):

- ``world``: the vehicle pose (local NED) is known; endpoints accumulate in a
  :class:`~onboard.navigation.route.RouteMap` and the active leg advances monotonically.
- ``body``: no position (as in the thesis, no GPS): each detection is turned into a course
  in a vehicle-centred frame rotated by the yaw; between detections the vehicle's velocity
  is dead-reckoned so the stale course stays usable.

The end of the pipeline is recognised when the front end of the last segment has been seen
inside the image (not clipped by its border, ``border_px``) with no segment continuing from
it in ``end_frames`` detections; the vehicle then stops on the last course waypoint.

Heading demand (6.3.5, which the thesis leaves unspecified): the velocity points along the
leg with a cross-track correction ``chi_d = chi_c - atan(e / lookahead)``; the yaw demand is
the leg's course angle so the camera stays aligned with the pipe. In a turn the demanded
course moves towards the next leg at ``rate_of_turn``, which flies the circular arc of
radius ``V / rate_of_turn`` that Eq. 6-5 assumes.
"""

from __future__ import annotations

import enum
import logging
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from onboard.camera import CameraModel
from onboard.geometry import Pose
from onboard.navigation.course import (
    course_angle,
    course_angle_change,
    cross_track,
    proximity_distance,
    select_endpoints,
    turn_anticipation_distance,
    turn_radius_limit,
    wrap_angle,
)
from onboard.navigation.route import Chain, NavSegment, RouteMap, chain_segments, detection_to_nav
from onboard.perception.types import PipelineDetection

log = logging.getLogger(__name__)

__all__ = [
    "HoldTarget",
    "LoiterReason",
    "NavCommand",
    "NavState",
    "Navigator",
    "NavigatorConfig",
    "VehicleState",
    "heading_demand",
]


class NavState(enum.StrEnum):
    SEARCHING = "searching"
    FOLLOWING = "following"
    TURNING = "turning"
    LOITERING = "loitering"


class LoiterReason(enum.StrEnum):
    ENDPOINTS_LOST = "endpoints lost"
    SENSOR_BLACKOUT = "sensor blackout"
    THREAT = "threat"
    THREAT_TARGET = "threat: over the intruder"  # the ground's loiter with a target (HoldTarget)
    END_OF_PIPELINE = "end of pipeline"


@dataclass
class NavigatorConfig:
    """Navigator parameters; lengths metres, times seconds, angles radians (test-rig defaults)."""

    frame: str = "world"  # "world" (pose known) or "body" (no GPS)
    speed: float = 0.10  # cruise ground speed V
    cross_follow: float = 0.20  # R: course offset to the right of the pipe
    rate_of_turn: float = 0.5  # average rate of turn used by Eq. 6-5 and in turns, rad/s
    anticipate: bool = True  # False: switch legs on arrival (no TAD), for comparison
    arrive_distance: float = 0.02  # leg switch / end stop radius without anticipation
    turn_clearance: float = 0.08  # closest a turn arc may come to the pipe (never over it); 0 = no limit
    lookahead: float = 0.06  # cross-track correction length of the heading demand (gain V / lookahead)
    turn_done: float = math.radians(2.0)  # turn finished when the course is this close
    altitude: float = 1.0  # height above the ground plane to hold
    altitude_gain: float = 1.0  # 1/s
    max_climb: float = 0.3  # m/s
    stop_gain: float = 1.0  # along-track speed = gain * distance left near the end, 1/s
    lost_timeout: float = 1.0  # loiter when no pipeline is seen for this long
    sensor_timeout: float = 0.1  # loiter when the depth image is invalid for this long
    frame_timeout: float = 1.5  # loiter when no frame at all arrives for this long
    resume_frames: int = 2  # consecutive good detections needed to resume after a loiter
    end_frames: int = 3  # detections of an unclipped front end with no continuation
    border_px: float = 6.0  # an endpoint this close to the image border is clipped
    link_distance: float = 0.10  # segment ends this close are joined (bends)
    merge_distance: float = 0.05  # route map: lateral tolerance to merge observations
    min_observations: int = 2  # route map: observations before a segment is used

    def __post_init__(self) -> None:
        if self.frame not in ("world", "body"):
            raise ValueError(f"NavigatorConfig.frame must be 'world' or 'body', got {self.frame!r}")
        if self.speed <= 0 or self.rate_of_turn <= 0 or self.lookahead <= 0:
            raise ValueError("NavigatorConfig: speed, rate_of_turn and lookahead must be > 0")


#: ground hold requests waiting behind the current one at most (a group of intruders is a few)
MAX_HOLD_QUEUE = 8


@dataclass
class HoldTarget:
    """A ground request to hold over a point (loiter on threat): ``target`` (north, east) in the
    navigation frame, m; the hold lasts ``hold_s`` s from the arrival (within
    ``arrive_distance``), or from ``approach_timeout`` after the start when it never arrives.
    Times are the navigator's clock, s; ``ended_by``: ``timer``, ``resume``, ``replaced``, ``loiter``."""

    target: np.ndarray
    hold_s: float
    label: str | None = None
    t_start: float | None = None
    arrived_t: float | None = None
    until: float | None = None
    t_end: float | None = None
    ended_by: str | None = None


@dataclass
class VehicleState:
    """What the autopilot reports: position/velocity in local NED (m, m/s), attitude (rad).

    ``position`` is None without a position estimate (body mode needs only the attitude).
    """

    t: float
    yaw: float
    position: np.ndarray | None = None
    velocity: np.ndarray = field(default_factory=lambda: np.zeros(3))
    roll: float = 0.0
    pitch: float = 0.0

    def body_pose(self, with_position: bool = True) -> Pose:
        """Body (FRD) pose in the navigation frame: NED pose, or attitude only."""
        from onboard.geometry import rotation_rpy

        t = self.position if (with_position and self.position is not None) else np.zeros(3)
        return Pose.from_matrix(rotation_rpy(self.roll, self.pitch, self.yaw), t)


@dataclass
class NavCommand:
    """One guidance output.

    ``kind``: ``"velocity"`` (GUIDED velocity ``velocity`` NED m/s with absolute ``yaw``
    rad), ``"hold"`` (GUIDED, zero velocity, keep yaw) or ``"loiter"`` (switch to the
    autopilot's position hold, ``reason`` says why). The remaining fields are diagnostics in
    the navigation frame (None when not defined).
    """

    kind: str
    state: NavState
    velocity: np.ndarray = field(default_factory=lambda: np.zeros(3))
    yaw: float = 0.0
    reason: str | None = None
    leg: int | None = None
    wp_c: np.ndarray | None = None
    wp_t: np.ndarray | None = None
    wp_f: np.ndarray | None = None
    d_chi: float | None = None
    tad: float | None = None
    proximity: float | None = None
    cross_track: float | None = None
    course: float | None = None


def heading_demand(chi_c: float, e: float, lookahead: float) -> float:
    """Course demand towards the leg: ``chi_c - atan(e / lookahead)`` (``e`` > 0 right of it), rad."""
    return float(wrap_angle(chi_c - math.atan2(e, lookahead)))


class Navigator:
    """Thesis 6.3 waypoint navigator over detected pipe endpoints (see the module docstring)."""

    def __init__(self, config: NavigatorConfig | None = None, camera: CameraModel | None = None,
                 route: RouteMap | None = None) -> None:
        self.config = config or NavigatorConfig()
        self.camera = camera
        c = self.config
        self.route = route or RouteMap(merge_distance=c.merge_distance, link_distance=c.link_distance,
                                       min_observations=c.min_observations, end_frames=c.end_frames)
        self.state = NavState.SEARCHING
        self.reason: str | None = None
        self.leg = 0
        self.leg_id: int | None = None
        self.chi_cmd: float | None = None
        self.chi_target: float | None = None
        self.turn_speed = c.speed
        self.holds: set[str] = set()
        self.last_frame_t: float | None = None
        self.last_seen_t: float | None = None
        self.sensor_bad_since: float | None = None
        self.good_streak = 0
        self.agl: float | None = None
        self.body_chain: Chain | None = None
        self.body_end_evidence = 0
        self.body_offset = np.zeros(2)
        self.body_offset_t: float | None = None  # time the body offset refers to
        self.backing = False  # flying back to the start of a turn whose bend was seen too late
        self.back_ups = 0  # how many times it did
        self.last_step_t: float | None = None
        self.events: list[tuple[float, str, str]] = []  # (t, state, reason)
        self.hold: HoldTarget | None = None  # the ground's loiter over a target, while active
        self.hold_queue: list[HoldTarget] = []  # requests waiting for the current hold to end
        self.hold_log: list[HoldTarget] = []  # every one, with how it ended

    # ------------------------------------------------------------------ inputs
    def request_loiter(self, reason: str = LoiterReason.THREAT.value, active: bool = True) -> None:
        """Ground station request (e.g. a threat in the right-of-way): loiter until cleared."""
        if active:
            self.holds.add(reason)
        else:
            self.holds.discard(reason)

    def request_hold_at(self, target: np.ndarray, hold_s: float, label: str | None = None) -> int:
        """Ground request (loiter on threat): fly over ``target`` (north, east, m, navigation
        frame), hold ``hold_s`` s there, then resume the course (:class:`HoldTarget`). While a
        hold runs, requests queue (first come, first held; at most :data:`MAX_HOLD_QUEUE`, the
        oldest waiting one is dropped): every intruder of a group gets its hold. World frame
        only (a target needs a position). Returns the number of holds ahead of this one."""
        if self.config.frame != "world":
            raise ValueError("a hold target needs world-frame navigation (a vehicle position)")
        tgt = np.asarray(target, dtype=np.float64).reshape(2)
        if not (np.all(np.isfinite(tgt)) and math.isfinite(hold_s) and hold_s > 0):
            raise ValueError("hold target and time must be finite, the time > 0")
        h = HoldTarget(tgt, float(hold_s), label)
        self.hold_log.append(h)
        if self.hold is None:
            self.hold = h
            return 0
        if len(self.hold_queue) >= MAX_HOLD_QUEUE:
            old = self.hold_queue.pop(0)
            old.ended_by = "dropped (queue full)"
        self.hold_queue.append(h)
        return len(self.hold_queue)

    def cancel_hold(self, ended_by: str = "resume") -> bool:
        """End the current hold and drop the queued ones (operator's resume or plain loiter);
        True when there was one."""
        for h in self.hold_queue:
            h.ended_by = ended_by
        had = bool(self.hold_queue)
        self.hold_queue = []
        return self._end_hold(ended_by) or had

    def _end_hold(self, ended_by: str) -> bool:
        """End the current hold; the next queued one (if any) starts at the next step."""
        h = self.hold
        if h is None:
            return False
        h.t_end, h.ended_by = self.last_step_t, ended_by
        self.hold = self.hold_queue.pop(0) if self.hold_queue else None
        return True

    def _hold_step(self, t: float, vehicle: VehicleState, vz: float) -> NavCommand | None:
        """Fly to / hold over the hold target; None once the hold is over (the caller resumes).

        Guidance: GUIDED velocity ``stop_gain x`` the horizontal offset to the target, at most
        the cruise speed (the along-track stop law of the route's end, in 2D), yaw kept.
        """
        h = self.hold
        assert h is not None
        c = self.config
        if vehicle.position is None:
            self._end_hold("no position")
            return None
        d = h.target - np.asarray(vehicle.position[:2], dtype=np.float64)
        dist = float(np.hypot(*d))
        if h.t_start is None:
            h.t_start = t
            h.until = t + 2.0 * dist / c.speed + 5.0 + h.hold_s  # approach timeout + the hold
            self.events.append((t, NavState.LOITERING.value, LoiterReason.THREAT_TARGET.value))
        if h.arrived_t is None and dist <= c.arrive_distance:
            h.arrived_t = t
            h.until = min(float(h.until or t + h.hold_s), t + h.hold_s)
        if t >= float(h.until or t):
            self._end_hold("timer")
            return None
        v = d * c.stop_gain
        speed = float(np.hypot(*v))
        if speed > c.speed:
            v *= c.speed / speed
        self.state, self.reason = NavState.LOITERING, LoiterReason.THREAT_TARGET.value
        yaw = self.chi_cmd if self.chi_cmd is not None else vehicle.yaw
        return NavCommand("velocity", self.state, velocity=np.array([v[0], v[1], vz]), yaw=yaw,
                          reason=self.reason)

    def observe(self, t: float, detection: PipelineDetection | None, vehicle: VehicleState,
                sensor_ok: bool = True, captured_t: float | None = None) -> None:
        """One perception result delivered at time ``t`` (s) with the vehicle state of the frame's capture.

        ``sensor_ok`` False means the depth image itself was unusable (blackout); a valid
        image without a pipeline is ``detection.pipeline == False``.

        Latency compensation: ``vehicle`` must be the state at the capture time ``captured_t``
        (the frame's timestamp matched to telemetry), not at delivery. In world mode the
        segments are then placed where they were seen, and the latency costs nothing but
        staleness of a static map. In body mode the course is vehicle-centred, so it is moved
        back by the distance flown since the capture, ``velocity * (t - captured_t)`` -- the
        pipe's position predicted forward by the measured latency. The thesis (6.3, 2 fps
        detection) ignores the latency; at 0.1 m/s, 100 ms is 1 cm along-track, and at the
        0.5 rad/s rate of turn 3 deg of heading, which is why world mode must use the capture pose.
        """
        self.last_frame_t = t
        if not sensor_ok:
            if self.sensor_bad_since is None:
                self.sensor_bad_since = t
            self.good_streak = 0
            return
        self.sensor_bad_since = None
        if self.camera is None:
            raise ValueError("Navigator.observe: a camera model is needed to use detections")
        if detection is not None and detection.plane is not None and len(detection.plane) == 4:
            self.agl = self._agl_from_plane(np.asarray(detection.plane, dtype=np.float64))
        if detection is None or not detection.pipeline or not detection.segments:
            self.good_streak = 0
            return
        world = self.config.frame == "world"
        if world and vehicle.position is None:
            log.warning("world-frame navigation without a vehicle position: detection ignored")
            return
        segs = detection_to_nav(detection, self.camera, vehicle.body_pose(with_position=world),
                                self.config.border_px)
        if not segs:
            self.good_streak = 0
            return
        self.last_seen_t = t
        self.good_streak += 1
        heading = self.chi_cmd if self.chi_cmd is not None else vehicle.yaw
        if world:
            self.route.update(segs, heading)
        else:
            self._observe_body(segs, heading)
            late = 0.0 if captured_t is None else max(0.0, t - captured_t)
            self.body_offset = late * np.asarray(vehicle.velocity[:2], dtype=np.float64)
            self.body_offset_t = t

    def _agl_from_plane(self, plane: np.ndarray) -> float:
        """Height of the body origin above the ground plane (camera frame plane ``n.p + D = 0``)."""
        assert self.camera is not None
        c2b = self.camera.camera_to_body
        body_origin_cam = c2b.R.T @ (-c2b.t)
        return float(plane[:3] @ body_origin_cam + plane[3])

    def _observe_body(self, segs: list[NavSegment], heading: float) -> None:
        chain = chain_segments(segs, np.zeros(2), heading, self.config.link_distance)
        self.body_chain = chain
        self.body_offset = np.zeros(2)
        if chain is None:
            return
        if chain.front_clipped:
            self.body_end_evidence = 0
        else:
            self.body_end_evidence += 1

    # ----------------------------------------------------------------- control
    def _loiter(self, t: float, reason: str) -> NavCommand:
        if self.state is not NavState.LOITERING or self.reason != reason:
            self.events.append((t, NavState.LOITERING.value, reason))
        self.state, self.reason = NavState.LOITERING, reason
        return NavCommand("loiter", self.state, reason=reason, yaw=self.chi_cmd or 0.0)

    def _set_state(self, t: float, state: NavState) -> None:
        if state is not self.state:
            self.events.append((t, state.value, ""))
        self.state, self.reason = state, None

    def _route(self, vehicle: VehicleState) -> tuple[np.ndarray | None, np.ndarray, bool]:
        """(polyline, vehicle position, end confirmed) in the navigation frame."""
        if self.config.frame == "world":
            pos = np.zeros(2) if vehicle.position is None else np.asarray(vehicle.position[:2], dtype=np.float64)
            return self.route.polyline(), pos, self.route.end_confirmed
        chain = self.body_chain
        pts = None if chain is None else chain.points
        return pts, self.body_offset.copy(), self.body_end_evidence >= self.config.end_frames

    def step(self, t: float, vehicle: VehicleState) -> NavCommand:
        """The command for time ``t`` (s) given the vehicle state.

        Order (thesis 6.3): dead-reckoning, the loiter conditions of 6.3.6, then following the
        course (Eq. 6-1..6-4) with turns started at the turn anticipation distance (Eq. 6-6) and
        flown at the rate of turn (Eq. 6-5).
        """
        c = self.config
        dt = self._advance_clock(t, vehicle)
        vz = self._climb()
        loiter = self._loiter_conditions(t, vehicle, vz)
        if loiter is not None:
            return loiter
        chain, pos, end_confirmed = self._route(vehicle)
        if chain is None or len(chain) < 2:
            if self.state is not NavState.SEARCHING:
                self._set_state(t, NavState.SEARCHING)
            return NavCommand("hold", self.state, velocity=np.array([0.0, 0.0, vz]), yaw=vehicle.yaw)
        if self.state is NavState.SEARCHING:
            self._set_state(t, NavState.FOLLOWING)
        world = c.frame == "world"
        if world:
            self.leg = self._leg_index(len(chain))
        ep = select_endpoints(chain, pos, c.cross_follow, segment=self.leg if world else self._body_leg(chain, pos))
        g = self._leg_geometry(ep, pos)
        if self.state is NavState.FOLLOWING and not ep.single and self._next_leg_usable(chain, ep):
            back = self._maybe_start_turn(t, ep, pos, g, vz)
            if back is not None:
                return back
        if self.state is NavState.TURNING and self.chi_target is not None and self.chi_cmd is not None:
            return self._turn(t, dt, vehicle, vz, g["diag"])
        if ep.single and end_confirmed and (g["prox"] <= c.arrive_distance or g["s"] >= g["leg_len"]):
            return self._loiter(t, LoiterReason.END_OF_PIPELINE.value)
        return self._follow(ep.wp_c, ep.wp_t, g["chi_c"], g["e"], g["s"], g["leg_len"], ep.single, vz, g["diag"])

    def _advance_clock(self, t: float, vehicle: VehicleState) -> float:
        """The step ``dt`` (s, clipped to 0..0.5); dead-reckons the body-frame offset and the height above ground."""
        dt = 0.0 if self.last_step_t is None else float(np.clip(t - self.last_step_t, 0.0, 0.5))
        self.last_step_t = t
        if self.config.frame == "body":
            since = dt if self.body_offset_t is None else float(np.clip(t - self.body_offset_t, 0.0, 0.5))
            self.body_offset = self.body_offset + since * np.asarray(vehicle.velocity[:2], dtype=np.float64)
            self.body_offset_t = t
        if self.agl is not None:
            self.agl -= dt * float(vehicle.velocity[2])  # dead-reckon between plane fits
        return dt

    def _loiter_conditions(self, t: float, vehicle: VehicleState, vz: float) -> NavCommand | None:
        """The loiter command when a condition of 6.3.6 holds (most specific first; a ground hold over a
        target comes right after the end of the pipeline), else None (may resume)."""
        c = self.config
        if self.state is NavState.LOITERING and self.reason == LoiterReason.END_OF_PIPELINE.value:
            return self._loiter(t, self.reason)
        while self.hold is not None:
            held = self._hold_step(t, vehicle, vz)
            if held is not None:
                return held
        if self.holds:
            return self._loiter(t, sorted(self.holds)[0])
        if self.sensor_bad_since is not None and t - self.sensor_bad_since >= c.sensor_timeout:
            return self._loiter(t, LoiterReason.SENSOR_BLACKOUT.value)
        if self.last_frame_t is not None and t - self.last_frame_t >= c.frame_timeout:
            return self._loiter(t, LoiterReason.SENSOR_BLACKOUT.value)
        if self.last_seen_t is not None and t - self.last_seen_t >= c.lost_timeout:
            return self._loiter(t, LoiterReason.ENDPOINTS_LOST.value)
        if self.state is NavState.LOITERING:
            if self.good_streak < c.resume_frames:
                return self._loiter(t, self.reason or LoiterReason.ENDPOINTS_LOST.value)
            self._set_state(t, NavState.FOLLOWING)
            self.chi_target = None
        return None

    def _leg_geometry(self, ep: Any, pos: np.ndarray) -> dict[str, Any]:
        """Course angle, its change, turn speed, TAD (Eq. 6-6), proximity, cross/along-track of the current leg (m, rad)."""
        c = self.config
        chi_c = course_angle(ep.wp_c, ep.wp_t)
        d_chi = course_angle_change(ep.wp_c, ep.wp_t, ep.wp_f)
        r = c.speed / c.rate_of_turn
        if c.turn_clearance > 0:
            r = min(r, turn_radius_limit(c.cross_follow, d_chi, c.turn_clearance))
        v_turn = max(min(c.speed, r * c.rate_of_turn), 0.2 * c.speed)
        tad = turn_anticipation_distance(v_turn, c.rate_of_turn, d_chi) if c.anticipate else c.arrive_distance
        prox = proximity_distance(pos, ep.wp_t)
        e, s = cross_track(pos, ep.wp_c, ep.wp_t)
        diag = dict(leg=ep.segment, wp_c=ep.wp_c, wp_t=ep.wp_t, wp_f=ep.wp_f, d_chi=d_chi, tad=tad,
                    proximity=prox, cross_track=e)
        return {"chi_c": chi_c, "d_chi": d_chi, "v_turn": v_turn, "tad": tad, "prox": prox, "e": e, "s": s,
                "leg_len": float(np.linalg.norm(ep.wp_t - ep.wp_c)), "diag": diag}

    def _maybe_start_turn(self, t: float, ep: Any, pos: np.ndarray, g: dict[str, Any], vz: float) -> NavCommand | None:
        """Start the turn onto the next leg when it is due; a command back to the turn point if overshot.

        Eq. 6-6 proximity <= TAD, or (guard) the along-track position has reached the turn point:
        a vehicle displaced sideways by more than the TAD would otherwise never satisfy the
        proximity test and fly on past the corner.
        """
        c = self.config
        turn_at = g["leg_len"] - (g["tad"] if c.anticipate else 0.0)
        passed = g["s"] >= turn_at
        back = self._back_to_turn(ep.wp_c, ep.wp_t, pos, g["chi_c"], g["d_chi"], g["s"] - turn_at, turn_at, vz,
                                  g["diag"])
        if back is not None:
            return back
        if g["prox"] <= g["tad"] or passed:
            self.chi_cmd = g["chi_c"] if self.chi_cmd is None else self.chi_cmd
            self.chi_target = course_angle(ep.wp_t, ep.wp_f)
            self.turn_speed = g["v_turn"]
            if c.frame == "world":
                self.leg += 1
                self.leg_id = self.route.order[self.leg] if self.leg < len(self.route.order) else None
            self._set_state(t, NavState.TURNING)
        return None

    def _turn(self, t: float, dt: float, vehicle: VehicleState, vz: float, diag: dict[str, Any]) -> NavCommand:
        """One step of the turn at the rate of turn (Eq. 6-5); back to following when on the new course."""
        c = self.config
        err = float(wrap_angle(self.chi_target - self.chi_cmd))
        self.chi_cmd = float(wrap_angle(self.chi_cmd + np.clip(err, -c.rate_of_turn * dt, c.rate_of_turn * dt)))
        if abs(float(wrap_angle(self.chi_target - self.chi_cmd))) <= c.turn_done:
            self.chi_cmd = self.chi_target
            self._set_state(t, NavState.FOLLOWING)
            return self._after_turn(vehicle, vz)
        v = self.turn_speed * np.array([math.cos(self.chi_cmd), math.sin(self.chi_cmd), 0.0])
        v[2] = vz
        return NavCommand("velocity", self.state, velocity=v, yaw=self.chi_cmd, course=self.chi_cmd, **diag)

    @staticmethod
    def _next_leg_usable(chain: np.ndarray, ep: Any) -> bool:
        """False while the next course leg runs against its pipe segment (a short first glimpse of it).

        The course's next leg goes from the corner intersection to the offset of the next
        segment's far end; while less of that segment is known than the intersection cuts
        off (``R tan(d_chi / 2)``), the leg points backwards and a turn onto it would turn
        the wrong way round. Wait for the map to grow (the camera sees more every frame).
        """
        k = int(ep.segment)
        if k + 2 >= len(chain):
            return True
        pipe_next = np.asarray(chain[k + 2], dtype=np.float64) - chain[k + 1]
        course_next = np.asarray(ep.wp_f, dtype=np.float64) - ep.wp_t
        return float(pipe_next @ course_next) > 0.0

    def _back_to_turn(self, wp_c: np.ndarray, wp_t: np.ndarray, pos: np.ndarray, chi_c: float, d_chi: float,
                      late: float, turn_at: float, vz: float, diag: dict) -> NavCommand | None:
        """A bend towards the course side seen too late: fly back to the turn's start first, or None.

        The camera sees a bend only ``F`` (the forward half-footprint, ~0.39 m at the rig's
        1 m) ahead, but the offset course's TAD arc starts ``(R + r) tan(d_chi / 2)`` before the
        pipe's corner (Eq. 6-5 plus the offset intersection), so a sharp bend towards the
        offset side (right turns for a right offset) can appear after the arc should have
        begun. Starting the same arc ``late`` metres further along puts the vehicle ``late *
        sin(d_chi)`` towards the next pipe leg; beyond ``R - turn_clearance`` it would fly
        over the pipe. Then the multirotor flies back along the leg (heading kept, the camera
        on the pipe) to the arc's start ``turn_at`` (m along the leg from ``wp_c``) and turns
        there. Not in the thesis, whose 6.3 law assumes the bend is seen in time.
        """
        c = self.config
        inside = d_chi * c.cross_follow > 0
        limit = max(abs(c.cross_follow) - c.turn_clearance, 0.0) / max(abs(math.sin(d_chi)), 1e-3)
        start = c.arrive_distance if self.backing else max(limit, c.arrive_distance)  # once started: all the way
        backing = bool(inside and late > start)
        self.back_ups += int(backing and not self.backing)
        self.backing = backing
        if not backing:
            return None
        u = (np.asarray(wp_t, dtype=np.float64) - wp_c) / max(float(np.linalg.norm(wp_t - wp_c)), 1e-9)
        to = np.asarray(wp_c, dtype=np.float64) + turn_at * u - pos
        dist = float(np.linalg.norm(to))
        speed = min(c.speed, c.stop_gain * dist)
        v = np.array([*(speed * to / max(dist, 1e-9)), vz])
        return NavCommand("velocity", self.state, velocity=v, yaw=chi_c, course=math.atan2(to[1], to[0]), **diag)

    def _leg_index(self, n_points: int) -> int:
        """Index of the active leg in the route polyline (follows its map segment if the route grew backwards)."""
        order = self.route.order
        if self.leg_id is not None and self.leg_id in order:
            self.leg = order.index(self.leg_id)
        self.leg = int(np.clip(self.leg, 0, n_points - 2))
        if self.leg < len(order):
            self.leg_id = order[self.leg]
        return self.leg

    def _body_leg(self, chain: np.ndarray, pos: np.ndarray) -> int:
        """Body mode: the current segment is the nearest one among those within 45 deg of the
        commanded course (right after a turn the old segment can still be the nearest)."""
        a, b = chain[:-1], chain[1:]
        ab = b - a
        L2 = np.maximum((ab * ab).sum(axis=1), 1e-18)
        s = np.clip(((pos - a) * ab).sum(axis=1) / L2, 0.0, 1.0)
        dist = np.linalg.norm(a + s[:, None] * ab - pos, axis=1)
        if self.chi_cmd is not None:
            chi = np.arctan2(ab[:, 1], ab[:, 0])
            aligned = np.abs(wrap_angle(chi - self.chi_cmd)) <= math.radians(45.0)
            if aligned.any():
                dist = np.where(aligned, dist, np.inf)
        return int(np.argmin(dist))

    def _after_turn(self, vehicle: VehicleState, vz: float) -> NavCommand:
        """Re-evaluate after a turn has just finished (the active leg changed)."""
        chain, pos, end_confirmed = self._route(vehicle)
        assert chain is not None
        ep = select_endpoints(chain, pos, self.config.cross_follow,
                              segment=self.leg if self.config.frame == "world" else self._body_leg(chain, pos))
        chi_c = course_angle(ep.wp_c, ep.wp_t)
        e, s = cross_track(pos, ep.wp_c, ep.wp_t)
        leg_len = float(np.linalg.norm(ep.wp_t - ep.wp_c))
        diag = dict(leg=ep.segment, wp_c=ep.wp_c, wp_t=ep.wp_t, wp_f=ep.wp_f,
                    d_chi=course_angle_change(ep.wp_c, ep.wp_t, ep.wp_f), tad=None,
                    proximity=proximity_distance(pos, ep.wp_t), cross_track=e)
        return self._follow(ep.wp_c, ep.wp_t, chi_c, e, s, leg_len, ep.single, vz, diag)

    def _follow(self, wp_c: np.ndarray, wp_t: np.ndarray, chi_c: float, e: float, s: float, leg_len: float,
                last_leg: bool, vz: float, diag: dict) -> NavCommand:
        c = self.config
        speed = c.speed
        if last_leg:
            speed = float(np.clip(c.stop_gain * (leg_len - s), 0.0, c.speed))
        chi_d = heading_demand(chi_c, e, c.lookahead)
        self.chi_cmd = chi_c
        v = np.array([speed * math.cos(chi_d), speed * math.sin(chi_d), vz])
        if speed < c.speed:
            # slowing down at the end: keep the full cross-track authority (-V sin(atan(e / L)))
            # -- scaled by the along speed, a steady crosswind would hold the vehicle off the course
            # short of the end, where neither the arrival nor the along-track test ever fires
            u = np.array([math.cos(chi_c), math.sin(chi_c)])
            n = np.array([-math.sin(chi_c), math.cos(chi_c)])
            delta = math.atan2(e, c.lookahead)
            v[:2] = speed * math.cos(delta) * u - c.speed * math.sin(delta) * n
        if speed < 1e-3:
            # stopped at the end of the known route: close the cross-track error sideways
            n = np.array([-math.sin(chi_c), math.cos(chi_c)])
            v[:2] = -np.clip(e / c.lookahead * c.speed, -c.speed, c.speed) * n
        return NavCommand("velocity", self.state, velocity=v, yaw=chi_c, course=chi_d, **diag)

    def _climb(self) -> float:
        """Down velocity (m/s, NED) that holds ``altitude`` above the ground plane."""
        if self.agl is None:
            return 0.0
        c = self.config
        return float(np.clip(c.altitude_gain * (self.agl - c.altitude), -c.max_climb, c.max_climb))
