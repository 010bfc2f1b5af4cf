"""Per-frame metadata of the link (docs/protocol.md §4): what the aircraft sends with every frame.

The aircraft builds these (:mod:`onboard.agent`, :mod:`onboard.link.sender`), the ground station
validates the whole object once when a frame arrives (:func:`gcs.metadata.parse_frame_metadata`)
and the dashboard reads the same field names (``gcs/web/static/js/types/contract.js``, generated
from these models).

Frames: ``local_ned``/``velocity_ned``/``pose`` are in the navigation ("scene") frame, the
autopilot's local NED plus the agent's offset, metres and m/s; the detection is in the depth
camera frame; angles in radians unless the name says ``_deg``.
"""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import Field, field_validator

from onboard.contract.base import Vec2or3, Vec3, Vec4, WireModel

__all__ = ["Detection", "FrameMetadata", "Home", "LinkInfo", "NavigatorState", "Segment", "Telemetry", "TumPose"]

#: camera pose in the navigation frame, TUM order ``[tx, ty, tz, qx, qy, qz, qw]`` (m, unit quaternion)
TumPose = Annotated[list[float], Field(min_length=7, max_length=7)]


class Home(WireModel):
    """Geodetic position of the navigation frame's origin (WGS84 degrees, metres AMSL)."""

    lat: float = Field(ge=-90, le=90)
    lon: float = Field(ge=-180, le=180)
    alt: float = 0.0


class Telemetry(WireModel):
    """The ``telemetry`` object: what the agent reads from MAVLink (:func:`onboard.agent.telemetry_snapshot`)."""

    mode: str | None = Field(None, max_length=64, description="autopilot mode name, e.g. GUIDED")
    armed: bool | None = None
    altitude_m: float | None = Field(None, description="height above home, m (relative_alt, else -down)")
    heading_deg: float | None = Field(None, description="yaw in [0, 360), degrees")
    ground_speed_mps: float | None = Field(None, description="horizontal speed, m/s")
    local_ned: Vec3 | None = Field(None, description="position in the navigation frame, m")
    velocity_ned: Vec3 | None = Field(None, description="velocity NED, m/s")
    roll: float | None = Field(None, description="rad")
    pitch: float | None = Field(None, description="rad")
    yaw: float | None = Field(None, description="rad")
    battery_v: float | None = Field(None, description="battery voltage, V")
    battery_pct: int | None = Field(None, ge=0, le=100, description="remaining battery, percent")
    lat: float | None = Field(None, ge=-90, le=90, description="GLOBAL_POSITION_INT latitude, deg")
    lon: float | None = Field(None, ge=-180, le=180, description="GLOBAL_POSITION_INT longitude, deg")
    alt: float | None = Field(None, description="altitude AMSL, m")
    rel_alt: float | None = Field(None, description="altitude above home, m")
    home: Home | None = Field(None, description="origin of the navigation frame")
    heartbeat_age_s: float | None = Field(None, ge=0, description="seconds since the last autopilot HEARTBEAT")


class NavigatorState(WireModel):
    """The ``navigator`` object (:func:`onboard.agent.navigator_snapshot`); waypoints (north, east) m."""

    state: str | None = Field(None, max_length=32, description="following, searching, lost, loiter, rtl, ...")
    reason: str | None = Field(None, max_length=500)
    offset_m: float | None = Field(None, description="cross-follow distance R, m, + = right of the pipe")
    offset_max_m: float | None = Field(None, description="largest offset set_offset accepts, m (max_cross_follow)")
    frame: str | None = Field(None, max_length=16, description="waypoint frame: world (local NED) or body")
    navigator_state: str | None = Field(None, max_length=32, description="the navigator's own state while overridden")
    holds: list[str] | None = None
    agl_m: float | None = Field(None, description="height above the ground plane, m")
    current: Vec2or3 | None = Field(None, description="waypoint C (Eq. 6-5), m")
    target: Vec2or3 | None = Field(None, description="waypoint T, m")
    future: Vec2or3 | None = Field(None, description="waypoint F, m")
    heading_deg: float | None = Field(None, description="commanded course, degrees in [0, 360)")
    cross_track_m: float | None = None
    tad_m: float | None = Field(None, description="target-ahead distance, m (Eq. 6-6)")
    proximity_m: float | None = None
    leg: int | None = None
    pipeline: bool | None = Field(None, description="a pipeline is in view on this frame")


class Segment(WireModel):
    """One detected pipe segment, depth camera frame, metres."""

    endpoints: Annotated[list[Vec3], Field(min_length=2, max_length=2)]
    height: float = 0.0
    score: float = 1.0


class Detection(WireModel):
    """The onboard pipeline detection (``PipelineDetection.to_json()``, docs/rgbd-dataset.md)."""

    frame: int
    pipeline: bool = False
    ms: float = 0.0
    plane: Vec4 | None = Field(None, description="ground plane [A, B, C, D], depth camera frame")
    segments: list[Segment] = Field(default_factory=list, max_length=256)
    reason: str | None = Field(None, max_length=500)


class LinkInfo(WireModel):
    """The sender's JPEG quality and send rate."""

    q: int | None = Field(None, ge=1, le=100)
    kbps: float | None = Field(None, ge=0)


class FrameMetadata(WireModel):
    """The metadata object of one frame (docs/protocol.md §4). Every key is optional for a receiver."""

    index: int | None = Field(None, description="source frame index")
    stamp: float | None = Field(None, description="source timestamp, s")
    telemetry: Telemetry | None = None
    detection: Detection | None = None
    navigator: NavigatorState | None = None
    pose: TumPose | None = Field(None, description="depth camera in the navigation frame [tx,ty,tz,qx,qy,qz,qw]")
    link: LinkInfo | None = None
    truncated: bool | None = Field(None, description="the sender shed navigator/telemetry/segments to fit")
    flight: str | None = Field(None, description="the aircraft's flight key (new key = new flight)")

    @field_validator("flight", mode="before")
    @classmethod
    def _flight_key(cls, v: Any) -> str | None:
        """Any scalar, as a string of at most 64 characters; blank = none."""
        if v is None or isinstance(v, dict | list):
            return None if v is None else str(v)[:64]
        s = str(v)[:64]
        return s if s.strip() else None

    @field_validator("pose")
    @classmethod
    def _unit_quaternion(cls, v: list[float] | None) -> list[float] | None:
        """A pose whose quaternion is near zero (norm <= 0.5) is no pose."""
        if v is not None and sum(x * x for x in v[3:]) <= 0.25:
            raise ValueError("quaternion of norm <= 0.5")
        return v
