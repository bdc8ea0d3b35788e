"""Back-calculation anti-windup on the command the actuators can follow (position and rate).

The GTM's surfaces have first-order actuators ``a' = clamp((clamp(u) - a) / tau, -R, R)``
(rudder and elevator: tau = 0.0318 s, R = 300 deg/s): such an actuator moves as it would under
the command ``u`` clamped to ``[a - R tau, a + R tau]``, so that band (within the position
limits) is what the back-calculation compares the command with by default, resetting at the
actuator's own time constant ``tau``. Reference here: the
formula evaluated with NumPy from the loop's own outputs (commands, errors), the schedule's
``Ki`` and the model's effector data, not from the CasADi expression under test.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from upsetlab.control import closed_loop


def _state_with_lagging_rudder(loop):
    """A simulation state near the 100 ft/s equilibrium with the rudder actuator 20 deg from
    where the law commands it (so the rate limit, not the position limit, binds)."""
    x = loop.sim_state(loop.equilibrium({"V": 100.0}))
    s = loop.sim
    x = x.copy()
    x[s.index_x["r"]] += 0.05  # rad/s: moves the rudder command by Kx_r r (about 11 deg)
    x[s.index_x["rudder_actuator"]] -= np.radians(20.0)
    x[s.index_x["elevator_actuator"]] += np.radians(1.0)  # inside its band: no correction
    return x


def test_back_calculation_uses_the_rate_limited_band(gtm, stuck_regulator, stuck_loop):
    reg = stuck_regulator
    assert reg.antiwindup["saturation"] == "rate"  # the design's default
    s = stuck_loop.sim
    x = _state_with_lagging_rudder(stuck_loop)
    zr = reg.reference_vector({"V": 100.0})
    p = s.param_vector()
    f = s.jacobians(x, zr, p)[0]
    y = dict(zip(s.outputs, s.output_vector(x, zr, p).tolist(), strict=True))
    xidot = np.array([f[s.index_x[n]] for n in stuck_loop.integrator_names])
    # reference: xi' = e + Ki^-1 T^-1 (sat(u) - u), sat the realizable command, T the
    # actuator's time constant for a rate-limited surface, T_t for thrust (no actuator state)
    eff = {e.name: e for e in gtm.spec.effectors}
    u = np.array([y[f"{n}_cmd"] for n in reg.free])
    tt = reg.antiwindup["time_constant"]
    sat, tts = [], []
    for n, un in zip(reg.free, u, strict=True):
        lo, hi = reg.limits[n]
        v = min(max(un, lo), hi)
        key = f"{n}_actuator"
        if key in s.index_x and eff[n].rate_limit is not None:
            a = x[s.index_x[key]]
            band = eff[n].rate_limit * eff[n].time_constant
            v = min(max(v, a - band), a + band)
            tts.append(eff[n].time_constant)  # reset at the actuator's own speed
        else:
            tts.append(tt)
        sat.append(v)
    sat = np.array(sat)
    assert tts == [tt, eff["elevator"].time_constant, eff["rudder"].time_constant]
    e = np.array([y[f"e_{k}"] for k in reg.regulated])
    Ki = reg.scheduled(100.0)["Ki"]
    want = e + np.linalg.solve(Ki, (sat - u) / np.array(tts))
    # the case binds the rudder's rate band only: 9.5 deg of band against 20 deg of lag
    j = reg.free.index("rudder")
    assert abs(sat[j] - u[j]) > np.radians(5.0)
    assert np.all(np.abs(np.delete(sat - u, j)) < 1e-12)
    # 1e-9: the same arithmetic in CasADi and NumPy (solve of a 3x3 with cond(Ki) ~ 1e3)
    np.testing.assert_allclose(xidot, want, rtol=1e-9, atol=1e-12)

    # position-only back-calculation (stored regulators without the entry) sees no
    # saturation here: the integrators integrate the error alone
    pos = closed_loop(gtm, dataclasses.replace(
        reg, antiwindup={"method": "back-calculation", "time_constant": tt}))  # fmt: skip
    fp = pos.sim.jacobians(x, zr, p)[0]
    xidot_pos = np.array([fp[pos.sim.index_x[n]] for n in pos.integrator_names])
    np.testing.assert_allclose(xidot_pos, e, rtol=0, atol=1e-13)


def test_small_signals_do_not_see_the_rate_band(gtm, stuck_regulator, stuck_loop):
    """At the equilibrium no band binds: the linearized simulation loops of both modes are
    the same (so margins and eigenvalues do not depend on the anti-windup)."""
    reg = stuck_regulator
    pos = closed_loop(gtm, dataclasses.replace(
        reg, antiwindup={"method": "back-calculation", "time_constant": 0.3}))  # fmt: skip
    x = stuck_loop.sim_state(stuck_loop.equilibrium({"V": 100.0}))
    zr = reg.reference_vector({"V": 100.0})
    p = stuck_loop.sim.param_vector()
    A1 = stuck_loop.sim.jacobians(x, zr, p)[1]
    A2 = pos.sim.jacobians(x, zr, p)[1]
    np.testing.assert_array_equal(A1, A2)  # exact: the same expression where no clamp binds


def test_antiwindup_saturation_is_checked(gtm):
    from control_cases import REG3, STUCK

    from upsetlab.control import Failure, design_regulator
    from upsetlab.errors import InputError

    with pytest.raises(InputError, match="antiwindup_saturation: 'speed'"):
        design_regulator(gtm, REG3, ("V", [100.0]), failure=Failure(stuck=STUCK),
                         antiwindup_saturation="speed")  # fmt: skip
