"""Natural-parameter continuation: Newton in y at mu_i + d*dmu from the previous solution.

This is the procedure of the paper's section II.B that "is almost certain to fail": at a fold
there is no solution beyond it, so the increment is halved until ``dmu_min`` and the run
stops with the reason ``"fold: no solution beyond mu=..."``.  A corrected point is rejected
(as if Newton had failed) when it lies far from the tangent prediction, so that Newton does
not silently jump onto another branch past the fold.
"""

from __future__ import annotations

import numpy as np

from ..branch import Branch, BranchStatus
from ..context import RunContext
from ..core import tangent
from ..options import ContinuationOptions
from ..problem import ContinuationProblem
from ._common import correct_fixed_mu, dead_direction_stop

__all__ = ["run_natural", "natural_step"]


def natural_step(
    problem: ContinuationProblem,
    z: np.ndarray,
    t: np.ndarray,
    mu_new: float,
    wz: np.ndarray,
    opts: ContinuationOptions,
) -> tuple[np.ndarray | None, np.ndarray | None, np.ndarray | None, float, int, str]:
    """One natural-parameter step; returns (z, J, t, det, nit, message)."""
    n = problem.n
    guess = z.copy()
    guess[n] = mu_new
    res = correct_fixed_mu(problem, guess, wz, opts.tol, opts.ftol, opts.max_newton_iter)
    if not res.converged:
        return None, None, None, 0.0, res.nit, res.message
    zn = res.x
    # consistency with the tangent prediction (no jump to another branch)
    dmu = mu_new - z[n]
    if abs(t[n]) > 0:
        zpred = z + (dmu / t[n]) * t
        pred_len = float(np.linalg.norm((zpred - z) / wz))
        err = float(np.linalg.norm((zn - zpred) / wz))
        if err > 0.5 * pred_len + 1e-8:
            return None, None, None, 0.0, res.nit, "corrected point far from the tangent"
    J = res.jac  # at the corrector's last iterate (within tol of zn)
    if J is None:
        _, J = problem.FJ(zn)
    try:
        tn, det = tangent(J, t, wz)
    except np.linalg.LinAlgError:
        return None, None, None, 0.0, res.nit, "singular Jacobian"
    if float((tn / wz) @ (t / wz)) < 0.5 or tn[n] * dmu <= 0:
        return None, None, None, 0.0, res.nit, "tangent turned (fold)"
    return zn, J, tn, det, res.nit, "converged"


def run_natural(ctx: RunContext) -> Branch:
    """Natural-parameter continuation with step halving down to ``dmu_min``."""
    problem, tracker, opts, wz = ctx.problem, ctx.tracker, ctx.options, ctx.wz
    z0, t0, direction = ctx.z0, ctx.t0, ctx.direction
    n = problem.n
    lo, hi = ctx.mu_range
    dmu_max = float(opts.dmu)
    dmu_min = float(opts.dmu_min)
    d = 1 if direction >= 0 else -1
    z, t = z0.copy(), t0.copy()
    if t[n] * d < 0:
        t = -t
    dmu = dmu_max
    Jz = ctx.J0  # the Jacobian at the last accepted point
    for _ in range(int(opts.max_steps)):
        if tracker.stop_requested:
            return tracker.stop()
        end = hi if d > 0 else lo
        if abs(end - z[n]) <= 1e-12 * max(1.0, abs(end)):
            return tracker.result(f"reached mu_range end (mu={end:.10g})", BranchStatus.REACHED_END)
        while True:
            step = min(dmu, abs(end - z[n]))
            zn, J, tn, det, nit, msg = natural_step(problem, z, t, z[n] + d * step, wz, opts)
            if zn is not None:
                break
            dmu = dmu / 2
            if dmu < dmu_min:
                if dead_direction_stop(tracker, z, Jz, opts, t, float(opts.ds)):
                    return tracker.stop()
                why = "Jacobian singular" if "singular" in msg else msg
                return tracker.result(
                    f"fold: no solution beyond mu={z[n]:.10g}, natural-parameter Newton "
                    f"failed ({why}) with dmu < dmu_min={dmu_min:g}",
                    BranchStatus.FOLD_NOT_PASSED,
                )
        tracker.add(zn, J, tn, det, step, nit)
        z, t, Jz = zn, tn, J
        if nit <= 3:
            dmu = min(2 * dmu, dmu_max)
    return tracker.result(f"max_steps reached ({opts.max_steps})", BranchStatus.MAX_STEPS)
