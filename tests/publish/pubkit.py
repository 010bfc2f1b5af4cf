"""Helpers of the publishing tests: a real Mosquitto broker, an MQTT recorder, an HTTP receiver (fixtures: conftest.py)."""

from __future__ import annotations

import getpass
import json
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import paho.mqtt.client as paho

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "hardening"))  # appkit

MOSQUITTO = Path("/usr/sbin/mosquitto")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def wait_for(cond: Callable[[], object], timeout: float, what: str) -> None:
    """Poll ``cond`` until true; fail naming ``what`` after ``timeout`` s (a deadline, not a sleep)."""
    deadline = time.monotonic() + timeout
    while not cond():
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out after {timeout:.0f} s waiting for {what}")
        time.sleep(0.01)


@dataclass
class Broker:
    """Mosquitto on 127.0.0.1:``port`` with persistence under ``dir`` (subscriber sessions and
    their queued messages survive :meth:`restart`)."""

    dir: Path
    port: int = 0
    proc: subprocess.Popen | None = None
    listener_conf: str = "allow_anonymous true\n"  # what follows the listener line (TLS, passwords)

    def start(self) -> None:
        if not self.port:
            self.port = free_port()
        conf = self.dir / "mosquitto.conf"
        # user: mosquitto started as root drops to user "mosquitto", which cannot write the
        # persistence file here -- and without it the recorder's session is lost at a restart
        conf.write_text(f"user {getpass.getuser()}\nlistener {self.port} 127.0.0.1\n{self.listener_conf}"
                        f"persistence true\n"
                        f"persistence_location {self.dir}/\nautosave_interval 0\nmax_queued_messages 100000\n"
                        "log_type error\nlog_type warning\nlog_type notice\nlog_type information\nconnection_messages true\nlog_timestamp_format %H:%M:%S\n")
        log = open(self.dir / "mosquitto.log", "ab")  # noqa: SIM115 - owned by the process
        self.proc = subprocess.Popen([str(MOSQUITTO), "-c", str(conf)], stdout=log, stderr=log)
        deadline = time.monotonic() + 10
        while True:
            try:
                socket.create_connection(("127.0.0.1", self.port), timeout=0.2).close()
                return
            except OSError as exc:
                if self.proc.poll() is not None or time.monotonic() > deadline:
                    raise RuntimeError(f"mosquitto did not start: {(self.dir / 'mosquitto.log').read_text()}") from exc
                time.sleep(0.02)

    def stop(self) -> None:
        if self.proc is not None:
            self.proc.terminate()
            self.proc.wait(10)
            self.proc = None

    def restart(self) -> None:
        self.stop()
        self.start()




@dataclass
class Recorder:
    """A persistent-session QoS 1 subscriber to ``topic`` that keeps every message it gets."""

    port: int
    topic: str
    messages: list[tuple[str, bytes, bool]] = field(default_factory=list)
    lock: threading.Lock = field(default_factory=threading.Lock)
    client: Any = None

    def start(self) -> None:
        c = paho.Client(paho.CallbackAPIVersion.VERSION2, client_id=f"rec-{self.port}", clean_session=False)
        c.reconnect_delay_set(1, 1)
        subscribed = threading.Event()
        c.on_connect = lambda cl, *a: cl.subscribe(self.topic, qos=1)
        c.on_subscribe = lambda *a: subscribed.set()
        c.on_message = self._on_message
        c.connect_async("127.0.0.1", self.port, keepalive=10)
        c.loop_start()
        self.client = c
        assert subscribed.wait(10), "recorder did not subscribe"

    def _on_message(self, _c: Any, _u: Any, msg: Any) -> None:
        with self.lock:
            self.messages.append((msg.topic, bytes(msg.payload), bool(msg.retain)))

    def json_on(self, topic: str) -> list[dict[str, Any]]:
        with self.lock:
            return [json.loads(p) for t, p, _ in self.messages if t == topic]

    def stop(self) -> None:
        if self.client is not None:
            self.client.disconnect()
            self.client.loop_stop()




@dataclass
class Receiver:
    """An HTTP receiver on 127.0.0.1: answers each POST with the next of ``codes`` (then 200)
    and keeps (headers, body) of every request."""

    codes: list[int] = field(default_factory=list)
    requests: list[tuple[dict[str, str], bytes]] = field(default_factory=list)
    server: Any = None

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.server.server_address[1]}/hook"

    def start(self) -> None:
        from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

        rec = self

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self) -> None:  # noqa: N802 - http.server's name
                body = self.rfile.read(int(self.headers.get("Content-Length", "0")))
                rec.requests.append(({k.lower(): v for k, v in self.headers.items()}, body))
                code = rec.codes.pop(0) if rec.codes else 200
                self.send_response(code)
                self.send_header("Content-Length", "2")
                self.end_headers()
                self.wfile.write(b"ok")

            def log_message(self, *a: Any) -> None:
                pass

        self.server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        threading.Thread(target=self.server.serve_forever, daemon=True).start()

    def stop(self) -> None:
        self.server.shutdown()
        self.server.server_close()


