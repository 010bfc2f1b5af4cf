"""Vision-only state estimate (thesis 7.5.2): synthetic poses -> height, attitude, pipe-relative position."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from navhelpers import rig_camera, seen

from onboard.camera import CameraModel, Extrinsics
from onboard.cli import main as onboard_main
from onboard.geometry import rotation_rpy
from onboard.navigation.closed_loop import camera_pose
from onboard.navigation.navigator import VehicleState
from onboard.navigation.state_eval import frame_state, score_frames
from onboard.navigation.vision_state import vision_state

FLIGHT = Path(__file__).resolve().parents[1] / "data" / "sim-rig-mix"
PIPE = np.array([[-3.0, 0.0], [3.0, 0.0]])  # straight pipe along north, 5 cm high


def _truth(vs: VehicleState, camera: CameraModel, pipe_height: float = 0.05) -> dict[str, float]:
    """The pose's own figures: height, attitude (level ground = ground plane), pipe-relative position."""
    assert vs.position is not None
    det = seen(PIPE, camera, vs)
    ends_w = camera_pose(vs.position, vs.roll, vs.pitch, vs.yaw, camera).apply(det.segments[0].endpoints)
    flip = math.cos(vs.yaw) < 0  # x_G points to the vehicle's front
    yaw = math.remainder(vs.yaw - (math.pi if flip else 0.0), 2 * math.pi)
    sign = -1.0 if flip else 1.0
    north = sign * (ends_w[:, 0] - vs.position[0])
    return {"height": -float(vs.position[2]), "roll": vs.roll, "pitch": vs.pitch, "yaw": yaw,
            "cross": sign * float(vs.position[1]), "along": float(north.max()), "behind": float(-north.min())}


def _check(est, truth: dict[str, float], tol_m: float = 1e-6, tol_rad: float = 1e-6) -> None:
    for k in ("height", "cross", "along", "behind"):
        assert abs(getattr(est, k) - truth[k]) <= tol_m, (k, getattr(est, k), truth[k])
    for k in ("roll", "pitch", "yaw"):
        assert abs(math.remainder(getattr(est, k) - truth[k], 2 * math.pi)) <= tol_rad, (k, getattr(est, k), truth[k])


def test_level_hover_beside_the_pipe() -> None:
    cam = rig_camera()
    vs = VehicleState(t=0.0, yaw=0.0, position=np.array([0.0, 0.2, -1.0]))
    det = seen(PIPE, cam, vs)
    est = vision_state(det.plane, [s.endpoints for s in det.segments], cam.camera_to_body)
    assert est is not None and est.segment == 0
    assert abs(est.height - 1.0) < 1e-9 and abs(est.cross - 0.2) < 1e-9  # 20 cm right of the pipe
    assert abs(est.roll) < 1e-9 and abs(est.pitch) < 1e-9 and abs(est.yaw) < 1e-9
    _check(est, _truth(vs, cam))


@settings(max_examples=60, deadline=None)
@given(roll=st.floats(-20, 20), pitch=st.floats(-20, 20), yaw=st.floats(-175, 175), cross=st.floats(-0.3, 0.3),
       alt=st.floats(0.7, 1.6), mount=st.sampled_from(["down", "tilted"]))
def test_estimate_equals_the_pose_over_attitudes(roll, pitch, yaw, cross, alt, mount) -> None:
    """Any attitude, heading either way along the pipe, any camera mount: exact with a perfect detection."""
    cam = rig_camera()
    if mount == "tilted":  # camera pitched 10 deg forward, rolled 4 deg, 8 cm ahead of and 3 cm below the body origin
        R = rotation_rpy(math.radians(4), math.radians(10), 0.0) @ cam.camera_to_body.R
        cam = CameraModel(depth=cam.depth, rgb=cam.rgb, camera_to_body=Extrinsics(R, [0.08, 0.0, 0.03]))
    vs = VehicleState(t=0.0, yaw=math.radians(yaw), position=np.array([0.1, cross, -alt]), roll=math.radians(roll),
                      pitch=math.radians(pitch))
    det = seen(PIPE, cam, vs)
    assume(det.segments and det.segments[0].length > 0.1)
    assume(abs(math.cos(vs.yaw)) > 0.2)  # pipe not across the vehicle (along the pipe is the flight direction)
    est = vision_state(det.plane, [s.endpoints for s in det.segments], cam.camera_to_body)
    assert est is not None
    truth = _truth(vs, cam)
    if mount == "tilted":
        truth["height"] = -float(vs.body_pose().apply(np.zeros((1, 3)))[0, 2])
    _check(est, truth)


