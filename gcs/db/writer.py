"""The database writer: one thread that batches every write off the receive/detection path.

Producers :meth:`DBWriter.submit` an :class:`Op` (a JSON-able ``data`` dict plus an optional
callback) and return immediately. The thread takes everything queued (up to ``batch_max``,
waiting ``flush_ms`` for more), writes alert snapshots to files, then applies the batch in
**one transaction** and calls the callbacks with the rows' ids (this is when an alert counts
as stored and ``alert.new`` is published).

Every operation is an idempotent upsert on a natural key (vehicle id, (vehicle, flight key),
alert key, (alert, seq)), so:

- a restart re-sending the same alert updates it instead of duplicating it;
- when the database is unavailable (locked, down, disk error) the batch is appended to the
  on-disk :class:`~gcs.db.spool.Spool` (fsync'ed) instead, callbacks report ``stored="spool"``,
  and the journal is replayed in order when a commit succeeds again.

An operation that the database rejects for its own content (integrity error) is logged and
dropped alone; the rest of its batch is retried one operation per transaction.
"""

from __future__ import annotations

import logging
import queue
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from sqlalchemy import Connection, Engine, Table, insert, select, update
from sqlalchemy.exc import DBAPIError, IntegrityError, OperationalError, SQLAlchemyError

from gcs.config import DBSettings
from gcs.db.models import Alert, AlertObservation, Flight, LinkStat, Vehicle
from gcs.db.spool import Spool
from gcs.metrics import Registry

__all__ = ["DBWriter", "Op", "OpResult", "SnapshotImage"]

log = logging.getLogger(__name__)

#: Alert columns the detection side may update; status, operator fields and created_at are
#: only ever written on insert (status "new") or by the operator's PATCH.
ALERT_DETECTION_COLUMNS = (
    "class_name", "class_votes", "score_max", "score_mean", "observations", "last_seen", "t_last", "active",
    "in_row", "distance_to_pipeline", "size_l", "size_w", "size_h", "cam_x", "cam_y", "cam_z", "world_x",
    "world_y", "world_z", "north", "east", "down", "lat", "lon", "alt", "updated_at",
)
SNAPSHOT_COLUMNS = ("frame", "bbox", "snapshot_path", "thumbnail_path", "snapshot_missing", "snapshot_score")


@dataclass
class SnapshotImage:
    """An RGB frame and the object's box (RGB pixels) to store as the alert's best snapshot.

    ``rgb`` must be the image the box was measured on (the station keeps it with the track's
    best observation). ``pipe_px`` / ``row_px``: the pipe centre lines and right-of-way
    polygons of that frame, RGB pixels, drawn as the overlay (empty: none known).
    """

    rgb: np.ndarray
    bbox: tuple[int, int, int, int]
    relpath: str  # under the data directory, without extension
    quality: int = 88
    thumb_px: int = 160
    pipe_px: list = field(default_factory=list)
    row_px: list = field(default_factory=list)


@dataclass
class OpResult:
    id: int | None
    stored: str  # "db" | "spool" | "dropped"
    committed_at: float


@dataclass
class Op:
    """One write: ``kind`` in vehicle | flight | alert | observation | link | track."""

    kind: str
    data: dict[str, Any]
    on_done: Callable[[OpResult], None] | None = None
    image: SnapshotImage | None = None
    t_submit: float = field(default_factory=time.perf_counter)

    @property
    def urgent(self) -> bool:
        """A new alert: commit without waiting ``flush_ms`` for more operations."""
        return self.kind == "alert" and bool(self.data.get("_first"))

    def to_json(self) -> dict[str, Any]:
        return {"kind": self.kind, "data": self.data}


def _dialect_insert(conn: Connection, table: Table):  # noqa: ANN202 - dialect Insert
    name = conn.dialect.name
    if name == "sqlite":
        from sqlalchemy.dialects.sqlite import insert as ins

        return ins(table)
    if name == "postgresql":
        from sqlalchemy.dialects.postgresql import insert as ins

        return ins(table)
    return None


