"""NESC check cases 11 and 12 (F-16 trim, subsonic and supersonic) from the imported DAVE-ML.

The F-16 is built from the NESC DAVE-ML package (aero with its checkData, inertia at 25 % MAC,
propulsion tabulated exactly) on upsetlab's flat Earth turning with the Earth at the case's
latitude, with constant gravity (the case's local gravity). It is trimmed as the package
README prescribes (wings level, horizontal, unaccelerated; elevator, throttle and pitch
attitude solve the longitudinal equations) and flown 180 s hands-off, as in the cases.

Tolerances. The NESC report compares the participating simulations with each other; the data
here carry no numeric pass/fail bound. We require agreement with sims 04 and 05 (sim 02 is the
known outlier: geocentric-gravity trim) within 3x their mutual spread (with a floor at the
CSVs' print resolution) for altitude, airspeed, roll and heading; heading after removing the
convergence of the meridians (psi turns by d(longitude) sin(latitude) along the track on a
round Earth; the flat Earth keeps a fixed north). Pitch attitude carries the round-Earth lift
relief a flat Earth lacks (centripetal V^2/R plus Eotvos 2 Omega V_east cos(lat), 1.9e-3 of
the lift at case 11, 0.011 deg of trim alpha): within 0.02 deg.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import fsolve

OMEGA_E = 7.292115e-5


def nesc_trim(model, V, h, psi, lat):
    """Wings-level horizontal trim: theta (= alpha), elevator, throttle from u', w', q' = 0."""
    from upsetlab.reference import body_from_ned

    s = model.sim

    def state(z):
        th, de, thr = z
        x = dict.fromkeys(s.states, 0.0)
        w_b = body_from_ned(0.0, th, psi) @ (OMEGA_E * np.array([math.cos(lat), 0, -math.sin(lat)]))
        x.update(
            h=h,
            theta=th,
            psi=psi,
            u=V * math.cos(th),
            w=V * math.sin(th),
            p=w_b[0],
            q=w_b[1],
            r=w_b[2],
        )  # fmt: skip  (no rotation relative to the air)
        u = {"throttle": thr, "elevator": de, "aileron": 0.0, "rudder": 0.0}
        x.update(model.equations.equilibrium_aux(u))
        return s.vector("x", x), s.vector("u", u)

    def residual(z):
        f = s.f(*state(z))
        return [f[s.index_x[k]] for k in ("u", "w", "q")]

    z = fsolve(residual, [0.05, -0.05, 0.14], xtol=1e-12)
    assert np.max(np.abs(residual(z))) < 1e-9
    return z, state(z)


@pytest.fixture(scope="module")
def cases():
    from upsetlab.reference import require_refdata

    require_refdata()
    from upsetlab.exchange.nesc import nesc_f16_spec
    from upsetlab.model.compiled import compile_model
    from upsetlab.reference import nesc_case
    from upsetlab.sim import simulate

    out = {}
    for number in (11, 12):
        refs = {sim: nesc_case(number, sim) for sim in ("04", "05")}
        r0 = refs["05"].iloc[0]
        lat = math.radians(r0["latitude_deg"])
        V = math.hypot(r0["feVelocity_ft_s_X"], r0["feVelocity_ft_s_Y"])
        h, psi = r0["altitudeMsl_ft"], math.radians(r0["eulerAngle_deg_Yaw"])
        model = compile_model(nesc_f16_spec(latitude=lat, gravity=r0["localGravity_ft_s2"]))
        z, (x, u) = nesc_trim(model, V, h, psi, lat)
        res = simulate(model, x, dict(zip(model.sim.controls, u, strict=True)), 180.0, dt=0.02,
                       stop_at_ground=False)  # fmt: skip
        out[number] = (model, z, refs, res, (V, h, psi, lat))
    return out


