from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from onboard.camera import CameraModel, DepthIntrinsics, Extrinsics, Intrinsics


@pytest.fixture(scope="session")
def system_dep() -> Callable[[Path, str], None]:
    """``system_dep(path, how)``: skip the test when a system dependency (Chromium, the MAVProxy
    venv) is missing -- for a bare ``pytest`` run -- but fail under ``make test``, which installs
    them and sets ``PIPEWATCH_REQUIRE_SYSTEM_DEPS=1``, so CI can never pass by skipping them."""

    def check(path: Path, how: str) -> None:
        if Path(path).exists():
            return
        reason = f"{path} is missing ({how})"
        if os.environ.get("PIPEWATCH_REQUIRE_SYSTEM_DEPS"):
            pytest.fail(reason + "; make test installs it, so this is a set-up failure")
        pytest.skip(reason)

    return check


@pytest.fixture(scope="session")
def vga_camera() -> CameraModel:
    """The spec's example calibration (Kinect-like VGA, millimetre depth)."""
    return CameraModel(
        depth=DepthIntrinsics(640, 480, 570.3, 570.3, 319.5, 239.5, 1000.0, 0.5, 4.0),
        rgb=Intrinsics(640, 480, 525.0, 525.0, 319.5, 239.5),
        depth_to_rgb=Extrinsics(np.eye(3), [0.025, 0.0, 0.0]),
    )
