"""Storage: migrations agree with the models, idempotent upserts, the journal during an outage."""

from __future__ import annotations

import sqlite3
import threading
import time
from pathlib import Path

import numpy as np
from alembic.autogenerate import compare_metadata
from alembic.migration import MigrationContext
from sqlalchemy import func, inspect, select
from sqlalchemy.orm import Session

from gcs.config import DBSettings
from gcs.db.engine import make_engine, upgrade
from gcs.db.models import Alert, AlertObservation, Base, Flight, Vehicle
from gcs.db.writer import DBWriter, Op, OpResult, SnapshotImage


def _alert(key: str, **kw: object) -> dict:
    d = {"key": key, "vehicle_id": "uav1", "flight_key": "f1", "class_name": "car", "class_votes": {"car": 1.0},
         "score_max": 0.9, "score_mean": 0.8, "observations": 2, "first_seen": 100.0, "last_seen": 101.0,
         "t_first": 0.0, "t_last": 1.0, "active": True, "in_row": True, "updated_at": time.time()}
    d.update(kw)
    return d


def test_migrations_match_the_models(tmp_path: Path) -> None:
    engine = make_engine(f"sqlite:///{tmp_path / 'm.db'}")
    upgrade(engine)
    upgrade(engine)  # idempotent
    with engine.connect() as conn:
        ctx = MigrationContext.configure(conn, opts={"compare_type": True})
        diff = compare_metadata(ctx, Base.metadata)
    assert diff == [], diff
    names = set(inspect(engine).get_table_names())
    assert {"vehicles", "flights", "alerts", "alert_observations", "alert_status_changes", "link_stats"} <= names
    with engine.connect() as conn:
        assert conn.exec_driver_sql("PRAGMA journal_mode").scalar() == "wal"


def test_upserts_are_idempotent_and_keep_operator_fields(tmp_path: Path) -> None:
    engine = make_engine(f"sqlite:///{tmp_path / 'u.db'}")
    upgrade(engine)
    w = DBWriter(engine, tmp_path, DBSettings(flush_ms=1))
    w.start()
    ids: list[OpResult] = []
    w.submit(Op("flight", {"vehicle_id": "uav1", "key": "f1", "started_at": 100.0, "last_frame_at": 100.0,
                           "frames": 1}))
    rgb = np.full((60, 80, 3), 120, np.uint8)
    w.submit(Op("alert", _alert("k1", _first=True), on_done=ids.append,
                image=SnapshotImage(rgb, (10, 10, 20, 10), "snapshots/uav1/f1/k1")))
    w.submit(Op("observation", {"alert_key": "k1", "seq": 1, "t": 100.0, "t_sensor": 0.0, "frame": 3,
                                "class_name": "car", "score": 0.9}))
    assert w.flush()
    with Session(engine) as s:
        a = s.execute(select(Alert)).scalar_one()
        a.status, a.status_by = "acknowledged", "alice"
        s.commit()
    # the same alert again (a restart re-sending it), the same observation again
    w.submit(Op("alert", _alert("k1", observations=50, last_seen=200.0), on_done=ids.append))
    w.submit(Op("observation", {"alert_key": "k1", "seq": 1, "t": 100.0, "t_sensor": 0.0, "frame": 3,
                                "class_name": "car", "score": 0.9}))
    assert w.flush()
    w.stop()
    assert [r.stored for r in ids] == ["db", "db"] and ids[0].id == ids[1].id
    with Session(engine) as s:
        assert s.execute(select(func.count()).select_from(Alert)).scalar_one() == 1
        assert s.execute(select(func.count()).select_from(AlertObservation)).scalar_one() == 1
        a = s.execute(select(Alert)).scalar_one()
        assert a.observations == 50 and a.last_seen == 200.0
        assert a.status == "acknowledged" and a.status_by == "alice"  # detection never touches them
        assert a.snapshot_path and (tmp_path / a.snapshot_path).is_file() and (tmp_path / a.thumbnail_path).is_file()
        assert s.get(Vehicle, "uav1") is not None and s.execute(select(Flight)).scalar_one().key == "f1"


