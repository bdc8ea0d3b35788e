"""Wind and turbulence in closed-loop segments: the regulated aircraft in disturbed air.

The closed loop of ``upsetlab.control.closed_loop`` has a disturbed variant (``sim_disturbed``)
whose inputs are the set points followed by the nine disturbances, passed through to the
aircraft's ``sim_disturbed``; the law feeds back the air-relative velocity. Independent
references: the calm closed loop (zero wind, and the air-relative motion in a steady wind), the
wind triangle, the Dryden record itself, one hand-written RK4 step, the open-loop run.
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pytest

from upsetlab.analysis import motions as mo
from upsetlab.analysis.trim import trim
from upsetlab.catalog import load_model
from upsetlab.control import closed_loop, design_regulator
from upsetlab.model.equations import DISTURBANCES
from upsetlab.scenario.batch import run_scenarios
from upsetlab.scenario.runner import run_scenario
from upsetlab.scenario.spec import Scenario
from upsetlab.sim import simulate

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "scenarios"


def _quiet(fn, *a, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # schedule values refused, range excursions: reported
        return fn(*a, **kw)


@pytest.fixture(scope="module", autouse=True)
def _keep_the_design_cache():
    """Leave the process's regulator cache as found (other modules read the first entry)."""
    from upsetlab.scenario import engage as eg

    saved = dict(eg._REGULATORS)
    yield
    eg._REGULATORS.clear()
    eg._REGULATORS.update(saved)


@pytest.fixture(scope="module")
def gtm():
    return load_model("gtm")


@pytest.fixture(scope="module")
def regulated(gtm):
    """LQI of V, gamma, psi_dot with thrust, elevator, aileron (rudder held), scheduled in V,
    closed around the GTM; its start state is the level trim at 100 ft/s and 1000 ft."""
    reg = _quiet(design_regulator, gtm, {"V": 100.0, "gamma": 0.0, "psi_dot": 0.0},
                 ("V", [90.0, 95.0, 100.0, 105.0, 110.0]), altitude=1000.0,
                 free=("thrust", "elevator", "aileron"))  # fmt: skip
    loop = closed_loop(gtm, reg)
    tr = trim(gtm, mo.level(100.0, 1000.0))
    assert tr.converged
    x0 = np.concatenate([tr.sim_state(), np.zeros(reg.r)])
    refs = {f"{k}_ref": v for k, v in reg.setpoints.items()}
    return loop, x0, refs


def _scenario(**over) -> Scenario:
    d = {
        "schema": "upsetlab.scenario/1", "name": "gtm-regulated-in-wind",
        "aircraft": {"model": "gtm"}, "initial": {"trim": {"V": 100, "altitude": 1000}},
        "controller": {"regulate": {"V": 100, "gamma": 0, "psi_dot": 0},
                       "schedule": {"V": "80:120:9"}, "free": ["thrust", "elevator", "aileron"]},
        "timeline": [{"at": 0.0, "engage": {}}], "end": {"duration": 30, "dt": 0.01}, "seed": 7,
    }  # fmt: skip
    d.update(over)
    return Scenario.model_validate(d)


def test_zero_wind_through_the_disturbed_closed_loop_is_the_calm_closed_loop(regulated):
    loop, x0, refs = regulated
    calm = simulate(loop, x0, refs, 3.0, dt=0.01)
    zero = simulate(loop, x0, refs, 3.0, dt=0.01, wind=(0.0, 0.0, 0.0))
    assert zero.integrator.get("disturbances")  # it ran on the disturbed closed loop
    for k in calm.states:
        # the disturbed loop's f at zero disturbances is the calm loop's (the same operations
        # on zeros; measured bit for bit); 1e-12 leaves room for a compiler's reassociation
        np.testing.assert_allclose(zero.states[k], calm.states[k], rtol=1e-12, atol=1e-12)
    for k in ("V", "alpha", "gamma", "thrust_cmd", "aileron_cmd", "e_V"):
        np.testing.assert_allclose(zero[k], calm[k], rtol=1e-12, atol=1e-12)
    # the sensed variants too (noise inputs; delayed-measurement inputs), at random points
    rng = np.random.default_rng(3)
    for sensed in (loop.with_sensors(False), loop.with_sensors(True)):
        s, sd = sensed.sim, sensed.sim_disturbed
        assert sd.controls == s.controls + DISTURBANCES
        assert sensed.controls == s.controls  # simulate appends the disturbances itself
        p = s.nominal
        for _ in range(3):
            x = x0 * (1.0 + 0.01 * rng.standard_normal(x0.size))
            u = np.r_[list(refs.values()), 0.01 * rng.standard_normal(s.nu - len(refs))]
            if sensed.kind == "delay":
                u[-8:] = x[[s.index_x[n] for n in ("phi", "theta", "p", "q", "r", "u", "v", "w")]]
            # exact: the same expressions with zeros added (1e-12: compiler reassociation)
            np.testing.assert_allclose(sd.f(x, np.r_[u, np.zeros(9)], p), s.f(x, u, p),
                                       rtol=1e-12, atol=1e-12)  # fmt: skip


