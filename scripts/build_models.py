"""Regenerate the shipped polynomial models ``gtm`` and ``f16`` from the reference tables.

    python scripts/build_models.py            # both
    python scripts/build_models.py gtm        # one

Each coefficient of the table model (``gtm-tables`` from NASA GTM DesignSim, ``f16-tables``
from Stevens & Lewis) is identified as a sum of smooth components,

    C = S(alpha, beta) + sum_e D_e(alpha, beta, e) + sum_r R_r(alpha, r)

with ``S`` the static part, ``D_e`` the increment of effector ``e`` (every term contains
``e``) and ``R_r`` the increment of each non-dimensional rate (every term contains the rate).
The table models are exactly additive in these parts, so each part is fitted separately to
the table model sampled densely on a grid (the tables are piecewise linear: dense samples are
the table) and checked on independent random points.

Term selection is multivariate orthogonal functions (``upsetlab.ident.mof``, forward
selection with stepwise refinement). Tables carry no noise, so the predicted-squared-error
stop would keep adding terms; instead each part gets an error budget (``budget_percent`` of
the rms of the whole coefficient over the validity box) and receives the fewest terms that
meet it. A part whose share of the coefficient is below its budget is dropped.

Parts whose alpha dependence a single polynomial of moderate order cannot follow (stall) are
identified on overlapping alpha subspaces and blended with normalized Gaussian weights (the
paper's description of NASA's GTM model). To keep them well-conditioned:

* each piece is selected and fitted in the centred variable ``alpha - c_i`` (order <= 3),
  then expanded exactly to the raw powers the component format stores (the expansion about
  ``|c_i| < 1`` rad cannot blow the coefficients up);
* the pieces are fitted locally, then refitted jointly by least squares regularized towards
  the local fits (overlapping Gaussian-weighted bases are nearly collinear, and an
  unregularized joint fit returns large cancelling coefficients).

The fit error of each whole coefficient (rms error as % of the rms coefficient, 20,000
random points of the validity box with every input varied) and the conditioning (the largest
ratio sum|terms| / rms of the coefficient; rounding noise is about 1e-16 times it) are written
into the file header and printed.
"""

from __future__ import annotations

import math
import sys
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from upsetlab.model.aero import BlendedPolynomialComponent, Monomial, PolynomialComponent
from upsetlab.model.backend import NUMPY
from upsetlab.model.spec import COEFFICIENTS, FLIGHT_INPUTS, AircraftSpec

OUT = Path(__file__).resolve().parents[1] / "src" / "upsetlab" / "model" / "builtin"
D = math.pi / 180.0
N_CHECK = 20000
SEED = 20261212


@dataclass
class Plan:
    """What to identify for one aircraft."""

    name: str
    loader: str
    description: str
    alpha: tuple[float, float]  # rad
    beta: tuple[float, float]  # rad
    rates: dict[str, tuple[float, float]]
    blend_centers: list[float]  # rad
    budget_percent: float = 1.8  # rms error allowed per part, % of the coefficient's rms
    static_alpha_order: int = 7  # plain polynomials
    static_beta_order: int = 4
    piece_alpha_order: int = 3  # blended pieces (in alpha - c_i)
    max_terms: int = 30  # per plain polynomial
    max_piece_terms: int = 12  # per blended piece
    ridge: float = 1e-9  # joint refit of blended pieces (unit-norm columns)
    budgets: dict[str, float] = field(default_factory=dict)  # "CX.aileron": percent override
    effector_ranges: dict[str, tuple[float, float]] = field(default_factory=dict)  # rad
    effector_orders: dict[str, int] = field(default_factory=dict)  # max exponent (default 3)
    part_centers: dict[str, list[float]] = field(default_factory=dict)  # "CX": denser centers

    def erange(self, e) -> tuple[float, float]:
        """Validity range of a surface effector (default: its limits)."""
        return self.effector_ranges.get(e.name, (e.min, e.max))


