"""HTTP routes of authentication and administration (docs/api.md "Authentication").

- ``GET /login`` (form), ``POST /login`` (form post), ``POST /api/v1/auth/login`` (JSON): check
  the password (rate limited), start a session and set the HttpOnly, SameSite=Strict cookie;
- ``POST /api/v1/auth/logout``, ``GET /api/v1/auth/me``;
- ``/api/v1/auth/tokens``: the caller's API tokens (admins: everyone's with ``?all=true``):
  list, create (the secret is returned once), revoke;
- ``/api/v1/admin/...`` (admin): operator accounts, the audit trail, vehicle link keys
  (issue, rotate, retire), retention (settings, last report, run now).

Every state change writes an audit row naming the operator (these routes write a detailed one
and mark the request so :class:`~gcs.auth.backend.AuditMiddleware` does not add a second).
"""

from __future__ import annotations

import html
import logging
import math
from dataclasses import dataclass
from typing import Annotated, Any, Literal
from urllib.parse import parse_qs

import anyio
from fastapi import APIRouter, Body, Depends, HTTPException, Query, Request, Response
from fastapi.responses import HTMLResponse, JSONResponse, RedirectResponse
from pydantic import BaseModel, Field

from gcs.auth.deps import current_principal, require, require_scope
from gcs.auth.passwords import PasswordPolicyError
from gcs.auth.policy import ROLES, SCOPES
from gcs.auth.ratelimit import DEVICE_COOKIE, LoginLimiter
from gcs.auth.store import AuthError, AuthStore
from onboard.link.protocol import check_vehicle_id

__all__ = ["build_auth_router"]

log = logging.getLogger(__name__)

API = "/api/v1"
Role = Literal["viewer", "operator", "admin"]
Viewer = Annotated[Any, Depends(require("viewer"))]
TokensUser = Annotated[Any, Depends(require_scope("tokens:manage", "viewer"))]
Admin = Annotated[Any, Depends(require_scope("admin", "admin"))]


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


