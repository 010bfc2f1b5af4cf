"""Depth-based pipeline endpoint identification (thesis 4.3.2, steps a-g): the one entry point.

    det = PipelineDetector(camera, mission)
    for frame in source:
        result = det.detect(frame)          # PipelineDetection, never raises

Per frame: depth -> metres; RANSAC ground plane on 1 k points of a regular ~4 k-point grid,
seeded from the previous frame, then a least-squares refit on every grid point that follows the
*local* ground (a coarse grid of cell medians: gentle terrain undulation, see :mod:`.height`) --
the labels' plane is the best fit of all visible ground, bumps included (:mod:`.plane`);
height above the local ground (:mod:`.height`); Canny on the metric height map and the in-band
boundary filter of Algorithm 2 (:mod:`.edges`); straight lines (:mod:`.lines`, FastLineDetector
by default: it measured as accurate as Hough at a third of the time); pairs, cylinder fit,
extension to the visible ends, occlusions and bends (:mod:`.verify`). Reported heights and the
plane are against the fitted plane, as the spec defines them.

Every threshold comes from physical quantities, so the same code runs at rig and full scale and
on other sensors: the pipe diameter and maximum height (``mission.json``), the camera intrinsics
(pixel footprint at the measured range), and the frame's depth noise -- measured as the RMS of
the ground points about the local ground (the structured-light model ``sigma_z = 1.425e-3 z^2``,
Khoshelham & Oude Elberink 2012, only seeds the first frame, capped at a third of the pipe
radius, since another sensor may be far less noisy; the floor is the depth quantum). The
edge/line stage runs on a strided image only when the pipe is wider than ``target_pipe_px``
pixels there (full-scale pipes are tens of pixels wide); verification always uses
full-resolution points.

A frame that cannot be processed (all-zero depth, too little valid depth, wrong size or type,
no ground plane) returns ``pipeline=False`` with a ``reason``; an unexpected error inside the
pipeline is logged and returned the same way, so a long-running agent never stops on a frame.
"""

from __future__ import annotations

import logging
import math
import time
from collections import deque
from dataclasses import dataclass, fields, replace
from typing import Any

import cv2
import numpy as np

from onboard.camera import CameraModel
from onboard.mission import Mission
from onboard.perception.edges import height_edges
from onboard.perception.height import ground_cells, height_map, height_map_masked, ray_grid, upsample_cells
from onboard.perception.lines import DEFAULT_METHOD, LineDetector
from onboard.perception.plane import PlaneFit, fit_plane_lsq, ransac_plane
from onboard.perception.types import PipelineDetection, PipeSegment
from onboard.perception.verify import (
    Axis,
    Tolerances,
    _median,
    covered,
    dedupe_axes,
    extend_axis,
    join_bends,
    leftovers,
    lift_lines,
    pair_lines,
)

