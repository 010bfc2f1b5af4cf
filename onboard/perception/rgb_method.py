"""Visible-light pipeline endpoint identification (thesis 4.2), the optional second method.

    det = RgbPipelineDetector(camera, mission, route=load_route("route.json", mission))
    result = det.detect(frame)     # needs frame.rgb and frame.pose

Steps (4.2.2): the HSV value channel (``V = max(R, G, B)``, 4.2.2.1), Canny (4.2.2.2, hysteresis
thresholds from Otsu's threshold of V so they follow the exposure), the probabilistic Hough
transform (4.2.2.3), geo-referencing of the Hough segments through the camera pose (4.2.2.5),
the real pipeline endpoints inside the frame (4.2.2.6) and the selection of the nearby
parallel Hough lines (4.2.2.7, Eq. 4-2 ... 4-12).

Unlike the depth method this one cannot find a pipeline it does not already know: it needs
the pipeline **route** (centre-line polylines in the world frame of the poses) and the
**pose** of the camera for every frame. Without a route the constructor raises; a frame
without a pose or an RGB image gets ``pipeline=False`` with that reason.

Where this differs from the thesis:

- Geo-referencing intersects the pixel rays with the horizontal plane at the pipe's height
  taken from the route, not with the ground: a line on top of a pipe 5 cm above the ground seen
  from 1 m would otherwise land 5 % further out than the route.
- Frame clipping (4.2.2.6): the four image corners are projected onto that plane to give the
  frame's footprint, and each route segment is clipped to the footprint polygon (Cyrus-Beck).
  Cases a-c of the thesis (both ends inside / one inside / crossing) are the three outcomes of
  the one clip.
- Eq. 4-7 and 4-8 as printed pair the wrong sides of the triangles; what they are meant to give
  (Fig. 4-10) is the perpendicular distance ``rho`` of each Hough endpoint from the route
  segment's line, computed here directly (``|l x v| / |l|``, the same quantity). Eq. 4-11
  ``rho_a = (rho_1 + rho_2) / 2`` and Eq. 4-12 ``rho_p = |rho_1 - rho_2|`` then select the
  lines: within ``max_offset`` of the route (default: the right-of-way half-width, how far a
  pose error may displace the pipe) and parallel within ``max_parallel``; the nearest line and
  the lines within one pipe diameter of it (the pipe's two edges) give the measured lateral
  offset, which shifts the clipped route segment onto the seen pipe. The pipe counts as seen
  when the union of the matching lines covers ``min_visible_length`` of the route in view.
- The output is in the depth camera frame like the depth method's, with the ground plane from
  the pose and the route's pipe height (when the route gives one).

Route file (JSON), world frame of the poses (``groundtruth.txt``)::

    {"up": [0, 0, -1],                      # world "up" (default: NED, as the simulator)
     "pipelines": [{"points": [[x, y, z], ...],   # centre line, metres
                    "height": 0.05}]}             # centre above the ground (scalar or per point)

``{"points": ...}`` alone, a bare list of points, or ``mission.json`` with a ``"route"`` entry
in this form are accepted too. 2-D points ``[x, y]`` lie on the plane ``up . p = 0`` lifted by
``height``.
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from onboard.camera import CameraModel
from onboard.geometry import Pose
from onboard.mission import Mission
from onboard.perception.types import PipelineDetection, PipeSegment

__all__ = ["Route", "RgbPipelineDetector", "load_route", "perpendicular_offsets"]


@dataclass
class Route:
    """Known pipeline centre lines in the world frame: polylines ``(N_i, 3)`` and heights ``(N_i,)``."""

    polylines: list[np.ndarray]
    heights: list[np.ndarray | None]
    up: np.ndarray

    def __post_init__(self) -> None:
        u = np.asarray(self.up, dtype=np.float64)
        self.up = u / np.linalg.norm(u)

    @property
    def basis(self) -> np.ndarray:
        """``(3, 2)`` orthonormal axes of the horizontal plane (perpendicular to ``up``)."""
        return _plane_basis(self.up)


def _plane_basis(up: np.ndarray) -> np.ndarray:
    u = np.asarray(up, dtype=np.float64) / np.linalg.norm(up)
    a = np.array([1.0, 0.0, 0.0]) if abs(u[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = a - (a @ u) * u
    e1 /= np.linalg.norm(e1)
    return np.stack([e1, np.cross(u, e1)], axis=1)


def _parse_route(data: Any, source: str) -> Route:
    if isinstance(data, dict) and "route" in data and "pipelines" not in data and "points" not in data:
        data = data["route"]
    up = np.array([0.0, 0.0, -1.0])
    if isinstance(data, dict):
        up = np.asarray(data.get("up", up), dtype=np.float64)
        items = data.get("pipelines", [data] if "points" in data else [])
    elif isinstance(data, list):
        items = [{"points": data}]
    else:
        raise ValueError(f"{source}: a route must be a JSON object or a list of points")
    polys, heights = [], []
    for k, it in enumerate(items):
        pts = np.asarray(it.get("points", []), dtype=np.float64)
        if pts.ndim != 2 or pts.shape[0] < 2 or pts.shape[1] not in (2, 3):
            raise ValueError(f"{source}: pipeline {k} needs at least 2 points of 2 or 3 coordinates")
        h = it.get("height")
        hv = None if h is None else np.broadcast_to(np.asarray(h, dtype=np.float64), (pts.shape[0],)).copy()
        if pts.shape[1] == 2:
            pts = pts @ _plane_basis(up).T + (0.0 if hv is None else hv[:, None]) * (up / np.linalg.norm(up))
        polys.append(pts)
        heights.append(hv)
    if not polys:
        raise ValueError(f"{source}: no pipeline points in the route")
    return Route(polys, heights, up)


def load_route(path: str | Path | None, mission: Mission | None = None) -> Route:
    """The route from ``path`` (JSON, see the module docstring) or from ``mission.json``'s ``route``.

    Raises ValueError with one clear line when neither is there or the file is malformed.
    """
    if path is not None:
        p = Path(path)
        try:
            data = json.loads(p.read_text())
        except FileNotFoundError as exc:
            raise ValueError(f"{p}: route file not found") from exc
        except (OSError, json.JSONDecodeError) as exc:
            raise ValueError(f"{p}: cannot read route ({exc})") from exc
        return _parse_route(data, str(p))
    extra = getattr(mission, "model_extra", None) or {}
    if "route" in extra:
        return _parse_route(extra["route"], "mission.json route")
    raise ValueError("the rgb method needs the pipeline route: give --route FILE or a 'route' in mission.json")


def perpendicular_offsets(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Signed perpendicular distances of 2-D ``points`` (N, 2) from the line a->b (left positive).

    This is ``rho`` of Eq. 4-9 / 4-10 (``l sin alpha``) computed as ``(b - a) x (p - a) / |b - a|``.
    """
    d = np.asarray(b, dtype=np.float64) - np.asarray(a, dtype=np.float64)
    q = np.asarray(points, dtype=np.float64) - np.asarray(a, dtype=np.float64)
    return (d[0] * q[:, 1] - d[1] * q[:, 0]) / max(float(np.hypot(*d)), 1e-12)


