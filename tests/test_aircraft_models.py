"""The reference aircraft in the compiled model: F-16 at its published trim, GTM tables."""

from __future__ import annotations

import math

import numpy as np
import pytest

from upsetlab.sim import simulate

A_TRIM = 0.03691  # Stevens, Lewis & Johnson Table 3.6-3: V=502 ft/s, h=0, xcg=0.35
U_TRIM = {"throttle": 0.1385, "elevator": math.radians(-0.7588)}


def f16_trim_state(model):
    s = model.steady
    x = s.vector("x", {"theta": A_TRIM, "u": 502 * math.cos(A_TRIM), "w": 502 * math.sin(A_TRIM)})
    return x, s.vector("u", U_TRIM)


def test_f16_published_trim_is_an_equilibrium(f16_tables):
    s = f16_tables.steady
    x, u = f16_trim_state(f16_tables)
    f = dict(zip(s.states, s.f(x, u), strict=True))
    assert abs(f["u"]) < 0.005  # ft/s^2 (measured 0.0012)
    # measured 3.7e-4 ft/s^2 with the book's tables (CZtab(5 deg) = -0.416, corrected data):
    # our trim is alpha 0.036911 rad, so the printed 0.03691 is 1e-6 rad off, i.e.
    # dCZ/dalpha qS/m (508 ft/s^2/rad) * 1e-6 = 5e-4 ft/s^2: the print rounding. (The old
    # transcription, CZtab(5) = -0.415, gave 0.060 here, an alpha offset of 1.2e-4 rad.)
    assert abs(f["w"]) < 0.002
    assert abs(math.degrees(f["q"])) < 0.001  # deg/s^2 (measured 1.6e-4)
    assert f["p"] == 0.0 and f["r"] == 0.0 and f["v"] == 0.0  # symmetric flight stays so
    out = s.outputs_of(x, u)
    assert out["V"] == pytest.approx(502.0, rel=1e-14)
    assert out["alpha"] == pytest.approx(A_TRIM, rel=1e-12)


def test_f16_ten_seconds_open_loop_stays_near_trim(f16_tables):
    init = {"V": 502.0, "alpha": A_TRIM, "theta": A_TRIM, "h": 0.0}
    res = simulate(f16_tables, init, U_TRIM, 10.0, dt=0.01)
    assert res.time[-1] == pytest.approx(10.0)
    assert np.max(np.abs(res["V"] - 502.0)) < 1.0  # ft/s (measured 0.13)
    assert np.max(np.abs(np.degrees(res["alpha"] - A_TRIM))) < 0.1  # deg (measured 0.021)
    assert np.max(np.abs(np.degrees(res["theta"] - A_TRIM))) < 0.1  # deg (measured 0.085)
    # the engine starts in equilibrium with the throttle: power stays at tgear(0.1385)
    power = res["engine_power"]
    assert power[0] == pytest.approx(64.94 * 0.1385 * 50 / (64.94 * 0.77), rel=1e-9)
    assert np.ptp(power) < 1e-9


def test_f16_adaptive_and_rk4_agree(f16_tables):
    init = {"V": 502.0, "alpha": A_TRIM, "theta": A_TRIM, "h": 1000.0}
    pulse = {"throttle": 0.1385,
             "elevator": ([0.0, 1.0, 1.01, 2.0, 2.01, 10.0],
                          [U_TRIM["elevator"], U_TRIM["elevator"], -0.03, -0.03,
                           U_TRIM["elevator"], U_TRIM["elevator"]])}  # fmt: skip
    a = simulate(f16_tables, init, pulse, 10.0, dt=0.005)
    b = simulate(f16_tables, init, pulse, 10.0, dt=0.005, method="DOP853", rtol=1e-10,
                 atol=1e-10)  # fmt: skip
    # an elevator doublet; two integrators of different kinds agree to RK4's O(dt^4) error
    assert np.max(np.abs(np.interp(b.time, a.time, a["alpha"]) - b["alpha"])) < 1e-4
    assert np.max(np.abs(a["q"])) > 0.02  # the doublet really moved the aircraft


def test_ground_contact_stops_the_run(f16_tables):
    init = {"V": 300.0, "alpha": 0.0, "theta": -0.3, "h": 200.0}
    res = simulate(f16_tables, init, {"throttle": 0.0}, 30.0, dt=0.01)
    assert res.stop_reason.startswith("ground contact")
    assert res["h"][-1] == pytest.approx(0.0, abs=1e-6)
    assert res.time[-1] < 5.0
    # the crossing time is located between samples: h is linear to O(dt^2) there
    res2 = simulate(f16_tables, init, {"throttle": 0.0}, 30.0, dt=0.001)
    assert res.time[-1] == pytest.approx(res2.time[-1], abs=1e-4)


