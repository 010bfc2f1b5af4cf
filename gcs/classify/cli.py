"""``python -m gcs train-cascade`` and ``python -m gcs eval-cascade``.

Training (``opencv_traincascade``'s options, same defaults)::

    python -m gcs train-cascade --pos DIR|LIST|pos.npy --neg DIR|LIST|neg.npy [...] --out model.xml
        [--size 24x24 | --class car] [--stages 20] [--num-pos 2000] [--num-neg 2000]
        [--min-hit-rate 0.995] [--max-false-alarm 0.5] [--weight-trim-rate 0.95]
        [--max-weak-count 100] [--mode BASIC|CORE] [--max-features N] [--work DIR] [--seed 0]

Evaluation::

    python -m gcs eval-cascade model.xml --test DIR [--class car] [--no-mask] [--json FILE]
    python -m gcs eval-cascade haarcascade_fullbody.xml --test DIR --detect person

``--test DIR`` is a region set (``DIR/rois.jsonl``, written by ``python -m gcs.classify.data``)
or an OpenCV info list file (detection mode).
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
from pathlib import Path

import numpy as np

from gcs.classify.classes import CLASS_NAMES, class_spec

__all__ = ["train_main", "eval_main"]

log = logging.getLogger(__name__)


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected WxH, got {text!r}") from None
    if w < 3 or h < 3:
        raise argparse.ArgumentTypeError(f"window {w}x{h} too small")
    return w, h


def _load_negatives(specs: list[str], width: int, height: int) -> list[np.ndarray]:
    from gcs.classify.train.samples import SampleError, load_negative_images

    out: list[np.ndarray] = []
    for spec in specs:
        p = Path(spec)
        if p.suffix == ".npy":
            try:
                arr = np.load(p, allow_pickle=False)
            except (OSError, ValueError) as exc:
                raise SampleError(f"{p}: not a readable .npy array ({exc})") from exc
            if arr.ndim != 3 or arr.dtype != np.uint8:
                raise SampleError(f"{p}: expected (N, H, W) uint8 images, got {arr.shape} {arr.dtype}")
            if arr.shape[1] < height or arr.shape[2] < width:
                raise SampleError(f"{p}: images {arr.shape[2]}x{arr.shape[1]} are smaller than the {width}x{height} window")
            out += list(arr)
        else:
            out += load_negative_images(p, width, height)
    return out


def train_main(argv: list[str]) -> int:
    """Train a cascade and write its OpenCV XML; 0 on success, 1 on bad input."""
    from gcs.classify.train.samples import SampleError, load_positives
    from gcs.classify.train.trainer import TrainParams, train_cascade

    ap = argparse.ArgumentParser(prog="python -m gcs train-cascade", description="train a Haar cascade (OpenCV XML)")
    ap.add_argument("--pos", required=True, help="positives: image directory, OpenCV info list or .npy windows")
    ap.add_argument("--neg", required=True, nargs="+", help="negative images: directories, list files or .npy stacks")
    ap.add_argument("--out", required=True, type=Path, help="cascade XML to write (updated after every stage)")
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--size", type=_size, default=None, help="window WxH (default 24x24)")
    g.add_argument("--class", dest="cls", choices=CLASS_NAMES,
                   help="use a shipped class's window and run-time search geometry (negative pyramid 1.06)")
    ap.add_argument("--stages", type=int, default=20)
    ap.add_argument("--num-pos", type=int, default=2000, help="positives per stage (0 = all)")
    ap.add_argument("--num-neg", type=int, default=2000, help="negative windows per stage")
    ap.add_argument("--min-hit-rate", type=float, default=0.995)
    ap.add_argument("--max-false-alarm", type=float, default=0.5)
    ap.add_argument("--weight-trim-rate", type=float, default=0.95)
    ap.add_argument("--max-weak-count", type=int, default=100)
    ap.add_argument("--mode", choices=("BASIC", "CORE"), default="BASIC")
    ap.add_argument("--max-features", type=int, default=0, help="random subset of the feature pool (0 = all)")
    ap.add_argument("--min-acceptance", type=float, default=0.0,
                    help="stop when the negatives' acceptance ratio falls below (0 = max-false-alarm^stages)")
    ap.add_argument("--neg-scale-factor", type=float, default=None, help="negative pyramid step (default 1.25)")
    ap.add_argument("--max-mem-mb", type=int, default=1500, help="per-stage sorted-feature cache bound")
    ap.add_argument("--work", type=Path, default=None, help="work directory: per-stage state, resumable")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--jobs", type=int, default=2, help="threads")
    ap.add_argument("--quiet", action="store_true", help="no progress bars")
    a = ap.parse_args(argv)
    if a.cls:
        spec = class_spec(a.cls).crop
        width, height = spec.width, spec.height
        nsf = a.neg_scale_factor or 1.06
    else:
        width, height = a.size or (24, 24)
        nsf = a.neg_scale_factor or 1.25
    try:
        params = TrainParams(
            width=width, height=height, mode=a.mode, num_stages=a.stages, num_pos=a.num_pos, num_neg=a.num_neg,
            min_hit_rate=a.min_hit_rate, max_false_alarm=a.max_false_alarm, weight_trim_rate=a.weight_trim_rate,
            max_weak_count=a.max_weak_count, min_acceptance=a.min_acceptance, max_features=a.max_features,
            max_mem_mb=a.max_mem_mb, neg_scale_factor=nsf, seed=a.seed, n_jobs=a.jobs,
        )
        params.validate()
        pos = load_positives(a.pos, width, height)
        neg = _load_negatives(a.neg, width, height)
        log.info("%d positives, %d negative images, window %dx%d", len(pos), len(neg), width, height)
        rep = train_cascade(pos, neg, params, work_dir=a.work, out=a.out, progress=not a.quiet)
    except (SampleError, ValueError, OSError) as exc:
        print(f"train-cascade: {exc}", file=sys.stderr)
        return 1
    print(f"{a.out}: {len(rep.cascade.stages)} stages, "
          f"{sum(len(s.stumps) for s in rep.cascade.stages)} weak classifiers, {rep.seconds:.1f} s ({rep.stop_reason})")
    for s in rep.stages:
        print(f"  stage {s.index:2d}: {s.weak:3d} stumps  hit {s.hit_rate:.4f}  fa {s.false_alarm:.4f}  "
              f"neg acceptance {s.acceptance_ratio:.3g}  {s.seconds:.1f} s")
    return 0


def _print_region_eval(ev, min_hits: int) -> None:
    print(f"class {ev.name}: {len(ev.hits_pos)} positive regions, {len(ev.hits_neg)} negative regions")
    print(f"  min_hits {min_hits}: sensitivity {ev.sensitivity(min_hits):.4f}  specificity {ev.specificity(min_hits):.4f}"
          f"  ({float(ev.ms.mean()):.2f} ms/region)")
    fp = ev.false_positives_by_kind(min_hits)
    if fp:
        print("  false positives by kind: " + ", ".join(f"{k} {v}" for k, v in sorted(fp.items())))
    print("  ROC  min_hits   TPR     FPR")
    for m, t, f in ev.roc():
        print(f"       {m:4d}    {t:.4f}  {f:.4f}")


def eval_main(argv: list[str]) -> int:
    """Evaluate a cascade on a test set; 0 on success, 1 on bad input."""
    from gcs.classify.runtime import DEFAULT_MIN_HITS

    ap = argparse.ArgumentParser(prog="python -m gcs eval-cascade", description="evaluate a Haar cascade on a test set")
    ap.add_argument("model", type=Path, help="cascade XML")
    ap.add_argument("--test", required=True, type=Path, help="region set directory (rois.jsonl) or OpenCV info list")
    ap.add_argument("--class", dest="cls", choices=CLASS_NAMES, help="class of the model (default: from the file name)")
    ap.add_argument("--detect", metavar="KIND", help="detection mode on the region set: KIND regions are the positives")
    ap.add_argument("--no-mask", action="store_true", help="orient regions without their masks (rectangle fit)")
    ap.add_argument("--min-hits", type=int, default=DEFAULT_MIN_HITS, help="region mode decision threshold")
    ap.add_argument("--scale-factor", type=float, default=1.05, help="detection mode pyramid step")
    ap.add_argument("--json", type=Path, default=None, help="also write the results as JSON")
    a = ap.parse_args(argv)
    try:
        if not a.model.is_file():
            raise ValueError(f"{a.model}: cascade not found")
        result = _evaluate_cascade(a)
        if result["mode"] == "detection":
            print(f"{a.model}: {result['objects']} objects in {result['images']} images")
            print("  minNeighbors  recall   FP/image")
            for row in result["table"]:
                print(f"  {row['min_neighbors']:8d}      {row['recall']:.4f}   {row['fp_per_image']:.4f}")
    except (ValueError, OSError) as exc:
        print(f"eval-cascade: {exc}", file=sys.stderr)
        return 1
    if a.json:
        a.json.write_text(json.dumps(result, indent=1) + "\n")
    return 0


def _evaluate_cascade(a: argparse.Namespace) -> dict:
    """Detection mode on an OpenCV info list or on a region set (``--detect``), else region mode."""
    from gcs.classify.data import read_roi_set
    from gcs.classify.evaluate import evaluate_detection, evaluate_regions, read_info_list, region_detection_images
    from gcs.classify.runtime import ClassModel

    if a.test.is_file():
        ev = evaluate_detection(a.model, read_info_list(a.test), scale_factor=a.scale_factor)
        return {"mode": "detection", "objects": ev.n_objects, "images": ev.n_images, "table": ev.table()}
    rois = read_roi_set(a.test)
    if a.detect:
        import cv2

        cc = cv2.CascadeClassifier(str(a.model))
        if cc.empty():
            raise ValueError(f"{a.model}: not a loadable OpenCV cascade")
        images = region_detection_images(rois, a.detect, tuple(cc.getOriginalWindowSize()))
        ev = evaluate_detection(a.model, images, scale_factor=a.scale_factor)
        return {"mode": "detection", "positive_kind": a.detect, "objects": ev.n_objects,
                "images": ev.n_images, "table": ev.table()}
    name = a.cls or a.model.stem
    if name not in CLASS_NAMES:
        raise ValueError(f"{a.model}: cannot tell the class from the file name; give --class or --detect")
    model = ClassModel.load(class_spec(name), a.model)
    rev = evaluate_regions(model, rois, use_mask=not a.no_mask)
    _print_region_eval(rev, a.min_hits)
    return {"mode": "regions", "mask": not a.no_mask, **rev.summary(a.min_hits)}
