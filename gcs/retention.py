"""Retention of snapshots, observations and link statistics: by age (days) and by disk budget.

What may go, and what never does:

- an alert that is **unresolved** (status ``new`` or ``acknowledged``) or still **active** (in
  view) is never touched: not its row, not its sampled observations, not its snapshot files;
- a **closed** alert (``resolved`` or ``dismissed``, not active) is aged by the later of its
  ``last_seen`` and its last status change. Older than ``snapshot_days``: its snapshot and
  thumbnail files are deleted and their paths cleared (the alert itself stays: the REST API then
  answers 404 for its images). Older than ``observation_days``: its sampled observations are
  deleted. Older than ``closed_alert_days`` (off by default): the alert row itself is deleted,
  with its observations, status changes and files;
- link statistics rows older than ``link_stats_days`` are deleted;
- patrol-record track points (``track_points``, issue #16) older than ``track_days`` are deleted
  (their flight's alerts and its row stay; coverage of that flight then shrinks accordingly);
- audit trail rows (``audit_log``) older than ``audit_days`` (default 400 days: a year of
  accountability plus a margin) are deleted, so the trail cannot grow without bound;
- disk budget: when the files under ``DATA_DIR/snapshots`` exceed ``max_snapshot_mb``, the
  snapshots of closed alerts are deleted oldest first until the total is under the budget. If
  the unresolved alerts alone exceed it, nothing of theirs is deleted: a warning is logged and
  ``gcs_retention_over_budget`` is 1;
- snapshot files that no alert row names (an interrupted write) are deleted after
  ``orphan_grace_s`` — but never while the database writer's journal holds unwritten
  operations, because those may name files whose rows are not in the database yet.

:class:`RetentionJob` runs :meth:`RetentionJob.run_once` every ``interval_s`` on its own thread
and exports Prometheus metrics (``gcs_retention_*``) on the ground station's registry.
"""

from __future__ import annotations

import contextlib
import logging
import os
import threading
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from pydantic import BaseModel, Field
from sqlalchemy import Engine, and_, delete, or_, select, update
from sqlalchemy.orm import Session

from gcs.db.models import Alert, AlertObservation, AlertStatusChange, AuditEntry, LinkStat
from gcs.metrics import Registry

__all__ = ["RetentionJob", "RetentionReport", "RetentionSettings", "run_retention"]

log = logging.getLogger(__name__)

CLOSED = ("resolved", "dismissed")
DAY = 86400.0


class RetentionSettings(BaseModel):
    """Retention policy (``GCSSettings.retention``; environment ``GCS_RETENTION__*``)."""

    model_config = {"extra": "forbid"}

    enabled: bool = True
    interval_s: float = Field(3600.0, ge=1.0, description="period of the retention job, s")
    snapshot_days: float | None = Field(30.0, gt=0, description="closed alerts' snapshots kept this long (None = forever)")
    observation_days: float | None = Field(30.0, gt=0, description="closed alerts' sampled observations kept this long")
    link_stats_days: float | None = Field(30.0, gt=0, description="link statistics rows kept this long")
    track_days: float | None = Field(400.0, gt=0, description="flights' track points (patrol record) kept this "
                                     "long: a year of daily patrols to compare (None = forever)")
    closed_alert_days: float | None = Field(None, gt=0, description="closed alerts themselves deleted after (None = never)")
    audit_days: float | None = Field(400.0, gt=0, description="audit trail rows kept this long (None = forever)")
    max_snapshot_mb: float | None = Field(None, gt=0, description="disk budget of DATA_DIR/snapshots, MB (None = none)")
    orphan_grace_s: float = Field(86400.0, ge=0, description="unreferenced snapshot files older than this are deleted")
    batch: int = Field(500, ge=1, le=100000, description="rows per transaction")


@dataclass
class RetentionReport:
    """What one run did."""

    started_at: float = 0.0
    seconds: float = 0.0
    snapshots_deleted: int = 0
    snapshot_bytes_freed: int = 0
    observations_deleted: int = 0
    link_stats_deleted: int = 0
    track_points_deleted: int = 0
    audit_deleted: int = 0
    alerts_deleted: int = 0
    orphans_deleted: int = 0
    snapshot_bytes: int = 0
    protected_bytes: int = 0
    over_budget: bool = False
    orphan_sweep_skipped: bool = False
    errors: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def _closed_before(cutoff: float):  # noqa: ANN202 - SQL expression
    # portable "greatest": both conditions instead of max() (SQLite's max(a,b) is PostgreSQL's greatest)
    return and_(Alert.status.in_(CLOSED), Alert.active.is_(False), Alert.last_seen < cutoff,
                or_(Alert.status_at.is_(None), Alert.status_at < cutoff))


def _file_size(p: Path) -> int:
    try:
        return p.stat().st_size
    except OSError:
        return 0


