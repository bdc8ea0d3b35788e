"""Benchmark of the bifurcation layer on the smooth GTM: branch, envelope, demo, natural steps.

Run ``python benchmarks/bifurcation.py``. Prints one table:

* a level-flight branch in V (``continue_trim``, pseudo-arclength, ``ds_max`` small so the
  branch has at least 200 points) with stability and the diagnosis of its folds, timed after
  a first (compiling) run; target <= 1 s;
* the same branch by natural-parameter Newton stepping (``method="natural"``), as a peer:
  where it stops;
* a maneuverability envelope (V, gamma), grid sweep + two-parameter continuation; target
  <= 30 s;
* ``upsetlab demo`` end to end in a subprocess; target <= 60 s;
* fixed costs: a short ``continue_trim`` on a freshly compiled model, then the same call again
  (its continuation problem is cached per model and values; target <= 0.1 s), and
  ``upsetlab --help`` in a subprocess (target <= 0.3 s) beside a bare Python start.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time


def _timed(fn) -> float:
    t = time.perf_counter()
    fn()
    return time.perf_counter() - t


def main(model_name: str = "gtm") -> list[dict]:
    """Run the benchmark and print the table; returns its rows."""
    from upsetlab.analysis.motions import level
    from upsetlab.bifurcation.envelope import envelope
    from upsetlab.bifurcation.trim_branch import continue_trim
    from upsetlab.catalog import load_model

    rows = []
    t = time.perf_counter()
    cm = load_model(model_name)
    rows.append({"case": f"load {model_name}", "seconds": time.perf_counter() - t,
                 "target": None, "result": "compiled"})  # fmt: skip
    motion = level(100.0)
    opts = {"ds_max": 0.004, "ds": 0.002, "max_steps": 3000}
    # fixed cost of a branch: a short branch (4 steps) on a fresh model, then again
    from upsetlab.catalog import load_spec
    from upsetlab.model.compiled import compile_model

    fresh = compile_model(load_spec(model_name))
    short = {"max_steps": 4}
    t = time.perf_counter()
    continue_trim(fresh, motion, "V", (70.0, 110.0), direction=-1, options=short)
    t_first = time.perf_counter() - t
    t_second = min(
        _timed(
            lambda: continue_trim(fresh, motion, "V", (70.0, 110.0), direction=-1, options=short)
        )  # fmt: skip
        for _ in range(3)
    )
    rows.append({"case": "continue_trim 4 steps, first call (builds)", "seconds": t_first,
                 "target": None, "result": "problem, derivatives, Hopf system built"})  # fmt: skip
    rows.append({"case": "continue_trim 4 steps, second call", "seconds": t_second,
                 "target": 0.1, "result": f"{t_first / t_second:.1f}x less (cached)"})  # fmt: skip
    help_s = min(_timed(lambda: subprocess.run([sys.executable, "-m", "upsetlab.cli", "--help"],
                                               capture_output=True, check=True))
                 for _ in range(3))  # fmt: skip
    bare = min(_timed(lambda: subprocess.run([sys.executable, "-c", "pass"], check=True))
               for _ in range(3))  # fmt: skip
    rows.append({"case": "upsetlab --help (subprocess)", "seconds": help_s, "target": 0.3,
                 "result": f"bare python start {bare:.3f} s"})  # fmt: skip
    continue_trim(cm, motion, "V", (70.0, 110.0), direction=-1, options=opts)  # compile
    t = time.perf_counter()
    br = continue_trim(cm, motion, "V", (70.0, 110.0), direction=-1, options=opts)
    dt = time.perf_counter() - t
    folds = [sp for sp in br.special_points if sp.kind == "fold"]
    diag = ", ".join(f"fold V={sp.mu:.4f} ({sp.label()})" for sp in folds) or "no fold"
    rows.append({"case": f"branch arclength ({len(br)} pts, {int(br.stable.sum())} stable)",
                 "seconds": dt, "target": 1.0,
                 "result": f"{diag}; {br.stop_reason}"})  # fmt: skip
    t = time.perf_counter()
    nat = continue_trim(cm, motion, "V", (70.0, 110.0), method="natural", direction=-1,
                        options={"dmu": 0.2})  # fmt: skip
    dt = time.perf_counter() - t
    rows.append({"case": f"branch natural ({len(nat)} pts)", "seconds": dt, "target": None,
                 "result": f"stops at V={nat.mu.min():.4f}: {nat.stop_reason}"})  # fmt: skip
    t = time.perf_counter()
    env = envelope(cm, "V", "gamma", (50.0, 110.0), (-0.2, 0.2), grid=(21, 15))
    dt = time.perf_counter() - t
    a = env.agreement or {}
    kinds = ", ".join(sorted({c["label"] for c in env.curves if any(c["active"])}))
    rows.append({"case": "envelope V-gamma 21x15", "seconds": dt, "target": 30.0,
                 "result": f"{kinds}; far nodes agree {a.get('nodes_far_agree')}/"
                           f"{a.get('nodes_far')}"})  # fmt: skip
    with tempfile.TemporaryDirectory() as out:
        t = time.perf_counter()
        proc = subprocess.run(
            [sys.executable, "-m", "upsetlab.cli", "demo", "--out", out, "--model", model_name],
            capture_output=True, text=True, check=False,
        )  # fmt: skip
        dt = time.perf_counter() - t
    rows.append({"case": "upsetlab demo (subprocess)", "seconds": dt, "target": 60.0,
                 "result": f"exit {proc.returncode}"})  # fmt: skip
    print(f"{'case':44s} {'seconds':>8s} {'target':>7s}  result")
    for r in rows:
        tgt = "" if r["target"] is None else f"{r['target']:.0f}"
        ok = "" if r["target"] is None else (" ok" if r["seconds"] <= r["target"] else " SLOW")
        print(f"{r['case']:44s} {r['seconds']:8.3f} {tgt:>7s}{ok}  {r['result']}")
    return rows


if __name__ == "__main__":
    main(*sys.argv[1:])
