"""The patrol report: HTML and PDF render, the PDF shows the map and the alerts table (pdftoppm,
pdftotext), and its numbers are the API's."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import pymap3d
import pytest
from appkit import add_people, fly, login, make_app
from fastapi.testclient import TestClient
from sqlalchemy import select
from sqlalchemy.orm import Session

from gcs.db.models import Flight
from gcs.report.patrol import format_distance
from gcs.report.svgmap import COVERED, STATUS_COLOURS, TRACK

HOME = (47.85, 12.12, 500.0)
ROOT = Path(__file__).resolve().parents[2]
needs_poppler = pytest.mark.skipif(shutil.which("pdftoppm") is None or shutil.which("pdftotext") is None,
                                   reason="poppler-utils missing (make system-deps)")


@pytest.fixture(scope="module")
def app(tmp_path_factory: pytest.TempPathFactory) -> Any:
    app = make_app(tmp_path_factory.mktemp("report"), home_lat=HOME[0], home_lon=HOME[1], home_alt=HOME[2])
    add_people(app)
    with TestClient(app):
        fly(app, n=60)
        n = np.linspace(0.0, 3.0, 31)
        lat, lon, _ = pymap3d.ned2geodetic(n, np.zeros_like(n), np.zeros_like(n), *HOME)
        body = json.dumps({"type": "LineString", "coordinates": np.column_stack([lon, lat]).tolist()}).encode()
        r = login(app, "otto").post("/api/v1/routes", content=body, params={"format": "geojson", "name": "Rig <line>",
                                                                            "row_width_m": 0.3})
        assert r.status_code == 201, r.text
        yield app


@pytest.fixture(scope="module")
def flight_id(app: Any) -> int:
    with Session(app.state.engine) as s:
        return int(s.execute(select(Flight.id)).scalar_one())


def _api_numbers(app: Any, flight_id: int) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    c = login(app, "vera")
    cov = c.get(f"/api/v1/flights/{flight_id}/coverage").json()
    alerts = c.get("/api/v1/alerts", params={"flight": flight_id, "limit": 1000}).json()["items"]
    return cov, alerts


def _check_numbers(text: str, cov: dict[str, Any], alerts: list[dict[str, Any]]) -> None:
    flat = " ".join(text.split())
    assert format_distance(cov["route_length_m"]) in flat and format_distance(cov["covered_m"]) in flat
    assert re.search(rf"Gaps\s+{len(cov['gaps'])}\b", flat)
    assert re.search(rf"Alerts\s+{len(alerts)}\b", flat)
    for a in alerts:
        assert f"{a['position']['lat']:.6f}," in flat and f"{a['position']['lon']:.6f}" in flat


def test_report_html(app: Any, flight_id: int) -> None:
    cov, alerts = _api_numbers(app, flight_id)
    assert alerts and cov["covered_m"] > 0
    r = login(app, "vera").get(f"/api/v1/flights/{flight_id}/report.html")
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/html")
    assert "img-src data:" in r.headers["content-security-policy"]
    html = r.text
    assert "Rig &lt;line&gt;" in html and "<line>" not in html  # escaped
    assert html.count('class="alert-row"') == len(alerts) and html.count('class="alert-marker"') == len(alerts)
    assert "data:image/jpeg;base64," in html and 'id="track"' in html and 'class="covered"' in html
    _check_numbers(re.sub(r"<[^>]+>", " ", html), cov, alerts)
    assert login(app, "vera").get("/api/v1/flights/999/report.html").status_code == 404


def _hex_bgr(h: str) -> np.ndarray:
    return np.array([int(h[5:7], 16), int(h[3:5], 16), int(h[1:3], 16)], dtype=np.int16)


def _has_colour(img: np.ndarray, hexcol: str, tol: int = 40, min_px: int = 20) -> bool:
    return int(np.sum(np.all(np.abs(img.astype(np.int16) - _hex_bgr(hexcol)) <= tol, axis=2))) >= min_px


@needs_poppler
def test_report_pdf_renders_with_map_and_alerts_table(app: Any, flight_id: int, tmp_path: Path) -> None:
    cov, alerts = _api_numbers(app, flight_id)
    r = login(app, "vera").get(f"/api/v1/flights/{flight_id}/report.pdf")
    assert r.status_code == 200 and r.headers["content-type"] == "application/pdf" and r.content[:5] == b"%PDF-"
    pdf = tmp_path / "report.pdf"
    keep = Path(str(ROOT / "var" / "report-test.pdf"))  # for a look by hand (var/ is not committed)
    keep.parent.mkdir(exist_ok=True)
    keep.write_bytes(r.content)
    pdf.write_bytes(r.content)
    subprocess.run(["pdftoppm", "-r", "80", "-png", str(pdf), str(tmp_path / "page")], check=True, timeout=120)
    pages = sorted(tmp_path.glob("page*.png"))
    assert pages
    imgs = [cv2.imread(str(p)) for p in pages]
    # the map: patrolled stretch (green), track (blue), alert markers (new = red)
    assert any(_has_colour(i, COVERED) for i in imgs) and any(_has_colour(i, TRACK, min_px=5) for i in imgs)
    assert any(_has_colour(i, STATUS_COLOURS["new"]) for i in imgs)
    text = subprocess.run(["pdftotext", "-layout", str(pdf), "-"], check=True, capture_output=True, text=True,
                          timeout=120).stdout
    for header in ("Alert", "Class", "Status", "First seen", "Position (lat, lon)", "Snapshot"):
        assert header in text
    _check_numbers(text, cov, alerts)


def test_report_cli_writes_html_and_pdf(app: Any, flight_id: int, tmp_path: Path) -> None:
    data_dir = str(app.state.settings.data_dir)
    for suffix in (".html", ".pdf"):
        out = tmp_path / f"r{suffix}"
        r = subprocess.run([sys.executable, "-m", "gcs", "report", str(flight_id), "--out", str(out), "--data-dir",
                            data_dir], cwd=ROOT, capture_output=True, text=True, timeout=180)
        assert r.returncode == 0, r.stderr
        head = out.read_bytes()[:15]
        assert head.startswith(b"%PDF-") if suffix == ".pdf" else b"<!DOCTYPE html>" in head
    r = subprocess.run([sys.executable, "-m", "gcs", "report", "999", "--out", str(tmp_path / "x.pdf"), "--data-dir",
                        data_dir], cwd=ROOT, capture_output=True, text=True, timeout=180)
    assert r.returncode == 1 and "flight 999 not found" in r.stderr
