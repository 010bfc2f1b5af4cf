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
frame. Without a pose, the last camera-frame segments (those the frame before also saw) are held
for ``hold_s`` seconds (the aircraft moves a small fraction of the right-of-way width in that time at survey speed).

A stretch becomes route only when a second frame's sighting agrees with it (issue 20: a hose the
aircraft's detector took for pipe in one frame became remembered route, and objects beside the
hose were then judged against a pipe that is not there). See :meth:`RouteMemory.add`.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass, field

import numpy as np

from onboard.geometry import Pose

__all__ = ["RouteMemory", "horizontal_segment_distance", "overlap_stretch", "segment_distances"]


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
    frame: int = 0  # the add() call that saw it


def overlap_stretch(seg: np.ndarray, earlier: np.ndarray, tol: float) -> tuple[np.ndarray, float]:
    """The part of ``seg`` ``(2, 3)`` that each of the ``(K, 2, 3)`` ``earlier`` segments confirms.

    For each earlier segment: ``seg`` clipped to the stretch that projects onto it, and the length
    of that stretch, 0 where it is shorter than ``tol`` or where either end of it lies farther
    than ``tol`` (metres, 3D) from the earlier segment. Returns ``((K, 2, 3) pieces, (K,) lengths)``.
    """
    e = np.asarray(earlier, dtype=np.float64).reshape(-1, 2, 3)
    a, ab = e[:, 0], e[:, 1] - e[:, 0]  # (K, 3)
    l2 = np.einsum("ki,ki->k", ab, ab)
    l2 = np.where(l2 > 0, l2, np.inf)
    u = np.einsum("kji,ki->kj", seg[None, :, :] - a[:, None, :], ab) / l2[:, None]  # (K, 2) seg ends on earlier
    du = u[:, 1] - u[:, 0]
    safe = np.where(np.abs(du) > 1e-12, du, 1e-12)
    lo = np.clip(np.minimum(u[:, 0], u[:, 1]), 0.0, 1.0)
    hi = np.clip(np.maximum(u[:, 0], u[:, 1]), 0.0, 1.0)
    w = np.clip(np.stack([(lo - u[:, 0]) / safe, (hi - u[:, 0]) / safe], axis=1), 0.0, 1.0)  # (K, 2) along seg
    w = np.where(np.abs(du)[:, None] > 1e-12, np.sort(w, axis=1), np.array([0.0, 1.0]))
    pieces = seg[0][None, None, :] + w[..., None] * (seg[1] - seg[0])[None, None, :]  # (K, 2, 3)
    length = np.linalg.norm(pieces[:, 1] - pieces[:, 0], axis=1)
    # (K, 2): each end of a piece to its own earlier segment
    t = np.clip(np.einsum("kji,ki->kj", pieces - a[:, None, :], ab) / l2[:, None], 0.0, 1.0)
    dist = np.linalg.norm(pieces - (a[:, None, :] + t[..., None] * ab[:, None, :]), axis=2)
    ok = (length >= tol) & (dist.max(axis=1) <= tol)
    return pieces, np.where(ok, length, 0.0)


@dataclass
class RouteMemory:
    """The pipeline route accumulated over a flight, in the world frame of the poses.

    ``merge_tol`` (metres): a new segment whose two endpoints are already within this
    distance of the stored route adds nothing and is skipped, so the memory grows with the
    length of pipeline flown over, not with the number of frames. A new stretch is *pending*
    until a sighting in a later frame, within ``confirm_s``, agrees with it to ``merge_tol``
    (:func:`overlap_stretch`); only the stretch both saw becomes route. ``confirm_s`` = 2 s: at
    survey speed a stretch of pipe stays in view for many seconds (footprint length over ground
    speed: ~1 m at 0.05-0.1 m/s on the rig, 10-20 s), so a real pipe is seen again one frame
    period later (>= 1 frame/s even on a capped link), while the station may skip frames when
    detection falls behind; a hose the aircraft's detector reports in one frame is never confirmed.
    """

    merge_tol: float = 0.01
    max_age_s: float = 600.0
    hold_s: float = 1.0
    confirm_s: float = 2.0
    max_segments: int = 5000
    max_pending: int = 2000
    _segments: list[_Stored] = field(default_factory=list)
    _pending: list[_Stored] = field(default_factory=list)
    _frames: int = 0
    _last_cam: np.ndarray | None = None
    _last_cam_t: float = -np.inf
    _prev_cam: np.ndarray | None = None
    _prev_cam_t: float = -np.inf
    _lock: threading.Lock = field(default_factory=threading.Lock)

    def add(self, segments: np.ndarray, t: float, pose: Pose | None) -> None:
        """Remember this frame's ``(M, 2, 3)`` camera-frame segments (``pose``: camera in world)."""
        seg = np.asarray(segments, dtype=np.float64).reshape(-1, 2, 3)
        if seg.shape[0] == 0:
            return
        with self._lock:
            self._hold_camera(seg, t)
            if pose is None:
                return
            world = pose.apply(seg.reshape(-1, 3)).reshape(-1, 2, 3)
            self._frames += 1
            stored = self._world_array()
            fresh = [s for s in world
                     if not stored.shape[0] or float(horizontal_segment_distance(s, stored, None).max()) > self.merge_tol]
            self._pending = [p for p in self._pending if t - p.t <= self.confirm_s and p.t <= t]
            for s in fresh:
                piece = self._confirmed_piece(s)
                if piece is not None:
                    self._segments.append(_Stored(piece, t, self._frames))
            self._pending.extend(_Stored(s, t, self._frames) for s in fresh)
            del self._pending[:-self.max_pending]
            self._expire(t)

    def seed(self, world: np.ndarray, t: float) -> None:
        """Trusted route ``(M, 2, 3)`` in the world frame (an operator's stored GIS route, issue #16):
        stored as route at once, without the second sighting a detected stretch needs."""
        seg = np.asarray(world, dtype=np.float64).reshape(-1, 2, 3)
        with self._lock:
            self._frames += 1
            self._segments.extend(_Stored(s, t, self._frames) for s in seg)
            self._expire(t)

    def _hold_camera(self, seg: np.ndarray, t: float) -> None:
        """Keep the stretches of this frame's camera-frame ``seg`` that the previous frame (within
        ``hold_s``) also saw: the pose-less fallback of :meth:`in_camera` (between two frames the
        camera moves a few mm at survey speed, well inside ``merge_tol``)."""
        prev, self._prev_cam, prev_t, self._prev_cam_t = self._prev_cam, seg.copy(), self._prev_cam_t, t
        if prev is None or not 0.0 <= t - prev_t <= self.hold_s:
            return
        pieces = []
        for s in seg:
            cand, length = overlap_stretch(s, prev, self.merge_tol)
            if float(length.max()) > 0:
                pieces.append(cand[int(np.argmax(length))])
        if pieces:
            self._last_cam, self._last_cam_t = np.stack(pieces), t

    def _confirmed_piece(self, seg: np.ndarray) -> np.ndarray | None:
        """The longest stretch of ``seg`` an earlier frame's pending sighting agrees with, or None."""
        earlier = [p.endpoints for p in self._pending if p.frame < self._frames]
        if not earlier:
            return None
        pieces, length = overlap_stretch(seg, np.stack(earlier), self.merge_tol)
        best = int(np.argmax(length))
        return pieces[best] if length[best] > 0 else None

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
        the last frame's segments that the frame before it confirmed, when younger than ``hold_s``.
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
            self._pending.clear()
            self._last_cam = self._prev_cam = None
            self._last_cam_t = self._prev_cam_t = -np.inf
