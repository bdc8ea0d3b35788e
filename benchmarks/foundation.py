"""Foundation benchmark: compile time, f and f+Jacobian per call, batches, simulation speed.

Run: ``python benchmarks/foundation.py``. Prints one table per model (the F-16 of Stevens &
Lewis tables is the reference case; targets from the foundation issue are shown beside the
numbers). The peer in the same run is CasADi's ordinary call path (``Function.__call__``) and
its ``map`` for batches, against which the project's buffered calls and NumPy batches are
compared.
"""

from __future__ import annotations

import math
import sys
import time

import numpy as np


def best_of(fn, repeat: int = 5, number: int = 1) -> float:
    best = math.inf
    for _ in range(repeat):
        t = time.perf_counter()
        for _ in range(number):
            fn()
        best = min(best, (time.perf_counter() - t) / number)
    return best


FAB: dict[str, float] = {}  # f + A + B per call of each model (for the comparison at the end)


def bench(name: str, spec_loader, x0: dict, u0: dict) -> list[tuple[str, str, str, str]]:
    from upsetlab.model.compiled import compile_model
    from upsetlab.sim import simulate

    rows = []
    t = time.perf_counter()
    spec = spec_loader()
    t_spec = time.perf_counter() - t
    t = time.perf_counter()
    model = compile_model(spec)
    t_compile = time.perf_counter() - t
    rows.append(("load spec", f"{t_spec * 1e3:.1f} ms", "", ""))
    rows.append(("compile (both systems)", f"{t_compile:.3f} s", "<= 3 s", ""))
    s = model.steady
    x = s.vector("x", {"theta": x0["alpha"], "u": x0["V"] * math.cos(x0["alpha"]),
                       "w": x0["V"] * math.sin(x0["alpha"])})  # fmt: skip
    u = s.vector("u", u0)
    p = s.nominal
    t_f = best_of(lambda: s.f(x, u, p), number=2000)
    t_f_peer = best_of(lambda: s._fun["f"](x, u, p), number=500)
    rows.append(("f per call", f"{t_f * 1e6:.1f} us", "", f"{t_f_peer / t_f:.1f}x vs ca call"))
    t_fj = best_of(lambda: s.jacobians(x, u, p), number=1000)
    FAB[name] = t_fj
    t_fj_peer = best_of(lambda: s._fun["fjac"](x, u, p), number=300)
    rows.append(("f + A + B per call", f"{t_fj * 1e6:.1f} us", "<= 50 us",
                 f"{t_fj_peer / t_fj:.1f}x vs ca call"))  # fmt: skip
    n = 100_000
    rng = np.random.default_rng(0)
    X = x[None, :] + rng.normal(size=(n, s.nx)) * np.r_[[0.02] * 6, [5.0] * 3]
    U = np.broadcast_to(u, (n, s.nu))
    t_b = best_of(lambda: s.batch_f(X, U), repeat=3)
    s.batch_f_casadi(X[:10], U[:10])
    t_bc = best_of(lambda: s.batch_f_casadi(X, U), repeat=2)
    rows.append(("batch f, 1e5 points (NumPy)", f"{t_b / n * 1e6:.2f} us/pt", "<= 2 us/pt",
                 f"{t_bc / t_b:.1f}x vs ca map"))  # fmt: skip
    rows.append(("batch f, 1e5 points (ca map)", f"{t_bc / n * 1e6:.2f} us/pt", "", ""))
    init = {"V": x0["V"], "alpha": x0["alpha"], "theta": x0["alpha"], "h": x0.get("h", 1000.0)}
    simulate(model, init, u0, 1.0, dt=0.01)  # builds the stepper
    t_sim = best_of(lambda: simulate(model, init, u0, 60.0, dt=0.01), repeat=3)
    rows.append(("simulate 60 s @ 100 Hz (rk4, VM)", f"{t_sim * 1e3:.1f} ms",
                 ">= 2000x", f"{60.0 / t_sim:.0f}x real time"))  # fmt: skip
    try:
        t = time.perf_counter()
        simulate(model, init, u0, 1.0, dt=0.01, jit=True)
        t_jit = time.perf_counter() - t
        t_simj = best_of(lambda: simulate(model, init, u0, 60.0, dt=0.01, jit=True), repeat=3)
        rows.append(("  rk4 JIT (C compiled) first call", f"{t_jit:.2f} s", "", "compile"))
        rows.append(("simulate 60 s @ 100 Hz (rk4, JIT)", f"{t_simj * 1e3:.1f} ms",
                     ">= 2000x", f"{60.0 / t_simj:.0f}x real time"))  # fmt: skip
    except Exception as exc:  # noqa: BLE001 - no C compiler: report, do not fail
        rows.append(("simulate (rk4, JIT)", "n/a", "", f"{type(exc).__name__}: {exc}"[:60]))
    t_ad = best_of(lambda: simulate(model, init, u0, 60.0, dt=0.01, method="RK45"), repeat=1)
    rows.append(("simulate 60 s (RK45 adaptive)", f"{t_ad * 1e3:.0f} ms", "",
                 f"{60.0 / t_ad:.0f}x real time"))  # fmt: skip
    return rows


def main() -> int:
    from rich.console import Console
    from rich.table import Table

    from upsetlab import reference as ref

    if not ref.refdata_available():
        print("reference data absent: nothing to benchmark (set UPSETLAB_REFDATA)")
        return 0
    only = sys.argv[1:]  # optional substrings of the titles to run
    cases = [
        ("F-16 (f16-tables, linear extrapolation)", ref.f16_stevens_lewis,
         {"V": 502.0, "alpha": 0.03691, "h": 1000.0},
         {"throttle": 0.1385, "elevator": math.radians(-0.7588)}),
        ("GTM (gtm-tables)", ref.gtm_designsim,
         {"V": 100.0, "alpha": 0.169, "h": 1000.0},
         {"thrust": 5.9, "elevator": -0.036}),
        ("GTM (gtm-tables-smooth, bspline)", lambda: ref.gtm_designsim(interpolation="bspline"),
         {"V": 100.0, "alpha": 0.169, "h": 1000.0},
         {"thrust": 5.9, "elevator": -0.036}),
    ]  # fmt: skip
    cases = [c for c in cases if not only or any(o in c[0] for o in only)]
    console = Console()
    for title, loader, x0, u0 in cases:
        table = Table(title=title)
        for col in ("measure", "value", "target", "ratio / note"):
            table.add_column(col)
        for row in bench(title, loader, x0, u0):
            table.add_row(*row)
        console.print(table)
    lin, spl = FAB.get("GTM (gtm-tables)"), FAB.get("GTM (gtm-tables-smooth, bspline)")
    if lin and spl:
        console.print(
            f"f + A + B: gtm-tables-smooth {spl * 1e6:.1f} us, gtm-tables {lin * 1e6:.1f} us "
            f"(B-spline lookups {spl / lin:.2f}x the linear ones, same data, same process)"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
