"""Time per trim and per linearization; scipy.optimize.least_squares (finite differences) as a peer.

Run: ``python benchmarks/trim.py [--repeat N]``. For each model and motion it trims with
:func:`upsetlab.analysis.trim` (Newton, exact Jacobian) and with
:func:`scipy.optimize.least_squares` on the same scaled equations (``Equilibrium.residual``)
with finite-difference Jacobians from the same first guess, and prints a table with ratios.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from scipy.optimize import least_squares

from upsetlab.analysis import climb, level, sideslip, trim, turn
from upsetlab.analysis.equilibrium import Equilibrium, guess_states
from upsetlab.catalog import load_model


def _best(fn, repeat):
    ts = []
    out = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        ts.append(time.perf_counter() - t0)
    return min(ts), out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--repeat", type=int, default=20)
    args = ap.parse_args()
    rows = []
    for name, V in (("f16", 502.0), ("gtm", 100.0), ("f16-tables", 502.0), ("gtm-tables", 100.0)):
        model = load_model(name)
        motions = {
            "level": level(V),
            "climb": climb(V, 0.05),
            "turn": turn(V, 0.1),
            "sideslip": sideslip(V, 0.05),
        }
        for kind, mot in motions.items():
            trim(model, mot)  # warm-up
            t_trim, res = _best(lambda mot=mot, model=model: trim(model, mot), args.repeat)
            t_lin, _ = _best(lambda res=res: res.linearize(), args.repeat)
            eq = Equilibrium(model, mot)
            y0 = guess_states(eq, 0.05)

            def peer(eq=eq, y0=y0):
                return least_squares(eq.residual, y0, x_scale=eq.y_scale, method="trf",
                                     xtol=1e-15, ftol=1e-15, gtol=1e-15, max_nfev=2000)  # fmt: skip

            t_ls, ls = _best(peer, max(3, args.repeat // 4))
            rows.append((name, kind, t_trim, res.iterations, res.residual, t_lin, t_ls,
                         ls.nfev, float(np.linalg.norm(ls.fun)),
                         float(np.max(np.abs(ls.x - res.y) / eq.y_scale))))  # fmt: skip
    hdr = (f"{'model':<12}{'motion':<10}{'trim ms':>9}{'it':>4}{'residual':>10}{'lin ms':>8}"
           f"{'lsq ms':>9}{'nfev':>6}{'lsq resid':>11}{'lsq/trim':>9}"
           f"{'|dy| scaled':>12}")  # fmt: skip
    print(hdr)
    print("-" * len(hdr))
    for r in rows:
        name, kind, tt, it, rs, tl, tq, nf, rq, dy = r
        print(f"{name:<12}{kind:<10}{tt * 1e3:>9.2f}{it:>4}{rs:>10.1e}{tl * 1e3:>8.3f}"
              f"{tq * 1e3:>9.2f}{nf:>6}{rq:>11.1e}{tq / tt:>9.1f}{dy:>12.1e}")  # fmt: skip
    print(
        "\ntrim: Newton with exact CasADi Jacobian (upsetlab); lsq: scipy least_squares "
        "(trf, 2-point finite differences) on the same scaled residual and first guess."
    )
    print(
        f"target <= 20 ms per trim on the polynomial models (f16, gtm) "
        f"(mean trim {1e3 * np.mean([r[2] for r in rows]):.2f} ms)."
    )


def fixed_costs(repeat: int = 5) -> None:
    """Trim at new set points (no recompile) against the first trim, per model."""
    from upsetlab.model.compiled import compile_model

    print("\nfixed costs: a trim at a speed not trimmed before (median of the new speeds)")
    hdr = (f"{'model':<12}{'first trim ms':>15}{'new speed ms':>14}{'same speed ms':>15}"
           f"{'fresh compile ms':>18}{'target':>9}")  # fmt: skip
    print(hdr)
    print("-" * len(hdr))
    from upsetlab.catalog import load_spec

    for name, V in (("f16", 502.0), ("gtm", 100.0), ("f16-tables", 502.0), ("gtm-tables", 100.0)):
        model = compile_model(load_spec(name))
        t0 = time.perf_counter()
        trim(model, level(V))
        t_first = time.perf_counter() - t0
        new = []
        for k in range(1, 4 * repeat + 1):  # every speed new: the set point changes each time
            t0 = time.perf_counter()
            trim(model, level(V * (1.0 + 0.01 * k)))
            new.append(time.perf_counter() - t0)
        t_same, _ = _best(lambda model=model, V=V: trim(model, level(V)), repeat)
        fresh = []
        for _ in range(2):  # peer: the same trim on a model compiled just before (empty cache)
            m2 = compile_model(load_spec(name))
            t0 = time.perf_counter()
            trim(m2, level(V * 1.015))
            fresh.append(time.perf_counter() - t0)
        print(f"{name:<12}{t_first * 1e3:>15.2f}{np.median(new) * 1e3:>14.2f}"
              f"{t_same * 1e3:>15.2f}{min(fresh) * 1e3:>18.2f}{'<= 2 ms':>9}")  # fmt: skip


if __name__ == "__main__":
    main()
    fixed_costs()