def test_user_event_stops_the_run(f16_tables):
    init = {"V": 502.0, "alpha": A_TRIM, "theta": A_TRIM, "h": 1000.0}
    res = simulate(f16_tables, init, U_TRIM, 10.0, dt=0.01,
                   events=[lambda t, x: t - 2.345])  # fmt: skip
    assert res.stop_reason.startswith("event 0")
    assert res.time[-1] == pytest.approx(2.345, abs=1e-9)


def test_gtm_tables_load_compile_and_simulate(gtm_tables):
    from scipy.optimize import fsolve

    spec = gtm_tables.spec
    assert {"thrust", "elevator", "aileron", "rudder"} <= set(gtm_tables.controls)
    assert spec.mass.mass * 32.174 == pytest.approx(57.75, rel=1e-9)
    s = gtm_tables.steady

    def longitudinal(z, V=100.0):
        a, de, T = z
        x = s.vector("x", {"theta": a, "u": V * math.cos(a), "w": V * math.sin(a)})
        f = s.f(x, s.vector("u", {"thrust": T, "elevator": de}), s.param_vector(altitude=0.0))
        return [f[s.index_x["u"]], f[s.index_x["w"]], f[s.index_x["q"]]]

    a, de, T = fsolve(longitudinal, [0.17, -0.04, 6.0])
    # ../shared/README.md: the public DesignSim tables give about alpha 0.169 rad, elevator
    # -0.036 rad and thrust 5.9 lbf at 100 ft/s, sea level, W = 57.75 lbf
    assert a == pytest.approx(0.169, abs=0.002)
    assert de == pytest.approx(-0.036, abs=0.002)
    assert T == pytest.approx(5.9, abs=0.1)
    init = {"V": 100.0, "alpha": a, "theta": a, "h": 0.0}
    res = simulate(gtm_tables, init, {"thrust": T, "elevator": de}, 1.0, dt=0.005,
                   stop_at_ground=False)  # fmt: skip
    assert res.stop_reason == "end time reached"
    # longitudinally in equilibrium; the cg 0.14 in left of centre rolls it slowly (the full
    # trim with aileron is the trim analysis' job)
    assert np.max(np.abs(res["V"] - 100.0)) < 0.05
    assert np.max(np.abs(res["alpha"] - a)) < 2e-3


def test_gtm_coefficients_at_breakpoints_equal_tables(gtm_tables):
    """Total body coefficients from the compiled model equal base + increments of the .mat."""
    from upsetlab.reference import gtm_raw

    raw = gtm_raw()
    bas = raw["C6_bas"]
    s = gtm_tables.steady
    alpha_bp = np.asarray(bas.alpha, dtype=float)
    beta_bp = np.asarray(bas.beta, dtype=float)
    data = np.asarray(bas.data, dtype=float)
    for ia, ib in ((3, 13), (10, 16), (20, 9), (1, 13)):
        a, b = math.radians(alpha_bp[ia]), math.radians(beta_bp[ib])
        V = 100.0
        x = s.vector("x", {"u": V * math.cos(a) * math.cos(b), "v": V * math.sin(b),
                           "w": V * math.sin(a) * math.cos(b)})  # fmt: skip
        out = s.outputs_of(x, np.zeros(s.nu))
        got = [out[c] for c in ("CX", "CY", "CZ", "Cl", "Cm", "Cn")]
        # zero deflections and zero rates: the increments vanish, the base table remains
        np.testing.assert_allclose(got, data[ia, ib, :], rtol=0, atol=1e-12)


def test_engine_starts_in_equilibrium_with_a_stuck_throttle(f16_tables):
    init = {"V": 502.0, "alpha": A_TRIM, "theta": A_TRIM, "h": 1000.0}
    params = {"throttle.stuck": 1.0, "throttle.position": 0.5}
    res = simulate(f16_tables, init, U_TRIM, 0.5, dt=0.01, params=params)
    # the engine sees the stuck position, not the command: tgear(0.5) = 64.94 * 0.5 ... (50/50.0038
    # at the 0.77 knee: the power map goes through 50 % exactly there)
    assert res["engine_power"][0] == pytest.approx(0.5 * 50.0 / 0.77, rel=1e-9)
    assert np.ptp(res["engine_power"]) < 1e-9
