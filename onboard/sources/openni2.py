"""OpenNI2 devices (Kinect, ASUS Xtion: the thesis sensor) through OpenCV's capture backend.

Needs an OpenCV build with OpenNI2 (the PyPI wheels have none); the error says so. Depth comes
in millimetres (``CAP_OPENNI_DEPTH_MAP``); the calibration is the device's nominal one unless a
``camera`` model is passed.
"""

from __future__ import annotations

import time
from collections.abc import Iterator

import cv2

from onboard.camera import CameraModel, DepthIntrinsics, Intrinsics
from onboard.sources.base import Frame, SourceError

# ASUS Xtion Pro Live nominal VGA calibration (thesis 3.4.1.2).
XTION_DEPTH = DepthIntrinsics(640, 480, 570.3, 570.3, 319.5, 239.5, 1000.0, 0.5, 4.0)
XTION_RGB = Intrinsics(640, 480, 525.0, 525.0, 319.5, 239.5)


class OpenNI2Source:
    """Live frames from OpenNI2 device number ``device``."""

    def __init__(self, device: int = 0, camera: CameraModel | None = None, **_: object):
        if not hasattr(cv2, "CAP_OPENNI2"):
            raise SourceError("openni2: this OpenCV build has no OpenNI2 support")
        self._cap = cv2.VideoCapture(device, cv2.CAP_OPENNI2)
        if not self._cap.isOpened():
            self._cap.release()
            raise SourceError(
                f"openni2:{device}: no device found, or OpenCV was built without OpenNI2 "
                "(the PyPI wheels are; build OpenCV with -DWITH_OPENNI2=ON)"
            )
        self._cap.set(cv2.CAP_PROP_OPENNI_REGISTRATION, 0)
        self.camera = camera or CameraModel(depth=XTION_DEPTH, rgb=XTION_RGB)

    def __iter__(self) -> Iterator[Frame]:
        i = 0
        while True:
            if not self._cap.grab():
                raise SourceError("openni2: device stopped delivering frames")
            ok_d, depth = self._cap.retrieve(None, cv2.CAP_OPENNI_DEPTH_MAP)
            ok_c, rgb = self._cap.retrieve(None, cv2.CAP_OPENNI_BGR_IMAGE)
            if not ok_d:
                continue
            yield Frame(index=i, timestamp=time.time(), depth=depth, rgb=rgb if ok_c else None)
            i += 1

    def close(self) -> None:
        self._cap.release()
