"""The closed loop as a model: NDI poles, saturation crossings, envelope, other schedules."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from control_cases import REG3, REG4, STUCK

from upsetlab.analysis.equilibrium import stuck_overrides
from upsetlab.analysis.motions import SteadyMotion, level
from upsetlab.analysis.trim import trim
from upsetlab.bifurcation.trim_branch import continue_trim
from upsetlab.control import (
    Failure,
    aircraft_structure,
    closed_loop,
    closed_loop_envelope,
    continue_closed_loop,
    design_regulator,
    regulability,
)
from upsetlab.errors import ConvergenceError


def test_ndi_closed_loop_poles_are_the_zero_dynamics_and_the_output_poles(gtm):
    from upsetlab.errors import UpsetlabWarning

    with pytest.warns(UpsetlabWarning, match="unstable zero dynamics"):
        reg = design_regulator(gtm, REG3, ("V", [95.0, 100.0, 110.0]),
                               failure=Failure(stuck=STUCK), method="ndi")  # fmt: skip
    cl = closed_loop(gtm, reg)
    e = cl.equilibrium({"V": 100.0})  # a design point: the inversion is exact to first order
    tr = trim(gtm, SteadyMotion(100.0, {"gamma": 0.0, "psi_dot": 0.0}), stuck=STUCK)
    np.testing.assert_allclose(e.x[:9], tr.x, atol=1e-8)
    zeros = tr.regulator_system().zeros()
    # each inverted output follows s^2 + 1.6 s + 1 (zeta 0.8, wn 1): poles -0.8 +- 0.6j
    expected = np.concatenate([zeros, np.tile([-0.8 + 0.6j, -0.8 - 0.6j], 3)])
    got = np.sort_complex(e.eigenvalues)
    # the closed-loop poles are {zeros} + {output poles} up to eigenvalue conditioning of the
    # triple pole (a few 1e-6 here)
    for z in expected:
        assert np.min(np.abs(got - z)) < 1e-5
    # elevator -> gamma is non-minimum phase: NDI of (V, gamma, psi_dot) is unstable
    assert not e.stable and np.max(e.eigenvalues.real) > 10.0


def test_zero_dynamics_not_the_decoupling_matrix_degenerate_at_the_fold(gtm):
    br = continue_trim(gtm, SteadyMotion(100.0, {"gamma": 0.0, "psi_dot": 0.0}), "V",
                       (85.0, 120.0), stuck=STUCK, direction=-1)  # fmt: skip
    fold = next(sp for sp in br.special_points if sp.kind == "fold")
    s = gtm.steady
    p = s.param_vector({**stuck_overrides(gtm, STUCK), "altitude": 0.0})
    x = s.vector("x", fold.state)
    u = s.vector("u", fold.controls)
    st = aircraft_structure(gtm, point=(x, u, p), free=("thrust", "elevator", "rudder"),
                            regulated=("V", "gamma", "psi_dot"))  # fmt: skip
    # the diagnosis: a transmission zero at the origin (Theorem 2.3 case 1) ...
    assert fold.diagnosis["primary"] == "transmission-zero-at-origin"
    # ... so the decoupling matrix stays regular and one zero-dynamics eigenvalue is at 0
    assert not st.singular and st.condition < 1e3
    assert np.min(np.abs(st.zero_dynamics)) < 1e-6
    # and a regulator designed there is refused with that diagnosis (Theorem 2.2 fails)
    from upsetlab.analysis.linear import linearize

    lin = linearize(gtm, x, u, p, outputs=["V", "gamma", "psi_dot"]).without_states(["psi"])
    lin = lin.select(inputs=["thrust", "elevator", "rudder"])
    ok, why, d = regulability(lin.A, lin.B, lin.C, lin.D, state_scale=[1, 1, 0.3, 0.3, 0.3,
                              100, 100, 100], control_scale=[30.6, 0.87, 1.05],
                              output_scale=[100.0, 1.0, 0.35])  # fmt: skip
    assert not ok and d.primary == "transmission-zero-at-origin" and "Theorem 2.2" in why


def test_closed_loop_branch_meets_saturation_where_the_trims_reach_the_limits(gtm):
    reg = design_regulator(gtm, REG4, ("V", np.linspace(80.0, 120.0, 5)))
    cl = closed_loop(gtm, reg)
    br = continue_closed_loop(cl, "V", (70.0, 105.0), start=100.0, direction=-1)
    ob = continue_trim(gtm, level(100.0), "V", (70.0, 105.0), direction=-1)
    ol = {(sp.info["effector"], sp.info["bound"]): sp.mu for sp in ob.special_points
          if sp.kind == "actuator-limit"}  # fmt: skip
    cl_sat = {(sp["info"]["effector"], sp["info"]["bound"]): sp["mu"]
              for sp in br.special_points if sp["kind"] == "saturation"}  # fmt: skip
    # the level branch from 100 down to 70 reaches full thrust at 73.1092 ft/s and no other
    # limit (measured on the shipped gtm, stop 22; gtm-tables 73.08; continued further it meets
    # no fold down to 53 ft/s, where the rudder reaches its minimum at 53.95)
    assert set(cl_sat) == set(ol) == {("thrust", "max")}
    for k, mu in ol.items():
        assert cl_sat[k] == pytest.approx(mu, rel=1e-9)  # same point, located to 1e-12
        # 1e-3: the limit is located by Newton to 1e-12, the tolerance only absorbs round-off
        assert mu == pytest.approx(73.1092, abs=1e-3)
    # no fold in this range, open or closed loop (same equations)
    assert not [sp for sp in ob.special_points if sp.kind == "fold"]
    assert not [sp for sp in br.special_points if sp["kind"] == "fold"]
    np.testing.assert_allclose(br.det_ratio, 1.0, rtol=1e-7)
    assert not br.within_limits.all() and br.within_limits[0]
    # within the limits above the thrust limit, beyond them below it
    assert np.all(br.within_limits[br.mu > 73.12]) and not np.any(br.within_limits[br.mu < 73.10])


def test_closed_loop_envelope_in_speed_and_flight_path(stuck_loop):
    V = np.array([88.0, 92.0, 94.0, 100.0, 110.0])
    gam = np.array([-0.05, 0.0, 0.05])
    env = closed_loop_envelope(stuck_loop, "V", V, "gamma", gam)
    # open-loop folds of the impaired aircraft (the first of each S): V = 92.06 ft/s at
    # gamma = 0 (continue_trim on the shipped gtm, stop 22), lower in climbs. Above them the
    # regulated aircraft is usable on the scheduled sheet: V >= 94 everywhere, and V = 92 at
    # gamma = +0.05
    assert np.all(env.status[:, 2:] == 0) and env.status[2, 1] == 0
    assert np.all(env.max_real[:, 2:] < 0)
    # below the fold there is no equilibrium on the scheduled sheet: Newton from x*(w) fails
    for Vb, gb in ((88.0, -0.05), (88.0, 0.0), (88.0, 0.05), (90.0, -0.05), (90.0, 0.0),
                   (90.0, 0.05), (92.0, -0.05), (92.0, 0.0)):  # fmt: skip
        with pytest.raises(ConvergenceError, match="did not converge"):
            stuck_loop.equilibrium({"V": Vb, "gamma": gb})
    # the grid, warm-started along each row, does not reach the post-stall sheet past the S
    # (3: not reached) at 88 ft/s nor at 92 ft/s, gamma <= 0 (measured; the model of b8e2279,
    # whose S was 0.4 ft/s higher, reached it at 88 ft/s and at 92 ft/s, gamma = 0)
    assert env.status[:, :2].tolist() == [[3, 3], [3, 3], [3, 0]]
    assert env.usable_fraction == pytest.approx(10 / 15)


def test_schedule_on_the_stuck_position(gtm):
    # scheduling on a parameter: the stuck aileron position from 0 to 5 deg at 100 ft/s
    pos = np.radians([0.0, 1.25, 2.5, 3.75, 5.0])
    reg = design_regulator(gtm, REG3, ("aileron.position", pos), failure=Failure(stuck=STUCK))
    assert reg.schedule_kind == "param" and reg.w.size == 5
    cl = closed_loop(gtm, reg)
    for deg in (0.6, 3.1, 4.4):
        e = cl.equilibrium(params={"aileron.position": math.radians(deg)})
        tr = trim(gtm, SteadyMotion(100.0, {"gamma": 0.0, "psi_dot": 0.0}),
                  stuck={"aileron": math.radians(deg)})  # fmt: skip
        np.testing.assert_allclose(e.x[:9], tr.x, atol=1e-8)
        assert e.stable
    br = continue_closed_loop(cl, "aileron.position", (0.0, math.radians(5.0)), start=0.0,
                              direction=1)  # fmt: skip
    np.testing.assert_allclose(br.det_ratio, 1.0, rtol=1e-7)
    assert br.stable.all()


def test_engine_out_and_weakened_effector_are_parameters(gtm):
    # left engine out: thrust from the right engine only, yawing moment taken by the rudder
    fail = Failure(engines_out=["engine_left"], weakened={"elevator": 0.7})
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        reg = design_regulator(gtm, REG4, ("V", [95.0, 105.0, 115.0]), failure=fail)
    assert reg.params["engine_left.factor"] == 0.0 and reg.params["elevator.effectiveness"] == 0.7
    cl = closed_loop(gtm, reg)
    e = cl.equilibrium({"V": 100.0})
    tr = trim(gtm, SteadyMotion(100.0, {"gamma": 0.0, "psi_dot": 0.0, "beta": 0.0}),
              params=fail.model_params())  # fmt: skip
    np.testing.assert_allclose(e.x[:9], tr.x, atol=1e-8)
    assert e.stable and e.commands["rudder"] != pytest.approx(0.0, abs=1e-3)


def test_table_model_where_it_is_smooth_enough():
    from upsetlab.catalog import load_model
    from upsetlab.reference import require_refdata

    require_refdata()
    model = load_model("gtm-tables")
    # the table model has kinks at breakpoints; between them the design and the closed-loop
    # equilibria behave as on the polynomial model
    reg = design_regulator(model, REG3, ("V", [98.0, 100.0, 102.0]), failure=Failure(stuck=STUCK))
    cl = closed_loop(model, reg)
    for V in (99.0, 101.0):
        e = cl.equilibrium({"V": V})
        tr = trim(model, SteadyMotion(V, {"gamma": 0.0, "psi_dot": 0.0}), stuck=STUCK)
        np.testing.assert_allclose(e.x[:9], tr.x, atol=1e-8)
        assert e.stable
