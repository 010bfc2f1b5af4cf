"""Files and deployment (issue 15, row 20): the data directory is the server's alone whatever the
umask, and the database password can come from a secret file instead of the environment. The
compose file itself (TLS proxy, unpublished HTTP port, compose secrets) is checked by
tests/hardening/test_deploy.py.
"""

from __future__ import annotations

import os
import socket
import stat
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from gcs.config import GCSSettings
from gcs.demo import ProcessGroup, wait_for_http

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "hardening"))
from appkit import fly, make_app  # noqa: E402


@pytest.fixture
def umask_022() -> Iterator[None]:
    old = os.umask(0o022)
    try:
        yield
    finally:
        os.umask(old)


def _loose(root: Path) -> list[str]:
    """Everything under ``root`` (itself included) that group or others may read, write or enter."""
    out = []
    for p in [root, *root.rglob("*")]:
        if p.is_symlink():
            continue
        mode = stat.S_IMODE(p.stat().st_mode)
        if mode & 0o077:
            out.append(f"{p.relative_to(root.parent)} {mode:o}")
    return out


def test_row20_database_and_data_dir_are_private_in_process(tmp_path: Path, umask_022: None) -> None:
    app = make_app(tmp_path)
    data = Path(app.state.settings.data_dir)
    with TestClient(app):
        fly(app, n=40)
    assert stat.S_IMODE((data / "gcs.db").stat().st_mode) == 0o600  # e53d273: 644
    assert stat.S_IMODE(data.stat().st_mode) == 0o700
    assert stat.S_IMODE((data / "snapshots").stat().st_mode) == 0o700
    assert stat.S_IMODE((data / "api-token").stat().st_mode) == 0o600
    for extra in ("gcs.db-wal", "gcs.db-shm"):
        if (data / extra).exists():
            assert stat.S_IMODE((data / extra).stat().st_mode) == 0o600, extra


def test_row20_gcs_serve_writes_nothing_others_can_read(tmp_path: Path, umask_022: None) -> None:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        http = f"127.0.0.1:{s.getsockname()[1]}"
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        udp = f"127.0.0.1:{s.getsockname()[1]}"
    data = tmp_path / "var"
    group = ProcessGroup(grace_s=8.0)
    child = group.start("gcs", [sys.executable, "-m", "gcs", "serve", "--http", http, "--udp", udp,
                                "--data-dir", str(data), "--no-dashboard"], tmp_path / "logs")
    try:
        assert wait_for_http(f"http://{http}/healthz", 60.0, ok=(200, 503), alive=child), \
            child.log_path.read_text()[-2000:] if child.log_path else ""
    finally:
        group.stop()
    assert (data / "gcs.db").is_file() and (data / "initial-admin-password").is_file()
    assert _loose(data) == []


def test_row20_database_password_from_a_secret_file(tmp_path: Path) -> None:
    secret = tmp_path / "postgres_password"
    secret.write_text("s3cret/with:odd@chars\n")
    s = GCSSettings(data_dir=tmp_path, database_url="postgresql+psycopg://gcs@postgres:5432/gcs",
                    database_password_file=secret)
    from sqlalchemy.engine import make_url

    url = make_url(s.db_url)
    assert url.password == "s3cret/with:odd@chars" and url.username == "gcs" and url.host == "postgres"
    assert "s3cret" not in s.database_url  # the configured value (and the environment) hold no password
    missing = GCSSettings(data_dir=tmp_path, database_url="postgresql+psycopg://gcs@h/gcs",
                          database_password_file=tmp_path / "nope")
    with pytest.raises(ValueError, match="cannot read the database password"):
        _ = missing.db_url
