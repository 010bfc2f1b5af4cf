"""Ground plane, depth noise and mission scale: the physics the detection thresholds come from.

- Depth noise: structured-light and stereo RGB-D sensors have an axial noise that grows with
  the square of the range (Khoshelham & Elberink 2012 measured ~1.5 mm at 1 m for the Kinect,
  ~4 cm at 5 m), plus the quantisation step of the raw depth unit. :class:`DepthNoise` gives
  the standard deviation in metres at each range; the foreground margin is a multiple of it,
  so the same code works at 1 m above a test rig and at 30 m above a real right-of-way.
- Mission scale: the test rig is a 1:50 model (``mission.json`` ``"scale": "test-rig 1:50"``).
  Physical sizes in the settings (smallest person, ground roughness) are given at full scale
  and multiplied by :func:`mission_scale`.
- Ground plane ``[A, B, C, D]`` in the depth camera frame, (A, B, C) unit, D > 0: the height
  of a point above the ground is ``A x + B y + C z + D`` (positive towards the camera).
- Real ground is not a plane (the thesis removes the RANSAC plane's inliers and calls the rest
  objects, which turns every mound into an "object"). :func:`local_ground` estimates the
  ground's height above the plane with a morphological opening whose window is wider than the
  widest third-party vehicle: anything narrower than the window (vehicles, people, the pipe)
  is removed from the estimate, while undulations broader than it (terrain) are kept.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import cv2
import numpy as np

from onboard.mission import Mission

__all__ = [
    "DepthNoise",
    "measured_noise_k",
    "fit_plane",
    "local_ground",
    "mission_scale",
    "plane_basis",
]

_RATIO = re.compile(r"(\d+(?:\.\d+)?)\s*:\s*(\d+(?:\.\d+)?)")


def mission_scale(mission: Mission) -> float:
    """Model-to-full-size length ratio of a mission (1:50 -> 0.02; full scale -> 1.0).

    Reads a numeric ``scale_factor`` extra field when present, else the ``scale`` string
    (``"test-rig 1:50"``, ``"1:1"``, ``"full"``); anything unparsable is full scale.
    """
    extra = getattr(mission, "model_extra", None) or {}
    factor = extra.get("scale_factor")
    if isinstance(factor, int | float) and factor > 0:
        return float(factor)
    m = _RATIO.search(str(getattr(mission, "scale", "") or ""))
    if m:
        a, b = float(m.group(1)), float(m.group(2))
        if a > 0 and b > 0:
            return a / b
    return 1.0


@dataclass(frozen=True)
class DepthNoise:
    """Axial depth noise ``sigma(z) = sqrt((k z^2)^2 + (q / sqrt(12))^2)``, metres.

    ``k`` (1/m) is the range-squared coefficient, ``q`` the quantisation step (metres per raw
    unit). The default ``k`` is the Kinect v1 / Xtion figure; time-of-flight sensors are
    better, so this errs on the side of a larger margin.
    """

    k: float = 1.5e-3
    q: float = 1e-3

    @classmethod
    def for_depth_scale(cls, depth_scale: float, k: float = 1.5e-3) -> DepthNoise:
        return cls(k=k, q=1.0 / float(depth_scale))

    def sigma(self, z: np.ndarray | float) -> np.ndarray:
        z = np.asarray(z, dtype=np.float32)
        return np.sqrt((np.float32(self.k) * z * z) ** 2 + np.float32(self.q * self.q / 12.0)).astype(np.float32)


def measured_noise_k(height: np.ndarray, z: np.ndarray, valid: np.ndarray, stride: int = 8) -> float:
    """This frame's range-squared depth noise coefficient ``k`` (1/m), measured: the robust spread
    of the height above the local ground, ``1.4826 * MAD(h / z^2)`` over a ``stride`` grid of the
    valid pixels (metres, ``(H, W)``). Ground pixels are the majority of a downward view, so the
    median absolute deviation (50 % breakdown) measures the sensor's axial noise, its quantisation
    and the ground's own texture (grass, gravel) together, whatever the sensor and its depth unit;
    objects, which are a minority, barely move it, and a second pass without the pixels beyond
    4 sigma of the first removes their bias (+17 % with 12 % of the view an object). 0 when fewer
    than 100 pixels have depth."""
    v = valid[::stride, ::stride]
    zz = z[::stride, ::stride][v]
    if zz.size < 100:
        return 0.0
    r = height[::stride, ::stride][v] / (zz * zz)
    k = 0.0
    for _ in range(2):  # the second pass without the objects the first one saw (beyond 4 sigma)
        med = np.partition(r, r.size // 2)[r.size // 2]
        dev = np.abs(r - med)
        k = float(1.4826 * np.partition(dev, dev.size // 2)[dev.size // 2])
        inliers = r[dev <= 4.0 * k]
        if inliers.size < 100 or inliers.size == r.size:
            break
        r = inliers
    return k


def plane_basis(normal: np.ndarray) -> np.ndarray:
    """Rows ``e1, e2, n``: an orthonormal basis with ``e1, e2`` in the plane, float64 (3, 3).

    ``e1`` is the camera x axis projected onto the plane (so footprints keep the image's
    orientation), falling back to y when x is nearly normal to the plane.
    """
    n = np.asarray(normal, dtype=np.float64)
    n = n / np.linalg.norm(n)
    ref = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = ref - (ref @ n) * n
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(n, e1)
    return np.stack([e1, e2, n])


def fit_plane(points: np.ndarray, threshold: float, iterations: int = 64,
              rng: np.random.Generator | None = None) -> np.ndarray | None:
    """RANSAC plane ``[A, B, C, D]`` (unit normal, D > 0) through ``(N, 3)`` points, or None.

    Used only when the aircraft sent no plane. The largest plane is taken as the ground
    (true from a downward-looking camera, where the ground fills most of the view); the
    inliers are refined by least squares.
    """
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if p.shape[0] < 50:
        return None
    rng = rng or np.random.default_rng(0)
    if p.shape[0] > 4000:
        p = p[rng.choice(p.shape[0], 4000, replace=False)]
    best, best_count = None, 0
    idx = rng.integers(0, p.shape[0], size=(iterations, 3))
    for i, j, k in idx:
        n = np.cross(p[j] - p[i], p[k] - p[i])
        norm = np.linalg.norm(n)
        if norm < 1e-12:
            continue
        n /= norm
        d = -n @ p[i]
        count = int(np.count_nonzero(np.abs(p @ n + d) < threshold))
        if count > best_count:
            best, best_count = (n, d), count
    if best is None or best_count < 0.3 * p.shape[0]:
        return None
    n, d = best
    inl = p[np.abs(p @ n + d) < threshold]
    c = inl.mean(axis=0)
    _, _, vt = np.linalg.svd(inl - c, full_matrices=False)
    n = vt[2]
    d = -n @ c
    if d < 0:
        n, d = -n, -d
    return np.array([n[0], n[1], n[2], d])


def local_ground(height: np.ndarray, valid: np.ndarray, window_px: float, block: int = 8) -> np.ndarray:
    """Ground height above the plane at every pixel ``(H, W)`` float32, metres.

    ``height``: height of each pixel's point above the plane; ``valid``: pixels with depth;
    ``window_px``: opening window in full-resolution pixels (the physical window divided by
    the ground sampling distance). Computed on a ``block``-times coarser image of block means
    (the ground is smooth; a mean of 64 pixels has 1/8 of the depth noise, so the opening's
    minimum is not biased low by noise) and upsampled bilinearly. Pixels without depth are
    ignored; where a whole neighbourhood has no depth the plane (0) is used.
    """
    big = np.float32(1e6)
    h, w = height.shape
    hb, wb = max(1, h // block), max(1, w // block)
    v = valid.astype(np.float32)
    hv = np.multiply(height, v, dtype=np.float32)  # 0 where there is no depth
    sums = cv2.resize(hv, (wb, hb), interpolation=cv2.INTER_AREA)
    counts = cv2.resize(v, (wb, hb), interpolation=cv2.INTER_AREA)
    pooled = np.where(counts >= 0.25, sums / np.maximum(counts, 1e-6), big).astype(np.float32)
    k = max(3, int(round(window_px / block)) | 1)
    kernel = cv2.getStructuringElement(cv2.MORPH_RECT, (k, k))
    eroded = cv2.erode(pooled, kernel, borderType=cv2.BORDER_CONSTANT, borderValue=float(big))
    eroded[eroded >= big * 0.5] = 0.0
    opened = cv2.dilate(eroded, kernel, borderType=cv2.BORDER_REPLICATE)
    return cv2.resize(opened, (w, h), interpolation=cv2.INTER_LINEAR)
