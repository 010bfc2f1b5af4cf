"""A small offline basemap for the tests: an MBTiles 1.3 archive (SQLite) of PNG tiles drawn
with OpenCV around a point, each tile showing its own ``z/x/y`` so a screenshot tells which
tiles the map asked for."""

from __future__ import annotations

import math
import sqlite3
from pathlib import Path

import cv2
import numpy as np


def lonlat_to_tile(lon: float, lat: float, z: int) -> tuple[int, int]:
    """Web-Mercator XYZ tile containing ``(lon, lat)`` (degrees) at zoom ``z``."""
    n = 1 << z
    x = int((lon + 180.0) / 360.0 * n)
    lat_r = math.radians(lat)
    y = int((1.0 - math.asinh(math.tan(lat_r)) / math.pi) / 2.0 * n)
    return min(max(x, 0), n - 1), min(max(y, 0), n - 1)


def draw_tile(z: int, x: int, y: int) -> bytes:
    """A 256 px PNG: land colour, a border, a road-like diagonal and the label ``z/x/y``."""
    img = np.full((256, 256, 3), (208, 226, 214), np.uint8)  # BGR pale green
    cv2.rectangle(img, (0, 0), (255, 255), (120, 140, 130), 1)
    cv2.line(img, (0, 200), (255, 56), (90, 170, 240), 6, cv2.LINE_AA)
    cv2.putText(img, f"{z}/{x}/{y}", (12, 36), cv2.FONT_HERSHEY_SIMPLEX, 0.8, (60, 60, 60), 2, cv2.LINE_AA)
    ok, buf = cv2.imencode(".png", img)
    assert ok
    return buf.tobytes()


def make_mbtiles(path: Path, lon: float, lat: float, zooms: range = range(12, 17), span_deg: float = 0.004) -> Path:
    """Write ``path``: every tile of each zoom level that touches the box ``span_deg`` either side
    of ``(lon, lat)`` (TMS rows, as MBTiles stores them); its ``bounds`` metadata is that box, so
    a map that honours it asks for no tile the archive lacks. Returns ``path``."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.unlink(missing_ok=True)
    db = sqlite3.connect(path)
    db.executescript("CREATE TABLE metadata (name TEXT, value TEXT);"
                     "CREATE TABLE tiles (zoom_level INTEGER, tile_column INTEGER, tile_row INTEGER, tile_data BLOB);"
                     "CREATE UNIQUE INDEX tile_index ON tiles (zoom_level, tile_column, tile_row);")
    west, south, east, north = lon - span_deg, lat - span_deg, lon + span_deg, lat + span_deg
    meta = {"name": "test basemap", "format": "png", "type": "baselayer", "version": "1",
            "minzoom": str(zooms.start), "maxzoom": str(zooms.stop - 1), "attribution": "test tiles (OpenCV)",
            "bounds": f"{west},{south},{east},{north}", "center": f"{lon},{lat},{zooms.start + 2}"}
    db.executemany("INSERT INTO metadata VALUES (?, ?)", meta.items())
    for z in zooms:
        x0, y0 = lonlat_to_tile(west, north, z)
        x1, y1 = lonlat_to_tile(east, south, z)
        n = 1 << z
        for x in range(x0, x1 + 1):
            for y in range(y0, y1 + 1):
                db.execute("INSERT INTO tiles VALUES (?, ?, ?, ?)", (z, x, n - 1 - y, draw_tile(z, x, y)))
    db.commit()
    db.close()
    return path
