"""The dashboard's course map (issue #16) in headless Chromium against a real ground station
with an offline MBTiles basemap (generated here with OpenCV) and no online tile URL.

In order: the page loads with nothing from outside -> a replayed rig flight (local NED, no home)
shows on the local metric grid, its alert marker opens the snapshot -> an aircraft with a home
position flies on the offline tiles and the marker follows it (latency printed) -> routes from a
GeoJSON and a KML file appear -> the flight history view replays the track -> every request
went to the ground station itself.
"""

from __future__ import annotations

import json
import subprocess
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from maphelpers import (
    HOME,
    LOAD_LARGE_PICTURE,
    PAN_ZOOM_FRAME_TIMES,
    GeoSender,
    frame_stats,
    long_route_geojson,
    marker_lag_ms,
    post_route,
    route_files,
)
from mbtiles import make_mbtiles
from webharness import SCREENSHOTS, Station, replay_argv, start_station, stop_process, wait_until

pytestmark = pytest.mark.slow

TILES_LOADED = "() => document.querySelectorAll('#map-view img.leaflet-tile-loaded').length"
DIAG = """() => { const m = window.gcs.map; const out = {z: m.map.getZoom(), c: m.map.getCenter()};
  for (const k of ['routeLines', 'coverageLayer', 'pipeline', 'alertLayer']) { out[k] = [];
    m[k].eachLayer((l) => out[k].push(l.getBounds ? l.getBounds().toBBoxString() : l.getLatLng().toString())); }
  out.track = m.trackLine.getLatLngs().length ? m.trackLine.getBounds().toBBoxString() : null;
  out.uav = m.uav && m.uav.latlng.toString(); out.home = m.home; return JSON.stringify(out).slice(0, 3000); }"""
SHOTS = Path(__file__).resolve().parents[2] / "var" / "shots"


@pytest.fixture(scope="module")
def station(tmp_path_factory: pytest.TempPathFactory):
    tmp = tmp_path_factory.mktemp("gcs-map")
    archive = make_mbtiles(tmp / "basemap.mbtiles", HOME["lon"], HOME["lat"], zooms=range(13, 18))
    # no 3D view: its software-WebGL canvas would compete with the map for the CPU
    st = start_station(tmp, env={"GCS_MAP__MBTILES": str(archive), "GCS_VIZ3D": "off"})
    yield st
    st.group.stop()


def map_state(page) -> dict:
    return page.evaluate("() => ({...document.getElementById('map-view').dataset})")


def map_shot(page, name: str) -> None:
    SHOTS.mkdir(parents=True, exist_ok=True)
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    box = page.locator("#map-panel").bounding_box()
    for d in (SHOTS, SCREENSHOTS):
        page.screenshot(path=str(d / name), clip=box, animations="disabled", timeout=90_000)


def test_1_map_loads_with_a_scale_bar_and_nothing_from_outside(page_and_log, station: Station) -> None:
    page, log = page_and_log
    page.goto(station.base + "/")
    page.wait_for_selector("#map-view .leaflet-control-scale-line", timeout=20_000)
    assert page.locator("#map-follow").count() == 1
    assert page.locator("#map-cursor").count() == 1
    assert "offline tiles" in page.locator("#map-frame").inner_text()
    assert log.errors() == [] and log.external() == []


