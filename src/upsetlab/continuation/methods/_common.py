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


def dead_direction_stop(
    tracker: Tracker, z: np.ndarray, J, opts, t: np.ndarray | None = None, ds: float = 0.0
) -> str | None:
    """Why the steps from ``z`` fail, if it is a direction ``F`` no longer depends on.

    Natural steps fail where ``F_y`` is singular: at a fold, or where the equations stop
    depending on an unknown (an effector beyond the range of every table it enters, or held by
    a saturation). The options' ``stop_check`` is asked about the near-null direction of
    ``F_y`` (its last right singular vector) at ``z`` and, with the tangent ``t`` and a step
    ``ds``, at ``z + k ds t`` for k = 1, 2, 4 (the branch may reach such a range just beyond
    the last point). If it names such unknowns, the stop is requested with its reason, which is
    returned; else ``None`` (a genuine failure).
    """
    check = getattr(opts, "stop_check", None)
    problem = tracker.problem
    n = problem.n
    if check is None or n > 400:
        return None
    probes = [(z, J)]
    if t is not None and ds > 0:
        probes += [(z + k * ds * t, None) for k in (1.0, 2.0, 4.0)]
    for zp, Jp in probes:
        if Jp is None:
            try:
                Jp = problem.FJ(zp)[1]
            except Exception:  # noqa: BLE001 - a probe outside the model's domain
                continue
        Fy = Jp.toarray() if hasattr(Jp, "toarray") else np.asarray(Jp)
        Fy = Fy[:, :n]
        if not np.all(np.isfinite(Fy)):
            continue
        tn = np.zeros(n + 1)
        tn[:n] = np.linalg.svd(Fy)[2][-1]
        reason = check(zp[:n].copy(), float(z[n]), tn)  # reported at the branch's last point
        if reason:
            tracker.stop_requested = str(reason)
            return str(reason)
    return None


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
