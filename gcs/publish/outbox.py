"""Stage 2 of MQTT publishing: the bounded, ordered outbox between the event bus and the broker.

Messages wait here while the broker is unreachable and leave in the order they came
(:meth:`Outbox.peek` the head, send it, :meth:`Outbox.pop` it once the broker acknowledged it:
nothing is lost when the connection drops mid-send, and nothing overtakes).

Bounded: beyond ``maxlen`` the *oldest* message is dropped (the newest alerts matter most to
whoever reads them after an outage), counted and logged -- once per outage, then every
1000th, so that a long outage does not fill the log.

Retained per-vehicle state messages *coalesce*: a state message whose topic already has one
waiting replaces that one's payload in place (a consumer wants the vehicle's latest state, not
the 300 it missed), so telemetry never pushes alerts out of a full outbox.
"""

from __future__ import annotations

import collections
import logging
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field

__all__ = ["Message", "Outbox"]

log = logging.getLogger(__name__)


@dataclass
class Message:
    """One MQTT message; ``t_event``: Unix time of the bus event it carries (latency origin)."""

    topic: str
    payload: bytes
    qos: int = 1
    retain: bool = False
    coalesce: bool = False
    t_event: float = field(default_factory=time.time)


class Outbox:
    """Thread-safe FIFO of :class:`Message` s, at most ``maxlen`` (oldest dropped, ``on_drop`` called)."""

    def __init__(self, maxlen: int, on_drop: Callable[[Message], None] | None = None):
        self.maxlen = maxlen
        self.dropped = 0
        self._on_drop = on_drop
        self._items: collections.deque[Message] = collections.deque()
        self._waiting: dict[str, Message] = {}  # coalescing topic -> its queued message
        self._cond = threading.Condition()

    def put(self, msg: Message) -> None:
        with self._cond:
            queued = self._waiting.get(msg.topic) if msg.coalesce else None
            if queued is not None:
                queued.payload, queued.t_event = msg.payload, msg.t_event
                return
            if len(self._items) >= self.maxlen:
                self._drop_oldest()
            self._items.append(msg)
            if msg.coalesce:
                self._waiting[msg.topic] = msg
            self._cond.notify_all()

    def _drop_oldest(self) -> None:
        old = self._items.popleft()
        if old.coalesce and self._waiting.get(old.topic) is old:
            del self._waiting[old.topic]
        self.dropped += 1
        if self.dropped == 1 or self.dropped % 1000 == 0:
            log.warning("MQTT outbox full (%d messages): dropped the oldest (%s), %d dropped so far",
                        self.maxlen, old.topic, self.dropped)
        if self._on_drop is not None:
            self._on_drop(old)

    def peek(self, timeout: float | None = None) -> Message | None:
        """The oldest message, left in place (waits up to ``timeout`` s for one; None if none)."""
        with self._cond:
            if not self._items:
                self._cond.wait(timeout)
            msg = self._items[0] if self._items else None
            if msg is not None and msg.coalesce:
                self._waiting.pop(msg.topic, None)  # being sent: a newer state queues behind it
            return msg

    def is_head(self, msg: Message) -> bool:
        """Is ``msg`` still the oldest message (not dropped since it was peeked)?"""
        with self._cond:
            return bool(self._items) and self._items[0] is msg

    def pop(self, msg: Message) -> None:
        """Remove ``msg`` (sent) if it is still the head (it is not if it was dropped meanwhile)."""
        with self._cond:
            if self._items and self._items[0] is msg:
                self._items.popleft()
            self._cond.notify_all()

    def wait_empty(self, timeout: float) -> bool:
        """Wait until every message is sent; True when the outbox is empty."""
        deadline = time.monotonic() + timeout
        with self._cond:
            while self._items:
                remaining = deadline - time.monotonic()
                if remaining <= 0:
                    return False
                self._cond.wait(remaining)
            return True

    def wake(self) -> None:
        with self._cond:
            self._cond.notify_all()

    def __len__(self) -> int:
        with self._cond:
            return len(self._items)
