"""Database schema (SQLAlchemy 2 declarative). Alembic migrations in ``migrations/`` must match
it (``tests/gcs/test_migrations.py`` compares them with autogenerate).

Times are Unix seconds (UTC) as double precision: portable across SQLite and PostgreSQL,
indexable, and exact to the microsecond. Positions are metres (camera, local NED) and
degrees (WGS84). Snapshots are JPEG files under the data directory; rows hold their paths
relative to it.

Idempotence (what makes restarts and the write journal safe): vehicles are keyed by their id,
flights by ``(vehicle_id, key)``, alerts by ``key`` (``vehicle:flight:track``), observations
by ``(alert_id, seq)``; the writer upserts on those keys, so replaying a write is harmless and
no alert is ever duplicated.
"""

from __future__ import annotations

from typing import Any

from sqlalchemy import (
    JSON,
    BigInteger,
    Boolean,
    Double,
    ForeignKey,
    Index,
    Integer,
    MetaData,
    String,
    Text,
    UniqueConstraint,
)
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column, relationship

__all__ = [
    "ALERT_STATUSES",
    "Alert",
    "AlertClip",
    "AlertObservation",
    "AlertStatusChange",
    "ApiToken",
    "AuditEntry",
    "Base",
    "Flight",
    "LinkStat",
    "Operator",
    "OperatorSession",
    "PermittedZone",
    "Vehicle",
    "VehicleKey",
]

ALERT_STATUSES = ("new", "acknowledged", "dismissed", "resolved", "permitted")  # permitted: in a works zone

NAMING = {
    "ix": "ix_%(column_0_label)s",
    "uq": "uq_%(table_name)s_%(column_0_name)s",
    "ck": "ck_%(table_name)s_%(constraint_name)s",
    "fk": "fk_%(table_name)s_%(column_0_name)s_%(referred_table_name)s",
    "pk": "pk_%(table_name)s",
}


class Base(DeclarativeBase):
    metadata = MetaData(naming_convention=NAMING)
    type_annotation_map = {dict[str, Any]: JSON, list[Any]: JSON, float: Double}


class Vehicle(Base):
    """An aircraft known to the ground station (its link id)."""

    __tablename__ = "vehicles"

    id: Mapped[str] = mapped_column(String(64), primary_key=True)
    name: Mapped[str | None] = mapped_column(String(128))
    first_seen: Mapped[float] = mapped_column(Double)
    last_seen: Mapped[float] = mapped_column(Double)
    last_telemetry: Mapped[dict[str, Any] | None] = mapped_column(JSON)

    flights: Mapped[list[Flight]] = relationship(back_populates="vehicle")


class Flight(Base):
    """One flight of a vehicle; ``key`` is the vehicle's flight id (or one the GCS made up)."""

    __tablename__ = "flights"
    __table_args__ = (UniqueConstraint("vehicle_id", "key", name="uq_flights_vehicle_key"),)

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    vehicle_id: Mapped[str] = mapped_column(ForeignKey("vehicles.id", ondelete="CASCADE"), index=True)
    key: Mapped[str] = mapped_column(String(64))
    started_at: Mapped[float] = mapped_column(Double, index=True)
    last_frame_at: Mapped[float] = mapped_column(Double)
    frames: Mapped[int] = mapped_column(Integer, default=0)
    mission: Mapped[dict[str, Any] | None] = mapped_column(JSON)
    camera: Mapped[dict[str, Any] | None] = mapped_column(JSON)
    home_lat: Mapped[float | None] = mapped_column(Double)
    home_lon: Mapped[float | None] = mapped_column(Double)
    home_alt: Mapped[float | None] = mapped_column(Double)

    vehicle: Mapped[Vehicle] = relationship(back_populates="flights")


