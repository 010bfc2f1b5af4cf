"""Wiring of authentication, audit, vehicle keys and retention into the ground station app.

``gcs.app.create_app`` calls :func:`install_auth` (and :func:`install_retention`) after it has
built the app and before the server starts:

- ``app.state.auth_store`` (:class:`AuthStore`), ``app.state.login_limiter``,
  ``app.state.vehicle_keys`` (:class:`VehicleKeyStore` on ``DATA_DIR/vehicle-keys``);
- unless ``--open``: ``app.state.auth`` = :class:`AccountAuth` and the :class:`AuthGate`
  middleware (nothing but ``/healthz`` and the login form answers anonymous callers); the first
  start on an empty database creates the account ``admin`` with a random password in
  ``DATA_DIR/initial-admin-password`` (mode 0600, logged);
- always: :class:`AuditMiddleware` (the routes are :mod:`gcs.api.auth`, :mod:`gcs.api.admin` and
  the login form :data:`gcs.auth.routes.form_router`, included by ``create_app``);
- :func:`install_retention`: ``app.state.retention`` (:class:`gcs.retention.RetentionJob`),
  plus the hourly retirement of rotated vehicle keys and the key directory watch, as steps of
  the app's lifecycle (:class:`gcs.api.lifecycle.Lifecycle`).
"""

from __future__ import annotations

import contextlib
import ipaddress
import logging
import os
import secrets
import threading
from pathlib import Path
from typing import Any

from fastapi import FastAPI

from gcs.api.lifecycle import Lifecycle
from gcs.auth.backend import AccountAuth, AuditMiddleware, AuthGate, CrossSiteGuard, load_static_tokens
from gcs.auth.ratelimit import LoginLimiter
from gcs.auth.settings import AuthSettings
from gcs.auth.store import AuthError, AuthPrincipal, AuthStore
from gcs.auth.vehicle_keys import LiveKeyring, VehicleKeyStore

__all__ = ["KEY_DIR", "bootstrap_admin", "install_auth", "install_retention", "is_loopback", "live_keyring",
           "safe_viz3d_address", "static_tokens"]

log = logging.getLogger(__name__)


def _auth_settings(settings: Any) -> AuthSettings:
    a = getattr(settings, "auth", None)
    return a if isinstance(a, AuthSettings) else AuthSettings()


def is_loopback(host: str) -> bool:
    if host in ("localhost", "ip6-localhost"):
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def safe_viz3d_address(value: str | None, open_mode: bool) -> str | None:
    """The 3D view address to use: viser has no authentication of its own, so without ``--open``
    it is only served on loopback (a non-loopback host is replaced by 127.0.0.1, logged).
    Operators on other machines reach it through an SSH tunnel or an authenticating proxy
    (docs/deploy.md)."""
    if value is None or open_mode:
        return value
    v = str(value).strip()
    if v.lower() in ("", "off", "none", "false", "0"):
        return value
    host, sep, port = v.rpartition(":")
    if not sep:
        return v
    if not is_loopback(host.strip("[]") or "127.0.0.1"):
        log.error("3D view asked on %s, but viser has no authentication: serving it on 127.0.0.1:%s only "
                  "(use --open for lab use, or an authenticating proxy; docs/deploy.md)", host, port)
        return f"127.0.0.1:{port}"
    return v


def bootstrap_admin(store: AuthStore, data_dir: Path) -> Path | None:
    """With no account at all, create ``admin`` with a random password written to
    ``DATA_DIR/initial-admin-password`` (0600); returns that path, or None when accounts exist."""
    if store.count_operators() > 0:
        return None
    password = secrets.token_urlsafe(18)
    try:
        store.add_user("admin", "admin", password, by="system:bootstrap")
    except AuthError:
        return None  # another GCS process on the same database was first
    path = Path(data_dir) / "initial-admin-password"
    path.parent.mkdir(parents=True, exist_ok=True)
    with contextlib.suppress(FileNotFoundError):
        path.unlink()
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    with os.fdopen(fd, "w") as f:
        f.write(password + "\n")
    store.audit("system", "user.add", kind="system", target="admin", details={"role": "admin", "bootstrap": True})
    log.warning("no operator accounts: created 'admin'; its password is in %s (change it: "
                "python -m gcs users passwd admin)", path)
    return path


KEY_DIR = "vehicle-keys"


def live_keyring(settings: Any) -> LiveKeyring:
    """The receiver's keyring: ``--key-file`` (if any) plus ``DATA_DIR/vehicle-keys`` (admin-issued
    keys; a single key or keyring file of that name is read as a static source)."""
    static = [Path(settings.key_file)] if getattr(settings, "key_file", None) else []
    return LiveKeyring(static + _legacy_key_file(settings), key_store_dir(settings))


def key_store_dir(settings: Any) -> Path:
    """Where admin-issued key files go: ``DATA_DIR/vehicle-keys`` (``vehicle-keys.d`` when that
    name is taken by a single key file)."""
    d = Path(settings.data_dir) / KEY_DIR
    return d.with_name(KEY_DIR + ".d") if d.is_file() else d


