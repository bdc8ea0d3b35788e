"""Smooth interpolation of scheduled quantities (gains, equilibria) in one scheduling variable.

A natural cubic spline through the design points (SciPy ``CubicSpline``) gives gains that are
twice continuously differentiable in the scheduling variable ``w``; the same piecewise cubic is
written as a CasADi expression so the closed loop keeps exact derivatives. Outside the design
range the values continue linearly with the end slopes (the natural spline's second derivative
vanishes at its ends, so the extension stays twice differentiable and a continuation of the
closed loop meets no kink at the ends of the schedule).
"""

from __future__ import annotations

import casadi as ca
import numpy as np
from scipy.interpolate import CubicSpline

from upsetlab.errors import InputError


class ScheduledArray:
    """Values ``V(w)`` of one shape at design points ``w_i``, interpolated in ``w``.

    Parameters
    ----------
    w
        Strictly increasing design values (at least 1; with 1 the value is constant, with 2
        linear, with 3 or more a natural cubic spline).
    values
        Array ``(len(w), *shape)``.
    """

    def __init__(self, w, values) -> None:
        self.w = np.asarray(w, dtype=float).ravel()
        self.values = np.asarray(values, dtype=float)
        if self.values.shape[0] != self.w.size:
            raise InputError(
                f"schedule: {self.values.shape[0]} values for {self.w.size} design points"
            )
        if self.w.size > 1 and np.any(np.diff(self.w) <= 0):
            raise InputError(f"schedule: design points {self.w.tolist()} are not increasing")
        self.shape = self.values.shape[1:]
        flat = self.values.reshape(self.w.size, -1)
        self._flat = flat
        if self.w.size >= 3:
            self._spline = CubicSpline(self.w, flat, axis=0, bc_type="natural")
            self._coef = self._spline.c  # (4, n_intervals, m)
        elif self.w.size == 2:
            slope = (flat[1] - flat[0]) / (self.w[1] - self.w[0])
            self._coef = np.stack([np.zeros_like(flat[0]), np.zeros_like(flat[0]), slope,
                                   flat[0]])[:, None, :]  # fmt: skip
            self._spline = None
        else:
            self._coef = np.stack([np.zeros_like(flat[0])] * 3 + [flat[0]])[:, None, :]
            self._spline = None
        c = self._coef
        h = self.w[-1] - self.w[-2] if self.w.size > 1 else 0.0
        self._v0, self._d0 = c[3, 0, :], c[2, 0, :]
        self._v1 = ((c[0, -1] * h + c[1, -1]) * h + c[2, -1]) * h + c[3, -1]
        self._d1 = (3 * c[0, -1] * h + 2 * c[1, -1]) * h + c[2, -1]

    def __call__(self, w: float) -> np.ndarray:
        """Numeric value at ``w`` (linear continuation outside the design range)."""
        w = float(w)
        if w < self.w[0]:
            return (self._v0 + self._d0 * (w - self.w[0])).reshape(self.shape)
        if w > self.w[-1]:
            return (self._v1 + self._d1 * (w - self.w[-1])).reshape(self.shape)
        wc = w
        k = int(np.clip(np.searchsorted(self.w, wc, side="right") - 1, 0, self._coef.shape[1] - 1))
        d = wc - self.w[k]
        c = self._coef[:, k, :]
        return (((c[0] * d + c[1]) * d + c[2]) * d + c[3]).reshape(self.shape)

    def symbolic(self, w: ca.SX) -> ca.SX:
        """The same piecewise cubic as a CasADi column (flattened row-major)."""
        wc = w
        n_int = self._coef.shape[1]
        w0, w1 = float(self.w[0]), float(self.w[-1])
        out = ca.DM(self._v1) + ca.DM(self._d1) * (wc - w1)
        if self.w.size > 1:
            out = ca.if_else(wc > w1, out, self._piece(wc, n_int))
        return ca.if_else(wc < w0, ca.DM(self._v0) + ca.DM(self._d0) * (wc - w0), out)

    def _piece(self, wc, n_int):
        out = None
        for k in reversed(range(n_int)):
            d = wc - float(self.w[k])
            c = [ca.DM(self._coef[j, k, :]) for j in range(4)]
            val = ((c[0] * d + c[1]) * d + c[2]) * d + c[3]
            if out is None:
                out = val
            else:
                out = ca.if_else(wc < float(self.w[k + 1]), val, out)
        return out

    def symbolic_matrix(self, w: ca.SX) -> ca.SX:
        """:meth:`symbolic` reshaped to the value's 2-D shape."""
        col = self.symbolic(w)
        if len(self.shape) != 2:
            return col
        r, c = self.shape
        return ca.reshape(col, c, r).T  # row-major flattening