def _clip_convex(p0: np.ndarray, p1: np.ndarray, poly: np.ndarray) -> tuple[float, float] | None:
    """Cyrus-Beck: parameter range of 2-D segment p0->p1 inside the convex polygon ``poly`` (CCW or CW)."""
    area = 0.5 * float(np.sum(poly[:, 0] * np.roll(poly[:, 1], -1) - np.roll(poly[:, 0], -1) * poly[:, 1]))
    sign = 1.0 if area >= 0 else -1.0
    lo, hi = 0.0, 1.0
    d = p1 - p0
    for i in range(len(poly)):
        a, b = poly[i], poly[(i + 1) % len(poly)]
        e = b - a
        nrm = sign * np.array([-e[1], e[0]])  # inward normal
        num = float(nrm @ (p0 - a))
        den = float(nrm @ d)
        if abs(den) < 1e-15:
            if num < 0:
                return None
            continue
        t = -num / den
        if den > 0:
            lo = max(lo, t)
        else:
            hi = min(hi, t)
        if hi <= lo:
            return None
    return lo, hi


def _union_length(lo: np.ndarray, hi: np.ndarray, length: float) -> float:
    """Length of the union of the intervals ``[lo_i, hi_i]`` clipped to ``[0, length]``."""
    lo, hi = np.clip(lo, 0.0, length), np.clip(hi, 0.0, length)
    order = np.argsort(lo)
    total, cur_lo, cur_hi = 0.0, None, None
    for a, b in zip(lo[order], hi[order], strict=True):
        if cur_hi is None or a > cur_hi:
            if cur_hi is not None:
                total += cur_hi - cur_lo
            cur_lo, cur_hi = a, b
        else:
            cur_hi = max(cur_hi, b)
    if cur_hi is not None:
        total += cur_hi - cur_lo
    return float(total)


