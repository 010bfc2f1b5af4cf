"""Attacks on the link's freshness, over real UDP on 127.0.0.1 (issue 15, rows 1, 2 and 4).

Each test is an attack script: record what crosses the link, restart one end, replay the
recording from another socket, and check that nothing of it is accepted -- and that the
legitimate ends recover. Waits are bounded polls on counters, never fixed sleeps, except
where a datagram must age (the command staleness check).
"""

from __future__ import annotations

import socket
import struct
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "link"))
from linkutil import UdpProxy, stream  # noqa: E402

from gcs.ingest import start_receiver_thread  # noqa: E402
from onboard.link import CommandResult, Keyring, LinkConfig, LinkSender, StreamSettings, generate_key  # noqa: E402
from onboard.link.messages import Command  # noqa: E402
from onboard.link.synthetic import SyntheticFlight, synthetic_camera  # noqa: E402

FAST = StreamSettings(max_kbps=100_000, fps=30)
COMMAND, HELLO = 16, 6


@pytest.fixture(scope="module")
def frames() -> list[Any]:
    return list(SyntheticFlight(camera=synthetic_camera(160, 120), frames=6, seed=5))


@pytest.fixture()
def key() -> Any:
    return generate_key("uav1")


def wait_until(pred: Callable[[], Any], timeout: float = 10.0, what: str = "condition") -> Any:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        v = pred()
        if v:
            return v
        time.sleep(0.02)
    raise AssertionError(f"timed out waiting for {what}")


def vstats(rx: Any, vid: str = "uav1") -> dict[str, Any]:
    return rx.stats()["vehicles"].get(vid, {})


def recorder(calls: list[Command]) -> Callable[[Command], tuple[CommandResult, str]]:
    def handler(cmd: Command) -> tuple[CommandResult, str]:
        calls.append(cmd)
        return CommandResult.ACCEPTED, f"{cmd.kind} applied"

    return handler


def drain(sock: socket.socket) -> list[bytes]:
    sock.setblocking(False)
    out = []
    while True:
        try:
            out.append(sock.recv(2048))
        except BlockingIOError:
            return out


def test_row1_command_replayed_into_a_restarted_aircraft_is_refused(frames, key) -> None:
    rx = start_receiver_thread("127.0.0.1", 0, Keyring([key]))
    commands: list[bytes] = []
    proxy = UdpProxy(rx.address, lambda d, data: d == "down" and data[3] == COMMAND and commands.append(data) is None
                     and False)
    calls1: list[Command] = []
    link1 = LinkSender(LinkConfig(gcs=proxy.address, settings=FAST), key=key, on_command=recorder(calls1)).start()
    try:
        stream(link1, frames[:2], 30)
        wait_until(lambda: vstats(rx).get("datagrams_received", 0) > 0, what="first session")
        ack = rx.send_command("uav1", "set_offset", {"offset_m": 999.0}, timeout=3.0, retry_interval=0.2)
        assert ack.ok and [c.params for c in calls1] == [{"offset_m": 999.0}]
        captured = commands[0]
        link1.close()
        proxy.close()

        # the agent restarts and talks to the ground station again (without the proxy)
        calls2: list[Command] = []
        link2 = LinkSender(LinkConfig(gcs=rx.address, settings=FAST), key=key, on_command=recorder(calls2)).start()
        try:
            stream(link2, frames[:2], 30)
            wait_until(lambda: vstats(rx).get("sessions", 0) >= 2 and rx.send_command(
                "uav1", "loiter", timeout=1.0, retry_interval=0.2).ok, what="second session")
            attacker = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            attacker.bind(("127.0.0.1", 0))
            attacker.sendto(captured, link2.sock.getsockname())  # the recorded command, from elsewhere
            # barrier: a legitimate command sent after the replay is handled after it
            assert rx.send_command("uav1", "resume", timeout=3.0, retry_interval=0.2).ok
            assert [c.kind for c in calls2].count("resume") == 1
            assert all(c.params.get("offset_m") != 999.0 for c in calls2), "replayed command applied"
            assert link2.stats()["rx_stale_session"] >= 1
            attacker.close()
        finally:
            link2.close()
    finally:
        link1.close()
        rx.stop()


