"""Compact blends (``blend="compact"``) and the rational hold (``hold="rational"``)."""

from __future__ import annotations

import math

import casadi as ca
import numpy as np
import pydantic
import pytest

from upsetlab.model.aero import BlendedPolynomialComponent, Monomial, PolynomialComponent
from upsetlab.model.aero.blended import smooth_step
from upsetlab.model.aero.components import SATURATION_MARGIN, _smooth_hold
from upsetlab.model.backend import NUMPY, SYMPY, CasadiBackend

CENTERS = [-0.1, 0.1, 0.3, 0.5, 0.9, 1.2]
POWERS = ({}, {"alpha": 1}, {"alpha": 2, "beta": 1}, {"beta": 2}, {"alpha": 3})


def _component(centered: bool, seed: int = 1) -> BlendedPolynomialComponent:
    rng = np.random.default_rng(seed)
    pieces = [
        [Monomial(coefficient=float(rng.normal()), powers=p) for p in POWERS] for _ in CENTERS
    ]
    return BlendedPolynomialComponent(
        blend_input="alpha", centers=CENTERS, pieces=pieces, blend="compact", centered=centered
    )


def _casadi(comp):
    """f, df/da, d2f/da2 and d3f/da3 as compiled by a model (the grouped lookup form)."""
    ops = CasadiBackend()
    ops.group_tables(comp.lookup_tables())
    a, b = ca.SX.sym("a"), ca.SX.sym("b")
    f = comp.evaluate(ops, {"alpha": a, "beta": b})
    d1 = ca.gradient(f, a)
    d2 = ca.gradient(d1, a)
    d3 = ca.gradient(d2, a)
    return ca.Function("f", [a, b], [f, d1, d2, d3])


def _piece(comp, i, a, b):
    """Piece i alone, with its derivatives in alpha (exact, from the monomials)."""
    c = comp.centers[i] if comp.centered else 0.0
    out = np.zeros(4)
    for t in comp.pieces[i]:
        e = t.powers.get("alpha", 0)
        rest = t.coefficient * b ** t.powers.get("beta", 0)
        for k in range(4):
            if e >= k:
                out[k] += rest * math.perm(e, k) * (a - c) ** (e - k)
    return out


@pytest.mark.parametrize("centered", [False, True])
def test_lookup_form_equals_the_weighted_sum(centered):
    comp = _component(centered)
    fn = _casadi(comp)
    rng = np.random.default_rng(7)
    a = np.concatenate([np.linspace(-0.6, 1.7, 1500), CENTERS])
    b = rng.normal(size=a.size)
    got = np.asarray(fn(a.reshape(1, -1), b.reshape(1, -1))[0]).ravel()
    # the NumPy backend sums the weighted pieces: the same function, other rounding
    # (raw powers against centred ones: a few ulps of values of order 10)
    np.testing.assert_allclose(got, comp.evaluate(NUMPY, {"alpha": a, "beta": b}), atol=1e-13)


@pytest.mark.parametrize("centered", [False, True])
def test_at_each_center_the_piece_itself_to_third_derivative(centered):
    """At c_k the weight of piece k is 1 with every derivative of the others' 0."""
    comp = _component(centered, seed=3)
    fn = _casadi(comp)
    for i, c in enumerate(CENTERS):
        for b in (0.0, 0.7):
            got = np.array([float(v) for v in fn(c, b)])
            # rounding of values ~10 and of raw powers; derivatives the same polynomials
            np.testing.assert_allclose(got, _piece(comp, i, c, b), rtol=1e-12, atol=1e-12)


def test_derivatives_match_finite_differences_between_centers():
    comp = _component(False, seed=5)
    fn = _casadi(comp)
    a = np.linspace(-0.05, 1.15, 97)
    h = 1e-5
    for k in range(3):  # d^(k+1) by a central difference of d^k (error ~ h^2 f^(k+3))
        lo = np.asarray(fn((a - h).reshape(1, -1), 0.4)[k]).ravel()
        hi = np.asarray(fn((a + h).reshape(1, -1), 0.4)[k]).ravel()
        got = np.asarray(fn(a.reshape(1, -1), 0.4)[k + 1]).ravel()
        scale = np.max(np.abs(got)) + 1.0
        assert np.max(np.abs((hi - lo) / (2 * h) - got)) < 1e-5 * scale


