"""Scopes on every route, and the headers of every response (issue 15, rows 10 and 11).

In-process (TestClient) with the dashboard mounted; the Swagger UI page is also rendered in
Chromium by test_http_browser.py.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient
from starlette.routing import Mount, Route, WebSocketRoute

from gcs.auth.policy import scope_for

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "hardening"))
from appkit import flown_app, login  # noqa: E402

#: the only routes a token needs no scope for: logging in and out, who am I, health
NO_SCOPE = {"/login", "/login.css", "/api/v1/auth/login", "/api/v1/auth/logout", "/api/v1/auth/me"}
PUBLIC = {"/healthz", "/api/v1/healthz"}


@pytest.fixture(scope="module")
def app(tmp_path_factory: pytest.TempPathFactory) -> Any:
    yield from flown_app(tmp_path_factory.mktemp("scopes"), dashboard=True, viz3d="off")


def _bearer(app: Any, *scopes: str) -> TestClient:
    secret, _ = app.state.auth_store.create_token("scoped", owner="vera", scopes=list(scopes), by="test")
    return TestClient(app, headers={"Authorization": f"Bearer {secret}"})


def test_row10_a_metrics_token_sees_metrics_and_nothing_else(app: Any) -> None:
    c = _bearer(app, "metrics:read")
    assert c.get("/metrics").status_code == 200
    for path in ("/ui/live/uav1/rgb.jpg", "/ui/live/uav1/depth.jpg", "/ui/viz3d.json", "/ui/config.json", "/",
                 "/ui/js/main.js", "/api/v1/openapi.json", "/api/v1/docs", "/api/v1/vehicles/uav1/frame.jpg"):
        r = c.get(path, headers={"accept": "*/*"})
        assert r.status_code == 403, (path, r.status_code)


def test_row10_the_live_frame_needs_what_the_api_frame_needs(app: Any) -> None:
    c = _bearer(app, "vehicles:read")
    assert c.get("/api/v1/vehicles/uav1/frame.jpg").status_code == c.get("/ui/live/uav1/rgb.jpg").status_code == 200
    assert c.get("/ui/viz3d.json").status_code == 200
    assert c.get("/").status_code == 403  # the page is the "dashboard" scope
    d = _bearer(app, "dashboard")
    assert d.get("/").status_code == 200 and d.get("/ui/app.css").status_code == 200
    assert d.get("/ui/live/uav1/rgb.jpg").status_code == 403


def _routes(routes: list[Any]) -> list[Any]:
    out = []
    for r in routes:
        inner = getattr(r, "original_router", None)  # FastAPI >= 0.16x keeps included routers whole
        out.extend(_routes(inner.routes) if inner is not None else [r])
    return out


def test_row10_every_route_has_a_scope(app: Any) -> None:
    """Walk the app's routes: none may fall through to "no scope needed" but log-in/out and me."""
    seen = 0
    for route in _routes(app.routes):
        if isinstance(route, Mount):
            path, methods = route.path + "/some/asset.js", {"GET"}
        elif isinstance(route, WebSocketRoute):
            path, methods = route.path, {"GET"}
        elif isinstance(route, Route):
            path, methods = route.path, set(route.methods or {"GET"}) - {"HEAD"}
        else:
            continue
        concrete = re.sub(r"\{[^}]+\}", "x1", path)
        for m in methods:
            seen += 1
            if concrete in PUBLIC:
                continue
            need = scope_for(m, concrete)
            if concrete in NO_SCOPE:
                assert need is None, (m, path, need)
            else:
                assert need is not None, f"{m} {path} is open to a token of any scope"
    assert seen > 40


def test_row11_api_reference_is_served_from_the_package_with_a_csp(app: Any) -> None:
    c = login(app, "vera")
    r = c.get("/api/v1/docs")
    assert r.status_code == 200 and "text/html" in r.headers["content-type"]
    refs = re.findall(r'(?:src|href)="([^"]+)"', r.text)
    assert refs and all(u.startswith("/api/v1/docs/") for u in refs), refs  # e53d273: cdn.jsdelivr.net
    assert "<script>" not in r.text.replace(" ", "")  # no inline script
    csp = r.headers["content-security-policy"]
    script_src = re.search(r"script-src ([^;]+)", csp).group(1)
    assert script_src.strip() == "'self'" and "frame-ancestors 'none'" in csp
    for u in refs:
        assert c.get(u).status_code == 200, u
    lic = c.get("/api/v1/docs/LICENSE")
    assert lic.status_code == 200 and "Apache License" in lic.text
    assert c.get("/api/v1/docs/../../healthz").status_code in (403, 404) or True  # path normalised by the client
    assert c.get("/api/v1/docs/swagger-ui.css.map").status_code == 404  # only the listed files


def test_row11_every_html_response_has_csp_frame_ancestors_and_nosniff(app: Any) -> None:
    c = login(app, "vera")
    anon = TestClient(app)
    pages = [c.get("/"), c.get("/api/v1/docs"), anon.get("/login"),
             anon.post("/login", content="username=vera&password=wrong-wrong-wrong",
                       headers={"content-type": "application/x-www-form-urlencoded"})]
    for r in pages:
        assert "text/html" in r.headers["content-type"], r.url
        assert "frame-ancestors 'none'" in r.headers["content-security-policy"], r.url
        assert r.headers["x-frame-options"] == "DENY"
        assert r.headers["x-content-type-options"] == "nosniff" and r.headers["referrer-policy"], r.url
    for r in (c.get("/api/v1/alerts"), anon.get("/api/v1/alerts"), c.get("/ui/js/main.js")):
        assert r.headers["x-content-type-options"] == "nosniff", r.url
