"""Loiter on threat: hold the aircraft over a new in-right-of-way intruder (thesis 6.3.6).

Policy ``GCSSettings.loiter_on_threat.policy``:

- ``off``: the station never asks; an operator can still send ``loiter`` (vehicle commands);
- ``confirm`` (default): every new alert (status ``new``; every station alert is an intruder
  in the right-of-way) is offered to the operators: the dashboard shows "Loiter over it" on the
  alert, which calls ``POST /api/v1/alerts/{id}/loiter`` (:mod:`gcs.api.loiter`, audited by the
  HTTP audit middleware with the operator's name);
- ``auto``: the station sends the command itself when the alert row is committed, and writes
  an audit row with actor ``system`` (kind ``system``, action ``alert.loiter.auto``) for it, and one
  for its acknowledgement.

The command is the link's ``loiter`` with a target: ``{"north", "east", "hold_s", "alert_id"}``
-- the alert's position estimate in the vehicle's local NED frame (the frame of the poses the
aircraft sends, so no conversion happens on the way) and the hold time. The aircraft
(:meth:`onboard.navigation.navigator.Navigator.request_hold_at`) flies over the target, holds
there ``hold_s`` s or until the operator's ``resume``, then resumes the course. A ``permitted``
alert (a works zone) is never acted on.

Difference from the thesis: in 6.3.6 the aircraft itself loiters when it detects a threat,
circling (Eq. 6-7, fixed-wing) or hovering *where it is*, for as long as the threat is there,
and only a ground decision ends it. Here detection runs on the ground (the aircraft only finds
the pipe), so the decision is the station's, after the tracker has confirmed the alert (two
frames, a fraction of a second later); the aircraft holds *over the intruder* (a position
target, a better view of it for the operator and the evidence clip than wherever the aircraft
was when it saw it), for a bounded time (``hold_s``: an unattended aircraft never hovers until
its battery is gone over one excavator), and the operator decides (``confirm``) unless the
operators chose ``auto``.
"""

from __future__ import annotations

import logging
import math
import time
from typing import Any

from sqlalchemy.orm import Session

from gcs.config import LoiterOnThreatSettings
from gcs.db.models import AuditEntry

__all__ = ["LoiterError", "ThreatLoiter", "loiter_params"]

log = logging.getLogger(__name__)


class LoiterError(Exception):
    """The loiter command cannot be sent: ``status`` is the HTTP status that says why."""

    def __init__(self, status: int, message: str) -> None:
        super().__init__(message)
        self.status = status


def loiter_params(alert: dict[str, Any], hold_s: float, alert_id: int) -> dict[str, Any]:
    """The link command's parameters for an alert (its local NED north/east, m); raises LoiterError."""
    n, e = alert.get("north"), alert.get("east")
    if n is None or e is None or not (math.isfinite(float(n)) and math.isfinite(float(e))):
        raise LoiterError(409, f"alert {alert_id} has no position in the local NED frame (no pose)")
    return {"north": round(float(n), 4), "east": round(float(e), 4), "hold_s": float(hold_s), "alert_id": int(alert_id)}


class ThreatLoiter:
    """The station's side of loiter on threat (module doc)."""

    def __init__(self, station: Any, settings: LoiterOnThreatSettings) -> None:
        self.station = station
        self.settings = settings
        self.sent: list[dict[str, Any]] = []  # every command sent, with its outcome (tests, report)

    def on_new_alert(self, alert_id: int, data: dict[str, Any]) -> None:
        """A new (not permitted) alert was committed (database writer thread)."""
        policy = self.settings.policy
        if policy == "off" or not data.get("in_row", True):
            return
        if policy == "confirm":
            self.station.bus.publish("alert.loiter_offer", {"alert_id": alert_id, "vehicle_id": data["vehicle_id"],
                                                            "hold_s": self.settings.hold_s}, replay=False)
            return
        try:
            self.send(alert_id, data, actor="system", actor_kind="system")
        except LoiterError as exc:
            log.warning("alert %d: automatic loiter not sent (%s)", alert_id, exc)
            self.audit("system", "system", "alert.loiter.auto", alert_id, exc.status, {"error": str(exc)})

    def send(self, alert_id: int, alert: dict[str, Any], actor: str, actor_kind: str,
             hold_s: float | None = None) -> dict[str, Any]:
        """Send ``loiter`` over the alert to its vehicle; returns what was sent. Raises LoiterError."""
        vid = str(alert["vehicle_id"])
        params = loiter_params(alert, hold_s if hold_s is not None else self.settings.hold_s, alert_id)
        st = self.station.vehicle(vid)
        if st is None or not st.online:  # first, as the vehicle command route: the caller's problem (409)
            raise LoiterError(409, f"vehicle {vid!r} is not online")
        rx = self.station.receiver
        if rx is None or not hasattr(rx, "send_command"):
            raise LoiterError(503, "no link receiver running")
        record: dict[str, Any] = {"alert_id": alert_id, "vehicle_id": vid, "params": params, "actor": actor,
                                  "t": time.time(), "result": None}

        def on_ack(ack: Any) -> None:
            result = getattr(getattr(ack, "result", None), "name", str(getattr(ack, "result", ack))).lower()
            record["result"] = result
            self.station.bus.publish("command.ack", {"vehicle_id": vid, "command": "loiter", "alert_id": alert_id,
                                                     "result": result, "message": getattr(ack, "message", None)})
            if actor_kind == "system":
                self.audit(actor, actor_kind, "alert.loiter.ack", alert_id, None,
                           {"result": result, "message": getattr(ack, "message", None)})

        try:
            fut = rx.send_command(vid, "loiter", params, on_ack=on_ack, wait=False)
        except ValueError as exc:
            raise LoiterError(422, str(exc)) from exc
        except (OSError, RuntimeError) as exc:
            raise LoiterError(503, f"command not sent: {exc}") from exc
        record["command_id"] = getattr(fut, "command_id", None)
        self.sent.append(record)
        if actor_kind == "system":
            self.audit(actor, actor_kind, "alert.loiter.auto", alert_id, 202, {"vehicle_id": vid, **params})
        log.info("%s: loiter over alert %d sent to %s (%s)", actor, alert_id, vid, params)
        return {"alert_id": alert_id, "vehicle_id": vid, "command": "loiter", "args": params,
                "command_id": record["command_id"], "status": "sent"}

    def audit(self, actor: str, kind: str, action: str, alert_id: int, status: int | None,
              details: dict[str, Any]) -> None:
        """One audit row (``audit_log``, as :meth:`gcs.auth.store.AuthStore.audit` writes them);
        never raises: with the database down the command still goes and the failure is logged."""
        try:
            with Session(self.station.engine) as s, s.begin():
                s.add(AuditEntry(at=time.time(), actor=actor[:128], actor_kind=kind[:16], action=action[:64],
                                 target=f"/api/v1/alerts/{alert_id}", status=status, client=None, details=details))
        except Exception as exc:  # noqa: BLE001
            log.error("audit row %s for alert %d not written (%s)", action, alert_id, str(exc).splitlines()[0][:200])
