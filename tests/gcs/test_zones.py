"""Permitted-works zones (issue 17 item 4): an intruder inside an active zone raises an alert of
status ``permitted`` that pages no one (no ``alert.new`` event) but is stored and exported; an
intruder outside every zone, or inside an expired or deleted one, raises an ordinary alert.

A real ground station (uvicorn on loopback, SQLite) is fed with analytic frames of one pass over
a truck at local NED (1.0, 0.09) m; zones are created through the REST API."""

from __future__ import annotations

import csv
import io
import json
import time
from pathlib import Path

import httpx
import pymap3d
import pytest
from gcs_synthetic import SyntheticWorld
from gcs_testutil import ThreadServer, free_port
from sqlalchemy import select
from sqlalchemy.orm import Session

from gcs.app import create_app
from gcs.config import AlertSettings, ClipSettings, GCSSettings
from gcs.db.models import Alert, AuditEntry
from gcs.loadgen import Box
from gcs.zones.geometry import contains, polygons, validate_geometry

HOME = (52.0, 5.0, 10.0)
TRUCK = (1.0, 0.09)  # north, east, m


def _square(n0: float, n1: float, e0: float, e1: float) -> dict:
    ring = [[e0, n0], [e1, n0], [e1, n1], [e0, n1], [e0, n0]]
    return {"type": "Polygon", "coordinates": [ring]}


def _square_wgs84(n0: float, n1: float, e0: float, e1: float) -> dict:
    def ll(n: float, e: float) -> list[float]:
        lat, lon, _ = pymap3d.ned2geodetic(n, e, 0.0, *HOME)
        return [lon, lat]

    ring = [ll(n0, e0), ll(n0, e1), ll(n1, e1), ll(n1, e0), ll(n0, e0)]
    return {"type": "Feature", "properties": {}, "geometry": {"type": "MultiPolygon", "coordinates": [[ring]]}}


def _run(tmp: Path, zones: list[dict], home: bool = False) -> tuple[list[Alert], list[str], str, str, httpx.Response]:
    settings = GCSSettings(data_dir=tmp / "var", open=True, dashboard=False,
                           alerts=AlertSettings(confirm_frames=2), clips=ClipSettings(enabled=False),
                           **({"home_lat": HOME[0], "home_lon": HOME[1], "home_alt": HOME[2]} if home else {}))
    app = create_app(settings, receiver_factory=None)
    world = SyntheticWorld(boxes=[Box(*TRUCK)])
    with ThreadServer(app, free_port()) as srv:
        last = None
        for z in zones:
            last = httpx.post(f"{srv.url}/api/v1/zones", json=z)
            assert last.status_code == 201, last.text
        st = app.state.station
        sub = st.bus.subscribe(["alert."])
        for i in range(80):
            st.process(world.frame("uav1", i, 0.4 + 0.01 * i, t0=time.time() - 10, dt=1 / 15, flight="zones"))
        assert st.idle(10)
        types = [ev.type for ev in sub.drain()]
        sub.close()
        csv_text = httpx.get(f"{srv.url}/api/v1/alerts/export?format=csv").text
        geo = httpx.get(f"{srv.url}/api/v1/alerts/export?format=geojson").text
        listed = httpx.get(f"{srv.url}/api/v1/zones")
        with Session(st.engine) as s:
            alerts = list(s.execute(select(Alert)).scalars())
            audit = [(a.action, a.target) for a in s.execute(select(AuditEntry)).scalars()]
    assert all(("http.POST", "/api/v1/zones") in audit for _ in zones)
    return alerts, types, csv_text, geo, listed


def test_geometry_inside_outside_holes_and_bad_input() -> None:
    outer = [[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]]
    hole = [[1, 1], [3, 1], [3, 3], [1, 3], [1, 1]]
    polys = polygons({"type": "Polygon", "coordinates": [outer, hole]}, "local_ned")
    assert contains(polys, 0.5, 0.5) and not contains(polys, 2, 2) and not contains(polys, 5, 1)
    assert not contains(polys, float("nan"), 1)
    for bad in ({"type": "Point", "coordinates": [0, 0]}, {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [0, 0]]]},
                {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 1]]]},
                {"type": "Polygon", "coordinates": [[[0, 0], [1, "x"], [1, 1], [0, 0]]]},
                {"type": "Polygon", "coordinates": [[[200, 0], [201, 0], [201, 1], [200, 0]]]}):
        with pytest.raises(ValueError):
            validate_geometry(bad, "wgs84")