def test_weights_partition_of_unity_two_at_a_time_and_smooth():
    a = np.linspace(-1.0, 2.0, 3001)
    comp = _component(False)
    w = np.array(comp.weights(NUMPY, a))
    np.testing.assert_allclose(w.sum(axis=0), 1.0, rtol=0, atol=1e-15)
    assert np.all(w >= 0)
    assert np.max((w > 1e-200).sum(axis=0)) == 2  # compact support: two pieces at a time
    # beyond the end centers the end pieces alone
    assert np.all(w[0, a <= CENTERS[0]] == 1.0) and np.all(w[-1, a >= CENTERS[-1]] == 1.0)
    # the step: s(0) = 0, s(1) = 1, s(1/2) = 1/2, symmetric, slope 2 at the middle
    t = np.array([0.0, 0.25, 0.5, 0.75, 1.0])
    s = smooth_step(NUMPY, t)
    assert s[0] < 1e-200 and s[-1] == 1.0 and s[2] == 0.5
    np.testing.assert_allclose(s + s[::-1], 1.0, rtol=0, atol=1e-15)
    h = 1e-6
    assert (smooth_step(NUMPY, 0.5 + h) - smooth_step(NUMPY, 0.5 - h)) / (2 * h) == (
        pytest.approx(2.0, rel=1e-8)
    )  # s'(1/2) = -s(1-s) g'(1/2), g(t) = 1/t - 1/(1-t): 1/4 * 8


def test_units_conversion_sympy_and_validation():
    comp = _component(True)
    k = {"alpha": 180.0 / math.pi}  # to degrees
    deg = comp.converted(k)
    assert deg.blend == "compact" and deg.width is None
    a = np.linspace(-0.5, 1.6, 50)
    np.testing.assert_allclose(
        deg.evaluate(NUMPY, {"alpha": np.degrees(a), "beta": 0.3}),
        comp.evaluate(NUMPY, {"alpha": a, "beta": 0.3}),
        rtol=1e-12,
        atol=1e-13,
    )
    import sympy as sp

    x, y = sp.symbols("alpha beta")
    expr = comp.evaluate(SYMPY, {"alpha": x, "beta": y})
    got = float(expr.subs({x: 0.37, y: 0.2}))
    assert got == pytest.approx(float(comp.evaluate(NUMPY, {"alpha": 0.37, "beta": 0.2})))
    with pytest.raises(pydantic.ValidationError, match="width: 0.1 is not used by blend"):
        BlendedPolynomialComponent(
            blend_input="alpha", centers=[0.0, 1.0], width=0.1, blend="compact",
            pieces=[[], []],
        )  # fmt: skip


def test_compact_model_compiles_to_one_lookup_per_center_set():
    """In a model all compact blends of one center set share one interpolant call."""
    comps = [_component(False, seed=s) for s in (1, 2, 3)]
    ops = CasadiBackend()
    ops.group_tables([t for c in comps for t in c.lookup_tables()])
    assert len(ops._groups) == 1
    a, b = ca.SX.sym("a"), ca.SX.sym("b")
    f = sum(c.evaluate(ops, {"alpha": a, "beta": b}) for c in comps)
    fn = ca.Function("f", [a, b], [f])
    calls = [k for k in range(fn.n_instructions()) if fn.instruction_id(k) == ca.OP_CALL]
    assert len(calls) == 1
    want = sum(c.evaluate(NUMPY, {"alpha": 0.41, "beta": -0.3}) for c in comps)
    assert float(fn(0.41, -0.3)) == pytest.approx(want, rel=1e-13)


