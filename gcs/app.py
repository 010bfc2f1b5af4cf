"""The ground station server: FastAPI app factory and ``python -m gcs serve``.

One process runs UDP ingest (``gcs.ingest``), interference detection and alert tracking
(:class:`gcs.station.GroundStation`), the database writer and the REST API under ``/api/v1``
(docs/api.md), plus the operators' dashboard at ``/`` when ``gcs.web`` is installed.

Authentication is one dependency, :func:`require`, asking the backend in ``app.state.auth``
(:class:`AuthBackend`): ``--open`` installs :class:`OpenAuth` (everyone is an operator, logged as
a warning); otherwise :mod:`gcs.auth` (operator accounts with roles, session cookies, scoped API
tokens, static tokens; :func:`gcs.auth.install_auth`), whose gate leaves nothing but ``/healthz``
and the login form open to anonymous callers and audits every state change. Vehicle link keys
come from ``--key-file`` plus ``DATA_DIR/vehicle-keys`` (issued by admins, reloaded live), and
retention (:mod:`gcs.retention`) runs with the app.

Errors are RFC 7807 ``application/problem+json``; bad input is a 4xx, never a 500.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import logging
import math
import os
import secrets
import signal
import sys
import threading
import time
from collections.abc import AsyncIterator, Callable, Iterator
from contextlib import asynccontextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal, Protocol

import uvicorn
from fastapi import APIRouter, Depends, FastAPI, Query, Request, WebSocket, WebSocketDisconnect
from fastapi import Path as FastAPIPath
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse, Response, StreamingResponse
from pydantic import BaseModel, Field
from sqlalchemy import func, select
from sqlalchemy.orm import Session
from starlette.exceptions import HTTPException as StarletteHTTPException

from gcs.api import clips as clips_api
from gcs.api import loiter as loiter_api
from gcs.api import zones as zones_api
from gcs.config import GCSSettings, load_settings, parse_hostport
from gcs.db import queries as q
from gcs.db.engine import make_engine, upgrade
from gcs.db.models import Alert, Flight, Vehicle
from gcs.events import EventBus
from gcs.metrics import Registry
from gcs.station import GroundStation

__all__ = ["AuthBackend", "OpenAuth", "Principal", "TokenAuth", "create_app", "require", "serve_main"]

log = logging.getLogger(__name__)

API = "/api/v1"
ROLES = ("viewer", "operator", "admin")


# =================================================================== problems
class Problem(Exception):  # noqa: N818 - RFC 7807 name
    """An RFC 7807 problem: raise it from any route."""

    def __init__(self, status: int, detail: str, title: str | None = None, errors: list[dict] | None = None,
                 headers: dict[str, str] | None = None):
        super().__init__(detail)
        self.status = status
        self.detail = detail
        self.title = title
        self.errors = errors
        self.headers = headers


_TITLES = {400: "Bad Request", 401: "Unauthorized", 403: "Forbidden", 404: "Not Found", 405: "Method Not Allowed",
           409: "Conflict", 413: "Content Too Large", 415: "Unsupported Media Type", 422: "Unprocessable Content",
           429: "Too Many Requests", 500: "Internal Server Error", 503: "Service Unavailable"}


def problem_response(request: Request, status: int, detail: str, title: str | None = None,
                     errors: list[dict] | None = None, headers: dict[str, str] | None = None) -> JSONResponse:
    body: dict[str, Any] = {"type": "about:blank", "title": title or _TITLES.get(status, "Error"), "status": status,
                            "detail": detail, "instance": request.url.path}
    if errors:
        body["errors"] = errors
    return JSONResponse(body, status_code=status, media_type="application/problem+json", headers=headers)


def _jsonable_errors(errors: list[dict]) -> list[dict]:
    out = []
    for e in errors:
        out.append({"loc": [str(x) for x in e.get("loc", ())], "msg": str(e.get("msg", "")),
                    "type": str(e.get("type", ""))})
    return out


def install_problem_handlers(app: FastAPI) -> None:
    @app.exception_handler(Problem)
    async def _problem(request: Request, exc: Problem) -> JSONResponse:
        return problem_response(request, exc.status, exc.detail, exc.title, exc.errors, exc.headers)

    @app.exception_handler(RequestValidationError)
    async def _validation(request: Request, exc: RequestValidationError) -> JSONResponse:
        errors = _jsonable_errors(list(exc.errors()))
        detail = "; ".join(f"{'.'.join(e['loc'])}: {e['msg']}" for e in errors) or "invalid request"
        return problem_response(request, 422, detail, errors=errors)

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
        return problem_response(request, exc.status_code, str(exc.detail), headers=getattr(exc, "headers", None))

    @app.exception_handler(Exception)
    async def _unexpected(request: Request, exc: Exception) -> JSONResponse:
        log.exception("unhandled error on %s %s", request.method, request.url.path)
        return problem_response(request, 500, "internal error (logged)")


# ======================================================================= auth
@dataclass(frozen=True)
class Principal:
    """Who is calling: ``name`` (audit trail) and ``roles``."""

    name: str
    roles: frozenset[str]

    def has(self, role: str) -> bool:
        return role in self.roles or "admin" in self.roles


class AuthBackend(Protocol):
    """Authenticates a request (HTTP or WebSocket); None = not authenticated."""

    def authenticate(self, request: Request | WebSocket) -> Principal | None: ...


class OpenAuth:
    """``--open``: no operator authentication; every caller is ``anonymous`` with all roles."""

    def authenticate(self, request: Request | WebSocket) -> Principal | None:
        return Principal("anonymous", frozenset(ROLES))


class TokenAuth:
    """Static bearer tokens: ``Authorization: Bearer T`` (or ``?token=T`` on the event stream only,
    for that request; never a cookie scripts could read).

    Tokens come from a file of ``token role [name]`` lines (``#`` comments). Without a file,
    one admin token is created in ``DATA_DIR/api-token`` (mode 0600) on first start.
    """

    def __init__(self, tokens: dict[str, Principal]):
        self.tokens = tokens

    @classmethod
    def from_settings(cls, settings: GCSSettings) -> TokenAuth:
        path = settings.api_tokens_file
        if path is None:
            path = settings.data_dir / "api-token"
            if not path.is_file():
                path.parent.mkdir(parents=True, exist_ok=True)
                fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
                with os.fdopen(fd, "w") as f:
                    f.write(f"{secrets.token_urlsafe(32)} admin admin\n")
                log.warning("created an admin API token in %s", path)
        tokens: dict[str, Principal] = {}
        try:
            lines = Path(path).read_text().splitlines()
        except OSError as exc:
            raise ValueError(f"{path}: cannot read API tokens ({exc})") from exc
        for lineno, line in enumerate(lines, 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            parts = line.split()
            if len(parts) < 2 or parts[1] not in ROLES:
                raise ValueError(f"{path}:{lineno}: expected 'token role [name]' with role in {', '.join(ROLES)}")
            tokens[parts[0]] = Principal(parts[2] if len(parts) > 2 else f"token-{lineno}", frozenset({parts[1]}))
        log.info("API authentication: %d bearer token(s) from %s", len(tokens), path)
        return cls(tokens)

    def authenticate(self, request: Request | WebSocket) -> Principal | None:
        token = None
        auth = request.headers.get("authorization", "")
        if auth.lower().startswith("bearer "):
            token = auth[7:].strip()
        if not token and request.url.path in (f"{API}/events", f"{API}/ws"):
            token = request.query_params.get("token")
        if not token:
            return None
        for known, principal in self.tokens.items():
            if secrets.compare_digest(known, token):
                return principal
        return None


def require(role: str = "viewer") -> Callable[[Request], Principal]:
    """FastAPI dependency: the caller's :class:`Principal`, 401/403 problem otherwise."""

    def dependency(request: Request) -> Principal:
        backend: AuthBackend = request.app.state.auth
        principal = backend.authenticate(request)
        if principal is None:
            raise Problem(401, "authentication required (Authorization: Bearer TOKEN)",
                          headers={"WWW-Authenticate": "Bearer"})
        if not principal.has(role):
            raise Problem(403, f"{principal.name} lacks the {role!r} role")
        request.state.principal = principal
        return principal

    return dependency


Viewer = Annotated[Principal, Depends(require("viewer"))]
Operator = Annotated[Principal, Depends(require("operator"))]


# ===================================================================== models
#: row ids fit a signed 64-bit integer (SQLite INTEGER, PostgreSQL BIGINT): larger ones are a 422, not a 500
MAX_ID = 2**63 - 1
RowId = Annotated[int, FastAPIPath(ge=1, le=MAX_ID)]

class AlertPatch(BaseModel):
    """Body of ``PATCH /alerts/{id}``."""

    model_config = {"extra": "forbid"}

    status: Literal["new", "acknowledged", "dismissed", "resolved"] | None = None
    note: str | None = Field(None, max_length=2000)


class CommandBody(BaseModel):
    """Body of ``POST /vehicles/{id}/commands``."""

    model_config = {"extra": "forbid"}

    command: Literal["loiter", "resume", "rtl", "offset", "set_offset", "set_stream"]
    args: dict[str, Any] = Field(default_factory=dict)


# ==================================================================== helpers
def _parse_pair(value: str | None, name: str) -> tuple[float, float] | None:
    if value is None:
        return None
    try:
        a, b = (float(x) for x in value.split(","))
    except ValueError as exc:
        raise Problem(422, f"{name}: expected LAT,LON", errors=[{"loc": ["query", name], "msg": "expected LAT,LON",
                                                                 "type": "value_error"}]) from exc
    if not (math.isfinite(a) and math.isfinite(b)):
        raise Problem(422, f"{name}: not finite")
    return a, b


def _parse_bbox(value: str | None) -> tuple[float, float, float, float] | None:
    if value is None:
        return None
    try:
        vals = tuple(float(x) for x in value.split(","))
        if len(vals) != 4 or not all(math.isfinite(v) for v in vals):
            raise ValueError
    except ValueError as exc:
        raise Problem(422, "bbox: expected MIN_LON,MIN_LAT,MAX_LON,MAX_LAT",
                      errors=[{"loc": ["query", "bbox"], "msg": "expected 4 numbers", "type": "value_error"}]) from exc
    return vals  # type: ignore[return-value]


def _parse_t(value: str | None, name: str) -> float | None:
    try:
        return q.parse_time(value)
    except ValueError as exc:
        raise Problem(422, f"{name}: {exc}", errors=[{"loc": ["query", name], "msg": str(exc),
                                                      "type": "value_error"}]) from exc


def alert_filter(
    since: Annotated[str | None, Query(description="ISO 8601 or Unix seconds")] = None,
    until: Annotated[str | None, Query(description="ISO 8601 or Unix seconds")] = None,
    classes: Annotated[list[str] | None, Query(alias="class", max_length=32)] = None,
    status: Annotated[list[Literal["new", "acknowledged", "dismissed", "resolved"]] | None, Query()] = None,
    vehicle: Annotated[str | None, Query(max_length=64)] = None,
    flight: Annotated[int | None, Query(ge=1, le=MAX_ID)] = None,
    min_score: Annotated[float | None, Query(ge=0, le=1)] = None,
    active: bool | None = None,
    near: Annotated[str | None, Query(description="LAT,LON")] = None,
    radius_m: Annotated[float, Query(gt=0, le=1e7)] = 100.0,
    bbox: Annotated[str | None, Query(description="MIN_LON,MIN_LAT,MAX_LON,MAX_LAT")] = None,
    sort: Annotated[Literal["first_seen", "-first_seen", "last_seen", "-last_seen", "score_max", "-score_max",
                            "distance_to_pipeline", "-distance_to_pipeline", "id", "-id"], Query()] = "-first_seen",
    limit: Annotated[int, Query(ge=1, le=1000)] = 100,
    offset: Annotated[int, Query(ge=0, le=10_000_000)] = 0,
) -> q.AlertFilter:
    flt = q.AlertFilter(
        since=_parse_t(since, "since"), until=_parse_t(until, "until"), classes=list(classes or []),
        statuses=list(status or []), vehicle=vehicle, flight=flight, min_score=min_score, active=active,
        near=_parse_pair(near, "near"), radius_m=radius_m, bbox=_parse_bbox(bbox), sort=sort, limit=limit,
        offset=offset,
    )
    try:
        flt.validate()
    except ValueError as exc:
        raise Problem(422, str(exc)) from exc
    return flt


Filter = Annotated[q.AlertFilter, Depends(alert_filter)]


def _session(request: Request) -> Session:
    return Session(request.app.state.engine, expire_on_commit=False)


def _station(request: Request) -> GroundStation:
    return request.app.state.station


# ==================================================================== routes
def build_router() -> APIRouter:
    r = APIRouter(prefix=API)

    # ------------------------------------------------------------- alerts
    @r.get("/alerts", tags=["alerts"], summary="List alerts (filters, pagination, sort)")
    def list_alerts(request: Request, _: Viewer, flt: Filter) -> dict[str, Any]:
        with _session(request) as s:
            rows, total = q.list_alerts(s, flt)
            return {"items": [q.alert_to_dict(a) for a in rows], "total": total, "limit": flt.limit,
                    "offset": flt.offset}

    @r.get("/alerts/export", tags=["alerts"], summary="Export alerts as CSV, GeoJSON or JSON (streamed)")
    def export_alerts(
        request: Request, _: Viewer, flt: Filter,
        format: Literal["csv", "geojson", "json"] = "csv",  # noqa: A002 - the documented parameter name
        limit: Annotated[int | None, Query(ge=1, le=10_000_000)] = None,
    ) -> StreamingResponse:
        flt.limit = limit
        engine = request.app.state.engine

        def rows() -> Any:
            with Session(engine) as s:
                gen = {"csv": q.export_csv, "geojson": q.export_geojson, "json": q.export_json}[format]
                yield from gen(q.iter_alerts(s, flt))

        media = {"csv": "text/csv; charset=utf-8", "geojson": "application/geo+json", "json": "application/json"}[format]
        stamp = time.strftime("%Y%m%dT%H%M%SZ", time.gmtime())
        ext = {"csv": "csv", "geojson": "geojson", "json": "json"}[format]
        return StreamingResponse(rows(), media_type=media,
                                 headers={"Content-Disposition": f'attachment; filename="alerts-{stamp}.{ext}"'})

    @r.get("/alerts/{alert_id}", tags=["alerts"], summary="One alert")
    def get_alert(request: Request, alert_id: RowId, _: Viewer) -> dict[str, Any]:
        with _session(request) as s:
            a = s.get(Alert, alert_id)
            if a is None:
                raise Problem(404, f"alert {alert_id} not found")
            return q.alert_to_dict(a)

    @r.get("/alerts/{alert_id}/history", tags=["alerts"], summary="Status changes and sampled observations")
    def alert_history(request: Request, alert_id: RowId, _: Viewer) -> dict[str, Any]:
        with _session(request) as s:
            try:
                return q.alert_history(s, alert_id)
            except q.NotFound as exc:
                raise Problem(404, str(exc)) from exc

    def _image(request: Request, alert_id: int, column: str) -> FileResponse:
        with _session(request) as s:
            a = s.get(Alert, alert_id)
            if a is None:
                raise Problem(404, f"alert {alert_id} not found")
            rel = getattr(a, column)
        if not rel:
            raise Problem(404, f"alert {alert_id} has no snapshot")
        path = snapshot_file(request.app.state.settings, rel)
        if path is None:
            raise Problem(404, f"alert {alert_id}: snapshot file missing")
        return FileResponse(path, media_type="image/jpeg", headers={"Cache-Control": "no-cache"})

    @r.get("/alerts/{alert_id}/snapshot.jpg", tags=["alerts"], summary="Best snapshot (JPEG)",
           response_class=FileResponse)
    def alert_snapshot(request: Request, alert_id: RowId, _: Viewer) -> FileResponse:
        return _image(request, alert_id, "snapshot_path")

    @r.get("/alerts/{alert_id}/thumbnail.jpg", tags=["alerts"], summary="Thumbnail (JPEG)",
           response_class=FileResponse)
    def alert_thumbnail(request: Request, alert_id: RowId, _: Viewer) -> FileResponse:
        return _image(request, alert_id, "thumbnail_path")

    @r.patch("/alerts/{alert_id}", tags=["alerts"], summary="Change status and/or add a note (audited)")
    def patch_alert(request: Request, alert_id: RowId, body: AlertPatch, who: Operator) -> dict[str, Any]:
        with _session(request) as s:
            try:
                a, change = q.change_status(s, alert_id, body.status, body.note, who.name)
            except q.NotFound as exc:
                raise Problem(404, str(exc)) from exc
            except q.Conflict as exc:
                raise Problem(409, str(exc)) from exc
            data = q.alert_to_dict(a)
            request.app.state.bus.publish("alert.status", {"alert": data, "change": q.change_to_dict(change)})
            return data

    # ----------------------------------------------------------- vehicles
    def _vehicle_dict(request: Request, v: Vehicle | None, vid: str, detail: bool) -> dict[str, Any]:
        st = _station(request).vehicle(vid)
        d: dict[str, Any] = {"id": vid, "name": v.name if v else None, "online": bool(st and st.online),
                             "first_seen": q.iso(v.first_seen) if v else None,
                             "last_seen": q.iso(st.last_seen_wall if st else (v.last_seen if v else None)),
                             "flight_id": st.flight_id if st else None,
                             "telemetry": (st.telemetry if st and st.telemetry else (v.last_telemetry if v else None)),
                             "fps": round(st.fps, 2) if st else None,
                             "latency_ms": None if not st or st.latency_ms is None else round(st.latency_ms, 1)}
        if detail:
            d["navigator"] = st.navigator if st else None
            link = st.link if st and st.link else None
            if link is None:
                with _session(request) as s:
                    link = q.last_link_stats(s, vid)
            d["link"] = link
            d["frames"] = st.frames if st else None
            d["detect_ms"] = None if not st or st.detect_ms is None else round(st.detect_ms, 2)
            d["active_alerts"] = len(st.tracker.active) if st and st.tracker else 0
        from gcs.station import _jsonable

        return _jsonable(d)

    @r.get("/vehicles", tags=["vehicles"], summary="Known vehicles")
    def list_vehicles(request: Request, _: Viewer) -> list[dict[str, Any]]:
        with _session(request) as s:
            rows = {v.id: v for v in s.execute(select(Vehicle).order_by(Vehicle.id)).scalars()}
        ids = sorted(set(rows) | set(_station(request).vehicles))
        return [_vehicle_dict(request, rows.get(i), i, False) for i in ids]

    @r.get("/vehicles/{vehicle_id}", tags=["vehicles"], summary="One vehicle: telemetry and link statistics")
    def get_vehicle(request: Request, vehicle_id: str, _: Viewer) -> dict[str, Any]:
        with _session(request) as s:
            v = s.get(Vehicle, vehicle_id)
        if v is None and _station(request).vehicle(vehicle_id) is None:
            raise Problem(404, f"vehicle {vehicle_id!r} not found")
        return _vehicle_dict(request, v, vehicle_id, True)

    @r.get("/vehicles/{vehicle_id}/frame.jpg", tags=["vehicles"], summary="Latest RGB frame",
           response_class=Response)
    def vehicle_frame(request: Request, vehicle_id: str, _: Viewer) -> Response:
        data = _station(request).latest_jpeg(vehicle_id)
        if data is None:
            raise Problem(404, f"no frame from vehicle {vehicle_id!r} yet")
        return Response(data, media_type="image/jpeg", headers={"Cache-Control": "no-store"})

    @r.get("/vehicles/{vehicle_id}/depth.jpg", tags=["vehicles"], summary="Latest depth frame, colour-mapped",
           response_class=Response)
    def vehicle_depth(request: Request, vehicle_id: str, _: Viewer) -> Response:
        data = _station(request).latest_depth_jpeg(vehicle_id)
        if data is None:
            raise Problem(404, f"no depth frame from vehicle {vehicle_id!r} yet")
        return Response(data, media_type="image/jpeg", headers={"Cache-Control": "no-store"})

    @r.get("/vehicles/{vehicle_id}/route", tags=["vehicles"], summary="Accumulated pipeline route and UAV track")
    def vehicle_route(request: Request, vehicle_id: str, _: Viewer) -> dict[str, Any]:
        route = _station(request).route(vehicle_id)
        if route is None:
            raise Problem(404, f"vehicle {vehicle_id!r} has not flown since the server started")
        return route

    @r.post("/vehicles/{vehicle_id}/commands", tags=["vehicles"], status_code=202,
            summary="Send a command over the link (ack arrives as a command.ack event)")
    def vehicle_command(request: Request, vehicle_id: str, body: CommandBody, who: Operator) -> dict[str, Any]:
        station = _station(request)
        st = station.vehicle(vehicle_id)
        if st is None:
            with _session(request) as s:
                if s.get(Vehicle, vehicle_id) is None:
                    raise Problem(404, f"vehicle {vehicle_id!r} not found")
            raise Problem(409, f"vehicle {vehicle_id!r} has not been heard from since the server started")
        rx = station.receiver
        if rx is None or not hasattr(rx, "send_command"):
            raise Problem(503, "no link receiver running")
        if not st.online:
            raise Problem(409, f"vehicle {vehicle_id!r} is offline")
        cmd = "set_offset" if body.command == "offset" else body.command
        params = dict(body.args)
        if cmd == "set_offset" and "metres" in params and "offset_m" not in params:
            params["offset_m"] = params.pop("metres")
        bus = request.app.state.bus
        request_id = secrets.token_hex(8)

        def on_ack(ack: Any) -> None:
            result = getattr(ack, "result", ack)
            bus.publish("command.ack", {"vehicle_id": vehicle_id, "request_id": request_id,
                                        "command_id": getattr(ack, "command_id", None), "command": cmd,
                                        "result": getattr(result, "name", str(result)).lower(),
                                        "message": getattr(ack, "message", None),
                                        "rtt_ms": getattr(ack, "rtt_ms", None)})

        try:
            command_id = _send_command(rx, vehicle_id, cmd, params, on_ack)
        except ValueError as exc:
            raise Problem(422, str(exc)) from exc
        except (OSError, RuntimeError) as exc:
            raise Problem(503, f"command not sent: {exc}") from exc
        log.info("operator %s sent %s %s to %s", who.name, cmd, params, vehicle_id)
        return {"request_id": request_id, "command_id": command_id, "command": cmd, "args": params, "status": "sent"}

    # ------------------------------------------------------------ flights
    @r.get("/flights", tags=["flights"], summary="Flights, newest first")
    def list_flights(request: Request, _: Viewer, vehicle: Annotated[str | None, Query(max_length=64)] = None,
                     limit: Annotated[int, Query(ge=1, le=1000)] = 100,
                     offset: Annotated[int, Query(ge=0, le=10_000_000)] = 0) -> dict[str, Any]:
        with _session(request) as s:
            stmt = select(Flight)
            if vehicle is not None:
                stmt = stmt.where(Flight.vehicle_id == vehicle)
            total = s.execute(select(func.count()).select_from(stmt.subquery())).scalar_one()
            rows = list(s.execute(stmt.order_by(Flight.started_at.desc(), Flight.id.desc())
                                  .offset(offset).limit(limit)).scalars())
            counts = dict(s.execute(select(Alert.flight_id, func.count()).where(
                Alert.flight_id.in_([f.id for f in rows])).group_by(Alert.flight_id)).all()) if rows else {}
            return {"items": [q.flight_to_dict(f, counts.get(f.id, 0)) for f in rows], "total": total,
                    "limit": limit, "offset": offset}

    @r.get("/flights/{flight_id}", tags=["flights"], summary="One flight")
    def get_flight(request: Request, flight_id: RowId, _: Viewer) -> dict[str, Any]:
        with _session(request) as s:
            f = s.get(Flight, flight_id)
            if f is None:
                raise Problem(404, f"flight {flight_id} not found")
            n = s.execute(select(func.count()).select_from(Alert).where(Alert.flight_id == flight_id)).scalar_one()
            return q.flight_to_dict(f, n)

    # ------------------------------------------------------------- events
    @r.get("/events", tags=["events"], summary="Server-Sent Events stream (docs/api.md)",
           response_class=StreamingResponse)
    async def events(request: Request, _: Viewer, types: Annotated[str | None, Query(max_length=500)] = None) \
            -> StreamingResponse:
        bus: EventBus = request.app.state.bus
        prefixes = [t.strip() for t in types.split(",") if t.strip()] if types else None
        after = last_event_id(request.headers.get("last-event-id"))
        sub = bus.subscribe(prefixes, loop=asyncio.get_running_loop(), after_id=after)
        stopping: threading.Event = request.app.state.stopping

        async def stream() -> AsyncIterator[str]:
            try:
                yield "retry: 2000\n\n"
                last_beat = time.monotonic()
                while not stopping.is_set():
                    ev = await sub.aget(timeout=1.0)
                    if ev is not None:
                        yield ev.sse()
                        continue
                    if await request.is_disconnected():
                        break
                    if time.monotonic() - last_beat >= 15.0:
                        last_beat = time.monotonic()
                        yield ": keep-alive\n\n"
            finally:
                sub.close()

        return StreamingResponse(stream(), media_type="text/event-stream",
                                 headers={"Cache-Control": "no-cache", "X-Accel-Buffering": "no"})

    @r.websocket("/ws")
    async def ws_events(websocket: WebSocket) -> None:
        principal = websocket.app.state.auth.authenticate(websocket)
        if principal is None:
            await websocket.close(code=4401, reason="authentication required")
            return
        await websocket.accept()
        types = websocket.query_params.get("types")
        prefixes = [t.strip() for t in types.split(",") if t.strip()] if types else None
        sub = websocket.app.state.bus.subscribe(prefixes, loop=asyncio.get_running_loop())
        stopping: threading.Event = websocket.app.state.stopping
        try:
            while not stopping.is_set():
                ev = await sub.aget(timeout=1.0)
                if ev is not None:
                    await websocket.send_text(ev.to_json())
        except (WebSocketDisconnect, RuntimeError):
            pass
        finally:
            sub.close()
            with contextlib.suppress(RuntimeError):
                await websocket.close()

    # -------------------------------------------------------------- health
    r.add_api_route("/healthz", healthz, methods=["GET"], tags=["ops"], summary="Health")
    r.add_api_route("/metrics", metrics, methods=["GET"], tags=["ops"], summary="Prometheus metrics",
                    response_class=Response)
    return r


def snapshot_file(settings: GCSSettings, rel: str) -> Path | None:
    """The file an alert row's ``snapshot_path`` / ``thumbnail_path`` names, only when it is a
    regular file inside ``DATA_DIR/snapshots`` once every symlink is resolved (a row pointing at
    ``api-token``, ``../x`` or a symlink out of the directory is refused: None)."""
    root = Path(settings.snapshot_dir).resolve()
    try:
        path = (Path(settings.data_dir) / rel).resolve()
    except (OSError, ValueError, RuntimeError):
        return None
    if not path.is_relative_to(root) or path == root or not path.is_file():
        return None
    return path


def last_event_id(value: str | None) -> int | None:
    """``Last-Event-ID`` as an event id: ASCII digits, at most 19 (a signed 64-bit id); 400 otherwise
    (a Unicode digit such as "²" or a 5,000-digit number is refused, not a 500)."""
    if value is None or value.strip() == "":
        return None
    v = value.strip()
    if not (v.isascii() and v.isdigit() and len(v) <= 19) or int(v) > MAX_ID:
        raise Problem(400, "Last-Event-ID: expected an event id (decimal, at most 19 digits)")
    return int(v)


def _send_command(rx: Any, vehicle_id: str, cmd: str, params: dict[str, Any], on_ack: Callable[[Any], None]) -> Any:
    """Send without waiting (``gcs.ingest.ThreadedReceiver.send_command(..., wait=False)``)."""
    res = rx.send_command(vehicle_id, cmd, params, on_ack=on_ack, wait=False)
    return getattr(res, "command_id", None)


def healthz(request: Request) -> JSONResponse:
    station: GroundStation = request.app.state.station
    db = "ok"
    try:
        with request.app.state.engine.connect() as conn:
            conn.exec_driver_sql("SELECT 1")
    except Exception as exc:  # noqa: BLE001
        db = f"unavailable: {str(exc).splitlines()[0][:200]}"
    if not station.writer.db_ok and db == "ok":
        db = f"degraded: {station.writer.last_error}"
    rx = station.receiver
    receiver = "ok" if rx is not None else "not running"
    body = {"status": "ok" if db == "ok" else "degraded", "db": db, "receiver": receiver,
            "writer_queue": station.writer.queue_depth, "spooled": station.writer.spool.pending(),
            "vehicles_online": sum(1 for v in station.vehicles.values() if v.online), "time": q.iso(time.time())}
    return JSONResponse(body, status_code=200 if db == "ok" else 503)


def metrics(request: Request) -> Response:
    return Response(request.app.state.metrics.render(), media_type="text/plain; version=0.0.4; charset=utf-8")


# ================================================================ app factory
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
    """The ground station app. Storage is opened (and migrated) when the app starts.

    ``receiver_factory(settings, station)`` starts the UDP link and returns its handle (with
    ``stats()``, ``send_command()``, ``stop()``); None runs without UDP (tests feed
    ``app.state.station.submit`` directly). ``station``: an already built station (tests).
    """
    settings = settings or GCSSettings()
    metrics_reg = station.metrics if station is not None else Registry()
    bus = station.bus if station is not None else EventBus(settings.events.ring, settings.events.subscriber_queue)

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        st: GroundStation = app.state.station
        st.start()
        if receiver_factory is not None and st.receiver is None:
            st.receiver = await asyncio.to_thread(receiver_factory, settings, st)
        udp = "{}:{}".format(*settings.udp_address) if st.receiver is not None else "off"
        log.info("ground station ready: http://%s:%d%s, UDP %s, data %s", *settings.http_address, API, udp,
                 settings.data_dir)
        try:
            yield
        finally:
            app.state.stopping.set()
            rx, st.receiver = st.receiver, None
            if rx is not None and hasattr(rx, "stop"):
                try:
                    await asyncio.to_thread(rx.stop)
                except Exception:  # noqa: BLE001
                    log.exception("receiver stop failed")
            await asyncio.to_thread(st.stop)
            bus.close()
            log.info("ground station stopped")

    app = FastAPI(title="Pipeline surveillance ground station", version="1.0", lifespan=lifespan,
                  openapi_url=f"{API}/openapi.json", docs_url=None, redoc_url=None,
                  description="Third-party interference alerts, vehicles and flights (docs/api.md).")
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
    from gcs.auth import install_auth, install_retention, live_keyring, safe_viz3d_address

    keyring = live_keyring(settings)
    station.keyring = keyring  # type: ignore[attr-defined] - the receiver's (default_receiver)
    app.state.keyring = keyring
    if settings.open:
        log.warning("--open: operator authentication is OFF (lab use only)")
        app.state.auth = OpenAuth()
    install_problem_handlers(app)
    install_auth(app, settings, keyring)
    app.include_router(build_router())
    app.include_router(clips_api.router)
    app.include_router(zones_api.router)
    app.include_router(loiter_api.router)
    app.add_api_route("/healthz", healthz, methods=["GET"], include_in_schema=False)
    app.add_api_route("/metrics", metrics, methods=["GET"], include_in_schema=False)
    if settings.dashboard if dashboard is None else dashboard:
        try:
            from gcs.web import mount_dashboard
        except ImportError as exc:
            log.info("dashboard not installed (%s)", exc)
        else:
            try:
                viz3d = settings.viz3d if settings.viz3d is not None else os.environ.get("GCS_VIZ3D")
                mount_dashboard(app, viz3d=safe_viz3d_address(viz3d, settings.open))
            except RuntimeError as exc:
                log.error("dashboard not served: %s", exc)
    install_retention(app, settings, keyring)
    _install_http_guards(app, settings)
    return app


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
    app.add_middleware(BodyLimit, max_bytes=settings.max_body_bytes, metrics=app.state.metrics)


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


# ======================================================================= CLI
def serve_main(argv: list[str] | None = None) -> int:
    """``python -m gcs serve``: see docs/api.md."""
    p = argparse.ArgumentParser(prog="python -m gcs serve", description="run the ground station")
    p.add_argument("--config", help="JSON config file (GCSSettings fields)")
    p.add_argument("--http", help="HTTP listen HOST:PORT (default 127.0.0.1:8000)")
    p.add_argument("--udp", help="UDP ingest listen HOST:PORT (default 127.0.0.1:14600)")
    p.add_argument("--data-dir", help="database, snapshots, journal (default ./var)")
    p.add_argument("--database-url", help="SQLAlchemy URL (default sqlite:///DATA_DIR/gcs.db)")
    p.add_argument("--key-file", help="pre-shared vehicle key file of the link")
    p.add_argument("--insecure", action="store_true", default=None,
                   help="accept unauthenticated datagrams (vehicle id taken from the datagram; lab use)")
    p.add_argument("--open", action="store_true", default=None, help="no operator authentication (lab use)")
    p.add_argument("--no-dashboard", action="store_true", help="serve the API only")
    p.add_argument("--log-level", default="info", choices=["debug", "info", "warning", "error"])
    args = p.parse_args(argv)
    logging.getLogger().setLevel(args.log_level.upper())
    try:
        if args.http:
            parse_hostport(args.http)
        if args.udp:
            parse_hostport(args.udp)
        settings = load_settings(args.config, http=args.http, udp=args.udp, data_dir=args.data_dir,
                                 database_url=args.database_url, key_file=args.key_file,
                                 insecure_link=args.insecure, open=args.open,
                                 dashboard=False if args.no_dashboard else None)
    except ValueError as exc:
        print(f"gcs serve: {exc}", file=sys.stderr)
        return 2
    os.umask(0o077)  # every file the server writes (journals, snapshots, keys) is its own only
    try:
        app = create_app(settings)
    except Exception as exc:  # noqa: BLE001 - one clear line for a bad database URL / migration
        print(f"gcs serve: cannot start ({type(exc).__name__}: {str(exc).splitlines()[0]})", file=sys.stderr)
        return 1
    host, port = settings.http_address
    config = uvicorn.Config(app, host=host, port=port, log_level=args.log_level, lifespan="on",
                            timeout_graceful_shutdown=5, access_log=False, proxy_headers=True,
                            forwarded_allow_ips=settings.trusted_proxies)
    server = _Server(config)
    try:
        server.run()
    except OSError as exc:
        print(f"gcs serve: {exc}", file=sys.stderr)
        return 1
    return 0 if server.started else 1


class _Server(uvicorn.Server):
    """uvicorn's server, but a graceful SIGINT/SIGTERM shutdown exits with status 0.

    (uvicorn re-raises the signal after shutting down, which makes the exit status -15 and
    hides from supervisors whether the shutdown was clean.)
    """

    @contextlib.contextmanager
    def capture_signals(self) -> Iterator[None]:
        if threading.current_thread() is not threading.main_thread():
            yield
            return
        previous = {s: signal.signal(s, self.handle_exit) for s in (signal.SIGINT, signal.SIGTERM)}
        try:
            yield
        finally:
            for s, h in previous.items():
                signal.signal(s, h)
