"""Ground truth of the second renderer (``labels.jsonl`` of ``docs/rgbd-dataset.md``), from its
own geometry and its own clean depth / id buffers.

- ``plane``: least-squares plane (SVD) of the visible ground points of the clean depth pass
  (every 4th pixel), depth camera frame, unit normal, D > 0. Fewer than 50 ground points: the
  plane through the ground point straight below the camera with the local ground normal.
- ``segments``: each straight leg of each pipeline's centre line is sampled every 0.5 mm; a
  sample is *visible* when it projects inside the depth image, its depth is within
  ``[min_depth, max_depth]`` and the ray from the camera centre to it first hits this pipe
  within 3 radii of it (nothing in front). Runs of visible samples (gaps under 3 mm bridged)
  at least two diameters long are segments, endpoints ordered along the route, in the depth
  camera frame; ``height`` = distance of the segment's midpoint from ``plane``. Sensor noise
  and shadows do not hide a pipe: visibility is geometric. Endpoint error <= 0.25 mm.
- ``pipeline``: a connected visible stretch (segments meeting at a visible bend are joined)
  of at least ``min_visible_length``.
- ``intruders``: every object with at least one pixel in the RGB or depth id buffer:
  ``bbox`` / ``bbox_depth`` tight boxes of its pixels (``[u, v, w, h]``); an object seen
  only by the depth camera (the D435's depth field is wider than its colour one) gets as
  ``bbox`` its silhouette's box on the unbounded RGB image plane (outside the image) with
  ``pixels`` 0 and ``visible`` 0, and ``bbox_depth`` is null for one seen only in colour;
  ``pixels`` its RGB pixel count, ``visible`` = RGB pixels / pixels of its silhouette cast
  alone over the unbounded RGB image plane, ``center`` its 3D box centre (depth camera frame),
  ``distance_to_pipeline`` the horizontal distance from the convex hull of its footprint to
  the nearest pipeline centre line (the whole route), ``in_row`` = that distance <=
  ``row_distance``; ``third_party`` for excavator / truck / car / person.
"""

from __future__ import annotations

from typing import Any

import cv2
import numpy as np
import open3d as o3d

from tests.render2.camera import Pinhole, Profile
from tests.render2.render import CameraPose, DepthPass, cast
from tests.render2.scene import PIPE_ID, Flight, Scene, SceneObject

__all__ = ["footprint_distance", "frame_labels", "ground_plane", "visible_segments"]

SAMPLE_STEP = 0.0005
MAX_GAP = 0.003


def ground_plane(depth: DepthPass, pose: CameraPose, scene: Scene) -> list[float]:
    """``[A, B, C, D]`` of the visible ground, depth camera frame, D > 0."""
    sel = depth.ids[::4, ::4] == 0
    pts = pose.to_camera(depth.points[::4, ::4][sel])
    if len(pts) >= 50:
        c = pts.mean(axis=0)
        _, _, vt = np.linalg.svd(pts - c, full_matrices=False)
        n = vt[2]
    else:  # tangent plane below the camera (elevation gradient by central differences)
        x, y, h = float(pose.t[0]), float(pose.t[1]), 1e-3
        e = scene.ground.elevation
        gx = (e(x + h, y) - e(x - h, y)) / (2 * h)
        gy = (e(x, y + h) - e(x, y - h)) / (2 * h)
        n = pose.R.T @ np.array([gx, gy, 1.0]) / np.sqrt(1 + gx * gx + gy * gy)
        c = pose.to_camera(np.array([[x, y, -float(e(x, y))]]))[0]
    d = -float(n @ c)
    if d < 0:
        n, d = -n, -d
    return [*map(float, n), d]


def _runs(mask: np.ndarray, max_gap: int) -> list[tuple[int, int]]:
    """(first, last) index of the runs of True in ``mask``, gaps of <= ``max_gap`` bridged."""
    idx = np.flatnonzero(mask)
    if idx.size == 0:
        return []
    breaks = np.flatnonzero(np.diff(idx) > max_gap + 1)
    starts = np.concatenate([[idx[0]], idx[breaks + 1]])
    ends = np.concatenate([idx[breaks], [idx[-1]]])
    return list(zip(starts.tolist(), ends.tolist(), strict=True))


def visible_segments(scene: Scene, pose: CameraPose, profile: Profile, plane: list[float],
                     min_length: float) -> tuple[list[dict[str, Any]], bool]:
    """The ``segments`` and ``pipeline`` fields for one frame (see the module docstring)."""
    segments, longest = [], 0.0
    n, d = np.asarray(plane[:3]), plane[3]
    for k, pipe in enumerate(scene.pipelines):
        line = pipe.centre_line(scene.ground)
        chain, prev_end_visible = 0.0, False
        for a, b in zip(line[:-1], line[1:], strict=True):
            length = float(np.linalg.norm(b - a))
            s = np.linspace(0.0, 1.0, max(2, int(length / SAMPLE_STEP) + 1))
            pts = a + s[:, None] * (b - a)
            cam = pose.to_camera(pts)
            uv = profile.depth.project(cam)
            ok = profile.depth.inside(uv) & (cam[:, 2] >= profile.min_depth) & (cam[:, 2] <= profile.max_depth)
            ray = pts - pose.t
            hit = cast(scene, pose.t, ray)
            dist = np.linalg.norm(ray, axis=1)
            ok &= (hit["id"] == PIPE_ID + k) & (hit["t"] * dist >= dist - 1.5 * pipe.diameter)
            runs = [(i, j) for i, j in _runs(ok, int(MAX_GAP / SAMPLE_STEP))
                    if (s[j] - s[i]) * length >= 2 * pipe.diameter]
            if not runs:
                longest, chain, prev_end_visible = max(longest, chain), 0.0, False
                continue
            for r, (i, j) in enumerate(runs):
                e0, e1 = cam[i], cam[j]
                mid = 0.5 * (e0 + e1)
                segments.append({"endpoints": [np.round(e0, 5).tolist(), np.round(e1, 5).tolist()],
                                 "height": round(float(n @ mid + d), 5)})
                seg_len = float(np.linalg.norm(e1 - e0))
                joined = r == 0 and i == 0 and prev_end_visible
                chain = chain + seg_len if joined else seg_len
                longest = max(longest, chain)
            prev_end_visible = runs[-1][1] == len(s) - 1
            if not prev_end_visible:
                chain = 0.0
    return segments, longest >= min_length


