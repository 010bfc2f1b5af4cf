"""``python -m gcs users|tokens|keys``: accounts, tokens and vehicle keys from the shell."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest
from appkit import make_app
from fastapi.testclient import TestClient

from gcs.auth.cli import keys_main, tokens_main, users_main
from onboard.link.auth import load_key_file, load_keyring


@pytest.fixture(autouse=True)
def _fast_hashing(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("GCS_AUTH__ARGON2_MEMORY_KIB", "1024")
    monkeypatch.setenv("GCS_AUTH__ARGON2_TIME_COST", "1")


def test_users_tokens_keys(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    d = ["--data-dir", str(tmp_path / "var")]
    monkeypatch.setattr("sys.stdin", io.StringIO("alice-password-1\n"))
    assert users_main(["add", "alice", "--role", "operator", "--password-stdin", *d]) == 0
    monkeypatch.setattr("sys.stdin", io.StringIO("short\n"))
    assert users_main(["add", "bob", "--role", "viewer", "--password-stdin", *d]) == 1  # policy: too short
    assert "at least 10" in capsys.readouterr().err
    assert users_main(["list", "--json", *d]) == 0
    users = json.loads(capsys.readouterr().out)
    assert [(u["username"], u["role"]) for u in users] == [("alice", "operator")]
    assert tokens_main(["create", "--name", "export", "--user", "alice", "--scope", "alerts:read", *d]) == 0
    token = capsys.readouterr().out.strip()
    assert token.startswith("gcs_")
    assert tokens_main(["create", "--name", "x", "--user", "alice", "--scope", "admin", *d]) == 1  # above the role
    assert tokens_main(["list", "--json", *d]) == 0
    items = json.loads(capsys.readouterr().out)
    assert len(items) == 1 and items[0]["scopes"] == ["alerts:read"]
    assert keys_main(["issue", "uav3", "--out", str(tmp_path / "uav3.key"), *d]) == 0
    k1 = load_key_file(tmp_path / "uav3.key")
    assert keys_main(["rotate", "uav3", "--out", str(tmp_path / "uav3-new.key"), "--grace", "0", *d]) == 0
    k2 = load_key_file(tmp_path / "uav3-new.key")
    ring = load_keyring(tmp_path / "var" / "vehicle-keys")
    assert ring.get(k2.key_id) is not None and ring.get(k1.key_id) is None
    capsys.readouterr()

    app = make_app(tmp_path)  # the server on the same data directory honours all of it
    with TestClient(app) as c:
        h = {"Authorization": f"Bearer {token}"}
        assert c.get("/api/v1/alerts", headers=h).status_code == 200
        assert c.get("/api/v1/vehicles", headers=h).status_code == 403
        assert tokens_main(["revoke", items[0]["token_id"], *d]) == 0
        app.state.auth_store.clear_cache()
        assert c.get("/api/v1/alerts", headers=h).status_code == 401
        assert users_main(["remove", "alice", *d]) == 0
        assert users_main(["remove", "alice", *d]) == 1
        audit = app.state.auth_store.list_audit(limit=100)[0]
    actions = [(e["actor_kind"], e["action"]) for e in audit]
    assert ("cli", "user.add") in actions and ("cli", "token.revoke") in actions
    assert ("cli", "vehicle_key.rotate") in actions and ("cli", "user.remove") in actions
