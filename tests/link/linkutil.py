"""Helpers shared by the link tests (real UDP sockets on 127.0.0.1)."""

from __future__ import annotations

import asyncio
import socket
import threading
import time
from collections.abc import Callable

from onboard.link import KeyEntry, LinkSender
from onboard.link.protocol import MsgType, PacketWriter, ProtocolError, parse_header
from onboard.link.session import GroundCookies, decode_hello, encode_hello_ack
from onboard.sources.base import Frame


class HelloResponder:
    """The ground station's half of the handshake for sockets that only record (test sinks)."""

    def __init__(self, key: KeyEntry | None = None):
        self.key = key
        self.cookies = GroundCookies()

    def answer(self, data: bytes) -> bytes | None:
        """The HELLO_ACK for a HELLO datagram, else None (the key is trusted, not checked)."""
        try:
            h = parse_header(data)
            if h.type is not MsgType.HELLO:
                return None
            t_sent = decode_hello(h.body)
        except ProtocolError:
            return None
        k = self.key
        w = PacketWriter(h.vehicle_id, k.key_id if k else 0, k.key if k else None, from_ground=True,
                         session=self.cookies.issue(h.vehicle_id, h.session), peer=h.session)
        return w.pack(MsgType.HELLO_ACK, encode_hello_ack(t_sent, time.time()))


def stream(link: LinkSender, frames: list[Frame], fps: float, n: int | None = None,
           submit_kwargs: Callable[[int], dict] | None = None) -> float:
    """Submit ``n`` frames (cycling through ``frames``) at ``fps``; returns the worst submit time, s."""
    n = len(frames) if n is None else n
    if hasattr(link, "wait_established"):  # v2: images wait for the handshake (newest wins meanwhile)
        link.wait_established(5.0)
    t0 = time.monotonic()
    worst = 0.0
    for i in range(n):
        due = t0 + i / fps
        d = due - time.monotonic()
        if d > 0:
            time.sleep(d)
        f = frames[i % len(frames)]
        f = Frame(index=i, timestamp=i / fps, depth=f.depth, rgb=f.rgb, pose=f.pose, meta=f.meta)
        t = time.perf_counter()
        link.submit(f, **(submit_kwargs(i) if submit_kwargs else {}))
        worst = max(worst, time.perf_counter() - t)
    link.flush(10.0)
    return worst


async def in_thread(fn: Callable, *args, **kwargs):
    return await asyncio.get_running_loop().run_in_executor(None, lambda: fn(*args, **kwargs))


class UdpProxy:
    """A loopback relay between one vehicle and the ground station that can drop datagrams.

    ``drop(direction, datagram) -> bool`` with direction "up" (vehicle -> ground) or "down".
    """

    def __init__(self, target: tuple[str, int], drop: Callable[[str, bytes], bool]):
        self.target = target
        self.drop = drop
        self.up = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.down = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        for sock in (self.up, self.down):  # room for bursts while the relay thread waits for a CPU
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4 << 20)
            sock.bind(("127.0.0.1", 0))
            sock.settimeout(0.05)
        self.vehicle_addr = None
        self.dropped: list[tuple[str, int]] = []
        self._run = True
        self._threads = [threading.Thread(target=self._pump, args=(d,), daemon=True) for d in ("up", "down")]
        for t in self._threads:
            t.start()

    @property
    def address(self) -> tuple[str, int]:
        return self.up.getsockname()

    def _pump(self, direction: str) -> None:
        src = self.up if direction == "up" else self.down
        while self._run:
            try:
                data, addr = src.recvfrom(2048)
            except (TimeoutError, OSError):
                continue
            if direction == "up":
                self.vehicle_addr = addr
            if self.drop(direction, data):
                self.dropped.append((direction, data[3]))
                continue
            if direction == "up":
                self.down.sendto(data, self.target)
            elif self.vehicle_addr is not None:
                self.up.sendto(data, self.vehicle_addr)

    def close(self) -> None:
        self._run = False
        for t in self._threads:
            t.join(1.0)
        self.up.close()
        self.down.close()
