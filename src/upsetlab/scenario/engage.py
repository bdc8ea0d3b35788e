"""Controllers in a scenario: engage, reconfigure, disengage; set points; sensors.

A scenario's controller comes from :mod:`upsetlab.control`: designed during the run (at the
engage or reconfigure time, for the aircraft with the failures then in force, at the current
altitude), read from a controller file, or given by the caller (a stored result: the CLI reads
``store:`` ids from the store). The regulated aircraft is the compiled closed loop of
:func:`upsetlab.control.closed_loop` (its simulation system: effector clamps, rate-limited
actuators, back-calculation anti-windup), integrated by :func:`upsetlab.sim.simulate` (compiled
RK4); closed loops are kept per regulator, so a sweep designs and compiles once per worker.

Sensors (:class:`~upsetlab.scenario.spec.SensorSpec`): the law measures the eight fed-back
states with seeded Gaussian noise (one draw per state every ``sample_time``, linear between
draws; the stream comes from the scenario's seed and does not depend on the segments of the
run) and a transport delay. A delayed closed loop runs in windows one delay long: in each
window the measurements ``x(t - delay)`` are the states of the window before (linear between
samples at the RK4 half steps), so the delay is exact on the step grid.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from upsetlab.errors import InputError, UpsetlabWarning
from upsetlab.scenario.spec import ControllerSpec, Scenario

#: The states the regulator feeds back (and the sensors measure), in law order.
FED_BACK = ("phi", "theta", "p", "q", "r", "u", "v", "w")
_DIMENSION = {"speed": "velocity", "angle": "angle", "rate": "angular_rate"}

_REGULATORS: dict[str, Any] = {}  # design key -> regulator (per process: sweeps reuse them)
_LOOPS: dict[int, Any] = {}  # id(regulator) -> closed loop
_FILES: dict[tuple[str, int], Any] = {}  # (path, mtime) -> regulator read from a file


def failure_from_params(model, params: Mapping[str, float]):
    """The :class:`~upsetlab.control.Failure` the parameters describe (stuck, weakened or lost
    effectors, engines out, any other parameter that differs from the model's nominal)."""
    from upsetlab.control import Failure

    sysm = model.sim
    nominal = dict(zip(sysm.params, sysm.nominal.tolist(), strict=True))
    stuck, weakened, lost, out, other = {}, {}, [], [], {}
    handled = set()
    for e in model.controls:
        keys = (f"{e}.stuck", f"{e}.position", f"{e}.effectiveness")
        handled.update(keys)
        if float(params.get(keys[0], nominal.get(keys[0], 0.0))) >= 0.5:
            stuck[e] = float(params.get(keys[1], nominal.get(keys[1], 0.0)))
        k = float(params.get(keys[2], nominal.get(keys[2], 1.0)))
        if k == 0.0:
            lost.append(e)
        elif k < 1.0:
            weakened[e] = k
    for eng in model.spec.engines:
        key = f"{eng.name}.factor"
        handled.add(key)
        if float(params.get(key, nominal.get(key, 1.0))) == 0.0:
            out.append(eng.name)
    for k, v in params.items():
        if k not in handled and k in nominal and float(v) != nominal[k]:
            other[k] = float(v)
    lost = [e for e in lost if e not in stuck]
    return Failure(stuck=stuck, weakened=weakened, lost=lost, engines_out=out, params=other)


def setpoint_value(name: str, value: Any, field_: str) -> float:
    """A set point of regulated variable ``name`` in internal units (dimension checked)."""
    from upsetlab.analysis.variables import KINDS

    if isinstance(value, int | float) and not isinstance(value, bool):
        return float(value)
    from upsetlab.model.units import parse_quantity

    v, dim = parse_quantity(str(value), field=field_)
    want = _DIMENSION.get(KINDS.get(name, ""), None)
    if dim is not None and want is not None and dim != want:
        raise InputError(f"{field_}: {value!r} is a {dim.replace('_', ' ')}, {name} takes a "
                         f"{want.replace('_', ' ')}")  # fmt: skip
    return v


@dataclass
class Engagement:
    """A controller engaged in a run: the regulator, its closed loop, set points, and where it
    came from."""

    regulator: Any
    loop: Any
    spec: ControllerSpec
    t: float
    source: str
    setpoints: dict[str, float]
    references: dict[str, Callable[[np.ndarray], np.ndarray]] = field(default_factory=dict)

    def event_detail(self) -> dict[str, Any]:
        reg = self.regulator
        return {
            "source": self.source, "method": reg.method, "regulated": list(reg.regulated),
            "free": list(reg.free), "setpoints": dict(self.setpoints),
            "schedule": {reg.schedule_variable: [float(reg.w[0]), float(reg.w[-1]),
                                                 int(reg.w.size)]},
            "failure": reg.failure.describe(),
        }  # fmt: skip


def _design_key(model, spec: ControllerSpec, regulate, failure, altitude: float) -> str:
    import json

    return json.dumps([model.name, id(model), spec.model_dump(mode="json"), regulate,
                       failure.to_dict(), round(altitude, 6)], sort_keys=True)  # fmt: skip


def resolve_controller(
    model,
    spec: ControllerSpec,
    *,
    params: Mapping[str, float],
    x: np.ndarray,
    u: np.ndarray,
    trim_outputs: Mapping[str, float] | None,
    base_dir: Path | None,
    given: Mapping[str, Any] | None,
    previous: Engagement | None,
    t: float,
) -> tuple[Any, str, list[str]]:
    """The regulator an engage/reconfigure event asks for, where it came from, and warnings.

    ``previous`` (reconfigure): an empty spec redesigns the engaged controller's problem
    (regulated variables and set points, schedule) for the failure now in force.
    """
    from upsetlab.control import design_regulator, load_regulator

    notes: list[str] = []
    if spec.file is not None:
        p = Path(spec.file)
        if not p.is_absolute() and base_dir is not None:
            p = base_dir / p
        try:
            key = (str(p.resolve()), p.stat().st_mtime_ns)
        except OSError:
            key = None
        if key is None or key not in _FILES:  # a sweep reads each file once per process
            reg = load_regulator(p)
            if key is None:
                return reg, f"file {p.name}", notes
            if len(_FILES) > 64:
                _FILES.clear()
            _FILES[key] = reg
        return _FILES[key], f"file {p.name}", notes
    if spec.store is not None:
        if not given or spec.store not in given:
            raise InputError(f"controller store: {spec.store!r} was not given to the run (the "
                             "CLI reads stored controllers from the store)")  # fmt: skip
        return given[spec.store], f"store {spec.store}", notes
    if spec.regulate is None:  # reconfigure: the engaged controller's problem
        if previous is None:
            raise InputError("reconfigure: no controller engaged to redesign")
        reg0 = previous.regulator
        at = np.array([t])
        regulate: dict[str, Any] = {k: float(f(at)[0]) for k, f in previous.references.items()}
        values = sorted({*reg0.w.tolist(), *(float(e["w"]) for e in reg0.excluded
                                              if "w" in e)})  # fmt: skip
        schedule = (reg0.schedule_variable, values)
        spec = spec.model_copy(
            update={"method": reg0.method, "weights": spec.weights or reg0_weights(reg0)}
        )
    else:
        regulate = dict(spec.regulate)
        ((name, values),) = spec.schedule.items()
        schedule = (name, values)
    outputs = None
    reg_values: dict[str, float] = {}
    for k, v in regulate.items():
        if v == "trim":
            if trim_outputs is None or k not in trim_outputs:
                raise InputError(f"controller regulate.{k}: 'trim' needs an initial trim")
            reg_values[k] = float(trim_outputs[k])
        elif v == "current":
            if outputs is None:
                y = model.sim.output_vector(x, u, model.sim.param_vector(params))
                outputs = dict(zip(model.sim.outputs, y.tolist(), strict=True))
            if k not in outputs:
                raise InputError(f"controller regulate.{k}: not an output of {model.name!r}")
            reg_values[k] = float(outputs[k])
        else:
            reg_values[k] = setpoint_value(k, v, f"controller regulate.{k}")
    failure = failure_from_params(model, params)
    altitude = spec.altitude if spec.altitude is not None else float(x[model.sim.index_x["h"]])
    sched_name, sched_values = schedule
    eff = sched_name[: -len(".position")] if sched_name.endswith(".position") else None
    if eff is not None and eff in failure.stuck:
        # scheduled on the stuck position: designed from the middle of the schedule, so the
        # regulator does not depend on where the surface stuck in this run (sweeps share it)
        from upsetlab.control import Failure

        mid = float(sorted(sched_values)[len(sched_values) // 2])
        d = failure.to_dict()
        d["stuck"] = {**d["stuck"], eff: mid}
        failure = Failure.from_dict(d)
    key = _design_key(model, spec, reg_values, failure, altitude)
    if key in _REGULATORS:
        return _REGULATORS[key], "designed (cached)", notes
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", UpsetlabWarning)
        reg = design_regulator(model, reg_values, schedule, failure=failure, free=spec.free,
                               altitude=altitude, method=spec.method,
                               antiwindup_time=spec.antiwindup_time,
                               weights=spec.weights)  # fmt: skip
    notes += [str(w.message) for w in caught if issubclass(w.category, UpsetlabWarning)]
    if len(_REGULATORS) > 64:
        _REGULATORS.clear()
    _REGULATORS[key] = reg
    return reg, f"designed at t={t:g} s for {failure.describe()}", notes


def reg0_weights(reg) -> dict[str, Any] | None:
    """The design weights of a regulator, as overrides (None when they are the defaults)."""
    from upsetlab.control.design import DEFAULT_WEIGHTS

    w = {k: v for k, v in (reg.weights or {}).items() if k in DEFAULT_WEIGHTS}
    return w or None


#: Closed loops built here compute the outputs of their runs by compiled C (sweeps and
#: batches turn it on: one more C build per loop, then about 5x faster outputs).
COMPILED_OUTPUTS = {"on": False}


def loop_for(model, regulator):
    """The compiled closed loop of ``regulator`` around ``model`` (kept per regulator)."""
    from upsetlab.control import closed_loop

    key = id(regulator)
    hit = _LOOPS.get(key)
    if hit is None or hit[0] is not regulator or hit[1].aircraft is not model:
        if len(_LOOPS) > 16:
            _LOOPS.clear()
        hit = (regulator, closed_loop(model, regulator))
        _LOOPS[key] = hit
    hit[1].compiled_outputs = COMPILED_OUTPUTS["on"]
    return hit[1]


def mismatch_warning(model, regulator, params) -> str | None:
    """A note when a loaded controller was designed for another failure than the present one."""
    now = failure_from_params(model, params)
    if set(now.unavailable()) != set(regulator.failure.unavailable()):
        return (f"controller designed for {regulator.failure.describe()}, the aircraft has "
                f"{now.describe()}")  # fmt: skip
    return None


def initial_integrators(loop, x: np.ndarray, u_last: np.ndarray, refs: np.ndarray,
                        params: np.ndarray, bumpless: bool) -> np.ndarray:  # fmt: skip
    """Integrator states at engagement: zero, or (bumpless) those that make the law's first
    commands equal the effectors' last commands."""
    r = loop.regulator.r
    xi = np.zeros(r)
    if not bumpless:
        return xi
    sysm = loop.sim
    nu = len(refs)
    xc = np.concatenate([x, xi])
    y0 = sysm.output_vector(xc, refs[:nu], params)
    idx = [sysm.outputs.index(f"{n}_cmd") for n in loop.regulator.free]
    ac = loop.aircraft
    want = np.array([u_last[ac.controls.index(n)] for n in loop.regulator.free])
    # the law is affine in xi (LQI: u = ... + Ki xi; NDI: through nu, also affine)
    M = np.empty((len(idx), r))
    for j in range(r):
        e = np.zeros(r)
        e[j] = 1.0
        M[:, j] = sysm.output_vector(np.concatenate([x, e]), refs[:nu], params)[idx] - y0[idx]
    return np.linalg.lstsq(M, want - y0[idx], rcond=None)[0]


def sensor_noise(sc: Scenario, duration: float) -> tuple[np.ndarray, np.ndarray] | None:
    """Seeded sensor-noise table ``(times, 8 x len(times))`` over the run, or None."""
    s = sc.sensors
    if s is None or not any(v > 0 for v in s.noise.values()):
        return None
    ts = s.sample_time or sc.end.dt
    n = int(math.ceil(duration / ts)) + 2
    times = np.arange(n) * ts
    # a stream of its own (the turbulence of the same seed uses others)
    rng = np.random.default_rng(np.random.SeedSequence(sc.seed, spawn_key=(0x5E45,)))
    white = rng.standard_normal((len(FED_BACK), n))
    sig = np.array([s.noise.get(k, 0.0) for k in FED_BACK])
    return times, white * sig[:, None]


def simulate_closed(
    eng: Engagement, x0: np.ndarray, t0: float, duration: float, *, dt: float,
    params: Mapping[str, float], stop_at_ground: bool,
    noise: tuple[np.ndarray, np.ndarray] | None, delay: float,
    history: tuple[np.ndarray, np.ndarray] | None,
):  # fmt: skip
    """One closed-loop segment from ``t0`` (absolute time) for ``duration`` s.

    Returns ``(time, channels, stop_reason, last_state)`` with ``time`` relative to ``t0``.
    ``history`` ``(times, N x 8)``: the fed-back states of the run so far at absolute times
    (what the delayed measurements read at the start of the segment).
    """
    from upsetlab.sim import simulate

    loop = eng.loop
    reg = loop.regulator
    refs = {f"{k}_ref": (lambda t, f=f: f(np.asarray(t, dtype=float) + t0))
            for k, f in eng.references.items()}  # fmt: skip
    if noise is None and delay <= 0:
        res = simulate(loop, x0, refs, duration, dt=dt, params=params,
                       stop_at_ground=stop_at_ground)  # fmt: skip
        return res.time, _closed_channels(res, reg), res.stop_reason, _last(res, loop.sim)
    sensed = loop.with_sensors(delayed=delay > 0)
    ctrl: dict[str, Any] = dict(refs)
    for j, n in enumerate(FED_BACK):
        if noise is not None:
            tn, vn = noise
            ctrl[f"noise_{n}"] = lambda t, v=vn[j], tn=tn: np.interp(np.asarray(t) + t0, tn, v)
        else:
            ctrl[f"noise_{n}"] = 0.0
    if delay <= 0:
        res = simulate(sensed, x0, ctrl, duration, dt=dt, params=params,
                       stop_at_ground=stop_at_ground)  # fmt: skip
        return res.time, _closed_channels(res, reg), res.stop_reason, _last(res, sensed.sim)
    # delayed: windows one delay long, each measuring the states of the window before
    n_steps = int(round(duration / dt))
    k_win = max(1, int(round(delay / dt)))
    ix = [sensed.sim.index_x[n] for n in FED_BACK]
    # the fed-back states over time (before the segment: the run so far), grown window by window
    h_t, h_x = history if history is not None else (np.array([t0]), x0[ix][None, :])
    cap = h_t.size + n_steps + 1
    tbuf, xbuf = np.empty(cap), np.empty((cap, len(FED_BACK)))
    nb = h_t.size
    tbuf[:nb], xbuf[:nb] = h_t, h_x
    times, chans = [], []
    x = x0
    done = 0
    reason = "end time reached"
    flags: list = []
    while done < n_steps:
        n = min(k_win, n_steps - done)
        ta = t0 + done * dt
        lo = max(0, int(np.searchsorted(tbuf[:nb], ta - delay - dt)) - 1)
        tab_t = tbuf[lo:nb] - (ta - delay)  # window time at which each sample is measured
        c = dict(ctrl)
        for j, name in enumerate(FED_BACK):
            c[f"meas_{name}"] = (tab_t, xbuf[lo:nb, j]) if tab_t.size > 1 else float(
                xbuf[nb - 1, j])  # fmt: skip
            if noise is not None:
                tn, vn = noise
                c[f"noise_{name}"] = (tn - ta, vn[j])
        for k, f in eng.references.items():
            c[f"{k}_ref"] = lambda t, f=f, ta=ta: f(np.asarray(t, dtype=float) + ta)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", UpsetlabWarning)
            # (a one-step run is taken as the first step of two: simulate needs two)
            res = simulate(sensed, x, c, max(n, 2) * dt, dt=dt, params=params,
                           stop_at_ground=stop_at_ground)  # fmt: skip
            if n == 1 and res.time.size > 2:
                res = _first_step(res)
        flags = list(caught)
        skip = 1 if times else 0
        times.append(res.time[skip:] + done * dt)
        chans.append({k: v[skip:] for k, v in _closed_channels(res, reg).items()})
        new_t = res.time[1:] + ta
        m = new_t.size
        tbuf[nb : nb + m] = new_t
        xbuf[nb : nb + m] = np.column_stack([res.states[nm][1:] for nm in FED_BACK])
        nb += m
        x = _last(res, sensed.sim)
        done += n
        if res.stop_reason != "end time reached":
            reason = res.stop_reason.replace(f"t={res.time[-1]:.6g}",
                                             f"t={res.time[-1] + (done - n) * dt:.6g}")  # fmt: skip
            break
    for w in flags:  # the last window's flags stand for the segment's
        warnings.warn(str(w.message), UpsetlabWarning, stacklevel=2)
    t = np.concatenate(times)
    channels = {k: np.concatenate([c[k] for c in chans]) for k in chans[0]}
    return t, channels, reason, x


def _first_step(res):
    """A run cut to its first step (samples 0 and 1)."""
    from upsetlab.sim.simulate import SimulationResult

    return SimulationResult(time=res.time[:2], states={k: v[:2] for k, v in res.states.items()},
                            stop_reason=res.stop_reason, method=res.method, model=res.model,
                            outputs_fn=lambda: {k: v[:2] for k, v in res.channels.items()},
                            status=res.status)  # fmt: skip


def _last(res, sysm) -> np.ndarray:
    return np.array([res.states[n][-1] for n in sysm.states])


def _closed_channels(res, reg) -> dict[str, np.ndarray]:
    """A closed-loop run's channels named as an open-loop run's, plus the controller's."""
    ch = res.channels
    out = {k: v for k, v in ch.items() if not k.endswith("_ref_cmd")
           and not k.startswith(("noise_", "meas_"))}  # fmt: skip
    for k in reg.regulated:
        out[f"{k}_ref"] = ch[f"{k}_ref_cmd"]
    return out


__all__ = [
    "FED_BACK",
    "Engagement",
    "failure_from_params",
    "initial_integrators",
    "loop_for",
    "resolve_controller",
    "sensor_noise",
    "setpoint_value",
    "simulate_closed",
]
