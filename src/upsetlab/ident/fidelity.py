"""Fidelity of one aircraft model against another (an identified model against its source).

Four comparisons, each a result object with ``to_dict()``, ``to_dataframe()`` and ``plot()``:

* :func:`coefficient_errors` - every aerodynamic coefficient of both models at random points of
  a box (rms and max error per coefficient, in absolute terms and as % of the reference's rms);
* :func:`trim_comparison` - trims of a family of steady motions (level, climb, turn) on both
  models side by side: alpha, thrust or throttle, the surfaces, and the eigenvalues of each
  pair of trims paired by linear assignment, with the error measure
  ``|d lambda| / (|lambda| + 0.05)``;
* :func:`upsetlab.bifurcation.fidelity.branch_comparison` - the special points (folds, Hopf
  points, limits) of the same continuation on both models, and
  :func:`upsetlab.bifurcation.fidelity.compare_models` - all three (``upsetlab compare MODEL_A
  MODEL_B``); they live in the bifurcation layer, which may use continuation (this module
  may not: the layers of ``tests/test_layers.py``).

``model_b`` is the reference throughout (errors are ``a - b``, relative to ``b``).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from upsetlab.errors import InputError
from upsetlab.results import jsonable

EIG_FLOOR = 0.05  # 1/s: the floor of the relative eigenvalue error |dl| / (|l| + 0.05)
ANGLE_SURFACE_KEYS = ("elevator", "aileron", "rudder")


def _model(m):
    """A compiled model from a name, a spec or a compiled model."""
    from upsetlab.catalog import load_model
    from upsetlab.model.compiled import CompiledModel, compile_model
    from upsetlab.model.spec import AircraftSpec

    if isinstance(m, CompiledModel):
        return m
    if isinstance(m, AircraftSpec):
        return compile_model(m)
    if isinstance(m, str):
        return load_model(m)
    raise InputError(f"model: {m!r} is not a model name, an AircraftSpec or a compiled model")


# ------------------------------------------------------------------------------------------
# coefficients
# ------------------------------------------------------------------------------------------
@dataclass
class CoefficientErrors:
    """Coefficient errors of model ``a`` against the reference ``b`` over a box.

    ``rows``: one dict per coefficient with ``rms_reference``, ``rms_error``, ``max_error``,
    ``rms_percent`` and ``max_percent`` (both % of the reference's rms over the box).
    """

    model_a: str
    model_b: str
    box: dict[str, tuple[float, float]]
    n_points: int
    rows: list[dict[str, Any]]

    def worst(self) -> dict[str, Any]:
        """The row with the largest rms error in %."""
        return max(self.rows, key=lambda r: r["rms_percent"])

    def to_dict(self) -> dict[str, Any]:
        return jsonable({"model_a": self.model_a, "model_b": self.model_b,
                         "box": {k: list(v) for k, v in self.box.items()},
                         "n_points": self.n_points, "rows": self.rows})  # fmt: skip

    def to_dataframe(self):
        import pandas as pd

        return pd.DataFrame(self.rows).set_index("coefficient")

    def plot(self, ax=None, path: str | Path | None = None):
        """Bar chart of rms and max error (% of rms) per coefficient."""
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(6, 3.5))
        names = [r["coefficient"] for r in self.rows]
        x = np.arange(len(names))
        ax.bar(x - 0.2, [r["rms_percent"] for r in self.rows], 0.4, label="rms")
        ax.bar(x + 0.2, [r["max_percent"] for r in self.rows], 0.4, label="max")
        ax.set_xticks(x, names)
        if any(r["max_percent"] > 0 for r in self.rows):
            ax.set_yscale("log")
        ax.set_ylabel("error, % of rms of reference")
        ax.set_title(f"{self.model_a} vs {self.model_b}: coefficients ({self.n_points} points)")
        ax.legend()
        ax.grid(True, which="both", alpha=0.3)
        if path is not None:
            ax.figure.savefig(path, dpi=110, bbox_inches="tight")
        return ax


def coefficient_errors(
    model_a,
    model_b,
    box: Mapping[str, Sequence[float]] | None = None,
    n_points: int = 20000,
    seed: int = 0,
) -> CoefficientErrors:
    """Aerodynamic coefficients of both models at ``n_points`` uniform random points of ``box``.

    ``box`` maps inputs (``alpha``, ``beta``, rates, surfaces; rad) to ``[low, high]``;
    default: the identified range of ``model_a`` (or of ``model_b``). Inputs not in the box
    are zero. Errors are of ``a`` against ``b``, as % of the rms of ``b`` over the box.
    """
    from upsetlab.model.aero.validity import validity_box
    from upsetlab.model.backend import NUMPY
    from upsetlab.model.spec import COEFFICIENTS, FLIGHT_INPUTS

    a, b = _model(model_a), _model(model_b)
    if box is None:
        box = validity_box(a.spec) or validity_box(b.spec)
        if not box:
            raise InputError("box: neither model declares an identified range; give one")
    box = {k: (float(v[0]), float(v[1])) for k, v in box.items()}
    for k, (lo, hi) in box.items():
        if not hi > lo:
            raise InputError(f"box.{k}: [{lo}, {hi}] is empty (expected low < high)")
    if a.spec.aerodynamics.axes != b.spec.aerodynamics.axes:
        raise InputError(
            f"models: {a.name} has {a.spec.aerodynamics.axes} axes, {b.name} "
            f"{b.spec.aerodynamics.axes} (coefficients cannot be compared one to one)"
        )
    rng = np.random.default_rng(seed)
    pts = {k: rng.uniform(lo, hi, n_points) for k, (lo, hi) in box.items()}

    def coefs(spec, c):
        env = {k: np.zeros(n_points) for k in list(FLIGHT_INPUTS)}
        env.update({e.name: np.zeros(n_points) for e in spec.effectors})
        env.update(pts)
        out = np.zeros(n_points)
        for comp in spec.aerodynamics.coefficients.get(c, []):
            out = out + np.broadcast_to(comp.evaluate(NUMPY, env), (n_points,))
        return out

    rows = []
    for c in COEFFICIENTS[a.spec.aerodynamics.axes]:
        za, zb = coefs(a.spec, c), coefs(b.spec, c)
        rms = float(np.sqrt(np.mean(zb**2)))
        err = za - zb
        rms_e, max_e = float(np.sqrt(np.mean(err**2))), float(np.max(np.abs(err)))
        k = int(np.argmax(np.abs(err)))
        rows.append({
            "coefficient": c, "rms_reference": rms, "rms_error": rms_e, "max_error": max_e,
            "rms_percent": 100 * rms_e / rms if rms > 0 else math.nan,
            "max_percent": 100 * max_e / rms if rms > 0 else math.nan,
            "max_at": {n: float(v[k]) for n, v in pts.items()},
        })  # fmt: skip
    return CoefficientErrors(a.name, b.name, box, n_points, rows)


# ------------------------------------------------------------------------------------------
# trims and eigenvalues
# ------------------------------------------------------------------------------------------
def pair_eigenvalues(la: np.ndarray, lb: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Pair two eigenvalue sets by linear assignment (minimum total ``|la_i - lb_j|``).

    Returns ``(la_paired, lb)``: ``la`` reordered to match ``lb`` (both length ``len(lb)``;
    the sets must have equal size).
    """
    from scipy.optimize import linear_sum_assignment

    la, lb = np.asarray(la, dtype=complex), np.asarray(lb, dtype=complex)
    if la.shape != lb.shape:
        raise InputError(f"eigenvalues: {la.size} and {lb.size} values cannot be paired")
    cost = np.abs(la[None, :] - lb[:, None])
    rows, cols = linear_sum_assignment(cost)
    out = np.empty_like(lb)
    out[rows] = la[cols]
    return out, lb


def eigenvalue_errors(la, lb, floor: float = EIG_FLOOR) -> np.ndarray:
    """``|la - lb| / (|lb| + floor)`` after pairing (``lb`` the reference)."""
    pa, pb = pair_eigenvalues(la, lb)
    return np.abs(pa - pb) / (np.abs(pb) + floor)


def default_cases(model) -> list[dict[str, Any]]:
    """A family of steady motions suited to the aircraft (by its speed range).

    GTM-like (trim speeds near 100 ft/s): level 52-120 ft/s (21 speeds, 3.4 ft/s apart),
    climb +3 deg and 30-deg-bank turns 60-120 ft/s (11 each). Others (F-16-like): level
    140-900 ft/s and eigenvalues at 200, 300, 502, 700 ft/s, climbs and turns 300-700 ft/s.
    Sea level; ``altitude`` in ft.
    """
    m = _model(model)
    cases: list[dict[str, Any]] = []
    if "thrust" in m.controls:  # the GTM's engines are commanded in lbf
        for V in np.linspace(120.0, 52.0, 21):
            cases.append({"kind": "level", "V": float(V)})
        for V in np.linspace(120.0, 60.0, 11):
            cases.append({"kind": "climb", "V": float(V), "gamma": math.radians(3.0)})
        for V in np.linspace(120.0, 60.0, 11):
            cases.append({"kind": "turn", "V": float(V), "bank": math.radians(30.0)})
    else:
        for V in (900.0, 800.0, 700.0, 600.0, 502.0, 400.0, 300.0, 250.0, 200.0, 170.0, 140.0):
            cases.append({"kind": "level", "V": V, "altitude": 0.0})
        for V in (700.0, 502.0, 300.0):
            cases.append({"kind": "climb", "V": V, "gamma": math.radians(5.0)})
            cases.append({"kind": "turn", "V": V, "bank": math.radians(30.0)})
    return cases


def _motion(case: Mapping[str, Any]):
    from upsetlab.analysis.motions import climb, level, turn

    kind, V, h = case["kind"], float(case["V"]), float(case.get("altitude", 0.0))
    if kind == "level":
        return level(V, h)
    if kind == "climb":
        return climb(V, float(case["gamma"]), h)
    if kind == "turn":
        return turn(V, bank=float(case["bank"]), gamma=float(case.get("gamma", 0.0)), altitude=h)
    raise InputError(f"cases: kind {kind!r} is unknown (expected level, climb or turn)")


def _power_key(model) -> str:
    return "thrust" if "thrust" in model.controls else "throttle"


@dataclass
class TrimComparison:
    """Trims of the same steady motions on two models, side by side.

    ``rows``: one dict per case: the case, ``converged_a/_b``, ``alpha_a/_b`` (rad),
    ``power_a/_b`` (thrust lbf or throttle), the surfaces ``<name>_a/_b`` (rad), the
    differences ``d_alpha_deg``, ``d_power`` (absolute) and ``d_power_percent``,
    ``d_<surface>_deg``, and the eigenvalue errors ``eig_err_median``, ``eig_err_max``.
    ``eigenvalues``: per case the paired eigenvalues of ``a`` and ``b`` and their errors.
    """

    model_a: str
    model_b: str
    power: str
    rows: list[dict[str, Any]]
    eigenvalues: list[dict[str, Any]] = field(default_factory=list)

    def converged_rows(self) -> list[dict[str, Any]]:
        return [r for r in self.rows if r["converged_a"] and r["converged_b"]]

    def eigen_errors(self) -> np.ndarray:
        """Every paired eigenvalue error of every case with both trims converged."""
        vals = [e["errors"] for e in self.eigenvalues if e["errors"] is not None]
        return np.concatenate(vals) if vals else np.zeros(0)

    def summary(self) -> dict[str, Any]:
        ok = self.converged_rows()
        err = self.eigen_errors()

        def mx(key):
            v = [abs(r[key]) for r in ok if r.get(key) is not None and math.isfinite(r[key])]
            return max(v) if v else None

        return {
            "cases": len(self.rows), "converged": len(ok),
            "max_d_alpha_deg": mx("d_alpha_deg"), "max_d_power": mx("d_power"),
            "max_d_power_percent": mx("d_power_percent"),
            **{f"max_d_{s}_deg": mx(f"d_{s}_deg") for s in ANGLE_SURFACE_KEYS},
            "eig_err_median": float(np.median(err)) if err.size else None,
            "eig_err_p90": float(np.percentile(err, 90)) if err.size else None,
            "eig_err_max": float(np.max(err)) if err.size else None,
        }  # fmt: skip

    def to_dict(self) -> dict[str, Any]:
        return jsonable({"model_a": self.model_a, "model_b": self.model_b, "power": self.power,
                         "summary": self.summary(), "rows": self.rows,
                         "eigenvalues": self.eigenvalues}, default=str)  # fmt: skip

    def to_dataframe(self):
        import pandas as pd

        return pd.DataFrame(self.rows)

    def plot(self, path: str | Path | None = None):
        """alpha, power and elevator against V for both models (one panel each), per kind."""
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(1, 3, figsize=(12, 3.5))
        for kind, mk in (("level", "o"), ("climb", "^"), ("turn", "s")):
            rs = [r for r in self.converged_rows() if r["kind"] == kind]
            if not rs:
                continue
            V = [r["V"] for r in rs]
            for ax, key, scale in ((axes[0], "alpha", 180 / math.pi), (axes[1], "power", 1.0),
                                   (axes[2], "elevator", 180 / math.pi)):  # fmt: skip
                ax.plot(V, [r[f"{key}_b"] * scale for r in rs], mk, mfc="none",
                        label=f"{self.model_b} {kind}")  # fmt: skip
                ax.plot(V, [r[f"{key}_a"] * scale for r in rs], mk, ms=3,
                        label=f"{self.model_a} {kind}")  # fmt: skip
        for ax, lab in zip(axes, ("alpha, deg", self.power, "elevator, deg"), strict=True):
            ax.set_xlabel("V, ft/s")
            ax.set_ylabel(lab)
            ax.grid(True, alpha=0.3)
        axes[0].legend(fontsize=7)
        fig.suptitle(f"trims: {self.model_a} (dots) vs {self.model_b} (circles)")
        fig.tight_layout()
        if path is not None:
            fig.savefig(path, dpi=110, bbox_inches="tight")
        return fig

    def plot_eigenvalues(self, path: str | Path | None = None):
        """The paired eigenvalues of every case in the complex plane."""
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6, 5))
        for e in self.eigenvalues:
            if e["errors"] is None:
                continue
            la = np.asarray(e["a"])
            lb = np.asarray(e["b"])
            ax.plot(lb.real, lb.imag, "o", mfc="none", color="C0")
            ax.plot(la.real, la.imag, ".", color="C1")
        ax.plot([], [], "o", mfc="none", color="C0", label=self.model_b)
        ax.plot([], [], ".", color="C1", label=self.model_a)
        ax.axvline(0, color="k", lw=0.5)
        ax.set_xlabel("real, 1/s")
        ax.set_ylabel("imag, rad/s")
        ax.legend()
        ax.grid(True, alpha=0.3)
        ax.set_title("eigenvalues along the trim family")
        if path is not None:
            fig.savefig(path, dpi=110, bbox_inches="tight")
        return fig


