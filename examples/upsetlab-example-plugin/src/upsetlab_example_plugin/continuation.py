"""``fixed-step``: natural-parameter continuation with a constant step and no step control.

The simplest continuation there is: from each point, step the parameter by exactly
``options.dmu`` (the last step shortened to land on the end of ``mu_range``), correct with
Newton at the fixed parameter (upsetlab's
:func:`~upsetlab.continuation.methods.natural.natural_step`, which also rejects a point that
jumped to another branch) and stop at the first failure -
at a fold, where no solution lies beyond. Compared with upsetlab's ``natural`` it neither
halves nor doubles the step: points are equally spaced in the parameter, which is what a
table of results or a sweep for a report may want.

A continuation-method plug-in is a callable ``run(ctx) -> Branch``. ``ctx`` carries the
corrected start point and everything the built-in methods get: ``problem``
(:class:`~upsetlab.continuation.problem.ContinuationProblem`), ``z0`` and ``t0`` (start
point ``(y, mu)`` and unit tangent), ``J0`` (``[F_y F_mu]`` at ``z0``), ``options``
(validated :class:`~upsetlab.continuation.ContinuationOptions`, ``dmu`` filled in), ``wz``
(scales), ``mu_range``, ``tracker`` (``add`` each point: it computes stability and locates
special points; ``result(reason, status)`` ends the branch) and ``direction`` (+1/-1).
"""

from __future__ import annotations

from typing import Any


def run_fixed_step(ctx: Any) -> Any:
    """Equal parameter steps of ``ctx.options.dmu`` until ``mu_range`` ends or Newton fails."""
    from upsetlab.continuation import BranchStatus
    from upsetlab.continuation.methods.natural import natural_step

    problem, tracker, opts, wz = ctx.problem, ctx.tracker, ctx.options, ctx.wz
    n = problem.n
    lo, hi = ctx.mu_range
    d = 1 if ctx.direction >= 0 else -1
    z, t = ctx.z0.copy(), ctx.t0.copy()
    if t[n] * d < 0:
        t = -t
    dmu = float(opts.dmu)
    end = hi if d > 0 else lo
    for _ in range(int(opts.max_steps)):
        if tracker.stop_requested:
            return tracker.stop()
        if abs(end - z[n]) <= 1e-12 * max(1.0, abs(end)):
            return tracker.result(f"reached mu_range end (mu={end:.10g})",
                                  BranchStatus.REACHED_END)  # fmt: skip
        step = min(dmu, abs(end - z[n]))
        zn, J, tn, det, nit, msg = natural_step(problem, z, t, z[n] + d * step, wz, opts)
        if zn is None:
            return tracker.result(
                f"fold: no solution at mu={z[n] + d * step:.10g} with the fixed step {dmu:g} "
                f"({msg})",
                BranchStatus.FOLD_NOT_PASSED,
            )
        tracker.add(zn, J, tn, det, step, nit)
        z, t = zn, tn
    return tracker.result(f"max_steps reached ({opts.max_steps})", BranchStatus.MAX_STEPS)
