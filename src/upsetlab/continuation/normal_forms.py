"""Normal-form coefficients of folds and Hopf points (Kuznetsov / MATCONT normalisation)."""

from __future__ import annotations

import numpy as np

from .problem import ContinuationProblem

__all__ = ["fold_coefficients", "hopf_lyapunov", "left_null_vector"]


def left_null_vector(M: np.ndarray) -> np.ndarray:
    """Unit left singular vector of the smallest singular value of M."""
    U, _, _ = np.linalg.svd(M)
    return U[:, -1]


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
    p = left_null_vector(Fy)
    pq = float(p @ q)
    if abs(pq) < 1e-14:
        # Bogdanov-Takens-like degeneracy: <p, q> = 0, normalisation impossible
        return {"a": None, "b": None, "q": q, "p": p, "pq": pq}
    p = p / pq
    a = 0.5 * float(p @ problem.B(z, q, q))
    b = float(p @ J[:, n])
    return {"a": a, "b": b, "q": q, "p": p, "pq": pq}


def hopf_lyapunov(
    problem: ContinuationProblem, z: np.ndarray, omega: float, q: np.ndarray
) -> float | None:
    """First Lyapunov coefficient l1 of a Hopf point (Kuznetsov's formula).

    ``l1 = 1/(2 omega) Re[<p, C(q,q,qbar)> - 2 <p, B(q, A^-1 B(q,qbar))>
    + <p, B(qbar, (2 i omega I - A)^-1 B(q,q))>]`` with ``A q = i omega q``,
    ``A^T p = -i omega p``, ``<q,q> = 1``, ``<p,q> = 1`` and ``<x,y> = conj(x).y``.
    ``l1 < 0``: supercritical (stable cycles), ``l1 > 0``: subcritical.

    Only defined when the stability matrix is dF/dy (not for a user-given state matrix of a
    control system); returns None otherwise.
    """
    if problem.stability_kind != "jacobian":
        return None
    n = problem.n
    _, J = problem.FJ(z)
    A = J[:, :n]
    omega = abs(float(omega))
    q = np.asarray(q, dtype=complex)
    # refine q as the eigenvector of i omega
    w, V = np.linalg.eig(A)
    k = int(np.argmin(np.abs(w - 1j * omega)))
    q = V[:, k]
    q = q / np.linalg.norm(q)
    wl, Vl = np.linalg.eig(A.T)
    k = int(np.argmin(np.abs(wl + 1j * omega)))
    p = Vl[:, k]
    p = p / np.conj(np.vdot(p, q))
    qb = np.conj(q)
    Bqqb = problem.B(z, q, qb)
    Bqq = problem.B(z, q, q)
    h11 = np.linalg.solve(A.astype(complex), Bqqb)
    h20 = np.linalg.solve(2j * omega * np.eye(n) - A, Bqq)
    val = (
        np.vdot(p, problem.C(z, q, q, qb))
        - 2 * np.vdot(p, problem.B(z, q, h11))
        + np.vdot(p, problem.B(z, qb, h20))
    )
    return float(np.real(val) / (2 * omega))
