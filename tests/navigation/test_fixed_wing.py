"""Thesis 6.5 check: a kinematic fixed wing on waypoints A...J, TAD turns against arrival switching."""

from __future__ import annotations

import math
import os

import numpy as np
import pytest

from onboard.navigation.course import wrap_angle
from onboard.navigation.fixed_wing import ROUTE_AJ, FixedWingParams, fly_fixed_wing


def test_tad_halves_the_peak_cross_track_error_and_loiters_at_j() -> None:
    p = FixedWingParams(dt=0.1)
    tad = fly_fixed_wing(anticipate=True, params=p, loiter_time=20.0)
    arr = fly_fixed_wing(anticipate=False, params=p, loiter_time=5.0)
    assert len(ROUTE_AJ) == 10
    assert tad["reached_J"] and arr["reached_J"]
    assert tad["cross_track_max_m"] <= 0.5 * arr["cross_track_max_m"], (tad["cross_track_max_m"],
                                                                         arr["cross_track_max_m"])
    assert tad["cross_track_rms_m"] < arr["cross_track_rms_m"]
    assert max(tad["max_bank_deg"], arr["max_bank_deg"]) <= 60.0 + 1e-6  # bank limit respected
    # every turn individually is better anticipated
    assert all(a <= b + 0.5 for a, b in zip(tad["per_turn_max_m"], arr["per_turn_max_m"], strict=True))
    # loiter at J (Eq. 6-7): a steady turn at 5 deg/s starting near J
    track = tad["track"]
    loiter = track[~tad["on_route"]]
    assert np.linalg.norm(loiter[0, 1:3] - ROUTE_AJ[-1]) < 20.0
    turned = float(np.sum(wrap_angle(np.diff(loiter[:, 3]))))
    assert 0.8 * 5 * 20 <= math.degrees(turned) <= 1.2 * 5 * 20


def test_jsbsim_j3cub_anticipation_beats_arrival_switching() -> None:
    """Thesis 6.5 on flight dynamics nobody here wrote: JSBSim's J3Cub, 25 m/s, 100 m, bank <= 30 deg,
    one 90 deg and one 60 deg turn; anticipation's peak cross-track error at least 3x smaller."""
    if not os.environ.get("PIPEWATCH_REQUIRE_SYSTEM_DEPS"):  # make test installs it (dev extra): no skip there
        pytest.importorskip("jsbsim")
    route = np.array([[0.0, 0.0], [500.0, 0.0], [500.0, 500.0], [500.0 + 400 * math.cos(math.radians(30)), 700.0]])
    p = FixedWingParams(speed=25.0, altitude=100.0, max_bank=math.radians(30.0), dt=0.1)
    tad = fly_fixed_wing(route, anticipate=True, params=p, loiter_time=2.0, dynamics="jsbsim")
    arr = fly_fixed_wing(route, anticipate=False, params=p, loiter_time=2.0, dynamics="jsbsim")
    assert tad["reached_J"] and arr["reached_J"]
    assert tad["cross_track_max_m"] * 3 <= arr["cross_track_max_m"], (tad["cross_track_max_m"], arr["cross_track_max_m"])
    assert max(tad["max_bank_deg"], arr["max_bank_deg"]) <= 30.0 + 3.0  # the autopilot's bank limit, small overshoot
    lo, hi = tad["height_range_m"]
    assert lo >= 90.0 and hi <= 110.0  # altitude hold through the turns
