"""Operator accounts, roles and tokens: who may do what, and everything that must be refused."""

from __future__ import annotations

import logging
import time
from pathlib import Path
from typing import Any

import pytest
from appkit import PASSWORDS, add_people, flown_app, login, make_app
from fastapi.testclient import TestClient
from sqlalchemy import select
from sqlalchemy.orm import Session

from gcs.auth.models import ApiToken
from gcs.auth.policy import ROLES

# (method, path, json body, least role that may)
MATRIX: list[tuple[str, str, dict[str, Any] | None, str]] = [
    ("GET", "/api/v1/alerts", None, "viewer"),
    ("GET", "/api/v1/alerts/{aid}", None, "viewer"),
    ("GET", "/api/v1/alerts/{aid}/history", None, "viewer"),
    ("GET", "/api/v1/alerts/export?format=csv", None, "viewer"),
    ("GET", "/api/v1/vehicles", None, "viewer"),
    ("GET", "/api/v1/flights", None, "viewer"),
    ("GET", "/metrics", None, "viewer"),
    ("GET", "/api/v1/openapi.json", None, "viewer"),
    ("GET", "/api/v1/auth/me", None, "viewer"),
    ("PATCH", "/api/v1/alerts/{aid}", {"note": "seen"}, "operator"),
    ("POST", "/api/v1/vehicles/uav1/commands", {"command": "loiter"}, "operator"),
    ("GET", "/api/v1/admin/users", None, "admin"),
    ("POST", "/api/v1/admin/users", {"username": "newbie", "role": "viewer", "password": "newbie-password"}, "admin"),
    ("GET", "/api/v1/admin/audit", None, "admin"),
    ("GET", "/api/v1/admin/vehicle-keys", None, "admin"),
    ("POST", "/api/v1/admin/vehicle-keys", {"vehicle_id": "uav9"}, "admin"),
    ("GET", "/api/v1/admin/retention", None, "admin"),
]


@pytest.fixture(scope="module")
def app(tmp_path_factory: pytest.TempPathFactory) -> Any:
    yield from flown_app(tmp_path_factory.mktemp("roles"))


@pytest.fixture(scope="module")
def aid(app: Any) -> int:
    c = login(app, "ada")
    items = c.get("/api/v1/alerts").json()["items"]
    assert len(items) == 1, items
    return int(items[0]["id"])


def _call(c: TestClient, method: str, path: str, body: dict[str, Any] | None, **kw: Any) -> Any:
    return c.request(method, path, json=body, **kw)


@pytest.mark.parametrize("who", ["vera", "otto", "ada"])
def test_each_role_may_exactly_what_its_role_allows(app: Any, aid: int, who: str) -> None:
    c = login(app, who)
    role = {"vera": "viewer", "otto": "operator", "ada": "admin"}[who]
    for method, path, body, least in MATRIX:
        r = _call(c, method, path.format(aid=aid), body)
        if ROLES.index(role) >= ROLES.index(least):
            assert r.status_code not in (401, 403), (who, method, path, r.status_code, r.text)
            assert r.status_code != 500, (who, method, path, r.text)  # 503 = no link receiver here
        else:
            assert r.status_code == 403, (who, method, path, r.status_code, r.text)
            assert r.headers["content-type"].startswith("application/problem+json")


def test_nothing_but_healthz_answers_anonymous_callers(app: Any, aid: int) -> None:
    c = TestClient(app)
    assert c.get("/healthz").status_code == 200
    for method, path, body, _ in MATRIX + [("GET", "/api/v1/events", None, "viewer"),
                                          ("GET", "/api/v1/docs", None, "viewer")]:
        r = _call(c, method, path.format(aid=aid), body)
        assert r.status_code == 401, (method, path, r.status_code)
        assert r.json()["status"] == 401
        assert "bearer" in r.headers.get("www-authenticate", "").lower()
    r = c.get("/", headers={"accept": "text/html"}, follow_redirects=False)
    assert r.status_code == 303 and r.headers["location"].startswith("/login")
    assert c.get("/login").status_code == 200  # the form itself, so that one can log in
    with pytest.raises(Exception), c.websocket_connect("/api/v1/ws") as ws:  # noqa: B017, PT011
        ws.receive_text()


