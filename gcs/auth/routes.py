"""Login and the request bodies of authentication and administration (docs/api.md "Authentication").

- :data:`form_router`: ``GET /login`` (form), ``POST /login`` (form post): check the password
  (rate limited, :func:`_do_login`), start a session and set the HttpOnly, SameSite=Strict cookie;
- the JSON routes are :mod:`gcs.api.auth` (``/api/v1/auth/login|logout|me|tokens``) and
  :mod:`gcs.api.admin` (``/api/v1/admin/...``: operator accounts, the audit trail, vehicle link
  keys, retention); their bodies (:class:`LoginBody`, :class:`TokenBody`, ...), path checks
  and audit helper are here.

Every state change writes an audit row naming the operator (these routes write a detailed one
and mark the request so :class:`~gcs.auth.backend.AuditMiddleware` does not add a second).
"""

from __future__ import annotations

import html
import logging
import math
from dataclasses import dataclass
from typing import Any, Literal
from urllib.parse import parse_qs

import anyio
from fastapi import APIRouter, HTTPException, Request, Response
from fastapi.responses import HTMLResponse, RedirectResponse
from pydantic import BaseModel, Field

from gcs.auth.deps import current_principal
from gcs.auth.policy import SCOPES
from gcs.auth.ratelimit import DEVICE_COOKIE, LoginLimiter
from gcs.auth.store import AuthStore
from onboard.link.protocol import check_vehicle_id

__all__ = ["form_router"]

log = logging.getLogger(__name__)

Role = Literal["viewer", "operator", "admin"]


class LoginBody(BaseModel):
    model_config = {"extra": "forbid"}
    username: str = Field(min_length=1, max_length=64)
    password: str = Field(min_length=1, max_length=1024)


class TokenBody(BaseModel):
    model_config = {"extra": "forbid"}
    name: str = Field(min_length=1, max_length=128)
    role: Role | None = Field(None, description="default: the owner's role")
    scopes: list[str] | None = Field(None, max_length=len(SCOPES), description="default: all the role allows")
    expires_days: float | None = Field(None, gt=0, le=3650)
    owner: str | None = Field(None, max_length=64, description="admins only: issue for another user")
    service: bool = Field(False, description="admins only: a token not bound to any operator")


class UserBody(BaseModel):
    model_config = {"extra": "forbid"}
    username: str = Field(min_length=1, max_length=64)
    role: Role
    password: str = Field(min_length=1, max_length=1024)


class UserPatch(BaseModel):
    model_config = {"extra": "forbid"}
    role: Role | None = None
    password: str | None = Field(None, min_length=1, max_length=1024)
    disabled: bool | None = None


class KeyBody(BaseModel):
    model_config = {"extra": "forbid"}
    vehicle_id: str = Field(min_length=1, max_length=64)  # checked by the key store: check_vehicle_id, a clear 422
    note: str | None = Field(None, max_length=500)


class RotateBody(BaseModel):
    model_config = {"extra": "forbid"}
    grace_s: float | None = Field(None, ge=0, le=30 * 86400)


class RetentionPatch(BaseModel):
    model_config = {"extra": "allow"}


def _store(request: Request) -> AuthStore:
    store = getattr(request.app.state, "auth_store", None)
    if store is None:
        raise HTTPException(503, "accounts are not configured on this server")
    return store


def _client(request: Request) -> str | None:
    return request.client.host if request.client else None


def _audit(request: Request, action: str, target: str | None, status: int, details: dict[str, Any] | None = None,
           actor: Any = None) -> None:
    p = actor if actor is not None else current_principal(request)
    store = getattr(request.app.state, "auth_store", None)
    request.state.audited = True
    if store is None:
        log.info("audit (no store): %s %s %s by %s", action, target, status, getattr(p, "name", "?"))
        return
    store.audit(getattr(p, "name", None) or "anonymous", action, kind=getattr(p, "kind", None) or "open",
                target=target, status=status, client=_client(request), details=details)


def _cookie_secure(request: Request, mode: str) -> bool:
    if mode == "always":
        return True
    if mode == "never":
        return False
    return request.url.scheme == "https" or request.headers.get("x-forwarded-proto", "") == "https"


