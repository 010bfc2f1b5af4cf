"""Acceptance tests of the link over real UDP sockets on 127.0.0.1."""

from __future__ import annotations

import asyncio
import socket
import time

import numpy as np
import pytest
from linkutil import UdpProxy, in_thread, stream

from gcs.ingest import ReceivedFrame, ReceiverConfig, start_receiver
from onboard.dataset import FlightReader
from onboard.link import (
    CommandResult,
    Impairment,
    Keyring,
    LinkConfig,
    LinkSender,
    StreamSettings,
    generate_key,
)
from onboard.link.messages import Command, encode_command
from onboard.link.protocol import MsgType, PacketWriter
from onboard.mission import mission_for_flight
from onboard.sources.base import Frame

FAST = StreamSettings(max_kbps=150_000, fps=30)


def psnr(a: np.ndarray, b: np.ndarray) -> float:
    mse = np.mean((a.astype(float) - b.astype(float)) ** 2)
    return 10 * np.log10(255**2 / max(mse, 1e-9))


def test_recorded_flight_round_trip_is_bit_exact(vga_flight, key1) -> None:
    src = FlightReader(vga_flight)
    frames = list(src)
    mission = mission_for_flight(vga_flight)

    async def main() -> dict[int, ReceivedFrame]:
        got: dict[int, ReceivedFrame] = {}
        rx = await start_receiver("127.0.0.1", 0, Keyring([key1]), on_frame=lambda f: got.__setitem__(f.frame, f),
                                  config=ReceiverConfig(queue_size=16))
        link = LinkSender(LinkConfig(gcs=rx.address, settings=StreamSettings(max_kbps=100_000, fps=10)), key=key1,
                          camera=src.camera, mission=mission).start()
        telemetry = {"mode": "GUIDED", "armed": True, "battery_v": 15.1}
        await in_thread(stream, link, frames, 10, submit_kwargs=lambda i: {"telemetry": telemetry,
                                                                            "navigator": {"state": "following"}})
        await asyncio.sleep(0.3)
        link.close()
        stats = rx.stats()["vehicles"]["uav1"]
        await rx.close()
        assert stats["frames_complete"] == len(frames) and stats["auth_failures"] == 0
        assert stats["latency_ms_p50"] is not None and stats["kbps"] >= 0
        return got

    got = asyncio.run(main())
    assert sorted(got) == list(range(len(frames)))
    for fr in frames:
        f = got[fr.index]
        assert f.complete and f.images_sent and f.has_metadata and f.vehicle_id == "uav1"
        assert f.depth is not None and f.depth.dtype == np.uint16 and np.array_equal(f.depth, fr.depth)
        assert f.rgb is not None and f.rgb.shape == fr.rgb.shape and psnr(f.rgb, fr.rgb) > 30
        assert f.camera is not None and f.camera.to_dict() == src.camera.to_dict()
        assert f.mission == mission
        assert f.metadata["index"] == fr.index and f.telemetry["mode"] == "GUIDED"
        assert f.navigator == {"state": "following"}
        assert f.metadata["pose"][:3] == pytest.approx(list(fr.pose.t), abs=1e-5)
        assert f.t_sensor <= f.t_sent <= f.t_received <= f.t_decoded and 0 < f.latency_ms < 5000


def _run_impaired(frames: list[Frame], key, impair: Impairment, n: int) -> tuple[dict, dict, list[ReceivedFrame]]:
    async def main():
        got: list[ReceivedFrame] = []
        rx = await start_receiver("127.0.0.1", 0, Keyring([key]), on_frame=got.append,
                                  config=ReceiverConfig(queue_size=64))
        link = LinkSender(LinkConfig(gcs=rx.address, settings=FAST, impair=impair), key=key,
                          camera=None).start()
        await in_thread(stream, link, frames, 30, n)
        await asyncio.sleep(0.8)  # let incomplete frames expire
        sent = link.stats()
        link.close()
        rs = rx.stats()
        assert rx.unaccounted() == 0 and rx.global_counts["internal_errors"] == 0
        await rx.close()
        return sent, rs, got

    return asyncio.run(main())


