"""Open-loop simulation of a compiled aircraft model.

Two integrators share one front function, :func:`simulate`:

* ``method="rk4"`` - fixed-step classical Runge-Kutta, compiled: the RK4 step is a CasADi
  function and whole chunks of steps run in one call (``mapaccum``), without Python in the loop;
* ``method="RK45" | "DOP853" | "LSODA" | "Radau" | "BDF"`` - adaptive, by
  :func:`scipy.integrate.solve_ivp` on the compiled right-hand side (exact Jacobian given to the
  implicit methods), with events located by root finding.

Effector commands are constants, functions of time, or tables ``(times, values)`` (linear,
held at the ends). Engine and actuator states start in equilibrium with the initial commands
unless given. A run stops at the end time, at ground contact (``h <= 0``) or at a user event.

Wind and gusts (``wind=``, ``gusts=``, see :mod:`upsetlab.sim.disturbances`) make the run use
the model's disturbed system (``CompiledModel.sim_disturbed``, built on first use): the air
data come from the air-relative velocity; the states stay ground-relative. The RK4 step holds
the disturbances at their values at the step's start (zero-order hold). Runs without them use
``model.sim`` exactly as before.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from upsetlab.errors import InputError, UpsetlabWarning
from upsetlab.model.aero.validity import describe_excursions, range_excursions, validity_box
from upsetlab.model.atmosphere import check_altitude
from upsetlab.model.compiled import CompiledModel, FastCall, System

ControlSpec = float | Callable[[Any], Any] | tuple[Sequence[float], Sequence[float]]
ADAPTIVE = ("RK45", "RK23", "DOP853", "LSODA", "Radau", "BDF")


@dataclass
class SimulationResult:
    """A simulated trajectory with named channels.

    Attributes
    ----------
    time
        Sample times, s.
    channels
        Name -> array: every state, every output (``V``, ``alpha``, ``beta``, ``gamma``, ...)
        and every effector command. The outputs are computed from the states on first use
        (one vectorized evaluation), so a run that only needs states does not pay for them.
    stop_reason
        Why the run ended (``"end time reached"``, ``"ground contact at t=..."``, ...); also
        ``message``.
    status
        0: end time reached; 1: stopped by ground contact or a user event; -1: the state
        became non-finite or the integrator failed. ``success`` is ``status >= 0``.
    integrator
        Which code ran the steps: ``{"path": "jit" | "vm", "reason": ...}`` (compiled C from
        the cache or built now, or the CasADi virtual machine and why).
    events
        Events met during the run: user events, ground contact, and ``validity:<input>:<side>``
        where an input of an identified aerodynamic model (alpha, beta, the non-dimensional
        rates, a surface) first leaves the model's identified range (these do not stop the
        run and do not change ``status``).
    warnings
        One line per flag (e.g. the run left the identified range); also issued as
        :class:`~upsetlab.errors.UpsetlabWarning`.
    """

    time: np.ndarray
    states: dict[str, np.ndarray]
    stop_reason: str
    method: str
    model: str
    wall_seconds: float = 0.0
    events: list[dict[str, Any]] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    outputs_fn: Any = field(default=None, repr=False)
    integrator: dict[str, str] = field(default_factory=dict)
    _channels: dict[str, np.ndarray] | None = field(default=None, repr=False)
    status: int = 0

    @property
    def success(self) -> bool:
        """The run ended normally (``status >= 0``)."""
        return self.status >= 0

    @property
    def message(self) -> str:
        """Why the run ended (the same as ``stop_reason``)."""
        return self.stop_reason

    @property
    def channels(self) -> dict[str, np.ndarray]:
        if self._channels is None:
            out = self.outputs_fn() if self.outputs_fn is not None else {}
            self._channels = {**out, **self.states}
        return self._channels

    def __getitem__(self, name: str) -> np.ndarray:
        return self.channels[name]

    @property
    def left_identified_range(self) -> bool:
        """True if the run left the identified range of the aerodynamic model."""
        return any(str(e.get("event", "")).startswith("validity:") for e in self.events)

    def final(self) -> dict[str, float]:
        """Last sample of every channel."""
        return {k: float(v[-1]) for k, v in self.channels.items()}

    def to_dict(self) -> dict[str, Any]:
        return {
            "model": self.model,
            "method": self.method,
            "status": self.status,
            "success": self.success,
            "message": self.stop_reason,
            "stop_reason": self.stop_reason,
            "events": self.events,
            "warnings": list(self.warnings),
            "left_identified_range": self.left_identified_range,
            "integrator": dict(self.integrator),
            "time": self.time.tolist(),
            "channels": {k: v.tolist() for k, v in self.channels.items()},
        }

    def to_dataframe(self):
        """Channels as a pandas DataFrame indexed by time."""
        import pandas as pd

        df = pd.DataFrame(self.channels, index=pd.Index(self.time, name="time"))
        return df

    def to_csv(self, path) -> None:
        self.to_dataframe().to_csv(path)

    def summary(self) -> dict[str, Any]:
        """Initial and final values of the main channels, and extremes."""
        keys = [k for k in ("V", "alpha", "beta", "theta", "phi", "psi", "h", "q", "n_z")
                if k in self.channels]  # fmt: skip
        return {
            "duration": float(self.time[-1] - self.time[0]),
            "samples": int(self.time.size),
            "stop_reason": self.stop_reason,
            "integrator": dict(self.integrator),
            "initial": {k: float(self.channels[k][0]) for k in keys},
            "final": {k: float(self.channels[k][-1]) for k in keys},
            "min": {k: float(np.min(self.channels[k])) for k in keys},
            "max": {k: float(np.max(self.channels[k])) for k in keys},
        }


def initial_state(
    model: CompiledModel,
    values: Mapping[str, float],
    controls: Mapping[str, float] | None = None,
    params: Mapping[str, float] | None = None,
) -> np.ndarray:
    """Simulation state vector from named values.

    Velocity may be given as body components ``u, v, w`` or as ``V`` with ``alpha`` and
    ``beta``; ``h`` (or ``altitude``) is altitude in ft. Engine and actuator states not given
    are set in equilibrium with ``controls``.

    Parameters
    ----------
    model
        A compiled model.
    values
        State values by name (``V``, ``alpha``, ``beta`` allowed for the velocity).
    controls
        Effector commands the engine and actuator states are in equilibrium with.
    params
        Parameter overrides by name.

    Raises
    ------
    InputError
        For an unknown name, or velocity given both ways.
    """
    sysm = model.sim
    vals = dict(values)
    if "altitude" in vals:
        vals["h"] = vals.pop("altitude")
    wind = {k: vals.pop(k) for k in ("V", "alpha", "beta") if k in vals}
    if wind:
        if any(k in vals for k in ("u", "v", "w")):
            raise InputError("initial: give the velocity as V/alpha/beta or as u/v/w, not both")
        if "V" not in wind:
            raise InputError("initial: alpha/beta given without V (airspeed, ft/s)")
        V, a, b = wind["V"], wind.get("alpha", 0.0), wind.get("beta", 0.0)
        vals["u"] = V * math.cos(a) * math.cos(b)
        vals["v"] = V * math.sin(b)
        vals["w"] = V * math.sin(a) * math.cos(b)
    if controls is not None:
        u = _complete_controls(model, controls)
        for k, v in model.equations.equilibrium_aux(u, params).items():
            vals.setdefault(k, v)
    return sysm.vector("x", vals)


def _complete_controls(model: CompiledModel, controls: Mapping[str, Any]) -> dict[str, float]:
    out = {}
    for n in model.controls:
        c = controls.get(n, 0.0)
        out[n] = float(_control_sampler(n, c)(np.array([0.0]))[0])
        if not math.isfinite(out[n]):
            raise InputError(f"controls.{n}: command is {out[n]} at t=0 s (expected finite values)")
    return out


def _control_sampler(name: str, spec: ControlSpec) -> Callable[[np.ndarray], np.ndarray]:
    if isinstance(spec, int | float) and not isinstance(spec, bool):
        value = float(spec)

        def constant(t):
            return np.full(np.shape(t), value)

        constant.value = value  # type: ignore[attr-defined]  # (the RK4 loop samples it once)
        return constant
    if isinstance(spec, tuple) and len(spec) == 2:
        ts, vs = np.asarray(spec[0], dtype=float), np.asarray(spec[1], dtype=float)
        if ts.ndim != 1 or ts.shape != vs.shape or ts.size < 1 or np.any(np.diff(ts) <= 0):
            raise InputError(
                f"controls.{name}: a table must be (times, values) of equal length with "
                "strictly increasing times"
            )
        return lambda t: np.interp(t, ts, vs)
    if callable(spec):
        from upsetlab.sim.disturbances import function_sampler

        return function_sampler(spec, f"controls.{name}", "command")
    raise InputError(
        f"controls.{name}: {spec!r} is not a number, a function of time or a (times, values) table"
    )


def _event_value(e: Callable[[float, np.ndarray], float], j: int, t: float, x) -> float:
    """``events[j](t, x)`` as a finite float; a failing or non-finite event is an error."""
    try:
        g = float(e(t, x))
    except Exception as exc:
        raise InputError(f"events[{j}] raised {type(exc).__name__} at t={t:.6g} s: {exc}") from exc
    if not math.isfinite(g):
        raise InputError(
            f"events[{j}] returned {g} at t={t:.6g} s: expected a finite number (its sign "
            "change stops the run)"
        )
    return g


def _rk4_step(sysm: System, *, calls: bool = False) -> ca.Function:
    """``x+ = rk4(x, u0, u_half, u1, p, h)``.

    ``calls=False``: one SX expression with ``f`` inlined four times (what the CasADi VM runs
    fastest). ``calls=True``: an MX function that calls the SX function ``f`` four times (what
    is compiled to C: the C has ``f`` once, called four times). Both do the same operations in
    the same order (the states agree bit for bit); the second's machine code is a quarter the
    size, and the large models' steps are bound by fetching their straight-line code: it runs
    them 1.2-1.35x faster (``benchmarks/foundation.py --step``).
    """
    sym = ca.MX.sym if calls else ca.SX.sym
    nx, nu, n_p = sysm.x_sym.numel(), sysm.u_sym.numel(), sysm.p_sym.numel()
    x, p = (sym("x", nx), sym("p", n_p)) if calls else (sysm.x_sym, sysm.p_sym)
    u0 = sym("u0", nu)
    uh = sym("uh", nu)
    u1 = sym("u1", nu)
    h = sym("h")
    f = ca.Function("f", [sysm.x_sym, sysm.u_sym, sysm.p_sym], [sysm.f_expr])
    k1 = f(x, u0, p)
    k2 = f(x + 0.5 * h * k1, uh, p)
    k3 = f(x + 0.5 * h * k2, uh, p)
    k4 = f(x + h * k3, u1, p)
    xn = x + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
    return ca.Function("rk4", [x, u0, uh, u1, p, h], [xn])


#: Steps per call of the default ``chunk_steps``; a chunk of this size is compiled with its loop.
COMPILED_CHUNK = 500


class _Stepper:
    """RK4 chunks of one system (cached on it): compiled C when available, else the CasADi VM.

    The RK4 step is one CasADi function (``step``, run by the VM); the C twin that
    :func:`upsetlab.sim.jit.compiled_function` builds once per content (cached across
    processes) is made from ``kernel``, the same step calling ``f`` four times. Chunks of
    ``n`` steps are a ``mapaccum`` of the step (no Python in the step loop).
    """

    def __init__(self, sysm: System) -> None:
        self.step = _rk4_step(sysm)
        self.kernel = _rk4_step(sysm, calls=True)
        self.chunks: dict[tuple[int, str], FastCall] = {}
        self._jit: tuple[ca.Function | None, Any] | None = None
        self._loops: dict[int, tuple[FastCall, str, ca.Function] | None] = {}  # compiled chunks

    def step_function(self, jit: bool | None) -> tuple[ca.Function, str, str]:
        """``(step, path, reason)``: ``jit=None`` compiled if possible, True required, False VM.

        Raises
        ------
        InputError
            ``jit=True`` and no compiled step can be built (the reason is in the message).
        """
        from upsetlab.sim.jit import compiled_function, kernel_flags

        if jit is False:
            return self.step, "vm", "VM requested (jit=False)"
        if self._jit is None or (self._jit[0] is None and jit):
            self._jit = compiled_function(self.kernel, flags=kernel_flags())
        fn, info = self._jit
        if fn is None:
            if jit:
                raise InputError(f"jit: a compiled RK4 step is not available ({info.reason})")
            return self.step, "vm", info.reason
        return fn, "jit", info.reason

    def chunk(self, n: int, jit: bool | None = None) -> tuple[FastCall, str, str]:
        """``n`` steps in one call. A chunk of :data:`COMPILED_CHUNK` steps (every run of at
        least that many steps) is its own compiled library, the loop over the steps in C;
        other sizes loop in CasADi over the compiled step (about 0.2 us more per step)."""
        if jit is not False and n == COMPILED_CHUNK:
            hit = self._loops.get(n)
            if hit is None:
                from upsetlab.sim.jit import compiled_function, kernel_flags

                chunk = self.kernel.mapaccum("rk4_chunk", n)
                fn, info = compiled_function(chunk, flags=kernel_flags())
                hit = (FastCall(fn), info.reason, fn) if fn is not None else None
                if hit is not None or not jit:  # (jit=True: the step decides below)
                    self._loops[n] = hit
            if hit is not None:
                return hit[0], "jit", hit[1]
        step, path, reason = self.step_function(jit)
        key = (n, path)
        if key not in self.chunks:
            self.chunks[key] = FastCall(step.mapaccum("rk4_chunk", n))
        return self.chunks[key], path, reason

    def single(self, jit: bool | None = None) -> tuple[Callable, str, str]:
        """One step as a low-overhead call ``step(x, u0, uh, u1, p, h) -> [x+]``."""
        step, path, reason = self.step_function(jit)
        key = (0, path)
        if key not in self.chunks:
            fast = FastCall(step)
            self.chunks[key] = fast
        return self.chunks[key], path, reason


def rk4_step_function(
    model: CompiledModel, jit: bool | None = None, *, disturbed: bool = False
) -> tuple[ca.Function, str, str]:
    """The model's RK4 step ``x+ = step(x, u0, u_half, u1, p, h)`` and which path it runs on.

    Parameters
    ----------
    model
        A compiled model (its ``sim`` system).
    jit
        As for :func:`simulate`: ``None`` compiled C when possible, ``True`` required,
        ``False`` the CasADi VM.
    disturbed
        The step of the disturbed system (``model.sim_disturbed``: the inputs are the effector
        commands followed by the nine disturbances).

    Returns
    -------
    (step, path, reason)
        The CasADi function (compiled twin or VM), ``"jit"`` or ``"vm"``, and why.
    """
    if disturbed:
        return _system_stepper(model.sim_disturbed).step_function(jit)
    return _stepper(model).step_function(jit)


def rk4_chunk_function(
    model: CompiledModel, n: int, jit: bool | None = None, *, disturbed: bool = False
) -> tuple[ca.Function, str] | None:
    """``(chunk, reason)``: the compiled chunk of ``n`` RK4 steps (the loop in C) if there is
    one (``n`` is :data:`COMPILED_CHUNK` and the compiled path is on and available), else None
    (use ``rk4_step_function(...)[0].mapaccum(n)``). Same inputs as the step's ``mapaccum``."""
    if jit is False or n != COMPILED_CHUNK:
        return None
    st = _system_stepper(model.sim_disturbed) if disturbed else _stepper(model)
    if n not in st._loops:
        st.chunk(n, None)
    hit = st._loops.get(n)
    return None if hit is None else (hit[2], hit[1])


