"""Bad data gives a clear error or a warning, never a silently wrong model."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from ident_synth import make_data

from upsetlab.errors import InputError
from upsetlab.ident import identify_from_csv, load_data, mof, table_to_data


@pytest.fixture(scope="module")
def small():
    d = make_data(n=2000, seed=5)
    d.pop("_noise_var")
    return d


def test_nan_rows_dropped_with_count(small):
    d = {k: v.copy() for k, v in small.items()}
    d["CZ"][:7] = np.nan
    d["beta"][10:13] = np.inf
    with pytest.warns(UserWarning, match=r"dropped 10 of 2000 rows .*beta, CZ"):
        res = mof(d, "CZ", ["alpha", "beta", "de"], 2)
    assert res.n_points == 1990


def test_target_all_nan(small):
    d = dict(small)
    d["CZ"] = np.full(2000, np.nan)
    with pytest.raises(InputError, match="no finite value"):
        mof(d, "CZ", ["alpha", "beta"], 2)


def test_constant_input(small):
    d = dict(small)
    d["beta"] = np.full(2000, 3.0)
    with pytest.raises(InputError, match=r"'beta' is constant .*cannot be scaled"):
        mof(d, "CZ", ["alpha", "beta"], 2)


def test_more_candidates_than_points(small):
    d = {k: v[:30] for k, v in small.items()}
    with pytest.raises(InputError, match=r"35 candidate terms for 30 data points"):
        mof(d, "CZ", ["alpha", "beta", "de"], 4, 4)  # C(7, 3) = 35 candidates


def test_unknown_input_lists_columns(small):
    with pytest.raises(InputError, match=r"unknown column 'gamma' \(available columns: alpha"):
        mof(small, "CZ", ["alpha", "gamma"], 2)
    with pytest.raises(InputError, match=r"target: unknown column 'CL'"):
        mof(small, "CL", ["alpha"], 2)


def test_bad_settings(small):
    with pytest.raises(InputError, match="max_order: 'mach' is not an input"):
        mof(small, "CZ", ["alpha"], {"alpha": 2, "mach": 1})
    with pytest.raises(InputError, match="no maximum exponent for input 'beta'"):
        mof(small, "CZ", ["alpha", "beta"], {"alpha": 2})
    with pytest.raises(InputError, match="method"):
        mof(small, "CZ", ["alpha"], 2, method="lasso")
    with pytest.raises(InputError, match="seed: 'beta' is not an input"):
        mof(small, "CZ", ["alpha"], 2, seed="beta")
    with pytest.raises(InputError, match="noise_variance"):
        mof(small, "CZ", ["alpha"], 2, noise_variance=-1.0)
    with pytest.raises(InputError, match="negative"):
        mof(small, "CZ", ["alpha"], 2, weights=-np.ones(2000))
    with pytest.raises(InputError, match="expected equal lengths"):
        mof({"a": np.arange(5.0), "z": np.arange(4.0)}, "z", ["a"], 1)


def test_dependent_candidates_on_a_coarse_grid():
    """Three alpha breakpoints cannot carry alpha^3: dropped with a warning naming it."""
    bps = {"alpha": [0.0, 10.0, 20.0], "de": np.linspace(-20, 20, 9)}
    a, d = np.meshgrid(bps["alpha"], bps["de"], indexing="ij")
    df = table_to_data(bps, 0.1 * a + 0.02 * d - 1e-3 * a**2, name="CL")
    # a small wiggle in de^0 keeps offit.m's generation going past order 2 (it stops once the
    # fit error is below 1e-6), so both classic variants meet alpha^3
    z = df["CL"] + 1e-4 * np.sin(df["de"])
    for method in ("classic", "classic-refit"):
        with pytest.warns(UserWarning, match=r"linearly dependent .*alpha\^3"):
            res = mof(df.assign(CL=z), "CL", ["alpha", "de"], {"alpha": 3, "de": 1},
                      noise_variance=1e-16, method=method)  # fmt: skip
        assert {"alpha": 3} in res.dropped_candidates, method
    res = mof(df, "CL", ["alpha", "de"], {"alpha": 3, "de": 1}, noise_variance=1e-16,
              method="classic-refit")  # fmt: skip
    # exact data: the true coefficients to rounding
    np.testing.assert_allclose(res.predict(df), df["CL"], atol=1e-10)


def test_csv_round_trip(tmp_path, small):
    path = tmp_path / "data.csv"
    pd.DataFrame(small).to_csv(path, index=False)
    res = identify_from_csv(path, "CZ", ["alpha", "beta", "de"], {"alpha": 3, "beta": 2, "de": 1})
    ref = mof(small, "CZ", ["alpha", "beta", "de"], {"alpha": 3, "beta": 2, "de": 1})
    # CSV stores 17 significant digits (pandas default repr): identical model to ~1e-12
    np.testing.assert_allclose(res.coefficients, ref.coefficients, rtol=1e-9)
    with pytest.raises(InputError, match="missing.csv' does not exist"):
        load_data(tmp_path / "missing.csv")


def test_table_shape_error():
    with pytest.raises(InputError, match="does not match the breakpoints"):
        table_to_data({"a": [0, 1], "b": [0, 1, 2]}, np.zeros((3, 2)))
