"""Visible-light method, the evaluator's tables, and the detect/evaluate commands on a recorded flight."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from synthscene import VGA, Pipe, Scene, camera_pose, render

from onboard.cli import main as onboard_main
from onboard.mission import Mission
from onboard.perception import PipelineDetection, PipeSegment, RgbPipelineDetector, evaluate, load_route
from onboard.perception.evaluate import format_report
from onboard.perception.rgb_method import Route, perpendicular_offsets
from onboard.sources import Frame

FLIGHT = Path(__file__).resolve().parents[1] / "data" / "sim-rig-mix"


# ------------------------------------------------------------------ rgb method
@pytest.fixture(scope="module")
def rgb_case():
    scene = Scene(pipes=[Pipe([(-1.2, 0.03), (1.2, -0.04)], height=0.05)])
    pose = camera_pose((0.0, 0.0, 1.0), yaw=0.2, roll=math.radians(3))
    r = render(scene, pose, noise=False, seed=2)
    route = Route([scene.pipe_axis(scene.pipes[0])], [np.full(2, 0.05)], up=np.array([0.0, 0.0, 1.0]))
    return r, route


def test_rgb_method_finds_the_known_route_in_the_image(rgb_case) -> None:
    r, route = rgb_case
    det = RgbPipelineDetector(VGA, Mission(), route=route)
    res = det.detect(Frame(0, 0.0, r.depth, r.rgb, r.pose))
    assert res.pipeline, res.reason
    ev = evaluate([res], [{"frame": 0, **r.label}], Mission(), VGA)
    assert ev.matched_segments == 1
    assert max(abs(v) for v in ev.endpoints.mean[:2]) < 0.01
    np.testing.assert_allclose(res.plane, r.label["plane"], atol=1e-6)


def test_rgb_method_says_what_is_missing(rgb_case, tmp_path) -> None:
    r, route = rgb_case
    with pytest.raises(ValueError, match="needs the pipeline route"):
        RgbPipelineDetector(VGA, Mission(), route=None)
    with pytest.raises(ValueError, match="needs the pipeline route"):
        load_route(None, Mission())
    det = RgbPipelineDetector(VGA, Mission(), route=route)
    res = det.detect(Frame(0, 0.0, r.depth, r.rgb, None))
    assert not res.pipeline and "pose" in res.reason
    assert "RGB" in det.detect(Frame(0, 0.0, r.depth, None, r.pose)).reason
    (tmp_path / "route.json").write_text(json.dumps({"up": [0, 0, 1], "pipelines": [{"points": [[0, 0], [1, 0]], "height": 0.05}]}))
    rt = load_route(tmp_path / "route.json")
    np.testing.assert_allclose(rt.polylines[0][:, 2], 0.05)
    assert load_route(None, Mission(route=[[0, 0, 0.05], [1, 0, 0.05]])).polylines[0].shape == (2, 3)
    with pytest.raises(ValueError, match="route file not found"):
        load_route(tmp_path / "nope.json")


@settings(max_examples=40, deadline=None)
@given(x=st.floats(-5, 5), y=st.floats(-5, 5), ang=st.floats(0, 2 * math.pi), off=st.floats(-2, 2))
def test_perpendicular_offsets_are_signed_distances(x, y, ang, off) -> None:
    a = np.array([x, y])
    d = np.array([math.cos(ang), math.sin(ang)])
    nrm = np.array([-d[1], d[0]])
    p = a + 3.0 * d + off * nrm
    assert perpendicular_offsets(p[None], a, a + 2 * d)[0] == pytest.approx(off, abs=1e-9)


# ------------------------------------------------------------------ evaluator
def _lab(frame: int, present: bool, segs=()) -> dict:
    return {"frame": frame, "pipeline": present, "plane": [0, 0, -1, 1.0],
            "segments": [{"endpoints": s, "height": 0.05} for s in segs]}


def _det(frame: int, present: bool, segs=()) -> PipelineDetection:
    return PipelineDetection(frame, present, plane=np.array([0, 0, -1, 1.0]),
                             segments=[PipeSegment(np.asarray(s, float), 0.05, 1.0) for s in segs], ms=5.0 + frame)


def test_table_7_2_counts_and_the_thesis_definitions() -> None:
    labels = [_lab(i, i < 8) for i in range(12)]  # 8 present, 4 absent
    dets = [_det(i, p) for i, p in enumerate([1, 1, 1, 1, 1, 1, 0, 0, 1, 0, 0, 0])]  # 6 TP, 2 FN, 1 FP, 3 TN
    ev = evaluate(dets, labels)
    assert (ev.tp, ev.fn, ev.fp, ev.tn) == (6, 2, 1, 3)
    assert ev.sensitivity == pytest.approx(6 / 8) and ev.specificity == pytest.approx(3 / 4)
    assert ev.false_positive == pytest.approx(1 / 7)  # thesis: FP / (FP + TP)
    assert ev.false_negative == pytest.approx(2 / 5)  # thesis: FN / (FN + TN)
    assert ev.fpr == pytest.approx(1 / 4) and ev.fnr == pytest.approx(2 / 8)
    assert ev.ms_median == pytest.approx(10.5)
    ev2 = evaluate(dets[:10], labels)  # two labelled frames without a detection: reported absent
    assert ev2.missing_detections == 2 and ev2.tn == 3


def test_table_7_3_endpoint_errors_matching_and_border_ends() -> None:
    seg = [[0.0, -0.1, 0.95], [0.0, 0.43, 0.95]]  # the second end lies on the bottom image border
    labels = [_lab(i, True, [seg]) for i in range(4)]
    off = np.array([0.002, -0.003, 0.0])
    dets = [_det(i, True, [np.array(seg)[::-1] + off + [0, 0, 0.001 * (i % 2)]]) for i in range(4)]  # reversed
    ev = evaluate(dets, labels, Mission(), VGA)
    assert ev.matched_segments == 4 and ev.missed_segments == 0 and ev.spurious_segments == 0
    np.testing.assert_allclose(ev.endpoints.mean[:2], off[:2], atol=1e-9)
    np.testing.assert_allclose(ev.endpoints.std[:2], 0.0, atol=1e-9)
    assert ev.endpoints.mean[2] == pytest.approx(-0.0005)  # height: distance to each own plane
    assert ev.border.n == 4 and ev.interior.n == 4
    assert ev.forward.truth_mean[1] == pytest.approx(-0.1)
    report = format_report(ev, "t")
    assert "Table 7-2" in report and "Table 7-3" in report and "time per frame" in report
    # a detection off to the side is spurious, the label segment missed
    far = [_det(0, True, [np.array(seg) + [0.2, 0, 0]])]
    ev3 = evaluate(far, labels[:1], Mission(), VGA)
    assert ev3.matched_segments == 0 and ev3.missed_segments == 1 and ev3.spurious_segments == 1


# ------------------------------------------------------------------ commands on the recorded flight
def test_detect_then_evaluate_the_recorded_flight(tmp_path, capsys) -> None:
    out = tmp_path / "p.jsonl"
    assert onboard_main(["detect", str(FLIGHT), "--out", str(out), "-q"]) == 0
    lines = [json.loads(x) for x in out.read_text().splitlines()]
    assert len(lines) == 20 and [d["frame"] for d in lines] == list(range(20))
    for d in lines:  # exactly the spec's "Pipeline endpoints" line
        assert set(d) == {"frame", "pipeline", "ms", "plane", "segments"}
        assert d["pipeline"] == bool(d["segments"])
        for s in d["segments"]:
            assert set(s) == {"endpoints", "height", "score"} and np.shape(s["endpoints"]) == (2, 3)
    capsys.readouterr()
    js = tmp_path / "e.json"
    assert onboard_main(["evaluate", str(FLIGHT), str(out), "--json", str(js)]) == 0
    printed = capsys.readouterr().out
    assert "Table 7-2" in printed and "Table 7-3" in printed
    ev = json.loads(js.read_text())
    assert ev["frames"] == 20 and ev["tp"] + ev["fn"] == 14
    assert ev["sensitivity"] >= 0.99 and ev["specificity"] >= 0.99
    assert all(abs(v) <= 0.01 for v in ev["endpoints"]["mean"][:2])
    assert all(v <= 0.01 for v in ev["endpoints"]["std"][:2])
    assert abs(ev["endpoints"]["mean"][2]) <= 0.005 and ev["endpoints"]["std"][2] <= 0.005
    assert ev["matched_segments"] >= 0.85 * ev["truth_segments"] and ev["spurious_segments"] <= 1


def test_detect_to_stdout_and_clear_errors(tmp_path, capsys) -> None:
    assert onboard_main(["detect", str(FLIGHT), "--out", "-", "--limit", "2", "-q", "--with-reason"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 2 and json.loads(lines[0])["frame"] == 0
    assert onboard_main(["detect", str(tmp_path / "nowhere"), "--out", "-", "-q"]) == 2
    assert "nowhere" in capsys.readouterr().err
    assert onboard_main(["detect", str(FLIGHT), "--out", "-", "--method", "rgb", "-q"]) == 2
    assert "needs the pipeline route" in capsys.readouterr().err
    assert onboard_main(["evaluate", str(FLIGHT), str(tmp_path / "none.jsonl")]) == 2
    assert onboard_main(["detect", str(FLIGHT), "--out", "-", "--param", "bogus=1", "-q"]) == 2
