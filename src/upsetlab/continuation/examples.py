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
    out = []
    for i in range(m):
        left = u[i - 1] if i > 0 else 0.0
        right = u[i + 1] if i < m - 1 else 0.0
        out.append((left - 2 * u[i] + right) / h**2 + lam * np.exp(u[i]))
    return out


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
