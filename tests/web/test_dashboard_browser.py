"""The operators' dashboard in real headless Chromium against a real ground station.

One ground station, one page, one replayed flight with intruders for the whole module; the
tests run in order (load -> live frames and a new alert -> acknowledge -> export -> 3D view ->
depth/stale -> nothing external, no console errors). Screenshots go to artifacts/screenshots/.
"""

from __future__ import annotations

import csv
import re
import subprocess
import time
import urllib.request
from pathlib import Path

import pytest
from webharness import SCREENSHOTS, PageLog, Station, replay_argv, shot, stop_process, wait_until

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def replay(station: Station, intruder_flight: Path, tmp_path_factory: pytest.TempPathFactory):
    """Starts ``python -m gcs replay`` on first use; stopped (if still running) at module end."""
    procs: list[subprocess.Popen[bytes]] = []
    log = tmp_path_factory.mktemp("replay") / "replay.log"

    def start(speed: float = 4.0) -> subprocess.Popen[bytes]:
        out = open(log, "ab")  # noqa: SIM115 - handed to the child
        p = subprocess.Popen(replay_argv(station, intruder_flight, speed), stdout=out, stderr=subprocess.STDOUT,  # noqa: S603
                             start_new_session=True)
        out.close()
        procs.append(p)
        return p

    yield start
    for p in procs:
        stop_process(p)


def _canvas_state(page) -> dict:
    return page.evaluate(
        "() => { const c = document.getElementById('live-canvas');"
        " return {drawn: Number(c.dataset.framesDrawn || 0), frame: c.dataset.frame || ''}; }")


def test_1_page_loads_without_errors_or_outside_requests(page_and_log, station: Station) -> None:
    page, log = page_and_log
    page.goto(station.base + "/")
    page.wait_for_function("() => document.getElementById('conn-status').textContent.includes('live')", timeout=20_000)
    assert page.title().startswith("PipeWatch GCS")
    # structure an operator relies on (labelled controls, landmarks)
    for sel in ("#live-canvas", "#vehicle-panel", "#alert-list", "#map-view", "#viz3d-frame", "#export-csv",
                "#cmd-loiter", "#cmd-resume", "#cmd-rtl", "#cmd-offset"):
        assert page.locator(sel).count() == 1, sel
    assert page.locator("#live-nosignal").is_visible()
    time.sleep(1.0)
    shot(page, "01-dashboard-idle.png")
    assert log.errors() == []
    assert log.external() == []
    assert any(u.startswith(station.base + "/ui/js/main.js") for u in log.requests)


def test_2_live_frames_update_and_an_alert_appears(page_and_log, station: Station, replay) -> None:
    page, log = page_and_log
    t0 = time.monotonic()
    replay(speed=1.5)  # ~19 s of flight: still live while the screenshots are taken
    # live frames: drawn, and the frame number changes
    first = wait_until(lambda: (s := _canvas_state(page))["drawn"] >= 1 and s, 40, what="a first live frame")
    t_first = time.monotonic() - t0
    assert page.locator("#vehicle-online").inner_text() == "online"
    wait_until(lambda: (s := _canvas_state(page))["drawn"] >= first["drawn"] + 2 and s["frame"] != first["frame"],
               30, what="live frames to keep updating")
    assert page.locator("#live-nosignal").is_hidden()
    # a replay has no aircraft to command: shown as REPLAY, command buttons off (commands over the
    # link and their acks: tests/web/test_commands_browser.py)
    page.wait_for_function("() => document.getElementById('tm-mode').textContent === 'REPLAY'", timeout=20_000)
    assert page.locator("#cmd-loiter").is_disabled() and page.locator("#cmd-rtl").is_disabled()
    # an alert appears in the list, with the new-alert cue (beep counter, badge)
    page.wait_for_selector("#alert-list .alert-item", timeout=60_000)
    t_alert = time.monotonic() - t0
    time.sleep(0.8)  # let the overlays of the current frame catch up
    shot(page, "02-dashboard-live.png")
    item = page.locator("#alert-list .alert-item").first
    assert item.get_attribute("data-status") == "new"
    assert int(page.locator("#alert-count").inner_text()) >= 1
    page.wait_for_function("() => Number(document.body.dataset.beeps || 0) >= 1", timeout=5_000)
    rest = station.get("/api/v1/alerts?status=new&limit=100")
    assert rest["total"] >= 1
    assert item.get_attribute("data-alert-id") in {str(a["id"]) for a in rest["items"]}
    # vehicle panel filled from telemetry events
    page.wait_for_function("() => document.getElementById('tm-alt').textContent.includes('m')", timeout=10_000)
    print(f"first frame drawn {t_first:.1f} s after the replay started; first alert after {t_alert:.1f} s")
    assert log.errors() == []


