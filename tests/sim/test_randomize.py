"""The randomised generator: reproducible per seed, factors in range, labels right for baits and no-pipe flights."""

from __future__ import annotations

import json

import numpy as np
import pytest

from onboard.camera import load_camera
from onboard.dataset import FlightReader, read_labels
from onboard.mission import mission_for_flight
from onboard.sim.__main__ import main as sim_main
from onboard.sim.randomize import (
    RESOLUTIONS,
    altitude_range,
    draw_randomization,
    factor_bins,
    load_randomization,
    randomized_scenario,
    record_randomized,
)
from onboard.sim.scene import Ground, Scene, Trench
from onboard.sim.world import compile_scene


def first_seed(pred, small: bool = True) -> int:
    """The first seed whose draw satisfies ``pred`` (and has a small image, to keep the test fast)."""
    for s in range(2000):
        r = draw_randomization(s)
        if (not small or r.sensor.width_px * r.sensor.height_px <= 512 * 424) and pred(r):
            return s
    raise AssertionError("no seed found")


def test_factors_stay_in_their_stated_ranges() -> None:
    kinds = set()
    for s in range(300):
        r = draw_randomization(s)
        se, sc, fl = r.sensor, r.scene, r.flight
        kinds.add(r.noise.kind)
        assert (se.width_px, se.height_px) in RESOLUTIONS
        assert 450 <= se.focal_px <= 650
        assert se.width_px / 2 / se.focal_px <= np.tan(np.radians(47.5)) + 1e-9  # HFOV <= 95 deg
        assert abs(se.cx_px - (se.width_px - 1) / 2) <= 0.03 * se.width_px + 0.01
        assert se.depth_scale_per_m in (1000.0, 5000.0)
        assert max(abs(a) for a in se.depth_to_rgb_rpy_deg) <= 1.0
        assert 0.015 <= abs(se.depth_to_rgb_t_m[0]) <= 0.06
        assert 0 <= sc.slope_deg <= 10 and abs(sc.bend_deg) <= 90
        assert 0.010 <= sc.pipe_diameter_m <= 0.016
        assert sc.pipe_height_m + sc.pipe_diameter_m / 2 + sc.rut_depth_m <= 0.08
        lo, hi = fl.altitude_range_m
        assert (lo, hi) == altitude_range(se, r.noise, sc) and lo <= fl.altitude_m <= hi
        # the pipe stays >= 4 px wide at its top, and >= 0.45 m of track is in view
        assert se.focal_px * sc.pipe_diameter_m / (fl.altitude_m - sc.pipe_height_m) >= 4.0
        assert (fl.altitude_m - sc.pipe_height_m) * se.height_px / se.focal_px >= 0.45 - 1e-6
        if not sc.pipe:
            assert sc.baits and sc.occluders == 0
        assert set(factor_bins(r)) >= {"noise", "focal_px", "resolution", "depth_scale", "slope_deg", "bend_deg", "baits",
                                       "supports", "occlusion"}
    assert kinds == {"structured_light", "stereo", "tof"}


def test_same_seed_same_flight_and_randomization_json_round_trips(tmp_path) -> None:
    seed = first_seed(lambda r: True)
    a, b = tmp_path / "a", tmp_path / "b"
    assert sim_main(["record", "--randomize", str(seed), "--out", str(a), "--frames", "2", "--log-every", "0"]) == 0
    record_randomized(seed, b, frames=2, log_every=0)
    for name in ("camera.json", "mission.json", "labels.jsonl", "depth.txt", "groundtruth.txt", "randomization.json",
                 "scenario.json"):
        assert (a / name).read_bytes() == (b / name).read_bytes(), name
    for fa, fb in zip(sorted((a / "depth").iterdir()), sorted((b / "depth").iterdir()), strict=True):
        assert fa.read_bytes() == fb.read_bytes()
    r = load_randomization(a / "randomization.json")
    assert r == draw_randomization(seed) and r.seed == seed
    assert randomized_scenario(r, 2) == randomized_scenario(seed, 2)
    assert json.loads((a / "randomization.json").read_text())["sensor"]["focal_px"] == r.sensor.focal_px
    # camera.json describes what was rendered
    cam = load_camera(a / "camera.json")
    assert (cam.depth.width, cam.depth.height, cam.depth.fx, cam.depth.depth_scale) == (
        r.sensor.width_px, r.sensor.height_px, r.sensor.focal_px, r.sensor.depth_scale_per_m)
    assert np.allclose(cam.depth_to_rgb.t, r.sensor.depth_to_rgb_t_m)
    frames = list(FlightReader(a))
    assert frames[0].depth.shape == (r.sensor.height_px, r.sensor.width_px)
    assert frames[0].rgb.shape[:2] == (r.sensor.rgb_height_px, r.sensor.rgb_width_px)
    z = cam.depth_to_metres(frames[0].depth)
    assert np.median(z[z > 0]) == pytest.approx(r.flight.altitude_m, rel=0.15)
    assert mission_for_flight(a).pipe_diameter == r.scene.pipe_diameter_m
    # another seed is another flight
    assert draw_randomization(seed + 1) != r


