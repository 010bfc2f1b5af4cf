"""Reads and operator writes for the REST API: alert filters, serialisation, exports, status.

Everything here runs in a request's own session; detection never waits on it (its writes go
through :class:`gcs.db.writer.DBWriter`).
"""

from __future__ import annotations

import csv
import io
import json
import math
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from datetime import UTC, datetime
from typing import Any

from sqlalchemy import Select, func, select
from sqlalchemy.orm import Session

from gcs.db.models import ALERT_STATUSES, Alert, AlertObservation, AlertStatusChange, Flight, LinkStat, Operator

__all__ = [
    "ALLOWED_TRANSITIONS",
    "AlertFilter",
    "Conflict",
    "Invalid",
    "NotFound",
    "alert_to_dict",
    "check_assignee",
    "change_status",
    "export_csv",
    "export_geojson",
    "export_json",
    "flight_to_dict",
    "iso",
    "list_alerts",
    "parse_time",
]

#: Operator status transitions (a note alone may be added in any state).
ALLOWED_TRANSITIONS: dict[str, tuple[str, ...]] = {
    "new": ("acknowledged", "dismissed", "resolved"),
    "acknowledged": ("dismissed", "resolved"),
    "dismissed": (),
    "resolved": (),
    # an alert inside a permitted-works zone (gcs.zones): the operator may still escalate or close it
    "permitted": ("new", "acknowledged", "dismissed", "resolved"),
}

SORT_FIELDS = {"first_seen", "last_seen", "score_max", "distance_to_pipeline", "id"}
EARTH_RADIUS_M = 6371008.8


class NotFound(LookupError):  # noqa: N818
    """No such row."""


class Conflict(ValueError):  # noqa: N818
    """The request contradicts the current state (e.g. a forbidden status transition)."""


class Invalid(ValueError):  # noqa: N818
    """A value the request names does not exist or may not be used (e.g. an unknown assignee): a 422."""


def iso(t: float | None) -> str | None:
    """Unix seconds -> ISO 8601 UTC with milliseconds and a ``Z``."""
    if t is None:
        return None
    return datetime.fromtimestamp(float(t), UTC).isoformat(timespec="milliseconds").replace("+00:00", "Z")


def parse_time(value: str | float | None) -> float | None:
    """ISO 8601 (naive = UTC) or Unix seconds -> Unix seconds; raises ValueError."""
    if value is None or value == "":
        return None
    if isinstance(value, int | float):
        return float(value)
    s = str(value).strip()
    try:
        return float(s)
    except ValueError:
        pass
    try:
        dt = datetime.fromisoformat(s.replace("Z", "+00:00"))
    except ValueError as exc:
        raise ValueError(f"{value!r} is neither ISO 8601 nor Unix seconds") from exc
    if dt.tzinfo is None:
        dt = dt.replace(tzinfo=UTC)
    return dt.timestamp()


