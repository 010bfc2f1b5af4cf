"""The navigator's hold over a ground target (loiter on threat, issue 17 item 5) and the agent's
checks of the ground's ``loiter`` target parameters."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest
from navhelpers import rig_camera, seen, vehicle

from onboard.agent import GroundControl
from onboard.link import Command, CommandResult
from onboard.navigation.navigator import LoiterReason, Navigator, NavigatorConfig, NavState

CAM = rig_camera()
LONG = np.array([[0.0, 0.0], [3.0, 0.0]])


def _nav() -> Navigator:
    nav = Navigator(NavigatorConfig(), CAM)
    for i in range(3):
        vs = vehicle(1.0, 0.2, t=0.1 * i)
        nav.observe(vs.t, seen(LONG, CAM, vs, i), vs)
    return nav


def test_flies_to_the_target_holds_then_resumes() -> None:
    nav = _nav()
    nav.request_hold_at(np.array([1.3, 0.1]), hold_s=2.0, label="7")
    cmd = nav.step(0.3, vehicle(1.0, 0.2))
    assert cmd.kind == "velocity" and cmd.state is NavState.LOITERING and cmd.reason == LoiterReason.THREAT_TARGET
    v = cmd.velocity[:2]
    assert math.hypot(*v) == pytest.approx(nav.config.speed)  # capped at the cruise speed
    assert np.dot(v, [0.3, -0.1]) / (np.linalg.norm(v) * math.hypot(0.3, -0.1)) == pytest.approx(1.0)
    near = nav.step(0.4, vehicle(1.295, 0.1))
    assert np.linalg.norm(near.velocity[:2]) == pytest.approx(0.005, abs=1e-6)  # stop law: gain x 5 mm
    h = nav.hold
    assert h is not None and h.arrived_t == 0.4 and h.until == pytest.approx(2.4)
    assert nav.step(2.3, vehicle(1.3, 0.1)).reason == LoiterReason.THREAT_TARGET
    vs = vehicle(1.3, 0.1, t=2.45)
    nav.observe(2.45, seen(LONG, CAM, vs, 5), vs)
    nav.observe(2.46, seen(LONG, CAM, vs, 6), vs)
    after = nav.step(2.5, vs)
    assert nav.hold is None and nav.hold_log[0].ended_by == "timer"
    assert after.state is NavState.FOLLOWING  # the course is taken up again


def test_requests_queue_and_resume_clears_them() -> None:
    nav = _nav()
    assert nav.request_hold_at(np.array([1.3, 0.1]), 1.0) == 0
    assert nav.request_hold_at(np.array([1.5, 0.1]), 1.0) == 1
    nav.step(0.3, vehicle(1.3, 0.1))
    nav.step(1.4, vehicle(1.3, 0.1))  # first hold over: the second starts
    assert nav.hold is not None and nav.hold.target[0] == 1.5 and nav.hold_log[0].ended_by == "timer"
    nav.request_hold_at(np.array([1.7, 0.1]), 1.0)
    assert nav.cancel_hold("resume") and nav.hold is None and nav.hold_queue == []
    assert [h.ended_by for h in nav.hold_log] == ["timer", "resume", "resume"]


def test_body_frame_and_bad_numbers_are_refused() -> None:
    body = Navigator(NavigatorConfig(frame="body"), CAM)
    with pytest.raises(ValueError):
        body.request_hold_at(np.array([1.0, 0.0]), 5.0)
    with pytest.raises(ValueError):
        _nav().request_hold_at(np.array([math.nan, 0.0]), 5.0)


def test_ground_control_checks_the_target() -> None:
    nav = _nav()
    ap = SimpleNamespace(telemetry=SimpleNamespace(armed=True), set_mode=lambda *a, **k: None)
    gc = GroundControl(nav, ap, max_offset=0.3)
    for bad in ({"north": "x", "east": 0}, {"north": 1e9, "east": 0}, {"north": 1, "east": 0, "hold_s": 0},
                {"north": 1, "east": 0, "hold_s": math.inf}, {"east": 1.0}):
        res, msg = gc.apply(Command(1, "loiter", bad))
        assert res is CommandResult.REJECTED, (bad, msg)
    res, msg = gc.apply(Command(2, "loiter", {"north": 1.3, "east": 0.1, "hold_s": 3, "alert_id": 9}))
    assert res is CommandResult.ACCEPTED and "holding over" in msg and nav.hold is not None and nav.hold.label == "9"
    res, msg = gc.apply(Command(3, "resume"))
    assert res is CommandResult.ACCEPTED and nav.hold is None
