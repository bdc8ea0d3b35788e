"""Wind and gusts as inputs of a simulation: what a run's ``wind=`` and ``gusts=`` mean.

:func:`disturbance_inputs` turns the user's wind and gusts into a :class:`DisturbanceInputs`,
which samples the nine disturbance inputs of the disturbed simulation system
(:data:`~upsetlab.model.equations.DISTURBANCES`: ``wind_N, wind_E, wind_D`` in NED axes,
``u_g, v_g, w_g`` in body axes, ft/s; ``p_g, q_g, r_g``, rad/s) at times and states.

The fixed-step RK4 of :func:`upsetlab.sim.simulate` holds the disturbances over each step
(zero-order hold): step ``k`` from ``t_k`` uses the values at ``(t_k, x_k)`` in all four
stages. A steady wind is therefore exact; a wind that varies along the path or in time is
followed to first order in the step (the F-16 at 502 ft/s through a 40 ft/s microburst of
radius 2000 ft sees the wind change by up to 0.14 ft/s per 0.01 s step; its airspeed is then
within 0.02 ft/s of the converged one). The outputs at a sample use the disturbance
values of that sample, so the recorded air data are exactly the kinematics of the recorded
states and disturbances.

Wind (``wind=``):

* a constant NED vector ``(w_N, w_E, w_D)``, ft/s;
* a wind field with ``velocity(t, x_N, y_E, h) -> (w_N, w_E, w_D)`` (the models of
  :mod:`upsetlab.scenario.wind`); a field with ``uniform = True`` (``SteadyWind``) depends on
  time only, so the run keeps its compiled chunks of steps; any other field is evaluated at
  the state of every step;
* a function ``f(t, position) -> (w_N, w_E, w_D)`` with ``position = (x_N, y_E, h)``
  (evaluated at the state of every step).

Gusts (``gusts=``): a gust record with ``time`` and ``channels`` (a
:class:`~upsetlab.scenario.turbulence.Gusts` from ``DrydenTurbulence.generate``), or a
mapping of component names (``u_g`` ... ``r_g``) to constants, functions of time or
``(times, values)`` tables. Records and tables are held from one sample to the next (the
value of the last sample at or before ``t``); missing components are zero.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from upsetlab.errors import InputError
from upsetlab.model.equations import DISTURBANCES

GUSTS = DISTURBANCES[3:]
HOLD = "zero-order hold of the disturbances at each RK4 step (values at t_k, x_k)"


def _held_table(name: str, times, values) -> Callable[[np.ndarray], np.ndarray]:
    ts, vs = np.asarray(times, dtype=float), np.asarray(values, dtype=float)
    if ts.ndim != 1 or ts.shape != vs.shape or ts.size < 1 or np.any(np.diff(ts) <= 0):
        raise InputError(f"gusts.{name}: a record must be (times, values) of equal length with "
                         "strictly increasing times")  # fmt: skip
    if not np.all(np.isfinite(vs)) or not np.all(np.isfinite(ts)):
        raise InputError(f"gusts.{name}: the record has non-finite values")
    tol = 1e-9 * max(1.0, float(np.max(np.abs(ts))))

    def sample(t: np.ndarray) -> np.ndarray:
        k = np.searchsorted(ts, np.asarray(t, dtype=float) + tol, side="right") - 1
        return vs[np.clip(k, 0, ts.size - 1)]

    sample.end = float(ts[-1])  # type: ignore[attr-defined]
    return sample


def function_sampler(
    fn: Callable[..., Any], field: str, kind: str
) -> Callable[[np.ndarray], np.ndarray]:
    """A user's function of time as a sampler of arrays of times: called once on the array
    when it returns an array of the same shape, else once per time; an exception is an
    InputError naming ``field`` (e.g. ``controls.elevator``) and the ``kind`` of function."""

    def sample(t: np.ndarray) -> np.ndarray:
        try:
            out = np.asarray(fn(t), dtype=float)
            if out.shape == np.shape(t):
                return out
        except Exception:  # noqa: BLE001 - fall back to point-by-point calls
            pass
        try:
            vals = [float(fn(float(ti))) for ti in np.ravel(t)]
        except Exception as exc:  # noqa: BLE001 - the user's function: its message
            raise InputError(
                f"{field}: the {kind} function raised {type(exc).__name__}: {exc}"
            ) from exc
        return np.array(vals).reshape(np.shape(t))

    return sample


def _gust_sampler(name: str, spec: Any) -> Callable[[np.ndarray], np.ndarray]:
    if isinstance(spec, int | float) and not isinstance(spec, bool):
        v = float(spec)
        if not math.isfinite(v):
            raise InputError(f"gusts.{name}: {spec!r} is not finite")
        return lambda t: np.full(np.shape(t), v)
    if isinstance(spec, tuple) and len(spec) == 2:
        return _held_table(name, *spec)
    if callable(spec):
        return function_sampler(spec, f"gusts.{name}", "gust")
    raise InputError(f"gusts.{name}: {spec!r} is not a number, a function of time or a "
                     "(times, values) record")  # fmt: skip


@dataclass
class DisturbanceInputs:
    """The disturbance inputs of one run (see the module docstring).

    Attributes
    ----------
    state_dependent
        True when the wind depends on the position (it is then evaluated at every step's
        state, and the RK4 steps run one at a time).
    description
        Plain data describing the wind and gusts (for results).
    """

    wind_const: np.ndarray | None = None
    wind_field: Any = None
    wind_fn: Callable | None = None
    gust_samplers: dict[str, Callable[[np.ndarray], np.ndarray]] = field(default_factory=dict)
    state_dependent: bool = False
    description: dict[str, Any] = field(default_factory=dict)

    def sample(self, t, X: np.ndarray | None = None, index: Mapping[str, int] | None = None):
        """The nine disturbances (``9 x n``) at times ``t`` and states ``X`` (``n x nx``).

        ``X`` and ``index`` (state name -> column) are needed when :attr:`state_dependent`.
        """
        t = np.atleast_1d(np.asarray(t, dtype=float))
        n = t.size
        out = np.zeros((len(DISTURBANCES), n))
        if self.wind_const is not None:
            out[:3] = self.wind_const[:, None]
        elif self.wind_field is not None or self.wind_fn is not None:
            if self.state_dependent:
                if X is None or index is None:
                    raise InputError("wind: a wind field that depends on position needs states")
                if "x_N" not in index:
                    raise InputError("wind: a wind field that depends on position needs the "
                                     "flat-Earth states x_N, y_E; this model is on the WGS-84 "
                                     "Earth (latitude, longitude): use a uniform wind")  # fmt: skip
                X = np.atleast_2d(X)
                pos = [X[:, index["x_N"]], X[:, index["y_E"]], X[:, index["h"]]]
            else:
                pos = [np.zeros(n)] * 3
            out[:3] = self._wind(t, pos)
        for i, name in enumerate(GUSTS):
            s = self.gust_samplers.get(name)
            if s is not None:
                out[3 + i] = s(t)
        return out

    def _wind(self, t: np.ndarray, pos: list[np.ndarray]) -> np.ndarray:
        n = t.size
        try:
            if self.wind_field is not None:
                w = self.wind_field.velocity(t, pos[0], pos[1], pos[2])
            else:
                w = self._call_fn(t, pos)
            arr = np.asarray(w, dtype=float)
            if arr.shape != (3, n):
                arr = np.array([np.broadcast_to(np.asarray(c, dtype=float), (n,)) for c in w])
        except InputError:
            raise
        except Exception as exc:  # noqa: BLE001 - the user's wind: its message
            raise InputError(f"wind: the wind raised {type(exc).__name__}: {exc}") from exc
        if arr.shape != (3, n):
            raise InputError(f"wind: expected three components (w_N, w_E, w_D), got shape "
                             f"{arr.shape}")  # fmt: skip
        if not np.all(np.isfinite(arr)):
            k = int(np.argmax(~np.all(np.isfinite(arr), axis=0)))
            raise InputError(f"wind: non-finite wind {arr[:, k].tolist()} at t={t[k]:.6g} s "
                             "(expected finite ft/s)")  # fmt: skip
        return arr

    def _call_fn(self, t: np.ndarray, pos: list[np.ndarray]):
        fn = self.wind_fn
        assert fn is not None
        if t.size > 1:
            try:
                w = np.asarray(fn(t, np.array(pos)), dtype=float)
                if w.shape == (3, t.size):
                    return w
            except Exception:  # noqa: BLE001 - fall back to point-by-point calls
                pass
        rows = [np.asarray(fn(float(t[k]), np.array([p[k] for p in pos])), dtype=float).ravel()
                for k in range(t.size)]  # fmt: skip
        if any(r.shape != (3,) for r in rows):
            raise InputError("wind: the wind function must return three numbers (w_N, w_E, w_D)")
        return np.array(rows).T


def disturbance_inputs(wind: Any = None, gusts: Any = None, duration: float | None = None,
                       ) -> DisturbanceInputs | None:  # fmt: skip
    """Check and wrap a run's ``wind`` and ``gusts`` (None when both are None).

    Raises
    ------
    InputError
        For a wind that is not a vector, a field or a function; an unknown gust component;
        a gust record that ends before ``duration``.
    """
    if wind is None and gusts is None:
        return None
    d = DisturbanceInputs()
    if wind is not None:
        if hasattr(wind, "velocity") and callable(wind.velocity):
            d.wind_field = wind
            d.state_dependent = not bool(getattr(wind, "uniform", False))
            desc = wind.to_dict() if hasattr(wind, "to_dict") else {"kind": type(wind).__name__}
            d.description["wind"] = desc
        elif callable(wind):
            d.wind_fn = wind
            d.state_dependent = True
            d.description["wind"] = {"kind": "function"}
        elif isinstance(wind, Sequence | np.ndarray) and not isinstance(wind, str | bytes):
            try:
                vec = np.asarray(wind, dtype=float).ravel()
            except (TypeError, ValueError):
                vec = np.zeros(0)
            if vec.shape != (3,) or not np.all(np.isfinite(vec)):
                raise InputError(f"wind: {wind!r} is not a finite NED vector (w_N, w_E, w_D) "
                                 "in ft/s")  # fmt: skip
            d.wind_const = vec
            d.description["wind"] = {"kind": "constant", "ned": vec.tolist()}
        else:
            raise InputError(f"wind: {wind!r} is not a NED vector, a wind field (with "
                             "velocity(t, x_N, y_E, h)) or a function f(t, position)")  # fmt: skip
    if gusts is not None:
        if hasattr(gusts, "time") and hasattr(gusts, "channels"):
            times = np.asarray(gusts.time, dtype=float)
            items = {k: (times, np.asarray(v, dtype=float)) for k, v in gusts.channels.items()}
            d.description["gusts"] = {"kind": "record", "samples": int(times.size),
                                      "seed": getattr(gusts, "seed", None)}  # fmt: skip
        elif isinstance(gusts, Mapping):
            items = dict(gusts)
            d.description["gusts"] = {"kind": "inputs", "components": sorted(items)}
        else:
            raise InputError(f"gusts: {type(gusts).__name__} is not a gust record (time, "
                             "channels) or a mapping of gust components")  # fmt: skip
        for name, spec in items.items():
            if name not in GUSTS:
                raise InputError(f"gusts: {name!r} is not a gust component (expected one of "
                                 f"{', '.join(GUSTS)})")  # fmt: skip
            s = _gust_sampler(name, spec)
            end = getattr(s, "end", None)
            if (
                end is not None
                and duration is not None
                and end < duration - 1e-6 * max(1.0, duration) - _step_of(spec)
            ):
                raise InputError(f"gusts.{name}: the record ends at t={end:.6g} s, before the "
                                 f"run's end {duration:.6g} s")  # fmt: skip
            d.gust_samplers[name] = s
    return d


def _step_of(spec: Any) -> float:
    """The last sample spacing of a (times, values) record (a record may end one step early:
    its last value is held over the last step)."""
    ts = np.asarray(spec[0], dtype=float) if isinstance(spec, tuple) else np.zeros(0)
    return float(ts[-1] - ts[-2]) if ts.size >= 2 else 0.0


def wind_in_body(phi, theta, psi, wind_ned) -> np.ndarray:
    """The NED wind in body axes (``R_bn w``), vectorized."""
    from upsetlab.model.backend import NUMPY
    from upsetlab.model.equations import ned_to_body

    return np.array(ned_to_body(NUMPY, phi, theta, psi, list(wind_ned)))


def air_relative_states(states: Mapping[str, np.ndarray], D: np.ndarray) -> dict[str, np.ndarray]:
    """``states`` with ``u, v, w, p, q, r`` replaced by their air-relative values."""
    wb = wind_in_body(states["phi"], states["theta"], states["psi"], D[:3])
    out = dict(states)
    for i, n in enumerate(("u", "v", "w")):
        out[n] = states[n] - wb[i] - D[3 + i]
    for i, n in enumerate(("p", "q", "r")):
        out[n] = states[n] - D[6 + i]
    return out


__all__ = ["HOLD", "DisturbanceInputs", "air_relative_states", "disturbance_inputs",
           "wind_in_body"]  # fmt: skip
