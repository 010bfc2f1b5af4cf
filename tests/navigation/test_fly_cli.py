"""``python -m onboard fly --sim``: the real-time closed loop over MAVLink/UDP, report, CSV and plot."""

from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import cv2
import pytest

ROOT = Path(__file__).resolve().parents[2]


def test_fly_sim_closed_loop_with_blackout(tmp_path: Path) -> None:
    report = tmp_path / "flight.json"
    cmd = [sys.executable, "-m", "onboard", "fly", "--sim", "--render", "truth", "--speed", "0.4",
           "--rate-of-turn", "1.2", "--blackout", "3:2", "--end-hold", "0.5", "--report", str(report), "--max-duration", "60"]
    run = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-3000:]
    r = json.loads(report.read_text())
    assert r["completed"] is True
    assert r["cross_track_rms_m"] <= 0.02 and r["cross_track_max_m"] <= 0.06
    assert r["pipeline_visible_fraction"] >= 0.98
    assert r["end_distance_m"] <= 0.05
    reasons = [e["reason"] for e in r["loiter_events"]]
    assert "sensor blackout" in reasons and reasons[-1] == "end of pipeline"
    b = r["blackouts"][0]
    assert b["loiter_reason"] == "sensor blackout"
    assert 0.0 <= b["loiter_after_s"] <= 0.5  # LOITER acknowledged by the autopilot within 0.5 s
    assert b["resumed_after_end_s"] is not None and b["resumed_after_end_s"] <= 1.5
    assert {m["mode"] for m in r["mode_changes"]} >= {"LOITER", "GUIDED"}
    rows = list(csv.DictReader((tmp_path / "flight.csv").open()))
    assert len(rows) == r["frames"] > 50
    assert {"t", "north", "east", "state", "mode", "detected", "visible"} <= set(rows[0])
    img = cv2.imread(str(tmp_path / "flight.png"))
    assert img is not None and img.shape == (900, 900, 3)
    assert (img[..., 0] > 150).sum() > 500 and ((img[..., 0] > 150) & (img[..., 2] < 80)).sum() > 300  # blue track


def test_fly_needs_sim_or_connection() -> None:
    run = subprocess.run([sys.executable, "-m", "onboard", "fly"], cwd=ROOT, capture_output=True, text=True,
                         timeout=60)
    assert run.returncode == 2 and "--sim" in run.stderr


@pytest.mark.parametrize("bad", ["--blackout=x", "--blackout=3:-1"])
def test_fly_rejects_bad_windows(bad: str) -> None:
    run = subprocess.run([sys.executable, "-m", "onboard", "fly", "--sim", bad], cwd=ROOT, capture_output=True,
                         text=True, timeout=60)
    assert run.returncode == 2 and ("START:DURATION" in run.stderr or "DURATION > 0" in run.stderr)
