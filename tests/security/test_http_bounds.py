"""Attacks on bounds (issue 15, rows 8, 9, 13, 14, 16, 18): huge bodies, anonymous floods of the
audit table, child tokens outliving their parent, spreadsheet formulas in exports, snapshot paths
out of the snapshot directory, absurd offsets and event ids. In-process, loopback only.
"""

from __future__ import annotations

import asyncio
import csv
import io
import os
import sys
import time
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient
from sqlalchemy import func, select, update
from sqlalchemy.orm import Session

from gcs.db.models import Alert, AuditEntry

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "hardening"))
from appkit import flown_app, login  # noqa: E402

MiB = 1024 * 1024


@pytest.fixture(scope="module")
def app(tmp_path_factory: pytest.TempPathFactory) -> Any:
    yield from flown_app(tmp_path_factory.mktemp("bounds"))


@pytest.fixture(scope="module")
def aid(app: Any) -> int:
    return int(login(app, "ada").get("/api/v1/alerts").json()["items"][0]["id"])


# ------------------------------------------------------------------ row 8
def _post_raw(app: Any, path: str, total: int, declare: bool, chunk: int = 64 * 1024) -> tuple[int, int]:
    """POST ``total`` bytes to ``path`` straight through ASGI, ``chunk`` bytes per receive();
    returns (status, bytes the app pulled)."""
    pulled = 0
    out: list[dict[str, Any]] = []

    async def receive() -> dict[str, Any]:
        nonlocal pulled
        if pulled >= total:
            await asyncio.sleep(3600)  # the client is done sending; wait like a real connection
        n = min(chunk, total - pulled)
        pulled += n
        return {"type": "http.request", "body": b"x" * n, "more_body": pulled < total}

    async def send(message: dict[str, Any]) -> None:
        out.append(message)

    headers = [(b"host", b"testserver"), (b"content-type", b"application/json")]
    if declare:
        headers.append((b"content-length", str(total).encode()))
    scope = {"type": "http", "asgi": {"version": "3.0"}, "http_version": "1.1", "method": "POST", "scheme": "http",
             "path": path, "raw_path": path.encode(), "root_path": "", "query_string": b"", "headers": headers,
             "client": ("127.0.0.1", 50000), "server": ("testserver", 80)}
    asyncio.run(asyncio.wait_for(app(scope, receive, send), 60))
    start = next(m for m in out if m["type"] == "http.response.start")
    return int(start["status"]), pulled


@pytest.mark.parametrize("path", ["/api/v1/auth/login", "/login", "/api/v1/alerts/1"])
def test_row8_a_40_mib_body_is_refused_before_it_is_read(app: Any, path: str) -> None:
    limit = getattr(app.state.settings, "max_body_bytes", 65536)
    status, pulled = _post_raw(app, path, 40 * MiB, declare=True)
    assert status == 413 and pulled == 0, (status, pulled)
    status, pulled = _post_raw(app, path, 40 * MiB, declare=False)  # chunked: no Content-Length to trust
    # the login routes read bodies: cut off at the limit; the gate refuses the anonymous PATCH unread
    want = 413 if "login" in path else 401
    assert status == want and pulled <= limit + 64 * 1024, (status, pulled)
    assert app.state.metrics.get("gcs_http_body_too_large_total").total() >= 1


def test_row8_bodies_under_the_limit_still_work(app: Any, aid: int) -> None:
    c = login(app, "otto")
    r = c.patch(f"/api/v1/alerts/{aid}", json={"note": "n" * 2000})
    assert r.status_code == 200
    limit = getattr(app.state.settings, "max_body_bytes", 65536)
    r = c.patch(f"/api/v1/alerts/{aid}", content=b"{" + b" " * (limit + 1) + b"}",
                headers={"content-type": "application/json"})
    assert r.status_code == 413 and r.headers["content-type"].startswith("application/problem+json")


# ------------------------------------------------------------------ row 9
def _audit_rows(app: Any) -> int:
    with Session(app.state.engine) as s:
        return int(s.execute(select(func.count()).select_from(AuditEntry)).scalar_one())


