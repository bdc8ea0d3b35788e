"""Schema version 1: blobs, models (versions, tags, parents), results (provenance, tags, parents).

Revision ID: 0001
Revises:
"""

import sqlalchemy as sa
from alembic import op

revision = "0001"
down_revision = None
branch_labels = None
depends_on = None


def upgrade() -> None:
    meta = op.create_table(
        "upsetlab_meta",
        sa.Column("key", sa.String(64), primary_key=True),
        sa.Column("value", sa.Text, nullable=False),
    )
    op.create_table(
        "blobs",
        sa.Column("hash", sa.String(64), primary_key=True),
        sa.Column("format", sa.String(16), nullable=False),
        sa.Column("size", sa.BigInteger, nullable=False),
        sa.Column("data", sa.LargeBinary, nullable=False),
        sa.Column("created_at", sa.DateTime, nullable=False),
    )
    op.create_table(
        "models",
        sa.Column("id", sa.Integer, primary_key=True, autoincrement=True),
        sa.Column("uid", sa.String(32), nullable=False, unique=True),
        sa.Column("name", sa.String(200), nullable=False, index=True),
        sa.Column("version", sa.Integer, nullable=False),
        sa.Column("content_hash", sa.String(64), nullable=False, index=True),
        sa.Column("spec", sa.Text, nullable=False),
        sa.Column("description", sa.Text, nullable=False),
        sa.Column("parent_id", sa.Integer, sa.ForeignKey("models.id", ondelete="SET NULL")),
        sa.Column("created_at", sa.DateTime, nullable=False),
        sa.Column("host", sa.String(200), nullable=False),
        sa.Column("package_version", sa.String(64), nullable=False),
        sa.Column("provenance", sa.Text, nullable=False),
        sa.UniqueConstraint("name", "version", name="uq_models_name_version"),
    )
    op.create_table(
        "model_tags",
        sa.Column("model_id", sa.Integer, sa.ForeignKey("models.id", ondelete="CASCADE"),
                  primary_key=True),
        sa.Column("tag", sa.String(200), primary_key=True, index=True),
    )  # fmt: skip
    op.create_table(
        "results",
        sa.Column("id", sa.String(32), primary_key=True),
        sa.Column("kind", sa.String(64), nullable=False, index=True),
        sa.Column("model_name", sa.String(200), index=True),
        sa.Column("model_hash", sa.String(64), index=True),
        sa.Column("model_id", sa.Integer, sa.ForeignKey("models.id", ondelete="SET NULL")),
        sa.Column("created_at", sa.DateTime, nullable=False, index=True),
        sa.Column("host", sa.String(200), nullable=False),
        sa.Column("package_version", sa.String(64), nullable=False),
        sa.Column("inputs", sa.Text, nullable=False),
        sa.Column("options", sa.Text, nullable=False),
        sa.Column("label", sa.Text, nullable=False),
        sa.Column("data", sa.Text, nullable=False),
        sa.Column("blob_hash", sa.String(64), sa.ForeignKey("blobs.hash")),
    )
    op.create_table(
        "result_tags",
        sa.Column("result_id", sa.String(32), sa.ForeignKey("results.id", ondelete="CASCADE"),
                  primary_key=True),
        sa.Column("tag", sa.String(200), primary_key=True, index=True),
    )  # fmt: skip
    op.create_table(
        "result_parents",
        sa.Column("result_id", sa.String(32), sa.ForeignKey("results.id", ondelete="CASCADE"),
                  primary_key=True),
        sa.Column("parent_id", sa.String(32), primary_key=True, index=True),
    )  # fmt: skip
    op.bulk_insert(
        meta,
        [
            {"key": "application", "value": "upsetlab.store"},
            {"key": "schema_version", "value": "1"},
        ],
    )
