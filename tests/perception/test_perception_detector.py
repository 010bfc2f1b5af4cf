"""The depth detector end to end on analytic scenes whose answer is known."""

from __future__ import annotations

import math

import numpy as np
import pytest
from synthscene import VGA, Pipe, Scene, camera_pose, render

from onboard.camera import CameraModel, DepthIntrinsics, Intrinsics
from onboard.mission import Mission
from onboard.perception import PipelineDetector
from onboard.perception.evaluate import evaluate
from onboard.sources import Frame


def _errors(det, label) -> tuple[float, float]:
    """Worst endpoint error (m) over matched segments, worst segment height error (m)."""
    ev = evaluate([det], [{"frame": det.frame, **label}], Mission(), VGA)
    assert ev.missed_segments == 0 and ev.spurious_segments == 0, ev
    worst = max(abs(v) for v in ev.endpoints.mean[:2]) + max(ev.endpoints.std[:2])
    return worst, abs(ev.segment_height_error[0]) + ev.segment_height_error[1]


def test_rig_scene_pipe_with_a_bend_is_found_to_millimetres(rig_render) -> None:
    det = PipelineDetector(VGA, Mission())
    res = det.detect(rig_render.depth, index=0)
    assert res.pipeline and res.reason is None
    assert len(res.segments) == 2  # the bend is reported as two straight segments
    xy_err, h_err = _errors(res, rig_render.label)
    assert xy_err < 0.006 and h_err < 0.002
    np.testing.assert_allclose(res.plane, rig_render.label["plane"], atol=2e-3)
    # the segments meet at the bend vertex
    ends = np.array([s.endpoints for s in res.segments]).reshape(-1, 3)
    d = np.linalg.norm(ends[:, None] - ends[None], axis=2) + np.eye(4) * 9
    assert d.min() < 1e-6


def test_bait_objects_are_not_pipes(bait_render) -> None:
    """A hose of the pipe's own diameter lying on the ground, the simulator's low wall (7.6 mm
    coping), a wide low wall and a building edge."""
    det = PipelineDetector(VGA, Mission())
    res = det.detect(bait_render.depth, index=0)
    assert not res.pipeline and res.segments == []
    assert res.reason


@pytest.mark.parametrize(
    "case",
    [
        dict(roll=math.radians(10), pitch=0.0, slope=0.0, holes=0.0),
        dict(roll=0.0, pitch=math.radians(-10), slope=0.0, holes=0.0),
        dict(roll=math.radians(-7), pitch=math.radians(7), slope=math.radians(10), holes=0.05),
    ],
    ids=["roll10", "pitch-10", "tilt7-slope10-holes5"],
)
def test_robust_to_attitude_slope_and_holes(case) -> None:
    scene = Scene(pipes=[Pipe([(-1.5, 0.02), (1.5, -0.05)], height=0.05)], slope=case["slope"])
    pose = camera_pose((0.0, 0.0, 1.0), yaw=0.3, roll=case["roll"], pitch=case["pitch"])
    r = render(scene, pose, holes=case["holes"], seed=11, rgb=False)
    det = PipelineDetector(VGA, Mission())
    res = det.detect(r.depth)
    assert res.pipeline, res.reason
    xy_err, h_err = _errors(res, r.label)
    assert xy_err < 0.01 and h_err < 0.005


def test_temporal_prior_is_used_on_the_next_frame(rig_render) -> None:
    det = PipelineDetector(VGA, Mission())
    det.debug = {}
    det.detect(rig_render.depth, index=0)
    first = det.debug["fit"]
    det.detect(rig_render.depth, index=1)
    second = det.debug["fit"]
    assert second.from_prior and second.iterations < first.iterations
    det.reset()
    det.detect(rig_render.depth, index=2)
    assert not det.debug["fit"].from_prior


def test_frame_objects_and_metric_depth_are_accepted(rig_render) -> None:
    det = PipelineDetector(VGA, Mission())
    res = det.detect(Frame(index=7, timestamp=0.0, depth=rig_render.depth))
    assert res.frame == 7 and res.pipeline
    z = rig_render.depth.astype(np.float32) / 1000.0
    res2 = PipelineDetector(VGA, Mission()).detect(z, index=3)
    assert res2.pipeline and len(res2.segments) == len(res.segments)
    assert set(res.stages_ms) >= {"depth", "plane", "height", "edges", "lines", "verify"}


