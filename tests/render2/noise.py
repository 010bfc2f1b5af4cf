"""Depth noise of the second renderer, in **disparity** (the quantity a triangulating sensor
measures), with its own edge behaviour per sensor family.

Both models work on the clean depth ``z`` (metres, 0 = no surface) of one frame, the mask of
pixels whose surface the second viewpoint sees (projector or second imager, from the ray
caster) and ``|cos|`` of the incidence angle. Disparity ``d = fx * b / z`` (px), ``b`` the
baseline; a disparity error ``e`` px is a depth error ``z^2 e / (fx b)``.

``structured_light`` (Kinect v1 / Xtion):
  1. invalid where the projector's pattern does not reach (shadow, from the ray caster) and
     at grazing incidence;
  2. **edge dropout**: a background pixel next to a disparity jump of more than ``jump_px``
     (towards the nearer surface) fails to correlate with probability ``edge_drop``;
  3. disparity + white Gaussian ``sigma_disp`` + a correlated Gaussian field (``sigma_disp_corr``,
     correlation ``corr_px``: the correlation window), then quantised to ``disp_step`` px
     (1/8 px for the Kinect);
  4. random holes (seed rate ``hole_rate``, 1-5 px blobs).

``active_stereo`` (RealSense D4xx):
  1. invalid where the second imager does not see the point (the occlusion band beside
     every near edge) and at grazing incidence;
  2. **edge fattening**: a pixel (valid or occluded) within ``fatten_px`` of a measured surface
     more than ``jump_px`` nearer takes that surface's disparity with probability
     ``edge_fatten`` (the block-matching window straddles the edge);
  3. sub-pixel noise ``sigma_disp`` + a smooth bias field ``bias_disp`` (``corr_px``), steps
     of ``disp_step`` (1/32 px);
  4. random holes.

Both then drop everything outside ``[min_depth, max_depth]``; :func:`encode` rounds to the
PNG's ``depth_scale`` units.
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from tests.render2.camera import Profile

__all__ = ["active_stereo", "apply", "encode", "structured_light"]


def _correlated(shape: tuple[int, int], corr_px: float, rng: np.random.Generator) -> np.ndarray:
    """Zero-mean, unit-variance Gaussian field with a Gaussian correlation of ``corr_px`` px."""
    white = rng.standard_normal(shape).astype(np.float32)
    field = cv2.GaussianBlur(white, (0, 0), corr_px, borderType=cv2.BORDER_REFLECT)
    return field / max(float(field.std()), 1e-9)


def _holes(shape: tuple[int, int], rate: float, rng: np.random.Generator) -> np.ndarray:
    """Mask of random dropout blobs: seeds at ``rate`` per pixel grown to 1-5 px."""
    seeds = (rng.random(shape) < rate).astype(np.uint8)
    big = (rng.random(shape) < 0.3).astype(np.uint8) & seeds
    grown = cv2.dilate(seeds, np.ones((3, 3), np.uint8)) | cv2.dilate(big, np.ones((5, 5), np.uint8))
    return grown.astype(bool)


def _jump(disp: np.ndarray, radius: int) -> tuple[np.ndarray, np.ndarray]:
    """Largest disparity within ``radius`` px of each pixel and how much nearer it is (px)."""
    k = np.ones((2 * radius + 1, 2 * radius + 1), np.uint8)
    near = cv2.dilate(disp.astype(np.float32), k)
    return near, near - disp


def _to_depth(disp: np.ndarray, fb: float) -> np.ndarray:
    with np.errstate(divide="ignore"):
        return np.where(disp > 0, fb / np.where(disp > 0, disp, 1.0), 0.0)


def structured_light(z: np.ndarray, emitter_visible: np.ndarray, cos_incidence: np.ndarray, fx: float,
                     baseline: float, p: dict[str, float], rng: np.random.Generator) -> np.ndarray:
    """Kinect-v1-style noisy depth (metres, 0 = invalid); see the module docstring."""
    fb = fx * baseline
    valid = (z > 0) & emitter_visible & (cos_incidence > math.cos(math.radians(p["grazing_deg"])))
    disp = np.where(z > 0, fb / np.where(z > 0, z, 1.0), 0.0)
    _, rise = _jump(disp, 1)
    valid &= ~((rise > p["jump_px"]) & (rng.random(z.shape) < p["edge_drop"]))
    noisy = disp + p["sigma_disp"] * rng.standard_normal(z.shape) \
        + p["sigma_disp_corr"] * _correlated(z.shape, p["corr_px"], rng)
    step = p["disp_step"]
    noisy = np.round(noisy / step) * step
    valid &= ~_holes(z.shape, p["hole_rate"], rng)
    return np.where(valid, _to_depth(noisy, fb), 0.0)


def active_stereo(z: np.ndarray, second_visible: np.ndarray, cos_incidence: np.ndarray, fx: float,
                  baseline: float, p: dict[str, float], rng: np.random.Generator) -> np.ndarray:
    """RealSense-D4xx-style noisy depth (metres, 0 = invalid); see the module docstring."""
    fb = fx * baseline
    valid = (z > 0) & second_visible & (cos_incidence > math.cos(math.radians(p["grazing_deg"])))
    clean = np.where(z > 0, fb / np.where(z > 0, z, 1.0), 0.0)
    disp = np.where(valid, clean, 0.0)
    near, _ = _jump(disp, int(round(p["fatten_px"])))  # the nearest *measured* surface around
    fatten = (near - clean > p["jump_px"]) & (rng.random(z.shape) < p["edge_fatten"])
    disp = np.where(fatten, near, disp)
    valid |= fatten
    noisy = disp + p["sigma_disp"] * rng.standard_normal(z.shape) + p["bias_disp"] * _correlated(z.shape, p["corr_px"], rng)
    step = p["disp_step"]
    noisy = np.round(noisy / step) * step
    valid &= ~_holes(z.shape, p["hole_rate"], rng)
    return np.where(valid, _to_depth(noisy, fb), 0.0)


def apply(profile: Profile, z: np.ndarray, emitter_visible: np.ndarray, cos_incidence: np.ndarray,
          rng: np.random.Generator) -> np.ndarray:
    """The profile's noise model on one clean depth frame, then its range limits (metres)."""
    model = {"structured": structured_light, "stereo": active_stereo}[profile.noise]
    out = model(z, emitter_visible, cos_incidence, profile.depth.fx, profile.baseline, profile.params, rng)
    return np.where((out >= profile.min_depth) & (out <= profile.max_depth), out, 0.0)


def encode(z: np.ndarray, depth_scale: float) -> np.ndarray:
    """Metres -> 16-bit PNG units (``round(z * depth_scale)``, 0 stays 0)."""
    return np.clip(np.round(z * depth_scale), 0, 65535).astype(np.uint16)