def test_2_rig_flight_on_the_local_grid_and_alert_snapshot(page_and_log, station: Station, intruder_flight) -> None:
    page, log = page_and_log
    proc = subprocess.Popen(replay_argv(station, intruder_flight, 2.0), stdout=subprocess.DEVNULL,  # noqa: S603
                            stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        page.wait_for_function("() => document.getElementById('map-view').dataset.mode === 'local'", timeout=60_000)
        page.wait_for_function("() => Number(document.getElementById('map-view').dataset.alerts || 0) >= 1",
                               timeout=90_000)
        proc.wait(120)
    finally:
        stop_process(proc)
    assert "local NED" in page.locator("#map-frame").inner_text()
    assert int(map_state(page)["trackPoints"]) >= 5
    assert page.locator("#map-view .leaflet-control-scale-line").inner_text().strip().endswith(("m", "cm", "km"))
    page.evaluate("() => window.gcs.map.fit()")
    alert_id = page.evaluate("() => [...window.gcs.map.markers.keys()][0]")
    # click the marker where it is drawn on the canvas
    x, y = page.evaluate(f"""() => {{ const m = window.gcs.map; const mk = m.markers.get('{alert_id}');
        const p = m.map.latLngToContainerPoint(mk.getLatLng()); const r = m.el.getBoundingClientRect();
        return [r.left + p.x, r.top + p.y]; }}""")
    page.mouse.click(x, y)
    page.wait_for_selector(".leaflet-popup .map-pop img", timeout=10_000)
    page.wait_for_function("() => { const i = document.querySelector('.leaflet-popup .map-pop img');"
                           " return i && i.complete && i.naturalWidth > 0; }", timeout=10_000)
    src = page.locator(".leaflet-popup .map-pop img").get_attribute("src")
    assert src.startswith(f"/api/v1/alerts/{alert_id}/")
    time.sleep(0.3)
    map_shot(page, "map-local-grid-alert.png")
    page.click(".leaflet-popup .map-pop-open")
    page.locator("#alert-dialog").wait_for(state="visible", timeout=5_000)
    page.keyboard.press("Escape")
    assert log.errors() == []


def test_3_aircraft_moves_on_offline_tiles(page_and_log, station: Station) -> None:
    page, log = page_and_log
    sender = GeoSender(station)
    th = threading.Thread(target=sender.run, args=(20.0,), daemon=True)
    th.start()
    try:
        page.wait_for_function("() => document.getElementById('map-view').dataset.mode === 'geo'", timeout=30_000)
        page.click("#map-follow")
        wait_until(lambda: page.evaluate(TILES_LOADED) >= 4, 20, what="offline tiles on the map "
                   + page.evaluate(DIAG))
        first = wait_until(lambda: map_state(page).get("uav"), 10, what="the aircraft on the map")
        wait_until(lambda: (u := map_state(page).get("uav")) and u != first, 10, what="the aircraft to move")
        time.sleep(3.0)
        map_shot(page, "map-offline-tiles-aircraft.png")
    finally:
        sender.stop.set()
        th.join(5)
        sender.close()
    tiles = page.evaluate("() => [...document.querySelectorAll('#map-view img.leaflet-tile-loaded')]"
                          ".map(i => [i.src, i.naturalWidth])")
    assert tiles and all(src.startswith(station.base + "/api/v1/tiles/") and w == 256 for src, w in tiles)
    lag = marker_lag_ms(sender.sent, page.evaluate("() => window.__gcsMapUpdates"))
    assert lag, "no marker update matched a sent position"
    print(f"map marker behind the aircraft: median {np.median(lag):.0f} ms, p95 {np.percentile(lag, 95):.0f} ms, "
          f"max {max(lag):.0f} ms over {len(lag)} updates (target <= 1000 ms)")
    assert max(lag) < 5000  # it follows at all; the <= 1 s target is reported by bench/bench_map.py
    assert log.errors() == []


def test_4_routes_from_geojson_and_kml_appear(page_and_log, station: Station) -> None:
    page, log = page_and_log
    station.get("/api/v1/routes")  # the routes API answers (an HTTP error fails the test)
    geojson, kml = route_files()
    post_route(station, geojson, "a.geojson", "application/geo+json")
    post_route(station, kml, "b.kml", "application/vnd.google-earth.kml+xml")
    page.evaluate("() => window.gcs.map.loadRoutes()")
    page.wait_for_function("() => Number(document.getElementById('map-view').dataset.routes || 0) >= 2",
                           timeout=10_000)
    page.evaluate("() => window.gcs.map.fit()")
    time.sleep(0.5)
    map_shot(page, "map-routes.png")
    page.screenshot(path=str(SHOTS / "dashboard-with-map.png"), animations="disabled", timeout=90_000)
    assert log.errors() == []


def test_5_history_view_replays_a_flight(page_and_log, station: Station) -> None:
    page, log = page_and_log
    flights = station.get("/api/v1/flights")["items"]
    assert flights
    fid = flights[-1]["id"]
    station.get(f"/api/v1/flights/{fid}/track.geojson")  # the stored track answers (an HTTP error fails the test)
    page.focus("#map-flight")
    page.wait_for_function(f"() => [...document.getElementById('map-flight').options].some(o => o.value === '{fid}')",
                           timeout=10_000)
    page.select_option("#map-flight", str(fid))
    page.wait_for_function(f"() => document.getElementById('map-view').dataset.history === '{fid}'", timeout=10_000)
    assert page.locator("#map-history").is_visible()
    full = int(map_state(page)["trackPoints"])
    lo = float(page.get_attribute("#map-time", "min"))
    hi = float(page.get_attribute("#map-time", "max"))
    page.evaluate(f"() => window.gcs.flightHistory.show({(lo + hi) / 2})")
    half = int(map_state(page)["trackPoints"])
    assert 0 < half < full
    time.sleep(0.3)
    map_shot(page, "map-history.png")
    page.select_option("#map-flight", "")
    page.locator("#map-history").wait_for(state="hidden", timeout=5_000)
    assert log.errors() == []


def test_6_a_large_picture_stays_interactive(page_and_log, station: Station) -> None:
    """50 km of route, 10 k track points, 1 k alerts: pan/zoom frame times are printed (the
    <= 50 ms target is bench/bench_map.py's); here only: every frame within a second."""
    page, log = page_and_log
    page.select_option("#map-flight", "")
    route = long_route_geojson()
    post_route(station, route, "long.geojson", "application/geo+json")
    page.evaluate("() => window.gcs.map.loadRoutes()")
    page.wait_for_function("() => Number(document.getElementById('map-view').dataset.routes || 0) >= 3", timeout=20_000)
    n_track, n_alerts, _ = page.evaluate(LOAD_LARGE_PICTURE, json.loads(route))
    assert (n_track, n_alerts) == (10_000, 1000)
    stats = frame_stats(page.evaluate(PAN_ZOOM_FRAME_TIMES, [30, 16]))
    print("pan/zoom frame time with 50 km route, 10 k track points, 1 k alerts: "
          + ", ".join(f"{k} {v:.1f}" for k, v in stats.items()))
    page.evaluate("() => window.gcs.map.fit()")
    time.sleep(0.5)
    map_shot(page, "map-large-picture.png")
    assert stats["max_ms"] < 1000
    assert log.errors() == []


def test_7_every_request_went_to_the_ground_station(page_and_log, station: Station) -> None:
    _, log = page_and_log
    assert log.requests
    foreign = [u for u in log.requests if not u.startswith((station.base + "/", "data:", "blob:"))]
    assert foreign == []