def _stepper(model: CompiledModel) -> _Stepper:
    return _system_stepper(model.sim)


def _system_stepper(sysm: System) -> _Stepper:
    st = getattr(sysm, "_rk4_stepper", None)
    if st is None:
        st = _Stepper(sysm)
        sysm._rk4_stepper = st  # type: ignore[attr-defined]
    return st


def simulate(
    model: CompiledModel,
    initial: Mapping[str, float] | np.ndarray,
    controls: Mapping[str, ControlSpec] | None = None,
    duration: float = 10.0,
    *,
    dt: float = 0.01,
    method: str = "rk4",
    params: Mapping[str, float] | None = None,
    events: Sequence[Callable[[float, np.ndarray], float]] = (),
    stop_at_ground: bool = True,
    rtol: float = 1e-8,
    atol: float = 1e-8,
    progress: Callable[[float], None] | None = None,
    chunk_steps: int = COMPILED_CHUNK,
    jit: bool | None = None,
    wind: Any = None,
    gusts: Any = None,
) -> SimulationResult:
    """Simulate the model open loop.

    Parameters
    ----------
    model
        A compiled model, or any object with ``.sim`` (a :class:`System`), ``.controls`` and
        ``.name``, such as a closed loop (:class:`upsetlab.control.ClosedLoopModel`; its
        controls are set points, and the initial state must then be a vector).
    initial
        Initial simulation state: a full vector, or named values (see :func:`initial_state`).
    controls
        Effector commands by name: constant, ``f(t)`` or ``(times, values)``; missing ones are 0.
    duration
        Simulated time, s.
    dt
        Step (``rk4``) or output interval (adaptive methods), s.
    method
        ``"rk4"`` or one of the :func:`scipy.integrate.solve_ivp` methods.
    params
        Parameter overrides by name (mass, x_cg, ``elevator.stuck``, ...).
    events
        Functions ``g(t, x)``; the run stops where one changes sign.
    rtol, atol
        Relative and absolute tolerances of the adaptive methods.
    stop_at_ground
        Stop at ``h = 0`` (ground contact), located between samples.
    progress
        Called with the fraction done after each chunk (for progress bars).
    chunk_steps
        RK4 steps per compiled call; events and ground contact are checked between chunks.
    jit
        ``rk4`` only. ``None`` (default): run the RK4 step compiled to C when a C compiler is
        present (built once per model content, cached in a per-user folder and reused by
        later processes; see :mod:`upsetlab.sim.jit`), else on the CasADi virtual machine;
        ``True``: require the compiled step (InputError if it cannot be built); ``False``:
        the virtual machine. ``SimulationResult.integrator`` says which path ran and why.
    wind
        Mean wind: a constant NED vector (ft/s), a wind field with ``velocity(t, x_N, y_E,
        h)`` (:mod:`upsetlab.scenario.wind`) or a function ``f(t, (x_N, y_E, h))`` giving
        ``(w_N, w_E, w_D)``. Named initial ``V``/``alpha``/``beta`` are then relative to the
        air (the mean wind at t = 0 is added to the ground velocity); a state vector is the
        ground-relative state. The channels ``wind_N``, ``wind_E``, ``wind_D`` record it.
    gusts
        Gust record (``DrydenTurbulence.generate``: ``time`` and ``channels``) or a mapping of
        ``u_g v_g w_g`` (ft/s, body axes) and ``p_g q_g r_g`` (rad/s) to constants,
        functions of time or ``(times, values)`` records (held between samples). Recorded as
        channels of the same names.

    Returns
    -------
    SimulationResult
    """
    import time as _time

    from upsetlab.model.compiled import check_model
    from upsetlab.model.inputs import check_mapping
    from upsetlab.sim.disturbances import disturbance_inputs

    check_model(model, needs=("sim", "controls"))
    duration, dt, chunk_steps, events = _check_run_request(
        model, duration, dt, method, rtol, atol, chunk_steps, events
    )
    if isinstance(initial, Mapping):
        _check_initial(model, initial)
    controls = check_mapping(controls, "controls")
    params = None if params is None else check_mapping(params, "params")
    unknown = set(controls) - set(model.controls)
    if unknown:
        raise InputError(
            f"controls: {sorted(unknown)[0]!r} is not an effector of {model.name!r} "
            f"(effectors: {', '.join(model.controls)})"
        )
    samplers = [_control_sampler(n, controls.get(n, 0.0)) for n in model.controls]
    dist = disturbance_inputs(wind, gusts, duration)
    sysm = model.sim
    if dist is not None:
        if not hasattr(model, "sim_disturbed"):
            raise InputError(f"wind/gusts: {model.name!r} has no disturbance inputs (expected a "
                             "compiled aircraft model)")  # fmt: skip
        sysm = model.sim_disturbed
    if isinstance(initial, Mapping):
        x0 = initial_state(model, initial, controls, params)
        if dist is not None and "V" in initial:
            x0 = with_mean_wind(model, x0, dist)
    else:
        x0 = np.asarray(initial, dtype=float).ravel()
        if x0.size != sysm.nx:
            raise InputError(f"initial: {x0.size} values given (expected {sysm.nx}, one per "
                             f"state: {', '.join(sysm.states)})")  # fmt: skip
    if not np.all(np.isfinite(x0)):
        raise InputError("initial: state has non-finite values")
    p = sysm.param_vector(params)

    def u_at(t: np.ndarray) -> np.ndarray:
        if not samplers:
            return np.zeros((0, t.size))
        pairs = zip(model.controls, samplers, strict=True)
        return np.stack([_sample(n, s, t) for n, s in pairs], axis=0)

    if all(hasattr(s, "value") for s in samplers):  # constant commands: the same every chunk
        u_at.constant = True  # type: ignore[attr-defined]

    wall0 = _time.perf_counter()
    ih = sysm.index_x["h"]
    if method == "rk4":
        t, X, reason, evlog, integrator = _run_rk4(model, x0, u_at, p, duration, dt, events,
                                       stop_at_ground, ih, progress, chunk_steps, jit,
                                       sysm, dist)  # fmt: skip
    elif method in ADAPTIVE:
        t, X, reason, evlog = _run_adaptive(model, x0, u_at, p, duration, dt, events,
                                            stop_at_ground, ih, method, rtol, atol,
                                            sysm, dist)  # fmt: skip
        integrator = {"path": "vm", "reason": "scipy solve_ivp on the compiled f (VM calls)"}
    else:  # pragma: no cover - refused by _check_run_request
        raise InputError(f"method: {method!r} is unknown (expected 'rk4' or one of {ADAPTIVE})")
    U = u_at(t)
    states: dict[str, np.ndarray] = {}
    for i, n in enumerate(sysm.states):
        states[n] = X[:, i]
    for i, n in enumerate(model.controls):
        states[f"{n}_cmd"] = U[i]
    Uy = U
    if dist is not None:
        from upsetlab.model.equations import DISTURBANCES

        D = dist.sample(t, X, sysm.index_x) if t.size else np.zeros((9, 0))
        for i, n in enumerate(DISTURBANCES):
            states[n] = D[i]
        Uy = np.vstack([U, D])
        integrator = {**integrator, "disturbances": _hold_note(method)}

    def outputs() -> dict[str, np.ndarray]:
        Y = sysm.batch_outputs(X, Uy.T, p) if t.size else np.zeros((0, len(sysm.outputs)))
        return {n: Y[:, i] for i, n in enumerate(sysm.outputs)}

    flags = _run_warnings(model, t, X, U, reason)
    # a closed loop (upsetlab.control) flies its aircraft's atmosphere
    spec = getattr(model, "spec", None) or getattr(getattr(model, "aircraft", None), "spec", None)
    if X.size and spec is not None:
        if not check_altitude(X[:, ih], spec.atmosphere.model, "h in the simulation"):
            flags.append(f"altitude: h leaves the {spec.atmosphere.model} atmosphere's range "
                         "(air data held at the boundary values)")  # fmt: skip
    finite = bool(X.size) and bool(np.all(np.isfinite(X[-1])))
    reached = bool(t.size) and float(t[-1]) >= duration - 1e-9 * max(1.0, duration)
    if evlog:
        status = 1  # a user event stopped the run
    elif finite and reached:
        status = 0
    elif finite and stop_at_ground and X[0, ih] > 0.0 and abs(float(X[-1, ih])) < 1e-6:
        status = 1  # ground contact (located at h = 0, from above)
    else:
        status = -1  # non-finite state or integrator failure
    range_flags: list[str] = []  # (the flags above were warned as they were found)
    box = validity_box(spec) if spec is not None else {}
    if box and t.size and all(k in states for k in ("u", "v", "w", "p", "q", "r")):
        if dist is not None:  # the aerodynamics see the air-relative velocity and rates
            from upsetlab.sim.disturbances import air_relative_states

            aero_states = air_relative_states(states, D)
        else:
            aero_states = states
        excursions = range_excursions(box, t, _aero_inputs(spec, aero_states))
        if excursions:
            evlog = sorted(evlog + excursions, key=lambda e: e.get("time", 0.0))
            range_flags.append(describe_excursions(model.name, excursions))
    for msg in range_flags:
        warnings.warn(msg, UpsetlabWarning, stacklevel=2)
    flags += range_flags
    return SimulationResult(
        time=t, states=states, stop_reason=reason, method=method, model=model.name,
        wall_seconds=_time.perf_counter() - wall0, events=evlog, outputs_fn=outputs,
        integrator=integrator, status=status, warnings=flags,
    )  # fmt: skip


