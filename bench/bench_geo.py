"""Geographic picture benchmark (issue #16): route import, coverage, patrol report.

    .venv/bin/python bench/bench_geo.py [--repeat R]

1. **Route import**: parse and validate a GeoJSON route of 50 km at 10 m spacing (5001 vertices)
   and one of 200 000 vertices (the import limit): ms.
2. **Coverage**: a 50 km route sampled at 1 m against 10 000 footprint discs (the issue's map
   sizes): ms per ``compute_coverage`` (what ``GET /flights/{id}/coverage`` spends).
3. **Report**: HTML and PDF (WeasyPrint) of a synthetic report with 1 000 alerts without
   thumbnails on a 50 km route and 10 000 track points: ms.

Median of ``--repeat`` runs; the machine reference workload of ``bench_perception`` is printed
beside the figures (a loaded machine shows there too). No target in the issue; the figures say
whether the API answers in interactive time.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pymap3d

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

LAT0, LON0 = 47.85, 12.12


def _lonlat(en: np.ndarray) -> np.ndarray:
    lat, lon, _ = pymap3d.enu2geodetic(en[:, 0], en[:, 1], np.zeros(len(en)), LAT0, LON0, 0.0)
    return np.column_stack([lon, lat])


def _timed(fn: Callable[[], Any], repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append((time.perf_counter() - t0) * 1e3)
    return statistics.median(times)


def _route(n: int, length_m: float) -> np.ndarray:
    s = np.linspace(0.0, length_m, n)
    return _lonlat(np.column_stack([200.0 * np.sin(s / 3000.0), s]))


def _report(route: np.ndarray, track: np.ndarray) -> Any:
    from gcs.geo.coverage import Footprints, compute_coverage
    from gcs.report.patrol import PatrolReport
    from gcs.report.svgmap import flight_map_svg

    fp = Footprints(np.arange(len(track), dtype=np.float64), track[:, 1], track[:, 0], np.full(len(track), 12.0))
    cov = compute_coverage([route], fp)
    idx = np.linspace(0, len(track) - 1, 1000).astype(int)
    alerts = [{"n": i + 1, "id": i + 1, "class": "car", "status": "new", "first_seen": "", "lat": float(track[j, 1]),
               "lon": float(track[j, 0]), "score": 0.9, "colour": "#d7301f", "thumbnail": None}
              for i, j in enumerate(idx)]
    stretches = [np.asarray(st["geometry"]["coordinates"]) for st in cov.stretches]
    svg = flight_map_svg([route], 20.0, track, stretches, alerts)
    flight = {"id": 1, "vehicle_id": "uav1", "key": "bench", "start": "", "end": "", "duration_s": 2000.0, "frames": 0}
    tel = {"points": len(track), "flown_m": 20_000.0, "modes": ["GUIDED"], "height_max_m": 50.0, "height_mean_m": 50.0,
           "speed_mean_mps": 10.0, "battery_min_pct": 40.0, "link_q_min": 60.0}
    return PatrolReport(flight, {"id": 1, "name": "bench", "length_m": 50_000.0, "row_width_m": 20.0,
                                 "diameter_m": 1.2}, cov, tel, alerts, len(alerts), svg, "")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    from bench_perception import machine_reference

    from gcs.geo.coverage import Footprints, compute_coverage
    from gcs.geo.formats import parse_route_file
    from gcs.report.patrol import render_html, render_pdf

    ref0 = machine_reference()
    route = _route(5001, 50_000.0)
    small = json.dumps({"type": "LineString", "coordinates": route.tolist()}).encode()
    big = json.dumps({"type": "LineString", "coordinates": _route(200_000, 50_000.0).tolist()}).encode()
    track = _lonlat(np.column_stack([200.0 * np.sin(np.linspace(0, 20_000, 10_000) / 3000.0) + 3.0,
                                     np.linspace(0, 20_000, 10_000)]))
    fp = Footprints(np.arange(10_000, dtype=np.float64), track[:, 1], track[:, 0], np.full(10_000, 12.0))
    rep = _report(route, track)
    out = {
        "import_50km_5001_vertices_ms": _timed(lambda: parse_route_file(small, "r.geojson"), a.repeat),
        "import_200000_vertices_ms": _timed(lambda: parse_route_file(big, "r.geojson"), a.repeat),
        "coverage_50km_10k_points_ms": _timed(lambda: compute_coverage([route], fp), a.repeat),
        "report_html_1000_alerts_ms": _timed(lambda: render_html(rep), a.repeat),
        "report_pdf_1000_alerts_ms": _timed(lambda: render_pdf(rep), 1),
        "covered_m": compute_coverage([route], fp).covered_m,
        "machine_reference_ms": [round(ref0, 1), round(machine_reference(), 1)],
    }
    print(json.dumps({k: round(v, 1) if isinstance(v, float) else v for k, v in out.items()}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
