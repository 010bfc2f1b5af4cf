"""``python -m gcs detect FLIGHT --out I.jsonl`` and ``python -m gcs evaluate FLIGHT I.jsonl``.

``detect`` runs the onboard pipeline detector on every frame (as the aircraft would), then the
ground station's interference detector, and writes the spec's "third-party interference" lines
(``docs/rgbd-dataset.md``; extra keys documented in :mod:`gcs.detect.types`). The recorded
flight's ``groundtruth.txt`` stands in for the autopilot's pose (``--no-pose`` to ignore it).

``evaluate`` prints the thesis's Table 7-4 for the flight (sensitivity, specificity, false
positive and false negative ratios, processing rate), per-class accuracy, and what the alert
tracker makes of the detections (alerts per intruder per pass).
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
import time
from contextlib import nullcontext
from pathlib import Path
from typing import Any

__all__ = ["detect_main", "evaluate_main", "run_detect"]

log = logging.getLogger(__name__)


def _progress(it: Any, total: int | None, desc: str, quiet: bool) -> Any:
    if quiet:
        return it
    try:
        from tqdm import tqdm
    except ImportError:
        return it
    return tqdm(it, total=total, desc=desc, unit="frame", leave=False)


def run_detect(flight: str | Path, out: Any, mission_file: str | None = None, pipeline_file: str | None = None,
               truth_pipeline: bool = False, use_pose: bool = True, limit: int | None = None, quiet: bool = True,
               use_cascades: bool = True, home: tuple[float, float, float] | None = None) -> dict[str, Any]:
    """Detect interference over a recorded flight, writing one JSON line per frame to ``out``.

    ``pipeline_file``: use these pipeline detections (onboard ``detect`` output) instead of
    running the onboard detector; ``truth_pipeline``: use the labels' plane and segments (an
    oracle, to separate pipeline errors from interference errors). Returns timing figures.
    """
    from gcs.classify.fusion import default_classifier
    from gcs.config import DetectSettings
    from gcs.detect.detector import Home, InterferenceDetector
    from onboard.dataset import FlightReader
    from onboard.mission import mission_for_flight
    from onboard.perception.types import PipelineDetection

    flight = Path(flight)
    mission = mission_for_flight(flight, mission_file)
    reader = FlightReader(flight, skip_bad=True, with_truth=truth_pipeline)
    pre: list[PipelineDetection] | None = None
    onboard_det = None
    if pipeline_file is not None:
        pre = [PipelineDetection.from_json(json.loads(line)) for line in Path(pipeline_file).read_text().splitlines()
               if line.strip()]
    elif not truth_pipeline:
        from onboard.perception.detector import PipelineDetector

        onboard_det = PipelineDetector(reader.camera, mission)
    detector = InterferenceDetector(reader.camera, mission, default_classifier(use_cascades), DetectSettings(),
                                    home=Home(*home) if home else None)
    ms: list[float] = []
    onboard_ms: list[float] = []
    n = 0
    total = len(reader) if limit is None else min(limit, len(reader))
    for frame in _progress(reader, total, "interference", quiet):
        if limit is not None and n >= limit:
            break
        if pre is not None:
            det = pre[frame.index] if frame.index < len(pre) else None
        elif truth_pipeline:
            truth = frame.truth or {}
            det = PipelineDetection.from_json({"frame": frame.index, "pipeline": truth.get("pipeline", False),
                                               "plane": truth.get("plane"), "segments": truth.get("segments", [])})
        else:
            assert onboard_det is not None
            t0 = time.perf_counter()
            det = onboard_det.detect(frame)
            onboard_ms.append((time.perf_counter() - t0) * 1e3)
        res = detector.detect(frame.depth, frame.rgb, det, pose=frame.pose if use_pose else None,
                              t=frame.timestamp, frame=frame.index)
        ms.append(res.ms)
        out.write(json.dumps(res.to_json()) + "\n")
        n += 1
    reader.close()
    import numpy as np

    return {"frames": n, "median_ms": float(np.median(ms)) if ms else float("nan"),
            "p95_ms": float(np.percentile(ms, 95)) if ms else float("nan"),
            "onboard_median_ms": float(np.median(onboard_ms)) if onboard_ms else None}


def detect_main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="python -m gcs detect",
                                 description="Third-party interference detection over a recorded flight.")
    ap.add_argument("flight", help="recorded flight directory (docs/rgbd-dataset.md)")
    ap.add_argument("--out", required=True, help="output .jsonl ('-' for stdout)")
    ap.add_argument("--mission", help="mission.json overriding FLIGHT/mission.json")
    src = ap.add_mutually_exclusive_group()
    src.add_argument("--pipeline", help="pipeline detections (python -m onboard detect output) to use")
    src.add_argument("--truth-pipeline", action="store_true", help="use labels.jsonl plane/segments (oracle)")
    ap.add_argument("--no-pose", action="store_true", help="ignore groundtruth.txt (no route memory, no NED)")
    ap.add_argument("--no-cascades", action="store_true", help="classify by 3D size only")
    ap.add_argument("--home", help="LAT,LON[,ALT] of the world origin, for WGS84 positions")
    ap.add_argument("--limit", type=int, help="stop after N frames")
    ap.add_argument("-q", "--quiet", action="store_true")
    a = ap.parse_args(argv)
    from onboard.mission import MissionError
    from onboard.sources import SourceError

    home = None
    if a.home:
        try:
            vals = [float(x) for x in a.home.split(",")]
            home = (vals[0], vals[1], vals[2] if len(vals) > 2 else 0.0)
        except (ValueError, IndexError):
            print(f"detect: --home {a.home!r}: expected LAT,LON[,ALT]", file=sys.stderr)
            return 2
    ctx = nullcontext(sys.stdout) if a.out == "-" else open(a.out, "w")  # noqa: SIM115
    try:
        with ctx as out:
            stats = run_detect(a.flight, out, a.mission, a.pipeline, a.truth_pipeline, not a.no_pose, a.limit,
                               a.quiet, not a.no_cascades, home)
    except (SourceError, MissionError, ValueError) as exc:
        print(f"detect: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        print(f"detect: {exc}", file=sys.stderr)
        return 2
    log.info("%d frames, interference detection median %.1f ms (p95 %.1f ms)%s", stats["frames"],
             stats["median_ms"], stats["p95_ms"],
             f", onboard pipeline detection median {stats['onboard_median_ms']:.1f} ms"
             if stats["onboard_median_ms"] is not None else "")
    return 0


def evaluate_main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="python -m gcs evaluate",
                                 description="Score interference detections against labels.jsonl (thesis Table 7-4).")
    ap.add_argument("flight", nargs="+", help="recorded flight directory, then its detections .jsonl; "
                                              "several FLIGHT I.jsonl pairs are summed")
    ap.add_argument("--min-visible", type=float, default=0.0,
                    help="ignore in-ROW intruders whose visible fraction is below this (default 0: any pixel)")
    ap.add_argument("--min-pixels", type=int, default=0, help="ignore in-ROW intruders with fewer RGB pixels")
    ap.add_argument("--min-depth-visible", type=float, default=0.25,
                    help="ignore in-ROW intruders less than this fraction inside the depth image (default 0.25)")
    ap.add_argument("--json", action="store_true", help="print the figures as JSON")
    a = ap.parse_args(argv)
    if len(a.flight) % 2:
        ap.error("give FLIGHT I.jsonl pairs")
    from gcs.detect.evaluate import evaluate_flight, format_report, merge

    results = []
    for flight, dets in zip(a.flight[::2], a.flight[1::2], strict=True):
        try:
            results.append(evaluate_flight(flight, dets, min_visible=a.min_visible, min_pixels=a.min_pixels,
                                           min_depth_visible=a.min_depth_visible))
        except (OSError, ValueError) as exc:
            print(f"evaluate: {exc}", file=sys.stderr)
            return 2
    ev = merge(results) if len(results) > 1 else results[0]
    if a.json:
        print(json.dumps(ev.to_json(), indent=1))
    else:
        print(format_report(ev, results if len(results) > 1 else None))
    return 0
