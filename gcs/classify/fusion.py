"""Pluggable object classification: the Haar cascades (thesis 5.2.2) plus a 3D size opinion.

The thesis classifies each object's RGB region with Haar cascades alone. Depth gives us what a
single image cannot: the object's true size. :class:`SizeClassifier` compares the object's
footprint length/width, height above ground and footprint fill with typical full-scale
dimensions of each class (mission scale applied, so the rig's 1:50 models and real vehicles
use the same table), and is always available. :class:`CascadeClassifier` wraps the shipped
cascades (``gcs.classify``) when they are installed. :class:`FusedClassifier` combines both.
An object no class explains is ``unknown`` and is still reported: an unclassified object in the
right-of-way is still an intrusion.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Collection, Sequence
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import cv2
import numpy as np

from gcs.classify.classes import NOMINAL_PX_PER_M

__all__ = [
    "CLUTTER_CLASSES",
    "CascadeClassifier",
    "Classifier",
    "FusedClassifier",
    "ObjectCandidate",
    "Prototype",
    "SizeClassifier",
    "default_classifier",
]

log = logging.getLogger(__name__)


@dataclass
class ObjectCandidate:
    """What a classifier may look at for one object.

    ``size``: (length, width, height) metres as measured (model scale); ``scale``: model to
    full size ratio (0.02 for the 1:50 rig); ``fill``: visible top area / (length x width);
    ``roi``: BGR crop of the RGB image around the object (None without RGB); ``roi_mask``:
    the object's depth pixels projected into that crop (bool, same height and width);
    ``touches_border``: the object is cut by the image border (its size is a lower bound);
    ``height_ratio``: median / top height of its points (a box-bodied truck ~0.9, an
    excavator's tracks, body, cab and boom ~0.5); ``px_per_m``: RGB pixels per metre (model
    scale) at the object's range, ``fx_rgb / z`` (None: unknown).
    """

    size: tuple[float, float, float]
    scale: float = 1.0
    fill: float = 1.0
    height_ratio: float = 0.8
    area_m2: float = 0.0
    roi: np.ndarray | None = None
    roi_mask: np.ndarray | None = None
    touches_border: bool = False
    px_per_m: float | None = None

    @property
    def full_size(self) -> np.ndarray:
        return np.asarray(self.size, dtype=np.float64) / max(self.scale, 1e-9)


@runtime_checkable
class Classifier(Protocol):
    """Maps an object to ``[(class, score)]`` (scores 0..1, best first; may be empty)."""

    def classify(self, obj: ObjectCandidate) -> list[tuple[str, float]]: ...


@dataclass(frozen=True)
class Prototype:
    """Typical full-scale dimensions of a class and their log-normal spread."""

    name: str
    length: float
    width: float
    height: float
    fill: float
    sigma: tuple[float, float, float, float]  # log-spread of length, width, height; absolute for fill
    height_ratio: float = 0.8
    height_ratio_sigma: float = 0.15


#: Full-scale dimensions of the third-party classes (typical published figures): adult
#: standing (footprint from above ~0.6 x 0.3 m with the arms, 1.75 m), mid-size car
#: (4.5 x 1.8 x 1.5 m), rigid two/three-axle truck (9 x 2.55 x 3.4 m with the cab, box-like:
#: its footprint is full), 20 t crawler excavator with boom and arm (8.5 m long, 3.4 m wide
#: with the swung upper structure, 3.8 m at the boom; tracks, body and a thin boom make its
#: footprint half empty). ``fill`` is the visible top area over length x width.
THIRD_PARTY_PROTOTYPES: tuple[Prototype, ...] = (
    Prototype("person", 0.55, 0.32, 1.75, 0.90, (0.40, 0.40, 0.15, 0.25), 0.75, 0.2),
    Prototype("car", 4.50, 1.80, 1.50, 0.95, (0.15, 0.12, 0.12, 0.15), 0.75, 0.2),
    Prototype("truck", 9.00, 2.55, 3.40, 0.95, (0.25, 0.10, 0.18, 0.12), 0.75, 0.2),
    Prototype("excavator", 8.50, 3.40, 3.80, 0.50, (0.30, 0.18, 0.25, 0.20), 0.55, 0.2),
)
#: Things that are above the ground but are not third-party interference: buildings, trees,
#: walls, hoses/cables lying on the ground, posts (utility poles, pipeline marker posts, masts:
#: ~0.3 m across and several metres tall, a shape no third-party class has -- a person is a
#: third of that tall for the same footprint; it is also what a patch of sensor speckle floating
#: above the ground looks like). Reported as ``clutter``, never as intruders.
CLUTTER_PROTOTYPES: tuple[Prototype, ...] = (
    Prototype("building", 12.0, 8.0, 6.0, 0.95, (0.40, 0.35, 0.35, 0.15), 0.9, 0.15),
    Prototype("tree", 6.0, 5.5, 8.0, 0.75, (0.45, 0.45, 0.35, 0.20), 0.8, 0.15),
    Prototype("wall", 7.0, 0.30, 1.05, 0.90, (0.40, 0.40, 0.35, 0.20), 0.9, 0.15),
    Prototype("hose", 12.0, 1.5, 0.45, 0.25, (0.40, 0.80, 0.30, 0.20), 0.8, 0.2),
    Prototype("post", 0.35, 0.30, 5.0, 0.90, (0.40, 0.40, 0.35, 0.25), 0.85, 0.2),
)
DEFAULT_PROTOTYPES: tuple[Prototype, ...] = THIRD_PARTY_PROTOTYPES + CLUTTER_PROTOTYPES
CLUTTER_CLASSES: tuple[str, ...] = tuple(p.name for p in CLUTTER_PROTOTYPES)
THIRD_PARTY_CLASSES: tuple[str, ...] = tuple(p.name for p in THIRD_PARTY_PROTOTYPES)


@dataclass
class SizeClassifier:
    """Class likelihood from the object's 3D size (Gaussian in log-dimensions).

    A cut-off object (``touches_border``) is only penalised for being *larger* than a class in
    length/width, since its visible footprint is a lower bound; its fill counts half and its
    height profile not at all. ``unknown`` wins when even the best class is more than
    ``max_sigma`` standard deviations off in some dimension.
    """

    prototypes: Sequence[Prototype] = DEFAULT_PROTOTYPES
    max_sigma: float = 3.5

    def __post_init__(self) -> None:
        p = self.prototypes
        self._names = [q.name for q in p]
        self._mu = np.log([[q.length, q.width, q.height] for q in p])  # (P, 3)
        self._sigma = np.array([q.sigma[:3] for q in p], dtype=np.float64)
        self._fill = np.array([q.fill for q in p])
        self._fill_sigma = np.array([q.sigma[3] for q in p])
        self._ratio = np.array([q.height_ratio for q in p])
        self._ratio_sigma = np.array([q.height_ratio_sigma for q in p])

    def classify(self, obj: ObjectCandidate) -> list[tuple[str, float]]:
        full = np.maximum(obj.full_size, 1e-6)
        # order length >= width, whatever the measured orientation
        length, width = max(full[0], full[1]), min(full[0], full[1])
        x = np.log([length, width, full[2]])
        zz = np.empty((len(self._names), 5))
        zz[:, :3] = (x[None, :] - self._mu) / self._sigma
        if obj.touches_border:
            np.maximum(zz[:, :2], 0.0, out=zz[:, :2])  # seen smaller than the class: allowed
            # the visible part's fill still says "solid box" or "sparse"; its height profile does not
            zz[:, 3] = (obj.fill - self._fill) / (2.0 * self._fill_sigma)
            zz[:, 4] = 0.0
        else:
            zz[:, 3] = (obj.fill - self._fill) / self._fill_sigma
            zz[:, 4] = (obj.height_ratio - self._ratio) / self._ratio_sigma
        ll = -0.5 * np.einsum("pk,pk->p", zz, zz)
        worst = np.abs(zz).max(axis=1)
        names = self._names
        prob = np.exp(ll - ll.max())
        prob /= prob.sum()
        best = int(np.argmax(ll))
        if worst[best] > self.max_sigma:
            # no class explains every dimension: unknown, keeping the closest classes as opinion
            out = [("unknown", float(max(0.5, 1.0 - prob[best])))]
            out += [(names[i], float(prob[i]) * 0.5) for i in np.argsort(-prob)[:2] if prob[i] > 1e-3]
            return out
        order = np.argsort(-prob)
        return [(names[i], float(prob[i])) for i in order if prob[i] > 1e-3]


@dataclass
class CascadeClassifier:
    """Adapter to the shipped Haar cascades: ``fn(bgr_roi, mask=None) -> [(class, score)]``
    (``gcs.classify.runtime.classify_roi``; empty when no cascade fires).

    :meth:`load` returns None when the cascades are not installed (``make models``), so the
    detector falls back to the size opinion alone.
    """

    fn: Callable[..., list[tuple[str, float]]]

    @classmethod
    def load(cls) -> CascadeClassifier | None:
        try:
            from gcs.classify.runtime import classify_roi, shipped_cascades
        except ImportError:
            return None
        try:
            shipped_cascades()
        except (OSError, ValueError, RuntimeError) as exc:
            log.warning("Haar cascades not usable (%s); classifying by 3D size only", exc)
            return None
        return cls(classify_roi)

    def classify(self, obj: ObjectCandidate, classes: Collection[str] | None = None) -> list[tuple[str, float]]:
        """``classes``: consult only these cascades (default: all)."""
        if obj.roi is None or obj.roi.size == 0 or min(obj.roi.shape[:2]) < 4:
            return []
        if classes is not None and not classes:
            return []
        mask = obj.roi_mask if obj.roi_mask is not None and obj.roi_mask.shape == obj.roi.shape[:2] else None
        kwargs: dict = {}
        if classes is not None:
            kwargs["classes"] = classes
        if obj.px_per_m is not None and obj.px_per_m > 0:
            # the cascades' size priors are in pixels of the training geometry: rescale them for this
            # camera and range (pixels per full-size metre against the nominal)
            kwargs["size_scale"] = obj.px_per_m * obj.scale / NOMINAL_PX_PER_M
        try:
            out = self.fn(np.ascontiguousarray(obj.roi), mask, **kwargs)
        except (ValueError, cv2.error) as exc:  # a bad crop must never stop the frame
            log.debug("cascade failed on a %s crop: %s", obj.roi.shape, exc)
            return []
        return sorted(((str(c), float(s)) for c, s in out if classes is None or c in classes), key=lambda cs: -cs[1])


@dataclass
class FusedClassifier:
    """The size opinion, re-weighted by the cascades' (a product of experts).

    The size classifier gives a distribution over every class (third-party, clutter, unknown).
    A cascade that fires for class ``c`` with score ``s`` multiplies ``c``'s probability by
    ``1 + boost * s``; classes the cascades did not fire for, or know nothing about (clutter),
    keep theirs. So the cascades decide between classes the object's size allows (a truck or an
    excavator of that size) but cannot turn a 7 m tall tree into an excavator, which a weighted
    sum of the two opinions would. No cascade firing is no evidence (they miss small regions).

    Only the cascades that could change the decision run: class ``c`` is consulted when
    ``(1 + boost) * p_size(c)`` reaches the size opinion's best probability (a class the size
    rules out cannot win however its cascade fires). On our flights this runs 1-2 of the four
    cascades per object instead of all four.
    """

    size: Classifier = field(default_factory=lambda: SizeClassifier())
    cascade: CascadeClassifier | None = None
    boost: float = 4.0

    def classify(self, obj: ObjectCandidate) -> list[tuple[str, float]]:
        base = dict(self.size.classify(obj))
        if not base:
            base = {"unknown": 1.0}
        if self.cascade is not None:
            best = max(base.values())
            worth_asking = [c for c in THIRD_PARTY_CLASSES if (1.0 + self.boost) * base.get(c, 1e-3) >= best]
            for c, sc in self.cascade.classify(obj, classes=worth_asking):
                base[c] = base.get(c, 1e-3) * (1.0 + self.boost * sc)
        total = sum(base.values())
        return sorted(((c, v / total) for c, v in base.items()), key=lambda cs: -cs[1])


def default_classifier(use_cascades: bool = True) -> Classifier:
    """The size classifier, fused with the shipped cascades when they are installed."""
    cascade = CascadeClassifier.load() if use_cascades else None
    if cascade is not None:
        log.info("classifying with Haar cascades + 3D size")
    return FusedClassifier(SizeClassifier(), cascade)
