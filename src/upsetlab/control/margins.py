"""Loop-at-a-time stability margins of a regulator at its design points.

Each loop is broken at the plant input (effector ``j``) with the other loops closed: with the
augmented plant ``[x; xi]' = Aa [x; xi] + Ba u`` and the law ``u = K [x; xi]``, the loop
transfer function seen at input ``j`` is

    L_j(s) = -K_j (s I - Aa - Ba' K') ^-1 Ba_j,

``Ba'``, ``K'`` the other inputs' columns and rows. python-control's ``stability_margins``
gives its gain margin (as the factor by which the loop gain may change: a reduction margin
``gm < 1`` is reported as ``1 / gm``, the distance to instability either way, in dB) and its
phase margin.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from upsetlab.control.regulator import ScheduledRegulator
from upsetlab.errors import InputError
from upsetlab.model.compiled import CompiledModel


def loop_margins(A, B, C, D, Kx, Ki, names=None) -> list[dict[str, Any]]:
    """Margins of each input loop of ``u = Kx x + Ki xi`` on ``(A, B, C, D)``."""
    import control

    n, m = B.shape
    r = C.shape[0]
    Aa = np.block([[A, np.zeros((n, r))], [C, np.zeros((r, r))]])
    Ba = np.vstack([B, D])
    K = np.hstack([Kx, Ki])
    out = []
    for j in range(m):
        others = [i for i in range(m) if i != j]
        Aj = Aa + Ba[:, others] @ K[others, :]
        # negative-feedback convention: loop L = -K_j (sI - Aj)^-1 Ba_j, closed by u_j = -L e
        L = control.ss(Aj, Ba[:, [j]], -K[[j], :], np.zeros((1, 1)))
        gms, pms, _, _, wps = control.stability_margins(L, returnall=True)[:5]
        gms = np.atleast_1d(np.asarray(gms, dtype=float))
        pms = np.atleast_1d(np.asarray(pms, dtype=float))
        wps = np.atleast_1d(np.asarray(wps, dtype=float))
        gms = gms[np.isfinite(gms) & (gms > 0)]
        # distance to instability over every phase crossover, up or down, in dB
        dbs = np.abs(20 * np.log10(gms)) if gms.size else np.array([np.inf])
        gm_db = float(np.min(dbs))
        gm = float(gms[np.argmin(dbs)]) if gms.size else float("inf")
        pm = float(np.min(pms)) if pms.size else float("inf")
        wp = float(wps[np.argmin(pms)]) if pms.size else float("nan")
        out.append({
            "input": names[j] if names else j, "gain_margin": gm,
            "gain_margin_db": gm_db,
            "phase_margin_deg": float(pm) if np.isfinite(pm) else float("inf"),
            "crossover_rad_s": float(wp) if np.isfinite(wp) else None,
        })  # fmt: skip
    return out


def regulator_margins(
    model: CompiledModel, regulator: ScheduledRegulator, *, at: str = "design"
) -> list[dict[str, Any]]:
    """Loop-at-a-time margins at each design point of an LQI regulator.

    Returns one entry per design point: ``{"w": ..., "loops": [...], "min_gain_margin_db",
    "min_phase_margin_deg"}``.
    """
    from upsetlab.analysis.linear import linearize

    if regulator.method != "lqi":
        raise InputError("margins: only the LQI law has a state-space gain to break loops on")
    res = []
    s = model.steady
    p = s.param_vector(
        {k: v for k, v in regulator.params.items() if k in s.index_p}
        | {"altitude": regulator.altitude}
    )
    for i, w in enumerate(regulator.w):
        x, u = regulator.x_star[i], regulator.u_star[i]
        pi = p.copy()
        if regulator.schedule_kind == "param":
            pi[s.index_p[regulator.schedule_variable]] = w
        lin = linearize(model, x, u, pi, outputs=list(regulator.regulated))
        lin = lin.without_states(["psi"]).select(inputs=list(regulator.free))
        loops = loop_margins(lin.A, lin.B, lin.C, lin.D, regulator.Kx[i], regulator.Ki[i],
                             names=regulator.free)  # fmt: skip
        res.append({
            "w": float(w), "loops": loops,
            "min_gain_margin_db": min(lp["gain_margin_db"] for lp in loops),
            "min_phase_margin_deg": min(lp["phase_margin_deg"] for lp in loops),
        })  # fmt: skip
    return res
