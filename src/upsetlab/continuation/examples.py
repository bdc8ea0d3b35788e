"""Benchmark problems of ../shared/reference/continuation_benchmarks.md as plain functions.

Each function is written NumPy-style, so it is traced exactly by CasADi.  The reference
values (recomputed / exact ones, 12+ digits) are in :data:`REFERENCE`.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

__all__ = [
    "cusp",
    "ab",
    "lorenz",
    "bratu_fd",
    "enz",
    "pp2",
    "brusselator3",
    "brusselator",
    "brusselator_chain",
    "brusselator_chain_hopf",
    "REFERENCE",
]


def cusp(x: Any, mu: Any, lam: Any = 1.0) -> list[Any]:
    """AUTO demo cusp: x' = mu + lam x - x^3."""
    return [mu + lam * x[0] - x[0] ** 3]


def ab(u: Any, p1: Any, p2: Any = 17.0, p3: Any = 3.0) -> list[Any]:
    """AUTO demo ab (Uppal, Ray & Poore CSTR)."""
    e = np.exp(u[1])
    return [
        -u[0] + p1 * (1 - u[0]) * e,
        -u[1] + p1 * p2 * (1 - u[0]) * e - p3 * u[1],
    ]


def lorenz(u: Any, rho: Any, sigma: Any = 10.0, beta: Any = 8.0 / 3.0) -> list[Any]:
    """Lorenz equations."""
    x, y, z = u[0], u[1], u[2]
    return [sigma * (y - x), rho * x - y - x * z, x * y - beta * z]


def bratu_fd(u: Any, lam: Any, N: int = 51) -> list[Any]:
    """Bratu u'' + lam e^u = 0 on [0, 1], u(0) = u(1) = 0, 2nd-order FD with N grid points
    including the boundary (N - 2 unknowns)."""
    m = N - 2
    h = 1.0 / (N - 1)
    # vectorized (numbers or an object array of CasADi symbols alike)
    if not isinstance(u, np.ndarray):
        u = np.array([u[i] for i in range(m)], dtype=object)
    zero = np.zeros(1, dtype=u.dtype)
    pad = np.concatenate([zero, u, zero])
    return (pad[:-2] - 2 * pad[1:-1] + pad[2:]) / h**2 + np.exp(pad[1:-1]) * lam


def enz(s: Any, s0: Any, mu: Any = 0.0, rho: Any = 100.0, kappa: Any = 1.0) -> list[Any]:
    """Two-compartment enzyme model (AUTO demo enz), s0 free."""

    def R(x: Any) -> Any:
        return x / (1 + x + kappa * x**2)

    s1, s2 = s[0], s[1]
    return [
        (s0 - s1) + (s2 - s1) - rho * R(s1),
        (s0 + mu - s2) + (s1 - s2) - rho * R(s2),
    ]


def pp2(u: Any, p1: Any, p2: Any = 3.0, p3: Any = 5.0, p4: Any = 3.0) -> list[Any]:
    """Predator-prey (AUTO demo pp2), p1 free."""
    u1, u2 = u[0], u[1]
    return [
        p2 * u1 * (1 - u1) - u1 * u2 - p1 * (1 - np.exp(-p3 * u1)),
        -u2 + p4 * u1 * u2,
    ]


def brusselator3(y: Any, lam: Any) -> list[Any]:
    """Seydel's 3-cell Brusselator (BIFPACK exa1)."""
    a1 = y[0] ** 2 * y[1]
    a2 = y[2] ** 2 * y[3]
    a3 = y[4] ** 2 * y[5]
    return [
        2 - 7 * y[0] + a1 + lam * (y[2] - y[0]),
        6 * y[0] - a1 + 10 * lam * (y[3] - y[1]),
        2 - 7 * y[2] + a2 + lam * (y[0] + y[4] - 2 * y[2]),
        6 * y[2] - a2 + 10 * lam * (y[1] + y[5] - 2 * y[3]),
        2 - 7 * y[4] + a3 + lam * (y[2] - y[4]),
        6 * y[4] - a3 + 10 * lam * (y[3] - y[5]),
    ]


