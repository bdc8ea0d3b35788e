"""Sweeps: cases, seeds, parsing, serial and Dask runs giving the same table."""

from __future__ import annotations

import numpy as np
import pytest

from upsetlab.errors import InputError
from upsetlab.scenario.sweep import Sweep, parse_vary, run_sweep


def noisy_case(values, seed):
    """A case whose result depends on its values and, through its seed, on random numbers."""
    rng = np.random.default_rng(seed)
    x = values["a"] * 2.0 + values.get("b", 0.0)
    if x > 100:
        raise ValueError("a is too large")
    return {"y": x + float(rng.normal()), "z": float(rng.uniform())}


def test_cases_are_the_full_factorial_times_the_draws():
    sw = Sweep(grid={"a": [1, 2, 3], "c": [0.0, 1.0]}, sample={"b": ("uniform", -1, 1)},
               samples=4, seed=5)  # fmt: skip
    df = sw.cases()
    assert len(df) == sw.size == 3 * 2 * 4
    assert df.groupby(["a", "c"]).size().eq(4).all()
    assert df["b"].between(-1, 1).all()
    assert df["seed"].nunique() == len(df)  # each case its own stream
    # reproducible, and a different seed changes the draws and the case seeds
    assert sw.cases().equals(df)
    other = Sweep(grid=sw.grid, sample=sw.sample, samples=4, seed=6).cases()
    assert not np.allclose(other["b"], df["b"]) and not other["seed"].equals(df["seed"])


def test_parse_vary():
    assert parse_vary("failure.time=1:5:9") == (
        "grid",
        {"failure.time": list(np.linspace(1, 5, 9))},
    )
    assert parse_vary("V=90,100") == ("grid", {"V": [90.0, 100.0]})
    assert parse_vary("x_cg=uniform(0.2,0.3)") == ("sample", {"x_cg": ("uniform", 0.2, 0.3)})
    for bad, word in [("V", "NAME=SPEC"), ("V=1:2", "lo:hi:n"), ("V=1:2:x", "whole number"),
                      ("V=abc", "not a number"), ("V=uniform(1)", "two numbers"),
                      ("V=1:2:0", "values"), ("os.system()=1", "name")]:  # fmt: skip
        with pytest.raises(InputError, match=word):
            parse_vary(bad)


@pytest.mark.parametrize(
    ("kwargs", "word"),
    [
        ({"grid": {"a": []}}, "non-empty"),
        ({"sample": {"b": ("beta", 1, 2)}, "samples": 3}, "distribution"),
        ({"sample": {"b": ("uniform", 2, 1)}, "samples": 3}, "empty"),
        ({"sample": {"b": ("uniform", 0, 1)}}, "samples"),
        ({"grid": {"a": [1]}, "sample": {"a": ("normal", 0, 1)}, "samples": 2}, "both"),
        ({"grid": {"a": list(range(5000)), "b": list(range(5000))}}, "more than"),
    ],
)
def test_bad_sweeps_are_refused(kwargs, word):
    with pytest.raises(InputError, match=word):
        Sweep(**kwargs)


def test_serial_run_records_failed_cases_and_writes_parquet(tmp_path):
    sw = Sweep(grid={"a": [1.0, 2.0, 60.0]}, sample={"b": ("normal", 0, 1)}, samples=2, seed=1)
    res = run_sweep(noisy_case, sw)
    t = res.table
    assert len(t) == 6 and list(t["case"]) == list(range(6))
    assert (t.loc[t["a"] == 60.0, "status"] == 1).all()
    assert t.loc[t["a"] == 60.0, "message"].str.contains("too large").all()
    assert res.success_rate == pytest.approx(4 / 6)
    assert (t["sweep"] == sw.hash()).all()
    import pandas as pd
    import pyarrow.parquet as pq

    path = tmp_path / "sweep.parquet"
    res.to_parquet(path)
    back = pd.read_parquet(path)
    pd.testing.assert_frame_equal(back, t)
    assert b"upsetlab.sweep" in pq.read_schema(path).metadata


def test_local_dask_cluster_gives_the_serial_table():
    """The same cases on a real distributed.LocalCluster of 2 worker processes: identical
    rows (each case's random numbers come from its own seed, not from the worker)."""
    pytest.importorskip("distributed")
    sw = Sweep(grid={"a": [1.0, 2.0, 3.0, 4.0]}, sample={"b": ("uniform", 0, 1)}, samples=5, seed=3)
    serial = run_sweep(noisy_case, sw).table
    done = []
    dask = run_sweep(noisy_case, sw, scheduler="local", n_workers=2, batch_size=3,
                     progress=done.append)  # fmt: skip
    import pandas as pd

    pd.testing.assert_frame_equal(dask.table, serial)
    assert dask.n_workers == 2 and done[-1] == pytest.approx(1.0)


def test_unreachable_scheduler_is_a_clear_error():
    pytest.importorskip("distributed")
    sw = Sweep(grid={"a": [1.0]})
    with pytest.raises(InputError, match="scheduler"):
        run_sweep(noisy_case, sw, scheduler="tcp://127.0.0.1:9", connect_timeout=1.0)
