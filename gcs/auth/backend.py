"""The HTTP side of authentication: the backend the app's ``require(role)`` asks, the gate that
keeps every endpoint but ``/healthz`` (and the login form) closed to anonymous callers, and the
audit of every state-changing request.

Credentials, in order:

1. ``Authorization: Bearer gcs_<id>_<secret>`` — an API token (:meth:`AuthStore.token_principal`);
   also a token from the static tokens file (``GCS_API_TOKENS_FILE``: ``token role [name]``);
2. the session cookie (``gcs_session``: HttpOnly, SameSite=Strict, Secure over https) set by a
   login — the only cookie that is a credential (no credential is ever in a cookie scripts can
   read: the former ``gcs_token`` cookie is ignored, and deleted at the next login);
3. ``?token=`` on ``GET /api/v1/events`` and ``/api/v1/ws`` only, for clients that cannot set
   headers: it authenticates that one request and is never stored by the server or the dashboard.

:class:`AuthGate` (pure ASGI middleware) authenticates each request once, stores the principal
in ``scope["state"]["principal"]`` (``request.state.principal``), refuses anonymous requests
(401 problem+json; a browser asking for a page is redirected to ``/login``), refuses tokens
without the route's scope (403, :func:`gcs.auth.policy.scope_for`), and refuses cross-site
requests (:func:`cross_site`: ``Sec-Fetch-Site`` or ``Origin`` naming another site) that carry the
session cookie and change state, open the WebSocket, or log in (login CSRF) — 403 before the
body is read. Bearer headers are exempt: a browser never adds one cross-site without CORS,
which this server does not grant. SameSite=Strict already keeps browsers from sending the
cookie cross-site: this is the second lock.

:class:`AuditMiddleware` writes one ``audit_log`` row for every POST/PUT/PATCH/DELETE of an
authenticated caller (who, what, which path, the status) after it completed — refused ones too.
Requests refused for want of any credential are only counted
(``gcs_http_anonymous_refused_total{method,status}``): an anonymous flood costs the database
nothing.
"""

from __future__ import annotations

import json
import logging
import secrets
from pathlib import Path
from typing import Any
from urllib.parse import quote, urlsplit

import anyio
from starlette.requests import HTTPConnection
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from gcs.auth.policy import ROLES, scope_for
from gcs.auth.store import TOKEN_PREFIX, AuthPrincipal, AuthStore

__all__ = ["AccountAuth", "AuditMiddleware", "AuthGate", "CrossSiteGuard", "PUBLIC_PATHS", "cross_site",
           "load_static_tokens"]

log = logging.getLogger(__name__)

#: (method, path) that answer without authentication
PUBLIC_PATHS: frozenset[tuple[str, str]] = frozenset({
    ("GET", "/healthz"), ("HEAD", "/healthz"), ("GET", "/api/v1/healthz"),
    ("GET", "/login"), ("HEAD", "/login"), ("POST", "/login"), ("GET", "/login.css"),
    ("POST", "/api/v1/auth/login"),
})

UNSAFE = frozenset({"POST", "PUT", "PATCH", "DELETE"})
#: the log-in endpoints: refused cross-site (login CSRF) although anonymous
LOGIN_PATHS: frozenset[tuple[str, str]] = frozenset({("POST", "/login"), ("POST", "/api/v1/auth/login")})
#: where ``?token=`` is read (EventSource and WebSocket clients cannot set headers)
QUERY_TOKEN_PATHS = frozenset({"/api/v1/events", "/api/v1/ws"})


