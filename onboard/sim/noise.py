"""Depth-sensor noise models of the randomised generator, one function per physical effect.

The default simulator sensor (:mod:`onboard.sim.sensor`, Kinect structured light) stays as it
is; these models are used when ``DepthSensor.noise`` holds a :class:`NoiseModel` (the
randomised flights of :mod:`onboard.sim.randomize`). Every function takes the *true* depth
``z`` -- float32 ``(H, W)``, metres along the optical axis, 0 = nothing there -- and returns a
new float32 depth (0 = no reading) or a bool mask of lost pixels. Nothing here knows the scene:
the models act on what a sensor sees (depth, and for the time-of-flight amplitude the surface
albedo), so they apply to any renderer's depth.

Families (``NoiseModel.kind``):

- ``structured_light`` (Kinect v1, Xtion): triangulation against a projected dot pattern,
  disparity noise of a few hundredths of a pixel, disparity reported in 1/8 px steps;
  :func:`triangulation_depth`.
- ``stereo`` (active stereo, RealSense D4xx): the same triangulation with the D4xx's sub-pixel
  matching accuracy (0.05-0.1 px) and 1/32 px disparity steps, plus the band at the image edge
  the second imager does not see (:func:`stereo_invalid_band`) and foreground fattening of the
  matching window (:func:`foreground_fattening`).
- ``tof`` (time of flight, Kinect v2 / Azure Kinect / pmd): phase noise that grows with range,
  towards the image corners and on dark surfaces (:func:`tof_depth`), flying pixels on depth
  edges (:func:`flying_pixels`) and multipath bias near the ground (:func:`multipath_bias`).

Artefacts drawn for every family: projector / occlusion shadow on the side given by the sign
of ``baseline_m`` (:func:`onboard.sim.sensor.projector_shadow`), edge dropout
(:func:`edge_dropout`), holes (blobs of lost pixels), speckle (small islands of wrong depth,
:func:`speckle`) and lost readings on dark surfaces (:func:`low_signal_dropout`).
"""

from __future__ import annotations

from typing import Literal

import cv2
import numpy as np
from pydantic import BaseModel, ConfigDict, Field

__all__ = [
    "NoiseModel",
    "apply_noise_model",
    "correlated_normal",
    "depth_edges",
    "edge_dropout",
    "flying_pixels",
    "foreground_fattening",
    "low_signal_dropout",
    "multipath_bias",
    "speckle",
    "stereo_invalid_band",
    "tof_depth",
    "triangulation_depth",
]


class NoiseModel(BaseModel):
    """Parameters of one randomised depth sensor (units in the field names and descriptions)."""

    model_config = ConfigDict(extra="forbid")

    kind: Literal["structured_light", "stereo", "tof"]
    baseline_m: float = Field(0.075, description="projector / second imager / emitter offset along the depth "
                                                 "camera x axis, m; the sign puts the shadow on the left (> 0) "
                                                 "or the right (< 0) of near objects")
    shadow: bool = Field(True, description="pixels the projector (second imager) cannot see are lost")
    disparity_sigma_px: float = Field(0.06, ge=0, description="triangulation: disparity noise std, px")
    disparity_step_px: float = Field(0.125, ge=0, description="triangulation: disparity quantisation, px (0 = off)")
    correlation_px: float = Field(0.0, ge=0, description="std of the Gaussian that correlates the noise, px")
    fattening_px: int = Field(0, ge=0, le=4, description="stereo: foreground fattening half-width, px")
    tof_sigma_1m_m: float = Field(0.0015, ge=0, description="tof: range noise std at 1 m on albedo 0.5, m")
    tof_vignetting: float = Field(0.5, ge=0, description="tof: relative noise increase at the image corner")
    flying_fraction: float = Field(0.0, ge=0, le=1, description="tof: share of depth-edge pixels that fly")
    multipath_bias_m: float = Field(0.0, ge=0, description="tof: range bias in a concave ground corner, m")
    multipath_height_m: float = Field(0.03, gt=0, description="tof: height over which the bias decays, m")
    multipath_radius_m: float = Field(0.05, gt=0, description="tof: reach of the indirect light on the ground, m")
    edge_dropout_prob: float = Field(0.0, ge=0, le=1, description="probability of losing a depth-edge pixel")
    edge_dropout_px: int = Field(1, ge=0, le=4, description="how far from a depth edge pixels can drop, px")
    hole_fraction: float = Field(0.0, ge=0, le=0.5, description="share of pixels lost in random blobs")
    hole_size_px: float = Field(5.0, gt=0, description="typical hole diameter, px")
    speckle_fraction: float = Field(0.0, ge=0, le=0.1, description="share of pixels in speckle islands")
    speckle_size_px: int = Field(2, ge=1, le=8, description="speckle island diameter, px")
    speckle_rel: float = Field(0.05, ge=0, le=0.5, description="largest relative depth error of an island")
    dark_albedo: float = Field(0.0, ge=0, le=1, description="albedo below which readings may be lost")
    dark_dropout_prob: float = Field(0.0, ge=0, le=1, description="probability of losing a pixel darker than that")


