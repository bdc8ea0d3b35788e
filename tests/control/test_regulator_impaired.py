"""GTM with the aileron stuck at +5 deg, V, gamma, psi_dot regulated with thrust, elevator and
rudder, scheduled over V: the issue's main acceptance case."""

from __future__ import annotations

import math

import numpy as np
import pytest
from control_cases import REG3, STUCK

from upsetlab.analysis.motions import SteadyMotion
from upsetlab.analysis.trim import trim
from upsetlab.bifurcation.trim_branch import continue_trim
from upsetlab.control import (
    Failure,
    closed_loop,
    continue_closed_loop,
    design_regulator,
    load_regulator,
    schedule_report,
)
from upsetlab.errors import InputError


def test_schedule_keeps_the_open_loop_envelope(gtm, stuck_regulator):
    reg = stuck_regulator
    # the schedule is the trim family above the fold at 92.0609 (continue_trim, below; measured
    # on the shipped gtm, stop 22)
    assert reg.w.tolist() == [95.0, 100.0, 105.0, 110.0, 115.0, 120.0]
    reasons = {e["w"]: e["reason"] for e in reg.excluded}
    assert set(reasons) == {60.0, 65.0, 70.0, 75.0, 80.0, 85.0, 90.0}
    for r in reasons.values():
        assert r.startswith("beyond the fold") and "V = 92.0609" in r
        assert "transmission-zero-at-origin" in r
    assert reg.free == ("thrust", "elevator", "rudder")
    assert reg.status == 1 and reg.warnings
    # below the fold the warm-started trims jump to the post-stall sheet (measured alpha 16.6,
    # 20.7, 24.6 deg at 90, 85, 80 ft/s, rudder -26.6, -26.6, -17.9 deg; 11.3 deg at 95 above
    # it), which on its own admits regulators: refused above only because x*(w) is not one
    # smooth family across the fold (the former schedule interpolated gains between the two
    # sheets). The gtm of 0b67737 refused 85 and 90 here, its rudder beyond -30 deg (Cn fit
    # error; gtm-tables trims that sheet inside the limit, as this gtm does since 110addf)
    low = design_regulator(gtm, REG3, ("V", [80.0, 85.0, 90.0]), failure=Failure(stuck=STUCK))
    assert low.w.tolist() == [80.0, 85.0, 90.0] and not low.excluded
    alpha = np.degrees(np.arctan2(low.x_star[:, 8], low.x_star[:, 6]))
    assert np.all(alpha > 15.0) and np.degrees(np.arctan2(reg.x_star[0, 8], reg.x_star[0, 6])) < 12


@pytest.mark.parametrize("V", [95.0, 97.5, 100.0, 103.3, 111.1, 120.0])
def test_closed_loop_equilibria_are_the_trims(gtm, stuck_loop, V):
    # between design points too: the integrators absorb the interpolation error of u*(w)
    e = stuck_loop.equilibrium({"V": V})
    tr = trim(gtm, SteadyMotion(V, {"gamma": 0.0, "psi_dot": 0.0}), stuck=STUCK)
    assert tr.converged and e.residual < 1e-10
    # 1e-8: both solve the same equations to ~1e-13 scaled; states in rad and ft/s
    np.testing.assert_allclose(e.x[:9], tr.x, rtol=0, atol=1e-8)
    for n in ("thrust", "elevator", "rudder"):
        assert e.commands[n] == pytest.approx(tr.controls[n], abs=1e-8)
    assert e.outputs["V"] == pytest.approx(V, abs=1e-9)


def test_closed_loop_is_stable_over_the_schedule(stuck_loop):
    rep = schedule_report(stuck_loop)  # design points and midpoints
    assert rep.converged.all() and rep.within_limits.all()
    assert rep.stable.all()
    # slowest closed-loop mode: measured -0.80 .. -1.32 1/s on the shipped gtm (b8e2279; -0.90
    # at 95); the margin 0.3 is what "stable" means here with room for a model rebuild
    assert rep.max_real.max() < -0.3


def _open_loop_folds(gtm):
    br = continue_trim(gtm, SteadyMotion(100.0, {"gamma": 0.0, "psi_dot": 0.0}), "V",
                       (88.0, 105.0), stuck=STUCK, direction=-1)  # fmt: skip
    return [sp for sp in br.special_points if sp.kind == "fold"]


