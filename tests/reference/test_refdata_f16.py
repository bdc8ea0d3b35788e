"""The Stevens & Lewis F-16 spec reproduces the book's tables and formulas."""

from __future__ import annotations

import numpy as np
import pytest
from refdata_helpers import coefficient, deg

from upsetlab.errors import ReferenceDataError
from upsetlab.model.spec import AircraftSpec, TableThrust
from upsetlab.reference import f16_stevens_lewis, f16_tables


@pytest.fixture(scope="module")
def spec():
    from upsetlab.reference import require_refdata

    require_refdata("f16_stevens_lewis")
    return f16_stevens_lewis()


@pytest.fixture(scope="module")
def tables(spec):
    return f16_tables()


def test_builds_valid_spec(spec):
    assert spec.name == "f16_tables"
    assert [e.name for e in spec.effectors] == ["throttle", "elevator", "aileron", "rudder"]
    assert spec.effector("elevator").max == pytest.approx(deg(25))
    assert spec.effector("aileron").max == pytest.approx(deg(21.5))
    assert spec.effector("rudder").min == pytest.approx(deg(-30))
    assert spec.effector("throttle").unit == "none"
    assert spec.mass.mass == 636.94
    inertia = spec.mass.inertia
    assert (inertia.Ixx, inertia.Iyy, inertia.Izz, inertia.Ixz) == (9496, 55814, 63100, 982)
    assert (spec.geometry.S, spec.geometry.b, spec.geometry.cbar) == (300, 30, 11.32)
    assert spec.gravity.model == "constant" and spec.gravity.g == 32.17
    assert spec.atmosphere.model == "stevens-lewis"
    assert spec.aerodynamics.axes == "body"


def test_cg_and_moment_reference(spec):
    assert spec.xcg_fraction() == pytest.approx(0.35)
    assert spec.geometry.moment_reference == pytest.approx([-0.35 * 11.32, 0, 0])
    moved = spec.with_xcg_fraction(0.30)
    assert moved.mass.cg[0] == pytest.approx(-0.30 * 11.32)
    assert f16_stevens_lewis(xcg=0.38).xcg_fraction() == pytest.approx(0.38)


def test_round_trip(spec, tmp_path):
    path = spec.save(tmp_path / "f16.yaml")
    assert AircraftSpec.load(path) == spec


def test_cx_and_cm_at_every_breakpoint(spec, tables):
    _, el_bp, cx = tables.tables["CX"]
    _, el_bp_m, cm = tables.tables["CM"]
    for i, el in enumerate(el_bp):
        for j, a in enumerate(tables.alpha):
            got = coefficient(spec, "CX", alpha=deg(a), elevator=deg(el))
            assert got == pytest.approx(cx[i, j], abs=1e-12)
            got = coefficient(spec, "Cm", alpha=deg(a), elevator=deg(el_bp_m[i]))
            assert got == pytest.approx(cm[i, j], abs=1e-12)


def test_quoted_values(spec):
    assert coefficient(spec, "CX", alpha=deg(10), elevator=deg(-12)) == pytest.approx(0.016)
    assert coefficient(spec, "Cm", alpha=deg(20), elevator=deg(12)) == pytest.approx(-0.097)


def test_cz_formula(spec, tables):
    for j, a in enumerate(tables.alpha):
        cz = tables.cztab[j]
        assert coefficient(spec, "CZ", alpha=deg(a)) == pytest.approx(cz, abs=1e-12)
        got = coefficient(spec, "CZ", alpha=deg(a), beta=deg(10), elevator=deg(25))
        assert got == pytest.approx(cz * (1 - (10 / 57.3) ** 2) - 0.19, abs=1e-12)


def test_cy_formula(spec):
    assert coefficient(spec, "CY", beta=deg(5)) == pytest.approx(-0.1)
    assert coefficient(spec, "CY", aileron=deg(20)) == pytest.approx(0.021)
    assert coefficient(spec, "CY", rudder=deg(30)) == pytest.approx(0.086)


@pytest.mark.parametrize(("cname", "key"), [("Cl", "CL_roll"), ("Cn", "CN")])
def test_odd_roll_and_yaw_tables(spec, tables, cname, key):
    _, absb, vals = tables.tables[key]
    for i, b in enumerate(absb):
        for j, a in enumerate(tables.alpha):
            plus = coefficient(spec, cname, alpha=deg(a), beta=deg(b))
            minus = coefficient(spec, cname, alpha=deg(a), beta=deg(-b))
            assert plus == pytest.approx(vals[i, j], abs=1e-12)
            assert minus == pytest.approx(-vals[i, j], abs=1e-12)
    # between breakpoints, sign(beta)*CLtab(|beta|) is linear through 0 on [-5, 5]
    a = deg(10)
    assert coefficient(spec, cname, alpha=a, beta=deg(-2.5)) == pytest.approx(
        -0.5 * vals[1, tables.alpha.index(10.0)], abs=1e-12
    )


