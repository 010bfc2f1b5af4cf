"""Permitted-works zones: storage (:class:`~gcs.db.models.PermittedZone`) and the station's lookup.

An intruder whose position falls inside a zone that is valid at the alert's first
observation raises an alert of status ``permitted`` (see :meth:`ZoneSet.match`): the alert is
stored, listed and exported like any other, but the station publishes its creation as
``alert.update`` (never ``alert.new``), so nothing that pages on new alerts (the dashboard's
beep, MQTT/webhook receivers filtering on status) is triggered.

Which position: a ``wgs84`` zone is tested with the alert's latitude/longitude (the flight has
a home), a ``local_ned`` zone with its local NED north/east; an alert without the position a
zone needs is not inside it.

:class:`ZoneSet` keeps the live zones in memory (the detection workers ask it for every new
alert): reloaded after each API write and at most every ``RELOAD_S`` otherwise (another process
may write the table).
"""

from __future__ import annotations

import logging
import threading
import time
from dataclasses import dataclass
from typing import Any

import numpy as np
from sqlalchemy import Engine, or_, select
from sqlalchemy.orm import Session

from gcs.db.models import PermittedZone
from gcs.zones.geometry import contains, polygons

__all__ = ["RELOAD_S", "Zone", "ZoneSet", "zone_to_dict"]

log = logging.getLogger(__name__)

RELOAD_S = 30.0


@dataclass(frozen=True)
class Zone:
    """A zone ready for point tests."""

    id: int
    name: str
    note: str | None
    frame: str
    polys: list[list[np.ndarray]]
    valid_from: float
    valid_to: float | None

    def valid_at(self, t: float) -> bool:
        return self.valid_from <= t and (self.valid_to is None or t < self.valid_to)


def zone_to_dict(z: PermittedZone, now: float | None = None) -> dict[str, Any]:
    now = time.time() if now is None else now
    return {"id": z.id, "name": z.name, "note": z.note, "frame": z.frame, "geometry": z.geometry,
            "valid_from": z.valid_from, "valid_to": z.valid_to, "created_at": z.created_at,
            "created_by": z.created_by, "deleted_at": z.deleted_at,
            "active": z.deleted_at is None and z.valid_from <= now and (z.valid_to is None or now < z.valid_to)}


class ZoneSet:
    """The zones not deleted and not expired, cached (module doc)."""

    def __init__(self, engine: Engine) -> None:
        self.engine = engine
        self._zones: list[Zone] = []
        self._loaded = -1e18
        self._lock = threading.Lock()

    def invalidate(self) -> None:
        self._loaded = -1e18

    def zones(self, now: float | None = None) -> list[Zone]:
        now = time.time() if now is None else now
        with self._lock:
            if time.monotonic() - self._loaded >= RELOAD_S:
                self._zones = self._load(now)
                self._loaded = time.monotonic()
            return self._zones

    def _load(self, now: float) -> list[Zone]:
        out: list[Zone] = []
        try:
            with Session(self.engine) as s:
                rows = s.execute(select(PermittedZone).where(
                    PermittedZone.deleted_at.is_(None),
                    or_(PermittedZone.valid_to.is_(None), PermittedZone.valid_to > now))).scalars().all()
        except Exception as exc:  # noqa: BLE001 - database down: keep the zones known so far
            log.warning("permitted zones not reloaded (%s)", str(exc).splitlines()[0][:200])
            return self._zones
        for r in rows:
            try:
                out.append(Zone(r.id, r.name, r.note, r.frame, polygons(r.geometry, r.frame), r.valid_from, r.valid_to))
            except ValueError as exc:
                log.error("permitted zone %d ignored: %s", r.id, exc)
        return out

    def match(self, alert: dict[str, Any], t: float) -> Zone | None:
        """The first zone valid at ``t`` (Unix s) that contains the alert's position, or None."""
        for z in self.zones():
            if not z.valid_at(t):
                continue
            if z.frame == "wgs84":
                lat, lon = alert.get("lat"), alert.get("lon")
                if lat is not None and lon is not None and contains(z.polys, float(lon), float(lat)):
                    return z
            else:
                n, e = alert.get("north"), alert.get("east")
                if n is not None and e is not None and contains(z.polys, float(e), float(n)):
                    return z
        return None
