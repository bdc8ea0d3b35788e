"""The NESC F-16 (NASA/TM-2015-218675 check cases 11-13) built from its DAVE-ML files.

:func:`nesc_f16_spec` imports ``F16_aero.dml`` (checkData run), ``F16_inertia.dml`` (cg at
25 % MAC, as the package README prescribes for the check cases) and ``F16_prop.dml``
(tabulated exactly, see :func:`~upsetlab.exchange.daveml.engine_from_daveml`) into an aircraft
spec on the WGS-84 rotating ellipsoid with J2 gravitation (:mod:`upsetlab.model.earth`), the
Earth of the check cases (or, for comparison, the flat Earth turning with the Earth).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from upsetlab.exchange.daveml import engine_from_daveml, read_daveml, spec_from_daveml
from upsetlab.reference._paths import refdata_file

F16_DIR = ("nesc", "All_models", "F16_package", "F16_S119_source")
#: Surface limits of the F-16 (Stevens & Lewis): elevator 25 deg, aileron 21.5, rudder 30, rad.
LIMITS = {"elevator": (-0.4363323, 0.4363323), "aileron": (-0.3752458, 0.3752458),
          "rudder": (-0.5235988, 0.5235988)}  # fmt: skip


def nesc_f16_spec(*, earth: str = "wgs84", latitude: float = 0.0, gravity: float | None = None,
                  cg_percent_mac: float = 25.0,
                  earth_rate: float = 7.292115e-5) -> Any:  # fmt: skip
    """The NESC F-16 spec from the DAVE-ML package.

    ``earth="wgs84"`` (the check cases' Earth: the WGS-84 rotating ellipsoid with J2
    gravitation, :mod:`upsetlab.model.earth`; ``gravity=G`` instead puts a constant ``G``
    ft/s^2 along the local down, as the package README's own simulation did with 32.174;
    ``latitude`` (rad) is then that of the steady-motion system). ``earth="flat"``: the flat
    Earth turning with the Earth at ``latitude`` (``earth_rotation``), constant ``gravity``
    (default 32.174).
    """
    from upsetlab.errors import InputError
    from upsetlab.model.spec import AircraftSpec

    if earth not in ("wgs84", "flat"):
        raise InputError(f"earth: {earth!r} is not 'wgs84' or 'flat'")
    aero = refdata_file(*F16_DIR, "F16_aero.dml")
    spec = spec_from_daveml(aero, inertia=refdata_file(*F16_DIR, "F16_inertia.dml"),
                            inertia_inputs={"vrsPositionOfCM": cg_percent_mac},
                            name="nesc_f16", effector_limits=LIMITS)  # fmt: skip
    engine = engine_from_daveml(read_daveml(refdata_file(*F16_DIR, "F16_prop.dml")))
    data = spec.to_dict()
    data["effectors"].insert(0, {"name": "throttle", "unit": "none", "min": 0.0, "max": 1.0})
    data["engines"] = [engine]
    data["atmosphere"] = {"model": "us1976"}
    if earth == "wgs84":
        data["earth"] = {"model": "wgs84", "omega": float(earth_rate), "latitude": float(latitude)}
        data["gravity"] = (
            {"model": "j2"} if gravity is None else {"model": "constant", "g": float(gravity)}
        )
    else:
        data["gravity"] = {"model": "constant", "g": float(32.174 if gravity is None else gravity)}
        data["earth_rotation"] = {"rate": float(earth_rate), "latitude": float(latitude)}
    data["provenance"] = (
        "NESC F-16 DAVE-ML package (F16_aero.dml checkData passed, F16_inertia.dml at "
        f"{cg_percent_mac} % MAC, F16_prop.dml tabulated exactly), NASA/TM-2015-218675"
    )
    return AircraftSpec.from_dict(data, source="nesc_f16_spec")


def nesc_wgs84_state(row: Any) -> dict[str, float]:
    """The WGS-84 12-state of one row of a NESC check-case CSV (a mapping of its columns).

    Geodetic latitude, longitude (rad) and altitude (ft); Euler angles relative to the local
    NED frame; ``u, v, w`` the Earth-relative velocity ``feVelocity`` in body axes; ``p, q, r``
    the inertial body rates ``bodyAngularRateWrtEi``.

    Parameters
    ----------
    row
        One row of the CSV (``pandas.Series`` or a mapping of column name to value).
    """
    from upsetlab.model.backend import NUMPY
    from upsetlab.model.equations import ned_to_body

    phi, theta, psi = (math.radians(float(row[f"eulerAngle_deg_{c}"]))
                       for c in ("Roll", "Pitch", "Yaw"))  # fmt: skip
    v_ned = [float(row[f"feVelocity_ft_s_{a}"]) for a in "XYZ"]
    u, v, w = (float(c) for c in ned_to_body(NUMPY, phi, theta, psi, v_ned))
    p, q, r = (math.radians(float(row[f"bodyAngularRateWrtEi_deg_s_{c}"]))
               for c in ("Roll", "Pitch", "Yaw"))  # fmt: skip
    return {"latitude": math.radians(float(row["latitude_deg"])),
            "longitude": math.radians(float(row["longitude_deg"])),
            "h": float(row["altitudeMsl_ft"]), "phi": phi, "theta": theta, "psi": psi,
            "u": u, "v": v, "w": w, "p": p, "q": q, "r": r}  # fmt: skip


__all__ = ["AUTOPILOT_SETPOINTS", "DaveClosedLoop", "autopilot_trims", "nesc_f16_spec",
           "nesc_wgs84_state"]  # fmt: skip


#: Set points of the F16_control.dml autopilot (its input variables), internal order.
AUTOPILOT_SETPOINTS = ("keasCmd", "altCmd", "baseChiCmd", "latOffset")
RHO0 = 0.0023768924  # slug/ft^3, sea-level density of the US 1976 atmosphere
FT_S_TO_KT = 3600.0 / 6076.115


class DaveClosedLoop:
    """The aircraft's simulation system closed by a DAVE-ML control law (static feedback).

    Implements the System interface (``states``, ``controls`` - here the autopilot set points
    ``setpoints``, by default F16_control.dml's ``keasCmd`` (kt), ``altCmd`` (ft),
    ``baseChiCmd`` (deg), ``latOffset`` (ft); F16_gnc.dml takes ``("keasCmd", "altCmd")``
    and, on a WGS-84 model, gets its geodetic latitude/longitude feedback from the state -,
    ``params``, ``outputs``, ``nominal``, and the CasADi ``x_sym, u_sym, p_sym, f_expr,
    y_expr``), so the
    C, FMU and Simulink exporters take it as they take an aircraft. The control law is
    ``F16_control.dml`` evaluated over CasADi (autopilot on); its surface commands (deg) and
    power lever angle (%) drive the aircraft's effectors (throttle = PLA / 100). The file's own
    ``minValue``/``maxValue`` limits act (bank command ``phiCmd`` +-30 deg, course correction
    ``deltaChiCmd`` +-30 deg, pitch correction ``deltaThetaCmd`` +-5 deg, stick and throttle
    totals); ``limits`` clamps further controller variables by varID (file units).
    """

    def __init__(self, model: Any, controller: Any, fixed: dict[str, float] | None = None,
                 limits: dict[str, tuple[float, float]] | None = None,
                 setpoints: tuple[str, ...] = AUTOPILOT_SETPOINTS) -> None:  # fmt: skip
        import copy

        import casadi as ca

        from upsetlab.model.backend import CasadiBackend

        sysm = model.sim
        self.model = model
        self.states, self.params = sysm.states, sysm.params
        self.outputs, self.nominal, self.param_info = sysm.outputs, sysm.nominal, sysm.param_info
        self.controls = tuple(setpoints)
        x, p = sysm.x_sym, sysm.p_sym
        sp = ca.SX.sym("sp", len(self.controls))
        y0 = ca.substitute(sysm.y_expr, sysm.u_sym, ca.DM.zeros(sysm.nu))  # air data: no u
        yi = sysm.index_y
        xi = sysm.index_x
        rd = 180.0 / np.pi
        keas = ca.sqrt(2.0 * y0[yi["qbar"]] / RHO0) * FT_S_TO_KT
        inputs = {
            "sasOn": 1.0, "apOn": 1.0, "throttle": 0.0, "longStk": 0.0, "latStk": 0.0,
            "pedal": 0.0, "altMsl": x[xi["h"]], "Vequiv": keas,
            "alpha": y0[yi["alpha"]] * rd, "beta": y0[yi["beta"]] * rd,
            "phi": x[xi["phi"]] * rd, "theta": x[xi["theta"]] * rd, "psi": x[xi["psi"]] * rd,
            "pb": x[xi["p"]], "qb": x[xi["q"]], "rb": x[xi["r"]],
            **{k: sp[i] for i, k in enumerate(self.controls)},
            **(fixed or {}),
        }  # fmt: skip
        if "latitude" in xi:  # WGS-84 model: F16_gnc.dml's navigation feedback (deg, lon wrapped)
            lon = x[xi["longitude"]]
            inputs.setdefault("ownshipN_deg", x[xi["latitude"]] * rd)
            inputs.setdefault("ownshipE_deg", ca.atan2(ca.sin(lon), ca.cos(lon)) * rd)
        if limits:  # clamp controller variables (e.g. the bank command), in the file's units
            controller = copy.deepcopy(controller)
            for vid, (lo, hi) in limits.items():
                var = controller.variables[vid]
                node = {"op": "max", "args": [var.calculation, float(lo)]}
                var.calculation = {"op": "min", "args": [node, float(hi)]}
        ops = CasadiBackend()
        vals = controller.evaluate(ops, inputs)
        cmd = {"elevator": vals["el"] / rd, "aileron": vals["ail"] / rd,
               "rudder": vals["rdr"] / rd, "throttle": vals["PWR"] / 100.0}  # fmt: skip
        u = ca.vertcat(*[cmd[c] for c in sysm.controls])
        self.command_fn = ca.Function("commands", [x, sp], [u])
        self.x_sym, self.u_sym, self.p_sym = x, sp, p
        self.f_expr = ca.substitute(sysm.f_expr, sysm.u_sym, u)
        self.y_expr = ca.substitute(sysm.y_expr, sysm.u_sym, u)
        self.f_fn = ca.Function("f_cl", [x, sp, p], [self.f_expr])

    def simulate_rk4(self, x0: np.ndarray, setpoints, duration: float, dt: float):
        """Fixed-step RK4; ``setpoints(t, x) -> vector`` held over each step (the lateral
        deviation of 13.4 is a function of position). Returns (times, states)."""
        import casadi as ca

        x, p, h = ca.SX.sym("x", len(self.states)), self.p_sym, dt
        sp = ca.SX.sym("s", len(self.controls))
        f = self.f_fn
        k1 = f(x, sp, p)
        k2 = f(x + 0.5 * h * k1, sp, p)
        k3 = f(x + 0.5 * h * k2, sp, p)
        k4 = f(x + h * k3, sp, p)
        step = ca.Function("step", [x, sp, p], [x + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)])
        n = int(round(duration / dt))
        xs = np.empty((n + 1, len(self.states)))
        xs[0] = x0
        for k in range(n):
            xs[k + 1] = np.asarray(step(xs[k], setpoints(k * dt, xs[k]), self.nominal)).ravel()
        return np.arange(n + 1) * dt, xs


def autopilot_trims(model: Any, law: Any, x: Any, u: Any, setpoints: Any, *,
                    engaged: bool = True, names: tuple[str, ...] = AUTOPILOT_SETPOINTS,
                    fixed: dict[str, float] | None = None) -> dict[str, float]:  # fmt: skip
    """``trimmedPilotControl_long`` and ``_throttle`` (varIDs ``longStkTrim``,
    ``throttleTrim``) that make F16_control.dml command the trim ``u`` at state ``x``.

    ``engaged=False``: with SAS and autopilot off, as the package README prescribes (the
    mixer: ``el = -25 totalLongCmd`` deg, ``PLA = 100 totalThrottle`` %); the autopilot then
    starts with the LQR's offsets from the file's design trim (``trimmedAlpha``, ...).
    ``engaged=True``: with the autopilot on at the ``setpoints`` (values of ``names``; other
    law inputs in ``fixed``), so the closed loop starts in equilibrium (what NESC sim 05 shows:
    no transient before the 5 s step). Both are solved
    by Newton on the two commands (the law is linear in these inputs inside its limits).

    Parameters
    ----------
    model
        The compiled NESC F-16 (``CompiledModel``).
    law
        The control law (``DaveModel`` of F16_control.dml or F16_gnc.dml).
    x, u
        Trimmed state and effector commands (vectors of ``model.sim``).
    setpoints, names
        Values and varIDs of the law's set-point inputs.
    engaged
        Trim with the autopilot engaged (True) or with SAS and autopilot off (False).
    fixed
        Further law inputs by varID (e.g. ``circlePoleSW`` of F16_gnc.dml).
    """
    from upsetlab.errors import ModelDefinitionError

    ic = list(model.sim.controls)
    u = np.asarray(u, dtype=float)
    de, thr = u[ic.index("elevator")], u[ic.index("throttle")]
    trims = {"longStkTrim": -math.degrees(de) / 25.0, "throttleTrim": float(thr)}
    modes = {} if engaged else {"sasOn": 0.0, "apOn": 0.0}
    for _ in range(5):
        loop = DaveClosedLoop(model, law, fixed={**(fixed or {}), **trims, **modes},
                              setpoints=names)  # fmt: skip
        c = np.asarray(loop.command_fn(x, np.asarray(setpoints, float))).ravel()
        e_de, e_thr = c[ic.index("elevator")] - de, c[ic.index("throttle")] - thr
        if abs(e_de) < 1e-13 and abs(e_thr) < 1e-13:
            return trims
        trims = {"longStkTrim": trims["longStkTrim"] + math.degrees(e_de) / 25.0,
                 "throttleTrim": trims["throttleTrim"] - float(e_thr)}  # fmt: skip
    raise ModelDefinitionError(
        f"autopilot_trims: the control law does not reach the trim commands (left: elevator "
        f"{e_de:.3g} rad, throttle {e_thr:.3g}; a limit of the law is active)"
    )
