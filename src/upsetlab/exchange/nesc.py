"""The NESC F-16 (NASA/TM-2015-218675 check cases 11-13) built from its DAVE-ML files.

:func:`nesc_f16_spec` imports ``F16_aero.dml`` (checkData run), ``F16_inertia.dml`` (cg at
25 % MAC, as the package README prescribes for the check cases) and ``F16_prop.dml``
(tabulated exactly, see :func:`~upsetlab.exchange.daveml.engine_from_daveml`) into an aircraft
spec on the flat, rotating Earth of :mod:`upsetlab.model.equations` (``earth_rotation`` at the
case's latitude, constant gravity = the case's local gravity).
"""

from __future__ import annotations

from typing import Any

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


__all__ = ["nesc_f16_spec"]
