"""Per-vehicle link statistics of the ingest (the ``--stats-json`` object and ``Receiver.stats()``)."""

from __future__ import annotations

import math
from collections import deque
from typing import Any

import numpy as np

__all__ = ["RateWindow", "VehicleStats"]

COUNTERS = (
    "frames_started",  # distinct frames of which any datagram was accepted
    "frames_complete",  # frames whose images were sent and all arrived (FEC included)
    "frames_incomplete",  # images sent, some never arrived (delivered without them)
    "frames_metadata_only",  # the aircraft sent no images for the frame (cap, frame rate)
    "metadata_received",  # frames whose metadata arrived (first copy counted)
    "metadata_duplicates",  # redundant metadata copies (expected: copies + piggy-back)
    "datagrams_received",  # authenticated, fresh, well-formed datagrams
    "bytes_received",
    "fec_recovered",  # fragments rebuilt from parity
    "frames_rescued",  # complete frames that needed FEC repair (lost without it)
    "loss_bursts",  # runs of consecutive lost datagrams (sequence gaps)
    "reports_sent",  # REPORTs (loss, bursts, delivered rate, queueing delay) sent to the aircraft
    "auth_failures",  # bad or missing tag for this vehicle's key
    "malformed",  # authentic but unparsable body
    "replayed",  # sequence number seen before or older than the window (replays, duplicates)
    "stale_session",  # authentic but of another link session (before a restart of either end, or replayed)
    "hellos",  # authentic HELLOs (an aircraft opening or keeping alive a link session)
    "hello_acks_sent",  # answers and stale-session hints
    "hello_acks_limited",  # answers not sent: over the per-vehicle rate (a replayed-HELLO flood)
    "surplus_fragments",  # fragments of a frame already complete or finished (unneeded parity, stragglers)
    "frames_delivered",
    "frames_dropped_slow",  # replaced in the delivery queue because the consumer was slow
    "frames_evicted",  # finished early to respect the memory cap
    "decode_errors",
    "images_too_large",  # depth or JPEG claiming more than onboard.link.codecs.MAX_PIXELS (refused undecoded)
    "calibration_received",
    "mission_received",
    "commands_sent",  # command datagrams, retries included
    "commands_acked",
    "commands_timeout",
    "acks_received",
    "sessions",
)


class RateWindow:
    """Sum of values over the last ``window`` seconds, in 1/4 s buckets."""

    __slots__ = ("window", "_b")

    def __init__(self, window: float = 2.0):
        self.window = window
        self._b: deque[list[float]] = deque()

    def add(self, value: float, now: float) -> None:
        key = now - (now % 0.25)
        b = self._b
        if b and b[-1][0] == key:
            b[-1][1] += value
        else:
            b.append([key, value])
            while b and b[0][0] < now - self.window:
                b.popleft()

    def per_second(self, now: float) -> float:
        b = self._b
        while b and b[0][0] < now - self.window:
            b.popleft()
        if not b:
            return 0.0
        span = min(self.window, max(0.25, now - b[0][0]))
        return sum(x[1] for x in b) / span


