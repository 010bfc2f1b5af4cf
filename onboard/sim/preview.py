"""PNG montage of a recorded flight: depth colour map + RGB with the labels drawn.

For each chosen frame one row: the depth image (colour map, invalid pixels black) with the
truth segments (magenta, endpoints as dots) and the ground-plane normal (white arrow from
the plane point under the image centre); the RGB image with the segments projected through
``depth_to_rgb`` and the object boxes (red: third-party in the ROW, orange: third-party
outside it, cyan: clutter) with class and visible fraction.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import cv2
import numpy as np

from onboard.camera import CameraModel
from onboard.dataset import FlightReader

__all__ = ["draw_labels", "write_preview"]


def _depth_colour(raw: np.ndarray, camera: CameraModel) -> np.ndarray:
    z = camera.depth_to_metres(raw)
    valid = z > 0
    if valid.any():
        lo, hi = np.percentile(z[valid], [1, 99])
    else:
        lo, hi = 0.0, 1.0
    n = np.clip((z - lo) / max(hi - lo, 1e-6), 0, 1)
    img = cv2.applyColorMap((255 - n * 255).astype(np.uint8), cv2.COLORMAP_JET)
    img[~valid] = 0
    return img


def _pt(uv) -> tuple[int, int]:
    return int(round(float(uv[0]))), int(round(float(uv[1])))


def draw_labels(depth_img: np.ndarray, rgb: np.ndarray | None, truth: dict[str, Any], camera: CameraModel) -> tuple[np.ndarray, np.ndarray | None]:
    """Draw one label object on a depth colour map and the RGB image (both modified copies)."""
    d = depth_img.copy()
    r = None if rgb is None else rgb.copy()
    for seg in truth.get("segments", []):
        e = np.asarray(seg["endpoints"], float)
        uv = camera.project_depth(e)
        cv2.line(d, _pt(uv[0]), _pt(uv[1]), (255, 0, 255), 2, cv2.LINE_AA)
        for q in uv:
            cv2.circle(d, _pt(q), 4, (255, 255, 255), -1)
        if r is not None:
            uvr = camera.project_to_rgb(e)
            cv2.line(r, _pt(uvr[0]), _pt(uvr[1]), (255, 0, 255), 1, cv2.LINE_AA)
    plane = truth.get("plane")
    if plane:
        n = np.asarray(plane[:3], float)
        D = float(plane[3])
        ray = np.array([0.0, 0.0, 1.0])
        denom = n @ ray
        if abs(denom) > 1e-6:
            p0 = ray * (-D / denom)
            p1 = p0 + n * (0.25 * p0[2])
            uv = camera.project_depth(np.stack([p0, p1]))
            if np.all(np.isfinite(uv)):
                cv2.arrowedLine(d, _pt(uv[0]), _pt(uv[1]), (255, 255, 255), 2, tipLength=0.2)
    if r is not None:
        for obj in truth.get("intruders", []):
            u, v, w, h = obj["bbox"]
            if obj.get("third_party", True):
                col = (0, 0, 255) if obj.get("in_row") else (0, 165, 255)
            else:
                col = (255, 255, 0)
            cv2.rectangle(r, (u, v), (u + w - 1, v + h - 1), col, 1)
            txt = f"{obj['class']} {obj.get('visible', 1):.2f}"
            cv2.putText(r, txt, (u, max(10, v - 3)), cv2.FONT_HERSHEY_SIMPLEX, 0.38, col, 1, cv2.LINE_AA)
    status = f"frame {truth.get('frame')}  pipeline={truth.get('pipeline')}  segments={len(truth.get('segments', []))}"
    cv2.putText(d, status, (6, 16), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 255), 1, cv2.LINE_AA)
    return d, r


def write_preview(flight: str | Path, out: str | Path | None = None, n: int = 4) -> Path:
    """Write the montage of ``n`` frames spread over ``flight``; returns the PNG path."""
    reader = FlightReader(flight, skip_bad=True, with_truth=True)
    total = len(reader)
    if total == 0:
        raise ValueError(f"{flight}: no frames")
    idx = np.unique(np.linspace(0, total - 1, max(1, n)).round().astype(int))
    rows = []
    for i in idx:
        f = reader.read_frame(int(i))
        truth = reader.labels[int(i)] if int(i) < len(reader.labels) else {}
        dimg = _depth_colour(f.depth, reader.camera)
        dd, rr = draw_labels(dimg, f.rgb, truth, reader.camera)
        if rr is None:
            rr = np.zeros_like(dd)
        if rr.shape[:2] != dd.shape[:2]:
            rr = cv2.resize(rr, (dd.shape[1], dd.shape[0]))
        rows.append(np.hstack([dd, rr]))
    montage = np.vstack(rows)
    out = Path(out) if out is not None else Path(flight) / "preview.png"
    out.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(out), montage):
        raise OSError(f"{out}: cannot write preview image")
    return out
