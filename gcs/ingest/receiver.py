"""The asyncio UDP receiver of the ground station: authentication, reassembly, delivery, commands.

Start it on a running event loop (a FastAPI lifespan, a CLI, a test)::

    rx = await start_receiver("0.0.0.0", 14600, load_keyring("keys/"), on_frame=handle)
    ...
    ack = await rx.send_command("uav1", CommandType.LOITER)
    print(rx.stats())
    await rx.close()

``on_frame(frame: ReceivedFrame)`` may be a plain function or a coroutine function; it is
called from one delivery task per vehicle, so a slow consumer of one vehicle delays neither
the receive path nor the other vehicles. Each vehicle has a delivery queue of
``queue_size`` frames: when the consumer falls behind, the oldest undelivered frame is
dropped (newest wins, counted as ``frames_dropped_slow``). Images are decoded in the loop's
default thread pool.

Every datagram is accounted for exactly once: per vehicle in ``datagrams_received``,
``hellos``, ``auth_failures``, ``stale_session``, ``replayed`` or ``malformed``, or globally
(``stats()["global"]``) in ``malformed`` (unparsable header), ``unsupported_version``,
``unknown_key``, ``unauthenticated``, ``wrong_direction`` or ``too_many_vehicles``.

Link sessions (docs/protocol.md §2, ``onboard.link.session``): an authenticated HELLO is
answered with a HELLO_ACK carrying this boot's nonce for that aircraft session (stateless
cookie, nothing stored); a datagram is accepted only when it names the vehicle's current
session, or a newer one this boot issued (which then becomes current: new replay window,
pending frames finished). Anything else is ``stale_session`` and is answered, at most
:data:`HELLO_ACK_RATE` times a second per vehicle, with a HELLO_ACK that tells a live aircraft
to open a new session (that is how the link comes back after this station restarts). The
command route moves only with an accepted datagram whose sequence number is the highest of
the session. Nothing a datagram contains can raise out of
the receive path (``internal_errors`` would count a bug, with a log line).
"""

from __future__ import annotations

import asyncio
import contextlib
import inspect
import itertools
import logging
import math
import secrets
import socket
import time
from collections import deque
from collections.abc import Awaitable, Callable
from dataclasses import dataclass, field
from typing import Any

from pydantic import ValidationError

from gcs.ingest.reassembly import FinishedFrame, FrameTracker
from gcs.ingest.rejected import RejectedSources
from gcs.ingest.stats import VehicleStats
from gcs.ingest.types import ReceivedFrame
from onboard.camera import CalibrationError, CameraModel
from onboard.link.adapt import LinkReport, encode_report
from onboard.link.auth import KeyEntry, Keyring, ReplayWindow
from onboard.link.bundle import parse_frag
from onboard.link.codecs import CodecError, DepthCodec, ImageTooLargeError, decode_depth, decode_rgb
from onboard.link.messages import (
    Command,
    CommandAck,
    CommandResult,
    decode_ack,
    decode_json_body,
    decode_meta,
    encode_command,
    validate_command,
)
from onboard.link.protocol import (
    AIR_TYPES,
    MsgType,
    PacketWriter,
    ProtocolError,
    VersionError,
    parse_header,
    verify,
)
from onboard.link.session import GroundCookies, decode_hello, encode_hello_ack
from onboard.mission import Mission
from onboard.perception.types import PipelineDetection

__all__ = ["FrameCallback", "Receiver", "ReceiverConfig", "start_receiver"]

log = logging.getLogger(__name__)

FrameCallback = Callable[[ReceivedFrame], Awaitable[None] | None]

GLOBAL_COUNTERS = ("datagrams_total", "malformed", "unsupported_version", "unknown_key", "unauthenticated",
                   "wrong_direction", "too_many_vehicles", "socket_errors", "internal_errors", "task_errors",
                   "consumer_errors")
TOO_LARGE = "too large: "  # prefix of ReceivedFrame.errors entries of images refused by the pixel cap
#: HELLO_ACKs per vehicle and second (token bucket rate, burst): answers to HELLOs, and unsolicited
#: hints to stale datagrams -- separate, so the hints a restarted station sends while the aircraft
#: is still on its old session never starve the answer to the aircraft's new HELLO
HELLO_ACK_RATE = {"answer": (20.0, 10.0), "hint": (5.0, 5.0)}


