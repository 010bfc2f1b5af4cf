"""Login rate limiting and the cap on concurrent password hashes.

Every login attempt is counted **before** its password is checked, in one step under one lock
(:meth:`LoginLimiter.begin`): N concurrent guesses cannot all pass a check that none of them has
yet counted. Three counters, each a window of ``login_window_s``:

- **(user, client)** — ``login_max_failures`` (5) failures of one user name from one client
  address (or one trusted device, below) lock that pair out: ``login_lockout_s`` (60 s),
  doubling with every further failure up to ``login_lockout_max_s``. The real user at another
  address is not affected (issue 15 row 15);
- **client** — 4 x that many failures from one address over any names (one client guessing many
  names), same lockout;
- **user, globally** — ``login_user_max_failures`` (50) failures of one user name from anywhere
  (an attacker with many addresses) slow further attempts for that name down instead of locking
  it: ``login_user_backoff_s`` (5 s) between attempts, doubling up to ``login_user_backoff_max_s``
  (5 min). Attempts carrying a valid **device cookie** for that user (set at each successful
  login: OWASP "Slow Down Online Guessing Attacks with Device Cookies") skip this counter and are
  limited per (user, device) instead, so the real user on a known browser is never slowed by an
  attack from elsewhere.

A successful login clears its (user, client) and (user, device) counts. At most
``login_max_concurrent_hashes`` argon2 verifications run at once (:attr:`LoginLimiter.hash_slots`;
each costs ``argon2_memory_kib``): a login that finds no free slot is answered 503 at once,
without hashing, and is not counted as a failure. The state is per process.
"""

from __future__ import annotations

import contextlib
import hashlib
import hmac
import secrets
import threading
import time
from collections import deque
from dataclasses import dataclass

from gcs.auth.settings import AuthSettings

__all__ = ["DEVICE_COOKIE", "LoginLimiter", "LoginTicket"]

DEVICE_COOKIE = "gcs_device"


@dataclass
class LoginTicket:
    """One attempt counted by :meth:`LoginLimiter.begin`: its keys and the timestamp it added."""

    keys: list[str]
    at: float
    user: str


class LoginLimiter:
    """See module doc. Keys are ``"pair:USER|CLIENT"``, ``"dev:USER|DEVICE"``, ``"client:ADDR"``
    and ``"user:NAME"``."""

    def __init__(self, settings: AuthSettings | None = None, clock=time.monotonic):  # noqa: ANN001 - callable
        self.settings = settings or AuthSettings()
        self.clock = clock
        self._fail: dict[str, deque[float]] = {}
        self._lock = threading.Lock()
        self._device_key = secrets.token_bytes(32)  # per process: a restart forgets known devices
        self.hash_slots = threading.BoundedSemaphore(self.settings.login_max_concurrent_hashes)

    # ------------------------------------------------------------- devices
    def device_cookie(self, user: str) -> str:
        """A value for the :data:`DEVICE_COOKIE` of a browser that just logged in as ``user``."""
        nonce = secrets.token_urlsafe(12)
        return f"{nonce}.{self._mac(user, nonce)}"

    def device_id(self, cookie: str | None, user: str) -> str | None:
        """The device nonce when ``cookie`` is a valid device cookie for ``user``, else None."""
        if not cookie or len(cookie) > 128 or "." not in cookie:
            return None
        nonce, _, mac = cookie.partition(".")
        return nonce if hmac.compare_digest(mac, self._mac(user, nonce)) else None

    def _mac(self, user: str, nonce: str) -> str:
        return hmac.new(self._device_key, f"{user}|{nonce}".encode(), hashlib.sha256).hexdigest()[:32]

    # ------------------------------------------------------------ counting
    def _keys(self, user: str, client: str | None, device: str | None) -> list[str]:
        if device is not None:
            return [f"dev:{user}|{device}", f"client:{client}"]
        return [f"pair:{user}|{client}", f"client:{client}", f"user:{user}"]

    def _wait(self, key: str, now: float) -> float:
        s = self.settings
        q = self._fail.get(key)
        if q is None:
            return 0.0
        while q and now - q[0] > s.login_window_s:
            q.popleft()
        if not q:
            self._fail.pop(key, None)
            return 0.0
        if key.startswith("user:"):
            over = len(q) - s.login_user_max_failures
            base, cap = s.login_user_backoff_s, s.login_user_backoff_max_s
        else:
            over = len(q) - (s.login_max_failures * 4 if key.startswith("client:") else s.login_max_failures)
            base, cap = s.login_lockout_s, s.login_lockout_max_s
        if over < 0:
            return 0.0
        return max(0.0, q[-1] + min(base * (2 ** min(over, 30)), cap) - now)

    def begin(self, user: str, client: str | None, device: str | None = None) -> tuple[LoginTicket | None, float]:
        """Check and count one attempt atomically: ``(ticket, 0)``, or ``(None, seconds to wait)``.

        The attempt counts as a failure until :meth:`succeeded` or :meth:`cancel` says otherwise.
        """
        keys = self._keys(user, client, device)
        now = self.clock()
        with self._lock:
            wait = max(self._wait(k, now) for k in keys)
            if wait > 0:
                return None, wait
            if len(self._fail) > 100000:
                self._fail.clear()  # bounded memory under a flood of distinct names
            for k in keys:
                self._fail.setdefault(k, deque(maxlen=1000)).append(now)
        return LoginTicket(keys, now, user), 0.0

    def _unrecord(self, ticket: LoginTicket, keys: list[str]) -> None:
        for k in keys:
            q = self._fail.get(k)
            if q is not None:
                with contextlib.suppress(ValueError):
                    q.remove(ticket.at)
                if not q:
                    self._fail.pop(k, None)

    def cancel(self, ticket: LoginTicket) -> None:
        """The attempt was not made (no hash slot): it does not count."""
        with self._lock:
            self._unrecord(ticket, ticket.keys)

    def succeeded(self, ticket: LoginTicket) -> None:
        """Right password: the (user, client|device) count is cleared; the attempt does not count
        against the client or the user name either."""
        with self._lock:
            self._unrecord(ticket, ticket.keys)
            for k in ticket.keys:
                if k.startswith(("pair:", "dev:")):
                    self._fail.pop(k, None)
