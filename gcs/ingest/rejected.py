"""Who sends datagrams the ground station refuses, and why (issue 20 item 4).

A vehicle flown with a valid key file holding the wrong key (or a key the station does not
know) used to fail silently: the receiver counted the datagrams globally and nothing said
where they came from. :class:`RejectedSources` counts refused datagrams per source address
and reason, logs a warning for a source at most once every :data:`LOG_EVERY_S` seconds (an
attacker flooding forged datagrams cannot flood the log), and is exported in
``Receiver.stats()["rejected_sources"]``: the station turns it into ``/metrics``
(``gcs_link_rejected_datagrams``) and the dashboard's link warning.

Reasons: ``unknown_key`` (the key id is not in the keyring), ``wrong_key`` (a known key id
whose signature does not verify, or that belongs to another vehicle id), ``unauthenticated``
(no signature while the station requires one).

The table is bounded (:data:`MAX_SOURCES` addresses; the least recently seen is dropped), so
datagrams from spoofed source addresses cannot grow the ground station's memory.
"""

from __future__ import annotations

import logging
import time
from collections import OrderedDict
from dataclasses import dataclass, field
from typing import Any

__all__ = ["LOG_EVERY_S", "MAX_SOURCES", "REASON_TEXT", "RejectedSources"]

log = logging.getLogger("gcs.ingest")

#: seconds between two log lines about the same source (rate limit)
LOG_EVERY_S = 10.0
#: source addresses remembered at most (least recently seen dropped first)
MAX_SOURCES = 256
#: what each reason means, in the words the log line and the dashboard use
REASON_TEXT = {
    "unknown_key": "an unknown key",
    "wrong_key": "the wrong key",
    "unauthenticated": "no authentication",
}


@dataclass
class _Source:
    counts: dict[str, int] = field(default_factory=dict)
    vehicle_id: str = ""
    first_wall: float = 0.0
    last_wall: float = 0.0
    last_log: float = -float("inf")
    logged_total: int = 0


class RejectedSources:
    """Refused datagrams per ``"host:port"`` source and reason. Called from one event loop."""

    def __init__(self, max_sources: int = MAX_SOURCES, log_every_s: float = LOG_EVERY_S) -> None:
        self.max_sources = max_sources
        self.log_every_s = log_every_s
        self._sources: OrderedDict[str, _Source] = OrderedDict()

    def note(self, addr: Any, reason: str, vehicle_id: str = "", now: float | None = None) -> None:
        """Count one refused datagram from ``addr`` (``(host, port)``) for ``reason``."""
        key = _address(addr)
        now = time.time() if now is None else now
        src = self._sources.get(key)
        if src is None:
            src = _Source(first_wall=now)
            self._sources[key] = src
            while len(self._sources) > self.max_sources:
                self._sources.popitem(last=False)
        else:
            self._sources.move_to_end(key)
        src.counts[reason] = src.counts.get(reason, 0) + 1
        src.last_wall = now
        if vehicle_id:
            src.vehicle_id = vehicle_id[:64]
        if now - src.last_log >= self.log_every_s:
            total = sum(src.counts.values())
            log.warning("ingest: %d datagram(s) from %s with %s%s (%d refused from there so far)",
                        total - src.logged_total, key, REASON_TEXT.get(reason, reason),
                        f" claiming vehicle {src.vehicle_id!r}" if src.vehicle_id else "", total)
            src.last_log, src.logged_total = now, total

    def snapshot(self) -> list[dict[str, Any]]:
        """``[{"source", "reason", "count", "vehicle_id", "first_seen", "last_seen"}]``, newest first."""
        out = []
        for key, src in reversed(self._sources.items()):
            for reason, n in sorted(src.counts.items()):
                out.append({"source": key, "reason": reason, "count": n, "vehicle_id": src.vehicle_id or None,
                            "first_seen": src.first_wall, "last_seen": src.last_wall})
        return out


def _address(addr: Any) -> str:
    """``"host:port"`` (``"[v6]:port"``) of a datagram's source address."""
    if isinstance(addr, tuple | list) and len(addr) >= 2:
        host = str(addr[0])
        return f"[{host}]:{addr[1]}" if ":" in host else f"{host}:{addr[1]}"
    return str(addr)
