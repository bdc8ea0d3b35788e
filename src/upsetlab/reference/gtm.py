"""The NASA GTM T2 (5.5 % Generic Transport Model) of GTM_DesignSim, from its aero database.

Built from ``gtm_t2/T2_polynomial_aerodatabase.mat`` (tables) and ``gtm_t2/gtm_t2_parameters.txt``
(mass, geometry, engines, actuator limits).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from upsetlab.errors import ReferenceDataError
from upsetlab.model.spec import AircraftSpec
from upsetlab.reference._common import NUMBER, mirror_index, numbers, search, table
from upsetlab.reference._paths import refdata_file

GTM_DIR = "gtm_t2"
GTM_MAT = "T2_polynomial_aerodatabase.mat"
GTM_PARAMS = "gtm_t2_parameters.txt"

SIX = ("CX", "CY", "CZ", "Cl", "Cm", "Cn")
LONG3 = ("CX", "CZ", "Cm")
LAT3 = ("CY", "Cl", "Cn")
#: Sign of each coefficient under the left/right mirror (beta -> -beta, y -> -y).
MIRROR_SIGN = {"CX": 1.0, "CY": -1.0, "CZ": 1.0, "Cl": -1.0, "Cm": 1.0, "Cn": -1.0}


@dataclass
class GTMTables:
    """Tables of the aero database, rebuilt for one elevator, aileron and rudder (angles deg).

    Every ``*_values`` array has the coefficient as its last index, in the order of the
    matching ``*_names`` tuple.
    """

    path: Path
    alpha: list[float]
    beta: list[float]
    base: np.ndarray  # [alpha, beta, 6]
    elev: list[float]
    elevator: np.ndarray  # [alpha, beta, elev, 3] CX CZ Cm (stab = 0, all four segments)
    ail: list[float]
    aileron: np.ndarray  # [alpha, beta, ail, 6]  right(+a) + left(-a) by mirror
    rud: list[float]
    rudder: np.ndarray  # [alpha, beta, rud, 6]  full range by mirror
    rates: dict[str, tuple[list[float], list[float], np.ndarray]] = field(default_factory=dict)
    rate_offsets: dict[str, float] = field(default_factory=dict)
    sym_nonzero: int = 0
    aileron_left: np.ndarray | None = None  # [alpha, beta, ail, 6] the left (mirrored) part
    damage: GTMDamage | None = None


@dataclass
class GTMDamage:
    """``dC6_damage`` of the aero database (angles deg; case index last but one).

    ``base[alpha, beta, case, 6]`` increments of the six coefficients; ``scale[alpha, case,
    rate, 6]`` factors on the oscillatory-rate tables ``dC3_p/q/r`` (rate = p, q, r);
    ``inc[alpha, case, rate, 6]`` derivative increments (per unit ``p_hat``, ``q_hat``,
    ``r_hat``).
    """

    cases: list[str]
    alpha: list[float]
    beta: list[float]
    base: np.ndarray
    scale_alpha: list[float]
    scale: np.ndarray
    inc_alpha: list[float]
    inc: np.ndarray


def _struct(mat: dict[str, Any], name: str, path: Path) -> Any:
    if name not in mat:
        raise ReferenceDataError(f"{path}: variable {name!r} missing from the aero database")
    return mat[name]


def _axis(s: Any, name: str) -> list[float]:
    return [float(x) for x in np.atleast_1d(getattr(s, name))]


@lru_cache(maxsize=2)
def _load_tables(path: Path, mtime: float) -> GTMTables:
    import scipy.io

    try:
        mat = scipy.io.loadmat(str(path), squeeze_me=True, struct_as_record=False)
    except Exception as exc:  # noqa: BLE001 - any reader failure is a data problem
        raise ReferenceDataError(f"{path}: cannot read the MAT file ({exc})") from None
    bas = _struct(mat, "C6_bas", path)
    alpha, beta = _axis(bas, "alpha"), _axis(bas, "beta")
    base = np.asarray(bas.data, dtype=float)
    ib = mirror_index(beta, path, "beta")

    def same_grid(s: Any, name: str) -> None:
        if _axis(s, "alpha") != alpha or _axis(s, "beta") != beta:
            raise ReferenceDataError(f"{path}: {name} alpha/beta grid differs from C6_bas")

    # symmetry correction: uint8 flags, all zero in the released database (see docs)
    sym = _struct(mat, "dC3_sym", path)
    same_grid(sym, "dC3_sym")
    sym_nonzero = int(np.count_nonzero(np.asarray(sym.data)))

    # elevator: slice stab = 0; four segments at 0.25 each moving together = 1.0 * table
    ele = _struct(mat, "dC3_ele", path)
    same_grid(ele, "dC3_ele")
    stab = _axis(ele, "stab")
    if 0.0 not in stab:
        raise ReferenceDataError(f"{path}: dC3_ele has no stab = 0 slice (stab {stab})")
    elev = _axis(ele, "elev")
    elevator = np.asarray(ele.data, dtype=float)[:, :, stab.index(0.0), :, :]
    elevator = elevator - elevator[:, :, [elev.index(0.0)], :]  # zero at zero (already is)

    # aileron: right table; left by mirror at (alpha, -beta, -aileron)
    ail_s = _struct(mat, "dC6_ail", path)
    same_grid(ail_s, "dC6_ail")
    ail = _axis(ail_s, "ail")
    ia = mirror_index(ail, path, "aileron")
    right = np.asarray(ail_s.data, dtype=float)
    right = right - right[:, :, [ail.index(0.0)], :]
    sign = np.array([MIRROR_SIGN[c] for c in SIX])
    aileron = right + sign * right[:, ib, :, :][:, :, ia, :]

    # rudder: negative deflections only; positive by mirror
    rud_s = _struct(mat, "dC6_rud", path)
    same_grid(rud_s, "dC6_rud")
    rneg = _axis(rud_s, "rud")
    if rneg[-1] != 0.0 or any(r >= 0 for r in rneg[:-1]):
        raise ReferenceDataError(f"{path}: dC6_rud deflections {rneg} are not <= 0 ending at 0")
    rdata = np.asarray(rud_s.data, dtype=float)
    rdata = rdata - rdata[:, :, [-1], :]
    rud = rneg + [-r for r in rneg[-2::-1]]
    pos = sign * rdata[:, ib, -2::-1, :]  # value at +r = mirror of value at (-beta, -r)
    rudder = np.concatenate([rdata, pos], axis=2)

    left = sign * right[:, ib, :, :][:, :, ia, :]

    dmg = _struct(mat, "dC6_damage", path)
    try:
        damage = GTMDamage(
            cases=[str(c) for c in np.atleast_1d(dmg.cases)],
            alpha=_axis(dmg.bas, "alpha"),
            beta=_axis(dmg.bas, "beta"),
            base=np.asarray(dmg.bas.data, dtype=float),
            scale_alpha=_axis(dmg.ddscale, "alpha"),
            scale=np.asarray(dmg.ddscale.data, dtype=float),
            inc_alpha=_axis(dmg.ddinc, "alpha"),
            inc=np.asarray(dmg.ddinc.data, dtype=float),
        )
    except AttributeError as exc:
        raise ReferenceDataError(f"{path}: dC6_damage lacks a field ({exc})") from None
    n = len(damage.cases)
    want = {
        "bas": (damage.base.shape, (len(damage.alpha), len(damage.beta), n, 6)),
        "ddscale": (damage.scale.shape, (len(damage.scale_alpha), n, 3, 6)),
        "ddinc": (damage.inc.shape, (len(damage.inc_alpha), n, 3, 6)),
    }
    for name, (got, expected) in want.items():
        if got != expected:
            raise ReferenceDataError(f"{path}: dC6_damage.{name} shape {got}, expected {expected}")

    rates: dict[str, tuple[list[float], list[float], np.ndarray]] = {}
    offsets: dict[str, float] = {}
    for name, rate_axis in (("dC3_p", "phat"), ("dC3_q", "qhat"), ("dC3_r", "rhat")):
        s = _struct(mat, name, path)
        ra = _axis(s, rate_axis)
        if 0.0 not in ra:
            raise ReferenceDataError(f"{path}: {name} has no zero-rate breakpoint ({ra})")
        v = np.asarray(s.data, dtype=float)
        zero = v[:, [ra.index(0.0)], :]
        offsets[name] = float(np.abs(zero).max())
        rates[name] = (_axis(s, "alpha"), ra, v - zero)

    return GTMTables(
        path=path,
        alpha=alpha,
        beta=beta,
        base=base,
        elev=elev,
        elevator=elevator,
        ail=ail,
        aileron=aileron,
        rud=rud,
        rudder=rudder,
        rates=rates,
        rate_offsets=offsets,
        sym_nonzero=sym_nonzero,
        aileron_left=left,
        damage=damage,
    )


def gtm_tables(path: str | Path | None = None) -> GTMTables:
    """The GTM T2 aero database, rebuilt as the loader uses it (see :class:`GTMTables`).

    Parameters
    ----------
    path
        The MAT file (default: in the reference data folder).
    """
    p = Path(path) if path is not None else refdata_file(GTM_DIR, GTM_MAT)
    if not p.is_file():
        raise ReferenceDataError(f"GTM aero database {p} does not exist")
    return _load_tables(p.resolve(), p.stat().st_mtime)


def gtm_raw(path: str | Path | None = None) -> dict[str, Any]:
    """The MAT file as ``scipy.io.loadmat(squeeze_me=True, struct_as_record=False)`` reads it.

    Parameters
    ----------
    path
        The MAT file (default: in the reference data folder).
    """
    import scipy.io

    p = Path(path) if path is not None else refdata_file(GTM_DIR, GTM_MAT)
    return scipy.io.loadmat(str(p), squeeze_me=True, struct_as_record=False)


class GTMParameters:
    """Numbers of ``gtm_t2_parameters.txt`` (keys as in the file; positions in ft, ARS)."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.text = path.read_text(encoding="utf-8")

    def _line(self, key: str, *, comment: bool = False) -> str:
        m = search(rf"^\s*{re.escape(key)}\b(.*)$", self.text, self.path, key, re.M)
        return m.group(1) if comment else m.group(1).split("#")[0]

    def scalar(self, key: str) -> float:
        vals = numbers(self._line(key))
        if not vals:
            raise ReferenceDataError(f"{self.path}: {key} has no number")
        return vals[0]

    def evaluated_vector(self, key: str) -> list[float]:
        """The vector after ``=`` of ``key [expression] = [values]``."""
        line = self._line(key)
        m = search(r"=\s*\[([^\]]*)\]", line, self.path, f"{key} = [...]")
        v = numbers(m.group(1))
        if len(v) != 3:
            raise ReferenceDataError(f"{self.path}: {key}: expected 3 values, got {v}")
        return v

    def vector_over(self, key: str) -> list[float]:
        """``key [a, b, c]/d`` (the ``/d`` optional) as a list of 3 numbers."""
        m = search(
            rf"(?<![\w]){re.escape(key)}\s+\[([^\]]*)\](?:\s*/\s*({NUMBER}))?",
            self.text,
            self.path,
            key,
        )
        v = numbers(m.group(1))
        div = float(m.group(2)) if m.group(2) else 1.0
        if len(v) != 3:
            raise ReferenceDataError(f"{self.path}: {key}: expected 3 values, got {v}")
        return [x / div for x in v]

    def row(self, key: str) -> list[float]:
        return numbers(self._line(key))

    def actuator(self, key: str) -> tuple[float, float, float, float]:
        """(bandwidth Hz, rate limit deg/s, upper deg, lower deg) of a servo-mask line."""
        m = search(
            rf"^{re.escape(key)}[^\n|]*?\s({NUMBER})\s*\|\s*({NUMBER})\s*\|\s*({NUMBER})\s*\|"
            rf"\s*({NUMBER})",
            self.text,
            self.path,
            f"actuator {key}",
            re.M,
        )
        bw, rate, up, lo = (float(g) for g in m.groups())
        return bw, rate, up, lo


