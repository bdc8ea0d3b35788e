"""Trim: solve the equilibrium ``F = [f; h - z*] = 0`` of a steady motion.

Two methods share :func:`trim`:

* ``method="newton"`` (default) - Newton's method with the exact Jacobian (CasADi) on the
  scaled square system, globalized by a backtracking line search on ``|F|^2`` with a
  Levenberg-Marquardt fallback when the Newton direction fails; several first guesses in
  angle of attack are tried until one converges. Effector limits are not imposed: they are
  checked and reported.
* ``method="ipopt"`` - CasADi + IPOPT: minimum control effort (or minimum deviation from a
  reference) subject to ``F = 0`` and the effector limits. It handles over-actuated motions
  (more free effectors than regulated variables) and, with fewer free effectors than
  regulated variables, holds ``f = 0`` and minimises the scaled regulated errors.

The result (:class:`TrimResult`) says whether it converged and why, with the scaled residual,
the iterations, state, controls, outputs, effectors at or beyond their limits and the
eigenvalues of the linearization.
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from upsetlab._threads import single_blas_thread
from upsetlab.analysis.equilibrium import (
    UNKNOWN_STATES,
    Equilibrium,
    engine_controls,
    guess_states,
)
from upsetlab.analysis.motions import SteadyMotion
from upsetlab.errors import InputError
from upsetlab.model.atmosphere import check_altitude
from upsetlab.model.compiled import CompiledModel
from upsetlab.stability import is_stable

#: Default options (``options=`` overrides any of them).
DEFAULT_OPTIONS: dict[str, Any] = {
    "tol": 1e-10,  # scaled residual 2-norm for convergence
    "max_iter": 60,  # Newton iterations per start
    "max_step": 0.5,  # largest Newton step in scaled unknowns (rad, V, control range)
    "alpha_guesses": (0.05, 0.1, 0.15, 0.0, 0.2, 0.3, -0.05, 0.4),  # rad, tried in turn
    "objective": "effort",  # ipopt: "effort" (controls toward 0) or "deviation" (toward ref)
    "reference": None,  # ipopt "deviation": reference controls by name
    "respect_limits": True,  # ipopt: effector limits as bounds
    "ipopt_print_level": 0,
    "limit_tol": 1e-9,  # fraction of an effector's range counted as "at" a limit
}


@dataclass
class TrimResult:
    """The outcome of a trim.

    Attributes
    ----------
    converged
        True when the equations hold to the tolerance (scaled residual below ``tol``).
    message
        Why the computation stopped (and warnings: limits exceeded, unstable, ...).
    method
        ``"newton"`` or ``"ipopt"``.
    residual
        Scaled residual 2-norm at the returned point.
    residuals
        Scaled residual by equation name.
    iterations
        Iterations of the successful (or best) start; ``nfev`` counts residual evaluations.
    state, controls, outputs
        Nine states, all effector positions (stuck ones at their stuck position) and every
        output of the steady system, by name (angles rad).
    regulated
        ``name -> (set point, achieved)``.
    limits
        One entry per effector at or beyond a limit: ``{effector, value, min, max, status}``.
    within_limits
        False when some effector is beyond its limits (the trim is then not flyable).
    eigenvalues
        Eigenvalues of ``A`` without the heading (``psi`` is ignorable; its zero eigenvalue
        is left out), sorted by real part.
    stable
        No eigenvalue unstable, by the one convention of :mod:`upsetlab.stability`
        (``Re > 1e-9 max(1, spectral radius)``; neutral modes admitted).
    free, held, stuck
        Effector names by role.
    x, u, p
        Vectors of the steady system (``point`` returns them as a tuple).
    """

    converged: bool
    message: str
    method: str
    residual: float
    residuals: dict[str, float]
    iterations: int
    nfev: int
    state: dict[str, float]
    controls: dict[str, float]
    outputs: dict[str, float]
    regulated: dict[str, tuple[float, float]]
    limits: list[dict[str, Any]]
    within_limits: bool
    eigenvalues: np.ndarray
    stable: bool
    free: tuple[str, ...]
    held: tuple[str, ...]
    stuck: tuple[str, ...]
    x: np.ndarray
    u: np.ndarray
    p: np.ndarray
    y: np.ndarray
    motion: SteadyMotion
    model_name: str
    wall_seconds: float = 0.0
    regulated_met: bool = True
    model: CompiledModel | None = field(default=None, repr=False)
    equilibrium: Equilibrium | None = field(default=None, repr=False)

    @property
    def success(self) -> bool:
        """Alias of :attr:`converged` (SciPy style): ``status >= 0``."""
        return self.converged

    @property
    def status(self) -> int:
        """SciPy-style code: 0 trimmed within limits, 1 trimmed but an effector beyond its
        limits (the equations hold; not flyable), -1 not converged."""
        if not self.converged:
            return -1
        return 0 if self.within_limits else 1

    @property
    def point(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(x, u, p)`` of the steady system (for linearization and continuation)."""
        return self.x.copy(), self.u.copy(), self.p.copy()

    def linearize(self, outputs: Sequence[str] | None = None, *, reduced: bool = False):
        """:func:`upsetlab.analysis.linear.linearize` at this trim.

        ``reduced=True`` removes the ignorable heading ``psi`` (allowed when ``psi`` is not an
        output), which is the state set of the trim equations.
        """
        from upsetlab.analysis.linear import linearize

        if self.model is None:
            raise InputError("linearize: this result has no model attached")
        lin = linearize(self.model, self.x, self.u, self.p, outputs=outputs)
        return lin.without_states(["psi"]) if reduced else lin

    def regulator_system(self):
        """The linearization ``(A, B, C, D)`` of the trim equations themselves.

        States without ``psi``, inputs the free effectors, outputs the regulated variables:
        ``[[A, B], [C, D]]`` is the Jacobian ``J`` of ``F`` (paper eq. 4) before scaling, so
        its transmission zeros, PBH tests and ranks diagnose a singular trim (Theorem 2.3).
        """
        return self.linearize(outputs=list(self.regulated), reduced=True).select(
            inputs=list(self.free)
        )

    def sim_state(self) -> np.ndarray:
        """Simulation state at this trim (``h`` = altitude, engines/actuators in equilibrium)."""
        if self.model is None:
            raise InputError("sim_state: this result has no model attached")
        return sim_state_at(self.model, self.x, self.u, self.p)

    def to_dict(self) -> dict[str, Any]:
        """JSON-serialisable data (angles rad, effector positions in the model's units)."""
        ev = [[float(e.real), float(e.imag)] for e in self.eigenvalues]
        return {
            "model": self.model_name,
            "motion": self.motion.to_dict(),
            "method": self.method,
            "status": self.status,
            "success": bool(self.converged),
            "converged": bool(self.converged),
            "message": self.message,
            "residual": float(self.residual),
            "residuals": {k: float(v) for k, v in self.residuals.items()},
            "iterations": int(self.iterations),
            "nfev": int(self.nfev),
            "state": {k: float(v) for k, v in self.state.items()},
            "controls": {k: float(v) for k, v in self.controls.items()},
            "outputs": {k: float(v) for k, v in self.outputs.items()},
            "regulated": {
                k: {"setpoint": float(a), "value": float(b)} for k, (a, b) in self.regulated.items()
            },  # fmt: skip
            "regulated_met": bool(self.regulated_met),
            "free": list(self.free),
            "held": list(self.held),
            "stuck": list(self.stuck),
            "limits": self.limits,
            "within_limits": bool(self.within_limits),
            "eigenvalues": ev,
            "stable": bool(self.stable),
            "wall_seconds": float(self.wall_seconds),
        }

    def summary(self) -> str:
        """A few lines for people (angles in degrees)."""
        d = math.degrees
        s, o = self.state, self.outputs
        lines = [
            f"{self.model_name}: {self.motion!r} -> "
            f"{'converged' if self.converged else 'NOT converged'} ({self.message})",
            f"  V {o['V']:.6g} ft/s  alpha {d(o['alpha']):.5g} deg  beta {d(o['beta']):.5g} deg"
            f"  gamma {d(o['gamma']):.5g} deg  phi {d(s['phi']):.5g} deg"
            f"  theta {d(s['theta']):.5g} deg  psi_dot {o['psi_dot']:.5g} rad/s",
            "  controls: " + ", ".join(
                f"{k} {self._fmt_control(k, v)}" for k, v in self.controls.items()),
            f"  scaled residual {self.residual:.2e}, {self.iterations} iterations, "
            f"{'stable' if self.stable else 'unstable'}",
        ]  # fmt: skip
        return "\n".join(lines)

    def _fmt_control(self, name: str, v: float) -> str:
        unit = "angle"
        if self.model is not None:
            unit = self.model.spec.effectors[self.model.controls.index(name)].unit
        return f"{math.degrees(v):.5g} deg" if unit == "angle" else f"{v:.6g}"


