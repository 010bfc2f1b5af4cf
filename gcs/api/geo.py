"""HTTP routes of the geographic picture (issue #16): pipeline routes, a flight's track and coverage,
the patrol report.

- ``GET /routes`` (FeatureCollection), ``GET /routes/{id}`` (Feature), ``POST /routes`` (operator:
  a GeoJSON / KML / GPX file or a zipped shapefile, as a multipart ``file`` field or as the raw
  body with ``?format=``), ``DELETE /routes/{id}`` (operator);
- ``GET /flights/{id}/track.geojson``, ``GET /flights/{id}/coverage``;
- ``GET /flights/{id}/report.html`` and ``/report.pdf``.

The route upload is the one request allowed a body above ``GCSSettings.max_body_bytes``: up to
``GCSSettings.geo.max_upload_bytes`` plus 64 KiB of multipart framing, enforced by
:class:`gcs.auth.guards.BodyLimit` before anything reads it. A refused file is a 422 whose detail
is the one-line ``"<file>: <reason>"`` of :class:`gcs.geo.formats.RouteFileError`; nothing is stored.
"""

from __future__ import annotations

import asyncio
import logging
import re
from dataclasses import asdict
from typing import Annotated, Any, Literal

from fastapi import APIRouter, Depends, HTTPException, Query, Request
from fastapi import Path as FastAPIPath
from fastapi.responses import HTMLResponse, JSONResponse, Response
from pydantic import BaseModel, Field
from sqlalchemy.orm import Session

from gcs.auth.deps import require_scope
from gcs.db.geo import Route
from gcs.geo.formats import FORMATS, RouteFileError, RouteLimits, parse_route_file
from gcs.geo.store import RouteParams, list_routes, route_feature, save_route

__all__ = ["UPLOAD_FRAMING_BYTES", "router", "upload_limits"]

log = logging.getLogger(__name__)

API = "/api/v1"
router = APIRouter(prefix=API, tags=["routes"])
RowId = Annotated[int, FastAPIPath(ge=1, le=2**63 - 1)]
Reader = Annotated[Any, Depends(require_scope("routes:read", "viewer"))]
Writer = Annotated[Any, Depends(require_scope("routes:write", "operator"))]
FlightReader = Annotated[Any, Depends(require_scope("flights:read", "viewer"))]
#: multipart boundary and part headers around an uploaded file, bytes (a few hundred in practice)
UPLOAD_FRAMING_BYTES = 64 * 1024


def upload_limits(settings: Any) -> dict[tuple[str, str], int]:
    """``BodyLimit`` overrides: ``POST /api/v1/routes`` may carry a route file (module doc)."""
    return {("POST", f"{API}/routes"): int(settings.geo.max_upload_bytes) + UPLOAD_FRAMING_BYTES}


# ------------------------------------------------------------------ models
class LineGeometry(BaseModel):
    """GeoJSON LineString / MultiLineString, WGS84 ``[lon, lat]`` degrees."""

    type: Literal["LineString", "MultiLineString"]
    coordinates: list[Any]


class RouteProperties(BaseModel):
    id: int
    name: str
    diameter_m: float = Field(description="pipe outer diameter, m")
    height_m: float = Field(description="pipe axis above the ground, m")
    row_width_m: float = Field(description="right-of-way width (both sides), m")
    length_m: float = Field(description="route length, m")
    created_at: str = Field(description="ISO 8601 UTC")


class RouteFeature(BaseModel):
    type: Literal["Feature"] = "Feature"
    id: int
    geometry: LineGeometry
    bbox: list[float] = Field(description="[min_lon, min_lat, max_lon, max_lat]")
    properties: RouteProperties


class RouteCollection(BaseModel):
    type: Literal["FeatureCollection"] = "FeatureCollection"
    features: list[RouteFeature]


class Deleted(BaseModel):
    id: int
    deleted: bool


def _session(request: Request) -> Session:
    return Session(request.app.state.engine, expire_on_commit=False)


def _route_or_404(s: Session, route_id: int) -> Route:
    row = s.get(Route, route_id)
    if row is None:
        raise HTTPException(404, f"route {route_id} not found")
    return row


# ------------------------------------------------------------------ routes
@router.get("/routes", response_model=RouteCollection, summary="Stored pipeline routes (GeoJSON)")
def get_routes(request: Request, _: Reader) -> dict[str, Any]:
    with _session(request) as s:
        return {"type": "FeatureCollection", "features": [route_feature(r) for r in list_routes(s)]}


@router.get("/routes/{route_id}", response_model=RouteFeature, summary="One stored route (GeoJSON Feature)")
def get_route(request: Request, route_id: RowId, _: Reader) -> dict[str, Any]:
    with _session(request) as s:
        return route_feature(_route_or_404(s, route_id))


