"""The pipe and right-of-way overlay of a frame in RGB pixels (frame events, alert snapshots)."""

from __future__ import annotations

import numpy as np

from onboard.camera import CameraModel
from onboard.mission import Mission
from onboard.perception.types import PipelineDetection

__all__ = ["overlay_px"]


def overlay_px(cam: CameraModel | None, det: PipelineDetection | None,
               mission: Mission | None) -> tuple[list, list]:
    """``(pipe, row)`` overlay of a frame in RGB pixels: the visible pipe centre lines
    (``[[u, v], [u, v]]`` each) and, with a ground plane and a mission, the right-of-way
    quadrilateral of each (``row_distance`` either side of the centre line dropped onto the plane)."""
    pipe: list = []
    polys: list = []
    if cam is None or det is None or not det.segments:
        return pipe, polys
    segs = np.stack([s.endpoints for s in det.segments])
    uv = cam.project_to_rgb(segs.reshape(-1, 3)).reshape(-1, 2, 2)
    pipe = [[[round(float(a), 1) for a in p] for p in s] for s in uv if np.all(np.isfinite(s))]
    if det.plane is not None and mission is not None:
        n = np.asarray(det.plane[:3], dtype=np.float64)
        for s in segs:
            side = np.cross(n, s[1] - s[0])
            norm = np.linalg.norm(side)
            if norm <= 0:
                continue
            side = side / norm * mission.row_distance
            ground = s - (s @ n + det.plane[3])[:, None] * n  # centre line dropped onto the plane
            q = cam.project_to_rgb(np.array([ground[0] + side, ground[1] + side, ground[1] - side, ground[0] - side]))
            if np.all(np.isfinite(q)):
                polys.append([[round(float(a), 1) for a in p] for p in q])
    return pipe, polys
