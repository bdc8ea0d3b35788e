"""Smooth input saturation of identified components and the range flags of simulations."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from upsetlab.model.aero import BlendedPolynomialComponent, Monomial, PolynomialComponent
from upsetlab.model.aero.components import SATURATION_MARGIN
from upsetlab.model.backend import NUMPY


def _cubic(saturation=None) -> PolynomialComponent:
    return PolynomialComponent(
        terms=[
            Monomial(coefficient=1.0, powers={"alpha": 3}),
            Monomial(coefficient=-2.0, powers={"alpha": 1, "beta": 2}),
            Monomial(coefficient=0.5),
        ],  # fmt: skip
        saturation=saturation,
    )


def test_identity_inside_and_bounded_outside():
    held = _cubic({"alpha": [-1.0, 2.0]})
    free = _cubic()
    a = np.linspace(-1.0, 2.0, 301)
    env = {"alpha": a, "beta": np.full_like(a, 0.3)}
    # identical inside the box (the hold is the identity there: same floating-point value)
    np.testing.assert_array_equal(held.evaluate(NUMPY, env), free.evaluate(NUMPY, env))
    far = {"alpha": np.array([-1e6, -10.0, 10.0, 1e6]), "beta": np.zeros(4)}
    m = SATURATION_MARGIN * 3.0
    lo, hi = (-1.0 - m) ** 3 + 0.5, (2.0 + m) ** 3 + 0.5
    v = held.evaluate(NUMPY, far)
    assert np.all(np.isfinite(v))
    # bounded by the polynomial at the asymptotes lo - m, hi + m (monotone cubic here)
    assert np.all(v >= lo - 1e-9) and np.all(v <= hi + 1e-9)
    assert v[-1] == pytest.approx(hi, rel=1e-9)  # far out: the asymptote (tanh -> 1)


def test_hold_is_c2_at_the_edge():
    """First and second derivatives continuous across the edge (the third jumps)."""
    from upsetlab.model.aero.components import _smooth_hold

    lo, hi = -1.0, 2.0
    h = 1e-4
    for edge in (lo, hi):
        x = np.array([edge - 2 * h, edge - h, edge, edge + h, edge + 2 * h])
        s = _smooth_hold(NUMPY, x, lo, hi)
        d1 = np.diff(s) / h
        d2 = np.diff(s, 2) / h**2
        m = SATURATION_MARGIN * (hi - lo)
        # beyond the edge s' = sech^2(d/m) = 1 - (d/m)^2 + ...: slopes equal 1 to (2h/m)^2 on
        # both sides (no jump), and s'' = -2 d/m^2 -> 0 at the edge: curvature ~ 4h/m^2
        assert np.max(np.abs(d1 - 1.0)) < (2 * h / m) ** 2
        assert np.max(np.abs(d2)) < 4 * h / m**2


def test_casadi_and_numpy_agree_and_blended_holds():
    import casadi as ca

    from upsetlab.model.backend import CasadiBackend

    comp = BlendedPolynomialComponent(
        blend_input="alpha", centers=[0.0, 0.5, 1.0], width=0.25,
        pieces=[[Monomial(coefficient=1.0, powers={"alpha": 4})],
                [Monomial(coefficient=-1.0, powers={"alpha": 2})],
                [Monomial(coefficient=2.0, powers={"alpha": 3})]],
        saturation={"alpha": [0.0, 1.0]},
    )  # fmt: skip
    ops = CasadiBackend()
    a = ca.SX.sym("a")
    fn = ca.Function("f", [a], [comp.evaluate(ops, {"alpha": a})])
    xs = np.array([-50.0, -0.2, 0.0, 0.3, 1.0, 1.2, 80.0])
    np.testing.assert_allclose(
        np.asarray(fn(xs.reshape(1, -1))).ravel(),
        comp.evaluate(NUMPY, {"alpha": xs}),
        rtol=1e-12,
        atol=1e-14,
    )
    v = comp.evaluate(NUMPY, {"alpha": np.array([1e3, 1e6])})  # fmt: skip
    assert np.all(np.isfinite(v)) and abs(v[0] - v[1]) < 1e-9  # held: constant far out


def test_converted_box_follows_units():
    comp = _cubic({"alpha": [-5.0, 30.0]})
    k = {"alpha": math.pi / 180}
    conv = comp.converted(k)
    assert conv.saturation["alpha"] == pytest.approx([-5 * k["alpha"], 30 * k["alpha"]])
    x = np.array([0.1, 0.6, 2.0])  # rad (2.0 rad is beyond 30 deg)
    env = {"alpha": x, "beta": np.zeros(3)}
    np.testing.assert_allclose(conv.evaluate(NUMPY, env),
                               comp.evaluate(NUMPY, {"alpha": np.degrees(x), "beta": np.zeros(3)}),
                               rtol=1e-12)  # fmt: skip


def test_empty_saturation_box_rejected():
    with pytest.raises(ValueError, match=r"saturation\.alpha"):
        _cubic({"alpha": [1.0, 1.0]})


def test_simulation_flags_leaving_the_box():
    """A polynomial model with a small alpha box: the run that leaves it gets an event, a
    warning line and an UpsetlabWarning; a run that stays inside gets none."""
    from upsetlab.catalog import load_spec
    from upsetlab.errors import UpsetlabWarning
    from upsetlab.model.compiled import compile_model
    from upsetlab.sim import simulate

    spec = load_spec("gtm")
    model = compile_model(spec)
    box = {}
    for comps in spec.aerodynamics.coefficients.values():
        for c in comps:
            for k, (lo, hi) in (c.validity or {}).items():
                box[k] = (max(lo, box.get(k, (-9, 9))[0]), min(hi, box.get(k, (-9, 9))[1]))
    init = {"V": 100.0, "alpha": 0.17, "theta": 0.17, "h": 3000.0}
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        quiet = simulate(model, init, {"thrust": 5.8, "elevator": -0.038}, 0.5)
    assert not quiet.left_identified_range and quiet.warnings == []
    assert not [w for w in rec if issubclass(w.category, UpsetlabWarning)]
    # straight down at 100 ft/s: alpha = -90 deg at once, below any identified box
    with pytest.warns(UpsetlabWarning, match="leaves the identified range"):
        res = simulate(model, {"u": 0.0, "w": -100.0, "theta": 0.0, "h": 3000.0}, {}, 0.2)
    assert res.left_identified_range
    ev = [e for e in res.events if e["event"] == "validity:alpha:min"]
    assert ev and ev[0]["time"] == 0.0 and ev[0]["limit"] == pytest.approx(box["alpha"][0])
    d = res.to_dict()
    assert d["left_identified_range"] and "alpha below" in d["warnings"][0]


def test_branch_flags_leaving_the_box():
    """The F-16 level branch down to 120 ft/s passes alpha 45 deg (the top of the identified
    box) near 132 ft/s: validity-limit events, flagged points, a warnings line and an
    UpsetlabWarning."""
    from upsetlab.analysis.motions import level
    from upsetlab.bifurcation.trim_branch import continue_trim
    from upsetlab.catalog import load_model
    from upsetlab.errors import UpsetlabWarning

    with pytest.warns(UpsetlabWarning, match="branch leaves the identified range"):
        br = continue_trim(load_model("f16"), level(502.0), "V", (120.0, 502.0), direction=-1)
    assert any(sp.kind == "validity-limit" for sp in br.special_points)
    assert br.within_validity is not None and not br.within_validity.all()
    assert br.to_dict()["warnings"] == br.warnings and len(br.warnings) == 1
