"""Exact per-frame ground truth in the ``labels.jsonl`` form of ``docs/rgbd-dataset.md``.

Definitions (what the simulator guarantees):

- ``plane``: least-squares plane of the *visible ground* pixels of the noise-free depth pass
  (every 4th pixel), in the depth camera frame, unit normal, oriented so that D > 0 (the
  camera on the positive side). On a flat or sloped ground this is the ground exactly; on
  bumpy ground it is the best-fit plane of the ground in view. When fewer than 30 ground
  pixels are visible, the tangent plane of the ground below the camera is used.
- ``segments``: for each straight run of each pipeline route, the part of the centre line
  that is (1) inside the depth image, (2) within ``[min_depth, max_depth]`` and (3) not
  occluded: a centre-line point counts as visible when the depth pass shows the pipeline at
  the pixel it projects to (gaps of <= 2 px are bridged). Clipping to the image and depth
  range is exact (analytic); occlusion boundaries are accurate to about one pixel. Each
  visible piece at least two pipe diameters long is one segment; its endpoints are
  centre-line points in the depth camera frame, ordered along the route. Sensor noise,
  holes and projector shadow do not hide a pipe (visibility is geometric). ``height`` is
  the distance of the segment's midpoint from the label ``plane``.
- ``pipeline``: true when a connected visible stretch (pieces joined through a visible bend)
  is at least ``min_visible_length`` (mission) long.
- ``intruders``: every scene object (third-party kinds *and* clutter) with at least one
  pixel in the RGB image. ``class`` is its kind; ``third_party`` is true for excavator,
  truck, car and person (the classes the GCS must alert on) and false for building, tree,
  wall and hose. ``bbox`` ``[u, v, w, h]`` is the tight box of its visible RGB pixels
  (``bbox_depth`` the same in the depth image, or null); ``center`` the centre of its 3D
  bounding box in the depth camera frame; ``in_row`` true when the horizontal distance from
  its footprint (convex hull of its parts' bounding boxes) to any pipeline centre line --
  the whole route, not only the visible part -- is at most ``row_distance``
  (``distance_to_pipeline`` gives that distance, null without a pipeline); ``visible`` the
  visible pixel count over the area of its unoccluded silhouette on the unbounded image
  plane (so an object half out of the frame, or half hidden under a tree, has ~0.5).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from onboard.camera import CameraModel
from onboard.geometry import Pose
from onboard.mission import Mission
from onboard.sim.render import Renderer, RenderResult
from onboard.sim.world import PipeGeometry, World

__all__ = ["fit_plane", "frame_labels", "ground_plane_labels", "visible_segments"]


def fit_plane(points: np.ndarray) -> np.ndarray:
    """Least-squares plane ``[A, B, C, D]`` of ``(N, 3)`` points with unit normal and D >= 0."""
    p = np.asarray(points, np.float64)
    c = p.mean(axis=0)
    q = p - c
    w, v = np.linalg.eigh(q.T @ q)
    n = v[:, 0]
    d = -float(n @ c)
    if d < 0:
        n, d = -n, -d
    return np.array([*n, d])


def ground_plane_labels(world: World, res: RenderResult) -> np.ndarray:
    """The label plane of one depth pass (see the module docstring)."""
    ent = res.entity[::4, ::4]
    z = res.depth[::4, ::4]
    m = (ent == 0) & (z > 0)
    pose = res.pose
    if int(m.sum()) >= 30:
        intr = res.intr
        us = np.arange(0, intr.width, 4)
        vs = np.arange(0, intr.height, 4)
        U, V = np.meshgrid(us, vs)
        zz = z[m].astype(np.float64)
        pts = np.stack([(U[m] - intr.cx) / intr.fx * zz, (V[m] - intr.cy) / intr.fy * zz, zz], axis=1)
        return fit_plane(pts)
    x, y = pose.t[0], pose.t[1]
    hx, hy = world.ground.gradient(x, y)
    nw = np.array([-float(hx), -float(hy), -1.0])
    nw /= np.linalg.norm(nw)
    p0 = np.array([x, y, -float(world.ground.height(x, y))])
    dw = -float(nw @ p0)
    nc = pose.R.T @ nw
    dc = float(nw @ pose.t) + dw
    if dc < 0:
        nc, dc = -nc, -dc
    return np.array([*nc, dc])


def _clip_interval(a: np.ndarray, b: np.ndarray, camera: CameraModel) -> tuple[float, float]:
    """Parameter interval of segment a->b (camera frame) inside the image and the depth range."""
    d = camera.depth
    gs = []
    for p in (a, b):
        x, y, z = p
        gs.append([
            x - z * (-0.5 - d.cx) / d.fx,
            z * (d.width - 0.5 - d.cx) / d.fx - x,
            y - z * (-0.5 - d.cy) / d.fy,
            z * (d.height - 0.5 - d.cy) / d.fy - y,
            z - d.min_depth,
            d.max_depth - z,
        ])
    ga, gb = np.array(gs[0]), np.array(gs[1])
    s0, s1 = 0.0, 1.0
    for g0, g1 in zip(ga, gb, strict=True):
        if g0 < 0 and g1 < 0:
            return 1.0, 0.0
        if g0 < 0 <= g1:
            s0 = max(s0, g0 / (g0 - g1))
        elif g1 < 0 <= g0:
            s1 = min(s1, g0 / (g0 - g1))
    return s0, s1


def _runs(mask: np.ndarray, bridge: int = 2) -> list[tuple[int, int]]:
    """Inclusive index ranges of True runs, after filling False gaps of <= ``bridge`` samples."""
    m = mask.copy()
    if bridge > 0 and m.any():
        idx = np.flatnonzero(m)
        gaps = np.diff(idx)
        for i in np.flatnonzero((gaps > 1) & (gaps <= bridge + 1)):
            m[idx[i]:idx[i + 1]] = True
    edges = np.diff(np.r_[0, m.astype(np.int8), 0])
    starts = np.flatnonzero(edges == 1)
    ends = np.flatnonzero(edges == -1) - 1
    return list(zip(starts.tolist(), ends.tolist(), strict=True))


def visible_segments(pipe: PipeGeometry, res: RenderResult, camera: CameraModel) -> list[dict[str, Any]]:
    """Visible pieces of one pipeline's centre line: dicts with run, s0, s1, a, b (camera frame)."""
    pose = res.pose
    d = camera.depth
    runs_c = ((pipe.runs.reshape(-1, 3) - pose.t) @ pose.R).reshape(-1, 2, 3)
    out = []
    for k, (a, b) in enumerate(runs_c):
        s0, s1 = _clip_interval(a, b, camera)
        if s1 - s0 <= 1e-9:
            continue
        pa, pb = a + s0 * (b - a), a + s1 * (b - a)
        uva = np.array([d.fx * pa[0] / pa[2], d.fy * pa[1] / pa[2]])
        uvb = np.array([d.fx * pb[0] / pb[2], d.fy * pb[1] / pb[2]])
        n = max(2, int(np.ceil(np.linalg.norm(uvb - uva))) + 1)
        ss = np.linspace(s0, s1, n)
        P = a + ss[:, None] * (b - a)
        u = np.clip(np.rint(d.fx * P[:, 0] / P[:, 2] + d.cx), 0, d.width - 1).astype(np.int64)
        v = np.clip(np.rint(d.fy * P[:, 1] / P[:, 2] + d.cy), 0, d.height - 1).astype(np.int64)
        vis = res.entity[v, u] == pipe.entity
        for i0, i1 in _runs(vis):
            out.append({"run": k, "s0": float(ss[i0]), "s1": float(ss[i1]), "a": P[i0], "b": P[i1]})
    return out


