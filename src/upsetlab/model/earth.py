"""The WGS-84 rotating ellipsoidal Earth: navigation kinematics, Earth and transport rates, gravity.

The option ``earth: {model: wgs84}`` of an aircraft spec replaces the flat Earth's navigation
states ``x_N, y_E`` by geodetic latitude and longitude (rad); ``h`` is the height above the
ellipsoid (ft). Everything else keeps the flat-Earth conventions of
:mod:`upsetlab.model.equations`: ``u, v, w`` are the body-axis components of the velocity
relative to the Earth (the air mass at rest on the rotating Earth), ``p, q, r`` the body rates
relative to inertial space, and ``phi, theta, psi`` the Euler angles 3-2-1 of the body relative
to the local geodetic north-east-down frame. The equations (e.g. Stevens, Lewis & Johnson,
*Aircraft Control and Simulation*, 3rd ed., sections 1.6-1.7 and 5.8):

* navigation: ``lat' = v_N / (R_M + h)``, ``lon' = v_E / ((R_N + h) cos lat)``, ``h' = -v_D``
  with the meridian and prime-vertical radii of curvature ``R_M = a (1-e^2) / W^3``,
  ``R_N = a / W``, ``W = sqrt(1 - e^2 sin^2 lat)``;
* rates: Earth rate ``w_ie = Omega [cos lat, 0, -sin lat]`` and transport rate
  ``w_en = [lon' cos lat, -lat', -lon' sin lat]`` (NED); the Euler angles integrate the body rate
  relative to the NED frame ``w_nb = w_ib - C_bn (w_ie + w_en)``; the aerodynamic rates are
  relative to the Earth (the air mass), ``w_ib - C_bn w_ie``;
* translation (derivative in body axes of the Earth-relative velocity):
  ``v' = F/m + g - (w_ib + w_ie) x v``, with ``g`` the gravitation less the centrifugal
  acceleration ``Omega x (Omega x r)``;
* gravity ``j2``: the zonal-harmonic J2 gravitation of the WGS-84 Earth at the ECEF position of
  (lat, h), ``G = -mu/r^3 [x (1 + k (1 - 5 z^2/r^2)), y (...), z (1 + k (3 - 5 z^2/r^2))]``,
  ``k = 1.5 J2 (a/r)^2``, plus ``Omega^2 [x, y, 0]``; ``constant``: ``g`` along the local
  geodetic down (no centrifugal term; the F-16 package README's own simulation).

The functions take a backend ``ops`` (CasADi SX, NumPy, SymPy) and are written once. The NumPy
helpers :func:`geodetic_to_ecef` and :func:`ecef_to_geodetic` convert positions (tests, data).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

#: WGS-84 defining constants (NIMA TR8350.2) in feet.
WGS84_A = 6378137.0 / 0.3048  # semi-major axis, ft
WGS84_F = 1.0 / 298.257223563  # flattening
WGS84_OMEGA = 7.292115e-5  # Earth rotation rate, rad/s
WGS84_MU = 3.986004418e14 / 0.3048**3  # gravitational parameter, ft^3/s^2
WGS84_J2 = 1.082626684e-3  # second zonal harmonic (the NESC check cases' value)


@dataclass(frozen=True)
class EarthTerms:
    """What the rigid-body equations need from the round Earth at one state (body axes)."""

    omega_ie_b: list[Any]  # Earth rate in body axes, rad/s
    omega_in_b: list[Any]  # Earth rate plus transport rate in body axes, rad/s
    gravity_b: list[Any]  # gravity (gravitation less centrifugal) in body axes, ft/s^2
    gravity_magnitude: Any  # |gravity|, ft/s^2 (for load factors)
    nav_rates: dict[str, Any]  # latitude', longitude', h'


def radii(ops, lat, a: float, e2: float):
    """Meridian and prime-vertical radii of curvature ``(R_M, R_N)`` at geodetic ``lat``.

    Parameters
    ----------
    ops
        Backend.
    lat
        Geodetic latitude, rad.
    a, e2
        Semi-major axis (ft) and first eccentricity squared of the ellipsoid.
    """
    s = ops.sin(lat)
    w2 = 1.0 - e2 * s * s
    w = ops.sqrt(w2)
    return a * (1.0 - e2) / (w2 * w), a / w


def j2_gravity_ned(ops, lat, h, *, a: float, e2: float, mu: float, j2: float, omega: float):
    """J2 gravitation less the centrifugal acceleration, NED components ``(g_N, g_E, g_D)``.

    Independent of longitude (the field is axially symmetric), so the ECEF position is taken in
    the meridian plane: ``x = (R_N + h) cos lat``, ``z = (R_N (1-e^2) + h) sin lat``.

    Parameters
    ----------
    ops
        Backend.
    lat, h
        Geodetic latitude (rad) and height above the ellipsoid (ft).
    a, e2, mu, j2, omega
        Semi-major axis (ft), eccentricity squared, gravitational parameter (ft^3/s^2),
        second zonal harmonic, rotation rate (rad/s; 0 gives the gravitation alone).
    """
    sl, cl = ops.sin(lat), ops.cos(lat)
    _, rn = radii(ops, lat, a, e2)
    x = (rn + h) * cl
    z = (rn * (1.0 - e2) + h) * sl
    r2 = x * x + z * z
    r = ops.sqrt(r2)
    k = 1.5 * j2 * a * a / r2
    zz = 5.0 * z * z / r2
    c = -mu / (r2 * r)
    gx = c * x * (1.0 + k * (1.0 - zz)) + omega * omega * x
    gz = c * z * (1.0 + k * (3.0 - zz))
    return -sl * gx + cl * gz, 0.0 * gx, -cl * gx - sl * gz


def j2_gravitation_magnitude(lat: float, h: float, **kw: float) -> float:
    """|J2 gravitation| (no centrifugal term), ft/s^2 - what NESC's ``localGravity`` prints.

    Parameters
    ----------
    lat, h
        Geodetic latitude (rad) and height (ft).
    **kw
        ``a, e2, mu, j2`` other than WGS-84's.
    """
    unknown = set(kw) - {"a", "e2", "mu", "j2"}
    if unknown:
        from upsetlab.errors import InputError

        raise InputError(f"j2_gravitation_magnitude: unknown keyword {sorted(unknown)[0]!r}")
    from upsetlab.model.backend import NUMPY

    gn, _, gd = j2_gravity_ned(NUMPY, lat, h, **{**_defaults(), **kw, "omega": 0.0})
    return float(math.hypot(gn, gd))


def _defaults() -> dict[str, float]:
    return {"a": WGS84_A, "e2": WGS84_F * (2.0 - WGS84_F), "mu": WGS84_MU, "j2": WGS84_J2,
            "omega": WGS84_OMEGA}  # fmt: skip


def wgs84_terms(ops, earth: Any, gravity: Any, lat, h, v_ned, body_from_ned, prm) -> EarthTerms:
    """The round-Earth terms at geodetic ``lat`` (rad) and height ``h`` (ft).

    Parameters
    ----------
    ops
        Backend.
    earth
        The spec's :class:`~upsetlab.model.spec.WGS84Earth`.
    gravity
        The spec's gravity (``J2Gravity`` or ``ConstantGravity``).
    v_ned
        Earth-relative velocity, NED (ft/s).
    body_from_ned
        ``f(vector_ned) -> vector_body`` (the Euler 3-2-1 rotation of the current attitude).
    prm
        Parameters by name (``g`` of a constant gravity).
    """
    a, f, om = earth.a, earth.f, earth.omega
    e2 = f * (2.0 - f)
    rm, rn = radii(ops, lat, a, e2)
    sl, cl = ops.sin(lat), ops.cos(lat)
    vn, ve, vd = v_ned
    lat_dot = vn / (rm + h)
    lon_dot = ve / ((rn + h) * cl)
    w_ie = [om * cl, 0.0 * cl, -om * sl]
    w_en = [ve / (rn + h), -lat_dot, -ve * sl / ((rn + h) * cl)]
    w_in = [w_ie[i] + w_en[i] for i in range(3)]
    if getattr(gravity, "model", "") == "j2":
        g_ned = j2_gravity_ned(ops, lat, h, a=a, e2=e2, mu=gravity.mu, j2=gravity.j2, omega=om)
        gmag = ops.sqrt(g_ned[0] * g_ned[0] + g_ned[2] * g_ned[2])
    else:  # constant magnitude along the local geodetic down
        g = prm["g"]
        g_ned = (0.0 * sl, 0.0 * sl, g + 0.0 * sl)
        gmag = g
    return EarthTerms(
        omega_ie_b=body_from_ned(w_ie),
        omega_in_b=body_from_ned(w_in),
        gravity_b=body_from_ned(list(g_ned)),
        gravity_magnitude=gmag,
        nav_rates={"latitude": lat_dot, "longitude": lon_dot, "h": -vd},
    )


def geodetic_to_ecef(lat: float, lon: float, h: float, *, a: float = WGS84_A,
                     f: float = WGS84_F) -> np.ndarray:  # fmt: skip
    """ECEF position (ft) of geodetic latitude, longitude (rad) and height (ft).

    Parameters
    ----------
    lat, lon, h
        Geodetic latitude and longitude (rad), height above the ellipsoid (ft).
    a, f
        Semi-major axis (ft) and flattening (WGS-84 by default).
    """
    e2 = f * (2.0 - f)
    rn = a / math.sqrt(1.0 - e2 * math.sin(lat) ** 2)
    return np.array([(rn + h) * math.cos(lat) * math.cos(lon),
                     (rn + h) * math.cos(lat) * math.sin(lon),
                     (rn * (1.0 - e2) + h) * math.sin(lat)])  # fmt: skip


def ecef_to_geodetic(xyz: Any, *, a: float = WGS84_A, f: float = WGS84_F) -> tuple[float, ...]:
    """Geodetic ``(lat, lon, h)`` (rad, rad, ft) of an ECEF position (ft), by fixed-point
    iteration on the latitude (converges to 1e-15 rad in a few steps off the poles' axis).

    Parameters
    ----------
    xyz
        ECEF position, ft.
    a, f
        Semi-major axis (ft) and flattening (WGS-84 by default).
    """
    x, y, z = (float(v) for v in xyz)
    e2 = f * (2.0 - f)
    lon = math.atan2(y, x)
    p = math.hypot(x, y)
    lat = math.atan2(z, p * (1.0 - e2))
    h = 0.0
    for _ in range(50):
        rn = a / math.sqrt(1.0 - e2 * math.sin(lat) ** 2)
        h_new = p / math.cos(lat) - rn if abs(lat) < 1.4 else z / math.sin(lat) - rn * (1 - e2)
        lat_new = math.atan2(z, p * (1.0 - e2 * rn / (rn + h_new)))
        done = abs(lat_new - lat) < 1e-15 and abs(h_new - h) < 1e-9
        lat, h = lat_new, h_new
        if done:
            break
    return lat, lon, h


__all__ = [
    "WGS84_A", "WGS84_F", "WGS84_J2", "WGS84_MU", "WGS84_OMEGA", "EarthTerms",
    "ecef_to_geodetic", "geodetic_to_ecef", "j2_gravitation_magnitude", "j2_gravity_ned",
    "radii", "wgs84_terms",
]  # fmt: skip
