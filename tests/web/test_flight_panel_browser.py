"""Issue 20 item 9: the flight panel. Attitude indicator (roll/pitch from the aircraft's telemetry),
flight time, battery-remaining estimate, link signal, and an overview of every vehicle (one flying
on the real link, one known from an earlier flight) from which a vehicle is selected."""

from __future__ import annotations

import math
import re
import time
from pathlib import Path

import pytest
from aircraft import PITCH_RAD, ROLL_RAD, Aircraft
from seed_alerts import station_db_url
from sqlalchemy import create_engine
from sqlalchemy.orm import Session
from webharness import Station, shot

from gcs.db.models import Vehicle


@pytest.fixture(scope="module")
def flying(station: Station, intruder_flight: Path):
    engine = create_engine(station_db_url(station.data_dir))
    with Session(engine) as s:  # a vehicle of an earlier flight: offline
        s.add(Vehicle(id="uav2", first_seen=time.time() - 7200, last_seen=time.time() - 3600,
                      last_telemetry={"mode": "LAND", "armed": False, "battery_pct": 31}))
        s.commit()
    engine.dispose()
    host, _, port = station.udp.rpartition(":")
    a = Aircraft(intruder_flight, (host, int(port)), station.key_file).start()
    yield a
    a.stop()


def test_flight_panel_and_vehicle_overview(browser, station: Station, flying: Aircraft) -> None:
    ctx = browser.new_context(viewport={"width": 1600, "height": 1100})
    page = ctx.new_page()
    try:
        page.goto(station.base + "/")
        page.wait_for_function("() => document.getElementById('vehicle-online').textContent === 'online'",
                               timeout=40_000)
        page.wait_for_function("() => document.getElementById('fp-roll').textContent !== '—'", timeout=20_000)
        assert page.locator("#fp-roll").inner_text() == f"{math.degrees(ROLL_RAD):.1f}°"
        assert page.locator("#fp-pitch").inner_text() == f"{math.degrees(PITCH_RAD):.1f}°"
        transform = page.locator("#fp-horizon").get_attribute("transform")
        assert transform.startswith(f"rotate({-math.degrees(ROLL_RAD):.4g}"[:12])
        page.wait_for_function("() => /^\\d\\d:\\d\\d$/.test(document.getElementById('fp-flight-time').textContent)",
                               timeout=20_000)
        page.wait_for_function("() => document.getElementById('fp-signal').dataset.bars !== ''", timeout=30_000)
        assert int(page.locator("#fp-signal").get_attribute("data-bars")) >= 3  # loopback: no loss
        rows = page.locator("#fleet-body tr")
        page.wait_for_function("() => document.querySelectorAll('#fleet-body tr').length === 2", timeout=20_000)
        text = {rows.nth(i).get_attribute("data-vehicle"): rows.nth(i).inner_text() for i in range(2)}
        assert "online" in text["uav1"] and "offline" in text["uav2"] and "31 %" in text["uav2"]
        shot(page, "item9-flight-panel.png", clip=page.locator("#vehicle-panel").bounding_box(), timeout=90_000)
        # the battery estimate: a least-squares drain rate over the last minutes, to the 20 % reserve
        left = page.evaluate("""() => import('/ui/js/flightpanel.js').then((m) => [
            m.batteryMinutesLeft([[0, 80], [60e3, 79], [120e3, 78]]),
            m.batteryMinutesLeft([[0, 80], [120e3, 80], [240e3, 80]]),
            m.batteryMinutesLeft([[0, 80], [10e3, 79]])])""")
        assert left[0] == pytest.approx(58.0) and left[1] is None and left[2] is None
        page.locator("#fleet-body tr[data-vehicle=uav2]").click()
        page.wait_for_function("() => document.getElementById('vehicle-select').value === 'uav2'", timeout=5_000)
        assert re.match(r"offline", page.locator("#vehicle-online").inner_text())
    finally:
        ctx.close()
