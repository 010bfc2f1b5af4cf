"""``GET/POST/DELETE /api/v1/zones``: permitted-works zones (:mod:`gcs.zones.store`).

Viewers list them; operators create and delete them (both audited by the HTTP audit middleware,
with the operator's name). A zone is a GeoJSON Polygon or MultiPolygon (a Feature is accepted
and its geometry taken), in ``wgs84`` ([longitude, latitude] degrees) or ``local_ned``
([east, north] metres) coordinates, valid from ``valid_from`` (default: now) to ``valid_to``
(default: open-ended), ISO 8601 or Unix seconds. Deleting a zone keeps its row (``deleted_at``):
the alerts it made ``permitted`` still name it.
"""

from __future__ import annotations

import math
import time
from typing import Annotated, Any, Literal

from fastapi import APIRouter, Depends, HTTPException, Request
from fastapi import Path as FastAPIPath
from pydantic import BaseModel, Field, field_validator
from sqlalchemy import select
from sqlalchemy.orm import Session

from gcs.auth.deps import require
from gcs.db.models import PermittedZone
from gcs.db.queries import iso, parse_time
from gcs.zones.geometry import validate_geometry

__all__ = ["ZoneIn", "ZoneOut", "router"]

router = APIRouter(prefix="/api/v1", tags=["zones"])
Viewer = Annotated[Any, Depends(require("viewer"))]
Operator = Annotated[Any, Depends(require("operator"))]
ZoneId = Annotated[int, FastAPIPath(ge=1, le=2**63 - 1)]
MAX_TIME = 253402300799.0  # 9999-12-31T23:59:59Z


class ZoneIn(BaseModel):
    """Body of ``POST /zones``."""

    model_config = {"extra": "forbid"}

    name: str = Field(..., min_length=1, max_length=128)
    note: str | None = Field(None, max_length=2000, description="e.g. the contractor and the permit number")
    frame: Literal["wgs84", "local_ned"] = "wgs84"
    geometry: dict[str, Any] = Field(..., description="GeoJSON Polygon or MultiPolygon (or a Feature of one)")
    valid_from: str | float | None = Field(None, description="ISO 8601 or Unix s; default now")
    valid_to: str | float | None = Field(None, description="ISO 8601 or Unix s; default open-ended")

    @field_validator("valid_from", "valid_to")
    @classmethod
    def _time(cls, v: str | float | None) -> float | None:
        t = parse_time(v) if v is not None else None
        if t is not None and not (math.isfinite(t) and 0.0 <= t <= MAX_TIME):
            raise ValueError("a time between 1970 and 9999")
        return t

    @field_validator("name", "note")
    @classmethod
    def _text(cls, v: str | None) -> str | None:
        if v is not None and "\x00" in v:
            raise ValueError("NUL characters are not allowed")
        return v


class ZoneOut(BaseModel):
    """A zone; times ISO 8601 UTC; ``active``: not deleted and valid now."""

    id: int
    name: str
    note: str | None
    frame: str
    geometry: dict[str, Any]
    valid_from: str | None
    valid_to: str | None
    active: bool
    created_at: str | None
    created_by: str | None
    deleted_at: str | None


def _out(z: PermittedZone, now: float) -> ZoneOut:
    active = z.deleted_at is None and z.valid_from <= now and (z.valid_to is None or now < z.valid_to)
    return ZoneOut(id=z.id, name=z.name, note=z.note, frame=z.frame, geometry=z.geometry,
                   valid_from=iso(z.valid_from), valid_to=iso(z.valid_to), active=active,
                   created_at=iso(z.created_at), created_by=z.created_by, deleted_at=iso(z.deleted_at))


def _invalidate(request: Request) -> None:
    station = getattr(request.app.state, "station", None)
    zones = getattr(station, "zones", None)
    if zones is not None:
        zones.invalidate()


@router.get("/zones", summary="Permitted-works zones", response_model=list[ZoneOut])
def list_zones(request: Request, _: Viewer, include_deleted: bool = False) -> list[ZoneOut]:
    now = time.time()
    with Session(request.app.state.engine) as s:
        stmt = select(PermittedZone).order_by(PermittedZone.id)
        if not include_deleted:
            stmt = stmt.where(PermittedZone.deleted_at.is_(None))
        return [_out(z, now) for z in s.execute(stmt).scalars()]


@router.post("/zones", summary="Create a permitted-works zone (operator; audited)", status_code=201,
             response_model=ZoneOut)
def create_zone(request: Request, body: ZoneIn, who: Operator) -> ZoneOut:
    geometry = body.geometry.get("geometry") if body.geometry.get("type") == "Feature" else body.geometry
    try:
        geometry = validate_geometry(geometry if isinstance(geometry, dict) else {}, body.frame)
    except ValueError as exc:
        raise HTTPException(422, f"geometry: {exc}") from exc
    now = time.time()
    valid_from = float(body.valid_from) if body.valid_from is not None else now  # numbers after validation
    valid_to = float(body.valid_to) if body.valid_to is not None else None
    if valid_to is not None and valid_to <= valid_from:
        raise HTTPException(422, "valid_to must be after valid_from")
    z = PermittedZone(name=body.name, note=body.note, frame=body.frame, geometry=geometry, valid_from=valid_from,
                      valid_to=valid_to, created_at=now, created_by=getattr(who, "name", None))
    with Session(request.app.state.engine, expire_on_commit=False) as s, s.begin():
        s.add(z)
    _invalidate(request)
    return _out(z, now)


@router.delete("/zones/{zone_id}", summary="Delete a permitted-works zone (operator; audited)",
               response_model=ZoneOut)
def delete_zone(request: Request, zone_id: ZoneId, who: Operator) -> ZoneOut:
    now = time.time()
    with Session(request.app.state.engine, expire_on_commit=False) as s, s.begin():
        z = s.get(PermittedZone, zone_id)
        if z is None or z.deleted_at is not None:
            raise HTTPException(404, f"zone {zone_id} not found")
        z.deleted_at, z.deleted_by = now, getattr(who, "name", None)
    _invalidate(request)
    return _out(z, now)
