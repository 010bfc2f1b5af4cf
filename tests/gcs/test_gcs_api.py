"""REST API on a real server (uvicorn on loopback), fed with analytic frames in-process."""

from __future__ import annotations

import csv
import io
import json
import threading
import time
from pathlib import Path

import httpx
import pytest
from gcs_synthetic import Box, SyntheticWorld
from gcs_testutil import ThreadServer, free_port
from sqlalchemy import select
from sqlalchemy.orm import Session

from gcs.app import create_app
from gcs.config import GCSSettings
from gcs.db.models import AlertStatusChange

HOME = (52.0, -0.6, 100.0)


def _fly(station, world: SyntheticWorld, vehicle: str = "uav1", n: int = 60, start: float = 0.0,
         step: float = 0.02) -> None:
    t0 = time.time()
    for i in range(n):
        f = world.frame(vehicle, i, start + i * step)
        f.t_sensor = t0 + i / 15
        f.metadata.setdefault("telemetry", {})["home"] = {"lat": HOME[0], "lon": HOME[1], "alt": HOME[2]}  # the contract: telemetry.home
        station.submit(f)
        time.sleep(0.005)
    assert station.idle(30)


@pytest.fixture(scope="module")
def api(tmp_path_factory: pytest.TempPathFactory):  # noqa: ANN201
    data = tmp_path_factory.mktemp("api") / "var"
    settings = GCSSettings(data_dir=data, open=True, dashboard=False, http=f"127.0.0.1:{free_port()}")
    app = create_app(settings, receiver_factory=None)
    world = SyntheticWorld(boxes=[Box(0.6, 0.08, 0.09, 0.036, 0.029),  # car in the ROW
                                  Box(0.9, -0.06, 0.18, 0.05, 0.068),  # truck in the ROW
                                  Box(0.7, 0.35, 0.09, 0.036, 0.029)])  # car outside it
    with ThreadServer(app, settings.http_address[1]) as srv:
        events: list[dict] = []
        stop = threading.Event()

        def listen() -> None:
            with httpx.stream("GET", srv.url + "/api/v1/events?types=alert", timeout=30) as r:
                for line in r.iter_lines():
                    if line.startswith("data:"):
                        events.append(json.loads(line[5:]))
                    if stop.is_set():
                        return

        th = threading.Thread(target=listen, daemon=True)
        th.start()
        time.sleep(0.3)
        _fly(app.state.station, world)
        time.sleep(0.5)
        yield srv, app, events
        stop.set()


def test_alerts_one_per_intruder_with_positions(api) -> None:  # noqa: ANN001
    srv, app, events = api
    r = httpx.get(srv.url + "/api/v1/alerts")
    assert r.status_code == 200
    body = r.json()
    assert body["total"] == 2, body
    by_class = {a["class"]: a for a in body["items"]}
    assert set(by_class) == {"car", "truck"}
    car = by_class["car"]
    assert car["position"]["local_ned"][0] == pytest.approx(0.6, abs=0.02)
    assert car["position"]["local_ned"][1] == pytest.approx(0.08, abs=0.02)
    assert car["position"]["lat"] == pytest.approx(HOME[0], abs=1e-4) and car["position"]["lon"] is not None
    assert car["distance_to_pipeline"] == pytest.approx(0.062, abs=0.01)
    assert car["status"] == "new" and car["observations"] >= 5
    # the alert.new events were published after the rows were committed
    new = [e for e in events if e.get("id") in (car["id"], by_class["truck"]["id"])]
    assert {e["id"] for e in new} == {car["id"], by_class["truck"]["id"]}


def test_filters_sort_pagination_and_geo(api) -> None:  # noqa: ANN001
    srv, _, _ = api
    u = srv.url + "/api/v1/alerts"
    assert httpx.get(u, params={"class": "truck"}).json()["total"] == 1
    assert httpx.get(u, params=[("class", "truck"), ("class", "car")]).json()["total"] == 2
    assert httpx.get(u, params={"status": "dismissed"}).json()["total"] == 0
    assert httpx.get(u, params={"vehicle": "nobody"}).json()["total"] == 0
    assert httpx.get(u, params={"min_score": 0.01}).json()["total"] == 2
    page = httpx.get(u, params={"limit": 1, "offset": 1, "sort": "id"}).json()
    assert page["total"] == 2 and len(page["items"]) == 1 and page["offset"] == 1
    ids = [a["id"] for a in httpx.get(u, params={"sort": "-id"}).json()["items"]]
    assert ids == sorted(ids, reverse=True)
    car = httpx.get(u, params={"class": "car"}).json()["items"][0]
    lat, lon = car["position"]["lat"], car["position"]["lon"]
    assert httpx.get(u, params={"near": f"{lat},{lon}", "radius_m": 0.05}).json()["total"] == 1
    assert httpx.get(u, params={"near": f"{lat + 0.01},{lon}", "radius_m": 50}).json()["total"] == 0
    bbox = f"{lon - 1e-6},{lat - 1e-6},{lon + 1e-6},{lat + 1e-6}"  # +-0.1 m: the truck is 0.3 m away
    assert httpx.get(u, params={"bbox": bbox}).json()["total"] == 1
    assert httpx.get(u, params={"since": "2000-01-01T00:00:00Z", "until": time.time() + 60}).json()["total"] == 2
    assert httpx.get(u, params={"since": time.time() + 3600}).json()["total"] == 0