def trim_comparison(
    model_a, model_b, cases: Sequence[Mapping[str, Any]] | None = None
) -> TrimComparison:
    """Trim both models at every case (see :func:`default_cases`) and compare.

    Each family (cases of one kind, in the order given) is trimmed in sequence, each trim
    starting from the previous one of the same model (a continuation-like sweep, so that a
    family reaching high alpha stays on its branch). Newton trims; limits are reported in
    each row (``within_limits_a/_b``), not imposed.
    """
    from upsetlab.analysis.trim import trim

    a, b = _model(model_a), _model(model_b)
    cases = list(cases) if cases is not None else default_cases(b)
    power = _power_key(b)
    rows: list[dict[str, Any]] = []
    eig: list[dict[str, Any]] = []
    prev: dict[tuple[str, str], Any] = {}
    for case in cases:
        motion = _motion(case)
        res = {}
        for tag, m in (("a", a), ("b", b)):
            guess = prev.get((tag, case["kind"]))
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                r = trim(m, motion, initial_guess=guess)
                if not r.converged and guess is not None:
                    r = trim(m, motion)
            res[tag] = r
            if r.converged:
                prev[(tag, case["kind"])] = r
        ra, rb = res["a"], res["b"]
        row: dict[str, Any] = {k: case[k] for k in case}
        row.update({"converged_a": bool(ra.converged), "converged_b": bool(rb.converged),
                    "within_limits_a": bool(ra.within_limits),
                    "within_limits_b": bool(rb.within_limits)})  # fmt: skip
        for tag, r in (("a", ra), ("b", rb)):
            row[f"alpha_{tag}"] = float(r.outputs.get("alpha", math.nan))
            row[f"power_{tag}"] = float(r.controls.get(power, math.nan))
            for s in ANGLE_SURFACE_KEYS:
                row[f"{s}_{tag}"] = float(r.controls.get(s, math.nan))
        both = ra.converged and rb.converged
        if both:
            row["d_alpha_deg"] = math.degrees(row["alpha_a"] - row["alpha_b"])
            row["d_power"] = row["power_a"] - row["power_b"]
            pb = abs(row["power_b"])
            row["d_power_percent"] = 100 * row["d_power"] / pb if pb > 0 else math.nan
            for s in ANGLE_SURFACE_KEYS:
                row[f"d_{s}_deg"] = math.degrees(row[f"{s}_a"] - row[f"{s}_b"])
            pa, pbv = pair_eigenvalues(ra.eigenvalues, rb.eigenvalues)
            errs = np.abs(pa - pbv) / (np.abs(pbv) + EIG_FLOOR)
            row["eig_err_median"] = float(np.median(errs))
            row["eig_err_max"] = float(np.max(errs))
            eig.append({"case": dict(case), "a": pa.tolist(), "b": pbv.tolist(),
                        "errors": errs})  # fmt: skip
        else:
            for k in ("d_alpha_deg", "d_power", "d_power_percent", "eig_err_median",
                      "eig_err_max", *[f"d_{s}_deg" for s in ANGLE_SURFACE_KEYS]):  # fmt: skip
                row[k] = None
            eig.append({"case": dict(case), "a": None, "b": None, "errors": None})
        rows.append(row)
    return TrimComparison(a.name, b.name, power, rows, eig)


__all__ = [
    "CoefficientErrors",
    "TrimComparison",
    "coefficient_errors",
    "default_cases",
    "eigenvalue_errors",
    "pair_eigenvalues",
    "trim_comparison",
]