#: Most samples (steps of rk4, output points of adaptive methods) one run may store.
MAX_SAMPLES = 1_000_000


def _hold_note(method: str) -> str:
    from upsetlab.sim.disturbances import HOLD

    return HOLD if method == "rk4" else "disturbances evaluated at (t, x) by the adaptive solver"


def with_mean_wind(model, x: np.ndarray, wind: Any, t: float = 0.0) -> np.ndarray:
    """A state whose air-relative velocity is ``x``'s body velocity: ``u, v, w`` plus the mean
    wind (body axes) at ``t`` and ``x``'s position.

    Use it to start a run in wind from a trim (the steady system's velocity is relative to
    the air; in a uniform steady wind the trim is the same air-relative motion).

    Parameters
    ----------
    model
        The compiled model.
    x
        Simulation state vector (body velocity relative to the air).
    wind
        What :func:`simulate` takes as ``wind=``, or a
        :class:`~upsetlab.sim.disturbances.DisturbanceInputs`.
    t
        Time of the wind, s.
    """
    from upsetlab.sim.disturbances import DisturbanceInputs, disturbance_inputs, wind_in_body

    d = wind if isinstance(wind, DisturbanceInputs) else disturbance_inputs(wind, None)
    x = np.asarray(x, dtype=float).copy()
    if d is None:
        return x
    ix = model.sim.index_x
    w = d.sample(np.array([t]), x[None, :], ix)[:3, 0]
    wb = wind_in_body(x[ix["phi"]], x[ix["theta"]], x[ix["psi"]], w)
    for i, n in enumerate(("u", "v", "w")):
        x[ix[n]] += float(wb[i])
    return x


