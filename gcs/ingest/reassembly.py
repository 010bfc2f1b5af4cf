"""Per-vehicle frame reassembly with bounded memory.

A frame is pending from its first datagram (metadata or fragment) until it is *finished*,
exactly once, when:

1. its metadata says no images follow (``parts == 0``) -- at once;
2. its image bundle is complete (FEC repair included) -- at once if its metadata is there,
   else after ``meta_grace_s`` for a late copy;
3. a newer frame's bundle completes (the aircraft sends bundles in order, so the older
   one's missing fragments are not coming);
4. no datagram of it arrived for ``frame_timeout_s``, or it is older than ``max_age_s``;
5. the vehicle exceeds ``max_pending_frames`` or ``max_pending_bytes`` (oldest first).

Datagrams of a finished frame are dropped (``surplus_fragments`` / ``metadata_duplicates``).
Memory per vehicle is bounded by ``max_pending_bytes`` plus a fixed 1024-entry history.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass

from gcs.ingest.stats import VehicleStats
from onboard.link.bundle import BundleAssembler, FragHeader
from onboard.link.fec import CODE_NAMES
from onboard.link.messages import FrameMeta
from onboard.link.protocol import ProtocolError

__all__ = ["FinishedFrame", "FrameTracker"]


@dataclass
class FinishedFrame:
    """A frame's raw parts, ready for decoding (off the receive path)."""

    frame: int
    meta: FrameMeta | None
    t_sensor: float
    t_received: float
    images_sent: bool
    complete: bool
    depth_codec: int = 0
    depth_blob: bytes | None = None
    rgb_codec: int = 0
    rgb_blob: bytes | None = None
    fec_recovered: int = 0


@dataclass
class _Pending:
    frame: int
    t_first: float
    t_last: float
    meta: FrameMeta | None = None
    bundle: BundleAssembler | None = None
    t_ready: float | None = None


class FrameTracker:
    """Reassembles one vehicle's frames; every method returns the frames it finished."""

    HISTORY = 1024

    def __init__(self, stats: VehicleStats, max_pending_frames: int = 8, max_pending_bytes: int = 48 << 20,
                 frame_timeout_s: float = 0.5, max_age_s: float = 5.0, meta_grace_s: float = 0.03):
        self.stats = stats
        self.max_pending_frames = max_pending_frames
        self.max_pending_bytes = max_pending_bytes
        self.frame_timeout_s = frame_timeout_s
        self.max_age_s = max_age_s
        self.meta_grace_s = meta_grace_s
        self._pending: dict[int, _Pending] = {}
        self._done: OrderedDict[int, None] = OrderedDict()
        self._bytes = 0

    # ------------------------------------------------------------------ state
    @property
    def pending_frames(self) -> int:
        return len(self._pending)

    @property
    def pending_bytes(self) -> int:
        return self._bytes

    def reset(self) -> list[FinishedFrame]:
        """A new sender session: finish what is pending, forget the history."""
        out = [self._finish(p, p.t_last) for p in sorted(self._pending.values(), key=lambda p: p.frame)]
        self._done.clear()
        return out

    def _get(self, frame: int, now: float) -> _Pending:
        p = self._pending.get(frame)
        if p is None:
            p = self._pending[frame] = _Pending(frame, now, now)
            self.stats.c["frames_started"] += 1
        return p

    def _finish(self, p: _Pending, now: float) -> FinishedFrame:
        self._pending.pop(p.frame, None)
        self._done[p.frame] = None
        while len(self._done) > self.HISTORY:
            self._done.popitem(last=False)
        c = self.stats.c
        b = p.bundle
        images_sent = (p.meta.parts != 0) if p.meta is not None else b is not None
        ff = FinishedFrame(p.frame, p.meta, p.meta.t_sensor if p.meta else (b.t_sensor if b else float("nan")),
                           p.t_last, images_sent, False)
        if b is not None:
            self._bytes -= b.nbytes
            ff.fec_recovered = b.recovered
            ff.depth_codec, ff.rgb_codec = b.depth_codec, b.rgb_codec
            ff.depth_blob, ff.rgb_blob = b.parts()
            ff.complete = b.complete
        if not images_sent:
            c["frames_metadata_only"] += 1
        elif ff.complete:
            c["frames_complete"] += 1
            self.stats.w["complete"] += 1
            if ff.fec_recovered:
                c["frames_rescued"] += 1
                self.stats.w["rescued"] += 1
            self.stats.on_complete(now)
        else:
            c["frames_incomplete"] += 1
            self.stats.w["incomplete"] += 1
        return ff

    # ------------------------------------------------------------------ input
    def on_meta(self, m: FrameMeta, now: float) -> list[FinishedFrame]:
        if m.frame in self._done:
            self.stats.c["metadata_duplicates"] += 1
            return []
        p = self._get(m.frame, now)
        p.t_last = now
        if p.meta is not None:
            self.stats.c["metadata_duplicates"] += 1
            return []
        p.meta = m
        self.stats.c["metadata_received"] += 1
        if m.parts == 0 or p.t_ready is not None:
            return [self._finish(p, now)]
        return self._enforce_caps(now)

    def on_fragment(self, h: FragHeader, payload: memoryview, now: float) -> list[FinishedFrame]:
        """Raises :class:`ProtocolError` for a fragment inconsistent with its bundle."""
        if h.frame in self._done:
            self.stats.c["surplus_fragments"] += 1
            return []
        p = self._pending.get(h.frame)
        if p is not None and p.bundle is not None:
            b = p.bundle
        else:
            b = BundleAssembler(h)
            if b.nbytes > self.max_pending_bytes:
                raise ProtocolError(f"bundle of {b.nbytes} bytes exceeds the per-vehicle memory cap")
            p = self._get(h.frame, now)
            p.bundle = b
            self._bytes += b.nbytes
            self.stats.fec_code = CODE_NAMES.get(h.fec, str(h.fec))
            self.stats.repair_overhead = h.repair / max(1, b.n)
        if p.t_ready is not None:
            self.stats.c["surplus_fragments"] += 1
            return []
        b.add(h, payload)
        p.t_last = now
        out: list[FinishedFrame] = []
        if not b.complete:
            self.stats.c["fec_recovered"] += b.try_repair()
        if b.complete:
            p.t_ready = now
            # older frames whose images never completed: their missing fragments are not coming
            for q in sorted(self._pending.values(), key=lambda q: q.frame):
                if q.frame < p.frame and q.t_ready is None and (q.bundle is not None or
                                                                 (q.meta is not None and q.meta.parts)):
                    out.append(self._finish(q, now))
            if p.meta is not None:
                out.append(self._finish(p, now))
        out += self._enforce_caps(now)
        return out

    def _enforce_caps(self, now: float) -> list[FinishedFrame]:
        out = []
        while self._pending and (len(self._pending) > self.max_pending_frames or self._bytes > self.max_pending_bytes):
            oldest = min(self._pending.values(), key=lambda q: q.frame)
            self.stats.c["frames_evicted"] += 1
            out.append(self._finish(oldest, now))
        return out

    def expire(self, now: float) -> list[FinishedFrame]:
        """Finish frames whose wait is over (call periodically)."""
        out = []
        for p in sorted(self._pending.values(), key=lambda q: q.frame):
            if p.t_ready is not None:
                if p.meta is not None or now - p.t_ready >= self.meta_grace_s:
                    out.append(self._finish(p, now))
            elif now - p.t_last >= self.frame_timeout_s or now - p.t_first >= self.max_age_s:
                out.append(self._finish(p, now))
        return out
