"""Encode a list of :class:`~gcs.clips.ring.ClipFrame` into a video browsers play (PyAV).

- ``h264``: MP4 (ISO BMFF) with libx264, ``yuv420p`` (the only chroma format every browser's
  H.264 decoder takes), ``+faststart`` (the ``moov`` index before the data, so a ``<video>`` can
  start before the whole file arrived);
- ``vp9``: WebM with libvpx-vp9, for browsers without H.264 (Chromium builds without the
  proprietary codecs).

Time stamps are the frames' sensor times in milliseconds from the first frame (``time_base``
1/1000): the aircraft's frame rate varies (bandwidth cap, drops), and a variable-frame-rate
stream keeps the clip's time line true to the flight, so ``duration`` is the real window.
Frames of another size than the first are resized to it; odd sizes are cropped to even
(4:2:0 needs even width and height).
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from gcs.clips.ring import ClipFrame

__all__ = ["CODECS", "ClipInfo", "encode_clip"]

#: codec name -> (container format, file suffix, PyAV encoder, MIME type)
CODECS: dict[str, tuple[str, str, str, str]] = {
    "h264": ("mp4", ".mp4", "libx264", "video/mp4"),
    "vp9": ("webm", ".webm", "libvpx-vp9", "video/webm"),
}


@dataclass
class ClipInfo:
    """A written clip: ``frames`` encoded, ``t_start``/``t_end`` sensor s of the first and last
    frame, ``bytes`` on disk, ``encode_ms`` wall time of decoding + encoding + writing."""

    path: Path
    codec: str
    frames: int
    t_start: float
    t_end: float
    width: int
    height: int
    bytes: int
    encode_ms: float


def _image(f: ClipFrame) -> np.ndarray | None:
    if f.image is not None:
        return f.image
    if f.jpeg is None:
        return None
    return cv2.imdecode(np.frombuffer(f.jpeg, dtype=np.uint8), cv2.IMREAD_COLOR)


def _encoder_options(codec: str, crf: int, preset: str) -> dict[str, str]:
    if codec == "h264":
        return {"crf": str(crf), "preset": preset, "threads": "1"}
    # VP9 constant quality: crf with b:v 0; realtime speed (the clip is written off the frame path,
    # but the station has 2 cores and several vehicles)
    return {"crf": str(min(63, crf + 6)), "b:v": "0", "deadline": "realtime", "cpu-used": "8", "threads": "1"}


def _add_stream(out: Any, codec: str, crf: int, preset: str, size: tuple[int, int]) -> Any:
    """The video stream of ``out`` (an av output container): yuv420p, millisecond time base."""
    stream = out.add_stream(CODECS[codec][2], options=_encoder_options(codec, crf, preset))
    stream.width, stream.height, stream.pix_fmt = size[0], size[1], "yuv420p"
    stream.codec_context.time_base = Fraction(1, 1000)
    stream.time_base = Fraction(1, 1000)
    return stream


def _yuv_frame(img: np.ndarray, size: tuple[int, int], pts_ms: int) -> Any:
    """``img`` (BGR) cropped or resized to ``size`` as an av yuv420p frame with ``pts`` in ms."""
    import av

    if img.shape[1] >= size[0] and img.shape[0] >= size[1]:
        img = img[: size[1], : size[0]]
    else:
        img = cv2.resize(img, size, interpolation=cv2.INTER_AREA)
    # BT.601 limited range, as swscale's bgr24 -> yuv420p (within 1 code value), ~15x faster
    yuv = np.asarray(cv2.cvtColor(np.ascontiguousarray(img), cv2.COLOR_BGR2YUV_I420), dtype=np.uint8)
    vf = av.VideoFrame.from_ndarray(yuv, format="yuv420p")
    vf.pts = pts_ms
    vf.time_base = Fraction(1, 1000)
    return vf


def encode_clip(frames: list[ClipFrame], path: Path, codec: str = "h264", crf: int = 28,
                preset: str = "veryfast") -> ClipInfo:
    """Write ``frames`` (sensor-time ordered) to ``path`` (via ``path.tmp``, renamed when complete).

    Raises ValueError when no frame decodes, OSError when the file cannot be written (disk full):
    the partial file is removed either way.
    """
    import av

    t0 = time.perf_counter()
    fmt = CODECS[codec][0]
    tmp = path.with_name(path.name + ".tmp")
    path.parent.mkdir(parents=True, exist_ok=True)
    written: list[ClipFrame] = []
    size: tuple[int, int] | None = None
    try:
        with av.open(str(tmp), mode="w", format=fmt,
                     options={"movflags": "+faststart"} if fmt == "mp4" else {}) as out:
            stream: Any = None
            last_pts = -1
            for f in frames:
                img = _image(f)
                if img is None:
                    continue
                if size is None:
                    size = (img.shape[1] // 2 * 2, img.shape[0] // 2 * 2)
                    stream = _add_stream(out, codec, crf, preset, size)
                pts = int(round((f.t - (written[0].t if written else f.t)) * 1000.0))
                if pts <= last_pts:
                    continue  # same millisecond as the previous frame: pts must increase
                out.mux(stream.encode(_yuv_frame(img, size, pts)))
                written.append(f)
                last_pts = pts
            if stream is None or size is None:
                raise ValueError("no decodable frame in the clip window")
            out.mux(stream.encode(None))
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return ClipInfo(path, codec, len(written), written[0].t, written[-1].t, size[0], size[1],
                    path.stat().st_size, (time.perf_counter() - t0) * 1e3)
