"""The response models change nothing in the JSON: each answer equals what the query helpers
build (``gcs.db.queries``, ``GroundStation.route``), value for value."""

from __future__ import annotations

import json
import time
from pathlib import Path

from fastapi.testclient import TestClient
from gcs_synthetic import Box, SyntheticWorld
from sqlalchemy import func, select
from sqlalchemy.orm import Session

from gcs.api import schemas
from gcs.app import create_app
from gcs.config import GCSSettings
from gcs.db import queries as q
from gcs.db.models import Alert, Flight


def _plain(obj: object) -> object:
    return json.loads(json.dumps(obj))


def test_answers_equal_the_helpers_dicts(tmp_path: Path) -> None:
    app = create_app(GCSSettings(data_dir=tmp_path / "var", open=True, dashboard=False), receiver_factory=None)
    world = SyntheticWorld(boxes=[Box(0.6, 0.08, 0.09, 0.036, 0.029), Box(0.9, -0.06, 0.18, 0.05, 0.068)])
    with TestClient(app) as c:
        st = app.state.station
        t0 = time.time()
        for i in range(40):
            f = world.frame("uav1", i, i * 0.025, t0=t0)
            f.metadata["telemetry"]["home"] = {"lat": 52.0, "lon": -0.6, "alt": 100.0}
            st.submit(f)
        assert st.idle(30) and st.writer.flush()
        with Session(app.state.engine) as s:
            alerts = list(s.execute(select(Alert).order_by(Alert.first_seen.desc(), Alert.id.desc())).scalars())
            assert alerts
            a = alerts[0]
            assert c.get(f"/api/v1/alerts/{a.id}").json() == _plain(q.alert_to_dict(a))
            assert c.get(f"/api/v1/alerts/{a.id}/history").json() == _plain(q.alert_history(s, a.id))
            page = c.get("/api/v1/alerts?sort=-first_seen").json()
            assert {x["id"] for x in page["items"]} == {x.id for x in alerts}
            for item in page["items"]:
                assert item == _plain(q.alert_to_dict(s.get(Alert, item["id"])))
                # every key is declared in the model (a new key must be added to gcs/api/schemas.py)
                assert not schemas.AlertOut.model_validate(item).model_extra
            (fl,) = s.execute(select(Flight)).scalars().all()
            n = s.execute(select(func.count()).select_from(Alert).where(Alert.flight_id == fl.id)).scalar_one()
            assert c.get(f"/api/v1/flights/{fl.id}").json() == _plain(q.flight_to_dict(fl, n))
            assert c.get("/api/v1/flights").json()["items"] == [_plain(q.flight_to_dict(fl, n))]
        assert c.get("/api/v1/vehicles/uav1/route").json() == _plain(st.route("uav1"))
        v = c.get("/api/v1/vehicles/uav1").json()
        assert not schemas.VehicleDetail.model_validate(v).model_extra
        assert not schemas.FlightOut.model_validate(c.get("/api/v1/flights").json()["items"][0]).model_extra
        assert v["telemetry"] == {"mode": "GUIDED", "home": {"lat": 52.0, "lon": -0.6, "alt": 100.0}, "battery": 0.9}
        assert set(v) == {"id", "name", "online", "first_seen", "last_seen", "flight_id", "telemetry", "fps",
                          "latency_ms", "navigator", "link", "frames", "detect_ms", "active_alerts"}
        assert set(c.get("/api/v1/vehicles").json()[0]) == set(v) - {"navigator", "link", "frames", "detect_ms",
                                                                      "active_alerts"}
