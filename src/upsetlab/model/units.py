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
    "km": ("length", 1000.0 * FT_PER_M),
    "lbf": ("force", 1.0),
    "N": ("force", LBF_PER_N),
    "kN": ("force", 1000.0 * LBF_PER_N),
    "ft/s": ("velocity", 1.0),
    "m/s": ("velocity", FT_PER_M),
    "kt": ("velocity", 1852.0 / 3600.0 * FT_PER_M),
    "rad/s": ("angular_rate", 1.0),
    "deg/s": ("angular_rate", RAD_PER_DEG),
    "slug": ("mass", 1.0),
    "kg": ("mass", SLUG_PER_KG),
    "ft/s^2": ("acceleration", 1.0),
    "m/s^2": ("acceleration", FT_PER_M),
    "slug*ft^2": ("inertia", 1.0),
    "kg*m^2": ("inertia", SLUG_PER_KG * FT_PER_M**2),
    "s": ("time", 1.0),
    "%": ("none", 0.01),
}

#: How each dimension is named in messages.
DIMENSION_NAMES = {
    "none": "a plain number",
    "angle": "an angle",
    "angular_rate": "an angular rate",
    "length": "a length",
    "area": "an area",
    "mass": "a mass",
    "inertia": "a moment of inertia",
    "force": "a force",
    "velocity": "a speed",
    "acceleration": "an acceleration",
    "angular_momentum": "an angular momentum",
    "time": "a time",
}


def units_of(dimension: str) -> list[str]:
    """Unit names accepted for ``dimension`` (a bare number is always in internal units)."""
    return [u for u, (d, _) in _QUANTITY_UNITS.items() if d == dimension]


def parse_quantity(
    text: str, *, field: str = "value", expected: str | None = None
) -> tuple[float, str | None]:
    """Parse ``"-0.7588deg"``, ``"502"``, ``"30 m/s"`` into (internal value, dimension or None).

    Only a number followed by one of a fixed set of unit names is accepted: nothing is
    evaluated. A bare number is taken in internal units (ft, slug, lbf, s, rad).

    Parameters
    ----------
    text
        The text to parse.
    field
        Name of the option or field, for messages.
    expected
        Dimension the value must have (``"velocity"``, ``"angle"``, ``"length"``,
        ``"angular_rate"``, ``"force"``, ``"mass"``, ``"none"``, ...); a unit of another
        dimension is refused (``5deg`` for a speed). ``None``: any unit.

    Raises
    ------
    InputError
        With the field name and the text when it is not a finite number with a known unit, or
        its unit is not of the ``expected`` dimension.
    """
    from upsetlab.errors import InputError

    if expected is not None and expected not in DIMENSION_NAMES:
        raise InputError(
            f"expected: {expected!r} is not a dimension (expected one of "
            f"{', '.join(DIMENSION_NAMES)})"
        )
    if not isinstance(text, str):
        raise InputError(f"{field}: {text!r} is not text (expected e.g. '0.5' or '5deg')")
    s = text.strip()
    shown = text if len(text) <= 40 else text[:30] + "..."
    for unit in sorted(_QUANTITY_UNITS, key=len, reverse=True):
        if s.endswith(unit):
            num = s[: -len(unit)].strip()
            dim, k = _QUANTITY_UNITS[unit]
            break
    else:
        num, dim, k, unit = s, None, 1.0, ""
    if expected is not None:
        hint = ", ".join(units_of(expected)) or "none"
        example = f"0.5{units_of(expected)[0]}" if units_of(expected) else "0.5"
    else:
        hint, example = ", ".join(_QUANTITY_UNITS), "0.5, 5deg, 502ft/s"
    # a plain decimal number: no hex, no underscores, no 'nan'/'inf' words
    plain = num.replace(".", "", 1).replace("e", "", 1).replace("E", "", 1)
    plain = plain.replace("-", "", 2).replace("+", "", 2)
    if not num or not plain.isdigit() or not plain.isascii():
        raise InputError(
            f"{field}: {shown!r} is not a number with an optional unit "
            f"(expected e.g. {example}; units: {hint})"
        )
    try:
        value = float(num)
    except ValueError:
        raise InputError(
            f"{field}: {shown!r} is not a number with an optional unit "
            f"(expected e.g. {example}; units: {hint})"
        ) from None
    if not math.isfinite(value) or not math.isfinite(value * k):
        raise InputError(f"{field}: {shown!r} is not a finite number (expected e.g. {example})")
    if expected is not None and dim is not None and dim != expected:
        raise InputError(
            f"{field}: {shown!r} is {DIMENSION_NAMES[dim]} ({unit}), expected "
            f"{DIMENSION_NAMES[expected]} (units: {hint}, or a plain number)"
        )
    return value * k, dim
