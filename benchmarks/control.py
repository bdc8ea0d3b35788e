"""Benchmarks of the control layer (run: ``PYTHONPATH=src python benchmarks/control.py``).

* design time of a 13-point schedule (GTM, aileron stuck at +5 deg, V = 60..120 ft/s; and the
  normal GTM over 80..120 ft/s), against the trims alone done the same way (its peer);
* closed-loop branch time against the open-loop branch over the same V range, same engine.
"""

from __future__ import annotations

import math
import sys
import time
import warnings
from pathlib import Path

# this file is named control.py: keep it from shadowing python-control
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != Path(__file__).parent.resolve()]

import numpy as np  # noqa: E402

from upsetlab.analysis.motions import SteadyMotion  # noqa: E402
from upsetlab.analysis.trim import trim  # noqa: E402
from upsetlab.bifurcation.trim_branch import continue_trim  # noqa: E402
from upsetlab.catalog import load_model  # noqa: E402
from upsetlab.control import Failure, closed_loop, continue_closed_loop, design_regulator  # noqa: E402


def _best(fn, n=3):
    ts = []
    out = None
    for _ in range(n):
        t0 = time.perf_counter()
        out = fn()
        ts.append(time.perf_counter() - t0)
    return min(ts), out


def main() -> None:
    warnings.simplefilter("ignore")
    gtm = load_model("gtm")
    stuck = {"aileron": math.radians(5.0)}
    reg3 = {"V": 100.0, "gamma": 0.0, "psi_dot": 0.0}
    rows = []
    for label, reg, fail, vals in (
        ("GTM aileron +5 deg, V 60:120:13", reg3, Failure(stuck=stuck), np.linspace(60, 120, 13)),
        ("GTM normal, V 80:120:13", {**reg3, "beta": 0.0}, Failure(), np.linspace(80, 120, 13)),
    ):
        t_design, ctrl = _best(lambda r=reg, f=fail, v=vals: design_regulator(gtm, r, ("V", v),
                                                                           failure=f))  # fmt: skip

        def trims(r=reg, f=fail, v=vals):
            prev = None
            for V in v:
                tr = trim(gtm, SteadyMotion(regulate={**r, "V": float(V)}), stuck=dict(f.stuck),
                          initial_guess=prev)  # fmt: skip
                prev = tr if tr.converged else prev

        t_trims, _ = _best(trims)
        rows.append((f"design {label} ({ctrl.w.size} points kept)", t_design, "trims alone",
                     t_trims))  # fmt: skip
    ctrl = design_regulator(
        gtm, reg3, ("V", np.linspace(60, 120, 13)), failure=Failure(stuck=stuck)
    )
    cl = closed_loop(gtm, ctrl)
    t_cl, br = _best(lambda: continue_closed_loop(cl, "V", (85.0, 120.0), start=100.0,
                                                  direction=-1), n=2)  # fmt: skip
    mot = SteadyMotion(100.0, {"gamma": 0.0, "psi_dot": 0.0})
    t_ol, ob = _best(lambda: continue_trim(gtm, mot, "V", (85.0, 120.0), stuck=stuck,
                                           direction=-1), n=2)  # fmt: skip
    rows.append((f"closed-loop branch V 85..120 ({len(br.mu)} points)", t_cl,
                 f"open-loop branch ({len(ob.mu)} points)", t_ol))  # fmt: skip
    print(f"closed loop: {br.stop_reason}; open loop: {ob.stop_reason}")
    print(
        f"per point: closed loop {1e3 * t_cl / len(br.mu):.1f} ms, open loop (with stability, "
        f"diagnosis) {1e3 * t_ol / len(ob.mu):.1f} ms"
    )
    print(f"{'measure':<58} {'time s':>8} {'peer':<32} {'peer s':>8} {'ratio':>6}")
    for a, ta, b, tb in rows:
        print(f"{a:<58} {ta:8.3f} {b:<32} {tb:8.3f} {ta / tb:6.2f}")


if __name__ == "__main__":
    main()
