"""GTM structural damage (DesignSim ``dC6_damage``): increments, trims, continuation in the
damage fraction.

Reference for the increments: the MAT file read directly (``gtm_raw``) and combined as the
DesignSim "Dynamic Derivatives / Damaged Case" block does (see ``gtm_damage_cases``): at
breakpoints of every grid involved the spec must give exactly ``bas + (ddscale - 1) * dC3 +
ddinc_CY * rate - lost surfaces``. The damaged trims have no published reference; they are
checked as equilibria by the independent NumPy evaluation of the same equations, and their
numbers are regression values of this model (measured, stated in the report).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from refdata_helpers import deg

from upsetlab.analysis import level, trim
from upsetlab.analysis.motions import SteadyMotion
from upsetlab.bifurcation.trim_branch import continue_trim
from upsetlab.model.backend import NUMPY
from upsetlab.model.spec import FLIGHT_INPUTS
from upsetlab.reference import gtm_raw

SIX = ("CX", "CY", "CZ", "Cl", "Cm", "Cn")
CASES = (
    "rudder", "vertical_tail", "left_outboard_flap", "left_wingtip", "left_elevator",
    "left_stabilizer",
)  # fmt: skip


def increment(spec, case: str, c: str, **inputs: float) -> float:
    """Sum of damage case ``case``'s components of coefficient ``c`` (NumPy backend)."""
    env = {n: np.asarray(0.0) for n in FLIGHT_INPUTS}
    env["airspeed"] = np.asarray(1.0)
    for e in spec.effectors:
        env[e.name] = np.asarray(0.0)
    env.update({k: np.asarray(float(v)) for k, v in inputs.items()})
    comps = spec.damage_case(case).coefficients.get(c, [])
    return float(sum(float(comp.evaluate(NUMPY, env)) for comp in comps))


def _i(axis, value) -> int:
    (idx,) = np.flatnonzero(np.isclose(np.asarray(axis, dtype=float), value))
    return int(idx)


@pytest.fixture(scope="module")
def raw(gtm_tables):
    return gtm_raw()


def test_six_cases_are_parameters_of_both_systems(gtm_tables):
    spec = gtm_tables.spec
    assert [c.name for c in spec.damage] == list(CASES)
    for s in (gtm_tables.steady, gtm_tables.sim):
        for c in CASES:
            assert s.nominal[s.index_p[f"damage.{c}"]] == 0.0  # intact by default
    assert "Vertical Tail Off (DesignSim dC6_damage case 2)" in spec.damage[1].description


@pytest.mark.parametrize("case_index", range(6))
def test_static_increment_is_bas_at_breakpoints(gtm_tables, raw, case_index):
    spec, d = gtm_tables.spec, raw["dC6_damage"]
    case = CASES[case_index]
    for a, b in ((10.0, 4.0), (-2.0, -12.0), (35.0, 20.0), (20.0, 0.0)):
        ia, ib = _i(d.bas.alpha, a), _i(d.bas.beta, b)
        for k, c in enumerate(SIX):
            got = increment(spec, case, c, alpha=deg(a), beta=deg(b))
            # surfaces at 0, rates 0: only bas (rounding of the interpolation weights)
            assert got == pytest.approx(d.bas.data[ia, ib, case_index, k], abs=1e-12), (c, a, b)
    # clamped beyond the grid (DesignSim's lookup clamps): beta 30 deg gives the 20 deg value
    got = increment(spec, case, "Cn", alpha=deg(10.0), beta=deg(30.0))
    want = d.bas.data[_i(d.bas.alpha, 10.0), _i(d.bas.beta, 20.0), case_index, 5]
    assert got == pytest.approx(want, abs=1e-12)


