"""Stored pipeline routes: save an imported route, read it back as a GeoJSON Feature.

Lengths are metres along the route, measured in a local ENU tangent plane at the route's first
vertex (pymap3d ``geodetic2enu`` on the WGS84 ellipsoid): for a 50 km route the flattening
error is below 1e-4 relative (``(L / 2R)^2``), far under the vertex spacing of any GIS file.
Lengths are taken on the ellipsoid surface (GIS lines carry no height): 1.6e-5 shorter per 100 m
of terrain height, 8 cm over 5 km at 1000 m.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np
import pymap3d
from sqlalchemy import select
from sqlalchemy.orm import Session

from gcs.db.geo import Route
from gcs.geo.formats import RouteLines

__all__ = ["RouteParams", "enu_lines", "line_geometry", "line_lengths", "list_routes", "mission_defaults", "route_feature",
           "route_lines", "save_route"]


@dataclass(frozen=True)
class RouteParams:
    """What a GIS file does not say about the pipe: diameter, height of its axis above the ground
    and the right-of-way width (metres). Defaults: the mission's (``onboard.mission.Mission``)."""

    name: str | None = None
    diameter_m: float | None = None
    height_m: float | None = None
    row_width_m: float | None = None


def mission_defaults(mission: Any = None) -> dict[str, float]:
    """Full-size pipe diameter, axis height and ROW width (metres) of ``mission`` (an
    ``onboard.mission.Mission``; default: mission.json's defaults), scaled to full size by the
    mission's scale (test rig 1:50 -> x50): a GIS route is always at full size."""
    from gcs.detect.ground import mission_scale
    from onboard.mission import Mission

    m = mission or Mission()
    k = 1.0 / mission_scale(m)
    return {"diameter_m": round(float(m.pipe_diameter) * k, 4),
            "height_m": round(max(float(m.pipe_max_height) - float(m.pipe_radius), 0.0) * k, 4),
            "row_width_m": round(2.0 * float(m.row_distance) * k, 4)}


def enu_lines(lines: list[np.ndarray], ref: tuple[float, float] | None = None) -> tuple[list[np.ndarray],
                                                                                        tuple[float, float]]:
    """Lines ``(N, 2)`` lon/lat -> east/north metres around ``ref`` = (lat, lon) (default: first vertex)."""
    if ref is None:
        ref = (float(lines[0][0, 1]), float(lines[0][0, 0]))
    out = []
    for a in lines:
        e, n, _ = pymap3d.geodetic2enu(a[:, 1], a[:, 0], np.zeros(len(a)), ref[0], ref[1], 0.0)
        out.append(np.column_stack([np.asarray(e, dtype=np.float64), np.asarray(n, dtype=np.float64)]))
    return out, ref


def line_lengths(lines: list[np.ndarray]) -> list[float]:
    """Length of each lon/lat line, metres (see module doc)."""
    metric, _ = enu_lines(lines)
    return [float(np.sum(np.hypot(*np.diff(a, axis=0).T))) for a in metric]


def line_geometry(lines: list[np.ndarray]) -> dict[str, Any]:
    """GeoJSON LineString (one line) or MultiLineString of lon/lat lines."""
    coords = [np.round(a, 9).tolist() for a in lines]  # 0.1 mm: a 1:50 rig route keeps its shape
    if len(coords) == 1:
        return {"type": "LineString", "coordinates": coords[0]}
    return {"type": "MultiLineString", "coordinates": coords}


def route_lines(route: Route) -> list[np.ndarray]:
    """The stored geometry as ``(N, 2)`` lon/lat arrays."""
    g = route.geometry
    parts = [g["coordinates"]] if g["type"] == "LineString" else g["coordinates"]
    return [np.asarray(p, dtype=np.float64)[:, :2] for p in parts]


def save_route(s: Session, parsed: RouteLines, params: RouteParams, source_file: str | None = None,
               created_by: str | None = None, mission: Any = None) -> Route:
    """Store ``parsed`` (validated by :func:`gcs.geo.formats.parse_route_file`) and commit;
    pipe sizes not in ``params`` come from :func:`mission_defaults`."""
    d = mission_defaults(mission)
    for k in d:
        v = getattr(params, k)
        if v is not None:
            if not (np.isfinite(v) and v >= 0):
                raise ValueError(f"{k} must be a finite number >= 0, got {v}")
            d[k] = float(v)
    allpts = np.concatenate(parsed.lines)
    name = params.name or parsed.name or (source_file or "route")
    row = Route(name=str(name)[:200], geometry=line_geometry(parsed.lines), length_m=float(sum(line_lengths(parsed.lines))),
                vertices=int(len(allpts)), min_lon=float(allpts[:, 0].min()), min_lat=float(allpts[:, 1].min()),
                max_lon=float(allpts[:, 0].max()), max_lat=float(allpts[:, 1].max()),
                source_file=(source_file or None) and str(source_file)[:255], source_format=parsed.format,
                created_at=time.time(), created_by=created_by, **d)
    s.add(row)
    s.commit()
    return row


def route_feature(route: Route) -> dict[str, Any]:
    """The route as a GeoJSON Feature (API contract: id, name, diameter_m, height_m, row_width_m,
    length_m, created_at ISO 8601 UTC)."""
    created = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(route.created_at))
    return {"type": "Feature", "id": route.id, "geometry": route.geometry,
            "bbox": [route.min_lon, route.min_lat, route.max_lon, route.max_lat],
            "properties": {"id": route.id, "name": route.name, "diameter_m": route.diameter_m,
                           "height_m": route.height_m, "row_width_m": route.row_width_m,
                           "length_m": round(route.length_m, 2), "created_at": created}}


def list_routes(s: Session) -> list[Route]:
    return list(s.execute(select(Route).order_by(Route.id)).scalars())
