"""The ground station's configuration: one pydantic-settings model, :class:`GCSSettings`.

Precedence (highest first): command-line options, ``GCS_*`` environment variables (nested
with ``__``, e.g. ``GCS_ALERTS__REASSOCIATE_S=120``), the JSON config file named by
``--config`` or ``GCS_CONFIG``, then the defaults below (a lab ground station on this machine:
HTTP 127.0.0.1:8000, UDP 127.0.0.1:14600, data under ``./var``, SQLite).
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, Field, field_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from gcs.auth.settings import AuthSettings
from gcs.retention import RetentionSettings
from onboard.config import deep_merge
from onboard.link.address import parse_hostport

__all__ = [
    "AlertSettings",
    "AuthSettings",
    "ClipSettings",
    "DBSettings",
    "DetectSettings",
    "EventSettings",
    "GCSSettings",
    "MapSettings",
    "GeoSettings",
    "MQTTSettings",
    "LoiterOnThreatSettings",
    "RetentionSettings",
    "WebhookSettings",
    "load_settings",
    "parse_hostport",
]




class DetectSettings(BaseModel):
    """Third-party interference detection (thesis 5.2). Physical sizes are at full scale."""

    min_object_height_m: float = Field(
        0.9, gt=0, description="smallest height above ground of an intruder, full-scale metres (scaled by mission): "
        "vehicles, machinery and people stand higher; hoses, cables, kerbs and debris do not",
    )
    min_object_area_m2: float = Field(
        0.08, gt=0, description="smallest visible top area of an intruder, full-scale m^2 (scaled by mission^2)"
    )
    noise_sigmas: float = Field(4.0, gt=0, description="foreground margin in depth-noise standard deviations")
    pipe_margin_m: float = Field(
        0.0, ge=0, description="extra radius around the pipe removed with it, depth-frame metres (0 = from noise)"
    )
    step: int = Field(1, ge=1, le=4, description="process every step-th depth pixel in u and v")
    route_memory_s: float = Field(600.0, gt=0, description="how long an unseen pipeline route is remembered, s")
    pipeline_fallback: bool = Field(
        True, description="run the onboard pipeline detector at the GCS when a frame arrives without the aircraft's"
    )
    unknown_without_row: bool = Field(
        False, description="report objects with no ROW decision (no pipe and no route known) as intruders"
    )


class AlertSettings(BaseModel):
    """Alert tracking (one alert per intruder per pass)."""

    confirm_frames: int = Field(2, ge=1, description="observations before an alert is created")
    confirm_window_s: float = Field(3.0, gt=0, description="the confirming observations must fall within this time, s")
    end_after_s: float = Field(5.0, gt=0, description="an alert ends when unseen this long, s")
    reassociate_s: float = Field(120.0, ge=0, description="an ended alert re-opens when seen again within, s")
    reassociate_m: float = Field(
        0.0, ge=0, description="world-frame gate for re-opening, metres (0 = 2 x row_distance of the mission)"
    )
    observation_every_s: float = Field(1.0, ge=0, description="sampling period of stored observations, s")
    update_every_s: float = Field(1.0, ge=0, description="alert.update events / row updates at most this often, s")
    snapshot_quality: int = Field(88, ge=10, le=100)
    thumbnail_px: int = Field(160, ge=32, le=640)
    snapshot_every_s: float = Field(1.0, ge=0, description="replace the best snapshot at most this often, s")


class DBSettings(BaseModel):
    """The database writer."""

    batch_max: int = Field(256, ge=1, description="operations per transaction at most")
    flush_ms: float = Field(10.0, ge=0, description="wait this long for more operations before committing, ms")
    sqlite_synchronous: str = Field("FULL", description="SQLite PRAGMA synchronous (FULL survives power loss)")
    busy_timeout_ms: int = Field(5000, ge=0)
    retry_s: float = Field(2.0, gt=0, description="retry period while the database is unavailable, s")


class EventSettings(BaseModel):
    """The in-process event bus and its HTTP stream."""

    frame_hz: float = Field(10.0, gt=0, description="frame events per vehicle per second at most")
    telemetry_hz: float = Field(5.0, gt=0)
    ring: int = Field(1000, ge=10, description="events kept for Last-Event-ID replay")
    subscriber_queue: int = Field(500, ge=10, description="events buffered per subscriber before it is dropped")


class MapSettings(BaseModel):
    """The dashboard map's basemaps (issue #16). Neither set: a plain metric grid, and the page
    asks nothing of any other machine (its CSP forbids it).

    ``tiles``: an online XYZ tile URL template (``https://{s}.tile.example.org/{z}/{x}/{y}.png``;
    ``{s}`` only as the host's first label, ``{-y}`` for TMS rows; a RESTful WMTS endpoint written
    with ``{z}``/``{x}``/``{y}`` for TileMatrix/TileCol/TileRow). Its origin, and only it, is added
    to the page's ``img-src``. ``mbtiles``: an offline MBTiles archive (SQLite, raster tiles)
    served by the ground station itself at ``/api/v1/tiles/{z}/{x}/{y}``.
    """

    tiles: str | None = Field(None, description="online XYZ tile URL template ({z}, {x}, {y}; optional {s}, {-y})")
    attribution: str = Field("", max_length=500, description="attribution text shown under the online tiles")
    subdomains: str = Field("abc", pattern=r"^[a-z0-9]{1,10}$", description="values of {s} in the tile URL")
    max_zoom: int = Field(19, ge=0, le=24, description="deepest zoom level of the online tiles")
    mbtiles: Path | None = Field(None, description="offline MBTiles archive served at /api/v1/tiles/{z}/{x}/{y}")

    @field_validator("tiles")
    @classmethod
    def _check_tiles(cls, v: str | None) -> str | None:
        if v is None or not v.strip():
            return None
        from gcs.api.tiles import tile_origin

        tile_origin(v.strip())  # raises ValueError with the reason
        return v.strip()


class GeoSettings(BaseModel):
    """Routes from GIS files, the patrol record and reports (issue #16; env ``GCS_GEO__*``)."""

    max_upload_bytes: int = Field(
        16 * 1024 * 1024, ge=1024, le=256 * 1024 * 1024, description="largest route file accepted by POST "
        "/api/v1/routes, bytes (the one route with a body limit above max_body_bytes; 16 MiB holds a 1000 km "
        "route at 10 m spacing as GeoJSON)")
    max_vertices: int = Field(200_000, ge=2, description="most vertices in an imported route")
    track_period_s: float = Field(0.5, gt=0, description="one stored track point per this period, s (0.5 = 2 Hz)")
    coverage_step_m: float = Field(
        1.0, gt=0, description="route sampling step of the coverage computation, full-size m (stretches and gaps "
        "are exact to this)")
class MQTTSettings(BaseModel):
    """Publishing alerts and vehicle state to an MQTT broker (:mod:`gcs.publish.mqtt`); off while
    ``host`` is empty. Env: ``GCS_MQTT__HOST=broker``, ``GCS_MQTT__PASSWORD_FILE=/run/secrets/mqtt``."""

    host: str = Field("", description="broker host name or address; empty = MQTT off")
    port: int = Field(1883, ge=1, le=65535, description="broker port (8883 is the usual TLS port)")
    client_id: str = Field("", description="MQTT client id (default: pipewatch-gcs-<host name>)")
    topic_prefix: str = Field("pipewatch", min_length=1, max_length=64,
                              description="first topic level: PREFIX/alerts, PREFIX/<vehicle>/state, PREFIX/availability")
    qos: int = Field(1, ge=0, le=2, description="QoS of every message (1 = at least once; alerts are never sent "
                     "at 0 unless asked: 0 loses what is in flight when the connection drops)")
    keepalive_s: int = Field(30, ge=5, le=3600, description="MQTT keep-alive, s (the broker sends the last will "
                             "after 1.5 x this without a packet)")
    username: str | None = Field(None, max_length=256)
    password: str | None = Field(None, max_length=1024, description="prefer password_file")
    password_file: Path | None = Field(None, description="file holding the broker password (a Docker secret)")
    tls: bool = Field(False, description="connect with TLS (implied by ca_file/cert_file)")
    ca_file: Path | None = Field(None, description="CA bundle that signed the broker's certificate (default: system)")
    cert_file: Path | None = Field(None, description="client certificate (PEM), for brokers that require one")
    key_file: Path | None = Field(None, description="client certificate's private key (PEM)")
    tls_insecure: bool = Field(False, description="do not check the broker's host name against its certificate "
                               "(lab use only: anyone on the path can read and forge the alerts)")
    queue_max: int = Field(10000, ge=10, le=1_000_000, description="messages kept while the broker is unreachable; "
                           "beyond, the oldest is dropped (counted in gcs_mqtt_dropped_total, logged)")
    state_every_s: float = Field(1.0, ge=0, description="PREFIX/<vehicle>/state at most this often per vehicle, s")
    reconnect_max_s: float = Field(30.0, ge=1, description="longest wait between reconnection attempts, s "
                                   "(paho doubles the wait from 1 s up to this)")

    def read_password(self) -> str | None:
        """``password``, or the first line of ``password_file``; raises ValueError naming the file."""
        if self.password_file is None:
            return self.password
        try:
            return Path(self.password_file).read_text().strip()
        except OSError as exc:
            raise ValueError(f"{self.password_file}: cannot read the MQTT password ({exc})") from exc


class WebhookSettings(BaseModel):
    """Delivering alerts to HTTP receivers (:mod:`gcs.publish.webhooks`); receivers are stored in the
    database (``/api/v1/admin/webhooks``), these are the station-wide limits."""

    enabled: bool = Field(True, description="deliver to the stored receivers")
    max_attempts: int = Field(6, ge=1, le=20, description="attempts per delivery before it is given up")
    backoff_s: float = Field(2.0, gt=0, description="first retry delay, s; doubled per attempt, with full jitter")
    backoff_max_s: float = Field(300.0, gt=0, description="longest retry delay, s")
    timeout_s: float = Field(10.0, gt=0, le=120, description="connect + response timeout of one attempt, s")
    cooldown_s: float = Field(300.0, ge=0, description="per receiver and alert: after a delivery, further events "
                              "of the same alert within this time are not sent (a flickering alert pages once)")
    workers: int = Field(2, ge=1, le=16, description="delivery threads")
    queue_max: int = Field(10000, ge=10, description="deliveries waiting at most; beyond, new ones fail (logged)")
    allow_private_targets: bool = Field(False, description="allow receivers on loopback, private, link-local or "
                                        "reserved addresses (off: the station cannot be used to reach its own "
                                        "network, e.g. a cloud metadata service; on for a receiver on the LAN)")
class ClipSettings(BaseModel):
    """Evidence clips (issue 17 item 3, :mod:`gcs.clips`): per alert a video from ``before_s``
    before the alert's first observation to ``after_s`` after it (aircraft sensor clock)."""

    enabled: bool = Field(True, description="record a clip per alert")
    before_s: float = Field(3.0, ge=0, le=60, description="seconds of video before the alert's first observation")
    after_s: float = Field(5.0, ge=0, le=120, description="seconds of video after the alert's first observation")
    buffer_mb: float = Field(16.0, gt=0, le=4096, description="memory bound of each vehicle's ring of recent "
                             "frames (JPEG bytes as received), MB, and of each clip being collected; the oldest "
                             "frames go first (640x480 at q80: ~48 kB a frame, 11 s at 15 fps = 8 MB)")
    codec: Literal["h264", "vp9"] = Field("h264", description="h264 (MP4, yuv420p, faststart) or vp9 (WebM)")
    crf: int = Field(28, ge=0, le=51, description="encoder constant rate factor (quality; lower = larger files)")
    preset: Literal["ultrafast", "superfast", "veryfast", "faster", "fast", "medium"] = Field(
        "veryfast", description="libx264 speed preset (bench/bench_clips.py, 8 s of 640x480 at 15 fps on one "
        "core, machine reference 26 ms: veryfast 0.97 s, 269 kB; superfast 0.71 s, 579 kB; ultrafast 0.49 s, 931 kB)")
    wait_s: float = Field(10.0, gt=0, description="write with the frames at hand when the vehicle sends none "
                          "this long (wall s) after the window's end was due")
    queue: int = Field(64, ge=1, description="clips waiting to be encoded at most; beyond, the oldest is skipped "
                       "(counted in gcs_clips_failed_total)")
    max_mb: float | None = Field(None, gt=0, description="disk budget of DATA_DIR/clips, MB: clips of closed "
                                 "alerts go first, oldest first (None = none)")


class LoiterOnThreatSettings(BaseModel):
    """Loiter over a new in-right-of-way intruder (thesis 6.3.6; :mod:`gcs.zones.loiter`)."""

    policy: Literal["off", "confirm", "auto"] = Field(
        "confirm", description="off: never; confirm: the dashboard offers 'loiter over it'; auto: the station "
        "sends it on every new alert (audited as actor 'system')")
    hold_s: float = Field(20.0, gt=0, le=3600, description="how long the aircraft holds over the intruder, s "
                          "(the operator's resume ends it earlier)")


class GCSSettings(BaseSettings):
    """Everything the ground station needs to run."""

    model_config = SettingsConfigDict(env_prefix="GCS_", env_nested_delimiter="__", extra="ignore")

    http: str = Field("127.0.0.1:8000", description="HTTP listen HOST:PORT")
    udp: str = Field("127.0.0.1:14600", description="UDP ingest listen HOST:PORT")
    data_dir: Path = Field(Path("var"), description="database, snapshots, journal, tokens")
    database_url: str | None = Field(None, description="SQLAlchemy URL; default sqlite:///DATA_DIR/gcs.db")
    database_password_file: Path | None = Field(
        None, description="file holding the database password (a Compose/Docker secret, e.g. "
        "/run/secrets/postgres_password): put into database_url, so that no password is in the environment")
    max_body_bytes: int = Field(65536, ge=1024, le=64 * 1024 * 1024, description="largest HTTP request body, "
                                "bytes (413 beyond, before anything reads it); the API's largest is a few kB")
    trusted_proxies: str = Field("127.0.0.1", description="addresses (comma-separated IPs or networks, '*' = any) "
                                 "whose X-Forwarded-For/-Proto are believed: the TLS reverse proxy's "
                                 "(login limits are per client address, cookies Secure over https)")
    key_file: Path | None = Field(None, description="pre-shared vehicle key(s) for the link")
    insecure_link: bool = Field(False, description="accept unauthenticated datagrams (lab use)")
    open: bool = Field(False, description="no operator authentication (lab use)")
    api_tokens_file: Path | None = Field(None, description="static API tokens: 'token role [name]' per line")
    detect_workers: int = Field(2, ge=1, le=32, description="detection threads (vehicles are pinned to one)")
    frame_queue: int = Field(4, ge=1, description="frames queued per vehicle before the oldest is dropped")
    offline_after_s: float = Field(3.0, gt=0, description="vehicle offline when silent this long, s")
    resume_flight_s: float = Field(
        600.0, ge=0, description="a vehicle without a flight id resumes its last flight if silent less than this, s"
    )
    home_lat: float | None = Field(None, ge=-90, le=90, description="fallback home when the vehicle sends none")
    home_lon: float | None = Field(None, ge=-180, le=180)
    home_alt: float = 0.0
    mission_file: Path | None = Field(None, description="fallback mission when the vehicle sends none")
    camera_file: Path | None = Field(None, description="fallback camera.json when the vehicle sends none")
    dashboard: bool = Field(True, description="serve the operators' dashboard at / (gcs.web)")
    viz3d: str | None = Field(None, description="3D view HOST:PORT or 'off' (default: gcs.web's choice)")
    detect: DetectSettings = Field(default_factory=DetectSettings)
    alerts: AlertSettings = Field(default_factory=AlertSettings)
    db: DBSettings = Field(default_factory=DBSettings)
    events: EventSettings = Field(default_factory=EventSettings)
    auth: AuthSettings = Field(default_factory=AuthSettings)
    retention: RetentionSettings = Field(default_factory=RetentionSettings)
    map: MapSettings = Field(default_factory=MapSettings)
    geo: GeoSettings = Field(default_factory=GeoSettings)
    mqtt: MQTTSettings = Field(default_factory=MQTTSettings)
    webhooks: WebhookSettings = Field(default_factory=WebhookSettings)
    clips: ClipSettings = Field(default_factory=ClipSettings)
    loiter_on_threat: LoiterOnThreatSettings = Field(default_factory=LoiterOnThreatSettings)

    @field_validator("http", "udp")
    @classmethod
    def _check_hostport(cls, v: str) -> str:
        parse_hostport(v)
        return v

    @property
    def http_address(self) -> tuple[str, int]:
        return parse_hostport(self.http)

    @property
    def udp_address(self) -> tuple[str, int]:
        return parse_hostport(self.udp)

    @property
    def db_url(self) -> str:
        """The SQLAlchemy URL actually used (with the password of ``database_password_file``)."""
        if not self.database_url:
            return f"sqlite:///{(self.data_dir / 'gcs.db').resolve()}"
        if self.database_password_file is None:
            return self.database_url
        from sqlalchemy.engine import make_url

        try:
            password = Path(self.database_password_file).read_text().strip()
        except OSError as exc:
            raise ValueError(f"{self.database_password_file}: cannot read the database password ({exc})") from exc
        return make_url(self.database_url).set(password=password).render_as_string(hide_password=False)

    @property
    def snapshot_dir(self) -> Path:
        return self.data_dir / "snapshots"

    @property
    def clip_dir(self) -> Path:
        return self.data_dir / "clips"

    @property
    def spool_dir(self) -> Path:
        return self.data_dir / "spool"


def load_settings(config_file: str | Path | None = None, **overrides: Any) -> GCSSettings:
    """Defaults < config file (JSON) < environment < ``overrides`` (values that are not None).

    Raises ValueError naming the file when the config file cannot be read or is invalid.
    """
    config_file = config_file or os.environ.get("GCS_CONFIG")
    file_values: dict[str, Any] = {}
    if config_file:
        path = Path(config_file)
        try:
            file_values = json.loads(path.read_text())
        except (OSError, json.JSONDecodeError) as exc:
            raise ValueError(f"{path}: cannot read ground station config ({exc})") from exc
        if not isinstance(file_values, dict):
            raise ValueError(f"{path}: ground station config must be a JSON object")
    env = GCSSettings().model_dump(exclude_unset=True)
    merged = deep_merge(file_values, env)
    merged = deep_merge(merged, {k: v for k, v in overrides.items() if v is not None})
    return GCSSettings.model_validate(merged)

