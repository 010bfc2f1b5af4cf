"""Who may do what: roles, token scopes, and the scope each HTTP route needs.

Roles are ordered: ``viewer`` (read everything) < ``operator`` (also acknowledge / dismiss /
resolve alerts and send vehicle commands) < ``admin`` (also operator accounts, API tokens of
others, vehicle keys, retention). A principal holds its role and every role below it.

Bearer API tokens carry, besides the role they were issued with, a list of **scopes**; a token
may call a route only when it holds the route's scope (:func:`scope_for`) *and* its role
passes the route's role check. Browser sessions hold every scope of their role.
"""

from __future__ import annotations

import re

__all__ = [
    "ROLES",
    "ROLE_SCOPES",
    "SCOPES",
    "check_role",
    "implied_roles",
    "role_rank",
    "scope_for",
    "scopes_for_role",
]

ROLES: tuple[str, ...] = ("viewer", "operator", "admin")

#: scope -> what it allows
SCOPES: dict[str, str] = {
    "alerts:read": "list and read alerts, their history and snapshots",
    "alerts:export": "export alerts (CSV, GeoJSON, JSON)",
    "alerts:write": "change an alert's status or add a note",
    "vehicles:read": "vehicles, their telemetry, frames and routes",
    "vehicles:command": "send commands to vehicles",
    "flights:read": "flights, their track, coverage and patrol reports",
    "routes:read": "pipeline routes (GeoJSON)",
    "routes:write": "import and delete pipeline routes",
    "events:read": "the live event stream (SSE / WebSocket)",
    "metrics:read": "Prometheus metrics",
    "tokens:manage": "list, create and revoke API tokens",
    "dashboard": "the operators' dashboard page and its static assets (/, /ui/*)",
    "docs": "the OpenAPI document and the API reference page",
    "admin": "operator accounts, vehicle keys, retention, audit trail",
}

#: the scopes a token of each role may hold
ROLE_SCOPES: dict[str, frozenset[str]] = {
    "viewer": frozenset({"alerts:read", "alerts:export", "vehicles:read", "flights:read", "routes:read", "events:read",
                         "metrics:read", "tokens:manage", "dashboard", "docs"}),
    "operator": frozenset({"alerts:read", "alerts:export", "alerts:write", "vehicles:read", "vehicles:command",
                           "flights:read", "routes:read", "routes:write", "events:read", "metrics:read",
                           "tokens:manage", "dashboard", "docs"}),
    "admin": frozenset(SCOPES),
}

_API = "/api/v1"
# (method regex, path regex, scope); first match wins. Paths are relative to the server root.
# Every route has a rule naming what it shows (the dashboard's live frames and 3D view status are
# vehicle data like /vehicles/{id}/frame.jpg); None only for "who am I / log in / log out".
_RULES: list[tuple[re.Pattern[str], re.Pattern[str], str | None]] = [
    (re.compile(m), re.compile(p), s) for m, p, s in [
        (r".*", rf"^{_API}/auth/(login|logout|me)$", None),
        (r".*", rf"^{_API}/auth/tokens(/.*)?$", "tokens:manage"),
        (r".*", rf"^{_API}/admin(/.*)?$", "admin"),
        (r"^GET$", rf"^{_API}/alerts/export$", "alerts:export"),
        (r"^(GET|HEAD)$", rf"^{_API}/alerts(/.*)?$", "alerts:read"),
        (r"^(PATCH|POST|PUT|DELETE)$", rf"^{_API}/alerts(/.*)?$", "alerts:write"),
        (r"^POST$", rf"^{_API}/vehicles/[^/]+/commands$", "vehicles:command"),
        (r"^(GET|HEAD)$", rf"^{_API}/vehicles(/.*)?$", "vehicles:read"),
        (r"^(GET|HEAD)$", rf"^{_API}/flights(/.*)?$", "flights:read"),
        (r"^(GET|HEAD)$", rf"^{_API}/routes(/.*)?$", "routes:read"),
        (r"^(POST|PUT|DELETE)$", rf"^{_API}/routes(/.*)?$", "routes:write"),
        (r".*", rf"^{_API}/(events|ws)$", "events:read"),
        (r".*", rf"^({_API})?/metrics$", "metrics:read"),
        (r"^(GET|HEAD)$", rf"^{_API}/(openapi\.json|docs(/.*)?)$", "docs"),
        (r"^(GET|HEAD)$", r"^/ui/live/[^/]+/[^/]+$", "vehicles:read"),
        (r"^(GET|HEAD)$", r"^/ui/viz3d\.json$", "vehicles:read"),
        (r"^(GET|HEAD)$", r"^/(ui/.*|favicon\.ico)?$", "dashboard"),
        (r".*", r"^/login(\.css)?$", None),
    ]
]


def role_rank(role: str) -> int:
    """0 viewer, 1 operator, 2 admin; ValueError for anything else."""
    try:
        return ROLES.index(role)
    except ValueError as exc:
        raise ValueError(f"unknown role {role!r} (expected one of {', '.join(ROLES)})") from exc


def check_role(role: str) -> str:
    role_rank(role)
    return role


def implied_roles(role: str) -> frozenset[str]:
    """The role and every role below it (what ``Principal.roles`` holds)."""
    return frozenset(ROLES[: role_rank(role) + 1])


def scopes_for_role(role: str) -> frozenset[str]:
    return ROLE_SCOPES[check_role(role)]


def scope_for(method: str, path: str) -> str | None:
    """The scope a bearer token needs for ``method path``; None = none beyond being authenticated.

    A route not listed needs ``admin`` (deny by default).
    """
    m = method.upper()
    for mre, pre, scope in _RULES:
        if pre.match(path) and mre.match(m):
            return scope
    return "admin"
