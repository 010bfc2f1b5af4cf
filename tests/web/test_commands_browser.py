"""Issue 20 item 5: command feedback in the dashboard, against a commandable aircraft on the real
link (tests/web/aircraft.py: the agent's own GroundControl answers): the rejection reason is shown,
the offset field offers only what the aircraft accepts and never sends an empty value, "l" loiters,
RTL asks for confirmation, an offline vehicle is shown as offline (not live figures), and a replay
shows as REPLAY with the command buttons disabled."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from aircraft import Aircraft
from webharness import Station, replay_argv, shot, stop_process, wait_until

from onboard.agent import max_cross_follow
from onboard.dataset import FlightReader


@pytest.fixture(scope="module")
def aircraft(station: Station, intruder_flight: Path):
    host, _, port = station.udp.rpartition(":")
    a = Aircraft(intruder_flight, (host, int(port)), station.key_file).start()
    yield a
    a.stop()


@pytest.fixture(scope="module")
def page(browser, station: Station):
    ctx = browser.new_context(viewport={"width": 1600, "height": 1000})
    p = ctx.new_page()
    errors: list[str] = []
    p.on("pageerror", lambda e: errors.append(str(e)))
    yield p
    ctx.close()
    assert errors == []


def _last_ack(page) -> str:
    page.wait_for_function(
        "() => { const li = document.querySelector('#cmd-log li'); return li && !li.classList.contains('ack-wait'); }",
        timeout=20_000)
    return page.locator("#cmd-log li").first.inner_text()


def test_offset_field_takes_the_aircraft_limit_and_sends_nothing_invalid(page, station: Station, aircraft: Aircraft,
                                                                         intruder_flight: Path) -> None:
    limit = max_cross_follow(FlightReader(intruder_flight).camera, 1.0)
    page.goto(station.base + "/")
    page.wait_for_function("() => document.getElementById('vehicle-online').textContent === 'online'", timeout=40_000)
    page.wait_for_function("() => document.getElementById('offset-range').textContent.includes('≤')", timeout=20_000)
    assert f"≤ {limit:.3f} m" in page.locator("#offset-range").inner_text()
    assert float(page.locator("#offset-m").get_attribute("max")) == pytest.approx(limit, abs=1e-4)
    # the live image fills its panel at the screen's pixel density (not a small bitmap stretched by CSS)
    page.wait_for_function("() => document.getElementById('live-canvas').dataset.image", timeout=20_000)
    fit = page.evaluate("""() => { const c = document.getElementById('live-canvas'), w = c.parentElement;
        const r = c.getBoundingClientRect(), b = w.getBoundingClientRect();
        return {cw: r.width, ch: r.height, bw: b.width, bh: b.height, px: c.width, dpr: devicePixelRatio}; }""")
    assert min(abs(fit["cw"] - fit["bw"]), abs(fit["ch"] - fit["bh"])) <= 2, fit
    assert fit["px"] == pytest.approx(fit["cw"] * fit["dpr"], abs=2), fit
    for value, words in (("", "Enter an offset"), (f"{limit + 0.1:.3f}", f"≤ {limit:.3f} m"), ("-0.05", "right of the pipe")):
        page.fill("#offset-m", value)
        page.click("#cmd-offset")
        assert words in page.locator("#cmd-error").inner_text()
    shot(page, "item5-offset-refused.png", clip=page.locator("#vehicle-panel").bounding_box(), timeout=90_000)
    assert not [c for c in aircraft.commands if c[0] == "set_offset"]  # nothing was sent
    page.fill("#offset-m", f"{limit / 2:.3f}")
    page.click("#cmd-offset")
    assert "ack: accepted" in _last_ack(page)
    assert aircraft.commands[-1] == ("set_offset", {"offset_m": pytest.approx(round(limit / 2, 3))})
    assert page.locator("#cmd-error").is_hidden()


def test_a_rejection_shows_its_reason(page, aircraft: Aircraft) -> None:
    aircraft.at_end_of_pipe()
    page.click("#cmd-resume")
    text = _last_ack(page)
    assert "ack: rejected" in text and "end of the pipeline reached: nothing to resume" in text
    assert page.locator("#cmd-log li .ack-reason").first.is_visible()
    shot(page, "item5-rejection-reason.png", clip=page.locator("#vehicle-panel").bounding_box(), timeout=90_000)


def test_l_loiters_and_rtl_needs_confirmation(page, aircraft: Aircraft) -> None:
    page.locator("body").click(position={"x": 5, "y": 300})  # nothing focused that takes keys
    n = len(aircraft.commands)
    page.keyboard.press("l")
    assert "ack: accepted" in _last_ack(page) and aircraft.commands[n][0] == "loiter"
    page.click("#cmd-rtl")  # unconfirmed: nothing sent, and the button returns to RTL after 5 s
    shot(page, "item5-rtl-confirm.png", clip=page.locator("#vehicle-panel").bounding_box(), timeout=90_000)
    page.wait_for_function("() => document.getElementById('cmd-rtl').textContent === 'RTL'", timeout=15_000)
    assert page.locator("#cmd-error").is_hidden()
    page.click("#cmd-rtl")
    assert page.locator("#cmd-rtl").inner_text() == "Confirm RTL"
    assert "Press RTL again" in page.locator("#cmd-error").inner_text()
    assert [c[0] for c in aircraft.commands[n + 1:]] == []  # not sent yet
    page.click("#cmd-rtl")
    assert "returning to launch" in _last_ack(page)
    assert [c[0] for c in aircraft.commands[n + 1:]] == ["rtl"]
    assert page.locator("#cmd-rtl").inner_text() == "RTL"
    page.wait_for_function("() => document.getElementById('nav-state').textContent === 'rtl'", timeout=10_000)
    assert page.locator("#vehicle-online").inner_text() == "online"  # frames still arrive: online, not stale
    assert page.locator("#live-stale").is_hidden()


def test_offline_vehicle_shows_no_live_figures(page, aircraft: Aircraft) -> None:
    aircraft.stop()
    page.wait_for_function("() => document.getElementById('vehicle-online').textContent.startsWith('offline')",
                           timeout=20_000)
    assert page.locator("#link-fps").inner_text() == "—"
    page.wait_for_selector("#live-stale:not([hidden])", timeout=10_000)
    assert "vehicle offline" in page.locator("#live-stale").inner_text()
    assert page.locator("#cmd-loiter").is_disabled()
    shot(page, "item5-offline.png", timeout=90_000)


def test_a_replay_shows_as_replay_with_commands_disabled(page, station: Station, intruder_flight: Path) -> None:
    import subprocess

    proc = subprocess.Popen(replay_argv(station, intruder_flight, 3.0), stdout=subprocess.DEVNULL,  # noqa: S603
                            stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        wait_until(lambda: page.locator("#tm-mode").inner_text() == "REPLAY", 60, what="REPLAY mode")
        page.wait_for_function("() => document.getElementById('vehicle-online').textContent === 'online'",
                               timeout=20_000)
        assert page.locator("#tm-armed").inner_text() == "n/a (replay)"
        for sel in ("#cmd-loiter", "#cmd-resume", "#cmd-rtl", "#cmd-offset"):
            assert page.locator(sel).is_disabled(), sel
        assert re.search(r"a replay: there is no aircraft to command", page.locator("#cmd-why").inner_text())
        shot(page, "item5-replay.png", clip=page.locator("#vehicle-panel").bounding_box(), timeout=90_000)
    finally:
        stop_process(proc)
