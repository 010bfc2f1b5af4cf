"""Ground plane by RANSAC (thesis Algorithm 1, corrected) with a least-squares refit.

Planes are ``[A, B, C, D]`` with ``A x + B y + C z + D = 0`` in the depth camera frame (metres),
``(A, B, C)`` unit and ``D > 0`` so that the camera is on the positive side: the signed distance
``A x + B y + C z + D`` of a point is then its height above the ground.

Differences from the thesis, and why:

- Iteration count. Algorithm 1 line 6 uses ``N = log(1 - alpha) / log(1 - (1 - e))``, the count
  for one-point samples; a plane needs three points, so ``N = log(1 - alpha) / log(1 - (1 - e)^3)``
  (:func:`ransac_iterations`). ``e`` is re-estimated from the best support found so far
  (adaptive RANSAC), so a frame whose ground covers 90 % of the image stops after a handful of
  hypotheses instead of the worst-case count.
- The tie-break is the thesis's (equal support -> smaller spread of the inlier distances), but
  hypotheses are scored in vectorised batches of 8 on a thousand subsampled points, not on the
  full 300 k-point cloud (a batch of 24 scored three times the hypotheses the adaptive count
  asks for at 80-90 % ground: the previous frame's plane often misses after an attitude change,
  18 % support on a flight6 frame, and the first batch then decides), the spread only for the
  batch's best-supported hypotheses, and the winner is refined by total least squares on its inliers
  (twice: inliers are re-selected with the refined plane), which removes the 3-point
  hypothesis's noise from the result.
- Temporal prior. The previous frame's plane is scored first; when it still fits, its support
  makes the adaptive count collapse to a few iterations, and it keeps a large object (a roof,
  a truck) from stealing the ground when the ground is briefly the minority.
- Hypotheses whose normal is tilted more than ``max_tilt`` from the expected "down" direction
  (from the camera mount) are rejected: a wall or a building face is never the ground.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from onboard.geometry import cross

__all__ = ["PlaneFit", "fit_plane_lsq", "orient_plane", "plane_distances", "ransac_iterations", "ransac_plane"]


@dataclass
class PlaneFit:
    """Result of :func:`ransac_plane`.

    ``plane`` is ``[A, B, C, D]`` (float64, unit normal, D > 0); ``sigma`` is the RMS residual of
    the points within twice the inlier threshold, metres (the frame's measured depth noise when
    the ground is flat).
    """

    plane: np.ndarray
    inliers: int
    n_points: int
    sigma: float
    spread: float
    iterations: int
    from_prior: bool

    @property
    def inlier_ratio(self) -> float:
        return self.inliers / max(self.n_points, 1)


def ransac_iterations(alpha: float, outlier_ratio: float, sample_size: int = 3, max_iterations: int = 1000) -> int:
    """Hypotheses needed to draw one all-inlier ``sample_size``-point sample with probability ``alpha``.

    ``N = log(1 - alpha) / log(1 - (1 - e)^s)`` (Fischler & Bolles); clamped to
    ``[1, max_iterations]``.
    """
    if not 0.0 < alpha < 1.0:
        raise ValueError(f"alpha must be in (0, 1), got {alpha}")
    w = (1.0 - min(max(outlier_ratio, 0.0), 1.0)) ** sample_size
    if w >= 1.0 - 1e-12:
        return 1
    if w <= 1e-12:
        return max_iterations
    n = math.log(1.0 - alpha) / math.log(1.0 - w)
    return int(min(max(math.ceil(n), 1), max_iterations))


def orient_plane(plane: np.ndarray) -> np.ndarray:
    """Normalise ``[A, B, C, D]`` to a unit normal with ``D >= 0`` (camera on the positive side)."""
    p = np.asarray(plane, dtype=np.float64).reshape(4).copy()
    n = float(np.linalg.norm(p[:3]))
    if n <= 0:
        raise ValueError("degenerate plane normal")
    p /= n
    if p[3] < 0:
        p = -p
    return p


def plane_distances(points: np.ndarray, plane: np.ndarray) -> np.ndarray:
    """Signed distances (heights) of ``(N, 3)`` points to ``plane``, metres (float32 for float32 input)."""
    pts = np.asarray(points)
    pl = np.asarray(plane, dtype=pts.dtype if pts.dtype.kind == "f" else np.float64)
    return pts @ pl[:3] + pl[3]


def fit_plane_lsq(points: np.ndarray, weights: np.ndarray | None = None) -> np.ndarray:
    """Total least-squares plane through ``(N >= 3, 3)`` points: smallest-eigenvalue normal of the covariance."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if p.shape[0] < 3:
        raise ValueError("need at least 3 points to fit a plane")
    if weights is None:
        # cv2's covariance and 3x3 eigen solver: a quarter of the time of the numpy reductions
        cov, mean = cv2.calcCovarMatrix(np.ascontiguousarray(p), None, cv2.COVAR_NORMAL | cv2.COVAR_ROWS)
        c = mean.reshape(3)
        ok, _, rows = cv2.eigen(cov)  # eigenvalues descending, eigenvectors as rows
        if not ok:
            raise ValueError("degenerate point set")
        n = rows[2]
    else:
        w = np.asarray(weights, dtype=np.float64).reshape(-1)
        c = (p * w[:, None]).sum(axis=0) / w.sum()
        q = p - c
        cov = (q * w[:, None]).T @ q
        _, vecs = np.linalg.eigh(cov)
        n = vecs[:, 0]
    return orient_plane(np.array([n[0], n[1], n[2], -float(n @ c)]))


