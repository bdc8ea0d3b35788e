"""Regenerate the figures of docs/control.md.

Run: ``PYTHONPATH=src python scripts/control_figures.py``.
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np

from upsetlab.analysis.motions import SteadyMotion
from upsetlab.bifurcation.trim_branch import continue_trim
from upsetlab.catalog import load_model
from upsetlab.control import (
    Failure,
    closed_loop,
    continue_closed_loop,
    design_regulator,
    schedule_report,
)
from upsetlab.control.plots import plot_closed_loop_branch, plot_schedule
from upsetlab.sim.simulate import simulate

IMG = Path(__file__).resolve().parents[1] / "docs" / "img"


def main() -> None:
    warnings.simplefilter("ignore")
    IMG.mkdir(exist_ok=True)
    gtm = load_model("gtm")
    stuck = {"aileron": math.radians(5.0)}
    sched = ("V", np.linspace(60.0, 120.0, 13))
    reg3 = {"V": 100.0, "gamma": 0.0, "psi_dot": 0.0}
    reg = design_regulator(gtm, reg3, sched, failure=Failure(stuck=stuck))
    cl = closed_loop(gtm, reg)
    plot_schedule(reg, schedule_report(cl), path=IMG / "control_stuck_schedule.png")
    br = continue_closed_loop(cl, "V", (88.0, 105.0), start=100.0, direction=-1)
    ob = continue_trim(gtm, SteadyMotion(100.0, {"gamma": 0.0, "psi_dot": 0.0}), "V",
                       (88.0, 105.0), stuck=stuck, direction=-1)  # fmt: skip
    plot_closed_loop_branch(br, ob, path=IMG / "control_stuck_branch.png")
    import matplotlib.pyplot as plt

    x0 = cl.sim_state(cl.equilibrium({"V": 100.0}))
    ref = (np.array([0.0, 1.0, 1.0001, 30.0]), np.array([100.0, 100.0, 105.0, 105.0]))
    r = simulate(cl, x0, {"V_ref": ref}, 30.0, dt=0.01)
    ch, t = r.channels, r.time
    fig, axes = plt.subplots(2, 2, figsize=(11, 6), sharex=True)
    axes[0, 0].plot(t, ch["V"])
    axes[0, 0].axhspan(105 * 0.99, 105 * 1.01, color="g", alpha=0.15, label="105 ft/s +- 1 %")
    axes[0, 0].set_ylabel("V ft/s")
    axes[0, 0].legend(fontsize=8)
    axes[0, 1].plot(t, np.degrees(ch["gamma"]), label="gamma")
    axes[0, 1].plot(t, np.degrees(ch["psi_dot"]), label="psi_dot (deg/s)")
    axes[0, 1].set_ylabel("deg, deg/s")
    axes[0, 1].legend(fontsize=8)
    axes[1, 0].plot(t, ch["thrust_cmd"], label="thrust command")
    axes[1, 0].axhline(30.6304, color="r", lw=0.8, label="thrust max")
    axes[1, 0].set_ylabel("lbf")
    axes[1, 0].legend(fontsize=8)
    for n in ("elevator", "rudder"):
        axes[1, 1].plot(t, np.degrees(ch[f"{n}_actuator"]), label=n)
    axes[1, 1].set_ylabel("deg")
    axes[1, 1].legend(fontsize=8)
    for ax in axes[1]:
        ax.set_xlabel("t s")
    fig.suptitle("GTM, aileron stuck at +5 deg: step of V* from 100 to 105 ft/s (closed-loop sim)")
    fig.tight_layout()
    fig.savefig(IMG / "control_stuck_step.png", dpi=110)


if __name__ == "__main__":
    main()
