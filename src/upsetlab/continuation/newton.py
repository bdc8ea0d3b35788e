"""Newton iteration (dense or sparse Jacobian) with scaled convergence tests.

A non-finite residual or a singular Jacobian ends the iteration with a message; an exception
raised by the function itself (a user error) is not caught.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .linalg import dense_solve_only, factor, issparse, lstsq_min_norm

__all__ = ["NewtonResult", "newton"]


@dataclass
class NewtonResult:
    """Outcome of :func:`newton`.

    Attributes
    ----------
    x : ndarray
        Last iterate (the solution when ``converged``).
    converged : bool
    nit : int
        Iterations made (Jacobian factorisations).
    message : str
        ``"converged"`` or why it failed: ``"NaN in F"``, ``"singular Jacobian"``,
        ``"no convergence in N iterations"``, ``"step too large"``.
    jac : ndarray or None
        Jacobian at the last evaluated iterate.
    res : ndarray or None
        Residual at the last evaluated iterate.
    """

    x: np.ndarray
    converged: bool
    nit: int
    message: str
    jac: np.ndarray | None = None
    res: np.ndarray | None = None


def newton(
    fun: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]],
    x0: np.ndarray,
    *,
    scale: np.ndarray | None = None,
    tol: float = 1e-10,
    ftol: float = 1e-8,
    maxiter: int = 10,
    max_step: float = np.inf,
) -> NewtonResult:
    """Solve G(x) = 0 by Newton's method for square (or, by least squares, over-determined) G.

    Parameters
    ----------
    fun : callable
        ``fun(x) -> (G, dG)``.
    x0 : ndarray
        Initial guess.
    scale : ndarray, optional
        Typical sizes of the components of x; the step test is
        ``max_i |dx_i| / scale_i < tol`` and the residual test divides each equation by
        ``sum_j |dG_ij| scale_j``.
    tol, ftol : float
        Step and residual tolerances.
    maxiter : int
        Maximum iterations.
    max_step : float
        Largest accepted scaled step (guards against jumping to another branch).

    Returns
    -------
    NewtonResult
    """
    x = np.array(x0, dtype=float)
    w = np.ones_like(x) if scale is None else np.asarray(scale, dtype=float)
    with np.errstate(all="ignore"):
        return _iterate(fun, x, w, tol, ftol, maxiter, max_step)


def _iterate(fun, x, w, tol, ftol, maxiter, max_step) -> NewtonResult:  # noqa: ANN001
    """The Newton loop of :func:`newton` (inside one ``np.errstate``)."""
    g = dg = None
    isfinite = np.isfinite
    for it in range(1, maxiter + 1):
        g, dg = fun(x)  # an exception of F (a user error) reaches the caller
        sparse = type(dg) is not np.ndarray and issparse(dg)
        if not (isfinite(g).all() and isfinite(dg.data if sparse else dg).all()):
            return NewtonResult(x, False, it, "NaN in F", dg, g)
        rows = (abs(dg) @ w) if sparse else (np.abs(dg) @ w)
        if not rows.all():
            rows[rows == 0] = 1.0
        rnorm = float((np.abs(g) / rows).max()) if g.size else 0.0
        if rnorm < 1e-15:
            return NewtonResult(x, True, it - 1, "converged", dg, g)
        try:
            if dg.shape[0] != dg.shape[1]:
                dx = lstsq_min_norm(dg, -g)
            elif sparse:
                dx = factor(dg).solve(-g)
            else:
                dx = dense_solve_only(dg, -g)
        except np.linalg.LinAlgError:
            return NewtonResult(x, False, it, "singular Jacobian", dg, g)
        if not isfinite(dx).all():
            return NewtonResult(x, False, it, "singular Jacobian", dg, g)
        snorm = float((np.abs(dx) / w).max())
        if snorm > max_step:
            return NewtonResult(x, False, it, "step too large", dg, g)
        x = x + dx
        if snorm < tol and rnorm < ftol:
            return NewtonResult(x, True, it, "converged", dg, g)
    return NewtonResult(x, False, maxiter, f"no convergence in {maxiter} iterations", dg, g)
