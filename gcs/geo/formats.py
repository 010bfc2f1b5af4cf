"""Pipeline routes from GIS files: GeoJSON (RFC 7946), KML, GPX and zipped ESRI shapefiles.

    lines = parse_route_file(data, "route.kml")       # -> RouteLines, or raises RouteFileError

Every reader returns the centre lines as WGS84 ``(N, 2)`` arrays of ``[lon, lat]`` degrees;
:func:`validate_lines` then refuses what is not a pipeline route. Each refusal is a
:class:`RouteFileError` whose message is one line, ``"<file>: <reason>"``; nothing is stored.

Untrusted input (an operator's upload):

- size: the file is refused above ``RouteLimits.max_bytes`` before it is parsed, and above
  ``max_vertices`` vertices before any array is built (a 10 MB list of points);
- XML (KML, GPX) is parsed by defusedxml, which refuses entity declarations (billion laughs,
  quadratic blow-up) and external entities; gpxpy only sees a document defusedxml accepted;
- JSON nesting is bounded (``MAX_DEPTH``); a zip is read entry by entry with the declared and
  the real uncompressed sizes bounded (zip bombs);
- coordinates: finite, longitude in [-180, 180] and latitude in [-90, 90] (projected metres
  are refused as a wrong CRS), a GeoJSON ``crs`` member other than WGS84 and a shapefile
  ``.prj`` that is not geographic WGS84 are refused too.
"""

from __future__ import annotations

import io
import json
import zipfile
from dataclasses import dataclass, field
from pathlib import PurePath
from typing import Any

import numpy as np

__all__ = ["FORMATS", "RouteFileError", "RouteLimits", "RouteLines", "detect_format", "parse_route_file",
           "validate_lines"]

FORMATS = ("geojson", "kml", "gpx", "shp")
_SUFFIXES = {".geojson": "geojson", ".json": "geojson", ".kml": "kml", ".gpx": "gpx", ".zip": "shp",
             ".shp": "shp"}
#: deepest JSON nesting followed (FeatureCollection > Feature > GeometryCollection > ... ): 32 is
#: far beyond any real file and keeps a crafted deep document from recursing without bound
MAX_DEPTH = 32
#: ``crs`` names meaning WGS84 longitude/latitude (RFC 7946 dropped the member; GDAL still writes CRS84)
_WGS84_NAMES = {"urn:ogc:def:crs:ogc:1.3:crs84", "urn:ogc:def:crs:ogc::crs84", "crs84", "epsg:4326",
                "urn:ogc:def:crs:epsg::4326", "http://www.opengis.net/def/crs/ogc/1.3/crs84"}


class RouteFileError(ValueError):
    """A route file that cannot be imported; ``str()`` is ``"<file>: <reason>"`` on one line."""

    def __init__(self, name: str, reason: str):
        self.file = name
        self.reason = " ".join(str(reason).split())
        super().__init__(f"{name}: {self.reason}")


@dataclass(frozen=True)
class RouteLimits:
    """Bounds on an imported route.

    ``max_bytes`` 16 MiB: a 1000 km route at 10 m vertex spacing is ~3 MB of GeoJSON.
    ``max_vertices`` 200 000: 2000 km at 10 m spacing, far beyond one patrol (thesis 3.2.1:
    tens of km a day); past it the file is refused rather than simplified behind the user's back.
    """

    max_bytes: int = 16 * 1024 * 1024
    max_vertices: int = 200_000


@dataclass
class RouteLines:
    """Centre lines ``(N_i, 2)`` lon/lat degrees, and the name the file gives the route (if any)."""

    lines: list[np.ndarray]
    name: str | None = None
    format: str = "geojson"
    warnings: list[str] = field(default_factory=list)

    @property
    def vertices(self) -> int:
        return int(sum(len(a) for a in self.lines))


def detect_format(filename: str, fmt: str | None = None) -> str:
    """``fmt`` (one of :data:`FORMATS`) or the one the file name's suffix names."""
    if fmt:
        f = fmt.lower().strip(".")
        f = {"json": "geojson", "zip": "shp", "shapefile": "shp"}.get(f, f)
        if f not in FORMATS:
            raise RouteFileError(filename, f"unknown format {fmt!r} (one of {', '.join(FORMATS)})")
        return f
    suffix = PurePath(filename).suffix.lower()
    if suffix not in _SUFFIXES:
        raise RouteFileError(filename, f"cannot tell the format from {suffix or 'no suffix'!r}: "
                                       f"give one of {', '.join(FORMATS)}")
    return _SUFFIXES[suffix]


