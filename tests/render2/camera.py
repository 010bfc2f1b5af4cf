"""Camera models of the second renderer: pinhole intrinsics, sensor profiles, poses.

Written for this package alone (nothing from ``onboard.camera`` or ``onboard.sim``): the
renderer must not share a line of camera code with the things it tests.

Frames:

- world: NED (x north, y east, z down), metres; the ground is near z = 0, the camera above
  it at negative z;
- body: FRD (x forward, y right, z down);
- camera: OpenCV optical frame (x right, y down, z along the optical axis), metres.

The depth camera is mounted looking straight down with the image top towards the front,
``camera_to_body`` = :data:`DOWNWARD_MOUNT` (the dataset spec's default).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = ["DOWNWARD_MOUNT", "PROFILES", "Pinhole", "Profile", "body_rotation", "quaternion_xyzw", "rotation_xyz"]

#: depth camera -> body (FRD): camera x = body right, camera y = body backward, camera z = body down.
DOWNWARD_MOUNT = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])


@dataclass(frozen=True)
class Pinhole:
    """Undistorted pinhole camera, pixels; pixel (u, v) has its centre at integer u, v."""

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float

    def ray_grid(self) -> np.ndarray:
        """``(H, W, 3)`` ray directions through the pixel centres (:meth:`rays`)."""
        return self.rays(np.arange(self.width), np.arange(self.height))

    def rays(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``(len(v), len(u), 3)`` directions ``((u - cx)/fx, (v - cy)/fy, 1)`` (camera frame) for
        pixel columns ``u`` and rows ``v`` (which may lie outside the image): a hit at ray
        parameter ``t`` has depth ``z = t``."""
        grid = np.empty((len(v), len(u), 3))
        grid[..., 0] = ((np.asarray(u, dtype=np.float64) - self.cx) / self.fx)[None, :]
        grid[..., 1] = ((np.asarray(v, dtype=np.float64) - self.cy) / self.fy)[:, None]
        grid[..., 2] = 1.0
        return grid

    def project(self, points: np.ndarray) -> np.ndarray:
        """``(N, 3)`` camera-frame points -> ``(N, 2)`` pixel coordinates (NaN behind the camera)."""
        p = np.asarray(points, dtype=np.float64)
        z = np.where(p[:, 2] > 1e-9, p[:, 2], np.nan)
        return np.stack([self.fx * p[:, 0] / z + self.cx, self.fy * p[:, 1] / z + self.cy], axis=1)

    def inside(self, uv: np.ndarray, margin: float = 0.0) -> np.ndarray:
        """Mask of pixel coordinates that fall on the image (pixel squares, edges at -0.5 and W-0.5)."""
        u, v = uv[:, 0], uv[:, 1]
        with np.errstate(invalid="ignore"):
            return ((u >= -0.5 + margin) & (u < self.width - 0.5 - margin)
                    & (v >= -0.5 + margin) & (v < self.height - 0.5 - margin))

    def to_json(self) -> dict[str, Any]:
        return {"width": self.width, "height": self.height, "fx": self.fx, "fy": self.fy, "cx": self.cx, "cy": self.cy}


@dataclass(frozen=True)
class Profile:
    """One RGB-D sensor: both cameras, the depth encoding and the noise model's parameters.

    ``emitter_offset``: position of the second viewpoint that decides depth validity, in the
    depth camera frame (metres): the IR projector of a structured-light camera or the second
    imager of a stereo camera. ``baseline`` = its distance, used for disparity.
    """

    name: str
    depth: Pinhole
    rgb: Pinhole
    depth_scale: float
    min_depth: float
    max_depth: float
    noise: str  # "structured" (Kinect v1 style) or "stereo" (RealSense D4xx style)
    emitter_offset: tuple[float, float, float]
    depth_to_rgb_rpy_deg: tuple[float, float, float] = (0.0, 0.0, 0.0)
    depth_to_rgb_t: tuple[float, float, float] = (0.025, 0.0, 0.0)
    params: dict[str, float] = field(default_factory=dict)

    @property
    def baseline(self) -> float:
        return float(np.linalg.norm(self.emitter_offset))

    @property
    def depth_to_rgb_R(self) -> np.ndarray:  # noqa: N802 - the spec's name
        return rotation_xyz(*(math.radians(a) for a in self.depth_to_rgb_rpy_deg))

    def camera_json(self) -> dict[str, Any]:
        """The ``camera.json`` object of the dataset spec."""
        depth = self.depth.to_json() | {"depth_scale": self.depth_scale, "min_depth": self.min_depth,
                                        "max_depth": self.max_depth}
        return {
            "depth": depth,
            "rgb": self.rgb.to_json(),
            "depth_to_rgb": {"R": np.round(self.depth_to_rgb_R, 9).tolist(), "t": list(self.depth_to_rgb_t)},
            "camera_to_body": {"R": DOWNWARD_MOUNT.tolist(), "t": [0.0, 0.0, 0.0]},
        }


