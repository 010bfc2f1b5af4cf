"""Loiter on threat, closed loop (issue 17 item 5): ``python -m onboard fly --sim --scenario flight5``
streams over the real UDP link (authenticated, 127.0.0.1) to a real :class:`GroundStation` in this
process, whose policy is ``auto``; the station detects the in-ROW intruders, sends ``loiter`` with
each alert's position, the aircraft holds over it and resumes, and the route is completed.

Why this split: the aircraft may not import ``gcs``, and the decision to loiter is the ground's
(detection runs there), so the honest loop is the two real halves joined by the real link -- the
onboard agent in its own process (as it flies), the station here (so the test reads its audit
rows and sent commands directly). Nothing is injected: the hold targets are the station's
estimates; the report scores each hold against the scene's true object positions.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

import pytest
from sqlalchemy import select
from sqlalchemy.orm import Session

from gcs.config import AlertSettings, ClipSettings, GCSSettings, LoiterOnThreatSettings
from gcs.db.engine import make_engine, upgrade
from gcs.db.models import Alert, AuditEntry
from gcs.ingest import start_receiver_thread
from gcs.station import GroundStation
from onboard.link import Keyring, generate_key, write_key_file

ROOT = Path(__file__).resolve().parents[2]
HOLD_S = 4.0
#: target of the issue: the aircraft within 0.1 m (rig scale) of the intruder while it holds
MAX_ERROR_M = 0.10


@pytest.mark.slow
def test_auto_loiter_holds_over_each_intruder_and_completes_the_route(tmp_path: Path) -> None:
    entry = generate_key("uav5")
    key = write_key_file(entry, tmp_path / "uav5.key")
    settings = GCSSettings(data_dir=tmp_path / "var", clips=ClipSettings(enabled=False),
                           alerts=AlertSettings(),
                           loiter_on_threat=LoiterOnThreatSettings(policy="auto", hold_s=HOLD_S))
    engine = make_engine(f"sqlite:///{tmp_path / 'gcs.db'}")
    upgrade(engine)
    station = GroundStation(settings, engine)
    station.start()
    rx = start_receiver_thread("127.0.0.1", 0, Keyring([entry]), on_frame=station.submit)
    station.receiver = rx
    report = tmp_path / "flight5.json"
    log = tmp_path / "fly.log"
    cmd = [sys.executable, "-m", "onboard", "fly", "--sim", "--scenario", "flight5", "--gcs",
           f"127.0.0.1:{rx.address[1]}", "--key-file", str(key), "--report", str(report), "--max-duration", "240"]
    t0 = time.monotonic()
    with log.open("wb") as out:
        p = subprocess.Popen(cmd, cwd=ROOT, stdout=out, stderr=subprocess.STDOUT)
        try:
            rc = p.wait(timeout=420)
        finally:
            if p.poll() is None:
                p.kill()
                p.wait()
            station.receiver = None
            rx.stop()
            station.stop()
    wall = time.monotonic() - t0
    text = log.read_text()
    assert rc == 0, text[-4000:]
    r = json.loads(report.read_text())
    assert r["completed"] is True and r["ended"] == "completed", text[-3000:]

    with Session(engine) as s:
        alerts = list(s.execute(select(Alert)).scalars())
        audit = list(s.execute(select(AuditEntry).where(AuditEntry.actor == "system")).scalars())
    sent = station.threat_loiter.sent
    assert alerts and len(sent) == len([a for a in alerts if a.north is not None])
    assert {a.action for a in audit} >= {"alert.loiter.auto", "alert.loiter.ack"}
    assert all(a.actor_kind == "system" for a in audit)
    assert sum(1 for a in audit if a.action == "alert.loiter.auto") == len(sent)

    holds = r["holds"]
    loiters = [c for c in r["ground_commands"] if c["command"] == "loiter"]
    assert len(loiters) == len(sent) and all(c["result"] == "accepted" for c in loiters), loiters
    assert len(holds) == len(sent)
    for line in holds:
        print(json.dumps(line))
    for h in holds:  # each alert's hold ran its full time over its intruder (queued behind the previous one)
        assert h["ended_by"] == "timer" and h["arrived_after_s"] is not None, h
        assert h["held_s"] >= HOLD_S - 0.5, h
        assert h["error_m"] <= MAX_ERROR_M, h
    kinds = {h["intruder"]["kind"] for h in holds if "intruder" in h}
    print(f"flight5 with loiter on threat: {len(alerts)} alerts, {len(holds)} holds over {sorted(kinds)}, "
          f"flight {r['duration_s']} s, wall {wall:.0f} s")