@dataclass
class AlertFilter:
    """Filters of ``GET /alerts`` and the exports (see docs/api.md)."""

    since: float | None = None
    until: float | None = None
    classes: list[str] = field(default_factory=list)
    statuses: list[str] = field(default_factory=list)
    vehicle: str | None = None
    flight: int | None = None
    min_score: float | None = None
    active: bool | None = None
    near: tuple[float, float] | None = None  # lat, lon
    radius_m: float = 100.0
    bbox: tuple[float, float, float, float] | None = None  # min_lon, min_lat, max_lon, max_lat
    assigned_to: str | None = None  # an operator's username (the API resolves ``me`` to the caller)
    unassigned: bool | None = None  # True: nobody's; False: somebody's
    sort: str = "-first_seen"
    limit: int | None = 100
    offset: int = 0

    def validate(self) -> None:
        """Raise ValueError naming the bad parameter."""
        for st in self.statuses:
            if st not in ALERT_STATUSES:
                raise ValueError(f"status: {st!r} is not one of {', '.join(ALERT_STATUSES)}")
        if self.sort.lstrip("-") not in SORT_FIELDS:
            raise ValueError(f"sort: {self.sort!r}; use one of {', '.join(sorted(SORT_FIELDS))} (prefix - for descending)")
        if self.since is not None and self.until is not None and self.since > self.until:
            raise ValueError("since is after until")
        if self.bbox is not None:
            lo_lon, lo_lat, hi_lon, hi_lat = self.bbox
            if not (-180 <= lo_lon <= 180 and -180 <= hi_lon <= 180 and -90 <= lo_lat <= hi_lat <= 90):
                raise ValueError("bbox: expected MIN_LON,MIN_LAT,MAX_LON,MAX_LAT in degrees")
        if self.near is not None:
            lat, lon = self.near
            if not (-90 <= lat <= 90 and -180 <= lon <= 180):
                raise ValueError("near: expected LAT,LON in degrees")
        if not self.radius_m > 0:
            raise ValueError("radius_m must be > 0")
        if self.assigned_to is not None and self.unassigned:
            raise ValueError("assigned_to and unassigned=true contradict each other")

    def statement(self) -> Select:
        """The page query: the filter's conditions and its sort (with ``id`` as the tie-break)."""
        q = select(Alert).where(*self.conditions())
        desc = self.sort.startswith("-")
        col = getattr(Alert, self.sort.lstrip("-"))
        return q.order_by(col.desc() if desc else col.asc(), Alert.id.desc() if desc else Alert.id.asc())

    def count_statement(self) -> Select:
        """``count(id)`` under the same conditions, without a subquery (index-only where it can)."""
        return select(func.count(Alert.id)).where(*self.conditions())

    def conditions(self) -> list[Any]:
        """The SQL conditions of the filter (the geographic ones as a bounding box; see :meth:`exact`)."""
        q: list[Any] = []
        if self.since is not None:
            q.append(Alert.last_seen >= self.since)
        if self.until is not None:
            q.append(Alert.first_seen <= self.until)
        if self.classes:
            q.append(Alert.class_name.in_(self.classes))
        if self.statuses:
            q.append(Alert.status.in_(self.statuses))
        if self.vehicle is not None:
            q.append(Alert.vehicle_id == self.vehicle)
        if self.flight is not None:
            q.append(Alert.flight_id == self.flight)
        if self.min_score is not None:
            q.append(Alert.score_max >= self.min_score)
        if self.active is not None:
            q.append(Alert.active.is_(self.active))
        if self.assigned_to is not None:
            q.append(Alert.assigned_to == self.assigned_to)
        if self.unassigned is not None:
            q.append(Alert.assigned_to.is_(None) if self.unassigned else Alert.assigned_to.is_not(None))
        if self.bbox is not None:
            lo_lon, lo_lat, hi_lon, hi_lat = self.bbox
            q += [Alert.lat >= lo_lat, Alert.lat <= hi_lat]
            # a box crossing the antimeridian has min_lon > max_lon (RFC 7946 5.2)
            q += [(Alert.lon >= lo_lon) | (Alert.lon <= hi_lon)] if lo_lon > hi_lon else [
                Alert.lon >= lo_lon, Alert.lon <= hi_lon]
        if self.near is not None:
            lat, lon = self.near
            dlat = math.degrees(self.radius_m / EARTH_RADIUS_M)
            dlon = dlat / max(math.cos(math.radians(lat)), 1e-6)
            q.append(Alert.lat.between(lat - dlat, lat + dlat))
            if dlon < 180:
                q.append(Alert.lon.between(lon - dlon, lon + dlon))
        return q

    def exact(self, a: Alert) -> bool:
        """The precise part of the geographic filter (after the SQL bounding box)."""
        if self.near is None:
            return True
        if a.lat is None or a.lon is None:
            return False
        return haversine_m(self.near[0], self.near[1], a.lat, a.lon) <= self.radius_m


def haversine_m(lat1: float, lon1: float, lat2: float, lon2: float) -> float:
    p1, p2 = math.radians(lat1), math.radians(lat2)
    dp, dl = p2 - p1, math.radians(lon2 - lon1)
    h = math.sin(dp / 2) ** 2 + math.cos(p1) * math.cos(p2) * math.sin(dl / 2) ** 2
    return 2 * EARTH_RADIUS_M * math.asin(min(1.0, math.sqrt(h)))


def _r(v: float | None, nd: int = 4) -> float | None:
    return None if v is None else round(float(v), nd)


