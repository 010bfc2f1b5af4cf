"""``/api/v1/flights``: flights, newest first, with their alert counts."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Query, Request
from sqlalchemy import func, select

from gcs.api.deps import RowId, Viewer, session
from gcs.api.problems import Problem
from gcs.api.schemas import FlightOut, Page
from gcs.db import queries as q
from gcs.db.models import Alert, Flight

__all__ = ["router"]

router = APIRouter(prefix="/api/v1", tags=["flights"])


@router.get("/flights", summary="Flights, newest first", response_model=Page[FlightOut])
def list_flights(request: Request, _: Viewer, vehicle: Annotated[str | None, Query(max_length=64)] = None,
                 limit: Annotated[int, Query(ge=1, le=1000)] = 100,
                 offset: Annotated[int, Query(ge=0, le=10_000_000)] = 0) -> dict[str, Any]:
    with session(request) as s:
        stmt = select(Flight)
        if vehicle is not None:
            stmt = stmt.where(Flight.vehicle_id == vehicle)
        total = s.execute(select(func.count()).select_from(stmt.subquery())).scalar_one()
        rows = list(s.execute(stmt.order_by(Flight.started_at.desc(), Flight.id.desc())
                              .offset(offset).limit(limit)).scalars())
        counts: dict[Any, int] = dict(s.execute(select(Alert.flight_id, func.count()).where(
            Alert.flight_id.in_([f.id for f in rows])).group_by(Alert.flight_id)).all()) if rows else {}
        return {"items": [q.flight_to_dict(f, counts.get(f.id, 0)) for f in rows], "total": total,
                "limit": limit, "offset": offset}


@router.get("/flights/{flight_id}", summary="One flight", response_model=FlightOut)
def get_flight(request: Request, flight_id: RowId, _: Viewer) -> dict[str, Any]:
    with session(request) as s:
        f = s.get(Flight, flight_id)
        if f is None:
            raise Problem(404, f"flight {flight_id} not found")
        n = s.execute(select(func.count()).select_from(Alert).where(Alert.flight_id == flight_id)).scalar_one()
        return q.flight_to_dict(f, n)
