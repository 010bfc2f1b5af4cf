"""Named scenarios: the six test flights of thesis Table 7-1 at rig scale, ``rig-3seg``, ``fullscale``.

Test rig (thesis 7.2, scale 1:50): a 1.2 cm pipe whose centre line stands about 5 cm above the
ground on posts, about 3 m long with two bends, right-of-way 15 cm each side, the ASUS Xtion
(640x480, 57 x 43 deg, 0.5-4 m; ``camera.json`` default fx = fy = 570.3) flown at ~5 cm/s
at 1.0 m (flights 1, 3, 5) or 1.2 m (2, 4, 6) with 30 fps timestamps.

=========  ========  ========  ==========  ==================================================
flight     altitude  pipeline  intruders   ground / jitter
=========  ========  ========  ==========  ==================================================
flight1    1.0 m     absent    absent      flat grass, roll/pitch +-2 deg
flight2    1.2 m     absent    absent      2 deg slope north, small bumps, dirt, +-4 deg
flight3    1.0 m     present   absent      bumps 1.2 cm, mixed, +-3 deg
flight4    1.2 m     present   absent      slope north+east, bumps 1.5 cm, mixed, +-6 deg
flight5    1.0 m     present   present     slope east, bumps 2 cm, gravel/mixed, +-5 deg
flight6    1.2 m     present   present     3 deg slope, bumps 2 cm, mixed, +-9 deg
=========  ========  ========  ==========  ==================================================

Every flight has clutter: low walls (one across the route), a hose lying on the ground beside
the pipe (in the ROW: the pipe detector's bait), a second hose across the route, buildings at
the sides whose edges come into view, trees (one whose crown overhangs the pipe). Flights 5
and 6 add two excavators, two trucks (box and tipper), two cars and three people at 1:50: two
groups inside the ROW (an excavator whose boom crosses the pipe; two people and a car) and the
rest 0.3-0.4 m off the pipe, so that about half of the frames show an in-ROW intruder and
most show one outside the ROW. Flights 1 and 2 fly the same route with the pipe removed.
Default recordings: 93-97 % of the frames of flights 3-6 have ``pipeline: true`` (the rest
are the lead-in and lead-out beyond the pipe's ends).

``rig-3seg``: a three-segment rig route with a 30 deg and a 60 deg bend (headings 0, 30,
-30 deg), flown at 1.0 m with the thesis's 20 cm cross-follow offset -- the closed-loop
navigator's scene. ``fullscale``: a 1.2 m pipe on 1.5-3 m supports, ROW 10 m, flown at 40-60 m
with a notional long-range depth sensor (see :func:`fullscale_camera`).

Recording: ``frames`` (default 240) frames spread over the whole route (``stride`` 30-fps
ticks apart), so a default recording shows every part of the route.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from onboard.camera import CameraModel
from onboard.mission import Mission
from onboard.sim.objects import make_object
from onboard.sim.scene import Bump, Ground, Lighting, Pipeline, Scene, SceneObject
from onboard.sim.sensor import DepthSensor
from onboard.sim.trajectory import Trajectory

__all__ = ["SCENARIOS", "Scenario", "fullscale_camera", "get_scenario", "load_scenario", "make_scenario", "rig_camera"]

RIG_SCALE = 0.02


class Scenario(BaseModel):
    """A complete simulated flight: world, sensor, trajectory and mission."""

    model_config = ConfigDict(extra="forbid")

    name: str
    description: str = ""
    scene: Scene
    trajectory: Trajectory
    sensor: DepthSensor = Field(default_factory=DepthSensor)
    camera: dict[str, Any]
    mission: dict[str, Any]
    frames: int = Field(240, gt=0, description="default number of recorded frames")

    def camera_model(self) -> CameraModel:
        return CameraModel.from_dict(self.camera, source=f"scenario {self.name}")

    def mission_model(self) -> Mission:
        return Mission.model_validate(self.mission)

    def default_route(self) -> list[tuple[float, float]] | None:
        return list(self.scene.pipelines[0].route) if self.scene.pipelines else None

    def auto_stride(self, frames: int | None = None) -> int:
        """30-fps ticks between recorded frames so that ``frames`` frames cover the route."""
        n = frames or self.frames
        full = self.trajectory.full_rate_frames(self.trajectory.route or self.default_route())
        return max(1, full // max(n, 1))


def rig_camera() -> dict[str, Any]:
    """The spec's ``camera.json`` (Kinect/Xtion VGA, millimetre depth, 0.5-4 m)."""
    return {
        "depth": {"width": 640, "height": 480, "fx": 570.3, "fy": 570.3, "cx": 319.5, "cy": 239.5,
                  "depth_scale": 1000.0, "min_depth": 0.5, "max_depth": 4.0},
        "rgb": {"width": 640, "height": 480, "fx": 525.0, "fy": 525.0, "cx": 319.5, "cy": 239.5},
        "depth_to_rgb": {"R": np.eye(3).tolist(), "t": [0.025, 0.0, 0.0]},
        "camera_to_body": {"R": [[0, -1, 0], [1, 0, 0], [0, 0, 1]], "t": [0.0, 0.0, 0.0]},
    }


