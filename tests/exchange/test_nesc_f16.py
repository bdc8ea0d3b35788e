"""NESC check cases 11, 12 (F-16 trim, subsonic and supersonic) and 13.1-13.4 (autopilot) from
the imported DAVE-ML, on the WGS-84 rotating ellipsoid with J2 gravitation.

The F-16 is built from the NESC DAVE-ML package (aero with its checkData, inertia at 25 % MAC,
propulsion tabulated exactly) on ``earth: wgs84`` with ``gravity: j2`` - the Earth of the check
cases: the CSVs' ``localGravity`` is the J2 gravitation magnitude to 1e-9 and their ECEF
positions are the WGS-84 ellipsoid's to 1e-8 ft (tests/test_earth.py). The state starts from
the first row of sim 05 (geodetic position, Euler angles, Earth-relative velocity, inertial body
rates); the trim solves u', w', q' = 0 in elevator, throttle and pitch with the body turning
with the local NED frame (Earth plus transport rate), wings level and horizontal as the package
README prescribes. No correction is applied to the comparison: heading and pitch are the
model's.

Tolerances. The NESC report's tolerances are not available here; the data carry no numeric
pass/fail bound. Two criteria:

1. the project's: the largest difference to sims 04 and 05 within 3x their mutual spread
   (floors at the level where the CSVs' spread is zero: 0.05 ft, 0.005 ft/s, 1e-4 deg);
2. closeness to sim 05 (every column present; 04 differs from 05 in its own modelling): within
   0.1x the 04-05 spread for the trim cases, i.e. our simulation is an order of magnitude
   closer to 05 than the two NESC simulations are to each other (measured: < 0.05x on every
   channel of cases 11 and 12; what is left is RK4 at 50 Hz and the trim). For the autopilot
   cases 0.5x: their steps are discontinuous commands that saturate the surfaces, and how a
   simulation samples the step moves the first 0.1-0.5 s of the response (at 5.1 s of 13.1
   sim 04's pitch is 3.495 deg, sim 05's 3.570, ours 3.494; measured 0.15-0.44x); after the
   transients the runs agree with 05 to 0.003 ft/s, 0.001 ft and 4e-4 deg (checked
   separately). Roll in 13.3/13.4 has criterion 1 only: the roll into the 30 deg bank reaches
   150 deg/s, so 5 ms of difference in when or how the step acts is 0.75 deg. Ours is
   converged in the step (0.753 deg from 05 at dt 0.01, 0.005 and 0.0025 s; 0.37-0.42 from
   04) and lies between the two sims, which differ by 0.81 deg there.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import fsolve

RD = 180.0 / math.pi


def wgs84_level_trim(model, x0):
    """Wings-level horizontal trim at the state ``x0`` (WGS-84 states): theta (= alpha),
    elevator, throttle from u', w', q' = 0, the body rates those of the local NED frame."""
    from upsetlab.model.backend import NUMPY
    from upsetlab.model.earth import wgs84_terms
    from upsetlab.model.equations import body_to_ned, ned_to_body

    s = model.sim
    V = math.sqrt(x0["u"] ** 2 + x0["v"] ** 2 + x0["w"] ** 2)

    def state(z):
        th, de, thr = z
        x = dict.fromkeys(s.states, 0.0)
        x.update(latitude=x0["latitude"], longitude=x0["longitude"], h=x0["h"], theta=th,
                 psi=x0["psi"], u=V * math.cos(th), w=V * math.sin(th))  # fmt: skip
        vn = body_to_ned(NUMPY, 0.0, th, x["psi"], [x["u"], 0.0, x["w"]])
        terms = wgs84_terms(NUMPY, model.spec.earth, model.spec.gravity, x["latitude"], x["h"],
                            vn, lambda v: ned_to_body(NUMPY, 0.0, th, x["psi"], v),
                            {"g": getattr(model.spec.gravity, "g", None)})  # fmt: skip
        x.update(zip("pqr", (float(c) for c in terms.omega_in_b), strict=True))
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
    from upsetlab.exchange.nesc import nesc_f16_spec, nesc_wgs84_state
    from upsetlab.model.compiled import compile_model
    from upsetlab.reference import nesc_case
    from upsetlab.sim import simulate

    model = compile_model(nesc_f16_spec())
    out = {}
    for number in (11, 12):
        refs = {sim: nesc_case(number, sim) for sim in ("04", "05")}
        x0 = nesc_wgs84_state(refs["05"].iloc[0])
        z, (x, u) = wgs84_level_trim(model, x0)
        res = simulate(model, x, dict(zip(model.sim.controls, u, strict=True)), 180.0, dt=0.02,
                       stop_at_ground=False)  # fmt: skip
        out[number] = (z, refs, res, x0, (x, u))
    return model, out