@dataclass
class ReceiverConfig:
    """Limits and timings of the receiver (all per vehicle unless said otherwise)."""

    max_vehicles: int = 64  # insecure mode only; with keys, the keyring bounds it
    max_pending_frames: int = 8
    max_pending_bytes: int = 48 << 20
    frame_timeout_s: float = 0.5
    frame_max_age_s: float = 5.0
    meta_grace_s: float = 0.03
    queue_size: int = 2
    decode: bool = True
    rcvbuf: int = 4 << 20
    tick_s: float = 0.02
    command_retry_s: float = 0.25
    command_timeout_s: float = 5.0
    report_s: float = 0.2  # REPORT (loss, bursts, delivered rate, queueing delay) to each aircraft; 0 = never


@dataclass
class _Vehicle:
    vehicle_id: str
    stats: VehicleStats
    tracker: FrameTracker
    window: ReplayWindow = field(default_factory=ReplayWindow)
    session: int | None = None  # the aircraft's nonce of the current link session
    peer: int = 0  # our nonce for it (the cookie)
    issued: int = 0  # the cookie's issue counter: a session issued earlier can never take over
    offer: tuple[int, int] = (0, 0)  # (aircraft nonce, cookie) of the last HELLO answered (one slot)
    buckets: dict[str, list[float]] = field(default_factory=lambda: {"answer": [10.0, 0.0], "hint": [5.0, 0.0]})
    addr: Any = None
    key: KeyEntry | None = None
    camera: CameraModel | None = None
    camera_raw: bytes = b""
    mission: Mission | None = None
    mission_raw: bytes = b""
    queue: deque[FinishedFrame] = field(default_factory=deque)
    event: asyncio.Event = field(default_factory=asyncio.Event)
    task: asyncio.Task[None] | None = None
    latest: ReceivedFrame | None = None
    pending_cmds: dict[int, asyncio.Future[CommandAck]] = field(default_factory=dict)
    writer: PacketWriter | None = None  # commands of the current session
    busy: bool = False


class _Protocol(asyncio.DatagramProtocol):
    def __init__(self, rx: Receiver):
        self.rx = rx

    def connection_made(self, transport: asyncio.BaseTransport) -> None:
        self.rx._transport = transport  # type: ignore[assignment]

    def datagram_received(self, data: bytes, addr: Any) -> None:
        try:
            self.rx._on_datagram(data, addr)
        except Exception:  # a bug, never the datagram's fault: count, log, keep receiving
            self.rx.global_counts["internal_errors"] += 1
            log.exception("ingest: internal error on a datagram from %s", addr)

    def error_received(self, exc: Exception) -> None:
        self.rx.global_counts["socket_errors"] += 1


