"""MQTT publish latency and webhook delivery latency, from the alert's database commit.

    taskset -c 1 .venv/bin/python bench/bench_publish.py [--alerts 200] [--rate 20]

A real Mosquitto (``/usr/sbin/mosquitto``, on a free port) and an HTTP receiver on 127.0.0.1; the
station's own database writer (SQLite, ``synchronous=FULL``) commits each alert and its commit
callback publishes ``alert.new`` on the bus exactly as the station does
(:meth:`gcs.stages.publish.Publication.alert`: read the row back, publish); the MQTT
publisher (QoS 1) and the webhook dispatcher take it from there. Latency = the subscriber's /
receiver's arrival time minus the writer's commit time (one clock: same machine). Alerts are
paced at ``--rate`` per second (a busy flight raises a few per second). Target (issue 17):
MQTT p95 <= 50 ms. The machine reference workload (bench_perception) is printed beside.
"""

from __future__ import annotations

import argparse
import socket
import subprocess
import sys
import tempfile
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any

import numpy as np
import paho.mqtt.client as paho

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from gcs.config import GCSSettings, MQTTSettings, WebhookSettings  # noqa: E402
from gcs.db.engine import make_engine, upgrade  # noqa: E402
from gcs.db.writer import Op, OpResult  # noqa: E402
from gcs.publish.mqtt import MQTTPublisher  # noqa: E402
from gcs.publish.webhooks import WebhookDispatcher  # noqa: E402
from gcs.station import GroundStation  # noqa: E402


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _broker(tmp: Path) -> tuple[subprocess.Popen, int]:
    if not Path("/usr/sbin/mosquitto").exists():
        raise SystemExit("bench_publish: /usr/sbin/mosquitto is missing (make system-deps installs it)")
    port = _free_port()
    conf = tmp / "mosquitto.conf"
    conf.write_text(f"listener {port} 127.0.0.1\nallow_anonymous true\npersistence false\n")
    proc = subprocess.Popen(["/usr/sbin/mosquitto", "-c", str(conf)], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline:
        try:
            socket.create_connection(("127.0.0.1", port), timeout=0.2).close()
            return proc, port
        except OSError:
            time.sleep(0.02)
    raise RuntimeError("mosquitto did not start")


def _subscriber(port: int, arrivals: dict[int, float]) -> paho.Client:
    import json

    ready = threading.Event()
    c = paho.Client(paho.CallbackAPIVersion.VERSION2, client_id="bench-sub")
    c.on_connect = lambda cl, *a: cl.subscribe("pipewatch/alerts", qos=1)
    c.on_subscribe = lambda *a: ready.set()
    def on_message(_c: Any, _u: Any, m: Any) -> None:
        arrivals.setdefault(json.loads(m.payload)["id"], time.time())

    c.on_message = on_message
    c.connect("127.0.0.1", port)
    c.loop_start()
    ready.wait(10)
    return c


def _receiver(arrivals: dict[int, float]) -> ThreadingHTTPServer:
    import json

    class Handler(BaseHTTPRequestHandler):
        def do_POST(self) -> None:  # noqa: N802
            body = self.rfile.read(int(self.headers.get("Content-Length", "0")))
            arrivals.setdefault(json.loads(body)["id"], time.time())
            self.send_response(204)
            self.end_headers()

        def log_message(self, *a: Any) -> None:
            pass

    srv = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    return srv


def _alert(i: int) -> dict[str, Any]:
    now = time.time()
    return {"key": f"bench:{i}", "vehicle_id": "uav1", "flight_key": "bench", "class_name": "truck",
            "class_votes": {"truck": 1.0}, "score_max": 0.9, "score_mean": 0.8, "observations": 2, "first_seen": now,
            "last_seen": now, "t_first": 0.0, "t_last": 0.1, "active": True, "in_row": True, "updated_at": now,
            "_first": True}


def _stats(name: str, commits: dict[int, float], arrivals: dict[int, float]) -> float:
    lat = np.array([arrivals[a] - commits[a] for a in commits if a in arrivals]) * 1000
    missing = len(commits) - len(lat)
    p50, p95 = (np.percentile(lat, [50, 95]) if len(lat) else (float("nan"),) * 2)
    print(f"  {name:8s} n={len(lat):4d} missing={missing}  p50 {p50:6.2f} ms  p95 {p95:6.2f} ms  "
          f"max {lat.max() if len(lat) else float('nan'):6.2f} ms")
    return float(p95)


def run(n: int, rate: float, webhooks: bool = True) -> int:
    tmp = Path(tempfile.mkdtemp(prefix="bench-publish-"))
    proc, port = _broker(tmp)
    mqtt_in: dict[int, float] = {}
    hook_in: dict[int, float] = {}
    sub, srv = _subscriber(port, mqtt_in), _receiver(hook_in)
    settings = GCSSettings(data_dir=tmp / "var", dashboard=False)
    engine = make_engine(settings.db_url, settings.db.busy_timeout_ms, settings.db.sqlite_synchronous)
    upgrade(engine)
    station = GroundStation(settings, engine)
    pub = MQTTPublisher(MQTTSettings(host="127.0.0.1", port=port), station.bus)
    hooks = WebhookDispatcher(engine, station.bus, WebhookSettings(allow_private_targets=True, cooldown_s=0))
    if webhooks:
        hooks.store.add_receiver({"name": "bench", "url": f"http://127.0.0.1:{srv.server_address[1]}/",
                                  "events": ["new"], "enabled": True}, by="bench")
    station.writer.start()
    pub.start()
    hooks.start()
    while not pub.connected.wait(0.1):
        pass
    commits: dict[int, float] = {}

    def done(res: OpResult) -> None:
        if res.id is not None and res.stored == "db":
            commits[res.id] = res.committed_at
            station.publication.alert("alert.new", res.id)

    pace = threading.Event()
    for i in range(n):
        station.writer.submit(Op("alert", _alert(i), on_done=done))
        pace.wait(1.0 / rate)  # the arrival rate of alerts (the workload), not a synchronisation
    deadline = time.monotonic() + 30
    while (len(mqtt_in) < n or (webhooks and len(hook_in) < n)) and time.monotonic() < deadline:
        time.sleep(0.05)
    what = "webhook: 1 receiver" if webhooks else "no webhooks"
    print(f"publish latency from the alert's commit, {n} alerts at {rate:g}/s (MQTT QoS 1, {what}):")
    p95 = _stats("MQTT", commits, mqtt_in)
    if webhooks:
        _stats("webhook", commits, hook_in)
    try:
        from bench_perception import machine_reference

        print(f"  machine reference workload {machine_reference():.2f} ms")
    except Exception as exc:  # noqa: BLE001 - the reference is informative only
        print(f"  machine reference workload unavailable ({exc})")
    print(f"  MQTT p95 target <= 50 ms: {'met' if p95 <= 50 else 'MISSED'}")
    hooks.stop()
    pub.stop()
    station.writer.stop()
    sub.loop_stop()
    srv.shutdown()
    proc.terminate()
    proc.wait(10)
    return 0 if p95 <= 50 else 1


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--alerts", type=int, default=200)
    ap.add_argument("--rate", type=float, default=20.0, help="alerts per second")
    ap.add_argument("--no-webhooks", action="store_true", help="MQTT alone (no webhook receiver)")
    a = ap.parse_args()
    return run(a.alerts, a.rate, not a.no_webhooks)


if __name__ == "__main__":
    sys.exit(main())
