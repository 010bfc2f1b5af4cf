"""The operators' dashboard: static HTML/CSS/JS served by the ground station's FastAPI app.

:func:`mount_dashboard` adds

- ``GET /``                 the dashboard page (``static/index.html``);
- ``GET /ui/...``           its assets (plain ES modules, no build step, nothing from a CDN);
- ``GET /ui/config.json``   what the page needs to know that the REST API does not say
                            (the 3D view's port);
- ``GET /ui/live/{vehicle}/rgb.jpg|depth.jpg``  the latest frame for the live view (204 when
                            none, ``X-Frame`` header = its frame number; same auth as the API);
- ``GET /ui/viz3d.json``    what the 3D view holds (scene node names, point/segment counts,
                            connected viewers): a status line for operators, a probe for tests;

and, unless disabled, starts the live 3D view (:mod:`gcs.viz3d`) with the app and stops it
with the app, as a step of the app's lifecycle (:class:`gcs.api.lifecycle.Lifecycle`). The page talks only to ``/api/v1`` of the same
origin (docs/api.md) and to the 3D view's port on the same host; a Content-Security-Policy
header on the page makes the browser refuse anything else.

3D view address: ``viz3d`` argument, else the setting ``viz3d`` of ``app.state.settings``
when the server has one, else the environment variable ``GCS_VIZ3D`` (``HOST:PORT`` or
``off``), else ``127.0.0.1:8081``. The viser server has no authentication of its own, which is
why it binds to loopback by default; a port in use moves it to the next free one.
"""

from __future__ import annotations

import dataclasses
import logging
import os
from pathlib import Path
from typing import Any

from fastapi import FastAPI, HTTPException, Request
from fastapi.responses import FileResponse, JSONResponse, Response
from fastapi.staticfiles import StaticFiles

from gcs.api.lifecycle import Lifecycle

__all__ = ["STATIC_DIR", "SWAGGER_DIR", "mount_api_docs", "mount_dashboard"]

log = logging.getLogger(__name__)

STATIC_DIR = Path(__file__).resolve().parent / "static"
DEFAULT_VIZ3D = "127.0.0.1:8081"
#: Swagger UI, vendored from the npm package swagger-ui-dist (version and licence in that directory)
SWAGGER_DIR = STATIC_DIR / "vendor" / "swagger-ui"
_DOCS_FILES = {"swagger-ui.css": "text/css", "swagger-ui-bundle.js": "text/javascript",
               "favicon-32x32.png": "image/png", "LICENSE": "text/plain", "NOTICE": "text/plain"}
DOCS_CSP = ("default-src 'none'; script-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data:; "
            "connect-src 'self'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'")


def mount_api_docs(app: FastAPI, path: str, openapi_url: str) -> bool:
    """The interactive API reference at ``path`` (Swagger UI from this package — no CDN), its files
    at ``path/FILE`` and its start script ``path/init.js`` (no inline script: the page's CSP
    allows scripts from this origin only). Returns False (reference off, logged) when the
    vendored files are missing.

    ``style-src 'unsafe-inline'``: Swagger UI sets style attributes from its React components;
    scripts stay ``'self'`` only.
    """
    if not (SWAGGER_DIR / "swagger-ui-bundle.js").is_file():
        log.warning("%s missing: the API reference page is off (the OpenAPI document is still at %s)",
                    SWAGGER_DIR, openapi_url)
        return False
    page = f"""<!doctype html><html lang="en"><head><meta charset="utf-8">
<title>Ground station API reference</title><meta name="viewport" content="width=device-width,initial-scale=1">
<link rel="icon" type="image/png" href="{path}/favicon-32x32.png"><link rel="stylesheet" href="{path}/swagger-ui.css">
</head><body><div id="swagger-ui" data-openapi="{openapi_url}"></div>
<script src="{path}/swagger-ui-bundle.js"></script><script src="{path}/init.js"></script></body></html>"""
    init = ("window.ui = SwaggerUIBundle({url: document.getElementById('swagger-ui').dataset.openapi, "
            "dom_id: '#swagger-ui', deepLinking: true, validatorUrl: null, "
            "presets: [SwaggerUIBundle.presets.apis], layout: 'BaseLayout'});\n")
    headers = {"Cache-Control": "no-cache", "Content-Security-Policy": DOCS_CSP}

    @app.get(path, include_in_schema=False)
    async def api_docs() -> Response:
        return Response(page, media_type="text/html; charset=utf-8", headers=headers)

    @app.get(f"{path}/init.js", include_in_schema=False)
    async def api_docs_init() -> Response:
        return Response(init, media_type="text/javascript", headers={"Cache-Control": "no-cache"})

    @app.get(f"{path}/{{name}}", include_in_schema=False)
    async def api_docs_file(name: str) -> FileResponse:
        if name not in _DOCS_FILES:
            raise HTTPException(404, "no such file")
        return FileResponse(SWAGGER_DIR / name, media_type=_DOCS_FILES[name], headers={"Cache-Control": "max-age=3600"})

    return True