class Receiver:
    """See the module docstring. Create with :func:`start_receiver`."""

    def __init__(self, keyring: Keyring | None, on_frame: FrameCallback | None = None, *, insecure: bool = False,
                 config: ReceiverConfig | None = None):
        if keyring is None and not insecure:
            raise ValueError("a keyring is required unless insecure=True")
        if insecure:
            log.warning("ingest accepts UNAUTHENTICATED datagrams (--insecure): lab use only")
        # the caller's object, even when empty: a live keyring filled later must be the one checked
        self.keyring = keyring if keyring is not None else Keyring()
        self.insecure = insecure
        self.on_frame = on_frame
        self.config = config or ReceiverConfig()
        self.global_counts: dict[str, int] = dict.fromkeys(GLOBAL_COUNTERS, 0)
        self.rejected = RejectedSources()  # refused datagrams per source (gcs/ingest/rejected.py)
        self._vehicles: dict[str, _Vehicle] = {}
        self._transport: asyncio.DatagramTransport | None = None
        self._loop: asyncio.AbstractEventLoop | None = None
        self._ticker: asyncio.Task[None] | None = None
        self._closed = False
        self.cookies = GroundCookies()
        self._cmd_ids = itertools.count(secrets.randbelow(1 << 30) + 1)
        self._started = time.monotonic()

    # ------------------------------------------------------------------ lifecycle
    async def start(self, host: str, port: int) -> Receiver:
        self._loop = asyncio.get_running_loop()
        infos = socket.getaddrinfo(host, port, type=socket.SOCK_DGRAM)
        fam, _, _, _, addr = infos[0]
        sock = socket.socket(fam, socket.SOCK_DGRAM)  # no SO_REUSEADDR: a second ingest must fail loudly
        with contextlib.suppress(OSError):
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, self.config.rcvbuf)
        sock.bind(addr)
        sock.setblocking(False)
        await self._loop.create_datagram_endpoint(lambda: _Protocol(self), sock=sock)
        self._ticker = asyncio.create_task(self._tick(), name="ingest-expire")
        return self

    @property
    def address(self) -> tuple[str, int]:
        """The bound ``(host, port)`` (useful with port 0)."""
        assert self._transport is not None
        return self._transport.get_extra_info("sockname")[:2]

    async def close(self) -> None:
        """Stop receiving, cancel the delivery tasks and pending commands, close the socket."""
        if self._closed:
            return
        self._closed = True
        if self._transport is not None:
            self._transport.close()
        tasks = [t for t in [self._ticker, *(v.task for v in self._vehicles.values())] if t is not None]
        for t in tasks:
            t.cancel()
        for t in tasks:
            with contextlib.suppress(asyncio.CancelledError, Exception):
                await t
        for v in self._vehicles.values():
            for fut in v.pending_cmds.values():
                if not fut.done():
                    fut.cancel()

    async def drain(self, timeout: float = 10.0) -> bool:
        """Finish pending frames now and wait until every delivery queue is empty; False on timeout."""
        now = time.monotonic() + 3600.0
        for v in self._vehicles.values():
            for ff in v.tracker.expire(now):
                self._enqueue(v, ff)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if all(not v.queue and not v.busy for v in self._vehicles.values()):
                return True
            await asyncio.sleep(0.01)
        return False

    async def __aenter__(self) -> Receiver:
        return self

    async def __aexit__(self, *exc: object) -> None:
        await self.close()

    # ------------------------------------------------------------------ queries
    def vehicles(self) -> list[str]:
        return sorted(self._vehicles)

    def latest(self, vehicle_id: str) -> ReceivedFrame | None:
        """The last frame delivered for ``vehicle_id`` (None if none yet)."""
        v = self._vehicles.get(vehicle_id)
        return v.latest if v else None

    def camera(self, vehicle_id: str) -> CameraModel | None:
        v = self._vehicles.get(vehicle_id)
        return v.camera if v else None

    def stats(self) -> dict[str, Any]:
        """``{"vehicles": {id: {...}}, "global": {...}}`` (see gcs.ingest.stats.COUNTERS)."""
        now = time.monotonic()
        out: dict[str, Any] = {"vehicles": {}, "global": dict(self.global_counts)}
        for vid, v in sorted(self._vehicles.items()):
            d = v.stats.to_dict(now)
            d["pending_frames"] = v.tracker.pending_frames
            d["pending_bytes"] = v.tracker.pending_bytes
            d["calibrated"] = v.camera is not None
            out["vehicles"][vid] = d
        out["global"]["uptime_s"] = round(now - self._started, 3)
        out["rejected_sources"] = self.rejected.snapshot()
        return out

    def unaccounted(self) -> int:
        """Datagrams not in exactly one outcome counter (0 unless there is a bug)."""
        g = self.global_counts
        total = sum(g[k] for k in ("malformed", "unsupported_version", "unknown_key", "unauthenticated",
                                   "wrong_direction", "too_many_vehicles", "internal_errors"))
        for v in self._vehicles.values():
            total += sum(v.stats.c[k] for k in ("datagrams_received", "hellos", "auth_failures", "stale_session",
                                                "replayed", "malformed"))
        return g["datagrams_total"] - total

    # ------------------------------------------------------------------ receive path
    def _vehicle(self, vehicle_id: str) -> _Vehicle | None:
        v = self._vehicles.get(vehicle_id)
        if v is not None:
            return v
        if self.insecure and vehicle_id not in self.keyring.vehicles and len(self._vehicles) >= self.config.max_vehicles:
            self.global_counts["too_many_vehicles"] += 1
            return None
        cfg = self.config
        st = VehicleStats(vehicle_id)
        v = _Vehicle(vehicle_id, st, FrameTracker(st, cfg.max_pending_frames, cfg.max_pending_bytes,
                                                  cfg.frame_timeout_s, cfg.frame_max_age_s, cfg.meta_grace_s))
        self._vehicles[vehicle_id] = v
        if self._loop is not None:
            v.task = self._loop.create_task(self._deliver_loop(v), name=f"ingest-deliver-{vehicle_id}")
        return v

    def _on_datagram(self, data: bytes, addr: Any) -> None:
        g = self.global_counts
        g["datagrams_total"] += 1
        try:
            h = parse_header(data)
        except VersionError:
            g["unsupported_version"] += 1
            return
        except ProtocolError:
            g["malformed"] += 1
            return
        if h.from_ground or h.type not in AIR_TYPES:
            g["wrong_direction"] += 1
            return
        v = self._authenticate(data, h, addr)
        if v is None:
            return
        st = v.stats
        if h.type is MsgType.HELLO:
            self._answer_hello(v, h, addr)
            return
        if not self._in_session(v, h, addr):
            return
        if not v.window.accept(h.seq):
            st.c["replayed"] += 1
            return
        now = time.monotonic()
        try:
            self._dispatch(v, h.type, h.body, now)
        except (ProtocolError, CalibrationError, ValidationError, ValueError, KeyError, TypeError) as exc:
            st.c["malformed"] += 1
            log.debug("ingest: malformed %s from %s: %s", h.type.name, v.vehicle_id, exc)
            return
        if h.seq == v.window.highest:  # the newest datagram of the session: the route may move
            v.addr = addr
            st.address = f"{addr[0]}:{addr[1]}"
        st.on_datagram(h.seq, len(data), now)

    def _authenticate(self, data: bytes, h: Any, addr: Any = None) -> _Vehicle | None:
        """The vehicle of an authentic datagram (or, insecure, of a well-formed one); counts refusals
        (also per source address: ``self.rejected``)."""
        g = self.global_counts
        if h.authenticated:
            entry = self.keyring.get(h.key_id)
            if entry is None:
                g["unknown_key"] += 1
                self.rejected.note(addr, "unknown_key", h.vehicle_id)
                return None
            v = self._vehicle(entry.vehicle_id)
            if v is None:
                return None
            if entry.vehicle_id != h.vehicle_id or not verify(data, h, entry.key):
                v.stats.c["auth_failures"] += 1
                self.rejected.note(addr, "wrong_key", h.vehicle_id)
                return None
            v.key = entry
            return v
        if not self.insecure:
            known = self._vehicles.get(h.vehicle_id)
            if known is not None:
                known.stats.c["auth_failures"] += 1
            else:
                g["unauthenticated"] += 1
            self.rejected.note(addr, "unauthenticated", h.vehicle_id)
            return None
        return self._vehicle(h.vehicle_id)

    def _in_session(self, v: _Vehicle, h: Any, addr: Any) -> bool:
        """Is the datagram of the vehicle's current link session (or a newer one, now current)?"""
        if h.session == v.session and h.peer == v.peer and v.session is not None:
            return True
        issued = self.cookies.check(v.vehicle_id, h.session, h.peer)
        if issued is None or issued <= v.issued:
            v.stats.c["stale_session"] += 1
            if issued is None:  # an earlier boot of ours (or a replay of one): tell a live aircraft
                self._send_hello_ack(v, h.session, self.cookies.issue(v.vehicle_id, h.session), 0.0, addr, "hint")
            return False
        if v.session is not None:
            log.info("ingest: %s opened a new link session", v.vehicle_id)
        v.session, v.peer, v.issued = h.session, h.peer, issued
        v.window = ReplayWindow()
        v.writer = None
        v.addr = None
        v.stats.new_session()
        for ff in v.tracker.reset():
            self._enqueue(v, ff)
        return True

    def _answer_hello(self, v: _Vehicle, h: Any, addr: Any) -> None:
        try:
            t_sent = decode_hello(h.body)
        except ProtocolError:
            v.stats.c["malformed"] += 1
            return
        v.stats.c["hellos"] += 1
        if h.session == v.session and v.session is not None:
            cookie = v.peer
        elif h.session == v.offer[0]:  # a retry of the opening HELLO: the same answer
            cookie = v.offer[1]
        else:
            cookie = self.cookies.issue(v.vehicle_id, h.session)
            v.offer = (h.session, cookie)
        self._send_hello_ack(v, h.session, cookie, t_sent, addr, "answer")

    def _send_hello_ack(self, v: _Vehicle, air_session: int, cookie: int, echo: float, addr: Any,
                        kind: str) -> None:
        """HELLO_ACK to ``addr`` (never larger than a HELLO), rate-limited per vehicle and ``kind``."""
        now = time.monotonic()
        rate, burst = HELLO_ACK_RATE[kind]
        bucket = v.buckets[kind]
        bucket[0] = min(burst, bucket[0] + (now - bucket[1]) * rate)
        bucket[1] = now
        if bucket[0] < 1.0 or self._transport is None:
            v.stats.c["hello_acks_limited"] += 1
            return
        bucket[0] -= 1.0
        key = v.key
        w = PacketWriter(v.vehicle_id, key.key_id if key else 0, key.key if key else None, from_ground=True,
                         session=cookie, peer=air_session)
        self._transport.sendto(w.pack(MsgType.HELLO_ACK, encode_hello_ack(echo, time.time())), addr)
        v.stats.c["hello_acks_sent"] += 1

    def _dispatch(self, v: _Vehicle, mtype: MsgType, body: memoryview, now: float) -> None:
        if mtype is MsgType.FRAG:
            fh, payload = parse_frag(body)
            for ff in v.tracker.on_fragment(fh, payload, now):
                self._enqueue(v, ff)
        elif mtype is MsgType.META:
            wall = time.time()
            for m in decode_meta(body):
                before = v.stats.c["metadata_received"]
                for ff in v.tracker.on_meta(m, now):
                    self._enqueue(v, ff)
                if v.stats.c["metadata_received"] > before:
                    v.stats.meta_latency.append((wall - m.t_sensor) * 1000.0)
                    v.stats.on_transit(wall - m.t_sent, now)
        elif mtype is MsgType.CALIB:
            raw = bytes(body)
            if raw != v.camera_raw:
                if len(raw) < 2:
                    raise ProtocolError("CALIB body too short")
                obj = decode_json_body(raw[0], raw[1:])
                if not isinstance(obj, dict):
                    raise ProtocolError("CALIB body is not an object")
                v.camera = CameraModel.from_dict(obj, source=f"calibration from {v.vehicle_id}")
                v.camera_raw = raw
            v.stats.c["calibration_received"] += 1
        elif mtype is MsgType.MISSION:
            raw = bytes(body)
            if raw != v.mission_raw:
                if len(raw) < 2:
                    raise ProtocolError("MISSION body too short")
                v.mission = Mission.model_validate(decode_json_body(raw[0], raw[1:]))
                v.mission_raw = raw
            v.stats.c["mission_received"] += 1
        elif mtype is MsgType.ACK:
            ack = decode_ack(body)
            v.stats.c["acks_received"] += 1
            fut = v.pending_cmds.get(ack.command_id)
            if fut is not None and not fut.done():
                fut.set_result(ack)
        else:  # pragma: no cover - AIR_TYPES filtered above
            raise ProtocolError(f"unexpected {mtype.name}")

    def _enqueue(self, v: _Vehicle, ff: FinishedFrame) -> None:
        if len(v.queue) >= self.config.queue_size:
            v.queue.popleft()
            v.stats.c["frames_dropped_slow"] += 1
        v.queue.append(ff)
        v.event.set()

    async def _tick(self) -> None:
        next_report = time.monotonic()
        while True:
            await asyncio.sleep(self.config.tick_s)
            now = time.monotonic()
            if self.config.report_s > 0 and now >= next_report:
                next_report = now + self.config.report_s
                self._send_reports(now)
            elif self.config.report_s > 0:
                self._send_reports(now, urgent_only=True)
            for v in list(self._vehicles.values()):
                try:
                    for ff in v.tracker.expire(now):
                        self._enqueue(v, ff)
                except Exception:
                    self.global_counts["task_errors"] += 1
                    log.exception("ingest: expiry failed for %s", v.vehicle_id)

    def _send_reports(self, now: float, urgent_only: bool = False) -> None:
        """A REPORT to every vehicle with a current session and route (docs/protocol.md §7.1).

        ``urgent_only``: only to vehicles whose window already shows a link in trouble (>= 64
        datagrams, > 40 % lost, 50 ms since the last report) -- the aircraft learns of an overflowing
        bottleneck after ~50 ms instead of up to ``report_s``.
        """
        for v in self._vehicles.values():
            if v.session is None or v.addr is None or self._transport is None:
                continue
            if urgent_only and not v.stats.report_urgent(now):
                continue
            w = v.stats.report_window(now)
            rep = LinkReport(w["window_ms"], w["received"], w["lost"], w["bursts"], w["kbps_2s"], w["queue_delay_ms"],
                             w["complete"], w["incomplete"], w["rescued"])
            try:
                self._transport.sendto(self._writer(v).pack(MsgType.REPORT, encode_report(rep)), v.addr)
                v.stats.c["reports_sent"] += 1
            except (OSError, ValueError) as exc:
                self.global_counts["socket_errors"] += 1
                log.debug("ingest: REPORT to %s failed: %s", v.vehicle_id, exc)

    # ------------------------------------------------------------------ delivery
    async def _deliver_loop(self, v: _Vehicle) -> None:
        loop = asyncio.get_running_loop()
        while True:
            await v.event.wait()
            v.event.clear()
            while v.queue:
                v.busy = True
                ff = v.queue.popleft()
                camera, mission = v.camera, v.mission
                try:
                    if self.config.decode and (ff.depth_blob or ff.rgb_blob):
                        rf = await loop.run_in_executor(None, _decode, v.vehicle_id, ff, camera, mission, True)
                    else:
                        rf = _decode(v.vehicle_id, ff, camera, mission, self.config.decode)
                except Exception:
                    self.global_counts["task_errors"] += 1
                    log.exception("ingest: decode failed for %s frame %d", v.vehicle_id, ff.frame)
                    continue
                st = v.stats
                if rf.errors:
                    st.c["decode_errors"] += 1
                    st.c["images_too_large"] += sum(e.startswith(TOO_LARGE) for e in rf.errors)
                if rf.complete and math.isfinite(rf.t_sensor):
                    st.latency.append(rf.latency_ms)
                st.on_delivered(time.monotonic())
                v.latest = rf
                if self.on_frame is not None:
                    try:
                        r = self.on_frame(rf)
                        if inspect.isawaitable(r):
                            await r
                    except asyncio.CancelledError:
                        raise
                    except Exception:
                        self.global_counts["consumer_errors"] += 1
                        log.exception("ingest: on_frame raised for %s frame %d", v.vehicle_id, rf.frame)
            v.busy = False

    # ------------------------------------------------------------------ commands
    def _writer(self, v: _Vehicle) -> PacketWriter:
        """The command writer of the vehicle's current link session (session=our nonce, peer=theirs)."""
        key_id = v.key.key_id if v.key is not None else 0
        w = v.writer
        if w is None or w.key_id != key_id:
            w = PacketWriter(v.vehicle_id, key_id, v.key.key if v.key else None, from_ground=True,
                             session=v.peer, peer=v.session or 0)
            v.writer = w
        return w

    def new_command_id(self) -> int:
        """A fresh command id (for callers that must know it before the ack)."""
        return next(self._cmd_ids) & 0xFFFFFFFF

    async def send_command(self, vehicle_id: str, kind: str, params: dict[str, Any] | None = None, *,
                           timeout: float | None = None, retry_interval: float | None = None,
                           command_id: int | None = None) -> CommandAck:
        """Send a command, resend every ``retry_interval`` s until acked or ``timeout`` s passed.

        Returns the aircraft's :class:`CommandAck` (with ``attempts`` and ``rtt_ms``), or one
        with result ``NO_ROUTE`` (nothing received from that vehicle yet, so no address) or
        ``TIMEOUT``. Raises ValueError for malformed parameters (checked before sending).
        ``command_id``: use this id (from :meth:`new_command_id`) instead of a fresh one.
        """
        params = dict(params or {})
        err = validate_command(str(kind), params)
        if err:
            raise ValueError(err)
        timeout = self.config.command_timeout_s if timeout is None else timeout
        retry = self.config.command_retry_s if retry_interval is None else retry_interval
        cid = self.new_command_id() if command_id is None else command_id & 0xFFFFFFFF
        v = self._vehicles.get(vehicle_id)
        if v is None or v.addr is None or v.session is None or self._transport is None:
            return CommandAck(cid, CommandResult.NO_ROUTE, f"no datagram received from {vehicle_id} in this session yet")
        fut: asyncio.Future[CommandAck] = asyncio.get_running_loop().create_future()
        v.pending_cmds[cid] = fut
        t0 = time.monotonic()
        deadline = t0 + timeout
        attempts = 0
        try:
            while True:
                if v.addr is None:  # the aircraft is opening a new session: wait for its first datagram
                    await asyncio.sleep(min(retry, max(0.0, deadline - time.monotonic())))
                    if time.monotonic() >= deadline:
                        break
                    continue
                # every attempt is stamped anew: the aircraft refuses commands older than a few seconds
                body = encode_command(Command(cid, str(kind), params, time.time()))
                attempts += 1
                self._transport.sendto(self._writer(v).pack(MsgType.COMMAND, body), v.addr)
                v.stats.c["commands_sent"] += 1
                remaining = deadline - time.monotonic()
                if remaining <= 0:
                    break
                try:
                    ack = await asyncio.wait_for(asyncio.shield(fut), min(retry, remaining))
                except TimeoutError:
                    if time.monotonic() >= deadline:
                        break
                    continue
                ack.attempts = attempts
                ack.rtt_ms = round((time.monotonic() - t0) * 1000.0, 2)
                v.stats.c["commands_acked"] += 1
                return ack
        finally:
            v.pending_cmds.pop(cid, None)
        v.stats.c["commands_timeout"] += 1
        return CommandAck(cid, CommandResult.TIMEOUT, f"no ack after {attempts} attempts in {timeout:g} s",
                          attempts=attempts)


