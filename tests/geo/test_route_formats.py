"""Route import from GIS files: each format reads the same line; each bad input is one clear line."""

from __future__ import annotations

import io
import json
import zipfile

import numpy as np
import pytest
from routefiles import (
    BILLION_LAUGHS,
    EXTERNAL_ENTITY,
    UTM_PRJ,
    enu_length,
    geojson_bytes,
    gpx_bytes,
    kml_bytes,
    route_enu,
    route_lonlat,
    shapefile_zip,
)

from gcs.geo.formats import RouteFileError, RouteLimits, parse_route_file
from gcs.geo.store import line_lengths

PTS = route_lonlat()


@pytest.mark.parametrize(("name", "data"), [
    ("line.geojson", geojson_bytes()), ("line.kml", kml_bytes()), ("line.gpx", gpx_bytes()),
    ("line.zip", shapefile_zip()),
])
def test_each_format_reads_the_same_line(name: str, data: bytes) -> None:
    r = parse_route_file(data, name)
    assert len(r.lines) == 1
    np.testing.assert_allclose(r.lines[0], PTS, atol=1e-7)
    assert r.format == {"geojson": "geojson", "kml": "kml", "gpx": "gpx", "zip": "shp"}[name.split(".")[1]]
    assert line_lengths(r.lines)[0] == pytest.approx(enu_length(route_enu()), abs=0.05)


def test_names_come_from_the_files() -> None:
    assert parse_route_file(geojson_bytes(name="Feature A"), "a.geojson").name is None  # collection: no name
    assert parse_route_file(kml_bytes(name="Line K"), "k.kml").name == "Line K"
    assert parse_route_file(gpx_bytes(name="Line G"), "g.gpx").name == "Line G"


def test_multilinestring_gives_two_lines_and_bare_geometries_are_accepted() -> None:
    r = parse_route_file(geojson_bytes(multi=True), "m.geojson")
    assert len(r.lines) == 2 and r.vertices == len(PTS) + 1
    bare = json.dumps({"type": "LineString", "coordinates": PTS.tolist()}).encode()
    assert parse_route_file(bare, "bare.json").lines[0].shape == PTS.shape
    # explicit format wins over the suffix
    assert parse_route_file(kml_bytes(), "upload.bin", "kml").format == "kml"


def _refused(data: bytes, name: str, *words: str, limits: RouteLimits | None = None) -> str:
    with pytest.raises(RouteFileError) as ei:
        parse_route_file(data, name, limits=limits)
    msg = str(ei.value)
    assert msg.startswith(f"{name}: ") and "\n" not in msg, msg
    for w in words:
        assert w in msg.lower(), msg
    return msg


def test_no_line_is_refused() -> None:
    pts_only = json.dumps({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [12.1, 47.8]}}]}).encode()
    _refused(pts_only, "points.geojson", "no line")
    _refused(b'<kml xmlns="http://www.opengis.net/kml/2.2"><Document/></kml>', "empty.kml", "no line")
    _refused(b'<gpx version="1.1" xmlns="http://www.topografix.com/GPX/1/1"></gpx>', "empty.gpx", "no line")
    _refused(shapefile_zip(kind="point"), "points.zip", "not polylines")
    _refused(geojson_bytes(pts=np.array([[12.1, 47.8], [12.1, 47.8]])), "dot.geojson", "two distinct")


def test_self_crossing_garbage_is_refused() -> None:
    rng = np.random.default_rng(3)
    shuffled = PTS[rng.permutation(len(PTS))]
    _refused(geojson_bytes(pts=shuffled), "shuffled.geojson", "crosses itself")
    _refused(kml_bytes(pts=shuffled), "shuffled.kml", "crosses itself")
    figure8 = np.array([[12.0, 47.0], [12.01, 47.01], [12.01, 47.0], [12.0, 47.01]])
    _refused(gpx_bytes(pts=figure8), "eight.gpx", "crosses itself")


