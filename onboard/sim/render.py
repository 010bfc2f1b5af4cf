"""Vectorised numpy ray-caster: depth, entity mask and shaded BGR image of a compiled scene.

Rays are the pinhole rays ``(x, y, 1)`` of the camera's optical frame (x right, y down, z
forward), so the ray parameter of a hit *is* the depth ``z`` along the optical axis.

- The ground is intersected for every pixel at once: the sloped plane in closed form, then
  Newton steps on the gridded bumps (sampled with ``cv2.remap``).
- Each primitive is culled by the projected rectangle of its bounding box: only the rays in
  that rectangle are tested, so the cost scales with the pixels a primitive covers, not with
  the image size times the number of primitives (the Python loop runs over the few dozen
  primitives in view, each on a small sub-array).
- Shading (RGB pass only): albedo (ground texture or primitive colour x pattern) times
  ``ambient + diffuse * max(0, n . sun)``; cast shadows by shadow rays tested against each
  primitive inside the rectangle its shadow volume projects to.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from onboard.camera import Intrinsics
from onboard.geometry import Pose
from onboard.sim.primitives import PATTERN_SPECKLE, intersect_local, normal_local
from onboard.sim.world import World

__all__ = ["RenderResult", "Renderer"]

NO_HIT = -1
GROUND = 0


@dataclass
class RenderResult:
    """One rendered view.

    ``depth``: ``(H, W)`` float32 true depth along the optical axis, metres (0 = nothing hit);
    ``prim``: int32 primitive index + 1 (0 = ground, -1 = nothing); ``entity``: int32 entity
    index (0 = ground, then pipelines, then objects; -1 = nothing), see ``World.entities``;
    ``bgr``: uint8 shaded image or None for a depth-only pass.
    """

    depth: np.ndarray
    prim: np.ndarray
    entity: np.ndarray
    bgr: np.ndarray | None
    pose: Pose
    intr: Intrinsics

    def mask(self, entity: int) -> np.ndarray:
        """Bool ``(H, W)`` mask of the pixels showing ``entity``."""
        return self.entity == entity


def _rays(intr: Intrinsics) -> tuple[np.ndarray, np.ndarray]:
    xr = (np.arange(intr.width, dtype=np.float64) - intr.cx) / intr.fx
    yr = (np.arange(intr.height, dtype=np.float64) - intr.cy) / intr.fy
    return xr, yr


def _hash01(ix: np.ndarray, iy: np.ndarray, iz: np.ndarray) -> np.ndarray:
    h = (ix.astype(np.int64) * 73856093) ^ (iy.astype(np.int64) * 19349663) ^ (iz.astype(np.int64) * 83492791)
    h = (h ^ (h >> 13)) * 1274126177
    return ((h >> 7) & 0xFFFF).astype(np.float32) / 65535.0


class Renderer:
    """Ray-caster over a :class:`~onboard.sim.world.World`."""

    def __init__(self, world: World):
        self.world = world
        self._ray_cache: dict[tuple, tuple[np.ndarray, np.ndarray]] = {}
        self.prim_entity = np.array([p.entity for p in world.prims], dtype=np.int32)
        # entity lookup for prim buffer values (-1 -> -1, 0 -> 0, k+1 -> entity of prim k)
        self._lut = np.concatenate([[NO_HIT, GROUND], self.prim_entity]).astype(np.int32)
        self._shadow_map: ShadowMap | None = None

    # ----------------------------------------------------------------- helpers
    def rays(self, intr: Intrinsics) -> tuple[np.ndarray, np.ndarray]:
        key = (intr.width, intr.height, intr.fx, intr.fy, intr.cx, intr.cy)
        if key not in self._ray_cache:
            self._ray_cache[key] = _rays(intr)
        return self._ray_cache[key]

    @staticmethod
    def project_rects(points: np.ndarray, pose: Pose, intr: Intrinsics, near: float = 1e-3,
                      clip: tuple[float, float, float, float] | None = None) -> np.ndarray:
        """Pixel rectangles ``(P, 4)`` int ``u0, u1, v0, v1`` (half-open, clipped) of point groups ``(P, M, 3)``.

        ``clip`` is ``(u0, u1, v0, v1)`` (default the image). A group with a point behind
        ``near`` covers the whole clip area; empty rectangles have ``u0 >= u1`` or ``v0 >= v1``.
        """
        cu0, cu1, cv0, cv1 = clip if clip is not None else (0, intr.width, 0, intr.height)
        P = points.shape[0]
        if P == 0:
            return np.zeros((0, 4), np.int64)
        R = pose.R
        pc = (points.reshape(-1, 3) - pose.t) @ R  # world -> camera: R^T (p - t)
        pc = pc.reshape(P, -1, 3)
        z = pc[..., 2]
        behind = np.any(z <= near, axis=1)
        with np.errstate(divide="ignore", invalid="ignore"):
            u = intr.fx * pc[..., 0] / z + intr.cx
            v = intr.fy * pc[..., 1] / z + intr.cy
        u0 = np.floor(np.nanmin(u, axis=1) + 0.5)
        u1 = np.floor(np.nanmax(u, axis=1) + 0.5) + 1
        v0 = np.floor(np.nanmin(v, axis=1) + 0.5)
        v1 = np.floor(np.nanmax(v, axis=1) + 0.5) + 1
        u0[behind], v0[behind] = cu0, cv0
        u1[behind], v1[behind] = cu1, cv1
        all_behind = np.all(z <= near, axis=1)
        rect = np.stack([u0, u1, v0, v1], axis=1)
        rect[:, 0:2] = np.clip(rect[:, 0:2], cu0, cu1)
        rect[:, 2:4] = np.clip(rect[:, 2:4], cv0, cv1)
        rect[all_behind] = 0
        return rect.astype(np.int64)

    # ------------------------------------------------------------------ render
    def render(self, pose: Pose, intr: Intrinsics, shade: bool = False, rng: np.random.Generator | None = None,
               exposure: float = 1.0) -> RenderResult:
        """Render from the camera at ``pose`` (camera-to-world, optical frame) with ``intr``.

        ``shade`` makes the BGR image (RGB pass); ``rng`` adds the RGB sensor noise.
        """
        w = self.world
        xr, yr = self.rays(intr)
        R = pose.R
        C = pose.t
        # world ray directions: one broadcast add per component (rays are (x, y, 1))
        Dx, Dy, Dz = (np.add.outer((R[i, 1] * yr).astype(np.float32), (R[i, 0] * xr + R[i, 2]).astype(np.float32))
                      for i in range(3))
        zbuf, gx, gy, gndotl = w.ground.intersect(C, Dx, Dy, Dz, want_surface=shade, sun=w.sun if shade else None)
        prim = np.where(np.isfinite(zbuf), GROUND, NO_HIT).astype(np.int32)

        rects = self.project_rects(w.corners, pose, intr)
        vis = np.flatnonzero((rects[:, 1] > rects[:, 0]) & (rects[:, 3] > rects[:, 2]))
        won: list[int] = []
        for k in vis:
            p = w.prims[k]
            u0, u1, v0, v1 = rects[k]
            M = p.R.T @ R  # camera -> local
            o = p.R.T @ (C - p.c)
            x = xr[u0:u1][None, :]
            y = yr[v0:v1][:, None]
            dx = M[0, 0] * x + M[0, 1] * y + M[0, 2]
            dy = M[1, 0] * x + M[1, 1] * y + M[1, 2]
            dz = M[2, 0] * x + M[2, 1] * y + M[2, 2]
            t = intersect_local(p.kind, p.size, o[0], o[1], o[2], dx, dy, dz)
            sub = zbuf[v0:v1, u0:u1]
            m = t < sub
            if m.any():
                sub[m] = t[m]
                prim[v0:v1, u0:u1][m] = k + 1
                won.append(int(k))
        entity = self._lut[prim + 1]
        depth = np.where(np.isfinite(zbuf), zbuf, 0.0).astype(np.float32)
        bgr = None
        if shade:
            bgr = self._shade(pose, intr, zbuf, prim, gx, gy, gndotl, rng, exposure, won, rects)
        return RenderResult(depth=depth, prim=prim, entity=entity, bgr=bgr, pose=pose, intr=intr)

    # ----------------------------------------------------------------- shading
    def shadow_map(self) -> ShadowMap:
        """The world's sun shadow map (built on first use; the scene is static)."""
        if self._shadow_map is None:
            self._shadow_map = ShadowMap(self.world)
        return self._shadow_map

    def _shade(self, pose, intr, zbuf, prim, gx, gy, ndotl, rng, exposure, won, rects) -> np.ndarray:
        w = self.world
        li = w.scene.lighting
        H, W = zbuf.shape
        L = w.sun.astype(np.float32)
        xr, yr = self.rays(intr)
        finite = np.isfinite(zbuf)
        # ground albedo and n . sun
        mx, my = w.texture_maps(gx, gy)
        albedo = cv2.remap(w.texture, mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REFLECT)
        albedo = albedo.astype(np.float32)
        # primitives: albedo x pattern and n . sun for their pixels
        if won:
            zf = zbuf.ravel()
            alb = albedo.reshape(-1, 3)
            nl = ndotl.reshape(-1)
            C = pose.t
            R = pose.R
            for k in won:  # each primitive's final pixels lie in its rectangle
                u0, u1, v0, v1 = rects[k]
                vv, uu = np.nonzero(prim[v0:v1, u0:u1] == k + 1)
                if vv.size == 0:
                    continue
                vv += v0
                uu += u0
                idx = vv * W + uu
                p = w.prims[k]
                t = zf[idx].astype(np.float64)
                pl = np.empty((idx.size, 3))
                o = p.R.T @ (C - p.c)
                M = p.R.T @ R  # camera ray (x, y, 1) -> local direction
                x, y = xr[uu], yr[vv]
                for i in range(3):
                    pl[:, i] = o[i] + t * (M[i, 0] * x + M[i, 1] * y + M[i, 2])
                nl[idx] = normal_local(p.kind, p.size, pl) @ (p.R.T @ L)
                col = p.colour * np.float32(255.0)
                if p.pattern and p.pattern_amp > 0:
                    q = pl + p.c @ p.R  # world-phase pattern coordinates (R^T p_world), continuous across split pieces
                    if p.pattern == PATTERN_SPECKLE:
                        c = np.floor(q / p.pattern_scale)
                        c2 = np.floor(q * (3.0 / p.pattern_scale))
                        h = 0.6 * _hash01(c[:, 0], c[:, 1], c[:, 2]) + 0.4 * _hash01(c2[:, 0] + 7, c2[:, 1], c2[:, 2])
                        f = 1.0 + p.pattern_amp * (2.0 * h - 1.0)
                    else:
                        f = 1.0 + p.pattern_amp * (2.0 * (np.floor(q[:, 0] / (p.pattern_scale / 2)) % 2) - 1.0)
                    alb[idx] = col[None, :] * f[:, None].astype(np.float32)
                else:
                    alb[idx] = col
        lit = np.maximum(ndotl, np.float32(0.0))
        if li.shadows and w.prims:
            lit[self.shadow_map().lookup_camera(pose, xr, yr, np.where(finite, zbuf, np.float32(0.0)))] = 0.0
        shade = (np.float32(li.ambient) + np.float32(li.diffuse) * lit) * np.float32(li.exposure * exposure)
        img = albedo * shade[..., None]
        if not finite.all():
            r, g, b = li.sky
            img[~finite] = (b, g, r)
        if rng is not None and li.rgb_noise > 0:
            img += _noise_bank(H, W, rng, li.rgb_noise)
        out = cv2.convertScaleAbs(img)
        return cv2.GaussianBlur(out, (3, 3), 0.6)

    # ------------------------------------------------------------- silhouette
    def silhouette_pixels(self, entity: int, pose: Pose, intr: Intrinsics, max_rays: int = 40_000) -> float:
        """Pixel area of ``entity``'s unoccluded silhouette on the unbounded image plane of ``intr``.

        Only the entity's primitives are cast (each within its own projected rectangle), over
        the projected rectangle of the whole entity, not clipped to the image; the ray grid is
        subsampled so that it has at most ``max_rays`` rays. NaN when part of it is behind
        the camera.
        """
        w = self.world
        ks = w.entities[entity].prims
        if not ks:
            return 0.0
        corners = w.corners[ks]
        pc = (corners.reshape(-1, 3) - pose.t) @ pose.R
        if np.any(pc[:, 2] <= 1e-3):
            return float("nan")
        u = intr.fx * pc[:, 0] / pc[:, 2] + intr.cx
        v = intr.fy * pc[:, 1] / pc[:, 2] + intr.cy
        u0, u1 = np.floor(u.min() + 0.5), np.floor(u.max() + 0.5) + 1
        v0, v1 = np.floor(v.min() + 0.5), np.floor(v.max() + 0.5) + 1
        step = max(1, int(np.ceil(np.sqrt((u1 - u0) * (v1 - v0) / max_rays))))
        nu = int(np.ceil((u1 - u0) / step))
        nv = int(np.ceil((v1 - v0) / step))
        sub = Intrinsics(nu, nv, intr.fx / step, intr.fy / step, (intr.cx - u0) / step, (intr.cy - v0) / step)
        rects = self.project_rects(corners, pose, sub)
        x = (np.arange(nu) - sub.cx) / sub.fx
        y = (np.arange(nv) - sub.cy) / sub.fy
        hit = np.zeros((nv, nu), bool)
        C, R = pose.t, pose.R
        for k, (a0, a1, b0, b1) in zip(ks, rects, strict=True):
            if a1 <= a0 or b1 <= b0:
                continue
            p = w.prims[k]
            M = p.R.T @ R
            o = p.R.T @ (C - p.c)
            xx = x[a0:a1][None, :]
            yy = y[b0:b1][:, None]
            dx = M[0, 0] * xx + M[0, 1] * yy + M[0, 2]
            dy = M[1, 0] * xx + M[1, 1] * yy + M[1, 2]
            dz = M[2, 0] * xx + M[2, 1] * yy + M[2, 2]
            hit[b0:b1, a0:a1] |= np.isfinite(intersect_local(p.kind, p.size, o[0], o[1], o[2], dx, dy, dz))
        return float(hit.sum()) * step * step


