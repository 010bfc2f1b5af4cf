"""Pre-shared vehicle keys and the replay window.

Key file (one per vehicle, JSON, mode 0600)::

    {"vehicle_id": "uav1", "key_id": 3735928559, "key": "<64 hex digits = 32 bytes>",
     "created": "2026-12-13T03:40:00Z"}

The aircraft is given its own file (``onboard stream --key-file uav1.key``); the ground
station is given either one such file, a directory of them (``*.key`` / ``*.json``: every
vehicle it accepts), or a keyring file ``{"keys": [<key objects>]}``. ``key_id`` (uint32,
non-zero) selects the key on the wire, so a vehicle's key can be rotated by issuing a new
file with a new id and giving the ground station both while the change rolls out.
Generate with ``python -m onboard.link keygen --vehicle uav1 --out uav1.key``.
"""

from __future__ import annotations

import json
import logging
import os
import secrets
import stat
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path

from onboard.link.protocol import check_vehicle_id

__all__ = [
    "KeyEntry",
    "KeyFileError",
    "Keyring",
    "ReplayWindow",
    "generate_key",
    "load_key_file",
    "load_keyring",
    "write_key_file",
]

log = logging.getLogger(__name__)

KEY_BYTES = 32


class KeyFileError(ValueError):
    """A key file or keyring is missing or malformed (the message names the file)."""


@dataclass(frozen=True)
class KeyEntry:
    """One vehicle's pre-shared key."""

    vehicle_id: str
    key_id: int
    key: bytes = field(repr=False)

    def to_json(self) -> dict[str, object]:
        return {
            "vehicle_id": self.vehicle_id,
            "key_id": self.key_id,
            "key": self.key.hex(),
            "created": datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
        }


def generate_key(vehicle_id: str, key_id: int | None = None) -> KeyEntry:
    """A fresh random 32-byte key with a random non-zero key id."""
    check_vehicle_id(vehicle_id)
    if key_id is None:
        key_id = secrets.randbelow(0xFFFFFFFF) + 1
    if not 0 < key_id <= 0xFFFFFFFF:
        raise ValueError(f"key id must be 1..4294967295, got {key_id}")
    return KeyEntry(vehicle_id, key_id, secrets.token_bytes(KEY_BYTES))


def write_key_file(entry: KeyEntry, path: str | Path, overwrite: bool = False) -> Path:
    """Write ``entry`` as a key file readable by its owner only; refuses to overwrite by default."""
    path = Path(path)
    flags = os.O_WRONLY | os.O_CREAT | (os.O_TRUNC if overwrite else os.O_EXCL)
    try:
        fd = os.open(path, flags, 0o600)
    except FileExistsError as exc:
        raise KeyFileError(f"{path}: already exists (refusing to overwrite a key)") from exc
    with os.fdopen(fd, "w") as f:
        f.write(json.dumps(entry.to_json(), indent=2) + "\n")
    return path


def _entry_from_obj(obj: object, source: str) -> KeyEntry:
    if not isinstance(obj, dict):
        raise KeyFileError(f"{source}: a key must be a JSON object")
    try:
        vid = str(obj["vehicle_id"])
        key_id = int(obj["key_id"])
        key = bytes.fromhex(str(obj["key"]))
        check_vehicle_id(vid)
    except (KeyError, TypeError, ValueError) as exc:
        raise KeyFileError(f"{source}: malformed key ({type(exc).__name__}: {exc})") from exc
    if not 0 < key_id <= 0xFFFFFFFF:
        raise KeyFileError(f"{source}: key_id must be 1..4294967295")
    if len(key) < 16:
        raise KeyFileError(f"{source}: key must be at least 16 bytes (32 recommended), got {len(key)}")
    return KeyEntry(vid, key_id, key)


def _read_json(path: Path) -> object:
    try:
        text = path.read_text()
    except FileNotFoundError as exc:
        raise KeyFileError(f"{path}: key file not found") from exc
    except (OSError, UnicodeDecodeError) as exc:
        raise KeyFileError(f"{path}: cannot read key file ({exc})") from exc
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise KeyFileError(f"{path}: invalid JSON ({exc.msg} at line {exc.lineno})") from exc
    try:
        mode = path.stat().st_mode
        if mode & (stat.S_IRWXG | stat.S_IRWXO):
            log.warning("%s: key file is readable by group/others; chmod 600 it", path)
    except OSError:
        pass
    return data


def load_key_file(path: str | Path) -> KeyEntry:
    """Read one vehicle key file; raises :class:`KeyFileError` naming the file."""
    path = Path(path)
    return _entry_from_obj(_read_json(path), str(path))


class Keyring:
    """The keys a ground station accepts, by key id (several vehicles, rotation)."""

    def __init__(self, entries: list[KeyEntry] | None = None):
        self._by_id: dict[int, KeyEntry] = {}
        for e in entries or []:
            self.add(e)

    def add(self, entry: KeyEntry) -> None:
        old = self._by_id.get(entry.key_id)
        if old is not None and old != entry:
            raise KeyFileError(f"key id {entry.key_id} is used by two different keys ({old.vehicle_id}, {entry.vehicle_id})")
        self._by_id[entry.key_id] = entry

    def get(self, key_id: int) -> KeyEntry | None:
        return self._by_id.get(key_id)

    @property
    def vehicles(self) -> set[str]:
        return {e.vehicle_id for e in self._by_id.values()}

    def __len__(self) -> int:
        return len(self._by_id)

    def __iter__(self):
        return iter(list(self._by_id.values()))


def load_keyring(path: str | Path) -> Keyring:
    """A key file, a ``{"keys": [...]}`` keyring file, or a directory of key files."""
    path = Path(path)
    ring = Keyring()
    if path.is_dir():
        files = sorted(p for p in path.iterdir() if p.suffix in (".key", ".json") and p.is_file())
        if not files:
            raise KeyFileError(f"{path}: no *.key or *.json key files in the directory")
        for p in files:
            ring.add(load_key_file(p))
        return ring
    data = _read_json(path)
    if isinstance(data, dict) and "keys" in data:
        keys = data["keys"]
        if not isinstance(keys, list) or not keys:
            raise KeyFileError(f"{path}: 'keys' must be a non-empty list")
        for i, obj in enumerate(keys):
            ring.add(_entry_from_obj(obj, f"{path}[keys][{i}]"))
        return ring
    ring.add(_entry_from_obj(data, str(path)))
    return ring


class ReplayWindow:
    """Sliding anti-replay window over 64-bit sequence numbers (RFC 4303 style, ``size`` bits).

    :meth:`accept` returns False for a number already seen or older than the window, True
    (and records it) otherwise. Call it only after the datagram was authenticated.
    """

    __slots__ = ("size", "highest", "_bits", "_mask")

    def __init__(self, size: int = 4096):
        self.size = size
        self.highest: int | None = None
        self._bits = 0
        self._mask = (1 << size) - 1

    def check(self, seq: int) -> bool:
        """Would :meth:`accept` take ``seq``? (No state change.)"""
        if self.highest is None or seq > self.highest:
            return True
        off = self.highest - seq
        return off < self.size and not (self._bits >> off) & 1

    def accept(self, seq: int) -> bool:
        if self.highest is None:
            self.highest = seq
            self._bits = 1
            return True
        if seq > self.highest:
            shift = seq - self.highest
            self._bits = ((self._bits << shift) | 1) & self._mask if shift < self.size else 1
            self.highest = seq
            return True
        off = self.highest - seq
        if off >= self.size:
            return False
        bit = 1 << off
        if self._bits & bit:
            return False
        self._bits |= bit
        return True
