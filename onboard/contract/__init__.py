"""The one contract between aircraft, ground station, REST API and dashboard.

Pydantic models of everything that crosses a boundary: per-frame metadata (telemetry, navigator
state, pose, link info, the onboard pipeline detection), camera calibration and mission,
commands and their acks. Both programs import it; it needs pydantic only (plus
:mod:`onboard.mission`). The REST API's output models live in :mod:`gcs.api.schemas`; the
dashboard's JSDoc types are generated from both (``python -m gcs.api.typegen``).
"""

from onboard.contract.base import WireModel, validate_lenient
from onboard.contract.camera import CameraCalibration, DepthIntrinsicsModel, ExtrinsicsModel, IntrinsicsModel, Mission
from onboard.contract.commands import (
    AckResult,
    CommandAckEvent,
    CommandMessage,
    CommandName,
    SetOffsetParams,
    SetStreamParams,
)
from onboard.contract.frame import Detection, FrameMetadata, Home, LinkInfo, NavigatorState, Segment, Telemetry

__all__ = [
    "AckResult",
    "CameraCalibration",
    "CommandAckEvent",
    "CommandMessage",
    "CommandName",
    "DepthIntrinsicsModel",
    "Detection",
    "ExtrinsicsModel",
    "FrameMetadata",
    "Home",
    "IntrinsicsModel",
    "LinkInfo",
    "Mission",
    "NavigatorState",
    "Segment",
    "SetOffsetParams",
    "SetStreamParams",
    "Telemetry",
    "WireModel",
    "validate_lenient",
]
