"""Many simulations in one call: initial states and parameter sets batched through one CasADi map.

:func:`simulate_batch` integrates ``N`` runs of the same model with the fixed-step RK4 of
:func:`upsetlab.sim.simulate.simulate`, all at once: the RK4 step (compiled to C when a C
compiler is present, see :mod:`upsetlab.sim.jit`) is mapped over the runs
(``Function.map``) and accumulated over a chunk of steps (``mapaccum``), so one call advances
every run by a whole chunk and there is no Python per run or per step. Each run sees exactly
the arithmetic of a single :func:`~upsetlab.sim.simulate.simulate` call with the same inputs
(the same compiled step), so batched and single runs agree bit for bit.

Runs that reach the ground (``h <= 0``) or leave the model's domain (non-finite state) end
there, as a single run does (the contact point is interpolated between samples); the batch
keeps integrating them to the common end time, but their samples beyond the stop are
discarded.

Wind and gusts (``wind=``, ``gusts=``: one for every run or one per run, as for
:func:`~upsetlab.sim.simulate.simulate`) run the batch on the disturbed system, held over
each step; a wind that depends on the position is evaluated at every step for the whole block
at once (one vectorized call when the runs share the wind) and the block advances one mapped
step at a time.
"""

from __future__ import annotations

import math
import time as _time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from upsetlab.errors import InputError
from upsetlab.model.compiled import CompiledModel, FastCall
from upsetlab.sim.simulate import (
    ControlSpec,
    SimulationResult,
    _control_sampler,
    initial_state,
    rk4_chunk_function,
    rk4_step_function,
)


