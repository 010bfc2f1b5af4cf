"""Password hashing with argon2id (argon2-cffi) and the account name / password rules."""

from __future__ import annotations

import re

from argon2 import PasswordHasher
from argon2.exceptions import InvalidHashError, VerificationError, VerifyMismatchError

__all__ = ["PasswordPolicyError", "Passwords", "check_password", "normalise_username"]

_USERNAME = re.compile(r"^[a-z0-9][a-z0-9._@-]{0,63}$")
MIN_PASSWORD = 10
MAX_PASSWORD = 1024


class PasswordPolicyError(ValueError):
    """A user name or password that the rules refuse (the message says why)."""


def normalise_username(name: str) -> str:
    """Lower-case, stripped; 1..64 of ``a-z 0-9 . _ @ -`` starting with a letter or digit."""
    n = str(name).strip().lower()
    if not _USERNAME.match(n):
        raise PasswordPolicyError(f"user name {name!r}: 1-64 characters a-z 0-9 . _ @ -, starting with a letter or digit")
    return n


def check_password(password: str, username: str | None = None) -> str:
    """At least 10 characters (at most 1024), not the user name; returns it unchanged."""
    if not isinstance(password, str) or len(password) < MIN_PASSWORD:
        raise PasswordPolicyError(f"password: at least {MIN_PASSWORD} characters")
    if len(password) > MAX_PASSWORD:
        raise PasswordPolicyError(f"password: at most {MAX_PASSWORD} characters")
    if username and password.strip().lower() == username.lower():
        raise PasswordPolicyError("password: must not be the user name")
    return password


class Passwords:
    """argon2id hashing; :meth:`verify` also says when a stored hash should be upgraded."""

    def __init__(self, time_cost: int = 3, memory_kib: int = 65536, parallelism: int = 4):
        self.hasher = PasswordHasher(time_cost=time_cost, memory_cost=memory_kib, parallelism=parallelism)
        # verifying against this when the user does not exist keeps the time of a failed login
        # independent of whether the name exists (no user enumeration by timing)
        self._dummy = self.hasher.hash("not a password of anyone")

    def hash(self, password: str) -> str:
        return self.hasher.hash(password)

    def verify(self, stored: str | None, password: str) -> tuple[bool, bool]:
        """``(ok, needs_rehash)``; a missing or malformed hash is a failure (never an exception)."""
        try:
            self.hasher.verify(stored or self._dummy, password)
        except (VerifyMismatchError, VerificationError, InvalidHashError):
            return False, False
        if stored is None:
            return False, False
        return True, self.hasher.check_needs_rehash(stored)