def correlated_normal(shape: tuple[int, int], rng: np.random.Generator, correlation_px: float = 0.0) -> np.ndarray:
    """Standard-normal float32 field (unit std per pixel), Gaussian-correlated over ``correlation_px``.

    Block-matching sensors report a disparity per correlation window, so neighbouring errors
    are correlated; the blur is rescaled by ``1 / sqrt(sum(k^2))`` of the discrete kernel so that
    the per-pixel standard deviation stays 1.
    """
    n = rng.standard_normal(shape, dtype=np.float32)
    if correlation_px <= 0.3:
        return n
    k = cv2.getGaussianKernel(int(2 * np.ceil(3 * correlation_px) + 1), correlation_px, cv2.CV_64F).ravel()
    gain = 1.0 / float(np.sum(k * k))  # separable: sum over the 2-D kernel = (sum k^2)^2, std = sqrt of that
    out = cv2.sepFilter2D(n, cv2.CV_32F, k, k, borderType=cv2.BORDER_REFLECT)
    out *= np.float32(gain)
    return out


def triangulation_depth(z: np.ndarray, fx: float, baseline_m: float, sigma_px: float, step_px: float,
                        rng: np.random.Generator, correlation_px: float = 0.0) -> np.ndarray:
    """Depth measured by triangulation: disparity ``d = fx b / z`` with noise, quantised, inverted.

    Physics: a structured-light (projector + camera) or stereo (two cameras) sensor measures the
    disparity ``d = fx * b / z`` px with a matching error of ``sigma_px`` and reports it in steps
    of ``step_px``; ``z' = fx * b / d'``. To first order the depth error is
    ``sigma_z = z^2 * sigma_px / (fx * b)`` -- quadratic in range -- and the depth steps are
    ``z^2 * step_px / (fx * b)``. Sources: Khoshelham & Oude Elberink 2012 (Sensors 12, 1437):
    Kinect ``sigma_z = 1.425e-3 z^2`` m, i.e. ``sigma_px`` ~ 0.06 at fx = 580, b = 7.5 cm;
    disparity in 1/8 px: Konolige & Mihelich, "Technical description of Kinect calibration"
    (ROS wiki) and Smisek et al. 2011; RealSense D4xx: Grunnet-Jepsen et al., Intel white paper
    "Tuning depth cameras for best performance" (RMS error = z^2 * subpixel / (f * baseline),
    subpixel 0.05-0.1 px), disparity in 1/32 px. Pixels with ``z = 0`` stay 0.
    """
    z = np.asarray(z, np.float32)
    valid = z > 0
    fb = np.float32(fx * abs(baseline_m))
    with np.errstate(divide="ignore", invalid="ignore"):
        d = np.where(valid, fb / np.where(valid, z, 1.0), 0.0).astype(np.float32)
    if sigma_px > 0:
        d += np.float32(sigma_px) * correlated_normal(z.shape, rng, correlation_px)
    if step_px > 0:
        d = np.rint(d / np.float32(step_px)) * np.float32(step_px)
    ok = valid & (d > 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(ok, fb / np.where(ok, d, 1.0), 0.0).astype(np.float32)


def _radius2(shape: tuple[int, int]) -> np.ndarray:
    """Squared distance from the image centre, normalised to 1 at the corners."""
    H, W = shape
    u = (np.arange(W, dtype=np.float32) - (W - 1) / 2) / np.float32(W / 2)
    v = (np.arange(H, dtype=np.float32) - (H - 1) / 2) / np.float32(H / 2)
    return (u[None, :] ** 2 + v[:, None] ** 2) / np.float32(2.0)


def tof_depth(z: np.ndarray, sigma_1m_m: float, vignetting: float, rng: np.random.Generator,
              albedo: np.ndarray | None = None) -> np.ndarray:
    """Time-of-flight range noise: ``sigma = sigma_1m * z * (1 + vignetting * r^2) * sqrt(0.5 / albedo)``.

    Physics: a continuous-wave ToF camera measures the phase of the returned modulated light;
    shot noise gives ``sigma_phase ~ 1 / sqrt(A)`` for a returned amplitude ``A`` that falls as
    ``albedo / z^2`` and with the emitter's fall-off towards the image corners, so the range
    noise grows about linearly with range (``sqrt(z^2)``), towards the corners (``r`` = distance
    from the centre, 1 at a corner) and on dark surfaces. Sources: Lange & Seitz 2001 (IEEE J.
    Quantum Electron. 37, 390); Sarbolandi, Lefloch & Kolb 2015 (CVIU 139, 1): Kinect v2 noise
    1-3 mm at 1 m, growing with range and towards the image border. ``albedo`` None = 0.5.
    """
    z = np.asarray(z, np.float32)
    gain = np.float32(sigma_1m_m) * (np.float32(1.0) + np.float32(vignetting) * _radius2(z.shape))
    if albedo is not None:
        gain = gain * np.sqrt(np.float32(0.5) / np.clip(albedo, 0.05, 1.0)).astype(np.float32)
    out = z + z * gain * rng.standard_normal(z.shape, dtype=np.float32)
    return np.where(z > 0, out, 0.0).astype(np.float32)


def depth_edges(z: np.ndarray, jump_rel: float = 0.01, width_px: int = 1) -> np.ndarray:
    """Bool: pixels within ``width_px`` of a depth discontinuity larger than ``jump_rel * z``.

    A discontinuity is a 3x3 neighbourhood whose valid depths span more than ``jump_rel`` of
    the depth (1 cm at 1 m by default: well above the local slope of a surface seen nadir, below
    the 5 cm rise of the rig pipe). Lost pixels (0) are not edges by themselves.
    """
    z = np.asarray(z, np.float32)
    valid = z > 0
    zmax = cv2.dilate(z, np.ones((3, 3), np.uint8))
    zmin = cv2.erode(np.where(valid, z, np.float32(np.inf)), np.ones((3, 3), np.uint8))
    edge = valid & np.isfinite(zmin) & (zmax - zmin > np.float32(jump_rel) * z)
    if width_px > 1:
        k = np.ones((2 * width_px - 1, 2 * width_px - 1), np.uint8)
        edge = cv2.dilate(edge.astype(np.uint8), k).astype(bool) & valid
    return edge


def flying_pixels(z: np.ndarray, fraction: float, rng: np.random.Generator, jump_rel: float = 0.01) -> np.ndarray:
    """Time-of-flight mixed ("flying") pixels on depth edges; returns the new depth.

    Physics: a pixel whose footprint straddles a near and a far surface receives both returns;
    the phase of their sum lies between the two, so the pixel reports a depth in between,
    ``z = zmin + alpha (zmax - zmin)`` over its 3x3 neighbourhood with ``alpha ~ U(0.1, 0.9)``
    (the unknown share of each surface in the footprint). ``fraction`` of the edge pixels
    (:func:`depth_edges`) fly. Sources: Sarbolandi et al. 2015 (CVIU 139, 1), Reynolds et al.
    2011 ("Capturing time-of-flight data with confidence", CVPR).
    """
    z = np.asarray(z, np.float32)
    if fraction <= 0:
        return z.copy()
    valid = z > 0
    zmax = cv2.dilate(z, np.ones((3, 3), np.uint8))
    zmin = cv2.erode(np.where(valid, z, np.float32(np.inf)), np.ones((3, 3), np.uint8))
    fly = depth_edges(z, jump_rel) & (rng.random(z.shape, dtype=np.float32) < np.float32(fraction))
    alpha = rng.uniform(0.1, 0.9, z.shape).astype(np.float32)
    out = z.copy()
    out[fly] = zmin[fly] + alpha[fly] * (zmax[fly] - zmin[fly])
    return out


def multipath_bias(z: np.ndarray, fx: float, bias_m: float, height_m: float, radius_m: float) -> np.ndarray:
    """Time-of-flight multipath bias (metres, >= 0, to add to the range) near the ground.

    Physics: light the emitter sends to the ground is scattered onto a nearby raised surface
    (and back) and arrives with a longer path; mixed with the direct return it biases the
    measured range upwards. The bias is largest in the concave corner where an object meets
    the ground and fades with the height above the ground and with the distance from the
    raised object. With a downward-looking camera the local ground is the farthest surface
    around a pixel, so the height of a pixel above it is ``h = max(z within radius) - z``, and
    ``bias = bias_m * exp(-h / height_m) * c`` where ``c`` is the share of raised pixels
    (``h > height_m / 4``) within ``radius_m`` -- 0 on open ground, so a flat field is
    unbiased. Sources: Fuchs 2010 ("Multipath interference compensation in time-of-flight
    camera images", ICPR); Jimenez et al. 2014 (CVIU 123, 1); Sarbolandi et al. 2015.
    """
    z = np.asarray(z, np.float32)
    valid = z > 0
    if bias_m <= 0 or not valid.any():
        return np.zeros(z.shape, np.float32)
    zm = float(np.median(z[valid]))
    r = max(1, int(round(fx * radius_m / zm)))
    k = np.ones((2 * r + 1, 2 * r + 1), np.uint8)
    ground = cv2.dilate(z, k)
    h = np.where(valid, ground - z, 0.0).astype(np.float32)
    raised = (h > np.float32(height_m / 4)).astype(np.float32)
    c = cv2.blur(raised, (2 * r + 1, 2 * r + 1), borderType=cv2.BORDER_REFLECT)
    bias = np.float32(bias_m) * np.exp(-h / np.float32(height_m)) * c
    return np.where(valid, bias, 0.0).astype(np.float32)


def stereo_invalid_band(z: np.ndarray, fx: float, baseline_m: float) -> np.ndarray:
    """Bool: pixels of the reference imager whose match falls outside the second imager's image.

    Physics: the second imager, ``baseline_m`` along x, sees a point of column ``u`` at
    ``u - fx * b / z``; where that is off its sensor there is no match. With ``b > 0`` this is
    the band of about ``fx * b / z`` px at the left image edge (the RealSense D4xx "left invalid
    depth band", Intel D400 datasheet and white paper "Tuning depth cameras"), ``b < 0`` the right.
    """
    z = np.asarray(z, np.float32)
    valid = z > 0
    H, W = z.shape
    u = np.arange(W, dtype=np.float32)[None, :]
    with np.errstate(divide="ignore"):
        shift = np.where(valid, np.float32(fx * baseline_m) / np.where(valid, z, 1.0), 0.0)
    up = u - shift
    return valid & ((up < -0.5) | (up > W - 0.5))


def foreground_fattening(z: np.ndarray, half_width_px: int, jump_rel: float = 0.01) -> np.ndarray:
    """Stereo foreground fattening: near depth spreads ``half_width_px`` px across an edge (along rows).

    Physics: a block matcher assigns a window's dominant (textured, near) disparity to every
    pixel of the window, so background pixels within half a window of a near object's edge get
    the object's depth; across the epipolar lines (rows) the effect is strongest. A pixel takes
    the minimum depth of its row neighbourhood when that is nearer by more than
    ``jump_rel * z``. Sources: Scharstein & Szeliski 2002 (IJCV 47, 7), Hirschmueller 2008
    (PAMI 30, 328).
    """
    z = np.asarray(z, np.float32)
    if half_width_px <= 0:
        return z.copy()
    valid = z > 0
    zmin = cv2.erode(np.where(valid, z, np.float32(np.inf)), np.ones((1, 2 * half_width_px + 1), np.uint8))
    take = valid & np.isfinite(zmin) & (z - zmin > np.float32(jump_rel) * z)
    return np.where(take, zmin, z).astype(np.float32)


def edge_dropout(z: np.ndarray, prob: float, width_px: int, rng: np.random.Generator) -> np.ndarray:
    """Bool: depth-edge pixels lost with probability ``prob`` (within ``width_px`` of the edge).

    Physics: the correlation window of a structured-light or stereo matcher that straddles a
    depth discontinuity holds two disparities and fails its uniqueness / confidence test; a ToF
    pixel there has a low-confidence mixed return. Real depth images show ragged, partly empty
    object outlines (Khoshelham & Oude Elberink 2012; Sarbolandi et al. 2015).
    """
    if prob <= 0 or width_px <= 0:
        return np.zeros(np.shape(z), bool)
    return depth_edges(z, width_px=width_px) & (rng.random(np.shape(z), dtype=np.float32) < np.float32(prob))


def speckle(z: np.ndarray, fraction: float, size_px: int, rel: float, rng: np.random.Generator) -> np.ndarray:
    """Small islands of wrong depth (returns the new depth).

    Physics: a matcher occasionally locks on a wrong correlation peak; the error is shared by
    the few pixels of one window, giving islands of ``size_px`` pixels whose depth is off by a
    random relative error ``+-U(rel/2, rel)`` (same sign and size within an island). Sources:
    Hirschmueller 2008 and OpenCV ``filterSpeckles``, which exists to remove exactly these.
    """
    z = np.asarray(z, np.float32)
    if fraction <= 0 or rel <= 0:
        return z.copy()
    H, W = z.shape
    seeds = rng.random((H, W), dtype=np.float32) < np.float32(fraction / (size_px * size_px))
    blob = cv2.dilate(seeds.astype(np.uint8), np.ones((size_px, size_px), np.uint8)) if size_px > 1 else seeds.astype(np.uint8)
    n, lab = cv2.connectedComponents(blob, connectivity=4)
    if n <= 1:
        return z.copy()
    err = rng.uniform(rel / 2, rel, n).astype(np.float32) * rng.choice([-1.0, 1.0], n).astype(np.float32)
    err[0] = 0.0
    return np.where(z > 0, z * (np.float32(1.0) + err[lab]), 0.0).astype(np.float32)


def low_signal_dropout(albedo: np.ndarray | None, threshold: float, prob: float, rng: np.random.Generator) -> np.ndarray | None:
    """Bool: pixels of surfaces darker (in the near infrared) than ``threshold`` lost with ``prob``.

    Physics: the returned pattern / modulated light scales with the albedo; below a sensor's
    signal threshold (black plastic, wet asphalt) it reports nothing. None without ``albedo``.
    """
    if albedo is None or prob <= 0 or threshold <= 0:
        return None
    return (albedo < np.float32(threshold)) & (rng.random(albedo.shape, dtype=np.float32) < np.float32(prob))


def _holes(shape: tuple[int, int], fraction: float, size_px: float, rng: np.random.Generator) -> np.ndarray:
    from onboard.sim.sensor import _holes as sensor_holes

    return sensor_holes(shape, fraction, size_px, rng)


def apply_noise_model(z_true: np.ndarray, fx: float, model: NoiseModel, rng: np.random.Generator,
                      albedo: np.ndarray | None = None) -> np.ndarray:
    """True depth (metres, 0 = nothing) -> measured depth (metres, 0 = no reading) under ``model``.

    Order: losses that depend on the geometry (shadow, stereo band) and the geometric artefacts
    (fattening, flying pixels, multipath) act on the true depth, then the range noise, then the
    random losses (edge dropout on the true edges, holes, dark surfaces) and speckle.
    """
    from onboard.sim.sensor import projector_shadow

    z = np.asarray(z_true, np.float32)
    lost = ~(z > 0)
    if model.shadow and model.baseline_m != 0:
        lost |= projector_shadow(z, fx, model.baseline_m)
    geo = z
    if model.kind == "stereo":
        lost |= stereo_invalid_band(z, fx, model.baseline_m)
        geo = foreground_fattening(geo, model.fattening_px)
    if model.kind == "tof":
        geo = flying_pixels(geo, model.flying_fraction, rng)
        geo = geo + multipath_bias(z, fx, model.multipath_bias_m, model.multipath_height_m, model.multipath_radius_m)
        out = tof_depth(geo, model.tof_sigma_1m_m, model.tof_vignetting, rng, albedo)
    else:
        out = triangulation_depth(geo, fx, model.baseline_m, model.disparity_sigma_px, model.disparity_step_px, rng,
                                  model.correlation_px)
    lost |= edge_dropout(z, model.edge_dropout_prob, model.edge_dropout_px, rng)
    if model.hole_fraction > 0:
        lost |= _holes(z.shape, model.hole_fraction, model.hole_size_px, rng)
    dark = low_signal_dropout(albedo, model.dark_albedo, model.dark_dropout_prob, rng)
    if dark is not None:
        lost |= dark
    out = speckle(out, model.speckle_fraction, model.speckle_size_px, model.speckle_rel, rng)
    out[lost] = 0.0
    return out
