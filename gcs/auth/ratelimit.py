"""Login rate limiting: failed logins per user name and per client address.

After ``login_max_failures`` failures within ``login_window_s`` (per user name; four times as
many per client address, so one client guessing many names is stopped too), further attempts
are refused with 429 and ``Retry-After`` for ``login_lockout_s``, doubling with each further
failure up to ``login_lockout_max_s``. A successful login clears the user name's count.
The state is per process (each GCS process limits its own logins).
"""

from __future__ import annotations

import math
import threading
import time
from collections import deque

from gcs.auth.settings import AuthSettings

__all__ = ["LoginLimiter"]


class LoginLimiter:
    """See module doc. Keys are ``"user:NAME"`` and ``"client:ADDR"``."""

    def __init__(self, settings: AuthSettings | None = None, clock=time.monotonic):  # noqa: ANN001 - callable
        self.settings = settings or AuthSettings()
        self.clock = clock
        self._fail: dict[str, deque[float]] = {}
        self._lock = threading.Lock()

    def _limit(self, key: str) -> int:
        n = self.settings.login_max_failures
        return n * 4 if key.startswith("client:") else n

    def _prune(self, key: str, now: float) -> deque[float]:
        q = self._fail.get(key)
        if q is None:
            return deque()
        while q and now - q[0] > self.settings.login_window_s:
            q.popleft()
        if not q:
            self._fail.pop(key, None)
        return q

    def retry_after(self, keys: list[str]) -> float:
        """Seconds until an attempt for ``keys`` is allowed (0 = now)."""
        s = self.settings
        now = self.clock()
        wait = 0.0
        with self._lock:
            for key in keys:
                q = self._prune(key, now)
                over = len(q) - self._limit(key)
                if over >= 0:
                    lock = min(s.login_lockout_s * (2 ** min(over, 30)), s.login_lockout_max_s)
                    wait = max(wait, q[-1] + lock - now)
        return max(0.0, wait)

    def retry_after_header(self, keys: list[str]) -> str:
        return str(max(1, math.ceil(self.retry_after(keys))))

    def failure(self, keys: list[str]) -> None:
        now = self.clock()
        with self._lock:
            if len(self._fail) > 100000:
                self._fail.clear()  # bounded memory under a flood of distinct names
            for key in keys:
                q = self._fail.setdefault(key, deque(maxlen=1000))
                q.append(now)

    def success(self, keys: list[str]) -> None:
        with self._lock:
            for key in keys:
                if key.startswith("user:"):
                    self._fail.pop(key, None)