def sim_state_at(model: CompiledModel, x, u, p) -> np.ndarray:
    """Simulation state for a steady point: ``h`` = altitude, auxiliary states in equilibrium.

    The engine and actuator states start from
    :meth:`~upsetlab.model.equations.AircraftEquations.equilibrium_aux` and are refined by
    Newton on their own equations with the simulation parameters (so stuck or degraded
    effectors and engines are in equilibrium too).

    Parameters
    ----------
    model
        The compiled model.
    x, u, p
        State, control and parameter vectors of the steady system.
    """
    st, sm = model.steady, model.sim
    xs = np.zeros(sm.nx)
    for n in st.states:
        xs[sm.index_x[n]] = x[st.index_x[n]]
    xs[sm.index_x["h"]] = p[st.index_p["altitude"]]
    u_named = dict(zip(model.controls, np.asarray(u, dtype=float).tolist(), strict=True))
    for k, v in model.equations.equilibrium_aux(u_named).items():
        xs[sm.index_x[k]] = v
    ps = sm.param_vector({n: p[st.index_p[n]] for n in sm.params})
    aux = [sm.index_x[k] for k in model.equations.aux_states]
    if aux:
        why = "no convergence in 20 Newton iterations"
        # converged when the auxiliary derivatives vanish to rounding of their start values
        tol = 1e-10 * max(1.0, float(np.max(np.abs(xs[aux]))))
        for _ in range(20):
            f, A, _B = sm.jacobians(xs, u, ps)
            fa = f[aux]
            if np.max(np.abs(fa)) < 1e-13:
                break
            try:
                dx = np.linalg.solve(A[np.ix_(aux, aux)], -fa)
            except np.linalg.LinAlgError:
                why = "singular Jacobian of the engine/actuator equations"
                break
            xs[aux] += dx
        fa = sm.jacobians(xs, u, ps)[0][aux]
        if not np.all(np.isfinite(fa)) or float(np.max(np.abs(fa))) > tol:
            from upsetlab.errors import ConvergenceError

            names = [model.equations.aux_states[i] for i in np.argsort(-np.abs(fa))[:3]]
            raise ConvergenceError(
                f"sim_state_at: the engine/actuator states ({', '.join(names)}) have no "
                f"equilibrium at these commands ({why}; largest derivative "
                f"{float(np.max(np.abs(fa))):.3g}, expected <= {tol:.1g})"
            )
    return xs