def _check_run_request(model, duration, dt, method, rtol, atol, chunk_steps, events):
    """Refuse bad or unbounded run requests before any work (see :mod:`upsetlab.model.inputs`)."""
    from upsetlab.model.inputs import check_count, check_real

    duration = check_real(duration, "duration", positive=True)
    dt = check_real(dt, "dt", positive=True)
    if dt > duration:
        raise InputError(f"dt: {dt:g} s is longer than the duration {duration:g} s (expected "
                         "0 < dt <= duration)")  # fmt: skip
    n = duration / dt
    if n > MAX_SAMPLES:
        raise InputError(
            f"duration/dt: {duration:g} s / {dt:g} s is {n:.3g} samples (expected at most "
            f"{MAX_SAMPLES:,}: a larger dt or a shorter duration)"
        )
    if method != "rk4" and method not in ADAPTIVE:
        raise InputError(f"method: {method!r} is unknown (expected 'rk4' or one of {ADAPTIVE})")
    check_real(rtol, "rtol", positive=True)
    check_real(atol, "atol", positive=True)
    chunk_steps = check_count(chunk_steps, "chunk_steps", high=100_000)
    if callable(events):
        events = [events]
    if not all(callable(e) for e in events):
        raise InputError("events: expected a sequence of functions g(t, x)")
    return duration, dt, chunk_steps, list(events)


