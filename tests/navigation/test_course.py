"""Hand-computed cases for every equation of thesis 6.3 (onboard.navigation.course)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from onboard.navigation.course import (
    MAX_TURN_ANGLE,
    course_angle,
    course_angle_change,
    cross_track,
    line_intersection,
    offset_course,
    offset_point,
    proximity_distance,
    right_normal,
    select_endpoints,
    turn_anticipation_distance,
    turn_radius_limit,
    wrap_angle,
)


def test_wrap_angle() -> None:
    assert wrap_angle(0.0) == 0.0
    assert wrap_angle(math.pi) == pytest.approx(math.pi)
    assert wrap_angle(-math.pi) == pytest.approx(math.pi)  # (-pi, pi]
    assert wrap_angle(3 * math.pi / 2) == pytest.approx(-math.pi / 2)
    np.testing.assert_allclose(wrap_angle(np.array([2 * math.pi, -0.25])), [0.0, -0.25], atol=1e-12)


def test_right_normal_faces_right_in_north_east() -> None:
    np.testing.assert_allclose(right_normal([1, 0]), [0, 1])  # heading north -> right is east
    np.testing.assert_allclose(right_normal([0, 2]), [-1, 0])  # heading east -> right is south
    with pytest.raises(ValueError):
        right_normal([0, 0])


def test_eq_6_1_offset_point_right_of_pipe() -> None:
    # pipe heading north-east (45 deg), R = 0.2: the waypoint is 0.2 m towards the south-east
    wp = offset_point([1.0, 1.0], [1.0, 1.0], 0.2)
    np.testing.assert_allclose(wp, [1.0 - 0.2 / math.sqrt(2), 1.0 + 0.2 / math.sqrt(2)])
    # the thesis's printed sign would give the left side: check we are right of the leg
    e, _ = cross_track(wp, [0.0, 0.0], [1.0, 1.0])
    assert e == pytest.approx(0.2)


def test_eq_6_3_6_4_course_angle_uses_atan2_quadrants() -> None:
    assert course_angle([0, 0], [1, 0]) == pytest.approx(0.0)  # north
    assert course_angle([0, 0], [0, 1]) == pytest.approx(math.pi / 2)  # east (arctan would divide by 0)
    assert course_angle([0, 0], [-1, 0]) == pytest.approx(math.pi)  # south (arctan gives 0)
    assert course_angle([0, 0], [-1, -1]) == pytest.approx(-3 * math.pi / 4)  # south-west (arctan gives +45)
    assert course_angle([2, 3], [2 + math.sqrt(3), 4]) == pytest.approx(math.radians(30))
    with pytest.raises(ValueError):
        course_angle([1, 1], [1, 1])


def test_eq_6_2_course_angle_change_wraps_and_signs() -> None:
    # north then 30 deg right
    assert course_angle_change([0, 0], [1, 0], [1 + math.cos(math.radians(30)), 0.5]) == pytest.approx(
        math.radians(30))
    # north then east: +90 (right); north then west: -90 (left)
    assert course_angle_change([0, 0], [1, 0], [1, 1]) == pytest.approx(math.pi / 2)
    assert course_angle_change([0, 0], [1, 0], [1, -1]) == pytest.approx(-math.pi / 2)
    # heading 170 deg then -170 deg: +20, not -340
    a = math.radians(170)
    b = math.radians(-170)
    wp_t = np.array([math.cos(a), math.sin(a)])
    assert course_angle_change([0, 0], wp_t, wp_t + [math.cos(b), math.sin(b)]) == pytest.approx(math.radians(20))
    # single segment: future == target -> no change
    assert course_angle_change([0, 0], [1, 0], [1, 0]) == 0.0


def test_eq_6_5_turn_anticipation_distance() -> None:
    # V = 0.1 m/s, 0.5 rad/s -> turn radius 0.2 m; 60 deg -> 0.2 tan 30 = 0.11547
    assert turn_anticipation_distance(0.1, 0.5, math.radians(60)) == pytest.approx(0.2 * math.tan(math.radians(30)))
    # 90 deg: TAD equals the turn radius; sign of the turn does not matter
    assert turn_anticipation_distance(15.0, 0.5, -math.pi / 2) == pytest.approx(30.0)
    assert turn_anticipation_distance(1.0, 1.0, 0.0) == 0.0
    # a reversal is clamped at MAX_TURN_ANGLE instead of tan(90 deg) = inf
    assert turn_anticipation_distance(1.0, 1.0, math.pi) == pytest.approx(math.tan(MAX_TURN_ANGLE / 2))
    with pytest.raises(ValueError):
        turn_anticipation_distance(1.0, 0.0, 0.5)


def test_eq_6_6_proximity_distance() -> None:
    assert proximity_distance([0.0, 0.0], [3.0, 4.0]) == pytest.approx(5.0)
    assert proximity_distance([1.0, 1.0, -1.0], [1.0, 1.0]) == 0.0  # altitude ignored


def test_line_intersection() -> None:
    np.testing.assert_allclose(line_intersection([0, 0], [1, 0], [2, -1], [0, 1]), [2, 0])
    assert line_intersection([0, 0], [1, 0], [0, 1], [2, 0]) is None  # parallel


def test_offset_course_corners_are_intersections_at_distance_R() -> None:
    R = 0.2
    route = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]])  # north, then 90 deg right (east)
    wps = offset_course(route, R)
    np.testing.assert_allclose(wps[0], [0.0, 0.2])
    np.testing.assert_allclose(wps[1], [0.8, 0.2])  # inside corner of the right turn
    np.testing.assert_allclose(wps[2], [0.8, 1.0])
    # a left turn puts the corner outside: (1 + R, R)
    wl = offset_course(np.array([[0.0, 0.0], [1.0, 0.0], [1.0, -1.0]]), R)
    np.testing.assert_allclose(wl[1], [1.2, 0.2])
    # every course leg is exactly R from its pipe segment
    for i in range(2):
        for p in (wps[i], wps[i + 1]):
            e, _ = cross_track(p, route[i], route[i + 1])
            assert e == pytest.approx(R)
    # collinear points: plain Eq. 6-1
    np.testing.assert_allclose(offset_course(np.array([[0, 0], [1, 0], [2, 0]]), R)[1], [1.0, 0.2])


def test_offset_course_60_deg_left_bend_distance() -> None:
    R = 0.2
    a = math.radians(-60)
    route = np.array([[0.0, 0.0], [1.0, 0.0], [1.0 + math.cos(a), math.sin(a)]])
    wp = offset_course(route, R)[1]
    assert np.linalg.norm(wp - route[1]) == pytest.approx(R / math.cos(math.radians(30)))


def test_cross_track_sign_and_along() -> None:
    e, s = cross_track([0.5, 0.1], [0.0, 0.0], [1.0, 0.0])
    assert (e, s) == (pytest.approx(0.1), pytest.approx(0.5))
    e, s = cross_track([1.5, -0.3], [0.0, 0.0], [1.0, 0.0])
    assert (e, s) == (pytest.approx(-0.3), pytest.approx(1.5))


def test_turn_radius_limit_keeps_arc_off_the_pipe() -> None:
    assert turn_radius_limit(0.2, math.radians(30), 0.05) == math.inf  # right bend: inside, no limit
    R, c, a = 0.2, 0.05, math.radians(60)
    r = turn_radius_limit(R, -a, c)
    sec = 1 / math.cos(a / 2)
    # arc midpoint distance from the pipe corner: R sec - r (sec - 1) == clearance
    assert R * sec - r * (sec - 1) == pytest.approx(c)


def test_select_endpoints_thesis_roles() -> None:
    chain = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]])
    ep = select_endpoints(chain, [0.2, 0.2], 0.2)
    assert ep.segment == 0 and not ep.single
    np.testing.assert_allclose(ep.ep_c, [0, 0])
    np.testing.assert_allclose(ep.ep_t, [1, 0])
    np.testing.assert_allclose(ep.ep_f, [1, 1])
    np.testing.assert_allclose(ep.wp_c, [0.0, 0.2])
    np.testing.assert_allclose(ep.wp_t, [0.8, 0.2])
    np.testing.assert_allclose(ep.wp_f, [0.8, 1.0])
    # near the second segment it becomes current; no next segment: target == future
    ep2 = select_endpoints(chain, [0.8, 0.7], 0.2)
    assert ep2.segment == 1 and ep2.single
    np.testing.assert_allclose(ep2.ep_t, ep2.ep_f)
    np.testing.assert_allclose(ep2.wp_t, ep2.wp_f)
    # vehicle close to the forward end of segment 0 still has segment 0 current (not the nearest endpoint's)
    ep3 = select_endpoints(chain, [0.9, 0.1], 0.2, segment=0)
    assert ep3.segment == 0