class Alert(Base):
    """One third-party intruder during one pass (see :mod:`gcs.alerts.tracker`)."""

    __tablename__ = "alerts"
    __table_args__ = (
        Index("ix_alerts_vehicle_flight", "vehicle_id", "flight_id"),
        Index("ix_alerts_lat_lon", "lat", "lon"),
        # GET /alerts filters by these and sorts by time: the page comes straight off the index
        Index("ix_alerts_class_first_seen", "class_name", "first_seen"),
        Index("ix_alerts_status_first_seen", "status", "first_seen"),
        Index("ix_alerts_status_class_first_seen", "status", "class_name", "first_seen"),
        Index("ix_alerts_vehicle_first_seen", "vehicle_id", "first_seen"),
        Index("ix_alerts_last_first_seen", "last_seen", "first_seen"),  # time-range overlap, index-only count
    )

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    key: Mapped[str] = mapped_column(String(128), unique=True)
    vehicle_id: Mapped[str] = mapped_column(ForeignKey("vehicles.id", ondelete="CASCADE"))
    flight_id: Mapped[int] = mapped_column(ForeignKey("flights.id", ondelete="CASCADE"))
    class_name: Mapped[str] = mapped_column(String(32), index=True)
    class_votes: Mapped[dict[str, Any]] = mapped_column(JSON, default=dict)
    score_max: Mapped[float] = mapped_column(Double, index=True)
    score_mean: Mapped[float] = mapped_column(Double)
    observations: Mapped[int] = mapped_column(Integer, default=0)
    first_seen: Mapped[float] = mapped_column(Double, index=True)
    last_seen: Mapped[float] = mapped_column(Double, index=True)
    t_first: Mapped[float] = mapped_column(Double, doc="sensor time of the first observation, s")
    t_last: Mapped[float] = mapped_column(Double, doc="sensor time of the last observation, s")
    active: Mapped[bool] = mapped_column(Boolean, default=True)
    in_row: Mapped[bool | None] = mapped_column(Boolean)
    distance_to_pipeline: Mapped[float | None] = mapped_column(Double)
    size_l: Mapped[float | None] = mapped_column(Double)
    size_w: Mapped[float | None] = mapped_column(Double)
    size_h: Mapped[float | None] = mapped_column(Double)
    cam_x: Mapped[float | None] = mapped_column(Double)
    cam_y: Mapped[float | None] = mapped_column(Double)
    cam_z: Mapped[float | None] = mapped_column(Double)
    world_x: Mapped[float | None] = mapped_column(Double, doc="pose world frame, m (re-association)")
    world_y: Mapped[float | None] = mapped_column(Double)
    world_z: Mapped[float | None] = mapped_column(Double)
    north: Mapped[float | None] = mapped_column(Double)
    east: Mapped[float | None] = mapped_column(Double)
    down: Mapped[float | None] = mapped_column(Double)
    lat: Mapped[float | None] = mapped_column(Double)
    lon: Mapped[float | None] = mapped_column(Double)
    alt: Mapped[float | None] = mapped_column(Double)
    frame: Mapped[int | None] = mapped_column(Integer, doc="frame of the best snapshot")
    bbox: Mapped[list[Any] | None] = mapped_column(JSON)
    snapshot_path: Mapped[str | None] = mapped_column(String(512))
    thumbnail_path: Mapped[str | None] = mapped_column(String(512))
    snapshot_missing: Mapped[bool] = mapped_column(Boolean, default=False)
    snapshot_score: Mapped[float | None] = mapped_column(Double, doc="quality of the best snapshot (tracker's)")
    status: Mapped[str] = mapped_column(String(16), default="new", index=True)
    status_by: Mapped[str | None] = mapped_column(String(128))
    status_at: Mapped[float | None] = mapped_column(Double)
    status_note: Mapped[str | None] = mapped_column(Text)
    created_at: Mapped[float] = mapped_column(Double)
    updated_at: Mapped[float] = mapped_column(Double)
    # issue 20 item 8 (migration 0007_alert_assignment): the operator (username) working on it, None = nobody
    assigned_to: Mapped[str | None] = mapped_column(String(64), index=True)

    status_changes: Mapped[list[AlertStatusChange]] = relationship(
        back_populates="alert", order_by="AlertStatusChange.id", cascade="all, delete-orphan"
    )


