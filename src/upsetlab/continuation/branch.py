"""Result objects: :class:`Branch` and :class:`SpecialPoint`."""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import IntEnum
from typing import Any

import numpy as np

from ..results import jsonable

__all__ = ["Branch", "BranchStatus", "SpecialPoint"]


class BranchStatus(IntEnum):
    """Why a continuation run stopped (``Branch.status``); ``success`` is ``status >= 0``.

    ====  =====================  ==========================================================
    code  name                   meaning
    ====  =====================  ==========================================================
     0    REACHED_END            the branch reached an end of ``mu_range`` (or the box)
     1    MAX_STEPS              ``options.max_steps`` steps were taken
     2    STOPPED_AT_POINT       a special point of a kind in ``options.stop_at`` was found
     3    CLOSED                 the branch returned to its start point (a closed curve)
    -1    START_FAILED           no start point: Newton failed, singular start, mu0 outside
    -2    CORRECTOR_FAILED       the corrector failed at the smallest step (or NaN in F)
    -3    NOT_SMOOTH             repeated folds/branch points at one place: F is not smooth
    -4    METHOD_FAILED          a step of the method failed (NRS system, fold location,
                                 a jump to another branch refused, no passage of a fold)
    -5    NUMERICAL_FAILURE      a linear-algebra failure (singular bordered system)
    -6    FOLD_NOT_PASSED        the natural method reached a fold, which it cannot pass
    ====  =====================  ==========================================================
    """

    REACHED_END = 0
    MAX_STEPS = 1
    STOPPED_AT_POINT = 2
    CLOSED = 3
    START_FAILED = -1
    CORRECTOR_FAILED = -2
    NOT_SMOOTH = -3
    METHOD_FAILED = -4
    NUMERICAL_FAILURE = -5
    FOLD_NOT_PASSED = -6


@dataclass
class SpecialPoint:
    """A located special point of a branch.

    Attributes
    ----------
    kind : str
        ``"fold"``, ``"hopf"``, ``"branch-point"``, ``"event"``, ``"endpoint"``,
        ``"stability-change"`` (the counts of unstable eigenvalues change by a complex pair
        in a step but no Hopf point could be located there: ``converged`` is False) and, on
        two-parameter curves, ``"cusp"`` and ``"bogdanov-takens"``.  A ``"hopf"`` point is
        always located (converged, ``omega > 0``).
    mu : float
        Parameter value.
    y : ndarray
        Unknowns at the point.
    index : int
        Index of the branch point just before this special point (or the point itself).
    mu2 : float or None
        Second parameter (two-parameter curves).
    converged : bool
        Whether the Newton solve of the defining system converged.
    data : dict
        The numbers of the point: ``omega`` and ``l1`` (first Lyapunov coefficient, Kuznetsov
        normalisation) of a Hopf point; ``a`` (fold quadratic coefficient 1/2 <p, F_yy(q,q)>
        with <q,q> = <p,q> = 1), ``b`` = <p, F_mu>, null vectors ``q`` and ``p`` of a fold;
        tangents of a branch point; eigenvalues; residual norm; name of an event.
    """

    kind: str
    mu: float
    y: np.ndarray
    index: int = -1
    mu2: float | None = None
    converged: bool = True
    data: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        """JSON-serialisable dictionary."""
        return jsonable(
            {
                "kind": self.kind,
                "mu": self.mu,
                "mu2": self.mu2,
                "y": self.y,
                "index": self.index,
                "converged": self.converged,
                "data": self.data,
            }
        )

    def __repr__(self) -> str:
        extra = ""
        if "omega" in self.data:
            extra += f", omega={self.data['omega']:.10g}"
        if self.data.get("l1") is not None:
            extra += f", l1={self.data['l1']:.6g}"
        if "a" in self.data and self.data["a"] is not None:
            extra += f", a={self.data['a']:.6g}"
        mu2 = "" if self.mu2 is None else f", mu2={self.mu2:.15g}"
        return f"SpecialPoint({self.kind!r}, mu={self.mu:.15g}{mu2}{extra})"


