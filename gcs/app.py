"""The ground station server: the FastAPI app factory.

One process runs UDP ingest (``gcs.ingest``), interference detection and alert tracking
(:class:`gcs.station.GroundStation`), the database writer and the REST API under ``/api/v1``
(docs/api.md; one router per resource in :mod:`gcs.api`, every route with its response model,
:mod:`gcs.api.schemas`), plus the operators' dashboard at ``/`` when ``gcs.web`` is installed.
``python -m gcs serve`` is :mod:`gcs.serve`.

Authentication is one dependency, :func:`gcs.auth.deps.require`, asking the backend in
``app.state.auth``: ``--open`` installs :class:`~gcs.api.deps.OpenAuth` (everyone is an operator,
logged as a warning); otherwise :mod:`gcs.auth` (operator accounts with roles, session cookies,
scoped API tokens, static tokens; :func:`gcs.auth.install_auth`), whose gate leaves nothing but
``/healthz`` and the login form open to anonymous callers and audits every state change.
Start-up and shutdown are the ordered steps of :class:`gcs.api.lifecycle.Lifecycle`.

Errors are RFC 7807 ``application/problem+json`` (:mod:`gcs.api.problems`); bad input is a 4xx,
never a 500.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import os
import threading
from collections.abc import Callable
from pathlib import Path
from typing import Any

from fastapi import APIRouter, FastAPI

from gcs.api import admin, alerts, events, flights, ops, vehicles
from gcs.api import auth as auth_api
from gcs.api.deps import Admin, AuthBackend, OpenAuth, Operator, Principal, Viewer, session
from gcs.api.events import last_event_id
from gcs.api.lifecycle import Lifecycle
from gcs.api.problems import Problem, install_problem_handlers, problem_response
from gcs.auth.deps import require
from gcs.auth.routes import form_router
from gcs.config import GCSSettings
from gcs.db.engine import make_engine, upgrade
from gcs.events import EventBus
from gcs.metrics import Registry
from gcs.station import GroundStation

__all__ = ["API", "ROUTERS", "Admin", "AuthBackend", "OpenAuth", "Operator", "Principal", "Problem", "Viewer",
           "create_app", "last_event_id", "problem_response", "require", "serve_main", "session"]

log = logging.getLogger(__name__)

API = "/api/v1"
_session = session  # the name other modules used before gcs.api.deps

#: every router of the app, in this order (add a feature's router here or with one
#: ``app.include_router`` line in :func:`create_app`)
ROUTERS: list[APIRouter] = [alerts.router, vehicles.router, flights.router, events.router, ops.router,
                            auth_api.router, admin.router, form_router, ops.root_router]

ReceiverFactory = Callable[[GCSSettings, GroundStation], Any]


def default_receiver(settings: GCSSettings, station: GroundStation) -> Any:
    """Start the UDP receiver of ``gcs.ingest`` (its own event-loop thread) feeding ``station.submit``.

    The keyring is the live one of the app (``station.keyring``, :func:`gcs.auth.live_keyring`):
    ``--key-file`` plus the admin-issued keys in ``DATA_DIR/vehicle-keys``, reloaded without a
    restart. With no key at all and not ``--insecure`` the receiver still runs and refuses every
    datagram until an admin issues a key (logged).
    """
    from gcs.ingest import start_receiver_thread

    host, port = settings.udp_address
    keyring = getattr(station, "keyring", None)
    if keyring is None:
        from gcs.auth import live_keyring

        keyring = live_keyring(settings)
    if not len(keyring) and not settings.insecure_link:
        log.warning("no vehicle keys yet (--key-file, or issue one: python -m gcs keys issue VEHICLE --out FILE): "
                    "every datagram is refused until a key exists")
    return start_receiver_thread(host, port, keyring, on_frame=station.submit, insecure=settings.insecure_link)


def create_app(settings: GCSSettings | None = None, *, receiver_factory: ReceiverFactory | None = default_receiver,
               station: GroundStation | None = None, dashboard: bool | None = None) -> FastAPI:
    """The ground station app. Storage is opened (and migrated) here; the station, receiver, 3D
    view and retention start with the app, in that order, and stop in the reverse order.

    ``receiver_factory(settings, station)`` starts the UDP link and returns its handle (with
    ``stats()``, ``send_command()``, ``stop()``); None runs without UDP (tests feed
    ``app.state.station.submit`` directly). ``station``: an already built station (tests).
    """
    settings = settings or GCSSettings()
    life = Lifecycle()
    app = FastAPI(title="Pipeline surveillance ground station", version="1.0", lifespan=life.lifespan,
                  openapi_url=f"{API}/openapi.json", docs_url=None, redoc_url=None,
                  description="Third-party interference alerts, vehicles and flights (docs/api.md).")
    app.state.lifecycle = life
    station = _open_station(app, settings, station)
    from gcs.auth import install_auth, install_retention, live_keyring

    keyring = live_keyring(settings)
    station.keyring = keyring  # type: ignore[attr-defined]  # the receiver's (default_receiver)
    app.state.keyring = keyring
    if settings.open:
        log.warning("--open: operator authentication is OFF (lab use only)")
        app.state.auth = OpenAuth()
    install_problem_handlers(app)
    install_auth(app, settings, keyring)
    for router in ROUTERS:
        app.include_router(router)
    from gcs.api.geo import router as geo_router  # routes, patrol record, reports (issue #16)

    app.include_router(geo_router)
    from gcs.api.tiles import router as tiles_router  # offline basemap tiles (issue #16)

    app.include_router(tiles_router)
    from gcs.api.webhooks import router as webhooks_router  # admin webhooks (issue #17)
    from gcs.publish import install_publish

    app.include_router(webhooks_router)
    from gcs.api.link_rejects import router as link_rejects_router  # refused datagrams per source (issue #20)

    app.include_router(link_rejects_router)
    from gcs.api import clips as clips_api  # evidence clips, permitted-works zones, loiter on threat (issue #17)
    from gcs.api import loiter as loiter_api
    from gcs.api import zones as zones_api

    for router in (clips_api.router, zones_api.router, loiter_api.router):
        app.include_router(router)
    install_publish(app, settings)
    _add_station_steps(app, settings, receiver_factory)
    if settings.dashboard if dashboard is None else dashboard:
        _mount_dashboard(app, settings)
    install_retention(app, settings, keyring)
    _install_http_guards(app, settings)
    return app


def _open_station(app: FastAPI, settings: GCSSettings, station: GroundStation | None) -> GroundStation:
    """Data directory, database (migrated), event bus, metrics and the station on ``app.state``."""
    metrics_reg = station.metrics if station is not None else Registry()
    bus = station.bus if station is not None else EventBus(settings.events.ring, settings.events.subscriber_queue)
    private_data_dir(settings)
    engine = station.engine if station is not None else make_engine(
        settings.db_url, settings.db.busy_timeout_ms, settings.db.sqlite_synchronous)
    upgrade(engine)
    if station is None:
        station = GroundStation(settings, engine, bus=bus, metrics=metrics_reg)
        station.fallback_mission, station.fallback_camera = _fallbacks(settings)
    app.state.settings = settings
    app.state.engine = engine
    app.state.bus = bus
    app.state.metrics = metrics_reg
    app.state.station = station
    app.state.stopping = threading.Event()
    return station


def _add_station_steps(app: FastAPI, settings: GCSSettings, receiver_factory: ReceiverFactory | None) -> None:
    """Lifecycle steps: the station's workers, the UDP receiver, the "ready" line; on shutdown the
    stream endpoints are told to stop first (``app.state.stopping``), the event bus is closed last."""
    st: GroundStation = app.state.station
    bus: EventBus = app.state.bus

    async def start_receiver() -> None:
        if receiver_factory is not None and st.receiver is None:
            st.receiver = await asyncio.to_thread(receiver_factory, settings, st)

    async def stop_receiver() -> None:
        rx, st.receiver = st.receiver, None
        if rx is not None and hasattr(rx, "stop"):
            try:
                await asyncio.to_thread(rx.stop)
            except Exception:  # noqa: BLE001
                log.exception("receiver stop failed")

    def ready() -> None:
        udp = "{}:{}".format(*settings.udp_address) if st.receiver is not None else "off"
        log.info("ground station ready: http://%s:%d%s, UDP %s, data %s", *settings.http_address, API, udp,
                 settings.data_dir)

    async def stop_station() -> None:
        await asyncio.to_thread(st.stop)
        bus.close()
        log.info("ground station stopped")

    life = Lifecycle.of(app)
    life.add("station workers and event bus", st.start, stop_station)
    life.add("UDP receiver", start_receiver, stop_receiver)
    life.add("ready; streams stop first on shutdown", ready, app.state.stopping.set)


def _mount_dashboard(app: FastAPI, settings: GCSSettings) -> None:
    """The dashboard (:func:`gcs.web.mount_dashboard`) when installed; the 3D view on loopback
    unless ``--open`` (:func:`gcs.auth.safe_viz3d_address`)."""
    from gcs.auth import safe_viz3d_address

    try:
        from gcs.web import mount_dashboard
    except ImportError as exc:
        log.info("dashboard not installed (%s)", exc)
        return
    try:
        viz3d = settings.viz3d if settings.viz3d is not None else os.environ.get("GCS_VIZ3D")
        mount_dashboard(app, viz3d=safe_viz3d_address(viz3d, settings.open))
    except RuntimeError as exc:
        log.error("dashboard not served: %s", exc)


def _install_http_guards(app: FastAPI, settings: GCSSettings) -> None:
    """The API reference page (vendored Swagger UI, :func:`gcs.web.mount_api_docs`), then the
    outermost middlewares: security headers on every response and the body limit (before
    anything reads a body; :mod:`gcs.auth.guards`)."""
    from gcs.auth.guards import BodyLimit, SecurityHeaders

    try:
        from gcs.web import mount_api_docs
    except ImportError as exc:
        log.info("API reference page not served (%s)", exc)
    else:
        mount_api_docs(app, f"{API}/docs", f"{API}/openapi.json")
    app.add_middleware(SecurityHeaders)
    from gcs.api.geo import upload_limits

    app.add_middleware(BodyLimit, max_bytes=settings.max_body_bytes, metrics=app.state.metrics,
                       overrides=upload_limits(settings))  # only POST /api/v1/routes: a bounded route file


def private_data_dir(settings: GCSSettings) -> None:
    """``DATA_DIR`` and ``DATA_DIR/snapshots`` mode 0700, the SQLite database (and its -wal/-shm)
    0600, whatever the umask: snapshots, tokens, keys and the database are nobody else's to read.
    The database file is created 0600 before SQLite opens it (SQLite gives -wal/-shm the mode
    of the database file)."""
    for d in (Path(settings.data_dir), Path(settings.snapshot_dir)):
        d.mkdir(parents=True, exist_ok=True, mode=0o700)
        os.chmod(d, 0o700)
    if settings.database_url:
        return
    db = Path(settings.data_dir) / "gcs.db"
    os.close(os.open(db, os.O_WRONLY | os.O_CREAT, 0o600))
    for f in (db, db.with_name("gcs.db-wal"), db.with_name("gcs.db-shm"), db.with_name("gcs.db-journal")):
        with contextlib.suppress(FileNotFoundError):
            os.chmod(f, 0o600)


def _fallbacks(settings: GCSSettings) -> tuple[Any, Any]:
    mission = camera = None
    if settings.mission_file is not None:
        from onboard.mission import load_mission

        mission = load_mission(settings.mission_file)
    if settings.camera_file is not None:
        from onboard.camera import load_camera

        camera = load_camera(settings.camera_file)
    return mission, camera


def serve_main(argv: list[str] | None = None) -> int:
    """``python -m gcs serve`` (:func:`gcs.serve.serve_main`)."""
    from gcs.serve import serve_main as main

    return main(argv)
