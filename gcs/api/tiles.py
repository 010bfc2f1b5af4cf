"""Basemaps of the dashboard map (issue #16): the offline MBTiles archive served by the ground
station, and what the page needs to know about the configured basemaps.

- ``GET /api/v1/tiles/{z}/{x}/{y}``  one tile of the MBTiles archive (setting ``map.mbtiles``):
  XYZ addressing (the archive stores TMS rows: ``row = 2**z - 1 - y``), content type from the
  archive's ``format`` metadata, 404 when the archive has no such tile, ``Cache-Control: private``
  (tiles are behind the same login as the rest of the dashboard);
- ``GET /api/v1/map/config``  the basemaps: the online XYZ template (setting ``map.tiles``) and
  the offline archive's zoom range, bounds and centre; neither means "plain grid".

The archive is opened read-only (SQLite URI ``mode=ro``): the ground station never writes to it,
and a missing or corrupt file gives one clear log line and 404s, never a crash.
"""

from __future__ import annotations

import hashlib
import logging
import sqlite3
import threading
from pathlib import Path
from typing import Annotated, Any
from urllib.parse import quote, urlsplit

from fastapi import APIRouter, Depends, HTTPException, Request
from fastapi import Path as PathParam
from fastapi.responses import Response
from pydantic import BaseModel

from gcs.auth.deps import require

__all__ = ["MBTiles", "MapConfig", "map_config", "router", "tile_origin"]

log = logging.getLogger(__name__)

router = APIRouter(prefix="/api/v1", tags=["map"])
Viewer = Annotated[Any, Depends(require("viewer"))]

#: raster formats a browser shows in an <img>; MBTiles "format" metadata -> media type
TILE_MEDIA = {"png": "image/png", "jpg": "image/jpeg", "jpeg": "image/jpeg", "webp": "image/webp"}
MAX_ZOOM = 24
TILE_URL = "/api/v1/tiles/{z}/{x}/{y}"


def tile_origin(template: str) -> str:
    """The CSP source of an XYZ URL template (``https://*.tile.example.org`` for a ``{s}``
    first label); raises ValueError naming what is wrong with the template."""
    probe = template.replace("{z}", "0").replace("{x}", "0").replace("{y}", "0").replace("{-y}", "0")
    parts = urlsplit(probe.replace("{s}", "s0"))
    if parts.scheme not in ("http", "https") or not parts.hostname:
        raise ValueError(f"map.tiles {template!r}: expected an http(s) URL template")
    if not all(p in template for p in ("{z}", "{x}")) or not ("{y}" in template or "{-y}" in template):
        raise ValueError(f"map.tiles {template!r}: the template needs {{z}}, {{x}} and {{y}} (or {{-y}})")
    netloc = urlsplit(probe).netloc
    if "{s}" in netloc:
        first, _, rest = netloc.partition(".")
        if first != "{s}" or not rest:
            raise ValueError(f"map.tiles {template!r}: {{s}} may only be the first label of the host")
        netloc = "*." + rest
    if any(c in netloc for c in "{}'; ,") or "@" in netloc:
        raise ValueError(f"map.tiles {template!r}: unexpected characters in the host")
    return f"{parts.scheme}://{netloc}"


class MBTiles:
    """A read-only MBTiles 1.3 archive (raster). Thread-safe: one connection behind a lock."""

    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        uri = "file:" + quote(str(self.path.resolve())) + "?mode=ro"
        self._db = sqlite3.connect(uri, uri=True, check_same_thread=False)
        self._lock = threading.Lock()
        self.metadata = self._read_metadata()
        fmt = str(self.metadata.get("format", "png")).lower()
        if fmt not in TILE_MEDIA:
            raise ValueError(f"{self.path}: tile format {fmt!r} is not a raster image the map can show "
                             f"({', '.join(sorted(TILE_MEDIA))})")
        self.media_type = TILE_MEDIA[fmt]

    def _read_metadata(self) -> dict[str, str]:
        try:
            with self._lock:
                rows = self._db.execute("SELECT name, value FROM metadata").fetchall()
                self._db.execute("SELECT 1 FROM tiles LIMIT 1").fetchall()
        except sqlite3.DatabaseError as exc:
            raise ValueError(f"{self.path}: not an MBTiles archive ({exc})") from exc
        return {str(k): str(v) for k, v in rows}

    def tile(self, z: int, x: int, y: int) -> bytes | None:
        """The tile at XYZ address ``z/x/y`` (row flipped to TMS), None when absent."""
        n = 1 << z
        if not (0 <= x < n and 0 <= y < n):
            return None
        with self._lock:
            row = self._db.execute(
                "SELECT tile_data FROM tiles WHERE zoom_level=? AND tile_column=? AND tile_row=?",
                (z, x, n - 1 - y)).fetchone()
        return None if row is None or row[0] is None else bytes(row[0])

    def zoom_range(self) -> tuple[int, int]:
        """``(min, max)`` zoom from the metadata, else from the tiles present."""
        try:
            return int(self.metadata["minzoom"]), int(self.metadata["maxzoom"])
        except (KeyError, ValueError):
            with self._lock:
                lo, hi = self._db.execute("SELECT MIN(zoom_level), MAX(zoom_level) FROM tiles").fetchone()
            return int(lo or 0), int(hi or 0)

    def close(self) -> None:
        with self._lock:
            self._db.close()