def test_case11_trim_matches_the_package_readme(cases):
    """README Table 11 (its sim: constant g = 32.174): pitch 2.6538 deg, tail -3.2410 deg,
    throttle 13.9019 %. Tolerances 0.01 deg, 0.01 deg, 0.02 % (round- vs flat-Earth lift)."""
    from upsetlab.exchange.nesc import nesc_f16_spec
    from upsetlab.model.compiled import compile_model

    model, _, _, _, (V, h, psi, lat) = cases[11]
    m32 = compile_model(nesc_f16_spec(latitude=lat, gravity=32.174))
    z, _ = nesc_trim(m32, V, h, psi, lat)
    assert math.degrees(z[0]) == pytest.approx(2.6538, abs=0.01)
    assert math.degrees(z[1]) == pytest.approx(-3.2410, abs=0.01)
    assert 100 * z[2] == pytest.approx(13.9019, abs=0.02)


@pytest.mark.parametrize("number", [11, 12])
def test_trimmed_flight_follows_the_nesc_simulations(cases, number):
    _, z, refs, res, _ = cases[number]
    t = refs["05"]["time"].to_numpy()
    t = t[t <= 180.0 + 1e-9]

    def ref(sim, col):
        d = refs[sim]
        if col == "V":
            v = np.sqrt(sum(d[f"feVelocity_ft_s_{a}"] ** 2 for a in "XYZ"))
        else:
            v = d[col]
        return np.interp(t, d["time"], v)

    def ours(name, k=1.0):
        return np.interp(t, res.time, res.channels[name]) * k

    lon = ref("05", "longitude_deg")
    lat = np.radians(ref("05", "latitude_deg"))
    meridians = (lon - lon[0]) * np.sin(lat)  # heading change of the round Earth's north
    rd = 180.0 / math.pi
    checks = {
        "altitudeMsl_ft": (ours("h"), 0.05),  # ft (print floor)
        "V": (ours("V"), 0.005),  # ft/s
        "eulerAngle_deg_Roll": (ours("phi", rd), 1e-4),  # deg
        "eulerAngle_deg_Yaw": (ours("psi", rd) + meridians, 1e-3),  # deg
    }
    for col, (mine, floor) in checks.items():
        spread = np.max(np.abs(ref("04", col) - ref("05", col)))
        err = max(np.max(np.abs(mine - ref(s, col))) for s in ("04", "05"))
        print(f"case {number} {col}: err {err:.3g} spread {spread:.3g}")
        assert err <= 3.0 * max(spread, floor), (number, col, err, spread)
    err_theta = max(np.max(np.abs(ours("theta", rd) - ref(s, "eulerAngle_deg_Pitch")))
                    for s in ("04", "05"))  # fmt: skip
    print(f"case {number} theta: err {err_theta:.3g}")
    assert err_theta < 0.02, err_theta
    # the run stays in trim: the NESC sims hold altitude to < 0.3 ft; so do we (< 2 ft)
    assert np.ptp(ours("h")) < 2.0


def _crosstrack(model, xv):
    """Distance right of the 45 deg course through the start point, ft (flat Earth)."""
    ix = model.sim.index_x
    chi = math.radians(45.0)
    return -math.sin(chi) * xv[ix["x_N"]] + math.cos(chi) * xv[ix["y_E"]]


#: case -> (duration s, set points(t, x, sp0) -> vector, compared channels)
AUTOPILOT_CASES = {
    # 13.1: altitude command +100 ft at 5 s
    "13p1": (30.0, lambda m, t, x, s: s + (t >= 5.0) * np.array([0, 100.0, 0, 0]), ("h", "V")),
    # 13.2: airspeed command -5 KEAS at 5 s (the NESC data slow down by 9.8 ft/s TAS = 5 KEAS;
    # the package README says 10)
    "13p2": (30.0, lambda m, t, x, s: s + (t >= 5.0) * np.array([-5.0, 0, 0, 0]), ("h", "V")),
    # 13.3: heading command +15 deg at 15 s
    "13p3": (60.0, lambda m, t, x, s: s + (t >= 15.0) * np.array([0, 0, 15.0, 0]),
             ("psi", "phi", "h")),
    # 13.4: course 2000 ft to the right at 20 s: the deviation input is the cross-track
    # distance from the new course (the NESC simulations compute it from position)
    "13p4": (120.0, lambda m, t, x, s: np.array([s[0], s[1], 45.0,
                                                 _crosstrack(m, x) - 2000.0 * (t >= 20.0)]),
             ("psi", "phi", "h")),
}  # fmt: skip