__all__ = ["DetectorParams", "PipelineDetector"]

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class DetectorParams:
    """Tuning of :class:`PipelineDetector`; all dimensionless or physical (no pixel constants).

    Noise: ``sigma_z = noise_k z^2`` (+ disparity quantisation ``quant_k z^2`` / sqrt(12)) is only
    the first frame's guess; the frame's measured ground residual rules. ``quant_k`` also decides
    whether the depth resolves the pipe's crown (the round-top test).
    """

    noise_k: float = 1.425e-3  # structured-light depth noise coefficient, 1/m
    quant_k: float = 2.85e-3  # disparity quantisation step coefficient, 1/m
    ground_grid_points: int = 4000  # regular subsample grid for the plane and the local ground
    ransac_points: int = 1000  # random part of that grid scoring the RANSAC hypotheses
    ransac_alpha: float = 0.99  # probability of one all-inlier sample
    ransac_sigmas: float = 3.0  # inlier threshold, in noise sigmas (capped at the pipe radius)
    max_ground_tilt_deg: float = 35.0  # ground normal vs. the mount's "down" (roll/pitch + slope)
    min_valid_fraction: float = 0.05  # of the image with depth
    target_pipe_px: float = 6.0  # edges/lines run strided when the pipe is wider than this
    band_sigmas: float = 4.0  # lowest in-band height, in noise sigmas (and >= pipe radius)
    edge_sigmas: float = 6.0  # Canny high threshold as a height step, in sigmas (and >= radius)
    line_method: str = DEFAULT_METHOD
    angle_tol_deg: float = 5.0
    spacing_tol: float = 0.05  # rim spacing tolerance around D - 1 px: half a pixel plus this many diameters
    min_length_diameters: float = 3.0  # Eq. 4-19 t_l, in diameters (and >= 20 footprints)
    min_support: float = 0.4  # inlier pixels / expected pixels along the segment
    max_rms_sigmas: float = 1.2  # radial residual RMS of a pipe, in sigmas (+ 0.1 r): a cylinder leaves the noise
    clearance_radii: float = 1.0  # pipe bottom above the local ground, in radii (and >= band_sigmas sigma); a hose: 0
    max_slope: float = 0.1  # axis slope against the ground plane (a pipe runs along the ground)
    max_below: float = 0.25  # share of a segment with something solid right under it (a wall)
    max_above: float = 0.25  # share of a segment with something standing over it (a building face)
    min_crown: float = 0.1  # cross-section curvature of the top, in 1/r (cylinder ~0.6, flat top 0)
    min_bend_deg: float = 4.0
    local_ground: bool = True  # local ground grid for the foreground tests and the plane refit
    local_ground_cell_diameters: float = 8.0  # cell size of that grid, in pipe diameters
    max_candidates: int = 12  # line pairs verified per frame (longest first)

    def __post_init__(self) -> None:
        if self.ransac_points < 50 or self.ground_grid_points < 100:
            raise ValueError("ransac_points must be >= 50 and ground_grid_points >= 100")
        if not 0 < self.ransac_alpha < 1:
            raise ValueError("ransac_alpha must be in (0, 1)")
        LineDetector(self.line_method)  # validates the name


def depth_step(z: np.ndarray, z_ref: float, quantum: float) -> float:
    """The depth quantisation step at the range ``z_ref`` (metres), measured on the readings ``z``
    (metres, > 0): the median spacing of the distinct depth levels within 5 % of ``z_ref``.

    It is ``1 / depth_scale`` for a sensor that quantises depth (5000 units/m: 0.2 mm) and grows as
    ``z^2`` for one that quantises disparity (Kinect: 2.85e-3 z^2, 2.9 mm at 1 m with 1000
    units/m), which the unit alone does not say; never below ``quantum`` (the unit), 0 readings
    are ignored.
    """
    z = z[::3]  # a third of the plane's grid is plenty for the level spacing
    near = z[np.abs(z - np.float32(z_ref)) <= np.float32(0.05 * z_ref)]
    if near.size < 20:
        return quantum
    levels = np.unique(near)
    if levels.size < 3:
        return max(quantum, float(np.ptp(levels)) if levels.size > 1 else quantum)
    return max(quantum, _median(np.diff(levels)))


@dataclass
class _GroundFit:
    """One frame's ground (step b): the RANSAC ``fit``, the refitted ``plane`` (camera frame,
    ``[A, B, C, D]``), the measured noise ``sigma`` (metres, floored at the quantum / sqrt(12)) and
    ``sigma_raw`` (unfloored), the measured depth step ``step_z`` and median range ``z_med``
    (metres), one full-resolution pixel's ``footprint`` at that range (metres), the pipe's image
    width ``width_px`` there, the local ground ``ground_cells`` (metres above the plane, None
    without a local ground) and their size ``cell`` in grid samples."""

    fit: PlaneFit
    plane: np.ndarray
    sigma: float
    sigma_raw: float
    step_z: float
    z_med: float
    footprint: float
    width_px: float
    ground_cells: np.ndarray | None
    cell: int