def sim_params_at(model: CompiledModel, p) -> np.ndarray:
    """The simulation parameter vector matching a steady parameter vector."""
    st, sm = model.steady, model.sim
    return sm.param_vector({n: p[st.index_p[n]] for n in sm.params})


# -- the front function -------------------------------------------------------------------------
@single_blas_thread()  # small dense work: BLAS threads only slow it down
def trim(
    model: CompiledModel,
    motion: SteadyMotion,
    *,
    method: str = "newton",
    params: Mapping[str, float] | None = None,
    stuck: Mapping[str, float] | None = None,
    initial_guess: Any = None,
    options: Mapping[str, Any] | None = None,
) -> TrimResult:
    """Trim ``model`` to a steady ``motion``.

    Parameters
    ----------
    model
        Compiled model (:func:`upsetlab.catalog.load_model`).
    motion
        A :class:`~upsetlab.analysis.motions.SteadyMotion` (``level``, ``climb``, ``turn``,
        ``sideslip`` or general).
    method
        ``"newton"`` (square systems, limits reported but not imposed) or ``"ipopt"``
        (limits as bounds; over- and under-actuated motions).
    params
        Model parameter overrides (``mass``, ``x_cg``, ``<effector>.effectiveness``,
        ``<engine>.factor`` = 0 for an engine out, ...).
    stuck
        Effectors stuck at positions, e.g. ``{"aileron": math.radians(5)}``.
    initial_guess
        A :class:`TrimResult`, a mapping of state and control names (``alpha``, ``V`` ...
        are accepted as well as the nine states), or a vector of unknowns ``y``.
    options
        Overrides of :data:`DEFAULT_OPTIONS`.

    Returns
    -------
    TrimResult
        Converged or not, with the reason and the best point found.

    Raises
    ------
    InputError
        For unknown names, effector positions beyond the limits, or a non-square regulated set
        with ``method="newton"`` (the message says what to add or drop).
    """
    t0 = time.perf_counter()
    opts = dict(DEFAULT_OPTIONS)
    unknown = set(options or {}) - set(opts)
    if unknown:
        raise InputError(f"options: {sorted(unknown)[0]!r} is unknown (known: {', '.join(opts)})")
    opts.update(options or {})
    if not isinstance(motion, SteadyMotion):
        raise InputError(f"motion: {motion!r} is not a SteadyMotion (use level(), turn(), ...)")
    eq = Equilibrium(model, motion, params=params, stuck=stuck)
    check_altitude(motion.altitude, model.spec.atmosphere.model, "altitude of the trim")
    if method == "newton":
        msg = eq.square_message()
        if msg:
            raise InputError(f"trim: {msg}")
        res = _solve_newton(eq, initial_guess, opts)
    elif method == "ipopt":
        res = _solve_ipopt(eq, initial_guess, opts)
    else:
        raise InputError(f"method: {method!r} is unknown (expected 'newton' or 'ipopt')")
    res.wall_seconds = time.perf_counter() - t0
    return res


