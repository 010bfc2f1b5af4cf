"""Camera calibration and mission as they travel (CALIB / MISSION, docs/protocol.md §6).

``camera.json`` is :meth:`onboard.camera.CameraModel.to_dict`; the mission is
:class:`onboard.mission.Mission` itself (already a pydantic model; re-exported here).
"""

from __future__ import annotations

from typing import Annotated

from pydantic import Field

from onboard.contract.base import Vec3, WireModel
from onboard.mission import Mission

__all__ = ["CameraCalibration", "DepthIntrinsicsModel", "ExtrinsicsModel", "IntrinsicsModel", "Mission"]


class IntrinsicsModel(WireModel):
    """Pinhole intrinsics, pixels."""

    width: int = Field(gt=0)
    height: int = Field(gt=0)
    fx: float = Field(gt=0)
    fy: float = Field(gt=0)
    cx: float
    cy: float


class DepthIntrinsicsModel(IntrinsicsModel):
    """Depth intrinsics plus raw units per metre and the valid range, metres."""

    depth_scale: float = Field(1000.0, gt=0)
    min_depth: float = Field(0.0, ge=0)
    max_depth: float = 1e9


class ExtrinsicsModel(WireModel):
    """Rigid transform ``p_to = R @ p_from + t``, metres."""

    R: Annotated[list[Vec3], Field(min_length=3, max_length=3)]
    t: Vec3


class CameraCalibration(WireModel):
    """``camera.json`` (docs/rgbd-dataset.md): depth and RGB intrinsics and the two extrinsics."""

    depth: DepthIntrinsicsModel
    rgb: IntrinsicsModel | None = None
    depth_to_rgb: ExtrinsicsModel | None = None
    camera_to_body: ExtrinsicsModel | None = None