def test_loss_reorder_duplication_one_percent(qvga_frames, key1) -> None:
    n = 90
    imp = Impairment(loss=0.01, reorder=0.02, dup=0.01, seed=11)
    sent, rs, got = _run_impaired(qvga_frames, key1, imp, n)
    v = rs["vehicles"]["uav1"]
    assert imp.counts["lost"] > 10 and imp.counts["reordered"] > 10 and imp.counts["duplicated"] > 5
    assert v["metadata_received"] >= n - 1  # >= 99 % (expected 100 %: three copies + a piggy-back)
    assert v["frames_complete"] >= 0.95 * sent["images_sent"]
    assert v["replayed"] >= imp.counts["duplicated"]  # duplicates are dropped by the replay window
    assert v["fec_recovered"] > 0 and 0.3 < v["loss_pct"] < 3.0
    by_frame = {f.frame: f for f in got}
    for f in got:
        if f.complete:  # whatever FEC rebuilt must be exactly what was sent
            assert np.array_equal(f.depth, qvga_frames[f.frame % len(qvga_frames)].depth)
    assert len(by_frame) == len(got)  # each frame delivered once


def test_ten_percent_loss_keeps_metadata_flowing(qvga_frames, key1) -> None:
    n = 90
    imp = Impairment(loss=0.10, reorder=0.02, dup=0.01, corrupt=0.001, seed=12)
    sent, rs, got = _run_impaired(qvga_frames, key1, imp, n)
    v = rs["vehicles"]["uav1"]
    assert v["metadata_received"] >= 0.97 * n  # target 99 %; 0.1^4 per frame expected
    assert v["frames_complete"] > 0 and 5.0 < v["loss_pct"] < 20.0
    assert sum(f.complete for f in got if f.images_sent) >= 0.8 * sum(f.images_sent for f in got)  # RaptorQ (#22)
    for f in got:
        if f.complete:
            assert np.array_equal(f.depth, qvga_frames[f.frame % len(qvga_frames)].depth)


def test_forged_and_replayed_datagrams_are_rejected_and_counted(qvga_frames, key1) -> None:
    async def main() -> None:
        got: list[ReceivedFrame] = []
        rx = await start_receiver("127.0.0.1", 0, Keyring([key1]), on_frame=got.append,
                                  config=ReceiverConfig(queue_size=64))
        captured: list[bytes] = []

        def tap(direction: str, d: bytes) -> bool:
            if direction == "up":
                captured.append(d)
            return False

        proxy = UdpProxy(rx.address, tap)
        link = LinkSender(LinkConfig(gcs=proxy.address, settings=FAST), key=key1).start()
        await in_thread(stream, link, qvga_frames[:5], 30)
        await asyncio.sleep(0.3)
        sent = link.stats()["images_sent"]  # (a sender starved of CPU may replace one frame's images)
        link.close()
        proxy.close()
        before = rx.stats()["vehicles"]["uav1"]
        delivered = len(got)
        # every frame whose images were sent is complete, unless the relay lost a datagram under load
        # (the receiver measures that as a sequence gap)
        assert before["frames_complete"] == sent >= 3 or before["datagrams_lost"] > 0
        assert before["frames_started"] == 5

        attacker = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        for d in captured:  # 1. replay everything
            attacker.sendto(d, rx.address)
        wrong = generate_key("uav1", key_id=key1.key_id)  # 2. right key id, wrong key
        forger = PacketWriter("uav1", wrong.key_id, wrong.key)
        for d in captured[:50]:
            attacker.sendto(forger.pack(MsgType(d[3]), d[38:-16]), rx.address)
        other = generate_key("uav1")  # 3. unknown key id
        for d in captured[:20]:
            attacker.sendto(PacketWriter("uav1", other.key_id, other.key).pack(MsgType(d[3]), d[38:-16]), rx.address)
        for d in captured[:20]:  # 4. unauthenticated (CRC only), 5. one bit flipped
            attacker.sendto(PacketWriter("uav1").pack(MsgType(d[3]), d[38:-16]), rx.address)
            flipped = bytearray(d)
            flipped[40] ^= 0x10
            attacker.sendto(bytes(flipped), rx.address)
        for d in captured[:10]:  # 6. truncated
            attacker.sendto(d[:-3], rx.address)
        attacker.close()
        await asyncio.sleep(0.5)
        after = rx.stats()
        v = after["vehicles"]["uav1"]
        hellos = sum(d[3] == MsgType.HELLO for d in captured)
        assert v["replayed"] - before["replayed"] == len(captured) - hellos
        assert v["hellos"] - before["hellos"] == hellos  # answered, but they change nothing
        assert v["auth_failures"] - before["auth_failures"] == 50 + 20 + 20 + 10
        assert after["global"]["unknown_key"] == 20
        assert v["datagrams_received"] == before["datagrams_received"]
        assert len(got) == delivered and v["frames_complete"] == before["frames_complete"]
        assert rx.unaccounted() == 0
        await rx.close()

    asyncio.run(main())