def test_rate_terms_follow_designsim(gtm_tables, raw):
    spec, d = gtm_tables.spec, raw["dC6_damage"]
    a = 10.0  # a breakpoint of ddscale, ddinc and dC3_p/q/r
    # left stabilizer, pitch rate: (ddscale_q - 1) * (dC3_q(q) - dC3_q(0)) on Cm, CZ, CX
    k = CASES.index("left_stabilizer")
    q_tab = raw["dC3_q"]
    iq, iq0 = _i(q_tab.qhat, 0.0025), _i(q_tab.qhat, 0.0)
    bas = d.bas.data[_i(d.bas.alpha, a), _i(d.bas.beta, 0.0), k]
    for j, c in enumerate(("CX", "CZ", "Cm")):
        dc3 = q_tab.data[_i(q_tab.alpha, a), iq, j] - q_tab.data[_i(q_tab.alpha, a), iq0, j]
        s = d.ddscale.data[_i(d.ddscale.alpha, a), k, 1, SIX.index(c)]
        # the stabilizer takes two elevator segments with it; at elevator 0 they give 0
        want = bas[SIX.index(c)] + (s - 1.0) * dc3
        got = increment(spec, "left_stabilizer", c, alpha=deg(a), q_hat=0.0025)
        assert got == pytest.approx(want, abs=1e-12), c
    assert d.ddscale.data[_i(d.ddscale.alpha, a), k, 1, 4] < 1.0  # Cm_q really reduced
    # vertical tail, yaw rate: Cn scaled by ddscale_r and CY += ddinc_CY,r * r_hat
    k = CASES.index("vertical_tail")
    r_tab = raw["dC3_r"]
    ir, ir0 = _i(r_tab.rhat, 0.028), _i(r_tab.rhat, 0.0)
    ia_r = _i(r_tab.alpha, a)
    bas = d.bas.data[_i(d.bas.alpha, a), _i(d.bas.beta, 0.0), k]
    s_n = d.ddscale.data[_i(d.ddscale.alpha, a), k, 2, 5]
    dcn = r_tab.data[ia_r, ir, 2] - r_tab.data[ia_r, ir0, 2]
    got = increment(spec, "vertical_tail", "Cn", alpha=deg(a), r_hat=0.028)
    assert got == pytest.approx(bas[5] + (s_n - 1.0) * dcn, abs=1e-12)
    s_y = d.ddscale.data[_i(d.ddscale.alpha, a), k, 2, 1]
    dcy = r_tab.data[ia_r, ir, 0] - r_tab.data[ia_r, ir0, 0]
    inc = d.ddinc.data[_i(d.ddinc.alpha, a), k, 2, 1]
    assert inc < -0.5  # the fin's side-force derivative removed
    got = increment(spec, "vertical_tail", "CY", alpha=deg(a), r_hat=0.028)
    assert got == pytest.approx(bas[1] + (s_y - 1.0) * dcy + inc * 0.028, abs=1e-12)


def test_lost_surfaces(gtm_tables):
    spec = gtm_tables.spec
    x = dict(alpha=deg(6.0), beta=deg(2.0))

    def base(c, **u):
        total = 0.0
        env = {n: np.asarray(0.0) for n in FLIGHT_INPUTS} | {"airspeed": np.asarray(1.0)}
        env |= {e.name: np.asarray(0.0) for e in spec.effectors}
        env |= {k: np.asarray(v) for k, v in {**x, **u}.items()}
        for comp in spec.aerodynamics.coefficients[c]:
            total += float(comp.evaluate(NUMPY, env))
        return total

    for c in SIX:
        # rudder off: the rudder's whole effect removed at fraction 1
        d_rud = base(c, rudder=deg(-20)) - base(c)
        d_inc = increment(spec, "rudder", c, **x, rudder=deg(-20)) - increment(
            spec, "rudder", c, **x
        )
        assert d_inc == pytest.approx(-d_rud, abs=1e-12)
    for c in ("CX", "CZ", "Cm"):
        # left elevator off: two of the four segments (each 0.25 of dC3_ele)
        d_el = base(c, elevator=deg(-10)) - base(c)
        d_inc = increment(spec, "left_elevator", c, **x, elevator=deg(-10)) - increment(
            spec, "left_elevator", c, **x
        )
        assert d_inc == pytest.approx(-0.5 * d_el, abs=1e-12)
    # left wingtip off: only the right aileron remains, its dC6_ail entry (the raw table)
    ail = gtm_raw()["dC6_ail"]
    ia, ib = _i(ail.alpha, 6.0), _i(ail.beta, 2.0)
    for k, c in enumerate(SIX):
        both = base(c, aileron=deg(10)) - base(c)
        inc = increment(spec, "left_wingtip", c, **x, aileron=deg(10)) - increment(
            spec, "left_wingtip", c, **x
        )
        right = ail.data[ia, ib, _i(ail.ail, 10.0), k] - ail.data[ia, ib, _i(ail.ail, 0.0), k]
        assert both + inc == pytest.approx(right, abs=1e-12), c