def _safe_next(nxt: str | None) -> str:
    if not nxt or not nxt.startswith("/") or nxt.startswith("//") or "\\" in nxt or "\r" in nxt or "\n" in nxt:
        return "/"
    return nxt


LOGIN_CSS = """body{font:16px system-ui,sans-serif;background:#101418;color:#e8eef2;display:flex;min-height:100vh;
align-items:center;justify-content:center;margin:0}form{background:#1b2229;padding:2em;border-radius:8px;width:20em}
h1{font-size:1.2em;margin:0 0 1em}label{display:block;margin:.8em 0 .3em}input{width:100%;box-sizing:border-box;
padding:.5em;font:inherit;border-radius:4px;border:1px solid #456;background:#0d1115;color:inherit}
button{margin-top:1.2em;width:100%;padding:.6em;font:inherit;border:0;border-radius:4px;background:#2f7dd1;
color:#fff;cursor:pointer}.err{color:#ff9c8f;margin:.5em 0 0}"""


def _login_page(error: str | None = None, nxt: str = "/", status: int = 200) -> HTMLResponse:
    err = f'<p class="err" role="alert">{html.escape(error)}</p>' if error else ""
    body = f"""<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Ground station login</title>
<meta name="viewport" content="width=device-width,initial-scale=1"><link rel="stylesheet" href="/login.css"></head>
<body><form method="post" action="/login"><h1>Pipeline surveillance ground station</h1>
<input type="hidden" name="next" value="{html.escape(nxt)}">
<label for="u">User name</label><input id="u" name="username" autocomplete="username" required autofocus>
<label for="p">Password</label><input id="p" name="password" type="password" autocomplete="current-password" required>
<button type="submit">Log in</button>{err}</form></body></html>"""
    return HTMLResponse(body, status_code=status, headers={
        "Cache-Control": "no-store", "X-Frame-Options": "DENY", "X-Content-Type-Options": "nosniff",
        "Content-Security-Policy": "default-src 'none'; style-src 'self'; form-action 'self'; frame-ancestors 'none'"})


@dataclass
class LoginResult:
    """Outcome of one login attempt (:func:`_do_login`)."""

    status: int
    detail: str
    info: dict[str, Any] | None = None
    secret: str | None = None
    wait: float = 0.0
    device: str | None = None

    def headers(self) -> dict[str, str]:
        return {"Retry-After": str(max(1, math.ceil(self.wait)))} if self.status in (429, 503) else {}


def _do_login(request: Request, username: str, password: str) -> LoginResult:
    """Rate limit (counted before the check, :class:`LoginLimiter`), hash slot, password, session.

    Audit: successful logins and wrong passwords of existing accounts are audit rows; unknown
    names, lockouts and "busy" are only counted (``gcs_login_attempts_total{outcome}``), so that
    no anonymous caller can fill the audit table.
    """
    store = _store(request)
    limiter: LoginLimiter = request.app.state.login_limiter
    name = username.strip().lower()[:64]
    device = limiter.device_id(request.cookies.get(DEVICE_COOKIE), name)
    ticket, wait = limiter.begin(name, _client(request), device)
    if ticket is None:
        return _login_outcome(request, name, LoginResult(
            429, f"too many failed logins; retry in {math.ceil(wait)} s", wait=wait), "rate-limited")
    if not limiter.hash_slots.acquire(blocking=False):
        limiter.cancel(ticket)
        return _login_outcome(request, name, LoginResult(503, "login busy; retry in a second", wait=1.0), "busy")
    try:
        user = store.verify_login(username, password)
    finally:
        limiter.hash_slots.release()
    if user is None:
        outcome = "refused" if store.get_user(name) is not None else "unknown-user"
        return _login_outcome(request, name, LoginResult(401, "wrong user name or password"), outcome)
    limiter.succeeded(ticket)
    previous = request.cookies.get(store.settings.cookie_name)
    if previous:
        store.revoke_session(previous)  # a login replaces whatever identity the browser had
    secret, info = store.create_session(user["username"], _client(request), request.headers.get("user-agent"))
    res = LoginResult(200, "ok", info, secret, device=limiter.device_cookie(name))
    return _login_outcome(request, name, res, "ok")


