"""Adaptive protection and rate of the sender from the ground station's REPORTs (docs/protocol.md §7.1).

The ground station measures, per report window (0.2 s), the datagrams it received and lost
(sequence gaps), the number of loss runs (so the mean burst length), the delivered payload
rate and the queueing delay (one-way transit of first metadata copies minus its minimum over
10 s: the clock offset cancels). From that the aircraft sets:

* **Repair overhead** (:class:`ProtectionController`): the smallest ``rho`` for which a bundle of
  ``n`` data fragments sent as ``N = n (1 + rho)`` datagrams still delivers ``n + 2`` of them
  (RaptorQ decodes ``n + 2`` with failure ~1e-6) at ``z`` standard deviations below the mean
  loss count: ``N (1 - p) - z sqrt(N p (1 - p) (2 L - 1)) >= n + 2``. ``2 L - 1`` is the variance
  inflation of a Gilbert-Elliott channel with mean burst ``L`` (geometric bursts: the loss
  count's variance grows by ``(1 + q) / (1 - q)`` with ``q = 1 - 1/L`` the burst's stay
  probability, i.e. ``2 L - 1``). ``z = 2.33`` targets 1 % failed frames. ``p`` and ``L`` follow
  the reports with a fast attack (a rise is taken at once) and a slow decay (EWMA 0.2), so a
  burst of bad reports protects the next frames before they fail. Bounded to
  ``[rho_min, rho_max]`` (5 %, 30 %: beyond that the bits buy more as a lower image rate).
* **Send rate** (:class:`RateController`), delay-based in the spirit of GCC (over-use is a
  growing queue, not a loss: radio loss is the FEC's job) with BBR's bottleneck estimate
  (the maximum delivered rate of the last 10 reports, 2 s): queueing delay above ``high_ms`` (50 ms)
  in two consecutive reports (one late report is a scheduling stall of either end, not a
  queue), while the aircraft sends at >= 70 % of its pacing rate (an app-limited sender far below
  its rate did not build that queue: a ground station busy decoding delays its receive loop and
  shows the same "delay" -- measured on the CLI recorder test) -> rate = ``0.75 x`` the bottleneck estimate, which
  drains the standing queue (BBR's drain phase) before probing resumes;
  below ``low_ms`` (20 ms) -> probe up by 2 % + 16 kbit/s per report (~8 %/s, GCC's pace), up to the operator's
  ``max_kbps``; in between hold. A queue that is already full shows no *growing* delay (its
  minimum is inflated too), so a delivery check comes first: when the bottleneck estimate
  is below 60 % of what the aircraft itself sent over the same 2 s (radio loss alone, up to
  ~30 %, and the two windows' misalignment of one report for bursty frames cost less; more is a
  bottleneck dropping) *and* the report's loss exceeds 40 % over at least 50 datagrams (datagrams
  not yet counted by a busy ground station are late, not lost; a Gilbert-Elliott burst of mean 5
  in a 10 %-loss channel rarely takes 40 % of 50: no false alarm), the rate drops to 90 % of the bottleneck estimate
  at once -- one report after the link narrows. Over-use is ``high_ms`` = 50 ms.
  **Start-up**: the rate starts at ``start_kbps`` (default: the operator's cap, as link v2 did --
  the first frames of a short recording must not wait for the link to be measured) and, when
  that is lower, doubles every report (BBR's start-up) until the first over-use or delivery
  shortfall or the cap. From the cap, a narrower link is found by the delivery check in one
  report (0.2 s + a round trip; what was sent meanwhile overflows the bottleneck's queue). Never below ``min_kbps`` (metadata must fit).
  The JPEG quality controller (onboard.link.pacing) then sizes images to the new rate, and
  when the quality sits at its floor the image rate drops (``LinkSender._adapt``).
"""

from __future__ import annotations

import math
import struct
from collections import deque
from dataclasses import dataclass

from onboard.link.protocol import ProtocolError

__all__ = ["REPORT", "LinkReport", "ProtectionController", "RateController", "decode_report", "encode_report"]

REPORT = struct.Struct(">IIIIffIII")  # 36 bytes, see LinkReport


@dataclass(frozen=True)
class LinkReport:
    """One ground-station report (REPORT body, big-endian, in this field order)."""

    window_ms: int  # u32: span of the window the report covers
    received: int  # u32: datagrams received in the window
    lost: int  # u32: datagrams lost in the window (sequence gaps, late arrivals subtracted)
    bursts: int  # u32: loss runs in the window
    delivered_kbps: float  # f32: UDP payload received over the last 2 s (or since the session began), kbit/s
    queue_delay_ms: float  # f32: transit of first metadata copies minus its 10 s minimum, ms
    frames_complete: int  # u32: frames finished complete in the window
    frames_incomplete: int  # u32: frames finished with images missing
    frames_rescued: int  # u32: complete frames that needed FEC repair

    @property
    def loss(self) -> float:
        seen = self.received + self.lost
        return self.lost / seen if seen else 0.0

    @property
    def mean_burst(self) -> float:
        return max(1.0, self.lost / self.bursts) if self.bursts else 1.0


