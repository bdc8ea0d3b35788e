"""The equations of motion, written once over a backend (CasADi SX, NumPy or SymPy).

Flat-Earth rigid-body six-degree-of-freedom dynamics in body axes with Euler angles 3-2-1, a
full inertia tensor, gravity, aerodynamic forces and moments moved from the moment reference
point to the centre of gravity, engine thrust, thrust moments and engine gyroscopic moments.

Two systems are assembled from the same functions:

* the **simulation** system: states ``[x_N, y_E, h, phi, theta, psi, u, v, w, p, q, r]`` plus
  auxiliary states for engine lags (``<engine>_power`` or ``<engine>_thrust``) and actuators
  (``<effector>_actuator``, the position; second-order actuators also
  ``<effector>_actuator_rate``); position limits and rate limits of the actuators act here only;
* the **steady-motion** system of the paper (section III): the nine states
  ``[phi, theta, psi, p, q, r, u, v, w]`` with altitude a parameter, engines and actuators at
  their equilibrium (deflection = command, power = commanded power), so equilibria of it are
  the steady motions (level flight, climbs, turns, sideslips).

Every physical quantity that an analysis may vary is a parameter ``p`` of the compiled
functions (mass, inertia, cg, aerodynamic scale factors, effector states, engine states,
gravity, and, in the steady system, altitude).

Wind and gusts (:data:`DISTURBANCES`) are optional inputs of the simulation system: the mean
wind in NED axes ``wind_N, wind_E, wind_D`` (ft/s) and the gust velocities ``u_g, v_g, w_g``
(ft/s, body axes) and rotary gusts ``p_g, q_g, r_g`` (rad/s) of MIL-F-8785C. The air data
come from the air-relative body velocity ``v_b - R_bn w_ned - v_gust`` and the aerodynamic
rates are the body rates minus the gust rates; the states stay the ground-relative velocity
and the inertial rates (navigation and rigid body unchanged). Without disturbances
(``dist=None``) the expressions are exactly those of the undisturbed equations.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from upsetlab.model.aero import BlendedPolynomialComponent, TableComponent
from upsetlab.model.atmosphere import air_data
from upsetlab.model.earth import j2_gravity_ned, wgs84_terms
from upsetlab.model.spec import (
    COEFFICIENTS,
    AircraftSpec,
    ConstantGravity,
    Degraded,
    DirectThrust,
    FirstOrderLag,
    StevensLewisLag,
    Stuck,
    TableThrust,
)

STATES_SIM = ("x_N", "y_E", "h", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r")
STATES_STEADY = ("phi", "theta", "psi", "p", "q", "r", "u", "v", "w")
#: Simulation states with ``earth: wgs84`` (geodetic latitude, longitude in rad; h ft).
STATES_SIM_WGS84 = ("latitude", "longitude", *STATES_SIM[2:])

#: Disturbance inputs of the simulation system (ft/s, rad/s): mean wind in NED axes, gust
#: velocities in body axes, rotary gusts.
DISTURBANCES = ("wind_N", "wind_E", "wind_D", "u_g", "v_g", "w_g", "p_g", "q_g", "r_g")

#: Extra outputs of the disturbed simulation system: ground speed (horizontal, ft/s), ground
#: track (rad from north), air-relative body velocity (ft/s).
DISTURBED_OUTPUTS = ("ground_speed", "track", "u_air", "v_air", "w_air")

#: Outputs of both systems, in this order (angles rad, speeds ft/s, rates rad/s).
OUTPUTS = (
    "V", "alpha", "beta", "gamma", "psi_dot", "phi_dot", "theta_dot", "climb_rate",
    "n_x", "n_y", "n_z", "mach", "qbar", "altitude", "thrust",
    "CX", "CY", "CZ", "Cl", "Cm", "Cn",
    "phi", "theta", "psi", "p", "q", "r", "u", "v", "w",
)  # fmt: skip

OUTPUT_DESCRIPTIONS = {
    "V": "true airspeed, ft/s",
    "alpha": "angle of attack, rad",
    "beta": "sideslip angle, rad",
    "gamma": "flight-path angle, rad",
    "psi_dot": "turn rate (Euler yaw rate), rad/s",
    "phi_dot": "Euler roll rate, rad/s",
    "theta_dot": "Euler pitch rate, rad/s",
    "climb_rate": "rate of climb, ft/s",
    "n_x": "load factor along body x (aero + thrust) / weight",
    "n_y": "load factor along body y / weight",
    "n_z": "normal load factor, positive up (-Z / weight)",
    "mach": "Mach number",
    "qbar": "dynamic pressure, lbf/ft^2",
    "altitude": "altitude, ft",
    "thrust": "total thrust, lbf",
    "CX": "body-axis aerodynamic force coefficient X",
    "CY": "body-axis aerodynamic force coefficient Y",
    "CZ": "body-axis aerodynamic force coefficient Z",
    "Cl": "body-axis rolling-moment coefficient about the moment reference",
    "Cm": "body-axis pitching-moment coefficient about the moment reference",
    "Cn": "body-axis yawing-moment coefficient about the moment reference",
    "ground_speed": "horizontal speed over the ground, ft/s (with disturbances)",
    "track": "ground track angle from north, rad (with disturbances)",
    "u_air": "air-relative body velocity x, ft/s (with disturbances)",
    "v_air": "air-relative body velocity y, ft/s (with disturbances)",
    "w_air": "air-relative body velocity z, ft/s (with disturbances)",
}


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def matvec(m, v):
    return [m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2] for i in range(3)]


def inverse3(m):
    """Inverse of a 3x3 matrix given as nested lists (adjugate / determinant)."""
    a, b, c = m[0]
    d, e, f = m[1]
    g, h, i = m[2]
    co = [
        [e * i - f * h, -(b * i - c * h), b * f - c * e],
        [-(d * i - f * g), a * i - c * g, -(a * f - c * d)],
        [d * h - e * g, -(a * h - b * g), a * e - b * d],
    ]
    det = a * co[0][0] + b * co[1][0] + c * co[2][0]
    return [[co[r][s] / det for s in range(3)] for r in range(3)]


def euler_rates(ops, phi, theta, p, q, r):
    """Euler 3-2-1 angle rates from body rates."""
    sphi, cphi = ops.sin(phi), ops.cos(phi)
    ttheta, ctheta = ops.tan(theta), ops.cos(theta)
    qr = q * sphi + r * cphi
    return p + qr * ttheta, q * cphi - r * sphi, qr / ctheta


def body_to_ned(ops, phi, theta, psi, vb):
    """Rotate a body-axis vector into north-east-down axes (Euler 3-2-1)."""
    sf, cf = ops.sin(phi), ops.cos(phi)
    st, ct = ops.sin(theta), ops.cos(theta)
    sp, cp = ops.sin(psi), ops.cos(psi)
    u, v, w = vb
    n = u * ct * cp + v * (sf * st * cp - cf * sp) + w * (cf * st * cp + sf * sp)
    e = u * ct * sp + v * (sf * st * sp + cf * cp) + w * (cf * st * sp - sf * cp)
    d = -u * st + v * sf * ct + w * cf * ct
    return n, e, d


def ned_to_body(ops, phi, theta, psi, vn):
    """Rotate a north-east-down vector into body axes (Euler 3-2-1)."""
    sf, cf = ops.sin(phi), ops.cos(phi)
    st, ct = ops.sin(theta), ops.cos(theta)
    sp, cp = ops.sin(psi), ops.cos(psi)
    n, e, d = vn
    x = ct * cp * n + ct * sp * e - st * d
    y = (sf * st * cp - cf * sp) * n + (sf * st * sp + cf * cp) * e + sf * ct * d
    z = (cf * st * cp + sf * sp) * n + (cf * st * sp - sf * cp) * e + cf * ct * d
    return [x, y, z]


def rigid_body(ops, phi, theta, vb, omega, force, moment, mass, inertia, h_rotor, g,
               omega_earth=None):  # fmt: skip
    """Translational and rotational accelerations in body axes.

    ``force`` excludes gravity; ``moment`` is about the cg; ``h_rotor`` is the angular momentum
    of spinning engine parts in body axes. ``vb`` is the velocity relative to the (flat) Earth
    and ``omega`` the inertial body rate; ``omega_earth`` (body axes) adds the Coriolis term
    of a rotating Earth: ``vdot = F/m + g - (omega + omega_earth) x v``.
    """
    p, q, r = omega
    if omega_earth is not None:
        p, q, r = p + omega_earth[0], q + omega_earth[1], r + omega_earth[2]
    u, v, w = vb
    st, ct = ops.sin(theta), ops.cos(theta)
    sf, cf = ops.sin(phi), ops.cos(phi)
    udot = r * v - q * w - g * st + force[0] / mass
    vdot = p * w - r * u + g * sf * ct + force[1] / mass
    wdot = q * u - p * v + g * cf * ct + force[2] / mass
    p, q, r = omega
    h_total = [a + b for a, b in zip(matvec(inertia, omega), h_rotor, strict=True)]
    rhs = [mi - ci for mi, ci in zip(moment, cross(omega, h_total), strict=True)]
    omega_dot = matvec(inverse3(inertia), rhs)
    return [udot, vdot, wdot], omega_dot


def wind_angles(ops, u, v, w):
    """Airspeed, angle of attack and sideslip (``beta = atan2(v, sqrt(u^2 + w^2))``)."""
    V = ops.sqrt(u * u + v * v + w * w)
    alpha = ops.atan2(w, u)
    beta = ops.atan2(v, ops.sqrt(u * u + w * w))
    return V, alpha, beta


@dataclass(frozen=True)
class ParameterInfo:
    name: str
    nominal: float
    description: str


def parameters_of(spec: AircraftSpec, *, steady: bool) -> list[ParameterInfo]:
    """The parameters of the compiled functions of ``spec``, with their nominal values."""
    m = spec.mass
    out = [
        ParameterInfo("mass", m.mass, "mass, slug"),
        ParameterInfo("Ixx", m.inertia.Ixx, "inertia about x, slug ft^2"),
        ParameterInfo("Iyy", m.inertia.Iyy, "inertia about y, slug ft^2"),
        ParameterInfo("Izz", m.inertia.Izz, "inertia about z, slug ft^2"),
        ParameterInfo("Ixy", m.inertia.Ixy, "product of inertia xy, slug ft^2"),
        ParameterInfo("Ixz", m.inertia.Ixz, "product of inertia xz, slug ft^2"),
        ParameterInfo("Iyz", m.inertia.Iyz, "product of inertia yz, slug ft^2"),
        ParameterInfo("x_cg", m.cg[0], "cg x (forward), ft"),
        ParameterInfo("y_cg", m.cg[1], "cg y (right), ft"),
        ParameterInfo("z_cg", m.cg[2], "cg z (down), ft"),
    ]
    if isinstance(spec.gravity, ConstantGravity):
        out.append(ParameterInfo("g", spec.gravity.g, "gravitational acceleration, ft/s^2"))
    for c in COEFFICIENTS[spec.aerodynamics.axes]:
        out.append(ParameterInfo(f"scale_{c}", 1.0, f"scale factor on aerodynamic {c}"))
    for e in spec.effectors:
        st = e.state
        stuck = isinstance(st, Stuck)
        out.append(ParameterInfo(f"{e.name}.stuck", 1.0 if stuck else 0.0, "1 if stuck"))
        out.append(
            ParameterInfo(f"{e.name}.position", st.position if stuck else 0.0, "stuck position")
        )
        out.append(
            ParameterInfo(
                f"{e.name}.effectiveness",
                st.effectiveness if isinstance(st, Degraded) else 1.0,
                "fraction of the effect produced",
            )
        )
    for case in spec.damage:
        out.append(
            ParameterInfo(
                f"damage.{case.name}", case.fraction, "damage fraction (0 intact .. 1 damaged)"
            )
        )
    for eng in spec.engines:
        out.append(
            ParameterInfo(
                f"{eng.name}.factor", 0.0 if eng.state == "out" else 1.0, "thrust factor (0 = out)"
            )
        )
    if steady:
        out.append(ParameterInfo("altitude", 0.0, "altitude of the steady motion, ft"))
        if spec.earth is not None:  # WGS-84 Earth (model/earth.py): where the motion is
            out.append(ParameterInfo("latitude", spec.earth.latitude, "geodetic latitude, rad"))
    return out


def auxiliary_states(spec: AircraftSpec) -> list[str]:
    """Names of the simulation's engine and actuator states."""
    names = []
    for eng in spec.engines:
        if isinstance(eng.thrust, TableThrust) and eng.thrust.lag is not None:
            names.append(f"{eng.name}_power")
        elif isinstance(eng.thrust, DirectThrust) and eng.time_constant is not None:
            names.append(f"{eng.name}_thrust")
    for e in spec.effectors:
        if e.time_constant is not None:
            names.append(f"{e.name}_actuator")
        elif e.natural_frequency is not None:
            names += [f"{e.name}_actuator", f"{e.name}_actuator_rate"]
    return names


