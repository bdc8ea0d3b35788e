"""The Stevens & Lewis F-16 (low-fidelity tables of *Aircraft Control and Simulation*, App. A).

Built from ``f16_stevens_lewis/stevens_lewis_f16_tables.txt``; every number (tables, formula
constants, mass, geometry, limits) is read from that file.
"""

from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from upsetlab.errors import ReferenceDataError
from upsetlab.model.spec import AircraftSpec
from upsetlab.reference._common import (
    NUMBER,
    as_list,
    numbers,
    odd_extension,
    polynomial,
    search,
    term,
)
from upsetlab.reference._common import table as _table
from upsetlab.reference._paths import refdata_file

F16_FILE = ("f16_stevens_lewis", "stevens_lewis_f16_tables.txt")

#: Known typos of the book's DAMP table: (row, alpha_deg) -> (printed value, corrected value).
F16_TYPOS: dict[tuple[str, float], tuple[float, float]] = {
    ("CYp", 45.0): (-2.27, -0.227),
    ("Cmq", -5.0): (-0.540, -5.40),
}


class F16Tables:
    """The parsed contents of the Stevens & Lewis table file (angles in degrees).

    Attributes
    ----------
    alpha
        Angle-of-attack breakpoints of every aero table (deg).
    tables
        ``name -> (row label, row breakpoints, values[row, alpha])`` for CX, CM, CL_roll, CN,
        DLDA, DLDR, DNDA, DNDR; ``CZtab`` is ``values[alpha]``; ``DAMP`` rows by derivative.
    thrust
        ``IDLE``/``MIL``/``MAX`` -> values[mach, altitude] (lbf), with ``mach``/``altitude``.
    """

    def __init__(self, path: Path) -> None:
        self.path = path
        text = path.read_text(encoding="utf-8")
        self.text = text
        self.sections = _sections(text)
        self.tables: dict[str, tuple[str, list[float], np.ndarray]] = {}
        self.alpha: list[float] = []
        for key in ("CX", "CM", "CL_roll", "CN", "DLDA", "DLDR", "DNDA", "DNDR"):
            label, rows, cols, vals = self._grid(key)
            self._check_alpha(key, cols)
            self.tables[key] = (label, rows, vals)
        label, rows, cols, vals = self._grid("CZ", numeric_rows=False)
        self._check_alpha("CZ", cols)
        self.cztab = vals[rows.index("CZtab")]
        label, rows, cols, vals = self._grid("DAMP", numeric_rows=False)
        self._check_alpha("DAMP", cols)
        self.damp = {r: vals[i].copy() for i, r in enumerate(rows)}
        self.corrections: list[str] = []
        for (row, a), (printed, fixed) in F16_TYPOS.items():
            if row not in self.damp:
                raise ReferenceDataError(f"{path}: DAMP table has no row {row!r}")
            j = self.alpha.index(a)
            v = self.damp[row][j]
            if np.isclose(v, printed, rtol=0, atol=1e-9):
                self.damp[row][j] = fixed
                self.corrections.append(f"DAMP {row} at alpha={a:g} deg: {printed:g} -> {fixed:g}")
            elif not np.isclose(v, fixed, rtol=0, atol=1e-9):
                raise ReferenceDataError(
                    f"{path}: DAMP {row} at alpha={a:g} deg is {v:g}, expected the book's "
                    f"{printed:g} (typo) or the corrected {fixed:g}"
                )
        self.thrust: dict[str, np.ndarray] = {}
        self.mach: list[float] = []
        self.altitude: list[float] = []
        for level in ("IDLE", "MIL", "MAX"):
            self.thrust[level] = self._thrust(level)

    # -- parsing -------------------------------------------------------------------------------
    def _section(self, key: str) -> tuple[str, list[str]]:
        for title, lines in self.sections:
            if title.split("(")[0].split()[0] == key or title.startswith(key + " "):
                return title, lines
        raise ReferenceDataError(f"{self.path}: no section '## {key}' found")

    def _grid(
        self, key: str, numeric_rows: bool = True
    ) -> tuple[str, list[Any], list[float], np.ndarray]:
        title, lines = self._section(key)
        data = [ln.split() for ln in lines if ln.strip() and not ln.lstrip().startswith("#")]
        if len(data) < 2:
            raise ReferenceDataError(f"{self.path}: section {title!r} has no table")
        header = data[0]
        cols = [float(x) for x in header[1:]]
        rows: list[Any] = []
        vals = []
        for row in data[1:]:
            if len(row) != len(cols) + 1:
                raise ReferenceDataError(
                    f"{self.path}: section {title!r}: row {' '.join(row)!r} has {len(row) - 1} "
                    f"values, expected {len(cols)}"
                )
            rows.append(float(row[0]) if numeric_rows else row[0])
            vals.append([float(x) for x in row[1:]])
        return header[0], rows, cols, np.array(vals)

    def _check_alpha(self, key: str, cols: list[float]) -> None:
        if not self.alpha:
            self.alpha = cols
        elif cols != self.alpha:
            raise ReferenceDataError(
                f"{self.path}: section {key}: alpha breakpoints {cols} differ from {self.alpha}"
            )

    def _thrust(self, level: str) -> np.ndarray:
        title, lines = self._section(f"THRUST {level}")
        m = search(r"altitude_ft\s*=\s*(.*)$", title, self.path, f"THRUST {level} altitudes")
        alt = numbers(m.group(1))
        mach, vals = [], []
        for ln in lines:
            mm = re.match(rf"\s*M=({NUMBER})\s+(.*)$", ln)
            if mm:
                mach.append(float(mm.group(1)))
                vals.append(numbers(mm.group(2)))
        arr = np.array(vals)
        if arr.shape != (len(mach), len(alt)):
            raise ReferenceDataError(
                f"{self.path}: THRUST {level}: table shape {arr.shape}, expected "
                f"({len(mach)} Mach, {len(alt)} altitudes)"
            )
        if self.mach and (mach != self.mach or alt != self.altitude):
            raise ReferenceDataError(f"{self.path}: THRUST {level}: grid differs from IDLE")
        self.mach, self.altitude = mach, alt
        return arr

    def formula(self, pattern: str, what: str) -> list[float]:
        """Numbers captured by ``pattern`` (regex groups) anywhere in the file."""
        m = search(pattern, self.text, self.path, what, re.M)
        return [float(g) for g in m.groups()]

    def value(self, key: str, section: str = "Mass / geometry") -> float:
        """The number after ``key`` in a ``key value`` listing of ``section``."""
        _, lines = self._section(section.split()[0])
        body = "\n".join(lines)
        m = search(rf"(?<![\w]){re.escape(key)}\s+({NUMBER})", body, self.path, key)
        return float(m.group(1))


