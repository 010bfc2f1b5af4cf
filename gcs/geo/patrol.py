"""Reading a flight's patrol record: its track as GeoJSON and its coverage of a stored route.

Which route a flight patrolled: the one given, else of the stored routes whose bounding box the
flight's footprints come near, the one it covered most (ties: the lower id). A flight with no
geodetic track (no home, no GPS: a lab rig) covers nothing.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from sqlalchemy import select
from sqlalchemy.orm import Session

from gcs.db.geo import Route, TrackPoint
from gcs.db.models import Flight
from gcs.geo.coverage import Coverage, Footprints, compute_coverage
from gcs.geo.store import list_routes, route_lines

__all__ = ["FlightNotFoundError", "RouteNotFoundError", "flight_coverage", "footprints", "track_feature", "track_points"]


class FlightNotFoundError(LookupError):
    """No flight with that id."""


class RouteNotFoundError(LookupError):
    """No route with that id."""


def track_points(s: Session, flight_id: int) -> tuple[Flight, list[TrackPoint]]:
    """The flight and its track points in time order; raises :class:`FlightNotFoundError`."""
    f = s.get(Flight, flight_id)
    if f is None:
        raise FlightNotFoundError(f"flight {flight_id} not found")
    pts = list(s.execute(select(TrackPoint).where(TrackPoint.flight_id == flight_id)
                         .order_by(TrackPoint.t)).scalars())
    return f, pts


def _r(v: float | None, nd: int) -> float | None:
    return None if v is None or not math.isfinite(v) else round(float(v), nd)


def track_feature(flight: Flight, pts: list[TrackPoint]) -> dict[str, Any]:
    """FeatureCollection with one LineString ``[lon, lat, alt_m]`` (points with a geodetic position),
    properties ``flight_id``, ``vehicle_id``, ``times`` (Unix s) and ``modes`` per vertex, plus the
    other telemetry per vertex (``height_m``, ``speed_mps``, ``heading_deg``, ``battery_pct``,
    ``link_q``, ``footprint_m``)."""
    geo = [p for p in pts if p.lat is not None and p.lon is not None]
    coords = [[round(float(p.lon or 0.0), 8), round(float(p.lat or 0.0), 8), _r(p.alt, 2) or 0.0] for p in geo]
    props: dict[str, Any] = {"flight_id": flight.id, "vehicle_id": flight.vehicle_id,
                             "times": [round(p.t, 3) for p in geo], "modes": [p.mode for p in geo]}
    for k in ("height_m", "speed_mps", "heading_deg", "battery_pct", "link_q", "footprint_m"):
        props[k] = [_r(getattr(p, k), 2) for p in geo]
    feature = {"type": "Feature", "geometry": {"type": "LineString", "coordinates": coords}, "properties": props}
    return {"type": "FeatureCollection", "features": [feature]}


def footprints(pts: list[TrackPoint]) -> Footprints:
    def col(name: str) -> np.ndarray:
        return np.array([np.nan if getattr(p, name) is None else getattr(p, name) for p in pts], dtype=np.float64)

    return Footprints(col("t"), col("fp_lat"), col("fp_lon"), col("footprint_m"))


def _near(route: Route, fp: Footprints) -> bool:
    if not len(fp.t):
        return False
    margin = float(np.max(fp.radius)) / 111_000.0 + 1e-4  # degrees of latitude; generous in longitude
    cos = max(math.cos(math.radians(float(np.mean(fp.lat)))), 1e-3)
    return bool(np.any((fp.lat >= route.min_lat - margin) & (fp.lat <= route.max_lat + margin)
                       & (fp.lon >= route.min_lon - margin / cos) & (fp.lon <= route.max_lon + margin / cos)))


def scaled_step(flight: Flight, step_full_m: float) -> float:
    """The coverage sampling step of ``flight``: ``step_full_m`` (full-size metres) times the scale of
    the flight's mission (test rig 1:50: 1 m -> 2 cm)."""
    from gcs.detect.ground import mission_scale
    from onboard.mission import Mission

    try:
        mission = Mission.model_validate(flight.mission or {})
    except ValueError:
        mission = Mission()
    return float(step_full_m) * mission_scale(mission)


def flight_coverage(s: Session, flight_id: int, route_id: int | None = None,
                    step_full_m: float = 1.0) -> tuple[Route | None, Coverage]:
    """The route the flight patrolled (module doc) and its coverage, sampled every ``step_full_m``
    full-size metres (:func:`scaled_step`); raises :class:`FlightNotFoundError` or
    :class:`RouteNotFoundError` (an explicit ``route_id`` that does not exist)."""
    flight, pts = track_points(s, flight_id)
    step_m = scaled_step(flight, step_full_m)
    fp = footprints(pts).usable()
    if route_id is not None:
        route = s.get(Route, route_id)
        if route is None:
            raise RouteNotFoundError(f"route {route_id} not found")
        candidates = [route]
    else:
        candidates = [r for r in list_routes(s) if _near(r, fp)]
    best: tuple[Route | None, Coverage] = (None, Coverage(0.0, 0.0))
    for r in candidates:
        cov = compute_coverage(route_lines(r), fp, step_m)
        if best[0] is None or cov.covered_m > best[1].covered_m:
            best = (r, cov)
    return best
