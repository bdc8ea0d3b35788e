"""Helpers shared by the methods: fixed-parameter correction and the end of the range."""

from __future__ import annotations

import numpy as np

from ..core import Tracker, tangent
from ..newton import NewtonResult, newton
from ..problem import ContinuationProblem


def correct_fixed_mu(
    problem: ContinuationProblem,
    z_guess: np.ndarray,
    wz: np.ndarray,
    tol: float,
    ftol: float,
    maxiter: int,
    max_step: float = np.inf,
) -> NewtonResult:
    """Newton on F(y, mu) = 0 for y at the mu of z_guess; result x is the full z."""
    n = problem.n
    z = z_guess.copy()

    def fixed(y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        zz = z.copy()
        zz[:n] = y
        f, J = problem.FJ(zz)
        fixed.J = J  # type: ignore[attr-defined]
        return f, J[:, :n]

    res = newton(fixed, z[:n], scale=wz[:n], tol=tol, ftol=ftol, maxiter=maxiter, max_step=max_step)
    z[:n] = res.x
    res.x = z
    res.jac = getattr(fixed, "J", None)
    return res


def finish_at_range_end(
    tracker: Tracker,
    z_prev: np.ndarray,
    t_prev: np.ndarray,
    z_new: np.ndarray,
    mu_end: float,
) -> bool:
    """Add the point of the branch at mu = mu_end between z_prev and z_new (if it converges)."""
    p = tracker.problem
    n = p.n
    den = z_new[n] - z_prev[n]
    fr = (mu_end - z_prev[n]) / den if den != 0 else 1.0
    z0 = z_prev + fr * (z_new - z_prev)
    z0[n] = mu_end
    opts = tracker.opts
    res = correct_fixed_mu(p, z0, tracker.wz, opts.tol, opts.ftol, opts.max_newton_iter_locate)
    if not res.converged:
        return False
    f, J = p.FJ(res.x)
    try:
        t, det = tangent(J, t_prev, tracker.wz)
    except np.linalg.LinAlgError:
        return False
    ds = float(np.linalg.norm((res.x - z_prev) / tracker.wz))
    tracker.add(res.x, J, t, det, ds, res.nit)
    return True


def in_range(mu: float, lo: float, hi: float) -> bool:
    """Whether mu lies in [lo, hi] (with a relative slack of 1e-12)."""
    slack = 1e-12 * max(1.0, abs(lo), abs(hi))
    return lo - slack <= mu <= hi + slack
