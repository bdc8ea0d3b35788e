"""Compiled numeric models: CasADi functions of the equations, with exact derivatives.

:func:`compile_model` turns an :class:`~upsetlab.model.spec.AircraftSpec` into a
:class:`CompiledModel` holding two :class:`System` objects built from the one definition in
:mod:`upsetlab.model.equations`:

* ``model.steady`` - the nine-state steady-motion system (altitude is a parameter);
* ``model.sim`` - the simulation system (12 rigid-body states plus engine and actuator states);
* ``model.sim_disturbed`` - the same simulation system with the wind and gusts
  (:data:`~upsetlab.model.equations.DISTURBANCES`) as further inputs after the effector
  commands, built on first use only (runs without wind never build nor call it).

Each system evaluates ``f(x, u, p)``, the outputs, the Jacobians ``A = df/dx``, ``B = df/du``,
``df/dp``, output Jacobians, directional derivatives of any order, and batches of points.
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from upsetlab.errors import InputError
from upsetlab.model.backend import NUMPY, CasadiBackend
from upsetlab.model.equations import (
    DISTURBANCES,
    DISTURBED_OUTPUTS,
    OUTPUTS,
    STATES_STEADY,
    AircraftEquations,
    ParameterInfo,
)
from upsetlab.model.fastpath import native_jacobians
from upsetlab.model.spec import AircraftSpec


def _cse(expr: ca.SX) -> ca.SX:
    """``expr`` with common subexpressions shared (CasADi >= 3.6; exact: same operations)."""
    cse = getattr(ca, "cse", None)
    return expr if cse is None else cse(expr)


def _names_index(names: Sequence[str]) -> dict[str, int]:
    return {n: i for i, n in enumerate(names)}


class FastCall:
    """Low-overhead calls of a CasADi function with dense inputs and outputs.

    CasADi's ordinary call converts every argument (about 20-40 us here); a function buffer
    with preallocated arrays costs well under a microsecond. Outputs are returned as copies
    (vectors 1-D, matrices 2-D).
    """

    def __init__(self, fn: ca.Function) -> None:
        self.fn = fn
        self.buf, self.ev = fn.buffer()
        self.args = [np.zeros(fn.nnz_in(i)) for i in range(fn.n_in())]
        self.res = [np.zeros(fn.nnz_out(i)) for i in range(fn.n_out())]
        self.shapes = [(fn.size1_out(i), fn.size2_out(i)) for i in range(fn.n_out())]
        for i, a in enumerate(self.args):
            self.buf.set_arg(i, memoryview(a))
        for i, r in enumerate(self.res):
            self.buf.set_res(i, memoryview(r))
        # the outputs as the caller sees them (matrices: column-major views of the buffers)
        self.views = [r if n2 == 1 else r.reshape((n1, n2), order="F")
                      for r, (n1, n2) in zip(self.res, self.shapes, strict=True)]  # fmt: skip

    def __call__(self, *inputs) -> list[np.ndarray]:
        for a, v in zip(self.args, inputs, strict=True):
            # a vector is copied as it is; anything else is flattened column-major first
            # (CasADi stores matrices column-major)
            a[:] = v if v.__class__ is np.ndarray and v.ndim == 1 else np.ravel(v, order="F")
        self.ev()
        return [v.copy() for v in self.views]


@dataclass
class System:
    """A compiled system ``xdot = f(x, u, p)``, ``y = g(x, u, p)``.

    Attributes
    ----------
    states, controls, params, outputs
        Names, in vector order.
    nominal
        Nominal parameter vector (from the spec).
    """

    states: tuple[str, ...]
    controls: tuple[str, ...]
    params: tuple[str, ...]
    outputs: tuple[str, ...]
    nominal: np.ndarray
    param_info: tuple[ParameterInfo, ...]
    x_sym: ca.SX
    u_sym: ca.SX
    p_sym: ca.SX
    f_expr: ca.SX
    y_expr: ca.SX
    steady: bool
    numpy_equations: Any = field(default=None, repr=False)
    cells: Any = field(default=None, repr=False)  # CellSplit of the steady system, or None
    _fun: dict[str, ca.Function] = field(default_factory=dict, repr=False)
    _maps: dict[tuple[str, int], ca.Function] = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        x, u, p, f, y = self.x_sym, self.u_sym, self.p_sym, self.f_expr, self.y_expr
        dense = ca.densify
        self._fun["f"] = ca.Function("f", [x, u, p], [f], ["x", "u", "p"], ["xdot"])
        self._fun["y"] = ca.Function("y", [x, u, p], [y], ["x", "u", "p"], ["y"])
        self._fun["fjac"] = ca.Function(
            "fjac",
            [x, u, p],
            [f, dense(ca.jacobian(f, x)), dense(ca.jacobian(f, u))],
            ["x", "u", "p"],
            ["f", "A", "B"],
        )
        self._fun["dfdp"] = ca.Function("dfdp", [x, u, p], [dense(ca.jacobian(f, p))])
        self._fun["yjac"] = ca.Function(
            "yjac", [x, u, p], [y, dense(ca.jacobian(y, x)), dense(ca.jacobian(y, u))]
        )
        self._fast = {k: FastCall(fn) for k, fn in self._fun.items()}
        self.index_x = _names_index(self.states)
        self.index_u = _names_index(self.controls)
        self.index_p = _names_index(self.params)
        self.index_y = _names_index(self.outputs)

    # -- vectors ---------------------------------------------------------------------------------
    @property
    def nx(self) -> int:
        return len(self.states)

    @property
    def nu(self) -> int:
        return len(self.controls)

    @property
    def n_p(self) -> int:
        return len(self.params)

    def param_vector(self, overrides: Mapping[str, float] | None = None, **kw: float) -> np.ndarray:
        """Nominal parameters with some replaced by name.

        Changed values are checked against their physical domains
        (:func:`upsetlab.model.inputs.check_parameters`: mass and inertia > 0 and a physical
        tensor, ``g >= 0`` (``> 0`` for the steady system), altitude in the atmosphere, ...).

        Raises
        ------
        InputError
            For an unknown parameter name (the message lists the known ones), a value that is
            not a number, or one outside its domain.
        """
        from upsetlab.model.inputs import check_mapping, check_number, check_parameters

        p = self.nominal.copy()
        changed: dict[str, float] = {}
        for name, value in {**check_mapping(overrides, "params"), **kw}.items():
            if name not in self.index_p:
                from upsetlab.model.inputs import compact_names

                raise InputError(
                    f"params: {name!r} is not a parameter of this model "
                    f"(expected one of {compact_names(self.params)})"
                )
            i = self.index_p[name]
            p[i] = check_number(value, f"params {name}")
            # nominal values were validated with the spec; the altitude of a steady motion is
            # flagged by the atmosphere's own guard (a warning: air data held at the boundary)
            if p[i] != self.nominal[i] and name != "altitude":
                changed[name] = p[i]
        if changed:
            check_parameters(changed, dict(zip(self.params, p.tolist(), strict=True)),
                             steady=self.steady)  # fmt: skip
        return p

    def vector(self, kind: str, values: Mapping[str, float], default: float = 0.0) -> np.ndarray:
        """A state (``kind='x'``) or control (``'u'``) vector from a mapping of names."""
        names = {"x": self.states, "u": self.controls}[kind]
        unknown = set(values) - set(names)
        if unknown:
            what = "state" if kind == "x" else "control"
            raise InputError(
                f"{what} {sorted(unknown)[0]!r} is not in this model ({what}s: {', '.join(names)})"
            )
        return np.array([float(values.get(n, default)) for n in names])

    def _p(self, p) -> np.ndarray:
        return self.nominal if p is None else np.asarray(p, dtype=float)

    # -- evaluation ------------------------------------------------------------------------------
    def f(self, x, u, p=None) -> np.ndarray:
        """State derivative ``f(x, u, p)`` (1-D array)."""
        return self._fast["f"](x, u, self._p(p))[0]

    def output_vector(self, x, u, p=None) -> np.ndarray:
        """All outputs as a vector in :attr:`outputs` order."""
        return self._fast["y"](x, u, self._p(p))[0]

    def outputs_of(self, x, u, p=None) -> dict[str, float]:
        """Outputs by name (angles in rad)."""
        return dict(zip(self.outputs, self.output_vector(x, u, p).tolist(), strict=True))

    def jacobians(self, x, u, p=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(f, A, B)``: derivative and exact Jacobians w.r.t. states and controls.

        Compiled to C once it pays, same numbers to round-off (:mod:`upsetlab.model.fastpath`).
        """
        f, A, B = native_jacobians(self)(x, u, self._p(p))
        return f, A, B

    def dfdp(self, x, u, p=None) -> np.ndarray:
        """Exact Jacobian of ``f`` w.r.t. the parameters (nx x np)."""
        return self._fast["dfdp"](x, u, self._p(p))[0]

    def output_jacobians(self, x, u, p=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(y, C, D)`` for all outputs."""
        y, C, D = self._fast["yjac"](x, u, self._p(p))
        return y, C, D

    def directional(self, x, u, p, dx, du=None, dp=None, order: int = 1) -> np.ndarray:
        """``d^k/dt^k f(x + t dx, u + t du, p + t dp)`` at ``t = 0`` (exact, any order)."""
        key = f"dir{order}"
        if key not in self._fun:
            t = ca.SX.sym("t")
            vx = ca.SX.sym("vx", self.nx)
            vu = ca.SX.sym("vu", self.nu)
            vp = ca.SX.sym("vp", self.n_p)
            fx = ca.substitute(
                self.f_expr,
                ca.vertcat(self.x_sym, self.u_sym, self.p_sym),
                ca.vertcat(self.x_sym + t * vx, self.u_sym + t * vu, self.p_sym + t * vp),
            )
            d = fx
            for _ in range(order):
                d = ca.jacobian(d, t)
            d = ca.substitute(d, t, 0.0)
            self._fun[key] = ca.Function(key, [self.x_sym, self.u_sym, self.p_sym, vx, vu, vp], [d])
        du = np.zeros(self.nu) if du is None else du
        dp = np.zeros(self.n_p) if dp is None else dp
        return np.asarray(self._fun[key](x, u, self._p(p), dx, du, dp)).ravel()

    # -- batches ---------------------------------------------------------------------------------
    def _batch_inputs(self, X, U, P):
        X = np.atleast_2d(np.asarray(X, dtype=float))
        n = X.shape[0]
        U = np.broadcast_to(np.atleast_2d(np.asarray(U, dtype=float)), (n, self.nu))
        P = self.nominal if P is None else np.asarray(P, dtype=float)
        return X, U, P

    def batch(self, X, U, P=None) -> tuple[np.ndarray, np.ndarray]:
        """``f`` and outputs at many points, vectorized with the NumPy backend.

        Parameters
        ----------
        X, U
            Points as rows: ``N x nx`` and ``N x nu`` (or one row of controls for all).
        P
            One parameter vector for all points, or ``N x np``.

        Returns
        -------
        (F, Y)
            ``N x nx`` derivatives and ``N x ny`` outputs.
        """
        X, U, P = self._batch_inputs(X, U, P)
        xd = {n: X[:, i] for i, n in enumerate(self.states)}
        ud = {n: U[:, i] for i, n in enumerate(self.controls)}
        pd = {n: (P[i] if P.ndim == 1 else P[:, i]) for i, n in enumerate(self.params)}
        with np.errstate(divide="ignore", invalid="ignore"):  # e.g. load factors at g = 0
            der, out = self.numpy_equations(xd, ud, pd)
        n = X.shape[0]
        F = np.column_stack([np.broadcast_to(der[k], (n,)) for k in self.states])
        Y = np.column_stack([np.broadcast_to(out[k], (n,)) for k in self.outputs])
        return F, Y

    def batch_f(self, X, U, P=None) -> np.ndarray:
        """``f`` at many points (rows), vectorized; see :meth:`batch`."""
        return self.batch(X, U, P)[0]

    def batch_outputs(self, X, U, P=None) -> np.ndarray:
        """Outputs at many points (rows), vectorized; see :meth:`batch`."""
        return self.batch(X, U, P)[1]

    def batch_f_casadi(self, X, U, P=None) -> np.ndarray:
        """``f`` at many points through a CasADi ``map`` of the compiled function."""
        X, U, P = self._batch_inputs(X, U, P)
        n = X.shape[0]
        P = np.broadcast_to(P, (n, self.n_p)) if P.ndim == 1 else P
        key = ("f", n)
        if key not in self._maps:
            self._maps[key] = self._fun["f"].map(n, "serial")
        return np.asarray(self._maps[key](X.T, U.T, P.T)).T


def _symbols(states, controls, pinfo):
    """``x, u, p`` (SX vectors) and their elements by name, in vector order."""
    x = ca.SX.sym("x", len(states))
    u = ca.SX.sym("u", len(controls))
    p = ca.SX.sym("p", len(pinfo))
    xd = {n: x[i] for i, n in enumerate(states)}
    ud = {n: u[i] for i, n in enumerate(controls)}
    pd = {q.name: p[i] for i, q in enumerate(pinfo)}
    return x, u, p, xd, ud, pd


@dataclass
class CellSplit:
    """The cells in one blend input (alpha) between the centers of the steady system's
    compact blends: in each, every blend has at most two nonzero pieces, and the cell's own
    Jacobians (:meth:`CompiledModel.cell_jacobians`) leave the others out."""

    name: str
    breaks: tuple[float, ...]
    blend_input: ca.Function  # (x, u, p) -> the unheld blend input
    model: Any = field(repr=False)

    def window(self, g: int) -> tuple[float, float]:
        """Cell ``g`` (0 .. len(breaks)): between breaks ``g - 1`` and ``g``."""
        lo = self.breaks[g - 1] if g > 0 else -math.inf
        hi = self.breaks[g] if g < len(self.breaks) else math.inf
        return lo, hi


class CompiledModel:
    """An aircraft specification compiled into numeric functions.

    Use :func:`compile_model`. Attributes ``steady`` and ``sim`` are :class:`System` objects;
    ``equations`` evaluates the same definition over NumPy (:meth:`evaluate_numpy`) or SymPy
    (:meth:`equations_latex`).
    """

    def __init__(self, spec: AircraftSpec) -> None:
        t0 = time.perf_counter()
        self.spec = spec
        self.equations = AircraftEquations(spec)
        self.steady = self._build(steady=True)
        self.sim = self._build(steady=False)
        self._sim_disturbed: System | None = None
        self.compile_seconds = time.perf_counter() - t0

    @property
    def sim_disturbed(self) -> System:
        """The simulation system with disturbance inputs (built on first use, then kept).

        Its controls are the effector commands followed by
        :data:`~upsetlab.model.equations.DISTURBANCES` (mean wind in NED axes, gust velocities
        in body axes, rotary gusts); its outputs are :data:`OUTPUTS` (air data from the
        air-relative velocity) followed by
        :data:`~upsetlab.model.equations.DISTURBED_OUTPUTS`. States and parameters are those
        of :attr:`sim`; with all disturbances zero it gives the same ``f`` as :attr:`sim`.
        """
        if self._sim_disturbed is None:
            self._sim_disturbed = self._build(steady=False, disturbed=True)
        return self._sim_disturbed

    @property
    def name(self) -> str:
        return self.spec.name

    @property
    def controls(self) -> tuple[str, ...]:
        return tuple(self.equations.controls)

    def _build(self, *, steady: bool, disturbed: bool = False) -> System:
        eq = self.equations
        states = STATES_STEADY if steady else eq.sim_states + tuple(eq.aux_states)
        pinfo = eq.params_steady if steady else eq.params_sim
        controls = tuple(eq.controls) + (DISTURBANCES if disturbed else ())
        outputs = OUTPUTS + (DISTURBED_OUTPUTS if disturbed else ())
        x, u, p, xd, ud, pd = _symbols(states, controls, pinfo)
        aux = {n: xd[n] for n in eq.aux_states} if not steady else None

        def dist_of(ud):
            return {n: ud[n] for n in DISTURBANCES} if disturbed else None

        ops = CasadiBackend()
        ops.blend_lookups = BLEND_LOOKUPS_STEADY if steady else True
        ops.group_tables(eq.table_grids(blend_lookups=ops.blend_lookups))
        if steady:
            ops.blend_inputs_seen = []
        der, out = eq.evaluate(ops, xd, ud, pd, steady=steady, aux=aux, dist=dist_of(ud))
        f = _cse(ca.vertcat(*[der[n] for n in states]))
        y = _cse(ca.vertcat(*[out[n] for n in outputs]))
        cells = None
        if steady and not BLEND_LOOKUPS_STEADY:
            cells = self._cells(ops.blend_inputs_seen, x, u, p)
        system = System(
            states=tuple(states),
            controls=controls,
            params=tuple(q.name for q in pinfo),
            outputs=outputs,
            nominal=np.array([q.nominal for q in pinfo], dtype=float),
            param_info=tuple(pinfo),
            x_sym=x,
            u_sym=u,
            p_sym=p,
            f_expr=f,
            y_expr=y,
            steady=steady,
            numpy_equations=lambda xd, ud, pd: eq.evaluate(
                NUMPY, xd, ud, pd, steady=steady,
                aux=None if steady else {n: xd[n] for n in eq.aux_states}, dist=dist_of(ud),
            ),
        )  # fmt: skip
        system.cells = cells
        return system

    def _cells(self, seen, x, u, p) -> CellSplit | None:
        """The alpha cells of the steady system's compact blends (:class:`CellSplit`), or None
        when there are none worth it or their blend inputs differ."""
        if not seen:
            return None
        name, a0, _ = seen[0]
        if any(n != name or not ca.is_equal(a, a0, 0) for n, a, _ in seen):
            return None
        breaks = tuple(sorted({float(c) for _, _, cs in seen for c in cs}))
        if len(breaks) < 3:
            return None
        return CellSplit(name, breaks, ca.Function("blend_input", [x, u, p], [a0]), self)

    def cell_jacobians(self, name: str, window: tuple[float, float]) -> ca.Function:
        """``fjac`` (f, A, B) of the steady system with the compact blends in ``name``
        restricted to the pieces that are not zero for ``name`` in ``window``
        (:meth:`~upsetlab.model.aero.blended.BlendedPolynomialComponent.window_pieces`): equal
        to the whole system's inside the window, at a fraction of the cost."""
        eq = self.equations
        states = STATES_STEADY
        x, u, p, xd, ud, pd = _symbols(states, tuple(eq.controls), eq.params_steady)
        ops = CasadiBackend()
        ops.blend_lookups = False
        ops.blend_window = {name: window}
        ops.group_tables(eq.table_grids(blend_lookups=False))
        der, _ = eq.evaluate(ops, xd, ud, pd, steady=True, aux=None, dist=None)
        f = _cse(ca.vertcat(*[der[n] for n in states]))
        dense = ca.densify
        return ca.Function("fjac_cell", [x, u, p],
                           [f, dense(ca.jacobian(f, x)), dense(ca.jacobian(f, u))],
                           ["x", "u", "p"], ["f", "A", "B"])  # fmt: skip

    # -- other backends ------------------------------------------------------------------------
    def evaluate_numpy(
        self,
        x: Mapping[str, Any],
        u: Mapping[str, Any],
        p: Mapping[str, Any] | None = None,
        *,
        steady: bool = True,
        dist: Mapping[str, Any] | None = None,
    ) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
        """The same equations over NumPy: arrays in ``x``/``u``/``p`` broadcast (vectorized).

        ``dist``: disturbances by name (simulation system only; missing ones are zero).
        """
        sysm = self.steady if steady else self.sim
        prm = dict(zip(sysm.params, sysm.nominal.tolist(), strict=True))
        prm.update(p or {})
        aux = {n: x[n] for n in self.equations.aux_states} if not steady else None
        if dist is not None:
            dist = {n: dist.get(n, 0.0) for n in DISTURBANCES}
        return self.equations.evaluate(NUMPY, x, u, prm, steady=steady, aux=aux, dist=dist)

    def equations_latex(self, *, steady: bool = True) -> str:
        """LaTeX of the state equations (tables appear as named functions of their inputs)."""
        return equations_latex(self, steady=steady)

    def describe(self) -> dict[str, Any]:
        """Names and sizes of the systems (for ``models show``)."""
        return {
            "name": self.spec.name,
            "steady_states": list(self.steady.states),
            "sim_states": list(self.sim.states),
            "controls": list(self.controls),
            "parameters": {q.name: q.nominal for q in self.steady.param_info},
            "outputs": list(OUTPUTS),
        }


# Compact blends (aero/blended.py) as grouped coefficient lookups in the simulation system
# only: there the lookup form cuts the RK4 step's instructions (17011 -> 6565 for the ramp
# GTM), but in the steady system's f + A + B (trims, continuation, linearization) the
# lookups' derivatives make the compiled Jacobians 6x slower than the weighted sum of the
# pieces (ramp gtm: 144 against 24 us per call, equal to 1e-14; docs/shipped_models.md)
BLEND_LOOKUPS_STEADY = False


def compile_model(spec: AircraftSpec) -> CompiledModel:
    """Compile a specification into a :class:`CompiledModel`.

    Parameters
    ----------
    spec
        A validated aircraft specification.
    """
    return CompiledModel(spec)


def equations_latex(model: CompiledModel, *, steady: bool = True) -> str:
    """LaTeX of the equations of motion of ``model`` (SymPy backend, same definition)."""
    import sympy as sp

    from upsetlab.model.backend import SYMPY

    eq = model.equations
    sysm = model.steady if steady else model.sim
    sym = {n: sp.Symbol(_latex_name(n)) for n in (*sysm.states, *sysm.controls, *sysm.params)}
    xd = {n: sym[n] for n in sysm.states}
    ud = {n: sym[n] for n in sysm.controls}
    # numeric nominal values for the parameters keep the expressions readable but exact in form
    pd = {n: sym[n] for n in sysm.params}
    aux = {n: xd[n] for n in eq.aux_states} if not steady else None
    der, _ = eq.evaluate(SYMPY, xd, ud, pd, steady=steady, aux=aux)
    lines = []
    for n in sysm.states:
        lhs = sp.latex(sp.Symbol(r"\dot{" + _latex_name(n) + "}"))
        lines.append(f"{lhs} &= {sp.latex(der[n])}")
    return "\\begin{aligned}\n" + " \\\\\n".join(lines) + "\n\\end{aligned}"


def _latex_name(n: str) -> str:
    greek = {"phi", "theta", "psi", "alpha", "beta", "gamma"}
    if n in greek:
        return "\\" + n
    return n.replace(".", "_")


def check_model(
    model: Any, field: str = "model", needs: tuple[str, ...] = ("steady", "sim", "controls")
) -> None:
    """Refuse anything but a compiled model (what :func:`upsetlab.load_model` returns) or an
    object with its systems ``needs`` (a closed loop, a sensed model)."""
    from upsetlab.model.inputs import _shown

    if not isinstance(model, CompiledModel) and not all(hasattr(model, a) for a in needs):
        raise InputError(f"{field}: {_shown(model)} is not a CompiledModel (expected "
                         "ul.load_model('gtm') or ul.compile_model(spec))")  # fmt: skip