def rotation_xyz(rx: float, ry: float, rz: float) -> np.ndarray:
    """Rotation matrix ``Rz(rz) @ Ry(ry) @ Rx(rx)`` (radians)."""
    cx, sx, cy, sy, cz, sz = math.cos(rx), math.sin(rx), math.cos(ry), math.sin(ry), math.cos(rz), math.sin(rz)
    Rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    Rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def body_rotation(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Body (FRD) -> world (NED) rotation from aerospace Euler angles (ZYX, radians)."""
    return rotation_xyz(roll, pitch, yaw)


def quaternion_xyzw(R: np.ndarray) -> np.ndarray:
    """Unit quaternion ``[qx, qy, qz, qw]`` (TUM order, qw >= 0) of a rotation matrix."""
    m = np.asarray(R, dtype=np.float64)
    tr = float(np.trace(m))
    if tr > 0:
        s = 2.0 * math.sqrt(tr + 1.0)
        q = [(m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, 0.25 * s]
    else:
        i = int(np.argmax(np.diag(m)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * math.sqrt(max(1.0 + m[i, i] - m[j, j] - m[k, k], 1e-12))
        q = [0.0, 0.0, 0.0, (m[k, j] - m[j, k]) / s]
        q[i] = 0.25 * s
        q[j] = (m[j, i] + m[i, j]) / s
        q[k] = (m[k, i] + m[i, k]) / s
    q = np.asarray(q)
    q /= np.linalg.norm(q)
    return -q if q[3] < 0 else q


#: Sensor profiles. Noise parameters (see :mod:`tests.render2.noise`):
#: structured light -- disparity noise ``sigma_disp`` px (white) + ``sigma_disp_corr`` px
#: (correlated over ``corr_px``), disparity steps of ``disp_step`` px, background pixels next to a
#: disparity jump above ``jump_px`` dropped with probability ``edge_drop``; stereo -- sub-pixel
#: noise ``sigma_disp`` px, steps ``disp_step`` px, foreground fattening of ``fatten_px`` px with
#: probability ``edge_fatten``, a smooth bias of ``bias_disp`` px; both -- random holes.
PROFILES: dict[str, Profile] = {
    # Kinect v1 / TUM-style: VGA, f ~ 525 px, depth in 1/5000 m, projector 7.5 cm to the right.
    "kinect": Profile(
        name="kinect",
        depth=Pinhole(640, 480, 522.4, 521.9, 316.8, 243.1),
        rgb=Pinhole(640, 480, 528.2, 527.6, 321.9, 238.4),
        depth_scale=5000.0, min_depth=0.5, max_depth=4.0, noise="structured",
        emitter_offset=(0.075, 0.0, 0.0),
        depth_to_rgb_rpy_deg=(0.25, -0.3, 0.15), depth_to_rgb_t=(0.0252, -0.0004, 0.0011),
        params={"sigma_disp": 0.06, "sigma_disp_corr": 0.03, "corr_px": 4.0, "disp_step": 0.125,
                "jump_px": 1.2, "edge_drop": 0.6, "hole_rate": 0.0006, "grazing_deg": 78.0},
    ),
    # RealSense D435-style: 848x480, f ~ 420 px, millimetres, right imager 5 cm to the right.
    "d435": Profile(
        name="d435",
        depth=Pinhole(848, 480, 421.3, 421.3, 425.6, 238.2),
        rgb=Pinhole(640, 480, 607.5, 607.1, 322.3, 241.0),
        depth_scale=1000.0, min_depth=0.28, max_depth=3.0, noise="stereo",
        emitter_offset=(0.050, 0.0, 0.0),
        depth_to_rgb_rpy_deg=(-0.2, 0.35, -0.1), depth_to_rgb_t=(0.0148, 0.0001, 0.0003),
        params={"sigma_disp": 0.08, "disp_step": 1.0 / 32.0, "fatten_px": 1.0, "edge_fatten": 0.5,
                "jump_px": 1.0, "bias_disp": 0.03, "corr_px": 40.0, "hole_rate": 0.0012, "grazing_deg": 80.0},
    ),
    # ASUS Xtion at QVGA: 320x240, f ~ 285 px, millimetres, structured light.
    "xtion-qvga": Profile(
        name="xtion-qvga",
        depth=Pinhole(320, 240, 286.2, 285.7, 160.9, 118.6),
        rgb=Pinhole(640, 480, 539.1, 538.6, 317.2, 243.9),
        depth_scale=1000.0, min_depth=0.5, max_depth=3.5, noise="structured",
        emitter_offset=(0.075, 0.0, 0.0),
        depth_to_rgb_rpy_deg=(0.1, 0.2, -0.25), depth_to_rgb_t=(0.0250, 0.0002, -0.0008),
        params={"sigma_disp": 0.05, "sigma_disp_corr": 0.03, "corr_px": 3.0, "disp_step": 0.125,
                "jump_px": 1.2, "edge_drop": 0.5, "hole_rate": 0.0008, "grazing_deg": 78.0},
    ),
}
