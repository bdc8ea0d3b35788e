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
# (0.05-0.5 ft/s), where other eigenvalue events can share a step with the crossing (at 77.24
# ft/s a real root crosses and meets another within the same step), and far above the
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
    # current shipped gtm (identified over alpha -5..85 deg): the phugoid-like pair crosses at
    # 92.77 ft/s (omega 0.48, hard), two pairs at 77.24 and 73.09 (hard) and 57.96 ft/s (soft);
    # measured with ds_max 0.05 (arclength), 8 digits
    mus = sorted(sp.mu for sp in hopf)
    assert mus == pytest.approx([57.957948, 73.090241, 77.239642, 92.769113], abs=1e-5)
    by_mu = {round(sp.mu): sp for sp in hopf}
    # l1 from exact CasADi derivatives at the located point: 1e-3 relative covers the point's
    # Newton tolerance propagated through the third derivatives
    assert by_mu[93].info["l1"] == pytest.approx(2.7537e-4, rel=1e-3)
    assert by_mu[77].info["l1"] == pytest.approx(6.1186e-3, rel=1e-3)
    assert by_mu[73].info["l1"] == pytest.approx(7.0357e-3, rel=1e-3)
    assert by_mu[58].info["l1"] == pytest.approx(-1.2374e-3, rel=1e-3)
    # brackets where the unstable complex count changes by two with the unstable count
    # unchanged are collisions of unstable eigenvalues (pair <-> two real roots, here at
    # 56.8-55.7, 53.6-52.7, 49.8-49.1 and 47.9-47.5 ft/s): never Hopf points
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

    Compared on 60-100 ft/s: below, towards the elevator's identified box (end at 45.6 ft/s),
    nrs stops with a failed corrector and, with its own larger steps there, leaves the 73.09
    bracket unlocated (a stability-change) on the 40-100 range.
    """
    ref = {
        round(sp.mu, 4): sp.info["l1"]
        for sp in level_branch.special_points
        if sp.kind == "hopf" and sp.mu > 60.0
    }
    assert len(ref) == 3
    for method in ("kwatny-chang", "nrs"):
        tb = continue_trim(
            gtm, level(100.0, 0.0), "V", (60.0, 100.0), method=method, direction=-1,
            options={"ds_max": 0.05},
        )  # fmt: skip
        assert tb.success, tb.stop_reason
        got = {round(sp.mu, 4): sp.info["l1"] for sp in check_hopf_properties(tb, gtm, _level)}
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
    """A subcritical Hopf point of a level turn (psi_dot = -0.1 rad/s, every other mode
    stable): at the Hopf speed, the sim at fixed controls from the trim perturbed along the
    critical eigenvector grows in amplitude (no small cycle: divergence), at the rate the
    normal form predicts, d ln r / dt = beta + omega l1 r^2 with beta = 0.

    The level-flight Hopf points cannot be checked this way: the spiral mode is unstable
    there, and it takes over within a minute. The sim has altitude as a state (the density
    gradient gives a small beta_eff the steady model does not have), so both beta_eff and
    the slope are fitted: the slope matches omega l1 to 25 % (higher-order terms at r of
    1.5-8 and the altitude coupling; measured 8 %).
    """
    from upsetlab.analysis.trim import trim
    from upsetlab.sim.simulate import simulate

    # shipped gtm: one Hopf point on 100-120 ft/s, 109.04 ft/s, omega 0.363, l1 = +2.09e-4;
    # the turn's other subcritical points (psi_dot -0.1..-0.2 rad/s, below 98 ft/s) have an
    # unstable real (spiral-like) root, as level flight does
    tb = continue_trim(gtm, turn(105.0, -0.1), "V", (100.0, 120.0), options={"ds_max": 0.05})
    (h,) = check_hopf_properties(tb, gtm, lambda mu: turn(mu, -0.1))
    assert h.info["criticality"] == "subcritical"
    om, l1 = h.info["omega"], h.info["l1"]
    s = gtm.steady
    keep = [s.index_x[n] for n in UNKNOWN_STATES]
    tr = trim(gtm, turn(h.mu, -0.1))
    _, A, _ = s.jacobians(tr.x, tr.u, tr.p)
    w, Q = np.linalg.eig(A[np.ix_(keep, keep)])
    assert count_unstable(w) == (0, 0)  # at the Hopf point: the pair is neutral, rest stable
    k = int(np.argmin(np.abs(w - 1j * om)))
    q = Q[:, k] / np.linalg.norm(Q[:, k])
    iu = UNKNOWN_STATES.index("u")
    period = 2 * np.pi / om
    rows = []
    for r0 in (1.5, 3.0):  # from r0 = 4 the sim leaves this cycle's basin within 600 s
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
