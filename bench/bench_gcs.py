"""Ground station benchmark: interference detection time per frame, frame -> alert-committed latency.

    .venv/bin/python bench/bench_gcs.py [--flight DIR] [--frames N] [--scenario NAME --seed S] [--repeat R]
        [--cpu CORE] [--skip-latency]

1. **Detection per frame** on a VGA flight with 4-6 objects per frame (``--flight``: a recorded
   flight directory; default: ``onboard.sim record --scenario flight6 --seed 11`` recorded now,
   ``--frames`` 240 at 640x480: 4.7 objects per frame). The process is pinned to one core
   (``--cpu``, default the last one it may use; what ``taskset -c N`` does; the latency part
   below runs on all cores again) with
   ``cv2.setNumThreads(1)``. The aircraft's pipeline detection is computed first (it is the
   aircraft's cost, not the ground station's); then ``InterferenceDetector.detect`` is timed
   ``--repeat`` times per frame: wall-clock and CPU (thread) time, and the per-frame minimum of
   the repeats (the figure least disturbed by other processes on a shared machine). Target:
   median <= 15 ms. The fixed reference workload of ``bench_perception.machine_reference`` is
   timed before and after, so a slowed machine can be told from a slower detector.
2. **Frame's last datagram -> alert committed** through the station (detection worker, tracker,
   batched database writer on SQLite with synchronous=FULL), frames fed at 15 fps with the
   receive time stamped as the receiver does: p50/p95 of ``gcs_alert_commit_seconds``. Target:
   p95 <= 100 ms.
"""

from __future__ import annotations

import argparse
import logging
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests" / "gcs"))
sys.path.insert(0, str(ROOT / "bench"))


def pin_to_one_core(cpu: int | None) -> int | None:
    """Pin this process to one core (``taskset -c cpu``; default the last allowed one); the core or None."""
    if not hasattr(os, "sched_setaffinity"):
        return None
    allowed = sorted(os.sched_getaffinity(0))
    core = allowed[-1] if cpu is None else cpu
    os.sched_setaffinity(0, {core})
    return core


def record_flight(out: Path, scenario: str, seed: int, frames: int, stride: int | None = None) -> None:
    """``onboard.sim record`` into ``out`` (``stride``: 30-fps ticks between frames; default: cover the route)."""
    extra = ["--stride", str(stride)] if stride else []
    subprocess.run([sys.executable, "-m", "onboard.sim", "record", "--scenario", scenario, "--seed", str(seed),
                    "--frames", str(frames), "--out", str(out), "--log-every", "100000", *extra], cwd=ROOT,
                   check=True, capture_output=True)


def bench_detection(flight: Path, frames: int, repeat: int = 1) -> dict[str, float]:
    import cv2

    from gcs.classify.fusion import default_classifier
    from gcs.detect.detector import InterferenceDetector
    from onboard.dataset import FlightReader
    from onboard.mission import mission_for_flight
    from onboard.perception.detector import PipelineDetector

    cv2.setNumThreads(1)
    reader = FlightReader(flight)
    mission = mission_for_flight(flight)
    onboard = PipelineDetector(reader.camera, mission)
    data = []
    for i, f in enumerate(reader):
        if i >= frames:
            break
        data.append((f, onboard.detect(f)))
    det = InterferenceDetector(reader.camera, mission, default_classifier())
    det.detect(data[0][0].depth, data[0][0].rgb, data[0][1], data[0][0].pose, data[0][0].timestamp)
    wall, cpu, best, objects = [], [], [], 0
    stages: dict[str, list[float]] = {}
    for f, d in data:
        runs = []
        for _ in range(max(1, repeat)):
            t0, c0 = time.perf_counter(), time.thread_time()
            res = det.detect(f.depth, f.rgb, d, f.pose, f.timestamp, f.index)
            runs.append(((time.perf_counter() - t0) * 1e3, (time.thread_time() - c0) * 1e3))
        wall.append(runs[0][0])
        cpu.append(runs[0][1])
        best.append(min(c for _, c in runs))
        objects += len(res.objects)
        for k, v in res.stages_ms.items():
            stages.setdefault(k, []).append(v)
    return {"frames": len(data), "size": f"{reader.camera.depth.width}x{reader.camera.depth.height}",
            "wall_median_ms": float(np.median(wall)), "wall_p95_ms": float(np.percentile(wall, 95)),
            "cpu_median_ms": float(np.median(cpu)), "cpu_p95_ms": float(np.percentile(cpu, 95)),
            "best_median_ms": float(np.median(best)), "best_p95_ms": float(np.percentile(best, 95)),
            "objects_per_frame": objects / max(len(data), 1),
            "stages_median_ms": {k: float(np.median(v)) for k, v in stages.items()}}


