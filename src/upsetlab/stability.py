"""The one stability convention of upsetlab (eigenvalues of a state matrix).

An eigenvalue ``lambda`` of a state matrix ``A`` is

* **unstable** when ``Re lambda > STABILITY_TOL * max(1, rho)``,
* **stable** when ``Re lambda < -STABILITY_TOL * max(1, rho)``,
* **neutral** otherwise,

with ``rho`` the spectral radius (largest ``|lambda|``) of the same matrix. The tolerance is
relative so that it does not depend on the time unit; ``STABILITY_TOL = 1e-9`` is far above
the rounding error of a well-conditioned eigenvalue (about ``1e-16 rho``) and far below any
physical growth rate (for an aircraft with ``rho`` of order 10 1/s it is a doubling time of
about two years). An equilibrium is **stable** (as reported by every result: trims, trim
branches, continuation branches, envelopes, modes) when no eigenvalue is unstable: neutral
modes are admitted.

An eigenvalue is **complex** (one of an oscillatory pair) when
``|Im lambda| > IMAG_TOL * max(1, |lambda|)``; ``IMAG_TOL = 1e-7`` is about the square root
of the machine epsilon, the size of the spurious imaginary part of a computed double real
eigenvalue.

This module imports nothing of upsetlab (layer 0): the continuation engine, the analyses, the
bifurcation tools and the front ends all use it.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "STABILITY_TOL",
    "IMAG_TOL",
    "unstable_mask",
    "complex_mask",
    "count_unstable",
    "is_stable",
    "classify",
]

#: Relative real-part tolerance (times ``max(1, spectral radius)``).
STABILITY_TOL = 1e-9
#: Relative imaginary-part tolerance for "complex".
IMAG_TOL = 1e-7


def _threshold(ev: np.ndarray, tol: float) -> np.ndarray:
    """``tol * max(1, spectral radius)`` along the last axis (kept for broadcasting)."""
    if ev.shape[-1] == 0:
        return np.full(ev.shape[:-1] + (1,), tol)
    rho = np.max(np.abs(ev), axis=-1, keepdims=True)
    if ev.ndim > 1 or not np.isfinite(rho[0]):
        rho = np.where(np.isfinite(rho), rho, 1.0)
    return tol * np.maximum(1.0, rho)


def unstable_mask(eigenvalues, tol: float = STABILITY_TOL) -> np.ndarray:
    """Boolean mask of the unstable eigenvalues (last axis: the eigenvalues of one matrix)."""
    ev = np.asarray(eigenvalues, dtype=complex)
    return ev.real > _threshold(ev, tol)


def complex_mask(eigenvalues, imag_tol: float = IMAG_TOL) -> np.ndarray:
    """Boolean mask of the eigenvalues that belong to a complex (oscillatory) pair."""
    ev = np.asarray(eigenvalues, dtype=complex)
    return np.abs(ev.imag) > imag_tol * np.maximum(1.0, np.abs(ev))


def count_unstable(eigenvalues, tol: float = STABILITY_TOL) -> tuple[int, int]:
    """(number of unstable eigenvalues, number of those that are complex) of one matrix.

    The pair of counts is what Hopf detection compares between consecutive points (as in
    BifurcationKit): a Hopf crossing changes both by two, a real crossing (fold, branch
    point) changes the first by one, a collision of two real eigenvalues into a complex pair
    changes only the second, and a neutral saddle (``lambda_1 + lambda_2 = 0`` with real
    eigenvalues) changes neither.
    """
    ev = np.asarray(eigenvalues, dtype=complex).ravel()
    if ev.size == 0:
        return -1, -1
    mag = np.abs(ev)
    rho = float(mag.max())
    if not np.isfinite(rho):
        return -1, -1
    # the same tests as unstable_mask and complex_mask, inlined (called at every point)
    u = ev.real > tol * max(1.0, rho)
    return int(u.sum()), int((u & (np.abs(ev.imag) > IMAG_TOL * np.maximum(1.0, mag))).sum())


def is_stable(eigenvalues, tol: float = STABILITY_TOL):
    """True where no eigenvalue is unstable (neutral modes admitted).

    ``eigenvalues`` of shape ``(n,)`` gives a bool; of shape ``(N, n)`` an array of N bools.
    Non-finite eigenvalues are never stable.
    """
    ev = np.asarray(eigenvalues, dtype=complex)
    finite = np.all(np.isfinite(ev), axis=-1)
    out = ~np.any(unstable_mask(ev, tol), axis=-1) & finite
    return bool(out) if out.ndim == 0 else out


def classify(eigenvalues, tol: float = STABILITY_TOL) -> np.ndarray:
    """Per eigenvalue ``"unstable"``, ``"neutral"`` or ``"stable"`` (array of str)."""
    ev = np.asarray(eigenvalues, dtype=complex)
    thr = _threshold(ev, tol)
    out = np.full(ev.shape, "neutral", dtype=object)
    out[ev.real > thr] = "unstable"
    out[ev.real < -thr] = "stable"
    return out
