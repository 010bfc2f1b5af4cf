from __future__ import annotations

import socket
import threading
import time

import numpy as np
import pytest
from linkutil import HelloResponder, stream

from onboard.link import LinkConfig, LinkSender, StreamSettings, parse_impair
from onboard.link.impair import Impairment
from onboard.link.messages import decode_meta
from onboard.link.pacing import FrameRateLimiter, QualityController, TokenBucket
from onboard.link.protocol import MAX_DATAGRAM, MsgType, parse_header
from onboard.link.synthetic import synthetic_camera
from onboard.mission import Mission


class Sink:
    """A UDP socket that answers HELLOs and records (arrival time, datagram) of everything else."""

    def __init__(self, key=None) -> None:
        self.hello = HelloResponder(key)
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4 << 20)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.settimeout(0.05)
        self.got: list[tuple[float, bytes]] = []
        self._run = True
        self._t = threading.Thread(target=self._loop, daemon=True)
        self._t.start()

    @property
    def address(self) -> tuple[str, int]:
        return self.sock.getsockname()

    def _loop(self) -> None:
        while self._run:
            try:
                d, addr = self.sock.recvfrom(2048)
            except (TimeoutError, OSError):
                continue
            reply = self.hello.answer(d)
            if reply is not None:
                self.sock.sendto(reply, addr)
                continue
            self.got.append((time.monotonic(), d))

    def close(self) -> None:
        self._run = False
        self._t.join(1)
        self.sock.close()


def test_bandwidth_cap_quality_adaptation_and_never_blocking(qvga_frames, key1) -> None:
    sink = Sink(key1)
    cap_kbps = 3000.0
    link = LinkSender(LinkConfig(gcs=sink.address, settings=StreamSettings(max_kbps=cap_kbps, fps=30)), key=key1).start()
    n = 60
    t0 = time.monotonic()
    worst = stream(link, qvga_frames, 30, n)
    elapsed = time.monotonic() - t0
    stats = link.stats()
    link.close()
    sink.close()
    assert worst < 0.01  # submit() never waits for the link
    total = sum(len(d) for _, d in sink.got)
    span = sink.got[-1][0] - sink.got[0][0]
    assert total * 8 / 1000 / max(span, elapsed) <= cap_kbps * 1.15
    assert all(len(d) <= MAX_DATAGRAM for _, d in sink.got)
    # metadata for every frame; images only for some, at a lowered quality
    frames_with_meta = set()
    for _, d in sink.got:
        h = parse_header(d)
        if h.type is MsgType.META:
            frames_with_meta.update(r.frame for r in decode_meta(h.body))
    assert frames_with_meta == set(range(n))
    assert stats["metadata_records"] == n
    assert 3 <= stats["images_sent"] < n * 0.7
    assert stats["jpeg_quality"] < 80


def test_images_that_cannot_fit_the_cap_are_skipped_not_queued(qvga_frames, key1) -> None:
    sink = Sink(key1)
    link = LinkSender(LinkConfig(gcs=sink.address, settings=StreamSettings(max_kbps=40, fps=5), max_bundle_s=1.0),
                      key=key1).start()
    stream(link, qvga_frames, 10, 8)
    stats = link.stats()
    link.close()
    sink.close()
    assert stats["images_over_budget"] >= 1 and stats["metadata_records"] == 8
    assert not any(parse_header(d).type is MsgType.FRAG for _, d in sink.got)


def test_calibration_and_mission_are_sent_at_start_and_periodically(key1) -> None:
    sink = Sink(key1)
    cfg = LinkConfig(gcs=sink.address, settings=StreamSettings(max_kbps=50_000), calib_period_s=0.3)
    link = LinkSender(cfg, key=key1, camera=synthetic_camera(320, 240), mission=Mission()).start()
    time.sleep(1.0)
    link.close()
    sink.close()
    types = [parse_header(d).type for _, d in sink.got]
    assert types.count(MsgType.CALIB) >= 4 and types.count(MsgType.MISSION) >= 4


def test_pacing_primitives() -> None:
    b = TokenBucket(100_000.0, burst=10_000.0)
    assert b.consume(5_000) == 0.0
    assert b.consume(10_000) == pytest.approx(0.05, abs=0.01)
    q = QualityController(80, 30, 90)
    assert q.update(200_000, 100_000) < 80 and q.update(1, 100_000) > q.quality - 3
    for _ in range(100):
        q.update(10**9, 1)
    assert q.quality == 30
    lim = FrameRateLimiter(10.0)
    taken = 0
    t0 = time.monotonic()
    while time.monotonic() - t0 < 0.5:
        taken += lim.take()
        time.sleep(0.01)
    assert 4 <= taken <= 8


def test_impairment_spec_and_statistics() -> None:
    imp = parse_impair("loss=0.2,reorder=0.1,dup=0.05,corrupt=0.01,seed=3")
    assert isinstance(imp, Impairment) and imp.loss == 0.2 and parse_impair("") is None
    with pytest.raises(ValueError):
        parse_impair("lose=0.1")
    with pytest.raises(ValueError):
        parse_impair("loss=2")
    out = []
    for i in range(20_000):
        out += imp.process(i.to_bytes(4, "big"))
    out += imp.poll(force=True)
    c = imp.counts
    assert abs(c["lost"] / c["in"] - 0.2) < 0.02 and c["out"] == len(out)
    ints = [int.from_bytes(d, "big") for d in out if len(d) == 4]
    assert any(b < a for a, b in zip(ints, ints[1:], strict=False))  # reordered
    bursty = Impairment(loss=0.05, burst=8, seed=1)
    lost = [not bursty.process(b"x") for _ in range(50_000)]
    runs = np.diff(np.flatnonzero(np.diff(np.r_[0, lost, 0])))[::2]
    assert abs(np.mean(lost) - 0.05) < 0.015 and runs.mean() > 4