@dataclass
class Branch:
    """A computed branch (curve) of solutions of F(y, mu) = 0.

    Attributes
    ----------
    mu : ndarray, shape (N,)
        Parameter at each point.
    y : ndarray, shape (N, n)
        Unknowns at each point.
    mu2 : ndarray or None
        Second parameter along a two-parameter curve.
    eigenvalues : ndarray, shape (N, ns), complex
        Eigenvalues of the stability matrix at each point (sorted by real part, descending).
    n_unstable : ndarray of int
        Number of eigenvalues with positive real part at each point.
    ds : ndarray
        Step taken to reach each point (scaled arclength, or parameter increment).
    newton_iters : ndarray of int
        Corrector iterations at each point.
    special_points : list of SpecialPoint
    stop_reason : str
        Why the run stopped, in words (also ``message``).
    status : int
        :class:`BranchStatus` code of the stop; ``success`` is ``status >= 0``.
    method : str
    counts : dict
        Evaluation counts: ``nfev``, ``njev``, ``nd2ev``, ``nd3ev``.
    time : float
        Wall time in seconds.
    extra : dict
        Method-specific arrays (e.g. ``omega`` along a Hopf curve).
    """

    mu: np.ndarray
    y: np.ndarray
    eigenvalues: np.ndarray
    n_unstable: np.ndarray
    ds: np.ndarray
    newton_iters: np.ndarray
    special_points: list[SpecialPoint]
    stop_reason: str
    method: str
    counts: dict[str, int]
    time: float
    status: int
    mu2: np.ndarray | None = None
    extra: dict[str, Any] = field(default_factory=dict)
    problem: Any = field(default=None, repr=False, compare=False)
    options: Any = field(default=None, repr=False, compare=False)

    @property
    def stable(self) -> np.ndarray:
        """Boolean array: all eigenvalues have negative real part."""
        return self.n_unstable == 0

    @property
    def success(self) -> bool:
        """True when the run ended normally (``status >= 0``: range end, max_steps, a
        requested stop, a closed branch)."""
        return int(self.status) >= 0

    @property
    def message(self) -> str:
        """Why the run stopped (the same as ``stop_reason``)."""
        return self.stop_reason

    def points(self, kind: str | None = None) -> list[SpecialPoint]:
        """Special points, optionally of one kind."""
        return [p for p in self.special_points if kind is None or p.kind == kind]

    def __len__(self) -> int:
        return int(self.mu.shape[0])

    def to_dict(self) -> dict[str, Any]:
        """JSON-serialisable dictionary of all arrays, special points and counts."""
        return jsonable(
            {
                "method": self.method,
                "status": int(self.status),
                "success": self.success,
                "message": self.stop_reason,
                "stop_reason": self.stop_reason,
                "mu": self.mu,
                "mu2": self.mu2,
                "y": self.y,
                "eigenvalues": self.eigenvalues,
                "n_unstable": self.n_unstable,
                "ds": self.ds,
                "newton_iters": self.newton_iters,
                "special_points": [p.to_dict() for p in self.special_points],
                "counts": self.counts,
                "time": self.time,
                "extra": self.extra,
            }
        )

    def to_dataframe(self) -> Any:
        """One row per point: mu (, mu2), y0..y{n-1}, n_unstable, stable, ds, newton_iters."""
        import pandas as pd

        cols: dict[str, Any] = {"mu": self.mu}
        if self.mu2 is not None:
            cols["mu2"] = self.mu2
        for i in range(self.y.shape[1] if self.y.ndim == 2 else 0):
            cols[f"y{i}"] = self.y[:, i]
        cols["n_unstable"] = self.n_unstable
        cols["stable"] = self.stable
        cols["ds"] = self.ds
        cols["newton_iters"] = self.newton_iters
        return pd.DataFrame(cols)

    def special_points_dataframe(self) -> Any:
        """One row per special point: kind, mu, mu2, index, and scalar data."""
        import pandas as pd

        rows = []
        for p in self.special_points:
            row: dict[str, Any] = {"kind": p.kind, "mu": p.mu, "mu2": p.mu2, "index": p.index}
            for k, v in p.data.items():
                if isinstance(v, (int, float, str, np.floating)) or v is None:
                    row[k] = v
            rows.append(row)
        return pd.DataFrame(rows)

    def plot(self, var: int = 0, ax: Any = None, *, x: str = "mu", **kwargs: Any) -> Any:
        """Plot y[var] (or mu2 when ``var="mu2"``) against mu; stable parts solid.

        Parameters
        ----------
        var : int or "mu2"
            Which unknown to plot.
        ax : matplotlib Axes, optional
        x : str
            ``"mu"`` (default) or ``"mu2"`` for the abscissa.

        Returns
        -------
        matplotlib Axes
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots()
        xs = self.mu if x == "mu" else self.mu2
        ys = self.mu2 if var == "mu2" else self.y[:, int(var)]
        st = self.stable
        color = kwargs.pop("color", "C0")
        for mask, style in ((st, "-"), (~st, "--")):
            yy = np.where(mask, ys, np.nan)
            ax.plot(xs, yy, style, color=color, **kwargs)
        markers = {
            "fold": "o",
            "hopf": "s",
            "branch-point": "^",
            "event": "x",
            "endpoint": ".",
            "stability-change": "s",
        }
        for p in self.special_points:
            px = p.mu if x == "mu" else p.mu2
            py = p.mu2 if var == "mu2" else p.y[int(var)]
            located = p.converged
            ax.plot(
                [px],
                [py],
                markers.get(p.kind, "*"),
                color="k",
                mfc="k" if located else "none",
            )
            label = p.kind
            if p.kind == "hopf" and p.data.get("criticality"):
                label = f"hopf ({p.data['criticality'][:3]})"
            elif not located:
                label += " (not located)"
            ax.annotate(label, (px, py), fontsize=7)
        ax.set_xlabel(x)
        ax.set_ylabel("mu2" if var == "mu2" else f"y[{var}]")
        return ax