PLANS = {
    "gtm": Plan(
        name="gtm",
        loader="gtm_designsim",
        description="NASA GTM T2 5.5% subscale, polynomial aerodynamics identified by MOF",
        alpha=(-5 * D, 30 * D),
        beta=(-10 * D, 10 * D),
        rates={"p_hat": (-0.075, 0.075), "q_hat": (-0.005, 0.005), "r_hat": (-0.075, 0.075)},
        blend_centers=[d * D for d in (-5, 4, 10, 15, 21, 30)],
        part_centers={"CX": [d * D for d in (-5, 2, 6, 8, 10, 12, 14, 16, 19, 24, 30)]},
        effector_ranges={
            "elevator": (-20 * D, 10 * D),
            "aileron": (-10 * D, 10 * D),
            "rudder": (-10 * D, 10 * D),
        },  # fmt: skip
        effector_orders={"elevator": 4},
        max_piece_terms=8,
        # tighter where the level trims are decided (cheap plain polynomials)
        budgets={
            "CZ.static": 0.3,
            "CZ.elevator": 0.5,
            "Cm.static": 0.4,
            "Cm.elevator": 0.6,
            "CX.elevator": 1.5,
        },  # fmt: skip
    ),
    "f16": Plan(
        name="f16",
        loader="f16_stevens_lewis",
        description="F-16 (Stevens & Lewis data), polynomial aerodynamics identified by MOF",
        alpha=(-10 * D, 45 * D),
        beta=(-20 * D, 20 * D),
        rates={"p_hat": (-0.1, 0.1), "q_hat": (-0.05, 0.05), "r_hat": (-0.1, 0.1)},
        blend_centers=[d * D for d in (-10, 5, 20, 32, 45)],
        part_centers={c: [d * D for d in (-10, 0, 10, 20, 30, 38, 45)] for c in ("Cl", "Cn")},
        static_beta_order=5,
        budgets={"CZ.static": 0.3, "CZ.elevator": 0.3, "Cm.static": 0.5, "Cm.elevator": 0.6},
    ),
}


def reference_spec(plan: Plan) -> AircraftSpec:
    from upsetlab import reference

    return getattr(reference, plan.loader)()


class TableModel:
    """Evaluate the coefficients of a spec at arrays of inputs (NumPy backend, exact)."""

    def __init__(self, spec: AircraftSpec) -> None:
        self.spec = spec
        self.inputs = list(FLIGHT_INPUTS) + [e.name for e in spec.effectors]

    def __call__(self, coef: str, **values) -> np.ndarray:
        n = max(np.size(v) for v in values.values())
        env = {k: np.zeros(n) for k in self.inputs}
        env.update({k: np.broadcast_to(np.asarray(v, dtype=float), (n,))
                    for k, v in values.items()})  # fmt: skip
        comps = self.spec.aerodynamics.coefficients.get(coef, [])
        return sum((c.evaluate(NUMPY, env) for c in comps), np.zeros(n))

    def magnitude(self, coef: str, **values) -> np.ndarray:
        """sum over all terms of |term| (the scale of the rounding errors of the sum)."""
        n = max(np.size(v) for v in values.values())
        env = {k: np.zeros(n) for k in self.inputs}
        env.update({k: np.broadcast_to(np.asarray(v, dtype=float), (n,))
                    for k, v in values.items()})  # fmt: skip
        return sum((term_magnitude(c, env) for c in self.spec.aerodynamics.coefficients[coef]),
                   np.zeros(n))  # fmt: skip


def _abs_terms(terms, env) -> np.ndarray:
    out = 0.0
    for t in terms:
        v = abs(t.coefficient)
        for k, e in t.powers.items():
            v = v * np.abs(env[k]) ** e
        out = out + v
    return out


def term_magnitude(comp, env) -> np.ndarray:
    """sum |term| of a polynomial or blended component (weights included)."""
    if isinstance(comp, PolynomialComponent):
        return _abs_terms(comp.terms, env)
    if isinstance(comp, BlendedPolynomialComponent):
        ws = comp.weights(NUMPY, env[comp.blend_input])
        return sum(w * _abs_terms(p, env) for w, p in zip(ws, comp.pieces, strict=True))
    raise TypeError(type(comp))


