"""DAVE-ML import (NESC F-16 check data) and export (round trip of the shipped models)."""

from __future__ import annotations

import numpy as np
import pytest

from upsetlab.catalog import load_spec
from upsetlab.errors import ModelDefinitionError, SpecFileError
from upsetlab.exchange.daveml import (
    _input_ranges,
    export_daveml,
    import_aero,
    read_daveml,
    spec_from_daveml,
    validate_structure,
)
from upsetlab.model.backend import NUMPY

F16_DIR = ("nesc", "All_models", "F16_package", "F16_S119_source")


def nesc_file(refdata, name):
    return refdata.joinpath(*F16_DIR, name)


@pytest.mark.parametrize(("name", "cases", "values"), [("F16_aero.dml", 16, 144),
                                                        ("F16_prop.dml", 9, 54)])  # fmt: skip
def test_nesc_f16_check_cases_pass_on_import(refdata, name, cases, values):
    model = read_daveml(nesc_file(refdata, name))
    result = model.check()  # raises on the first value outside its tolerance
    assert (result.cases, result.values) == (cases, values)
    # every value within the file's own tolerance (1e-6 for the aero coefficients)
    assert result.success and result.worst <= 1.0


def test_check_failure_names_the_case_and_variable(refdata, tmp_path):
    text = nesc_file(refdata, "F16_aero.dml").read_text()
    # the nominal case's CX is -0.004: claim -0.005
    bad = text.replace("<signalValue>-0.00400000000000</signalValue>",
                       "<signalValue>-0.00500000000000</signalValue>", 1)  # fmt: skip
    assert bad != text
    p = tmp_path / "bad.dml"
    p.write_text(bad)
    with pytest.raises(ModelDefinitionError, match=r"'Nominal'.*aeroBodyForceCoefficient_X"):
        read_daveml(p).check()


def test_unsupported_mathml_is_refused(tmp_path):
    p = tmp_path / "m.dml"
    p.write_text("""<?xml version="1.0"?>
<DAVEfunc xmlns="http://daveml.org/2010/DAVEML"><fileHeader name="x"/>
<variableDef name="a" varID="a" units="nd"><isInput/></variableDef>
<variableDef name="b" varID="b" units="nd"><calculation>
<math xmlns="http://www.w3.org/1998/Math/MathML"><apply><factorial/><ci>a</ci></apply></math>
</calculation></variableDef></DAVEfunc>""")
    with pytest.raises(SpecFileError, match="factorial"):
        read_daveml(p)


def test_imported_nesc_f16_compiles_and_equals_the_file(refdata):
    """The spec's expression components (CasADi) equal the DAVE-ML graph at random points."""
    from upsetlab.model.compiled import compile_model

    aero = nesc_file(refdata, "F16_aero.dml")
    spec = spec_from_daveml(aero, inertia=nesc_file(refdata, "F16_inertia.dml"))
    assert spec.mass.mass == pytest.approx(637.1595)
    assert spec.mass.cg == [0.0, 0.0, 0.0]  # the cg at the reference 35 % MAC
    assert (spec.geometry.S, spec.geometry.b, spec.geometry.cbar) == (300.0, 30.0, 11.32)
    model = compile_model(spec)
    dave = read_daveml(aero)
    s = model.steady
    rng = np.random.default_rng(5)
    worst = 0.0
    for _ in range(30):
        V = rng.uniform(200.0, 900.0)
        alpha, beta = rng.uniform(-0.15, 0.75), rng.uniform(-0.4, 0.4)
        u, v, w = (
            V * np.cos(alpha) * np.cos(beta),
            V * np.sin(beta),
            V * np.sin(alpha) * np.cos(beta),
        )
        pqr = rng.uniform(-0.5, 0.5, 3)
        x = np.array([0.0, 0.0, 0.0, *pqr, u, v, w])
        cmd = rng.uniform(-0.4, 0.4, s.nu)
        y = s.outputs_of(x, cmd)
        vals = dave.evaluate(NUMPY, {
            "vt": np.float64(V), "alpha": np.float64(np.degrees(alpha)),
            "beta": np.float64(np.degrees(beta)), "p": pqr[0], "q": pqr[1], "r": pqr[2],
            **{k: np.float64(np.degrees(cmd[s.index_u[n]]))
               for k, n in (("el", "elevator"), ("ail", "aileron"), ("rdr", "rudder"))},
        })  # fmt: skip
        for ours, theirs in (("CX", "cx"), ("CY", "cy"), ("CZ", "cz"), ("Cl", "cl"),
                             ("Cm", "cm"), ("Cn", "cn")):  # fmt: skip
            worst = max(worst, abs(y[ours] - float(vals[theirs])))
    # the same graph; only the alpha/beta round trip through atan2 differs (~1e-13 deg)
    assert worst < 1e-10, worst


