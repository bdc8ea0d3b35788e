"""Actuators in the loop: second-order dynamics with rate and position limits (and the spec).

Reference: the analytic step response of x'' + 2 zeta wn x' + wn^2 x = wn^2 A.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from upsetlab.errors import ModelDefinitionError
from upsetlab.model.compiled import compile_model
from upsetlab.model.spec import SCHEMA_NAME, AircraftSpec
from upsetlab.sim import simulate

WN, ZETA = 40.0, 0.4  # rad/s, damping ratio: an underdamped surface actuator


def body_with_actuator(**effector):
    """A body without aerodynamics and one surface effector (its actuator only is tested)."""
    e = {"name": "elevator", "min": -0.5, "max": 0.5, "natural_frequency": WN,
         "damping": ZETA, **effector}  # fmt: skip
    return AircraftSpec.from_dict({
        "schema": SCHEMA_NAME, "name": "act",
        "mass": {"mass": 10.0, "inertia": {"Ixx": 1.0, "Iyy": 2.0, "Izz": 2.5}},
        "geometry": {"S": 1.0, "b": 1.0, "cbar": 1.0},
        "effectors": [e],
    })  # fmt: skip


def step_response(t, A, wn=WN, zeta=ZETA):
    wd = wn * math.sqrt(1 - zeta**2)
    return A * (1 - np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / math.sqrt(1 - zeta**2)
                                               * np.sin(wd * t)))  # fmt: skip


def run(model, command, duration, dt):
    x0 = model.sim.vector("x", {"h": 10000.0})  # actuator at 0, at rest
    return simulate(model, x0, {"elevator": command}, duration, dt=dt)


def test_second_order_step_matches_the_analytic_response():
    model = compile_model(body_with_actuator())
    assert model.sim.states[-2:] == ("elevator_actuator", "elevator_actuator_rate")
    assert model.steady.nx == 9  # the steady system has no actuator states
    A = 0.1
    errs = {}
    for dt in (0.01, 0.005):
        r = run(model, A, 0.5, dt)
        x = r["elevator_actuator"]
        errs[dt] = float(np.max(np.abs(x - step_response(r.time, A))))
        # the rate state is the derivative of the analytic response
        wd = WN * math.sqrt(1 - ZETA**2)
        rate = A * WN / math.sqrt(1 - ZETA**2) * np.exp(-ZETA * WN * r.time) * np.sin(wd * r.time)
        assert np.max(np.abs(r["elevator_actuator_rate"] - rate)) < 2e-3 * A * WN
    # RK4 accuracy: wn dt = 0.4 gives an error ~(wn dt)^4 / 120 of the amplitude (2e-4 A);
    # halving dt divides it by ~16 (fourth order: 12..20 allows the higher terms)
    assert errs[0.01] < 3e-4 * A
    assert 12.0 < errs[0.01] / errs[0.005] < 20.0
    # overshoot and peak time of the analytic response: exp(-pi zeta / sqrt(1 - zeta^2))
    # = 25.4 %, at pi / wd = 0.0857 s; sampled every 1 ms the peak sample is within 0.5 ms of
    # the peak, which lowers it by up to x'' dt^2 / 2 = wn^2 0.25 A (5e-4)^2 / 2: 5e-5 A
    r = run(model, A, 0.5, 0.001)
    x = r["elevator_actuator"]
    k = int(np.argmax(x))
    overshoot = x[k] / A - 1.0
    assert overshoot == pytest.approx(math.exp(-math.pi * ZETA / math.sqrt(1 - ZETA**2)),
                                      abs=1e-4)  # fmt: skip
    assert abs(r.time[k] - math.pi / (WN * math.sqrt(1 - ZETA**2))) <= 0.001
    # and it settles at the command (2 % settling ~ 4 / (zeta wn) = 0.25 s)
    assert abs(x[-1] - A) < 1e-3 * A


def test_rate_limit_is_respected_and_reached():
    RL = 1.0  # rad/s
    model = compile_model(body_with_actuator(rate_limit=RL))
    A = 0.3
    r = run(model, A, 1.5, 0.005)
    rate = r["elevator_actuator_rate"]
    x = r["elevator_actuator"]
    # the rate follows the rate-limited commanded rate through a first-order lag (a running
    # average of values within the limit): never beyond it, to round-off
    assert np.max(np.abs(rate)) <= RL * (1 + 1e-12)
    # the command (wn / 2 zeta) (A - x) saturates while x < A - 2 zeta RL / wn = 0.28: then
    # the rate is RL (1 - exp(-t / tau)) and x = RL (t - tau (1 - exp(-t / tau))) with
    # tau = 1 / (2 zeta wn) = 0.031 s exactly (RK4 at dt / tau = 0.16: a local error of
    # 0.16^5 / 120 = 9e-7 RL per step, 2.3e-6 at most accumulated: within 5e-6)
    tau = 1.0 / (2 * ZETA * WN)
    sat = x < A - 2 * ZETA * RL / WN - 0.005
    t = r.time[sat]
    assert t[-1] > 0.25  # most of the travel at the limit
    np.testing.assert_allclose(rate[sat], RL * (1 - np.exp(-t / tau)), rtol=0, atol=5e-6)
    np.testing.assert_allclose(x[sat], RL * (t - tau * (1 - np.exp(-t / tau))), rtol=0,
                               atol=5e-6 * tau)  # fmt: skip
    # it gets there (0.3 rad at 1 rad/s takes 0.3 s) and settles; entering the linear range
    # at the limited rate it overshoots less than the free 25 %
    assert abs(x[-1] - A) < 1e-4
    assert np.max(x) < A * 1.25


def test_position_limit_clamps_command_and_surface():
    # Cm = elevator: the output Cm shows the deflection the aerodynamics see
    cm = [{"kind": "polynomial", "terms": [{"coefficient": 1.0, "powers": {"elevator": 1}}]}]
    spec = body_with_actuator().to_dict()
    spec["aerodynamics"] = {"coefficients": {"Cm": cm}}
    model = compile_model(AircraftSpec.from_dict(spec))
    r = run(model, 0.49, 0.5, 0.001)  # 25 % overshoot would pass the 0.5 limit
    act = r["elevator_actuator"]
    assert np.max(act) > 0.55  # the actuator state overshoots (0.49 x 1.254 = 0.61) ...
    # ... but the aerodynamics see the surface at its stop
    np.testing.assert_array_equal(r["Cm"], np.clip(act, -0.5, 0.5))
    assert np.max(r["Cm"]) == 0.5
    # a command beyond the limit is clamped before the actuator: it settles at the limit
    # (the decay exp(-zeta wn t) is 1e-7 after 1 s)
    with pytest.warns(UserWarning, match="beyond the effector limits"):
        r2 = run(model, 0.8, 1.0, 0.001)
    assert abs(r2["elevator_actuator"][-1] - 0.5) < 1e-6


def test_second_order_gtm_trims_and_holds():
    """A GTM whose surfaces have second-order actuators: the trim is the same (actuators at
    equilibrium) and a run from it stays there."""
    from upsetlab.analysis import motions as mo
    from upsetlab.analysis.trim import trim
    from upsetlab.catalog import load_model

    base = load_model("gtm")
    data = base.spec.to_dict()
    for e in data["effectors"]:
        if e.get("time_constant") is not None:
            e.pop("time_constant")
            e["natural_frequency"], e["damping"] = 50.0, 0.7
    model = compile_model(AircraftSpec.from_dict(data))
    assert "elevator_actuator_rate" in model.sim.states
    t1, t2 = trim(base, mo.level(100.0, 1000.0)), trim(model, mo.level(100.0, 1000.0))
    for k, v in t1.controls.items():  # the steady system does not see the actuators
        assert t2.controls[k] == pytest.approx(v, abs=1e-10)
    x0 = t2.sim_state()
    assert x0[model.sim.index_x["elevator_actuator_rate"]] == 0.0
    r = simulate(model, x0, dict(t2.controls), 5.0)
    # the trim residual (~1e-10) grows little in 5 s
    assert np.max(np.abs(r["V"] - 100.0)) < 1e-6
    assert np.max(np.abs(r["elevator_actuator"] - t2.controls["elevator"])) < 1e-8


@pytest.mark.parametrize(
    ("fields", "match"),
    [
        ({"natural_frequency": 40.0, "damping": None}, r"damping: missing for the second-order"),
        ({"natural_frequency": None, "damping": 0.7}, r"damping: 0.7 is given without natural"),
        ({"time_constant": 0.05}, r"natural_frequency: 40.0 is given with time_constant 0.05"),
        ({"natural_frequency": None, "damping": None, "rate_limit": 1.0},
         r"rate_limit: 1.0 is given without time_constant or natural_frequency"),
        ({"natural_frequency": -3.0}, r"effectors\[0\].natural_frequency"),
    ],
)  # fmt: skip
def test_actuator_spec_errors_name_the_field(fields, match):
    e = {"name": "elevator", "min": -0.5, "max": 0.5, "natural_frequency": WN, "damping": ZETA}
    e.update(fields)
    e = {k: v for k, v in e.items() if v is not None}
    with pytest.raises(ModelDefinitionError, match=match):
        AircraftSpec.from_dict({
            "schema": SCHEMA_NAME, "name": "act",
            "mass": {"mass": 10.0, "inertia": {"Ixx": 1.0, "Iyy": 2.0, "Izz": 2.5}},
            "geometry": {"S": 1.0, "b": 1.0, "cbar": 1.0}, "effectors": [e],
        })  # fmt: skip