class OnlineTiles(BaseModel):
    url: str
    attribution: str
    subdomains: str
    max_zoom: int


class OfflineTiles(BaseModel):
    url: str
    attribution: str
    min_zoom: int
    max_zoom: int
    bounds: list[float] | None  # [west, south, east, north], degrees
    center: list[float] | None  # [lon, lat, zoom]
    name: str


class MapConfig(BaseModel):
    """The dashboard map's basemaps (both None: a plain metric grid, nothing fetched from
    outside) and which geographic resources this ground station serves (the page asks for
    nothing it would get a 404 for)."""

    online: OnlineTiles | None
    offline: OfflineTiles | None
    routes: bool = False          # GET /api/v1/routes
    flight_records: bool = False  # GET /api/v1/flights/{id}/track.geojson and /coverage


def _floats(text: str | None, n: int) -> list[float] | None:
    try:
        vals = [float(v) for v in str(text).split(",")]
    except ValueError:
        return None
    return vals if len(vals) == n else None


def archive(app: Any) -> MBTiles | None:
    """The app's MBTiles archive (``app.state.mbtiles``), opened on first use; None when not
    configured or unreadable (logged once)."""
    state = app.state
    if hasattr(state, "mbtiles"):
        return state.mbtiles
    settings = getattr(state, "settings", None)
    path = getattr(getattr(settings, "map", None), "mbtiles", None)
    state.mbtiles = None
    if path is not None:
        try:
            state.mbtiles = MBTiles(Path(path))
            log.info("offline basemap: %s (%s)", path, state.mbtiles.metadata.get("name", "unnamed"))
        except (OSError, ValueError, sqlite3.Error) as exc:
            log.error("map.mbtiles %s: offline basemap off (%s)", path, exc)
    return state.mbtiles


def map_config(app: Any) -> MapConfig:
    """The basemaps configured for ``app`` (settings ``map``)."""
    m = getattr(getattr(app.state, "settings", None), "map", None)
    online = None
    if m is not None and m.tiles:
        online = OnlineTiles(url=m.tiles, attribution=m.attribution, subdomains=m.subdomains, max_zoom=m.max_zoom)
    offline = None
    mb = archive(app)
    if mb is not None:
        lo, hi = mb.zoom_range()
        md = mb.metadata
        offline = OfflineTiles(url=TILE_URL, attribution=md.get("attribution", ""), min_zoom=lo, max_zoom=hi,
                               bounds=_floats(md.get("bounds"), 4), center=_floats(md.get("center"), 3),
                               name=md.get("name", mb.path.stem))
    paths = _route_paths(getattr(app, "routes", []))
    return MapConfig(online=online, offline=offline, routes="/api/v1/routes" in paths,
                     flight_records="/api/v1/flights/{flight_id}/track.geojson" in paths)


def _route_paths(routes: Any, depth: int = 0) -> set[str]:
    """Every path the app serves (included routers too: FastAPI may keep them as
    ``_IncludedRouter`` around the original router, whose routes carry the full path)."""
    out: set[str] = set()
    for r in routes:
        if hasattr(r, "path"):
            out.add(r.path)
        inner = getattr(r, "original_router", None)
        if inner is not None and depth < 8:
            out |= _route_paths(getattr(inner, "routes", []), depth + 1)
    return out


@router.get("/map/config", response_model=MapConfig, summary="The dashboard map's basemaps")
def get_map_config(request: Request, _: Viewer) -> MapConfig:
    return map_config(request.app)


@router.get("/tiles/{z}/{x}/{y}", response_class=Response, summary="One tile of the offline basemap (MBTiles)",
            responses={200: {"content": {"image/png": {}, "image/jpeg": {}, "image/webp": {}}}, 404: {}})
def get_tile(request: Request, _: Viewer, z: Annotated[int, PathParam(ge=0, le=MAX_ZOOM)],
             x: Annotated[int, PathParam(ge=0)], y: Annotated[int, PathParam(ge=0)]) -> Response:
    """Tile ``z/x/y`` (XYZ, as Leaflet asks) of the archive; 404 when there is none."""
    mb = archive(request.app)
    if mb is None:
        raise HTTPException(404, "no offline basemap configured (setting map.mbtiles)")
    try:
        data = mb.tile(z, x, y)
    except sqlite3.Error as exc:
        log.error("map.mbtiles %s: tile %d/%d/%d unreadable (%s)", mb.path, z, x, y, exc)
        data = None
    if data is None:
        raise HTTPException(404, f"no tile {z}/{x}/{y}", headers={"Cache-Control": "private, max-age=300"})
    etag = '"' + hashlib.blake2b(data, digest_size=12).hexdigest() + '"'
    headers = {"Cache-Control": "private, max-age=86400", "ETag": etag}
    if request.headers.get("if-none-match") == etag:
        return Response(status_code=304, headers=headers)
    return Response(data, media_type=mb.media_type, headers=headers)
