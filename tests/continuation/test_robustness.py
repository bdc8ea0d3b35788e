"""Bad problems stop with a reason and keep the points found; bad input raises InputError."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from upsetlab.continuation import (
    ContinuationOptions,
    FiniteDifferenceWarning,
    continuation,
)
from upsetlab.continuation import examples as ex
from upsetlab.errors import InputError


def test_singular_start():
    # F = y^2 - mu^2 has a branch point at the origin: [F_y F_mu] = 0
    b = continuation(lambda y, mu: [y[0] ** 2 - mu**2], [0.0], 0.0, (-1, 1))
    assert b.stop_reason.startswith("singular start")
    assert len(b) == 0


def test_nan_in_f():
    # log(0.5 - mu) is NaN for mu > 0.5 and the branch runs off to -inf before it
    b = continuation(
        lambda y, mu: [y[0] - np.log(0.5 - mu)], [0.0], 0.0, (0, 1), options={"max_steps": 400}
    )
    assert not b.stop_reason.startswith("reached mu_range end")
    assert "NaN" in b.stop_reason
    assert len(b) > 3 and np.all(b.mu <= 0.5 + 1e-12)


def test_start_newton_does_not_converge():
    b = continuation(
        lambda y, mu: [np.arctan(y[0]) - mu],
        [30.0],
        0.0,
        (-1, 1),
        options={"max_newton_iter_locate": 10},
    )
    assert "start" in b.stop_reason
    assert len(b) == 0


def test_parameter_out_of_range():
    b = continuation(ex.cusp, [0.0], 5.0, (-1, 1), args=(1.0,))
    assert b.stop_reason.startswith("parameter out of range")


def test_newton_failure_keeps_points():
    # exp blows up: y = exp(mu y) -> the branch folds and goes to infinity; with max_steps
    # and a ds_max, the run ends with a reason, never hangs
    b = continuation(
        lambda y, mu: [y[0] - np.exp(10 * mu * y[0])],
        [1.0],
        0.0,
        (-1, 1),
        options={"max_steps": 300},
    )
    assert b.stop_reason
    assert len(b) > 5
    assert b.points("fold")


def test_max_steps():
    b = continuation(ex.cusp, [0.0], 0.0, (-1, 1), args=(1.0,), options={"max_steps": 3})
    assert b.stop_reason.startswith("max_steps")
    assert len(b) == 4


def test_bad_inputs():
    with pytest.raises(InputError):
        continuation(ex.cusp, [0.0], 0.0, (-1, 1), method="euler", args=(1.0,))
    with pytest.raises(InputError):
        continuation(ex.cusp, [0.0], 0.0, (1, -1), args=(1.0,))
    with pytest.raises(InputError):
        continuation(ex.cusp, [0.0], 0.0, (-1, 1), args=(1.0,), options={"dss": 1})
    with pytest.raises(InputError):
        ContinuationOptions(ds=-1).validate()


def test_untraceable_function_uses_finite_differences():
    def f(y, mu):
        x = float(y[0])  # float() cannot take a CasADi symbol
        return np.array([mu + x - math.pow(x, 3)])

    with pytest.warns(FiniteDifferenceWarning):
        b = continuation(f, [0.0], 0.0, (-1, 1))
    folds = b.points("fold")
    # finite-difference derivatives: about 1e-6 accuracy only
    assert folds and abs(folds[0].mu - 2 / (3 * math.sqrt(3))) < 1e-5


def test_results_serialise():
    b = continuation(
        ex.ab,
        [0, 0],
        0.0,
        (0, 0.25),
        args=(17.0, 3.0),
        options={"events": {"u1_half": lambda y, mu: y[0] - 0.5}},
    )
    d = b.to_dict()
    json.dumps(d)
    df = b.to_dataframe()
    assert len(df) == len(b) and {"mu", "y0", "y1", "stable"} <= set(df.columns)
    ev = b.points("event")
    assert ev and abs(ev[0].y[0] - 0.5) < 1e-12
    # the event point is on the branch: p1 = u1 e^{-u2} / (1 - u1), u2 = 17 u1 / 4
    assert abs(ev[0].mu - 0.5 * math.exp(-17 * 0.5 / 4) / 0.5) < 1e-12


def test_casadi_expression_input_and_block_stability():
    import casadi as ca

    y = ca.SX.sym("y", 2)
    mu = ca.SX.sym("mu")
    expr = ca.vertcat(*ex.ab(y, mu, 17.0, 3.0))
    b = continuation((expr, y, mu), [0, 0], 0.0, (0, 0.25))
    assert any(abs(p.mu - 0.1219011608108) < 1e-12 for p in b.points("fold"))
    b2 = continuation(ex.ab, [0, 0], 0.0, (0, 0.25), args=(17.0, 3.0), stability=1)
    assert b2.eigenvalues.shape[1] == 1


def test_function_that_raises_reaches_the_user():
    """A user function that raises (outside its domain) is an InputError with its message
    (issue 10: not a stop reason "NaN in F")."""
    import math

    import numpy as np

    from upsetlab.continuation import continuation
    from upsetlab.errors import InputError

    def f(y, mu):
        # math.sqrt cannot be traced (finite differences are used) and raises below mu = 0.5
        return [y[0] ** 2 - math.sqrt(float(np.ravel(mu)[0]) - 0.5)]

    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with pytest.raises(InputError, match="fun raised ValueError .*math domain error"):
            continuation(f, np.array([0.84]), 1.0, (0.0, 2.0), method="natural", direction=-1)
