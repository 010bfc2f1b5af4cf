"""A mission built from a stored route: the route in the aircraft's local frame.

The aircraft works in the local NED frame of its autopilot, whose origin is home. The stored route
(WGS84 lon/lat) is converted with pymap3d ``geodetic2ned`` around that home, every vertex taken
on the ground at home's height, the centre line ``height_m`` above it (``down = -height_m``),
and written as ``mission.json``'s ``route`` entry in the form
:func:`onboard.perception.rgb_method.load_route` reads: ``{"up": [0, 0, -1], "pipelines":
[{"points": [[north, east, down], ...], "height": h}]}``. The RGB method (thesis 4.2) then has
its known route, and the mission's pipe sizes and right-of-way come from the stored route.

For a route far from home the flat-ground assumption costs ``d^2 / 2R`` of height (8 mm at 10 km),
nothing horizontally: pymap3d's conversion is exact on the ellipsoid.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pymap3d

from gcs.db.geo import Route
from gcs.geo.store import route_lines

__all__ = ["mission_from_route", "route_to_local"]


def route_to_local(route: Route, home: tuple[float, float, float]) -> dict[str, Any]:
    """The route's lines in local NED around ``home`` = (lat, lon, alt), load_route form (module doc)."""
    lat0, lon0, alt0 = (float(v) for v in home)
    pipelines = []
    for a in route_lines(route):
        n, e, d = pymap3d.geodetic2ned(a[:, 1], a[:, 0], np.full(len(a), alt0), lat0, lon0, alt0)
        pts = np.column_stack([n, e, np.asarray(d, dtype=np.float64) - float(route.height_m)])
        pipelines.append({"points": np.round(pts, 3).tolist(), "height": float(route.height_m)})
    return {"up": [0.0, 0.0, -1.0], "frame": "local_ned", "home": {"lat": lat0, "lon": lon0, "alt": alt0},
            "route_id": route.id, "pipelines": pipelines}


def mission_from_route(route: Route, home: tuple[float, float, float],
                       min_visible_length_m: float | None = None) -> dict[str, Any]:
    """``mission.json`` (full scale) for flying ``route`` from ``home``: pipe diameter, highest pipe
    top (axis height + radius), ROW half-width, and the route in the local frame.
    ``min_visible_length_m`` default: 12.5 pipe diameters (the test rig's 0.3 m for a 1.2 cm pipe
    is 25 diameters; half that at full size, where the camera sees less of the pipe per frame)."""
    mvl = min_visible_length_m if min_visible_length_m is not None else 12.5 * route.diameter_m
    return {"pipe_diameter": route.diameter_m, "pipe_max_height": round(route.height_m + route.diameter_m / 2, 4),
            "row_distance": route.row_width_m / 2.0, "min_visible_length": round(mvl, 3), "scale": "full scale",
            "route": route_to_local(route, home)}


#: stored routes farther than this from home are not this flight's (m); a day's patrol is tens of km
SEED_RADIUS_M = 50_000.0


def route_segments_ned(route: Route, home: tuple[float, float, float]) -> Any:
    """``(M, 2, 3)`` centre-line segments of ``route`` in local NED around ``home`` (metres)."""
    segs = []
    for p in route_to_local(route, home)["pipelines"]:
        pts = np.asarray(p["points"], dtype=np.float64)
        segs.append(np.stack([pts[:-1], pts[1:]], axis=1))
    return np.concatenate(segs) if segs else np.zeros((0, 2, 3))


def seed_route_memory(memory: Any, routes: list[Route], home: tuple[float, float, float], t: float) -> int:
    """Put the stored routes near ``home`` into a detector's route memory
    (:class:`gcs.detect.row.RouteMemory`, world frame = local NED): the right-of-way is then known
    where the pipe is out of view (thesis 5.2: the ROW decision needs the centre line). The seeded
    segments carry a time far in the future, so the memory's age limit never drops them; as the
    memory ages out from its oldest entry, the flight's own segments stored after the seeds are
    then kept too, bounded by ``max_segments`` alone. Returns the number of segments seeded."""
    segs = [s for r in routes for s in [route_segments_ned(r, home)]
            if len(s) and float(np.min(np.hypot(s[:, :, 0], s[:, :, 1]))) <= SEED_RADIUS_M]
    if not segs:
        return 0
    world = np.concatenate(segs)
    memory.seed(world, t + 1e9)
    return int(len(world))
