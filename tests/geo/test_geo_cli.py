"""``python -m gcs routes import|list|delete``: a real subprocess on a fresh data directory."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from routefiles import BILLION_LAUGHS, kml_bytes

ROOT = Path(__file__).resolve().parents[2]


def _gcs(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "gcs", *args], cwd=ROOT, capture_output=True, text=True, timeout=120)


def test_routes_import_list_delete_and_a_refused_file(tmp_path: Path) -> None:
    good, bad = tmp_path / "line.kml", tmp_path / "bomb.kml"
    good.write_bytes(kml_bytes(name="Line K"))
    bad.write_bytes(BILLION_LAUGHS)
    data = ["--data-dir", str(tmp_path / "var")]
    r = _gcs("routes", "import", str(good), "--name", "North main", "--diameter", "1.2", "--row-width", "10", *data)
    assert r.returncode == 0, r.stderr
    props = json.loads(r.stdout.strip().splitlines()[-1])
    assert props["name"] == "North main" and props["diameter_m"] == 1.2 and props["row_width_m"] == 10
    r = _gcs("routes", "import", str(bad), *data)
    assert r.returncode == 1
    err = [ln for ln in r.stderr.splitlines() if ln.startswith("gcs routes:")]
    assert len(err) == 1 and f"{bad}: refused XML" in err[0], r.stderr
    listed = [json.loads(x) for x in _gcs("routes", "list", *data).stdout.split("\n") if x.startswith("{")]
    assert [p["id"] for p in listed] == [props["id"]]
    assert _gcs("routes", "delete", str(props["id"]), *data).returncode == 0
    assert not [x for x in _gcs("routes", "list", *data).stdout.split("\n") if x.startswith("{")]