def _sample(name: str, sampler, t: np.ndarray) -> np.ndarray:
    try:
        out = sampler(t)
    except InputError:
        raise
    except Exception as exc:  # noqa: BLE001 - the user's function: its message, not ours
        raise InputError(
            f"controls.{name}: the command function raised {type(exc).__name__}: {exc}"
        ) from exc
    if not np.all(np.isfinite(out)):
        k = int(np.argmax(~np.isfinite(out)))
        raise InputError(f"controls.{name}: command is {out.ravel()[k]} at t="
                         f"{float(np.ravel(t)[k]):.6g} s (expected finite values)")  # fmt: skip
    return out


_VELOCITY_NAMES = ("V", "u", "v", "w")


def _check_initial(model: CompiledModel, initial: Mapping[str, Any]) -> None:
    """An initial state that has a velocity (if the model has aerodynamics) and altitude and
    airspeed in range."""
    from upsetlab.model.inputs import MAX_AIRSPEED, check_parameter

    for k, v in initial.items():
        if isinstance(v, str | bytes | bool) or not isinstance(v, int | float | np.number):
            raise InputError(f"initial {k}: {v!r} is not a number (expected a float)")
        if not math.isfinite(float(v)):
            raise InputError(f"initial {k}: {v!r} is not finite (expected a finite number)")
    spec = getattr(model, "spec", None)  # a closed loop (upsetlab.control) has none
    has_aero = spec is not None and any(spec.aerodynamics.coefficients.values())
    if has_aero and not any(k in initial for k in _VELOCITY_NAMES):
        raise InputError(
            "initial: no velocity given for a model with aerodynamics (expected V=... with "
            "alpha, theta, or u, v, w; give V=0 explicitly to start at rest)"
        )
    if "V" in initial and not 0.0 <= float(initial["V"]) <= MAX_AIRSPEED:
        raise InputError(f"initial V: {float(initial['V']):.6g} ft/s (expected an airspeed in "
                         f"[0, {MAX_AIRSPEED:g}] ft/s; use u for backward flight)")  # fmt: skip
    for k in ("h", "altitude"):
        if k in initial:
            atm = None if spec is None else spec.atmosphere.model
            check_parameter("altitude", initial[k], field=f"initial {k}", atmosphere=atm)


