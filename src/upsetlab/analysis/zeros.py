"""Transmission (invariant) zeros and PBH tests of ``(A, B, C, D)``.

Invariant zeros are the finite values ``s`` where the Rosenbrock system matrix

.. math:: P(s) = \\begin{pmatrix} sI - A & -B \\\\ C & D \\end{pmatrix}

loses rank below its normal rank. For a square system (as many inputs as outputs) with a
regular pencil they are the finite generalized eigenvalues of
``([[A, B], [C, D]], [[I, 0], [0, 0]])`` (:func:`scipy.linalg.eig`). A non-square system is
squared down: its zeros are among those of ``W C, W D`` (tall) or ``B W`` (wide) for a random
full-rank ``W``; each candidate is kept only if it makes the *original* pencil lose rank
(checked with the singular values of ``P(s)``). This needs no GPL code (SLICOT is not used).
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla


def _pencil(A, B, C, D):
    n, m = B.shape
    p = C.shape[0]
    M = np.block([[A, B], [C, D]])
    N = np.zeros((n + p, n + m))
    N[:n, :n] = np.eye(n)
    return M, N


def _square_zeros(A, B, C, D, *, inf_tol: float = 1e-9) -> np.ndarray:
    M, N = _pencil(A, B, C, D)
    if M.shape[0] != M.shape[1]:
        raise ValueError("pencil is not square")
    if M.size == 0:
        return np.zeros(0, dtype=complex)
    alpha, beta = sla.eig(M, N, right=False, homogeneous_eigvals=True)
    scale = max(1.0, np.linalg.norm(M, 1))
    out = []
    for a, b in zip(alpha, beta, strict=True):
        if abs(b) <= inf_tol * abs(a) or (abs(a) < 1e-14 * scale and abs(b) < 1e-14):
            continue  # infinite zero, or an indeterminate 0/0 of a singular pencil
        out.append(a / b)
    return np.array(out, dtype=complex)


def normal_rank(A, B, C, D, *, samples: int = 3, seed: int = 0) -> int:
    """Normal rank of the system matrix (its rank at generic ``s``)."""
    rng = np.random.default_rng(seed)
    n = A.shape[0]
    M, N = _pencil(A, B, C, D)
    ranks = []
    scale = max(1.0, np.linalg.norm(M, 2))
    for _ in range(samples):
        s = complex(rng.normal(), rng.normal()) * scale
        P = s * N - M
        sv = np.linalg.svd(P, compute_uv=False)
        ranks.append(int(np.sum(sv > 1e-10 * sv[0])) if sv.size else 0)
    del n
    return max(ranks)


def _is_zero(A, B, C, D, s, nrank, tol) -> bool:
    M, N = _pencil(A, B, C, D)
    P = s * N - M
    sv = np.linalg.svd(P, compute_uv=False)
    if nrank == 0:
        return False
    return bool(sv[nrank - 1] <= tol * max(sv[0], 1.0))


def transmission_zeros(A, B, C, D=None, *, tol: float = 1e-8, seed: int = 0) -> np.ndarray:
    """Invariant zeros of ``(A, B, C, D)`` (see the module docstring).

    Parameters
    ----------
    A, B, C, D
        State-space matrices (``D`` defaults to zero).
    tol
        Relative singular-value threshold for keeping a candidate of a non-square system.
    seed
        Seed of the random squaring-down matrix.

    Returns
    -------
    numpy.ndarray
        Complex zeros, sorted by real then imaginary part.
    """
    A = np.atleast_2d(np.asarray(A, dtype=float))
    B = np.asarray(B, dtype=float).reshape(A.shape[0], -1)
    C = np.asarray(C, dtype=float).reshape(-1, A.shape[0])
    D = np.zeros((C.shape[0], B.shape[1])) if D is None else np.asarray(D, dtype=float)
    D = D.reshape(C.shape[0], B.shape[1])
    m, p = B.shape[1], C.shape[0]
    if m == p:
        nrank = normal_rank(A, B, C, D, seed=seed)
        z = _square_zeros(A, B, C, D)
        if nrank < A.shape[0] + m:  # singular pencil: keep only genuine rank drops
            z = np.array([s for s in z if _is_zero(A, B, C, D, s, nrank, tol)], dtype=complex)
        return _sort(z)
    rng = np.random.default_rng(seed)
    nrank = normal_rank(A, B, C, D, seed=seed)
    if p > m:
        W = np.linalg.qr(rng.normal(size=(p, m)))[0].T  # m x p, orthonormal rows
        cand = _square_zeros(A, B, W @ C, W @ D)
    else:
        W = np.linalg.qr(rng.normal(size=(m, p)))[0]  # m x p
        cand = _square_zeros(A, B @ W, C, D @ W)
    keep = [s for s in cand if _is_zero(A, B, C, D, s, nrank, tol)]
    return _sort(np.array(keep, dtype=complex))


def _sort(z: np.ndarray) -> np.ndarray:
    if z.size == 0:
        return z.astype(complex)
    z = np.where(np.abs(z.imag) < 1e-12 * np.maximum(1.0, np.abs(z)), z.real + 0j, z)
    return z[np.lexsort((z.imag, z.real))]


def pbh_controllability(A, B, lam: complex) -> float:
    """PBH measure: smallest singular value of ``[A - lam I, B]`` over ``|[A, B]|``.

    Zero (to rounding) means the mode ``lam`` is uncontrollable.
    """
    n = A.shape[0]
    M = np.hstack([A - lam * np.eye(n), B])
    sv = np.linalg.svd(M, compute_uv=False)
    return float(sv[-1] / max(np.linalg.norm(np.hstack([A, B]), 2), 1e-300)) if n else 1.0


def pbh_observability(A, C, lam: complex) -> float:
    """PBH measure: smallest singular value of ``[A - lam I; C]`` over ``|[A; C]|``."""
    return pbh_controllability(A.T, C.T, lam)
