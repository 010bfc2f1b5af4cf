"""Synthetic RGB-D frames for link tests and benchmarks when no simulator recording is at hand.

The scene is what the link has to carry in flight: the downward camera about 1.5 m above an
undulating, slightly tilted ground, a 1.2 cm pipe 5 cm above it (thesis test rig), a couple of
box-shaped intruders, Kinect-like depth noise (sigma = 1.425e-3 z^2 m, Khoshelham & Elberink
2012) quantised to the raw unit, hole blobs and shadows at height steps, and a multi-octave
colour texture mapped onto the ground so that JPEG sizes are those of real aerial imagery
rather than of flat colour. It is a frame source (``camera``, ``__iter__``, ``close``).
"""

from __future__ import annotations

from collections.abc import Iterator

import cv2
import numpy as np

from onboard.camera import CameraModel, DepthIntrinsics, Extrinsics, Intrinsics
from onboard.geometry import Pose, rotation_rpy
from onboard.sources.base import Frame

__all__ = ["SyntheticFlight", "synthetic_camera"]

_TEX_RES = 0.004  # metres per texel
_TEX_SIZE = 2048


def synthetic_camera(width: int = 640, height: int = 480) -> CameraModel:
    """The spec's example calibration (Kinect-like, millimetre depth), scaled to ``width``."""
    s = width / 640.0
    return CameraModel(
        depth=DepthIntrinsics(width, height, 570.3 * s, 570.3 * s, (width - 1) / 2, (height - 1) / 2, 1000.0, 0.5, 4.0),
        rgb=Intrinsics(width, height, 525.0 * s, 525.0 * s, (width - 1) / 2, (height - 1) / 2),
        depth_to_rgb=Extrinsics(np.eye(3), np.array([0.025, 0.0, 0.0])),
    )


def _periodic_noise(rng: np.random.Generator, size: int, beta: float) -> np.ndarray:
    """Tileable noise with a 1/f^beta amplitude spectrum, scaled to 0..1 (float32)."""
    white = rng.standard_normal((size, size)).astype(np.float32)
    spec = np.fft.rfft2(white)
    fy = np.fft.fftfreq(size)[:, None]
    fx = np.fft.rfftfreq(size)[None, :]
    f = np.sqrt(fx * fx + fy * fy)
    f[0, 0] = 1.0
    out = np.fft.irfft2(spec / f**beta, s=(size, size)).astype(np.float32)
    out -= out.min()
    out /= out.max() + 1e-9
    return out


def _texture(rng: np.random.Generator) -> np.ndarray:
    """Tileable ground colour texture (BGR uint8): grass and soil patches with fine detail."""
    fine = _periodic_noise(rng, _TEX_SIZE, 0.8)
    mix = np.clip((_periodic_noise(rng, _TEX_SIZE, 2.2) - 0.5) * 5 + 0.5, 0, 1)[..., None]
    grass = np.array([40, 125, 70], np.float32)
    soil = np.array([70, 100, 140], np.float32)
    base = grass * mix + soil * (1 - mix)
    tex = base * (0.35 + 1.3 * fine[..., None])
    return np.clip(tex, 0, 255).astype(np.uint8)


