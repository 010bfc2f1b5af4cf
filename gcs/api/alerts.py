"""``/api/v1/alerts``: list, export, one alert, its history and images, status changes."""

from __future__ import annotations

import time
from collections.abc import Iterator
from pathlib import Path
from typing import Annotated, Any, Literal

from fastapi import APIRouter, Query, Request
from fastapi.responses import FileResponse, StreamingResponse
from pydantic import BaseModel, Field
from sqlalchemy.orm import Session

from gcs.api.deps import Filter, Operator, RowId, Viewer, caller_username, session
from gcs.api.problems import Problem
from gcs.api.schemas import AlertHistory, AlertOut, Page
from gcs.config import GCSSettings
from gcs.db import queries as q
from gcs.db.models import Alert

__all__ = ["AlertPatch", "router", "snapshot_file"]

router = APIRouter(prefix="/api/v1", tags=["alerts"])

_EXPORT_MEDIA = {"csv": "text/csv; charset=utf-8", "geojson": "application/geo+json", "json": "application/json"}


class AlertPatch(BaseModel):
    """Body of ``PATCH /alerts/{id}``."""

    model_config = {"extra": "forbid"}

    status: Literal["new", "acknowledged", "dismissed", "resolved"] | None = None
    note: str | None = Field(None, max_length=2000)
    assigned_to: str | None = Field(
        None, min_length=1, max_length=64,
        description="operator username to assign the alert to, 'me' (the caller) or null (nobody); "
                    "omitted = unchanged")


@router.get("/alerts", summary="List alerts (filters, pagination, sort)", response_model=Page[AlertOut])
def list_alerts(request: Request, _: Viewer, flt: Filter) -> dict[str, Any]:
    with session(request) as s:
        rows, total = q.list_alerts(s, flt)
        return {"items": [q.alert_to_dict(a) for a in rows], "total": total, "limit": flt.limit,
                "offset": flt.offset}


@router.get("/alerts/export", summary="Export alerts as CSV, GeoJSON or JSON (streamed)",
            response_class=StreamingResponse)
def export_alerts(
    request: Request, _: Viewer, flt: Filter,
    format: Literal["csv", "geojson", "json"] = "csv",  # noqa: A002 - the documented parameter name
    limit: Annotated[int | None, Query(ge=1, le=10_000_000)] = None,
) -> StreamingResponse:
    flt.limit = limit
    engine = request.app.state.engine

    def rows() -> Iterator[str]:
        with Session(engine) as s:
            gen = {"csv": q.export_csv, "geojson": q.export_geojson, "json": q.export_json}[format]
            yield from gen(q.iter_alerts(s, flt))

    stamp = time.strftime("%Y%m%dT%H%M%SZ", time.gmtime())
    return StreamingResponse(rows(), media_type=_EXPORT_MEDIA[format],
                             headers={"Content-Disposition": f'attachment; filename="alerts-{stamp}.{format}"'})


@router.get("/alerts/{alert_id}", summary="One alert", response_model=AlertOut)
def get_alert(request: Request, alert_id: RowId, _: Viewer) -> dict[str, Any]:
    with session(request) as s:
        a = s.get(Alert, alert_id)
        if a is None:
            raise Problem(404, f"alert {alert_id} not found")
        return q.alert_to_dict(a)


@router.get("/alerts/{alert_id}/history", summary="Status changes and sampled observations",
            response_model=AlertHistory)
def alert_history(request: Request, alert_id: RowId, _: Viewer) -> dict[str, Any]:
    with session(request) as s:
        try:
            return q.alert_history(s, alert_id)
        except q.NotFound as exc:
            raise Problem(404, str(exc)) from exc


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


def _image(request: Request, alert_id: int, column: str) -> FileResponse:
    with session(request) as s:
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


@router.get("/alerts/{alert_id}/snapshot.jpg", summary="Best snapshot (JPEG)", response_class=FileResponse)
def alert_snapshot(request: Request, alert_id: RowId, _: Viewer) -> FileResponse:
    return _image(request, alert_id, "snapshot_path")


@router.get("/alerts/{alert_id}/thumbnail.jpg", summary="Thumbnail (JPEG)", response_class=FileResponse)
def alert_thumbnail(request: Request, alert_id: RowId, _: Viewer) -> FileResponse:
    return _image(request, alert_id, "thumbnail_path")


def _assignee(s: Session, body: AlertPatch, who: Any) -> tuple[bool, str | None]:
    """``(assign, username)`` of a PATCH body: ``assigned_to`` given (``me`` = the caller) and
    checked (:func:`gcs.db.queries.check_assignee`; unknown, disabled or viewer: 422)."""
    if "assigned_to" not in body.model_fields_set:
        return False, None
    if body.assigned_to is None:
        return True, None
    me = caller_username(who)
    name = me if body.assigned_to == "me" else body.assigned_to.strip().lower()
    try:
        return True, q.check_assignee(s, name, me)
    except q.Invalid as exc:
        raise Problem(422, str(exc), errors=[{"loc": ["body", "assigned_to"], "msg": str(exc),
                                              "type": "value_error"}]) from exc


@router.patch("/alerts/{alert_id}", summary="Change status, add a note and/or (re)assign (audited)",
              response_model=AlertOut)
def patch_alert(request: Request, alert_id: RowId, body: AlertPatch, who: Operator) -> dict[str, Any]:
    with session(request) as s:
        assign, assignee = _assignee(s, body, who)
        try:
            a, change = q.change_status(s, alert_id, body.status, body.note, who.name, assign=assign,
                                        assignee=assignee)
        except q.NotFound as exc:
            raise Problem(404, str(exc)) from exc
        except q.Conflict as exc:
            raise Problem(409, str(exc)) from exc
        data = q.alert_to_dict(a)
        request.app.state.bus.publish("alert.status", {"alert": data, "change": q.change_to_dict(change)})
        return data
