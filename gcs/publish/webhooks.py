"""Webhooks: alert messages POSTed, signed, to the receivers stored in the database.

Flow (one way): bus ``alert.*`` (after the commit) -> :class:`~gcs.publish.messages.AlertMessages`
-> each enabled receiver whose :class:`~gcs.publish.filters.ReceiverFilter` matches -> the
per-alert cooldown -> a ``webhook_deliveries`` row (status ``pending``, with its body) -> the
delivery queue -> a worker POSTs it.

Body: the alert message (``type``, ``change``, ``id``, ``seq``, ``before``, ``after``, ...) plus
``delivery_id``, ``timestamp``, ``receiver``; signed as :mod:`gcs.publish.signing` says.

Attempts: 2xx = delivered. A network error, a timeout, 408, 425, 429 or 5xx is retried after
``backoff_s * 2**(n-1)`` s (at most ``backoff_max_s``) with jitter (half fixed, half uniform
random: receivers coming back are not hit by every station at once), up to ``max_attempts``;
then the delivery is ``failed`` and ``error`` says why ("gave up after 6 attempts: HTTP 500").
Other 4xx and refused targets (:mod:`gcs.publish.targets`) fail at once: retrying cannot help.
Every attempt updates the row (attempts, http_status, error, latency_ms); the log is
``GET /api/v1/admin/webhooks/{id}/deliveries``. Deliveries still pending at a restart resume.

Cooldown: per receiver, alert and filter event, one delivery per ``cooldown_s``: an alert that
flickers (ends, is seen again, ends ...) pages once; suppressed messages are counted
(``gcs_webhook_suppressed_total``), not logged as deliveries. Order between deliveries is not
guaranteed (retries): receivers order by ``event_id`` / ``seq``.
"""

from __future__ import annotations

import heapq
import itertools
import json
import logging
import random
import threading
import time
import uuid
from dataclasses import dataclass
from typing import Any

import httpx
from sqlalchemy import Engine

from gcs.config import WebhookSettings
from gcs.events import EventBus, _json_default
from gcs.metrics import Registry
from gcs.publish.filters import ReceiverFilter, event_of
from gcs.publish.messages import ALERT_EVENT_TYPES, AlertMessage, AlertMessages
from gcs.publish.signing import signed_headers
from gcs.publish.store import WebhookStore
from gcs.publish.targets import TargetError, check_resolved

__all__ = ["WebhookDispatcher", "body_of"]

log = logging.getLogger(__name__)

RETRY_STATUS = frozenset({408, 425, 429})
#: Receivers are read from the database again after this long, s.
RECEIVERS_TTL_S = 30.0
LATENCY_BUCKETS = (0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 30)


@dataclass(frozen=True)
class _Receiver:
    id: int
    name: str
    url: str
    secret: str
    filter: ReceiverFilter


@dataclass
class _Pending:
    """A delivery not finished, as the workers need it (saves reading its row per attempt)."""

    receiver_id: int
    delivery_id: str
    event: str
    payload: dict[str, Any]
    attempts: int


def body_of(payload: dict[str, Any]) -> bytes:
    """The exact bytes sent (and signed) for a stored payload."""
    return json.dumps(payload, separators=(",", ":"), sort_keys=True, default=_json_default).encode()