def fullscale_camera() -> dict[str, Any]:
    """A notional long-range RGB-D sensor for 40-60 m altitude.

    Same 57 x 43 deg VGA geometry as the Xtion (so image-space sizes match the rig at 1:50),
    depth 10-100 m at 500 units/m (2 mm; uint16 holds 131 m), RGB 10 cm beside the depth camera.
    """
    return {
        "depth": {"width": 640, "height": 480, "fx": 570.3, "fy": 570.3, "cx": 319.5, "cy": 239.5,
                  "depth_scale": 500.0, "min_depth": 10.0, "max_depth": 100.0},
        "rgb": {"width": 640, "height": 480, "fx": 525.0, "fy": 525.0, "cx": 319.5, "cy": 239.5},
        "depth_to_rgb": {"R": np.eye(3).tolist(), "t": [0.10, 0.0, 0.0]},
        "camera_to_body": {"R": [[0, -1, 0], [1, 0, 0], [0, 0, 1]], "t": [0.0, 0.0, 0.0]},
    }


#: Full-scale sensor noise: the Kinect model scaled by the 1:50 similarity (sigma and the
#: quantisation step / 50), so at 50 m it is 7 cm / 14 cm -- the same fraction of the 1.2 m pipe
#: as the Xtion's at 1 m of the 1.2 cm rig pipe; a co-located emitter (0.3 m) casts thin shadows.
FULLSCALE_SENSOR = DepthSensor(sigma_coeff=1.425e-3 / 50, disparity_step=2.85e-3 / 50, projector_offset=0.3,
                               hole_fraction=0.01, hole_size_px=5.0)


# ------------------------------------------------------------------ helpers
def _along(route: np.ndarray, s: float, lateral: float) -> tuple[float, float, float]:
    """Point at arc length ``s`` along ``route`` moved ``lateral`` metres to the right; heading (deg)."""
    seg = np.diff(route, axis=0)
    lens = np.linalg.norm(seg, axis=1)
    cum = np.concatenate([[0.0], np.cumsum(lens)])
    s = float(np.clip(s, 0, cum[-1]))
    i = int(np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(lens) - 1))
    d = seg[i] / lens[i]
    p = route[i] + d * (s - cum[i])
    right = np.array([-d[1], d[0]])
    q = p + lateral * right
    return float(q[0]), float(q[1]), float(np.degrees(np.arctan2(d[1], d[0])))


def _route_from_headings(start, lengths, headings_deg) -> list[tuple[float, float]]:
    pts = [np.asarray(start, float)]
    for L, h in zip(lengths, headings_deg, strict=True):
        a = np.radians(h)
        pts.append(pts[-1] + L * np.array([np.cos(a), np.sin(a)]))
    return [(float(p[0]), float(p[1])) for p in pts]


def _bumps(rng: np.random.Generator, bounds, n: int, amp: float, sigma: tuple[float, float]) -> list[Bump]:
    if amp <= 0 or n <= 0:
        return []
    x0, x1, y0, y1 = bounds
    return [
        Bump(x=float(rng.uniform(x0, x1)), y=float(rng.uniform(y0, y1)), sigma=float(rng.uniform(*sigma)),
             amplitude=float(rng.choice([-1, 1]) * rng.uniform(0.4, 1.0) * amp))
        for _ in range(n)
    ]


