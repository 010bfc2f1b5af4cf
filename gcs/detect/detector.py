"""Third-party interference detection per frame (thesis 5.2): one entry point,
:meth:`InterferenceDetector.detect`.

Pipeline, all in the depth camera frame (metres) unless said otherwise:

1. **Foreground**: height above the local ground larger than a margin from the depth noise
   (``noise_sigmas`` x sigma(z), sigma the model's or this frame's measured one, whichever is
   larger; at least the ground roughness of the mission's scale).
   The local ground is the aircraft's plane ``n.p + D`` plus the terrain's undulation
   (:func:`~gcs.detect.ground.local_ground`, a morphological opening wider than any vehicle).
   The thesis removes the RANSAC plane's inliers with a fixed threshold; here the margin
   follows the sensor's range-dependent noise and mounds are not objects.
2. **Pipe removal**: points whose horizontal distance to a centre line (segment extended a few
   pipe diameters to cover endpoint error) is within the pipe radius + margin and that are no
   higher than the pipe's top (supports included) are pipe, not objects. A remaining cluster
   shaped like the pipe (width ~ pipe diameter, elongated, no higher than the pipe) is also
   dropped: that is a stretch of pipe the aircraft did not report.
3. **Objects**: 8-connected components of the foreground mask, merged when they are closer
   than ``merge_gap`` in 3D (an object cut by the pipe strip or by an occluding arm stays one
   object); components smaller than the mission-scaled minimum height or top area are noise.
   A component in the right-of-way that reaches outside it is split at its height plateaus (a low
   wall in the right-of-way touching an excavator outside it; steps of the frame's foreground
   margin, :meth:`InterferenceDetector._split_by_height`) when a part then lies outside it.
4. **Right-of-way**: horizontal point-to-*segment* distance (thesis Eq. 5-1/5-2 use the
   infinite line) of the object's closest part to the pipeline; the current segments, or the
   route remembered in the world frame when the pipe is not in view
   (:class:`~gcs.detect.row.RouteMemory`); no ROW decision when neither is known.
5. **RGB**: the object's points are projected into the RGB image through ``depth_to_rgb``
   (thesis Eq. 5-4, done on 3D points rather than on (u, v, d) as the thesis writes it, which
   is only correct for identical intrinsics) for its box and crop; then classified
   (:mod:`gcs.classify.fusion`); objects classified as clutter (buildings, trees, walls,
   hoses) are kept apart from the intruders.
6. **Localisation**: 3D centroid (camera frame), footprint centre on the ground, local NED
   through the pose and WGS84 through the home (pymap3d).

Where every threshold comes from (sizes are full scale, multiplied by the mission's scale):

- foreground margin: ``noise_sigmas`` x ``k z^2`` with ``k`` the larger of the noise model's and
  the one measured on this frame (:func:`~gcs.detect.ground.measured_noise_k`: MAD of the
  height above the local ground over z^2), at least the quantisation step's sigma
  (``depth_scale`` of camera.json) and the ground roughness (0.10 m: grass, stones);
- height split: levels and the step that ends a plateau are the foreground margin at the group's
  range (this frame's measured noise); the pieces' size and height tests are the smallest object's;
- ground window 8 m (wider than the widest vehicle, 3.4 m); merge gap 0.5 m; image kernels from
  these divided by the ground sampling distance ``z / fx`` (camera.json intrinsics, measured range);
- speckle filter only when the smallest object (``min_object_area_m2``) spans 2+ pixels at the
  measured range; pixels without depth do not count against a neighbour;
- object top: the height over 2 % of its pixels and over at least half the smallest object's
  pixel count at its range (:meth:`InterferenceDetector._median_and_top`); minimum height and
  area ``min_object_height_m``/``min_object_area_m2`` (DetectSettings, full scale);
- pipe: radius, diameter and highest centre line from mission.json, the strip's margin from the
  noise at the segments' range, segments extended by ``PIPE_EXTENSION_D`` diameters (the
  aircraft's endpoint error along the pipe); right-of-way half-width ``row_distance`` of mission.json;
- RGB: projection through camera.json's ``depth_to_rgb`` and RGB intrinsics, the mask grown by
  the depth pixel spacing seen in RGB (``fx_rgb / fx_depth``); class size priors in metres
  (:mod:`gcs.classify.fusion`) compared with the object's metric size, and the cascades'
  pixel size priors rescaled by ``fx_rgb / z`` (:class:`~gcs.classify.fusion.CascadeClassifier`).
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass

import cv2
import numpy as np

from gcs.classify.fusion import CLUTTER_CLASSES, Classifier, ObjectCandidate, default_classifier
from gcs.classify.stats import percentiles
from gcs.config import DetectSettings
from gcs.detect.ground import DepthNoise, fit_plane, local_ground, measured_noise_k, mission_scale, plane_basis
from gcs.detect.row import RouteMemory, segment_distances
from gcs.detect.types import FrameInterference, Intruder
from onboard.camera import CameraModel
from onboard.geometry import Pose
from onboard.mission import Mission
from onboard.perception.types import PipelineDetection

__all__ = ["Home", "InterferenceDetector"]

log = logging.getLogger(__name__)

#: Full-scale physical constants (metres) scaled by the mission; see DetectSettings for the rest.
GROUND_ROUGHNESS_M = 0.10  # bumps, grass, stones that are still "ground"
MERGE_GAP_M = 0.5  # parts of one object closer than this are one object
GROUND_WINDOW_M = 8.0  # wider than any vehicle (excavator ~3.4 m) and most tree crowns; narrower than terrain
MAX_POINTS_PER_OBJECT = 1500  # subsample for shape statistics and projections
#: The pipe removal covers each reported segment extended by this many pipe diameters at both ends
#: (the aircraft's endpoint error along the pipe, ~1-2 cm at rig scale, issue #14).
PIPE_EXTENSION_D = 4.0


def _ground_segments(segments: np.ndarray, basis: np.ndarray) -> np.ndarray:
    """``(M, 2, 3)`` camera-frame segments -> ``(M, 2, 2)`` ground-plane coordinates (e1, e2)."""
    return segments @ basis[:2].T


def _segment_distance_2d(xy: np.ndarray, seg2: np.ndarray) -> np.ndarray:
    """Distance ``(N,)`` of ground points ``(N, 2)`` to the nearest of ``(M, 2, 2)`` ground
    segments: the horizontal point-to-segment distance of :func:`gcs.detect.row.segment_distances`,
    done in the plane's 2D coordinates on ``(N, M)`` arrays per axis."""
    a = seg2[:, 0]
    ab = seg2[:, 1] - a
    denom = ab[:, 0] * ab[:, 0] + ab[:, 1] * ab[:, 1]
    denom = np.where(denom > 0, denom, 1.0)
    px = xy[:, :1] - a[None, :, 0]  # (N, M)
    py = xy[:, 1:] - a[None, :, 1]
    t = (px * ab[:, 0] + py * ab[:, 1]) / denom
    np.clip(t, 0.0, 1.0, out=t)
    px -= t * ab[:, 0]
    py -= t * ab[:, 1]
    px *= px
    py *= py
    px += py
    return np.sqrt(px.min(axis=1))


