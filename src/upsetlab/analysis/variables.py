"""The catalog of regulated variables ``z = h(x, u, p)`` of steady motions.

Every output of the compiled steady-motion system (``System.outputs``) can be regulated except
``altitude`` (a parameter of the steady system) and ``psi`` (the heading, an ignorable
coordinate fixed by the motion). Common aliases are accepted (``turn_rate`` -> ``psi_dot``,
``bank`` -> ``phi``, ``sideslip`` -> ``beta``, ``nz`` -> ``n_z``, ``climb rate`` ->
``climb_rate``, ...).

Each variable has a *kind* that sets the scale of its residual ``(h - z*) / scale``:
speeds by the reference airspeed, angles by 1 rad, angular rates by the rate scale ``g / V``,
load factors by 1 (g), other quantities by ``max(|z*|, 1)``.
"""

from __future__ import annotations

from upsetlab.errors import InputError

#: Kind of each regulated variable (decides its residual scale).
KINDS: dict[str, str] = {
    "V": "speed", "u": "speed", "v": "speed", "w": "speed", "climb_rate": "speed",
    "alpha": "angle", "beta": "angle", "gamma": "angle", "phi": "angle", "theta": "angle",
    "psi_dot": "rate", "phi_dot": "rate", "theta_dot": "rate", "p": "rate", "q": "rate",
    "r": "rate",
    "n_x": "load", "n_y": "load", "n_z": "load",
    "mach": "unit", "CX": "unit", "CY": "unit", "CZ": "unit", "Cl": "unit", "Cm": "unit",
    "Cn": "unit",
    "qbar": "magnitude", "thrust": "magnitude",
}  # fmt: skip

#: Accepted alternative names (lower-cased, spaces and dashes as underscores).
ALIASES: dict[str, str] = {
    "speed": "V", "airspeed": "V", "tas": "V", "v_t": "V", "vt": "V",
    "aoa": "alpha", "angle_of_attack": "alpha",
    "sideslip": "beta", "aos": "beta",
    "flight_path": "gamma", "flight_path_angle": "gamma", "fpa": "gamma",
    "bank": "phi", "roll": "phi", "bank_angle": "phi",
    "pitch": "theta",
    "turn_rate": "psi_dot", "psidot": "psi_dot", "heading_rate": "psi_dot",
    "phidot": "phi_dot", "thetadot": "theta_dot",
    "climb_rate": "climb_rate", "climbrate": "climb_rate", "rate_of_climb": "climb_rate",
    "roc": "climb_rate", "hdot": "climb_rate", "h_dot": "climb_rate",
    "nz": "n_z", "ny": "n_y", "nx": "n_x",
}  # fmt: skip

NOT_REGULATED = {
    "psi": "psi is the heading, an ignorable coordinate fixed by the motion (heading=...)",
    "altitude": "altitude is a parameter of the steady motion (altitude=...), not a variable",
}


def canonical(name: str) -> str:
    """The catalog name of a regulated variable (aliases resolved).

    Raises
    ------
    InputError
        For a name that is not in the catalog (the message lists the catalog), or for ``psi``
        and ``altitude``, which are fixed by the motion rather than regulated.
    """
    if name in KINDS:
        return name
    key = name.strip().replace(" ", "_").replace("-", "_")
    if key in KINDS:
        return key
    low = key.lower()
    if low in ALIASES:
        return ALIASES[low]
    for k in KINDS:
        if k.lower() == low:
            return k
    if key in NOT_REGULATED or low in NOT_REGULATED:
        raise InputError(f"regulate: {NOT_REGULATED[key if key in NOT_REGULATED else low]}")
    raise InputError(
        f"regulate: {name!r} is not a regulated variable (catalog: {', '.join(KINDS)}; "
        f"aliases: {', '.join(sorted(ALIASES))})"
    )


def scale_of(name: str, setpoint: float, v_ref: float, rate_ref: float) -> float:
    """Residual scale of regulated variable ``name`` (see the module docstring)."""
    kind = KINDS[name]
    if kind == "speed":
        return v_ref
    if kind == "rate":
        return rate_ref
    if kind in ("angle", "load", "unit"):
        return 1.0
    return max(abs(setpoint), 1.0)
