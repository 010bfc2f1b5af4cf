"""Randomised sensor and scene generator: one seed -> one rig-scale flight, every factor drawn.

``python -m onboard.sim record --randomize SEED --out DIR [--frames N]`` renders the flight of
:func:`randomized_scenario` and writes, beside the usual dataset files, ``randomization.json``:
the seed, the generator version and every drawn factor (units in the field names), so a bin
of the robustness sweep (``bench/bench_robustness.py``) can be re-recorded from its seed.

Factors (drawn independently per flight, ranges of issue #14):

- **sensor** (:class:`SensorFactors`): depth resolution one of the modes of real sensors
  (:data:`RESOLUTIONS`, 320x240 .. 1280x720, 4:3 / 16:9 / 16:10-ish), focal length
  450-650 px, but at least ``W / 2 / tan(47.5 deg)`` so that the horizontal field of view stays
  <= 95 deg (wider than any Kinect / Xtion / RealSense depth mode; this only bites at
  1280x720, where f >= 586 px); square pixels; principal point offset up to +-3 % of the
  image size; depth scale 1000 or 5000 units/m; RGB camera of the same or VGA resolution with
  its own focal length (+-10 %) and principal point; depth->RGB extrinsics 1.5-6 cm along x
  (either side), +-5 mm in y and z, rotations up to +-1 deg about each axis.
- **noise** (:class:`onboard.sim.noise.NoiseModel`): structured light, active stereo or
  time of flight, with the shadow / band side, edge dropout, holes, speckle and dark-surface
  dropout of :func:`draw_noise`.
- **scene** (:class:`SceneFactors`): pipeline present in 80 % of the flights (the rest show
  only baits, so specificity is measured), diameter 10-16 mm (``mission.json`` gets it: the
  operator knows the pipe), centre-line height from max(2.5 cm, d) to
  ``pipe_max_height - d/2 - margin`` (8 cm rig mission), on posts or without visible supports,
  albedo 0.15-0.85 (above the dark-dropout threshold of every sensor: a pipe is never mostly
  lost to low signal), one bend of 0-90 deg inside the flown stretch, ground slope 0-10 deg in any
  direction, bumps (kept off the pipe's line so the pipe's height stays in the mission's range)
  and ruts, grass / stubble height texture, partial occlusion by vehicles (an excavator's boom
  over the pipe, a tall vehicle right beside it), third-party intruders in and out of the
  right-of-way, and baits: a hose, a pipe lying on the ground, a curb, a ditch beside the line.
- **flight** (:class:`FlightFactors`): altitude, cross-track offset, attitude jitter. The rig
  flights fly at 1.0-1.2 m; here the altitude is drawn in ``[z_lo, z_hi]`` with
  ``z_hi = min(1.5, fx * d / 4.4 + h)`` -- the pipe stays at least ~4 px wide (4.4 px at the
  pipe's top range, margin for attitude jitter) -- and
  ``z_lo = max(0.75, min_depth + 0.3, 0.45 m * fx / H + h)`` so that the image covers at least
  0.45 m along the track (1.5 x ``min_visible_length``: a pipe in view is a "pipeline present"
  frame). A 320x240 camera at f = 450 thus flies 0.84-1.05 m and sees a 1.2 cm pipe 5.2-6.8 px wide.

Labels stay exact: the pipe on the ground is a ``hose`` object (clutter, never a pipeline), the
curb a ``wall``, ditches and ruts are ground; occluding vehicles are third-party objects whose
``in_row`` is computed by :mod:`onboard.sim.labels` like any other's.
"""

from __future__ import annotations

import json
import logging
from pathlib import Path
from typing import Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from onboard.sim.noise import NoiseModel
from onboard.sim.objects import make_object
from onboard.sim.scenarios import RIG_SCALE, Scenario, _along, _hose_points, _lighting
from onboard.sim.scene import Bump, Ground, Pipeline, Scene, SceneObject, Trench
from onboard.sim.sensor import DepthSensor
from onboard.sim.trajectory import Trajectory

