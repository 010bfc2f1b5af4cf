"""Pipeline verification (thesis 4.3.2.6-4.3.2.7): line pairs -> pipe axes -> visible segments.

Everything is in the depth camera frame, metres, with the ground plane ``[A, B, C, D]`` (unit
normal, camera side positive). A pipe axis is expressed in a plane-aligned frame: origin ``o`` on
the ground, ``e_s`` along the pipe (parallel to the ground), ``e_l`` lateral, ``n`` the plane
normal; a point ``p`` has ``(s, l, h)`` with ``h`` its height above the ground, and the axis is
``l(s) = a0 + a1 s``, ``h(s) = b0 + b1 s``.

Steps and where they differ from the thesis:

1. :func:`lift_lines` -- each image line becomes a 3-D line by a PCA fit of the in-band 3-D points
   under it (the thesis lifts only the two Hough endpoints, whose depth is the noisiest value of
   the line, often on the ground side of the step).
2. :func:`pair_lines` -- Eq. 4-17: the point-to-line distance ``|V_L x V_P| / |V_L|`` of both ends
   of one line to the other, their mean compared with the pipe diameter (the rim pixels lie half
   a pixel inside each silhouette, so the expected spacing is ``D - footprint``), their difference
   with a parallelism margin; directions within an angle; overlapping extents.
3. Eq. 4-18 centre line and Eq. 4-19 length, then :func:`fit_axis`: a cylinder of the known
   radius fitted by robust Gauss-Newton to the full-resolution 3-D points around the centre
   line -- this is what gives millimetre heights (the mean of two rim lines sits a few mm above
   the axis and follows the rim noise).
4. :func:`extend_axis` -- the pair only covers where both rims were found; the axis is fitted on
   the pair's points (initial slope from the pair's 3-D direction, start one radius below the
   median height so the fit cannot fall into the mirrored solution above the surface), then
   followed from the middle of the pair along the whole image line, re-fitted on the run and
   followed again until the run stops growing. A row of the strip says the pipe is *absent*
   when, on the pixels whose viewing rays pass through the pipe's centre line, readings that are
   not on the cylinder's surface outnumber those that are -- the ground behind it (its end) or
   something in front of it (an occluder: the labels end a segment there) -- or when an object
   reaches the pipe's bottom on both sides of its silhouette (a bucket or an arm lying across
   it, often at the pipe top's own depth, so depth alone cannot see it on the centre line). Three absent rows end the run (the labels bridge gaps of up to 2 px); holes and shadows
   are unknown and bridged. When the run reaches the image border, or only unknown pixels lie
   between it and the border, the end is the axis clipped to the image frustum -- how the labels
   define a visible segment. A part of the pair beyond an occluder is queued as a new candidate.
5. Acceptance (the thesis's "vicinity" RANSAC count, plus the bait tests): the length (Eq. 4-19),
   the pipe's bottom clear of the local ground by a radius (a hose lies on the ground: its
   axis is at its radius), its top below ``pipe_max_height`` plus a margin, an axis along the
   ground (not an excavator's boom), enough inlier pixels for the length (``support``), nothing
   solid under it (a wall's face) nor standing over it (a building's face sliced by the height
   band), a radial residual of a cylinder, and -- where the depth quantisation is fine enough
   to see it -- a round, not flat, top profile.
6. :func:`join_bends` -- segments whose ends meet with a change of direction are cut at the
   intersection of their axes (the thesis's multi-segment step), each straight piece reported
   and both sharing the vertex.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import cv2
import numpy as np

from onboard.camera import CameraModel
from onboard.geometry import cross

__all__ = [
    "Axis",
    "PairCandidate",
    "Tolerances",
    "clip_to_frustum",
    "covered",
    "dedupe_axes",
    "extend_axis",
    "fit_axis",
    "join_bends",
    "leftovers",
    "lift_lines",
    "pair_lines",
    "plane_frame",
    "point_line_distance",
]


# ---------------------------------------------------------------------------- geometry helpers
def _norm(v: np.ndarray) -> float:
    """Euclidean norm of a small 1-D vector (``np.linalg.norm``'s overhead dominates at this size)."""
    return math.sqrt(float(v @ v))


def _cross3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product of two 3-vectors (``np.cross`` costs ~15 us of overhead per call)."""
    (a0, a1, a2), (b0, b1, b2) = a.tolist(), b.tolist()
    return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])


def _hypot(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """``sqrt(x^2 + y^2)`` elementwise: ``np.hypot`` guards against overflow at metre scale for
    nothing and costs four times as much on float32 strips."""
    out = x * x
    out += y * y
    return np.sqrt(out, out=out)


def point_line_distance(points: np.ndarray, origin: np.ndarray, direction: np.ndarray) -> np.ndarray:
    """Eq. 4-17: distance ``|V_L x V_P| / |V_L|`` of ``(N, 3)`` points to the infinite line, metres."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    d = np.asarray(direction, dtype=np.float64)
    vp = p - np.asarray(origin, dtype=np.float64)
    return np.linalg.norm(cross(d[None, :], vp), axis=1) / _norm(d)


def clip_to_frustum(p0: np.ndarray, p1: np.ndarray, camera: CameraModel, near: float = 1e-3) -> tuple[np.ndarray, np.ndarray] | None:
    """Part of the segment ``p0``-``p1`` (depth camera frame) whose projection lies in the image.

    The image is ``[-0.5, W - 0.5] x [-0.5, H - 0.5]`` pixels (pixel edges); points must be at
    least ``near`` in front of the camera. Liang-Barsky on the five half-spaces; None when the
    segment is not visible at all.
    """
    d = camera.depth
    ax0, ax1 = (-0.5 - d.cx) / d.fx, (d.width - 0.5 - d.cx) / d.fx
    ay0, ay1 = (-0.5 - d.cy) / d.fy, (d.height - 0.5 - d.cy) / d.fy
    a = np.asarray(p0, dtype=np.float64)
    b = np.asarray(p1, dtype=np.float64)
    (a0, a1, a2), (b0, b1, b2) = a.tolist(), b.tolist()  # python floats: this runs per candidate
    cons = ((1.0, 0.0, -ax0, 0.0), (-1.0, 0.0, ax1, 0.0), (0.0, 1.0, -ay0, 0.0), (0.0, -1.0, ay1, 0.0),
            (0.0, 0.0, 1.0, -near))
    lo, hi = 0.0, 1.0
    for cx, cy, cz, c0 in cons:
        f0 = cx * a0 + cy * a1 + cz * a2 + c0
        f1 = cx * b0 + cy * b1 + cz * b2 + c0
        if f0 < 0 and f1 < 0:
            return None
        if f0 < 0:
            lo = max(lo, f0 / (f0 - f1))
        elif f1 < 0:
            hi = min(hi, f0 / (f0 - f1))
    if hi <= lo:
        return None
    return a + lo * (b - a), a + hi * (b - a)


def plane_frame(plane: np.ndarray, direction: np.ndarray, through: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Origin on the ground below ``through`` and axes ``e_s`` (along ``direction``, in the plane), ``e_l``, ``n``."""
    n = np.asarray(plane[:3], dtype=np.float64)
    d = np.asarray(direction, dtype=np.float64)
    es = d - (d @ n) * n
    ln = _norm(es)
    if ln < 1e-9:  # direction along the normal: any in-plane axis
        es = _cross3(n, np.array([1.0, 0.0, 0.0] if abs(n[0]) < 0.9 else [0.0, 1.0, 0.0]))
        ln = _norm(es)
    es = es / ln
    el = _cross3(n, es)
    c = np.asarray(through, dtype=np.float64)
    o = c - (n @ c + plane[3]) * n
    return o, es, el, n


# ---------------------------------------------------------------------------- tolerances
@dataclass(frozen=True)
class Tolerances:
    """Every threshold of the verification, in metres / radians, derived by the detector from
    the mission (pipe diameter, max height), the camera and the frame's measured noise."""

    radius: float  # pipe radius
    sigma: float  # depth noise at the pipe's range
    footprint: float  # size of one full-resolution pixel on the ground
    band: tuple[float, float]  # in-band heights of Algorithm 2
    spacing: tuple[float, float]  # admissible 3-D rim-line spacing
    parallel: float  # max |d1 - d2| of Eq. 4-17 at the two ends
    angle: float  # max angle between paired lines / duplicate axes
    min_length: float  # Eq. 4-19 t_l
    radial: float  # inlier band around the cylinder surface
    clearance: float  # min gap between the pipe's bottom and the ground
    top: float  # max height of the pipe's top
    min_support: float  # inlier pixels / expected pixels
    max_rms: float  # radial residual RMS of a pipe
    join: float  # how far a segment end may be from a bend's intersection
    min_bend: float  # smallest direction change treated as a bend, radians
    max_slope: float = 0.1  # axis slope against the ground plane (pipes run along the ground)
    max_below: float = 0.25  # share of the run with something solid under the pipe (a wall)
    max_above: float = 0.25  # share of the run with something standing over it (a building face)
    min_crown: float = 0.1  # top-profile curvature, in 1/r (a cylinder gives ~0.6, a flat top 0)
    crown_test: bool = False  # only meaningful when the depth quantisation is finer than the crown
    #: the depth levels are coarser than the crown but the measured noise dithers them: the top is
    #: rejected only when significantly flatter than a cylinder's (a short noisy run cannot prove
    #: its roundness, a flat wall top over a long run still shows)
    crown_dithered: bool = False
    normal: np.ndarray | None = None  # the ground plane's unit normal (camera frame), for the rims' slope
    fx: float = 0.0  # focal length, pixels (footprints at a line's range)
    #: second pass (see :mod:`onboard.perception.detector`): rims from the measured edge profiles,
    #: the tests beside / under / on the silhouette follow the measured edge reach and blur, the
    #: crown test against a cylinder's; False: the first pass, the tuned rules of issue #3
    edge_model: bool = False


# ---------------------------------------------------------------------------- lines in 3-D
@dataclass
class Lines3D:
    """``N`` lifted lines: centroid, unit direction, extent (t0, t1) along it, mean rim height above
    the local ground, samples, and what was measured on each edge: ``spread`` (metres), the RMS
    lateral scatter of the rim's sub-pixel positions about the 3-D line (edge localisation noise);
    ``width`` (metres), the 20-80 % rise distance of the edge's height profiles (an edge blurred or
    smeared by the sensor: 0 for a sharp step)."""

    c: np.ndarray
    d: np.ndarray
    t: np.ndarray
    h: np.ndarray  # mean rim (equator) height above the local ground
    n: np.ndarray
    spread: np.ndarray | None = None
    width: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.spread is None:
            self.spread = np.zeros(self.c.shape[0])
        if self.width is None:
            self.width = np.zeros(self.c.shape[0])

    def __len__(self) -> int:
        return self.c.shape[0]

    def endpoints(self) -> tuple[np.ndarray, np.ndarray]:
        return self.c + self.t[:, :1] * self.d, self.c + self.t[:, 1:] * self.d

    def take(self, idx: np.ndarray) -> Lines3D:
        return Lines3D(self.c[idx], self.d[idx], self.t[idx], self.h[idx], self.n[idx], self.spread[idx],
                       self.width[idx])

    @staticmethod
    def concat(a: Lines3D, b: Lines3D) -> Lines3D:
        return Lines3D(*(np.concatenate([getattr(a, k), getattr(b, k)])
                         for k in ("c", "d", "t", "h", "n", "spread", "width")))


def _points_at(camera: CameraModel, z: np.ndarray, u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """3-D points at integer pixels inside the image and their validity."""
    dpt = camera.depth
    zz = z[v, u]
    pts = np.empty(zz.shape + (3,), np.float64)
    pts[..., 0] = (u - dpt.cx) / dpt.fx * zz
    pts[..., 1] = (v - dpt.cy) / dpt.fy * zz
    pts[..., 2] = zz
    return pts, zz > 0


def _chunks(segs: np.ndarray, chunk_px: float) -> np.ndarray:
    """Split segments ``(N, 4)`` longer than ``chunk_px`` into equal pieces no longer than it."""
    if not np.isfinite(chunk_px) or chunk_px <= 0:
        return segs
    length = np.hypot(segs[:, 2] - segs[:, 0], segs[:, 3] - segs[:, 1])
    k = np.maximum(np.ceil(length / chunk_px).astype(int), 1)
    if (k == 1).all():
        return segs
    idx = np.repeat(np.arange(len(segs)), k)
    start = np.concatenate([[0], np.cumsum(k)[:-1]])
    j = np.arange(idx.size) - start[idx]
    f0, f1 = j / k[idx], (j + 1) / k[idx]
    a, b = segs[idx, :2], segs[idx, 2:]
    return np.concatenate([a + f0[:, None] * (b - a), a + f1[:, None] * (b - a)], axis=1)


#: half-width, full-resolution pixels, of the height profile sampled across every image line: the
#: transition of an edge blurred by the sensor (mixed readings up to ~2 px each side of the step)
#: plus one pixel of the object's top beyond it
PROFILE_HALF_PX = 4


def _grouped_pca(ids: np.ndarray, pts: np.ndarray, n: np.ndarray, good: np.ndarray, m: int):  # noqa: ANN202
    """Per-line principal axis of 3-D samples grouped by line index ``ids`` (``m`` lines, ``n``
    samples each, metres, camera frame): the lines' means ``(m, 3)``, the samples about their
    line's mean, the ``(m, 3, 3)`` scatter matrices, the indices ``keep`` of the ``good`` lines,
    their unit directions ``(len(keep), 3)`` and their off-line RMS spread (metres)."""
    cnt = np.maximum(n, 1).astype(np.float64)
    mean = np.stack([np.bincount(ids, pts[:, k], m) for k in range(3)], axis=1) / cnt[:, None]
    q = pts - mean[ids]
    cov = np.empty((m, 3, 3))
    for a in range(3):
        for b in range(a, 3):
            cov[:, a, b] = cov[:, b, a] = np.bincount(ids, q[:, a] * q[:, b], m)
    keep = np.flatnonzero(good)
    evals, vecs = np.linalg.eigh(cov[keep])
    d = vecs[:, :, 2]
    rms = np.sqrt(np.maximum(evals[:, 0] + evals[:, 1], 0.0) / n[keep])  # off-line spread
    return mean, q, cov, keep, d, rms


def _line_extents(ids: np.ndarray, q: np.ndarray, d: np.ndarray, n: np.ndarray, keep: np.ndarray,
                  h: np.ndarray, m: int) -> tuple[np.ndarray, np.ndarray]:
    """Extent ``(len(keep), 2)`` of each kept line along its direction ``d`` (metres from its mean)
    and the mean of the samples' heights ``h``; the samples are grouped by line already
    (np.repeat, then masks that keep the order), so each line's extent is one reduceat run."""
    remap = np.full(m, -1)
    remap[keep] = np.arange(keep.size)
    j = remap[ids]
    tt = np.einsum("ij,ij->i", q, d[j])
    starts = np.concatenate(([0], np.cumsum(n[keep])[:-1]))
    t = np.stack([np.minimum.reduceat(tt, starts), np.maximum.reduceat(tt, starts)], axis=1)
    return t, np.bincount(j, h, keep.size) / n[keep]


def lift_lines(segs: np.ndarray, stride: int, z: np.ndarray, camera: CameraModel, plane: np.ndarray,
               band: tuple[float, float], ground: np.ndarray | None = None, min_samples: int = 6,
               chunk_px: float = math.inf, max_rms: float = math.inf, max_slope: float = math.inf,
               radius: float = 0.0, profile: bool = True) -> Lines3D:
    """3-D rim lines under the image segments ``(N, 4)`` (pixels of the stride-``stride`` image).

    Beyond the thesis (which lifts the two Hough endpoints, the noisiest depth of the line, often
    on the ground side of the step): the height profile across each line is sampled
    (:data:`PROFILE_HALF_PX` each side, every full-resolution pixel along it) and each sample's
    edge is placed where the height crosses half of the line's step, interpolated to sub-pixel --
    the unbiased edge of a step blurred or mixed by the sensor, not the pixel a renderer's or
    sensor's edge convention assigns to the object. The rim point is the ray through that position
    at the height of a cylinder's equator of radius ``radius`` implied by the object-side heights
    (see :func:`_lift`), so mixed depth readings on the edge itself never place it. A line is a
    boundary of an in-band object when those heights lie in ``band`` (above the local ground
    ``ground``, full-resolution map above the plane, or None). A line detector may fuse a pipe's
    rim with something collinear in the image (a hose converging on it), and one PCA over both fits
    neither: a line whose points lie more than ``max_rms`` (metres, RMS) off its 3-D fit, or whose
    fit climbs steeper than ``max_slope`` against the plane, is lifted again in pieces of at most
    ``chunk_px`` full-resolution pixels. ``profile=False``: the thesis-like lift of the first pass
    (PCA of the in-band rim pixels' own 3-D points, no measured spread or blur).
    """
    args = (z, camera, plane, band, ground, min_samples, radius) if profile else (z, camera, plane, band, ground,
                                                                                  min_samples)
    lift = _lift if profile else _lift_rims
    if segs.shape[0] == 0:
        return lift(np.zeros((0, 4)), *args)[0]
    full = segs.astype(np.float64) * stride
    lines, rms, src = lift(full, *args)
    length = np.hypot(full[:, 2] - full[:, 0], full[:, 3] - full[:, 1])
    vert = np.abs(lines.d @ np.asarray(plane[:3], dtype=np.float64))
    slope = vert / np.maximum(np.sqrt(np.maximum(1.0 - vert * vert, 0.0)), 1e-9)
    bad = src[((rms > max_rms) | (slope > max_slope)) & (length[src] > 1.5 * chunk_px)]
    if bad.size == 0:
        return lines
    keep = ~np.isin(src, bad)
    pieces, _, _ = lift(_chunks(full[bad], chunk_px), *args)
    return Lines3D.concat(lines.take(keep), pieces)


def _lift_rims(s: np.ndarray, z: np.ndarray, camera: CameraModel, plane: np.ndarray, band: tuple[float, float],
          ground: np.ndarray | None, min_samples: int) -> tuple[Lines3D, np.ndarray, np.ndarray]:
    """:func:`lift_lines` with ``profile=False`` (the first pass: the rim pixels' own 3-D points,
    PCA-fitted) on full-resolution segments; also each line's RMS distance to its fit and the index
    of the segment it came from."""
    empty = Lines3D(np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 2)), np.zeros(0), np.zeros(0, int))
    if s.shape[0] == 0:
        return empty, np.zeros(0), np.zeros(0, int)
    length = np.hypot(s[:, 2] - s[:, 0], s[:, 3] - s[:, 1])
    ns = np.maximum(np.ceil(length).astype(int) + 1, 2)
    ids = np.repeat(np.arange(len(s)), ns)
    start = np.concatenate([[0], np.cumsum(ns)[:-1]])
    frac = (np.arange(ids.size) - start[ids]) / (ns[ids] - 1)
    u = np.rint(s[ids, 0] + frac * (s[ids, 2] - s[ids, 0])).astype(np.int64)
    v = np.rint(s[ids, 1] + frac * (s[ids, 3] - s[ids, 1])).astype(np.int64)
    np.clip(u, 0, z.shape[1] - 1, out=u)
    np.clip(v, 0, z.shape[0] - 1, out=v)
    pts, ok = _points_at(camera, z, u, v)
    hh = pts @ plane[:3] + plane[3]
    hl = hh if ground is None else hh - ground[v, u]
    ok &= (hl >= band[0]) & (hl <= band[1])
    ids, pts, hl = ids[ok], pts[ok], hl[ok]
    m = len(s)
    n = np.bincount(ids, minlength=m)
    good = n >= np.maximum(min_samples, 0.4 * ns)
    if not good.any():
        return empty, np.zeros(0), np.zeros(0, int)
    sel = good[ids]
    ids, pts, hl = ids[sel], pts[sel], hl[sel]
    mean, q, cov, keep, d, rms = _grouped_pca(ids, pts, n, good, m)
    t, hm = _line_extents(ids, q, d, n, keep, hl, m)
    return Lines3D(mean[keep], d, t, hm, n[keep]), rms, keep


def _group_mean(ids: np.ndarray, x: np.ndarray, ok: np.ndarray, m: int) -> np.ndarray:
    """Per-group mean of the columns of ``x`` ``(N, K)`` over the rows where ``ok`` ``(N, K)``, ``(m, K)``."""
    w = ok.astype(np.float64)
    out = np.empty((m, x.shape[1]))
    for k in range(x.shape[1]):
        num = np.bincount(ids, np.where(ok[:, k], x[:, k], 0.0), m)
        den = np.bincount(ids, w[:, k], m)
        out[:, k] = np.where(den > 0, num / np.maximum(den, 1.0), np.nan)
    return out


@dataclass
class _Profiles:
    """Height profiles across image lines: one row per sample of a line (every 2 px along it),
    ``2 K + 1`` columns across it (:data:`PROFILE_HALF_PX` each side), oriented so that the object
    side is at the high columns. ``ids`` each row's line, ``ns`` rows per line, ``uc``/``vc`` the
    row's centre pixel, ``nrm`` each line's unit image normal; per sample: pixel ``uf``/``vf``
    (sub-pixel positions), depth ``zz`` and height ``hl`` above the local ground (metres), ``ok``
    valid depth, ``coef`` the height per unit depth of its ray, ``g`` the local ground above the
    plane there (0 without one); ``flip`` per line whether it was reversed, ``prof`` the mean
    profile of each line ``(m, 2 K + 1)``."""

    ids: np.ndarray
    ns: np.ndarray
    uc: np.ndarray
    vc: np.ndarray
    nrm: np.ndarray
    uf: np.ndarray
    vf: np.ndarray
    zz: np.ndarray
    hl: np.ndarray
    ok: np.ndarray
    coef: np.ndarray
    g: np.ndarray | float
    flip: np.ndarray
    prof: np.ndarray


def _sample_profiles(s: np.ndarray, z: np.ndarray, camera: CameraModel, plane: np.ndarray,
                     ground: np.ndarray | None) -> _Profiles:
    """Profiles across the full-resolution segments ``s`` ``(m, 4)`` (pixels), each flipped so that
    its higher mean side (the object) comes last."""
    dpt = camera.depth
    K = PROFILE_HALF_PX
    m = len(s)
    vec = s[:, 2:] - s[:, :2]
    length = np.hypot(vec[:, 0], vec[:, 1])
    ns = np.maximum(np.ceil(0.5 * length).astype(int) + 1, 2)  # a profile every 2 px along the line
    ids = np.repeat(np.arange(m), ns)
    start = np.concatenate([[0], np.cumsum(ns)[:-1]])
    frac = (np.arange(ids.size) - start[ids]) / (ns[ids] - 1)
    uc = s[ids, 0] + frac * vec[ids, 0]
    vc = s[ids, 1] + frac * vec[ids, 1]
    nrm = np.stack([-vec[:, 1], vec[:, 0]], axis=1) / np.maximum(length, 1e-9)[:, None]
    off = np.arange(-K, K + 1, dtype=np.float64)
    uf = uc[:, None] + off[None, :] * nrm[ids, 0][:, None]
    vf = vc[:, None] + off[None, :] * nrm[ids, 1][:, None]
    u = np.clip(np.rint(uf), 0, z.shape[1] - 1).astype(np.int64)
    v = np.clip(np.rint(vf), 0, z.shape[0] - 1).astype(np.int64)
    zz = z[v, u].astype(np.float64)
    A, B, C, D = (float(c) for c in plane)
    coef = A * (u - dpt.cx) / dpt.fx + B * (v - dpt.cy) / dpt.fy + C  # height per unit depth
    g = ground[v, u] if ground is not None else 0.0
    hl = zz * coef + D - g
    ok = zz > 0
    prof = _group_mean(ids, hl, ok, m)  # (m, 2K+1) mean profile per line
    with warnings.catch_warnings():  # a line whose whole side has no depth is NaN: not a warning
        warnings.simplefilter("ignore", RuntimeWarning)
        flip = np.nanmean(prof[:, :K], axis=1) > np.nanmean(prof[:, K + 1:], axis=1)
    fl = flip[ids][:, None]

    def rev(x: np.ndarray) -> np.ndarray:
        return np.where(fl, x[:, ::-1], x)

    return _Profiles(ids, ns, uc, vc, nrm, rev(uf), rev(vf), rev(zz), rev(hl), rev(ok), rev(coef),
                     rev(g) if ground is not None else g, flip, np.where(flip[:, None], prof[:, ::-1], prof))


def _rim_samples(pr: _Profiles, camera: CameraModel, plane: np.ndarray, band: tuple[float, float], radius: float
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Per profile row: whether it gives a rim point, the rim point (camera frame, metres) on the
    ray through the sub-pixel half-height crossing at the equator height of a cylinder of
    ``radius`` (see :func:`_lift`), that height above the local ground, and the count of readings
    between 20 and 80 % of the step up to the top (the edge's rise, samples)."""
    dpt = camera.depth
    K = PROFILE_HALF_PX
    ids, hl, ok, zz, prof = pr.ids, pr.hl, pr.ok, pr.zz, pr.prof
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        g_line = np.nanmin(prof[:, : K + 1], axis=1)  # ground side
        t_line = np.nanmax(prof[:, K:], axis=1)  # object side
    half = 0.5 * (g_line + t_line)
    # per sample: first offset at or above the half level, with a valid reading below it before it
    hs = np.where(ok, hl, -np.inf)
    above = hs >= half[ids][:, None]
    kc = np.argmax(above[:, 1:], axis=1) + 1
    rows = np.arange(ids.size)
    h1, h0 = hs[rows, kc], hs[rows, kc - 1]
    # no reading just before the rise: a shadow or drop-out on the step's ground side, which ends
    # at the object's silhouette -- taken as ground level there
    h0 = np.where(np.isfinite(h0), h0, g_line[ids])
    good = above[rows, kc] & ~above[rows, kc - 1] & np.isfinite(h0)
    with np.errstate(invalid="ignore"):
        xing = (kc - 1) + np.clip((half[ids] - h0) / np.maximum(h1 - h0, 1e-9), 0.0, 1.0)  # offset index
    # the object-side top: highest valid reading from the crossing on
    obj = np.where(np.arange(2 * K + 1)[None, :] >= kc[:, None], hs, -np.inf)
    ktop = np.argmax(obj, axis=1)
    htop = obj[rows, ktop]
    fp = np.where(ok[rows, ktop], zz[rows, ktop], 1.0) / dpt.fx
    delta = np.clip((ktop - xing) * fp, 0.0, radius) if radius > 0 else np.zeros_like(fp)
    h_rim = htop - np.sqrt(np.maximum(radius * radius - (radius - delta) ** 2, 0.0))
    good &= (htop >= band[0]) & (htop <= band[1]) & np.isfinite(htop)
    stp = (t_line - g_line)[ids][:, None]
    lvl = hs - g_line[ids][:, None]
    rise = np.sum((lvl > 0.2 * stp) & (lvl < 0.8 * stp) & (np.arange(2 * K + 1)[None, :] <= ktop[:, None]), axis=1)
    # the ray through the sub-pixel edge, cut at the rim height above the local ground
    sgn = np.where(pr.flip[ids], -1.0, 1.0)
    ue = pr.uc + (xing - K) * pr.nrm[ids, 0] * sgn
    ve = pr.vc + (xing - K) * pr.nrm[ids, 1] * sgn
    rx, ry = (ue - dpt.cx) / dpt.fx, (ve - dpt.cy) / dpt.fy
    A, B, C, D = (float(c) for c in plane)
    gk = pr.g[rows, kc] if isinstance(pr.g, np.ndarray) else 0.0
    den = A * rx + B * ry + C
    t = (h_rim + gk - D) / np.where(np.abs(den) > 1e-9, den, 1e-9)
    good &= t > 0
    return good, np.stack([rx * t, ry * t, t], axis=1), h_rim, rise


def _lift(s: np.ndarray, z: np.ndarray, camera: CameraModel, plane: np.ndarray, band: tuple[float, float],
          ground: np.ndarray | None, min_samples: int, radius: float = 0.0) -> tuple[Lines3D, np.ndarray, np.ndarray]:
    """:func:`lift_lines` on full-resolution segments; also each line's RMS distance to its fit and
    the index of the segment it came from.

    Per line: the mean height profile across it gives the object side, the ground level ``G``
    (the far ground-side sample) and the step; each sample's edge is the sub-pixel position where
    its profile first rises through ``G + step / 2``; the rim point is the ray through it cut at
    the equator height ``h_top - sqrt(r^2 - (r - delta)^2)`` of a cylinder whose silhouette edge
    lies ``delta`` (metres) before the sample's highest object-side reading ``h_top``.
    """
    empty = Lines3D(np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 2)), np.zeros(0), np.zeros(0, int))
    if s.shape[0] == 0:
        return empty, np.zeros(0), np.zeros(0, int)
    m = len(s)
    pr = _sample_profiles(s, z, camera, plane, ground)
    good, pts, h_rim, rise = _rim_samples(pr, camera, plane, band, radius)
    ids, pts, hrim = pr.ids[good], pts[good], h_rim[good]
    n = np.bincount(ids, minlength=m)
    ok_line = n >= np.maximum(min_samples, 0.4 * pr.ns)
    if not ok_line.any():
        return empty, np.zeros(0), np.zeros(0, int)
    sel = ok_line[ids]
    ids, pts, hrim = ids[sel], pts[sel], hrim[sel]
    mean, q, cov, keep, d, rms = _grouped_pca(ids, pts, n, ok_line, m)
    # lateral scatter: the spread along the in-plane normal of the line (the rim's localisation)
    e_lat = cross(d, np.broadcast_to(np.array([float(c) for c in plane[:3]]), d.shape))
    e_lat /= np.maximum(np.linalg.norm(e_lat, axis=1, keepdims=True), 1e-12)
    spread = np.sqrt(np.maximum(np.einsum("ij,ijk,ik->i", e_lat, cov[keep], e_lat), 0.0) / n[keep])
    # the edge's rise: per sample, the readings between 20 and 80 % of the step up to its top
    # (a sharp step has none, a Gaussian blur of s px ~1.7 s), averaged over the line, in metres
    width = (np.bincount(ids, rise[good][sel], m) / np.maximum(n, 1))[keep] * mean[keep, 2] / camera.depth.fx
    t, hm = _line_extents(ids, q, d, n, keep, hrim, m)
    return Lines3D(mean[keep], d, t, hm, n[keep], spread, width), rms, keep


@dataclass
class PairCandidate:
    """A centre line (Eq. 4-18) from a pair of rim lines: two 3-D endpoints and the pair's spacing."""

    p0: np.ndarray
    p1: np.ndarray
    spacing: float
    pair: tuple[int, int] = (-1, -1)
    rim_heights: tuple[float, float] = (0.0, 0.0)  # above the local ground
    #: measured reach (metres) of the sensor's edge model about the cylinder's silhouette: half
    #: the pair's spacing off the diameter (edge fattening or thinning) plus half the blur; the
    #: test beside the silhouette starts past it, the cylinder and crown fits stop short of it
    edge: float = 0.0
    #: the measured edge blur (metres): the smaller 20-80 % rise of the two rims (a sensor's blur
    #: widens both, a wall's face seen obliquely only the far one)
    blur: float = 0.0

    @property
    def length(self) -> float:  # Eq. 4-19
        return _norm(self.p1 - self.p0)

    @property
    def direction(self) -> np.ndarray:
        v = self.p1 - self.p0
        return v / max(_norm(v), 1e-12)


def _weighted_quantile(x: np.ndarray, w: np.ndarray, q: float) -> float:
    """Quantile ``q`` of ``x`` weighted by ``w`` (0 for an empty array)."""
    if x.size == 0:
        return 0.0
    o = np.argsort(x)
    cw = np.cumsum(w[o].astype(np.float64))
    return float(x[o][min(int(np.searchsorted(cw, q * cw[-1])), x.size - 1)])


def _pair_measures(lines: Lines3D, tol: Tolerances) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Eq. 4-17 for every ordered pair ``(i, j)`` of lines, ``(m, m)`` each: whether the pair
    passes the angle, spacing, parallelism and overlap tests judged from line ``i``, the spacing
    (metres; the mean distance of ``j``'s ends to ``i``), and the overlap ``[lo, hi]`` of ``j``'s
    projection with ``i``'s extent (metres along ``i`` from its centroid)."""
    a, b = lines.endpoints()
    d = lines.d
    cosang = np.abs(d @ d.T)

    # position of both ends of line j along line i and their distance to it (Eq. 4-17's
    # |V_L x V_P| / |V_L| with a unit V_L is sqrt(|V_P|^2 - (V_P . V_L)^2)), (m, m)
    def along_and_dist(p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        vp = p[None, :, :] - lines.c[:, None, :]
        t = np.einsum("ijk,ik->ij", vp, d)
        sq = np.einsum("ijk,ijk->ij", vp, vp)
        sq -= t * t
        return t, np.sqrt(np.maximum(sq, 0.0, out=sq), out=sq)

    ta, da = along_and_dist(a)
    tb, db = along_and_dist(b)
    spacing = 0.5 * (da + db)
    par = np.abs(da - db)
    # measured on the two edges: the standard error, at a line's end, of a line fitted to n
    # samples of scatter ``spread`` (offset s / sqrt(n), slope sqrt(12 / n) s / L: 2 s / sqrt(n) at
    # its ends), three of them for the pair
    se2 = 4.0 * lines.spread**2 / np.maximum(lines.n, 1)
    spread = 3.0 * np.sqrt(se2[:, None] + se2[None, :])
    # overlap of j's projection on i with i's extent
    lo = np.maximum(np.minimum(ta, tb), lines.t[:, :1])
    hi = np.minimum(np.maximum(ta, tb), lines.t[:, 1:])
    ok = (
        (cosang >= math.cos(tol.angle))
        & (spacing >= tol.spacing[0] - spread)
        & (spacing <= tol.spacing[1] + spread)
        & (par <= tol.parallel + spread)
        & (hi - lo >= 0.25 * tol.min_length)
    )
    return ok, spacing, lo, hi


def _plausible_rims(lines: Lines3D, tol: Tolerances) -> tuple[np.ndarray, float]:
    """Which lines can be a pipe's rim ``(m,)``, and the frame's edge blur (metres).

    Both rims of a pipe lie near its equator: at least clearance + r above the local ground and
    its top, one radius above the rims, below the maximum height (a rim at the band's upper limit
    is where a tall object's face leaves the band, not a pipe). Rims climbing at three times the
    admissible axis slope (a boom, a ramp, a building's corner) are rejected here, before they
    cost a strip. The frame's edge blur is the lower quartile of the rise of all its lifted edges,
    weighted by their samples (a sensor blurs every edge alike; an obliquely seen face, a ramp or a
    post widens only its own); in the second pass a rim rising more slowly than that by over two
    pixels at its range is a face's edge, not a pipe's.
    """
    m = len(lines)
    rim_ok = (lines.h >= 0.75 * (tol.clearance + tol.radius)) & (lines.h <= tol.top - tol.radius)
    vert = np.abs(lines.d @ tol.normal) if tol.normal is not None else np.zeros(m)
    rim_ok &= vert <= 3.0 * tol.max_slope * np.sqrt(np.maximum(1.0 - vert * vert, 0.0))
    blur_f = _weighted_quantile(lines.width, lines.n, 0.25)
    fp_l = np.abs(lines.c[:, 2]) / tol.fx if tol.fx > 0 else np.zeros(m)
    rim_ok &= lines.width <= max(blur_f, 0.0) + 2.0 * fp_l + (math.inf if not tol.edge_model else 0.0)
    return rim_ok, blur_f


def _distinct_centre_lines(c: np.ndarray, dc: np.ndarray, half: np.ndarray, tol: Tolerances) -> list[int]:
    """Indices of the centre lines (centres ``c``, unit directions ``dc``, half-lengths ``half``,
    metres) kept by greedy duplicate removal, longest first: a line lying on a kept one (parallel,
    within 2 r of its axis, overlapping) goes."""
    order = np.argsort(-half)
    diff = c[None, :, :] - c[:, None, :]  # c[k] - c[i]
    along = np.einsum("ikj,ij->ik", diff, dc)
    off = np.einsum("ikj,ikj->ik", diff, diff) - along * along
    np.abs(along, out=along)
    dup = ((np.abs(dc @ dc.T) >= math.cos(tol.angle)) & (off <= (2 * tol.radius) ** 2)
           & (along <= half[:, None] + half[None, :]))
    kept: list[int] = []
    for k in order.tolist():
        if not kept or not dup[kept, k].any():
            kept.append(k)
    return kept


def pair_lines(lines: Lines3D, tol: Tolerances) -> list[PairCandidate]:
    """All pairs of lifted lines passing Eq. 4-17 (spacing, parallelism), the angle and overlap tests.

    Returns their centre lines (Eq. 4-18) at least ``tol.min_length / 2`` long (Eq. 4-19 is
    applied to the extended segment later), longest first, with duplicates (same axis) removed.
    """
    m = len(lines)
    if m < 2:
        return []
    d = lines.d
    ok, spacing, lo, hi = _pair_measures(lines, tol)
    # judge each pair from its longer line (the better direction): the short line's ends are
    # measured against it, never the long line's ends against a short fragment's direction
    length = lines.t[:, 1] - lines.t[:, 0]
    ref_i = length[:, None] >= length[None, :]
    ok = np.where(ref_i, ok, ok.T)
    spacing = np.where(ref_i, spacing, spacing.T)
    rim_ok, blur_f = _plausible_rims(lines, tol)
    ok &= rim_ok[:, None] & rim_ok[None, :]
    pi, pj = np.nonzero(np.triu(ok, 1))  # row-major, as triu_indices would order them
    if pi.size == 0:
        return []
    swap = ~ref_i[pi, pj]  # make pi the longer line of each pair
    pi, pj = np.where(swap, pj, pi), np.where(swap, pi, pj)
    sign = np.where(np.einsum("ij,ij->i", d[pi], d[pj]) >= 0, 1.0, -1.0)
    dc = length[pi, None] * d[pi] + (sign * length[pj])[:, None] * d[pj]  # length-weighted direction
    dc /= np.linalg.norm(dc, axis=1, keepdims=True)
    lo_p, hi_p = lo[pi, pj], hi[pi, pj]
    mid_i = lines.c[pi] + (0.5 * (lo_p + hi_p))[:, None] * d[pi]
    c = 0.5 * (lines.c[pi] + lines.c[pj])  # Eq. 4-18 on the common part
    c = c + np.einsum("ij,ij->i", mid_i - c, dc)[:, None] * dc
    half = 0.5 * (hi_p - lo_p)
    kept = _distinct_centre_lines(c, dc, half, tol)
    # a sensor's blur widens both rims of a pipe, a wall's face seen obliquely only the far one,
    # and it is the sensor's: no more than the frame's own (the lower quartile over its edges)
    blur_p = (np.minimum(np.minimum(lines.width[pi], lines.width[pj]), blur_f) if tol.edge_model
              else np.zeros(pi.size))
    excess = np.abs(spacing[pi, pj] - 2.0 * tol.radius) * 0.5 + 0.5 * blur_p
    if not tol.edge_model:
        excess[:] = 0.0
    return [PairCandidate(c[k] - half[k] * dc[k], c[k] + half[k] * dc[k], float(spacing[pi[k], pj[k]]),
                          (int(pi[k]), int(pj[k])), (float(lines.h[pi[k]]), float(lines.h[pj[k]])), float(excess[k]),
                          float(blur_p[k]))
            for k in kept]


# ---------------------------------------------------------------------------- cylinder axis
_EPS4 = np.eye(4) * 1e-12  # keeps a degenerate 4x4 normal matrix positive definite

@dataclass
class Axis:
    """A fitted pipe axis in its plane-aligned frame; ``s0``/``s1`` the visible extent. The frame
    ``(o, es, el, n)`` is fixed at construction; the fit changes ``coef`` only."""

    o: np.ndarray
    es: np.ndarray
    el: np.ndarray
    n: np.ndarray
    coef: np.ndarray  # a0, a1, b0, b1
    s0: float = 0.0
    s1: float = 0.0
    rms: float = 0.0
    support: float = 0.0
    inliers: int = 0
    clipped: tuple[bool, bool] = (False, False)
    meta: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        self._basis = np.array([self.o, self.es, self.el, self.n])  # (4, 3): the frame never changes

    def point(self, s: float | np.ndarray) -> np.ndarray:
        """Axis point(s) at ``s``, ``(..., 3)``: one ``(..., 4) @ (4, 3)`` product with the frame
        (this runs for every candidate against every accepted axis)."""
        s = np.asarray(s, dtype=np.float64)
        a0, a1, b0, b1 = self.coef.tolist()
        w = np.empty(s.shape + (4,))
        w[..., 0] = 1.0
        w[..., 1] = s
        w[..., 2] = a0 + a1 * s
        w[..., 3] = b0 + b1 * s
        return w @ self._basis

    @property
    def direction(self) -> np.ndarray:
        v = np.array([0.0, 1.0, float(self.coef[1]), float(self.coef[3])]) @ self._basis
        return v / _norm(v)

    def height_at(self, s: float | np.ndarray) -> np.ndarray:
        return self.coef[2] + self.coef[3] * np.asarray(s, dtype=np.float64)

    @property
    def endpoints(self) -> np.ndarray:
        """``(2, 3)`` ends at ``s0`` / ``s1``; a bend vertex set by :func:`join_bends` replaces its end."""
        e = self.point(np.array([self.s0, self.s1]))
        for k in (0, 1):
            v = self.meta.get(f"vertex{k}")
            if v is not None:
                e[k] = v
        return e

    @property
    def length(self) -> float:
        e = self.endpoints
        return _norm(e[1] - e[0])

    def coords(self, pts: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        q = pts - self.o
        return q @ self.es, q @ self.el, q @ self.n

    def radial(self, s: np.ndarray, lat: np.ndarray, h: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        a0, a1, b0, b1 = self.coef
        dl = lat - (a0 + a1 * s)
        dh = h - (b0 + b1 * s)
        return _hypot(dl, dh), dl, dh


def _gauss_newton_axis(s: np.ndarray, lat: np.ndarray, h: np.ndarray, radius: float, sigma: float,
                       init: np.ndarray, iterations: int, warm: bool) -> np.ndarray:
    """The robust Gauss-Newton iterations of :func:`fit_axis` on float64 points ``(s, l, h)``
    (metres): graduated Cauchy weights whose scale starts at the pipe radius (a quarter of it when
    ``warm``) and halves down to ``2 sigma``, so that a poor start (wrong slope) is not frozen by
    down-weighting the points it misses. Returns the coefficients ``(a0, a1, b0, b1)``."""
    c = max(2.0 * sigma, 1e-6)
    B = np.empty((4, s.size))  # Jacobian rows: d res / d (a0, a1, b0, b1)
    span = max(float(np.abs(s).max()), 1e-9) if s.size else 1.0
    c0, c1, c2, c3 = (float(v) for v in np.asarray(init, dtype=np.float64).ravel())
    k0 = 2 if warm else 0
    for k in range(k0, k0 + iterations):
        ck = max(c, radius * 0.5**k)
        gate = 3 * ck + 0.5 * radius
        dl = lat - (c0 + c1 * s)
        dh = h - (c2 + c3 * s)
        rho = _hypot(dl, dh)
        np.maximum(rho, 1e-9, out=rho)
        res = rho - radius
        cauchy = res * (1.0 / ck)
        cauchy *= cauchy
        cauchy += 1.0
        w = (np.abs(res) <= gate) / cauchy
        np.divide(dl, rho, out=B[0])
        np.multiply(B[0], s, out=B[1])
        np.divide(dh, rho, out=B[2])
        np.multiply(B[2], s, out=B[3])
        BW = B * w
        # 4x4 normal equations: cv2.solve costs a few microseconds, np.linalg.solve ~40 on a 4x4
        ok, step = cv2.solve(BW @ B.T + _EPS4, (BW @ res).reshape(4, 1), flags=cv2.DECOMP_CHOLESKY)
        if not ok:
            break
        d0, d1, d2, d3 = step.ravel().tolist()
        c0, c1, c2, c3 = c0 + d0, c1 + d1, c2 + d2, c3 + d3
        moved = abs(d0) + abs(d2) + span * (abs(d1) + abs(d3))  # at the ends of the span
        # converged: a Gauss-Newton step this small leaves a far smaller one; stopping at 0.2 sigma
        # rather than 0.05 saved one iteration in three and changed no figure of 17 evaluated flights
        if ck <= c and moved < 0.2 * sigma:
            break
    return np.array([c0, c1, c2, c3])


def fit_axis(s: np.ndarray, lat: np.ndarray, h: np.ndarray, radius: float, sigma: float, init: np.ndarray,
             iterations: int = 6, max_points: int = 400, warm: bool = False, _mirror_guard: bool = True
             ) -> tuple[np.ndarray, float, np.ndarray]:
    """Known-radius cylinder fit: axis ``l = a0 + a1 s``, ``h = b0 + b1 s`` to points ``(s, l, h)``.

    Robust Gauss-Newton (Cauchy weights, scale from the pipe radius down to ``2 sigma``) on an
    even subsample of at most ``max_points``. Returns the coefficients, the RMS of the radial residual ``|p - axis| - r``
    of the points within 3 scales, and that inlier mask (of the subsample). ``warm``: ``init`` is
    already a fit of most of the points (a refit after the run grew): the scale schedule starts
    at a quarter of the radius instead of the radius.
    """
    c = max(2.0 * sigma, 1e-6)
    s = np.asarray(s, dtype=np.float64)
    if s.size > max_points:  # an even subsample is plenty for 4 parameters
        k = np.arange(max_points, dtype=np.int64) * (s.size - 1) // (max_points - 1)
        s, lat, h = s[k], lat[k], h[k]
    lat = np.asarray(lat, dtype=np.float64)
    h = np.asarray(h, dtype=np.float64)
    coef = _gauss_newton_axis(s, lat, h, radius, sigma, init, iterations, warm)
    dl = lat - (coef[0] + coef[1] * s)
    dh = h - (coef[2] + coef[3] * s)
    res = _hypot(dl, dh)
    res -= radius
    keep = np.abs(res) <= 3 * c
    n_keep = int(np.count_nonzero(keep))
    # median(dh) < 0 (most points below the axis), counted rather than sorted
    if _mirror_guard and n_keep >= 8 and 2 * int(np.count_nonzero(dh[keep] < 0.0)) > n_keep:
        # the mirrored minimum (axis above the seen surface, points on the circle's far half):
        # restart one radius lower, where only the true solution is downhill
        lower = coef.copy()
        lower[2] -= radius
        return fit_axis(s, lat, h, radius, sigma, lower, iterations, max_points, _mirror_guard=False)
    rk = res[keep]
    rms = math.sqrt(float(rk @ rk) / rk.size) if rk.size else math.inf
    return coef, rms, keep


def _strip(camera: CameraModel, z: np.ndarray, a_px: np.ndarray, b_px: np.ndarray, half: int, pitch: float = 1.0
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray, tuple[np.ndarray, np.ndarray], np.ndarray]:
    """Pixels of a strip along the image segment ``a_px``-``b_px``: rows every ``pitch`` pixels
    along it, ``2 half + 1`` samples ``pitch`` pixels apart across it (nearest pixel).

    Returns the depth ``(L, K)`` float32 (0 outside the image or invalid), the ray slopes
    ``(u - cx) / fx`` and ``(v - cy) / fy`` ``(L, K)`` float32, the sampling maps (the pixel
    columns and rows, float32 ``(L, K)``, for :func:`_sample` of other images) and whether each
    row lies wholly inside the image ``(L,)``. Row ``i`` is at ``t = i / (L - 1)`` of the segment.
    """
    v = b_px - a_px
    length = float(np.hypot(*v))
    n_along = max(int(math.ceil(length / pitch)) + 1, 2)
    t = np.arange(n_along, dtype=np.float32)
    t *= np.float32(1.0 / (n_along - 1))  # np.linspace's overhead is 3x this
    nrm = np.array([-v[1], v[0]], np.float32) / np.float32(max(length, 1e-9))
    off = np.arange(-half, half + 1, dtype=np.float32) * np.float32(pitch)
    dpt = camera.depth
    # nearest pixel of every sample, rounded in float32
    uf = np.add.outer(np.float32(a_px[0]) + t * np.float32(v[0]), off * nrm[0])
    vf = np.add.outer(np.float32(a_px[1]) + t * np.float32(v[1]), off * nrm[1])
    np.rint(uf, out=uf)
    np.rint(vf, out=vf)
    zz = _sample(z, (uf, vf))
    # a row is a straight run of samples: wholly inside when both of its ends are
    w1, h1 = dpt.width - 1, dpt.height - 1
    whole = (uf[:, 0] >= 0) & (uf[:, 0] <= w1) & (uf[:, -1] >= 0) & (uf[:, -1] <= w1)
    whole &= (vf[:, 0] >= 0) & (vf[:, 0] <= h1) & (vf[:, -1] >= 0) & (vf[:, -1] <= h1)
    rx = uf - np.float32(dpt.cx)
    rx *= np.float32(1.0 / dpt.fx)
    ry = vf - np.float32(dpt.cy)
    ry *= np.float32(1.0 / dpt.fy)
    return zz, rx, ry, (uf, vf), whole


def _sample(img: np.ndarray, maps: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
    """``img`` (float32, any row stride) at the integer pixel positions ``maps`` (float32 columns,
    rows), 0 outside the image: a nearest-neighbour ``cv2.remap``, three times faster than a
    clipped flat-index ``np.take`` and no contiguous copy of ``img`` needed."""
    return cv2.remap(img, maps[0], maps[1], cv2.INTER_NEAREST, borderMode=cv2.BORDER_CONSTANT, borderValue=0)


def _frame_coords(zz: np.ndarray, rx: np.ndarray, ry: np.ndarray, frame: tuple[np.ndarray, ...]) -> np.ndarray:
    """``(3, L, K)`` float32 ``(s, l, h)`` planes of the points ``p = z (rx, ry, 1)`` in the
    plane-aligned frame ``(o, e_s, e_l, n)``: one ``(3, 3) @ (3, N)`` product. Planes, not
    ``(L, K, 3)`` triplets: every later test runs on one coordinate, and contiguous float32 is
    twice as fast as a stride-3 view (the product itself five times)."""
    o, es, el, n = frame
    E = np.stack([es, el, n])  # (3, 3): rows e_s, e_l, n
    q = np.empty((3,) + zz.shape, np.float32)
    np.multiply(rx, zz, out=q[0])
    np.multiply(ry, zz, out=q[1])
    q[2] = zz
    c = E.astype(np.float32) @ q.reshape(3, -1)
    c -= (E @ o).astype(np.float32)[:, None]
    return c.reshape((3,) + zz.shape)


def _even_points(coords: np.ndarray, mask: np.ndarray, row0: int, max_points: int
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(s, l, h)`` of an even subsample (at most ``max_points``) of the strip points selected by
    ``mask`` -- a boolean ``(rows, K)`` over the strip rows from ``row0`` -- taken from the
    ``(3, L, K)`` coordinate planes without materialising the full selection first."""
    idx = np.flatnonzero(mask)
    if idx.size > max_points:
        idx = idx[np.arange(max_points, dtype=np.int64) * (idx.size - 1) // (max_points - 1)]
    idx += row0 * coords.shape[2]
    flat = coords.reshape(3, -1)
    return flat[0, idx], flat[1, idx], flat[2, idx]


def _row_sum(x: np.ndarray) -> np.ndarray:
    """Sum of each row of a strip ``(L, K)`` (bool or float) as float32 ``(L,)``: a matrix-vector
    product; numpy's reductions over a short last axis cost four times as much."""
    return x.astype(np.float32, copy=False) @ np.ones(x.shape[1], np.float32)


def _median(x: np.ndarray) -> float:
    """Median of a non-empty 1-D array (``np.median`` without its overhead)."""
    k = x.size // 2
    part = np.partition(x, (k - 1, k) if x.size % 2 == 0 and k > 0 else k)
    return float(0.5 * (part[k - 1] + part[k])) if x.size % 2 == 0 and k > 0 else float(part[k])


def _ray_axis_distance(rx: np.ndarray, ry: np.ndarray, axis: Axis) -> np.ndarray:
    """Signed distance (metres; the sign tells the side) between each pixel's viewing ray
    ``(rx, ry, 1)`` and the axis line, for a strip ``(L, K)`` of pixels.

    ``((r x u) . p0) / |r x u|``: the numerator is linear in the ray; the denominator changes by
    well under 0.1 % across a strip row and is taken at the row's centre pixel.
    """
    p = axis.point(0.0).tolist()
    u = axis.direction.tolist()
    alpha = u[1] * p[2] - u[2] * p[1]
    beta = u[2] * p[0] - u[0] * p[2]
    gamma = u[0] * p[1] - u[1] * p[0]
    num = rx * np.float32(alpha)
    num += ry * np.float32(beta)
    num += np.float32(gamma)
    c = rx.shape[1] // 2
    cx, cy = rx[:, c], ry[:, c]
    n0 = cy * np.float32(u[2]) - np.float32(u[1])
    n1 = np.float32(u[0]) - cx * np.float32(u[2])
    n2 = cx * np.float32(u[1]) - cy * np.float32(u[0])
    den = n0 * n0
    den += n1 * n1
    den += n2 * n2
    np.sqrt(den, out=den)
    np.maximum(den, np.float32(1e-9), out=den)
    num /= den[:, None]
    return num


def _dilate_rows(flags: np.ndarray, k: int) -> np.ndarray:
    """Boolean 1-D dilation by ``k`` samples each way (cv2 on a one-row image: ten times faster
    than on a column)."""
    if k <= 0 or not flags.any():
        return flags
    out = cv2.dilate(np.ascontiguousarray(flags).view(np.uint8).reshape(1, -1), np.ones((1, 2 * k + 1), np.uint8),
                     borderType=cv2.BORDER_CONSTANT, borderValue=0)
    return out.reshape(-1).view(bool)


def _parabola(x: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    """Least-squares ``y = c0 + c1 x + c2 x^2``: ``c2`` and its standard error (NaN, inf when
    the fit is degenerate). Normal equations from power sums (``x`` is O(1), so they are well
    conditioned) and cv2's 3x3 inverse: a tenth of the time of ``np.linalg`` on a stacked design."""
    x2 = x * x
    s0, s1, s2, s3, s4 = float(x.size), float(x.sum()), float(x2.sum()), float(x2 @ x), float(x2 @ x2)
    t = np.array([[y.sum()], [x @ y], [x2 @ y]])
    M = np.array([[s0, s1, s2], [s1, s2, s3], [s2, s3, s4]])
    det, inv = cv2.invert(M, flags=cv2.DECOMP_LU)
    if not det or not math.isfinite(det):
        return math.nan, math.inf
    c = inv @ t
    sse = max(float(y @ y) - float((c * t).sum()), 0.0)  # |y - A c|^2 = y.y - c.(A^T y) at the optimum
    return float(c[2, 0]), math.sqrt(sse / max(x.size - 3, 1) * max(float(inv[2, 2]), 0.0))


def _trim_drift(inl: np.ndarray, dl: np.ndarray, thr: float, whole: np.ndarray, srow: np.ndarray,
                min_slope: float, min_rows: int = 3) -> tuple[int, int, float | None, float | None]:
    """Rows to keep of a run, and where a bend starts at either end (``s``, or None).

    An end is bent when its rows' mean lateral offset of the inliers departs from the run's median
    by more than ``thr`` on one side for ``min_rows`` rows or more and reaches ``2 thr`` (rows with
    fewer than 2 inliers, or cut by the image border (``whole`` False), are neutral): a bend's
    drift keeps one side and grows until its points leave the tube, a hole or a shadow on one side
    of the silhouette shifts the centroid by at most ~r/2. The bend's start is the zero crossing
    of the offset's least-squares line over the drifting rows (``srow``: each row's ``s``), whose
    slope must exceed a quarter of ``min_slope`` (``sin`` of the smallest bend) and grow away from
    the straight part.
    """
    cnt = _row_sum(inl)
    mean = _row_sum(inl * dl) / np.maximum(cnt, 1)  # 0 on rows without inliers
    valid = (cnt >= 2) & whole
    n = cnt.size
    if valid.sum() < 2 * min_rows + 1:
        return 0, n - 1, None, None
    off = mean - _median(mean[valid])
    dev = valid & (np.abs(off) > thr)
    good = np.flatnonzero(valid & ~dev)
    if good.size == 0:
        return 0, n - 1, None, None
    first, last = int(good[0]), int(good[-1])

    def bend_start(tail: np.ndarray, edge: float) -> float | None:
        rows = tail[dev[tail]]
        t = off[rows]
        if t.size < min_rows or not (np.all(t > 0) or np.all(t < 0)) or float(np.abs(t).max()) < 2.0 * thr:
            return None
        x = srow[rows].astype(np.float64)
        if np.ptp(x) <= 0:
            return None
        xc = x - x.mean()
        tt = t.astype(np.float64)
        k = float(xc @ tt) / float(xc @ xc)  # least-squares line (np.polyfit's overhead is 20 us)
        b = float(tt.mean()) - k * float(x.mean())
        # the centroid of a bent arm drifts at about sin(angle) / 2 per metre along the axis, away
        # from the straight part; a one-sided hole or shadow gives a constant shift
        away = np.sign(x.mean() - edge) * np.sign(t[0])
        if not np.isfinite(k) or abs(k) < 0.25 * min_slope or np.sign(k) != away:
            return None
        sv = -b / k
        lo, hi = sorted((edge, float(x[np.argmax(np.abs(t))])))
        return float(np.clip(sv, lo, hi))  # between the last straight row and the strongest drift

    b0 = bend_start(np.arange(0, first), float(srow[first]))
    b1 = bend_start(np.arange(last + 1, n), float(srow[last]))
    return (first if b0 is not None else 0), (last if b1 is not None else n - 1), b0, b1


def _follow(inl: np.ndarray, absent: np.ndarray, i0: int, i1: int, gap: int = 3) -> tuple[int, int] | None:
    """Rows of the run of inlier rows containing ``[i0, i1]``; it ends where ``gap`` consecutive
    rows show the pipe absent (ground behind it or an occluder in front)."""
    has = _row_sum(inl) > 0
    L = has.size
    n = max(L - gap + 1, 0)
    ab2 = absent[:n].copy()  # windows of `gap` absent rows; 3 full-resolution rows bridge gaps of <= 2 px (as the labels)
    for k in range(1, gap):
        ab2 &= absent[k : k + n]
    fwd = np.flatnonzero(ab2[i1:])
    stop_f = i1 + int(fwd[0]) if fwd.size else L
    bwd = np.flatnonzero(ab2[:i0][::-1])
    stop_b = i0 - int(bwd[0]) - 1 if bwd.size else -1
    ls = np.flatnonzero(has[stop_b + 1 : stop_f]) + stop_b + 1
    if ls.size == 0:
        return None
    return int(ls[0]), int(ls[-1])


def _end_inliers(camera: CameraModel, z: np.ndarray, a_px: np.ndarray, b_px: np.ndarray, t0: float, t1: float,
                 half_px: float, coef: tuple[float, float, float, float],
                 frame: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray], max_rho: float) -> np.ndarray:
    """Along-axis coordinates ``s`` of the full-resolution pixels on the cylinder surface (axis
    distance ``<= max_rho``) between strip positions ``t0`` and ``t1`` of the image segment
    ``a_px``-``b_px``."""
    v = b_px - a_px
    zz, rx, ry, _, _ = _strip(camera, z, a_px + t0 * v, a_px + t1 * v, int(math.ceil(half_px)))
    s, lat, hh = _frame_coords(zz, rx, ry, frame)
    a0, a1, b0, b1 = coef
    inl = (zz > 0) & (_hypot(lat - (a0 + a1 * s), hh - (b0 + b1 * s)) <= max_rho)
    return s[inl]


@dataclass(frozen=True)
class _StripScale:
    """Pixel scales of one candidate's strip (full-resolution pixels unless a unit is given),
    all from the pipe's range, its radius (``mission.json``) and the focal length."""

    fp_pipe: float  # one pixel at the pipe's range, metres
    width_px: float  # the pipe's image width
    shift: float  # parallax of the pipe's top against its axis
    pitch: float  # strip sampling, along and across
    fp_step: float  # one strip row (or column) at the pipe, metres
    beside_px: float  # width of the "beside" band each side of the silhouette
    half: int  # strip samples each side of the centre line
    reach: int  # strip rows within which an object crossing obliquely meets both sides (~r)
    gap: int  # absent strip rows that end a run (~3 px)

    @staticmethod
    def at(range_m: float, radius: float, fx: float, samples_across: float) -> _StripScale:
        """Scales at ``range_m`` (metres along the optical axis) for a pipe of ``radius`` metres
        and a focal length ``fx`` pixels; the pipe's width holds ``samples_across`` samples."""
        zc = max(range_m, 1e-6)
        fp_pipe = zc / fx
        width_px = 2 * radius * fx / zc
        pitch = max(1.0, width_px / samples_across)
        fp_step = fp_pipe * pitch
        # a cylinder's silhouette is symmetric about its projected axis: half its width plus the
        # "beside" band of 2.5 px each side (at least one sample wide)
        beside_px = max(2.5, 0.5 + 1.25 * pitch)
        return _StripScale(
            fp_pipe=fp_pipe, width_px=width_px, shift=fx * 0.6 * radius / zc, pitch=pitch, fp_step=fp_step,
            beside_px=beside_px, half=int(math.ceil((0.5 * width_px + beside_px) / pitch)),
            reach=max(1, int(round(radius / fp_step))), gap=max(2, int(math.ceil(3.0 / pitch))))


@dataclass
class _AxisStrip:
    """A candidate's strip of depth samples, ``(L, K)`` float32 each (:func:`_strip`), in its
    plane-aligned frame: ``coords`` the ``(3, L, K)`` planes ``(s, l, h)`` (metres, ``h`` above
    the plane), ``ground`` the local ground above the plane there, ``valid`` where depth exists,
    ``whole`` the rows wholly inside the image, ``segment`` the image segment (pixels) it follows."""

    valid: np.ndarray
    rx: np.ndarray
    ry: np.ndarray
    coords: np.ndarray
    ground: np.ndarray
    whole: np.ndarray
    segment: tuple[np.ndarray, np.ndarray]

    @property
    def s(self) -> np.ndarray:
        return self.coords[0]

    @property
    def lat(self) -> np.ndarray:
        return self.coords[1]

    @property
    def h(self) -> np.ndarray:
        return self.coords[2]


@dataclass
class _Tube:
    """The strip against the current axis: lateral and vertical offsets ``dl``/``dh`` and radial
    distance ``rho`` of every sample (metres), ``inliers`` on the cylinder, ``ray_dist`` each
    ray's distance to the axis (metres), ``absent`` the rows where the pipe is not seen."""

    dl: np.ndarray
    dh: np.ndarray
    rho: np.ndarray
    inliers: np.ndarray
    ray_dist: np.ndarray
    absent: np.ndarray


@dataclass(frozen=True)
class _EdgeReach:
    """The sensor's measured edge model at the pipe (metres): ``edge`` the reach of fattened or
    mixed readings about the silhouette, ``blur`` its 20-80 % rise (both 0 when below the pixel
    footprint), ``fit`` how far from the axis rays may be to feed the cylinder fit."""

    edge: float
    blur: float
    fit: float

    @staticmethod
    def of(cand: PairCandidate, radius: float, fp_pipe: float) -> _EdgeReach:
        """From the pair's measured edge reach and blur where they exceed the pixel footprint
        ``fp_pipe`` at the pipe (below it the silhouette is as sharp as the pixel grid can tell)."""
        edge = cand.edge if cand.edge > fp_pipe else 0.0
        blur = cand.blur if cand.blur > fp_pipe else 0.0
        fit = max(radius - edge, 0.5 * radius) if edge > 0 else radius + fp_pipe
        return _EdgeReach(edge, blur, fit)


def _rejected(axis: Axis, reason: str) -> Axis:
    """A copy of ``axis``'s frame and coefficients carrying the failed test's ``reason``."""
    return Axis(axis.o, axis.es, axis.el, axis.n, axis.coef, meta={"reason": reason})


def _image_span(axis: Axis, camera: CameraModel, far: float
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None:
    """The axis line within ``far`` metres of its origin clipped to the image: its two 3-D ends
    (camera frame, metres) and their pixels, or None when it is not in front of the camera."""
    dpt = camera.depth
    ends = axis.point(np.array([-far, far]))
    clip = clip_to_frustum(ends[0], ends[1], camera)
    if clip is None:
        return None
    uv = []
    for q in clip:  # project both ends (python floats; clip_to_frustum keeps them in front)
        x, y, zq = q.tolist()
        if not (zq > 0 and math.isfinite(x) and math.isfinite(y)):
            return None
        uv.append(np.array([dpt.fx * x / zq + dpt.cx, dpt.fy * y / zq + dpt.cy]))
    return clip[0], clip[1], uv[0], uv[1]


def _sample_axis_strip(camera: CameraModel, z: np.ndarray, ground: np.ndarray | None, a_px: np.ndarray,
                       b_px: np.ndarray, axis: Axis, scale: _StripScale) -> _AxisStrip:
    """The strip along the image segment ``a_px``-``b_px`` at ``scale``'s pitch, in ``axis``'s frame;
    ``ground``: full-resolution local ground above the plane (None: flat)."""
    zz, rx, ry, maps, whole = _strip(camera, z, a_px, b_px, scale.half, scale.pitch)
    coords = _frame_coords(zz, rx, ry, (axis.o, axis.es, axis.el, axis.n))
    gl = _sample(ground, maps) if ground is not None else np.zeros_like(coords[2])
    return _AxisStrip(zz > 0, rx, ry, coords, gl, whole, (a_px, b_px))


def _seed_axis(cand: PairCandidate, st: _AxisStrip, axis: Axis, tol: Tolerances) -> tuple[int, float] | str:
    """Initial axis (set in ``axis.coef``) from the in-band points over the pair's extent.

    Returns the strip row to follow from (the seed row nearest the pair's centre: the extent may
    straddle an occluder) and the fit's radial RMS (metres), or the reason the candidate fails
    before any follow: too few points, rims too steep, on the ground, too high.
    """
    r = tol.radius
    s, lat, hl = st.s, st.lat, st.h - st.ground  # hl: above the local ground
    sc0, sc1 = sorted((float((cand.p0 - axis.o) @ axis.es), float((cand.p1 - axis.o) @ axis.es)))
    in_seed = st.valid & (s >= sc0) & (s <= sc1) & (np.abs(lat) <= r + 2 * tol.footprint) & (hl >= tol.band[0])
    in_seed &= hl <= tol.band[1]
    if np.count_nonzero(in_seed) < 8:
        return "no points around the centre line"
    # initial axis: the pair's own 3-D direction gives the slope against the plane
    d = cand.direction
    slope = float(d @ axis.n) / max(float(d @ axis.es), 1e-9)
    # an excavator's boom or a ramp: rims climbing at three times the admissible axis slope never
    # fitted to a pipe in the simulated flights (accepted pipes' pairs: |slope| <= 0.18, their
    # axes <= 0.03), so they are not worth a cylinder fit and a follow
    if abs(slope) > 3.0 * tol.max_slope:
        return f"not along the ground (pair slope {slope:.2f})"
    hs = st.h[in_seed] - np.float32(slope) * s[in_seed]
    # the median height of a cylinder's top seen from above is ~0.87 r over the axis: starting one
    # radius below the median keeps the fit clear of the mirrored solution above the surface
    axis.coef = np.array([_median(lat[in_seed]), 0.0, _median(hs) - r, slope])
    # early exits for the commonest bait (a hose on the ground) and tall objects, from the seed's
    # median height above the local ground (~0.87 r over the axis), with a margin
    h0 = _median(hl[in_seed]) - 0.87 * r
    margin = max(3.0 * tol.sigma, 0.5 * r)
    if h0 - r < tol.clearance - margin:
        return f"on the ground (axis {h0:.3f} m)"
    if h0 + r > tol.top + margin:
        return f"too high (top {h0 + r:.3f} m)"
    # fit on the seed points first, so that the first follow already tests against the pipe
    axis.coef, rms, _ = fit_axis(*_even_points(st.coords, in_seed, 0, 300), r, tol.sigma, axis.coef, max_points=300)
    cnt_seed = _row_sum(in_seed)
    rows = np.flatnonzero(cnt_seed)
    row_s = _row_sum(in_seed[rows] * s[rows]) / cnt_seed[rows]
    return int(rows[np.argmin(np.abs(row_s - 0.5 * (sc0 + sc1)))]), rms


def _tube(st: _AxisStrip, axis: Axis, tol: Tolerances, scale: _StripScale, reach: _EdgeReach) -> _Tube:
    """The strip measured against the current axis, and the rows where the pipe is absent.

    The pipe is not there where a reading lies on a ray that would cross the pipe but is not on
    its surface: ground behind it (its end) or something in front (an occluder, as the labels
    define visibility); holes and shadows are unknown and bridged. Judged on the pixels on the
    centre line's projection (where the labels test visibility), by majority of surface vs.
    non-surface readings. An object lying across the pipe (a bucket, an arm) shows on both sides
    of the silhouette reaching at least the pipe's bottom; a post or an object beside the pipe
    shows on one side only, a wall or hose passing under it stays below its bottom.
    """
    r = tol.radius
    a0, a1, b0, b1 = (float(c) for c in axis.coef)  # python floats keep the arrays float32
    s = st.s
    dl = st.lat - (a0 + a1 * s)
    dh = st.h - (b0 + b1 * s)
    rho = _hypot(dl, dh)
    inl = st.valid & (rho <= r + tol.radial)
    rd = _ray_axis_distance(st.rx, st.ry, axis)
    ard = np.abs(rd)
    core = st.valid & (ard <= max(0.25 * r, scale.fp_step))
    shell = core & (np.abs(rho - r) <= tol.radial)
    absent = _row_sum(core) > 2.0 * _row_sum(shell)  # off-surface readings outnumber on-surface ones
    fp, edge = scale.fp_pipe, reach.edge
    beside = st.valid & (ard > r + 0.5 * fp + edge) & (ard <= r + scale.beside_px * fp + edge)
    beside &= dh >= -(r + max(3.0 * tol.sigma, 0.25 * r))
    left = _row_sum(beside & (rd > 0)) > 0
    if left.any():  # both sides needed: skip the right-hand side and the dilations otherwise
        right = _row_sum(beside & (rd < 0)) > 0
        if right.any():
            absent |= _dilate_rows(left, scale.reach) & _dilate_rows(right, scale.reach)
    return _Tube(dl, dh, rho, inl, ard, absent)


def _follow_axis(st: _AxisStrip, axis: Axis, tol: Tolerances, scale: _StripScale, reach: _EdgeReach,
                 mid_row: int, rms: float) -> tuple[tuple[int, int], float, _Tube] | str:
    """Follow the axis from ``mid_row`` to the run's ends, refit it on the run (known-radius
    cylinder), follow again; at most three rounds, stopping when the run no longer changes or the
    axis moved by well under the noise. Returns the run's strip rows, the fit's radial RMS
    (metres) and the tube of the last follow, or the reason it failed."""
    r = tol.radius
    i0 = i1 = mid_row
    run = None
    tube = None
    for _ in range(3):
        tube = _tube(st, axis, tol, scale, reach)
        new_run = _follow(tube.inliers, tube.absent, i0, i1, scale.gap)
        if new_run is None:
            return "no inliers on the axis"
        if new_run == run:
            break
        run = new_run
        j0, j1 = run
        fs = st.valid[j0 : j1 + 1] & (tube.rho[j0 : j1 + 1] <= r + 3 * tol.radial)
        if reach.edge > 0:  # the fit sees the cylinder, not the sensor's edge readings
            fs &= tube.ray_dist[j0 : j1 + 1] <= reach.fit
        if np.count_nonzero(fs) < 8:
            return "too few inliers"
        old_coef = axis.coef
        axis.coef, rms, _ = fit_axis(*_even_points(st.coords, fs, j0, 400), r, tol.sigma, axis.coef, warm=True)
        i0, i1 = j0, j1
        # an axis that moved by well under the noise over the run cannot change the run: done
        sr = st.s[j0 : j1 + 1][fs]
        reach_s = float(max(abs(sr.min()), abs(sr.max())))
        dc = np.abs(axis.coef - old_coef)
        if dc[0] + dc[2] + reach_s * (dc[1] + dc[3]) < 0.5 * tol.sigma:
            break
    if run is None or tube is None:  # unreachable: the first round sets both or returns
        return "no inliers on the axis"
    return run, rms, tube


def _refit_straight(st: _AxisStrip, axis: Axis, tol: Tolerances, scale: _StripScale, reach: _EdgeReach,
                    run: tuple[int, int], tube: _Tube, rms: float) -> tuple[_Tube, float]:
    """Refit on the straight part of the run when an end drifts off the axis (a bend).

    Past a bend the next arm's points stay inside the inlier tube for ``(r + tol) / sin(angle)``
    and their lateral centroid drifts off the axis; they pull the fit towards the next arm. The
    run keeps its ends: moving an end on this evidence alone mistakes sensor holes near the border
    for bends; a detected next arm is cut at the true vertex by :func:`join_bends`. Returns the
    tube with the refitted offsets and inliers (its ``absent`` and ``ray_dist`` unchanged) and the RMS.
    """
    r = tol.radius
    j0, j1 = run
    s, lat, hh = st.s, st.lat, st.h
    sub = tube.inliers[j0 : j1 + 1]
    srow = _row_sum(sub * s[j0 : j1 + 1]) / np.maximum(_row_sum(sub), 1)
    tail_rows = max(3, int(math.ceil(r / scale.fp_step)))  # a bent arm stays in the tube >= r along the axis
    t0, t1, bs0, bs1 = _trim_drift(sub, tube.dl[j0 : j1 + 1], 0.3 * r, st.whole[j0 : j1 + 1], srow,
                                   math.sin(tol.min_bend), tail_rows)
    if bs0 is None and bs1 is None:
        return tube, rms
    k0, k1 = j0 + t0, j0 + t1
    a0, a1, b0, b1 = (float(c) for c in axis.coef)
    fs = st.valid[k0 : k1 + 1] & (_hypot(lat[k0 : k1 + 1] - (a0 + a1 * s[k0 : k1 + 1]),
                                         hh[k0 : k1 + 1] - (b0 + b1 * s[k0 : k1 + 1])) <= r + 3 * tol.radial)
    if reach.edge > 0:
        fs &= tube.ray_dist[k0 : k1 + 1] <= reach.fit
    if np.count_nonzero(fs) < 8:
        return tube, rms
    axis.coef, rms, _ = fit_axis(*_even_points(st.coords, fs, k0, 400), r, tol.sigma, axis.coef, warm=True)
    a0, a1, b0, b1 = (float(c) for c in axis.coef)
    dl = lat - (a0 + a1 * s)
    dh = hh - (b0 + b1 * s)
    inl = st.valid & (_hypot(dl, dh) <= r + tol.radial)
    return _Tube(dl, dh, tube.rho, inl, tube.ray_dist, tube.absent), rms


def _visible_extent(camera: CameraModel, z: np.ndarray, st: _AxisStrip, axis: Axis, tol: Tolerances,
                    scale: _StripScale, run: tuple[int, int], tube: _Tube, far: float) -> np.ndarray | None:
    """Set ``axis.s0``/``s1`` (metres along the axis) and ``axis.clipped`` from the run; returns
    the run's inlier mask, or None when under 8 inliers remain.

    On a strip coarser than the pixel grid the true ends lie up to a row beyond the last sampled
    inliers: they are refined on the full-resolution pixels. An end is clipped by the image when
    the run reaches the strip's end (within the parallax of the pipe's top, >= 3 px) or only
    unknown pixels lie beyond it; it is then the axis clipped to the image frustum, how the labels
    define a visible segment.
    """
    j0, j1 = run
    sel = tube.inliers[j0 : j1 + 1]
    ss = st.s[j0 : j1 + 1][sel]
    if ss.size < 8:
        return None
    s0, s1 = float(ss.min()), float(ss.max())
    L = st.valid.shape[0]
    pitch = scale.pitch
    if pitch > 1.0:
        seg_a, seg_b = st.segment
        a0, a1, b0, b1 = (float(c) for c in axis.coef)
        frame = (axis.o, axis.es, axis.el, axis.n)
        for k, j, jn in ((0, j0, j0 - 1), (1, j1, j1 + 1)):
            if not 0 <= jn < L:
                continue
            fine = _end_inliers(camera, z, seg_a, seg_b, j / (L - 1), jn / (L - 1), scale.half * pitch, (a0, a1, b0, b1),
                                frame, tol.radius + tol.radial)
            if fine.size:
                s0, s1 = (min(s0, float(fine.min())), s1) if k == 0 else (s0, max(s1, float(fine.max())))
    border = max(1, int(math.ceil(max(3.0, math.ceil(scale.shift) + 2.0) / pitch)))  # >= 3 px
    absent = tube.absent
    clip0 = j0 <= border or not absent[:j0].any()
    clip1 = j1 >= L - 1 - border or not absent[j1 + 1 :].any()
    span = _image_span(axis, camera, far)
    if span is not None and (clip0 or clip1):
        sa, sb = sorted((float((span[0] - axis.o) @ axis.es), float((span[1] - axis.o) @ axis.es)))
        s0, s1 = (sa if clip0 else s0), (sb if clip1 else s1)
    axis.s0, axis.s1 = s0, s1
    axis.clipped = (clip0, clip1)
    return sel


def _surface_noise(tube: _Tube, run: tuple[int, int], radius: float) -> float:
    """The object's own depth noise (metres) measured on its top: consecutive strip rows at the
    same lateral offset see the same height of a straight cylinder (or of a wall's top), so half
    the robust spread (1.4826 MAD) of their height differences, over sqrt(2), is the readings'
    noise there -- a dark or a corner-lit surface can be far noisier than the ground the frame's
    noise is measured on (ToF: noise ~ 1 / sqrt(albedo)). Samples within ``0.7 r`` of the axis
    laterally (clear of mixed rim readings); NaN when under 20 pairs."""
    j0, j1 = run
    dl, dh, inl = tube.dl[j0 : j1 + 1], tube.dh[j0 : j1 + 1], tube.inliers[j0 : j1 + 1]
    top = inl & (np.abs(dl) <= 0.7 * radius)
    both = top[1:] & top[:-1]
    if np.count_nonzero(both) < 20:
        return math.nan
    d = (dh[1:] - dh[:-1])[both].astype(np.float64)
    return 1.4826 * float(np.median(np.abs(d - np.median(d)))) / math.sqrt(2.0)


def _core_rms(st: _AxisStrip, axis: Axis, tol: Tolerances, scale: _StripScale, reach: _EdgeReach,
              run: tuple[int, int], tube: _Tube) -> float:
    """Radial residual RMS (metres) of the final axis over the run's readings on rays clear of the
    silhouette's mixed pixels: a ray within a pixel of the silhouette (plus half a pixel's
    footprint and the measured edge reach) may return a depth between the pipe and the ground
    (ToF flying pixels, blur), which is the sensor's edge, not the shape; at least the inner half
    of the pipe's width is kept. Within 3 scales (``2 sigma``) of the surface, as
    :func:`fit_axis` counts; NaN when under 20 readings remain."""
    r = tol.radius
    j0, j1 = run
    rows = slice(j0, j1 + 1)
    a0, a1, b0, b1 = (float(c) for c in axis.coef)
    s = st.s[rows]
    res = _hypot(st.lat[rows] - (a0 + a1 * s), st.h[rows] - (b0 + b1 * s)) - np.float32(r)
    core = max(r - 1.5 * scale.fp_pipe - reach.edge, 0.5 * r)
    keep = st.valid[rows] & (tube.ray_dist[rows] <= core) & (np.abs(res) <= 3.0 * max(2.0 * tol.sigma, 1e-6))
    rk = res[keep].astype(np.float64)
    return math.sqrt(float(rk @ rk) / rk.size) if rk.size >= 20 else math.nan


def _cross_section(st: _AxisStrip, axis: Axis, tol: Tolerances, scale: _StripScale, reach: _EdgeReach,
                   run: tuple[int, int], tube: _Tube, sel: np.ndarray) -> float:
    """The run's cross-section measures, into ``axis.meta``: ``below`` / ``above`` the share of the
    run's rows with something solid under the axis (a wall's face seen obliquely; a pipe has only
    its posts) or standing over it (a face rising above it; a pipe has open sky), ``crown`` and
    ``crown_sd`` the top's curvature (1/r) and its standard error, ``height`` the axis height over
    the plane and ``local_height`` over the local ground (metres). Returns the crown a cylinder
    gives with the same lateral sampling (NaN when under 20 top samples)."""
    r = tol.radius
    j0, j1 = run
    rows = slice(j0, j1 + 1)
    h_c = float(axis.height_at(0.5 * (axis.s0 + axis.s1)))
    dl_r, dh_r = tube.dl[rows], tube.dh[rows]
    near = st.valid[rows] & (np.abs(dl_r) <= r + tol.footprint)
    # mixed readings of a blurred edge lie along the rays through the silhouette, within the
    # measured edge reach of it: not solid matter under the pipe
    blur = reach.blur
    under = near & (np.abs(dl_r) <= (r + tol.footprint if blur <= 0 else max(r - blur, 0.5 * r)))
    if tol.edge_model:
        # matter under the pipe that the camera sees lies on rays passing beside the pipe; mixed
        # ("flying") readings lie on the rays of the pixels straddling the silhouette, whose
        # centres are within a pixel of it (plus half a pixel's footprint and the measured reach)
        under &= tube.ray_dist[rows] > r + 1.5 * scale.fp_pipe + reach.edge
    margin = max(3.0 * tol.sigma, 0.25 * r)
    solid = under & ((st.h[rows] - st.ground[rows]) >= tol.band[0]) & (dh_r < -(r + margin))
    tall = near & (dh_r > r + max(margin, r))
    axis.meta["below"] = float(np.count_nonzero(_row_sum(solid))) / solid.shape[0]
    axis.meta["above"] = float(np.count_nonzero(_row_sum(tall))) / tall.shape[0]
    # cross-section profile: a round top drops towards its shoulders, a flat (wall) top does not;
    # curvature of a least-squares parabola over the top, relative to the pipe's (about 0.6 / r)
    top = near & (np.abs(dl_r) <= min(0.9 * r, reach.fit))
    if tol.edge_model:
        # the height window widened by 3 measured sigmas of the top's own readings (a window cut at
        # -0.3 r drops a noisy shoulder's low readings and flattens the fit: ToF at sigma ~ r / 2),
        # and the rays through the silhouette's mixed pixels left out (see _core_rms)
        sig = max(tol.sigma, axis.meta.get("noise", 0.0) if math.isfinite(axis.meta.get("noise", math.nan)) else 0.0)
        core = max(r - 1.5 * scale.fp_pipe - reach.edge, 0.5 * r)
        top &= (dh_r > -0.3 * r - 3.0 * sig) & (dh_r < 1.5 * r + 3.0 * sig)
        clear = top & (tube.ray_dist[rows] <= core)
        if np.count_nonzero(clear) >= 20:  # else (a narrow, fattened pipe) the lateral window alone
            top = clear
    else:
        top &= (dh_r > -0.3 * r) & (dh_r < 1.5 * r)
    crown, crown_sd, crown_cyl = math.nan, math.inf, math.nan
    if np.count_nonzero(top) >= 20:
        xs = dl_r[top].astype(np.float64) / r
        curv, curv_sd = _parabola(xs, dh_r[top].astype(np.float64) / r)
        crown, crown_sd = -curv, curv_sd
        crown_cyl = -_parabola(xs, np.sqrt(np.maximum(1.0 - xs * xs, 0.0)))[0]
    axis.meta["crown"] = crown
    axis.meta["crown_sd"] = crown_sd
    axis.meta["height"] = h_c
    axis.meta["local_height"] = h_c - _median(st.ground[rows][sel])
    return crown_cyl


def _rejection(axis: Axis, tol: Tolerances, crown_cyl: float) -> str | None:
    """The acceptance tests on a measured axis (Eq. 4-19 length, clearance, top, slope, support,
    solid below, taller object above, round top, cylinder residual): the first failed test's
    reason, or None for a pipe."""
    r = tol.radius
    m = axis.meta
    h_loc, crown, crown_sd = m["local_height"], m["crown"], m["crown_sd"]
    slope = float(axis.coef[3])
    if axis.length < tol.min_length:
        return f"too short ({axis.length:.3f} m)"
    if h_loc - r < tol.clearance:
        return f"on the ground (axis {h_loc:.3f} m above the local ground)"
    if h_loc + r > tol.top:
        return f"too high (top {h_loc + r:.3f} m)"
    if abs(slope) > tol.max_slope:
        return f"not along the ground (slope {slope:.2f})"
    if axis.support < tol.min_support:
        return f"weak support ({axis.support:.2f})"
    if m["below"] > tol.max_below:
        return f"solid below ({100 * m['below']:.0f} % of the run)"
    if m["above"] > tol.max_above:
        return f"under a taller object ({100 * m['above']:.0f} % of the run)"
    if not tol.edge_model and tol.crown_test and not crown >= max(tol.min_crown, 2.5 * crown_sd):
        return f"flat top, not round (curvature {crown:.2f} +- {crown_sd:.2f})"
    if tol.edge_model and (tol.crown_test or tol.crown_dithered) and not crown >= max(tol.min_crown,
                                                                                       crown_cyl - 2.5 * crown_sd):
        # flatter than a cylinder by more than 2.5 standard errors of the measured curvature (the
        # thesis has no such test; before, a top had to prove its roundness, crown >= 2.5 sd,
        # which a short or noisy run cannot), and never below min_crown
        return f"flat top, not round (curvature {crown:.2f} +- {crown_sd:.2f}, a cylinder {crown_cyl:.2f})"
    # second pass: the residual of the readings clear of the silhouette's mixed pixels (_core_rms)
    rms = m.get("core_rms", math.nan) if tol.edge_model else axis.rms
    rms = axis.rms if not math.isfinite(rms) else rms
    if rms > tol.max_rms:
        return f"not a cylinder (rms {rms * 1000:.1f} mm)"
    return None


def extend_axis(cand: PairCandidate, z: np.ndarray, camera: CameraModel, plane: np.ndarray, tol: Tolerances,
                ground: np.ndarray | None = None, samples_across: float = 12.0) -> Axis | None:
    """Fit the pipe axis around a pair's centre line and follow it to the visible ends.

    ``z``: full-resolution depth (metres, 0 = none); ``plane``: the ground plane in the depth
    camera frame; ``ground``: full-resolution local ground above the plane (or None for a flat
    ground); the band, clearance, "ground seen" and "occluded" tests use heights above it, the
    axis and the reported heights are above the plane.

    The strip along the axis is sampled so that the pipe's width holds about ``samples_across``
    samples (every pixel for a pipe narrower than that, every ``width / samples_across`` pixels
    across a wider one), its rows at the same pitch (a coarser row step on a narrow pipe was
    tried: it split a run at a post in the rig-3seg flight and saved nothing measurable): the work
    per candidate no longer grows with the square of the pipe's image width, and the row and gap
    tests keep their metric meaning; the ends are refined on the full-resolution pixels.

    Steps: :func:`_seed_axis` (fit on the pair's extent, early bait exits), :func:`_follow_axis`
    (follow and refit), :func:`_refit_straight` (bends), :func:`_visible_extent` (ends, clipping),
    :func:`_cross_section` and :func:`_rejection` (acceptance).

    Returns the accepted :class:`Axis` (``meta['reason']`` unset) or, for a rejected candidate,
    an Axis with ``meta['reason']`` saying which test failed, or None when it cannot be
    evaluated (axis outside the image).
    """
    r = tol.radius
    mid = 0.5 * (cand.p0 + cand.p1)
    o, es, el, n = plane_frame(plane, cand.direction, mid)
    far = 2.0 * camera.depth.max_depth if np.isfinite(camera.depth.max_depth) else 100.0
    h_mid = float(n @ mid + plane[3])
    axis = Axis(o, es, el, n, np.array([0.0, 0.0, max(h_mid - 0.3 * r, r), 0.0]))
    span = _image_span(axis, camera, far)
    if span is None:
        return None
    scale = _StripScale.at(float(mid[2]), r, camera.depth.fx, samples_across)
    st = _sample_axis_strip(camera, z, ground, span[2], span[3], axis, scale)
    reach = _EdgeReach.of(cand, r, scale.fp_pipe)
    seed = _seed_axis(cand, st, axis, tol)
    if isinstance(seed, str):
        return _rejected(axis, seed)
    followed = _follow_axis(st, axis, tol, scale, reach, *seed)
    if isinstance(followed, str):
        return _rejected(axis, followed)
    run, rms, tube = followed
    tube, rms = _refit_straight(st, axis, tol, scale, reach, run, tube, rms)
    sel = _visible_extent(camera, z, st, axis, tol, scale, run, tube, far)
    if sel is None:
        return _rejected(axis, "too few inliers")
    # acceptance: Eq. 4-19 length, support ("vicinity" count), bait tests
    j0, j1 = run
    axis.inliers = int(np.count_nonzero(sel))
    axis.support = axis.inliers / ((j1 - j0 + 1) * max(0.85 * scale.width_px / scale.pitch, 1.0))
    axis.rms = rms
    if tol.edge_model:
        axis.meta["noise"] = _surface_noise(tube, run, tol.radius)
        axis.meta["core_rms"] = _core_rms(st, axis, tol, scale, reach, run, tube)
    crown_cyl = _cross_section(st, axis, tol, scale, reach, run, tube, sel)
    reason = _rejection(axis, tol, crown_cyl)
    if reason:
        axis.meta["reason"] = reason
    return axis


def leftovers(cand: PairCandidate, axis: Axis, min_length: float) -> list[PairCandidate]:
    """Parts of a candidate's centre line beyond the axis's visible extent (past an occluder),
    at least ``min_length`` long, as new candidates."""
    out = []
    sa = float((cand.p0 - axis.o) @ axis.es)
    sb = float((cand.p1 - axis.o) @ axis.es)
    if abs(sb - sa) < 1e-12:
        return out
    lo, hi = sorted((axis.s0, axis.s1))
    for u0, u1 in ((min(sa, sb), lo), (hi, max(sa, sb))):
        if u1 - u0 >= min_length:
            t0, t1 = (u0 - sa) / (sb - sa), (u1 - sa) / (sb - sa)
            q0 = cand.p0 + t0 * (cand.p1 - cand.p0)
            q1 = cand.p0 + t1 * (cand.p1 - cand.p0)
            out.append(PairCandidate(q0, q1, cand.spacing, cand.pair, cand.rim_heights, cand.edge, cand.blur))
    return out


def covered(cand: PairCandidate, axes: list[Axis], tol: Tolerances) -> bool:
    """True when the candidate lies on an accepted axis within its visible extent (already found)."""
    mid = 0.5 * (cand.p0 + cand.p1)
    dc = cand.direction
    cos_t, lim = math.cos(tol.angle), 2 * tol.radius + 2 * tol.footprint
    for a in axes:
        u = a.direction
        if abs(float(dc @ u)) < cos_t:
            continue
        e = a.endpoints
        w = mid - e[0]
        t = float(w @ u)
        if float(w @ w) - t * t > lim * lim:  # Eq. 4-17 distance to the axis line, squared
            continue
        if 0.0 <= t <= _norm(e[1] - e[0]):
            return True
    return False


def dedupe_axes(axes: list[Axis], tol: Tolerances) -> list[Axis]:
    """Keep one axis per pipe stretch: later axes collinear with and overlapping an earlier one go."""
    out: list[Axis] = []
    for a in sorted(axes, key=lambda x: -x.length):
        ea = a.endpoints
        dup = False
        for b in out:
            if abs(float(a.direction @ b.direction)) < math.cos(tol.angle):
                continue
            dist = point_line_distance(ea, b.endpoints[0], b.direction)
            if dist.max() > 2 * tol.radius + 2 * tol.footprint:
                continue
            t = (ea - b.endpoints[0]) @ b.direction
            if min(t.max(), b.length) - max(t.min(), 0.0) > 0.3 * min(a.length, b.length):
                dup = True
                break
        if not dup:
            out.append(a)
    return out


def _closest_points(p: np.ndarray, u: np.ndarray, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    w = p - q
    a, b, c = u @ u, u @ v, v @ v
    d, e = u @ w, v @ w
    den = a * c - b * b
    if den < 1e-12:
        return None
    sc = (b * e - c * d) / den
    tc = (a * e - b * d) / den
    return p + sc * u, q + tc * v


def join_bends(axes: list[Axis], tol: Tolerances) -> list[tuple[int, int]]:
    """Cut segments that meet at a bend at the intersection of their axes; returns the joined pairs.

    For every two segments whose directions differ by at least ``tol.min_bend``, the closest
    points of the two axes are computed; when they are within ``2 r`` of each other and within
    ``tol.join`` of an end of each segment, both ends move to their midpoint, the shared vertex.
    """
    joined: list[tuple[int, int]] = []
    for i in range(len(axes)):
        for j in range(i + 1, len(axes)):
            a, b = axes[i], axes[j]
            if abs(float(a.direction @ b.direction)) > math.cos(tol.min_bend):
                continue
            ea, eb = a.endpoints, b.endpoints
            cp = _closest_points(ea[0], ea[1] - ea[0], eb[0], eb[1] - eb[0])
            if cp is None:
                continue
            x = 0.5 * (cp[0] + cp[1])
            if np.linalg.norm(cp[0] - cp[1]) > 2 * tol.radius + 2 * tol.footprint:
                continue
            ka = int(np.argmin(np.linalg.norm(ea - x, axis=1)))
            kb = int(np.argmin(np.linalg.norm(eb - x, axis=1)))
            if np.linalg.norm(ea[ka] - x) > tol.join or np.linalg.norm(eb[kb] - x) > tol.join:
                continue
            for ax, k in ((a, ka), (b, kb)):
                sx = float((x - ax.o) @ ax.es)
                other = ax.s1 if k == 0 else ax.s0
                if (k == 0 and sx >= other) or (k == 1 and sx <= other):
                    break
                if k == 0:
                    ax.s0 = sx
                else:
                    ax.s1 = sx
                ax.meta[f"vertex{k}"] = x  # both segments report the same vertex
                cl = list(ax.clipped)
                cl[k] = False
                ax.clipped = (cl[0], cl[1])
            joined.append((i, j))
    return joined