class PipelineDetector:
    """Per-frame pipeline detector with temporal state (the previous ground plane and noise).

    ``camera``: calibration of the depth images; ``mission``: pipe diameter, max height,
    minimum visible length; ``params``: any :class:`DetectorParams` field by name.
    """

    def __init__(self, camera: CameraModel, mission: Mission | None = None, **params: Any) -> None:
        names = {f.name for f in fields(DetectorParams)}
        unknown = set(params) - names
        if unknown:
            raise TypeError(f"unknown detector parameter(s): {', '.join(sorted(unknown))}")
        self.camera = camera
        self.mission = mission or Mission()
        self.params = replace(DetectorParams(), **params)
        self._lines = LineDetector(self.params.line_method)
        self._rng = np.random.default_rng(12345)
        dpt = camera.depth
        self._step = max(1, int(math.sqrt(dpt.width * dpt.height / float(self.params.ground_grid_points))))
        xr, yr = ray_grid(camera, self._step)
        self._sub_rays = (xr, yr)
        self._ray_cache: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        R = camera.camera_to_body.R
        self._down = R.T @ np.array([0.0, 0.0, 1.0])  # body z (down) in the camera frame
        self.debug: dict[str, Any] | None = None  # set to {} to collect per-frame internals
        self._scratch: dict[str, np.ndarray] = {}
        self.reset()

    def reset(self) -> None:
        """Forget the temporal state (previous plane and noise), e.g. between flights."""
        self._prev_plane: np.ndarray | None = None
        self._prev_sigma: float | None = None
        self._count = 0

    # ------------------------------------------------------------------ helpers
    def _model_sigma(self, z: float) -> float:
        p = self.params
        return math.hypot(p.noise_k * z * z, p.quant_k * z * z / math.sqrt(12.0))

    def _buf(self, name: str, shape: tuple[int, ...], dtype: type) -> np.ndarray:
        """A reused frame-sized array (fresh large allocations cost page faults every frame)."""
        b = self._scratch.get(name)
        if b is None or b.shape != tuple(shape) or b.dtype != dtype:
            b = self._scratch[name] = np.empty(shape, dtype)
        return b

    def _rays(self, stride: int) -> tuple[np.ndarray, np.ndarray]:
        r = self._ray_cache.get(stride)
        if r is None:
            r = ray_grid(self.camera, stride)
            self._ray_cache[stride] = r
        return r

    def _metres(self, data: Any) -> tuple[np.ndarray | None, str | None]:
        arr = np.asarray(data)
        d = self.camera.depth
        if arr.ndim != 2 or arr.shape != (d.height, d.width):
            dims = [arr.shape[1], arr.shape[0], *arr.shape[2:]] if arr.ndim >= 2 else list(arr.shape)
            shape = "x".join(map(str, dims)) if arr.ndim else "a scalar"
            return None, f"depth image is {shape}, camera expects {d.width}x{d.height}"
        if arr.dtype.kind == "f":
            z = np.nan_to_num(arr.astype(np.float32), nan=0.0, posinf=0.0, neginf=0.0)
            z[(z < d.min_depth) | (z > d.max_depth)] = 0.0
            return z, None
        if arr.dtype == np.uint16:
            # a scaled conversion (cv2.multiply by a scalar into float32 costs four times as much)
            z = cv2.addWeighted(arr, 1.0 / d.depth_scale, arr, 0.0, 0.0, dst=self._buf("z", arr.shape, np.float32),
                                dtype=cv2.CV_32F)
            cv2.threshold(z, d.max_depth, 0.0, cv2.THRESH_TOZERO_INV, dst=z)
            cv2.threshold(z, d.min_depth, 0.0, cv2.THRESH_TOZERO, dst=z)
            return z, None
        if arr.dtype.kind in "ui":
            return self.camera.depth_to_metres(arr), None
        return None, f"depth image has unsupported type {arr.dtype}"

    # ------------------------------------------------------------------ main
    def detect(self, frame_or_depth: Any, index: int | None = None) -> PipelineDetection:
        """Detect the pipeline in one frame (a :class:`~onboard.sources.Frame`, a raw uint16 depth
        image or a float depth image in metres). Never raises; see the module docstring."""
        t0 = time.perf_counter()
        depth = getattr(frame_or_depth, "depth", frame_or_depth)
        if index is None:
            index = int(getattr(frame_or_depth, "index", self._count))
        self._count = index + 1
        stages: dict[str, float] = {}
        try:
            res = self._detect(depth, index, stages)
        except Exception as exc:  # noqa: BLE001 - one bad frame must never stop the agent
            log.exception("frame %d: detector failed", index)
            res = PipelineDetection(index, False, reason=f"internal error: {type(exc).__name__}: {exc}")
        res.ms = (time.perf_counter() - t0) * 1000.0
        res.stages_ms = stages
        return res

    def _detect(self, depth: Any, index: int, stages: dict[str, float]) -> PipelineDetection:
        """Steps a-g of thesis 4.3.2 on one depth image; ``stages`` collects each step's time (ms)."""
        tic = time.perf_counter()

        def lap(name: str) -> None:
            nonlocal tic
            now = time.perf_counter()
            stages[name] = stages.get(name, 0.0) + (now - tic) * 1000.0  # the second pass adds to the first
            tic = now

        z, err = self._metres(depth)
        if z is None:
            return PipelineDetection(index, False, reason=err)
        gf = self._fit_ground(z, lap)
        if isinstance(gf, str):
            return PipelineDetection(index, False, reason=gf)
        tol, stride = self._first_pass_tolerances(gf)
        h, valid8, ground = self._height_above_ground(z, gf, stride)
        lap("height")
        # ---- c) + d) edges on the metric height map, boundary height filtration
        r = self.mission.pipe_diameter / 2.0
        step_hi = max(self.params.edge_sigmas * gf.sigma, r)
        lo, top = tol.band
        em = height_edges(h, valid8, tol.band, 0.5 * step_hi, step_hi, (-top, top + lo), scratch=self._scratch)
        lap("edges")
        # ---- e) straight lines, f) verification, g) endpoints: the first pass with the rules of
        # issue #3; when it finds no pipe, the second pass with the measured edge model
        fp_s = gf.footprint * stride
        min_len_px = 0.5 * tol.min_length / fp_s
        gap_px = max(3.0, gf.width_px / stride)
        debug = self.debug
        if debug is not None:
            debug.clear()
            debug.update(plane=gf.plane, sigma=gf.sigma, stride=stride, fit=gf.fit, cands=[])
        run = self._find(em.edges, em.height8, tol, False, z, gf.plane, ground, stride, min_len_px, gap_px, lap)
        if not run[0]:
            tol2 = self._measured_tolerances(tol, gf.sigma_raw, gf.step_z, gf.plane, gf.footprint)
            run2 = self._find(em.steps, em.height8, tol2, True, z, gf.plane, ground, stride, min_len_px, gap_px, lap)
            if run2[0] or run2[1] or run2[2] or not run[2]:
                run = run2  # its verdict is the more informative one
        return self._detection(index, gf.plane, run)

    def _grid_cloud(self, z: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray] | str:
        """a) The regular subsample grid (every ``self._step`` pixels) of ``z`` (metres): its depth
        image, the valid samples' grid rows / columns, their depths (float32, metres) and 3-D points
        ``(N, 3)`` (camera frame, metres); or the reason the frame has too little depth (the plane
        is then forgotten)."""
        st = self._step
        zs = z[::st, ::st]
        ok = zs > 0
        n_valid = int(ok.sum())
        frac = n_valid / zs.size
        if n_valid == 0:
            self.reset_plane()
            return "no valid depth"
        if frac < self.params.min_valid_fraction:
            self.reset_plane()
            return f"too little valid depth ({100 * frac:.1f} % of the image)"
        xr, yr = self._sub_rays
        vv, uu = np.nonzero(ok)
        zz = zs[vv, uu]
        return zs, vv, uu, zz, np.stack([xr[uu] * zz, yr[vv] * zz, zz], axis=1)

    def _fit_ground(self, z: np.ndarray, lap: Any) -> _GroundFit | str:
        """b) The ground plane: RANSAC on ``ransac_points`` of the grid (seeded by the previous
        frame's plane, inlier threshold from last frame's measured noise), then the least-squares
        refit on the grid points of the local ground; the frame's noise measured on them. Returns
        the fit or the reason there is none (the plane is then forgotten)."""
        p = self.params
        r = self.mission.pipe_diameter / 2.0
        cloud = self._grid_cloud(z)
        if isinstance(cloud, str):
            return cloud
        zs, vv, uu, zz, grid_pts = cloud
        pick = self._rng.choice(zz.size, p.ransac_points, replace=False) if zz.size > p.ransac_points else slice(None)
        z_med = _median(zz)
        quantum = 1.0 / self.camera.depth.depth_scale
        # noise: last frame's measurement; the structured-light model only seeds the first frame,
        # capped at a third of the pipe radius (another sensor may be far less noisy)
        sig0 = self._prev_sigma if self._prev_sigma is not None else min(self._model_sigma(z_med), r / 3.0)
        thr = min(max(p.ransac_sigmas * sig0, 2.0 * quantum), r)
        lap("depth")
        fit: PlaneFit | None = ransac_plane(
            grid_pts[pick], thr, alpha=p.ransac_alpha, prior=self._prev_plane, expected_normal=self._down,
            max_tilt=math.radians(p.max_ground_tilt_deg), rng=self._rng, refits=0 if p.local_ground else 2)
        if fit is None or fit.inlier_ratio < 0.2:
            self.reset_plane()
            lap("plane")
            return "no ground plane"
        fp = max(z_med, 1e-3) / self.camera.depth.fx  # one full-resolution pixel, metres
        width_px = self.mission.pipe_diameter / fp
        cell_g = max(2, int(round(p.local_ground_cell_diameters * width_px / self._step)))
        plane, sigma, cells = fit.plane, fit.sigma, None
        if p.local_ground:
            gate = min(max(4.0 * sig0, 2.0 * quantum), r)
            plane, sigma, cells = self._local_ground(zs, vv, uu, grid_pts, fit.plane, sigma, cell_g, gate)
        step_z = depth_step(zz, z_med, quantum)
        sigma_raw = sigma
        sigma = max(sigma, quantum / math.sqrt(12.0))
        self._prev_plane, self._prev_sigma = plane, sigma
        lap("plane")
        return _GroundFit(fit, plane, sigma, sigma_raw, step_z, z_med, fp, width_px, cells, cell_g)

    def _local_ground(self, zs: np.ndarray, vv: np.ndarray, uu: np.ndarray, grid_pts: np.ndarray, plane: np.ndarray,
                      sigma: float, cell_g: int, gate: float) -> tuple[np.ndarray, float, np.ndarray]:
        """Local ground on the subsample grid (cells of ``cell_g`` grid samples, heights up to half
        ``pipe_max_height``), then the plane refit on every grid point within ``gate`` metres of it
        (inliers of the local ground, not of the plane: the labels' plane is the best fit of all the
        visible ground, bumps included) and the noise as their RMS residual. Returns the plane, the
        noise (metres) and the local ground cells (heights above that plane)."""
        limit = 0.5 * self.mission.pipe_max_height
        hg = height_map(zs, plane, self._sub_rays)
        cells = ground_cells(hg, cell_g, limit)
        res = (hg - upsample_cells(cells, cell_g, hg.shape))[vv, uu]
        gnd = np.abs(res) <= gate
        if gnd.sum() >= 50:
            plane = fit_plane_lsq(grid_pts[gnd])
            # trimmed RMS, not MAD: with coarse disparity quantisation most readings of a flat
            # patch share one level and the MAD collapses, the RMS keeps the quantisation noise
            sigma = float(np.sqrt(np.mean(np.square(res[gnd], dtype=np.float64))))
            hg = height_map(zs, plane, self._sub_rays)
            cells = ground_cells(hg, cell_g, limit)
        return plane, sigma, cells

    def _first_pass_tolerances(self, gf: _GroundFit) -> tuple[Tolerances, int]:
        """The first pass's tolerances (the rules of issue #3) from the mission, the pixel
        footprint and the measured noise, and the stride of the edge / line stage (the pipe about
        ``target_pipe_px`` pixels wide there)."""
        p, m = self.params, self.mission
        r = m.pipe_diameter / 2.0
        sigma, fp = gf.sigma, gf.footprint
        rng_z = max(gf.z_med, 1e-3)
        stride = max(1, int(gf.width_px // p.target_pipe_px))
        fp_s = fp * stride
        lo = max(p.band_sigmas * sigma, r)
        # pipe_max_height holds at the supports; terrain dips between them raise the pipe (one diameter)
        top = m.pipe_max_height + max(3.0 * sigma, m.pipe_diameter)
        tol = Tolerances(
            radius=r,
            sigma=sigma,
            footprint=fp,
            band=(lo, top),
            # sub-pixel rims (verify.lift_lines) at the half-height crossing, each within a pixel
            # footprint of its silhouette (half a pixel of sampling, and the sensor's or renderer's
            # choice of surface for the boundary pixel: edge fattening or thinning by one pixel),
            # plus the mission's diameter tolerance; pair_lines widens this by the standard error
            # of the two fitted rim lines, from their measured scatter
            spacing=(m.pipe_diameter - fp_s - (0.5 * fp_s + p.spacing_tol * m.pipe_diameter),
                     m.pipe_diameter - fp_s + (0.5 * fp_s + p.spacing_tol * m.pipe_diameter)),
            parallel=max(0.25 * m.pipe_diameter, 2.0 * fp_s),
            angle=math.radians(p.angle_tol_deg),
            min_length=max(p.min_length_diameters * m.pipe_diameter, 20.0 * fp),
            radial=max(2.5 * sigma, fp, 0.2 * r),
            clearance=max(p.clearance_radii * r, p.band_sigmas * sigma),
            top=top,
            min_support=p.min_support,
            max_rms=p.max_rms_sigmas * sigma + 0.1 * r,
            join=max(6.0 * m.pipe_diameter, 20.0 * fp),
            min_bend=math.radians(p.min_bend_deg),
            max_slope=p.max_slope,
            max_below=p.max_below,
            max_above=p.max_above,
            min_crown=p.min_crown,
            crown_test=p.quant_k * rng_z * rng_z < 0.25 * r,
        )
        return tol, stride

    def _height_above_ground(self, z: np.ndarray, gf: _GroundFit, stride: int
                             ) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """The height map (metres above the local ground, float32) of the stride-``stride`` image,
        its validity (uint8 255 / 0), and the full-resolution local ground above the plane (None
        without a local ground grid)."""
        zp = np.ascontiguousarray(z[::stride, ::stride]) if stride > 1 else z
        valid8 = cv2.compare(zp, 0.0, cv2.CMP_GT, dst=self._buf("valid8", zp.shape, np.uint8))
        h = height_map_masked(zp, gf.plane, self._rays(stride), valid8, out=self._buf("h", zp.shape, np.float32),
                              scratch=self._buf("coef", zp.shape, np.float32))
        if gf.ground_cells is None:
            return h, valid8, None
        c = gf.cell * self._step
        gshape = (gf.ground_cells.shape[0] * c, gf.ground_cells.shape[1] * c)
        # a view of the padded upsampled grid: cv2 reads it with its row stride, no copy
        ground = upsample_cells(gf.ground_cells, c, z.shape, out=self._buf("ground", gshape, np.float32))
        gp = ground[::stride, ::stride] if stride > 1 else ground
        cv2.subtract(h, np.ascontiguousarray(gp) if stride > 1 else gp, dst=h, mask=valid8)
        return h, valid8, ground

    def _detection(self, index: int, plane: np.ndarray, run: tuple) -> PipelineDetection:
        """The frame's :class:`PipelineDetection` from a pass's result (see :meth:`_find`): the
        accepted axes as segments scored by support and residual, or the reason for no pipe."""
        m = self.mission
        present, axes, rejected, n_cands, n_segs, t = run
        segments = []
        if present:
            for a in axes:
                score = float(np.clip(a.support, 0.0, 1.0) * math.exp(-0.5 * (a.rms / max(t.max_rms, 1e-9)) ** 2))
                hmid = float(a.height_at(0.5 * (a.s0 + a.s1)))
                segments.append(PipeSegment(a.endpoints.astype(np.float64), hmid, score))
        reason = None
        if not present:
            if axes:
                reason = f"visible pipe shorter than {m.min_visible_length} m"
            elif rejected:
                reason = "no pipe: " + rejected[0]
            elif not n_cands:
                reason = "no line pair at pipe spacing" if n_segs else "no straight boundaries"
            else:
                reason = "no pipe"
        return PipelineDetection(index, present, plane=plane.copy(), segments=segments, reason=reason)

    def _measured_tolerances(self, tol: Tolerances, sigma_raw: float, step_z: float, plane: np.ndarray,
                             fp: float) -> Tolerances:
        """The second pass's tolerances: every one from what is measured on the frame.

        - noise ``sigma``: the ground residual, floored by the *measured* depth step (``depth_step``:
          ``1 / depth_scale`` or the disparity step at range) over sqrt(12), not the unit alone;
        - rim spacing ``D +- (2 footprints + spacing_tol D)``, widened in :func:`pair_lines` by the
          standard error of the two rim lines from their measured lateral scatter (the rims are
          sub-pixel half-height crossings, see :func:`lift_lines`);
        - the tests beside, under and on the silhouette (extend_axis) follow the measured edge
          reach (spacing off the diameter, edge blur) of each pair;
        - the crown test runs when the measured step is finer than a quarter radius or the measured
          noise dithers it (sigma >= step / 2), against a cylinder's curvature.
        """
        p, m = self.params, self.mission
        r = m.pipe_diameter / 2.0
        sigma = max(sigma_raw, step_z / math.sqrt(12.0))
        lo = max(p.band_sigmas * sigma, r)
        # the pipe's top is at most mission.json's pipe_max_height, plus the measured noise (the
        # first pass allows a diameter more for terrain dips between supports; a face leaving the
        # band at that height is then taken for a rim)
        top = m.pipe_max_height + 3.0 * sigma
        return replace(
            tol, sigma=sigma, band=(lo, top), top=top,
            spacing=(m.pipe_diameter - (2.0 * fp + p.spacing_tol * m.pipe_diameter),
                     m.pipe_diameter + (2.0 * fp + p.spacing_tol * m.pipe_diameter)),
            parallel=max(0.25 * m.pipe_diameter, 2.0 * fp),
            radial=max(2.5 * sigma, fp, 0.2 * r),
            clearance=max(p.clearance_radii * r, p.band_sigmas * sigma),
            max_rms=p.max_rms_sigmas * sigma + 0.1 * r,
            crown_test=step_z < 0.25 * r, crown_dithered=sigma >= 0.5 * step_z,
            normal=np.asarray(plane[:3], dtype=np.float64), fx=float(self.camera.depth.fx), edge_model=True)

    def _find(self, edges: np.ndarray, gray: np.ndarray | None, tol: Tolerances, profile: bool, z: np.ndarray, plane: np.ndarray,
              ground: np.ndarray | None, stride: int, min_len_px: float, gap_px: float, lap: Any) -> tuple:
        """Lines on ``edges``, lifted (``profile``: from measured edge profiles), paired, verified
        under ``tol``; returns (present, axes, rejected reasons, #candidates, #segments, tol)."""
        p, m, cam = self.params, self.mission, self.camera
        r = m.pipe_diameter / 2.0
        segs = self._lines.detect(edges, min_len_px, gap_px, gray=gray)
        lap("lines")
        lines3 = lift_lines(segs, stride, z, cam, plane, tol.band, ground, chunk_px=max(6.0 * min_len_px * stride, 80.0),
                            max_rms=r + 2.0 * tol.sigma, max_slope=p.max_slope, radius=r,
                            profile=profile)  # a rim lies within ~r of its fit
        cands = pair_lines(lines3, tol)
        axes: list[Axis] = []
        rejected: list[str] = []
        debug = self.debug
        if debug is not None:
            debug.update(tol=tol, lines=lines3, segments_px=segs)
        queue = deque(cands)
        budget = p.max_candidates
        while queue and budget > 0:
            c = queue.popleft()
            if covered(c, axes, tol):
                continue
            budget -= 1
            ax = extend_axis(c, z, cam, plane, tol, ground)
            if debug is not None:
                debug["cands"].append((c, ax))
            if ax is None:
                continue
            if "reason" in ax.meta:
                rejected.append(ax.meta["reason"])
                continue
            axes.append(ax)
            queue.extendleft(leftovers(c, ax, 0.5 * tol.min_length))  # the far side of an occluder
        axes = dedupe_axes(axes, tol)
        joins = join_bends(axes, tol)
        # connected chains: "pipeline present" when a chain is at least min_visible_length long
        parent = list(range(len(axes)))

        def find(i: int) -> int:
            while parent[i] != i:
                parent[i] = parent[parent[i]]
                i = parent[i]
            return i

        for i, j in joins:
            parent[find(i)] = find(j)
        chain_len: dict[int, float] = {}
        for i, a in enumerate(axes):
            chain_len[find(i)] = chain_len.get(find(i), 0.0) + a.length
        present = any(v >= m.min_visible_length for v in chain_len.values())
        lap("verify")
        return present, axes, rejected, len(cands), len(segs), tol

    def reset_plane(self) -> None:
        self._prev_plane = None