__all__ = ["FlightFactors", "Randomization", "SceneFactors", "SensorFactors", "draw_randomization",
           "factor_bins", "load_randomization", "randomized_scenario", "record_randomized"]

log = logging.getLogger(__name__)

#: Bump when a change to the generator changes what a seed renders (invalidates bench caches).
GENERATOR_VERSION = 3

#: Depth modes of real sensors (Kinect / Xtion QVGA / VGA, RealSense D4xx, Kinect v2 ToF, 720p).
RESOLUTIONS: tuple[tuple[int, int], ...] = ((320, 240), (424, 240), (480, 270), (512, 424), (640, 360), (640, 480),
                                            (848, 480), (1280, 720))
MAX_HFOV_DEG = 95.0
ROW_DISTANCE = 0.15
PIPE_MAX_HEIGHT = 0.08
MIN_VISIBLE = 0.3
BAITS = ("hose", "pipe_on_ground", "curb", "ditch")


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid")


class SensorFactors(_Model):
    """Drawn camera geometry (pixels, metres, degrees; depth_scale in raw units per metre)."""

    width_px: int
    height_px: int
    focal_px: float
    cx_px: float
    cy_px: float
    depth_scale_per_m: float
    min_depth_m: float
    max_depth_m: float
    rgb_width_px: int
    rgb_height_px: int
    rgb_focal_px: float
    rgb_cx_px: float
    rgb_cy_px: float
    depth_to_rgb_rpy_deg: tuple[float, float, float]
    depth_to_rgb_t_m: tuple[float, float, float]


class SceneFactors(_Model):
    """Drawn scene (metres, degrees, albedo 0-1)."""

    pipe: bool
    pipe_diameter_m: float
    pipe_height_m: float = Field(description="centre line above the local ground at the vertices (mean)")
    supports: Literal["posts", "none"]
    post_spacing_m: float
    pipe_albedo: float
    bend_deg: float = Field(description="signed change of heading at the bend inside the flown stretch")
    pipe_extends_m: tuple[float, float] = Field(description="pipe beyond the flown stretch at start / end (< 0: ends inside)")
    slope_deg: float
    slope_azimuth_deg: float
    bumps: int
    bump_amplitude_m: float
    ruts: int
    rut_depth_m: float
    grass_height_m: float = Field(description="std of the grass / stubble height texture (0 = bare)")
    grass_scale_m: float
    texture: Literal["grass", "dirt", "gravel", "mixed"]
    baits: list[str]
    occluders: int = Field(description="vehicles placed to hide part of the pipe")
    intruders: int = Field(description="other third-party objects (in or out of the right-of-way)")
    clutter: int


class FlightFactors(_Model):
    """Drawn flight: altitude above the local ground (m), cross-track offset (m), jitter (deg)."""

    altitude_m: float
    altitude_range_m: tuple[float, float] = Field(description="the range the altitude was drawn from (see module doc)")
    offset_m: float
    jitter_deg: float
    segment_lengths_m: tuple[float, float]


class Randomization(_Model):
    """Everything one seed drew (written as ``randomization.json``)."""

    seed: int
    version: int = GENERATOR_VERSION
    sensor: SensorFactors
    noise: NoiseModel
    scene: SceneFactors
    flight: FlightFactors


# ----------------------------------------------------------------------------- drawing
def _u(rng: np.random.Generator, lo: float, hi: float, nd: int = 5) -> float:
    return round(float(rng.uniform(lo, hi)), nd)


