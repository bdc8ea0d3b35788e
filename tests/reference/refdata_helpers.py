"""Helpers of the reference-data tests: evaluate a spec's coefficients with the NumPy backend."""

from __future__ import annotations

import numpy as np

from upsetlab.model.backend import NUMPY
from upsetlab.model.spec import FLIGHT_INPUTS, AircraftSpec


def coefficient(spec: AircraftSpec, name: str, **inputs: float) -> float:
    """Sum of the components of coefficient ``name`` at ``inputs`` (internal units, rad).

    Inputs not given are zero (``airspeed`` 1, ``mach`` and ``altitude`` 0).
    """
    env = {n: np.asarray(0.0) for n in FLIGHT_INPUTS}
    env["airspeed"] = np.asarray(1.0)
    for e in spec.effectors:
        env[e.name] = np.asarray(0.0)
    for k, v in inputs.items():
        if k not in env:
            raise KeyError(f"{k} is not an input of {spec.name}")
        env[k] = np.asarray(float(v))
    total = 0.0
    for comp in spec.aerodynamics.coefficients.get(name, []):
        total += float(comp.evaluate(NUMPY, env))
    return total


def deg(x: float) -> float:
    return float(np.radians(x))