def parse_route_file(data: bytes, filename: str, fmt: str | None = None,
                     limits: RouteLimits | None = None) -> RouteLines:
    """Read and validate a route file (see the module doc). Raises :class:`RouteFileError`."""
    limits = limits or RouteLimits()
    kind = detect_format(filename, fmt)
    if len(data) > limits.max_bytes:
        raise RouteFileError(filename, f"file of {len(data)} bytes is over the {limits.max_bytes}-byte limit")
    if not data.strip():
        raise RouteFileError(filename, "empty file")
    reader = {"geojson": _read_geojson, "kml": _read_kml, "gpx": _read_gpx, "shp": _read_shapefile}[kind]
    route = reader(data, filename, limits)
    route.format = kind
    route.lines = validate_lines(route.lines, filename, limits)
    return route


# ------------------------------------------------------------------ GeoJSON
def _read_geojson(data: bytes, name: str, limits: RouteLimits) -> RouteLines:
    try:
        doc = json.loads(data)
    except (ValueError, RecursionError) as exc:
        raise RouteFileError(name, f"malformed JSON ({exc})") from exc
    if not isinstance(doc, dict) or "type" not in doc:
        raise RouteFileError(name, "not a GeoJSON object (no 'type')")
    lines: list[list[Any]] = []
    _collect_geojson(doc, name, lines, 0, limits)
    title = doc.get("name") if isinstance(doc.get("name"), str) else None
    if title is None and doc.get("type") == "Feature" and isinstance(doc.get("properties"), dict):
        title = doc["properties"].get("name") if isinstance(doc["properties"].get("name"), str) else None
    return RouteLines([_positions(c, name) for c in lines], title)


def _check_crs(obj: dict[str, Any], name: str) -> None:
    crs = obj.get("crs")
    if crs is None:
        return
    props = crs.get("properties") if isinstance(crs, dict) else None
    crs_name = props.get("name") if isinstance(props, dict) else None
    if not isinstance(crs_name, str) or crs_name.strip().lower() not in _WGS84_NAMES:
        raise RouteFileError(name, f"wrong CRS {crs_name or crs!r}: GeoJSON routes must be WGS84 longitude/latitude "
                                   "(RFC 7946; reproject, e.g. ogr2ogr -t_srs EPSG:4326)")


def _collect_geojson(obj: Any, name: str, out: list[list[Any]], depth: int, limits: RouteLimits) -> None:
    """Append the coordinate lists of every LineString / MultiLineString part under ``obj``."""
    if depth > MAX_DEPTH:
        raise RouteFileError(name, f"GeoJSON nested deeper than {MAX_DEPTH} levels")
    if not isinstance(obj, dict):
        return
    _check_crs(obj, name)
    kind = obj.get("type")
    if kind == "FeatureCollection":
        feats = obj.get("features")
        if not isinstance(feats, list):
            raise RouteFileError(name, "FeatureCollection without a 'features' list")
        for f in feats:
            _collect_geojson(f, name, out, depth + 1, limits)
    elif kind == "Feature":
        _collect_geojson(obj.get("geometry"), name, out, depth + 1, limits)
    elif kind == "GeometryCollection":
        for g in obj.get("geometries") or []:
            _collect_geojson(g, name, out, depth + 1, limits)
    elif kind in ("LineString", "MultiLineString"):
        coords = obj.get("coordinates")
        parts = [coords] if kind == "LineString" else coords
        if not isinstance(parts, list) or not all(isinstance(p, list) for p in parts):
            raise RouteFileError(name, f"{kind} without a list of positions")
        out.extend(parts)
        _check_count(sum(len(p) for p in out), name, limits)


def _check_count(n: int, name: str, limits: RouteLimits) -> None:
    if n > limits.max_vertices:
        raise RouteFileError(name, f"more than {limits.max_vertices} vertices (simplify the route first)")


def _positions(coords: list[Any], name: str) -> np.ndarray:
    """GeoJSON positions ``[[lon, lat(, alt)], ...]`` -> ``(N, 2)`` float array."""
    try:
        return np.array([[float(p[0]), float(p[1])] for p in coords], dtype=np.float64).reshape(-1, 2)
    except (TypeError, ValueError, IndexError, KeyError) as exc:
        raise RouteFileError(name, f"a position is not [longitude, latitude] ({exc})") from exc


