"""NESC 6-DOF atmospheric check cases 1-3 (NASA/TM-2015-218675): models and reference data.

Case 1 is the dragless sphere dropped from rest, case 2 the tumbling brick without damping,
case 3 the tumbling brick with damping. The vehicles are built from the DAVE-ML files
``nesc/All_models/{cannonball,brick}_{aero,inertia}.dml``; the trajectories are the CSV files of
``nesc/Atmospheric_checkcases``.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from upsetlab.errors import InputError, ReferenceDataError
from upsetlab.model.spec import AircraftSpec
from upsetlab.reference._common import polynomial, term
from upsetlab.reference._paths import refdata_file

NESC_DIR = "nesc"
MODELS = ("nesc", "All_models")
CASES = ("nesc", "Atmospheric_checkcases")
STATE_NAMES = ("x_N", "y_E", "h", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r")
#: Earth rotation rate used by the check cases (WGS-84), rad/s.
OMEGA_EARTH = 7.292115e-5
#: Airspeed floor of the non-dimensional rates of the brick (ft/s); see :func:`nesc_brick`.
BRICK_MIN_AIRSPEED = 0.01


@lru_cache(maxsize=8)
def _dml_constants(path: Path, mtime: float) -> dict[str, tuple[float, str]]:
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as exc:
        raise ReferenceDataError(f"{path}: cannot parse DAVE-ML ({exc})") from None
    out: dict[str, tuple[float, str]] = {}
    for el in root.iter():
        if el.tag.rsplit("}", 1)[-1] != "variableDef":
            continue
        vid, init = el.get("varID"), el.get("initialValue")
        if vid is None or init is None:
            continue
        try:
            out[vid] = (float(init), el.get("units", ""))
        except ValueError:
            raise ReferenceDataError(
                f"{path}: variableDef {vid!r} initialValue {init!r} is not a number"
            ) from None
    return out


def dml_constants(name: str) -> dict[str, float]:
    """``varID -> initialValue`` of every constant of ``nesc/All_models/<name>.dml``.

    Parameters
    ----------
    name
        The DML file name without extension.
    """
    p = refdata_file(*MODELS, f"{name}.dml")
    return {k: v for k, (v, _) in _dml_constants(p.resolve(), p.stat().st_mtime).items()}


def _get(c: dict[str, float], key: str, name: str) -> float:
    if key not in c:
        raise ReferenceDataError(f"{name}.dml: no constant {key!r} (found {sorted(c)})")
    return c[key]


def _mass(inertia: dict[str, float], name: str) -> dict[str, Any]:
    g = lambda k: _get(inertia, k, name)  # noqa: E731
    return {
        "mass": g("XMASS"),
        "inertia": {
            "Ixx": g("XIXX"),
            "Iyy": g("XIYY"),
            "Izz": g("XIZZ"),
            "Ixy": g("XIXY"),
            "Ixz": g("XIZX"),
            "Iyz": g("XIYZ"),
        },
        # DXCG/DYCG/DZCG: cm relative to the moment reference (FWD, RT, DOWN) = body axes
        "cg": [g("DXCG"), g("DYCG"), g("DZCG")],
    }


def _common() -> dict[str, Any]:
    return {
        "schema": "upsetlab.aircraft/1",
        "units": {"system": "US", "angles": "rad"},
        "effectors": [],
        "engines": [],
        "gravity": {"model": "equatorial-j2"},
        "atmosphere": {"model": "us1976"},
        # the check cases start at latitude 0 on a rotating Earth; the NED frame turns with it
        "earth_rotation": {"rate": 7.292115e-5, "latitude": 0.0},
    }


def nesc_brick(damping: bool, *, drag: bool = False) -> AircraftSpec:
    """The NESC tumbling brick: case 2 (``damping=False``) or case 3 (``damping=True``).

    Parameters
    ----------
    damping
        Include the DML's rate damping ``Cl = Clp p_hat + Clr r_hat``, ``Cm = Cmq q_hat``,
        ``Cn = Cnp p_hat + Cnr r_hat`` (case 3). Case 2 has no aerodynamics at all.
    drag
        Also include the DML's constant ``CD`` (0.01). The published case 3 trajectories have
        zero aerodynamic force at every time, so the default leaves it out.

    Notes
    -----
    Origin at the brick's geometric centre (the moment reference), body axes along its edges.
    ``aerodynamics.min_airspeed`` is 0.01 ft/s (not the default 1): the reference trajectories
    compute the damping with the actual airspeed right from the drop start.
    """
    aero = dml_constants("brick_aero")
    inertia = dml_constants("brick_inertia")
    S, b, c = (_get(aero, k, "brick_aero") for k in ("SWING", "BSPAN", "CBAR"))
    coefs: dict[str, list[dict[str, Any]]] = {}
    axes = "body"
    if damping:
        d = {
            k: _get(aero, f"{k}_DAMPING", "brick_aero") for k in ("CLP", "CLR", "CMQ", "CNP", "CNR")
        }

        def poly(name: str, pairs: list[tuple[float, str]]) -> list[dict[str, Any]]:
            terms = [term(v, **{r: 1}) for v, r in pairs if v != 0.0]
            return [polynomial(name, terms)] if terms else []

        coefs["Cl"] = poly("Cl_damping", [(d["CLP"], "p_hat"), (d["CLR"], "r_hat")])
        coefs["Cm"] = poly("Cm_damping", [(d["CMQ"], "q_hat")])
        coefs["Cn"] = poly("Cn_damping", [(d["CNP"], "p_hat"), (d["CNR"], "r_hat")])
        if drag:
            axes = "wind"
            coefs["CD"] = [polynomial("CD_constant", [term(_get(aero, "CD", "brick_aero"))])]
    elif drag:
        raise InputError("nesc_brick: drag=True needs damping=True (case 2 has no aerodynamics)")
    case = 3 if damping else 2
    data = _common() | {
        "name": f"nesc_brick_case{case}" + ("_drag" if drag else ""),
        "description": (
            f"NESC check case {case}: tumbling US face brick (8 x 4 x 2.25 in, 5 lbm), "
            + ("rate damping only" if damping else "no aerodynamics")
            + (" plus constant drag" if drag else "")
            + "."
        ),
        "provenance": (
            "nesc/All_models/brick_aero.dml (Mod C) and brick_inertia.dml, NASA/TM-2015-218675 "
            "(via nasa/simupy-flight NESC_data). "
            + (
                "Damping derivatives from the DML; the DML's constant CD = 0.01 is "
                + (
                    "included."
                    if drag
                    else "omitted (the reference trajectories have zero aero force)."
                )
                if damping
                else "Case 2 has no aerodynamic forces or moments (reference aero columns zero)."
            )
        ),
        "mass": _mass(inertia, "brick_inertia"),
        "geometry": {"S": S, "b": b, "cbar": c, "moment_reference": [0.0, 0.0, 0.0]},
        "aerodynamics": {
            "axes": axes,
            "moment_axes": "body",
            "coefficients": coefs,
            # the damping moment is qbar * p_hat ~ V: the reference computes it with the actual
            # V from the drop start (V = 0.32 ft/s at t = 0.01 s), so keep the floor tiny
            "min_airspeed": BRICK_MIN_AIRSPEED,
        },
    }
    return AircraftSpec.from_dict(data, source="nesc_brick")


def nesc_sphere(*, drag: bool = False) -> AircraftSpec:
    """The NESC sphere (cannonball): case 1 is dragless (``drag=False``).

    ``drag=True`` adds the DML's constant ``CD`` (0.1, cases 6-10). Reference span and chord
    are the 6 in diameter (the DML gives only the area).

    Parameters
    ----------
    drag
        Add the constant drag coefficient.
    """
    aero = dml_constants("cannonball_aero")
    inertia = dml_constants("cannonball_inertia")
    S = _get(aero, "SWING", "cannonball_aero")
    diameter = math.sqrt(4.0 * S / math.pi)
    coefs: dict[str, list[dict[str, Any]]] = {}
    if drag:
        coefs["CD"] = [polynomial("CD_constant", [term(_get(aero, "CD", "cannonball_aero"))])]
    data = _common() | {
        "name": "nesc_sphere" + ("_drag" if drag else ""),
        "description": "NESC sphere: 1 slug, 6 in diameter cannonball"
        + (" with constant drag." if drag else ", dragless (check case 1)."),
        "provenance": (
            "nesc/All_models/cannonball_aero.dml (Rev E) and cannonball_inertia.dml, "
            "NASA/TM-2015-218675 (via nasa/simupy-flight NESC_data). "
            + (
                "CD from the DML."
                if drag
                else "Case 1 is dragless (reference aero columns are zero)."
            )
            + f" b = cbar = diameter {diameter:.4f} ft derived from S."
        ),
        "mass": _mass(inertia, "cannonball_inertia"),
        "geometry": {"S": S, "b": diameter, "cbar": diameter, "moment_reference": [0.0, 0.0, 0.0]},
        "aerodynamics": {"axes": "wind" if drag else "body", "coefficients": coefs},
    }
    return AircraftSpec.from_dict(data, source="nesc_sphere")


def nesc_case_path(number: int, sim: str = "05") -> Path:
    """Path of ``Atmos_<NN>_*/Atmos_<NN>_sim_<sim>.csv``.

    Parameters
    ----------
    number
        Check case number.
    sim
        Two-digit number of the simulation in the NESC data.
    """
    root = refdata_file(*CASES)
    nn = f"{int(number):02d}"
    folders = sorted(root.glob(f"Atmos_{nn}_*"))
    if not folders:
        have = sorted(p.name for p in root.iterdir() if p.is_dir())
        raise ReferenceDataError(f"{root}: no folder Atmos_{nn}_* (available: {', '.join(have)})")
    sim = f"{int(sim):02d}" if str(sim).isdigit() else str(sim)
    path = folders[0] / f"Atmos_{nn}_sim_{sim}.csv"
    if not path.is_file():
        have = sorted(p.stem.rsplit("_", 1)[-1] for p in folders[0].glob("*.csv"))
        raise ReferenceDataError(f"{path} does not exist (sims of case {nn}: {', '.join(have)})")
    return path


def nesc_case(number: int, sim: str = "05") -> Any:
    """The reference trajectory of NESC check case ``number`` by simulation ``sim``.

    Parameters
    ----------
    number
        Check case number.
    sim
        Two-digit number of the simulation in the NESC data (``"05"``: the default).

    Returns
    -------
    pandas.DataFrame
        Columns as in the CSV (unit in the name: ``altitudeMsl_ft``, ``eulerAngle_deg_Roll``...).
    """
    import pandas as pd

    path = nesc_case_path(number, sim)
    try:
        return pd.read_csv(path)
    except Exception as exc:  # noqa: BLE001
        raise ReferenceDataError(f"{path}: cannot read CSV ({exc})") from None


def body_from_ned(phi: float, theta: float, psi: float) -> np.ndarray:
    """Direction-cosine matrix taking NED components to body components (3-2-1 Euler).

    Parameters
    ----------
    phi, theta, psi
        Euler angles, rad.
    """
    cph, sph = math.cos(phi), math.sin(phi)
    cth, sth = math.cos(theta), math.sin(theta)
    cps, sps = math.cos(psi), math.sin(psi)
    return np.array(
        [
            [cth * cps, cth * sps, -sth],
            [sph * sth * cps - cph * sps, sph * sth * sps + cph * cps, sph * cth],
            [cph * sth * cps + sph * sps, cph * sth * sps - sph * cps, cph * cth],
        ]
    )


def nesc_initial_state(
    number: int, sim: str = "05", *, rates: str = "inertial"
) -> dict[str, float]:
    """Initial 12-state of a check case from the first row of its reference CSV.

    Parameters
    ----------
    number
        Check-case number (1, 2, 3, ...).
    sim
        Which simulation's file to read (``"05"`` has every column).
    rates
        ``"inertial"``: ``p, q, r`` are ``bodyAngularRateWrtEi`` (what the cases specify);
        ``"earth"``: less the Earth rotation seen in body axes (rates relative to the NED frame
        at the initial latitude), which is what a flat-Earth model's kinematics integrate.

    Returns
    -------
    dict
        ``x_N, y_E`` (0: the local origin is the initial point), ``h`` (ft), ``phi, theta, psi``
        (rad), ``u, v, w`` (Earth-relative velocity in body axes, ft/s), ``p, q, r`` (rad/s).
    """
    if rates not in ("inertial", "earth"):
        raise InputError(f"rates: {rates!r} is not 'inertial' or 'earth'")
    df = nesc_case(number, sim)
    row = df.iloc[0]

    def col(name: str) -> float:
        if name not in df.columns:
            raise ReferenceDataError(
                f"{nesc_case_path(number, sim)}: column {name!r} missing (use sim='05')"
            )
        return float(row[name])

    phi = math.radians(col("eulerAngle_deg_Roll"))
    theta = math.radians(col("eulerAngle_deg_Pitch"))
    psi = math.radians(col("eulerAngle_deg_Yaw"))
    c = body_from_ned(phi, theta, psi)
    v_ned = np.array([col(f"feVelocity_ft_s_{a}") for a in "XYZ"])
    u, v, w = c @ v_ned
    omega = np.radians([col(f"bodyAngularRateWrtEi_deg_s_{a}") for a in ("Roll", "Pitch", "Yaw")])
    if rates == "earth":
        lat = math.radians(col("latitude_deg"))
        earth_ned = OMEGA_EARTH * np.array([math.cos(lat), 0.0, -math.sin(lat)])
        omega = omega - c @ earth_ned
    state = dict.fromkeys(STATE_NAMES, 0.0)
    state.update(
        h=col("altitudeMsl_ft"),
        phi=phi,
        theta=theta,
        psi=psi,
        u=float(u),
        v=float(v),
        w=float(w),
        p=float(omega[0]),
        q=float(omega[1]),
        r=float(omega[2]),
    )
    return state
