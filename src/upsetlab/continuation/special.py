"""Location of special points by Newton on their defining systems.

* fold: (F, F_y v, c.v - 1) = 0 for (y, mu, v)  (standard extended system);
* Hopf: (F, A q_r + w q_i, A q_i - w q_r, c.q_r - 1, c.q_i) = 0 for (y, mu, q_r, q_i, w);
* branch point: (F + beta phi, [F_y F_mu]^T phi, c.phi - 1) = 0 for (y, mu, phi, beta)
  (the branch point is regular for this square system, beta = 0 at the solution);
* events and other test functions: a root of g along the curve by the Illinois secant
  method, each evaluation a converged pseudo-arclength corrector.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from scipy.sparse import diags

from .branch import SpecialPoint
from .linalg import abs_row_sums, border, issparse, null_space_sparse
from .newton import newton
from .normal_forms import fold_coefficients, hopf_lyapunov
from .problem import ContinuationProblem

__all__ = [
    "locate_fold",
    "locate_hopf",
    "locate_nrs",
    "scaled_fy",
    "locate_bp",
    "locate_on_curve",
    "bp_tangents",
    "orient_complex",
]


def orient_complex(q: np.ndarray) -> np.ndarray:
    """Rotate the phase of complex q so that Re q is orthogonal to Im q and |Re q| >= |Im q|."""
    s = np.sum(q * q)
    if abs(s) > 0:
        q = q * np.exp(-0.5j * np.angle(s))
    return q


def locate_fold(
    problem: ContinuationProblem,
    z0: np.ndarray,
    v0: np.ndarray,
    wz: np.ndarray,
    opts: Any,
    index: int = -1,
) -> SpecialPoint | None:
    """Newton on the fold extended system from (z0, v0); None when it does not converge."""
    n = problem.n
    v0 = np.asarray(v0, dtype=float)
    nv = np.linalg.norm(v0)
    if not np.isfinite(nv) or nv == 0:
        return None
    v0 = v0 / nv
    c = v0.copy()
    Z0 = np.concatenate([z0, v0])
    scale = np.concatenate([wz, np.ones(n)])
    res = newton(
        lambda Z: problem.sys_eval("fold", Z, c),
        Z0,
        scale=scale,
        tol=opts.tol,
        ftol=opts.ftol,
        maxiter=opts.max_newton_iter_locate,
    )
    if not res.converged:
        return None
    z = res.x[: problem.nz]
    v = res.x[problem.nz :]
    f, J = problem.FJ(z)
    coef = fold_coefficients(problem, z, v, J)
    data: dict[str, Any] = {
        "a": coef["a"],
        "b": coef["b"],
        "q": coef["q"],
        "p": coef["p"],
        "residual": float(np.max(np.abs(f))),
        "newton_iters": res.nit,
    }
    if problem.m == 1:
        return SpecialPoint("fold", float(z[n]), z[:n].copy(), index, None, True, data)
    return SpecialPoint("fold", float(z[n]), z[:n].copy(), index, float(z[n + 1]), True, data)


def scaled_fy(J: np.ndarray, wz: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The dimensionless ``Fs = diag(dr) F_y diag(wc)`` whose eigenvalues the NRS steps use.

    ``wc`` are the scales of the unknowns and ``dr`` the inverse row sums ``1 / sum_j
    |J_ij| wz_j`` of the whole Jacobian ``J = [F_y F_mu]`` (the equilibration of the Newton
    residual test), so that every row of ``Fs`` has absolute sum at most 1 and its
    eigenvalues (``|lambda| <= 1``) compare across problems whose equations and unknowns
    have different units. ``Fs`` is singular exactly where ``F_y`` is. Returns
    ``(Fs, dr, wc)``.
    """
    Fy = J[:, :n]
    wc = np.asarray(wz[:n], dtype=float)
    # rows by the whole Jacobian [F_y F_mu] (F_mu is not zero at a fold, so the scaling does
    # not cancel the singularity of F_y, as a row scaling by F_y alone would for n = 1)
    r = abs_row_sums(J, np.asarray(wz[: J.shape[1]], dtype=float))
    r[r == 0] = 1.0
    dr = 1.0 / r
    if issparse(Fy):
        return (diags(dr) @ Fy @ diags(wc)).tocsc(), dr, wc
    return dr[:, None] * Fy * wc[None, :], dr, wc


