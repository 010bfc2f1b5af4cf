"""Dashboard map benchmark (issue #16): pan/zoom frame time with a large picture, and how far the
map's aircraft marker is behind the aircraft.

    .venv/bin/python bench/bench_map.py [--pans 60] [--zooms 24] [--seconds 20] [--cpu CORE]

A real ground station (``python -m gcs serve --open``, no 3D view) and the dashboard in headless
Chromium (/usr/bin/chromium via Playwright, software rendering, no GPU), 1600 x 1000 viewport.

1. **Frame time**: a 50 km route (5001 vertices, 20 m right-of-way) imported through
   ``POST /api/v1/routes``, 10 k track points and 1 k alerts handed to the map's setters; then
   ``--pans`` scripted pans and ``--zooms`` half/whole-level zooms, one per animation frame, and
   the ``requestAnimationFrame`` deltas while they run. Target: p95 <= 50 ms.
2. **Map behind the aircraft**: an aircraft with a home position sends telemetry at 5 Hz over the
   real UDP link for ``--seconds``; per marker move, the browser's wall clock minus the time that
   position was handed to the link sender. Target: <= 1 s (max).

The whole run (server, browser) is pinned to one core (``--cpu``, default the last allowed one;
what ``taskset -c N`` does) and the machine reference workload of ``bench_perception`` is timed
before and after, so a busy machine can be told from a slow map.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests" / "web"))
sys.path.insert(0, str(ROOT / "bench"))

log = logging.getLogger("bench_map")
TARGET_FRAME_MS = 50.0
TARGET_LAG_MS = 1000.0


def measure_frames(page, station, pans: int, zooms: int) -> dict[str, float]:
    from maphelpers import LOAD_LARGE_PICTURE, PAN_ZOOM_FRAME_TIMES, frame_stats, long_route_geojson, post_route

    route = long_route_geojson()
    post_route(station, route, "long.geojson", "application/geo+json")
    page.evaluate("() => window.gcs.map.ready.then(() => window.gcs.map.loadRoutes())")
    page.wait_for_function("() => Number(document.getElementById('map-view').dataset.routes || 0) >= 1",
                           timeout=30_000)
    page.evaluate(LOAD_LARGE_PICTURE, json.loads(route))
    page.evaluate(PAN_ZOOM_FRAME_TIMES, [6, 4])  # warm-up (JIT, tile canvases)
    deltas = page.evaluate(PAN_ZOOM_FRAME_TIMES, [pans, zooms])
    return {"all": frame_stats(deltas), "pans": frame_stats(deltas[:pans]), "zooms": frame_stats(deltas[pans:])}


def measure_lag(page, station, seconds: float) -> dict[str, float]:
    from maphelpers import GeoSender, marker_lag_ms

    page.evaluate("() => { window.gcs.map.frozen = false; window.__gcsMapUpdates.length = 0; }")
    sender = GeoSender(station)
    th = threading.Thread(target=sender.run, args=(seconds,), daemon=True)
    th.start()
    th.join(seconds + 10)
    time.sleep(1.0)
    sender.close()
    lag = np.asarray(marker_lag_ms(sender.sent, page.evaluate("() => window.__gcsMapUpdates")))
    if lag.size == 0:
        return {"updates": 0}
    return {"updates": int(lag.size), "sent": len(sender.sent), "median_ms": float(np.median(lag)),
            "p95_ms": float(np.percentile(lag, 95)), "max_ms": float(lag.max())}


def run(args: argparse.Namespace) -> int:
    from playwright.sync_api import sync_playwright
    from webharness import CHROMIUM, CHROMIUM_ARGS, start_station

    with tempfile.TemporaryDirectory(prefix="bench-map-") as tmp:
        station = start_station(Path(tmp), env={"GCS_VIZ3D": "off"})
        try:
            with sync_playwright() as p:
                browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
                page = browser.new_page(viewport={"width": 1600, "height": 1000})
                page.goto(station.base + "/")
                page.wait_for_selector("#map-view .leaflet-control-scale-line", timeout=30_000)
                lag = measure_lag(page, station, args.seconds)
                frames = measure_frames(page, station, args.pans, args.zooms)
                browser.close()
        finally:
            station.group.stop()
    print("== dashboard map: 50 km route, 10 k track points, 1 k alerts, 1600x1000, software rendering")
    for part, st in frames.items():
        print(f"  frame time, {part}: " + ", ".join(f"{k} {v:.1f}" for k, v in st.items()))
    ok = frames["all"]["p95_ms"] <= TARGET_FRAME_MS
    print(f"  target pan/zoom frame time p95 <= {TARGET_FRAME_MS:.0f} ms: {'met' if ok else 'MISSED'}")
    if lag.get("updates"):
        print("  marker behind the aircraft: " + ", ".join(f"{k} {v:.0f}" for k, v in lag.items())
              + f"  (target max <= {TARGET_LAG_MS:.0f} ms: {'met' if lag['max_ms'] <= TARGET_LAG_MS else 'MISSED'})")
    else:
        print("  marker behind the aircraft: no marker update matched a sent position (MISSED)")
    return 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pans", type=int, default=60)
    ap.add_argument("--zooms", type=int, default=24)
    ap.add_argument("--seconds", type=float, default=20.0)
    ap.add_argument("--cpu", type=int, default=None, help="core to pin to (default: the last allowed one)")
    args = ap.parse_args()
    logging.basicConfig(level=logging.WARNING)
    from bench_gcs import pin_to_one_core
    from bench_perception import machine_reference

    core = pin_to_one_core(args.cpu)
    before = machine_reference()
    rc = run(args)
    after = machine_reference()
    print(f"  pinned to core {core}; machine reference workload before {before:.2f} ms, after {after:.2f} ms")
    return rc


if __name__ == "__main__":
    os.environ.setdefault("PYTHONUNBUFFERED", "1")
    sys.exit(main())
