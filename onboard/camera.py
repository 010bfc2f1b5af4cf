"""Pinhole RGB-D camera model loaded from ``camera.json`` (see ``docs/rgbd-dataset.md``).

Frames are OpenCV optical frames: x right, y down, z along the optical axis, metres.

The thesis (4.3.2.1) back-projects every pixel through a 4x4 homogeneous matrix product;
here the per-pixel rays ``((u - cx) / fx, (v - cy) / fy, 1)`` are computed once per camera
and a depth image becomes a point cloud with two broadcast multiplications, which is what
keeps the step well under 2 ms for a 640x480 frame (``make bench``).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

__all__ = [
    "CalibrationError",
    "CameraModel",
    "DepthIntrinsics",
    "Extrinsics",
    "Intrinsics",
    "load_camera",
]

DEFAULT_CAMERA_TO_BODY = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])


class CalibrationError(ValueError):
    """A calibration file is missing, malformed or does not match the images."""


@dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics of one camera, pixels."""

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float

    def scaled(self, factor: float) -> Intrinsics:
        """Intrinsics of the same camera with the image resized by ``factor``."""
        return Intrinsics(
            width=int(round(self.width * factor)),
            height=int(round(self.height * factor)),
            fx=self.fx * factor,
            fy=self.fy * factor,
            cx=(self.cx + 0.5) * factor - 0.5,
            cy=(self.cy + 0.5) * factor - 0.5,
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "width": self.width,
            "height": self.height,
            "fx": self.fx,
            "fy": self.fy,
            "cx": self.cx,
            "cy": self.cy,
        }


@dataclass(frozen=True)
class DepthIntrinsics(Intrinsics):
    """Depth camera intrinsics plus the raw-unit scale and the valid range, metres."""

    depth_scale: float = 1000.0
    min_depth: float = 0.5
    max_depth: float = 4.0

    def to_dict(self) -> dict[str, Any]:
        d = super().to_dict()
        d.update(depth_scale=self.depth_scale, min_depth=self.min_depth, max_depth=self.max_depth)
        return d


@dataclass(frozen=True)
class Extrinsics:
    """Rigid transform ``p_to = R @ p_from + t``, metres."""

    R: np.ndarray = field(default_factory=lambda: np.eye(3))
    t: np.ndarray = field(default_factory=lambda: np.zeros(3))

    def __post_init__(self) -> None:
        object.__setattr__(self, "R", np.asarray(self.R, dtype=np.float64).reshape(3, 3))
        object.__setattr__(self, "t", np.asarray(self.t, dtype=np.float64).reshape(3))

    def apply(self, points: np.ndarray) -> np.ndarray:
        """Transform ``(N, 3)`` points; returns float32 ``(N, 3)``."""
        pts = np.asarray(points, dtype=np.float32).reshape(-1, 3)
        return (pts @ self.R.T.astype(np.float32) + self.t.astype(np.float32)).astype(np.float32)

    def inverse(self) -> Extrinsics:
        return Extrinsics(self.R.T, -self.R.T @ self.t)

    def to_dict(self) -> dict[str, Any]:
        return {"R": self.R.tolist(), "t": self.t.tolist()}


