"""A :class:`~onboard.sim.scene.Scene` compiled for rendering: primitives, ground field, texture.

:func:`compile_scene` turns the description into

- ``prims``: world-frame :class:`~onboard.sim.primitives.Primitive` s, long ones split so that
  each one's projected bounding rectangle stays small (the renderer's culling unit);
- ``entities``: ground (0), one per pipeline, one per scene object -- the values of the
  renderer's entity mask;
- the ground: analytic height (slope + Gaussian bumps) for placing things, a gridded copy
  ``(bump, d/dx, d/dy)`` sampled with ``cv2.remap`` by the ray-caster, and the RGB texture;
- per pipeline the straight centre-line runs (world endpoints) used by the labels; per object
  its world bounding-box centre and horizontal distance to the nearest pipeline centre line.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from typing import Any

import cv2
import numpy as np

from onboard.sim.objects import build_parts, frame_from_z
from onboard.sim.primitives import BOX, CYLINDER, ELLIPSOID, Primitive
from onboard.sim.scene import Pipeline, Scene, SceneObject
from onboard.sim.texture import ground_texture

__all__ = ["Entity", "GroundField", "PipeGeometry", "World", "compile_scene", "polygon_polyline_distance"]

log = logging.getLogger(__name__)

MAX_TEXTURE_TEXELS = 8_000_000


@dataclass
class Entity:
    """One thing the entity mask can show: ground, a pipeline or a scene object."""

    index: int
    kind: str
    label_id: int = -1
    object_index: int = -1
    third_party: bool = False
    center: np.ndarray = field(default_factory=lambda: np.zeros(3))
    hull: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    distance_to_pipeline: float = float("inf")
    prims: list[int] = field(default_factory=list)


@dataclass
class PipeGeometry:
    """Straight centre-line runs of one pipeline: ``runs`` ``(K, 2, 3)`` world endpoints, metres."""

    entity: int
    runs: np.ndarray
    radius: float


class GroundField:
    """Ground height ``h(x, y)`` (metres, up; NED ground z = -h) and its ray intersection."""

    def __init__(self, scene: Scene, bounds: tuple[float, float, float, float]):
        g = scene.ground
        self.sx, self.sy = g.slope_north, g.slope_east
        self.bumps = np.array([[b.x, b.y, b.sigma, b.amplitude] for b in g.bumps], dtype=np.float64).reshape(-1, 4)
        self.trenches = np.array([[t.x0, t.y0, t.x1, t.y1, t.sigma, t.amplitude] for t in g.trenches],
                                 dtype=np.float64).reshape(-1, 6)
        x0, x1, y0, y1 = bounds
        self.has_bumps = len(self.bumps) > 0 or len(self.trenches) > 0
        self._maps: dict[tuple[int, int, int], tuple[np.ndarray, np.ndarray]] = {}
        if self.has_bumps:
            fine = [float(self.bumps[:, 2].min()) / 16.0] if len(self.bumps) else []
            fine += [float(self.trenches[:, 4].min()) / 8.0] if len(self.trenches) else []
            res = max(min(fine), max(x1 - x0, y1 - y0) / 3000.0)
            self.res = res
            self.x0, self.y0 = x0 - 4 * res, y0 - 4 * res
            nx = int(np.ceil((x1 - x0) / res)) + 9
            ny = int(np.ceil((y1 - y0) / res)) + 9
            xs = self.x0 + np.arange(nx) * res
            ys = self.y0 + np.arange(ny) * res
            X, Y = np.meshgrid(xs, ys, indexing="ij")
            h, hx, hy = self._bumps_analytic(X, Y)
            self.grid = np.ascontiguousarray(np.stack([h, hx, hy], axis=-1).astype(np.float32))
            self.amp_max = float(np.abs(h).max())
        else:
            self.amp_max = 0.0
        self.rough: np.ndarray | None = None
        if g.roughness > 0:
            self._init_roughness(g, bounds)

    def _init_roughness(self, g, bounds: tuple[float, float, float, float]) -> None:
        """World-anchored grass / stubble height texture (metres, zero mean, std ``g.roughness``).

        Exponential (upward-skewed: blades and clumps stand out of the sward) white noise on a grid
        of half the clump size, blurred by one texel; sampled bilinearly, so features are about
        ``roughness_scale`` across. Seeded by the ground's ``seed``: every frame sees the same grass.
        """
        x0, x1, y0, y1 = bounds
        texel = max(g.roughness_scale / 2.0, max(x1 - x0, y1 - y0) / 4000.0)
        nx = int(np.ceil((x1 - x0) / texel)) + 3
        ny = int(np.ceil((y1 - y0) / texel)) + 3
        rng = np.random.default_rng([int(g.seed), 9173])
        f = cv2.GaussianBlur(rng.exponential(1.0, (nx, ny)).astype(np.float32), (0, 0), 1.0)
        f -= np.float32(f.mean())
        f *= np.float32(g.roughness / max(float(f.std()), 1e-9))
        self.rough = f
        self.rough_x0, self.rough_y0, self.rough_res = x0 - texel, y0 - texel, texel

    def roughness_height(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Grass texture height (metres, up) at float32 world points (0 without roughness or outside)."""
        if self.rough is None:
            return np.zeros(np.shape(x), np.float32)
        inv = np.float32(1.0 / self.rough_res)
        mx = ((y - np.float32(self.rough_y0)) * inv).astype(np.float32, copy=False)
        my = ((x - np.float32(self.rough_x0)) * inv).astype(np.float32, copy=False)
        return cv2.remap(self.rough, mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT, borderValue=0)

    def _bumps_analytic(self, x, y):
        x = np.asarray(x, np.float64)
        y = np.asarray(y, np.float64)
        h = np.zeros(np.broadcast(x, y).shape)
        hx = np.zeros_like(h)
        hy = np.zeros_like(h)
        for bx, by, s, a in self.bumps:
            dx, dy = x - bx, y - by
            e = a * np.exp(-(dx * dx + dy * dy) / (2 * s * s))
            h += e
            hx += -dx / (s * s) * e
            hy += -dy / (s * s) * e
        for ax, ay, bx, by, s, a in self.trenches:
            # offset from the nearest point of the segment: d grad(d) = (p - q), so grad h = -(p - q) / s^2 * e
            vx, vy = bx - ax, by - ay
            f = np.clip(((x - ax) * vx + (y - ay) * vy) / max(vx * vx + vy * vy, 1e-18), 0.0, 1.0)
            dx, dy = x - (ax + f * vx), y - (ay + f * vy)
            e = a * np.exp(-(dx * dx + dy * dy) / (2 * s * s))
            h += e
            hx += -dx / (s * s) * e
            hy += -dy / (s * s) * e
        return h, hx, hy

    def height(self, x, y) -> np.ndarray:
        """Exact ground height (metres, up) at north ``x``, east ``y``."""
        h = self.sx * np.asarray(x, np.float64) + self.sy * np.asarray(y, np.float64)
        if self.has_bumps:
            h = h + self._bumps_analytic(x, y)[0]
        return h

    def gradient(self, x, y) -> tuple[np.ndarray, np.ndarray]:
        """Exact ``(dh/dx, dh/dy)``."""
        if not self.has_bumps:
            z = np.zeros(np.broadcast(np.asarray(x), np.asarray(y)).shape)
            return z + self.sx, z + self.sy
        _, hx, hy = self._bumps_analytic(x, y)
        return hx + self.sx, hy + self.sy

    def sample(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Gridded ``(bump, d/dx, d/dy)`` at finite float32 ``(H, W)`` points (0 outside the grid)."""
        inv = np.float32(1.0 / self.res)
        mx = (y - np.float32(self.y0)) * inv
        my = (x - np.float32(self.x0)) * inv
        return cv2.remap(self.grid, mx.astype(np.float32, copy=False), my.astype(np.float32, copy=False),
                         cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT, borderValue=0)

    def _newton(self, C, Dx, Dy, Dz, t, iterations: int):
        sx, sy = np.float32(self.sx), np.float32(self.sy)
        cx, cy, cz = (np.float32(v) for v in C)
        den = Dz + sx * Dx + sy * Dy
        s = None
        for _ in range(iterations):
            x = cx + t * Dx
            y = cy + t * Dy
            s = self.sample(x, y)
            f = cz + t * Dz + sx * x + sy * y + s[..., 0]
            fp = den + s[..., 1] * Dx + s[..., 2] * Dy
            fp = np.maximum(fp, np.float32(1e-6))
            t = t - f / fp
        return t, s

    def _upsample_maps(self, H: int, W: int, us: np.ndarray, vs: np.ndarray, coarse: int):
        key = (H, W, coarse)
        if key not in self._maps:
            mu = np.interp(np.arange(W), us, np.arange(len(us))).astype(np.float32)
            mv = np.interp(np.arange(H), vs, np.arange(len(vs))).astype(np.float32)
            self._maps[key] = (np.broadcast_to(mu[None, :], (H, W)).copy(), np.broadcast_to(mv[:, None], (H, W)).copy())
        return self._maps[key]

    def intersect(self, C: np.ndarray, Dx: np.ndarray, Dy: np.ndarray, Dz: np.ndarray, iterations: int = 3,
                  coarse: int = 4, want_surface: bool = True, sun: np.ndarray | None = None):
        """Ray ``C + t D`` (world, D per pixel, float32 ``(H, W)``) with the ground.

        Returns ``(t, x, y, ndotl)``: ``t`` (inf on a miss) and, with ``want_surface``, the
        hit's x, y (finite everywhere: the camera position where missed) and the cosine of the
        ground normal with the unit ``sun`` direction (None without ``sun``). Closed form for
        the sloped plane. With bumps: Newton steps on
        ``f(t) = z(t) + h(x(t), y(t))`` on every ``coarse``-th pixel, then bilinear upsampling
        of ``t`` and of the gradient -- the ground is smooth, so the interpolation error is
        below 1e-5 of the range (about (4 px)^2 * t'' / 8); where any coarse ray misses, Newton
        runs on every pixel.
        """
        sx, sy = np.float32(self.sx), np.float32(self.sy)
        cx, cy = np.float32(C[0]), np.float32(C[1])
        cz = np.float32(C[2] + self.sx * C[0] + self.sy * C[1])
        H, W = Dx.shape
        ndotl = None
        coarse_hit = None
        if self.has_bumps and coarse > 1 and 4 * coarse < H and 4 * coarse < W:
            coarse_hit = self._intersect_coarse(C, Dx, Dy, Dz, iterations, coarse, want_surface, sun)
        if coarse_hit is not None:
            t, ndotl = coarse_hit
            hit = None
        else:
            den = Dz + sx * Dx + sy * Dy
            hit = den > 1e-6
            with np.errstate(divide="ignore", invalid="ignore"):
                t = np.where(hit, -cz / np.where(hit, den, 1.0), 0.0).astype(np.float32)
            hit &= t > 0
            if self.has_bumps:
                t = np.where(hit, t, 0.0).astype(np.float32)
                t, s = self._newton(C, Dx, Dy, Dz, t, iterations + 1)
                if want_surface and sun is not None:
                    ndotl = self._ndotl(s[..., 1] + sx, s[..., 2] + sy, sun)
                hit &= np.isfinite(t) & (t > 0)
                t = np.where(hit, t, 0.0).astype(np.float32)
        x = y = None
        if want_surface or self.rough is not None:
            x = cx + t * Dx
            y = cy + t * Dy
        if self.rough is not None:
            # the grass top stands h above the soil: the ray stops h / (d . up-normal) earlier
            den = np.maximum(Dz + sx * Dx + sy * Dy, np.float32(0.05))
            t = t - self.roughness_height(x, y) / den
        if hit is not None:
            t[~hit] = np.inf
        if want_surface and sun is not None and ndotl is None:
            ndotl = np.full((H, W), self._ndotl(sx, sy, sun), np.float32)
        return t, x, y, ndotl

    def _intersect_coarse(self, C: np.ndarray, Dx: np.ndarray, Dy: np.ndarray, Dz: np.ndarray, iterations: int,
                          coarse: int, want_surface: bool, sun: np.ndarray | None) -> tuple[np.ndarray, Any] | None:
        """Newton on every ``coarse``-th ray, bilinearly upsampled: ``(t, ndotl or None)``, or None when a coarse ray misses."""
        sx, sy = np.float32(self.sx), np.float32(self.sy)
        cz = np.float32(C[2] + self.sx * C[0] + self.sy * C[1])
        H, W = Dx.shape
        vs = np.r_[0:H:coarse, H - 1] if (H - 1) % coarse else np.arange(0, H, coarse)
        us = np.r_[0:W:coarse, W - 1] if (W - 1) % coarse else np.arange(0, W, coarse)
        sl = np.ix_(vs, us)
        cdx, cdy, cdz = Dx[sl], Dy[sl], Dz[sl]
        den = cdz + sx * cdx + sy * cdy
        if not np.all(den > 1e-6):
            return None
        t0 = (-cz / den).astype(np.float32)
        tc, sc = self._newton(C, cdx, cdy, cdz, t0, iterations)
        if not np.all(np.isfinite(tc) & (tc > 0)):
            return None
        mapx, mapy = self._upsample_maps(H, W, us, vs, coarse)
        t = cv2.remap(np.ascontiguousarray(tc), mapx, mapy, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
        ndotl = None
        if want_surface and sun is not None:
            nl = self._ndotl(sc[..., 1] + sx, sc[..., 2] + sy, sun)
            ndotl = cv2.remap(np.ascontiguousarray(nl), mapx, mapy, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
        return t, ndotl

    @staticmethod
    def _ndotl(hx, hy, sun: np.ndarray):
        """Cosine between the upward ground normal ``(-hx, -hy, -1)/|.|`` and ``sun``."""
        L = np.asarray(sun, np.float32)
        return (-hx * L[0] - hy * L[1] - L[2]) / np.sqrt(hx * hx + hy * hy + np.float32(1.0))


@dataclass
class World:
    """The compiled scene (see module docstring)."""

    scene: Scene
    bounds: tuple[float, float, float, float]
    ground: GroundField
    prims: list[Primitive]
    entities: list[Entity]
    pipes: list[PipeGeometry]
    texture: np.ndarray
    texel: float
    sun: np.ndarray
    ground_z_max: float

    # stacked arrays for vectorised culling
    corners: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        self.corners = np.stack([p.corners for p in self.prims]) if self.prims else np.zeros((0, 8, 3))

    def texture_maps(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        x0, _, y0, _ = self.bounds
        inv = 1.0 / self.texel
        mx = ((y - np.float32(y0)) * np.float32(inv)).astype(np.float32, copy=False)
        my = ((x - np.float32(x0)) * np.float32(inv)).astype(np.float32, copy=False)
        return mx, my

    def entity_of_label(self, label_id: int) -> Entity | None:
        for e in self.entities:
            if e.label_id == label_id and e.object_index >= 0:
                return e
        return None


def _rot_z(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _bgr(rgb) -> np.ndarray:
    r, g, b = rgb
    return np.array([b, g, r], np.float32) / 255.0


def _split_long(p: Primitive, max_len: float) -> list[Primitive]:
    """Split a long box or cylinder along its long axis into pieces of at most ``max_len``."""
    if p.kind == CYLINDER:
        axis, half = 2, p.size[2]
        thick = p.size[0]
    elif p.kind == BOX:
        axis = int(np.argmax(p.size))
        half = p.size[axis]
        thick = float(np.sort(p.size)[1])
    else:
        return [p]
    length = 2 * half
    if length <= max(max_len, 4 * thick * 2):
        return [p]
    n = int(np.ceil(length / max(max_len, 4 * thick * 2)))
    out = []
    d = p.R[:, axis]
    for i in range(n):
        off = -half + (i + 0.5) * length / n
        size = p.size.copy()
        size[axis] = length / n / 2
        q = Primitive(p.kind, p.c + off * d, p.R, size, p.colour, p.entity, p.pattern, p.pattern_scale, p.pattern_amp, p.part)
        out.append(q)
    return out


def _auto_bounds(scene: Scene) -> tuple[float, float, float, float]:
    pts = [np.array(p.route, float) for p in scene.pipelines]
    pts += [np.array([[o.x, o.y]]) for o in scene.objects]
    if not pts:
        return (-5.0, 5.0, -5.0, 5.0)
    allp = np.concatenate(pts)
    x0, y0 = allp.min(axis=0)
    x1, y1 = allp.max(axis=0)
    m = 0.25 * max(x1 - x0, y1 - y0, 1.0)
    return (float(x0 - m), float(x1 + m), float(y0 - m), float(y1 + m))


def polygon_polyline_distance(poly: np.ndarray, line: np.ndarray) -> float:
    """Horizontal distance between a convex polygon ``(M, 2)`` and a polyline ``(K, 2)`` (0 if they touch)."""
    poly = np.asarray(poly, float).reshape(-1, 2)
    line = np.asarray(line, float).reshape(-1, 2)
    if len(poly) == 0 or len(line) == 0:
        return float("inf")
    if len(poly) >= 3:
        contour = poly.astype(np.float32).reshape(-1, 1, 2)
        for q in line:
            if cv2.pointPolygonTest(contour, (float(q[0]), float(q[1])), False) >= 0:
                return 0.0
    pe = np.stack([poly, np.roll(poly, -1, axis=0)], axis=1) if len(poly) > 1 else np.stack([poly, poly], axis=1)
    le = np.stack([line[:-1], line[1:]], axis=1) if len(line) > 1 else np.stack([line, line], axis=1)
    a, b = pe[:, None, 0], pe[:, None, 1]
    c, d = le[None, :, 0], le[None, :, 1]

    def cross(o, p, q):
        return (p[..., 0] - o[..., 0]) * (q[..., 1] - o[..., 1]) - (p[..., 1] - o[..., 1]) * (q[..., 0] - o[..., 0])

    d1, d2 = cross(c, d, a), cross(c, d, b)
    d3, d4 = cross(a, b, c), cross(a, b, d)
    if np.any((d1 * d2 < 0) & (d3 * d4 < 0)):
        return 0.0

    def pt_seg(p, s0, s1):
        v = s1 - s0
        den = np.maximum(np.sum(v * v, axis=-1), 1e-18)
        s = np.clip(np.sum((p - s0) * v, axis=-1) / den, 0, 1)
        return np.linalg.norm(p - (s0 + s[..., None] * v), axis=-1)

    dist = np.minimum.reduce([pt_seg(a, c, d), pt_seg(b, c, d), pt_seg(c, a, b), pt_seg(d, a, b)])
    return float(dist.min())


def compile_scene(scene: Scene, max_prim_length: float | None = None) -> World:
    """Compile ``scene`` for the renderer (builds the ground texture: ~0.1-1 s).

    Entity 0 is the ground, then one entity per pipeline, then one per object; primitives
    longer than ``max_prim_length`` (default 1/20 of the scene's span, metres) are split so the
    renderer's per-primitive screen boxes stay tight.
    """
    bounds = scene.bounds or _auto_bounds(scene)
    ground = GroundField(scene, bounds)
    span = max(bounds[1] - bounds[0], bounds[3] - bounds[2])
    builder = _PrimitiveBuilder(span / 20.0 if max_prim_length is None else max_prim_length)
    pipes = [_add_pipeline(builder, pl, ground) for pl in scene.pipelines]
    for j, obj in enumerate(scene.objects):
        e = len(builder.entities)
        builder.entities.append(Entity(e, obj.kind, label_id=scene.object_id(j), object_index=j,
                                       third_party=obj.third_party))
        for p in _object_prims(obj, ground, e):
            builder.add(p)
    _describe_objects(builder, pipes)
    tex, texel = _scene_texture(scene, bounds)
    li = scene.lighting
    az, el = np.radians(li.sun_azimuth_deg), np.radians(li.sun_elevation_deg)
    sun = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), -np.sin(el)])
    gz_max = float(max(-ground.height(x, y) for x in bounds[:2] for y in bounds[2:])) + ground.amp_max
    return World(scene, bounds, ground, builder.prims, builder.entities, pipes, tex, texel, sun, gz_max)


@dataclass
class _PrimitiveBuilder:
    """The entities and primitives of a world being compiled (entity 0, the ground, comes first)."""

    max_prim_length: float
    entities: list[Entity] = field(default_factory=lambda: [Entity(0, "ground")])
    prims: list[Primitive] = field(default_factory=list)

    def add(self, p: Primitive) -> None:
        for q in _split_long(p, self.max_prim_length):
            self.entities[q.entity].prims.append(len(self.prims))
            self.prims.append(q)


def _add_pipeline(builder: _PrimitiveBuilder, pl: Pipeline, ground: GroundField) -> PipeGeometry:
    """A pipeline entity: cylinders along its runs, spheres at the bends, posts every ``post_spacing``."""
    e = len(builder.entities)
    builder.entities.append(Entity(e, "pipeline"))
    r = pl.diameter / 2.0
    route = np.asarray(pl.route, float)
    hts = np.asarray(pl.heights(), float)
    gz = -ground.height(route[:, 0], route[:, 1])
    verts = np.column_stack([route, gz - hts])
    col = _bgr(pl.colour)
    runs = np.stack([verts[:-1], verts[1:]], axis=1)
    for a, b in runs:
        d = b - a
        L = float(np.linalg.norm(d))
        if L <= 0:
            continue
        builder.add(Primitive(CYLINDER, (a + b) / 2, frame_from_z(d), [r, r, L / 2], col, e, part="pipe"))
    for v in verts[1:-1]:
        builder.add(Primitive(ELLIPSOID, v, np.eye(3), [r, r, r], col, e, part="pipe"))
    # posts every post_spacing along the route, from the ground up to the centre line
    seg_len = np.linalg.norm(np.diff(route, axis=0), axis=1)
    total = float(seg_len.sum())
    pr = (pl.post_diameter or pl.diameter * 0.5) / 2.0
    cum = np.concatenate([[0.0], np.cumsum(seg_len)])
    for s in np.arange(pl.post_spacing / 2, total, pl.post_spacing):
        i = int(np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg_len) - 1))
        f = (s - cum[i]) / max(seg_len[i], 1e-12)
        top = verts[i] + f * (verts[i + 1] - verts[i])
        h = -float(ground.height(top[0], top[1])) - top[2]
        builder.add(Primitive(CYLINDER, [top[0], top[1], top[2] + h / 2], np.eye(3), [pr, pr, h / 2], col * 0.8, e,
                              part="post"))
    return PipeGeometry(e, runs, r)


def _describe_objects(builder: _PrimitiveBuilder, pipes: list[PipeGeometry]) -> None:
    """Object centres, footprint hulls and distance to the pipelines (static), world frame, metres."""
    lines = [np.concatenate([pg.runs[:, 0, :2], pg.runs[-1:, 1, :2]]) for pg in pipes]
    for ent in builder.entities[1 + len(pipes):]:
        if not ent.prims:
            continue
        pts = np.concatenate([builder.prims[k].corners for k in ent.prims])
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        ent.center = (lo + hi) / 2.0
        hull = cv2.convexHull(pts[:, :2].astype(np.float32)).reshape(-1, 2).astype(np.float64)
        ent.hull = hull
        if lines:
            ent.distance_to_pipeline = min(polygon_polyline_distance(hull, ln) for ln in lines)


def _scene_texture(scene: Scene, bounds: tuple[float, float, float, float]) -> tuple[np.ndarray, float]:
    """The ground texture and its texel (m), the texel raised when the texture would exceed ``MAX_TEXTURE_TEXELS``."""
    texel = scene.ground.texel
    rows = int(np.ceil((bounds[1] - bounds[0]) / texel))
    cols = int(np.ceil((bounds[3] - bounds[2]) / texel))
    if rows * cols > MAX_TEXTURE_TEXELS:
        f = np.sqrt(rows * cols / MAX_TEXTURE_TEXELS)
        texel *= f
        log.warning("ground texture of %dx%d texels too large; texel raised to %.4f m", cols, rows, texel)
        rows = int(np.ceil((bounds[1] - bounds[0]) / texel))
        cols = int(np.ceil((bounds[3] - bounds[2]) / texel))
    tex = ground_texture((rows, cols), texel, scene.ground.texture, scene.ground.patch_size, scene.ground.seed)
    return tex, texel


def _object_prims(obj: SceneObject, ground: GroundField, entity: int) -> list[Primitive]:
    """World primitives of one object, standing on the terrain at (x, y) (hoses follow it)."""
    yaw = np.radians(obj.yaw_deg)
    Rz = _rot_z(yaw)
    s = obj.scale
    gz = -float(ground.height(obj.x, obj.y))
    T = np.array([obj.x, obj.y, gz])
    out = []
    for part in build_parts(obj):
        c = T + Rz @ (s * part.c)
        R = Rz @ part.R
        size = part.size * s
        if obj.kind == "hose":
            # re-seat on the terrain: the local z offset (radius) is kept above the local ground
            c[2] = -float(ground.height(c[0], c[1])) + s * part.c[2]
            if part.kind == CYLINDER:
                half = size[2]
                a = c - half * R[:, 2]
                b = c + half * R[:, 2]
                a[2] = -float(ground.height(a[0], a[1])) + s * part.c[2]
                b[2] = -float(ground.height(b[0], b[1])) + s * part.c[2]
                d = b - a
                c = (a + b) / 2
                R = frame_from_z(d)
                size = np.array([size[0], size[1], np.linalg.norm(d) / 2])
        out.append(
            Primitive(part.kind, c, R, size, _bgr(part.colour), entity, part.pattern, part.pattern_scale * s,
                      part.pattern_amp, part.name)
        )
    return out

