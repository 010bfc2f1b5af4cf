"""The aircraft side of the link: streams frames, metadata, calibration and mission to the
ground station under a bandwidth cap, and answers ground commands.

Usage from the agent's perception loop (never blocks: :meth:`LinkSender.submit` only stores
references and returns)::

    with LinkSender(LinkConfig(gcs=("10.0.0.2", 14600)), key=load_key_file("uav1.key"),
                    camera=source.camera, mission=mission, on_command=navigator_commands) as link:
        for frame in source:
            det = detector.detect(frame)
            link.submit(frame, detection=det, telemetry=mav.snapshot(), navigator=nav.state())

Threads: one sender thread encodes (JPEG, depth codec) and paces datagrams with a token
bucket; one receiver thread reads ground commands from the same socket. Frames whose images
cannot be sent in time are replaced by newer ones (newest wins) but their metadata is always
sent, first and with redundancy: ``metadata_copies`` copies spaced ``copy_spacing_s`` apart,
and the previous frame's record piggy-backed on the next frame's first copy.

Commands: ``set_stream`` is applied by the link itself (fps, jpeg_quality, max_kbps, rgb,
depth). Every other command goes to ``on_command(cmd) -> (CommandResult, message)``, called
on the link's receive thread (keep it short: hand over to the navigator and return). With no
``on_command`` they are answered ``unsupported`` ("no navigator connected"). A command id is
applied once; retries of it get the cached ack again.

Freshness (docs/protocol.md §2, ``onboard.link.session``): the sender opens a link session
with a HELLO and sends nothing else until the ground station answers (metadata waits in its
queue, images newest-wins meanwhile); a command is accepted only when it names this session,
passes the replay window and is at most ``command_max_age_s`` old on the ground's clock
(offset measured in the handshake). Stale commands are dropped unanswered and counted
(``commands_stale``); the ground station retries with a fresh issue time.
"""

from __future__ import annotations

import contextlib
import dataclasses
import heapq
import itertools
import logging
import socket
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from onboard.camera import CameraModel
from onboard.link.adapt import ProtectionController, RateController, decode_report
from onboard.link.auth import KeyEntry
from onboard.link.bundle import frag_payload_size, fragment_bundle
from onboard.link.codecs import CodecError, DepthCodec, RgbCodec, best_depth_codec, encode_depth, encode_rgb
from onboard.link.impair import Impairment
from onboard.link.messages import (
    PART_DEPTH,
    PART_RGB,
    Command,
    CommandAck,
    CommandResult,
    CommandType,
    decode_command,
    encode_ack,
    encode_json_body,
    encode_meta,
    encode_meta_record,
    validate_command,
)
from onboard.link.pacing import FrameRateLimiter, QualityController, TokenBucket
from onboard.link.protocol import GROUND_TYPES, MsgType, PacketWriter, ProtocolError, parse_header, verify
from onboard.link.session import COMMAND_MAX_AGE_S, AirSession
from onboard.mission import Mission
from onboard.perception.types import PipelineDetection
from onboard.sources.base import Frame

__all__ = ["CommandHandler", "LinkConfig", "LinkSender", "StreamSettings"]


def _fmt_age(age: float | None) -> str:
    return "unknown (no clock sample)" if age is None else f"{age:.2f}"

log = logging.getLogger(__name__)

CommandHandler = Callable[[Command], Any]


@dataclass(frozen=True)
class StreamSettings:
    """What the operator may change in flight (``set_stream``)."""

    fps: float = 30.0  # image frames per second at most (metadata goes for every frame)
    jpeg_quality: int | None = None  # None = adaptive to the cap
    max_kbps: float = 20000.0  # total link budget, kilobits per second of UDP payload
    rgb: bool = True
    depth: bool = True