def test_case11_trim_matches_the_nesc_data_and_the_package_readme(cases):
    """The trim pitch equals NESC sim 05's initial pitch (2.638926 deg; J2 gravity) to 1e-4 deg
    (fsolve to 1e-12 and the sims' own trim tolerance); with the README's constant 32.174 ft/s^2
    along the local down (its own simulation) Table 11: pitch 2.6538 deg, tail -3.2410 deg,
    throttle 13.9019 %, within 0.01 deg, 0.01 deg, 0.02 %: measured 2.6464, -3.2367, 13.887;
    the README does not say how its simulation trims (e.g. with or without the Earth's and
    the transport rate in the body rates), which moves the trim by this order."""
    from upsetlab.exchange.nesc import nesc_f16_spec
    from upsetlab.model.compiled import compile_model

    model, out = cases
    z, refs, _, x0, _ = out[11]
    assert math.degrees(z[0]) == pytest.approx(refs["05"]["eulerAngle_deg_Pitch"].iloc[0], abs=1e-4)
    m32 = compile_model(nesc_f16_spec(gravity=32.174))
    z32, _ = wgs84_level_trim(m32, x0)
    print("README trim:", math.degrees(z32[0]), math.degrees(z32[1]), 100 * z32[2])
    assert math.degrees(z32[0]) == pytest.approx(2.6538, abs=0.01)
    assert math.degrees(z32[1]) == pytest.approx(-3.2410, abs=0.01)
    assert 100 * z32[2] == pytest.approx(13.9019, abs=0.02)


def _wrap(d):
    return (d + 180.0) % 360.0 - 180.0


def _compare(t, ours, refs, col_of, floors, *, tag, factor=None, angles=()):
    """Assert both criteria of the module docstring for each channel; return the errors.

    Criterion 1 and the spread use the time span both sims cover; criterion 2 all of ``t``.
    Differences of the channels in ``angles`` (deg) are wrapped to +-180."""
    errs = {}

    def ref(sim, k):
        d = refs[sim]
        if k == "V":
            v = np.sqrt(sum(d[f"feVelocity_ft_s_{a}"] ** 2 for a in "XYZ"))
        else:
            v = d[col_of[k]]
        return np.interp(t, d["time"], v)

    common = t <= refs["04"]["time"].iloc[-1] + 1e-9  # sim 04 ends earlier in cases 13.x
    for k, mine in ours.items():
        w = _wrap if k in angles else (lambda d: d)
        spread = float(np.max(np.abs(w(ref("04", k) - ref("05", k)))[common]))
        err = max(float(np.max(np.abs(w(mine - ref(s, k)))[common])) for s in ("04", "05"))
        err05 = float(np.max(np.abs(w(mine - ref("05", k)))))
        print(f"{tag} {k}: vs 04/05 {err:.3g}, vs 05 {err05:.3g}, spread {spread:.3g}")
        assert err <= 3.0 * max(spread, floors[k]), (tag, k, err, spread)
        if factor is not None and k in factor:
            assert err05 <= factor[k] * max(spread, floors[k]), (tag, k, err05, spread)
        errs[k] = (err, err05, spread)
    return errs


