"""One algebra, three backends: CasADi SX, NumPy and SymPy.

The equations of motion, the aerodynamic components, the propulsion and atmosphere models are
written once as functions of a backend object ``ops`` and of plain Python scalars (or lists of
them). The backend decides what a scalar is:

* :data:`CASADI` - ``casadi.SX`` expressions: compiled numerics, exact derivatives of any order;
* :data:`NUMPY` - ``numpy.ndarray``: vectorized evaluation of many points at once (broadcasting);
* :data:`SYMPY` - ``sympy.Expr``: display, LaTeX, exact symbolic manipulation.

Only the operations below may be used by model code. Gridded tables are the one place where the
backends differ in kind: CasADi calls a compiled linear interpolant, NumPy interpolates with
``searchsorted``, SymPy shows an undefined function of the table inputs.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from typing import Any

import numpy as np


class Backend:
    """Interface every backend implements (documented here, implemented below)."""

    name = "abstract"

    def const(self, value: float) -> Any:  # pragma: no cover - interface
        return value


class CasadiBackend(Backend):
    """CasADi SX backend.

    Tables become calls of compiled linear interpolants. Tables registered with
    :meth:`group_tables` that share inputs and breakpoints are evaluated by *one* interpolant
    with several outputs, called once per distinct set of input expressions: a model with ten
    alpha-tables does one lookup in alpha, not ten.
    """

    name = "casadi"

    def __init__(self) -> None:
        import casadi as ca

        self.ca = ca
        self._interpolants: dict[tuple, Any] = {}
        self._members: dict[int, tuple[int, int]] = {}  # id(values) -> (group, output index)
        self._groups: list[Any] = []
        self._keep: list[Any] = []
        self._calls: dict[tuple, Any] = {}

    def group_tables(self, grids: Sequence[tuple[Sequence[np.ndarray], np.ndarray]]) -> None:
        """Register tables ``(breakpoints, values)`` so that equal grids share one lookup."""
        by_grid: dict[tuple, list[np.ndarray]] = {}
        for bps, vals in grids:
            key = tuple(tuple(float(v) for v in b) for b in bps)
            members = by_grid.setdefault(key, [])
            if all(m is not vals for m in members):
                members.append(vals)
        for key, members in by_grid.items():
            gi = len(self._groups)
            stacked = np.stack([m.ravel(order="F") for m in members], axis=0)
            f = self.ca.interpolant(
                f"tables_{gi}", "linear", [list(b) for b in key], stacked.ravel(order="F").tolist()
            )
            self._groups.append((f, key))
            for j, m in enumerate(members):
                self._members[id(m)] = (gi, j)
                self._keep.append(m)

    def const(self, value: float) -> Any:
        return float(value)

    def sin(self, x):
        return self.ca.sin(x)

    def cos(self, x):
        return self.ca.cos(x)

    def tan(self, x):
        return self.ca.tan(x)

    def atan2(self, y, x):
        return self.ca.atan2(y, x)

    def asin(self, x):
        return self.ca.asin(x)

    def sqrt(self, x):
        return self.ca.sqrt(x)

    def exp(self, x):
        return self.ca.exp(x)

    def log(self, x):
        return self.ca.log(x)

    def fabs(self, x):
        return self.ca.fabs(x)

    def fmax(self, a, b):
        return self.ca.fmax(a, b)

    def fmin(self, a, b):
        return self.ca.fmin(a, b)

    def lt(self, a, b):
        return a < b

    def if_else(self, cond, a, b):
        return self.ca.if_else(cond, a, b)

    def clamp(self, x, lo, hi):
        return self.ca.fmin(self.ca.fmax(x, lo), hi)

    def table(self, key: str, breakpoints: Sequence[np.ndarray], values: np.ndarray, xs):
        """Multilinear interpolation on a grid, clamped at the edges."""
        member = self._members.get(id(values))
        if member is not None:
            gi, j = member
            call_key = (gi, tuple(id(x) for x in xs))
            res = self._calls.get(call_key)
            if res is None:
                f, grid = self._groups[gi]
                args = [self.clamp(x, g[0], g[-1]) for x, g in zip(xs, grid, strict=True)]
                res = (f(self.ca.vertcat(*args)), list(xs))  # keep xs alive: ids stay unique
                self._calls[call_key] = res
            return res[0][j]
        if len(breakpoints) == 1 and len(breakpoints[0]) <= 8:
            return self._piecewise_linear(np.asarray(breakpoints[0], float), values, xs[0])
        cache_key = (key, id(values))
        entry = self._interpolants.get(cache_key)
        if entry is None:
            grid = [np.asarray(b, dtype=float) for b in breakpoints]
            f = self.ca.interpolant(
                _safe_name(key), "linear", [list(g) for g in grid], values.ravel(order="F").tolist()
            )
            entry = (f, values)  # keep values alive: id() stays unique
            self._interpolants[cache_key] = entry
        f = entry[0]
        args = [
            self.clamp(x, float(b[0]), float(b[-1])) for x, b in zip(xs, breakpoints, strict=True)
        ]
        return f(self.ca.vertcat(*args))

    def _piecewise_linear(self, b: np.ndarray, y: np.ndarray, x):
        """Short 1-D table in closed form: ``y0 + sum_i (s_i - s_{i-1}) max(0, x - b_i)``."""
        xc = self.clamp(x, float(b[0]), float(b[-1]))
        slopes = np.diff(y) / np.diff(b)
        out = float(y[0]) + float(slopes[0]) * (xc - float(b[0]))
        for i in range(1, len(slopes)):
            ds = float(slopes[i] - slopes[i - 1])
            if ds != 0.0:
                out = out + ds * self.ca.fmax(xc - float(b[i]), 0.0)
        return out


class _NumpyBackend(Backend):
    name = "numpy"

    def const(self, value: float) -> Any:
        return float(value)

    sin = staticmethod(np.sin)
    cos = staticmethod(np.cos)
    tan = staticmethod(np.tan)
    atan2 = staticmethod(np.arctan2)
    asin = staticmethod(np.arcsin)
    sqrt = staticmethod(np.sqrt)
    exp = staticmethod(np.exp)
    log = staticmethod(np.log)
    fabs = staticmethod(np.abs)
    fmax = staticmethod(np.maximum)
    fmin = staticmethod(np.minimum)

    def lt(self, a, b):
        return np.less(a, b)

    def if_else(self, cond, a, b):
        return np.where(cond, a, b)

    def clamp(self, x, lo, hi):
        return np.clip(x, lo, hi)

    def table(self, key: str, breakpoints: Sequence[np.ndarray], values: np.ndarray, xs):
        return interpolate_grid(breakpoints, values, xs)


class _SympyBackend(Backend):
    name = "sympy"

    def __init__(self) -> None:
        import sympy as sp

        self.sp = sp

    def const(self, value: float) -> Any:
        return self.sp.Float(value)

    def sin(self, x):
        return self.sp.sin(x)

    def cos(self, x):
        return self.sp.cos(x)

    def tan(self, x):
        return self.sp.tan(x)

    def atan2(self, y, x):
        return self.sp.atan2(y, x)

    def asin(self, x):
        return self.sp.asin(x)

    def sqrt(self, x):
        return self.sp.sqrt(x)

    def exp(self, x):
        return self.sp.exp(x)

    def log(self, x):
        return self.sp.log(x)

    def fabs(self, x):
        return self.sp.Abs(x)

    def fmax(self, a, b):
        return self.sp.Max(a, b)

    def fmin(self, a, b):
        return self.sp.Min(a, b)

    def lt(self, a, b):
        return self.sp.Lt(a, b)

    def if_else(self, cond, a, b):
        return self.sp.Piecewise((a, cond), (b, True))

    def clamp(self, x, lo, hi):
        return self.sp.Min(self.sp.Max(x, lo), hi)

    def table(self, key: str, breakpoints: Sequence[np.ndarray], values: np.ndarray, xs):
        return self.sp.Function(_safe_name(key))(*xs)


def _safe_name(key: str) -> str:
    out = "".join(c if c.isalnum() else "_" for c in key)
    return out if out and out[0].isalpha() else "T_" + out


def interpolate_grid(breakpoints: Sequence[np.ndarray], values: np.ndarray, xs) -> np.ndarray:
    """Vectorized N-D multilinear interpolation, clamped at the grid edges.

    Parameters
    ----------
    breakpoints
        One strictly increasing 1-D array per axis.
    values
        Array of shape ``tuple(len(b) for b in breakpoints)``.
    xs
        One array (or scalar) per axis; they broadcast together.
    """
    xs = np.broadcast_arrays(*[np.asarray(x, dtype=float) for x in xs])
    idx, wts = [], []
    for x, b in zip(xs, breakpoints, strict=True):
        b = np.asarray(b, dtype=float)
        xc = np.clip(x, b[0], b[-1])
        i = np.clip(np.searchsorted(b, xc, side="right") - 1, 0, len(b) - 2)
        t = (xc - b[i]) / (b[i + 1] - b[i])
        idx.append(i)
        wts.append(t)
    out = np.zeros(xs[0].shape)
    for corner in itertools.product((0, 1), repeat=len(xs)):
        w = np.ones(xs[0].shape)
        sel = []
        for c, i, t in zip(corner, idx, wts, strict=True):
            w = w * (t if c else 1.0 - t)
            sel.append(i + c)
        out = out + w * values[tuple(sel)]
    return out


CASADI = CasadiBackend()
NUMPY = _NumpyBackend()
SYMPY = _SympyBackend()

__all__ = ["CASADI", "NUMPY", "SYMPY", "Backend", "CasadiBackend", "interpolate_grid"]
