"""Deterministic in-process flight: navigator + perception + the simulated vehicle's kinematics, no MAVLink.

The closed loop of :mod:`onboard.navigation.closed_loop` runs in real time over UDP; this one
steps the same :class:`~onboard.sim.autopilot.VehicleModel` (GUIDED velocity + yaw, LOITER
hold) in simulated time, so a flight is repeatable and runs as fast as the renderer and the
detector allow. Used by tests, the benchmark and for debugging the navigator.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from onboard.navigation.course import offset_course
from onboard.navigation.navigator import LoiterReason, Navigator, NavigatorConfig, NavState, VehicleState
from onboard.perception.types import PipelineDetection
from onboard.sim.autopilot import VehicleModel, VehicleParams
from onboard.sources.base import Frame

__all__ = ["LockstepResult", "lockstep_flight"]


@dataclass
class LockstepResult:
    """Samples at the control rate: ``track`` ``(M, 3)`` = (t, north, east); ``states``; per-frame rows."""

    completed: bool
    track: np.ndarray
    states: list[str]
    rows: list[dict[str, Any]] = field(default_factory=list)
    navigator: Navigator | None = None


def lockstep_flight(feed: Any, detect: Callable[[Frame], PipelineDetection], config: NavigatorConfig,
                    start_along: float = 0.15, control_dt: float = 0.05, frame_every: int = 2,
                    max_time: float = 120.0, end_hold: float = 1.0, blackouts: list[tuple[float, float]] | None = None,
                    params: VehicleParams | None = None, latency: float = 0.0, frame_drop: float = 0.0,
                    latency_compensation: bool = True, seed: int = 0, dynamics: str = "kinematic") -> LockstepResult:
    """Fly ``feed.route`` from a hover at the start of the desired course; returns the samples.

    ``frame_every`` control steps per perception frame (2 at 0.05 s = 10 Hz). Blackouts
    ``(start, duration)`` zero the depth images. Weather and autopilot lag are in ``params``
    (wind_speed, gust, response_tau); ``latency`` (s) delays each detection from its capture
    to the navigator, ``frame_drop`` loses frames at random (``seed``), and without
    ``latency_compensation`` a detection is paired with the vehicle state at its delivery.
    ``dynamics="jsbsim"`` flies JSBSim's F450 (:class:`~onboard.navigation.jsbsim_plant.F450Plant`)
    instead of the point-mass model.
    """
    veh = _start_vehicle(feed, config, start_along, params, dynamics)
    nav = Navigator(config, feed.camera)
    track, states, rows = [], [], []
    hold: np.ndarray | None = None
    end_t: float | None = None
    completed = False
    k = 0
    t = 0.0
    rng = np.random.default_rng(seed + 104729)
    pending: list[tuple[float, VehicleState, PipelineDetection, bool]] = []
    while t < max_time:
        roll, pitch = veh.roll_pitch
        vs = VehicleState(t=t, yaw=veh.yaw, position=veh.position.copy(), velocity=veh.velocity.copy(), roll=roll,
                          pitch=pitch)
        if k % frame_every == 0:
            blackout = any(s <= t < s + d for s, d in blackouts or [])
            row = _perceive(feed, detect, vs, k // frame_every, blackout, frame_drop, rng, pending, nav)
            rows.append(row)
        _deliver(pending, t, latency, latency_compensation, nav, vs)
        cmd = nav.step(t, vs)
        hold = _actuate(veh, cmd, hold, control_dt)
        if cmd.kind == "loiter" and cmd.reason == LoiterReason.END_OF_PIPELINE.value:
            end_t = t if end_t is None else end_t
            if t - end_t >= end_hold:
                completed = True
                break
        track.append((t, veh.position[0], veh.position[1]))
        states.append(nav.state.value if nav.state is not NavState.LOITERING else f"loitering:{nav.reason}")
        t += control_dt
        k += 1
    return LockstepResult(completed, np.array(track), states, rows, nav)


def _start_vehicle(feed: Any, config: NavigatorConfig, start_along: float, params: VehicleParams | None,
                   dynamics: str) -> Any:
    """The vehicle hovering ``start_along`` metres down the desired course, heading along it, at the mission altitude."""
    route = np.asarray(feed.route, dtype=np.float64)
    course = offset_course(route, config.cross_follow)
    u = (course[1] - course[0]) / np.linalg.norm(course[1] - course[0])
    if dynamics == "jsbsim":
        from onboard.navigation.jsbsim_plant import F450Plant

        veh: Any = F450Plant(params or VehicleParams())
    else:
        veh = VehicleModel(params or VehicleParams())
    p0 = course[0] + start_along * u
    veh.position = np.array([p0[0], p0[1], -config.altitude])
    veh.yaw = math.atan2(u[1], u[0])
    return veh


def _perceive(feed: Any, detect: Callable[[Frame], PipelineDetection], vs: VehicleState, index: int, blackout: bool,
              frame_drop: float, rng: np.random.Generator, pending: list, nav: Navigator) -> dict[str, Any]:
    """Render and detect frame ``index`` at state ``vs``; queue it for delivery unless dropped; its log row."""
    frame = feed.render(vs, index)
    if blackout:
        frame.depth = np.zeros_like(frame.depth)
    det = detect(frame)
    ok = np.count_nonzero(frame.depth) >= 0.05 * frame.depth.size
    dropped = frame_drop > 0 and rng.random() < frame_drop
    if not dropped:
        pending.append((vs.t, vs, det, bool(ok)))
    return {"t": vs.t, "frame": index, "detected": det.pipeline, "segments": det.segments,
            "visible": None if frame.truth is None else frame.truth.get("pipeline"),
            "state": nav.state.value, "blackout": blackout, "position": vs.position, "vehicle": vs,
            "detection": det, "truth": frame.truth, "dropped": dropped}


def _deliver(pending: list, t: float, latency: float, compensate: bool, nav: Navigator, vs: VehicleState) -> None:
    """Hand the navigator every queued detection whose ``latency`` (s) has passed at time ``t``.

    With ``compensate`` a detection is paired with the state at its capture, else with ``vs`` (now).
    """
    while pending and pending[0][0] + latency <= t + 1e-9:
        tc, vc, det_c, ok_c = pending.pop(0)
        if compensate:
            nav.observe(t, det_c, vc, ok_c, captured_t=tc)
        else:
            nav.observe(t, det_c, vs, ok_c)


def _actuate(veh: Any, cmd: Any, hold: np.ndarray | None, control_dt: float) -> np.ndarray | None:
    """Step the vehicle on ``cmd``; a loiter holds the point where it can stop. Returns that hold point or None."""
    if cmd.kind == "loiter":
        if hold is None:
            a = veh.params.max_accel
            hold = veh.position + veh.velocity * np.abs(veh.velocity) / (2 * a)
        target = veh.params.position_gain * (hold - veh.position)
        veh.step(control_dt, target, None, 0.0)
        return hold
    vel = cmd.velocity if cmd.kind == "velocity" else np.array([0.0, 0.0, cmd.velocity[2]])
    veh.step(control_dt, vel, cmd.yaw, None)
    return None

