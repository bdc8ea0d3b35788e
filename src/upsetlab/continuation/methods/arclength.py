"""Keller pseudo-arclength continuation with AUTO-like step control.

Predictor ``z + ds t``; corrector Newton on ``F(z) = 0``, ``(t/w^2).(z - z_pred) = 0`` (the
weighted Keller condition); new tangent from the bordered system ``[J; (t/w^2)^T] t' = e``,
which keeps its orientation and whose determinant sign is the branch-point test function.
Step control: the step grows after a corrector that converged in few iterations (x2 for <= 2,
x1.4 for 3), shrinks after a slow one, is halved after a failure or a turn of the tangent by
more than ~37 degrees; the run stops when the corrector fails at ``ds_min``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..branch import Branch, BranchStatus
from ..context import RunContext
from ..core import tangent
from ..linalg import border
from ..newton import newton
from ..options import ContinuationOptions
from ._common import finish_at_range_end, in_range

__all__ = ["run_arclength", "arclength_core"]


def arclength_core(
    G: object,
    Z0: np.ndarray,
    t0: np.ndarray,
    J0: np.ndarray,
    opts: ContinuationOptions,
    wz: np.ndarray,
    accept: object,
    out_of_range: object,
) -> tuple[str, int]:
    """Generic pseudo-arclength loop on an under-determined system G(Z) = 0 (N x (N+1)).

    ``accept(Z, dG, t, det, ds, nit, Z_prev, t_prev) -> str | None`` records a point and may
    ask to stop; ``out_of_range(Z_prev, t_prev, Z) -> str | None`` handles leaving the
    parameter box (returns a stop reason).  Both return ``(reason, status)`` to stop.  Returns
    the stop reason and its :class:`~upsetlab.continuation.branch.BranchStatus`.
    """
    Z = Z0.copy()
    t = t0.copy()
    ds = float(opts.ds)
    cos_min = 0.8
    last: list[Any] = [None]  # Jacobian of G at the last corrector iterate
    for _step in range(int(opts.max_steps)):
        last_msg = ""
        while True:
            Zp = Z + ds * t
            tw = t / wz**2

            def aug(X: np.ndarray, Zp: np.ndarray = Zp, tw: np.ndarray = tw):
                g, dg = G(X)  # type: ignore[operator]
                last[0] = dg
                return np.concatenate([g, [tw @ (X - Zp)]]), border(dg, tw)

            res = newton(
                aug,
                Zp,
                scale=wz,
                tol=opts.tol,
                ftol=opts.ftol,
                maxiter=opts.max_newton_iter,
                max_step=max(10.0 * ds, 1e-8),
            )
            ok = res.converged and np.all(np.isfinite(res.x))
            if ok:
                dG = last[0]
                try:
                    t_new, det = tangent(dG, t, wz)
                except np.linalg.LinAlgError:
                    ok = False
                    last_msg = "singular bordered Jacobian"
                else:
                    cos = float((t_new / wz) @ (t / wz))
                    if cos < cos_min and ds > 4 * opts.ds_min:
                        ok = False
                        last_msg = f"tangent turned by {np.degrees(np.arccos(cos)):.0f} deg"
            else:
                last_msg = res.message
            if ok:
                break
            if ds <= opts.ds_min * (1 + 1e-12):
                if "NaN" in last_msg:
                    return (
                        f"NaN in F near the last point (corrector: {last_msg} at ds_min)",
                        BranchStatus.CORRECTOR_FAILED,
                    )
                return (
                    f"Newton failed to converge at step size ds_min={opts.ds_min:g} ({last_msg})",
                    BranchStatus.CORRECTOR_FAILED,
                )
            ds = max(ds / 2, opts.ds_min)
        Znew = res.x
        stop = out_of_range(Z, t, Znew)  # type: ignore[operator]
        if stop:
            return stop
        stop = accept(Znew, dG, t_new, det, ds, res.nit, Z, t)  # type: ignore[operator]
        if stop:
            return stop
        Z, t = Znew, t_new
        if res.nit <= 2:
            ds = min(2.0 * ds, opts.ds_max)
        elif res.nit == 3:
            ds = min(1.4 * ds, opts.ds_max)
        elif res.nit >= max(5, opts.max_newton_iter - 2):
            ds = max(0.7 * ds, opts.ds_min)
    return f"max_steps reached ({opts.max_steps})", BranchStatus.MAX_STEPS


def run_arclength(ctx: RunContext) -> Branch:
    """Pseudo-arclength continuation of a one-parameter branch from a corrected point."""
    problem, tracker, opts, wz = ctx.problem, ctx.tracker, ctx.options, ctx.wz
    z0, t0, J0 = ctx.z0, ctx.t0, ctx.J0
    n = problem.n
    lo, hi = ctx.mu_range

    def accept(Z, dG, t, det, ds, nit, Zp, tp):  # noqa: ANN001, ANN202
        tracker.add(Z, dG, t, det, ds, nit)
        if tracker.stop_requested:
            return tracker.stop_requested, tracker.stop_status
        return None

    def out_of_range(Zp, tp, Z):  # noqa: ANN001, ANN202
        if in_range(Z[n], lo, hi):
            return None
        end = hi if Z[n] > hi else lo
        finish_at_range_end(tracker, Zp, tp, Z, end)
        return f"reached mu_range end (mu={end:.10g})", BranchStatus.REACHED_END

    if tracker.stop_requested:
        return tracker.stop()
    reason, status = arclength_core(problem.FJ, z0, t0, J0, opts, wz, accept, out_of_range)
    if tracker.Z and status == BranchStatus.CORRECTOR_FAILED:
        reason += f"; last point mu={tracker.Z[-1][n]:.10g}"
    return tracker.result(reason, status)
