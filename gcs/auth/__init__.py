"""Operator accounts and authentication of the ground station.

- :mod:`gcs.auth.policy`: roles (viewer < operator < admin), token scopes, the scope of each route;
- :mod:`gcs.auth.store`: :class:`AuthStore` (accounts with argon2id passwords, sessions, scoped
  revocable API tokens, the audit trail) and :class:`AuthPrincipal`;
- :mod:`gcs.auth.backend`: :class:`AccountAuth` (``app.state.auth``), the :class:`AuthGate` and
  :class:`AuditMiddleware` ASGI middlewares;
- :mod:`gcs.auth.deps`: FastAPI dependencies :func:`require` and :func:`require_scope`;
- :mod:`gcs.auth.routes`: login / logout / me, tokens, admin (users, audit, vehicle keys, retention);
- :mod:`gcs.auth.ratelimit`: :class:`LoginLimiter` (atomic per user/client limits, hash slots);
- :mod:`gcs.auth.guards`: :class:`BodyLimit` (413 before a body is read) and
  :class:`SecurityHeaders` (CSP with frame-ancestors on HTML, nosniff, Referrer-Policy);
- :mod:`gcs.auth.vehicle_keys`: :class:`VehicleKeyStore` (issue / rotate / retire link keys) and
  :class:`LiveKeyring` (the receiver's keyring, reloaded without a restart);
- :mod:`gcs.auth.install`: :func:`install_auth`, :func:`install_retention` (wiring into the app);
- :mod:`gcs.auth.cli`: ``python -m gcs users|tokens|keys ...``.
"""

from gcs.auth.backend import AccountAuth, AuditMiddleware, AuthGate
from gcs.auth.deps import require, require_scope
from gcs.auth.install import install_auth, install_retention, live_keyring, safe_viz3d_address
from gcs.auth.policy import ROLES, SCOPES, scope_for
from gcs.auth.settings import AuthSettings
from gcs.auth.store import AuthError, AuthPrincipal, AuthStore
from gcs.auth.vehicle_keys import LiveKeyring, VehicleKeyStore

__all__ = [
    "ROLES",
    "SCOPES",
    "AccountAuth",
    "AuditMiddleware",
    "AuthError",
    "AuthGate",
    "AuthPrincipal",
    "AuthSettings",
    "AuthStore",
    "LiveKeyring",
    "VehicleKeyStore",
    "install_auth",
    "install_retention",
    "live_keyring",
    "require",
    "require_scope",
    "safe_viz3d_address",
    "scope_for",
]
