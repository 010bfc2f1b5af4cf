"""alert assignment (issue 20 item 8): alerts.assigned_to, the assignee before/after in the history

Revision ID: 0007_alert_assignment
Revises: 0006_clips_zones
Create Date: 2026-12-21 22:05:00
"""

from __future__ import annotations

from collections.abc import Sequence

import sqlalchemy as sa
from alembic import op

revision: str = '0007_alert_assignment'
down_revision: str | None = '0006_clips_zones'
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None


def upgrade() -> None:
    with op.batch_alter_table('alerts', schema=None) as batch_op:
        batch_op.add_column(sa.Column('assigned_to', sa.String(length=64), nullable=True))
        batch_op.create_index(batch_op.f('ix_alerts_assigned_to'), ['assigned_to'], unique=False)
    with op.batch_alter_table('alert_status_changes', schema=None) as batch_op:
        batch_op.add_column(sa.Column('old_assigned_to', sa.String(length=64), nullable=True))
        batch_op.add_column(sa.Column('new_assigned_to', sa.String(length=64), nullable=True))


def downgrade() -> None:
    with op.batch_alter_table('alert_status_changes', schema=None) as batch_op:
        batch_op.drop_column('new_assigned_to')
        batch_op.drop_column('old_assigned_to')
    with op.batch_alter_table('alerts', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_alerts_assigned_to'))
        batch_op.drop_column('assigned_to')