# (case, regulated set, held/stuck effectors) -> (bank deg, sideslip deg, alpha deg, aileron deg,
#  rudder deg, elevator deg, thrust lbf), measured with this model at 100 ft/s, sea level
TRIMS = {
    "rudder": ("lost", None, (-0.007, 0.068, 9.794, -1.573, 0.0, -2.263, 6.2313)),
    "vertical_tail": ("lost", None, (-0.114, -0.083, 9.675, -1.271, 0.0, -1.742, 5.6454)),
    "left_outboard_flap": ("beta", None, (0.044, 0.0, 10.432, -15.970, -0.599, -1.738, 6.0092)),
    "left_wingtip": ("lost", -20.0, (-5.550, -7.701, 11.036, -20.0, -8.835, -1.811, 7.9116)),
    "left_elevator": ("beta", None, (0.035, 0.0, 9.276, -1.227, -0.533, -5.018, 7.9460)),
    "left_stabilizer": ("beta", None, (-0.022, 0.0, 9.794, -3.339, -0.165, -3.686, 5.8103)),
}


@pytest.mark.parametrize("case", CASES)
def test_each_case_trims_at_100_fts(gtm_tables, case):
    mode, aileron_held, want = TRIMS[case]
    params = {f"damage.{case}": 1.0}
    if mode == "beta":  # rudder works: V, gamma, psi_dot, beta = 0 with all four effectors
        res = trim(gtm_tables, level(100.0), params=params)
    else:
        # rudder gone (cases 1-2): held at 0, bank and sideslip free; left wingtip: the right
        # aileron alone cannot balance the roll, so it is held at its -20 deg limit and
        # sideslip (dihedral) with rudder gives the rest
        stuck = {"rudder": 0.0} if aileron_held is None else {"aileron": deg(aileron_held)}
        res = trim(gtm_tables, SteadyMotion(100.0, {"gamma": 0.0, "psi_dot": 0.0}), params=params,
                   stuck=stuck)  # fmt: skip
    assert res.converged, res.message
    assert res.residual < 1e-9
    assert res.within_limits
    got = (
        math.degrees(res.state["phi"]), math.degrees(res.outputs["beta"]),
        math.degrees(res.outputs["alpha"]), math.degrees(res.controls["aileron"]),
        math.degrees(res.controls["rudder"]), math.degrees(res.controls["elevator"]),
        res.controls["thrust"],
    )  # fmt: skip
    # regression values of this model to their printed digits (2e-3 deg, 1e-4 lbf)
    assert got == pytest.approx(want, abs=2e-3)
    # an equilibrium by the independent NumPy evaluation of the same equations (rad/s^2 and
    # ft/s^2; Newton stopped at a scaled residual below 1e-9)
    F = gtm_tables.steady.batch_f(res.x[None, :], res.u[None, :], res.p)[0]
    assert np.max(np.abs(F)) < 1e-7


