"""Issue 10, the engine's word: status codes, one stability convention, no silent fallback,
guarded NRS steps, fold detection for every method, honest stop reasons."""

from __future__ import annotations

import warnings

import casadi as ca
import numpy as np
import pytest

from upsetlab.continuation import Branch, BranchStatus, continuation
from upsetlab.continuation import examples as ex
from upsetlab.errors import InputError
from upsetlab.stability import (
    STABILITY_TOL,
    classify,
    count_unstable,
    is_stable,
    unstable_mask,
)

# -- one stability convention ------------------------------------------------------------------


def test_stability_convention_numbers():
    # rho = 10: threshold 1e-8; 1e-12 is rounding (neutral), 1e-6 a real growth
    ev = np.array([1e-12, -1e-12, 1e-6, -10.0, 0.5 + 3j, 0.5 - 3j])
    assert list(classify(ev)) == [
        "neutral",
        "neutral",
        "unstable",
        "stable",
        "unstable",
        "unstable",
    ]
    assert count_unstable(ev) == (3, 2)
    assert not is_stable(ev)
    assert is_stable(np.array([1e-12, -1.0 + 2j, -1.0 - 2j]))
    assert list(is_stable(np.array([[1e-3, -1.0], [-1e-3, -1.0]]))) == [False, True]
    assert STABILITY_TOL == 1e-9
    assert not is_stable(np.array([np.nan, -1.0]))


def test_no_second_convention_in_the_sources():
    """Every module decides stability through upsetlab.stability (no local thresholds)."""
    from pathlib import Path

    import upsetlab

    root = Path(upsetlab.__file__).parent
    bad = []
    for path in root.rglob("*.py"):
        if path.name == "stability.py":
            continue
        text = path.read_text()
        for pattern in (".real > 0)", ".real < 0.0)", "STABILITY_TOL = 1e-6", "real < tol"):
            if pattern in text:
                bad.append((str(path.relative_to(root)), pattern))
    assert not bad


def test_branch_counts_use_the_convention():
    b = continuation(ex.ab, [0, 0], 0.0, (0, 0.25), args=(17.0, 3.0))
    for e, nu in zip(b.eigenvalues, b.n_unstable, strict=True):
        assert nu == count_unstable(e)[0]
    assert np.array_equal(b.stable, ~np.any(unstable_mask(b.eigenvalues), axis=1))


# -- status codes ------------------------------------------------------------------------------


def test_branch_status_codes():
    b = continuation(ex.ab, [0, 0], 0.0, (0, 0.25), args=(17.0, 3.0))
    assert b.status == BranchStatus.REACHED_END and b.success and b.message == b.stop_reason
    d = b.to_dict()
    assert d["status"] == 0 and d["success"] is True and d["message"] == b.stop_reason
    nat = continuation(ex.ab, [0, 0], 0.0, (0, 0.25), method="natural", args=(17.0, 3.0))
    assert nat.status == BranchStatus.FOLD_NOT_PASSED and not nat.success
    short = continuation(ex.ab, [0, 0], 0.0, (0, 0.25), args=(17.0, 3.0), options={"max_steps": 3})
    assert short.status == BranchStatus.MAX_STEPS and short.success
    stop = continuation(
        ex.ab, [0, 0], 0.0, (0, 0.25), args=(17.0, 3.0), options={"stop_at": ["hopf"]}
    )
    assert stop.status == BranchStatus.STOPPED_AT_POINT and stop.success
    out = continuation(ex.ab, [0, 0], 0.5, (0, 0.25), args=(17.0, 3.0))
    assert out.status == BranchStatus.START_FAILED and not out.success


def test_success_does_not_parse_the_reason():
    b = continuation(ex.ab, [0, 0], 0.0, (0, 0.25), args=(17.0, 3.0))
    fake = Branch(**{**b.__dict__, "stop_reason": "reached the end, sort of", "status": -4})
    assert not fake.success
    fake = Branch(**{**b.__dict__, "stop_reason": "something odd", "status": 1})
    assert fake.success


# -- no silent fallback ------------------------------------------------------------------------


def test_options_must_be_integers():
    for bad in (2.5, True, "10", float("nan")):
        with pytest.raises(InputError, match="max_steps"):
            continuation(
                ex.ab, [0, 0], 0.0, (0, 0.25), args=(17.0, 3.0), options={"max_steps": bad}
            )


def test_event_that_raises_reaches_the_user():
    def ev(y, mu):
        raise RuntimeError("my event is broken")

    with pytest.raises(InputError, match="events.*RuntimeError.*my event is broken"):
        continuation(ex.ab, [0, 0], 0.0, (0, 0.25), args=(17.0, 3.0), options={"events": [ev]})


def test_branching_function_is_not_traced_silently():
    """float() of a CasADi symbol is NaN: `if float(y[0]) > 0.5` would trace to one branch.
    The trace is compared with the function itself: at the start the problem falls back to
    finite differences with a warning; later on the branch it raises."""

    def g(y, mu):
        if float(y[0]) > 0.5:
            return [y[0] - mu + 0.1 * (y[0] - 0.5)]
        return [y[0] - mu]

    with pytest.raises(InputError, match="trace differs"):
        continuation(g, [0.0], 0.0, (0, 1))
    with pytest.warns(UserWarning, match="trace of fun differs"):
        b = continuation(g, [0.8], 0.8, (0.6, 1.0))
    assert not b.problem.traced
    # on the branch y > 0.5: 1.1 y - 0.05 = mu
    assert b.y[-1, 0] == pytest.approx((1.0 + 0.05) / 1.1, rel=1e-6)  # FD-accurate corrector


