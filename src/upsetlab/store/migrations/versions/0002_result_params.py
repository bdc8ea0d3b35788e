"""Schema version 2: the scalar inputs and options of every result in an indexed table.

Queries by parameter ("every trim at V = 100 ft/s", "branches with mu_end below 50") need the
numbers in columns, not inside JSON text (whose functions differ between SQLite and
PostgreSQL). The table is filled from the ``inputs`` and ``options`` of existing results.

Revision ID: 0002
Revises: 0001
"""

import json
import math

import sqlalchemy as sa
from alembic import op

revision = "0002"
down_revision = "0001"
branch_labels = None
depends_on = None


def _flatten(prefix, value, out, depth=0):
    # frozen copy of the rule in upsetlab.store.api.flatten_params at schema version 2
    if len(out) >= 500 or depth > 6:
        return
    if isinstance(value, dict):
        for k, v in value.items():
            _flatten(f"{prefix}.{k}" if prefix else str(k), v, out, depth + 1)
    elif isinstance(value, list):
        for i, v in enumerate(value[:50]):
            _flatten(f"{prefix}.{i}", v, out, depth + 1)
    elif isinstance(value, bool):
        out[prefix] = (1.0 if value else 0.0, "true" if value else "false")
    elif isinstance(value, int | float):
        v = float(value)
        out[prefix] = (v if math.isfinite(v) else None, None)
    elif isinstance(value, str):
        out[prefix] = (None, value[:1000])


def upgrade() -> None:
    params = op.create_table(
        "result_params",
        sa.Column("result_id", sa.String(32), sa.ForeignKey("results.id", ondelete="CASCADE"),
                  primary_key=True),
        sa.Column("name", sa.String(200), primary_key=True),
        sa.Column("num", sa.Double),
        sa.Column("text", sa.Text),
    )  # fmt: skip
    op.create_index("ix_result_params_name_num", "result_params", ["name", "num"])
    conn = op.get_bind()
    rows = conn.execute(sa.text("SELECT id, inputs, options FROM results")).fetchall()
    batch = []
    for rid, inputs, options in rows:
        flat = {}
        _flatten("", {**json.loads(options), **json.loads(inputs)}, flat)
        batch += [{"result_id": rid, "name": k[:200], "num": n, "text": t}
                  for k, (n, t) in flat.items()]  # fmt: skip
    if batch:
        op.bulk_insert(params, batch)
    conn.execute(sa.text("UPDATE upsetlab_meta SET value = '2' WHERE key = 'schema_version'"))
