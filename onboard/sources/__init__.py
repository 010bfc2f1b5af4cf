"""Frame sources behind one interface: ``sim[:SCENARIO]``, ``dataset:DIR``, ``realsense``, ``openni2``.

Use :func:`open_source` with the same spec strings the command lines take.
"""

from __future__ import annotations

from onboard.sources.base import Frame, FrameSource, SourceError

__all__ = ["Frame", "FrameSource", "SourceError", "open_source"]


def open_source(spec: str, **options: object) -> FrameSource:
    """Open a frame source from its spec string; raises :class:`SourceError` with one clear line.

    - ``sim`` or ``sim:SCENARIO`` -- live render of a simulator scenario (options: ``seed``,
      ``frames``);
    - ``dataset:DIR`` (or a plain existing directory) -- a recorded flight in the spec layout;
    - ``realsense`` -- an Intel RealSense through pyrealsense2 (the ``realsense`` extra);
    - ``openni2`` -- an OpenNI2 device (Kinect/Xtion) through OpenCV's capture, where built in.
    """
    kind, _, arg = spec.partition(":")
    if kind == "dataset":
        from onboard.dataset import FlightReader

        return FlightReader(arg, skip_bad=bool(options.get("skip_bad", True)))
    if kind == "sim":
        from onboard.sim.source import SimSource

        return SimSource(scenario=arg or None, **options)  # type: ignore[arg-type]
    if kind == "realsense":
        from onboard.sources.realsense import RealSenseSource

        return RealSenseSource(serial=arg or None, **options)  # type: ignore[arg-type]
    if kind == "openni2":
        from onboard.sources.openni2 import OpenNI2Source

        return OpenNI2Source(device=int(arg) if arg else 0, **options)  # type: ignore[arg-type]
    from pathlib import Path

    if Path(spec).is_dir():
        from onboard.dataset import FlightReader

        return FlightReader(spec, skip_bad=bool(options.get("skip_bad", True)))
    raise SourceError(f"{spec}: unknown frame source (use sim[:SCENARIO], dataset:DIR, realsense or openni2)")