def _grid(*axes):
    mesh = np.meshgrid(*axes, indexing="ij")
    return [m.ravel() for m in mesh]


def _n_terms(comp) -> int:
    if isinstance(comp, PolynomialComponent):
        return len(comp.terms)
    return sum(len(p) for p in comp.pieces)


def _rms(x) -> float:
    return float(np.sqrt(np.mean(np.square(x))))


# ------------------------------------------------------------------------------------------
# fitting one part
# ------------------------------------------------------------------------------------------
def _mof_budget(data, inputs, orders, seed, budget, cap):
    """MOF forward model with the fewest terms whose training rms error is <= budget."""
    from upsetlab.ident import mof

    kw = dict(max_total_order=sum(orders.values()), seed=seed, method="forward",
              sigma_max2=0.0, keep_basis=False)  # fmt: skip
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        path = mof(data, "z", inputs, orders, max_terms=cap, refine=False, **kw)
        mse = np.asarray(path.mse_curve)
        ok = np.flatnonzero(np.sqrt(mse) <= budget)
        j = int(ok[0]) + 1 if ok.size else len(mse)
        res = mof(data, "z", inputs, orders, max_terms=j, refine=True, **kw)
    return res


def _expand_shift(terms, coefs, name: str, c: float) -> dict[tuple, float]:
    """Terms in ``(name - c)`` -> raw powers of ``name``: ``{sorted powers: coefficient}``."""
    out: dict[tuple, float] = {}
    for t, b in zip(terms, coefs, strict=True):
        k = t.get(name, 0)
        rest = {n: e for n, e in t.items() if n != name}
        for j in range(k + 1):
            p = dict(rest)
            if j:
                p[name] = j
            key = tuple(sorted(p.items()))
            out[key] = out.get(key, 0.0) + float(b) * math.comb(k, j) * (-c) ** (k - j)
    return out


def _columns(x: dict, keys: list[tuple]) -> np.ndarray:
    n = len(next(iter(x.values())))
    a = np.empty((n, len(keys)))
    for i, key in enumerate(keys):
        col = np.ones(n)
        for nm, e in key:
            col = col * x[nm] ** e
        a[:, i] = col
    return a


def _blended(data, inputs, orders, seed, budget, plan: Plan, label: str):
    """Gaussian-blended pieces in alpha, each fitted in alpha - c_i, joint ridge refit."""
    coef = label.split("_")[0]
    centers = list(plan.part_centers.get(label, plan.part_centers.get(coef, plan.blend_centers)))
    width = 0.5 * (centers[-1] - centers[0]) / (len(centers) - 1)
    a = data["alpha"]
    local = dict(orders)
    local["alpha"] = min(orders["alpha"], plan.piece_alpha_order)
    pieces: list[dict[tuple, float]] = []
    for i, c in enumerate(centers):
        lo = -math.inf if i == 0 else centers[i - 1] - 0.25 * (c - centers[i - 1])
        hi = math.inf if i == len(centers) - 1 else centers[i + 1] + 0.25 * (centers[i + 1] - c)
        sel = (a >= lo) & (a <= hi)
        sub = {k: v[sel] for k, v in data.items()}
        sub["alpha"] = sub["alpha"] - c  # centred variable
        res = _mof_budget(sub, inputs, local, seed, budget, plan.max_piece_terms)
        pieces.append(_expand_shift(res.terms, res.coefficients, "alpha", c))
    comp = _blended_component(centers, width, pieces, label)
    # joint refit, regularized towards the local fits
    ws = comp.weights(NUMPY, a)
    blocks, x0, index = [], [], []
    for i, piece in enumerate(pieces):
        keys = list(piece)
        blocks.append(_columns(data, keys) * np.broadcast_to(ws[i], a.shape)[:, None])
        x0.extend(piece[k] for k in keys)
        index.extend((i, k) for k in keys)
    mat = np.hstack(blocks)
    scale = np.linalg.norm(mat, axis=0)
    scale[scale == 0] = 1.0
    mat /= scale
    x0 = np.asarray(x0) * scale
    lam = plan.ridge
    lhs = mat.T @ mat + lam * np.eye(mat.shape[1])
    rhs = mat.T @ data["z"] + lam * x0
    x = np.linalg.solve(lhs, rhs) / scale
    for (i, k), v in zip(index, x, strict=True):
        pieces[i][k] = float(v)
    return _blended_component(centers, width, pieces, label)