@dataclass
class LinkConfig:
    """Sender configuration (see docs/protocol.md for the defaults' reasons)."""

    gcs: tuple[str, int]
    settings: StreamSettings = field(default_factory=StreamSettings)
    depth_codec: DepthCodec | None = None  # None = best available (codecs.DEPTH_PREFERENCE)
    fec: bool | int = True  # True = the default code (RaptorQ, else XOR2D), False = none, or an onboard.link.fec id
    fec_overhead: float = 0.2  # repair / data fragments before the first REPORT (fixed when not adaptive)
    fec_max_overhead: float = 0.3  # the adaptive overhead's ceiling
    adaptive: bool = True  # follow the ground's REPORTs: repair overhead and send rate (onboard.link.adapt)
    metadata_copies: int = 3
    copy_spacing_s: float = 0.006
    calib_period_s: float = 2.0
    jpeg_start_quality: int = 80
    jpeg_min_quality: int = 50  # below this the ground-side classifiers suffer; drop frames instead
    jpeg_max_quality: int = 90
    max_bundle_s: float = 1.5  # never start a bundle that would occupy the link longer than this
    latency_budget_s: float = 0.2  # adaptive: a bundle longer than this on the link goes without depth ...
    depth_every_images: int = 25  # ... unless the last 25 image frames had none: <= 4 % of image frames are
    #                               over the budget, so the latency p95 is the colour frames' (the ground keeps depth)
    impair: Impairment | None = None
    bind: tuple[str, int] = ("0.0.0.0", 0)
    sndbuf: int = 4 * 1024 * 1024
    metadata_queue: int = 256
    command_max_age_s: float = COMMAND_MAX_AGE_S  # older commands (ground clock) are refused


@dataclass
class _Job:
    frame_id: int
    t_sensor: float
    info: dict[str, Any]
    depth: np.ndarray | None
    rgb: np.ndarray | None
    images: bool


class _RateWindow:
    """Bytes per second over the last ``window`` seconds (1/4 s buckets)."""

    def __init__(self, window: float = 2.0):
        self.window = window
        self._buckets: deque[list[float]] = deque()

    def add(self, n: int, now: float) -> None:
        key = now - (now % 0.25)
        if self._buckets and self._buckets[-1][0] == key:
            self._buckets[-1][1] += n
        else:
            self._buckets.append([key, float(n)])
        while self._buckets and self._buckets[0][0] < now - self.window:
            self._buckets.popleft()

    def rate(self, now: float) -> float:
        """Bytes/s over the window, or over the time since the first sample when that is shorter."""
        while self._buckets and self._buckets[0][0] < now - self.window:
            self._buckets.popleft()
        if not self._buckets:
            return 0.0
        span = min(self.window, max(0.25, now - self._buckets[0][0]))
        return sum(b[1] for b in self._buckets) / span


def _resolve(host: str, port: int) -> tuple[int, tuple[Any, ...]]:
    infos = socket.getaddrinfo(host, port, type=socket.SOCK_DGRAM)
    if not infos:
        raise OSError(f"cannot resolve {host}:{port}")
    fam, _, _, _, addr = infos[0]
    return fam, addr


def _open_socket(config: LinkConfig) -> tuple[socket.socket, tuple[Any, ...]]:
    """The sender's UDP socket (bound, 0.2 s receive timeout) and the ground station's address."""
    fam, addr = _resolve(*config.gcs)
    sock = socket.socket(fam, socket.SOCK_DGRAM)
    with contextlib.suppress(OSError):
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_SNDBUF, config.sndbuf)
    sock.bind(config.bind if fam == socket.AF_INET else ("::", config.bind[1]))
    sock.settimeout(0.2)
    return sock, addr


_COUNTERS = ("frames_submitted", "metadata_records", "metadata_datagrams", "metadata_dropped", "images_sent",
             "images_skipped_rate", "images_replaced", "images_over_budget", "encode_errors", "datagrams_sent",
             "bytes_sent", "data_datagrams", "repair_datagrams", "send_errors", "calibration_sent", "mission_sent", "commands_received",
             "commands_duplicate", "commands_stale", "acks_sent", "rx_auth_failures", "rx_malformed", "rx_replayed",
             "rx_stale_session", "hellos_sent", "handshakes", "reports_received", "depth_skipped_latency")


