"""Which alert messages a webhook receiver wants (its stored filters).

- ``events``: any of ``new`` (an alert is created -- or *re-opened*, the intruder back after it
  ended), ``update``, ``end``, ``status`` (an operator changed the alert's status);
- ``classes``: alert classes (``excavator``, ``truck``, ``car``, ``person``, ``unknown``); None = all;
- ``min_score``: the alert's best classification score at least this;
- ``vehicle_id``: only this vehicle's alerts;
- ``route``: only alerts whose ``route`` field is this (set by the route/patrol feature; an
  alert without one never matches a receiver that names a route);
- ``statuses``: alert statuses (``new``, ``acknowledged``, ...); None = all but ``permitted``
  (authorised works page no one unless a receiver asks for them).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from gcs.publish.messages import AlertMessage

__all__ = ["EVENTS", "ReceiverFilter", "event_of"]

EVENTS = ("new", "update", "end", "status")


def event_of(msg: AlertMessage) -> str:
    """The filter event of a message: ``new`` also for a re-opened alert, ``status`` for an operator's change."""
    if msg.change == "reopen":
        return "new"
    if msg.change == "status":
        return "status"
    return msg.type


@dataclass(frozen=True)
class ReceiverFilter:
    events: tuple[str, ...] = ("new",)
    classes: tuple[str, ...] | None = None
    min_score: float | None = None
    vehicle_id: str | None = None
    route: str | None = None
    statuses: tuple[str, ...] | None = None

    @classmethod
    def of(cls, row: Any) -> ReceiverFilter:
        """From a :class:`~gcs.db.models.WebhookReceiver` row (or anything with its attributes)."""
        def tup(v: Any) -> tuple[str, ...] | None:
            return tuple(str(x) for x in v) if v is not None else None

        return cls(tup(row.events) or (), tup(row.classes), row.min_score, row.vehicle_id, row.route, tup(row.statuses))

    def matches(self, msg: AlertMessage) -> bool:
        a = msg.after
        if event_of(msg) not in self.events:
            return False
        if self.classes is not None and a.get("class_name") not in self.classes:
            return False
        if self.min_score is not None and float(a.get("score_max") or 0.0) < self.min_score:
            return False
        if self.vehicle_id is not None and a.get("vehicle_id") != self.vehicle_id:
            return False
        if self.route is not None and a.get("route") != self.route:
            return False
        status = a.get("status", "new")
        return status != "permitted" if self.statuses is None else status in self.statuses
