"""``mount_dashboard`` without a browser: page, assets, live-frame endpoint, auth, 3D view life."""

from __future__ import annotations

import re
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from fastapi import FastAPI
from fastapi.testclient import TestClient

from gcs.events import EventBus
from gcs.web import STATIC_DIR, mount_dashboard


class FakeStation:
    def __init__(self) -> None:
        self.bus = EventBus()
        self.frames: dict[str, SimpleNamespace] = {}

    def vehicle(self, vid: str):
        f = self.frames.get(vid)
        return None if f is None else SimpleNamespace(last_frame=f)

    def latest_jpeg(self, vid: str):
        f = self.frames.get(vid)
        return None if f is None or f.rgb is None else b"\xff\xd8rgb"

    def latest_depth_jpeg(self, vid: str):
        f = self.frames.get(vid)
        return None if f is None or f.depth is None else b"\xff\xd8depth"


class Tokens:
    def authenticate(self, request):
        return "op" if request.headers.get("authorization") == "Bearer good" or request.cookies.get("gcs_session") == "good" else None


def make_app(viz3d: str = "off", auth=None) -> tuple[FastAPI, FakeStation]:
    app = FastAPI()
    st = FakeStation()
    app.state.station = st
    if auth is not None:
        app.state.auth = auth
    mount_dashboard(app, viz3d=viz3d)
    return app, st


def test_page_assets_and_csp() -> None:
    app, _ = make_app()
    with TestClient(app) as c:
        r = c.get("/")
        assert r.status_code == 200 and "text/html" in r.headers["content-type"]
        assert "default-src 'self'" in r.headers["content-security-policy"]
        assert "frame-src 'none'" in r.headers["content-security-policy"]  # no 3D view running
        html = r.text
        # every asset the page references is served from /ui and nothing from elsewhere
        refs = re.findall(r'(?:src|href)="([^"#]+)"', html)
        assert refs and all(u.startswith("/ui/") or u.startswith("/api/v1/") for u in refs), refs
        for u in refs:
            if u.startswith("/ui/"):
                assert c.get(u).status_code == 200, u
        for js in (STATIC_DIR / "js").glob("*.js"):
            assert c.get(f"/ui/js/{js.name}").status_code == 200
            text = js.read_text()
            assert "http://" not in text.replace("http://www.w3.org/2000/svg", "") and "https://" not in text, js
        assert c.get("/ui/config.json").json() == {"viz3d_port": None, "api": "/api/v1"}
        assert c.get("/ui/viz3d.json").json() == {"running": False}


def test_live_frame_endpoint() -> None:
    app, st = make_app()
    with TestClient(app) as c:
        assert c.get("/ui/live/uav1/rgb.jpg").status_code == 204  # nothing yet: not an error
        st.frames["uav1"] = SimpleNamespace(frame=42, rgb=np.zeros((2, 2, 3), np.uint8), depth=None)
        r = c.get("/ui/live/uav1/rgb.jpg")
        assert r.status_code == 200 and r.headers["content-type"] == "image/jpeg"
        assert r.headers["x-frame"] == "42" and r.content == b"\xff\xd8rgb"
        assert c.get("/ui/live/uav1/depth.jpg").status_code == 204
        assert c.get("/ui/live/uav1/other.jpg").status_code == 404


def test_live_frame_needs_the_servers_auth() -> None:
    app, st = make_app(auth=Tokens())
    st.frames["uav1"] = SimpleNamespace(frame=1, rgb=np.zeros((2, 2, 3), np.uint8), depth=None)
    with TestClient(app) as c:
        assert c.get("/ui/live/uav1/rgb.jpg").status_code == 401
        assert c.get("/ui/live/uav1/rgb.jpg", headers={"Authorization": "Bearer good"}).status_code == 200
        c.cookies.set("gcs_session", "good")
        assert c.get("/ui/live/uav1/rgb.jpg").status_code == 200
        assert c.get("/").status_code == 200  # the page itself asks for a token when the API says 401


def test_3d_view_starts_and_stops_with_the_app() -> None:
    app, st = make_app(viz3d="127.0.0.1:18481")
    with TestClient(app, base_url="http://127.0.0.1:8000") as c:
        port = c.get("/ui/config.json").json()["viz3d_port"]
        assert port is not None and port >= 18481
        s = c.get("/ui/viz3d.json").json()
        assert s["running"] is True and "/ground" in s["nodes"] and s["port"] == port
        csp = c.get("/").headers["content-security-policy"]
        # the page loads the 3D view from its host's loopback alias (its own renderer process)
        assert f"frame-src http://127.0.0.1:{port} https://127.0.0.1:{port} http://localhost:{port}" in csp
        scene = app.state.viz3d
        assert st.bus.subscribers == 1  # the bridge follows the station's bus
    assert st.bus.subscribers == 0
    assert app.state.dashboard["viz3d"] is None
    with pytest.raises(OSError):  # the viser port is closed again
        import socket

        socket.create_connection(("127.0.0.1", port), timeout=0.5).close()
    assert scene is not None


def test_static_files_are_packaged() -> None:
    assert (STATIC_DIR / "index.html").is_file()
    assert {p.name for p in (STATIC_DIR / "js").glob("*.js")} >= {"main.js", "api.js", "live.js", "alerts.js",
                                                                    "map.js", "vehicle.js", "util.js"}
    assert Path(STATIC_DIR / "app.css").stat().st_size > 1000