def _rtau(ops, dp):
    """Stevens & Lewis reciprocal engine time constant (1/s) of a power change ``dp`` (%)."""
    mid = 1.9 - 0.036 * dp
    return ops.if_else(ops.lt(dp, 25.0), ops.const(1.0) + 0.0 * dp,
                       ops.if_else(ops.lt(dp, 50.0), mid, ops.const(0.1) + 0.0 * dp))  # fmt: skip


def stevens_lewis_power_rate(ops, power, power_cmd):
    """Stevens & Lewis F-16 power-level dynamics (afterburner logic), %/s."""
    cmd_hi = ops.lt(49.99999999, power_cmd)
    act_hi = ops.lt(49.99999999, power)
    hi_hi = 5.0 * (power_cmd - power)
    hi_lo = _rtau(ops, 60.0 - power) * (60.0 - power)
    lo_hi = 5.0 * (40.0 - power)
    lo_lo = _rtau(ops, power_cmd - power) * (power_cmd - power)
    return ops.if_else(cmd_hi, ops.if_else(act_hi, hi_hi, hi_lo), ops.if_else(act_hi, lo_hi, lo_lo))


def _sum_components(ops, env, comps):
    """Sum of the components' values (None for no components)."""
    total = None
    for comp in comps:
        val = comp.evaluate(ops, env)
        total = val if total is None else total + val
    return total


