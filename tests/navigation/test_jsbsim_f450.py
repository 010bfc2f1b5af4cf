"""JSBSim's F450 quadrotor as the plant behind the navigator (our velocity/attitude/rate controller on its ESCs)."""

from __future__ import annotations

import math
import os

import numpy as np
import pytest

from onboard.navigation.closed_loop import _TruthFeedAdapter, make_feed
from onboard.navigation.course import offset_course
from onboard.navigation.lockstep import lockstep_flight
from onboard.navigation.navigator import NavigatorConfig
from onboard.navigation.report import corner_tads, course_errors
from onboard.navigation.truth import TruthPerception

if not os.environ.get("PIPEWATCH_REQUIRE_SYSTEM_DEPS"):  # make test installs jsbsim (dev extra): no skip there
    pytest.importorskip("jsbsim")


def test_f450_takes_off_from_its_gear_and_holds_a_velocity() -> None:
    from onboard.navigation.jsbsim_plant import F450Plant

    v = F450Plant()
    v.position, v.yaw = np.array([1.0, 2.0, 0.0]), 0.3
    for _ in range(50):  # disarmed on the ground: stays put
        v.step(0.02, np.zeros(3), None, 0.0, armed=False)
    assert v.on_ground and np.allclose(v.position, [1.0, 2.0, 0.0], atol=1e-3)
    for _ in range(50):  # armed, no climb asked (between arming and the take-off command): still on the gear
        v.step(0.02, np.zeros(3), 0.3)
    assert v.on_ground
    for _ in range(150):  # climb at 0.5 m/s for 3 s, then hold 0.1 m/s east
        v.step(0.02, np.array([0.0, 0.0, -0.5]), 0.3)
    assert -1.7 < v.position[2] < -1.1 and not v.on_ground
    for _ in range(150):
        v.step(0.02, np.array([0.0, 0.1, 0.0]), 0.3)
    assert np.allclose(v.velocity, [0.0, 0.1, 0.0], atol=0.015)
    assert abs(math.remainder(v.yaw - 0.3, 2 * math.pi)) < math.radians(1.0)


def test_f450_follows_a_bent_pipe_within_two_centimetres() -> None:
    """Navigator + truth perception + F450 dynamics nobody here wrote: a 30 deg bend at rig scale."""
    cam = make_feed("truth", "rig-3seg", resolution=0.25).camera
    route = np.array([[0.0, 0.0], [0.9, 0.0], [0.9 + 0.7 * math.cos(math.radians(30)), 0.35]])
    feed = _TruthFeedAdapter(route, 0.05, cam, 0.3)
    cfg = NavigatorConfig()
    res = lockstep_flight(feed, TruthPerception(route, 0.05, cam).detect, cfg, max_time=30.0, end_hold=0.3,
                          dynamics="jsbsim")
    assert res.completed
    course = offset_course(route, cfg.cross_follow)
    d, _, st = course_errors(res.track[:, 1:], course, corner_tads(course, cfg.speed, cfg.rate_of_turn),
                             settle=cfg.speed, end_margin=0.05)
    assert math.sqrt(np.mean(d[st] ** 2)) <= 0.02 and d.max() <= 0.05