def _login_outcome(request: Request, name: str, res: LoginResult, outcome: str) -> LoginResult:
    metrics = getattr(request.app.state, "metrics", None)
    if metrics is not None:
        metrics.counter("gcs_login_attempts_total", "login attempts by outcome").inc(outcome=outcome)
    if outcome in ("ok", "refused"):
        from gcs.auth.store import AuthPrincipal

        who = AuthPrincipal(name or "?", frozenset(), "anonymous")
        _audit(request, "auth.login", name, res.status, {"outcome": outcome}, actor=who)
    return res


def _start_session_cookies(request: Request, response: Response, res: LoginResult) -> None:
    """The new session cookie and device cookie (HttpOnly, SameSite=Strict, Secure over https);
    the legacy script-readable ``gcs_token`` cookie of older dashboards is deleted."""
    s = request.app.state.auth_store.settings
    secure = _cookie_secure(request, s.cookie_secure)
    response.set_cookie(s.cookie_name, res.secret or "", max_age=int(s.session_max_s), httponly=True,
                        samesite="strict", secure=secure, path="/")
    if res.device:
        response.set_cookie(DEVICE_COOKIE, res.device, max_age=int(s.login_device_days * 86400), httponly=True,
                            samesite="strict", secure=secure, path="/")
    if "gcs_token" in request.cookies:
        response.delete_cookie("gcs_token", path="/")


#: the HTML login form (outside the OpenAPI document); the JSON API is :mod:`gcs.api.auth`
form_router = APIRouter()


@form_router.get("/login", include_in_schema=False)
def login_form(next: str | None = None) -> HTMLResponse:  # noqa: A002 - the query parameter's name
    return _login_page(nxt=_safe_next(next))

@form_router.get("/login.css", include_in_schema=False)
def login_css() -> Response:
    return Response(LOGIN_CSS, media_type="text/css", headers={"Cache-Control": "max-age=3600"})

@form_router.post("/login", include_in_schema=False)
async def login_form_post(request: Request) -> Response:
    """The HTML form (application/x-www-form-urlencoded; parsed here: no multipart dependency)."""
    raw = await request.body()
    if len(raw) > 8192:
        return _login_page("request too large", "/", 413)
    form = {k: v[0] for k, v in parse_qs(raw.decode("utf-8", "replace"), max_num_fields=10).items() if v}
    username, password = form.get("username", "")[:64], form.get("password", "")[:1024]
    nxt = _safe_next(form.get("next"))
    if not username or not password:
        return _login_page("user name and password are required", nxt, 422)
    res = await anyio.to_thread.run_sync(_do_login, request, username, password)
    if res.secret is None:
        page = _login_page(res.detail, nxt, res.status)
        page.headers.update(res.headers())
        return page
    resp = RedirectResponse(nxt, status_code=303)
    _start_session_cookies(request, resp, res)
    return resp

def _token_id(token_id: str) -> str:
    if len(token_id) != 16 or any(c not in "0123456789abcdef" for c in token_id):
        raise HTTPException(422, "token_id: 16 lower-case hex digits")
    return token_id


def _username(username: str) -> str:
    if not 0 < len(username) <= 64:
        raise HTTPException(422, "username: 1-64 characters")
    return username


def _vehicle_id(vehicle_id: str) -> str:
    """The link's one rule for vehicle ids (:func:`onboard.link.protocol.check_vehicle_id`)."""
    try:
        check_vehicle_id(vehicle_id)
    except ValueError as exc:
        raise HTTPException(422, f"vehicle_id: {exc}") from exc
    return vehicle_id


def _key_id(key_id: str) -> int:
    try:
        k = int(key_id, 0) if key_id.lower().startswith("0x") else int(key_id)
    except ValueError as exc:
        raise HTTPException(422, "key_id: an integer 1..4294967295") from exc
    if not 0 < k <= 0xFFFFFFFF:
        raise HTTPException(422, "key_id: an integer 1..4294967295")
    return k