@pytest.mark.parametrize("params", [
    {"min_score": "2"}, {"min_score": "abc"}, {"limit": "0"}, {"limit": "5000"}, {"sort": "colour"},
    {"status": "happy"}, {"since": "yesterday"}, {"near": "52"}, {"bbox": "1,2,3"}, {"flight": "x"},
    {"since": "2030-01-01", "until": "2020-01-01"}, {"radius_m": "-1", "near": "1,2"},
])
def test_bad_query_parameters_are_422_problem_json(api, params) -> None:  # noqa: ANN001
    srv, _, _ = api
    r = httpx.get(srv.url + "/api/v1/alerts", params=params)
    assert r.status_code == 422, (params, r.text)
    assert r.headers["content-type"].startswith("application/problem+json")
    body = r.json()
    assert body["status"] == 422 and body["title"] and body["detail"]


def test_patch_status_with_audit_trail_and_conflicts(api) -> None:  # noqa: ANN001
    srv, app, events = api
    aid = httpx.get(srv.url + "/api/v1/alerts", params={"class": "truck"}).json()["items"][0]["id"]
    r = httpx.patch(f"{srv.url}/api/v1/alerts/{aid}", json={"status": "acknowledged", "note": "crew informed"})
    assert r.status_code == 200 and r.json()["status"] == "acknowledged" and r.json()["status_by"] == "anonymous"
    r = httpx.patch(f"{srv.url}/api/v1/alerts/{aid}", json={"status": "resolved"})
    assert r.status_code == 200
    r = httpx.patch(f"{srv.url}/api/v1/alerts/{aid}", json={"status": "new"})
    assert r.status_code == 409 and r.headers["content-type"].startswith("application/problem+json")
    assert httpx.patch(f"{srv.url}/api/v1/alerts/{aid}", json={"status": "bogus"}).status_code == 422
    assert httpx.patch(f"{srv.url}/api/v1/alerts/{aid}", json={"colour": "red"}).status_code == 422
    assert httpx.patch(f"{srv.url}/api/v1/alerts/999999", json={"status": "dismissed"}).status_code == 404
    assert httpx.patch(f"{srv.url}/api/v1/alerts/{aid}", content=b"{not json",
                       headers={"content-type": "application/json"}).status_code == 422
    with Session(app.state.engine) as s:
        rows = list(s.execute(select(AlertStatusChange).where(AlertStatusChange.alert_id == aid)
                              .order_by(AlertStatusChange.id)).scalars())
    assert [(c.old_status, c.new_status) for c in rows] == [("new", "acknowledged"), ("acknowledged", "resolved")]
    assert rows[0].note == "crew informed" and rows[0].operator == "anonymous"
    hist = httpx.get(f"{srv.url}/api/v1/alerts/{aid}/history").json()
    assert len(hist["status_changes"]) == 2 and hist["observations"]
    time.sleep(0.3)
    assert any(e.get("change", {}).get("to") == "resolved" for e in events)


def test_exports_csv_geojson_json(api) -> None:  # noqa: ANN001
    srv, _, _ = api
    r = httpx.get(srv.url + "/api/v1/alerts/export", params={"format": "csv"})
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/csv")
    assert "attachment" in r.headers["content-disposition"]
    rows = list(csv.DictReader(io.StringIO(r.text)))
    assert len(rows) == 2 and {row["class"] for row in rows} == {"car", "truck"}
    assert all(float(row["lat"]) == pytest.approx(HOME[0], abs=1e-3) for row in rows)
    g = httpx.get(srv.url + "/api/v1/alerts/export", params={"format": "geojson", "class": "car"})
    assert g.headers["content-type"].startswith("application/geo+json")
    fc = g.json()
    assert fc["type"] == "FeatureCollection" and len(fc["features"]) == 1
    feat = fc["features"][0]
    assert feat["type"] == "Feature" and feat["geometry"]["type"] == "Point"
    lon, lat, *_ = feat["geometry"]["coordinates"]
    assert -180 <= lon <= 180 and -90 <= lat <= 90 and lat == pytest.approx(HOME[0], abs=1e-3)  # [lon, lat] order
    assert feat["properties"]["class"] == "car" and "position" not in feat["properties"]
    j = httpx.get(srv.url + "/api/v1/alerts/export", params={"format": "json"}).json()
    assert isinstance(j, list) and len(j) == 2
    assert httpx.get(srv.url + "/api/v1/alerts/export", params={"format": "xml"}).status_code == 422


