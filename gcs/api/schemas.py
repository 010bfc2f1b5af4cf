"""Output models of every JSON operation of the REST API (``response_model`` of each route).

They describe exactly the JSON the API has always answered (docs/api.md; tests in tests/gcs,
tests/security pin much of it). ``extra="allow"``: a key a helper adds to a ``*_to_dict`` is
passed through rather than silently dropped (declare it here to give it a type). Times are
ISO 8601 strings in the alert/vehicle/flight resources and Unix seconds in the auth/admin ones
(as before). The frame metadata the vehicles send is :mod:`onboard.contract`.
"""

from __future__ import annotations

from typing import Any, Generic, TypeVar

from pydantic import BaseModel, ConfigDict, Field

from onboard.contract import CommandAckEvent, Home, NavigatorState, Telemetry

__all__ = [
    "AlertHistory",
    "AlertOut",
    "AlertPosition",
    "AlertStatusEvent",
    "AuditEntryOut",
    "AuditPage",
    "CommandAccepted",
    "CommandAckEvent",
    "FlightOut",
    "FrameEvent",
    "FrameIntruder",
    "HealthOut",
    "ImageSize",
    "KeyIssued",
    "KeyList",
    "KeyOut",
    "KeyRetired",
    "KeyRotated",
    "LinkEvent",
    "LoggedIn",
    "LoggedOut",
    "Me",
    "ObservationOut",
    "Page",
    "RetentionOut",
    "RetentionReportOut",
    "RetentionSettingsOut",
    "RetentionUpdated",
    "RouteAlert",
    "RouteOut",
    "StatusChangeOut",
    "TelemetryEvent",
    "TokenCreated",
    "TokenList",
    "TokenOut",
    "UserList",
    "UserOut",
    "UserRemoved",
    "VehicleDetail",
    "VehicleEvent",
    "VehicleOut",
]

T = TypeVar("T")


class ApiModel(BaseModel):
    """Base of the output models: unknown keys pass through, field names as on the wire."""

    model_config = ConfigDict(extra="allow", populate_by_name=True)


class Page(ApiModel, Generic[T]):
    """One page of a listing: ``items`` plus the total matching and the page's window."""

    items: list[T]
    total: int
    limit: int
    offset: int


# --------------------------------------------------------------------- alerts
class AlertPosition(ApiModel):
    """Where the intruder is: camera frame (m), navigation frame (local NED, m) and WGS84."""

    camera: list[float] | None = None
    local_ned: list[float] | None = None
    lat: float | None = None
    lon: float | None = None
    alt: float | None = None


class AlertOut(ApiModel):
    """One alert (``gcs.db.queries.alert_to_dict``)."""

    id: int
    key: str
    vehicle_id: str
    flight_id: int | None = None
    class_: str | None = Field(None, alias="class")
    class_votes: dict[str, float] = Field(default_factory=dict)
    score_max: float | None = None
    score_mean: float | None = None
    observations: int | None = None
    first_seen: str | None = None
    last_seen: str | None = None
    active: bool
    in_row: bool | None = None
    distance_to_pipeline: float | None = None
    size: list[float | None] | None = Field(None, description="length, width, height, m")
    position: AlertPosition
    frame: int | None = None
    bbox: list[float] | None = Field(None, description="x, y, w, h in RGB pixels")
    status: str
    status_by: str | None = None
    status_at: str | None = None
    status_note: str | None = None
    assigned_to: str | None = Field(None, description="username of the operator working on it; null = nobody")
    snapshot_url: str | None = None
    thumbnail_url: str | None = None
    snapshot_missing: bool
    created_at: str | None = None
    updated_at: str | None = None


class StatusChangeOut(ApiModel):
    """An audited status change, note or (re)assignment of an alert."""

    id: int
    at: str | None = None
    operator: str | None = None
    from_: str | None = Field(None, alias="from")
    to: str | None = None
    note: str | None = None
    assigned_from: str | None = Field(None, description="assignee before the change (null = nobody)")
    assigned_to: str | None = Field(None, description="assignee after it: differs from assigned_from on a (re)assignment")