class VehicleStats:
    """Counters, sequence-gap loss, rates and latency percentiles of one vehicle."""

    def __init__(self, vehicle_id: str, latency_samples: int = 2000):
        self.vehicle_id = vehicle_id
        self.c: dict[str, int] = dict.fromkeys(COUNTERS, 0)
        self._first_seq: int | None = None
        self._max_seq = 0
        self._in_session = 0
        self._lost_before = 0
        self.latency = deque(maxlen=latency_samples)  # sensor -> decoded, ms (images)
        self.meta_latency = deque(maxlen=latency_samples)  # sensor -> metadata received, ms
        self._bytes = RateWindow()
        self._complete = RateWindow()
        self._delivered = RateWindow()
        self.last_seen: float | None = None
        self.address: str | None = None
        self.fec_code = "none"  # code of the last bundle started
        self.repair_overhead = 0.0  # its repair / data fragments
        self._report_reset(0.0)
        self._highest = 0
        self._transit_min: deque[tuple[float, float]] = deque()  # (second, min transit s) of the last 10 s

    def _report_reset(self, now: float) -> None:
        """Start a new REPORT window (see :meth:`report_window`)."""
        self.w_start = now
        self.w = dict.fromkeys(("received", "lost", "bursts", "bytes", "complete", "incomplete", "rescued"), 0)
        self.w_transit: list[float] = []

    def on_transit(self, transit_s: float, now: float) -> None:
        """One first metadata copy's ``receive wall time - t_sent`` (clock offset included, it cancels)."""
        self.w_transit.append(transit_s)
        sec = now - (now % 1.0)
        tm = self._transit_min
        if tm and tm[-1][0] == sec:
            tm[-1] = (sec, min(tm[-1][1], transit_s))
        else:
            tm.append((sec, transit_s))
        while tm and tm[0][0] < now - 10.0:
            tm.popleft()

    def report_urgent(self, now: float) -> bool:
        """The window shows heavy loss already (>= 64 datagrams, > 40 % lost, >= 50 ms long)."""
        seen = self.w["received"] + self.w["lost"]
        return seen >= 64 and self.w["lost"] > 0.4 * seen and now - self.w_start >= 0.05

    def report_window(self, now: float) -> dict[str, float]:
        """The figures of the REPORT window since the last call, then a new window."""
        w, span = self.w, max(1e-3, now - self.w_start)
        delay = 0.0
        if self.w_transit and self._transit_min:
            delay = max(0.0, float(np.median(self.w_transit)) - min(t for _, t in self._transit_min))
        w["bursts"] = min(w["bursts"], w["lost"])  # gaps filled by late datagrams are no bursts
        out = dict(w, window_ms=int(span * 1000), kbps=w["bytes"] * 8 / 1000 / span, queue_delay_ms=delay * 1000,
                   kbps_2s=self._bytes.per_second(now) * 8 / 1000)
        self._report_reset(now)
        return out

    def new_session(self) -> None:
        if self._first_seq is not None:
            self._lost_before += self._session_lost()
        self._first_seq = None
        self._in_session = 0
        self._highest = 0
        self.c["sessions"] += 1

    def _session_lost(self) -> int:
        if self._first_seq is None:
            return 0
        return max(0, self._max_seq - self._first_seq + 1 - self._in_session)

    def on_datagram(self, seq: int, nbytes: int, now: float) -> None:
        c = self.c
        c["datagrams_received"] += 1
        c["bytes_received"] += nbytes
        self._bytes.add(nbytes, now)
        self.last_seen = now
        self._in_session += 1
        w = self.w
        w["received"] += 1
        w["bytes"] += nbytes
        if seq > self._highest:
            if self._highest and seq > self._highest + 1:
                w["lost"] += seq - self._highest - 1
                w["bursts"] += 1
                c["loss_bursts"] += 1
            self._highest = seq
        elif w["lost"]:
            w["lost"] -= 1  # a late (reordered) datagram: not lost after all
        if self._first_seq is None or seq < self._first_seq:
            if self._first_seq is None:
                self._max_seq = seq
            self._first_seq = seq
        elif seq > self._max_seq:
            self._max_seq = seq

    def on_complete(self, now: float) -> None:
        self._complete.add(1, now)

    def on_delivered(self, now: float) -> None:
        self.c["frames_delivered"] += 1
        self._delivered.add(1, now)

    @property
    def datagrams_lost(self) -> int:
        return self._lost_before + self._session_lost()

    def to_dict(self, now: float) -> dict[str, Any]:
        d: dict[str, Any] = dict(self.c)
        lost = self.datagrams_lost
        d["datagrams_lost"] = lost
        seen = lost + d["datagrams_received"]
        d["loss_pct"] = round(100.0 * lost / seen, 3) if seen else 0.0
        # a gap later filled by a reordered datagram counted as a burst: never more bursts than losses
        bursts = min(d["loss_bursts"], lost)
        d["loss_bursts"] = bursts
        d["mean_burst"] = round(lost / bursts, 2) if bursts else None
        d["fec_code"] = self.fec_code
        d["repair_overhead_pct"] = round(100.0 * self.repair_overhead, 1)
        d["kbps"] = round(self._bytes.per_second(now) * 8 / 1000, 1)
        d["fps"] = round(self._complete.per_second(now), 2)
        d["delivered_fps"] = round(self._delivered.per_second(now), 2)
        for name, q in (("latency_ms", self.latency), ("meta_latency_ms", self.meta_latency)):
            if q:
                p50, p95 = np.percentile(np.fromiter(q, float), [50, 95])
                d[f"{name}_p50"], d[f"{name}_p95"] = round(float(p50), 2), round(float(p95), 2)
            else:
                d[f"{name}_p50"] = d[f"{name}_p95"] = None
        with_images = d["frames_complete"] + d["frames_incomplete"]
        d["complete_pct"] = round(100.0 * d["frames_complete"] / with_images, 2) if with_images else None
        d["last_seen_s_ago"] = None if self.last_seen is None else round(now - self.last_seen, 3)
        d["address"] = self.address
        return {k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in d.items()}
