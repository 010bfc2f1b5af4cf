"""Helpers of the course-map browser test and benchmark (issue #16): an aircraft with a home
position sending telemetry over the real link, the marker-lag computation, route files, and the
synthetic "large picture" (50 km of route, 10 k track points, 1 k alerts) with the in-page
pan/zoom frame-time probe."""

from __future__ import annotations

import json
import math
import threading
import time
import urllib.request

import numpy as np
from webharness import Station

HOME = {"lat": 53.5503, "lon": 9.9930, "alt": 10.0}


class GeoSender:
    """An aircraft with a home position flying east at ~10 m/s (metadata only, 5 Hz), over the link."""

    def __init__(self, station: Station) -> None:
        from onboard.link import LinkConfig, LinkSender, StreamSettings
        from onboard.link.auth import load_key_file

        key = load_key_file(station.key_file)
        host, port = station.udp.rsplit(":", 1)
        self.link = LinkSender(LinkConfig(gcs=(host, int(port)), settings=StreamSettings(rgb=False, depth=False)),
                               key=key).start()
        self.sent: list[tuple[float, float, float]] = []  # (wall time, lat, lon)
        self.stop = threading.Event()

    def run(self, seconds: float) -> None:
        from onboard.sources.base import Frame

        t0 = time.time()
        i = 0
        while not self.stop.is_set() and time.time() - t0 < seconds:
            east = 10.0 * (time.time() - t0)
            lat = HOME["lat"]
            lon = HOME["lon"] + east / (111_320.0 * math.cos(math.radians(lat)))
            tel = {"mode": "AUTO", "armed": True, "lat": round(lat, 7), "lon": round(lon, 7), "heading_deg": 90.0,
                   "local_ned": [0.0, round(east, 3), -30.0], "altitude_m": 30.0, "home": HOME}
            frame = Frame(i, time.time(), np.zeros((2, 2), np.uint16), None, None)
            self.sent.append((time.time(), round(lat, 7), round(lon, 7)))
            self.link.submit(frame, telemetry=tel, t_sensor=time.time())
            i += 1
            time.sleep(0.2)

    def close(self) -> None:
        self.link.close(0.5)


def marker_lag_ms(sent: list[tuple[float, float, float]], updates: list[dict]) -> list[float]:
    """Per marker update, browser time minus the time its position left the aircraft, ms."""
    when = {(lat, lon): t for t, lat, lon in sent}
    out = []
    for u in updates:
        t = when.get((round(u["lat"], 7), round(u["lng"], 7)))
        if t is not None:
            out.append(u["t"] - t * 1000.0)
    return out


def post_route(station: Station, body: bytes, filename: str, content_type: str) -> dict:
    boundary = "----pipewatchmaptest"
    data = (f"--{boundary}\r\nContent-Disposition: form-data; name=\"file\"; filename=\"{filename}\"\r\n"
            f"Content-Type: {content_type}\r\n\r\n").encode() + body + f"\r\n--{boundary}--\r\n".encode()
    req = urllib.request.Request(station.base + "/api/v1/routes", data=data, method="POST",  # noqa: S310
                                 headers={"Content-Type": f"multipart/form-data; boundary={boundary}"})
    with urllib.request.urlopen(req, timeout=10) as r:  # noqa: S310 - loopback
        return json.loads(r.read())


def route_files() -> tuple[bytes, bytes]:
    lat, lon = HOME["lat"], HOME["lon"]
    line = [[lon + 0.0005 * i, lat + 0.0002 * math.sin(i / 2)] for i in range(12)]
    geojson = json.dumps({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {
        "name": "test line A", "row_width_m": 20}, "geometry": {"type": "LineString", "coordinates": line}}]}).encode()
    coords = " ".join(f"{x + 0.0003:.7f},{y - 0.001:.7f},0" for x, y in line)
    kml = (f'<?xml version="1.0" encoding="UTF-8"?><kml xmlns="http://www.opengis.net/kml/2.2"><Document>'
           f"<Placemark><name>test line B</name><LineString><coordinates>{coords}</coordinates></LineString>"
           f"</Placemark></Document></kml>").encode()
    return geojson, kml



def long_route_geojson(length_m: float = 50_000.0, step_m: float = 10.0) -> bytes:
    """A meandering route ``length_m`` long (vertices every ``step_m``) starting at HOME, heading east."""
    n = int(length_m / step_m) + 1
    s = np.arange(n) * step_m
    heading = 0.5 * np.sin(s / 3000.0)  # rad off east, a gentle meander
    east = np.concatenate([[0.0], np.cumsum(np.cos(heading[1:]) * step_m)])
    north = np.concatenate([[0.0], np.cumsum(np.sin(heading[1:]) * step_m)])
    lat = HOME["lat"] + north / 111_320.0
    lon = HOME["lon"] + east / (111_320.0 * math.cos(math.radians(HOME["lat"])))
    coords = np.round(np.stack([lon, lat], 1), 7).tolist()
    return json.dumps({"type": "Feature", "properties": {"name": "50 km test route", "row_width_m": 20},
                       "geometry": {"type": "LineString", "coordinates": coords}}).encode()


#: in-page: 10 k track points along the route's first vertices' direction and 1 k alerts spread
#: over its length, handed to the map's public setters (the same ones the live data goes through)
LOAD_LARGE_PICTURE = """(route) => {
  const m = window.gcs.map;
  const line = route.geometry.coordinates;
  const track = [];
  for (let i = 0; i < 10000; i++) {
    const c = line[Math.floor(i * (line.length - 1) / 9999)];
    track.push([c[1] + 0.0001 * Math.sin(i / 7), c[0]]);
  }
  m.frozen = true;
  m.setTrack(track);
  const statuses = ['new', 'acknowledged', 'dismissed', 'resolved'];
  const alerts = [];
  for (let i = 0; i < 1000; i++) {
    const c = line[Math.floor(i * (line.length - 1) / 999)];
    alerts.push({id: 100000 + i, class: 'excavator', status: statuses[i % 4], first_seen: null,
                 position: {lat: c[1] + 0.0002, lon: c[0]}});
  }
  m.drawAlerts(alerts);
  m.fit();
  return [track.length, m.markers.size, Number(m.el.dataset.routes)];
}"""

#: in-page: scripted pans and zooms, one per animation frame; returns the requestAnimationFrame
#: deltas (ms) while they run: the frame time an operator sees when dragging / wheeling
PAN_ZOOM_FRAME_TIMES = """async ([pans, zooms]) => {
  const m = window.gcs.map.map;
  const frame = () => new Promise((r) => requestAnimationFrame(r));
  await frame();
  const deltas = [];
  let last = await frame();
  const step = async (op) => { op(); const t = await frame(); deltas.push(t - last); last = t; };
  for (let i = 0; i < pans; i++) await step(() => m.panBy([i % 2 ? 140 : -120, (i >> 1) % 2 ? 70 : -60], {animate: false}));
  const z0 = m.getZoom();
  for (let i = 0; i < zooms; i++) await step(() => m.setZoom(z0 + ((i % 4) < 2 ? 1 : -1) * ((i % 2) + 1) * 0.5, {animate: false}));
  m.setZoom(z0, {animate: false});
  return deltas;
}"""


def frame_stats(deltas: list[float]) -> dict[str, float]:
    d = np.asarray(deltas, dtype=np.float64)
    return {"frames": int(d.size), "median_ms": float(np.median(d)), "p95_ms": float(np.percentile(d, 95)),
            "max_ms": float(d.max())}
