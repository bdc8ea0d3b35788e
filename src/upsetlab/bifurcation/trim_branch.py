"""Continuation of trims: the equilibrium surface of an aircraft in one parameter.

:func:`continue_trim` follows ``F(x, u, mu) = [f; h - z*] = 0`` (paper eq. 2) of a steady
motion of a normal or impaired aircraft as ``mu`` varies: a set point (``V``, ``gamma``,
``phi``, ``psi_dot``, ``beta``), a physical parameter (``mass``, ``x_cg``, ``scale_Cm``, ...),
a stuck-effector position (``aileron.position``) or a held effector. It uses the generic
engine of :mod:`upsetlab.continuation` on the equilibrium function of
:mod:`upsetlab.analysis.equilibrium`, and adds what the aircraft needs:

* open-loop stability of every point from the eigenvalues of ``A`` (the eight states without
  the ignorable heading), Hopf points located on them;
* every crossing of an effector limit located (kind ``"actuator-limit"``) and every point
  beyond a limit flagged, so the usable part of the curve is visible;
* at every fold and branch point (singular ``J = [[A, B], [C, D]]``) the control-bifurcation
  diagnosis of Theorem 2.3 (:func:`upsetlab.bifurcation.classify.diagnose`);
* honest stops on table models: a branch that leaves the range of the tables in an input
  (beyond it every clamped table is constant in that input) stops there, at a located
  ``"table-range"`` point; a branch whose tangent lies in unknowns on which the equations no
  longer depend (vanishing columns of ``DF``) stops with that reason instead of running on.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from upsetlab._threads import single_blas_thread
from upsetlab.analysis.equilibrium import UNKNOWN_STATES, cached_problem, equilibrium_function
from upsetlab.analysis.motions import SteadyMotion
from upsetlab.analysis.variables import canonical
from upsetlab.bifurcation.classify import diagnose
from upsetlab.errors import InputError
from upsetlab.model.compiled import CompiledModel
from upsetlab.results import jsonable
from upsetlab.stability import is_stable

#: Outputs recorded along a branch (besides states and controls).
BRANCH_OUTPUTS = ("V", "alpha", "beta", "gamma", "psi_dot", "n_z", "thrust", "mach", "qbar")

_ANGLE_STATES = {"phi", "theta", "psi"}


@dataclass
class TrimSpecialPoint:
    """A located special point of a trim branch.

    ``kind`` is ``"fold"``, ``"hopf"`` (always located: ``omega > 0``, the first Lyapunov
    coefficient ``l1`` of the open-loop aircraft at fixed controls and its ``criticality``,
    ``"supercritical"`` for ``l1 < 0``, ``"subcritical"`` for ``l1 > 0``),
    ``"stability-change"`` (the unstable eigenvalues change by a complex pair in a step but
    no Hopf point could be located: ``converged`` False, the counts either side in ``info``),
    ``"branch-point"``, ``"actuator-limit"``, ``"validity-limit"`` (the aerodynamic model's
    identified range), ``"table-range"`` (the branch leaves the range of the clamped tables in
    an input), ``"event"`` or ``"endpoint"``; ``info["outside_validity"]`` marks points found
    where the model extrapolates; ``info`` holds its numbers (which effector
    reached which limit; the fold coefficient); ``diagnosis`` the control-bifurcation
    diagnosis at folds and branch points.
    """

    kind: str
    mu: float
    state: dict[str, float]
    controls: dict[str, float]
    outputs: dict[str, float]
    stable: bool | None
    info: dict[str, Any] = field(default_factory=dict)
    diagnosis: dict[str, Any] | None = None
    converged: bool = True

    def label(self) -> str:
        if self.kind == "actuator-limit":
            return f"{self.info.get('effector')} {self.info.get('bound')}"
        if self.kind == "validity-limit":
            return f"model range {self.info.get('variable')} {self.info.get('bound')}"
        if self.kind == "table-range":
            return f"table range {self.info.get('variable')} {self.info.get('bound')}"
        if self.kind == "hopf":
            crit = self.info.get("criticality")
            return f"Hopf ({crit})" if crit else "Hopf"
        if self.kind == "stability-change":
            return "stability change (not located)"
        if self.kind in ("fold", "branch-point"):
            prim = (self.diagnosis or {}).get("primary")
            return self.kind + (f" ({prim})" if prim else "")
        return self.kind

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "mu": float(self.mu),
            "state": self.state,
            "controls": self.controls,
            "outputs": self.outputs,
            "stable": self.stable,
            "info": jsonable(self.info),
            "diagnosis": self.diagnosis,
            "converged": bool(self.converged),
        }


@dataclass
class TrimBranch:
    """A branch of trims of one motion as one parameter varies.

    Attributes
    ----------
    parameter
        Name of the continuation parameter.
    mu
        Parameter value at each point (N).
    states, controls, outputs
        Name -> array (N) of the nine states, every effector, and :data:`BRANCH_OUTPUTS`.
    eigenvalues
        Open-loop eigenvalues of ``A`` (eight states, heading dropped) at each point (N x 8).
    stable
        All eigenvalues in the open left half-plane (a small tolerance admits the neutral
        modes a steady motion has).
    within_limits
        Every effector within its limits.
    within_validity
        Angle of attack and sideslip inside the validity box of the aerodynamic model (where
        its polynomials were identified; outside it they extrapolate).
    special_points
        Located folds, Hopf points, branch points, actuator-limit crossings, endpoints.
    stop_reason
        Why the continuation stopped (also ``message``).
    status
        The engine's :class:`~upsetlab.continuation.BranchStatus` code; ``success`` is
        ``status >= 0``.
    """

    model: str
    parameter: str
    motion: dict[str, Any]
    method: str
    mu: np.ndarray
    states: dict[str, np.ndarray]
    controls: dict[str, np.ndarray]
    outputs: dict[str, np.ndarray]
    eigenvalues: np.ndarray
    stable: np.ndarray
    within_limits: np.ndarray
    special_points: list[TrimSpecialPoint]
    stop_reason: str
    free: tuple[str, ...]
    regulated: tuple[str, ...]
    limits: dict[str, tuple[float, float]]
    time: float = 0.0
    counts: dict[str, int] = field(default_factory=dict)
    branch: Any = field(default=None, repr=False)
    within_validity: np.ndarray | None = None
    validity: dict[str, tuple[float, float]] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)
    status: int = 0

    @property
    def success(self) -> bool:
        """The continuation ended normally (``status >= 0``)."""
        return int(self.status) >= 0

    @property
    def message(self) -> str:
        """Why the continuation stopped (the same as ``stop_reason``)."""
        return self.stop_reason

    def __len__(self) -> int:
        return int(self.mu.size)

    def variable(self, name: str) -> np.ndarray:
        """Any recorded variable by name (state, control or output)."""
        for d in (self.controls, self.states, self.outputs):
            if name in d:
                return d[name]
        if name == self.parameter:
            return self.mu
        raise InputError(
            f"variable: {name!r} is not recorded on this branch (states: "
            f"{', '.join(self.states)}; controls: {', '.join(self.controls)}; outputs: "
            f"{', '.join(self.outputs)})"
        )

    def to_dict(self) -> dict[str, Any]:
        """JSON-serialisable: the CLI's ``--json`` shape (angles in radians)."""
        points = []
        for i in range(len(self)):
            points.append(
                {
                    "mu": float(self.mu[i]),
                    "state": {k: float(v[i]) for k, v in self.states.items()},
                    "controls": {k: float(v[i]) for k, v in self.controls.items()},
                    "outputs": {k: float(v[i]) for k, v in self.outputs.items()},
                    "stable": bool(self.stable[i]),
                    "within_limits": bool(self.within_limits[i]),
                    "within_validity": True
                    if self.within_validity is None
                    else bool(self.within_validity[i]),
                    "eigenvalues": [[float(e.real), float(e.imag)] for e in self.eigenvalues[i]],
                }
            )
        return {
            "model": self.model,
            "parameter": self.parameter,
            "motion": self.motion,
            "method": self.method,
            "free": list(self.free),
            "regulated": list(self.regulated),
            "limits": {k: list(v) for k, v in self.limits.items()},
            "validity": {k: list(v) for k, v in self.validity.items()},
            "points": points,
            "special_points": [sp.to_dict() for sp in self.special_points],
            "status": int(self.status),
            "success": self.success,
            "message": self.stop_reason,
            "stop_reason": self.stop_reason,
            "warnings": list(self.warnings),
            "time": self.time,
            "counts": dict(self.counts),
        }

    def to_dataframe(self):
        """One row per point: parameter, states, controls, outputs, stability, limits."""
        import pandas as pd

        cols: dict[str, Any] = {self.parameter + " (mu)": self.mu}
        cols.update(self.states)
        cols.update(self.controls)
        cols.update({k: v for k, v in self.outputs.items() if k not in cols})
        cols["stable"] = self.stable
        cols["within_limits"] = self.within_limits
        return pd.DataFrame(cols)

    def special_points_table(self) -> list[dict[str, Any]]:
        return [
            {
                "kind": sp.kind,
                "mu": sp.mu,
                "label": sp.label(),
                "summary": (sp.diagnosis or {}).get("summary", ""),
            }
            for sp in self.special_points
        ]

    def plot(self, variables: Sequence[str] = ("alpha", "elevator"), **kw):
        """Each variable against the parameter (see :func:`upsetlab.viz.plots.plot_branch`)."""
        from upsetlab.viz.plots import plot_branch

        return plot_branch(self, variables, **kw)


