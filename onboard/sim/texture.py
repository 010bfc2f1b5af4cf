"""Seeded procedural ground textures (grass, dirt, gravel, mixed), BGR uint8.

Noise is fractal value noise made by upsampling random grids with OpenCV (fast, C++); colour
maps are applied per channel in float32, so a few-megatexel texture takes about a second.
Texel ``(row, col)`` covers world ``north = north0 + row * texel``, ``east = east0 + col * texel``.
"""

from __future__ import annotations

import cv2
import numpy as np

__all__ = ["ground_texture"]


def _up(small: np.ndarray, shape: tuple[int, int], interp: int = cv2.INTER_CUBIC) -> np.ndarray:
    return cv2.resize(small.astype(np.float32), (shape[1], shape[0]), interpolation=interp)


def _fractal(shape: tuple[int, int], cell_px: float, rng: np.random.Generator, octaves: int = 4, gain: float = 0.5) -> np.ndarray:
    """Fractal noise in [0, 1] (contrast-stretched) whose coarsest features are ``cell_px`` texels."""
    out = np.zeros(shape, np.float32)
    amp, total = 1.0, 0.0
    cell = max(cell_px, 1.0)
    for _ in range(octaves):
        ny = max(2, int(np.ceil(shape[0] / cell)) + 1)
        nx = max(2, int(np.ceil(shape[1] / cell)) + 1)
        cv2.scaleAdd(_up(rng.random((ny, nx), dtype=np.float32), shape), amp, out, dst=out)
        total += amp
        amp *= gain
        cell /= 2.0
        if cell < 1.5:
            break
    out *= np.float32(1.8 / total)
    out -= np.float32(0.4)
    np.clip(out, 0.0, 1.0, out=out)
    return out


def _ramp(c0, c1, w: np.ndarray) -> np.ndarray:
    """Per-channel ``c0 + (c1 - c0) * w`` -> ``(H, W, 3)`` float32."""
    out = np.empty(w.shape + (3,), np.float32)
    for k in range(3):
        np.multiply(w, np.float32(c1[k] - c0[k]), out=out[..., k])
        out[..., k] += np.float32(c0[k])
    return out


def _scale(col: np.ndarray, f: np.ndarray) -> np.ndarray:
    for k in range(3):
        col[..., k] *= f
    return col


def _blend(a: np.ndarray, b: np.ndarray, w: np.ndarray) -> np.ndarray:
    """``a + (b - a) * w`` in place in ``a``."""
    for k in range(3):
        ak = a[..., k]
        ak += (b[..., k] - ak) * w
    return a


def _grass(shape, texel, rng) -> np.ndarray:
    col = _ramp((35, 85, 55), (60, 140, 110), _fractal(shape, 0.08 / texel, rng, 3))  # BGR dark -> light green
    blades = rng.random(shape, dtype=np.float32)
    blades = cv2.blur(blades, (1, 5)) * np.float32(0.6) + cv2.blur(blades, (5, 1)) * np.float32(0.4)
    _scale(col, np.float32(0.7) + np.float32(0.6) * blades)
    dry = np.clip((_fractal(shape, 0.3 / texel, rng, 2) - np.float32(0.62)) * np.float32(1.6), 0, 1)
    for k, v in enumerate((8, 30, 55)):
        col[..., k] += dry * np.float32(v)
    return col


def _dirt(shape, texel, rng) -> np.ndarray:
    col = _ramp((55, 80, 105), (95, 125, 150), _fractal(shape, 0.15 / texel, rng, 4))
    f = rng.random(shape, dtype=np.float32)
    f *= np.float32(0.24)
    f += np.float32(0.88)
    pebbles = _up(rng.random((shape[0] // 3 + 1, shape[1] // 3 + 1), dtype=np.float32), shape, cv2.INTER_NEAREST)
    f[pebbles > 0.985] *= np.float32(0.6)
    return _scale(col, f)


def _gravel(shape, texel, rng) -> np.ndarray:
    stone_px = max(2, int(round(0.008 / texel))) if texel < 0.01 else 2
    stones = _up(rng.random((shape[0] // stone_px + 1, shape[1] // stone_px + 1), dtype=np.float32), shape, cv2.INTER_NEAREST)
    stones = cv2.GaussianBlur(stones, (3, 3), 0)
    w = _fractal(shape, 0.2 / texel, rng, 2)
    w += stones
    w *= np.float32(0.5)
    col = _ramp((105, 115, 125), (165, 170, 175), w)
    f = rng.random(shape, dtype=np.float32)
    f *= np.float32(0.3)
    f += np.float32(0.85)
    return _scale(col, f)


def ground_texture(shape: tuple[int, int], texel: float, style: str, patch_size: float, seed: int) -> np.ndarray:
    """A ``shape`` (rows, cols) BGR uint8 ground texture at ``texel`` metres per texel."""
    rng = np.random.default_rng(seed)
    if style == "grass":
        col = _grass(shape, texel, rng)
    elif style == "dirt":
        col = _dirt(shape, texel, rng)
    elif style == "gravel":
        col = _gravel(shape, texel, rng)
    else:
        col = _dirt(shape, texel, rng)
        w = np.clip((_fractal(shape, patch_size / texel, rng, 3) - np.float32(0.42)) * np.float32(4.0), 0.0, 1.0)
        _blend(col, _grass(shape, texel, rng), w)
        g = _fractal(shape, 1.7 * patch_size / texel, rng, 2)
        gw = np.clip((g - np.float32(0.68)) * np.float32(6.0), 0.0, 1.0)
        if gw.max() > 0:
            _blend(col, _gravel(shape, texel, rng), gw)
    return cv2.convertScaleAbs(col)
