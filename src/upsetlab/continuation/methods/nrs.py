"""Natural-parameter continuation with a Newton-Raphson-Seydel passage of folds.

The strategy the paper's section II.B describes before its own method: natural-parameter
steps; where they fail (increment below ``dmu_min``), take the real eigenvalue of least
magnitude lambda_0 of the scaled dF/dy (:func:`~upsetlab.continuation.special.scaled_fy`) and
its eigenvector, and continue in the eigenvalue instead of mu: solve the NRS system (paper
eq. 7) ``F = 0, Fs v = lambda v, |v| = 1`` for lambda = lambda_0 (1 - k/K), k = 1..2K
(K = 4), which passes lambda = 0 (the fold, located there exactly) to lambda = -lambda_0 on
the other side; then reverse the direction and go on with natural steps.  Every NRS solve is
guarded (ahead along the tangent, no longer jump than the steps before: the paper warns that
(7) can land on another branch).  It fails, with a reason, when the eigenvalue of least
magnitude is not real (the weakness the paper points out).
"""

from __future__ import annotations

import numpy as np

from ..branch import Branch, BranchStatus, SpecialPoint
from ..context import RunContext
from ..core import Tracker, tangent
from ..linalg import eigs_near_zero, issparse
from ..normal_forms import fold_coefficients
from ..options import ContinuationOptions
from ..problem import ContinuationProblem
from ..special import locate_nrs, scaled_fy
from ._common import dead_direction_stop
from .natural import natural_step

__all__ = ["run_nrs", "least_real_eigen", "nrs_march"]


def least_real_eigen(Fy: np.ndarray) -> tuple[float, np.ndarray] | None:
    """Real eigenvalue of least magnitude of Fy and its unit eigenvector (None if none)."""
    if issparse(Fy):
        w, V = eigs_near_zero(Fy, min(6, Fy.shape[0]))
    else:
        w, V = np.linalg.eig(Fy)
    real = np.where(np.abs(w.imag) <= 1e-9 * np.maximum(1.0, np.abs(w)))[0]
    if real.size == 0:
        return None
    k = int(real[np.argmin(np.abs(w[real]))])
    v = V[:, k].real
    return float(w[k].real), v / np.linalg.norm(v)


def record_fold(
    problem: ContinuationProblem,
    tracker: Tracker,
    zf: np.ndarray,
    q: np.ndarray,
    Jf: np.ndarray | None = None,
    located_by: str = "NRS",
) -> None:
    """Record the fold at ``zf`` (null vector ``q``; ``Jf`` = [F_y F_mu] there if known) as
    the tracker's latest point's special point, with its normal-form coefficients."""
    n = problem.n
    if Jf is None:
        _, Jf = problem.FJ(zf)
    coef = fold_coefficients(problem, zf, q, Jf)
    tracker.add_special(
        SpecialPoint(
            "fold",
            float(zf[n]),
            zf[:n].copy(),
            len(tracker.Z) - 1,
            None,
            True,
            {
                "a": coef["a"],
                "b": coef["b"],
                "q": coef["q"],
                "p": coef["p"],
                "residual": float(np.max(np.abs(problem.F(zf)))),
                "located_by": located_by,
            },
        )
    )