def locate_nrs(
    problem: ContinuationProblem,
    z0: np.ndarray,
    v0: np.ndarray,
    lam: float,
    wz: np.ndarray,
    opts: Any,
    dr: np.ndarray,
    wc: np.ndarray,
) -> tuple[np.ndarray, np.ndarray] | None:
    """Solve the Newton-Raphson-Seydel system (paper eq. 7) ``F = 0, Fs v = lam v, |v| = 1``
    for ``(z, v)`` with the scaled ``Fs = diag(dr) F_y diag(wc)`` (:func:`scaled_fy`); ``v``
    is the scaled eigenvector (the unscaled null direction is ``wc * v``). None when Newton
    does not converge."""
    n = problem.n
    v0 = np.asarray(v0, dtype=float)
    v0 = v0 / np.linalg.norm(v0)
    Z0 = np.concatenate([z0, v0])
    scale = np.concatenate([wz, np.ones(n)])
    res = newton(
        lambda Z: problem.sys_eval("nrs", Z, lam, dr, wc),
        Z0,
        scale=scale,
        tol=opts.tol,
        ftol=opts.ftol,
        maxiter=opts.max_newton_iter_locate,
    )
    if not res.converged:
        return None
    return res.x[: problem.nz], res.x[problem.nz :]


def locate_hopf(
    problem: ContinuationProblem,
    z0: np.ndarray,
    omega0: float,
    q0: np.ndarray,
    wz: np.ndarray,
    opts: Any,
    index: int = -1,
) -> SpecialPoint | None:
    """Newton on the Hopf extended system; None when it fails or omega -> 0."""
    n, ns = problem.n, problem.ns
    q0 = orient_complex(np.asarray(q0, dtype=complex) / np.linalg.norm(q0))
    c = q0.real / float(q0.real @ q0.real)
    Z0 = np.concatenate([z0, q0.real, q0.imag, [omega0]])
    qs = float(np.max(np.abs(q0)))
    scale = np.concatenate([wz, np.full(2 * ns, qs), [max(abs(omega0), 1e-12)]])
    res = newton(
        lambda Z: problem.sys_eval("hopf", Z, c),
        Z0,
        scale=scale,
        tol=opts.tol,
        ftol=opts.ftol,
        maxiter=opts.max_newton_iter_locate,
    )
    if not res.converged:
        return None
    nz = problem.nz
    z = res.x[:nz]
    qr = res.x[nz : nz + ns]
    qi = res.x[nz + ns : nz + 2 * ns]
    om = float(res.x[-1])
    if abs(om) < 1e-8 * max(1.0, abs(omega0)):
        return None
    q = qr + 1j * qi
    if om < 0:
        om = -om
        q = np.conj(q)
    l1_note = None
    try:
        l1 = hopf_lyapunov(problem, z, om, q)
    except np.linalg.LinAlgError:
        l1, l1_note = None, "A is singular at the Hopf point (a zero eigenvalue beside the pair)"
    if l1 is None and l1_note is None:
        l1_note = (
            "l1 needs the nonlinear terms of the dynamics: pass stability=None (dF/dy) or a "
            "VectorField"
        )
    f = problem.F(z)
    if l1 is None:
        crit = None
    elif l1 < 0:
        crit = "supercritical"
    elif l1 > 0:
        crit = "subcritical"
    else:
        crit = "degenerate"
    data: dict[str, Any] = {
        "omega": om,
        "period": 2 * np.pi / om,
        "l1": l1,
        "criticality": crit,
        "located": True,
        "q": q / np.linalg.norm(q),
        "residual": float(np.max(np.abs(f))),
        "newton_iters": res.nit,
    }
    if l1_note:
        data["l1_note"] = l1_note
    mu2 = None if problem.m == 1 else float(z[n + 1])
    return SpecialPoint("hopf", float(z[n]), z[:n].copy(), index, mu2, True, data)


def bp_tangents(
    problem: ContinuationProblem, z: np.ndarray, wz: np.ndarray
) -> tuple[list[np.ndarray], np.ndarray]:
    """Tangents of the two branches through a simple branch point (algebraic branching eq.).

    Returns the tangents (unscaled, unit in the scaled norm) and the left null vector phi.
    Empty list when the branching equation has no real root (isolated point).
    """
    _, J = problem.FJ(z)
    if issparse(J):
        Js = J @ diags(wz)
        phi = null_space_sparse(Js.T, 1)[:, 0]
        E = null_space_sparse(Js, 2)
        e1, e2 = E[:, 0] * wz, E[:, 1] * wz
    else:
        Js = J * wz[None, :]
        U, _, Vt = np.linalg.svd(Js)
        phi = U[:, -1]
        e1 = Vt[-1] * wz
        e2 = Vt[-2] * wz
    c11 = float(phi @ problem.D2(z, e1, e1))
    c12 = float(phi @ problem.D2(z, e1, e2))
    c22 = float(phi @ problem.D2(z, e2, e2))
    R = np.hypot(0.5 * (c11 - c22), c12)
    out: list[np.ndarray] = []
    if R > 0:
        rhs = -0.5 * (c11 + c22) / R
        if abs(rhs) <= 1 + 1e-12:
            delta = np.arctan2(c12, 0.5 * (c11 - c22))
            ac = np.arccos(np.clip(rhs, -1, 1))
            for sgn in (1, -1):
                th = 0.5 * (delta + sgn * ac)
                t = np.cos(th) * e1 + np.sin(th) * e2
                out.append(t / np.linalg.norm(t / wz))
    return out, phi


