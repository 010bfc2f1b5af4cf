"""Issue 22: loss models, the ground's REPORT feedback and the adaptive sender.

Unit tests of the controllers and the impairment's models, then real UDP on 127.0.0.1 for each
loss model (independent, Gilbert-Elliott bursts, a bottleneck with queueing and jitter) with
asserted completion rates. Seeds are fixed; completion is asserted over the frames whose images
were *sent* (a sender starved of CPU on a busy CI machine replaces frames, newest wins) and with
binomial margins, never on timing.
"""

from __future__ import annotations

import asyncio

import numpy as np
import pytest
from linkutil import in_thread, stream

from gcs.ingest import ReceivedFrame, ReceiverConfig, start_receiver
from onboard.link import Keyring, LinkConfig, LinkSender, StreamSettings
from onboard.link.adapt import LinkReport, ProtectionController, RateController, decode_report, encode_report
from onboard.link.fec import FEC_RAPTORQ, FEC_RS
from onboard.link.impair import Impairment, parse_impair
from onboard.link.protocol import ProtocolError


def _report(received: int = 1000, lost: int = 0, bursts: int = 0, kbps: float = 4000.0, delay: float = 5.0,
            ) -> LinkReport:
    return LinkReport(250, received, lost, bursts, kbps, delay, 7, 0, 0)


def test_report_round_trip_and_refusals() -> None:
    r = _report(900, 100, 20, 3500.5, 12.25)
    back = decode_report(encode_report(r))
    assert back == r and back.loss == pytest.approx(0.1) and back.mean_burst == 5.0
    with pytest.raises(ProtocolError):
        decode_report(encode_report(r)[:-1])
    bad = bytearray(encode_report(r))
    bad[16:20] = b"\x7f\xc0\x00\x00"  # NaN kbps
    with pytest.raises(ProtocolError):
        decode_report(bytes(bad))


def test_protection_grows_with_loss_and_bursts_and_is_bounded() -> None:
    pc = ProtectionController(start=0.2)
    assert pc.overhead(150) == 0.2  # nothing measured yet
    pc.update(_report(990, 10, 10))
    low = pc.overhead(150)
    assert 0.05 <= low <= 0.08  # 1 % independent: a few percent
    pc = ProtectionController()
    pc.update(_report(900, 100, 100))
    ind = pc.overhead(150)
    pc.update(_report(900, 100, 20))  # same loss, bursts of 5
    burst = pc.overhead(150)
    assert 0.15 < ind < burst <= 0.30
    pc.update(_report(500, 500, 50))
    assert pc.overhead(150) == 0.30  # the ceiling
    pc.update(_report(1000, 0, 0))  # one clean report: slow decay, not a jump back
    assert pc.overhead(150) > low
    pc.update(_report(5, 5, 5))  # too few datagrams to judge: ignored
    assert pc.loss is not None and pc.loss < 0.5


def test_rate_starts_low_doubles_finds_the_bottleneck_and_probes_back_up() -> None:
    assert RateController(max_kbps=20000).rate_kbps == 20000  # default: start at the cap (as link v2)
    rc = RateController(max_kbps=20000, start_kbps=2000)
    assert rc.rate_kbps == 2000 and rc.startup
    assert rc.update(_report(kbps=1900, delay=5), sent_kbps=2000) == 4000  # start-up: doubles per report
    assert rc.update(_report(kbps=3900, delay=5), sent_kbps=4000) == 8000
    assert rc.update(_report(kbps=4000, delay=5), sent_kbps=8000) == 16000  # short but no loss: not counted yet
    r = rc.update(_report(500, 500, 10, kbps=4000, delay=5), sent_kbps=16000)  # 4 of 16 delivered, half lost
    assert r == pytest.approx(0.9 * 4000) and not rc.startup
    for _ in range(10):  # delivery matches, delay low: probe up slowly (~2 % per report)
        r2 = rc.update(_report(kbps=3600, delay=5), sent_kbps=3600)
    assert r < r2 < 1.3 * r
    rc2 = RateController(max_kbps=8000, start_kbps=8000)
    rc2.update(_report(kbps=5000, delay=80), sent_kbps=7000)
    assert rc2.rate_kbps == 8000  # one slightly late report is a stall, not a queue
    assert RateController(8000, start_kbps=8000).update(_report(kbps=5000, delay=80), sent_kbps=2000) == 8000
    rc2.update(_report(kbps=5000, delay=80), sent_kbps=7000)
    assert rc2.rate_kbps == pytest.approx(0.75 * 5000)  # a standing queue: drain it
    rc2.update(_report(kbps=10, delay=500), sent_kbps=5000)
    assert rc2.min_kbps <= rc2.rate_kbps <= 0.75 * 5000  # held (the 2 s bottleneck estimate); never below the floor
    rc2.set_max(100.0)
    assert rc2.rate_kbps == 100.0  # the operator's cap wins


def test_gilbert_elliott_model_has_the_requested_loss_and_burst_length() -> None:
    imp = Impairment(loss=0.10, burst=5.0, seed=5)
    lost = np.array([imp._lose() for _ in range(200_000)])
    starts = np.flatnonzero(lost[1:] & ~lost[:-1])
    assert lost.mean() == pytest.approx(0.10, abs=0.01)
    assert lost.sum() / len(starts) == pytest.approx(5.0, rel=0.1)


def test_bottleneck_queues_drops_and_jitters() -> None:
    imp = parse_impair("rate=1000,queue=55,jitter=4,seed=1")
    assert imp is not None and imp.timed
    t = [imp._bottleneck(1250, 100.0) for _ in range(8)]  # 10 ms each at 1 Mbit/s, all at once
    due = [x for x in t if x is not None]
    assert len(due) == 6 and t.count(None) == 2  # 55 ms of queue: the 7th and 8th would wait 60, 70 ms
    for k, x in enumerate(due):
        assert 100.0 + 0.01 * (k + 1) <= x <= 100.0 + 0.01 * (k + 1) + 0.004
    with pytest.raises(ValueError):
        parse_impair("rate=-1")


