"""Run a scenario: trim, upset, a timeline of failures and pilot inputs, metrics.

:func:`run_scenario` compiles the aircraft once (failures are parameters of the compiled
model: ``<effector>.stuck/.position/.effectiveness``, ``<engine>.factor``, any other
parameter such as ``damage.<case>``), trims the initial steady motion, applies the upset, and
integrates the run in segments between the events that change a parameter (RK4 at the
scenario's step, each segment starting from the last state of the one before), with the
pilot's commands as functions of time. The result, :class:`ScenarioResult`, has every channel
over the whole run, the events as they happened (a surface stuck "at its current position"
records the position), the stop reason, and the recovery metrics.
"""

from __future__ import annotations

import hashlib
import json
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import numpy as np

from upsetlab.errors import ConvergenceError, InputError
from upsetlab.scenario.metrics import PassCriteria, RecoveryCriterion, RecoveryMetrics
from upsetlab.scenario.spec import CONTROL_ACTIONS, FAILURE_ACTIONS, UPSETS, Event, Scenario


@dataclass
class ScenarioResult:
    """A scenario run: channels over time, events, stop reason, metrics."""

    name: str
    scenario_hash: str
    model: str
    time: np.ndarray
    channels: dict[str, np.ndarray]
    events: list[dict[str, Any]]
    stop_reason: str
    metrics: RecoveryMetrics
    trim: dict[str, Any] | None = None
    wall_seconds: float = 0.0
    warnings: list[str] = field(default_factory=list)

    @property
    def status(self) -> int:
        """0: ran to the end; 1: stopped early (ground contact)."""
        return 0 if self.stop_reason == "end time reached" else 1

    @property
    def success(self) -> bool:
        """True when the run passed its criteria (or ran to the end when it has none)."""
        return bool(self.metrics.passed) if self.metrics.passed is not None else self.status == 0

    @property
    def message(self) -> str:
        failures = "; ".join(self.metrics.failures)
        return self.stop_reason + (f"; failed: {failures}" if failures else "")

    def __getitem__(self, name: str) -> np.ndarray:
        return self.channels[name]

    def to_dict(self) -> dict[str, Any]:
        """Plain data (channels as lists)."""
        from upsetlab.results import jsonable

        return jsonable({
            "name": self.name, "scenario_hash": self.scenario_hash, "model": self.model,
            "status": self.status, "success": self.success, "message": self.message,
            "stop_reason": self.stop_reason, "events": self.events, "trim": self.trim,
            "metrics": self.metrics.to_dict(), "wall_seconds": self.wall_seconds,
            "warnings": self.warnings, "time": self.time, "channels": self.channels,
        })  # fmt: skip

    def to_dataframe(self):
        """Channels as a DataFrame indexed by time."""
        import pandas as pd

        return pd.DataFrame(self.channels, index=pd.Index(self.time, name="time"))

    def html(self, path: str | Path | None = None, **kw: Any) -> str:
        """The animated 3D view (:func:`upsetlab.viz.trajectory3d.trajectory_html`)."""
        from upsetlab.viz.trajectory3d import trajectory_html

        return trajectory_html(self, path, title=kw.pop("title", f"upsetlab: {self.name}"), **kw)

    def plot(self, channels=None, *, path: str | Path | None = None, limits=None):
        """Stacked time histories with the events marked (see :func:`plot_time_histories`)."""
        from upsetlab.viz.timehistory import plot_time_histories

        return plot_time_histories(self, channels, path=path, limits=limits,
                                   events=self.events)  # fmt: skip


