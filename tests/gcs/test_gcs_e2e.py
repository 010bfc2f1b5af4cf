"""End to end: a simulated flight streamed by ``onboard stream`` over UDP into ``gcs serve``.

Checks the acceptance of the ground station issue: one alert per intruder in the right-of-way,
exports, metrics, and a server killed (SIGKILL) and restarted mid-flight losing no accepted
alert and creating no duplicate.
"""

from __future__ import annotations

import json
import subprocess
import time
from pathlib import Path

import httpx
import numpy as np
import pytest
from gcs_testutil import PY, ROOT, ServerProcess

from gcs.detect.evaluate import depth_visible
from onboard.camera import load_camera

pytestmark = pytest.mark.slow


def _intruders_in_row(flight: Path) -> dict[int, np.ndarray]:
    """Labelled third-party objects in the right-of-way and well inside the depth image in 2+ frames,
    with their (north, east) positions from the scenario."""
    cam = load_camera(flight / "camera.json")
    counts: dict[int, int] = {}
    for line in (flight / "labels.jsonl").read_text().splitlines():
        for o in json.loads(line)["intruders"]:
            if o["third_party"] and o["in_row"] and depth_visible(o, cam) >= 0.5:
                counts[o["id"]] = counts.get(o["id"], 0) + 1
    scene = json.loads((flight / "scenario.json").read_text())["scene"]["objects"]
    return {i: np.array([scene[i]["x"], scene[i]["y"]]) for i, n in counts.items() if n >= 2}


def _stream(flight: Path, udp_port: int, fps: float, wait: bool = True) -> subprocess.Popen:
    cmd = [PY, "-m", "onboard", "stream", "--source", f"dataset:{flight}", "--gcs", f"127.0.0.1:{udp_port}",
           "--insecure", "--vehicle", "uav1", "--detect", "--max-kbps", "40000", "--fps", str(fps)]
    p = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if wait:
        out, _ = p.communicate(timeout=120)
        assert p.returncode == 0, out[-2000:]
    return p


def _alerts(srv: ServerProcess) -> list[dict]:
    r = httpx.get(srv.url + "/api/v1/alerts", params={"limit": 1000, "sort": "id"}, timeout=10)
    r.raise_for_status()
    return r.json()["items"]


def _match(alerts: list[dict], truth: dict[int, np.ndarray], tol: float = 0.12) -> dict[int, list[int]]:
    """truth id -> ids of the alerts whose local NED position is within ``tol`` of it."""
    out: dict[int, list[int]] = {i: [] for i in truth}
    for a in alerts:
        ned = a["position"]["local_ned"]
        assert ned is not None, a
        d = {i: float(np.hypot(*(np.array(ned[:2]) - p))) for i, p in truth.items()}
        best = min(d, key=d.get) if d else None
        if best is not None and d[best] <= tol:
            out[best].append(a["id"])
    return out


def _wait_idle(srv: ServerProcess, timeout: float = 30.0) -> None:
    """Until the frame counter stops moving (the server has processed what arrived)."""
    last, stable = -1.0, 0
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and stable < 4:
        m = httpx.get(srv.url + "/metrics", timeout=5).text
        n = sum(float(line.split()[-1]) for line in m.splitlines() if line.startswith("gcs_frames_processed_total"))
        stable = stable + 1 if n == last else 0
        last = n
        time.sleep(0.5)


def test_streamed_flight_gives_one_alert_per_intruder(sim_flight: Path, gcs_server: ServerProcess) -> None:
    truth = _intruders_in_row(sim_flight)
    assert len(truth) >= 3
    gcs_server.start()
    _stream(sim_flight, gcs_server.udp_port, fps=15)
    _wait_idle(gcs_server)
    alerts = _alerts(gcs_server)
    matched = _match(alerts, truth)
    assert all(len(v) == 1 for v in matched.values()), (matched, alerts)  # exactly one per intruder
    assert len(alerts) == len(truth), [(a["class"], a["position"]["local_ned"]) for a in alerts]
    # exports parse, metrics count the frames
    csv_text = httpx.get(gcs_server.url + "/api/v1/alerts/export?format=csv").text
    assert len(csv_text.strip().splitlines()) == len(alerts) + 1
    gj = httpx.get(gcs_server.url + "/api/v1/alerts/export?format=geojson").json()
    assert gj["type"] == "FeatureCollection"  # no geo-reference here: positions are local NED only
    assert gj["skipped_without_position"] == len(alerts)
    m = httpx.get(gcs_server.url + "/metrics").text
    received = [line for line in m.splitlines() if line.startswith('gcs_frames_received_total{vehicle="uav1"}')]
    assert received and float(received[0].split()[-1]) >= 55
    # PATCH with an audit row
    aid = alerts[0]["id"]
    assert httpx.patch(f"{gcs_server.url}/api/v1/alerts/{aid}", json={"status": "dismissed", "note": "fp"}) \
        .json()["status"] == "dismissed"
    assert httpx.get(f"{gcs_server.url}/api/v1/alerts/{aid}/history").json()["status_changes"][0]["to"] == "dismissed"
    assert gcs_server.stop() == 0  # SIGTERM: graceful


def test_server_killed_mid_flight_loses_no_alert_and_duplicates_none(sim_flight: Path,
                                                                     gcs_server: ServerProcess) -> None:
    truth = _intruders_in_row(sim_flight)
    gcs_server.start()
    sender = _stream(sim_flight, gcs_server.udp_port, fps=5, wait=False)  # 60 frames in ~12 s
    try:
        before: list[dict] = []
        deadline = time.monotonic() + 60
        while not before and time.monotonic() < deadline:
            time.sleep(0.3)
            before = _alerts(gcs_server)
        assert before, "no alert before the kill"
        gcs_server.kill()  # SIGKILL: no shutdown code runs
        gcs_server.start()
        out, _ = sender.communicate(timeout=120)
        assert sender.returncode == 0, out[-2000:]
    finally:
        if sender.poll() is None:
            sender.kill()
    _wait_idle(gcs_server)
    after = _alerts(gcs_server)
    by_id = {a["id"]: a for a in after}
    for a in before:  # every alert accepted before the crash is still there, same identity
        assert a["id"] in by_id and by_id[a["id"]]["key"] == a["key"]
    assert len({a["flight_id"] for a in after}) == 1  # the flight resumed in the same record
    matched = _match(after, truth)
    assert all(len(v) <= 1 for v in matched.values()), matched  # no duplicate
    assert sum(len(v) for v in matched.values()) == len(after)
    assert len(after) >= len(before)