def test_row9_anonymous_refusals_are_counted_not_audited(app: Any) -> None:
    before = _audit_rows(app)
    metric = app.state.metrics.get("gcs_http_anonymous_refused_total")
    counted = metric.total() if metric is not None else 0.0
    c = TestClient(app)
    q = "x=" + "A" * 8000
    for i in range(200):
        r = c.post(f"/api/v1/vehicles/uav{i}/commands?{q}", json={"command": "rtl"})
        assert r.status_code == 401
    assert _audit_rows(app) == before, "anonymous refusals were written to the audit table"
    metric = app.state.metrics.get("gcs_http_anonymous_refused_total")
    assert metric is not None and metric.total() - counted == 200
    assert 'gcs_http_anonymous_refused_total{method="POST",status="401"}' in app.state.metrics.render()
    # an authenticated caller's refused attempt is still audited
    vera = login(app, "vera")
    n = _audit_rows(app)
    assert vera.patch("/api/v1/alerts/1", json={"note": "x"}).status_code == 403
    assert _audit_rows(app) == n + 1


def test_row9_audit_rows_are_purged_by_retention(app: Any) -> None:
    now = time.time()
    store = app.state.auth_store
    store.audit("old-actor", "http.POST", kind="session", target="/x", status=200)
    with Session(app.state.engine) as s, s.begin():
        s.execute(update(AuditEntry).where(AuditEntry.actor == "old-actor").values(at=now - 500 * 86400))
    store.audit("recent-actor", "http.POST", kind="session", target="/x", status=200)
    job = app.state.retention
    days = getattr(job.settings, "audit_days", None)
    assert days is not None and days < 500, "the audit table is never purged"
    rep = job.run_once()
    assert rep.audit_deleted >= 1
    with Session(app.state.engine) as s:
        actors = set(s.execute(select(AuditEntry.actor)).scalars())
    assert "old-actor" not in actors and "recent-actor" in actors


# ----------------------------------------------------------------- row 13
def test_row13_a_child_token_never_outlives_nor_outranks_its_parent(app: Any) -> None:
    otto = login(app, "otto")
    r = otto.post("/api/v1/auth/tokens", json={"name": "15 min", "expires_days": 15 / 1440,
                                               "scopes": ["alerts:read", "tokens:manage"]})
    assert r.status_code == 201
    parent, parent_id, parent_exp = r.json()["token"], r.json()["token_id"], r.json()["expires_at"]
    as_parent = TestClient(app, headers={"Authorization": f"Bearer {parent}"})
    r = as_parent.post("/api/v1/auth/tokens", json={"name": "child", "expires_days": 365})
    assert r.status_code == 201, r.text
    child, child_info = r.json()["token"], r.json()
    assert child_info["expires_at"] <= parent_exp + 1e-6, (child_info["expires_at"] - parent_exp) / 86400
    assert set(child_info["scopes"]) <= {"alerts:read", "tokens:manage"}
    r = as_parent.post("/api/v1/auth/tokens", json={"name": "wider", "scopes": ["alerts:read", "alerts:write"]})
    assert r.status_code == 403
    as_child = TestClient(app, headers={"Authorization": f"Bearer {child}"})
    r = as_child.post("/api/v1/auth/tokens", json={"name": "grandchild", "scopes": ["alerts:read"]})
    assert r.status_code == 201
    grandchild = r.json()["token"]
    assert as_child.get("/api/v1/alerts").status_code == 200
    assert otto.delete(f"/api/v1/auth/tokens/{parent_id}").status_code == 200
    app.state.auth_store.clear_cache()
    for t in (parent, child, grandchild):
        assert TestClient(app).get("/api/v1/alerts", headers={"Authorization": f"Bearer {t}"}).status_code == 401
    listed = {x["token_id"]: x for x in otto.get("/api/v1/auth/tokens").json()["items"]}
    assert listed[child_info["token_id"]]["revoked_at"] is not None  # revoked, not only refused


def test_row13_a_child_dies_with_its_parent_even_when_the_parent_expires(app: Any) -> None:
    store = app.state.auth_store
    parent, pinfo = store.create_token("p", owner="otto", expires_days=1, by="test")
    child, cinfo = store.create_token("c", owner="otto", by="test", parent=pinfo["token_id"])
    assert store.token_principal(child) is not None
    from gcs.auth.models import ApiToken

    with Session(app.state.engine) as s, s.begin():
        s.execute(update(ApiToken).where(ApiToken.token_id == pinfo["token_id"]).values(expires_at=time.time() - 1))
    store.clear_cache()
    assert store.token_principal(child) is None