def gtm_parameters(path: str | Path | None = None) -> GTMParameters:
    """The parsed ``gtm_t2_parameters.txt``.

    Parameters
    ----------
    path
        The parameter file (default: in the reference data folder).
    """
    p = Path(path) if path is not None else refdata_file(GTM_DIR, GTM_PARAMS)
    if not p.is_file():
        raise ReferenceDataError(f"GTM parameter file {p} does not exist")
    return GTMParameters(p)


def gtm_max_total_thrust(params: GTMParameters | None = None) -> float:
    """Twice the 100 % entry of the per-engine static thrust table (lbf).

    Parameters
    ----------
    params
        Parsed parameters (default: read from the reference data).
    """
    prm = params or gtm_parameters()
    pct = prm.row("pct_handle")
    thrust = prm.row("thrust_lbf")
    if len(pct) != len(thrust) or not pct or pct[-1] != 100.0:
        raise ReferenceDataError(
            f"{prm.path}: static thrust table (pct_handle/thrust_lbf) malformed or not to 100 %"
        )
    return 2.0 * thrust[-1]


#: The DesignSim damage cases (``dC6_damage.cases`` order): our name, the label in the file,
#: and the surfaces ``DamageModels_T2.m`` switches off (gain 0) with it. Flaps and the
#: stabilizer are not effectors here (held at 0, where their tables give 0), so losing them
#: changes nothing; the left elevator is two of the four segments that each give 0.25 of
#: ``dC3_ele``; the left aileron is the mirrored part of the aileron table.
DAMAGE_CASES: tuple[tuple[str, str, tuple[str, ...]], ...] = (
    ("rudder", "Rudder Off", ("rudder",)),
    ("vertical_tail", "Vertical Tail Off", ("rudder",)),
    ("left_outboard_flap", "Left Outboard Flap Off", ()),
    ("left_wingtip", "Left Wingtip(25%) Off", ("left aileron",)),
    ("left_elevator", "Left Elevator Off", ("left elevator segments",)),
    ("left_stabilizer", "Left Stabilizer Off", ("left elevator segments",)),
)

