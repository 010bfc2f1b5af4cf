"""A small thread-safe metrics registry rendered in the Prometheus text format (0.0.4).

Counters, gauges (set, or computed at scrape time by a callback) and histograms with fixed
buckets, each with optional labels. Also keeps a bounded window of raw samples per
histogram so that tests and benchmarks can read exact percentiles (:meth:`Histogram.quantile`).
"""

from __future__ import annotations

import collections
import math
import threading
from collections.abc import Callable, Iterable

__all__ = ["Counter", "Gauge", "Histogram", "Registry"]

LabelKey = tuple[tuple[str, str], ...]


def _key(labels: dict[str, str] | None) -> LabelKey:
    return tuple(sorted((k, str(v)) for k, v in (labels or {}).items()))


def _fmt_labels(key: LabelKey, extra: Iterable[tuple[str, str]] = ()) -> str:
    items = [*key, *extra]
    if not items:
        return ""
    esc = [(k, v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")) for k, v in items]
    return "{" + ",".join(f'{k}="{v}"' for k, v in esc) + "}"


def _num(v: float) -> str:
    if math.isinf(v):
        return "+Inf" if v > 0 else "-Inf"
    if math.isnan(v):
        return "NaN"
    return repr(float(v)) if not float(v).is_integer() else str(int(v)) if abs(v) < 1e15 else repr(float(v))


class _Metric:
    kind = "untyped"

    def __init__(self, name: str, help_: str):
        self.name = name
        self.help = help_
        self._lock = threading.Lock()

    def render(self) -> list[str]:
        return [f"# HELP {self.name} {self.help}", f"# TYPE {self.name} {self.kind}", *self._samples()]

    def _samples(self) -> list[str]:
        return []


class Counter(_Metric):
    kind = "counter"

    def __init__(self, name: str, help_: str):
        super().__init__(name, help_)
        self._values: dict[LabelKey, float] = {}

    def inc(self, amount: float = 1.0, **labels: str) -> None:
        k = _key(labels)
        with self._lock:
            self._values[k] = self._values.get(k, 0.0) + amount

    def value(self, **labels: str) -> float:
        with self._lock:
            return self._values.get(_key(labels), 0.0)

    def total(self) -> float:
        with self._lock:
            return sum(self._values.values())

    def _samples(self) -> list[str]:
        with self._lock:
            items = sorted(self._values.items())
        if not items:
            return [f"{self.name} 0"]
        return [f"{self.name}{_fmt_labels(k)} {_num(v)}" for k, v in items]


class Gauge(_Metric):
    kind = "gauge"

    def __init__(self, name: str, help_: str, fn: Callable[[], float | dict[LabelKey, float]] | None = None):
        super().__init__(name, help_)
        self._values: dict[LabelKey, float] = {}
        self._fn = fn

    def set(self, value: float, **labels: str) -> None:
        with self._lock:
            self._values[_key(labels)] = float(value)

    def value(self, **labels: str) -> float:
        if self._fn is not None and not labels:
            v = self._fn()
            return float(v) if not isinstance(v, dict) else float(sum(v.values()))
        with self._lock:
            return self._values.get(_key(labels), 0.0)

    def _samples(self) -> list[str]:
        if self._fn is not None:
            try:
                v = self._fn()
            except Exception:  # noqa: BLE001 - a failing probe must not break the scrape
                return [f"{self.name} NaN"]
            if isinstance(v, dict):
                return [f"{self.name}{_fmt_labels(k)} {_num(x)}" for k, x in sorted(v.items())] or [f"{self.name} 0"]
            return [f"{self.name} {_num(float(v))}"]
        with self._lock:
            items = sorted(self._values.items())
        return [f"{self.name}{_fmt_labels(k)} {_num(v)}" for k, v in items] or [f"{self.name} 0"]


class Histogram(_Metric):
    kind = "histogram"

    def __init__(self, name: str, help_: str, buckets: Iterable[float], window: int = 10000):
        super().__init__(name, help_)
        self.buckets = sorted(float(b) for b in buckets)
        self._counts: dict[LabelKey, list[int]] = {}
        self._sum: dict[LabelKey, float] = {}
        self._n: dict[LabelKey, int] = {}
        self._window: collections.deque[float] = collections.deque(maxlen=window)

    def observe(self, value: float, **labels: str) -> None:
        k = _key(labels)
        with self._lock:
            counts = self._counts.setdefault(k, [0] * len(self.buckets))
            for i, b in enumerate(self.buckets):
                if value <= b:
                    counts[i] += 1
            self._sum[k] = self._sum.get(k, 0.0) + value
            self._n[k] = self._n.get(k, 0) + 1
            self._window.append(float(value))

    def count(self) -> int:
        with self._lock:
            return sum(self._n.values())

    def samples(self) -> list[float]:
        with self._lock:
            return list(self._window)

    def quantile(self, q: float) -> float:
        """Exact ``q`` quantile (0..1) of the recent raw samples; NaN when empty."""
        xs = sorted(self.samples())
        if not xs:
            return math.nan
        pos = q * (len(xs) - 1)
        lo = int(math.floor(pos))
        hi = min(lo + 1, len(xs) - 1)
        return xs[lo] + (xs[hi] - xs[lo]) * (pos - lo)

    def _samples(self) -> list[str]:
        with self._lock:
            keys = sorted(self._counts) or [()]
            out = []
            for k in keys:
                counts = self._counts.get(k, [0] * len(self.buckets))
                for b, c in zip(self.buckets, counts, strict=True):
                    out.append(f"{self.name}_bucket{_fmt_labels(k, [('le', _num(b))])} {c}")
                n = self._n.get(k, 0)
                out.append(f"{self.name}_bucket{_fmt_labels(k, [('le', '+Inf')])} {n}")
                out.append(f"{self.name}_sum{_fmt_labels(k)} {_num(self._sum.get(k, 0.0))}")
                out.append(f"{self.name}_count{_fmt_labels(k)} {n}")
            return out


class Registry:
    """Named metrics; :meth:`render` gives the whole exposition text."""

    def __init__(self) -> None:
        self._metrics: dict[str, _Metric] = {}
        self._lock = threading.Lock()

    def _add(self, m: _Metric) -> _Metric:
        with self._lock:
            if m.name in self._metrics:
                return self._metrics[m.name]
            self._metrics[m.name] = m
            return m

    def counter(self, name: str, help_: str) -> Counter:
        return self._add(Counter(name, help_))  # type: ignore[return-value]

    def gauge(self, name: str, help_: str, fn: Callable[[], float | dict[LabelKey, float]] | None = None) -> Gauge:
        return self._add(Gauge(name, help_, fn))  # type: ignore[return-value]

    def histogram(self, name: str, help_: str, buckets: Iterable[float]) -> Histogram:
        return self._add(Histogram(name, help_, buckets))  # type: ignore[return-value]

    def get(self, name: str) -> _Metric | None:
        return self._metrics.get(name)

    def render(self) -> str:
        with self._lock:
            metrics = list(self._metrics.values())
        lines: list[str] = []
        for m in metrics:
            lines.extend(m.render())
        return "\n".join(lines) + "\n"