# -- guesses ------------------------------------------------------------------------------------
def _guesses(eq: Equilibrium, initial_guess: Any, opts: Mapping[str, Any]) -> list[np.ndarray]:
    out = []
    if initial_guess is not None:
        out.append(_guess_from(eq, initial_guess))
    for a in opts["alpha_guesses"]:
        out.append(guess_states(eq, float(a)))
    return out


def _guess_from(eq: Equilibrium, g: Any) -> np.ndarray:
    sysm = eq.system
    if isinstance(g, TrimResult):
        return eq.pack(g.x, g.u)
    if isinstance(g, Mapping):
        vals = dict(g)
        base = guess_states(eq, float(vals.get("alpha", 0.05)))
        x, u = eq.unpack(base)
        if any(k in vals for k in ("V", "alpha", "beta")):
            V = float(vals.pop("V", np.linalg.norm(x[[sysm.index_x[k] for k in "uvw"]])))
            a = float(vals.pop("alpha", math.atan2(x[sysm.index_x["w"]], x[sysm.index_x["u"]])))
            b = float(vals.pop("beta", 0.0))
            x[sysm.index_x["u"]] = V * math.cos(a) * math.cos(b)
            x[sysm.index_x["v"]] = V * math.sin(b)
            x[sysm.index_x["w"]] = V * math.sin(a) * math.cos(b)
        for k, v in vals.items():
            if k in sysm.index_x:
                x[sysm.index_x[k]] = float(v)
            elif k in sysm.index_u:
                u[sysm.index_u[k]] = float(v)
            else:
                raise InputError(
                    f"initial_guess: {k!r} is neither a state nor an effector (expected one of "
                    f"{', '.join(sysm.states)}, V, alpha, beta or {', '.join(sysm.controls)})"
                )
        return eq.pack(x, u)
    y = np.asarray(g, dtype=float).ravel()
    if y.size != eq.n_y:
        raise InputError(
            f"initial_guess: {y.size} values given, expected {eq.n_y} ({', '.join(eq.y_names)})"
        )
    return y


# -- Newton ----------------------------------------------------------------------------------------
@dataclass
class _NewtonRun:
    y: np.ndarray
    norm: float
    iterations: int
    nfev: int
    converged: bool
    reason: str