@dataclass(frozen=True, eq=False)
class CameraModel:
    """An RGB-D sensor: depth and RGB intrinsics, depth->RGB and camera->body extrinsics."""

    depth: DepthIntrinsics
    rgb: Intrinsics
    depth_to_rgb: Extrinsics = field(default_factory=Extrinsics)
    camera_to_body: Extrinsics = field(default_factory=lambda: Extrinsics(DEFAULT_CAMERA_TO_BODY))

    # ------------------------------------------------------------------ loading
    @classmethod
    def from_dict(cls, data: dict[str, Any], source: str = "camera.json") -> CameraModel:
        """Build from the parsed ``camera.json``; raises :class:`CalibrationError`."""
        try:
            d = data["depth"]
            r = data.get("rgb", d)
            depth = DepthIntrinsics(
                width=int(d["width"]),
                height=int(d["height"]),
                fx=float(d["fx"]),
                fy=float(d["fy"]),
                cx=float(d["cx"]),
                cy=float(d["cy"]),
                depth_scale=float(d.get("depth_scale", 1000.0)),
                min_depth=float(d.get("min_depth", 0.0)),
                max_depth=float(d.get("max_depth", 1e9)),
            )
            rgb = Intrinsics(
                width=int(r["width"]),
                height=int(r["height"]),
                fx=float(r["fx"]),
                fy=float(r["fy"]),
                cx=float(r["cx"]),
                cy=float(r["cy"]),
            )
            d2r = data.get("depth_to_rgb") or {}
            c2b = data.get("camera_to_body") or {}
            depth_to_rgb = Extrinsics(d2r.get("R", np.eye(3)), d2r.get("t", np.zeros(3)))
            camera_to_body = Extrinsics(c2b.get("R", DEFAULT_CAMERA_TO_BODY), c2b.get("t", np.zeros(3)))
        except (KeyError, TypeError, ValueError) as exc:
            raise CalibrationError(f"{source}: malformed calibration ({type(exc).__name__}: {exc})") from exc
        for name, intr in (("depth", depth), ("rgb", rgb)):
            if intr.width <= 0 or intr.height <= 0 or intr.fx <= 0 or intr.fy <= 0:
                raise CalibrationError(f"{source}: {name} intrinsics must have positive size and focal length")
        if depth.depth_scale <= 0:
            raise CalibrationError(f"{source}: depth_scale must be > 0, got {depth.depth_scale}")
        if depth.max_depth <= depth.min_depth:
            raise CalibrationError(f"{source}: max_depth must exceed min_depth")
        for name, ext in (("depth_to_rgb", depth_to_rgb), ("camera_to_body", camera_to_body)):
            if not np.allclose(ext.R @ ext.R.T, np.eye(3), atol=1e-3) or np.linalg.det(ext.R) < 0:
                raise CalibrationError(f"{source}: {name}.R is not a rotation matrix")
        return cls(depth=depth, rgb=rgb, depth_to_rgb=depth_to_rgb, camera_to_body=camera_to_body)

    def to_dict(self) -> dict[str, Any]:
        return {
            "depth": self.depth.to_dict(),
            "rgb": self.rgb.to_dict(),
            "depth_to_rgb": self.depth_to_rgb.to_dict(),
            "camera_to_body": self.camera_to_body.to_dict(),
        }

    def save(self, path: str | Path) -> None:
        Path(path).write_text(json.dumps(self.to_dict(), indent=2) + "\n")

    # ------------------------------------------------------------ depth units
    def depth_to_metres(self, raw: np.ndarray) -> np.ndarray:
        """Raw uint16 depth -> float32 metres; 0 where invalid or outside [min, max]."""
        z = raw.astype(np.float32) * np.float32(1.0 / self.depth.depth_scale)
        z[(z < self.depth.min_depth) | (z > self.depth.max_depth)] = 0.0
        return z

    def metres_to_depth(self, z: np.ndarray) -> np.ndarray:
        """float metres -> raw uint16 (0 = no reading; NaN and out-of-range become 0)."""
        z = np.nan_to_num(np.asarray(z, dtype=np.float64), nan=0.0, posinf=0.0, neginf=0.0)
        raw = np.rint(z * self.depth.depth_scale)
        raw[(raw < 0) | (raw > 65535)] = 0
        return raw.astype(np.uint16)

    # --------------------------------------------------------- back-projection
    @cached_property
    def _rays(self) -> tuple[np.ndarray, np.ndarray]:
        d = self.depth
        xr = ((np.arange(d.width, dtype=np.float32) - np.float32(d.cx)) / np.float32(d.fx)).astype(np.float32)
        yr = ((np.arange(d.height, dtype=np.float32) - np.float32(d.cy)) / np.float32(d.fy)).astype(np.float32)
        return xr, yr

    @cached_property
    def pixel_rays(self) -> np.ndarray:
        """``(H, W, 3)`` float32 rays with z = 1 for every depth pixel (cached)."""
        xr, yr = self._rays
        rays = np.ones((self.depth.height, self.depth.width, 3), dtype=np.float32)
        rays[..., 0] = xr[None, :]
        rays[..., 1] = yr[:, None]
        return rays

    def check_depth_shape(self, depth: np.ndarray, source: str = "depth image") -> None:
        """Raise :class:`CalibrationError` if ``depth`` is not ``(height, width)``."""
        want = (self.depth.height, self.depth.width)
        if depth.ndim != 2 or depth.shape != want:
            raise CalibrationError(
                f"{source}: image is {'x'.join(map(str, depth.shape[::-1]))}, "
                f"camera.json says depth is {want[1]}x{want[0]}"
            )

    def organized_points(self, z: np.ndarray) -> np.ndarray:
        """Depth in metres ``(H, W)`` -> organised cloud ``(H, W, 3)`` float32, depth camera frame."""
        self.check_depth_shape(z)
        z = np.asarray(z, dtype=np.float32)
        xr, yr = self._rays
        out = np.empty(z.shape + (3,), dtype=np.float32)
        np.multiply(z, xr[None, :], out=out[..., 0])
        np.multiply(z, yr[:, None], out=out[..., 1])
        out[..., 2] = z
        return out

    def backproject(
        self, z: np.ndarray, mask: np.ndarray | None = None, return_index: bool = False
    ) -> np.ndarray | tuple[np.ndarray, np.ndarray]:
        """Depth in metres ``(H, W)`` -> ``(N, 3)`` float32 points of valid pixels, depth camera frame.

        ``mask`` (bool ``(H, W)``) restricts the pixels further. With ``return_index`` also
        returns the flat pixel indices ``v * W + u`` (int64) of the points.
        """
        self.check_depth_shape(z)
        zf = np.asarray(z, dtype=np.float32).reshape(-1)
        valid = zf > 0
        if mask is not None:
            valid &= np.asarray(mask, dtype=bool).reshape(-1)
        zz = zf[valid]
        xr, yr = self._flat_rays
        pts = np.empty((zz.size, 3), dtype=np.float32)
        np.multiply(xr[valid], zz, out=pts[:, 0])
        np.multiply(yr[valid], zz, out=pts[:, 1])
        pts[:, 2] = zz
        if return_index:
            return pts, np.flatnonzero(valid)
        return pts

    @cached_property
    def _flat_rays(self) -> tuple[np.ndarray, np.ndarray]:
        xr, yr = self._rays
        return np.tile(xr, self.depth.height), np.repeat(yr, self.depth.width)

    # -------------------------------------------------------------- projection
    @staticmethod
    def project(points: np.ndarray, intr: Intrinsics) -> np.ndarray:
        """``(N, 3)`` points in that camera's frame -> ``(N, 2)`` float pixel coordinates (u, v).

        Points at or behind the camera (z <= 0) give NaN.
        """
        p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        z = p[:, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            u = intr.fx * p[:, 0] / z + intr.cx
            v = intr.fy * p[:, 1] / z + intr.cy
        uv = np.stack([u, v], axis=1)
        uv[z <= 0] = np.nan
        return uv

    def project_depth(self, points: np.ndarray) -> np.ndarray:
        """Depth-camera points -> depth pixels ``(N, 2)``."""
        return self.project(points, self.depth)

    def project_to_rgb(self, points: np.ndarray) -> np.ndarray:
        """Depth-camera points -> RGB pixels ``(N, 2)`` through ``depth_to_rgb`` (thesis Eq. 5-4)."""
        return self.project(self.depth_to_rgb.apply(points), self.rgb)


def load_camera(path: str | Path) -> CameraModel:
    """Read ``camera.json``; raises :class:`CalibrationError` naming the file on any problem."""
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except FileNotFoundError as exc:
        raise CalibrationError(f"{path}: calibration file not found") from exc
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise CalibrationError(f"{path}: cannot read calibration ({exc})") from exc
    if not isinstance(data, dict):
        raise CalibrationError(f"{path}: calibration must be a JSON object")
    return CameraModel.from_dict(data, source=str(path))