#: Overlay colours (BGR): the box, the pipe centre line, the right-of-way outline.
BOX_BGR, PIPE_BGR, ROW_BGR = (0, 0, 255), (0, 220, 255), (80, 220, 80)


def draw_overlay(img: np.ndarray, snap: SnapshotImage) -> np.ndarray:
    """A copy of ``img`` with the right-of-way outline, the pipe centre lines and the box drawn."""
    out = img.copy()
    for poly in snap.row_px:
        pts = np.round(np.asarray(poly, dtype=np.float64)).astype(np.int32).reshape(-1, 1, 2)
        if len(pts) >= 3:
            cv2.polylines(out, [pts], True, ROW_BGR, 2, cv2.LINE_AA)
    for seg in snap.pipe_px:
        (a, b) = np.round(np.asarray(seg, dtype=np.float64)).astype(np.int32)
        cv2.line(out, (int(a[0]), int(a[1])), (int(b[0]), int(b[1])), PIPE_BGR, 2, cv2.LINE_AA)
    u, v, w, h = (int(x) for x in snap.bbox)
    cv2.rectangle(out, (u - 1, v - 1), (u + w, v + h), BOX_BGR, 1 if max(w, h) < 24 else 2)
    return out


def thumbnail(img: np.ndarray, snap: SnapshotImage) -> np.ndarray:
    """The object and its surroundings, cropped from the full-resolution image.

    The crop is square, three times the box's larger side (the ground around an object is what
    an operator judges it by) and at least ``thumb_px / 4`` pixels (a 4 px person still shows
    its surroundings); it is scaled to ``thumb_px`` with cubic interpolation when enlarged.
    The box is drawn on it, one pixel wide at thumbnail scale.
    """
    H, W = img.shape[:2]
    u, v, w, h = (int(x) for x in snap.bbox)
    side = int(min(max(3 * max(w, h), snap.thumb_px // 4, 8), max(H, W)))
    cu, cv_ = u + w / 2, v + h / 2
    x0 = int(np.clip(round(cu - side / 2), 0, max(W - side, 0)))
    y0 = int(np.clip(round(cv_ - side / 2), 0, max(H - side, 0)))
    crop = img[y0:y0 + side, x0:x0 + side]
    if crop.size == 0:
        crop, x0, y0 = img, 0, 0
    s = snap.thumb_px / max(crop.shape[:2])
    thumb = cv2.resize(crop, (max(1, round(crop.shape[1] * s)), max(1, round(crop.shape[0] * s))),
                       interpolation=cv2.INTER_AREA if s < 1 else cv2.INTER_CUBIC)
    p0 = (int(round((u - x0) * s)) - 1, int(round((v - y0) * s)) - 1)
    p1 = (int(round((u + w - x0) * s)), int(round((v + h - y0) * s)))
    cv2.rectangle(thumb, p0, p1, BOX_BGR, 1)
    return thumb


def write_snapshot(data_dir: Path, snap: SnapshotImage) -> tuple[str, str]:
    """Write ``relpath.jpg`` (the frame with the overlay and the box) and ``relpath_thumb.jpg``
    (:func:`thumbnail`); returns both paths relative to ``data_dir``."""
    img = np.ascontiguousarray(snap.rgb)
    if img.ndim == 2:
        img = cv2.cvtColor(img, cv2.COLOR_GRAY2BGR)
    full = draw_overlay(img, snap)
    thumb = thumbnail(img, snap)
    rel_full, rel_thumb = snap.relpath + ".jpg", snap.relpath + "_thumb.jpg"
    path = data_dir / rel_full
    path.parent.mkdir(parents=True, exist_ok=True)
    params = [cv2.IMWRITE_JPEG_QUALITY, int(snap.quality)]
    for rel, im in ((rel_full, full), (rel_thumb, thumb)):
        ok, buf = cv2.imencode(".jpg", im, params)
        if not ok:
            raise OSError(f"{data_dir / rel}: JPEG encoding failed")
        tmp = data_dir / (rel + ".tmp")
        with open(tmp, "wb") as f:
            f.write(buf.tobytes())
        tmp.replace(data_dir / rel)
    return rel_full, rel_thumb


class DBWriter:
    """Batched, journaled writes on one thread. ``start()`` it, ``submit()`` ops, ``stop()`` it."""

    def __init__(self, engine: Engine, data_dir: str | Path, settings: DBSettings | None = None,
                 spool: Spool | None = None, metrics: Registry | None = None):
        self.engine = engine
        self.data_dir = Path(data_dir)
        self.settings = settings or DBSettings()
        self.spool = spool or Spool(self.data_dir / "spool")
        self._q: queue.Queue[Op | threading.Event | None] = queue.Queue()
        self._thread: threading.Thread | None = None
        self._flights: dict[tuple[str, str], int] = {}
        self._alerts: dict[str, int] = {}
        self._vehicles: set[str] = set()
        self.db_ok = True
        self.last_error: str | None = None
        self._next_retry = 0.0
        m = metrics or Registry()
        self.m_batches = m.counter("gcs_db_batches_total", "transactions committed by the writer")
        self.m_ops = m.counter("gcs_db_ops_total", "operations written, by kind")
        self.m_errors = m.counter("gcs_db_errors_total", "failed commits (database unavailable or rejected)")
        self.m_spooled = m.counter("gcs_db_spooled_ops_total", "operations written to the journal instead")
        self.m_batch_s = m.histogram("gcs_db_commit_seconds", "writer transaction time, s",
                                     (0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2))
        m.gauge("gcs_db_queue_depth", "operations waiting for the writer", lambda: float(self._q.qsize()))
        m.gauge("gcs_spool_pending", "batches in the journal waiting for the database",
                lambda: float(self.spool.pending()))

    # ------------------------------------------------------------- control
    def start(self) -> None:
        """Replay the journal once, here, then start the writer thread.

        The replay comes first so that nothing reads the database before it: the station looks up
        the flight to resume and its recent alerts on the first frame after a restart, and an
        alert journaled during an outage before a crash, still in the journal while the writer
        thread replays it, was missed there and raised a second time. (A database still down is
        retried by the thread as before.)
        """
        if self._thread is None:
            try:
                self._replay_spool()
            except Exception:  # noqa: BLE001 - the thread retries; start-up must not fail on it
                log.exception("database writer: journal replay at start failed")
            self._thread = threading.Thread(target=self._run, name="gcs-db-writer", daemon=True)
            self._thread.start()

    def submit(self, op: Op) -> None:
        self._q.put(op)

    def flush(self, timeout: float = 10.0) -> bool:
        """Wait until everything submitted so far has been processed (stored or spooled)."""
        if self._thread is None or not self._thread.is_alive():
            self._drain_inline()
            return True
        ev = threading.Event()
        self._q.put(ev)
        return ev.wait(timeout)

    def stop(self, timeout: float = 10.0) -> None:
        """Process what is queued, then end the thread."""
        if self._thread is None:
            return
        self._q.put(None)
        self._thread.join(timeout)
        if self._thread.is_alive():
            log.error("database writer did not stop within %.0f s (%d ops queued)", timeout, self._q.qsize())
        self._thread = None

    @property
    def queue_depth(self) -> int:
        return self._q.qsize()

    # ---------------------------------------------------------------- loop
    def _drain_inline(self) -> None:
        batch: list[Op] = []
        while True:
            try:
                item = self._q.get_nowait()
            except queue.Empty:
                break
            if isinstance(item, Op):
                batch.append(item)
            elif isinstance(item, threading.Event):
                item.set()
        if batch:
            self._process(batch)

    def _run(self) -> None:
        self._replay_spool()
        stop = False
        while not stop:
            try:
                item = self._q.get(timeout=self.settings.retry_s)
            except queue.Empty:
                if not self.db_ok or self.spool.pending():
                    self._replay_spool()
                continue
            batch: list[Op] = []
            events: list[threading.Event] = []
            deadline = time.perf_counter() + self.settings.flush_ms / 1000.0
            while True:
                if item is None:
                    stop = True
                elif isinstance(item, threading.Event):
                    events.append(item)
                else:
                    batch.append(item)
                if stop or len(batch) >= self.settings.batch_max:
                    break
                if batch and batch[-1].urgent:
                    deadline = 0.0  # a new alert: commit what is queued now, do not wait for more
                remaining = deadline - time.perf_counter()
                try:
                    item = self._q.get(timeout=max(remaining, 0.0)) if remaining > 0 else self._q.get_nowait()
                except queue.Empty:
                    break
            if batch:
                try:
                    self._process(batch)
                except Exception:  # noqa: BLE001 - the writer thread must never die
                    log.exception("database writer: unexpected error on a batch of %d ops", len(batch))
            for ev in events:
                ev.set()
        self._drain_inline()

    # ------------------------------------------------------------- batches
    def _prepare(self, batch: list[Op]) -> None:
        """Write snapshot files (outside the transaction) and put their paths in the rows."""
        for op in batch:
            if op.image is None:
                continue
            try:
                full, thumb = write_snapshot(self.data_dir, op.image)
                op.data.update(snapshot_path=full, thumbnail_path=thumb, snapshot_missing=False)
            except (OSError, cv2.error) as exc:
                log.error("alert %s: snapshot not stored (%s); alert kept without it", op.data.get("key"), exc)
                for k in ("frame", "bbox", "snapshot_score"):
                    op.data.pop(k, None)
                if op.data.get("_first"):
                    op.data["snapshot_missing"] = True
            op.image = None

    def _process(self, batch: list[Op]) -> None:
        self._prepare(batch)
        if self.spool.pending() and not self._replay_spool():
            self._to_spool(batch)
            return
        t0 = time.perf_counter()
        try:
            with self.engine.begin() as conn:
                ids = [self._apply(conn, op) for op in batch]
        except IntegrityError as exc:
            log.warning("database rejected a batch (%s); retrying its %d ops one by one", exc.orig, len(batch))
            self._forget_caches()
            self._one_by_one(batch)
            return
        except (OperationalError, DBAPIError, SQLAlchemyError) as exc:
            self._outage(exc)
            self._to_spool(batch)
            return
        now = time.time()
        self.db_ok = True
        self.m_batches.inc()
        self.m_batch_s.observe(time.perf_counter() - t0)
        for op, id_ in zip(batch, ids, strict=True):
            self.m_ops.inc(kind=op.kind)
            self._done(op, OpResult(id_, "db", now))

    def _one_by_one(self, batch: list[Op]) -> None:
        for op in batch:
            try:
                with self.engine.begin() as conn:
                    id_ = self._apply(conn, op)
            except IntegrityError as exc:
                log.error("dropping %s op %s: %s", op.kind, op.data.get("key", ""), exc.orig)
                self.m_errors.inc()
                self._done(op, OpResult(None, "dropped", time.time()))
                continue
            except (OperationalError, DBAPIError, SQLAlchemyError) as exc:
                self._outage(exc)
                self._to_spool([op])
                continue
            self.m_ops.inc(kind=op.kind)
            self._done(op, OpResult(id_, "db", time.time()))

    def _outage(self, exc: Exception) -> None:
        if self.db_ok:
            log.error("database unavailable (%s); spooling writes to %s", exc, self.spool.path)
        self.db_ok = False
        self.last_error = str(exc).splitlines()[0][:300]
        self.m_errors.inc()
        self._forget_caches()

    def _forget_caches(self) -> None:
        self._flights.clear()
        self._alerts.clear()
        self._vehicles.clear()

    def _to_spool(self, batch: list[Op]) -> None:
        try:
            self.spool.append([op.to_json() for op in batch])
            stored = "spool"
            self.m_spooled.inc(len(batch))
        except OSError as exc:
            log.critical("cannot journal %d ops either (%s): they are lost", len(batch), exc)
            stored = "dropped"
        now = time.time()
        for op in batch:
            self._done(op, OpResult(None, stored, now))

    def _replay_spool(self) -> bool:
        """Apply journaled batches in order; True when the journal is empty afterwards."""
        batches = self.spool.batches()
        if not batches:
            return True
        now = time.monotonic()
        if now < self._next_retry:
            return False
        try:
            with self.engine.begin() as conn:
                for ops in batches:
                    for o in ops:
                        try:
                            with conn.begin_nested():
                                self._apply(conn, Op(o["kind"], o["data"]))
                        except IntegrityError as exc:
                            log.error("journal: dropping %s op %s: %s", o["kind"], o["data"].get("key", ""), exc.orig)
        except (OperationalError, DBAPIError, SQLAlchemyError) as exc:
            self._outage(exc)
            self._next_retry = now + self.settings.retry_s
            return False
        n = sum(len(b) for b in batches)
        self.spool.clear()
        self.db_ok = True
        log.info("database back: %d journaled ops in %d batches written", n, len(batches))
        return True

    def _done(self, op: Op, res: OpResult) -> None:
        if op.on_done is None:
            return
        try:
            op.on_done(res)
        except Exception:  # noqa: BLE001
            log.exception("writer callback for a %s op failed", op.kind)

    # -------------------------------------------------------------- upserts
    def _apply(self, conn: Connection, op: Op) -> int | None:
        fn = getattr(self, f"_op_{op.kind}", None)
        if fn is None:
            raise ValueError(f"unknown writer op {op.kind!r}")
        return fn(conn, dict(op.data))

    def _upsert(self, conn: Connection, table: Table, values: dict[str, Any], keys: tuple[str, ...],
                update_cols: tuple[str, ...]) -> Any:
        """Insert or update on ``keys``; returns the row's ``id`` (None for tables without one)."""
        ins = _dialect_insert(conn, table)
        has_id = "id" in table.c
        upd = {c: values[c] for c in update_cols if c in values}
        if ins is not None:
            stmt = ins.values(**values)
            stmt = (stmt.on_conflict_do_update(index_elements=list(keys), set_={c: stmt.excluded[c] for c in upd})
                    if upd else stmt.on_conflict_do_nothing(index_elements=list(keys)))
            if has_id:
                row = conn.execute(stmt.returning(table.c.id)).first()
                if row is not None:
                    return row[0]
                # DO NOTHING on an existing row returns nothing: look it up
                cond = [table.c[k] == values[k] for k in keys]
                return conn.execute(select(table.c.id).where(*cond)).scalar_one()
            conn.execute(stmt)
            return None
        # portable fallback: select, then update or insert
        cond = [table.c[k] == values[k] for k in keys]
        existing = conn.execute(select(*(table.c[k] for k in (("id",) if has_id else keys))).where(*cond)).first()
        if existing is None:
            res = conn.execute(insert(table).values(**values))
            return res.inserted_primary_key[0] if has_id else None
        if upd:
            conn.execute(update(table).where(*cond).values(**upd))
        return existing[0] if has_id else None

    def _ensure_vehicle(self, conn: Connection, vehicle_id: str, t: float) -> None:
        if vehicle_id in self._vehicles:
            return
        self._upsert(conn, Vehicle.__table__, {"id": vehicle_id, "first_seen": t, "last_seen": t}, ("id",), ())
        self._vehicles.add(vehicle_id)

    def _flight_id(self, conn: Connection, vehicle_id: str, key: str, t: float) -> int:
        fid = self._flights.get((vehicle_id, key))
        if fid is None:
            self._ensure_vehicle(conn, vehicle_id, t)
            fid = self._upsert(conn, Flight.__table__, {"vehicle_id": vehicle_id, "key": key, "started_at": t,
                                                        "last_frame_at": t, "frames": 0}, ("vehicle_id", "key"), ())
            assert fid is not None
            self._flights[(vehicle_id, key)] = fid
        return fid

    def _op_vehicle(self, conn: Connection, d: dict[str, Any]) -> int | None:
        t = float(d.get("last_seen") or time.time())
        values = {"id": d["id"], "first_seen": t, "last_seen": t, "name": d.get("name"),
                  "last_telemetry": d.get("last_telemetry")}
        cols = ["last_seen"] + [c for c in ("name", "last_telemetry") if d.get(c) is not None]
        self._upsert(conn, Vehicle.__table__, values, ("id",), tuple(cols))
        self._vehicles.add(d["id"])
        return None

    def _op_flight(self, conn: Connection, d: dict[str, Any]) -> int | None:
        self._ensure_vehicle(conn, d["vehicle_id"], float(d.get("started_at") or time.time()))
        values = {k: d.get(k) for k in ("vehicle_id", "key", "started_at", "last_frame_at", "frames", "mission",
                                         "camera", "home_lat", "home_lon", "home_alt")}
        values["frames"] = int(values["frames"] or 0)
        cols = ("last_frame_at", "frames") + tuple(c for c in ("mission", "camera", "home_lat", "home_lon", "home_alt")
                                                   if d.get(c) is not None)
        fid = self._upsert(conn, Flight.__table__, values, ("vehicle_id", "key"), cols)
        assert fid is not None
        self._flights[(d["vehicle_id"], d["key"])] = fid
        return fid

    def _op_alert(self, conn: Connection, d: dict[str, Any]) -> int | None:
        flight_key = d.pop("flight_key")
        d.pop("_first", None)
        d["flight_id"] = self._flight_id(conn, d["vehicle_id"], flight_key, float(d["first_seen"]))
        d.setdefault("status", "new")
        d.setdefault("created_at", time.time())
        d.setdefault("updated_at", d["created_at"])
        cols = ALERT_DETECTION_COLUMNS + tuple(c for c in SNAPSHOT_COLUMNS if c in d and d[c] is not None)
        aid = self._upsert(conn, Alert.__table__, d, ("key",), cols)
        assert aid is not None
        self._alerts[d["key"]] = aid
        return aid

    def _alert_id(self, conn: Connection, key: str) -> int | None:
        aid = self._alerts.get(key)
        if aid is None:
            aid = conn.execute(select(Alert.id).where(Alert.key == key)).scalar()
            if aid is not None:
                self._alerts[key] = int(aid)
        return aid

    def _op_observation(self, conn: Connection, d: dict[str, Any]) -> int | None:
        aid = self._alert_id(conn, d.pop("alert_key"))
        if aid is None:
            raise IntegrityError("observation of an unknown alert", None, Exception("no such alert"))
        d["alert_id"] = aid
        self._upsert(conn, AlertObservation.__table__, d, ("alert_id", "seq"), ())
        return None

    def _op_track(self, conn: Connection, d: dict[str, Any]) -> int | None:
        """A patrol-record track point (:mod:`gcs.geo.record`); idempotent on (flight, t)."""
        from gcs.db.geo import TrackPoint

        flight_key = d.pop("flight_key")
        d["flight_id"] = self._flight_id(conn, d.pop("vehicle_id"), flight_key, float(d["t"]))
        self._upsert(conn, TrackPoint.__table__, d, ("flight_id", "t"), ())
        return None

    def _op_link(self, conn: Connection, d: dict[str, Any]) -> int | None:
        flight_key = d.pop("flight_key", None)
        self._ensure_vehicle(conn, d["vehicle_id"], float(d["t"]))
        d["flight_id"] = self._flight_id(conn, d["vehicle_id"], flight_key, float(d["t"])) if flight_key else None
        conn.execute(insert(LinkStat.__table__).values(**d))
        return None
