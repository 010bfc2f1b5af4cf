"""Sender-side network impairment for tests, demos and the bench: loss models, a bottleneck, jitter.

Spec string (``--impair``): comma-separated ``name=value`` with names

* ``loss``, ``reorder``, ``dup``, ``corrupt``: probabilities per datagram;
* ``burst``: mean length of a loss burst, datagrams. 1 (default) = independent losses; above 1
  a Gilbert-Elliott channel (two states, every datagram lost in the bad state) with stationary
  loss ``loss`` and geometric bursts of mean ``burst``: ``P(good -> bad) = loss / (burst (1 - loss))``,
  ``P(bad -> good) = 1 / burst``;
* ``rate``: a bottleneck of that many kbit/s (UDP payload) with a drop-tail queue of at most
  ``queue`` ms (default 200): datagrams leave at the bottleneck's pace, a datagram that would
  wait longer is dropped (counted ``queue_dropped``);
* ``jitter``: extra delay per datagram, uniform in ``[0, jitter]`` ms (reorders when it exceeds
  the datagrams' spacing);
* ``seed``: the random generator's seed (deterministic loss patterns).

Example: ``loss=0.1,burst=5,rate=4000,jitter=10,seed=1``. A reordered datagram is held back and
released after the next 1..3 datagrams (or after ``hold_s`` when the stream pauses); a
corrupted one has one random bit flipped. With ``rate`` or ``jitter`` the datagrams are released
by a delivery thread (:meth:`Impairment.start`) at their due time.
"""

from __future__ import annotations

import heapq
import itertools
import random
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field

__all__ = ["Impairment", "parse_impair"]


