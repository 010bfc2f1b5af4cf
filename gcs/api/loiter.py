"""``GET/POST /api/v1/alerts/{id}/loiter``: loiter over an alert's intruder (:mod:`gcs.zones.loiter`).

``GET`` tells the dashboard whether to offer "Loiter over it" (the station's policy, the hold
time, and whether this alert can be flown to: a local NED position, its vehicle online);
``POST`` (operator; audited by the HTTP audit middleware) sends the vehicle the link's ``loiter``
with the alert's position as target, whatever the policy (an operator may always ask). The
vehicle's acknowledgement arrives as a ``command.ack`` event.
"""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Depends, HTTPException, Request
from fastapi import Path as FastAPIPath
from pydantic import BaseModel, Field
from sqlalchemy.orm import Session

from gcs.auth.deps import require
from gcs.db.models import Alert
from gcs.zones.loiter import LoiterError

__all__ = ["LoiterBody", "LoiterOffer", "LoiterSent", "router"]

router = APIRouter(prefix="/api/v1", tags=["alerts"])
Viewer = Annotated[Any, Depends(require("viewer"))]
Operator = Annotated[Any, Depends(require("operator"))]
AlertId = Annotated[int, FastAPIPath(ge=1, le=2**63 - 1)]


class LoiterOffer(BaseModel):
    alert_id: int
    policy: str
    hold_s: float
    available: bool
    reason: str | None = None


class LoiterBody(BaseModel):
    model_config = {"extra": "forbid"}

    hold_s: float | None = Field(None, gt=0, le=3600, description="hold time, s (default: the station's)")


class LoiterSent(BaseModel):
    alert_id: int
    vehicle_id: str
    command: str
    args: dict[str, Any]
    command_id: int | None
    status: str


def _alert(request: Request, alert_id: int) -> dict[str, Any]:
    with Session(request.app.state.engine) as s:
        a = s.get(Alert, alert_id)
        if a is None:
            raise HTTPException(404, f"alert {alert_id} not found")
        return {"vehicle_id": a.vehicle_id, "north": a.north, "east": a.east, "active": a.active, "status": a.status}


@router.get("/alerts/{alert_id}/loiter", summary="Can the aircraft loiter over this alert?",
            response_model=LoiterOffer)
def loiter_offer(request: Request, alert_id: AlertId, _: Viewer) -> LoiterOffer:
    station = request.app.state.station
    s = station.threat_loiter.settings
    a = _alert(request, alert_id)
    st = station.vehicle(a["vehicle_id"])
    reason = None
    if a["north"] is None or a["east"] is None:
        reason = "no local NED position"
    elif st is None or not st.online:
        reason = "vehicle offline"
    elif not a["active"]:
        reason = "intruder no longer in view"
    return LoiterOffer(alert_id=alert_id, policy=s.policy, hold_s=s.hold_s, available=reason is None, reason=reason)


@router.post("/alerts/{alert_id}/loiter", summary="Loiter over the alert's intruder (operator; audited)",
             status_code=202, response_model=LoiterSent)
def loiter_over(request: Request, alert_id: AlertId, body: LoiterBody, who: Operator) -> LoiterSent:
    station = request.app.state.station
    a = _alert(request, alert_id)
    try:
        sent = station.threat_loiter.send(alert_id, a, actor=getattr(who, "name", "operator"),
                                          actor_kind=getattr(who, "kind", "operator") or "operator",
                                          hold_s=body.hold_s)
    except LoiterError as exc:
        raise HTTPException(exc.status, str(exc)) from exc
    return LoiterSent(**sent)
