"""Tables of operator authentication — defined with the rest of the schema in :mod:`gcs.db.models`
(one metadata, one chain of Alembic migrations: ``migrations/versions/0002_operators_and_audit.py``):
operators, their sessions, API tokens, the audit trail of every state change, and the register of
vehicle link keys."""

from gcs.db.models import ApiToken, AuditEntry, Base, Operator, OperatorSession, VehicleKey

AuthBase = Base
AUTH_TABLES = (Operator.__table__, OperatorSession.__table__, ApiToken.__table__, AuditEntry.__table__,
               VehicleKey.__table__)

__all__ = ["AUTH_TABLES", "ApiToken", "AuditEntry", "AuthBase", "Operator", "OperatorSession", "VehicleKey"]