def _run_warnings(model: CompiledModel, t, X, U, reason: str) -> list[str]:
    """UpsetlabWarnings of a finished run: non-finite end, commands beyond effector limits (the
    altitude range is checked by :func:`upsetlab.model.atmosphere.check_altitude`)."""
    import warnings

    from upsetlab.errors import UpsetlabWarning

    out: list[str] = []
    if reason.startswith("non-finite"):
        out.append(f"simulation: {reason}; the run stopped there")
    spec = getattr(model, "spec", None)  # a closed loop's inputs are set points: no limits
    effectors = {} if spec is None else {e.name: e for e in spec.effectors}
    for i, n in enumerate(model.controls):
        e = effectors.get(n)
        if e is None or U.shape[1] == 0:
            continue
        lo, hi = float(np.min(U[i])), float(np.max(U[i]))
        span = e.max - e.min
        if lo < e.min - 1e-9 * span or hi > e.max + 1e-9 * span:
            k = 180.0 / math.pi if e.unit == "angle" else 1.0
            unit = " deg" if e.unit == "angle" else (" lbf" if e.unit == "force" else "")
            val = lo * k if lo < e.min - 1e-9 * span else hi * k
            out.append(
                f"controls.{n}: command {val:.6g}{unit} is beyond the effector limits "
                f"[{e.min * k:.6g}, {e.max * k:.6g}]{unit}; it was clamped to the limit"
            )
    for msg in out:
        warnings.warn(msg, UpsetlabWarning, stacklevel=3)
    return out


