"""Triangle meshes for the second renderer: primitives, a mitred tube, a height field, and the
scene's objects (excavator, truck, car, person) built from them.

Every builder returns a :class:`Mesh` (float64 vertices, int triangles) in a **Z-up object
frame** (x forward, y left, z up, metres, base on z = 0); :meth:`Mesh.placed` puts it into the
NED world (x north, y east, z down). Vehicles and people are modelled at full scale and scaled
down (the test rig is 1:50). Winding is not relied on: the ray caster hits both faces and the
shading flips normals towards the viewer.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

__all__ = [
    "Mesh", "beam", "box", "car", "cylinder", "excavator", "heightfield", "merge", "person", "sphere", "truck",
    "tube",
]

_FLIP_UP = np.diag([1.0, -1.0, -1.0])  # Z-up object frame (x fwd, y left, z up) -> NED-aligned (x fwd, y right, z down)


@dataclass
class Mesh:
    """``vertices`` (N, 3) float64 metres and ``triangles`` (M, 3) vertex indices."""

    vertices: np.ndarray
    triangles: np.ndarray

    def transformed(self, R: np.ndarray, t: Sequence[float] = (0.0, 0.0, 0.0)) -> Mesh:
        """The mesh with every vertex ``p`` moved to ``R @ p + t``."""
        return Mesh(self.vertices @ np.asarray(R, dtype=np.float64).T + np.asarray(t, dtype=np.float64),
                    self.triangles.copy())

    def scaled(self, s: float) -> Mesh:
        return Mesh(self.vertices * s, self.triangles.copy())

    def placed(self, north: float, east: float, down: float, yaw: float) -> Mesh:
        """Z-up object frame -> NED world: base at (north, east, down), heading ``yaw`` radians
        (0 = object x towards north, positive towards east)."""
        c, s = math.cos(yaw), math.sin(yaw)
        Rz = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        return self.transformed(Rz @ _FLIP_UP, (north, east, down))


def merge(meshes: Sequence[Mesh]) -> Mesh:
    """One mesh holding all of ``meshes``."""
    verts, tris, base = [], [], 0
    for m in meshes:
        verts.append(m.vertices)
        tris.append(m.triangles + base)
        base += len(m.vertices)
    return Mesh(np.concatenate(verts), np.concatenate(tris))


def box(lo: Sequence[float], hi: Sequence[float]) -> Mesh:
    """Axis-aligned box between corners ``lo`` and ``hi``."""
    lo, hi = np.asarray(lo, dtype=np.float64), np.asarray(hi, dtype=np.float64)
    corners = np.array([[(hi if (i >> k) & 1 else lo)[k] for k in range(3)] for i in range(8)])
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    tris = [(a, b, c) for a, b, c, d in faces] + [(a, c, d) for a, b, c, d in faces]
    return Mesh(corners, np.array(tris))


def _frame(direction: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors orthogonal to ``direction`` and to each other."""
    d = direction / np.linalg.norm(direction)
    helper = np.array([0.0, 0.0, 1.0]) if abs(d[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    u = np.cross(helper, d)
    u /= np.linalg.norm(u)
    return u, np.cross(d, u)


def beam(p0: Sequence[float], p1: Sequence[float], width: float, height: float) -> Mesh:
    """A box from ``p0`` to ``p1`` with a ``width`` x ``height`` cross-section ("height" along the
    component of world z orthogonal to the axis)."""
    p0, p1 = np.asarray(p0, dtype=np.float64), np.asarray(p1, dtype=np.float64)
    d = p1 - p0
    length = float(np.linalg.norm(d))
    ex = d / length
    up = np.array([0.0, 0.0, 1.0]) - ex[2] * ex
    if np.linalg.norm(up) < 1e-6:
        up = np.array([1.0, 0.0, 0.0]) - ex[0] * ex
    ez = up / np.linalg.norm(up)
    ey = np.cross(ez, ex)
    local = box((0.0, -width / 2, -height / 2), (length, width / 2, height / 2))
    return local.transformed(np.stack([ex, ey, ez], axis=1), p0)


def cylinder(p0: Sequence[float], p1: Sequence[float], radius: float, sides: int = 16) -> Mesh:
    """Closed cylinder of ``radius`` from ``p0`` to ``p1``."""
    return tube(np.array([p0, p1], dtype=np.float64), radius, sides)


def tube(path: np.ndarray, radius: float, sides: int = 24, caps: bool = True) -> Mesh:
    """Tube of ``radius`` along a polyline ``path`` (N, 3) with **mitred** joints: the ring at an
    interior vertex lies in the plane bisecting the two legs, so the surface is exactly the
    union of straight cylinders and the centre line is exactly ``path`` (a bend of a rig pipe
    is an elbow fitting, not a long-radius curve). The ring frame is parallel-transported from
    leg to leg so the tube does not twist."""
    path = np.asarray(path, dtype=np.float64)
    legs = np.diff(path, axis=0)
    dirs = legs / np.linalg.norm(legs, axis=1, keepdims=True)
    angles = np.linspace(0.0, 2 * math.pi, sides, endpoint=False)
    u, v = _frame(dirs[0])
    rings = []
    for i, p in enumerate(path):
        d = dirs[min(i, len(dirs) - 1)]
        if 0 < i < len(dirs):  # transport the frame from the previous leg onto this one
            prev = dirs[i - 1]
            axis = np.cross(prev, d)
            s, c = np.linalg.norm(axis), float(prev @ d)
            if s > 1e-12:
                k = axis / s
                ang = math.atan2(s, c)
                u = u * math.cos(ang) + np.cross(k, u) * math.sin(ang) + k * (k @ u) * (1 - math.cos(ang))
                v = np.cross(d, u)
        mitre = d if i in (0, len(path) - 1) else dirs[i - 1] + d
        mitre = mitre / np.linalg.norm(mitre)
        w = radius * (np.cos(angles)[:, None] * u + np.sin(angles)[:, None] * v)
        rings.append(p + w - ((w @ mitre) / float(d @ mitre))[:, None] * d)
    verts = np.concatenate(rings)
    tris = []
    for i in range(len(path) - 1):
        a = i * sides + np.arange(sides)
        b = i * sides + (np.arange(sides) + 1) % sides
        tris += [np.stack([a, b, a + sides], axis=1), np.stack([b, b + sides, a + sides], axis=1)]
    if caps:
        n = len(verts)
        verts = np.concatenate([verts, path[[0, -1]]])
        ring = np.arange(sides)
        tris += [np.stack([np.full(sides, n), (ring + 1) % sides, ring], axis=1),
                 np.stack([np.full(sides, n + 1), (len(path) - 1) * sides + ring,
                           (len(path) - 1) * sides + (ring + 1) % sides], axis=1)]
    return Mesh(verts, np.concatenate(tris))


def sphere(center: Sequence[float], radius: float, n: int = 10) -> Mesh:
    """UV sphere with ``n`` latitude bands."""
    lat = np.linspace(0.0, math.pi, n + 1)
    lon = np.linspace(0.0, 2 * math.pi, 2 * n, endpoint=False)
    la, lo = np.meshgrid(lat, lon, indexing="ij")
    verts = np.stack([np.sin(la) * np.cos(lo), np.sin(la) * np.sin(lo), np.cos(la)], axis=-1).reshape(-1, 3)
    m = 2 * n
    idx = np.arange((n + 1) * m).reshape(n + 1, m)
    a, b = idx[:-1], np.roll(idx[:-1], -1, axis=1)
    c, d = idx[1:], np.roll(idx[1:], -1, axis=1)
    tris = np.concatenate([np.stack([a, c, b], -1).reshape(-1, 3), np.stack([b, c, d], -1).reshape(-1, 3)])
    return Mesh(verts * radius + np.asarray(center, dtype=np.float64), tris)


def heightfield(elevation: Callable[[np.ndarray, np.ndarray], np.ndarray], north: tuple[float, float],
                east: tuple[float, float], step: float) -> Mesh:
    """Ground surface in the NED world: grid vertices ``(x, y, -elevation(x, y))`` every ``step``
    metres over ``north`` x ``east`` (ranges, metres), two triangles per cell."""
    xs = np.arange(north[0], north[1] + step / 2, step)
    ys = np.arange(east[0], east[1] + step / 2, step)
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    verts = np.stack([X, Y, -elevation(X, Y)], axis=-1).reshape(-1, 3)
    idx = np.arange(X.size).reshape(X.shape)
    a, b, c, d = idx[:-1, :-1], idx[1:, :-1], idx[:-1, 1:], idx[1:, 1:]
    tris = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([b, d, c], -1).reshape(-1, 3)])
    return Mesh(verts, tris)