@settings(max_examples=40, deadline=None)
@given(roll=st.floats(-25, 25), pitch=st.floats(-25, 25), seed=st.integers(0, 1000))
def test_noisy_plane_and_endpoints_stay_within_their_noise(roll, pitch, seed) -> None:
    """Plane normal tilted by 0.3 deg and endpoints moved by 5 mm: attitude within ~0.3 deg, height and
    cross within a few mm + the tilt's lever arm -- the estimate amplifies no error."""
    rng = np.random.default_rng(seed)
    cam = rig_camera()
    vs = VehicleState(t=0.0, yaw=0.1, position=np.array([0.0, 0.2, -1.0]), roll=math.radians(roll),
                      pitch=math.radians(pitch))
    det = seen(PIPE, cam, vs)
    assume(det.segments and det.segments[0].length > 0.3)
    n = det.plane[:3] + rng.normal(0, math.radians(0.3) / math.sqrt(3), 3)
    n /= np.linalg.norm(n)
    plane = np.array([*n, det.plane[3] + rng.normal(0, 0.003)])
    ends = det.segments[0].endpoints + rng.normal(0, 0.005 / math.sqrt(3), (2, 3))
    est = vision_state(plane, [ends], cam.camera_to_body)
    truth = _truth(vs, cam)
    tilt = math.radians(1.5)  # 5 sigma of the normal's tilt
    assert abs(est.height - truth["height"]) <= 0.015 + 1.0 * tilt * 0.5
    assert abs(est.cross - truth["cross"]) <= 0.03
    for k in ("roll", "pitch"):
        assert abs(getattr(est, k) - truth[k]) <= tilt
    assert abs(est.yaw - truth["yaw"]) <= math.radians(3.0)  # 7 mm over a >= 30 cm segment


def test_no_plane_no_estimate_and_no_pipe_attitude_only() -> None:
    cam = rig_camera()
    assert vision_state(None, [], cam.camera_to_body) is None
    assert vision_state(np.array([0.0, 0.0, 0.0, 1.0]), [], cam.camera_to_body) is None
    vs = VehicleState(t=0.0, yaw=0.4, position=np.array([0.0, 2.0, -1.2]), roll=0.05, pitch=-0.03)
    det = seen(PIPE, cam, vs)
    assert not det.segments
    est = vision_state(det.plane, [], cam.camera_to_body)
    assert abs(est.height - 1.2) < 1e-9 and abs(est.roll - 0.05) < 1e-9 and abs(est.pitch + 0.03) < 1e-9
    assert math.isnan(est.yaw) and math.isnan(est.cross) and est.segment is None


def test_truth_matching_scores_a_detection_error() -> None:
    """A detection 1 cm off sideways and 0.5 deg off in roll is scored as exactly that error."""
    cam = rig_camera()
    rows = []
    for k in range(10):
        vs = VehicleState(t=0.1 * k, yaw=0.0, position=np.array([0.01 * k, 0.2, -1.0]))
        det = seen(PIPE, cam, vs, frame=k)
        label = {"frame": k, "plane": det.plane.tolist(), "pipeline": True,
                 "segments": [{"endpoints": s.endpoints.tolist(), "height": 0.05} for s in det.segments]}
        R = rotation_rpy(0.0, math.radians(0.5), 0.0)  # about camera y = body -x: a 0.5 deg roll error
        det.plane = np.array([*(R @ det.plane[:3]), det.plane[3]])
        det.segments[0].endpoints = det.segments[0].endpoints + np.array([0.01, 0.0, 0.0])  # pipe 1 cm further right
        rows.append(frame_state(det, label, cam, 0.1 * k, (0.0, 0.0)))
    sc = score_frames(rows)
    n, _, _, _, mean, std, _ = sc.position["cross"]
    # cm: the vehicle 1 cm less right of the pipe, and the 0.5 deg roll moves the foot point by h tan(0.5 deg)
    assert n == 10 and abs(mean - (-1.0 + 100 * math.tan(math.radians(0.5)))) < 0.05 and std < 0.01
    assert abs(abs(sc.attitude["roll"][4]) - 0.5) < 0.01 and sc.attitude["roll"][5] < 1e-6
    assert sc.displacement["cross"][0] == 9 and abs(sc.displacement["cross"][4]) < 1e-6


def test_evaluate_prints_the_state_tables(tmp_path, capsys) -> None:
    """``onboard evaluate`` on the recorded flight with label-perfect detections: zero error, every table."""
    dets = tmp_path / "perfect.jsonl"
    with dets.open("w") as f:
        for line in (FLIGHT / "labels.jsonl").read_text().splitlines():
            lab = json.loads(line)
            f.write(json.dumps({"frame": lab["frame"], "pipeline": lab["pipeline"], "plane": lab["plane"], "ms": 1.0,
                                "segments": [{**s, "score": 1.0} for s in lab["segments"]]}) + "\n")
    js = tmp_path / "state.json"
    assert onboard_main(["evaluate", str(FLIGHT), str(dets), "--state-json", str(js)]) == 0
    out = capsys.readouterr().out
    for t in ("Table 7-2", "Table 7-3", "Table 7-5", "Table 7-6", "Table 7-7"):
        assert t in out
    res = json.loads(js.read_text())
    pos, att = res["table_7_5_position_cm"], res["table_7_7_attitude_deg"]
    assert pos["height"]["n"] == 20 and abs(pos["height"]["truth_mean"] - 120) < 5
    assert all(abs(pos[k]["err_rms"]) < 1e-3 for k in ("along", "cross", "height"))
    assert all(abs(att[k]["err_rms"]) < 1e-3 for k in ("roll", "pitch", "yaw"))
    assert att["roll_level"]["n"] == 20 and att["roll_level"]["err_std"] < 2.0  # level attitude from groundtruth.txt
    assert onboard_main(["evaluate", str(FLIGHT), str(tmp_path / "missing.jsonl")]) == 2
