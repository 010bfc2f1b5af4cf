"""Straight lines in the boundary image (thesis 4.3.2.5), four interchangeable detectors.

The thesis uses the probabilistic Hough transform. ``bench/bench_perception.py`` compares it
with OpenCV's LSD, ximgproc's FastLineDetector and EDLines (EdgeDrawing) on the same boundary
images (time per frame, and the end-to-end detection result); the detector's default is the
one that measured best there (see :data:`DEFAULT_METHOD` and the bench output). All take the
binary boundary image and return ``(N, 4)`` float32 ``x1, y1, x2, y2`` in pixels of that
image; minimum length and maximum gap are given in pixels by the caller, who derives them
from metres and the range.
"""

from __future__ import annotations

import math

import cv2
import numpy as np

__all__ = ["DEFAULT_METHOD", "LINE_METHODS", "LineDetector"]

LINE_METHODS = ("hough", "fld", "lsd", "edlines")
DEFAULT_METHOD = "fld"


class LineDetector:
    """Line segments of a binary (0/255 uint8) boundary image; ``method`` in :data:`LINE_METHODS`."""

    def __init__(self, method: str = DEFAULT_METHOD) -> None:
        if method not in LINE_METHODS:
            raise ValueError(f"unknown line method {method!r} (choose from {', '.join(LINE_METHODS)})")
        self.method = method
        self._cache: dict[tuple[int, int], object] = {}

    def detect(self, edges: np.ndarray, min_length: float, max_gap: float, gray: np.ndarray | None = None) -> np.ndarray:
        """Segments at least ``min_length`` px long, bridging gaps up to ``max_gap`` px (Hough only).

        Hough and FLD take the binary boundary image; LSD and EDLines are grey-level detectors and
        take ``gray`` (the 8-bit metric height map) when given, lines on the edges image otherwise.
        """
        min_length = max(float(min_length), 4.0)
        if self.method == "hough":
            votes = max(int(round(0.5 * min_length)), 4)
            out = cv2.HoughLinesP(edges, 1.0, math.pi / 360.0, votes, minLineLength=min_length,
                                  maxLineGap=max(float(max_gap), 1.0))
        elif self.method == "fld":
            key = (int(min_length), 0)
            det = self._cache.get(key)
            if det is None:
                det = cv2.ximgproc.createFastLineDetector(int(min_length), 1.5, 50.0, 50.0, 0, False)
                self._cache[key] = det
            out = det.detect(edges)  # type: ignore[attr-defined]
        elif self.method == "lsd":
            det = self._cache.get((0, 0))
            if det is None:
                det = cv2.createLineSegmentDetector(cv2.LSD_REFINE_STD)
                self._cache[(0, 0)] = det
            out = det.detect(edges if gray is None else gray)[0]  # type: ignore[attr-defined]
        else:
            key = (int(min_length), 1)
            det = self._cache.get(key)
            if det is None:
                det = cv2.ximgproc.createEdgeDrawing()
                p = cv2.ximgproc.EdgeDrawing.Params()
                p.MinPathLength = int(min_length)
                p.MinLineLength = int(min_length)
                p.GradientThresholdValue = 8  # height levels (see edges.height_edges)
                p.AnchorThresholdValue = 0
                p.LineFitErrorThreshold = 1.5
                det.setParams(p)  # type: ignore[attr-defined]
                self._cache[key] = det
            det.detectEdges(edges if gray is None else gray)  # type: ignore[attr-defined]
            out = det.detectLines()  # type: ignore[attr-defined]
        if out is None or len(out) == 0:
            return np.zeros((0, 4), np.float32)
        seg = np.asarray(out, dtype=np.float32).reshape(-1, 4)
        if self.method in ("lsd", "edlines"):
            ln = np.hypot(seg[:, 2] - seg[:, 0], seg[:, 3] - seg[:, 1])
            seg = seg[ln >= min_length]
        return seg