class _Mapper:
    """From continuation unknowns ``(y, mu)`` to the model's ``(x, u, p)``."""

    def __init__(self, model: CompiledModel, eq, parameter: str | None, kind: str) -> None:
        self.model = model
        self.eq = eq
        self.parameter = parameter
        self.kind = kind
        s = model.steady
        self.ipsi = s.index_x["psi"]
        self.keep = [s.index_x[n] for n in UNKNOWN_STATES]
        self.free_idx = [s.index_u[n] for n in eq.free]
        self.reg_idx = [s.index_y[k] for k in eq.regulated]

    def xup(self, y: np.ndarray, mu: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        s = self.model.steady
        eq = self.eq
        uc = eq.u_given.copy()
        p = eq.p.copy()
        if self.kind == "held":
            uc[s.index_u[self.parameter]] = mu
        elif self.kind == "param":
            p[s.index_p[self.parameter]] = mu
        x, u = eq.unpack(y, uc)
        return x, u, p

    def linear(self, y, mu):
        """``A`` (8 x 8), ``B`` (8 x free), ``C`` (regulated x 8), ``D`` of the trim equations."""
        s = self.model.steady
        x, u, p = self.xup(y, mu)
        _, A, B = s.jacobians(x, u, p)
        _, C, D = s.output_jacobians(x, u, p)
        k = self.keep
        return (
            A[np.ix_(k, k)],
            B[np.ix_(k, self.free_idx)],
            C[np.ix_(self.reg_idx, k)],
            D[np.ix_(self.reg_idx, self.free_idx)],
        )

    def stability_matrix(self, y, mu) -> np.ndarray:
        s = self.model.steady
        x, u, p = self.xup(y, mu)
        A = s.jacobians(x, u, p)[1]
        return A[np.ix_(self.keep, self.keep)]

    def vector_field(self):
        """The open-loop dynamics at the point's controls, for the continuation engine.

        ``f(x8, y, mu)`` is ``f`` of the steady system (heading dropped) at the eight states
        ``x8`` with the controls and parameters of the point ``(y, mu)`` held fixed, and the
        point's state is ``y[:8]``. The engine takes the stability matrix ``A = df/dx`` from
        it and the first Lyapunov coefficient of every Hopf point (the nonlinear terms of
        the open-loop aircraft at fixed controls), all with exact CasADi derivatives.
        """
        import casadi as ca

        from upsetlab.continuation import VectorField

        s = self.model.steady
        eq = self.eq
        k = len(self.keep)
        x8 = ca.SX.sym("x8", k)
        xs = [ca.SX(0.0)] * s.nx
        for i, name in enumerate(UNKNOWN_STATES):
            xs[s.index_x[name]] = x8[i]
        xs[self.ipsi] = ca.SX(float(eq.motion.heading))
        fmodel = ca.Function("f", [s.x_sym, s.u_sym, s.p_sym], [s.f_expr])
        f8 = fmodel(ca.vertcat(*xs), eq._u_of_y, eq._p)[self.keep]
        F8 = ca.Function("f8", [x8, eq._y, eq._uc, eq._p], [f8])

        def inputs(muv):
            uc = ca.SX(ca.DM(eq.u_given))
            p = ca.SX(ca.DM(eq.p))
            if self.kind == "held":
                uc[s.index_u[self.parameter]] = muv
            elif self.kind == "param":
                p[s.index_p[self.parameter]] = muv
            return uc, p

        def f(xv, yv, muv):
            uc, p = inputs(muv)
            xx = ca.vertcat(*[xv[i] for i in range(k)])
            return F8(xx, ca.vertcat(*[yv[i] for i in range(eq.n_y)]), uc, p)

        def state(yv, muv):
            return [yv[i] for i in range(k)]

        return VectorField(f, state, k)


def _parameter_kind(model: CompiledModel, motion: SteadyMotion, eq, parameter: str) -> tuple:
    """(kind, start value) of the continuation parameter."""
    s = model.steady
    try:
        key = canonical(parameter)
    except InputError:
        key = parameter
    if key in eq.regulated:
        return "setpoint", key, float(motion.regulate[key])
    if parameter in motion.fixed:
        return "held", parameter, float(motion.fixed[parameter])
    if parameter in s.index_p:
        if parameter == "altitude":
            return "param", parameter, float(motion.altitude)
        return "param", parameter, float(eq.p[s.index_p[parameter]])
    from upsetlab.analysis.equilibrium import unknown_parameter

    raise unknown_parameter(parameter, eq.regulated, s.params)


@single_blas_thread()  # small dense work: BLAS threads only slow it down
def continue_trim(
    model: CompiledModel,
    motion: SteadyMotion,
    parameter: str,
    mu_range: tuple[float, float],
    *,
    method: str = "arclength",
    direction: int | None = None,
    start: float | None = None,
    stuck: Mapping[str, float] | None = None,
    params: Mapping[str, float] | None = None,
    free: Sequence[str] | None = None,
    options: Mapping[str, Any] | None = None,
    initial_guess: Any = None,
    stop_at_table_edges: bool = True,
    progress: Callable[[float], None] | None = None,
) -> TrimBranch:
    """Continue the trims of ``motion`` in ``parameter`` over ``mu_range``.

    Parameters
    ----------
    model
        Compiled model (a smooth polynomial model is best: table models have kinks).
    motion
        Steady motion (:func:`upsetlab.analysis.motions.level`, ``turn``, ...).
    parameter
        What varies: a regulated variable (set point), a model parameter, ``altitude``,
        ``<effector>.position`` of a stuck effector, or an effector held by the motion.
    mu_range
        ``(low, high)`` bounds of the parameter.
    method
        ``"arclength"`` (robust standard), ``"kwatny-chang"`` (the paper's), ``"nrs"`` or
        ``"natural"`` (see :func:`upsetlab.continuation.continuation`).
    direction
        +1 or -1: which way the parameter moves first (default: towards the farther end).
    start
        Parameter value at which to trim first (default: its value in the motion/model).
    stuck, params, free
        Impairments and overrides, as for :func:`upsetlab.analysis.trim.trim`.
    options
        Overrides of :class:`upsetlab.continuation.ContinuationOptions` fields.
    initial_guess
        First guess of the starting trim.
    stop_at_table_edges
        Stop where the branch leaves the range of the clamped tables in an input (see
        :func:`table_ranges`; a located ``"table-range"`` point). Independently, a branch that
        runs along unknowns the equations do not depend on always stops.
    progress
        Called at every accepted point with the share of the run done (0..1): the larger of
        the parameter's distance travelled over the range and the steps over ``max_steps``.

    Returns
    -------
    TrimBranch
    """
    import time

    from upsetlab.analysis.trim import trim
    from upsetlab.continuation import ContinuationOptions, ContinuationProblem, continuation

    t0 = time.perf_counter()
    from upsetlab.model.compiled import check_model
    from upsetlab.model.inputs import check_interval, check_mapping, check_name

    check_model(model)
    check_name(parameter, "parameter")
    lo, hi = check_interval(mu_range, "mu_range")
    stuck = check_mapping(stuck, "stuck")
    F, y_names, eq = equilibrium_function(
        model, motion, free, parameter, params=params, stuck=stuck
    )
    kind, key, mu0 = _parameter_kind(model, motion, eq, parameter)
    if kind == "param":  # the range must stay in the parameter's physical domain
        from upsetlab.model.inputs import check_parameter_range

        check_parameter_range(parameter, lo, hi, atmosphere=model.spec.atmosphere.model)
    if start is not None:
        mu0 = float(start)
    if not lo <= mu0 <= hi:
        raise InputError(f"start: {parameter} = {mu0:.6g} is outside mu_range [{lo}, {hi}]")
    # the starting trim, at mu0
    m0, p0, s0 = motion, dict(params or {}), dict(stuck)
    if kind == "setpoint":
        m0 = motion.with_setpoint(key, mu0)
    elif kind == "held":
        m0 = motion.replace(fixed={**motion.fixed, parameter: mu0})
    elif parameter == "altitude":
        m0 = motion.replace(altitude=mu0)
    elif parameter.endswith(".position") and parameter[: -len(".position")] in s0:
        s0[parameter[: -len(".position")]] = mu0
    else:
        p0[parameter] = mu0
    tr = trim(model, m0, params=p0, stuck=s0, initial_guess=initial_guess)
    if not tr.converged:
        raise InputError(
            f"start: no trim of {motion!r} at {parameter} = {mu0:.6g} ({tr.message}); "
            "choose another start or motion"
        )
    y0 = eq.pack(tr.x, tr.u)
    mapper = _Mapper(model, eq, parameter, kind)
    if direction is None:
        direction = 1 if (hi - mu0) >= (mu0 - lo) else -1
    # actuator limits as events along the branch
    events: dict[str, Any] = {}
    nst = len(UNKNOWN_STATES)
    limits = {}
    for j, name in enumerate(eq.free):
        e = model.spec.effector(name)
        limits[name] = (e.min, e.max)
        span = e.max - e.min
        events[f"{name}:max"] = lambda y, mu, i=nst + j, b=e.max, s=span: (y[i] - b) / s
        events[f"{name}:min"] = lambda y, mu, i=nst + j, b=e.min, s=span: (y[i] - b) / s
    # the identified range of the aerodynamic model (polynomials extrapolate outside it)
    validity = validity_box(model)
    iu, iv, iw = (UNKNOWN_STATES.index(n) for n in ("u", "v", "w"))

    def _alpha(y, mu):
        return math.atan2(float(y[iw]), float(y[iu]))

    def _beta(y, mu):
        return math.atan2(float(y[iv]), math.hypot(float(y[iu]), float(y[iw])))

    for name, fn in (("alpha", _alpha), ("beta", _beta)):
        if name in validity:
            a, b = validity[name]
            span = b - a
            events[f"validity:{name}:max"] = lambda y, mu, f=fn, b=b, s=span: (f(y, mu) - b) / s
            events[f"validity:{name}:min"] = lambda y, mu, f=fn, a=a, s=span: (f(y, mu) - a) / s
    # the range of the clamped tables: beyond it the model no longer depends on the input
    ranges = table_ranges(model) if stop_at_table_edges else {}
    table_events = _table_events(model, eq, ranges, mapper, kind, parameter)
    events.update(table_events)
    mu_scale = max(abs(mu0), 0.1 * (hi - lo), 1e-6)
    opts = {
        "events": events,
        "scale": np.asarray(eq.y_scale, dtype=float),
        "mu_scale": mu_scale,
        "max_steps": 600,
        # aircraft trim surfaces fold tightly near the stall: long steps can jump sheets
        "ds_max": 0.05,
        "stop_at": tuple(f"event:{name}" for name in table_events),
        "stop_check": _degenerate_direction_check(model, eq, mapper, mu_scale, parameter),
    }
    user = dict(options or {})
    if "stop_at" in user:
        if isinstance(user["stop_at"], str):
            raise InputError(f"options.stop_at={user['stop_at']!r}: expected a list of kinds, "
                             "e.g. ['hopf']")  # fmt: skip
        user["stop_at"] = tuple(user["stop_at"]) + opts["stop_at"]
    opts.update(user)
    if progress is not None:
        opts["stop_check"] = _reporting(opts["stop_check"], progress, mu0, lo, hi, direction,
                                        int(opts["max_steps"]))  # fmt: skip
    copts = ContinuationOptions.from_any(opts)  # unknown option names refused by name
    build = lambda: ContinuationProblem(F, eq.n_y, stability=mapper.vector_field())  # noqa: E731
    br = continuation(
        cached_problem(model, F, build),  # F is cached per values: so is its problem
        y0,
        mu0,
        (lo, hi),
        method=method,
        direction=int(direction),
        options=copts,
    )
    result = _assemble(model, motion, eq, mapper, parameter, method, br, limits, validity, ranges)
    result.time = time.perf_counter() - t0
    return result


def _reporting(check, progress, mu0: float, lo: float, hi: float, direction: int, steps: int):
    """``stop_check`` that also reports the share of the run done to ``progress`` (never
    decreasing: a branch that turns back at a fold does not undo its progress)."""
    span = (hi - mu0) if direction > 0 else (mu0 - lo)
    state = [0, 0.0]  # accepted points, share reported

    def wrapped(y, mu, t):
        state[0] += 1
        done = abs(float(mu) - mu0) / span if span > 0 else 0.0
        state[1] = min(1.0, max(state[1], done, state[0] / max(steps, 1)))
        progress(state[1])
        return None if check is None else check(y, mu, t)

    return wrapped


def table_ranges(model: CompiledModel) -> dict[str, tuple[float, float]]:
    """Inputs on which the model depends only through clamped tables, with the widest range.

    Beyond ``range[input]`` every table of the input (base aerodynamics and damage cases) is
    constant in it, so the model no longer depends on the input there. Inputs that a
    polynomial, a table multiplier or a linearly extrapolated table also reads are absent (the
    model keeps depending on them), as are inputs of no table.
    """
    from upsetlab.model.aero import TableComponent

    spec = model.spec
    groups = [spec.aerodynamics.coefficients] + [c.coefficients for c in spec.damage]
    box: dict[str, tuple[float, float]] = {}
    unbounded: set[str] = set()
    for coefficients in groups:
        for comps in coefficients.values():
            for comp in comps:
                if not isinstance(comp, TableComponent) or comp.extrapolation != "clamp":
                    unbounded |= comp.input_names()
                    continue
                for t in comp.multiplier or []:
                    unbounded |= set(t.powers)
                for name, b in zip(comp.inputs, comp.breakpoints, strict=True):
                    lo, hi = box.get(name, (math.inf, -math.inf))
                    box[name] = (min(lo, b[0]), max(hi, b[-1]))
    return {k: v for k, v in box.items() if k not in unbounded}


def _table_events(model, eq, ranges, mapper, kind: str, parameter: str) -> dict[str, Any]:
    """Located events where the branch leaves ``ranges`` in an input it can move."""
    s = model.steady
    geo = model.spec.geometry
    vmin = model.spec.aerodynamics.min_airspeed
    nst = len(UNKNOWN_STATES)
    ix = {n: UNKNOWN_STATES.index(n) for n in ("u", "v", "w", "p", "q", "r")}

    def speed(y):
        return max(math.sqrt(float(y[ix["u"]] ** 2 + y[ix["v"]] ** 2 + y[ix["w"]] ** 2)), vmin)

    value_of: dict[str, Any] = {
        "alpha": lambda y, mu: math.atan2(float(y[ix["w"]]), float(y[ix["u"]])),
        "beta": lambda y, mu: math.atan2(
            float(y[ix["v"]]), math.hypot(float(y[ix["u"]]), float(y[ix["w"]]))
        ),
        "p_hat": lambda y, mu: float(y[ix["p"]]) * geo.b / (2.0 * speed(y)),
        "q_hat": lambda y, mu: float(y[ix["q"]]) * geo.cbar / (2.0 * speed(y)),
        "r_hat": lambda y, mu: float(y[ix["r"]]) * geo.b / (2.0 * speed(y)),
    }
    for j, name in enumerate(eq.free):
        eff_key = f"{name}.effectiveness"
        k_eff = float(eq.p[s.index_p[eff_key]])
        if kind == "param" and parameter == eff_key:
            value_of[name] = lambda y, mu, i=nst + j: float(mu) * float(y[i])
        else:
            value_of[name] = lambda y, mu, i=nst + j, k=k_eff: k * float(y[i])
    if kind == "held":
        value_of[parameter] = lambda y, mu: float(mu)
    events: dict[str, Any] = {}
    for name, fn in value_of.items():
        if name not in ranges:
            continue
        a, b = ranges[name]
        span = b - a
        events[f"table:{name}:max"] = lambda y, mu, f=fn, b=b, s=span: (f(y, mu) - b) / s
        events[f"table:{name}:min"] = lambda y, mu, f=fn, a=a, s=span: (f(y, mu) - a) / s
    return events


def _degenerate_direction_check(
    model, eq, mapper, mu_scale: float, parameter: str = "mu", share: float = 0.9
):
    """``stop_check`` of the engine: stop when the tangent runs along unknowns that ``F``
    does not depend on (their scaled columns of ``DF`` vanish), e.g. an effector beyond the
    range of every table it enters. ``share`` is the part of the scaled tangent's squared norm
    that must lie in such unknowns."""
    ys = np.asarray(eq.y_scale, dtype=float)
    es = np.asarray(eq.eq_scale, dtype=float)
    names = list(UNKNOWN_STATES) + list(eq.free)

    def check(y, mu, t):
        A, B, C, D = mapper.linear(y, mu)
        J = np.block([[A, B], [C, D]]) * ys[None, :] / es[:, None]
        col = np.linalg.norm(J, axis=0)
        if not np.all(np.isfinite(col)) or col.max() == 0.0:
            return None
        dead = col <= 1e-10 * col.max()
        if not np.any(dead):
            return None
        ts = np.asarray(t[: len(ys)], dtype=float) / ys
        total = float(ts @ ts) + (float(t[len(ys)]) / mu_scale) ** 2
        if total == 0.0 or float(ts[dead] @ ts[dead]) < share * total:
            return None
        which = ", ".join(n for n, d in zip(names, dead, strict=True) if d)
        return (
            f"degenerate direction at {parameter}={mu:.10g}: the branch runs along {which}, "
            "on which the equations no longer "
            "depend (their columns of DF vanish, e.g. beyond the range of a clamped table "
            "or of an input held to its validity box)"
        )

    return check


def validity_box(model: CompiledModel) -> dict[str, tuple[float, float]]:
    """Intersection of the validity boxes of the model's aerodynamic components.

    Only polynomial-like components declare one (tables are clamped instead); inputs that no
    component bounds are absent.
    """
    box: dict[str, tuple[float, float]] = {}
    for comps in model.spec.aerodynamics.coefficients.values():
        for comp in comps:
            for name, (a, b) in (getattr(comp, "validity", None) or {}).items():
                lo, hi = box.get(name, (-math.inf, math.inf))
                box[name] = (max(lo, a), min(hi, b))
    return box


def _assemble(
    model, motion, eq, mapper, parameter, method, br, limits, validity, ranges=None
) -> TrimBranch:
    s = model.steady
    n = len(br.mu)
    X = np.zeros((n, s.nx))
    U = np.zeros((n, s.nu))
    P = np.zeros((n, s.n_p))
    for i in range(n):
        X[i], U[i], P[i] = mapper.xup(br.y[i], float(br.mu[i]))
    Y = s.batch_outputs(X, U, P) if n else np.zeros((0, len(s.outputs)))
    states = {k: X[:, s.index_x[k]] for k in s.states}
    controls = {k: U[:, s.index_u[k]] for k in s.controls}
    outputs = {k: Y[:, s.index_y[k]] for k in BRANCH_OUTPUTS}
    outputs["theta"] = states["theta"]
    # open-loop eigenvalues of A at every point (the engine's are of its stability callable,
    # but not always at the start point)
    eig = np.zeros((n, len(UNKNOWN_STATES)), dtype=complex)
    for i in range(n):
        w = np.linalg.eigvals(mapper.stability_matrix(br.y[i], float(br.mu[i])))
        eig[i] = w[np.argsort(-w.real, kind="stable")]
    stable = np.asarray(is_stable(eig), dtype=bool).reshape(n)
    within = np.ones(n, dtype=bool)
    for name, (lo, hi) in limits.items():
        v = controls[name]
        within &= (v >= lo - 1e-12) & (v <= hi + 1e-12)
    valid = np.ones(n, dtype=bool)
    for name in ("alpha", "beta"):
        if name in validity:
            lo, hi = validity[name]
            valid &= (outputs[name] >= lo - 1e-9) & (outputs[name] <= hi + 1e-9)
    specials = []
    for sp in br.special_points:
        x, u, p = mapper.xup(sp.y, float(sp.mu))
        y_out = s.output_vector(x, u, p)
        st = {k: float(x[s.index_x[k]]) for k in s.states}
        ct = {k: float(u[s.index_u[k]]) for k in s.controls}
        out = {k: float(y_out[s.index_y[k]]) for k in BRANCH_OUTPUTS}
        A = mapper.stability_matrix(sp.y, float(sp.mu))
        ev = np.linalg.eigvals(A)
        kind = sp.kind
        info: dict[str, Any] = {}
        if kind == "event":
            name = str(sp.data.get("name", sp.data.get("event", "")))
            if name.startswith("validity:"):
                _, var, bound = name.split(":")
                kind = "validity-limit"
                info = {"variable": var, "bound": bound, "limit": validity[var][bound == "max"]}
            elif name.startswith("table:"):
                _, var, bound = name.split(":")
                kind = "table-range"
                info = {
                    "variable": var,
                    "bound": bound,
                    "limit": (ranges or {})[var][bound == "max"],
                }
            elif ":" in name:
                eff, bound = name.split(":", 1)
                kind = "actuator-limit"
                info = {"effector": eff, "bound": bound, "limit": limits[eff][bound == "max"]}
            else:
                info = {"event": name}
        elif kind in ("hopf", "stability-change"):
            keys = ("omega", "period", "l1", "criticality", "l1_note", "located", "message",
                    "n_unstable", "n_unstable_complex")  # fmt: skip
            info = {k: sp.data[k] for k in keys if k in sp.data}
        elif kind == "fold":
            info = {k: sp.data[k] for k in ("a", "b") if k in sp.data}
        diag = None
        if kind in ("fold", "branch-point"):
            Am, Bm, Cm, Dm = mapper.linear(sp.y, float(sp.mu))
            xs = np.asarray(eq.y_scale[: len(UNKNOWN_STATES)], dtype=float)
            us = np.asarray(eq.y_scale[len(UNKNOWN_STATES) :], dtype=float)
            zs = np.asarray(eq.eq_scale[len(UNKNOWN_STATES) :], dtype=float)
            d = diagnose(
                Am,
                Bm,
                Cm,
                Dm,
                state_names=UNKNOWN_STATES,
                control_names=eq.free,
                output_names=eq.regulated,
                state_scale=xs,
                control_scale=us,
                output_scale=zs,
                tol=1e-6,
            )
            diag = d.to_dict()
        inside = all(
            validity[v][0] - 1e-9 <= out[v] <= validity[v][1] + 1e-9
            for v in ("alpha", "beta")
            if v in validity
        )
        if not inside:
            info["outside_validity"] = True
        specials.append(
            TrimSpecialPoint(
                kind=kind,
                mu=float(sp.mu),
                state=st,
                controls=ct,
                outputs=out,
                stable=bool(is_stable(ev)),
                info=info,
                diagnosis=diag,
                converged=bool(sp.converged),
            )
        )
    stop_reason = br.stop_reason
    if stop_reason.startswith("stopped at event"):
        edge = [i for i, sp in enumerate(specials) if sp.kind == "table-range"]
        if edge:
            e = specials[edge[-1]]
            # points located past the edge in the same last step are artifacts of the clamp
            specials = specials[: edge[-1] + 1] + [
                sp for sp in specials[edge[-1] + 1 :] if sp.kind == "endpoint"
            ]
            var, lim = e.info["variable"], float(e.info["limit"])
            dims = model.spec.input_dimensions()
            shown = f"{math.degrees(lim):.6g} deg" if dims.get(var) == "angle" else f"{lim:.6g}"
            stop_reason = (
                f"left the range of the tables in {var} ({e.info['bound']} {shown}) at "
                f"{parameter}={e.mu:.10g}: beyond it the model does not depend on it "
                "(clamped tables)"
            )
    flags = []
    if validity and n and not np.all(valid):
        k = int(np.argmin(valid))
        flags.append(
            f"{model.name}: the branch leaves the identified range of the aerodynamic model "
            f"(alpha/beta box) at {parameter}={float(br.mu[k]):.6g}; {int(np.sum(~valid))} of {n}"
            " points lie outside it, where the model holds its inputs and is not validated"
        )
        import warnings as _warnings

        from upsetlab.errors import UpsetlabWarning

        _warnings.warn(flags[-1], UpsetlabWarning, stacklevel=3)
    return TrimBranch(
        warnings=flags,
        model=model.name,
        parameter=parameter,
        motion=motion.to_dict(),
        method=method,
        mu=np.asarray(br.mu, dtype=float),
        states=states,
        controls=controls,
        outputs=outputs,
        eigenvalues=eig,
        stable=stable,
        within_limits=within,
        special_points=specials,
        stop_reason=stop_reason,
        free=tuple(eq.free),
        regulated=tuple(eq.regulated),
        limits=limits,
        counts=dict(getattr(br, "counts", {}) or {}),
        branch=br,
        within_validity=valid,
        validity=validity,
        status=int(br.status),
    )
