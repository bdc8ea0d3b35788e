"""Static plots (matplotlib): trim branches against their parameter, envelopes.

Stable points are drawn solid, unstable ones dashed; points where an effector is beyond its
limit are drawn faint; special points are marked and labelled (located points filled, brackets
that could not be located hollow; Hopf points labelled with their criticality); effector limits
are shaded.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

_MARKERS = {
    "fold": ("o", "tab:red"),
    "branch-point": ("s", "tab:purple"),
    "hopf": ("D", "tab:orange"),
    "stability-change": ("D", "tab:gray"),
    "actuator-limit": ("v", "tab:brown"),
    "validity-limit": ("|", "tab:gray"),
    "event": ("x", "tab:gray"),
    "endpoint": (".", "black"),
}

_DEGREES = {"alpha", "beta", "gamma", "theta", "phi", "psi"}


def _figure(n: int, figsize=None):
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    cols = 1 if n == 1 else 2
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=figsize or (6.4 * cols, 3.6 * rows), squeeze=False)
    return fig, axes.ravel()


def _display(branch, name: str) -> tuple[np.ndarray, str]:
    """Values in display units (degrees for angles and surfaces) and the axis label."""
    v = branch.variable(name)
    unit = ""
    if name in _DEGREES or (name in branch.limits and _is_angle(branch, name)):
        return np.degrees(v), f"{name} (deg)"
    if name == "thrust":
        unit = " (lbf)"
    elif name == "V":
        unit = " (ft/s)"
    return v, name + unit


def _is_angle(branch, name: str) -> bool:
    lo, hi = branch.limits.get(name, (0.0, 0.0))
    return max(abs(lo), abs(hi)) < 2.0 and name not in ("throttle",)


def plot_branch(
    branch,
    variables: Sequence[str] = ("alpha", "elevator"),
    *,
    axes=None,
    path: str | None = None,
    title: str | None = None,
    label_points: bool = True,
):
    """Plot variables of a :class:`~upsetlab.bifurcation.trim_branch.TrimBranch`.

    Parameters
    ----------
    branch
        The branch.
    variables
        Names (states, controls, outputs) to plot, one panel each.
    axes
        Existing axes (one per variable) to draw into.
    path
        Save the figure there (PNG, PDF, SVG by extension).
    title
        Figure title (default: model, motion and parameter).
    label_points
        Annotate the special points (folds, Hopf, limits).

    Returns
    -------
    matplotlib.figure.Figure
    """
    if axes is None:
        fig, axes = _figure(len(variables))
    else:
        fig = axes[0].figure
    mu = branch.mu
    xlabel = branch.parameter + (" (ft/s)" if branch.parameter == "V" else "")
    for ax, name in zip(axes, variables, strict=False):
        v, ylabel = _display(branch, name)
        _segments(ax, mu, v, branch.stable, branch.within_limits)
        if name in branch.limits:
            lo, hi = branch.limits[name]
            k = 180 / math.pi if _is_angle(branch, name) else 1.0
            y0, y1 = ax.get_ylim()
            span = max(y1 - y0, 1e-9)
            ax.axhspan(hi * k, max(hi * k, y1) + span, color="tab:red", alpha=0.08, lw=0)
            ax.axhspan(min(lo * k, y0) - span, lo * k, color="tab:red", alpha=0.08, lw=0)
            ax.set_ylim(y0, y1)
        for sp in branch.special_points:
            if sp.kind == "endpoint":
                continue
            marker, color = _MARKERS.get(sp.kind, ("x", "black"))
            val = _special_value(branch, sp, name)
            if val is None:
                continue
            # located points filled; brackets that could not be located hollow
            ax.plot(
                [sp.mu],
                [val],
                marker=marker,
                color=color,
                mfc=color if sp.converged else "none",
                ms=7,
                ls="none",
                zorder=5,
            )
            if label_points:
                ax.annotate(
                    sp.label(),
                    (sp.mu, val),
                    textcoords="offset points",
                    xytext=(5, 5),
                    fontsize=7,
                    color=color,
                )
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
    for ax in list(axes)[len(variables) :]:
        ax.set_visible(False)
    motion = branch.motion.get("regulate", {})
    fig.suptitle(
        title
        or f"{branch.model}: {', '.join(motion)} regulated, continuation in {branch.parameter}",
        fontsize=10,
    )
    from matplotlib.lines import Line2D

    handles = [
        Line2D([], [], color="C0", ls="-", label="stable"),
        Line2D([], [], color="C0", ls="--", label="unstable"),
        Line2D([], [], color="C0", ls="-", alpha=0.3, label="beyond a limit"),
    ]
    handles += [
        Line2D([], [], marker=m, color=c, ls="none", label=k)
        for k, (m, c) in _MARKERS.items()
        if k != "endpoint" and any(sp.kind == k for sp in branch.special_points)
    ]
    axes[0].legend(handles=handles, fontsize=7, loc="best")
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=120)
    return fig


def _special_value(branch, sp, name: str) -> float | None:
    for d in (sp.controls, sp.state, sp.outputs):
        if name in d:
            v = d[name]
            if name in _DEGREES or (name in branch.limits and _is_angle(branch, name)):
                return math.degrees(v)
            return v
    return None


def _segments(ax, mu, v, stable, within) -> None:
    """Draw consecutive runs with one style each (solid/dashed, faint beyond limits)."""
    n = len(mu)
    if n == 0:
        return
    start = 0
    for i in range(1, n + 1):
        if i == n or stable[i] != stable[start] or within[i] != within[start]:
            seg = slice(start, min(i + 1, n))
            ax.plot(
                mu[seg],
                v[seg],
                color="C0",
                ls="-" if stable[start] else "--",
                alpha=1.0 if within[start] else 0.3,
                lw=1.6,
            )
            start = i


def plot_envelope(envelope, *, ax=None, path: str | None = None, title: str | None = None):
    """Plot a maneuverability envelope: region polygons and boundary curves by kind.

    Parameters
    ----------
    envelope
        An envelope result (:func:`upsetlab.bifurcation.envelope.envelope`).
    ax
        Existing axes to draw into.
    path
        Save the figure there (format by extension).
    title
        Figure title.
    """
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 5)) if ax is None else (ax.figure, ax)
    colors = {
        "fold": "tab:red",
        "actuator-limit": "tab:brown",
        "stability": "tab:orange",
        "hopf": "tab:orange",
        "range": "gray",
        "grid": "tab:blue",
    }
    for poly in getattr(envelope, "polygons", []):
        xy = np.asarray(poly["points"])
        if xy.size:
            ax.fill(xy[:, 0], xy[:, 1], color="tab:green", alpha=0.2, lw=0)
    seen: set[str] = set()
    for c in getattr(envelope, "curves", []):
        xy = np.asarray(c["points"])
        if xy.size == 0:
            continue
        kind = c["kind"]
        ax.plot(
            xy[:, 0],
            xy[:, 1],
            color=colors.get(kind, "black"),
            lw=1.5,
            label=None if kind in seen else kind,
        )
        seen.add(kind)
    grid = getattr(envelope, "grid", None)
    if grid is not None:
        ok = np.asarray(grid["feasible"], dtype=bool)
        gx, gy = np.asarray(grid["x"]), np.asarray(grid["y"])
        ax.plot(gx[ok], gy[ok], ".", color="tab:green", ms=3, label="grid: usable")
        ax.plot(gx[~ok], gy[~ok], ".", color="lightgray", ms=3, label="grid: not usable")
    ax.set_xlabel(envelope.x)
    ax.set_ylabel(envelope.y)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title(title or f"{envelope.model}: maneuverability envelope", fontsize=10)
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=120)
    return fig


def save_all(figures: dict[str, Any], directory) -> list[str]:
    """Save named figures as PNG files in ``directory``; returns the paths.

    Parameters
    ----------
    figures
        Name -> matplotlib figure.
    directory
        Folder to write into (created if missing).
    """
    from pathlib import Path

    out = []
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    for name, fig in figures.items():
        p = d / f"{name}.png"
        fig.savefig(p, dpi=120)
        out.append(str(p))
    return out