class WebhookDispatcher:
    """Matches alert messages to receivers and delivers them. ``start()`` / ``stop()``; call
    :meth:`reload` after changing receivers."""

    def __init__(self, engine: Engine, bus: EventBus, settings: WebhookSettings, metrics: Registry | None = None):
        self.settings = settings
        self.store = WebhookStore(engine)
        self.messages = AlertMessages()
        self._sub = bus.subscribe(ALERT_EVENT_TYPES, maxsize=max(settings.queue_max, 1000))
        self._stop = threading.Event()
        self._cond = threading.Condition()
        self._heap: list[tuple[float, int, int]] = []  # (due, tie, delivery row id)
        self._tie = itertools.count()
        self._receivers: list[_Receiver] | None = None
        self._receivers_at = 0.0
        self._cooldown: dict[tuple[int, int, str], float] = {}
        self._pending: dict[int, _Pending] = {}  # delivery row id -> what its attempts need
        self._threads: list[threading.Thread] = []
        self._http = httpx.Client(timeout=settings.timeout_s, follow_redirects=False, trust_env=False)
        m = metrics or Registry()
        self.m_done = m.counter("gcs_webhook_deliveries_total", "webhook deliveries finished, by outcome")
        self.m_attempts = m.counter("gcs_webhook_attempts_total", "webhook HTTP attempts, by outcome")
        self.m_suppressed = m.counter("gcs_webhook_suppressed_total", "webhook messages held back by the cooldown")
        self.m_latency = m.histogram("gcs_webhook_delivery_seconds", "alert committed (bus event) -> receiver's "
                                     "2xx, s (including retries)", LATENCY_BUCKETS)
        m.gauge("gcs_webhook_queue_depth", "webhook deliveries waiting", lambda: float(len(self._heap)))

    # ---------------------------------------------------------- lifecycle
    def start(self) -> None:
        for d in self.store.pending():
            self._schedule(d.id, time.time())
        names = ["gcs-webhook-reader"] + [f"gcs-webhook-{i}" for i in range(self.settings.workers)]
        for i, name in enumerate(names):
            t = threading.Thread(target=self._read_loop if i == 0 else self._work_loop, name=name, daemon=True)
            t.start()
            self._threads.append(t)

    def stop(self, timeout: float = 5.0) -> None:
        """Stop taking events and attempts; pending deliveries stay in the database (resumed at start)."""
        self._stop.set()
        self._sub.close()
        with self._cond:
            self._cond.notify_all()
        for t in self._threads:
            t.join(timeout)
        self._http.close()

    def reload(self) -> None:
        """Forget the cached receivers (read again with the next message)."""
        self._receivers = None

    def receivers(self) -> list[_Receiver]:
        """The enabled receivers, cached; read again after :meth:`reload` or after
        :data:`RECEIVERS_TTL_S` (another station process on the same database may change them)."""
        rs = self._receivers
        if rs is None or time.monotonic() - self._receivers_at > RECEIVERS_TTL_S:
            rs = [_Receiver(r.id, r.name, r.url, r.secret, ReceiverFilter.of(r))
                  for r in self.store.receivers(enabled_only=True)]
            self._receivers, self._receivers_at = rs, time.monotonic()
        return rs

    # ------------------------------------------------------------- intake
    def _read_loop(self) -> None:
        while not self._stop.is_set():
            ev = self._sub.get(timeout=0.5)
            if ev is None:
                continue
            try:
                msg = self.messages.convert(ev)
                if msg is not None:
                    self.dispatch(msg)
            except Exception:  # noqa: BLE001 - one bad event or a database hiccup must not stop webhooks
                log.exception("webhooks: event %s not dispatched", ev.type)

    def dispatch(self, msg: AlertMessage) -> list[int]:
        """Queue ``msg`` for every matching receiver not in cooldown; returns the delivery row ids."""
        out = []
        now = time.time()
        for r in self.receivers():
            if not r.filter.matches(msg):
                continue
            key = (r.id, msg.alert_id, event_of(msg))
            last = self._cooldown.get(key)
            if last is not None and now - last < self.settings.cooldown_s:
                self.m_suppressed.inc()
                log.debug("webhook %d: alert %d %s held back (cooldown, %.0f s since the last)", r.id,
                          msg.alert_id, key[2], now - last)
                continue
            self._cooldown[key] = now
            out.append(self.enqueue(r.id, msg.alert_id, event_of(msg), msg.to_dict()))
        self._prune_cooldown(now)
        return out

    def _prune_cooldown(self, now: float) -> None:
        if len(self._cooldown) > 10000:
            self._cooldown = {k: t for k, t in self._cooldown.items() if now - t < self.settings.cooldown_s}

    def enqueue(self, receiver_id: int, alert_id: int | None, event: str, message: dict[str, Any],
                schedule: bool = True) -> int:
        """Store a pending delivery of ``message`` (and queue it); returns its row id."""
        delivery_id = str(uuid.uuid4())
        payload = {**message, "delivery_id": delivery_id, "timestamp": time.time(), "receiver": receiver_id,
                   "event": event}
        d = self.store.add_delivery(receiver_id, alert_id, event, payload, delivery_id)
        self._pending[d.id] = _Pending(receiver_id, delivery_id, event, payload, 0)
        if schedule:
            self._schedule(d.id, time.time())
        return d.id

    def send_test(self, receiver_id: int) -> int:
        """One attempt, now, of a ``test`` message to the receiver (no filters, no cooldown, no
        retry); returns the delivery row id (its outcome is in the row)."""
        msg = {"type": "test", "change": "test", "id": None, "seq": 0, "event_id": 0, "time": time.time(),
               "before": None, "after": None}
        row_id = self.enqueue(receiver_id, None, "test", msg, schedule=False)
        self.attempt(row_id, retry=False)
        return row_id

    def _schedule(self, row_id: int, due: float) -> None:
        with self._cond:
            if len(self._heap) >= self.settings.queue_max:
                log.error("webhooks: %d deliveries waiting; delivery %d failed", len(self._heap), row_id)
                self.store.update_delivery(row_id, status="failed", error="delivery queue full", next_attempt_at=None)
                self._pending.pop(row_id, None)
                return
            heapq.heappush(self._heap, (due, next(self._tie), row_id))
            self._cond.notify()

    # ------------------------------------------------------------ delivery
    def _work_loop(self) -> None:
        while not self._stop.is_set():
            row_id = self._next_due()
            if row_id is None:
                continue
            try:
                self.attempt(row_id)
            except Exception:  # noqa: BLE001 - a worker must not die
                log.exception("webhooks: delivery %d: attempt failed unexpectedly", row_id)

    def _next_due(self) -> int | None:
        with self._cond:
            if not self._heap:
                self._cond.wait(0.5)
                return None
            due = self._heap[0][0]
            wait = due - time.time()
            if wait > 0:
                self._cond.wait(min(wait, 0.5))
                return None
            return heapq.heappop(self._heap)[2]

    def attempt(self, row_id: int, retry: bool = True) -> dict[str, Any] | None:
        """One HTTP attempt of delivery ``row_id``; records it; re-queues it when it should be
        retried (``retry``); returns the row's new values (None if it or its receiver is gone)."""
        d = self._pending.get(row_id) or self._load(row_id)
        r = self._receiver(d.receiver_id) if d is not None else None
        if d is None or r is None:
            self._pending.pop(row_id, None)
            return None
        body = body_of(d.payload)
        d.attempts += 1
        code, error, latency = self._post(r.url, r.secret, body, d.delivery_id, float(d.payload["timestamp"]), d.event)
        values = self._outcome(d.attempts, code, error, latency, retry)
        if values["status"] == "delivered" and d.event != "test" and d.payload.get("time"):
            self.m_latency.observe(max(0.0, time.time() - float(d.payload["time"])))
        self.store.update_delivery(row_id, **values)
        if values["status"] == "pending":
            self._schedule(row_id, values["next_attempt_at"])
            return values
        self._pending.pop(row_id, None)
        self.m_done.inc(outcome=values["status"])
        if values["status"] == "failed":
            log.warning("webhook %d (%s): delivery %s failed: %s", r.id, r.name, d.delivery_id, values["error"])
        return values

    def _load(self, row_id: int) -> _Pending | None:
        row = self.store.delivery(row_id)
        if row is None or row.status != "pending":
            return None
        d = _Pending(row.receiver_id, row.delivery_id, row.event, row.payload, row.attempts)
        self._pending[row_id] = d
        return d

    def _receiver(self, receiver_id: int) -> _Receiver | None:
        """From the cache of enabled receivers (a deleted one is not there), else the database."""
        for r in self.receivers():
            if r.id == receiver_id:
                return r
        row = self.store.receiver(receiver_id)
        return _Receiver(row.id, row.name, row.url, row.secret, ReceiverFilter.of(row)) if row is not None else None

    def _post(self, url: str, secret: str, body: bytes, delivery_id: str, timestamp: float,
              event: str) -> tuple[int | None, str | None, float | None]:
        """(HTTP status or None, error or None, latency ms or None) of one POST."""
        try:
            check_resolved(url, self.settings.allow_private_targets)
        except TargetError as exc:
            return None, f"refused target: {exc}", None
        t0 = time.perf_counter()
        try:
            resp = self._http.post(url, content=body, headers=signed_headers(secret, body, delivery_id, timestamp, event))
        except httpx.HTTPError as exc:
            return None, f"{type(exc).__name__}: {exc}"[:500], (time.perf_counter() - t0) * 1000
        latency = (time.perf_counter() - t0) * 1000
        if 200 <= resp.status_code < 300:
            return resp.status_code, None, latency
        return resp.status_code, f"HTTP {resp.status_code}: {resp.text[:200]}", latency

    def _outcome(self, n: int, code: int | None, error: str | None, latency: float | None,
                 retry: bool) -> dict[str, Any]:
        """The delivery row's values after attempt ``n`` (see the module doc for the rules)."""
        now = time.time()
        base = {"attempts": n, "http_status": code, "latency_ms": latency, "error": error}
        if error is None:
            self.m_attempts.inc(outcome="ok")
            return {**base, "status": "delivered", "delivered_at": now, "next_attempt_at": None}
        refused = error.startswith("refused target")
        retryable = not refused and (code is None or code >= 500 or code in RETRY_STATUS)
        self.m_attempts.inc(outcome="retryable" if retryable else "permanent")
        if retryable and retry and n < self.settings.max_attempts:
            delay = min(self.settings.backoff_max_s, self.settings.backoff_s * 2 ** (n - 1))
            delay = delay / 2 + random.uniform(0, delay / 2)
            return {**base, "status": "pending", "next_attempt_at": now + delay}
        why = (f"gave up after {n} attempts: {error}" if retryable and retry else
               f"not retried: {error}" if not retryable else error)
        return {**base, "status": "failed", "error": why[:1000], "next_attempt_at": None}