# ----------------------------------------------------------------- objects (full scale, Z-up, metres)
def excavator(swing_deg: float = 0.0, boom_reach: float = 1.0) -> Mesh:
    """Tracked excavator ~ 4.6 m long tracks, 3 m wide, 3 m cab roof; upper house swung by
    ``swing_deg`` with boom, arm and bucket reaching ``boom_reach`` x 7 m forward."""
    parts = [box((-2.3, 0.9, 0.0), (2.3, 1.5, 0.9)), box((-2.3, -1.5, 0.0), (2.3, -0.9, 0.9)),
             box((-1.6, -0.9, 0.3), (1.6, 0.9, 0.9))]
    reach = 7.0 * boom_reach
    upper = [box((-2.2, -1.25, 1.0), (1.0, 1.25, 2.1)), box((0.1, 0.25, 2.1), (1.1, 1.25, 3.0)),
             beam((0.9, -0.3, 1.8), (0.55 * reach, -0.3, 3.6), 0.5, 0.6),
             beam((0.55 * reach, -0.3, 3.6), (reach, -0.3, 1.3), 0.35, 0.45),
             box((reach - 0.4, -0.8, 0.4), (reach + 0.5, 0.2, 1.3))]
    a = math.radians(swing_deg)
    Rz = np.array([[math.cos(a), -math.sin(a), 0.0], [math.sin(a), math.cos(a), 0.0], [0.0, 0.0, 1.0]])
    return merge(parts + [m.transformed(Rz) for m in upper])