@pytest.mark.parametrize("case", sorted(AUTOPILOT_CASES))
def test_autopilot_cases_with_the_imported_control_law(cases, case):
    """NESC 13.1-13.4 with F16_control.dml closing the loop (autopilot on, its own trim stick
    settings, the NESC simulations' 30 deg bank-command limit). Tolerance: 3x the 04-05
    spread of the NESC sims, floors 0.1 ft, 0.01 ft/s, 0.01 deg; heading after removing the
    meridian convergence, as for case 11. The autopilot has no integrator, so the flat-Earth
    trim difference shows as a steady offset of that order."""
    import pandas as pd

    from upsetlab.exchange.daveml import read_daveml
    from upsetlab.exchange.nesc import F16_DIR, FT_S_TO_KT, RHO0, DaveClosedLoop
    from upsetlab.reference._paths import refdata_file

    duration, setpoints, channels = AUTOPILOT_CASES[case]
    model, _, _, _, (V, h, psi, lat) = cases[11]
    _, (x, u) = nesc_trim(model, V, h, psi, lat)
    loop = DaveClosedLoop(model, read_daveml(refdata_file(*F16_DIR, "F16_control.dml")),
                          limits={"phiCmd": (-30.0, 30.0)})  # fmt: skip
    keas = math.sqrt(2.0 * model.sim.outputs_of(x, u)["qbar"] / RHO0) * FT_S_TO_KT
    sp0 = np.array([keas, h, 45.0, 0.0])
    t, xs = loop.simulate_rk4(x, lambda tk, xk: setpoints(model, tk, xk, sp0), duration, 0.01)
    ix = model.sim.index_x
    folder = next(refdata_file("nesc", "Atmospheric_checkcases").glob(f"Atmos_{case}_*"))
    refs = {s: pd.read_csv(folder / f"Atmos_{case}_sim_{s}.csv") for s in ("04", "05")}
    tq = refs["05"]["time"].to_numpy()
    tq = tq[tq <= duration + 1e-9]
    rd = 180.0 / math.pi
    d5 = refs["05"]
    lon = np.interp(tq, d5["time"], d5["longitude_deg"])
    meridians = (lon - lon[0]) * np.sin(np.radians(np.interp(tq, d5["time"], d5["latitude_deg"])))
    ours = {
        "h": np.interp(tq, t, xs[:, ix["h"]]),
        "V": np.interp(tq, t, np.sqrt(sum(xs[:, ix[k]] ** 2 for k in "uvw"))),
        "psi": np.interp(tq, t, xs[:, ix["psi"]] * rd) + meridians,
        "phi": np.interp(tq, t, xs[:, ix["phi"]] * rd),
    }
    cols = {"h": "altitudeMsl_ft", "psi": "eulerAngle_deg_Yaw", "phi": "eulerAngle_deg_Roll"}
    floors = {"h": 0.1, "V": 0.01, "psi": 0.01, "phi": 0.01}

    def ref(s, k):
        d = refs[s]
        if k == "V":
            return np.interp(tq, d["time"], np.sqrt(sum(d[f"feVelocity_ft_s_{a}"] ** 2
                                                         for a in "XYZ")))  # fmt: skip
        return np.interp(tq, d["time"], d[cols[k]])

    for k in channels:
        spread = np.max(np.abs(ref("04", k) - ref("05", k)))
        err = max(np.max(np.abs(ours[k] - ref(s, k))) for s in ("04", "05"))
        print(f"case {case} {k}: err {err:.3g} spread {spread:.3g}")
        assert err <= 3.0 * max(spread, floors[k]), (case, k, err, spread)
    main = {"13p1": ("h", 90.0), "13p2": ("V", 9.0), "13p3": ("psi", 14.0), "13p4": ("psi", 10.0)}
    k, amount = main[case]
    assert np.ptp(ours[k]) > amount  # the manoeuvre was flown