def _bounds(route: np.ndarray, margin_along: float, margin_side: float) -> tuple[float, float, float, float]:
    lo, hi = route.min(axis=0), route.max(axis=0)
    return (float(lo[0] - margin_along), float(hi[0] + margin_along), float(lo[1] - margin_side), float(hi[1] + margin_side))


def _place(kind: str, route: np.ndarray, s: float, lateral: float, rng: np.random.Generator, scale: float,
           yaw_rel: float | None = 0.0, jitter: float = 0.0, **params) -> SceneObject:
    x, y, heading = _along(route, s + rng.uniform(-jitter, jitter), lateral + rng.uniform(-jitter, jitter) * 0.5)
    yaw = None if yaw_rel is None else heading + yaw_rel + rng.uniform(-12, 12)
    return make_object(kind, x, y, yaw_deg=yaw, scale=scale, rng=rng, scale_jitter=0.08, **params)


def _hose_points(rng: np.random.Generator, length: float, wiggle: float, n: int = 9) -> list[tuple[float, float]]:
    xs = np.linspace(-length / 2, length / 2, n)
    ys = np.cumsum(rng.normal(0, wiggle, n))
    ys -= np.linspace(ys[0], ys[-1], n)
    return [(float(a), float(b)) for a, b in zip(xs, ys, strict=True)]


# ------------------------------------------------------------------- rig flights
RIG_ROUTE = [(0.0, 0.0), (1.1, 0.0), (1.95, 0.45), (3.05, 0.35)]

_FLIGHTS: dict[int, dict[str, Any]] = {
    1: {"alt": 1.0, "pipe": False, "intruders": False, "slope": (0.0, 0.0), "bumps": 0.0, "jitter": 2.0, "texture": "grass", "offset": 0.03},
    2: {"alt": 1.2, "pipe": False, "intruders": False, "slope": (0.035, 0.0), "bumps": 0.008, "jitter": 4.0, "texture": "dirt", "offset": -0.04},
    3: {"alt": 1.0, "pipe": True, "intruders": False, "slope": (0.0, 0.0), "bumps": 0.012, "jitter": 3.0, "texture": "mixed", "offset": 0.05},
    4: {"alt": 1.2, "pipe": True, "intruders": False, "slope": (0.02, 0.04), "bumps": 0.015, "jitter": 6.0, "texture": "mixed", "offset": -0.06},
    5: {"alt": 1.0, "pipe": True, "intruders": True, "slope": (0.0, 0.03), "bumps": 0.02, "jitter": 5.0, "texture": "gravel", "offset": 0.04},
    6: {"alt": 1.2, "pipe": True, "intruders": True, "slope": (0.05, 0.0), "bumps": 0.02, "jitter": 9.0, "texture": "mixed", "offset": -0.05},
}


def _rig_clutter(route: np.ndarray, rng: np.random.Generator, crossing: bool = True) -> list[SceneObject]:
    s = RIG_SCALE
    total = float(np.linalg.norm(np.diff(route, axis=0), axis=1).sum())
    objs = [
        # a hose lying beside the pipe inside the ROW (bait), and one across the route
        _place("hose", route, total * 0.62, 0.10, rng, s, 0.0, 0.03, diameter=0.5,
               points=_hose_points(rng, 42.0, 1.2)),
        _place("wall", route, total * 0.18, -0.34, rng, s, 0.0, 0.03, length=30.0, height=1.2),
        _place("wall", route, total * 0.92, 0.30, rng, s, 80.0, 0.03, length=14.0),
        _place("building", route, total * 0.35, 0.62, rng, s, 0.0, 0.04, length=22.0, width=14.0),
        _place("building", route, total * 0.80, -0.66, rng, s, 5.0, 0.04, length=18.0, width=14.0),
        _place("tree", route, total * 0.47, 0.05, rng, s, None, 0.0, conifer=False, height=9.0, crown=3.2),
        _place("tree", route, total * 0.08, 0.32, rng, s, None, 0.03, conifer=True),
        _place("tree", route, total * 0.72, -0.40, rng, s, None, 0.03),
        _place("tree", route, total * 0.25, -0.55, rng, s, None, 0.03),
    ]
    if crossing:
        objs.append(_place("hose", route, total * 0.40, -0.02, rng, s, 75.0, 0.02, diameter=0.45,
                           points=_hose_points(rng, 30.0, 1.5)))
    return objs