def _decode(vehicle_id: str, ff: FinishedFrame, camera: CameraModel | None, mission: Mission | None,
            images: bool) -> ReceivedFrame:
    """Build the consumer's frame from raw parts (thread pool); errors are collected, not raised."""
    errors: list[str] = []
    metadata: dict[str, Any] = {}
    detection = None
    if ff.meta is not None:
        try:
            metadata = ff.meta.decoded()
            det = metadata.get("detection")
            if det is not None:
                detection = PipelineDetection.from_json(det)
        except (ProtocolError, KeyError, TypeError, ValueError, IndexError) as exc:
            errors.append(f"metadata: {exc}")
    depth = rgb = None
    codec_name = None
    if ff.depth_codec:
        try:
            codec_name = DepthCodec(ff.depth_codec).name
        except ValueError:
            codec_name = str(ff.depth_codec)
    if images and ff.depth_blob is not None:
        try:
            depth = decode_depth(ff.depth_blob, ff.depth_codec)
        except ImageTooLargeError as exc:
            errors.append(f"{TOO_LARGE}depth: {exc}")
        except CodecError as exc:
            errors.append(f"depth: {exc}")
    if images and ff.rgb_blob is not None:
        try:
            rgb = decode_rgb(ff.rgb_blob, ff.rgb_codec)
        except ImageTooLargeError as exc:
            errors.append(f"{TOO_LARGE}rgb: {exc}")
        except CodecError as exc:
            errors.append(f"rgb: {exc}")
    complete = ff.complete and (depth is not None or not ff.depth_codec) and (rgb is not None or not ff.rgb_codec)
    if not images:
        complete = ff.complete
    return ReceivedFrame(
        vehicle_id=vehicle_id,
        frame=ff.frame,
        t_sensor=ff.t_sensor,
        t_sent=ff.meta.t_sent if ff.meta is not None else math.nan,
        t_received=time.time() - (time.monotonic() - ff.t_received),
        metadata=metadata,
        detection=detection,
        depth=depth,
        rgb=rgb,
        camera=camera,
        mission=mission,
        complete=complete,
        images_sent=ff.images_sent,
        has_metadata=ff.meta is not None,
        t_decoded=time.time(),
        fec_recovered=ff.fec_recovered,
        depth_codec=codec_name,
        errors=errors,
        rgb_jpeg=bytes(ff.rgb_blob) if rgb is not None and ff.rgb_blob is not None else None,
    )


async def start_receiver(host: str, port: int, keyring: Keyring | None, on_frame: FrameCallback | None = None, *,
                         insecure: bool = False, config: ReceiverConfig | None = None) -> Receiver:
    """Create a :class:`Receiver`, bind ``host:port`` on the running loop, return it."""
    rx = Receiver(keyring, on_frame, insecure=insecure, config=config)
    return await rx.start(host, port)
