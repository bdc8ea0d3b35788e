"""Schema migrations: a store made at schema version 1 upgrades to the current one with its
data (the version-1 database is made here by running only migration 0001 and writing rows the
way version 1 did)."""

from __future__ import annotations

import json
import uuid
from datetime import datetime

import pytest
import sqlalchemy as sa
from store_same import assert_same
from store_writer import branch

from upsetlab.store import Store, StoreError, codec, engine, registry, schema


def _make_v1(url: str) -> dict[str, object]:
    """A schema-1 store holding one model, two results (tags, a parent) and their blobs."""
    from upsetlab.catalog import load_spec

    eng = engine.make_engine(url)
    with eng.connect().execution_options(upsetlab_write=True) as conn, conn.begin():
        engine.upgrade(conn, "0001")
    spec = load_spec("gtm")
    objs = {uuid.uuid4().hex: branch(3, i) for i in range(2)}
    registry.ensure_builtin()
    now = datetime(2026, 1, 2, 3, 4, 5)
    with eng.begin() as conn:
        conn.execute(sa.text(
            "INSERT INTO models (uid, name, version, content_hash, spec, description, created_at,"
            " host, package_version, provenance) VALUES (:u, 'gtm', 1, :h, :s, '', :t, 'old-host',"
            " '0.0.9', '{}')"),
            {"u": uuid.uuid4().hex, "h": "ab" * 32, "s": codec.canonical_json(spec.to_dict()),
             "t": now})  # fmt: skip
        mid = conn.execute(sa.text("SELECT id FROM models")).scalar()
        for k, (rid, obj) in enumerate(objs.items()):
            tree, blob = codec.encode(registry.KINDS["branch"].encode_fields(obj),
                                      registry.TYPES)  # fmt: skip
            h = codec.digest(blob)
            conn.execute(sa.text("INSERT INTO blobs VALUES (:h, 'npz-1', :n, :d, :t)"),
                         {"h": h, "n": len(blob), "d": blob, "t": now})  # fmt: skip
            conn.execute(sa.text(
                "INSERT INTO results (id, kind, model_name, model_hash, model_id, created_at, host,"
                " package_version, inputs, options, label, data, blob_hash) VALUES (:id, 'branch',"
                " 'gtm', :mh, :mid, :t, 'old-host', '0.0.9', :inp, :opt, '', :data, :h)"),
                {"id": rid, "mh": "ab" * 32, "mid": mid, "t": now,
                 "inp": json.dumps({"proc": 3, "i": k, "motion": {"regulate": {"V": 90.0 + k}}}),
                 "opt": json.dumps({"method": "synthetic"}), "data": json.dumps(tree),
                 "h": h})  # fmt: skip
            conn.execute(sa.text("INSERT INTO result_tags VALUES (:id, 'v1')"), {"id": rid})
        first, second = list(objs)
        conn.execute(sa.text("INSERT INTO result_parents VALUES (:a, :b)"),
                     {"a": second, "b": first})  # fmt: skip
    with eng.connect() as conn:
        assert engine.current_revision(conn) == ("0001", True)
        assert "result_params" not in sa.inspect(conn).get_table_names()
    eng.dispose()
    return objs


def test_version_1_store_upgrades_with_its_data(db_url, capsys):
    objs = _make_v1(db_url)
    with pytest.raises(StoreError) as exc:
        Store(db_url)
    msg = str(exc.value)
    assert "\n" not in msg and "schema version 1" in msg and "upsetlab db upgrade" in msg

    from upsetlab.cli import main

    main(["db", "upgrade", "--db", db_url])
    assert "schema version 2" in capsys.readouterr().out
    with Store(db_url) as st:  # opens now, no upgrade needed
        assert st.revision == schema.HEAD
        recs = st.query(tag="v1")
        assert {r.id for r in recs} == set(objs)
        for rid, obj in objs.items():
            assert_same(st.load(rid), obj)
        first, second = objs
        assert st.record(second).parents == [first]
        assert st.record(first).host == "old-host" and st.record(first).model_version == 1
        # what version 2 adds: queries by parameter, filled from the version-1 inputs
        assert [r.id for r in st.query(params={"V": 91.0})] == [second]
        assert {r.id for r in st.query(params={"method": "synthetic"})} == set(objs)
        assert [r.id for r in st.query(params={"i": (None, 0.5)})] == [first]
        assert st.load_model("gtm").name == "gtm"
        rid = st.save(branch(4, 0), inputs={"V": 5.0})  # and it keeps working
        assert [r.id for r in st.query(params={"V": 5.0})] == [rid]


def test_migrations_are_the_schema_the_code_describes(sqlite_url):
    """Head of the migrations == the tables and columns of ``schema.py``."""
    Store(sqlite_url).close()
    eng = sa.create_engine(sqlite_url)
    insp = sa.inspect(eng)
    for table in schema.metadata.sorted_tables:
        cols = {c["name"] for c in insp.get_columns(table.name)}
        assert cols == {c.name for c in table.columns}, table.name
    assert engine.known_revisions() == list(schema.VERSIONS) and schema.HEAD == "0002"
    eng.dispose()
