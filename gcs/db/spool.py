"""Write-ahead journal for database outages: batches that cannot be committed are appended here
(one JSON line per batch, fsync'ed) and replayed, in order, when the database is back.

Every operation is an idempotent upsert on a natural key (see :mod:`gcs.db.models`), so a batch
replayed twice (crash between commit and journal truncation) creates no duplicate.
"""

from __future__ import annotations

import json
import logging
import os
import threading
from pathlib import Path
from typing import Any

__all__ = ["Spool", "spool_dir"]


def spool_dir(data_dir: str | Path) -> Path:
    """``DATA_DIR/spool``: where every on-disk journal of the station lives (alerts, audit rows)."""
    return Path(data_dir) / "spool"

log = logging.getLogger(__name__)


class Spool:
    """Append-only journal ``DIR/journal.jsonl`` of pending operation batches."""

    def __init__(self, directory: str | Path):
        self.dir = Path(directory)
        self.path = self.dir / "journal.jsonl"
        self._lock = threading.Lock()

    def append(self, ops: list[dict[str, Any]]) -> None:
        """Durably append one batch (raises OSError when the disk refuses)."""
        line = json.dumps(ops, separators=(",", ":"), default=str) + "\n"
        with self._lock:
            self.dir.mkdir(parents=True, exist_ok=True)
            with open(self.path, "a", encoding="utf-8") as f:
                f.write(line)
                f.flush()
                os.fsync(f.fileno())

    def batches(self) -> list[list[dict[str, Any]]]:
        """All pending batches in order; a torn last line (crash mid-write) is skipped."""
        with self._lock:
            if not self.path.is_file():
                return []
            out = []
            for lineno, line in enumerate(self.path.read_text(encoding="utf-8").splitlines(), 1):
                if not line.strip():
                    continue
                try:
                    out.append(json.loads(line))
                except json.JSONDecodeError:
                    log.error("%s:%d: torn journal line skipped", self.path, lineno)
            return out

    def pending(self) -> int:
        with self._lock:
            if not self.path.is_file():
                return 0
            with open(self.path, encoding="utf-8") as f:
                return sum(1 for line in f if line.strip())

    def clear(self) -> None:
        with self._lock:
            if self.path.is_file():
                self.path.unlink()