def _viz3d_address(app: FastAPI, viz3d: str | None) -> tuple[str, int] | None:
    value = viz3d
    if value is None:
        settings = getattr(app.state, "settings", None)
        value = getattr(settings, "viz3d", None)
    if value is None:
        value = os.environ.get("GCS_VIZ3D", DEFAULT_VIZ3D)
    value = str(value).strip()
    if value.lower() in ("", "off", "none", "false", "0"):
        return None
    host, sep, port = value.rpartition(":")
    if not sep:
        host, port = "127.0.0.1", value
    try:
        return (host.strip("[]") or "127.0.0.1", int(port))
    except ValueError:
        log.error("GCS_VIZ3D=%r: expected HOST:PORT or 'off'; 3D view disabled", value)
        return None


def _csp(request: Request, viz3d_port: int | None) -> str:
    host = request.url.hostname or "127.0.0.1"
    # The page loads the 3D view from the loopback alias of its own host (own renderer process).
    hosts = {host, {"127.0.0.1": "localhost", "localhost": "127.0.0.1"}.get(host, host)}
    frame_src = " ".join(f"{scheme}://{h}:{viz3d_port}" for h in sorted(hosts) for scheme in ("http", "https")) \
        if viz3d_port else "'none'"
    return (
        f"default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' blob: data:{_tile_src(request)}; "
        f"connect-src 'self'; frame-src {frame_src}; object-src 'none'; base-uri 'self'; form-action 'self'; "
        "frame-ancestors 'none'"
    )


def _tile_src(request: Request) -> str:
    """The online basemap's origin for ``img-src`` (setting ``map.tiles``), else nothing: without
    a configured tile server the page may load images from this ground station only."""
    template = getattr(getattr(getattr(request.app.state, "settings", None), "map", None), "tiles", None)
    if not template:
        return ""
    from gcs.api.tiles import tile_origin

    try:
        return " " + tile_origin(template)
    except ValueError as exc:
        log.error("%s: the page loads no online tiles", exc)
        return ""


def _authenticate(request: Request) -> None:
    """The server's own check (``app.state.auth``, docs/api.md): 401 without a valid principal."""
    backend = getattr(request.app.state, "auth", None)
    if backend is not None and backend.authenticate(request) is None:
        raise HTTPException(401, "authentication required (Authorization: Bearer TOKEN)",
                            headers={"WWW-Authenticate": "Bearer"})


def mount_dashboard(app: FastAPI, viz3d: str | None = None) -> None:
    """Serve the dashboard at ``/`` and its assets under ``/ui``; run the 3D view with the app.

    ``viz3d``: ``"HOST:PORT"`` for the 3D view, ``"off"`` to run none (default: see module doc).
    The 3D view follows the events of ``app.state.station.bus`` (docs/api.md); it starts when
    the app starts, so the station must exist by then.
    """
    if not (STATIC_DIR / "index.html").is_file():
        raise RuntimeError(f"{STATIC_DIR}: dashboard files are missing (broken installation)")
    state: dict[str, Any] = {"viz3d": None, "bridge": None}
    address = _viz3d_address(app, viz3d)
    _add_page_routes(app, state)
    _add_live_routes(app, state)
    app.mount("/ui", StaticFiles(directory=STATIC_DIR), name="dashboard-ui")
    app.state.dashboard = state
    if address is not None:
        Lifecycle.of(app).add("3D view", lambda: _start_viz3d(app, state, address), lambda: _stop_viz3d(state))