def _blended_component(centers, width, pieces, label) -> BlendedPolynomialComponent:
    return BlendedPolynomialComponent(
        name=label,
        blend_input="alpha",
        centers=[float(c) for c in centers],
        width=float(width),
        pieces=[
            [Monomial(coefficient=v, powers=dict(k)) for k, v in p.items() if v != 0.0]
            for p in pieces
        ],  # fmt: skip
    )


def _error(comp, check) -> float:
    """Rms error of a part on its check points (absolute)."""
    env = {k: np.asarray(v, dtype=float) for k, v in check.items() if k != "z"}
    pred = np.broadcast_to(comp.evaluate(NUMPY, env), check["z"].shape)
    return _rms(pred - check["z"])


def _fit(data, check, inputs, orders, seed, budget, plan: Plan, label: str):
    """Plain MOF polynomial; blended in alpha if the plain one misses the budget."""
    res = _mof_budget(data, inputs, orders, seed, budget, plan.max_terms)
    comp = res.to_component(name=label, validity=None)
    err = _error(comp, check)
    kind = "polynomial"
    if err > budget and "alpha" in inputs and len(plan.blend_centers) > 1:
        bcomp = _blended(data, inputs, orders, seed, budget, plan, label)
        berr = _error(bcomp, check)
        if berr < err:
            comp, err, kind = bcomp, berr, "blended"
    return comp, err, kind


def _box_points(plan: Plan, surfaces, rng: np.random.Generator, n: int) -> dict:
    pts = {"alpha": rng.uniform(*plan.alpha, n), "beta": rng.uniform(*plan.beta, n)}
    for r, (r0, r1) in plan.rates.items():
        pts[r] = rng.uniform(r0, r1, n)
    for e in surfaces:
        pts[e.name] = rng.uniform(*plan.erange(e), n)
    return pts


def _parts(c, ref, plan, tab, uses, surfaces, rng):
    """(label, training data, check data, inputs, max orders, seed) of each part of ``c``."""
    a0, a1 = plan.alpha
    b0, b1 = plan.beta

    def lin(lo, hi, step):
        return np.linspace(lo, hi, int(round((hi - lo) / step)) + 1)

    A, Ac = lin(a0, a1, 0.5 * D), lin(a0, a1, 1.0 * D)
    B, Bc = lin(b0, b1, 1.0 * D), lin(b0, b1, 2.0 * D)
    lat = c in {"CY", "Cl", "Cn", "CC"}
    used = uses.get(c, set())
    nck = 4000
    a, b = _grid(A, B)
    ca, cb = rng.uniform(a0, a1, nck), rng.uniform(b0, b1, nck)
    out = [("static", {"alpha": a, "beta": b, "z": tab(c, alpha=a, beta=b)},
            {"alpha": ca, "beta": cb, "z": tab(c, alpha=ca, beta=cb)},
            ["alpha", "beta"], {"alpha": plan.static_alpha_order, "beta": plan.static_beta_order},
            "beta" if lat else None)]  # fmt: skip
    for e in surfaces:
        if e.name not in used:
            continue
        e0, e1 = plan.erange(e)
        E = lin(e0, e1, 2.0 * D)
        a, b, d = _grid(Ac, Bc, E)
        z = tab(c, alpha=a, beta=b, **{e.name: d}) - tab(c, alpha=a, beta=b)
        ca, cb = rng.uniform(a0, a1, nck), rng.uniform(b0, b1, nck)
        cd = rng.uniform(e0, e1, nck)
        cz = tab(c, alpha=ca, beta=cb, **{e.name: cd}) - tab(c, alpha=ca, beta=cb)
        out.append((e.name, {"alpha": a, "beta": b, e.name: d, "z": z},
                    {"alpha": ca, "beta": cb, e.name: cd, "z": cz},
                    ["alpha", "beta", e.name],
                    {"alpha": 6, "beta": 3, e.name: plan.effector_orders.get(e.name, 3)},
                    e.name))  # fmt: skip
    for r, (r0, r1) in plan.rates.items():
        if r not in used:
            continue
        R = np.linspace(r0, r1, 21)
        a, rr = _grid(A, R)
        z = tab(c, alpha=a, **{r: rr}) - tab(c, alpha=a)
        ca, cr = rng.uniform(a0, a1, nck), rng.uniform(r0, r1, nck)
        cz = tab(c, alpha=ca, **{r: cr}) - tab(c, alpha=ca)
        out.append((r, {"alpha": a, r: rr, "z": z}, {"alpha": ca, r: cr, "z": cz},
                    ["alpha", r], {"alpha": 6, r: 3}, r))  # fmt: skip
    return out


