"""FastAPI dependencies of the auth routes: :func:`require` (role) and :func:`require_scope`.

They ask the same backend as the rest of the API (``app.state.auth``: :class:`~gcs.auth.backend.AccountAuth`,
or ``gcs.app.OpenAuth`` with ``--open``) and answer 401 / 403 as RFC 7807 problems (the app's
handlers render ``HTTPException``).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from fastapi import HTTPException, Request

from gcs.auth.policy import role_rank

__all__ = ["current_principal", "require", "require_scope"]


def current_principal(request: Request) -> Any | None:
    state = request.scope.get("state")
    if isinstance(state, dict) and state.get("principal") is not None:
        return state["principal"]
    backend = getattr(request.app.state, "auth", None)
    p = backend.authenticate(request) if backend is not None else None
    request.state.principal = p
    return p


def _authenticated(request: Request) -> Any:
    p = current_principal(request)
    if p is None:
        raise HTTPException(401, "authentication required", headers={"WWW-Authenticate": 'Bearer realm="gcs"'})
    return p


def require(role: str = "viewer") -> Callable[[Request], Any]:
    """The caller, when it holds ``role`` (or a higher one); 401 / 403 otherwise."""
    role_rank(role)

    def dependency(request: Request) -> Any:
        p = _authenticated(request)
        if not p.has(role):
            raise HTTPException(403, f"{p.name} lacks the {role!r} role")
        return p

    return dependency


def require_scope(scope: str, role: str = "viewer") -> Callable[[Request], Any]:
    """Like :func:`require`, and an API token must also hold ``scope``."""
    base = require(role)

    def dependency(request: Request) -> Any:
        p = base(request)
        allows = getattr(p, "allows", None)
        if getattr(p, "kind", None) == "token" and allows is not None and not allows(scope):
            raise HTTPException(403, f"token lacks the {scope!r} scope")
        return p

    return dependency
