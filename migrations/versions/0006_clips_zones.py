"""evidence clips and permitted-works zones (issue 17: gcs.clips, gcs.zones)

Revision ID: 0006_clips_zones
Revises: 0005_webhooks
Create Date: 2026-12-21 20:45:00
"""

from __future__ import annotations

from collections.abc import Sequence

import sqlalchemy as sa
from alembic import op

revision: str = '0006_clips_zones'
down_revision: str | None = '0005_webhooks'
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None


def upgrade() -> None:
    op.create_table('alert_clips',
    sa.Column('id', sa.Integer(), autoincrement=True, nullable=False),
    sa.Column('alert_id', sa.Integer(), nullable=False),
    sa.Column('path', sa.String(length=512), nullable=False),
    sa.Column('codec', sa.String(length=16), nullable=False),
    sa.Column('frames', sa.Integer(), nullable=False),
    sa.Column('t_start', sa.Double(), nullable=False),
    sa.Column('t_end', sa.Double(), nullable=False),
    sa.Column('window_start', sa.Double(), nullable=False),
    sa.Column('window_end', sa.Double(), nullable=False),
    sa.Column('width', sa.Integer(), nullable=False),
    sa.Column('height', sa.Integer(), nullable=False),
    sa.Column('bytes', sa.BigInteger(), nullable=False),
    sa.Column('encode_ms', sa.Double(), nullable=False),
    sa.Column('created_at', sa.Double(), nullable=False),
    sa.ForeignKeyConstraint(['alert_id'], ['alerts.id'], name=op.f('fk_alert_clips_alert_id_alerts'),
                            ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_alert_clips')),
    sa.UniqueConstraint('alert_id', name=op.f('uq_alert_clips_alert_id'))
    )
    with op.batch_alter_table('alert_clips', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_alert_clips_created_at'), ['created_at'], unique=False)

    op.create_table('permitted_zones',
    sa.Column('id', sa.Integer(), autoincrement=True, nullable=False),
    sa.Column('name', sa.String(length=128), nullable=False),
    sa.Column('note', sa.Text(), nullable=True),
    sa.Column('frame', sa.String(length=16), nullable=False),
    sa.Column('geometry', sa.JSON(), nullable=False),
    sa.Column('valid_from', sa.Double(), nullable=False),
    sa.Column('valid_to', sa.Double(), nullable=True),
    sa.Column('created_at', sa.Double(), nullable=False),
    sa.Column('created_by', sa.String(length=128), nullable=True),
    sa.Column('deleted_at', sa.Double(), nullable=True),
    sa.Column('deleted_by', sa.String(length=128), nullable=True),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_permitted_zones'))
    )
    with op.batch_alter_table('permitted_zones', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_permitted_zones_deleted_at'), ['deleted_at'], unique=False)


def downgrade() -> None:
    with op.batch_alter_table('permitted_zones', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_permitted_zones_deleted_at'))
    op.drop_table('permitted_zones')
    with op.batch_alter_table('alert_clips', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_alert_clips_created_at'))
    op.drop_table('alert_clips')
