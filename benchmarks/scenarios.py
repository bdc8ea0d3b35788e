"""Closed-loop Monte Carlo sweep of GTM aileron failures: in-process loop against Dask.

Run: ``python benchmarks/scenarios.py [--cases 1000] [--duration 30]``. Each case is the
scenario ``examples/scenarios/gtm_aileron_sweep.yaml``: the GTM trimmed level at 100 ft/s and
1000 ft, the aileron sticks at the sampled position (uniform in -8..+8 deg) at the case's
failure time (a grid of 10 values from 1 to 5.5 s), the regulator (V, gamma, psi_dot with
thrust, elevator and rudder; LQ with integral action scheduled on the stuck position, designed
once here and read from its file by every case) engages 1 s after the failure, the sensors
add noise that follows the case's seed, and the run goes on to 30 s (RK4 at 0.01 s, compiled
closed loop); then the recovery metrics. The cases run in this process (a plain loop), on a
``distributed`` LocalCluster of 1 worker and of 2 workers (single-threaded processes). The
table gives the wall time, the time per case, the speed-up of 2 workers against 1 and whether
the three tables are identical (each case's seed is its own); the load average of the machine
(``os.getloadavg``) is printed before and after each row, since the cores are shared.
BLAS is pinned to one thread (small matrices).
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
import warnings
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
# this folder holds benchmarks/control.py: keep it from shadowing python-control (`control`)
_HERE = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _HERE]

import numpy as np  # noqa: E402

from upsetlab.scenario.cases import ScenarioCase, set_path  # noqa: E402
from upsetlab.scenario.spec import Scenario  # noqa: E402
from upsetlab.scenario.sweep import Sweep, run_sweep  # noqa: E402

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "scenarios" / "gtm_aileron_sweep.yaml"
REACTION = 1.0  # s from the failure to the engagement


class ReactionCase(ScenarioCase):
    """A sweep case whose regulator engages ``REACTION`` s after the sampled failure time."""

    def scenario(self, values, seed):
        data = __import__("copy").deepcopy(self.data)
        for n, v in values.items():
            set_path(data, self.paths[n], v)
        data["timeline"][1]["at"] = round(float(values["failure.time"]) + REACTION, 6)
        data["seed"] = int(seed)
        return Scenario.from_dict(data, source="case")

    def __call__(self, values, seed):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # flags are in the rows (outside_range...)
            return super().__call__(values, seed)


def _base(duration: float, folder: Path) -> Scenario:
    """The example with the regulator designed once and saved (cases read the file)."""
    from upsetlab.scenario import engage as eg

    sc = Scenario.load(EXAMPLE)
    data = sc.to_dict()
    data["end"]["duration"] = duration
    t0 = time.perf_counter()
    from upsetlab.catalog import load_model

    model = load_model("gtm")
    c = sc.controller
    x = np.zeros(model.sim.nx)
    x[model.sim.index_x["h"]] = 1000.0
    params = {"aileron.stuck": 1.0, "aileron.position": 0.0}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        reg, _, _ = eg.resolve_controller(model, c, params=params, x=x, u=np.zeros(4),
                                          trim_outputs=None, base_dir=None, given=None,
                                          previous=None, t=0.0)  # fmt: skip
    path = folder / "regulator.yaml"
    reg.save(path)
    print(f"regulator: {reg.message}; designed in {time.perf_counter() - t0:.1f} s")
    data.pop("controller")
    data["timeline"][1] = {"at": 3.0, "engage": {"file": str(path)}}
    return Scenario.from_dict(data)


def _batched(fn: ReactionCase, sweep: Sweep, block: int = 100):
    """The sweep's cases batched in this process (:func:`upsetlab.scenario.batch.run_scenarios`,
    ``block`` cases at a time), as a table like the sweep's."""
    import pandas as pd

    from upsetlab.scenario.batch import run_scenarios

    cases = sweep.cases().to_dict(orient="records")
    out = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for k in range(0, len(cases), block):
            part = cases[k : k + block]
            scs = [fn.scenario({n: c[n] for n in fn.paths}, int(c["seed"])) for c in part]
            for c, res in zip(part, run_scenarios(scs), strict=True):
                row = {"case": c["case"], **res.metrics.to_row()}
                row["stop_reason"], row["success"] = res.stop_reason, res.success
                out.append(row)
    return pd.DataFrame(out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--cases", type=int, default=1000)
    ap.add_argument("--duration", type=float, default=30.0)
    ap.add_argument("--runners", default="batch,loop,1,2",
                    help="batch, loop and/or worker counts")  # fmt: skip
    args = ap.parse_args()
    n_times = 10
    times = [round(1.0 + 0.5 * k, 6) for k in range(n_times)]
    sweep = Sweep(grid={"failure.time": times},
                  sample={"failure.position": ("uniform", -np.radians(8.0), np.radians(8.0))},
                  samples=max(1, args.cases // n_times), seed=2026)  # fmt: skip
    with tempfile.TemporaryDirectory() as tmp:
        base = _base(args.duration, Path(tmp))
        fn = ReactionCase(base, ["failure.time", "failure.position"])
        t0 = time.perf_counter()
        fn({"failure.time": 2.0, "failure.position": 0.05}, 1)  # compile/load once here
        print(f"first case in this process (closed loop built, C code loaded): "
              f"{time.perf_counter() - t0:.2f} s")  # fmt: skip
        rows, tables = [], {}
        batched = None
        if "batch" in args.runners.split(","):
            load0 = os.getloadavg()[0]
            t0 = time.perf_counter()
            batched = _batched(fn, sweep)
            wall = time.perf_counter() - t0
            ok = float(batched["recovered"].mean())
            rows_b = ("batched, this process", sweep.size, wall, wall / sweep.size, ok, load0,
                      os.getloadavg()[0])  # fmt: skip
            print(f"  batched: {wall:.1f} s", flush=True)
        for r in args.runners.split(","):
            if r == "batch":
                continue
            label = "loop (this process)" if r == "loop" else f"LocalCluster, {r} worker(s)"
            kw = {} if r == "loop" else {"scheduler": "local", "n_workers": int(r)}
            load0 = os.getloadavg()[0]
            t0 = time.perf_counter()
            res = run_sweep(fn, sweep, **kw)
            wall = time.perf_counter() - t0
            load1 = os.getloadavg()[0]
            tables[label] = res.table
            ok = float(res.table["recovered"].mean()) if "recovered" in res.table else 0.0
            rows.append((label, sweep.size, wall, wall / sweep.size, ok, load0, load1))
            bad = res.table[res.table["status"] != 0]
            print(f"  {label}: {wall:.1f} s; {len(bad)} case(s) failed", flush=True)
            for msg in bad["message"].unique()[:3]:
                print(f"    failed: {msg}")
    labels = list(tables)
    same = all(tables[k].equals(tables[labels[0]]) for k in labels)
    if batched is not None:
        rows.insert(0, rows_b)
    print(f"\n{sweep.size} closed-loop GTM aileron-failure cases, {args.duration:g} s each "
          "(RK4 0.01 s, regulator engaged 1 s after the failure, noisy sensors)")  # fmt: skip
    print(f"{'runner':28s} {'cases':>6s} {'wall s':>8s} {'ms/case':>8s} {'recov.':>7s} "
          f"{'load before':>11s} {'load after':>10s}")  # fmt: skip
    for label, n, wall, per, ok, l0, l1 in rows:
        print(f"{label:28s} {n:6d} {wall:8.1f} {per * 1e3:8.1f} {ok:7.3f} {l0:11.2f} {l1:10.2f}")
    w = {row[0]: row[2] for row in rows}
    one, two = "LocalCluster, 1 worker(s)", "LocalCluster, 2 worker(s)"
    if one in w and two in w:
        print(f"speed-up 2 workers / 1 worker: {w[one] / w[two]:.2f}x "
              f"(on {os.cpu_count()} cores shared with other work)")  # fmt: skip
    print(f"tables identical across runners (by seed): {same}")
    if batched is not None and labels:
        ref = tables[labels[0]]
        num = [c for c in batched.columns if c in ref.columns and ref[c].dtype.kind == "f"]
        a, b = batched[num].to_numpy(float), ref[num].to_numpy(float)
        d = np.nanmax(np.abs(a - b) / (1.0 + np.abs(b)))
        same_b = all((batched[c] == ref[c]).all() for c in ("recovered", "ground_contact"))
        print(f"batched against {labels[0]}: largest relative difference of the metrics "
              f"{d:.1e}; recovered/ground contact the same in every case: {same_b}")  # fmt: skip
    t = tables[labels[0]] if labels else batched
    print(
        f"recovered {int(t['recovered'].sum())}/{len(t)}; ground contact "
        f"{int(t['ground_contact'].sum())}; altitude lost median "
        f"{t['altitude_lost'].median():.1f} ft, max {t['altitude_lost'].max():.1f} ft; "
        f"rudder saturated > 0 s in {int((t['saturation_time.rudder'] > 0).sum())} cases"
    )


if __name__ == "__main__":
    main()