COLS = {"h": "altitudeMsl_ft", "phi": "eulerAngle_deg_Roll", "theta": "eulerAngle_deg_Pitch",
        "psi": "eulerAngle_deg_Yaw", "latitude": "latitude_deg",
        "longitude": "longitude_deg"}  # fmt: skip
FLOORS = {"h": 0.05, "V": 0.005, "phi": 1e-4, "theta": 1e-4, "psi": 1e-4, "latitude": 1e-8,
          "longitude": 1e-8}  # fmt: skip


@pytest.mark.parametrize("number", [11, 12])
def test_trimmed_flight_follows_the_nesc_simulations(cases, number):
    _, out = cases
    _, refs, res, _, _ = out[number]
    t = refs["05"]["time"].to_numpy()
    t = t[t <= 180.0 + 1e-9]

    def ours(name, k=1.0):
        return np.interp(t, res.time, res.channels[name]) * k

    mine = {"h": ours("h"), "V": ours("V"), "phi": ours("phi", RD), "theta": ours("theta", RD),
            "psi": ours("psi", RD), "latitude": ours("latitude", RD),
            "longitude": ours("longitude", RD)}  # fmt: skip
    _compare(t, mine, refs, COLS, FLOORS, tag=f"case {number}", factor=dict.fromkeys(mine, 0.1))
    assert np.ptp(ours("longitude", RD)) > 0.1  # the aircraft flew (~17 nm)


def _crosstrack(model, x0, course_deg):
    """Cross-track distance (ft, right positive) from the line of constant true course
    (rhumb line) through the start point: north and east distances along the meridian and the
    parallel, ``dlat (R_M + h)`` and ``dlon (R_N + h) cos lat0`` (a straight line in the
    tangent plane would turn by the convergence of the meridians, 0.1 deg over 13.4's
    13 nm, which the NESC sims' final heading does not show)."""
    from upsetlab.model.backend import NUMPY
    from upsetlab.model.earth import WGS84_A, WGS84_F, radii

    ix = model.sim.index_x
    lat0, lon0, h0 = x0["latitude"], x0["longitude"], x0["h"]
    rm, rn = radii(NUMPY, lat0, WGS84_A, WGS84_F * (2.0 - WGS84_F))
    chi = math.radians(course_deg)

    def f(xv):
        north = (xv[ix["latitude"]] - lat0) * (rm + h0)
        east = (xv[ix["longitude"]] - lon0) * (rn + h0) * math.cos(lat0)
        return float(-math.sin(chi) * north + math.cos(chi) * east)

    return f


#: case -> (duration s, set points(t, x, sp0, crosstrack) -> vector, compared channels)
AUTOPILOT_CASES = {
    # 13.1: altitude command +100 ft at 5 s
    "13p1": (30.0, lambda t, x, s, ct: s + (t >= 5.0) * np.array([0, 100.0, 0, 0]), ("h", "V")),
    # 13.2: airspeed command -5 KEAS at 5 s. NOT in the case definitions available here: the
    # package README says a 10 KEAS reduction; the NESC sims 04 and 05 slow down by 5 KEAS
    # (9.8 ft/s TAS) and PROVENANCE.md calls sim 02's step "wrong". Read off the data.
    "13p2": (30.0, lambda t, x, s, ct: s + (t >= 5.0) * np.array([-5.0, 0, 0, 0]), ("h", "V")),
    # 13.3: heading command +15 deg at 15 s
    "13p3": (60.0, lambda t, x, s, ct: s + (t >= 15.0) * np.array([0, 0, 15.0, 0]),
             ("psi", "phi", "h")),
    # 13.4: course 2000 ft to the right at 20 s: the deviation input is the cross-track
    # distance from the new course (the NESC simulations compute it from position)
    "13p4": (120.0, lambda t, x, s, ct: np.array([s[0], s[1], 45.0,
                                                  ct(x) - 2000.0 * (t >= 20.0)]),
             ("psi", "phi", "h")),
}  # fmt: skip
AP_FLOORS = {"h": 0.1, "V": 0.01, "psi": 0.01, "phi": 0.01}


