"""MQTT over TLS with a user name and a password file, against a real Mosquitto that requires both;
a wrong password or an unknown CA is refused, and said so (issue 17: TLS and username/password)."""

from __future__ import annotations

import subprocess
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
from pubkit import MOSQUITTO, Broker, wait_for

from gcs.config import MQTTSettings
from gcs.events import EventBus
from gcs.metrics import Registry
from gcs.publish.mqtt import MQTTPublisher

PASSWORD = "broker-pass-0001"


def _openssl(*args: str, cwd: Path) -> None:
    subprocess.run(["openssl", *args], cwd=cwd, check=True, capture_output=True)


def make_ca(d: Path, name: str) -> tuple[Path, Path]:
    """A self-signed CA and a server certificate for 127.0.0.1 signed by it: (ca.crt, server.crt)."""
    _openssl("req", "-x509", "-newkey", "rsa:2048", "-nodes", "-days", "2", "-subj", f"/CN={name} CA",
             "-keyout", f"{name}-ca.key", "-out", f"{name}-ca.crt", cwd=d)
    _openssl("req", "-newkey", "rsa:2048", "-nodes", "-subj", "/CN=127.0.0.1", "-keyout", f"{name}-server.key",
             "-out", f"{name}-server.csr", cwd=d)
    (d / "san.ext").write_text("subjectAltName=IP:127.0.0.1,DNS:localhost\n")
    _openssl("x509", "-req", "-in", f"{name}-server.csr", "-CA", f"{name}-ca.crt", "-CAkey", f"{name}-ca.key",
             "-CAcreateserial", "-days", "2", "-extfile", "san.ext", "-out", f"{name}-server.crt", cwd=d)
    return d / f"{name}-ca.crt", d / f"{name}-server.crt"


@pytest.fixture
def tls_broker(tmp_path: Path, system_dep: Callable[[Path, str], None]) -> Iterator[tuple[Broker, Path]]:
    system_dep(MOSQUITTO, "make system-deps installs the Debian package mosquitto")
    d = tmp_path / "tls"
    d.mkdir()
    ca, crt = make_ca(d, "good")
    subprocess.run(["mosquitto_passwd", "-b", "-c", str(d / "passwd"), "gcs", PASSWORD], check=True,
                   capture_output=True)
    b = Broker(d, listener_conf=f"cafile {ca}\ncertfile {crt}\nkeyfile {d / 'good-server.key'}\n"
                                f"allow_anonymous false\npassword_file {d / 'passwd'}\n")
    b.start()
    yield b, ca
    b.stop()


def _publisher(b: Broker, **kw: object) -> tuple[MQTTPublisher, EventBus, Registry]:
    bus, reg = EventBus(), Registry()
    s = MQTTSettings.model_validate({"host": "127.0.0.1", "port": b.port, "tls": True, "username": "gcs",
                                     "reconnect_max_s": 1, **kw})
    return MQTTPublisher(s, bus, reg), bus, reg


def test_tls_and_password_file(tls_broker: tuple[Broker, Path], tmp_path: Path) -> None:
    b, ca = tls_broker
    pw = tmp_path / "mqtt-password"
    pw.write_text(PASSWORD + "\n")
    pub, bus, reg = _publisher(b, ca_file=str(ca), password_file=str(pw))
    pub.start()
    try:
        wait_for(pub.connected.is_set, 20, "a TLS connection with the password")
        bus.publish("alert.new", {"id": 1, "active": True})
        wait_for(lambda: 'gcs_mqtt_published_total{kind="alerts"} 1' in reg.render(), 10, "the broker's PUBACK")
    finally:
        pub.stop()


@pytest.mark.parametrize("case", ["wrong password", "unknown CA"])
def test_wrong_password_or_unknown_ca_is_refused(tls_broker: tuple[Broker, Path], tmp_path: Path, case: str) -> None:
    b, ca = tls_broker
    if case == "unknown CA":
        ca, _ = make_ca(tmp_path, "other")
    pub, bus, _ = _publisher(b, ca_file=str(ca), password=PASSWORD if case == "unknown CA" else "wrong-password")
    pub.start()
    try:
        wait_for(lambda: pub.last_error is not None, 20, "the refusal")
        assert not pub.connected.is_set()
        assert ("refused" in pub.last_error) == (case == "wrong password"), pub.last_error
    finally:
        pub.stop(timeout=1)