def test_session_cookie_flags_and_logout(app: Any) -> None:
    c = TestClient(app, base_url="https://gcs.example")
    r = c.post("/api/v1/auth/login", json={"username": "vera", "password": PASSWORDS["vera"]})
    assert r.status_code == 200
    cookie = r.headers["set-cookie"].lower()
    assert "httponly" in cookie and "samesite=strict" in cookie and "path=/" in cookie and "secure" in cookie
    assert c.get("/api/v1/alerts").status_code == 200
    assert c.post("/api/v1/auth/logout").status_code == 200
    c.cookies.clear()
    c.cookies.set("gcs_session", cookie.split(";")[0].split("=", 1)[1], domain="gcs.example")
    assert c.get("/api/v1/alerts").status_code == 401  # the old cookie is dead


def test_wrong_password_and_rate_limit(app: Any) -> None:
    c = TestClient(app)
    for _ in range(5):
        r = c.post("/api/v1/auth/login", json={"username": "otto", "password": "wrong password!"})
        assert r.status_code == 401
    r = c.post("/api/v1/auth/login", json={"username": "otto", "password": PASSWORDS["otto"]})
    assert r.status_code == 429 and int(r.headers["retry-after"]) >= 1  # locked even with the right one
    r = c.post("/api/v1/auth/login", json={"username": "nobody", "password": "x"})
    assert r.status_code == 401  # unknown names look the same as wrong passwords
    app.state.login_limiter._fail.clear()
    assert c.post("/api/v1/auth/login", json={"username": "otto", "password": PASSWORDS["otto"]}).status_code == 200
    audit = login(app, "ada").get("/api/v1/admin/audit", params={"action": "auth.login", "limit": 50}).json()
    outcomes = [e["details"]["outcome"] for e in audit["items"] if e["actor"] == "otto"]
    # wrong passwords of a real account are audit rows; lockouts and unknown names only metrics
    # (an anonymous caller must not be able to fill the audit table: issue 15 row 9)
    assert outcomes.count("refused") >= 5 and "rate-limited" not in outcomes
    assert not any(e["actor"] == "nobody" for e in audit["items"])
    m = app.state.metrics.get("gcs_login_attempts_total")
    assert m.value(outcome="rate-limited") >= 1 and m.value(outcome="unknown-user") >= 1


def test_form_login_redirects_to_a_local_next_only(app: Any) -> None:
    c = TestClient(app)
    r = c.post("/login", content=f"username=vera&password={PASSWORDS['vera']}&next=//evil.example/x",
               headers={"content-type": "application/x-www-form-urlencoded"}, follow_redirects=False)
    assert r.status_code == 303 and r.headers["location"] == "/"
    r = c.post("/login", content="username=vera&password=nope-nope-nope&next=/",
               headers={"content-type": "application/x-www-form-urlencoded"})
    assert r.status_code == 401 and "wrong user name or password" in r.text


def test_cross_site_state_change_with_the_cookie_is_refused(app: Any, aid: int) -> None:
    c = login(app, "otto")
    r = c.patch(f"/api/v1/alerts/{aid}", json={"note": "x"}, headers={"origin": "https://evil.example"})
    assert r.status_code == 403
    r = c.patch(f"/api/v1/alerts/{aid}", json={"note": "from the dashboard"}, headers={"origin": "http://testserver"})
    assert r.status_code == 200