def build_auth_router() -> APIRouter:
    r = APIRouter()

    # ------------------------------------------------------------- login
    @r.get("/login", include_in_schema=False)
    def login_form(next: str | None = None) -> HTMLResponse:  # noqa: A002 - the query parameter's name
        return _login_page(nxt=_safe_next(next))

    @r.get("/login.css", include_in_schema=False)
    def login_css() -> Response:
        return Response(LOGIN_CSS, media_type="text/css", headers={"Cache-Control": "max-age=3600"})

    @r.post("/login", include_in_schema=False)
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

    @r.post(f"{API}/auth/login", tags=["auth"], summary="Log in: sets the session cookie")
    async def login(request: Request, body: LoginBody) -> JSONResponse:
        res = await anyio.to_thread.run_sync(_do_login, request, body.username, body.password)
        if res.secret is None:
            raise HTTPException(res.status, res.detail, headers=res.headers() or None)
        info = res.info or {}
        resp = JSONResponse({"username": info["username"], "role": info["role"], "expires_at": info["expires_at"]})
        _start_session_cookies(request, resp, res)
        return resp

    @r.post(f"{API}/auth/logout", tags=["auth"], summary="End the session")
    def logout(request: Request, who: Viewer) -> JSONResponse:
        store = _store(request)
        cookie = request.cookies.get(store.settings.cookie_name)
        ended = bool(cookie) and store.revoke_session(cookie)
        _audit(request, "auth.logout", who.name, 200, {"session_ended": ended})
        resp = JSONResponse({"ok": True, "session_ended": ended})
        resp.delete_cookie(store.settings.cookie_name, path="/", httponly=True, samesite="strict")
        return resp

    @r.get(f"{API}/auth/me", tags=["auth"], summary="Who am I")
    def me(who: Viewer) -> dict[str, Any]:
        role = getattr(who, "role", None) or max(who.roles, key=ROLES.index)
        return {"name": who.name, "role": role, "kind": getattr(who, "kind", "open"),
                "scopes": sorted(getattr(who, "scopes", None) or []), "roles": sorted(who.roles, key=ROLES.index)}

    # ------------------------------------------------------------ tokens
    def _owner_name(who: Any) -> str | None:
        if getattr(who, "kind", None) in ("session", "token") and getattr(who, "operator_id", None) is not None:
            return who.name.split("/", 1)[0]
        return None

    @r.get(f"{API}/auth/tokens", tags=["auth"], summary="API tokens (yours; admins: all with ?all=true)")
    def list_tokens(request: Request, who: TokensUser, all: bool = False) -> dict[str, Any]:  # noqa: A002
        store = _store(request)
        if all:
            if not who.has("admin"):
                raise HTTPException(403, "only admins list every token")
            items = store.list_tokens()
        else:
            owner = _owner_name(who)
            items = store.list_tokens(owner) if owner else []
        return {"items": items, "scopes": SCOPES}

    @r.post(f"{API}/auth/tokens", tags=["auth"], status_code=201, summary="Create an API token (secret shown once)")
    def create_token(request: Request, body: TokenBody, who: TokensUser) -> dict[str, Any]:
        store = _store(request)
        owner = _owner_name(who)
        if body.owner is not None or body.service:
            if not who.has("admin"):
                raise HTTPException(403, "only admins issue tokens for others or service tokens")
            owner = None if body.service else body.owner
        if getattr(who, "kind", None) == "token" and body.role is not None and body.role != who.role:
            raise HTTPException(403, "a token cannot issue a token of another role")
        if owner is None and not body.service:
            raise HTTPException(409, f"{who.name} is not an operator account: give owner or service=true")
        scopes = body.scopes
        if getattr(who, "kind", None) == "token":
            held = set(who.scopes)
            scopes = sorted(held if scopes is None else set(scopes))
            if not set(scopes) <= held:
                raise HTTPException(403, "a token cannot issue scopes it does not hold")
        try:
            secret, info = store.create_token(body.name, owner=owner, role=body.role, scopes=scopes,
                                              expires_days=body.expires_days, by=who.name,
                                              parent=getattr(who, "token_id", None)
                                              if getattr(who, "kind", None) == "token" else None)
        except (AuthError, PasswordPolicyError) as exc:
            _audit(request, "token.create", body.name, 422, {"error": str(exc)})
            raise HTTPException(422, str(exc)) from exc
        _audit(request, "token.create", info["token_id"], 201,
               {"name": info["name"], "owner": info["owner"], "role": info["role"], "scopes": info["scopes"]})
        return {"token": secret, **info}

    @r.delete(f"{API}/auth/tokens/{{token_id}}", tags=["auth"], summary="Revoke an API token")
    def revoke_token(request: Request, token_id: Annotated[str, Depends(_token_id)], who: TokensUser) \
            -> dict[str, Any]:
        store = _store(request)
        info = store.get_token(token_id)
        if info is None:
            raise HTTPException(404, f"no token {token_id}")
        if not who.has("admin") and info["owner"] != _owner_name(who):
            raise HTTPException(403, "you may revoke only your own tokens")
        store.revoke_token(token_id, by=who.name)
        _audit(request, "token.revoke", token_id, 200, {"name": info["name"], "owner": info["owner"]})
        return {**store.get_token(token_id)}  # type: ignore[dict-item]

    # ------------------------------------------------------------- users
    @r.get(f"{API}/admin/users", tags=["admin"], summary="Operator accounts")
    def list_users(request: Request, _: Admin) -> dict[str, Any]:
        return {"items": _store(request).list_users(), "roles": list(ROLES)}

    @r.post(f"{API}/admin/users", tags=["admin"], status_code=201, summary="Add an operator account")
    def add_user(request: Request, body: UserBody, who: Admin) -> dict[str, Any]:
        try:
            user = _store(request).add_user(body.username, body.role, body.password, by=who.name)
        except PasswordPolicyError as exc:
            raise HTTPException(422, str(exc)) from exc
        except AuthError as exc:
            raise HTTPException(409, str(exc)) from exc
        _audit(request, "user.add", user["username"], 201, {"role": user["role"]})
        return user

    @r.patch(f"{API}/admin/users/{{username}}", tags=["admin"], summary="Change role, password or disabled")
    def patch_user(request: Request, username: Annotated[str, Depends(_username)], body: UserPatch,
                   who: Admin) -> dict[str, Any]:
        store = _store(request)
        if store.get_user(username) is None:
            raise HTTPException(404, f"no user {username!r}")
        try:
            user = store.update_user(username, role=body.role, password=body.password, disabled=body.disabled)
        except PasswordPolicyError as exc:
            raise HTTPException(422, str(exc)) from exc
        except AuthError as exc:
            raise HTTPException(409, str(exc)) from exc
        _audit(request, "user.update", user["username"], 200,
               {"role": body.role, "password_changed": body.password is not None, "disabled": body.disabled})
        return user

    @r.delete(f"{API}/admin/users/{{username}}", tags=["admin"], summary="Remove an operator account")
    def remove_user(request: Request, username: Annotated[str, Depends(_username)], who: Admin) -> dict[str, Any]:
        store = _store(request)
        if store.get_user(username) is None:
            raise HTTPException(404, f"no user {username!r}")
        try:
            store.remove_user(username)
        except AuthError as exc:
            raise HTTPException(409, str(exc)) from exc
        _audit(request, "user.remove", username, 200)
        return {"removed": username}

    @r.get(f"{API}/admin/audit", tags=["admin"], summary="The audit trail, newest first")
    def audit_log(request: Request, _: Admin, actor: Annotated[str | None, Query(max_length=128)] = None,
                  action: Annotated[str | None, Query(max_length=64)] = None,
                  since: Annotated[float | None, Query(ge=0, le=1e11)] = None,
                  limit: Annotated[int, Query(ge=1, le=1000)] = 100,
                  offset: Annotated[int, Query(ge=0, le=10_000_000)] = 0) -> dict[str, Any]:
        items, total = _store(request).list_audit(actor=actor, action=action, since=since, limit=limit, offset=offset)
        return {"items": items, "total": total, "limit": limit, "offset": offset}

    # ------------------------------------------------------ vehicle keys
    def _keys(request: Request) -> Any:
        ks = getattr(request.app.state, "vehicle_keys", None)
        if ks is None:
            raise HTTPException(503, "vehicle key management is not configured on this server")
        return ks

    @r.get(f"{API}/admin/vehicle-keys", tags=["admin"], summary="Vehicle link keys (no key material)")
    def list_keys(request: Request, _: Admin, retired: bool = False) -> dict[str, Any]:
        return {"items": _keys(request).list(include_retired=retired)}

    @r.post(f"{API}/admin/vehicle-keys", tags=["admin"], status_code=201,
            summary="Issue a link key for a vehicle (the key file is returned once)")
    def issue_key(request: Request, body: KeyBody, who: Admin) -> dict[str, Any]:
        try:
            entry = _keys(request).issue(body.vehicle_id, by=who.name, note=body.note)
        except ValueError as exc:
            raise HTTPException(422, str(exc)) from exc
        _audit(request, "vehicle_key.issue", f"{entry.vehicle_id}:{entry.key_id}", 201)
        return {"key_file": entry.to_json(), "key_id": entry.key_id, "vehicle_id": entry.vehicle_id}

    @r.post(f"{API}/admin/vehicle-keys/{{vehicle_id}}/rotate", tags=["admin"], status_code=201,
            summary="Rotate a vehicle's link key (old keys retire after the grace period)")
    def rotate_key(request: Request, vehicle_id: Annotated[str, Depends(_vehicle_id)], who: Admin,
                   body: Annotated[RotateBody | None, Body()] = None) -> dict[str, Any]:
        try:
            entry, old = _keys(request).rotate(vehicle_id, by=who.name, grace_s=body.grace_s if body else None)
        except ValueError as exc:
            raise HTTPException(422, str(exc)) from exc
        _audit(request, "vehicle_key.rotate", f"{vehicle_id}:{entry.key_id}", 201, {"retiring": old})
        return {"key_file": entry.to_json(), "key_id": entry.key_id, "vehicle_id": vehicle_id, "retiring": old}

    @r.delete(f"{API}/admin/vehicle-keys/{{key_id}}", tags=["admin"], summary="Retire a link key now")
    def retire_key(request: Request, key_id: Annotated[int, Depends(_key_id)], who: Admin) -> dict[str, Any]:
        if not _keys(request).retire(key_id, by=who.name):
            raise HTTPException(404, f"no key {key_id}")
        _audit(request, "vehicle_key.retire", str(key_id), 200)
        return {"retired": key_id}

    # --------------------------------------------------------- retention
    def _retention(request: Request) -> Any:
        job = getattr(request.app.state, "retention", None)
        if job is None:
            raise HTTPException(503, "retention is not running on this server")
        return job

    @r.get(f"{API}/admin/retention", tags=["admin"], summary="Retention settings and the last run's report")
    def get_retention(request: Request, _: Admin) -> dict[str, Any]:
        job = _retention(request)
        return {"settings": job.settings.model_dump(), "last": job.last_report_dict()}

    @r.put(f"{API}/admin/retention", tags=["admin"], summary="Change retention settings (until restart)")
    def put_retention(request: Request, body: RetentionPatch, who: Admin) -> dict[str, Any]:
        job = _retention(request)
        try:
            new = job.update_settings(body.model_dump())
        except ValueError as exc:
            raise HTTPException(422, str(exc).splitlines()[0]) from exc
        _audit(request, "retention.settings", None, 200, new.model_dump())
        return {"settings": new.model_dump()}

    @r.post(f"{API}/admin/retention/run", tags=["admin"], summary="Run retention now")
    def run_retention(request: Request, who: Admin) -> dict[str, Any]:
        report = _retention(request).run_once()
        _audit(request, "retention.run", None, 200, report.to_dict())
        return report.to_dict()

    return r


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