class AlertObservation(Base):
    """A sampled observation of an alert's object (at most one per ``observation_every_s``)."""

    __tablename__ = "alert_observations"
    __table_args__ = (UniqueConstraint("alert_id", "seq", name="uq_alert_observations_alert_seq"),)

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    alert_id: Mapped[int] = mapped_column(ForeignKey("alerts.id", ondelete="CASCADE"), index=True)
    seq: Mapped[int] = mapped_column(Integer)
    t: Mapped[float] = mapped_column(Double)
    t_sensor: Mapped[float] = mapped_column(Double)
    frame: Mapped[int] = mapped_column(Integer)
    class_name: Mapped[str] = mapped_column(String(32))
    score: Mapped[float] = mapped_column(Double)
    distance_to_pipeline: Mapped[float | None] = mapped_column(Double)
    bbox: Mapped[list[Any] | None] = mapped_column(JSON)
    cam_x: Mapped[float | None] = mapped_column(Double)
    cam_y: Mapped[float | None] = mapped_column(Double)
    cam_z: Mapped[float | None] = mapped_column(Double)
    north: Mapped[float | None] = mapped_column(Double)
    east: Mapped[float | None] = mapped_column(Double)
    down: Mapped[float | None] = mapped_column(Double)
    lat: Mapped[float | None] = mapped_column(Double)
    lon: Mapped[float | None] = mapped_column(Double)


class AlertStatusChange(Base):
    """Audit trail: every status change, note or (re)assignment of an alert, with the operator."""

    __tablename__ = "alert_status_changes"

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    alert_id: Mapped[int] = mapped_column(ForeignKey("alerts.id", ondelete="CASCADE"), index=True)
    at: Mapped[float] = mapped_column(Double, index=True)
    operator: Mapped[str] = mapped_column(String(128))
    old_status: Mapped[str] = mapped_column(String(16))
    new_status: Mapped[str] = mapped_column(String(16))
    note: Mapped[str | None] = mapped_column(Text)
    # the assignee before and after the change (migration 0007_alert_assignment): equal unless it
    # (re)assigned the alert; both None on rows written before assignment existed
    old_assigned_to: Mapped[str | None] = mapped_column(String(64))
    new_assigned_to: Mapped[str | None] = mapped_column(String(64))

    alert: Mapped[Alert] = relationship(back_populates="status_changes")


class LinkStat(Base):
    """Link statistics of a vehicle, sampled (one row per ``link_stats_every_s``)."""

    __tablename__ = "link_stats"
    __table_args__ = (Index("ix_link_stats_vehicle_t", "vehicle_id", "t"),)

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    vehicle_id: Mapped[str] = mapped_column(ForeignKey("vehicles.id", ondelete="CASCADE"))
    flight_id: Mapped[int | None] = mapped_column(ForeignKey("flights.id", ondelete="SET NULL"))
    t: Mapped[float] = mapped_column(Double)
    fps: Mapped[float | None] = mapped_column(Double)
    loss: Mapped[float | None] = mapped_column(Double)
    latency_ms: Mapped[float | None] = mapped_column(Double)
    kbps: Mapped[float | None] = mapped_column(Double)
    stats: Mapped[dict[str, Any] | None] = mapped_column(JSON)


# ====================================================== operators and authentication (gcs.auth)
# No secret is stored in clear: passwords as argon2id hashes, session cookies and API token
# secrets as SHA-256 digests (256-bit random values: a fast digest is enough, a slow hash would
# only slow every request). Vehicle link keys live in key files (mode 0600) under the data
# directory, because the receiver needs them in clear; ``vehicle_keys`` records who issued and
# retired which key id, and when.


class Operator(Base):
    """A person who uses the ground station."""

    __tablename__ = "operators"

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    username: Mapped[str] = mapped_column(String(64), unique=True)
    role: Mapped[str] = mapped_column(String(16))
    password_hash: Mapped[str] = mapped_column(String(255))
    disabled: Mapped[bool] = mapped_column(Boolean, default=False)
    created_at: Mapped[float] = mapped_column(Double)
    created_by: Mapped[str | None] = mapped_column(String(128))
    password_changed_at: Mapped[float] = mapped_column(Double)
    last_login_at: Mapped[float | None] = mapped_column(Double)


