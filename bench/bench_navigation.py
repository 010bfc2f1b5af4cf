"""Navigation figures: navigator step time, the rig-3seg flight (simulator + detector), the fixed-wing check.

Run: ``.venv/bin/python bench/bench_navigation.py`` (part of ``make bench``). The rig flight is
the deterministic in-process lockstep loop (no MAVLink, so no real-time noise); the real-time
MAVLink loop is ``python -m onboard fly --sim --report out/fly/report.json``.
"""

from __future__ import annotations

import time

import numpy as np

from onboard.navigation.closed_loop import make_feed
from onboard.navigation.course import offset_course
from onboard.navigation.fixed_wing import compare
from onboard.navigation.lockstep import lockstep_flight
from onboard.navigation.navigator import Navigator, NavigatorConfig, VehicleState
from onboard.navigation.report import corner_tads, course_errors
from onboard.navigation.route import RouteMap


def step_time() -> float:
    route = np.array([[0.0, 0.0], [1.2, 0.0], [2.07, 0.5], [3.1, -0.1]])
    nav = Navigator(NavigatorConfig(lost_timeout=1e9, frame_timeout=1e9), route=RouteMap.from_polyline(route))
    n = 2000
    t0 = time.perf_counter()
    for k in range(n):
        nav.step(k * 0.05, VehicleState(t=k * 0.05, yaw=0.0, position=np.array([0.3 + 0.001 * k, 0.2, -1.0])))
    return (time.perf_counter() - t0) / n * 1e6


def rig_flight() -> dict[str, float]:
    from onboard.perception.detector import PipelineDetector

    feed = make_feed("sim", "rig-3seg", resolution=0.5)
    cfg = NavigatorConfig()
    det = PipelineDetector(feed.camera, feed.mission)
    t0 = time.perf_counter()
    res = lockstep_flight(feed, det.detect, cfg, frame_every=2, max_time=80.0)
    wall = time.perf_counter() - t0
    course = offset_course(feed.route, cfg.cross_follow)
    d, _, st = course_errors(res.track[:, 1:], course, corner_tads(course, cfg.speed, cfg.rate_of_turn),
                             settle=cfg.speed, end_margin=0.05)
    vis = [r["visible"] for r in res.rows if r["state"] in ("following", "turning")]
    return {"completed": float(res.completed), "flight_s": float(res.track[-1, 0]), "wall_s": wall,
            "rms_cm": 100 * float(np.sqrt(np.mean(d[st] ** 2))), "max_cm": 100 * float(d[st].max()),
            "max_all_cm": 100 * float(d.max()), "visible": float(np.mean(vis)), "frames": len(res.rows)}


def main() -> None:
    print(f"navigator step: {step_time():.0f} us (fixed 4-point route)")
    r = rig_flight()
    print(f"rig-3seg lockstep (simulator 320x240 + depth detector, 10 Hz, 0.10 m/s, R 0.20 m): "
          f"completed={bool(r['completed'])} in {r['flight_s']:.1f} s sim ({r['wall_s']:.1f} s wall, {r['frames']} frames)")
    print(f"  cross-track straight phases: rms {r['rms_cm']:.2f} cm, max {r['max_cm']:.2f} cm "
          f"(all phases max {r['max_all_cm']:.2f} cm); pipeline in view {100 * r['visible']:.1f} % of frames")
    fw = compare()
    for k in ("tad", "arrival"):
        v = fw[k]
        print(f"fixed wing A-J {k:8s}: peak cross-track {v['cross_track_max_m']:.2f} m, rms {v['cross_track_rms_m']:.2f} m,"
              f" max bank {v['max_bank_deg']:.1f} deg, route {v['route_time_s']:.0f} s")
    print(f"fixed wing peak ratio arrival/TAD: {fw['peak_ratio']:.2f} (target >= 2)")


if __name__ == "__main__":
    main()