def _unlink(p: Path) -> int:
    """Delete ``p``; its size, 0 when it was not there."""
    try:
        n = p.stat().st_size
        p.unlink()
        return n
    except FileNotFoundError:
        return 0


def walk_files(root: Path) -> list[tuple[Path, os.stat_result]]:
    """Every file under ``root`` with its ``stat`` (none when ``root`` is not a directory)."""
    out: list[tuple[Path, os.stat_result]] = []
    if not root.is_dir():
        return out
    for dirpath, _dirs, files in os.walk(root):
        for f in files:
            p = Path(dirpath) / f
            try:
                out.append((p, p.stat()))
            except OSError:
                continue
    return out


class RetentionJob:
    """Periodic retention (module doc). ``start()`` / ``stop()``; :meth:`run_once` any time."""

    def __init__(self, engine: Engine, data_dir: str | Path, settings: RetentionSettings | None = None,
                 metrics: Registry | None = None, spool_pending: Callable[[], int] | None = None):
        self.engine = engine
        self.data_dir = Path(data_dir)
        self.settings = settings or RetentionSettings()
        self.spool_pending = spool_pending
        self.last: RetentionReport | None = None
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        m = metrics or Registry()
        self.m_runs = m.counter("gcs_retention_runs_total", "retention runs, by outcome")
        self.m_deleted = m.counter("gcs_retention_deleted_total", "items deleted by retention, by kind")
        self.m_freed = m.counter("gcs_retention_freed_bytes_total", "snapshot bytes deleted by retention")
        self.m_seconds = m.histogram("gcs_retention_seconds", "duration of a retention run, s",
                                     (0.01, 0.05, 0.1, 0.5, 1, 5, 10, 60))
        self.m_bytes = m.gauge("gcs_retention_snapshot_bytes", "bytes under DATA_DIR/snapshots after the last run")
        self.m_protected = m.gauge("gcs_retention_protected_bytes",
                                   "snapshot bytes of unresolved or active alerts (never deleted)")
        self.m_over = m.gauge("gcs_retention_over_budget", "1 when unresolved alerts alone exceed the disk budget")
        self.m_last = m.gauge("gcs_retention_last_run_timestamp_seconds", "Unix time of the last retention run")

    @property
    def snapshot_dir(self) -> Path:
        return self.data_dir / "snapshots"

    # ------------------------------------------------------------- control
    def start(self) -> None:
        if self._thread is not None or not self.settings.enabled:
            return
        self._stop.clear()

        def run() -> None:
            while not self._stop.wait(min(self.settings.interval_s, 5.0) if self.last is None else
                                      self.settings.interval_s):
                try:
                    self.run_once()
                except Exception:  # noqa: BLE001 - the job must not die
                    log.exception("retention run failed")

        self._thread = threading.Thread(target=run, name="gcs-retention", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=10)
            self._thread = None

    def update_settings(self, changes: dict[str, Any]) -> RetentionSettings:
        """Apply (validated) changes; raises ValueError (pydantic) for bad ones."""
        self.settings = RetentionSettings.model_validate({**self.settings.model_dump(), **changes})
        return self.settings

    def last_report_dict(self) -> dict[str, Any] | None:
        return None if self.last is None else self.last.to_dict()

    # ----------------------------------------------------------------- run
    def run_once(self, now: float | None = None) -> RetentionReport:
        """One pass over everything the policy covers; returns (and keeps) its report."""
        with self._lock:
            t0 = time.perf_counter()
            now = time.time() if now is None else float(now)
            s = self.settings
            rep = RetentionReport(started_at=now)
            steps: list[tuple[str, Callable[[], None]]] = []
            if s.closed_alert_days is not None:
                steps.append(("alerts", lambda: self._delete_alerts(now - s.closed_alert_days * DAY, rep)))
            if s.snapshot_days is not None:
                steps.append(("snapshots", lambda: self._snapshots_by_age(now - s.snapshot_days * DAY, rep)))
            if s.observation_days is not None:
                steps.append(("observations", lambda: self._observations(now - s.observation_days * DAY, rep)))
            if s.link_stats_days is not None:
                steps.append(("link_stats", lambda: self._link_stats(now - s.link_stats_days * DAY, rep)))
            if s.track_days is not None:
                steps.append(("track_points", lambda: self._track_points(now - s.track_days * DAY, rep)))
            if s.audit_days is not None:
                steps.append(("audit", lambda: self._audit(now - s.audit_days * DAY, rep)))
            steps.append(("orphans", lambda: self._orphans(now, rep)))
            steps.append(("budget", lambda: self._budget(rep)))
            steps.append(("optimize", self._optimize))
            for name, fn in steps:
                try:
                    fn()
                except Exception as exc:  # noqa: BLE001 - one failing step does not stop the others
                    log.error("retention step %s failed: %s", name, exc)
                    rep.errors.append(f"{name}: {str(exc).splitlines()[0][:300]}")
            rep.seconds = time.perf_counter() - t0
            self.last = rep
            self.m_runs.inc(outcome="error" if rep.errors else "ok")
            for kind, n in (("snapshot", rep.snapshots_deleted), ("observation", rep.observations_deleted),
                            ("link_stat", rep.link_stats_deleted), ("audit_row", rep.audit_deleted),
                            ("alert", rep.alerts_deleted), ("track_point", rep.track_points_deleted),
                            ("orphan_file", rep.orphans_deleted)):
                if n:
                    self.m_deleted.inc(n, kind=kind)
            if rep.snapshot_bytes_freed:
                self.m_freed.inc(rep.snapshot_bytes_freed)
            self.m_seconds.observe(rep.seconds)
            self.m_bytes.set(float(rep.snapshot_bytes))
            self.m_protected.set(float(rep.protected_bytes))
            self.m_over.set(1.0 if rep.over_budget else 0.0)
            self.m_last.set(now)
            if any((rep.snapshots_deleted, rep.observations_deleted, rep.link_stats_deleted, rep.audit_deleted,
                    rep.alerts_deleted, rep.orphans_deleted)):
                log.info("retention: %d snapshots (%.1f MB), %d observations, %d link stats, %d audit rows, "
                         "%d alerts, %d orphan files deleted in %.2f s", rep.snapshots_deleted,
                         rep.snapshot_bytes_freed / 1e6, rep.observations_deleted, rep.link_stats_deleted,
                         rep.audit_deleted, rep.alerts_deleted, rep.orphans_deleted, rep.seconds)
            return rep

    # --------------------------------------------------------------- steps
    def _optimize(self) -> None:
        """SQLite: refresh the planner's statistics where useful (``PRAGMA optimize``, cheap);
        PostgreSQL's autovacuum does this by itself."""
        if self.engine.dialect.name == "sqlite":
            with self.engine.connect() as c:
                c.exec_driver_sql("PRAGMA optimize")

    def _drop_files(self, rows: list[tuple[int, str | None, str | None]], rep: RetentionReport) -> None:
        root = self.data_dir.resolve()
        for _id, snap, thumb in rows:
            for rel in (snap, thumb):
                if not rel:
                    continue
                p = (root / rel).resolve()
                if p.is_relative_to(root):
                    rep.snapshot_bytes_freed += _unlink(p)

    def _clear_snapshots(self, s: Session, ids: list[int]) -> None:
        s.execute(update(Alert).where(Alert.id.in_(ids), Alert.status.in_(CLOSED), Alert.active.is_(False))
                  .values(snapshot_path=None, thumbnail_path=None))

    def _snapshots_by_age(self, cutoff: float, rep: RetentionReport) -> None:
        while True:
            with Session(self.engine) as s, s.begin():
                rows = [tuple(r) for r in s.execute(
                    select(Alert.id, Alert.snapshot_path, Alert.thumbnail_path)
                    .where(_closed_before(cutoff),
                           or_(Alert.snapshot_path.is_not(None), Alert.thumbnail_path.is_not(None)))
                    .order_by(Alert.last_seen).limit(self.settings.batch)).all()]
                if not rows:
                    return
                self._clear_snapshots(s, [r[0] for r in rows])
            self._drop_files(rows, rep)  # after the commit: a row never names a deleted file
            rep.snapshots_deleted += len(rows)

    def _observations(self, cutoff: float, rep: RetentionReport) -> None:
        while True:
            with Session(self.engine) as s, s.begin():
                ids = list(s.execute(
                    select(AlertObservation.id).join(Alert, Alert.id == AlertObservation.alert_id)
                    .where(_closed_before(cutoff), AlertObservation.t < cutoff)
                    .limit(self.settings.batch)).scalars())
                if not ids:
                    return
                s.execute(delete(AlertObservation).where(AlertObservation.id.in_(ids)))
            rep.observations_deleted += len(ids)

    def _link_stats(self, cutoff: float, rep: RetentionReport) -> None:
        rep.link_stats_deleted += self._delete_rows_before(LinkStat, cutoff)

    def _delete_rows_before(self, model: Any, cutoff: float) -> int:
        """Delete rows of ``model`` whose ``t`` < ``cutoff``, ``batch`` per transaction; the count."""
        n = 0
        while True:
            with Session(self.engine) as s, s.begin():
                ids = list(s.execute(select(model.id).where(model.t < cutoff).limit(self.settings.batch)).scalars())
                if not ids:
                    return n
                s.execute(delete(model).where(model.id.in_(ids)))
            n += len(ids)

    def _track_points(self, cutoff: float, rep: RetentionReport) -> None:
        from gcs.db.geo import TrackPoint

        rep.track_points_deleted += self._delete_rows_before(TrackPoint, cutoff)

    def _audit(self, cutoff: float, rep: RetentionReport) -> None:
        while True:
            with Session(self.engine) as s, s.begin():
                ids = list(s.execute(select(AuditEntry.id).where(AuditEntry.at < cutoff)
                                     .limit(self.settings.batch)).scalars())
                if not ids:
                    return
                s.execute(delete(AuditEntry).where(AuditEntry.id.in_(ids)))
            rep.audit_deleted += len(ids)

    def _delete_alerts(self, cutoff: float, rep: RetentionReport) -> None:
        while True:
            with Session(self.engine) as s, s.begin():
                rows = [tuple(r) for r in s.execute(
                    select(Alert.id, Alert.snapshot_path, Alert.thumbnail_path)
                    .where(_closed_before(cutoff)).order_by(Alert.last_seen).limit(self.settings.batch)).all()]
                if not rows:
                    return
                ids = [r[0] for r in rows]
                s.execute(delete(AlertObservation).where(AlertObservation.alert_id.in_(ids)))
                s.execute(delete(AlertStatusChange).where(AlertStatusChange.alert_id.in_(ids)))
                s.execute(delete(Alert).where(Alert.id.in_(ids), Alert.status.in_(CLOSED), Alert.active.is_(False)))
            self._drop_files(rows, rep)
            rep.alerts_deleted += len(rows)

    def _referenced(self) -> tuple[set[str], int]:
        """Paths named by alert rows, and the bytes of the protected (unresolved/active) ones."""
        refs: set[str] = set()
        protected = 0
        root = self.data_dir
        with Session(self.engine) as s:
            for snap, thumb, status, active in s.execute(
                    select(Alert.snapshot_path, Alert.thumbnail_path, Alert.status, Alert.active)
                    .where(or_(Alert.snapshot_path.is_not(None), Alert.thumbnail_path.is_not(None)))):
                for rel in (snap, thumb):
                    if rel:
                        refs.add(os.path.normpath(rel))
                        if status not in CLOSED or active:
                            protected += _file_size(root / rel)
        return refs, protected

    def _walk(self) -> list[tuple[Path, os.stat_result]]:
        return walk_files(self.snapshot_dir)

    def _orphans(self, now: float, rep: RetentionReport) -> None:
        pending = self.spool_pending() if self.spool_pending is not None else 0
        if pending:
            rep.orphan_sweep_skipped = True
            return
        refs, _ = self._referenced()
        grace = self.settings.orphan_grace_s
        for p, st in self._walk():
            rel = os.path.normpath(os.path.relpath(p, self.data_dir))
            if rel in refs or now - st.st_mtime < grace:
                continue
            rep.orphans_deleted += 1
            rep.snapshot_bytes_freed += _unlink(p)
        for dirpath, _dirs, _files in os.walk(self.snapshot_dir, topdown=False):
            if Path(dirpath) != self.snapshot_dir and not os.listdir(dirpath):
                with contextlib.suppress(OSError):
                    os.rmdir(dirpath)

    def _budget(self, rep: RetentionReport) -> None:
        total = sum(st.st_size for _, st in self._walk())
        refs, protected = self._referenced()
        rep.protected_bytes = protected
        budget = self.settings.max_snapshot_mb
        if budget is not None and total > budget * 1e6:
            limit = int(budget * 1e6)
            while total > limit:
                with Session(self.engine) as s, s.begin():
                    rows = [tuple(r) for r in s.execute(
                        select(Alert.id, Alert.snapshot_path, Alert.thumbnail_path)
                        .where(Alert.status.in_(CLOSED), Alert.active.is_(False),
                               or_(Alert.snapshot_path.is_not(None), Alert.thumbnail_path.is_not(None)))
                        .order_by(Alert.last_seen).limit(50)).all()]
                    if not rows:
                        break
                    self._clear_snapshots(s, [r[0] for r in rows])
                before = rep.snapshot_bytes_freed
                self._drop_files(rows, rep)
                total -= rep.snapshot_bytes_freed - before
                rep.snapshots_deleted += len(rows)
            if total > limit:
                rep.over_budget = True
                log.warning("retention: snapshots use %.1f MB > budget %.1f MB, but what is left belongs to "
                            "unresolved or active alerts (%.1f MB) and is kept", total / 1e6, budget, protected / 1e6)
        rep.snapshot_bytes = total


def run_retention(engine: Engine, data_dir: str | Path, settings: RetentionSettings | None = None,
                  now: float | None = None) -> RetentionReport:
    """One retention pass without a job (CLI, tests)."""
    return RetentionJob(engine, data_dir, settings).run_once(now)
