"""Wind and gusts as inputs of the equations: air-relative air data, ground-relative navigation.

Independent references: the wind triangle (ground velocity = air velocity + wind), hand
rotations of the wind into body axes, the wind fields' own values along the flown path.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from upsetlab.analysis import motions as mo
from upsetlab.analysis.trim import trim
from upsetlab.catalog import load_model
from upsetlab.errors import InputError
from upsetlab.scenario.wind import Microburst, SteadyWind
from upsetlab.sim import simulate, with_mean_wind


def dcm_ned_to_body(phi, theta, psi):
    """R_bn of Euler 3-2-1, written out here (independent of the model's rotation code)."""
    cf, sf, ct, st, cp, sp = (math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta),
                              math.cos(psi), math.sin(psi))  # fmt: skip
    rz = np.array([[cp, sp, 0], [-sp, cp, 0], [0, 0, 1]])
    ry = np.array([[ct, 0, -st], [0, 1, 0], [st, 0, ct]])
    rx = np.array([[1, 0, 0], [0, cf, sf], [0, -sf, cf]])
    return rx @ ry @ rz


@pytest.fixture(scope="module")
def gtm():
    return load_model("gtm")


CASES = [("gtm", 100.0), ("f16-tables", 502.0)]
WINDS = [("headwind from the north", SteadyWind(20.0, 0.0)),
         ("crosswind from the west", SteadyWind(20.0, -math.pi / 2))]  # fmt: skip


@pytest.mark.parametrize(("name", "V"), CASES)
def test_steady_wind_changes_ground_track_not_air_relative_trim(name, V):
    if name != "gtm":
        from upsetlab.reference import require_refdata

        require_refdata()
    model = load_model(name)
    tr = trim(model, mo.level(V, 1000.0))
    assert tr.converged
    x0 = tr.sim_state()
    calm = simulate(model, x0, dict(tr.controls), 30.0, dt=0.01)
    for label, wind in WINDS:
        w_ned = np.array([c.item() for c in wind.velocity(0.0, 0.0, 0.0, 0.0)])
        run = simulate(model, with_mean_wind(model, x0, wind), dict(tr.controls), 30.0,
                       dt=0.01, wind=wind)  # fmt: skip
        assert run.status == 0, label
        for k in ("V", "alpha", "beta", "mach", "qbar"):
            # the wind run's air data are the calm run's (a uniform steady wind is a Galilean
            # change of frame: only round-off of the extra rotation, ~1e-13 relative, grows)
            scale = max(1.0, abs(float(tr.outputs[k])))
            np.testing.assert_allclose(run[k], calm[k], rtol=0, atol=1e-9 * scale, err_msg=k)
            # and stay at the trim: the trim residual (~1e-10) and RK4 at dt 0.01 keep the
            # level trim to 1e-6 over 30 s (measured: gtm below 1e-12 ft/s, f16-tables 1e-8 ft/s)
            np.testing.assert_allclose(run[k], tr.outputs[k], rtol=0, atol=1e-6 * scale,
                                       err_msg=k)  # fmt: skip
        # ground velocity = air velocity + wind, at every sample (round-off)
        i = -1
        rbn = dcm_ned_to_body(run["phi"][i], run["theta"][i], run["psi"][i])
        v_ground = rbn.T @ np.array([run["u"][i], run["v"][i], run["w"][i]])
        v_air = rbn.T @ np.array([run["u_air"][i], run["v_air"][i], run["w_air"][i]])
        np.testing.assert_allclose(v_ground, v_air + w_ned, rtol=0, atol=1e-9)
        # the track moves with the wind: 30 s of wind more than the calm run (the states
        # are exact integrals of constant velocities: RK4 round-off only)
        np.testing.assert_allclose(run["x_N"][-1] - calm["x_N"][-1], 30.0 * w_ned[0], atol=1e-6)
        np.testing.assert_allclose(run["y_E"][-1] - calm["y_E"][-1], 30.0 * w_ned[1], atol=1e-6)
        # drift angle: between the air and ground horizontal velocities
        drift = math.atan2(v_air[0] * v_ground[1] - v_air[1] * v_ground[0],
                           v_air[0] * v_ground[0] + v_air[1] * v_ground[1])  # fmt: skip
        vh = math.hypot(v_air[0], v_air[1])
        a_hat = v_air[:2] / vh
        along = float(a_hat @ w_ned[:2])
        cross = float(a_hat[0] * w_ned[1] - a_hat[1] * w_ned[0])
        assert abs(run["track"][-1] - math.atan2(v_ground[1], v_ground[0])) < 1e-12
        # the wind triangle: drift = atan2(crosswind, V_h + along-track wind) (round-off)
        assert abs(drift - math.atan2(cross, vh + along)) < 1e-10
        np.testing.assert_allclose(run["ground_speed"][-1], math.hypot(vh + along, cross),
                                   rtol=1e-12)  # fmt: skip
        # the level trim's air track is within 3e-4 rad of north (gtm banks 0.08 deg to
        # hold its asymmetric thrust), so the nominal cross and head winds differ from the
        # exact ones by at most 20 * 3e-4 = 0.006 ft/s: 1e-4 rad on the drift angle, 1e-4
        # relative on the ground speed
        if "cross" in label:
            assert abs(drift - math.atan(20.0 / V)) < 1e-4
            np.testing.assert_allclose(run["ground_speed"][-1], math.hypot(vh, 20.0), rtol=1e-4)
        else:
            assert abs(drift) < 1e-4
            np.testing.assert_allclose(run["ground_speed"][-1], vh - 20.0, rtol=1e-4)