def _wheels(xs: Sequence[float], half_track: float, radius: float, width: float) -> list[Mesh]:
    out = []
    for x in xs:
        for side in (-1.0, 1.0):
            y0 = side * half_track
            out.append(cylinder((x, y0 - width / 2, radius), (x, y0 + width / 2, radius), radius, 12))
    return out


def truck() -> Mesh:
    """Two-axle-plus box truck: 8.4 m long, 2.5 m wide, 3.8 m high."""
    parts = [box((-4.0, -1.1, 0.5), (4.0, 1.1, 1.0)), box((2.6, -1.25, 0.9), (4.2, 1.25, 3.2)),
             box((-4.2, -1.25, 1.1), (2.4, 1.25, 3.8))]
    return merge(parts + _wheels((3.3, -1.8, -3.1), 1.05, 0.5, 0.35))


def car() -> Mesh:
    """Saloon car: 4.5 m long, 1.8 m wide, 1.45 m high."""
    parts = [box((-2.25, -0.9, 0.3), (2.25, 0.9, 0.95)), box((-1.3, -0.78, 0.95), (0.9, 0.78, 1.45))]
    return merge(parts + _wheels((1.4, -1.4), 0.8, 0.33, 0.22))


def person(arms_out: float = 0.0) -> Mesh:
    """Standing person, 1.72 m; ``arms_out`` (0..1) swings the arms forward."""
    parts = [box((-0.1, 0.03, 0.0), (0.1, 0.2, 0.85)), box((-0.1, -0.2, 0.0), (0.1, -0.03, 0.85)),
             box((-0.12, -0.22, 0.85), (0.12, 0.22, 1.45)), sphere((0.0, 0.0, 1.6), 0.12, 8)]
    for side in (-1.0, 1.0):
        y = side * 0.27
        hand = (0.55 * arms_out, y, 1.42 - 0.6 * (1.0 - arms_out))
        parts.append(beam((0.0, y, 1.42), hand, 0.1, 0.1))
    return merge(parts)
