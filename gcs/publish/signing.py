"""Webhook body signatures: HMAC-SHA256 of the exact body bytes, GitHub's scheme.

Header ``X-Pipewatch-Signature-256: sha256=<hex>`` (as ``X-Hub-Signature-256``), plus
``X-Pipewatch-Delivery`` (a UUID, the same on every retry of one delivery: de-duplicate on it)
and ``X-Pipewatch-Timestamp`` (Unix seconds when the delivery was created). The body repeats
both (``delivery_id``, ``timestamp``), so they are covered by the signature: a receiver
verifies the signature, then refuses old timestamps and delivery ids it has seen (replay).
"""

from __future__ import annotations

import hashlib
import hmac

__all__ = ["SIGNATURE_HEADER", "sign", "signed_headers", "verify"]

SIGNATURE_HEADER = "X-Pipewatch-Signature-256"


def sign(secret: str, body: bytes) -> str:
    """``sha256=<hex>`` of ``body`` under ``secret`` (UTF-8)."""
    return "sha256=" + hmac.new(secret.encode(), body, hashlib.sha256).hexdigest()


def verify(secret: str, body: bytes, header: str | None) -> bool:
    """True when ``header`` is the signature of ``body`` (constant-time comparison)."""
    return bool(header) and hmac.compare_digest(sign(secret, body), str(header))


def signed_headers(secret: str, body: bytes, delivery_id: str, timestamp: float, event: str) -> dict[str, str]:
    return {"Content-Type": "application/json", "User-Agent": "pipewatch-gcs-webhooks/1",
            SIGNATURE_HEADER: sign(secret, body), "X-Pipewatch-Delivery": delivery_id,
            "X-Pipewatch-Timestamp": str(int(timestamp)), "X-Pipewatch-Event": event}
