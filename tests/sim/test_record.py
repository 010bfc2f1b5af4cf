"""Recording: CLI layout, read-back through the dataset reader, TUM depth scale, scenarios."""

from __future__ import annotations

import json
import subprocess
import sys

import cv2
import numpy as np
import pytest

from onboard.dataset import FlightReader, FlightWriter, read_labels
from onboard.mission import mission_for_flight
from onboard.sim.__main__ import main as sim_main
from onboard.sim.scenarios import SCENARIOS, get_scenario
from onboard.sim.scene import Scene, load_scene, save_scene
from onboard.sim.source import SimSource
from onboard.sources import FrameSource, open_source


def test_record_cli_writes_a_valid_flight_and_preview(tmp_path) -> None:
    out = tmp_path / "f5"
    assert sim_main(["record", "--scenario", "flight5", "--out", str(out), "--frames", "4", "--resolution", "0.25",
                     "--seed", "3"]) == 0
    for name in ("camera.json", "mission.json", "rgb.txt", "depth.txt", "groundtruth.txt", "labels.jsonl", "scenario.json"):
        assert (out / name).is_file(), name
    reader = FlightReader(out, with_truth=True)
    frames = list(reader)
    assert len(frames) == 4 and all(f.rgb is not None and f.pose is not None for f in frames)
    assert frames[0].depth.shape == (120, 160) and frames[0].depth.dtype == np.uint16
    labels = read_labels(out)
    assert [lb["frame"] for lb in labels] == [0, 1, 2, 3]
    for lb in labels:
        assert set(lb) >= {"frame", "t", "pipeline", "segments", "plane", "intruders"}
        assert lb["plane"][3] > 0
    m = mission_for_flight(out)
    assert (m.pipe_diameter, m.row_distance, m.min_visible_length) == (0.012, 0.15, 0.3)
    # timestamps on the 30 fps grid
    ts = np.array([f.timestamp for f in frames])
    assert np.allclose(ts * 30, np.round(ts * 30), atol=1e-3)
    # the written scenario.json re-records the same flight
    again = tmp_path / "again"
    assert sim_main(["record", "--scenario", str(out / "scenario.json"), "--out", str(again), "--frames", "1",
                     "--resolution", "0.25", "--seed", "3"]) == 0
    assert (again / "depth.txt").read_text() == "\n".join((out / "depth.txt").read_text().splitlines()[:3]) + "\n"
    assert sim_main(["preview", str(out), "--out", str(tmp_path / "p.png"), "--frames", "2"]) == 0
    img = cv2.imread(str(tmp_path / "p.png"))
    assert img is not None and img.shape == (240, 320, 3)


def test_record_all_and_clear_errors(tmp_path, capsys) -> None:
    r = subprocess.run([sys.executable, "-m", "onboard.sim", "record", "--scenario", "nosuch", "--out", str(tmp_path / "x")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 1 and "unknown scenario 'nosuch'" in r.stderr and "Traceback" not in r.stderr
    assert sim_main(["record", "--all", "--out", str(tmp_path / "all"), "--frames", "1", "--resolution", "0.125",
                     "--log-every", "0"]) == 0
    assert sorted(p.name for p in (tmp_path / "all").iterdir()) == [f"flight{i}" for i in range(1, 7)]


def test_tum_depth_scale_5000_reads_back_to_the_same_metres(tmp_path) -> None:
    scen = get_scenario("flight3")
    scen.camera["depth"]["depth_scale"] = 5000.0
    src = SimSource(scen, frames=2, resolution=0.25)
    assert src.camera.depth.depth_scale == 5000.0
    frames = list(src)
    with FlightWriter(tmp_path, src.camera, src.mission) as w:
        for f in frames:
            w.write(f)
    reader = FlightReader(tmp_path)
    back = list(reader)
    assert json.loads((tmp_path / "camera.json").read_text())["depth"]["depth_scale"] == 5000.0
    for f, g in zip(frames, back, strict=True):
        assert np.array_equal(src.camera.depth_to_metres(f.depth), reader.camera.depth_to_metres(g.depth))
    # and those metres are the scene's: the last frame against its noise-free depth pass
    zg = reader.camera.depth_to_metres(back[-1].depth)
    true = src.sim.last[0].depth
    valid = zg > 0
    assert valid.mean() > 0.9
    err = zg[valid] - true[valid]
    assert abs(np.median(err)) < 1e-3 and np.percentile(np.abs(err), 95) < 0.008


def test_sim_source_is_a_frame_source_with_pose_provider() -> None:
    src = open_source("sim:rig-3seg", frames=3, resolution=0.25)
    assert isinstance(src, FrameSource)
    states = src.states()
    calls = []

    def provider(t: float):
        calls.append(t)
        return states[len(calls) - 1] if len(calls) <= 2 else None

    live = SimSource("rig-3seg", pose_provider=provider, resolution=0.25)
    got = list(live)
    assert len(got) == 2 and calls[:2] == [0.0, 1 / 30]
    assert got[1].truth["vehicle"]["position"] == [round(float(v), 5) for v in states[1].position]
    src.close()


def test_scene_json_round_trip_and_scenarios(tmp_path) -> None:
    for name in SCENARIOS:
        scen = get_scenario(name)
        mission = scen.mission_model()
        n = int(name[6:]) if name.startswith("flight") else 0
        if name.startswith("flight"):
            assert bool(scen.scene.pipelines) == (n >= 3)
            kinds = {o.kind for o in scen.scene.objects}
            assert {"wall", "hose", "building", "tree"} <= kinds
            assert bool(kinds & {"excavator", "truck", "car", "person"}) == (n >= 5)
            assert scen.trajectory.altitude == (1.0 if n % 2 else 1.2)
            assert mission.row_distance == 0.15 and mission.pipe_diameter == 0.012
            assert scen.trajectory.speed == pytest.approx(0.05)
            assert scen.trajectory.full_rate_frames() >= 150
        if name == "fullscale":
            assert mission.row_distance == 10.0 and mission.pipe_diameter == 1.2
            assert 40 <= scen.trajectory.altitude <= 60
            assert scen.camera_model().depth.max_depth * scen.camera_model().depth.depth_scale < 65535
        if name == "rig-3seg":
            assert scen.trajectory.offset == pytest.approx(0.20)
            r = np.array(scen.scene.pipelines[0].route)
            hd = np.degrees(np.arctan2(*np.diff(r, axis=0)[:, ::-1].T))
            assert sorted(np.round(np.abs(np.diff(hd)))) == [30.0, 60.0]
        for ext in (".json", ".yaml") if name == "flight5" else (".json",):
            path = tmp_path / f"{name}{ext}"
            save_scene(scen.scene, path)
            assert load_scene(path) == scen.scene
    assert isinstance(get_scenario("flight1", seed=4).scene, Scene)
    assert get_scenario("flight5", seed=1).scene != get_scenario("flight5", seed=2).scene