def draw_sensor(rng: np.random.Generator, kind: str) -> SensorFactors:
    """Camera geometry (see the module docstring for the ranges and the field-of-view cap)."""
    W, H = RESOLUTIONS[int(rng.integers(len(RESOLUTIONS)))]
    f_min = max(450.0, W / 2 / np.tan(np.radians(MAX_HFOV_DEG / 2)))
    f = _u(rng, f_min, 650.0, 2)
    rgb_w, rgb_h = (W, H) if rng.random() < 0.5 else (640, 480)
    rgb_f = round(f * rgb_w / W * float(rng.uniform(0.9, 1.1)), 2)
    near = {"structured_light": 0.5, "stereo": round(float(rng.uniform(0.2, 0.3)), 3), "tof": 0.5}[kind]
    far = {"structured_light": 4.0, "stereo": 8.0, "tof": 4.5}[kind]
    side = 1.0 if rng.random() < 0.5 else -1.0
    return SensorFactors(
        width_px=W, height_px=H, focal_px=f,
        cx_px=round((W - 1) / 2 + float(rng.uniform(-0.03, 0.03)) * W, 2),
        cy_px=round((H - 1) / 2 + float(rng.uniform(-0.03, 0.03)) * H, 2),
        depth_scale_per_m=float(rng.choice([1000.0, 5000.0])), min_depth_m=near, max_depth_m=far,
        rgb_width_px=rgb_w, rgb_height_px=rgb_h, rgb_focal_px=rgb_f,
        rgb_cx_px=round((rgb_w - 1) / 2 + float(rng.uniform(-0.03, 0.03)) * rgb_w, 2),
        rgb_cy_px=round((rgb_h - 1) / 2 + float(rng.uniform(-0.03, 0.03)) * rgb_h, 2),
        depth_to_rgb_rpy_deg=tuple(_u(rng, -1.0, 1.0, 4) for _ in range(3)),  # type: ignore[arg-type]
        depth_to_rgb_t_m=(round(side * float(rng.uniform(0.015, 0.06)), 5), _u(rng, -0.005, 0.005),
                          _u(rng, -0.005, 0.005)),
    )


def draw_noise(rng: np.random.Generator, kind: str, width_px: int) -> NoiseModel:
    """Noise parameters of a ``kind`` sensor (published ranges, see :mod:`onboard.sim.noise`).

    Structured light: projector 6.5-8 cm (Kinect / Xtion 7.5 cm), disparity noise 0.04-0.1 px,
    1/8 px steps. Active stereo: baseline 5-9.5 cm (D435 5 cm, D415 5.5, D455 9.5), sub-pixel
    0.05-0.1 px, 1/32 px steps, fattening 0-2 px. ToF: 0.8-2.5 mm at 1 m on albedo 0.5 (Kinect v2
    and Azure Kinect centre figures; more on dark ground and in the corners), emitter 1-2.5 cm off the
    lens, flying pixels on 30-90 % of the edge pixels, multipath 0.5-3 mm. The side of the
    shadow (sign of the baseline) is drawn. Hole sizes scale with the image width.
    """
    side = 1.0 if rng.random() < 0.5 else -1.0
    px = width_px / 640.0
    common = dict(
        edge_dropout_prob=_u(rng, 0.05, 0.5, 3), edge_dropout_px=int(rng.integers(1, 3)),
        hole_fraction=_u(rng, 0.0, 0.02, 4), hole_size_px=_u(rng, 3.0, 10.0, 2) * px,
        dark_albedo=_u(rng, 0.03, 0.12, 3), dark_dropout_prob=_u(rng, 0.1, 0.6, 3),
    )
    if kind == "structured_light":
        return NoiseModel(kind=kind, baseline_m=side * _u(rng, 0.065, 0.08), disparity_sigma_px=_u(rng, 0.04, 0.1, 4),
                          disparity_step_px=0.125, correlation_px=_u(rng, 0.0, 1.2, 3),
                          speckle_fraction=_u(rng, 0.0, 0.002, 5), speckle_size_px=int(rng.integers(1, 4)),
                          speckle_rel=_u(rng, 0.02, 0.06, 4), **common)
    if kind == "stereo":
        return NoiseModel(kind=kind, baseline_m=side * _u(rng, 0.05, 0.095), disparity_sigma_px=_u(rng, 0.05, 0.1, 4),
                          disparity_step_px=1.0 / 32.0, correlation_px=_u(rng, 0.5, 1.5, 3),
                          fattening_px=int(rng.integers(0, 3)), speckle_fraction=_u(rng, 0.0, 0.004, 5),
                          speckle_size_px=int(rng.integers(2, 5)), speckle_rel=_u(rng, 0.02, 0.08, 4), **common)
    return NoiseModel(kind="tof", baseline_m=side * _u(rng, 0.01, 0.025), tof_sigma_1m_m=_u(rng, 0.0008, 0.0025, 6),
                      tof_vignetting=_u(rng, 0.3, 1.0, 3), flying_fraction=_u(rng, 0.3, 0.9, 3),
                      multipath_bias_m=_u(rng, 0.0005, 0.003, 6), multipath_height_m=_u(rng, 0.02, 0.05),
                      multipath_radius_m=_u(rng, 0.03, 0.08), **common)


