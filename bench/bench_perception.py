"""Pipeline endpoint detection benchmark (``make bench``): one core, 640x480.

    .venv/bin/python bench/bench_perception.py [--flight DIR ...] [--repeat N]

Prints

1. milliseconds per stage and per frame (median, p95) of :class:`PipelineDetector` on one core
   (``cv2.setNumThreads(1)``), between two timings of a fixed reference workload
   (:func:`machine_reference`) that tell a slowed machine from a slower detector;
2. the ground-plane step side by side with Open3D's ``segment_plane`` (100 iterations, one
   OpenMP thread) on the same point clouds -- the detector's subsample grid and the
   full-resolution cloud -- with the time ratio to our whole plane stage (RANSAC + local-ground
   refit) and each normal's angle to the labelled plane;
3. the line-detector comparison the default was chosen on: time of the line stage and the
   end-to-end sensitivity / specificity / endpoint error with each method.

Default data: the recorded flight ``tests/data/sim-rig-mix`` (20 frames, repeated). Timings on a
shared machine are noisy; the medians are the figures to quote.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import time
import types
from pathlib import Path

import cv2
import numpy as np

os.environ.setdefault("OMP_NUM_THREADS", "1")  # Open3D's RANSAC is OpenMP-parallel: compare on one core too
ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from onboard.dataset import FlightReader, read_labels  # noqa: E402
from onboard.mission import mission_for_flight  # noqa: E402
from onboard.perception import PipelineDetector, evaluate  # noqa: E402
from onboard.perception.height import ray_grid  # noqa: E402
from onboard.perception.lines import DEFAULT_METHOD, LINE_METHODS  # noqa: E402
from onboard.perception.plane import ransac_plane  # noqa: E402

DEFAULT_FLIGHT = ROOT / "tests" / "data" / "sim-rig-mix"


def pct(values: list[float], q: float) -> float:
    return float(np.percentile(values, q)) if values else math.nan


def load(flight: Path) -> tuple[FlightReader, list, list[dict]]:
    reader = FlightReader(flight)
    frames = [reader.read_frame(i) for i in range(len(reader))]
    return reader, frames, read_labels(flight)


def machine_reference(runs: int = 25) -> float:
    """Median ms of a fixed workload shaped like the detector's (full-frame OpenCV passes and a few
    hundred numpy calls on small arrays), on synthetic data. Printed before and after the stage
    timings: a shared or throttled machine that slows down shows here too, so a slow run of the
    machine can be told from a slower detector (this VM's reference drifts by up to 50 %)."""
    rng = np.random.default_rng(0)
    img = rng.random((480, 640), dtype=np.float32)
    small = rng.random(400)
    out = []
    for _ in range(runs):
        t = time.perf_counter()
        for _ in range(4):
            cv2.Canny(cv2.convertScaleAbs(img, alpha=255.0), 50, 100)
            cv2.GaussianBlur(img, (5, 5), 0)
        for _ in range(300):
            np.sqrt(small * small + small)
        out.append((time.perf_counter() - t) * 1000.0)
    return statistics.median(out)


def bench_stages(flights: list[Path], repeat: int) -> None:
    print("== per stage and per frame, ms (one core, cv2.setNumThreads(1))")
    print(f"machine reference workload before: {machine_reference():.2f} ms")
    for flight in flights:
        reader, frames, _ = load(flight)
        det = PipelineDetector(reader.camera, mission_for_flight(flight))
        for f in frames[:3]:
            det.detect(f)
        totals: list[float] = []
        stages: dict[str, list[float]] = {}
        for _ in range(repeat):
            det.reset()
            for f in frames:
                r = det.detect(f)
                totals.append(r.ms)
                for k, v in r.stages_ms.items():
                    stages.setdefault(k, []).append(v)
        w = reader.camera.depth
        print(f"{flight.name} ({w.width}x{w.height}, {len(totals)} frames)")
        for k, v in stages.items():
            print(f"  {k:<8} median {statistics.median(v):6.2f}  p95 {pct(v, 95):6.2f}")
        print(f"  {'frame':<8} median {statistics.median(totals):6.2f}  p95 {pct(totals, 95):6.2f}")
    print(f"machine reference workload after: {machine_reference():.2f} ms")


def _angle(p: np.ndarray, q: np.ndarray) -> float:
    return math.degrees(math.acos(min(1.0, abs(float(np.asarray(p[:3]) @ np.asarray(q[:3]))))))


class PeerUnavailableError(RuntimeError):
    """A peer library of the comparison cannot be loaded: the benchmark fails (issue #14)."""


def load_open3d() -> types.ModuleType:
    """Open3D, the plane step's peer. ``make bench`` installs it (pip extra ``[bench]``, the Debian
    package ``libusb-1.0-0`` it links against); a peer that does not load fails the benchmark
    with the reason instead of being skipped, so a broken install cannot pass as a result."""
    try:
        import open3d as o3d  # bench-only dependency
    except (ImportError, OSError) as exc:
        raise PeerUnavailableError(f"open3d cannot be loaded ({exc}); `make bench` installs it: pip extra [bench] "
                              "and the Debian package libusb-1.0-0") from exc
    return o3d


def bench_plane(flights: list[Path]) -> None:
    print("\n== ground plane: ours vs Open3D segment_plane (same clouds)")
    o3d = load_open3d()
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    for flight in flights:
        reader, frames, labels = load(flight)
        cam = reader.camera
        det = PipelineDetector(cam, mission_for_flight(flight))
        step = det._step
        xr, yr = ray_grid(cam, step)
        rng = np.random.default_rng(0)
        rows: dict[str, tuple[list[float], list[float]]] = {k: ([], []) for k in
                                                            ("ours RANSAC (grid)", "ours full stage", "o3d grid",
                                                             "o3d full cloud")}
        for f, lab in zip(frames, labels, strict=False):
            z = cam.depth_to_metres(f.depth)
            zs = z[::step, ::step]
            vv, uu = np.nonzero(zs > 0)
            zz = zs[vv, uu]
            grid = np.stack([xr[uu] * zz, yr[vv] * zz, zz], axis=1).astype(np.float64)
            truth = np.asarray(lab["plane"])
            thr = 3 * 1.425e-3 * float(np.median(zz)) ** 2
            pick = rng.choice(len(grid), min(1000, len(grid)), replace=False)
            t0 = time.perf_counter()
            fit = ransac_plane(grid[pick], thr, expected_normal=np.array([0.0, 0.0, 1.0]), rng=rng)
            rows["ours RANSAC (grid)"][0].append((time.perf_counter() - t0) * 1000)
            rows["ours RANSAC (grid)"][1].append(_angle(fit.plane, truth) if fit else math.nan)
            det.debug = {}
            det.reset()
            res = det.detect(f)
            rows["ours full stage"][0].append(res.stages_ms.get("plane", math.nan))
            pl = res.plane
            rows["ours full stage"][1].append(_angle(pl, truth) if pl is not None else math.nan)
            for name, cloud in (("o3d grid", grid), ("o3d full cloud", cam.backproject(z).astype(np.float64))):
                pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(cloud))
                t0 = time.perf_counter()
                model, _ = pc.segment_plane(distance_threshold=thr, ransac_n=3, num_iterations=100)
                rows[name][0].append((time.perf_counter() - t0) * 1000)
                rows[name][1].append(_angle(np.asarray(model), truth))
        print(f"{flight.name}: {len(frames)} clouds ({len(grid)} grid points, {cam.depth.width * cam.depth.height} pixels)")
        ours = statistics.median(rows["ours full stage"][0])
        for name, (ms, ang) in rows.items():
            med = statistics.median(ms)
            print(f"  {name:<20} median {med:7.2f} ms  p95 {pct(ms, 95):7.2f} ms   normal vs label: median "
                  f"{np.nanmedian(ang):.3f} deg, max {np.nanmax(ang):.3f} deg   time ratio to ours {med / ours:6.2f}")