@pytest.mark.parametrize(
    ("depth", "reason"),
    [
        (np.zeros((480, 640), np.uint16), "no valid depth"),
        (np.zeros((240, 320), np.uint16), "320x240"),
        (np.where(np.random.default_rng(0).random((480, 640)) < 0.01, 1000, 0).astype(np.uint16), "too little valid"),
        (np.zeros((480, 640, 3), np.uint8), "640x480x3"),
        (np.full((480, 640), "x"), "unsupported type"),
        (None, "a scalar"),
    ],
    ids=["all-zero", "wrong-size", "1pct-valid", "rgb-given", "strings", "none"],
)
def test_bad_frames_give_a_reason_not_an_exception(depth, reason) -> None:
    res = PipelineDetector(VGA, Mission()).detect(depth, index=0)
    assert not res.pipeline and res.segments == []
    assert reason in res.reason


def test_a_wall_filling_the_view_gives_no_ground_plane() -> None:
    det = PipelineDetector(VGA, Mission())
    xr = (np.arange(640) - 319.5) / 570.3
    z = np.broadcast_to((0.8 / (1.0 + 0.9 * xr))[None, :], (480, 640))  # a plane tilted 42 deg: not the ground
    res = det.detect((z * 1000).astype(np.uint16))
    assert not res.pipeline and res.reason == "no ground plane"


def test_unknown_parameter_is_rejected() -> None:
    with pytest.raises(TypeError, match="unknown detector parameter"):
        PipelineDetector(VGA, Mission(), pipe_diameter=0.01)
    with pytest.raises(ValueError):
        PipelineDetector(VGA, Mission(), line_method="sobel")


def test_same_code_at_full_scale() -> None:
    """1.2 m pipe 2.5 m above the ground seen from 50 m by a long-range sensor (noise / 50)."""
    cam = CameraModel(depth=DepthIntrinsics(640, 480, 570.3, 570.3, 319.5, 239.5, 500.0, 10.0, 100.0),
                      rgb=Intrinsics(640, 480, 570.3, 570.3, 319.5, 239.5))
    mission = Mission(pipe_diameter=1.2, pipe_max_height=4.0, row_distance=10.0, min_visible_length=15.0)
    scene = Scene(pipes=[Pipe([(-80.0, 1.0), (10.0, -2.0), (60.0, 20.0)], diameter=1.2, height=2.5,
                              post_spacing=12.0, post_diameter=0.45),
                         Pipe([(-30.0, -12.0), (30.0, -14.0)], diameter=0.8, lying=True)])
    r = render(scene, camera_pose((0.0, 0.0, 50.0), yaw=0.1, roll=math.radians(4)), cam, holes=0.01, seed=4,
               min_visible_length=15.0, rgb=False, noise_scale=50.0)
    res = PipelineDetector(cam, mission).detect(r.depth)
    assert res.pipeline, res.reason
    ev = evaluate([res], [{"frame": 0, **r.label}], mission, cam)
    assert ev.spurious_segments == 0 and ev.matched_segments >= 1
    assert max(abs(v) for v in ev.endpoints.mean[:2]) + max(ev.endpoints.std[:2]) < 0.5  # 1 cm at 1:50
    assert abs(ev.segment_height_error[0]) < 0.25


def test_another_camera_and_depth_scale() -> None:
    """A RealSense-like 848x480 camera with TUM's depth scale (5000 units per metre), from 0.8 m."""
    cam = CameraModel(depth=DepthIntrinsics(848, 480, 425.0, 425.0, 423.5, 239.5, 5000.0, 0.2, 6.0),
                      rgb=Intrinsics(848, 480, 425.0, 425.0, 423.5, 239.5))
    scene = Scene(pipes=[Pipe([(-1.0, 0.0), (1.0, 0.05)], height=0.05)])
    r = render(scene, camera_pose((0.0, 0.0, 0.8), yaw=1.2, pitch=math.radians(5)), cam, holes=0.03, seed=8,
               rgb=False, noise_scale=2.0)
    res = PipelineDetector(cam, Mission()).detect(r.depth)
    assert res.pipeline, res.reason
    xy_err, h_err = _errors_cam(res, r.label, cam)
    assert xy_err < 0.01 and h_err < 0.005