def alert_to_dict(a: Alert, base: str = "/api/v1") -> dict[str, Any]:
    """The API representation of an alert (docs/api.md)."""
    cam = [a.cam_x, a.cam_y, a.cam_z]
    ned = [a.north, a.east, a.down]
    has_snap = bool(a.snapshot_path)
    return {
        "id": a.id,
        "key": a.key,
        "vehicle_id": a.vehicle_id,
        "flight_id": a.flight_id,
        "class": a.class_name,
        "class_votes": {k: round(float(v), 3) for k, v in (a.class_votes or {}).items()},
        "score_max": _r(a.score_max),
        "score_mean": _r(a.score_mean),
        "observations": a.observations,
        "first_seen": iso(a.first_seen),
        "last_seen": iso(a.last_seen),
        "active": bool(a.active),
        "in_row": a.in_row,
        "distance_to_pipeline": _r(a.distance_to_pipeline),
        "size": None if a.size_l is None else [_r(a.size_l), _r(a.size_w), _r(a.size_h)],
        "position": {
            "camera": None if any(v is None for v in cam) else [_r(v) for v in cam],
            "local_ned": None if any(v is None for v in ned) else [_r(v, 3) for v in ned],
            "lat": _r(a.lat, 8),
            "lon": _r(a.lon, 8),
            "alt": _r(a.alt, 2),
        },
        "frame": a.frame,
        "bbox": a.bbox,
        "status": a.status,
        "status_by": a.status_by,
        "status_at": iso(a.status_at),
        "status_note": a.status_note,
        "assigned_to": a.assigned_to,
        "snapshot_url": f"{base}/alerts/{a.id}/snapshot.jpg" if has_snap else None,
        "thumbnail_url": f"{base}/alerts/{a.id}/thumbnail.jpg" if a.thumbnail_path else None,
        "snapshot_missing": bool(a.snapshot_missing) or not has_snap,
        "created_at": iso(a.created_at),
        "updated_at": iso(a.updated_at),
    }


def change_to_dict(c: AlertStatusChange) -> dict[str, Any]:
    return {"id": c.id, "at": iso(c.at), "operator": c.operator, "from": c.old_status, "to": c.new_status,
            "note": c.note, "assigned_from": c.old_assigned_to, "assigned_to": c.new_assigned_to}


def observation_to_dict(o: AlertObservation) -> dict[str, Any]:
    return {
        "seq": o.seq, "t": iso(o.t), "t_sensor": o.t_sensor, "frame": o.frame, "class": o.class_name,
        "score": _r(o.score), "distance_to_pipeline": _r(o.distance_to_pipeline), "bbox": o.bbox,
        "camera": None if o.cam_x is None else [_r(o.cam_x), _r(o.cam_y), _r(o.cam_z)],
        "local_ned": None if o.north is None else [_r(o.north, 3), _r(o.east, 3), _r(o.down, 3)],
        "lat": _r(o.lat, 8), "lon": _r(o.lon, 8),
    }


def flight_to_dict(f: Flight, alerts: int | None = None) -> dict[str, Any]:
    home = None if f.home_lat is None else {"lat": f.home_lat, "lon": f.home_lon, "alt": f.home_alt}
    return {
        "id": f.id, "vehicle_id": f.vehicle_id, "key": f.key, "started_at": iso(f.started_at),
        "last_frame_at": iso(f.last_frame_at), "frames": f.frames, "alerts": alerts, "mission": f.mission,
        "home": home,
    }


def list_alerts(session: Session, flt: AlertFilter) -> tuple[list[Alert], int]:
    """``(page, total)`` for a filter."""
    if flt.near is None:
        total = session.execute(flt.count_statement()).scalar_one()
        q = flt.statement().offset(flt.offset)
        if flt.limit is not None:
            q = q.limit(flt.limit)
        return list(session.execute(q).scalars()), int(total)
    rows = [a for a in session.execute(flt.statement()).scalars() if flt.exact(a)]
    end = None if flt.limit is None else flt.offset + flt.limit
    return rows[flt.offset:end], len(rows)


def iter_alerts(session: Session, flt: AlertFilter, chunk: int = 500) -> Iterator[Alert]:
    q = flt.statement()
    if flt.offset:
        q = q.offset(flt.offset)
    if flt.limit is not None:
        q = q.limit(flt.limit)
    for a in session.execute(q.execution_options(yield_per=chunk)).scalars():
        if flt.exact(a):
            yield a