def draw_scene(rng: np.random.Generator) -> SceneFactors:
    """Scene factors (see the module docstring)."""
    pipe = bool(rng.random() < 0.8)
    d = _u(rng, 0.010, 0.016)
    ruts = int(rng.choice([0, 0, 1, 2]))
    rut_depth = _u(rng, 0.003, 0.012) if ruts else 0.0
    h_hi = PIPE_MAX_HEIGHT - d / 2 - 0.004 - rut_depth
    h = _u(rng, max(0.025, d), h_hi)
    baits = [b for b in BAITS if rng.random() < 0.3]
    if not pipe and not baits:
        baits = [BAITS[int(rng.integers(len(BAITS)))]]
    grass = rng.random() < 0.5
    return SceneFactors(
        pipe=pipe, pipe_diameter_m=d, pipe_height_m=h, supports="posts" if rng.random() < 0.6 else "none",
        post_spacing_m=_u(rng, 0.2, 0.35), pipe_albedo=_u(rng, 0.15, 0.85, 3),
        bend_deg=round(float(rng.uniform(0, 90)) * (1 if rng.random() < 0.5 else -1), 2),
        pipe_extends_m=(_u(rng, -0.1, 0.4), _u(rng, -0.1, 0.4)),
        slope_deg=_u(rng, 0.0, 10.0, 3), slope_azimuth_deg=_u(rng, 0.0, 360.0, 2),
        bumps=int(rng.integers(0, 9)), bump_amplitude_m=_u(rng, 0.0, 0.02), ruts=ruts, rut_depth_m=rut_depth,
        grass_height_m=_u(rng, 0.0005, 0.0025, 6) if grass else 0.0, grass_scale_m=_u(rng, 0.002, 0.006),
        texture=str(rng.choice(["grass", "dirt", "gravel", "mixed"])), baits=baits,
        occluders=int(rng.choice([0, 0, 1, 2])) if pipe else 0, intruders=int(rng.choice([0, 1, 2, 3, 4])),
        clutter=int(rng.integers(0, 3)),
    )


def altitude_range(sensor: SensorFactors, noise: NoiseModel, scene: SceneFactors) -> tuple[float, float]:
    """``[z_lo, z_hi]`` of the module docstring (pipe >= ~4 px wide, >= 0.45 m along the track)."""
    h = scene.pipe_height_m
    z_hi = min(1.5, sensor.focal_px * scene.pipe_diameter_m / 4.4 + h)
    z_lo = max(0.75, sensor.min_depth_m + 0.3, 0.45 * sensor.focal_px / sensor.height_px + h)
    return round(z_lo, 4), round(max(z_lo, z_hi), 4)


def draw_randomization(seed: int) -> Randomization:
    """Every factor of flight ``seed`` (deterministic in ``seed``)."""
    rng = np.random.default_rng([int(seed), 0x5EED])
    kind = str(rng.choice(["structured_light", "stereo", "tof"]))
    sensor = draw_sensor(rng, kind)
    noise = draw_noise(rng, kind, sensor.width_px)
    scene = draw_scene(rng)
    lo, hi = altitude_range(sensor, noise, scene)
    flight = FlightFactors(altitude_m=_u(rng, lo, hi, 4), altitude_range_m=(lo, hi), offset_m=_u(rng, -0.06, 0.06),
                           jitter_deg=_u(rng, 0.0, 6.0, 3), segment_lengths_m=(_u(rng, 0.55, 0.85), _u(rng, 0.55, 0.85)))
    return Randomization(seed=int(seed), sensor=sensor, noise=noise, scene=scene, flight=flight)


