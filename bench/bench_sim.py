"""Simulator and camera benchmarks: render frames/s at 640x480 and back-projection ms/frame.

Runs single-threaded (OpenCV and BLAS limited to one thread) so the figures are per core.
Prints wall-clock and process-CPU figures; on a shared machine the CPU figure is the one
to trust. Usage: ``python bench/bench_sim.py [--frames N] [--scenarios a,b]``.
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402
import time  # noqa: E402

import cv2  # noqa: E402
import numpy as np  # noqa: E402

from onboard.sim.source import SimSource  # noqa: E402
from onboard.sim.trajectory import camera_pose_from_vehicle  # noqa: E402


def bench_render(name: str, frames: int) -> tuple[float, float, float]:
    """(wall fps, cpu fps, build s) of the full frame pipeline (depth + RGB + sensor + labels)."""
    t0 = time.perf_counter()
    src = SimSource(name, frames=frames)
    states = src.states()
    poses = [camera_pose_from_vehicle(s.position, s.roll, s.pitch, s.yaw, src.camera) for s in states]
    src.sim.render(poses[0], 0)  # builds the shadow map
    build = time.perf_counter() - t0
    w0, c0 = time.perf_counter(), time.process_time()
    for i, p in enumerate(poses):
        src.sim.render(p, i, i / 30.0)
    wall, cpu = time.perf_counter() - w0, time.process_time() - c0
    return frames / wall, frames / cpu, build


def bench_backproject(reps: int = 200) -> tuple[float, float]:
    """ms/frame of CameraModel.backproject and organized_points on a rendered 640x480 depth frame."""
    src = SimSource("flight5", frames=1)
    f = next(iter(src))
    cam = src.camera
    z = cam.depth_to_metres(f.depth)
    cam.backproject(z)
    cam.organized_points(z)
    t = time.perf_counter()
    for _ in range(reps):
        cam.backproject(z)
    bp = (time.perf_counter() - t) / reps * 1000
    t = time.perf_counter()
    for _ in range(reps):
        cam.organized_points(z)
    op = (time.perf_counter() - t) / reps * 1000
    return bp, op


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--frames", type=int, default=20)
    ap.add_argument("--scenarios", default="flight1,flight3,flight5,flight6,rig-3seg,fullscale")
    a = ap.parse_args()
    cv2.setNumThreads(1)
    print(f"simulator render, 640x480 depth + RGB + sensor model + labels, {a.frames} frames, 1 thread")
    cpu_all = []
    for name in a.scenarios.split(","):
        wall_fps, cpu_fps, build = bench_render(name, a.frames)
        cpu_all.append(cpu_fps)
        print(f"  {name:<10} render {wall_fps:6.1f} frames/s wall   {cpu_fps:6.1f} frames/s cpu   (scene build {build:.2f} s)")
    print(f"  render frames/s (cpu, mean over scenarios): {np.mean(cpu_all):.1f}  (target >= 10)")
    bp, op = bench_backproject()
    print(f"camera back-projection 640x480: backproject {bp:.2f} ms/frame, organized_points {op:.2f} ms/frame (target < 2)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
