"""Recorded-flight I/O: round trip, TUM depth scale, and clear errors on bad files."""

from __future__ import annotations

import numpy as np
import pytest

from onboard.camera import CameraModel, DepthIntrinsics, Intrinsics
from onboard.dataset import FlightReader, FlightWriter
from onboard.geometry import Pose
from onboard.mission import Mission, mission_for_flight
from onboard.sources import Frame, SourceError, open_source


def _camera(scale: float = 1000.0) -> CameraModel:
    return CameraModel(
        depth=DepthIntrinsics(64, 48, 57.0, 57.0, 31.5, 23.5, scale, 0.5, 4.0),
        rgb=Intrinsics(64, 48, 52.5, 52.5, 31.5, 23.5),
    )


def _write(tmp_path, cam: CameraModel, n: int = 3) -> tuple[list[np.ndarray], list[np.ndarray]]:
    rng = np.random.default_rng(0)
    depths, rgbs = [], []
    with FlightWriter(tmp_path, cam, Mission(pipe_diameter=0.02)) as w:
        for i in range(n):
            z = rng.uniform(0.6, 3.9, (48, 64))
            raw = cam.metres_to_depth(z)
            rgb = rng.integers(0, 255, (48, 64, 3), dtype=np.uint8)
            pose = Pose(t=[i * 0.1, 0, -1.0], q=[0, 0, 0, 1])
            w.write(Frame(i, 10.0 + i / 30, raw, rgb, pose), labels={"pipeline": i % 2 == 0, "segments": []})
            depths.append(raw)
            rgbs.append(rgb)
    return depths, rgbs


def test_round_trip_is_bit_exact(tmp_path) -> None:
    cam = _camera()
    depths, rgbs = _write(tmp_path, cam)
    reader = FlightReader(tmp_path, with_truth=True)
    frames = list(reader)
    assert len(frames) == 3
    for f, d, r in zip(frames, depths, rgbs, strict=True):
        np.testing.assert_array_equal(f.depth, d)
        np.testing.assert_array_equal(f.rgb, r)
        assert f.pose is not None
    assert frames[2].pose.t[0] == pytest.approx(0.2)
    assert [f.truth["pipeline"] for f in frames] == [True, False, True]
    assert [f.truth["frame"] for f in frames] == [0, 1, 2]
    assert mission_for_flight(tmp_path).pipe_diameter == 0.02


def test_tum_depth_scale_5000_reads_back_to_the_same_metres(tmp_path) -> None:
    cam = _camera(5000.0)
    z = np.full((48, 64), 1.2345)
    with FlightWriter(tmp_path, cam) as w:
        w.write(Frame(0, 1.0, cam.metres_to_depth(z)))
    frame = next(iter(FlightReader(tmp_path)))
    reader_cam = FlightReader(tmp_path).camera
    assert reader_cam.depth.depth_scale == 5000.0
    np.testing.assert_allclose(reader_cam.depth_to_metres(frame.depth), 1.2345, atol=1 / 5000)


def test_corrupt_png_names_the_file(tmp_path) -> None:
    _write(tmp_path, _camera())
    bad = sorted((tmp_path / "depth").iterdir())[1]
    bad.write_bytes(b"\x89PNG\r\n\x1a\n garbage")
    with pytest.raises(SourceError, match=bad.name):
        list(FlightReader(tmp_path))
    # the agent's source skips the bad frame and goes on
    src = open_source(f"dataset:{tmp_path}")
    assert [f.index for f in src] == [0, 2]


def test_wrong_sized_frame_and_mismatched_calibration(tmp_path) -> None:
    _write(tmp_path, _camera())
    big = _camera().to_dict()
    big["depth"]["width"] = 640
    big["depth"]["height"] = 480
    (tmp_path / "camera.json").write_text(__import__("json").dumps(big))
    with pytest.raises(SourceError, match="camera.json says 640x480"):
        list(FlightReader(tmp_path))


def test_missing_pieces_are_clear(tmp_path) -> None:
    with pytest.raises(SourceError, match="not found"):
        FlightReader(tmp_path / "nope")
    tmp_path.joinpath("x").mkdir()
    with pytest.raises(SourceError, match="camera.json"):
        FlightReader(tmp_path / "x")
    with pytest.raises(SourceError, match="unknown frame source"):
        open_source("bogus:thing")
    with pytest.raises(SourceError, match="pyrealsense2"):
        open_source("realsense")
    with pytest.raises(SourceError, match="openni2"):
        open_source("openni2")
