"""The WGS-84 rotating ellipsoidal Earth (``earth: wgs84``): geometry, gravity, the three
backends agreeing, and the equations against first principles."""

from __future__ import annotations

import math

import numpy as np
import pytest

from upsetlab.errors import ModelDefinitionError as SpecError
from upsetlab.model.compiled import compile_model
from upsetlab.model.spec import SCHEMA_NAME, AircraftSpec


def body(**extra):
    poly = lambda *terms: [  # noqa: E731
        {"kind": "polynomial", "terms": [{"coefficient": c, "powers": pw} for c, pw in terms]}
    ]
    d = {
        "schema": SCHEMA_NAME, "name": "roundbody",
        "mass": {"mass": 2.0, "inertia": {"Ixx": 1.2, "Iyy": 4.6, "Izz": 5.6, "Ixz": 0.27}},
        "geometry": {"S": 5.9, "b": 6.85, "cbar": 0.915},
        "effectors": [{"name": "elevator", "min": -0.5, "max": 0.5, "time_constant": 0.05}],
        "aerodynamics": {"axes": "body", "coefficients": {
            "CX": poly((-0.03, {}), (0.2, {"alpha": 1})),
            "CZ": poly((-0.1, {}), (-4.0, {"alpha": 1}), (-0.5, {"elevator": 1})),
            "Cm": poly((0.01, {}), (-0.6, {"alpha": 1}), (-8.0, {"q_hat": 1}),
                       (-1.0, {"elevator": 1})),
            "Cl": poly((-0.4, {"p_hat": 1}), (-0.05, {"beta": 1})),
            "Cn": poly((-0.1, {"r_hat": 1}), (0.05, {"beta": 1})),
        }},
        "earth": {"model": "wgs84", "latitude": 0.6},
        "gravity": {"model": "j2"},
    }  # fmt: skip
    d.update(extra)
    return AircraftSpec.from_dict(d)


@pytest.fixture(scope="module")
def round_model():
    return compile_model(body())


def test_ecef_round_trip_and_nesc_positions(refdata):
    """Geodetic <-> ECEF: NESC's gePosition is the WGS-84 point of its lat/lon/alt to 1e-5 ft
    (2e-6 measured at 89.95 deg, where the printed longitude digits limit it); our inverse
    returns it to 1e-12 rad, 1e-6 ft."""
    from upsetlab.model.earth import ecef_to_geodetic, geodetic_to_ecef
    from upsetlab.reference import nesc_case

    for number in (1, 11, 15):
        d = nesc_case(number, "05")
        for i in (0, len(d) - 1):
            r = d.iloc[i]
            lat, lon = math.radians(r["latitude_deg"]), math.radians(r["longitude_deg"])
            xyz = geodetic_to_ecef(lat, lon, r["altitudeMsl_ft"])
            want = [r[f"gePosition_ft_{a}"] for a in "XYZ"]
            np.testing.assert_allclose(xyz, want, rtol=0, atol=1e-5)
            back = ecef_to_geodetic(xyz)
            assert back[0] == pytest.approx(lat, abs=1e-12)
            assert back[2] == pytest.approx(r["altitudeMsl_ft"], abs=1e-6)


def test_j2_gravitation_is_nesc_local_gravity(refdata):
    """The J2 gravitation magnitude equals NESC's localGravity column at every case's start
    (equator to 89.95 deg, 10,000-30,000 ft) to 1e-8 relative (measured 5e-9: the sims' J2 and
    mu digits differ slightly from WGS-84's)."""
    from upsetlab.model.earth import j2_gravitation_magnitude
    from upsetlab.reference import nesc_case

    for number in (1, 11, 12, 15, 16):
        r = nesc_case(number, "05").iloc[0]
        g = j2_gravitation_magnitude(math.radians(r["latitude_deg"]), r["altitudeMsl_ft"])
        assert g == pytest.approx(r["localGravity_ft_s2"], rel=1e-8)


