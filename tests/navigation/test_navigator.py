"""The navigator state machine: following, TAD switching, turning, loiter causes, end of pipeline."""

from __future__ import annotations

import math

import numpy as np
import pytest
from navhelpers import rig_camera, seen, vehicle

from onboard.navigation.navigator import LoiterReason, Navigator, NavigatorConfig, NavState, heading_demand
from onboard.navigation.route import NavSegment, RouteMap
from onboard.perception.types import PipelineDetection

CAM = rig_camera()
LONG = np.array([[0.0, 0.0], [3.0, 0.0]])  # far end out of view: clipped
BEND = np.array([[0.0, 0.0], [0.8, 0.0], [0.8, 1.0]])  # 90 deg right bend at (0.8, 0)


def nav_with(route: np.ndarray, *positions: tuple[float, float], t0: float = 0.0, **cfg: object) -> Navigator:
    nav = Navigator(NavigatorConfig(**cfg), CAM)  # type: ignore[arg-type]
    for i, (n, e) in enumerate(positions):
        vs = vehicle(n, e, t=t0 + 0.1 * i)
        nav.observe(vs.t, seen(route, CAM, vs, i), vs)
    return nav


def speed_dir(cmd) -> tuple[float, float]:  # noqa: ANN001
    v = cmd.velocity
    return float(math.hypot(v[0], v[1])), math.degrees(math.atan2(v[1], v[0]))


def test_heading_demand_hand_values() -> None:
    assert heading_demand(0.0, 0.0, 0.15) == 0.0
    assert heading_demand(0.0, 0.15, 0.15) == pytest.approx(-math.pi / 4)  # right of course -> steer left
    assert heading_demand(math.pi / 2, -0.15, 0.15) == pytest.approx(3 * math.pi / 4)


@pytest.mark.parametrize("frame", ["world", "body"])
def test_following_offset_course_with_cross_track_correction(frame: str) -> None:
    nav = nav_with(LONG, (1.0, 0.25), (1.0, 0.25), frame=frame, lookahead=0.15)
    cmd = nav.step(0.3, vehicle(1.0, 0.25, t=0.3))
    assert cmd.kind == "velocity" and cmd.state is NavState.FOLLOWING
    assert cmd.yaw == pytest.approx(0.0, abs=1e-9)  # camera aligned with the pipe
    # 5 cm right of the course (R = 0.2 east of the pipe): chi_d = -atan(0.05 / 0.15)
    sp, chi = speed_dir(cmd)
    assert sp == pytest.approx(0.1)
    assert chi == pytest.approx(-math.degrees(math.atan(0.05 / 0.15)), abs=0.05)
    assert cmd.cross_track == pytest.approx(0.05, abs=1e-6)
    assert cmd.wp_c is not None and cmd.wp_c[1] == pytest.approx(0.2 if frame == "world" else -0.05, abs=1e-6)


def test_altitude_hold_from_ground_plane() -> None:
    nav = Navigator(NavigatorConfig(), CAM)
    vs = vehicle(1.0, 0.2, alt=1.1)
    nav.observe(0.0, seen(LONG, CAM, vs), vs)
    nav.observe(0.1, seen(LONG, CAM, vs), vs)
    cmd = nav.step(0.1, vs)
    assert cmd.velocity[2] == pytest.approx(0.1, abs=1e-6)  # 10 cm too high -> descend at gain * 0.1


