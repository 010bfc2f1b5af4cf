"""``/api/v1/vehicles``: known vehicles, their telemetry, latest frames, route, commands."""

from __future__ import annotations

import logging
import secrets
from collections.abc import Callable
from typing import Any, Literal

from fastapi import APIRouter, Request
from fastapi.responses import Response
from pydantic import BaseModel, Field
from sqlalchemy import select

from gcs.api.deps import Operator, Viewer, session, station
from gcs.api.problems import Problem
from gcs.api.schemas import CommandAccepted, RouteOut, VehicleDetail, VehicleOut
from gcs.db import queries as q
from gcs.db.models import Vehicle
from gcs.station import _jsonable
from onboard.contract import CommandAckEvent, NavigatorState, Telemetry, validate_lenient

__all__ = ["CommandBody", "router"]

log = logging.getLogger(__name__)

router = APIRouter(prefix="/api/v1", tags=["vehicles"])


class CommandBody(BaseModel):
    """Body of ``POST /vehicles/{id}/commands``."""

    model_config = {"extra": "forbid"}

    command: Literal["loiter", "resume", "rtl", "offset", "set_offset", "set_stream"]
    args: dict[str, Any] = Field(default_factory=dict)


def _contract(cls: type[Telemetry] | type[NavigatorState], raw: Any) -> dict[str, Any] | None:
    """A stored telemetry/navigator object in the contract's shape (rows older than the contract
    may hold fields it refuses: those are left out, not a 500)."""
    if not raw:
        return None if raw is None else {}
    return validate_lenient(cls, raw)[0].wire()


def _vehicle_dict(request: Request, v: Vehicle | None, vid: str, detail: bool) -> dict[str, Any]:
    st = station(request).vehicle(vid)
    telemetry = st.telemetry if st and st.telemetry else (v.last_telemetry if v else None)
    d: dict[str, Any] = {"id": vid, "name": v.name if v else None, "online": bool(st and st.online),
                         "first_seen": q.iso(v.first_seen) if v else None,
                         "last_seen": q.iso(st.last_seen_wall if st else (v.last_seen if v else None)),
                         "flight_id": st.flight_id if st else None,
                         "telemetry": _contract(Telemetry, _jsonable(telemetry)),
                         "fps": round(st.fps, 2) if st else None,
                         "latency_ms": None if not st or st.latency_ms is None else round(st.latency_ms, 1)}
    if detail:
        d["navigator"] = _contract(NavigatorState, _jsonable(st.navigator)) if st else None
        link = st.link if st and st.link else None
        if link is None:
            with session(request) as s:
                link = q.last_link_stats(s, vid)
        d["link"] = link
        d["frames"] = st.frames if st else None
        d["detect_ms"] = None if not st or st.detect_ms is None else round(st.detect_ms, 2)
        d["active_alerts"] = len(st.tracker.active) if st and st.tracker else 0
    out: dict[str, Any] = _jsonable(d)
    return out


@router.get("/vehicles", summary="Known vehicles", response_model=list[VehicleOut])
def list_vehicles(request: Request, _: Viewer) -> list[dict[str, Any]]:
    with session(request) as s:
        rows = {v.id: v for v in s.execute(select(Vehicle).order_by(Vehicle.id)).scalars()}
    ids = sorted(set(rows) | set(station(request).vehicles))
    return [_vehicle_dict(request, rows.get(i), i, False) for i in ids]


@router.get("/vehicles/{vehicle_id}", summary="One vehicle: telemetry and link statistics",
            response_model=VehicleDetail)
def get_vehicle(request: Request, vehicle_id: str, _: Viewer) -> dict[str, Any]:
    with session(request) as s:
        v = s.get(Vehicle, vehicle_id)
    if v is None and station(request).vehicle(vehicle_id) is None:
        raise Problem(404, f"vehicle {vehicle_id!r} not found")
    return _vehicle_dict(request, v, vehicle_id, True)