def load_static_tokens(path: str | Path) -> dict[str, AuthPrincipal]:
    """``token role [name]`` per line (``#`` comments) -> principals; ValueError naming the line."""
    path = Path(path)
    try:
        lines = path.read_text().splitlines()
    except OSError as exc:
        raise ValueError(f"{path}: cannot read API tokens ({exc})") from exc
    out: dict[str, AuthPrincipal] = {}
    for lineno, line in enumerate(lines, 1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        parts = line.split()
        if len(parts) < 2 or parts[1] not in ROLES:
            raise ValueError(f"{path}:{lineno}: expected 'token role [name]' with role in {', '.join(ROLES)}")
        if len(parts[0]) < 16:
            raise ValueError(f"{path}:{lineno}: token too short (16 characters at least)")
        name = parts[2] if len(parts) > 2 else f"static-{lineno}"
        out[parts[0]] = AuthPrincipal.of_role(f"static:{name}", parts[1], "static")
    return out


class AccountAuth:
    """``app.state.auth`` backend for accounts, sessions and API tokens (``gcs.app.AuthBackend``)."""

    def __init__(self, store: AuthStore, static_tokens: dict[str, AuthPrincipal] | None = None,
                 cookie_name: str = "gcs_session"):
        self.store = store
        self.static = dict(static_tokens or {})
        self.cookie_name = cookie_name

    def credentials(self, conn: HTTPConnection) -> tuple[str | None, str | None]:
        """``(bearer token, session cookie)`` found on the request (either may be None)."""
        token = None
        auth = conn.headers.get("authorization", "")
        if auth[:7].lower() == "bearer ":
            token = auth[7:].strip() or None
        if token is None and conn.url.path in QUERY_TOKEN_PATHS:
            token = conn.query_params.get("token") or None  # this request only; never persisted
        return token, conn.cookies.get(self.cookie_name) or None

    def authenticate_credentials(self, token: str | None, cookie: str | None) -> AuthPrincipal | None:
        if token is not None:
            if token.startswith(TOKEN_PREFIX):
                return self.store.token_principal(token)
            for known, p in self.static.items():
                if secrets.compare_digest(known.encode(), token.encode()):
                    return p
            return None
        if cookie is not None:
            return self.store.session_principal(cookie)
        return None

    def authenticate(self, request: HTTPConnection) -> AuthPrincipal | None:
        """The caller (cached by :class:`AuthGate` on the request), or None."""
        state = request.scope.get("state")
        if isinstance(state, dict) and "principal" in state:
            return state["principal"]
        p = self.authenticate_credentials(*self.credentials(request))
        if isinstance(state, dict):
            state["principal"] = p
        return p


def _problem(status: int, detail: str, path: str, headers: dict[str, str] | None = None) -> tuple[bytes, list]:
    titles = {401: "Unauthorized", 403: "Forbidden", 429: "Too Many Requests"}
    body = json.dumps({"type": "about:blank", "title": titles.get(status, "Error"), "status": status,
                       "detail": detail, "instance": path}).encode()
    hdrs = [(b"content-type", b"application/problem+json"), (b"content-length", str(len(body)).encode())]
    for k, v in (headers or {}).items():
        hdrs.append((k.lower().encode(), v.encode()))
    return body, hdrs


async def _send_problem(send: Send, status: int, detail: str, path: str, headers: dict[str, str] | None = None) -> None:
    body, hdrs = _problem(status, detail, path, headers)
    await send({"type": "http.response.start", "status": status, "headers": hdrs})
    await send({"type": "http.response.body", "body": body})


def cross_site(conn: HTTPConnection) -> bool:
    """True when a browser says the request comes from another origin.

    ``Sec-Fetch-Site`` (sent by every current browser) other than ``same-origin`` / ``none``
    (typed URL, bookmark), or an ``Origin`` whose host:port is not the ``Host`` the request was
    sent to (``null`` — sandboxed frames, some redirects — counts as foreign). Neither header:
    not a browser-initiated cross-site request (curl, scripts, old browsers' same-origin GETs).
    """
    site = conn.headers.get("sec-fetch-site")
    if site is not None and site.lower() not in ("same-origin", "none"):
        return True
    origin = conn.headers.get("origin")
    if origin is None:
        return False
    if origin.strip().lower() == "null":
        return True
    host = conn.headers.get("host", "")
    return urlsplit(origin.strip()).netloc.lower() != host.lower()


class AuthGate:
    """ASGI middleware: authentication for every endpoint but :data:`PUBLIC_PATHS` (module doc)."""

    def __init__(self, app: ASGIApp, backend: AccountAuth):
        self.app = app
        self.backend = backend

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] not in ("http", "websocket"):
            await self.app(scope, receive, send)
            return
        conn = HTTPConnection(scope)
        path = scope.get("path", "")
        method = scope.get("method", "GET") if scope["type"] == "http" else "GET"
        state = scope.setdefault("state", {})
        if (method, path) in LOGIN_PATHS and cross_site(conn):
            await _send_problem(send, 403, "cross-site login refused (Origin / Sec-Fetch-Site)", path)
            return
        if (method, path) in PUBLIC_PATHS:
            await self.app(scope, receive, send)
            return
        token, cookie = self.backend.credentials(conn)
        principal = await anyio.to_thread.run_sync(self.backend.authenticate_credentials, token, cookie)
        state["principal"] = principal
        if principal is None:
            if scope["type"] == "websocket":
                await send({"type": "websocket.close", "code": 4401, "reason": "authentication required"})
                return
            accept = conn.headers.get("accept", "")
            if method in ("GET", "HEAD") and "text/html" in accept and not path.startswith("/api/"):
                target = "/login?next=" + quote(path + (("?" + scope["query_string"].decode("latin-1"))
                                                        if scope.get("query_string") else ""), safe="")
                await send({"type": "http.response.start", "status": 303,
                            "headers": [(b"location", target.encode("latin-1")), (b"content-length", b"0")]})
                await send({"type": "http.response.body", "body": b""})
                return
            detail = ("authentication required: log in (POST /api/v1/auth/login) or send "
                      "'Authorization: Bearer TOKEN'" if token is None and cookie is None
                      else "invalid, expired or revoked credentials")
            await _send_problem(send, 401, detail, path, {"WWW-Authenticate": 'Bearer realm="gcs"'})
            return
        need = scope_for(method, path)
        if principal.kind == "token" and not principal.allows(need):
            if scope["type"] == "websocket":
                await send({"type": "websocket.close", "code": 4403, "reason": f"token lacks scope {need}"})
                return
            await _send_problem(send, 403, f"token lacks the {need!r} scope for {method} {path}", path)
            return
        by_cookie = token is None and cookie is not None
        if by_cookie and (method in UNSAFE or scope["type"] == "websocket") and cross_site(conn):
            if scope["type"] == "websocket":
                await send({"type": "websocket.close", "code": 4403, "reason": "cross-site WebSocket refused"})
                return
            await _send_problem(send, 403, "cross-site request refused (Origin / Sec-Fetch-Site)", path)
            return
        await self.app(scope, receive, send)