def _newton(eq: Equilibrium, y0: np.ndarray, opts: Mapping[str, Any]) -> _NewtonRun:
    tol, max_iter, max_step = opts["tol"], opts["max_iter"], opts["max_step"]
    D = eq.y_scale
    y = y0.copy()
    F, J = eq.residual_jacobian(y)
    nfev = 1
    if not np.all(np.isfinite(F)):
        return _NewtonRun(y, math.inf, 0, nfev, False, "residual not finite at the first guess")
    norm = float(np.linalg.norm(F))
    lam = 1e-3
    stall = 0
    for it in range(1, max_iter + 1):
        if norm < tol:
            return _NewtonRun(y, norm, it - 1, nfev, True, "scaled residual below tolerance")
        if not np.all(np.isfinite(J)):
            return _NewtonRun(y, norm, it, nfev, False, "Jacobian not finite")
        Js = J * D  # columns scaled: unknowns in natural units of one
        step = None
        try:
            s = np.linalg.solve(Js, -F)
            if np.all(np.isfinite(s)) and np.linalg.norm(Js @ s + F) <= 1e-6 * (norm + 1e-300):
                step = s
        except np.linalg.LinAlgError:
            step = None
        accepted = False
        if step is not None:
            smax = float(np.max(np.abs(step)))
            if smax > max_step:
                step = step * (max_step / smax)
            t = 1.0
            while t >= 1e-4:
                yt = y + t * D * step
                Ft = eq.residual(yt)
                nfev += 1
                nt = float(np.linalg.norm(Ft))
                if np.isfinite(nt) and nt <= (1.0 - 1e-4 * t) * norm:
                    accepted = True
                    break
                t *= 0.5
        if not accepted:  # Levenberg-Marquardt on the scaled unknowns
            g = Js.T @ F
            H = Js.T @ Js
            for _ in range(12):
                try:
                    s = np.linalg.solve(H + lam * np.diag(np.diag(H) + 1e-12), -g)
                except np.linalg.LinAlgError:
                    lam *= 10.0
                    continue
                smax = float(np.max(np.abs(s)))
                if smax > max_step:
                    s *= max_step / smax
                yt = y + D * s
                Ft = eq.residual(yt)
                nfev += 1
                nt = float(np.linalg.norm(Ft))
                if np.isfinite(nt) and nt < norm:
                    accepted = True
                    lam = max(lam / 10.0, 1e-9)
                    break
                lam *= 10.0
        if not accepted:
            return _NewtonRun(y, norm, it, nfev, False,
                              "no descent direction: the residual has a local minimum here "
                              "(the motion may be beyond what the aircraft can fly)")  # fmt: skip
        progress = (norm - nt) / norm
        y, norm = yt, nt
        F, J = eq.residual_jacobian(y)
        nfev += 1
        stall = stall + 1 if progress < 1e-3 else 0
        if stall >= 8:
            return _NewtonRun(
                y,
                norm,
                it,
                nfev,
                False,
                "stalled: the residual stopped decreasing (no trim near here)",
            )
    if norm < tol:
        return _NewtonRun(y, norm, max_iter, nfev, True, "scaled residual below tolerance")
    return _NewtonRun(y, norm, max_iter, nfev, False, f"no convergence in {max_iter} iterations")


def _plausible(eq: Equilibrium, y: np.ndarray) -> bool:
    """A trim with the airflow from ahead and |theta| < 90 deg (not a spurious root)."""
    i_u = UNKNOWN_STATES.index("u")
    return bool(y[i_u] > 0.0 and abs(y[1]) < 0.5 * math.pi and abs(y[0]) < math.pi)


def _solve_newton(eq: Equilibrium, initial_guess: Any, opts: Mapping[str, Any]) -> TrimResult:
    best: _NewtonRun | None = None
    total_fev = 0
    for y0 in _guesses(eq, initial_guess, opts):
        run = _newton(eq, y0, opts)
        total_fev += run.nfev
        if run.converged and not _plausible(eq, run.y):
            run.converged = False
            run.reason = "converged to an implausible point (flow from behind or |theta| > 90 deg)"
        if (
            best is None
            or (run.converged and not best.converged)
            or (run.converged == best.converged and run.norm < best.norm)
        ):
            best = run
        if run.converged:
            break
    assert best is not None
    reason = best.reason
    if not best.converged:
        reason = (
            f"{reason}; best scaled residual {best.norm:.3g} after trying "
            f"{len(opts['alpha_guesses']) + (initial_guess is not None)} first guesses"
        )
    return _result(eq, best.y, "newton", best.converged, reason, best.iterations, total_fev, opts)


