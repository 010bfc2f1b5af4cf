"""Loiter on threat, the station's side (issue 17 item 5): ``confirm`` offers the alert to the
operators (event + ``GET /alerts/{id}/loiter``) and sends nothing by itself; the operator's
``POST /alerts/{id}/loiter`` sends the link's ``loiter`` with the alert's position (through a real
UDP receiver on loopback) and is audited; ``off`` offers nothing. The closed loop with ``auto`` is
tests/integration/test_loiter_on_threat.py."""

from __future__ import annotations

import threading
import time
from pathlib import Path

import httpx
from gcs_synthetic import SyntheticWorld
from gcs_testutil import ThreadServer, alert_dialog, free_port
from sqlalchemy import select
from sqlalchemy.orm import Session

from gcs.app import create_app
from gcs.config import ClipSettings, GCSSettings, LoiterOnThreatSettings
from gcs.db.models import Alert, AuditEntry
from gcs.ingest import start_receiver_thread
from gcs.loadgen import Box

CHROMIUM = "/usr/bin/chromium"


def _receiver(settings: GCSSettings, station):  # noqa: ANN001, ANN202 - the app's receiver factory
    return start_receiver_thread("127.0.0.1", 0, None, on_frame=station.submit, insecure=True)


def _run(tmp: Path, policy: str, dashboard: bool = False) -> tuple:
    settings = GCSSettings(data_dir=tmp / "var", open=True, dashboard=dashboard, clips=ClipSettings(enabled=False),
                           loiter_on_threat=LoiterOnThreatSettings(policy=policy, hold_s=12.0))
    app = create_app(settings, receiver_factory=_receiver)
    world = SyntheticWorld(boxes=[Box(1.0, 0.09)])
    srv = ThreadServer(app, free_port()).__enter__()
    st = app.state.station
    sub = st.bus.subscribe(["alert."])
    for i in range(40):
        st.process(world.frame("uav1", i, 0.6 + 0.01 * i, t0=time.time() - 5, dt=1 / 15, flight="loiter"))
    assert st.idle(10)
    types = [e.type for e in sub.drain()]
    sub.close()
    with Session(st.engine) as s:
        aid = s.execute(select(Alert.id)).scalar_one()
    return srv, st, aid, types


def test_confirm_offers_and_the_operator_sends(tmp_path: Path) -> None:
    srv, st, aid, types = _run(tmp_path, "confirm")
    try:
        assert "alert.loiter_offer" in types and st.threat_loiter.sent == []  # nothing sent by itself
        offer = httpx.get(f"{srv.url}/api/v1/alerts/{aid}/loiter").json()
        assert offer == {"alert_id": aid, "policy": "confirm", "hold_s": 12.0, "available": True, "reason": None}
        r = httpx.post(f"{srv.url}/api/v1/alerts/{aid}/loiter", json={})
        assert r.status_code == 202, r.text
        body = r.json()
        with Session(st.engine) as s:
            a = s.get(Alert, aid)
            north, east = a.north, a.east
        assert body["vehicle_id"] == "uav1" and body["command"] == "loiter"
        assert body["args"] == {"north": round(north, 4), "east": round(east, 4), "hold_s": 12.0, "alert_id": aid}
        assert abs(north - 1.0) < 0.03 and abs(east - 0.09) < 0.03  # the truck's position
        assert httpx.post(f"{srv.url}/api/v1/alerts/{aid}/loiter", json={"hold_s": -1}).status_code == 422
        assert httpx.post(f"{srv.url}/api/v1/alerts/999/loiter", json={}).status_code == 404
    finally:
        srv.__exit__(None, None, None)
    with Session(st.engine) as s:
        audit = [(a.action, a.target, a.status) for a in s.execute(select(AuditEntry)).scalars()]
    assert ("http.POST", f"/api/v1/alerts/{aid}/loiter", 202) in audit
    assert not [a for a in audit if a[0].startswith("alert.loiter")]  # no automatic command


def test_off_offers_nothing(tmp_path: Path) -> None:
    srv, st, aid, types = _run(tmp_path, "off")
    try:
        assert "alert.loiter_offer" not in types and st.threat_loiter.sent == []
        assert httpx.get(f"{srv.url}/api/v1/alerts/{aid}/loiter").json()["policy"] == "off"
    finally:
        srv.__exit__(None, None, None)


def test_dashboard_offers_loiter_over_it_and_sends_it(tmp_path: Path, system_dep) -> None:  # noqa: ANN001
    """Policy ``confirm`` in Debian's headless Chromium: the alert dialog shows "Loiter over it"
    (evidence.js, from GET .../loiter); clicking it POSTs, the command goes out over the real
    receiver and the request is audited."""
    system_dep(Path(CHROMIUM), "Debian's chromium: make system-deps")
    srv, st, aid, _ = _run(tmp_path, "confirm", dashboard=True)
    world = SyntheticWorld(boxes=[Box(1.0, 0.09)])
    stop = threading.Event()

    def keep_flying() -> None:  # the vehicle stays online and the truck in view
        i = 1000
        while not stop.wait(0.2):
            st.submit(world.frame("uav1", i, 0.99, flight="loiter"))
            i += 1

    feeder = threading.Thread(target=keep_flying, daemon=True)
    feeder.start()
    try:
        with alert_dialog(srv.url, aid) as (page, errors):
            page.locator("#ad-loiter").wait_for(timeout=15_000)
            page.click("#ad-loiter")
            page.wait_for_function("() => (document.getElementById('ad-loiter-msg') || {}).textContent"
                                   " === 'loiter sent to uav1'", timeout=10_000)
            assert errors == []
        assert [s["alert_id"] for s in st.threat_loiter.sent] == [aid]
    finally:
        stop.set()
        feeder.join(5)
        srv.__exit__(None, None, None)
    with Session(st.engine) as s:
        audit = [(a.action, a.target) for a in s.execute(select(AuditEntry)).scalars()]
    assert ("http.POST", f"/api/v1/alerts/{aid}/loiter") in audit