class CrossSiteGuard:
    """ASGI middleware of ``--open`` servers (no gate, no credentials): a browser-sent cross-site
    state change or WebSocket is refused all the same (403 / close 4403), so a web page an operator
    visits cannot command the aircraft of a lab ground station."""

    def __init__(self, app: ASGIApp):
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] in ("http", "websocket"):
            method = scope.get("method", "GET") if scope["type"] == "http" else "GET"
            if (method in UNSAFE or scope["type"] == "websocket") and cross_site(HTTPConnection(scope)):
                if scope["type"] == "websocket":
                    await send({"type": "websocket.close", "code": 4403, "reason": "cross-site WebSocket refused"})
                    return
                await _send_problem(send, 403, "cross-site request refused (Origin / Sec-Fetch-Site)",
                                    scope.get("path", ""))
                return
        await self.app(scope, receive, send)


class AuditMiddleware:
    """ASGI middleware: one audit row per state-changing HTTP request (module doc)."""

    def __init__(self, app: ASGIApp, store: AuthStore, open_mode: bool = False, metrics: Any = None):
        self.app = app
        self.store = store
        self.open_mode = open_mode
        self.m_refused = metrics.counter(
            "gcs_http_anonymous_refused_total",
            "state-changing requests refused without any valid credential (counted, not audited)") \
            if metrics is not None else None

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or scope.get("method") not in UNSAFE:
            await self.app(scope, receive, send)
            return
        status = {"code": 500}

        async def send_wrapper(message: Message) -> None:
            if message["type"] == "http.response.start":
                status["code"] = int(message["status"])
            await send(message)

        try:
            await self.app(scope, receive, send_wrapper)
        finally:
            state = scope.get("state") or {}
            p: Any = state.get("principal")
            if p is None and not self.open_mode and not state.get("audited"):
                if self.m_refused is not None:
                    self.m_refused.inc(method=scope["method"], status=str(status["code"]))
            elif not state.get("audited"):
                actor = getattr(p, "name", None) or ("anonymous" if not self.open_mode else "open")
                kind = getattr(p, "kind", None) or ("open" if self.open_mode else "anonymous")
                client = scope.get("client")
                q = scope.get("query_string", b"").decode("latin-1")
                await anyio.to_thread.run_sync(lambda: self.store.audit(
                    actor, f"http.{scope['method']}", kind=kind, target=scope.get("path"), status=status["code"],
                    client=client[0] if client else None, details={"query": q[:512]} if q else None))
