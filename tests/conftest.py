from __future__ import annotations

import numpy as np
import pytest

from onboard.camera import CameraModel, DepthIntrinsics, Extrinsics, Intrinsics


@pytest.fixture(scope="session")
def vga_camera() -> CameraModel:
    """The spec's example calibration (Kinect-like VGA, millimetre depth)."""
    return CameraModel(
        depth=DepthIntrinsics(640, 480, 570.3, 570.3, 319.5, 239.5, 1000.0, 0.5, 4.0),
        rgb=Intrinsics(640, 480, 525.0, 525.0, 319.5, 239.5),
        depth_to_rgb=Extrinsics(np.eye(3), [0.025, 0.0, 0.0]),
    )