def test_scoped_tokens_revocation_and_expiry(app: Any, aid: int) -> None:
    otto = login(app, "otto")
    r = otto.post("/api/v1/auth/tokens", json={"name": "export script", "scopes": ["alerts:read", "alerts:export"]})
    assert r.status_code == 201
    tok, tid = r.json()["token"], r.json()["token_id"]
    h = {"Authorization": f"Bearer {tok}"}
    c = TestClient(app)
    assert c.get("/api/v1/alerts", headers=h).status_code == 200
    assert c.get("/api/v1/alerts/export?format=geojson", headers=h).status_code == 200
    # the owner may PATCH, this token may not: scopes restrict below the role
    assert c.patch(f"/api/v1/alerts/{aid}", json={"note": "x"}, headers=h).status_code == 403
    assert c.get("/api/v1/vehicles", headers=h).status_code == 403
    assert c.get("/metrics", headers=h).status_code == 403
    # a viewer cannot mint an operator token, nor an operator an admin scope
    vera = login(app, "vera")
    assert vera.post("/api/v1/auth/tokens", json={"name": "t", "role": "operator"}).status_code == 422
    assert otto.post("/api/v1/auth/tokens", json={"name": "t", "scopes": ["admin"]}).status_code == 422
    # nobody but the owner (or an admin) revokes it
    assert vera.delete(f"/api/v1/auth/tokens/{tid}").status_code == 403
    assert otto.delete(f"/api/v1/auth/tokens/{tid}").status_code == 200
    app.state.auth_store.clear_cache()
    assert c.get("/api/v1/alerts", headers=h).status_code == 401
    # expiry
    r = otto.post("/api/v1/auth/tokens", json={"name": "short", "expires_days": 1})
    tok2 = r.json()["token"]
    with Session(app.state.engine) as s, s.begin():
        s.execute(select(ApiToken).where(ApiToken.token_id == r.json()["token_id"])).scalar_one().expires_at = \
            time.time() - 1
    app.state.auth_store.clear_cache()
    assert c.get("/api/v1/alerts", headers={"Authorization": f"Bearer {tok2}"}).status_code == 401
    # garbage and a forged secret for a real token id
    assert c.get("/api/v1/alerts", headers={"Authorization": "Bearer gcs_0123456789abcdef_nope"}).status_code == 401
    forged = tok2.rsplit("_", 1)[0] + "_" + "A" * 43
    assert c.get("/api/v1/alerts", headers={"Authorization": f"Bearer {forged}"}).status_code == 401


def test_disabling_a_user_or_changing_the_password_ends_its_sessions_and_tokens(app: Any) -> None:
    ada = login(app, "ada")
    assert ada.post("/api/v1/admin/users", json={"username": "temp", "role": "operator",
                                                 "password": "temp-password-1"}).status_code == 201
    c = TestClient(app)
    assert c.post("/api/v1/auth/login", json={"username": "temp", "password": "temp-password-1"}).status_code == 200
    tok = c.post("/api/v1/auth/tokens", json={"name": "t"}).json()["token"]
    assert c.get("/api/v1/vehicles").status_code == 200
    assert ada.patch("/api/v1/admin/users/temp", json={"disabled": True}).status_code == 200
    assert c.get("/api/v1/vehicles").status_code == 401
    assert TestClient(app).get("/api/v1/vehicles", headers={"Authorization": f"Bearer {tok}"}).status_code == 401
    assert ada.patch("/api/v1/admin/users/temp", json={"disabled": False, "role": "viewer"}).status_code == 200
    c2 = TestClient(app)
    assert c2.post("/api/v1/auth/login", json={"username": "temp", "password": "temp-password-1"}).status_code == 200
    assert c2.patch("/api/v1/alerts/1", json={"note": "x"}).status_code == 403  # demoted
    assert ada.patch("/api/v1/admin/users/temp", json={"password": "another-password"}).status_code == 200
    assert c2.get("/api/v1/vehicles").status_code == 401
    assert ada.delete("/api/v1/admin/users/temp").status_code == 200
    # the last admin can be neither removed nor demoted
    assert ada.delete("/api/v1/admin/users/ada").status_code == 409
    assert ada.patch("/api/v1/admin/users/ada", json={"role": "viewer"}).status_code == 409
    assert ada.post("/api/v1/admin/users", json={"username": "x", "role": "viewer", "password": "short"}).status_code \
        == 422


def test_every_state_change_is_audited_with_the_operator(app: Any, aid: int) -> None:
    otto = login(app, "otto")
    vera = login(app, "vera")
    assert otto.patch(f"/api/v1/alerts/{aid}", json={"status": "acknowledged", "note": "crew sent"}).status_code == 200
    assert vera.patch(f"/api/v1/alerts/{aid}", json={"status": "resolved"}).status_code == 403
    otto.post("/api/v1/vehicles/uav1/commands", json={"command": "loiter"})
    hist = otto.get(f"/api/v1/alerts/{aid}/history").json()["status_changes"]
    assert any(h["operator"] == "otto" and h["to"] == "acknowledged" for h in hist)
    items = login(app, "ada").get("/api/v1/admin/audit", params={"limit": 1000}).json()["items"]
    rows = {(e["actor"], e["action"], e["target"], e["status"]) for e in items}
    assert ("otto", "http.PATCH", f"/api/v1/alerts/{aid}", 200) in rows
    assert ("vera", "http.PATCH", f"/api/v1/alerts/{aid}", 403) in rows  # refused attempts too
    assert any(a == "otto" and act == "http.POST" and t == "/api/v1/vehicles/uav1/commands" for a, act, t, _ in rows)
    assert any(a == "ada" and act == "user.add" for a, act, _, _ in rows)


