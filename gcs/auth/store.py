"""Operator accounts, sessions, API tokens and the audit trail, in the ground station database.

:class:`AuthStore` is the one place that reads and writes the tables of :mod:`gcs.auth.models`;
the HTTP backend (:mod:`gcs.auth.backend`), the routes and the CLI all go through it.

Secrets: a session cookie is ``secrets.token_urlsafe(32)``; an API token is
``gcs_<token_id>_<secret>`` with a public 16-hex ``token_id`` (shown in listings, used to
revoke) and a 256-bit secret. Only SHA-256 digests of the secrets are stored.

Audit: :meth:`AuthStore.audit` writes one row per state change. When the database refuses
(down, locked), the row goes to ``DATA_DIR/spool/audit.jsonl`` and is written with the next
successful audit write, so the trail has no hole.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import re
import secrets
import threading
import time
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sqlalchemy import Engine, delete, func, select, update
from sqlalchemy.exc import IntegrityError, SQLAlchemyError
from sqlalchemy.orm import Session

from gcs.auth.models import AUTH_TABLES, ApiToken, AuditEntry, AuthBase, Operator, OperatorSession
from gcs.auth.passwords import PasswordPolicyError, Passwords, check_password, normalise_username
from gcs.auth.policy import check_role, implied_roles, role_rank, scopes_for_role
from gcs.auth.settings import AuthSettings
from gcs.db.spool import spool_dir

__all__ = ["AuthError", "AuthPrincipal", "AuthStore", "TOKEN_PREFIX", "digest"]

log = logging.getLogger(__name__)

TOKEN_PREFIX = "gcs_"
_PARENT = re.compile(r"^token:([0-9a-f]{16})(?:\s|$)")


class AuthError(ValueError):
    """A refused account or token operation (unknown user, last admin, bad scope, ...)."""


def digest(secret: str) -> str:
    """SHA-256 hex digest of a random secret (cookie or token)."""
    return hashlib.sha256(secret.encode("utf-8", "surrogatepass")).hexdigest()


@dataclass(frozen=True)
class AuthPrincipal:
    """Who is calling. Duck-compatible with ``gcs.app.Principal`` (``name``, ``roles``, ``has``).

    ``kind``: ``session`` (dashboard login), ``token`` (API token), ``static`` (token from the
    static tokens file), ``open`` (``--open``), ``cli`` or ``system``. ``scopes`` is what a
    token may do (sessions: everything their role allows).
    """

    name: str
    roles: frozenset[str]
    kind: str = "session"
    role: str = "viewer"
    scopes: frozenset[str] = field(default_factory=frozenset)
    operator_id: int | None = None
    token_id: str | None = None
    session_id: int | None = None

    def has(self, role: str) -> bool:
        return role in self.roles

    def allows(self, scope: str | None) -> bool:
        return scope is None or scope in self.scopes

    @classmethod
    def of_role(cls, name: str, role: str, kind: str, **kw: Any) -> AuthPrincipal:
        return cls(name, implied_roles(role), kind, role, scopes_for_role(role), **kw)


def _now() -> float:
    return time.time()


class AuthStore:
    """Accounts, sessions, tokens and audit rows on ``engine`` (see module doc)."""

    def __init__(self, engine: Engine, settings: AuthSettings | None = None, data_dir: str | Path | None = None,
                 create_schema: bool = False):
        self.engine = engine
        self.settings = settings or AuthSettings()
        s = self.settings
        self.passwords = Passwords(s.argon2_time_cost, s.argon2_memory_kib, s.argon2_parallelism)
        self.journal = spool_dir(data_dir) / "audit.jsonl" if data_dir is not None else None
        self._journal_lock = threading.Lock()
        self._cache: dict[str, tuple[AuthPrincipal, float]] = {}
        self._cache_lock = threading.Lock()
        if create_schema:
            self.ensure_schema()

    def ensure_schema(self) -> None:
        """Create the auth tables if missing (a database not migrated by Alembic; the server migrates)."""
        AuthBase.metadata.create_all(self.engine, tables=list(AUTH_TABLES), checkfirst=True)

    def _session(self) -> Session:
        return Session(self.engine, expire_on_commit=False)

    # ============================================================== operators
    @staticmethod
    def operator_to_dict(o: Operator) -> dict[str, Any]:
        return {"username": o.username, "role": o.role, "disabled": bool(o.disabled), "created_at": o.created_at,
                "created_by": o.created_by, "last_login_at": o.last_login_at,
                "password_changed_at": o.password_changed_at}

    def count_operators(self) -> int:
        with self._session() as s:
            return int(s.execute(select(func.count()).select_from(Operator)).scalar_one())

    def add_user(self, username: str, role: str, password: str, by: str = "system") -> dict[str, Any]:
        name = normalise_username(username)
        check_role(role)
        check_password(password, name)
        now = _now()
        row = Operator(username=name, role=role, password_hash=self.passwords.hash(password), disabled=False,
                       created_at=now, created_by=by, password_changed_at=now)
        try:
            with self._session() as s, s.begin():
                s.add(row)
        except IntegrityError as exc:
            raise AuthError(f"user {name!r} already exists") from exc
        return self.operator_to_dict(row)

    def get_user(self, username: str) -> dict[str, Any] | None:
        try:
            name = normalise_username(username)
        except PasswordPolicyError:
            return None
        with self._session() as s:
            o = s.execute(select(Operator).where(Operator.username == name)).scalar()
            return self.operator_to_dict(o) if o else None

    def list_users(self) -> list[dict[str, Any]]:
        with self._session() as s:
            return [self.operator_to_dict(o) for o in s.execute(select(Operator).order_by(Operator.username)).scalars()]

    def _admins_left(self, s: Session, excluding: int) -> int:
        return int(s.execute(select(func.count()).select_from(Operator).where(
            Operator.role == "admin", Operator.disabled.is_(False), Operator.id != excluding)).scalar_one())

    def _user_row(self, s: Session, username: str) -> Operator:
        try:
            name = normalise_username(username)
        except PasswordPolicyError as exc:
            raise AuthError(str(exc)) from exc
        o = s.execute(select(Operator).where(Operator.username == name)).scalar()
        if o is None:
            raise AuthError(f"no user {name!r}")
        return o

    def update_user(self, username: str, *, role: str | None = None, password: str | None = None,
                    disabled: bool | None = None) -> dict[str, Any]:
        """Change role / password / disabled; a password change or disabling ends the user's sessions."""
        with self._session() as s, s.begin():
            o = self._user_row(s, username)
            if role is not None:
                check_role(role)
                if o.role == "admin" and role != "admin" and self._admins_left(s, o.id) == 0:
                    raise AuthError("refusing to demote the last admin")
                o.role = role
            if disabled is not None:
                if disabled and o.role == "admin" and self._admins_left(s, o.id) == 0:
                    raise AuthError("refusing to disable the last admin")
                o.disabled = bool(disabled)
            if password is not None:
                check_password(password, o.username)
                o.password_hash = self.passwords.hash(password)
                o.password_changed_at = _now()
            if password is not None or disabled or role is not None:
                self._end_sessions(s, o.id)
            out = self.operator_to_dict(o)
        if role is not None:
            self._cap_tokens(out["username"], role)
        self.clear_cache()
        return out

    def _cap_tokens(self, username: str, role: str) -> None:
        """After a demotion, tokens of the user lose what the new role does not allow."""
        allowed = scopes_for_role(role)
        with self._session() as s, s.begin():
            o = self._user_row(s, username)
            for t in s.execute(select(ApiToken).where(ApiToken.operator_id == o.id)).scalars():
                if role_rank(t.role) > role_rank(role):
                    t.role = role
                t.scopes = sorted(set(t.scopes or []) & allowed)

    def remove_user(self, username: str) -> None:
        """Delete the account (its sessions and tokens go with it); never the last admin."""
        with self._session() as s, s.begin():
            o = self._user_row(s, username)
            if o.role == "admin" and self._admins_left(s, o.id) == 0:
                raise AuthError("refusing to remove the last admin")
            s.execute(delete(OperatorSession).where(OperatorSession.operator_id == o.id))
            s.execute(delete(ApiToken).where(ApiToken.operator_id == o.id))
            s.delete(o)
        self.clear_cache()

    def verify_login(self, username: str, password: str) -> dict[str, Any] | None:
        """The account dict when the name and password match an enabled account, else None.

        Always runs one argon2 verification (against a dummy hash for unknown names).
        """
        try:
            name = normalise_username(username)
        except PasswordPolicyError:
            name = None
        with self._session() as s, s.begin():
            o = s.execute(select(Operator).where(Operator.username == name)).scalar() if name else None
            ok, rehash = self.passwords.verify(o.password_hash if o is not None else None, str(password))
            if not ok or o is None or o.disabled:
                return None
            if rehash:
                o.password_hash = self.passwords.hash(password)
            o.last_login_at = _now()
            return self.operator_to_dict(o) | {"id": o.id}

    # =============================================================== sessions
    def create_session(self, username: str, client: str | None = None, user_agent: str | None = None) \
            -> tuple[str, dict[str, Any]]:
        """A new session for the (already verified) user: ``(cookie value, info)``."""
        secret = secrets.token_urlsafe(32)
        now = _now()
        with self._session() as s, s.begin():
            o = self._user_row(s, username)
            row = OperatorSession(secret_hash=digest(secret), operator_id=o.id, created_at=now,
                                  expires_at=now + self.settings.session_max_s, last_seen_at=now,
                                  client=(client or "")[:64] or None, user_agent=(user_agent or "")[:256] or None)
            s.add(row)
            s.flush()
            info = {"id": row.id, "username": o.username, "role": o.role, "expires_at": row.expires_at}
        return secret, info

    def session_principal(self, secret: str) -> AuthPrincipal | None:
        """The principal of a live session cookie, else None (expired, idle, revoked, disabled user)."""
        if not secret or len(secret) > 256:
            return None
        h = digest(secret)
        cached = self._cached("s:" + h)
        if cached is not None:
            return cached
        now = _now()
        with self._session() as s:
            row = s.execute(select(OperatorSession, Operator).join(Operator, Operator.id == OperatorSession.operator_id)
                            .where(OperatorSession.secret_hash == h)).first()
            if row is None:
                return None
            sess, op = row
            if (sess.revoked_at is not None or now >= sess.expires_at or op.disabled
                    or now - sess.last_seen_at > self.settings.session_idle_s):
                return None
            if now - sess.last_seen_at > 60.0:
                s.execute(update(OperatorSession).where(OperatorSession.id == sess.id).values(last_seen_at=now))
                s.commit()
            p = AuthPrincipal.of_role(op.username, op.role, "session", operator_id=op.id, session_id=sess.id)
        self._remember("s:" + h, p)
        return p

    def revoke_session(self, secret: str) -> bool:
        h = digest(secret)
        with self._session() as s, s.begin():
            n = s.execute(update(OperatorSession).where(OperatorSession.secret_hash == h,
                                                        OperatorSession.revoked_at.is_(None))
                          .values(revoked_at=_now())).rowcount
        self.clear_cache()
        return bool(n)

    def _end_sessions(self, s: Session, operator_id: int) -> None:
        s.execute(update(OperatorSession).where(OperatorSession.operator_id == operator_id,
                                                OperatorSession.revoked_at.is_(None)).values(revoked_at=_now()))

    def purge_sessions(self, older_than_s: float = 7 * 86400.0) -> int:
        """Delete sessions that ended more than ``older_than_s`` ago; returns how many."""
        cut = _now() - older_than_s
        with self._session() as s, s.begin():
            return int(s.execute(delete(OperatorSession).where(
                (OperatorSession.expires_at < cut) | (OperatorSession.revoked_at < cut))).rowcount or 0)

    # ================================================================= tokens
    @staticmethod
    def token_to_dict(t: ApiToken, owner: str | None = None) -> dict[str, Any]:
        return {"token_id": t.token_id, "name": t.name, "owner": owner, "role": t.role, "scopes": list(t.scopes or []),
                "created_at": t.created_at, "created_by": t.created_by, "expires_at": t.expires_at,
                "revoked_at": t.revoked_at, "revoked_by": t.revoked_by, "last_used_at": t.last_used_at}

    def create_token(self, name: str, *, owner: str | None, role: str | None = None,
                     scopes: Iterable[str] | None = None, expires_days: float | None = None,
                     by: str = "system", parent: str | None = None) -> tuple[str, dict[str, Any]]:
        """A new token ``(secret string shown once, info)``.

        ``owner``: the operator it acts for (its role caps the token's); None = a service
        token (``role`` required). ``scopes``: default every scope the role allows; asking
        for one the role does not allow is refused.

        ``parent``: the ``token_id`` of the API token that asks for this one (a child token). A
        child never outranks nor outlives its parent: its role is at most the parent's, its scopes
        a subset of the parent's (default: the parent's), its expiry at most the parent's; it is
        refused while the parent is revoked or expired, and revoking the parent revokes it. The
        link is kept in ``created_by`` as ``token:<parent id> <who>`` (no schema change).
        """
        name = str(name).strip()[:128]
        if not name:
            raise AuthError("a token needs a name")
        days = self.settings.token_max_days if expires_days is None else float(expires_days)
        if not 0 < days <= self.settings.token_max_days:
            raise AuthError(f"expires_days must be in (0, {self.settings.token_max_days:g}]")
        token_id = secrets.token_hex(8)
        secret = secrets.token_urlsafe(32)
        now = _now()
        with self._session() as s, s.begin():
            operator_id = None
            if owner is not None:
                o = self._user_row(s, owner)
                if o.disabled:
                    raise AuthError(f"user {o.username!r} is disabled")
                role = role or o.role
                check_role(role)
                if role_rank(role) > role_rank(o.role):
                    raise AuthError(f"user {o.username!r} ({o.role}) cannot issue a {role} token")
                operator_id = o.id
            elif role is None:
                raise AuthError("a service token (no owner) needs a role")
            check_role(role)
            allowed = scopes_for_role(role)
            expires_at = now + days * 86400.0
            if parent is not None:
                p = self._live_parent(s, parent, now)
                if role_rank(role) > role_rank(p.role):
                    raise AuthError(f"a {p.role} token cannot issue a {role} token")
                allowed = allowed & frozenset(p.scopes or [])
                if p.expires_at is not None:
                    expires_at = min(expires_at, p.expires_at)
                by = f"token:{parent} {by}"
            want = set(allowed if scopes is None else scopes)
            bad = sorted(want - allowed)
            if bad:
                raise AuthError(f"scope(s) {', '.join(bad)} not allowed for role {role} "
                                f"(allowed: {', '.join(sorted(allowed))})")
            if not want:
                raise AuthError("a token needs at least one scope")
            row = ApiToken(token_id=token_id, secret_hash=digest(secret), name=name, operator_id=operator_id,
                           role=role, scopes=sorted(want), created_at=now, created_by=by[:128],
                           expires_at=expires_at)
            s.add(row)
        return f"{TOKEN_PREFIX}{token_id}_{secret}", self.token_to_dict(row, owner and normalise_username(owner))

    def _live_parent(self, s: Session, token_id: str, now: float) -> ApiToken:
        p = s.execute(select(ApiToken).where(ApiToken.token_id == token_id)).scalar()
        if p is None or p.revoked_at is not None or (p.expires_at is not None and now >= p.expires_at) \
                or not self._ancestors_alive(s, p, now):
            raise AuthError("the issuing token is no longer valid")
        return p

    @staticmethod
    def parent_id(t: ApiToken) -> str | None:
        """The ``token_id`` of the token that issued ``t`` (``created_by = "token:<id> ..."``), or None."""
        m = _PARENT.match(t.created_by or "")
        return m.group(1) if m else None

    def _ancestors_alive(self, s: Session, t: ApiToken, now: float) -> bool:
        """Every token up the chain of issuers exists, is unrevoked and unexpired (depth <= 16)."""
        seen = {t.token_id}
        pid = self.parent_id(t)
        for _ in range(16):
            if pid is None:
                return True
            p = s.execute(select(ApiToken).where(ApiToken.token_id == pid)).scalar()
            if p is None or p.revoked_at is not None or (p.expires_at is not None and now >= p.expires_at) \
                    or p.token_id in seen:
                return False
            seen.add(p.token_id)
            pid = self.parent_id(p)
        return False

    def token_principal(self, token: str) -> AuthPrincipal | None:
        """The principal of a valid, unexpired, unrevoked API token, else None."""
        if not token.startswith(TOKEN_PREFIX) or len(token) > 200:
            return None
        token_id, sep, secret = token[len(TOKEN_PREFIX):].partition("_")
        if not sep or len(token_id) != 16 or not secret:
            return None
        key = "t:" + digest(token)
        cached = self._cached(key)
        if cached is not None:
            return cached
        now = _now()
        with self._session() as s:
            row = s.execute(select(ApiToken, Operator).outerjoin(Operator, Operator.id == ApiToken.operator_id)
                            .where(ApiToken.token_id == token_id)).first()
            if row is None:
                return None
            t, op = row
            if not secrets.compare_digest(t.secret_hash, digest(secret)):
                return None
            if t.revoked_at is not None or (t.expires_at is not None and now >= t.expires_at):
                return None
            if t.operator_id is not None and (op is None or op.disabled):
                return None
            if not self._ancestors_alive(s, t, now):
                return None
            role = t.role if op is None or role_rank(t.role) <= role_rank(op.role) else op.role
            name = f"{op.username}/token:{t.name}" if op is not None else f"token:{t.name}"
            p = AuthPrincipal(name, implied_roles(role), "token", role,
                              frozenset(t.scopes or []) & scopes_for_role(role),
                              operator_id=t.operator_id, token_id=t.token_id)
            if t.last_used_at is None or now - t.last_used_at > 60.0:
                s.execute(update(ApiToken).where(ApiToken.id == t.id).values(last_used_at=now))
                s.commit()
        self._remember(key, p)
        return p

    def list_tokens(self, owner: str | None = None, include_revoked: bool = True) -> list[dict[str, Any]]:
        with self._session() as s:
            stmt = select(ApiToken, Operator.username).outerjoin(Operator, Operator.id == ApiToken.operator_id)
            if owner is not None:
                stmt = stmt.where(Operator.username == normalise_username(owner))
            if not include_revoked:
                stmt = stmt.where(ApiToken.revoked_at.is_(None))
            return [self.token_to_dict(t, u) for t, u in s.execute(stmt.order_by(ApiToken.created_at)).all()]

    def get_token(self, token_id: str) -> dict[str, Any] | None:
        with self._session() as s:
            row = s.execute(select(ApiToken, Operator.username).outerjoin(Operator, Operator.id == ApiToken.operator_id)
                            .where(ApiToken.token_id == token_id)).first()
            return self.token_to_dict(*row) if row else None

    def revoke_token(self, token_id: str, by: str = "system") -> bool:
        """Revoke (idempotent) the token and every token it issued, down the chain; False when no
        such token."""
        now = _now()
        with self._session() as s, s.begin():
            t = s.execute(select(ApiToken).where(ApiToken.token_id == token_id)).scalar()
            if t is None:
                return False
            todo, done = [t], set()
            while todo and len(done) < 100000:
                cur = todo.pop()
                if cur.token_id in done:
                    continue
                done.add(cur.token_id)
                if cur.revoked_at is None:
                    cur.revoked_at = now
                    cur.revoked_by = by if cur is t else f"{by} (parent {token_id})"[:128]
                todo.extend(s.execute(select(ApiToken).where(
                    ApiToken.created_by.like(f"token:{cur.token_id}%"))).scalars())
        self.clear_cache()
        return True

    # ================================================================== cache
    def _cached(self, key: str) -> AuthPrincipal | None:
        if self.settings.cache_s <= 0:
            return None
        with self._cache_lock:
            hit = self._cache.get(key)
            if hit is None:
                return None
            if time.monotonic() > hit[1]:
                del self._cache[key]
                return None
            return hit[0]

    def _remember(self, key: str, p: AuthPrincipal) -> None:
        if self.settings.cache_s <= 0:
            return
        with self._cache_lock:
            if len(self._cache) > 10000:
                self._cache.clear()
            self._cache[key] = (p, time.monotonic() + self.settings.cache_s)

    def clear_cache(self) -> None:
        with self._cache_lock:
            self._cache.clear()

    # ================================================================== audit
    def audit(self, actor: str, action: str, *, kind: str = "system", target: str | None = None,
              status: int | None = None, client: str | None = None, details: dict[str, Any] | None = None) -> None:
        """Record one state change; never raises (journal on disk while the database refuses)."""
        row = {"at": _now(), "actor": str(actor)[:128], "actor_kind": kind[:16], "action": action[:64],
               "target": None if target is None else str(target)[:512], "status": status,
               "client": None if client is None else str(client)[:64], "details": details}
        pending = self._journal_rows()
        try:
            with self._session() as s, s.begin():
                for r in pending + [row]:
                    s.add(AuditEntry(**r))
        except SQLAlchemyError as exc:
            self._journal_append(row, exc)
            return
        if pending:
            self._journal_clear()
            log.info("audit: %d journaled entries written", len(pending))

    def _journal_rows(self) -> list[dict[str, Any]]:
        if self.journal is None or not self.journal.is_file():
            return []
        out = []
        with self._journal_lock:
            for line in self.journal.read_text(encoding="utf-8").splitlines():
                try:
                    out.append(json.loads(line))
                except json.JSONDecodeError:
                    log.error("%s: torn audit journal line skipped", self.journal)
        return out

    def _journal_append(self, row: dict[str, Any], exc: Exception) -> None:
        if self.journal is None:
            log.error("audit entry lost (database: %s): %s", str(exc).splitlines()[0][:200], row)
            return
        with self._journal_lock:
            try:
                self.journal.parent.mkdir(parents=True, exist_ok=True)
                with open(self.journal, "a", encoding="utf-8") as f:
                    f.write(json.dumps(row, default=str) + "\n")
                    f.flush()
                    os.fsync(f.fileno())
                log.warning("audit: database unavailable (%s); entry journaled to %s",
                            str(exc).splitlines()[0][:200], self.journal)
            except OSError as exc2:
                log.critical("audit entry lost (database: %s; journal: %s): %s", exc, exc2, row)

    def _journal_clear(self) -> None:
        with self._journal_lock:
            if self.journal is not None and self.journal.is_file():
                self.journal.unlink()

    def list_audit(self, *, actor: str | None = None, action: str | None = None, since: float | None = None,
                   limit: int = 100, offset: int = 0) -> tuple[list[dict[str, Any]], int]:
        with self._session() as s:
            stmt = select(AuditEntry)
            if actor:
                stmt = stmt.where(AuditEntry.actor == actor)
            if action:
                stmt = stmt.where(AuditEntry.action.like(action.replace("*", "%")))
            if since is not None:
                stmt = stmt.where(AuditEntry.at >= since)
            total = int(s.execute(select(func.count()).select_from(stmt.subquery())).scalar_one())
            rows = s.execute(stmt.order_by(AuditEntry.id.desc()).offset(offset).limit(limit)).scalars()
            return [{"id": r.id, "at": r.at, "actor": r.actor, "actor_kind": r.actor_kind, "action": r.action,
                     "target": r.target, "status": r.status, "client": r.client, "details": r.details}
                    for r in rows], total
