"""Scene description of the second renderer and the flights it records.

A :class:`Scene` is a ground height field, zero or more pipelines (a mitred tube along a
polyline at a fixed height above the ground, optional posts), and objects (vehicles, people,
baits). Everything lives in the NED world, metres, at test-rig scale (1:50: the thesis rig's
1.2 cm pipe whose centre line stands 5 cm above the ground, 15 cm right-of-way each side).

:func:`flight_scene` builds one of the named flights (:data:`FLIGHTS`) for a seed; the seed
draws the ground's bumps, the object placements and the trajectory jitter, so two seeds give
two different flights of the same kind.

Geometry ids (``labels`` and the id buffers): 0 ground, :data:`PIPE_ID` + k pipeline k,
:data:`SUPPORT_ID` + k its posts, objects 1..99.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import open3d as o3d

from tests.render2 import mesh

__all__ = ["FLIGHTS", "PIPE_ID", "RIG_SCALE", "SUPPORT_ID", "Flight", "Ground", "Pipeline", "Scene", "SceneObject",
           "flight_scene"]

RIG_SCALE = 0.02  # the thesis test rig is 1:50
PIPE_ID = 100
SUPPORT_ID = 200
SPEED = 0.3  # m/s along the route (timestamps)
THIRD_PARTY = ("excavator", "truck", "car", "person")


@dataclass
class Ground:
    """Ground elevation (metres, up positive) ``e(x, y)`` over the NED world:

    - ``slope``: (de/dx, de/dy), a plane;
    - ``bumps``: rows ``(x, y, amplitude, sigma)`` of Gaussian mounds (negative amplitude = dips);
    - ``ruts``: rows ``(x0, y0, heading_rad, depth, width)``: a pair of vehicle-track grooves
      (cos^2 cross-section) 1.8 m apart at full scale;
    - ``ditches``: same rows, one wider V-ish trench;
    - ``roughness``: standard deviation of i.i.d. vertex heights (stubble / gravel), metres.
    """

    slope: tuple[float, float] = (0.0, 0.0)
    bumps: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))
    ruts: np.ndarray = field(default_factory=lambda: np.zeros((0, 5)))
    ditches: np.ndarray = field(default_factory=lambda: np.zeros((0, 5)))
    roughness: float = 0.0

    def elevation(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Smooth elevation (without ``roughness``), metres, same shape as ``x``."""
        x, y = np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)
        e = self.slope[0] * x + self.slope[1] * y
        for bx, by, amp, sig in self.bumps:
            e = e + amp * np.exp(-((x - bx) ** 2 + (y - by) ** 2) / (2 * sig * sig))
        for rows, offsets in ((self.ruts, (-0.9 * RIG_SCALE, 0.9 * RIG_SCALE)), (self.ditches, (0.0,))):
            for x0, y0, hd, depth, width in rows:
                lateral = -(x - x0) * math.sin(hd) + (y - y0) * math.cos(hd)
                for off in offsets:
                    d = np.abs(lateral - off)
                    e = e - depth * np.where(d < width / 2, np.cos(math.pi * d / width) ** 2, 0.0)
        return e


@dataclass
class Pipeline:
    """Pipe of ``diameter`` whose centre line runs ``height`` above the ground at each route
    vertex and straight between them; posts every ``support_spacing`` metres (0 = none)."""

    route: np.ndarray  # (N, 2) north, east
    diameter: float = 0.012
    height: float = 0.05
    support_spacing: float = 0.0
    colour: tuple[float, float, float] = (0.55, 0.56, 0.52)

    def centre_line(self, ground: Ground) -> np.ndarray:
        """(N, 3) NED vertices of the centre line."""
        r = np.asarray(self.route, dtype=np.float64)
        return np.column_stack([r, -(ground.elevation(r[:, 0], r[:, 1]) + self.height)])


