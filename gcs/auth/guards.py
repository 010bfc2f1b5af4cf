"""ASGI middlewares that bound and label every HTTP response, whatever route answers.

- :class:`BodyLimit`: a request body larger than ``max_bytes`` is refused with **413** before any
  route, dependency or middleware inside it has read it — at once when ``Content-Length`` says
  so, and for a streamed (chunked) body as soon as the bytes received pass the limit: the app
  never gets more than ``max_bytes`` plus one chunk of the server's read buffer. Counted in
  ``gcs_http_body_too_large_total``; not audited (the caller may be anonymous). ``overrides``
  maps an exact ``(METHOD, path)`` to its own, explicit limit (the route-file upload,
  ``POST /api/v1/routes``: ``GCSSettings.geo.max_upload_bytes``); every other request keeps
  ``max_bytes``.
- :class:`SecurityHeaders`: ``X-Content-Type-Options: nosniff`` and ``Referrer-Policy:
  same-origin`` on every response; every HTML response also gets a Content-Security-Policy
  (a strict default when the route set none) that always carries ``frame-ancestors 'none'``,
  and ``X-Frame-Options: DENY`` (no clickjacking of the dashboard, the login form or the API
  reference).
"""

from __future__ import annotations

import contextlib
import json
from typing import Any

from starlette.types import ASGIApp, Message, Receive, Scope, Send

__all__ = ["DEFAULT_HTML_CSP", "BodyLimit", "SecurityHeaders"]

#: CSP of an HTML response whose route set none: nothing but same-origin styles and images
DEFAULT_HTML_CSP = ("default-src 'none'; style-src 'self'; img-src 'self'; base-uri 'none'; "
                    "form-action 'self'; frame-ancestors 'none'")


class _TooLarge(Exception):  # noqa: N818 - internal signal, never leaves BodyLimit
    pass


class BodyLimit:
    """See module doc. ``metrics``: a :class:`gcs.metrics.Registry` (optional)."""

    def __init__(self, app: ASGIApp, max_bytes: int, metrics: Any = None,
                 overrides: dict[tuple[str, str], int] | None = None):
        self.app = app
        self.max_bytes = int(max_bytes)
        self.overrides = {(m.upper(), p): int(n) for (m, p), n in (overrides or {}).items()}
        self.m_refused = metrics.counter("gcs_http_body_too_large_total",
                                         "requests refused with 413: body over the limit") if metrics else None

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        limit = self.overrides.get((scope.get("method", ""), scope.get("path", "")), self.max_bytes)
        declared = _content_length(scope)
        if declared is not None and declared > limit:
            await self._refuse(scope, send, limit)
            return
        seen = 0
        state = {"refused": False, "started": False}

        async def limited_receive() -> Message:
            nonlocal seen
            message = await receive()
            if message["type"] == "http.request":
                seen += len(message.get("body", b""))
                if seen > limit:
                    state["refused"] = True
                    raise _TooLarge
            return message

        async def guarded_send(message: Message) -> None:
            if state["refused"]:
                return  # whatever an error handler makes of _TooLarge is replaced by the 413
            if message["type"] == "http.response.start":
                state["started"] = True
            await send(message)

        with contextlib.suppress(_TooLarge):
            await self.app(scope, limited_receive, guarded_send)
        if state["refused"] and not state["started"]:
            await self._refuse(scope, send, limit)

    async def _refuse(self, scope: Scope, send: Send, limit: int) -> None:
        if self.m_refused is not None:
            self.m_refused.inc()
        body = json.dumps({"type": "about:blank", "title": "Content Too Large", "status": 413,
                           "detail": f"request body over {limit} bytes", "instance": scope.get("path", "")})
        data = body.encode()
        await send({"type": "http.response.start", "status": 413, "headers": [
            (b"content-type", b"application/problem+json"), (b"content-length", str(len(data)).encode()),
            (b"connection", b"close")]})
        await send({"type": "http.response.body", "body": data})


def _content_length(scope: Scope) -> int | None:
    for k, v in scope.get("headers", ()):
        if k == b"content-length":
            try:
                return int(v)
            except ValueError:
                return None
    return None


class SecurityHeaders:
    """See module doc."""

    def __init__(self, app: ASGIApp):
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return

        async def send_with_headers(message: Message) -> None:
            if message["type"] == "http.response.start":
                message = {**message, "headers": _secure_headers(list(message.get("headers", [])))}
            await send(message)

        await self.app(scope, receive, send_with_headers)


def _secure_headers(headers: list[tuple[bytes, bytes]]) -> list[tuple[bytes, bytes]]:
    names = {k.lower() for k, _ in headers}
    if b"x-content-type-options" not in names:
        headers.append((b"x-content-type-options", b"nosniff"))
    if b"referrer-policy" not in names:
        headers.append((b"referrer-policy", b"same-origin"))
    ctype = next((v for k, v in headers if k.lower() == b"content-type"), b"")
    if not ctype.lower().startswith(b"text/html"):
        return headers
    csp = next((v for k, v in headers if k.lower() == b"content-security-policy"), None)
    if csp is None:
        headers.append((b"content-security-policy", DEFAULT_HTML_CSP.encode()))
    elif b"frame-ancestors" not in csp:
        headers = [(k, v) for k, v in headers if k.lower() != b"content-security-policy"]
        headers.append((b"content-security-policy", csp.rstrip(b"; ") + b"; frame-ancestors 'none'"))
    if b"x-frame-options" not in names:
        headers.append((b"x-frame-options", b"DENY"))
    return headers
