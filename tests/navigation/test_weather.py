"""Weather and lag in the closed loop: Dryden spectra, wind on the vehicle, latency, frame drops."""

from __future__ import annotations

import math

import numpy as np
import pytest

from onboard.navigation.closed_loop import make_feed
from onboard.navigation.course import offset_course
from onboard.navigation.lockstep import lockstep_flight
from onboard.navigation.navigator import Navigator, NavigatorConfig, VehicleState
from onboard.navigation.report import corner_tads, course_errors
from onboard.navigation.truth import TruthPerception
from onboard.navigation.weather import DrydenGust, Wind, dryden_psd, low_altitude_scales
from onboard.sim.autopilot import VehicleModel, VehicleParams


def _welch(x: np.ndarray, dt: float, nseg: int = 64) -> tuple[np.ndarray, np.ndarray]:
    """One-sided PSD per rad/s (Hann windows, 50 % overlap) of a series sampled every ``dt`` s."""
    n = len(x) // nseg * 2
    win = np.hanning(n)
    segs = [x[i:i + n] for i in range(0, len(x) - n + 1, n // 2)]
    spec = np.mean([np.abs(np.fft.rfft((s - s.mean()) * win)) ** 2 for s in segs], axis=0)
    psd_hz = 2 * spec * dt / (win ** 2).sum()
    return 2 * math.pi * np.fft.rfftfreq(n, dt), psd_hz / (2 * math.pi)


@pytest.mark.parametrize("component", ["u", "w"])
def test_dryden_spectrum_matches_the_transfer_function(component: str) -> None:
    """The discretised forming filters reproduce MIL-HDBK-1797's spectra within 15 % from a tenth of
    the break frequency V/L (or the estimate's resolution) to ten times it, and sigma within 10 %."""
    dt, V, n = 0.04, 0.3, 2 ** 16
    g = DrydenGust(sigma_u=0.05, length_u=1.5, sigma_w=0.03, length_w=0.6, seed=3)
    x = np.array([g.step(dt, V) for _ in range(n)])[:, 0 if component == "u" else 2]
    sigma, L = (g.sigma_u, g.length_u) if component == "u" else (g.sigma_w, g.length_w)
    assert abs(x.std() / sigma - 1) < 0.1
    w, psd = _welch(x, dt)
    band = (w > max(0.1 * V / L, 5 * w[1])) & (w < 10 * V / L)  # 5 bins up: clear of the window's leakage
    ratio = psd[band] / dryden_psd(w[band], sigma, L, V, component)
    # averaged over log-spaced bins: the estimate's own scatter is ~1/sqrt(segments)
    edges = np.geomspace(w[band][0], w[band][-1], 9)
    bins = [ratio[(w[band] >= a) & (w[band] < b)].mean() for a, b in zip(edges[:-1], edges[1:], strict=True)]
    assert np.all(np.abs(np.array(bins) - 1) < 0.15), np.round(bins, 3)


def test_low_altitude_scales_follow_mil_f_8785c() -> None:
    lu, lw, ratio = low_altitude_scales(50.0)  # 164 ft
    assert abs(lw - 50.0) < 1e-9
    assert abs(lu / 0.3048 - 164.04 / (0.177 + 0.000823 * 164.04) ** 1.2) < 0.1
    assert 0.5 < ratio < 1.0  # sigma_w below sigma_u near the ground


def test_steady_wind_tilts_the_vehicle_into_it_and_the_velocity_loop_holds() -> None:
    w = Wind(speed=0.1, from_deg=270.0)  # from the west: blows east
    assert np.allclose(w.mean, [0.0, 0.1, 0.0], atol=1e-12)
    veh = VehicleModel(VehicleParams(wind_speed=0.1, wind_from_deg=270.0, drag_rate=0.5))
    veh.position = np.array([0.0, 0.0, -1.0])
    for _ in range(400):
        veh.step(0.01, np.zeros(3), 0.0)
    roll, _ = veh.roll_pitch
    assert roll < -math.radians(0.2)  # banked left, into the wind from the west
    # P-only velocity loop: steady drift drag * w * tau east, no more
    assert abs(veh.velocity[1] - 0.5 * 0.1 * 0.25) < 2e-3 and abs(veh.velocity[0]) < 1e-6


def test_autopilot_response_lag_is_first_order() -> None:
    veh = VehicleModel(VehicleParams(response_tau=0.5, velocity_tau=0.01, max_accel=100.0))
    veh.position = np.array([0.0, 0.0, -1.0])
    for _ in range(50):  # 0.5 s = one time constant
        veh.step(0.01, np.array([1.0, 0.0, 0.0]), 0.0)
    assert abs(veh.velocity[0] - (1 - math.exp(-1))) < 0.03


def test_body_mode_moves_the_course_by_the_distance_flown_since_capture() -> None:
    """Latency compensation: a frame captured 0.1 s ago at 0.1 m/s puts the vehicle 1 cm along its course."""
    from navhelpers import rig_camera, seen

    cam = rig_camera()
    route = np.array([[-1.0, 0.0], [2.0, 0.0]])
    nav = Navigator(NavigatorConfig(frame="body"), cam)
    vs = VehicleState(t=0.0, yaw=0.0, position=np.array([0.0, 0.2, -1.0]), velocity=np.array([0.1, 0.0, 0.0]))
    det = seen(route, cam, vs)
    nav.observe(0.1, det, vs, captured_t=0.0)
    assert np.allclose(nav.body_offset, [0.01, 0.0])
    nav.step(0.15, vs)
    assert np.allclose(nav.body_offset, [0.015, 0.0])  # dead-reckoned from the delivery, not counted twice
    nav.observe(0.3, det, vs)  # no capture time: no compensation
    assert np.allclose(nav.body_offset, 0.0)


def _fly(frame: str = "world", max_time: float = 70.0, **kw):
    feed = make_feed("truth", "rig-3seg", resolution=0.25)  # 160x120: the geometry is exact at any size
    cfg = NavigatorConfig(frame=frame)
    res = lockstep_flight(feed, TruthPerception(feed.route, 0.05, feed.camera).detect, cfg, max_time=max_time,
                          end_hold=0.5, **kw)
    course = offset_course(feed.route, cfg.cross_follow)
    d, _, st = course_errors(res.track[:, 1:], course, corner_tads(course, cfg.speed, cfg.rate_of_turn),
                             settle=cfg.speed, end_margin=0.05)
    return res, d, st


def test_rig_in_wind_gusts_and_latency_meets_the_acceptance() -> None:
    """rig-3seg in body mode (where latency matters), 0.1 m/s wind + 0.05 m/s gusts + 100 ms latency
    + 0.2 s autopilot lag + 10 % lost frames."""
    p = VehicleParams(wind_speed=0.1, gust=0.05, response_tau=0.2, seed=5)
    res, d, st = _fly("body", params=p, latency=0.1, frame_drop=0.1, seed=5)
    assert res.completed
    assert math.sqrt(np.mean(d[st] ** 2)) <= 0.01 and d[st].max() <= 0.03
    assert any(r["dropped"] for r in res.rows)


def test_blackout_in_wind_loiters_within_half_a_second_and_resumes() -> None:
    p = VehicleParams(wind_speed=0.1, gust=0.05, seed=2)
    res, _, _ = _fly(params=p, latency=0.1, blackouts=[(5.0, 2.0)], max_time=12.0)
    ev = res.navigator.events
    loiter = next(t for t, s, r in ev if s == "loitering" and t >= 5.0)
    assert loiter - 5.0 <= 0.5
    assert any(s == "following" and t > 7.0 for t, s, _ in ev)