@router.delete("/routes/{route_id}", response_model=Deleted, summary="Delete a stored route")
def delete_route(request: Request, route_id: RowId, who: Writer) -> dict[str, Any]:
    with _session(request) as s:
        s.delete(_route_or_404(s, route_id))
        s.commit()
    log.info("%s deleted route %d", getattr(who, "name", "?"), route_id)
    return {"id": route_id, "deleted": True}


class MissionOut(BaseModel):
    """``mission.json`` for flying a stored route (full scale; ``route`` in local NED around home)."""

    model_config = {"extra": "allow"}

    pipe_diameter: float
    pipe_max_height: float
    row_distance: float
    min_visible_length: float
    scale: str
    route: dict[str, Any] = Field(description="load_route form: up, pipelines [{points [[n, e, d]], height}]")


def _home(value: str) -> tuple[float, float, float]:
    try:
        vals = [float(x) for x in value.split(",")]
        lat, lon, alt = vals[0], vals[1], (vals[2] if len(vals) > 2 else 0.0)
    except (ValueError, IndexError) as exc:
        raise HTTPException(422, "home: expected LAT,LON[,ALT]") from exc
    if len(vals) > 3 or not (-90 <= lat <= 90 and -180 <= lon <= 180 and abs(alt) < 1e5):
        raise HTTPException(422, "home: expected LAT,LON[,ALT] within range")
    return lat, lon, alt


@router.get("/routes/{route_id}/mission", response_model=MissionOut,
            summary="mission.json for flying the route from a home (route in the aircraft's local NED frame)")
def get_route_mission(request: Request, route_id: RowId, _: Reader,
                      home: Annotated[str, Query(max_length=64, description="LAT,LON[,ALT] of the autopilot's home")]
                      ) -> dict[str, Any]:
    from gcs.geo.mission import mission_from_route

    where = _home(home)
    with _session(request) as s:
        return mission_from_route(_route_or_404(s, route_id), where)


_SAFE_NAME = re.compile(r"[^A-Za-z0-9._ -]+")


async def _upload(request: Request, fmt: str | None) -> tuple[bytes, str]:
    """The uploaded file's bytes and a printable file name (multipart ``file`` field or raw body)."""
    ctype = request.headers.get("content-type", "")
    if ctype.startswith("multipart/form-data"):
        form = await request.form(max_files=1, max_fields=8)
        up = form.get("file")
        if up is None or isinstance(up, str):
            raise HTTPException(422, "multipart upload without a 'file' part")
        data, filename = await up.read(), up.filename or f"upload.{fmt or 'geojson'}"
        await form.close()
    else:
        data, filename = await request.body(), f"upload.{fmt or 'geojson'}"
    name = _SAFE_NAME.sub("_", filename.rsplit("/", 1)[-1].rsplit("\\", 1)[-1])[:120] or "upload"
    return data, name


@router.post("/routes", response_model=RouteFeature, status_code=201, summary="Import a route from a GIS file")
async def post_route(
    request: Request, who: Writer,
    format: Annotated[Literal["geojson", "kml", "gpx", "shp"] | None, Query(
        description=f"file format ({', '.join(FORMATS)}); default: from the file name")] = None,
    name: Annotated[str | None, Query(max_length=200)] = None,
    diameter_m: Annotated[float | None, Query(gt=0, le=20)] = None,
    height_m: Annotated[float | None, Query(ge=0, le=100)] = None,
    row_width_m: Annotated[float | None, Query(gt=0, le=1000)] = None,
) -> dict[str, Any]:
    data, filename = await _upload(request, format)
    settings = request.app.state.settings
    limits = RouteLimits(settings.geo.max_upload_bytes, settings.geo.max_vertices)
    try:
        parsed = await asyncio.to_thread(parse_route_file, data, filename, format, limits)
    except RouteFileError as exc:
        log.info("route import refused: %s", exc)
        raise HTTPException(422, str(exc)) from exc
    params = RouteParams(name, diameter_m, height_m, row_width_m)
    mission = getattr(request.app.state.station, "fallback_mission", None)
    with _session(request) as s:
        row = save_route(s, parsed, params, filename, getattr(who, "name", None), mission)
        log.info("%s imported route %d %r (%s, %d vertices, %.0f m)", getattr(who, "name", "?"), row.id, row.name,
                 parsed.format, row.vertices, row.length_m)
        return route_feature(row)


# ------------------------------------------------------------ patrol record
class GeoJSONResponse(JSONResponse):
    media_type = "application/geo+json"


class TrackGeometry(BaseModel):
    type: Literal["LineString"] = "LineString"
    coordinates: list[list[float]] = Field(description="[lon, lat, alt_m] per vertex (WGS84)")


