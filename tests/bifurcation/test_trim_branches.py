"""Continuation of aircraft trims (issue 6): GTM through stall, impaired GTM, F-16."""

from __future__ import annotations

import math

import numpy as np
import pytest

from upsetlab.analysis.motions import SteadyMotion, level
from upsetlab.bifurcation.trim_branch import continue_trim


@pytest.fixture(scope="module")
def gtm():
    from upsetlab.catalog import load_model

    return load_model("gtm")


@pytest.fixture(scope="module")
def gtm_smooth():
    # the stall fold and the two Hopf points these algorithm tests need: the smooth GTM tables
    # (the shipped polynomial gtm, now identified over the whole DesignSim range, has no
    # level-flight fold at 75.8 ft/s - an artifact of the former alpha <= 30 deg fit, issue 9)
    from upsetlab.catalog import load_model
    from upsetlab.reference import require_refdata

    require_refdata()
    return load_model("gtm-tables-smooth")


@pytest.fixture(scope="module")
def f16():
    from upsetlab.catalog import load_model

    return load_model("f16")


@pytest.fixture(scope="module")
def gtm_level(gtm_smooth):
    return {
        m: continue_trim(
            gtm_smooth, level(100.0, 0.0), "V", (40.0, 100.0), method=m, direction=-1
        )  # fmt: skip
        for m in ("arclength", "kwatny-chang")
    }


def residual_on_branch(model, motion, branch, parameter, **kw):
    """Largest scaled residual of F(y, mu) over the branch points (each must be a trim)."""
    from upsetlab.analysis.equilibrium import equilibrium_function

    F, _, eq = equilibrium_function(model, motion, None, parameter, **kw)
    worst = 0.0
    for i in range(len(branch)):
        x = np.array([branch.states[n][i] for n in model.steady.states])
        u = np.array([branch.controls[n][i] for n in model.steady.controls])
        r = np.asarray(F(eq.pack(x, u), branch.mu[i])).ravel()
        worst = max(worst, float(np.max(np.abs(r))))
    return worst


def test_gtm_level_flight_through_stall_and_back(gtm_smooth, gtm_level):
    gtm = gtm_smooth
    br = gtm_level["arclength"]
    folds = [sp for sp in br.special_points if sp.kind == "fold"]
    assert len(folds) >= 1, br.stop_reason
    stall = folds[0]
    # the stall fold: the slowest level-flight trim; the branch turns back to higher speed
    # (located between two branch points, so a little below the slowest computed point)
    assert stall.mu < 95.0
    assert 0.0 <= float(br.mu.min()) - stall.mu < 0.05
    i = int(np.argmin(br.mu))
    # it turned back (on the smooth tables the branch then stops where the elevator leaves
    # its table, 0.05 ft/s above the fold)
    assert br.mu[-1] > br.mu[i]
    # going down the normal branch alpha, theta and thrust increase as the paper describes
    first = slice(0, i + 1)
    assert np.all(np.diff(br.outputs["alpha"][first]) > -1e-9)
    assert br.outputs["thrust"][i] > br.outputs["thrust"][0]
    # every point is a trim: scaled residual of the equilibrium equations
    assert residual_on_branch(gtm, level(100.0, 0.0), br, "V") < 1e-8
    # diagnosis at the fold (Theorem 2.3)
    assert stall.diagnosis is not None and stall.diagnosis["singular"]
    assert stall.diagnosis["kinds"]


def test_paper_method_agrees_with_pseudo_arclength(gtm_smooth, gtm_level):
    gtm = gtm_smooth
    a, k = gtm_level["arclength"], gtm_level["kwatny-chang"]
    fa = [sp for sp in a.special_points if sp.kind == "fold"]
    fk = [sp for sp in k.special_points if sp.kind == "fold"]
    assert fa and fk
    # both locate the fold by Newton on its defining system: 1e-8 agreement is required
    assert fk[0].mu == pytest.approx(fa[0].mu, rel=1e-8)
    for n in ("alpha", "thrust"):
        assert fk[0].outputs[n] == pytest.approx(fa[0].outputs[n], rel=1e-7, abs=1e-9)
    assert fk[0].controls["elevator"] == pytest.approx(fa[0].controls["elevator"], abs=1e-8)
    assert residual_on_branch(gtm, level(100.0, 0.0), k, "V") < 1e-8


def test_limits_are_located_and_flagged(gtm_level):
    br = gtm_level["arclength"]
    for sp in br.special_points:
        if sp.kind == "actuator-limit":
            lo, hi = br.limits[sp.info["effector"]]
            bound = hi if sp.info["bound"] == "max" else lo
            # located on the curve to the event tolerance
            assert sp.controls[sp.info["effector"]] == pytest.approx(bound, abs=1e-6)
    # points beyond a limit are flagged
    for name, (lo, hi) in br.limits.items():
        v = br.controls[name]
        beyond = (v < lo - 1e-9) | (v > hi + 1e-9)
        assert not np.any(beyond & br.within_limits)