def test_fast_call_path_casadi_38():
    """FastFunction uses a function buffer (CasADi 3.8: one-dimensional buffers only), also
    for sparse outputs, and agrees with CasADi's own call."""
    from upsetlab.continuation._casadi_tools import FastFunction

    x = ca.SX.sym("x", 3)
    f = ca.Function("f", [x], [ca.vertcat(x[0] * x[1], ca.sin(x[2]), 0), ca.jacobian(x * x, x)])
    fast = FastFunction(f)
    z = np.array([0.3, -1.2, 2.0])
    out = fast(z)
    ref = [np.asarray(r.full()) for r in f(z)] if isinstance(f(z), (list, tuple)) else None
    assert ref is not None
    for a, r in zip(out, ref, strict=True):
        assert a.shape == r.shape and np.array_equal(a, r)
    assert fast._buf is not None  # the fast path, no fallback attribute to fall back on


# -- NRS and kwatny-chang ----------------------------------------------------------------------


@pytest.mark.parametrize("method", ["nrs", "kwatny-chang", "natural"])
def test_fold_detection_for_every_method(method):
    """A fold passed or approached is located whatever the method (cusp: x^3 - x + mu)."""
    b = continuation(ex.cusp, [-1.2], -1.0, (-1.0, 1.0), method=method, args=(1.0,))
    if method == "natural":
        assert b.status == BranchStatus.FOLD_NOT_PASSED
        return
    folds = b.points("fold")
    assert folds and all(f.converged for f in folds)
    x_fold = 1 / np.sqrt(3.0)
    mu_fold = 2 / (3 * np.sqrt(3.0))
    assert any(abs(abs(f.mu) - mu_fold) < 1e-9 for f in folds)
    assert any(abs(abs(f.y[0]) - x_fold) < 1e-8 for f in folds)


@pytest.mark.parametrize("method", ["nrs", "kwatny-chang"])
def test_nrs_steps_do_not_depend_on_units(method):
    """lambda_0 comes from the scaled F_y: writing the unknown in other units (x = 1000 X)
    gives the same folds."""

    def cusp_milli(y, mu, lam):
        x = y[0] / 1000.0
        return [1000.0 * (x**3 - lam * x + mu) / 1000.0]

    b1 = continuation(ex.cusp, [-1.2], -1.0, (-1.0, 1.0), method=method, args=(1.0,))
    b2 = continuation(cusp_milli, [-1200.0], -1.0, (-1.0, 1.0), method=method, args=(1.0,))
    m1 = sorted(f.mu for f in b1.points("fold"))
    m2 = sorted(f.mu for f in b2.points("fold"))
    assert len(m1) == len(m2) > 0
    assert np.allclose(m1, m2, rtol=1e-9, atol=0)


def test_smoothness_test_tells_a_kink_from_a_smooth_fold():
    from upsetlab.continuation.core import Tracker, make_weights
    from upsetlab.continuation.options import ContinuationOptions
    from upsetlab.continuation.problem import ContinuationProblem

    opts = ContinuationOptions()
    smooth = ContinuationProblem(lambda y, mu: [y[0] ** 2 + mu], 1)
    kink = ContinuationProblem(lambda y, mu: [np.abs(y[0]) + mu + 0.1 * y[0]], 1)
    for prob, expect_kink in ((smooth, False), (kink, True)):
        z = np.array([1e-5, 0.0])
        tr = Tracker(prob, opts, make_weights(prob, z, opts), "arclength")
        tr.T.append(np.array([1.0, 0.0]))
        mis = tr.smoothness_mismatch(z)
        assert (mis > 0.1) == expect_kink, mis


def test_nrs_passes_the_smooth_gtm_fold():
    """nrs used to stop at a smooth GTM fold with 'F is not smooth there' (issue 10).

    The shipped gtm (identified over alpha -5..85 deg) has no level-flight fold above its
    thrust limit; with the aileron stuck at +5 deg (regulating V, gamma, psi_dot with thrust,
    elevator, rudder) its branch folds at 92.06 ft/s and turns back at 92.37 ft/s (a narrow S,
    both smooth folds of the polynomial model, as the tables' 92.30/92.55; docs/bifurcation.md).
    """
    import math

    from upsetlab.analysis.motions import SteadyMotion
    from upsetlab.bifurcation.trim_branch import continue_trim
    from upsetlab.catalog import load_model

    cm = load_model("gtm")
    motion = SteadyMotion(regulate={"V": 100.0, "gamma": 0.0, "psi_dot": 0.0})
    stuck = {"aileron": math.radians(5.0)}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        tb = continue_trim(cm, motion, "V", (85.0, 100.0), method="nrs", direction=-1, stuck=stuck)
    assert tb.success and tb.status == BranchStatus.REACHED_END, tb.stop_reason
    assert "not smooth" not in tb.stop_reason
    folds = [sp.mu for sp in tb.special_points if sp.kind == "fold"]
    # the arclength values (measured 92.06088741760264, 92.37362227833145; nrs agrees to 2e-14):
    # both located by the same fold Newton, so 1e-7 is the located points' tolerance
    assert folds == pytest.approx([92.06088742, 92.37362228], abs=1e-7)
