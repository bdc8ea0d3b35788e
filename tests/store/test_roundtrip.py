"""Every result kind saved and loaded back: the same object, every array bit for bit, on SQLite
and on PostgreSQL; provenance recorded; queries by model, kind, tag, time and parameters."""

from __future__ import annotations

from datetime import UTC, datetime, timedelta

import numpy as np
import pandas as pd
import pytest
from store_same import assert_same

from upsetlab.errors import InputError
from upsetlab.store import Store
from upsetlab.store.registry import KINDS, ensure_builtin


@pytest.fixture(scope="session")
def results():
    """One real result of every kind (small runs of the analyses on the shipped GTM)."""
    from upsetlab.analysis.lpv import lpv_family
    from upsetlab.analysis.motions import level
    from upsetlab.analysis.trim import trim
    from upsetlab.bifurcation.envelope import envelope
    from upsetlab.bifurcation.trim_branch import continue_trim
    from upsetlab.catalog import load_model
    from upsetlab.ident.blended import mof_blended
    from upsetlab.ident.mof import mof
    from upsetlab.sim import simulate

    cm = load_model("gtm")
    tr = trim(cm, level(100.0))
    tr2 = trim(cm, level(90.0))
    tb = continue_trim(cm, level(100.0), "V", (80.0, 100.0), direction=-1)
    rng = np.random.default_rng(3)
    a, de = rng.uniform(-5, 35, 800), rng.uniform(-20, 20, 800)
    data = {"alpha": a, "de": de, "CL": 0.1 * a + 0.01 * de + 0.005 * rng.standard_normal(800)}
    table = pd.DataFrame({
        "case": np.arange(6, dtype=np.int64),
        "x": np.array([0.1, np.nan, -0.0, np.inf, 5e-324, 1e308]),
        "f32": np.linspace(0, 1, 6, dtype=np.float32),
        "ok": np.array([True, False, True, True, False, True]),
        "label": ["a", "b", "c", "d", "e", "é"],
    })  # fmt: skip
    sim = simulate(cm, tr.sim_state(), tr.controls, 1.0, dt=0.01)
    from upsetlab.scenario.runner import run_scenario
    from upsetlab.scenario.spec import Scenario
    from upsetlab.scenario.sweep import Sweep, run_sweep

    run = run_scenario(Scenario.from_dict({
        "name": "stuck aileron", "aircraft": {"model": "gtm"},
        "initial": {"trim": {"V": 100, "altitude": 1000}},
        "timeline": [{"at": 0.5, "stuck": {"aileron": 0.05}}],
        "end": {"duration": 2.0, "dt": 0.01},
    }))  # fmt: skip

    def case(values, seed):
        x = values["a"] * 2.0 + values["b"]
        if x > 100:
            raise ValueError("a is too large")
        return {"y": x + float(np.random.default_rng(seed).normal()), "ok": x > 3}

    from upsetlab.control import (
        closed_loop,
        closed_loop_envelope,
        continue_closed_loop,
        design_regulator,
        schedule_report,
    )

    reg = design_regulator(cm, {"V": 100.0, "gamma": 0.0, "psi_dot": 0.0, "beta": 0.0},
                           ("V", [90.0, 100.0, 110.0]))  # fmt: skip
    cl = closed_loop(cm, reg)
    control = {
        "regulator": reg,
        "closed_loop_equilibrium": cl.equilibrium({"V": 100.0}),
        "closed_loop_branch": continue_closed_loop(cl, "V", (95.0, 105.0), start=100.0),
        "schedule_report": schedule_report(cl),
        "closed_loop_envelope": closed_loop_envelope(
            cl, "V", [95.0, 100.0, 105.0], "gamma", [-0.02, 0.0, 0.02]
        ),  # fmt: skip
    }
    from upsetlab.bifurcation.fidelity import FidelityReport, branch_comparison
    from upsetlab.ident.fidelity import coefficient_errors, trim_comparison

    tables = load_model("gtm-tables")
    fidelity = FidelityReport(  # compare_models's parts, small (a short branch, two trims)
        "gtm", "gtm-tables", coefficient_errors(cm, tables, n_points=300),
        trim_comparison(cm, tables, [{"kind": "level", "V": 100.0},
                                     {"kind": "turn", "V": 90.0, "bank": 0.3}]),
        branch_comparison(cm, tables, mu_range=(90.0, 100.0)), 1.5,
    )  # fmt: skip
    sweep = run_sweep(case, Sweep(grid={"a": [1.0, 2.0, 60.0]}, sample={"b": ("normal", 0, 1)},
                                  samples=2, seed=1))  # fmt: skip
    return {
        "trim": tr,
        "linear": tr.linearize(),
        "lpv": lpv_family(cm, [tr, tr2]),
        "branch": tb.branch,
        "trim_branch": tb,
        "envelope": envelope(
            cm, "V", "gamma", (80.0, 110.0), (-0.05, 0.05), grid=(5, 4), method="grid"
        ),  # fmt: skip
        "mof": mof(data, "CL", ["alpha", "de"], {"alpha": 3, "de": 1}),
        "mof_blended": mof_blended(
            data, "CL", ["alpha", "de"], {"alpha": 2, "de": 1}, breakpoints=[0.0, 15.0, 30.0]
        ),  # fmt: skip
        "simulation": sim,
        "scenario_run": run,
        "sweep": sweep,
        **control,
        "fidelity": fidelity,
        "table": table,
    }