@dataclass
class SceneObject:
    """An object on the ground: ``mesh`` already in the world; ``kind`` is its label class."""

    id: int
    kind: str
    mesh: mesh.Mesh
    colour: tuple[float, float, float]

    _alone: o3d.t.geometry.RaycastingScene | None = None

    @property
    def third_party(self) -> bool:
        return self.kind in THIRD_PARTY

    def raycaster(self) -> o3d.t.geometry.RaycastingScene:
        """A scene holding only this object (its unoccluded silhouette, for ``visible``)."""
        if self._alone is None:
            rc = o3d.t.geometry.RaycastingScene()
            rc.add_triangles(o3d.core.Tensor(self.mesh.vertices.astype(np.float32)),
                             o3d.core.Tensor(self.mesh.triangles.astype(np.uint32)))
            self._alone = rc
        return self._alone


@dataclass
class Scene:
    ground: Ground
    ground_mesh: mesh.Mesh
    pipelines: list[Pipeline]
    objects: list[SceneObject]
    ground_colour: tuple[float, float, float] = (0.36, 0.42, 0.22)
    _raycaster: o3d.t.geometry.RaycastingScene | None = None
    _ids: np.ndarray | None = None

    def meshes(self) -> list[tuple[int, mesh.Mesh]]:
        """(label id, mesh) of everything in the scene."""
        out = [(0, self.ground_mesh)]
        for k, p in enumerate(self.pipelines):
            line = p.centre_line(self.ground)
            out.append((PIPE_ID + k, mesh.tube(line, p.diameter / 2, 24)))
            posts = _posts(p, line, self.ground)
            if posts is not None:
                out.append((SUPPORT_ID + k, posts))
        out += [(o.id, o.mesh) for o in self.objects]
        return out

    def raycaster(self) -> tuple[o3d.t.geometry.RaycastingScene, np.ndarray]:
        """The Open3D scene and the array mapping Open3D geometry ids to label ids."""
        if self._raycaster is None:
            rc = o3d.t.geometry.RaycastingScene()
            ids = []
            for label, m in self.meshes():
                gid = rc.add_triangles(o3d.core.Tensor(m.vertices.astype(np.float32)),
                                       o3d.core.Tensor(m.triangles.astype(np.uint32)))
                assert gid == len(ids)
                ids.append(label)
            self._raycaster, self._ids = rc, np.asarray(ids + [-1], dtype=np.int64)
        return self._raycaster, self._ids  # type: ignore[return-value]

    def colour_of(self) -> np.ndarray:
        """(max id + 1, 3) albedo per label id (RGB, 0..1)."""
        table = np.tile(np.array(self.ground_colour), (SUPPORT_ID + 100, 1))
        for k, p in enumerate(self.pipelines):
            table[PIPE_ID + k] = p.colour
            table[SUPPORT_ID + k] = (0.35, 0.33, 0.30)
        for o in self.objects:
            table[o.id] = o.colour
        return table


def _posts(p: Pipeline, line: np.ndarray, ground: Ground) -> mesh.Mesh | None:
    if p.support_spacing <= 0:
        return None
    legs = np.diff(line, axis=0)
    lengths = np.linalg.norm(legs[:, :2], axis=1)
    total = float(lengths.sum())
    cum = np.concatenate([[0.0], np.cumsum(lengths)])
    posts = []
    for s in np.arange(p.support_spacing / 2, total, p.support_spacing):
        i = min(int(np.searchsorted(cum, s, side="right")) - 1, len(legs) - 1)
        top = line[i] + legs[i] * (s - cum[i]) / lengths[i]
        bottom = -float(ground.elevation(top[0], top[1])) + 0.005  # sunk 5 mm into the ground
        posts.append(mesh.cylinder(top + [0, 0, p.diameter / 2], (top[0], top[1], bottom), p.diameter / 3, 10))
    return mesh.merge(posts)


# ----------------------------------------------------------------------------------------- flights
@dataclass
class Flight:
    """A recorded flight: the scene and the camera poses (body in the NED world) per frame."""

    name: str
    scene: Scene
    positions: np.ndarray  # (N, 3) body position, NED metres
    rpy: np.ndarray  # (N, 3) roll, pitch, yaw, radians
    fps: float = 10.0
    notes: dict = field(default_factory=dict)


