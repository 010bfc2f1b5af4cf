"""Analytic RGB-D scenes with known answers for the perception unit tests.

A tiny vectorised ray-caster (independent of ``onboard.sim``): tilted / bumpy ground, pipes on
posts (polylines with bends, end caps), hoses lying on the ground, boxes (low walls, buildings).
World frame: z up, metres. The camera flies ``altitude`` above the ground origin looking down,
image top towards the heading; depth noise follows the structured-light model (sigma_z =
1.425e-3 z^2, disparity quantisation 2.85e-3 z^2), with random hole blobs and drop-outs at
depth discontinuities.

Ground truth is produced exactly as the dataset spec describes: every pipe polyline segment
clipped to the image frustum, in the depth camera frame, the ground plane ``[A, B, C, D]`` with
``D > 0``, and ``pipeline`` true when a connected visible run is at least ``min_visible_length``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from onboard.camera import CameraModel, DepthIntrinsics, Extrinsics, Intrinsics
from onboard.geometry import Pose

VGA = CameraModel(
    depth=DepthIntrinsics(640, 480, 570.3, 570.3, 319.5, 239.5, 1000.0, 0.5, 4.0),
    rgb=Intrinsics(640, 480, 570.3, 570.3, 319.5, 239.5),
    depth_to_rgb=Extrinsics(np.eye(3), np.zeros(3)),
)


def rot_x(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


@dataclass
class Pipe:
    """Pipe centre line ``points`` (x, y) on the ground with ``height`` of the axis above it."""

    points: list[tuple[float, float]]
    diameter: float = 0.012
    height: float = 0.05
    post_spacing: float = 0.4
    post_diameter: float = 0.006
    lying: bool = False  # a hose: axis at its radius, no posts, not a pipeline


@dataclass
class Box:
    """Oriented box standing on the ground: centre (x, y), size (length, width, height), yaw."""

    center: tuple[float, float]
    size: tuple[float, float, float]
    yaw: float = 0.0


@dataclass
class Bump:
    center: tuple[float, float]
    amplitude: float
    sigma: float


@dataclass
class Scene:
    pipes: list[Pipe] = field(default_factory=list)
    boxes: list[Box] = field(default_factory=list)
    slope: float = 0.0  # ground slope, radians, rising along world +y
    bumps: list[Bump] = field(default_factory=list)

    # ------------------------------------------------------------------ ground
    @property
    def ground_normal(self) -> np.ndarray:
        n = np.array([0.0, -np.tan(self.slope), 1.0])
        return n / np.linalg.norm(n)

    def ground_z(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        g = np.tan(self.slope) * y
        for b in self.bumps:
            g = g + b.amplitude * np.exp(-((x - b.center[0]) ** 2 + (y - b.center[1]) ** 2) / (2 * b.sigma**2))
        return g

    def ground_grad(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        gx = np.zeros_like(x)
        gy = np.full_like(y, np.tan(self.slope))
        for b in self.bumps:
            e = b.amplitude * np.exp(-((x - b.center[0]) ** 2 + (y - b.center[1]) ** 2) / (2 * b.sigma**2))
            gx = gx - e * (x - b.center[0]) / b.sigma**2
            gy = gy - e * (y - b.center[1]) / b.sigma**2
        return gx, gy

    def lift(self, x: float, y: float, h: float) -> np.ndarray:
        """World point ``h`` above the ground at (x, y) along the plane normal (bumps ignored)."""
        return np.array([x, y, float(self.ground_z(np.array(x), np.array(y)))]) + h * self.ground_normal

    def pipe_axis(self, pipe: Pipe) -> np.ndarray:
        h = pipe.diameter / 2 if pipe.lying else pipe.height
        return np.array([self.lift(x, y, h) for x, y in pipe.points])


# ---------------------------------------------------------------- primitives
def _cylinder(o: np.ndarray, d: np.ndarray, a: np.ndarray, b: np.ndarray, r: float) -> np.ndarray:
    """Ray parameter of the first hit with a capped cylinder (inf when missed). o (3,), d (N,3)."""
    axis = b - a
    length = float(np.linalg.norm(axis))
    u = axis / length
    w = o - a
    du = d @ u
    wu = float(w @ u)
    dp = d - du[:, None] * u
    wp = w - wu * u
    A = np.einsum("ij,ij->i", dp, dp)
    B = 2 * dp @ wp
    C = float(wp @ wp) - r * r
    disc = B * B - 4 * A * C
    t = np.full(d.shape[0], np.inf)
    ok = (disc >= 0) & (A > 1e-12)
    tt = np.where(ok, (-B - np.sqrt(np.where(ok, disc, 0))) / (2 * np.where(ok, A, 1)), np.inf)
    s = wu + tt * du
    hit = ok & (tt > 0) & (s >= 0) & (s <= length)
    t[hit] = tt[hit]
    for s0, sign in ((0.0, -1.0), (length, 1.0)):  # end caps
        with np.errstate(divide="ignore", invalid="ignore"):
            tc = (s0 - wu) / du
        pc = o + tc[:, None] * d - (a + s0 * u)
        rad = np.einsum("ij,ij->i", pc, pc) - (pc @ u) ** 2
        capok = np.isfinite(tc) & (tc > 0) & (rad <= r * r) & (sign * du < 0)
        t = np.where(capok & (tc < t), tc, t)
    return t


def _box(o: np.ndarray, d: np.ndarray, center: np.ndarray, R: np.ndarray, half: np.ndarray) -> np.ndarray:
    ol = R.T @ (o - center)
    dl = d @ R
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (-half - ol) / dl
        t2 = (half - ol) / dl
    tmin = np.nanmax(np.minimum(t1, t2), axis=1)
    tmax = np.nanmin(np.maximum(t1, t2), axis=1)
    hit = (tmax >= tmin) & (tmax > 0)
    return np.where(hit, np.maximum(tmin, 0), np.inf)


def _clip_segment(p0: np.ndarray, p1: np.ndarray, cam: CameraModel) -> tuple[float, float] | None:
    """Liang-Barsky clip of a camera-frame segment against the image frustum; parameter range."""
    d = cam.depth
    ax0, ax1 = (-0.5 - d.cx) / d.fx, (d.width - 0.5 - d.cx) / d.fx
    ay0, ay1 = (-0.5 - d.cy) / d.fy, (d.height - 0.5 - d.cy) / d.fy
    # constraints c . p >= 0
    cons = [np.array([1, 0, -ax0]), np.array([-1, 0, ax1]), np.array([0, 1, -ay0]), np.array([0, -1, ay1]),
            np.array([0, 0, 1.0])]
    lo, hi = 0.0, 1.0
    for c in cons:
        f0, f1 = float(c @ p0), float(c @ p1)
        if c[2] == 1.0 and c[0] == 0 and c[1] == 0:
            f0 -= 1e-3
            f1 -= 1e-3
        if f0 < 0 and f1 < 0:
            return None
        if f0 < 0 or f1 < 0:
            s = f0 / (f0 - f1)
            if f0 < 0:
                lo = max(lo, s)
            else:
                hi = min(hi, s)
    return (lo, hi) if hi > lo else None


@dataclass
class Rendered:
    depth: np.ndarray  # uint16 raw
    z_true: np.ndarray  # float metres, noiseless, 0 = no hit
    rgb: np.ndarray  # BGR uint8
    label: dict
    pose: Pose  # depth camera in world
    ids: np.ndarray  # primitive id per pixel (-1 ground, -2 none)


def camera_pose(position: tuple[float, float, float], yaw: float = 0.0, roll: float = 0.0,
                pitch: float = 0.0) -> Pose:
    """Depth camera looking down, image top towards heading ``yaw`` (world +x at 0)."""
    R0 = np.array([[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])  # columns: cam x, y, z in world
    R = rot_z(yaw) @ rot_x(roll) @ rot_y(pitch) @ R0
    return Pose.from_matrix(R, np.asarray(position, dtype=float))


@dataclass
class EdgeModel:
    """How a sensor other than our simulator treats depth edges and noise (all off by default).

    ``shift_px``: the near side of every depth discontinuity grows by this many pixels (stereo
    "edge fattening"; negative: it shrinks, as an eroding post-filter does); ``blur_px``: Gaussian
    sigma, pixels, of mixed readings across discontinuities (time-of-flight "flying pixels"), the
    rest of the image untouched; ``stereo``: active-stereo noise instead of structured light,
    ``sigma_z = subpixel z^2 / (fx baseline)`` with spatially correlated (3x3 box-filtered)
    noise and disparity steps of ``subpixel / 4``; ``half_pixel``: rays through pixel corners
    instead of centres (another renderer's convention: everything moves by half a pixel).
    """

    shift_px: int = 0
    blur_px: float = 0.0
    stereo: bool = False
    subpixel: float = 0.08
    baseline: float = 0.05
    half_pixel: bool = False


def _apply_edge_model(z: np.ndarray, em: EdgeModel) -> np.ndarray:
    """True depth ``z`` (metres, 0 = none) with ``em``'s edge placement applied (no noise)."""
    import cv2

    z = z.astype(np.float32)
    big = np.where(z > 0, z, np.float32(1e3)).astype(np.float32)
    jump = 0.02 * float(np.median(z[z > 0]))
    if em.shift_px:
        k = np.ones((2 * abs(em.shift_px) + 1, 2 * abs(em.shift_px) + 1), np.uint8)
        moved = cv2.erode(big, k) if em.shift_px > 0 else cv2.dilate(big, k)
        edge = np.abs(moved - big) > jump  # only across discontinuities, the ground stays put
        big = np.where(edge, moved, big)
    if em.blur_px > 0:
        blurred = cv2.GaussianBlur(big, (0, 0), em.blur_px)
        spread = cv2.dilate(big, np.ones((3, 3), np.uint8)) - cv2.erode(big, np.ones((3, 3), np.uint8))
        mix = cv2.dilate((spread > jump).astype(np.uint8), np.ones((3, 3), np.uint8)) > 0
        big = np.where(mix, blurred, big)
    return np.where(big < 1e2, big, 0.0).astype(np.float64)


def render(scene: Scene, pose: Pose, cam: CameraModel = VGA, *, noise: bool = True, holes: float = 0.0,
           seed: int = 0, min_visible_length: float = 0.3, rgb: bool = True, noise_scale: float = 1.0,
           edges: EdgeModel | None = None) -> Rendered:
    """Ray-cast ``scene`` from the depth camera at ``pose`` (camera in world).

    ``noise_scale`` divides the structured-light coefficients (1/50 for a full-scale sensor seeing
    the same image as the rig at 50 times the range). Discontinuity drop-outs scale with it.
    ``edges``: another sensor's edge placement and noise (:class:`EdgeModel`).
    """
    rng = np.random.default_rng(seed)
    d = cam.depth
    rays = cam.pixel_rays.reshape(-1, 3).astype(np.float64)
    if edges is not None and edges.half_pixel:
        rays = rays + np.array([0.5 / d.fx, 0.5 / d.fy, 0.0])
    R = pose.R
    o = pose.t
    dw = rays @ R.T
    # ground: plane start then Newton on the height field
    n = scene.ground_normal
    t = -(o @ n) / (dw @ n)
    t = np.where(t > 0, t, np.inf)
    fin = np.isfinite(t)
    for _ in range(6):
        p = o + np.where(fin, t, 0)[:, None] * dw
        g = scene.ground_z(p[:, 0], p[:, 1])
        gx, gy = scene.ground_grad(p[:, 0], p[:, 1])
        f = p[:, 2] - g
        fp = dw[:, 2] - gx * dw[:, 0] - gy * dw[:, 1]
        t = np.where(fin, t - f / fp, t)
    best = t
    ids = np.where(np.isfinite(best), -1, -2)
    prim = 0
    for pipe in scene.pipes:
        axis = scene.pipe_axis(pipe)
        r = pipe.diameter / 2
        for a, b in zip(axis[:-1], axis[1:], strict=True):
            tc = _cylinder(o, dw, a, b, r)
            m = tc < best
            best, ids = np.where(m, tc, best), np.where(m, prim, ids)
        prim += 1
        if not pipe.lying:
            for a, b in zip(axis[:-1], axis[1:], strict=True):
                seg = float(np.linalg.norm(b - a))
                k = max(1, int(seg // pipe.post_spacing))
                for s in np.linspace(0.0, 1.0, k + 1):
                    top = a + s * (b - a)
                    foot = top - (pipe.height + 0.01) * scene.ground_normal
                    tc = _cylinder(o, dw, foot, top, pipe.post_diameter / 2)
                    m = tc < best
                    best, ids = np.where(m, tc, best), np.where(m, 1000 + prim, ids)
    for box in scene.boxes:
        c = scene.lift(box.center[0], box.center[1], 0.0)
        half = np.array(box.size) / 2
        c = c + np.array([0, 0, half[2] - 0.02])
        half = half + np.array([0, 0, 0.02])
        tc = _box(o, dw, c, rot_z(box.yaw), half)
        m = tc < best
        best, ids = np.where(m, tc, best), np.where(m, 2000 + prim, ids)
        prim += 1
    z = np.where(np.isfinite(best), best, 0.0).reshape(d.height, d.width)
    ids = ids.reshape(d.height, d.width)
    z_true = z.copy()
    if edges is not None:
        z = _apply_edge_model(z, edges)
    if noise and edges is not None and edges.stereo:
        import cv2

        valid = z > 0
        k = edges.subpixel / (d.fx * edges.baseline) / noise_scale  # sigma_z / z^2, 1/m
        white = rng.normal(0, 1, z.shape).astype(np.float32)
        corr = cv2.blur(white, (3, 3)) * 3.0  # 3x3 matching window: correlated, unit variance
        zn = z + corr * k * z**2
        delta = 0.25 * k  # disparity steps of a quarter of the sub-pixel noise
        with np.errstate(divide="ignore"):
            zq = 1.0 / (np.round(1.0 / (np.where(valid, zn, 1.0) * delta)) * delta)
        z = np.where(valid, zq, 0.0)
    elif noise:
        valid = z > 0
        zn = z + rng.normal(0, 1, z.shape) * 1.425e-3 / noise_scale * z**2
        delta = 2.85e-3 / noise_scale
        with np.errstate(divide="ignore"):
            zq = 1.0 / (np.round(1.0 / (np.where(valid, zn, 1.0) * delta)) * delta)
        z = np.where(valid, zq, 0.0)
        # drop-outs on the far side of depth discontinuities (projector shadow stand-in)
        step = np.zeros_like(z, dtype=bool)
        step[:, 1:] = (z[:, 1:] - z[:, :-1]) > 0.02 * float(np.median(z[z > 0]))
        for k in range(1, 3):
            step[:, k:] |= step[:, :-k] & (rng.random((d.height, d.width - k)) < 0.7)
        z[step] = 0.0
    if holes > 0:
        coarse = rng.random((d.height // 4 + 1, d.width // 4 + 1)) < holes
        blob = np.kron(coarse, np.ones((4, 4), bool))[: d.height, : d.width]
        z[blob] = 0.0
    z[(z < d.min_depth) | (z > d.max_depth)] = 0.0
    raw = cam.metres_to_depth(z)

    # RGB: flat shading by primitive class with ground texture
    img = np.zeros((d.height, d.width, 3), np.uint8)
    if rgb:
        tex = (rng.random((d.height // 8 + 1, d.width // 8 + 1)) * 40).astype(np.uint8)
        tex = np.kron(tex, np.ones((8, 8), np.uint8))[: d.height, : d.width]
        img[...] = np.array([60, 110, 90], np.uint8)
        img[..., 1] = np.clip(110 + tex.astype(int) - 20, 0, 255)
        pipe_px = (ids >= 0) & (ids < 1000)
        img[pipe_px] = (200, 200, 205)
        for i, pipe in enumerate(scene.pipes):
            if pipe.lying:
                img[ids == i] = (30, 30, 30)
        img[(ids >= 1000) & (ids < 2000)] = (120, 120, 120)
        img[ids >= 2000] = (150, 160, 170)

    label = truth_label(scene, pose, cam, min_visible_length)
    return Rendered(raw, z_true, img, label, pose, ids)


def truth_label(scene: Scene, pose: Pose, cam: CameraModel, min_visible_length: float = 0.3) -> dict:
    """Spec ``labels.jsonl`` object (without ``frame``) for the scene seen from ``pose``."""
    inv = pose.inverse()
    segments = []
    present = False
    for pipe in scene.pipes:
        if pipe.lying:
            continue
        axis = inv.apply(scene.pipe_axis(pipe))
        run = 0.0
        prev_end = None
        for a, b in zip(axis[:-1], axis[1:], strict=True):
            clip = _clip_segment(a, b, cam)
            if clip is None:
                run, prev_end = 0.0, None
                continue
            p0, p1 = a + clip[0] * (b - a), a + clip[1] * (b - a)
            length = float(np.linalg.norm(p1 - p0))
            if prev_end is not None and np.linalg.norm(prev_end - p0) < 1e-6:
                run += length
            else:
                run = length
            prev_end = p1 if clip[1] >= 1 - 1e-9 else None
            present |= run >= min_visible_length
            segments.append({"endpoints": [p0.tolist(), p1.tolist()], "height": pipe.height})
    n_cam = inv.R @ scene.ground_normal
    ground_pt = inv.apply(np.array([[0.0, 0.0, float(scene.ground_z(np.array(0.0), np.array(0.0)))]]))[0]
    D = -float(n_cam @ ground_pt)
    if D < 0:
        n_cam, D = -n_cam, -D
    return {"pipeline": bool(present), "segments": segments, "plane": [*n_cam.tolist(), D], "intruders": []}


def rig_scene(**kw) -> Scene:
    """The thesis rig: a 1.2 cm pipe 5 cm above the ground with a bend, a hose and a low wall."""
    return Scene(
        pipes=[
            Pipe([(-1.5, 0.0), (0.1, 0.0), (0.9, 0.35)]),
            Pipe([(-0.4, -0.3), (0.5, -0.3)], diameter=0.012, lying=True),
        ],
        boxes=[Box((0.0, 0.35), (0.5, 0.03, 0.04), 0.1), Box((-0.6, -0.55), (0.4, 0.4, 0.3))],
        **kw,
    )