_RATE_HAT = {"p": "p_hat", "q": "q_hat", "r": "r_hat"}
_RATE_OUTS = {"p": LAT3, "q": LONG3, "r": LAT3}


def _interp_clamped(x_new: list[float], x: list[float], y: np.ndarray) -> np.ndarray:
    """``y(x)`` (first axis) at ``x_new``: linear, clamped at the ends (``np.interp``)."""
    y2 = y.reshape(len(x), -1)
    out = np.column_stack([np.interp(x_new, x, y2[:, j]) for j in range(y2.shape[1])])
    return out.reshape((len(x_new),) + y.shape[1:])


def gtm_damage_cases(t: GTMTables, *, interpolation: str = "linear") -> list[dict[str, Any]]:
    """The six ``dC6_damage`` cases as ``damage`` entries of the spec (plain data, degrees).

    DesignSim (``gtm_design.mdl``, block "Dynamic Derivatives / Damaged Case", as generated to C
    in the public GTM code) computes, for damage case k,

    * ``dC6_dam = bas(alpha, beta, k, :)``, bilinear, clamped at the grid edges;
    * the rate terms ``ddscale(alpha, k, p, :) .* dC3_p(alpha, p_hat) + (same for q, r)``, the
      oscillatory-rate tables scaled coefficient by coefficient (``ddscale`` clamped in alpha),
      in place of the intact aircraft's rate terms;
    * ``CY += sum_x ddinc(alpha, k, x, CY) * x_hat`` (x = p, q, r; linear, extrapolated in
      alpha): only the CY slice of ``ddinc`` is used by that block.

    With the surface gains of ``DamageModels_T2.m`` (rudder, left aileron, two elevator
    segments off). Here the case's increment over the intact model is ``bas + (ddscale - 1) .*
    dC3 + ddinc_CY . rates`` minus the lost surfaces' table contributions; the product
    ``(ddscale - 1) * dC3`` is tabulated on the union of the two alpha grids (exact there, linear
    between). The mass, cg and inertia changes of ``DamageModels_T2.m`` are not aerodynamic and
    are not included (see ``docs/reference_data.md``).
    """
    dmg = t.damage
    if dmg is None:
        raise ReferenceDataError(f"{t.path}: the aero database has no dC6_damage")
    labels = [c.strip() for c in dmg.cases]
    out = []
    for name, label, lost in DAMAGE_CASES:
        if label not in labels:
            raise ReferenceDataError(f"{t.path}: dC6_damage has no case {label!r} ({labels})")
        k = labels.index(label)
        coefs: dict[str, list[dict[str, Any]]] = {}

        def add(c: str, comp: dict[str, Any], coefs=coefs) -> None:
            coefs.setdefault(c, []).append(comp)

        for ci, c in enumerate(SIX):
            v = dmg.base[:, :, k, ci]
            if np.any(v != 0.0):
                add(c, table(f"{name}_{c}_bas", ["alpha", "beta"], [dmg.alpha, dmg.beta], v,
                             interpolation=interpolation))  # fmt: skip
        for ri, rate in enumerate("pqr"):
            a_rate, r_axis, vals = t.rates[f"dC3_{rate}"]
            grid = sorted(set(a_rate) | set(dmg.scale_alpha))
            for j, c in enumerate(_RATE_OUTS[rate]):
                s = dmg.scale[:, k, ri, SIX.index(c)]
                if np.all(s == 1.0):
                    continue
                s_u = np.interp(grid, dmg.scale_alpha, s)  # DesignSim clamps ddscale in alpha
                t_u = _interp_clamped(grid, a_rate, vals[..., j])
                add(c, table(f"{name}_{c}_{rate}_scale", ["alpha", _RATE_HAT[rate]],
                             [grid, r_axis], (s_u - 1.0)[:, None] * t_u,
                             interpolation=interpolation))  # fmt: skip
            inc = dmg.inc[:, k, ri, SIX.index("CY")]
            if np.any(inc != 0.0):
                add("CY", table(f"{name}_CY_{rate}_inc", ["alpha"], [dmg.inc_alpha], inc,
                                {"coefficient": 1.0, "powers": {_RATE_HAT[rate]: 1}},
                                interpolation=interpolation, extrapolation="linear"))  # fmt: skip
        ab = [t.alpha, t.beta]
        for surface in lost:
            if surface == "rudder":
                for ci, c in enumerate(SIX):
                    add(c, table(f"{name}_{c}_rudder_lost", ["alpha", "beta", "rudder"],
                                 ab + [t.rud], t.rudder[..., ci], scale=-1.0,
                                 interpolation=interpolation))  # fmt: skip
            elif surface == "left aileron":
                for ci, c in enumerate(SIX):
                    add(c, table(f"{name}_{c}_left_aileron_lost", ["alpha", "beta", "aileron"],
                                 ab + [t.ail], t.aileron_left[..., ci], scale=-1.0,
                                 interpolation=interpolation))  # fmt: skip
            else:  # two of the four elevator segments
                for ci, c in enumerate(LONG3):
                    add(c, table(f"{name}_{c}_left_elevator_lost", ["alpha", "beta", "elevator"],
                                 ab + [t.elev], t.elevator[..., ci], scale=-0.5,
                                 interpolation=interpolation))  # fmt: skip
        gone = f"; surfaces lost: {', '.join(lost)}" if lost else ""
        out.append(
            {
                "name": name,
                "description": (
                    f"{label} (DesignSim dC6_damage case {k + 1}): bas, ddscale and ddinc "
                    f"increments{gone}; mass/cg/inertia changes of DamageModels_T2.m not included"
                ),
                "fraction": 0.0,
                "coefficients": coefs,
            }
        )
    return out


