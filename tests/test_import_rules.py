"""The import rules of ``[tool.importlinter]`` in pyproject.toml hold (also run by ``make lint``).

The aircraft's companion computer installs only numpy, OpenCV, pymavlink and pydantic: a module
of ``onboard`` that imports the ground station, FastAPI/Starlette, SQLAlchemy, Alembic or viser
(directly or through another onboard module) breaks the agent there, and fails this test here;
so does matplotlib (plots are drawn with OpenCV). The ground station, the other way round,
reaches aircraft code only through the contract, the link and the shared value types, never the
aircraft's control code (agent, navigation, autopilot); the simulator only in the modules listed.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LINT_IMPORTS = Path(sys.executable).with_name("lint-imports")


def test_import_contracts_are_kept() -> None:
    r = subprocess.run([str(LINT_IMPORTS), "--no-cache"], cwd=ROOT, capture_output=True, text=True, timeout=240)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-2000:]
    assert "onboard never imports the ground station" in r.stdout and "0 broken" in r.stdout
    assert "the ground station never imports the aircraft's control code" in r.stdout


def test_onboard_agent_imports_without_the_ground_station_stack() -> None:
    """The same rule at run time: importing the agent's entry points pulls in none of them."""
    code = ("import sys; import onboard.cli, onboard.agent, onboard.link.sender, onboard.perception.detector; "
            "bad = sorted(m for m in sys.modules if m.split('.')[0] in "
            "{'gcs', 'fastapi', 'starlette', 'uvicorn', 'sqlalchemy', 'alembic', 'viser', 'matplotlib'}); print(bad)")
    r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "[]"