#: Flight kinds: route (north, east vertices, metres), pipe present, intruders, ground, altitude (m).
FLIGHTS: dict[str, dict] = {
    "straight": {"route": [(-0.5, 0.0), (3.0, 0.0)], "pipe": True, "intruders": False, "baits": False,
                 "slope": (0.0, 0.0), "bumps": 0.0, "alt": 1.0, "supports": 0.0},
    "bend": {"route": [(-0.5, 0.0), (1.0, 0.0), (1.9, 0.52), (3.2, 0.52)], "pipe": True, "intruders": False,
             "baits": False, "slope": (0.01, 0.0), "bumps": 0.006, "alt": 1.05, "supports": 0.3},
    "sharp": {"route": [(-0.5, 0.0), (1.2, 0.0), (1.45, 0.433), (1.45, 1.9)], "pipe": True, "intruders": False,
              "baits": True, "slope": (0.02, 0.01), "bumps": 0.008, "alt": 1.0, "supports": 0.3},  # 60 + 30 deg
    "bumpy": {"route": [(-0.5, 0.05), (1.3, -0.05), (2.2, -0.57), (3.3, -0.62)], "pipe": True, "intruders": False,
              "baits": True, "slope": (0.04, -0.06), "bumps": 0.014, "alt": 1.15, "supports": 0.35},
    "intruders": {"route": [(-0.5, 0.0), (1.4, 0.0), (2.2, 0.35), (3.4, 0.35)], "pipe": True, "intruders": True,
                  "baits": True, "slope": (-0.02, 0.03), "bumps": 0.01, "alt": 1.1, "supports": 0.3},
    "nopipe": {"route": [(-0.5, 0.0), (1.4, 0.0), (2.3, -0.4), (3.3, -0.4)], "pipe": False, "intruders": True,
               "baits": True, "slope": (0.03, 0.02), "bumps": 0.012, "alt": 0.95, "supports": 0.0},
}


def _route_point(route: np.ndarray, s: float) -> tuple[np.ndarray, float]:
    """Point at arc length ``s`` along a 2D polyline and the heading (radians) of its leg."""
    legs = np.diff(route, axis=0)
    lengths = np.linalg.norm(legs, axis=1)
    cum = np.concatenate([[0.0], np.cumsum(lengths)])
    i = int(np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(legs) - 1))
    return route[i] + legs[i] * (s - cum[i]) / lengths[i], math.atan2(legs[i][1], legs[i][0])


def _offset(route: np.ndarray, s: float, lateral: float) -> tuple[float, float, float]:
    """(north, east, heading) of the point at arc length ``s``, ``lateral`` metres to the right."""
    p, hd = _route_point(route, s)
    return p[0] - lateral * math.sin(hd), p[1] + lateral * math.cos(hd), hd


def _ground(spec: dict, route: np.ndarray, rng: np.random.Generator) -> Ground:
    lo, hi = route.min(axis=0) - 1.5, route.max(axis=0) + 1.5
    n = int(rng.integers(25, 40)) if spec["bumps"] > 0 else 0
    bumps = np.column_stack([rng.uniform(lo[0], hi[0], n), rng.uniform(lo[1], hi[1], n),
                             spec["bumps"] * rng.uniform(-1.0, 1.0, n), rng.uniform(0.08, 0.25, n)])
    ruts = np.zeros((0, 5))
    ditches = np.zeros((0, 5))
    if spec["baits"]:
        x, y, hd = _offset(route, 1.0, -0.28)
        ruts = np.array([[x, y, hd + rng.uniform(-0.3, 0.3), 0.006, 0.024]])
        x, y, hd = _offset(route, 2.4, 0.30)
        ditches = np.array([[x, y, hd, 0.015, 0.05]])
    return Ground(tuple(spec["slope"]), bumps, ruts, ditches, roughness=0.0008 if spec["bumps"] > 0 else 0.0003)