def _rig_intruders(route: np.ndarray, rng: np.random.Generator) -> list[SceneObject]:
    s = RIG_SCALE
    total = float(np.linalg.norm(np.diff(route, axis=0), axis=1).sum())
    # two in-ROW groups (about half of the frames show an in-ROW intruder), the rest outside
    return [
        _place("excavator", route, total * 0.20, -0.10, rng, s, 70.0, 0.02),      # in ROW, boom towards the pipe
        _place("car", route, total * 0.04, -0.32, rng, s, 0.0, 0.02),             # outside
        _place("truck", route, total * 0.42, 0.36, rng, s, 0.0, 0.02),            # outside
        _place("person", route, total * 0.45, -0.30, rng, s, None, 0.01),         # outside
        _place("person", route, total * 0.71, 0.06, rng, s, None, 0.01),          # in ROW
        _place("person", route, total * 0.72, 0.09, rng, s, None, 0.01),          # in ROW
        _place("car", route, total * 0.75, 0.10, rng, s, 180.0, 0.02),            # in ROW
        _place("excavator", route, total * 0.93, 0.40, rng, s, 90.0, 0.02, swing_deg=0.0),  # outside, boom away
        _place("truck", route, total * 0.98, -0.36, rng, s, 0.0, 0.02, tipper=True),  # outside
    ]


def _lighting(rng: np.random.Generator) -> Lighting:
    return Lighting(sun_azimuth_deg=float(rng.uniform(0, 360)), sun_elevation_deg=float(rng.uniform(38, 72)),
                    ambient=float(rng.uniform(0.32, 0.48)), diffuse=float(rng.uniform(0.6, 0.8)),
                    exposure=float(rng.uniform(0.9, 1.08)))


def rig_flight(n: int, seed: int = 0) -> Scenario:
    """Thesis test flight ``n`` (1-6) at rig scale; ``seed`` varies placements, colours, noise."""
    f = _FLIGHTS[n]
    rng = np.random.default_rng([n, seed])
    route = np.array(RIG_ROUTE)
    bounds = _bounds(route, 1.1, 1.0)
    heights = [float(0.05 + rng.uniform(-0.004, 0.004)) for _ in RIG_ROUTE]
    pipes = [Pipeline(route=RIG_ROUTE, diameter=0.012, height=heights, post_spacing=0.25, post_diameter=0.006)] if f["pipe"] else []
    objs = _rig_clutter(route, rng, crossing=True)
    if f["intruders"]:
        objs += _rig_intruders(route, rng)
    for i, o in enumerate(objs):
        o.id = i
    ground = Ground(slope_north=f["slope"][0], slope_east=f["slope"][1],
                    bumps=_bumps(rng, bounds, 14, f["bumps"], (0.18, 0.45)), texture=f["texture"], texel=0.002,
                    patch_size=0.5, seed=int(rng.integers(1 << 30)))
    scene = Scene(name=f"flight{n}", ground=ground, pipelines=pipes, objects=objs, lighting=_lighting(rng), bounds=bounds)
    j = f["jitter"]
    traj = Trajectory(route=RIG_ROUTE, offset=f["offset"], altitude=f["alt"], speed=0.05, fps=30.0, lead_in=0.25,
                      lead_out=0.25, corner_smoothing=0.25, roll_deg=j, pitch_deg=j, yaw_deg=j * 0.6,
                      altitude_jitter=0.02 + 0.003 * j, offset_jitter=0.03, jitter_period=5.0,
                      seed=int(rng.integers(1 << 30)))
    mission = {"pipe_diameter": 0.012, "pipe_max_height": 0.08, "row_distance": 0.15, "min_visible_length": 0.3,
               "scale": "test-rig 1:50"}
    desc = (f"thesis test flight {n}: altitude {f['alt']} m, pipeline {'present' if f['pipe'] else 'absent'}, "
            f"third-party intruders {'present' if f['intruders'] else 'absent'}, clutter, jitter +-{j:g} deg")
    return Scenario(name=f"flight{n}", description=desc, scene=scene, trajectory=traj, sensor=DepthSensor(),
                    camera=rig_camera(), mission=mission, frames=240)