def load_randomization(path: str | Path) -> Randomization:
    """Read a ``randomization.json`` (ValueError naming the file when malformed)."""
    path = Path(path)
    try:
        return Randomization.model_validate_json(path.read_text())
    except (OSError, ValueError) as exc:
        raise ValueError(f"{path}: invalid randomization file ({str(exc).splitlines()[0]})") from exc


# ----------------------------------------------------------------------------- building
def camera_dict(s: SensorFactors) -> dict[str, Any]:
    """The ``camera.json`` of the drawn sensor (describes exactly what is rendered)."""
    from onboard.geometry import rotation_rpy

    R = rotation_rpy(*np.radians(s.depth_to_rgb_rpy_deg))
    return {
        "depth": {"width": s.width_px, "height": s.height_px, "fx": s.focal_px, "fy": s.focal_px, "cx": s.cx_px,
                  "cy": s.cy_px, "depth_scale": s.depth_scale_per_m, "min_depth": s.min_depth_m,
                  "max_depth": s.max_depth_m},
        "rgb": {"width": s.rgb_width_px, "height": s.rgb_height_px, "fx": s.rgb_focal_px, "fy": s.rgb_focal_px,
                "cx": s.rgb_cx_px, "cy": s.rgb_cy_px},
        "depth_to_rgb": {"R": np.round(R, 9).tolist(), "t": list(s.depth_to_rgb_t_m)},
        "camera_to_body": {"R": [[0, -1, 0], [1, 0, 0], [0, 0, 1]], "t": [0.0, 0.0, 0.0]},
    }


def _routes(r: Randomization) -> tuple[list[tuple[float, float]], list[tuple[float, float]]]:
    """(flown route, pipe route): two straight runs with the drawn bend; the pipe may run on or end inside."""
    L1, L2 = r.flight.segment_lengths_m
    th = np.radians(r.scene.bend_deg)
    d2 = np.array([np.cos(th), np.sin(th)])
    end = np.array([L1, 0.0]) + L2 * d2
    flown = [(0.0, 0.0), (L1, 0.0), (float(end[0]), float(end[1]))]
    e0, e1 = r.scene.pipe_extends_m
    pend = end + e1 * d2
    pipe = [(-e0, 0.0), (L1, 0.0), (float(pend[0]), float(pend[1]))]
    return flown, pipe