def _std(x: np.ndarray) -> float:
    """Population standard deviation of a 1-D array (``np.std``'s generic path costs more than the
    arithmetic on a thousand values)."""
    x = x.astype(np.float64, copy=False)
    n = x.size
    mean = float(x.sum()) / n
    return math.sqrt(max(float(x @ x) / n - mean * mean, 0.0))


def _robust_sigma(res: np.ndarray) -> float:
    """RMS of the residuals passed in (already trimmed by the caller): unlike the MAD it keeps the
    variance of a coarse depth quantisation, under which a flat patch reads mostly one level."""
    return float(np.sqrt(np.mean(np.square(res, dtype=np.float64)))) if res.size else 0.0


def _score_hypotheses(normals: np.ndarray, offsets: np.ndarray, pts32t: np.ndarray, thr32: np.float32
                      ) -> tuple[int, float, int]:
    """Support of each plane hypothesis (unit ``normals`` ``(k, 3)``, ``offsets`` ``(k,)``, metres)
    on the points ``pts32t`` ``(3, m)`` float32 within ``thr32`` metres; the best one's index,
    inlier spread (the thesis's tie-break among equal counts) and count. The spread is computed
    only for the hypotheses that share the batch's largest count, usually one."""
    dist = normals.astype(np.float32) @ pts32t  # (k, m) float32, a row per hypothesis
    dist += offsets.astype(np.float32)[:, None]
    np.abs(dist, out=dist)
    inl = dist <= thr32
    cnt = np.count_nonzero(inl, axis=1)
    top = int(cnt.max())
    best_j, best_s = -1, math.inf
    if top == 0:
        return best_j, best_s, 0
    for j in np.flatnonzero(cnt == top).tolist():
        spr = _std(dist[j][inl[j]])
        if spr < best_s:
            best_j, best_s = j, spr
    return best_j, best_s, top


def _random_hypotheses(pts: np.ndarray, rng: np.random.Generator, k: int, down: np.ndarray | None,
                       cos_tilt: float) -> tuple[np.ndarray, np.ndarray]:
    """``k`` planes through random point triples of ``pts`` ``(m, 3)``: unit normals and offsets,
    without degenerate triples and (with ``down``) planes tilted beyond ``acos(cos_tilt)``."""
    m = pts.shape[0]
    idx = rng.integers(0, m, size=(k, 3))
    a, b, c = pts[idx[:, 0]], pts[idx[:, 1]], pts[idx[:, 2]]
    nrm = cross(b - a, c - a)
    ln = np.linalg.norm(nrm, axis=1)
    ok = ln > 1e-12
    nrm = nrm[ok] / ln[ok, None]
    a = a[ok]
    if down is not None and nrm.shape[0]:
        cosang = np.abs(nrm @ down)
        keep = cosang >= cos_tilt
        nrm, a = nrm[keep], a[keep]
    return nrm, -np.einsum("ij,ij->i", nrm, a)