def test_wrong_crs_is_refused() -> None:
    crs = {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32633"}}
    _refused(geojson_bytes(crs=crs), "utm.geojson", "wrong crs", "32633")
    utm = PTS * 0 + np.array([[500_000.0, 5_300_000.0]]) + np.arange(len(PTS))[:, None] * 10.0
    _refused(geojson_bytes(pts=utm), "metres.geojson", "outside longitude/latitude", "projected")
    _refused(shapefile_zip(prj=UTM_PRJ), "utm.zip", "wrong crs")
    # WGS84 spelled as GDAL writes it is fine
    ok = {"type": "name", "properties": {"name": "urn:ogc:def:crs:OGC:1.3:CRS84"}}
    assert parse_route_file(geojson_bytes(crs=ok), "crs84.geojson").lines


def test_ten_megabytes_of_points_are_refused() -> None:
    lon = 12.0 + np.arange(560_000) * 1e-6
    many = np.column_stack([lon, np.full_like(lon, 47.0)])
    data = json.dumps({"type": "LineString", "coordinates": many.tolist()}).encode()
    assert 10_000_000 < len(data) < 16 * 1024 * 1024
    msg = _refused(data, "huge.geojson", "vertices")  # under the byte limit: the vertex bound refuses it
    assert "200000" in msg
    _refused(data, "huge.geojson", "over the", limits=RouteLimits(max_bytes=8 * 1024 * 1024))
    points = json.dumps({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": p}} for p in many[:150_000].tolist()
    ]}).encode()
    assert len(points) > 10_000_000
    _refused(points, "points.geojson", "no line")


def test_malformed_files_are_refused() -> None:
    _refused(b'{"type": "LineString", "coordinates": [[1, 2], [3', "cut.geojson", "malformed json")
    _refused(b"[" * 100_000 + b"]" * 100_000, "deep.geojson")
    _refused(json.dumps({"type": "LineString", "coordinates": [["a", "b"], [1, 2]]}).encode(), "text.geojson",
             "position")
    _refused(b"<kml><Document>", "cut.kml", "malformed xml")
    _refused(b"<html></html>", "page.kml", "not a kml")
    _refused(b"PK\x03\x04 not really", "bad.zip", "not a zip")
    _refused(b"", "empty.geojson", "empty")
    _refused(b"{}", "route.txt", "cannot tell the format")


def test_xml_bombs_and_external_entities_are_refused() -> None:
    _refused(BILLION_LAUGHS, "bomb.kml", "refused xml")
    _refused(EXTERNAL_ENTITY, "xxe.gpx", "refused xml")


def test_zip_bomb_is_refused() -> None:
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", compression=zipfile.ZIP_DEFLATED) as z:
        z.writestr("line.shp", b"\0" * (2 * 1024 * 1024))
    _refused(out.getvalue(), "bomb.zip", "unpacks", limits=RouteLimits(max_bytes=1024 * 1024))


def test_mission_from_a_stored_route_is_the_rgb_methods_known_route() -> None:
    import pymap3d

    from gcs.db.geo import Route
    from gcs.geo.formats import RouteLines
    from gcs.geo.mission import mission_from_route
    from gcs.geo.store import line_geometry
    from onboard.mission import Mission
    from onboard.perception.rgb_method import load_route

    route = Route(id=7, name="r", geometry=line_geometry(RouteLines([PTS]).lines), diameter_m=1.2, height_m=2.0,
                  row_width_m=20.0, length_m=2000.0)
    home = (47.849, 12.121, 480.0)
    m = Mission.model_validate(json.loads(json.dumps(mission_from_route(route, home))))
    assert m.row_distance == 10.0 and m.pipe_diameter == 1.2 and m.pipe_max_height == pytest.approx(2.6)
    r = load_route(None, m)
    (poly,) = r.polylines
    assert poly.shape == (len(PTS), 3) and np.allclose(r.heights[0], 2.0) and np.allclose(r.up, [0, 0, -1])
    lat, lon, _ = pymap3d.ned2geodetic(poly[:, 0], poly[:, 1], poly[:, 2] + 2.0, *home)
    np.testing.assert_allclose(np.column_stack([lon, lat]), PTS, atol=1e-7)  # 1 cm
    assert np.all(np.abs(poly[:, 2] + 2.0) < 0.5)  # on the ground at home height (Earth curvature over 2 km)
