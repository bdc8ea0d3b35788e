"""The GTM T2 spec reproduces GTM_DesignSim's aero database (base + increments)."""

from __future__ import annotations

import numpy as np
import pytest
from refdata_helpers import coefficient, deg

from upsetlab.model.spec import AircraftSpec, DirectThrust
from upsetlab.reference import gtm_designsim, gtm_parameters, gtm_raw, gtm_tables

SIX = ("CX", "CY", "CZ", "Cl", "Cm", "Cn")
LAT = {"CY", "Cl", "Cn"}


@pytest.fixture(scope="module")
def spec():
    from upsetlab.reference import require_refdata

    require_refdata("gtm_t2")
    return gtm_designsim()


@pytest.fixture(scope="module")
def raw(spec):
    return gtm_raw()


def _i(axis, value) -> int:
    (idx,) = np.flatnonzero(np.isclose(np.asarray(axis, dtype=float), value))
    return int(idx)


def expected(raw, c, alpha, beta, elevator=0.0, aileron=0.0, rudder=0.0, p=0.0, q=0.0, r=0.0):
    """Total coefficient from the MAT file directly (angles deg), at table breakpoints."""
    k = SIX.index(c)
    s = -1.0 if c in LAT else 1.0
    bas = raw["C6_bas"]
    ia, ib, ibm = _i(bas.alpha, alpha), _i(bas.beta, beta), _i(bas.beta, -beta)
    total = bas.data[ia, ib, k]
    if c in ("CX", "CZ", "Cm"):
        e = raw["dC3_ele"]
        kk = ("CX", "CZ", "Cm").index(c)
        total += e.data[ia, ib, _i(e.stab, 0), _i(e.elev, elevator), kk]
        qq = raw["dC3_q"]
        iq = _i(qq.alpha, alpha)
        total += qq.data[iq, _i(qq.qhat, q), kk] - qq.data[iq, _i(qq.qhat, 0), kk]
    a = raw["dC6_ail"]
    total += a.data[ia, ib, _i(a.ail, aileron), k]  # right aileron at +aileron
    # left aileron at -aileron = mirror of the right one at (alpha, -beta, -aileron)
    total += s * a.data[ia, ibm, _i(a.ail, -aileron), k]
    rd = raw["dC6_rud"]
    if rudder <= 0:
        total += rd.data[ia, ib, _i(rd.rud, rudder), k]
    else:
        total += s * rd.data[ia, ibm, _i(rd.rud, -rudder), k]
    if c in LAT:
        kk = ("CY", "Cl", "Cn").index(c)
        for name, ax, val in (("dC3_p", "phat", p), ("dC3_r", "rhat", r)):
            t = raw[name]
            it = _i(t.alpha, alpha)
            axis = getattr(t, ax)
            total += t.data[it, _i(axis, val), kk] - t.data[it, _i(axis, 0), kk]
    return float(total)


def test_builds_valid_spec(spec):
    assert spec.name == "gtm_tables"
    assert spec.aerodynamics.axes == "body"
    assert [e.name for e in spec.effectors] == ["thrust", "elevator", "aileron", "rudder"]
    assert spec.effector("elevator").min == pytest.approx(deg(-30))
    assert spec.effector("elevator").max == pytest.approx(deg(20))
    assert spec.effector("aileron").max == pytest.approx(deg(20))
    assert spec.effector("rudder").max == pytest.approx(deg(30))
    assert spec.effector("thrust").unit == "force"
    assert spec.effector("thrust").max == pytest.approx(2 * 15.3152)
    assert spec.mass.mass == pytest.approx(57.75 / 32.174)
    i = spec.mass.inertia
    assert (i.Ixx, i.Iyy, i.Izz, i.Ixz, i.Ixy, i.Iyz) == (1.221, 4.655, 5.587, 0.274, 0.006, 0.0)
    assert spec.gravity.g == 32.174 and spec.atmosphere.model == "us1976"
    assert (spec.geometry.S, spec.geometry.b, spec.geometry.cbar) == (5.9018, 6.8488, 0.9153)


