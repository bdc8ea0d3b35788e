"""Rigid-body invariants, exact Jacobians, backends agreeing, atmosphere."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from upsetlab.model.compiled import compile_model
from upsetlab.model.spec import SCHEMA_NAME, AircraftSpec
from upsetlab.sim import simulate


def bare_body(Ixx, Iyy, Izz, Ixz, h_rotor=0.0):
    """A body with no aerodynamics; one engine whose thrust command stays 0 (rotor only)."""
    return AircraftSpec.from_dict(
        {
            "schema": SCHEMA_NAME,
            "name": "bare",
            "mass": {"mass": 10.0, "inertia": {"Ixx": Ixx, "Iyy": Iyy, "Izz": Izz, "Ixz": Ixz}},
            "geometry": {"S": 1.0, "b": 1.0, "cbar": 1.0},
            "effectors": [{"name": "thrust", "unit": "force", "min": 0.0, "max": 1.0}],
            "engines": [
                {
                    "name": "e1",
                    "thrust": {"kind": "direct", "control": "thrust"},
                    "orientation": [0.0, 0.1, 0.2],
                    "angular_momentum": h_rotor,
                }
            ],
        }  # fmt: skip
    )


def smooth_aircraft():
    """A small smooth (polynomial) aircraft: every derivative exists everywhere."""
    poly = lambda *terms: [  # noqa: E731
        {"kind": "polynomial", "terms": [{"coefficient": c, "powers": pw} for c, pw in terms]}
    ]
    return AircraftSpec.from_dict(
        {
            "schema": SCHEMA_NAME,
            "name": "smooth",
            "mass": {
                "mass": 1.8,
                "inertia": {"Ixx": 1.2, "Iyy": 4.6, "Izz": 5.6, "Ixz": 0.27, "Ixy": 0.006},
                "cg": [-4.75, -0.01, -0.98],
            },
            "geometry": {
                "S": 5.9,
                "b": 6.85,
                "cbar": 0.915,
                "moment_reference": [-4.77, 0.0, -0.94],
            },
            "effectors": [
                {"name": "elevator", "min": -0.5, "max": 0.35},
                {"name": "aileron", "min": -0.35, "max": 0.35},
                {"name": "rudder", "min": -0.5, "max": 0.5},
                {"name": "thrust", "unit": "force", "min": 0.0, "max": 30.0},
            ],
            "engines": [
                {
                    "name": "l",
                    "position": [-4.3, -1.2, -0.6],
                    "orientation": [0, 0.035, 0.039],
                    "thrust": {"kind": "direct", "control": "thrust", "fraction": 0.5},
                    "angular_momentum": 0.05,
                },
                {
                    "name": "r",
                    "position": [-4.3, 1.2, -0.6],
                    "orientation": [0, 0.034, -0.02],
                    "thrust": {"kind": "direct", "control": "thrust", "fraction": 0.5},
                    "angular_momentum": 0.05,
                },
            ],
            "aerodynamics": {
                "coefficients": {
                    "CX": poly(
                        (-0.03, {}),
                        (0.2, {"alpha": 1}),
                        (1.5, {"alpha": 2}),
                        (-0.1, {"elevator": 2}),
                        (0.3, {"q_hat": 1}),
                    ),
                    "CY": poly((-0.8, {"beta": 1}), (0.15, {"rudder": 1}), (0.2, {"r_hat": 1})),
                    "CZ": poly(
                        (-0.1, {}),
                        (-5.0, {"alpha": 1}),
                        (3.0, {"alpha": 3}),
                        (-0.4, {"elevator": 1}),
                        (-8.0, {"q_hat": 1}),
                        (0.5, {"beta": 2}),
                    ),
                    "Cl": poly(
                        (-0.1, {"beta": 1}),
                        (-0.08, {"aileron": 1}),
                        (-0.4, {"p_hat": 1}),
                        (0.1, {"r_hat": 1}),
                        (0.2, {"alpha": 1, "beta": 1}),
                    ),
                    "Cm": poly(
                        (0.02, {}),
                        (-1.0, {"alpha": 1}),
                        (0.8, {"alpha": 2}),
                        (-1.5, {"elevator": 1}),
                        (-20.0, {"q_hat": 1}),
                        (0.3, {"alpha": 1, "elevator": 1}),
                    ),
                    "Cn": poly(
                        (0.1, {"beta": 1}),
                        (-0.07, {"rudder": 1}),
                        (-0.15, {"r_hat": 1}),
                        (-0.02, {"p_hat": 1}),
                        (0.01, {"aileron": 1, "alpha": 1}),
                    ),
                }
            },
        }  # fmt: skip
    )


@pytest.fixture(scope="module")
def smooth():
    return compile_model(smooth_aircraft())


def invariants(model, x, p):
    """Rotational kinetic energy, |I w + h| and inertial angular momentum vector."""
    from upsetlab.model.backend import NUMPY
    from upsetlab.model.equations import body_to_ned

    sysm = model.sim
    i = sysm.index_x
    omega = np.array([x[i["p"]], x[i["q"]], x[i["r"]]])
    inertia = model.spec.mass.inertia.tensor()
    eng = model.spec.engines[0]
    _, pitch, yaw = eng.orientation
    d = np.array([np.cos(pitch) * np.cos(yaw), np.cos(pitch) * np.sin(yaw), -np.sin(pitch)])
    hb = inertia @ omega + eng.angular_momentum * d
    energy = 0.5 * omega @ inertia @ omega
    hn = np.array(body_to_ned(NUMPY, x[i["phi"]], x[i["theta"]], x[i["psi"]], list(hb)))
    return energy, np.linalg.norm(hb), hn


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    principal=st.tuples(st.floats(1.0, 100.0), st.floats(1.0, 100.0), st.floats(1.0, 100.0)).filter(
        lambda m: max(m) < sum(m) - max(m) - 1e-3
    ),
    ixz_frac=st.floats(-0.3, 0.3),
    rates=st.tuples(st.floats(-1.0, 1.0), st.floats(-1.0, 1.0), st.floats(-1.0, 1.0)),
    h_rotor=st.floats(0.0, 5.0),
)
def test_bare_rigid_body_conserves_energy_and_momentum(principal, ixz_frac, rates, h_rotor):
    ixx, iyy, izz = principal
    ixz = ixz_frac * min(ixx, izz)
    try:
        spec = bare_body(ixx, iyy, izz, ixz, h_rotor)
    except Exception:  # a non-physical tensor drawn by hypothesis (spec refuses it)
        return
    model = compile_model(spec)
    x0 = {"h": 1000.0, "p": rates[0], "q": rates[1], "r": rates[2], "u": 0.0}
    res = simulate(model, x0, {"thrust": 0.0}, 10.0, dt=1e-3, params={"g": 0.0},
                   stop_at_ground=False)  # fmt: skip
    X = np.stack([res.channels[n] for n in model.sim.states], axis=1)
    e0, h0, _ = invariants(model, X[0], None)
    e1, h1, _ = invariants(model, X[-1], None)
    # RK4 at dt=1e-3 with |w| <~ 1.7 rad/s: local error ~ (w dt)^5, global ~1e-12 relative;
    # the energy is exactly conserved by the continuous equations (gyroscopic terms do no work
    # only for the rigid part: with a rotor the conserved energy is still 1/2 w.I.w since the
    # rotor spin is constant), so 1e-9 relative is a real check.
    assert abs(e1 - e0) <= 1e-9 * max(e0, 1e-12) + 1e-14
    assert abs(h1 - h0) <= 1e-9 * max(h0, 1e-12) + 1e-14


def test_inertial_angular_momentum_vector_conserved():
    # spin mostly about z keeps theta far from the Euler singularity, so the attitude is exact
    model = compile_model(bare_body(20.0, 30.0, 40.0, 3.0, h_rotor=2.0))
    res = simulate(model, {"h": 100.0, "p": 0.05, "q": -0.08, "r": 1.5}, {"thrust": 0.0}, 10.0,
                   dt=1e-3, params={"g": 0.0}, stop_at_ground=False)  # fmt: skip
    X = np.stack([res.channels[n] for n in model.sim.states], axis=1)
    _, _, hn0 = invariants(model, X[0], None)
    _, _, hn1 = invariants(model, X[-1], None)
    assert np.max(np.abs(res.channels["theta"])) < 0.5
    np.testing.assert_allclose(hn1, hn0, rtol=0, atol=1e-9 * np.linalg.norm(hn0))


STATE_POINTS = st.tuples(
    st.floats(-0.6, 0.6),
    st.floats(-0.4, 0.4),
    st.floats(-3.0, 3.0),  # phi, theta, psi
    st.floats(-0.5, 0.5),
    st.floats(-0.3, 0.3),
    st.floats(-0.3, 0.3),  # p, q, r
    st.floats(60.0, 150.0),
    st.floats(-15.0, 15.0),
    st.floats(-10.0, 25.0),  # u, v, w
)


@settings(max_examples=25, deadline=None)
@given(x=STATE_POINTS, ctrl=st.tuples(st.floats(-0.4, 0.3), st.floats(-0.3, 0.3),
                                      st.floats(-0.4, 0.4), st.floats(0.0, 30.0)))  # fmt: skip
def test_jacobians_match_central_differences(smooth, x, ctrl):
    sysm = smooth.steady
    x, u, p = np.array(x), np.array(ctrl), sysm.nominal.copy()
    p[sysm.index_p["altitude"]] = 1000.0
    _, A, B = sysm.jacobians(x, u, p)
    P = sysm.dfdp(x, u, p)
    for M, base, which in ((A, x, 0), (B, u, 1), (P, p, 2)):
        fd = np.zeros_like(M)
        for j in range(base.size):
            h = 1e-6 * max(1.0, abs(base[j]))
            args_p = [x.copy(), u.copy(), p.copy()]
            args_m = [x.copy(), u.copy(), p.copy()]
            args_p[which][j] += h
            args_m[which][j] -= h
            fd[:, j] = (sysm.f(*args_p) - sysm.f(*args_m)) / (2 * h)
        # central differences: truncation O(h^2 f''') ~ 1e-12 relative, rounding ~ eps/h ~ 1e-10
        scale = np.maximum(np.abs(M), 1.0)
        assert np.all(np.abs(fd - M) <= 2e-6 * scale), (which, np.max(np.abs(fd - M) / scale))
    # output Jacobians too
    _, C, D = sysm.output_jacobians(x, u, p)
    for M, base, which in ((C, x, 0), (D, u, 1)):
        for j in range(base.size):
            h = 1e-6 * max(1.0, abs(base[j]))
            a, b = [x.copy(), u.copy()], [x.copy(), u.copy()]
            a[which][j] += h
            b[which][j] -= h
            col = (sysm.output_vector(*a, p) - sysm.output_vector(*b, p)) / (2 * h)
            assert np.all(np.abs(col - M[:, j]) <= 2e-6 * np.maximum(np.abs(M[:, j]), 1.0))


def test_directional_derivatives_are_exact(smooth):
    sysm = smooth.steady
    x = np.array([0.1, 0.05, 0.0, 0.02, 0.01, -0.01, 100.0, 2.0, 12.0])
    u = np.array([-0.05, 0.01, 0.02, 6.0])
    rng = np.random.default_rng(0)
    dx, du = rng.normal(size=9) * np.r_[[0.01] * 6, [1.0] * 3], rng.normal(size=4) * 0.01
    _, A, B = sysm.jacobians(x, u)
    np.testing.assert_allclose(sysm.directional(x, u, None, dx, du, order=1), A @ dx + B @ du,
                               rtol=1e-12, atol=1e-12)  # fmt: skip
    # second and third derivatives against differences of lower ones along the line
    h = 1e-4
    d1p = sysm.directional(x + h * dx, u + h * du, None, dx, du, order=1)
    d1m = sysm.directional(x - h * dx, u - h * du, None, dx, du, order=1)
    d2 = sysm.directional(x, u, None, dx, du, order=2)
    np.testing.assert_allclose(d2, (d1p - d1m) / (2 * h), rtol=1e-6, atol=1e-8)
    d2p = sysm.directional(x + h * dx, u + h * du, None, dx, du, order=2)
    d2m = sysm.directional(x - h * dx, u - h * du, None, dx, du, order=2)
    d3 = sysm.directional(x, u, None, dx, du, order=3)
    np.testing.assert_allclose(d3, (d2p - d2m) / (2 * h), rtol=1e-6, atol=1e-8)


def test_numpy_and_sympy_backends_agree_with_casadi(smooth):
    import sympy as sp

    from upsetlab.model.backend import SYMPY

    sysm = smooth.steady
    rng = np.random.default_rng(1)
    n = 50
    X = np.column_stack([rng.uniform(-0.5, 0.5, (n, 6)), rng.uniform(60, 120, n),
                         rng.uniform(-10, 10, n), rng.uniform(-5, 20, n)])  # fmt: skip
    U = np.column_stack([rng.uniform(-0.3, 0.3, (n, 3)), rng.uniform(0, 30, n)])
    F = sysm.batch_f(X, U)
    der, out = smooth.evaluate_numpy(
        {k: X[:, i] for i, k in enumerate(sysm.states)},
        {k: U[:, i] for i, k in enumerate(sysm.controls)},
    )
    Fn = np.column_stack([der[k] for k in sysm.states])
    np.testing.assert_allclose(Fn, F, rtol=1e-11, atol=1e-11)
    Y = sysm.batch_outputs(X, U)
    np.testing.assert_allclose(np.column_stack([out[k] for k in sysm.outputs]), Y,
                               rtol=1e-11, atol=1e-11)  # fmt: skip
    # SymPy: substitute one point into the symbolic equations
    eq = smooth.equations
    syms = {k: sp.Symbol(k) for k in sysm.states}
    prm = dict(zip(sysm.params, sysm.nominal.tolist(), strict=True))
    ud = dict(zip(sysm.controls, U[0].tolist(), strict=True))
    ders, _ = eq.evaluate(SYMPY, syms, ud, prm, steady=True)
    subs = dict(zip(syms.values(), X[0].tolist(), strict=True))
    Fs = np.array([float(ders[k].subs(subs).evalf()) for k in sysm.states])
    np.testing.assert_allclose(Fs, F[0], rtol=1e-10, atol=1e-10)


def test_equations_latex(smooth):
    tex = smooth.equations_latex()
    assert tex.startswith("\\begin{aligned}") and "\\dot{\\theta}" in tex
    assert "q \\cos{\\left(\\phi \\right)} - r \\sin{\\left(\\phi \\right)}" in tex


def test_steady_and_simulation_systems_agree(smooth):
    x9 = np.array([0.1, 0.05, 0.3, 0.02, 0.01, -0.01, 100.0, 2.0, 12.0])
    u = np.array([-0.05, 0.01, 0.02, 6.0])
    s = smooth.steady
    p = s.param_vector(altitude=500.0)
    f9 = s.f(x9, u, p)
    sim = smooth.sim
    xs = sim.vector("x", {**dict(zip(s.states, x9.tolist(), strict=True)), "h": 500.0})
    fs = sim.f(xs, u)
    np.testing.assert_allclose(fs[[sim.index_x[n] for n in s.states]], f9, rtol=1e-14, atol=1e-14)


# US Standard Atmosphere 1976 table values (NOAA-S/T 76-1562), geometric altitude:
# z [m], T [K], p [Pa], rho [kg/m^3], a [m/s]
US76 = [
    (0.0, 288.150, 101325.0, 1.22500, 340.294),
    (1000.0, 281.651, 89876.0, 1.11164, 336.435),
    (5000.0, 255.676, 54048.0, 0.73643, 320.545),
    (11000.0, 216.774, 22700.0, 0.36480, 295.154),
    (15000.0, 216.650, 12111.0, 0.19476, 295.069),
    (20000.0, 216.650, 5529.3, 0.088910, 295.069),
    (25000.0, 221.552, 2549.2, 0.040084, 298.389),
    (30000.0, 226.509, 1197.0, 0.018410, 301.709),
]


@pytest.mark.parametrize(("z", "T", "p", "rho", "a"), US76)
def test_us1976_atmosphere_matches_the_standard(z, T, p, rho, a):
    from upsetlab.model.atmosphere import us1976
    from upsetlab.model.backend import NUMPY

    air = us1976(NUMPY, np.array(z / 0.3048))
    # table values are printed to 5-6 significant digits: 1e-4 relative covers their rounding
    assert float(air.temperature) / 1.8 == pytest.approx(T, rel=1e-4)
    assert float(air.pressure) / (0.3048**2 / 4.4482216152605) == pytest.approx(p, rel=1e-4)
    assert float(air.density) / (0.3048**3 / 14.59390293720636) == pytest.approx(rho, rel=2e-4)
    assert float(air.speed_of_sound) * 0.3048 == pytest.approx(a, rel=1e-4)


def test_gravity_model_equatorial_j2():
    from upsetlab.model.spec import EquatorialGravity

    spec = bare_body(1.0, 1.0, 1.0, 0.0).model_copy(update={"gravity": EquatorialGravity()})
    model = compile_model(spec)
    # NESC case 2 at 30,000 ft: J2 gravity 32.1065359519 ft/s^2 (localGravity column) less
    # omega^2 r; the NESC Earth-relative vertical acceleration at t=0 is 31.995 ft/s^2
    from upsetlab.model.backend import NUMPY

    g = model.equations.gravity(NUMPY, 30000.0, {})
    r = 6378137.0 / 0.3048 + 30000.0
    # WGS-84 mu, a, J2: NESC's value agrees to 5e-9 (its J2/mu digits differ slightly)
    assert g + 7.292115e-5**2 * r == pytest.approx(32.1065359519, rel=1e-8)
    assert math.isfinite(g)


def test_backends_agree_on_the_disturbed_system(smooth):
    """Wind and gusts: CasADi SX, NumPy and SymPy give the same f and outputs (1e-11), and zero
    disturbances give the undisturbed system's f exactly (the same expressions plus zeros)."""
    import sympy as sp

    from upsetlab.model.backend import SYMPY
    from upsetlab.model.equations import DISTURBANCES

    sd, sim = smooth.sim_disturbed, smooth.sim
    rng = np.random.default_rng(2)
    n = 40
    X = np.zeros((n, sim.nx))
    ix = sim.index_x
    X[:, [ix[k] for k in ("phi", "theta", "psi", "p", "q", "r")]] = rng.uniform(-0.5, 0.5, (n, 6))
    X[:, ix["u"]], X[:, ix["v"]] = rng.uniform(60, 120, n), rng.uniform(-10, 10, n)
    X[:, ix["w"]], X[:, ix["h"]] = rng.uniform(-5, 20, n), rng.uniform(0, 5000, n)
    U = np.column_stack([rng.uniform(-0.3, 0.3, (n, 3)), rng.uniform(0, 30, n)])
    D = np.column_stack([rng.uniform(-20, 20, (n, 6)), rng.uniform(-0.3, 0.3, (n, 3))])
    UD = np.hstack([U, D])
    F = np.array([sd.f(X[i], UD[i]) for i in range(n)])
    Y = np.array([sd.output_vector(X[i], UD[i]) for i in range(n)])
    Fn, Yn = sd.batch(X, UD)  # the NumPy backend
    np.testing.assert_allclose(Fn, F, rtol=1e-11, atol=1e-11)
    np.testing.assert_allclose(Yn, Y, rtol=1e-11, atol=1e-11)
    # the disturbances matter (the test could fail): air data differ from the calm ones
    Y0 = np.array([sim.output_vector(X[i], U[i]) for i in range(n)])
    assert np.max(np.abs(Y[:, sd.index_y["alpha"]] - Y0[:, sim.index_y["alpha"]])) > 0.05
    F0 = np.array([sim.f(X[i], U[i]) for i in range(n)])
    Fz = np.array([sd.f(X[i], np.r_[U[i], np.zeros(9)]) for i in range(n)])
    np.testing.assert_array_equal(Fz, F0)
    # SymPy: the symbolic disturbed equations at one point
    eq = smooth.equations
    syms = {k: sp.Symbol(k) for k in sim.states}
    dsyms = {k: sp.Symbol(k) for k in DISTURBANCES}
    prm = dict(zip(sim.params, sim.nominal.tolist(), strict=True))
    ud = dict(zip(sim.controls, U[0].tolist(), strict=True))
    aux = {k: syms[k] for k in eq.aux_states}
    ders, outs = eq.evaluate(SYMPY, syms, ud, prm, steady=False, aux=aux, dist=dsyms)
    subs = {**dict(zip(syms.values(), X[0].tolist(), strict=True)),
            **dict(zip(dsyms.values(), D[0].tolist(), strict=True))}  # fmt: skip
    Fs = np.array([float(sp.sympify(ders[k]).subs(subs).evalf()) for k in sim.states])
    np.testing.assert_allclose(Fs, F[0], rtol=1e-10, atol=1e-10)
    for k in ("V", "alpha", "beta", "u_air"):
        val = float(sp.sympify(outs[k]).subs(subs).evalf())
        assert abs(val - Y[0, sd.index_y[k]]) < 1e-10 * max(1.0, abs(val)), k
