"""Height-above-ground maps and the local ground surface.

The height of the pixel ``(u, v)`` with depth ``z`` above the plane ``[A, B, C, D]`` is
``z * (A (u - cx) / fx + B (v - cy) / fy + C) + D``: one multiply-add per pixel with the ray
term precomputed, so no point cloud is built for the whole image (thesis 4.3.2.2 filters
the full cloud point by point).

Local ground (beyond the thesis, which assumes one plane): gentle terrain undulation -- the
simulated flights have Gaussian bumps of 1-2 cm under a 5 cm pipe -- leaves a smooth residual
of the same order as the pipe's clearance, so a hose lying on a bump would stand "above the
plane" like a pipe on posts, and a pipe's end over a bump would not see "ground". The residual
is modelled as a coarse grid of cell medians (cells several pipe diameters wide, so that a pipe,
post or hose never dominates one), cells with too few readings or an implausible level (a roof)
are filled from their neighbours, and the grid is interpolated bilinearly. It is measured on the
plane fit's subsample grid, so it costs well under a millisecond. The detector reports heights
against the plane (what the spec and the labels define) and uses the local ground for the
foreground tests and to select the ground points of the plane refit. Measured on the simulated
flights (200 frames each): with it, endpoint height std 0.03-0.05 cm on the rig flights and
99.5 % sensitivity at full scale; with a single plane (``local_ground=False``) 0.04-0.19 cm and
76 % at full scale, where 1.5 m bumps lie under a pipe 2-3.6 m up.
"""

from __future__ import annotations

import cv2
import numpy as np

from onboard.camera import CameraModel

__all__ = ["ground_cells", "height_map", "height_map_masked", "ray_grid", "upsample_cells"]


def ray_grid(camera: CameraModel, stride: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Ray slopes ``(u - cx) / fx`` per column and ``(v - cy) / fy`` per row at ``stride``, float32."""
    d = camera.depth
    u = np.arange(0, d.width, stride, dtype=np.float32)
    v = np.arange(0, d.height, stride, dtype=np.float32)
    return (u - np.float32(d.cx)) / np.float32(d.fx), (v - np.float32(d.cy)) / np.float32(d.fy)


def height_map(z: np.ndarray, plane: np.ndarray, rays: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
    """Height above ``plane`` (metres, float32) of every pixel of ``z`` (metres, 0 = invalid).

    ``rays`` comes from :func:`ray_grid` with the stride ``z`` was sampled at. Invalid pixels
    get NaN.
    """
    xr, yr = rays
    A, B, C, D = (np.float32(v) for v in plane)
    coef = (A * xr)[None, :] + (B * yr + C)[:, None]
    h = z * coef
    h += D
    h[z <= 0] = np.nan
    return h


def height_map_masked(z: np.ndarray, plane: np.ndarray, rays: tuple[np.ndarray, np.ndarray],
                      valid8: np.ndarray, out: np.ndarray | None = None,
                      scratch: np.ndarray | None = None) -> np.ndarray:
    """As :func:`height_map` but 0 (ground level) where ``valid8`` (uint8 0/255) is 0.

    ``out`` / ``scratch``: optional preallocated float32 arrays of ``z``'s shape (reusing them
    saves the page faults of fresh frame-sized allocations, about as costly as the arithmetic).
    """
    xr, yr = rays
    A, B, C, D = (float(v) for v in plane)
    coef = np.add((np.float32(A) * xr)[None, :], (np.float32(B) * yr + np.float32(C))[:, None], out=scratch)
    h = cv2.multiply(z, coef, dst=out)
    cv2.add(h, D, dst=h, mask=valid8)
    return h


def ground_cells(h: np.ndarray, cell: int, limit: float, min_fill: float = 0.25) -> np.ndarray:
    """Coarse local-ground grid (metres) under the height map ``h`` (NaN = invalid).

    Each ``cell x cell`` block gives the median of its valid heights; blocks with fewer than
    ``min_fill`` valid pixels or a median beyond ``+-limit`` (not ground: a roof, a vehicle)
    are filled with the mean of their valid neighbours (repeatedly), finally 0. Returns
    ``(ceil(H / cell), ceil(W / cell))`` float32.
    """
    H, W = h.shape
    cell = max(int(cell), 1)
    ny, nx = -(-H // cell), -(-W // cell)
    pad = np.full((ny * cell, nx * cell), np.nan, np.float32)
    pad[:H, :W] = h
    blocks = pad.reshape(ny, cell, nx, cell).transpose(0, 2, 1, 3).reshape(ny, nx, cell * cell)
    with np.errstate(all="ignore"):
        cnt = np.sum(np.isfinite(blocks), axis=2)
        srt = np.sort(blocks, axis=2)  # NaN sort last
        med = np.take_along_axis(srt, np.maximum(cnt // 2, 0)[..., None], axis=2)[..., 0]
    ok = (cnt >= max(1, int(min_fill * cell * cell))) & (np.abs(med) <= limit)
    g = np.where(ok, med, 0.0).astype(np.float32)
    if not ok.all():
        w = ok.astype(np.float32)
        k = np.ones((3, 3), np.float32)
        for _ in range(max(ny, nx)):
            if w.min() > 0:
                break
            num = cv2.filter2D(g * w, -1, k, borderType=cv2.BORDER_CONSTANT)
            den = cv2.filter2D(w, -1, k, borderType=cv2.BORDER_CONSTANT)
            fill = (w == 0) & (den > 0)
            if not fill.any():
                break
            g = np.where(fill, num / np.maximum(den, 1e-9), g).astype(np.float32)
            w = np.where(fill, 1.0, w).astype(np.float32)
        g[w == 0] = 0.0
    return g


def upsample_cells(cells: np.ndarray, cell: int, shape: tuple[int, int], out: np.ndarray | None = None) -> np.ndarray:
    """Bilinear interpolation of a cell grid (cell centres at ``(i + 0.5) * cell``) to ``shape`` pixels.

    ``out``: optional preallocated float32 ``(ny * cell, nx * cell)`` array.
    """
    ny, nx = cells.shape
    up = cv2.resize(cells.astype(np.float32), (nx * cell, ny * cell), dst=out, interpolation=cv2.INTER_LINEAR)
    return up[: shape[0], : shape[1]]
