"""Rate control of the sender: a token bucket for the bandwidth cap, a frame-rate limiter, and
the JPEG quality controller that keeps a frame's images within its share of the cap."""

from __future__ import annotations

import time

__all__ = ["FrameRateLimiter", "QualityController", "TokenBucket"]


class TokenBucket:
    """Byte budget refilled at ``rate`` bytes/s, holding at most ``burst`` bytes.

    :meth:`consume` always succeeds and returns how long the caller should sleep to stay
    within the rate (the debt model: send, then pay back), so pacing costs one sleep per
    burst rather than one per datagram.
    """

    def __init__(self, rate: float, burst: float | None = None):
        self._tokens = 0.0
        self._last = time.monotonic()
        self.rate = 0.0
        self.burst = 0.0
        self.set_rate(rate, burst)
        self._tokens = self.burst

    def set_rate(self, rate: float, burst: float | None = None) -> None:
        self._refill()
        self.rate = max(1.0, float(rate))
        self.burst = float(burst) if burst is not None else max(4 * 1200.0, self.rate * 0.02)
        self._tokens = min(self._tokens, self.burst)

    def _refill(self) -> None:
        now = time.monotonic()
        self._tokens = min(self.burst, self._tokens + (now - self._last) * self.rate)
        self._last = now

    def consume(self, n: int) -> float:
        """Take ``n`` bytes; returns the seconds to sleep before the next send (0 if in budget)."""
        self._refill()
        self._tokens -= n
        return 0.0 if self._tokens >= 0 else -self._tokens / self.rate

    def debt_seconds(self) -> float:
        self._refill()
        return 0.0 if self._tokens >= 0 else -self._tokens / self.rate


class FrameRateLimiter:
    """At most ``fps`` image frames per second on average, tolerant of capture jitter."""

    def __init__(self, fps: float):
        self.fps = fps
        self._credit = 1.0
        self._last = time.monotonic()

    def set_fps(self, fps: float) -> None:
        self.fps = fps

    def take(self) -> bool:
        now = time.monotonic()
        self._credit = min(2.0, self._credit + (now - self._last) * self.fps)
        self._last = now
        if self._credit >= 1.0 - 0.15:  # 15 % jitter allowance, paid back by the next frame
            self._credit -= 1.0
            return True
        return False


class QualityController:
    """JPEG quality that makes a frame's bundle fit ``budget`` bytes (multiplicative steps).

    After each frame: above budget -> lower the quality in proportion to the excess; well
    under it (< 80 %) -> raise it by 2. Bounded to ``[q_min, q_max]``.
    """

    def __init__(self, start: int = 80, q_min: int = 30, q_max: int = 90):
        self.q_min, self.q_max = q_min, q_max
        self.quality = int(min(q_max, max(q_min, start)))

    def update(self, frame_bytes: int, budget: float) -> int:
        if budget <= 0:
            return self.quality
        ratio = frame_bytes / budget
        if ratio > 1.02:
            self.quality -= int(min(20, max(2, round(12 * (ratio - 1)))))
        elif ratio < 0.8:
            self.quality += 2
        self.quality = int(min(self.q_max, max(self.q_min, self.quality)))
        return self.quality
