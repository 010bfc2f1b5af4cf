"""Helpers for the navigation tests: the rig camera, vehicle states and perfect detections."""

from __future__ import annotations

import math

import numpy as np

from onboard.camera import CameraModel, DepthIntrinsics, Intrinsics
from onboard.navigation.closed_loop import camera_pose
from onboard.navigation.navigator import VehicleState
from onboard.navigation.truth import truth_detection
from onboard.perception.types import PipelineDetection


def rig_camera() -> CameraModel:
    """The rig's Xtion at half resolution (320x240), looking down, image top forward."""
    d = DepthIntrinsics(640, 480, 570.3, 570.3, 319.5, 239.5, 1000.0, 0.5, 4.0).scaled(0.5)
    depth = DepthIntrinsics(d.width, d.height, d.fx, d.fy, d.cx, d.cy, 1000.0, 0.5, 4.0)
    return CameraModel(depth=depth, rgb=Intrinsics(640, 480, 525.0, 525.0, 319.5, 239.5))


def vehicle(n: float, e: float, yaw_deg: float = 0.0, alt: float = 1.0, t: float = 0.0,
            v: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> VehicleState:
    return VehicleState(t=t, yaw=math.radians(yaw_deg), position=np.array([n, e, -alt]), velocity=np.array(v))


def seen(route: np.ndarray, camera: CameraModel, vs: VehicleState, frame: int = 0) -> PipelineDetection:
    """What a perfect detector reports of ``route`` (5 cm high pipe) from vehicle state ``vs``."""
    assert vs.position is not None
    return truth_detection(route, 0.05, camera, camera_pose(vs.position, vs.roll, vs.pitch, vs.yaw, camera), frame)
