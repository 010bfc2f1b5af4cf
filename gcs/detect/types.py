"""Results of third-party interference detection (one :class:`FrameInterference` per depth frame).

Its JSON form is the spec's "Detector outputs / Third-party interference" line
(``docs/rgbd-dataset.md``): ``intruders`` lists the objects inside the right-of-way (and,
when ``DetectSettings.unknown_without_row`` is set, objects with no ROW decision). Extra keys
keep the rest so that nothing is silently lost: ``outside_row`` (third-party or unknown objects
outside the right-of-way), ``undecided`` (no pipeline route known), ``clutter`` (objects
classified as buildings, trees, walls, hoses: above the ground but not interference).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = ["CLASSES", "FrameInterference", "Intruder"]

#: Third-party class names reported by the ground station; ``unknown`` is an unclassified object
#: (still an intrusion when it is in the right-of-way).
CLASSES: tuple[str, ...] = ("person", "car", "truck", "excavator", "unknown")


def _r(v: float | None, nd: int = 4) -> float | None:
    return None if v is None else round(float(v), nd)


@dataclass
class Intruder:
    """One object above the ground that is neither ground nor pipeline.

    Positions: ``position`` is the 3D centroid in the depth camera frame (metres);
    ``local_ned`` north/east/down metres in the world frame of the pose; ``lat``/``lon``/
    ``alt`` WGS84 when a home is known. ``bbox`` is ``[u, v, w, h]`` in RGB pixels (depth
    pixels when the frame has no RGB); ``bbox_depth`` in depth pixels. ``size`` is
    ``(length, width, height)`` of the object in metres (footprint on the ground plane and
    height above it). ``distance_to_pipeline`` is the horizontal distance (in the ground
    plane) of its closest part to a pipeline centre line, None when no route is known.
    """

    class_name: str
    score: float
    bbox: tuple[int, int, int, int]
    position: np.ndarray
    distance_to_pipeline: float | None
    in_row: bool | None
    size: tuple[float, float, float]
    bbox_depth: tuple[int, int, int, int] = (0, 0, 0, 0)
    area_m2: float = 0.0
    fill: float = 1.0
    height_ratio: float = 1.0
    n_pixels: int = 0
    touches_border: bool = False
    class_scores: dict[str, float] = field(default_factory=dict)
    ground_position: np.ndarray | None = None  # footprint centre on the ground plane, camera frame
    world_position: np.ndarray | None = None  # footprint centre in the pose's world frame
    local_ned: np.ndarray | None = None
    lat: float | None = None
    lon: float | None = None
    alt: float | None = None
    row_source: str = "none"  # "segments" | "route" | "none"

    def to_json(self, extended: bool = True) -> dict[str, Any]:
        d: dict[str, Any] = {
            "class": self.class_name,
            "score": round(float(self.score), 4),
            "bbox": [int(v) for v in self.bbox],
            "position": [round(float(v), 4) for v in self.position],
            "distance_to_pipeline": _r(self.distance_to_pipeline),
        }
        if extended:
            d.update(
                in_row=self.in_row,
                size=[round(float(v), 4) for v in self.size],
                shape={"fill": round(float(self.fill), 3), "height_ratio": round(float(self.height_ratio), 3)},
                touches_border=bool(self.touches_border),
            )
            if self.local_ned is not None:
                d["local_ned"] = [round(float(v), 3) for v in self.local_ned]
            if self.lat is not None and self.lon is not None:
                d.update(lat=round(self.lat, 8), lon=round(self.lon, 8), alt=_r(self.alt, 2))
        return d


@dataclass
class FrameInterference:
    """All objects found in one frame, with timings (milliseconds) per stage."""

    frame: int
    ms: float
    intruders: list[Intruder] = field(default_factory=list)
    outside_row: list[Intruder] = field(default_factory=list)
    undecided: list[Intruder] = field(default_factory=list)
    clutter: list[Intruder] = field(default_factory=list)
    row_source: str = "none"
    plane: np.ndarray | None = None
    stages_ms: dict[str, float] = field(default_factory=dict)
    reason: str | None = None

    @property
    def objects(self) -> list[Intruder]:
        return [*self.intruders, *self.outside_row, *self.undecided, *self.clutter]

    def to_json(self) -> dict[str, Any]:
        d: dict[str, Any] = {
            "frame": int(self.frame),
            "ms": round(float(self.ms), 3),
            "intruders": [i.to_json() for i in self.intruders],
        }
        if self.outside_row:
            d["outside_row"] = [i.to_json() for i in self.outside_row]
        if self.undecided:
            d["undecided"] = [i.to_json() for i in self.undecided]
        if self.clutter:
            d["clutter"] = [i.to_json() for i in self.clutter]
        d["row_source"] = self.row_source
        if self.reason:
            d["reason"] = self.reason
        return d