class SyntheticFlight:
    """A straight flight along a pipeline at ``speed`` m/s, ``frames`` frames at ``fps``.

    Poses are those of the depth camera in a world frame (x forward along the flight, z up).
    """

    def __init__(
        self,
        camera: CameraModel | None = None,
        frames: int = 100,
        fps: float = 30.0,
        seed: int = 0,
        altitude: float = 1.5,
        speed: float = 0.3,
        hole_fraction: float = 0.01,
    ):
        self.camera = camera or synthetic_camera()
        self.frames = frames
        self.fps = fps
        self.altitude = altitude
        self.speed = speed
        self.hole_fraction = hole_fraction
        self.seed = seed
        rng = np.random.default_rng(seed)
        self._tex = _texture(rng)
        self._boxes = [  # (x0, x1, y0, y1, height, BGR)
            (1.2, 1.32, 0.18, 0.25, 0.06, (30, 160, 230)),
            (2.6, 2.75, -0.3, -0.2, 0.05, (200, 60, 40)),
            (4.0, 4.1, 0.05, 0.16, 0.07, (20, 20, 200)),
        ]
        d = self.camera.depth
        r = self.camera.rgb
        self._rays_d = self._rays(d)
        self._rays_r = self._rays(r)

    @staticmethod
    def _rays(intr: Intrinsics) -> np.ndarray:
        u, v = np.meshgrid(np.arange(intr.width, dtype=np.float32), np.arange(intr.height, dtype=np.float32))
        return np.stack([(u - intr.cx) / intr.fx, (v - intr.cy) / intr.fy, np.ones_like(u)], -1)

    def close(self) -> None:
        pass

    def __len__(self) -> int:
        return self.frames

    # ------------------------------------------------------------------ scene
    def _pipe_y(self, x: np.ndarray) -> np.ndarray:
        return np.float32(0.08) * np.sin(x / np.float32(2.5))

    def _height(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Terrain height (m) and object id (0 ground, 1 pipe, 2.. boxes) at world (x, y)."""
        h = np.float32(0.012) * np.sin(x * np.float32(1.7) + np.float32(0.3)) * np.cos(y * np.float32(2.3))
        h += np.float32(0.006) * np.sin(x * np.float32(5.1) + y * np.float32(3.7))
        obj = np.zeros(x.shape, np.uint8)
        dist = np.abs(y - self._pipe_y(x).astype(np.float32))
        rad = np.float32(0.006)
        on_pipe = dist < rad
        top = np.float32(0.05) + np.sqrt(np.maximum(rad * rad - dist[on_pipe] ** 2, 0))
        h[on_pipe] = np.maximum(h[on_pipe], top)
        obj[on_pipe] = 1
        for i, (x0, x1, y0, y1, bh, _) in enumerate(self._boxes):
            inside = (x >= x0) & (x <= x1) & (y >= y0) & (y <= y1)
            h[inside] = np.maximum(h[inside], np.float32(bh))
            obj[inside] = 2 + i
        return h, obj

    def _pose(self, i: int) -> Pose:
        t = i / self.fps
        roll = np.deg2rad(3.0) * np.sin(t * 1.3)
        pitch = np.deg2rad(4.0) * np.sin(t * 0.9 + 1.0)
        yaw = 0.05 * np.sin(t * 0.5)
        base = np.array([[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])  # down-looking, top = forward
        R = rotation_rpy(roll, pitch, yaw) @ base
        c = np.array([self.speed * t, self._pipe_y(np.array(self.speed * t)) - 0.15, self.altitude])
        return Pose.from_matrix(R, c)

    def _cast(self, rays: np.ndarray, pose: Pose) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Camera z-depth (m), world x, y and object id of the surface seen along each ray."""
        R = pose.R.astype(np.float32)
        d = rays @ R.T
        cz = np.float32(pose.t[2])
        inv = 1.0 / np.maximum(-d[..., 2], np.float32(1e-3))
        t = cz * inv
        tx, ty = np.float32(pose.t[0]), np.float32(pose.t[1])
        x = tx + t * d[..., 0]
        y = ty + t * d[..., 1]
        h, _ = self._height(x, y)
        t = (cz - h) * inv  # one fixed-point step: the surface is nearly flat
        x = tx + t * d[..., 0]
        y = ty + t * d[..., 1]
        _, obj = self._height(x, y)
        return t, x, y, obj

    def render(self, i: int) -> Frame:
        """Frame ``i`` (deterministic for a given seed)."""
        rng = np.random.default_rng((self.seed, i))
        pose = self._pose(i)
        cam = self.camera
        z, _, _, obj = self._cast(self._rays_d, pose)
        z = z + rng.standard_normal(z.shape, dtype=np.float32) * (1.425e-3 * z * z)
        raw = cam.metres_to_depth(z)
        # holes: shadow next to height steps, blobs of dropouts, out of range
        edges = cv2.morphologyEx(obj, cv2.MORPH_GRADIENT, np.ones((3, 3), np.uint8)) > 0
        shadow = cv2.dilate(edges.astype(np.uint8), np.ones((1, 4), np.uint8), anchor=(0, 0)) > 0
        blobs = cv2.resize(rng.random((48, 64), dtype=np.float32), (z.shape[1], z.shape[0]), interpolation=cv2.INTER_LINEAR)
        raw[shadow | (blobs < self.hole_fraction * 4) | (z > cam.depth.max_depth) | (z < cam.depth.min_depth)] = 0
        # colour: texture lookup of the ground point seen by each RGB pixel
        _, xr, yr, objr = self._cast(self._rays_r, pose)
        mx = np.mod(xr * np.float32(1 / _TEX_RES), np.float32(_TEX_SIZE))
        my = np.mod(yr * np.float32(1 / _TEX_RES), np.float32(_TEX_SIZE))
        rgb = cv2.remap(self._tex, mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_WRAP)
        rgb[objr == 1] = (150, 170, 175)
        for k, box in enumerate(self._boxes):
            rgb[objr == 2 + k] = box[5]
        return Frame(index=i, timestamp=i / self.fps, depth=raw, rgb=rgb, pose=pose, meta={"synthetic": True})

    def __iter__(self) -> Iterator[Frame]:
        for i in range(self.frames):
            yield self.render(i)
