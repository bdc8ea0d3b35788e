"""Linear algebra of the continuation engine, dense (NumPy/LAPACK) or sparse (SciPy/SuperLU).

Every matrix the methods handle is either a dense ``ndarray`` or a ``scipy.sparse`` CSC
matrix (the sparse path, chosen by :func:`use_sparse`); the functions here take either and
do the same mathematics:

* :func:`border` appends a dense row to a Jacobian (the bordered systems of the corrector
  and of the tangent); on the sparse path it scatters into a cached CSC pattern, no
  conversion;
* :func:`factor` gives an LU factorization with ``solve`` (also transposed) and ``sign``,
  the sign of the determinant (the branch-point test function): on the sparse path from
  SuperLU's factors, ``sign(det) = sign(P_r) sign(P_c) prod sign(U_ii)`` (L has a unit
  diagonal);
* :func:`eigs_near_zero` gives a few eigenvalues nearest the origin by ARPACK shift-invert
  (the stability of a large branch), :func:`eig_near` one eigenpair near a given shift;
* :func:`null_vector` and :func:`left_null_vector` by a bordered solve or inverse iteration.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.linalg.lapack import dgeev as _dgeev
from scipy.linalg.lapack import dgesv as _dgesv
from scipy.linalg.lapack import dgetrf as _dgetrf
from scipy.linalg.lapack import dgetrs as _dgetrs
from scipy.sparse.csgraph import connected_components

__all__ = [
    "SPARSE_MIN_N",
    "SPARSE_MAX_DENSITY",
    "use_sparse",
    "issparse",
    "all_finite",
    "abs_row_sums",
    "border",
    "factor",
    "solve",
    "dense_solve",
    "dense_eigvals",
    "eigs_near_zero",
    "eig_near",
    "null_vector",
    "left_null_vector",
    "null_space_sparse",
    "lstsq_min_norm",
    "spectral_radius_bound",
]

#: The sparse path is chosen automatically from this many unknowns ...
SPARSE_MIN_N = 150
#: ... when at most this fraction of the Jacobian is structurally nonzero.
SPARSE_MAX_DENSITY = 0.05


def use_sparse(n: int, nnz: int, choice: str = "auto") -> bool:
    """Whether to use the sparse path for n unknowns and nnz Jacobian nonzeros.

    ``choice`` is the option ``linear_solver``: ``"dense"``, ``"sparse"`` or ``"auto"``
    (sparse when ``n >= SPARSE_MIN_N`` and ``nnz <= SPARSE_MAX_DENSITY n (n + 1)``).
    """
    if choice == "dense":
        return False
    if choice == "sparse":
        return True
    return n >= SPARSE_MIN_N and nnz <= SPARSE_MAX_DENSITY * n * (n + 1)


def issparse(M: Any) -> bool:
    """Whether M is a scipy.sparse matrix."""
    return sp.issparse(M)


def all_finite(M: Any) -> bool:
    """All entries (the stored ones of a sparse matrix) finite."""
    a = M.data if sp.issparse(M) else M
    return bool(np.isfinite(a).all())


def abs_row_sums(M: Any, w: np.ndarray) -> np.ndarray:
    """``|M| @ w`` (row scales of the Newton residual test)."""
    if sp.issparse(M):
        return abs(M) @ w
    return np.abs(M) @ w


# --------------------------------------------------------------------------- bordering
_PATTERNS: dict[int, tuple[Any, Any, np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = {}


def _pattern(J: sp.csc_matrix) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Indices of the bordered CSC matrix [J; r^T] for J's pattern (cached by its arrays)."""
    key = id(J.indices)
    hit = _PATTERNS.get(key)
    if hit is not None and hit[0] is J.indices and hit[1] is J.indptr:
        return hit[2], hit[3], hit[4], hit[5]
    nrow, ncol = J.shape
    indptr = J.indptr.astype(np.int64)
    counts = np.diff(indptr)
    new_indptr = indptr + np.arange(ncol + 1)
    col_of = np.repeat(np.arange(ncol), counts)
    pos_j = np.arange(J.nnz) + col_of
    pos_b = new_indptr[1:] - 1
    indices = np.empty(J.nnz + ncol, dtype=np.int64)
    indices[pos_j] = J.indices
    indices[pos_b] = nrow
    if len(_PATTERNS) > 32:
        _PATTERNS.clear()
    _PATTERNS[key] = (J.indices, J.indptr, new_indptr, indices, pos_j, pos_b)
    return new_indptr, indices, pos_j, pos_b


