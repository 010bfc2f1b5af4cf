"""Geometric primitives of the simulator and their vectorised ray intersections.

Every primitive has a local frame (``R`` local->world rotation, ``c`` world centre, metres)
and a shape in that frame:

- ``BOX``: half extents ``(a, b, c)`` along local x, y, z;
- ``CYLINDER``: radius ``size[0]`` around local z, half length ``size[2]``, capped;
- ``ELLIPSOID``: semi-axes ``size``;
- ``CONE``: base radius ``size[0]``, height ``size[2]`` along local z, apex at ``z = -h/2``
  (up when the local frame is the NED world frame), base disc at ``z = +h/2``.

The intersection routines take ray origins and directions already expressed in the local
frame as separate component arrays (broadcastable, e.g. a scalar origin and ``(h, w)``
direction planes) and return the ray parameter ``t`` of the first hit with ``t > eps``,
``inf`` where the ray misses. Directions need not be unit: with camera rays ``(x, y, 1)``
the parameter ``t`` is the depth ``z`` itself.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = [
    "BOX",
    "CONE",
    "CYLINDER",
    "ELLIPSOID",
    "KIND_NAMES",
    "PATTERN_NONE",
    "PATTERN_SPECKLE",
    "PATTERN_STRIPES",
    "Primitive",
    "intersect_local",
    "normal_local",
]

BOX, CYLINDER, ELLIPSOID, CONE = 0, 1, 2, 3
KIND_NAMES = {"box": BOX, "cylinder": CYLINDER, "ellipsoid": ELLIPSOID, "cone": CONE}
PATTERN_NONE, PATTERN_SPECKLE, PATTERN_STRIPES = 0, 1, 2

_EPS = 1e-6


@dataclass
class Primitive:
    """One solid in the world frame (NED, metres); ``colour`` is linear BGR in [0, 1].

    ``pattern`` modulates the albedo: speckle (hashed cells of ``pattern_scale`` metres) or
    stripes across local x with period ``pattern_scale``; ``pattern_amp`` is the relative
    depth of the modulation. ``entity`` is the index of the scene entity it belongs to.
    """

    kind: int
    c: np.ndarray
    R: np.ndarray
    size: np.ndarray
    colour: np.ndarray
    entity: int = -1
    pattern: int = PATTERN_NONE
    pattern_scale: float = 0.1
    pattern_amp: float = 0.0
    part: str = ""
    corners: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        self.c = np.asarray(self.c, dtype=np.float64).reshape(3)
        self.R = np.asarray(self.R, dtype=np.float64).reshape(3, 3)
        self.size = np.asarray(self.size, dtype=np.float64).reshape(3)
        self.colour = np.asarray(self.colour, dtype=np.float32).reshape(3)
        self.corners = self.world_corners()

    def half_extents(self) -> np.ndarray:
        """Half extents of the local bounding box, metres."""
        s = self.size
        if self.kind == CYLINDER or self.kind == CONE:
            return np.array([s[0], s[0], s[2] if self.kind == CYLINDER else s[2] / 2.0])
        return s.copy()

    def world_corners(self) -> np.ndarray:
        """``(8, 3)`` corners of the oriented bounding box in the world frame."""
        e = self.half_extents()
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=np.float64)
        return (signs * e) @ self.R.T + self.c


def _box(ox, oy, oz, dx, dy, dz, e):
    with np.errstate(divide="ignore", invalid="ignore"):
        ix, iy, iz = 1.0 / dx, 1.0 / dy, 1.0 / dz
        t1x, t2x = (-e[0] - ox) * ix, (e[0] - ox) * ix
        t1y, t2y = (-e[1] - oy) * iy, (e[1] - oy) * iy
        t1z, t2z = (-e[2] - oz) * iz, (e[2] - oz) * iz
    tn = np.maximum(np.maximum(np.minimum(t1x, t2x), np.minimum(t1y, t2y)), np.minimum(t1z, t2z))
    tf = np.minimum(np.minimum(np.maximum(t1x, t2x), np.maximum(t1y, t2y)), np.maximum(t1z, t2z))
    t = np.where(tn > _EPS, tn, tf)
    hit = (tn <= tf) & (tf > _EPS)
    return np.where(hit, t, np.inf)


def _quadratic_roots(a, b, c):
    """Both roots (small, large) of ``a t^2 + b t + c``; NaN where none."""
    with np.errstate(invalid="ignore", divide="ignore"):
        disc = b * b - 4.0 * a * c
        sq = np.sqrt(disc)
        inv = 0.5 / a
        r1 = (-b - sq) * inv
        r2 = (-b + sq) * inv
    return np.minimum(r1, r2), np.maximum(r1, r2)


def _cylinder(ox, oy, oz, dx, dy, dz, s):
    r, h = s[0], s[2]
    a = dx * dx + dy * dy
    b = 2.0 * (ox * dx + oy * dy)
    c = ox * ox + oy * oy - r * r
    t1, t2 = _quadratic_roots(a, b, c)
    best = np.full(np.broadcast(ox, dx).shape, np.inf)
    for t in (t2, t1):  # t1 last so that it wins when both are valid
        z = oz + t * dz
        ok = (t > _EPS) & (np.abs(z) <= h)
        best = np.where(ok & (t < best), t, best)
    with np.errstate(divide="ignore", invalid="ignore"):
        for zc in (-h, h):
            t = (zc - oz) / dz
            x = ox + t * dx
            y = oy + t * dy
            ok = (t > _EPS) & (x * x + y * y <= r * r)
            best = np.where(ok & (t < best), t, best)
    return best


def _ellipsoid(ox, oy, oz, dx, dy, dz, s):
    ax, ay, az = 1.0 / s[0], 1.0 / s[1], 1.0 / s[2]
    px, py, pz = ox * ax, oy * ay, oz * az
    qx, qy, qz = dx * ax, dy * ay, dz * az
    a = qx * qx + qy * qy + qz * qz
    b = 2.0 * (px * qx + py * qy + pz * qz)
    c = px * px + py * py + pz * pz - 1.0
    t1, t2 = _quadratic_roots(a, b, c)
    t = np.where(t1 > _EPS, t1, t2)
    return np.where(t > _EPS, t, np.inf)


def _cone(ox, oy, oz, dx, dy, dz, s):
    r, h = s[0], s[2]
    k2 = (r / h) ** 2
    wz = oz + h / 2.0  # distance along the axis from the apex
    a = dx * dx + dy * dy - k2 * dz * dz
    b = 2.0 * (ox * dx + oy * dy - k2 * wz * dz)
    c = ox * ox + oy * oy - k2 * wz * wz
    t1, t2 = _quadratic_roots(a, b, c)
    best = np.full(np.broadcast(ox, dx).shape, np.inf)
    for t in (t2, t1):
        w = wz + t * dz
        ok = (t > _EPS) & (w >= 0.0) & (w <= h)
        best = np.where(ok & (t < best), t, best)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (h / 2.0 - oz) / dz
        x = ox + t * dx
        y = oy + t * dy
        ok = (t > _EPS) & (x * x + y * y <= r * r)
    return np.where(ok & (t < best), t, best)


_FUNCS = {BOX: _box, CYLINDER: _cylinder, ELLIPSOID: _ellipsoid, CONE: _cone}


def intersect_local(kind: int, size: np.ndarray, ox, oy, oz, dx, dy, dz) -> np.ndarray:
    """First hit ``t > eps`` of rays ``o + t d`` (local frame) with a primitive; ``inf`` on a miss."""
    return _FUNCS[kind](ox, oy, oz, dx, dy, dz, size)


def normal_local(kind: int, size: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Outward unit normals ``(N, 3)`` at local surface points ``p`` ``(N, 3)``."""
    p = np.asarray(p, dtype=np.float64)
    s = size
    if kind == BOX:
        q = np.abs(p) / s
        axis = np.argmax(q, axis=1)
        n = np.zeros_like(p)
        n[np.arange(len(p)), axis] = np.sign(p[np.arange(len(p)), axis])
        return n
    if kind == CYLINDER:
        n = np.zeros_like(p)
        rr = np.hypot(p[:, 0], p[:, 1])
        side = np.abs(rr - s[0]) < np.abs(np.abs(p[:, 2]) - s[2])  # nearer the mantle than a cap
        n[side, 0] = p[side, 0] / np.maximum(rr[side], 1e-12)
        n[side, 1] = p[side, 1] / np.maximum(rr[side], 1e-12)
        n[~side, 2] = np.sign(p[~side, 2])
        return n
    if kind == ELLIPSOID:
        n = p / (s * s)
    else:
        h = s[2]
        k2 = (s[0] / h) ** 2
        w = p[:, 2] + h / 2.0
        n = np.stack([p[:, 0], p[:, 1], -k2 * w], axis=1)
        cap = w >= h - 1e-9 * max(1.0, h)
        n[cap] = (0.0, 0.0, 1.0)
    norm = np.linalg.norm(n, axis=1, keepdims=True)
    return n / np.maximum(norm, 1e-12)