def scenario_hash(sc: Scenario) -> str:
    """Content hash of a scenario (16 hex digits of SHA-256 of its canonical JSON)."""
    text = json.dumps(sc.to_dict(), sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _model(sc: Scenario):
    """The compiled model (the catalog's cached one unless xcg/weight change the spec)."""
    from upsetlab.catalog import load_model
    from upsetlab.model.compiled import compile_model
    from upsetlab.modifications import apply_parameters

    model = load_model(sc.aircraft.model)
    spec, params = apply_parameters(model.spec, sc.aircraft.set, field="aircraft.set")
    if spec is model.spec:  # no xcg/weight: the catalog's compiled model serves
        return model, params
    return compile_model(spec), params


def _check_names(model, names, what: str, field_: str) -> None:
    valid = {"effector": model.controls, "engine": [e.name for e in model.spec.engines],
             "parameter": model.sim.params}[what]  # fmt: skip
    for n in names:
        if n not in valid:
            from upsetlab.model.inputs import compact_names

            article = "an" if what[0] == "e" else "a"
            raise InputError(f"{field_}: {n!r} is not {article} {what} of {model.name!r} "
                             f"(expected one of {compact_names(valid)})")  # fmt: skip


def _check_timeline(model, sc: Scenario) -> None:
    """Every name and value of ``aircraft.stuck`` and the timeline, checked before the run
    starts (a bad event late in a long run is refused at once, not when it is reached)."""
    from upsetlab.model.inputs import check_parameter, check_parameters

    if sc.initial.trim is not None:  # a trim below the atmosphere was only flagged
        check_parameter("altitude", sc.initial.trim.altitude, field="initial.trim.altitude",
                        atmosphere=model.spec.atmosphere.model, steady=True)  # fmt: skip

    def within(name: str, pos: float, field_: str) -> None:
        e = model.spec.effector(name)
        if not e.min <= pos <= e.max:
            raise InputError(f"{field_}: position {pos:.6g} is beyond the limits of {name} "
                             f"(expected a position in [{e.min:.6g}, {e.max:.6g}])")  # fmt: skip

    for name, pos in sc.aircraft.stuck.items():
        _check_names(model, [name], "effector", f"aircraft.stuck.{name}")
        within(name, pos, f"aircraft.stuck.{name}")
    for ev in sc.timeline:
        where = f"timeline {ev.action} at t={ev.at}"
        if ev.stuck is not None:
            _check_names(model, ev.stuck, "effector", where)
            for name, pos in ev.stuck.items():
                if pos != "current":
                    within(name, float(pos), f"{where} {name}")
        elif ev.effectiveness is not None or ev.lost is not None:
            _check_names(model, ev.effectiveness or ev.lost, "effector", where)
        elif ev.engine_out is not None:
            _check_names(model, ev.engine_out, "engine", where)
        elif ev.set is not None:
            _check_names(model, ev.set, "parameter", where)
            check_parameters(ev.set, field=where)
        for name, cmd in (ev.command or {}).items():
            if name not in model.controls:
                _check_setpoint_name(model, name)
                continue
            f = f"timeline command {name}"
            ramp, doublet = getattr(cmd, "ramp", None), getattr(cmd, "doublet", None)
            parts = (("step", getattr(cmd, "step", None)), ("value", getattr(cmd, "value", None)),
                     ("ramp.to", getattr(ramp, "to", None)),
                     ("doublet.amplitude", getattr(doublet, "amplitude", None)))  # fmt: skip
            for part, v in parts:
                if v is not None:
                    _effector_value(model, name, v, f"{f}.{part}")


def _effector_value(model, name: str, value: Any, field_: str) -> float:
    """A command or position for an effector, in its own unit (angle, throttle, force)."""
    if isinstance(value, int | float) and not isinstance(value, bool):
        return float(value)
    from upsetlab.model.units import parse_quantity

    e = model.spec.effector(name)
    v, dim = parse_quantity(str(value), field=field_)
    want = {"angle": "angle", "force": "force", "none": "none"}.get(e.unit, e.unit)
    if dim is not None and dim != want:
        raise InputError(f"{field_}: {value!r} is a {dim} (expected {name}'s unit: {want})")
    return v


def _command_signal(model, ev: Event, name: str, cmd,
                    value=None) -> Callable[[np.ndarray], np.ndarray]:  # fmt: skip
    """The increment a relative command (``step`` or ``doublet``) adds from its event on."""
    value = value or (lambda n, v, f: _effector_value(model, n, v, f))
    t0 = ev.at
    f = f"timeline command {name}"
    if hasattr(cmd, "step"):
        d = value(name, cmd.step, f + ".step")
        return lambda t: np.where(t >= t0, d, 0.0)
    a = value(name, cmd.doublet.amplitude, f + ".doublet.amplitude")
    w = cmd.doublet.width
    return lambda t: np.where((t >= t0) & (t < t0 + w), a,
                              np.where((t >= t0 + w) & (t < t0 + 2 * w), -a, 0.0))  # fmt: skip


def _commands(model, sc: Scenario, base: dict[str, float], *, after: float = 0.0,
              names=None, value=None) -> dict[str, Callable]:  # fmt: skip
    """Each effector's command as a function of time: the initial command, then the events
    (those at or after ``after``). With ``names`` and ``value``: the same for set points."""
    names = tuple(model.controls) if names is None else tuple(names)
    value = value or (lambda n, v, f: _effector_value(model, n, v, f))
    pieces: dict[str, list] = {n: [] for n in names}
    for ev in sc.timeline:
        for name, cmd in (ev.command or {}).items():
            if name in model.controls or names != tuple(model.controls):
                if name in pieces and ev.at >= after - 1e-12:
                    pieces[name].append((ev, cmd))
            else:
                _check_setpoint_name(model, name)
    out = {}
    for name in names:
        level = base.get(name, 0.0)
        funcs: list[Callable] = []
        for ev, cmd in sorted(pieces[name], key=lambda p: p[0].at):
            f = f"timeline command {name}"
            if hasattr(cmd, "value") or hasattr(cmd, "ramp"):
                # absolute commands: the level before the event is replaced from there on
                target = value(name, cmd.value if hasattr(cmd, "value") else cmd.ramp.to, f)
                t0, dur = ev.at, (cmd.ramp.duration if hasattr(cmd, "ramp") else 0.0)
                prev = list(funcs)
                start_level = level

                def absolute(t, t0=t0, dur=dur, target=target, prev=prev, lv=start_level):
                    before = lv + sum(g(t) for g in prev)
                    frac = np.clip((t - t0) / dur, 0.0, 1.0) if dur > 0 else (t >= t0) * 1.0
                    return (1 - frac) * before + frac * target

                level, funcs = 0.0, [absolute]
            else:
                funcs.append(_command_signal(model, ev, name, cmd, value))
        lv, fs = level, tuple(funcs)
        out[name] = (lambda t, lv=lv, fs=fs: lv + sum(g(np.asarray(t, dtype=float)) for g in fs)
                     + 0.0 * np.asarray(t, dtype=float))  # fmt: skip
    return out


def _check_setpoint_name(model, name: str) -> None:
    """A command name that is not an effector must be a regulated variable (a set point)."""
    from upsetlab.analysis.variables import KINDS

    if name not in KINDS:
        raise InputError(f"timeline command {name!r}: not an effector of {model.name!r} "
                         f"({', '.join(model.controls)}) nor a regulated variable (set point: "
                         "V, gamma, psi_dot, beta, ...)")  # fmt: skip


def _initial(model, sc: Scenario, params: dict[str, float]):
    """Initial simulation state, initial commands, and the trim (or None)."""
    from upsetlab.analysis import motions as mo
    from upsetlab.analysis.trim import trim
    from upsetlab.sim.simulate import initial_state

    init = sc.initial
    tr_info = None
    if init.trim is not None:
        t = init.trim
        if t.turn_rate is not None or t.bank is not None:
            motion = mo.turn(t.V, t.turn_rate, bank=t.bank, gamma=t.gamma, altitude=t.altitude)
        elif t.sideslip is not None:
            motion = mo.sideslip(t.V, t.sideslip, gamma=t.gamma, altitude=t.altitude)
        elif t.gamma != 0.0:
            motion = mo.climb(t.V, t.gamma, altitude=t.altitude)
        else:
            motion = mo.level(t.V, t.altitude)
        tr = trim(model, motion, params=params)
        if not tr.converged:
            raise ConvergenceError(f"initial.trim: the trim did not converge ({tr.message})")
        controls = dict(tr.controls)
        for k, v in init.controls.items():
            _check_names(model, [k], "effector", f"initial.controls.{k}")
            controls[k] = _effector_value(model, k, v, f"initial.controls.{k}")
        x = tr.sim_state()
        named = dict(zip(model.sim.states, x.tolist(), strict=True))
        over = {**(UPSETS[init.upset] if init.upset else {}), **init.state}
        if over:
            Vab = {"V": tr.outputs["V"], "alpha": tr.outputs["alpha"], "beta": tr.outputs["beta"]}
            if any(k in over for k in ("u", "v", "w")):
                vel = {k: over.pop(k, named[k]) for k in ("u", "v", "w")}
            else:
                Vab.update({k: over.pop(k) for k in ("V", "alpha", "beta") if k in over})
                vel = {
                    "u": Vab["V"] * math.cos(Vab["alpha"]) * math.cos(Vab["beta"]),
                    "v": Vab["V"] * math.sin(Vab["beta"]),
                    "w": Vab["V"] * math.sin(Vab["alpha"]) * math.cos(Vab["beta"]),
                }
            named.update(vel)
            named.update(over)
            x = model.sim.vector("x", named)
        tr_info = tr.to_dict()
    else:
        controls = {}
        for k, v in init.controls.items():
            _check_names(model, [k], "effector", f"initial.controls.{k}")
            controls[k] = _effector_value(model, k, v, f"initial.controls.{k}")
        x = initial_state(model, dict(init.state), controls, params)
    return x, controls, tr_info


def run_scenario(
    scenario: Scenario | str | Path, *, progress=None, controllers=None
) -> ScenarioResult:
    """Run a scenario (a :class:`~upsetlab.scenario.spec.Scenario` or a file path).

    Parameters
    ----------
    scenario
        The scenario, or the path of its file.
    progress
        Called with the fraction of simulated time done.
    controllers
        Regulators by id for controllers given as ``store: <id>`` (the CLI reads them from
        the result store).

    Returns
    -------
    ScenarioResult
    """
    from upsetlab.scenario.disturbances import scenario_disturbances
    from upsetlab.sim import simulate

    sc = scenario if isinstance(scenario, Scenario) else Scenario.load(scenario)
    wall0 = time.perf_counter()
    model, params = _model(sc)
    _check_names(model, params, "parameter", "aircraft.set")
    _check_timeline(model, sc)
    for name, pos in sc.aircraft.stuck.items():
        params[f"{name}.stuck"], params[f"{name}.position"] = 1.0, pos
    x, base, tr_info = _initial(model, sc, params)
    dist = scenario_disturbances(sc, model, x)  # wind and gusts: inputs of the equations
    x = dist.initial_state(model, x)
    commands = _commands(model, sc, base)
    dt, T = sc.end.dt, sc.end.duration
    # parameter-changing and controller events split the run into segments
    changes = sorted({ev.at for ev in sc.timeline if ev.action != "command"} | {0.0})
    bounds = [*changes, T]
    loop = _Loop(model, sc, base, tr_info, controllers)
    loop.dist = dist
    times, chans, events = [], [], []
    stop = "end time reached"
    for k, t0 in enumerate(bounds[:-1]):
        at_t0 = [e for e in sc.timeline if e.at == t0 and e.action != "command"]
        for ev in (e for e in at_t0 if e.action in FAILURE_ACTIONS):
            events.append(_apply(model, ev, params, x, loop.current_commands(commands)))
        for ev in (e for e in at_t0 if e.action in CONTROL_ACTIONS):
            events.append(loop.switch(ev, x, params))
            if ev.action == "disengage":
                commands = _commands(model, sc, loop.held(), after=t0)
        t1 = bounds[k + 1]
        if t1 - t0 < dt / 2:
            continue
        if loop.engaged is None:
            ctrl = {n: (lambda t, f=f, t0=t0: f(np.asarray(t, dtype=float) + t0))
                    for n, f in commands.items()}  # fmt: skip
            res = simulate(model, x, ctrl, t1 - t0, dt=dt, params=params,
                           stop_at_ground=sc.end.stop_at_ground, **dist.segment(t0))  # fmt: skip
            seg_t, seg_ch, reason = res.time, res.channels, res.stop_reason
            x = np.array([res.states[n][-1] for n in model.sim.states])
        else:
            seg_t, seg_ch, reason, x = loop.simulate(x, t0, t1 - t0, params, times, chans,
                                                         dist.segment(t0))  # fmt: skip
        skip = 1 if times else 0
        times.append(seg_t[skip:] + t0)
        chans.append({n: v[skip:] for n, v in seg_ch.items()})
        loop.record(chans[-1])
        if progress:
            progress(min(1.0, t1 / T))
        if reason != "end time reached":
            stop = reason.replace(f"t={seg_t[-1]:.6g}", f"t={seg_t[-1] + t0:.6g}")
            if "ground" in reason:
                stop = f"ground contact at t={seg_t[-1] + t0:.6g} s"
            break
    return _finish(sc, model, times, chans, events, stop, tr_info, loop, wall0)


def _finish(sc, model, times, chans, events, stop, tr_info, loop, wall0) -> ScenarioResult:
    """The run's channels end to end, its events in time order, the metrics, the result."""
    from upsetlab.scenario.metrics import recovery_metrics

    for ev in sc.timeline:
        if ev.action == "command":
            detail = {k: v.model_dump() for k, v in ev.command.items()}
            events.append({"t": ev.at, "kind": "command", "detail": detail})
    events.sort(key=lambda e: e["t"])
    t = np.concatenate(times)
    channels = _join_channels(chans, loop.active)

    run = SimpleNamespace(time=t, channels=channels, stop_reason=stop)  # what metrics read
    failures = [e["t"] for e in events if e["kind"] in FAILURE_ACTIONS]
    t_start = sc.metrics.t_start if sc.metrics.t_start is not None else (
        failures[0] if failures else 0.0)  # fmt: skip
    t_start = min(t_start, float(t[-1]))
    r = sc.metrics.recovery
    criterion = RecoveryCriterion(bank=r.bank, rate=r.rate, gamma_min=r.gamma_min,
                                  alpha_max=r.alpha_max, hold=r.hold)  # fmt: skip
    criteria = None
    if sc.metrics.pass_ is not None:
        criteria = PassCriteria(**sc.metrics.pass_.model_dump())
    metrics = recovery_metrics(run, model, t_start=t_start, criterion=criterion,
                               criteria=criteria)  # fmt: skip
    return ScenarioResult(
        name=sc.name, scenario_hash=scenario_hash(sc), model=model.name, time=t,
        channels=channels, events=events, stop_reason=stop, metrics=metrics, trim=tr_info,
        wall_seconds=time.perf_counter() - wall0, warnings=loop.notes,
    )  # fmt: skip


def _join_channels(chans: list[dict[str, np.ndarray]], controlled: bool) -> dict:
    """The segments' channels end to end; channels a segment lacks (the controller's in an
    open-loop segment) are NaN there; ``engaged`` is 1 where a controller flew."""
    keys = list(dict.fromkeys(k for c in chans for k in c))
    out = {}
    for k in keys:
        out[k] = np.concatenate([c[k] if k in c else np.full(len(next(iter(c.values()))),
                                                             np.nan) for c in chans])  # fmt: skip
    if controlled:
        flags = [float(any(n.startswith("xi_") for n in c)) for c in chans]
        out["engaged"] = np.concatenate([np.full(len(next(iter(c.values()))), f)
                                         for c, f in zip(chans, flags, strict=True)])  # fmt: skip
    return out


class _Loop:
    """The controller side of a run: which regulator flies, its set points, its state."""

    def __init__(self, model, sc: Scenario, base, tr_info, controllers) -> None:
        from upsetlab.scenario.engage import sensor_noise

        self.model, self.sc = model, sc
        self.engaged = None
        self.xi: np.ndarray | None = None
        self.last_u = np.array([base.get(n, 0.0) for n in model.controls])
        self.trim_outputs = (tr_info or {}).get("outputs")
        self.given = dict(controllers or {})
        self.notes: list[str] = []
        self.active = any(e.action in CONTROL_ACTIONS for e in sc.timeline)
        self.noise = sensor_noise(sc, sc.end.duration) if self.active else None
        self.delay = sc.sensors.delay if sc.sensors is not None else 0.0
        self.dist: Any = None  # the run's wind and gusts (ScenarioDisturbances), if any

    def current_commands(self, commands):
        """Effector commands for "stuck at current": the law's last ones when engaged."""
        if self.engaged is None:
            return commands
        return {n: (lambda t, v=float(v): np.full(np.shape(t), v))
                for n, v in zip(self.model.controls, self.last_u, strict=True)}  # fmt: skip

    def held(self) -> dict[str, float]:
        return dict(zip(self.model.controls, self.last_u.tolist(), strict=True))

    def switch(self, ev: Event, x: np.ndarray, params) -> dict[str, Any]:
        """Engage, reconfigure or disengage at ``ev.at``; the event as it happened."""
        from upsetlab.scenario import engage as eg

        if ev.action == "disengage":
            self.engaged, self.xi = None, None
            return {"t": ev.at, "kind": "disengage", "detail": {"held": self.held()}}
        spec = ev.engage if ev.engage is not None else ev.reconfigure
        if ev.action == "engage" and not spec.given:
            spec = self.sc.controller.model_copy(update={"bumpless": spec.bumpless}) if (
                spec.bumpless) else self.sc.controller  # fmt: skip
        prev = self.engaged if ev.action == "reconfigure" else None
        reg, source, notes = eg.resolve_controller(
            self.model, spec, params=params, x=x, u=self.last_u,
            trim_outputs=self.trim_outputs, base_dir=None, given=self.given,
            previous=prev, t=ev.at)  # fmt: skip
        self.notes += notes
        if spec.file is not None or spec.store is not None:
            msg = eg.mismatch_warning(self.model, reg, params)
            if msg:
                import warnings

                from upsetlab.errors import UpsetlabWarning

                warnings.warn(msg, UpsetlabWarning, stacklevel=3)
                self.notes.append(msg)
        loop = eg.loop_for(self.model, reg)
        if prev is None or spec.given:
            setpoints = dict(reg.setpoints)
        else:  # a redesign: the set points in force (the pilot's commands included) carry over
            at = np.array([ev.at])
            setpoints = {k: float(f(at)[0]) for k, f in prev.references.items()}
        refs = _commands(self.model, self.sc, setpoints, after=ev.at, names=reg.regulated,
                         value=lambda n, v, f: eg.setpoint_value(n, v, f))  # fmt: skip
        self.engaged = eg.Engagement(
            regulator=reg,
            loop=loop,
            spec=spec,
            t=ev.at,
            source=source,
            setpoints=setpoints,
            references=refs,
        )
        zr = np.array([refs[k](np.array([ev.at]))[0] for k in reg.regulated])
        p = loop.sim.param_vector(params)
        d = self._disturbances_at(ev.at, x) if spec.bumpless else None
        self.xi = eg.initial_integrators(loop, x, self.last_u, zr, p, spec.bumpless, d)
        return {"t": ev.at, "kind": ev.action, "detail": self.engaged.event_detail()}

    def _disturbances_at(self, t: float, x: np.ndarray) -> np.ndarray | None:
        """The nine wind and gust inputs at time ``t`` and state ``x`` (None in calm air)."""
        from upsetlab.sim.disturbances import disturbance_inputs

        seg = self.dist.segment(t) if self.dist is not None else {}
        d = disturbance_inputs(**seg) if seg else None
        if d is None:
            return None
        return d.sample(np.array([0.0]), x[None, :], self.model.sim.index_x)[:, 0]

    def simulate(self, x, t0, duration, params, times, chans, disturbances=None):
        """A closed-loop segment; returns ``(t, channels, stop reason, aircraft state)``."""
        from upsetlab.scenario.engage import FED_BACK, simulate_closed

        nx = self.model.sim.nx
        hist = None
        if self.delay > 0 and times:
            tp = np.concatenate(times)
            xp = np.vstack([np.column_stack([c[n] for n in FED_BACK]) for c in chans])
            hist = (tp, xp)
        xc = np.concatenate([x, self.xi])
        t, ch, reason, last = simulate_closed(
            self.engaged, xc, t0, duration, dt=self.sc.end.dt, params=params,
            stop_at_ground=self.sc.end.stop_at_ground, noise=self.noise, delay=self.delay,
            history=hist, disturbances=disturbances)  # fmt: skip
        self.xi = last[nx:]
        return t, ch, reason, last[:nx]

    def record(self, ch: dict[str, np.ndarray]) -> None:
        """Keep the last effector commands (for bumpless engagement, hold, stuck-current)."""
        for i, n in enumerate(self.model.controls):
            v = ch.get(f"{n}_cmd")
            if v is not None and len(v):
                self.last_u[i] = float(v[-1])


def _apply(model, ev: Event, params: dict[str, float], x: np.ndarray, commands) -> dict:
    """Apply a parameter-changing event to ``params``; the event as it happened."""
    detail: dict[str, Any] = {}
    if ev.stuck is not None:
        _check_names(model, ev.stuck, "effector", f"timeline stuck at t={ev.at}")
        for name, pos in ev.stuck.items():
            if pos == "current":
                key = f"{name}_actuator"
                e = model.spec.effector(name)
                if key in model.sim.index_x:  # (a second-order actuator may overshoot: at the stop)
                    pos = float(np.clip(x[model.sim.index_x[key]], e.min, e.max))
                else:
                    pos = float(np.clip(commands[name](np.array([ev.at]))[0], e.min, e.max))
            params[f"{name}.stuck"], params[f"{name}.position"] = 1.0, float(pos)
            detail[name] = float(pos)
    elif ev.effectiveness is not None:
        _check_names(model, ev.effectiveness, "effector", f"timeline effectiveness at t={ev.at}")
        for name, k in ev.effectiveness.items():
            params[f"{name}.effectiveness"] = float(k)
            detail[name] = float(k)
    elif ev.lost is not None:
        _check_names(model, ev.lost, "effector", f"timeline lost at t={ev.at}")
        for name in ev.lost:
            params[f"{name}.effectiveness"] = 0.0
            detail[name] = 0.0
    elif ev.engine_out is not None:
        _check_names(model, ev.engine_out, "engine", f"timeline engine_out at t={ev.at}")
        for name in ev.engine_out:
            params[f"{name}.factor"] = 0.0
            detail[name] = 0.0
    elif ev.set is not None:
        _check_names(model, ev.set, "parameter", f"timeline set at t={ev.at}")
        params.update(ev.set)
        detail = dict(ev.set)
    return {"t": ev.at, "kind": ev.action, "detail": detail}


__all__ = ["ScenarioResult", "run_scenario", "scenario_hash"]