@pytest.mark.parametrize("case", sorted(AUTOPILOT_CASES))
def test_autopilot_cases_with_the_imported_control_law(cases, case):
    """NESC 13.1-13.4 with F16_control.dml closing the loop (trimmed with SAS and autopilot
    off as the package README prescribes, then autopilot on; the file's own minValue/maxValue
    limits: bank command +-30 deg). Criteria as in the module docstring, floors 0.1 ft,
    0.01 ft/s, 0.01 deg."""
    import pandas as pd

    from upsetlab.exchange.daveml import read_daveml
    from upsetlab.exchange.nesc import F16_DIR, FT_S_TO_KT, RHO0, DaveClosedLoop, autopilot_trims
    from upsetlab.reference._paths import refdata_file

    duration, setpoints, channels = AUTOPILOT_CASES[case]
    model, out = cases
    _, _, _, x0, (x, u) = out[11]
    law = read_daveml(refdata_file(*F16_DIR, "F16_control.dml"))
    keas = math.sqrt(2.0 * model.sim.outputs_of(x, u)["qbar"] / RHO0) * FT_S_TO_KT
    sp0 = np.array([keas, x0["h"], 45.0, 0.0])
    # trimmed pilot controls that hold the trim with the autopilot engaged (sim 05 has no
    # transient before the step); the README's SAS-off trim passes criterion 1 only
    trims = autopilot_trims(model, law, x, u, sp0, engaged=True)
    loop = DaveClosedLoop(model, law, fixed=trims)
    lon = [model.sim.controls.index(c) for c in ("elevator", "throttle")]
    cmd = np.asarray(loop.command_fn(x, sp0)).ravel()
    # longitudinal commands hold the trim; the lateral SAS answers the Earth rate in p, r
    # (the body rates fed back are inertial; sim 05 rolls the same -0.032 deg in 1 s)
    np.testing.assert_allclose(cmd[lon], u[lon], rtol=0, atol=1e-12)
    ct = _crosstrack(model, x0, 45.0)
    t, xs = loop.simulate_rk4(x, lambda tk, xk: setpoints(tk, xk, sp0, ct), duration, 0.01)
    ix = model.sim.index_x
    folder = next(refdata_file("nesc", "Atmospheric_checkcases").glob(f"Atmos_{case}_*"))
    refs = {s: pd.read_csv(folder / f"Atmos_{case}_sim_{s}.csv") for s in ("04", "05")}
    tq = refs["05"]["time"].to_numpy()
    tq = tq[tq <= duration + 1e-9]
    allv = {
        "h": np.interp(tq, t, xs[:, ix["h"]]),
        "V": np.interp(tq, t, np.sqrt(sum(xs[:, ix[k]] ** 2 for k in "uvw"))),
        "psi": np.interp(tq, t, xs[:, ix["psi"]] * RD),
        "phi": np.interp(tq, t, xs[:, ix["phi"]] * RD),
    }
    ours = {k: allv[k] for k in channels}
    _compare(tq, ours, refs, COLS, AP_FLOORS, tag=f"case {case}",
             factor={"h": 0.5, "V": 0.5, "psi": 0.5})  # fmt: skip
    # after the transients (last 5 s) the closed loop settles where sim 05 does: the type-0
    # autopilot's steady offsets depend on the trim and the Earth model, so this checks both
    # (the flat Earth left 0.1-0.7 ft and 0.1 deg here); bounds: 5x the measured 0.002 ft,
    # 1e-3 ft/s, 4e-4 deg
    last = tq >= duration - 5.0
    d5 = refs["05"]
    final = {"h": 0.01, "V": 0.005, "psi": 0.002, "phi": 0.002}
    if case == "13p4":  # how the NESC sims measure the lateral deviation is not defined in
        final.update(psi=0.05, phi=0.02)  # the data here; rhumb line: 0.043 and 0.0075 deg
    for k in channels:
        col = np.sqrt(sum(d5[f"feVelocity_ft_s_{a}"] ** 2 for a in "XYZ")) if k == "V" else \
            d5[COLS[k]]  # fmt: skip
        e = float(np.max(np.abs(ours[k] - np.interp(tq, d5["time"], col))[last]))
        print(f"case {case} {k}: last 5 s vs 05 {e:.3g}")
        assert e < final[k], (case, k, e)
    main = {"13p1": ("h", 90.0), "13p2": ("V", 9.0), "13p3": ("psi", 14.0), "13p4": ("psi", 10.0)}
    k, amount = main[case]
    assert np.ptp(allv[k]) > amount  # the manoeuvre was flown


