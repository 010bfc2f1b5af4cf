"""Link sessions: the per-boot handshake that makes every datagram fresh (docs/protocol.md §2).

Both ends pick nonces; every datagram carries the sender's nonce (``session``) and the
receiver's (``peer``) in its header, under the HMAC tag, so a datagram recorded in an earlier
session of *either* end fails in the current one::

    aircraft                                             ground station
    A = random u64 (per handshake)
    HELLO   session=A peer=0  {t_sent}      ------->     G = cookie(vehicle, A)  (no state kept)
            <-------  HELLO_ACK session=G peer=A {echo t_sent, t_ground}
    META/FRAG/... session=A peer=G           ------->     cookie(vehicle, A) == G and G newer
                                                          than the vehicle's current session:
                                                          (A, G) becomes current; route moves
            <-------  COMMAND session=G peer=A {t_issued}

Ground side (:class:`GroundCookies`): ``G = c ‖ trunc32(HMAC(boot secret, vehicle ‖ A ‖ c))``
with ``c`` a per-boot strictly increasing counter (milliseconds since the ground station
started, at least +1 per issue). Nothing is stored per HELLO, so a HELLO flood allocates
nothing; a G from an earlier ground-station boot fails the HMAC (new secret); a G issued
before the vehicle's current session has a smaller ``c`` and cannot take over again.

Aircraft side (:class:`AirSession`): one nonce per handshake, HELLO every
:data:`HELLO_RETRY_S` until a HELLO_ACK naming it arrives; ground datagrams are accepted
only with ``peer`` = the current nonce and ``session`` = the current G. A HELLO_ACK for the
current nonce with a different G (the ground station restarted and is telling us, or a
replay) starts a new handshake with a new nonce -- at most one per
:data:`REHANDSHAKE_MIN_S` -- and the old session keeps carrying data until it completes.
The handshake also measures the offset of the ground's clock (the command staleness check
needs no synchronised clocks).
"""

from __future__ import annotations

import hashlib
import hmac
import secrets
import struct
import threading
import time
from collections import deque
from dataclasses import dataclass

from onboard.link.auth import KeyEntry, ReplayWindow
from onboard.link.protocol import Header, MsgType, PacketWriter, ProtocolError, new_nonce

__all__ = [
    "COMMAND_MAX_AGE_S",
    "HELLO_RETRY_S",
    "KEEPALIVE_S",
    "REHANDSHAKE_MIN_S",
    "AirSession",
    "GroundCookies",
    "decode_hello",
    "decode_hello_ack",
    "encode_hello",
    "encode_hello_ack",
]

HELLO_RETRY_S = 0.25  # HELLO repeat while a handshake is open (a lost HELLO/ACK costs this much)
KEEPALIVE_S = 5.0  # HELLO on the established session: re-measures the ground clock offset
REHANDSHAKE_MIN_S = 1.0  # a HELLO_ACK that disowns our session starts a new handshake at most this often
COMMAND_MAX_AGE_S = 2.0  # a command older than this (ground clock, offset-corrected) is refused
COMMAND_MAX_FUTURE_S = 0.5  # ... and one dated this far in the future
_HELLO = struct.Struct(">dQ")  # t_sent (aircraft monotonic s), reserved 0: padded to the ACK's size
_HELLO_ACK = struct.Struct(">dd")  # echoed t_sent, t_ground (ground wall clock, Unix s)


def encode_hello(t_sent: float) -> bytes:
    return _HELLO.pack(t_sent, 0)


def decode_hello(body: memoryview) -> float:
    if len(body) != _HELLO.size:
        raise ProtocolError("HELLO of wrong size")
    return _HELLO.unpack_from(body)[0]


def encode_hello_ack(echo: float, t_ground: float) -> bytes:
    return _HELLO_ACK.pack(echo, t_ground)


def decode_hello_ack(body: memoryview) -> tuple[float, float]:
    if len(body) != _HELLO_ACK.size:
        raise ProtocolError("HELLO_ACK of wrong size")
    return _HELLO_ACK.unpack_from(body)