def test_snapshots_vehicles_flights_health_metrics(api) -> None:  # noqa: ANN001
    srv, _, _ = api
    a = httpx.get(srv.url + "/api/v1/alerts", params={"class": "car"}).json()["items"][0]
    snap = httpx.get(srv.url + a["snapshot_url"])
    assert snap.status_code == 200 and snap.headers["content-type"] == "image/jpeg" and snap.content[:2] == b"\xff\xd8"
    thumb = httpx.get(srv.url + a["thumbnail_url"])
    assert thumb.status_code == 200 and len(thumb.content) < len(snap.content)
    assert httpx.get(srv.url + "/api/v1/alerts/424242/snapshot.jpg").status_code == 404
    vs = httpx.get(srv.url + "/api/v1/vehicles").json()
    assert [v["id"] for v in vs] == ["uav1"] and vs[0]["telemetry"]["mode"] == "GUIDED"
    v = httpx.get(srv.url + "/api/v1/vehicles/uav1").json()
    assert v["frames"] == 60 and v["flight_id"] == a["flight_id"]
    assert httpx.get(srv.url + "/api/v1/vehicles/ghost").status_code == 404
    assert httpx.get(srv.url + "/api/v1/vehicles/uav1/frame.jpg").content[:2] == b"\xff\xd8"
    assert httpx.get(srv.url + "/api/v1/vehicles/uav1/depth.jpg").status_code == 200
    route = httpx.get(srv.url + "/api/v1/vehicles/uav1/route").json()
    assert route["pipeline"] and len(route["track"]) >= 2 and len(route["alerts"]) == 2
    r = httpx.post(srv.url + "/api/v1/vehicles/uav1/commands", json={"command": "loiter"})
    assert r.status_code == 503  # this test runs without a link receiver
    assert httpx.post(srv.url + "/api/v1/vehicles/uav1/commands", json={"command": "fly"}).status_code == 422
    flights = httpx.get(srv.url + "/api/v1/flights").json()
    assert flights["total"] == 1 and flights["items"][0]["alerts"] == 2
    f = httpx.get(f"{srv.url}/api/v1/flights/{a['flight_id']}").json()
    assert f["vehicle_id"] == "uav1" and f["mission"]["row_distance"] == 0.15
    assert httpx.get(srv.url + "/api/v1/flights/77").status_code == 404
    h = httpx.get(srv.url + "/healthz")
    assert h.status_code == 200 and h.json()["db"] == "ok"
    m = httpx.get(srv.url + "/metrics")
    assert m.headers["content-type"].startswith("text/plain")
    assert 'gcs_frames_received_total{vehicle="uav1"} 60' in m.text
    assert 'gcs_frames_processed_total{vehicle="uav1"} 60' in m.text
    assert "gcs_alert_commit_seconds_count 2" in m.text
    spec = httpx.get(srv.url + "/api/v1/openapi.json").json()
    assert "/api/v1/alerts/{alert_id}" in spec["paths"] and "/api/v1/alerts/export" in spec["paths"]
    assert httpx.get(srv.url + "/api/v1/nowhere").headers["content-type"].startswith("application/problem+json")


def test_token_auth_is_the_default(tmp_path: Path) -> None:
    settings = GCSSettings(data_dir=tmp_path / "var", dashboard=False, http=f"127.0.0.1:{free_port()}")
    app = create_app(settings, receiver_factory=None)
    token = (tmp_path / "var" / "api-token").read_text().split()[0]
    with ThreadServer(app, settings.http_address[1]) as srv:
        r = httpx.get(srv.url + "/api/v1/alerts")
        assert r.status_code == 401 and r.headers["content-type"].startswith("application/problem+json")
        assert httpx.get(srv.url + "/api/v1/alerts", headers={"Authorization": f"Bearer {token}"}).status_code == 200
        assert httpx.get(srv.url + "/api/v1/alerts", params={"token": "wrong"}).status_code == 401
        assert httpx.get(srv.url + "/healthz").status_code == 200
        # the hardening issue: nothing but /healthz answers without authentication
        assert httpx.get(srv.url + "/metrics").status_code == 401
        assert httpx.get(srv.url + "/metrics", headers={"Authorization": f"Bearer {token}"}).status_code == 200