class RampWind:
    """A uniform wind that ramps in over 5 s (time only: the compiled chunks serve)."""

    uniform = True

    def velocity(self, t, x_N, y_E, h):
        s = np.clip(np.asarray(t, dtype=float) / 5.0, 0.0, 1.0)
        return -15.0 * s, 10.0 * s, -4.0 * s


def test_ramp_wind_changes_air_data_as_the_kinematics_say(gtm):
    tr = trim(gtm, mo.level(100.0, 1000.0))
    x0 = tr.sim_state()
    run = simulate(gtm, x0, dict(tr.controls), 8.0, dt=0.01, wind=RampWind())
    fn = simulate(gtm, x0, dict(tr.controls), 8.0, dt=0.01,
                  wind=lambda t, pos: RampWind().velocity(t, *pos))  # fmt: skip
    # a function of (t, position) runs step by step with the wind at each state; the held
    # values are the same, so the two paths agree to round-off of the different call order
    np.testing.assert_allclose(fn.states["u"], run.states["u"], rtol=0, atol=1e-9)
    for t in (0.5, 2.5, 4.0, 7.5):
        k = int(round(t / 0.01))
        w = np.array(RampWind().velocity(run.time[k], 0, 0, 0), dtype=float)
        rbn = dcm_ned_to_body(run["phi"][k], run["theta"][k], run["psi"][k])
        va = np.array([run["u"][k], run["v"][k], run["w"][k]]) - rbn @ w
        V = np.linalg.norm(va)
        # the recorded air data are the kinematics of the recorded states and wind (round-off)
        assert abs(run["V"][k] - V) < 1e-10
        assert abs(run["alpha"][k] - math.atan2(va[2], va[0])) < 1e-12
        assert abs(run["beta"][k] - math.asin(va[1] / V)) < 1e-12
        assert abs(run["wind_N"][k] - w[0]) < 1e-12
    # the wind is a large part of them: the air data differ from those of the ground
    # velocity by 10 ft/s from the west (~5.6 deg of sideslip) and 4 ft/s up (~1.9 deg)
    k = int(round(5.0 / 0.01))
    ug, vg, wg = run["u"][k], run["v"][k], run["w"][k]
    assert run["beta"][k] - math.asin(vg / math.sqrt(ug**2 + vg**2 + wg**2)) < -math.radians(4.0)
    assert run["alpha"][k] - math.atan2(wg, ug) > math.radians(1.0)


