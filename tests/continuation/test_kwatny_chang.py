"""The parameter increments of kwatny-chang: the paper's Delta mu_max when the user gives
``dmu``, adaptive (starting at width/50, growing after easy steps up to the cubic's reach
at s = ds_max) when not. Special points are located by Newton on their defining systems
whatever the steps, so both runs must agree with the references to 1e-9 (test_benchmarks)."""

from __future__ import annotations

import numpy as np
import pytest

from upsetlab.continuation import continuation
from upsetlab.continuation import examples as ex
from upsetlab.errors import InputError

R = ex.REFERENCE
AB = dict(args=(17.0, 3.0), method="kwatny-chang")


def increments(b):
    return np.abs(np.diff(b.mu))


def test_given_dmu_is_the_papers_maximum():
    b = continuation(ex.ab, [0, 0], 0.0, (0, 0.25), options={"dmu": 0.005}, **AB)
    assert b.options.dmu_adapt is False
    assert b.stop_reason.startswith("reached mu_range end")
    # never above Delta mu_max (1e-12: the rounding of mu_i + dmu)
    assert increments(b).max() <= 0.005 + 1e-12
    # and it is reached: the flat part of the branch is walked at the maximum
    assert np.sum(np.isclose(increments(b), 0.005, rtol=1e-9)) >= 20


def test_default_increment_adapts_within_the_cubics_reach():
    b = continuation(ex.ab, [0, 0], 0.0, (0, 0.25), **AB)
    assert b.options.dmu_adapt is True and b.options.dmu == pytest.approx(0.25 / 50)
    assert b.options.dmu_min == pytest.approx(0.25 / 50 * 1e-3)  # as before
    # it grows past the starting increment where the Newton corrections are easy
    assert increments(b).max() > 4 * 0.005
    # the step-2 points lie at s <= ds_max on their cubic (b.ds holds s for them)
    assert b.ds.max() <= b.options.ds_max * (1 + 1e-9)
    fixed = continuation(ex.ab, [0, 0], 0.0, (0, 0.25), options={"dmu": 0.005}, **AB)
    assert len(b) < 0.6 * len(fixed)
    # the same special points, each located by Newton on its defining system
    for kind in ("fold", "hopf"):
        got = sorted(p.mu for p in b.points(kind))
        ref = sorted(p.mu for p in fixed.points(kind))
        assert got == pytest.approx(ref, rel=1e-12, abs=0), kind
    assert sorted(p.mu for p in b.points("fold")) == pytest.approx(
        sorted(R["ab17"]["fold"]), rel=1e-9
    )


def test_explicit_dmu_adapt():
    # dmu given but adaptive on request: dmu is then only the starting increment
    b = continuation(ex.ab, [0, 0], 0.0, (0, 0.25), options={"dmu": 0.005, "dmu_adapt": True}, **AB)
    assert increments(b).max() > 4 * 0.005
    # the default dmu but not adaptive: width/50 is the maximum
    b = continuation(ex.ab, [0, 0], 0.0, (0, 0.25), options={"dmu_adapt": False}, **AB)
    assert increments(b).max() <= 0.005 + 1e-12


def test_dmu_adapt_must_be_a_bool():
    with pytest.raises(InputError, match="options.dmu_adapt"):
        continuation(ex.ab, [0, 0], 0.0, (0, 0.25), options={"dmu_adapt": "yes"}, **AB)
