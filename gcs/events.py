"""In-process event bus: alert lifecycle, frames, telemetry, link statistics.

Publishers are ordinary threads (detection workers, the database writer, the receiver);
subscribers are either threads (:meth:`Subscription.get`) or asyncio code
(:meth:`Subscription.aget`, used by the SSE/WebSocket endpoints). A slow subscriber never
blocks a publisher: each subscription has a bounded queue and, when it overflows, the oldest
events are dropped and counted (``Subscription.dropped``).

Each :class:`Event` has a JSON-serialisable ``data`` (what HTTP clients see) and an optional
in-process ``payload`` (e.g. the received frame with its depth and RGB arrays, for the 3D
view), never serialised. Events get a monotonically increasing ``id`` so that an SSE client
can resume with ``Last-Event-ID`` from the ring buffer of recent events.
"""

from __future__ import annotations

import asyncio
import collections
import contextlib
import itertools
import json
import logging
import threading
import time
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

__all__ = ["Event", "EventBus", "Subscription"]

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Event:
    """One event: ``type`` like ``alert.new``; ``data`` JSON-able; ``payload`` in-process only."""

    id: int
    type: str
    data: dict[str, Any]
    time: float = field(default_factory=time.time)
    payload: Any = None

    def to_json(self) -> str:
        return json.dumps({"id": self.id, "type": self.type, "time": self.time, "data": self.data},
                          separators=(",", ":"), default=_json_default)

    def sse(self) -> str:
        """The event as one Server-Sent Events message."""
        data = json.dumps(self.data, separators=(",", ":"), default=_json_default)
        return f"id: {self.id}\nevent: {self.type}\ndata: {data}\n\n"


def _json_default(obj: Any) -> Any:
    try:
        import numpy as np

        if isinstance(obj, np.generic):
            return obj.item()
        if isinstance(obj, np.ndarray):
            return obj.tolist()
    except ImportError:  # pragma: no cover - numpy is always there
        pass
    return str(obj)


def _matches(prefixes: tuple[str, ...] | None, type_: str) -> bool:
    return prefixes is None or any(type_ == p or type_.startswith(p.rstrip(".") + ".") or p == "*" for p in prefixes)


class Subscription:
    """A bounded queue of events for one subscriber; close it (or use ``with``) when done."""

    def __init__(self, bus: EventBus, types: tuple[str, ...] | None, maxsize: int,
                 loop: asyncio.AbstractEventLoop | None):
        self._bus = bus
        self.types = types
        self.maxsize = maxsize
        self._loop = loop
        self._items: collections.deque[Event] = collections.deque()
        self._cond = threading.Condition()
        self._async_event: asyncio.Event | None = asyncio.Event() if loop is not None else None
        self.dropped = 0
        self.closed = False

    def wants(self, type_: str) -> bool:
        return _matches(self.types, type_)

    def _push(self, ev: Event) -> None:
        with self._cond:
            if self.closed:
                return
            if len(self._items) >= self.maxsize:
                self._items.popleft()
                self.dropped += 1
            self._items.append(ev)
            self._cond.notify()
        if self._loop is not None and self._async_event is not None:
            try:
                self._loop.call_soon_threadsafe(self._async_event.set)
            except RuntimeError:  # loop closed
                self.closed = True

    def get(self, timeout: float | None = None) -> Event | None:
        """Next event (blocking, for threads); None on timeout or when closed."""
        with self._cond:
            if not self._items and not self.closed:
                self._cond.wait(timeout)
            return self._items.popleft() if self._items else None

    def get_nowait(self) -> Event | None:
        with self._cond:
            return self._items.popleft() if self._items else None

    def drain(self) -> list[Event]:
        with self._cond:
            out = list(self._items)
            self._items.clear()
            return out

    async def aget(self, timeout: float | None = None) -> Event | None:
        """Next event (for asyncio code on the loop given at subscription); None on timeout."""
        assert self._async_event is not None, "subscribe(loop=...) for async use"
        while True:
            ev = self.get_nowait()
            if ev is not None or self.closed:
                return ev
            self._async_event.clear()
            ev = self.get_nowait()
            if ev is not None:
                return ev
            try:
                await asyncio.wait_for(self._async_event.wait(), timeout)
            except TimeoutError:
                return None

    def close(self) -> None:
        with self._cond:
            self.closed = True
            self._cond.notify_all()
        self._bus._remove(self)
        if self._loop is not None and self._async_event is not None:
            with contextlib.suppress(RuntimeError):
                self._loop.call_soon_threadsafe(self._async_event.set)

    def __enter__(self) -> Subscription:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class EventBus:
    """Thread-safe publish/subscribe with a ring buffer of recent events for replay."""

    def __init__(self, ring: int = 1000, subscriber_queue: int = 500):
        self._lock = threading.Lock()
        self._subs: list[Subscription] = []
        self._ring: collections.deque[Event] = collections.deque(maxlen=ring)
        self._ids = itertools.count(1)
        self.subscriber_queue = subscriber_queue
        self.published: collections.Counter[str] = collections.Counter()

    def publish(self, type_: str, data: dict[str, Any], payload: Any = None, replay: bool = True) -> Event:
        """Send an event to every matching subscriber; ``replay=False`` keeps it out of the ring."""
        with self._lock:
            ev = Event(next(self._ids), type_, data, payload=payload)
            if replay:
                self._ring.append(Event(ev.id, ev.type, ev.data, ev.time))  # no payload kept
            subs = [s for s in self._subs if s.wants(type_)]
            self.published[type_] += 1
        for s in subs:
            s._push(ev)
        return ev

    def subscribe(self, types: Iterable[str] | None = None, maxsize: int | None = None,
                  loop: asyncio.AbstractEventLoop | None = None, after_id: int | None = None) -> Subscription:
        """Subscribe to events whose type equals or starts with one of ``types`` (``None`` = all).

        ``loop``: the asyncio loop of an async subscriber. ``after_id``: first deliver the
        retained events with a larger id (SSE ``Last-Event-ID`` resume).
        """
        prefixes = tuple(types) if types is not None else None
        sub = Subscription(self, prefixes, maxsize or self.subscriber_queue, loop)
        with self._lock:
            if after_id is not None:
                for ev in self._ring:
                    if ev.id > after_id and sub.wants(ev.type):
                        sub._push(ev)
            self._subs.append(sub)
        return sub

    def _remove(self, sub: Subscription) -> None:
        with self._lock:
            if sub in self._subs:
                self._subs.remove(sub)

    @property
    def subscribers(self) -> int:
        with self._lock:
            return len(self._subs)

    def recent(self, types: Iterable[str] | None = None) -> list[Event]:
        prefixes = tuple(types) if types is not None else None
        with self._lock:
            return [e for e in self._ring if _matches(prefixes, e.type)]

    def close(self) -> None:
        with self._lock:
            subs = list(self._subs)
        for s in subs:
            s.close()
