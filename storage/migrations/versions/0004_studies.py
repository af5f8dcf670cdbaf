"""studies, their consent versions and their participants (issue 12)

Revision ID: 0004
Revises: 0003
Create Date: 2026-12-16 18:00:00
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0004"
down_revision = "0003"
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table(
        "studies",
        sa.Column("id", sa.String(length=32), nullable=False),
        sa.Column("slug", sa.String(length=64), nullable=False),
        sa.Column("name", sa.String(length=128), nullable=False),
        sa.Column("is_open", sa.Boolean(), nullable=False),
        sa.Column("min_successes", sa.Integer(), nullable=True),
        sa.Column("min_play_seconds", sa.Float(), nullable=True),
        sa.Column("rule_combine", sa.String(length=8), nullable=False),
        sa.Column("completion_code", sa.String(length=128), nullable=True),
        sa.Column("completion_url", sa.String(length=2048), nullable=True),
        sa.Column("screen_out_code", sa.String(length=128), nullable=True),
        sa.Column("screen_out_url", sa.String(length=2048), nullable=True),
        sa.Column("participant_cap", sa.Integer(), nullable=True),
        sa.Column("panel_required", sa.Boolean(), nullable=False),
        sa.Column("panel_params", sa.JSON(), nullable=False),
        sa.Column("idle_seconds", sa.Integer(), nullable=False),
        sa.Column("max_idle_strikes", sa.Integer(), nullable=True),
        sa.Column("max_minutes", sa.Float(), nullable=True),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("updated_at", sa.DateTime(timezone=True), nullable=False),
        sa.PrimaryKeyConstraint("id", name=op.f("pk_studies")),
        sa.UniqueConstraint("slug", name=op.f("uq_studies_slug")),
    )
    op.create_table(
        "study_consents",
        sa.Column("id", sa.Integer(), nullable=False),
        sa.Column("study_id", sa.String(length=32), nullable=False),
        sa.Column("version", sa.Integer(), nullable=False),
        sa.Column("text", sa.Text(), nullable=False),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
        sa.ForeignKeyConstraint(
            ["study_id"], ["studies.id"], name=op.f("fk_study_consents_study_id_studies"), ondelete="CASCADE"
        ),
        sa.PrimaryKeyConstraint("id", name=op.f("pk_study_consents")),
        sa.UniqueConstraint("study_id", "version", name="uq_study_consents_study_id_version"),
    )
    with op.batch_alter_table("study_consents", schema=None) as batch_op:
        batch_op.create_index(batch_op.f("ix_study_consents_study_id"), ["study_id"], unique=False)
    op.create_table(
        "participants",
        sa.Column("id", sa.String(length=32), nullable=False),
        sa.Column("study_id", sa.String(length=32), nullable=False),
        sa.Column("player_id", sa.Integer(), nullable=True),
        sa.Column("panel_id", sa.String(length=64), nullable=False),
        sa.Column("panel_study_id", sa.String(length=64), nullable=True),
        sa.Column("panel_session_id", sa.String(length=64), nullable=True),
        sa.Column("token_hash", sa.String(length=64), nullable=False),
        sa.Column("status", sa.String(length=16), nullable=False),
        sa.Column("consent_version", sa.Integer(), nullable=False),
        sa.Column("consented_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("completed_at", sa.DateTime(timezone=True), nullable=True),
        sa.Column("screened_out_at", sa.DateTime(timezone=True), nullable=True),
        sa.Column("screen_out_reason", sa.String(length=32), nullable=True),
        sa.Column("idle_strikes", sa.Integer(), nullable=False),
        sa.Column("idle_counted_for", sa.DateTime(timezone=True), nullable=True),
        sa.Column("last_seen_at", sa.DateTime(timezone=True), nullable=True),
        sa.ForeignKeyConstraint(
            ["player_id"], ["players.id"], name=op.f("fk_participants_player_id_players"), ondelete="SET NULL"
        ),
        sa.ForeignKeyConstraint(
            ["study_id"], ["studies.id"], name=op.f("fk_participants_study_id_studies"), ondelete="CASCADE"
        ),
        sa.PrimaryKeyConstraint("id", name=op.f("pk_participants")),
        sa.UniqueConstraint("player_id", name=op.f("uq_participants_player_id")),
        sa.UniqueConstraint("study_id", "panel_id", name="uq_participants_study_id_panel_id"),
        sa.UniqueConstraint("token_hash", name=op.f("uq_participants_token_hash")),
    )
    with op.batch_alter_table("participants", schema=None) as batch_op:
        batch_op.create_index(batch_op.f("ix_participants_status"), ["status"], unique=False)
        batch_op.create_index(batch_op.f("ix_participants_study_id"), ["study_id"], unique=False)


def downgrade() -> None:
    with op.batch_alter_table("participants", schema=None) as batch_op:
        batch_op.drop_index(batch_op.f("ix_participants_study_id"))
        batch_op.drop_index(batch_op.f("ix_participants_status"))
    op.drop_table("participants")
    with op.batch_alter_table("study_consents", schema=None) as batch_op:
        batch_op.drop_index(batch_op.f("ix_study_consents_study_id"))
    op.drop_table("study_consents")
    op.drop_table("studies")