class CrossWindRamp:
    """A uniform wind from the west (blowing east) ramping from 0 to 20 ft/s over 5 s."""

    uniform = True

    def velocity(self, t, x_N, y_E, h):
        s = np.clip(np.asarray(t, dtype=float) / 5.0, 0.0, 1.0)
        return 0.0 * s, 20.0 * s, 0.0 * s


def _ned_velocity(phi, theta, psi, uvw):
    """Body to NED, Euler 3-2-1 written out here (independent of the model's code)."""
    cf, sf, ct, st, cp, sp = (math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta),
                              math.cos(psi), math.sin(psi))  # fmt: skip
    rz = np.array([[cp, sp, 0], [-sp, cp, 0], [0, 0, 1]])
    ry = np.array([[ct, 0, -st], [0, 1, 0], [st, 0, ct]])
    rx = np.array([[1, 0, 0], [0, cf, sf], [0, -sf, cf]])
    return (rx @ ry @ rz).T @ np.asarray(uvw)


def test_regulator_holds_airspeed_in_a_crosswind_and_the_track_drifts(regulated):
    loop, x0, refs = regulated
    run = simulate(loop, x0, refs, 60.0, dt=0.01, wind=CrossWindRamp())
    calm = simulate(loop, x0, refs, 60.0, dt=0.01)
    assert run.status == 0
    # the ramp disturbs the loop (measured: V 99.968..100.036 ft/s, h within 0.02 ft), then
    # the integrators bring V back: the regulated airspeed is the air-relative one
    assert np.max(np.abs(run["V"] - 100.0)) < 0.1
    assert abs(run["V"][-1] - 100.0) < 1e-6  # measured 0 (to rounding) after 55 s of wind
    assert abs(run["gamma"][-1]) < 1e-9 and abs(run["psi_dot"][-1]) < 1e-9  # measured 1e-16
    # relative to the air the loop settles where the calm loop settles (Galilean change of
    # frame: the law feeds back the air-relative velocity); measured 4e-8 ft/s, 4e-10 rad
    # after 60 s, the rest of the slowest closed-loop mode
    for n in ("u", "v", "w"):
        assert abs(run[f"{n}_air"][-1] - calm[n][-1]) < 1e-6, n
    for n in ("phi", "theta", "psi"):
        assert abs(run[n][-1] - calm[n][-1]) < 1e-7, n
    # the wind triangle: ground velocity = air velocity + wind
    e = {k: float(run[k][-1]) for k in ("phi", "theta", "psi", "u_air", "v_air", "w_air")}
    air = _ned_velocity(e["phi"], e["theta"], e["psi"], [e["u_air"], e["v_air"], e["w_air"]])
    chi_air = math.atan2(air[1], air[0])
    drift = math.atan2(air[1] + 20.0, air[0]) - chi_air  # the triangle's drift angle
    assert abs(run["track"][-1] - chi_air - drift) < 1e-9  # kinematics only (rounding)
    # and against the heading: drift = atan(20 / V_h) to first order in the air track's
    # offset from the heading (the loop's sideslip with the rudder held: the air track is
    # 1.19e-3 rad off the heading; measured track - heading - atan(20/V_h) = 1.14e-3 rad)
    vh = math.hypot(air[0], air[1])
    assert abs(drift - math.atan2(20.0 * math.cos(chi_air), vh + 20.0 * math.sin(chi_air))) < 1e-12
    assert abs((run["track"][-1] - run["psi"][-1]) - math.atan(20.0 / vh)) < 1.5e-3
    assert abs(run["ground_speed"][-1] - math.hypot(vh, 20.0)) < 0.05  # measured 0.02


