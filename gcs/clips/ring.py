"""A bounded ring of one vehicle's recent frames, for evidence clips (:mod:`gcs.clips`).

Each entry keeps the colour image as the aircraft sent it: the JPEG bytes of the link
(``ReceivedFrame.rgb_jpeg``), so the frame path pays no encoding and a frame costs its
compressed size (10-60 kB at 640x480) instead of 0.9 MB decoded. A frame that arrives without
its bytes (a replay, a test, an older receiver) is kept as the decoded array itself, by
reference (no copy): the receiver decodes a new array per frame and nothing writes into it.

The bound is in bytes (``clips.buffer_mb``), the oldest frames go first; entries older than
``span_s`` (sensor seconds behind the newest) go too, since no clip can start that early.
"""

from __future__ import annotations

import collections
import threading
from dataclasses import dataclass

import numpy as np

__all__ = ["ClipFrame", "FrameRing"]


@dataclass(frozen=True)
class ClipFrame:
    """One colour frame: ``t`` aircraft sensor time, s; ``jpeg`` bytes or ``image`` BGR uint8."""

    t: float
    index: int
    jpeg: bytes | None = None
    image: np.ndarray | None = None

    @property
    def nbytes(self) -> int:
        if self.jpeg is not None:
            return len(self.jpeg)
        return int(self.image.nbytes) if self.image is not None else 0


class FrameRing:
    """Recent frames of one vehicle, bounded by ``max_bytes`` and by ``span_s`` seconds."""

    def __init__(self, max_bytes: int, span_s: float) -> None:
        self.max_bytes = int(max_bytes)
        self.span_s = float(span_s)
        self._frames: collections.deque[ClipFrame] = collections.deque()
        self._bytes = 0
        self._lock = threading.Lock()
        self.evicted = 0

    def push(self, frame: ClipFrame) -> None:
        """Append (frames out of time order are dropped: a clip's time line is monotonic)."""
        with self._lock:
            if self._frames and frame.t <= self._frames[-1].t:
                return
            self._frames.append(frame)
            self._bytes += frame.nbytes
            oldest_ok = frame.t - self.span_s
            while self._frames and (self._bytes > self.max_bytes or self._frames[0].t < oldest_ok) \
                    and len(self._frames) > 1:
                self._bytes -= self._frames.popleft().nbytes
                self.evicted += 1

    def since(self, t_start: float) -> list[ClipFrame]:
        """The frames at or after ``t_start`` (sensor s), oldest first."""
        with self._lock:
            return [f for f in self._frames if f.t >= t_start]

    @property
    def bytes(self) -> int:
        return self._bytes

    def __len__(self) -> int:
        return len(self._frames)
