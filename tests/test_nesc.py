"""NESC 6-DOF check cases 1-3 (NASA/TM-2015-218675) on the flat-Earth model and on WGS-84.

The NESC cases run on a rotating, oblate Earth. The flat-Earth model follows them when
(1) gravity is the effective local gravity at the equator (J2 gravity less the centrifugal
term; spec ``gravity: equatorial-j2``) and (2) the NED frame turns with the Earth (spec
``earth_rotation``): body rates stay inertial (NESC ``bodyAngularRateWrtEi``), while Euler
angles and aerodynamic damping are relative to the rotating air mass. Without (2) the Euler
angles drift from NESC's by the turn of the local frame, omega_E t = 0.125 deg over 30 s, and
the damped brick settles to zero inertial rate instead of the Earth's rate; the last test
shows that drift and the exact compensation of it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from upsetlab.model.compiled import compile_model
from upsetlab.sim import simulate

OMEGA_E = 7.292115e-5  # rad/s, WGS-84


def dcm_from_euler(phi, theta, psi):
    """Body-from-NED direction cosine matrix, Euler 3-2-1."""
    cf, sf = np.cos(phi), np.sin(phi)
    ct, st = np.cos(theta), np.sin(theta)
    cp, sp = np.cos(psi), np.sin(psi)
    return np.array(
        [
            [ct * cp, ct * sp, -st],
            [sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct],
            [cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct],
        ]
    )


def euler_from_dcm(c):
    return (
        math.atan2(c[1, 2], c[2, 2]),
        -math.asin(max(-1.0, min(1.0, c[0, 2]))),
        math.atan2(c[0, 1], c[0, 0]),
    )


def rotated_frame_euler(phi, theta, psi, t):
    """Euler angles of an inertial-frame attitude seen from the NED frame of latitude 0 at t.

    That frame turns at omega_E about its north axis: C_b<-ned(t) = C_b<-i R_x(omega_E t).
    """
    a = OMEGA_E * t
    rx = np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])
    return euler_from_dcm(dcm_from_euler(phi, theta, psi) @ rx)


def wrap_deg(d):
    return (d + 180.0) % 360.0 - 180.0


def euler_errors(res, ref, transform=None):
    """Largest |our Euler angle - NESC's| (deg) over the run, skipping near gimbal lock."""
    t = ref["time"].to_numpy()
    phi, th, psi = (sample(res, ref, n) for n in ("phi", "theta", "psi"))
    worst = 0.0
    for k in range(t.size):
        if abs(math.degrees(th[k])) > 85.0:  # Euler angles ill-conditioned near gimbal lock
            continue
        e = (phi[k], th[k], psi[k]) if transform is None else transform(phi[k], th[k], psi[k], t[k])
        refe = [ref[f"eulerAngle_deg_{c}"].iloc[k] for c in ("Roll", "Pitch", "Yaw")]
        worst = max(
            worst, *(abs(wrap_deg(math.degrees(a) - b)) for a, b in zip(e, refe, strict=True))
        )
    return worst


def run_case(number, spec, sim="05"):
    from upsetlab.reference import nesc_case, nesc_initial_state

    ref = nesc_case(number, sim)
    ref = ref[ref["time"] <= 30.0 + 1e-9]
    model = compile_model(spec)
    x0 = nesc_initial_state(number, sim)
    res = simulate(model, x0, {}, 30.0, dt=0.01, stop_at_ground=False)
    return model, ref, res


def sample(res, ref, name):
    return np.interp(ref["time"].to_numpy(), res.time, res.channels[name])


@pytest.mark.parametrize(("number", "damping"), [(2, False), (3, True)])
def test_tumbling_brick_rates_and_attitude(refdata, number, damping):
    from upsetlab.reference import nesc_brick

    model, ref, res = run_case(number, nesc_brick(damping=damping))
    for ours, col in (("p", "Roll"), ("q", "Pitch"), ("r", "Yaw")):
        err = np.abs(np.degrees(sample(res, ref, ours)) - ref[f"bodyAngularRateWrtEi_deg_s_{col}"])
        # acceptance: 0.01 deg/s over 30 s; RK4 at 100 Hz leaves ~1e-4 deg/s
        assert err.max() < 0.01, (ours, err.max())
    # Euler angles relative to the rotating NED frame compare directly; the NESC CSV prints
    # them to ~1e-4 deg and RK4's phase error after 30 s of tumbling is of that order
    assert euler_errors(res, ref) < 2e-3