class RgbPipelineDetector:
    """Route-aided pipeline endpoints from the RGB image (thesis 4.2); see the module docstring."""

    def __init__(self, camera: CameraModel, mission: Mission | None = None, route: Route | None = None, *,
                 max_offset: float | None = None, max_parallel: float | None = None,
                 min_length_diameters: float = 4.0) -> None:
        if route is None or not route.polylines:
            raise ValueError("the rgb method needs the pipeline route: give --route FILE or a 'route' in mission.json")
        self.camera = camera
        self.mission = mission or Mission()
        self.route = route
        D = self.mission.pipe_diameter
        self.max_offset = self.mission.row_distance if max_offset is None else float(max_offset)
        self.max_parallel = 2.0 * D if max_parallel is None else float(max_parallel)
        self.min_length_diameters = float(min_length_diameters)
        e = camera.depth_to_rgb
        self._rgb_in_depth = Pose.from_matrix(e.R.T, -e.R.T @ e.t)
        self._basis = route.basis

    def reset(self) -> None:
        """No temporal state (kept for the detector interface)."""

    # ------------------------------------------------------------------ geometry
    def _rays(self, uv: np.ndarray, pose_rgb: Pose) -> tuple[np.ndarray, np.ndarray]:
        intr = self.camera.rgb
        d = np.stack([(uv[:, 0] - intr.cx) / intr.fx, (uv[:, 1] - intr.cy) / intr.fy, np.ones(len(uv))], axis=1)
        return pose_rgb.t, d @ pose_rgb.R.T

    def _on_plane(self, uv: np.ndarray, pose_rgb: Pose, level: float) -> np.ndarray:
        """Geo-reference RGB pixels onto the plane ``up . p = level`` (world); NaN where the ray misses."""
        c, d = self._rays(uv, pose_rgb)
        up = self.route.up
        den = d @ up
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (level - c @ up) / den
        p = c + t[:, None] * d
        p[~(t > 0)] = np.nan
        return p

    def _footprint(self, pose_rgb: Pose, level: float) -> np.ndarray | None:
        intr = self.camera.rgb
        corners = np.array([[-0.5, -0.5], [intr.width - 0.5, -0.5], [intr.width - 0.5, intr.height - 0.5],
                            [-0.5, intr.height - 0.5]])
        p = self._on_plane(corners, pose_rgb, level)
        return None if not np.all(np.isfinite(p)) else p

    # ------------------------------------------------------------------ main
    def detect(self, frame: Any, index: int | None = None) -> PipelineDetection:
        """One frame (needs ``frame.rgb`` BGR and ``frame.pose``, the depth camera in the world)."""
        t0 = time.perf_counter()
        idx = int(getattr(frame, "index", 0) if index is None else index)
        try:
            res = self._detect(frame, idx)
        except Exception as exc:  # noqa: BLE001 - a bad frame must not stop the agent
            res = PipelineDetection(idx, False, reason=f"internal error: {type(exc).__name__}: {exc}")
        res.ms = (time.perf_counter() - t0) * 1000.0
        return res

    def _detect(self, frame: Any, idx: int) -> PipelineDetection:
        """4.2.2: the route in view, Hough lines on the value channel, each route segment matched
        with the geo-referenced lines parallel to it within ``max_offset``."""
        rgb = getattr(frame, "rgb", None)
        pose: Pose | None = getattr(frame, "pose", None)
        if pose is None:
            return PipelineDetection(idx, False, reason="no camera pose for this frame: the rgb method geo-references "
                                                        "through the pose (groundtruth.txt or the autopilot)")
        if rgb is None or getattr(rgb, "ndim", 0) != 3:
            return PipelineDetection(idx, False, reason="no RGB image for this frame")
        intr = self.camera.rgb
        if rgb.shape[:2] != (intr.height, intr.width):
            return PipelineDetection(idx, False, reason=f"rgb image is {rgb.shape[1]}x{rgb.shape[0]}, "
                                                        f"camera expects {intr.width}x{intr.height}")
        m = self.mission
        pose_rgb = pose.compose(self._rgb_in_depth)
        inv_depth = pose.inverse()
        expected = self._route_in_view(pose_rgb)
        plane = self._route_plane(expected, inv_depth)
        if not expected:
            return PipelineDetection(idx, False, plane=plane, reason="route not in view")
        seg = self._straight_edges(rgb, pose_rgb, expected)
        if seg is None:
            return PipelineDetection(idx, False, plane=plane, reason="no straight edges")
        out: list[PipeSegment] = []
        seen = 0.0  # route length covered by matching edges
        for pa, pb, level, h in expected:
            match = self._match_route_segment(seg, pa, pb, level, h, pose_rgb, inv_depth)
            if match is not None:
                out.append(match[0])
                seen += match[1]
        present = seen >= m.min_visible_length
        if not present:
            return PipelineDetection(idx, False, plane=plane,
                                     reason="no edge matches the route" if not out else "matched route shorter than "
                                     f"{m.min_visible_length} m")
        return PipelineDetection(idx, True, plane=plane, segments=out)

    def _route_in_view(self, pose_rgb: Pose) -> list[tuple[np.ndarray, np.ndarray, float, float | None]]:
        """4.2.2.6: the route segments inside the frame (clipped to the RGB footprint at each
        segment's height): world ends, level ``up . p`` and height above the ground (or None)."""
        up = self.route.up
        basis = self._basis
        expected: list[tuple[np.ndarray, np.ndarray, float, float | None]] = []
        for poly, hts in zip(self.route.polylines, self.route.heights, strict=True):
            for k in range(len(poly) - 1):
                a, b = poly[k], poly[k + 1]
                level = float(0.5 * (a + b) @ up)
                fpt = self._footprint(pose_rgb, level)
                if fpt is None:
                    continue
                clip = _clip_convex(a @ basis, b @ basis, fpt @ basis)
                if clip is None:
                    continue
                pa, pb = a + clip[0] * (b - a), a + clip[1] * (b - a)
                h = None if hts is None else float(hts[k] + (hts[k + 1] - hts[k]) * 0.5 * (clip[0] + clip[1]))
                expected.append((pa, pb, level, h))
        return expected

    def _route_plane(self, expected: list[tuple[np.ndarray, np.ndarray, float, float | None]],
                     inv_depth: Pose) -> np.ndarray | None:
        """The ground plane in the depth camera frame under the first route segment in view, when
        the route gives its height (else None)."""
        if not (expected and expected[0][3] is not None):
            return None
        up = self.route.up
        pa, _, level, h = expected[0]
        n_c = inv_depth.R @ up
        ground_pt = inv_depth.apply((pa - h * up)[None])[0]
        plane = np.array([*n_c, -float(n_c @ ground_pt)])
        return -plane if plane[3] < 0 else plane

    def _straight_edges(self, rgb: np.ndarray, pose_rgb: Pose,
                        expected: list[tuple[np.ndarray, np.ndarray, float, float | None]]) -> np.ndarray | None:
        """4.2.2.1-3: HSV value channel, Canny at Otsu's level, probabilistic Hough with a minimum
        length of ``min_length_diameters`` pipe diameters at the route's range: ``(N, 4)`` pixels."""
        v = rgb.max(axis=2)
        v = cv2.GaussianBlur(v, (5, 5), 0)
        otsu, _ = cv2.threshold(v, 0, 255, cv2.THRESH_BINARY + cv2.THRESH_OTSU)
        edges = cv2.Canny(v, 0.5 * otsu, otsu, L2gradient=True)
        up = self.route.up
        D = self.mission.pipe_diameter
        rng_z = max(float(np.median([abs(float((pose_rgb.t - e[0]) @ up)) for e in expected])), 1e-3)
        px_per_m = self.camera.rgb.fx / rng_z
        min_len = max(self.min_length_diameters * D * px_per_m, 10.0)
        lines = cv2.HoughLinesP(edges, 1.0, math.pi / 180.0, int(max(min_len * 0.5, 8)), minLineLength=min_len,
                                maxLineGap=max(3.0, D * px_per_m))
        return None if lines is None else lines.reshape(-1, 4).astype(np.float64)

    def _match_route_segment(self, seg: np.ndarray, pa: np.ndarray, pb: np.ndarray, level: float, h: float | None,
                             pose_rgb: Pose, inv_depth: Pose) -> tuple[PipeSegment, float] | None:
        """4.2.2.5 + 4.2.2.7: the image lines ``seg`` geo-referenced onto the route segment's level,
        kept when parallel to it (Eqs. 4-9 to 4-12) within ``max_offset`` and overlapping it; the
        segment shifted by their mean offset (depth camera frame) and the route length they cover
        (metres), or None."""
        D = self.mission.pipe_diameter
        basis = self._basis
        w0 = self._on_plane(seg[:, :2], pose_rgb, level) @ basis
        w1 = self._on_plane(seg[:, 2:], pose_rgb, level) @ basis
        a2, b2 = pa @ basis, pb @ basis
        r1 = perpendicular_offsets(w0, a2, b2)  # Eq. 4-9
        r2 = perpendicular_offsets(w1, a2, b2)  # Eq. 4-10
        rho_a = 0.5 * (np.abs(r1) + np.abs(r2))  # Eq. 4-11
        rho_p = np.abs(r1 - r2)  # Eq. 4-12
        dvec = (b2 - a2) / max(float(np.linalg.norm(b2 - a2)), 1e-12)
        t0, t1 = (w0 - a2) @ dvec, (w1 - a2) @ dvec
        overlap = np.minimum(np.maximum(t0, t1), np.linalg.norm(b2 - a2)) - np.maximum(np.minimum(t0, t1), 0.0)
        ok = np.isfinite(rho_a) & (rho_a <= self.max_offset) & (rho_p <= self.max_parallel) & (overlap > 0)
        if not ok.any():
            return None
        best = float(rho_a[ok].min())
        near = ok & (rho_a <= best + D)
        offset = float(np.mean(0.5 * (r1[near] + r2[near])))
        nrm2 = np.array([-dvec[1], dvec[0]])
        shift = (nrm2[0] * basis[:, 0] + nrm2[1] * basis[:, 1]) * offset
        ends = inv_depth.apply(np.stack([pa + shift, pb + shift]))
        cover = _union_length(np.minimum(t0, t1)[near], np.maximum(t0, t1)[near], float(np.linalg.norm(b2 - a2)))
        score = float(min(1.0, cover / max(np.linalg.norm(b2 - a2), 1e-9)))
        return PipeSegment(ends, 0.0 if h is None else h, score), cover  # 0: the route gives no height