class OperatorSession(Base):
    """A dashboard login (the cookie holds the secret; the row its SHA-256)."""

    __tablename__ = "operator_sessions"

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    secret_hash: Mapped[str] = mapped_column(String(64), unique=True)
    operator_id: Mapped[int] = mapped_column(ForeignKey("operators.id", ondelete="CASCADE"), index=True)
    created_at: Mapped[float] = mapped_column(Double)
    expires_at: Mapped[float] = mapped_column(Double)
    last_seen_at: Mapped[float] = mapped_column(Double)
    revoked_at: Mapped[float | None] = mapped_column(Double)
    client: Mapped[str | None] = mapped_column(String(64))
    user_agent: Mapped[str | None] = mapped_column(String(256))


class ApiToken(Base):
    """A bearer token for scripts and exports: ``gcs_<token_id>_<secret>``."""

    __tablename__ = "api_tokens"

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    token_id: Mapped[str] = mapped_column(String(16), unique=True)
    secret_hash: Mapped[str] = mapped_column(String(64))
    name: Mapped[str] = mapped_column(String(128))
    operator_id: Mapped[int | None] = mapped_column(ForeignKey("operators.id", ondelete="CASCADE"), index=True)
    role: Mapped[str] = mapped_column(String(16))
    scopes: Mapped[list[Any]] = mapped_column(JSON)
    created_at: Mapped[float] = mapped_column(Double)
    created_by: Mapped[str | None] = mapped_column(String(128))
    expires_at: Mapped[float | None] = mapped_column(Double)
    revoked_at: Mapped[float | None] = mapped_column(Double)
    revoked_by: Mapped[str | None] = mapped_column(String(128))
    last_used_at: Mapped[float | None] = mapped_column(Double)


class AuditEntry(Base):
    """One state change (or attempt): who, what, on what, outcome."""

    __tablename__ = "audit_log"

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    at: Mapped[float] = mapped_column(Double, index=True)
    actor: Mapped[str] = mapped_column(String(128), index=True)
    actor_kind: Mapped[str] = mapped_column(String(16))  # session | token | static | open | cli | system | anonymous
    action: Mapped[str] = mapped_column(String(64), index=True)
    target: Mapped[str | None] = mapped_column(String(512))
    status: Mapped[int | None] = mapped_column(Integer)
    client: Mapped[str | None] = mapped_column(String(64))
    details: Mapped[dict[str, Any] | None] = mapped_column(JSON)


class VehicleKey(Base):
    """Register of link keys issued to vehicles (the key material is in the key file)."""

    __tablename__ = "vehicle_keys"

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    key_id: Mapped[int] = mapped_column(BigInteger, unique=True)
    vehicle_id: Mapped[str] = mapped_column(String(64), index=True)
    file: Mapped[str] = mapped_column(String(512))
    created_at: Mapped[float] = mapped_column(Double)
    created_by: Mapped[str | None] = mapped_column(String(128))
    retire_at: Mapped[float | None] = mapped_column(Double, doc="scheduled retirement (after a rotation)")
    retired_at: Mapped[float | None] = mapped_column(Double)
    retired_by: Mapped[str | None] = mapped_column(String(128))
    note: Mapped[str | None] = mapped_column(Text)


# ================================================================ webhooks (gcs.publish.webhooks)
# The receiver's secret is stored in clear: the station needs it to sign each body (HMAC). The
# API never returns it after creation; database backups must be protected like the key files.


class WebhookReceiver(Base):
    """An HTTP endpoint that gets alert messages matching its filters (docs/integrations.md)."""

    __tablename__ = "webhook_receivers"

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    name: Mapped[str] = mapped_column(String(128))
    url: Mapped[str] = mapped_column(String(2048))
    secret: Mapped[str] = mapped_column(String(256))
    events: Mapped[list[Any]] = mapped_column(JSON, doc="new | update | end | status")
    classes: Mapped[list[Any] | None] = mapped_column(JSON, doc="alert classes; null = all")
    min_score: Mapped[float | None] = mapped_column(Double)
    vehicle_id: Mapped[str | None] = mapped_column(String(64))
    route: Mapped[str | None] = mapped_column(String(128))
    statuses: Mapped[list[Any] | None] = mapped_column(JSON, doc="alert statuses; null = all but permitted")
    enabled: Mapped[bool] = mapped_column(Boolean, default=True)
    created_at: Mapped[float] = mapped_column(Double)
    created_by: Mapped[str | None] = mapped_column(String(128))


