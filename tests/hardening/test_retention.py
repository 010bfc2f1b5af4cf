"""Retention by age and by disk budget never deletes what belongs to unresolved or active alerts."""

from __future__ import annotations

import os
import time
from pathlib import Path

import numpy as np
from sqlalchemy import func, select, update
from sqlalchemy.orm import Session

from gcs.db.engine import make_engine, upgrade
from gcs.db.models import Alert, AlertObservation, LinkStat
from gcs.db.writer import DBWriter, Op, SnapshotImage
from gcs.metrics import Registry
from gcs.retention import RetentionJob, RetentionSettings

DAY = 86400.0
# key -> (status, active, age in days)
ALERTS = {"new-old": ("new", False, 40), "ack-old": ("acknowledged", False, 40), "res-old": ("resolved", False, 40),
          "dis-new": ("dismissed", False, 2), "res-active": ("resolved", True, 40), "dis-old": ("dismissed", False, 60)}


def _populate(db_url: str, data: Path, now: float) -> tuple[object, dict[str, int]]:
    engine = make_engine(db_url)
    upgrade(engine)
    w = DBWriter(engine, data)
    rgb = np.random.default_rng(0).integers(0, 255, (240, 320, 3), dtype=np.uint8)
    for key in ALERTS:
        d = {"key": f"uav1:f:{key}", "vehicle_id": "uav1", "flight_key": "f", "class_name": "truck",
             "class_votes": {"truck": 1.0}, "score_max": 0.8, "score_mean": 0.7, "observations": 3,
             "first_seen": now, "last_seen": now, "t_first": now, "t_last": now, "active": True, "updated_at": now,
             "_first": True, "frame": 1, "bbox": [10, 10, 40, 30]}
        w.submit(Op("alert", d, image=SnapshotImage(rgb, (10, 10, 40, 30), f"snapshots/uav1/f/{key}")))
        for seq in range(3):
            w.submit(Op("observation", {"alert_key": f"uav1:f:{key}", "seq": seq, "t": now, "t_sensor": now,
                                        "frame": seq, "class_name": "truck", "score": 0.7}))
    w.submit(Op("link", {"vehicle_id": "uav1", "flight_key": "f", "t": now - 40 * DAY, "fps": 15.0}))
    w.submit(Op("link", {"vehicle_id": "uav1", "flight_key": "f", "t": now, "fps": 15.0}))
    w._drain_inline()
    ids = {}
    with Session(engine) as s, s.begin():
        for key, (status, active, age) in ALERTS.items():
            t = now - age * DAY
            a = s.execute(select(Alert).where(Alert.key == f"uav1:f:{key}")).scalar_one()
            a.status, a.active, a.first_seen, a.last_seen = status, active, t - 60, t
            a.status_at = t if status != "new" else None
            ids[key] = a.id
            s.execute(update(AlertObservation).where(AlertObservation.alert_id == a.id).values(t=t))
    return engine, ids


def _files(data: Path, key: str) -> list[Path]:
    return [p for p in (data / "snapshots/uav1/f").glob(f"{key}*") if p.is_file()]


def _obs(engine: object, aid: int) -> int:
    with Session(engine) as s:  # type: ignore[arg-type]
        return int(s.execute(select(func.count()).select_from(AlertObservation)
                             .where(AlertObservation.alert_id == aid)).scalar_one())


def test_age_budget_orphans_and_metrics(db_url: str, tmp_path: Path) -> None:
    now = time.time()
    data = tmp_path / "var"
    engine, ids = _populate(db_url, data, now)
    for key in ALERTS:
        assert len(_files(data, key)) == 2, key  # snapshot + thumbnail
    orphan = data / "snapshots/uav1/f/orphan.jpg"
    orphan.write_bytes(b"\xff\xd8junk")
    os.utime(orphan, (now - 2 * DAY, now - 2 * DAY))
    pending = {"n": 1}
    reg = Registry()
    job = RetentionJob(engine, data, RetentionSettings(snapshot_days=30, observation_days=30, link_stats_days=30,
                                                       orphan_grace_s=DAY),
                       metrics=reg, spool_pending=lambda: pending["n"])
    rep = job.run_once(now)
    assert rep.errors == []
    # closed and old: snapshots and observations gone, the alert itself kept
    for key in ("res-old", "dis-old"):
        assert _files(data, key) == [] and _obs(engine, ids[key]) == 0
        with Session(engine) as s:
            a = s.get(Alert, ids[key])
            assert a is not None and a.snapshot_path is None and a.thumbnail_path is None
    # unresolved, active or recent: untouched
    for key in ("new-old", "ack-old", "res-active", "dis-new"):
        assert len(_files(data, key)) == 2 and _obs(engine, ids[key]) == 3, key
    assert rep.snapshots_deleted == 2 and rep.observations_deleted == 6 and rep.link_stats_deleted == 1
    assert rep.orphan_sweep_skipped and orphan.exists()  # the writer's journal may name it
    pending["n"] = 0
    rep = job.run_once(now)
    assert not orphan.exists() and rep.orphans_deleted == 1
    with Session(engine) as s:
        assert s.execute(select(func.count()).select_from(LinkStat)).scalar_one() == 1

    # disk budget smaller than what is left: the closed recent alert's files go, the rest stays
    job.update_settings({"max_snapshot_mb": 1e-6})
    rep = job.run_once(now)
    assert _files(data, "dis-new") == []
    for key in ("new-old", "ack-old", "res-active"):
        assert len(_files(data, key)) == 2, key
    assert rep.over_budget and rep.protected_bytes > 0
    text = reg.render()
    assert 'gcs_retention_deleted_total{kind="snapshot"} 3' in text
    assert "gcs_retention_over_budget 1" in text and "gcs_retention_last_run_timestamp_seconds" in text

    # closed alerts themselves, when configured
    job.update_settings({"closed_alert_days": 50, "max_snapshot_mb": None})
    rep = job.run_once(now)
    assert rep.alerts_deleted == 1
    with Session(engine) as s:
        assert s.get(Alert, ids["dis-old"]) is None and s.get(Alert, ids["res-old"]) is not None
        assert s.get(Alert, ids["new-old"]) is not None
    engine.dispose()


def test_periodic_job_runs_and_stops(tmp_path: Path) -> None:
    engine = make_engine(f"sqlite:///{tmp_path / 'g.db'}")
    upgrade(engine)
    job = RetentionJob(engine, tmp_path, RetentionSettings(interval_s=1.0))
    job.start()
    deadline = time.monotonic() + 15
    while job.last is None and time.monotonic() < deadline:
        time.sleep(0.1)
    job.stop()
    assert job.last is not None and job.last.errors == []
    engine.dispose()