def _refined_fit(pts: np.ndarray, plane: np.ndarray, threshold: float, refits: int, down: np.ndarray | None,
                 cos_tilt: float, iterations: int, from_prior: bool) -> PlaneFit | None:
    """The RANSAC winner ``plane`` refitted ``refits`` times by least squares on its inliers
    (within ``threshold`` metres, re-selected with the refined plane), with its noise and spread;
    None when the result tilts beyond ``acos(cos_tilt)`` from ``down``."""
    for _ in range(refits):
        res = pts @ plane[:3] + plane[3]
        inl = np.abs(res) <= threshold
        if inl.sum() < 3:
            break
        plane = fit_plane_lsq(pts[inl])
    res = pts @ plane[:3] + plane[3]
    inl = np.abs(res) <= threshold
    if down is not None and abs(float(plane[:3] @ down)) < cos_tilt:
        return None
    near = np.abs(res) <= 2.0 * threshold
    return PlaneFit(
        plane=plane,
        inliers=int(inl.sum()),
        n_points=pts.shape[0],
        sigma=_robust_sigma(res[near]),
        spread=_std(res[inl]) if inl.any() else math.inf,
        iterations=iterations,
        from_prior=from_prior,
    )


def ransac_plane(
    points: np.ndarray,
    threshold: float,
    *,
    alpha: float = 0.99,
    outlier_ratio: float = 0.5,
    max_iterations: int = 300,
    prior: np.ndarray | None = None,
    expected_normal: np.ndarray | None = None,
    max_tilt: float = math.radians(45.0),
    rng: np.random.Generator | None = None,
    batch: int = 8,
    refits: int = 2,
) -> PlaneFit | None:
    """Fit the dominant plane of ``(N, 3)`` points (depth camera frame, metres).

    ``threshold`` is the inlier distance ``t`` of Algorithm 1, metres. ``outlier_ratio`` is the
    initial guess of ``e`` (the thesis derives it from the "foreseeable support"); it is
    replaced by the measured ratio as better hypotheses are found. ``prior`` is the previous
    frame's plane, scored before any random hypothesis. ``refits`` least-squares refits on the
    re-selected inliers follow. Returns None when no admissible plane exists (fewer than 3
    points, or every hypothesis too steep).
    """
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    pts32t = np.ascontiguousarray(pts.T, dtype=np.float32)  # (3, m): hypotheses score row-wise
    m = pts.shape[0]
    if m < 3:
        return None
    rng = rng if rng is not None else np.random.default_rng(0)
    down = None if expected_normal is None else np.asarray(expected_normal, dtype=np.float64) / np.linalg.norm(expected_normal)
    cos_tilt = math.cos(max_tilt)
    best_count, best_spread, best_plane, from_prior = 0, math.inf, None, False
    needed = ransac_iterations(alpha, outlier_ratio, 3, max_iterations)
    done = 0
    thr32 = np.float32(threshold)
    if prior is not None:
        pl = orient_plane(prior)
        _, spr, cnt = _score_hypotheses(pl[None, :3], pl[3:4], pts32t, thr32)
        if cnt >= 3:
            best_count, best_spread, best_plane, from_prior = cnt, spr, pl, True
            needed = ransac_iterations(alpha, 1.0 - best_count / m, 3, max_iterations)
    while done < needed:
        k = min(batch, max(needed - done, 1))
        nrm, off = _random_hypotheses(pts, rng, k, down, cos_tilt)
        done += k
        if nrm.shape[0] == 0:
            continue
        j, spr, cnt = _score_hypotheses(nrm, off, pts32t, thr32)
        # thesis tie-break: more support wins, equal support -> smaller spread
        if cnt > best_count or (cnt == best_count and spr < best_spread):
            best_count, best_spread = cnt, spr
            best_plane = orient_plane(np.array([*nrm[j], off[j]]))
            from_prior = False
            needed = ransac_iterations(alpha, 1.0 - best_count / m, 3, max_iterations)
    if best_plane is None or best_count < 3:
        return None
    return _refined_fit(pts, best_plane, threshold, refits, down, cos_tilt, done, from_prior)
