"""Fidelity of one model against another along a continuation, and the whole comparison.

:func:`branch_comparison` continues the same trim family on both models and pairs their special
points; :func:`compare_models` adds the coefficient and trim comparisons of
:mod:`upsetlab.ident.fidelity` (``upsetlab compare MODEL_A MODEL_B``). ``model_b`` is the
reference.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from upsetlab.ident.fidelity import (
    CoefficientErrors,
    TrimComparison,
    _model,
    _motion,
    coefficient_errors,
    trim_comparison,
)
from upsetlab.results import jsonable


@dataclass
class BranchComparison:
    """Special points of the same trim continuation on two models.

    ``points_a``, ``points_b``: ``{kind, label, mu, alpha, stable}`` per special point;
    ``pairs``: each point of ``b`` (the reference) with a point of ``a`` of the same kind and
    label, one to one, closest first (``None`` if none is left; :func:`pair_points`), and the
    differences.
    """

    model_a: str
    model_b: str
    parameter: str
    motion: dict[str, Any]
    points_a: list[dict[str, Any]]
    points_b: list[dict[str, Any]]
    pairs: list[dict[str, Any]]
    stop_a: str = ""
    stop_b: str = ""
    branches: dict[str, Any] = field(default_factory=dict, repr=False)

    def to_dict(self) -> dict[str, Any]:
        return jsonable({"model_a": self.model_a, "model_b": self.model_b,
                         "parameter": self.parameter, "motion": self.motion,
                         "points_a": self.points_a, "points_b": self.points_b,
                         "pairs": self.pairs, "stop_a": self.stop_a,
                         "stop_b": self.stop_b})  # fmt: skip

    def to_dataframe(self):
        import pandas as pd

        return pd.DataFrame(self.pairs)

    def pair(self, kind: str, label: str | None = None) -> dict[str, Any] | None:
        """The first pair of that kind (and label, e.g. ``"thrust max"``)."""
        for p in self.pairs:
            if p["kind"] == kind and (label is None or p["label"] == label):
                return p
        return None

    def plot(self, variable: str = "alpha", path: str | Path | None = None):
        """The two branches (``variable`` against the parameter) with their special points."""
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6.5, 4))
        scale = 180 / math.pi if variable in ("alpha", "theta", "beta", "elevator") else 1.0
        for tag, style in (("b", "-"), ("a", "--")):
            br = self.branches.get(tag)
            if br is None:
                continue
            ax.plot(br.mu, br.variable(variable) * scale, style,
                    label=self.model_b if tag == "b" else self.model_a)  # fmt: skip
        for tag, mk in (("b", "o"), ("a", "x")):
            for p in self.points_b if tag == "b" else self.points_a:
                if p["kind"] in ("endpoint",):
                    continue
                v = p.get(variable)
                if v is not None:
                    ax.plot(p["mu"], v * scale, mk, color="k")
                    ax.annotate(p["label"], (p["mu"], v * scale), fontsize=6)
        ax.set_xlabel(self.parameter)
        ax.set_ylabel(variable + (", deg" if scale != 1.0 else ""))
        ax.grid(True, alpha=0.3)
        ax.legend()
        ax.set_title(f"special points: {self.model_a} vs {self.model_b}")
        if path is not None:
            fig.savefig(path, dpi=110, bbox_inches="tight")
        return fig


def _points(br) -> list[dict[str, Any]]:
    out = []
    for sp in br.special_points:
        val = {"kind": sp.kind, "label": sp.label(), "mu": float(sp.mu),
               "alpha": float(sp.outputs.get("alpha", math.nan)),
               "stable": sp.stable}  # fmt: skip
        for k in ("elevator", "thrust", "throttle"):
            if k in sp.controls:
                val[k] = float(sp.controls[k])
        out.append(val)
    return out


def branch_comparison(
    model_a,
    model_b,
    motion: Mapping[str, Any] | None = None,
    parameter: str = "V",
    mu_range: tuple[float, float] | None = None,
    options: Mapping[str, Any] | None = None,
) -> BranchComparison:
    """Continue the same trim family on both models and pair their special points.

    Default: level flight at sea level from 100 ft/s (GTM) or 502 ft/s (others) down in
    airspeed (range 40-100 or 120-502 ft/s), pseudo-arclength.
    """
    from upsetlab.bifurcation.trim_branch import continue_trim

    a, b = _model(model_a), _model(model_b)
    gtm_like = "thrust" in b.controls
    case = dict(motion or {"kind": "level", "V": 100.0 if gtm_like else 502.0})
    if mu_range is None:
        mu_range = (40.0, float(case["V"])) if gtm_like else (120.0, float(case["V"]))
    opts = {"ds_max": 0.05, **(options or {})}
    branches, pts, stops = {}, {}, {}
    for tag, m in (("a", a), ("b", b)):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            br = continue_trim(m, _motion(case), parameter, mu_range, method="arclength",
                               direction=-1, options=opts)  # fmt: skip
        branches[tag], pts[tag], stops[tag] = br, _points(br), br.stop_reason
    return BranchComparison(a.name, b.name, parameter, case, pts["a"], pts["b"],
                            pair_points(pts["a"], pts["b"]), stops["a"], stops["b"],
                            branches)  # fmt: skip


def pair_points(points_a: list[dict[str, Any]], points_b: list[dict[str, Any]]) -> list[dict]:
    """Each special point of ``b`` (endpoints aside) with one of ``a`` of the same kind and
    label, one to one: per kind and label the assignment of least total ``|d mu|``
    (``scipy.optimize.linear_sum_assignment``; on a line it keeps the points' order), so a
    point of ``a`` is never the partner of two points of ``b`` (``None`` for the points of
    the more numerous side that are left).

    Parameters
    ----------
    points_a, points_b
        ``{kind, label, mu, alpha, ...}`` per special point (``_points`` of a branch).
    """
    from scipy.optimize import linear_sum_assignment

    groups: dict[tuple, tuple[list[int], list[int]]] = {}
    for i, pb in enumerate(points_b):
        if pb["kind"] != "endpoint":
            groups.setdefault((pb["kind"], pb["label"]), ([], []))[0].append(i)
    for j, pa in enumerate(points_a):
        key = (pa["kind"], pa["label"])
        if key in groups:
            groups[key][1].append(j)
    match: dict[int, int] = {}
    for ib, ja in groups.values():
        if ib and ja:
            cost = np.abs(np.subtract.outer([points_b[i]["mu"] for i in ib],
                                            [points_a[j]["mu"] for j in ja]))  # fmt: skip
            for r, c in zip(*linear_sum_assignment(cost), strict=True):
                match[ib[r]] = ja[c]
    pairs = []
    for i, pb in enumerate(points_b):
        if pb["kind"] == "endpoint":
            continue
        pa = points_a[match[i]] if i in match else None
        pairs.append({
            "kind": pb["kind"], "label": pb["label"], "mu_b": pb["mu"], "alpha_b": pb["alpha"],
            "mu_a": None if pa is None else pa["mu"],
            "alpha_a": None if pa is None else pa["alpha"],
            "d_mu": None if pa is None else pa["mu"] - pb["mu"],
            "d_alpha_deg": None if pa is None else math.degrees(pa["alpha"] - pb["alpha"]),
        })  # fmt: skip
    return pairs


# ------------------------------------------------------------------------------------------
# everything
# ------------------------------------------------------------------------------------------
@dataclass
class FidelityReport:
    """Coefficients, trims and eigenvalues, and special points of ``a`` against ``b``."""

    model_a: str
    model_b: str
    coefficients: CoefficientErrors
    trims: TrimComparison
    branch: BranchComparison | None
    seconds: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        return {"model_a": self.model_a, "model_b": self.model_b,
                "coefficients": self.coefficients.to_dict(), "trims": self.trims.to_dict(),
                "branch": None if self.branch is None else self.branch.to_dict(),
                "seconds": self.seconds}  # fmt: skip

    def to_dataframe(self):
        """The trim table (the coefficient and special-point tables: their own to_dataframe)."""
        return self.trims.to_dataframe()

    def plot(self, out: str | Path) -> list[Path]:
        """Write the figures into folder ``out``; returns their paths."""
        import matplotlib

        matplotlib.use("Agg")
        out = Path(out)
        out.mkdir(parents=True, exist_ok=True)
        stem = f"{self.model_a}_vs_{self.model_b}"
        paths = [out / f"{stem}_coefficients.png", out / f"{stem}_trims.png",
                 out / f"{stem}_eigenvalues.png"]  # fmt: skip
        self.coefficients.plot(path=paths[0])
        self.trims.plot(path=paths[1])
        self.trims.plot_eigenvalues(path=paths[2])
        if self.branch is not None:
            paths.append(out / f"{stem}_branch.png")
            self.branch.plot(path=paths[-1])
        return paths


def compare_models(
    model_a,
    model_b,
    *,
    box: Mapping[str, Sequence[float]] | None = None,
    n_points: int = 20000,
    cases: Sequence[Mapping[str, Any]] | None = None,
    branch: bool = True,
) -> FidelityReport:
    """All comparisons of ``model_a`` against the reference ``model_b``."""
    import time

    from upsetlab.model.inputs import MAX_COMPARE_POINTS, check_count

    check_count(n_points, "n_points", low=1, high=MAX_COMPARE_POINTS)
    t0 = time.perf_counter()
    a, b = _model(model_a), _model(model_b)
    coefs = coefficient_errors(a, b, box=box, n_points=n_points)
    trims = trim_comparison(a, b, cases)
    br = branch_comparison(a, b) if branch else None
    return FidelityReport(a.name, b.name, coefs, trims, br, time.perf_counter() - t0)


__all__ = [
    "BranchComparison",
    "FidelityReport",
    "branch_comparison",
    "compare_models",
    "pair_points",
]