def rig_3seg(seed: int = 0) -> Scenario:
    """Three-segment rig route (30 deg and 60 deg bends) for the closed-loop navigator, R = 0.20 m."""
    rng = np.random.default_rng([7, seed])
    route_l = _route_from_headings((0.0, 0.0), [1.2, 1.0, 1.2], [0.0, 30.0, -30.0])
    route = np.array(route_l)
    bounds = _bounds(route, 1.1, 1.1)
    pipes = [Pipeline(route=route_l, diameter=0.012, height=0.05, post_spacing=0.25, post_diameter=0.006)]
    s = RIG_SCALE
    total = float(np.linalg.norm(np.diff(route, axis=0), axis=1).sum())
    objs = [
        _place("hose", route, total * 0.3, -0.12, rng, s, 0.0, 0.02, diameter=0.5, points=_hose_points(rng, 25.0, 1.0)),
        _place("wall", route, total * 0.7, 0.45, rng, s, 0.0, 0.02, length=25.0),
        _place("tree", route, total * 0.5, -0.45, rng, s, None, 0.02),
        _place("building", route, total * 0.15, 0.7, rng, s, 0.0, 0.02, length=20.0, width=12.0),
    ]
    for i, o in enumerate(objs):
        o.id = i
    ground = Ground(bumps=_bumps(rng, bounds, 8, 0.006, (0.25, 0.5)), texture="mixed", texel=0.002, patch_size=0.5,
                    seed=int(rng.integers(1 << 30)))
    scene = Scene(name="rig-3seg", ground=ground, pipelines=pipes, objects=objs, lighting=_lighting(rng), bounds=bounds)
    traj = Trajectory(route=route_l, offset=0.20, altitude=1.0, speed=0.05, lead_in=0.2, lead_out=0.2,
                      corner_smoothing=0.3, roll_deg=2.0, pitch_deg=2.0, altitude_jitter=0.01, seed=int(rng.integers(1 << 30)))
    mission = {"pipe_diameter": 0.012, "pipe_max_height": 0.08, "row_distance": 0.15, "min_visible_length": 0.3,
               "scale": "test-rig 1:50"}
    return Scenario(name="rig-3seg", description="3-segment rig route, 30 and 60 deg bends, 1.0 m, cross-follow 0.20 m",
                    scene=scene, trajectory=traj, camera=rig_camera(), mission=mission, frames=240)


def fullscale(seed: int = 0) -> Scenario:
    """Full-size pipeline: 1.2 m pipe on 1.5-3 m supports, ROW 10 m, flown at 40-60 m."""
    rng = np.random.default_rng([9, seed])
    route_l = [(0.0, 0.0), (80.0, 0.0), (135.0, 32.0), (200.0, 22.0)]
    route = np.array(route_l)
    bounds = _bounds(route, 42.0, 38.0)
    heights = [float(0.6 + rng.uniform(1.5, 3.0)) for _ in route_l]
    pipes = [Pipeline(route=route_l, diameter=1.2, height=heights, post_spacing=12.0, post_diameter=0.45,
                      colour=(150, 150, 140))]
    total = float(np.linalg.norm(np.diff(route, axis=0), axis=1).sum())
    objs = [
        _place("excavator", route, total * 0.18, -6.0, rng, 1.0, 70.0, 1.0),
        _place("truck", route, total * 0.30, 18.0, rng, 1.0, 0.0, 1.0),
        _place("car", route, total * 0.45, 5.5, rng, 1.0, 180.0, 1.0),
        _place("person", route, total * 0.47, 3.0, rng, 1.0, None, 0.5),
        _place("person", route, total * 0.47, 4.0, rng, 1.0, None, 0.5),
        _place("car", route, total * 0.62, -16.0, rng, 1.0, 10.0, 1.0),
        _place("truck", route, total * 0.75, -7.0, rng, 1.0, 0.0, 1.0, tipper=True),
        _place("excavator", route, total * 0.90, 12.0, rng, 1.0, -100.0, 1.0),
        _place("person", route, total * 0.85, -20.0, rng, 1.0, None, 0.5),
        _place("hose", route, total * 0.55, -4.0, rng, 1.0, 0.0, 1.0, diameter=0.8, points=_hose_points(rng, 45.0, 1.5)),
        _place("wall", route, total * 0.10, 14.0, rng, 1.0, 0.0, 1.0, length=35.0),
        _place("building", route, total * 0.35, -28.0, rng, 1.0, 0.0, 2.0, length=24.0, width=14.0),
        _place("building", route, total * 0.70, 27.0, rng, 1.0, 15.0, 2.0),
        _place("tree", route, total * 0.50, 1.0, rng, 1.0, None, 0.0, height=11.0, crown=4.0),
        _place("tree", route, total * 0.25, -14.0, rng, 1.0, None, 2.0),
        _place("tree", route, total * 0.80, 18.0, rng, 1.0, None, 2.0, conifer=True),
    ]
    for i, o in enumerate(objs):
        o.id = i
    ground = Ground(slope_north=0.01, slope_east=-0.015, bumps=_bumps(rng, bounds, 16, 1.5, (12.0, 30.0)),
                    texture="mixed", texel=0.065, patch_size=25.0, seed=int(rng.integers(1 << 30)))
    scene = Scene(name="fullscale", ground=ground, pipelines=pipes, objects=objs, lighting=_lighting(rng), bounds=bounds)
    traj = Trajectory(route=route_l, offset=3.0, altitude=50.0, speed=5.0, lead_in=12.0, lead_out=12.0,
                      corner_smoothing=15.0, roll_deg=5.0, pitch_deg=5.0, yaw_deg=3.0, altitude_jitter=8.0,
                      offset_jitter=2.0, jitter_period=6.0, seed=int(rng.integers(1 << 30)))
    top = max(heights) + 0.6
    mission = {"pipe_diameter": 1.2, "pipe_max_height": round(top + 0.5, 2), "row_distance": 10.0,
               "min_visible_length": 15.0, "scale": "full scale"}
    return Scenario(name="fullscale", description="full-size pipeline (1.2 m on 1.5-3 m supports), ROW 10 m, 40-60 m altitude",
                    scene=scene, trajectory=traj, sensor=FULLSCALE_SENSOR, camera=fullscale_camera(), mission=mission,
                    frames=240)