def brusselator(u: Any, B: Any, A: Any = 1.0) -> list[Any]:
    """Brusselator x' = A - (B + 1) x + x^2 y, y' = B x - x^2 y (Hopf at B = 1 + A^2)."""
    x, y = u[0], u[1]
    return [A - (B + 1) * x + x**2 * y, B * x - x**2 * y]


def brusselator_chain(u: Any, B: Any, m: int = 100, A: Any = 1.0, d: Any = 0.01) -> Any:
    """The Brusselator on [0, 1] by finite differences: m interior cells, unknowns
    ``(x_1, y_1, ..., x_m, y_m)`` (interleaved, so the Jacobian is banded), diffusion d for
    both species, Dirichlet ends x = A, y = B / A.

    The homogeneous state x = A, y = B / A solves it for every B; its first Hopf point is at
    ``B = 1 + A^2 + 2 d k_1`` with ``k_1 = 4 sin^2(pi h / 2) / h^2``, h = 1 / (m + 1) (the
    first discrete Laplacian mode; :func:`brusselator_chain_hopf`).
    """
    h = 1.0 / (m + 1)
    if not isinstance(u, np.ndarray):
        u = np.array([u[i] for i in range(2 * m)], dtype=object)
    x, y = u[0::2], u[1::2]
    ends = np.array([A, A], dtype=u.dtype)
    xa = np.concatenate([ends[:1], x, ends[1:]])
    lx = (xa[:-2] - 2 * x + xa[2:]) / h**2
    ly = (np.concatenate([[0.0], y[:-1]]) - 2 * y + np.concatenate([y[1:], [0.0]])) / h**2
    fx = A - (B + 1) * x + x * x * y + d * lx
    # the Dirichlet values y = B / A at both ends enter the first and last rows
    fy = B * x - x * x * y + d * ly
    out = [v for i in range(m) for v in (fx[i], fy[i])]
    out[1] = out[1] + d * (B / A) / h**2
    out[-1] = out[-1] + d * (B / A) / h**2
    return out


def brusselator_chain_hopf(m: int, A: float = 1.0, d: float = 0.01) -> tuple[float, float]:
    """(B, omega) of the first Hopf point of :func:`brusselator_chain` (exact for the
    discretization: the trace of the first mode's 2 x 2 block vanishes)."""
    h = 1.0 / (m + 1)
    k1 = 4.0 * math.sin(math.pi * h / 2) ** 2 / h**2
    B = 1 + A * A + 2 * d * k1
    det = (A * A + d * k1) * (1 - B + d * k1) + A * A * B
    return B, math.sqrt(det)


REFERENCE: dict[str, Any] = {
    "cusp": {"fold_mu": 2 / (3 * math.sqrt(3)), "fold_x": 1 / math.sqrt(3)},
    "ab17": {
        "hopf": [0.1208657195094, 0.2170805096963],
        "hopf_omega": [0.6520633162, 5.52944965],
        "hopf_l1": [7.54258738, -0.401204356],
        "fold": [0.1219011608108, 0.1170147504267],
    },
    "ab18": {
        "hopf": [0.1111534841899, 0.183834607986],
        "fold": [math.exp(-1.5) / 2, 2 * math.exp(-3)],
    },
    "ab14": {"hopf": [0.1650420453236, 0.3365504988884], "hopf_l1": [1.55238016, -0.359220869]},
    "ab_cusp": (16.0, math.exp(-2)),
    "ab_bt": (64.0 / 3.0, math.exp(-4.0 / 3.0) / 3.0),
    "lorenz": {"bp": 1.0, "hopf": 470 / 19, "omega": 9.6245300637158, "l1": 2.65518973e-4},
    "bratu51": {"fold": 3.513099390884},
    "enz": {
        "fold_sym": [34.35692499853, 18.88706765792],
        "bp_sym": [34.22288654419, 22.18163792612],
        "fold_asym": [25.37271483812, 26.62207177004],
    },
    "pp2": {
        "bp": [0.6, (2 / 3) / (1 - math.exp(-5 / 3))],
        "fold": 0.8329293222342,
        "hopf": 0.6715938474788,
    },
    "brusselator3": {
        "fold": [0.03352790950213, 0.03414594006618, 0.02030666190113, 1.601712725986]
    },
    "brusselator": {"l1": {1.0: -0.5, 2.0: -1.0 / 6.0}},
}
