"""Sender-side network impairment for tests and demos: loss, reordering, duplication, corruption.

Spec string (``--impair``): comma-separated ``name=value`` with names ``loss``, ``reorder``,
``dup``, ``corrupt`` (probabilities per datagram), ``burst`` (mean length of a loss burst in
datagrams, Gilbert-Elliott style; default 1 = independent losses) and ``seed``. Example:
``loss=0.05,reorder=0.02,dup=0.01,corrupt=0.001``.
A reordered datagram is held back and released after the next 1..3 datagrams (or after
``hold_s`` when the stream pauses); a corrupted one has one random bit flipped.
"""

from __future__ import annotations

import random
import time
from dataclasses import dataclass, field

__all__ = ["Impairment", "parse_impair"]


@dataclass
class Impairment:
    loss: float = 0.0
    reorder: float = 0.0
    dup: float = 0.0
    corrupt: float = 0.0
    burst: float = 1.0
    seed: int | None = None
    hold_s: float = 0.05
    counts: dict[str, int] = field(default_factory=lambda: {"in": 0, "lost": 0, "reordered": 0, "duplicated": 0,
                                                            "corrupted": 0, "out": 0})

    def __post_init__(self) -> None:
        for name in ("loss", "reorder", "dup", "corrupt"):
            v = getattr(self, name)
            if not 0.0 <= v <= 1.0:
                raise ValueError(f"impairment {name}={v} must be a probability in [0, 1]")
        if self.burst < 1.0:
            raise ValueError("impairment burst must be >= 1 (mean burst length in datagrams)")
        self._rng = random.Random(self.seed)
        self._held: list[tuple[int, float, bytes]] = []  # (release after n more, time held, datagram)
        self._in_burst = False

    @property
    def active(self) -> bool:
        return any((self.loss, self.reorder, self.dup, self.corrupt))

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
        if not sep or name not in ("loss", "reorder", "dup", "corrupt", "burst", "seed"):
            raise ValueError(f"bad --impair item {item!r} (use loss=, reorder=, dup=, corrupt=, burst=, seed=)")
        try:
            kw[name] = int(value) if name == "seed" else float(value)
        except ValueError as exc:
            raise ValueError(f"bad --impair value in {item!r}") from exc
    return Impairment(**kw)  # type: ignore[arg-type]
