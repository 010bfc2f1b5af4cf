"""Recorded flights of the phases around pipeline following: take-off, loiter, RTL, landing and
the hover at the end of the pipe (issue 20: alerts must be right in every phase, not only while
following, and ``gcs evaluate`` scores each).

The vehicle is flown by the simulated autopilot's own dynamics and mode logic
(:class:`onboard.sim.autopilot.SimAutopilot`, stepped offline at 100 Hz, no sockets), from the
points the closed-loop demo uses: the start of the course (``start_along`` m along its first
leg, ``trajectory.offset`` to the right of the pipe, as :mod:`onboard.navigation.closed_loop`)
and the end of the pipe (where the navigator holds). Phases (times in the autopilot's units):

``takeoff``  on the ground 1 s, GUIDED take-off to the scenario's altitude, hover 4 s
``loiter``   following the first leg at 0.1 m/s, LOITER over the in-ROW excavator: 12 s, gusts
``rtl``      at the end of the pipe, RTL: climb to RTL_ALT, return to home, land (~15 s)
``land``     at the end of the pipe, LAND (descent at LAND_SPEED to the ground)
``hover-end`` LOITER at the end of the pipe for 20 s, gusts

Every frame's labels carry ``"phase": NAME`` and the autopilot mode (``labels.jsonl``), so a
recording can be scored per phase. ``python -m onboard.sim record --scenario flight5 --phase rtl
--out DIR`` (or ``--scenario flight5-rtl``) writes one.
"""

from __future__ import annotations

import json
import logging
import math
import time
from pathlib import Path

import numpy as np

from onboard.dataset import FlightWriter
from onboard.sim.autopilot import GUIDED, LAND, LOITER, RTL, SimAutopilot, VehicleParams
from onboard.sim.scenarios import Scenario, get_scenario
from onboard.sim.source import SimSource
from onboard.sim.trajectory import VehicleState

__all__ = ["PHASES", "phase_states", "record_phase", "split_phase"]

log = logging.getLogger(__name__)

PHASES = ("takeoff", "loiter", "rtl", "land", "hover-end")
#: the closed-loop runner's defaults (onboard.navigation.closed_loop.FlightConfig)
START_ALONG = 0.15
FOLLOW_SPEED = 0.10
#: gust acceleration (m/s^2) of the hovering phases: a position hold that wanders a few cm
GUST_SIGMA = 0.15
RATE_HZ = 100.0


def split_phase(name: str) -> tuple[str, str | None]:
    """``"flight5-rtl"`` -> ``("flight5", "rtl")``; a name without a phase suffix -> ``(name, None)``."""
    for p in PHASES:
        if name.endswith("-" + p):
            return name[: -len(p) - 1], p
    return name, None


def _course_points(sc: Scenario) -> tuple[np.ndarray, float, np.ndarray, float]:
    """(start N/E, start course rad, end N/E, end course rad) of the course ``offset`` right of the pipe."""
    from onboard.navigation.course import offset_course

    route = np.asarray(sc.default_route(), dtype=np.float64)
    course = offset_course(route, float(sc.trajectory.offset))
    d0 = course[1] - course[0]
    d1 = course[-1] - course[-2]
    u0 = d0 / np.linalg.norm(d0)
    return (course[0] + START_ALONG * u0, math.atan2(u0[1], u0[0]), course[-1], math.atan2(d1[1], d1[0]))


def _excavator_hold(sc: Scenario, start: np.ndarray, course: float) -> float:
    """Metres along the first leg to the point abeam the first in-ROW excavator (else 0.5 m)."""
    u = np.array([math.cos(course), math.sin(course)])
    along = [float(np.dot(np.array([o.x, o.y]) - start, u)) for o in sc.scene.objects if o.kind == "excavator"]
    ahead = [a for a in along if a > 0.1]
    return min(ahead) if ahead else 0.5