def test_thrust_limit_matches_engine_polynomial(spec):
    handle = [3.3035538475e-5, -8.354385314499e-3, 1.191126728328792, 31.518959847101669]
    pct = np.polyval(handle, 100)
    per_engine = np.polyval([1.4847593013e-5, 0, 0, 0.412662356277121], pct)
    assert spec.effector("thrust").max == pytest.approx(2 * per_engine, rel=1e-4)


def test_positions(spec):
    assert spec.xcg_fraction() == pytest.approx(0.2199, abs=1e-5)
    le, cbar = spec.geometry.mac_leading_edge_x, spec.geometry.cbar
    assert (le - spec.geometry.moment_reference[0]) / cbar == pytest.approx(0.25, abs=1e-5)
    assert spec.mass.cg == pytest.approx([-4.74748, -0.0118, -0.9761])
    assert spec.geometry.moment_reference == pytest.approx([-4.77503, 0, -0.9401])
    left, right = spec.engines
    assert left.position == pytest.approx([-51.903 / 12, -14.20 / 12, -7.71 / 12])
    assert right.position == pytest.approx([-51.903 / 12, 14.20 / 12, -7.71 / 12])
    assert left.orientation == pytest.approx([0, deg(1.98), deg(2.22)])
    assert right.orientation == pytest.approx([0, deg(1.95), deg(-1.18)])
    for e in (left, right):
        assert isinstance(e.thrust, DirectThrust)
        assert e.thrust.control == "thrust" and e.thrust.fraction == 0.5
    moved = spec.with_xcg_fraction(0.30)
    assert moved.mass.cg[0] == pytest.approx(-(4.5462 + 0.9153 * 0.30))


def test_round_trip(spec, tmp_path):
    # the full spec (six damage cases: ~3x the tables) through JSON; YAML without the damage
    # cases (the same writer and reader, a third of the time)
    path = spec.save(tmp_path / "gtm.json")
    assert AircraftSpec.load(path) == spec
    intact = gtm_designsim(damage=False)
    assert not intact.damage
    path = intact.save(tmp_path / "gtm.yaml")
    assert AircraftSpec.load(path) == intact


def test_base_table_at_every_breakpoint(spec, raw):
    bas = raw["C6_bas"]
    for ia in range(0, len(bas.alpha), 3):
        for ib in range(0, len(bas.beta), 2):
            a, b = float(bas.alpha[ia]), float(bas.beta[ib])
            for k, c in enumerate(SIX):
                got = coefficient(spec, c, alpha=deg(a), beta=deg(b))
                assert got == pytest.approx(bas.data[ia, ib, k], abs=1e-12), (c, a, b)


@pytest.mark.parametrize(
    "point",
    [
        dict(alpha=10, beta=4, elevator=-10, aileron=10, rudder=-30, p=0.019, q=0.0025, r=-0.028),
        dict(alpha=4, beta=-12, elevator=20, aileron=-20, rudder=10, p=-0.107, q=-0.0075, r=0.112),
        dict(alpha=30, beta=20, elevator=-30, aileron=20, rudder=30, p=0.056, q=0.005, r=0.009),
        dict(alpha=-5, beta=0, elevator=0, aileron=0, rudder=0, p=0.0, q=0.0, r=0.0),
        dict(alpha=45, beta=-45, elevator=10, aileron=-10, rudder=-10, p=-0.009, q=0.0, r=0.056),
    ],
)
def test_total_at_breakpoints(spec, raw, point):
    inputs = dict(
        alpha=deg(point["alpha"]),
        beta=deg(point["beta"]),
        elevator=deg(point["elevator"]),
        aileron=deg(point["aileron"]),
        rudder=deg(point["rudder"]),
        p_hat=point["p"],
        q_hat=point["q"],
        r_hat=point["r"],
    )
    for c in SIX:
        want = expected(raw, c, **point)
        assert coefficient(spec, c, **inputs) == pytest.approx(want, abs=1e-12), c