# ---------------------------------------------------------------------- XML
def _parse_xml(data: bytes, name: str) -> Any:
    """The root element, parsed by defusedxml (no entity declarations, no external references)."""
    from defusedxml import DefusedXmlException
    from defusedxml import ElementTree as SafeET

    try:
        return SafeET.fromstring(data)
    except DefusedXmlException as exc:
        raise RouteFileError(name, f"refused XML ({type(exc).__name__}: entities and external references "
                                   "are not accepted)") from exc
    except Exception as exc:  # noqa: BLE001 - xml.etree.ElementTree.ParseError and expat errors
        raise RouteFileError(name, f"malformed XML ({exc})") from exc


def _local(tag: Any) -> str:
    return tag.rsplit("}", 1)[-1] if isinstance(tag, str) else ""


def _read_kml(data: bytes, name: str, limits: RouteLimits) -> RouteLines:
    root = _parse_xml(data, name)
    if _local(root.tag) != "kml":
        raise RouteFileError(name, f"not a KML document (root element <{_local(root.tag)}>)")
    lines, count, title = [], 0, None
    for el in root.iter():
        tag = _local(el.tag)
        if tag == "name" and title is None and el.text and el.text.strip():
            title = el.text.strip()
        if tag != "LineString":
            continue
        coords = next((c for c in el if _local(c.tag) == "coordinates"), None)
        tokens = (coords.text or "").split() if coords is not None else []
        count += len(tokens)
        _check_count(count, name, limits)
        try:
            lines.append(np.array([[float(v) for v in t.split(",")[:2]] for t in tokens],
                                  dtype=np.float64).reshape(-1, 2))
        except ValueError as exc:
            raise RouteFileError(name, f"KML coordinates are not 'lon,lat[,alt]' tuples ({exc})") from exc
    return RouteLines(lines, title)


def _read_gpx(data: bytes, name: str, limits: RouteLimits) -> RouteLines:
    root = _parse_xml(data, name)  # defusedxml first: gpxpy's own parser is not hardened
    if _local(root.tag) != "gpx":
        raise RouteFileError(name, f"not a GPX document (root element <{_local(root.tag)}>)")
    _check_count(sum(1 for el in root.iter() if _local(el.tag) in ("trkpt", "rtept")), name, limits)
    import gpxpy
    import gpxpy.gpx

    try:
        gpx = gpxpy.parse(data.decode("utf-8-sig"))
    except (gpxpy.gpx.GPXException, UnicodeDecodeError, ValueError) as exc:
        raise RouteFileError(name, f"malformed GPX ({exc})") from exc
    lines = [np.array([[p.longitude, p.latitude] for p in seg.points], dtype=np.float64).reshape(-1, 2)
             for trk in gpx.tracks for seg in trk.segments]
    lines += [np.array([[p.longitude, p.latitude] for p in rte.points], dtype=np.float64).reshape(-1, 2)
              for rte in gpx.routes]
    names: list[str | None] = [t.name for t in gpx.tracks] + [r.name for r in gpx.routes]
    title = gpx.name or next((n for n in names if n), None)
    return RouteLines(lines, title)


# ---------------------------------------------------------------- shapefile
_SHP_LINE_TYPES = {3, 13, 23}  # POLYLINE, POLYLINEZ, POLYLINEM


def _zip_members(data: bytes, name: str, limits: RouteLimits) -> dict[str, bytes]:
    """``{suffix: bytes}`` of the first .shp and its .shx / .dbf / .prj in a zip, sizes bounded."""
    try:
        zf = zipfile.ZipFile(io.BytesIO(data))
    except zipfile.BadZipFile as exc:
        raise RouteFileError(name, f"not a zip archive ({exc}); zip the .shp, .shx, .dbf and .prj") from exc
    shp = next((i for i in zf.infolist() if i.filename.lower().endswith(".shp")), None)
    if shp is None:
        raise RouteFileError(name, "no .shp file in the zip archive")
    stem = shp.filename[:-4]
    out: dict[str, bytes] = {}
    for info in zf.infolist():
        low = info.filename.lower()
        if low[:-4] != stem.lower() or low[-4:] not in (".shp", ".shx", ".dbf", ".prj"):
            continue
        if info.file_size > limits.max_bytes:
            raise RouteFileError(name, f"{info.filename} unpacks to {info.file_size} bytes (limit {limits.max_bytes})")
        with zf.open(info) as f:
            blob = f.read(limits.max_bytes + 1)
        if len(blob) > limits.max_bytes:
            raise RouteFileError(name, f"{info.filename} unpacks past {limits.max_bytes} bytes")
        out[low[-4:]] = blob
    return out


