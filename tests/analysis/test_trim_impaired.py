"""Impaired aircraft: stuck aileron (the paper's case), engine out, degraded effectiveness."""

from __future__ import annotations

import math

import pytest

from upsetlab.analysis import SteadyMotion, level, trim


@pytest.fixture
def gtm(gtm_tables):
    return gtm_tables


def _v_gamma_psidot(V):
    return SteadyMotion(V, {"gamma": 0.0, "psi_dot": 0.0})


def test_gtm_stuck_aileron_level(gtm):
    res = trim(gtm, _v_gamma_psidot(100.0), stuck={"aileron": math.radians(5.0)})
    assert res.converged, res.message
    assert res.residual < 1e-10  # the criterion
    assert res.free == ("thrust", "elevator", "rudder")
    assert res.stuck == ("aileron",)
    assert res.controls["aileron"] == pytest.approx(math.radians(5.0), abs=1e-15)
    # the stuck aileron rolls the aircraft: the trim needs bank and sideslip (measured
    # -2.43 deg and -3.18 deg on gtm-tables; the sign follows +aileron = right wing down
    # moment opposed by the rudder); bounds wide enough for table updates, tight enough to
    # catch a wrong sign or a lost equation
    assert -6.0 < math.degrees(res.state["phi"]) < -0.5
    assert -8.0 < math.degrees(res.outputs["beta"]) < -1.0
    assert abs(res.outputs["psi_dot"]) < 1e-12
    assert abs(res.outputs["gamma"]) < 1e-10


def test_stuck_via_spec_equals_stuck_argument(gtm):
    from upsetlab.model.compiled import compile_model
    from upsetlab.model.spec import Stuck

    spec = gtm.spec.with_effector_state("aileron", Stuck(position=math.radians(5.0)))
    a = trim(compile_model(spec), _v_gamma_psidot(100.0))
    b = trim(gtm, _v_gamma_psidot(100.0), stuck={"aileron": math.radians(5.0)})
    assert a.converged and b.converged
    # the same equations built two ways: agree to Newton's tolerance
    assert a.state["phi"] == pytest.approx(b.state["phi"], abs=1e-9)


def test_gtm_engine_out(gtm):
    """Left engine out: the remaining thrust (half the command) and rudder hold level flight."""
    res = trim(gtm, level(100.0), params={"engine_left.factor": 0.0})
    nominal = trim(gtm, level(100.0))
    assert res.converged, res.message
    # both engines share the 'thrust' command: with one out it must roughly double
    assert res.controls["thrust"] == pytest.approx(2 * nominal.controls["thrust"], rel=0.1)
    # the yawing moment of the good engine needs rudder (more than the nominal trim's)
    assert abs(res.controls["rudder"]) > abs(nominal.controls["rudder"]) + math.radians(0.2)


def test_degraded_elevator_needs_more_deflection(gtm):
    nominal = trim(gtm, level(100.0))
    res = trim(gtm, level(100.0), params={"elevator.effectiveness": 0.5})
    assert res.converged
    # the aerodynamics see 0.5 * deflection: the same effective deflection needs twice it
    assert res.controls["elevator"] == pytest.approx(2 * nominal.controls["elevator"], rel=1e-6)


def test_held_effector_by_motion(f16_tables):
    """A motion may hold an effector (rudder at 0) and regulate one fewer variable."""
    mot = SteadyMotion(502.0, {"gamma": 0.0, "psi_dot": 0.0}, fixed={"rudder": 0.0})
    res = trim(f16_tables, mot)
    assert res.converged and res.held == ("rudder",)
    assert abs(res.outputs["beta"]) < 1e-9  # symmetric aircraft: no sideslip needed
