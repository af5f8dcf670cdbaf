"""games.server_instance and server_instances: which process plays each live game, and which processes live

Revision ID: 0007
Revises: 0006
Create Date: 2026-12-16 21:30:00
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0007"
down_revision = "0006"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("games", schema=None) as batch_op:
        batch_op.add_column(sa.Column("server_instance", sa.String(length=64), nullable=True))
    op.create_table(
        "server_instances",
        sa.Column("name", sa.String(length=64), nullable=False),
        sa.Column("host", sa.String(length=255), nullable=False),
        sa.Column("pid", sa.Integer(), nullable=False),
        sa.Column("started_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("last_seen", sa.DateTime(timezone=True), nullable=False),
        sa.PrimaryKeyConstraint("name", name=op.f("pk_server_instances")),
    )


def downgrade() -> None:
    op.drop_table("server_instances")
    with op.batch_alter_table("games", schema=None) as batch_op:
        batch_op.drop_column("server_instance")
