"""Evaluation of cascades: per-region class decisions (the ground station's use) and plain
detection on images (any cascade, e.g. OpenCV's shipped ones).

Region mode (thesis 5.3, Table 5-1): every held-back region is canonicalised and searched as
at run time (:class:`gcs.classify.runtime.ClassModel`); for the class's own regions the
*sensitivity* is the fraction where the cascade fires, for every other region (other classes,
clutter, pipe, bare ground) the *specificity* is the fraction where it stays silent. ROC
points are taken over the number of accepted windows required (``min_hits``, the analogue of
``minNeighbors``).

Detection mode: ``detectMultiScale`` on whole images (each region upscaled so the object's
box spans ``target`` times the window); recall is the fraction of objects with a detection
whose centre lies in the object's box, false positives are all other detections, reported
per image, for each ``minNeighbors``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from gcs.classify.canonical import inner_box, to_gray
from gcs.classify.data import RoiSample
from gcs.classify.runtime import ClassModel, RoiClassifier

__all__ = ["RegionEval", "DetectionEval", "evaluate_regions", "evaluate_detection", "read_info_list", "confusion"]


@dataclass
class RegionEval:
    """Per-region results of one class cascade."""

    name: str
    hits_pos: np.ndarray  # accepted windows on each region of the class
    hits_neg: np.ndarray  # ... on every other region
    neg_kinds: list[str]
    ms: np.ndarray  # wall time per region (this class only), milliseconds

    def sensitivity(self, min_hits: int) -> float:
        return float((self.hits_pos >= min_hits).mean()) if len(self.hits_pos) else float("nan")

    def specificity(self, min_hits: int) -> float:
        return float((self.hits_neg < min_hits).mean()) if len(self.hits_neg) else float("nan")

    def roc(self, thresholds: range | list[int] = range(1, 11)) -> list[tuple[int, float, float]]:
        """``(min_hits, true positive rate, false positive rate)`` points."""
        return [(m, self.sensitivity(m), 1.0 - self.specificity(m)) for m in thresholds]

    def false_positives_by_kind(self, min_hits: int) -> dict[str, int]:
        out: dict[str, int] = {}
        for k, h in zip(self.neg_kinds, self.hits_neg, strict=True):
            if h >= min_hits:
                out[k] = out.get(k, 0) + 1
        return out

    def summary(self, min_hits: int) -> dict:
        return {
            "class": self.name,
            "positives": int(len(self.hits_pos)),
            "negatives": int(len(self.hits_neg)),
            "min_hits": min_hits,
            "sensitivity": round(self.sensitivity(min_hits), 4),
            "specificity": round(self.specificity(min_hits), 4),
            "false_positives_by_kind": self.false_positives_by_kind(min_hits),
            "ms_mean": round(float(self.ms.mean()), 3) if len(self.ms) else None,
            "roc": [{"min_hits": m, "tpr": round(t, 4), "fpr": round(f, 4)} for m, t, f in self.roc()],
        }


def evaluate_regions(model: ClassModel, rois: list[RoiSample], *, use_mask: bool = True,
                     scale_factor: float = 1.06, size_scale: float = 1.0) -> RegionEval:
    """Run one class cascade on every region the way :class:`RoiClassifier` does."""
    hp, hn, kinds, ms = [], [], [], []
    for r in rois:
        t0 = time.perf_counter()
        axes = RoiClassifier.axes(r.bgr, r.mask if use_mask else None)
        n = model.hits(to_gray(r.bgr), axes, scale_factor, size_scale)
        ms.append((time.perf_counter() - t0) * 1000.0)
        if r.kind == model.spec.name:
            hp.append(n)
        else:
            hn.append(n)
            kinds.append(r.kind)
    return RegionEval(model.spec.name, np.asarray(hp, int), np.asarray(hn, int), kinds, np.asarray(ms))


def confusion(classifier: RoiClassifier, rois: list[RoiSample], *, use_mask: bool = True
              ) -> tuple[dict[str, dict[str, int]], np.ndarray]:
    """Rows: true kind; columns: the classifier's best class (``none`` when nothing fires).
    Also returns the wall time per region (all classes), milliseconds."""
    table: dict[str, dict[str, int]] = {}
    ms = []
    for r in rois:
        t0 = time.perf_counter()
        out = classifier.classify(r.bgr, r.mask if use_mask else None)
        ms.append((time.perf_counter() - t0) * 1000.0)
        best = out[0][0] if out else "none"
        row = table.setdefault(r.kind, {})
        row[best] = row.get(best, 0) + 1
    return table, np.asarray(ms)


@dataclass
class DetectionEval:
    """Detection-mode results over ``min_neighbors`` values."""

    min_neighbors: list[int]
    recall: list[float] = field(default_factory=list)
    fp_per_image: list[float] = field(default_factory=list)
    n_objects: int = 0
    n_images: int = 0

    def table(self) -> list[dict]:
        return [
            {"min_neighbors": m, "recall": round(r, 4), "fp_per_image": round(f, 4)}
            for m, r, f in zip(self.min_neighbors, self.recall, self.fp_per_image, strict=True)
        ]


def _detect_all(cc: cv2.CascadeClassifier, gray: np.ndarray, scale_factor: float) -> np.ndarray:
    r = cc.detectMultiScale(gray, scaleFactor=scale_factor, minNeighbors=0)
    return np.asarray(r, np.int64).reshape(-1, 4)


def _group(rects: np.ndarray, m: int) -> np.ndarray:
    if m <= 0 or len(rects) == 0:
        return rects
    grouped, _ = cv2.groupRectangles([list(map(int, r)) for r in rects], m, 0.2)
    return np.asarray(grouped, np.int64).reshape(-1, 4)


def _score_image(dets: np.ndarray, boxes: list[tuple[int, int, int, int]]) -> tuple[int, int]:
    """(objects found, false detections): a detection counts for an object when its centre is in the box."""
    used = np.zeros(len(dets), bool)
    found = 0
    for x, y, w, h in boxes:
        if len(dets) == 0:
            continue
        cx = dets[:, 0] + dets[:, 2] / 2.0
        cy = dets[:, 1] + dets[:, 3] / 2.0
        hit = (cx >= x) & (cx <= x + w) & (cy >= y) & (cy <= y + h)
        if hit.any():
            found += 1
            used |= hit
    return found, int((~used).sum())


def evaluate_detection(cascade_path: str | Path, images: list[tuple[np.ndarray, list[tuple[int, int, int, int]]]],
                       *, min_neighbors: list[int] | None = None, scale_factor: float = 1.05) -> DetectionEval:
    """Recall and false positives per image of a cascade on grey ``images`` with object boxes."""
    cc = cv2.CascadeClassifier(str(cascade_path))
    if cc.empty():
        raise ValueError(f"{cascade_path}: not a loadable OpenCV cascade")
    mns = list(min_neighbors if min_neighbors is not None else range(0, 7))
    raw = [(_detect_all(cc, g, scale_factor), boxes) for g, boxes in images]
    ev = DetectionEval(mns, n_objects=sum(len(b) for _, b in images), n_images=len(images))
    for m in mns:
        found = fp = 0
        for dets, boxes in raw:
            f, p = _score_image(_group(dets, m), boxes)
            found += f
            fp += p
        ev.recall.append(found / ev.n_objects if ev.n_objects else float("nan"))
        ev.fp_per_image.append(fp / max(ev.n_images, 1))
    return ev


def region_detection_images(rois: list[RoiSample], positive_kind: str, window: tuple[int, int],
                            target: float = 2.0) -> list[tuple[np.ndarray, list[tuple[int, int, int, int]]]]:
    """Regions as detection-test images: each upscaled so its object box is ``target`` times
    the window's larger side; boxes only for ``positive_kind`` regions."""
    out = []
    for r in rois:
        bx, by, bw, bh = inner_box(r.bgr.shape)
        f = max(1.0, target * max(window) / max(bw, bh))
        g = to_gray(r.bgr)
        g = cv2.resize(g, (round(g.shape[1] * f), round(g.shape[0] * f)), interpolation=cv2.INTER_LINEAR)
        pad = max(window)
        g = cv2.copyMakeBorder(g, pad, pad, pad, pad, cv2.BORDER_REPLICATE)
        boxes = [(int(bx * f) + pad, int(by * f) + pad, int(bw * f), int(bh * f))] if r.kind == positive_kind else []
        out.append((g, boxes))
    return out