def _errors_cam(det, label, cam) -> tuple[float, float]:
    ev = evaluate([det], [{"frame": det.frame, **label}], Mission(), cam)
    assert ev.missed_segments == 0 and ev.spurious_segments == 0, ev
    return (max(abs(v) for v in ev.endpoints.mean[:2]) + max(ev.endpoints.std[:2]),
            abs(ev.segment_height_error[0]) + ev.segment_height_error[1])


@pytest.mark.parametrize("seed", [1, 2])
def test_wide_pipe_sampled_strip_matches_full_resolution(seed, monkeypatch) -> None:
    """A 5 cm pipe from 1 m is ~28 px wide: verification samples its strip every ~2.4 px (and
    refines the ends on full-resolution pixels); the result matches the every-pixel strip."""
    import functools

    import onboard.perception.detector as detector_mod
    from onboard.perception import verify

    mission = Mission(pipe_diameter=0.05, pipe_max_height=0.25, row_distance=0.5, min_visible_length=0.3)
    scene = Scene(pipes=[Pipe([(-0.15, -0.9), (0.05, 0.1), (0.3, 0.2)], diameter=0.05, height=0.12,
                              post_spacing=0.5, post_diameter=0.02)])  # one end inside the view
    r = render(scene, camera_pose((0.0, 0.0, 1.0), yaw=0.3 + seed, roll=math.radians(3)), VGA, holes=0.02,
               seed=seed, rgb=False)
    sampled = PipelineDetector(VGA, mission).detect(r.depth)
    monkeypatch.setattr(detector_mod, "extend_axis", functools.partial(verify.extend_axis, samples_across=1e6))
    full = PipelineDetector(VGA, mission).detect(r.depth)
    for res in (sampled, full):
        assert res.pipeline and len(res.segments) == 2, res.reason
        ev = evaluate([res], [{"frame": 0, **r.label}], mission, VGA)
        assert ev.spurious_segments == 0 and ev.missed_segments == 0
        assert max(abs(v) for v in ev.endpoints.mean[:2]) + max(ev.endpoints.std[:2]) < 0.003
        assert abs(ev.segment_height_error[0]) + ev.segment_height_error[1] < 0.001
    a = np.sort(np.array([s.endpoints for s in sampled.segments]).reshape(-1, 3), axis=0)
    b = np.sort(np.array([s.endpoints for s in full.segments]).reshape(-1, 3), axis=0)
    np.testing.assert_allclose(a, b, atol=0.002)


def test_steep_rim_pairs_are_rejected_before_the_cylinder_fit(rig_render) -> None:
    """A pair whose rims climb at three times the admissible axis slope (an excavator's boom) is
    rejected from the pair alone; the same pair along the ground is the pipe."""
    from onboard.perception import verify

    det = PipelineDetector(VGA, Mission())
    det.debug = {}
    det.detect(rig_render.depth, index=0)
    cand, axis = next((c, a) for c, a in det.debug["cands"] if a is not None and "reason" not in a.meta)
    tol, plane = det.debug["tol"], det.debug["plane"]
    z = VGA.depth_to_metres(rig_render.depth)
    n = np.asarray(plane[:3])
    rise = 0.35 * cand.length  # slope 0.35 > 3 x tol.max_slope
    steep = verify.PairCandidate(cand.p0, cand.p1 + rise * n, cand.spacing, cand.pair, cand.rim_heights)
    rejected = verify.extend_axis(steep, z, VGA, plane, tol)
    assert rejected is not None and rejected.meta["reason"].startswith("not along the ground (pair slope")
    again = verify.extend_axis(cand, z, VGA, plane, tol)
    assert again is not None and "reason" not in again.meta
    np.testing.assert_allclose(again.coef, axis.coef, atol=1e-9)  # the detector's own fit (its ends move to the bend)


