"""``/api/v1/admin`` (admin role, ``admin`` scope): operator accounts, the audit trail, vehicle
link keys (issue, rotate, retire) and retention (settings, last report, run now). Every change
writes a detailed audit row (:func:`gcs.auth.routes._audit`)."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Body, Depends, HTTPException, Query, Request

from gcs.api.deps import Admin
from gcs.api.schemas import (
    AuditPage,
    KeyIssued,
    KeyList,
    KeyRetired,
    KeyRotated,
    RetentionOut,
    RetentionReportOut,
    RetentionUpdated,
    UserList,
    UserOut,
    UserRemoved,
)
from gcs.auth.passwords import PasswordPolicyError
from gcs.auth.policy import ROLES
from gcs.auth.routes import (
    KeyBody,
    RetentionPatch,
    RotateBody,
    UserBody,
    UserPatch,
    _audit,
    _key_id,
    _store,
    _username,
    _vehicle_id,
)
from gcs.auth.store import AuthError

__all__ = ["router"]

router = APIRouter(prefix="/api/v1", tags=["admin"])

# ------------------------------------------------------------- users
@router.get("/admin/users", response_model=UserList, summary="Operator accounts")
def list_users(request: Request, _: Admin) -> dict[str, Any]:
    return {"items": _store(request).list_users(), "roles": list(ROLES)}

@router.post("/admin/users", status_code=201, response_model=UserOut, summary="Add an operator account")
def add_user(request: Request, body: UserBody, who: Admin) -> dict[str, Any]:
    try:
        user = _store(request).add_user(body.username, body.role, body.password, by=who.name)
    except PasswordPolicyError as exc:
        raise HTTPException(422, str(exc)) from exc
    except AuthError as exc:
        raise HTTPException(409, str(exc)) from exc
    _audit(request, "user.add", user["username"], 201, {"role": user["role"]})
    return user

@router.patch("/admin/users/{username}", response_model=UserOut, summary="Change role, password or disabled")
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

@router.delete("/admin/users/{username}", response_model=UserRemoved, summary="Remove an operator account")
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

@router.get("/admin/audit", response_model=AuditPage, summary="The audit trail, newest first")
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

@router.get("/admin/vehicle-keys", response_model=KeyList, summary="Vehicle link keys (no key material)")
def list_keys(request: Request, _: Admin, retired: bool = False) -> dict[str, Any]:
    return {"items": _keys(request).list(include_retired=retired)}

@router.post("/admin/vehicle-keys", status_code=201, response_model=KeyIssued,
        summary="Issue a link key for a vehicle (the key file is returned once)")
def issue_key(request: Request, body: KeyBody, who: Admin) -> dict[str, Any]:
    try:
        entry = _keys(request).issue(body.vehicle_id, by=who.name, note=body.note)
    except ValueError as exc:
        raise HTTPException(422, str(exc)) from exc
    _audit(request, "vehicle_key.issue", f"{entry.vehicle_id}:{entry.key_id}", 201)
    return {"key_file": entry.to_json(), "key_id": entry.key_id, "vehicle_id": entry.vehicle_id}

@router.post("/admin/vehicle-keys/{vehicle_id}/rotate", status_code=201, response_model=KeyRotated,
        summary="Rotate a vehicle's link key (old keys retire after the grace period)")
def rotate_key(request: Request, vehicle_id: Annotated[str, Depends(_vehicle_id)], who: Admin,
               body: Annotated[RotateBody | None, Body()] = None) -> dict[str, Any]:
    try:
        entry, old = _keys(request).rotate(vehicle_id, by=who.name, grace_s=body.grace_s if body else None)
    except ValueError as exc:
        raise HTTPException(422, str(exc)) from exc
    _audit(request, "vehicle_key.rotate", f"{vehicle_id}:{entry.key_id}", 201, {"retiring": old})
    return {"key_file": entry.to_json(), "key_id": entry.key_id, "vehicle_id": vehicle_id, "retiring": old}

@router.delete("/admin/vehicle-keys/{key_id}", response_model=KeyRetired, summary="Retire a link key now")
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

@router.get("/admin/retention", response_model=RetentionOut, summary="Retention settings and the last run's report")
def get_retention(request: Request, _: Admin) -> dict[str, Any]:
    job = _retention(request)
    return {"settings": job.settings.model_dump(), "last": job.last_report_dict()}

@router.put("/admin/retention", response_model=RetentionUpdated, summary="Change retention settings (until restart)")
def put_retention(request: Request, body: RetentionPatch, who: Admin) -> dict[str, Any]:
    job = _retention(request)
    try:
        new = job.update_settings(body.model_dump())
    except ValueError as exc:
        raise HTTPException(422, str(exc).splitlines()[0]) from exc
    _audit(request, "retention.settings", None, 200, new.model_dump())
    return {"settings": new.model_dump()}

@router.post("/admin/retention/run", response_model=RetentionReportOut, summary="Run retention now")
def run_retention(request: Request, who: Admin) -> dict[str, Any]:
    report = _retention(request).run_once()
    _audit(request, "retention.run", None, 200, report.to_dict())
    return report.to_dict()

