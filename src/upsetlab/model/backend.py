"""One algebra, three backends: CasADi SX, NumPy and SymPy.

The equations of motion, the aerodynamic components, the propulsion and atmosphere models are
written once as functions of a backend object ``ops`` and of plain Python scalars (or lists of
them). The backend decides what a scalar is:

* :data:`CASADI` - ``casadi.SX`` expressions: compiled numerics, exact derivatives of any order;
* :data:`NUMPY` - ``numpy.ndarray``: vectorized evaluation of many points at once (broadcasting);
* :data:`SYMPY` - ``sympy.Expr``: display, LaTeX, exact symbolic manipulation.

Only the operations below may be used by model code. Gridded tables are the one place where the
backends differ in kind: CasADi calls a compiled interpolant, NumPy interpolates with
``searchsorted`` (linear) or SciPy's tensor-product B-spline (``bspline``), SymPy shows an
undefined function of the table inputs.

Tables have an ``interpolation`` (``linear``: multilinear; ``bspline``: the cubic tensor-product
B-spline interpolating the grid values, not-a-knot end conditions, which is CasADi's ``bspline``
interpolant and SciPy's ``make_interp_spline(k=3)`` on the same knots; an axis with fewer than
four breakpoints is linear in both) and an ``extrapolation`` beyond the grid (``clamp``: the
inputs are clamped to the grid, the value is constant and its derivative zero outside;
``linear``: a linear interpolant continues its edge cells' multilinear formula, as the Stevens &
Lewis Fortran does; a B-spline continues with its value and gradient at the nearest edge point,
``f(xc) + grad f(xc) . (x - xc)``, which is C1 across the edge).
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from typing import Any

import numpy as np

INTERPOLATIONS = ("linear", "bspline")
EXTRAPOLATIONS = ("clamp", "linear")


def bspline_degrees(breakpoints: Sequence[Sequence[float]]) -> list[int]:
    """Degree of the B-spline along each axis: cubic, linear where fewer than 4 breakpoints."""
    return [3 if len(b) >= 4 else 1 for b in breakpoints]


def _grid_entry(item) -> tuple[Sequence[np.ndarray], np.ndarray, str, str, Any]:
    if len(item) == 2:
        return item[0], item[1], "linear", "clamp", None
    return item[0], item[1], item[2], item[3], (item[4] if len(item) > 4 else None)


class Backend:
    """Interface every backend implements (documented here, implemented below)."""

    name = "abstract"
    # compact blends as grouped coefficient lookups (aero/blended.py; CasADi only); False: as
    # the weighted sum of their pieces
    blend_lookups = False

    def const(self, value: float) -> Any:  # pragma: no cover - interface
        return value


class CasadiBackend(Backend):
    """CasADi SX backend.

    Tables become calls of compiled interpolants (``linear`` or ``bspline``). Tables registered with
    :meth:`group_tables` that share inputs and breakpoints are evaluated by *one* interpolant
    with several outputs, called once per distinct set of input expressions: a model with ten
    alpha-tables does one lookup in alpha, not ten.
    """

    name = "casadi"

    def __init__(self) -> None:
        import casadi as ca

        self.ca = ca
        self.blend_lookups = True  # the steady system turns it off (cheaper Jacobians)
        self._interpolants: dict[tuple, Any] = {}
        self._members: dict[tuple, tuple[int, int]] = {}  # (id(values), modes) -> (group, j)
        self._groups: list[Any] = []
        self._keep: list[Any] = []
        self._calls: dict[tuple, Any] = {}

    def group_tables(self, grids: Sequence[tuple]) -> None:
        """Register tables so that equal grids share one lookup.

        Each item is ``(breakpoints, values)`` or ``(breakpoints, values, interpolation,
        extrapolation[, group])``; tables share a lookup when grid, interpolation, extrapolation
        and the optional ``group`` tag agree (a tag keeps tables on equal grids but of different
        inputs - the compact blends' piece indices - in separate lookups).
        """
        by_grid: dict[tuple, list[np.ndarray]] = {}
        aliases: dict[tuple, list[np.ndarray]] = {}  # equal contents: one output, many arrays
        for item in grids:
            bps, vals, interp, extrap, tag = _grid_entry(item)
            key = (tuple(tuple(float(v) for v in b) for b in bps), interp, extrap, tag)
            members = by_grid.setdefault(key, [])
            same = next(
                (m for m in members if m.shape == vals.shape and np.array_equal(m, vals)), None
            )
            if same is None:
                members.append(vals)
                aliases[(key, id(vals))] = [vals]
            elif all(a is not vals for a in aliases[(key, id(same))]):
                aliases[(key, id(same))].append(vals)
        for key, members in by_grid.items():
            grid, interp, extrap, _ = key
            gi = len(self._groups)
            f = self._interpolant(f"tables_{gi}", grid, members, interp)
            self._groups.append((f, grid, interp, extrap))
            for j, m in enumerate(members):
                for a in aliases[(key, id(m))]:
                    self._members[(id(a), interp, extrap)] = (gi, j)
                    self._keep.append(a)

    def _interpolant(self, name: str, grid, members: Sequence[np.ndarray], interp: str):
        """(function, edge-gradient function) of the tables ``members`` on ``grid``.

        Linear: CasADi's interpolant. B-spline: the coefficients are SciPy's (the same as
        CasADi's own ``bspline`` interpolant, which solves for them much more slowly: minutes
        for the GTM's 3-D tables) in a ``Function.bspline``, wrapped so that SX expressions
        can call it.
        """
        if interp not in INTERPOLATIONS:
            raise ValueError(f"interpolation {interp!r} (expected one of {INTERPOLATIONS})")
        safe = _safe_name(name)
        if interp == "linear":
            stacked = np.stack([m.ravel(order="F") for m in members], axis=0)
            flat = stacked.ravel(order="F").tolist()
            return self.ca.interpolant(safe, "linear", [list(g) for g in grid], flat), None
        knots, degrees = None, bspline_degrees(grid)
        coefs = []
        for m in members:
            knots, c = bspline_coefficients(grid, m)
            coefs.append(c)
        flat = np.stack(coefs, axis=0).ravel(order="F").tolist()  # output index fastest
        spline = self.ca.Function.bspline(
            safe + "_bspline", [list(t) for t in knots], flat, degrees, len(members)
        )
        xm = self.ca.MX.sym("x", len(grid))
        f = self.ca.Function(safe, [xm], [spline(xm)], {"never_inline": True})
        z = self.ca.SX.sym("z", len(grid))
        jac = self.ca.Function(f"{safe}_jac", [z], [self.ca.jacobian(f(z), z)])
        return f, jac

    def _lookup(self, fj, grid, interp: str, extrap: str, xs):
        f, jac = fj
        if extrap not in EXTRAPOLATIONS:
            raise ValueError(f"extrapolation {extrap!r} (expected one of {EXTRAPOLATIONS})")
        if interp == "linear" and extrap == "linear":
            return f(self.ca.vertcat(*xs))  # CasADi's linear interpolant extrapolates linearly
        xc = [self.clamp(x, float(g[0]), float(g[-1])) for x, g in zip(xs, grid, strict=True)]
        value = f(self.ca.vertcat(*xc))
        if extrap == "clamp":
            return value
        # B-spline: CasADi returns 0 outside the grid; continue with the edge gradient instead
        d = self.ca.vertcat(*[x - c for x, c in zip(xs, xc, strict=True)])
        return value + self.ca.mtimes(jac(self.ca.vertcat(*xc)), d)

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

    def table(
        self,
        key: str,
        breakpoints: Sequence[np.ndarray],
        values: np.ndarray,
        xs,
        interpolation: str = "linear",
        extrapolation: str = "clamp",
    ):
        """Interpolation on a grid (see the module docstring for the two options)."""
        member = self._members.get((id(values), interpolation, extrapolation))
        if member is not None:
            gi, j = member
            call_key = (gi, tuple(id(x) for x in xs))
            res = self._calls.get(call_key)
            if res is None:
                f, grid, interp, extrap = self._groups[gi]
                res = (self._lookup(f, grid, interp, extrap, xs), list(xs))  # keep xs alive
                self._calls[call_key] = res
            return res[0][j]
        if interpolation == "linear" and len(breakpoints) == 1 and len(breakpoints[0]) <= 8:
            b = np.asarray(breakpoints[0], float)
            return self._piecewise_linear(b, values, xs[0], extrapolation)
        cache_key = (key, id(values), interpolation)
        entry = self._interpolants.get(cache_key)
        if entry is None:
            grid = [np.asarray(b, dtype=float) for b in breakpoints]
            fj = self._interpolant(key, grid, [values], interpolation)
            entry = (fj, grid, values)  # keep values alive: id() stays unique
            self._interpolants[cache_key] = entry
        return self._lookup(entry[0], entry[1], interpolation, extrapolation, xs)

    def _piecewise_linear(self, b: np.ndarray, y: np.ndarray, x, extrapolation: str = "clamp"):
        """Short 1-D table in closed form: ``y0 + sum_i (s_i - s_{i-1}) max(0, x - b_i)``.

        Without the clamp the formula continues its end segments: linear extrapolation.
        """
        xc = x if extrapolation == "linear" else self.clamp(x, float(b[0]), float(b[-1]))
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

    def __init__(self) -> None:
        self._splines: dict[int, tuple[Any, np.ndarray]] = {}

    def table(
        self,
        key: str,
        breakpoints: Sequence[np.ndarray],
        values: np.ndarray,
        xs,
        interpolation: str = "linear",
        extrapolation: str = "clamp",
    ):
        if extrapolation not in EXTRAPOLATIONS:
            raise ValueError(f"extrapolation {extrapolation!r} (expected one of {EXTRAPOLATIONS})")
        if interpolation == "linear":
            return interpolate_grid(breakpoints, values, xs, extrapolation=extrapolation)
        if interpolation != "bspline":
            raise ValueError(f"interpolation {interpolation!r} (expected one of {INTERPOLATIONS})")
        entry = self._splines.get(id(values))
        if entry is None:
            entry = (bspline_of(breakpoints, values), values)  # keep values alive
            self._splines[id(values)] = entry
        return evaluate_bspline(entry[0], breakpoints, xs, extrapolation)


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

    def table(
        self,
        key: str,
        breakpoints: Sequence[np.ndarray],
        values: np.ndarray,
        xs,
        interpolation: str = "linear",
        extrapolation: str = "clamp",
    ):
        return self.sp.Function(_safe_name(key))(*xs)


def _safe_name(key: str) -> str:
    out = "".join(c if c.isalnum() else "_" for c in key)
    return out if out and out[0].isalpha() else "T_" + out


def interpolate_grid(
    breakpoints: Sequence[np.ndarray], values: np.ndarray, xs, extrapolation: str = "clamp"
) -> np.ndarray:
    """Vectorized N-D multilinear interpolation, clamped or extrapolated at the grid edges.

    Parameters
    ----------
    breakpoints
        One strictly increasing 1-D array per axis.
    values
        Array of shape ``tuple(len(b) for b in breakpoints)``.
    xs
        One array (or scalar) per axis; they broadcast together.
    extrapolation
        ``"clamp"`` (inputs clamped to the grid) or ``"linear"`` (the edge cell's multilinear
        formula continued, as CasADi's linear interpolant and the Stevens & Lewis Fortran do).
    """
    xs = np.broadcast_arrays(*[np.asarray(x, dtype=float) for x in xs])
    idx, wts = [], []
    for x, b in zip(xs, breakpoints, strict=True):
        b = np.asarray(b, dtype=float)
        xc = x if extrapolation == "linear" else np.clip(x, b[0], b[-1])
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


def bspline_coefficients(
    breakpoints: Sequence[Sequence[float]], values: np.ndarray
) -> tuple[list[np.ndarray], np.ndarray]:
    """Knots and coefficients of the tensor-product B-spline through ``values`` on the grid.

    The coefficients are those of SciPy's ``make_interp_spline`` (not-a-knot, degree
    :func:`bspline_degrees`) applied along each axis in turn: the unique tensor-product spline
    on those knots through the grid values, which is also what CasADi's ``bspline``
    interpolant computes.
    """
    from scipy.interpolate import make_interp_spline

    c = np.asarray(values, dtype=float)
    knots = []
    for ax, (b, k) in enumerate(zip(breakpoints, bspline_degrees(breakpoints), strict=True)):
        sp = make_interp_spline(np.asarray(b, dtype=float), c, k=k, axis=ax)
        c = np.moveaxis(sp.c, 0, ax)
        knots.append(np.asarray(sp.t, dtype=float))
    return knots, c


def bspline_of(breakpoints: Sequence[np.ndarray], values: np.ndarray):
    """SciPy ``NdBSpline`` through ``values`` on the grid (see :func:`bspline_coefficients`)."""
    from scipy.interpolate import NdBSpline

    knots, c = bspline_coefficients(breakpoints, values)
    return NdBSpline(tuple(knots), c, tuple(bspline_degrees(breakpoints)))


def evaluate_bspline(spline, breakpoints: Sequence[np.ndarray], xs, extrapolation: str):
    """Value of ``spline`` at ``xs`` (broadcast), clamped or linearly extrapolated outside."""
    xs = np.broadcast_arrays(*[np.asarray(x, dtype=float) for x in xs])
    shape = xs[0].shape
    full = np.stack([x.ravel() for x in xs], axis=-1)
    lo = np.array([float(b[0]) for b in breakpoints])
    hi = np.array([float(b[-1]) for b in breakpoints])
    xc = np.clip(full, lo, hi)
    out = spline(xc)
    if extrapolation == "linear":
        d = full - xc
        for i in range(full.shape[1]):
            sel = d[:, i] != 0.0
            if np.any(sel):
                nu = tuple(int(j == i) for j in range(full.shape[1]))
                out[sel] = out[sel] + spline(xc[sel], nu=nu) * d[sel, i]
    return out.reshape(shape)


CASADI = CasadiBackend()
NUMPY = _NumpyBackend()
SYMPY = _SympyBackend()

__all__ = [
    "CASADI",
    "EXTRAPOLATIONS",
    "INTERPOLATIONS",
    "NUMPY",
    "SYMPY",
    "Backend",
    "CasadiBackend",
    "bspline_coefficients",
    "bspline_of",
    "evaluate_bspline",
    "interpolate_grid",
]
