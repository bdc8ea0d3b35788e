"""Every steady-motion kind trims on both aircraft, and a 1 s simulation stays at the trim."""

from __future__ import annotations

import math

import numpy as np
import pytest

from upsetlab.analysis import climb, level, sideslip, trim, turn
from upsetlab.analysis.trim import sim_params_at
from upsetlab.sim import simulate

SPEEDS = {"f16-tables": 502.0, "gtm-tables": 100.0}


def _motions(V):
    return {
        "level": level(V),
        "climb": climb(V, 0.05),
        "descent": climb(V, -0.05, altitude=1000.0),
        "turn_rate": turn(V, 0.1),
        "turn_bank": turn(V, bank=0.5),
        "turn_ball_centred": turn(V, 0.1, coordination="n_y"),
        "climbing_turn": turn(V, 0.1, gamma=0.03),
        "sideslip": sideslip(V, 0.05),
    }


@pytest.fixture(params=sorted(SPEEDS))
def model(request):
    from upsetlab.catalog import load_model
    from upsetlab.reference import require_refdata

    require_refdata()
    return load_model(request.param)


KINDS = sorted(_motions(100.0))


def _steady_rk4(model, res, duration=1.0, dt=0.01):
    """RK4 of the nine-state steady system (altitude frozen) from the trim."""
    sysm = model.steady
    x = res.x.copy()
    traj = [x.copy()]
    for _ in range(int(round(duration / dt))):
        k1 = sysm.f(x, res.u, res.p)
        k2 = sysm.f(x + 0.5 * dt * k1, res.u, res.p)
        k3 = sysm.f(x + 0.5 * dt * k2, res.u, res.p)
        k4 = sysm.f(x + dt * k3, res.u, res.p)
        x = x + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        traj.append(x.copy())
    return np.array(traj)


@pytest.mark.parametrize("kind", KINDS)
def test_motion_trims_and_holds(model, kind):
    V = SPEEDS[model.name.replace("_", "-")]
    motion = _motions(V)[kind]
    res = trim(model, motion)
    assert res.converged, res.message
    assert res.residual < 1e-10  # the convergence criterion (scaled residual)
    for name, (target, value) in res.regulated.items():
        # regulated outputs to the same 1e-10 (scaled: speeds by V, rates by g/V)
        scale = V if name == "V" else (32.174 / V if name == "psi_dot" else 1.0)
        assert abs(value - target) < 1e-10 * scale
    sm = model.sim
    x0 = res.sim_state()
    ps = sim_params_at(model, res.p)
    controls = dict(zip(model.controls, res.u.tolist(), strict=True))
    sim = simulate(model, x0, controls, 1.0, dt=0.01,
                   params=dict(zip(sm.params, ps.tolist(), strict=True)))  # fmt: skip
    t = sim.time
    climbing = abs(res.outputs["climb_rate"]) > 1e-6
    dev = {n: np.max(np.abs(sim[n] - x0[sm.index_x[n]]))
           for n in ("phi", "theta", "p", "q", "r", "u", "v", "w")}  # fmt: skip
    dev["psi"] = np.max(np.abs(sim["psi"] - (x0[sm.index_x["psi"]] + res.outputs["psi_dot"] * t)))
    dev["h"] = np.max(np.abs(sim["h"] - (x0[sm.index_x["h"]] + res.outputs["climb_rate"] * t)))
    for a in model.equations.aux_states:
        dev[a] = np.max(np.abs(sim[a] - x0[sm.index_x[a]]))
    if not climbing:
        # 1e-4 in natural units (rad, rad/s, ft/s, ft, engine/actuator units) over 1 s, the
        # acceptance bound; a true equilibrium drifts only by rounding (~1e-12 here)
        assert max(dev.values()) < 1e-4, dev
    else:
        # climbing through the atmosphere the density changes (~3e-5 per ft), so the
        # simulation leaves the trim by O(1e-2) ft/s in 1 s: that is physics, not a trim error.
        # The steady system (altitude frozen) must hold the trim to 1e-4 instead ...
        X = _steady_rk4(model, res)
        st = model.steady
        keep = [st.index_x[n] for n in ("phi", "theta", "p", "q", "r", "u", "v", "w")]
        assert np.max(np.abs(X[:, keep] - res.x[keep])) < 1e-4
        # ... and the full simulation stays within the density-gradient effect, and in the
        # attitude and rates (which it hardly touches in 1 s) within 1e-4
        assert max(dev[n] for n in ("u", "v", "w")) < 5e-2
        assert max(dev[n] for n in ("phi", "theta", "psi", "p", "q", "r")) < 1e-4


def test_turn_kinematics(model):
    """A coordinated level turn: bank from tan(phi) ~ V psi_dot / g, beta = 0, gamma = 0."""
    V = SPEEDS[model.name.replace("_", "-")]
    res = trim(model, turn(V, 0.1))
    assert res.converged
    phi_kin = math.atan(V * 0.1 / 32.174)
    # the coordinated-turn bank angle is exact for beta = 0, alpha small: within 2 deg
    assert res.state["phi"] == pytest.approx(phi_kin, abs=math.radians(2.0))
    assert abs(res.outputs["beta"]) < 1e-10
    assert res.outputs["n_z"] > 1.0  # pulling g in a turn


def test_bank_and_turn_rate_forms_agree(model):
    """turn(bank=phi) and turn(turn_rate=psi_dot of that trim) are the same trim."""
    V = SPEEDS[model.name.replace("_", "-")]
    a = trim(model, turn(V, bank=0.4))
    b = trim(model, turn(V, a.outputs["psi_dot"]))
    assert a.converged and b.converged
    # one equilibrium, two parametrizations: equal to Newton's tolerance
    np.testing.assert_allclose(a.y, b.y, rtol=1e-8, atol=1e-9)
