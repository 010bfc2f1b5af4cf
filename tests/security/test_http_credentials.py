"""Attacks on credentials and cross-site requests (issue 15, rows 5, 6, 19), in-process.

The app runs with accounts (tests/hardening/appkit.py), its dashboard mounted, and is called
through Starlette's TestClient: loopback only, no network. The browser side of row 5 (what the
dashboard's scripts do with ``?token=``) is in test_http_browser.py.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient
from starlette.websockets import WebSocketDisconnect

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "hardening"))
from appkit import PASSWORDS, flown_app, fly, login, make_app  # noqa: E402

FORM = {"content-type": "application/x-www-form-urlencoded"}


@pytest.fixture(scope="module")
def app(tmp_path_factory: pytest.TempPathFactory) -> Any:
    yield from flown_app(tmp_path_factory.mktemp("cred"), dashboard=True, viz3d="off")


@pytest.fixture(scope="module")
def aid(app: Any) -> int:
    return int(login(app, "ada").get("/api/v1/alerts").json()["items"][0]["id"])


def _token(app: Any, owner: str, **kw: Any) -> str:
    secret, _ = app.state.auth_store.create_token("attacker's", owner=owner, by="test", **kw)
    return secret


def test_row5_url_token_is_never_kept_and_a_login_replaces_any_prior_identity(app: Any, aid: int) -> None:
    """Victim opens ``/?token=<attacker's viewer token>``, then logs in as an operator: from then on
    it acts as itself, and no credential is in a cookie that scripts can read."""
    viewer_token = _token(app, "vera")
    c = TestClient(app, base_url="https://gcs.example")
    r = c.get(f"/?token={viewer_token}", headers={"accept": "text/html"}, follow_redirects=False)
    assert r.status_code == 303 and r.headers["location"].startswith("/login")  # not a credential for pages
    assert "set-cookie" not in r.headers
    # what the old dashboard did with it: a script-set cookie (not HttpOnly) holding the token
    c.cookies.set("gcs_token", viewer_token, domain="gcs.example")
    r = c.post("/api/v1/auth/login", json={"username": "otto", "password": PASSWORDS["otto"]})
    assert r.status_code == 200
    cookies = r.headers.get_list("set-cookie")
    c.cookies.set("gcs_token", viewer_token, domain="gcs.example")  # even if a script sets it again
    me = c.get("/api/v1/auth/me").json()
    assert me["name"] == "otto" and me["kind"] == "session", me  # e53d273: still the attacker's viewer token
    session = [h for h in cookies if h.startswith("gcs_session=")]
    assert session and all("httponly" in h.lower() and "secure" in h.lower() and "samesite=strict" in h.lower()
                           for h in cookies if not h.startswith("gcs_token="))
    assert any(h.startswith("gcs_token=") and "max-age=0" in h.lower() for h in cookies)  # the old one deleted
    r = c.patch(f"/api/v1/alerts/{aid}", json={"note": "checked"}, headers={"origin": "https://gcs.example"})
    assert r.status_code == 200, r.text


def test_row5_a_second_login_ends_the_first_session(app: Any) -> None:
    c = TestClient(app)
    assert c.post("/api/v1/auth/login", json={"username": "vera", "password": PASSWORDS["vera"]}).status_code == 200
    first = c.cookies.get("gcs_session")
    assert c.post("/api/v1/auth/login", json={"username": "otto", "password": PASSWORDS["otto"]}).status_code == 200
    assert c.get("/api/v1/auth/me").json()["name"] == "otto"
    app.state.auth_store.clear_cache()
    assert app.state.auth_store.session_principal(first) is None  # vera's session of this browser ended


def test_row6_a_token_in_a_cookie_is_no_credential(app: Any, aid: int) -> None:
    """An operator token in the ``gcs_token`` cookie with ``Origin: evil.example`` changes nothing."""
    op_token = _token(app, "otto")
    c = TestClient(app)
    c.cookies.set("gcs_token", op_token)
    r = c.patch(f"/api/v1/alerts/{aid}", json={"note": "from evil"}, headers={"origin": "https://evil.example"})
    assert r.status_code in (401, 403), r.status_code
    r = c.post("/api/v1/vehicles/uav1/commands", json={"command": "rtl"}, headers={"origin": "https://evil.example"})
    assert r.status_code in (401, 403), r.status_code
    # the same token as a bearer header is exempt from the Origin check (browsers never add one cross-site)
    r = TestClient(app).patch(f"/api/v1/alerts/{aid}", json={"note": "script"},
                              headers={"Authorization": f"Bearer {op_token}", "origin": "https://evil.example"})
    assert r.status_code == 200


def test_row6_session_cookie_cross_site_by_origin_or_fetch_metadata(app: Any, aid: int) -> None:
    c = login(app, "otto")
    for headers in ({"origin": "https://evil.example"}, {"origin": "null"}, {"sec-fetch-site": "cross-site"},
                    {"sec-fetch-site": "same-site", "origin": "http://testserver"}):
        r = c.patch(f"/api/v1/alerts/{aid}", json={"note": "x"}, headers=headers)
        assert r.status_code == 403, (headers, r.status_code)
    r = c.patch(f"/api/v1/alerts/{aid}", json={"note": "ok"},
                headers={"origin": "http://testserver", "sec-fetch-site": "same-origin"})
    assert r.status_code == 200


def test_row19_cross_site_login_is_refused(app: Any) -> None:
    """Login CSRF: a foreign page posting the login form logs the victim into the attacker's account."""
    c = TestClient(app)
    body = f"username=vera&password={PASSWORDS['vera']}&next=/"
    for headers in ({"origin": "https://evil.example"}, {"sec-fetch-site": "cross-site"}):
        r = c.post("/login", content=body, headers={**FORM, **headers}, follow_redirects=False)
        assert r.status_code == 403 and "gcs_session" not in r.headers.get("set-cookie", ""), (headers, r.status_code)
        r = c.post("/api/v1/auth/login", json={"username": "vera", "password": PASSWORDS["vera"]}, headers=headers)
        assert r.status_code == 403, (headers, r.status_code)
    r = c.post("/login", content=body, headers={**FORM, "origin": "http://testserver"}, follow_redirects=False)
    assert r.status_code == 303 and "gcs_session=" in r.headers["set-cookie"]


