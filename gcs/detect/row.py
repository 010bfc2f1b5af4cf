"""Right-of-way geometry: distances to the pipeline centre line and the remembered route.

Thesis Eq. 5-1 measures the distance of a point to the *line* through the segment endpoints
(``|V_L x V_P| / |V_L|``) and Eq. 5-2 keeps points with ``d <= t``. Two improvements here:

- the distance is to the *segment* (beyond an endpoint it is the distance to that endpoint),
  so an object past the end of a pipeline is not inside its right-of-way;
- it is measured *horizontally*, in the ground plane: the right-of-way is a strip of land, so
  a 3 m tall excavator standing next to the pipe is as much inside it as a car; the 3D
  distance of Eq. 5-1 would push tall objects out.

When the pipeline is not in view (occluded by the intruder itself, out of the field of view
at a bend), :class:`RouteMemory` supplies the route seen earlier: every detected segment is
stored in the world frame while the pose is known and brought back into the current camera
frame. Without a pose, the last camera-frame segments are held for ``hold_s`` seconds (the
aircraft moves a small fraction of the right-of-way width in that time at survey speed).
"""

from __future__ import annotations

import threading
from dataclasses import dataclass, field

import numpy as np

from onboard.geometry import Pose

__all__ = ["RouteMemory", "horizontal_segment_distance", "segment_distances"]


def horizontal_segment_distance(points: np.ndarray, segments: np.ndarray, normal: np.ndarray | None) -> np.ndarray:
    """Distance ``(N,)`` of ``(N, 3)`` points to the nearest of ``(M, 2, 3)`` segments, metres.

    With a ground ``normal`` both are first projected onto the ground plane (horizontal
    distance); with None it is the plain 3D point-to-segment distance. Empty ``segments``
    gives ``inf``.
    """
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    seg = np.asarray(segments, dtype=np.float64).reshape(-1, 2, 3)
    if seg.shape[0] == 0 or p.shape[0] == 0:
        return np.full(p.shape[0], np.inf)
    return segment_distances(p, seg, normal).min(axis=1)


def segment_distances(points: np.ndarray, segments: np.ndarray, normal: np.ndarray | None) -> np.ndarray:
    """Distances ``(N, M)`` of every point to every segment (horizontal when ``normal`` given)."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    seg = np.asarray(segments, dtype=np.float64).reshape(-1, 2, 3)
    if normal is not None:
        n = np.asarray(normal, dtype=np.float64)
        n = n / np.linalg.norm(n)
        p = p - np.outer(p @ n, n)
        seg = seg - (seg @ n)[..., None] * n
    a = seg[:, 0]  # (M, 3)
    ab = seg[:, 1] - a
    denom = np.einsum("mi,mi->m", ab, ab)
    denom = np.where(denom > 0, denom, 1.0)
    ap = p[:, None, :] - a[None, :, :]  # (N, M, 3)
    s = np.clip(np.einsum("nmi,mi->nm", ap, ab) / denom, 0.0, 1.0)
    diff = ap - s[..., None] * ab[None]
    return np.sqrt(np.einsum("nmi,nmi->nm", diff, diff))


@dataclass
class _Stored:
    endpoints: np.ndarray  # (2, 3) world frame
    t: float


@dataclass
class RouteMemory:
    """The pipeline route accumulated over a flight, in the world frame of the poses.

    ``merge_tol`` (metres): a new segment whose two endpoints are already within this
    distance of the stored route adds nothing and is skipped, so the memory grows with the
    length of pipeline flown over, not with the number of frames.
    """

    merge_tol: float = 0.01
    max_age_s: float = 600.0
    hold_s: float = 1.0
    max_segments: int = 5000
    _segments: list[_Stored] = field(default_factory=list)
    _last_cam: np.ndarray | None = None
    _last_cam_t: float = -np.inf
    _lock: threading.Lock = field(default_factory=threading.Lock)

    def add(self, segments: np.ndarray, t: float, pose: Pose | None) -> None:
        """Remember this frame's ``(M, 2, 3)`` camera-frame segments (``pose``: camera in world)."""
        seg = np.asarray(segments, dtype=np.float64).reshape(-1, 2, 3)
        if seg.shape[0] == 0:
            return
        with self._lock:
            self._last_cam, self._last_cam_t = seg.copy(), t
            if pose is None:
                return
            world = pose.apply(seg.reshape(-1, 3)).reshape(-1, 2, 3)
            stored = self._world_array()
            for s in world:
                if stored.shape[0]:
                    d = horizontal_segment_distance(s, stored, None)
                    if float(d.max()) <= self.merge_tol:
                        continue
                self._segments.append(_Stored(s, t))
            self._expire(t)

    def _world_array(self) -> np.ndarray:
        if not self._segments:
            return np.zeros((0, 2, 3))
        return np.stack([s.endpoints for s in self._segments])

    def _expire(self, now: float) -> None:
        cutoff = now - self.max_age_s
        if self._segments and (self._segments[0].t < cutoff or len(self._segments) > self.max_segments):
            self._segments = [s for s in self._segments if s.t >= cutoff][-self.max_segments:]

    def world_segments(self) -> np.ndarray:
        """All remembered segments ``(M, 2, 3)`` in the world frame."""
        with self._lock:
            return self._world_array().copy()

    def in_camera(self, t: float, pose: Pose | None, near: np.ndarray | None = None,
                  radius: float = np.inf) -> np.ndarray:
        """Remembered segments in the current camera frame ``(M, 2, 3)``; empty when none apply.

        With a pose: the world route brought into the camera, limited to segments within
        ``radius`` of ``near`` (camera-frame point, e.g. the view's footprint centre). Without:
        the last frame's segments when they are younger than ``hold_s``.
        """
        with self._lock:
            if pose is not None and self._segments:
                world = self._world_array()
                cam = pose.inverse().apply(world.reshape(-1, 3)).reshape(-1, 2, 3)
                if near is not None and np.isfinite(radius):
                    d = segment_distances(np.asarray(near, dtype=np.float64).reshape(1, 3), cam, None)[0]
                    cam = cam[d <= radius]
                return cam
            if self._last_cam is not None and t - self._last_cam_t <= self.hold_s:
                return self._last_cam.copy()
            return np.zeros((0, 2, 3))

    def clear(self) -> None:
        with self._lock:
            self._segments.clear()
            self._last_cam = None
            self._last_cam_t = -np.inf
