"""Small-array statistics for the per-object hot path (detector and classifier run time)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

__all__ = ["percentiles"]


def percentiles(x: np.ndarray, qs: Sequence[float]) -> np.ndarray:
    """``np.percentile(x, qs, axis=0)`` (linear interpolation; equal to it within a few ulp) for
    non-empty ``(N,)`` or ``(N, k)`` arrays without NaN, by one ``np.partition``: several times
    faster than numpy's general implementation on the few hundred to few thousand points of one
    object. Returns float64 ``(len(qs),)`` or ``(len(qs), k)``; ``x`` is not modified."""
    n = x.shape[0]
    pos = np.asarray(qs, dtype=np.float64) / 100.0 * (n - 1)
    lo = np.floor(pos).astype(np.intp)
    hi = np.minimum(lo + 1, n - 1)
    part = np.partition(x, sorted({*lo.tolist(), *hi.tolist()}), axis=0)
    frac = (pos - lo).reshape((-1,) + (1,) * (x.ndim - 1))
    return part[lo] + frac * (part[hi] - part[lo])
