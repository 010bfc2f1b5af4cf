"""Stage 1 of publishing: the event bus's alert events -> Frigate-style messages.

The station publishes ``alert.new`` / ``alert.update`` / ``alert.end`` on the
:class:`~gcs.events.EventBus` from the database writer's commit callback (the row is stored
when the event exists), and the API publishes ``alert.status`` when an operator changes an
alert's status. :class:`AlertMessages` turns each into one :class:`AlertMessage` shaped like
Frigate's ``frigate/events``::

    {"type": "new" | "update" | "end", "change": "new|update|reopen|end|status",
     "id": 17, "seq": 4, "event_id": 912, "time": 1766350000.1,
     "before": {...alert as GET /api/v1/alerts/17 returns it...} | null, "after": {...}}

``before`` is the alert as this stage last saw it (None for the first message of an alert:
``new``, or an alert first seen after a restart); ``after`` is the committed row. ``seq``
counts the messages of one alert from 1 (in this process), so a consumer can order and
de-duplicate (QoS 1 is at-least-once); ``event_id`` is the bus's, increasing over all alerts.
``change`` tells *why*: a re-opened alert (ended, then seen again) is ``type: update`` with
``change: reopen``; an operator's status change is ``type: update`` with ``change: status``.

The stage is pure bookkeeping, no I/O; each consumer (MQTT, webhooks) owns one instance.
"""

from __future__ import annotations

import collections
import json
from dataclasses import dataclass
from typing import Any, Literal

from gcs.events import Event, _json_default

__all__ = ["ALERT_EVENT_TYPES", "AlertMessage", "AlertMessages"]

#: The bus events this stage reads.
ALERT_EVENT_TYPES = ("alert.new", "alert.update", "alert.end", "alert.status")

MessageType = Literal["new", "update", "end"]


@dataclass(frozen=True)
class AlertMessage:
    """One alert message (see the module doc for the JSON)."""

    type: MessageType
    change: str
    alert_id: int
    seq: int
    event_id: int
    time: float
    before: dict[str, Any] | None
    after: dict[str, Any]

    def to_dict(self) -> dict[str, Any]:
        return {"type": self.type, "change": self.change, "id": self.alert_id, "seq": self.seq,
                "event_id": self.event_id, "time": self.time, "before": self.before, "after": self.after}

    def to_json(self) -> bytes:
        return json.dumps(self.to_dict(), separators=(",", ":"), default=_json_default).encode()


def _change(ev_type: str, before: dict[str, Any] | None, after: dict[str, Any]) -> tuple[MessageType, str]:
    if ev_type == "alert.new":
        return "new", "new"
    if ev_type == "alert.end":
        return "end", "end"
    if ev_type == "alert.status":
        return "update", "status"
    if before is not None and not before.get("active", True) and after.get("active"):
        return "update", "reopen"
    return "update", "update"


class AlertMessages:
    """Keeps the last state of each alert (at most ``remember`` alerts, least recent forgotten)
    to fill ``before``; :meth:`convert` an event, get a message (None for other events)."""

    def __init__(self, remember: int = 10000):
        self.remember = remember
        self._last: collections.OrderedDict[int, tuple[dict[str, Any], int]] = collections.OrderedDict()

    def convert(self, ev: Event) -> AlertMessage | None:
        if ev.type not in ALERT_EVENT_TYPES:
            return None
        after = ev.data.get("alert") if ev.type == "alert.status" else ev.data
        if not isinstance(after, dict) or not isinstance(after.get("id"), int):
            return None
        aid = int(after["id"])
        before, seq = self._last.pop(aid, (None, 0))
        type_, change = _change(ev.type, before, after)
        self._last[aid] = (after, seq + 1)
        while len(self._last) > self.remember:
            self._last.popitem(last=False)
        return AlertMessage(type_, change, aid, seq + 1, ev.id, ev.time, before, after)