def _ground(r: Randomization, route: np.ndarray, rng: np.random.Generator, seed: int) -> Ground:
    """Slope, bumps (3 sigma + 5 cm off the line), ruts across it, the ditch bait beside it; grass texture."""
    sc = r.scene
    t = np.tan(np.radians(sc.slope_deg))
    az = np.radians(sc.slope_azimuth_deg)
    total = float(np.linalg.norm(np.diff(route, axis=0), axis=1).sum())
    bumps = []
    for _ in range(sc.bumps):
        sig = float(rng.uniform(0.08, 0.3))
        lat = float(rng.choice([-1, 1]) * rng.uniform(3 * sig + 0.05, 3 * sig + 0.5))
        x, y, _h = _along(route, float(rng.uniform(0, total)), lat)
        bumps.append(Bump(x=x, y=y, sigma=sig, amplitude=float(rng.choice([-1, 1]) * rng.uniform(0.4, 1.0) * sc.bump_amplitude_m)))
    trenches = []
    for _ in range(sc.ruts):  # a pair of wheel ruts 1.8 m apart at full scale, crossing the line
        x, y, head = _along(route, float(rng.uniform(0.1, 0.9) * total), 0.0)
        a = np.radians(head + float(rng.uniform(20, 90)) * float(rng.choice([-1, 1])))
        dvec, nvec = np.array([np.cos(a), np.sin(a)]), np.array([-np.sin(a), np.cos(a)])
        sig = float(rng.uniform(0.006, 0.012))
        for side in (-0.5, 0.5):
            c = np.array([x, y]) + side * 1.8 * RIG_SCALE * nvec
            p0, p1 = c - 0.8 * dvec, c + 0.8 * dvec
            trenches.append(Trench(x0=p0[0], y0=p0[1], x1=p1[0], y1=p1[1], sigma=sig, amplitude=-sc.rut_depth_m))
    if "ditch" in sc.baits:
        k = int(rng.integers(len(route) - 1))
        sig = float(rng.uniform(0.012, 0.03))
        lat = float(rng.choice([-1, 1]) * rng.uniform(3 * sig + sc.pipe_diameter_m / 2 + 0.02, 0.24))
        a, b = route[k], route[k + 1]
        dvec = (b - a) / np.linalg.norm(b - a)
        nvec = np.array([-dvec[1], dvec[0]])
        p0, p1 = a + lat * nvec, b + lat * nvec
        trenches.append(Trench(x0=p0[0], y0=p0[1], x1=p1[0], y1=p1[1], sigma=sig, amplitude=-float(rng.uniform(0.01, 0.03))))
    return Ground(slope_north=float(t * np.cos(az)), slope_east=float(t * np.sin(az)), bumps=bumps, trenches=trenches,
                    roughness=sc.grass_height_m, roughness_scale=sc.grass_scale_m, texture=sc.texture, texel=0.002,
                  patch_size=0.5, seed=int(seed))


def _pipe_colour(albedo: float, rng: np.random.Generator) -> tuple[float, float, float]:
    tint = rng.uniform(-0.08, 0.08, 3)
    return tuple(float(np.clip(albedo * 255 * (1 + v), 0, 255)) for v in tint)  # type: ignore[return-value]


def _baits(r: Randomization, route: np.ndarray, rng: np.random.Generator, colour) -> list[SceneObject]:
    """Hose, pipe lying on the ground (a straight ``hose`` of the pipe's size and colour), curb (a low ``wall``)."""
    sc, s = r.scene, RIG_SCALE
    total = float(np.linalg.norm(np.diff(route, axis=0), axis=1).sum())
    out = []
    for bait in sc.baits:
        pos = float(rng.uniform(0.15, 0.85) * total)
        sign = float(rng.choice([-1, 1]))
        if bait == "hose":
            x, y, h = _along(route, pos, sign * float(rng.uniform(0.04, 0.3)))
            out.append(make_object("hose", x, y, yaw_deg=h + float(rng.uniform(-30, 30)), scale=s, rng=rng,
                                   scale_jitter=0.08, diameter=float(rng.uniform(0.35, 0.6)),
                                   points=_hose_points(rng, float(rng.uniform(20, 40)), 1.2)))
        elif bait == "pipe_on_ground":
            lat = sign * float(rng.uniform(0.05, 0.25)) if sc.pipe else float(rng.uniform(-0.03, 0.03))
            x, y, h = _along(route, pos, lat)
            half = float(rng.uniform(0.35, 0.7)) / 2 / s
            out.append(make_object("hose", x, y, yaw_deg=h + float(rng.uniform(-10, 10)), scale=s, rng=rng,
                                   colour=colour, diameter=sc.pipe_diameter_m / s, points=[(-half, 0.0), (half, 0.0)]))
        elif bait == "curb":
            x, y, h = _along(route, pos, sign * float(rng.uniform(0.06, 0.3)))
            out.append(make_object("wall", x, y, yaw_deg=h + float(rng.uniform(-5, 5)), scale=s, rng=rng,
                                   length=float(rng.uniform(20, 40)), thickness=float(rng.uniform(0.3, 1.2)),
                                   height=float(rng.uniform(0.15, 0.5))))
    return out