def _check_prj(prj: bytes | None, name: str) -> None:
    if prj is None:
        return
    wkt = prj.decode("latin-1").upper()
    if "PROJCS" in wkt or "GEOGCS" not in wkt or "WGS" not in wkt:
        head = " ".join(wkt.split())[:60]
        raise RouteFileError(name, f"wrong CRS in the .prj ({head}...): routes must be WGS84 longitude/latitude "
                                   "(reproject, e.g. ogr2ogr -t_srs EPSG:4326)")


def _read_shapefile(data: bytes, name: str, limits: RouteLimits) -> RouteLines:
    import shapefile

    members = _zip_members(data, name, limits)
    _check_prj(members.get(".prj"), name)
    try:
        rd = shapefile.Reader(shp=io.BytesIO(members[".shp"]), shx=io.BytesIO(members[".shx"]) if ".shx" in members
                              else None, dbf=io.BytesIO(members[".dbf"]) if ".dbf" in members else None)
        if rd.shapeType not in _SHP_LINE_TYPES:
            raise RouteFileError(name, f"shapefile of {rd.shapeTypeName} shapes, not polylines")
        lines: list[np.ndarray] = []
        count = 0
        for shape in rd.iterShapes():
            pts = np.asarray(shape.points, dtype=np.float64).reshape(-1, 2)
            count += len(pts)
            _check_count(count, name, limits)
            bounds = [*shape.parts, len(pts)] if len(pts) else []
            lines += [pts[a:b] for a, b in zip(bounds[:-1], bounds[1:], strict=False)]
    except RouteFileError:
        raise
    except Exception as exc:  # noqa: BLE001 - pyshp raises ShapefileException, struct.error, ValueError ...
        raise RouteFileError(name, f"malformed shapefile ({type(exc).__name__}: {exc})") from exc
    return RouteLines(lines, PurePath(name).stem)


# --------------------------------------------------------------- validation
def validate_lines(lines: list[np.ndarray], name: str, limits: RouteLimits | None = None) -> list[np.ndarray]:
    """The route's lines, consecutive duplicate vertices removed; refuses what is no route.

    Refused: no line at all, more than ``max_vertices``, a non-finite coordinate, coordinates
    outside longitude [-180, 180] / latitude [-90, 90] (projected metres), a line of one
    distinct vertex, and a line that crosses itself (a pipeline never does: random or shuffled
    points do; shapely's ``is_simple``, GEOS). Separate lines may cross (pipelines crossing).
    """
    limits = limits or RouteLimits()
    lines = [np.asarray(a, dtype=np.float64).reshape(-1, 2) for a in lines]
    lines = [a for a in lines if len(a)]
    if not lines:
        raise RouteFileError(name, "no line in the file (a route is a LineString / MultiLineString, KML "
                                   "LineString, GPX track or route, or shapefile polyline)")
    _check_count(sum(len(a) for a in lines), name, limits)
    allpts = np.concatenate(lines)
    if not np.all(np.isfinite(allpts)):
        raise RouteFileError(name, "a coordinate is not a finite number")
    bad = (np.abs(allpts[:, 0]) > 180) | (np.abs(allpts[:, 1]) > 90)
    if bad.any():
        x, y = allpts[np.argmax(bad)]
        raise RouteFileError(name, f"coordinates outside longitude/latitude ranges (e.g. {x:g}, {y:g}): a projected "
                                   "CRS? routes must be WGS84 longitude/latitude")
    out = []
    for i, a in enumerate(lines):
        keep = np.r_[True, np.any(np.diff(a, axis=0) != 0, axis=1)]
        a = a[keep]
        if len(a) < 2:
            raise RouteFileError(name, f"line {i + 1} has fewer than two distinct vertices")
        out.append(a)
    _check_simple(out, name)
    return out


def _check_simple(lines: list[np.ndarray], name: str) -> None:
    import shapely

    simple = shapely.is_simple([shapely.LineString(a) for a in lines])
    for i, ok in enumerate(np.atleast_1d(simple)):
        if not ok:
            raise RouteFileError(name, f"line {i + 1} crosses itself: not a pipeline route (shuffled or garbage "
                                       "vertices?)")