def test_closed_loop_fold_is_the_open_loop_control_bifurcation(gtm, stuck_regulator):
    # the branch folds twice in a tight S (92.0609 down, 92.3736 back down; measured on the
    # shipped gtm, stop 22, located by Newton to 1e-8, so 4 decimals are exact; gtm-tables
    # 92.30, 92.55): the fold where the family above ends and the turn onto the post-stall sheet
    ol = _open_loop_folds(gtm)
    assert [round(f.mu, 4) for f in ol] == [92.0609, 92.3736]
    assert all(f.diagnosis["primary"] == "transmission-zero-at-origin" for f in ol)
    # any gains: the default weights and a very different weighting
    heavy = {"integral_time": 8.0, "control": 0.1, "angle": 1.0}
    other = design_regulator(gtm, REG3, ("V", [95.0, 100.0, 110.0, 120.0]),
                             failure=Failure(stuck=STUCK), weights=heavy)  # fmt: skip
    for reg in (stuck_regulator, other):
        cl = closed_loop(gtm, reg)
        br = continue_closed_loop(cl, "V", (88.0, 105.0), start=100.0, direction=-1)
        folds = [sp for sp in br.special_points if sp["kind"] == "fold"]
        assert len(folds) == len(ol)
        for f, fo in zip(folds, ol, strict=True):
            # same equations, same point: located to the continuation's 1e-10 tolerance
            assert f["mu"] == pytest.approx(fo.mu, rel=1e-8)
            # the slowest closed-loop eigenvalue is zero there (J singular -> A_cl singular)
            assert abs(complex(*f["slowest"])) < 1e-8
        # det A_cl = det J det Ki at every point of the branch (column operations, exact)
        ratio = br.det_ratio
        np.testing.assert_allclose(ratio, 1.0, rtol=1e-7)
        # one real eigenvalue crosses zero at each fold: det A_cl changes sign there only
        assert np.count_nonzero(np.diff(np.sign(br.det_cl))) == len(ol)
        assert np.min(np.abs(br.slowest)) < 0.01
        # the upper (normal) branch, down to the first fold, is stable inside the schedule
        upper = slice(0, int(np.argmax(br.mu <= ol[0].mu + 1e-6)))
        assert br.stable[upper][br.mu[upper] >= 95.0].all()


def test_step_in_speed_with_the_failure_present(gtm, stuck_loop):
    from upsetlab.sim.simulate import simulate

    e = stuck_loop.equilibrium({"V": 100.0})
    x0 = stuck_loop.sim_state(e)
    # the closed loop starts in equilibrium in the simulation system too
    fdot = stuck_loop.sim.f(x0, [100.0, 0.0, 0.0])[2:]  # all but the position x_N, y_E
    assert np.max(np.abs(fdot)) < 1e-10
    ref = (np.array([0.0, 1.0, 1.0001, 40.0]), np.array([100.0, 100.0, 105.0, 105.0]))
    r = simulate(stuck_loop, x0, {"V_ref": ref}, 40.0, dt=0.01)
    ch, t = r.channels, r.time
    assert r.stop_reason == "end time reached"
    # 1 % of V*: the overshoot stays inside it all along, and from 1 s after the step
    # everything does (measured: V from 0.39 s, gamma and psi_dot always)
    assert ch["V"].max() < 1.01 * 105.0
    assert np.all(np.abs(ch["gamma"]) < 0.01)
    late = t > 2.0
    assert np.all(np.abs(ch["V"][late] - 105.0) < 0.01 * 105.0)
    # gamma* = psi_dot* = 0: "1 %" read as 0.01 rad and 0.01 rad/s
    assert np.all(np.abs(ch["gamma"][late]) < 0.01)
    assert np.all(np.abs(ch["psi_dot"][late]) < 0.01)
    assert abs(ch["V"][-1] - 105.0) < 1e-4
    # the step's thrust command reaches full thrust (30.63 lbf; measured peak 30.629 lbf on
    # the shipped gtm of stop 22, 30.76 on b8e2279's): the anti-windup lets it recover
    assert ch["thrust_cmd"].max() > 30.6