# ----------------------------------------------------------------- row 14
def test_row14_csv_cells_that_start_a_formula_are_neutralised(app: Any, aid: int) -> None:
    otto = login(app, "otto")
    note = '=HYPERLINK("http://evil.example/?leak="&A1,"click")'
    assert otto.patch(f"/api/v1/alerts/{aid}", json={"note": note}).status_code == 200
    rows = list(csv.DictReader(io.StringIO(otto.get("/api/v1/alerts/export", params={"format": "csv"}).text)))
    row = next(r for r in rows if int(r["id"]) == aid)
    assert row["status_note"] == "'" + note, row["status_note"]
    from gcs.db.queries import csv_cell

    for bad in ("=1+1", "+1", "-1+2", "@SUM(A1)", "\tx", "\rx"):
        assert csv_cell(bad) == "'" + bad
    assert csv_cell(-3.25) == -3.25 and csv_cell("plain note") == "plain note" and csv_cell(None) == ""


# ----------------------------------------------------------------- row 16
def test_row16_snapshots_are_served_only_from_the_snapshot_directory(app: Any, aid: int) -> None:
    data_dir = Path(app.state.settings.data_dir)
    ada = login(app, "ada")
    with Session(app.state.engine) as s:
        good = s.get(Alert, aid).snapshot_path
    assert good and ada.get(f"/api/v1/alerts/{aid}/snapshot.jpg").status_code == 200
    secret = (data_dir / "api-token").read_bytes()
    link = data_dir / "snapshots" / "escape.jpg"
    link.unlink(missing_ok=True)
    os.symlink(data_dir / "api-token", link)
    try:
        for rel in ("api-token", "snapshots/../api-token", str(data_dir / "api-token"), "snapshots/escape.jpg",
                    "snapshots", "gcs.db"):
            with Session(app.state.engine) as s, s.begin():
                s.execute(update(Alert).where(Alert.id == aid).values(snapshot_path=rel))
            r = ada.get(f"/api/v1/alerts/{aid}/snapshot.jpg")
            assert r.status_code == 404 and secret not in r.content, (rel, r.status_code)
    finally:
        link.unlink(missing_ok=True)
        with Session(app.state.engine) as s, s.begin():
            s.execute(update(Alert).where(Alert.id == aid).values(snapshot_path=good))


# ----------------------------------------------------------------- row 18
@pytest.mark.parametrize("offset", ["1e20", "100000000000000000000", "9223372036854775808", "-1"])
def test_row18_absurd_offsets_are_4xx(app: Any, offset: str) -> None:
    c = TestClient(app, raise_server_exceptions=False)
    c.post("/api/v1/auth/login", json={"username": "vera", "password": "viewer-pass-0001"})
    for path in ("/api/v1/flights", "/api/v1/alerts", "/api/v1/admin/audit"):
        r = c.get(path, params={"offset": offset})
        assert 400 <= r.status_code < 500, (path, offset, r.status_code)


def _events_status(app: Any, cookie: str, last_event_id: bytes) -> int:
    """Status of ``GET /api/v1/events`` with that ``Last-Event-ID``, straight through ASGI; the
    client hangs up right after the request, so an accepted stream ends within a second."""
    out: list[dict[str, Any]] = []
    calls = 0

    async def receive() -> dict[str, Any]:
        nonlocal calls
        calls += 1
        return {"type": "http.request", "body": b"", "more_body": False} if calls == 1 else {"type": "http.disconnect"}

    async def send(message: dict[str, Any]) -> None:
        out.append(message)

    headers = [(b"host", b"testserver"), (b"cookie", f"gcs_session={cookie}".encode()),
               (b"last-event-id", last_event_id)]
    scope = {"type": "http", "asgi": {"version": "3.0"}, "http_version": "1.1", "method": "GET", "scheme": "http",
             "path": "/api/v1/events", "raw_path": b"/api/v1/events", "root_path": "", "query_string": b"",
             "headers": headers, "client": ("127.0.0.1", 50000), "server": ("testserver", 80)}
    asyncio.run(app(scope, receive, send))
    return int(next(m for m in out if m["type"] == "http.response.start")["status"])


@pytest.mark.parametrize("value", [b"\xb2", b"9" * 5000, b"0x10", b"-1", b"99999999999999999999", b"1.5"])
def test_row18_bad_last_event_ids_are_400(app: Any, value: bytes) -> None:
    cookie = login(app, "vera").cookies.get("gcs_session")
    assert _events_status(app, cookie, value) == 400, value[:20]


def test_row18_a_good_last_event_id_replays_what_was_missed(app: Any) -> None:
    from gcs.app import last_event_id

    assert last_event_id("42") == 42 and last_event_id(None) is None and last_event_id(" ") is None
    assert last_event_id(str(2**63 - 1)) == 2**63 - 1
    cookie = login(app, "vera").cookies.get("gcs_session")
    assert _events_status(app, cookie, b"42") == 200
