"""Intel RealSense depth cameras through ``pyrealsense2`` (optional extra ``realsense``).

The colour stream is aligned to nothing: depth and colour come as the device streams them and
the calibration (intrinsics, depth->colour extrinsics) is read from the device, so the
``camera.json`` model is built live. Depth units are the device's depth scale.
"""

from __future__ import annotations

import time
from collections.abc import Iterator

import numpy as np

from onboard.camera import CameraModel, DepthIntrinsics, Extrinsics, Intrinsics
from onboard.sources.base import Frame, SourceError


class RealSenseSource:
    """Live frames from a RealSense (D4xx/L5xx) at ``width`` x ``height`` and ``fps``."""

    def __init__(self, serial: str | None = None, width: int = 640, height: int = 480, fps: int = 30, **_: object):
        try:
            import pyrealsense2 as rs  # type: ignore[import-not-found]
        except ImportError as exc:
            raise SourceError(
                "realsense: pyrealsense2 is not installed (pip install 'pipewatch[realsense]')"
            ) from exc
        self._rs = rs
        self._pipe = rs.pipeline()
        cfg = rs.config()
        if serial:
            cfg.enable_device(serial)
        cfg.enable_stream(rs.stream.depth, width, height, rs.format.z16, fps)
        cfg.enable_stream(rs.stream.color, width, height, rs.format.bgr8, fps)
        try:
            profile = self._pipe.start(cfg)
        except RuntimeError as exc:
            raise SourceError(f"realsense{':' + serial if serial else ''}: cannot start device ({exc})") from exc
        dprof = profile.get_stream(rs.stream.depth).as_video_stream_profile()
        cprof = profile.get_stream(rs.stream.color).as_video_stream_profile()
        di, ci = dprof.get_intrinsics(), cprof.get_intrinsics()
        scale = profile.get_device().first_depth_sensor().get_depth_scale()
        ext = dprof.get_extrinsics_to(cprof)
        self.camera = CameraModel(
            depth=DepthIntrinsics(di.width, di.height, di.fx, di.fy, di.ppx, di.ppy, 1.0 / scale, 0.1, 10.0),
            rgb=Intrinsics(ci.width, ci.height, ci.fx, ci.fy, ci.ppx, ci.ppy),
            # pyrealsense2 rotation is column-major
            depth_to_rgb=Extrinsics(np.array(ext.rotation).reshape(3, 3).T, np.array(ext.translation)),
        )

    def __iter__(self) -> Iterator[Frame]:
        i = 0
        while True:
            try:
                fs = self._pipe.wait_for_frames(5000)
            except RuntimeError as exc:
                raise SourceError(f"realsense: no frames from device ({exc})") from exc
            d, c = fs.get_depth_frame(), fs.get_color_frame()
            if not d:
                continue
            depth = np.asanyarray(d.get_data()).copy()
            rgb = np.asanyarray(c.get_data()).copy() if c else None
            yield Frame(index=i, timestamp=d.get_timestamp() / 1000.0 if d.get_timestamp() else time.time(),
                        depth=depth, rgb=rgb)
            i += 1

    def close(self) -> None:
        self._pipe.stop()