def _ground_mesh(ground: Ground, route: np.ndarray, rng: np.random.Generator, step: float = 0.008) -> mesh.Mesh:
    """Height field over the route +- 1.45 m (the widest profile sees +- 1.2 m at 1.2 m), 8 mm
    cells: a bump's linear-interpolation error is < 0.1 mm, the cell ~4 px at 1 m."""
    lo, hi = route.min(axis=0) - 1.45, route.max(axis=0) + 1.45
    noise_seed = int(rng.integers(1 << 31))

    def elev(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        rough = np.random.default_rng(noise_seed).normal(0.0, ground.roughness, x.shape)
        return ground.elevation(x, y) + rough

    return mesh.heightfield(elev, (float(lo[0]), float(hi[0])), (float(lo[1]), float(hi[1])), step)


def _place(body: mesh.Mesh, route: np.ndarray, ground: Ground, s: float, lateral: float, yaw_rel: float) -> mesh.Mesh:
    """``body`` (object frame) standing on the ground at arc length ``s``, ``lateral`` m right."""
    x, y, hd = _offset(route, s, lateral)
    return body.placed(x, y, -float(ground.elevation(x, y)) + 0.002, hd + yaw_rel)  # sunk 2 mm: rests on bumps


_VEHICLE_COLOURS = [(0.85, 0.65, 0.10), (0.80, 0.12, 0.10), (0.15, 0.25, 0.60), (0.85, 0.85, 0.82),
                    (0.10, 0.10, 0.12), (0.45, 0.47, 0.50)]


def _intruders(route: np.ndarray, ground: Ground, rng: np.random.Generator, start_id: int) -> list[SceneObject]:
    """Vehicles and people: about half inside the right-of-way (0.15 m), half 0.2-0.4 m off it."""
    s, out = RIG_SCALE, []
    plan = [("excavator", 0.55, 0.07, 1.3), ("car", 0.9, -0.30, 0.1), ("person", 1.25, 0.09, 0.0),
            ("truck", 1.75, -0.11, 0.05), ("person", 2.05, -0.33, 0.0), ("car", 2.5, 0.26, -0.2),
            ("excavator", 2.95, -0.35, 2.8), ("person", 3.1, 0.05, 0.0)]
    for i, (kind, along, lateral, yaw) in enumerate(plan):
        along += rng.uniform(-0.05, 0.05)
        lateral += rng.uniform(-0.02, 0.02)
        yaw += rng.uniform(-0.3, 0.3)
        if kind == "excavator":
            m = mesh.excavator(swing_deg=rng.uniform(-40, 40), boom_reach=rng.uniform(0.7, 1.0))
            colour = (0.88, 0.68, 0.08)
        elif kind == "truck":
            m, colour = mesh.truck(), _VEHICLE_COLOURS[int(rng.integers(len(_VEHICLE_COLOURS)))]
        elif kind == "car":
            m, colour = mesh.car(), _VEHICLE_COLOURS[int(rng.integers(len(_VEHICLE_COLOURS)))]
        else:
            m, colour = mesh.person(arms_out=rng.uniform(0, 1)), tuple(rng.uniform(0.1, 0.8, 3))
        out.append(SceneObject(start_id + i, kind, _place(m.scaled(s), route, ground, along, lateral, yaw),
                               colour))
    return out


def _baits(route: np.ndarray, ground: Ground, rng: np.random.Generator, start_id: int) -> list[SceneObject]:
    """Things that look like a pipe to a careless detector: a garden hose lying in the ROW, a
    pipe of the same diameter lying *on* the ground, a curb (long low box)."""
    out = []
    # hose: a wavy tube of 8 mm lying on the ground, about parallel to the route
    t = np.linspace(0.0, 0.9, 60)
    x0, y0, hd = _offset(route, rng.uniform(0.3, 0.7), 0.09)
    wave = 0.02 * np.sin(t * 2 * math.pi / rng.uniform(0.3, 0.6))
    xy = np.column_stack([x0 + t * math.cos(hd) - wave * math.sin(hd), y0 + t * math.sin(hd) + wave * math.cos(hd)])
    path = np.column_stack([xy, -(ground.elevation(xy[:, 0], xy[:, 1]) + 0.0038)])
    out.append(SceneObject(start_id, "hose", mesh.tube(path, 0.004, 12), (0.12, 0.45, 0.15)))
    # a pipe of the pipeline's diameter lying on the ground, across the route at an angle
    x1, y1, hd1 = _offset(route, rng.uniform(1.5, 2.0), -0.1)
    a = hd1 + rng.uniform(0.3, 0.8)
    ends = np.array([[x1 - 0.35 * math.cos(a), y1 - 0.35 * math.sin(a)], [x1 + 0.35 * math.cos(a), y1 + 0.35 * math.sin(a)]])
    line = np.linspace(ends[0], ends[1], 12)
    path = np.column_stack([line, -(ground.elevation(line[:, 0], line[:, 1]) + 0.0058)])
    out.append(SceneObject(start_id + 1, "pipe", mesh.tube(path, 0.006, 16), (0.50, 0.50, 0.48)))
    # a curb: 2.5 cm wide, 1.2 cm high, 0.8 m long, beside the route
    x2, y2, hd2 = _offset(route, rng.uniform(2.4, 2.8), -0.22)
    curb = mesh.box((-0.4, -0.0125, 0.0), (0.4, 0.0125, 0.012))
    out.append(SceneObject(start_id + 2, "curb", curb.placed(x2, y2, -float(ground.elevation(x2, y2)) + 0.003, hd2),
                           (0.62, 0.62, 0.60)))
    return out


def _trajectory(route: np.ndarray, ground: Ground, alt: float, frames: int, rng: np.random.Generator,
                ) -> tuple[np.ndarray, np.ndarray]:
    """Body poses flying along ``route`` at ``alt`` metres above the ground: a slow lateral
    drift of a few cm, yaw along the route +- a few degrees, roll/pitch jitter of a few deg."""
    total = float(np.sum(np.linalg.norm(np.diff(route, axis=0), axis=1)))
    s = np.linspace(0.35, total - 0.35, frames)
    phase = rng.uniform(0, 2 * math.pi, 4)
    pos, rpy = [], []
    for k, sk in enumerate(s):
        lateral = 0.05 * math.sin(0.9 * sk + phase[0]) + rng.normal(0, 0.005)
        x, y, hd = _offset(route, sk, lateral)
        z = -(float(ground.elevation(x, y)) + alt + 0.04 * math.sin(1.3 * sk + phase[1]))
        roll = math.radians(3.0 * math.sin(2.1 * sk + phase[2]) + rng.normal(0, 0.7))
        pitch = math.radians(3.0 * math.sin(1.7 * sk + phase[3]) + rng.normal(0, 0.7))
        yaw = hd + math.radians(rng.normal(0, 3.0))
        pos.append((x, y, z))
        rpy.append((roll, pitch, yaw))
        del k
    return np.asarray(pos), np.asarray(rpy)


def flight_scene(kind: str, seed: int, frames: int) -> Flight:
    """The flight ``kind`` (a key of :data:`FLIGHTS`) drawn with ``seed``, ``frames`` frames."""
    if kind not in FLIGHTS:
        raise ValueError(f"unknown flight {kind!r} (one of {', '.join(FLIGHTS)})")
    spec = FLIGHTS[kind]
    rng = np.random.default_rng(seed)
    route = np.asarray(spec["route"], dtype=np.float64)
    route = route + rng.normal(0.0, 0.01, route.shape)
    ground = _ground(spec, route, rng)
    pipes = [Pipeline(route, height=0.05 + rng.uniform(-0.004, 0.004), support_spacing=spec["supports"],
                      colour=tuple(rng.uniform(0.35, 0.75) * np.array([1.0, 1.0, 0.95])))] if spec["pipe"] else []
    objects: list[SceneObject] = []
    if spec["intruders"]:
        objects += _intruders(route, ground, rng, 1)
    if spec["baits"]:
        objects += _baits(route, ground, rng, 20)
    scene = Scene(ground, _ground_mesh(ground, route, rng), pipes, objects,
                  ground_colour=tuple(np.array([0.36, 0.40, 0.22]) * rng.uniform(0.8, 1.2)))
    pos, rpy = _trajectory(route, ground, spec["alt"], frames, rng)
    step = float(np.linalg.norm(np.diff(pos[:, :2], axis=0), axis=1).mean()) if frames > 1 else 0.1
    fps = SPEED / max(step, 1e-3)  # frames are spread over the route: stamp them at rig walking speed
    return Flight(kind, scene, pos, rpy, fps=fps, notes={"kind": kind, "seed": seed, "route": route.round(5).tolist()})
