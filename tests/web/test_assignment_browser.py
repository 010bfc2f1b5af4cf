"""Issue 20 item 8, assignment: an operator logged in to a real ``python -m gcs serve`` (accounts
on, not ``--open``) presses ``t`` in headless Chromium and the selected alert is assigned to them
(the REST API says so); the "assigned to me" filter then shows it and not a colleague's;
the dialog shows the assignee and the history the reassignment; ``Shift+T`` unassigns."""

from __future__ import annotations

import json
import socket
import sys
import urllib.request
from typing import Any

import pytest
from seed_alerts import seed_alerts, station_db_url
from webharness import shot, wait_until

from gcs.demo import ProcessGroup, wait_for_http

N = 6
PASSWORDS = {"otto": "operator-pass-01", "olga": "operator-pass-02"}


def _port(kind: int = socket.SOCK_STREAM) -> int:
    with socket.socket(socket.AF_INET, kind) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _call(base: str, path: str, token: str, body: dict[str, Any] | None = None, method: str | None = None) -> Any:
    req = urllib.request.Request(base + path, method=method or ("POST" if body is not None else "GET"),  # noqa: S310
                                 data=None if body is None else json.dumps(body).encode(),
                                 headers={"Authorization": f"Bearer {token}", "Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=10) as r:  # noqa: S310 - loopback
        return json.loads(r.read())


@pytest.fixture(scope="module")
def station(tmp_path_factory: pytest.TempPathFactory) -> Any:
    tmp = tmp_path_factory.mktemp("gcs-assign")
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
        for name, pw in PASSWORDS.items():
            _call(base, "/api/v1/admin/users", admin, {"username": name, "role": "operator", "password": pw})
        ids = seed_alerts(station_db_url(tmp / "var"), N)
        yield {"base": base, "admin": admin, "ids": ids}
    finally:
        group.stop()


@pytest.fixture(scope="module")
def page(browser: Any, station: dict[str, Any]) -> Any:
    ctx = browser.new_context(viewport={"width": 1600, "height": 1000})
    p = ctx.new_page()
    errors: list[str] = []
    p.on("pageerror", lambda e: errors.append(str(e)))
    p.goto(station["base"] + "/")
    p.wait_for_selector("form[action='/login']", timeout=15_000)
    p.fill("#u", "otto")
    p.fill("#p", PASSWORDS["otto"])
    p.click("button[type=submit]")
    p.wait_for_function(f"() => document.querySelectorAll('#alert-list .alert-item').length === {N}", timeout=30_000)
    p.wait_for_function("() => window.gcs.alerts.me === 'otto'", timeout=15_000)
    yield p
    ctx.close()
    assert errors == []


def _key(page: Any, key: str) -> None:
    """One key press, then wait until the triage queue has run it."""
    page.keyboard.press(key)
    page.wait_for_function("() => window.gcs.alerts.enqueue(() => true).then(() => true)", timeout=20_000)


def _assignee(station: dict[str, Any], aid: int) -> str | None:
    return _call(station["base"], f"/api/v1/alerts/{aid}", station["admin"])["assigned_to"]


def _shown(page: Any) -> list[int]:
    return sorted(int(x) for x in page.evaluate("() => window.gcs.alerts.ids()"))


def test_t_assigns_to_the_logged_in_operator_and_the_filter_shows_it(page: Any, station: dict[str, Any]) -> None:
    page.locator("#alert-list").focus()
    _key(page, "j")
    mine = int(page.evaluate("() => window.gcs.alerts.selected"))
    _key(page, "t")
    assert wait_until(lambda: _assignee(station, mine) == "otto", 10, what="alert assigned to otto")
    page.wait_for_function(f"() => document.querySelector('[data-alert-id=\"{mine}\"] .alert-assignee')"
                           "?.textContent === '@otto'", timeout=10_000)
    assert int(page.evaluate("() => window.gcs.alerts.selected")) == mine  # assigning is not triage: no advance
    colleague = next(i for i in station["ids"] if i != mine)
    _call(station["base"], f"/api/v1/alerts/{colleague}", station["admin"], {"assigned_to": "olga"}, method="PATCH")
    page.select_option("#f-assignee", "me")
    page.wait_for_function(f"() => JSON.stringify(window.gcs.alerts.ids()) === '[\"{mine}\"]'", timeout=10_000)
    shot(page, "item8-assigned-to-me.png", timeout=90_000)
    page.select_option("#f-assignee", "none")
    page.wait_for_function(f"() => window.gcs.alerts.ids().length === {N - 2}", timeout=10_000)
    assert mine not in _shown(page) and colleague not in _shown(page)
    page.select_option("#f-assignee", "")
    page.wait_for_function(f"() => window.gcs.alerts.ids().length === {N}", timeout=10_000)
    # the dialog: assignee, the chooser, the reassignment in the history
    page.evaluate(f"() => window.gcs.alerts.select('{mine}')")
    _key(page, "Enter")
    page.wait_for_function("() => document.getElementById('ad-history').textContent.includes('assigned nobody → otto')",
                           timeout=10_000)
    assert "otto (me)" in page.locator("#ad-info").inner_text()
    assert page.locator("#ad-assignee").input_value() == "otto" and page.locator("#ad-assign-me").is_disabled()
    page.keyboard.press("Escape")
    page.locator("body").press("?")
    assert "assign to me" in page.locator("#help-dialog").inner_text()
    page.keyboard.press("Escape")


def test_shift_t_unassigns_and_the_filter_follows(page: Any, station: dict[str, Any]) -> None:
    mine = next(i for i in station["ids"] if _assignee(station, i) == "otto")
    page.select_option("#f-assignee", "me")
    page.wait_for_function(f"() => JSON.stringify(window.gcs.alerts.ids()) === '[\"{mine}\"]'", timeout=10_000)
    page.locator("#alert-list").focus()
    _key(page, "j")
    _key(page, "Shift+T")
    assert wait_until(lambda: _assignee(station, mine) is None, 10, what="alert unassigned")
    page.wait_for_function("() => window.gcs.alerts.ids().length === 0", timeout=10_000)
    hist = _call(station["base"], f"/api/v1/alerts/{mine}/history", station["admin"])["status_changes"]
    assert [(c["assigned_from"], c["assigned_to"], c["operator"]) for c in hist] == [
        (None, "otto", "otto"), ("otto", None, "otto")]
    page.select_option("#f-assignee", "")
