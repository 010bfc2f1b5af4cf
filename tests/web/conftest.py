"""Fixtures of the dashboard's browser tests: a real ground station, a recorded flight with
intruders replayed into it over UDP, and headless Chromium (Debian's /usr/bin/chromium) driven
by Playwright. Every request the page (and the 3D view's iframe) makes is recorded."""

from __future__ import annotations

from pathlib import Path

import pytest
from webharness import CHROMIUM, CHROMIUM_ARGS, SCREENSHOTS, PageLog, record_intruder_flight, start_station


@pytest.fixture(scope="session")
def intruder_flight(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return record_intruder_flight(tmp_path_factory.getbasetemp())


@pytest.fixture(scope="module")
def station(tmp_path_factory: pytest.TempPathFactory):
    st = start_station(tmp_path_factory.mktemp("gcs"))
    yield st
    st.group.stop()


@pytest.fixture(scope="module")
def browser(system_dep):
    from playwright import sync_api

    system_dep(Path(CHROMIUM), "Debian's chromium: make system-deps")
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        yield b
        b.close()


@pytest.fixture(scope="module")
def page_and_log(browser, station):
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    ctx = browser.new_context(viewport={"width": 1920, "height": 1080}, accept_downloads=True)
    page = ctx.new_page()
    log = PageLog()
    page.on("request", lambda r: log.requests.append(r.url))
    page.on("console", lambda m: log.console.append((m.type, m.text, m.location.get("url", "") if m.location else "")))
    page.on("pageerror", lambda e: log.page_errors.append(str(e)))
    yield page, log
    ctx.close()