def test_command_round_trip_with_ack_and_retry(qvga_frames, key1) -> None:
    calls: list[Command] = []

    def handler(cmd: Command) -> tuple[CommandResult, str]:
        calls.append(cmd)
        return CommandResult.ACCEPTED, f"{cmd.kind} ok"

    dropped = {"command": 0, "ack": 0}

    def drop_first(direction: str, d: bytes) -> bool:
        if direction == "down" and d[3] == MsgType.COMMAND and dropped["command"] == 0:
            dropped["command"] += 1
            return True
        if direction == "up" and d[3] == MsgType.ACK and dropped["ack"] == 0:
            dropped["ack"] += 1
            return True
        return False

    async def main() -> None:
        rx = await start_receiver("127.0.0.1", 0, Keyring([key1]))
        proxy = UdpProxy(rx.address, drop_first)
        link = LinkSender(LinkConfig(gcs=proxy.address, settings=FAST), key=key1, on_command=handler).start()
        await in_thread(stream, link, qvga_frames[:2], 30)
        ack = await rx.send_command("uav1", "loiter", timeout=4.0, retry_interval=0.2)
        assert ack.result is CommandResult.ACCEPTED and ack.message == "loiter ok"
        assert ack.attempts == 3  # 1st command dropped; 2nd applied but its ack dropped; 3rd re-acked
        assert len(calls) == 1 and dropped == {"command": 1, "ack": 1}
        assert link.stats()["commands_duplicate"] == 1

        ack = await rx.send_command("uav1", "set_offset", {"offset_m": 0.35}, retry_interval=0.2)
        assert ack.ok and calls[-1].params == {"offset_m": 0.35}
        ack = await rx.send_command("uav1", "set_stream", {"fps": 5, "jpeg_quality": 60}, retry_interval=0.2)
        assert ack.ok and link.settings.fps == 5 and link.settings.jpeg_quality == 60
        assert len(calls) == 2  # set_stream is the link's own
        ack = await rx.send_command("uav1", "barrel_roll", retry_interval=0.2)
        assert ack.result is CommandResult.UNSUPPORTED
        with pytest.raises(ValueError):
            await rx.send_command("uav1", "set_offset", {"offset_m": "left"})
        assert (await rx.send_command("nobody", "rtl")).result is CommandResult.NO_ROUTE

        # a forged command straight at the aircraft's socket is ignored
        forger = generate_key("uav1", key_id=key1.key_id)
        fw = PacketWriter("uav1", forger.key_id, forger.key, from_ground=True)
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.sendto(fw.pack(MsgType.COMMAND, encode_command(Command(999, "rtl"))), link.sock.getsockname())
        s.close()
        await asyncio.sleep(0.3)
        assert link.stats()["rx_auth_failures"] == 1 and all(c.command_id != 999 for c in calls)

        link.close()
        t0 = time.monotonic()
        ack = await rx.send_command("uav1", "rtl", timeout=0.7, retry_interval=0.2)
        assert ack.result is CommandResult.TIMEOUT and ack.attempts >= 3 and time.monotonic() - t0 < 2.0
        st = rx.stats()["vehicles"]["uav1"]
        assert st["commands_timeout"] == 1 and st["commands_acked"] == 4
        proxy.close()
        await rx.close()

    asyncio.run(main())


