"""The ``upsetlab db`` commands, ``--save`` on analysis commands, and stored models by name."""

from __future__ import annotations

import json

from store_same import assert_same

from upsetlab.store import Store


def run(capsys, *args):
    from upsetlab.cli import main

    try:
        main(list(args))
        code = 0
    except SystemExit as exc:
        code = exc.code
    return code, capsys.readouterr()


def test_save_list_show_export_import(capsys, tmp_path):
    db = str(tmp_path / "a.sqlite")
    code, out = run(capsys, "linearize", "gtm", "--speed", "100", "--save", "--tag", "cruise",
                    "--tag", "nominal", "--db", db, "--json")  # fmt: skip
    assert code == 0 and json.loads(out.out)["trim"]["converged"]  # stdout stays pure JSON
    assert out.err.count("saved ") == 2
    code, out = run(capsys, "db", "list", "--db", db, "--tag", "cruise", "--json")
    recs = json.loads(out.out)
    assert code == 0 and sorted(r["kind"] for r in recs) == ["linear", "trim"]
    trim_id = next(r["id"] for r in recs if r["kind"] == "trim")
    lin = next(r for r in recs if r["kind"] == "linear")
    assert lin["parents"] == [trim_id] and lin["tags"] == ["cruise", "nominal"]
    assert lin["inputs"]["cli"]["speed"] == "100" and lin["model_name"] == "gtm"
    code, out = run(capsys, "db", "list", "--db", db, "--param", "V=99..101", "--kind", "trim")
    assert code == 0 and out.out.startswith(trim_id[:12])
    code, out = run(capsys, "db", "show", trim_id[:10], "--data", "--db", db, "--json")
    shown = json.loads(out.out)
    assert code == 0 and shown["id"] == trim_id and shown["data"]["converged"] is True

    bundle = tmp_path / "share.zip"
    assert run(capsys, "db", "export", str(bundle), "--tag", "cruise", "--db", db)[0] == 0
    db2 = str(tmp_path / "b.sqlite")
    code, out = run(capsys, "db", "import", str(bundle), "--db", db2)
    assert code == 0 and "imported 2 results" in out.out
    with Store(db) as a, Store(db2) as b:
        for r in a.query():
            assert_same(a.load(r.id), b.load(r.id))
            assert b.record(r.id).parents == r.parents and b.record(r.id).tags == r.tags
        assert [m.content_hash for m in b.models()] == [m.content_hash for m in a.models()]
    code, out = run(capsys, "db", "import", str(bundle), "--db", db2)
    assert "imported 0 results (2 already there)" in out.out

    code, out = run(capsys, "db", "rm", trim_id[:8], "--db", db)
    assert code == 0 and "removed 1 results" in out.out
    code, out = run(capsys, "db", "gc", "--db", db, "--json")
    assert code == 0 and json.loads(out.out)["blobs_removed"] == 1


def test_stored_model_by_name(capsys, tmp_path, monkeypatch):
    from upsetlab.catalog import load_spec

    spec = load_spec("gtm").model_copy(update={"name": "my_gtm", "description": "my copy"})
    path = tmp_path / "my_gtm.yaml"
    spec.save(path)
    db = str(tmp_path / "m.sqlite")
    code, out = run(capsys, "db", "import", str(path), "--tag", "mine", "--db", db)
    assert code == 0 and "model my_gtm@1" in out.out
    path.unlink()  # from now on only the store has it
    code, out = run(capsys, "trim", "my_gtm", "--speed", "100", "--json", "--save", "--db", db)
    assert code == 0 and json.loads(out.out)["model"] == "my_gtm"
    code, out = run(capsys, "trim", "my_gtm", "--speed", "100", "--stuck", "aileron=1deg",
                    "--regulate", "V,gamma,psi_dot", "--save", "--db=" + db)  # fmt: skip
    assert code == 0
    with Store(db) as st:  # the stored model saved under its own name; the impaired one derived
        models = {(m.name.split("~")[0], m.version, m.parent) for m in st.models()}
        assert models == {("my_gtm", 1, None), ("my_gtm", 1, "my_gtm@1")}
        assert {r.model_name.split("~")[0] for r in st.query(kind="trim")} == {"my_gtm"}
    code, out = run(capsys, "trim", "my_gtm", "--speed", "100", "--json")  # not in the default
    assert code == 2 and "is not a built-in model" in out.err
    monkeypatch.setenv("UPSETLAB_DB", db)
    import upsetlab.store  # noqa: F401 - installs the catalog's store provider

    assert load_spec("my_gtm") == spec


def test_tag_without_save_and_missing_store(capsys, tmp_path):
    code, out = run(capsys, "trim", "gtm", "--speed", "100", "--tag", "x")
    assert code == 2 and "--tag: give --save too" in out.err
    code, out = run(capsys, "db", "list", "--db", str(tmp_path / "nowhere" / "s.sqlite"))
    assert code == 2 and out.err.count("\n") == 1 and "does not exist" in out.err


def test_save_on_simulate_and_identify(capsys, tmp_path):
    import numpy as np
    import pandas as pd

    db = str(tmp_path / "c.sqlite")
    code, out = run(capsys, "simulate", "gtm", "--initial", "V=100,h=100", "--duration", "0.5",
                    "--save", "--tag", "sim", "--db", db, "--json")  # fmt: skip
    assert code == 0 and "saved " in out.err
    sim_json = json.loads(out.out)
    rng = np.random.default_rng(0)
    a, de = rng.uniform(-5, 20, 300), rng.uniform(-10, 10, 300)
    csv = tmp_path / "d.csv"
    pd.DataFrame({"alpha": a, "de": de, "CL": 0.1 * a + 0.01 * de}).to_csv(csv, index=False)
    code, out = run(capsys, "identify", str(csv), "--target", "CL", "--inputs", "alpha,de",
                    "--max-order", "alpha=2,de=1", "--save", "--db", db)  # fmt: skip
    assert code == 0
    with Store(db) as st:
        (sim,) = st.query(kind="simulation", tag="sim")
        (ide,) = st.query(kind="mof")
        res = st.load(sim.id)
        # the stored run is the printed one (JSON numbers are the doubles, written with repr)
        assert res.time.tolist() == sim_json["time"]
        assert res.channels["V"].tolist() == sim_json["channels"]["V"]
        assert ide.inputs["cli"]["target"] == "CL" and st.load(ide.id).target == "CL"
        assert sim.model_name == "gtm" and sim.inputs["cli"]["duration"] == 0.5