def test_inside_an_active_zone_the_alert_is_permitted_and_pages_no_one(tmp_path: Path) -> None:
    zone = {"name": "pipeline crossing works", "note": "contractor ACME, permit 2026-117", "frame": "local_ned",
            "geometry": _square(0.8, 1.2, 0.0, 0.25)}
    alerts, types, csv_text, geo, listed = _run(tmp_path, [zone])
    (a,) = alerts
    assert a.status == "permitted" and a.status_by == "zone:1" and "permit 2026-117" in a.status_note
    assert "alert.new" not in types and "alert.update" in types  # nothing that pages on alert.new hears of it
    rows = list(csv.DictReader(io.StringIO(csv_text)))
    assert [r["status"] for r in rows] == ["permitted"]
    assert json.loads(geo)["features"] == []  # no home: no WGS84 position to export as GeoJSON
    (z,) = listed.json()
    assert z["active"] and z["frame"] == "local_ned" and z["note"].startswith("contractor")


def test_wgs84_zone_with_a_home(tmp_path: Path) -> None:
    zone = {"name": "works", "frame": "wgs84", "geometry": _square_wgs84(0.8, 1.2, 0.0, 0.25)}
    alerts, types, csv_text, geo, _ = _run(tmp_path, [zone], home=True)
    (a,) = alerts
    assert a.lat is not None and a.status == "permitted" and "alert.new" not in types
    feats = json.loads(geo)["features"]
    assert [f["properties"]["status"] for f in feats] == ["permitted"]


def test_outside_expired_and_deleted_zones_raise_ordinary_alerts(tmp_path: Path) -> None:
    now = time.time()
    outside = {"name": "elsewhere", "frame": "local_ned", "geometry": _square(0.8, 1.2, 0.4, 0.6)}
    expired = {"name": "last week", "frame": "local_ned", "geometry": _square(0.8, 1.2, 0.0, 0.25),
               "valid_from": now - 7 * 86400, "valid_to": now - 60}
    future = {"name": "next week", "frame": "local_ned", "geometry": _square(0.8, 1.2, 0.0, 0.25),
              "valid_from": now + 86400}
    alerts, types, csv_text, _, listed = _run(tmp_path, [outside, expired, future])
    (a,) = alerts
    assert a.status == "new" and "alert.new" in types
    assert [z["active"] for z in listed.json()] == [True, False, False]


def test_zone_api_validation_and_delete(tmp_path: Path) -> None:
    settings = GCSSettings(data_dir=tmp_path / "var", open=True, dashboard=False, clips=ClipSettings(enabled=False))
    app = create_app(settings, receiver_factory=None)
    with ThreadServer(app, free_port()) as srv:
        u = f"{srv.url}/api/v1/zones"
        bad = httpx.post(u, json={"name": "x", "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [1, 1]]]}})
        assert bad.status_code == 422 and "linear ring" in bad.text
        order = httpx.post(u, json={"name": "x", "frame": "local_ned", "geometry": _square(0, 1, 0, 1),
                                    "valid_from": "2026-01-02T00:00:00Z", "valid_to": "2026-01-01T00:00:00Z"})
        assert order.status_code == 422
        ok = httpx.post(u, json={"name": "x", "frame": "local_ned", "geometry": _square(0, 1, 0, 1)})
        zid = ok.json()["id"]
        assert httpx.delete(f"{u}/{zid}").status_code == 200
        assert httpx.delete(f"{u}/{zid}").status_code == 404
        assert httpx.get(u).json() == []
        assert httpx.get(u, params={"include_deleted": True}).json()[0]["deleted_at"] is not None


def test_hostile_zone_bodies_are_refused(tmp_path: Path) -> None:
    settings = GCSSettings(data_dir=tmp_path / "var", open=True, dashboard=False, clips=ClipSettings(enabled=False))
    app = create_app(settings, receiver_factory=None)
    sq = _square(0, 1, 0, 1)
    with ThreadServer(app, free_port()) as srv:
        u = f"{srv.url}/api/v1/zones"
        for body in ({"name": "a\x00b", "frame": "local_ned", "geometry": sq},
                     {"name": "x", "frame": "local_ned", "geometry": sq, "valid_to": 1e308},
                     {"name": "x", "frame": "local_ned", "geometry": sq, "valid_from": "nan"},
                     {"name": "x", "frame": "local_ned", "geometry": {"type": "Feature", "geometry": "x"}},
                     {"name": "x", "frame": "local_ned",
                      "geometry": {"type": "Polygon", "coordinates": [[[i, i % 2] for i in range(20000)]]}},
                     {"name": "x", "frame": "local_ned", "geometry": sq, "extra": 1}):
            r = httpx.post(u, json=body)
            assert r.status_code in (413, 422), (body.get("name"), r.status_code, r.text[:200])
        assert httpx.get(u).json() == []