def test_every_registered_kind_is_covered(results):
    ensure_builtin()
    assert set(KINDS) == set(results) == set(KIND_NAMES)
    for name, obj in results.items():  # every registered class path names the real class
        assert KINDS[name].cls is type(obj), name


KIND_NAMES = ["trim", "linear", "lpv", "branch", "trim_branch", "envelope", "mof",
              "mof_blended", "simulation", "scenario_run", "sweep", "regulator",
              "closed_loop_equilibrium", "closed_loop_branch", "schedule_report",
              "closed_loop_envelope", "fidelity", "table"]  # fmt: skip


@pytest.mark.parametrize("kind", KIND_NAMES)
def test_roundtrip_bit_for_bit(db_url, results, kind):
    obj = results[kind]
    with Store(db_url) as st:
        rid = st.save(obj, tags=["rt", kind])
        back = st.load(rid)
        rec = st.record(rid)
    assert rec.kind == kind and rec.tags == sorted(["rt", kind])
    if kind == "simulation":
        # the outputs were computed once on save and stored with the states
        assert_same(obj.channels, back.channels, "channels")
    assert_same(obj, back, kind)


def test_nested_types_and_special_values(db_url, results):
    """Special points (nested dataclasses), complex eigenvalues, tuples, NaN and -0.0."""
    tb = results["trim_branch"]
    with Store(db_url) as st:
        back = st.load(st.save(tb))
        assert back.eigenvalues.dtype == np.complex128
        assert [type(p).__name__ for p in back.special_points] == ["TrimSpecialPoint"] * len(
            tb.special_points
        )
        assert isinstance(back.free, tuple) and back.limits == tb.limits
        odd = results["table"].copy()
        back_t = st.load(st.save(odd))
        # columns Parquet alone would change: mixed objects, categories, nullable ints, times
        odd2 = pd.DataFrame(
            {"mixed": [True, np.nan, False, "x", np.float64(2.5), None],
             "cat": pd.Categorical(["a", "b", "a", "c", "b", "a"]),
             "n": pd.array([1, None, 3, 4, 5, 6], dtype="Int64"),
             "t": pd.date_range("2026-01-01", periods=6, freq="h"),
             "s": pd.Series(["u", None, "w", "x", "y", "z"], dtype="str")},
            index=pd.Index([f"r{i}" for i in range(6)], name="row"),
        )  # fmt: skip
        odd2.attrs["source"] = "test"
        back2 = st.load(st.save(odd2))
    assert_same(odd2, back2, "table")
    m = back2["mixed"].tolist()
    assert m[0] is True and np.isnan(m[1]) and m[3] == "x" and m[5] is None
    assert type(m[4]) is np.float64
    assert back2.index.name == "row" and back2.attrs == {"source": "test"}
    assert str(back2["cat"].dtype) == "category" and str(back2["n"].dtype) == "Int64"
    assert np.signbit(back_t["x"].to_numpy()[2]) and np.isnan(back_t["x"].to_numpy()[1])
    assert back_t["f32"].dtype == np.float32 and back_t["label"].tolist()[-1] == "é"


def test_spec_versions_tags_and_parent(db_url):
    from upsetlab.catalog import load_spec
    from upsetlab.model.spec import Stuck

    spec = load_spec("gtm")
    impaired = spec.with_effector_state("aileron", Stuck(position=0.05))
    with Store(db_url) as st:
        r1 = st.save_model(spec, tags=["nominal"])
        again = st.save_model(spec, tags=["shipped"])  # same content: same version, more tags
        r2 = st.save_model(impaired, name="gtm-stuck-aileron", parent="gtm",
                           provenance={"stuck": {"aileron": 0.05}})  # fmt: skip
        changed = spec.model_copy(update={"description": "edited"})
        r3 = st.save_model(changed)
        hist = st.models("gtm")
        assert st.load_model("gtm") == changed and st.load_model("gtm", 1) == spec
        assert st.load_model("gtm-stuck-aileron") == impaired
    assert r1.version == again.version == 1 and again.tags == ["nominal", "shipped"]
    assert r3.version == 2 and [m.version for m in hist] == [2, 1]
    assert r2.parent == "gtm@1" and r2.provenance == {"stuck": {"aileron": 0.05}}
    assert r1.content_hash != r2.content_hash and len(r1.content_hash) == 64


