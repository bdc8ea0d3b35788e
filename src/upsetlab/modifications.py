"""Modifications of a model named on the command line: stuck effectors, damage, parameters.

``--stuck aileron=5deg``, ``--damage vertical_tail=1`` (``vertical-tail`` accepted) and
``--set xcg=0.30,weight=20500`` are parsed here, without evaluating anything: values are
numbers with an optional unit.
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


def parse_damage(text: str | None) -> dict[str, float]:
    """Parse ``"vertical_tail=1,left-wingtip=0.5"`` into ``{case: fraction}`` (``-`` -> ``_``)."""
    from upsetlab.model.units import parse_quantity

    out: dict[str, float] = {}
    for item in (text or "").split(","):
        item = item.strip()
        if not item:
            continue
        if "=" not in item:
            item += "=1"  # a bare case name: fully damaged
        name, value = (s.strip() for s in item.split("=", 1))
        key = name.replace("-", "_")
        if not key.replace("_", "").isalnum():
            raise InputError(f"--damage: {name!r} is not a damage case name")
        out[key], _ = parse_quantity(value, field=f"--damage {name}")
    return out


def apply_modifications(
    spec: AircraftSpec, stuck: str | None, sets: str | None, damage: str | None = None
) -> tuple[AircraftSpec, dict[str, float]]:
    """Apply ``--stuck name=pos``, ``--damage case=fraction`` and ``--set xcg=0.3,...``.

    Returns (spec, params). A damage fraction becomes the nominal value of the parameter
    ``damage.<case>`` (the spec's default fraction), so every analysis starts from it.
    """
    from upsetlab.model.spec import Stuck

    for name, pos in parse_assignments(stuck, "--stuck").items():
        spec = spec.with_effector_state(name, Stuck(position=pos))
    for name, fraction in parse_damage(damage).items():
        spec = spec.with_damage(name, fraction)
    params = parse_assignments(sets, "--set")
    if "xcg" in params:
        spec = spec.with_xcg_fraction(params.pop("xcg"))
    if "weight" in params:
        g = getattr(spec.gravity, "g", 32.174)
        params["mass"] = params.pop("weight") / g
    return spec, params