def _legacy_key_file(settings: Any) -> list[Path]:
    d = Path(settings.data_dir) / KEY_DIR
    return [d] if d.is_file() else []


def static_tokens(settings: Any) -> dict[str, Any]:
    """Static bearer tokens: ``api_tokens_file`` (``token role [name]`` lines), else
    ``DATA_DIR/api-token``: the admin token alone on one line, so that
    ``Authorization: Bearer $(cat DATA_DIR/api-token)`` works; created on first start (mode 0600,
    logged) so that scripts have a credential before any account exists."""
    path = getattr(settings, "api_tokens_file", None)
    if path is not None:
        return load_static_tokens(path)
    path = Path(settings.data_dir) / "api-token"
    if not path.is_file():
        path.parent.mkdir(parents=True, exist_ok=True)
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
        with os.fdopen(fd, "w") as f:
            f.write(f"{secrets.token_urlsafe(32)}\n")
        log.warning("created an admin API token in %s", path)
    return load_admin_token_file(path)


def load_admin_token_file(path: Path) -> dict[str, Any]:
    """``DATA_DIR/api-token``: one admin token. A file of the former ``TOKEN admin admin`` form
    (which made ``$(cat api-token)`` an invalid bearer token) is rewritten to the token alone."""
    try:
        words = path.read_text().split()
    except OSError as exc:
        raise ValueError(f"{path}: cannot read the API token ({exc})") from exc
    if len(words) == 3 and words[1:] == ["admin", "admin"]:
        tmp = path.with_name(path.name + ".new")
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
        with os.fdopen(fd, "w") as f:
            f.write(words[0] + "\n")
        os.replace(tmp, path)
        log.info("%s: now holds the token alone (was 'TOKEN admin admin')", path)
        words = words[:1]
    if len(words) != 1 or len(words[0]) < 16:
        raise ValueError(f"{path}: expected one API token (16 characters at least) alone on one line")
    return {words[0]: AuthPrincipal.of_role("static:admin", "admin", "static")}


def install_auth(app: FastAPI, settings: Any, keyring: LiveKeyring | None = None,
                 auth_settings: AuthSettings | None = None) -> AuthStore:
    """See module doc. ``settings``: the app's ``GCSSettings`` (its ``auth`` section unless
    ``auth_settings`` is given); ``keyring``: the receiver's."""
    a = auth_settings or _auth_settings(settings)
    engine = app.state.engine
    data_dir = Path(settings.data_dir)
    from sqlalchemy import inspect

    store = AuthStore(engine, a, data_dir)
    if not inspect(engine).has_table("operators"):
        store.ensure_schema()  # databases migrated before the auth tables existed
    app.state.auth_store = store
    app.state.login_limiter = LoginLimiter(a)
    app.state.vehicle_keys = VehicleKeyStore(key_store_dir(settings), engine, a.key_rotation_grace_s, keyring)
    open_mode = bool(getattr(settings, "open", False))
    if not open_mode:
        static = static_tokens(settings)
        backend = AccountAuth(store, static, a.cookie_name)
        app.state.auth = backend
        app.add_middleware(AuthGate, backend=backend)
        if a.bootstrap_admin:
            bootstrap_admin(store, data_dir)
        log.info("operator authentication on: %d account(s), %d static token(s)", store.count_operators(),
                 len(static))
    else:
        app.add_middleware(CrossSiteGuard)
    app.add_middleware(AuditMiddleware, store=store, open_mode=open_mode,
                       metrics=getattr(app.state, "metrics", None))
    return store


def install_retention(app: FastAPI, settings: Any, keyring: LiveKeyring | None = None) -> Any:
    """``app.state.retention`` started/stopped with the app (see module doc)."""
    from gcs.retention import RetentionJob, RetentionSettings

    rs = getattr(settings, "retention", None)
    rs = rs if isinstance(rs, RetentionSettings) else RetentionSettings()
    station = getattr(app.state, "station", None)
    writer = getattr(station, "writer", None)
    spool = getattr(writer, "spool", None)
    job = RetentionJob(app.state.engine, settings.data_dir, rs, metrics=getattr(app.state, "metrics", None),
                       spool_pending=spool.pending if spool is not None else None)
    app.state.retention = job
    stop = threading.Event()

    def key_chores() -> None:
        keys: VehicleKeyStore | None = getattr(app.state, "vehicle_keys", None)
        while not stop.wait(60.0):
            try:
                if keys is not None:
                    keys.retire_due()
                store: AuthStore | None = getattr(app.state, "auth_store", None)
                if store is not None:
                    store.purge_sessions()
            except Exception:  # noqa: BLE001
                log.exception("key retirement / session purge failed")

    def start_chores() -> None:
        threading.Thread(target=key_chores, name="gcs-key-chores", daemon=True).start()

    life = Lifecycle.of(app)
    life.add("retention job", job.start, job.stop)
    if keyring is not None:
        life.add("vehicle key directory watch", keyring.start_watch, keyring.stop_watch)
    life.add("key retirement and session purge (hourly)", start_chores, stop.set)
    return job
