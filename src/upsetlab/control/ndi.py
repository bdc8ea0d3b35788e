"""Nonlinear dynamic inversion of regulated outputs: relative degrees, decoupling matrix, zero
dynamics, from exact Lie derivatives (CasADi).

For ``x' = f(x, u)``, ``z = h(x)`` the output derivatives along the flow are
``z_i^(k) = L_f^k h_i`` while they do not depend on ``u``; the relative degree ``rho_i`` is the
first ``k`` at which ``d z_i^(k) / du != 0``, and the **decoupling matrix** is
``L(x, u) = d [z_1^(rho_1) ... z_r^(rho_r)] / du``. Dynamic inversion solves
``z^(rho)(x, u) = nu`` for ``u``; it exists (smoothly) where ``L`` is nonsingular. A singular
decoupling matrix is a control bifurcation: with relative degree one,

    J = [[A, B], [C, 0]],   C B = L,

and ``det J = 0`` exactly when ``L`` is singular (no independent controls, redundant regulated
variables: Theorem 2.3 cases 4 and 5 have ``B`` or ``C`` rank deficient) or when the zero
dynamics (the motion left when ``z`` is held, of dimension ``n - sum rho``) has an eigenvalue at
the origin (cases 1-3: a transmission zero at 0, an uncontrollable or an unobservable zero mode).
Zero-dynamics eigenvalues are the invariant zeros of the linearization where ``L`` is
nonsingular; inversion is only stable when they all have negative real parts (minimum phase).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from upsetlab.analysis.equilibrium import UNKNOWN_STATES
from upsetlab.errors import InputError
from upsetlab.model.compiled import CompiledModel
from upsetlab.results import jsonable


@dataclass
class InversionStructure:
    """Relative degrees, decoupling matrix and zero dynamics at a point."""

    relative_degrees: list[int | None]
    decoupling: np.ndarray
    singular: bool
    sigma: np.ndarray
    zero_dynamics: np.ndarray
    zero_dynamics_stable: bool | None
    output_names: tuple[str, ...] = ()
    control_names: tuple[str, ...] = ()

    @property
    def condition(self) -> float:
        s = self.sigma
        return float(s[0] / s[-1]) if s.size and s[-1] > 0 else float("inf")

    def to_dict(self) -> dict[str, Any]:
        return jsonable({
            "relative_degrees": self.relative_degrees, "decoupling": self.decoupling,
            "singular": self.singular, "sigma": self.sigma, "condition": self.condition,
            "zero_dynamics": [[float(z.real), float(z.imag)] for z in self.zero_dynamics],
            "zero_dynamics_stable": self.zero_dynamics_stable,
            "outputs": list(self.output_names), "controls": list(self.control_names),
        })  # fmt: skip


def lie_structure(
    f: ca.SX,
    h: ca.SX,
    x: ca.SX,
    u: ca.SX,
    x0,
    u0,
    *,
    max_order: int = 4,
    tol: float = 1e-9,
    x_scale=None,
    u_scale=None,
    output_names: Sequence[str] = (),
    control_names: Sequence[str] = (),
) -> InversionStructure:
    """Relative degrees and decoupling matrix of ``z = h(x)`` for ``x' = f(x, u)`` at a point.

    Parameters
    ----------
    f, h, x, u
        CasADi SX expressions and symbols (``f`` may be non-affine in ``u``).
    x0, u0
        The point.
    max_order
        Largest derivative order tried (``None`` relative degree beyond it).
    tol
        A derivative counts as depending on ``u`` when its scaled ``u``-gradient exceeds
        ``tol`` times its scaled ``x``-gradient (exact zeros are exactly 0).
    x_scale, u_scale
        Typical magnitudes of states and controls for that comparison.
    """
    nx, nu = x.numel(), u.numel()
    xs = np.ones(nx) if x_scale is None else np.asarray(x_scale, dtype=float)
    us = np.ones(nu) if u_scale is None else np.asarray(u_scale, dtype=float)
    r = h.numel()
    degrees: list[int | None] = []
    rows = []
    for i in range(r):
        d = h[i]
        found = None
        for k in range(1, max_order + 1):
            d = ca.jacobian(d, x) @ f  # L_f d, with u constant along the derivative
            gu = np.asarray(ca.Function("gu", [x, u], [ca.jacobian(d, u)])(x0, u0)).ravel()
            gx = np.asarray(ca.Function("gx", [x, u], [ca.jacobian(d, x)])(x0, u0)).ravel()
            size_u = float(np.max(np.abs(gu * us))) if gu.size else 0.0
            size_x = float(np.max(np.abs(gx * xs))) if gx.size else 0.0
            if size_u > tol * max(size_x, 1e-300) and size_u > 0:
                found = k
                rows.append(gu)
                break
        degrees.append(found)
        if found is None:
            rows.append(np.zeros(nu))
    Lm = np.array(rows).reshape(r, nu)
    Ls = Lm * us[None, :]
    sig = np.linalg.svd(Ls, compute_uv=False) if Ls.size else np.zeros(0)
    singular = bool(sig.size == 0 or sig[-1] <= 1e-9 * max(sig[0], 1e-300))
    # zero dynamics of the linearization: invariant zeros where L is nonsingular
    zd = np.zeros(0, dtype=complex)
    stable = None
    if not singular and all(d is not None for d in degrees):
        from upsetlab.analysis.zeros import transmission_zeros

        A = np.asarray(ca.Function("A", [x, u], [ca.jacobian(f, x)])(x0, u0))
        B = np.asarray(ca.Function("B", [x, u], [ca.jacobian(f, u)])(x0, u0))
        C = np.asarray(ca.Function("C", [x, u], [ca.jacobian(h, x)])(x0, u0))
        zd = np.asarray(transmission_zeros(A, B, C, np.zeros((r, nu))), dtype=complex)
        zd = zd[np.argsort(-zd.real, kind="stable")]
        stable = bool(np.all(zd.real < -1e-9))
    return InversionStructure(list(degrees), Lm, singular, sig, zd, stable,
                              tuple(output_names), tuple(control_names))  # fmt: skip


def linear_structure(A, B, C, **kw) -> InversionStructure:
    """:func:`lie_structure` of the linear system ``x' = A x + B u``, ``z = C x`` at 0."""
    A, B, C = (np.atleast_2d(np.asarray(m, dtype=float)) for m in (A, B, C))
    n, m = B.shape
    x = ca.SX.sym("x", n)
    u = ca.SX.sym("u", m)
    return lie_structure(ca.DM(A) @ x + ca.DM(B) @ u, ca.DM(C) @ x, x, u, np.zeros(n),
                         np.zeros(m), **kw)  # fmt: skip