def test_inertial_ned_frame_drifts_by_the_earth_rate(refdata):
    """Without Earth rotation the Euler angles drift by omega_E t; composing exactly removes it."""
    from upsetlab.reference import nesc_brick

    spec = nesc_brick(damping=False).model_copy(update={"earth_rotation": None})
    _, ref, res = run_case(2, spec)
    raw = euler_errors(res, ref)
    compensated = euler_errors(res, ref, rotated_frame_euler)
    assert 0.05 < raw < 0.2  # the local frame turns 0.125 deg in 30 s
    assert compensated < 2e-3


def test_dropped_sphere_altitude(refdata):
    from upsetlab.reference import nesc_sphere

    model, ref, res = run_case(1, nesc_sphere())
    err = np.abs(sample(res, ref, "h") - ref["altitudeMsl_ft"].to_numpy())
    # acceptance: 0.5 ft over 30 s (the sphere falls ~14,000 ft); the remaining difference is
    # the Coriolis and oblateness effects a flat Earth cannot carry
    assert err.max() < 0.5, err.max()
    assert ref["altitudeMsl_ft"].iloc[-1] < 30000.0 - 10000.0  # a real fall was compared


# -- the same cases on the WGS-84 rotating ellipsoid, the check cases' own Earth ----------------
def wgs84_spec(spec):
    """The flat-Earth NESC spec moved onto ``earth: wgs84`` with J2 gravity."""
    from upsetlab.model.spec import AircraftSpec

    d = spec.to_dict()
    d.pop("earth_rotation", None)
    d["earth"] = {"model": "wgs84"}
    d["gravity"] = {"model": "j2"}
    return AircraftSpec.from_dict(d, source="test")


def run_wgs84(number, spec):
    from upsetlab.exchange.nesc import nesc_wgs84_state
    from upsetlab.reference import nesc_case

    ref = nesc_case(number, "05")
    ref = ref[ref["time"] <= 30.0 + 1e-9]
    model = compile_model(wgs84_spec(spec))
    res = simulate(model, nesc_wgs84_state(ref.iloc[0]), {}, 30.0, dt=0.01, stop_at_ground=False)
    return ref, res


@pytest.mark.parametrize("number", [1, 2, 3])
def test_cases_1_to_3_on_the_wgs84_earth(refdata, number):
    """Position, attitude and rates follow NESC sim 05 with no frame correction and no
    special gravity model (the flat-Earth runs above need ``equatorial-j2`` and
    ``earth_rotation``, and have no latitude/longitude to compare).

    Bounds: altitude 0.01 ft and latitude/longitude 1e-8 deg (0.004 ft) over a 14,000 ft fall
    (measured 9.5e-4 ft, 6e-12 deg; the flat-Earth runs: 9.4e-4 ft); Euler angles 1e-3 deg and
    body rates 1e-3 deg/s (measured 1.9e-4 and 5.8e-5: RK4 at 100 Hz on the tumbling brick, as
    on the flat Earth).
    """
    from upsetlab.reference import nesc_brick, nesc_sphere

    spec = nesc_sphere() if number == 1 else nesc_brick(damping=number == 3)
    ref, res = run_wgs84(number, spec)
    err_h = np.max(np.abs(sample(res, ref, "h") - ref["altitudeMsl_ft"].to_numpy()))
    err_lat = np.max(np.abs(np.degrees(sample(res, ref, "latitude")) - ref["latitude_deg"]))
    err_lon = np.max(np.abs(np.degrees(sample(res, ref, "longitude")) - ref["longitude_deg"]))
    err_e = euler_errors(res, ref)
    err_w = max(
        np.max(np.abs(np.degrees(sample(res, ref, o)) - ref[f"bodyAngularRateWrtEi_deg_s_{c}"]))
        for o, c in (("p", "Roll"), ("q", "Pitch"), ("r", "Yaw"))
    )
    print(f"case {number}: h {err_h:.3g} ft, lat {err_lat:.3g}, lon {err_lon:.3g} deg, "
          f"euler {err_e:.3g} deg, rates {err_w:.3g} deg/s")  # fmt: skip
    assert err_h < 0.01
    assert err_lat < 1e-8 and err_lon < 1e-8
    assert err_e < 1e-3
    assert err_w < 1e-3
    assert ref["altitudeMsl_ft"].iloc[-1] < 30000.0 - 10000.0  # a real fall was compared
