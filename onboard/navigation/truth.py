"""A "truth perception" test double: pipeline detections computed from the known route geometry.

:func:`truth_detection` clips each straight run of a known pipe centre line (world NED) to the
depth camera's view frustum and reports the visible parts in the depth camera frame exactly as
a perfect detector would (``PipelineDetection``), plus the ground plane. :class:`TruthFeed`
renders cheap frames (flat-ground depth, no RGB) with those labels, so the closed loop and the
navigator can be tested without the ray-casting simulator or the real detector.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from onboard.camera import CameraModel
from onboard.geometry import Pose
from onboard.perception.types import PipelineDetection, PipeSegment
from onboard.sources.base import Frame

__all__ = ["TruthFeed", "TruthPerception", "clip_segment_to_view", "truth_detection"]


def _frustum_planes(camera: CameraModel, margin_px: float = 0.0) -> np.ndarray:
    """Inward half-spaces ``n . p >= 0`` of the depth camera's image rectangle, ``(4, 3)``."""
    d = camera.depth
    u0, u1 = -0.5 + margin_px, d.width - 0.5 - margin_px
    v0, v1 = -0.5 + margin_px, d.height - 0.5 - margin_px
    # u = fx x / z + cx >= u0  <=>  fx x + (cx - u0) z >= 0, and so on.
    return np.array([
        [d.fx, 0.0, d.cx - u0],
        [-d.fx, 0.0, u1 - d.cx],
        [0.0, d.fy, d.cy - v0],
        [0.0, -d.fy, v1 - d.cy],
    ])


def clip_segment_to_view(a: np.ndarray, b: np.ndarray, camera: CameraModel, margin_px: float = 0.0,
                         near: float | None = None) -> tuple[np.ndarray, np.ndarray] | None:
    """Liang-Barsky clip of the 3D segment ``a``-``b`` (depth camera frame) to the image and depth range.

    The projection of a 3D segment is a segment, and the image borders are planes through the
    camera centre, so clipping against those planes (and ``min_depth <= z <= max_depth``) is
    exact. Returns the visible part or None.
    """
    a = np.asarray(a, dtype=np.float64)
    ab = np.asarray(b, dtype=np.float64) - a
    planes = [(n, 0.0) for n in _frustum_planes(camera, margin_px)]
    zmin = camera.depth.min_depth if near is None else near
    planes.append((np.array([0.0, 0.0, 1.0]), -zmin))
    planes.append((np.array([0.0, 0.0, -1.0]), camera.depth.max_depth))
    t0, t1 = 0.0, 1.0
    for n, c in planes:
        fa = float(n @ a + c)
        fd = float(n @ ab)
        if abs(fd) < 1e-15:
            if fa < 0:
                return None
            continue
        t = -fa / fd
        if fd > 0:
            t0 = max(t0, t)
        else:
            t1 = min(t1, t)
        if t0 > t1:
            return None
    return a + t0 * ab, a + t1 * ab


def truth_detection(route: np.ndarray, heights: np.ndarray | float, camera: CameraModel, camera_pose: Pose,
                    frame: int = 0, min_length: float = 0.05, ground_z: float = 0.0) -> PipelineDetection:
    """What a perfect detector reports for a pipe route seen from ``camera_pose`` (depth camera in world).

    ``route`` ``(N, 2)`` (north, east) vertices on flat ground at NED ``z = ground_z``;
    ``heights`` the centre-line height above ground (scalar or per vertex), metres. Visible
    parts shorter than ``min_length`` are dropped; endpoints are in the depth camera frame.
    """
    P = np.asarray(route, dtype=np.float64).reshape(-1, 2)
    h = np.broadcast_to(np.asarray(heights, dtype=np.float64), (len(P),))
    world = np.column_stack([P, ground_z - h])
    inv = camera_pose.inverse()
    cam = inv.apply(world)
    segs: list[PipeSegment] = []
    for i in range(len(P) - 1):
        clipped = clip_segment_to_view(cam[i], cam[i + 1], camera)
        if clipped is None:
            continue
        a, b = clipped
        if np.linalg.norm(b - a) < min_length:
            continue
        segs.append(PipeSegment(np.stack([a, b]), float(0.5 * (h[i] + h[i + 1])), 1.0))
    n_w = np.array([0.0, 0.0, -1.0])  # ground normal pointing up (towards the camera)
    n_c = camera_pose.R.T @ n_w
    D = float(n_w @ camera_pose.t + ground_z)
    plane = np.array([*n_c, D])
    if D < 0:
        plane = -plane
    return PipelineDetection(frame=frame, pipeline=bool(segs), plane=plane, segments=segs,
                             reason=None if segs else "no pipeline in view")


@dataclass
class TruthPerception:
    """Callable detector double: ``detect(frame) -> PipelineDetection`` from ``frame.pose`` and the route."""

    route: np.ndarray
    heights: np.ndarray | float
    camera: CameraModel
    min_length: float = 0.05
    min_valid_fraction: float = 0.2

    def detect(self, frame: Frame) -> PipelineDetection:
        valid = float(np.count_nonzero(frame.depth)) / max(frame.depth.size, 1)
        if valid < self.min_valid_fraction or frame.pose is None:
            return PipelineDetection(frame=frame.index, pipeline=False, reason="no valid depth")
        return truth_detection(self.route, self.heights, self.camera, frame.pose, frame.index, self.min_length)


class TruthFeed:
    """Cheap frames for a pose: flat-ground depth (metres -> raw), no RGB, truth labels.

    ``render(camera_pose, t, index)`` returns a :class:`~onboard.sources.base.Frame` whose
    ``truth`` holds ``pipeline`` and ``segments`` as the spec's ``labels.jsonl``.
    """

    def __init__(self, route: np.ndarray, heights: np.ndarray | float, camera: CameraModel,
                 min_visible_length: float = 0.3, ground_z: float = 0.0) -> None:
        self.route = np.asarray(route, dtype=np.float64)
        self.heights = heights
        self.camera = camera
        self.min_visible_length = min_visible_length
        self.ground_z = ground_z

    def render(self, camera_pose: Pose, t: float, index: int) -> Frame:
        rays = self.camera.pixel_rays.reshape(-1, 3).astype(np.float64)
        R, c = camera_pose.R, camera_pose.t
        dz = rays @ R[2]  # world z component of each ray (per unit optical depth)
        with np.errstate(divide="ignore", invalid="ignore"):
            z = (self.ground_z - c[2]) / dz
        z[~np.isfinite(z) | (z <= 0)] = 0.0
        depth = self.camera.metres_to_depth(z.reshape(self.camera.depth.height, self.camera.depth.width))
        det = truth_detection(self.route, self.heights, self.camera, camera_pose, index, 1e-3, self.ground_z)
        visible = any(s.length >= self.min_visible_length for s in det.segments)
        truth = {"frame": index, "t": t, "pipeline": visible,
                 "segments": [{"endpoints": s.endpoints.tolist(), "height": s.height} for s in det.segments],
                 "plane": None if det.plane is None else det.plane.tolist(), "intruders": []}
        return Frame(index=index, timestamp=t, depth=depth, rgb=None, pose=camera_pose, truth=truth)
