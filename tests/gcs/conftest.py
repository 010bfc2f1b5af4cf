"""Fixtures of the ground station tests: a real server on loopback, a short simulated flight."""

from __future__ import annotations

import socket
import subprocess
from collections.abc import Iterator
from pathlib import Path

import pytest
from gcs_testutil import PY, ROOT, ServerProcess, free_port


@pytest.fixture
def gcs_server(tmp_path: Path) -> Iterator[ServerProcess]:
    srv = ServerProcess(tmp_path / "var", free_port(), free_port(socket.SOCK_DGRAM))
    yield srv
    srv.kill()


@pytest.fixture(scope="session")
def sim_flight(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """flight5 of the simulator (intruders in and out of the right-of-way), 60 frames, 320x240."""
    out = tmp_path_factory.mktemp("flights") / "flight5"
    r = subprocess.run([PY, "-m", "onboard.sim", "record", "--scenario", "flight5", "--frames", "60",
                        "--resolution", "0.5", "--jpeg", "--out", str(out), "--log-every", "1000"],
                       cwd=ROOT, capture_output=True, text=True, timeout=180)
    if r.returncode != 0:
        pytest.fail(f"simulator recording failed: {r.stderr[-2000:]}")
    return out