def test_regulator_round_trips_through_yaml_and_mat(tmp_path, stuck_regulator):
    from scipy.io import loadmat

    p = stuck_regulator.save(tmp_path / "ctrl.yaml")
    back = load_regulator(p)
    for k in ("w", "x_star", "u_star", "Kx", "Ki"):
        np.testing.assert_array_equal(getattr(back, k), getattr(stuck_regulator, k))
    assert back.regulated == stuck_regulator.regulated
    assert back.failure == stuck_regulator.failure
    assert back.scheduled(101.3)["Kx"] == pytest.approx(stuck_regulator.scheduled(101.3)["Kx"])
    m = loadmat(stuck_regulator.save_mat(tmp_path / "ctrl.mat"))
    np.testing.assert_array_equal(m["Kx"], stuck_regulator.Kx)
    np.testing.assert_array_equal(m["w"].ravel(), stuck_regulator.w)


def test_bad_input_is_refused(gtm):
    with pytest.raises(InputError, match="free effector"):
        design_regulator(gtm, {"V": 100.0, "gamma": 0.0}, ("V", [100.0]),
                         failure=Failure(stuck=STUCK))  # fmt: skip
    with pytest.raises(InputError, match="schedule"):
        design_regulator(gtm, REG3, ("nonsense", [1.0]), failure=Failure(stuck=STUCK))
    # 60 and 65 ft/s: the trims there need more than full thrust (limit reached at 73.76 on the
    # post-stall sheet, continue_trim on the shipped gtm, stop 22; gtm-tables 73.75)
    with pytest.raises(InputError, match="no value admits"):
        design_regulator(gtm, REG3, ("V", [60.0, 65.0]), failure=Failure(stuck=STUCK))
    with pytest.raises(InputError, match="weakened"):
        Failure(weakened={"elevator": 1.5})
    assert math.isfinite(Failure(lost=["rudder"]).model_params()["rudder.effectiveness"])


def test_back_calculation_reduces_the_windup_of_a_saturating_step(gtm, stuck_regulator):
    import dataclasses

    from upsetlab.sim.simulate import simulate

    ref = (np.array([0.0, 1.0, 1.0001, 30.0]), np.array([100.0, 100.0, 110.0, 110.0]))
    peaks = {}
    for tt in (0.3, 1e9):  # back-calculation on, and in effect off
        reg = dataclasses.replace(stuck_regulator, antiwindup={"method": "back-calculation",
                                                               "time_constant": tt})  # fmt: skip
        cl = closed_loop(gtm, reg)
        x0 = cl.sim_state(cl.equilibrium({"V": 100.0}))
        r = simulate(cl, x0, {"V_ref": ref}, 30.0, dt=0.01)
        ch = r.channels
        # the 10 % step holds thrust at its 30.63 lbf limit (measured 0.42 s with back-
        # calculation, 0.71 s without)
        assert np.sum(ch["thrust_cmd"] > 30.6304) * 0.01 > 0.3
        assert abs(ch["V"][-1] - 110.0) < 1e-3
        peaks[tt] = ch["V"].max() - 110.0
    # measured: 1.33 ft/s overshoot with back-calculation, 3.17 without
    assert peaks[0.3] < 0.6 * peaks[1e9]


def test_difficulty_to_regulate_grows_towards_the_fold(gtm):
    # the paper's "increasing difficulty to regulate" as numbers along the schedule
    V = [92.066, 92.08, 92.10, 92.14, 92.25, 92.45, 92.8, 93.5, 94.0, 96.0, 100.0]
    reg = design_regulator(gtm, REG3, ("V", V), failure=Failure(stuck=STUCK))
    assert reg.w.tolist() == V  # all admissible: just above the fold at 92.0609
    sig = np.array([p["sigma_min_J"] for p in reg.points])
    gain = np.array([p["gain_norm_scaled"] for p in reg.points])
    slow = np.array([p["slowest"] for p in reg.points])
    # measured on the shipped gtm (stop 22): sigma_min(J)/sigma_max 1.6e-5 at 92.066 .. 9.1e-4
    # at 96 (8.4e-4 at 100: it peaks near 98 and is monotone only towards the fold); scaled
    # |K| 65.8 .. 23.8; slowest closed-loop eigenvalue -0.072 .. -1.46 1/s at 96 (-1.31 at
    # 100). (The model of b8e2279 had an inflection at 92.30, what was left of a second S
    # inside this one, where J was nearly singular in a dip 0.01 ft/s wide; this one has not.)
    near = np.asarray(V) <= 96.0
    assert np.all(np.diff(sig[near]) > 0) and sig[0] < 0.05 * sig[near][-1]
    assert np.all(np.diff(gain) < 0) and gain[0] > 2 * gain[-1]
    assert slow[0] > -0.2 and np.all(np.diff(slow[near]) < 0) and np.all(slow < 0)
