"""The patrol record of a flight: the station stores its track at 2 Hz through the writer, the API
serves it as GeoJSON, and coverage of a stored route follows from the camera footprints."""

from __future__ import annotations

import json
from typing import Any

import numpy as np
import pymap3d
import pytest
from appkit import add_people, fly, login, make_app
from fastapi.testclient import TestClient
from sqlalchemy import select
from sqlalchemy.orm import Session

from gcs.db.geo import TrackPoint
from gcs.db.models import Flight
from gcs.loadgen import small_camera

HOME = (47.85, 12.12, 500.0)
#: the synthetic pass (appkit.frames): camera 1 m over a pipe running north along east = 0, from
#: north 0.3 m in 0.02 m steps, 15 frames/s (sensor time) -> a point every 0.5 s = every 7.5 frames
N_FRAMES, START, STEP = 60, 0.3, 0.02


def _footprint_radius() -> float:
    d = small_camera().depth
    return 1.0 * min(d.cx / d.fx, (d.width - d.cx) / d.fx, d.cy / d.fy, (d.height - d.cy) / d.fy)


@pytest.fixture(scope="module")
def app(tmp_path_factory: pytest.TempPathFactory) -> Any:
    app = make_app(tmp_path_factory.mktemp("patrol"), home_lat=HOME[0], home_lon=HOME[1], home_alt=HOME[2])
    add_people(app)
    with TestClient(app):
        fly(app, n=N_FRAMES)
        yield app


@pytest.fixture(scope="module")
def flight_id(app: Any) -> int:
    with Session(app.state.engine) as s:
        return int(s.execute(select(Flight.id)).scalar_one())


def _route_geojson(north0: float, north1: float) -> bytes:
    n = np.linspace(north0, north1, 31)
    lat, lon, _ = pymap3d.ned2geodetic(n, np.zeros_like(n), np.zeros_like(n), *HOME)
    return json.dumps({"type": "LineString", "coordinates": np.column_stack([lon, lat]).tolist()}).encode()


def test_track_is_stored_at_two_hertz_with_telemetry(app: Any, flight_id: int) -> None:
    with Session(app.state.engine) as s:
        pts = list(s.execute(select(TrackPoint).where(TrackPoint.flight_id == flight_id)
                             .order_by(TrackPoint.t_sensor)).scalars())
    dt = np.diff([p.t_sensor for p in pts])
    assert len(pts) == pytest.approx(N_FRAMES / 15 / 0.5, abs=1) and np.all(dt >= 0.5 - 1e-9), dt
    assert {p.mode for p in pts} == {"GUIDED"}
    assert all(p.height_m == pytest.approx(1.0) and p.footprint_m == pytest.approx(_footprint_radius()) for p in pts)
    lat0, lon0, _ = pymap3d.ned2geodetic(pts[0].north, pts[0].east, pts[0].down, *HOME)
    assert (pts[0].lat, pts[0].lon) == pytest.approx((lat0, lon0), abs=1e-12)


def test_track_geojson(app: Any, flight_id: int) -> None:
    r = login(app, "vera").get(f"/api/v1/flights/{flight_id}/track.geojson")
    assert r.status_code == 200 and r.headers["content-type"].startswith("application/geo+json")
    (f,) = r.json()["features"]
    coords, p = f["geometry"]["coordinates"], f["properties"]
    assert f["geometry"]["type"] == "LineString" and len(coords) == len(p["times"]) == len(p["modes"]) >= 7
    assert p["flight_id"] == flight_id and p["vehicle_id"] == "uav1" and set(p["modes"]) == {"GUIDED"}
    assert np.all(np.diff(p["times"]) > 0)
    lon, lat, alt = coords[0]
    assert lon == pytest.approx(HOME[1], abs=1e-4) and lat == pytest.approx(HOME[0], abs=1e-4)
    assert alt == pytest.approx(HOME[2] + 1.0, abs=0.01)
    assert login(app, "vera").get("/api/v1/flights/999/track.geojson").status_code == 404


