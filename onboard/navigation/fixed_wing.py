"""Fixed-wing check of the navigator (thesis 6.5): TAD turns against switching at arrival.

A kinematic fixed-wing at 15 m/s and 100 m (the Piper Cub of thesis 6.2) with coordinated
turns, ``psi_dot = g tan(phi) / V``, bank limited to +-60 deg and a first-order roll response
with a roll-rate limit and a heading-hold loop (bank = coordinated-turn feed-forward of the demanded
heading rate + proportional heading error), flies a predefined 10-waypoint route A...J with the same
:class:`~onboard.navigation.navigator.Navigator` that follows the pipe (a fixed route map,
cross-follow 0: the waypoints are the course). The heading demand is the direction of the
navigator's velocity command; the heading-hold loop turns it into a bank demand. At J the
aircraft loiters by Eq. 6-7: the heading demand grows by ``loiter_rate`` (5 deg/s, the
thesis's "5 x sample time") every step, i.e. a steady banked circle.

``anticipate=False`` switches legs only on arrival at (or passing) the waypoint; the report
compares the peak and RMS cross-track error (distance to the route polyline) of both.

    python -m onboard.navigation.fixed_wing --out out/fixed_wing
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from onboard.navigation.course import wrap_angle
from onboard.navigation.navigator import LoiterReason, Navigator, NavigatorConfig, VehicleState
from onboard.navigation.route import RouteMap

__all__ = ["FixedWingParams", "ROUTE_AJ", "compare", "fly_fixed_wing", "main"]

G = 9.80665


def _route_from_headings(lengths: list[float], headings_deg: list[float]) -> np.ndarray:
    pts = [np.zeros(2)]
    for L, h in zip(lengths, headings_deg, strict=True):
        a = math.radians(h)
        pts.append(pts[-1] + L * np.array([math.cos(a), math.sin(a)]))
    return np.array(pts)


#: Waypoints A...J (north, east), m: turns of 60, 60, -75, -75, -60, 70, 90 and -60 degrees.
ROUTE_AJ = _route_from_headings([800, 700, 900, 600, 800, 700, 900, 700, 800], [0, 60, 120, 45, -30, -90, -20, 70, 10])


@dataclass
class FixedWingParams:
    """Kinematic fixed-wing: speed m/s, altitude m, bank limit and roll dynamics (radians, s)."""

    speed: float = 15.0
    altitude: float = 100.0
    max_bank: float = math.radians(60.0)
    roll_tau: float = 0.5
    max_roll_rate: float = math.radians(60.0)
    heading_gain: float = 2.0  # bank demand per heading error, rad/rad
    loiter_rate: float = math.radians(5.0)  # Eq. 6-7 heading increment, rad/s
    dt: float = 0.05

    @property
    def max_turn_rate(self) -> float:
        return G * math.tan(self.max_bank) / self.speed


#: JSBSim J3Cub: 25 m/s (49 kt, cruise of the Cub well above its ~17 m/s stall) at 100 m, bank limit 30 deg.
JSBSIM_PARAMS = FixedWingParams(speed=25.0, altitude=100.0, max_bank=math.radians(30.0))


def fly_fixed_wing(route: np.ndarray = ROUTE_AJ, anticipate: bool = True, params: FixedWingParams | None = None,
                   loiter_time: float = 120.0, average_turn_fraction: float = 0.7,
                   dynamics: str = "kinematic") -> dict[str, Any]:
    """Fly ``route`` (N, 2) from its first waypoint on its first course; returns samples and metrics.

    The navigator's rate of turn (Eq. 6-5) is ``average_turn_fraction`` of the rate at the
    bank limit (the thesis's look-up of the average rate, which is below the maximum because
    of the roll-in and roll-out). ``dynamics``: ``"kinematic"`` (this module's coordinated-turn
    model) or ``"jsbsim"`` (the J3Cub of :class:`onboard.navigation.jsbsim_plant.J3CubPlant`,
    default parameters :data:`JSBSIM_PARAMS`).
    """
    if dynamics not in ("kinematic", "jsbsim"):
        raise ValueError(f"dynamics must be kinematic or jsbsim, got {dynamics!r}")
    p = params or (JSBSIM_PARAMS if dynamics == "jsbsim" else FixedWingParams())
    route = np.asarray(route, dtype=np.float64)
    rate = average_turn_fraction * p.max_turn_rate
    cfg = NavigatorConfig(speed=p.speed, cross_follow=0.0, rate_of_turn=rate, anticipate=anticipate,
                          arrive_distance=2.0, lookahead=4.0 * p.speed, turn_clearance=0.0, stop_gain=1e6,
                          lost_timeout=1e9, frame_timeout=1e9)
    nav = Navigator(cfg, route=RouteMap.from_polyline(route, end_confirmed=True))
    plane = _Plane.start(route, p, dynamics)
    psi_d, psi_d_prev, rate_ff, t = plane.psi, None, 0.0, 0.0
    samples: list[tuple[float, float, float, float, float, str]] = []
    loiter_t: float | None = None
    t_max = 3.0 * float(np.linalg.norm(np.diff(route, axis=0), axis=1).sum()) / p.speed + loiter_time
    while t < t_max:
        cmd = nav.step(t, plane.state(t))
        if cmd.kind == "loiter":
            if loiter_t is None:
                loiter_t, psi_d = t, plane.psi
            psi_d = float(wrap_angle(psi_d + p.loiter_rate * p.dt))  # Eq. 6-7
            if t - loiter_t >= loiter_time:
                break
        else:
            psi_d = math.atan2(cmd.velocity[1], cmd.velocity[0])
        # heading hold: bank for the demanded turn rate (coordinated-turn feed-forward) + P on the error
        rate_d = float(wrap_angle(psi_d - psi_d_prev)) / p.dt if psi_d_prev is not None else 0.0
        rate_ff = 0.8 * rate_ff + 0.2 * float(np.clip(rate_d, -p.max_turn_rate, p.max_turn_rate))
        psi_d_prev = psi_d
        plane.step(psi_d, rate_ff)
        samples.append((t, plane.pos[0], plane.pos[1], plane.psi, plane.phi, cmd.state.value))
        t += p.dt
    reached = loiter_t is not None and nav.reason == LoiterReason.END_OF_PIPELINE.value
    out = _flight_metrics(np.array([s[:5] for s in samples]), route, loiter_t, t, rate, p, plane.heights, dynamics)
    return {"anticipate": anticipate, "reached_J": reached, **out}


@dataclass
class _Plane:
    """The aircraft's horizontal state (NED north/east m, heading and bank rad) and its dynamics.

    ``plant`` is the JSBSim J3Cub when flying ``dynamics="jsbsim"``, else None: the kinematic
    coordinated-turn model with first-order roll response (``roll_tau``, ``max_roll_rate``).
    """

    p: FixedWingParams
    pos: np.ndarray
    psi: float
    phi: float = 0.0
    plant: Any = None
    heights: list[float] = field(default_factory=list)

    @classmethod
    def start(cls, route: np.ndarray, p: FixedWingParams, dynamics: str) -> _Plane:
        """At the route's first waypoint on its first course, wings level."""
        d0 = route[1] - route[0]
        plane = cls(p, route[0].astype(np.float64).copy(), math.atan2(d0[1], d0[0]))
        if dynamics == "jsbsim":
            from onboard.navigation.jsbsim_plant import J3CubPlant

            plane.plant = J3CubPlant(plane.pos, plane.psi, p.altitude, p.speed, p.max_bank)
        return plane

    def state(self, t: float) -> VehicleState:
        p, psi = self.p, self.psi
        return VehicleState(t=t, yaw=psi, position=np.array([self.pos[0], self.pos[1], -p.altitude]),
                            velocity=np.array([p.speed * math.cos(psi), p.speed * math.sin(psi), 0.0]), roll=self.phi)

    def step(self, psi_d: float, rate_ff: float) -> None:
        """Advance ``dt`` toward heading ``psi_d`` with turn-rate feed-forward ``rate_ff`` (rad/s)."""
        p = self.p
        if self.plant is not None:
            st = self.plant.step(p.dt, psi_d, rate_ff)
            self.pos, self.psi, self.phi = np.array([st["north"], st["east"]]), st["psi"], st["phi"]
            self.heights.append(st["height"])
            return
        phi_ff = math.atan(p.speed * rate_ff / G)
        phi_d = float(np.clip(phi_ff + p.heading_gain * wrap_angle(psi_d - self.psi), -p.max_bank, p.max_bank))
        phi = self.phi + float(np.clip((phi_d - self.phi) / p.roll_tau, -p.max_roll_rate, p.max_roll_rate)) * p.dt
        self.phi = float(np.clip(phi, -p.max_bank, p.max_bank))
        self.psi = float(wrap_angle(self.psi + G * math.tan(self.phi) / p.speed * p.dt))
        self.pos += p.speed * p.dt * np.array([math.cos(self.psi), math.sin(self.psi)])


