"""Orientation-canonical crops of an object's RGB region (shared by training and run time).

Haar cascades are not rotation invariant, and a vehicle seen from straight above can have any
heading. The thesis trained on hand-cropped upright samples; here every object region is
*canonicalised* before it is classified, and the cascades are trained on crops made by the
same code:

1. the object's silhouette in the region: the depth blob's mask when the caller has it
   (``mask``), otherwise the best-contrast box of :func:`axes_from_image` (the detector pads
   the region with ground around the depth blob's box);
2. its principal axis from the mask's second moments (:func:`object_axes`), and its extent
   along and across that axis;
3. a similarity warp that puts the major axis horizontal and maps the object's extent (plus a
   ``margin`` of context, stretched to the window's aspect) onto the cascade window
   (:func:`canonical_crop`). The axis is only known modulo 180 degrees, so at run time both
   directions are tried; training crops take the direction closest to the object's true
   forward axis (the simulator knows it), so a cascade learns one orientation.

Down-scaling is done with ``INTER_AREA`` before the (rotation-only) warp, so small windows
of large objects are not aliased; pixels outside the region are replicated from its border,
as at run time.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import cv2
import numpy as np

from gcs.classify.stats import percentiles

__all__ = [
    "Axes",
    "CropSpec",
    "search_images",
    "axes_from_image",
    "canonical_crop",
    "detector_pad",
    "inner_box",
    "mask_axes",
    "object_axes",
    "to_gray",
]


@dataclass(frozen=True)
class CropSpec:
    """How a class's canonical crops are made.

    ``width x height``: cascade window, pixels; ``margin``: context added on each side of the
    object's extent, as a fraction of the extent; ``slack``: the run-time search image is the
    window times ``slack`` (so windows of scale 1 .. ``slack`` are scanned), with the object
    box mapped to ``box_scale`` times the window.
    """

    width: int
    height: int
    margin: float = 0.12
    slack: float = 1.35
    box_scale: float = 1.12

    @property
    def aspect(self) -> float:
        return self.width / self.height


@dataclass(frozen=True)
class Axes:
    """Object centre (x, y) in region pixels, major-axis angle (radians, image x towards y),
    and extent along (``length``) and across (``width``) the axis, pixels."""

    cx: float
    cy: float
    angle: float
    length: float
    width: float


def to_gray(img: np.ndarray) -> np.ndarray:
    """8-bit grey from BGR (OpenCV weights) or grey input."""
    if img.ndim == 2:
        return img if img.dtype == np.uint8 else np.clip(img, 0, 255).astype(np.uint8)
    return cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)


def object_axes(mask: np.ndarray) -> Axes:
    """Principal axis and extents of a boolean mask (pixels of the object).

    Raises ValueError for an empty mask. A round blob gets an arbitrary but deterministic axis.
    """
    ys, xs = np.nonzero(mask)
    return _axes_of_pixels(xs, ys)


def _axes_of_pixels(xs: np.ndarray, ys: np.ndarray) -> Axes:
    """:func:`object_axes` of the pixels at columns ``xs``, rows ``ys``."""
    if len(xs) == 0:
        raise ValueError("empty object mask")
    x = xs.astype(np.float64) + 0.5
    y = ys.astype(np.float64) + 0.5
    cx, cy = float(x.mean()), float(y.mean())
    dx, dy = x - cx, y - cy
    sxx, syy, sxy = float((dx * dx).mean()), float((dy * dy).mean()), float((dx * dy).mean())
    angle = 0.5 * math.atan2(2.0 * sxy, sxx - syy)
    c, s = math.cos(angle), math.sin(angle)
    u = dx * c + dy * s
    v = -dx * s + dy * c
    if len(u) >= 20:
        # robust extents; a strided subsample keeps large masks cheap
        step = max(1, len(u) // 4000)
        (u0, v0), (u1, v1) = percentiles(np.stack([u[::step], v[::step]], axis=1), (1.0, 99.0))
    else:
        u0, u1, v0, v1 = u.min(), u.max(), v.min(), v.max()
    # a pixel is 1 wide: extents of pixel centres + 1
    length, width = float(u1 - u0) + 1.0, float(v1 - v0) + 1.0
    # re-centre on the extent's middle (the centroid of an excavator sits off its box)
    mu, mv = (u0 + u1) / 2.0, (v0 + v1) / 2.0
    cx, cy = cx + mu * c - mv * s, cy + mu * s + mv * c
    return Axes(cx, cy, angle, max(length, 1.0), max(width, 1.0))


def mask_axes(mask: np.ndarray) -> Axes:
    """:func:`object_axes` of a depth-blob mask in a detector region, extents corrected for growth.

    A mask made from projected depth points and dilated over their spacing is a pixel or two
    larger than the object, which shrinks the object in the canonical crop (a 2-pixel growth
    is +50 % on a 8-pixel person). The region's padding tells the object's box
    (:func:`inner_box`, from the points' 0.5-99.5 % extent); the mask's own box exceeds it by
    about twice the growth (minus ~1 pixel for an exact silhouette), and the length and width
    are reduced by that much (at most 4 pixels a side).
    """
    ys, xs = np.nonzero(mask)
    axes = _axes_of_pixels(xs, ys)
    _, _, bw, bh = inner_box(mask.shape)
    excess = ((int(xs.max() - xs.min()) + 1 - bw) + (int(ys.max() - ys.min()) + 1 - bh)) / 4.0
    g = min(max(excess - 0.5, 0.0), 4.0)
    if g == 0.0:
        return axes
    return Axes(axes.cx, axes.cy, axes.angle, max(1.0, axes.length - 2 * g), max(1.0, axes.width - 2 * g))


def detector_pad(size: int) -> int:
    """The padding ``gcs.detect`` adds on each side of an object's RGB box of ``size`` pixels."""
    return max(2, size // 8)


@functools.lru_cache(maxsize=4096)
def _inner_extent(n: int) -> tuple[int, int]:
    """(offset, size) of the box inside a region side of ``n`` pixels (see :func:`inner_box`)."""
    best = max(1, n - 4)
    for b in range(max(1, n - 2 * (n // 8) - 6), n + 1):
        if b + 2 * detector_pad(b) <= n:
            best = b
    return (n - best) // 2, best


def inner_box(shape: tuple[int, ...]) -> tuple[int, int, int, int]:
    """The object's box ``(x, y, w, h)`` inside a region padded by :func:`detector_pad`.

    Inverts ``region = box + 2 * pad(box)`` per axis (the nearest box when the region was
    clipped by the image border).
    """
    (x, w), (y, h) = _inner_extent(int(shape[1])), _inner_extent(int(shape[0]))
    return x, y, w, h


def _colour_distance(bgr: np.ndarray, bg_mask: np.ndarray) -> np.ndarray:
    """Shadow-tolerant Lab distance of every pixel to the median colour of ``bg_mask``.

    Cast shadows are darker ground of about the same chroma, so a pixel darker than the
    ground counts 0.3 of its lightness difference, and chroma differences count 3x: on the
    training regions this cuts rectangle fits more than 15 degrees off from 5.8 % to 0.2 %
    (trucks) and 9.5 % to 2.1 % (excavators).
    """
    img = bgr if bgr.ndim == 3 else cv2.cvtColor(bgr, cv2.COLOR_GRAY2BGR)
    lab = cv2.cvtColor(img, cv2.COLOR_BGR2LAB).astype(np.float32)
    med = np.median(lab[bg_mask], axis=0)
    dl = lab[..., 0] - med[0]
    dl = np.where(dl < 0, 0.3 * dl, dl)
    return np.sqrt(dl * dl + 3.0 * ((lab[..., 1] - med[1]) ** 2 + (lab[..., 2] - med[2]) ** 2))


def axes_from_image(bgr: np.ndarray, *, step_deg: float = 5.0, max_side: int = 64) -> Axes:
    """Object axes in a detector region without a mask: fit a rotated rectangle to the box.

    The object's axis-aligned box is known (:func:`inner_box`). A rectangle of length ``L``,
    width ``w`` at angle ``t`` has the box ``L|cos t| + w|sin t|`` by ``L|sin t| + w|cos t|``,
    so every candidate angle determines ``L`` and ``w`` (within ~15 degrees of the diagonal,
    where it does not, a few aspect ratios are tried); the rectangle that best
    separates object-coloured from background-coloured pixels (Lab distance to the padding's
    median, mean inside minus mean outside) wins. Robust to objects whose colours only partly
    differ from the ground, where a thresholded mask breaks up. Regions larger than
    ``max_side`` are fitted on a shrunk copy (angles do not change; extents are scaled back).
    """
    h0, w0 = bgr.shape[:2]
    bx, by, bw, bh = inner_box(bgr.shape)
    cx, cy = bx + bw / 2.0, by + bh / 2.0
    f = min(1.0, max_side / max(h0, w0))
    img = bgr if f == 1.0 else cv2.resize(bgr, (max(1, round(w0 * f)), max(1, round(h0 * f))), interpolation=cv2.INTER_AREA)
    h, w = img.shape[:2]
    fx, fy = w / w0, h / h0
    bg = np.ones((h, w), bool)
    bg[int(by * fy) : int(math.ceil((by + bh) * fy)), int(bx * fx) : int(math.ceil((bx + bw) * fx))] = False
    if bg.sum() < 4:
        bg[:] = False
        bg[0, :] = bg[-1, :] = bg[:, 0] = bg[:, -1] = True
    d = _colour_distance(img, bg).ravel().astype(np.float64)
    cand_t, cand_l, cand_w = _box_rectangles(bw, bh, step_deg)
    if not cand_t:
        return Axes(cx, cy, 0.0 if bw >= bh else math.pi / 2, float(max(bw, bh)), float(min(bw, bh)))
    t, L, wd = np.asarray(cand_t), np.asarray(cand_l), np.asarray(cand_w)
    ys, xs = np.mgrid[0:h, 0:w]
    px = (xs.ravel() + 0.5) / fx - cx
    py = (ys.ravel() + 0.5) / fy - cy
    ct, st = np.cos(t)[:, None], np.sin(t)[:, None]
    u = px[None, :] * ct + py[None, :] * st
    v = -px[None, :] * st + py[None, :] * ct
    inside = (np.abs(u) <= L[:, None] / 2) & (np.abs(v) <= wd[:, None] / 2)
    n_in = inside.sum(axis=1)
    s_in = inside @ d
    n_all, total = d.size, float(d.sum())
    valid = (n_in > 0) & (n_in < n_all)
    score = np.where(valid, s_in / np.maximum(n_in, 1) - (total - s_in) / np.maximum(n_all - n_in, 1), -np.inf)
    k = int(np.argmax(score))
    return Axes(cx, cy, float(t[k]), float(L[k]), float(wd[k]))


def _box_rectangles(bw: float, bh: float, step_deg: float) -> tuple[list[float], list[float], list[float]]:
    """Candidate rectangles ``(angles rad, lengths, widths)`` (px) whose axis-aligned box is ``bw x bh``.

    Near 45 degrees the box does not fix length and width, so a few aspect ratios are tried there.
    """
    cand_t, cand_l, cand_w = [], [], []
    for t in np.radians(np.arange(0.0, 180.0, step_deg)):
        c, s = abs(math.cos(t)), abs(math.sin(t))
        det = c * c - s * s
        if abs(det) >= 0.25:
            L, wd = (bw * c - bh * s) / det, (bh * c - bw * s) / det
            if L >= 1.0 and wd >= 1.0 and wd * 0.999 <= L:
                cand_t.append(t)
                cand_l.append(L)
                cand_w.append(wd)
            continue
        for r in (0.2, 0.3, 0.42, 0.6, 0.8, 1.0):
            a1, a2 = c + r * s, s + r * c
            L = (bw * a1 + bh * a2) / (a1 * a1 + a2 * a2)
            if abs(L * a1 - bw) <= 1.5 + 0.06 * bw and abs(L * a2 - bh) <= 1.5 + 0.06 * bh and L * r >= 1.0:
                cand_t.append(t)
                cand_l.append(L)
                cand_w.append(L * r)
    return cand_t, cand_l, cand_w


def canonical_crop(
    gray: np.ndarray,
    axes: Axes,
    spec: CropSpec,
    *,
    out_size: tuple[int, int] | None = None,
    box_scale: float = 1.0,
    flip: bool = False,
    d_angle: float = 0.0,
    d_shift: tuple[float, float] = (0.0, 0.0),
) -> np.ndarray:
    """Warp the object into the canonical frame: major axis horizontal.

    The object's extent plus ``spec.margin`` per side, stretched to the window's aspect, is
    mapped to ``box_scale`` times the window, centred in an ``out_size`` image (default the
    window). ``flip`` turns it by 180 degrees; ``d_angle`` (radians), ``d_shift`` (fractions
    of the window) perturb the frame (training augmentation).
    """
    W, H = spec.width, spec.height
    ow, oh = out_size or (W, H)
    bl = axes.length * (1 + 2 * spec.margin)
    bw = axes.width * (1 + 2 * spec.margin)
    if bl / bw < spec.aspect:
        bl = bw * spec.aspect
    scale = box_scale * W / bl  # output pixels per source pixel
    src = gray
    cx, cy = axes.cx, axes.cy
    if scale < 0.9:
        # anti-aliased pre-shrink, then a rotation-only warp
        f = scale / 0.95
        sw, sh = max(1, round(src.shape[1] * f)), max(1, round(src.shape[0] * f))
        fx, fy = sw / src.shape[1], sh / src.shape[0]
        src = cv2.resize(src, (sw, sh), interpolation=cv2.INTER_AREA)
        cx, cy = cx * fx, cy * fy
        scale /= (fx + fy) / 2.0
    a = axes.angle + d_angle + (math.pi if flip else 0.0)
    c, s = math.cos(a), math.sin(a)
    # q = scale * Rot(-a) (p - centre) + out_centre + shift
    ox = ow / 2.0 + d_shift[0] * W
    oy = oh / 2.0 + d_shift[1] * H
    M = np.array(
        [
            [scale * c, scale * s, 0.0],
            [-scale * s, scale * c, 0.0],
        ]
    )
    # pixel centres: OpenCV maps integer coordinates to pixel centres
    M[0, 2] = ox - 0.5 - (M[0, 0] * (cx - 0.5) + M[0, 1] * (cy - 0.5))
    M[1, 2] = oy - 0.5 - (M[1, 0] * (cx - 0.5) + M[1, 1] * (cy - 0.5))
    return cv2.warpAffine(src, M, (ow, oh), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)


def search_images(gray: np.ndarray, axes: Axes, spec: CropSpec) -> list[np.ndarray]:
    """The run-time search images of a region for one class: the canonical crop with the
    object box at ``spec.box_scale`` x the window inside ``spec.slack`` x the window, and the
    same turned by 180 degrees (the centred warp's exact point reflection)."""
    size = (int(round(spec.width * spec.slack)), int(round(spec.height * spec.slack)))
    img = canonical_crop(gray, axes, spec, out_size=size, box_scale=spec.box_scale)
    return [img, np.ascontiguousarray(img[::-1, ::-1])]