def _line_distance_2d(xy: np.ndarray, seg2: np.ndarray) -> np.ndarray:
    """Horizontal distance ``(N,)`` of ground points to the nearest *infinite line* through one of
    the ground segments (``inf`` when no segment has a length)."""
    a = seg2[:, 0]
    d = seg2[:, 1] - a
    length = np.sqrt(d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1])
    good = length > 0
    if not good.any():
        return np.full(xy.shape[0], np.inf)
    a, d = a[good], d[good] / length[good, None]
    cross = (xy[:, :1] - a[None, :, 0]) * d[:, 1] - (xy[:, 1:] - a[None, :, 1]) * d[:, 0]  # (N, M)
    return np.abs(cross).min(axis=1)


def _footprint(xy: np.ndarray) -> tuple[float, float]:
    """Length and width (metres, >= 0.1 mm) of a footprint from its points' ground coordinates
    ``(N, 2)``: the 1-99 % extent along and across their principal axis (the 2x2 covariance's
    principal axis in closed form)."""
    d = xy - xy.mean(axis=0)
    if d.shape[0] > 2:
        sxx, syy, sxy = float(d[:, 0] @ d[:, 0]), float(d[:, 1] @ d[:, 1]), float(d[:, 0] @ d[:, 1])
        angle = 0.5 * np.arctan2(2.0 * sxy, sxx - syy)
    else:
        angle = 0.5 * np.pi
    c, s = np.cos(angle), np.sin(angle)
    proj = d @ np.array([[c, -s], [s, c]])  # principal axis first
    lo, hi = percentiles(proj, (1.0, 99.0))
    return max(float(hi[0] - lo[0]), 1e-4), max(float(hi[1] - lo[1]), 1e-4)


def _join_groups(comps: list[np.ndarray], touch: list[dict[int, tuple[float, float, float]]],
                 tol: float) -> list[np.ndarray]:
    """Union of pixel groups whose stretches ``(lo, hi, side)`` along the same centre line
    overlap (within ``tol``) from opposite sides; ``touch[i]`` maps segment -> stretch."""
    k = len(comps)
    parent = list(range(k))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    touching = [i for i in range(k) if touch[i]]
    for a_i, i in enumerate(touching):
        for j in touching[a_i + 1:]:
            for m_i, (lo_i, hi_i, side_i) in touch[i].items():
                other = touch[j].get(m_i)
                if other is None:
                    continue
                lo_j, hi_j, side_j = other
                if side_i != side_j and lo_i <= hi_j + tol and lo_j <= hi_i + tol:
                    parent[find(j)] = find(i)
                    break
    groups: dict[int, list[np.ndarray]] = {}
    for i in range(k):
        groups.setdefault(find(i), []).append(comps[i])
    return [np.concatenate(v) if len(v) > 1 else v[0] for v in groups.values()]


@dataclass(frozen=True)
class _ObjectContext:
    """What describing the objects of one frame needs: the processed depth image as flat arrays
    (``z`` metres, ``flat_h`` height above the local ground, ``flat_gain`` = n . ray), its size,
    the ground ``plane`` and its ``basis`` (rows e1, e2, n), ``pix_area`` (m^2 per pixel at 1 m),
    the RGB image, the right-of-way segments (camera frame ``(M, 2, 3)`` and ground coordinates
    ``seg2`` ``(M, 2, 2)``; ``seg2_ext`` the same extended as for the pipe removal) and the pipe's
    half-width with its margin, metres."""

    z: np.ndarray
    w_img: int
    h_img: int
    flat_h: np.ndarray
    flat_gain: np.ndarray
    plane: np.ndarray
    basis: np.ndarray
    pix_area: float
    rgb: np.ndarray | None
    row_segments: np.ndarray
    seg2: np.ndarray
    pipe_half: float
    seg2_ext: np.ndarray


@dataclass(frozen=True)
class Home:
    """The autopilot's home (origin of the local NED frame), WGS84 degrees and metres."""

    lat: float
    lon: float
    alt: float = 0.0


