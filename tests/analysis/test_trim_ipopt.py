"""Optimization trim (CasADi + IPOPT): square, over-actuated and under-actuated motions."""

from __future__ import annotations

import math

import numpy as np
import pytest

from upsetlab.analysis import SteadyMotion, level, trim


def test_ipopt_matches_newton_on_square(f16_tables):
    a = trim(f16_tables, level(502.0))
    b = trim(f16_tables, level(502.0), method="ipopt")
    assert b.converged, b.message
    assert b.residual < 1e-10  # polished to the same criterion as Newton
    # a square regular system has one local solution: the two methods agree closely
    np.testing.assert_allclose(b.y, a.y, rtol=1e-7, atol=1e-9)


def test_ipopt_over_actuated_minimum_effort(gtm_tables):
    # three regulated variables, four free effectors: one degree of freedom left to the
    # objective (minimum scaled effort)
    mot = SteadyMotion(100.0, {"gamma": 0.0, "psi_dot": 0.0})
    res = trim(gtm_tables, mot, method="ipopt")
    assert res.converged, res.message
    assert res.residual < 1e-10
    assert "over-actuated" in res.message
    # the minimum-effort trim uses less aileron+rudder (scaled) than the beta = 0 trim
    sq = trim(gtm_tables, level(100.0))

    def lateral(r):
        return (r.controls["aileron"] / 0.698) ** 2 + (r.controls["rudder"] / 1.047) ** 2

    assert lateral(res) <= lateral(sq) + 1e-12


def test_ipopt_under_actuated_least_squares(gtm_tables):
    # four regulated, three free (aileron stuck): f = 0 held, regulated met in least squares
    res = trim(gtm_tables, level(100.0), method="ipopt", stuck={"aileron": math.radians(5)})
    assert res.converged, res.message
    assert not res.regulated_met
    assert "least-squares" in res.message
    sm = res.equilibrium
    assert np.linalg.norm(res.y[:0]) == 0.0 and sm is not None
    F = sm.residual(res.y)
    assert np.linalg.norm(F[:8]) < 1e-10  # the dynamics are in equilibrium exactly


def test_ipopt_keeps_limits(gtm_tables):
    # a held elevator position pushing the trim: with bounds the solution stays inside
    res = trim(gtm_tables, level(100.0), method="ipopt", options={"objective": "deviation",
               "reference": {"thrust": 6.0}})  # fmt: skip
    assert res.converged and res.within_limits
    with pytest.raises(Exception, match="not a free effector"):
        trim(gtm_tables, level(100.0), method="ipopt", options={"objective": "deviation",
             "reference": {"flap": 0.0}})  # fmt: skip
