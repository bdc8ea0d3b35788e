"""Mean-wind models: steady wind, the MIL-F-8785C wind-shear profile, a microburst.

Every model gives the wind velocity in NED axes (ft/s; ``w_N, w_E, w_D``, ``w_D`` positive
down) at a position ``(x_N, y_E, h)`` (ft, ``h`` the height above ground) and time ``t``,
vectorized over NumPy arrays: ``model.velocity(t, x_N, y_E, h) -> (w_N, w_E, w_D)``.
The aircraft's air-relative velocity is its ground velocity minus the wind.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from upsetlab.errors import InputError


def _finite(name: str, value: float, *, positive: bool = False) -> float:
    v = float(value)
    if not math.isfinite(v) or (positive and v <= 0.0):
        kind = "a positive number" if positive else "a finite number"
        raise InputError(f"{name}: {value!r} is not {kind}")
    return v


@dataclass(frozen=True)
class SteadyWind:
    """A uniform, constant wind ``speed`` (ft/s) blowing *from* ``direction`` (rad from north,
    the meteorological convention), with an optional vertical part ``down`` (ft/s)."""

    speed: float = 0.0
    direction: float = 0.0
    down: float = 0.0

    @property
    def uniform(self) -> bool:
        """True: the same wind at every position (a simulation need not sample it per state)."""
        return True

    def velocity(self, t, x_N, y_E, h):
        """Wind (w_N, w_E, w_D), ft/s, broadcast to the shape of the inputs."""
        shape = np.broadcast(np.asarray(t), np.asarray(x_N), np.asarray(y_E), np.asarray(h)).shape
        s = _finite("speed", self.speed)
        d = _finite("direction", self.direction)
        wn, we = -s * math.cos(d), -s * math.sin(d)  # blowing *to* direction + pi
        return (np.full(shape, wn), np.full(shape, we), np.full(shape, float(self.down)))

    def to_dict(self) -> dict[str, Any]:
        """Plain data."""
        return {"kind": "steady", **self.__dict__}


@dataclass(frozen=True)
class WindShear:
    """MIL-F-8785C low-altitude wind shear: the logarithmic profile
    ``W(h) = W20 ln(h / z0) / ln(20 / z0)`` for 3 ft < h < 1000 ft (``z0 = 0.15`` ft for
    Category C flight phases, 2.0 ft otherwise), from ``direction`` (rad from north); constant
    above 1000 ft and zero at and below 3 ft (the specification's range)."""

    w20: float
    direction: float = 0.0
    z0: float = 0.15

    def speed(self, h):
        """Mean wind speed (ft/s) at height ``h`` (ft)."""
        w20 = _finite("w20", self.w20)
        z0 = _finite("z0", self.z0, positive=True)
        hh = np.clip(np.asarray(h, dtype=float), 3.0, 1000.0)
        w = w20 * np.log(hh / z0) / math.log(20.0 / z0)
        return np.where(np.asarray(h, dtype=float) <= 3.0, 0.0, w)

    def velocity(self, t, x_N, y_E, h):
        """Wind (w_N, w_E, w_D), ft/s."""
        s = self.speed(np.broadcast_to(h, np.broadcast(t, x_N, y_E, h).shape))
        d = _finite("direction", self.direction)
        return (-s * math.cos(d), -s * math.sin(d), np.zeros_like(s))

    def to_dict(self) -> dict[str, Any]:
        """Plain data."""
        return {"kind": "shear", **self.__dict__}


#: Shaping constants of the Oseguera-Bowles microburst profile.
OB_C1, OB_C2 = -0.15, -3.2175


@dataclass(frozen=True)
class Microburst:
    """Axisymmetric downburst of Oseguera & Bowles (NASA TM-100632, 1988).

    With ``r`` the horizontal distance from the centre ``(x_c, y_c)``, ``z`` the height,
    ``E(z) = exp(c1 z / z_m) - exp(c2 z / z_m)`` (``c1 = -0.15``, ``c2 = -3.2175``):

    * radial outflow ``u = lambda R^2 / (2 r) E(z) (1 - exp(-(r / R)^2))``
    * vertical ``w_up = -lambda [z_m / c1 (exp(c1 z / z_m) - 1) - z_m / c2 (exp(c2 z / z_m) - 1)]
      exp(-(r / R)^2)``

    which conserves mass exactly (``(1/r) d(r u)/dr + dw/dz = 0``) and vanishes at the ground.
    ``lam`` (1/s) scales the strength; :meth:`with_max_outflow` picks it from the peak
    horizontal wind.

    Parameters
    ----------
    x_c, y_c
        Centre, ft (NED north and east).
    radius
        Radius ``R`` of the downdraft column, ft.
    z_m
        Height of the strongest outflow, ft.
    lam
        Strength ``lambda``, 1/s.
    """

    x_c: float = 0.0
    y_c: float = 0.0
    radius: float = 2000.0
    z_m: float = 100.0
    lam: float = 0.05

    def velocity(self, t, x_N, y_E, h):
        """Wind (w_N, w_E, w_D), ft/s."""
        R = _finite("radius", self.radius, positive=True)
        zm = _finite("z_m", self.z_m, positive=True)
        lam = _finite("lam", self.lam)
        dx = np.asarray(x_N, dtype=float) - self.x_c
        dy = np.asarray(y_E, dtype=float) - self.y_c
        z = np.clip(np.asarray(h, dtype=float), 0.0, None)
        dx, dy, z = np.broadcast_arrays(dx, dy, z)
        r = np.hypot(dx, dy)
        g = np.exp(-((r / R) ** 2))
        e1, e2 = np.exp(OB_C1 * z / zm), np.exp(OB_C2 * z / zm)
        E = e1 - e2
        # u / r is finite at the centre: (1 - g) / r^2 -> 1 / R^2
        x2 = (r / R) ** 2
        q = np.where(x2 > 1e-8, -np.expm1(-x2) / np.where(x2 > 1e-8, x2, 1.0), 1.0 - x2 / 2)
        u_over_r = lam / 2.0 * E * q  # = u / r
        w_up = -lam * (zm / OB_C1 * (e1 - 1.0) - zm / OB_C2 * (e2 - 1.0)) * g
        return (u_over_r * dx, u_over_r * dy, -w_up)

    def max_outflow(self) -> float:
        """The largest horizontal wind speed of the field (ft/s), at height z_m-ish, r ~ 1.12 R."""
        from scipy.optimize import minimize_scalar

        R, zm = self.radius, self.z_m
        x = minimize_scalar(
            lambda s: -(1 - math.exp(-(s**2))) / s, bounds=(0.1, 5), method="bounded"
        ).x
        zs = minimize_scalar(
            lambda z: -(math.exp(OB_C1 * z / zm) - math.exp(OB_C2 * z / zm)),
            bounds=(0.0, 10 * zm), method="bounded",
        ).x  # fmt: skip
        E = math.exp(OB_C1 * zs / zm) - math.exp(OB_C2 * zs / zm)
        return abs(self.lam) * R / 2.0 * E * (1 - math.exp(-(x**2))) / x

    def with_max_outflow(self, speed: float) -> Microburst:
        """The same microburst scaled to a peak horizontal wind of ``speed`` ft/s."""
        base = Microburst(self.x_c, self.y_c, self.radius, self.z_m, 1.0)
        return Microburst(self.x_c, self.y_c, self.radius, self.z_m, speed / base.max_outflow())

    def to_dict(self) -> dict[str, Any]:
        """Plain data."""
        return {"kind": "microburst", **self.__dict__}


__all__ = ["Microburst", "SteadyWind", "WindShear"]