class TrackProperties(BaseModel):
    flight_id: int
    vehicle_id: str
    times: list[float] = Field(description="Unix seconds per vertex")
    modes: list[str | None] = Field(description="flight mode per vertex")
    height_m: list[float | None] = Field(description="camera height above home per vertex, m")
    speed_mps: list[float | None]
    heading_deg: list[float | None]
    battery_pct: list[float | None]
    link_q: list[float | None] = Field(description="link quality 0..100 per vertex")
    footprint_m: list[float | None] = Field(description="camera footprint radius on the ground per vertex, m")


class TrackFeature(BaseModel):
    type: Literal["Feature"] = "Feature"
    geometry: TrackGeometry
    properties: TrackProperties


class TrackCollection(BaseModel):
    type: Literal["FeatureCollection"] = "FeatureCollection"
    features: list[TrackFeature]


class StretchGeometry(BaseModel):
    type: Literal["LineString"] = "LineString"
    coordinates: list[list[float]]


class Stretch(BaseModel):
    from_m: float = Field(description="start, metres along the route")
    to_m: float
    t_start: float = Field(description="first time a footprint covered it, Unix s")
    t_end: float
    geometry: StretchGeometry


class Gap(BaseModel):
    from_m: float
    to_m: float


class CoverageOut(BaseModel):
    flight_id: int
    route_id: int | None = Field(description="the route patrolled (null: no stored route near the track)")
    route_length_m: float
    covered_m: float
    stretches: list[Stretch]
    gaps: list[Gap]


@router.get("/flights/{flight_id}/track.geojson", response_model=TrackCollection, response_class=GeoJSONResponse,
            tags=["flights"], summary="The flight's stored track (GeoJSON, 2 Hz) with telemetry per vertex")
def get_track(request: Request, flight_id: RowId, _: FlightReader) -> dict[str, Any]:
    from gcs.geo.patrol import FlightNotFoundError, track_feature, track_points

    with _session(request) as s:
        try:
            flight, pts = track_points(s, flight_id)
        except FlightNotFoundError as exc:
            raise HTTPException(404, str(exc)) from exc
        return track_feature(flight, pts)


@router.get("/flights/{flight_id}/coverage", response_model=CoverageOut, tags=["flights"],
            summary="Which stretches of the route the camera footprint covered, with times; the gaps")
def get_coverage(request: Request, flight_id: RowId, _: FlightReader,
                 route_id: Annotated[int | None, Query(ge=1, le=2**63 - 1)] = None) -> dict[str, Any]:
    from gcs.geo.patrol import FlightNotFoundError, RouteNotFoundError, flight_coverage

    step = request.app.state.settings.geo.coverage_step_m
    with _session(request) as s:
        try:
            route, cov = flight_coverage(s, flight_id, route_id, step)
        except (FlightNotFoundError, RouteNotFoundError) as exc:
            raise HTTPException(404, str(exc)) from exc
    return {"flight_id": flight_id, "route_id": None if route is None else route.id, **asdict(cov)}


# ------------------------------------------------------------------ report
#: the report page is self-contained: inline CSS, inline SVG, data: thumbnails; nothing else loads
REPORT_CSP = "default-src 'none'; style-src 'unsafe-inline'; img-src data:; base-uri 'none'; form-action 'none'"


def _report(request: Request, flight_id: int, route_id: int | None) -> Any:
    from gcs.geo.patrol import FlightNotFoundError, RouteNotFoundError
    from gcs.report.patrol import build_report

    try:
        return build_report(request.app.state.engine, request.app.state.settings, flight_id, route_id)
    except (FlightNotFoundError, RouteNotFoundError) as exc:
        raise HTTPException(404, str(exc)) from exc


RouteQuery = Annotated[int | None, Query(ge=1, le=2**63 - 1, description="route id (default: the one patrolled)")]


@router.get("/flights/{flight_id}/report.html", response_class=HTMLResponse, tags=["flights"],
            summary="Patrol report of the flight (self-contained HTML)")
def get_report_html(request: Request, flight_id: RowId, _: FlightReader, route_id: RouteQuery = None) -> HTMLResponse:
    from gcs.report.patrol import render_html

    html = render_html(_report(request, flight_id, route_id))
    return HTMLResponse(html, headers={"Content-Security-Policy": REPORT_CSP, "Cache-Control": "no-store"})


@router.get("/flights/{flight_id}/report.pdf", response_class=Response, tags=["flights"],
            responses={200: {"content": {"application/pdf": {}}}}, summary="Patrol report of the flight (PDF)")
def get_report_pdf(request: Request, flight_id: RowId, _: FlightReader, route_id: RouteQuery = None) -> Response:
    from gcs.report.patrol import render_pdf

    pdf = render_pdf(_report(request, flight_id, route_id))
    return Response(pdf, media_type="application/pdf", headers={
        "Content-Disposition": f'inline; filename="patrol-flight-{flight_id}.pdf"', "Cache-Control": "no-store"})