def encode_report(r: LinkReport) -> bytes:
    return REPORT.pack(r.window_ms, r.received, r.lost, r.bursts, r.delivered_kbps, r.queue_delay_ms,
                       r.frames_complete, r.frames_incomplete, r.frames_rescued)


def decode_report(body: memoryview | bytes) -> LinkReport:
    """Raises :class:`ProtocolError` for a body of the wrong size or non-finite figures."""
    if len(body) != REPORT.size:
        raise ProtocolError("REPORT of wrong size")
    r = LinkReport(*REPORT.unpack_from(body))
    if not (math.isfinite(r.delivered_kbps) and math.isfinite(r.queue_delay_ms)) or r.delivered_kbps < 0:
        raise ProtocolError("REPORT with non-finite or negative figures")
    return r


class ProtectionController:
    """Repair overhead (repair / data fragments) from the reported loss and burst length."""

    def __init__(self, start: float = 0.2, rho_min: float = 0.05, rho_max: float = 0.30, z: float = 2.33):
        self.rho_min, self.rho_max, self.z = rho_min, rho_max, z
        self.start = start
        self.loss: float | None = None  # smoothed loss probability
        self.burst = 1.0  # smoothed mean burst length, datagrams

    def update(self, report: LinkReport) -> None:
        if report.received + report.lost < 20:
            return  # too few datagrams to say anything
        p, L = report.loss, max(1.0, report.mean_burst)
        self.loss = p if self.loss is None or p > self.loss else 0.8 * self.loss + 0.2 * p
        self.burst = L if self.burst < L else 0.8 * self.burst + 0.2 * L

    def overhead(self, n: int) -> float:
        """The repair overhead for a bundle of ``n`` data fragments."""
        if self.loss is None:
            return self.start
        p = min(0.9, self.loss)
        var = p * (1.0 - p) * (2.0 * self.burst - 1.0)
        rho = self.rho_min
        while rho < self.rho_max:
            N = n * (1.0 + rho)
            if N * (1.0 - p) - self.z * math.sqrt(N * var) >= n + 2:
                return rho
            rho += 0.01
        return self.rho_max


class RateController:
    """Pacing rate, kbit/s, from delivered rate and queueing delay (see module doc)."""

    def __init__(self, max_kbps: float, min_kbps: float = 256.0, high_ms: float = 50.0, low_ms: float = 20.0,
                 start_kbps: float | None = None):
        self.max_kbps = max_kbps
        self.min_kbps = min_kbps
        self.high_ms, self.low_ms = high_ms, low_ms
        self.rate_kbps = max_kbps if start_kbps is None else min(max_kbps, start_kbps)
        self.startup = True
        self._delivered: deque[float] = deque(maxlen=10)  # 2 s of reports at 0.2 s
        self._overuse = 0  # consecutive reports over high_ms

    def set_max(self, max_kbps: float) -> None:
        self.max_kbps = max_kbps
        self.rate_kbps = min(self.rate_kbps, max_kbps)

    def update(self, report: LinkReport, sent_kbps: float | None = None) -> float:
        """New pacing rate from a report and the aircraft's own send rate (kbit/s, last 2 s)."""
        self._delivered.append(report.delivered_kbps)
        if report.received + report.lost < 5:
            return self.rate_kbps
        btl = max(self._delivered)
        delay = report.queue_delay_ms
        self._overuse = self._overuse + 1 if delay > self.high_ms else 0
        short = (sent_kbps is not None and btl < 0.6 * sent_kbps
                 and report.loss > 0.4 and report.received + report.lost >= 50)
        app_limited = sent_kbps is not None and sent_kbps < 0.7 * self.rate_kbps
        overuse = self._overuse >= 2 and not app_limited
        if short:
            self.rate_kbps = min(self.rate_kbps, 0.9 * btl)  # the link carries less than we send
        if overuse:
            self.rate_kbps = min(self.rate_kbps, 0.75 * btl)  # drain the standing queue
        if short or overuse:
            self.startup = False
        elif self.startup and delay < self.high_ms:
            self.rate_kbps *= 2.0
            self.startup = self.rate_kbps < self.max_kbps
        elif delay < self.low_ms:  # probe up, and never below what the link demonstrably delivered
            self.rate_kbps = max(self.rate_kbps * 1.02 + 16.0, 0.9 * btl)
        self.rate_kbps = float(min(self.max_kbps, max(self.min_kbps, self.rate_kbps)))
        return self.rate_kbps