def _flight_metrics(arr: np.ndarray, route: np.ndarray, loiter_t: float | None, t_end: float, rate: float,
                    p: FixedWingParams, heights: list[float], dynamics: str) -> dict[str, Any]:
    """Cross-track figures (m) on the route part of ``arr`` (rows t, north, east, psi, phi) and the flight's limits."""
    on_route = arr[:, 0] < (loiter_t if loiter_t is not None else np.inf)
    xr = _distance_to_polyline(arr[:, 1:3], route)[on_route]
    return {
        "route_time_s": round(float(loiter_t if loiter_t is not None else t_end), 1),
        "cross_track_max_m": round(float(xr.max()), 2),
        "cross_track_rms_m": round(float(np.sqrt(np.mean(xr ** 2))), 2),
        "per_turn_max_m": [round(float(v), 2) for v in _per_turn_peaks(arr[on_route, 1:3], xr, route)],
        "max_bank_deg": round(math.degrees(float(np.abs(arr[:, 4]).max())), 1),
        "rate_of_turn_dps": round(math.degrees(rate), 1),
        "dynamics": dynamics, "speed_mps": p.speed, "altitude_m": p.altitude,
        "max_bank_limit_deg": round(math.degrees(p.max_bank), 1),
        "height_range_m": [round(min(heights), 1), round(max(heights), 1)] if heights else None,
        "track": arr,
        "on_route": on_route,
    }