def test_tad_switching_and_rate_limited_turn() -> None:
    # map the bend from further on; then fly the first leg towards the course corner (0.6, 0.2)
    nav = nav_with(BEND, (0.5, 0.2), (0.5, 0.2), (0.5, 0.2), t0=0.7, lost_timeout=9.0, frame_timeout=9.0)
    cmd = nav.step(1.0, vehicle(0.35, 0.2, t=1.0))
    assert cmd.state is NavState.FOLLOWING
    assert cmd.d_chi == pytest.approx(math.pi / 2, abs=1e-3)
    assert cmd.tad == pytest.approx(0.2, abs=1e-3)  # V / rate * tan(45 deg) = 0.1 / 0.5
    assert cmd.proximity == pytest.approx(0.25, abs=1e-3)
    np.testing.assert_allclose(cmd.wp_t, [0.6, 0.2], atol=2e-3)
    cmd = nav.step(1.1, vehicle(0.42, 0.2, t=1.1))  # proximity 0.18 <= TAD 0.2
    assert cmd.state is NavState.TURNING
    assert nav.chi_target == pytest.approx(math.pi / 2, abs=1e-3)
    assert cmd.yaw == pytest.approx(0.5 * 0.1, abs=1e-6)  # the course moves at rate_of_turn * dt
    cmd = nav.step(1.2, vehicle(0.43, 0.2, t=1.2))
    assert cmd.yaw == pytest.approx(2 * 0.5 * 0.1, abs=1e-6)
    sp, chi = speed_dir(cmd)
    assert sp == pytest.approx(0.1) and chi == pytest.approx(math.degrees(0.1), abs=1e-4)
    for k in range(40):  # pi/2 at 0.5 rad/s = 3.14 s
        cmd = nav.step(1.3 + 0.1 * k, vehicle(0.5, 0.3, t=1.3 + 0.1 * k))
        if cmd.state is NavState.FOLLOWING:
            break
    assert cmd.state is NavState.FOLLOWING and 2.8 <= 0.1 * k + 0.3 <= 3.3
    assert cmd.leg == 1 and cmd.yaw == pytest.approx(math.pi / 2, abs=1e-3)


def test_no_anticipation_switches_on_arrival() -> None:
    nav = nav_with(BEND, (0.5, 0.2), (0.5, 0.2), (0.5, 0.2), t0=0.7, anticipate=False, arrive_distance=0.01)
    assert nav.step(1.0, vehicle(0.5, 0.2, t=1.0)).state is NavState.FOLLOWING
    assert nav.step(1.1, vehicle(0.585, 0.2, t=1.1)).state is NavState.FOLLOWING  # 1.5 cm before
    assert nav.step(1.2, vehicle(0.605, 0.25, t=1.2)).state is NavState.TURNING  # passed the waypoint


def test_loiter_when_endpoints_lost_then_resume() -> None:
    nav = nav_with(LONG, (1.0, 0.2), (1.0, 0.2))
    assert nav.step(0.5, vehicle(1.0, 0.2, t=0.5)).state is NavState.FOLLOWING
    empty = PipelineDetection(frame=9, pipeline=False, reason="no pipeline")
    for k in range(5):
        nav.observe(0.6 + 0.1 * k, empty, vehicle(1.0, 0.2))
        assert nav.step(0.6 + 0.1 * k, vehicle(1.0, 0.2)).kind == "velocity"  # < lost_timeout (1 s since 0.1)
    cmd = nav.step(1.15, vehicle(1.0, 0.2))
    assert cmd.kind == "loiter" and cmd.reason == LoiterReason.ENDPOINTS_LOST.value
    vs = vehicle(1.0, 0.2, t=1.2)
    nav.observe(1.2, seen(LONG, CAM, vs), vs)
    assert nav.step(1.2, vs).kind == "loiter"  # one good frame is not enough
    nav.observe(1.3, seen(LONG, CAM, vs), vs)
    assert nav.step(1.3, vs).state is NavState.FOLLOWING


def test_loiter_on_sensor_blackout_within_timeout() -> None:
    nav = nav_with(LONG, (1.0, 0.2), (1.0, 0.2))
    vs = vehicle(1.0, 0.2)
    nav.observe(1.0, None, vs, sensor_ok=False)
    assert nav.step(1.05, vs).kind == "velocity"
    cmd = nav.step(1.1, vs)
    assert cmd.kind == "loiter" and cmd.reason == LoiterReason.SENSOR_BLACKOUT.value
    for t in (3.0, 3.1):
        nav.observe(t, seen(LONG, CAM, vs), vs, sensor_ok=True)
    assert nav.step(3.1, vs).state is NavState.FOLLOWING