def frame_labels(world: World, renderer: Renderer, depth_res: RenderResult, rgb_res: RenderResult,
                 camera: CameraModel, mission: Mission, frame: int, t: float) -> dict[str, Any]:
    """The spec label object of one frame (plus the extra fields documented above)."""
    plane = ground_plane_labels(world, depth_res)
    n, D = plane[:3], plane[3]
    min_len = 2.0 * min((p.radius * 2 for p in world.pipes), default=0.0)
    segments: list[dict[str, Any]] = []
    best_stretch = 0.0
    for pipe in world.pipes:
        pieces = visible_segments(pipe, depth_res, camera)
        stretch = 0.0
        prev = None
        for pc in pieces:
            L = float(np.linalg.norm(pc["b"] - pc["a"]))
            joined = prev is not None and prev["run"] + 1 == pc["run"] and prev["s1"] >= 1 - 1e-9 and pc["s0"] <= 1e-9
            stretch = stretch + L if joined else L
            best_stretch = max(best_stretch, stretch)
            prev = pc
            if min_len <= L:
                mid = (pc["a"] + pc["b"]) / 2.0
                segments.append({
                    "endpoints": [[round(float(v), 5) for v in pc["a"]], [round(float(v), 5) for v in pc["b"]]],
                    "height": round(float(n @ mid + D), 5),
                })
    intruders = _intruders(world, renderer, depth_res, rgb_res, mission)
    return {
        "frame": frame,
        "t": round(float(t), 6),
        "pipeline": bool(best_stretch >= mission.min_visible_length),
        "segments": segments,
        "plane": [round(float(v), 6) for v in plane],
        "intruders": intruders,
    }


