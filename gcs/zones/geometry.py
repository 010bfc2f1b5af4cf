"""GeoJSON Polygon / MultiPolygon validation and point-in-polygon (even-odd rule, holes).

Coordinates are 2D positions ``[x, y]``: longitude, latitude degrees for ``wgs84`` zones
(RFC 7946 order), ``[east, north]`` metres for ``local_ned`` zones. A point on an edge counts
as inside within floating-point rounding (the ray test is half-open); at the sub-millimetre
level that is irrelevant next to an intruder's position error (centimetres at rig scale).

Limits (attacker-supplied bodies): at most :data:`MAX_VERTICES` vertices in all; rings must
be closed (first == last), have >= 4 positions and finite numbers; WGS84 within its ranges.
No antimeridian handling: a zone crossing +-180 deg must be split into a MultiPolygon.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

__all__ = ["MAX_VERTICES", "contains", "polygons", "validate_geometry"]

MAX_VERTICES = 10000


def _ring(ring: Any, frame: str, where: str) -> np.ndarray:
    if not isinstance(ring, list) or len(ring) < 4:
        raise ValueError(f"{where}: a linear ring needs at least 4 positions")
    try:
        arr = np.array([[float(p[0]), float(p[1])] for p in ring], dtype=np.float64)
    except (TypeError, ValueError, IndexError) as exc:
        raise ValueError(f"{where}: positions must be [x, y] numbers") from exc
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{where}: coordinates must be finite")
    if not np.array_equal(arr[0], arr[-1]):
        raise ValueError(f"{where}: a linear ring must be closed (first position == last)")
    if frame == "wgs84" and (np.any(np.abs(arr[:, 0]) > 180) or np.any(np.abs(arr[:, 1]) > 90)):
        raise ValueError(f"{where}: WGS84 positions are [longitude, latitude] in degrees")
    return arr


def polygons(geometry: dict[str, Any], frame: str) -> list[list[np.ndarray]]:
    """The polygons of a GeoJSON Polygon/MultiPolygon as lists of rings (outer first);
    raises ValueError (one line) on anything else."""
    if not isinstance(geometry, dict):
        raise ValueError("geometry must be a GeoJSON object")
    kind, coords = geometry.get("type"), geometry.get("coordinates")
    polys: list[Any] | None
    if kind == "Polygon":
        polys = [coords]
    elif kind == "MultiPolygon":
        polys = coords if isinstance(coords, list) else None
    else:
        raise ValueError("geometry type must be Polygon or MultiPolygon")
    if not isinstance(polys, list) or not polys:
        raise ValueError("geometry coordinates are missing")
    count = sum(len(r) for p in polys if isinstance(p, list) for r in p if isinstance(r, list))
    if count > MAX_VERTICES:
        raise ValueError(f"geometry has {count} positions, more than {MAX_VERTICES}")
    out = []
    for i, poly in enumerate(polys):
        if not isinstance(poly, list) or not poly:
            raise ValueError(f"polygon {i}: needs at least its outer ring")
        out.append([_ring(r, frame, f"polygon {i} ring {j}") for j, r in enumerate(poly)])
    return out


def validate_geometry(geometry: dict[str, Any], frame: str) -> dict[str, Any]:
    """The geometry normalised to plain floats (raises ValueError)."""
    polys = polygons(geometry, frame)
    coords = [[r.tolist() for r in p] for p in polys]
    if geometry["type"] == "Polygon":
        return {"type": "Polygon", "coordinates": coords[0]}
    return {"type": "MultiPolygon", "coordinates": coords}


def _inside_ring(ring: np.ndarray, x: float, y: float) -> bool:
    """Even-odd ray test (vectorised over the ring's edges)."""
    x0, y0 = ring[:-1, 0], ring[:-1, 1]
    x1, y1 = ring[1:, 0], ring[1:, 1]
    crosses = (y0 > y) != (y1 > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        xs = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
    return bool(np.count_nonzero(crosses & (x < xs)) % 2)


def contains(polys: list[list[np.ndarray]], x: float, y: float) -> bool:
    """Is ``(x, y)`` inside any polygon (inside its outer ring and outside its holes)?"""
    if not (math.isfinite(x) and math.isfinite(y)):
        return False
    return any(_inside_ring(rings[0], x, y) and not any(_inside_ring(h, x, y) for h in rings[1:]) for rings in polys)