class _Flight:
    """The autopilot stepped offline; :meth:`run` samples the vehicle state every ``1/fps`` s."""

    def __init__(self, start: np.ndarray, yaw: float, altitude: float, fps: float, wind: float, seed: int,
                 airborne: bool):
        self.ap = SimAutopilot(start=(float(start[0]), float(start[1])), start_yaw=yaw,
                               params=VehicleParams(wind_sigma=wind, seed=seed))
        self.fps = fps
        self.t = 0.0
        self.states: list[tuple[VehicleState, str]] = []
        self.ap.arm(True)
        if airborne:
            self.ap.vehicle.position = np.array([start[0], start[1], -altitude])
            self.ap.set_mode(LOITER)

    def run(self, seconds: float, until=None) -> None:  # noqa: ANN001 - predicate on the autopilot
        dt = 1.0 / RATE_HZ
        n_steps = int(round(RATE_HZ / self.fps))
        end = self.t + seconds
        k = 0
        while self.t < end - 1e-9 and not (until is not None and until(self.ap)):
            if k % n_steps == 0:
                v = self.ap.vehicle
                roll, pitch = v.roll_pitch
                self.states.append((VehicleState(self.t, v.position.copy(), roll, pitch, v.yaw),
                                    {4: "GUIDED", 5: "LOITER", 6: "RTL", 9: "LAND"}.get(self.ap.mode, "?")))
            if self.ap.mode == GUIDED and self.ap.takeoff_alt is None and self.ap.vel_target_t > -1e8:
                self.ap.vel_target_t = self.ap.now()  # a companion streaming its velocity target
            self.ap.step(dt)
            self.t += dt
            k += 1


def phase_states(scenario: Scenario, phase: str, seed: int = 0, fps: float = 15.0) -> list[tuple[VehicleState, str]]:
    """The vehicle states (and autopilot mode) of ``phase`` over ``scenario``, every ``1/fps`` s."""
    if phase not in PHASES:
        raise ValueError(f"unknown phase {phase!r} (known: {', '.join(PHASES)})")
    if not scenario.scene.pipelines:
        raise ValueError(f"scenario {scenario.name}: no pipeline, so no course to fly phases on")
    start, c0, end, c1 = _course_points(scenario)
    alt = float(scenario.trajectory.altitude)
    if phase == "takeoff":
        f = _Flight(start, c0, alt, fps, 0.0, seed, airborne=False)
        f.run(1.0)
        f.ap.takeoff_alt = alt
        f.run(8.0, until=lambda ap: ap.takeoff_alt is None)
        f.run(4.0)
    elif phase == "loiter":
        f = _Flight(start, c0, alt, fps, GUST_SIGMA, seed, airborne=True)
        u = np.array([math.cos(c0), math.sin(c0), 0.0])
        f.ap.set_mode(GUIDED)
        f.ap.vel_target, f.ap.yaw_target = FOLLOW_SPEED * u, c0
        f.ap.vehicle.velocity = FOLLOW_SPEED * u
        f.ap.vel_target_t = 0.0
        f.run(_excavator_hold(scenario, start, c0) / FOLLOW_SPEED)
        f.ap.set_mode(LOITER)
        f.run(12.0)
    elif phase in ("rtl", "land"):
        f = _Flight(end, c1, alt, fps, 0.0, seed, airborne=True)
        f.ap.home = np.array([start[0], start[1], 0.0])
        f.run(1.0)
        f.ap.set_mode(RTL if phase == "rtl" else LAND)
        f.run(40.0, until=lambda ap: not ap.armed)
        f.run(1.0)
    else:  # hover-end
        f = _Flight(end, c1, alt, fps, GUST_SIGMA, seed, airborne=True)
        f.run(20.0)
    return f.states


def record_phase(scenario: str | Scenario, phase: str, out: str | Path, seed: int = 0, fps: float = 15.0,
                 log_every: int = 50, rgb_ext: str = ".png", **opts) -> Path:
    """Render ``phase`` of ``scenario`` into ``out`` (the layout of :func:`onboard.sim.record.record_flight`);
    every label line gets ``phase`` and ``mode``. ``opts`` go to :class:`SimSource` (e.g. ``resolution``)."""
    sc = scenario if isinstance(scenario, Scenario) else get_scenario(scenario, seed)
    states = phase_states(sc, phase, seed, fps)
    src = SimSource(sc, seed=seed, frames=len(states), pose_provider=lambda t: None, **opts)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    doc = sc.model_dump(mode="json")
    doc["phase"] = {"name": phase, "fps": fps, "frames": len(states)}
    (out / "scenario.json").write_text(json.dumps(doc, indent=1) + "\n")
    t0 = time.perf_counter()
    with FlightWriter(out, src.camera, src.mission, rgb_ext=rgb_ext) as writer:
        for i, (st, mode) in enumerate(states):
            frame = src.sim.render_vehicle(st, i, labels=True)
            assert frame.truth is not None
            frame.truth.update(phase=phase, mode=mode)
            writer.write(frame, frame.truth)
            if log_every and (i + 1) % log_every == 0:
                log.info("%s %s: %d/%d frames (%.1f frames/s)", sc.name, phase, i + 1, len(states),
                         (i + 1) / (time.perf_counter() - t0))
    log.info("%s %s: wrote %d frames to %s", sc.name, phase, len(states), out)
    return out
