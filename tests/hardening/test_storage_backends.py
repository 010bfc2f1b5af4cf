"""The same models, migrations, storage and REST API on SQLite and on a real PostgreSQL server."""

from __future__ import annotations

import csv
import io
import threading
import time
from pathlib import Path

from appkit import add_people, fly, login, make_app
from fastapi.testclient import TestClient
from sqlalchemy import func, select, text
from sqlalchemy.orm import Session

from gcs.config import DBSettings
from gcs.db.engine import make_engine, upgrade
from gcs.db.models import Alert, AlertObservation, Base, Flight
from gcs.db.writer import DBWriter, Op
from gcs.loadgen import CAR, Box


def test_migrations_build_the_models_schema(db_url: str) -> None:
    from alembic.autogenerate import compare_metadata
    from alembic.migration import MigrationContext

    engine = make_engine(db_url)
    upgrade(engine)
    upgrade(engine)  # idempotent
    with engine.connect() as conn:
        diff = compare_metadata(MigrationContext.configure(conn, opts={"compare_type": True}), Base.metadata)
        assert diff == [], diff
        assert {"operators", "operator_sessions", "api_tokens", "audit_log", "vehicle_keys"} <= set(
            Base.metadata.tables)
        assert conn.execute(text("SELECT count(*) FROM alerts")).scalar_one() == 0
    engine.dispose()


def test_api_end_to_end(db_url: str, tmp_path: Path) -> None:
    boxes = [Box(0.7, 0.09), Box(1.3, -0.08, **CAR)]
    app = make_app(tmp_path, db_url)
    assert app.state.engine.dialect.name == db_url.split(":")[0].split("+")[0]
    add_people(app)
    with TestClient(app):
        fly(app, boxes=boxes, n=70, flight="f-1")
        otto = login(app, "otto")
        body = otto.get("/api/v1/alerts", params={"sort": "first_seen"}).json()
        assert body["total"] == 2, body
        classes = [a["class"] for a in body["items"]]
        assert classes == ["truck", "car"]
        assert all(a["in_row"] and a["snapshot_url"] for a in body["items"])
        # filters, pagination, sort
        assert otto.get("/api/v1/alerts", params={"class": "car"}).json()["total"] == 1
        assert otto.get("/api/v1/alerts", params={"vehicle": "nope"}).json()["total"] == 0
        page = otto.get("/api/v1/alerts", params={"limit": 1, "offset": 1, "sort": "-first_seen"}).json()
        assert page["total"] == 2 and len(page["items"]) == 1 and page["items"][0]["class"] == "truck"
        assert otto.get("/api/v1/alerts", params={"min_score": 2}).status_code == 422
        aid = body["items"][0]["id"]
        assert otto.get(f"/api/v1/alerts/{aid}/snapshot.jpg").content[:2] == b"\xff\xd8"
        # operator status change, audit trail
        r = otto.patch(f"/api/v1/alerts/{aid}", json={"status": "acknowledged", "note": "crew sent"})
        assert r.status_code == 200 and r.json()["status_by"] == "otto"
        assert otto.patch(f"/api/v1/alerts/{aid}", json={"status": "resolved"}).status_code == 200
        assert otto.patch(f"/api/v1/alerts/{aid}", json={"status": "new"}).status_code == 409  # undo goes to acknowledged
        hist = otto.get(f"/api/v1/alerts/{aid}/history").json()
        assert hist["status_changes"][0]["operator"] == "otto" and len(hist["observations"]) >= 1
        rows = list(csv.reader(io.StringIO(otto.get("/api/v1/alerts/export?format=csv").text)))
        assert rows[0][:3] == ["id", "key", "vehicle_id"] and len(rows) == 3
        flights = otto.get("/api/v1/flights").json()
        assert flights["total"] == 1 and flights["items"][0]["alerts"] == 2
        audit = login(app, "ada").get("/api/v1/admin/audit", params={"actor": "otto"}).json()["items"]
        assert any(e["action"] == "http.PATCH" and e["status"] == 200 for e in audit)
    # a second server on the same database continues the same flight: no new flight, no duplicate
    app2 = make_app(tmp_path / "second", db_url)
    with TestClient(app2):
        fly(app2, boxes=boxes, n=70, flight="f-1")
        c = login(app2, "otto")
        assert c.get("/api/v1/alerts").json()["total"] == 2
        assert c.get("/api/v1/flights").json()["total"] == 1


def test_concurrent_writers_never_duplicate_an_alert(db_url: str, tmp_path: Path) -> None:
    """Several writers (as several GCS processes would) upserting the same alerts at once."""
    engine = make_engine(db_url)
    upgrade(engine)
    writers = [DBWriter(make_engine(db_url), tmp_path / f"w{i}", DBSettings(flush_ms=1.0)) for i in range(4)]
    for w in writers:
        w.start()
    now = time.time()
    done = threading.Barrier(len(writers))

    def run(w: DBWriter, i: int) -> None:
        done.wait()
        for k in range(30):
            j = k % 6
            key = f"uav{j % 3}:flight-a:track{j}"
            w.submit(Op("alert", {"key": key, "vehicle_id": f"uav{j % 3}", "flight_key": "flight-a",
                                  "class_name": "truck", "class_votes": {"truck": 1.0}, "score_max": 0.5 + i / 10,
                                  "score_mean": 0.5, "observations": k + 1, "first_seen": now, "last_seen": now + k,
                                  "t_first": now, "t_last": now + k, "active": True, "updated_at": now + k}))
            w.submit(Op("observation", {"alert_key": key, "seq": k, "t": now + k, "t_sensor": now + k, "frame": k,
                                        "class_name": "truck", "score": 0.5}))

    threads = [threading.Thread(target=run, args=(w, i)) for i, w in enumerate(writers)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for w in writers:
        assert w.flush(30)
        w.stop()
    with Session(engine) as s:
        keys = list(s.execute(select(Alert.key)).scalars())
        assert len(keys) == len(set(keys)) == 6
        assert s.execute(select(func.count()).select_from(Flight)).scalar_one() == 3
        seqs = s.execute(select(AlertObservation.alert_id, AlertObservation.seq)).all()
        assert len(seqs) == len(set(seqs))
    for w in writers:
        w.engine.dispose()
    engine.dispose()

