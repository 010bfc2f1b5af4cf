"""Vehicle link keys issued and rotated by admins, and the live keyring the receiver checks.

Key files use the link's format (``onboard.link.auth``, docs/protocol.md)::

    {"vehicle_id": "uav1", "key_id": 3735928559, "key": "<64 hex digits>", "created": "..."}

:class:`VehicleKeyStore` keeps the active keys as ``DATA_DIR/vehicle-keys/<vehicle>-<key id>.key``
(directory 0700, files 0600) and moves retired ones to ``DATA_DIR/vehicle-keys/retired/``; the
``vehicle_keys`` table records who issued and retired which key id, and when.

Rotation = issue a new key for the vehicle and schedule the vehicle's older keys for
retirement after ``key_rotation_grace_s`` (both are accepted meanwhile, so the new file can be
installed on the aircraft without an outage), or at once with ``grace_s=0``.

:class:`LiveKeyring` is a :class:`onboard.link.auth.Keyring` whose contents are rebuilt from
the static ``--key-file`` (file, keyring file or directory) and the key directory by
:meth:`LiveKeyring.reload`; the receiver holds the same object, so an issued key is accepted
and a retired key refused from the next datagram on, without a restart. Several GCS processes
sharing one key directory (a volume) pick changes up with :meth:`LiveKeyring.start_watch`, and so
does the running server when ``python -m gcs keys ...`` (another process) writes the directory:
the watcher compares the key files' names and mtimes every :data:`WATCH_INTERVAL_S`, so a key
issued or retired anywhere is accepted or refused within that time, without a restart.

Vehicle ids are those of the link (``onboard.link.protocol.check_vehicle_id``: 1..32 of
``A-Z a-z 0-9 _ . -``, starting with a letter or digit, no ``..``): ``../escape`` or ``a/b`` is
refused with a ValueError (the API answers 422, the CLI one line) before any file is written,
and every key file path is checked to lie inside the key directory.
"""

from __future__ import annotations

import logging
import os
import threading
import time
from pathlib import Path
from typing import Any

from sqlalchemy import Engine, select
from sqlalchemy.orm import Session

from gcs.auth.models import VehicleKey
from onboard.link.auth import KeyEntry, KeyFileError, Keyring, generate_key, load_key_file, load_keyring, write_key_file
from onboard.link.protocol import check_vehicle_id

__all__ = ["WATCH_INTERVAL_S", "LiveKeyring", "VehicleKeyStore"]

log = logging.getLogger(__name__)

WATCH_INTERVAL_S = 1.0  # key-store polling period: issued/retired keys take effect within this (target <= 5 s)


class LiveKeyring(Keyring):
    """A keyring rebuilt from its sources on :meth:`reload` (see module doc)."""

    def __init__(self, static: list[Path] | None = None, key_dir: Path | None = None):
        super().__init__()
        self.static = [Path(p) for p in static or []]
        self.key_dir = Path(key_dir) if key_dir is not None else None
        self._signature: tuple[Any, ...] | None = None
        self._watch: threading.Thread | None = None
        self._stop = threading.Event()
        self.reload()

    def _sig(self) -> tuple[Any, ...]:
        parts: list[Any] = []
        for p in [*self.static, *([self.key_dir] if self.key_dir else [])]:
            try:
                if p.is_dir():
                    parts += sorted((f.name, f.stat().st_mtime_ns) for f in p.iterdir() if f.is_file())
                else:
                    parts.append((str(p), p.stat().st_mtime_ns))
            except OSError:
                parts.append((str(p), None))
        return tuple(parts)

    def reload(self) -> int:
        """Rebuild from the sources; returns the number of keys. Bad files are logged and skipped."""
        new = Keyring()
        for p in self.static:
            try:
                for e in load_keyring(p):
                    new.add(e)
            except KeyFileError as exc:
                log.error("vehicle keys: %s", exc)
        if self.key_dir is not None and self.key_dir.is_dir():
            for f in sorted(self.key_dir.glob("*.key")):
                try:
                    new.add(load_key_file(f))
                except KeyFileError as exc:
                    log.error("vehicle keys: %s", exc)
        self._by_id = new._by_id  # one reference swap: the receiver sees the old or the new set
        self._signature = self._sig()
        return len(self._by_id)

    def start_watch(self, interval_s: float = WATCH_INTERVAL_S) -> None:
        """Reload whenever the key files change (checked every ``interval_s``)."""
        if self._watch is not None:
            return

        def run() -> None:
            while not self._stop.wait(interval_s):
                try:
                    if self._sig() != self._signature:
                        n = self.reload()
                        log.info("vehicle keys changed on disk: %d key(s) now accepted", n)
                except Exception:  # noqa: BLE001 - the watcher must not die
                    log.exception("vehicle key reload failed")

        self._watch = threading.Thread(target=run, name="gcs-keyring-watch", daemon=True)
        self._watch.start()

    def stop_watch(self) -> None:
        self._stop.set()
        if self._watch is not None:
            self._watch.join(timeout=2)
            self._watch = None


