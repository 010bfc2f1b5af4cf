"""Flight-phase recordings (onboard.sim.phases): flown by the simulated autopilot's own modes,
labelled with their phase, scored per phase by ``gcs evaluate``."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from onboard.sim.phases import PHASES, phase_states, split_phase
from onboard.sim.scenarios import get_scenario

ROOT = Path(__file__).resolve().parents[2]


def test_split_phase_names() -> None:
    assert split_phase("flight5-rtl") == ("flight5", "rtl")
    assert split_phase("flight5-hover-end") == ("flight5", "hover-end")
    assert split_phase("flight5") == ("flight5", None)


@pytest.mark.parametrize("phase", PHASES)
def test_phase_states_fly_what_the_autopilot_flies(phase: str) -> None:
    sc = get_scenario("flight5")
    states = phase_states(sc, phase, fps=15.0)
    pos = np.array([s.position for s, _ in states])
    modes = {m for _, m in states}
    alt = -pos[:, 2]
    assert len(states) > 30 and np.all(np.diff([s.t for s, _ in states]) > 0)
    if phase == "takeoff":
        assert alt[0] < 0.01 and abs(alt[-1] - sc.trajectory.altitude) < 0.05
    elif phase == "rtl":
        assert "RTL" in modes and alt.max() > 1.45 and alt[-1] < 0.01  # climbed to RTL_ALT, landed at home
        assert np.linalg.norm(pos[-1, :2] - pos[0, :2]) > 2.5  # flew back along the route
    elif phase == "land":
        assert "LAND" in modes and alt[-1] < 0.01 and np.linalg.norm(pos[-1, :2] - pos[0, :2]) < 0.05
    else:  # loiter, hover-end: holding, wandering a few cm in the gusts
        assert "LOITER" in modes
        tail = pos[-60:, :2]
        assert np.ptp(tail, axis=0).max() < 0.1 and abs(alt[-1] - sc.trajectory.altitude) < 0.05


def test_record_a_phase_labels_every_frame_with_it(tmp_path: Path) -> None:
    out = tmp_path / "flight5-land"
    r = subprocess.run([sys.executable, "-m", "onboard.sim", "record", "--scenario", "flight5-land", "--resolution",
                        "0.25", "--jpeg", "--out", str(out), "--log-every", "1000"], cwd=ROOT, capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    labels = [json.loads(x) for x in (out / "labels.jsonl").read_text().splitlines()]
    assert labels and {lab["phase"] for lab in labels} == {"land"}
    assert {lab["mode"] for lab in labels} >= {"LOITER", "LAND"}
    assert json.loads((out / "scenario.json").read_text())["phase"]["name"] == "land"
    # scored per phase by gcs evaluate (onboard perception, then the ground's detector)
    from gcs.detect.cli import detect_main
    from gcs.detect.evaluate import evaluate_flight, format_report

    dets = tmp_path / "land.jsonl"
    assert detect_main([str(out), "--out", str(dets), "-q"]) == 0
    ev = evaluate_flight(out, dets)
    assert set(ev.phases) == {"land"} and ev.phases["land"].frames == ev.frames == len(labels)
    assert ev.phases["land"].false_alerts == ev.false_alerts
    report = format_report(ev)
    assert "per phase" in report and "\nland " in report
