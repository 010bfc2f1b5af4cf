"""Per-frame pipeline detection result, shared by the detectors, the navigator and the link.

Its JSON form is exactly the spec's "Detector outputs / Pipeline endpoints" line.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = ["PipelineDetection", "PipeSegment"]


@dataclass
class PipeSegment:
    """One straight visible stretch of pipe centre line, depth camera frame, metres."""

    endpoints: np.ndarray  # (2, 3) float64
    height: float  # centre line above the ground plane, m
    score: float  # 0..1 confidence

    @property
    def length(self) -> float:
        return float(np.linalg.norm(self.endpoints[1] - self.endpoints[0]))

    def to_json(self) -> dict[str, Any]:
        return {
            "endpoints": [[round(float(v), 5) for v in p] for p in self.endpoints],
            "height": round(float(self.height), 5),
            "score": round(float(self.score), 4),
        }

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> PipeSegment:
        return cls(np.asarray(d["endpoints"], dtype=np.float64).reshape(2, 3), float(d.get("height", 0.0)),
                   float(d.get("score", 1.0)))


@dataclass
class PipelineDetection:
    """Whether a pipeline is in view, its segments and the ground plane ``[A, B, C, D]``.

    The plane is in the depth camera frame with (A, B, C) unit and D > 0 (camera on the
    positive side); None when no plane could be fitted. ``reason`` explains a negative result
    (e.g. ``"no valid depth"``); ``ms`` is the wall time spent on the frame.
    """

    frame: int
    pipeline: bool
    plane: np.ndarray | None = None
    segments: list[PipeSegment] = field(default_factory=list)
    ms: float = 0.0
    reason: str | None = None
    stages_ms: dict[str, float] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        d: dict[str, Any] = {
            "frame": self.frame,
            "pipeline": bool(self.pipeline),
            "ms": round(float(self.ms), 3),
            "plane": None if self.plane is None else [round(float(v), 6) for v in self.plane],
            "segments": [s.to_json() for s in self.segments],
        }
        if self.reason:
            d["reason"] = self.reason
        return d

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> PipelineDetection:
        plane = d.get("plane")
        return cls(
            frame=int(d["frame"]),
            pipeline=bool(d.get("pipeline", False)),
            plane=None if plane is None else np.asarray(plane, dtype=np.float64),
            segments=[PipeSegment.from_json(s) for s in d.get("segments", [])],
            ms=float(d.get("ms", 0.0)),
            reason=d.get("reason"),
        )