def _vehicles(r: Randomization, route: np.ndarray, rng: np.random.Generator) -> list[SceneObject]:
    """Occluders (excavator boom over the pipe, tall vehicle right beside it), intruders, clutter."""
    sc, s = r.scene, RIG_SCALE
    total = float(np.linalg.norm(np.diff(route, axis=0), axis=1).sum())
    out = []
    for _ in range(sc.occluders):
        pos = float(rng.uniform(0.1, 0.9) * total)
        sign = float(rng.choice([-1, 1]))
        if rng.random() < 0.5:  # forward axis (boom) pointing across the pipe: heading -+ 80 deg
            x, y, h = _along(route, pos, sign * float(rng.uniform(0.08, 0.11)))
            out.append(make_object("excavator", x, y, yaw_deg=h - sign * float(rng.uniform(70, 90)), scale=s, rng=rng,
                                   scale_jitter=0.08, swing_deg=float(rng.uniform(-10, 10))))
        else:
            x, y, h = _along(route, pos, sign * float(rng.uniform(0.045, 0.06)))
            out.append(make_object("truck", x, y, yaw_deg=h + float(rng.choice([0.0, 180.0])), scale=s, rng=rng,
                                   scale_jitter=0.05))
    for _ in range(sc.intruders):
        kind = str(rng.choice(["excavator", "truck", "car", "person", "person"]))
        lo = 0.02 if kind == "person" else 0.06
        x, y, h = _along(route, float(rng.uniform(0, total)), float(rng.choice([-1, 1]) * rng.uniform(lo, 0.4)))
        yaw = None if kind == "person" else h + float(rng.uniform(-40, 40)) + float(rng.choice([0.0, 180.0]))
        out.append(make_object(kind, x, y, yaw_deg=yaw, scale=s, rng=rng, scale_jitter=0.08))
    for _ in range(sc.clutter):
        kind = str(rng.choice(["tree", "building", "wall"]))
        x, y, h = _along(route, float(rng.uniform(0, total)), float(rng.choice([-1, 1]) * rng.uniform(0.35, 0.8)))
        out.append(make_object(kind, x, y, yaw_deg=h + float(rng.uniform(-20, 20)), scale=s, rng=rng, scale_jitter=0.1))
    return out


def randomized_scenario(r: Randomization | int, frames: int = 20) -> Scenario:
    """The :class:`Scenario` of a drawn :class:`Randomization` (or of a seed); deterministic."""
    if not isinstance(r, Randomization):
        r = draw_randomization(int(r))
    rng = np.random.default_rng([r.seed, 0xB1D])
    sc, fl = r.scene, r.flight
    flown, pipe_route = _routes(r)
    route = np.array(pipe_route if sc.pipe else flown)
    ground = _ground(r, route, rng, seed=int(rng.integers(1 << 30)))
    colour = _pipe_colour(sc.pipe_albedo, rng)
    pipes = []
    if sc.pipe:
        r_pipe = sc.pipe_diameter_m / 2
        h_hi = PIPE_MAX_HEIGHT - r_pipe - 0.003 - sc.rut_depth_m
        heights = [float(np.clip(sc.pipe_height_m + rng.uniform(-0.003, 0.003), 0.02, h_hi)) for _ in pipe_route]
        spacing = sc.post_spacing_m if sc.supports == "posts" else 1000.0
        pipes = [Pipeline(route=pipe_route, diameter=sc.pipe_diameter_m, height=heights, post_spacing=spacing,
                          post_diameter=sc.pipe_diameter_m * float(rng.uniform(0.4, 0.7)), colour=colour)]
    objs = _baits(r, route, rng, colour) + _vehicles(r, route, rng)
    for i, o in enumerate(objs):
        o.id = i
    lo, hi = route.min(axis=0), route.max(axis=0)
    view = 0.5 * max(r.sensor.width_px, r.sensor.height_px) / r.sensor.focal_px * fl.altitude_m
    m = min(1.2, view + 0.15)
    bounds = (float(lo[0] - m), float(hi[0] + m), float(lo[1] - m), float(hi[1] + m))
    scene = Scene(name=f"random-{r.seed}", ground=ground, pipelines=pipes, objects=objs, lighting=_lighting(rng),
                  bounds=bounds)
    j = fl.jitter_deg
    traj = Trajectory(route=flown, offset=fl.offset_m, altitude=fl.altitude_m, speed=0.05, fps=30.0, lead_in=0.1,
                      lead_out=0.1, corner_smoothing=0.2, roll_deg=j, pitch_deg=j, yaw_deg=0.6 * j,
                      altitude_jitter=0.01, offset_jitter=0.01, jitter_period=5.0, seed=int(rng.integers(1 << 30)))
    mission = {"pipe_diameter": sc.pipe_diameter_m, "pipe_max_height": PIPE_MAX_HEIGHT, "row_distance": ROW_DISTANCE,
               "min_visible_length": MIN_VISIBLE, "scale": "test-rig 1:50"}
    desc = (f"randomised flight {r.seed}: {r.noise.kind} {r.sensor.width_px}x{r.sensor.height_px} f={r.sensor.focal_px:g}, "
            f"pipe {'present' if sc.pipe else 'absent'}, bend {sc.bend_deg:g} deg, slope {sc.slope_deg:g} deg, "
            f"baits {','.join(sc.baits) or 'none'}, altitude {fl.altitude_m:g} m")
    return Scenario(name=f"random-{r.seed}", description=desc, scene=scene, trajectory=traj,
                    sensor=DepthSensor(noise=r.noise), camera=camera_dict(r.sensor), mission=mission, frames=frames)


