"""``python -m gcs users|tokens|keys ...``: accounts, API tokens and vehicle link keys from the shell.

They work on the database and data directory of the ground station's configuration (``--config``,
``GCS_*`` environment, or ``--data-dir`` / ``--database-url``), with or without a running server,
and every change goes into the audit trail as ``cli:<login name>``::

    python -m gcs users add alice --role operator        # asks for the password (or --password-stdin)
    python -m gcs users list | remove NAME | passwd NAME | set-role NAME ROLE | disable NAME | enable NAME
    python -m gcs tokens create --name export --user alice --scope alerts:read --scope alerts:export --days 90
    python -m gcs tokens create --name prometheus --service --role viewer --scope metrics:read
    python -m gcs tokens list [--user NAME] | revoke TOKEN_ID
    python -m gcs keys issue uav1 --out uav1.key | rotate uav1 --out uav1.key [--grace S] | retire KEY_ID | list
"""

from __future__ import annotations

import argparse
import getpass
import json
import os
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from gcs.auth.passwords import PasswordPolicyError
from gcs.auth.policy import ROLES, SCOPES
from gcs.auth.store import AuthError, AuthStore

__all__ = ["keys_main", "tokens_main", "users_main"]


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--config", help="ground station JSON config file")
    p.add_argument("--data-dir", help="data directory (default ./var)")
    p.add_argument("--database-url", help="SQLAlchemy URL (default sqlite:///DATA_DIR/gcs.db)")
    p.add_argument("--json", action="store_true", help="machine-readable output")


def _actor() -> str:
    try:
        who = getpass.getuser()
    except (KeyError, OSError):
        who = str(os.getuid()) if hasattr(os, "getuid") else "?"
    return f"cli:{who}"


def _open(args: argparse.Namespace) -> tuple[Any, AuthStore]:
    from gcs.config import load_settings
    from gcs.db.engine import make_engine, upgrade

    settings = load_settings(args.config, data_dir=args.data_dir, database_url=args.database_url)
    settings.data_dir.mkdir(parents=True, exist_ok=True)
    engine = make_engine(settings.db_url, settings.db.busy_timeout_ms, settings.db.sqlite_synchronous)
    upgrade(engine)
    from gcs.auth.install import _auth_settings

    store = AuthStore(engine, _auth_settings(settings), settings.data_dir)
    from sqlalchemy import inspect

    if not inspect(engine).has_table("operators"):
        store.ensure_schema()
    return settings, store


def _run(fn: Callable[[], int], prog: str) -> int:
    try:
        return fn()
    except (AuthError, PasswordPolicyError, ValueError) as exc:
        print(f"{prog}: {exc}", file=sys.stderr)
        return 1
    except Exception as exc:  # noqa: BLE001 - one clear line (database unreachable, ...)
        print(f"{prog}: {type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}", file=sys.stderr)
        return 1


def _read_password(args: argparse.Namespace, username: str) -> str:
    if getattr(args, "password_stdin", False):
        pw = sys.stdin.readline().rstrip("\n")
        if not pw:
            raise ValueError("no password on standard input")
        return pw
    if not sys.stdin.isatty():
        raise ValueError("no terminal to ask for the password: use --password-stdin")
    pw = getpass.getpass(f"password for {username}: ")
    if getpass.getpass("again: ") != pw:
        raise ValueError("the passwords differ")
    return pw


def _table(rows: list[dict[str, Any]], cols: list[str]) -> str:
    if not rows:
        return "(none)"
    cells = [[("" if r.get(c) is None else str(r.get(c))) for c in cols] for r in rows]
    widths = [max(len(c), *(len(x[i]) for x in cells)) for i, c in enumerate(cols)]
    lines = ["  ".join(c.ljust(w) for c, w in zip(cols, widths, strict=True))]
    lines += ["  ".join(x.ljust(w) for x, w in zip(row, widths, strict=True)) for row in cells]
    return "\n".join(lines)


