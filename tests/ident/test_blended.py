"""The blended component and mof_blended."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pydantic
import pytest

from upsetlab.ident import mof, mof_blended
from upsetlab.model.aero import COMPONENT_KINDS, Component
from upsetlab.model.aero.blended import BlendedPolynomialComponent
from upsetlab.model.backend import CASADI, NUMPY, SYMPY


def _component() -> BlendedPolynomialComponent:
    return BlendedPolynomialComponent(
        name="CL",
        blend_input="alpha",
        centers=[0.0, 10.0, 20.0, 30.0],
        width=4.0,
        pieces=[
            [{"coefficient": 0.1, "powers": {"alpha": 1}}, {"coefficient": 0.02, "powers": {}}],
            [
                {"coefficient": 0.09, "powers": {"alpha": 1}},
                {"coefficient": 0.01, "powers": {"de": 1}},
            ],
            [{"coefficient": 2.0, "powers": {}}, {"coefficient": -0.01, "powers": {"alpha": 1}}],
            [{"coefficient": 1.5, "powers": {}}, {"coefficient": 3e-4, "powers": {"alpha": 2}}],
        ],
    )


def _casadi_fn(comp):
    a, d = ca.SX.sym("a"), ca.SX.sym("d")
    f = comp.evaluate(CASADI, {"alpha": a, "de": d})
    return (
        ca.Function("f", [a, d], [f]),
        ca.Function("df", [a, d], [ca.jacobian(f, a)]),
        ca.Function("d2f", [a, d], [ca.hessian(f, a)[0]]),
    )


def test_numpy_equals_casadi():
    comp = _component()
    a = np.linspace(-40.0, 80.0, 601)
    f, _, _ = _casadi_fn(comp)
    for de in (-5.0, 0.0, 7.0):
        got = np.asarray(f(a, de)).ravel()
        # same arithmetic in both backends: equal to a few ulps of O(1) values
        np.testing.assert_allclose(
            got, comp.evaluate(NUMPY, {"alpha": a, "de": de}), rtol=0, atol=1e-13
        )


def test_weights_partition_of_unity_and_far_away():
    comp = _component()
    a = np.array([-1e4, -50.0, 0.0, 5.0, 15.0, 1e4])
    w = np.array(comp.weights(NUMPY, a))
    assert np.all(w >= 0) and np.all(np.isfinite(w))
    np.testing.assert_allclose(w.sum(axis=0), 1.0, rtol=1e-15, atol=1e-15)  # exact up to ulps
    assert w[0, 0] == pytest.approx(1.0) and w[-1, -1] == pytest.approx(1.0)  # far: end pieces
    # midway between 0 and 10 the two share the weight, up to the 20-center's share
    # exp(-(15^2 - 5^2) / (2 * 4^2)) ~ 2e-3 relative to theirs: each is 0.5 within 1e-3
    assert w[0, 3] == pytest.approx(0.5, abs=1e-3) and w[1, 3] == pytest.approx(0.5, abs=1e-3)


def test_smooth_across_breakpoints():
    comp = _component()
    f, df, d2f = _casadi_fn(comp)
    for c in [*comp.centers, 5.0, 15.0, 25.0]:
        for h in (1e-3, 1e-5):
            left, right = float(f(c - h, 1.0)), float(f(c + h, 1.0))
            dl, dr = float(df(c - h, 1.0)), float(df(c + h, 1.0))
            d2 = abs(float(d2f(c, 1.0)))
            # value and slope continuous: jumps shrink like h (bounded by |f'| h, |f''| h)
            assert abs(right - left) <= 2 * h * (abs(float(df(c, 1.0))) + 1e-9) + 1e-12
            assert abs(dr - dl) <= 2 * h * (d2 + 1e-9) + 1e-10
    # the AD derivative agrees with central differences everywhere (a kink would not)
    a = np.linspace(-10, 40, 501)
    h = 1e-5
    fd = (np.asarray(f(a + h, 1.0)) - np.asarray(f(a - h, 1.0))).ravel() / (2 * h)
    # central difference error O(h^2 f''') + rounding O(eps f / h) ~ 1e-10 for these values
    np.testing.assert_allclose(np.asarray(df(a, 1.0)).ravel(), fd, atol=1e-8)


def test_pydantic_round_trip_and_union():
    comp = _component()
    assert BlendedPolynomialComponent.model_validate(comp.model_dump()) == comp
    assert BlendedPolynomialComponent.model_validate_json(comp.model_dump_json()) == comp
    assert COMPONENT_KINDS["blended"] is BlendedPolynomialComponent
    parsed = pydantic.TypeAdapter(Component).validate_python(comp.model_dump())
    assert parsed == comp
    assert comp.input_names() == {"alpha", "de"}
    with pytest.raises(pydantic.ValidationError, match="frozen"):
        comp.width = 2.0


@pytest.mark.parametrize(
    "change, match",
    [
        ({"centers": [0.0, 10.0, 20.0]}, "4 polynomials for 3 x 1 centers"),
        ({"centers": [0.0, 10.0, 10.0, 30.0]}, "not strictly increasing"),
        ({"width": 0.0}, "greater than 0"),
        ({"width": "2"}, "float"),  # strict: no string coercion
        ({"extra": 1}, "Extra inputs"),
        ({"validity": {"alpha": [5.0, 1.0]}}, "is empty"),
    ],
)
def test_validation(change, match):
    raw = _component().model_dump()
    raw.update(change)
    with pytest.raises(pydantic.ValidationError, match=match):
        BlendedPolynomialComponent.model_validate(raw)


def test_converted_units():
    comp = _component()
    k = {"alpha": np.pi / 180.0, "de": np.pi / 180.0}
    conv = comp.converted(k)
    assert conv.width == pytest.approx(4.0 * np.pi / 180.0)
    a = np.linspace(-20, 50, 71)
    # same function of the physical input: f_internal(k x) = f_file(x), rounding only
    np.testing.assert_allclose(
        conv.evaluate(NUMPY, {"alpha": a * k["alpha"], "de": 3.0 * k["de"]}),
        comp.evaluate(NUMPY, {"alpha": a, "de": 3.0}),
        rtol=1e-12,
        atol=1e-14,
    )


def test_sympy_backend():
    import sympy as sp

    expr = _component().evaluate(SYMPY, {"alpha": sp.Symbol("alpha"), "de": sp.Symbol("de")})
    val = float(expr.subs({"alpha": 12.0, "de": 1.0}))
    # SymPy evaluates the unshifted soft-max: same value to double rounding
    assert val == pytest.approx(
        float(_component().evaluate(NUMPY, {"alpha": 12.0, "de": 1.0})), rel=1e-12
    )


def _stall_data(n=6000, seed=1):
    rng = np.random.default_rng(seed)
    a, de = rng.uniform(-5, 35, n), rng.uniform(-20, 20, n)
    y = np.where(a < 15, 0.1 * a, 1.5 - 0.05 * (a - 15) - 0.002 * (a - 15) ** 2)
    y = y + 0.01 * de + 2e-4 * a * de
    return {"alpha": a, "de": de, "CL": y + 0.005 * rng.standard_normal(n)}, y


def test_mof_blended_beats_single_polynomial():
    data, y = _stall_data()
    single = mof(data, "CL", ["alpha", "de"], {"alpha": 3, "de": 1})
    blend = mof_blended(
        data, "CL", ["alpha", "de"], {"alpha": 3, "de": 1}, breakpoints=[0.0, 10.0, 20.0, 30.0]
    )
    err_single = np.sqrt(np.mean((single.predict(data) - y) ** 2))
    err_blend = np.sqrt(np.mean((blend.predict(data) - y) ** 2))
    # a kink at 15 deg: a global cubic misses it (~0.1), the blend follows it (~0.01); ask for
    # a factor 4 to leave margin
    assert err_blend < 0.25 * err_single
    comp = blend.to_component("CL_blend")
    assert isinstance(comp, BlendedPolynomialComponent)
    np.testing.assert_allclose(
        comp.evaluate(NUMPY, {"alpha": data["alpha"], "de": data["de"]}),
        blend.predict(data),
        atol=1e-14,
    )  # the same evaluation path
    import json

    assert json.loads(json.dumps(blend.to_dict()))["centers"] == [0.0, 10.0, 20.0, 30.0]
    assert "piece at alpha = 10" in blend.summary()


def test_mof_blended_errors():
    data, _ = _stall_data(n=500)
    from upsetlab.errors import InputError

    with pytest.raises(InputError, match="not strictly increasing"):
        mof_blended(data, "CL", ["alpha"], 2, breakpoints=[10.0, 0.0])
    with pytest.raises(InputError, match=r"breakpoints\[3\] = 200: only 0 points"):
        mof_blended(data, "CL", ["alpha"], 2, breakpoints=[0.0, 20.0, 100.0, 200.0], overlap=0.0)


def test_in_aircraft_spec_with_degree_units():
    """A spec file in degrees carrying a blended component loads, converted to radians."""
    from upsetlab.model.spec import AircraftSpec

    raw = {
        "schema": "upsetlab.aircraft/1",
        "name": "blendtest",
        "units": {"system": "US", "angles": "deg"},
        "mass": {"mass": 1.8, "inertia": {"Ixx": 1.2, "Iyy": 4.6, "Izz": 5.6}},
        "geometry": {"S": 5.9, "b": 6.8, "cbar": 0.92},
        "aerodynamics": {"coefficients": {"CZ": []}},
    }
    comp = _component().model_copy(update={"pieces": [p[:1] for p in _component().pieces]})
    dumped = comp.model_dump(mode="json", exclude_none=True)
    for piece in dumped["pieces"]:  # only alpha: the other inputs are named per aircraft
        for t in piece:
            t["powers"] = {k: v for k, v in t["powers"].items() if k == "alpha"}
    name = "CZ"
    raw["aerodynamics"]["coefficients"][name] = [dumped]
    spec = AircraftSpec.from_dict(raw)
    loaded = spec.aerodynamics.coefficients[name][-1]
    assert isinstance(loaded, BlendedPolynomialComponent)
    assert loaded.centers[1] == pytest.approx(np.deg2rad(10.0))  # converted to radians
    a = np.deg2rad(np.linspace(-10, 40, 11))
    # the same physical function: internal units (rad) vs file units (deg), rounding only
    np.testing.assert_allclose(
        loaded.evaluate(NUMPY, {"alpha": a}),
        BlendedPolynomialComponent.model_validate(dumped).evaluate(NUMPY, {"alpha": np.rad2deg(a)}),
        rtol=1e-12,
        atol=1e-14,
    )


def _centered(widths=None) -> BlendedPolynomialComponent:
    """Pieces in alpha - c_i, one width per center (dense centers 8, 10, 12: narrow)."""
    centers = [0.0, 8.0, 10.0, 12.0, 30.0]
    pieces = [
        [{"coefficient": 0.1, "powers": {"alpha": 1}}, {"coefficient": 0.3, "powers": {}}],
        [{"coefficient": 1.1, "powers": {}}, {"coefficient": -0.02, "powers": {"alpha": 2}}],
        [{"coefficient": 1.2, "powers": {}}, {"coefficient": 0.01, "powers": {"alpha": 3}}],
        [{"coefficient": 1.0, "powers": {"alpha": 1, "de": 1}},
         {"coefficient": 0.9, "powers": {}}],
        [{"coefficient": 0.7, "powers": {}}, {"coefficient": 1e-4, "powers": {"alpha": 4}}],
    ]  # fmt: skip
    return BlendedPolynomialComponent(
        blend_input="alpha", centers=centers, widths=widths or [4.0, 1.0, 1.0, 1.0, 9.0],
        centered=True, pieces=pieces,
    )  # fmt: skip


def _direct(comp, a, de):
    """The definition, term by term: Gaussian weights normalized, pieces in alpha - c_i."""
    a = np.asarray(a, dtype=float)
    g = np.array([np.exp(-((a - c) ** 2) / (2 * s**2)) for c, s in
                  zip(comp.centers, comp.widths, strict=True)])  # fmt: skip
    w = g / g.sum(axis=0)
    out = 0.0
    for wi, c, piece in zip(w, comp.centers, comp.pieces, strict=True):
        p = sum(m.coefficient * (a - c) ** m.powers.get("alpha", 0) * de ** m.powers.get("de", 0)
                for m in piece)  # fmt: skip
        out = out + wi * p
    return out


def test_centered_and_widths_follow_the_definition():
    comp = _centered()
    a = np.linspace(-10.0, 45.0, 551)  # the direct Gaussians stay representable here
    f = ca.Function("f", *(lambda x, d: ([x, d], [comp.evaluate(CASADI, {"alpha": x, "de": d})]))(
        ca.SX.sym("a"), ca.SX.sym("d")))  # fmt: skip
    for de in (-3.0, 0.0, 2.0):
        want = _direct(comp, a, de)
        # the shifted soft-max vs the direct quotient: rounding of O(1) values only
        got = comp.evaluate(NUMPY, {"alpha": a, "de": de})
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(np.asarray(f(a, de)).ravel(), got, rtol=0, atol=1e-13)
    w = np.array(comp.weights(NUMPY, np.array([-1e5, 10.0, 1e5])))
    assert np.all(np.isfinite(w)) and np.allclose(w.sum(axis=0), 1.0, rtol=0, atol=1e-15)
    # far out the widest Gaussian wins (9 at 30 on both sides), whatever the distance
    assert w[-1, 0] == pytest.approx(1.0) and w[-1, -1] == pytest.approx(1.0)
    # at 10 the narrow neighbours (gap 2, width 1) each weigh exp(-2) of the centre piece
    assert w[2, 1] / w[1, 1] == pytest.approx(np.exp(2.0), rel=1e-12)


def test_centered_equals_its_raw_expansion():
    import sympy as sp

    comp = _centered()
    x, d = sp.Symbol("alpha"), sp.Symbol("de")
    expr = comp.evaluate(SYMPY, {"alpha": x, "de": d})
    # the same component with every piece expanded into raw powers of alpha
    raw = []
    for c, piece in zip(comp.centers, comp.pieces, strict=True):
        p = sum(m.coefficient * (x - c) ** m.powers.get("alpha", 0) * d ** m.powers.get("de", 0)
                for m in piece)  # fmt: skip
        poly = sp.Poly(sp.expand(p), x, d)
        raw.append([{"coefficient": float(v), "powers": {"alpha": i, "de": j}}
                    for (i, j), v in poly.terms()])  # fmt: skip
    expanded = BlendedPolynomialComponent.model_validate(
        {**comp.model_dump(), "centered": False, "pieces": raw}
    )
    for a in (-4.0, 9.0, 10.5, 25.0):
        want = float(expanded.evaluate(NUMPY, {"alpha": a, "de": 1.5}))
        # rounding: the raw coefficients carry c^k magnitudes (30^4 ~ 1e6 times 1e-4)
        assert float(comp.evaluate(NUMPY, {"alpha": a, "de": 1.5})) == pytest.approx(
            want, rel=1e-11, abs=1e-11
        )
        assert float(expr.subs({x: a, d: 1.5})) == pytest.approx(want, rel=1e-11, abs=1e-11)


def test_centered_converted_units():
    comp = _centered()
    k = {"alpha": np.pi / 180.0, "de": np.pi / 180.0}
    conv = comp.converted(k)
    assert conv.centered and conv.widths == pytest.approx([s * k["alpha"] for s in comp.widths])
    a = np.linspace(-8.0, 40.0, 97)
    np.testing.assert_allclose(
        conv.evaluate(NUMPY, {"alpha": a * k["alpha"], "de": 2.0 * k["de"]}),
        comp.evaluate(NUMPY, {"alpha": a, "de": 2.0}),
        rtol=1e-12, atol=1e-13,
    )  # fmt: skip


@pytest.mark.parametrize(
    "change, match",
    [
        ({"width": 2.0}, "give exactly one"),
        ({"widths": None}, "give exactly one"),
        ({"widths": [1.0, 2.0]}, "2 widths for 5 centers"),
        ({"widths": [1.0, 2.0, 0.0, 1.0, 1.0]}, "greater than 0"),
    ],
)
def test_widths_validation(change, match):
    raw = _centered().model_dump()
    raw.update(change)
    with pytest.raises(pydantic.ValidationError, match=match):
        BlendedPolynomialComponent.model_validate(raw)
