"""Operations: ``/api/v1/healthz`` (also ``/healthz``) and Prometheus ``/api/v1/metrics`` (also ``/metrics``)."""

from __future__ import annotations

import time

from fastapi import APIRouter, Request
from fastapi.responses import JSONResponse, Response

from gcs.api.schemas import HealthOut
from gcs.db import queries as q
from gcs.station import GroundStation

__all__ = ["healthz", "metrics", "root_router", "router"]


def _db_status(request: Request, station: GroundStation) -> str:
    db = "ok"
    try:
        with request.app.state.engine.connect() as conn:
            conn.exec_driver_sql("SELECT 1")
    except Exception as exc:  # noqa: BLE001
        db = f"unavailable: {str(exc).splitlines()[0][:200]}"
    if not station.writer.db_ok and db == "ok":
        db = f"degraded: {station.writer.last_error}"
    return db


def healthz(request: Request) -> JSONResponse:
    """Database, receiver, writer queue and spool; 503 when the database is not ok."""
    station: GroundStation = request.app.state.station
    db = _db_status(request, station)
    body = HealthOut(status="ok" if db == "ok" else "degraded", db=db,
                     receiver="ok" if station.receiver is not None else "not running",
                     writer_queue=station.writer.queue_depth, spooled=station.writer.spool.pending(),
                     vehicles_online=sum(1 for v in station.vehicles.values() if v.online), time=q.iso(time.time()))
    return JSONResponse(body.model_dump(mode="json"), status_code=200 if db == "ok" else 503)


def metrics(request: Request) -> Response:
    return Response(request.app.state.metrics.render(), media_type="text/plain; version=0.0.4; charset=utf-8")


router = APIRouter(prefix="/api/v1", tags=["ops"])
router.add_api_route("/healthz", healthz, methods=["GET"], summary="Health", response_model=HealthOut,
                     responses={503: {"model": HealthOut, "description": "degraded"}})
router.add_api_route("/metrics", metrics, methods=["GET"], summary="Prometheus metrics", response_class=Response)

#: the same two at the root, outside the OpenAPI document (probes, scrapers)
root_router = APIRouter()
root_router.add_api_route("/healthz", healthz, methods=["GET"], include_in_schema=False)
root_router.add_api_route("/metrics", metrics, methods=["GET"], include_in_schema=False)
