"""MQTT through a real Mosquitto: every alert's new/update/end in order, nothing lost across a
broker outage, the outbox bound, retained state and availability (issue 17, item 1)."""

from __future__ import annotations

import os
import threading
from pathlib import Path
from typing import Any

from appkit import fly, frames, make_app
from fastapi.testclient import TestClient
from pubkit import Broker, Recorder, wait_for

from gcs.config import MQTTSettings
from gcs.events import EventBus
from gcs.loadgen import Box, SyntheticScene
from gcs.metrics import Registry
from gcs.publish.mqtt import MQTTPublisher

#: Length of the broker outage, s: issue #17's 30 s (the station queues, reconnects and sends in
#: order; reconnect_max_s = 1 s here). PIPEWATCH_MQTT_OUTAGE_S=3 runs a shorter one while developing.
OUTAGE_S = float(os.environ.get("PIPEWATCH_MQTT_OUTAGE_S", "30"))
ALERT_EVENTS = ("alert.new", "alert.update", "alert.end", "alert.status")


def _app(tmp: Path, broker: Broker) -> Any:
    return make_app(tmp, mqtt={"host": "127.0.0.1", "port": broker.port, "reconnect_max_s": 1},
                    alerts={"end_after_s": 0.5})


def _published(app: Any) -> int:
    return sum(app.state.bus.published[t] for t in ALERT_EVENTS)


def _alert_messages(rec: Recorder) -> list[dict[str, Any]]:
    """Alert messages as received, a QoS 1 re-delivery (same id and seq) counted once."""
    out, seen = [], set()
    for m in rec.json_on("pipewatch/alerts"):
        if (m["id"], m["seq"]) not in seen:
            seen.add((m["id"], m["seq"]))
            out.append(m)
    return out


def _check_order(msgs: list[dict[str, Any]], ended: set[int]) -> None:
    ids = [m["event_id"] for m in msgs]
    assert ids == sorted(ids), "messages arrived out of order"
    by_alert: dict[int, list[dict[str, Any]]] = {}
    for m in msgs:
        by_alert.setdefault(m["id"], []).append(m)
    assert set(by_alert) == ended, (set(by_alert), ended)
    for aid, ms in by_alert.items():
        assert [m["seq"] for m in ms] == list(range(1, len(ms) + 1)), f"alert {aid}: a message is missing"
        assert ms[0]["type"] == "new" and ms[0]["before"] is None
        assert ms[-1]["type"] == "end" and ms[-1]["after"]["active"] is False
        assert all(m["type"] == "update" for m in ms[1:-1]), [m["type"] for m in ms]
        for prev, cur in zip(ms, ms[1:], strict=False):
            assert cur["before"] == prev["after"]


def test_every_alert_new_update_end_arrives_in_order(tmp_path: Path, broker: Broker, recorder: Recorder) -> None:
    app = _app(tmp_path, broker)
    with TestClient(app):
        wait_for(app.state.mqtt.connected.is_set, 20, "the station's MQTT connection")
        fly(app, boxes=[Box(0.9, 0.10), Box(1.1, -0.08)])
        wait_for(lambda: app.state.bus.published["alert.end"] >= 1 and
                 app.state.bus.published["alert.end"] == app.state.bus.published["alert.new"], 30, "every alert to end")
        wait_for(lambda: len(_alert_messages(recorder)) == _published(app), 30, "every alert message")
        ended = {m["id"] for m in _alert_messages(recorder) if m["type"] == "end"}
        _check_order(_alert_messages(recorder), ended)
        assert app.state.bus.published["alert.new"] == len(ended) >= 1
        state = recorder.json_on("pipewatch/uav1/state")
        assert state and state[-1]["vehicle_id"] == "uav1"
    wait_for(lambda: any(t == "pipewatch/availability" and p == b"offline" for t, p, _ in recorder.messages),
             10, "availability offline at stop")
    assert (b"online" in [p for t, p, _ in recorder.messages if t == "pipewatch/availability"])


def test_broker_outage_mid_flight_loses_nothing_and_keeps_order(tmp_path: Path, broker: Broker,
                                                                 recorder: Recorder) -> None:
    app = _app(tmp_path, broker)
    scene = SyntheticScene(boxes=[Box(0.9, 0.10), Box(1.3, -0.08)])
    fs = frames(scene, "uav1", 90)
    with TestClient(app):
        pub, st = app.state.mqtt, app.state.station
        wait_for(pub.connected.is_set, 20, "the station's MQTT connection")
        for f in fs[:35]:
            st.process(f)
        wait_for(lambda: app.state.bus.published["alert.new"] >= 1, 30, "the first alert")
        broker.stop()
        wait_for(lambda: not pub.connected.is_set(), 20, "the station to see the broker gone")
        for f in fs[35:]:  # the flight goes on: detection and storage do not wait for the broker
            st.process(f)
        assert st.idle(60)
        wait_for(lambda: app.state.bus.published["alert.end"] == app.state.bus.published["alert.new"], 30,
                 "every alert to end during the outage")
        wait_for(lambda: len(pub.outbox) >= 2, 10, "messages queued during the outage")
        queued = len(pub.outbox)
        threading.Event().wait(OUTAGE_S)  # the outage itself (the scenario), not a synchronisation
        broker.start()
        try:
            wait_for(lambda: len(_alert_messages(recorder)) == _published(app), 60, "every alert message after reconnect")
        except AssertionError as exc:
            raise AssertionError(f"{exc}: received {len(_alert_messages(recorder))} of {_published(app)} "
                                 f"({dict(app.state.bus.published)}), outbox {len(pub.outbox)}, "
                                 f"connected {pub.connected.is_set()}, recorder {recorder.client.is_connected()}, "
                                 f"{app.state.metrics.render().count('gcs_mqtt_published_total')}") from None
        wait_for(lambda: len(pub.outbox) == 0, 20, "the outbox to drain")
        ended = {m["id"] for m in _alert_messages(recorder) if m["type"] == "end"}
        _check_order(_alert_messages(recorder), ended)
        assert queued >= 2 and pub.outbox.dropped == 0
        assert app.state.bus.published["alert.new"] == len(ended)