# -- IPOPT ----------------------------------------------------------------------------------------
def _solve_ipopt(eq: Equilibrium, initial_guess: Any, opts: Mapping[str, Any]) -> TrimResult:
    model = eq.model
    r, m = len(eq.regulated), len(eq.free)
    y = eq._y
    F = eq.F_expr
    n8 = len(UNKNOWN_STATES)
    uref = ca.SX.sym("uref", m)
    zs, uc, p = eq._zs, eq._uc, eq._p
    ranges = np.array([eq.y_scale[n8 + j] for j in range(m)])
    du = (y[n8:] - uref) / ca.DM(ranges) if m else ca.SX(0)
    effort = ca.sumsqr(du) if m else ca.SX(0)
    if r <= m:
        g = F
        obj = effort
    else:
        g = F[:n8]
        obj = 1e4 * ca.sumsqr(F[n8:]) + 1e-6 * effort
    nlp = {"x": y, "p": ca.vertcat(zs, uc, p, uref), "f": obj, "g": g}
    ipopt_opts = {
        "ipopt.print_level": int(opts["ipopt_print_level"]),
        "print_time": False,
        "ipopt.tol": 1e-12,
        "ipopt.constr_viol_tol": 1e-12,
        "ipopt.max_iter": 500,
        "ipopt.sb": "yes",
    }
    key = ("ipopt", r <= m)
    cache = eq.__dict__.setdefault("_solvers", {})
    if key not in cache:
        cache[key] = ca.nlpsol("trim", "ipopt", nlp, ipopt_opts)
    solver = cache[key]
    lbx = np.full(eq.n_y, -np.inf)
    ubx = np.full(eq.n_y, np.inf)
    lbx[1], ubx[1] = -0.5 * math.pi + 1e-3, 0.5 * math.pi - 1e-3  # theta
    lbx[UNKNOWN_STATES.index("u")] = 1e-3
    effs = model.spec.effectors
    if opts["respect_limits"]:
        for j, n in enumerate(eq.free):
            e = effs[model.controls.index(n)]
            lbx[n8 + j], ubx[n8 + j] = e.min, e.max
    if opts["objective"] == "effort":
        eng = engine_controls(model)
        ref = [effs[model.controls.index(n)].min if n in eng else
               min(max(0.0, effs[model.controls.index(n)].min), effs[model.controls.index(n)].max)
               for n in eq.free]  # fmt: skip
    elif opts["objective"] == "deviation":
        refmap = dict(opts["reference"] or {})
        bad = set(refmap) - set(eq.free)
        if bad:
            raise InputError(f"options reference: {sorted(bad)[0]!r} is not a free effector")
        base = guess_states(eq, 0.05)
        ref = [refmap.get(n, base[n8 + j]) for j, n in enumerate(eq.free)]
    else:
        raise InputError(f"options objective: {opts['objective']!r} is not 'effort' or "
                         "'deviation'")  # fmt: skip
    pval = np.concatenate([eq.setpoints, eq.u_given, eq.p, np.asarray(ref, dtype=float)])
    best = None
    iters = 0
    nfev = 0
    for y0 in _guesses(eq, initial_guess, opts)[:4]:
        y0 = np.clip(y0, lbx, ubx)
        sol = solver(x0=y0, p=pval, lbx=lbx, ubx=ubx, lbg=0.0, ubg=0.0)
        stats = solver.stats()
        iters += int(stats.get("iter_count", 0))
        ys = np.asarray(sol["x"]).ravel()
        Fv = eq.residual(ys)
        nfev += 1
        viol = float(np.linalg.norm(Fv if r <= m else Fv[:n8]))
        ok = bool(stats.get("success", False)) or viol < 1e-8
        cand = (ok and _plausible(eq, ys), -viol, ys, stats.get("return_status", ""))
        if best is None or cand[:2] > best[:2]:
            best = cand
        if cand[0] and viol < 1e-8:
            break
    assert best is not None
    ok, _, ys, status = best
    # polish the equations (minimum-norm Newton steps on the variables off their bounds)
    ys = _polish(eq, ys, lbx, ubx, r <= m, opts)
    Fv = eq.residual(ys)
    viol = float(np.linalg.norm(Fv if r <= m else Fv[:n8]))
    converged = bool(ok and viol < opts["tol"])
    reason = f"IPOPT: {status}"
    if r > m:
        reason += (f"; {r} regulated variables for {m} free effectors: f = 0 held, regulated "
                   "variables met in the least-squares sense")  # fmt: skip
    elif r < m:
        reason += f"; over-actuated ({m} free effectors for {r} regulated): minimum "
        reason += str(opts["objective"])
    if not converged:
        reason += f"; equations not met: scaled residual {viol:.3g}"
    res = _result(eq, ys, "ipopt", converged, reason, iters, nfev, opts)
    return res