# ---------------------------------------------------------------- measured tolerances (issue #14)
_CAM5000 = CameraModel(depth=DepthIntrinsics(640, 480, 600.0, 600.0, 325.0, 236.0, 5000.0, 0.3, 5.0),
                       rgb=Intrinsics(640, 480, 600.0, 600.0, 325.0, 236.0))


@pytest.mark.parametrize("seed", [1, 2])
def test_fattened_active_stereo_pipe_is_found_by_the_measured_tolerances(seed) -> None:
    """Another sensor: 600 px focal length, 5000 units/m, active-stereo noise (correlated, z^2 /
    (f b)), every depth edge fattened by a pixel. The first pass (the fixed rules of issue #3)
    finds no pipe; the second, whose rim spacing, edge zones and crown test follow what it
    measures on the frame, finds both arms of the bend to under a centimetre."""
    from synthscene import EdgeModel

    scene = Scene(pipes=[Pipe([(-1.5, 0.02), (0.05, 0.0), (1.0, 0.4)], height=0.045)], slope=math.radians(3))
    r = render(scene, camera_pose((0.0, 0.0, 1.05), yaw=0.4 + seed, roll=math.radians(3)), _CAM5000, holes=0.02,
               seed=seed, rgb=False, edges=EdgeModel(shift_px=1, stereo=True))
    det = PipelineDetector(_CAM5000, Mission())
    det.debug = {}
    res = det.detect(r.depth)
    assert res.pipeline, res.reason
    assert det.debug["tol"].edge_model  # found by the second pass: the first one missed it
    ev = evaluate([res], [{"frame": 0, **r.label}], Mission(), _CAM5000)
    assert ev.matched_segments == 2 and ev.spurious_segments == 0
    assert max(abs(v) for v in ev.endpoints.mean[:2]) + max(ev.endpoints.std[:2]) < 0.01
    assert abs(ev.segment_height_error[0]) < 0.005


@pytest.mark.parametrize("seed", [5, 6])
def test_baits_stay_rejected_with_another_sensors_noise(seed) -> None:
    """Hoses of 12 and 16 mm on the ground, the 7.6 mm coping, a 3 cm wall, a curb of the pipe's own
    12 mm width and 3 cm height, a building edge; active-stereo noise at 5000 units/m, where the
    second pass runs (the first finds nothing)."""
    from synthscene import Box, EdgeModel

    scene = Scene(
        pipes=[Pipe([(-0.6, 0.05), (0.6, -0.02)], diameter=0.012, lying=True),
               Pipe([(-0.5, -0.2), (0.4, -0.3)], diameter=0.016, lying=True)],
        boxes=[Box((0.1, 0.25), (0.6, 0.0076, 0.022), 0.05), Box((-0.1, -0.35), (0.5, 0.03, 0.04), 0.3),
               Box((0.3, 0.1), (0.6, 0.012, 0.03), -0.2), Box((0.45, 0.55), (0.5, 0.5, 0.3), 0.2)],
        slope=np.radians(4.0))
    r = render(scene, camera_pose((0.0, 0.0, 1.1), roll=np.radians(3), yaw=seed), _CAM5000, holes=0.02, seed=seed,
               rgb=False, edges=EdgeModel(stereo=True))
    res = PipelineDetector(_CAM5000, Mission()).detect(r.depth)
    assert not res.pipeline and res.segments == [], res.segments


def test_depth_step_is_measured_not_assumed() -> None:
    """The quantisation step at range comes from the readings: the unit at 5000 units/m, the
    disparity step (2.85e-3 z^2) of a Kinect-like sensor even though its unit is 1 mm."""
    from onboard.perception.detector import depth_step

    rng = np.random.default_rng(0)
    z = 1.0 + 0.01 * rng.standard_normal(5000)
    fine = np.round(z * 5000.0).astype(np.float32) / 5000.0
    assert depth_step(fine, 1.0, 1 / 5000.0) == pytest.approx(2e-4, rel=0.01)
    delta = 2.85e-3
    kinect = (1.0 / (np.round(1.0 / (z * delta)) * delta)).astype(np.float32)
    kinect = np.round(kinect * 1000.0).astype(np.float32) / 1000.0
    assert depth_step(kinect, 1.0, 1e-3) == pytest.approx(2.85e-3, abs=1.1e-3)