def test_database_outage_spools_and_replays_without_loss_or_duplicates(tmp_path: Path) -> None:
    db = tmp_path / "o.db"
    engine = make_engine(f"sqlite:///{db}", busy_timeout_ms=50)
    upgrade(engine)
    w = DBWriter(engine, tmp_path, DBSettings(flush_ms=1, retry_s=0.2))
    w.start()
    results: list[OpResult] = []
    w.submit(Op("alert", _alert("a0"), on_done=results.append))
    assert w.flush()
    # another process holds the write lock: commits fail with "database is locked"
    locker = sqlite3.connect(db, timeout=0.05, check_same_thread=False)
    locker.execute("BEGIN EXCLUSIVE")
    for i in range(1, 6):
        w.submit(Op("alert", _alert(f"a{i}"), on_done=results.append))
    assert w.flush()
    assert {r.stored for r in results[1:]} == {"spool"} and w.spool.pending() >= 1
    assert not w.db_ok
    locker.rollback()
    locker.close()
    w.submit(Op("alert", _alert("a1", observations=9), on_done=results.append))  # an update after the outage
    deadline = time.monotonic() + 10
    while w.spool.pending() and time.monotonic() < deadline:
        w.flush()
        time.sleep(0.1)
    assert w.flush()
    w.stop()
    assert w.spool.pending() == 0 and results[-1].stored == "db"
    with Session(engine) as s:
        keys = sorted(s.execute(select(Alert.key)).scalars())
        assert keys == [f"a{i}" for i in range(6)]
        assert s.execute(select(Alert.observations).where(Alert.key == "a1")).scalar_one() == 9


def test_writer_batches_off_the_caller_thread(tmp_path: Path) -> None:
    engine = make_engine(f"sqlite:///{tmp_path / 'b.db'}")
    upgrade(engine)
    w = DBWriter(engine, tmp_path, DBSettings(flush_ms=20))
    w.start()
    caller = threading.get_ident()
    seen: list[int] = []
    t0 = time.perf_counter()
    for i in range(200):
        w.submit(Op("alert", _alert(f"b{i}"), on_done=lambda r: seen.append(threading.get_ident())))
    submit_s = time.perf_counter() - t0
    assert w.flush()
    w.stop()
    assert submit_s < 0.05  # submit never waits for the database
    assert len(seen) == 200 and caller not in seen
    assert w.m_batches.total() < 50  # batched: far fewer transactions than operations


def test_status_change_is_a_newer_row_version(tmp_path: Path) -> None:
    """An operator's change bumps ``updated_at``: the dashboard keeps the newest version of an
    alert, so an ``alert.update`` read from the row before the change and published after it
    cannot turn an acknowledged alert back into a new one on screen."""
    from gcs.db.queries import alert_to_dict, change_status

    engine = make_engine(f"sqlite:///{tmp_path / 'v.db'}")
    upgrade(engine)
    w = DBWriter(engine, tmp_path, DBSettings(flush_ms=1))
    w.start()
    w.submit(Op("flight", {"vehicle_id": "uav1", "key": "f1", "started_at": 100.0, "last_frame_at": 100.0,
                           "frames": 1}))
    w.submit(Op("alert", _alert("k1", _first=True, updated_at=time.time() - 5.0)))  # last observation 5 s ago
    assert w.flush()
    w.stop()
    with Session(engine) as s:
        a = s.execute(select(Alert)).scalar_one()
        stale = alert_to_dict(a)  # what a concurrent alert.update event carries
        a, _ = change_status(s, a.id, "acknowledged", None, "alice")
        fresh = alert_to_dict(a)
    assert stale["status"] == "new" and fresh["status"] == "acknowledged"
    assert fresh["updated_at"] > stale["updated_at"]  # ISO 8601 UTC strings order as times
