"""The offline basemap endpoint and the map settings, without a browser (issue #16)."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import pytest
from fastapi import FastAPI
from fastapi.testclient import TestClient
from mbtiles import lonlat_to_tile, make_mbtiles

from gcs.api.tiles import router, tile_origin
from gcs.config import GCSSettings, MapSettings

LON, LAT = 10.0, 53.5


class Tokens:
    def authenticate(self, request):
        if request.headers.get("authorization") == "Bearer good":
            return SimpleNamespace(name="op", kind="token", has=lambda role: True, allows=lambda scope: True)
        return None


def make_app(tmp_path: Path, **map_kw) -> FastAPI:
    app = FastAPI()
    app.state.settings = GCSSettings(map=MapSettings(**map_kw))
    app.state.auth = Tokens()
    app.include_router(router)
    return app


@pytest.fixture
def archive(tmp_path: Path) -> Path:
    return make_mbtiles(tmp_path / "base.mbtiles", LON, LAT, zooms=range(12, 14), span_deg=0.05)


def test_tiles_served_with_xyz_addressing_and_cache_headers(tmp_path: Path, archive: Path) -> None:
    app = make_app(tmp_path, mbtiles=archive)
    auth = {"Authorization": "Bearer good"}
    x, y = lonlat_to_tile(LON, LAT, 12)
    with TestClient(app) as c:
        r = c.get(f"/api/v1/tiles/12/{x}/{y}", headers=auth)
        assert r.status_code == 200
        assert r.headers["content-type"] == "image/png"
        assert r.content.startswith(b"\x89PNG")
        assert "max-age" in r.headers["cache-control"] and "private" in r.headers["cache-control"]
        again = c.get(f"/api/v1/tiles/12/{x}/{y}", headers={**auth, "If-None-Match": r.headers["etag"]})
        assert again.status_code == 304
        # the archive stores TMS rows: the flipped row is another (absent) tile
        assert c.get(f"/api/v1/tiles/12/{x}/{(1 << 12) - 1 - y}", headers=auth).status_code == 404
        assert c.get("/api/v1/tiles/14/0/0", headers=auth).status_code == 404
        assert c.get(f"/api/v1/tiles/12/{1 << 12}/0", headers=auth).status_code == 404  # outside the zoom level
        assert c.get("/api/v1/tiles/99/0/0", headers=auth).status_code == 422
        assert c.get(f"/api/v1/tiles/12/{x}/{y}").status_code == 401  # same login as the dashboard
        cfg = c.get("/api/v1/map/config", headers=auth).json()
    assert cfg["online"] is None
    off = cfg["offline"]
    assert off["url"] == "/api/v1/tiles/{z}/{x}/{y}" and (off["min_zoom"], off["max_zoom"]) == (12, 13)
    assert off["bounds"] == pytest.approx([LON - 0.05, LAT - 0.05, LON + 0.05, LAT + 0.05])


def test_no_archive_and_a_broken_one_give_404_not_a_crash(tmp_path: Path) -> None:
    auth = {"Authorization": "Bearer good"}
    with TestClient(make_app(tmp_path)) as c:
        assert c.get("/api/v1/tiles/1/0/0", headers=auth).status_code == 404
        cfg = c.get("/api/v1/map/config", headers=auth).json()
        assert (cfg["online"], cfg["offline"], cfg["routes"]) == (None, None, False)
    junk = tmp_path / "junk.mbtiles"
    junk.write_bytes(b"not sqlite at all" * 100)
    for path in (junk, tmp_path / "missing.mbtiles"):
        with TestClient(make_app(tmp_path, mbtiles=path)) as c:
            assert c.get("/api/v1/tiles/1/0/0", headers=auth).status_code == 404
            assert c.get("/api/v1/map/config", headers=auth).json()["offline"] is None
    assert not (tmp_path / "missing.mbtiles").exists()  # read-only: never created


def test_online_template_origin_for_the_csp() -> None:
    assert tile_origin("https://{s}.tile.example.org/{z}/{x}/{y}.png") == "https://*.tile.example.org"
    assert tile_origin("http://10.0.0.5:8080/wmts/{z}/{-y}/{x}.jpg") == "http://10.0.0.5:8080"
    for bad in ("ftp://x.org/{z}/{x}/{y}", "https://x.org/tiles.png", "https://a{s}.x.org/{z}/{x}/{y}",
                "https://x.org;script-src/{z}/{x}/{y}", "javascript:alert(1)//{z}{x}{y}"):
        with pytest.raises(ValueError):
            tile_origin(bad)
    with pytest.raises(ValueError, match="map.tiles"):
        MapSettings(tiles="https://x.org/no-placeholders.png")
    assert MapSettings(tiles="  ").tiles is None


def test_env_setting_reaches_the_page_csp(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from gcs.web import mount_dashboard

    monkeypatch.setenv("GCS_MAP__TILES", "https://{s}.tiles.example.net/{z}/{x}/{y}.png")
    app = FastAPI()
    app.state.settings = GCSSettings()
    mount_dashboard(app, viz3d="off")
    with TestClient(app) as c:
        csp = c.get("/").headers["content-security-policy"]
    img_src = next(d for d in csp.split(";") if d.strip().startswith("img-src"))
    assert "https://*.tiles.example.net" in img_src
    assert "example.net" not in csp.replace(img_src, "")  # only images, nothing else
    monkeypatch.delenv("GCS_MAP__TILES")
    app2 = FastAPI()
    app2.state.settings = GCSSettings()
    mount_dashboard(app2, viz3d="off")
    with TestClient(app2) as c:
        img_src = next(d for d in c.get("/").headers["content-security-policy"].split(";") if "img-src" in d)
    assert img_src.strip() == "img-src 'self' blob: data:"