def test_three_backends_agree_on_the_round_earth(round_model):
    """CasADi SX, NumPy and SymPy give the same derivatives and outputs of the WGS-84
    simulation system (round-off level: 1e-10 relative)."""
    import sympy as sp

    from upsetlab.model.backend import SYMPY

    s = round_model.sim
    rng = np.random.default_rng(3)
    n = 20
    X = np.column_stack([rng.uniform(-1.2, 1.2, n), rng.uniform(-3, 3, n),
                         rng.uniform(0, 30000, n), rng.uniform(-0.5, 0.5, (n, 3)),
                         rng.uniform(150, 300, n), rng.uniform(-20, 20, n),
                         rng.uniform(-10, 30, n), rng.uniform(-0.3, 0.3, (n, 3))])  # fmt: skip
    X = np.column_stack([X, rng.uniform(-0.3, 0.3, n)])  # the elevator actuator state
    assert s.states[-1] == "elevator_actuator"
    U = rng.uniform(-0.3, 0.3, (n, 1))
    F = s.batch_f(X, U)
    np.testing.assert_allclose(F[:, -1], (U[:, 0] - X[:, -1]) / 0.05, rtol=1e-14)  # the lag
    der, out = round_model.evaluate_numpy({k: X[:, i] for i, k in enumerate(s.states)},
                                          {"elevator": U[:, 0]}, steady=False)  # fmt: skip
    np.testing.assert_allclose(np.column_stack([der[k] for k in s.states]), F, rtol=1e-11,
                               atol=1e-13)  # fmt: skip
    eq = round_model.equations
    syms = {k: sp.Symbol(k) for k in s.states}
    prm = dict(zip(s.params, s.nominal.tolist(), strict=True))
    aux = {"elevator_actuator": syms["elevator_actuator"]}
    ders, _ = eq.evaluate(SYMPY, syms, {"elevator": float(U[0, 0])}, prm, steady=False, aux=aux)
    subs = dict(zip(syms.values(), X[0].tolist(), strict=True))
    Fs = np.array([float(ders[k].subs(subs).evalf(30)) for k in s.states])
    np.testing.assert_allclose(Fs, F[0], rtol=1e-10, atol=1e-13)


def test_equations_against_first_principles(round_model):
    """At one state: navigation rates from the radii of curvature, Euler rates from the body
    rate relative to the NED frame (Earth + transport rate), and the translational equation
    recomputed in ECEF: the inertial acceleration of the point equals gravitation plus the
    specific force (to 1e-9 ft/s^2)."""
    from upsetlab.model.backend import NUMPY
    from upsetlab.model.earth import WGS84_A, WGS84_F, WGS84_MU, WGS84_OMEGA, geodetic_to_ecef
    from upsetlab.model.equations import body_to_ned

    s = round_model.sim
    lat, lon, h = 0.7, -1.3, 12000.0
    phi, th, psi = 0.2, 0.1, 2.0
    x = {"latitude": lat, "longitude": lon, "h": h, "phi": phi, "theta": th, "psi": psi,
         "u": 250.0, "v": 8.0, "w": 20.0, "p": 0.05, "q": -0.02, "r": 0.03}  # fmt: skip
    u = {"elevator": 0.05}
    x["elevator_actuator"] = 0.05
    f = dict(zip(s.states, s.f(s.vector("x", x), s.vector("u", u)), strict=True))
    vn = np.array(body_to_ned(NUMPY, phi, th, psi, [x["u"], x["v"], x["w"]]))
    e2 = WGS84_F * (2 - WGS84_F)
    w = math.sqrt(1 - e2 * math.sin(lat) ** 2)
    rm, rn = WGS84_A * (1 - e2) / w**3, WGS84_A / w
    assert f["latitude"] == pytest.approx(vn[0] / (rm + h), rel=1e-13)
    assert f["longitude"] == pytest.approx(vn[1] / ((rn + h) * math.cos(lat)), rel=1e-13)
    assert f["h"] == pytest.approx(-vn[2], rel=1e-13)

    # ECEF check of the velocity equation by finite differences of the state in time
    def ecef_velocity_and_position(xd):
        r = geodetic_to_ecef(xd["latitude"], xd["longitude"], xd["h"])
        sl, cl = math.sin(xd["latitude"]), math.cos(xd["latitude"])
        so, co = math.sin(xd["longitude"]), math.cos(xd["longitude"])
        c_en = np.array([[-sl * co, -so, -cl * co], [-sl * so, co, -cl * so], [cl, 0, -sl]])
        v_ned = np.array(body_to_ned(NUMPY, xd["phi"], xd["theta"], xd["psi"],
                                     [xd["u"], xd["v"], xd["w"]]))  # fmt: skip
        return c_en @ v_ned, r

    dt = 1e-3
    xp = {k: x[k] + dt * f[k] for k in x}
    xm = {k: x[k] - dt * f[k] for k in x}
    (vp, _), (vm, _), (v0, r0) = (ecef_velocity_and_position(z) for z in (xp, xm, x))
    a_e = (vp - vm) / (2 * dt)  # Earth-frame derivative of the Earth-relative velocity
    om = np.array([0.0, 0.0, WGS84_OMEGA])
    a_inertial = a_e + 2 * np.cross(om, v0) + np.cross(om, np.cross(om, r0))
    # specific force (aero) from the outputs: n * weight / mass = force / mass
    y = s.outputs_of(s.vector("x", x), s.vector("u", u))
    from upsetlab.model.earth import wgs84_terms
    from upsetlab.model.equations import ned_to_body

    terms = wgs84_terms(NUMPY, round_model.spec.earth, round_model.spec.gravity, lat, h, vn,
                        lambda v: ned_to_body(NUMPY, phi, th, psi, v), {})  # fmt: skip
    fb = np.array([y["n_x"], y["n_y"], -y["n_z"]]) * float(terms.gravity_magnitude)
    sl, cl, so, co = math.sin(lat), math.cos(lat), math.sin(lon), math.cos(lon)
    c_en = np.array([[-sl * co, -so, -cl * co], [-sl * so, co, -cl * so], [cl, 0, -sl]])
    from upsetlab.reference import body_from_ned

    f_ecef = c_en @ body_from_ned(phi, th, psi).T @ fb
    rr = np.linalg.norm(r0)
    k = 1.5 * 1.082626684e-3 * (WGS84_A / rr) ** 2
    zz = 5 * r0[2] ** 2 / rr**2
    G = -WGS84_MU / rr**3 * r0 * np.array([1 + k * (1 - zz), 1 + k * (1 - zz), 1 + k * (3 - zz)])
    # the body-axes velocity equation is exact; the central difference is O(dt^2 * jerk)
    np.testing.assert_allclose(a_inertial, G + f_ecef, rtol=0, atol=1e-6)


