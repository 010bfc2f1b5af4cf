"""Shared builders for the simulator tests."""

from __future__ import annotations

from onboard.geometry import Pose
from onboard.sim.scene import Ground, Lighting, Pipeline, Scene
from onboard.sim.source import Simulator
from onboard.sim.trajectory import camera_pose_from_vehicle

S = 0.02  # rig scale


def nadir_pose(sim: Simulator, x: float, y: float, altitude: float, yaw: float = 0.0, roll: float = 0.0,
               pitch: float = 0.0) -> Pose:
    """Depth-camera pose of a vehicle at (x, y) ``altitude`` above the local ground."""
    h = float(sim.world.ground.height(x, y))
    return camera_pose_from_vehicle([x, y, -(h + altitude)], roll, pitch, yaw, sim.camera)


def straight_pipe_scene(objects=(), ground: Ground | None = None, shadows: bool = False) -> Scene:
    return Scene(
        name="test",
        ground=ground or Ground(texture="dirt", texel=0.004),
        pipelines=[Pipeline(route=[(-2.0, 0.0), (0.0, 0.0), (2.0, 0.3)], diameter=0.012, height=0.05)],
        objects=list(objects),
        lighting=Lighting(shadows=shadows),
        bounds=(-2.5, 2.5, -1.5, 1.5),
    )
