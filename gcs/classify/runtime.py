"""Run time: classify one object's RGB region with the shipped cascades (thesis 5.2.2).

The ground station finds objects in depth and crops each one's RGB region (the object's box
padded by ``max(2, size // 8)``); the question for the cascades is "which class is this
region". Per region:

1. orientation once: the depth blob's ``mask`` moments when given (extents corrected for a
   dilated mask), else a rotated-rectangle fit
   to the box (:func:`gcs.classify.canonical.axes_from_image`); a class is only consulted for
   objects whose length lies in its size prior (``ClassSpec.size_px``);
2. per class, for both 180-degree directions of the axis: the canonical search image (object
   box at ``box_scale`` x the class window inside ``slack`` x the window) and one
   ``cv2.CascadeClassifier.detectMultiScale`` call over scales 1 .. slack (``scale_factor``
   1.06, no grouping) -- a few dozen windows, all of them in OpenCV's C++;
3. the class fires when at least ``min_hits`` windows (both directions together) pass every
   stage; its score is ``hits / (hits + min_hits)`` (0.5 at the threshold, towards 1 with
   more agreeing windows).

``classify_roi(bgr_roi, mask=None) -> [(class, score), ...]`` (best first, empty when no
cascade fires) uses the cascades in ``gcs/models`` and is what ``gcs.detect`` calls: 0.7 ms
per region with a mask, 1.2 ms without, for all four classes (``bench/bench_classify.py``).
"""

from __future__ import annotations

import logging
import threading
from collections.abc import Collection
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from gcs.classify.canonical import Axes, axes_from_image, mask_axes, search_images, to_gray
from gcs.classify.classes import CLASS_NAMES, MODELS_DIR, ClassSpec, class_spec

__all__ = ["ClassModel", "RoiClassifier", "classify_roi", "shipped_cascades", "DEFAULT_MIN_HITS"]

log = logging.getLogger(__name__)

#: Accepted windows needed for a class to fire (fixed beforehand; the ROC over it is in
#: ``gcs/models/README.md``).
DEFAULT_MIN_HITS = 2


@dataclass
class ClassModel:
    """One class's cascade and crop geometry."""

    spec: ClassSpec
    cascade: cv2.CascadeClassifier
    path: Path

    @classmethod
    def load(cls, spec: ClassSpec, path: str | Path | None = None) -> ClassModel:
        p = Path(path) if path is not None else spec.model_path
        if not p.is_file():
            raise FileNotFoundError(f"{p}: cascade not found (run `make models`)")
        cc = cv2.CascadeClassifier(str(p))
        if cc.empty():
            raise ValueError(f"{p}: not a loadable OpenCV cascade")
        w, h = cc.getOriginalWindowSize()
        if (w, h) != (spec.crop.width, spec.crop.height):
            raise ValueError(f"{p}: window {w}x{h}, class {spec.name} expects {spec.crop.width}x{spec.crop.height}")
        return cls(spec, cc, p)

    def search_images(self, gray: np.ndarray, axes: Axes) -> list[np.ndarray]:
        return search_images(gray, axes, self.spec.crop)

    def hits(self, gray: np.ndarray, axes: Axes, scale_factor: float = 1.06, size_scale: float = 1.0) -> int:
        """Windows accepted by every stage, over both directions of the axis (``gray``: the
        region in 8-bit grey); 0 for an object outside the class's size prior."""
        if not self.spec.in_range(axes.length, size_scale):
            return 0
        c = self.spec.crop
        n = 0
        for img in self.search_images(gray, axes):
            r = self.cascade.detectMultiScale(
                img, scaleFactor=scale_factor, minNeighbors=0, minSize=(c.width, c.height), maxSize=img.shape[1::-1]
            )
            n += len(r)
        return n


