"""Haar-like features and their values exactly as OpenCV's cascade detector computes them.

Thesis 5.2.2.2.1 (eqs. 5-5 .. 5-8): rectangle sums from an integral image. What matters for a
trainer is that the value it learns a threshold on is bit-for-bit the value the detector
(``cv2.CascadeClassifier``, ``cascadedetect.cpp``) will compute at run time, so this module
mirrors the detector, not the thesis:

- A window is ``W x H`` 8-bit grey pixels; its integral image ``ii`` is ``(H+1, W+1)``.
- The variance normalisation uses the *inner* window ``(1, 1, W-2, H-2)`` with area ``A``:
  ``nf = sqrt(A * sum(I^2) - sum(I)^2)`` (``= A * std``) and ``vnf = float32(1 / nf)``.
- The detector accepts a window only when ``nf > 0`` and ``A * vnf < 0.1``, i.e. the inner
  standard deviation exceeds 10 grey levels; flatter windows are rejected before any stage
  (verified against OpenCV 5.1: a window of std 10.0 is never detected, 11.0 is).
- A feature is up to three rectangles ``(x, y, w, h, weight)`` in OpenCV's overlapping
  encoding (the whole feature with weight -1, then the "white" part(s) with +2/+3/+9, as
  ``opencv_traincascade`` writes them); its value is
  ``float32(sum_k weight_k * RectSum_k) * vnf`` in float32 arithmetic, and a stump sends the
  window left when ``value < threshold`` (both float32).

Tilted (45 degree) features are not implemented: OpenCV's rotated integral image has its own
off-by-one conventions and the BASIC/CORE sets suffice for the top-down views we train on.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

__all__ = [
    "FeatureSet",
    "HaarFeature",
    "KINDS",
    "FeatureMode",
    "WindowSet",
    "enumerate_features",
    "variance_norm",
    "feature_corners",
    "feature_values",
    "MIN_WINDOW_STD",
]

FeatureMode = Literal["BASIC", "CORE"]

#: Windows whose inner-window standard deviation is at most this (grey levels) are rejected by
#: OpenCV's HaarEvaluator::setWindow (``area * varianceNormFactor < 0.1``).
MIN_WINDOW_STD = 10.0


@dataclass(frozen=True)
class HaarFeature:
    """One upright Haar-like feature: rectangles ``(x, y, w, h, weight)`` in window pixels."""

    rects: tuple[tuple[int, int, int, int, float], ...]
    kind: str = ""

    def to_json(self) -> dict:
        return {"rects": [list(r) for r in self.rects], "kind": self.kind}

    @classmethod
    def from_json(cls, obj: dict) -> HaarFeature:
        rects = tuple((int(r[0]), int(r[1]), int(r[2]), int(r[3]), float(r[4])) for r in obj["rects"])
        return cls(rects=rects, kind=str(obj.get("kind", "")))


class FeatureSet(Sequence[HaarFeature]):
    """Many features as arrays: ``rects`` ``(F, 3, 5)`` float32 rows ``x, y, w, h, weight``
    (weight 0 = unused rectangle) and ``kinds`` ``(F,)`` indices into :data:`KINDS`.

    Indexing with an int gives a :class:`HaarFeature`; with an array, a sub-set.
    """

    def __init__(self, rects: np.ndarray, kinds: np.ndarray) -> None:
        self.rects = np.asarray(rects, np.float32).reshape(-1, 3, 5)
        self.kinds = np.asarray(kinds, np.int8).reshape(-1)

    def __len__(self) -> int:
        return int(self.rects.shape[0])

    def __getitem__(self, i):  # type: ignore[override]
        if isinstance(i, (int, np.integer)):
            r = self.rects[int(i)]
            rects = tuple((int(x), int(y), int(w), int(h), float(wt)) for x, y, w, h, wt in r if wt != 0)
            return HaarFeature(rects, KINDS[int(self.kinds[int(i)])])
        return FeatureSet(self.rects[i], self.kinds[i])


#: Feature type names, in :attr:`FeatureSet.kinds` order.
KINDS: tuple[str, ...] = ("x2", "y2", "x3", "y3", "x4", "y4", "x2_y2", "point")


def enumerate_features(width: int, height: int, mode: FeatureMode = "BASIC") -> FeatureSet:
    """All upright features of ``opencv_traincascade`` for a ``width x height`` window.

    BASIC: two-rectangle (x2, y2), three-rectangle (x3, y3) and the four-rectangle
    checkerboard (x2_y2). CORE adds the four-wide line features (x4, y4) and the
    centre-surround "point" feature. Encoding as ``CvHaarEvaluator::generateFeatures``
    (whole feature weight -1, white parts +2/+3/+9); the order is by type, then position
    and size (traincascade interleaves the types; the order only matters for reproducibility).
    """
    if width < 3 or height < 3:
        raise ValueError(f"window {width}x{height} is too small (need at least 3x3)")
    if mode not in ("BASIC", "CORE"):
        raise ValueError(f"unknown feature mode {mode!r} (BASIC or CORE)")
    W, H = width, height
    x, y, dx, dy = (a.ravel() for a in np.meshgrid(np.arange(W), np.arange(H), np.arange(1, W + 1),
                                                    np.arange(1, H + 1), indexing="ij"))
    parts, kinds = [], []

    def add(kind: str, ok: np.ndarray, r0, r1, r2=None) -> None:
        n = int(ok.sum())
        if n == 0:
            return
        rect = np.zeros((n, 3, 5), np.float32)
        for j, r in enumerate((r0, r1, r2)):
            if r is None:
                continue
            for c, v in enumerate(r):
                rect[:, j, c] = v[ok] if isinstance(v, np.ndarray) else v
        parts.append(rect)
        kinds.append(np.full(n, KINDS.index(kind), np.int8))

    add("x2", (x + 2 * dx <= W) & (y + dy <= H), (x, y, 2 * dx, dy, -1.0), (x + dx, y, dx, dy, 2.0))
    add("y2", (x + dx <= W) & (y + 2 * dy <= H), (x, y, dx, 2 * dy, -1.0), (x, y + dy, dx, dy, 2.0))
    add("x3", (x + 3 * dx <= W) & (y + dy <= H), (x, y, 3 * dx, dy, -1.0), (x + dx, y, dx, dy, 3.0))
    add("y3", (x + dx <= W) & (y + 3 * dy <= H), (x, y, dx, 3 * dy, -1.0), (x, y + dy, dx, dy, 3.0))
    if mode != "BASIC":
        add("x4", (x + 4 * dx <= W) & (y + dy <= H), (x, y, 4 * dx, dy, -1.0), (x + dx, y, 2 * dx, dy, 2.0))
        add("y4", (x + dx <= W) & (y + 4 * dy <= H), (x, y, dx, 4 * dy, -1.0), (x, y + dy, dx, 2 * dy, 2.0))
    add("x2_y2", (x + 2 * dx <= W) & (y + 2 * dy <= H), (x, y, 2 * dx, 2 * dy, -1.0), (x, y, dx, dy, 2.0),
        (x + dx, y + dy, dx, dy, 2.0))
    if mode != "BASIC":
        add("point", (x + 3 * dx <= W) & (y + 3 * dy <= H), (x, y, 3 * dx, 3 * dy, -1.0), (x + dx, y + dy, dx, dy, 9.0))
    return FeatureSet(np.concatenate(parts), np.concatenate(kinds))


def feature_corners(features: Sequence[HaarFeature] | FeatureSet, width: int) -> tuple[np.ndarray, np.ndarray]:
    """Integral-image corner indices and coefficients of each feature, ``(F, 12)`` each.

    The raw (un-normalised) value of feature ``f`` on a window with flattened integral image
    ``ii`` (row-major ``(H+1) x (W+1)``) is ``sum_j coef[f, j] * ii[index[f, j]]``. Unused
    slots have coefficient 0 (index 0).
    """
    if isinstance(features, FeatureSet):
        rects = features.rects
    else:
        rects = np.zeros((len(features), 3, 5), np.float32)
        for f, feat in enumerate(features):
            for j, r in enumerate(feat.rects):
                rects[f, j] = r
    stride = width + 1
    x, y, w, h, wt = (rects[..., k].astype(np.int64) if k < 4 else rects[..., k] for k in range(5))
    index = np.stack([y * stride + x, y * stride + x + w, (y + h) * stride + x, (y + h) * stride + x + w], axis=-1)
    coef = np.stack([wt, -wt, -wt, wt], axis=-1).astype(np.float32)
    index = np.where(coef != 0, index, 0).reshape(len(rects), 12).astype(np.int32)
    return index, coef.reshape(len(rects), 12)


def variance_norm(windows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """OpenCV's ``varianceNormFactor`` (float32) and "evaluated at all" flag of ``(N, H, W)``
    uint8 windows (inner window ``(1, 1, W-2, H-2)``; see the module docstring)."""
    N, H, W = windows.shape
    inner = windows[:, 1 : H - 1, 1 : W - 1].reshape(N, -1)
    s = inner.sum(axis=1, dtype=np.int64).astype(np.float64)
    sq = inner.astype(np.int32)
    q = np.einsum("ij,ij->i", sq, sq, dtype=np.int64).astype(np.float64)
    area = float((W - 2) * (H - 2))
    nf = area * q - s * s
    vnf = np.ones(N, np.float32)
    pos = nf > 0
    vnf[pos] = (1.0 / np.sqrt(nf[pos])).astype(np.float32)
    valid = pos & (area * vnf.astype(np.float64) < 0.1)
    return vnf, valid


@dataclass
class WindowSet:
    """A batch of ``N`` grey windows of one size, ready for feature evaluation.

    ``integral_t`` is the transposed flattened integral image, ``(P, N)`` float32 with
    ``P = (H+1)*(W+1)`` (float32 is exact: :func:`feature_values` checks that every partial
    sum is an integer below 2**24). ``vnf`` is OpenCV's ``varianceNormFactor`` (float32) and
    ``valid`` whether the detector evaluates the window at all (see module docstring).
    """

    width: int
    height: int
    integral_t: np.ndarray
    vnf: np.ndarray
    valid: np.ndarray

    @property
    def n(self) -> int:
        return int(self.vnf.shape[0])

    @classmethod
    def from_windows(cls, windows: np.ndarray) -> WindowSet:
        """Build from ``(N, H, W)`` uint8 windows."""
        win = np.asarray(windows)
        if win.ndim != 3 or win.dtype != np.uint8:
            raise ValueError(f"windows must be (N, H, W) uint8, got {win.shape} {win.dtype}")
        N, H, W = win.shape
        if W < 3 or H < 3:
            raise ValueError(f"window {W}x{H} is too small (need at least 3x3)")
        ii = np.zeros((N, H + 1, W + 1), np.int32)
        np.cumsum(np.cumsum(win, axis=1, dtype=np.int32), axis=2, out=ii[:, 1:, 1:])
        vnf, valid = variance_norm(win)
        integral_t = np.ascontiguousarray(ii.reshape(N, -1).T.astype(np.float32))
        return cls(W, H, integral_t, vnf, valid)

    def subset(self, keep: np.ndarray) -> WindowSet:
        """The windows selected by a boolean mask or index array."""
        return WindowSet(
            self.width,
            self.height,
            np.ascontiguousarray(self.integral_t[:, keep]),
            self.vnf[keep],
            self.valid[keep],
        )

    @staticmethod
    def concat(sets: list[WindowSet]) -> WindowSet:
        if not sets:
            raise ValueError("no window sets to concatenate")
        w, h = sets[0].width, sets[0].height
        if any(s.width != w or s.height != h for s in sets):
            raise ValueError("window sets of different sizes")
        return WindowSet(
            w,
            h,
            np.ascontiguousarray(np.concatenate([s.integral_t for s in sets], axis=1)),
            np.concatenate([s.vnf for s in sets]),
            np.concatenate([s.valid for s in sets]),
        )


def feature_values(ws: WindowSet, index: np.ndarray, coef: np.ndarray) -> np.ndarray:
    """Normalised feature values ``(F, N)`` float32, bit-identical to OpenCV's evaluator.

    ``index``/``coef`` come from :func:`feature_corners`. The raw value is an exact integer in
    float32; multiplying by the float32 ``vnf`` rounds exactly as the C++ ``float * float``.
    """
    F = index.shape[0]
    out = np.empty((F, ws.n), np.float32)
    if F == 0 or ws.n == 0:
        return out
    bound = float(np.abs(coef).sum(axis=1).max()) * 255.0 * ws.width * ws.height
    if bound >= 2**24:
        raise ValueError(
            f"window {ws.width}x{ws.height} too large for exact float32 feature sums with these features"
        )
    # 12 corner gathers per feature, accumulated in place (rows of N contiguous floats)
    np.multiply(ws.integral_t[index[:, 0]], coef[:, 0, None], out=out)
    tmp = np.empty_like(out)
    for j in range(1, index.shape[1]):
        c = coef[:, j]
        if not np.any(c):
            continue
        np.take(ws.integral_t, index[:, j], axis=0, out=tmp)
        tmp *= c[:, None]
        out += tmp
    out *= ws.vnf[None, :]
    return out
