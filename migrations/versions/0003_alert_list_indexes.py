"""alert list indexes (GET /alerts with 100 000 alerts: filter + time order off one index)

Revision ID: 0003
Revises: 0002
Create Date: 2026-12-13 04:58:24.587346
"""

from __future__ import annotations

from collections.abc import Sequence

from alembic import op

revision: str = '0003'
down_revision: str | None = '0002'
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None


def upgrade() -> None:
    with op.batch_alter_table('alerts', schema=None) as batch_op:
        batch_op.create_index('ix_alerts_class_first_seen', ['class_name', 'first_seen'], unique=False)
        batch_op.create_index('ix_alerts_status_class_first_seen', ['status', 'class_name', 'first_seen'], unique=False)
        batch_op.create_index('ix_alerts_status_first_seen', ['status', 'first_seen'], unique=False)
        batch_op.create_index('ix_alerts_vehicle_first_seen', ['vehicle_id', 'first_seen'], unique=False)
        batch_op.create_index('ix_alerts_last_first_seen', ['last_seen', 'first_seen'], unique=False)


def downgrade() -> None:
    with op.batch_alter_table('alerts', schema=None) as batch_op:
        batch_op.drop_index('ix_alerts_last_first_seen')
        batch_op.drop_index('ix_alerts_vehicle_first_seen')
        batch_op.drop_index('ix_alerts_status_first_seen')
        batch_op.drop_index('ix_alerts_status_class_first_seen')
        batch_op.drop_index('ix_alerts_class_first_seen')