def test_no_pipe_flight_with_baits_has_no_pipeline_in_its_labels(tmp_path) -> None:
    seed = first_seed(lambda r: not r.scene.pipe and "pipe_on_ground" in r.scene.baits)
    out = record_randomized(seed, tmp_path / "f", frames=3, log_every=0)
    labels = read_labels(out)
    assert all(not lb["pipeline"] and lb["segments"] == [] for lb in labels)
    assert all(o["distance_to_pipeline"] is None and not o["in_row"] for lb in labels for o in lb["intruders"])
    hoses = [o for lb in labels for o in lb["intruders"] if o["class"] == "hose"]
    assert hoses and not any(o["third_party"] for o in hoses)  # the pipe on the ground is bait, not pipeline


def test_bait_and_occluder_labels_in_a_pipe_flight(tmp_path) -> None:
    seed = first_seed(lambda r: r.scene.pipe and "pipe_on_ground" in r.scene.baits and r.scene.occluders > 0
                      and abs(r.scene.bend_deg) < 30)
    scen = randomized_scenario(seed, 4)
    out = record_randomized(seed, tmp_path / "f", frames=4, log_every=0)
    labels = read_labels(out)
    route = np.array(scen.scene.pipelines[0].route)
    assert any(lb["pipeline"] for lb in labels)
    reader = FlightReader(out)
    for lb, fr in zip(labels, reader, strict=True):
        # every labelled segment lies on the pipe's route (not on the pipe lying on the ground)
        for seg in lb["segments"]:
            p = fr.pose.apply(np.asarray(seg["endpoints"]))  # camera -> world
            d = np.min([_dist_to_polyline(q[:2], route) for q in p])
            assert d < 0.005
            assert 0.02 - 0.005 < seg["height"] < 0.08
        for o in lb["intruders"]:
            dist = o["distance_to_pipeline"]
            assert dist is not None and o["in_row"] == (dist <= 0.15)
    # occluders are third-party objects touching the right-of-way
    occ = {o["id"]: o for lb in labels for o in lb["intruders"] if o["third_party"] and o["in_row"]}
    assert occ


def _dist_to_polyline(p: np.ndarray, line: np.ndarray) -> float:
    best = np.inf
    for a, b in zip(line[:-1], line[1:], strict=True):
        v = b - a
        t = np.clip((p - a) @ v / (v @ v), 0, 1)
        best = min(best, float(np.linalg.norm(p - (a + t * v))))
    return best


def test_trench_lowers_the_ground_along_its_line_with_an_exact_gradient() -> None:
    g = Ground(trenches=[Trench(x0=-0.5, y0=0.0, x1=0.5, y1=0.0, sigma=0.02, amplitude=-0.01)])
    w = compile_scene(Scene(ground=g, bounds=(-1, 1, -1, 1)))
    assert float(w.ground.height(0.0, 0.0)) == pytest.approx(-0.01)
    assert float(w.ground.height(0.0, 0.02)) == pytest.approx(-0.01 * np.exp(-0.5))
    assert float(w.ground.height(0.0, 0.2)) == pytest.approx(0.0, abs=1e-12)
    x, y, e = 0.55, 0.015, 1e-6
    gx, gy = w.ground.gradient(x, y)
    assert float(gx) == pytest.approx((w.ground.height(x + e, y) - w.ground.height(x - e, y)) / (2 * e), rel=1e-4)
    assert float(gy) == pytest.approx((w.ground.height(x, y + e) - w.ground.height(x, y - e)) / (2 * e), rel=1e-4)


def test_grass_texture_roughens_the_ground_depth_but_keeps_its_plane() -> None:
    from onboard.sim.scenarios import make_scenario
    from onboard.sim.source import Simulator
    from onboard.sim.trajectory import camera_pose_from_vehicle

    def ground_depth(roughness: float) -> np.ndarray:
        scene = Scene(ground=Ground(roughness=roughness, roughness_scale=0.004, texture="dirt"), bounds=(-1, 1, -1, 1))
        sim = Simulator(make_scenario(scene), resolution=0.5, noise=False)
        pose = camera_pose_from_vehicle([0.0, 0.0, -1.0], 0.0, 0.0, 0.0, sim.camera)
        return sim.render_passes(pose)[0].depth

    bare, grass = ground_depth(0.0), ground_depth(0.002)
    d = grass - bare
    assert np.std(d) == pytest.approx(0.002, rel=0.25) and abs(np.mean(d)) < 3e-4
    assert np.std(bare - 1.0) < 1e-5
