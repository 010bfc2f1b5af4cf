"""A vehicle with a valid key sends an image that claims to be huge (issue 15, row 12).

A 600-byte JPEG whose frame header says 5000x5000 would decode to 75 MB; the ground station
must refuse it from the header (before decoding), count it, deliver the frame without the
image, and keep decoding the next, normal frames. Real UDP on 127.0.0.1.
"""

from __future__ import annotations

import time
from typing import Any

import cv2
import numpy as np
import pytest

import onboard.link.sender as sender_mod
from gcs.ingest import start_receiver_thread
from onboard.link import Keyring, LinkConfig, LinkSender, StreamSettings, generate_key
from onboard.link.codecs import CodecError, decode_rgb
from onboard.link.synthetic import SyntheticFlight, synthetic_camera
from onboard.sources.base import Frame


def claiming(width: int, height: int) -> bytes:
    """A small valid JPEG whose SOF0 header is patched to claim ``width`` x ``height``."""
    ok, buf = cv2.imencode(".jpg", np.full((16, 16, 3), 128, np.uint8), [cv2.IMWRITE_JPEG_QUALITY, 50])
    b = bytearray(buf.tobytes())
    sof = b.index(b"\xff\xc0")
    b[sof + 5:sof + 9] = height.to_bytes(2, "big") + width.to_bytes(2, "big")
    return bytes(b)


def test_jpeg_header_is_checked_before_decoding() -> None:
    bomb = claiming(5000, 5000)
    assert len(bomb) < 1000
    with pytest.raises(CodecError, match="5000x5000"):
        decode_rgb(bomb)
    assert decode_rgb(claiming(16, 16)).shape == (16, 16, 3)
    for junk in (b"\xff\xd8\xff\xda\x00\x02", b"\xff\xd8", bomb[:40]):
        with pytest.raises(CodecError):
            decode_rgb(junk)


def test_row12_authentic_jpeg_claiming_5000x5000_is_refused_undecoded_and_counted(monkeypatch) -> None:
    key = generate_key("uav1")
    got: list[Any] = []
    rx = start_receiver_thread("127.0.0.1", 0, Keyring([key]), on_frame=got.append)
    real_encode = sender_mod.encode_rgb
    bomb = claiming(5000, 5000)
    sent = {"n": 0}

    def encode(rgb: np.ndarray, quality: int) -> bytes:
        sent["n"] += 1
        return bomb if sent["n"] == 1 else real_encode(rgb, quality)  # the first frame carries the bomb

    monkeypatch.setattr(sender_mod, "encode_rgb", encode)
    frames = list(SyntheticFlight(camera=synthetic_camera(160, 120), frames=3, seed=4))
    link = LinkSender(LinkConfig(gcs=rx.address, settings=StreamSettings(max_kbps=50_000, fps=100)), key=key)
    link.start()
    try:
        for i, f in enumerate(frames):
            link.submit(Frame(i, i * 0.1, f.depth, f.rgb))
            link.flush(5.0)
        deadline = time.monotonic() + 15.0
        while len(got) < 3 and time.monotonic() < deadline:
            time.sleep(0.02)
        assert sorted(f.frame for f in got) == [0, 1, 2]
        first = next(f for f in got if f.frame == 0)
        assert first.rgb is None and first.depth is not None and not first.complete
        assert any("5000x5000" in e for e in first.errors)
        assert all(f.rgb is not None and f.rgb.shape == (120, 160, 3) for f in got if f.frame != 0)
        st = rx.stats()["vehicles"]["uav1"]
        assert st.get("images_too_large") == 1 and st["decode_errors"] == 1
    finally:
        link.close()
        rx.stop()