def _bus_alert(bus: EventBus, aid: int, kind: str, active: bool = True) -> None:
    bus.publish(f"alert.{kind}", {"id": aid, "active": active, "class_name": "car", "score_max": 0.9})


def test_outbox_bound_drops_oldest_counts_them_and_sends_the_rest_in_order(broker: Broker,
                                                                          recorder: Recorder) -> None:
    broker.stop()
    bus, reg = EventBus(), Registry()
    pub = MQTTPublisher(MQTTSettings(host="127.0.0.1", port=broker.port, queue_max=10, reconnect_max_s=1), bus, reg)
    pub.start()
    try:
        for aid in range(1, 26):
            _bus_alert(bus, aid, "new")
        wait_for(lambda: pub.outbox.dropped == 15, 10, "15 dropped messages")
        assert "gcs_mqtt_dropped_total 15" in reg.render()
        broker.start()
        wait_for(lambda: len(_alert_messages(recorder)) == 10, 30, "the 10 kept messages")
        assert [m["id"] for m in _alert_messages(recorder)] == list(range(16, 26))
        wait_for(lambda: "gcs_mqtt_queue_depth 0" in reg.render(), 10, "an empty outbox")
    finally:
        pub.stop()


def test_vehicle_state_is_retained_and_coalesces_while_down(broker: Broker, tmp_path: Path) -> None:
    bus = EventBus()
    pub = MQTTPublisher(MQTTSettings(host="127.0.0.1", port=broker.port, state_every_s=0, reconnect_max_s=1), bus)
    broker.stop()
    pub.start()
    try:
        bus.publish("vehicle.online", {"vehicle_id": "uav/1", "flight_id": 3})
        for i in range(50):
            bus.publish("telemetry", {"vehicle_id": "uav/1", "telemetry": {"i": i}, "navigator": None})
        # 51 states became one (two if the sender held the first as the broker's next when the rest came)
        wait_for(lambda: len(pub.outbox) in (1, 2) and b'"i":49' in pub.outbox._items[-1].payload, 10,
                 "the states coalesced into one")
        broker.start()
        wait_for(lambda: len(pub.outbox) == 0, 20, "the state to be sent")
    finally:
        pub.stop()
    late = Recorder(broker.port, "pipewatch/+/state")  # subscribes after: gets the retained state
    late.start()
    try:
        wait_for(lambda: bool(late.messages), 10, "the retained state")
        topic, payload, retained = late.messages[-1]
        assert topic == "pipewatch/uav_1/state" and retained
        assert late.json_on(topic)[-1]["telemetry"] == {"i": 49}
    finally:
        late.stop()


WILL_SCRIPT = """
import sys, threading
from gcs.config import MQTTSettings
from gcs.events import EventBus
from gcs.publish.mqtt import MQTTPublisher
pub = MQTTPublisher(MQTTSettings(host="127.0.0.1", port=int(sys.argv[1]), keepalive_s=5), EventBus())
pub.start()
pub.connected.wait(20)
print("connected", flush=True)
threading.Event().wait()
"""


def test_last_will_says_offline_when_the_station_dies(broker: Broker) -> None:
    import signal
    import subprocess
    import sys

    rec = Recorder(broker.port, "pipewatch/availability")
    rec.start()
    proc = subprocess.Popen([sys.executable, "-c", WILL_SCRIPT, str(broker.port)], stdout=subprocess.PIPE, text=True)
    try:
        assert proc.stdout is not None and proc.stdout.readline().strip() == "connected"
        wait_for(lambda: (b"online" in [p for _, p, _ in rec.messages]), 10, "availability online")
        proc.send_signal(signal.SIGKILL)  # no clean stop: only the broker's last will can tell
        proc.wait(10)
        wait_for(lambda: rec.messages[-1][1] == b"offline", 20, "the last will")
    finally:
        if proc.poll() is None:
            proc.kill()
        rec.stop()


def test_an_unreadable_password_file_turns_mqtt_off_not_the_station(tmp_path: Path, caplog: Any) -> None:
    app = make_app(tmp_path, mqtt={"host": "127.0.0.1", "username": "gcs", "password_file": str(tmp_path / "nope")})
    assert app.state.mqtt is None
    assert any("MQTT is off" in r.getMessage() and "nope" in r.getMessage() for r in caplog.records)
    with TestClient(app) as c:
        assert c.get("/healthz").status_code == 200