@pytest.mark.parametrize("name", ["gtm", "f16"])
def test_shipped_models_round_trip_through_daveml(name, tmp_path):
    spec = load_spec(name)
    path = export_daveml(spec, tmp_path / f"{name}.dml")
    # structural check (no DAVE-ML 2.0 DTD/RNG offline; see validate_structure)
    assert validate_structure(path) == []
    dave = read_daveml(path)
    check = dave.check()  # the file's own check data, written by upsetlab
    assert check.cases == 8 and check.success
    part = import_aero(dave, span=spec.geometry.b, chord=spec.geometry.cbar)
    back = spec.aerodynamics.model_validate(part["aerodynamics"])
    names = sorted({n for cs in spec.aerodynamics.coefficients.values() for c in cs
                    for n in c.input_names()})  # fmt: skip
    rng = np.random.default_rng(11)
    ranges = _input_ranges(spec, names)
    env = {n: rng.uniform(*ranges[n], 2000) for n in names}
    for c, comps in spec.aerodynamics.coefficients.items():
        a = sum(comp.evaluate(NUMPY, env) for comp in comps)
        b = sum(comp.evaluate(NUMPY, env) for comp in back.coefficients[c])
        # acceptance 1e-12 relative: the same numbers, summed in another order
        assert np.max(np.abs(a - b) / (1.0 + np.abs(a))) < 1e-12, c


def test_table_model_round_trips(refdata, tmp_path):
    spec = load_spec("f16-tables")
    path = export_daveml(spec, tmp_path / "f16t.dml")
    assert validate_structure(path) == []
    dave = read_daveml(path)
    assert dave.check().success
    assert len(dave.tables) >= 10
    part = import_aero(dave, span=spec.geometry.b, chord=spec.geometry.cbar)
    back = spec.aerodynamics.model_validate(part["aerodynamics"])
    names = sorted({n for cs in spec.aerodynamics.coefficients.values() for c in cs
                    for n in c.input_names()})  # fmt: skip
    rng = np.random.default_rng(2)
    ranges = _input_ranges(spec, names)
    env = {n: rng.uniform(*ranges[n], 2000) for n in names}
    for c, comps in spec.aerodynamics.coefficients.items():
        a = sum(comp.evaluate(NUMPY, env) for comp in comps)
        b = sum(comp.evaluate(NUMPY, env) for comp in back.coefficients[c])
        assert np.max(np.abs(a - b) / (1.0 + np.abs(a))) < 1e-12, c


def test_wind_axes_model_round_trips(refdata, tmp_path):
    """Wind-axis force outputs (aeroWindForceCoefficient_*) export and import as wind axes."""
    from upsetlab.reference import nesc_brick

    spec = nesc_brick(damping=True, drag=True)
    dave = read_daveml(export_daveml(spec, tmp_path / "brick.dml"))
    assert dave.check().success
    part = import_aero(dave, span=spec.geometry.b, chord=spec.geometry.cbar)
    back = spec.aerodynamics.model_validate(part["aerodynamics"])
    assert back.axes == "wind"
    env = {"p_hat": np.linspace(-0.1, 0.1, 7), "q_hat": np.linspace(0.1, -0.1, 7),
           "r_hat": np.linspace(-0.05, 0.2, 7)}  # fmt: skip
    for c, comps in spec.aerodynamics.coefficients.items():
        a = sum(comp.evaluate(NUMPY, env) for comp in comps)
        b = sum(comp.evaluate(NUMPY, env) for comp in back.coefficients[c])
        assert np.max(np.abs(a - b)) < 1e-15, c


def test_compact_blend_and_rational_hold_round_trip(tmp_path):
    """A compact blend (``blend: compact``) with a rational hold, added to the shipped gtm,
    goes through DAVE-ML as its weighted-sum form and comes back equal (the CasADi model
    evaluates the lookup form; tests/ident/test_compact_blend.py checks the two agree)."""
    from upsetlab.model.aero import BlendedPolynomialComponent, Monomial

    spec = load_spec("gtm")
    rng = np.random.default_rng(4)
    centers = [-0.1, 0.2, 0.5, 0.9, 1.4]
    comp = BlendedPolynomialComponent(
        name="CZ_compact", blend_input="alpha", centers=centers, blend="compact",
        centered=True, hold="rational", saturation={"beta": [-0.5, 0.5]},
        pieces=[[Monomial(coefficient=float(rng.normal()), powers=p)
                 for p in ({}, {"alpha": 2}, {"alpha": 1, "beta": 2})] for _ in centers],
    )  # fmt: skip
    coefs = dict(spec.aerodynamics.coefficients)
    coefs["CZ"] = [*coefs["CZ"], comp]
    spec = spec.model_copy(
        update={"aerodynamics": spec.aerodynamics.model_copy(update={"coefficients": coefs})}
    )
    dave = read_daveml(export_daveml(spec, tmp_path / "gtm_compact.dml"))
    assert dave.check().success
    back = spec.aerodynamics.model_validate(
        import_aero(dave, span=spec.geometry.b, chord=spec.geometry.cbar)["aerodynamics"]
    )
    env = {"alpha": rng.uniform(-0.4, 1.7, 3000), "beta": rng.uniform(-0.9, 0.9, 3000)}
    names = sorted({n for c in back.coefficients["CZ"] for n in c.input_names()})
    ranges = _input_ranges(spec, names)
    env.update({n: rng.uniform(*ranges[n], 3000) for n in names if n not in env})
    a = sum(c.evaluate(NUMPY, env) for c in spec.aerodynamics.coefficients["CZ"])
    b = sum(c.evaluate(NUMPY, env) for c in back.coefficients["CZ"])
    assert np.max(np.abs(a - b) / (1.0 + np.abs(a))) < 1e-12  # as the shipped round trip