def test_provenance_and_queries(db_url, results):
    from upsetlab.catalog import load_spec

    spec = load_spec("gtm")
    t0 = datetime.now(UTC) - timedelta(seconds=1)
    with Store(db_url) as st:
        a = st.save(results["trim"], tags=["baseline"])  # its compiled model gives the spec
        b = st.save(results["linear"], model=spec, parents=[a], tags=["baseline", "lin"])
        c = st.save(results["trim_branch"], model=spec, parents=[a], inputs={"note": "stall"})
        st.save(results["mof"], tags=["ident"])
        rec = st.record(b)
        assert rec.parents == [a] and rec.model_name == "gtm" and rec.model_version == 1
        assert rec.model_hash == st.models("gtm")[0].content_hash
        assert rec.host and rec.package_version and rec.created_at >= t0.replace(tzinfo=None)
        assert {r.id for r in st.query(model="gtm")} == {a, b, c}
        assert [r.id for r in st.query(kind="trim_branch")] == [c]
        assert {r.id for r in st.query(tag="baseline")} == {a, b}
        assert [r.id for r in st.query(tag=["baseline", "lin"])] == [b]
        assert [r.id for r in st.query(params={"V": 100.0}, kind="trim")] == [a]
        # the branch starts its motion at V = 100 too (its set point is the start)
        assert {r.id for r in st.query(params={"motion.regulate.V": (99.0, 101.0)})} == {a, c}
        assert [r.id for r in st.query(params={"parameter": "V"})] == [c]
        assert [r.id for r in st.query(params={"mu_end": (None, 85.0)})] == [c]
        assert [r.id for r in st.query(params={"method": "newton"})] == [a]
        assert st.query(since=datetime.now(UTC) + timedelta(hours=1)) == []
        assert len(st.query(until=datetime.now(UTC) + timedelta(hours=1))) == 4
        assert st.record(a[:8]).id == a  # a unique prefix names a result
        with pytest.raises(InputError, match="no result"):
            st.load("ffffffffffff")


def test_remove_and_gc(db_url, results):
    with Store(db_url) as st:
        a = st.save(results["simulation"])
        b = st.save(results["simulation"])  # same arrays: one blob, content-addressed
        assert st.stats()["blobs"] == 1
        assert st.remove([a]) == 1 and st.gc()["blobs_removed"] == 0
        st.remove([b])
        out = st.gc()
        assert out["blobs_removed"] == 1 and out["bytes_removed"] > 10_000
        assert st.stats()["blobs"] == 0 and st.check() == []


def test_unknown_object_is_refused(sqlite_url, results):
    import dataclasses

    bad = dataclasses.replace(results["branch"], extra={"callback": object()})
    with Store(sqlite_url) as st:
        with pytest.raises(InputError, match="not a result kind"):
            st.save(object())
        with pytest.raises(InputError, match=r"\.extra\.callback is a builtins.object"):
            st.save(bad)
        assert st.stats()["results"] == 0


def _float_lists(tree, out):
    if isinstance(tree, list):
        if sum(isinstance(v, float) for v in tree) >= 8:
            out.append(len(tree))
        for v in tree:
            _float_lists(v, out)
    elif isinstance(tree, dict):
        for v in tree.values():
            _float_lists(v, out)
    return out


@pytest.mark.parametrize("kind", KIND_NAMES)
def test_arrays_are_blobs_not_json(sqlite_url, results, kind):
    """The JSON of a result holds no list of numbers: arrays (and long lists of floats, such
    as envelope curve points) are in the blob."""
    import json

    import sqlalchemy as sa

    with Store(sqlite_url) as st:
        rid = st.save(results[kind])
    eng = sa.create_engine(sqlite_url)
    with eng.connect() as conn:
        data, size = conn.execute(sa.text(
            "SELECT r.data, b.size FROM results r JOIN blobs b ON b.hash = r.blob_hash "
            "WHERE r.id = :id"), {"id": rid}).one()  # fmt: skip
    eng.dispose()
    assert _float_lists(json.loads(data), []) == [] and size > 0


def test_loaded_regulator_schedules_like_the_saved_one(sqlite_url, results):
    """The schedule splines (not stored: rebuilt from the design points) give the same gains."""
    reg = results["regulator"]
    with Store(sqlite_url) as st:
        back = st.load(st.save(reg))
    for w in (90.0, 97.3, 110.0):
        a, b = reg.scheduled(w), back.scheduled(w)
        assert list(a) == list(b)
        for k in a:
            assert_same(np.asarray(a[k]), np.asarray(b[k]), f"scheduled({w})[{k}]")