class WebhookDelivery(Base):
    """One message to one receiver: its attempts and outcome (the delivery log)."""

    __tablename__ = "webhook_deliveries"
    __table_args__ = (Index("ix_webhook_deliveries_receiver_created", "receiver_id", "created_at"),)

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    delivery_id: Mapped[str] = mapped_column(String(36), unique=True)
    receiver_id: Mapped[int] = mapped_column(ForeignKey("webhook_receivers.id", ondelete="CASCADE"))
    alert_id: Mapped[int | None] = mapped_column(Integer, doc="no foreign key: the log outlives purged alerts")
    event: Mapped[str] = mapped_column(String(16))
    status: Mapped[str] = mapped_column(String(16), index=True, doc="pending | delivered | failed")
    attempts: Mapped[int] = mapped_column(Integer, default=0)
    http_status: Mapped[int | None] = mapped_column(Integer)
    error: Mapped[str | None] = mapped_column(Text)
    latency_ms: Mapped[float | None] = mapped_column(Double, doc="of the last attempt")
    created_at: Mapped[float] = mapped_column(Double)
    updated_at: Mapped[float] = mapped_column(Double)
    delivered_at: Mapped[float | None] = mapped_column(Double)
    next_attempt_at: Mapped[float | None] = mapped_column(Double)
    payload: Mapped[dict[str, Any]] = mapped_column(JSON, doc="the body, kept to retry after a restart")


# ---------------------------------------------------------------- issue 17: evidence clips, permitted-works zones
class AlertClip(Base):
    """An alert's evidence clip (:mod:`gcs.clips`): a video file under ``DATA_DIR/clips``.

    ``window_start``/``window_end`` is the configured window, ``t_start``/``t_end`` the first and
    last frame in it (aircraft sensor s); ``encode_ms`` the decode + encode + write time.
    """

    __tablename__ = "alert_clips"

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    alert_id: Mapped[int] = mapped_column(ForeignKey("alerts.id", ondelete="CASCADE"), unique=True)
    path: Mapped[str] = mapped_column(String(512))
    codec: Mapped[str] = mapped_column(String(16))
    frames: Mapped[int] = mapped_column(Integer)
    t_start: Mapped[float] = mapped_column(Double)
    t_end: Mapped[float] = mapped_column(Double)
    window_start: Mapped[float] = mapped_column(Double)
    window_end: Mapped[float] = mapped_column(Double)
    width: Mapped[int] = mapped_column(Integer)
    height: Mapped[int] = mapped_column(Integer)
    bytes: Mapped[int] = mapped_column(BigInteger)
    encode_ms: Mapped[float] = mapped_column(Double)
    created_at: Mapped[float] = mapped_column(Double, index=True)


class PermittedZone(Base):
    """A permitted-works zone (:mod:`gcs.zones`): intruders inside it while it is valid raise
    alerts of status ``permitted`` (recorded, exported, paging no one).

    ``geometry`` is a GeoJSON Polygon or MultiPolygon; ``frame`` says its coordinates:
    ``wgs84`` (longitude, latitude degrees, RFC 7946) or ``local_ned`` ([east, north] metres in
    the vehicles' local NED frame, for flights without a home). ``valid_from``/``valid_to`` Unix s
    (``valid_to`` None = open-ended). Deleting a zone sets ``deleted_at`` (its alerts keep naming it).
    """

    __tablename__ = "permitted_zones"

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    name: Mapped[str] = mapped_column(String(128))
    note: Mapped[str | None] = mapped_column(Text)
    frame: Mapped[str] = mapped_column(String(16))
    geometry: Mapped[dict[str, Any]] = mapped_column(JSON)
    valid_from: Mapped[float] = mapped_column(Double)
    valid_to: Mapped[float | None] = mapped_column(Double)
    created_at: Mapped[float] = mapped_column(Double)
    created_by: Mapped[str | None] = mapped_column(String(128))
    deleted_at: Mapped[float | None] = mapped_column(Double, index=True)
    deleted_by: Mapped[str | None] = mapped_column(String(128))


from gcs.db import geo as _geo_tables  # noqa: E402,F401 - registers routes / track_points (issue #16) on Base