def test_loiter_when_frames_stop() -> None:
    nav = nav_with(LONG, (1.0, 0.2), (1.0, 0.2), lost_timeout=10.0)
    assert nav.step(1.5, vehicle(1.0, 0.2)).kind == "velocity"
    cmd = nav.step(1.65, vehicle(1.0, 0.2))  # frame_timeout 1.5 s after the last frame at 0.1
    assert cmd.kind == "loiter" and cmd.reason == LoiterReason.SENSOR_BLACKOUT.value


def test_ground_station_threat_loiter() -> None:
    nav = nav_with(LONG, (1.0, 0.2), (1.0, 0.2))
    nav.request_loiter(LoiterReason.THREAT.value)
    cmd = nav.step(0.2, vehicle(1.0, 0.2))
    assert cmd.kind == "loiter" and cmd.reason == "threat"
    nav.request_loiter(LoiterReason.THREAT.value, active=False)
    assert nav.step(0.3, vehicle(1.0, 0.2)).state is NavState.FOLLOWING


def test_end_of_pipeline_needs_unclipped_end_without_continuation() -> None:
    short = np.array([[0.0, 0.0], [0.6, 0.0]])
    nav = nav_with(short, (0.3, 0.2), (0.3, 0.2))
    assert not nav.route.end_confirmed  # two observations so far
    nav.observe(0.3, seen(short, CAM, vehicle(0.3, 0.2)), vehicle(0.3, 0.2))
    nav.observe(0.4, seen(short, CAM, vehicle(0.3, 0.2)), vehicle(0.3, 0.2))
    assert nav.route.end_confirmed
    cmd = nav.step(0.5, vehicle(0.3, 0.2))
    assert cmd.kind == "velocity" and speed_dir(cmd)[0] == pytest.approx(0.1)
    cmd = nav.step(0.6, vehicle(0.55, 0.2))
    assert speed_dir(cmd)[0] == pytest.approx(0.05, abs=1e-3)  # slowing: stop_gain * distance left
    cmd = nav.step(0.7, vehicle(0.59, 0.2))
    assert cmd.kind == "loiter" and cmd.reason == LoiterReason.END_OF_PIPELINE.value
    assert nav.step(5.0, vehicle(0.59, 0.2)).reason == LoiterReason.END_OF_PIPELINE.value  # terminal
    # a far end on the image border is not the end of the pipeline
    nav2 = nav_with(LONG, (0.3, 0.2), (0.3, 0.2), (0.3, 0.2), (0.3, 0.2), (0.3, 0.2))
    assert not nav2.route.end_confirmed


def test_route_map_merges_noisy_observations_into_one_line() -> None:
    rng = np.random.default_rng(1)
    m = RouteMap()
    for k in range(50):
        a = np.array([0.1 * k * 0.02, 0.0]) + rng.normal(0, 0.005, 2)
        b = np.array([0.1 * k * 0.02 + 0.7, 0.0]) + rng.normal(0, 0.005, 2)
        m.update([NavSegment(a, b)], heading=0.0)
    assert len(m.segments) == 1 and m.order == [0]
    pl = m.polyline()
    assert pl is not None and pl.shape == (2, 2)
    assert abs(pl[:, 1]).max() < 0.01  # on the pipe line within 1 cm
    assert pl[1, 0] == pytest.approx(0.098 + 0.7, abs=0.02)


def test_route_map_rejects_segment_doubling_back() -> None:
    m = RouteMap()
    for _ in range(3):
        m.update([NavSegment(np.array([0.0, 0.0]), np.array([1.0, 0.0]))], heading=0.0)
    for _ in range(3):  # a false "continuation" folding back from the front end
        m.update([NavSegment(np.array([1.0, 0.0]), np.array([0.3, -0.2]))], heading=0.0)
    assert m.order == [0]
    for _ in range(3):  # a real bend continues
        m.update([NavSegment(np.array([1.0, 0.02]), np.array([1.5, 0.5]))], heading=0.0)
    assert len(m.order) == 2
    pl = m.polyline()
    assert pl is not None
    np.testing.assert_allclose(pl[1], [1.0, 0.0], atol=0.03)