class ObservationOut(ApiModel):
    """A sampled observation of an alert's intruder."""

    seq: int
    t: str | None = None
    t_sensor: float | None = None
    frame: int | None = None
    class_: str | None = Field(None, alias="class")
    score: float | None = None
    distance_to_pipeline: float | None = None
    bbox: list[float] | None = None
    camera: list[float | None] | None = None
    local_ned: list[float | None] | None = None
    lat: float | None = None
    lon: float | None = None


class AlertHistory(ApiModel):
    """``GET /alerts/{id}/history``."""

    alert_id: int
    status_changes: list[StatusChangeOut]
    observations: list[ObservationOut]


# ------------------------------------------------------------------- vehicles
class VehicleOut(ApiModel):
    """A vehicle in the listing: identity, liveness and its last telemetry (the contract's shape)."""

    id: str
    name: str | None = None
    online: bool
    first_seen: str | None = None
    last_seen: str | None = None
    flight_id: int | None = None
    telemetry: Telemetry | None = None
    fps: float | None = None
    latency_ms: float | None = None


class VehicleDetail(VehicleOut):
    """``GET /vehicles/{id}``: plus navigator state, link statistics and detection figures."""

    navigator: NavigatorState | None = None
    link: dict[str, Any] | None = Field(None, description="the receiver's link statistics (docs/api.md)")
    frames: int | None = None
    detect_ms: float | None = None
    active_alerts: int = 0


class RouteAlert(ApiModel):
    alert_id: int | None = None
    key: str
    class_: str | None = Field(None, alias="class")
    active: bool
    local_ned: list[float]


class RouteOut(ApiModel):
    """``GET /vehicles/{id}/route``: pipeline segments and UAV track, local NED metres."""

    vehicle_id: str
    flight_id: int | None = None
    frame: str = "local_ned"
    pipeline: list[list[list[float]]] = Field(description="segments [[n, e, d], [n, e, d]]")
    track: list[list[float]] = Field(description="[unix_s, n, e, d] samples")
    alerts: list[RouteAlert]


class CommandAccepted(ApiModel):
    """``POST /vehicles/{id}/commands`` (202): sent; the ack follows as a ``command.ack`` event."""

    request_id: str
    command_id: int | None = None
    command: str
    args: dict[str, Any]
    status: str = "sent"


# -------------------------------------------------------------------- flights
class FlightOut(ApiModel):
    id: int
    vehicle_id: str
    key: str
    started_at: str | None = None
    last_frame_at: str | None = None
    frames: int | None = None
    alerts: int | None = None
    mission: dict[str, Any] | None = None
    home: Home | None = None


# ------------------------------------------------------------------------ ops
class HealthOut(ApiModel):
    """``GET /api/v1/healthz`` (200 ok, 503 degraded)."""

    status: str
    db: str
    receiver: str
    writer_queue: int
    spooled: int
    vehicles_online: int
    time: str | None = None


# ----------------------------------------------------------------------- auth
class LoggedIn(ApiModel):
    username: str
    role: str
    expires_at: float | None = None


class LoggedOut(ApiModel):
    ok: bool
    session_ended: bool


class Me(ApiModel):
    name: str
    role: str
    kind: str | None = None
    scopes: list[str]
    roles: list[str]


class TokenOut(ApiModel):
    token_id: str
    name: str
    owner: str | None = None
    role: str
    scopes: list[str]
    created_at: float | None = None
    created_by: str | None = None
    expires_at: float | None = None
    revoked_at: float | None = None
    revoked_by: str | None = None
    last_used_at: float | None = None


class TokenCreated(TokenOut):
    """The new token; ``token`` is the secret, shown this once."""

    token: str


class TokenList(ApiModel):
    items: list[TokenOut]
    scopes: dict[str, str] = Field(description="every scope and what it allows")


class UserOut(ApiModel):
    username: str
    role: str
    disabled: bool
    created_at: float | None = None
    created_by: str | None = None
    last_login_at: float | None = None
    password_changed_at: float | None = None


class UserList(ApiModel):
    items: list[UserOut]
    roles: list[str]


class UserRemoved(ApiModel):
    removed: str


class AuditEntryOut(ApiModel):
    id: int
    at: float
    actor: str
    actor_kind: str | None = None
    action: str
    target: str | None = None
    status: int | None = None
    client: str | None = None
    details: dict[str, Any] | None = None