def test_quoted_cl_at_negative_beta(spec, tables):
    _, absb, vals = tables.tables["CL_roll"]
    a = tables.alpha.index(0.0)
    got = coefficient(spec, "Cl", alpha=0.0, beta=deg(-10))
    assert got == pytest.approx(-vals[absb.index(10.0), a]) == pytest.approx(0.017)


@pytest.mark.parametrize(
    ("cname", "key", "eff", "norm", "base_key"),
    [
        ("Cl", "DLDA", "aileron", 20, "CL_roll"),
        ("Cl", "DLDR", "rudder", 30, "CL_roll"),
        ("Cn", "DNDA", "aileron", 20, "CN"),
        ("Cn", "DNDR", "rudder", 30, "CN"),
    ],
)
def test_control_derivative_tables(spec, tables, cname, key, eff, norm, base_key):
    _, beta_bp, vals = tables.tables[key]
    _, absb, base = tables.tables[base_key]
    for i, b in enumerate(beta_bp):
        for j, a in enumerate(tables.alpha):
            got = coefficient(spec, cname, alpha=deg(a), beta=deg(b), **{eff: deg(norm / 2)})
            want = np.sign(b) * base[absb.index(abs(b)), j] + 0.5 * vals[i, j]
            assert got == pytest.approx(want, abs=1e-12)


@pytest.mark.parametrize(
    ("cname", "deriv", "rate"),
    [
        ("CX", "CXq", "q_hat"),
        ("CY", "CYr", "r_hat"),
        ("CY", "CYp", "p_hat"),
        ("CZ", "CZq", "q_hat"),
        ("Cl", "Clr", "r_hat"),
        ("Cl", "Clp", "p_hat"),
        ("Cm", "Cmq", "q_hat"),
        ("Cn", "Cnr", "r_hat"),
        ("Cn", "Cnp", "p_hat"),
    ],
)
def test_damping_derivatives(spec, tables, cname, deriv, rate):
    for j, a in enumerate(tables.alpha):
        zero = coefficient(spec, cname, alpha=deg(a))
        got = coefficient(spec, cname, alpha=deg(a), **{rate: 0.1}) - zero
        assert got == pytest.approx(0.1 * tables.damp[deriv][j], abs=1e-12)


def test_typos_corrected(spec, tables):
    j45, jm5 = tables.alpha.index(45.0), tables.alpha.index(-5.0)
    assert tables.damp["CYp"][j45] == -0.227
    assert tables.damp["Cmq"][jm5] == -5.40
    cyp = coefficient(spec, "CY", alpha=deg(45), p_hat=1.0) - coefficient(spec, "CY", alpha=deg(45))
    assert cyp == pytest.approx(-0.227)
    cmq = coefficient(spec, "Cm", alpha=deg(-5), q_hat=1.0) - coefficient(spec, "Cm", alpha=deg(-5))
    assert cmq == pytest.approx(-5.40)
    assert "-2.27 -> -0.227" in spec.provenance and "-0.54 -> -5.4" in spec.provenance


def test_engine(spec, tables):
    (eng,) = spec.engines
    th = eng.thrust
    assert isinstance(th, TableThrust)
    assert th.control == "throttle" and th.lag is not None and th.lag.kind == "stevens-lewis"
    assert th.power_map == [[0.0, 0.77, 1.0], [0.0, 50.0, 100.0]]
    assert th.power == [0, 50, 100]
    assert th.altitude == [0, 10000, 20000, 30000, 40000, 50000]
    assert th.mach == pytest.approx([0, 0.2, 0.4, 0.6, 0.8, 1.0])
    thrust = np.asarray(th.thrust)
    assert thrust.shape == (3, 6, 6)
    assert thrust[0, 1, 1] == 425  # IDLE, 10000 ft, M 0.2
    assert thrust[1, 0, 0] == 12680  # MIL, sea level, M 0
    assert thrust[2, 5, 5] == 5057  # MAX, 50000 ft, M 1.0
    assert eng.angular_momentum == 160
    assert eng.position == pytest.approx(spec.geometry.moment_reference)
    assert eng.orientation == [0, 0, 0]
    # the power map reproduces tgear at its breakpoints
    assert 64.94 * 0.77 == pytest.approx(50.0, abs=0.01)
    assert 217.38 * 1.0 - 117.38 == pytest.approx(100.0)


def test_already_corrected_file_and_bad_file(spec, tmp_path):
    from upsetlab.reference import refdata_file

    text = refdata_file("f16_stevens_lewis", "stevens_lewis_f16_tables.txt").read_text()
    fixed = text.replace("-2.270\n", "-0.227\n").replace("-7.210  -0.540", "-7.210  -5.400")
    p = tmp_path / "fixed.txt"
    p.write_text(fixed)
    t = f16_tables(p)
    assert t.corrections == []
    assert t.damp["CYp"][-1] == -0.227
    bad = text.replace("-7.210  -0.540", "-7.210  -9.999")
    p2 = tmp_path / "bad.txt"
    p2.write_text(bad)
    with pytest.raises(ReferenceDataError, match="Cmq"):
        f16_tables(p2)
