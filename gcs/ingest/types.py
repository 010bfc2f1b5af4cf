"""What the ingest hands to its consumer: one :class:`ReceivedFrame` per aircraft frame.

This is the stable interface the ground station server builds on (see ``gcs/ingest/__init__``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from onboard.camera import CameraModel
from onboard.mission import Mission
from onboard.perception.types import PipelineDetection

__all__ = ["ReceivedFrame"]


@dataclass
class ReceivedFrame:
    """One frame of one vehicle, as decoded on the ground.

    Times are Unix seconds: ``t_sensor`` (capture) and ``t_sent`` (first metadata datagram
    sent) on the aircraft's clock, ``t_received`` (the datagram that finished the frame) and
    ``t_decoded`` on the ground's. ``t_sent`` is NaN when every metadata copy was lost.

    ``metadata`` is the aircraft's per-frame object: ``index`` (source frame index),
    ``stamp`` (source timestamp), ``telemetry`` (MAVLink: position, attitude, mode, armed,
    battery, link...), ``navigator`` (navigator state), ``pose`` (``[tx, ty, tz, qx, qy, qz, qw]``
    depth camera in the world frame, when known), ``link`` (JPEG quality, send kbps), plus
    ``truncated: true`` when the aircraft had to shed parts to fit one datagram; ``{}`` when
    lost. ``detection`` is the onboard pipeline detection (plane, segments) or None.

    ``depth`` is the raw ``(H, W)`` uint16 image, bit-exact as captured
    (``camera.depth.depth_scale`` units per metre); ``rgb`` is ``(H, W, 3)`` BGR uint8 (JPEG).
    Either is None when not sent or not received. ``camera``/``mission`` are the latest
    calibration and mission received from this vehicle (None until the first arrives).

    ``complete`` is True when the aircraft sent images for this frame and all of them
    arrived and decoded. Frames without images (sent as metadata only because of the
    bandwidth cap or frame rate, or whose images were lost) are delivered too, with
    ``complete=False``; ``images_sent`` tells the two cases apart.
    """

    vehicle_id: str
    frame: int
    t_sensor: float
    t_sent: float
    t_received: float
    metadata: dict[str, Any]
    detection: PipelineDetection | None
    depth: np.ndarray | None
    rgb: np.ndarray | None
    camera: CameraModel | None
    mission: Mission | None
    complete: bool
    images_sent: bool = False
    has_metadata: bool = True
    t_decoded: float = math.nan
    fec_recovered: int = 0
    depth_codec: str | None = None
    errors: list[str] = field(default_factory=list)
    #: the colour image's JPEG bytes as received (evidence clips keep these, not the decoded array)
    rgb_jpeg: bytes | None = None

    @property
    def latency_ms(self) -> float:
        """Capture -> decoded on the ground, ms (assumes synchronised clocks, e.g. GPS/NTP)."""
        return (self.t_decoded - self.t_sensor) * 1000.0

    @property
    def telemetry(self) -> dict[str, Any]:
        t = self.metadata.get("telemetry")
        return t if isinstance(t, dict) else {}

    @property
    def navigator(self) -> dict[str, Any]:
        n = self.metadata.get("navigator")
        return n if isinstance(n, dict) else {}
