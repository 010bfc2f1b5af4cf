"""A ground station killed mid-flight and restarted on the same database (in process, real
SQLite): the resumed flight keeps one alert per intruder, whatever the aircraft was seeing when
the new process took its first frame (issue 15: the SIGKILL test's duplicate under CPU load)."""

from __future__ import annotations

import collections
import time
from pathlib import Path

import pytest
from gcs_synthetic import SyntheticWorld
from sqlalchemy import select
from sqlalchemy.orm import Session

from gcs.config import GCSSettings
from gcs.db.engine import make_engine, upgrade
from gcs.db.models import Alert
from gcs.loadgen import Box
from gcs.station import GroundStation

FPS, SPEED, LENGTH = 15, 0.35, 1.8  # the hardening test's aircraft, one truck, a shorter pass


@pytest.mark.parametrize("restart_at", [1.45, 1.5])
def test_restart_with_an_intruder_half_out_of_view_makes_no_second_alert(tmp_path: Path, restart_at: float) -> None:
    """The truck (north 1.0, 18 cm long) is seen by the first process only before it comes
    into view; the second process starts with it half out of the bottom of the image (cut by the
    border), then the aircraft flies the pass again and sees it enter from the top."""
    box = Box(1.0, 0.09)
    world = SyntheticWorld(boxes=[box])
    n = round(LENGTH / SPEED * FPS)
    step = LENGTH / n
    t0 = time.time() - 100.0
    frames = {}

    def frame(i: int):  # noqa: ANN202 - ReceivedFrame
        j = i % n
        if j not in frames:
            frames[j] = world.frame("uav1", i, j * step, t0=t0)
        f = frames[j]
        f.frame, f.t_sensor = i, t0 + i / FPS
        f.t_sent, f.t_received = f.t_sensor, time.time()
        return f

    settings = GCSSettings(data_dir=tmp_path / "var")
    engine = make_engine(f"sqlite:///{tmp_path / 'gcs.db'}")
    upgrade(engine)
    first = GroundStation(settings, engine)
    first.writer.start()
    for i in range(8):  # the flight exists; nothing in view yet
        first.process(frame(i))
    first.writer.flush()
    first.writer.stop()  # killed: nothing more is written

    second = GroundStation(settings, engine)
    second.writer.start()
    k = int(round(restart_at / step))
    for i in range(k, n + k + 5):  # the rest of the pass, then the pass again past the truck
        second.process(frame(i))
    assert second.writer.flush()
    second.writer.stop()
    with Session(engine) as s:
        rows = s.execute(select(Alert)).scalars().all()
    assert len(rows) == 1, [(r.id, r.north, r.observations) for r in rows]
    assert len({r.flight_id for r in rows}) == 1
    assert abs(rows[0].north - box.north) < 0.05
    assert collections.Counter(r.class_name for r in rows)


def test_journal_is_replayed_before_start_returns(tmp_path: Path) -> None:
    """Alerts journaled during an outage before a crash are in the database as soon as the
    writer has started -- before the station's first look-up of the flight to resume."""
    from gcs.db.spool import Spool
    from gcs.db.writer import DBWriter

    engine = make_engine(f"sqlite:///{tmp_path / 'gcs.db'}")
    upgrade(engine)
    now = time.time()
    alert = {"key": "uav1:f1:abc", "vehicle_id": "uav1", "flight_key": "f1", "class_name": "truck",
             "class_votes": {"truck": 1.0}, "score_max": 0.9, "score_mean": 0.9, "observations": 2,
             "first_seen": now, "last_seen": now, "t_first": now, "t_last": now, "active": True,
             "in_row": True, "updated_at": now}
    Spool(tmp_path / "var" / "spool").append([
        {"kind": "flight", "data": {"vehicle_id": "uav1", "key": "f1", "started_at": now, "last_frame_at": now,
                                    "frames": 10}},
        {"kind": "alert", "data": alert}])
    w = DBWriter(engine, tmp_path / "var")
    w.start()
    try:
        with Session(engine) as s:  # no wait: the replay happened inside start()
            assert s.execute(select(Alert.key)).scalars().all() == ["uav1:f1:abc"]
        assert w.spool.pending() == 0
    finally:
        w.stop()
