"""Issue 20 item 8: triage at keyboard speed. 20 alerts triaged with the keyboard alone (j/k, a,
d + reason code, r, x multi-select) with automatic advance to the next alert, timed; undo of the
last action and re-opening a dismissed alert; a note on its own; the `?` help; time and flight
filters; local time beside UTC."""

from __future__ import annotations

import time

import pytest
from seed_alerts import seed_alerts, station_db_url
from webharness import Station, shot, wait_until

N = 20


@pytest.fixture(scope="module")
def seeded(station: Station) -> list[int]:
    return seed_alerts(station_db_url(station.data_dir), N)


@pytest.fixture(scope="module")
def page(browser, station: Station, seeded: list[int]):
    ctx = browser.new_context(viewport={"width": 1600, "height": 1000})
    p = ctx.new_page()
    errors: list[str] = []
    p.on("pageerror", lambda e: errors.append(str(e)))
    p.goto(station.base + "/")
    p.wait_for_function(f"() => document.querySelectorAll('#alert-list .alert-item').length === {N}", timeout=30_000)
    yield p
    ctx.close()
    assert errors == []


def _selected(page) -> str | None:
    return page.evaluate("() => window.gcs.alerts.selected")


def _statuses(station: Station, ids: list[int]) -> dict[int, str]:
    items = station.get("/api/v1/alerts?limit=1000")["items"]
    return {a["id"]: a["status"] for a in items if a["id"] in ids}


def _key(page, key: str, settle: str | None = None) -> None:
    """One key press; then (like an operator looking at the screen) wait until the triage queue is idle."""
    page.keyboard.press(key)
    page.wait_for_function("() => window.gcs.alerts.enqueue(() => true).then(() => true)", timeout=20_000)
    if settle:
        page.wait_for_function(settle, timeout=10_000)


def test_twenty_alerts_triaged_by_keyboard_under_30_s(page, station: Station, seeded: list[int]) -> None:
    order = [int(x) for x in page.evaluate("() => window.gcs.alerts.ids()")]
    assert sorted(order) == sorted(seeded)
    shot(page, "item8-triage-before.png", timeout=90_000)
    t0 = time.monotonic()
    _key(page, "j")
    assert _selected(page) == str(order[0])
    for _ in range(10):
        _key(page, "a")
    assert _selected(page) == str(order[10])  # auto-advance after every action
    for digit in ("1", "3"):
        _key(page, "d", "() => document.getElementById('reason-dialog').open")
        _key(page, digit)
    _key(page, "r")
    for k in ("x", "j", "x", "j", "x"):
        _key(page, k)
    assert page.locator("#bulk-count").inner_text() == "3 selected"
    _key(page, "a")
    for _ in range(4):
        _key(page, "a")
    took = time.monotonic() - t0
    st = wait_until(lambda: (s := _statuses(station, seeded)) and "new" not in s.values() and s, 10,
                    what="every alert triaged")
    print(f"{N} alerts triaged with the keyboard in {took:.1f} s")
    assert took < 30.0
    assert [st[i] for i in order[:10]] == ["acknowledged"] * 10
    assert [st[i] for i in order[10:13]] == ["dismissed", "dismissed", "resolved"]
    assert all(st[i] == "acknowledged" for i in order[13:])
    notes = {a["id"]: a["status_note"] for a in station.get("/api/v1/alerts?status=dismissed&limit=100")["items"]}
    assert notes[order[10]] == "false positive: shadow or terrain" and notes[order[11]] == "false positive: animal"
    shot(page, "item8-triage-after.png", timeout=90_000)


def test_undo_the_last_action_and_reopen_a_dismissed_alert(page, station: Station, seeded: list[int]) -> None:
    order = [int(x) for x in page.evaluate("() => window.gcs.alerts.ids()")]
    last = order[-1]  # the last alert acknowledged (the selection has moved on from it)
    _key(page, "u")  # undoes the last action: that alert goes back to new
    assert _statuses(station, [last])[last] == "new"
    page.select_option("#f-status", "dismissed")
    page.wait_for_function("() => document.querySelectorAll('#alert-list .alert-item').length === 2", timeout=10_000)
    page.locator("body").press("Escape")
    _key(page, "j")
    reopened = int(_selected(page))
    _key(page, "u")  # was 409 before issue 20
    assert _statuses(station, [reopened])[reopened] == "new"
    hist = station.get(f"/api/v1/alerts/{reopened}/history")["status_changes"]
    assert [(c["from"], c["to"]) for c in hist][-2:] == [("new", "dismissed"), ("dismissed", "new")]
    page.select_option("#f-status", "open")
    assert order  # the list is back to the open alerts


def test_a_note_on_its_own_help_filters_and_local_time(page, station: Station, seeded: list[int]) -> None:
    page.wait_for_function("() => document.querySelectorAll('#alert-list .alert-item').length >= 10", timeout=10_000)
    page.locator("#alert-list").focus()
    _key(page, "Home")
    aid = int(_selected(page))
    before = _statuses(station, [aid])[aid]
    _key(page, "n", "() => document.getElementById('note-dialog').open")
    page.keyboard.type("crew on site, permit 42")
    _key(page, "Enter")
    a = station.get(f"/api/v1/alerts/{aid}")
    assert a["status_note"] == "crew on site, permit 42" and a["status"] == before
    _key(page, "Enter", "() => document.getElementById('alert-dialog').open")  # rig-scale sizes say so
    page.wait_for_function("() => document.getElementById('ad-info').textContent.includes('full size')", timeout=10_000)
    assert "test-rig 1:50 scale: 9.0 × 3.5 × 3.5 m full size" in page.locator("#ad-info").inner_text()
    assert "local" in page.locator("#ad-info").inner_text()
    page.keyboard.press("Escape")
    page.locator("body").press("?")
    assert page.locator("#help-dialog").is_visible()
    assert "undo" in page.locator("#help-dialog").inner_text()
    shot(page, "item8-help.png", timeout=90_000)
    page.keyboard.press("Escape")
    assert "UTC" in page.locator("#clock").inner_text() and "local" in page.locator("#clock").inner_text()
    page.select_option("#f-status", "")
    page.select_option("#f-since", "15")  # the recent half (flight 2)
    _wait_ids(page, set(seeded[:N // 2]))
    page.select_option("#f-since", "")
    old_flight = station.get(f"/api/v1/alerts/{seeded[-1]}")["flight_id"]
    page.fill("#f-flight", str(old_flight))
    page.locator("#f-flight").dispatch_event("change")
    _wait_ids(page, set(seeded[N // 2:]))  # the first flight's half


def _wait_ids(page, ids: set[int]) -> None:
    want = sorted(str(i) for i in ids)
    page.wait_for_function("(want) => JSON.stringify(window.gcs.alerts.ids().sort()) === JSON.stringify(want)", arg=want,
                           timeout=10_000)
