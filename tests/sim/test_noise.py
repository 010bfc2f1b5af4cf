"""Each noise model of :mod:`onboard.sim.noise` changes the depth the way its docstring says."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from onboard.sim.noise import (
    NoiseModel,
    apply_noise_model,
    correlated_normal,
    depth_edges,
    edge_dropout,
    flying_pixels,
    foreground_fattening,
    low_signal_dropout,
    multipath_bias,
    speckle,
    stereo_invalid_band,
    tof_depth,
    triangulation_depth,
)

H, W = 120, 160


def plane(z: float, shape=(H, W)) -> np.ndarray:
    return np.full(shape, z, np.float32)


def box_on_plane(z: float = 1.0, rise: float = 0.05, box=(40, 80, 60, 100)) -> np.ndarray:
    """Ground at ``z`` with a box ``rise`` m nearer the camera over rows v0:v1, columns u0:u1."""
    d = plane(z)
    v0, v1, u0, u1 = box
    d[v0:v1, u0:u1] = z - rise
    return d


def rng(seed: int = 0) -> np.random.Generator:
    return np.random.default_rng(seed)


# ------------------------------------------------------------------ structured light
def test_structured_light_sigma_grows_with_the_square_of_range() -> None:
    fx, b, sig = 570.0, 0.075, 0.06
    ratios = []
    for z in (0.6, 1.0, 1.5, 2.5):
        zz = triangulation_depth(plane(z, (200, 200)), fx, b, sig, 0.0, rng(1))
        ratios.append(float(np.std(zz - z)) / z**2)
    # sigma_z = z^2 sigma_d / (f b): the same ratio at every range, and the predicted one
    assert np.ptp(ratios) < 0.1 * np.mean(ratios)
    assert np.mean(ratios) == pytest.approx(sig / (fx * b), rel=0.05)


def test_structured_light_depths_lie_on_the_eighth_pixel_disparity_grid() -> None:
    fx, b = 570.0, 0.075
    z = np.linspace(0.6, 3.5, H * W, dtype=np.float32).reshape(H, W)
    zz = triangulation_depth(z, fx, b, 0.06, 0.125, rng(2))
    k = fx * b / zz / 0.125  # disparity in 1/8 px steps
    assert np.abs(k - np.rint(k)).max() < 2e-3
    # the depth steps are z^2 / (8 f b): about 2.9 mm at 1 m, 26 mm at 3 m
    steps = np.unique(np.round(zz[np.abs(z - 3.0) < 0.05], 6))
    assert np.median(np.diff(steps)) == pytest.approx(9.0 * 0.125 / (fx * b), rel=0.1)


def test_structured_light_keeps_missing_pixels_missing() -> None:
    z = plane(1.0)
    z[10:20, 10:20] = 0
    zz = triangulation_depth(z, 570.0, 0.075, 0.06, 0.125, rng())
    assert np.all(zz[10:20, 10:20] == 0) and np.all(zz[30:, 30:] > 0)


# ------------------------------------------------------------------ active stereo
@pytest.mark.parametrize("fx,b,sub,z", [(450.0, 0.05, 0.1, 1.0), (650.0, 0.095, 0.05, 2.0), (600.0, 0.055, 0.08, 1.4)])
def test_stereo_rms_error_is_z2_subpixel_over_f_baseline(fx: float, b: float, sub: float, z: float) -> None:
    zz = triangulation_depth(plane(z, (200, 200)), fx, b, sub, 1 / 32, rng(3))
    rms = float(np.sqrt(np.mean((zz - z) ** 2)))
    # Intel D4xx: RMS = z^2 * subpixel / (f * b); 1/32 px steps add (1/32)^2/12 in quadrature
    expect = z**2 * np.hypot(sub, (1 / 32) / np.sqrt(12)) / (fx * b)
    assert rms == pytest.approx(expect, rel=0.08)


def test_stereo_invalid_band_is_on_the_side_away_from_the_second_imager() -> None:
    fx, b, z = 500.0, 0.05, 1.0
    left = stereo_invalid_band(plane(z), fx, b)
    width = fx * b / z  # 25 px
    cols = np.flatnonzero(left.any(axis=0))
    assert cols.min() == 0 and cols.max() == pytest.approx(width, abs=1)
    right = stereo_invalid_band(plane(z), fx, -b)
    cols = np.flatnonzero(right.any(axis=0))
    assert cols.max() == W - 1 and cols.min() == pytest.approx(W - 1 - width, abs=1)


def test_foreground_fattening_spreads_the_near_depth_along_rows_only() -> None:
    z = box_on_plane()
    out = foreground_fattening(z, 2)
    changed = out != z
    # two columns each side of the box on its rows become the box's depth; nothing above or below
    assert np.all(out[40:80, 58:60] == pytest.approx(0.95)) and np.all(out[40:80, 100:102] == pytest.approx(0.95))
    assert not changed[:40].any() and not changed[80:].any()
    assert changed.sum() == 40 * 4


def test_correlated_noise_keeps_unit_std_and_correlates_neighbours() -> None:
    n = correlated_normal((300, 300), rng(4), 1.5)
    assert np.std(n) == pytest.approx(1.0, rel=0.1)
    corr = np.corrcoef(n[:, :-1].ravel(), n[:, 1:].ravel())[0, 1]
    assert corr > 0.7
    white = correlated_normal((300, 300), rng(4), 0.0)
    assert abs(np.corrcoef(white[:, :-1].ravel(), white[:, 1:].ravel())[0, 1]) < 0.05


# ------------------------------------------------------------------ time of flight
def test_tof_noise_grows_linearly_with_range_towards_corners_and_on_dark_surfaces() -> None:
    s1 = 0.002
    stds = [float(np.std(tof_depth(plane(z, (200, 200)), s1, 0.0, rng(5)) - z)) for z in (0.5, 1.0, 2.0)]
    assert np.allclose(np.array(stds) / np.array([0.5, 1.0, 2.0]), s1, rtol=0.05)
    zz = tof_depth(plane(1.0, (200, 200)), s1, 1.0, rng(6)) - 1.0
    centre, corner = np.std(zz[80:120, 80:120]), np.std(zz[:30, :30])
    assert corner > 1.6 * centre
    dark = tof_depth(plane(1.0, (200, 200)), s1, 0.0, rng(7), albedo=np.full((200, 200), 0.125, np.float32)) - 1.0
    assert np.std(dark) == pytest.approx(2.0 * s1, rel=0.08)  # sqrt(0.5 / 0.125) = 2


def test_tof_flying_pixels_only_on_depth_edges_and_between_the_surfaces() -> None:
    z = box_on_plane()
    out = flying_pixels(z, 0.6, rng(8))
    moved = out != z
    near_edge = cv2.dilate(depth_edges(z).astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool)
    assert moved.any() and not (moved & ~near_edge).any()
    assert np.all((out[moved] > 0.95) & (out[moved] < 1.0))
    assert moved.sum() == pytest.approx(0.6 * depth_edges(z).sum(), rel=0.15)


def test_tof_multipath_biases_the_range_near_the_ground_corner_only() -> None:
    fx = 500.0
    z = plane(1.0, (200, 200))
    z[90:110, 40:60] = 1.0 - 0.01    # low object (1 cm)
    z[90:110, 140:160] = 1.0 - 0.10  # tall object (10 cm)
    bias = multipath_bias(z, fx, 0.003, 0.03, 0.05)
    assert np.all(bias >= 0)
    assert np.all(bias[:40, :] == 0) and np.all(bias[:, 90:110][:40] == 0)  # open ground: unbiased
    assert bias[95:105, 45:55].mean() > 3 * bias[95:105, 145:155].mean()   # decays with height
    assert bias[100, 37] > 0  # the ground right beside the object is biased too


# ------------------------------------------------------------------ shared artefacts
@pytest.mark.parametrize("kind", ["structured_light", "stereo", "tof"])
@pytest.mark.parametrize("side", [1.0, -1.0])
def test_shadow_falls_on_the_stated_side_of_a_raised_object(kind: str, side: float) -> None:
    z = box_on_plane(rise=0.2)
    b = {"structured_light": 0.075, "stereo": 0.05, "tof": 0.02}[kind] * side
    m = NoiseModel(kind=kind, baseline_m=b, disparity_sigma_px=0.0, disparity_step_px=0.0, tof_sigma_1m_m=0.0)
    out = apply_noise_model(z, 500.0, m, rng(9))
    lost = (out == 0) & ~stereo_invalid_band(z, 500.0, b) if kind == "stereo" else out == 0
    rows = lost[40:80]
    cols = np.flatnonzero(rows.any(axis=0))
    width = 500.0 * abs(b) * (1 / 0.8 - 1 / 1.0)  # fx b (1/z_near - 1/z_far) px
    assert cols.size == pytest.approx(width, abs=1.5)
    if side > 0:  # baseline > 0: the shadow is left of the object
        assert cols.max() < 60
    else:
        assert cols.min() >= 100
    assert not lost[:40].any() and not lost[80:].any()


def test_edge_dropout_loses_only_edge_pixels_at_the_stated_rate() -> None:
    z = box_on_plane()
    lost = edge_dropout(z, 0.5, 2, rng(10))
    zone = depth_edges(z, width_px=2)
    assert not (lost & ~zone).any()
    assert lost.sum() == pytest.approx(0.5 * zone.sum(), rel=0.15)
    # within 2 px of the box outline
    assert not lost[:37].any() and not lost[44:76, 64:96].any()


def test_holes_cover_the_stated_fraction_in_blobs() -> None:
    m = NoiseModel(kind="tof", baseline_m=0.0, shadow=False, tof_sigma_1m_m=0.0, hole_fraction=0.03, hole_size_px=6.0)
    out = apply_noise_model(plane(1.0, (240, 320)), 500.0, m, rng(11))
    lost = out == 0
    assert lost.mean() == pytest.approx(0.03, rel=0.5)
    n, _lab, stats, _c = cv2.connectedComponentsWithStats(lost.astype(np.uint8), connectivity=8)
    assert np.median(stats[1:, cv2.CC_STAT_AREA]) >= 4  # blobs, not salt noise


def test_speckle_islands_share_one_relative_error_within_the_range() -> None:
    z = plane(1.0, (240, 320))
    out = speckle(z, 0.01, 2, 0.06, rng(12))
    changed = out != z
    assert changed.mean() == pytest.approx(0.01, rel=0.5)
    rel = out / z - 1
    assert np.all((np.abs(rel[changed]) >= 0.03 - 1e-6) & (np.abs(rel[changed]) <= 0.06 + 1e-6))
    n, lab = cv2.connectedComponents(changed.astype(np.uint8), connectivity=4)
    sizes = np.bincount(lab.ravel())[1:]
    assert np.median(sizes) == 4  # 2x2 islands
    for k in range(1, min(n, 40)):
        vals = rel[lab == k]
        if sizes[k - 1] == 4:  # an isolated island: one error
            assert np.ptp(vals) < 1e-5


def test_low_signal_dropout_only_on_dark_surfaces() -> None:
    albedo = np.full((H, W), 0.5, np.float32)
    albedo[:, :40] = 0.05
    lost = low_signal_dropout(albedo, 0.1, 0.7, rng(13))
    assert not lost[:, 40:].any()
    assert lost[:, :40].mean() == pytest.approx(0.7, abs=0.05)


def test_randomised_sensor_changes_nothing_on_missing_pixels_and_keeps_range() -> None:
    z = box_on_plane()
    z[:, :5] = 0
    for kind in ("structured_light", "stereo", "tof"):
        m = NoiseModel(kind=kind, baseline_m=0.05, edge_dropout_prob=0.3, hole_fraction=0.01, speckle_fraction=0.002,
                       flying_fraction=0.5, multipath_bias_m=0.002)
        out = apply_noise_model(z, 500.0, m, rng(14))
        assert np.all(out[:, :5] == 0)
        ok = out > 0
        assert ok.mean() > 0.8 and np.all(np.abs(out[ok] - z[ok]) < 0.1)