def locate_bp(
    problem: ContinuationProblem,
    z0: np.ndarray,
    wz: np.ndarray,
    opts: Any,
    t_branch: np.ndarray,
    index: int = -1,
) -> SpecialPoint | None:
    """Newton on the branch-point system from z0; also the tangent of the other branch."""
    n = problem.n
    _, J = problem.FJ(z0)
    if issparse(J):
        phi0 = null_space_sparse((J @ diags(wz)).T, 1)[:, 0]
    else:
        U, _, _ = np.linalg.svd(J * wz[None, :])
        phi0 = U[:, -1]
    c = phi0.copy()
    Z0 = np.concatenate([z0, phi0, [0.0]])
    scale = np.concatenate([wz, np.ones(n), [1.0]])
    res = newton(
        lambda Z: problem.sys_eval("bp", Z, c),
        Z0,
        scale=scale,
        tol=opts.tol,
        ftol=opts.ftol,
        maxiter=opts.max_newton_iter_locate,
    )
    if not res.converged:
        return None
    nz = problem.nz
    z = res.x[:nz]
    beta = float(res.x[-1])
    tangents, phi = bp_tangents(problem, z, wz)
    data: dict[str, Any] = {"phi": phi, "beta": beta, "newton_iters": res.nit}
    if len(tangents) == 2:
        tb = t_branch / np.linalg.norm(t_branch / wz)
        cos = [abs(float((t / wz) @ (tb / wz))) for t in tangents]
        k = int(np.argmax(cos))
        data["tangent_branch"] = tangents[k]
        data["tangent_other"] = tangents[1 - k]
    data["residual"] = float(np.max(np.abs(problem.F(z))))
    return SpecialPoint("branch-point", float(z[n]), z[:n].copy(), index, None, True, data)


def locate_on_curve(
    G: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]],
    Za: np.ndarray,
    ta: np.ndarray,
    Zb: np.ndarray,
    ga: float,
    gb: float,
    test: Callable[[np.ndarray, np.ndarray], float],
    wz: np.ndarray,
    opts: Any,
) -> tuple[np.ndarray, bool]:
    """Root of a test function between two curve points by the Illinois method.

    Each trial point is the solution of G(Z) = 0 with the pseudo-arclength condition
    ``(ta/wz^2).(Z - Za) = sigma``; ``test(Z, dG)`` gives the test function value.
    Returns (Z, converged).
    """
    tw = ta / wz**2
    sb = float(tw @ (Zb - Za))
    sa = 0.0
    fa, fb = ga, gb
    Zs = Za.copy()
    side = 0
    ok = False
    s_prev = np.inf
    for _ in range(60):
        if fb == fa:
            break
        s = sb - fb * (sb - sa) / (fb - fa)
        if not (min(sa, sb) <= s <= max(sa, sb)):
            s = 0.5 * (sa + sb)
        Zp = Za + (s / sb) * (Zb - Za) if sb != 0 else Za.copy()

        def aug(Z: np.ndarray, s: float = s) -> tuple[np.ndarray, np.ndarray]:
            g, dg = G(Z)
            return np.concatenate([g, [tw @ (Z - Za) - s]]), border(dg, tw)

        res = newton(aug, Zp, scale=wz, tol=opts.tol, ftol=opts.ftol, maxiter=12)
        if not res.converged:
            break
        Zs = res.x
        _, dg = G(Zs)
        fs = test(Zs, dg)
        if not np.isfinite(fs):
            break
        if fs == 0 or abs(s - s_prev) < opts.locate_tol * max(1.0, abs(s)):
            ok = True
            break
        s_prev = s
        if np.sign(fs) == np.sign(fb):
            sb, fb = s, fs
            if side == -1:
                fa *= 0.5
            side = -1
        else:
            sa, fa = s, fs
            if side == 1:
                fb *= 0.5
            side = 1
        if abs(sb - sa) < opts.locate_tol * max(1.0, abs(float(tw @ (Zb - Za)))):
            ok = True
            break
    return Zs, ok
