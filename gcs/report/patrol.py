"""The patrol report of one flight (issue #16): HTML (Jinja2, autoescaped) and PDF (WeasyPrint).

Contents: the flight (vehicle, start, end, duration), the route patrolled (name, length, ROW
width), kilometres patrolled (the camera footprints' coverage of the route, :mod:`gcs.geo.coverage`,
the same numbers as ``GET /flights/{id}/coverage``) and the gaps, the distance flown, telemetry
(height, speed, battery, link quality), a map of the flight (:mod:`gcs.report.svgmap`) and the alerts
table with each alert's position, status and thumbnail (embedded as ``data:`` URIs).

The PDF engine gets the finished HTML and a URL fetcher that refuses everything except ``data:``
URIs: a report never reads a file or the network because of what an alert row says.
"""

from __future__ import annotations

import base64
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from sqlalchemy import Engine, func, select
from sqlalchemy.orm import Session

from gcs.db.models import Alert
from gcs.geo.coverage import Coverage
from gcs.geo.patrol import FlightNotFoundError, flight_coverage, track_points
from gcs.geo.store import enu_lines, route_lines
from gcs.report.svgmap import STATUS_COLOURS, flight_map_svg

__all__ = ["FlightNotFoundError", "PatrolReport", "build_report", "format_distance", "render_html", "render_pdf"]

TEMPLATES = Path(__file__).resolve().parent / "templates"
#: alerts listed (with thumbnails) in one report; past it the table says how many more there are (a
#: report must render in seconds: 500 thumbnails are ~5 MB of page)
MAX_REPORT_ALERTS = 500


@dataclass
class PatrolReport:
    """Everything the report shows (plain values; the template formats them)."""

    flight: dict[str, Any]
    route: dict[str, Any] | None
    coverage: Coverage
    telemetry: dict[str, Any]
    alerts: list[dict[str, Any]] = field(default_factory=list)
    alerts_total: int = 0
    map_svg: str = ""
    generated_at: str = ""


def _iso(t: float | None) -> str:
    return "" if t is None else time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime(t))


def _stat(values: list[float | None], fn: Any) -> float | None:
    v = [x for x in values if x is not None]
    return float(fn(v)) if v else None


def _telemetry_summary(pts: list[Any]) -> dict[str, Any]:
    geo = np.array([[p.lon, p.lat] for p in pts if p.lat is not None and p.lon is not None], dtype=np.float64)
    flown = 0.0
    if len(geo) >= 2:
        (en,), _ = enu_lines([geo])
        flown = float(np.sum(np.hypot(*np.diff(en, axis=0).T)))
    return {"points": len(pts), "flown_m": flown, "modes": sorted({p.mode for p in pts if p.mode}),
            "height_max_m": _stat([p.height_m for p in pts], max), "height_mean_m": _stat([p.height_m for p in pts],
                                                                                         np.mean),
            "speed_mean_mps": _stat([p.speed_mps for p in pts], np.mean),
            "battery_min_pct": _stat([p.battery_pct for p in pts], min),
            "link_q_min": _stat([p.link_q for p in pts], min)}


def _thumbnail_uri(settings: Any, rel: str | None) -> str | None:
    if not rel:
        return None
    from gcs.api.alerts import snapshot_file

    path = snapshot_file(settings, rel)
    if path is None or path.stat().st_size > 2 * 1024 * 1024:
        return None
    return "data:image/jpeg;base64," + base64.b64encode(path.read_bytes()).decode()


def _alert_rows(s: Session, settings: Any, flight_id: int) -> list[dict[str, Any]]:
    rows = s.execute(select(Alert).where(Alert.flight_id == flight_id).order_by(Alert.first_seen, Alert.id)
                     .limit(MAX_REPORT_ALERTS)).scalars()
    out = []
    for n, a in enumerate(rows, start=1):
        out.append({"n": n, "id": a.id, "class": a.class_name, "status": a.status, "first_seen": _iso(a.first_seen),
                    "lat": a.lat, "lon": a.lon, "score": a.score_max, "in_row": a.in_row,
                    "distance_m": a.distance_to_pipeline, "colour": STATUS_COLOURS.get(a.status, "#000"),
                    "thumbnail": _thumbnail_uri(settings, a.thumbnail_path or a.snapshot_path)})
    return out


def build_report(engine: Engine, settings: Any, flight_id: int, route_id: int | None = None) -> PatrolReport:
    """Collect the report of ``flight_id``; raises :class:`FlightNotFoundError` (or
    ``RouteNotFoundError`` for an explicit ``route_id`` that does not exist)."""
    with Session(engine, expire_on_commit=False) as s:
        flight, pts = track_points(s, flight_id)
        route, cov = flight_coverage(s, flight_id, route_id, settings.geo.coverage_step_m)
        alerts = _alert_rows(s, settings, flight_id)
        total = int(s.execute(select(func.count()).select_from(Alert).where(Alert.flight_id == flight_id)).scalar_one())
    end = max([flight.last_frame_at] + [p.t for p in pts[-1:]])
    finfo = {"id": flight.id, "vehicle_id": flight.vehicle_id, "key": flight.key, "start": _iso(flight.started_at),
             "end": _iso(end), "duration_s": max(0.0, end - flight.started_at), "frames": flight.frames}
    rinfo = None if route is None else {"id": route.id, "name": route.name, "length_m": route.length_m,
                                        "row_width_m": route.row_width_m, "diameter_m": route.diameter_m}
    track = np.array([[p.lon, p.lat] for p in pts if p.lat is not None and p.lon is not None],
                     dtype=np.float64).reshape(-1, 2)
    lines = route_lines(route) if route is not None else []
    stretches = [np.asarray(st["geometry"]["coordinates"], dtype=np.float64) for st in cov.stretches]
    svg = flight_map_svg(lines, route.row_width_m if route is not None else 0.0, track, stretches, alerts)
    return PatrolReport(finfo, rinfo, cov, _telemetry_summary(pts), alerts, total, svg,
                        time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime()))


def format_distance(m: float | None) -> str:
    """A distance for people: ``"12.345 km"`` from 1 km up, else ``"12.34 m"`` (a test rig's)."""
    if m is None:
        return "—"
    return f"{m / 1000:.3f} km" if abs(m) >= 1000 else f"{m:.2f} m"


def render_html(rep: PatrolReport) -> str:
    """The report as one self-contained HTML page (inline CSS, the SVG map, data: thumbnails)."""
    from jinja2 import Environment, FileSystemLoader, select_autoescape
    from markupsafe import Markup

    env = Environment(loader=FileSystemLoader(str(TEMPLATES)), autoescape=select_autoescape(["html", "j2"]),
                      trim_blocks=True, lstrip_blocks=True)
    env.filters["dist"] = format_distance
    cov = rep.coverage
    return env.get_template("patrol.html.j2").render(
        r=rep, cov=cov, map_svg=Markup(rep.map_svg),  # noqa: S704 - built by svgmap with every text escaped
        covered_pct=100.0 * cov.covered_m / cov.route_length_m if cov.route_length_m else 0.0)


def render_pdf(rep: PatrolReport) -> bytes:
    """The report as PDF (WeasyPrint, A4); its URL fetcher allows ``data:`` URIs only (module doc)."""
    from weasyprint import HTML
    from weasyprint.urls import URLFetcher

    fetcher = URLFetcher(allowed_protocols=("data",), allow_redirects=False, timeout=1)
    return HTML(string=render_html(rep), url_fetcher=fetcher, base_url=None).write_pdf()