def test_coverage_of_the_stored_route(app: Any, flight_id: int) -> None:
    c = login(app, "otto")
    rid = c.post("/api/v1/routes", content=_route_geojson(0.0, 3.0), params={"format": "geojson"}).json()["id"]
    # a second route far away is not the one this flight patrolled
    c.post("/api/v1/routes", content=_route_geojson(500.0, 600.0), params={"format": "geojson"})
    cov = c.get(f"/api/v1/flights/{flight_id}/coverage").json()
    assert cov["route_id"] == rid and cov["route_length_m"] == pytest.approx(3.0, abs=1e-3)
    with Session(app.state.engine) as s:
        norths = [n for (n,) in s.execute(select(TrackPoint.fp_north).where(TrackPoint.flight_id == flight_id))]
    r = _footprint_radius()
    (st,) = cov["stretches"]
    step = app.state.settings.geo.coverage_step_m * 0.02  # full-size metres at the rig's 1:50
    assert st["from_m"] == pytest.approx(max(0.0, min(norths) - r), abs=step / 2 + 1e-6)
    assert st["to_m"] == pytest.approx(max(norths) + r, abs=step / 2 + 1e-6)
    assert st["t_start"] <= st["t_end"]
    assert cov["gaps"] == [{"from_m": st["to_m"], "to_m": 3.0}]
    assert cov["covered_m"] == pytest.approx(st["to_m"] - st["from_m"])
    assert c.get(f"/api/v1/flights/{flight_id}/coverage", params={"route_id": 9999}).status_code == 404


def test_retention_deletes_old_track_points_and_keeps_the_flight(tmp_path: Any) -> None:
    import time

    from sqlalchemy import func

    from gcs.retention import RetentionJob, RetentionSettings

    app = make_app(tmp_path, home_lat=HOME[0], home_lon=HOME[1])
    with TestClient(app):
        fly(app, n=20)
        engine = app.state.engine

        def count() -> int:
            with Session(engine) as s:
                return int(s.execute(select(func.count()).select_from(TrackPoint)).scalar_one())

        assert count() >= 2
        job = RetentionJob(engine, tmp_path / "var", RetentionSettings(track_days=1.0))
        assert job.run_once(now=time.time() + 0.5 * 86400).track_points_deleted == 0
        rep = job.run_once(now=time.time() + 2 * 86400)
        assert rep.track_points_deleted >= 2 and count() == 0 and not rep.errors
        with Session(engine) as s:
            assert s.execute(select(func.count()).select_from(Flight)).scalar_one() == 1


def test_stored_route_near_home_is_the_detectors_known_right_of_way(tmp_path: Any) -> None:
    app = make_app(tmp_path, home_lat=HOME[0], home_lon=HOME[1], home_alt=HOME[2])
    add_people(app)
    with TestClient(app):
        r = login(app, "otto").post("/api/v1/routes", content=_route_geojson(0.0, 3.0),
                                    params={"format": "geojson", "height_m": 0.05})
        assert r.status_code == 201
        login(app, "otto").post("/api/v1/routes", content=_route_geojson(90_000.0, 90_010.0),
                                params={"format": "geojson"})  # 90 km away: not this flight's
        fly(app, n=10)
        segs = app.state.station.vehicle("uav1").detector.route.world_segments()
        seeded = segs[segs[:, 0, 0] >= -1e-6]
        assert len(seeded) >= 30 and np.all(seeded[..., 0] <= 3.0 + 1e-3)  # the near route, not the far one
        assert seeded[..., 0].max() >= 3.0 - 1e-3  # 10 frames fly 0.2 m: only the stored route reaches 3 m
        np.testing.assert_allclose(seeded[..., 1], 0.0, atol=1e-3)  # on the pipe (east = 0)
        np.testing.assert_allclose(seeded[..., 2], -0.05, atol=1e-3)  # its centre line, 5 cm up