class LinkSender:
    """Streams to one ground station; see the module docstring."""

    def __init__(
        self,
        config: LinkConfig,
        key: KeyEntry | None,
        vehicle_id: str | None = None,
        camera: CameraModel | None = None,
        mission: Mission | None = None,
        on_command: CommandHandler | None = None,
        seq_start: int | None = None,
    ):
        if key is None and vehicle_id is None:
            raise ValueError("an insecure link needs a vehicle_id")
        if key is not None and vehicle_id is not None and vehicle_id != key.vehicle_id:
            raise ValueError(f"vehicle id {vehicle_id!r} does not match the key file's {key.vehicle_id!r}")
        self.config = config
        self.key = key
        self.vehicle_id = key.vehicle_id if key is not None else str(vehicle_id)
        self._link = AirSession(self.vehicle_id, key, seq_start=seq_start)
        if key is None:
            log.warning("link to the ground station is INSECURE (no authentication): lab use only")
        self.on_command = on_command
        self._camera = camera
        self._mission = mission
        self._settings = config.settings
        self.depth_codec = DepthCodec(config.depth_codec) if config.depth_codec is not None else best_depth_codec()
        self._max_body = self._link.max_body()
        self.frag_size = frag_payload_size(self._max_body)
        self.sock, self._gcs_addr = _open_socket(config)
        self._impair = config.impair
        self._init_state()

    def _init_state(self) -> None:
        """Queues, pacing and adaptation state, counters (no I/O)."""
        config, s = self.config, self._settings
        self._emit_lock = threading.Lock()
        self._lock = threading.Condition()
        self._slot: _Job | None = None
        self._meta_q: deque[_Job] = deque()
        self._copies: list[tuple[float, int, bytes]] = []  # heap of (due, tie, datagram)
        self._tie = itertools.count()
        self._busy = False
        self._running = False
        self._threads: list[threading.Thread] = []
        self._last_frame = -1
        self._prev_record: bytes | None = None
        self._next_calib = 0.0
        self._calib_burst = 3
        self._limiter = FrameRateLimiter(s.fps)
        self._bucket = TokenBucket(s.max_kbps * 125.0)
        self._quality = QualityController(config.jpeg_start_quality, config.jpeg_min_quality, config.jpeg_max_quality)
        self._protect = ProtectionController(config.fec_overhead, rho_max=max(config.fec_overhead,
                                                                              config.fec_max_overhead))
        self._rate = RateController(s.max_kbps)
        self._fps_scale = 1.0  # image-rate reduction when the JPEG quality is at its floor
        self._images_since_depth = 1 << 30  # image frames sent since the last one with depth
        self._meta_rate = _RateWindow()
        self._tx_rate = _RateWindow()
        self._acks: dict[int, CommandAck] = {}
        self._counts = dict.fromkeys(_COUNTERS, 0)
        self._last_bundle: dict[str, Any] = {}
        self._last_report: dict[str, Any] = {}
        self._unbilled = 0

    # ------------------------------------------------------------------ lifecycle
    def start(self) -> LinkSender:
        if self._running:
            return self
        self._running = True
        if self._impair is not None:
            self._impair.start(self._sendto)
        for target, name in ((self._send_loop, "link-send"), (self._recv_loop, "link-recv")):
            t = threading.Thread(target=target, name=name, daemon=True)
            t.start()
            self._threads.append(t)
        return self

    def close(self, flush_timeout: float = 0.0) -> None:
        """Stop the threads (after sending what is queued, up to ``flush_timeout`` s) and close."""
        if flush_timeout > 0:
            self.flush(flush_timeout)
        with self._lock:
            self._running = False
            self._lock.notify_all()
        for t in self._threads:
            t.join(timeout=2.0)
        self._threads.clear()
        if self._impair is not None:
            for d in self._impair.poll(force=True):
                self._sendto(d)
            self._impair.stop()
        self.sock.close()

    def __enter__(self) -> LinkSender:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.close(flush_timeout=2.0)

    # ------------------------------------------------------------------ public API
    @property
    def writer(self) -> PacketWriter | None:
        """The packet writer of the current link session (None before the first handshake)."""
        return self._link.writer

    @property
    def established(self) -> bool:
        """True once the ground station answered a HELLO (data flows only then)."""
        return self._link.established

    def wait_established(self, timeout: float = 5.0) -> bool:
        """Block until the first handshake completed; False on timeout."""
        deadline = time.monotonic() + timeout
        with self._lock:
            while not self._link.established:
                left = deadline - time.monotonic()
                if left <= 0 or not self._running:
                    return self._link.established
                self._lock.wait(min(left, 0.05))
        return True

    @property
    def settings(self) -> StreamSettings:
        return self._settings

    def update_settings(self, **changes: Any) -> StreamSettings:
        """Apply stream settings (the ``set_stream`` command calls this)."""
        with self._lock:
            s = dataclasses.replace(self._settings, **changes)
            self._settings = s
            self._limiter.set_fps(s.fps * self._fps_scale)
            self._rate.set_max(s.max_kbps)
            self._bucket.set_rate(self._pacing_kbps() * 125.0)
        log.info("stream settings now %s", s)
        return s

    def submit(
        self,
        frame: Frame,
        detection: PipelineDetection | None = None,
        telemetry: dict[str, Any] | None = None,
        navigator: dict[str, Any] | None = None,
        t_sensor: float | None = None,
        extra: dict[str, Any] | None = None,
    ) -> int:
        """Queue one frame and its metadata; returns the link frame number. Never blocks.

        ``t_sensor`` is the capture time on the wall clock (Unix seconds; default: now, which
        is right for live sources and replays). The arrays are referenced, not copied: do not
        modify them afterwards. ``telemetry`` (MAVLink: pose, attitude, mode, armed, battery,
        link) and ``navigator`` are JSON-able dicts filled by the agent.
        """
        now = time.time()
        info: dict[str, Any] = {
            "index": int(frame.index),
            "stamp": float(frame.timestamp),
            "telemetry": telemetry or {},
            "detection": detection.to_json() if detection is not None else None,
            "navigator": navigator or {},
        }
        if frame.pose is not None:
            info["pose"] = [round(v, 6) for v in frame.pose.to_list()]
        if extra:
            info.update(extra)
        with self._lock:
            s = self._settings
            fid = max(int(frame.index), self._last_frame + 1) & 0xFFFFFFFF
            self._last_frame = fid
            want = (s.rgb and frame.rgb is not None) or s.depth
            images = want and self._limiter.take()
            job = _Job(fid, t_sensor if t_sensor is not None else now, info,
                       frame.depth if s.depth else None, frame.rgb if s.rgb else None, images)
            self._counts["frames_submitted"] += 1
            if want and not images:
                self._counts["images_skipped_rate"] += 1
            if images:
                if self._slot is not None:
                    old = self._slot
                    old.images = False
                    self._queue_meta(old)
                    self._counts["images_replaced"] += 1
                self._slot = job
            else:
                self._queue_meta(job)
            self._lock.notify()
        return fid

    def _queue_meta(self, job: _Job) -> None:
        if len(self._meta_q) >= self.config.metadata_queue:
            self._meta_q.popleft()
            self._counts["metadata_dropped"] += 1
        self._meta_q.append(job)

    def flush(self, timeout: float = 5.0) -> bool:
        """Wait until everything submitted so far has been sent; False on timeout."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            with self._lock:
                idle = not self._meta_q and self._slot is None and not self._copies and not self._busy
            if idle or not self._running:
                return idle
            time.sleep(0.005)
        return False

    def stats(self) -> dict[str, Any]:
        now = time.monotonic()
        with self._lock:
            d: dict[str, Any] = dict(self._counts)
            d["kbps"] = round(self._tx_rate.rate(now) * 8 / 1000, 1)
            d["metadata_kbps"] = round(self._meta_rate.rate(now) * 8 / 1000, 1)
            d["jpeg_quality"] = self._settings.jpeg_quality or self._quality.quality
            d["depth_codec"] = self.depth_codec.name
            d["settings"] = dataclasses.asdict(self._settings)
            d["last_bundle"] = dict(self._last_bundle)
            d["adaptation"] = {"fec_overhead": round(self._protect.overhead(max(1, self._last_bundle.get("data", 150))), 3),
                               "loss_estimate": self._protect.loss, "burst_estimate": round(self._protect.burst, 2),
                               "rate_kbps": round(self._bucket.rate * 8 / 1000, 1),
                               "image_fps": round(self._limiter.fps, 2), "last_report": dict(self._last_report)}
        if self._impair is not None:
            d["impairment"] = dict(self._impair.counts)
        return d

    # ------------------------------------------------------------------ sending
    def _sendto(self, d: bytes) -> None:
        try:
            self.sock.sendto(d, self._gcs_addr)
        except OSError as exc:  # ENOBUFS, unreachable, ...: count, never raise
            self._counts["send_errors"] += 1
            log.debug("sendto failed: %s", exc)

    def _emit(self, datagram: bytes) -> None:
        """Put one datagram on the wire (through the impairment, if any). Thread-safe."""
        with self._emit_lock:
            if self._impair is not None:
                for d in self._impair.process(datagram):
                    self._sendto(d)
            else:
                try:
                    self.sock.sendto(datagram, self._gcs_addr)
                except OSError as exc:  # ENOBUFS, unreachable, ...: count, never raise
                    self._counts["send_errors"] += 1
                    log.debug("sendto failed: %s", exc)
            c = self._counts
            c["datagrams_sent"] += 1
            c["bytes_sent"] += len(datagram)

    def _send_paced(self, datagram: bytes) -> None:
        """Emit, then sleep off any debt of the token bucket (sender thread only).

        The bucket is charged every ~8 kB rather than per datagram: one clock read and at most
        one sleep per burst keeps the per-datagram cost at a sendto and a few additions.
        """
        self._emit(datagram)
        self._unbilled += len(datagram)
        if self._unbilled >= 8192:
            self._bill()

    def _bill(self) -> None:
        n, self._unbilled = self._unbilled, 0
        if not n:
            return
        now = time.monotonic()
        self._tx_rate.add(n, now)
        delay = self._bucket.consume(n)
        if delay > 0:
            time.sleep(delay)

    def _send_loop(self) -> None:
        while True:
            with self._lock:
                if not self._running:
                    return
            try:
                self._service()
                if not self._link.established:
                    with self._lock:
                        if self._running:
                            self._lock.wait(timeout=max(0.001, self._link.next_hello_in(time.monotonic())))
                    continue
                job = None
                with self._lock:
                    if self._slot is not None and self._bucket.debt_seconds() <= 0:
                        job, self._slot = self._slot, None
                        self._busy = True
                if job is not None:
                    self._send_bundle(job)
                    with self._lock:
                        self._busy = False
                    continue
                with self._lock:
                    if self._running and not self._meta_q and self._slot is None:
                        self._lock.wait(timeout=self._idle_timeout())
                    elif self._bucket.debt_seconds() > 0:
                        self._lock.wait(timeout=min(0.01, self._bucket.debt_seconds()))
            except Exception:  # the perception loop must never lose its link to a bug here
                log.exception("link sender loop error (continuing)")
                with self._lock:
                    self._busy = False
                time.sleep(0.01)

    def _idle_timeout(self) -> float:
        now = time.monotonic()
        t = min(max(0.0, self._next_calib - now), self._link.next_hello_in(now))
        if self._copies:
            t = min(t, max(0.0, self._copies[0][0] - now))
        return min(0.1, t) if t > 0 else 0.001

    def _service(self) -> None:
        """Send what has priority over images: handshake, calibration/mission, new metadata, due copies."""
        now = time.monotonic()
        hello = self._link.due_hello(now)
        if hello is not None:
            self._send_paced(hello)
            self._counts["hellos_sent"] += 1
        if not self._link.established:
            self._bill()
            return
        if now >= self._next_calib:
            self._send_calibration()
            self._calib_burst = max(0, self._calib_burst - 1)
            self._next_calib = now + (0.05 if self._calib_burst else self.config.calib_period_s)
        while True:
            with self._lock:
                job = self._meta_q.popleft() if self._meta_q else None
            if job is None:
                break
            self._send_meta(job, 0)
        while self._copies and self._copies[0][0] <= time.monotonic():
            _, _, d = heapq.heappop(self._copies)
            self._send_paced(d)
            self._meta_rate.add(len(d), time.monotonic())
            self._counts["metadata_datagrams"] += 1
        if self._impair is not None:
            with self._emit_lock:
                held = self._impair.poll()
            for d in held:
                self._sendto(d)
        self._bill()

    def _pack(self, mtype: MsgType, body: bytes) -> bytes:
        """A datagram of the current link session (the send loop sends data only once established)."""
        w = self._link.writer
        if w is None:
            raise RuntimeError("no link session yet")
        return w.pack(mtype, body)

    def _send_calibration(self) -> None:
        with self._lock:
            camera, mission = self._camera, self._mission
        for obj, mtype, counter in ((camera, MsgType.CALIB, "calibration_sent"),
                                    (mission, MsgType.MISSION, "mission_sent")):
            if obj is None:
                continue
            data = obj.to_dict() if isinstance(obj, CameraModel) else obj.model_dump(mode="json")
            enc, body = encode_json_body(data)
            try:
                self._send_paced(self._pack(mtype, bytes([enc]) + body))
                self._counts[counter] += 1
            except ValueError as exc:
                log.error("cannot send %s: %s", mtype.name, exc)

    def _record(self, job: _Job, parts: int, t_sent: float) -> bytes:
        info = dict(job.info)
        info["link"] = {"q": self._settings.jpeg_quality or self._quality.quality,
                        "kbps": round(self._tx_rate.rate(time.monotonic()) * 8 / 1000, 1)}
        limit = self._max_body - 1
        rec = encode_meta_record(job.frame_id, job.t_sensor, t_sent, parts, info)
        if len(rec) <= limit:
            return rec
        # too large for one datagram: shed the least important parts, say so
        info["truncated"] = True
        for key in ("navigator", "telemetry"):
            info[key] = {}
            rec = encode_meta_record(job.frame_id, job.t_sensor, t_sent, parts, info)
            if len(rec) <= limit:
                log.warning("frame %d metadata too large: dropped %s", job.frame_id, key)
                return rec
        det = info.get("detection")
        if isinstance(det, dict):
            segs = sorted(det.get("segments", []), key=lambda s: -float(s.get("score", 0)))
            while segs:
                segs.pop()
                det["segments"] = segs
                rec = encode_meta_record(job.frame_id, job.t_sensor, t_sent, parts, info)
                if len(rec) <= limit:
                    return rec
        info = {"index": job.info.get("index"), "truncated": True}
        return encode_meta_record(job.frame_id, job.t_sensor, t_sent, parts, info)

    def _send_meta(self, job: _Job, parts: int) -> None:
        """First copy now (with the previous record piggy-backed), the others scheduled."""
        rec = self._record(job, parts, time.time())
        self._counts["metadata_records"] += 1
        recs = [rec]
        if self._prev_record is not None and 1 + len(rec) + len(self._prev_record) <= self._max_body:
            recs.append(self._prev_record)
        self._prev_record = rec
        first = self._pack(MsgType.META, encode_meta(recs))
        self._send_paced(first)
        self._meta_rate.add(len(first), time.monotonic())
        self._counts["metadata_datagrams"] += 1
        now = time.monotonic()
        for k in range(1, self.config.metadata_copies):
            d = self._pack(MsgType.META, encode_meta([rec]))
            heapq.heappush(self._copies, (now + k * self.config.copy_spacing_s, next(self._tie), d))

    def _encode_images(self, job: _Job, q: int) -> tuple[bytes, bytes]:
        """``(depth blob, JPEG)`` of a frame (empty when not wanted or on a codec error, logged)."""
        depth_blob = rgb_blob = b""
        try:
            if job.depth is not None:
                depth_blob = encode_depth(job.depth, self.depth_codec)
            if job.rgb is not None:
                rgb_blob = encode_rgb(job.rgb, q)
        except CodecError as exc:
            self._counts["encode_errors"] += 1
            log.error("frame %d: cannot encode images (%s); sending metadata only", job.frame_id, exc)
            depth_blob = rgb_blob = b""
        return depth_blob, rgb_blob

    def _fit_budget(self, depth_blob: bytes, rgb_blob: bytes, overhead: float) -> tuple[bytes, bytes]:
        """Drop depth (then everything) when the bundle would occupy the link longer than ``max_bundle_s``."""
        total = len(depth_blob) + len(rgb_blob)
        rate, budget_s, grow = self._bucket.rate, self.config.max_bundle_s, 1.05 + overhead
        if (self.config.adaptive and depth_blob and rgb_blob and total * grow / rate > self.config.latency_budget_s
                and self._images_since_depth < self.config.depth_every_images):
            self._counts["depth_skipped_latency"] += 1
            depth_blob, total = b"", len(rgb_blob)
        self._images_since_depth = 0 if depth_blob else self._images_since_depth + 1
        if total and total * grow / rate > budget_s and rgb_blob and len(rgb_blob) * grow / rate <= budget_s:
            self._counts["images_over_budget"] += 1
            return b"", rgb_blob  # depth alone does not fit the cap this frame: colour only
        if total and total * grow / rate > budget_s:
            self._counts["images_over_budget"] += 1
            return b"", b""
        return depth_blob, rgb_blob

    def _send_bundle(self, job: _Job) -> None:
        q = self._settings.jpeg_quality or self._quality.quality
        depth_blob, rgb_blob = self._encode_images(job, q)
        total = len(depth_blob) + len(rgb_blob)
        n_data = -(-total // self.frag_size)
        overhead = self._protect.overhead(n_data) if self.config.adaptive else self.config.fec_overhead
        depth_blob, rgb_blob = self._fit_budget(depth_blob, rgb_blob, overhead)
        parts = (PART_DEPTH if depth_blob else 0) | (PART_RGB if rgb_blob else 0)
        self._send_meta(job, parts)
        if not parts:
            self._adapt(total, q)
            return
        bodies = fragment_bundle(job.frame_id, job.t_sensor, self.depth_codec if depth_blob else 0, depth_blob,
                                 RgbCodec.JPEG if rgb_blob else 0, rgb_blob, self.frag_size, self.config.fec,
                                 overhead)
        n_data = -(-(len(depth_blob) + len(rgb_blob)) // self.frag_size)
        sent = 0
        for i, body in enumerate(bodies):
            if not self._running:
                return
            d = self._pack(MsgType.FRAG, body)
            self._send_paced(d)
            sent += len(d)
            if i % 8 == 7:
                self._service()
        self._bill()
        self._counts["images_sent"] += 1
        self._counts["repair_datagrams"] += len(bodies) - n_data
        self._counts["data_datagrams"] += n_data
        self._last_bundle = {"frame": job.frame_id, "depth_bytes": len(depth_blob), "rgb_bytes": len(rgb_blob),
                             "datagrams": len(bodies), "data": n_data, "repair": len(bodies) - n_data,
                             "bytes": sent, "jpeg_quality": q}
        self._adapt(sent, q)

    def _adapt(self, sent: int, q: int) -> None:
        """JPEG quality so that one image frame fits its share of the rate; fewer frames at the quality floor."""
        s = self._settings
        avail = max(0.0, self._bucket.rate - self._meta_rate.rate(time.monotonic()))
        share = avail / max(0.1, s.fps * self._fps_scale)
        if s.jpeg_quality is None:
            self._quality.update(sent, share)
        if not self.config.adaptive:
            return
        floor = s.jpeg_quality is not None or self._quality.quality <= self._quality.q_min
        if sent > 1.05 * share and floor:
            self._fps_scale = max(0.05, self._fps_scale * max(0.5, share / sent))
        elif sent < 0.8 * share and self._fps_scale < 1.0:
            self._fps_scale = min(1.0, self._fps_scale * 1.1)
        with self._lock:
            self._limiter.set_fps(s.fps * self._fps_scale)

    # ------------------------------------------------------------------ commands
    def _recv_loop(self) -> None:
        while True:
            with self._lock:
                if not self._running:
                    return
            try:
                data, addr = self.sock.recvfrom(2048)
            except (TimeoutError, BlockingIOError):
                continue
            except OSError:  # ICMP port unreachable surfaces here on Linux; closed socket on exit
                if not self._running:
                    return
                time.sleep(0.05)
                continue
            try:
                self._on_datagram(data, addr)
            except Exception:
                log.exception("error handling a ground datagram (dropped)")
                self._counts["rx_malformed"] += 1

    def _on_datagram(self, data: bytes, addr: Any) -> None:
        try:
            h = parse_header(data)
        except ProtocolError:
            self._counts["rx_malformed"] += 1
            return
        if not h.from_ground or h.type not in GROUND_TYPES or h.vehicle_id != self.vehicle_id:
            self._counts["rx_malformed"] += 1
            return
        if self.key is not None:
            if h.key_id != self.key.key_id or not verify(data, h, self.key.key):
                self._counts["rx_auth_failures"] += 1
                return
        elif h.authenticated:
            self._counts["rx_auth_failures"] += 1  # we have no key to check it with
            return
        if h.type is MsgType.HELLO_ACK:
            self._on_hello_ack(h)
            return
        verdict = self._link.accept_ground(h)
        if verdict != "ok":
            self._counts["rx_stale_session" if verdict == "stale" else "rx_replayed"] += 1
            return
        if h.type is MsgType.REPORT:
            self._on_report(h.body)
            return
        try:
            cmd = decode_command(h.body)
        except ProtocolError:
            self._counts["rx_malformed"] += 1
            return
        cached = self._acks.get(cmd.command_id)
        if cached is not None:
            self._counts["commands_duplicate"] += 1
            ack = cached
        elif not self._link.command_fresh(cmd.t_issued, time.monotonic(), self.config.command_max_age_s):
            self._counts["commands_stale"] += 1
            log.warning("refused a stale ground command %s (id %d, age %s s)", cmd.kind, cmd.command_id,
                        _fmt_age(self._link.command_age(cmd.t_issued, time.monotonic())))
            return
        else:
            self._counts["commands_received"] += 1
            ack = self._handle_command(cmd)
            self._acks[cmd.command_id] = ack
            while len(self._acks) > 256:
                self._acks.pop(next(iter(self._acks)))
        self._emit(self._pack(MsgType.ACK, encode_ack(ack)))
        self._counts["acks_sent"] += 1

    def _on_report(self, body: memoryview) -> None:
        """Adapt repair overhead and send rate to the ground's measurements (onboard.link.adapt)."""
        try:
            rep = decode_report(body)
        except ProtocolError:
            self._counts["rx_malformed"] += 1
            return
        self._counts["reports_received"] += 1
        with self._lock:
            self._last_report = {"loss": round(rep.loss, 4), "mean_burst": round(rep.mean_burst, 2),
                                 "delivered_kbps": round(rep.delivered_kbps, 1),
                                 "queue_delay_ms": round(rep.queue_delay_ms, 1)}
            if not self.config.adaptive:
                return
            self._protect.update(rep)
            self._rate.update(rep, self._tx_rate.rate(time.monotonic()) * 8 / 1000)
            self._bucket.set_rate(self._pacing_kbps() * 125.0)

    def _pacing_kbps(self) -> float:
        """The token bucket's rate: the operator's cap, or below it what the link delivers (adaptive)."""
        cap = self._settings.max_kbps
        return min(cap, self._rate.rate_kbps) if self.config.adaptive else cap

    def _on_hello_ack(self, h: Any) -> None:
        try:
            verdict = self._link.on_hello_ack(h, time.monotonic())
        except ProtocolError:
            self._counts["rx_malformed"] += 1
            return
        if verdict == "established":
            self._counts["handshakes"] += 1
            log.info("link session %016x open with the ground station (clock offset %.3f s)", self._link.nonce,
                     self._link.clock_offset or 0.0)
            with self._lock:
                self._calib_burst = 3  # a (re)started ground station needs calibration and mission at once
                self._next_calib = 0.0
                self._lock.notify_all()
        elif verdict == "stale":
            self._counts["rx_stale_session"] += 1
        elif verdict == "rehandshake":
            log.info("the ground station does not know link session %016x: opening a new one", self._link.nonce)

    def _handle_command(self, cmd: Command) -> CommandAck:
        known = cmd.kind in {c.value for c in CommandType}
        if not known:
            return CommandAck(cmd.command_id, CommandResult.UNSUPPORTED, f"unknown command {cmd.kind!r}")
        err = validate_command(cmd.kind, cmd.params)
        if err:
            return CommandAck(cmd.command_id, CommandResult.REJECTED, err)
        if cmd.kind == CommandType.SET_STREAM:
            p = dict(cmd.params)
            if "rgb" in p:
                p["rgb"] = bool(p["rgb"])
            s = self.update_settings(**p)
            return CommandAck(cmd.command_id, CommandResult.ACCEPTED,
                              f"fps={s.fps:g} jpeg_quality={s.jpeg_quality or 'auto'} max_kbps={s.max_kbps:g} "
                              f"rgb={s.rgb} depth={s.depth}")
        if self.on_command is None:
            return CommandAck(cmd.command_id, CommandResult.UNSUPPORTED, "no navigator connected to this link")
        try:
            out = self.on_command(cmd)
        except Exception as exc:
            log.exception("command handler failed on %s", cmd.kind)
            return CommandAck(cmd.command_id, CommandResult.FAILED, f"handler error: {exc}")
        if isinstance(out, CommandAck):
            return out
        if isinstance(out, tuple):
            return CommandAck(cmd.command_id, CommandResult(out[0]), str(out[1]) if len(out) > 1 else "")
        if isinstance(out, CommandResult | int):
            return CommandAck(cmd.command_id, CommandResult(out), "")
        return CommandAck(cmd.command_id, CommandResult.ACCEPTED, "")