class GroundCookies:
    """Stateless ground nonces for aircraft sessions (see module doc). Thread-safe."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._new_secret()

    def _new_secret(self) -> None:
        self._secret = secrets.token_bytes(32)
        self._t0 = time.monotonic()
        self._last = 0

    def _tag(self, vehicle_id: str, air_session: int, c: int) -> int:
        msg = vehicle_id.encode() + struct.pack(">QI", air_session, c)
        return int.from_bytes(hmac.digest(self._secret, msg, hashlib.sha256)[:4], "big")

    def issue(self, vehicle_id: str, air_session: int) -> int:
        """A fresh ground nonce for the aircraft session ``air_session`` of ``vehicle_id``."""
        with self._lock:
            c = max(self._last + 1, int((time.monotonic() - self._t0) * 1000.0) + 1)
            if c > 0xFFFFFFFF:  # 49 days of uptime (or 4e9 issues): new secret, vehicles re-handshake
                self._new_secret()
                c = 1
            self._last = c
            return (c << 32) | self._tag(vehicle_id, air_session, c)

    def check(self, vehicle_id: str, air_session: int, peer: int) -> int | None:
        """The issue counter of ``peer`` when this boot issued it for that session, else None."""
        c = peer >> 32
        if c == 0 or c > self._last:
            return None
        ok = hmac.compare_digest(self._tag(vehicle_id, air_session, c).to_bytes(4, "big"),
                                 (peer & 0xFFFFFFFF).to_bytes(4, "big"))
        return c if ok else None


@dataclass
class _Established:
    writer: PacketWriter  # our datagrams: session=A, peer=G
    ground: int  # G
    window: ReplayWindow


class AirSession:
    """The aircraft's side of the handshake (see module doc). Thread-safe.

    ``writer`` is the current session's packet writer (None until the first handshake
    completes); :meth:`due_hello` yields the HELLO to send now, if any;
    :meth:`on_hello_ack` / :meth:`accept_ground` judge what the ground sends.
    """

    def __init__(self, vehicle_id: str, key: KeyEntry | None, seq_start: int | None = None):
        self.vehicle_id = vehicle_id
        self.key = key
        self._seq_start = seq_start
        self._lock = threading.Lock()
        self._cur: _Established | None = None
        self._pending: PacketWriter | None = None
        self._keepalive: PacketWriter | None = None
        self._next_hello = 0.0
        self._last_rehandshake = -1e9
        self._hellos: deque[float] = deque(maxlen=8)  # t_sent of recent HELLOs (echo check)
        self._opening: deque[float] = deque(maxlen=64)  # t_sent of the HELLOs that opened the current session
        self.clock_offset: float | None = None  # ground wall clock - our monotonic clock, s
        self.clock_error: float = 0.0  # half the round trip of the offset sample, s
        self.handshakes = 0
        self._start(time.monotonic())

    def _writer(self, peer: int, session: int | None = None) -> PacketWriter:
        k = self.key
        return PacketWriter(self.vehicle_id, k.key_id if k else 0, k.key if k else None,
                            session=session if session is not None else new_nonce(), seq_start=self._seq_start,
                            peer=peer)

    def _start(self, now: float) -> None:
        self._opening_next: list[float] = []
        self._pending = self._writer(0)
        self._next_hello = now

    @property
    def writer(self) -> PacketWriter | None:
        cur = self._cur
        return cur.writer if cur is not None else None

    @property
    def established(self) -> bool:
        return self._cur is not None

    @property
    def nonce(self) -> int:
        """Our nonce of the current session (0 before the first handshake)."""
        cur = self._cur
        return cur.writer.session if cur is not None else 0

    def max_body(self) -> int:
        return (self._pending or self._cur.writer).max_body  # type: ignore[union-attr]

    def due_hello(self, now: float) -> bytes | None:
        """The HELLO to send at ``now`` (monotonic), if one is due: handshake retries, keepalives."""
        with self._lock:
            if now < self._next_hello:
                return None
            w = self._pending or (self._cur.writer if self._cur else None)
            if w is None:
                return None
            self._next_hello = now + (HELLO_RETRY_S if self._pending is not None else KEEPALIVE_S)
            self._hellos.append(now)
            if self._pending is not None:
                self._opening_next.append(now)
            else:  # keepalive: own numbers, so the ground counts no sequence gap
                if self._keepalive is None or self._keepalive.session != w.session:
                    self._keepalive = self._writer(0, w.session)
                w = self._keepalive
        return w.pack(MsgType.HELLO, encode_hello(now))

    def next_hello_in(self, now: float) -> float:
        return max(0.0, self._next_hello - now)

    def on_hello_ack(self, h: Header, now: float) -> str:
        """Judge an authenticated HELLO_ACK: "established", "current", "rehandshake" or "stale"."""
        echo, t_ground = decode_hello_ack(h.body)
        with self._lock:
            pend, cur = self._pending, self._cur
            if pend is not None and h.peer == pend.session:
                pend.peer = h.session
                self._cur = _Established(pend, h.session, ReplayWindow())
                self._pending = None
                self._opening = deque(self._opening_next, maxlen=64)
                self._next_hello = now + KEEPALIVE_S
                self.handshakes += 1
                self._clock_sample(echo, t_ground, now)
                return "established"
            if cur is not None and h.peer == cur.writer.session:
                if h.session == cur.ground:
                    self._clock_sample(echo, t_ground, now)
                    return "current"
                if echo in self._opening:  # a second answer to a HELLO retry of the opening: not a disowning
                    return "current"
                if pend is None and now - self._last_rehandshake >= REHANDSHAKE_MIN_S:
                    self._last_rehandshake = now
                    self._start(now)
                return "rehandshake"
            return "stale"

    def _clock_sample(self, echo: float, t_ground: float, now: float) -> None:
        """Offset of the ground clock from a HELLO_ACK answering one of our recent HELLOs."""
        if echo not in self._hellos or not (0.0 <= now - echo <= 2.0):
            return  # not an answer to a HELLO we sent lately (a replay): no time sample
        rtt = now - echo
        self.clock_offset = t_ground - (echo + rtt / 2.0)
        self.clock_error = rtt / 2.0

    def accept_ground(self, h: Header) -> str:
        """Judge an authenticated COMMAND header: "ok", "stale" (other session) or "replayed"."""
        with self._lock:
            cur = self._cur
            if cur is None or h.peer != cur.writer.session or h.session != cur.ground:
                return "stale"
            return "ok" if cur.window.accept(h.seq) else "replayed"

    def command_age(self, t_issued: float, now: float) -> float | None:
        """Age of a command issued at ground time ``t_issued`` (s), or None without a clock sample."""
        if self.clock_offset is None:
            return None
        return now + self.clock_offset - t_issued

    def command_fresh(self, t_issued: float, now: float, max_age_s: float = COMMAND_MAX_AGE_S) -> bool:
        """True when the command's issue time is within ``max_age_s`` of now (ground clock)."""
        age = self.command_age(t_issued, now)
        if age is None:
            return False
        slack = self.clock_error
        return -COMMAND_MAX_FUTURE_S - slack <= age <= max_age_s + slack
