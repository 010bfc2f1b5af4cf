"""The heading-demand law against its failure cases (docs/navigation.md, "Heading demand").

Each case flies the lockstep loop (point-mass vehicle, truth perception on flat ground, the
rig camera at 160x120: the geometry is exact at any size) over a two-leg pipe.
"""

from __future__ import annotations

import numpy as np

from onboard.agent import max_cross_follow
from onboard.navigation.closed_loop import _TruthFeedAdapter, make_feed
from onboard.navigation.course import offset_course
from onboard.navigation.fixed_wing import _distance_to_polyline, _route_from_headings
from onboard.navigation.lockstep import lockstep_flight
from onboard.navigation.navigator import NavigatorConfig
from onboard.navigation.report import corner_tads, course_errors
from onboard.navigation.truth import TruthPerception
from onboard.sim.autopilot import VehicleParams

CAM = make_feed("truth", "rig-3seg", resolution=0.25).camera


def _fly(route: np.ndarray, R: float = 0.2, params: VehicleParams | None = None, max_time: float = 40.0):
    feed = _TruthFeedAdapter(route, 0.05, CAM, 0.3)
    cfg = NavigatorConfig(cross_follow=R)
    res = lockstep_flight(feed, TruthPerception(route, 0.05, CAM).detect, cfg, max_time=max_time, end_hold=0.3,
                          params=params)
    course = offset_course(route, R)
    d, _, st = course_errors(res.track[:, 1:], course, corner_tads(course, cfg.speed, cfg.rate_of_turn),
                             settle=cfg.speed, end_margin=0.05)
    over_pipe = float(_distance_to_polyline(res.track[:, 1:], route).min())
    seen = float(np.mean([bool(r["segments"]) for r in res.rows if r["state"] in ("following", "turning")]))
    return res, d, st, over_pipe, seen


def test_tight_bend_towards_the_course_side_backs_up_instead_of_overflying_the_pipe() -> None:
    """A 120 deg right bend with R = 0.2 m: the arc must start (R + r) tan 60 = 0.69 m before the pipe's
    corner but the camera sees only ~0.39 m ahead. Turning when it is seen would cross the next leg;
    the navigator flies back to the arc's start and turns there."""
    res, d, st, over_pipe, _ = _fly(_route_from_headings([1.0, 1.0], [0, 120]))
    assert res.completed and res.navigator.back_ups >= 1
    assert over_pipe >= res.navigator.config.turn_clearance  # never closer to the pipe than the turn clearance
    assert d[st].max() <= 0.01


def test_first_glimpse_of_the_next_leg_does_not_turn_the_wrong_way() -> None:
    """R = 0.3 m, 60 deg right bend: the first few cm of the next segment give a next course leg that
    points backwards (less of it known than the offset intersection cuts off); turning onto it
    turned the vehicle -120 deg. The turn waits until the leg points forwards."""
    res, d, _, over_pipe, _ = _fly(_route_from_headings([1.0, 1.0], [0, 60]), R=0.3)
    assert res.completed and d.max() <= 0.03 and over_pipe >= 0.25


def test_pipe_leaving_the_image_on_the_outer_side() -> None:
    """Left 90 deg bend (the course corner outside the pipe's): within the ground station's limit on R
    (pipe in the central half of the image) the pipe stays in view; with R beyond it the pipe leaves the
    image on the outer side of the turn, the vehicle loiters within lost_timeout + 0.5 s and holds there
    (the documented failure: it does not search, the ground station must move it or change R)."""
    route = _route_from_headings([1.0, 1.0], [0, -90])
    R_ok = max_cross_follow(CAM, 1.0)
    res, _, _, _, seen = _fly(route, R=R_ok)
    assert res.completed and seen >= 0.98
    res, _, _, _, seen = _fly(route, R=0.45, max_time=25.0)
    assert not res.completed
    lost = [t for t, s, r in res.navigator.events if s == "loitering" and r == "endpoints lost"]
    assert lost and res.navigator.state.value == "loitering"
    last_seen = max(r["t"] for r in res.rows if r["segments"] and r["t"] < lost[0])
    assert lost[0] - last_seen <= res.navigator.config.lost_timeout + 0.5


def test_gust_during_a_turn_drifts_at_most_its_open_loop_bound_and_is_taken_out_after() -> None:
    """A 1-cos crosswind gust (MIL-F-8785C discrete gust, 0.4 m/s peak, 2 s) while turning 60 deg left.
    The turn is flown open-loop in position (the course rotates at the rate of turn), so the drift is at
    most the velocity loop's error integrated over the gust: drag * tau_v * mean gust * length; the
    lookahead law takes it out on the next leg (straight phases stay under 1 cm)."""
    route = _route_from_headings([1.2, 1.2], [0, -60])
    calm = _fly(route)
    t_turn = next(t for t, s, _ in calm[0].navigator.events if s == "turning")
    p = VehicleParams(gust_pulses=((t_turn, 2.0, 0.0, -0.4),))
    res, d, st, over_pipe, seen = _fly(route, params=p)
    bound = p.drag_rate * p.velocity_tau * 0.5 * 0.4 * 2.0  # mean of a 1-cos pulse = half its peak
    assert res.completed and seen >= 0.98 and over_pipe >= 0.15
    assert d.max() <= calm[1].max() + bound + 0.005
    assert d[st].max() <= 0.01
