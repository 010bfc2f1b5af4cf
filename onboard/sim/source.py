"""The simulator as a frame source (``sim:NAME``) and the per-frame render pipeline.

:class:`Simulator` renders one frame for a given depth-camera pose: a noise-free depth pass
from the depth camera, a shaded RGB pass from the RGB camera (``depth_to_rgb``), the depth
sensor model, and the exact labels. :class:`SimSource` iterates a scenario's trajectory (or
an external pose provider, e.g. the simulated autopilot) and yields
:class:`onboard.sources.Frame` s with ``truth`` set to the label object.
"""

from __future__ import annotations

import logging
from collections.abc import Iterator
from dataclasses import replace
from typing import Any

import numpy as np

from onboard.camera import CameraModel, DepthIntrinsics
from onboard.geometry import Pose
from onboard.mission import Mission
from onboard.sim.labels import frame_labels
from onboard.sim.render import Renderer, RenderResult
from onboard.sim.scenarios import Scenario, get_scenario
from onboard.sim.sensor import apply_depth_sensor
from onboard.sim.trajectory import PoseProvider, VehicleState, camera_pose_from_vehicle
from onboard.sim.world import World, compile_scene
from onboard.sources.base import Frame, SourceError

__all__ = ["SimSource", "Simulator", "rgb_pose_from_depth"]

log = logging.getLogger(__name__)


def rgb_pose_from_depth(depth_pose: Pose, camera: CameraModel) -> Pose:
    """Pose of the RGB camera in the world given the depth camera's (``depth_to_rgb`` extrinsics)."""
    e = camera.depth_to_rgb
    rgb_in_depth = Pose.from_matrix(e.R.T, -e.R.T @ e.t)
    return depth_pose.compose(rgb_in_depth)


def _scaled_camera(camera: CameraModel, factor: float) -> CameraModel:
    if factor == 1.0:
        return camera
    d = camera.depth.scaled(factor)
    depth = DepthIntrinsics(d.width, d.height, d.fx, d.fy, d.cx, d.cy, camera.depth.depth_scale,
                            camera.depth.min_depth, camera.depth.max_depth)
    return replace(camera, depth=depth, rgb=camera.rgb.scaled(factor))


class Simulator:
    """Renders frames of one scenario for arbitrary depth-camera poses.

    After each :meth:`render`, ``last`` holds the ``(depth_pass, rgb_pass)``
    :class:`~onboard.sim.render.RenderResult` s: noise-free depth and the per-pixel entity
    masks of both cameras (``world.entities[i]`` tells what entity ``i`` is), for tests,
    evaluators and training-data extraction.
    """

    def __init__(self, scenario: Scenario, seed: int = 0, resolution: float = 1.0, noise: bool = True,
                 shadows: bool | None = None, world: World | None = None):
        self.scenario = scenario
        self.seed = int(seed)
        self.camera: CameraModel = _scaled_camera(scenario.camera_model(), resolution)
        self.mission: Mission = scenario.mission_model()
        scene = scenario.scene
        if shadows is not None:
            scene = scene.model_copy(update={"lighting": scene.lighting.model_copy(update={"shadows": shadows})})
        self.world: World = world or compile_scene(scene)
        self.renderer = Renderer(self.world)
        self.sensor = scenario.sensor if noise else scenario.sensor.model_copy(update={"enabled": False})
        self.last: tuple[RenderResult, RenderResult] | None = None
        self._albedo_lut: np.ndarray | None = None

    def render_passes(self, pose: Pose, index: int = 0) -> tuple[RenderResult, RenderResult]:
        """Noise-free depth pass (depth camera) and shaded RGB pass (RGB camera) for ``pose``."""
        rng = np.random.default_rng([self.seed, index, 1])
        li = self.world.scene.lighting
        exposure = float(1.0 + li.exposure_jitter * np.clip(rng.standard_normal(), -2.5, 2.5))
        dres = self.renderer.render(pose, self.camera.depth, shade=False)
        rres = self.renderer.render(rgb_pose_from_depth(pose, self.camera), self.camera.rgb, shade=True, rng=rng,
                                    exposure=exposure)
        return dres, rres

    def render(self, pose: Pose, index: int = 0, timestamp: float = 0.0, vehicle: VehicleState | None = None,
               labels: bool = True) -> Frame:
        """One :class:`Frame` (raw depth, BGR, pose, truth) seen from depth-camera ``pose`` (world)."""
        dres, rres = self.render_passes(pose, index)
        rng = np.random.default_rng([self.seed, index, 2])
        albedo = self._albedo(dres) if self.sensor.enabled and self.sensor.noise is not None else None
        raw = apply_depth_sensor(dres.depth, self.camera, self.sensor, rng, albedo)
        truth = None
        if labels:
            truth = frame_labels(self.world, self.renderer, dres, rres, self.camera, self.mission, index, timestamp)
            if vehicle is not None:
                truth["vehicle"] = {
                    "position": [round(float(v), 5) for v in vehicle.position],
                    "rpy_deg": [round(float(np.degrees(a)), 3) for a in (vehicle.roll, vehicle.pitch, vehicle.yaw)],
                }
        self.last = (dres, rres)
        meta: dict[str, Any] = {"scenario": self.scenario.name}
        return Frame(index=index, timestamp=float(timestamp), depth=raw, rgb=rres.bgr, pose=pose, truth=truth, meta=meta)

    def _albedo(self, dres: RenderResult) -> np.ndarray:
        """Per-pixel albedo in [0, 1] of the depth pass, for noise models: a primitive's mean colour;
        the ground 0.4 (near-infrared reflectance of soil ~0.3, of vegetation ~0.5)."""
        if self._albedo_lut is None:
            cols = [float(np.mean(p.colour)) for p in self.world.prims]
            self._albedo_lut = np.array([0.0, 0.4, *cols], np.float32)
        return self._albedo_lut[dres.prim + 1]

    def render_vehicle(self, state: VehicleState, index: int = 0, labels: bool = True) -> Frame:
        """As :meth:`render` from a vehicle state (NED position, roll/pitch/yaw)."""
        pose = camera_pose_from_vehicle(state.position, state.roll, state.pitch, state.yaw, self.camera)
        return self.render(pose, index, state.t, state, labels)