def test_row1_withheld_command_delivered_late_is_refused(frames, key) -> None:
    """An attacker holds back a command and delivers it seconds later (same sessions)."""
    rx = start_receiver_thread("127.0.0.1", 0, Keyring([key]))
    held: list[tuple[float, bytes]] = []
    withholding = {"on": False}

    def tap(direction: str, data: bytes) -> bool:
        if direction == "down" and data[3] == COMMAND and withholding["on"]:
            held.append((time.monotonic(), data))
            return True
        return False

    proxy = UdpProxy(rx.address, tap)
    calls: list[Command] = []
    link = LinkSender(LinkConfig(gcs=proxy.address, settings=FAST), key=key, on_command=recorder(calls)).start()
    try:
        stream(link, frames[:2], 30)
        wait_until(lambda: vstats(rx).get("datagrams_received", 0) > 0, what="session")
        withholding["on"] = True
        assert rx.send_command("uav1", "rtl", timeout=0.5, retry_interval=0.2).result is CommandResult.TIMEOUT
        withholding["on"] = False
        t_held, datagram = held[0]
        time.sleep(max(0.0, t_held + 2.5 - time.monotonic()))  # the command ages past the 2 s limit
        attacker = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        attacker.sendto(datagram, link.sock.getsockname())
        attacker.close()
        assert rx.send_command("uav1", "loiter", timeout=3.0, retry_interval=0.2).ok  # barrier
        assert "rtl" not in [c.kind for c in calls], "a 2.5 s old command was applied"
        assert link.stats()["commands_stale"] == 1
    finally:
        link.close()
        proxy.close()
        rx.stop()


def test_row2_recording_replayed_into_a_restarted_ground_station_is_refused(frames, key) -> None:
    rx1 = start_receiver_thread("127.0.0.1", 0, Keyring([key]))
    captured: list[bytes] = []
    proxy = UdpProxy(rx1.address, lambda d, data: d == "up" and captured.append(data) is None and False)
    link = LinkSender(LinkConfig(gcs=proxy.address, settings=FAST), key=key).start()
    stream(link, frames[:5], 30)
    wait_until(lambda: vstats(rx1).get("frames_delivered", 0) == 5, what="5 frames")
    link.close()
    proxy.close()
    rx1.stop()

    got: list[Any] = []
    rx2 = start_receiver_thread("127.0.0.1", 0, Keyring([key]), on_frame=got.append)
    attacker = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    attacker.bind(("127.0.0.1", 0))
    try:
        for d in captured:
            attacker.sendto(d, rx2.address)
        wait_until(lambda: rx2.stats()["global"]["datagrams_total"] == len(captured), what="replay processed")
        v = vstats(rx2)
        assert v.get("datagrams_received", 0) == 0 and v.get("frames_delivered", 0) == 0 and not got
        ack = rx2.send_command("uav1", "rtl", timeout=0.6, retry_interval=0.2)
        assert ack.result is CommandResult.NO_ROUTE
        assert not [d for d in drain(attacker) if d[3] == COMMAND], "the operator's command went to the replayer"
        assert rx2.receiver.unaccounted() == 0
    finally:
        attacker.close()
        rx2.stop()


def test_row4_new_aircraft_session_with_a_clock_10s_behind_is_accepted(frames, key) -> None:
    rx = start_receiver_thread("127.0.0.1", 0, Keyring([key]))
    try:
        link1 = LinkSender(LinkConfig(gcs=rx.address, settings=FAST), key=key).start()
        stream(link1, frames[:3], 30)
        wait_until(lambda: vstats(rx).get("frames_delivered", 0) == 3, what="first session")
        link1.close()
        # the restarted aircraft's clock is 10 s behind: v1 numbered datagrams by that clock
        behind = int((time.time() - 10.0) * 1e6)
        link2 = LinkSender(LinkConfig(gcs=rx.address, settings=FAST), key=key, seq_start=behind).start()
        try:
            stream(link2, frames[:3], 30)
            wait_until(lambda: vstats(rx).get("frames_delivered", 0) >= 6, timeout=15.0,
                       what="the second session's frames")
        finally:
            link2.close()
        assert vstats(rx)["sessions"] == 2
    finally:
        rx.stop()