def _add_page_routes(app: FastAPI, state: dict[str, Any]) -> None:
    """``/`` (the page, its CSP naming the 3D view's port) and ``/ui/config.json``."""

    @app.get("/", include_in_schema=False)
    async def dashboard_index(request: Request) -> FileResponse:
        port = state["viz3d"].server.get_port() if state["viz3d"] is not None else None
        return FileResponse(
            STATIC_DIR / "index.html",
            media_type="text/html",
            headers={"Cache-Control": "no-cache", "Content-Security-Policy": _csp(request, port),
                     "X-Content-Type-Options": "nosniff", "Referrer-Policy": "same-origin"},
        )

    @app.get("/ui/config.json", include_in_schema=False)
    async def dashboard_config() -> JSONResponse:
        scene = state["viz3d"]
        return JSONResponse(
            {"viz3d_port": scene.server.get_port() if scene is not None else None, "api": "/api/v1"},
            headers={"Cache-Control": "no-store"},
        )


def _add_live_routes(app: FastAPI, state: dict[str, Any]) -> None:
    """``/ui/live/{vehicle}/{kind}.jpg`` (latest frames) and ``/ui/viz3d.json`` (3D view status)."""

    @app.get("/ui/live/{vehicle_id}/{kind}.jpg", include_in_schema=False)
    def dashboard_live_frame(request: Request, vehicle_id: str, kind: str) -> Response:
        """Latest frame of a vehicle for the live view: RGB (``rgb``) or depth colour map
        (``depth``), with ``X-Frame`` = its frame number; 204 when there is none (yet).

        The same images as ``/api/v1/vehicles/{id}/frame.jpg`` / ``depth.jpg`` (same
        authentication), but "no frame yet" is not an error: the page asks on every frame event
        and a metadata-only frame must not fill the browser console with 404s.
        """
        _authenticate(request)
        if kind not in ("rgb", "depth"):
            return Response(status_code=404)
        station = getattr(request.app.state, "station", None)
        st = station.vehicle(vehicle_id) if station is not None else None
        last = getattr(st, "last_frame", None)
        data = None
        if last is not None and station is not None:
            data = station.latest_jpeg(vehicle_id) if kind == "rgb" else station.latest_depth_jpeg(vehicle_id)
        if data is None:
            return Response(status_code=204, headers={"Cache-Control": "no-store"})
        return Response(data, media_type="image/jpeg",
                        headers={"Cache-Control": "no-store", "X-Frame": str(int(getattr(last, "frame", -1)))})

    @app.get("/ui/viz3d.json", include_in_schema=False)
    async def dashboard_viz3d() -> JSONResponse:
        """What the 3D view holds (scene nodes, counts): for the status line and for tests."""
        scene = state["viz3d"]
        if scene is None:
            return JSONResponse({"running": False}, headers={"Cache-Control": "no-store"})
        body = dataclasses.asdict(scene.summary())
        bridge = state.get("bridge")
        body.update(running=True, port=scene.server.get_port(), clients=len(scene.server.get_clients()),
                    vehicle=getattr(bridge, "vehicle", None), frames_drawn=getattr(bridge, "frames_drawn", 0))
        return JSONResponse(body, headers={"Cache-Control": "no-store"})


def _start_viz3d(app: FastAPI, state: dict[str, Any], address: tuple[str, int]) -> None:
    try:
        from gcs.viz3d import start_viz3d
        from gcs.viz3d.bridge import Viz3DBridge

        scene = start_viz3d(*address)
    except (OSError, ImportError) as exc:
        log.error("3D view not started on %s:%d: %s", address[0], address[1], exc)
        return
    state["viz3d"] = scene
    app.state.viz3d = scene
    station = getattr(app.state, "station", None)
    bus = getattr(station, "bus", None)
    if bus is None:
        log.warning("3D view started without an event bus (app.state.station.bus): it will stay empty")
        return
    bridge = Viz3DBridge(bus, scene)
    bridge.start()
    state["bridge"] = bridge


def _stop_viz3d(state: dict[str, Any]) -> None:
    bridge = state.pop("bridge", None)
    if bridge is not None:
        bridge.stop()
    scene = state.get("viz3d")
    state["viz3d"] = None
    if scene is not None:
        try:
            scene.server.stop()
        except Exception:  # noqa: BLE001 - shutting down anyway
            log.debug("3D view stop failed", exc_info=True)