def bench_latency(n_frames: int = 300) -> dict[str, float]:
    from gcs_synthetic import Box, SyntheticWorld, small_camera

    from gcs.config import GCSSettings
    from gcs.db.engine import make_engine, upgrade
    from gcs.station import GroundStation

    with tempfile.TemporaryDirectory() as d:
        settings = GCSSettings(data_dir=Path(d), open=True, dashboard=False)
        engine = make_engine(settings.db_url)
        upgrade(engine)
        st = GroundStation(settings, engine)
        st.start()
        # an intruder every 0.4 m along the pipe, alternating sides, seen one after another
        boxes = [Box(0.5 + 0.4 * k, 0.07 if k % 2 else -0.07, 0.09, 0.036, 0.029) for k in range(12)]
        world = SyntheticWorld(camera=small_camera(640, 480), boxes=boxes)
        t_start = time.time()
        for i in range(n_frames):
            f = world.frame("bench", i, 0.02 * i)
            f.t_sensor = t_start + i / 15
            f.t_received = time.time()
            st.submit(f)
            time.sleep(max(0.0, t_start + (i + 1) / 15 - time.time()))
        st.idle(60)
        h = st.m_commit
        out = {"alerts": h.count(), "p50_ms": h.quantile(0.5) * 1e3, "p95_ms": h.quantile(0.95) * 1e3,
               "max_ms": max(h.samples()) * 1e3 if h.samples() else float("nan"),
               "dropped_frames": st.m_dropped.total(), "detect_median_ms": st.m_detect.quantile(0.5) * 1e3}
        st.stop()
        return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--flight", type=Path, help="recorded flight directory (default: record --scenario/--seed now)")
    ap.add_argument("--scenario", default="flight6", help="scenario recorded when no --flight (default flight6)")
    ap.add_argument("--seed", type=int, default=11, help="seed of that recording (default 11: 4.7 objects/frame)")
    ap.add_argument("--frames", type=int, default=240)
    ap.add_argument("--repeat", type=int, default=3, help="timed runs per frame (default 3)")
    ap.add_argument("--cpu", type=int, help="core to pin to (default: the last allowed core)")
    ap.add_argument("--skip-latency", action="store_true", help="only the detection timing")
    a = ap.parse_args()
    logging.basicConfig(level=logging.WARNING)
    from bench_perception import machine_reference

    allowed = os.sched_getaffinity(0) if hasattr(os, "sched_getaffinity") else None
    core = pin_to_one_core(a.cpu)
    with tempfile.TemporaryDirectory() as tmp:
        flight = a.flight
        if flight is None:
            flight = Path(tmp) / f"{a.scenario}-s{a.seed}"
            record_flight(flight, a.scenario, a.seed, a.frames)
        ref_before = machine_reference()
        d = bench_detection(flight, a.frames, a.repeat)
        ref_after = machine_reference()
    if allowed is not None:
        os.sched_setaffinity(0, allowed)  # the station's latency runs on the machine as deployed
    print(f"interference detection ({d['frames']} frames {d['size']}, {d['objects_per_frame']:.1f} objects/frame, "
          f"{flight.name}, core {core}, cv2 1 thread):")
    print(f"  machine reference workload before {ref_before:.2f} ms, after {ref_after:.2f} ms")
    print(f"  wall  median {d['wall_median_ms']:.1f} ms  p95 {d['wall_p95_ms']:.1f} ms   (target median <= 15 ms)")
    print(f"  cpu   median {d['cpu_median_ms']:.1f} ms  p95 {d['cpu_p95_ms']:.1f} ms")
    print(f"  cpu, best of {a.repeat} per frame: median {d['best_median_ms']:.1f} ms  p95 {d['best_p95_ms']:.1f} ms")
    print("  stages (median ms, wall): " + ", ".join(f"{k} {v:.2f}" for k, v in d["stages_median_ms"].items()))
    if a.skip_latency:
        return 0
    lat = bench_latency()
    print(f"frame received -> alert committed ({lat['alerts']} alerts, SQLite synchronous=FULL):")
    print(f"  p50 {lat['p50_ms']:.1f} ms  p95 {lat['p95_ms']:.1f} ms  max {lat['max_ms']:.1f} ms   (target p95 <= 100 ms)")
    print(f"  detection median in the station {lat['detect_median_ms']:.1f} ms, frames dropped {lat['dropped_frames']:.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
