"""Synthetic RGB-D frames for the ground station's tests: flat ground, a pipe, box intruders.

Analytic depth (no simulator needed): the depth camera looks straight down from ``altitude``
over a world whose x axis is north, y east, z down (local NED, ground at z = 0). The pipe runs
north along y = 0 at ``pipe_height`` (1:50 rig sizes by default); boxes stand on the ground.
Frames are :class:`gcs.ingest.types.ReceivedFrame` objects, as the UDP receiver delivers them.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from gcs.ingest.types import ReceivedFrame
from onboard.camera import CameraModel, DepthIntrinsics, Extrinsics, Intrinsics
from onboard.geometry import Pose
from onboard.mission import Mission
from onboard.perception.types import PipelineDetection, PipeSegment

#: camera looking down, image top towards north: camera x = east, y = south, z = down
R_DOWN = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])


def small_camera(width: int = 320, height: int = 240) -> CameraModel:
    s = width / 640.0
    return CameraModel(
        depth=DepthIntrinsics(width, height, 570.3 * s, 570.3 * s, (width - 1) / 2, (height - 1) / 2, 1000.0, 0.5, 4.0),
        rgb=Intrinsics(width, height, 525.0 * s, 525.0 * s, (width - 1) / 2, (height - 1) / 2),
        depth_to_rgb=Extrinsics(np.eye(3), [0.0, 0.0, 0.0]),
    )


@dataclass
class Box:
    """A box intruder: centre north/east (m), length (north), width (east), height (m)."""

    north: float
    east: float
    length: float
    width: float
    height: float
    colour: tuple[int, int, int] = (30, 70, 200)


@dataclass
class SyntheticWorld:
    camera: CameraModel = field(default_factory=small_camera)
    mission: Mission = field(default_factory=Mission)
    altitude: float = 1.0
    pipe_height: float = 0.05
    boxes: list[Box] = field(default_factory=list)
    noise: float = 1.425e-3
    seed: int = 0

    def __post_init__(self) -> None:
        self.rng = np.random.default_rng(self.seed)

    def pose(self, north: float, east: float = 0.0) -> Pose:
        """Depth camera pose in the world for the vehicle above (north, east)."""
        return Pose.from_matrix(R_DOWN, np.array([north, east, -self.altitude]))

    def render(self, north: float, east: float = 0.0) -> tuple[np.ndarray, np.ndarray, PipelineDetection, Pose]:
        cam = self.camera
        pose = self.pose(north, east)
        rays = cam.pixel_rays.reshape(-1, 3).astype(np.float64)
        dirs = rays @ pose.R.T  # world directions (z component = 1 for a level camera)
        o = pose.t
        t_ground = (0.0 - o[2]) / dirs[:, 2]
        t = t_ground.copy()
        hit_n = o[0] + t_ground * dirs[:, 0]
        hit_e = o[1] + t_ground * dirs[:, 1]
        colour = np.zeros((rays.shape[0], 3), np.uint8)
        colour[:] = (60, 120, 80)
        colour[((np.floor(hit_n * 20) + np.floor(hit_e * 20)) % 2) == 0] = (70, 110, 90)
        # pipe: a horizontal cylinder along north at east = 0, centre height h, radius r
        r = self.mission.pipe_radius
        zc = -self.pipe_height
        a = dirs[:, 1] ** 2 + dirs[:, 2] ** 2
        b = 2 * ((o[1]) * dirs[:, 1] + (o[2] - zc) * dirs[:, 2])
        c = o[1] ** 2 + (o[2] - zc) ** 2 - r * r
        disc = b * b - 4 * a * c
        hit = disc >= 0
        tp = np.where(hit, (-b - np.sqrt(np.maximum(disc, 0))) / (2 * a), np.inf)
        closer = hit & (tp > 0) & (tp < t)
        t[closer] = tp[closer]
        colour[closer] = (190, 190, 190)
        for bx in self.boxes:
            # top face only (seen from above; sides are nearly parallel to the rays)
            ttop = (-bx.height - o[2]) / dirs[:, 2]
            pn = o[0] + ttop * dirs[:, 0]
            pe = o[1] + ttop * dirs[:, 1]
            inside = (np.abs(pn - bx.north) <= bx.length / 2) & (np.abs(pe - bx.east) <= bx.width / 2) & (ttop < t)
            t[inside] = ttop[inside]
            colour[inside] = bx.colour
        z = (t * rays[:, 2]).reshape(cam.depth.height, cam.depth.width)
        z = z + self.noise * z * z * self.rng.standard_normal(z.shape)
        depth = cam.metres_to_depth(z)
        rgb = colour.reshape(cam.depth.height, cam.depth.width, 3)
        # the aircraft's pipeline detection: plane + the visible centre line
        inv = pose.inverse()
        n_world = np.array([0.0, 0.0, -1.0])  # up
        n_cam = pose.R.T @ n_world
        d = -(n_cam @ inv.apply(np.zeros((1, 3)))[0])
        plane = np.array([*n_cam, d])
        half = 0.5 * cam.depth.height / cam.depth.fy * (self.altitude - self.pipe_height)
        ends = np.array([[north - half * 0.98, 0.0, zc], [north + half * 0.98, 0.0, zc]])
        seg = PipeSegment(inv.apply(ends), self.pipe_height, 0.95)
        visible = abs(east) < 0.5 * cam.depth.width / cam.depth.fx * self.altitude
        det = PipelineDetection(frame=0, pipeline=visible, plane=plane, segments=[seg] if visible else [])
        return depth, np.ascontiguousarray(rgb), det, pose

    def frame(self, vehicle: str, index: int, north: float, east: float = 0.0, t0: float | None = None,
              dt: float = 1 / 15, flight: str | None = None, send_camera: bool = True) -> ReceivedFrame:
        depth, rgb, det, pose = self.render(north, east)
        det.frame = index
        now = time.time()
        t_sensor = (t0 if t0 is not None else now) + index * dt if t0 is not None else now
        meta = {"index": index, "pose": pose.to_list(), "telemetry": {"mode": "GUIDED", "battery": 0.9}}
        if flight is not None:
            meta["flight"] = flight
        return ReceivedFrame(vehicle_id=vehicle, frame=index, t_sensor=t_sensor, t_sent=t_sensor, t_received=now,
                             metadata=meta, detection=det, depth=depth, rgb=rgb,
                             camera=self.camera if send_camera else None, mission=self.mission, complete=True)