def border(J: Any, row: np.ndarray) -> Any:
    """The square matrix ``[J; row^T]`` (J of shape (n, n + 1)), dense or CSC like J."""
    if not sp.issparse(J):
        M = np.empty((J.shape[0] + 1, J.shape[1]))
        M[:-1] = J
        M[-1] = row
        return M
    if J.format != "csc" or not J.has_sorted_indices:
        J = sp.csc_matrix(J)
        J.sort_indices()
    indptr, indices, pos_j, pos_b = _pattern(J)
    data = np.empty(indices.size)
    data[pos_j] = J.data
    data[pos_b] = row
    return sp.csc_matrix((data, indices, indptr), shape=(J.shape[0] + 1, J.shape[1]))


# --------------------------------------------------------------------------- LU
def _perm_sign(p: np.ndarray) -> int:
    """Sign of a permutation: (-1)^(n - number of cycles), cycles as connected components."""
    n = p.size
    if n == 0:
        return 1
    g = sp.csr_matrix((np.ones(n), (np.arange(n), np.asarray(p))), shape=(n, n))
    cycles, _ = connected_components(g, directed=True, connection="weak")
    return -1 if (n - cycles) % 2 else 1


class Factor:
    """LU factorization of a square dense or sparse matrix.

    Raises ``numpy.linalg.LinAlgError`` when the matrix is exactly singular (or not finite).
    """

    def __init__(self, M: Any) -> None:
        self.sparse = sp.issparse(M)
        self.shape = M.shape
        if self.sparse:
            try:
                self._lu = spla.splu(sp.csc_matrix(M))
            except RuntimeError as exc:  # "Factor is exactly singular"
                raise np.linalg.LinAlgError(str(exc)) from exc
        else:
            with np.errstate(all="ignore"):
                lu, piv = sla.lu_factor(M, check_finite=True)
            d = np.diag(lu)
            if not np.all(d != 0):
                raise np.linalg.LinAlgError("Singular matrix")
            self._lu = (lu, piv)
        self._sign: float | None = None

    def solve(self, b: np.ndarray, trans: bool = False) -> np.ndarray:
        """Solve ``M x = b`` (``M^T x = b`` when ``trans``)."""
        if self.sparse:
            x = self._lu.solve(np.asarray(b), trans="T" if trans else "N")
        else:
            x = sla.lu_solve(self._lu, b, trans=1 if trans else 0, check_finite=False)
        return x

    def diag_u(self) -> np.ndarray:
        """Diagonal of U."""
        return self._lu.U.diagonal() if self.sparse else np.diag(self._lu[0])

    def sign(self) -> float:
        """Sign of the determinant of M (+1 or -1)."""
        if self._sign is None:
            d = self.diag_u()
            s = -1 if np.count_nonzero(d < 0) % 2 else 1
            if self.sparse:
                s *= _perm_sign(self._lu.perm_r) * _perm_sign(self._lu.perm_c)
            else:
                piv = self._lu[1]
                s *= -1 if np.count_nonzero(piv != np.arange(piv.size)) % 2 else 1
            self._sign = float(s)
        return self._sign

    def pivot_ratio(self) -> float:
        """min |U_ii| / max |U_ii|: a (rough) indicator of near-singularity."""
        d = np.abs(self.diag_u())
        return float(d.min() / d.max()) if d.size and d.max() > 0 else 0.0


def factor(M: Any) -> Factor:
    """LU factorization of M (dense LAPACK or sparse SuperLU)."""
    return Factor(M)


def solve(M: Any, b: np.ndarray) -> np.ndarray:
    """Solve ``M x = b`` for square M (LinAlgError when singular)."""
    if sp.issparse(M):
        return Factor(M).solve(b)
    return dense_solve(M, b)[0]


def dense_solve(M: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, float]:
    """``M x = b`` by LAPACK ``dgesv`` directly (a few microseconds for small M, against
    about ten for ``numpy.linalg.solve``), and the sign of det M from the same LU factors.

    Raises ``numpy.linalg.LinAlgError`` when M is exactly singular.
    """
    lu, piv, x, info = _dgesv(M, b)
    if info != 0:
        raise np.linalg.LinAlgError("Singular matrix" if info > 0 else f"dgesv info={info}")
    d = lu.diagonal()
    neg = int((d < 0).sum()) + int((piv != _arange(piv.size)).sum())
    return x, (-1.0 if neg % 2 else 1.0)


