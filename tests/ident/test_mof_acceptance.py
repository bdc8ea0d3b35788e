"""Acceptance: a known 16-term polynomial among 70 candidates, 2 % noise, N = 20,000."""

from __future__ import annotations

import json

import numpy as np
import pytest
from ident_synth import INPUTS, MAX_ORDER, MAX_TOTAL, TRUE, key

from upsetlab.ident import candidate_terms, mof


def _check_model(res, max_false: int = 1) -> None:
    found = {key(t) for t in res.terms}
    missing = set(TRUE) - found
    false = found - set(TRUE)
    assert not missing, f"true terms not found: {missing}"
    assert len(false) <= max_false, f"false terms: {false}"
    for t, c, s in zip(res.terms, res.coefficients, res.standard_errors, strict=True):
        # within 3 standard errors: the coefficients are least-squares estimates with
        # Gaussian noise, so |error| / se is ~N(0, 1); 3 sigma is the acceptance criterion
        assert abs(c - TRUE.get(key(t), 0.0)) <= 3.0 * s, (t, c, TRUE.get(key(t)), s)


def test_candidate_count():
    assert len(candidate_terms(INPUTS, MAX_ORDER, MAX_TOTAL)) == 70


def test_classic_refit_acceptance(synth):
    res = mof(synth, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL, method="classic-refit")
    assert res.n_candidates == 70
    assert res.n_points == 20_000
    _check_model(res)
    # 2 % noise: the fit error is the noise level (rms of noise / rms of z = 2 %); 2.1 allows
    # for the sample scatter of the noise rms (relative s.d. 1/sqrt(2N) = 0.5 %)
    assert 1.9 < res.fit_error_percent < 2.1
    assert res.r2 > 0.999


def test_classic_refit_acceptance_known_noise(synth):
    res = mof(
        synth,
        "CZ",
        INPUTS,
        MAX_ORDER,
        MAX_TOTAL,
        method="classic-refit",
        noise_variance=float(synth["_noise_var"][0]),
    )
    _check_model(res)


def test_classic_sidpac_on_the_acceptance_problem(synth):
    """SIDPAC offit.m as published on the same problem: every true term is found, but the
    pruned expansion keeps false terms and biased coefficients (the reason classic-refit
    exists). Measured: 14 functions, 21 terms (5 false), fit error 2.20 %."""
    res = mof(synth, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL, method="classic")
    found = {key(t) for t in res.terms}
    assert not set(TRUE) - found
    assert res.n_functions == 14  # the same PSE minimum as classic-refit (same functions)
    assert len(found - set(TRUE)) >= 1  # the documented weakness: cannot pass silently
    # the expansion is no least-squares fit: error above the 2 % noise level (measured 2.20)
    assert 2.0 < res.fit_error_percent < 2.3


def test_forward_acceptance(synth):
    res = mof(synth, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL, method="forward")
    _check_model(res)


def test_forward_greedy_path_alone_is_not_enough(synth):
    """Without the stepwise refinement the greedy path trades alpha^4 for a proxy (alpha^6,
    collinear with it over alpha in [-10, 40]): the reason refine=True is the default."""
    res = mof(synth, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL, method="forward", refine=False)
    assert (("alpha", 4),) not in {key(t) for t in res.terms}


def test_forward_acceptance_known_noise(synth):
    res = mof(
        synth,
        "CZ",
        INPUTS,
        MAX_ORDER,
        MAX_TOTAL,
        method="forward",
        noise_variance=float(synth["_noise_var"][0]),
    )
    _check_model(res)


@pytest.mark.parametrize("method", ["classic-refit", "forward"])
def test_basis_orthogonal(synth, method):
    res = mof(synth, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL, method=method)
    p = res.orthogonal_functions
    assert p is not None and p.shape[0] == 20_000
    g = p.T @ p
    nrm = np.sqrt(np.diag(g))
    rel = np.abs(g) / np.outer(nrm, nrm)
    np.fill_diagonal(rel, 0.0)
    # acceptance bound 1e-10 relative (Householder QR / CGS2 give ~1e-15)
    assert rel.max() < 1e-10


def test_result_outputs(synth, tmp_path):
    res = mof(synth, "CZ", INPUTS, MAX_ORDER, MAX_TOTAL)
    assert len(res.pse_curve) == len(res.mse_curve) == 70
    j = res.n_functions
    assert res.pse_curve[j - 1] == res.pse_curve.min()
    # MSE after all 70 functions is the residual of the full least-squares fit: never above the
    # value at the PSE minimum (monotone non-increasing curve; 1e-12 relative rounding)
    assert np.all(np.diff(res.mse_curve) <= 1e-12 * res.mse_curve[0])
    d = res.to_dict()
    text = json.dumps(d)
    assert "pse_curve" in text and len(d["terms"]) == len(res.terms)
    assert "alpha" in res.summary()
    comp = res.to_component("CZ_poly")
    from upsetlab.model.backend import NUMPY

    env = {n: synth[n] for n in INPUTS}
    # the component and predict() evaluate the same polynomial: equal to rounding
    np.testing.assert_allclose(
        comp.evaluate(NUMPY, env), res.predict(synth), rtol=1e-12, atol=1e-12
    )
    assert comp.validity["alpha"] == pytest.approx([synth["alpha"].min(), synth["alpha"].max()])
    import matplotlib

    matplotlib.use("Agg")
    axes = res.plot()
    assert len(axes) == 2
    axes[0].figure.savefig(tmp_path / "pse.png")
