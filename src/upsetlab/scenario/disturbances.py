"""A scenario's wind and turbulence as disturbance inputs of its run.

:func:`scenario_disturbances` builds, from ``scenario.disturbances``, the wind field (the
models of :mod:`upsetlab.scenario.wind`, summed) and one Dryden gust record for the whole
run (:mod:`upsetlab.scenario.turbulence`, sampled at the run's step with the scenario's seed
unless the turbulence has its own), and gives each segment of the run its ``wind=`` and
``gusts=`` for :func:`upsetlab.sim.simulate` (times shifted to the segment's start). The
initial state is the trim relative to the air: the mean wind at t = 0 is added to its
ground velocity (gusts then act as disturbances on it).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from upsetlab.scenario.spec import Scenario


@dataclass
class WindSum:
    """The sum of wind fields (NED, ft/s), optionally shifted in time by ``t0``."""

    fields: tuple[Any, ...]
    t0: float = 0.0

    @property
    def uniform(self) -> bool:
        """True when every field is uniform (depends on time only)."""
        return all(bool(getattr(f, "uniform", False)) for f in self.fields)

    def velocity(self, t, x_N, y_E, h):
        """Wind (w_N, w_E, w_D), ft/s, at ``t + t0``."""
        tt = np.asarray(t, dtype=float) + self.t0
        shape = np.broadcast(tt, np.asarray(x_N), np.asarray(y_E), np.asarray(h)).shape
        out = [np.zeros(shape), np.zeros(shape), np.zeros(shape)]
        for f in self.fields:
            w = f.velocity(tt, x_N, y_E, h)
            out = [a + np.broadcast_to(np.asarray(b, dtype=float), shape) for a, b in
                   zip(out, w, strict=True)]  # fmt: skip
        return tuple(out)

    def shifted(self, t0: float) -> WindSum:
        return WindSum(self.fields, t0)

    def to_dict(self) -> dict[str, Any]:
        """Plain data."""
        return {"kind": "sum", "fields": [f.to_dict() for f in self.fields]}


@dataclass
class ScenarioDisturbances:
    """The wind and gusts of a scenario run (see the module docstring)."""

    wind: WindSum | None = None
    gusts: Any = None
    info: dict[str, Any] = field(default_factory=dict)

    def segment(self, t0: float) -> dict[str, Any]:
        """``wind=`` and ``gusts=`` for a segment starting at ``t0`` (s)."""
        out: dict[str, Any] = {}
        if self.wind is not None:
            out["wind"] = self.wind.shifted(t0)
        if self.gusts is not None:
            ts = self.gusts.time - t0
            out["gusts"] = {k: (ts, v) for k, v in self.gusts.channels.items()}
        return out

    def initial_state(self, model, x: np.ndarray) -> np.ndarray:
        """The state whose air-relative velocity is ``x``'s (the mean wind at t = 0 added)."""
        if self.wind is None:
            return x
        from upsetlab.sim.simulate import with_mean_wind

        return with_mean_wind(model, x, self.wind)


def _field(w) -> Any:
    from upsetlab.scenario import wind as wm

    if w.kind == "steady":
        return wm.SteadyWind(w.speed, w.direction, w.down)
    if w.kind == "shear":
        return wm.WindShear(w.w20, w.direction, w.z0)
    mb = wm.Microburst(w.x_c, w.y_c, w.radius, w.z_m, 1.0 if w.lam is None else w.lam)
    return mb.with_max_outflow(w.max_outflow) if w.max_outflow is not None else mb


def scenario_disturbances(sc: Scenario, model, x0: np.ndarray) -> ScenarioDisturbances:
    """The disturbances of ``sc`` for a run from state ``x0`` (none when it has none).

    The Dryden filters are those of ``turbulence.airspeed`` and ``turbulence.altitude`` when
    given, else of the initial airspeed (``|(u, v, w)|`` of ``x0``) and altitude ``h`` (the
    height above the flat ground), held for the run.
    """
    d = sc.disturbances
    out = ScenarioDisturbances()
    if d is None:
        return out
    if d.wind:
        out.wind = WindSum(tuple(_field(w) for w in d.wind))
        out.info["wind"] = out.wind.to_dict()
    if d.turbulence is not None:
        from upsetlab.scenario.turbulence import DrydenTurbulence

        tb = d.turbulence
        ix = model.sim.index_x
        V = tb.airspeed or float(np.linalg.norm([x0[ix["u"]], x0[ix["v"]], x0[ix["w"]]]))
        h = tb.altitude if tb.altitude is not None else max(float(x0[ix["h"]]), 0.0)
        seed = sc.seed if tb.seed is None else tb.seed
        dry = DrydenTurbulence(tb.severity, tb.w20, tb.probability, model.spec.geometry.b)
        out.gusts = dry.generate(sc.end.duration + sc.end.dt, sc.end.dt, V, h, seed=seed)
        out.info["turbulence"] = {"airspeed": V, "altitude": h, "seed": seed,
                                  **out.gusts.parameters.to_dict()}  # fmt: skip
    return out


__all__ = ["ScenarioDisturbances", "WindSum", "scenario_disturbances"]
