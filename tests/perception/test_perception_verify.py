"""Verification geometry: Eq. 4-17 distance, frustum clipping, the cylinder fit, bends, run following."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from onboard.camera import CameraModel, DepthIntrinsics, Intrinsics
from onboard.perception.verify import (
    Axis,
    Tolerances,
    _dilate_rows,
    _follow,
    clip_to_frustum,
    fit_axis,
    join_bends,
    plane_frame,
    point_line_distance,
)

CAM = CameraModel(depth=DepthIntrinsics(640, 480, 570.3, 570.3, 319.5, 239.5, 1000.0, 0.5, 4.0),
                  rgb=Intrinsics(640, 480, 570.3, 570.3, 319.5, 239.5))
coord = st.floats(-3.0, 3.0, allow_nan=False)
vec = st.tuples(coord, coord, coord).map(np.array)


@settings(max_examples=60, deadline=None)
@given(p=vec, a=vec, d=vec, scale=st.floats(0.1, 10.0))
def test_point_line_distance_is_the_perpendicular_distance(p, a, d, scale) -> None:
    assume(np.linalg.norm(d) > 1e-3)
    dist = point_line_distance(p[None], a, d)[0]
    u = d / np.linalg.norm(d)
    foot = a + ((p - a) @ u) * u
    assert dist == pytest.approx(np.linalg.norm(p - foot), abs=1e-9)
    assert point_line_distance(p[None], a, d * scale)[0] == pytest.approx(dist, abs=1e-9)  # Eq. 4-17 normalises
    assert point_line_distance((a + 2.5 * d)[None], a, d)[0] == pytest.approx(0.0, abs=1e-9)


@settings(max_examples=80, deadline=None)
@given(p0=vec, p1=vec, z0=st.floats(0.2, 4.0), z1=st.floats(0.2, 4.0))
def test_frustum_clip_keeps_the_visible_part_only(p0, p1, z0, z1) -> None:
    a = np.array([p0[0], p0[1], z0])
    b = np.array([p1[0], p1[1], z1])
    out = clip_to_frustum(a, b, CAM)
    if out is None:  # nothing visible: every sampled point projects outside
        uv = CAM.project_depth(a + np.linspace(0, 1, 50)[:, None] * (b - a))
        inside = (uv[:, 0] > -0.5) & (uv[:, 0] < 639.5) & (uv[:, 1] > -0.5) & (uv[:, 1] < 479.5)
        assert not inside[1:-1].any()
        return
    ca, cb = out
    uv = CAM.project_depth(np.stack([ca, cb]))
    assert np.all(uv[:, 0] >= -0.5 - 1e-6) and np.all(uv[:, 0] <= 639.5 + 1e-6)
    assert np.all(uv[:, 1] >= -0.5 - 1e-6) and np.all(uv[:, 1] <= 479.5 + 1e-6)
    # a sub-segment of a-b, in the same order
    d = b - a
    for q in (ca, cb):
        assert np.linalg.norm(np.cross(q - a, d)) <= 1e-9 * max(1.0, np.linalg.norm(d)) ** 2
    assert (ca - a) @ d <= (cb - a) @ d + 1e-12
    uva, uvb = CAM.project_depth(np.stack([a, b]))
    if all(-0.5 < v[0] < 639.5 and -0.5 < v[1] < 479.5 for v in (uva, uvb)):
        np.testing.assert_allclose(ca, a, atol=1e-9)
        np.testing.assert_allclose(cb, b, atol=1e-9)


def test_known_radius_cylinder_fit_escapes_the_mirrored_solution() -> None:
    rng = np.random.default_rng(5)
    r = 0.006
    s = rng.uniform(-0.2, 0.2, 2000)
    theta = rng.uniform(-1.0, 1.0, s.size)
    lat = r * np.sin(theta) + rng.normal(0, 0.001, s.size)
    h = 0.05 + r * np.cos(theta) + rng.normal(0, 0.001, s.size)
    coef, _, _ = fit_axis(s, lat, h, r, 0.001, np.array([0.0, 0.0, 0.05 + 1.6 * r, 0.0]))  # starts above the top
    assert abs(coef[2] - 0.05) < 5e-4


def test_known_radius_cylinder_fit_recovers_a_sloped_axis() -> None:
    rng = np.random.default_rng(4)
    r = 0.006
    s = rng.uniform(-0.3, 0.3, 3000)
    theta = rng.uniform(-1.2, 1.2, s.size)  # the arc seen from above (0 = top)
    a0, a1, b0, b1 = 0.002, 0.01, 0.05, -0.02
    lat = a0 + a1 * s + r * np.sin(theta) + rng.normal(0, 0.0015, s.size)
    h = b0 + b1 * s + r * np.cos(theta) + rng.normal(0, 0.0015, s.size)
    lat[:100] += 0.03  # outliers (a post, mixed pixels)
    init = np.array([0.0, 0.0, np.median(h) - r, 0.0])  # what extend_axis starts from (slope unknown here)
    coef, rms, _ = fit_axis(s, lat, h, r, 0.0015, init)
    assert np.all(np.abs(coef - [a0, a1, b0, b1]) <= [4e-4, 2e-3, 4e-4, 2e-3]), coef
    assert rms < 0.0025


def _axis_through(p: np.ndarray, q: np.ndarray, s0: float, s1: float) -> Axis:
    plane = np.array([0.0, 0.0, -1.0, 1.0])
    o, es, el, n = plane_frame(plane, q - p, p)
    return Axis(o, es, el, n, np.array([0.0, 0.0, float(n @ p + plane[3]), 0.0]), s0, s1)


def _tol(**kw) -> Tolerances:
    base = dict(radius=0.006, sigma=0.0015, footprint=0.0017, band=(0.007, 0.09), spacing=(0.008, 0.012),
                parallel=0.003, angle=math.radians(5), min_length=0.036, radial=0.004, clearance=0.012,
                top=0.092, min_support=0.4, max_rms=0.005, join=0.072, min_bend=math.radians(4))
    base.update(kw)
    return Tolerances(**base)


def test_segments_meeting_at_a_bend_are_cut_at_the_intersection() -> None:
    v = np.array([0.1, -0.1, 0.95])  # the bend vertex, 5 cm above a ground 1 m below the camera
    a = _axis_through(v + [0, 0.4, 0], v, 0.0, 0.0)
    a.s0, a.s1 = sorted(((v + [0, 0.4, 0] - a.o) @ a.es, (v - [0, 0.02, 0] - a.o) @ a.es))  # overshoots 2 cm
    d = np.array([math.sin(math.radians(30)), -math.cos(math.radians(30)), 0.0])
    b = _axis_through(v, v + 0.3 * d, 0.0, 0.0)
    b.s0, b.s1 = sorted(((v + 0.015 * d - b.o) @ b.es, (v + 0.3 * d - b.o) @ b.es))  # stops 1.5 cm short
    joined = join_bends([a, b], _tol())
    assert joined == [(0, 1)]
    for ax in (a, b):
        ends = ax.endpoints
        assert min(np.linalg.norm(ends - v, axis=1)) < 1e-6


def test_nearly_collinear_or_distant_segments_are_not_joined() -> None:
    v = np.array([0.0, 0.0, 0.95])
    a = _axis_through(v + [0, 0.3, 0], v, 0.0, 0.0)
    a.s0, a.s1 = sorted(((v + [0, 0.3, 0] - a.o) @ a.es, (v - a.o) @ a.es))
    d = np.array([math.sin(math.radians(2)), -math.cos(math.radians(2)), 0.0])  # 2 deg: not a bend
    b = _axis_through(v, v + 0.3 * d, 0.0, 0.0)
    b.s0, b.s1 = sorted(((v + 0.01 * d - b.o) @ b.es, (v + 0.3 * d - b.o) @ b.es))
    assert join_bends([a, b], _tol()) == []
    far = _axis_through(v + [0.3, 0, 0], v + [0.3, 0, 0] + [0.2, -0.2, 0], 0.0, 0.3)
    assert join_bends([a, far], _tol()) == []


def test_follow_bridges_short_gaps_and_stops_at_three_absent_rows() -> None:
    has = np.ones(40, bool)
    absent = np.zeros(40, bool)
    has[10:12] = False
    absent[10:12] = True  # 2 rows: bridged, as the labels bridge gaps of <= 2 px
    has[25:28] = False
    absent[25:28] = True  # 3 rows: the pipe ends
    inl = np.repeat(has[:, None], 3, axis=1)
    assert _follow(inl, absent, 15, 15) == (0, 24)
    assert _follow(inl, absent, 30, 30) == (28, 39)
    np.testing.assert_array_equal(_dilate_rows(np.eye(1, 9, 4, dtype=bool)[0], 2),
                                  [False, False, True, True, True, True, True, False, False])
