"""Robustness sweep (issue #14): both detectors on randomised sensors and scenes, per factor bin.

    .venv/bin/python bench/bench_robustness.py [--flights 100] [--frames-per-flight 20] [--seed0 0]
        [--jobs 2] [--extra DIR ...] [--json OUT] [--strict]

1. Renders ``--flights`` randomised flights (``python -m onboard.sim record --randomize SEED``,
   seeds ``seed0 .. seed0 + flights - 1``, :mod:`onboard.sim.randomize`) of
   ``--frames-per-flight`` frames -- 100 x 20 = 2,000 frames by default -- and caches them under
   ``var/robustness/v<generator version>-<frames>f/seed-NNNNN`` (a re-run only re-detects).
2. Runs on every flight, and on every ``--extra`` recorded flight (e.g. the second renderer's):
   the onboard pipeline detector exactly as ``python -m onboard detect FLIGHT --out P.jsonl``
   does (:func:`onboard.perception.cli.run_detection` over the ``dataset:`` source with the
   flight's mission) scored as ``python -m onboard evaluate FLIGHT P.jsonl`` does
   (:func:`onboard.perception.evaluate.evaluate` with the flight's mission and camera); then the
   ground-station detector as ``python -m gcs detect FLIGHT --pipeline P.jsonl`` (the same
   pipeline detections ``gcs detect`` would compute itself: the detector is deterministic and
   sees the same frames in the same order) scored as ``python -m gcs evaluate`` with its defaults
   (:func:`gcs.detect.evaluate.evaluate_flight`). The ground station draws the right-of-way
   around the pipeline it is given, so its figures inherit the onboard misses;
   ``--gcs-pipeline truth`` scores it as ``gcs detect --truth-pipeline`` (the labels' pipeline)
   to isolate the intruder detector.
3. Prints, for every factor bin (:func:`onboard.sim.randomize.factor_bins`: noise model, focal
   length, resolution, depth scale, shadow side, pipe present / diameter / supports / albedo,
   slope, bend, bumps, ruts, grass, baits, occlusion, intruders, altitude; ``source`` for extra
   flights): pipeline sensitivity and specificity, endpoint x / y standard deviation and height
   RMS (cm; pooled exactly from the per-flight figures), third-party sensitivity, specificity and
   class accuracy; then the worst bin of each figure against the issue's acceptance targets.

Bins are pooled over frames (a bin's sensitivity is its TP / (TP + FN) over all its flights).
Time on 2 busy cores (``--jobs 2``): about 0.5-0.7 s per frame of one job for rendering plus
both detectors, i.e. the default 2,000 frames in about 10-12 min on a cold cache and 5-6 min
once the flights are cached. Exit status 0 (the figures are the result); ``--strict`` makes a
missed acceptance target exit 1.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import logging
import math
import os
import shutil
import sys
import time
from collections import defaultdict
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

os.environ.setdefault("OMP_NUM_THREADS", "1")
ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

log = logging.getLogger("bench_robustness")

DEFAULT_CACHE = ROOT / "var" / "robustness"
#: Acceptance (issue #14): pipeline sensitivity / specificity >= 99 %, no bin below 97 %
#: sensitivity, endpoint x / y std <= 1 cm, height RMS <= 0.5 cm; third party >= 98 %, classes >= 95 %.
TARGETS = {"sensitivity": 0.99, "bin_sensitivity": 0.97, "specificity": 0.99, "xy_std": 0.01, "height_rms": 0.005,
           "tp_sensitivity": 0.98, "tp_specificity": 0.98, "class_accuracy": 0.95}


# ----------------------------------------------------------------------------- one flight
def _ensure_flight(seed: int, frames: int, cache: Path) -> tuple[Path, float]:
    """The cached recording of randomised flight ``seed`` (rendered on a miss); (dir, render seconds)."""
    from onboard.sim.randomize import GENERATOR_VERSION, record_randomized

    flight = cache / f"v{GENERATOR_VERSION}-{frames}f" / f"seed-{seed:05d}"
    if (flight / ".complete").is_file():
        return flight, 0.0
    if flight.exists():
        shutil.rmtree(flight)  # an interrupted recording
    t0 = time.perf_counter()
    record_randomized(seed, flight, frames=frames, log_every=0)
    (flight / ".complete").write_text("ok\n")
    return flight, time.perf_counter() - t0


def _bins(flight: Path, source: str) -> dict[str, str]:
    from onboard.sim.randomize import factor_bins, load_randomization

    bins = {"source": source}
    if (flight / "randomization.json").is_file():
        try:
            bins.update(factor_bins(load_randomization(flight / "randomization.json")))
        except ValueError as exc:  # another generator's file: score the flight under its source only
            log.info("%s: randomization.json not from onboard.sim.randomize (%s)", flight, str(exc)[:80])
    return bins


def _onboard(flight: Path, out: Path) -> Any:
    """``onboard detect FLIGHT --out out`` then ``onboard evaluate FLIGHT out`` through their APIs."""
    from onboard.camera import load_camera
    from onboard.dataset import read_labels
    from onboard.mission import mission_for_flight
    from onboard.perception.cli import run_detection
    from onboard.perception.detector import PipelineDetector
    from onboard.perception.evaluate import evaluate, load_detections
    from onboard.sources import open_source

    mission = mission_for_flight(flight)
    source = open_source(f"dataset:{flight}")
    try:
        detector = PipelineDetector(source.camera, mission)
        with open(out, "w") as fh:
            run_detection(source, detector, fh)
    finally:
        source.close()
    camera = load_camera(flight / "camera.json")
    return evaluate(load_detections(out), read_labels(flight), mission, camera)


def _gcs(flight: Path, pipeline: Path | None, out: Path) -> Any:
    """``gcs detect FLIGHT --pipeline P --out out`` (``--truth-pipeline`` when ``pipeline`` is None) then
    ``gcs evaluate FLIGHT out``, through their APIs."""
    from gcs.detect.cli import run_detect
    from gcs.detect.evaluate import evaluate_flight

    with open(out, "w") as fh:
        if pipeline is None:
            run_detect(flight, fh, truth_pipeline=True)
        else:
            run_detect(flight, fh, pipeline_file=str(pipeline))
    return evaluate_flight(flight, out)


def score_flight(task: dict[str, Any]) -> dict[str, Any]:
    """Worker: (render,) detect and score one flight; returns picklable per-flight results."""
    import cv2

    cv2.setNumThreads(1)
    cache = Path(task["cache"])
    render_s = 0.0
    if task.get("seed") is not None:
        flight, render_s = _ensure_flight(int(task["seed"]), int(task["frames"]), cache)
        key, source = flight.name, "randomised"
    else:
        flight = Path(task["path"])
        digest = hashlib.sha1(str(flight.resolve()).encode()).hexdigest()[:8]
        key, source = f"extra-{digest}-{flight.name}", f"extra:{flight.name}"
    outdir = cache / "outputs" / key
    outdir.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    onboard = _onboard(flight, outdir / "onboard.jsonl")
    t1 = time.perf_counter()
    truth = task.get("gcs_pipeline") == "truth"
    gcs = _gcs(flight, None if truth else outdir / "onboard.jsonl", outdir / ("gcs-truth.jsonl" if truth else "gcs.jsonl"))
    t2 = time.perf_counter()
    return {"key": key, "flight": str(flight), "bins": _bins(flight, source), "onboard": onboard, "gcs": gcs,
            "render_s": render_s, "onboard_s": t1 - t0, "gcs_s": t2 - t1}


# ----------------------------------------------------------------------------- pooling
@dataclass
class Pool:
    """Figures of one bin, pooled over its flights (frame counts, endpoint moments per axis x, y, h)."""

    flights: int = 0
    frames: int = 0
    tp: int = 0
    fp: int = 0
    tn: int = 0
    fn: int = 0
    n_end: int = 0
    s1: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    s2: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    gcs: list[Any] = field(default_factory=list)

    def add(self, res: dict[str, Any]) -> None:
        ev = res["onboard"]
        self.flights += 1
        self.frames += ev.frames
        self.tp, self.fp, self.tn, self.fn = self.tp + ev.tp, self.fp + ev.fp, self.tn + ev.tn, self.fn + ev.fn
        e = ev.endpoints
        if e.n:
            self.n_end += e.n
            for k in range(3):  # n * mean and n * E[x^2] = n * (std^2 + mean^2): exact pooling
                self.s1[k] += e.n * e.mean[k]
                self.s2[k] += e.n * (e.std[k] ** 2 + e.mean[k] ** 2)
        self.gcs.append(res["gcs"])

    def figures(self) -> dict[str, Any]:
        from gcs.detect.evaluate import merge

        def ratio(a: int, b: int) -> float:
            return a / b if b else math.nan

        mean = [s / self.n_end if self.n_end else math.nan for s in self.s1]
        ex2 = [s / self.n_end if self.n_end else math.nan for s in self.s2]
        std = [math.sqrt(max(0.0, q - m * m)) if self.n_end else math.nan for q, m in zip(ex2, mean, strict=True)]
        g = merge(self.gcs)
        return {"flights": self.flights, "frames": self.frames, "pipe_frames": self.tp + self.fn,
                "sensitivity": ratio(self.tp, self.tp + self.fn), "specificity": ratio(self.tn, self.tn + self.fp),
                "endpoints": self.n_end, "x_std": std[0], "y_std": std[1],
                "height_rms": math.sqrt(ex2[2]) if self.n_end else math.nan,
                "tp_present": g.tp + g.fn, "tp_absent": g.tn + g.fp, "tp_sensitivity": g.sensitivity,
                "tp_specificity": g.specificity, "class_accuracy": g.class_accuracy, "class_total": g.class_total}


def pool_bins(results: list[dict[str, Any]]) -> tuple[dict[str, Any], dict[str, dict[str, dict[str, Any]]]]:
    """(overall figures, {factor: {bin: figures}})."""
    overall = Pool()
    bins: dict[str, dict[str, Pool]] = defaultdict(lambda: defaultdict(Pool))
    for res in results:
        overall.add(res)
        for factor, value in res["bins"].items():
            bins[factor][value].add(res)
    return overall.figures(), {f: {b: p.figures() for b, p in sorted(v.items())} for f, v in sorted(bins.items())}


# ----------------------------------------------------------------------------- report
def _pct(v: float) -> str:
    return "    n/a" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{100 * v:6.1f}%"


def _cm(v: float) -> str:
    return "   n/a" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{100 * v:6.2f}"


HEADER = (f"{'factor':<17}{'bin':<16}{'flights':>7}{'frames':>7}{'pipe':>6}{'sens':>8}{'spec':>8}{'x std':>7}"
          f"{'y std':>7}{'h rms':>7}  {'3P pres':>7}{'3P sens':>8}{'3P spec':>8}{'class':>8}")


def _row(factor: str, name: str, f: dict[str, Any]) -> str:
    return (f"{factor:<17}{name:<16}{f['flights']:>7}{f['frames']:>7}{f['pipe_frames']:>6}{_pct(f['sensitivity']):>8}"
            f"{_pct(f['specificity']):>8}{_cm(f['x_std']):>7}{_cm(f['y_std']):>7}{_cm(f['height_rms']):>7}  "
            f"{f['tp_present']:>7}{_pct(f['tp_sensitivity']):>8}{_pct(f['tp_specificity']):>8}"
            f"{_pct(f['class_accuracy']):>8}")


WORST = [  # (figure, lower is worse?, target key, minimum support key, minimum support)
    ("sensitivity", True, "bin_sensitivity", "pipe_frames", 20),
    ("specificity", True, "specificity", "frames", 20),
    ("x_std", False, "xy_std", "endpoints", 20),
    ("y_std", False, "xy_std", "endpoints", 20),
    ("height_rms", False, "height_rms", "endpoints", 20),
    ("tp_sensitivity", True, "tp_sensitivity", "tp_present", 20),
    ("tp_specificity", True, "tp_specificity", "tp_absent", 20),
    ("class_accuracy", True, "class_accuracy", "class_total", 20),
]


def worst_bins(bins: dict[str, dict[str, dict[str, Any]]]) -> dict[str, dict[str, Any]]:
    """For each figure the worst bin with enough support (>= 20 frames / endpoints of that kind)."""
    out = {}
    for fig, low_bad, target, support, min_n in WORST:
        cands = [(f[fig], factor, name, f) for factor, v in bins.items() for name, f in v.items()
                 if f[support] >= min_n and f[fig] is not None and not math.isnan(f[fig])]
        if not cands:
            continue
        val, factor, name, f = min(cands) if low_bad else max(cands)
        ok = val >= TARGETS[target] if low_bad else val <= TARGETS[target]
        out[fig] = {"factor": factor, "bin": name, "value": val, "target": TARGETS[target], "met": bool(ok),
                    "support": f[support]}
    return out


def report(overall: dict[str, Any], bins: dict[str, dict[str, dict[str, Any]]], worst: dict[str, dict[str, Any]]) -> str:
    lines = ["== robustness sweep: pipeline (onboard detect) and third party (gcs detect) per factor bin",
             "   sens/spec = pipeline frames; x/y std, h rms = endpoint errors, cm; 3P = third-party frames "
             "(gcs evaluate defaults)", HEADER, _row("all", "", overall)]
    for factor, v in bins.items():
        for name, f in v.items():
            lines.append(_row(factor, name, f))
    lines.append("== worst bin per figure (bins with >= 20 frames / endpoints of that kind)")
    for fig, w in worst.items():
        val = _cm(w["value"]) + " cm" if fig in ("x_std", "y_std", "height_rms") else _pct(w["value"])
        tgt = f"{100 * w['target']:.1f} cm" if fig in ("x_std", "y_std", "height_rms") else f"{100 * w['target']:.0f}%"
        lines.append(f"  {fig:<15} {w['factor']}={w['bin']:<14} {val}  (target {tgt}: "
                     f"{'met' if w['met'] else 'MISSED'}, n={w['support']})")
    return "\n".join(lines)


def _clean(v: Any) -> Any:
    if isinstance(v, float):
        return None if math.isnan(v) else round(v, 6)
    if isinstance(v, dict):
        return {k: _clean(x) for k, x in v.items()}
    if isinstance(v, list):
        return [_clean(x) for x in v]
    return v


# ----------------------------------------------------------------------------- main
def run(args: argparse.Namespace) -> list[dict[str, Any]]:
    common = {"cache": str(args.cache), "gcs_pipeline": args.gcs_pipeline}
    tasks = [{"seed": args.seed0 + i, "frames": args.frames_per_flight, **common} for i in range(args.flights)]
    tasks += [{"path": str(p), **common} for p in args.extra]
    results: list[dict[str, Any]] = []
    t0 = time.perf_counter()
    frames = 0
    with ProcessPoolExecutor(max_workers=args.jobs) as ex:
        futs = {ex.submit(score_flight, t): t for t in tasks}
        for k, fut in enumerate(as_completed(futs), 1):
            t = futs[fut]
            try:
                res = fut.result()
            except Exception as exc:  # a broken extra flight: reported, the sweep goes on
                log.error("[%d/%d] %s: failed (%s: %s)", k, len(tasks), t.get("path", t.get("seed")), type(exc).__name__, exc)
                if t.get("seed") is not None:
                    raise
                continue
            results.append(res)
            ev, g = res["onboard"], res["gcs"]
            frames += ev.frames
            el = time.perf_counter() - t0
            log.info("[%d/%d] %s %s: %d frames, sens %s spec %s | 3P sens %s spec %s | render %.1f s, onboard %.1f s, "
                     "gcs %.1f s | %d frames in %.0f s (%.1f frames/s)", k, len(tasks), res["key"],
                     res["bins"].get("noise", res["bins"]["source"]), ev.frames, _pct(ev.sensitivity).strip(),
                     _pct(ev.specificity).strip(), _pct(g.sensitivity).strip(), _pct(g.specificity).strip(),
                     res["render_s"], res["onboard_s"], res["gcs_s"], frames, el, frames / max(el, 1e-9))
    results.sort(key=lambda r: r["key"])
    return results


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--flights", type=int, default=100, help="randomised flights (default 100)")
    ap.add_argument("--frames-per-flight", type=int, default=20, help="frames per flight (default 20)")
    ap.add_argument("--seed0", type=int, default=0, help="first seed (flights use seed0 .. seed0 + flights - 1)")
    ap.add_argument("--jobs", type=int, default=max(1, min(2, os.cpu_count() or 1)), help="worker processes (default 2)")
    ap.add_argument("--extra", nargs="*", type=Path, default=[], metavar="DIR", help="more recorded flights to score")
    ap.add_argument("--cache", type=Path, default=DEFAULT_CACHE, help="rendered flights and outputs (default var/robustness)")
    ap.add_argument("--json", type=Path, help="write every figure (overall, per bin, worst, per flight) here")
    ap.add_argument("--gcs-pipeline", choices=("onboard", "truth"), default="onboard",
                    help="pipeline the ground station scores against: the onboard detections (as gcs detect does, "
                         "default) or the labels' (gcs detect --truth-pipeline: isolates the intruder detector)")
    ap.add_argument("--strict", action="store_true", help="exit 1 when an acceptance target is missed")
    a = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    if a.flights < 0 or a.frames_per_flight <= 0 or a.jobs <= 0:
        ap.error("--flights must be >= 0, --frames-per-flight and --jobs > 0")
    missing = [p for p in a.extra if not (p / "labels.jsonl").is_file()]
    if missing:
        ap.error(f"--extra {missing[0]}: not a recorded flight with labels.jsonl")
    if not a.flights and not a.extra:
        ap.error("nothing to score (--flights 0 and no --extra)")
    t0 = time.perf_counter()
    results = run(a)
    overall, bins = pool_bins(results)
    worst = worst_bins(bins)
    print(f"== ground station scored against the {a.gcs_pipeline} pipeline "
          f"({'gcs detect --pipeline <onboard detections>' if a.gcs_pipeline == 'onboard' else 'gcs detect --truth-pipeline'})")
    print(report(overall, bins, worst), flush=True)
    el = time.perf_counter() - t0
    print(f"== {overall['frames']} frames of {len(results)} flights in {el:.0f} s with {a.jobs} job(s) "
          f"(render {sum(r['render_s'] for r in results):.0f} s, onboard {sum(r['onboard_s'] for r in results):.0f} s, "
          f"gcs {sum(r['gcs_s'] for r in results):.0f} s of worker time)")
    if a.json:
        flights = [{"key": r["key"], "flight": r["flight"], "bins": r["bins"], "onboard": r["onboard"].to_dict(),
                    "gcs": r["gcs"].to_json()} for r in results]
        doc = {"config": {"flights": a.flights, "frames_per_flight": a.frames_per_flight, "seed0": a.seed0,
                          "extra": [str(p) for p in a.extra], "gcs_pipeline": a.gcs_pipeline},
               "targets": TARGETS, "overall": overall, "bins": bins, "worst": worst, "flights": flights,
               "seconds": el}
        a.json.parent.mkdir(parents=True, exist_ok=True)
        a.json.write_text(json.dumps(_clean(doc), indent=1) + "\n")
    missed = [k for k, w in worst.items() if not w["met"]]
    return 1 if a.strict and missed else 0


if __name__ == "__main__":
    sys.exit(main())