# ====================================================================== users
def users_main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog="python -m gcs users", description="operator accounts")
    sub = p.add_subparsers(dest="cmd", required=True)
    a = sub.add_parser("add", help="add an account")
    a.add_argument("username")
    a.add_argument("--role", choices=ROLES, required=True)
    a.add_argument("--password-stdin", action="store_true", help="read the password from standard input")
    sub.add_parser("list", help="list accounts")
    r = sub.add_parser("remove", help="remove an account (its sessions and tokens go too)")
    r.add_argument("username")
    pw = sub.add_parser("passwd", help="set a new password (ends the user's sessions)")
    pw.add_argument("username")
    pw.add_argument("--password-stdin", action="store_true")
    sr = sub.add_parser("set-role", help="change an account's role")
    sr.add_argument("username")
    sr.add_argument("role", choices=ROLES)
    for name in ("disable", "enable"):
        x = sub.add_parser(name, help=f"{name} an account")
        x.add_argument("username")
    for sp in sub.choices.values():
        _common(sp)
    args = p.parse_args(argv)

    def run() -> int:
        _, store = _open(args)
        actor = _actor()
        if args.cmd == "list":
            users = store.list_users()
            print(json.dumps(users, indent=2) if args.json else _table(
                users, ["username", "role", "disabled", "created_by", "last_login_at"]))
            return 0
        if args.cmd == "add":
            user = store.add_user(args.username, args.role, _read_password(args, args.username), by=actor)
            store.audit(actor, "user.add", kind="cli", target=user["username"], details={"role": user["role"]})
            print(f"added {user['username']} ({user['role']})")
            return 0
        if args.cmd == "remove":
            store.remove_user(args.username)
            store.audit(actor, "user.remove", kind="cli", target=args.username)
            print(f"removed {args.username}")
            return 0
        if args.cmd == "passwd":
            store.update_user(args.username, password=_read_password(args, args.username))
            store.audit(actor, "user.update", kind="cli", target=args.username, details={"password_changed": True})
            print(f"password of {args.username} changed; its sessions ended")
            return 0
        if args.cmd == "set-role":
            store.update_user(args.username, role=args.role)
            store.audit(actor, "user.update", kind="cli", target=args.username, details={"role": args.role})
            print(f"{args.username} is now {args.role}")
            return 0
        disabled = args.cmd == "disable"
        store.update_user(args.username, disabled=disabled)
        store.audit(actor, "user.update", kind="cli", target=args.username, details={"disabled": disabled})
        print(f"{args.username} {'disabled' if disabled else 'enabled'}")
        return 0

    return _run(run, "gcs users")


# ===================================================================== tokens
def tokens_main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog="python -m gcs tokens", description="scoped, revocable API tokens")
    sub = p.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("create", help="create a token (printed once)")
    c.add_argument("--name", required=True)
    who = c.add_mutually_exclusive_group(required=True)
    who.add_argument("--user", help="the operator the token acts for (its role caps the token)")
    who.add_argument("--service", action="store_true", help="a token of no operator (needs --role)")
    c.add_argument("--role", choices=ROLES, help="default: the user's role")
    c.add_argument("--scope", action="append", choices=sorted(SCOPES), help="repeatable; default: all the role allows")
    c.add_argument("--days", type=float, default=None, help="lifetime in days (default: the longest allowed)")
    ls = sub.add_parser("list", help="list tokens")
    ls.add_argument("--user")
    rv = sub.add_parser("revoke", help="revoke a token by its id")
    rv.add_argument("token_id")
    for sp in sub.choices.values():
        _common(sp)
    args = p.parse_args(argv)

    def run() -> int:
        _, store = _open(args)
        actor = _actor()
        if args.cmd == "create":
            secret, info = store.create_token(args.name, owner=None if args.service else args.user, role=args.role,
                                              scopes=args.scope, expires_days=args.days, by=actor)
            store.audit(actor, "token.create", kind="cli", target=info["token_id"],
                        details={"name": info["name"], "owner": info["owner"], "role": info["role"],
                                 "scopes": info["scopes"]})
            if args.json:
                print(json.dumps({"token": secret, **info}, indent=2))
            else:
                print(secret)
                print(f"# token id {info['token_id']}, role {info['role']}, scopes {','.join(info['scopes'])}; "
                      "shown only now", file=sys.stderr)
            return 0
        if args.cmd == "list":
            items = store.list_tokens(args.user)
            print(json.dumps(items, indent=2) if args.json else _table(
                [dict(t, scopes=",".join(t["scopes"])) for t in items],
                ["token_id", "name", "owner", "role", "scopes", "expires_at", "revoked_at"]))
            return 0
        if not store.revoke_token(args.token_id, by=actor):
            raise ValueError(f"no token {args.token_id}")
        store.audit(actor, "token.revoke", kind="cli", target=args.token_id)
        print(f"revoked {args.token_id}")
        return 0

    return _run(run, "gcs tokens")