@dataclass
class BatchSimulationResult:
    """``N`` simulated trajectories on a common time grid.

    Attributes
    ----------
    time
        ``N x T`` sample times, s (NaN after a run's last sample; a run that stopped at the
        ground has its interpolated contact time as its last sample).
    states
        ``N x T x nx`` states (NaN after a run's last sample), in ``state_names`` order.
    lengths
        Number of samples of each run.
    stop_reasons
        Why each run ended (``"end time reached"``, ``"ground contact at t=..."``, ...).
    controls
        Control name -> ``N x T`` commands at the sample times.
    params
        ``N x np`` parameter vectors of the runs (``param_names`` order).
    integrator
        ``{"path": "jit" | "vm", "reason": ...}``: which code ran the steps.
    """

    model: str
    state_names: tuple[str, ...]
    param_names: tuple[str, ...]
    time: np.ndarray
    states: np.ndarray
    lengths: np.ndarray
    stop_reasons: list[str]
    controls: dict[str, np.ndarray]
    params: np.ndarray
    integrator: dict[str, str] = field(default_factory=dict)
    disturbances: dict[str, np.ndarray] = field(default_factory=dict)
    wall_seconds: float = 0.0
    outputs_fn: Any = field(default=None, repr=False)
    _outputs: dict[str, np.ndarray] | None = field(default=None, repr=False)

    def __len__(self) -> int:
        return int(self.states.shape[0])

    @property
    def success(self) -> bool:
        """True when every run reached the end time."""
        return all(r == "end time reached" for r in self.stop_reasons)

    def channel(self, name: str) -> np.ndarray:
        """``N x T`` samples of a state, an output (``V``, ``alpha``, ...) or ``<effector>_cmd``.

        Raises
        ------
        InputError
            For an unknown channel name.
        """
        if name in self.state_names:
            return self.states[:, :, self.state_names.index(name)]
        if name.endswith("_cmd") and name[:-4] in self.controls:
            return self.controls[name[:-4]]
        if name in self.disturbances:
            return self.disturbances[name]
        if self._outputs is None:
            self._outputs = self.outputs_fn() if self.outputs_fn is not None else {}
        if name in self._outputs:
            return self._outputs[name]
        raise InputError(f"channel: {name!r} is not a state, output or command of the batch")

    def run(self, i: int) -> SimulationResult:
        """Run ``i`` as a :class:`~upsetlab.sim.simulate.SimulationResult`."""
        n = int(self.lengths[i])
        states = {k: self.states[i, :n, j].copy() for j, k in enumerate(self.state_names)}
        for k, v in self.controls.items():
            states[f"{k}_cmd"] = v[i, :n].copy()
        for k, v in self.disturbances.items():
            states[k] = v[i, :n].copy()

        def outputs() -> dict[str, np.ndarray]:
            if self._outputs is None:
                self._outputs = self.outputs_fn() if self.outputs_fn is not None else {}
            return {k: v[i, :n].copy() for k, v in self._outputs.items()}

        return SimulationResult(
            time=self.time[i, :n].copy(),
            states=states,
            stop_reason=self.stop_reasons[i],
            method="rk4",
            model=self.model,
            outputs_fn=outputs,
            integrator=dict(self.integrator),
        )

    def final(self) -> dict[str, np.ndarray]:
        """Last sample of every state of every run (name -> length-N array)."""
        idx = self.lengths - 1
        rows = np.arange(len(self))
        return {k: self.states[rows, idx, j] for j, k in enumerate(self.state_names)}

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready data: one entry per run (time and states as lists)."""
        return {
            "model": self.model,
            "integrator": dict(self.integrator),
            "runs": [
                {
                    "stop_reason": self.stop_reasons[i],
                    "time": self.time[i, : self.lengths[i]].tolist(),
                    "states": {
                        k: self.states[i, : self.lengths[i], j].tolist()
                        for j, k in enumerate(self.state_names)
                    },
                }
                for i in range(len(self))
            ],
        }

    def to_dataframe(self, channels: Sequence[str] | None = None):
        """Long table: one row per run and sample, columns ``run``, ``time`` and the channels.

        Parameters
        ----------
        channels
            Channel names (default: every state and command).
        """
        import pandas as pd

        names = list(channels) if channels is not None else [
            *self.state_names, *(f"{k}_cmd" for k in self.controls)
        ]  # fmt: skip
        mask = np.arange(self.states.shape[1])[None, :] < self.lengths[:, None]
        runs = np.broadcast_to(np.arange(len(self))[:, None], mask.shape)[mask]
        data = {"run": runs, "time": self.time[mask]}
        for k in names:
            data[k] = self.channel(k)[mask]
        return pd.DataFrame(data)


def _per_run(value, n: int, what: str) -> list:
    if value is None or isinstance(value, Mapping):
        return [value] * n
    if isinstance(value, Sequence) and not isinstance(value, str):
        if len(value) != n:
            raise InputError(f"{what}: {len(value)} entries given for {n} runs")
        return list(value)
    raise InputError(f"{what}: expected a mapping (all runs) or a list of mappings (one per run)")


def simulate_batch(
    model: CompiledModel,
    initials: Sequence[Mapping[str, float]] | np.ndarray,
    controls: Mapping[str, ControlSpec] | Sequence[Mapping[str, ControlSpec]] | None = None,
    duration: float = 10.0,
    *,
    dt: float = 0.01,
    params: Mapping[str, float] | Sequence[Mapping[str, float]] | None = None,
    stop_at_ground: bool = True,
    chunk_steps: int = 500,
    jit: bool | None = None,
    threads: int = 1,
    wind: Any = None,
    gusts: Any = None,
) -> BatchSimulationResult:
    """Simulate many runs of one model in one call (RK4, fixed step).

    Parameters
    ----------
    model
        A compiled model.
    initials
        Initial states: a list of named values (one mapping per run, see
        :func:`~upsetlab.sim.simulate.initial_state`) or an ``N x nx`` array of full states.
    controls
        Effector commands: one mapping for every run, or a list with one mapping per run
        (constants, functions of time or ``(times, values)`` tables, as for
        :func:`~upsetlab.sim.simulate.simulate`).
    duration
        Simulated time, s (common to all runs).
    dt
        RK4 step, s.
    params
        Parameter overrides: one mapping for every run, or one mapping per run.
    stop_at_ground
        End each run at ``h = 0`` (contact located between samples).
    chunk_steps
        Most RK4 steps per compiled call (fewer for large batches, to bound memory).
    jit
        As for :func:`~upsetlab.sim.simulate.simulate` (``None``: compiled C when possible).
    threads
        Runs of a block evaluated on this many threads (CasADi ``map`` with ``"thread"``);
        1 (default): serial. The results do not depend on it.
    wind, gusts
        As for :func:`~upsetlab.sim.simulate.simulate`: one for every run, or a list with one
        per run (None entries: calm). Named initial ``V``/``alpha``/``beta`` are relative to
        the mean wind at t = 0.

    Returns
    -------
    BatchSimulationResult

    Raises
    ------
    InputError
        For a bad duration or step, mismatched list lengths, unknown controls or parameters.
    """
    if not (isinstance(duration, int | float) and math.isfinite(duration) and duration > 0):
        raise InputError(f"duration: {duration!r} is not a positive number of seconds")
    if not (isinstance(dt, int | float) and math.isfinite(dt) and 0 < dt <= duration):
        raise InputError(f"dt: {dt!r} must be a positive step no larger than the duration")
    if not (isinstance(chunk_steps, int) and chunk_steps >= 1):
        raise InputError(f"chunk_steps: {chunk_steps!r} is not a positive integer")
    if not (isinstance(threads, int) and threads >= 1):
        raise InputError(f"threads: {threads!r} is not a positive integer")
    sysm = model.sim
    if isinstance(initials, np.ndarray):
        X0 = np.atleast_2d(np.asarray(initials, dtype=float))
        if X0.shape[1] != sysm.nx:
            raise InputError(f"initials: rows of {X0.shape[1]} values, the model has {sysm.nx}")
        n_runs = X0.shape[0]
        init_list = None
    else:
        init_list = list(initials)
        n_runs = len(init_list)
    if n_runs < 1:
        raise InputError("initials: no runs given")
    ctl_list = [dict(c or {}) for c in _per_run(controls, n_runs, "controls")]
    prm_list = _per_run(params, n_runs, "params")
    for c in ctl_list:
        unknown = set(c) - set(model.controls)
        if unknown:
            raise InputError(
                f"controls: {sorted(unknown)[0]!r} is not an effector of {model.name!r} "
                f"(effectors: {', '.join(model.controls)})"
            )
    P = np.column_stack([sysm.param_vector(p) for p in prm_list])  # np x N
    if init_list is not None:
        rows = zip(init_list, ctl_list, prm_list, strict=True)
        X0 = np.vstack([initial_state(model, v, c, p) if isinstance(v, Mapping)
                        else np.asarray(v, dtype=float).ravel() for v, c, p in rows])  # fmt: skip
        if X0.shape[1] != sysm.nx:
            raise InputError(f"initials: rows of {X0.shape[1]} values, the model has {sysm.nx}")
    if not np.all(np.isfinite(X0)):
        raise InputError("initials: some state has non-finite values")
    u_at = _batch_sampler(model, ctl_list, controls)
    dists = _batch_disturbances(wind, gusts, n_runs, duration)
    if dists is not None:
        from upsetlab.sim.simulate import with_mean_wind

        sysm = model.sim_disturbed
        for j, d in enumerate(dists):
            if (
                d is not None
                and init_list is not None
                and isinstance(init_list[j], Mapping)
                and ("V" in init_list[j])
            ):
                X0[j] = with_mean_wind(model, X0[j], d)
    stepwise = dists is not None and any(d is not None and d.state_dependent for d in dists)
    wall0 = _time.perf_counter()
    n_steps = int(round(duration / dt))
    if abs(n_steps * dt - duration) > 1e-9 * max(1.0, duration):
        n_steps = int(math.ceil(duration / dt))
    size = max(1, min(chunk_steps, n_steps))
    # the compiled chunk (the loop in C) when the chunks have its size, else the step
    loop = None if stepwise else rk4_chunk_function(model, size, jit, disturbed=dists is not None)
    if loop is not None:
        step, path, why = loop[0], "jit", loop[1]
    else:
        step, path, why = rk4_step_function(model, jit, disturbed=dists is not None)
    # runs in blocks, each block advanced a chunk of steps per call: a map over the block's
    # runs of the step accumulated over the chunk (each run's steps in a row: the tables and
    # the code stay in cache as for one run); ~100k doubles per input (a block of 1M doubles
    # streamed its parameters from memory at every step: 0.87x the loop of single runs)
    block = max(1, min(n_runs, 100_000 // (max(1, sysm.n_p) * size)))
    T = n_steps + 1
    Xall = np.empty((n_runs, T, sysm.nx))
    Xall[:, 0] = X0
    fns: dict[int, FastCall] = {}
    for r0 in range(0, n_runs, block):
        runs = np.arange(r0, min(r0 + block, n_runs))
        nb = runs.size
        if nb not in fns:
            if stepwise or loop is not None:
                chunk = step  # one step at a time, or the compiled chunk itself
            else:
                chunk = step.mapaccum("rk4_chunk", size)
            mapped = chunk.map(nb, "serial") if threads == 1 else chunk.map(nb, "thread", threads)
            fns[nb] = FastCall(mapped)
        fn = fns[nb]
        Pb = np.repeat(P[:, runs], size, axis=1)  # np x (nb size), run-major
        hb = np.full(nb * size, float(dt))  # the step size, one per step and run
        x = X0[runs].T.copy()  # nx x nb
        done = 0
        while done < n_steps:
            n = min(size, n_steps - done)
            tk = (done + np.arange(size)) * dt  # padded to the chunk size, as a single run
            if stepwise:
                Xc = _stepwise_chunk(fn, x, u_at, runs, P[:, runs], dt, tk[:n], dists,
                                     sysm.index_x)  # fmt: skip
                Xall[runs, done + 1 : done + 1 + n] = Xc.transpose(1, 2, 0)
                x = np.ascontiguousarray(Xc[:, :, n - 1])
                done += n
                continue
            U = [u_at(t, runs) for t in (tk, tk + 0.5 * dt, tk + dt)]
            if dists is not None:  # held at t_k over step k
                D = _block_disturbances(dists, runs, tk)  # 9 x size x nb
                U = [np.concatenate([Uc, D], axis=0) for Uc in U]
            U = [_runs_major(Uc) for Uc in U]
            out = fn(x, *U, Pb, hb)[0]
            Xc = out.reshape(sysm.nx, nb, size)[:, :, :n]  # nx x nb x n
            Xall[runs, done + 1 : done + 1 + n] = Xc.transpose(1, 2, 0)
            x = np.ascontiguousarray(Xc[:, :, n - 1])
            done += n
    # the grid times as a single run computes them: (k dt) + dt
    tgrid = np.concatenate([[0.0], np.arange(n_steps) * dt + dt])
    times = np.broadcast_to(tgrid, (n_runs, T)).copy()
    lengths = np.full(n_runs, T)
    reasons = ["end time reached"] * n_runs
    ih = sysm.index_x["h"]
    for j in range(n_runs):
        lengths[j], reasons[j] = _stop(Xall[j], times[j], ih, dt, stop_at_ground)
        Xall[j, lengths[j] :] = np.nan
        times[j, lengths[j] :] = np.nan
    Ug = u_at(tgrid)  # nu x T x N: commands at the grid times
    cmds = {name: Ug[i].T.copy() for i, name in enumerate(model.controls)}
    for j in range(n_runs):
        last = lengths[j] - 1
        if times[j, last] != tgrid[last]:  # an interpolated contact time
            uj = u_at(times[j, last : last + 1], np.array([j]))[:, 0, 0]
            for i, name in enumerate(model.controls):
                cmds[name][j, last] = uj[i]
        for name in model.controls:
            cmds[name][j, lengths[j] :] = np.nan

    dist_ch: dict[str, np.ndarray] = {}
    if dists is not None:
        from upsetlab.model.equations import DISTURBANCES

        full = np.full((len(DISTURBANCES), n_runs, T), np.nan)
        for j in range(n_runs):
            if dists[j] is None:
                full[:, j, : lengths[j]] = 0.0
            else:
                L = lengths[j]
                full[:, j, :L] = dists[j].sample(times[j, :L], Xall[j, :L], sysm.index_x)
        dist_ch = {name: full[i] for i, name in enumerate(DISTURBANCES)}

    def outputs() -> dict[str, np.ndarray]:
        mask = np.arange(T)[None, :] < lengths[:, None]
        Xf = Xall[mask]
        names = [*(model.controls if cmds else ()), *dist_ch]
        src = {**cmds, **dist_ch}
        Uf = np.column_stack([src[k][mask] for k in names]) if names else None
        Pf = np.broadcast_to(P.T[:, None, :], (n_runs, T, sysm.n_p))[mask]
        Y = sysm.batch_outputs(Xf, Uf if Uf is not None else np.zeros((Xf.shape[0], 0)), Pf)
        res = {}
        for i, name in enumerate(sysm.outputs):
            full = np.full((n_runs, T), np.nan)
            full[mask] = Y[:, i]
            res[name] = full
        return res

    return BatchSimulationResult(
        model=model.name,
        state_names=tuple(sysm.states),
        param_names=tuple(sysm.params),
        time=times,
        states=Xall,
        lengths=lengths,
        stop_reasons=reasons,
        controls=cmds,
        params=P.T.copy(),
        integrator={"path": path, "reason": why},
        wall_seconds=_time.perf_counter() - wall0,
        outputs_fn=outputs,
        disturbances=dist_ch,
    )


def _batch_disturbances(wind, gusts, n_runs: int, duration: float):
    """One :class:`~upsetlab.sim.disturbances.DisturbanceInputs` (or None) per run; None
    when no run has any. Runs given the same wind and gusts share one object."""
    from upsetlab.sim.disturbances import disturbance_inputs

    if wind is None and gusts is None:
        return None

    def per_run(v, what):
        if isinstance(v, list):
            if len(v) != n_runs:
                raise InputError(f"{what}: {len(v)} entries given for {n_runs} runs")
            return v, False
        return [v] * n_runs, True

    winds, w_shared = per_run(wind, "wind")
    gl, g_shared = per_run(gusts, "gusts")
    if w_shared and g_shared:
        d = disturbance_inputs(wind, gusts, duration)
        return [d] * n_runs
    return [disturbance_inputs(w, g, duration) for w, g in zip(winds, gl, strict=True)]


def _block_disturbances(dists, runs: np.ndarray, tk: np.ndarray) -> np.ndarray:
    """``9 x len(tk) x len(runs)`` disturbances (independent of the state) at ``tk``."""
    out = np.zeros((9, tk.size, runs.size))
    cache: dict[int, np.ndarray] = {}
    for c, j in enumerate(runs):
        d = dists[j]
        if d is None:
            continue
        if id(d) not in cache:
            cache[id(d)] = d.sample(tk)
        out[:, :, c] = cache[id(d)]
    return out


def _stepwise_chunk(fn, x, u_at, runs, P, dt, tk, dists, index) -> np.ndarray:
    """Steps at ``tk`` one at a time for the block (``nx x nb x n``), each with the
    disturbances at the runs' states at its start (held over the step)."""
    nb = runs.size
    out = np.empty((x.shape[0], nb, tk.size))
    groups: dict[int, list[int]] = {}
    for c, j in enumerate(runs):
        if dists[j] is not None:
            groups.setdefault(id(dists[j]), []).append(c)
    for k, t in enumerate(tk):
        U = [u_at(np.array([tt]), runs)[:, 0, :] for tt in (t, t + 0.5 * dt, t + dt)]
        D = np.zeros((9, nb))
        alive = np.all(np.isfinite(x), axis=0)  # runs that left the domain: no wind (unused)
        for cols in groups.values():
            live = [c for c in cols if alive[c]]
            if live:
                d = dists[runs[live[0]]]
                D[:, live] = d.sample(np.full(len(live), t), x[:, live].T, index)
        xn = fn(x, *(np.vstack([Uc, D]) for Uc in U), P, np.full(nb, dt))[0]
        out[:, :, k] = xn.reshape(x.shape)  # (one run: the map returns a vector)
        x = np.ascontiguousarray(out[:, :, k])
    return out


