"""Database access of the webhooks: receivers and the delivery log (tables of migration 0004_webhooks)."""

from __future__ import annotations

import secrets
import time
import uuid
from typing import Any

from sqlalchemy import Engine, delete, func, select
from sqlalchemy.orm import Session

from gcs.db.models import WebhookDelivery, WebhookReceiver

__all__ = ["WebhookStore"]

RECEIVER_FIELDS = ("id", "name", "url", "events", "classes", "min_score", "vehicle_id", "route", "statuses",
                   "enabled", "created_at", "created_by")
DELIVERY_FIELDS = ("id", "delivery_id", "receiver_id", "alert_id", "event", "status", "attempts", "http_status",
                   "error", "latency_ms", "created_at", "updated_at", "delivered_at", "next_attempt_at")


def receiver_to_dict(r: WebhookReceiver) -> dict[str, Any]:
    """The receiver as the API shows it: never the secret."""
    return {k: getattr(r, k) for k in RECEIVER_FIELDS}


def delivery_to_dict(d: WebhookDelivery) -> dict[str, Any]:
    return {k: getattr(d, k) for k in DELIVERY_FIELDS}


class WebhookStore:
    def __init__(self, engine: Engine):
        self.engine = engine

    def receivers(self, enabled_only: bool = False) -> list[WebhookReceiver]:
        with Session(self.engine, expire_on_commit=False) as s:
            q = select(WebhookReceiver).order_by(WebhookReceiver.id)
            if enabled_only:
                q = q.where(WebhookReceiver.enabled.is_(True))
            return list(s.scalars(q))

    def receiver(self, rid: int) -> WebhookReceiver | None:
        with Session(self.engine, expire_on_commit=False) as s:
            return s.get(WebhookReceiver, rid)

    def add_receiver(self, values: dict[str, Any], by: str | None) -> tuple[WebhookReceiver, str]:
        """Store a receiver; returns it and its secret (generated when ``values`` has none)."""
        secret = values.pop("secret", None) or secrets.token_urlsafe(32)
        with Session(self.engine, expire_on_commit=False) as s, s.begin():
            r = WebhookReceiver(**values, secret=secret, created_at=time.time(), created_by=by)
            s.add(r)
        return r, secret

    def delete_receiver(self, rid: int) -> bool:
        with Session(self.engine) as s, s.begin():
            if s.get(WebhookReceiver, rid) is None:
                return False
            s.execute(delete(WebhookDelivery).where(WebhookDelivery.receiver_id == rid))
            s.execute(delete(WebhookReceiver).where(WebhookReceiver.id == rid))
            return True

    def add_delivery(self, receiver_id: int, alert_id: int | None, event: str, payload: dict[str, Any],
                     delivery_id: str | None = None) -> WebhookDelivery:
        now = time.time()
        with Session(self.engine, expire_on_commit=False) as s, s.begin():
            d = WebhookDelivery(delivery_id=delivery_id or str(uuid.uuid4()), receiver_id=receiver_id,
                                alert_id=alert_id, event=event, status="pending", attempts=0, created_at=now,
                                updated_at=now, next_attempt_at=now, payload=payload)
            s.add(d)
        return d

    def update_delivery(self, did: int, **values: Any) -> None:
        with Session(self.engine) as s, s.begin():
            d = s.get(WebhookDelivery, did)
            if d is not None:
                for k, v in values.items():
                    setattr(d, k, v)
                d.updated_at = time.time()

    def delivery(self, did: int) -> WebhookDelivery | None:
        with Session(self.engine, expire_on_commit=False) as s:
            return s.get(WebhookDelivery, did)

    def deliveries(self, receiver_id: int, limit: int = 100, offset: int = 0) -> tuple[list[WebhookDelivery], int]:
        """The receiver's delivery log, newest first, and its length."""
        with Session(self.engine, expire_on_commit=False) as s:
            cond = WebhookDelivery.receiver_id == receiver_id
            rows = list(s.scalars(select(WebhookDelivery).where(cond).order_by(
                WebhookDelivery.created_at.desc(), WebhookDelivery.id.desc()).limit(limit).offset(offset)))
            total = s.scalar(select(func.count()).select_from(WebhookDelivery).where(cond)) or 0
            return rows, int(total)

    def pending(self) -> list[WebhookDelivery]:
        """Deliveries not finished (a restart resumes them)."""
        with Session(self.engine, expire_on_commit=False) as s:
            return list(s.scalars(select(WebhookDelivery).where(WebhookDelivery.status == "pending")
                                  .order_by(WebhookDelivery.id)))
