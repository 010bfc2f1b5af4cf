"""Object models: excavator, truck, car, person and clutter, built from primitives.

Every kind is modelled at full size (metres) in its own frame -- x forward, y right, z down,
the ground at z = 0 -- and is scaled by :attr:`SceneObject.scale` when placed (0.02 for the
1:50 test rig). The models are made to read as what they are from above in RGB, because the
ground station's Haar cascades are trained on these renders:

- excavator: two dark tracks, a yellow upper structure that swings, counterweight, engine
  hood with a grille, a cab whose roof stops short of the windscreen so the glass shows from
  above, and boom + arm + bucket reaching forward;
- truck: cab with a windscreen band and roof, chassis, a box body or an open tipper with a
  load, wheels that stand out at the sides;
- car: body, bonnet, glass cabin (windscreen, rear and side windows visible from above),
  roof, wheels, lights;
- person: legs, torso, shoulders, arms and a head with hair -- an ellipsoid cluster;
- clutter: buildings (flat roof with parapet or gable roof), trees (broadleaf canopy or
  conifer cone on a trunk), low walls with a coping, a hose lying flat on the ground (a thin
  cylinder polyline, bait for the pipe detector).

:func:`make_object` draws a random but fully explicit variant (``params``, colour), so a scene
written to JSON renders identically later.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from onboard.sim.primitives import (
    BOX,
    CONE,
    CYLINDER,
    ELLIPSOID,
    PATTERN_NONE,
    PATTERN_SPECKLE,
    PATTERN_STRIPES,
)
from onboard.sim.scene import ALL_KINDS, SceneObject

__all__ = ["DEFAULT_COLOURS", "Part", "build_parts", "make_object", "random_params"]


@dataclass
class Part:
    """One primitive of an object in the object frame (full size, metres); colour RGB 0-255."""

    kind: int
    c: np.ndarray
    R: np.ndarray
    size: np.ndarray
    colour: tuple[float, float, float]
    pattern: int = PATTERN_NONE
    pattern_scale: float = 0.2
    pattern_amp: float = 0.0
    name: str = ""


DEFAULT_COLOURS: dict[str, tuple[int, int, int]] = {
    "excavator": (235, 180, 20),
    "truck": (200, 30, 30),
    "car": (30, 70, 160),
    "person": (200, 60, 40),
    "building": (170, 150, 130),
    "tree": (60, 110, 45),
    "wall": (160, 155, 150),
    "hose": (40, 120, 60),
}

_GLASS = (38, 50, 66)
_TYRE = (28, 28, 30)
_STEEL = (110, 110, 115)


def _rot_z(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _frame_from_x(d: np.ndarray) -> np.ndarray:
    """Rotation whose x axis is ``d`` and whose y axis is horizontal."""
    x = d / np.linalg.norm(d)
    y = np.cross([0.0, 0.0, 1.0], x)
    if np.linalg.norm(y) < 1e-9:
        y = np.array([0.0, 1.0, 0.0])
    y /= np.linalg.norm(y)
    z = np.cross(x, y)
    return np.stack([x, y, z], axis=1)


def frame_from_z(d: np.ndarray) -> np.ndarray:
    """Rotation whose z axis is ``d``."""
    z = d / np.linalg.norm(d)
    a = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(a, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return np.stack([x, y, z], axis=1)


class _Builder:
    def __init__(self) -> None:
        self.parts: list[Part] = []

    def box(self, x, y, z0, z1, length, width, colour, yaw=0.0, name="", pattern=PATTERN_NONE, pscale=0.2, pamp=0.0):
        """Axis box from height ``z0`` to ``z1`` above ground (metres, up), centred at (x, y)."""
        c = np.array([x, y, -(z0 + z1) / 2.0])
        self.parts.append(
            Part(BOX, c, _rot_z(yaw), np.array([length / 2, width / 2, abs(z1 - z0) / 2]), colour, pattern, pscale, pamp, name)
        )

    def bar(self, p0, p1, width, thick, colour, name=""):
        """Box from point ``p0`` to ``p1`` (object frame, z down), ``width`` horizontal across."""
        p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
        d = p1 - p0
        self.parts.append(
            Part(BOX, (p0 + p1) / 2, _frame_from_x(d), np.array([np.linalg.norm(d) / 2, width / 2, thick / 2]), colour, name=name)
        )

    def cyl(self, p0, p1, radius, colour, name="", pattern=PATTERN_NONE, pscale=0.2, pamp=0.0):
        p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
        d = p1 - p0
        self.parts.append(
            Part(CYLINDER, (p0 + p1) / 2, frame_from_z(d), np.array([radius, radius, np.linalg.norm(d) / 2]), colour, pattern, pscale, pamp, name)
        )

    def ell(self, c, radii, colour, yaw=0.0, name="", pattern=PATTERN_NONE, pscale=0.2, pamp=0.0):
        self.parts.append(Part(ELLIPSOID, np.asarray(c, float), _rot_z(yaw), np.asarray(radii, float), colour, pattern, pscale, pamp, name))

    def cone(self, x, y, z0, height, radius, colour, name="", pattern=PATTERN_NONE, pscale=0.2, pamp=0.0):
        """Upright cone, base disc at height ``z0`` above ground, apex ``height`` above it."""
        c = np.array([x, y, -(z0 + height / 2.0)])
        self.parts.append(Part(CONE, c, np.eye(3), np.array([radius, radius, height]), colour, pattern, pscale, pamp, name))


def _shade(colour, f: float) -> tuple[float, float, float]:
    return tuple(float(np.clip(v * f, 0, 255)) for v in colour)  # type: ignore[return-value]


# ------------------------------------------------------------------ the kinds
def _excavator(p: dict[str, Any], col) -> list[Part]:
    b = _Builder()
    L = p["track_length"]
    gauge = p["gauge"]
    tw = 0.6
    for side in (-1, 1):
        b.box(0.0, side * gauge / 2, 0.0, 0.85, L, tw, _TYRE, name="track", pattern=PATTERN_STRIPES, pscale=0.22, pamp=0.45)
        b.box(0.0, side * gauge / 2, 0.85, 0.9, L * 0.8, tw * 0.5, _STEEL, name="track frame")
    b.box(0.0, 0.0, 0.5, 1.05, L * 0.55, gauge - tw, _shade(_TYRE, 1.6), name="undercarriage")
    b.cyl([0, 0, -1.05], [0, 0, -1.15], 1.0, _shade(_TYRE, 1.8), name="slew ring")
    swing = np.radians(p["swing_deg"])
    u = _Builder()
    bw = gauge + tw * 0.7
    u.box(-0.25, 0.0, 1.15, 2.15, 2.9, bw, col, name="upper body", pattern=PATTERN_SPECKLE, pscale=0.25, pamp=0.06)
    u.box(-1.75, 0.0, 1.15, 2.05, 0.55, bw, _shade(col, 0.72), name="counterweight")
    u.box(-1.0, 0.3, 2.15, 2.45, 1.3, bw * 0.5, _shade(col, 0.9), name="engine hood")
    for k in range(4):
        u.box(-1.35 + 0.22 * k, 0.3, 2.45, 2.47, 0.1, bw * 0.42, (40, 40, 40), name="grille")
    cy = -bw / 2 + 0.5
    u.box(0.55, cy, 2.15, 3.05, 1.0, 0.9, _GLASS, name="cab glass")
    u.box(0.4, cy, 3.05, 3.12, 0.72, 0.94, _shade(col, 0.95), name="cab roof")
    u.box(0.05, cy, 2.15, 3.05, 0.12, 0.92, _shade(col, 0.8), name="cab pillar")
    # boom + arm + bucket in the upper structure's vertical x-z plane, slightly right of centre
    by = 0.25
    root = np.array([0.9, by, -1.9])
    boom_a = np.radians(p["boom_deg"])
    tip = root + p["boom_length"] * np.array([np.cos(boom_a), 0.0, -np.sin(boom_a)])
    u.bar(root, tip, 0.55, 0.65, col, name="boom")
    arm_a = np.radians(p["arm_deg"])
    end = tip + p["arm_length"] * np.array([np.cos(arm_a), 0.0, np.sin(arm_a)])
    end[2] = min(end[2], -0.6)
    u.bar(tip, end, 0.4, 0.45, _shade(col, 0.95), name="arm")
    u.cyl(root + [0.5, 0, -0.5], tip + [-0.6, 0, 0.2], 0.09, _STEEL, name="boom ram")
    u.box(end[0] + 0.35, by, max(0.0, -end[2] - 0.55), -end[2] + 0.25, 0.9, 1.1, _shade(_STEEL, 0.8), name="bucket")
    for k in range(4):
        u.box(end[0] + 0.85, by - 0.42 + 0.28 * k, max(0.0, -end[2] - 0.55), max(0.05, -end[2] - 0.35), 0.15, 0.1, (70, 70, 70), name="tooth")
    R = _rot_z(swing)
    for part in u.parts:
        part.c = R @ part.c
        part.R = R @ part.R
    return b.parts + u.parts


def _truck(p: dict[str, Any], col) -> list[Part]:
    b = _Builder()
    W = 2.5
    cab_l = 2.3
    body_l = p["body_length"]
    x_cab = body_l / 2 + 0.15 + cab_l / 2
    b.box(0.6, 0.0, 0.55, 1.1, body_l + cab_l + 0.4, 1.1, (45, 45, 48), name="chassis")
    b.box(x_cab, 0.0, 0.7, 2.35, cab_l, W, col, name="cab", pattern=PATTERN_SPECKLE, pscale=0.3, pamp=0.04)
    b.box(x_cab + 0.15, 0.0, 2.35, 3.05, cab_l - 0.3, W - 0.1, _GLASS, name="cab glass")
    b.box(x_cab - 0.25, 0.0, 3.05, 3.13, cab_l - 0.8, W - 0.05, _shade(col, 1.08), name="cab roof")
    b.box(x_cab + cab_l / 2 + 0.04, 0.0, 0.6, 1.0, 0.1, W, (60, 60, 60), name="bumper")
    body_col = tuple(p["body_colour"])
    if p["tipper"]:
        b.box(0.0, 0.0, 1.1, 1.25, body_l, W, _shade(body_col, 0.8), name="tipper floor")
        for side in (-1, 1):
            b.box(0.0, side * (W / 2 - 0.05), 1.25, 2.45, body_l, 0.1, body_col, name="tipper side")
        for end in (-1, 1):
            b.box(end * (body_l / 2 - 0.05), 0.0, 1.25, 2.45, 0.1, W, body_col, name="tipper end")
        b.ell([0.0, 0.0, -1.9], [body_l / 2 - 0.3, W / 2 - 0.25, 0.55], (120, 95, 70), name="load", pattern=PATTERN_SPECKLE, pscale=0.12, pamp=0.3)
    else:
        b.box(0.0, 0.0, 1.1, 3.6, body_l, W, body_col, name="box body", pattern=PATTERN_SPECKLE, pscale=0.4, pamp=0.03)
        for k in range(1, int(body_l / 1.2)):
            b.box(-body_l / 2 + 1.2 * k, 0.0, 3.6, 3.63, 0.06, W, _shade(body_col, 0.85), name="roof rib")
    axles = [x_cab - 0.1, -body_l / 2 + 1.0, -body_l / 2 + 2.4]
    for ax in axles:
        for side in (-1, 1):
            y = side * (W / 2 - 0.05)
            b.cyl([ax, y - 0.2, -0.52], [ax, y + 0.2, -0.52], 0.52, _TYRE, name="wheel")
    return b.parts


def _car(p: dict[str, Any], col) -> list[Part]:
    b = _Builder()
    L, W = p["length"], p["width"]
    b.box(0.0, 0.0, 0.3, 0.8, L, W, col, name="body", pattern=PATTERN_SPECKLE, pscale=0.3, pamp=0.03)
    b.box(L * 0.33, 0.0, 0.8, 0.88, L * 0.3, W * 0.92, _shade(col, 1.05), name="bonnet")
    b.box(-L * 0.43, 0.0, 0.8, 0.9, L * 0.14, W * 0.92, _shade(col, 1.0), name="boot")
    cab_l = L * p["cabin"]
    b.box(-L * 0.07, 0.0, 0.8, 1.35, cab_l, W * 0.88, _GLASS, name="cabin glass")
    b.box(-L * 0.11, 0.0, 1.35, 1.42, cab_l * 0.62, W * 0.82, _shade(col, 1.1), name="roof")
    for side in (-1, 1):
        b.box(L * 0.46, side * W * 0.36, 0.55, 0.72, 0.1, W * 0.2, (235, 235, 200), name="headlight")
        b.box(-L * 0.5, side * W * 0.38, 0.6, 0.75, 0.06, W * 0.18, (170, 20, 20), name="tail light")
        for ax in (L * 0.32, -L * 0.32):
            y = side * (W / 2 - 0.04)
            b.cyl([ax, y - 0.11, -0.32], [ax, y + 0.11, -0.32], 0.32, _TYRE, name="wheel")
    return b.parts


def _person(p: dict[str, Any], col) -> list[Part]:
    b = _Builder()
    h = p["height"]
    s = h / 1.75
    trousers = tuple(p["trousers"])
    for side in (-1, 1):
        b.cyl([0.0, side * 0.1 * s, 0.0], [0.0, side * 0.1 * s, -0.85 * s], 0.075 * s, trousers, name="leg")
    b.ell([0.0, 0.0, -1.15 * s], [0.13 * s, 0.19 * s, 0.33 * s], col, name="torso")
    b.ell([0.0, 0.0, -1.42 * s], [0.16 * s, 0.26 * s, 0.1 * s], _shade(col, 1.05), name="shoulders")
    arm_a = np.radians(p["arm_deg"])
    for side in (-1, 1):
        a = arm_a * side
        b.ell([0.1 * s * np.sin(a), side * 0.29 * s, -1.15 * s], [0.07 * s, 0.065 * s, 0.3 * s], _shade(col, 0.9), name="arm")
    skin = tuple(p["skin"])
    b.ell([0.0, 0.0, -1.62 * s], [0.1 * s, 0.085 * s, 0.115 * s], skin, name="head")
    b.ell([-0.015 * s, 0.0, -1.68 * s], [0.095 * s, 0.088 * s, 0.07 * s], tuple(p["hair"]), name="hair")
    if p["hard_hat"]:
        b.ell([0.0, 0.0, -1.72 * s], [0.12 * s, 0.11 * s, 0.055 * s], tuple(p.get("hat_colour", (245, 220, 30))), name="hard hat")
    return b.parts


def _building(p: dict[str, Any], col) -> list[Part]:
    b = _Builder()
    L, W, H = p["length"], p["width"], p["height"]
    b.box(0.0, 0.0, 0.0, H, L, W, col, name="walls", pattern=PATTERN_SPECKLE, pscale=0.5, pamp=0.05)
    roof_col = tuple(p["roof_colour"])
    if p["roof"] == "gable":
        rise = p["roof_rise"]
        half = W / 2 + 0.3
        slope = np.hypot(half, rise)
        ang = np.arctan2(rise, half)
        for side in (-1, 1):
            c = np.array([0.0, side * half / 2, -(H + rise / 2)])
            R = np.array([[1.0, 0.0, 0.0], [0.0, np.cos(ang), -side * np.sin(ang)], [0.0, side * np.sin(ang), np.cos(ang)]])
            b.parts.append(Part(BOX, c, R, np.array([L / 2 + 0.3, slope / 2, 0.08]), roof_col, PATTERN_STRIPES, 0.35, 0.12, "roof"))
        b.box(0.0, 0.0, H + rise - 0.05, H + rise + 0.1, L + 0.6, 0.3, _shade(roof_col, 0.7), name="ridge")
    else:
        b.box(0.0, 0.0, H, H + 0.05, L, W, roof_col, name="roof", pattern=PATTERN_SPECKLE, pscale=0.3, pamp=0.15)
        for side in (-1, 1):
            b.box(0.0, side * (W / 2 - 0.15), H, H + 0.5, L, 0.3, _shade(col, 0.9), name="parapet")
            b.box(side * (L / 2 - 0.15), 0.0, H, H + 0.5, 0.3, W, _shade(col, 0.9), name="parapet")
        b.box(L * 0.2, -W * 0.15, H, H + 1.0, 1.6, 1.2, (150, 150, 155), name="roof unit")
    return b.parts


def _tree(p: dict[str, Any], col) -> list[Part]:
    b = _Builder()
    H = p["height"]
    b.cyl([0, 0, 0], [0, 0, -H * 0.45], 0.03 * H + 0.1, (90, 65, 40), name="trunk")
    if p["conifer"]:
        r = p["crown"]
        b.cone(0, 0, H * 0.2, H * 0.5, r, col, name="crown", pattern=PATTERN_SPECKLE, pscale=0.25, pamp=0.35)
        b.cone(0, 0, H * 0.45, H * 0.55, r * 0.75, _shade(col, 1.1), name="crown", pattern=PATTERN_SPECKLE, pscale=0.25, pamp=0.35)
    else:
        r = p["crown"]
        b.ell([0, 0, -H * 0.62], [r, r, H * 0.32], col, name="crown", pattern=PATTERN_SPECKLE, pscale=0.3, pamp=0.4)
        rng = np.random.default_rng(int(p.get("lobes_seed", 0)))
        for _ in range(3):
            a = rng.uniform(0, 2 * np.pi)
            d = rng.uniform(0.35, 0.6) * r
            b.ell([d * np.cos(a), d * np.sin(a), -H * rng.uniform(0.6, 0.78)], [r * 0.6] * 2 + [H * 0.22],
                  _shade(col, rng.uniform(0.85, 1.2)), name="crown", pattern=PATTERN_SPECKLE, pscale=0.3, pamp=0.4)
    return b.parts


def _wall(p: dict[str, Any], col) -> list[Part]:
    b = _Builder()
    L, T, H = p["length"], p["thickness"], p["height"]
    b.box(0.0, 0.0, 0.0, H, L, T, col, name="wall", pattern=PATTERN_STRIPES, pscale=0.45, pamp=0.08)
    b.box(0.0, 0.0, H, H + 0.08, L + 0.06, T + 0.08, _shade(col, 1.15), name="coping")
    return b.parts


def _hose(p: dict[str, Any], col, points) -> list[Part]:
    """Hose: polyline in the object frame on the ground (heights are re-seated on the terrain)."""
    b = _Builder()
    r = p["diameter"] / 2.0
    pts = [np.array([x, y, -r]) for x, y in (points or [(-5.0, 0.0), (0.0, 1.0), (5.0, 0.0)])]
    for a, c in zip(pts[:-1], pts[1:], strict=False):
        b.cyl(a, c, r, col, name="hose", pattern=PATTERN_STRIPES, pscale=0.9, pamp=0.08)
    for a in pts[1:-1]:
        b.ell(a, [r, r, r], col, name="hose")
    return b.parts


_BUILDERS: dict[str, Callable[..., list[Part]]] = {
    "excavator": _excavator,
    "truck": _truck,
    "car": _car,
    "person": _person,
    "building": _building,
    "tree": _tree,
    "wall": _wall,
}

_DEFAULTS: dict[str, dict[str, Any]] = {
    "excavator": {"track_length": 4.2, "gauge": 2.3, "swing_deg": 0.0, "boom_deg": 28.0, "arm_deg": 65.0,
                  "boom_length": 5.2, "arm_length": 2.9},
    "truck": {"body_length": 6.5, "tipper": False, "body_colour": (225, 225, 220)},
    "car": {"length": 4.4, "width": 1.8, "cabin": 0.5},
    "person": {"height": 1.75, "arm_deg": 0.0, "trousers": (40, 45, 70), "skin": (205, 160, 130),
               "hair": (50, 35, 25), "hard_hat": False},
    "building": {"length": 10.0, "width": 7.0, "height": 5.0, "roof": "flat", "roof_rise": 2.0,
                 "roof_colour": (120, 60, 50)},
    "tree": {"height": 8.0, "crown": 2.8, "conifer": False, "lobes_seed": 0},
    "wall": {"length": 6.0, "thickness": 0.3, "height": 1.0},
    "hose": {"diameter": 0.5},
}


def random_params(kind: str, rng: np.random.Generator) -> dict[str, Any]:
    """A random but plausible shape variant of ``kind`` (full-size metres, degrees)."""
    def col(lo=30, hi=230) -> list[int]:
        return [int(v) for v in rng.integers(lo, hi, 3)]

    if kind == "excavator":
        return {"track_length": rng.uniform(3.6, 4.8), "gauge": rng.uniform(2.0, 2.6), "swing_deg": rng.uniform(-60, 60),
                "boom_deg": rng.uniform(15, 40), "arm_deg": rng.uniform(50, 85), "boom_length": rng.uniform(4.6, 5.8),
                "arm_length": rng.uniform(2.4, 3.2)}
    if kind == "truck":
        tipper = bool(rng.random() < 0.4)
        body = [int(v) for v in (rng.choice([200, 225, 240]),) * 3] if rng.random() < 0.6 else col(60, 220)
        return {"body_length": rng.uniform(5.0, 8.0), "tipper": tipper, "body_colour": body}
    if kind == "car":
        return {"length": rng.uniform(3.9, 4.9), "width": rng.uniform(1.7, 1.9), "cabin": rng.uniform(0.45, 0.56)}
    if kind == "person":
        skin = [int(v) for v in rng.choice([(225, 185, 160), (200, 150, 120), (150, 100, 70), (100, 65, 45)])]
        hair = [int(v) for v in rng.choice([(30, 25, 20), (90, 60, 30), (180, 150, 90), (120, 120, 120)])]
        return {"height": rng.uniform(1.6, 1.9), "arm_deg": rng.uniform(-25, 25), "trousers": col(20, 120),
                "skin": skin, "hair": hair, "hard_hat": bool(rng.random() < 0.4)}
    if kind == "building":
        roof = "gable" if rng.random() < 0.5 else "flat"
        roof_col = [int(v) for v in rng.choice([(130, 60, 50), (90, 90, 95), (60, 60, 70), (150, 110, 80)])]
        return {"length": rng.uniform(8, 18), "width": rng.uniform(6, 11), "height": rng.uniform(3, 8), "roof": roof,
                "roof_rise": rng.uniform(1.2, 2.8), "roof_colour": roof_col}
    if kind == "tree":
        h = rng.uniform(5, 12)
        return {"height": h, "crown": h * rng.uniform(0.25, 0.4), "conifer": bool(rng.random() < 0.35),
                "lobes_seed": int(rng.integers(0, 1 << 30))}
    if kind == "wall":
        return {"length": rng.uniform(4, 10), "thickness": rng.uniform(0.2, 0.4), "height": rng.uniform(0.6, 1.5)}
    if kind == "hose":
        return {"diameter": rng.uniform(0.35, 0.6)}
    raise ValueError(f"unknown object kind {kind!r} (known: {', '.join(ALL_KINDS)})")


def _random_colour(kind: str, rng: np.random.Generator) -> tuple[int, int, int]:
    palettes = {
        "excavator": [(235, 180, 20), (240, 150, 20), (220, 200, 40), (200, 60, 30), (60, 90, 160)],
        "truck": [(200, 30, 30), (240, 240, 240), (30, 60, 150), (230, 160, 20), (40, 120, 60), (60, 60, 60)],
        "car": [(30, 70, 160), (200, 30, 30), (235, 235, 235), (25, 25, 28), (150, 150, 155), (40, 110, 60), (230, 190, 40)],
        "person": [(200, 60, 40), (240, 120, 20), (230, 230, 40), (40, 80, 170), (40, 140, 60), (230, 230, 230)],
        "building": [(170, 150, 130), (190, 185, 175), (150, 80, 60), (210, 200, 180)],
        "tree": [(60, 110, 45), (45, 95, 40), (80, 120, 50), (50, 85, 55)],
        "wall": [(160, 155, 150), (150, 85, 65), (185, 175, 160)],
        "hose": [(40, 120, 60), (30, 30, 32), (220, 110, 20), (200, 40, 40), (60, 90, 170)],
    }
    base = np.array(palettes[kind][int(rng.integers(len(palettes[kind])))], dtype=float)
    return tuple(int(v) for v in np.clip(base * rng.uniform(0.85, 1.12) + rng.normal(0, 6, 3), 0, 255))  # type: ignore[return-value]


def make_object(
    kind: str,
    x: float,
    y: float,
    yaw_deg: float | None = None,
    scale: float = 1.0,
    rng: np.random.Generator | int | None = None,
    colour: tuple[float, float, float] | None = None,
    scale_jitter: float = 0.0,
    **params: Any,
) -> SceneObject:
    """A random variant of ``kind`` placed at (x, y) north/east metres.

    ``yaw_deg`` None draws a uniform heading; ``colour`` None draws from the kind's palette;
    ``scale_jitter`` multiplies ``scale`` by ``U(1 - j, 1 + j)``; keyword ``params`` override
    the drawn shape parameters. ``rng`` is a Generator or a seed.
    """
    if kind not in ALL_KINDS:
        raise ValueError(f"unknown object kind {kind!r} (known: {', '.join(ALL_KINDS)})")
    gen = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
    drawn = random_params(kind, gen)
    drawn.update(params)
    points = drawn.pop("points", None)
    if kind == "hose" and points is None:
        n = 6
        length = float(gen.uniform(8, 16))
        xs = np.linspace(-length / 2, length / 2, n)
        ys = np.cumsum(gen.normal(0, 0.8, n))
        ys -= ys.mean()
        points = [(float(a), float(b)) for a, b in zip(xs, ys, strict=True)]
    yaw = float(gen.uniform(-180, 180)) if yaw_deg is None else float(yaw_deg)
    s = scale * (float(gen.uniform(1 - scale_jitter, 1 + scale_jitter)) if scale_jitter else 1.0)
    clean = {k: (v.item() if isinstance(v, np.generic) else v) for k, v in drawn.items()}
    return SceneObject(
        kind=kind, x=float(x), y=float(y), yaw_deg=yaw, scale=s,
        colour=colour if colour is not None else _random_colour(kind, gen),
        params=clean, points=points,
    )


def build_parts(obj: SceneObject) -> list[Part]:
    """The primitives of ``obj`` in its own frame, full size (scale not yet applied)."""
    params = dict(_DEFAULTS[obj.kind])
    params.update(obj.params)
    col = tuple(obj.colour) if obj.colour is not None else DEFAULT_COLOURS[obj.kind]
    if obj.kind == "hose":
        return _hose(params, col, obj.points)
    return _BUILDERS[obj.kind](params, col)
