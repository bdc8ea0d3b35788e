"""The conventions of method="classic" (SIDPAC offit.m) and of method="forward"."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla
from ident_synth import INPUTS, MAX_ORDER, MAX_TOTAL, TRUE, key

from upsetlab.ident import candidate_terms, format_term, mof, table_to_data


def test_candidate_order_is_sidpac():
    terms = [format_term(t) for t in candidate_terms(["a", "b", "c"], 2, 3)]
    assert terms[:10] == ["1", "a", "b", "c", "a^2", "a*b", "a*c", "b^2", "b*c", "c^2"]
    # order 3 from a^2: a^2*b, a^2*c; from a*b: a*b^2, a*b*c; from a*c: a*c^2; then b, c
    assert terms[10:] == ["a^2*b", "a^2*c", "a*b^2", "a*b*c", "a*c^2", "b^2*c", "b*c^2"]


def test_candidate_caps_and_seed():
    terms = candidate_terms(["a", "b"], {"a": 3, "b": 1}, 3, seed="b")
    assert all(t.get("b", 0) == 1 for t in terms)
    assert [format_term(t) for t in terms] == ["b", "a*b", "a^2*b"]
    assert len(candidate_terms(["a", "b"], {"a": 3, "b": 2})) == 12  # no total cap: 4 * 3


def test_ranking_by_error_reduction(synth):
    res = mof(synth, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL)
    red = res.reductions[res.ranking]
    assert np.all(np.diff(red) <= 0)
    # (p^T z)^2 / (p^T p) computed directly from the orthogonal functions
    p = res.orthogonal_functions
    z = synth["CZ"]
    direct = (p.T @ z) ** 2 / np.einsum("ij,ij->j", p, p)
    # same quantity by two routes: relative rounding of the QR, 1e-9
    np.testing.assert_allclose(direct, res.reductions, rtol=1e-9, atol=1e-12 * direct.max())
    # PSE = MSE + sigma_max2 * j / N with sigma_max2 the variance of z (SIDPAC default)
    n = len(z)
    assert res.sigma_max2 == pytest.approx(np.var(z), rel=1e-12)  # same formula, rounding
    np.testing.assert_allclose(
        res.pse_curve, res.mse_curve + res.sigma_max2 * np.arange(1, 71) / n, rtol=1e-12
    )


def test_expansion_is_exact(synth):
    """classic-refit without pruning and refit: the ordinary polynomial reproduces the
    orthogonal model exactly."""
    res = mof(synth, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL, prune=0.0, method="classic-refit",
              refit=False)  # fmt: skip
    p = res.orthogonal_functions[:, res.ranking[: res.n_functions]]
    y_orth = p @ res.orthogonal_coefficients[res.ranking[: res.n_functions]]
    # exact conversion scaled -> original inputs: equal to rounding (values are O(1))
    np.testing.assert_allclose(res.predict(synth), y_orth, atol=1e-9)
    # and it is the least-squares projection on the retained functions
    q, _ = sla.qr(p, mode="economic")
    np.testing.assert_allclose(y_orth, q @ (q.T @ synth["CZ"]), atol=1e-9)


def test_affine_invariance(synth):
    """Centering or shifting an input changes nothing (exact arithmetic): the centred scaling
    of classic-refit and a shifted input give the same orthogonal functions."""
    base = mof(synth, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL, prune=0.0, method="classic-refit",
              refit=False)  # fmt: skip
    shifted = dict(synth)
    shifted["alpha"] = synth["alpha"] + 7.5
    res = mof(shifted, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL, prune=0.0, method="classic-refit",
              refit=False)  # fmt: skip
    assert res.n_functions == base.n_functions
    np.testing.assert_array_equal(res.ranking[:20], base.ranking[:20])
    # same model output to rounding amplified by the shifted polynomial's larger coefficients
    np.testing.assert_allclose(res.predict(shifted), base.predict(synth), atol=1e-8)


def test_sidpac_noise_conventions(synth):
    z = synth["CZ"]
    n = len(z)
    res = mof(synth, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL, noise_variance=1e-4)
    assert res.sigma_max2 == pytest.approx(2 * 25 * 1e-4)  # PSE = MSE + 2 (5 sigma)^2 p / N
    lin = mof(synth, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL, noise_variance="linear")
    x = np.column_stack([np.ones(n)] + [synth[k] for k in INPUTS])
    r = z - x @ np.linalg.lstsq(x, z, rcond=None)[0]
    assert lin.sigma_max2 == pytest.approx(2 * 4 * (r @ r) / (n - 4))  # 2 (2 sigma_lin)^2
    given = mof(synth, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL, sigma_max2=0.5)
    assert given.sigma_max2 == 0.5


def test_penalty_terms(synth):
    f = mof(synth, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL, penalty="functions")
    t = mof(synth, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL, penalty="terms")
    # p(j) = number of ordinary terms = highest generation index among the first j ranked
    p = np.maximum.accumulate(t.ranking) + 1
    np.testing.assert_allclose(t.pse_curve, t.mse_curve + t.sigma_max2 * p / t.n_points)
    assert np.all(p >= np.arange(1, 71))
    # once the highest-index function is in, more functions cost nothing: never fewer kept
    assert t.n_functions >= f.n_functions
    assert {key(x) for x in t.terms} >= set(TRUE)


def test_seed_odd_in_beta():
    rng = np.random.default_rng(3)
    n = 4000
    a, b = rng.uniform(-5, 30, n), rng.uniform(-15, 15, n)
    cy = -0.02 * b + 1e-3 * a * b - 2e-5 * b**3 + 1e-4 * rng.standard_normal(n)
    res = mof(
        {"alpha": a, "beta": b, "CY": cy},
        "CY",
        ["alpha", "beta"],
        {"alpha": 3, "beta": 3},
        seed="beta",
        method="classic-refit",
    )
    assert all(t.get("beta", 0) % 2 == 1 for t in res.terms)
    assert {format_term(t) for t in res.terms} == {"beta", "alpha*beta", "beta^3"}
    # offit.m: the same three functions; their expansion also leaves two small terms above
    # the 0.1 % pruning level (alpha^2*beta, alpha*beta^2), every term contains the seed
    sid = mof({"alpha": a, "beta": b, "CY": cy}, "CY", ["alpha", "beta"],
              {"alpha": 3, "beta": 3}, seed="beta", method="classic")  # fmt: skip
    assert sid.n_functions == 3
    assert all(t.get("beta", 0) >= 1 for t in sid.terms)
    assert {"beta", "alpha*beta", "beta^3"} <= {format_term(t) for t in sid.terms}


def test_max_terms(synth):
    res = mof(synth, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL, max_terms=5)
    assert res.n_functions == 5
    fwd = mof(synth, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL, method="forward", max_terms=5)
    assert len(fwd.terms) <= 5


def test_gridded_table_exact():
    """Noise-free table of a polynomial: the exact terms and coefficients come back."""
    bps = {"alpha": np.linspace(-10, 40, 11), "de": np.linspace(-25, 25, 5)}
    ag, dg = np.meshgrid(bps["alpha"], bps["de"], indexing="ij")
    vals = 0.1 + 0.08 * ag - 1e-3 * ag**2 + 0.01 * dg + 2e-4 * ag * dg
    df = table_to_data(bps, vals, name="CL")
    assert len(df) == 55
    for method in ("classic", "forward"):
        # an exact table has no noise: tell PSE so (the default sigma_max^2 = var(z) penalty
        # is meant for measured data and is too strong for 55 exact points)
        res = mof(
            df, "CL", ["alpha", "de"], {"alpha": 3, "de": 2}, method=method, noise_variance=1e-16
        )
        got = {key(t): c for t, c in zip(res.terms, res.coefficients, strict=True)}
        want = {
            (): 0.1,
            (("alpha", 1),): 0.08,
            (("alpha", 2),): -1e-3,
            (("de", 1),): 0.01,
            (("alpha", 1), ("de", 1)): 2e-4,
        }
        assert set(got) == set(want), method
        for k, v in want.items():
            assert got[k] == pytest.approx(v, rel=1e-9, abs=1e-12)  # exact data: rounding only


def test_weights(synth):
    sub = {k: v[:3000] for k, v in synth.items()}
    plain = mof(sub, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL)
    w2 = mof(sub, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL, weights=np.full(3000, 2.0))
    # uniform weights are normalized away: identical model up to rounding
    np.testing.assert_allclose(w2.coefficients, plain.coefficients, rtol=1e-8)
    # a gross outlier with zero weight is ignored
    bad = dict(sub)
    bad["CZ"] = sub["CZ"].copy()
    bad["CZ"][0] += 1e3
    w = np.ones(3000)
    w[0] = 0.0
    res = mof(bad, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL, weights=w)
    clean = mof({k: v[1:] for k, v in sub.items()}, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL)
    assert [key(t) for t in res.terms] == [key(t) for t in clean.terms]
    # N differs by one (3000 vs 2999 in the PSE penalty) with the same structure: the same
    # least-squares problem, equal coefficients to rounding
    np.testing.assert_allclose(res.coefficients, clean.coefficients, rtol=1e-8)


def test_predict_dataframe(synth):
    import pandas as pd

    df = pd.DataFrame({k: synth[k][:100] for k in [*INPUTS, "CZ"]})
    res = mof(df, "CZ", INPUTS, 2)
    assert res.predict(df).shape == (100,)


def test_classic_is_offit_functions(synth):
    """method="classic" (SIDPAC's Gram-Schmidt of x_j * psi_parent against three orders, no
    centering) and "classic-refit" (Householder QR of the centred monomials) are two
    independent constructions of the same orthogonal functions: same reductions, PSE curve
    and PSE minimum."""
    a = mof(synth, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL, method="classic")
    b = mof(synth, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL, method="classic-refit")
    assert a.n_functions == b.n_functions == 14
    # rounding of two different orthogonalizations: measured 2.5e-9 of the largest reduction
    np.testing.assert_allclose(a.reductions, b.reductions, atol=1e-7 * b.reductions.max())
    np.testing.assert_allclose(a.pse_curve, b.pse_curve, rtol=1e-5)
    assert a.settings["sidpac_offit"] and not a.settings["refit"]


def test_classic_single_pass_orthogonality():
    """offit.m orthogonalizes each new function against the current and two previous orders
    only. Without binding per-input caps that is exact (three-term recurrence): orthogonal to
    rounding. With caps it is not, in exact arithmetic: SIDPAC's functions then overlap (its
    own 'non-orthogonal measure' printout); classic reproduces that, classic-refit does not."""
    from ident_synth import make_data

    d = make_data(n=4000)
    for orders, total, bound in (({"alpha": 6, "beta": 6, "de": 6}, 6, 1e-12),
                                 ({"alpha": 6, "beta": 4, "de": 3}, 6, None)):  # fmt: skip
        p = mof(d, "CZ", INPUTS, orders, total, method="classic").orthogonal_functions
        g = p.T @ p
        nrm = np.sqrt(np.diag(g))
        rel = np.abs(g) / np.outer(nrm, nrm)
        np.fill_diagonal(rel, 0.0)
        if bound is None:
            assert rel.max() > 1e-3  # de^3 against beta^4*de^2: about 1e-2
        else:
            assert rel.max() < bound


def test_classic_exact_polynomial():
    """Noise-free data of a polynomial inside the candidate set: offit's expansion recovers
    the coefficients (to the rounding of the expansion)."""
    rng = np.random.default_rng(3)
    x = {"a": rng.uniform(-2, 3, 3000), "b": rng.uniform(0.5, 1.5, 3000)}
    z = 1.5 - 2.0 * x["a"] + 0.7 * x["a"] * x["b"] + 0.25 * x["b"] ** 2
    res = mof(x, z, ["a", "b"], 2, noise_variance=1e-20, method="classic")
    got = {key(t): c for t, c in zip(res.terms, res.coefficients, strict=True)}
    want = {(): 1.5, (("a", 1),): -2.0, (("a", 1), ("b", 1)): 0.7, (("b", 2),): 0.25}
    assert set(got) == set(want)
    for k, v in want.items():
        assert got[k] == pytest.approx(v, abs=1e-9)


def test_classic_rejects_refit(synth):
    from upsetlab.errors import InputError

    with pytest.raises(InputError, match="classic-refit"):
        mof(synth, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL, method="classic", refit=True)
