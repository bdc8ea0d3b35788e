"""Normal-form coefficients of folds and Hopf points (Kuznetsov / MATCONT normalisation)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from scipy.sparse import identity

from .linalg import eig_near, factor, issparse
from .linalg import left_null_vector as _left_null_vector
from .problem import ContinuationProblem

__all__ = ["fold_coefficients", "hopf_lyapunov", "left_null_vector", "lyapunov_coefficient"]


def left_null_vector(M: Any, q: np.ndarray | None = None) -> np.ndarray:
    """Unit left singular vector of the smallest singular value of M (dense), or the left
    null vector by a bordered transposed solve with the right null vector q (sparse M; see
    :func:`upsetlab.continuation.linalg.left_null_vector`)."""
    return _left_null_vector(M, q)


def fold_coefficients(
    problem: ContinuationProblem, z: np.ndarray, q: np.ndarray, J: np.ndarray | None = None
) -> dict[str, float | np.ndarray]:
    """Quadratic coefficient of a fold.

    With F_y q = 0, F_y^T p = 0, <q, q> = 1 and <p, q> = 1 the restriction of the flow to the
    centre manifold is ``xi' = b (mu - mu0) + a xi^2 + ...`` with ``a = 1/2 <p, F_yy(q, q)>``
    and ``b = <p, F_mu>``.  ``a != 0`` is the fold's non-degeneracy; ``a = 0`` on a fold
    curve is a cusp.  The sign of ``a`` depends on the orientation of q.

    Returns
    -------
    dict with ``a``, ``b``, ``q``, ``p``.
    """
    n = problem.n
    if J is None:
        _, J = problem.FJ(z)
    Fy = J[:, :n]
    q = np.asarray(q, dtype=float)
    q = q / np.linalg.norm(q)
    p = left_null_vector(Fy, q)
    pq = float(p @ q)
    if abs(pq) < 1e-14:
        # Bogdanov-Takens-like degeneracy: <p, q> = 0, normalisation impossible
        return {"a": None, "b": None, "q": q, "p": p, "pq": pq}
    p = p / pq
    a = 0.5 * float(p @ problem.B(z, q, q))
    Fmu = J[:, n].toarray().ravel() if issparse(J) else J[:, n]
    b = float(p @ Fmu)
    return {"a": a, "b": b, "q": q, "p": p, "pq": pq}


def lyapunov_coefficient(
    A: np.ndarray,
    B: Callable[[np.ndarray, np.ndarray], np.ndarray],
    C: Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray],
    omega: float,
) -> float:
    """First Lyapunov coefficient of ``x' = A x + B(x, x)/2 + C(x, x, x)/6 + ...`` at a Hopf point.

    Kuznetsov, *Elements of Applied Bifurcation Theory* (3rd ed.), eq. (3.20) and its
    n-dimensional form (5.39)::

        l1 = 1/(2 omega) Re[<p, C(q, q, qbar)> - 2 <p, B(q, A^-1 B(q, qbar))>
                            + <p, B(qbar, (2 i omega I - A)^-1 B(q, q))>]

    with ``A q = i omega q``, ``A^T p = -i omega p``, ``<q, q> = 1``, ``<p, q> = 1`` and
    ``<x, y> = conj(x).y``. ``l1 < 0``: supercritical (a stable cycle is born on the side
    where the equilibrium is unstable: a soft loss of stability); ``l1 > 0``: subcritical
    (an unstable cycle exists on the stable side: a hard loss of stability).

    Parameters
    ----------
    A : (n, n) array
        Jacobian at the Hopf point (a pair of eigenvalues ``+-i omega``).
    B, C : callable
        The second and third derivatives as symmetric multilinear forms, accepting complex
        vectors.
    omega : float
        Hopf frequency (its sign is ignored); refined to the eigenvalue of ``A`` nearest
        ``i omega``.

    Raises
    ------
    numpy.linalg.LinAlgError
        When ``A`` is singular (a zero eigenvalue beside the pair: Bogdanov-Takens or
        fold-Hopf) and ``A^-1`` does not exist.
    """
    if issparse(A):
        # sparse: the eigenpairs near +-i omega by shift-invert, the solves by SuperLU
        A = A.tocsc()
        n = A.shape[0]
        lam, q = eig_near(A, 1j * abs(float(omega)))
        om = float(lam.imag)
        q = q / np.linalg.norm(q)
        _, p = eig_near(A.T, -1j * om)
        p = p / np.conj(np.vdot(p, q))
        qb = np.conj(q)
        h11 = factor(A.astype(complex)).solve(B(q, qb).astype(complex))
        h20 = factor((2j * om * identity(n, format="csc") - A).tocsc()).solve(
            np.asarray(B(q, q), dtype=complex)
        )
    else:
        A = np.asarray(A, dtype=float)
        n = A.shape[0]
        w, V = np.linalg.eig(A)
        k = int(np.argmin(np.abs(w - 1j * abs(float(omega)))))
        om = float(w[k].imag)
        q = V[:, k]
        q = q / np.linalg.norm(q)
        wl, Vl = np.linalg.eig(A.T)
        kl = int(np.argmin(np.abs(wl + 1j * om)))
        p = Vl[:, kl]
        p = p / np.conj(np.vdot(p, q))
        qb = np.conj(q)
        h11 = np.linalg.solve(A.astype(complex), B(q, qb))
        h20 = np.linalg.solve(2j * om * np.eye(n) - A, B(q, q))
    val = np.vdot(p, C(q, q, qb)) - 2 * np.vdot(p, B(q, h11)) + np.vdot(p, B(qb, h20))
    return float(np.real(val) / (2 * om))


def hopf_lyapunov(
    problem: ContinuationProblem, z: np.ndarray, omega: float, q: np.ndarray | None = None
) -> float | None:
    """First Lyapunov coefficient l1 of a Hopf point of the problem (see
    :func:`lyapunov_coefficient`).

    For the default stability (dF/dy) the derivatives are those of F in y; for a
    :class:`~upsetlab.continuation.problem.VectorField` those of its f in x (the open-loop
    dynamics at the point's fixed inputs). For a leading block or a bare matrix callable the
    nonlinear terms are not defined: None. ``q`` is accepted for compatibility and unused
    (the eigenvector is recomputed from A).
    """
    kind = problem.stability_kind
    if kind == "jacobian":
        _, J = problem.FJ(z)
        A = J[:, : problem.n]
        return lyapunov_coefficient(
            A, lambda u, v: problem.B(z, u, v), lambda u, v, w: problem.C(z, u, v, w), omega
        )
    if kind == "vector_field":
        A = problem.A(z)
        return lyapunov_coefficient(
            A, lambda u, v: problem.vf_B(z, u, v), lambda u, v, w: problem.vf_C(z, u, v, w), omega
        )
    return None