CSV_COLUMNS = ["id", "key", "vehicle_id", "flight_id", "class", "score_max", "score_mean", "observations",
               "first_seen", "last_seen", "status", "status_by", "status_at", "status_note", "in_row",
               "distance_to_pipeline", "lat", "lon", "alt", "north", "east", "down", "cam_x", "cam_y", "cam_z", "assigned_to"]


def _csv_row(a: Alert) -> list[Any]:
    d = alert_to_dict(a)
    return [a.id, a.key, a.vehicle_id, a.flight_id, a.class_name, d["score_max"], d["score_mean"], a.observations,
            d["first_seen"], d["last_seen"], a.status, a.status_by, d["status_at"], a.status_note,
            "" if a.in_row is None else str(bool(a.in_row)).lower(), d["distance_to_pipeline"],
            a.lat, a.lon, a.alt, a.north, a.east, a.down, a.cam_x, a.cam_y, a.cam_z, a.assigned_to]


#: first characters a spreadsheet reads as the start of a formula (OWASP "CSV Injection")
_FORMULA_START = ("=", "+", "-", "@", "\t", "\r")


def csv_cell(value: Any) -> Any:
    """A value made safe for spreadsheets: text starting with ``= + - @``, tab or CR gets a leading
    ``'`` (OWASP), so ``=HYPERLINK(...)`` in a note is shown, not evaluated. Numbers (a negative
    north, say) are numbers, not text, and stay as they are; None is an empty cell."""
    if value is None:
        return ""
    if isinstance(value, str) and value.startswith(_FORMULA_START):
        return "'" + value
    return value