def build(plan: Plan, rng: np.random.Generator, verbose: bool = True) -> tuple[AircraftSpec, dict]:
    """Identify every coefficient of ``plan``; returns the new spec and fit statistics."""
    ref = reference_spec(plan)
    tab = TableModel(ref)
    axes = ref.aerodynamics.axes
    uses: dict[str, set[str]] = {}
    for c, comps in ref.aerodynamics.coefficients.items():
        uses[c] = set().union(*(comp.input_names() for comp in comps)) if comps else set()
    surfaces = [e for e in ref.effectors if e.unit == "angle"]
    new_coefs: dict[str, list] = {}
    stats: dict[str, dict] = {}
    for c in COEFFICIENTS[axes]:
        coef_rms = _rms(tab(c, **_box_points(plan, surfaces, rng, N_CHECK)))
        comps, detail = [], {}
        for label, data, check, inputs, orders, seed in _parts(c, ref, plan, tab, uses,
                                                               surfaces, rng):  # fmt: skip
            budget = plan.budgets.get(f"{c}.{label}", plan.budget_percent) / 100 * coef_rms
            share = _rms(check["z"])
            if share < 1e-9 * max(coef_rms, 1e-300):
                continue
            if label != "static" and share <= budget:
                detail[label] = {"kind": "dropped", "terms": 0,
                                 "error_percent": round(100 * share / coef_rms, 3)}  # fmt: skip
                continue
            t0 = time.perf_counter()
            comp, err, kind = _fit(data, check, inputs, orders, seed, budget, plan,
                                   label=f"{c}_{label}")  # fmt: skip
            comps.append(comp)
            detail[label] = {"kind": kind, "terms": _n_terms(comp),
                             "error_percent": round(100 * err / coef_rms, 3)}  # fmt: skip
            if verbose:
                print(f"    {c} {label:9s} share {100 * share / coef_rms:6.2f} %  {kind:10s} "
                      f"{_n_terms(comp):3d} terms  error {100 * err / coef_rms:5.2f} %  "
                      f"({time.perf_counter() - t0:.1f} s)", flush=True)  # fmt: skip
        new_coefs[c] = comps
        stats[c] = {"components": detail}
    box = {"alpha": list(plan.alpha), "beta": list(plan.beta), **{k: list(v) for k, v in
           plan.rates.items()}, **{e.name: list(plan.erange(e)) for e in surfaces}}  # fmt: skip
    data = ref.to_dict()
    data["name"] = plan.name
    data["description"] = plan.description
    data["units"] = {"system": "US", "angles": "rad"}
    aero = data["aerodynamics"]
    aero["coefficients"] = {}
    for c, comps in new_coefs.items():
        out = []
        for comp in comps:
            validity = {k: box[k] for k in sorted(comp.input_names()) if k in box}
            d = comp.model_copy(update={"validity": validity}).model_dump(
                mode="json", exclude_none=True
            )
            out.append(d)
        aero["coefficients"][c] = out
    data["provenance"] = (
        f"Identified by upsetlab scripts/build_models.py from the reference model "
        f"'{ref.name}' ({ref.provenance.splitlines()[0] if ref.provenance else ''})"
    )
    spec = AircraftSpec.from_dict(data)
    stats_all = evaluate(spec, ref, plan, np.random.default_rng(SEED + 1))
    for c in stats:
        stats[c].update(stats_all[c])
    return spec, {"box": box, "coefficients": stats}


