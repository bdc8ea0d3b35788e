"""Unit systems of specification files and their conversion to the internal units.

Internally upsetlab works in US customary units (ft, slug, lbf, s) and radians, as the GTM,
F-16, NESC and JSBSim sources do. A specification file may declare SI units and angles in
degrees; every numeric field has a *dimension* and is converted on load by one factor.
"""

from __future__ import annotations

import math
from typing import Literal

FT_PER_M = 1.0 / 0.3048
SLUG_PER_KG = 1.0 / 14.59390293720636
LBF_PER_N = 1.0 / 4.4482216152605
RAD_PER_DEG = math.pi / 180.0

Dimension = Literal[
    "none",
    "angle",
    "angular_rate",
    "length",
    "area",
    "mass",
    "inertia",
    "force",
    "velocity",
    "acceleration",
    "angular_momentum",
    "time",
]


def factor(dimension: Dimension, system: str, angles: str) -> float:
    """Multiplier that takes a value of ``dimension`` in the file's units to internal units.

    Parameters
    ----------
    dimension
        Physical dimension of the value.
    system
        ``"US"`` (ft, slug, lbf) or ``"SI"`` (m, kg, N).
    angles
        ``"rad"`` or ``"deg"``.
    """
    si = system == "SI"
    deg = angles == "deg"
    if dimension == "none" or dimension == "time":
        return 1.0
    if dimension in ("angle", "angular_rate"):
        return RAD_PER_DEG if deg else 1.0
    if not si:
        return 1.0
    return {
        "length": FT_PER_M,
        "area": FT_PER_M**2,
        "mass": SLUG_PER_KG,
        "inertia": SLUG_PER_KG * FT_PER_M**2,
        "force": LBF_PER_N,
        "velocity": FT_PER_M,
        "acceleration": FT_PER_M,
        "angular_momentum": SLUG_PER_KG * FT_PER_M**2,
    }[dimension]


_QUANTITY_UNITS = {
    "rad": ("angle", 1.0),
    "deg": ("angle", RAD_PER_DEG),
    "ft": ("length", 1.0),
    "m": ("length", FT_PER_M),
    "lbf": ("force", 1.0),
    "N": ("force", LBF_PER_N),
    "ft/s": ("velocity", 1.0),
    "m/s": ("velocity", FT_PER_M),
    "kt": ("velocity", 1852.0 / 3600.0 * FT_PER_M),
    "rad/s": ("angular_rate", 1.0),
    "deg/s": ("angular_rate", RAD_PER_DEG),
    "%": ("none", 0.01),
}


def parse_quantity(text: str, *, field: str = "value") -> tuple[float, str | None]:
    """Parse ``"-0.7588deg"``, ``"502"``, ``"30 m/s"`` into (internal value, dimension or None).

    Only a number followed by one of a fixed set of unit names is accepted: nothing is
    evaluated.

    Raises
    ------
    InputError
        With the field name and the text when it is not a number with a known unit.
    """
    from upsetlab.errors import InputError

    s = text.strip()
    for unit in sorted(_QUANTITY_UNITS, key=len, reverse=True):
        if s.endswith(unit):
            num = s[: -len(unit)].strip()
            dim, k = _QUANTITY_UNITS[unit]
            break
    else:
        num, dim, k = s, None, 1.0
    try:
        value = float(num)
    except ValueError:
        raise InputError(
            f"{field}: {text!r} is not a number with an optional unit "
            f"(expected e.g. 0.5, 5deg, 502ft/s; units: {', '.join(_QUANTITY_UNITS)})"
        ) from None
    if not math.isfinite(value):
        raise InputError(f"{field}: {text!r} is not a finite number")
    return value * k, dim
