from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from onboard.camera import CalibrationError, CameraModel, load_camera


def test_backproject_then_project_returns_the_pixel(vga_camera: CameraModel) -> None:
    rng = np.random.default_rng(1)
    z = rng.uniform(0.6, 3.5, (480, 640)).astype(np.float32)
    z[rng.random((480, 640)) < 0.1] = 0.0
    pts, idx = vga_camera.backproject(z, return_index=True)
    assert pts.dtype == np.float32 and pts.shape == (np.count_nonzero(z), 3)
    uv = vga_camera.project_depth(pts)
    np.testing.assert_allclose(uv[:, 0], idx % 640, atol=2e-3)
    np.testing.assert_allclose(uv[:, 1], idx // 640, atol=2e-3)
    np.testing.assert_allclose(pts[:, 2], z.reshape(-1)[idx])


def test_organized_cloud_matches_compact(vga_camera: CameraModel) -> None:
    z = np.full((480, 640), 2.0, np.float32)
    org = vga_camera.organized_points(z)
    np.testing.assert_allclose(org.reshape(-1, 3), vga_camera.backproject(z), rtol=1e-6)
    # the principal point looks straight ahead
    np.testing.assert_allclose(org[239, 319], [-0.5 / 570.3 * 2, -0.5 / 570.3 * 2, 2.0], atol=1e-6)


def test_depth_units_and_range(vga_camera: CameraModel) -> None:
    raw = np.array([[0, 400, 1234, 4001]], dtype=np.uint16)
    cam = CameraModel.from_dict({**vga_camera.to_dict(), "depth": {**vga_camera.depth.to_dict(), "width": 4, "height": 1}})
    np.testing.assert_allclose(cam.depth_to_metres(raw), [[0, 0, 1.234, 0]], atol=1e-6)


@settings(max_examples=50, deadline=None)
@given(st.floats(0.6, 3.9), st.floats(0, 639), st.floats(0, 479))
def test_rgb_projection_uses_extrinsics(vga_camera: CameraModel, z: float, u: float, v: float) -> None:
    d = vga_camera.depth
    p = np.array([[(u - d.cx) / d.fx * z, (v - d.cy) / d.fy * z, z]])
    uv = vga_camera.project_to_rgb(p)
    r = vga_camera.rgb
    assert uv[0, 0] == pytest.approx(r.fx * (p[0, 0] + 0.025) / z + r.cx, abs=1e-3)
    assert uv[0, 1] == pytest.approx(r.fy * p[0, 1] / z + r.cy, abs=1e-3)


def test_bad_calibration_files_name_the_file(tmp_path) -> None:
    with pytest.raises(CalibrationError, match="not found"):
        load_camera(tmp_path / "camera.json")
    (tmp_path / "camera.json").write_text("{not json")
    with pytest.raises(CalibrationError, match="camera.json"):
        load_camera(tmp_path / "camera.json")
    (tmp_path / "camera.json").write_text(json.dumps({"depth": {"width": 640}}))
    with pytest.raises(CalibrationError, match="malformed"):
        load_camera(tmp_path / "camera.json")
    good = {"depth": {"width": 640, "height": 480, "fx": 500, "fy": 500, "cx": 320, "cy": 240},
            "depth_to_rgb": {"R": [[2, 0, 0], [0, 1, 0], [0, 0, 1]], "t": [0, 0, 0]}}
    (tmp_path / "camera.json").write_text(json.dumps(good))
    with pytest.raises(CalibrationError, match="rotation"):
        load_camera(tmp_path / "camera.json")


def test_wrong_sized_depth_is_rejected(vga_camera: CameraModel) -> None:
    with pytest.raises(CalibrationError, match="320x240"):
        vga_camera.backproject(np.ones((240, 320), np.float32))