class VehicleKeyStore:
    """Issue / rotate / retire vehicle keys under ``key_dir`` (see module doc)."""

    def __init__(self, key_dir: str | Path, engine: Engine | None = None, grace_s: float = 3600.0,
                 keyring: LiveKeyring | None = None):
        self.dir = Path(key_dir)
        self.engine = engine
        self.grace_s = grace_s
        self.keyring = keyring

    def _ensure_dir(self) -> None:
        self.dir.mkdir(parents=True, exist_ok=True)
        (self.dir / "retired").mkdir(exist_ok=True)
        os.chmod(self.dir, 0o700)

    def _file(self, e: KeyEntry) -> Path:
        check_vehicle_id(e.vehicle_id)
        path = self.dir / f"{e.vehicle_id}-{e.key_id:08x}.key"
        if path.resolve().parent != self.dir.resolve():
            raise ValueError(f"vehicle id {e.vehicle_id!r} would leave the key directory")
        return path

    def _reload(self) -> None:
        if self.keyring is not None:
            self.keyring.reload()

    def issue(self, vehicle_id: str, by: str = "system", note: str | None = None) -> KeyEntry:
        """A new key for ``vehicle_id`` (accepted at once); the caller hands the file to the aircraft.

        Raises ValueError for a vehicle id outside the safe set (nothing is written).
        """
        check_vehicle_id(vehicle_id)
        self._ensure_dir()
        existing = {r["key_id"] for r in self.list(include_retired=True)}
        entry = generate_key(vehicle_id)
        while entry.key_id in existing:
            entry = generate_key(vehicle_id)
        path = write_key_file(entry, self._file(entry))
        if self.engine is not None:
            with Session(self.engine) as s, s.begin():
                s.add(VehicleKey(key_id=entry.key_id, vehicle_id=entry.vehicle_id, file=path.name,
                                 created_at=time.time(), created_by=by, note=note))
        self._reload()
        log.info("vehicle key %08x issued for %s by %s", entry.key_id, vehicle_id, by)
        return entry

    def rotate(self, vehicle_id: str, by: str = "system", grace_s: float | None = None) -> tuple[KeyEntry, list[int]]:
        """Issue a new key; the vehicle's older active keys retire after ``grace_s``.

        Returns the new key and the key ids scheduled for retirement.
        """
        check_vehicle_id(vehicle_id)
        grace = self.grace_s if grace_s is None else float(grace_s)
        old = [r["key_id"] for r in self.list() if r["vehicle_id"] == vehicle_id]
        entry = self.issue(vehicle_id, by=by, note="rotation")
        if grace <= 0:
            for k in old:
                self.retire(k, by=by)
        elif self.engine is not None:
            with Session(self.engine) as s, s.begin():
                for row in s.execute(select(VehicleKey).where(VehicleKey.key_id.in_(old))).scalars():
                    row.retire_at = time.time() + grace
        return entry, old

    def retire(self, key_id: int, by: str = "system") -> bool:
        """Stop accepting ``key_id`` (its file moves to ``retired/``); False when unknown."""
        found = False
        for f in list(self.dir.glob("*.key")) if self.dir.is_dir() else []:
            try:
                e = load_key_file(f)
            except KeyFileError:
                continue
            if e.key_id == key_id:
                self._ensure_dir()
                f.replace(self.dir / "retired" / f.name)
                found = True
        if self.engine is not None:
            with Session(self.engine) as s, s.begin():
                row = s.execute(select(VehicleKey).where(VehicleKey.key_id == key_id)).scalar()
                if row is not None and row.retired_at is None:
                    row.retired_at = time.time()
                    row.retired_by = by
                    found = True
        if found:
            self._reload()
            log.info("vehicle key %08x retired by %s", key_id, by)
        return found

    def retire_due(self, now: float | None = None) -> list[int]:
        """Retire keys whose scheduled retirement has come (call periodically)."""
        if self.engine is None:
            return []
        now = time.time() if now is None else now
        with Session(self.engine) as s:
            due = [int(k) for k in s.execute(select(VehicleKey.key_id).where(
                VehicleKey.retire_at.is_not(None), VehicleKey.retire_at <= now,
                VehicleKey.retired_at.is_(None))).scalars()]
        for k in due:
            self.retire(k, by="system:rotation")
        return due

    def list(self, include_retired: bool = False) -> list[dict[str, Any]]:
        """Keys without their material: ``key_id``, ``vehicle_id``, ``active``, times, who."""
        out: dict[int, dict[str, Any]] = {}
        if self.dir.is_dir():
            for f in sorted(self.dir.glob("*.key")):
                try:
                    e = load_key_file(f)
                except KeyFileError:
                    continue
                out[e.key_id] = {"key_id": e.key_id, "vehicle_id": e.vehicle_id, "active": True, "file": f.name,
                                 "created_at": f.stat().st_mtime, "created_by": None, "retire_at": None,
                                 "retired_at": None, "retired_by": None}
        if self.engine is not None:
            with Session(self.engine) as s:
                for r in s.execute(select(VehicleKey).order_by(VehicleKey.id)).scalars():
                    d = out.setdefault(r.key_id, {"key_id": r.key_id, "vehicle_id": r.vehicle_id, "active": False,
                                                  "file": r.file})
                    d.update(created_at=r.created_at, created_by=r.created_by, retire_at=r.retire_at,
                             retired_at=r.retired_at, retired_by=r.retired_by)
                    if r.retired_at is not None:
                        d["active"] = False
        rows = sorted(out.values(), key=lambda d: (d["vehicle_id"], d.get("created_at") or 0))
        return rows if include_retired else [d for d in rows if d["active"]]