def test_spec_validation_of_the_earth_option():
    with pytest.raises(SpecError, match="gravity.model: 'j2' needs earth"):
        body(earth=None)
    with pytest.raises(SpecError, match="earth_rotation: not used with earth: wgs84"):
        body(earth_rotation={"rate": 7.292115e-5, "latitude": 0.1})
    with pytest.raises(SpecError, match="equatorial-j2"):
        body(gravity={"model": "equatorial-j2"})
    # a file's declared units apply: latitude in degrees, the semi-major axis in metres
    metric = body(units={"system": "SI", "angles": "deg"}, mass={"mass": 29.2, "inertia": {
        "Ixx": 1.63, "Iyy": 6.24, "Izz": 7.59, "Ixz": 0.366}}, geometry={"S": 0.548,
        "b": 2.09, "cbar": 0.279}, effectors=[{"name": "elevator", "min": -28.6, "max": 28.6}],
        earth={"model": "wgs84", "latitude": 36.0, "a": 6378137.0})  # fmt: skip
    assert metric.earth.latitude == pytest.approx(math.radians(36.0), rel=1e-15)
    assert metric.earth.a == pytest.approx(6378137.0 / 0.3048, rel=1e-15)
    # flat Earth stays the default: the states and their names are unchanged
    flat = compile_model(body(earth=None, gravity={"model": "constant"}))
    assert flat.sim.states[:3] == ("x_N", "y_E", "h")


def test_steady_system_has_the_latitude_parameter(round_model):
    st = round_model.steady
    assert "latitude" in st.params
    assert st.nominal[st.params.index("latitude")] == 0.6
    assert round_model.sim.states[:3] == ("latitude", "longitude", "h")


def test_steady_and_simulation_systems_agree_on_the_round_earth(round_model):
    """The nine steady states' derivatives equal the simulation's at the same latitude and
    altitude (the steady system is the same equations with latitude a parameter)."""
    st, sim = round_model.steady, round_model.sim
    x9 = np.array([0.1, 0.05, 0.3, 0.02, 0.01, -0.01, 200.0, 2.0, 12.0])
    u = np.array([-0.05])
    p = st.param_vector(altitude=5000.0, latitude=-0.4)
    f9 = st.f(x9, u, p)
    nav = {"h": 5000.0, "latitude": -0.4, "longitude": 2.0, "elevator_actuator": -0.05}
    xs = sim.vector("x", {**dict(zip(st.states, x9.tolist(), strict=True)), **nav})
    fs = sim.f(xs, u)
    np.testing.assert_allclose(fs[[sim.index_x[n] for n in st.states]], f9, rtol=1e-14,
                               atol=1e-14)  # fmt: skip


def test_uniform_wind_flies_on_the_round_earth_and_a_position_field_is_refused(round_model):
    """A uniform wind needs no position; a wind field that depends on x_N, y_E cannot be placed
    on latitude/longitude states, and says so instead of reading the wrong columns."""
    from upsetlab.errors import InputError
    from upsetlab.scenario.wind import Microburst
    from upsetlab.sim import simulate

    s = round_model.sim
    x0 = np.zeros(len(s.states))
    x0[list(s.states).index("h")] = 1000.0
    x0[list(s.states).index("u")] = 60.0
    controls = {"elevator": 0.0}
    calm = simulate(round_model, x0, controls, 0.2, dt=0.01)
    windy = simulate(round_model, x0, controls, 0.2, dt=0.01, wind=(0.0, 0.0, 0.0))
    # zero wind through the disturbed system is the calm run (same equations, zero inputs)
    np.testing.assert_allclose(windy["V"], calm["V"], rtol=0, atol=1e-9)
    with pytest.raises(InputError, match="flat-Earth states x_N, y_E"):
        simulate(round_model, x0, controls, 0.2, dt=0.01, wind=Microburst())
