"""Gain interpolation: the numeric and the CasADi piecewise cubic agree, and stay C2."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest
from scipy.interpolate import CubicSpline

from upsetlab.control.schedule import ScheduledArray
from upsetlab.errors import InputError


def test_spline_matches_scipy_inside_and_continues_linearly_outside():
    rng = np.random.default_rng(3)
    w = np.array([60.0, 70.0, 85.0, 90.0, 120.0])
    vals = rng.normal(size=(5, 2, 3))
    s = ScheduledArray(w, vals)
    ref = CubicSpline(w, vals.reshape(5, -1), axis=0, bc_type="natural")
    sym = ca.SX.sym("w")
    fn = ca.Function("f", [sym], [s.symbolic_matrix(sym)])
    for t in (60.0, 63.3, 70.0, 88.8, 119.0, 120.0):
        np.testing.assert_allclose(s(t).ravel(), ref(t), rtol=0, atol=1e-13)
        np.testing.assert_allclose(np.asarray(fn(t)), s(t), rtol=0, atol=1e-13)
    # outside: the end value plus the end slope times the distance (natural end: no curvature)
    for t, end in ((50.0, 60.0), (130.0, 120.0)):
        lin = ref(end) + ref(end, 1) * (t - end)
        np.testing.assert_allclose(s(t).ravel(), lin, atol=1e-12)
        np.testing.assert_allclose(np.asarray(fn(t)).ravel(), lin, atol=1e-12)
    # C2 at the right end: one-sided second differences agree (both ~0)
    h = 1e-3
    d2_in = (s(120.0) - 2 * s(120.0 - h) + s(120.0 - 2 * h)) / h**2
    d2_out = (s(120.0 + 2 * h) - 2 * s(120.0 + h) + s(120.0)) / h**2
    np.testing.assert_allclose(d2_in, d2_out, atol=1e-3)


def test_short_schedules_and_bad_input():
    s1 = ScheduledArray([5.0], [[1.0, 2.0]])
    assert s1(-3.0).tolist() == [1.0, 2.0]
    s2 = ScheduledArray([0.0, 2.0], [[0.0], [4.0]])
    assert s2(1.0)[0] == pytest.approx(2.0) and s2(3.0)[0] == pytest.approx(6.0)
    with pytest.raises(InputError, match="not increasing"):
        ScheduledArray([1.0, 1.0, 2.0], np.zeros((3, 1)))
    with pytest.raises(InputError, match="values for"):
        ScheduledArray([1.0, 2.0], np.zeros((3, 1)))


def test_regulator_dict_is_json(stuck_regulator):
    import json

    from upsetlab.results import to_json

    d = json.loads(to_json(stuck_regulator.to_dict()))
    assert d["schema"] == "upsetlab.controller/1" and d["success"] and d["status"] == 1
    assert len(d["Kx"]) == 6 and len(d["Kx"][0]) == 3 and len(d["Kx"][0][0]) == 8