def _polish(eq, y, lbx, ubx, with_regulated, opts) -> np.ndarray:
    n8 = len(UNKNOWN_STATES)
    rows = slice(None) if with_regulated else slice(0, n8)
    span = np.where(np.isfinite(ubx - lbx), ubx - lbx, 1.0)
    free_mask = (y - lbx > 1e-7 * span) & (ubx - y > 1e-7 * span)
    D = eq.y_scale
    for _ in range(8):
        F, J = eq.residual_jacobian(y)
        F, J = F[rows], J[rows]
        if np.linalg.norm(F) < 0.1 * opts["tol"]:
            break
        Js = (J * D)[:, free_mask]
        s, *_ = np.linalg.lstsq(Js, -F, rcond=None)
        yt = y.copy()
        yt[free_mask] += D[free_mask] * s
        if np.linalg.norm(eq.residual(yt)[rows]) < np.linalg.norm(F):
            y = yt
        else:
            break
    return y


# -- result assembly -----------------------------------------------------------------------------
def _result(eq: Equilibrium, y, method, converged, reason, iterations, nfev, opts) -> TrimResult:
    model, sysm = eq.model, eq.system
    x, u = eq.unpack(y)
    F = eq.residual(y)
    out = sysm.outputs_of(x, u, eq.p)
    _, A, _ = sysm.jacobians(x, u, eq.p)
    keep = [i for i, n in enumerate(sysm.states) if n != "psi"]
    ev = np.linalg.eigvals(A[np.ix_(keep, keep)])
    ev = ev[np.lexsort((ev.imag, ev.real))]
    stable = bool(is_stable(ev))  # the one convention: no eigenvalue unstable
    limits = []
    within = True
    for e in model.spec.effectors:
        v = float(u[sysm.index_u[e.name]])
        tol = opts["limit_tol"] * (e.max - e.min)
        status = None
        if v > e.max + tol:
            status, within = "beyond max", False
        elif v < e.min - tol:
            status, within = "beyond min", False
        elif v >= e.max - tol:
            status = "at max"
        elif v <= e.min + tol:
            status = "at min"
        if status:
            limits.append({"effector": e.name, "value": v, "min": e.min, "max": e.max,
                           "status": status, "stuck": e.name in eq.stuck})  # fmt: skip
    regulated = {k: (float(z), float(out[k])) for k, z in zip(eq.regulated, eq.setpoints,
                                                              strict=True)}  # fmt: skip
    n8 = len(UNKNOWN_STATES)
    reg_met = bool(np.linalg.norm(F[n8:]) < max(opts["tol"], 1e-9)) if len(F) > n8 else True
    notes = []
    if converged and not within:
        bad = [
            f"{d['effector']} {d['status']} ({d['value']:.4g} outside "
            f"[{d['min']:.4g}, {d['max']:.4g}])"
            for d in limits
            if "beyond" in d["status"]
        ]
        notes.append("the equations hold but " + "; ".join(bad) + ": not flyable")
    if converged and not stable:
        notes.append("unstable (eigenvalue with positive real part)")
    message = reason + ("; " + "; ".join(notes) if notes else "")
    return TrimResult(
        converged=bool(converged), message=message, method=method,
        residual=float(np.linalg.norm(F)),
        residuals=dict(zip(eq.equation_names, F.tolist(), strict=True)),
        iterations=int(iterations), nfev=int(nfev),
        state=dict(zip(sysm.states, x.tolist(), strict=True)),
        controls=dict(zip(sysm.controls, u.tolist(), strict=True)),
        outputs=out, regulated=regulated, limits=limits, within_limits=within,
        eigenvalues=ev, stable=stable, free=eq.free, held=eq.held, stuck=eq.stuck,
        x=x, u=u, p=eq.p.copy(), y=np.asarray(y, dtype=float), motion=eq.motion,
        model_name=model.name, regulated_met=reg_met, model=model, equilibrium=eq,
    )  # fmt: skip
