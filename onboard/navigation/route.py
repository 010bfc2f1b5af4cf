"""Pipe segments in the navigation frame: one frame's chain (body mode) and the route map (world mode).

A detector reports each frame's visible straight pipe segments in the depth camera frame,
unordered and with arbitrary endpoint order. :func:`detection_to_nav` moves them into the 2D
navigation frame (north, east) and flags endpoints clipped by the image border;
:func:`chain_segments` orders one frame's segments into a polyline along the direction of
travel; :class:`RouteMap` accumulates them over a flight when the vehicle pose is known,
merging repeated observations of the same straight run into one least-squares line.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from onboard.camera import CameraModel
from onboard.geometry import Pose
from onboard.navigation.course import line_intersection
from onboard.perception.types import PipelineDetection

__all__ = ["Chain", "MapSegment", "NavSegment", "RouteMap", "chain_segments", "detection_to_nav"]


@dataclass(frozen=True)
class NavSegment:
    """One observed straight pipe segment in the navigation frame, metres.

    ``a``/``b`` ``(2,)`` (north, east); ``a_clipped``/``b_clipped`` are True when that end
    lies on (or beyond) the image border, i.e. the pipe may continue out of view there.
    """

    a: np.ndarray
    b: np.ndarray
    a_clipped: bool = True
    b_clipped: bool = True
    height: float = 0.0
    score: float = 1.0

    @property
    def length(self) -> float:
        return float(np.linalg.norm(self.b - self.a))

    def reversed(self) -> NavSegment:
        return NavSegment(self.b, self.a, self.b_clipped, self.a_clipped, self.height, self.score)


def detection_to_nav(detection: PipelineDetection, camera: CameraModel, body_pose: Pose,
                     border_px: float = 6.0) -> list[NavSegment]:
    """Segments of ``detection`` (depth camera frame) -> :class:`NavSegment` in the navigation frame.

    ``body_pose`` is the vehicle body (FRD) in the navigation frame (NED): the full pose in
    world mode, or zero translation with the attitude in body mode (a vehicle-centred,
    yaw-rotated frame that needs no GPS). The camera-to-body extrinsics come from
    ``camera``. An endpoint is clipped when its depth pixel lies within ``border_px`` of the
    image border (or outside it / behind the camera).
    """
    if not detection.pipeline or not detection.segments:
        return []
    c2b = camera.camera_to_body
    W, H = camera.depth.width, camera.depth.height
    out: list[NavSegment] = []
    for seg in detection.segments:
        ep_cam = np.asarray(seg.endpoints, dtype=np.float64).reshape(2, 3)
        if not np.all(np.isfinite(ep_cam)):
            continue
        uv = camera.project_depth(ep_cam)
        inside = ((uv[:, 0] >= border_px) & (uv[:, 0] <= W - 1 - border_px)
                  & (uv[:, 1] >= border_px) & (uv[:, 1] <= H - 1 - border_px))
        inside &= np.isfinite(uv).all(axis=1)
        ep_body = ep_cam @ c2b.R.T + c2b.t
        ep_nav = body_pose.apply(ep_body)[:, :2]
        if np.linalg.norm(ep_nav[1] - ep_nav[0]) < 1e-6:
            continue
        out.append(NavSegment(ep_nav[0].copy(), ep_nav[1].copy(), not bool(inside[0]), not bool(inside[1]),
                              float(seg.height), float(seg.score)))
    return out


@dataclass(frozen=True)
class Chain:
    """An ordered pipe polyline ``points`` ``(N, 2)`` with the clip state of its two ends.

    ``front_clipped`` is False when the front end was seen inside the image (not clipped by the
    border): the pipe ends there, unless a later frame shows a continuation.
    """

    points: np.ndarray
    back_clipped: bool
    front_clipped: bool


def _join_point(s1: NavSegment, s2: NavSegment) -> np.ndarray:
    """Corner between consecutive segments: the intersection of their lines, or the gap midpoint."""
    x = line_intersection(s1.a, s1.b - s1.a, s2.a, s2.b - s2.a, min_sin=np.sin(np.deg2rad(3.0)))
    mid = 0.5 * (s1.b + s2.a)
    if x is None or np.linalg.norm(x - mid) > max(s1.length, s2.length):
        return mid
    return x


def chain_segments(segments: list[NavSegment], position: np.ndarray, heading: float,
                   link_distance: float) -> Chain | None:
    """Order one frame's segments into a polyline along the direction of travel.

    Segments whose ends lie within ``link_distance`` of each other are joined (the
    detector reports the straight runs either side of a bend with nearly shared ends).
    The chain kept is the one holding the segment nearest to ``position``; it is oriented
    so that this segment points within 90 degrees of ``heading`` (radians from north).
    Returns None when there is no segment.
    """
    if not segments:
        return None
    pos = np.asarray(position, dtype=np.float64).reshape(-1)[:2]
    fwd = np.array([np.cos(heading), np.sin(heading)])

    def dist(s: NavSegment) -> float:
        ab = s.b - s.a
        t = float(np.clip((pos - s.a) @ ab / max(float(ab @ ab), 1e-18), 0.0, 1.0))
        return float(np.linalg.norm(s.a + t * ab - pos))

    start = min(range(len(segments)), key=lambda i: dist(segments[i]))
    first = segments[start]
    if (first.b - first.a) @ fwd < 0:
        first = first.reversed()
    chain = [first]
    unused = set(range(len(segments))) - {start}
    for forward in (True, False):
        while unused:
            end = chain[-1].b if forward else chain[0].a
            best, best_d, best_rev = None, link_distance, False
            for i in unused:
                s = segments[i]
                for rev, p in ((False, s.a), (True, s.b)) if forward else ((False, s.b), (True, s.a)):
                    d = float(np.linalg.norm(p - end))
                    if d <= best_d:
                        best, best_d, best_rev = i, d, rev
            if best is None:
                break
            s = segments[best].reversed() if best_rev else segments[best]
            if forward:
                chain.append(s)
            else:
                chain.insert(0, s)
            unused.discard(best)
    pts = [chain[0].a]
    for s1, s2 in zip(chain[:-1], chain[1:], strict=True):
        pts.append(_join_point(s1, s2))
    pts.append(chain[-1].b)
    return Chain(np.asarray(pts, dtype=np.float64), chain[0].a_clipped, chain[-1].b_clipped)


@dataclass
class MapSegment:
    """One straight pipe run of the route map: a least-squares line over every observed endpoint.

    ``centroid`` and unit ``direction`` (oriented along the route) define the line;
    ``s_min``/``s_max`` its observed extent along ``direction`` from ``centroid``; ``count``
    the number of observations merged into it.
    """

    points: np.ndarray
    centroid: np.ndarray
    direction: np.ndarray
    s_min: float
    s_max: float
    count: int = 1
    end_evidence: int = 0
    max_points: int = 4000

    @classmethod
    def from_observation(cls, s: NavSegment, heading_dir: np.ndarray) -> MapSegment:
        d = s.b - s.a
        if d @ heading_dir < 0:
            d = -d
        u = d / np.linalg.norm(d)
        c = 0.5 * (s.a + s.b)
        sa, sb = float((s.a - c) @ u), float((s.b - c) @ u)
        return cls(np.stack([s.a, s.b]), c, u, min(sa, sb), max(sa, sb))

    @property
    def start(self) -> np.ndarray:
        return self.centroid + self.s_min * self.direction

    @property
    def end(self) -> np.ndarray:
        return self.centroid + self.s_max * self.direction

    def lateral(self, p: np.ndarray) -> np.ndarray:
        """Perpendicular distance of points ``(N, 2)`` from the line, metres."""
        w = np.asarray(p, dtype=np.float64).reshape(-1, 2) - self.centroid
        return np.abs(w[:, 0] * self.direction[1] - w[:, 1] * self.direction[0])

    def along(self, p: np.ndarray) -> np.ndarray:
        return (np.asarray(p, dtype=np.float64).reshape(-1, 2) - self.centroid) @ self.direction

    def matches(self, s: NavSegment, merge_distance: float, merge_angle: float, gap: float) -> bool:
        d = (s.b - s.a) / s.length
        if abs(float(d @ self.direction)) < np.cos(merge_angle):
            return False
        if float(self.lateral(np.stack([s.a, s.b])).max()) > merge_distance:
            return False
        sa, sb = self.along(np.stack([s.a, s.b]))
        return min(sa, sb) <= self.s_max + gap and max(sa, sb) >= self.s_min - gap

    def add(self, s: NavSegment, inlier_distance: float = 0.025) -> None:
        """Merge one observation and refit: PCA line, then again on the points within
        ``inlier_distance`` of it, so one wrong observation neither tilts the line nor stretches
        its extent (the extent is taken over the inliers only)."""
        pts = np.concatenate([self.points, np.stack([s.a, s.b])])
        if len(pts) > self.max_points:
            pts = pts[-self.max_points:]
        self.points = pts
        keep = np.ones(len(pts), dtype=bool)
        for _ in range(2):
            c = pts[keep].mean(axis=0)
            w = pts[keep] - c
            _, vecs = np.linalg.eigh(w.T @ w)
            u = vecs[:, -1]
            if u @ self.direction < 0:
                u = -u
            lat = np.abs((pts - c) @ np.array([-u[1], u[0]]))
            new_keep = lat <= max(inlier_distance, 3.0 * float(np.median(lat)))
            if new_keep.sum() < 2 or np.array_equal(new_keep, keep):
                break
            keep = new_keep
        self.centroid, self.direction = c, u
        proj = (pts[keep] - c) @ u
        self.s_min, self.s_max = float(proj.min()), float(proj.max())
        self.count += 1


@dataclass
class RouteMap:
    """The pipeline route accumulated over a flight in the world (local NED) frame, metres.

    Each observation is merged into the map segment whose line it lies on (direction within
    ``merge_angle`` radians, both ends within ``merge_distance`` of the line, overlapping or
    within ``gap`` of its extent), or starts a new one. A segment joins the ordered route
    once it has ``min_observations`` observations, one of its ends lies within
    ``link_distance`` of the route's front (or back) end and it turns by less than
    ``max_turn`` radians from the route there (a segment doubling back is a false detection). ``end_confirmed`` becomes True
    when the route's front end has been seen inside the image with no continuation in
    ``end_frames`` observations, and False again when a continuation appears. A ``fixed``
    map (:meth:`from_polyline`) ignores observations.
    """

    merge_distance: float = 0.05
    merge_angle: float = float(np.deg2rad(12.0))
    gap: float = 0.15
    link_distance: float = 0.10
    min_observations: int = 2
    end_frames: int = 3
    max_turn: float = float(np.deg2rad(135.0))
    fixed: bool = False
    segments: list[MapSegment] = field(default_factory=list)
    order: list[int] = field(default_factory=list)

    @classmethod
    def from_polyline(cls, points: np.ndarray, end_confirmed: bool = True, **kwargs: float) -> RouteMap:
        """A map holding a known route (e.g. predefined waypoints), ordered as given."""
        m = cls(**kwargs)  # type: ignore[arg-type]
        P = np.asarray(points, dtype=np.float64).reshape(-1, 2)
        for a, b in zip(P[:-1], P[1:], strict=True):
            seg = MapSegment.from_observation(NavSegment(a, b), b - a)
            seg.count = max(m.min_observations, 1)
            m.segments.append(seg)
            m.order.append(len(m.segments) - 1)
        if end_confirmed and m.segments:
            m.segments[m.order[-1]].end_evidence = m.end_frames
        m.fixed = True
        return m

    @property
    def end_confirmed(self) -> bool:
        return bool(self.order) and self.segments[self.order[-1]].end_evidence >= self.end_frames

    def polyline(self) -> np.ndarray | None:
        """The ordered route ``(N, 2)`` (N >= 2) or None before any segment is confirmed."""
        if not self.order:
            return None
        if self.fixed:
            segs = [self.segments[i] for i in self.order]
            return np.stack([segs[0].start] + [s.end for s in segs])
        segs = [self.segments[i] for i in self.order]
        pts = [segs[0].start]
        for s1, s2 in zip(segs[:-1], segs[1:], strict=True):
            x = line_intersection(s1.centroid, s1.direction, s2.centroid, s2.direction,
                                  min_sin=np.sin(np.deg2rad(3.0)))
            mid = 0.5 * (s1.end + s2.start)
            pts.append(mid if x is None or np.linalg.norm(x - mid) > 2 * self.link_distance else x)
        pts.append(segs[-1].end)
        return np.asarray(pts)

    def update(self, observed: list[NavSegment], heading: float) -> None:
        """Merge one frame's segments (navigation frame) into the map; ``heading`` radians from north."""
        if self.fixed or not observed:
            return
        hdir = np.array([np.cos(heading), np.sin(heading)])
        matched: dict[int, NavSegment] = {}
        for s in observed:
            if s.length < 1e-3:
                continue
            hit = [i for i, m in enumerate(self.segments) if m.matches(s, self.merge_distance, self.merge_angle, self.gap)]
            if hit:
                i = min(hit, key=lambda k: float(self.segments[k].lateral(np.stack([s.a, s.b])).mean()))
                self.segments[i].add(s)
            else:
                self.segments.append(MapSegment.from_observation(s, hdir))
                i = len(self.segments) - 1
            matched[i] = s
        self._link(hdir)
        self._end_evidence(observed, matched)

    def _link(self, hdir: np.ndarray) -> None:
        changed = True
        while changed:
            changed = False
            cands = [i for i, m in enumerate(self.segments)
                     if i not in self.order and m.count >= self.min_observations]
            if not self.order and cands:
                self.order.append(cands[0])
                changed = True
                continue
            for i in cands:
                m = self.segments[i]
                front, back = self.segments[self.order[-1]], self.segments[self.order[0]]
                d_front = min(np.linalg.norm(m.start - front.end), np.linalg.norm(m.end - front.end))
                d_back = min(np.linalg.norm(m.start - back.start), np.linalg.norm(m.end - back.start))
                if d_front <= self.link_distance and d_front <= d_back:
                    u = m.direction if np.linalg.norm(m.start - front.end) <= np.linalg.norm(m.end - front.end) \
                        else -m.direction
                    if float(u @ front.direction) < np.cos(self.max_turn):
                        continue  # doubles back over the route: not a continuation
                    if u @ m.direction < 0:
                        self._flip(m)
                    self.order.append(i)
                    front.end_evidence = 0
                    changed = True
                elif d_back <= self.link_distance:
                    u = m.direction if np.linalg.norm(m.end - back.start) <= np.linalg.norm(m.start - back.start) \
                        else -m.direction
                    if float(u @ back.direction) < np.cos(self.max_turn):
                        continue
                    if u @ m.direction < 0:
                        self._flip(m)
                    self.order.insert(0, i)
                    changed = True

    @staticmethod
    def _flip(m: MapSegment) -> None:
        m.direction = -m.direction
        m.s_min, m.s_max = -m.s_max, -m.s_min

    def _end_evidence(self, observed: list[NavSegment], matched: dict[int, NavSegment]) -> None:
        if not self.order or self.order[-1] not in matched:
            return
        last = self.segments[self.order[-1]]
        s = matched[self.order[-1]]
        sa, sb = last.along(np.stack([s.a, s.b]))
        front, clipped = (s.b, s.b_clipped) if sb >= sa else (s.a, s.a_clipped)
        if abs(max(sa, sb) - last.s_max) > self.merge_distance:
            return  # this view does not reach the route's front end
        continuation = any(
            o is not s and min(np.linalg.norm(o.a - front), np.linalg.norm(o.b - front)) <= self.link_distance
            for o in observed)
        if continuation:
            last.end_evidence = 0
        elif not clipped:
            last.end_evidence += 1