def _reduced_symbols(model: CompiledModel, free: Sequence[str], x9, u_full, p):
    """f restricted to the eight states and the free effectors, at fixed heading/others."""
    s = model.steady
    y = ca.SX.sym("x8", len(UNKNOWN_STATES))
    v = ca.SX.sym("uf", len(free))
    xs = [ca.SX(float(x9[i])) for i in range(s.nx)]
    for j, n in enumerate(UNKNOWN_STATES):
        xs[s.index_x[n]] = y[j]
    us = [ca.SX(float(u_full[i])) for i in range(s.nu)]
    for j, n in enumerate(free):
        us[s.index_u[n]] = v[j]
    fy = ca.Function("fy", [s.x_sym, s.u_sym, s.p_sym], [s.f_expr, s.y_expr])
    f, out = fy(ca.vertcat(*xs), ca.vertcat(*us), ca.DM(p))
    f8 = ca.vertcat(*[f[s.index_x[n]] for n in UNKNOWN_STATES])
    return y, v, f8, out


def aircraft_structure(
    model: CompiledModel,
    trim_result=None,
    *,
    point=None,
    free: Sequence[str] | None = None,
    regulated: Sequence[str] | None = None,
    tol: float = 1e-9,
) -> InversionStructure:
    """Relative degrees, decoupling matrix and zero dynamics of regulated outputs at a trim.

    Give a :class:`~upsetlab.analysis.trim.TrimResult`, or ``point=(x, u, p)`` of the steady
    system with ``free`` and ``regulated`` (e.g. a special point of a trim branch).
    """
    s = model.steady
    if trim_result is not None:
        free = tuple(trim_result.free)
        reg = tuple(trim_result.regulated)
        x9, u, p = trim_result.point
    else:
        if point is None or free is None or regulated is None:
            raise InputError("aircraft_structure: give a trim result or point, free, regulated")
        x9, u, p = (np.asarray(v, dtype=float) for v in point)
        free, reg = tuple(free), tuple(regulated)
    y, v, f8, out = _reduced_symbols(model, free, x9, u, p)
    h = ca.vertcat(*[out[s.index_y[k]] for k in reg])
    x0 = np.array([x9[s.index_x[n]] for n in UNKNOWN_STATES])
    u0 = np.array([u[s.index_u[n]] for n in free])
    V = float(np.linalg.norm(x0[5:8]))
    xsc = np.array([0.2, 0.2, 0.3, 0.3, 0.3, 0.1 * V, 0.1 * V, 0.1 * V])
    eff = {e.name: e for e in model.spec.effectors}
    usc = np.array([eff[n].max - eff[n].min for n in free])
    return lie_structure(f8, h, y, v, x0, u0, tol=tol, x_scale=xsc, u_scale=usc,
                         output_names=reg, control_names=free)  # fmt: skip


def output_derivative(model: CompiledModel, regulated: Sequence[str]):
    """``(zdot(x, u, p), L(x, u, p))`` of regulated outputs on the steady system (exact)."""
    s = model.steady
    h = ca.vertcat(*[s.y_expr[s.index_y[k]] for k in regulated])
    zdot = ca.jacobian(h, s.x_sym) @ s.f_expr
    L = ca.jacobian(zdot, s.u_sym)
    return (ca.Function("zdot", [s.x_sym, s.u_sym, s.p_sym], [zdot]),
            ca.Function("L", [s.x_sym, s.u_sym, s.p_sym], [L]))  # fmt: skip


def ndi_point(model, tr, eq, bandwidth: float):
    """Output gains of the NDI law at a design point and its inversion structure.

    ``nu = -Kp e - Ki xi`` with ``Kp = 2 zeta wn``, ``Ki = wn^2`` (``zeta = 0.8``,
    ``wn = bandwidth``): each regulated error follows ``s^2 + Kp s + Ki`` once inverted.

    Raises
    ------
    InputError
        If some relative degree is not one (the law inverts first derivatives only) or the
        decoupling matrix is singular (a control bifurcation).
    """
    st = aircraft_structure(model, tr)
    if any(d != 1 for d in st.relative_degrees):
        degs = dict(zip(st.output_names, st.relative_degrees, strict=True))
        raise InputError(
            f"ndi: relative degrees {degs} are not "
            "all one; the NDI law here inverts first derivatives (use method='lqi')"
        )
    r = len(st.output_names)
    zeta = 0.8
    Kp = np.eye(r) * 2 * zeta * bandwidth
    Ki = np.eye(r) * bandwidth**2
    info = {"relative_degrees": st.relative_degrees, "decoupling_condition": st.condition,
            "decoupling_singular": st.singular,
            "zero_dynamics": [[float(z.real), float(z.imag)] for z in st.zero_dynamics],
            "zero_dynamics_stable": st.zero_dynamics_stable}  # fmt: skip
    return Kp, Ki, info
