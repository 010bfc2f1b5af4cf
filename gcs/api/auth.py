"""``/api/v1/auth``: log in and out (JSON), who am I, the caller's API tokens.

The HTML login form is :data:`gcs.auth.routes.form_router`; the login logic (rate limits,
sessions, cookies, audit) is :mod:`gcs.auth.routes`.
"""

from __future__ import annotations

from typing import Annotated, Any

import anyio
from fastapi import APIRouter, Depends, HTTPException, Request
from fastapi.responses import JSONResponse

from gcs.api.deps import TokensUser, Viewer
from gcs.api.schemas import LoggedIn, LoggedOut, Me, TokenCreated, TokenList, TokenOut
from gcs.auth.passwords import PasswordPolicyError
from gcs.auth.policy import ROLES, SCOPES
from gcs.auth.routes import LoginBody, TokenBody, _audit, _do_login, _start_session_cookies, _store, _token_id
from gcs.auth.store import AuthError

__all__ = ["router"]

router = APIRouter(prefix="/api/v1", tags=["auth"])


@router.post("/auth/login", response_model=LoggedIn, summary="Log in: sets the session cookie")
async def login(request: Request, body: LoginBody) -> JSONResponse:
    res = await anyio.to_thread.run_sync(_do_login, request, body.username, body.password)
    if res.secret is None:
        raise HTTPException(res.status, res.detail, headers=res.headers() or None)
    info = res.info or {}
    resp = JSONResponse({"username": info["username"], "role": info["role"], "expires_at": info["expires_at"]})
    _start_session_cookies(request, resp, res)
    return resp

@router.post("/auth/logout", response_model=LoggedOut, summary="End the session")
def logout(request: Request, who: Viewer) -> JSONResponse:
    store = _store(request)
    cookie = request.cookies.get(store.settings.cookie_name)
    ended = bool(cookie and store.revoke_session(cookie))
    _audit(request, "auth.logout", who.name, 200, {"session_ended": ended})
    resp = JSONResponse({"ok": True, "session_ended": ended})
    resp.delete_cookie(store.settings.cookie_name, path="/", httponly=True, samesite="strict")
    return resp

@router.get("/auth/me", response_model=Me, summary="Who am I")
def me(who: Viewer) -> dict[str, Any]:
    role = getattr(who, "role", None) or max(who.roles, key=ROLES.index)
    return {"name": who.name, "role": role, "kind": getattr(who, "kind", "open"),
            "scopes": sorted(getattr(who, "scopes", None) or []), "roles": sorted(who.roles, key=ROLES.index)}

# ------------------------------------------------------------ tokens
def _owner_name(who: Any) -> str | None:
    if getattr(who, "kind", None) in ("session", "token") and getattr(who, "operator_id", None) is not None:
        return who.name.split("/", 1)[0]
    return None

@router.get("/auth/tokens", response_model=TokenList, summary="API tokens (yours; admins: all with ?all=true)")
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

@router.post("/auth/tokens", status_code=201, response_model=TokenCreated, summary="Create an API token (secret shown once)")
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

@router.delete("/auth/tokens/{token_id}", response_model=TokenOut, summary="Revoke an API token")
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

