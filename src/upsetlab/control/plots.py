"""Figures of regulators and closed loops: gains and eigenvalues along the schedule, branches."""

from __future__ import annotations

import numpy as np


def plot_schedule(regulator, report=None, *, path=None):
    """Gain norms, conditioning of J and closed-loop eigenvalues along the schedule."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    w = regulator.w
    ww = np.linspace(w[0], w[-1], 200)
    ax = axes[0]
    kx = np.array([regulator.scheduled(v)["Kx"] for v in ww])
    ki = np.array([regulator.scheduled(v)["Ki"] for v in ww])
    for i, n in enumerate(regulator.free):
        ax.semilogy(ww, np.linalg.norm(np.concatenate([kx[:, i, :], ki[:, i, :]], axis=1),
                                       axis=1), lw=1.2, label=f"|K| row {n}")  # fmt: skip
    kd = np.concatenate([regulator.Kx, regulator.Ki], axis=2)
    for i in range(len(regulator.free)):
        ax.semilogy(w, np.linalg.norm(kd[:, i, :], axis=1), "k.", ms=5)
    ax.legend(fontsize=7)
    ax.set_xlabel(regulator.schedule_variable)
    ax.set_ylabel("gain row norm (internal units)")
    ax.set_title("gains: spline (lines), design points (dots)")
    ax = axes[1]
    ax.semilogy(w, [p["cond_J"] for p in regulator.points], "o-")
    ax.set_xlabel(regulator.schedule_variable)
    ax.set_ylabel("cond(J) scaled")
    ax.set_title("conditioning of J = [A B; C D]")
    ax = axes[2]
    if report is not None:
        for v, ev in zip(report.values, report.eigenvalues, strict=True):
            if ev.size:
                ax.scatter(ev.real, ev.imag, s=8, c=[[0.1, 0.3, 0.8, 0.3 + 0.7 * (v - w[0]) /
                           max(w[-1] - w[0], 1e-12)]])  # fmt: skip
    ax.axvline(0.0, color="k", lw=0.8)
    ax.set_xlabel("Re")
    ax.set_ylabel("Im")
    ax.set_title("closed-loop eigenvalues (darker: larger w)")
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=110)
    return fig


def plot_closed_loop_branch(branch, open_loop=None, *, path=None, variable="theta"):
    """A closed-loop branch: a state, the slowest eigenvalue and det ratio against mu."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    mu = branch.mu
    st = branch.stable
    ax = axes[0]
    v = branch.states[variable]
    ax.plot(mu, np.where(st, v, np.nan), "b-", label="closed loop, stable")
    ax.plot(mu, np.where(~st, v, np.nan), "r--", label="closed loop, unstable")
    if open_loop is not None:
        ax.plot(open_loop.mu, open_loop.states[variable], "k:", lw=2, label="open-loop trims")
    for sp in branch.special_points:
        if sp["kind"] in ("fold", "hopf", "saturation"):
            ax.plot(sp["mu"], sp["state"][variable], "ks" if sp["kind"] == "fold" else "k^")
            ax.annotate(sp["kind"] + (f" {sp['info'].get('effector', '')}" if sp["info"] else ""),
                        (sp["mu"], sp["state"][variable]), fontsize=7)  # fmt: skip
    ax.set_xlabel(branch.parameter)
    ax.set_ylabel(variable)
    ax.legend(fontsize=7)
    ax = axes[1]
    ax.plot(mu, branch.slowest.real, ".", ms=3)
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xlabel(branch.parameter)
    ax.set_ylabel("slowest closed-loop eigenvalue (Re)")
    ax = axes[2]
    ax.plot(mu, branch.det_ratio - 1.0, ".", ms=3)
    ax.set_xlabel(branch.parameter)
    ax.set_ylabel("det A_cl / (det J det Ki) - 1")
    ax.ticklabel_format(axis="y", style="sci", scilimits=(0, 0))
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=110)
    return fig