_BANKS: dict[tuple[int, int, float], np.ndarray] = {}


def _noise_bank(H: int, W: int, rng: np.random.Generator, sigma: float) -> np.ndarray:
    """A random window (and flip) of a fixed bank of N(0, sigma) noise, ``(H, W, 3)`` float32 (cheap per frame)."""
    key = (H, W, float(sigma))
    if key not in _BANKS:
        if len(_BANKS) > 8:
            _BANKS.clear()
        bank = np.random.default_rng(12345).standard_normal((H + 64, W + 64, 3), dtype=np.float32)
        _BANKS[key] = bank * np.float32(sigma)
    bank = _BANKS[key]
    dy, dx = (int(v) for v in rng.integers(0, 64, 2))
    out = bank[dy:dy + H, dx:dx + W]
    if rng.random() < 0.5:
        out = out[::-1, ::-1]
    return out


class ShadowMap:
    """Orthographic depth map of the primitives seen from the sun (built once per world).

    A point is in shadow when the map holds a primitive surface nearer the sun than the point
    by more than a bias of a few map texels. The ground does not cast shadows (its bumps are
    gentle). Per frame the test is a handful of full-image operations and one ``cv2.remap``,
    whatever the scene's complexity.
    """

    MAX_CELLS = 9_000_000

    def __init__(self, world: World):
        L = world.sun
        wdir = -L / np.linalg.norm(L)
        a = np.cross(wdir, [0.0, 1.0, 0.0])
        if np.linalg.norm(a) < 1e-6:
            a = np.cross(wdir, [1.0, 0.0, 0.0])
        a /= np.linalg.norm(a)
        b = np.cross(wdir, a)
        self.a, self.b, self.w = a, b, wdir
        pts = world.corners.reshape(-1, 3)
        if len(pts) == 0:
            self.map = None
            return
        pa, pb, pw = pts @ a, pts @ b, pts @ wdir
        texel = float(world.scene.ground.texel)
        area = (pa.max() - pa.min()) * (pb.max() - pb.min())
        texel = max(texel, float(np.sqrt(area / self.MAX_CELLS)))
        self.texel = texel
        self.a0, self.b0 = float(pa.min()) - 2 * texel, float(pb.min()) - 2 * texel
        na = int(np.ceil((pa.max() - self.a0) / texel)) + 3
        nb = int(np.ceil((pb.max() - self.b0) / texel)) + 3
        self.d0 = float(pw.min()) - 1.0
        depth = np.full((nb, na), np.inf, np.float32)
        A = self.a0 + np.arange(na) * texel
        B = self.b0 + np.arange(nb) * texel
        for p, cs in zip(world.prims, world.corners, strict=True):
            ca, cb = cs @ a, cs @ b
            j0 = max(0, int(np.floor((ca.min() - self.a0) / texel)))
            j1 = min(na, int(np.ceil((ca.max() - self.a0) / texel)) + 1)
            i0 = max(0, int(np.floor((cb.min() - self.b0) / texel)))
            i1 = min(nb, int(np.ceil((cb.max() - self.b0) / texel)) + 1)
            if j1 <= j0 or i1 <= i0:
                continue
            Rt = p.R.T
            la, lb = Rt @ a, Rt @ b
            base = Rt @ (self.d0 * wdir - p.c)
            d = Rt @ wdir
            AA = A[j0:j1][None, :]
            BB = B[i0:i1][:, None]
            ox = AA * la[0] + BB * lb[0] + base[0]
            oy = AA * la[1] + BB * lb[1] + base[1]
            oz = AA * la[2] + BB * lb[2] + base[2]
            t = intersect_local(p.kind, p.size, ox, oy, oz, d[0], d[1], d[2])
            sub = depth[i0:i1, j0:j1]
            np.minimum(sub, (t + self.d0).astype(np.float32), out=sub)
        self.map = depth
        self.bias = 2.5 * texel

    def lookup_camera(self, pose: Pose, xr: np.ndarray, yr: np.ndarray, t: np.ndarray) -> np.ndarray:
        """Bool ``(H, W)``: the points at depth ``t`` along the camera rays ``(xr, yr, 1)`` in shadow.

        Map coordinates are linear in ``t`` along each ray, so each costs one broadcast add
        and one multiply-add per pixel.
        """
        if self.map is None:
            return np.zeros(t.shape, bool)
        R, C = pose.R, pose.t
        inv = 1.0 / self.texel

        def plane(axis: np.ndarray, scale: float, offset: float):
            k = R.T @ axis  # axis . (R (x, y, 1)) = k . (x, y, 1)
            per_ray = np.add.outer((k[1] * yr * scale).astype(np.float32), ((k[0] * xr + k[2]) * scale).astype(np.float32))
            return np.float32((axis @ C - offset) * scale), per_ray

        a0, ka = plane(self.a, inv, self.a0)
        b0, kb = plane(self.b, inv, self.b0)
        d0, kd = plane(self.w, 1.0, 0.0)
        return self._test(a0 + t * ka, b0 + t * kb, d0 + t * kd)

    def _test(self, ma: np.ndarray, mb: np.ndarray, d: np.ndarray) -> np.ndarray:
        m = cv2.remap(self.map, ma.astype(np.float32, copy=False), mb.astype(np.float32, copy=False), cv2.INTER_NEAREST,
                      borderMode=cv2.BORDER_CONSTANT, borderValue=float("inf"))
        return m < d - np.float32(self.bias)