def bench_lines(flights: list[Path]) -> None:
    print("\n== line detectors (end to end, default = " + DEFAULT_METHOD + ")")
    for flight in flights:
        reader, frames, labels = load(flight)
        mission = mission_for_flight(flight)
        print(f"{flight.name}:")
        for method in LINE_METHODS:
            det = PipelineDetector(reader.camera, mission, line_method=method)
            dets, line_ms = [], []
            for f in frames:
                r = det.detect(f)
                dets.append(r)
                line_ms.append(r.stages_ms.get("lines", math.nan))
            ev = evaluate(dets, labels, mission, reader.camera)
            sx, sy, sh = (100 * v for v in ev.endpoints.std)
            print(f"  {method:<8} lines {statistics.median(line_ms):5.2f} ms  frame {ev.ms_median:6.2f} ms  "
                  f"sens {100 * ev.sensitivity:6.2f}%  spec {100 * ev.specificity:6.2f}%  "
                  f"std x/y/h {sx:.2f}/{sy:.2f}/{sh:.2f} cm  matched {ev.matched_segments}/{ev.truth_segments}"
                  f"  spurious {ev.spurious_segments}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--flight", action="append", type=Path, help="recorded flight(s) (default: tests/data/sim-rig-mix)")
    ap.add_argument("--repeat", type=int, default=5, help="passes over the frames for the timing (default 5)")
    ap.add_argument("--skip", action="append", default=[], choices=("stages", "plane", "lines"))
    args = ap.parse_args(argv)
    cv2.setNumThreads(1)
    flights = args.flight or [DEFAULT_FLIGHT]
    if "stages" not in args.skip:
        bench_stages(flights, args.repeat)
    if "plane" not in args.skip:
        try:
            bench_plane(flights)
        except PeerUnavailableError as exc:
            print(f"FAILED: ground-plane comparison: {exc}", file=sys.stderr)
            return 1
    if "lines" not in args.skip:
        bench_lines(flights)
    return 0


if __name__ == "__main__":
    sys.exit(main())