def _sections(text: str) -> list[tuple[str, list[str]]]:
    out: list[tuple[str, list[str]]] = []
    for line in text.splitlines():
        if line.startswith("## "):
            out.append((line[3:].strip(), []))
        elif out:
            out[-1][1].append(line)
    return out


@lru_cache(maxsize=4)
def _load_tables(path: Path, mtime: float) -> F16Tables:
    return F16Tables(path)


def f16_tables(path: str | Path | None = None) -> F16Tables:
    """Parse the Stevens & Lewis table file (default: the one in the reference data).

    Parameters
    ----------
    path
        The table file (default: in the reference data folder).
    """
    p = Path(path) if path is not None else refdata_file(*F16_FILE)
    if not p.is_file():
        raise ReferenceDataError(f"F-16 table file {p} does not exist")
    return _load_tables(p.resolve(), p.stat().st_mtime)


def table(*args: Any, **kw: Any) -> dict[str, Any]:
    """A table of the book: linear inside, linear extrapolation beyond the edges (its Fortran)."""
    return _table(*args, extrapolation="linear", **kw)


def f16_stevens_lewis(xcg: float = 0.35, *, path: str | Path | None = None) -> AircraftSpec:
    """The Stevens & Lewis F-16 as an :class:`AircraftSpec` named ``f16_tables``.

    Parameters
    ----------
    xcg
        cg position as a fraction of cbar aft of the MAC leading edge (book nominal 0.35,
        some book examples use 0.30 or 0.38).
    path
        Table file; default ``<refdata>/f16_stevens_lewis/stevens_lewis_f16_tables.txt``.

    Returns
    -------
    AircraftSpec
        Body-axis aerodynamics exactly as the book's formulas (without the cg-transfer terms,
        which the equations of motion apply), with the two known DAMP typos corrected. Every
        table, the engine's too, interpolates linearly inside and extrapolates linearly beyond
        its edges, as the book's Fortran does (its index clamping ``K = -1 .. 8`` keeps the edge
        cell and lets the weight leave [0, 1]): Table 3.6-2 at 130 ft/s has alpha 45.6 deg.

    Notes
    -----
    Body-axis origin at the leading edge of the MAC on the x axis (x forward): the moment
    reference is at ``x = -0.35 cbar`` and the cg at ``x = -xcg cbar``; engine thrust acts
    along the x axis through the moment reference (the book has no thrust moment).
    """
    t = f16_tables(path)
    alpha = t.alpha

    # formula constants, from the file's formula lines
    cy_b, cy_a, cy_an, cy_r, cy_rn = t.formula(
        rf"^## CY = ({NUMBER})\*beta \+ ({NUMBER})\*\(ail/({NUMBER})\) \+ ({NUMBER})"
        rf"\*\(rdr/({NUMBER})\)",
        "the CY formula",
    )
    cz_b, cz_e, cz_en = t.formula(
        rf"CZ = CZtab\(alpha\)\*\(1-\(beta/({NUMBER})\)\^2\) - ({NUMBER})\*\(el/({NUMBER})\)",
        "the CZ formula",
    )
    (cl_an, cl_rn) = t.formula(
        rf"Cl = CLtab\*sign\(beta\) \+ DLDA\*\(ail/({NUMBER})\) \+ DLDR\*\(rdr/({NUMBER})\)",
        "the Cl formula",
    )
    (cn_an, cn_rn) = t.formula(
        rf"Cn = CNtab\*sign\(beta\) \+ DNDA\*\(ail/({NUMBER})\) \+ DNDR\*\(rdr/({NUMBER})\)",
        "the Cn formula",
    )
    el_lim, ail_lim, rdr_lim = t.formula(
        rf"el \+-({NUMBER}) deg, ail \+-({NUMBER}) deg.*?rdr \+-({NUMBER}) deg", "control limits"
    )
    k1, thtl_break, k2a, k2b = t.formula(
        rf"tgear\(thtl\) = ({NUMBER})\*thtl if thtl<=({NUMBER}) else ({NUMBER})\*thtl-({NUMBER})",
        "the tgear formula",
    )
    p_mid, p_max = k1 * thtl_break, k2a * 1.0 - k2b
    if abs(p_mid - 50.0) > 0.1 or abs(p_max - 100.0) > 0.1:
        raise ReferenceDataError(
            f"{t.path}: tgear gives {p_mid:g} % at {thtl_break:g} and {p_max:g} % at 1, "
            "expected 50 and 100"
        )

    def rows_alpha(key: str) -> tuple[list[float], np.ndarray]:
        _, rows, vals = t.tables[key]
        return rows, vals.T  # values[alpha, row]

    el_bp, cx = rows_alpha("CX")
    el_bp_m, cm = rows_alpha("CM")
    absb, cl_abs = rows_alpha("CL_roll")
    absb_n, cn_abs = rows_alpha("CN")
    beta_full, cl_full = odd_extension(absb, cl_abs.T, t.path, "CL_roll")
    beta_full_n, cn_full = odd_extension(absb_n, cn_abs.T, t.path, "CN")
    d = t.damp

    def damp(name: str, rate: str) -> dict[str, Any]:
        return table(f"{name}_alpha", ["alpha"], [alpha], d[name], term(1.0, **{rate: 1}))

    def lat(key: str, eff: str, norm: float) -> dict[str, Any]:
        b, v = rows_alpha(key)
        return table(
            f"{key}_alpha_beta", ["alpha", "beta"], [alpha, b], v, term(1 / norm, **{eff: 1})
        )

    coefficients = {
        "CX": [
            table("CX_alpha_el", ["alpha", "elevator"], [alpha, el_bp], cx),
            damp("CXq", "q_hat"),
        ],
        "CY": [
            polynomial(
                "CY_beta_ail_rdr",
                [
                    term(cy_b, beta=1),
                    term(cy_a / cy_an, aileron=1),
                    term(cy_r / cy_rn, rudder=1),
                ],
            ),
            damp("CYr", "r_hat"),
            damp("CYp", "p_hat"),
        ],
        "CZ": [
            table(
                "CZ_alpha_beta",
                ["alpha"],
                [alpha],
                t.cztab,
                [term(1.0), term(-1.0 / cz_b**2, beta=2)],
            ),
            polynomial("CZ_el", [term(-cz_e / cz_en, elevator=1)]),
            damp("CZq", "q_hat"),
        ],
        "Cl": [
            table("Cl_alpha_beta", ["alpha", "beta"], [alpha, beta_full], cl_full.T),
            lat("DLDA", "aileron", cl_an),
            lat("DLDR", "rudder", cl_rn),
            damp("Clr", "r_hat"),
            damp("Clp", "p_hat"),
        ],
        "Cm": [
            table("Cm_alpha_el", ["alpha", "elevator"], [alpha, el_bp_m], cm),
            damp("Cmq", "q_hat"),
        ],
        "Cn": [
            table("Cn_alpha_beta", ["alpha", "beta"], [alpha, beta_full_n], cn_full.T),
            lat("DNDA", "aileron", cn_an),
            lat("DNDR", "rudder", cn_rn),
            damp("Cnr", "r_hat"),
            damp("Cnp", "p_hat"),
        ],
    }

    cbar = t.value("cbar")
    xcgr = t.value("xcgr")
    thrust = np.stack([t.thrust[k].T for k in ("IDLE", "MIL", "MAX")])  # [power, alt, mach]
    fixes = "; ".join(t.corrections) or "none needed (file already corrected)"
    data = {
        "schema": "upsetlab.aircraft/1",
        "name": "f16_tables",
        "description": (
            "F-16 of Stevens & Lewis, Aircraft Control and Simulation (2nd ed.), App. A: "
            "low-fidelity aero tables (subset of NASA TP-1538), engine tables and power lag."
        ),
        "provenance": (
            f"{'/'.join(F16_FILE)} (numbers from stanleybak/AeroBenchVVPython, transcribing "
            "Stevens & Lewis App. A; data from Nguyen et al., NASA TP-1538, 1979). "
            f"Typos corrected (after Morelli): {fixes}. Tables interpolate linearly and "
            "extrapolate linearly beyond their edges, as the book's Fortran; the book's "
            "cg-transfer terms CZ*(xcgr-xcg) and "
            "-CY*(xcgr-xcg)*cbar/b are left to the equations of motion."
        ),
        "units": {"system": "US", "angles": "deg"},
        "mass": {
            "mass": t.value("mass_slug"),
            "inertia": {
                "Ixx": t.value("Ixx"),
                "Iyy": t.value("Iyy"),
                "Izz": t.value("Izz"),
                "Ixz": t.value("Ixz"),
            },
            "cg": [-float(xcg) * cbar, 0.0, 0.0],
        },
        "geometry": {
            "S": t.value("S"),
            "b": t.value("b"),
            "cbar": cbar,
            "moment_reference": [-xcgr * cbar, 0.0, 0.0],
            "mac_leading_edge_x": 0.0,
        },
        "effectors": [
            {
                "name": "throttle",
                "unit": "none",
                "min": 0.0,
                "max": 1.0,
                "sign_convention": "throttle lever 0 (idle) .. 1 (max afterburner)",
            },
            {
                "name": "elevator",
                "min": -el_lim,
                "max": el_lim,
                "sign_convention": "trailing edge down positive (nose-down pitching moment)",
            },
            {
                "name": "aileron",
                "min": -ail_lim,
                "max": ail_lim,
                "sign_convention": (
                    "right aileron trailing edge down (left up) positive: negative rolling "
                    "moment (left wing down)"
                ),
            },
            {
                "name": "rudder",
                "min": -rdr_lim,
                "max": rdr_lim,
                "sign_convention": (
                    "trailing edge left positive: negative yawing moment (nose left)"
                ),
            },
        ],
        "engines": [
            {
                "name": "engine",
                "position": [-xcgr * cbar, 0.0, 0.0],
                "orientation": [0.0, 0.0, 0.0],
                "angular_momentum": t.value("he"),
                "thrust": {
                    "kind": "table",
                    "control": "throttle",
                    "power_map": [[0.0, thtl_break, 1.0], [0.0, 50.0, 100.0]],
                    "power": [0.0, 50.0, 100.0],
                    "altitude": as_list(t.altitude),
                    "mach": as_list(t.mach),
                    "thrust": as_list(thrust),
                    "lag": {"kind": "stevens-lewis"},
                    "extrapolation": "linear",
                },
            }
        ],
        "aerodynamics": {"axes": "body", "moment_axes": "body", "coefficients": coefficients},
        "gravity": {"model": "constant", "g": t.value("g")},
        "atmosphere": {"model": "stevens-lewis"},
    }
    return AircraftSpec.from_dict(data, source=str(t.path))