@pytest.mark.parametrize(("number", "pole"), [(15, 1.0), (16, 0.0)])
def test_gnc_circles_the_north_pole_and_the_equator_date_line(cases, number, pole):
    """NESC 15 and 16: F16_gnc.dml (its navigation feedback: geodetic latitude and longitude)
    flies a 3 nm circle around the North Pole / the equator-date line crossing for 180 s -
    longitude sweeps 360 deg, the date line is crossed. Trim at each case's start as above,
    autopilot engaged at equilibrium (``circlePoleSW`` selects the circle). Criterion 1 on
    every channel; criterion 2 at 0.5x the spread (as for 13.x) on latitude, longitude,
    heading and roll (measured 0.02-0.23x); altitude criterion 1 only (measured 1.4x the
    04-05 spread against 05 at the pole: the bank-and-climb transients of the intercept)."""
    from upsetlab.exchange.daveml import read_daveml
    from upsetlab.exchange.nesc import (
        F16_DIR,
        FT_S_TO_KT,
        RHO0,
        DaveClosedLoop,
        autopilot_trims,  # fmt: skip
        nesc_wgs84_state,
    )
    from upsetlab.reference import nesc_case
    from upsetlab.reference._paths import refdata_file

    model, _ = cases
    law = read_daveml(refdata_file(*F16_DIR, "F16_gnc.dml"))
    refs = {s: nesc_case(number, s) for s in ("04", "05")}
    x0 = nesc_wgs84_state(refs["05"].iloc[0])
    z, (x, u) = wgs84_level_trim(model, x0)
    assert math.degrees(z[0]) == pytest.approx(refs["05"]["eulerAngle_deg_Pitch"].iloc[0],
                                               abs=1e-4)  # fmt: skip
    names = ("keasCmd", "altCmd")
    keas = math.sqrt(2.0 * model.sim.outputs_of(x, u)["qbar"] / RHO0) * FT_S_TO_KT
    sp = np.array([keas, x0["h"]])
    fixed = {"circlePoleSW": pole}
    trims = autopilot_trims(model, law, x, u, sp, names=names, fixed=fixed)
    loop = DaveClosedLoop(model, law, fixed={**fixed, **trims}, setpoints=names)
    t, xs = loop.simulate_rk4(x, lambda tk, xk: sp, 180.0, 0.01)
    ix = model.sim.index_x
    tq = refs["05"]["time"].to_numpy()
    tq = tq[tq <= 180.0 + 1e-9]
    mine = {k: np.interp(tq, t, xs[:, ix[k]] * (1.0 if k == "h" else RD))
            for k in ("latitude", "longitude", "h", "psi", "phi")}  # fmt: skip
    floors = {"latitude": 1e-7, "longitude": 1e-6, "h": 0.1, "psi": 0.01, "phi": 0.01}
    _compare(tq, mine, refs, COLS, floors, tag=f"case {number}",
             factor=dict.fromkeys(("latitude", "longitude", "psi", "phi"), 0.5),
             angles=("longitude", "psi"))  # fmt: skip
    if number == 15:  # around the pole: longitude sweeps a full turn
        assert np.ptp(mine["longitude"]) > 300.0
    else:  # around the equator-date line crossing: heading turns a full turn, the date line
        assert np.ptp(mine["psi"]) > 300.0  # is crossed (our longitude is not wrapped)
        assert mine["longitude"].min() < -180.0 < mine["longitude"][0]