def test_gust_rates_act_as_opposite_body_rates_on_the_aerodynamics(gtm):
    sd = gtm.sim_disturbed
    nu = gtm.sim.nu
    x = sd.vector("x", {"u": 99.0, "v": 1.0, "w": 17.0, "h": 1000.0, "theta": 0.17})
    u = np.zeros(nu)
    idx = {n: sd.index_u[n] for n in ("p_g", "q_g", "r_g", "u_g", "w_g")}
    base = sd.outputs_of(x, np.r_[u, np.zeros(9)])
    for gust, rate, coef in (("p_g", "p", "Cl"), ("q_g", "q", "Cm"), ("r_g", "r", "Cn")):
        d = np.zeros(sd.nu)
        d[idx[gust]] = 0.2
        with_gust = sd.outputs_of(x, d)
        xr = x.copy()
        xr[sd.index_x[rate]] = -0.2
        with_rate = sd.outputs_of(xr, np.r_[u, np.zeros(9)])
        # same aerodynamic moment to round-off: only p - p_g enters the aerodynamics
        for c in ("Cl", "Cm", "Cn", "CX", "CY", "CZ"):
            assert abs(with_gust[c] - with_rate[c]) < 1e-13, (gust, c)
        # and it is a real change: the damping derivative times the non-dimensional rate
        # (0.2 rad/s is p_hat = 0.007, q_hat = 0.0012 here; measured 0.9e-3 and more)
        assert abs(with_gust[coef] - base[coef]) > 5e-4
        # the kinematics see the inertial rate only: no Euler rate from the gust
        f = sd.f(x, d)
        assert abs(f[sd.index_x["phi"]]) < 1e-15 and abs(f[sd.index_x["theta"]]) < 1e-15
    # a gust velocity enters the air data as the air's own motion: w_g = 5 ft/s
    d = np.zeros(sd.nu)
    d[idx["w_g"]] = 5.0
    out = sd.outputs_of(x, d)
    assert abs(out["alpha"] - math.atan2(17.0 - 5.0, 99.0)) < 1e-14


def test_no_wind_and_zero_disturbances_agree(gtm):
    tr = trim(gtm, mo.level(100.0, 1000.0))
    x0 = tr.sim_state()
    ctl = {"elevator": lambda t: tr.controls["elevator"] + 0.02 * np.sin(t), **{
        k: v for k, v in tr.controls.items() if k != "elevator"}}  # fmt: skip
    calm = simulate(gtm, x0, ctl, 5.0)
    zero = simulate(gtm, x0, ctl, 5.0, wind=(0.0, 0.0, 0.0), gusts={"p_g": 0.0})
    # zero disturbances give the undisturbed run (the disturbed step has more operations,
    # R_bn w = 0 added: bitwise equal or within round-off)
    for k in ("u", "w", "q", "theta", "h", "x_N"):
        np.testing.assert_allclose(zero.states[k], calm.states[k], rtol=1e-12, atol=1e-9)
    assert "disturbances" in zero.integrator and "disturbances" not in calm.integrator


def test_gust_record_is_held_per_step_and_recorded(gtm):
    from upsetlab.scenario.turbulence import DrydenTurbulence

    tr = trim(gtm, mo.level(100.0, 1000.0))
    g = DrydenTurbulence("moderate", wingspan=gtm.spec.geometry.b).generate(
        5.0, 0.01, 100.0, 1000.0, seed=3
    )
    run = simulate(gtm, tr.sim_state(), dict(tr.controls), 5.0, gusts=g)
    for n in ("u_g", "w_g", "p_g"):
        np.testing.assert_array_equal(run[n], g[n])  # sampled at the record's own times
    # the air data include the gust: w_air = w - w_g (no mean wind)
    np.testing.assert_allclose(run["w_air"], run["w"] - run["w_g"], rtol=0, atol=1e-12)
    with pytest.raises(InputError, match="gusts: 'x_g' is not a gust component"):
        simulate(gtm, tr.sim_state(), dict(tr.controls), 1.0, gusts={"x_g": 1.0})
    with pytest.raises(InputError, match="before the run's end"):
        simulate(gtm, tr.sim_state(), dict(tr.controls), 9.0, gusts=g)
    with pytest.raises(InputError, match="wind: .* is not a finite NED vector"):
        simulate(gtm, tr.sim_state(), dict(tr.controls), 1.0, wind=(1.0, 2.0))