@dataclass
class RoiClassifier:
    """The class cascades together; ``classify`` answers "which class is this region"."""

    models: dict[str, ClassModel]
    min_hits: dict[str, int] = field(default_factory=dict)
    scale_factor: float = 1.06
    size_scale: float = 1.0  # object pixel size relative to the operating altitudes (see classes.py)

    def __post_init__(self) -> None:
        self._lock = threading.Lock()  # cv2.CascadeClassifier is not documented thread-safe

    @classmethod
    def load(cls, directory: str | Path | None = None, classes: tuple[str, ...] = CLASS_NAMES,
             min_hits: int | dict[str, int] = DEFAULT_MIN_HITS, size_scale: float = 1.0) -> RoiClassifier:
        """Load ``DIR/<class>.xml`` for each class (default: the shipped ``gcs/models``).

        ``size_scale``: how much larger objects appear in pixels than at the operating
        altitudes the cascades were trained for (1:50 rig at ~1.1 m, full size at ~50 m).
        """
        d = Path(directory) if directory is not None else MODELS_DIR
        missing = [c for c in classes if not (d / f"{c}.xml").is_file()]
        if len(missing) == len(classes):
            raise FileNotFoundError(f"{d}: no cascade found for {', '.join(classes)} (run `make models`)")
        for c in missing:
            # A ground station with one model missing still classifies the other classes; the
            # size classifier of gcs.detect remains the second opinion for the missing one.
            log.warning("%s: cascade not found (run `make models`); class %r is not classified by a cascade",
                        d / f"{c}.xml", c)
        models = {c: ClassModel.load(class_spec(c), d / f"{c}.xml") for c in classes if c not in missing}
        mh = min_hits if isinstance(min_hits, dict) else {c: int(min_hits) for c in classes}
        return cls(models, mh, size_scale=size_scale)

    @staticmethod
    def axes(bgr_roi: np.ndarray, mask: np.ndarray | None = None) -> Axes:
        """Orientation of the object in the region: mask moments (:func:`mask_axes`), else the
        rectangle fit (:func:`axes_from_image`)."""
        if mask is not None:
            m = np.asarray(mask, bool)
            if m.shape != bgr_roi.shape[:2]:
                raise ValueError(f"mask {m.shape} does not match the region {bgr_roi.shape[:2]}")
            if m.any():
                return mask_axes(m)
        return axes_from_image(bgr_roi if bgr_roi.ndim == 3 else cv2.cvtColor(bgr_roi, cv2.COLOR_GRAY2BGR))

    def hits(self, bgr_roi: np.ndarray, mask: np.ndarray | None = None,
             classes: Collection[str] | None = None, size_scale: float | None = None) -> dict[str, int]:
        """Accepted-window counts per class for one region (``classes``: only these cascades;
        ``size_scale``: this object's pixel scale against the training geometry, default the
        classifier's)."""
        scale = self.size_scale if size_scale is None else float(size_scale)
        roi = np.asarray(bgr_roi)
        if roi.ndim not in (2, 3) or roi.shape[0] < 2 or roi.shape[1] < 2 or roi.dtype != np.uint8:
            raise ValueError(f"region must be an (H, W[, 3]) uint8 image, got {roi.shape} {roi.dtype}")
        axes = self.axes(roi, mask)
        gray = to_gray(roi)
        with self._lock:
            return {name: m.hits(gray, axes, self.scale_factor, scale) for name, m in self.models.items()
                    if classes is None or name in classes}

    def classify(self, bgr_roi: np.ndarray, mask: np.ndarray | None = None,
                 classes: Collection[str] | None = None, size_scale: float | None = None) -> list[tuple[str, float]]:
        """``[(class, score)]`` of the classes whose cascade fires, best first (``classes``: consult
        only these cascades, default all; ``size_scale`` as in :meth:`hits`)."""
        out = []
        for name, n in self.hits(bgr_roi, mask, classes, size_scale).items():
            k = self.min_hits.get(name, DEFAULT_MIN_HITS)
            if n >= k:
                out.append((name, n / (n + k)))
        return sorted(out, key=lambda cs: -cs[1])


_default: RoiClassifier | None = None
_default_lock = threading.Lock()


def shipped_cascades() -> RoiClassifier:
    """The shipped cascades (loaded once); raises FileNotFoundError when they are missing."""
    global _default
    with _default_lock:
        if _default is None:
            _default = RoiClassifier.load()
        return _default


def classify_roi(bgr_roi: np.ndarray, mask: np.ndarray | None = None,
                 classes: Collection[str] | None = None, size_scale: float | None = None) -> list[tuple[str, float]]:
    """Classify one object region (BGR uint8, the detector's padded box) with the shipped cascades.

    ``mask``: the object's pixels in the region (e.g. its depth blob projected into RGB), used
    for the orientation when given. Returns ``[(class, score)]`` best first (scores 0.5..1),
    empty when no class fires. ``classes``: consult only these cascades (default: all).
    ``size_scale``: the object's RGB pixels per full-size metre over
    :data:`gcs.classify.classes.NOMINAL_PX_PER_M` (another camera or range; default 1).
    """
    return shipped_cascades().classify(bgr_roi, mask, classes, size_scale)