def _interp1(ops, xs, ys, x):
    bps = [np.asarray(xs, dtype=float)]
    return ops.table("power_map", bps, np.asarray(ys, dtype=float), [x])


class AircraftEquations:
    """The equations of one aircraft specification, evaluable over any backend.

    Parameters
    ----------
    spec
        The validated aircraft specification.
    """

    def __init__(self, spec: AircraftSpec) -> None:
        self.spec = spec
        self.controls = [e.name for e in spec.effectors]
        self.aux_states = auxiliary_states(spec)
        #: simulation states: geodetic navigation with the WGS-84 Earth (model/earth.py)
        self.sim_states = STATES_SIM if spec.earth is None else STATES_SIM_WGS84
        self.params_sim = parameters_of(spec, steady=False)
        self.params_steady = parameters_of(spec, steady=True)
        self.coefficient_names = COEFFICIENTS[spec.aerodynamics.axes]

    def table_grids(
        self, blend_lookups: bool = True
    ) -> list[tuple[list[np.ndarray], np.ndarray, str, str]]:
        """``(breakpoints, values, interpolation, extrapolation[, group])`` of every aerodynamic
        table, and (``blend_lookups``) of the coefficient tables of the compact blends.

        (For grouped lookups: equal grids with equal modes and group share one interpolant.)
        """
        grids = []
        groups = [self.spec.aerodynamics.coefficients]
        groups += [case.coefficients for case in self.spec.damage]
        for coefficients in groups:
            for comps in coefficients.values():
                for comp in comps:
                    if isinstance(comp, TableComponent):
                        grids.append(comp.lookup)
                    elif blend_lookups and isinstance(comp, BlendedPolynomialComponent):
                        grids.extend(comp.lookup_tables())
        return grids

    # -- pieces ---------------------------------------------------------------------------------
    def effective_deflections(self, ops, positions: Mapping[str, Any], prm: Mapping[str, Any]):
        """What the aerodynamics and engines see: stuck position or actual, times effectiveness."""
        out = {}
        for e in self.spec.effectors:
            s = prm[f"{e.name}.stuck"]
            pos = (1.0 - s) * positions[e.name] + s * prm[f"{e.name}.position"]
            out[e.name] = prm[f"{e.name}.effectiveness"] * pos
        return out

    def aero_coefficients(self, ops, env: Mapping[str, Any], prm: Mapping[str, Any]):
        """The six coefficients in the model's axes (damage increments and scale factors applied).

        ``C = scale_C * (sum of C's components + sum_k damage.<k> * (sum of case k's
        components of C))``.
        """
        coefs = {}
        for c in self.coefficient_names:
            total = _sum_components(ops, env, self.spec.aerodynamics.coefficients.get(c, []))
            for case in self.spec.damage:
                inc = _sum_components(ops, env, case.coefficients.get(c, []))
                if inc is not None:
                    term = prm[f"damage.{case.name}"] * inc
                    total = term if total is None else total + term
            if total is None:
                total = ops.const(0.0)
            coefs[c] = prm[f"scale_{c}"] * total
        return coefs

    def body_coefficients(self, ops, coefs, alpha, beta):
        """Body-axis force and moment coefficients from the model's axes."""
        axes = self.spec.aerodynamics.axes
        ca, sa = ops.cos(alpha), ops.sin(alpha)
        if axes == "body":
            cx, cy, cz = coefs["CX"], coefs["CY"], coefs["CZ"]
        elif axes == "stability":
            cx = -coefs["CD"] * ca + coefs["CL"] * sa
            cy = coefs["CY"]
            cz = -coefs["CD"] * sa - coefs["CL"] * ca
        else:  # wind axes: [-CD, CC, -CL] rotated by beta then alpha
            cb, sb = ops.cos(beta), ops.sin(beta)
            xw, yw, zw = -coefs["CD"], coefs["CC"], -coefs["CL"]
            cx = ca * cb * xw - ca * sb * yw - sa * zw
            cy = sb * xw + cb * yw
            cz = sa * cb * xw - sa * sb * yw + ca * zw
        cl, cm, cn = coefs["Cl"], coefs["Cm"], coefs["Cn"]
        if self.spec.aerodynamics.moment_axes == "stability":
            cl, cn = cl * ca - cn * sa, cl * sa + cn * ca
        return cx, cy, cz, cl, cm, cn

    def engine_thrusts(self, ops, eff, aux, prm, h, mach, *, steady: bool):
        """Thrust of each engine (lbf) and derivatives of the engine states."""
        thrusts, aux_dot = [], {}
        for eng in self.spec.engines:
            th = eng.thrust
            factor = prm[f"{eng.name}.factor"]
            if isinstance(th, DirectThrust):
                cmd = th.fraction * eff[th.control]
                key = f"{eng.name}_thrust"
                if not steady and key in aux:
                    aux_dot[key] = (cmd - aux[key]) / eng.time_constant
                    t = aux[key]
                else:
                    t = cmd
            else:
                thr = eff[th.control]
                pcmd = thr if th.power_map is None else _interp1(ops, *th.power_map, thr)
                key = f"{eng.name}_power"
                if not steady and key in aux:
                    power = aux[key]
                    if isinstance(th.lag, FirstOrderLag):
                        aux_dot[key] = (pcmd - power) / th.lag.time_constant
                    elif isinstance(th.lag, StevensLewisLag):
                        aux_dot[key] = stevens_lewis_power_rate(ops, power, pcmd)
                else:
                    power = pcmd
                tab = th.thrust_table()
                bps, vals = tab.grid
                t = ops.table(
                    f"{eng.name}_thrust_table", bps, vals, [power, h, mach],
                    "linear", tab.extrapolation,
                )  # fmt: skip
            thrusts.append(factor * t)
        return thrusts, aux_dot

    # -- assembled systems ------------------------------------------------------------------------
    def evaluate(
        self,
        ops,
        x: Mapping[str, Any],
        u: Mapping[str, Any],
        prm: Mapping[str, Any],
        *,
        steady: bool,
        aux: Mapping[str, Any] | None = None,
        dist: Mapping[str, Any] | None = None,
    ) -> tuple[dict[str, Any], dict[str, Any]]:
        """State derivatives and outputs.

        Parameters
        ----------
        ops
            Backend (:data:`~upsetlab.model.backend.CASADI`, ``NUMPY`` or ``SYMPY``).
        x
            States by name (``STATES_STEADY`` or ``STATES_SIM``).
        u
            Effector commands by name.
        prm
            Parameters by name (see :func:`parameters_of`).
        steady
            True for the nine-state steady-motion system, False for the simulation system.
        aux
            Auxiliary (engine, actuator) states of the simulation system.
        dist
            Disturbances by name (:data:`DISTURBANCES`), simulation system only. ``None``
            (default): no wind, and the expressions are those of the undisturbed system.

        Returns
        -------
        (derivatives, outputs)
            Dictionaries keyed by state names and by :data:`OUTPUTS` (and, with ``dist``,
            :data:`DISTURBED_OUTPUTS`).
        """
        spec = self.spec
        aux = dict(aux or {})
        phi, theta, psi = x["phi"], x["theta"], x["psi"]
        u_, v_, w_ = x["u"], x["v"], x["w"]
        p_, q_, r_ = x["p"], x["q"], x["r"]
        h = prm["altitude"] if steady else x["h"]
        # rates relative to the air mass (the Earth) for kinematics and aerodynamics
        omega_earth = None
        p_rel, q_rel, r_rel = p_, q_, r_
        rot = spec.earth_rotation
        if rot is not None and rot.rate != 0.0:
            lat = rot.latitude
            wn = [rot.rate * float(np.cos(lat)), 0.0, -rot.rate * float(np.sin(lat))]
            omega_earth = ned_to_body(ops, phi, theta, psi, wn)
            p_rel, q_rel, r_rel = p_ - omega_earth[0], q_ - omega_earth[1], r_ - omega_earth[2]
        # --- WGS-84 rotating ellipsoidal Earth (model/earth.py) ------------------------------
        round_earth = None
        p_nb, q_nb, r_nb = p_rel, q_rel, r_rel  # body rates relative to the local NED frame
        if spec.earth is not None:
            lat = prm["latitude"] if steady else x["latitude"]
            v_ned = body_to_ned(ops, phi, theta, psi, [u_, v_, w_])
            to_body = lambda vn: ned_to_body(ops, phi, theta, psi, vn)  # noqa: E731
            round_earth = wgs84_terms(ops, spec.earth, spec.gravity, lat, h, v_ned, to_body, prm)
            omega_earth = round_earth.omega_ie_b
            p_rel, q_rel, r_rel = p_ - omega_earth[0], q_ - omega_earth[1], r_ - omega_earth[2]
            w_in = round_earth.omega_in_b
            p_nb, q_nb, r_nb = p_ - w_in[0], q_ - w_in[1], r_ - w_in[2]
        # --- end WGS-84 ------------------------------------------------------------------------

        # actuators: in simulation the surfaces follow their lagged states; commands are clamped
        positions, aux_dot = {}, {}
        for e in spec.effectors:
            key = f"{e.name}_actuator"
            if not steady and key in aux and e.natural_frequency is not None:
                # second order (x'' = wn^2 (u - x) - 2 zeta wn x' when no limit acts), with the
                # rate limit on the commanded rate, which the rate follows by a first-order lag
                # 1 / (2 zeta wn): the rate is a running average of values within the limit, so
                # it stays within it; the surface stops at its position limits
                wn, zeta = e.natural_frequency, e.damping
                target = ops.clamp(u[e.name], e.min, e.max)
                rate_cmd = (wn / (2.0 * zeta)) * (target - aux[key])
                if e.rate_limit is not None:
                    rate_cmd = ops.clamp(rate_cmd, -e.rate_limit, e.rate_limit)
                rkey = f"{key}_rate"
                aux_dot[key] = aux[rkey]
                aux_dot[rkey] = (2.0 * zeta * wn) * (rate_cmd - aux[rkey])
                positions[e.name] = ops.clamp(aux[key], e.min, e.max)
            elif not steady and key in aux:
                target = ops.clamp(u[e.name], e.min, e.max)
                rate = (target - aux[key]) / e.time_constant
                if e.rate_limit is not None:
                    rate = ops.clamp(rate, -e.rate_limit, e.rate_limit)
                aux_dot[key] = rate
                positions[e.name] = aux[key]
            elif not steady:
                positions[e.name] = ops.clamp(u[e.name], e.min, e.max)
            else:
                positions[e.name] = u[e.name]
        eff = self.effective_deflections(ops, positions, prm)

        # air-relative velocity and rates (the states are ground-relative and inertial)
        ua, va, wa = u_, v_, w_
        pa, qa, ra = p_rel, q_rel, r_rel
        if dist is not None:
            if steady:
                raise ValueError("disturbances are inputs of the simulation system only")
            wind = [dist["wind_N"], dist["wind_E"], dist["wind_D"]]
            wb = ned_to_body(ops, phi, theta, psi, wind)
            ua = u_ - wb[0] - dist["u_g"]
            va = v_ - wb[1] - dist["v_g"]
            wa = w_ - wb[2] - dist["w_g"]
            pa, qa, ra = p_rel - dist["p_g"], q_rel - dist["q_g"], r_rel - dist["r_g"]
        air = air_data(ops, h, spec.atmosphere.model)
        V, alpha, beta = wind_angles(ops, ua, va, wa)
        qbar = 0.5 * air.density * V * V
        mach = V / air.speed_of_sound
        geo = spec.geometry
        v_rates = ops.fmax(V, spec.aerodynamics.min_airspeed)
        env = {
            "alpha": alpha,
            "beta": beta,
            "p_hat": pa * geo.b / (2.0 * v_rates),
            "q_hat": qa * geo.cbar / (2.0 * v_rates),
            "r_hat": ra * geo.b / (2.0 * v_rates),
            "mach": mach,
            "altitude": h,
            "airspeed": V,
            **eff,
        }
        coefs = self.aero_coefficients(ops, env, prm)
        cx, cy, cz, cl, cm, cn = self.body_coefficients(ops, coefs, alpha, beta)
        qs = qbar * geo.S
        f_aero = [qs * cx, qs * cy, qs * cz]
        m_ref = [qs * geo.b * cl, qs * geo.cbar * cm, qs * geo.b * cn]
        r_cg = [prm["x_cg"], prm["y_cg"], prm["z_cg"]]
        arm = [geo.moment_reference[i] - r_cg[i] for i in range(3)]
        moment = [a + b for a, b in zip(m_ref, cross(arm, f_aero), strict=True)]
        force = list(f_aero)

        thrusts, eng_dot = self.engine_thrusts(ops, eff, aux, prm, h, mach, steady=steady)
        aux_dot.update(eng_dot)
        h_rotor = [ops.const(0.0)] * 3
        thrust_total = ops.const(0.0)
        for eng, t in zip(spec.engines, thrusts, strict=True):
            _, pitch, yaw = eng.orientation
            d = [np.cos(pitch) * np.cos(yaw), np.cos(pitch) * np.sin(yaw), -np.sin(pitch)]
            ft = [t * float(di) for di in d]
            force = [a + b for a, b in zip(force, ft, strict=True)]
            arm_e = [eng.position[i] - r_cg[i] for i in range(3)]
            moment = [a + b for a, b in zip(moment, cross(arm_e, ft), strict=True)]
            if eng.angular_momentum != 0.0:
                hr = prm[f"{eng.name}.factor"] * eng.angular_momentum
                h_rotor = [a + hr * float(di) for a, di in zip(h_rotor, d, strict=True)]
            thrust_total = thrust_total + t

        inertia = [
            [prm["Ixx"], -prm["Ixy"], -prm["Ixz"]],
            [-prm["Ixy"], prm["Iyy"], -prm["Iyz"]],
            [-prm["Ixz"], -prm["Iyz"], prm["Izz"]],
        ]
        g = self.gravity(ops, h, prm) if round_earth is None else round_earth.gravity_magnitude
        vdot, omega_dot = rigid_body(
            ops, phi, theta, [u_, v_, w_], [p_, q_, r_], force, moment,
            prm["mass"], inertia, h_rotor, g if round_earth is None else 0.0, omega_earth,
        )  # fmt: skip
        if round_earth is not None:  # WGS-84: gravity is a vector (J2 has a north component)
            vdot = [vdot[i] + round_earth.gravity_b[i] for i in range(3)]
        phi_dot, theta_dot, psi_dot = euler_rates(ops, phi, theta, p_nb, q_nb, r_nb)
        n_dot, e_dot, d_dot = body_to_ned(ops, phi, theta, psi, [u_, v_, w_])

        der = {
            "phi": phi_dot, "theta": theta_dot, "psi": psi_dot,
            "u": vdot[0], "v": vdot[1], "w": vdot[2],
            "p": omega_dot[0], "q": omega_dot[1], "r": omega_dot[2],
        }  # fmt: skip
        if not steady:
            nav = {"x_N": n_dot, "y_E": e_dot, "h": -d_dot}
            der.update(nav if round_earth is None else round_earth.nav_rates)  # WGS-84: lat, lon
            der.update(aux_dot)
        weight = prm["mass"] * g
        out = {
            "V": V, "alpha": alpha, "beta": beta,
            "gamma": ops.atan2(-d_dot, ops.sqrt(n_dot * n_dot + e_dot * e_dot)),
            "psi_dot": psi_dot, "phi_dot": phi_dot, "theta_dot": theta_dot,
            "climb_rate": -d_dot,
            "n_x": force[0] / weight, "n_y": force[1] / weight, "n_z": -force[2] / weight,
            "mach": mach, "qbar": qbar, "altitude": h + 0.0 * V, "thrust": thrust_total + 0.0 * V,
            "CX": cx, "CY": cy, "CZ": cz, "Cl": cl, "Cm": cm, "Cn": cn,
            "phi": phi, "theta": theta, "psi": psi, "p": p_, "q": q_, "r": r_,
            "u": u_, "v": v_, "w": w_,
        }  # fmt: skip
        if dist is not None:
            out.update({
                "ground_speed": ops.sqrt(n_dot * n_dot + e_dot * e_dot),
                "track": ops.atan2(e_dot, n_dot),
                "u_air": ua, "v_air": va, "w_air": wa,
            })  # fmt: skip
        return der, out

    def gravity(self, ops, h, prm):
        grav = self.spec.gravity
        if isinstance(grav, ConstantGravity):
            return prm["g"]
        if self.spec.earth is not None:  # J2 on the WGS-84 Earth: |g| at the steady latitude
            lat = prm.get("latitude", self.spec.earth.latitude)
            g_n, _, g_d = j2_gravity_ned(ops, lat, h, a=self.spec.earth.a, mu=grav.mu, j2=grav.j2,
                                         e2=self.spec.earth.f * (2.0 - self.spec.earth.f),
                                         omega=self.spec.earth.omega)  # fmt: skip
            return ops.sqrt(g_n * g_n + g_d * g_d)
        r = grav.radius + h
        ratio = grav.radius / r
        return grav.mu / (r * r) * (1.0 + 1.5 * grav.j2 * ratio * ratio) - grav.omega**2 * r

    def equilibrium_aux(
        self, u: Mapping[str, float], params: Mapping[str, float] | None = None
    ) -> dict[str, float]:
        """Engine and actuator states in equilibrium with the commands ``u``.

        ``params`` overrides the nominal parameters (a stuck or degraded throttle changes the
        power the engine settles at).
        """
        from upsetlab.model.backend import NUMPY

        prm = {p.name: p.nominal for p in self.params_sim}
        prm.update(params or {})
        positions = {e.name: float(np.clip(u[e.name], e.min, e.max)) for e in self.spec.effectors}
        eff = self.effective_deflections(NUMPY, positions, prm)
        out = {}
        for eng in self.spec.engines:
            th = eng.thrust
            if f"{eng.name}_power" in self.aux_states:
                thr = eff[th.control]
                pc = thr if th.power_map is None else float(np.interp(thr, *th.power_map))
                out[f"{eng.name}_power"] = float(pc)
            if f"{eng.name}_thrust" in self.aux_states:
                out[f"{eng.name}_thrust"] = float(th.fraction * eff[th.control])
        for e in self.spec.effectors:
            if f"{e.name}_actuator" in self.aux_states:
                out[f"{e.name}_actuator"] = positions[e.name]
            if f"{e.name}_actuator_rate" in self.aux_states:
                out[f"{e.name}_actuator_rate"] = 0.0
        return out