def test_vehicle_keys_issue_rotate_retire(app: Any, tmp_path: Path) -> None:
    from onboard.link.auth import load_key_file

    ada = login(app, "ada")
    r = ada.post("/api/v1/admin/vehicle-keys", json={"vehicle_id": "uav7"})
    assert r.status_code == 201
    kf = r.json()["key_file"]
    assert kf["vehicle_id"] == "uav7" and len(bytes.fromhex(kf["key"])) == 32
    path = tmp_path / "uav7.key"
    path.write_text(__import__("json").dumps(kf))
    assert load_key_file(path).key_id == kf["key_id"]  # the link's own format
    listed = ada.get("/api/v1/admin/vehicle-keys").json()["items"]
    assert any(k["key_id"] == kf["key_id"] and k["active"] and "key" not in k for k in listed)
    r = ada.post("/api/v1/admin/vehicle-keys/uav7/rotate", json={"grace_s": 0})
    assert r.status_code == 201 and r.json()["retiring"] == [kf["key_id"]]
    active = {k["key_id"] for k in ada.get("/api/v1/admin/vehicle-keys").json()["items"]}
    assert kf["key_id"] not in active and r.json()["key_id"] in active
    assert ada.delete(f"/api/v1/admin/vehicle-keys/{r.json()['key_id']}").status_code == 200
    assert ada.delete("/api/v1/admin/vehicle-keys/12345").status_code == 404
    assert login(app, "otto").post("/api/v1/admin/vehicle-keys", json={"vehicle_id": "x"}).status_code == 403


def test_static_tokens_file_and_open_mode(tmp_path: Path, caplog: pytest.LogCaptureFixture) -> None:
    tokens = tmp_path / "tokens.txt"
    tokens.write_text("# monitoring\nprometheus-static-token-0123 viewer prom\n")
    app = make_app(tmp_path / "a", api_tokens_file=tokens)
    with TestClient(app) as c:
        h = {"Authorization": "Bearer prometheus-static-token-0123"}
        assert c.get("/metrics", headers=h).status_code == 200
        assert c.patch("/api/v1/alerts/1", json={"note": "x"}, headers=h).status_code == 403
    caplog.set_level(logging.WARNING)
    app = make_app(tmp_path / "b", open_mode=True)
    assert any("--open" in r.getMessage() for r in caplog.records if r.levelno >= logging.WARNING)
    with TestClient(app) as c:
        assert c.get("/api/v1/alerts").status_code == 200
        assert c.get("/api/v1/auth/me").json()["name"] == "anonymous"


def test_dashboard_behind_the_login_form(tmp_path: Path) -> None:
    app = make_app(tmp_path, dashboard=True, viz3d="off")
    add_people(app)
    with TestClient(app) as c:
        r = c.get("/", headers={"accept": "text/html"}, follow_redirects=False)
        assert r.status_code == 303 and r.headers["location"] == "/login?next=%2F"
        assert c.get("/ui/config.json").status_code == 401
        form = c.get("/login")
        assert 'action="/login"' in form.text and "frame-ancestors 'none'" in form.headers["content-security-policy"]
        r = c.post("/login", content=f"username=vera&password={PASSWORDS['vera']}&next=/",
                   headers={"content-type": "application/x-www-form-urlencoded"}, follow_redirects=False)
        assert r.status_code == 303 and "gcs_session=" in r.headers["set-cookie"]
        page = c.get("/", headers={"accept": "text/html"})
        assert page.status_code == 200 and "<html" in page.text.lower()
        assert c.get("/ui/config.json").status_code == 200


def test_the_3d_view_is_only_ever_on_loopback_without_open() -> None:
    from gcs.auth import safe_viz3d_address

    assert safe_viz3d_address("0.0.0.0:8081", open_mode=False) == "127.0.0.1:8081"
    assert safe_viz3d_address("10.1.2.3:9000", open_mode=False) == "127.0.0.1:9000"
    assert safe_viz3d_address("127.0.0.1:8081", open_mode=False) == "127.0.0.1:8081"
    assert safe_viz3d_address("[::1]:8081", open_mode=False) == "[::1]:8081"
    assert safe_viz3d_address("off", open_mode=False) == "off"
    assert safe_viz3d_address("0.0.0.0:8081", open_mode=True) == "0.0.0.0:8081"  # lab use, explicitly
