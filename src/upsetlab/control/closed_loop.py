"""The regulated aircraft as a model: controller + aircraft as one compiled system.

:func:`closed_loop` returns a :class:`ClosedLoopModel` whose ``steady`` and ``sim`` attributes
are :class:`~upsetlab.model.compiled.System` objects of the same kind as the aircraft's:

* states: the aircraft's states (nine steady states, or the simulation states with engine and
  actuator states) followed by the integrator states ``xi_<z>``;
* inputs ("controls"): the set points ``<z>_ref`` (the pilot's commands);
* parameters: the aircraft's (failure sizes, mass, cg, altitude...), so a continuation in a
  parameter runs on the closed loop as on the aircraft;
* outputs: the aircraft's outputs, the effector commands ``<effector>_cmd`` and the errors
  ``e_<z> = h(x) - z*``.

``f``, outputs and exact Jacobians are CasADi functions of ``(x, u, p)``, so
:func:`upsetlab.sim.simulate` (which needs ``.sim``, ``.controls``, ``.name``), the generic
continuation engine and linearization apply unchanged. In ``sim`` the commands go through the
aircraft's effector position and rate limits (clamps and rate-limited actuators of the
simulation system) and the integrators have back-calculation anti-windup
``xi' = e + (1/T_t) M^{-1} (sat(u) - u)``, ``M = du/dxi``, where ``sat(u)`` is the command the
effector can follow now: within its position limits and, for a rate-limited actuator, within
the band its rate limit lets the actuator state reach (:meth:`ClosedLoopModel._realizable`).
``steady`` is the smooth law without saturation (limit crossings are reported as events
instead), which is what the equilibrium and bifurcation analysis needs.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from upsetlab.analysis.equilibrium import UNKNOWN_STATES
from upsetlab.control.regulator import ScheduledRegulator
from upsetlab.errors import ConvergenceError, InputError
from upsetlab.model.compiled import CompiledModel, System
from upsetlab.model.equations import DISTURBANCES
from upsetlab.results import jsonable


def _numpy_equations(fn_f: ca.Function, fn_y: ca.Function, sysm_names) -> Any:
    """A ``System.batch`` backend for a system without a NumPy definition (CasADi map)."""
    states, controls, params, outputs = sysm_names
    cache: dict[int, tuple[ca.Function, ca.Function]] = {}

    def evaluate(xd, ud, pd):
        n = max(np.size(next(iter(xd.values()))), 1)
        X = np.array([np.broadcast_to(xd[k], (n,)) for k in states])
        U = np.array([np.broadcast_to(ud[k], (n,)) for k in controls]).reshape(len(controls), n)
        P = np.array([np.broadcast_to(pd[k], (n,)) for k in params])
        if n not in cache:
            cache[n] = (fn_f.map(n, "serial"), fn_y.map(n, "serial"))
        fm, ym = cache[n]
        F = np.asarray(fm(X, U, P))
        Y = np.asarray(ym(X, U, P))
        return ({k: F[i] for i, k in enumerate(states)}, {k: Y[i] for i, k in enumerate(outputs)})

    return evaluate


_BLOCK = 512  # points per call of a compiled map (one map serves every batch size)


def _compiled_batch(fy: ca.Function, X, U, P) -> tuple[np.ndarray, np.ndarray]:
    """``f`` and outputs at ``n`` points by a compiled map over blocks of :data:`_BLOCK`."""
    n = X.shape[1]
    F, Y = [], []
    m = fy.map(_BLOCK, "serial")
    for k in range(0, n, _BLOCK):
        j = min(n, k + _BLOCK)
        pad = _BLOCK - (j - k)
        blk = [np.pad(A[:, k:j], ((0, 0), (0, pad)), mode="edge") for A in (X, U, P)]
        fo, yo = m(*blk)
        F.append(np.asarray(fo)[:, : j - k])
        Y.append(np.asarray(yo)[:, : j - k])
    return np.hstack(F), np.hstack(Y)


def _split_equations(ac: System, law: ca.Function, sysm_names, fallback, fy=None,
                     owner=None) -> Any:  # fmt: skip
    """A faster ``System.batch`` backend: the law (commands, integrator rates, errors) by a
    CasADi map of its own small function (compiled to C when a compiler is there), the
    aircraft by its NumPy backend at the commands.

    The aircraft's part of the closed loop is ``f(x, u(x), p)`` and its outputs at the same
    point, so this is the closed loop's ``f`` and outputs (the aircraft's two backends agree
    to rounding); without a NumPy backend on the aircraft the CasADi map of the whole loop runs.
    """
    if ac.numpy_equations is None:
        return fallback
    states, controls, params, outputs = sysm_names
    cache: dict[int, ca.Function] = {}
    fast: dict[str, ca.Function] = {}
    nxa = ac.nx
    r = len(states) - nxa
    nd = sum(1 for k in ac.controls if k in DISTURBANCES)

    def evaluate(xd, ud, pd):
        n = max(np.size(next(iter(xd.values()))), 1)
        X = np.array([np.broadcast_to(xd[k], (n,)) for k in states])
        U = np.array([np.broadcast_to(ud[k], (n,)) for k in controls]).reshape(len(controls), n)
        P = np.array([np.broadcast_to(pd[k], (n,)) for k in params])
        if fy is not None and owner is not None and owner.compiled_outputs:
            if "fy" not in fast:  # the whole loop compiled to C (cached across processes)
                from upsetlab.sim.jit import compiled_function

                fast["fy"] = compiled_function(fy)[0]
            if fast["fy"] is not None:
                F, Y = _compiled_batch(fast["fy"], X, U, P)
                return ({k: F[i] for i, k in enumerate(states)},
                        {k: Y[i] for i, k in enumerate(outputs)})  # fmt: skip
        if n not in cache:
            if "law" not in fast:  # the law compiled to C (cached across processes)
                from upsetlab.sim.jit import compiled_function

                fast["law"] = compiled_function(law)[0] or law
            cache[n] = fast["law"].map(n, "serial")
        ucmd, xidot, err = (np.asarray(v).reshape(-1, n) for v in cache[n](X, U, P))
        xa = {k: xd[k] for k in states[:nxa]}
        ua = {k: ucmd[i] for i, k in enumerate(ac.controls)}
        der, out = ac.numpy_equations(xa, ua, {k: pd[k] for k in ac.params})
        der = dict(der)
        for j, k in enumerate(states[nxa:]):
            der[k] = xidot[j] if r else None
        out = dict(out)
        for i, k in enumerate(ac.controls[: len(ac.controls) - nd]):  # (not the disturbances)
            out[f"{k}_cmd"] = ucmd[i]
        for j, k in enumerate(outputs[len(outputs) - r :]):
            out[k] = err[j]
        return der, out

    return evaluate


class ClosedLoopModel:
    """A regulator closed around an aircraft (see the module docstring).

    Parameters
    ----------
    model
        The compiled aircraft (with the failure as parameters: the regulator's ``params``).
    regulator
        A :class:`~upsetlab.control.regulator.ScheduledRegulator` designed for it.
    """

    def __init__(self, model: CompiledModel, regulator: ScheduledRegulator) -> None:
        if tuple(model.controls) != tuple(regulator.controls):
            raise InputError(
                f"regulator: designed for effectors {list(regulator.controls)}, the model has "
                f"{list(model.controls)}"
            )
        self.aircraft = model
        self.regulator = regulator
        self.name = f"{model.name}+{regulator.method}"
        self._ndi = None
        if regulator.method == "ndi":
            from upsetlab.control.ndi import output_derivative

            self._ndi = output_derivative(model, regulator.regulated)
        self._sensed: dict[str, SensedClosedLoop] = {}
        self._sim_disturbed: System | None = None
        #: Outputs of simulation runs by the loop compiled to C (one more build per loop,
        #: worth it for sweeps; off: the law compiled, the aircraft by its NumPy backend)
        self.compiled_outputs = False
        self.steady = self._build(model.steady, steady=True)
        self.sim = self._build(model.sim, steady=False)

    # -- names -------------------------------------------------------------------------------
    @property
    def controls(self) -> tuple[str, ...]:
        return self.regulator.reference_names()

    @property
    def sim_disturbed(self) -> System:
        """The simulation closed loop with the wind and gusts as inputs (built on first use).

        Its inputs are the set points followed by
        :data:`~upsetlab.model.equations.DISTURBANCES`, passed through to the aircraft's
        ``sim_disturbed`` (air data from the air-relative velocity). The law feeds back the
        air-relative body velocity ``u_air, v_air, w_air`` (what air data measure: the design
        is about the air-relative trim), the attitude and the inertial rates, and regulates
        the outputs of the disturbed aircraft (``V`` air-relative, ``gamma`` and ``psi_dot``
        from the ground velocity and the Euler rates). In a uniform steady wind the loop then
        settles, relative to the air, where the calm loop settles (its transients differ at
        second order: ``gamma`` over the ground has the wind in its horizontal speed); with
        zero disturbances it gives ``sim``'s ``f``. :func:`upsetlab.sim.simulate` uses it for
        ``wind=``/``gusts=``.
        """
        if self._sim_disturbed is None:
            self._sim_disturbed = self._build(self.aircraft.sim_disturbed, steady=False,
                                              disturbed=True)  # fmt: skip
        return self._sim_disturbed

    @property
    def integrator_names(self) -> tuple[str, ...]:
        return tuple(f"xi_{k}" for k in self.regulator.regulated)

    # -- construction ------------------------------------------------------------------------
    def _law(self, ac: System, x, xi, zref, p, z):
        """Commands of the free effectors, symbolic."""
        reg = self.regulator
        st = self.aircraft.steady
        if reg.schedule_kind == "setpoint":
            w = zref[reg.regulated.index(reg.schedule_variable)]
        elif reg.schedule_variable in ac.index_p:
            w = p[ac.index_p[reg.schedule_variable]]
        else:  # altitude: a parameter of the steady system, a state of the simulation
            w = x[ac.index_x["h"]]
        sch = reg.symbolic_schedule(w)
        i8 = [ac.index_x[n] for n in UNKNOWN_STATES]
        x8 = ca.vertcat(*[x[i] for i in i8])
        xs8 = ca.vertcat(*[sch["x"][st.index_x[n]] for n in UNKNOWN_STATES])
        free = [st.index_u[n] for n in reg.free]
        us = ca.vertcat(*[sch["u"][i] for i in free])
        if reg.method == "lqi":
            return us + sch["Kx"] @ (x8 - xs8) + sch["Ki"] @ xi
        # NDI: one Newton step of the inversion of zdot(x, u) = nu from the scheduled control
        zdot_fn, L_fn = self._ndi
        x9 = ca.vertcat(*[x[ac.index_x[n]] if n in ac.index_x else 0.0 for n in st.states])
        p9 = self._steady_params(ac, p)
        u_full = ca.vertcat(*[sch["u"][i] for i in range(st.nu)])
        nu = -sch["Kx"] @ (z - zref) - sch["Ki"] @ xi
        zd = zdot_fn(x9, u_full, p9)
        L = L_fn(x9, u_full, p9)[:, free]
        return us + ca.solve(L, nu - zd)

    def _steady_params(self, ac: System, p):
        """The steady system's parameter vector from ``ac``'s (altitude from the state)."""
        st = self.aircraft.steady
        if ac is st:
            return p
        vals = []
        for n in st.params:
            if n == "altitude":
                vals.append(self._x_sym_h)
            elif n in ac.index_p:
                vals.append(p[ac.index_p[n]])
            else:
                vals.append(float(st.nominal[st.index_p[n]]))
        return ca.vertcat(*vals)

    def _build(self, ac: System, *, steady: bool, sensors: str | None = None,
               disturbed: bool = False) -> System:  # fmt: skip
        reg = self.regulator
        r = reg.r
        x = ca.SX.sym("x", ac.nx + r)
        n_in = r + (len(UNKNOWN_STATES) * (1 if sensors == "noise" else 2) if sensors else 0)
        nd = len(DISTURBANCES) if disturbed else 0
        zin = ca.SX.sym("zref", n_in + nd)
        zref = zin[:r]
        p = ca.SX.sym("p", ac.n_p)
        xa = x[: ac.nx]
        xi = x[ac.nx :]
        if not steady:
            self._x_sym_h = xa[ac.index_x["h"]]
        fy = ca.Function("fy", [ac.x_sym, ac.u_sym, ac.p_sym], [ac.f_expr, ac.y_expr])
        given = ca.DM(reg.u_given)
        free_idx = [ac.index_u[n] for n in reg.free]
        # what the law measures: the states, or (sensors) the fed-back states plus noise
        # inputs, taken from delayed-measurement inputs when the sensors have a delay
        xm = xa
        if sensors:
            k = len(UNKNOWN_STATES)
            noise = zin[r : r + k]
            rows = [xa[i] for i in range(ac.nx)]
            for j, n in enumerate(UNKNOWN_STATES):
                base = zin[r + k + j] if sensors == "delay" else rows[ac.index_x[n]]
                rows[ac.index_x[n]] = base + noise[j]
            xm = ca.vertcat(*rows)
        # the regulated outputs (V, gamma, psi_dot... depend on the states only): evaluate at
        # the given controls for the law's measurement, then at the commands
        n_eff = ac.nu - nd
        dist = [zin[n_in + j] for j in range(nd)]  # wind and gusts: passed to the aircraft
        u0 = ca.vertcat(*[given[i] for i in range(n_eff)], *dist)
        _, y0 = fy(xm, u0, p)
        z0 = ca.vertcat(*[y0[ac.index_y[k]] for k in reg.regulated])
        xl = xm
        if disturbed:  # the law feeds back the air-relative velocity (air data), as designed
            rows = [xm[i] for i in range(ac.nx)]
            for n in ("u", "v", "w"):
                rows[ac.index_x[n]] = y0[ac.index_y[f"{n}_air"]]
            xl = ca.vertcat(*rows)
        uf = self._law(ac, xl, xi, zref, p, z0)
        u_cmd = [given[i] for i in range(n_eff)]
        for j, i in enumerate(free_idx):
            u_cmd[i] = uf[j]
        u = ca.vertcat(*u_cmd, *dist)
        fa, ya = fy(xa, u, p)
        z = ca.vertcat(*[ya[ac.index_y[k]] for k in reg.regulated])
        e = z - zref
        em = z0 - zref if sensors else e  # the integrators integrate the measured error
        if steady:
            xidot = e
        else:
            sat, tts = self._realizable(ac, xa, uf)
            M = ca.jacobian(uf, xi)
            xidot = em + ca.solve(M, (sat - uf) / ca.DM(tts))
        f = ca.vertcat(fa, xidot)
        y = ca.vertcat(ya, u[:n_eff], e) if disturbed else ca.vertcat(ya, u, e)
        states = tuple(ac.states) + self.integrator_names
        outputs = (
            tuple(ac.outputs)
            + tuple(f"{n}_cmd" for n in ac.controls[:n_eff])
            + tuple(f"e_{k}" for k in reg.regulated)
        )
        prm = dict(reg.params)
        if steady:
            prm["altitude"] = reg.altitude
        nominal = ac.param_vector({k: v for k, v in prm.items() if k in ac.index_p})
        inputs = self.controls + (sensor_input_names(sensors) if sensors else ())
        inputs += DISTURBANCES if disturbed else ()
        fn_f = ca.Function("f", [x, zin, p], [f])
        fn_y = ca.Function("y", [x, zin, p], [y])
        names = (states, inputs, ac.params, outputs)
        return System(
            states=states, controls=inputs, params=ac.params, outputs=outputs,
            nominal=nominal, param_info=ac.param_info, x_sym=x, u_sym=zin, p_sym=p,
            f_expr=f, y_expr=y, steady=steady,
            numpy_equations=_split_equations(ac, ca.Function("law", [x, zin, p], [u, xidot, e]),
                                             names, _numpy_equations(fn_f, fn_y, names),
                                             ca.Function("fy", [x, zin, p], [f, y]), self),
        )  # fmt: skip

    def _realizable(self, ac: System, xa, uf) -> tuple[Any, list[float]]:
        """The commands the effectors can follow now, and the back-calculation time constants.

        ``"position"`` (``antiwindup["saturation"]``): the position limits, every effector
        with the time constant ``T_t = antiwindup["time_constant"]``. ``"rate"`` (the design's
        default): a first-order actuator ``a' = clamp((clamp(u) - a) / tau, -R, R)`` moves as
        under the command ``a + tau a'``, i.e. ``u`` clamped to ``[a - R tau, a + R tau]`` and
        to the position limits (a second-order one, rate command ``wn / (2 zeta) (u - a)``,
        likewise with ``2 zeta / wn`` for ``tau``), and the back-calculation of that effector
        acts with the actuator's own time constant ``tau``: the integrators are kept consistent
        with the command the surface can follow as fast as the surface itself moves (a slower
        reset lets them wind up through the rate-saturated swings of a loop crossing over near
        ``1 / tau``). Effectors without a rate-limited actuator state keep ``T_t``.
        """
        reg = self.regulator
        mode = reg.antiwindup.get("saturation", "position")
        tt = float(reg.antiwindup.get("time_constant", 1.0))
        eff = {e.name: e for e in self.aircraft.spec.effectors}
        out, tts = [], []
        for j, n in enumerate(reg.free):
            lo, hi = reg.limits.get(n, (-math.inf, math.inf))
            e = eff.get(n)
            key = f"{n}_actuator"
            t_j = tt
            if mode == "rate" and e is not None and e.rate_limit is not None and key in ac.index_x:
                a = xa[ac.index_x[key]]
                tau = float(e.time_constant if e.natural_frequency is None
                            else 2.0 * e.damping / e.natural_frequency)  # fmt: skip
                band = float(e.rate_limit) * tau
                lo = ca.fmax(lo, a - band)
                hi = ca.fmin(hi, a + band)
                t_j = tau
            out.append(ca.fmin(ca.fmax(uf[j], lo), hi))
            tts.append(t_j)
        return ca.vertcat(*out), tts

    # -- equilibria --------------------------------------------------------------------------
    def _reduced(self):
        """Indices of the closed-loop states without the ignorable heading."""
        s = self.steady
        return [i for i, n in enumerate(s.states) if n != "psi"]

    def equilibrium(
        self,
        references: Mapping[str, float] | None = None,
        params: Mapping[str, float] | None = None,
        guess: np.ndarray | None = None,
        *,
        tol: float = 1e-12,
        max_iter: int = 50,
    ) -> ClosedLoopEquilibrium:
        """The closed-loop equilibrium at set points ``references`` (Newton, exact Jacobian).

        The first guess (default) is the scheduled equilibrium ``x*(w)`` with zero
        integrators; the heading stays at the design heading (ignorable).

        Raises
        ------
        ConvergenceError
            If Newton does not converge.
        """
        s = self.steady
        reg = self.regulator
        zr = reg.reference_vector(references)
        p = s.param_vector(params)
        if guess is None:
            w = self._w(zr, p)
            x = np.concatenate([reg.scheduled(w)["x"], np.zeros(reg.r)])
        else:
            x = np.asarray(guess, dtype=float).copy()
        keep = self._reduced()
        scale = np.array([self._xscale(n) for n in s.states])[keep]
        it = 0
        for it in range(max_iter):  # noqa: B007 - the count is reported
            f, A, _ = s.jacobians(x, zr, p)
            fk = f[keep]
            Ak = A[np.ix_(keep, keep)]
            dx = np.linalg.lstsq(Ak, -fk, rcond=None)[0]
            step = np.max(np.abs(dx / scale))
            if step > 0.5:
                dx *= 0.5 / step
            x[keep] += dx
            if step < tol:
                break
        else:
            raise ConvergenceError(
                "closed-loop equilibrium: Newton did not converge at "
                f"{dict(zip(self.controls, zr.tolist(), strict=True))}"
            )
        return self._equilibrium_result(x, zr, p, it + 1)

    def _w(self, zr, p) -> float:
        reg = self.regulator
        if reg.schedule_kind == "setpoint":
            return float(zr[reg.regulated.index(reg.schedule_variable)])
        return float(p[self.steady.index_p[reg.schedule_variable]])

    def _xscale(self, n: str) -> float:
        if n.startswith("xi_"):
            return 1.0
        return {"u": 100.0, "v": 100.0, "w": 100.0}.get(n, 1.0)

    def jacobian(self, x, references=None, params=None) -> np.ndarray:
        """Closed-loop Jacobian ``A_cl`` without the heading (states x states)."""
        s = self.steady
        zr = (
            references
            if isinstance(references, np.ndarray)
            else self.regulator.reference_vector(references)
        )
        p = params if isinstance(params, np.ndarray) else s.param_vector(params)
        keep = self._reduced()
        return s.jacobians(x, zr, p)[1][np.ix_(keep, keep)]

    def _equilibrium_result(self, x, zr, p, iterations) -> ClosedLoopEquilibrium:
        s = self.steady
        reg = self.regulator
        keep = self._reduced()
        f, A, _ = s.jacobians(x, zr, p)
        Acl = A[np.ix_(keep, keep)]
        ev = np.linalg.eigvals(Acl)
        ev = ev[np.argsort(-ev.real, kind="stable")]
        y = s.output_vector(x, zr, p)
        out = dict(zip(s.outputs, y.tolist(), strict=True))
        cmds = {n: out[f"{n}_cmd"] for n in reg.free}
        within = all(reg.limits[n][0] - 1e-12 <= v <= reg.limits[n][1] + 1e-12
                     for n, v in cmds.items())  # fmt: skip
        return ClosedLoopEquilibrium(
            x=x.copy(), references=dict(zip(self.controls, zr.tolist(), strict=True)),
            p=p.copy(), eigenvalues=ev, stable=bool(np.all(ev.real < 0)), commands=cmds,
            within_limits=within, outputs=out, residual=float(np.max(np.abs(f[keep]))),
            iterations=iterations, states=s.states,
        )  # fmt: skip

    # -- simulation --------------------------------------------------------------------------
    def sim_state(self, eq: ClosedLoopEquilibrium, altitude: float | None = None) -> np.ndarray:
        """Simulation state (aircraft + integrators) at a closed-loop equilibrium."""
        from upsetlab.analysis.trim import sim_state_at

        st = self.aircraft.steady
        nst = st.nx
        xa = eq.x[:nst]
        u = self.aircraft.steady.vector(
            "u", {n: eq.outputs[f"{n}_cmd"] for n in self.aircraft.controls}
        )
        pa = eq.p.copy()
        if altitude is not None:
            pa[st.index_p["altitude"]] = altitude
        xs = sim_state_at(self.aircraft, xa, u, pa)
        return np.concatenate([xs, eq.x[nst:]])

    def with_sensors(self, delayed: bool = False) -> SensedClosedLoop:
        """The simulation closed loop with the law's measurements as inputs (built once).

        The law measures the eight fed-back states ``phi theta p q r u v w`` as
        ``x_meas = x + n`` (``delayed=False``) or ``x_meas = m + n`` (``delayed=True``), with
        the noise inputs ``noise_<s>`` and the delayed-measurement inputs ``meas_<s>``
        (:func:`sensor_input_names`) after the set points; the regulated outputs the law and
        its integrators use are computed from ``x_meas``. The aircraft itself flies the true
        states. With zero noise and ``meas = x`` it is the loop of :attr:`sim`.
        """
        kind = "delay" if delayed else "noise"
        if kind not in self._sensed:
            sysm = self._build(self.aircraft.sim, steady=False, sensors=kind)
            self._sensed[kind] = SensedClosedLoop(self, sysm, kind)
        return self._sensed[kind]

    def describe(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "steady_states": list(self.steady.states),
            "sim_states": list(self.sim.states),
            "controls": list(self.controls),
            "outputs": list(self.steady.outputs),
        }


def sensor_input_names(kind: str) -> tuple[str, ...]:
    """Inputs a sensed closed loop takes after its set points (``kind`` "noise" or "delay")."""
    names = tuple(f"noise_{n}" for n in UNKNOWN_STATES)
    if kind == "delay":
        names += tuple(f"meas_{n}" for n in UNKNOWN_STATES)
    return names


class SensedClosedLoop:
    """A closed loop whose law reads measured states (see :meth:`ClosedLoopModel.with_sensors`).

    It has ``sim``, ``controls`` (set points, then the sensor inputs), ``name``, ``aircraft``
    and ``regulator``, so :func:`upsetlab.sim.simulate` runs it (compiled RK4).
    """

    def __init__(self, loop: ClosedLoopModel, sysm: System, kind: str) -> None:
        self.loop = loop
        self.sim = sysm
        self.kind = kind
        self.aircraft = loop.aircraft
        self.regulator = loop.regulator
        self.name = f"{loop.name}+sensors"
        self._sim_disturbed: System | None = None

    @property
    def controls(self) -> tuple[str, ...]:
        return tuple(self.sim.controls)

    @property
    def sim_disturbed(self) -> System:
        """The sensed loop with the wind and gusts as further inputs (built on first use; see
        :attr:`ClosedLoopModel.sim_disturbed`). The measured states are ground-relative (plus
        noise, or the delayed measurements); the law subtracts the present wind and gusts
        from the measured velocity to get the air-relative velocity it feeds back."""
        if self._sim_disturbed is None:
            self._sim_disturbed = self.loop._build(self.aircraft.sim_disturbed, steady=False,
                                                   sensors=self.kind, disturbed=True)  # fmt: skip
        return self._sim_disturbed


@dataclass
class ClosedLoopEquilibrium:
    """An equilibrium of the closed loop: states, commands, eigenvalues of ``A_cl``."""

    x: np.ndarray
    references: dict[str, float]
    p: np.ndarray
    eigenvalues: np.ndarray
    stable: bool
    commands: dict[str, float]
    within_limits: bool
    outputs: dict[str, float]
    residual: float
    iterations: int
    states: tuple[str, ...] = field(default=(), repr=False)

    @property
    def state(self) -> dict[str, float]:
        return dict(zip(self.states, self.x.tolist(), strict=True))

    @property
    def success(self) -> bool:
        return self.residual < 1e-8

    def to_dict(self) -> dict[str, Any]:
        return jsonable({
            "references": self.references, "state": self.state, "commands": self.commands,
            "eigenvalues": [[float(e.real), float(e.imag)] for e in self.eigenvalues],
            "stable": self.stable, "within_limits": self.within_limits,
            "residual": self.residual, "iterations": self.iterations,
        })  # fmt: skip


def closed_loop(model: CompiledModel, regulator: ScheduledRegulator) -> ClosedLoopModel:
    """Close ``regulator`` around ``model`` (see :class:`ClosedLoopModel`).

    Parameters
    ----------
    model
        The compiled aircraft the regulator was designed for (with its failure applied).
    regulator
        A scheduled regulator from :func:`upsetlab.control.design_regulator`.

    Returns
    -------
    ClosedLoopModel
        A compiled system of the same kind as the aircraft's (``.steady``, ``.sim``), inputs
        the set points.
    """
    return ClosedLoopModel(model, regulator)