def gtm_designsim(
    *,
    mat_path: str | Path | None = None,
    params_path: str | Path | None = None,
    interpolation: str = "linear",
    damage: bool = True,
) -> AircraftSpec:
    """The GTM T2 of GTM_DesignSim as an :class:`AircraftSpec` named ``gtm_tables``.

    Total coefficient (body axes, about 25 % MAC) = ``C6_bas(alpha, beta)``
    + ``dC3_ele(alpha, beta, stab=0, elevator)`` (four segments moving together)
    + aileron table (right ``+aileron`` and left ``-aileron`` by mirror symmetry)
    + rudder table (full range by mirror symmetry)
    + ``dC3_p(alpha, p_hat)``, ``dC3_q(alpha, q_hat)``, ``dC3_r(alpha, r_hat)`` less their
    zero-rate values. Coning (``dC6_w``), spoilers, flaps, gear and stabilizer trim are omitted
    (see ``docs/reference_data.md``); the six ``dC6_damage`` cases are ``damage`` entries
    (fraction 0 by default, parameters ``damage.<name>``; see :func:`gtm_damage_cases`).

    Parameters
    ----------
    interpolation
        ``"linear"`` (DesignSim's lookups, the default, model ``gtm_tables``) or ``"bspline"``
        (the same data through cubic B-splines, model ``gtm_tables_smooth``: C2 inside the
        grids, so continuation meets no breakpoint kinks). Both clamp at the grid edges, as
        DesignSim does.
    damage
        Include the damage cases.

    Parameters
    ----------
    mat_path
        The aero database MAT file (default: in the reference data folder).
    params_path
        The parameter file (default: in the reference data folder).

    Notes
    -----
    Positions are in the GTM Aircraft Reference System converted to ft: origin 8.745 in
    forward of the nose on the centreline, 16.86 in below the top of the fuselage, x forward,
    y right, z down. The cg is the gear-up 21.99 % MAC position of the parameter file.
    """
    t = gtm_tables(mat_path)
    prm = gtm_parameters(params_path)

    # mass: w0 / g with the g of the file's "= w0/g (derived)" note
    w0 = prm.scalar("w0_lbf")
    m = search(
        rf"=\s*({NUMBER})\s*/\s*({NUMBER})", prm._line("mass_slug", comment=True), prm.path, "w0/g"
    )
    g = float(m.group(2))
    if abs(float(m.group(1)) - w0) > 1e-9:
        raise ReferenceDataError(f"{prm.path}: mass_slug note uses {m.group(1)}, w0_lbf is {w0}")
    cbar = prm.scalar("cbar_ft")
    le = -prm.scalar("le_mac_ft")  # "aft of ARS origin", x forward
    cg = prm.evaluated_vector("cg_pos0_ARS")
    mref = prm.evaluated_vector("ref_cg_ARS")
    thrust_max = gtm_max_total_thrust(prm)

    if interpolation not in ("linear", "bspline"):
        raise ReferenceDataError(f"interpolation {interpolation!r} is not 'linear' or 'bspline'")
    mode = {"interpolation": interpolation}
    coefs: dict[str, list[dict[str, Any]]] = {c: [] for c in SIX}
    ab = [t.alpha, t.beta]
    for k, c in enumerate(SIX):
        coefs[c].append(table(f"{c}_bas", ["alpha", "beta"], ab, t.base[..., k], **mode))
    for k, c in enumerate(LONG3):
        coefs[c].append(
            table(f"{c}_ele", ["alpha", "beta", "elevator"], ab + [t.elev], t.elevator[..., k],
                  **mode)
        )  # fmt: skip
    for k, c in enumerate(SIX):
        coefs[c].append(
            table(f"{c}_ail", ["alpha", "beta", "aileron"], ab + [t.ail], t.aileron[..., k],
                  **mode)
        )  # fmt: skip
    for k, c in enumerate(SIX):
        coefs[c].append(
            table(f"{c}_rud", ["alpha", "beta", "rudder"], ab + [t.rud], t.rudder[..., k], **mode)
        )
    for name, rate, outs in (
        ("dC3_p", "p_hat", LAT3),
        ("dC3_q", "q_hat", LONG3),
        ("dC3_r", "r_hat", LAT3),
    ):
        a, r, v = t.rates[name]
        for k, c in enumerate(outs):
            coefs[c].append(table(f"{c}_{name[-1]}", ["alpha", rate], [a, r], v[..., k], **mode))

    def servo(key: str, name: str, convention: str) -> dict[str, Any]:
        bw, rate, up, lo = prm.actuator(key)
        return {
            "name": name,
            "min": lo,
            "max": up,
            "rate_limit": rate,
            "time_constant": 1.0 / (2.0 * math.pi * bw),
            "sign_convention": convention,
        }

    engines = []
    for side, pos_key, ang_key in (
        ("left", "engl_pos_ARS", "engl_ang_deg"),
        ("right", "engr_pos", "engr_ang_deg"),
    ):
        engines.append(
            {
                "name": f"engine_{side}",
                "position": prm.vector_over(pos_key),
                "orientation": prm.vector_over(ang_key),
                "thrust": {"kind": "direct", "control": "thrust", "fraction": 0.5},
            }
        )

    offsets = ", ".join(f"{k} {v:.3g}" for k, v in t.rate_offsets.items())
    smooth = interpolation == "bspline"
    data = {
        "schema": "upsetlab.aircraft/1",
        "name": "gtm_tables_smooth" if smooth else "gtm_tables",
        "description": (
            "NASA GTM T2 (5.5 % subscale Generic Transport Model), GTM_DesignSim aero database "
            "(Polynomial Fit Aero database v0.2): base, elevator, aileron, rudder and "
            "oscillatory-rate tables"
            + (", interpolated by cubic B-splines (smooth)." if smooth else ".")
        ),
        "provenance": (
            f"{GTM_DIR}/{GTM_MAT} and {GTM_DIR}/{GTM_PARAMS} (nasa/GTM_DesignSim, NOSA 1.3, "
            "LAR-17625). Elevator: dC3_ele at stab = 0 for all four segments together; "
            "aileron: right table plus left by mirror symmetry; rudder: positive deflections by "
            "mirror symmetry; rate tables less their zero-rate values (max |offset| removed: "
            f"{offsets}); dC3_sym is all zero (base lateral data already antisymmetric in "
            f"beta; {t.sym_nonzero} nonzero flags). Omitted: dC6_w (coning), spoilers, flaps, "
            "landing gear, stabilizer trim (fixed at 0). Damage: the six dC6_damage cases "
            "(bas + ddscale/ddinc rate terms + lost surfaces), fraction parameters "
            "damage.<name>."
        ),
        "units": {"system": "US", "angles": "deg"},
        "mass": {
            "mass": w0 / g,
            "inertia": {
                "Ixx": prm.scalar("Ixx"),
                "Iyy": prm.scalar("Iyy"),
                "Izz": prm.scalar("Izz"),
                "Ixy": prm.scalar("Ixy"),
                "Ixz": prm.scalar("Ixz"),
                "Iyz": prm.scalar("Iyz"),
            },
            "cg": cg,
        },
        "geometry": {
            "S": prm.scalar("S_ft2"),
            "b": prm.scalar("b_ft"),
            "cbar": cbar,
            "moment_reference": mref,
            "mac_leading_edge_x": le,
        },
        "effectors": [
            {
                "name": "thrust",
                "unit": "force",
                "min": 0.0,
                "max": thrust_max,
                "sign_convention": (
                    "total thrust of both engines (lbf), split equally; max = 2 x static "
                    "thrust at 100 % handle"
                ),
            },
            servo("elevator (4 segs)", "elevator", "trailing edge down positive (all 4 segments)"),
            servo(
                "ailerons L/R",
                "aileron",
                "right aileron trailing edge down and left trailing edge up positive "
                "(negative rolling moment)",
            ),
            servo("rudder (2 segs)", "rudder", "trailing edge left positive (nose-left yaw)"),
        ],
        "engines": engines,
        "aerodynamics": {"axes": "body", "moment_axes": "body", "coefficients": coefs},
        "gravity": {"model": "constant", "g": g},
        "atmosphere": {"model": "us1976"},
    }
    if damage:
        data["damage"] = gtm_damage_cases(t, interpolation=interpolation)
    return AircraftSpec.from_dict(data, source=str(prm.path))


__all__ = [
    "DAMAGE_CASES",
    "GTMDamage",
    "GTMTables",
    "gtm_damage_cases",
    "gtm_designsim",
    "gtm_max_total_thrust",
    "gtm_parameters",
    "gtm_tables",
]