def dense_solve_only(M: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``M x = b`` by LAPACK ``dgesv`` (as :func:`dense_solve`, without the determinant's
    sign). Raises ``numpy.linalg.LinAlgError`` when M is exactly singular."""
    _, _, x, info = _dgesv(M, b)
    if info != 0:
        raise np.linalg.LinAlgError("Singular matrix" if info > 0 else f"dgesv info={info}")
    return x


def dense_lu(M: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """LU factors of a dense square M by LAPACK ``dgetrf`` directly, for several solves with
    :func:`dense_lu_solve` (each the same as :func:`dense_solve`'s ``dgesv``, which is
    ``dgetrf`` + ``dgetrs``). Raises ``numpy.linalg.LinAlgError`` when M is exactly singular."""
    lu, piv, info = _dgetrf(M)
    if info != 0:
        raise np.linalg.LinAlgError("Singular matrix" if info > 0 else f"dgetrf info={info}")
    return lu, piv


def dense_lu_solve(lu: tuple[np.ndarray, np.ndarray], b: np.ndarray) -> np.ndarray:
    """``M x = b`` from the factors of :func:`dense_lu` (LAPACK ``dgetrs``)."""
    x, info = _dgetrs(lu[0], lu[1], b)
    if info != 0:
        raise np.linalg.LinAlgError(f"dgetrs info={info}")
    return x


_ARANGE: dict[int, np.ndarray] = {}


def _arange(n: int) -> np.ndarray:
    a = _ARANGE.get(n)
    if a is None:
        a = _ARANGE.setdefault(n, np.arange(n, dtype=np.int32))
    return a


def dense_eigvals(A: np.ndarray) -> np.ndarray:
    """All eigenvalues of a dense real A by LAPACK ``dgeev`` directly (complex array)."""
    wr, wi, _, _, info = _dgeev(A, compute_vl=0, compute_vr=0)
    if info != 0:
        raise np.linalg.LinAlgError(f"dgeev info={info}: eigenvalues did not converge")
    return wr + 1j * wi


def lstsq_min_norm(M: Any, b: np.ndarray) -> np.ndarray:
    """Least-squares (over-determined) or minimum-norm (under-determined) solution."""
    if not sp.issparse(M):
        return np.linalg.lstsq(M, b, rcond=None)[0]
    M = sp.csc_matrix(M)
    if M.shape[0] <= M.shape[1]:
        y = Factor(sp.csc_matrix(M @ M.T)).solve(b)
        return M.T @ y
    return Factor(sp.csc_matrix(M.T @ M)).solve(M.T @ b)


# --------------------------------------------------------------------------- vectors
def null_vector(J: Any, wz: np.ndarray) -> np.ndarray:
    """Null vector of J (n x (n + 1)), unit in the scaled norm ``|t / wz|``.

    Dense: the last right singular vector of ``J diag(wz)``. Sparse: the bordered solve
    ``[J; r^T] t = e`` with a fixed pseudo-random row r (regular when J has full rank and r
    is not orthogonal to the null vector, which holds for almost every r), refined by one
    step of inverse iteration.
    """
    if not sp.issparse(J):
        _, _, Vt = np.linalg.svd(J * wz[None, :])
        t = Vt[-1] * wz
        return t / np.linalg.norm(t / wz)
    rng = np.random.default_rng(2024)
    r = rng.uniform(0.5, 1.5, J.shape[1]) / wz
    e = np.zeros(J.shape[1])
    e[-1] = 1.0
    F = Factor(border(J, r))
    t = F.solve(e)
    t = F.solve(np.concatenate([np.zeros(J.shape[0]), [float(r @ t)]]))
    return t / np.linalg.norm(t / wz)


def left_null_vector(M: Any, q: np.ndarray | None = None) -> np.ndarray:
    """Unit left null vector p of a square (nearly) singular M (``M^T p ~ 0``).

    Dense: the left singular vector of the smallest singular value. Sparse: the bordered
    transposed system ``[M q; q^T 0]^T [p; s] = [0; 1]`` with q (nearly) the right null
    vector (regular at a simple singularity), or inverse iteration when q is not given.
    """
    if not sp.issparse(M):
        U, _, _ = np.linalg.svd(M)
        return U[:, -1]
    n = M.shape[0]
    if q is None:
        F = Factor(M + sp.identity(n, format="csc") * (1e-13 * spla.norm(M, 1)))
        p = np.ones(n) / np.sqrt(n)
        for _ in range(3):
            p = F.solve(p, trans=True)
            p = p / np.linalg.norm(p)
        return p
    q = q / np.linalg.norm(q)
    col = sp.csc_matrix(q[:, None])
    B = sp.bmat([[M, col], [sp.csc_matrix(q[None, :]), None]], format="csc")
    rhs = np.zeros(n + 1)
    rhs[-1] = 1.0
    p = Factor(B).solve(rhs, trans=True)[:n]
    return p / np.linalg.norm(p)


def spectral_radius_bound(A: Any) -> float:
    """An upper bound of the spectral radius: min(||A||_1, ||A||_inf)."""
    if sp.issparse(A):
        return float(min(spla.norm(A, 1), spla.norm(A, np.inf)))
    return float(min(np.linalg.norm(A, 1), np.linalg.norm(A, np.inf)))


# --------------------------------------------------------------------------- eigenvalues
def eigs_near_zero(
    A: Any, k: int, v0: np.ndarray | None = None, tol: float = 1e-10
) -> tuple[np.ndarray, np.ndarray]:
    """The k eigenvalues of A nearest the origin and their eigenvectors (ARPACK shift-invert).

    ``A`` is factorized once (SuperLU, at shift 0, or at a tiny real shift when A is exactly
    singular); ARPACK then iterates on ``A^-1``, whose largest eigenvalues ``1/lambda`` are
    those of A nearest 0 (relative accuracy ``tol`` in lambda). Small matrices
    (``n <= k + 2``) are solved densely. Sorted by decreasing real part.
    """
    n = A.shape[0]
    if n <= k + 2:
        Ad = A.toarray() if sp.issparse(A) else np.asarray(A)
        w, V = np.linalg.eig(Ad)
    else:
        A = sp.csc_matrix(A)
        sigma = 0.0
        try:
            F = Factor(A)
        except np.linalg.LinAlgError:
            sigma = 1e-10 * max(spectral_radius_bound(A), 1e-300)
            F = Factor(A - sigma * sp.identity(n, format="csc"))
        op = spla.LinearOperator((n, n), matvec=F.solve, dtype=float)
        start = np.ones(n) if v0 is None or v0.shape != (n,) else np.asarray(v0, dtype=float)
        try:
            mu, V = spla.eigs(op, k=k, which="LM", v0=start, tol=tol)
        except spla.ArpackNoConvergence:
            try:  # a larger Krylov space, from a plain start vector
                ncv = min(n - 1, max(4 * k + 1, 40))
                mu, V = spla.eigs(op, k=k, which="LM", v0=np.ones(n), tol=tol, ncv=ncv,
                                  maxiter=50 * n)  # fmt: skip
            except spla.ArpackNoConvergence as exc:
                raise np.linalg.LinAlgError(f"ARPACK did not converge: {exc}") from exc
        w = sigma + 1.0 / mu
    order = np.argsort(-w.real, kind="stable")
    return w[order], V[:, order]


def eig_near(A: Any, sigma: complex, tol: float = 1e-12) -> tuple[complex, np.ndarray]:
    """The eigenvalue of A nearest ``sigma`` and its eigenvector (shift-invert, sparse A)."""
    n = A.shape[0]
    if n <= 3:  # ARPACK needs k < n - 1
        w, V = np.linalg.eig(A.toarray() if sp.issparse(A) else np.asarray(A))
        k = int(np.argmin(np.abs(w - sigma)))
        return complex(w[k]), V[:, k]
    A = sp.csc_matrix(A)
    M = (A - sigma * sp.identity(n, format="csc")).astype(complex)
    try:
        F = Factor(sp.csc_matrix(M))
    except np.linalg.LinAlgError:
        sigma = sigma + 1e-10 * max(spectral_radius_bound(A), 1e-300)
        F = Factor(sp.csc_matrix((A - sigma * sp.identity(n, format="csc")).astype(complex)))
    op = spla.LinearOperator((n, n), matvec=lambda x: F.solve(x.astype(complex)), dtype=complex)
    try:
        mu, V = spla.eigs(op, k=1, which="LM", v0=np.ones(n, dtype=complex), tol=tol)
    except spla.ArpackNoConvergence as exc:
        raise np.linalg.LinAlgError(f"ARPACK did not converge: {exc}") from exc
    return complex(sigma + 1.0 / mu[0]), V[:, 0]


def null_space_sparse(M: Any, k: int) -> np.ndarray:
    """k orthonormal vectors spanning (nearly) the right null space of a sparse M (m x n).

    The eigenvectors of the k smallest eigenvalues of ``M^T M + delta I`` (shift-invert
    ``eigsh`` about 0, delta = 1e-14 ||M||^2 keeps the factorization regular); columns ordered
    from the smallest singular value.
    """
    M = sp.csc_matrix(M)
    n = M.shape[1]
    if n <= k + 2:
        _, _, Vt = np.linalg.svd(M.toarray())
        return Vt[::-1][:k].T
    G = sp.csc_matrix(M.T @ M)
    delta = 1e-14 * max(spla.norm(G, 1), 1e-300)
    F = Factor(G + delta * sp.identity(n, format="csc"))
    op = spla.LinearOperator((n, n), matvec=F.solve, dtype=float)
    try:
        w, V = spla.eigsh(op, k=k, which="LM", v0=np.ones(n))
    except spla.ArpackNoConvergence as exc:
        raise np.linalg.LinAlgError(f"ARPACK did not converge: {exc}") from exc
    return V[:, np.argsort(-w)]
