"""Stacked time histories of a run: channels against time, events marked, limits shaded."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from upsetlab.errors import InputError

ANGLES = {"alpha", "beta", "phi", "theta", "psi", "gamma"}
RATES = {"p", "q", "r", "psi_dot", "phi_dot", "theta_dot"}
DEFAULT = ("V", "alpha", "beta", "phi", "theta", "h", "n_z")


def channel_names(
    available: Mapping[str, Any] | Sequence[str], channels: Sequence[str] | None, where: str
) -> list[str]:
    """The channels to plot: ``channels`` (each must be among ``available``), or the
    :data:`DEFAULT` ones the run has. ``where`` names the run in the error."""
    names = list(channels) if channels else [c for c in DEFAULT if c in available]
    missing = [n for n in names if n not in available]
    if missing:
        raise InputError(f"channels: {', '.join(missing)} not in {where} "
                         f"(channels: {', '.join(sorted(available))})")  # fmt: skip
    if not names:
        raise InputError("channels: nothing to plot")
    return names


def _label(name: str) -> tuple[float, str]:
    if name in ANGLES:
        return 180.0 / math.pi, f"{name}, deg"
    if name in RATES:
        return 180.0 / math.pi, f"{name}, deg/s"
    units = {"V": "ft/s", "h": "ft", "n_z": "g", "n_y": "g", "thrust": "lbf"}
    return 1.0, f"{name}, {units[name]}" if name in units else name


def plot_time_histories(
    result: Any,
    channels: Sequence[str] | None = None,
    *,
    events: Sequence[Mapping[str, Any]] = (),
    limits: Mapping[str, tuple[float, float]] | None = None,
    path: str | Path | None = None,
    title: str | None = None,
):
    """One panel per channel against time, sharing the time axis.

    Parameters
    ----------
    result
        Anything with ``time`` and ``channels`` (a simulation or scenario result).
    channels
        Channels to draw (default: V, alpha, beta, phi, theta, h, n_z, those present).
    events
        ``{"t": time, "kind": ..., "detail": ...}`` items, drawn as vertical lines and labelled
        in the top panel.
    limits
        ``{channel: (low, high)}`` in the channel's internal units: the region outside is
        shaded (e.g. effector limits, an alpha limit).
    path
        Save the figure there when given.
    title
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    ch = result.channels
    names = channel_names(ch, channels, "the result")
    t = np.asarray(result.time, dtype=float)
    fig, axes = plt.subplots(len(names), 1, sharex=True, figsize=(9, 1.6 * len(names) + 0.8),
                             squeeze=False)  # fmt: skip
    for ax, n in zip(axes[:, 0], names, strict=True):
        k, lab = _label(n)
        y = np.asarray(ch[n], dtype=float) * k
        ax.plot(t, y, lw=1.2, color="#1e3ca0")
        ax.set_ylabel(lab, fontsize=8)
        ax.grid(alpha=0.3)
        if limits and n in limits:
            lo, hi = (v * k for v in limits[n])
            top, bottom = max(np.max(y), hi), min(np.min(y), lo)
            pad = 0.05 * (top - bottom or 1.0)
            ax.axhspan(hi, top + pad, color="#c83c32", alpha=0.12, lw=0)
            ax.axhspan(bottom - pad, lo, color="#c83c32", alpha=0.12, lw=0)
        for e in events:
            ax.axvline(float(e["t"]), color="#c83c32", lw=0.8, ls="--")
    top_ax = axes[0, 0]
    for e in events:
        top_ax.annotate(
            str(e.get("kind", "")), (float(e["t"]), 1.0), xycoords=("data", "axes fraction"),
            fontsize=7, color="#c83c32", rotation=90, va="top", ha="right",
        )  # fmt: skip
    axes[-1, 0].set_xlabel("time, s")
    fig.suptitle(title or f"{getattr(result, 'name', getattr(result, 'model', 'run'))}")
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=110)
    return fig


__all__ = ["DEFAULT", "channel_names", "plot_time_histories"]
