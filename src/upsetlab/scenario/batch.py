"""Many scenarios in lockstep: the runs of a sweep batched through one compiled map per system.

:func:`run_scenarios` runs a list of scenarios of one aircraft as :func:`run_scenario` runs
each, but advances all of them together: the run is cut at every event time of any scenario,
and between two such times the runs that fly the same system (the open-loop aircraft, or one
closed loop: the same regulator) are integrated by one :func:`upsetlab.sim.simulate_batch`
call (the compiled RK4 step mapped over the runs and accumulated over the steps: no Python per
run or per step). Each run keeps its own parameters (failures), commands, set points and
sensor noise. Trims of equal initial conditions are solved once.

Per step the arithmetic is that of a single run; only the times at which the commands and
the noise are sampled are formed from other segment starts, so a batched run agrees with
:func:`run_scenario` to rounding (about 1e-12 relative), not bit for bit. Transport delays on
the sensors are not batched (:class:`~upsetlab.errors.InputError`: run those one by one).
"""

from __future__ import annotations

import json
import time
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from upsetlab.errors import InputError
from upsetlab.scenario.spec import CONTROL_ACTIONS, FAILURE_ACTIONS, Scenario


class _Run:
    """One scenario's state while the batch advances."""

    def __init__(self, sc: Scenario, model, params, x, base, tr_info, controllers) -> None:
        from upsetlab.scenario.runner import _commands, _Loop

        self.sc, self.model, self.params, self.x = sc, model, params, x
        self.tr_info = tr_info
        self.commands = _commands(model, sc, base)
        self.loop = _Loop(model, sc, base, tr_info, controllers)
        self.times: list[np.ndarray] = []
        self.chans: list[dict[str, np.ndarray]] = []
        self.events: list[dict[str, Any]] = []
        self.stop = "end time reached"
        self.done = False
        self.wall0 = time.perf_counter()


def run_scenarios(
    scenarios: Sequence[Scenario], *, controllers: Mapping[str, Any] | None = None
) -> list:
    """Run scenarios of one aircraft in lockstep (see the module docstring).

    Parameters
    ----------
    scenarios
        Scenarios with the same ``aircraft`` entry and step ``end.dt`` (their timelines,
        initial conditions, failures, controllers, set points, seeds may all differ).
    controllers
        Regulators by id for ``store:`` controllers (as for :func:`run_scenario`).

    Returns
    -------
    list of ScenarioResult
        In the order of ``scenarios``; ``wall_seconds`` of each is the batch's wall time.

    Raises
    ------
    InputError
        For scenarios of different aircraft or steps, or with sensor delays.
    """

    scs = list(scenarios)
    if not scs:
        return []
    first = scs[0]
    for i, sc in enumerate(scs):
        if sc.aircraft != first.aircraft or sc.end.dt != first.end.dt:
            raise InputError(f"scenarios[{i}]: a batch flies one aircraft with one step "
                             "(aircraft and end.dt as scenarios[0])")  # fmt: skip
        if sc.sensors is not None and sc.sensors.delay > 0:
            raise InputError(f"scenarios[{i}]: sensor delays are not batched (run_scenario)")
    from upsetlab.scenario import engage

    was = engage.COMPILED_OUTPUTS["on"]
    engage.COMPILED_OUTPUTS["on"] = True  # closed-loop outputs by compiled C
    try:
        return _run_all(scs, controllers)
    finally:
        engage.COMPILED_OUTPUTS["on"] = was


