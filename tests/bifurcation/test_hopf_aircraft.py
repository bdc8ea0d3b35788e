"""Hopf points of aircraft trim branches (issue 10): counts, l1, display, simulation.

Properties asserted on any model: every reported Hopf point is located (converged,
omega > 0) with a first Lyapunov coefficient whose sign gives its criticality, and the number
of unstable open-loop eigenvalues differs by two on either side of it; a bracket that could
not be located is a "stability-change", never a "hopf". The numbers of the current shipped
``gtm`` are asserted separately (they change when the model is rebuilt).
"""

from __future__ import annotations

import io

import numpy as np
import pytest

from upsetlab.analysis.equilibrium import UNKNOWN_STATES
from upsetlab.analysis.motions import level, turn
from upsetlab.bifurcation.trim_branch import continue_trim
from upsetlab.stability import count_unstable


@pytest.fixture(scope="module")
def gtm():
    from upsetlab.catalog import load_model

    return load_model("gtm")


def _level(mu):  # the level motion of the branches in V
    return level(mu, 0.0)


@pytest.fixture(scope="module")
def level_branch(gtm):
    return continue_trim(
        gtm, level(100.0, 0.0), "V", (40.0, 100.0), direction=-1, options={"ds_max": 0.05}
    )


# either side of a located Hopf point, in the branch parameter: far below the branch's steps
# (0.05-1.2 ft/s), where other eigenvalue events can share a step with the crossing (near 77
# ft/s a real root crosses and a pair within the same step), and far above the
# point's Newton tolerance
SIDE = 1e-3


def _unstable_at(model, motion, sp, mu):
    """The unstable counts of the open-loop eigenvalues (eight states) of the trim at mu,
    on the branch of the special point ``sp`` (trimmed from it)."""
    from upsetlab.analysis.trim import trim

    tr = trim(model, motion(mu), initial_guess={**sp.state, **sp.controls})
    assert tr.converged, (mu, tr.message)
    assert abs(tr.outputs["alpha"] - sp.outputs["alpha"]) < 1e-3  # the same branch
    return count_unstable(tr.eigenvalues)


def check_hopf_properties(tb, model, motion):
    """The acceptance of issue 10 on one trim branch; returns the Hopf points.

    ``motion(mu)``: the branch's steady motion at parameter value ``mu``.
    """
    hopf = [sp for sp in tb.special_points if sp.kind == "hopf"]
    for sp in hopf:
        assert sp.converged and sp.info["located"]
        assert sp.info["omega"] > 0
        l1 = sp.info["l1"]
        assert l1 is not None and np.isfinite(l1) and l1 != 0
        assert sp.info["criticality"] == ("supercritical" if l1 < 0 else "subcritical")
        # one complex pair crosses: the unstable count changes by two across the point
        below, above = (_unstable_at(model, motion, sp, sp.mu + d) for d in (-SIDE, SIDE))
        assert abs(above[0] - below[0]) == 2, (sp.mu, below, above)
        assert abs(above[1] - below[1]) == 2, (sp.mu, below, above)
    for sp in tb.special_points:
        if sp.kind == "stability-change":
            assert not sp.converged and sp.info["located"] is False
    return hopf