@router.get("/vehicles/{vehicle_id}/frame.jpg", summary="Latest RGB frame", response_class=Response)
def vehicle_frame(request: Request, vehicle_id: str, _: Viewer) -> Response:
    data = station(request).latest_jpeg(vehicle_id)
    if data is None:
        raise Problem(404, f"no frame from vehicle {vehicle_id!r} yet")
    return Response(data, media_type="image/jpeg", headers={"Cache-Control": "no-store"})


@router.get("/vehicles/{vehicle_id}/depth.jpg", summary="Latest depth frame, colour-mapped", response_class=Response)
def vehicle_depth(request: Request, vehicle_id: str, _: Viewer) -> Response:
    data = station(request).latest_depth_jpeg(vehicle_id)
    if data is None:
        raise Problem(404, f"no depth frame from vehicle {vehicle_id!r} yet")
    return Response(data, media_type="image/jpeg", headers={"Cache-Control": "no-store"})


@router.get("/vehicles/{vehicle_id}/route", summary="Accumulated pipeline route and UAV track",
            response_model=RouteOut)
def vehicle_route(request: Request, vehicle_id: str, _: Viewer) -> dict[str, Any]:
    route = station(request).route(vehicle_id)
    if route is None:
        raise Problem(404, f"vehicle {vehicle_id!r} has not flown since the server started")
    return route


def _send_command(rx: Any, vehicle_id: str, cmd: str, params: dict[str, Any], on_ack: Callable[[Any], None]) -> Any:
    """Send without waiting (``gcs.ingest.ThreadedReceiver.send_command(..., wait=False)``)."""
    res = rx.send_command(vehicle_id, cmd, params, on_ack=on_ack, wait=False)
    return getattr(res, "command_id", None)


def _check_commandable(request: Request, vehicle_id: str) -> Any:
    """The receiver to send through; 404 / 409 / 503 problems when the vehicle cannot be reached."""
    st = station(request).vehicle(vehicle_id)
    if st is None:
        with session(request) as s:
            if s.get(Vehicle, vehicle_id) is None:
                raise Problem(404, f"vehicle {vehicle_id!r} not found")
        raise Problem(409, f"vehicle {vehicle_id!r} has not been heard from since the server started")
    rx = station(request).receiver
    if rx is None or not hasattr(rx, "send_command"):
        raise Problem(503, "no link receiver running")
    if not st.online:
        raise Problem(409, f"vehicle {vehicle_id!r} is offline")
    return rx


@router.post("/vehicles/{vehicle_id}/commands", status_code=202, response_model=CommandAccepted,
             summary="Send a command over the link (ack arrives as a command.ack event)")
def vehicle_command(request: Request, vehicle_id: str, body: CommandBody, who: Operator) -> dict[str, Any]:
    rx = _check_commandable(request, vehicle_id)
    cmd = "set_offset" if body.command == "offset" else body.command
    params = dict(body.args)
    if cmd == "set_offset" and "metres" in params and "offset_m" not in params:
        params["offset_m"] = params.pop("metres")
    bus = request.app.state.bus
    request_id = secrets.token_hex(8)

    def on_ack(ack: Any) -> None:
        result = getattr(ack, "result", ack)
        event = CommandAckEvent(vehicle_id=vehicle_id, request_id=request_id,
                                command_id=getattr(ack, "command_id", None), command=cmd,
                                result=getattr(result, "name", str(result)).lower(),
                                message=getattr(ack, "message", None), rtt_ms=getattr(ack, "rtt_ms", None))
        bus.publish("command.ack", event.model_dump(mode="json"))

    try:
        command_id = _send_command(rx, vehicle_id, cmd, params, on_ack)
    except ValueError as exc:
        raise Problem(422, str(exc)) from exc
    except (OSError, RuntimeError) as exc:
        raise Problem(503, f"command not sent: {exc}") from exc
    log.info("operator %s sent %s %s to %s", who.name, cmd, params, vehicle_id)
    return {"request_id": request_id, "command_id": command_id, "command": cmd, "args": params, "status": "sent"}