def test_link_recovers_when_either_end_restarts_mid_flight(frames, key) -> None:
    """Ground station restart on the same port while the aircraft keeps streaming, then an aircraft restart."""
    rx1 = start_receiver_thread("127.0.0.1", 0, Keyring([key]))
    port = rx1.address[1]
    calls: list[Command] = []
    link = LinkSender(LinkConfig(gcs=rx1.address, settings=FAST), key=key, on_command=recorder(calls)).start()
    rx2 = None
    try:
        stream(link, frames[:3], 30)
        wait_until(lambda: vstats(rx1).get("frames_delivered", 0) == 3, what="before the restart")
        rx1.stop()
        rx2 = start_receiver_thread("127.0.0.1", port, Keyring([key]))
        t0 = time.monotonic()
        passes = 0
        while passes < 20:  # keep flying; the link re-establishes by itself
            passes += 1
            stream(link, frames[:3], 30)
            if vstats(rx2).get("frames_complete", 0) >= 3:
                break
        took = time.monotonic() - t0
        assert vstats(rx2)["frames_complete"] >= 3, f"not re-established after {took:.1f} s ({passes} passes)"
        assert vstats(rx2)["stale_session"] >= 1 and link.stats()["handshakes"] == 2
        assert rx2.send_command("uav1", "loiter", timeout=3.0, retry_interval=0.2).ok
    finally:
        link.close()
        if rx2 is not None:
            rx2.stop()
        rx1.stop()


def test_hello_floods_and_reflections_allocate_nothing_and_change_nothing(frames, key) -> None:
    rx = start_receiver_thread("127.0.0.1", 0, Keyring([key]))
    captured: list[bytes] = []
    proxy = UdpProxy(rx.address, lambda d, data: d == "up" and captured.append(data) is None and False)
    link = LinkSender(LinkConfig(gcs=proxy.address, settings=FAST), key=key).start()
    attacker = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    attacker.bind(("127.0.0.1", 0))
    try:
        stream(link, frames[:2], 30)
        wait_until(lambda: vstats(rx).get("frames_delivered", 0) == 2, what="session")
        route = vstats(rx)["address"]
        hello = next(d for d in captured if d[3] == HELLO)
        forged = bytearray(hello)
        forged[-1] ^= 1
        n = 2000
        t0 = time.monotonic()
        for _ in range(n):
            attacker.sendto(hello, rx.address)  # an authentic, replayed HELLO
            attacker.sendto(bytes(forged), rx.address)  # a forged one
        wait_until(lambda: rx.stats()["global"]["datagrams_total"] >= 2 * n, what="flood processed")
        elapsed = time.monotonic() - t0
        v = vstats(rx)
        assert v["auth_failures"] == n and v["hellos"] >= n
        assert v["hello_acks_sent"] <= 10 + 20 * (elapsed + 1) + 40  # rate-limited answers (+ the link's own)
        assert len(rx.receiver._vehicles) == 1 and v["address"] == route  # no state, the route did not move
        # reflection: the ground's answers sent back to the ground, the aircraft's datagrams to the aircraft
        acks = [d for d in drain(attacker) if d[3] == 17]
        assert acks, "expected some (rate-limited) answers"
        for d in acks[:5]:
            attacker.sendto(d, rx.address)
        for d in captured[:5]:
            attacker.sendto(d, link.sock.getsockname())
        wait_until(lambda: rx.stats()["global"]["wrong_direction"] == 5, what="reflections counted")
        wait_until(lambda: link.stats()["rx_malformed"] == 5, what="reflections at the aircraft")
        assert rx.send_command("uav1", "loiter", timeout=3.0, retry_interval=0.2).result is CommandResult.UNSUPPORTED
        assert rx.receiver.unaccounted() == 0
    finally:
        attacker.close()
        link.close()
        proxy.close()
        rx.stop()


def test_version_1_datagrams_are_refused_and_counted(key) -> None:
    import hmac

    rx = start_receiver_thread("127.0.0.1", 0, Keyring([key]))
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        head = struct.pack(">2sBBBBIIQ", b"PW", 1, 1, 1, 4, key.key_id, 7, int(time.time() * 1e6)) + b"uav1"
        body = b"\x01" + struct.pack(">IddBBH", 0, time.time(), time.time(), 0, 0, 2) + b"{}"
        d = head + body
        s.sendto(d + hmac.digest(key.key, d, "sha256")[:16], rx.address)
        wait_until(lambda: rx.stats()["global"]["datagrams_total"] == 1, what="datagram processed")
        assert rx.stats()["global"]["unsupported_version"] == 1 and not rx.vehicles()
    finally:
        s.close()
        rx.stop()
