"""Depth sensor model: structured-light noise, disparity quantisation, projector shadow, holes.

Applied to the true depth of the depth pass (metres along the optical axis):

1. **Projector shadow.** The IR projector sits ``projector_offset`` metres along the depth
   camera's x axis. A pixel ``u`` of depth ``z`` is lit by projector column
   ``u_p = u - fx * b / z``; along a row (the epipolar line) a pixel is in the projector's
   shadow when a pixel on the projector's side maps to a smaller projector column, i.e.
   when a nearer surface blocks the projector ray. For ``b > 0`` that is
   ``min_{j > i} u_p(j) < u_p(i)`` (a reverse cumulative minimum per row: vectorised, exact
   for the rendered depth). The shadow strip appears on the side of a near object away from
   the projector, ``fx * b * (1/z_near - 1/z_far)`` pixels wide (about 2 px beside the rig pipe).
2. **Noise.** Gaussian depth noise ``sigma_z = sigma_coeff * z^2 + sigma_const`` (Khoshelham
   & Oude Elberink 2012: 1.425e-3 z^2 m for the Kinect/Xtion).
3. **Quantisation** of disparity: inverse depth is rounded to steps of ``disparity_step``
   (1/m), i.e. depth steps of ``disparity_step * z^2`` (2.85e-3 z^2 m for the Kinect).
4. **Holes.** Blobs of about ``hole_size_px`` pixels covering ``hole_fraction`` of the image
   (thresholded smooth random field).
5. **Range.** Readings outside ``[min_depth, max_depth]`` are 0 (no reading).

The raw image is ``round(z * depth_scale)`` as uint16 (``camera.json``).

When ``noise`` holds a :class:`onboard.sim.noise.NoiseModel` (randomised flights), steps 1-4 are
that model's instead (structured light, active stereo or time of flight, see
:mod:`onboard.sim.noise`); the range check and the encoding stay the same.
"""

from __future__ import annotations

import cv2
import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from onboard.camera import CameraModel
from onboard.sim.noise import NoiseModel, apply_noise_model

__all__ = ["DepthSensor", "apply_depth_sensor", "projector_shadow"]


class DepthSensor(BaseModel):
    """Noise parameters of the depth sensor (defaults: Kinect / Xtion structured light)."""

    model_config = ConfigDict(extra="forbid")

    sigma_coeff: float = Field(1.425e-3, ge=0, description="sigma_z = sigma_coeff * z^2 (+ sigma_const), 1/m")
    sigma_const: float = Field(0.0, ge=0, description="range-independent noise, m")
    disparity_step: float = Field(2.85e-3, ge=0, description="inverse-depth quantisation step, 1/m (0 = off)")
    projector_offset: float = Field(0.075, description="projector position along the depth camera x axis, m")
    shadow_tolerance_px: float = Field(0.1, ge=0)
    hole_fraction: float = Field(0.01, ge=0, le=0.5, description="fraction of pixels lost in random holes")
    hole_size_px: float = Field(5.0, gt=0, description="typical hole diameter, pixels")
    enabled: bool = True
    noise: NoiseModel | None = Field(None, description="a randomised sensor's noise model (None: the fields above)")


def projector_shadow(z: np.ndarray, fx: float, baseline: float, tol_px: float = 0.1) -> np.ndarray:
    """Bool ``(H, W)`` pixels that the projector at ``baseline`` (m, along x) cannot light.

    ``z`` is the true depth in metres (0 or inf = nothing there: never occludes).
    """
    if baseline == 0:
        return np.zeros(z.shape, bool)
    H, W = z.shape
    u = np.arange(W, dtype=np.float32)[None, :]
    valid = (z > 0) & np.isfinite(z)
    with np.errstate(divide="ignore"):
        shift = np.where(valid, np.float32(fx * abs(baseline)) / np.where(valid, z, 1.0), 0.0).astype(np.float32)
    if baseline > 0:
        up = np.where(valid, u - shift, np.inf).astype(np.float32)
        rev = up[:, ::-1]
        cm = np.minimum.accumulate(rev, axis=1)[:, ::-1]
        nxt = np.empty_like(cm)
        nxt[:, :-1] = cm[:, 1:]
        nxt[:, -1] = np.inf
        return valid & (nxt < up - tol_px)
    up = np.where(valid, u + shift, -np.inf).astype(np.float32)
    cm = np.maximum.accumulate(up, axis=1)
    prv = np.empty_like(cm)
    prv[:, 1:] = cm[:, :-1]
    prv[:, 0] = -np.inf
    return valid & (prv > up + tol_px)


