"""Modifications of a model named on the command line: stuck effectors, parameters.

``--stuck aileron=5deg`` and ``--set xcg=0.30,weight=20500`` are parsed here, without
evaluating anything: values are numbers with an optional unit.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from upsetlab.errors import InputError

if TYPE_CHECKING:
    from upsetlab.model.spec import AircraftSpec


def parse_assignments(text: str | None, field: str) -> dict[str, float]:
    """Parse ``"V=502,alpha=2deg"`` into internal values (no evaluation: numbers and units only)."""
    from upsetlab.model.units import parse_quantity

    out: dict[str, float] = {}
    if not text:
        return out
    for item in text.split(","):
        item = item.strip()
        if not item:
            continue
        if "=" not in item:
            raise InputError(f"{field}: {item!r} is not NAME=VALUE (e.g. V=502,alpha=2deg)")
        name, value = (s.strip() for s in item.split("=", 1))
        if not name.replace("_", "").replace(".", "").isalnum():
            raise InputError(f"{field}: {name!r} is not a valid name")
        out[name], _ = parse_quantity(value, field=f"{field} {name}")
    return out


def apply_modifications(
    spec: AircraftSpec, stuck: str | None, sets: str | None
) -> tuple[AircraftSpec, dict[str, float]]:
    """Apply ``--stuck name=pos`` and ``--set xcg=0.3,weight=...``; returns (spec, params)."""
    from upsetlab.model.spec import Stuck

    for name, pos in parse_assignments(stuck, "--stuck").items():
        spec = spec.with_effector_state(name, Stuck(position=pos))
    params = parse_assignments(sets, "--set")
    if "xcg" in params:
        spec = spec.with_xcg_fraction(params.pop("xcg"))
    if "weight" in params:
        g = getattr(spec.gravity, "g", 32.174)
        params["mass"] = params.pop("weight") / g
    return spec, params
