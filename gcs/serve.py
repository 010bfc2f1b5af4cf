"""``python -m gcs serve`` / ``gcs serve``: run the ground station under uvicorn (docs/api.md)."""

from __future__ import annotations

import argparse
import contextlib
import logging
import os
import signal
import sys
import threading
from collections.abc import Iterator

import uvicorn

from gcs.app import create_app
from gcs.config import load_settings, parse_hostport

__all__ = ["serve_main"]


def serve_main(argv: list[str] | None = None) -> int:
    """``python -m gcs serve``: see docs/api.md."""
    p = argparse.ArgumentParser(prog="python -m gcs serve", description="run the ground station")
    p.add_argument("--config", help="JSON config file (GCSSettings fields)")
    p.add_argument("--http", help="HTTP listen HOST:PORT (default 127.0.0.1:8000)")
    p.add_argument("--udp", help="UDP ingest listen HOST:PORT (default 127.0.0.1:14600)")
    p.add_argument("--data-dir", help="database, snapshots, journal (default ./var)")
    p.add_argument("--database-url", help="SQLAlchemy URL (default sqlite:///DATA_DIR/gcs.db)")
    p.add_argument("--key-file", help="pre-shared vehicle key file of the link")
    p.add_argument("--insecure", action="store_true", default=None,
                   help="accept unauthenticated datagrams (vehicle id taken from the datagram; lab use)")
    p.add_argument("--open", action="store_true", default=None, help="no operator authentication (lab use)")
    p.add_argument("--no-dashboard", action="store_true", help="serve the API only")
    p.add_argument("--log-level", default="info", choices=["debug", "info", "warning", "error"])
    args = p.parse_args(argv)
    logging.getLogger().setLevel(args.log_level.upper())
    try:
        if args.http:
            parse_hostport(args.http)
        if args.udp:
            parse_hostport(args.udp)
        settings = load_settings(args.config, http=args.http, udp=args.udp, data_dir=args.data_dir,
                                 database_url=args.database_url, key_file=args.key_file,
                                 insecure_link=args.insecure, open=args.open,
                                 dashboard=False if args.no_dashboard else None)
    except ValueError as exc:
        print(f"gcs serve: {exc}", file=sys.stderr)
        return 2
    from gcs.ports import ports_problem

    problem = ports_problem("gcs serve", [("HTTP", *settings.http_address, "--http"),
                                          ("UDP", *settings.udp_address, "--udp")])
    if problem:
        print(problem, file=sys.stderr)
        return 1
    os.umask(0o077)  # every file the server writes (journals, snapshots, keys) is its own only
    try:
        app = create_app(settings)
    except Exception as exc:  # noqa: BLE001 - one clear line for a bad database URL / migration
        print(f"gcs serve: cannot start ({type(exc).__name__}: {str(exc).splitlines()[0]})", file=sys.stderr)
        return 1
    host, port = settings.http_address
    config = uvicorn.Config(app, host=host, port=port, log_level=args.log_level, lifespan="on",
                            timeout_graceful_shutdown=5, access_log=False, proxy_headers=True,
                            forwarded_allow_ips=settings.trusted_proxies)
    server = _Server(config)
    try:
        server.run()
    except OSError as exc:
        print(f"gcs serve: {exc}", file=sys.stderr)
        return 1
    return 0 if server.started else 1


class _Server(uvicorn.Server):
    """uvicorn's server, but a graceful SIGINT/SIGTERM shutdown exits with status 0.

    (uvicorn re-raises the signal after shutting down, which makes the exit status -15 and
    hides from supervisors whether the shutdown was clean.)
    """

    @contextlib.contextmanager
    def capture_signals(self) -> Iterator[None]:
        if threading.current_thread() is not threading.main_thread():
            yield
            return
        previous = {s: signal.signal(s, self.handle_exit) for s in (signal.SIGINT, signal.SIGTERM)}
        try:
            yield
        finally:
            for s, h in previous.items():
                signal.signal(s, h)