def _holes(shape: tuple[int, int], fraction: float, size_px: float, rng: np.random.Generator) -> np.ndarray:
    if fraction <= 0:
        return np.zeros(shape, bool)
    H, W = shape
    f = max(1.0, size_px / 2.0)
    h, w = max(4, int(H / f)), max(4, int(W / f))
    small = cv2.GaussianBlur(rng.random((h, w), dtype=np.float32), (0, 0), 0.8)
    field = cv2.resize(small, (W, H), interpolation=cv2.INTER_CUBIC)
    # the linear upsampling shrinks the extremes: calibrate the threshold on the upsampled field
    sub = field[:: max(1, H // 160), :: max(1, W // 200)]
    thr = float(np.quantile(sub, 1.0 - fraction))
    return field > thr


_BANKS: dict[tuple[int, int], np.ndarray] = {}


def _normal_bank(shape: tuple[int, int], rng: np.random.Generator) -> np.ndarray:
    """Standard-normal ``shape`` noise: a random window (and flip) of a fixed bank, cheap per frame."""
    if shape not in _BANKS:
        _BANKS[shape] = np.random.default_rng(54321).standard_normal((shape[0] + 96, shape[1] + 96), dtype=np.float32)
    dy, dx = (int(v) for v in rng.integers(0, 96, 2))
    out = _BANKS[shape][dy:dy + shape[0], dx:dx + shape[1]]
    k = int(rng.integers(4))
    if k & 1:
        out = out[::-1]
    if k & 2:
        out = out[:, ::-1]
    return out


def apply_depth_sensor(z_true: np.ndarray, camera: CameraModel, sensor: DepthSensor, rng: np.random.Generator,
                       albedo: np.ndarray | None = None) -> np.ndarray:
    """True depth (metres, 0 = nothing) -> raw uint16 depth image as the sensor would report it.

    ``albedo`` (float32 ``(H, W)`` in [0, 1], optional) is used only by a ``noise`` model.
    """
    d = camera.depth
    z = np.asarray(z_true, np.float32)
    valid = z > 0
    if not sensor.enabled:
        zz = np.where(valid, z, 0.0)
    elif sensor.noise is not None:
        zz = apply_noise_model(z, d.fx, sensor.noise, rng, albedo)
        valid = zz > 0
    else:
        shadow = projector_shadow(z, d.fx, sensor.projector_offset, sensor.shadow_tolerance_px)
        sigma = np.float32(sensor.sigma_coeff) * z * z + np.float32(sensor.sigma_const)
        zz = z + sigma * _normal_bank(z.shape, rng)
        if sensor.disparity_step > 0:
            step = np.float32(sensor.disparity_step)
            with np.errstate(divide="ignore", invalid="ignore"):
                q = np.rint(1.0 / (zz * step))
                zz = 1.0 / (q * step)
        valid &= ~shadow & (zz > 0) & np.isfinite(zz)
        valid &= ~_holes(z.shape, sensor.hole_fraction, sensor.hole_size_px, rng)
    valid &= (zz >= d.min_depth) & (zz <= d.max_depth)
    raw = np.zeros(z.shape, np.uint16)
    vals = np.rint(zz[valid] * np.float32(d.depth_scale))
    raw[valid] = np.clip(vals, 1, 65535).astype(np.uint16)
    return raw