def test_dryden_turbulence_with_the_regulator_is_reproducible_and_holds_airspeed():
    sc = _scenario(disturbances={"turbulence": {"severity": "moderate"}})
    a = _quiet(run_scenario, sc)
    b = _quiet(run_scenario, sc)
    assert a.stop_reason == "end time reached"
    for k in ("V", "h", "phi", "u_g", "thrust_cmd", "xi_V"):
        assert np.array_equal(a.channels[k], b.channels[k]), k  # same seed, same run, bit for bit
    other = _quiet(run_scenario, _scenario(disturbances={"turbulence": {"severity": "moderate"}},
                                           seed=8))  # fmt: skip
    assert not np.array_equal(a.channels["V"], other.channels["V"])
    dV = a.channels["V"] - 100.0
    sigma_u = float(np.std(a.channels["u_g"]))
    # moderate turbulence at 1000 ft: u_g rms 3.9 ft/s over these 30 s. The airspeed follows
    # a gust at once (the aircraft cannot), so the loop can only take out the slow part:
    # measured |V - 100| <= 3.44 ft/s, rms 1.13 ft/s (open loop, trim controls held: 27.1
    # and 12.2 ft/s)
    assert 3.0 < sigma_u < 5.0
    assert np.max(np.abs(dV)) < 5.0
    assert np.std(dV) < 0.5 * sigma_u
    assert np.ptp(a.channels["h"]) < 20.0  # measured 13 ft (open loop 160 ft)