def test_increments_zero_at_zero(raw):
    assert np.abs(raw["dC6_ail"].data[:, :, 3, :]).max() == 0.0
    assert np.abs(raw["dC6_rud"].data[:, :, -1, :]).max() == 0.0
    e = raw["dC3_ele"]
    assert np.abs(e.data[:, :, _i(e.stab, 0), _i(e.elev, 0), :]).max() == 0.0
    # the rate tables are not zero at zero rate (up to 0.05 at high |alpha|): subtracted
    assert np.abs(raw["dC3_q"].data[:, 7, :]).max() > 0.04
    t = gtm_tables()
    for _, _, v in t.rates.values():
        assert np.abs(v[:, 7, :]).max() == 0.0


def test_dc3_sym_is_all_zero_and_base_antisymmetric(raw):
    assert raw["dC3_sym"].data.dtype == np.uint8
    assert np.count_nonzero(raw["dC3_sym"].data) == 0
    base = raw["C6_bas"].data
    for k in (1, 3, 5):  # CY Cl Cn: odd in beta already
        assert np.array_equal(base[:, :, k], -base[:, ::-1, k])


def test_mirror_symmetry_of_combined_tables(spec):
    t = gtm_tables()
    sign = np.array([1, -1, 1, -1, 1, -1.0])
    # T(alpha, -beta, -d) = M T(alpha, beta, d) for the aileron and rudder tables
    assert np.allclose(t.aileron[:, ::-1, ::-1, :], sign * t.aileron, atol=1e-15)
    assert np.allclose(t.rudder[:, ::-1, ::-1, :], sign * t.rudder, atol=1e-15)
    assert t.rud == [-45, -30, -10, 0, 10, 30, 45]
    # through the spec, between breakpoints too
    for a, b, d in ((7.0, 5.0, 13.0), (17.0, -3.0, -7.5), (2.0, 0.0, 25.0)):
        for c, s in zip(SIX, sign, strict=True):
            for eff in ("aileron", "rudder"):
                plus = coefficient(spec, c, alpha=deg(a), beta=deg(b), **{eff: deg(d)})
                minus = coefficient(spec, c, alpha=deg(a), beta=deg(-b), **{eff: deg(-d)})
                base_p = coefficient(spec, c, alpha=deg(a), beta=deg(b))
                base_m = coefficient(spec, c, alpha=deg(a), beta=deg(-b))
                assert minus - base_m == pytest.approx(s * (plus - base_p), abs=1e-12)
    # at beta = 0 the lateral aileron increment is twice the right aileron's (mirror adds)
    raw_right = gtm_raw()["dC6_ail"].data
    ib0 = 13
    mirrored = raw_right[:, ib0, :, 3] - raw_right[:, ib0, ::-1, 3]
    assert np.allclose(t.aileron[:, ib0, :, 3], mirrored)


def test_control_signs(spec):
    # positive aileron (right TE down, left TE up): negative rolling moment
    for a in (0.0, 4.0, 10.0):
        dcl = coefficient(spec, "Cl", alpha=deg(a), aileron=deg(10)) - coefficient(
            spec, "Cl", alpha=deg(a)
        )
        assert dcl < -0.005
        # positive rudder (TE left): nose-left yaw and positive side force
        dcn = coefficient(spec, "Cn", alpha=deg(a), rudder=deg(10)) - coefficient(
            spec, "Cn", alpha=deg(a)
        )
        assert dcn < 0
        # positive elevator (TE down): nose-down pitching moment
        dcm = coefficient(spec, "Cm", alpha=deg(a), elevator=deg(10)) - coefficient(
            spec, "Cm", alpha=deg(a)
        )
        assert dcm < 0


def test_parameters_file_parsing(spec):
    prm = gtm_parameters()
    assert prm.actuator("elevator (4 segs)") == (5, 300, 20, -30)
    assert prm.actuator("ailerons L/R") == (5, 300, 20, -20)
    assert prm.actuator("rudder (2 segs)") == (5, 300, 30, -30)