FAST = StreamSettings(max_kbps=150_000, fps=30)


def _run(frames, key, impair: Impairment, n: int, **cfg) -> tuple[dict, dict, list[ReceivedFrame]]:
    async def main():
        got: list[ReceivedFrame] = []
        rx = await start_receiver("127.0.0.1", 0, Keyring([key]), on_frame=got.append,
                                  config=ReceiverConfig(queue_size=256, report_s=0.1))
        link = LinkSender(LinkConfig(gcs=rx.address, settings=cfg.pop("settings", FAST), impair=impair, **cfg),
                          key=key).start()
        await in_thread(stream, link, frames, 30, n)
        await asyncio.sleep(0.8)  # let incomplete frames expire
        sent = link.stats()
        link.close()
        rs = rx.stats()
        assert rx.unaccounted() == 0 and rx.global_counts["internal_errors"] == 0
        await rx.close()
        return sent, rs, got

    return asyncio.run(main())


def _check(frames, sent: dict, v: dict, got: list[ReceivedFrame], min_complete: float) -> None:
    with_images = v["frames_complete"] + v["frames_incomplete"]
    assert with_images >= 0.9 * sent["images_sent"]
    assert v["frames_complete"] >= min_complete * with_images, (v["frames_complete"], with_images)
    assert v["metadata_received"] >= 0.97 * sent["frames_submitted"]  # bench target 99.9 %; CI margin
    for f in got:
        if f.complete and f.depth is not None:  # whatever FEC rebuilt is exactly what was sent
            assert np.array_equal(f.depth, frames[f.frame % len(frames)].depth)


@pytest.mark.parametrize("code", [FEC_RAPTORQ, FEC_RS])
def test_ten_percent_independent_loss_over_udp(qvga_frames, key1, code: int) -> None:
    imp = Impairment(loss=0.10, seed=21)
    sent, rs, got = _run(qvga_frames, key1, imp, 90, fec=code)
    v = rs["vehicles"]["uav1"]
    _check(qvga_frames, sent, v, got, 0.90)  # expected ~99 % (30 % repair on ~30 fragments)
    assert v["fec_code"] == ("raptorq" if code == FEC_RAPTORQ else "rs") and v["frames_rescued"] > 10
    assert 6.0 < v["loss_pct"] < 14.0 and sent["reports_received"] > 5 and v["reports_sent"] > 5


def test_gilbert_elliott_bursts_over_udp(qvga_frames, key1) -> None:
    imp = Impairment(loss=0.10, burst=5.0, seed=22)
    sent, rs, got = _run(qvga_frames, key1, imp, 90)
    v = rs["vehicles"]["uav1"]
    _check(qvga_frames, sent, v, got, 0.70)  # expected ~90 % for ~30-fragment frames at 30 % repair (XOR2D ~60 %)
    assert v["mean_burst"] is not None and v["mean_burst"] > 2.0  # the ground sees the bursts
    assert sent["adaptation"]["loss_estimate"] > 0.04 and sent["adaptation"]["fec_overhead"] >= 0.2


def test_bottleneck_with_queue_and_jitter_over_udp(qvga_frames, key1) -> None:
    """4 Mbit/s bottleneck (the sender is allowed 20): the drain rule finds it; frames still complete."""
    imp = Impairment(loss=0.02, rate=4000, queue=200, jitter=5, seed=23)
    sent, rs, got = _run(qvga_frames, key1, imp, 120, settings=StreamSettings(max_kbps=20_000, fps=30))
    v = rs["vehicles"]["uav1"]
    assert sent["reports_received"] > 5
    assert sent["adaptation"]["rate_kbps"] < 10_000  # followed the bottleneck down (it cannot deliver 20)
    # expected ~85 %: the frames of the first report's worth of overshoot are lost to the full queue;
    # without the delivery check (a sender staying at 20 Mbit/s) it measured ~50 %
    _check(qvga_frames, sent, v, got, 0.60)


def test_a_report_outside_the_current_session_changes_nothing(key1) -> None:
    """A recorded or forged REPORT (other session, wrong key, wrong direction) never moves the controllers."""
    from onboard.link.protocol import MsgType, PacketWriter

    link = LinkSender(LinkConfig(gcs=("127.0.0.1", 9), settings=StreamSettings(max_kbps=8000)), key=key1)
    try:
        body = encode_report(_report(100, 900, 10, kbps=100.0, delay=900.0))
        stale = PacketWriter("uav1", key1.key_id, key1.key, from_ground=True, session=7, peer=8)
        link._on_datagram(stale.pack(MsgType.REPORT, body), ("127.0.0.1", 9))
        other = PacketWriter("uav1", key1.key_id, b"x" * 32, from_ground=True, session=7, peer=8)
        link._on_datagram(other.pack(MsgType.REPORT, body), ("127.0.0.1", 9))
        up = PacketWriter("uav1", key1.key_id, key1.key, from_ground=False, session=7, peer=8)
        link._on_datagram(up.pack(MsgType.REPORT, body), ("127.0.0.1", 9))
        s = link.stats()
        assert s["reports_received"] == 0
        assert s["rx_stale_session"] == 1 and s["rx_auth_failures"] == 1 and s["rx_malformed"] == 1
        assert s["adaptation"]["loss_estimate"] is None and s["adaptation"]["rate_kbps"] == 8000
    finally:
        link.close()
