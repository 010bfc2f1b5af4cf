"""``/api/v1/admin/webhooks``: webhook receivers and their delivery log (admin role; docs/integrations.md).

- ``GET /admin/webhooks``: the receivers (never their secrets);
- ``POST /admin/webhooks``: add one; the answer carries the secret, the only time it is shown
  (give one of 16+ characters, or get a generated one);
- ``DELETE /admin/webhooks/{id}``: remove it and its log;
- ``POST /admin/webhooks/{id}/test``: one signed ``test`` delivery now; answers its log row;
- ``GET /admin/webhooks/{id}/deliveries``: its delivery log, newest first.

State changes are audited by :class:`~gcs.auth.backend.AuditMiddleware` (method, path, status, who).
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

import anyio
from fastapi import APIRouter, Depends, HTTPException, Path, Query, Request
from pydantic import BaseModel, Field, field_validator

from gcs.auth.deps import require_scope
from gcs.publish.store import delivery_to_dict, receiver_to_dict
from gcs.publish.targets import TargetError, check_url

__all__ = ["router"]

router = APIRouter(prefix="/api/v1", tags=["webhooks"])
Admin = Annotated[Any, Depends(require_scope("admin", "admin"))]
WebhookId = Annotated[int, Path(ge=1, le=2**63 - 1)]
Event = Literal["new", "update", "end", "status"]
ClassName = Literal["excavator", "truck", "car", "person", "unknown"]


def _new_only() -> list[Event]:
    return ["new"]


class WebhookBody(BaseModel):
    """A new receiver. Filters left out (null) do not filter (see gcs.publish.filters)."""

    model_config = {"extra": "forbid"}

    name: str = Field(min_length=1, max_length=128)
    url: str = Field(min_length=8, max_length=2048, description="http(s) URL the alerts are POSTed to")
    secret: str | None = Field(None, min_length=16, max_length=256, description="HMAC key; default: generated")
    events: list[Event] = Field(default_factory=_new_only, min_length=1, max_length=4)
    classes: list[ClassName] | None = Field(None, max_length=5)
    min_score: float | None = Field(None, ge=0, le=1)
    vehicle_id: str | None = Field(None, min_length=1, max_length=64)
    route: str | None = Field(None, min_length=1, max_length=128)
    statuses: list[str] | None = Field(None, max_length=16, description="alert statuses; null = all but permitted")
    enabled: bool = True

    @field_validator("url")
    @classmethod
    def _url(cls, v: str) -> str:
        try:
            return check_url(v)
        except TargetError as exc:
            raise ValueError(str(exc)) from exc


class Webhook(BaseModel):
    id: int
    name: str
    url: str
    events: list[str]
    classes: list[str] | None
    min_score: float | None
    vehicle_id: str | None
    route: str | None
    statuses: list[str] | None
    enabled: bool
    created_at: float
    created_by: str | None


class WebhookCreated(Webhook):
    secret: str = Field(description="shown once: verify X-Pipewatch-Signature-256 with it")


class WebhookList(BaseModel):
    items: list[Webhook]


class Removed(BaseModel):
    removed: int


class Delivery(BaseModel):
    id: int
    delivery_id: str
    receiver_id: int
    alert_id: int | None
    event: str
    status: Literal["pending", "delivered", "failed"]
    attempts: int
    http_status: int | None
    error: str | None
    latency_ms: float | None
    created_at: float
    updated_at: float
    delivered_at: float | None
    next_attempt_at: float | None


class DeliveryList(BaseModel):
    items: list[Delivery]
    total: int
    limit: int
    offset: int


def _hooks(request: Request) -> Any:
    hooks = getattr(request.app.state, "webhooks", None)
    if hooks is None:
        raise HTTPException(503, "webhooks are not installed")
    return hooks


def _receiver_or_404(request: Request, webhook_id: int) -> Any:
    r = _hooks(request).store.receiver(webhook_id)
    if r is None:
        raise HTTPException(404, f"no webhook {webhook_id}")
    return r


@router.get("/admin/webhooks", response_model=WebhookList, summary="Webhook receivers (no secrets)")
def list_webhooks(request: Request, _: Admin) -> dict[str, Any]:
    return {"items": [receiver_to_dict(r) for r in _hooks(request).store.receivers()]}


@router.post("/admin/webhooks", response_model=WebhookCreated, status_code=201, summary="Add a webhook receiver")
def add_webhook(request: Request, body: WebhookBody, who: Admin) -> dict[str, Any]:
    hooks = _hooks(request)
    r, secret = hooks.store.add_receiver(body.model_dump(), by=getattr(who, "name", None))
    hooks.reload()
    return {**receiver_to_dict(r), "secret": secret}


@router.delete("/admin/webhooks/{webhook_id}", response_model=Removed, summary="Remove a receiver and its log")
def remove_webhook(request: Request, webhook_id: WebhookId, _: Admin) -> dict[str, Any]:
    hooks = _hooks(request)
    if not hooks.store.delete_receiver(webhook_id):
        raise HTTPException(404, f"no webhook {webhook_id}")
    hooks.reload()
    return {"removed": webhook_id}


@router.post("/admin/webhooks/{webhook_id}/test", response_model=Delivery,
             summary="Send a signed test delivery now (one attempt)")
async def test_webhook(request: Request, webhook_id: WebhookId, _: Admin) -> dict[str, Any]:
    _receiver_or_404(request, webhook_id)
    hooks = _hooks(request)
    row_id = await anyio.to_thread.run_sync(hooks.send_test, webhook_id)
    d = hooks.store.delivery(row_id)
    return delivery_to_dict(d)


@router.get("/admin/webhooks/{webhook_id}/deliveries", response_model=DeliveryList,
            summary="The receiver's delivery log, newest first")
def list_deliveries(request: Request, webhook_id: WebhookId, _: Admin,
                    limit: Annotated[int, Query(ge=1, le=1000)] = 100,
                    offset: Annotated[int, Query(ge=0, le=10_000_000)] = 0) -> dict[str, Any]:
    _receiver_or_404(request, webhook_id)
    rows, total = _hooks(request).store.deliveries(webhook_id, limit, offset)
    return {"items": [delivery_to_dict(d) for d in rows], "total": total, "limit": limit, "offset": offset}
