"""Vehicle keys on a running ground station (issue 15, rows 3 and 17), real UDP on 127.0.0.1.

Row 3: the server starts with no key at all (the Dockerfile's flow), an admin issues one with
``python -m gcs keys issue`` (another process writing the key store): the running receiver
must accept the vehicle without a restart, and stop accepting it once the key is retired.
Row 17: vehicle ids that could form a path (``../escape``, ``a/b``) are refused everywhere --
key store, admin API, CLI, wire -- with a clear 4xx / one-line error, and nothing is written
outside ``vehicle-keys/``.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient

from gcs.app import create_app
from gcs.auth import AuthSettings
from gcs.auth.vehicle_keys import VehicleKeyStore
from gcs.config import GCSSettings
from onboard.link import LinkConfig, LinkSender, StreamSettings, load_key_file
from onboard.link.protocol import ProtocolError, check_vehicle_id, parse_header
from onboard.link.synthetic import SyntheticFlight, synthetic_camera
from onboard.sources.base import Frame

ROOT = Path(__file__).resolve().parents[2]
FAST_AUTH = AuthSettings(argon2_time_cost=1, argon2_memory_kib=1024, argon2_parallelism=1, bootstrap_admin=False)
BAD_IDS = ("../escape", "a/b", "..", "uav 1", "-x", "x" * 33, "é")


def wait_until(pred: Callable[[], Any], timeout: float, what: str) -> Any:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        v = pred()
        if v:
            return v
        time.sleep(0.05)
    raise AssertionError(f"timed out waiting for {what}")


def gcs_cli(data_dir: Path, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "gcs", "keys", *args, "--data-dir", str(data_dir)], cwd=ROOT,
                          capture_output=True, text=True, timeout=120, env={**os.environ, "PYTHONUNBUFFERED": "1"})


def all_files(root: Path) -> set[Path]:
    return {p for p in root.rglob("*") if p.is_file()}


def test_row3_key_issued_with_the_cli_is_accepted_by_the_running_server_without_restart(tmp_path) -> None:
    data = tmp_path / "var"
    settings = GCSSettings(data_dir=data, dashboard=False, auth=FAST_AUTH, udp="127.0.0.1:0")
    app = create_app(settings)  # the real UDP receiver (default_receiver), no key anywhere
    frames = list(SyntheticFlight(camera=synthetic_camera(160, 120), frames=4, seed=2))
    with TestClient(app):
        rx = app.state.station.receiver
        assert rx is not None and not len(app.state.keyring)
        r = gcs_cli(data, "issue", "uav1", "--out", str(tmp_path / "uav1.key"))
        assert r.returncode == 0, r.stderr
        key = load_key_file(tmp_path / "uav1.key")
        link = LinkSender(LinkConfig(gcs=rx.address, settings=StreamSettings(max_kbps=50_000, fps=10)), key=key)
        link.start()
        try:
            def accepted() -> bool:
                link.submit(Frame(0, 0.0, frames[0].depth, frames[0].rgb))
                return rx.stats()["vehicles"].get("uav1", {}).get("datagrams_received", 0) > 0

            wait_until(accepted, 15.0, "the running receiver to accept the CLI-issued key")
            r = gcs_cli(data, "retire", str(key.key_id))
            assert r.returncode == 0, r.stderr

            def refused() -> bool:
                before = rx.stats()["global"]["unknown_key"]
                link.submit(Frame(1, 0.1, frames[1].depth, frames[1].rgb))
                link.flush(2.0)
                return rx.stats()["global"]["unknown_key"] > before

            wait_until(refused, 15.0, "the retired key to be refused")
        finally:
            link.close()
    assert app.state.keyring is getattr(rx.receiver, "keyring", None)  # one keyring for the whole server


def test_row17_unsafe_vehicle_ids_are_refused_everywhere(tmp_path) -> None:
    data = tmp_path / "var"
    # key store
    store = VehicleKeyStore(data / "vehicle-keys")
    for bad in BAD_IDS:
        with pytest.raises(ValueError, match="vehicle id"):
            store.issue(bad)
        with pytest.raises(ValueError):
            check_vehicle_id(bad)
    assert all_files(tmp_path) == set()
    # admin API
    app = create_app(GCSSettings(data_dir=data, dashboard=False, auth=FAST_AUTH), receiver_factory=None)
    token = (data / "api-token").read_text().split()[0]
    with TestClient(app, raise_server_exceptions=False) as c:
        before = all_files(tmp_path)
        for bad in ("../escape", "a/b"):
            r = c.post("/api/v1/admin/vehicle-keys", json={"vehicle_id": bad},
                       headers={"Authorization": f"Bearer {token}"})
            assert r.status_code == 422, (bad, r.status_code, r.text)
            assert "vehicle id" in r.text
        r = c.post("/api/v1/admin/vehicle-keys", json={"vehicle_id": "uav-2.b_3"},
                   headers={"Authorization": f"Bearer {token}"})
        assert r.status_code == 201, r.text
        new = all_files(tmp_path) - before
        assert [p.parent for p in new if p.suffix == ".key"] == [data / "vehicle-keys"]
        assert not (tmp_path / "escape").exists() and not list(tmp_path.glob("escape*"))
    # CLI: one line on stderr, exit 1, nothing written
    before = all_files(tmp_path)
    for bad in ("../escape", "a/b"):
        r = gcs_cli(data, "issue", bad, "--out", str(tmp_path / "out.key"))
        errors = [ln for ln in r.stderr.splitlines() if ln.startswith("gcs keys:")]  # (alembic logs INFO lines)
        assert r.returncode == 1 and len(errors) == 1 and "vehicle id" in errors[0], r.stderr
    assert all_files(tmp_path) - before <= {p for p in all_files(tmp_path) if p.name.startswith("gcs.db")}
    # wire: a datagram naming such a vehicle does not parse
    from onboard.link.protocol import HEADER, MAGIC, VERSION

    for bad in (b"../x", b"a/b"):
        d = HEADER.pack(MAGIC, VERSION, 1, 0, len(bad), 0, 1, 2, 3) + bad + b"\x00" * 8
        with pytest.raises(ProtocolError):
            parse_header(d)