# ======================================================================= keys
def keys_main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog="python -m gcs keys", description="vehicle link keys (DATA_DIR/vehicle-keys)")
    sub = p.add_subparsers(dest="cmd", required=True)
    i = sub.add_parser("issue", help="issue a key for a vehicle; writes the aircraft's key file")
    i.add_argument("vehicle")
    i.add_argument("--out", required=True, help="key file for the aircraft (mode 0600)")
    r = sub.add_parser("rotate", help="issue a new key; the old ones retire after the grace period")
    r.add_argument("vehicle")
    r.add_argument("--out", required=True)
    r.add_argument("--grace", type=float, default=None, help="seconds the old key is still accepted")
    t = sub.add_parser("retire", help="stop accepting a key now")
    t.add_argument("key_id", type=lambda s: int(s, 0))
    ls = sub.add_parser("list", help="list keys (no key material)")
    ls.add_argument("--retired", action="store_true")
    for sp in sub.choices.values():
        _common(sp)
    args = p.parse_args(argv)

    def run() -> int:
        from gcs.auth.vehicle_keys import VehicleKeyStore
        from onboard.link.auth import write_key_file

        settings, store = _open(args)
        from gcs.auth.install import key_store_dir

        keys = VehicleKeyStore(key_store_dir(settings), store.engine, store.settings.key_rotation_grace_s)
        actor = _actor()
        if args.cmd == "list":
            items = keys.list(include_retired=args.retired)
            print(json.dumps(items, indent=2) if args.json else _table(
                [dict(k, key_id=f"{k['key_id']} (0x{k['key_id']:08x})") for k in items],
                ["key_id", "vehicle_id", "active", "created_by", "retire_at", "retired_at"]))
            return 0
        if args.cmd == "retire":
            if not keys.retire(args.key_id, by=actor):
                raise ValueError(f"no key {args.key_id}")
            store.audit(actor, "vehicle_key.retire", kind="cli", target=str(args.key_id))
            print(f"retired key {args.key_id}; running ground stations stop accepting it within seconds")
            return 0
        out = Path(args.out)
        if out.exists():
            raise ValueError(f"{out}: already exists (refusing to overwrite a key)")
        if args.cmd == "issue":
            entry, old = keys.issue(args.vehicle, by=actor), []
        else:
            entry, old = keys.rotate(args.vehicle, by=actor, grace_s=args.grace)
        write_key_file(entry, out)
        store.audit(actor, f"vehicle_key.{args.cmd}", kind="cli", target=f"{entry.vehicle_id}:{entry.key_id}",
                    details={"retiring": old} if old else None)
        print(f"key {entry.key_id} (0x{entry.key_id:08x}) for {entry.vehicle_id} written to {out}"
              + (f"; retiring {', '.join(map(str, old))}" if old else ""))
        return 0

    return _run(run, "gcs keys")