def _distance_to_polyline(points: np.ndarray, route: np.ndarray) -> np.ndarray:
    a, b = route[:-1], route[1:]
    ab = b - a
    L2 = (ab * ab).sum(axis=1)
    w = points[:, None, :] - a[None]
    s = np.clip(np.einsum("mkj,kj->mk", w, ab) / L2, 0.0, 1.0)
    foot = a[None] + s[..., None] * ab[None]
    return np.linalg.norm(points[:, None, :] - foot, axis=2).min(axis=1)


def _per_turn_peaks(points: np.ndarray, xt: np.ndarray, route: np.ndarray) -> list[float]:
    """Peak cross-track error near each interior waypoint (the closest samples to it)."""
    peaks = []
    for i in range(1, len(route) - 1):
        d = np.linalg.norm(points - route[i], axis=1)
        near = d < 0.5 * min(np.linalg.norm(route[i] - route[i - 1]), np.linalg.norm(route[i + 1] - route[i]))
        peaks.append(float(xt[near].max()) if near.any() else float("nan"))
    return peaks


def compare(params: FixedWingParams | None = None, dynamics: str = "kinematic", loiter_time: float = 120.0
            ) -> dict[str, Any]:
    """Both runs and the peak cross-track ratio (no anticipation / TAD)."""
    tad = fly_fixed_wing(anticipate=True, params=params, dynamics=dynamics, loiter_time=loiter_time)
    arr = fly_fixed_wing(anticipate=False, params=params, dynamics=dynamics, loiter_time=loiter_time)
    return {"tad": tad, "arrival": arr,
            "peak_ratio": round(arr["cross_track_max_m"] / max(tad["cross_track_max_m"], 1e-9), 2)}


def _plot(path: Path, res: dict[str, Any]) -> None:
    import cv2

    from onboard.navigation.report import draw_course_plot

    tracks = [res["tad"]["track"][:, 1:3], res["arrival"]["track"][:, 1:3]]
    draw_course_plot(path, ROUTE_AJ, 0.0, tracks[0], [(ROUTE_AJ[-1][0], ROUTE_AJ[-1][1], "loiter at J")],
                     title="fixed wing A-J: TAD turns (blue), arrival switching (orange)", size=1000)
    img = cv2.imread(str(path))
    allp = np.concatenate([ROUTE_AJ, tracks[0], tracks[1]])
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    span = float(max(hi - lo)) * 1.1
    centre = 0.5 * (lo + hi)
    scale = (1000 - 120) / span
    pts = np.column_stack([(tracks[1][:, 1] - centre[1]) * scale + 500, 500 - (tracks[1][:, 0] - centre[0]) * scale])
    cv2.polylines(img, [np.round(pts).astype(np.int32)], False, (0, 140, 255), 1, cv2.LINE_AA)
    cv2.imwrite(str(path), img)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m onboard.navigation.fixed_wing", description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=None, help="directory for fixed_wing.json and fixed_wing.png")
    ap.add_argument("--dynamics", choices=("kinematic", "jsbsim"), default="kinematic",
                    help="kinematic coordinated-turn model (default) or JSBSim's J3Cub (needs jsbsim, in the dev extra)")
    args = ap.parse_args(argv)
    try:
        res = compare(dynamics=args.dynamics)
    except RuntimeError as exc:
        print(f"fixed-wing: {exc}", file=sys.stderr)
        return 2
    summary = {k: ({kk: vv for kk, vv in v.items() if kk not in ("track", "on_route")} if isinstance(v, dict) else v)
               for k, v in res.items()}
    print(json.dumps(summary, indent=2))
    if args.out:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        (out / "fixed_wing.json").write_text(json.dumps(summary, indent=2) + "\n")
        _plot(out / "fixed_wing.png", res)
        print(f"plot: {out / 'fixed_wing.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
