"""Coverage maths: which stretches of a route the footprint discs covered, exact to half a step."""

from __future__ import annotations

import numpy as np
import pymap3d
import pytest

from gcs.geo.coverage import Footprints, compute_coverage

LAT0, LON0 = 47.85, 12.12


def _lonlat(en: np.ndarray) -> np.ndarray:
    lat, lon, _ = pymap3d.enu2geodetic(en[:, 0], en[:, 1], np.zeros(len(en)), LAT0, LON0, 0.0)
    return np.column_stack([lon, lat])


def _fp(en: np.ndarray, t: np.ndarray, r: float | np.ndarray) -> Footprints:
    ll = _lonlat(en)
    return Footprints(np.asarray(t, float), ll[:, 1], ll[:, 0], np.broadcast_to(np.asarray(r, float), len(t)).copy())


ROUTE = _lonlat(np.array([[0.0, 0.0], [0.0, 1000.0]]))  # 1 km due north


def test_two_passes_with_a_gap_between() -> None:
    north = np.r_[np.arange(0, 401, 5.0), np.arange(600, 801, 5.0)]
    en = np.column_stack([np.full_like(north, 3.0), north])  # 3 m east of the line: disc still reaches it
    cov = compute_coverage([ROUTE], _fp(en, 100.0 + north, 10.0), step_m=1.0)
    assert cov.route_length_m == pytest.approx(1000.0, abs=0.01)
    half = np.sqrt(10.0**2 - 3.0**2)  # chord half-length of the disc on the line
    (a, b) = cov.stretches
    assert a["from_m"] == pytest.approx(0.0, abs=0.5) and a["to_m"] == pytest.approx(400 + half, abs=0.5 + 1e-6)
    assert b["from_m"] == pytest.approx(600 - half, abs=0.5) and b["to_m"] == pytest.approx(800 + half, abs=0.5)
    assert a["t_start"] == pytest.approx(100.0) and a["t_end"] == pytest.approx(500.0)
    assert b["t_start"] == pytest.approx(700.0) and b["t_end"] == pytest.approx(900.0)
    assert [(g["from_m"], g["to_m"]) for g in cov.gaps] == [(a["to_m"], b["from_m"]), (b["to_m"], 1000.0)]
    assert cov.covered_m == pytest.approx(a["to_m"] - a["from_m"] + b["to_m"] - b["from_m"], abs=1e-6)
    # the stretch geometry lies on the route, [lon, lat]
    g = np.asarray(b["geometry"]["coordinates"])
    assert np.allclose(g[:, 0], LON0, atol=1e-9) and g[0, 1] > LAT0


def test_far_or_blind_footprints_cover_nothing() -> None:
    en = np.column_stack([np.full(50, 30.0), np.linspace(0, 1000, 50)])
    cov = compute_coverage([ROUTE], _fp(en, np.arange(50.0), 10.0))
    assert cov.covered_m == 0 and not cov.stretches and cov.gaps == [{"from_m": 0.0, "to_m": 1000.0}]
    on = np.column_stack([np.zeros(50), np.linspace(0, 1000, 50)])
    blind = compute_coverage([ROUTE], _fp(on, np.arange(50.0), 0.0))  # radius 0: camera saw no ground
    assert blind.covered_m == 0


def test_multiline_positions_run_line_after_line() -> None:
    second = _lonlat(np.array([[100.0, 0.0], [100.0, 500.0]]))
    en = np.column_stack([np.full(101, 100.0), np.linspace(0, 500, 101)])
    cov = compute_coverage([ROUTE, second], _fp(en, np.arange(101.0), 5.0), step_m=2.0)
    assert cov.route_length_m == pytest.approx(1500.0, abs=0.01)
    (s,) = cov.stretches
    assert s["from_m"] == pytest.approx(1000.0, abs=1e-6) and s["to_m"] == pytest.approx(1500.0, abs=1e-6)
    assert cov.gaps == [{"from_m": 0.0, "to_m": 1000.0}]


def test_fifty_km_route_and_ten_thousand_points_is_fast_enough_to_serve() -> None:
    """Not a timing assertion (that lives in benchmarks): the size the issue names just completes."""
    north = np.linspace(0, 50_000, 2001)
    route = _lonlat(np.column_stack([20 * np.sin(north / 900.0), north]))
    track = np.linspace(0, 20_000, 10_000)
    en = np.column_stack([20 * np.sin(track / 900.0), track])
    cov = compute_coverage([route], _fp(en, track, 12.0), step_m=1.0)
    assert cov.covered_m == pytest.approx(20_012.0, rel=2e-3)