class SimSource:
    """Frame source over a simulator scenario (``open_source("sim:flight5")``).

    ``scenario``: a name of :data:`onboard.sim.scenarios.SCENARIOS`, a scenario JSON path or a
    :class:`Scenario` (default ``flight5``). ``frames``: how many frames (default: the
    scenario's); ``stride``: 30-fps ticks between frames (default: spread ``frames`` over the
    whole route; with ``pose_provider`` default 1). ``pose_provider(t)`` returns a
    :class:`VehicleState`, a depth-camera :class:`Pose` or None (end) -- the closed-loop hook.
    Other options: ``resolution`` (image scale factor, e.g. 0.25 for fast tests), ``noise``
    (depth sensor model on/off), ``shadows``, ``labels`` (compute truth, default True).
    """

    def __init__(self, scenario: str | Scenario | None = None, seed: int = 0, frames: int | None = None,
                 pose_provider: PoseProvider | None = None, stride: int | None = None, resolution: float = 1.0,
                 noise: bool = True, shadows: bool | None = None, labels: bool = True, **opts: Any):
        opts.pop("skip_bad", None)  # a recorded-flight option open_source may pass along: meaningless here
        if opts:
            raise SourceError(f"sim: unknown option(s) {', '.join(sorted(opts))}")
        try:
            self.scenario = scenario if isinstance(scenario, Scenario) else get_scenario(scenario, seed)
        except ValueError as exc:
            raise SourceError(f"sim: {exc}") from exc
        self.sim = Simulator(self.scenario, seed=seed, resolution=resolution, noise=noise, shadows=shadows)
        self.camera: CameraModel = self.sim.camera
        self.mission: Mission = self.sim.mission
        self.world = self.sim.world
        self.frames = frames if frames is not None else (None if pose_provider is not None else self.scenario.frames)
        self.pose_provider = pose_provider
        self.stride = stride if stride is not None else (1 if pose_provider is not None else self.scenario.auto_stride(self.frames))
        self.labels = labels
        self._closed = False

    def states(self) -> list[VehicleState]:
        """The scripted trajectory's vehicle states for this source's frames and stride."""
        return self.scenario.trajectory.states(self.world.ground.height, self.frames, self.stride,
                                               self.scenario.default_route())

    def render(self, pose: Pose, index: int = 0, timestamp: float = 0.0) -> Frame:
        """Render one frame from an explicit depth-camera pose (world)."""
        return self.sim.render(pose, index, timestamp, labels=self.labels)

    def __iter__(self) -> Iterator[Frame]:
        if self.pose_provider is None:
            for i, st in enumerate(self.states()):
                if self._closed:
                    return
                yield self.sim.render_vehicle(st, i, self.labels)
            return
        fps = self.scenario.trajectory.fps
        i = 0
        while not self._closed and (self.frames is None or i < self.frames):
            t = i * self.stride / fps
            got = self.pose_provider(t)
            if got is None:
                return
            if isinstance(got, Pose):
                yield self.sim.render(got, i, t, labels=self.labels)
            else:
                st = got if got.t == t else VehicleState(t, got.position, got.roll, got.pitch, got.yaw)
                yield self.sim.render_vehicle(st, i, self.labels)
            i += 1

    def close(self) -> None:
        self._closed = True
