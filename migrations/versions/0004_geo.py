"""routes and patrol record (issue 16): pipeline routes (WGS84 GeoJSON) and per-flight track points

Revision ID: 0004_geo
Revises: 0003
Create Date: 2026-12-21 20:43:26.975064
"""

from __future__ import annotations

from collections.abc import Sequence

import sqlalchemy as sa
from alembic import op

revision: str = '0004_geo'
down_revision: str | None = '0003'
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None


def upgrade() -> None:
    op.create_table('routes',
    sa.Column('id', sa.Integer(), autoincrement=True, nullable=False),
    sa.Column('name', sa.String(length=200), nullable=False),
    sa.Column('geometry', sa.JSON(), nullable=False),
    sa.Column('diameter_m', sa.Double(), nullable=False),
    sa.Column('height_m', sa.Double(), nullable=False),
    sa.Column('row_width_m', sa.Double(), nullable=False),
    sa.Column('length_m', sa.Double(), nullable=False),
    sa.Column('vertices', sa.Integer(), nullable=False),
    sa.Column('min_lon', sa.Double(), nullable=False),
    sa.Column('min_lat', sa.Double(), nullable=False),
    sa.Column('max_lon', sa.Double(), nullable=False),
    sa.Column('max_lat', sa.Double(), nullable=False),
    sa.Column('source_file', sa.String(length=255), nullable=True),
    sa.Column('source_format', sa.String(length=16), nullable=True),
    sa.Column('created_at', sa.Double(), nullable=False),
    sa.Column('created_by', sa.String(length=128), nullable=True),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_routes'))
    )
    with op.batch_alter_table('routes', schema=None) as batch_op:
        batch_op.create_index(batch_op.f('ix_routes_created_at'), ['created_at'], unique=False)

    op.create_table('track_points',
    sa.Column('id', sa.Integer(), autoincrement=True, nullable=False),
    sa.Column('flight_id', sa.Integer(), nullable=False),
    sa.Column('t', sa.Double(), nullable=False),
    sa.Column('t_sensor', sa.Double(), nullable=True),
    sa.Column('lat', sa.Double(), nullable=True),
    sa.Column('lon', sa.Double(), nullable=True),
    sa.Column('alt', sa.Double(), nullable=True),
    sa.Column('north', sa.Double(), nullable=True),
    sa.Column('east', sa.Double(), nullable=True),
    sa.Column('down', sa.Double(), nullable=True),
    sa.Column('height_m', sa.Double(), nullable=True),
    sa.Column('speed_mps', sa.Double(), nullable=True),
    sa.Column('heading_deg', sa.Double(), nullable=True),
    sa.Column('mode', sa.String(length=32), nullable=True),
    sa.Column('battery_pct', sa.Double(), nullable=True),
    sa.Column('battery_v', sa.Double(), nullable=True),
    sa.Column('link_q', sa.Double(), nullable=True),
    sa.Column('footprint_m', sa.Double(), nullable=True),
    sa.Column('fp_north', sa.Double(), nullable=True),
    sa.Column('fp_east', sa.Double(), nullable=True),
    sa.Column('fp_lat', sa.Double(), nullable=True),
    sa.Column('fp_lon', sa.Double(), nullable=True),
    sa.ForeignKeyConstraint(['flight_id'], ['flights.id'], name=op.f('fk_track_points_flight_id_flights'), ondelete='CASCADE'),
    sa.PrimaryKeyConstraint('id', name=op.f('pk_track_points')),
    sa.UniqueConstraint('flight_id', 't', name='uq_track_points_flight_t')
    )
    with op.batch_alter_table('track_points', schema=None) as batch_op:
        batch_op.create_index('ix_track_points_t', ['t'], unique=False)



def downgrade() -> None:
    with op.batch_alter_table('track_points', schema=None) as batch_op:
        batch_op.drop_index('ix_track_points_t')

    op.drop_table('track_points')
    with op.batch_alter_table('routes', schema=None) as batch_op:
        batch_op.drop_index(batch_op.f('ix_routes_created_at'))

    op.drop_table('routes')
