"""Vision-only state estimate (thesis 7.5.2): height, attitude and pipe-relative position from one frame.

Inputs are what the pipeline detector reports for a depth frame: the fitted ground plane
``[A, B, C, D]`` (depth camera frame, OpenCV optical axes, unit normal towards the camera,
D > 0) and the visible pipe segments (endpoints in the depth camera frame, metres), plus the
camera-to-body extrinsics of ``camera.json`` (body FRD: x forward, y right, z down).

The **ground frame** G is built from them: ``z_G`` is the plane normal pointing down (into
the ground), ``x_G`` the pipe direction projected onto the plane and oriented towards the
vehicle's front (without a pipe: the body x axis projected onto the plane), ``y_G = z_G x
x_G`` (to the right of the pipe, looking along it). The estimate is the body attitude in G
as aerospace ZYX Euler angles -- roll and pitch relative to the ground plane (they depend on
the normal only, not on ``x_G``) and yaw relative to the pipeline -- and the body origin's
position in G relative to the pipe:

- ``height``: distance of the body origin from the ground plane (the navigator's ``_agl``);
- ``cross``: signed lateral distance of the body origin's ground foot point from the pipe's
  centre line (projected onto the plane), positive when the vehicle is right of the pipe --
  the thesis's cross-follow distance ``d_cf`` (the navigator flies ``R`` to the right);
- ``along``: the forward-follow distance ``d_ff`` of thesis 7.5.2.1: from the foot point to the
  forward endpoint ``EP_f`` of the segment, along ``x_G`` (the forward endpoint is often the
  image border, where the visible pipe is clipped); ``behind`` the same for ``EP_b``.

The thesis (6.3, 7.5.2.2-7.5.2.4) measures these "relative to the camera frame" without
stating the construction; the ground frame above is ours and makes every quantity
independent of the camera mount (camera_to_body). Vision alone cannot see gravity, so roll
and pitch are relative to the ground, which differs from the level attitude by the local
slope; the evaluator scores both.

Pure numpy; angles in radians, lengths in metres.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from onboard.camera import Extrinsics

__all__ = ["VisionState", "euler_zyx", "ground_frame", "pick_segment", "vision_state"]


@dataclass
class VisionState:
    """One frame's estimate (see the module docstring); pipe-relative fields are NaN without a pipe.

    ``segment`` is the index of the detection segment used (None without one); ``forward_end``
    the forward endpoint in the body frame (m), for matching against the truth.
    """

    height: float
    roll: float
    pitch: float
    yaw: float = math.nan
    cross: float = math.nan
    along: float = math.nan
    behind: float = math.nan
    segment: int | None = None
    direction_body: np.ndarray | None = None  # pipe direction x_G in the body frame

    def as_row(self) -> dict[str, float]:
        return {"height": self.height, "roll": self.roll, "pitch": self.pitch, "yaw": self.yaw,
                "cross": self.cross, "along": self.along, "behind": self.behind}


def euler_zyx(R: np.ndarray) -> tuple[float, float, float]:
    """(roll, pitch, yaw) rad of a rotation ``R = Rz(yaw) Ry(pitch) Rx(roll)`` (child -> parent)."""
    pitch = -math.asin(float(np.clip(R[2, 0], -1.0, 1.0)))
    return math.atan2(float(R[2, 1]), float(R[2, 2])), pitch, math.atan2(float(R[1, 0]), float(R[0, 0]))


def plane_in_body(plane: np.ndarray, camera_to_body: Extrinsics) -> tuple[np.ndarray, float]:
    """The camera-frame plane ``n.p + D = 0`` in the body frame: ``(n_b, D_b)``, ``D_b`` = height (m)."""
    n_c = np.asarray(plane[:3], dtype=np.float64)
    n_c = n_c / np.linalg.norm(n_c)
    n_b = camera_to_body.R @ n_c
    d_b = float(plane[3]) / float(np.linalg.norm(plane[:3])) - float(n_b @ camera_to_body.t)
    return n_b, d_b


def ground_frame(n_b: np.ndarray, direction: np.ndarray | None) -> np.ndarray:
    """``R_bG`` (3x3, columns x_G, y_G, z_G in the body frame) from the up normal ``n_b`` and a direction.

    ``direction`` (body frame) is projected onto the plane and flipped to point forward; None
    (or a direction along the normal) uses the body x axis.
    """
    z = -np.asarray(n_b, dtype=np.float64)
    x = np.array([1.0, 0.0, 0.0]) if direction is None else np.asarray(direction, dtype=np.float64)
    x = x - (x @ z) * z
    if np.linalg.norm(x) < 1e-9:
        x = np.array([1.0, 0.0, 0.0]) - z[0] * z
    x = x / np.linalg.norm(x)
    if x[0] < 0:
        x = -x
    y = np.cross(z, x)
    return np.column_stack([x, y, z])


def _project(points: np.ndarray, n_b: np.ndarray, d_b: float) -> np.ndarray:
    """Orthogonal projection of body-frame points ``(N, 3)`` onto the plane ``n_b.p + d_b = 0``."""
    return points - (points @ n_b + d_b)[:, None] * n_b[None, :]


def pick_segment(ends_body: list[np.ndarray], n_b: np.ndarray, d_b: float) -> int | None:
    """Index of the segment whose (projected) centre line passes closest to the body's foot point.

    That is the stretch the vehicle is following (near a bend two are in view); ties go to
    the longer one. ``ends_body``: ``(2, 3)`` endpoint pairs in the body frame.
    """
    if not ends_body:
        return None
    foot = -d_b * n_b
    best, best_key = None, (math.inf, 0.0)
    for i, e in enumerate(ends_body):
        p = _project(e, n_b, d_b)
        ab = p[1] - p[0]
        L = float(np.linalg.norm(ab))
        if L < 1e-6:
            continue
        s = float(np.clip((foot - p[0]) @ ab / (L * L), 0.0, 1.0))
        dist = float(np.linalg.norm(p[0] + s * ab - foot))
        key = (round(dist, 4), -L)
        if key < best_key:
            best, best_key = i, key
    return best


def vision_state(plane: np.ndarray | None, segments: list[np.ndarray], camera_to_body: Extrinsics,
                 segment: int | None = None) -> VisionState | None:
    """The estimate from a plane and segment endpoint pairs ``(2, 3)`` (depth camera frame), or None.

    None when there is no plane. ``segment`` forces which segment is the pipe (default
    :func:`pick_segment`).
    """
    if plane is None or len(plane) != 4 or not np.all(np.isfinite(plane)) or np.linalg.norm(plane[:3]) < 1e-9:
        return None
    n_b, d_b = plane_in_body(np.asarray(plane, dtype=np.float64), camera_to_body)
    ends = [np.asarray(s, dtype=np.float64).reshape(2, 3) @ camera_to_body.R.T + camera_to_body.t
            for s in segments]
    ends = [e for e in ends if np.all(np.isfinite(e))]
    k = pick_segment(ends, n_b, d_b) if segment is None else segment
    if k is None:
        roll, pitch, _ = euler_zyx(ground_frame(n_b, None).T)
        return VisionState(d_b, roll, pitch)
    p = _project(ends[k], n_b, d_b)
    R_bG = ground_frame(n_b, p[1] - p[0])
    roll, pitch, yaw = euler_zyx(R_bG.T)
    x_g, y_g = R_bG[:, 0], R_bG[:, 1]
    foot = -d_b * n_b
    s = (p - foot) @ x_g  # along-pipe coordinates of both ends from the foot point
    cross = float((foot - p[0]) @ y_g)
    return VisionState(d_b, roll, pitch, yaw, cross, float(s.max()), float(-s.min()), k, x_g)