def nrs_march(
    problem: ContinuationProblem,
    z: np.ndarray,
    t: np.ndarray,
    J: np.ndarray,
    wz: np.ndarray,
    opts: ContinuationOptions,
    tracker: Tracker,
    d_ref: float,
    steps: int = 4,
) -> tuple[np.ndarray, np.ndarray] | str:
    """March the NRS system (7) in lambda through 0 (the fold) to the other side.

    lambda_0 and the eigenvector come from the scaled ``Fs`` (:func:`scaled_fy`) at z;
    lambda goes from lambda_0 to 0 (the fold, recorded) and on to -lambda_0 in
    ``2 * steps`` equal increments. Every solve is guarded like a continuation step: the
    new point must lie ahead of the previous one along the tangent and within
    ``max(4 d_prev, ds_max)`` (scaled) of it, ``d_prev`` the previous step (first: d_ref);
    otherwise the increment is halved (at most 6 times). Returns (z, t) beyond the fold or
    the reason of the failure.
    """
    n = problem.n
    Fs, dr, wc = scaled_fy(J, wz, n)
    le = least_real_eigen(Fs)
    if le is None:
        return (
            "NRS: the eigenvalue of least magnitude of the scaled dF/dy is complex, so eq. (7) "
            "has no real solution there"
        )
    lam0, v = le
    if lam0 == 0.0:
        return "NRS: dF/dy is exactly singular at the last point (lambda_0 = 0)"
    lam0 = float(lam0)
    zc, tc = z.copy(), t.copy()
    # lambda = lambda_0 (1 - f): f from 0 to 1 (the fold, exactly) to 2 (the other side)
    f = 0.0
    df = 1.0 / steps
    d_prev = max(d_ref, 10 * opts.tol)
    fold_done = False
    while f < 2.0 - 1e-12:
        ok = False
        why = ""
        h = df
        for _halving in range(7):
            f_try = min(f + h, 2.0)
            if not fold_done and f_try >= 1.0 - 1e-9:
                f_try = 1.0  # land on the fold exactly
            lam_try = 0.0 if f_try == 1.0 else lam0 * (1.0 - f_try)
            sol = locate_nrs(problem, zc, v, lam_try, wz, opts, dr, wc)
            if sol is None:
                why = f"eq. (7) did not converge at lambda={lam_try:.3g}"
            else:
                zn, vn = sol
                dz = (zn - zc) / wz
                dist = float(np.linalg.norm(dz))
                ahead = float((tc / wz) @ dz)
                if ahead <= 0:
                    why = f"eq. (7) at lambda={lam_try:.3g} went back along the branch"
                elif dist > max(4.0 * d_prev, opts.ds_max):
                    why = (
                        f"eq. (7) at lambda={lam_try:.3g} jumped {dist:.3g} (scaled), farther "
                        f"than max(4 x {d_prev:.3g}, ds_max): another branch"
                    )
                else:
                    ok = True
                    break
            h = h / 2
        if not ok:
            return f"NRS: {why} (increment halved 6 times)"
        _, Jn = problem.FJ(zn)
        tn, det = tangent(Jn, tc, wz)
        tracker.add(zn, Jn, tn, det, dist, 0)
        if f_try == 1.0 and not fold_done:
            record_fold(problem, tracker, zn, wc * vn)
            fold_done = True
        zc, tc, v, f, d_prev = zn, tn, vn, f_try, dist
    if tc[n] * t[n] > 0:
        return (
            f"NRS: the march to lambda={-lam0:.3g} did not pass a fold (the tangent's parameter "
            "component kept its sign)"
        )
    return zc, tc


def run_nrs(ctx: RunContext) -> Branch:
    """Natural steps, NRS through folds, direction reversal."""
    problem, tracker, opts, wz = ctx.problem, ctx.tracker, ctx.options, ctx.wz
    z0, t0, J0, direction = ctx.z0, ctx.t0, ctx.J0, ctx.direction
    n = problem.n
    lo, hi = ctx.mu_range
    dmu_max = float(opts.dmu)
    dmu_min = float(opts.dmu_min)
    d = 1 if direction >= 0 else -1
    z, t, J = z0.copy(), t0.copy(), J0
    if t[n] * d < 0:
        t = -t
    dmu = dmu_max
    nsteps = 0
    d_last = float(opts.ds)
    while nsteps < int(opts.max_steps):
        if tracker.stop_requested:
            return tracker.stop()
        end = hi if d > 0 else lo
        if abs(end - z[n]) <= 1e-12 * max(1.0, abs(end)):
            return tracker.result(f"reached mu_range end (mu={end:.10g})", BranchStatus.REACHED_END)
        zn = None
        while dmu >= dmu_min:
            step = min(dmu, abs(end - z[n]))
            zn, Jn, tn, det, nit, msg = natural_step(problem, z, t, z[n] + d * step, wz, opts)
            if zn is not None:
                break
            dmu /= 2
        if zn is None:
            out = nrs_march(problem, z, t, J, wz, opts, tracker, d_last)
            if isinstance(out, str):
                if dead_direction_stop(tracker, z, J, opts, t, d_last):
                    return tracker.stop()
                return tracker.result(
                    f"{out} (after natural steps failed at mu={z[n]:.10g})",
                    BranchStatus.METHOD_FAILED,
                )
            z, t = out
            _, J = problem.FJ(z)
            d = 1 if t[n] > 0 else -1
            dmu = dmu_min * 2
            nsteps += 8
            continue
        d_last = float(np.linalg.norm((zn - z) / wz))
        tracker.add(zn, Jn, tn, det, step, nit)
        z, t, J = zn, tn, Jn
        nsteps += 1
        if nit <= 3:
            dmu = min(2 * dmu, dmu_max)
    return tracker.result(f"max_steps reached ({opts.max_steps})", BranchStatus.MAX_STEPS)