def test_branch_json_shape(gtm_level):
    import json

    d = gtm_level["arclength"].to_dict()
    text = json.dumps(d)
    assert set(d) >= {"parameter", "points", "special_points", "stop_reason"}
    p = d["points"][0]
    assert set(p) >= {"state", "controls", "mu", "stable"}
    assert {"kind", "mu", "state", "controls", "diagnosis"} <= set(d["special_points"][1])
    assert "NaN" not in text


def impaired_motion(V=100.0):
    return SteadyMotion(regulate={"V": V, "gamma": 0.0, "psi_dot": 0.0}, altitude=0.0)


def test_impaired_gtm_stuck_aileron_in_speed_and_position(gtm):
    stuck = {"aileron": math.radians(5.0)}
    brv = continue_trim(gtm, impaired_motion(), "V", (40.0, 100.0), stuck=stuck, direction=-1)
    assert len(brv) > 10
    assert residual_on_branch(gtm, impaired_motion(), brv, "V", stuck=stuck) < 1e-8
    # the remaining effectors hold V, gamma, psi_dot: bank and sideslip are what they need
    assert abs(brv.states["phi"][0]) > 1e-3 and abs(brv.outputs["beta"][0]) > 1e-3
    singular = [sp for sp in brv.special_points if sp.kind in ("fold", "branch-point")]
    for sp in singular:
        assert sp.diagnosis and sp.diagnosis["kinds"]
    # continuation in the stuck position from +5 deg towards the aileron limits
    lim = gtm.spec.effector("aileron").max
    brp = continue_trim(
        gtm,
        impaired_motion(),
        "aileron.position",
        (-lim, lim),
        stuck=stuck,
        start=math.radians(5.0),
    )
    assert len(brp) > 10
    assert residual_on_branch(gtm, impaired_motion(), brp, "aileron.position", stuck=stuck) < 1e-8
    # rudder deflection grows with the stuck aileron: the lateral trim is driven by it
    i0 = int(np.argmin(np.abs(brp.mu - math.radians(5.0))))
    i1 = int(np.argmax(np.abs(brp.mu)))
    assert abs(brp.controls["rudder"][i1]) > abs(brp.controls["rudder"][i0])


def test_f16_level_flight_130_to_800(f16):
    m = level(502.0, 0.0)
    br = continue_trim(f16, m, "V", (130.0, 800.0), start=502.0, direction=-1)
    assert br.mu.min() <= 131.0 or any(sp.kind == "fold" for sp in br.special_points)
    assert residual_on_branch(f16, m, br, "V") < 1e-8
    br2 = continue_trim(f16, m, "V", (130.0, 800.0), start=502.0, direction=1)
    assert br2.mu.max() >= 799.0
    # throttle beyond its maximum is flagged, not hidden
    assert "throttle" in br2.limits


def test_f16_elevator_continuation_at_fixed_throttle(f16):
    from upsetlab.analysis.trim import trim

    t0 = trim(f16, level(502.0, 0.0))
    fixed = {"throttle": t0.controls["throttle"], "elevator": t0.controls["elevator"]}
    motion = SteadyMotion(regulate={"beta": 0.0, "phi": 0.0}, fixed=fixed, altitude=0.0)
    # relaxed static stability (xcg 0.35): raising alpha takes trailing-edge-DOWN elevator
    br = continue_trim(
        f16,
        motion,
        "elevator",
        (math.radians(-25.0), math.radians(25.0)),
        start=fixed["elevator"],
        direction=1,
        initial_guess=t0,
    )
    # the branch runs through the stall region (alpha above 20 deg, the flight path steepens)
    assert br.outputs["alpha"].max() > math.radians(20.0)
    assert residual_on_branch(f16, motion, br, "elevator") < 1e-8
    folds = [sp for sp in br.special_points if sp.kind == "fold"]
    assert folds, br.stop_reason
    for sp in br.special_points:
        if sp.kind in ("fold", "branch-point"):
            # throttle and elevator are held: only beta and phi are regulated, so the
            # longitudinal static instability at a fold is a zero mode they do not see
            assert sp.diagnosis["kinds"]


def test_hopf_points_of_the_open_loop_are_located(gtm_smooth):
    """The lightly damped pair crosses the imaginary axis twice on the normal branch."""
    gtm = gtm_smooth
    br = continue_trim(gtm, level(100.0, 0.0), "V", (85.0, 110.0), direction=-1)
    hopf = sorted(sp.mu for sp in br.special_points if sp.kind == "hopf")
    assert len(hopf) == 2
    for mu in hopf:
        # at each located Hopf point A has a pair on the imaginary axis (to Newton accuracy)
        sp = next(s for s in br.special_points if s.kind == "hopf" and s.mu == mu)
        assert sp.converged and sp.info["omega"] > 0.1
        i = int(np.argmin(np.abs(br.mu - mu)))
        w = br.eigenvalues[i]
        pair = w[np.abs(w.imag - sp.info["omega"]) < 0.1]
        # the point of the branch nearest the Hopf point has that pair nearly neutral
        assert pair.size and np.min(np.abs(pair.real)) < 0.02
    # the pair is unstable between the two crossings and stable outside them
    mid = 0.5 * (hopf[0] + hopf[1])
    k = int(np.argmin(np.abs(br.mu - mid)))
    w = br.eigenvalues[k]
    assert np.any((np.abs(w.imag) > 0.1) & (w.real > 0))
