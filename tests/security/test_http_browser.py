"""The dashboard and the API reference in headless Chromium against a real ``python -m gcs serve``
with authentication on (issue 15, rows 5 and 11): loopback ports only, Debian's /usr/bin/chromium.

Row 5 as the victim lives it: the attacker sends a link ``/?token=<attacker's viewer token>``;
the victim opens it, logs in as an operator, and must then be the operator, with no credential
in ``document.cookie``, the token gone from the address bar, the user name and a logout shown.
"""

from __future__ import annotations

import json
import socket
import sys
import urllib.request
from pathlib import Path
from typing import Any

import pytest

from gcs.demo import ProcessGroup, wait_for_http

CHROMIUM = "/usr/bin/chromium"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]
PASSWORDS = {"vera": "viewer-pass-0001", "otto": "operator-pass-01"}

pytestmark = pytest.mark.slow


def _port(kind: int = socket.SOCK_STREAM) -> int:
    with socket.socket(socket.AF_INET, kind) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _call(base: str, path: str, token: str, body: dict[str, Any] | None = None) -> Any:
    req = urllib.request.Request(base + path, method="POST" if body is not None else "GET",  # noqa: S310 - loopback
                                 data=None if body is None else json.dumps(body).encode(),
                                 headers={"Authorization": f"Bearer {token}", "Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=10) as r:  # noqa: S310 - loopback
        return json.loads(r.read())


@pytest.fixture(scope="module")
def station(tmp_path_factory: pytest.TempPathFactory) -> Any:
    tmp = tmp_path_factory.mktemp("gcs-auth")
    http = f"127.0.0.1:{_port()}"
    group = ProcessGroup(grace_s=8.0)
    child = group.start("gcs", [sys.executable, "-m", "gcs", "serve", "--http", http, "--udp",
                                f"127.0.0.1:{_port(socket.SOCK_DGRAM)}", "--data-dir", str(tmp / "var")],
                        tmp / "logs", env={"GCS_VIZ3D": "off"})
    try:
        if not wait_for_http(f"http://{http}/healthz", 60.0, ok=(200, 503), alive=child):
            pytest.fail("ground station did not start:\n" + (child.log_path.read_text()[-3000:] if child.log_path
                                                              else ""))
        base = f"http://{http}"
        admin = (tmp / "var" / "api-token").read_text().split()[0]
        for name, role in (("vera", "viewer"), ("otto", "operator")):
            _call(base, "/api/v1/admin/users", admin, {"username": name, "role": role, "password": PASSWORDS[name]})
        vera_token = _call(base, "/api/v1/auth/tokens", admin, {"name": "attacker's", "owner": "vera"})["token"]
        yield {"base": base, "vera_token": vera_token}
    finally:
        group.stop()


@pytest.fixture(scope="module")
def browser(system_dep: Any) -> Any:
    from playwright import sync_api

    system_dep(Path(CHROMIUM), "Debian's chromium: make system-deps")
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        yield b
        b.close()


def _page(browser: Any) -> tuple[Any, Any, dict[str, list[str]]]:
    ctx = browser.new_context()
    page = ctx.new_page()
    log: dict[str, list[str]] = {"errors": [], "requests": []}
    page.on("console", lambda m: m.type == "error" and log["errors"].append(m.text))
    page.on("pageerror", lambda e: log["errors"].append(str(e)))
    page.on("request", lambda r: log["requests"].append(r.url))
    return ctx, page, log


def _login_form(page: Any, name: str) -> None:
    page.wait_for_selector("form[action='/login']", timeout=15_000)
    page.fill("#u", name)
    page.fill("#p", PASSWORDS[name])
    page.click("button[type=submit]")


def test_row5_a_url_token_is_dropped_and_the_login_decides_who_acts(browser: Any, station: dict[str, str]) -> None:
    ctx, page, log = _page(browser)
    try:
        page.goto(f"{station['base']}/?token={station['vera_token']}")
        _login_form(page, "otto")
        page.wait_for_function("() => document.getElementById('conn-status').textContent.includes('live')",
                               timeout=15_000)  # the scripts ran; the event stream runs on the session cookie
        # e53d273: "gcs_token=<the attacker's token>", read and sent as the Bearer of every call
        assert page.evaluate("() => document.cookie") == ""  # nothing a script (or an XSS) could read
        assert "token=" not in page.url
        page.wait_for_function("() => (document.getElementById('user-name') || {}).textContent === 'otto'",
                               timeout=15_000)
        me = page.evaluate("async () => (await (await fetch('/api/v1/auth/me')).json())")
        assert me["name"] == "otto" and me["kind"] == "session", me
        assert page.locator("#user-role").inner_text() == "operator"
        cookies = {c["name"]: c for c in ctx.cookies()}
        assert cookies["gcs_session"]["httpOnly"] and cookies["gcs_session"]["sameSite"] == "Strict"
        assert "gcs_token" not in cookies
        page.click("#logout")
        page.wait_for_url("**/login**", timeout=15_000)
        assert ctx.request.get(f"{station['base']}/api/v1/alerts").status == 401  # the session ended
        assert log["errors"] == [] or all("401" in e for e in log["errors"]), log["errors"]
    finally:
        ctx.close()


def test_row11_swagger_ui_renders_from_the_package_under_its_csp(browser: Any, station: dict[str, str]) -> None:
    ctx, page, log = _page(browser)
    try:
        page.goto(f"{station['base']}/login?next=/api/v1/docs")
        _login_form(page, "vera")
        page.wait_for_selector(".swagger-ui .info .title", timeout=30_000)
        assert "Pipeline surveillance ground station" in page.locator(".swagger-ui .info .title").inner_text()
        assert page.locator(".opblock").count() > 20  # the operations are listed
        external = [u for u in log["requests"] if not u.startswith((station["base"], "data:", "blob:"))]
        assert external == [], external
        assert log["errors"] == [], log["errors"]  # a CSP violation would be a console error
    finally:
        ctx.close()
