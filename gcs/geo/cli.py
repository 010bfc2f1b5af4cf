"""``python -m gcs routes import|list|delete`` and ``python -m gcs report FLIGHT_ID --out FILE``.

Both open the ground station's database like the server (``--config``, ``GCS_*`` environment, or
``--data-dir`` / ``--database-url``), with or without a running server. A refused route file
prints its one-line reason (``gcs routes: FILE: reason``) and exits 1 with nothing stored.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
from pathlib import Path
from typing import Any

from sqlalchemy import Engine
from sqlalchemy.orm import Session

__all__ = ["report_main", "routes_main"]

log = logging.getLogger(__name__)


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--config", help="ground station JSON config file")
    p.add_argument("--data-dir", help="data directory (default ./var)")
    p.add_argument("--database-url", help="SQLAlchemy URL (default sqlite:///DATA_DIR/gcs.db)")


def _open(args: argparse.Namespace) -> tuple[Any, Engine]:
    from gcs.config import load_settings
    from gcs.db.engine import make_engine, upgrade

    settings = load_settings(args.config, data_dir=args.data_dir, database_url=args.database_url)
    settings.data_dir.mkdir(parents=True, exist_ok=True)
    engine = make_engine(settings.db_url, settings.db.busy_timeout_ms, settings.db.sqlite_synchronous)
    upgrade(engine)
    return settings, engine


def _routes_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m gcs routes", description="stored pipeline routes")
    sub = p.add_subparsers(dest="cmd", required=True)
    imp = sub.add_parser("import", help="import a route from a GeoJSON, KML, GPX or zipped shapefile")
    imp.add_argument("file", type=Path)
    imp.add_argument("--format", choices=["geojson", "kml", "gpx", "shp"], help="default: from the suffix")
    imp.add_argument("--name", help="route name (default: the file's, else the file name)")
    imp.add_argument("--diameter", type=float, help="pipe outer diameter, m (default: the mission's, full size)")
    imp.add_argument("--height", type=float, help="pipe axis above the ground, m (default: the mission's)")
    imp.add_argument("--row-width", type=float, help="right-of-way width, m (default: the mission's)")
    ms = sub.add_parser("mission", help="mission.json for flying a stored route from a home (local NED route)")
    ms.add_argument("route_id", type=int)
    ms.add_argument("--home", required=True, help="LAT,LON[,ALT] of the autopilot's home")
    ms.add_argument("--out", type=Path, required=True, help="mission.json to write (onboard --mission FILE)")
    ls = sub.add_parser("list", help="stored routes")
    rm = sub.add_parser("delete", help="delete a stored route")
    rm.add_argument("route_id", type=int)
    for q in (imp, ms, ls, rm):
        _common(q)
    return p


def _import(args: argparse.Namespace) -> int:
    from gcs.geo.formats import RouteFileError, RouteLimits, parse_route_file
    from gcs.geo.store import RouteParams, route_feature, save_route

    settings, engine = _open(args)
    limits = RouteLimits(settings.geo.max_upload_bytes, settings.geo.max_vertices)
    name = str(args.file)
    try:
        size = args.file.stat().st_size
        if size > limits.max_bytes:
            raise RouteFileError(name, f"file of {size} bytes is over the {limits.max_bytes}-byte limit")
        parsed = parse_route_file(args.file.read_bytes(), name, args.format, limits)
    except OSError as exc:
        raise RouteFileError(name, f"cannot read ({exc.strerror or exc})") from exc
    mission = None
    if settings.mission_file is not None:
        from onboard.mission import load_mission

        mission = load_mission(settings.mission_file)
    with Session(engine, expire_on_commit=False) as s:
        row = save_route(s, parsed, RouteParams(args.name, args.diameter, args.height, args.row_width),
                         args.file.name, "cli", mission)
        print(json.dumps(route_feature(row)["properties"]))
    return 0


def _write_mission(route: Any, home: str, out: Path) -> int:
    from gcs.geo.mission import mission_from_route

    try:
        vals = [float(x) for x in home.split(",")]
        where = (vals[0], vals[1], vals[2] if len(vals) > 2 else 0.0)
    except (ValueError, IndexError) as exc:
        raise ValueError(f"--home {home!r}: expected LAT,LON[,ALT]") from exc
    out.write_text(json.dumps(mission_from_route(route, where), indent=1))
    print(f"{out}: mission for route {route.id} from home {where[0]:.7f},{where[1]:.7f}")
    return 0


def routes_main(argv: list[str]) -> int:
    """``python -m gcs routes ...`` (module doc)."""
    from gcs.geo.formats import RouteFileError

    args = _routes_parser().parse_args(argv)
    try:
        if args.cmd == "import":
            return _import(args)
        _, engine = _open(args)
        from gcs.db.geo import Route
        from gcs.geo.store import list_routes, route_feature

        with Session(engine) as s:
            if args.cmd == "list":
                for r in list_routes(s):
                    print(json.dumps(route_feature(r)["properties"]))
                return 0
            row = s.get(Route, args.route_id)
            if row is None:
                print(f"gcs routes: route {args.route_id} not found", file=sys.stderr)
                return 1
            if args.cmd == "mission":
                return _write_mission(row, args.home, args.out)
            s.delete(row)
            s.commit()
            return 0
    except (RouteFileError, ValueError) as exc:
        print(f"gcs routes: {exc}", file=sys.stderr)
        return 1


def report_main(argv: list[str]) -> int:
    """``python -m gcs report FLIGHT_ID --out FILE`` (.html or .pdf by the suffix)."""
    p = argparse.ArgumentParser(prog="python -m gcs report", description="patrol report of one flight")
    p.add_argument("flight_id", type=int)
    p.add_argument("--out", type=Path, required=True, help="FILE.html or FILE.pdf")
    p.add_argument("--route", type=int, help="route id (default: the stored route the flight covered most)")
    _common(p)
    args = p.parse_args(argv)
    suffix = args.out.suffix.lower()
    if suffix not in (".html", ".pdf"):
        print(f"gcs report: {args.out}: the output must end in .html or .pdf", file=sys.stderr)
        return 2
    from gcs.report.patrol import FlightNotFoundError, build_report, render_html, render_pdf

    settings, engine = _open(args)
    try:
        rep = build_report(engine, settings, args.flight_id, args.route)
    except FlightNotFoundError as exc:
        print(f"gcs report: {exc}", file=sys.stderr)
        return 1
    data = render_pdf(rep) if suffix == ".pdf" else render_html(rep).encode()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_bytes(data)
    print(f"{args.out}: {len(data)} bytes, flight {args.flight_id}")
    return 0