def _runs_major(U: np.ndarray) -> np.ndarray:
    """``nu x steps x runs`` -> ``nu x (runs steps)`` with the steps of run j in block j."""
    return U.transpose(0, 2, 1).reshape(U.shape[0], -1)


def _batch_sampler(model: CompiledModel, ctl_list: list[dict], shared) -> Any:
    """``u_at(t) -> nu x len(t) x N`` for the runs' control specifications."""
    n_runs = len(ctl_list)
    per_control = []
    for name in model.controls:
        specs = [c.get(name, 0.0) for c in ctl_list]
        if all(isinstance(s, int | float) and not isinstance(s, bool) for s in specs):
            values = np.array(specs, dtype=float)
            per_control.append(("const", values))
        elif isinstance(shared, Mapping) or all(s is specs[0] for s in specs):
            per_control.append(("shared", _control_sampler(name, specs[0])))
        else:
            per_control.append(("each", [_control_sampler(name, s) for s in specs]))

    def u_at(t: np.ndarray, runs: np.ndarray | None = None) -> np.ndarray:
        t = np.asarray(t, dtype=float)
        runs = np.arange(n_runs) if runs is None else runs
        out = np.empty((len(per_control), t.size, runs.size))
        for i, (kind, obj) in enumerate(per_control):
            if kind == "const":
                out[i] = obj[runs][None, :]
            elif kind == "shared":
                out[i] = obj(t)[:, None]
            else:
                out[i] = np.column_stack([obj[j](t) for j in runs])
        return out

    return u_at


def _stop(X: np.ndarray, t: np.ndarray, ih: int, dt: float, ground: bool) -> tuple[int, str]:
    """Samples kept and stop reason of one run, as :func:`simulate` decides them."""
    bad = ~np.all(np.isfinite(X), axis=1)
    kn = int(np.argmax(bad)) if bad.any() else X.shape[0]
    if ground and X[0, ih] > 0.0:
        below = X[:kn, ih] <= 0.0
        if below.any():
            k = int(np.argmax(below))
            xa, xb = X[k - 1], X[k]
            s = xa[ih] / (xa[ih] - xb[ih])
            X[k] = xa + s * (xb - xa)
            t[k] = (t[k] - dt) + s * dt
            return k + 1, f"ground contact at t={t[k]:.6g} s"
    if kn < X.shape[0]:
        return kn, f"non-finite state at t={float(t[kn]):.6g} s (model left its domain)"
    return X.shape[0], "end time reached"


__all__ = ["BatchSimulationResult", "simulate_batch"]