def test_rational_hold_bounded_c4_and_identity_inside():
    lo, hi = -1.0, 2.0
    m = SATURATION_MARGIN * (hi - lo)
    x = np.linspace(lo, hi, 101)
    np.testing.assert_array_equal(_smooth_hold(NUMPY, x, lo, hi, "rational"), x)
    far = np.array([-1e9, -5.0, 5.0, 1e9])
    v = _smooth_hold(NUMPY, far, lo, hi, "rational")
    assert np.all(v >= lo - m) and np.all(v <= hi + m) and v[1] > lo - m and v[2] < hi + m
    assert v[-1] == pytest.approx(hi + m, rel=1e-15) and v[0] == pytest.approx(lo - m)
    # g(z) = 1 - 1/(1 + z + z^2 + z^3 + z^4) = z - z^5 + ...: beyond the edge the held value
    # is x - m (z^5 - z^6 + z^10 - z^11 + ...), z = (x - hi) / m: four derivatives continue
    # (1/Q = (1 - z)(1 + z^5 + z^10 + ...); rounding of values ~2 over z^5 m: 1e-8 at z = 0.05)
    z = np.array([0.05, 0.1, 0.2])
    held = _smooth_hold(NUMPY, hi + m * z, lo, hi, "rational")
    np.testing.assert_allclose((hi + m * z - held) / m, z**5 - z**6 + z**10 - z**11, rtol=1e-6)
    assert np.all(np.diff(_smooth_hold(NUMPY, np.linspace(-3, 5, 801), lo, hi, "rational")) > 0)


def test_rational_hold_in_components_and_casadi():
    comp = PolynomialComponent(
        terms=[Monomial(coefficient=1.0, powers={"alpha": 3})],
        saturation={"alpha": [0.0, 1.0]},
        hold="rational",
    )
    ops = CasadiBackend()
    a = ca.SX.sym("a")
    fn = ca.Function("f", [a], [comp.evaluate(ops, {"alpha": a})])
    xs = np.array([-50.0, -0.2, 0.0, 0.3, 1.0, 1.2, 80.0])
    np.testing.assert_allclose(np.asarray(fn(xs.reshape(1, -1))).ravel(),
                               comp.evaluate(NUMPY, {"alpha": xs}), rtol=1e-13)  # fmt: skip
    assert comp.converted({"alpha": 2.0}).hold == "rational"
    ops = [o for o in range(fn.n_instructions()) if fn.instruction_id(o) == ca.OP_EXP]
    assert not ops  # no exp: the point of the rational hold


def test_mof_blended_compact_follows_a_kink_and_round_trips():
    """The stall-like kink of tests/ident/test_blended.py, identified with compact weights."""
    from test_blended import _stall_data

    from upsetlab.ident import mof, mof_blended

    data, y = _stall_data()
    single = mof(data, "CL", ["alpha", "de"], {"alpha": 3, "de": 1})
    blend = mof_blended(data, "CL", ["alpha", "de"], {"alpha": 3, "de": 1},
                        breakpoints=[0.0, 10.0, 20.0, 30.0], blend="compact")  # fmt: skip
    err_single = np.sqrt(np.mean((single.predict(data) - y) ** 2))
    err_blend = np.sqrt(np.mean((blend.predict(data) - y) ** 2))
    assert err_blend < 0.25 * err_single  # as the Gaussian blend there (margin 4)
    comp = blend.to_component("CL")
    assert comp.blend == "compact" and comp.width is None
    assert blend.to_dict()["blend"] == "compact" and "(compact weights)" in blend.summary()
    with pytest.raises(Exception, match="blend: 'box'"):
        mof_blended(data, "CL", ["alpha"], 2, breakpoints=[0.0, 20.0], blend="box")


def test_lookup_columns_follow_a_copy_with_other_pieces():
    """``model_copy`` keeps private attributes: the cached columns must not outlive the
    pieces they were built from."""
    comp = _component(False)
    first = comp.lookup_columns()
    doubled = [[Monomial(coefficient=2 * t.coefficient, powers=dict(t.powers)) for t in p]
               for p in comp.pieces]  # fmt: skip
    other = comp.model_copy(update={"pieces": doubled})
    for (r0, p0, v0), (r1, p1, v1) in zip(first, other.lookup_columns(), strict=True):
        assert (r0, p0) == (r1, p1)
        np.testing.assert_array_equal(v1, 2 * v0)
    assert comp.model_copy().lookup_columns() is first  # same pieces: the same tables
