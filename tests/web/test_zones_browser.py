"""Permitted-works zones on the dashboard's course map (issue #17 item 4) in headless Chromium
against a real ``python -m gcs serve`` with logins on and an offline MBTiles basemap.

In order: an operator imports a GeoJSON file (active, expired, not-yet-valid zones) and sees
them styled and with their validity in the tooltip -> a file the API refuses gives a one-line
error -> a zone drawn by clicks (double-click closes) is stored where it was clicked, and Esc
cancels a drawing -> a viewer sees the zones but no draw/import controls and no delete button
-> the operator deletes a zone from its pop-up -> on the local grid (no home) a zone drawn and
closed with Finish is stored in local NED. Every wait is on a condition.
"""

from __future__ import annotations

import json
import time
import urllib.request
from pathlib import Path
from typing import Any

import pytest
from maphelpers import HOME
from mbtiles import make_mbtiles
from webharness import Station, start_station

pytestmark = pytest.mark.slow

PASSWORDS = {"vera": "viewer-pass-0001", "otto": "operator-pass-01"}
SHOTS = Path(__file__).resolve().parents[2] / "var" / "shots"
DAY = 86400.0
MAP = "document.getElementById('map-view').dataset"


def _call(st: Station, method: str, path: str, token: str, body: dict[str, Any] | None = None) -> Any:
    req = urllib.request.Request(st.base + path, method=method,  # noqa: S310 - loopback
                                 data=None if body is None else json.dumps(body).encode(),
                                 headers={"Authorization": f"Bearer {token}", "Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=60) as r:  # noqa: S310 - loopback; password hashing on a busy CI
        return json.loads(r.read())


def _admin(st: Station) -> str:
    return (st.data_dir / "api-token").read_text().split()[0]


@pytest.fixture(scope="module")
def station(tmp_path_factory: pytest.TempPathFactory):
    tmp = tmp_path_factory.mktemp("gcs-zones")
    archive = make_mbtiles(tmp / "basemap.mbtiles", HOME["lon"], HOME["lat"], zooms=range(15, 18))
    st = start_station(tmp, env={"GCS_MAP__MBTILES": str(archive), "GCS_VIZ3D": "off"}, open_auth=False)
    admin = _admin(st)
    for name, role in (("vera", "viewer"), ("otto", "operator")):
        _call(st, "POST", "/api/v1/admin/users", admin, {"username": name, "role": role, "password": PASSWORDS[name]})
    yield st
    st.group.stop()


def _zones(st: Station, deleted: bool = False) -> list[dict[str, Any]]:
    q = "?include_deleted=true" if deleted else ""
    return _call(st, "GET", "/api/v1/zones" + q, _admin(st))


def _login(browser: Any, st: Station, name: str) -> tuple[Any, Any, list[str]]:
    ctx = browser.new_context(viewport={"width": 1920, "height": 1080})
    page = ctx.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(st.base + "/")
    page.wait_for_selector("form[action='/login']", timeout=60_000)
    page.fill("#u", name)
    page.fill("#p", PASSWORDS[name])
    page.click("button[type=submit]")
    page.wait_for_function(f"() => {MAP}.zoneRole && {MAP}.zoneRole !== 'unknown'", timeout=60_000)
    page.wait_for_selector("#map-view .leaflet-control-scale-line", timeout=60_000)
    # the area of the test zones, close enough to click corners
    page.evaluate(f"() => window.gcs.map.map.setView([{HOME['lat']}, {HOME['lon']}], 16, {{animate: false}})")
    return ctx, page, errors


@pytest.fixture(scope="module")
def operator(browser: Any, station: Station):
    ctx, page, errors = _login(browser, station, "otto")
    yield page, errors
    ctx.close()


def _square(lon: float, lat: float, half: float) -> list[list[float]]:
    return [[lon - half, lat - half], [lon + half, lat - half], [lon + half, lat + half], [lon - half, lat + half],
            [lon - half, lat - half]]


def _zone_file(tmp: Path) -> Path:
    now = time.time()
    lon, lat = HOME["lon"], HOME["lat"]
    iso = lambda t: time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(t))  # noqa: E731
    feats = [
        ({"name": "permit A", "note": "ACME Civil, permit 2026-114", "valid_from": iso(now - DAY),
          "valid_to": iso(now + DAY)}, {"type": "Polygon", "coordinates": [_square(lon - 0.002, lat, 0.0006)]}),
        ({"name": "permit old", "note": "finished works", "valid_from": iso(now - 3 * DAY), "valid_to": iso(now - DAY)},
         {"type": "MultiPolygon", "coordinates": [[_square(lon + 0.002, lat, 0.0005)]]}),
        ({"name": "permit next week", "valid_from": iso(now + 7 * DAY)},
         {"type": "Polygon", "coordinates": [_square(lon, lat - 0.0022, 0.0004)]}),
        ({"name": "a line, not a zone"}, {"type": "LineString", "coordinates": [[lon, lat], [lon + 0.001, lat]]}),
    ]
    doc = {"type": "FeatureCollection", "features": [{"type": "Feature", "properties": p, "geometry": g}
                                                     for p, g in feats]}
    path = tmp / "permits.geojson"
    path.write_text(json.dumps(doc))
    return path


def _zone_state(page: Any, zone_id: int) -> dict[str, Any]:
    return page.evaluate(f"""() => {{ const s = window.gcs.map.zones.shapes.get('{zone_id}');
        return s && {{state: s.zoneState, dash: s.options.dashArray, hatched: s.options.fillColor instanceof CanvasPattern,
                     colour: s.options.color}}; }}""")


def test_1_imported_geojson_zones_appear_styled(operator: Any, station: Station, tmp_path: Path) -> None:
    page, errors = operator
    assert page.locator("#zone-tools").is_visible()
    page.set_input_files("#zone-import", str(_zone_file(tmp_path)))
    page.wait_for_function(f"() => {MAP}.zones === '3'", timeout=20_000)
    assert "3 zones imported" in page.locator("#zone-msg").inner_text()
    stored = {z["name"]: z for z in _zones(station)}
    assert set(stored) == {"permit A", "permit old", "permit next week"}
    assert stored["permit A"]["note"] == "ACME Civil, permit 2026-114" and stored["permit A"]["active"]
    assert page.evaluate(f"() => {MAP}.zonesActive") == "1"
    active = _zone_state(page, stored["permit A"]["id"])
    assert active["state"] == "active" and active["hatched"] and not active["dash"]
    for name, state in (("permit old", "expired"), ("permit next week", "future")):
        s = _zone_state(page, stored[name]["id"])
        assert s["state"] == state and s["dash"] and not s["hatched"], (name, s)
    # hover the active zone: name, note and its validity window in local time and UTC
    x, y = page.evaluate(f"""() => {{ const m = window.gcs.map; const s = m.zones.shapes.get('{stored["permit A"]["id"]}');
        const p = m.map.latLngToContainerPoint(s.getBounds().getCenter()); const r = m.el.getBoundingClientRect();
        return [r.left + p.x, r.top + p.y]; }}""")
    page.mouse.move(x, y)
    tip = page.locator(".leaflet-tooltip .zone-tip")
    tip.wait_for(state="visible", timeout=10_000)
    text = tip.inner_text()
    assert "permit A" in text and "ACME Civil, permit 2026-114" in text
    assert "local" in text and text.count("UTC") == 2, text
    page.mouse.move(5, 5)
    assert errors == []


def test_2_a_refused_file_gives_one_line(operator: Any, station: Station, tmp_path: Path) -> None:
    page, errors = operator
    bad = tmp_path / "open-ring.geojson"
    ring = _square(HOME["lon"], HOME["lat"], 0.001)[:-1]  # not closed: the API refuses it
    bad.write_text(json.dumps({"type": "Feature", "properties": {"name": "open ring"},
                               "geometry": {"type": "Polygon", "coordinates": [ring]}}))
    page.set_input_files("#zone-import", str(bad))
    page.wait_for_function("() => document.getElementById('zone-msg').classList.contains('zone-error')",
                           timeout=10_000)
    msg = page.locator("#zone-msg").inner_text()
    assert "open ring" in msg and "closed" in msg and "\n" not in msg, msg
    assert len(_zones(station)) == 3
    assert errors == []


def _map_point(page: Any, fx: float, fy: float) -> tuple[float, float]:
    """The page point at (fx, fy) map widths/heights from the map's centre."""
    box = page.locator("#map-view").bounding_box()
    # whole pixels: a mouse event's clientX/Y are, so the map sees exactly this point
    return round(box["x"] + box["width"] * (0.5 + fx)), round(box["y"] + box["height"] * (0.5 + fy))


def test_3_drawn_zone_is_stored_where_clicked_and_esc_cancels(operator: Any, station: Station) -> None:
    page, errors = operator
    page.click("#zone-details")  # the name / note / validity row, folded away by default
    page.fill("#zone-name", "drawn by test")
    page.fill("#zone-note", "trench, crew 7")
    page.click("#zone-draw")
    page.wait_for_function(f"() => {MAP}.drawing === 'true'")
    for fx, fy in ((-0.1, -0.25), (0.1, -0.25)):
        page.mouse.click(*_map_point(page, fx, fy))
    page.wait_for_function(f"() => {MAP}.zoneVertices === '2'")
    page.click("#zone-finish")  # two corners are not a zone: refused in the page, still drawing
    assert "at least 3 corners" in page.locator("#zone-msg").inner_text()
    assert page.evaluate(f"() => {MAP}.drawing") == "true"
    page.keyboard.press("Escape")
    page.wait_for_function(f"() => {MAP}.drawing === 'false'")
    assert len(_zones(station)) == 3

    corners = ((-0.15, -0.3), (0.2, -0.3), (0.25, 0.25), (-0.1, 0.25))
    page.click("#zone-draw")
    page.wait_for_function(f"() => {MAP}.drawing === 'true'")
    points = [_map_point(page, *c) for c in corners]
    want = page.evaluate("""(pts) => { const m = window.gcs.map.map; const r = m.getContainer().getBoundingClientRect();
        return pts.map(([x, y]) => { const ll = m.containerPointToLatLng([x - r.left, y - r.top]); return [ll.lng, ll.lat]; }); }""",
                         [list(p) for p in points])
    for p in points[:3]:
        page.mouse.click(*p)
    page.wait_for_function(f"() => {MAP}.zoneVertices === '3'")
    page.mouse.dblclick(*points[3])  # closes the polygon
    page.wait_for_function(f"() => {MAP}.zones === '4'", timeout=10_000)
    drawn = [z for z in _zones(station) if z["name"] == "drawn by test"]
    assert len(drawn) == 1 and drawn[0]["note"] == "trench, crew 7" and drawn[0]["frame"] == "wgs84"
    ring = drawn[0]["geometry"]["coordinates"][0]
    assert len(ring) == 5 and ring[0] == ring[-1]
    for got, exp in zip(ring[:4], want, strict=True):
        assert abs(got[0] - exp[0]) < 1e-5 and abs(got[1] - exp[1]) < 1e-5, (got, exp)  # < 1 px at zoom 16
    assert page.evaluate(f"() => {MAP}.drawing") == "false"
    assert "saved" in page.locator("#zone-msg").inner_text()
    SHOTS.mkdir(parents=True, exist_ok=True)
    page.evaluate("() => window.gcs.map.fit()")
    page.screenshot(path=str(SHOTS / "zones-map.png"), clip=page.locator("#map-panel").bounding_box(),
                    animations="disabled", timeout=90_000)
    assert errors == []


def test_4_a_viewer_sees_zones_but_no_controls(browser: Any, station: Station) -> None:
    ctx, page, errors = _login(browser, station, "vera")
    try:
        assert page.evaluate(f"() => {MAP}.zoneRole") == "viewer"
        page.wait_for_function(f"() => {MAP}.zones === '4'", timeout=10_000)
        assert page.locator("#zone-tools").is_hidden()
        assert not page.locator("#zone-draw").is_visible() and not page.locator("label[for=zone-import]").is_visible()
        zid = _zones(station)[0]["id"]
        assert page.evaluate(f"() => window.gcs.map.zones.openZone({zid})")
        page.wait_for_selector(f".leaflet-popup .zone-pop[data-zone-id='{zid}']", timeout=5_000)
        assert page.locator(".leaflet-popup .zone-delete").count() == 0
        assert errors == []
    finally:
        ctx.close()


def test_5_operator_deletes_a_zone_from_its_popup(operator: Any, station: Station) -> None:
    page, errors = operator
    zid = next(z["id"] for z in _zones(station) if z["name"] == "drawn by test")
    assert page.evaluate(f"() => window.gcs.map.zones.openZone({zid})")
    page.evaluate("() => window.gcs.map.zones.load()")  # the periodic reload leaves an open pop-up alone
    assert page.locator(f".leaflet-popup .zone-pop[data-zone-id='{zid}']").is_visible()
    page.click(f".leaflet-popup .zone-pop[data-zone-id='{zid}'] .zone-delete")
    page.wait_for_function(f"() => {MAP}.zones === '3'", timeout=10_000)
    assert zid not in {z["id"] for z in _zones(station)}
    gone = next(z for z in _zones(station, deleted=True) if z["id"] == zid)
    assert gone["deleted_at"] and f"zone #{zid} deleted" in page.locator("#zone-msg").inner_text()
    assert errors == []


def test_6_on_the_local_grid_a_drawn_zone_is_local_ned(operator: Any, station: Station) -> None:
    """No home position: the map is the local metric grid (lat = north, lng = east, m); a zone
    drawn there is stored as local NED [east, north] and WGS84 zones are not drawn on it."""
    page, errors = operator
    page.fill("#zone-name", "drawn on the grid")
    page.evaluate("() => window.gcs.map.build('local')")
    page.wait_for_function(f"() => {MAP}.mode === 'local' && {MAP}.zones === '0'")
    page.click("#zone-draw")
    page.wait_for_function(f"() => {MAP}.drawing === 'true'")
    points = [_map_point(page, *c) for c in ((-0.2, -0.2), (0.2, -0.2), (0.0, 0.2))]
    want = page.evaluate("""(pts) => { const m = window.gcs.map.map; const r = m.getContainer().getBoundingClientRect();
        return pts.map(([x, y]) => { const ll = m.containerPointToLatLng([x - r.left, y - r.top]); return [ll.lng, ll.lat]; }); }""",
                         [list(p) for p in points])
    for p in points:
        page.mouse.click(*p)
    page.wait_for_function(f"() => {MAP}.zoneVertices === '3'")
    page.click("#zone-finish")
    page.wait_for_function(f"() => {MAP}.zones === '1'", timeout=10_000)
    z = next(z for z in _zones(station) if z["name"] == "drawn on the grid")
    assert z["frame"] == "local_ned"
    ring = z["geometry"]["coordinates"][0]
    px_m = page.evaluate("() => 1 / 2 ** window.gcs.map.map.getZoom()")  # metres per pixel on the grid
    for got, exp in zip(ring[:3], want, strict=True):
        assert abs(got[0] - exp[0]) < 0.5 * px_m and abs(got[1] - exp[1]) < 0.5 * px_m, (got, exp, px_m)
    page.evaluate("() => window.gcs.map.build('geo')")
    page.wait_for_function(f"() => {MAP}.mode === 'geo' && {MAP}.zones === '3'")  # no home: NED zone not placeable
    assert errors == []