def test_gtm_level_branch_hopf_points(gtm, level_branch):
    hopf = check_hopf_properties(level_branch, gtm, _level)
    # current shipped gtm (stop 22, identified over alpha -5..85 deg): the phugoid-like pair
    # crosses at 97.49 ft/s (omega 0.42, soft) and back at 91.83 ft/s (hard); below, near
    # stall and past the thrust limit (73.11 ft/s), pairs cross at 75.21, 73.28 (omega 1.31),
    # 71.21 (omega 2.34, soft), 64.97 and 61.79 ft/s; measured with ds_max 0.05 (arclength),
    # 8 digits
    mus = sorted(sp.mu for sp in hopf)
    assert mus == pytest.approx([61.786411, 64.971862, 71.214909, 73.279617, 75.209275,
                                 91.827323, 97.492691], abs=1e-5)  # fmt: skip
    by_mu = {round(sp.mu): sp for sp in hopf}
    # l1 from exact CasADi derivatives at the located point: 1e-3 relative covers the point's
    # Newton tolerance propagated through the third derivatives
    l1s = {97: -1.45806e-2, 92: 2.19141e-2, 75: 3.19429e-3, 73: 6.03481e-3, 71: -1.67227e-3,
           65: 4.39122e-2, 62: 7.46907e-2}  # fmt: skip
    for key, l1 in l1s.items():
        assert by_mu[key].info["l1"] == pytest.approx(l1, rel=1e-3), key
    # brackets where the unstable complex count changes by two with the unstable count
    # unchanged are collisions of unstable eigenvalues (pair <-> two real roots, here at
    # 57.8-56.9 and 56.9-56.4 ft/s): never Hopf points
    br = level_branch.branch
    counts = [count_unstable(e) for e in br.eigenvalues]
    for k in range(len(counts) - 1):
        (nu0, nc0), (nu1, nc1) = counts[k], counts[k + 1]
        if nu0 == nu1 and nc0 != nc1:
            lo, hi = sorted((br.mu[k], br.mu[k + 1]))
            assert not [sp for sp in hopf if lo <= sp.mu <= hi], (lo, hi)
    collisions = sum(
        1 for k in range(len(counts) - 1) if counts[k][0] == counts[k + 1][0] != 0
        and counts[k][1] != counts[k + 1][1]
    )  # fmt: skip
    assert collisions >= 2  # the check above is not vacuous on this branch


def test_methods_agree_on_hopf_points(gtm, level_branch):
    """kwatny-chang and nrs locate the same Hopf points with the same l1 (all three
    methods use one detection, on their own points).

    Compared above 73 ft/s (the four points 97.49, 91.83, 75.21, 73.28 ft/s). kwatny-chang
    steps 0.9 ft/s over the stall's bend at 91.8 ft/s: its chord starts fail there, and the
    point is found from the curve point where the pair's real part vanishes. In the step of
    71.5-70.3 ft/s two pairs cross (unstable count 2 -> 4 with one more pair), and near 77
    ft/s a real root and a pair cross in one step: each method leaves its own brackets there.
    """
    ref = {
        round(sp.mu, 4): sp.info["l1"]
        for sp in level_branch.special_points
        if sp.kind == "hopf" and sp.mu > 73.0
    }
    assert len(ref) == 4
    for method in ("kwatny-chang", "nrs"):
        tb = continue_trim(
            gtm, level(100.0, 0.0), "V", (60.0, 100.0), method=method, direction=-1,
            options={"ds_max": 0.05},
        )  # fmt: skip
        assert tb.success, tb.stop_reason
        got = {round(sp.mu, 4): sp.info["l1"] for sp in check_hopf_properties(tb, gtm, _level)
               if sp.mu > 73.0}  # fmt: skip
        assert got.keys() == ref.keys()
        for k in ref:
            assert got[k] == pytest.approx(ref[k], rel=1e-8)  # same point to Newton tolerance


def test_demo_text_and_plot_show_the_difference(level_branch):
    from rich.console import Console

    from upsetlab.viz.plots import plot_branch
    from upsetlab.viz.report import print_branch

    buf = io.StringIO()
    print_branch(level_branch, Console(file=buf, width=400))
    text = buf.getvalue()
    assert "supercritical" in text and "subcritical" in text
    if any(sp.kind == "stability-change" for sp in level_branch.special_points):
        assert "not a located Hopf point" in text
    assert "a complex pair changes stability here" not in text  # the old wording
    fig = plot_branch(level_branch, ["alpha"])
    ax = fig.axes[0]
    hollow = [
        ln for ln in ax.lines if ln.get_marker() == "D" and ln.get_markerfacecolor() == "none"
    ]
    filled = [
        ln for ln in ax.lines if ln.get_marker() == "D" and ln.get_markerfacecolor() != "none"
    ]
    n_hopf = sum(sp.kind == "hopf" for sp in level_branch.special_points)
    n_change = sum(sp.kind == "stability-change" for sp in level_branch.special_points)
    assert len(filled) == n_hopf and len(hollow) == n_change
    labels = [t.get_text() for t in ax.texts]
    assert sum("Hopf (" in s for s in labels) == n_hopf
    import matplotlib.pyplot as plt

    plt.close(fig)


