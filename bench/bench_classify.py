"""Haar cascades: trainer kernels, OpenCV equivalence, run-time speed and per-class accuracy.

    .venv/bin/python bench/bench_classify.py [--test DIR] [--models DIR] [--json FILE]

``--test`` is a held-back region set (``python -m gcs.classify.data ... --test N`` writes
``DIR/test``; default ``var/cascade-data/test``). Without one, a small set is rendered on the
spot (8 scenes, ~20 s) and the accuracy figures are indicative only. Timings on a shared
machine are noisy; the script prints what it measured.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from gcs.classify.canonical import search_images, to_gray  # noqa: E402
from gcs.classify.cascade import Cascade  # noqa: E402
from gcs.classify.classes import CLASS_NAMES, MODELS_DIR, class_spec  # noqa: E402
from gcs.classify.data import read_roi_set, render_scene_rois  # noqa: E402
from gcs.classify.evaluate import (  # noqa: E402
    confusion,
    evaluate_detection,
    evaluate_regions,
    region_detection_images,
)
from gcs.classify.haar import WindowSet, enumerate_features, feature_corners  # noqa: E402
from gcs.classify.runtime import DEFAULT_MIN_HITS, ClassModel, RoiClassifier  # noqa: E402
from gcs.classify.scan import emulate_detect  # noqa: E402
from gcs.classify.train.boost import SortedFeatures  # noqa: E402


def bench_kernels(n_features: int = 30000, n_samples: int = 4000) -> dict:
    rng = np.random.default_rng(0)
    wins = rng.integers(0, 256, (n_samples, 16, 36)).astype(np.uint8)
    ws = WindowSet.from_windows(wins)
    feats = enumerate_features(36, 16)
    sel = np.sort(rng.choice(len(feats), n_features, replace=False))
    idx, coef = feature_corners(feats[sel], 36)
    t0 = time.perf_counter()
    sf = SortedFeatures(ws, idx, coef, n_jobs=2)
    t_pre = time.perf_counter() - t0
    w = rng.random(n_samples)
    y = rng.random(n_samples) < 0.5
    t0 = time.perf_counter()
    for _ in range(3):
        sf.best_split(np.where(y, w, 0.0), np.where(~y, w, 0.0))
    t_round = (time.perf_counter() - t0) / 3
    out = {"features": n_features, "samples": n_samples, "precompute_s": round(t_pre, 2),
           "round_s": round(t_round, 3), "ns_per_feature_sample": round(t_round * 1e9 / (n_features * n_samples), 2)}
    print(f"trainer kernels ({n_features} features x {n_samples} samples, 2 threads): "
          f"sort once {t_pre:.1f} s, one boosting round {t_round:.2f} s ({out['ns_per_feature_sample']} ns per feature-sample)")
    return out


def bench_equivalence(models: dict[str, ClassModel], rois) -> dict:
    """Raw detections of OpenCV and of the Python emulation on run-time search images."""
    same = total = images = 0
    for name, m in models.items():
        casc = Cascade.read_xml(m.path)
        for r in rois[:60]:
            axes = RoiClassifier.axes(r.bgr, r.mask)
            c = class_spec(name).crop
            for img in search_images(to_gray(r.bgr), axes, c):
                got = m.cascade.detectMultiScale(img, 1.06, 0, minSize=(c.width, c.height), maxSize=img.shape[::-1])
                exp, _ = emulate_detect(casc, img, 1.06, (c.width, c.height), img.shape[::-1])
                a = {tuple(map(int, q)) for q in np.asarray(got).reshape(-1, 4)}
                b = {tuple(map(int, q)) for q in exp}
                same += a == b
                images += 1
                total += len(a)
    print(f"OpenCV vs Python evaluator on {images} search images: {same} identical detection sets ({total} detections)")
    return {"images": images, "identical": same, "detections": total}


def bench_runtime(clf: RoiClassifier, rois) -> dict:
    out = {}
    for use_mask in (True, False):
        ms = []
        for r in rois:
            t0 = time.perf_counter()
            clf.classify(r.bgr, r.mask if use_mask else None)
            ms.append((time.perf_counter() - t0) * 1000.0)
        ms = np.asarray(ms)
        key = "with_mask" if use_mask else "without_mask"
        out[key] = {"mean_ms": round(float(ms.mean()), 3), "p95_ms": round(float(np.percentile(ms, 95)), 3)}
        print(f"classify_roi ({key.replace('_', ' ')}, 4 cascades): {ms.mean():.2f} ms per region mean, "
              f"p95 {np.percentile(ms, 95):.2f} ms -> {5 * ms.mean():.1f} ms for a frame with 5 objects")
    return out


def _dilated(rois, px: int):
    k = np.ones((2 * px + 1, 2 * px + 1), np.uint8)
    return [dataclasses.replace(r, mask=cv2.dilate(r.mask.astype(np.uint8), k).astype(bool)) for r in rois]


def bench_accuracy(models: dict[str, ClassModel], clf: RoiClassifier, rois) -> dict:
    out: dict = {"classes": {}}
    print(f"\nper-class results on {len(rois)} held-back regions (min_hits {DEFAULT_MIN_HITS}); orientation from the")
    print("exact mask, the mask grown by 2 px (like a dilated depth blob), or the box fit without a mask:")
    print(f"  {'class':10s} {'orient':8s} {'pos':>5s} {'neg':>5s} {'sensitivity':>11s} {'specificity':>11s} "
          f"{'ms/region':>9s}  false positives")
    grown = _dilated(rois, 2)
    for name, m in models.items():
        out["classes"][name] = {}
        for key, label, regions, use_mask in (("mask", "mask", rois, True), ("mask_grown2", "mask+2px", grown, True),
                                              ("no_mask", "fit", rois, False)):
            ev = evaluate_regions(m, regions, use_mask=use_mask)
            s = ev.summary(DEFAULT_MIN_HITS)
            out["classes"][name][key] = s
            fp = ", ".join(f"{k} {v}" for k, v in sorted(s["false_positives_by_kind"].items())) or "-"
            print(f"  {name:10s} {label:8s} {s['positives']:5d} {s['negatives']:5d} "
                  f"{s['sensitivity']:11.4f} {s['specificity']:11.4f} {s['ms_mean']:9.2f}  {fp}")
    for use_mask in (True, False):
        table, _ = confusion(clf, rois, use_mask=use_mask)
        key = "confusion_mask" if use_mask else "confusion_no_mask"
        out[key] = table
        cols = [*CLASS_NAMES, "none"]
        print(f"\nconfusion ({'mask' if use_mask else 'rectangle fit'}): rows = true kind, columns = best class")
        print("  " + f"{'':10s}" + "".join(f"{c:>10s}" for c in cols))
        for kind in sorted(table):
            print("  " + f"{kind:10s}" + "".join(f"{table[kind].get(c, 0):10d}" for c in cols))
    return out


def bench_fullbody(rois) -> dict:
    path = Path(cv2.data.haarcascades) / "haarcascade_fullbody.xml"
    if not path.is_file():
        print("haarcascade_fullbody.xml not in this OpenCV build")
        return {}
    cc = cv2.CascadeClassifier(str(path))
    win = tuple(cc.getOriginalWindowSize())
    res = {}
    for target in (2.0, 4.0):
        images = region_detection_images(rois, "person", win, target=target)
        ev = evaluate_detection(path, images, min_neighbors=[0, 1, 3])
        res[f"upscaled_x{target:g}"] = ev.table()
        row = ", ".join(f"minNeighbors {r['min_neighbors']}: recall {r['recall']:.3f}, FP/image {r['fp_per_image']:.3f}"
                        for r in ev.table())
        print(f"OpenCV haarcascade_fullbody.xml on {ev.n_objects} person regions (object box = {target:g} x window): {row}")
    return res


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--test", type=Path, default=ROOT / "var" / "cascade-data" / "test")
    ap.add_argument("--models", type=Path, default=MODELS_DIR)
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument("--no-kernels", action="store_true")
    a = ap.parse_args()
    report: dict = {}
    if not a.no_kernels:
        report["kernels"] = bench_kernels()
    try:
        models = {c: ClassModel.load(class_spec(c), a.models / f"{c}.xml") for c in CLASS_NAMES}
    except (FileNotFoundError, ValueError) as exc:
        print(f"no cascades to benchmark ({exc})")
        return 0
    clf = RoiClassifier(models, {c: DEFAULT_MIN_HITS for c in models})
    if (a.test / "rois.jsonl").exists():
        rois = read_roi_set(a.test)
        print(f"test regions: {a.test} ({len(rois)})")
    else:
        t0 = time.perf_counter()
        rois = [r for i in range(8) for r in render_scene_rois(424242, i)]
        print(f"test regions: {len(rois)} rendered on the spot in {time.perf_counter() - t0:.0f} s (no {a.test})")
    report["equivalence"] = bench_equivalence(models, rois)
    report["runtime"] = bench_runtime(clf, rois)
    report["accuracy"] = bench_accuracy(models, clf, rois)
    report["fullbody"] = bench_fullbody(rois)
    if a.json:
        a.json.write_text(json.dumps(report, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
