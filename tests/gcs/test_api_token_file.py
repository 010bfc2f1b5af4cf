"""Issue 20 item 7: ``DATA_DIR/api-token`` holds the admin token alone, so that
``curl -H "Authorization: Bearer $(cat var/api-token)"`` works; a file of the former
``TOKEN admin admin`` form is rewritten to the token alone on start."""

from __future__ import annotations

import os
import stat
import subprocess
from pathlib import Path

import httpx
import pytest
from gcs_testutil import ThreadServer, free_port

from gcs.app import create_app
from gcs.config import GCSSettings


def _cat(path: Path) -> str:
    """What ``$(cat PATH)`` gives in a shell."""
    return subprocess.run(["bash", "-c", 'printf %s "$(cat "$1")"', "_", str(path)], capture_output=True,
                          text=True, check=True).stdout


def _status(srv: ThreadServer, token: str) -> int:
    return httpx.get(srv.url + "/api/v1/alerts", headers={"Authorization": f"Bearer {token}"}).status_code


def test_cat_api_token_is_a_bearer_token(tmp_path: Path) -> None:
    settings = GCSSettings(data_dir=tmp_path / "var", dashboard=False, http=f"127.0.0.1:{free_port()}")
    app = create_app(settings, receiver_factory=None)
    path = tmp_path / "var" / "api-token"
    assert stat.S_IMODE(path.stat().st_mode) == 0o600
    token = _cat(path)
    assert len(token.split()) == 1 and len(token) >= 32
    with ThreadServer(app, settings.http_address[1]) as srv:
        assert _status(srv, token) == 200
        assert _status(srv, token + "x") == 401
        me = httpx.get(srv.url + "/api/v1/auth/me", headers={"Authorization": f"Bearer {token}"}).json()
        assert me["role"] == "admin"


def test_the_former_format_is_rewritten(tmp_path: Path) -> None:
    data = tmp_path / "var"
    data.mkdir()
    path = data / "api-token"
    old = "A" * 43
    fd = os.open(path, os.O_WRONLY | os.O_CREAT, 0o600)
    with os.fdopen(fd, "w") as f:
        f.write(f"{old} admin admin\n")
    settings = GCSSettings(data_dir=data, dashboard=False, http=f"127.0.0.1:{free_port()}")
    app = create_app(settings, receiver_factory=None)
    assert path.read_text() == old + "\n" and stat.S_IMODE(path.stat().st_mode) == 0o600
    with ThreadServer(app, settings.http_address[1]) as srv:
        assert _status(srv, _cat(path)) == 200


@pytest.mark.parametrize("content", ["short\n", "a" * 40 + " viewer\n", "\n"])
def test_a_bad_token_file_is_one_clear_error(tmp_path: Path, content: str) -> None:
    data = tmp_path / "var"
    data.mkdir()
    (data / "api-token").write_text(content)
    settings = GCSSettings(data_dir=data, dashboard=False, http=f"127.0.0.1:{free_port()}")
    with pytest.raises(ValueError, match="api-token: expected one API token"):
        create_app(settings, receiver_factory=None)
