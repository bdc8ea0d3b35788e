"""Monte Carlo sweep of GTM aileron failures: in-process loop against a Dask LocalCluster.

Run: ``python benchmarks/scenarios.py [--cases N] [--duration S]``. Each case trims the GTM in
level flight at 100 ft/s and 1000 ft, runs open loop until the failure time, sticks the
aileron at the sampled position and runs on to the end (RK4, 0.01 s), and computes the
recovery metrics. The cases run in this process (a plain loop), on a ``distributed``
LocalCluster of 1 worker and of 2 workers; the table gives the time per case, the speed-up of
2 workers against 1, and checks that all three tables are identical (each case's seed is its
own). BLAS is pinned to one thread (small matrices).
"""

from __future__ import annotations

import argparse
import functools
import os
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from upsetlab.scenario.sweep import Sweep, run_sweep  # noqa: E402


@functools.cache
def _gtm_trim():
    from upsetlab.analysis import level, trim
    from upsetlab.catalog import load_model

    gtm = load_model("gtm")
    return gtm, trim(gtm, level(100.0, 1000.0))


class AileronFailure:
    """Case function: aileron sticks at ``position`` (rad) at ``failure_time`` (s)."""

    def __init__(self, duration: float) -> None:
        self.duration = duration

    def __call__(self, values, seed):
        from upsetlab.scenario.metrics import recovery_metrics
        from upsetlab.sim import simulate

        gtm, tr = _gtm_trim()
        u = dict(tr.controls)
        t1 = float(values["failure_time"])
        a = simulate(gtm, tr.sim_state(), u, t1, dt=0.01)
        x1 = np.array([a.states[n][-1] for n in gtm.sim.states])
        stuck = {"aileron.stuck": 1.0, "aileron.position": float(values["position"])}
        b = simulate(gtm, x1, u, self.duration - t1, dt=0.01, params=stuck)
        m = recovery_metrics(b, gtm)
        return {"altitude_lost": m.altitude_lost, "peak_bank": m.peak_bank,
                "peak_alpha": m.peak_alpha, "ground_contact": m.ground_contact,
                "t_end": t1 + float(b.time[-1])}  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--cases", type=int, default=200)
    ap.add_argument("--duration", type=float, default=30.0)
    args = ap.parse_args()
    n_times = 5
    sweep = Sweep(grid={"failure_time": list(np.linspace(1.0, 5.0, n_times))},
                  sample={"position": ("uniform", 0.0, np.radians(10.0))},
                  samples=max(1, args.cases // n_times), seed=2026)  # fmt: skip
    fn = AileronFailure(args.duration)
    _gtm_trim()  # compile once here so the loop is not charged for it
    rows, tables = [], {}
    runners = (
        ("loop (this process)", {}),
        ("LocalCluster, 1 worker", {"scheduler": "local", "n_workers": 1}),
        ("LocalCluster, 2 workers", {"scheduler": "local", "n_workers": 2}),
    )
    for label, kw in runners:
        t0 = time.perf_counter()
        res = run_sweep(fn, sweep, **kw)
        wall = time.perf_counter() - t0
        tables[label] = res.table
        rows.append((label, sweep.size, wall, wall / sweep.size, res.success_rate))
    base = tables["LocalCluster, 1 worker"]
    same = all(t.equals(base) for t in tables.values())
    print(f"{sweep.size} GTM aileron-failure cases, {args.duration:g} s each (RK4 0.01 s)")
    print(f"{'runner':26s} {'cases':>6s} {'wall s':>8s} {'ms/case':>8s} {'ok':>5s}")
    for label, n, wall, per, ok in rows:
        print(f"{label:26s} {n:6d} {wall:8.2f} {per * 1e3:8.1f} {ok:5.2f}")
    w1, w2 = rows[1][2], rows[2][2]
    print(f"speed-up 2 workers / 1 worker: {w1 / w2:.2f}x; tables identical: {same}")
    t = tables["loop (this process)"]
    print(
        f"ground contact in {int(t['ground_contact'].sum())}/{len(t)} cases; "
        f"median altitude lost {t['altitude_lost'].median():.0f} ft"
    )


if __name__ == "__main__":
    main()