def test_gtm_tables_hopf_properties(gtm_tables):
    """On the table model the eigenvalues jump at breakpoints: brackets that cannot be
    located are stability-changes; any located Hopf point satisfies the properties."""
    tb = continue_trim(
        gtm_tables, level(100.0, 0.0), "V", (60.0, 100.0), direction=-1,
        options={"ds_max": 0.05, "max_steps": 200},
    )  # fmt: skip
    check_hopf_properties(tb, gtm_tables, _level)


def test_subcritical_hopf_in_simulation(gtm):
    """A subcritical Hopf point of a level turn (psi_dot = -0.05 rad/s, every other mode
    stable): at the Hopf speed, the sim at fixed controls from the trim perturbed along the
    critical eigenvector grows in amplitude (no small cycle: divergence), at the rate the
    normal form predicts, d ln r / dt = beta + omega l1 r^2 with beta = 0.

    The level-flight Hopf points cannot be checked this way: the spiral mode is unstable
    there, and it takes over within a minute. The sim has altitude as a state (the density
    gradient gives a small beta_eff the steady model does not have), so both beta_eff and
    the slope are fitted: the slope matches omega l1 to 25 % (higher-order terms at r of
    0.3-0.7 and the altitude coupling; measured 7.4 % below, beta_eff 3.8e-5 1/s).
    """
    from upsetlab.analysis.trim import trim
    from upsetlab.sim.simulate import simulate

    # shipped gtm (stop 22): on the turn at psi_dot = -0.05 rad/s a pair crosses at 100.52
    # (hard: omega 0.387, l1 = +6.62e-3) and back at 102.55 ft/s, with every other mode stable
    # at both; between them the trim is stable. (The turns' hard points below 98 ft/s have an
    # unstable real, spiral-like root, as level flight does.)
    tb = continue_trim(gtm, turn(101.0, -0.05), "V", (100.0, 101.8), direction=-1,
                       options={"ds_max": 0.05})  # fmt: skip
    (h,) = check_hopf_properties(tb, gtm, lambda mu: turn(mu, -0.05))
    assert h.info["criticality"] == "subcritical"
    om, l1 = h.info["omega"], h.info["l1"]
    s = gtm.steady
    keep = [s.index_x[n] for n in UNKNOWN_STATES]
    tr = trim(gtm, turn(h.mu, -0.05))
    _, A, _ = s.jacobians(tr.x, tr.u, tr.p)
    w, Q = np.linalg.eig(A[np.ix_(keep, keep)])
    assert count_unstable(w) == (0, 0)  # at the Hopf point: the pair is neutral, rest stable
    k = int(np.argmin(np.abs(w - 1j * om)))
    q = Q[:, k] / np.linalg.norm(Q[:, k])
    iu = UNKNOWN_STATES.index("u")
    period = 2 * np.pi / om
    rows = []
    # omega l1 = 2.6e-3: from r0 = 1 the normal form blows up within 200 s; from r0 = 0.3
    # and 0.45 it predicts r 0.35 and 0.73 at 600 s
    for r0 in (0.3, 0.45):
        x0 = tr.sim_state().copy()
        for i, n in enumerate(UNKNOWN_STATES):
            x0[gtm.sim.index_x[n]] += 2 * r0 * np.real(q)[i]  # x = z q + conj(z q), |z| = r0
        res = simulate(gtm, x0, dict(tr.controls), 600.0, dt=0.05, stop_at_ground=False)
        assert res.success
        du = res.states["u"] - tr.x[s.index_x["u"]]
        t = res.time
        env = []
        for a in np.arange(0.0, t[-1] - period, period):
            m = (t >= a) & (t < a + period)
            env.append((a + period / 2, 0.5 * np.ptp(du[m]) / (2 * abs(q[iu]))))
        env = np.array(env)
        assert env[-1, 1] > 1.1 * env[0, 1]  # grows: no small stable cycle around the trim
        rate = np.diff(np.log(env[:, 1])) / np.diff(env[:, 0])
        rmid = 0.5 * (env[1:, 1] + env[:-1, 1])
        rows += list(zip(rmid**2, rate, strict=True))
    data = np.array(rows)
    slope, beta_eff = np.polyfit(data[:, 0], data[:, 1], 1)
    assert slope > 0
    assert slope / om == pytest.approx(l1, rel=0.25)
    assert abs(beta_eff) < 5e-4  # the sim's own small offset (altitude coupling)