def test_delayed_noisy_sensors_in_wind_see_the_wind_and_gusts_of_the_run():
    """A delay of one step runs the loop in one-step windows (each a one-step simulate call),
    each window's wind and gust record shifted to its start: the recorded disturbances are
    the scenario's field and Dryden record at the run's absolute times."""
    from upsetlab.scenario.disturbances import scenario_disturbances

    sc = _scenario(
        disturbances={"wind": [{"kind": "steady", "speed": 10, "direction": 0.5}],
                      "turbulence": {"severity": "light", "airspeed": 100, "altitude": 1000}},
        sensors={"noise": {"phi": 0.001, "u": 0.1}, "delay": 0.01},
        end={"duration": 1.0, "dt": 0.01},
    )  # fmt: skip
    res = _quiet(run_scenario, sc)
    assert res.stop_reason == "end time reached"
    t = res.time
    assert t.size == 101 and np.allclose(np.diff(t), 0.01, rtol=0, atol=1e-12)
    ref = scenario_disturbances(sc, load_model("gtm"), np.zeros(20))  # (filters given)
    g = ref.gusts
    k = np.searchsorted(g.time, t + 1e-9, side="right") - 1
    for n in ("u_g", "w_g", "p_g"):
        # the record held from sample to sample, at the absolute time (exact: the same values)
        np.testing.assert_array_equal(res.channels[n], g.channels[n][k])
    w = np.array([np.broadcast_to(c, t.shape) for c in ref.wind.velocity(t, 0, 0, 0)])
    np.testing.assert_allclose(res.channels["wind_N"], w[0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(res.channels["wind_E"], w[1], rtol=0, atol=1e-12)
    assert np.max(np.abs(res.channels["V"] - 100.0)) < 2.0  # light gusts, 1 s (measured 1.4)


def _stronger_burst(file: str, max_outflow: str = "20 ft/s") -> Scenario:
    """An example microburst scenario with the burst's peak outflow raised from 15 to 20 ft/s.

    At the examples' 15 ft/s the open-loop shipped gtm reaches the ground at 22.1 s and the
    table model gtm-tables flown through the same scenario at 21.7 s (the gtm identified over
    alpha -5..30 deg pulled out 15 ft above it: its dive was milder than the tables'). At
    20 ft/s (gtm 20.9 s, tables 20.7 s) the open loop reaches the ground sooner and the
    regulated loop still survives on both.
    """
    d = Scenario.load(EXAMPLES / file).to_dict()
    (burst,) = [w for w in d["disturbances"]["wind"] if w["kind"] == "microburst"]
    burst["max_outflow"] = max_outflow
    return Scenario.model_validate(d)


def test_microburst_with_the_regulator_engaged_against_open_loop():
    scs = [_stronger_burst(f) for f in ("gtm_microburst.yaml", "gtm_microburst_regulated.yaml")]
    open_ = _quiet(run_scenario, scs[0])
    reg = _quiet(run_scenario, scs[1])
    # (seed 1, turbulence; the tables in the same scenario: ground contact at t = 20.71 s)
    assert open_.stop_reason.startswith("ground contact at t=")
    # measured 20.913 s (a change of the level trim's rounding by 1e-6 relative moved this
    # run's contact by 3 ms); 0.05 s is over 10 times that and a quarter of the 0.20 s to the
    # tables' contact (the gtm identified over alpha -5..30 deg: 21.81 s)
    assert float(open_.time[-1]) == pytest.approx(20.91, abs=0.05)
    assert reg.stop_reason == "end time reached"
    lost = reg.metrics.to_dict()["altitude_lost"]
    # measured 14.2 ft (lowest 285.8 ft at 15.6 s; the tables 14.0 ft); the open loop loses
    # all 300 ft
    assert 5.0 < lost < 20.0
    assert reg.success  # the example's criterion: at most 50 ft lost
    V = reg.channels["V"]
    assert 95.0 < V.min() and V.max() < 105.0  # measured 97.3..103.2 (open loop 80.6 at worst)
    # the batched runner flies the same disturbances: equal to the single runs
    b_open, b_reg = _quiet(run_scenarios, scs)
    for single, batched in ((open_, b_open), (reg, b_reg)):
        assert batched.stop_reason == single.stop_reason
        for k in ("V", "h", "wind_D", "u_g"):
            # per step the batch does a single run's arithmetic (measured: equal)
            np.testing.assert_allclose(batched.channels[k], single.channels[k], rtol=1e-9,
                                       atol=1e-9)  # fmt: skip


def test_one_step_run_is_one_rk4_step(gtm):
    tr = trim(gtm, mo.level(100.0, 1000.0))
    x0 = tr.sim_state()
    u = dict(tr.controls)
    u["elevator"] = u["elevator"] + 0.02
    dt = 0.01
    run = simulate(gtm, x0, u, dt, dt=dt)
    assert run.time.tolist() == [0.0, dt]
    s = gtm.sim
    uv, p = s.vector("u", u), s.nominal
    k1 = s.f(x0, uv, p)
    k2 = s.f(x0 + 0.5 * dt * k1, uv, p)
    k3 = s.f(x0 + 0.5 * dt * k2, uv, p)
    k4 = s.f(x0 + dt * k3, uv, p)
    x1 = x0 + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
    got = np.array([run.states[n][-1] for n in s.states])
    # the compiled step is this arithmetic (1e-12: C compiler against CasADi's VM ordering)
    np.testing.assert_allclose(got, x1, rtol=1e-12, atol=1e-12)
    # in wind too (the disturbed system's chunk of one step)
    wr = simulate(gtm, x0, u, dt, dt=dt, wind=(0.0, 0.0, 0.0))
    np.testing.assert_allclose([wr.states[n][-1] for n in s.states], x1, rtol=1e-12,
                               atol=1e-12)  # fmt: skip


def test_bumpless_engagement_in_wind_starts_as_the_calm_engagement():
    """Engaged bumpless at t = 1 s in a steady 20 ft/s crosswind: the first commands are the
    calm run's (relative to the air the states are the same; the integrators are solved with
    the disturbed law: a solve with the calm law at the ground-relative velocity would start
    from other integrators, a bump of the wind's feedback)."""
    wind = {"wind": [{"kind": "steady", "speed": 20, "direction": "270deg"}]}
    runs = [_quiet(run_scenario, _scenario(timeline=[{"at": 1.0, "engage": {"bumpless": True}}],
                                           end={"duration": 1.5, "dt": 0.01}, **kw))
            for kw in ({"disturbances": wind}, {})]  # fmt: skip
    windy, calm = runs
    k = int(np.searchsorted(calm.time, 1.0 - 1e-9)) + 1  # the first closed-loop sample
    assert windy.channels["engaged"][k] == 1.0 and windy.channels["engaged"][k - 2] == 0.0
    for n in ("thrust_cmd", "elevator_cmd", "aileron_cmd", "xi_V", "xi_gamma", "xi_psi_dot"):
        # measured up to 9e-12 relative at the first sample (xi_gamma, near zero: 2e-9
        # relative, 2e-14 absolute, inside atol). Later the runs part at second order (after
        # 0.1 s the commands by up to 2e-7 relative, xi_gamma by 6e-5): the regulated gamma is
        # over the ground, whose horizontal speed includes the wind, so it differs from the
        # calm one while h changes
        np.testing.assert_allclose(windy.channels[n][k], calm.channels[n][k], rtol=1e-9,
                                   atol=1e-11, err_msg=n)  # fmt: skip