def _run_all(scs: list[Scenario], controllers) -> list:
    from upsetlab.scenario.runner import _apply, _check_names, _commands, _finish, _initial, _model
    from upsetlab.sim.batch import simulate_batch

    first = scs[0]
    wall0 = time.perf_counter()
    model, params0 = _model(first)
    _check_names(model, params0, "parameter", "aircraft.set")
    for name, pos in first.aircraft.stuck.items():
        _check_names(model, [name], "effector", f"aircraft.stuck.{name}")
        params0[f"{name}.stuck"], params0[f"{name}.position"] = 1.0, pos
    trims: dict[str, tuple] = {}
    runs = []
    for sc in scs:
        key = json.dumps(sc.initial.model_dump(mode="json"), sort_keys=True)
        if key not in trims:
            trims[key] = _initial(model, sc, dict(params0))
        x, base, tr = trims[key]
        runs.append(_Run(sc, model, dict(params0), x.copy(), base, tr, controllers))
    dt = first.end.dt
    cuts = sorted({0.0} | {ev.at for sc in scs for ev in sc.timeline if ev.action != "command"}
                  | {sc.end.duration for sc in scs})  # fmt: skip
    for t0, t1 in zip(cuts[:-1], cuts[1:], strict=True):
        groups: dict[int, tuple[Any, list[_Run]]] = {}
        for run in runs:
            if run.done or run.sc.end.duration <= t0 + dt / 2:
                continue
            at_t0 = [e for e in run.sc.timeline if e.at == t0 and e.action != "command"]
            for ev in (e for e in at_t0 if e.action in FAILURE_ACTIONS):
                run.events.append(_apply(model, ev, run.params, run.x,
                                         run.loop.current_commands(run.commands)))  # fmt: skip
            for ev in (e for e in at_t0 if e.action in CONTROL_ACTIONS):
                run.events.append(run.loop.switch(ev, run.x, run.params))
                if ev.action == "disengage":
                    run.commands = _commands(model, run.sc, run.loop.held(), after=t0)
            eng = run.loop.engaged
            system = (
                model
                if eng is None
                else (eng.loop.with_sensors(False) if run.loop.noise is not None else eng.loop)
            )
            groups.setdefault(id(system), (system, []))[1].append(run)  # fmt: skip
        if t1 - t0 < dt / 2:
            continue
        for system, members in groups.values():
            X0, ctrls, prms = [], [], []
            for run in members:
                eng = run.loop.engaged
                if eng is None:
                    X0.append(run.x)
                    ctrls.append({n: (lambda t, f=f, t0=t0: f(np.asarray(t, dtype=float) + t0))
                                  for n, f in run.commands.items()})  # fmt: skip
                else:
                    X0.append(np.concatenate([run.x, run.loop.xi]))
                    ctrls.append(_closed_inputs(run, t0))
                prms.append(run.params)
            res = simulate_batch(system, np.vstack(X0), ctrls, t1 - t0, dt=dt, params=prms,
                                 stop_at_ground=first.end.stop_at_ground)  # fmt: skip
            for i, run in enumerate(members):
                _take(run, res.run(i), t0, model.sim.nx, system.sim.states)
    out = []
    wall = time.perf_counter() - wall0
    for run in runs:
        r = _finish(run.sc, model, run.times, run.chans, run.events, run.stop, run.tr_info,
                    run.loop, run.wall0)  # fmt: skip
        r.wall_seconds = wall
        out.append(r)
    return out


def _closed_inputs(run: _Run, t0: float) -> dict[str, Any]:
    """Set points (and sensor noise) of a closed-loop segment from ``t0``, as functions of the
    segment's time."""
    from upsetlab.scenario.engage import FED_BACK

    eng = run.loop.engaged
    c: dict[str, Any] = {f"{k}_ref": (lambda t, f=f: f(np.asarray(t, dtype=float) + t0))
                         for k, f in eng.references.items()}  # fmt: skip
    if run.loop.noise is not None:
        tn, vn = run.loop.noise
        for j, n in enumerate(FED_BACK):
            c[f"noise_{n}"] = lambda t, v=vn[j]: np.interp(np.asarray(t) + t0, tn, v)
    return c


def _take(run: _Run, res, t0: float, nx: int, states) -> None:
    """Append a batch segment to a run (as :func:`run_scenario` appends its segments)."""
    from upsetlab.scenario.engage import _closed_channels

    eng = run.loop.engaged
    if eng is None:
        ch = res.channels
        run.x = np.array([res.states[n][-1] for n in run.model.sim.states])
    else:
        ch = _closed_channels(res, eng.regulator)
        last = np.array([res.states[n][-1] for n in states])
        run.loop.xi = last[nx:]
        run.x = last[:nx]
    skip = 1 if run.times else 0
    run.times.append(res.time[skip:] + t0)
    run.chans.append({n: v[skip:] for n, v in ch.items()})
    run.loop.record(run.chans[-1])
    reason = res.stop_reason
    if reason != "end time reached":
        run.stop = (
            f"ground contact at t={res.time[-1] + t0:.6g} s"
            if "ground" in reason
            else reason.replace(f"t={res.time[-1]:.6g}", f"t={res.time[-1] + t0:.6g}")
        )
        run.done = True


__all__ = ["run_scenarios"]
