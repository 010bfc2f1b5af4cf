"""``/api/v1/routes``: import in each format, GeoJSON out, roles, bad files, the upload bound."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from appkit import add_people, login, make_app
from fastapi.testclient import TestClient
from routefiles import BILLION_LAUGHS, enu_length, geojson_bytes, gpx_bytes, kml_bytes, route_enu, shapefile_zip
from sqlalchemy import func, select
from sqlalchemy.orm import Session

from gcs.db.geo import Route


@pytest.fixture(scope="module")
def app(tmp_path_factory: pytest.TempPathFactory) -> Any:
    app = make_app(tmp_path_factory.mktemp("geoapi"))
    add_people(app)
    with TestClient(app):
        yield app


def _count(app: Any) -> int:
    with Session(app.state.engine) as s:
        return int(s.execute(select(func.count()).select_from(Route)).scalar_one())


@pytest.mark.parametrize(("fname", "data"), [("a.geojson", geojson_bytes()), ("b.kml", kml_bytes()),
                                             ("c.gpx", gpx_bytes()), ("d.zip", shapefile_zip())])
def test_upload_each_format_and_read_it_back(app: Any, fname: str, data: bytes) -> None:
    c = login(app, "otto")
    r = c.post("/api/v1/routes", files={"file": (fname, data)}, params={"row_width_m": 20, "diameter_m": 1.2})
    assert r.status_code == 201, r.text
    f = r.json()
    assert f["type"] == "Feature" and f["geometry"]["type"] == "LineString"
    p = f["properties"]
    assert p["row_width_m"] == 20 and p["diameter_m"] == 1.2 and p["height_m"] > 0
    assert p["length_m"] == pytest.approx(enu_length(route_enu()), abs=0.05)
    assert p["created_at"].endswith("Z")
    lon, lat = f["geometry"]["coordinates"][0][:2]
    assert 12.0 < lon < 12.2 and 47.8 < lat < 47.9  # [lon, lat] order (RFC 7946)
    got = login(app, "vera").get(f"/api/v1/routes/{p['id']}")
    assert got.status_code == 200 and got.json() == f
    coll = c.get("/api/v1/routes").json()
    assert coll["type"] == "FeatureCollection" and p["id"] in [x["id"] for x in coll["features"]]


def test_raw_body_with_format_and_mission_defaults(app: Any) -> None:
    c = login(app, "otto")
    r = c.post("/api/v1/routes", content=kml_bytes(name="Raw KML"), params={"format": "kml"},
               headers={"content-type": "application/vnd.google-earth.kml+xml"})
    assert r.status_code == 201, r.text
    p = r.json()["properties"]
    # the default test-rig mission at full size: 1.2 cm x 50 = 0.6 m pipe, ROW 2 x 15 cm x 50 = 15 m
    assert p["name"] == "Raw KML" and p["diameter_m"] == pytest.approx(0.6) and p["row_width_m"] == pytest.approx(15)


def test_viewer_reads_but_cannot_import_or_delete(app: Any) -> None:
    v = login(app, "vera")
    assert v.get("/api/v1/routes").status_code == 200
    assert v.post("/api/v1/routes", files={"file": ("a.geojson", geojson_bytes())}).status_code == 403
    rid = login(app, "otto").post("/api/v1/routes", files={"file": ("a.geojson", geojson_bytes())}).json()["id"]
    assert v.delete(f"/api/v1/routes/{rid}").status_code == 403
    assert TestClient(app).get("/api/v1/routes").status_code == 401


def test_delete(app: Any) -> None:
    c = login(app, "otto")
    rid = c.post("/api/v1/routes", files={"file": ("x.gpx", gpx_bytes())}).json()["id"]
    assert c.delete(f"/api/v1/routes/{rid}").json() == {"id": rid, "deleted": True}
    assert c.get(f"/api/v1/routes/{rid}").status_code == 404
    assert c.delete(f"/api/v1/routes/{rid}").status_code == 404


@pytest.mark.parametrize(("fname", "data", "words"), [
    ("bomb.kml", BILLION_LAUGHS, "refused xml"),
    ("cut.geojson", b'{"type": "LineString", "coordinates": [[1, 2', "malformed json"),
    ("points.geojson", b'{"type": "Point", "coordinates": [12, 47]}', "no line"),
    ("utm.geojson", geojson_bytes(crs={"type": "name", "properties": {"name": "EPSG:32633"}}), "wrong crs"),
])
def test_bad_files_are_a_one_line_422_and_nothing_is_stored(app: Any, fname: str, data: bytes, words: str) -> None:
    c = login(app, "otto")
    before = _count(app)
    r = c.post("/api/v1/routes", files={"file": (fname, data)})
    assert r.status_code == 422 and r.headers["content-type"].startswith("application/problem+json")
    detail = r.json()["detail"]
    assert detail.startswith(f"{fname}: ") and words in detail.lower() and "\n" not in detail
    assert _count(app) == before


def test_upload_bound_is_explicit_and_only_for_this_route(tmp_path: Path) -> None:
    app = make_app(tmp_path, geo={"max_upload_bytes": 256 * 1024})
    add_people(app)
    with TestClient(app):
        c = login(app, "otto")
        big = geojson_bytes() + b" " * (100 * 1024)  # 100 kB: over the app's 64 KiB, under this route's bound
        assert c.post("/api/v1/routes", files={"file": ("big.geojson", big)}).status_code == 201
        huge = geojson_bytes() + b" " * (400 * 1024)
        r = c.post("/api/v1/routes", files={"file": ("huge.geojson", huge)})
        assert r.status_code == 413
        # every other route keeps the 64 KiB limit
        r = c.patch("/api/v1/alerts/1", content=b"{" + b" " * 100_000 + b"}", headers={"content-type": "application/json"})
        assert r.status_code == 413


def test_mission_of_a_route(app: Any) -> None:
    c = login(app, "vera")
    rid = login(app, "otto").post("/api/v1/routes", files={"file": ("m.kml", kml_bytes())},
                                  params={"row_width_m": 20, "height_m": 2.0}).json()["id"]
    r = c.get(f"/api/v1/routes/{rid}/mission", params={"home": "47.85,12.12,480"})
    assert r.status_code == 200, r.text
    m = r.json()
    assert m["row_distance"] == 10 and m["route"]["home"] == {"lat": 47.85, "lon": 12.12, "alt": 480.0}
    first = m["route"]["pipelines"][0]["points"][0]
    assert first == pytest.approx([0.0, 0.0, -2.0], abs=1e-3)  # the line starts at home (routefiles.LAT0/LON0)
    assert c.get(f"/api/v1/routes/{rid}/mission", params={"home": "91,0"}).status_code == 422
    assert c.get(f"/api/v1/routes/{rid}/mission", params={"home": "x"}).status_code == 422