def _tof(raw: np.ndarray, cam: CameraModel, seed: int) -> np.ndarray:
    """A clean render through the project's time-of-flight model (:mod:`onboard.sim.noise`): range
    noise 1.5 mm at 1 m growing to the corners, 80 % of the depth-edge pixels flying."""
    from onboard.sim.noise import flying_pixels, tof_depth

    rng = np.random.default_rng(seed)
    z = cam.depth_to_metres(raw)
    z = tof_depth(flying_pixels(z, 0.8, rng), 0.0015, 0.7, rng)
    return np.where(z > 0, np.round(z * cam.depth.depth_scale), 0).astype(np.uint16)


@pytest.mark.parametrize("seed", [3, 4])
def test_tof_flying_pixels_are_the_sensors_edge_not_solid_matter(seed) -> None:
    """Time of flight: the mixed readings on the silhouette (flying pixels) lie under the pipe's
    edges at every height. The issue-#3 rules take them for a wall's face ("solid below") and a
    poor cylinder; the second pass counts solid matter only on rays beside the silhouette's mixed
    pixels and measures the residual and the crown clear of them: the pipe is found, every detected
    end within a centimetre of the true axis, heights to 5 mm. (Known limit: flying pixels on both
    sides of the silhouette can also read as an object lying across the pipe and split the run in
    pieces, seed 3; shifting that test past them let a stereo bait through, so it was not shipped.)"""
    scene = Scene(pipes=[Pipe([(-1.2, 0.02), (1.2, -0.05)], height=0.045)], slope=math.radians(2))
    r = render(scene, camera_pose((0.0, 0.0, 1.05), yaw=0.3 + seed, roll=math.radians(2)), _CAM5000, noise=False,
               seed=seed, rgb=False)
    det = PipelineDetector(_CAM5000, Mission())
    det.debug = {}
    res = det.detect(_tof(r.depth, _CAM5000, seed))
    assert res.pipeline, res.reason
    assert det.debug["tol"].edge_model  # the first pass missed it
    ev = evaluate([res], [{"frame": 0, **r.label}], Mission(), _CAM5000)
    assert ev.matched_segments == 1
    assert abs(ev.segment_height_error[0]) < 0.005
    (a, b), = (np.asarray(s["endpoints"], dtype=np.float64) for s in r.label["segments"])
    u = (b - a) / np.linalg.norm(b - a)
    for seg in res.segments:
        off = seg.endpoints - a
        lateral = np.linalg.norm(off - np.outer(off @ u, u), axis=1)
        assert lateral.max() < 0.01, lateral


@pytest.mark.xfail(reason="issue #14: under ToF flying pixels one bait of this scene passes as a pipe (seeds 5 and 6 "
                          "with the second pass's mixed-pixel rules, seed 6 before them): known defect, not fixed",
                   strict=False)
@pytest.mark.parametrize("seed", [5, 6])
def test_baits_stay_rejected_under_tof_flying_pixels(seed) -> None:
    """The bait scene of the stereo test through the time-of-flight model: hoses, coping, walls,
    a curb of the pipe's width, a building edge should stay rejected."""
    from synthscene import Box

    scene = Scene(
        pipes=[Pipe([(-0.6, 0.05), (0.6, -0.02)], diameter=0.012, lying=True),
               Pipe([(-0.5, -0.2), (0.4, -0.3)], diameter=0.016, lying=True)],
        boxes=[Box((0.1, 0.25), (0.6, 0.0076, 0.022), 0.05), Box((-0.1, -0.35), (0.5, 0.03, 0.04), 0.3),
               Box((0.3, 0.1), (0.6, 0.012, 0.03), -0.2), Box((0.45, 0.55), (0.5, 0.5, 0.3), 0.2)],
        slope=np.radians(4.0))
    r = render(scene, camera_pose((0.0, 0.0, 1.1), roll=np.radians(3), yaw=seed), _CAM5000, noise=False, seed=seed,
               rgb=False)
    res = PipelineDetector(_CAM5000, Mission()).detect(_tof(r.depth, _CAM5000, seed))
    assert not res.pipeline and res.segments == [], res.segments
