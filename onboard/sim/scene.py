"""Scene description of the simulator: pydantic models, loadable from JSON or YAML.

World frame: local NED (x north, y east, z down), metres, origin on the ground at home; the
ground height is z ~ 0 and "up" is negative z. A scene is

- a :class:`Ground`: plane with an optional slope, smooth Gaussian bumps and straight
  trenches (ruts, ditches), an optional grass / stubble height texture, RGB-textured with
  seeded procedural grass / dirt / gravel;
- :class:`Pipeline` s: a polyline route of (north, east) vertices; the pipe is a straight
  cylinder between consecutive vertices (a sphere fills each bend) whose centre line stands
  ``height`` above the local ground at each vertex, carried by vertical support posts;
- :class:`SceneObject` s with a class (``kind``), pose (x, y, yaw) and scale: the third-party
  vehicles and people of :data:`THIRD_PARTY_KINDS` and the clutter of :data:`CLUTTER_KINDS`;
- :class:`Lighting`: sun direction, ambient, optional cast shadows.

Build one programmatically (``Scene(objects=[make_object("car", 1.0, 0.2, rng=rng)])``, see
:mod:`onboard.sim.objects`) or load it with :func:`load_scene`.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

__all__ = [
    "ALL_KINDS",
    "CLUTTER_KINDS",
    "THIRD_PARTY_KINDS",
    "Bump",
    "Ground",
    "Trench",
    "Lighting",
    "Pipeline",
    "Scene",
    "SceneError",
    "SceneObject",
    "load_scene",
    "save_scene",
]

#: Classes that are third-party interference (the GCS's "intruders" proper).
THIRD_PARTY_KINDS: tuple[str, ...] = ("excavator", "truck", "car", "person")
#: Clutter: labelled with their class in ``labels.jsonl`` but ``third_party: false``.
CLUTTER_KINDS: tuple[str, ...] = ("building", "tree", "wall", "hose")
ALL_KINDS: tuple[str, ...] = THIRD_PARTY_KINDS + CLUTTER_KINDS

RGB = tuple[float, float, float]


class SceneError(ValueError):
    """A scene file is missing or malformed."""


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid")


class Bump(_Model):
    """A smooth Gaussian bump (or dip, negative amplitude) of the ground, metres."""

    x: float
    y: float
    sigma: float = Field(gt=0, description="standard deviation of the Gaussian, m")
    amplitude: float = Field(description="height at the centre, m, positive up")


class Trench(_Model):
    """A straight groove (negative amplitude: rut, ditch) or ridge along a segment, Gaussian cross-section.

    ``height(p) = amplitude * exp(-d^2 / (2 sigma^2))`` with ``d`` the horizontal distance from
    ``p`` to the segment (x0, y0)-(x1, y1), metres.
    """

    x0: float
    y0: float
    x1: float
    y1: float
    sigma: float = Field(gt=0, description="half-width (std of the cross-section), m")
    amplitude: float = Field(description="height on the centre line, m, positive up (negative: a groove)")


class Ground(_Model):
    """Ground surface: ``height(x, y) = slope_north * x + slope_east * y + sum(bumps)``, metres up."""

    slope_north: float = Field(0.0, description="rise per metre northwards (tan of the slope angle)")
    slope_east: float = Field(0.0, description="rise per metre eastwards")
    bumps: list[Bump] = Field(default_factory=list)
    trenches: list[Trench] = Field(default_factory=list, description="ruts, ditches, ridges")
    roughness: float = Field(0.0, ge=0, description="std of the grass / stubble height texture in depth, m (0 = off)")
    roughness_scale: float = Field(0.004, gt=0, description="blade / clump size of that texture, m")
    texture: Literal["grass", "dirt", "gravel", "mixed"] = "mixed"
    texel: float = Field(0.002, gt=0, description="texture resolution, m per texel")
    patch_size: float = Field(0.6, gt=0, description="typical size of grass/dirt/gravel patches, m")
    seed: int = 0


class Pipeline(_Model):
    """An over-ground pipe on support posts along a polyline route."""

    route: list[tuple[float, float]] = Field(min_length=2, description="(north, east) vertices, m")
    diameter: float = Field(0.012, gt=0, description="outer diameter, m")
    height: float | list[float] = Field(0.05, description="centre-line height above local ground per vertex, m")
    post_spacing: float = Field(0.25, gt=0, description="distance between support posts, m")
    post_diameter: float | None = Field(None, description="support post diameter, m (default 0.5 diameter)")
    colour: RGB = (196, 196, 188)

    @field_validator("height")
    @classmethod
    def _positive(cls, v: float | list[float]) -> float | list[float]:
        vals = v if isinstance(v, list) else [v]
        if any(h <= 0 for h in vals):
            raise ValueError("pipeline height must be > 0")
        return v

    def heights(self) -> list[float]:
        """Centre-line height above the local ground at every route vertex, metres."""
        if isinstance(self.height, list):
            if len(self.height) != len(self.route):
                raise SceneError(f"pipeline has {len(self.route)} route vertices but {len(self.height)} heights")
            return list(self.height)
        return [float(self.height)] * len(self.route)


class SceneObject(_Model):
    """A placed object: class, pose on the ground and size scale.

    ``params`` holds the shape variation (lengths, boom angle, roof type...) that
    :func:`onboard.sim.objects.make_object` draws; missing entries take the kind's defaults,
    so ``SceneObject(kind="car", x=1, y=0)`` is a valid average car. ``points`` is the
    (forward, right) polyline of a hose in the object's frame, metres before scaling.
    """

    kind: Literal["excavator", "truck", "car", "person", "building", "tree", "wall", "hose"]
    x: float
    y: float
    yaw_deg: float = Field(0.0, description="heading of the object's forward axis, degrees from north, clockwise")
    scale: float = Field(1.0, gt=0, description="size factor (0.02 = rig scale 1:50)")
    colour: RGB | None = Field(None, description="main colour RGB 0-255 (default: the kind's)")
    params: dict[str, Any] = Field(default_factory=dict)
    points: list[tuple[float, float]] | None = None
    id: int | None = Field(None, description="label id (default: index in Scene.objects)")

    @property
    def third_party(self) -> bool:
        return self.kind in THIRD_PARTY_KINDS


class Lighting(_Model):
    """Sun and sky: Lambertian shading ``albedo * (ambient + diffuse * max(0, n . sun))``."""

    sun_azimuth_deg: float = Field(135.0, description="direction towards the sun, degrees from north clockwise")
    sun_elevation_deg: float = Field(55.0, gt=0, le=90)
    ambient: float = Field(0.4, ge=0)
    diffuse: float = Field(0.75, ge=0)
    shadows: bool = True
    exposure: float = Field(1.0, gt=0)
    exposure_jitter: float = Field(0.03, ge=0, description="frame-to-frame brightness variation (fraction)")
    sky: RGB = (170, 200, 235)
    rgb_noise: float = Field(2.0, ge=0, description="RGB sensor noise, grey levels (std)")


class Scene(_Model):
    """Everything the renderer needs about the world (not the sensor nor the flight)."""

    name: str = "scene"
    ground: Ground = Field(default_factory=Ground)
    pipelines: list[Pipeline] = Field(default_factory=list)
    objects: list[SceneObject] = Field(default_factory=list)
    lighting: Lighting = Field(default_factory=Lighting)
    bounds: tuple[float, float, float, float] | None = Field(
        None, description="(north_min, north_max, east_min, east_max) of the textured area, m (default: auto)"
    )

    def object_id(self, index: int) -> int:
        """Label id of ``objects[index]``."""
        oid = self.objects[index].id
        return index if oid is None else oid


def load_scene(path: str | Path) -> Scene:
    """Read a scene from ``.json`` or ``.yaml``/``.yml``; raises :class:`SceneError` naming the file."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise SceneError(f"{path}: cannot read scene file ({exc.strerror or exc})") from exc
    try:
        if path.suffix.lower() in (".yaml", ".yml"):
            try:
                import yaml  # optional: PyYAML is not an onboard dependency
            except ImportError as exc:
                raise SceneError(f"{path}: YAML scenes need PyYAML (pip install pyyaml) or use JSON") from exc
            data = yaml.safe_load(text)
        else:
            data = json.loads(text)
        return Scene.model_validate(data)
    except SceneError:
        raise
    except (ValueError, ValidationError) as exc:
        first = str(exc).splitlines()
        raise SceneError(f"{path}: invalid scene ({' '.join(first[:3])})") from exc


def save_scene(scene: Scene, path: str | Path) -> None:
    """Write a scene as JSON (or YAML when the suffix says so and PyYAML is there)."""
    path = Path(path)
    data = scene.model_dump(mode="json")
    if path.suffix.lower() in (".yaml", ".yml"):
        import yaml

        path.write_text(yaml.safe_dump(data, sort_keys=False))
    else:
        path.write_text(json.dumps(data, indent=1) + "\n")