def _bin(v: float, edges: list[float], fmt: str = "{:g}") -> str:
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        if v < b:
            return f"{fmt.format(a)}-{fmt.format(b)}"
    return f">={fmt.format(edges[-1])}"


def factor_bins(r: Randomization) -> dict[str, str]:
    """The bench's factor bins of one flight: factor name -> bin label."""
    s, n, sc, fl = r.sensor, r.noise, r.scene, r.flight
    return {
        "noise": n.kind,
        "focal_px": _bin(s.focal_px, [450, 500, 550, 600, 650.01], "{:.0f}"),
        "resolution": f"{s.width_px}x{s.height_px}",
        "depth_scale": f"{s.depth_scale_per_m:.0f}",
        "shadow_side": "left" if n.baseline_m > 0 else "right",
        "pipe": "present" if sc.pipe else "absent",
        "pipe_diameter_mm": _bin(sc.pipe_diameter_m * 1000, [10, 12, 14, 16.01], "{:.0f}") if sc.pipe else "no pipe",
        "supports": sc.supports if sc.pipe else "no pipe",
        "albedo": ("dark" if sc.pipe_albedo < 0.3 else "bright" if sc.pipe_albedo > 0.6 else "mid") if sc.pipe else "no pipe",
        "slope_deg": _bin(sc.slope_deg, [0, 3, 6, 10.01], "{:.0f}"),
        "bend_deg": _bin(abs(sc.bend_deg), [0, 30, 60, 90.01], "{:.0f}"),
        "bumps": "yes" if sc.bumps and sc.bump_amplitude_m > 0.002 else "no",
        "ruts": "yes" if sc.ruts else "no",
        "grass": "yes" if sc.grass_height_m > 0 else "no",
        "baits": "yes" if sc.baits else "no",
        "occlusion": "yes" if sc.occluders else "no",
        "intruders": "yes" if sc.intruders or sc.occluders else "no",
        "altitude_m": _bin(fl.altitude_m, [0.75, 1.0, 1.25, 1.5001], "{:.2f}"),
    }


def record_randomized(seed: int, out: str | Path, frames: int = 20, **opts: Any) -> Path:
    """Record flight ``seed`` into ``out`` (dataset files, ``scenario.json``, ``randomization.json``)."""
    from onboard.sim.record import record_flight

    r = draw_randomization(seed)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "randomization.json").write_text(json.dumps(r.model_dump(mode="json"), indent=1) + "\n")
    return record_flight(randomized_scenario(r, frames), out, frames=frames, seed=int(seed), **opts)
