"""The third-party classes the shipped cascades recognise, and how each one's crops are made.

Windows follow each class's top-down shape with the major axis horizontal (thesis 5.2.2
trained one cascade per object type; the window sizes here are ours): cars are about 2.4:1,
rigid trucks 3-4:1, excavators with boom and arm 2-3:1 (the swing widens them), and a person
seen from above is an ellipse of shoulders about 1.7:1 that covers only ~6 x 4 pixels at the
operating altitudes (1:50 rig at 1.0-1.2 m, or full size at 40-60 m), hence its small window.

``forward`` is the direction, in the canonical crop, that the object's front is turned to in
the training crops: vehicles face +x (the major axis runs front to back); a person faces +y
(the shoulders are the major axis).

``size_px`` is the object length (major axis, region pixels) over which a class's cascade is
consulted at all: the 0.5-99.5 % range of the training objects at the operating altitudes
(person 5-15, car 31-60, excavator 61-126, truck 63-133 px) widened by 0.6x / 1.7x. A cascade
trained on 6-pixel people has no business judging a building shrunk to its window -- the
same prior ``detectMultiScale`` expresses with ``minSize``/``maxSize``. At another altitude
scale the range (``RoiClassifier(size_scale=...)``): objects twice as large in pixels, 2.0.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from gcs.classify.canonical import CropSpec

__all__ = ["ClassSpec", "CLASS_SPECS", "CLASS_NAMES", "MODELS_DIR", "class_spec"]

#: Where the shipped cascade XML files live (package data).
MODELS_DIR = Path(__file__).resolve().parent.parent / "models"

#: RGB pixels per full-size metre at which the cascades' size priors were measured: the training
#: renders' 525-px focal length at the nominal 55 m (full size) or 1.1 m (1:50 rig) range. An
#: object seen by another camera or from another range has ``size_scale`` = its own pixels per
#: full-size metre over this (``RoiClassifier.classify(..., size_scale=...)``).
NOMINAL_PX_PER_M: float = 525.0 / 55.0


@dataclass(frozen=True)
class ClassSpec:
    name: str
    crop: CropSpec
    size_px: tuple[float, float]
    forward: tuple[float, float] = (1.0, 0.0)

    def in_range(self, length_px: float, size_scale: float = 1.0) -> bool:
        """Whether an object of ``length_px`` (major axis, pixels) is within the class's size prior."""
        return self.size_px[0] * size_scale <= length_px <= self.size_px[1] * size_scale

    @property
    def model_path(self) -> Path:
        return MODELS_DIR / f"{self.name}.xml"


CLASS_SPECS: dict[str, ClassSpec] = {
    "excavator": ClassSpec("excavator", CropSpec(40, 16), (37.0, 215.0)),
    "truck": ClassSpec("truck", CropSpec(48, 14), (38.0, 225.0)),
    "car": ClassSpec("car", CropSpec(36, 16), (18.5, 102.0)),
    "person": ClassSpec("person", CropSpec(14, 8, margin=0.2), (3.0, 26.0), forward=(0.0, 1.0)),
}
CLASS_NAMES: tuple[str, ...] = tuple(CLASS_SPECS)


def class_spec(name: str) -> ClassSpec:
    try:
        return CLASS_SPECS[name]
    except KeyError:
        raise ValueError(f"unknown class {name!r} (known: {', '.join(CLASS_NAMES)})") from None