def make_scenario(scene: Scene, trajectory: Trajectory | None = None, camera: dict[str, Any] | None = None,
                  sensor: DepthSensor | None = None, mission: dict[str, Any] | None = None, name: str | None = None,
                  frames: int = 240) -> Scenario:
    """A scenario around a programmatic ``scene`` (rig camera, Kinect noise and rig mission by default).

    Without a ``trajectory`` it flies the first pipeline's route (or north from home) at 1 m.
    """
    if trajectory is None:
        route = None if scene.pipelines else [(0.0, 0.0), (1.0, 0.0)]
        trajectory = Trajectory(route=route, altitude=1.0)
    return Scenario(name=name or scene.name, scene=scene, trajectory=trajectory, sensor=sensor or DepthSensor(),
                    camera=camera or rig_camera(), mission=mission or Mission().model_dump(), frames=frames)


SCENARIOS: dict[str, str] = {
    **{f"flight{n}": f"thesis Table 7-1 test {n} (rig 1:50)" for n in range(1, 7)},
    "rig-3seg": "3-segment rig route with 30/60 deg bends, cross-follow 0.20 m (closed-loop navigator)",
    "fullscale": "full-size pipeline, ROW 10 m, 40-60 m altitude, long-range depth sensor",
}


def get_scenario(name: str | None = None, seed: int = 0) -> Scenario:
    """A named scenario (default ``flight5``) or a scenario JSON file path."""
    name = name or "flight5"
    if name.startswith("flight") and name[6:].isdigit() and int(name[6:]) in _FLIGHTS:
        return rig_flight(int(name[6:]), seed)
    if name == "rig-3seg":
        return rig_3seg(seed)
    if name == "fullscale":
        return fullscale(seed)
    if Path(name).is_file():
        return load_scenario(name)
    raise ValueError(f"unknown scenario {name!r} (known: {', '.join(SCENARIOS)}, or a scenario .json file)")


def load_scenario(path: str | Path) -> Scenario:
    """A scenario from a JSON file (``Scenario.model_dump_json()`` of one of the above, edited)."""
    path = Path(path)
    try:
        return Scenario.model_validate(json.loads(path.read_text()))
    except (OSError, ValueError) as exc:
        raise ValueError(f"{path}: invalid scenario file ({str(exc).splitlines()[0]})") from exc
