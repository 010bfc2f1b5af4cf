"""The patrol record and routes on both databases (issue #16): SQLite and a real PostgreSQL."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pymap3d
from appkit import add_people, fly, login, make_app
from fastapi.testclient import TestClient
from sqlalchemy import func, select
from sqlalchemy.orm import Session

from gcs.db.geo import TrackPoint
from gcs.db.writer import Op

HOME = (47.85, 12.12, 500.0)


def test_track_coverage_and_report_on_each_backend(db_url: str, tmp_path: Path) -> None:
    app: Any = make_app(tmp_path, db_url=db_url, home_lat=HOME[0], home_lon=HOME[1], home_alt=HOME[2])
    add_people(app)
    with TestClient(app):
        fly(app, n=30)
        with Session(app.state.engine) as s:
            n_points = s.execute(select(func.count()).select_from(TrackPoint)).scalar_one()
            row = s.execute(select(TrackPoint)).scalars().first()
            assert row is not None
            fid, t = row.flight_id, row.t
        assert n_points >= 4
        # the same point written again (a replayed journal): upserted, not duplicated
        st = app.state.station
        key = st.vehicle("uav1").flight_key
        done: list[Any] = []
        st.writer.submit(Op("track", {"vehicle_id": "uav1", "flight_key": key, "t": t, "mode": "GUIDED"},
                            on_done=done.append))
        assert st.writer.flush(30) and [r.stored for r in done] == ["db"]
        with Session(app.state.engine) as s:
            assert s.execute(select(func.count()).select_from(TrackPoint)).scalar_one() == n_points
        n = np.linspace(0.0, 3.0, 31)
        lat, lon, _ = pymap3d.ned2geodetic(n, np.zeros_like(n), np.zeros_like(n), *HOME)
        body = json.dumps({"type": "LineString", "coordinates": np.column_stack([lon, lat]).tolist()}).encode()
        c = login(app, "otto")
        assert c.post("/api/v1/routes", content=body, params={"format": "geojson"}).status_code == 201
        cov = c.get(f"/api/v1/flights/{fid}/coverage").json()
        assert cov["covered_m"] > 0 and cov["stretches"]
        track = c.get(f"/api/v1/flights/{fid}/track.geojson").json()
        assert len(track["features"][0]["geometry"]["coordinates"]) >= 4
        assert c.get(f"/api/v1/flights/{fid}/report.html").status_code == 200
