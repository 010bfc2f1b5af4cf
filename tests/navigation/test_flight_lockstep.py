"""Whole flights in simulated time (no MAVLink): the rig-3seg route, truth perception and the real detector."""

from __future__ import annotations

import numpy as np
import pytest

from onboard.geometry import point_segment_distance
from onboard.navigation.closed_loop import make_feed
from onboard.navigation.course import offset_course
from onboard.navigation.lockstep import lockstep_flight
from onboard.navigation.navigator import NavigatorConfig
from onboard.navigation.report import corner_tads, course_errors
from onboard.navigation.truth import TruthPerception


def _metrics(res, route: np.ndarray, cfg: NavigatorConfig) -> tuple[float, float, float]:  # noqa: ANN001
    course = offset_course(route, cfg.cross_follow)
    d, _, straight = course_errors(res.track[:, 1:], course, corner_tads(course, cfg.speed, cfg.rate_of_turn),
                                   settle=cfg.speed, end_margin=0.05)
    pipe = np.column_stack([route, np.zeros(len(route))])
    p3 = np.column_stack([res.track[:, 1:], np.zeros(len(res.track))])
    clearance = min(point_segment_distance(p3, a, b).min() for a, b in zip(pipe[:-1], pipe[1:], strict=True))
    return float(np.sqrt(np.mean(d[straight] ** 2))), float(d[straight].max()), float(clearance)


@pytest.fixture(scope="module")
def truth_feed():  # noqa: ANN201
    return make_feed("truth", "rig-3seg", resolution=0.5)


@pytest.mark.parametrize("frame", ["world", "body"])
def test_rig_route_truth_perception(truth_feed, frame: str) -> None:  # noqa: ANN001
    cfg = NavigatorConfig(frame=frame)
    res = lockstep_flight(truth_feed, TruthPerception(truth_feed.route, 0.05, truth_feed.camera).detect, cfg)
    assert res.completed
    rms, mx, clearance = _metrics(res, truth_feed.route, cfg)
    assert rms <= 0.01 and mx <= 0.03
    assert clearance >= 0.15  # never over the pipe
    course = offset_course(truth_feed.route, cfg.cross_follow)
    assert np.linalg.norm(res.track[-1, 1:] - course[-1]) <= 0.05  # loitering at the last course waypoint
    turns = [e for e in res.navigator.events if e[1] == "turning"]
    assert len(turns) == 2


def test_blackout_loiters_within_half_a_second_and_resumes(truth_feed) -> None:  # noqa: ANN001
    cfg = NavigatorConfig()
    res = lockstep_flight(truth_feed, TruthPerception(truth_feed.route, 0.05, truth_feed.camera).detect, cfg,
                          blackouts=[(12.0, 2.0)])
    assert res.completed
    ev = res.navigator.events
    loiter = next(e for e in ev if e[1] == "loitering")
    assert loiter[2] == "sensor blackout" and 12.0 <= loiter[0] <= 12.5
    resume = next(e for e in ev if e[0] > loiter[0] and e[1] == "following")
    assert 14.0 <= resume[0] <= 14.5
    # the vehicle really stops while loitering
    t, n, e = res.track.T
    sel = (t > loiter[0] + 1.0) & (t < 14.0)
    assert np.hypot(np.diff(n[sel]), np.diff(e[sel])).sum() < 0.02


def test_rig_route_simulator_and_detector() -> None:
    """The real chain: ray-cast depth with sensor noise and clutter -> depth detector -> navigator."""
    from onboard.perception.detector import PipelineDetector

    feed = make_feed("sim", "rig-3seg", resolution=0.5)
    cfg = NavigatorConfig(speed=0.25, rate_of_turn=1.0)
    det = PipelineDetector(feed.camera, feed.mission)
    res = lockstep_flight(feed, det.detect, cfg, frame_every=3, max_time=40.0)
    assert res.completed
    rms, mx, clearance = _metrics(res, feed.route, cfg)
    assert rms <= 0.02 and mx <= 0.06, (rms, mx)
    assert clearance >= 0.12
    seen = [r["visible"] for r in res.rows if r["state"] in ("following", "turning")]
    assert np.mean(seen) >= 0.98


def test_truth_route_matches_the_simulator_scenario() -> None:
    from onboard.navigation.closed_loop import RIG_3SEG_ROUTE
    from onboard.sim.scenarios import get_scenario

    sc = get_scenario("rig-3seg")
    np.testing.assert_allclose(RIG_3SEG_ROUTE, np.asarray(sc.scene.pipelines[0].route), atol=1e-9)
    assert sc.trajectory.offset == pytest.approx(0.20) and sc.trajectory.altitude == pytest.approx(1.0)
