"""The wheel ships what a non-editable install needs: ``pip install .`` then ``gcs serve`` migrates.

Builds the real wheel (setuptools, no network: ``--no-deps --no-build-isolation``) and checks its
file list, so that a migration, the dashboard or a cascade left out of the package data fails here
rather than on an operator's machine.
"""

from __future__ import annotations

import subprocess
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_wheel_ships_migrations_dashboard_and_models(tmp_path: Path) -> None:
    subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation",
                    "-w", str(tmp_path), str(ROOT)], check=True, capture_output=True, timeout=240)
    wheel = next(tmp_path.glob("pipewatch-*.whl"))
    names = set(zipfile.ZipFile(wheel).namelist())
    versions = sorted(p.name for p in (ROOT / "migrations" / "versions").glob("[0-9]*.py"))
    assert versions, "no migration scripts in the repository"
    for v in versions:
        assert f"gcs/migrations/versions/{v}" in names
    assert {"gcs/migrations/env.py", "gcs/migrations/script.py.mako", "gcs/web/static/index.html"} <= names
    assert any(n.startswith("gcs/models/") and n.endswith(".xml") for n in names)
    assert not any(n.startswith(("tests/", "bench/")) for n in names)


def test_engine_finds_the_migrations() -> None:
    from gcs.db.engine import MIGRATIONS_DIR

    assert (MIGRATIONS_DIR / "env.py").is_file()
    assert (MIGRATIONS_DIR / "versions").is_dir()
