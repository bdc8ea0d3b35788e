"""Standard atmospheres, written over a backend (CasADi, NumPy or SymPy).

``us1976`` is the U.S. Standard Atmosphere 1976 from sea level to 47 km geometric altitude
(four layers; geometric altitude is converted to geopotential altitude first). ``stevens-lewis``
is the simple model of Stevens & Lewis's F-16 code, kept so that the book's trims can be
reproduced at altitude. Both return density (slug/ft^3), pressure (lbf/ft^2), temperature (deg R)
and speed of sound (ft/s) from geometric altitude in ft.

Range: each model has a validity range (:data:`ALTITUDE_RANGE`): US 1976 as implemented here
from -5 km to 47 km geometric (-16,404 to 154,199 ft; its four layers end at 47 km), Stevens
& Lewis from -16,404 ft to 100,000 ft (above it the book's formula departs from US 1976 by more
than a factor of two in density, and it has no solution above 142,248 ft). Outside its range
a model is **held at its boundary values** (the altitude is clamped inside the formulas: finite
values and zero altitude derivatives, never NaN); the run-time paths (trim, simulation) call
:func:`check_altitude`, which issues an :class:`~upsetlab.errors.UpsetlabWarning` naming the
altitude and the range.
"""

from __future__ import annotations

import warnings
from typing import NamedTuple

import numpy as np

from upsetlab.errors import UpsetlabWarning

FT = 0.3048
R_AIR = 287.05287  # J/(kg K)
GAMMA = 1.4
G0 = 9.80665
R_EARTH_US76 = 6356766.0  # m, for geopotential altitude
KG_M3_TO_SLUG_FT3 = 0.3048**3 / 14.59390293720636
PA_TO_PSF = 0.3048**2 / 4.4482216152605
K_TO_R = 1.8

# (base geopotential altitude m, base temperature K, lapse rate K/m, base pressure Pa)
US76_LAYERS = (
    (0.0, 288.15, -0.0065, 101325.0),
    (11000.0, 216.65, 0.0, 22632.06397346291),
    (20000.0, 216.65, 0.001, 5474.8886696777),
    (32000.0, 228.65, 0.0028, 868.0186847552),
)


#: Validity range of each model, geometric altitude in ft (see the module docstring).
ALTITUDE_RANGE = {
    "us1976": (-5000.0 / FT, 47000.0 / FT),
    "stevens-lewis": (-5000.0 / FT, 100000.0),
}


def check_altitude(h_ft, model: str = "us1976", where: str = "altitude") -> bool:
    """Warn (:class:`~upsetlab.errors.UpsetlabWarning`) when altitudes leave the model's range.

    Parameters
    ----------
    h_ft
        An altitude or an array of them (ft).
    model
        Atmosphere model name.
    where
        What the altitude is, for the message (``"altitude"``, ``"h in the simulation"``).

    Returns
    -------
    bool
        True when every altitude is inside the range.
    """
    lo, hi = ALTITUDE_RANGE[model]
    h = np.asarray(h_ft, dtype=float)
    h = h[np.isfinite(h)]
    if h.size == 0 or (h.min() >= lo and h.max() <= hi):
        return True
    bad = float(h.max()) if h.max() > hi else float(h.min())
    warnings.warn(
        f"{where} = {bad:.6g} ft is outside the {model} atmosphere's range [{lo:.6g}, {hi:.6g}] "
        "ft: the air data are held at the boundary values there",
        UpsetlabWarning,
        stacklevel=3,
    )
    return False


class AirData(NamedTuple):
    density: object
    pressure: object
    temperature: object
    speed_of_sound: object


def _layer(ops, hgp, base):
    h0, t0, lapse, p0 = base
    dh = hgp - h0
    if lapse == 0.0:
        t = ops.const(t0) + 0.0 * dh
        p = p0 * ops.exp(-G0 * dh / (R_AIR * t0))
    else:
        t = t0 + lapse * dh
        # the base is positive inside the layer; the floor only keeps the unselected layers
        # (evaluated too by if_else) finite
        p = p0 * ops.fmax(t / t0, 1e-3) ** (-G0 / (R_AIR * lapse))
    return t, p


def us1976(ops, h_ft) -> AirData:
    """US Standard Atmosphere 1976 at geometric altitude ``h_ft`` (valid -5 km .. 47 km;
    held at the boundary values outside)."""
    z = ops.clamp(h_ft, *ALTITUDE_RANGE["us1976"]) * FT
    hgp = R_EARTH_US76 * z / (R_EARTH_US76 + z)
    t, p = _layer(ops, hgp, US76_LAYERS[-1])
    for base_next, base in zip(US76_LAYERS[:0:-1], US76_LAYERS[-2::-1], strict=True):
        tl, pl = _layer(ops, hgp, base)
        below = ops.lt(hgp, base_next[0])
        t = ops.if_else(below, tl, t)
        p = ops.if_else(below, pl, p)
    rho = p / (R_AIR * t)
    a = ops.sqrt(GAMMA * R_AIR * t)
    return AirData(rho * KG_M3_TO_SLUG_FT3, p * PA_TO_PSF, t * K_TO_R, a / FT)


def stevens_lewis(ops, h_ft) -> AirData:
    """Stevens & Lewis F-16 atmosphere.

    ``rho = 2.377e-3 (1 - 0.703e-5 h)^4.14``, ``T = 519 (1 - 0.703e-5 h)`` (390 R above 35 kft);
    held at the boundary values outside :data:`ALTITUDE_RANGE`.
    """
    h_ft = ops.clamp(h_ft, *ALTITUDE_RANGE["stevens-lewis"])
    tfac = 1.0 - 0.703e-5 * h_ft
    t = ops.if_else(ops.lt(h_ft, 35000.0), 519.0 * tfac, ops.const(390.0) + 0.0 * tfac)
    rho = 2.377e-3 * tfac**4.14
    a = ops.sqrt(1.4 * 1716.3 * t)
    p = 1715.0 * rho * t
    return AirData(rho, p, t, a)


MODELS = {"us1976": us1976, "stevens-lewis": stevens_lewis}


def air_data(ops, h_ft, model: str = "us1976") -> AirData:
    """Air data of the named model at geometric altitude ``h_ft``."""
    return MODELS[model](ops, h_ft)