AuditPage = Page[AuditEntryOut]


class KeyOut(ApiModel):
    """A vehicle link key, without its material."""

    key_id: int
    vehicle_id: str
    active: bool
    file: str | None = None
    created_at: float | None = None
    created_by: str | None = None
    retire_at: float | None = None
    retired_at: float | None = None
    retired_by: str | None = None


class KeyList(ApiModel):
    items: list[KeyOut]


class KeyIssued(ApiModel):
    """A new key; ``key_file`` is the key file's JSON, returned this once."""

    key_file: dict[str, Any]
    key_id: int
    vehicle_id: str


class KeyRotated(KeyIssued):
    retiring: list[int]


class KeyRetired(ApiModel):
    retired: int


class RetentionSettingsOut(ApiModel):
    enabled: bool
    interval_s: float
    snapshot_days: float | None = None
    observation_days: float | None = None
    link_stats_days: float | None = None
    closed_alert_days: float | None = None
    audit_days: float | None = None
    max_snapshot_mb: float | None = None
    orphan_grace_s: float
    batch: int


class RetentionReportOut(ApiModel):
    started_at: float
    seconds: float
    snapshots_deleted: int
    snapshot_bytes_freed: int
    observations_deleted: int
    link_stats_deleted: int
    audit_deleted: int
    alerts_deleted: int
    orphans_deleted: int
    snapshot_bytes: int
    protected_bytes: int
    over_budget: bool
    orphan_sweep_skipped: bool
    errors: list[str]


class RetentionUpdated(ApiModel):
    """``PUT /admin/retention``: the settings now in force."""

    settings: RetentionSettingsOut


class RetentionOut(ApiModel):
    settings: RetentionSettingsOut
    last: RetentionReportOut | None = None


# --------------------------------------------------------------------- events
class VehicleEvent(ApiModel):
    """``vehicle.online`` / ``vehicle.offline``."""

    vehicle_id: str
    flight_id: int | None = None


class TelemetryEvent(ApiModel):
    """``telemetry``: the vehicle's latest telemetry and navigator state (the contract's shapes)."""

    vehicle_id: str
    telemetry: Telemetry | None = None
    navigator: NavigatorState | None = None


class LinkEvent(ApiModel):
    """``link``: the receiver's statistics of one vehicle's link (docs/api.md)."""

    vehicle_id: str
    stats: dict[str, Any]


class ImageSize(ApiModel):
    width: int
    height: int


class FrameIntruder(ApiModel):
    """An intruder on a frame, for the live overlay (RGB pixels)."""

    track: str | None = None
    alert_id: int | None = None
    class_: str | None = Field(None, alias="class")
    score: float
    bbox: list[int] = Field(description="x, y, w, h in RGB pixels")
    in_row: bool | None = None
    distance_to_pipeline: float | None = None


class FrameEvent(ApiModel):
    """``frame``: overlay geometry of the latest frame in RGB pixels (``gcs.station.frame_event_data``)."""

    vehicle_id: str
    flight_id: int | None = None
    frame: int
    t_sensor: float
    latency_ms: float | None = None
    detect_ms: float | None = None
    image: ImageSize | None = None
    pipeline: bool
    segments_px: list[list[list[float]]] = Field(description="pipe centre lines [[u, v], [u, v]]")
    row_px: list[list[list[float]]] = Field(description="right-of-way quadrilaterals [[u, v] x 4]")
    intruders: list[FrameIntruder]
    stale: bool = False
    complete: bool = True


class AlertClipEvent(ApiModel):
    """``alert.clip``: an alert's evidence clip was written (:mod:`gcs.clips`)."""

    alert_id: int
    key: str
    codec: str = Field(description="h264 (MP4) or vp9 (WebM)")
    frames: int
    bytes: int


class LoiterOfferEvent(ApiModel):
    """``alert.loiter_offer``: policy ``confirm`` offers the operator a hold over a new in-ROW alert."""

    alert_id: int
    vehicle_id: str
    hold_s: float = Field(description="how long the aircraft would hold over it, s")


class AlertStatusEvent(ApiModel):
    """``alert.status``: an operator changed an alert."""

    alert: AlertOut
    change: StatusChangeOut