def test_row19_cross_origin_websocket_with_the_session_cookie_is_refused(app: Any) -> None:
    c = login(app, "vera")
    with pytest.raises(WebSocketDisconnect) as exc, \
            c.websocket_connect("/api/v1/ws", headers={"origin": "https://evil.example"}) as ws:
        ws.receive_text()
    assert exc.value.code == 4403
    with c.websocket_connect("/api/v1/ws", headers={"origin": "http://testserver"}) as ws:
        app.state.bus.publish("alert.update", {"id": 1})
        assert "alert.update" in ws.receive_text()


def test_row6_an_open_lab_server_refuses_cross_site_state_changes_too(tmp_path: Path) -> None:
    """``--open`` has no credential to check, so a page an operator visits could command the
    aircraft: browser-sent cross-site state changes and WebSockets are refused there as well."""
    app = make_app(tmp_path, open_mode=True)
    with TestClient(app) as c:
        fly(app, n=40)
        aid = c.get("/api/v1/alerts").json()["items"][0]["id"]
        r = c.patch(f"/api/v1/alerts/{aid}", json={"note": "x"}, headers={"sec-fetch-site": "cross-site"})
        assert r.status_code == 403
        r = c.patch(f"/api/v1/alerts/{aid}", json={"note": "x"}, headers={"origin": "https://evil.example"})
        assert r.status_code == 403
        assert c.patch(f"/api/v1/alerts/{aid}", json={"note": "lab"}).status_code == 200  # curl, scripts
        with pytest.raises(WebSocketDisconnect), \
                c.websocket_connect("/api/v1/ws", headers={"origin": "https://evil.example"}) as ws:
            ws.receive_text()