class InterferenceDetector:
    """Finds third-party objects in one RGB-D frame; keeps the route memory across frames.

    ``world_frame`` names the axes of the poses' world frame: ``"ned"`` (the autopilot's
    local frame, default) or ``"enu"``; local NED output is converted accordingly.
    """

    def __init__(
        self,
        camera: CameraModel,
        mission: Mission,
        classifier: Classifier | None = None,
        settings: DetectSettings | None = None,
        home: Home | None = None,
        world_frame: str = "ned",
        noise: DepthNoise | None = None,
    ):
        self.camera = camera
        self.mission = mission
        self.settings = settings or DetectSettings()
        self.classifier = classifier if classifier is not None else default_classifier()
        self.home = home
        if world_frame not in ("ned", "enu"):
            raise ValueError(f"world_frame must be 'ned' or 'enu', got {world_frame!r}")
        self.world_frame = world_frame
        self.noise = noise or DepthNoise.for_depth_scale(camera.depth.depth_scale)
        self.scale = mission_scale(mission)
        s = self.settings
        self.min_height = s.min_object_height_m * self.scale
        self.min_area = s.min_object_area_m2 * self.scale**2
        self.roughness = GROUND_ROUGHNESS_M * self.scale
        self.merge_gap = MERGE_GAP_M * self.scale
        self.ground_window = GROUND_WINDOW_M * self.scale
        self._margin_floor = max(self.roughness, self.settings.noise_sigmas * self.noise.q / np.sqrt(12.0))
        self.route = RouteMemory(
            merge_tol=mission.pipe_diameter,
            max_age_s=s.route_memory_s,
        )
        self._last_plane: np.ndarray | None = None
        self._frame_k = self.noise.k  # this frame's depth noise coefficient (set by _foreground)
        self._last_plane_t = -np.inf
        step = s.step
        xr, yr = camera._rays
        self._xr = xr[::step].astype(np.float32)
        self._yr = yr[::step].astype(np.float32)
        self._step = step
        # 3x3 cross kernel for closing the one-pixel gaps left by flying pixels
        self._kernel = cv2.getStructuringElement(cv2.MORPH_CROSS, (3, 3))
        self._disc: dict[int, np.ndarray] = {}
        # raw depth unit -> metres (0 outside the sensor's range) for every uint16 value: one gather per frame
        self._metres = camera.depth_to_metres(np.arange(65536, dtype=np.uint16))
        self._grow: dict[int, np.ndarray] = {}
        ext = camera.depth_to_rgb
        self._r_rgb = np.ascontiguousarray(ext.R.T.astype(np.float32))
        self._t_rgb = ext.t.astype(np.float32)

    # ------------------------------------------------------------------ helpers
    def _plane(self, detection: PipelineDetection | None, z: np.ndarray, valid: np.ndarray,
               t: float) -> np.ndarray | None:
        if detection is not None and detection.plane is not None:
            plane = np.asarray(detection.plane, dtype=np.float64).reshape(4)
            if np.all(np.isfinite(plane)) and abs(np.linalg.norm(plane[:3]) - 1.0) < 1e-2:
                self._last_plane, self._last_plane_t = plane, t
                return plane
        if self._last_plane is not None and t - self._last_plane_t <= 1.0:
            return self._last_plane
        idx = np.flatnonzero(valid)[:: max(1, int(valid.sum()) // 4000 + 1)]
        sample = self._points(z, idx)
        zmed = float(np.median(sample[:, 2])) if sample.size else 1.0
        plane = fit_plane(sample, threshold=float(4 * self.noise.sigma(zmed)) + self.roughness)
        if plane is not None:
            self._last_plane, self._last_plane_t = plane, t
        return plane

    def _points(self, z: np.ndarray, idx: np.ndarray) -> np.ndarray:
        """Camera-frame points ``(N, 3)`` float32 of flat pixel indices of the processed image."""
        w = z.shape[1]
        zz = z.reshape(-1)[idx]
        out = np.empty((idx.size, 3), dtype=np.float32)
        np.multiply(self._xr[idx % w], zz, out=out[:, 0])
        np.multiply(self._yr[idx // w], zz, out=out[:, 1])
        out[:, 2] = zz
        return out

    def _band(self, segments: np.ndarray, half_width: float) -> np.ndarray | None:
        """Processed-image mask of pixels within ~``half_width`` (metres) of the segments' images."""
        d = self.camera.depth
        s = self._step
        uv = self.camera.project_depth(segments.reshape(-1, 3)).reshape(-1, 2, 2) / s
        if not np.all(np.isfinite(uv)):
            return None
        h, w = (d.height + s - 1) // s, (d.width + s - 1) // s
        mask = np.zeros((h, w), dtype=np.uint8)
        zs = np.maximum(segments[..., 2].min(axis=1), 1e-3)
        for (p0, p1), zseg in zip(uv, zs, strict=True):
            thick = int(np.ceil(2.0 * half_width * d.fx / zseg / s)) + 3
            cv2.line(mask, (int(round(p0[0])), int(round(p0[1]))), (int(round(p1[0])), int(round(p1[1]))), 1,
                     thickness=max(thick, 1))
        return mask.astype(bool)

    def _local_ned(self, p_world: np.ndarray) -> np.ndarray:
        if self.world_frame == "ned":
            return p_world
        e, n, u = p_world
        return np.array([n, e, -u])

    # ----------------------------------------------------------------- entry
    def detect(
        self,
        depth: np.ndarray,
        rgb: np.ndarray | None,
        detection: PipelineDetection | None,
        pose: Pose | None = None,
        t: float | None = None,
        frame: int | None = None,
    ) -> FrameInterference:
        """Objects in one frame.

        ``depth``: raw uint16 ``(H, W)``; ``rgb``: BGR ``(H', W', 3)`` or None; ``detection``:
        the aircraft's pipeline result for this frame (plane + segments) or None; ``pose``:
        depth camera in the world frame when known; ``t``: timestamp, seconds.
        """
        t0 = time.perf_counter()
        t = float(time.monotonic() if t is None else t)
        fidx = int(frame if frame is not None else (detection.frame if detection is not None else 0))
        stages: dict[str, float] = {}
        out = FrameInterference(frame=fidx, ms=0.0, stages_ms=stages)
        cam = self.camera
        try:
            cam.check_depth_shape(depth)
        except ValueError as exc:
            out.reason = str(exc)
            return out
        s = self._step
        raw = depth[::s, ::s] if s > 1 else depth
        # cam.depth_to_metres by look-up for the usual raw uint16 (any other type the general way)
        z = np.take(self._metres, raw) if raw.dtype == np.uint16 else cam.depth_to_metres(raw)
        valid = z > 0
        plane = self._plane(detection, z, valid, t)
        stages["cloud"] = (time.perf_counter() - t0) * 1e3
        if plane is None:
            out.reason = "no ground plane"
            out.ms = (time.perf_counter() - t0) * 1e3
            return out
        out.plane = plane
        height, gain, gsd, fg = self._foreground(z, valid, plane)
        t1 = time.perf_counter()
        stages["foreground"] = (t1 - t0) * 1e3 - stages["cloud"]
        row_segments, out.row_source, pipe_heights = self._row_segments(detection, plane, t, pose)
        m_pipe = self._remove_pipe(fg, z, height, plane, row_segments, pipe_heights)
        t2 = time.perf_counter()
        stages["pipe"] = (t2 - t1) * 1e3
        objects = self._objects(fg, height, gain, z, plane, rgb, row_segments, gsd, self.mission.pipe_radius + m_pipe)
        t3 = time.perf_counter()
        stages["objects"] = (t3 - t2) * 1e3
        self._sort_objects(out, objects, pose)
        out.ms = (time.perf_counter() - t0) * 1e3
        stages["localise"] = out.ms - (t3 - t0) * 1e3
        return out

    def _foreground(self, z: np.ndarray, valid: np.ndarray, plane: np.ndarray
                    ) -> tuple[np.ndarray, np.ndarray, float, np.ndarray]:
        """Height above the local ground (metres, processed image), the height per unit depth of
        every pixel's ray, the ground sampling distance (metres per processed pixel) and the
        foreground: pixels above the noise margin (``noise_sigmas`` times the model's or this
        frame's measured noise, whichever is larger, at their range; at least the ground roughness)."""
        nx, ny, nz = (np.float32(v) for v in plane[:3])
        # height above the plane: n . (z * ray) + D, with ray = (xr[u], yr[v], 1)
        gain = (nx * self._xr)[None, :] + (ny * self._yr)[:, None] + nz
        height = np.multiply(z, gain)
        height += np.float32(plane[3])
        zs = z[::8, ::8]
        zs = zs[zs > 0]
        zmed = float(np.median(zs)) if zs.size else 1.0
        gsd = zmed / self.camera.depth.fx * self._step  # metres per processed pixel on the ground
        ground = local_ground(height, valid, self.ground_window / gsd)
        height -= ground
        # the noise model's k, or this frame's measured one when the sensor is noisier than the model
        k = max(self.noise.k, measured_noise_k(height, z, valid))
        self._frame_k = k  # the height-level split (_split_by_height) uses the same margin
        margin = z * z
        margin *= np.float32(self.settings.noise_sigmas * k)
        np.maximum(margin, np.float32(self._margin_floor), out=margin)
        return height, gain, gsd, valid & (height > margin)

    def _row_segments(self, detection: PipelineDetection | None, plane: np.ndarray, t: float, pose: Pose | None
                      ) -> tuple[np.ndarray, str, np.ndarray]:
        """The pipeline segments that draw the right-of-way ``(M, 2, 3)`` (camera frame, metres):
        the aircraft's (minus physically impossible ones: centre line higher than the mission's
        highest pipe allows, or below the pipe's own radius), plus the remembered route when they
        are shorter than ``min_visible_length``; where they came from; each one's centre-line
        height above the ground (the route's: the median of the current ones, else the mission's
        highest)."""
        mission = self.mission
        segs = [sg for sg in (detection.segments if detection is not None else [])
                if mission.pipe_radius * 0.5 <= sg.height <= mission.pipe_max_height - 0.5 * mission.pipe_radius]
        current = np.stack([sg.endpoints for sg in segs]).astype(np.float64) if segs else np.zeros((0, 2, 3))
        seg_heights = np.array([sg.height for sg in segs], dtype=np.float64) if segs else np.zeros(0)
        if current.shape[0] and detection is not None and detection.pipeline:
            self.route.add(current, t, pose)
        visible_len = float(np.linalg.norm(current[:, 1] - current[:, 0], axis=1).sum()) if current.shape[0] else 0.0
        row_segments, row_source = current, "segments" if current.shape[0] else "none"
        if visible_len < mission.min_visible_length:
            centre = self._footprint_centre(plane)
            remembered = self.route.in_camera(t, pose, near=centre, radius=self._view_radius(plane))
            if remembered.shape[0]:
                row_segments = np.concatenate([current, remembered]) if current.shape[0] else remembered
                row_source = "route" if not current.shape[0] else "segments+route"
        default_h = float(np.median(seg_heights)) if seg_heights.size else (mission.pipe_max_height - mission.pipe_radius)
        pipe_heights = np.concatenate([seg_heights, np.full(row_segments.shape[0] - seg_heights.shape[0], default_h)])
        return row_segments, row_source, pipe_heights

    def _remove_pipe(self, fg: np.ndarray, z: np.ndarray, height: np.ndarray, plane: np.ndarray,
                     row_segments: np.ndarray, pipe_heights: np.ndarray) -> float:
        """Clear, in ``fg``, the foreground pixels of the pipe: in an image band around the
        (extended) centre lines, within the pipe's radius plus a margin of them horizontally and
        no higher than its top plus the margin. Returns the margin (metres; 0 without segments):
        ``pipe_margin_m`` or ``noise_sigmas`` of the noise at the pipe's range, at least half a
        diameter."""
        r = self.mission.pipe_radius
        if not row_segments.shape[0]:
            return 0.0
        zc = float(np.median(row_segments[..., 2]))
        m_pipe = self.settings.pipe_margin_m or max(
            float(self.settings.noise_sigmas * self.noise.sigma(zc)), 0.5 * self.mission.pipe_diameter)
        ext = self._extend(row_segments, PIPE_EXTENSION_D * self.mission.pipe_diameter)
        band = self._band(ext, r + m_pipe)
        cand = np.flatnonzero(fg & band) if band is not None else np.flatnonzero(fg)
        if cand.size:
            fpts = self._points(z, cand)
            fh = height.reshape(-1)[cand]
            d = segment_distances(fpts, ext, plane[:3])  # (N, M) horizontal
            top = np.maximum(pipe_heights + r, self.mission.pipe_max_height)[None, :]
            is_pipe = ((d <= r + m_pipe) & (fh[:, None] <= top + m_pipe)).any(axis=1)
            fg.reshape(-1)[cand[is_pipe]] = False
        return m_pipe

    def _sort_objects(self, out: FrameInterference, objects: list[Intruder], pose: Pose | None) -> None:
        """Localise the objects in the world (with ``pose``) and file them into ``out``: clutter,
        intruders in the right-of-way, objects outside it, undecided (no right-of-way known)."""
        for obj in objects:
            obj.row_source = out.row_source
            if pose is not None and obj.ground_position is not None:
                obj.world_position = pose.apply(obj.ground_position)[0]
                obj.local_ned = self._local_ned(obj.world_position)
                if self.home is not None:
                    self._geodetic(obj)
            if obj.class_name in CLUTTER_CLASSES:
                out.clutter.append(obj)
            elif obj.in_row is True:
                out.intruders.append(obj)
            elif obj.in_row is False:
                out.outside_row.append(obj)
            elif self.settings.unknown_without_row:
                out.intruders.append(obj)
            else:
                out.undecided.append(obj)

    # -------------------------------------------------------------- geometry
    def _footprint_centre(self, plane: np.ndarray) -> np.ndarray:
        """Where the optical axis meets the ground, camera frame."""
        n, d = plane[:3], plane[3]
        nz = n[2] if abs(n[2]) > 1e-6 else 1e-6
        return np.array([0.0, 0.0, -d / nz])

    def _view_radius(self, plane: np.ndarray) -> float:
        """Half-diagonal of the view's ground footprint plus the right-of-way, metres."""
        c = self._footprint_centre(plane)
        d = self.camera.depth
        half = 0.5 * np.hypot(d.width / d.fx, d.height / d.fy) * abs(c[2])
        return float(half + 2.0 * self.mission.row_distance)

    @staticmethod
    def _extend(segments: np.ndarray, by: float) -> np.ndarray:
        a, b = segments[:, 0], segments[:, 1]
        u = b - a
        length = np.linalg.norm(u, axis=1, keepdims=True)
        u = np.divide(u, length, out=np.zeros_like(u), where=length > 0)
        return np.stack([a - by * u, b + by * u], axis=1)

    def _geodetic(self, obj: Intruder) -> None:
        import pymap3d

        assert obj.local_ned is not None and self.home is not None
        nn, e, dd = (float(v) for v in obj.local_ned)
        lat, lon, alt = pymap3d.ned2geodetic(nn, e, dd, self.home.lat, self.home.lon, self.home.alt)
        obj.lat, obj.lon, obj.alt = float(lat), float(lon), float(alt)

    # ---------------------------------------------------------------- objects
    def _objects(self, fg: np.ndarray, height: np.ndarray, gain: np.ndarray, z: np.ndarray, plane: np.ndarray,
                 rgb: np.ndarray | None, row_segments: np.ndarray, gsd: float, pipe_half: float) -> list[Intruder]:
        """Group foreground pixels into objects and describe each (see the module doc, step 3)."""
        cam = self.camera
        s = self._step
        comps = self._components(fg, z, gsd)
        basis = plane_basis(plane[:3])
        ctx = _ObjectContext(z=z.reshape(-1), w_img=z.shape[1], h_img=z.shape[0], flat_h=height.reshape(-1),
                             flat_gain=gain.reshape(-1), plane=plane, basis=basis,
                             pix_area=(s * s) / (cam.depth.fx * cam.depth.fy), rgb=rgb, row_segments=row_segments,
                             seg2=_ground_segments(row_segments, basis), pipe_half=pipe_half,
                             seg2_ext=_ground_segments(self._extend(row_segments, PIPE_EXTENSION_D * self.mission.pipe_diameter),
                                                       basis))
        if row_segments.shape[0] and len(comps) > 1:
            comps = self._bridge_pipe(comps, ctx, pipe_half + 3.0 * gsd)
        out: list[Intruder] = []
        for idx in comps:
            obj = self._describe(idx, ctx)
            if obj is not None and obj.in_row:
                out.extend(self._split_in_row(idx, obj, ctx, gsd))
            elif obj is not None:
                out.append(obj)
        return out

    def _split_in_row(self, idx: np.ndarray, whole: Intruder, ctx: _ObjectContext, gsd: float) -> list[Intruder]:
        """The objects an in-right-of-way group ``idx`` (described as ``whole``) stands for: its
        height plateaus (:meth:`_split_by_height`) each described as its own object when one of them
        lies outside the right-of-way (the group's nearest pixel then belonged to another object
        than that part: a low wall in the right-of-way touching an excavator outside it), else
        ``[whole]``. Heights tell parts apart, not what they are (an excavator's bucket is a low
        plateau beside its arm too), so a split that changes no right-of-way decision is not made, nor
        tried on a group lying wholly in the right-of-way."""
        sub = idx if idx.size <= MAX_POINTS_PER_OBJECT else idx[:: idx.size // MAX_POINTS_PER_OBJECT + 1]
        if float(_segment_distance_2d(self._ground_xy(ctx, sub), ctx.seg2).max()) <= self.mission.row_distance:
            return [whole]
        parts = self._split_by_height(idx, ctx, gsd)
        if len(parts) < 2:
            return [whole]
        kept = [o for o in (self._describe(p, ctx) for p in parts) if o is not None]
        if any(o.in_row is False for o in kept):
            return kept
        return [whole]

    def _components(self, fg: np.ndarray, z: np.ndarray, gsd: float) -> list[np.ndarray]:
        """Flat pixel indices of each group of foreground pixels (closer than ``merge_gap`` on the
        ground), groups too small to be an object at any range of the frame left out."""
        cam = self.camera
        s = self._step
        valid = (z > 0).view(np.uint8)
        mask = fg.astype(np.uint8)
        if np.sqrt(self.min_area) / gsd >= 2.0:  # the smallest object spans 2+ pixels: 1-pixel blobs are speckle
            # pixels without depth neither confirm nor contradict a neighbour: a small object whose
            # depth is riddled with dropouts (dark, edge or shadow holes) survives, speckle does not
            mask = cv2.morphologyEx(mask | (1 - valid), cv2.MORPH_OPEN, self._kernel) & mask
        mask = cv2.morphologyEx(mask, cv2.MORPH_CLOSE, self._kernel)  # one-pixel gaps
        mask &= valid
        # image-space gating: parts closer than merge_gap on the ground are one object
        g = max(1, int(round(0.5 * self.merge_gap / gsd)))
        kern = self._disc.get(g)
        if kern is None:
            kern = self._disc[g] = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * g + 1, 2 * g + 1))
        grouped = cv2.dilate(mask, kern)
        # Bolelli-Grana block-based labelling: the fastest of OpenCV's with statistics here (raster-order labels)
        _, labels, stats, _ = cv2.connectedComponentsWithStatsWithAlgorithm(grouped, 8, cv2.CV_32S, cv2.CCL_BBDT)
        pix_area = (s * s) / (cam.depth.fx * cam.depth.fy)  # m^2 per pixel at 1 m range
        zmax = float(z.max())
        # cheap pre-filter: even at the farthest range (largest pixels) the group is too small
        largest = pix_area * zmax * zmax
        w_img = z.shape[1]
        sizes = np.bincount(labels.reshape(-1)[np.flatnonzero(mask)], minlength=stats.shape[0])  # own pixels
        comps = []
        for k in np.flatnonzero(sizes[1:] * largest >= self.min_area) + 1:
            x0, y0, bw, bh = (int(v) for v in stats[k, :4])
            block = (labels[y0:y0 + bh, x0:x0 + bw] == k) & mask[y0:y0 + bh, x0:x0 + bw].view(bool)
            ys, xs = np.nonzero(block)
            comps.append((ys + y0) * w_img + (xs + x0))
        return comps

    def _split_by_height(self, idx: np.ndarray, ctx: _ObjectContext, gsd: float, depth: int = 2) -> list[np.ndarray]:
        """Split a group of pixels (flat indices ``idx``) whose parts stand on clearly different height
        plateaus above the local ground: a low wall touching a tall excavator is two objects, and the
        wall's nearest pixel must not decide the excavator's right-of-way distance (issues #14, #20).

        Height levels ``L`` are tried upwards in steps of the foreground margin at the group's median
        range (``noise_sigmas`` x this frame's measured noise ``k z^2``, at least the margin's floor:
        two heights a step apart are distinguishable in this frame's depth). At each level, the pixels
        at or below ``L`` fall into pieces (grouped over ``merge_gap`` as in :meth:`_components`); a piece
        is split off at the first level where (a) it is an object on its own (top area at least
        ``min_object_area``, top at least ``min_object_height`` of the mission) and (b) the pixels above
        ``L`` within ``merge_gap`` of it stand, by their median, more than one step above the piece's top:
        the piece is a plateau ending in a step up, not the lower slope of the other part (the pixels
        just above ``L`` then border it, within a step of its top), and (c) most of its pixels lie
        outside the image box of the pixels above ``L`` and most of those outside its box
        (:meth:`_beside`): beside the other object, not its skirt or its base. Pixels of the piece's
        outline thinner than 3 pixels (mixed pixels) go with the nearer part (:meth:`_with_outline`).
        The rest is examined again (``depth`` more splits at most). Pre-filter: only groups with the
        area of two smallest objects, a height range of three steps (piece, step, higher part) and a
        top of twice ``min_object_height`` (a piece at least that high plus a higher part) are examined."""
        h = ctx.flat_h[idx]
        zz = ctx.z[idx]
        zmed = float(np.median(zz))
        step = max(self.settings.noise_sigmas * self._frame_k * zmed * zmed, self._margin_floor)
        px_area = zmed * zmed * ctx.pix_area  # m^2 per pixel at the group's range (horizontal)
        if depth <= 0 or idx.size * px_area < 2.0 * self.min_area:
            return [idx]
        top = float(np.partition(h, int(0.98 * (h.size - 1)))[int(0.98 * (h.size - 1))])
        if top - max(float(h.min()), 0.0) < 3.0 * step or top < 2.0 * self.min_height:
            return [idx]
        u, v = idx % ctx.w_img, idx // ctx.w_img
        u0, v0 = int(u.min()), int(v.min())
        hmap = np.full((int(v.max()) - v0 + 1, int(u.max()) - u0 + 1), np.inf, dtype=np.float32)
        hmap[v - v0, u - u0] = h
        g = max(1, int(round(0.5 * self.merge_gap / gsd)))
        kern = self._disc.get(g)
        if kern is None:
            kern = self._disc[g] = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * g + 1, 2 * g + 1))
        min_px = self.min_area / px_area
        for level in np.arange(self.min_height, top - step, step, dtype=np.float32):
            piece = self._plateau_piece(hmap, float(level), step, kern, min_px)
            if piece is None:
                continue
            in_piece = piece[v - v0, u - u0]
            rest = self._split_by_height(idx[~in_piece], ctx, gsd, depth - 1)
            return [idx[in_piece], *rest]
        return [idx]

    def _plateau_piece(self, hmap: np.ndarray, level: float, step: float, kern: np.ndarray,
                       min_px: float) -> np.ndarray | None:
        """The first piece of a group's height map ``hmap`` (metres, ``inf`` off the group) at or
        below ``level`` that is an object beside a step up (see :meth:`_split_by_height`), as a
        mask of ``hmap``'s shape; None when there is none. ``kern``: the ``merge_gap`` disc;
        ``min_px``: the smallest object's pixel count at the group's range."""
        member = np.isfinite(hmap)
        # less than 3 pixels wide: the mixed pixels along the outline of the higher part (a pixel
        # straddling a depth edge has a height between the two sides), not a plateau of its own
        low = cv2.morphologyEx((hmap <= level).view(np.uint8), cv2.MORPH_OPEN, self._kernel)
        n_low = int(low.sum())
        if n_low < min_px or n_low == int(member.sum()):
            return None
        n, labels, stats, _ = cv2.connectedComponentsWithStats(cv2.dilate(low, kern), connectivity=8, ltype=cv2.CV_32S)
        high = member & (hmap > level)
        for k in np.flatnonzero(stats[1:, cv2.CC_STAT_AREA] >= min_px) + 1:
            piece = (labels == k) & (low == 1)
            hp = hmap[piece]
            if hp.size < min_px:
                continue
            piece_top = float(np.partition(hp, int(0.98 * (hp.size - 1)))[int(0.98 * (hp.size - 1))])
            if piece_top < self.min_height or not (self._beside(piece, high) and self._beside(high, piece)):
                continue
            border = cv2.dilate(piece.view(np.uint8), kern).view(bool) & high  # within the merge gap
            if border.any() and float(np.median(hmap[border])) > piece_top + step:
                return self._with_outline(piece, member & ~piece & ~high, high)
        return None

    @staticmethod
    def _with_outline(piece: np.ndarray, leftover: np.ndarray, high: np.ndarray) -> np.ndarray:
        """``piece`` plus the ``leftover`` pixels (low, thinner than a plateau: mixed pixels on the
        outlines) nearer to it than to the ``high`` part, so that its outline does not stay with the
        other object and decide that one's distance to the pipeline."""
        if not leftover.any():
            return piece
        d_piece = cv2.distanceTransform((~piece).view(np.uint8), cv2.DIST_L2, 3)
        d_high = cv2.distanceTransform((~high).view(np.uint8), cv2.DIST_L2, 3)
        return piece | (leftover & (d_piece <= d_high))

    @staticmethod
    def _beside(piece: np.ndarray, rest: np.ndarray) -> bool:
        """Whether most of ``piece``'s pixels lie outside the image box of the ``rest`` of its group
        (masks of the group's box). Asked both ways, it tells a separate object beside the other
        from the lower skirt of the same object (a truck's chassis and wheels around its body) and
        from a small top standing on a large base (a cab on its deck, a tree's crown)."""
        rows, cols = np.flatnonzero(rest.any(axis=1)), np.flatnonzero(rest.any(axis=0))
        if rows.size == 0:
            return True
        inside = piece[rows[0]:rows[-1] + 1, cols[0]:cols[-1] + 1].sum()
        return bool(inside * 2 < piece.sum())

    def _bridge_pipe(self, comps: list[np.ndarray], ctx: _ObjectContext, reach: float) -> list[np.ndarray]:
        """Join the two halves of an object the pipe crosses (it hides a strip of the object).

        Two groups are one object when both come within ``reach`` of the same centre line, from
        opposite sides, over overlapping stretches of it. All segments of a group are measured
        at once, in ground-plane coordinates (along the line and lateral to it).
        """
        seg2 = ctx.seg2
        a = seg2[:, 0]
        axis = seg2[:, 1] - a
        length = np.sqrt(np.einsum("mi,mi->m", axis, axis))
        good = length > 0
        axis = axis[good] / length[good, None]
        a, length = a[good], length[good]
        seg_ids = np.flatnonzero(good)
        side_dir = np.stack([-axis[:, 1], axis[:, 0]], axis=1)  # normal x axis, in (e1, e2)
        subs = [idx[:: max(1, idx.size // 1000)] for idx in comps]
        bounds = np.cumsum([0] + [x.size for x in subs])
        rel = self._ground_xy(ctx, np.concatenate(subs))[:, None, :] - a[None, :, :]  # (N, M, 2), all groups
        along = np.einsum("nmi,mi->nm", rel, axis)
        lateral = np.einsum("nmi,mi->nm", rel, side_dir)
        near = (np.abs(lateral) <= reach) & (along >= -reach) & (along <= length[None, :] + reach)
        starts = bounds[:-1]
        any_near = np.logical_or.reduceat(near, starts, axis=0)  # (groups, M)
        lo_all = np.minimum.reduceat(np.where(near, along, np.inf), starts, axis=0)
        hi_all = np.maximum.reduceat(np.where(near, along, -np.inf), starts, axis=0)
        touch: list[dict[int, tuple[float, float, float]]] = []
        for g in range(len(comps)):
            info: dict[int, tuple[float, float, float]] = {}
            for m_i in np.flatnonzero(any_near[g]):
                side = float(np.sign(np.median(lateral[bounds[g]:bounds[g + 1], m_i])))
                info[int(seg_ids[m_i])] = (float(lo_all[g, m_i]), float(hi_all[g, m_i]), side)
            touch.append(info)
        return _join_groups(comps, touch, reach)

    def _ground_xy(self, ctx: _ObjectContext, idx: np.ndarray) -> np.ndarray:
        """Ground-plane coordinates ``(N, 2)`` (e1, e2; metres) of flat pixel indices."""
        return self._points(ctx.z.reshape(ctx.h_img, ctx.w_img), idx).astype(np.float64) @ ctx.basis[:2].T

    def _describe(self, idx: np.ndarray, ctx: _ObjectContext) -> Intruder | None:
        """One object from its flat pixel indices ``idx``, or None when it is too small or low,
        or is a piece of pipe (see the module doc, steps 3-6)."""
        zz = ctx.z[idx]
        # visible top area: a pixel covers z^2 * pix_area / |n . ray| of a horizontal surface
        g = np.maximum(np.abs(ctx.flat_gain[idx]), np.float32(0.3))
        area = float((zz * zz / g).sum(dtype=np.float64) * ctx.pix_area)
        if area < self.min_area:
            return None
        sub_idx = idx if idx.size <= MAX_POINTS_PER_OBJECT else idx[:: idx.size // MAX_POINTS_PER_OBJECT + 1]
        hh = ctx.flat_h[sub_idx]
        median_h, top = self._median_and_top(hh, idx.size, area)
        if top < self.min_height:
            return None
        sub = self._points(ctx.z.reshape(ctx.h_img, ctx.w_img), sub_idx).astype(np.float64)
        xy = sub @ ctx.basis[:2].T
        length, width = _footprint(xy)
        if self._is_pipe_piece(sub, xy, length, width, top, ctx):
            return None
        # ---- image boxes
        w_img, h_img = ctx.w_img, ctx.h_img
        u = idx % w_img
        v = idx // w_img
        s = self._step
        u0, u1, v0, v1 = int(u.min()), int(u.max()), int(v.min()), int(v.max())
        bbox_depth = (u0 * s, v0 * s, (u1 - u0 + 1) * s, (v1 - v0 + 1) * s)
        bbox, roi, roi_mask, cut = self._rgb_region(sub, ctx.rgb)
        touches = u0 == 0 or v0 == 0 or u1 >= w_img - 1 or v1 >= h_img - 1 or cut
        # ---- classification
        fill = min(1.0, area / (length * width))
        ratio = median_h / top if top > 0 else 1.0
        z_obj = float(sub[:, 2].mean())
        cand = ObjectCandidate(size=(length, width, top), scale=self.scale, fill=fill, height_ratio=ratio,
                               area_m2=area, roi=roi, roi_mask=roi_mask, touches_border=touches,
                               px_per_m=self.camera.rgb.fx / z_obj if z_obj > 0 else None)
        scores = self.classifier.classify(cand) or [("unknown", 0.0)]
        # ---- localisation and right-of-way
        plane = ctx.plane
        centroid = sub.mean(axis=0)
        ground = centroid - (centroid @ plane[:3] + plane[3]) * plane[:3]
        dist = float(_segment_distance_2d(xy, ctx.seg2).min()) if ctx.seg2.shape[0] else None
        return Intruder(
            class_name=scores[0][0], score=float(scores[0][1]), bbox=tuple(int(x) for x in bbox or bbox_depth),  # type: ignore[arg-type]
            position=centroid, distance_to_pipeline=dist,
            in_row=None if dist is None else dist <= self.mission.row_distance,
            size=(length, width, top), bbox_depth=bbox_depth, area_m2=area, fill=fill, height_ratio=ratio,
            n_pixels=int(idx.size), touches_border=bool(touches), class_scores=dict(scores), ground_position=ground,
        )

    def _median_and_top(self, hh: np.ndarray, n_pixels: int, area: float) -> tuple[float, float]:
        """Median and top height (metres) of an object's heights ``hh`` (a subsample of its
        ``n_pixels`` pixels, which cover ``area`` m^2 of top surface).

        The top is the height exceeded by 2 % of its pixels (a tall boom or mirror does not
        count), but by at least half the pixels the smallest object (``min_object_area`` of the
        mission) covers at this object's range: the smallest object shows at least half its top
        area above the minimum height, whereas a cluster of depth-noise outliers has only a few
        pixels there, however noisy the sensor. Objects of more than 25 smallest-object areas are
        unaffected."""
        n = hh.size
        q = 98.0 if n >= 20 else 100.0
        small_px = self.min_area / max(area / n_pixels, 1e-12)  # pixels of the smallest object here
        q = min(q, 100.0 * (1.0 - min(0.5 * small_px * n / n_pixels, n) / n))
        med, top = (float(v) for v in percentiles(hh, (50.0, q)))
        return med, top

    def _is_pipe_piece(self, sub: np.ndarray, xy: np.ndarray, length: float, width: float, top: float,
                       ctx: _ObjectContext) -> bool:
        """A stretch of pipe nobody reported (pipe-wide, elongated, no higher than the pipe), or a
        piece past the end of a reported segment (straight on, or round a bend the aircraft has
        not reported yet): no higher than the pipe, on its line or pipe-wide at an end.
        ``sub``: camera-frame points of the object, ``xy`` their ground coordinates."""
        mission = self.mission
        if (width <= 2.5 * mission.pipe_diameter and length >= 5.0 * width and length >= 3.0 * mission.pipe_diameter
                and top <= mission.pipe_max_height + 2.0 * mission.pipe_diameter):
            return True
        if ctx.seg2.shape[0] and top <= mission.pipe_max_height + ctx.pipe_half:
            on_line = _line_distance_2d(xy, ctx.seg2) <= ctx.pipe_half + mission.pipe_radius
            if on_line.mean() >= 0.8:
                return True
            if width <= 2.5 * mission.pipe_diameter:
                # pipe-wide near an end, and bordering the strip removed around the (extended) centre
                # line: a piece of the same pipe is cut from that strip, an object beside the pipe's end
                # (a person standing there) is not
                ends = ctx.row_segments.reshape(-1, 3)
                gap = np.sqrt(((sub[:, None, :] - ends[None, :, :]) ** 2).sum(axis=2)).min()
                if (gap <= 3.0 * mission.pipe_diameter
                        and _segment_distance_2d(xy, ctx.seg2_ext).min() <= ctx.pipe_half + mission.pipe_diameter):
                    return True
        return False

    def _rgb_region(self, sub: np.ndarray, rgb: np.ndarray | None
                    ) -> tuple[tuple[int, int, int, int] | None, np.ndarray | None, np.ndarray | None, bool]:
        """The object's RGB box ``(u, v, w, h)`` (0.5-99.5 % extent of its points projected through
        ``depth_to_rgb``), the padded crop, the points' mask in it (grown over the depth pixel
        spacing as seen in RGB) and whether the box touches the RGB border; Nones without RGB."""
        if rgb is None:
            return None, None, None, False
        uv = self._project_rgb(sub)
        if uv.shape[0] == 0:
            return None, None, None, False
        cam = self.camera
        rw, rh = rgb.shape[1], rgb.shape[0]
        (ru0, rv0), (ru1, rv1) = percentiles(uv, (0.5, 99.5))
        ru0, rv0 = min(max(int(np.floor(ru0)), 0), rw - 1), min(max(int(np.floor(rv0)), 0), rh - 1)
        ru1, rv1 = min(max(int(np.ceil(ru1)), 0), rw - 1), min(max(int(np.ceil(rv1)), 0), rh - 1)
        bbox = (ru0, rv0, max(1, ru1 - ru0 + 1), max(1, rv1 - rv0 + 1))
        touches = ru0 == 0 or rv0 == 0 or ru1 >= rw - 1 or rv1 >= rh - 1
        pad_u, pad_v = max(2, bbox[2] // 8), max(2, bbox[3] // 8)
        y0, x0 = max(0, rv0 - pad_v), max(0, ru0 - pad_u)
        roi = rgb[y0: rv1 + pad_v + 1, x0: ru1 + pad_u + 1]
        roi_mask = np.zeros(roi.shape[:2], dtype=np.uint8)
        puv = np.rint(uv).astype(np.int64)
        puv -= (x0, y0)
        np.maximum(puv, 0, out=puv)
        np.minimum(puv, (roi.shape[1] - 1, roi.shape[0] - 1), out=puv)
        roi_mask[puv[:, 1], puv[:, 0]] = 1
        grow = max(1, int(round(cam.rgb.fx / cam.depth.fx * self._step)))
        kern = self._grow.get(grow)
        if kern is None:
            kern = self._grow[grow] = np.ones((2 * grow + 1, 2 * grow + 1), np.uint8)
        roi_mask = cv2.dilate(roi_mask, kern).astype(bool)
        return bbox, roi, roi_mask, touches

    def _project_rgb(self, points: np.ndarray) -> np.ndarray:
        """Depth-camera points ``(N, 3)`` -> RGB pixels ``(K, 2)`` float64 of those in front of the
        RGB camera (:meth:`CameraModel.project_to_rgb`, same arithmetic, without its per-call
        conversions and NaN rows)."""
        q = points.astype(np.float32) @ self._r_rgb + self._t_rgb
        front = q[:, 2] > 0
        if not front.all():
            q = q[front]
        zq = q[:, 2].astype(np.float64)
        rgbi = self.camera.rgb
        uv = np.empty((q.shape[0], 2))
        np.divide(rgbi.fx * q[:, 0].astype(np.float64), zq, out=uv[:, 0])
        np.divide(rgbi.fy * q[:, 1].astype(np.float64), zq, out=uv[:, 1])
        uv[:, 0] += rgbi.cx
        uv[:, 1] += rgbi.cy
        return uv
