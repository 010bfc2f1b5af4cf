"""Retention of evidence clips, by the snapshot rules (:mod:`gcs.retention`):

- a clip of an **unresolved** (``new``, ``acknowledged``, ``permitted``) or **active** alert is
  never deleted;
- a **closed** alert's clip (``resolved``/``dismissed``, not active) goes with its snapshot: older
  than ``retention.snapshot_days`` (aged by the later of ``last_seen`` and the last status change);
- disk budget ``clips.max_mb`` over ``DATA_DIR/clips``: closed alerts' clips go oldest first; if
  what is left belongs to unresolved alerts, it is kept and a warning is logged;
- rows whose alert is gone (retention deleted it) go with their file; files no row names and
  older than ``retention.orphan_grace_s`` (a crash between writing and recording) are deleted.

:func:`prune_clips` runs on the clip recorder's thread every ``retention.interval_s``.
"""

from __future__ import annotations

import logging
import os
import time
from dataclasses import dataclass
from pathlib import Path

from sqlalchemy import Engine, delete, select
from sqlalchemy.orm import Session

from gcs.config import ClipSettings
from gcs.db.models import Alert, AlertClip
from gcs.retention import DAY, RetentionSettings, _closed_before, walk_files

__all__ = ["ClipPruneReport", "prune_clips"]

log = logging.getLogger(__name__)


@dataclass
class ClipPruneReport:
    deleted: int = 0
    bytes_freed: int = 0
    orphans: int = 0
    total_bytes: int = 0
    over_budget: bool = False


def _unlink(data_dir: Path, rel: str) -> int:
    root = (data_dir / "clips").resolve()
    p = (data_dir / rel).resolve()
    if not p.is_relative_to(root):
        return 0
    try:
        n = p.stat().st_size
        p.unlink()
        return n
    except FileNotFoundError:
        return 0


def _drop(engine: Engine, data_dir: Path, rows: list[tuple[int, str]], rep: ClipPruneReport) -> None:
    with Session(engine) as s, s.begin():
        s.execute(delete(AlertClip).where(AlertClip.id.in_([r[0] for r in rows])))
    for _id, rel in rows:  # after the commit: a row never names a deleted file
        rep.bytes_freed += _unlink(data_dir, rel)
    rep.deleted += len(rows)


def _by_age(engine: Engine, data_dir: Path, cutoff: float, rep: ClipPruneReport) -> None:
    with Session(engine) as s:
        rows = [(int(r[0]), str(r[1])) for r in s.execute(
            select(AlertClip.id, AlertClip.path).join(Alert, Alert.id == AlertClip.alert_id)
            .where(_closed_before(cutoff))).all()]
        gone = [(int(r[0]), str(r[1])) for r in s.execute(
            select(AlertClip.id, AlertClip.path).outerjoin(Alert, Alert.id == AlertClip.alert_id)
            .where(Alert.id.is_(None))).all()]
    if rows or gone:
        _drop(engine, data_dir, rows + gone, rep)


def _orphans(engine: Engine, data_dir: Path, grace_s: float, now: float, rep: ClipPruneReport) -> None:
    with Session(engine) as s:
        named = {os.path.normpath(p) for p in s.execute(select(AlertClip.path)).scalars()}
    for p, st in walk_files(data_dir / "clips"):
        rel = os.path.normpath(os.path.relpath(p, data_dir))
        if rel not in named and now - st.st_mtime >= grace_s:
            rep.orphans += 1
            rep.bytes_freed += _unlink(data_dir, rel)


def _budget(engine: Engine, data_dir: Path, max_mb: float, rep: ClipPruneReport) -> None:
    total = sum(st.st_size for _, st in walk_files(data_dir / "clips"))
    limit = int(max_mb * 1e6)
    while total > limit:
        with Session(engine) as s:
            rows = [(int(r[0]), str(r[1])) for r in s.execute(
                select(AlertClip.id, AlertClip.path).join(Alert, Alert.id == AlertClip.alert_id)
                .where(Alert.status.in_(("resolved", "dismissed")), Alert.active.is_(False))
                .order_by(Alert.last_seen).limit(50)).all()]
        if not rows:
            rep.over_budget = True
            log.warning("clips use %.1f MB > budget %.1f MB, but what is left belongs to unresolved or active "
                        "alerts and is kept", total / 1e6, max_mb)
            break
        before = rep.bytes_freed
        _drop(engine, data_dir, rows, rep)
        total -= rep.bytes_freed - before
    rep.total_bytes = total


def prune_clips(engine: Engine, data_dir: str | Path, retention: RetentionSettings, clips: ClipSettings,
                now: float | None = None) -> ClipPruneReport:
    """One pass of the rules in the module doc; returns what it did."""
    now = time.time() if now is None else float(now)
    data_dir = Path(data_dir)
    rep = ClipPruneReport()
    if retention.snapshot_days is not None:
        _by_age(engine, data_dir, now - retention.snapshot_days * DAY, rep)
    _orphans(engine, data_dir, retention.orphan_grace_s, now, rep)
    if clips.max_mb is not None:
        _budget(engine, data_dir, clips.max_mb, rep)
    if rep.deleted or rep.orphans:
        log.info("clip retention: %d clips, %d orphan files deleted (%.1f MB)", rep.deleted, rep.orphans,
                 rep.bytes_freed / 1e6)
    return rep
