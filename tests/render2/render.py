"""Ray casting of one frame with Open3D's ``RaycastingScene`` (Embree): clean depth, label ids,
surface normals, the emitter's view (for shadows / stereo occlusion) and a shaded RGB image.

Rays: one per pixel centre, direction ``R_wc @ ((u - cx)/fx, (v - cy)/fy, 1)`` from the camera
centre, so the hit parameter ``t`` *is* the depth ``z`` (metres) of the depth camera.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import open3d as o3d

from tests.render2.camera import DOWNWARD_MOUNT, Pinhole, Profile, body_rotation
from tests.render2.scene import Scene

__all__ = ["CameraPose", "DepthPass", "camera_pose", "cast", "render_depth", "render_rgb"]

SUN_DIRECTION = np.array([0.35, -0.45, -0.82])  # NED unit vector towards the sun: high in the north-west
SUN_DIRECTION = SUN_DIRECTION / np.linalg.norm(SUN_DIRECTION)


@dataclass(frozen=True)
class CameraPose:
    """Depth camera in the world: ``p_world = R @ p_cam + t`` (NED, metres)."""

    R: np.ndarray
    t: np.ndarray

    def to_camera(self, points: np.ndarray) -> np.ndarray:
        return (np.asarray(points) - self.t) @ self.R

    def rgb(self, profile: Profile) -> CameraPose:
        """Pose of the RGB camera (``depth_to_rgb``: p_rgb = Rdr @ p_depth + tdr)."""
        Rdr, tdr = profile.depth_to_rgb_R, np.asarray(profile.depth_to_rgb_t)
        centre_in_depth = -Rdr.T @ tdr
        return CameraPose(self.R @ Rdr.T, self.t + self.R @ centre_in_depth)


def camera_pose(position: np.ndarray, rpy: np.ndarray) -> CameraPose:
    """Depth camera pose of a body at ``position`` (NED) with ``rpy`` (radians), camera at the
    body origin with the downward mount."""
    return CameraPose(body_rotation(*rpy) @ DOWNWARD_MOUNT, np.asarray(position, dtype=np.float64))


def cast(scene: Scene, origins: np.ndarray, directions: np.ndarray) -> dict[str, np.ndarray]:
    """Cast rays (``(..., 3)`` origins and directions, world) into the scene; returns ``t``
    (inf on a miss), ``id`` (label id, -1 on a miss), ``normal`` (world, unit)."""
    rc, ids = scene.raycaster()
    shape = directions.shape[:-1]
    o = np.broadcast_to(origins, directions.shape).reshape(-1, 3)
    rays = np.concatenate([o, directions.reshape(-1, 3)], axis=1).astype(np.float32)
    ans = rc.cast_rays(o3d.core.Tensor(rays))
    t = ans["t_hit"].numpy().astype(np.float64)
    gid = ans["geometry_ids"].numpy().astype(np.int64)
    gid[~np.isfinite(t)] = len(ids) - 1
    return {"t": t.reshape(shape), "id": ids[gid].reshape(shape),
            "normal": ans["primitive_normals"].numpy().astype(np.float64).reshape(shape + (3,))}


@dataclass
class DepthPass:
    """Clean depth render: ``z`` metres (0 = no surface), ``ids``, ``points`` (world),
    ``cos_incidence`` (|cos| of the angle between ray and surface normal) and
    ``emitter_visible`` (the surface point is seen from the profile's second viewpoint)."""

    z: np.ndarray
    ids: np.ndarray
    points: np.ndarray
    cos_incidence: np.ndarray
    emitter_visible: np.ndarray


def render_depth(scene: Scene, pose: CameraPose, profile: Profile) -> DepthPass:
    cam = profile.depth
    d_world = cam.ray_grid() @ pose.R.T
    hit = cast(scene, pose.t, d_world)
    z = np.where(np.isfinite(hit["t"]), hit["t"], 0.0)
    points = pose.t + d_world * z[..., None]
    unit = d_world / np.linalg.norm(d_world, axis=-1, keepdims=True)
    cos_inc = np.abs(np.sum(unit * hit["normal"], axis=-1))
    # the emitter (projector / second imager) must see the point: cast from the emitter to it
    emitter = pose.t + pose.R @ np.asarray(profile.emitter_offset)
    to_point = points - emitter
    back = cast(scene, emitter, to_point)
    dist = np.linalg.norm(to_point, axis=-1)
    seen = back["t"] * dist >= dist - 0.002  # nothing more than 2 mm in front of the point
    return DepthPass(z, np.where(z > 0, hit["id"], -1), points, cos_inc, seen & (z > 0))


def render_rgb(scene: Scene, pose: CameraPose, profile: Profile, rng: np.random.Generator,
               texture: GroundTexture) -> tuple[np.ndarray, np.ndarray]:
    """Shaded colour image (BGR uint8, as OpenCV writes it) and its label-id buffer.

    Shading: albedo (per id; the ground's modulated by :class:`GroundTexture`) x (ambient 0.35
    + 0.75 x max(0, n . sun) when the sun is not blocked), gamma 2.2, Gaussian read noise
    of 1.5 DN."""
    rp = pose.rgb(profile)
    cam: Pinhole = profile.rgb
    d_world = cam.ray_grid() @ rp.R.T
    hit = cast(scene, rp.t, d_world)
    ok = np.isfinite(hit["t"])
    points = rp.t + d_world * np.where(ok, hit["t"], 0.0)[..., None]
    n = hit["normal"]
    n = np.where((np.sum(n * d_world, axis=-1) > 0)[..., None], -n, n)  # face the camera
    lit = np.clip(np.sum(n * SUN_DIRECTION, axis=-1), 0.0, None)
    shadow = cast(scene, points + n * 1e-4, np.broadcast_to(SUN_DIRECTION, points.shape))
    lit = np.where(np.isfinite(shadow["t"]), 0.0, lit)
    albedo = scene.colour_of()[np.clip(hit["id"], 0, None)]
    ground = hit["id"] == 0
    albedo[ground] *= texture.factor(points[ground])[:, None]
    linear = albedo * (0.35 + 0.75 * lit)[..., None]
    linear[~ok] = (0.6, 0.7, 0.9)
    srgb = np.clip(linear, 0, 1) ** (1 / 2.2) * 255.0 + rng.normal(0.0, 1.5, linear.shape)
    bgr = np.clip(srgb[..., ::-1], 0, 255).astype(np.uint8)
    return bgr, np.where(ok, hit["id"], -1)


class GroundTexture:
    """Albedo factor of the ground (0.6..1.4): value noise on 4 cm and 1 cm lattices plus grain,
    fixed per scene (seeded), sampled at world (north, east)."""

    def __init__(self, rng: np.random.Generator, extent: float = 12.0):
        self.extent = extent
        self.coarse = rng.uniform(-1.0, 1.0, (int(extent / 0.04) + 2,) * 2)
        self.fine = rng.uniform(-1.0, 1.0, (int(extent / 0.01) + 2,) * 2)

    @staticmethod
    def _lookup(grid: np.ndarray, x: np.ndarray, y: np.ndarray, cell: float, extent: float) -> np.ndarray:
        gx = np.clip((x + extent / 2) / cell, 0, grid.shape[0] - 2.001)
        gy = np.clip((y + extent / 2) / cell, 0, grid.shape[1] - 2.001)
        i, j = gx.astype(int), gy.astype(int)
        fx, fy = gx - i, gy - j
        return ((grid[i, j] * (1 - fx) + grid[i + 1, j] * fx) * (1 - fy)
                + (grid[i, j + 1] * (1 - fx) + grid[i + 1, j + 1] * fx) * fy)

    def factor(self, points: np.ndarray) -> np.ndarray:
        x, y = points[:, 0], points[:, 1]
        v = 0.22 * self._lookup(self.coarse, x, y, 0.04, self.extent) + 0.12 * self._lookup(self.fine, x, y, 0.01, self.extent)
        return 1.0 + v + 0.05 * np.sin(40.0 * x) * np.sin(37.0 * y + 1.3)

