"""MAVLink2 message signing keys (shared by the companion client and the simulated autopilot)."""

from __future__ import annotations

import hashlib
from pathlib import Path

__all__ = ["SigningKeyError", "load_signing_key"]


class SigningKeyError(ValueError):
    """The signing key file is missing or unusable."""


def load_signing_key(path: str | Path) -> bytes:
    """Read a 32-byte MAVLink2 signing key from ``path``.

    The file holds either 64 hexadecimal characters (the key itself) or a passphrase, which
    is hashed with SHA-256 exactly as MAVProxy's ``signing setup PASSPHRASE`` and
    Mission Planner do, so the same passphrase file works on both ends.
    """
    p = Path(path)
    try:
        raw = p.read_bytes()
    except OSError as exc:
        raise SigningKeyError(f"{p}: cannot read signing key ({exc.strerror or exc})") from exc
    text = raw.strip()
    if len(raw) == 32 and not text.isascii():
        return raw
    if not text:
        raise SigningKeyError(f"{p}: signing key file is empty")
    try:
        s = text.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise SigningKeyError(f"{p}: signing key must be 64 hex characters or a text passphrase") from exc
    if len(s) == 64:
        try:
            return bytes.fromhex(s)
        except ValueError:
            pass
    return hashlib.sha256(s.encode("utf-8")).digest()