def _bbox(mask: np.ndarray) -> list[int] | None:
    vs, us = np.nonzero(mask)
    if us.size == 0:
        return None
    return [int(us.min()), int(vs.min()), int(us.max() - us.min() + 1), int(vs.max() - vs.min() + 1)]


def silhouette(obj: SceneObject, pose: CameraPose, cam: Pinhole) -> tuple[int, list[int]]:
    """Pixel count and tight box ``[u, v, w, h]`` of ``obj``'s silhouette cast alone on the
    unbounded image plane of ``cam`` (the box may reach outside the image)."""
    pc = pose.to_camera(obj.mesh.vertices)
    if np.any(pc[:, 2] <= 1e-3):
        raise ValueError(f"object {obj.id} reaches behind the camera")
    uv = cam.project(pc)
    u = np.arange(int(np.floor(uv[:, 0].min())), int(np.ceil(uv[:, 0].max())) + 1)
    v = np.arange(int(np.floor(uv[:, 1].min())), int(np.ceil(uv[:, 1].max())) + 1)
    dirs = cam.rays(u, v).reshape(-1, 3) @ pose.R.T
    rays = np.concatenate([np.broadcast_to(pose.t, dirs.shape), dirs], axis=1).astype(np.float32)
    hit = np.isfinite(obj.raycaster().cast_rays(o3d.core.Tensor(rays))["t_hit"].numpy()).reshape(len(v), len(u))
    box = _bbox(hit)
    if box is None:  # thinner than a pixel: the vertices' box
        return 0, [int(u[0]), int(v[0]), len(u), len(v)]
    return int(hit.sum()), [box[0] + int(u[0]), box[1] + int(v[0]), box[2], box[3]]


def footprint_distance(obj: SceneObject, scene: Scene) -> float | None:
    """Horizontal distance (m) from the convex hull of ``obj``'s footprint to the nearest
    pipeline centre line (whole route); 0 when they overlap; None without a pipeline."""
    if not scene.pipelines:
        return None
    hull = cv2.convexHull(obj.mesh.vertices[:, :2].astype(np.float32)).reshape(-1, 2).astype(np.float64)
    best = np.inf
    for pipe in scene.pipelines:
        route = np.asarray(pipe.route, dtype=np.float64)
        pts = np.concatenate([np.linspace(a, b, max(2, int(np.linalg.norm(b - a) / 0.001)))
                              for a, b in zip(route[:-1], route[1:], strict=True)])
        inside = [cv2.pointPolygonTest(hull.astype(np.float32), (float(x), float(y)), False) >= 0 for x, y in pts[::5]]
        if any(inside):
            return 0.0
        a, b = hull, np.roll(hull, -1, axis=0)
        ab = b - a
        t = np.clip(np.einsum("pek,ek->pe", pts[:, None, :] - a[None], ab) / np.maximum((ab * ab).sum(1), 1e-12), 0, 1)
        closest = a[None] + t[..., None] * ab[None]
        best = min(best, float(np.linalg.norm(pts[:, None, :] - closest, axis=2).min()))
    return best


def frame_labels(flight: Flight, frame: int, t: float, pose: CameraPose, profile: Profile, depth: DepthPass,
                 rgb_ids: np.ndarray, mission: dict[str, Any], distances: dict[int, float | None]) -> dict[str, Any]:
    """One ``labels.jsonl`` object. ``distances``: :func:`footprint_distance` per object id."""
    scene = flight.scene
    plane = ground_plane(depth, pose, scene)
    segments, present = visible_segments(scene, pose, profile, plane, mission["min_visible_length"])
    intruders = []
    for obj in scene.objects:
        in_rgb, in_depth = rgb_ids == obj.id, depth.ids == obj.id
        pixels = int(in_rgb.sum())
        if pixels == 0 and not in_depth.any():
            continue
        full, outline = silhouette(obj, pose.rgb(profile), profile.rgb)
        lo, hi = obj.mesh.vertices.min(axis=0), obj.mesh.vertices.max(axis=0)
        dist = distances[obj.id]
        intruders.append({
            "id": obj.id, "class": obj.kind, "third_party": obj.third_party,
            "in_row": bool(dist is not None and dist <= mission["row_distance"]),
            "center": np.round(pose.to_camera(((lo + hi) / 2)[None])[0], 5).tolist(),
            "bbox": _bbox(in_rgb) if pixels else outline, "bbox_depth": _bbox(in_depth),
            "visible": round(min(1.0, pixels / full) if full else 0.0, 4), "pixels": pixels,
            "distance_to_pipeline": None if dist is None else round(dist, 5),
        })
    return {"frame": frame, "t": round(t, 6), "pipeline": bool(present), "segments": segments,
            "plane": [round(v, 7) for v in plane], "intruders": intruders}