def evaluate(spec: AircraftSpec, ref: AircraftSpec, plan: Plan, rng, n: int = N_CHECK) -> dict:
    """Whole-coefficient error (% of rms) and conditioning on random points of the box."""
    surfaces = [e for e in ref.effectors if e.unit == "angle"]
    pts = _box_points(plan, surfaces, rng, n)
    tab, fitted = TableModel(ref), TableModel(spec)
    out = {}
    for c in COEFFICIENTS[ref.aerodynamics.axes]:
        zt, zp = tab(c, **pts), fitted(c, **pts)
        rms = _rms(zt)
        mag = fitted.magnitude(c, **pts)
        out[c] = {"rms": rms, "error_percent": 100 * _rms(zp - zt) / max(rms, 1e-12),
                  "conditioning": float(np.max(mag) / max(rms, 1e-12)),
                  "terms": sum(_n_terms(k) for k in spec.aerodynamics.coefficients[c])}  # fmt: skip
    return out


def header(plan: Plan, stats: dict, seconds: float) -> str:
    box = stats["box"]
    total = sum(s["terms"] for s in stats["coefficients"].values())
    lines = [
        f"{plan.description}, alpha {plan.alpha[0] / D:g}..{plan.alpha[1] / D:g} deg, beta "
        f"+-{plan.beta[1] / D:g} deg",
        "",
        "GENERATED FILE - do not edit. Regenerate with: python scripts/build_models.py "
        f"{plan.name}   (about {seconds:.0f} s)",
        f"Identified from the reference table model '{plan.name}-tables' (data in ../shared/data,",
        "not copied here) by multivariate orthogonal functions (upsetlab.ident.mof, forward",
        "selection, fewest terms meeting an error budget per part); parts the stall makes too",
        "nonlinear for one polynomial are Gaussian-blended in alpha (pieces fitted in alpha-c_i).",
        "Validity box (rad; rates non-dimensional): "
        + ", ".join(f"{k} [{v[0]:.4g}, {v[1]:.4g}]" for k, v in box.items()),
        f"Fit error of each coefficient vs the tables on {N_CHECK:,} random points of the box",
        "(every input varied; rms error, % of the rms coefficient), terms, and conditioning",
        "(max sum|terms| / rms coefficient):",
    ]
    for c, s in stats["coefficients"].items():
        kinds = ", ".join(f"{k}:{v['kind'][0]}{v['terms']}" for k, v in s["components"].items()
                          if v["kind"] != "dropped")  # fmt: skip
        lines.append(f"  {c}: {s['error_percent']:.2f} %, {s['terms']} terms, "
                     f"cond {s['conditioning']:.0f}  ({kinds})")  # fmt: skip
    lines.append(f"Total {total} terms. Mass, geometry, effectors and engines as in the reference")
    lines.append("model; sign conventions and limits as there (see its provenance).")
    return "\n".join(lines)


def main(argv: list[str]) -> int:
    names = argv or list(PLANS)
    for name in names:
        plan = PLANS[name]
        rng = np.random.default_rng(SEED)
        t = time.perf_counter()
        spec, stats = build(plan, rng)
        dt = time.perf_counter() - t
        path = spec.save(OUT / f"{name}.yaml", header=header(plan, stats, dt))
        print(f"{name}: wrote {path} in {dt:.1f} s")
        for c, s in stats["coefficients"].items():
            print(f"  {c}: {s['error_percent']:.2f} % of rms {s['rms']:.4g}, {s['terms']} terms, "
                  f"conditioning {s['conditioning']:.3g}")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
