"""Height map, local ground, metric edges and the four line detectors on inputs with known answers."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

from onboard.camera import CameraModel, DepthIntrinsics, Intrinsics
from onboard.perception.edges import height_edges
from onboard.perception.height import ground_cells, height_map, height_map_masked, ray_grid, upsample_cells
from onboard.perception.lines import LINE_METHODS, LineDetector

CAM = CameraModel(depth=DepthIntrinsics(640, 480, 570.3, 570.3, 319.5, 239.5, 1000.0, 0.3, 10.0),
                  rgb=Intrinsics(640, 480, 570.3, 570.3, 319.5, 239.5))


def _ground_depth(plane: np.ndarray, cam: CameraModel = CAM) -> np.ndarray:
    """Depth of the plane A x + B y + C z + D = 0 along every pixel ray."""
    xr, yr = ray_grid(cam)
    coef = plane[0] * xr[None, :] + plane[1] * yr[:, None] + plane[2]
    return (-plane[3] / coef).astype(np.float32)


def test_height_of_the_ground_itself_is_zero_and_holes_are_flagged() -> None:
    n = np.array([0.15, -0.1, -1.0])
    n /= np.linalg.norm(n)
    plane = np.array([*n, 1.2])
    z = _ground_depth(plane)
    z[100:110, 200:220] = 0.0
    h = height_map(z, plane, ray_grid(CAM))
    assert np.nanmax(np.abs(h)) < 1e-5
    assert np.isnan(h[105, 210]) and np.isnan(h).sum() == 200
    v8 = cv2.compare(z, 0.0, cv2.CMP_GT)
    hm = height_map_masked(z, plane, ray_grid(CAM), v8)
    assert hm[105, 210] == 0.0
    np.testing.assert_allclose(hm[v8 > 0], np.nan_to_num(h)[v8 > 0], atol=1e-5)


def test_local_ground_follows_a_bump_and_ignores_a_pipe_and_a_roof() -> None:
    H, W = 480, 640
    yy, xx = np.mgrid[0:H, 0:W].astype(np.float32)
    bump = 0.015 * np.exp(-((xx - 320) ** 2 + (yy - 240) ** 2) / (2 * 150.0**2))
    h = bump.copy()
    h[:, 300:307] += 0.05  # a pipe crossing the image
    h[:120, :160] = 0.3  # a roof: not ground
    cell = 48
    g = upsample_cells(ground_cells(h, cell, limit=0.04), cell, h.shape)
    err = np.abs(g - bump)
    assert err[120:, 160:].max() < 1.5e-3  # under the pipe too
    assert err[:120, :160].max() < 6e-3  # the roof cells take their neighbours' ground


def test_edges_are_on_the_object_side_of_a_metric_step_at_long_range() -> None:
    """A 5 cm strip seen from 3.8 m by a 3 mm-noise sensor: an 8-bit rescale of the 0.5-4 m depth
    range spends 14 mm per level and Canny finds nothing there; on the metric height map the step
    is found, and the kept rim lies on the strip's own outermost pixels, inside the band."""
    plane = np.array([0.0, 0.0, -1.0, 3.8])
    z = _ground_depth(plane)
    rng = np.random.default_rng(0)
    z += rng.normal(0, 0.003, z.shape).astype(np.float32)
    z[:, 300:320] -= 0.05  # a 20 px wide strip 5 cm high
    rescaled = np.clip((z - 0.5) / 3.5 * 255, 0, 255).astype(np.uint8)
    assert cv2.Canny(rescaled, 50, 150)[:, 295:325].sum() == 0
    v8 = cv2.compare(z, 0.0, cv2.CMP_GT)
    h = height_map_masked(z, plane, ray_grid(CAM), v8)
    em = height_edges(h, v8, (0.015, 0.08), 0.009, 0.018, (-0.1, 0.2))  # 3 and 6 sigma
    cols = np.flatnonzero(em.edges.sum(axis=0) > 0.9 * 480 * 255)
    assert set(cols.tolist()) == {300, 319}
    assert em.edges[:, :295].sum() == 0 and em.edges[:, 325:].sum() == 0  # no noise edges
    assert em.band[:, 305:315].all() and not em.band[:, 100].any()


def test_a_smooth_bump_gives_no_edges() -> None:
    H, W = 480, 640
    yy, xx = np.mgrid[0:H, 0:W].astype(np.float32)
    h = (0.03 * np.exp(-((xx - 320) ** 2 + (yy - 240) ** 2) / (2 * 80.0**2))).astype(np.float32)
    v8 = np.full((H, W), 255, np.uint8)
    em = height_edges(h, v8, (0.007, 0.09), 0.006, 0.012, (-0.1, 0.1))
    assert em.band.any() and em.edges.sum() == 0


@pytest.mark.parametrize("method", LINE_METHODS)
def test_each_line_detector_finds_a_drawn_segment(method: str) -> None:
    img = np.zeros((480, 640), np.uint8)
    cv2.line(img, (100, 400), (500, 120), 255, 1)
    segs = LineDetector(method).detect(img, min_length=40, max_gap=4)
    assert len(segs) >= 1
    longest = segs[np.argmax(np.hypot(segs[:, 2] - segs[:, 0], segs[:, 3] - segs[:, 1]))]
    ends = sorted([tuple(longest[:2]), tuple(longest[2:])])
    assert math.dist(ends[0], (100, 400)) < 6 and math.dist(ends[1], (500, 120)) < 6


def test_unknown_line_method_is_a_clear_error() -> None:
    with pytest.raises(ValueError, match="unknown line method"):
        LineDetector("canny")
