"""Navigation figures: navigator step time, the rig-3seg flight (simulator + detector), the weather sweep,
the fixed-wing check.

Run: ``.venv/bin/python bench/bench_navigation.py`` (part of ``make bench``); ``--sweep-only``
runs only the weather/lag sweep, ``--truth`` flies it with truth perception on flat ground (fast). The rig flight is
the deterministic in-process lockstep loop (no MAVLink, so no real-time noise); the real-time
MAVLink loop is ``python -m onboard fly --sim --report out/fly/report.json``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from onboard.navigation.closed_loop import make_feed
from onboard.navigation.course import offset_course
from onboard.navigation.fixed_wing import compare
from onboard.navigation.lockstep import lockstep_flight
from onboard.navigation.navigator import Navigator, NavigatorConfig, VehicleState
from onboard.navigation.report import corner_tads, course_errors
from onboard.navigation.route import RouteMap
from onboard.sim.autopilot import VehicleParams

#: The sweep's conditions: (name, VehicleParams overrides, lockstep options, navigator frame).
SWEEP = [
    ("calm", {}, {}, "world"),
    ("wind 0.1", {"wind_speed": 0.1}, {}, "world"),
    ("wind 0.1 + gust 0.05", {"wind_speed": 0.1, "gust": 0.05}, {}, "world"),
    ("+ latency 0.1 s", {"wind_speed": 0.1, "gust": 0.05}, {"latency": 0.1}, "world"),
    ("+ latency, uncompensated", {"wind_speed": 0.1, "gust": 0.05}, {"latency": 0.1, "latency_compensation": False},
     "world"),
    ("+ latency + lag 0.2 s", {"wind_speed": 0.1, "gust": 0.05, "response_tau": 0.2}, {"latency": 0.1}, "world"),
    ("+ latency + lag + 10 % drops", {"wind_speed": 0.1, "gust": 0.05, "response_tau": 0.2},
     {"latency": 0.1, "frame_drop": 0.1}, "world"),
    ("wind 0.2 + gust 0.1 + lat + lag", {"wind_speed": 0.2, "gust": 0.1, "response_tau": 0.2}, {"latency": 0.1},
     "world"),
    ("body: wind+gust+latency", {"wind_speed": 0.1, "gust": 0.05}, {"latency": 0.1}, "body"),
    ("body: ... uncompensated", {"wind_speed": 0.1, "gust": 0.05}, {"latency": 0.1, "latency_compensation": False},
     "body"),
]


def step_time() -> float:
    route = np.array([[0.0, 0.0], [1.2, 0.0], [2.07, 0.5], [3.1, -0.1]])
    nav = Navigator(NavigatorConfig(lost_timeout=1e9, frame_timeout=1e9), route=RouteMap.from_polyline(route))
    n = 2000
    t0 = time.perf_counter()
    for k in range(n):
        nav.step(k * 0.05, VehicleState(t=k * 0.05, yaw=0.0, position=np.array([0.3 + 0.001 * k, 0.2, -1.0])))
    return (time.perf_counter() - t0) / n * 1e6


def rig_flight(params: VehicleParams | None = None, frame: str = "world", truth: bool = False, seed: int = 0,
               **opts: object) -> dict[str, float]:
    """One lockstep rig-3seg flight; cross-track (cm) on straight phases, pipeline in view, loiters."""
    if truth:
        from onboard.navigation.truth import TruthPerception

        feed = make_feed("truth", "rig-3seg", resolution=0.5)
        detect = TruthPerception(feed.route, 0.05, feed.camera).detect
    else:
        from onboard.perception.detector import PipelineDetector

        feed = make_feed("sim", "rig-3seg", seed=seed, resolution=0.5)
        detect = PipelineDetector(feed.camera, feed.mission).detect
    cfg = NavigatorConfig(frame=frame)
    t0 = time.perf_counter()
    res = lockstep_flight(feed, detect, cfg, frame_every=2, max_time=80.0, params=params, seed=seed, **opts)
    wall = time.perf_counter() - t0
    course = offset_course(feed.route, cfg.cross_follow)
    d, _, st = course_errors(res.track[:, 1:], course, corner_tads(course, cfg.speed, cfg.rate_of_turn),
                             settle=cfg.speed, end_margin=0.05)
    vis = [r["visible"] for r in res.rows if r["state"] in ("following", "turning")]
    return {"completed": float(res.completed), "flight_s": float(res.track[-1, 0]), "wall_s": wall,
            "rms_cm": 100 * float(np.sqrt(np.mean(d[st] ** 2))), "max_cm": 100 * float(d[st].max()),
            "max_all_cm": 100 * float(d.max()), "visible": float(np.mean(vis)), "frames": len(res.rows),
            "loiters": sum(1 for _, s, _ in res.navigator.events if s == "loitering") if res.navigator else 0}


def sweep(truth: bool = False, seed: int = 1) -> None:
    """Cross-track statistics per weather/lag condition (the table of the issue-19 note)."""
    kind = "truth perception, flat ground" if truth else "simulator 320x240 + depth detector"
    print(f"weather/lag sweep, rig-3seg lockstep ({kind}, 10 Hz frames, 0.10 m/s, R 0.20 m, seed {seed}):")
    print(f"  {'condition':<32} {'frame':<5} {'done':<4} {'rms cm':>6} {'max cm':>6} {'all max':>7} {'in view':>7}"
          f" {'loiters':>7} {'wall s':>6}")
    for name, over, opts, frame in SWEEP:
        p = VehicleParams(seed=seed, **over)
        r = rig_flight(p, frame, truth, seed, **opts)
        print(f"  {name:<32} {frame:<5} {'yes' if r['completed'] else 'NO':<4} {r['rms_cm']:6.2f} {r['max_cm']:6.2f}"
              f" {r['max_all_cm']:7.2f} {100 * r['visible']:6.1f}% {r['loiters']:7d} {r['wall_s']:6.1f}", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sweep-only", action="store_true", help="only the weather/lag sweep")
    ap.add_argument("--truth", action="store_true", help="sweep with truth perception on flat ground (fast)")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    if args.sweep_only:
        sweep(args.truth, args.seed)
        return
    print(f"navigator step: {step_time():.0f} us (fixed 4-point route)")
    r = rig_flight()
    print(f"rig-3seg lockstep (simulator 320x240 + depth detector, 10 Hz, 0.10 m/s, R 0.20 m): "
          f"completed={bool(r['completed'])} in {r['flight_s']:.1f} s sim ({r['wall_s']:.1f} s wall, {r['frames']} frames)")
    print(f"  cross-track straight phases: rms {r['rms_cm']:.2f} cm, max {r['max_cm']:.2f} cm "
          f"(all phases max {r['max_all_cm']:.2f} cm); pipeline in view {100 * r['visible']:.1f} % of frames")
    sweep(args.truth, args.seed)
    fw = compare()
    for k in ("tad", "arrival"):
        v = fw[k]
        print(f"fixed wing A-J {k:8s}: peak cross-track {v['cross_track_max_m']:.2f} m, rms {v['cross_track_rms_m']:.2f} m,"
              f" max bank {v['max_bank_deg']:.1f} deg, route {v['route_time_s']:.0f} s")
    print(f"fixed wing peak ratio arrival/TAD: {fw['peak_ratio']:.2f} (target >= 2)")


if __name__ == "__main__":
    main()