def test_rudder_is_ineffective_when_the_tail_is_off(gtm_tables):
    s = gtm_tables.steady
    res = trim(gtm_tables, level(100.0))
    rudder_column = {}
    for f in (0.0, 1.0):
        p = s.param_vector({"damage.vertical_tail": f})
        rudder_column[f] = np.max(np.abs(s.jacobians(res.x, res.u, p)[2][:, s.index_u["rudder"]]))
    assert rudder_column[0.0] > 1.0  # intact: r_dot per rad of rudder, measured 14.0
    # tail off: the lost-rudder tables cancel the rudder tables term by term (rounding only)
    assert rudder_column[1.0] < 1e-12


def test_vertical_tail_fraction_continuation(gtm_tables):
    motion = SteadyMotion(100.0, {"gamma": 0.0, "psi_dot": 0.0})
    br = continue_trim(gtm_tables, motion, "damage.vertical_tail", (0.0, 1.0),
                       stuck={"rudder": 0.0})  # fmt: skip
    folds = [sp for sp in br.special_points if sp.kind == "fold"]
    assert len(folds) == 1
    fold = folds[0]
    # loss of directional balance with the rudder held: measured f = 0.6260, sideslip 3.50 deg,
    # bank 2.69 deg, aileron -8.02 deg; diagnosed (Theorem 2.3) as a transmission zero at the
    # origin whose direction is sideslip (v)
    assert fold.mu == pytest.approx(0.626, abs=2e-3)
    assert math.degrees(fold.outputs["beta"]) == pytest.approx(3.50, abs=0.05)
    assert fold.diagnosis["primary"] == "transmission-zero-at-origin"
    assert "v" in fold.diagnosis["summary"]
    # past the fold the branch returns in f with growing sideslip until the aileron leaves its
    # table (+-30 deg) at f = 0.5556: a located table-range stop, not 600 steps
    assert br.stop_reason.startswith("left the range of the tables in aileron (min -30 deg)")
    assert br.mu[-1] == pytest.approx(0.5556, abs=2e-3)
    # a complex pair crosses next to the fold; on the linear tables the Jacobian jumps at the
    # breakpoints, so the engine brackets it (stability-change) rather than locating a Hopf point
    hopf = [sp.mu for sp in br.special_points if sp.kind in ("hopf", "stability-change")]
    assert len(hopf) >= 1 and min(abs(h - 0.626) for h in hopf) < 0.01


def _run(capsys, *args):
    from upsetlab.cli import main

    code = 0
    try:
        main(list(args))
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else 1
    out = capsys.readouterr()
    return code, out.out, out.err


def test_cli_damage(capsys, gtm_tables):
    import json

    code, out, _ = _run(capsys, "trim", "gtm-tables", "--speed", "100", "--damage",
                        "vertical-tail=1", "--stuck", "rudder=0", "--regulate", "V,gamma,psi_dot",
                        "--json")  # fmt: skip
    assert code == 0
    res = json.loads(out)
    # the same trim as the API's (vertical tail off, rudder held at 0): bank -0.114 deg
    assert math.degrees(res["state"]["phi"]) == pytest.approx(-0.114, abs=2e-3)
    assert res["controls"]["thrust"] == pytest.approx(5.6454, abs=1e-4)
    code, out, _ = _run(capsys, "continue", "gtm-tables", "--param", "damage.vertical_tail",
                        "--from", "0", "--to", "1", "--speed", "100", "--stuck", "rudder=0",
                        "--regulate", "V,gamma,psi_dot", "--json")  # fmt: skip
    assert code == 0
    br = json.loads(out)
    folds = [sp for sp in br["special_points"] if sp["kind"] == "fold"]
    assert len(folds) == 1 and folds[0]["mu"] == pytest.approx(0.626, abs=2e-3)
    for bad, needle in (("wing=1", "not a damage case"), ("vertical_tail=2", "outside [0, 1]")):
        code, _, err = _run(capsys, "trim", "gtm-tables", "--speed", "100", "--damage", bad)
        assert code == 2 and needle in err and len(err.strip().splitlines()) == 1