def _aero_inputs(spec, states: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """alpha, beta, the non-dimensional rates and the surface positions along a run (from the
    states as the equations of motion form them; in wind, pass the air-relative states of
    :func:`upsetlab.sim.disturbances.air_relative_states`)."""
    u, v, w = states["u"], states["v"], states["w"]
    V = np.sqrt(u * u + v * v + w * w)
    vr = np.maximum(V, spec.aerodynamics.min_airspeed)
    geo = spec.geometry
    with np.errstate(invalid="ignore", divide="ignore"):
        out = {
            "alpha": np.arctan2(w, u),
            "beta": np.arcsin(np.clip(v / np.where(V > 0, V, 1.0), -1.0, 1.0)),
            "p_hat": states["p"] * geo.b / (2.0 * vr),
            "q_hat": states["q"] * geo.cbar / (2.0 * vr),
            "r_hat": states["r"] * geo.b / (2.0 * vr),
        }
    for e in spec.effectors:
        key = f"{e.name}_actuator"
        if key in states:
            out[e.name] = states[key]
        elif f"{e.name}_cmd" in states:
            out[e.name] = np.clip(states[f"{e.name}_cmd"], e.min, e.max)
    return out


def _run_rk4(model, x0, u_at, p, duration, dt, events, stop_at_ground, ih, progress, chunk,
             jit, sysm=None, dist=None):  # fmt: skip
    n_steps = int(round(duration / dt))
    if abs(n_steps * dt - duration) > 1e-9 * max(1.0, duration):
        n_steps = int(math.ceil(duration / dt))
    stepper = _stepper(model) if dist is None else _system_stepper(sysm)
    size = min(chunk, n_steps)  # one compiled chunk size; a short last chunk is padded
    if dist is not None and dist.state_dependent:  # one step at a time: wind at each state
        fn, path, why = stepper.single(jit)
        size = min(size, 50)  # (events and ground contact checked every 50 steps)
    else:
        fn, path, why = stepper.chunk(size, jit)
    times = [np.array([0.0])]
    states = [x0[None, :]]
    x = x0
    done = 0
    reason = "end time reached"
    evlog: list[dict[str, Any]] = []
    prev_g = [_event_value(e, j, 0.0, x0) for j, e in enumerate(events)]
    P = np.repeat(p[:, None], size, axis=1)
    # constant commands (the default run): sampled once, not three times per chunk
    constant = u_at(np.arange(size) * dt) if getattr(u_at, "constant", False) else None
    while done < n_steps:
        n = min(size, n_steps - done)
        tk = (done + np.arange(size)) * dt
        if constant is None:
            U0, Uh, U1 = u_at(tk), u_at(tk + 0.5 * dt), u_at(tk + dt)
        else:
            U0 = Uh = U1 = constant
        # (a one-step chunk comes back as a vector: one column, nx x 1)
        if dist is None:
            Xc = _columns(fn(x, U0, Uh, U1, P, dt)[0], x.size).T[:n]  # n x nx
        elif not dist.state_dependent:  # held at t_k over step k
            D = dist.sample(tk)
            U0, Uh, U1 = (np.vstack([Uc, D]) for Uc in (U0, Uh, U1))
            Xc = _columns(fn(x, U0, Uh, U1, P, dt)[0], x.size).T[:n]
        else:
            Xc = _steps_in_state_wind(fn, x, U0, Uh, U1, p, dt, tk, n, dist, sysm.index_x)
        tk = tk[:n]
        tc = tk + dt
        stop = None
        bad = ~np.all(np.isfinite(Xc), axis=1)
        if bad.any():
            k = int(np.argmax(bad))
            Xc, tc = Xc[:k], tc[:k]
            reason = f"non-finite state at t={float(tk[k] + dt):.6g} s (model left its domain)"
            stop = "nan"
        if stop_at_ground and stop is None:
            below = Xc[:, ih] <= 0.0
            if below.any() and x0[ih] > 0.0:
                k = int(np.argmax(below))
                xa = x if k == 0 else Xc[k - 1]
                ta = tc[k] - dt
                xb = Xc[k]
                s = xa[ih] / (xa[ih] - xb[ih])
                xc = xa + s * (xb - xa)
                Xc = np.vstack([Xc[:k], xc[None, :]])
                tc = np.append(tc[:k], ta + s * dt)
                reason = f"ground contact at t={tc[-1]:.6g} s"
                stop = "ground"
        if events and stop is None:
            for k in range(Xc.shape[0]):
                for j, e in enumerate(events):
                    g = _event_value(e, j, float(tc[k]), Xc[k])
                    if np.sign(g) != np.sign(prev_g[j]) and prev_g[j] != 0.0:
                        xa = x if k == 0 else Xc[k - 1]
                        s = prev_g[j] / (prev_g[j] - g)
                        xe = xa + s * (Xc[k] - xa)
                        te = tc[k] - dt + s * dt
                        evlog.append({"event": j, "time": te})
                        Xc = np.vstack([Xc[:k], xe[None, :]])
                        tc = np.append(tc[:k], te)
                        reason = f"event {j} at t={te:.6g} s"
                        stop = "event"
                        break
                    prev_g[j] = g
                if stop:
                    break
        times.append(tc)
        states.append(Xc)
        if Xc.shape[0]:
            x = Xc[-1]
        done += n
        if progress is not None:
            progress(min(1.0, done / n_steps))
        if stop:
            break
    integrator = {"path": path, "reason": why}
    return np.concatenate(times), np.vstack(states), reason, evlog, integrator


def _columns(X: np.ndarray, nx: int) -> np.ndarray:
    """A chunk's states as ``nx x n`` columns (a one-step chunk is returned 1-D)."""
    return X.reshape(nx, 1) if X.ndim == 1 else X


def _steps_in_state_wind(step, x, U0, Uh, U1, p, dt, tk, n, dist, index) -> np.ndarray:
    """``n`` RK4 steps one at a time, the disturbances at each step's start state (held)."""
    out = np.full((n, x.size), np.nan)
    nu = U0.shape[0]
    a0, ah, a1 = (np.empty(nu + 9) for _ in range(3))
    for k in range(n):
        d = dist.sample(tk[k : k + 1], x[None, :], index)[:, 0]
        a0[:nu], ah[:nu], a1[:nu] = U0[:, k], Uh[:, k], U1[:, k]
        a0[nu:] = ah[nu:] = a1[nu:] = d
        x = step(x, a0, ah, a1, p, dt)[0]
        out[k] = x
        if not np.all(np.isfinite(x)):
            break
    return out


def _run_adaptive(model, x0, u_at, p, duration, dt, events, stop_at_ground, ih, method, rtol,
                  atol, sysm=None, dist=None):  # fmt: skip
    from scipy.integrate import solve_ivp

    sysm = model.sim if sysm is None else sysm

    def inputs(t, x):
        u = u_at(np.array([t]))[:, 0]
        if dist is None:
            return u
        return np.r_[u, dist.sample(np.array([t]), x[None, :], sysm.index_x)[:, 0]]

    def rhs(t, x):
        return sysm.f(x, inputs(t, x), p)

    def jac(t, x):
        return sysm.jacobians(x, inputs(t, x), p)[1]

    evs = []
    if stop_at_ground and x0[ih] > 0.0:

        def ground(t, x):
            return x[ih]

        ground.terminal = True  # type: ignore[attr-defined]
        ground.direction = -1  # type: ignore[attr-defined]
        evs.append(ground)
    for j, e in enumerate(events):

        def ev(t, x, e=e, j=j):
            return _event_value(e, j, t, x)

        ev.terminal = True  # type: ignore[attr-defined]
        evs.append(ev)
    t_eval = np.arange(0.0, duration + 0.5 * dt, dt)
    t_eval = t_eval[t_eval <= duration]
    kw = {"jac": jac} if method in ("Radau", "BDF", "LSODA") else {}
    sol = solve_ivp(rhs, (0.0, duration), x0, method=method, t_eval=t_eval, events=evs or None,
                    rtol=rtol, atol=atol, **kw)  # fmt: skip
    t, X = sol.t, sol.y.T
    reason = "end time reached" if sol.status == 0 else sol.message
    evlog: list[dict[str, Any]] = []
    if sol.status == 1 and sol.t_events is not None:
        for j, te in enumerate(sol.t_events):
            if len(te):
                name = "ground" if (stop_at_ground and x0[ih] > 0.0 and j == 0) else "event"
                evlog.append({"event": name, "time": float(te[0])})
                t = np.append(t, te[0])
                X = np.vstack([X, sol.y_events[j][0][None, :]])
                reason = (f"ground contact at t={te[0]:.6g} s" if name == "ground"
                          else f"event at t={te[0]:.6g} s")  # fmt: skip
    elif sol.status < 0:
        reason = f"integration failed: {sol.message}"
    return t, X, reason, evlog
