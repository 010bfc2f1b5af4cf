"""After a flight with intruders is replayed into a real ground station, its 3D view holds the
expected nodes: point cloud, ground, detected segments and accumulated route, course, UAV pose
with frustum, and one marker per open alert that has a position. No browser: the scene is read
through ``GET /ui/viz3d.json`` (Scene3D.summary() of the server's scene)."""

from __future__ import annotations

import json
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

from gcs.demo import ProcessGroup, wait_for_http

pytestmark = pytest.mark.slow


def _port(kind: int = socket.SOCK_STREAM) -> int:
    with socket.socket(socket.AF_INET, kind) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _get(url: str) -> dict:
    with urllib.request.urlopen(url, timeout=5) as r:  # noqa: S310 - loopback
        return json.loads(r.read())


@pytest.fixture(scope="session")
def intruder_flight(tmp_path_factory: pytest.TempPathFactory) -> Path:
    from onboard.sim.record import record_flight

    out = tmp_path_factory.getbasetemp() / "flight5-24"  # same recording as tests/web when run together
    if not (out / "depth.txt").is_file():
        record_flight("flight5", out, frames=24, stride=36, rgb_ext=".jpg", log_every=0)
    return out


def test_scene_after_a_replayed_flight(tmp_path: Path, intruder_flight: Path) -> None:
    from onboard.link.auth import generate_key, write_key_file

    key = tmp_path / "uav1.key"
    write_key_file(generate_key("uav1"), key)
    http, udp = f"127.0.0.1:{_port()}", f"127.0.0.1:{_port(socket.SOCK_DGRAM)}"
    group = ProcessGroup(grace_s=8.0)
    try:
        gcs = group.start("gcs", [sys.executable, "-m", "gcs", "serve", "--open", "--http", http, "--udp", udp,
                                  "--data-dir", str(tmp_path / "var"), "--key-file", str(key)],
                          tmp_path, env={"GCS_VIZ3D": f"127.0.0.1:{_port()}"})
        assert wait_for_http(f"http://{http}/healthz", 60, ok=(200, 503), alive=gcs), gcs.log_path.read_text()[-2000:]
        assert _get(f"http://{http}/ui/viz3d.json")["running"] is True
        out = subprocess.run([sys.executable, "-m", "gcs", "replay", str(intruder_flight), "--speed", "6",
                              "--gcs", udp, "--key-file", str(key)], capture_output=True, text=True, timeout=120)
        assert out.returncode == 0, out.stderr[-2000:]
        assert "replayed 24 frames" in out.stdout
        deadline = time.monotonic() + 20
        while True:
            s = _get(f"http://{http}/ui/viz3d.json")
            alerts = _get(f"http://{http}/api/v1/alerts?status=new&status=acknowledged&limit=1000")["items"]
            placed = {str(a["id"]) for a in alerts if (a.get("position") or {}).get("local_ned")}
            if (placed and set(s["alert_ids"]) == placed) or time.monotonic() > deadline:
                break
            time.sleep(0.5)
    finally:
        group.stop()
    nodes = set(s["nodes"])
    for name in ("/cloud", "/ground", "/pipeline/route", "/course", "/uav", "/uav/camera"):
        assert name in nodes, (name, sorted(nodes))
    assert s["vehicle"] == "uav1"
    assert s["frames_drawn"] >= 5
    assert 1000 <= s["cloud_points"] <= 8000
    assert 1 <= s["route_segments"] <= 60  # ~3 m of pipe with bends, merged, not one per frame
    assert s["course_points"] >= 10
    assert s["last_update_bytes"] < 150_000
    # one marker (+ label) per open alert with a position, and nothing else under /alerts
    assert placed, "the replay produced no alert with a position"
    assert set(s["alert_ids"]) == placed
    assert {n for n in nodes if n.startswith("/alerts/")} == {f"/alerts/{i}" for i in placed} | {
        f"/alerts/{i}/label" for i in placed}
