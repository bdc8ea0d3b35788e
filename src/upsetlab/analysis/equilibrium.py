"""The paper's equilibrium function ``F(x, u, mu) = [f; h - z*]`` for a steady motion.

:class:`Equilibrium` is the one place where the trim equations are built; the trim solvers
(:mod:`upsetlab.analysis.trim`) and the continuation layer use the same object:

* unknowns ``y = [phi, theta, p, q, r, u, v, w, <free effectors>]`` (the heading ``psi`` is
  ignorable: fixed at the motion's heading, its equation dropped since ``psi_dot`` is the turn
  rate);
* equations: the 8 derivative equations ``phi_dot, theta_dot, p_dot, q_dot, r_dot, u_dot,
  v_dot, w_dot = 0`` and the ``r`` regulated outputs minus their set points;
* everything else (set points ``z*``, held and stuck effector positions, model parameters) is
  an input of the compiled CasADi functions, so nothing is rebuilt when it changes.

Residuals are *scaled*: translational accelerations by ``g``, Euler rates by the rate scale
``g / V``, angular accelerations by ``(g / V)^2``, regulated outputs by their kind's scale
(:func:`upsetlab.analysis.variables.scale_of`).

For continuation, :func:`equilibrium_function` returns ``F(y, mu)`` as a CasADi Function with
one scalar ``mu`` that replaces a set point, a model parameter or a held effector position.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import casadi as ca
import numpy as np

from upsetlab.analysis.motions import SteadyMotion
from upsetlab.analysis.variables import KINDS, canonical, scale_of
from upsetlab.errors import InputError
from upsetlab.model.compiled import CompiledModel, FastCall

UNKNOWN_STATES = ("phi", "theta", "p", "q", "r", "u", "v", "w")
EQUATION_NAMES = ("phi_dot", "theta_dot", "p_dot", "q_dot", "r_dot", "u_dot", "v_dot", "w_dot")


def unknown_parameter(parameter: str, regulated, params) -> InputError:
    """The error for a continuation parameter that is neither a set point of the motion, a held
    effector nor a model parameter (one line, the choices listed compactly)."""
    from upsetlab.model.inputs import compact_names

    return InputError(
        f"parameter: {parameter!r} is unknown (expected a set point: {', '.join(regulated)}; "
        f"a held effector; or a parameter: {compact_names(params)})"
    )


def engine_controls(model: CompiledModel) -> set[str]:
    """Names of the effectors that command an engine (throttle, thrust)."""
    out = set()
    for eng in model.spec.engines:
        ctl = getattr(eng.thrust, "control", None)
        if ctl:
            out.add(ctl)
    return out


def stuck_overrides(model: CompiledModel, stuck: Mapping[str, float] | None) -> dict[str, float]:
    """Parameter overrides for effectors stuck at positions (validated against the limits).

    Raises
    ------
    InputError
        For an unknown effector or a position outside its limits.
    """
    from upsetlab.model.inputs import check_mapping, check_number

    out: dict[str, float] = {}
    for name, pos in check_mapping(stuck, "stuck").items():
        eff = _effector(model, name, "stuck")
        pos = check_number(pos, f"stuck {name}")
        if not math.isfinite(pos):
            raise InputError(f"stuck {name}: {pos} is not a finite position")
        if not eff.min <= pos <= eff.max:
            raise InputError(
                f"stuck {name}: position {pos:.6g} is beyond the effector's limits "
                f"[{eff.min:.6g}, {eff.max:.6g}]" + (" rad" if eff.unit == "angle" else "")
            )
        out[f"{name}.stuck"] = 1.0
        out[f"{name}.position"] = pos
    return out


def _effector(model: CompiledModel, name: str, what: str):
    for e in model.spec.effectors:
        if e.name == name:
            return e
    raise InputError(
        f"{what}: {name!r} is not an effector of {model.name!r} "
        f"(effectors: {', '.join(model.controls)})"
    )


class Equilibrium:
    """The trim equations of one motion on one model (structure fixed, values free).

    Parameters
    ----------
    model
        A compiled model.
    motion
        The steady motion (regulated variables, free/held effectors, altitude, heading).
    params
        Model parameter overrides by name (``mass``, ``x_cg``, ``<engine>.factor``,
        ``<effector>.effectiveness``, ...); ``altitude`` comes from the motion.
    stuck
        Effectors stuck at positions (adds to any stuck state in the model's spec).
    free
        Override of the free effectors (default: ``motion.free`` or all not stuck/held).

    Attributes
    ----------
    y_names
        Names of the unknowns (8 states, then the free effectors).
    equation_names
        Names of the equations (8 derivative equations, then ``"<z> - z*"`` per regulated).
    regulated
        Regulated variable names, in equation order.
    free, held, stuck
        Effector names by role.
    p
        The parameter vector used (altitude, stuck positions and overrides applied).
    """

    def __init__(
        self,
        model: CompiledModel,
        motion: SteadyMotion,
        *,
        params: Mapping[str, float] | None = None,
        stuck: Mapping[str, float] | None = None,
        free: Sequence[str] | None = None,
    ) -> None:
        from upsetlab.model.compiled import check_model
        from upsetlab.model.inputs import check_mapping

        check_model(model)
        self.model = model
        self.motion = motion
        sysm = model.steady
        self.system = sysm
        overrides = check_mapping(params, "params")
        if "altitude" in overrides:
            raise InputError("params: give the altitude in the motion (altitude=...), not params")
        overrides.update(stuck_overrides(model, stuck))
        overrides["altitude"] = motion.altitude
        self.p = sysm.param_vector(overrides)
        controls = model.controls
        self.stuck = tuple(n for n in controls if self.p[sysm.index_p[f"{n}.stuck"]] > 0.5)
        for name, pos in motion.fixed.items():
            e = _effector(model, name, "fixed")
            if name in self.stuck:
                raise InputError(f"fixed: {name!r} is stuck; it cannot also be held by the motion")
            if not e.min <= pos <= e.max:
                raise InputError(
                    f"fixed {name}: position {pos:.6g} is beyond the effector's limits "
                    f"[{e.min:.6g}, {e.max:.6g}]"
                )
        self.held = tuple(n for n in controls if n in motion.fixed)
        free = motion.free if free is None else tuple(free)
        if free is None:
            free = tuple(n for n in controls if n not in self.stuck and n not in self.held)
        else:
            for n in free:
                _effector(model, n, "free")
                if n in self.stuck:
                    raise InputError(f"free: {n!r} is stuck and cannot be used to trim")
                if n in self.held:
                    raise InputError(f"free: {n!r} is also held by fixed=")
            if len(set(free)) != len(free):
                raise InputError(f"free: {list(free)} names an effector twice")
            free = tuple(n for n in controls if n in free)  # model order
        self.free = free
        taken = set(free) | set(self.held) | set(self.stuck)
        self.unused = tuple(n for n in controls if n not in taken)
        self.regulated = tuple(motion.regulate)
        self.setpoints = np.array([motion.regulate[k] for k in self.regulated], dtype=float)
        self.y_names = UNKNOWN_STATES + self.free
        self.equation_names = EQUATION_NAMES + tuple(f"{k} - {k}*" for k in self.regulated)
        self.n_y = len(self.y_names)
        self.n_eq = len(self.equation_names)
        # the control vector with the given values (held, stuck, unused at 0 or in range)
        uc = np.zeros(len(controls))
        for i, n in enumerate(controls):
            e = model.spec.effectors[i]
            if n in motion.fixed:
                uc[i] = motion.fixed[n]
            elif n in self.stuck:
                uc[i] = self.p[sysm.index_p[f"{n}.position"]]
            else:
                uc[i] = min(max(0.0, e.min), e.max)
        self.u_given = uc
        # scales
        g = self._gravity()
        v_ref = motion.speed_hint or 100.0
        self.g = g
        self.v_ref = v_ref
        self.rate_ref = g / v_ref
        eq_scale = [self.rate_ref, self.rate_ref] + [self.rate_ref**2] * 3 + [g] * 3
        for k, z in zip(self.regulated, self.setpoints, strict=True):
            eq_scale.append(scale_of(k, float(z), v_ref, self.rate_ref))
        self.eq_scale = np.array(eq_scale, dtype=float)
        ranges = [e.max - e.min for e in model.spec.effectors]
        ys = [1.0, 1.0, self.rate_ref, self.rate_ref, self.rate_ref, v_ref, v_ref, v_ref]
        ys += [ranges[controls.index(n)] for n in self.free]
        self.y_scale = np.array(ys, dtype=float)
        self._build()

    # -- construction ------------------------------------------------------------------------
    def _gravity(self) -> float:
        sysm = self.system
        if "g" in sysm.index_p:
            return float(self.p[sysm.index_p["g"]])
        from upsetlab.model.backend import NUMPY

        prm = dict(zip(sysm.params, self.p.tolist(), strict=True))
        return float(self.model.equations.gravity(NUMPY, self.motion.altitude, prm))

    def _build(self) -> None:
        # the compiled functions depend only on the structure (regulated, free, heading): the
        # set points, controls, parameters *and the scales* are inputs or applied afterwards,
        # so a trim at a new speed reuses them (building costs ~3-15 ms, a trim ~1 ms)
        key = (self.regulated, self.free, float(self.motion.heading))
        cache = self.model.__dict__.setdefault("_equilibrium_cache", {})
        entry = cache.get(key)
        if entry is None:
            if len(cache) > 64:
                cache.clear()
            entry = cache[key] = self._build_functions()
        self._structure = entry
        self._y, self._zs, self._uc, self._p = entry["y"], entry["zs"], entry["uc"], entry["p"]
        self._x_of_y, self._u_of_y = entry["x"], entry["u"]
        self._out_expr = entry["out"]
        self._fast_raw_f, self._fast_raw_fj = entry["fast_f"], entry["fast_fj"]

    def _build_functions(self) -> dict:
        sysm = self.system
        y = ca.SX.sym("y", self.n_y)
        zs = ca.SX.sym("zs", len(self.regulated))
        uc = ca.SX.sym("uc", sysm.nu)
        p = ca.SX.sym("p", sysm.n_p)
        xs = [None] * sysm.nx
        for i, n in enumerate(UNKNOWN_STATES):
            xs[sysm.index_x[n]] = y[i]
        xs[sysm.index_x["psi"]] = ca.SX(self.motion.heading)
        x = ca.vertcat(*xs)
        us = [uc[i] for i in range(sysm.nu)]
        for j, n in enumerate(self.free):
            us[sysm.index_u[n]] = y[len(UNKNOWN_STATES) + j]
        u = ca.vertcat(*us)
        fy = ca.Function("fy", [sysm.x_sym, sysm.u_sym, sysm.p_sym], [sysm.f_expr, sysm.y_expr])
        f, out = fy(x, u, p)
        rows = [f[sysm.index_x[n]] for n in UNKNOWN_STATES]
        rows += [out[sysm.index_y[k]] - zs[i] for i, k in enumerate(self.regulated)]
        R = ca.vertcat(*rows)  # unscaled [f; h - z*]
        raw = ca.Function("R", [y, zs, uc, p], [R])
        raw_jac = ca.Function("RJ", [y, zs, uc, p], [R, ca.densify(ca.jacobian(R, y))])
        return {"y": y, "zs": zs, "uc": uc, "p": p, "x": x, "u": u, "out": out, "R": R,
                "fast_f": FastCall(raw), "fast_fj": FastCall(raw_jac), "scaled": {}}  # fmt: skip

    def _scaled(self) -> dict:
        """Scaled CasADi expression and functions for this object's scales (built on demand)."""
        scaled = self._structure["scaled"]
        key = tuple(self.eq_scale.tolist())
        entry = scaled.get(key)
        if entry is None:
            if len(scaled) > 16:
                scaled.clear()
            y, zs, uc, p = self._y, self._zs, self._uc, self._p
            F = self._structure["R"] / ca.DM(self.eq_scale)
            fun = ca.Function("F", [y, zs, uc, p], [F], ["y", "zs", "uc", "p"], ["F"])
            entry = scaled[key] = {"F": F, "fun": fun}
        return entry

    @property
    def F_expr(self) -> ca.SX:
        """Scaled residual as a CasADi SX expression of the symbols ``y, zs, uc, p``."""
        return self._scaled()["F"]

    @property
    def fun(self) -> ca.Function:
        """Scaled residual ``F(y, zs, uc, p)`` as a CasADi Function (built on first use)."""
        return self._scaled()["fun"]

    @property
    def fun_jac(self) -> ca.Function:
        """``(F, dF/dy)(y, zs, uc, p)``, scaled, as a CasADi Function (built on first use)."""
        entry = self._scaled()
        if "fun_jac" not in entry:
            y, F = self._y, entry["F"]
            entry["fun_jac"] = ca.Function("FJ", [y, self._zs, self._uc, self._p],
                                           [F, ca.densify(ca.jacobian(F, y))])  # fmt: skip
        return entry["fun_jac"]

    # -- numeric -----------------------------------------------------------------------------
    def residual(self, y, zs=None, uc=None, p=None) -> np.ndarray:
        """Scaled residual at ``y`` (set points, given controls and parameters by default)."""
        return self._fast_raw_f(y, self._z(zs), self._u(uc), self._pp(p))[0] / self.eq_scale

    def residual_jacobian(self, y, zs=None, uc=None, p=None) -> tuple[np.ndarray, np.ndarray]:
        """Scaled residual and its exact Jacobian with respect to ``y``."""
        R, J = self._fast_raw_fj(y, self._z(zs), self._u(uc), self._pp(p))
        return R / self.eq_scale, J / self.eq_scale[:, None]

    def _z(self, zs):
        return self.setpoints if zs is None else zs

    def _u(self, uc):
        return self.u_given if uc is None else uc

    def _pp(self, p):
        return self.p if p is None else p

    def unpack(self, y, uc=None) -> tuple[np.ndarray, np.ndarray]:
        """Nine-state ``x`` and full control vector ``u`` of unknowns ``y``."""
        sysm = self.system
        x = np.zeros(sysm.nx)
        for i, n in enumerate(UNKNOWN_STATES):
            x[sysm.index_x[n]] = y[i]
        x[sysm.index_x["psi"]] = self.motion.heading
        u = np.array(self._u(uc), dtype=float).copy()
        for j, n in enumerate(self.free):
            u[sysm.index_u[n]] = y[len(UNKNOWN_STATES) + j]
        return x, u

    def pack(self, x, u) -> np.ndarray:
        """Unknowns ``y`` from a nine-state ``x`` and a control vector ``u``."""
        sysm = self.system
        vals = [x[sysm.index_x[n]] for n in UNKNOWN_STATES]
        vals += [u[sysm.index_u[n]] for n in self.free]
        return np.array(vals, dtype=float)

    def square_message(self) -> str | None:
        """None when the system is square, else what to add or drop (for the user)."""
        r, m = len(self.regulated), len(self.free)
        if r == m:
            return None
        reg = ", ".join(self.regulated) or "none"
        fre = ", ".join(self.free) or "none"
        base = (f"{r} regulated variable(s) ({reg}) but {m} free effector(s) ({fre}): the "
                "equilibrium F = [f; h - z*] = 0 needs as many free effectors as regulated "
                "variables")  # fmt: skip
        if r > m:
            drop = [k for k in ("beta", "n_y", "psi_dot", "phi", "gamma") if k in self.regulated]
            hint = f"drop {r - m} regulated variable(s)"
            if drop:
                hint += f" (e.g. {', '.join(drop[: r - m])})"
            hint += ", e.g. --regulate " + ",".join(
                [k for k in self.regulated if k not in drop[: r - m]][:m]
            )
            if self.unused:
                hint += f", or free {', '.join(self.unused)}"
        else:
            candidates = [k for k in ("beta", "phi", "psi_dot", "gamma", "alpha")
                          if k not in self.regulated]  # fmt: skip
            hint = (f"add {m - r} regulated variable(s) (e.g. {', '.join(candidates[: m - r])}) "
                    f"or hold {m - r} effector(s) with fixed=")  # fmt: skip
        return f"{base}; {hint}, or solve in optimization mode (method='ipopt')"


def equilibrium_function(
    model: CompiledModel,
    motion: SteadyMotion,
    free_controls: Sequence[str] | None = None,
    parameter: str | None = None,
    *,
    params: Mapping[str, float] | None = None,
    stuck: Mapping[str, float] | None = None,
    scaled: bool = True,
) -> tuple[ca.Function, tuple[str, ...], Equilibrium]:
    """``F(y, mu)`` of a steady motion as a CasADi Function, for continuation.

    Parameters
    ----------
    model
        Compiled model.
    motion
        The steady motion (its set points are the values of ``F`` at ``mu`` unused).
    free_controls
        Free effectors (default: all that are not stuck or held by the motion).
    parameter
        What the scalar ``mu`` replaces: a regulated variable (set point, e.g. ``"V"``), a
        model parameter (``"x_cg"``, ``"mass"``, ``"aileron.position"``, ``"altitude"``, ...),
        or a held effector of ``motion.fixed``. ``None``: ``F`` ignores ``mu``.
    params, stuck
        As for :class:`Equilibrium`.
    scaled
        Return the scaled residual (default) or the raw ``[f; h - z*]``.

    Returns
    -------
    (F, y_names, equilibrium)
        ``F`` is ``casadi.Function('F', [y, mu], [F])`` with ``y`` of length ``len(y_names)``
        and ``mu`` of length 1; ``equilibrium`` (:class:`Equilibrium`) maps ``y`` to states and
        controls (:meth:`Equilibrium.unpack`) and holds the scales.

    Raises
    ------
    InputError
        For an unknown parameter name.
    """
    eq = Equilibrium(model, motion, params=params, stuck=stuck, free=free_controls)
    # F bakes the values in (set points, controls, parameters, scales): the same values give
    # the same F, kept on the model so that a second continuation of it builds nothing
    key = (eq.regulated, eq.free, float(motion.heading), tuple(sorted(motion.fixed)), parameter,
           bool(scaled), *(tuple(np.asarray(v, float).tolist())
                           for v in (eq.setpoints, eq.u_given, eq.p, eq.eq_scale)))  # fmt: skip
    cache = model.__dict__.setdefault("_equilibrium_function_cache", {})
    if key in cache:
        return cache[key]
    if len(cache) > 32:
        cache.clear()
    cache[key] = out = _equilibrium_function(eq, motion, parameter, scaled)
    return out


def _equilibrium_function(eq: Equilibrium, motion: SteadyMotion, parameter, scaled):
    model = eq.model
    mu = ca.SX.sym("mu", 1)
    zs = ca.DM(eq.setpoints)
    uc = ca.DM(eq.u_given)
    p = ca.DM(eq.p)
    zs, uc, p = ca.SX(zs), ca.SX(uc), ca.SX(p)
    sysm = model.steady
    if parameter is not None:
        key = parameter
        try:
            key = canonical(parameter)
        except InputError:
            key = parameter
        if key in eq.regulated:
            zs[eq.regulated.index(key)] = mu
        elif parameter in motion.fixed:
            uc[sysm.index_u[parameter]] = mu
        elif parameter in sysm.index_p:
            p[sysm.index_p[parameter]] = mu
        else:
            raise unknown_parameter(parameter, eq.regulated, sysm.params)
    F = eq.fun(eq._y, zs, uc, p)
    if not scaled:
        F = F * ca.DM(eq.eq_scale)
    return ca.Function("F", [eq._y, mu], [F], ["y", "mu"], ["F"]), eq.y_names, eq


def cached_problem(model: CompiledModel, F: ca.Function, build: Callable[[], Any]) -> Any:
    """The continuation problem of ``F`` built once per model (``build()`` on a miss).

    :func:`equilibrium_function` returns the same ``F`` object for the same motion, values
    and parameter, so a second continuation of the same trims reuses the problem with all its
    compiled derivatives and extended systems (fold, Hopf, branch point). Its evaluation
    counters are reset on reuse, so each branch reports its own counts.

    Parameters
    ----------
    model
        The compiled model the cache is kept on.
    F
        The function of :func:`equilibrium_function` (the cache key, by identity).
    build
        Called without arguments on a miss; returns the problem object.

    Returns
    -------
    The cached or new problem object.
    """
    cache = model.__dict__.setdefault("_continuation_problem_cache", {})
    hit = cache.get(id(F))
    if hit is not None and hit[0] is F:
        problem = hit[1]
        for counter in ("nfev", "njev", "nd2ev", "nd3ev"):
            if hasattr(problem, counter):
                setattr(problem, counter, 0)
        return problem
    if len(cache) > 32:
        cache.clear()
    problem = build()
    cache[id(F)] = (F, problem)  # F kept alive: its id stays unique
    return problem


def guess_states(eq: Equilibrium, alpha: float) -> np.ndarray:
    """Unknowns ``y`` of a first guess at angle of attack ``alpha`` from the set points.

    Uses the regulated ``V, gamma, beta, phi, psi_dot`` (or their level-flight values), the
    kinematic turn relations ``p = -psi_dot sin(theta)``, ``q = psi_dot sin(phi) cos(theta)``,
    ``r = psi_dot cos(phi) cos(theta)`` and the rate-of-climb relation for ``theta``.
    """
    reg = eq.motion.regulate
    g = eq.g
    V = reg.get("V", eq.v_ref)
    alpha = reg.get("alpha", alpha)
    beta = reg.get("beta", 0.0)
    gamma = reg.get("gamma", 0.0)
    if "climb_rate" in reg and "gamma" not in reg:
        gamma = math.asin(max(-0.99, min(0.99, reg["climb_rate"] / V)))
    if "phi" in reg:
        phi = reg["phi"]
        psi_dot = reg.get("psi_dot", g * math.tan(phi) / V)
    else:
        psi_dot = reg.get("psi_dot", 0.0)
        phi = math.atan(psi_dot * V / g)
    a = math.cos(alpha) * math.cos(beta)
    b = math.sin(phi) * math.sin(beta) + math.cos(phi) * math.sin(alpha) * math.cos(beta)
    sg = math.sin(gamma)
    den = a * a - sg * sg
    if "theta" in reg:
        theta = reg["theta"]
    elif den > 1e-6:
        theta = math.atan((a * b + sg * math.sqrt(max(den + b * b, 0.0))) / den)
    else:
        theta = alpha + gamma
    p = -psi_dot * math.sin(theta)
    q = psi_dot * math.sin(phi) * math.cos(theta)
    r = psi_dot * math.cos(phi) * math.cos(theta)
    u = V * math.cos(alpha) * math.cos(beta)
    v = V * math.sin(beta)
    w = V * math.sin(alpha) * math.cos(beta)
    vals = [phi, theta, p, q, r, u, v, w]
    eng = engine_controls(eq.model)
    for n in eq.free:
        e = eq.model.spec.effectors[eq.model.controls.index(n)]
        if n in eng:
            vals.append(e.min + 0.2 * (e.max - e.min))
        else:
            vals.append(min(max(0.0, e.min), e.max))
    return np.array(vals, dtype=float)


__all__ = [
    "EQUATION_NAMES",
    "KINDS",
    "UNKNOWN_STATES",
    "Equilibrium",
    "cached_problem",
    "engine_controls",
    "equilibrium_function",
    "guess_states",
    "stuck_overrides",
]
