"""Ground station benchmark: interference detection time per frame, frame -> alert-committed latency.

    .venv/bin/python bench/bench_gcs.py [--flight DIR] [--frames N]

1. **Detection per frame** on a simulated flight (``--flight``: a recorded flight directory;
   default: flight5 recorded now, 48 frames at 640x480). The aircraft's pipeline detection is
   computed first (it is the aircraft's cost, not the ground station's); then
   ``InterferenceDetector.detect`` is timed: wall-clock and CPU (thread) time. Target: median
   <= 15 ms. On a shared machine the wall-clock figure includes waiting for a core; the CPU
   time is what the detector costs.
2. **Frame's last datagram -> alert committed** through the station (detection worker, tracker,
   batched database writer on SQLite with synchronous=FULL), frames fed at 15 fps with the
   receive time stamped as the receiver does: p50/p95 of ``gcs_alert_commit_seconds``. Target:
   p95 <= 100 ms.
"""

from __future__ import annotations

import argparse
import logging
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests" / "gcs"))


def bench_detection(flight: Path | None, frames: int) -> dict[str, float]:
    from gcs.detect.classifier import default_classifier
    from gcs.detect.detector import InterferenceDetector
    from onboard.dataset import FlightReader
    from onboard.mission import mission_for_flight
    from onboard.perception.detector import PipelineDetector

    tmp = None
    if flight is None:
        tmp = tempfile.TemporaryDirectory()
        flight = Path(tmp.name) / "flight5"
        subprocess.run([sys.executable, "-m", "onboard.sim", "record", "--scenario", "flight5", "--frames",
                        str(frames), "--out", str(flight), "--log-every", "100000"], cwd=ROOT, check=True,
                       capture_output=True)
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
    wall, cpu, objects = [], [], 0
    for f, d in data:
        t0, c0 = time.perf_counter(), time.thread_time()
        res = det.detect(f.depth, f.rgb, d, f.pose, f.timestamp, f.index)
        wall.append((time.perf_counter() - t0) * 1e3)
        cpu.append((time.thread_time() - c0) * 1e3)
        objects += len(res.objects)
    if tmp is not None:
        tmp.cleanup()
    return {"frames": len(data), "size": f"{reader.camera.depth.width}x{reader.camera.depth.height}",
            "wall_median_ms": float(np.median(wall)), "wall_p95_ms": float(np.percentile(wall, 95)),
            "cpu_median_ms": float(np.median(cpu)), "cpu_p95_ms": float(np.percentile(cpu, 95)),
            "objects_per_frame": objects / max(len(data), 1)}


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
    ap.add_argument("--flight", type=Path, help="recorded flight directory (default: record flight5 now)")
    ap.add_argument("--frames", type=int, default=48)
    a = ap.parse_args()
    logging.basicConfig(level=logging.WARNING)
    d = bench_detection(a.flight, a.frames)
    print(f"interference detection ({d['frames']} frames {d['size']}, {d['objects_per_frame']:.1f} objects/frame):")
    print(f"  wall  median {d['wall_median_ms']:.1f} ms  p95 {d['wall_p95_ms']:.1f} ms   (target median <= 15 ms)")
    print(f"  cpu   median {d['cpu_median_ms']:.1f} ms  p95 {d['cpu_p95_ms']:.1f} ms")
    lat = bench_latency()
    print(f"frame received -> alert committed ({lat['alerts']} alerts, SQLite synchronous=FULL):")
    print(f"  p50 {lat['p50_ms']:.1f} ms  p95 {lat['p95_ms']:.1f} ms  max {lat['max_ms']:.1f} ms   (target p95 <= 100 ms)")
    print(f"  detection median in the station {lat['detect_median_ms']:.1f} ms, frames dropped {lat['dropped_frames']:.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