def test_two_vehicles_at_once(qvga_frames, key1, key2) -> None:
    shifted = [Frame(f.index, f.timestamp, f.depth + np.uint16(7) * (f.depth > 0), f.rgb, f.pose)
               for f in qvga_frames[:12]]

    async def main() -> None:
        got: list[ReceivedFrame] = []
        rx = await start_receiver("127.0.0.1", 0, Keyring([key1, key2]), on_frame=got.append,
                                  config=ReceiverConfig(queue_size=64))
        a = LinkSender(LinkConfig(gcs=rx.address, settings=FAST), key=key1).start()
        b = LinkSender(LinkConfig(gcs=rx.address, settings=FAST), key=key2).start()
        await asyncio.gather(in_thread(stream, a, qvga_frames[:12], 20), in_thread(stream, b, shifted, 20))
        await asyncio.sleep(0.4)
        images_sent = {"uav1": a.stats()["images_sent"], "uav2": b.stats()["images_sent"]}
        a.close()
        b.close()
        st = rx.stats()["vehicles"]
        await rx.close()
        assert set(st) == {"uav1", "uav2"}
        for vid in ("uav1", "uav2"):
            # every frame whose images were sent arrived complete; a sender starved of CPU (2 busy
            # cores) replaces some frames' images by newer ones (newest wins), never their metadata
            assert st[vid]["frames_complete"] == images_sent[vid] >= 6 and st[vid]["metadata_received"] == 12
            assert st[vid]["auth_failures"] == 0
        for f in got:
            src = (qvga_frames if f.vehicle_id == "uav1" else shifted)[f.frame]
            if f.complete:
                assert np.array_equal(f.depth, src.depth)

    asyncio.run(main())


def test_insecure_lab_mode_and_its_refusal_by_a_secure_receiver(qvga_frames, key1, caplog) -> None:
    async def main() -> None:
        got: list[ReceivedFrame] = []
        lab = await start_receiver("127.0.0.1", 0, None, on_frame=got.append, insecure=True)
        secure = await start_receiver("127.0.0.1", 0, Keyring([key1]))
        l1 = LinkSender(LinkConfig(gcs=lab.address, settings=FAST), key=None, vehicle_id="lab1").start()
        l2 = LinkSender(LinkConfig(gcs=secure.address, settings=FAST), key=None, vehicle_id="uav1").start()
        await asyncio.gather(in_thread(stream, l1, qvga_frames[:3], 30), in_thread(stream, l2, qvga_frames[:3], 30))
        await asyncio.sleep(0.3)
        l1.close()
        l2.close()
        assert lab.stats()["vehicles"]["lab1"]["frames_complete"] == 3
        s = secure.stats()
        assert s["vehicles"] == {} and s["global"]["unauthenticated"] > 0
        await lab.close()
        await secure.close()

    with caplog.at_level("WARNING"):
        asyncio.run(main())
    assert "INSECURE" in caplog.text and "UNAUTHENTICATED" in caplog.text


def test_threaded_receiver_for_synchronous_callers(qvga_frames, key1, tmp_path) -> None:
    from gcs.ingest import start_receiver_thread
    from onboard.link import write_key_file

    key_file = write_key_file(key1, tmp_path / "uav1.key")
    got: list[ReceivedFrame] = []
    rx = start_receiver_thread("127.0.0.1", 0, key_file=str(key_file), on_frame=got.append)
    try:
        link = LinkSender(LinkConfig(gcs=rx.address, settings=FAST), key=key1,
                          on_command=lambda c: (CommandResult.REJECTED, "not now")).start()
        stream(link, qvga_frames[:4], 30)
        time.sleep(0.3)
        sent = link.stats()["images_sent"]  # (a sender starved of CPU may replace one frame's images)
        assert rx.vehicles() == ["uav1"] and rx.stats()["vehicles"]["uav1"]["frames_complete"] == sent >= 2
        assert rx.latest("uav1") is not None and rx.latest("uav1").frame == 3
        acks = []
        fut = rx.send_command("uav1", "resume", on_ack=acks.append, retry_interval=0.2)
        assert isinstance(fut.command_id, int)
        ack = fut.result(5)
        assert ack.result is CommandResult.REJECTED and ack.message == "not now" and acks == [ack]
        assert ack.command_id == fut.command_id
        assert rx.send_command("uav1", "set_stream", {"max_kbps": 5000}).ok
        assert link.settings.max_kbps == 5000
        link.close()
    finally:
        rx.stop()
    assert len(got) == 4
