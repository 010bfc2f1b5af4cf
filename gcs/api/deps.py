"""Dependencies of the API routes: the caller, the database session, the station, filters.

Authentication is :func:`gcs.auth.deps.require` (one ``require``) asking ``app.state.auth``:
:class:`gcs.auth.backend.AccountAuth`, or :class:`OpenAuth` with ``--open``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Annotated, Any, Literal, Protocol

from fastapi import Depends, Query, Request, WebSocket
from fastapi import Path as FastAPIPath
from sqlalchemy.orm import Session

from gcs.api.problems import Problem
from gcs.auth.deps import require, require_scope
from gcs.auth.policy import ROLES
from gcs.db import queries as q
from gcs.station import GroundStation

__all__ = ["MAX_ID", "Admin", "AuthBackend", "Filter", "OpenAuth", "Operator", "Principal", "RowId", "TokensUser",
           "Viewer", "alert_filter", "caller_username", "session", "station"]

#: row ids fit a signed 64-bit integer (SQLite INTEGER, PostgreSQL BIGINT): larger ones are a 422, not a 500
MAX_ID = 2**63 - 1
RowId = Annotated[int, FastAPIPath(ge=1, le=MAX_ID)]


@dataclass(frozen=True)
class Principal:
    """Who is calling: ``name`` (audit trail) and ``roles``."""

    name: str
    roles: frozenset[str]

    def has(self, role: str) -> bool:
        return role in self.roles or "admin" in self.roles


class AuthBackend(Protocol):
    """Authenticates a request (HTTP or WebSocket); None = not authenticated."""

    def authenticate(self, request: Request | WebSocket) -> Any | None: ...


class OpenAuth:
    """``--open``: no operator authentication; every caller is ``anonymous`` with all roles."""

    def authenticate(self, request: Request | WebSocket) -> Principal | None:
        return Principal("anonymous", frozenset(ROLES))


Viewer = Annotated[Any, Depends(require("viewer"))]
Operator = Annotated[Any, Depends(require("operator"))]
Admin = Annotated[Any, Depends(require_scope("admin", "admin"))]
TokensUser = Annotated[Any, Depends(require_scope("tokens:manage", "viewer"))]


def caller_username(who: Any) -> str:
    """The caller's operator username: an API token's principal is named ``owner/token name``,
    its owner is the operator; any other caller (session, ``--open``, static token) by its name."""
    name = str(who.name)
    if getattr(who, "kind", None) == "token" and getattr(who, "operator_id", None) is not None:
        return name.split("/", 1)[0]
    return name


def session(request: Request) -> Session:
    """A new database session (use as a context manager)."""
    return Session(request.app.state.engine, expire_on_commit=False)


def station(request: Request) -> GroundStation:
    st: GroundStation = request.app.state.station
    return st


# ------------------------------------------------------------------ filters
def _query_problem(name: str, detail: str, msg: str) -> Problem:
    return Problem(422, detail, errors=[{"loc": ["query", name], "msg": msg, "type": "value_error"}])


def _parse_pair(value: str | None, name: str) -> tuple[float, float] | None:
    if value is None:
        return None
    try:
        a, b = (float(x) for x in value.split(","))
    except ValueError as exc:
        raise _query_problem(name, f"{name}: expected LAT,LON", "expected LAT,LON") from exc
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
        raise _query_problem("bbox", "bbox: expected MIN_LON,MIN_LAT,MAX_LON,MAX_LAT", "expected 4 numbers") from exc
    return vals[0], vals[1], vals[2], vals[3]


def _parse_t(value: str | None, name: str) -> float | None:
    try:
        return q.parse_time(value)
    except ValueError as exc:
        raise _query_problem(name, f"{name}: {exc}", str(exc)) from exc


AlertSort = Literal["first_seen", "-first_seen", "last_seen", "-last_seen", "score_max", "-score_max",
                    "distance_to_pipeline", "-distance_to_pipeline", "id", "-id"]
AlertStatus = Literal["new", "acknowledged", "dismissed", "resolved"]


def alert_filter(
    who: Viewer,
    since: Annotated[str | None, Query(description="ISO 8601 or Unix seconds")] = None,
    until: Annotated[str | None, Query(description="ISO 8601 or Unix seconds")] = None,
    classes: Annotated[list[str] | None, Query(alias="class", max_length=32)] = None,
    status: Annotated[list[AlertStatus] | None, Query()] = None,
    vehicle: Annotated[str | None, Query(max_length=64)] = None,
    flight: Annotated[int | None, Query(ge=1, le=MAX_ID)] = None,
    min_score: Annotated[float | None, Query(ge=0, le=1)] = None,
    active: bool | None = None,
    near: Annotated[str | None, Query(description="LAT,LON")] = None,
    radius_m: Annotated[float, Query(gt=0, le=1e7)] = 100.0,
    bbox: Annotated[str | None, Query(description="MIN_LON,MIN_LAT,MAX_LON,MAX_LAT")] = None,
    assigned_to: Annotated[str | None, Query(min_length=1, max_length=64,
                                             description="an operator's username, or 'me' (the caller)")] = None,
    unassigned: Annotated[bool | None, Query(description="true: nobody's alerts; false: somebody's")] = None,
    sort: Annotated[AlertSort, Query()] = "-first_seen",
    limit: Annotated[int, Query(ge=1, le=1000)] = 100,
    offset: Annotated[int, Query(ge=0, le=10_000_000)] = 0,
) -> q.AlertFilter:
    """The query parameters of the alert listing and export (docs/api.md)."""
    if assigned_to is not None:
        assigned_to = caller_username(who) if assigned_to == "me" else assigned_to.strip().lower()
    flt = q.AlertFilter(
        since=_parse_t(since, "since"), until=_parse_t(until, "until"), classes=list(classes or []),
        statuses=list(status or []), vehicle=vehicle, flight=flight, min_score=min_score, active=active,
        near=_parse_pair(near, "near"), radius_m=radius_m, bbox=_parse_bbox(bbox), sort=sort, limit=limit,
        offset=offset, assigned_to=assigned_to, unassigned=unassigned,
    )
    try:
        flt.validate()
    except ValueError as exc:
        raise Problem(422, str(exc)) from exc
    return flt


Filter = Annotated[q.AlertFilter, Depends(alert_filter)]
