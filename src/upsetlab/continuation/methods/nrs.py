"""Natural-parameter continuation with a Newton-Raphson-Seydel passage of folds.

The strategy the paper's section II.B describes before its own method: natural-parameter
steps; where they fail (increment below ``dmu_min``), take the real eigenvalue of least
magnitude lambda_0 of dF/dy and its eigenvector, and continue in the eigenvalue instead of
mu: solve the NRS system (paper eq. 7) ``F = 0, F_y v = lambda v, |v| = 1`` for
lambda = lambda_0 (1 - k/K), k = 1..2K (K = 4), which passes lambda = 0 (the fold, located
there exactly) to lambda = -lambda_0 on the other side; then reverse the direction and go on
with natural steps.  It fails, with a reason, when the eigenvalue of least magnitude is not
real (the weakness the paper points out).
"""

from __future__ import annotations

import numpy as np

from ..branch import Branch, SpecialPoint
from ..core import Tracker, tangent
from ..normal_forms import fold_coefficients
from ..options import ContinuationOptions
from ..problem import ContinuationProblem
from ..special import locate_nrs
from .natural import natural_step

__all__ = ["run_nrs", "least_real_eigen"]


def least_real_eigen(Fy: np.ndarray) -> tuple[float, np.ndarray] | None:
    """Real eigenvalue of least magnitude of Fy and its unit eigenvector (None if none)."""
    w, V = np.linalg.eig(Fy)
    real = np.where(np.abs(w.imag) <= 1e-9 * np.maximum(1.0, np.abs(w)))[0]
    if real.size == 0:
        return None
    k = int(real[np.argmin(np.abs(w[real]))])
    v = V[:, k].real
    return float(w[k].real), v / np.linalg.norm(v)


def pass_fold_nrs(
    problem: ContinuationProblem,
    z: np.ndarray,
    t: np.ndarray,
    J: np.ndarray,
    wz: np.ndarray,
    opts: ContinuationOptions,
    tracker: Tracker,
    steps: int = 4,
) -> tuple[np.ndarray, np.ndarray] | str:
    """March the NRS system through lambda = 0; returns (z, t) beyond the fold or a reason."""
    n = problem.n
    le = least_real_eigen(J[:, :n])
    if le is None:
        return "NRS: the eigenvalue of least magnitude of dF/dy is complex"
    lam0, v = le
    zc, tc = z.copy(), t.copy()
    for k in range(1, 2 * steps + 1):
        lam = lam0 * (1 - k / steps)
        sol = locate_nrs(problem, zc, v, lam, wz, opts)
        if sol is None:
            return f"NRS system (7) did not converge at lambda={lam:.3g}"
        zn, v = sol
        _, Jn = problem.FJ(zn)
        tn, det = tangent(Jn, tc, wz)
        ds = float(np.linalg.norm((zn - zc) / wz))
        tracker.add(zn, Jn, tn, det, ds, 0)
        if k == steps:
            coef = fold_coefficients(problem, zn, v, Jn)
            tracker.add_special(
                SpecialPoint(
                    "fold",
                    float(zn[n]),
                    zn[:n].copy(),
                    len(tracker.Z) - 1,
                    None,
                    True,
                    {
                        "a": coef["a"],
                        "b": coef["b"],
                        "q": coef["q"],
                        "p": coef["p"],
                        "residual": float(np.max(np.abs(problem.F(zn)))),
                        "located_by": "NRS",
                    },
                )
            )
        zc, tc = zn, tn
    return zc, tc


def run_nrs(
    problem: ContinuationProblem,
    z0: np.ndarray,
    t0: np.ndarray,
    J0: np.ndarray,
    opts: ContinuationOptions,
    wz: np.ndarray,
    mu_range: tuple[float, float],
    tracker: Tracker,
    direction: int,
) -> Branch:
    """Natural steps, NRS through folds, direction reversal."""
    n = problem.n
    lo, hi = mu_range
    dmu_max = float(opts.dmu)
    dmu_min = float(opts.dmu_min)
    d = 1 if direction >= 0 else -1
    z, t, J = z0.copy(), t0.copy(), J0
    if t[n] * d < 0:
        t = -t
    dmu = dmu_max
    nsteps = 0
    while nsteps < int(opts.max_steps):
        if tracker.stop_requested:
            return tracker.result(tracker.stop_requested)
        end = hi if d > 0 else lo
        if abs(end - z[n]) <= 1e-12 * max(1.0, abs(end)):
            return tracker.result(f"reached mu_range end (mu={end:.10g})")
        zn = None
        while dmu >= dmu_min:
            step = min(dmu, abs(end - z[n]))
            zn, Jn, tn, det, nit, msg = natural_step(problem, z, t, z[n] + d * step, wz, opts)
            if zn is not None:
                break
            dmu /= 2
        if zn is None:
            out = pass_fold_nrs(problem, z, t, J, wz, opts, tracker)
            if isinstance(out, str):
                return tracker.result(f"{out} (after natural steps failed at mu={z[n]:.10g})")
            z, t = out
            _, J = problem.FJ(z)
            d = -d
            dmu = dmu_min * 2
            nsteps += 8
            continue
        tracker.add(zn, Jn, tn, det, step, nit)
        z, t, J = zn, tn, Jn
        nsteps += 1
        if nit <= 3:
            dmu = min(2 * dmu, dmu_max)
    return tracker.result(f"max_steps reached ({opts.max_steps})")
