"""The NESC F-16 (NASA/TM-2015-218675 check cases 11-13) built from its DAVE-ML files.

:func:`nesc_f16_spec` imports ``F16_aero.dml`` (checkData run), ``F16_inertia.dml`` (cg at
25 % MAC, as the package README prescribes for the check cases) and ``F16_prop.dml``
(tabulated exactly, see :func:`~upsetlab.exchange.daveml.engine_from_daveml`) into an aircraft
spec on the flat, rotating Earth of :mod:`upsetlab.model.equations` (``earth_rotation`` at the
case's latitude, constant gravity = the case's local gravity).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from upsetlab.exchange.daveml import engine_from_daveml, read_daveml, spec_from_daveml
from upsetlab.reference._paths import refdata_file

F16_DIR = ("nesc", "All_models", "F16_package", "F16_S119_source")
#: Surface limits of the F-16 (Stevens & Lewis): elevator 25 deg, aileron 21.5, rudder 30, rad.
LIMITS = {"elevator": (-0.4363323, 0.4363323), "aileron": (-0.3752458, 0.3752458),
          "rudder": (-0.5235988, 0.5235988)}  # fmt: skip


def nesc_f16_spec(*, latitude: float = 0.0, gravity: float = 32.174, cg_percent_mac: float = 25.0,
                  earth_rate: float = 7.292115e-5) -> Any:  # fmt: skip
    """The NESC F-16 spec from the DAVE-ML package (``latitude`` rad, ``gravity`` ft/s^2)."""
    from upsetlab.model.spec import AircraftSpec

    aero = refdata_file(*F16_DIR, "F16_aero.dml")
    spec = spec_from_daveml(aero, inertia=refdata_file(*F16_DIR, "F16_inertia.dml"),
                            inertia_inputs={"vrsPositionOfCM": cg_percent_mac},
                            name="nesc_f16", effector_limits=LIMITS)  # fmt: skip
    engine = engine_from_daveml(read_daveml(refdata_file(*F16_DIR, "F16_prop.dml")))
    data = spec.to_dict()
    data["effectors"].insert(0, {"name": "throttle", "unit": "none", "min": 0.0, "max": 1.0})
    data["engines"] = [engine]
    data["gravity"] = {"model": "constant", "g": float(gravity)}
    data["atmosphere"] = {"model": "us1976"}
    data["earth_rotation"] = {"rate": float(earth_rate), "latitude": float(latitude)}
    data["provenance"] = (
        "NESC F-16 DAVE-ML package (F16_aero.dml checkData passed, F16_inertia.dml at "
        f"{cg_percent_mac} % MAC, F16_prop.dml tabulated exactly), NASA/TM-2015-218675"
    )
    return AircraftSpec.from_dict(data, source="nesc_f16_spec")


__all__ = ["AUTOPILOT_SETPOINTS", "DaveClosedLoop", "nesc_f16_spec"]


#: Set points of the F16_control.dml autopilot (its input variables), internal order.
AUTOPILOT_SETPOINTS = ("keasCmd", "altCmd", "baseChiCmd", "latOffset")
RHO0 = 0.0023768924  # slug/ft^3, sea-level density of the US 1976 atmosphere
FT_S_TO_KT = 3600.0 / 6076.115


class DaveClosedLoop:
    """The aircraft's simulation system closed by a DAVE-ML control law (static feedback).

    Implements the System interface (``states``, ``controls`` - here the autopilot set points
    ``keasCmd`` (kt), ``altCmd`` (ft), ``baseChiCmd`` (deg), ``latOffset`` (ft) -, ``params``,
    ``outputs``, ``nominal``, and the CasADi ``x_sym, u_sym, p_sym, f_expr, y_expr``), so the
    C, FMU and Simulink exporters take it as they take an aircraft. The control law is
    ``F16_control.dml`` evaluated over CasADi (autopilot on); its surface commands (deg) and
    power lever angle (%) drive the aircraft's effectors (throttle = PLA / 100). ``limits``
    clamps controller variables by varID (file units): the NESC simulations limit the bank
    command ``phiCmd`` to +-30 deg (their 13.3/13.4 data hold phi at 30.00 deg), which the
    DML itself does not contain.
    """

    def __init__(self, model: Any, controller: Any, fixed: dict[str, float] | None = None,
                 limits: dict[str, tuple[float, float]] | None = None) -> None:  # fmt: skip
        import copy

        import casadi as ca

        from upsetlab.model.backend import CasadiBackend

        sysm = model.sim
        self.model = model
        self.states, self.params = sysm.states, sysm.params
        self.outputs, self.nominal, self.param_info = sysm.outputs, sysm.nominal, sysm.param_info
        self.controls = AUTOPILOT_SETPOINTS
        x, p = sysm.x_sym, sysm.p_sym
        sp = ca.SX.sym("sp", len(AUTOPILOT_SETPOINTS))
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
            **{k: sp[i] for i, k in enumerate(AUTOPILOT_SETPOINTS)},
            **(fixed or {}),
        }  # fmt: skip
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

        x, sp, p, h = ca.SX.sym("x", len(self.states)), ca.SX.sym("s", 4), self.p_sym, dt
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
