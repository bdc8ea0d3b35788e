"""The tables of the current schema (SQLAlchemy Core), used by the queries.

The migrations in :mod:`upsetlab.store.migrations` create them; this module only describes
the result for the code that reads and writes rows. JSON columns are text holding canonical
JSON (the same on SQLite and PostgreSQL); arrays never go there, they are in ``blobs``.
"""

from __future__ import annotations

import sqlalchemy as sa

#: Alembic revision of the schema this code reads and writes.
HEAD = "0002"
#: Schema version numbers of the revisions (shown to people).
VERSIONS = {"0001": 1, "0002": 2}
#: Value of ``meta.application``: what marks a database as an upsetlab store.
APPLICATION = "upsetlab.store"

metadata = sa.MetaData()

meta = sa.Table(
    "upsetlab_meta",
    metadata,
    sa.Column("key", sa.String(64), primary_key=True),
    sa.Column("value", sa.Text, nullable=False),
)

blobs = sa.Table(
    "blobs",
    metadata,
    sa.Column("hash", sa.String(64), primary_key=True),
    sa.Column("format", sa.String(16), nullable=False),
    sa.Column("size", sa.BigInteger, nullable=False),
    sa.Column("data", sa.LargeBinary, nullable=False),
    sa.Column("created_at", sa.DateTime, nullable=False),
)

models = sa.Table(
    "models",
    metadata,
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

model_tags = sa.Table(
    "model_tags",
    metadata,
    sa.Column("model_id", sa.Integer, sa.ForeignKey("models.id", ondelete="CASCADE"),
              primary_key=True),
    sa.Column("tag", sa.String(200), primary_key=True, index=True),
)  # fmt: skip

results = sa.Table(
    "results",
    metadata,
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

result_tags = sa.Table(
    "result_tags",
    metadata,
    sa.Column("result_id", sa.String(32), sa.ForeignKey("results.id", ondelete="CASCADE"),
              primary_key=True),
    sa.Column("tag", sa.String(200), primary_key=True, index=True),
)  # fmt: skip

result_parents = sa.Table(
    "result_parents",
    metadata,
    sa.Column("result_id", sa.String(32), sa.ForeignKey("results.id", ondelete="CASCADE"),
              primary_key=True),
    sa.Column("parent_id", sa.String(32), primary_key=True, index=True),
)  # fmt: skip

# schema version 2: scalar inputs and options of every result, for queries by parameter
result_params = sa.Table(
    "result_params",
    metadata,
    sa.Column("result_id", sa.String(32), sa.ForeignKey("results.id", ondelete="CASCADE"),
              primary_key=True),
    sa.Column("name", sa.String(200), primary_key=True),
    sa.Column("num", sa.Double),
    sa.Column("text", sa.Text),
    sa.Index("ix_result_params_name_num", "name", "num"),
)  # fmt: skip