def microburst_run(model, V, h0, mb, duration, dt=0.01):
    tr = trim(model, mo.level(V, h0))
    x0 = with_mean_wind(model, tr.sim_state(), mb)
    return tr, simulate(model, x0, dict(tr.controls), duration, dt=dt, wind=mb)


def wind_along_path(run, mb):
    return np.array(mb.velocity(run.time, run["x_N"], run["y_E"], run["h"]))


def check_wind_triangle(run, mb):
    """The recorded wind is the field's own value at the flown position and the airspeed is
    |ground velocity - wind| there (round-off)."""
    w = wind_along_path(run, mb)
    np.testing.assert_allclose(np.array([run["wind_N"], run["wind_E"], run["wind_D"]]), w,
                               rtol=0, atol=1e-12)  # fmt: skip
    from upsetlab.model.backend import NUMPY
    from upsetlab.model.equations import body_to_ned

    vg = np.array(body_to_ned(NUMPY, run["phi"], run["theta"], run["psi"],
                              [run["u"], run["v"], run["w"]]))  # fmt: skip
    np.testing.assert_allclose(run["V"], np.linalg.norm(vg - w, axis=0), rtol=1e-12)


def test_microburst_gtm_airspeed_gain_then_loss_then_ground(gtm):
    # a peak outflow of 20 ft/s: a burst that neither the shipped gtm nor its source tables
    # survive open loop. At the 15 ft/s of the other tests the tables reach the ground (22.0 s)
    # but the shipped gtm pulls out of the dive 6.1 ft above it (at 23.3 s; the gtm identified
    # over alpha -5..30 deg: 29.8 ft, its dive was milder still)
    mb = Microburst(x_c=1500.0, y_c=0.0, radius=600.0, z_m=200.0).with_max_outflow(20.0)
    tr, run = microburst_run(gtm, 100.0, 300.0, mb, 30.0)
    check_wind_triangle(run, mb)
    V, t = run["V"], run.time
    head = -run["wind_N"]
    k_head = int(np.argmax(head))  # strongest headwind (the outflow towards the aircraft)
    assert head[k_head] - head[0] > 5.5  # the headwind grows by 7.0 ft/s into the outflow
    # gain: the airspeed rises while the headwind builds (measured +1.9 ft/s at 4.0 s)
    assert V[:k_head].max() - 100.0 > 1.0
    # then the loss in the downdraft and the tailwind (measured 86.9 ft/s at 14.5 s) ...
    assert V.min() < 100.0 - 10.0 and t[np.argmin(V)] > t[k_head]
    assert run["wind_D"].max() > 10.0  # the downdraft at the centre (17.3 ft/s)
    # ... and the open-loop GTM does not recover: it reaches the ground (at 21.3 s; the
    # tables flown through the same burst at 20.8 s)
    assert run.status == 1 and "ground contact" in run.stop_reason


def test_microburst_f16_gain_matches_the_headwind_change():
    from upsetlab.reference import require_refdata

    require_refdata()
    f16 = load_model("f16-tables")
    mb = Microburst(x_c=5000.0, y_c=0.0, radius=2000.0, z_m=200.0).with_max_outflow(40.0)
    tr, run = microburst_run(f16, 502.0, 1000.0, mb, 20.0)
    check_wind_triangle(run, mb)
    V, head, gs = run["V"], -run["wind_N"], run["ground_speed"]
    k_gain = int(np.argmax(V))
    k_loss = int(np.argmin(V))
    assert 0 < k_gain < k_loss  # gain first, then loss
    # at 500 ft/s the encounter (8 s) is short against the phugoid: the ground speed moves
    # by 0.3 ft/s up to the gain, so the airspeed gain is the headwind gain (8.87 ft/s;
    # the rest is the vertical wind's share of |v - w|): within 5 %
    gain = V[k_gain] - V[0]
    assert gain > 5.0
    assert abs(gain - (head[k_gain] - head[0])) < 0.05 * gain
    assert abs(gs[k_gain] - gs[0]) < 0.5
    # the loss follows the tailwind: V drops 24 ft/s while the wind turns 44 ft/s behind; the
    # aircraft sinks through the downdraft and gains ground speed. The wind triangle in track
    # axes (along, cross, vertical) gives the airspeed from the field's wind (round-off)
    loss = V[k_loss] - V[0]
    assert loss < -15.0
    chi = run["track"]
    wn, we, wd = wind_along_path(run, mb)
    head_t = -(wn * np.cos(chi) + we * np.sin(chi))
    cross_t = -wn * np.sin(chi) + we * np.cos(chi)
    up_air = run["climb_rate"] + wd
    np.testing.assert_allclose(V, np.sqrt((gs + head_t) ** 2 + cross_t**2 + up_air**2),
                               rtol=1e-12)  # fmt: skip
    # most of the loss is the horizontal airspeed (ground speed + headwind): within 25 %
    # (the rest: the sink of 60 ft/s relative to the air adds ~4 ft/s to |v - w|)
    dh = (gs[k_loss] + head_t[k_loss]) - (gs[0] + head_t[0])
    assert dh < loss and abs(dh - loss) < 0.25 * abs(loss)