def export_csv(alerts: Iterator[Alert]) -> Iterator[str]:
    """CSV (RFC 4180, CRLF) of :data:`CSV_COLUMNS`, streamed 200 rows at a time; text cells pass
    through :func:`csv_cell`."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\r\n")
    w.writerow(CSV_COLUMNS)
    yield buf.getvalue()
    for i, a in enumerate(alerts):
        if i % 200 == 0:
            buf.seek(0)
            buf.truncate()
        w.writerow([csv_cell(v) for v in _csv_row(a)])
        if i % 200 == 199:
            yield buf.getvalue()
            buf.seek(0)
            buf.truncate()
    rest = buf.getvalue()
    if rest:
        yield rest


def export_geojson(alerts: Iterator[Alert]) -> Iterator[str]:
    """RFC 7946 FeatureCollection of Point features (``[lon, lat(, alt)]``), streamed."""
    yield '{"type":"FeatureCollection","features":['
    first = True
    skipped = 0
    for a in alerts:
        if a.lat is None or a.lon is None:
            skipped += 1
            continue
        props = alert_to_dict(a)
        props.pop("position", None)
        props["local_ned"] = None if a.north is None else [a.north, a.east, a.down]
        coords = [round(a.lon, 8), round(a.lat, 8)] + ([round(a.alt, 2)] if a.alt is not None else [])
        feat = {"type": "Feature", "id": a.id, "geometry": {"type": "Point", "coordinates": coords},
                "properties": props}
        yield ("" if first else ",") + json.dumps(feat, separators=(",", ":"))
        first = False
    yield f'],"skipped_without_position":{skipped}}}'


def export_json(alerts: Iterator[Alert]) -> Iterator[str]:
    yield "["
    first = True
    for a in alerts:
        yield ("" if first else ",") + json.dumps(alert_to_dict(a), separators=(",", ":"))
        first = False
    yield "]"


def undo_status(session: Session, a: Alert) -> str | None:
    """The status an operator's undo returns ``a`` to: the one before its latest status change
    (issue 20: a mis-clicked Dismiss must be reversible), or None when it never changed. An undo
    is itself a change, so undoing twice redoes."""
    last = session.execute(select(AlertStatusChange).where(AlertStatusChange.alert_id == a.id,
                                                           AlertStatusChange.old_status != AlertStatusChange.new_status)
                           .order_by(AlertStatusChange.id.desc()).limit(1)).scalar_one_or_none()
    return last.old_status if last is not None and last.new_status == a.status else None


#: roles whose accounts may be given an alert (a viewer cannot change one)
ASSIGNABLE_ROLES = ("operator", "admin")


def check_assignee(session: Session, username: str, caller: str) -> str:
    """``username`` if an alert may be assigned to it, else :class:`Invalid` naming why.

    Assignable: an enabled account of role operator or admin (:data:`ASSIGNABLE_ROLES`), or the
    caller itself (``--open`` and static-token callers have no account but may take an alert:
    the route already checked they may change alerts)."""
    if username == caller:
        return username
    o = session.execute(select(Operator).where(Operator.username == username)).scalar_one_or_none()
    if o is None:
        raise Invalid(f"assigned_to: no operator {username!r}")
    if o.disabled:
        raise Invalid(f"assigned_to: operator {username!r} is disabled")
    if o.role not in ASSIGNABLE_ROLES:
        raise Invalid(f"assigned_to: {username!r} is a {o.role} and cannot triage alerts")
    return username


def _check_transition(session: Session, a: Alert, new: str) -> None:
    """Raise :class:`Conflict` unless ``a`` may go from its status to ``new`` (or stays)."""
    old = a.status
    undo = undo_status(session, a)
    if new != old and new not in ALLOWED_TRANSITIONS.get(old, ()) and new != undo:
        allowed = ", ".join([*ALLOWED_TRANSITIONS.get(old, ()), *([f"{undo} (undo)"] if undo else [])]) or "none"
        raise Conflict(f"alert {a.id} is {old!r}: cannot become {new!r} (allowed: {allowed})")


def change_status(session: Session, alert_id: int, status: str | None, note: str | None,
                  operator: str, *, assign: bool = False, assignee: str | None = None) -> tuple[Alert, AlertStatusChange]:
    """Apply an operator's status change, note and/or (re)assignment with its audit row; commits.

    Allowed: :data:`ALLOWED_TRANSITIONS`, and back to the status before the latest change
    (:func:`undo_status`). ``assign=True`` sets ``assigned_to`` to ``assignee`` (None = nobody;
    the caller checks it first with :func:`check_assignee`); the history row keeps the assignee
    before and after. Raises :class:`NotFound` or :class:`Conflict` (forbidden transition,
    nothing to change).
    """
    a = session.get(Alert, alert_id, with_for_update=session.bind.dialect.name == "postgresql")  # type: ignore[union-attr]
    if a is None:
        raise NotFound(f"alert {alert_id} not found")
    if status is None and note is None and not assign:
        raise Conflict("nothing to change: give status, note and/or assigned_to")
    old, new = a.status, status or a.status
    _check_transition(session, a, new)
    before = a.assigned_to
    after = assignee if assign else before
    now = time.time()
    change = AlertStatusChange(alert_id=a.id, at=now, operator=operator, old_status=old, new_status=new, note=note,
                               old_assigned_to=before, new_assigned_to=after)
    session.add(change)
    a.status = new
    a.assigned_to = after
    if new != old:
        a.status_by = operator
        a.status_at = now
    if note is not None:
        a.status_note = note
    # the row's version: a client keeps the alert with the newest updated_at, so an event read
    # before this change (published after it) cannot undo it on the dashboard
    a.updated_at = max(float(a.updated_at or 0.0), now)
    session.commit()
    session.refresh(a)
    return a, change


def alert_history(session: Session, alert_id: int, max_obs: int = 1000) -> dict[str, Any]:
    a = session.get(Alert, alert_id)
    if a is None:
        raise NotFound(f"alert {alert_id} not found")
    changes = session.execute(select(AlertStatusChange).where(AlertStatusChange.alert_id == alert_id)
                              .order_by(AlertStatusChange.id)).scalars()
    obs = session.execute(select(AlertObservation).where(AlertObservation.alert_id == alert_id)
                          .order_by(AlertObservation.seq).limit(max_obs)).scalars()
    return {"alert_id": alert_id, "status_changes": [change_to_dict(c) for c in changes],
            "observations": [observation_to_dict(o) for o in obs]}


def last_link_stats(session: Session, vehicle_id: str) -> dict[str, Any] | None:
    row = session.execute(select(LinkStat).where(LinkStat.vehicle_id == vehicle_id)
                          .order_by(LinkStat.t.desc()).limit(1)).scalar()
    if row is None:
        return None
    return {"t": iso(row.t), "fps": row.fps, "loss": row.loss, "latency_ms": row.latency_ms, "kbps": row.kbps,
            **(row.stats or {})}