def read_info_list(path: str | Path) -> list[tuple[np.ndarray, list[tuple[int, int, int, int]]]]:
    """An OpenCV ``info`` list (``path n x y w h ...``; ``path 0`` or a bare path = no object)."""
    path = Path(path)
    try:
        lines = path.read_text().splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise ValueError(f"{path}: cannot read annotation list ({exc})") from exc
    out = []
    for lineno, line in enumerate(lines, 1):
        parts = line.split()
        if not parts or parts[0].startswith("#"):
            continue
        p = Path(parts[0]) if Path(parts[0]).is_absolute() else path.parent / parts[0]
        img = cv2.imread(str(p), cv2.IMREAD_GRAYSCALE)
        if img is None:
            raise ValueError(f"{p}: missing or unreadable image (listed in {path}:{lineno})")
        try:
            n = int(parts[1]) if len(parts) > 1 else 0
            boxes = [tuple(int(v) for v in parts[2 + 4 * i : 6 + 4 * i]) for i in range(n)]
        except ValueError as exc:
            raise ValueError(f"{path}:{lineno}: expected 'path n x y w h ...'") from exc
        if any(len(b) != 4 for b in boxes):
            raise ValueError(f"{path}:{lineno}: {n} boxes announced, fewer given")
        out.append((img, boxes))
    if not out:
        raise ValueError(f"{path}: no images listed")
    return out
