"""Modifications of a model named on the command line: stuck effectors, damage, parameters.

``--stuck aileron=5deg``, ``--damage vertical_tail=1`` (``vertical-tail`` accepted) and
``--set xcg=0.30,weight=20500`` are parsed here, without evaluating anything: values are
numbers with an optional unit.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

from upsetlab.errors import InputError

if TYPE_CHECKING:
    from upsetlab.model.spec import AircraftSpec


def parse_assignments(
    text: str | None,
    field: str,
    dimensions: Mapping[str, str | None] | None = None,
) -> dict[str, float]:
    """Parse ``"V=502,alpha=2deg"`` into internal values (no evaluation: numbers and units only).

    Parameters
    ----------
    text
        Comma-separated ``NAME=VALUE`` items; values are numbers with an optional unit.
    field
        The option, for messages (``--initial``).
    dimensions
        The names allowed and the dimension of each (``None``: any unit). When given, an
        unknown name is refused with the list of valid ones, and a unit of the wrong dimension
        (``V=5deg``) is refused.

    Raises
    ------
    InputError
        For an item that is not ``NAME=VALUE``, a name given twice, an unknown name, or a
        value that is not a finite number with a unit of the right dimension.
    """
    from upsetlab.model.inputs import compact_names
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
        if not name or not name.replace("_", "").replace(".", "").isalnum() or not name.isascii():
            raise InputError(f"{field}: {name!r} is not a valid name (expected NAME=VALUE)")
        if name in out:
            raise InputError(f"{field}: {name!r} is given twice (expected each name once)")
        dim = None
        if dimensions is not None:
            if name not in dimensions:
                raise InputError(
                    f"{field}: {name!r} is unknown (expected one of {compact_names(dimensions)})"
                )
            dim = dimensions[name]
        out[name], _ = parse_quantity(value, field=f"{field} {name}", expected=dim)
    return out


def set_dimensions(spec: AircraftSpec, params: Sequence[str]) -> dict[str, str | None]:
    """Names ``--set`` accepts (the model's parameters, ``xcg``, ``weight``) and dimensions."""
    from upsetlab.model.inputs import parameter_dimension

    eu = {e.name: e.unit for e in spec.effectors}
    names = ["xcg", "weight", *params]
    return {n: parameter_dimension(n, eu) for n in names}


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
    from upsetlab.model.equations import parameters_of
    from upsetlab.model.spec import Stuck

    eu = {e.name: ("angle" if e.unit == "angle" else e.unit) for e in spec.effectors}
    stuck_dims = {n: ({"angle": "angle", "force": "force"}.get(u, "none")) for n, u in eu.items()}
    for name, pos in parse_assignments(stuck, "--stuck", stuck_dims).items():
        spec = spec.with_effector_state(name, Stuck(position=pos))
    for name, fraction in parse_damage(damage).items():
        spec = spec.with_damage(name, fraction)
    known = [q.name for q in parameters_of(spec, steady=False)]
    params = parse_assignments(sets, "--set", set_dimensions(spec, known))
    return apply_parameters(spec, params, field="--set")


def apply_parameters(
    spec: AircraftSpec, values: dict[str, float], *, field: str = "parameters"
) -> tuple[AircraftSpec, dict[str, float]]:
    """Apply parsed parameter values: ``xcg`` (a cg fraction) and ``weight`` change the spec
    (``weight`` becomes ``mass``), the rest stay parameters; every value is checked against
    its physical domain (mass, inertia, g, ...). Returns (spec, params).

    Parameters
    ----------
    spec
        The aircraft.
    values
        Parameter values by name, in internal units.
    field
        What the values came from, for error messages (``--set``, ``aircraft.set``).
    """
    from upsetlab.model.equations import parameters_of
    from upsetlab.model.inputs import check_inertia, check_parameter, check_parameters

    params = dict(values)
    if "mass" in params and "weight" in params:
        raise InputError(f"{field}: mass and weight are both given (expected one of them)")
    if "xcg" in params:
        spec = spec.with_xcg_fraction(params.pop("xcg"))
    if "weight" in params:
        w = check_parameter("weight", params.pop("weight"), field=f"{field} weight")
        g = getattr(spec.gravity, "g", 32.174)
        params["mass"] = w / g
    current = {q.name: q.nominal for q in parameters_of(spec, steady=False)}
    current.update(params)
    check_parameters(params, None, field=field)
    if any(n in params for n in ("Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz")):
        check_inertia(current, field=f"{field} inertia")
    return spec, params