def _bboxes(ent: np.ndarray, first: int) -> dict[int, tuple[int, int, int, int, int]]:
    """``entity -> (u0, v0, u1, v1, count)`` for entities >= ``first`` in an entity image."""
    flat = ent.ravel()
    idx = np.flatnonzero(flat >= first)
    if idx.size == 0:
        return {}
    e = flat[idx]
    order = np.argsort(e, kind="stable")
    e = e[order]
    idx = idx[order]
    v, u = np.divmod(idx, ent.shape[1])
    starts = np.flatnonzero(np.r_[True, e[1:] != e[:-1]])
    counts = np.diff(np.r_[starts, len(e)])
    u0 = np.minimum.reduceat(u, starts)
    u1 = np.maximum.reduceat(u, starts)
    v0 = np.minimum.reduceat(v, starts)
    v1 = np.maximum.reduceat(v, starts)
    return {int(e[s]): (int(a), int(b), int(c), int(dd), int(k)) for s, a, b, c, dd, k in zip(starts, u0, v0, u1, v1, counts, strict=True)}


def _intruders(world: World, renderer: Renderer, depth_res: RenderResult, rgb_res: RenderResult, mission: Mission):
    first = 1 + len(world.pipes)
    boxes = _bboxes(rgb_res.entity, first)
    dboxes = _bboxes(depth_res.entity, first)
    pose: Pose = depth_res.pose
    out = []
    for e in sorted(boxes):
        ent = world.entities[e]
        u0, v0, u1, v1, count = boxes[e]
        sil = renderer.silhouette_pixels(e, rgb_res.pose, rgb_res.intr)
        visible = 1.0 if not np.isfinite(sil) or sil <= 0 else min(1.0, count / sil)
        c = pose.R.T @ (ent.center - pose.t)
        db = dboxes.get(e)
        dist = ent.distance_to_pipeline
        out.append({
            "id": ent.label_id,
            "class": ent.kind,
            "third_party": ent.third_party,
            "in_row": bool(np.isfinite(dist) and dist <= mission.row_distance),
            "center": [round(float(v), 5) for v in c],
            "bbox": [u0, v0, u1 - u0 + 1, v1 - v0 + 1],
            "bbox_depth": None if db is None else [db[0], db[1], db[2] - db[0] + 1, db[3] - db[1] + 1],
            "visible": round(float(visible), 4),
            "pixels": count,
            "distance_to_pipeline": None if not np.isfinite(dist) else round(float(dist), 5),
        })
    return out
