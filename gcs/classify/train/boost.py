"""One cascade stage: Gentle AdaBoost over regression stumps on Haar features (vectorised).

This is ``opencv_traincascade``'s default stage learner (``-bt GAB -maxDepth 1``), which
differs from the discrete AdaBoost of thesis eqs. 5-9 .. 5-13 (the thesis describes Viola-Jones'
original; Gentle AdaBoost is what OpenCV's own cascades were trained with and is more stable):

- labels ``y`` in {-1, +1}; initial weights uniform ``1/N`` (traincascade's ``CvBoost``);
- each round fits the stump minimising the weighted squared error ``sum w (y - f(x))^2``: for
  a split of the samples sorted by feature value, the leaves are the weighted means of ``y``
  on either side and the best split maximises ``S_L^2/W_L + S_R^2/W_R`` (``S = sum w y``,
  ``W = sum w``);
- ``w <- w * exp(-y f(x))``, renormalised; weight trimming: the lightest samples whose weights
  sum to ``1 - weight_trim_rate`` are left out of the next stump's fit (not of the update);
- after each stump the stage threshold is set so that a fraction ``min_hit_rate`` of the
  positives pass (traincascade's ``isErrDesired``), and the stage is complete when the
  negatives' pass rate (false alarm) is at most ``max_false_alarm`` or ``max_weak_count``
  stumps were added.

Speed: the feature values of all samples are computed once per stage and each feature's
sample order is sorted once (:class:`SortedFeatures`, int16 indices, batched so memory is
bounded); a boosting round is then one gather + cumulative sum per feature, run on
``n_jobs`` threads (numpy releases the GIL).
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from gcs.classify.cascade import Stage, Stump, opencv_stage_threshold
from gcs.classify.haar import WindowSet, feature_values

__all__ = ["BoostParams", "SortedFeatures", "StageResult", "train_stage"]

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class BoostParams:
    """Stage learner parameters (traincascade names: -minHitRate -maxFalseAlarmRate ...)."""

    min_hit_rate: float = 0.995
    max_false_alarm: float = 0.5
    weight_trim_rate: float = 0.95
    max_weak_count: int = 100


@dataclass
class StageResult:
    stage: Stage
    hit_rate: float
    false_alarm: float
    seconds: float


class SortedFeatures:
    """For every candidate feature, the samples' order by value and the usable split points.

    ``order[f]`` sorts the samples by feature ``f`` (stable); ``split_ok[f, k]`` is true when
    the ``k``-th and ``k+1``-th sorted values differ, i.e. a threshold can separate them.
    Memory: ``F * N * (2 + 1)`` bytes for ``N < 32768`` samples.
    """

    def __init__(
        self,
        ws: WindowSet,
        index: np.ndarray,
        coef: np.ndarray,
        *,
        batch: int = 1024,
        n_jobs: int = 2,
        progress: Callable[[int], None] | None = None,
    ) -> None:
        self.ws, self.index, self.coef = ws, index, coef
        F, N = index.shape[0], ws.n
        self.order = np.empty((F, N), np.int16 if N < 2**15 else np.int32)
        self.split_ok = np.empty((F, max(N - 1, 0)), bool)
        self.batch = batch
        self.split_batch = 128  # rows per best-split task: temporaries stay in cache
        self.n_jobs = max(1, n_jobs)

        def work(lo: int) -> int:
            hi = min(lo + batch, F)
            vals = feature_values(ws, index[lo:hi], coef[lo:hi])
            order = np.argsort(vals, axis=1, kind="stable")
            sv = np.take_along_axis(vals, order, axis=1)
            self.order[lo:hi] = order
            np.greater(sv[:, 1:], sv[:, :-1], out=self.split_ok[lo:hi])
            return hi - lo

        with ThreadPoolExecutor(self.n_jobs) as ex:
            for done in ex.map(work, range(0, F, batch)):
                if progress is not None:
                    progress(done)

    @property
    def n_features(self) -> int:
        return int(self.order.shape[0])

    def values(self, f: int) -> np.ndarray:
        """Exact (OpenCV-identical) values of candidate feature ``f`` on all samples."""
        return feature_values(self.ws, self.index[f : f + 1], self.coef[f : f + 1])[0]

    def best_split(self, w_pos: np.ndarray, w_neg: np.ndarray) -> tuple[int, int, float]:
        """The (feature, sorted position, score) maximising ``S_L^2/W_L + S_R^2/W_R``.

        ``w_pos``/``w_neg`` are the per-sample weights of positives/negatives (zero for the
        other class and for trimmed samples). Position ``k`` puts sorted samples ``0..k`` left.
        """
        wc = (w_pos.astype(np.float32) + 1j * w_neg.astype(np.float32)).astype(np.complex64)
        # each side must hold a real share of the weight: float32 prefix sums are only good to
        # ~1e-6 of the total, and a split that leaves round-off on one side is no split
        eps = np.float32(1e-5 * (_fsum(w_pos) + _fsum(w_neg)))
        F = self.n_features
        step = self.split_batch

        def work(lo: int) -> tuple[float, int, int]:
            hi = min(lo + step, F)
            g = wc[self.order[lo:hi]]  # fancy indexing with int16 is ~3x faster than np.take
            np.cumsum(g, axis=1, out=g)
            # totals from the same prefix sums (not an exact sum): left + right stays consistent
            tot = g[:, -1:]
            Wt, St = tot.real + tot.imag, tot.real - tot.imag
            c = g[:, :-1]
            pl, nl = c.real, c.imag
            wl = pl + nl
            sl = pl - nl
            wr = Wt - wl
            sr = St - sl
            ok = self.split_ok[lo:hi] & (wl > eps) & (wr > eps)
            np.maximum(wl, eps, out=wl)
            np.maximum(wr, eps, out=wr)
            score = sl * sl
            score /= wl
            sr *= sr
            sr /= wr
            score += sr
            score *= ok
            j = int(np.argmax(score))
            f, k = divmod(j, score.shape[1])
            return float(score[f, k]), lo + f, k

        with ThreadPoolExecutor(self.n_jobs) as ex:
            results = list(ex.map(work, range(0, F, step)))
        best = max(results, key=lambda r: r[0])
        return best[1], best[2], best[0]


def _fsum(a: np.ndarray) -> float:
    """Correctly rounded sum: independent of memory alignment (numpy's pairwise sum is not)."""
    return math.fsum(a.tolist())


def _split_threshold(lo: np.float32, hi: np.float32) -> np.float32:
    """A float32 threshold ``t`` with ``lo < t <= hi`` (OpenCV sends ``value < t`` left)."""
    t = np.float32((np.float64(lo) + np.float64(hi)) / 2.0)
    if not t > lo:
        t = np.nextafter(lo, np.float32(np.inf))
    return t


def _trim_mask(w: np.ndarray, rate: float) -> np.ndarray:
    """traincascade's ``trim_weights``: drop the lightest samples holding ``1 - rate`` of the weight."""
    if rate >= 1.0:
        return w > 0
    sw = np.sort(w)
    cs = np.cumsum(sw)
    i = int(np.searchsorted(cs, cs[-1] * (1.0 - rate), side="right"))
    thr = sw[i] if i < len(sw) else np.inf
    return w >= thr


def train_stage(
    ws: WindowSet,
    y: np.ndarray,
    sorted_features: SortedFeatures,
    feature_ids: np.ndarray,
    params: BoostParams,
    *,
    on_weak: Callable[[int, float, float], None] | None = None,
) -> StageResult:
    """Boost one stage on the windows ``ws`` with labels ``y`` (+1 object, -1 background).

    ``feature_ids[f]`` is the cascade-wide feature number of candidate ``f`` of
    ``sorted_features``; the returned stumps refer to those numbers. ``on_weak(n, hit, fa)``
    is called after every stump (progress reporting).
    """
    t0 = time.perf_counter()
    y = np.asarray(y, np.float64)
    pos, neg = y > 0, y < 0
    n_pos, n_neg = int(pos.sum()), int(neg.sum())
    if n_pos == 0 or n_neg == 0:
        raise ValueError(f"a stage needs positives and negatives (got {n_pos} and {n_neg})")
    w = np.full(ws.n, 1.0 / ws.n)
    active = np.ones(ws.n, bool)
    F = np.zeros(ws.n, np.float64)  # stage sums, accumulated exactly as OpenCV does
    stumps: list[Stump] = []
    threshold, hit, fa = 0.0, 1.0, 1.0
    while len(stumps) < params.max_weak_count:
        wa = np.where(active, w, 0.0)
        f, k, _score = sorted_features.best_split(np.where(pos, wa, 0.0), np.where(neg, wa, 0.0))
        vals = sorted_features.values(f)
        sv = vals[sorted_features.order[f]]
        thr = _split_threshold(sv[k], sv[min(k + 1, len(sv) - 1)]) if k + 1 < len(sv) else np.float32(np.inf)
        left = vals < thr
        wl, wr = _fsum(wa[left]), _fsum(wa[~left])
        if wl <= 0 or wr <= 0:
            log.warning("stage boosting stopped after %d stumps: no split separates the weighted samples", len(stumps))
            break
        lv = np.float32(_fsum(wa[left] * y[left]) / wl) if wl > 0 else np.float32(0.0)
        rv = np.float32(_fsum(wa[~left] * y[~left]) / wr) if wr > 0 else np.float32(0.0)
        out = np.where(left, np.float64(lv), np.float64(rv))
        F += out
        stumps.append(Stump(int(feature_ids[f]), float(thr), float(lv), float(rv)))
        # w <- w exp(-y f): four distinct factors, computed once (bit-reproducible, unlike a
        # vectorised exp whose SIMD and scalar paths can differ by an ulp with alignment)
        a, b = float(lv), float(rv)
        w *= np.where(left, np.where(pos, math.exp(-a), math.exp(a)), np.where(pos, math.exp(-b), math.exp(b)))
        w /= _fsum(w)
        active = _trim_mask(w, params.weight_trim_rate)
        # stage threshold for the hit rate (traincascade isErrDesired)
        ev = np.sort(F[pos])
        idx = min(int((1.0 - params.min_hit_rate) * n_pos), n_pos - 1)
        threshold = float(np.float32(ev[idx]))
        cv_thr = opencv_stage_threshold(threshold)
        hit = float((F[pos] >= cv_thr).mean())
        fa = float((F[neg] >= cv_thr).mean())
        if on_weak is not None:
            on_weak(len(stumps), hit, fa)
        if fa <= params.max_false_alarm:
            break
    return StageResult(Stage(stumps, threshold), hit, fa, time.perf_counter() - t0)
