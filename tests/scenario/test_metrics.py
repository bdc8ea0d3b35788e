"""Recovery metrics on runs whose answers are known in closed form, and on a real run."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest

from upsetlab.errors import InputError
from upsetlab.scenario.metrics import (
    DEG,
    PassCriteria,
    RecoveryCriterion,
    recovery_metrics,
)


@dataclass
class Run:
    time: np.ndarray
    channels: dict
    stop_reason: str = "end time reached"


def _roll_recovery(dt=0.01):
    # bank decays from 60 deg: phi = 60 e^-t deg, p = dphi/dt; a 200 ft descent in the first 4 s
    t = np.arange(0.0, 20.0 + dt / 2, dt)
    phi = 60 * DEG * np.exp(-t)
    ch = {
        "phi": phi, "p": -phi, "q": 0 * t, "r": 0 * t,
        "h": np.where(t < 4, 1000 - 50 * t, 800.0), "gamma": 0 * t,
        "alpha": 0.1 + 0.2 * np.exp(-((t - 1) ** 2)), "beta": -0.05 * np.sin(t),
        "V": 100 + 0 * t, "n_z": 1 + 0.5 * np.sin(t),
    }  # fmt: skip
    return Run(t, ch)


def test_metrics_of_a_roll_recovery_match_the_closed_form():
    m = recovery_metrics(_roll_recovery())
    assert m.altitude_lost == pytest.approx(200.0, abs=0.5 + 1e-9)  # sampled at 0.01 s
    # the box is entered when |p| = 60 e^-t deg/s <= 5 deg/s: t = ln 12 (then |phi| < 10 deg)
    assert m.time_to_recover == pytest.approx(math.log(12.0), abs=0.011)  # one sample
    assert m.recovered
    assert m.peak_bank == pytest.approx(60 * DEG)
    assert m.peak_alpha == pytest.approx(0.3, abs=1e-12)  # at t = 1, a sample
    assert m.peak_beta == pytest.approx(0.05, rel=1e-4)
    assert (m.n_z_min, m.n_z_max) == pytest.approx((0.5, 1.5), abs=1e-4)
    assert not m.ground_contact and m.passed is None


def test_hold_time_and_start_time_shift_the_recovery():
    run = _roll_recovery()
    # from t = 5 the aircraft is already in the box: recovered at once
    m = recovery_metrics(run, t_start=5.0)
    assert m.time_to_recover == pytest.approx(0.0, abs=1e-9)
    assert m.altitude_lost == pytest.approx(0.0)
    # a hold longer than what is left of the run: never recovered
    m = recovery_metrics(run, criterion=RecoveryCriterion(hold=30.0))
    assert m.time_to_recover is None and not m.recovered


def test_pass_criteria():
    run = _roll_recovery()
    ok = recovery_metrics(run, criteria=PassCriteria(max_altitude_loss=250, max_time_to_recover=3))
    assert ok.passed and ok.failures == []
    bad = recovery_metrics(
        run,
        criteria=PassCriteria(max_altitude_loss=100, max_time_to_recover=2,
                              max_alpha=0.25, n_z_range=(0.8, 2.0)),
    )  # fmt: skip
    assert not bad.passed
    text = "; ".join(bad.failures)
    for word in ("altitude lost", "recovered after", "peak alpha", "load factor"):
        assert word in text
    assert bad.to_row()["failures"] == text


def test_ground_contact_fails_the_run():
    run = _roll_recovery()
    run.channels["h"] = 100 - 10 * run.time
    run.stop_reason = "ground contact at t=10.0"
    m = recovery_metrics(run, criteria=PassCriteria())
    assert m.ground_contact and not m.passed and "ground contact" in m.failures[0]


def test_bad_arguments():
    run = _roll_recovery()
    with pytest.raises(InputError, match="t_start"):
        recovery_metrics(run, t_start=99.0)
    del run.channels["gamma"]
    with pytest.raises(InputError, match="gamma"):
        recovery_metrics(run)
    with pytest.raises(InputError, match="hold"):
        RecoveryCriterion(hold=0.0)


def test_saturation_time_and_identified_range_on_a_real_run():
    """GTM from its 100 ft/s trim: full nose-up elevator command from t = 1 s to t = 3 s.

    The actuator reaches its limit quickly and stays there while the command is held, then
    leaves it: the saturation time is the 2 s window less the travel time of the lag (a
    first-order actuator never reaches the limit exactly: the metric counts time within
    0.1 % of the travel), so between 1.5 and 2.0 s.
    """
    from upsetlab.analysis import level, trim
    from upsetlab.catalog import load_model
    from upsetlab.sim import simulate

    gtm = load_model("gtm")
    tr = trim(gtm, level(100.0, 1000.0))
    e = gtm.spec.effector("elevator")
    u0 = dict(tr.controls)
    times = np.array([0.0, 1.0, 1.0 + 1e-9, 3.0, 3.0 + 1e-9, 6.0])
    el = np.array([u0["elevator"], u0["elevator"], e.min - 0.1, e.min - 0.1,
                   u0["elevator"], u0["elevator"]])  # fmt: skip
    controls = {**u0, "elevator": (times, el)}
    x0 = tr.sim_state()
    res = simulate(gtm, x0, controls, 6.0, dt=0.01)
    m = recovery_metrics(res, gtm, t_start=1.0)
    assert 1.5 <= m.saturation_time["elevator"] <= 2.0 + 0.011
    assert m.saturation_time["aileron"] == 0.0
    assert m.altitude_initial == pytest.approx(1000.0, abs=1.0)
    assert m.peak_alpha > tr.outputs["alpha"]  # nose-up command
    assert set(m.outside_identified_range) >= {"alpha"}
