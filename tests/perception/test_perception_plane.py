"""Ground plane stage: corrected RANSAC iteration count, recovery under outliers, temporal prior."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from onboard.perception.plane import fit_plane_lsq, orient_plane, plane_distances, ransac_iterations, ransac_plane

DOWN = np.array([0.0, 0.0, 1.0])  # camera z: the default mount looks down


def _scene(normal: np.ndarray, d: float, n: int, outlier_frac: float, sigma: float, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    normal = normal / np.linalg.norm(normal)
    a = np.cross(normal, [1.0, 0.0, 0.0] if abs(normal[0]) < 0.9 else [0.0, 1.0, 0.0])
    a /= np.linalg.norm(a)
    b = np.cross(normal, a)
    uv = rng.uniform(-1.0, 1.0, (n, 2))
    p0 = -d * normal
    pts = p0 + uv[:, :1] * a + uv[:, 1:] * b + rng.normal(0, sigma, (n, 1)) * normal
    k = int(outlier_frac * n)
    pts[:k] += normal * rng.uniform(10 * sigma + 0.01, 0.3 * d, (k, 1))  # objects standing clear of the ground
    return pts


def test_iteration_count_is_for_three_point_samples() -> None:
    # e = 0.5, alpha = 0.99: log(0.01) / log(1 - 0.5^3) = 34.5 -> 35 (the thesis' 1-point form gives 7)
    assert ransac_iterations(0.99, 0.5) == 35
    assert ransac_iterations(0.99, 0.5, sample_size=1) == 7
    assert ransac_iterations(0.99, 0.0) == 1
    assert ransac_iterations(0.99, 1.0, max_iterations=500) == 500
    with pytest.raises(ValueError):
        ransac_iterations(1.0, 0.3)


def test_lsq_plane_is_exact_and_oriented_towards_the_camera() -> None:
    pts = _scene(np.array([0.1, -0.2, -1.0]), 1.3, 200, 0.0, 0.0, 1)
    pl = fit_plane_lsq(pts)
    assert pl[3] > 0 and abs(np.linalg.norm(pl[:3]) - 1) < 1e-12
    np.testing.assert_allclose(plane_distances(pts, pl), 0.0, atol=1e-9)
    assert orient_plane(-pl)[3] == pytest.approx(pl[3])


@settings(max_examples=25, deadline=None)
@given(
    tilt=st.floats(0.0, math.radians(25)),
    azimuth=st.floats(0.0, 2 * math.pi),
    d=st.floats(0.6, 60.0),
    outliers=st.floats(0.0, 0.4),
    seed=st.integers(0, 10_000),
)
def test_ransac_recovers_the_ground_under_outliers(tilt, azimuth, d, outliers, seed) -> None:
    n_true = np.array([math.sin(tilt) * math.cos(azimuth), math.sin(tilt) * math.sin(azimuth), -math.cos(tilt)])
    sigma = 1e-3 * d
    pts = _scene(n_true, d, 1500, outliers, sigma, seed)
    fit = ransac_plane(pts, 3 * sigma, expected_normal=DOWN, rng=np.random.default_rng(seed))
    assert fit is not None
    angle = math.degrees(math.acos(min(1.0, abs(float(fit.plane[:3] @ n_true)))))
    # the noise grows with d (sigma = d / 1000) over a fixed 2 m patch: a least-squares normal
    # has an angular std of sigma / (0.577 m sqrt(n_inliers)) per axis (0.11 deg at d = 42 m),
    # so a fixed bound would fail on rare noise draws that no estimator could beat
    angular_sd = math.degrees(sigma / (0.577 * math.sqrt((1 - outliers) * 1500)))
    assert angle < max(0.5, 6 * angular_sd)
    assert abs(fit.plane[3] - d) < 3 * sigma
    assert fit.inlier_ratio > 0.9 * (1 - outliers)
    assert 0.5 * sigma < fit.sigma < 2 * sigma


def test_prior_that_still_fits_needs_few_iterations() -> None:
    pts = _scene(np.array([0.05, 0.02, -1.0]), 1.0, 2000, 0.3, 1e-3, 7)
    cold = ransac_plane(pts, 3e-3, expected_normal=DOWN, rng=np.random.default_rng(1))
    warm = ransac_plane(pts, 3e-3, prior=cold.plane, expected_normal=DOWN, rng=np.random.default_rng(1))
    assert warm.from_prior or np.allclose(warm.plane, cold.plane, atol=1e-3)
    assert warm.iterations <= ransac_iterations(0.99, 1 - warm.inlier_ratio) + 1
    assert warm.iterations < 24  # one small batch, not the cold count
    np.testing.assert_allclose(warm.plane, cold.plane, atol=2e-3)


def test_a_wall_is_never_the_ground() -> None:
    pts = _scene(np.array([1.0, 0.0, 0.0]), 0.8, 500, 0.0, 1e-3, 3)  # a vertical plane only
    assert ransac_plane(pts, 3e-3, expected_normal=DOWN) is None
    assert ransac_plane(np.zeros((2, 3)), 1e-3) is None
