"""Test-rig simulator: a vectorised numpy ray-caster of RGB-D frames with exact ground truth.

The stand-in for the thesis's indoor rig (ch. 3.6, 7.2) and its full-scale counterpart.

Frames of the world
    World = local NED (x north, y east, z down), metres, origin on the ground at home (ground
    z ~ 0, "up" is negative z). Vehicle body = FRD. Depth camera = OpenCV optical frame;
    its pose = vehicle pose composed with ``camera.json``'s ``camera_to_body`` (default:
    looking straight down, image top towards the front), see
    :func:`~onboard.sim.trajectory.camera_pose_from_vehicle`.

Modules (one concept each)
    - :mod:`~onboard.sim.scene`: pydantic scene description (Ground, Pipeline, SceneObject,
      Lighting, Scene), :func:`load_scene` / :func:`save_scene` (JSON; YAML if PyYAML).
    - :mod:`~onboard.sim.objects`: :func:`make_object` (kind, x, y, yaw_deg, scale, rng, ...)
      and the primitive models of excavator, truck, car, person, building, tree, wall, hose.
    - :mod:`~onboard.sim.world`: :func:`compile_scene` -> World (primitives, entities, ground
      field, texture, pipe centre lines).
    - :mod:`~onboard.sim.render`: :class:`Renderer` (``render(pose, intr, shade=False)`` ->
      RenderResult with depth, primitive and entity masks, BGR), silhouettes, shadow map.
    - :mod:`~onboard.sim.sensor`: the depth sensor model (noise, disparity quantisation,
      projector shadow, holes, range).
    - :mod:`~onboard.sim.noise`: the randomised sensors' noise models (structured light, active
      stereo, time of flight; shadow side, edge dropout, holes, speckle), one function each.
    - :mod:`~onboard.sim.randomize`: one seed -> one flight with every sensor / scene / flight
      factor drawn (``record --randomize SEED``, ``randomization.json``).
    - :mod:`~onboard.sim.labels`: exact ``labels.jsonl`` truth (definitions in its docstring).
    - :mod:`~onboard.sim.trajectory`: :class:`Trajectory`, :class:`VehicleState`,
      :func:`camera_pose_from_vehicle`.
    - :mod:`~onboard.sim.scenarios`: ``flight1``..``flight6``, ``rig-3seg``, ``fullscale``,
      :func:`get_scenario`, :func:`make_scenario`.
    - :mod:`~onboard.sim.source`: :class:`Simulator` (render a frame for a pose) and
      :class:`SimSource` (the ``sim:NAME`` frame source).
    - :mod:`~onboard.sim.record` / :mod:`~onboard.sim.preview`: recorder and PNG montage;
      ``python -m onboard.sim record|preview|list`` (``record --randomize SEED`` for a randomised flight).

Names listed in ``__all__`` are imported lazily from their modules.
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {
    "Scene": "onboard.sim.scene",
    "Ground": "onboard.sim.scene",
    "Bump": "onboard.sim.scene",
    "Trench": "onboard.sim.scene",
    "Pipeline": "onboard.sim.scene",
    "SceneObject": "onboard.sim.scene",
    "Lighting": "onboard.sim.scene",
    "load_scene": "onboard.sim.scene",
    "save_scene": "onboard.sim.scene",
    "THIRD_PARTY_KINDS": "onboard.sim.scene",
    "CLUTTER_KINDS": "onboard.sim.scene",
    "make_object": "onboard.sim.objects",
    "compile_scene": "onboard.sim.world",
    "Renderer": "onboard.sim.render",
    "RenderResult": "onboard.sim.render",
    "DepthSensor": "onboard.sim.sensor",
    "Trajectory": "onboard.sim.trajectory",
    "VehicleState": "onboard.sim.trajectory",
    "camera_pose_from_vehicle": "onboard.sim.trajectory",
    "Scenario": "onboard.sim.scenarios",
    "SCENARIOS": "onboard.sim.scenarios",
    "get_scenario": "onboard.sim.scenarios",
    "make_scenario": "onboard.sim.scenarios",
    "Simulator": "onboard.sim.source",
    "SimSource": "onboard.sim.source",
    "record_flight": "onboard.sim.record",
    "NoiseModel": "onboard.sim.noise",
    "Randomization": "onboard.sim.randomize",
    "draw_randomization": "onboard.sim.randomize",
    "randomized_scenario": "onboard.sim.randomize",
    "record_randomized": "onboard.sim.randomize",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module 'onboard.sim' has no attribute {name!r}")