def test_3_acknowledging_in_the_ui_changes_the_rest_status(page_and_log, station: Station) -> None:
    page, log = page_and_log
    item = page.locator("#alert-list .alert-item").first
    alert_id = item.get_attribute("data-alert-id")
    item.click()
    dialog = page.locator("#alert-dialog")
    dialog.wait_for(state="visible", timeout=5_000)
    page.wait_for_function("() => document.getElementById('ad-history').children.length > 0", timeout=10_000)
    page.fill("#ad-note", "crew on site, checked by test")
    page.click("#ad-ack")
    page.wait_for_function("() => document.getElementById('ad-status').textContent === 'acknowledged'",
                           timeout=10_000)
    a = station.get(f"/api/v1/alerts/{alert_id}")
    assert a["status"] == "acknowledged"
    assert a["status_note"] == "crew on site, checked by test"
    assert a["status_by"] == "anonymous"
    hist = station.get(f"/api/v1/alerts/{alert_id}/history")
    assert any(c.get("to", c.get("new_status")) == "acknowledged" for c in hist["status_changes"])
    assert page.locator("#ad-ack").is_disabled()  # acknowledged -> only dismiss / resolve remain
    assert page.locator("#ad-resolve").is_enabled()
    time.sleep(0.5)
    shot(page, "03-alert-detail.png")
    page.keyboard.press("Escape")
    dialog.wait_for(state="hidden", timeout=5_000)
    li = page.locator(f'#alert-list .alert-item[data-alert-id="{alert_id}"]')
    assert li.get_attribute("data-status") == "acknowledged"
    assert log.errors() == []


def test_4_export_downloads_a_csv(page_and_log, station: Station, tmp_path: Path) -> None:
    page, _ = page_and_log

    def open_ids() -> set[str]:
        rest = station.get("/api/v1/alerts?status=new&status=acknowledged&vehicle=uav1&limit=1000")
        return {str(a["id"]) for a in rest["items"]}

    before = open_ids()
    with page.expect_download(timeout=15_000) as dl:
        page.click("#export-csv")
    path = tmp_path / "alerts.csv"
    dl.value.save_as(path)
    assert dl.value.suggested_filename.endswith(".csv")
    rows = list(csv.DictReader(path.open()))
    assert rows, "empty export"
    assert {"id", "class", "status", "distance_to_pipeline"} <= set(rows[0])
    # the export follows the page's filters (open alerts of this vehicle): the REST list's ids
    # (alerts may still be created by the running replay between the two calls)
    exported = {r["id"] for r in rows}
    assert before <= exported <= open_ids()
    assert any(r["status"] == "acknowledged" for r in rows)


def test_5_the_3d_view_iframe_connects(page_and_log, station: Station) -> None:
    page, log = page_and_log
    src = page.locator("#viz3d-frame").get_attribute("src")
    # from the loopback alias of the page's host: its own site, so its own renderer process
    assert src == f"http://localhost:{station.viz3d_port}/"
    wait_until(lambda: station.get("/ui/viz3d.json").get("clients", 0) >= 1, 30, what="the iframe's viser client")
    wait_until(lambda: any("Connected" in text for _, text, _ in log.console), 30, what="viser's 'Connected' log")
    summary = station.get("/ui/viz3d.json")
    for name in ("/cloud", "/ground", "/pipeline/route", "/course", "/uav", "/uav/camera"):
        assert name in summary["nodes"], name
    assert summary["frames_drawn"] >= 1
    # viser's own "software WebGL" notice (headless Chromium has no GPU) would hide the scene
    close = page.frame_locator("#viz3d-frame").locator(".mantine-Notification-closeButton")
    if close.count():
        close.first.click()
    time.sleep(1.0)
    page.locator("#viz-panel").screenshot(path=str(SCREENSHOTS / "04-viz3d-panel.png"))


def test_6_depth_view_then_stale_badge_when_frames_stop(page_and_log, station: Station, replay) -> None:
    page, log = page_and_log
    n_depth = sum("/ui/live/uav1/depth.jpg" in u for u in log.requests)
    page.click("#view-depth")
    assert page.locator("#view-depth").get_attribute("aria-pressed") == "true"
    wait_until(lambda: sum("/ui/live/uav1/depth.jpg" in u for u in log.requests) > n_depth, 10,
               what="a depth image request")
    time.sleep(0.8)
    shot(page, "05-dashboard-depth.png")
    page.click("#view-rgb")
    # the replay ends: the last good frame stays, with a stale badge
    page.wait_for_selector("#live-stale:not([hidden])", timeout=60_000)
    # STALE while the vehicle is still online, "vehicle offline" from offline_after_s on
    assert re.search(r"STALE|vehicle offline", page.locator("#live-stale").inner_text())
    assert page.locator("#live-canvas").get_attribute("data-frames-drawn") != "0"
    shot(page, "06-dashboard-stale.png")


def test_7_no_console_errors_and_nothing_requested_outside_localhost(page_and_log, station: Station) -> None:
    _, log = page_and_log
    log: PageLog
    assert log.errors() == []
    assert log.external() == []
    assert len(log.requests) > 20
    with urllib.request.urlopen(station.base + "/", timeout=5) as r:  # noqa: S310
        csp = r.headers["Content-Security-Policy"]
    assert "default-src 'self'" in csp and f":{station.viz3d_port}" in csp