@dataclass
class Impairment:
    loss: float = 0.0
    reorder: float = 0.0
    dup: float = 0.0
    corrupt: float = 0.0
    burst: float = 1.0
    rate: float = 0.0  # bottleneck, kbit/s; 0 = none
    queue: float = 200.0  # the bottleneck's drop-tail queue, ms of waiting at most
    jitter: float = 0.0  # extra delay, uniform in [0, jitter] ms
    seed: int | None = None
    hold_s: float = 0.05
    counts: dict[str, int] = field(default_factory=lambda: {"in": 0, "lost": 0, "reordered": 0, "duplicated": 0,
                                                            "corrupted": 0, "queue_dropped": 0, "out": 0})

    def __post_init__(self) -> None:
        for name in ("loss", "reorder", "dup", "corrupt"):
            v = getattr(self, name)
            if not 0.0 <= v <= 1.0:
                raise ValueError(f"impairment {name}={v} must be a probability in [0, 1]")
        if self.burst < 1.0:
            raise ValueError("impairment burst must be >= 1 (mean burst length in datagrams)")
        if self.rate < 0 or self.queue < 0 or self.jitter < 0:
            raise ValueError("impairment rate, queue and jitter must be >= 0")
        self._rng = random.Random(self.seed)
        self._held: list[tuple[int, float, bytes]] = []  # (release after n more, time held, datagram)
        self._in_burst = False
        self._departure = 0.0  # when the bottleneck finishes its queue (monotonic s)
        self._timed: list[tuple[float, int, bytes]] = []  # heap of (release time, tie, datagram)
        self._tie = itertools.count()
        self._cv = threading.Condition()
        self._sink: Callable[[bytes], None] | None = None
        self._thread: threading.Thread | None = None

    @property
    def active(self) -> bool:
        return any((self.loss, self.reorder, self.dup, self.corrupt, self.rate, self.jitter))

    @property
    def timed(self) -> bool:
        """True when datagrams are released by the delivery thread (a bottleneck or jitter)."""
        return bool(self.rate or self.jitter)

    def start(self, sink: Callable[[bytes], None]) -> None:
        """Release timed datagrams through ``sink`` from a daemon thread (no-op without rate/jitter)."""
        if not self.timed or self._thread is not None:
            return
        self._sink = sink
        self._thread = threading.Thread(target=self._deliver_loop, name="impair-delivery", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        """Deliver what is queued now, stop the thread."""
        with self._cv:
            sink, self._sink = self._sink, None
            rest = [d for _, _, d in sorted(self._timed)]
            self._timed.clear()
            self._cv.notify_all()
        if self._thread is not None:
            self._thread.join(timeout=2.0)
            self._thread = None
        for d in rest:
            if sink is not None:
                sink(d)

    def _deliver_loop(self) -> None:
        while True:
            with self._cv:
                while self._sink is not None and (not self._timed or self._timed[0][0] > time.monotonic()):
                    wait = self._timed[0][0] - time.monotonic() if self._timed else 0.1
                    self._cv.wait(timeout=max(0.0005, wait))
                sink = self._sink
                if sink is None:
                    return
                _, _, d = heapq.heappop(self._timed)
            sink(d)

    def _bottleneck(self, nbytes: int, now: float) -> float | None:
        """Release time of a datagram through the bottleneck and jitter; None when the queue drops it."""
        t = now
        if self.rate:
            start = max(now, self._departure)
            if start - now > self.queue / 1000.0:
                self.counts["queue_dropped"] += 1
                return None
            self._departure = start + nbytes * 8.0 / (self.rate * 1000.0)
            t = self._departure
        if self.jitter:
            t += self._rng.random() * self.jitter / 1000.0
        return t

    def _lose(self) -> bool:
        if self.burst <= 1.0:
            return self._rng.random() < self.loss
        # two-state chain with the requested stationary loss rate and mean burst length
        p_exit = 1.0 / self.burst
        p_enter = self.loss * p_exit / max(1e-9, 1.0 - self.loss)
        if self._in_burst:
            self._in_burst = self._rng.random() >= p_exit
        else:
            self._in_burst = self._rng.random() < p_enter
        return self._in_burst

    def process(self, datagram: bytes) -> list[bytes]:
        """Datagrams to put on the wire now (possibly none, possibly several)."""
        c = self.counts
        c["in"] += 1
        out: list[bytes] = []
        # release held datagrams whose countdown ran out
        still = []
        for n, t, d in self._held:
            if n <= 1:
                out.append(d)
            else:
                still.append((n - 1, t, d))
        self._held = still
        if self.timed:
            return self._process_timed(datagram, out)
        if self._lose():
            c["lost"] += 1
            c["out"] += len(out)
            return out
        if self.corrupt and self._rng.random() < self.corrupt:
            b = bytearray(datagram)
            bit = self._rng.randrange(len(b) * 8)
            b[bit // 8] ^= 1 << (bit % 8)
            datagram = bytes(b)
            c["corrupted"] += 1
        copies = 2 if self.dup and self._rng.random() < self.dup else 1
        if copies == 2:
            c["duplicated"] += 1
        for _ in range(copies):
            if self.reorder and self._rng.random() < self.reorder:
                self._held.append((self._rng.randint(1, 3), time.monotonic(), datagram))
                c["reordered"] += 1
            else:
                out.append(datagram)
        c["out"] += len(out)
        return out

    def _process_timed(self, datagram: bytes, out: list[bytes]) -> list[bytes]:
        """Bottleneck queue, then the loss model, then the delivery thread's heap (reorder/dup ignored)."""
        c = self.counts
        due = self._bottleneck(len(datagram), time.monotonic())
        if due is None:
            return out
        if self._lose():
            c["lost"] += 1
            return out
        if self.corrupt and self._rng.random() < self.corrupt:
            b = bytearray(datagram)
            bit = self._rng.randrange(len(b) * 8)
            b[bit // 8] ^= 1 << (bit % 8)
            datagram = bytes(b)
            c["corrupted"] += 1
        with self._cv:
            heapq.heappush(self._timed, (due, next(self._tie), datagram))
            self._cv.notify()
        c["out"] += 1
        return out

    def poll(self, force: bool = False) -> list[bytes]:
        """Held datagrams older than ``hold_s`` (all of them with ``force``)."""
        if not self._held:
            return []
        now = time.monotonic()
        out = [d for _, t, d in self._held if force or now - t >= self.hold_s]
        self._held = [] if force else [h for h in self._held if now - h[1] < self.hold_s]
        self.counts["out"] += len(out)
        return out


def parse_impair(spec: str | None) -> Impairment | None:
    """Parse an ``--impair`` spec; None for an empty spec; raises ValueError with the bad item."""
    if not spec:
        return None
    kw: dict[str, float | int] = {}
    for item in spec.split(","):
        item = item.strip()
        if not item:
            continue
        name, sep, value = item.partition("=")
        name = name.strip()
        if not sep or name not in ("loss", "reorder", "dup", "corrupt", "burst", "rate", "queue", "jitter", "seed"):
            raise ValueError(f"bad --impair item {item!r} (use loss=, reorder=, dup=, corrupt=, burst=, rate=, "
                             "queue=, jitter=, seed=)")
        try:
            kw[name] = int(value) if name == "seed" else float(value)
        except ValueError as exc:
            raise ValueError(f"bad --impair value in {item!r}") from exc
    return Impairment(**kw)  # type: ignore[arg-type]