def scenario_of(disturbances, duration=10.0, seed=0):
    from upsetlab.scenario.spec import Scenario

    return Scenario.from_dict({
        "name": "wind", "aircraft": {"model": "gtm"},
        "initial": {"trim": {"V": 100.0, "altitude": 1000.0}},
        "end": {"duration": duration, "dt": 0.01}, "disturbances": disturbances, "seed": seed,
    })  # fmt: skip


def test_scenario_wind_and_turbulence_are_inputs_of_the_run(gtm):
    from upsetlab.scenario.runner import run_scenario

    calm = run_scenario(scenario_of({}))
    cross = run_scenario(scenario_of({"wind": {"kind": "steady", "speed": "20 ft/s",
                                               "direction": "-90deg"}}))  # fmt: skip
    # a steady crosswind from the west: the same air-relative run, drifted 20 ft/s east
    # (the air data as in the calm run to round-off; positions: RK4 of constant velocities)
    np.testing.assert_allclose(cross["V"], calm["V"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(cross["alpha"], calm["alpha"], rtol=0, atol=1e-11)
    np.testing.assert_allclose(cross["y_E"] - calm["y_E"], 20.0 * cross.time, atol=1e-6)
    np.testing.assert_allclose(cross["wind_E"], 20.0, rtol=0, atol=1e-12)
    # turbulence: the gusts of the scenario's seed, the same run for the same seed
    sc = {"turbulence": {"severity": "light"}}
    a, b = run_scenario(scenario_of(sc, seed=7)), run_scenario(scenario_of(sc, seed=7))
    c = run_scenario(scenario_of(sc, seed=8))
    np.testing.assert_array_equal(a["alpha"], b["alpha"])
    assert np.max(np.abs(a["alpha"] - c["alpha"])) > 1e-3
    from upsetlab.scenario.turbulence import DrydenTurbulence

    g = DrydenTurbulence("light", wingspan=gtm.spec.geometry.b).generate(
        10.01, 0.01, 100.0, 1000.0, seed=7
    )
    # the run's filters are those of its trimmed airspeed, 100 ft/s to an ulp or so: the
    # record is continuous in the airspeed (5.5e-11 ft/s for one ulp, measured; the gusts'
    # rms is 1.6 ft/s), so it agrees to 1e-9
    np.testing.assert_allclose(a["w_g"], g["w_g"][: a.time.size], rtol=0, atol=1e-9)
    assert np.std(a["alpha"] - calm["alpha"]) > 1e-3  # the gusts move the air data


def test_scenario_disturbance_errors_name_the_field():
    from upsetlab.errors import SpecFileError

    with pytest.raises(SpecFileError, match=r"disturbances.wind\[0\].microburst.: give one of lam"):
        scenario_of({"wind": {"kind": "microburst", "radius": 1000}})
    with pytest.raises(SpecFileError, match=r"disturbances.wind\[0\].steady.speed"):
        scenario_of({"wind": [{"kind": "steady", "speed": "5deg"}]})
    with pytest.raises(SpecFileError, match="disturbances.turbulence.severity"):
        scenario_of({"turbulence": {"severity": "extreme"}})


def test_batch_with_wind_and_gusts_equals_single_runs(gtm):
    from upsetlab.scenario.turbulence import DrydenTurbulence
    from upsetlab.sim import simulate_batch

    tr = trim(gtm, mo.level(100.0, 300.0))
    mb = Microburst(x_c=1500.0, y_c=0.0, radius=600.0, z_m=200.0).with_max_outflow(15.0)
    X0 = np.vstack([tr.sim_state()] * 3)
    X0[1, gtm.sim.index_x["h"]], X0[2, gtm.sim.index_x["y_E"]] = 350.0, 200.0
    X0 = np.vstack([with_mean_wind(gtm, x, mb) for x in X0])
    ctl = dict(tr.controls)
    names = gtm.sim.states
    # position-dependent wind (stepwise, the block's wind in one call) and per-run gust
    # records with a uniform wind (compiled chunks): each run is the single run, bit for bit
    g = [DrydenTurbulence("light", wingspan=7.0).generate(4.0, 0.01, 100.0, 300.0, seed=s)
         for s in range(3)]  # fmt: skip
    for kw, per in (({"wind": mb}, [{"wind": mb}] * 3),
                    ({"wind": SteadyWind(10.0, 0.3), "gusts": g},
                     [{"wind": SteadyWind(10.0, 0.3), "gusts": gj} for gj in g])):  # fmt: skip
        b = simulate_batch(gtm, X0, ctl, 4.0, **kw)
        for j in range(3):
            r = simulate(gtm, X0[j], ctl, 4.0, **per[j])
            np.testing.assert_array_equal(
                b.states[j], np.column_stack([r.states[n] for n in names])
            )
            np.testing.assert_array_equal(b.channel("alpha")[j], r["alpha"])
            np.testing.assert_array_equal(b.run(j)["wind_N"], r["wind_N"])


def test_adaptive_method_takes_the_wind_too(gtm):
    tr = trim(gtm, mo.level(100.0, 1000.0))
    wind = SteadyWind(20.0, -math.pi / 2)
    x0 = with_mean_wind(gtm, tr.sim_state(), wind)
    rk = simulate(gtm, x0, dict(tr.controls), 3.0, dt=0.01, wind=wind)
    ad = simulate(gtm, x0, dict(tr.controls), 3.0, dt=0.01, wind=wind, method="RK45",
                  rtol=1e-10, atol=1e-10)  # fmt: skip
    # both hold the air-relative trim (to the trim residual and the solvers' tolerances) and
    # drift east with the wind, 3 s x 20 ft/s (the calm trim itself drifts 0.07 ft in 3 s)
    for r in (rk, ad):
        assert np.max(np.abs(r["V"] - 100.0)) < 1e-6
        assert abs(r["y_E"][-1] - 60.0) < 0.1
    # and agree: RK4 at dt 0.01 and RK45 at 1e-10 on a steady flight (round-off level)
    assert abs(ad["y_E"][-1] - rk["y_E"][-1]) < 1e-6
    assert "adaptive" in ad.integrator["disturbances"]


def test_held_wind_is_first_order_in_the_step(gtm):
    """The zero-order hold of a wind that changes along the path: the error halves with the
    step (first order), and is small at dt 0.01 (the wind changes 0.02 ft/s per step here)."""
    mb = Microburst(x_c=1500.0, y_c=0.0, radius=600.0, z_m=200.0).with_max_outflow(15.0)
    V = {}
    for dt in (0.02, 0.01, 0.005):
        _, run = microburst_run(gtm, 100.0, 300.0, mb, 10.0, dt=dt)
        V[dt] = run["V"][:: int(round(0.02 / dt))]
    e1 = np.max(np.abs(V[0.02] - V[0.01]))
    e2 = np.max(np.abs(V[0.01] - V[0.005]))
    # first order: successive differences halve (measured 1.998; RK4's own error is 1e-4 of
    # it, so 1.7..2.3 leaves room for the higher terms only)
    assert 1.7 < e1 / e2 < 2.3
    # the dt = 0.01 run is within e2 (measured 0.0046 ft/s) of the converged airspeed
    assert e2 < 0.01
