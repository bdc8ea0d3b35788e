"""Continuation benchmark: special points, location error, evaluations and time per method.

Run: ``python benchmarks/continuation.py``.  Peers (AUTO-07p, xpplab) are benchmark-only and
reported as skipped with a note when absent.
"""

from __future__ import annotations

import shutil
import time

import numpy as np

from upsetlab.continuation import continuation, switch_branch
from upsetlab.continuation import examples as ex

R = ex.REFERENCE
Y3 = [1.446, 2.744, 3.11, 2.54, 1.446, 2.744]

# name, fun, y0, mu0, range, args, direction, options, {kind: reference values}
PROBLEMS = [
    ("cusp", ex.cusp, [0.0], 0.0, (-1, 1), (1.0,), 1, None, {"fold": [R["cusp"]["fold_mu"]]}),
    (
        "ab p2=17",
        ex.ab,
        [0, 0],
        0.0,
        (0, 0.25),
        (17.0, 3.0),
        1,
        None,
        {"fold": R["ab17"]["fold"], "hopf": R["ab17"]["hopf"]},
    ),
    (
        "ab p2=18",
        ex.ab,
        [0, 0],
        0.0,
        (0, 0.25),
        (18.0, 3.0),
        1,
        None,
        {"fold": R["ab18"]["fold"], "hopf": R["ab18"]["hopf"]},
    ),
    ("lorenz", ex.lorenz, [0, 0, 0], 0.5, (0, 30), (), 1, None, {"branch-point": [1.0]}),
    (
        "bratu N=51",
        ex.bratu_fd,
        np.zeros(49),
        0.0,
        (0, 4),
        (),
        1,
        {"max_steps": 120},
        {"fold": [R["bratu51"]["fold"]]},
    ),
    (
        "enz",
        ex.enz,
        [0, 0],
        0.0,
        (0, 40),
        (),
        1,
        {"ds_max": 1.0},
        {"fold": R["enz"]["fold_sym"], "branch-point": R["enz"]["bp_sym"]},
    ),
    ("pp2", ex.pp2, [0, 0], 0.0, (0, 1), (), 1, None, {"branch-point": [0.6]}),
    (
        "brusselator3",
        ex.brusselator3,
        Y3,
        1.435,
        (0, 2),
        (),
        -1,
        {"max_steps": 400},
        {"fold": R["brusselator3"]["fold"]},
    ),
]


def err(found: list[float], ref: list[float]) -> tuple[int, float]:
    n, worst = 0, 0.0
    for r in ref:
        d = min((abs(f - r) / abs(r) for f in found), default=np.inf)
        if d < 1e-6:
            n += 1
            worst = max(worst, d)
    return n, worst


def main() -> None:
    print(
        f"{'problem':14s} {'method':13s} {'found/ref':>9s} {'max rel err':>11s} "
        f"{'nfev':>6s} {'njev':>6s} {'nd2':>5s} {'nd3':>5s} {'pts':>5s} {'ms':>8s}  stop"
    )
    for name, f, y0, mu0, rng, args, d, opts, refs in PROBLEMS:
        for method in ("arclength", "kwatny-chang", "nrs", "natural"):
            best = np.inf
            for _ in range(3):
                t = time.perf_counter()
                b = continuation(
                    f, y0, mu0, rng, method=method, args=args, direction=d, options=opts
                )
                best = min(best, time.perf_counter() - t)
            nf = nr = 0
            worst = 0.0
            for kind, ref in refs.items():
                k, w = err([p.mu for p in b.points(kind) if p.converged], ref)
                nf += k
                nr += len(ref)
                worst = max(worst, w)
            c = b.counts
            print(
                f"{name:14s} {method:13s} {nf:>4d}/{nr:<4d} {worst:11.1e} {c['nfev']:6d} "
                f"{c['njev']:6d} {c['nd2ev']:5d} {c['nd3ev']:5d} {len(b):5d} "
                f"{best * 1e3:8.1f}  {b.stop_reason[:60]}"
            )
    # Lorenz Hopf after branch switching
    b = continuation(ex.lorenz, [0, 0, 0], 0.5, (0, 30))
    t = time.perf_counter()
    b2 = switch_branch(b, b.points("branch-point")[0], mu_range=(0, 30))
    dt = time.perf_counter() - t
    k, w = err([p.mu for p in b2.points("hopf")], [470 / 19])
    print(
        f"{'lorenz (BP sw)':14s} {'arclength':13s} {k:>4d}/1    {w:11.1e} "
        f"{b2.counts['nfev']:6d} {b2.counts['njev']:6d} {'':5s} {'':5s} {len(b2):5d} "
        f"{dt * 1e3:8.1f}  hopf after switch"
    )
    print()
    print("peers:")
    if shutil.which("auto") or shutil.which("auto-07p"):
        print(
            "  AUTO-07p: installed, but the ab run through its Python CLUI is not wired up "
            "in this script yet (skipped)"
        )
    else:
        print("  AUTO-07p: not installed (apt-get install -y auto-07p gfortran); skipped")
    try:
        import xpplab  # noqa: F401

        print("  xpplab: importable, but its AUTO engine is not wired up yet (skipped)")
    except ImportError:
        print("  xpplab: not installed in this environment (pip install xpplab); skipped")


if __name__ == "__main__":
    main()
