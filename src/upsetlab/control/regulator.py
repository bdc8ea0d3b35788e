"""Gain-scheduled regulators as plain objects: the law, its data, YAML and .mat files.

A :class:`ScheduledRegulator` holds the equilibrium family ``x*(w), u*(w)`` and the gains at
its design points, interpolated in the scheduling variable ``w`` by natural cubic splines
(:mod:`upsetlab.control.schedule`). Two laws share it:

* ``method="lqi"``: ``u = u*(w) + K_x(w) (x - x*(w)) + K_i(w) xi``, ``xi' = h(x) - z*``;
* ``method="ndi"``: nonlinear dynamic inversion of the regulated outputs (relative degree one
  each): ``u = u*(w) + L(x, u*)^{-1} (nu - zdot(x, u*))``, ``nu = -K_p (h(x) - z*) - K_i xi``
  with the exact output derivative ``zdot = dh/dx f`` and decoupling matrix
  ``L = d zdot / du`` from CasADi (one Newton step of the inversion from the scheduled control:
  exact at equilibria, where the integrator makes ``z = z*``).

``x`` are the eight states of the trim equations (the heading is ignorable and not fed back).
The regulator object is data: :meth:`to_dict` / :meth:`from_dict`, :meth:`save` (YAML) /
:func:`load_regulator`, :meth:`save_mat` (gains, schedule and equilibria for MATLAB).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np

from upsetlab.analysis.equilibrium import UNKNOWN_STATES
from upsetlab.control.failure import Failure
from upsetlab.control.schedule import ScheduledArray
from upsetlab.errors import InputError
from upsetlab.results import jsonable

SCHEMA = "upsetlab.controller/1"


@dataclass
class ScheduledRegulator:
    """A gain-scheduled regulator of ``r`` variables with ``m = r`` effectors.

    Attributes
    ----------
    model
        Name of the model it was designed for.
    method
        ``"lqi"`` or ``"ndi"``.
    regulated
        Regulated variable names ``z`` (catalog names), in integrator order.
    setpoints
        Set points of the design (the scheduled one replaced by ``w`` along the schedule).
    free
        Effectors the law drives, in model order.
    controls
        All effectors of the model (the law writes the free ones; the others keep
        ``u_given``: stuck/held positions).
    u_given
        Control vector values of the effectors the law does not drive.
    schedule_variable, schedule_kind
        Name of ``w`` and whether it is a set point (``"setpoint"``: ``w = z*_k``) or a model
        parameter (``"param"``).
    w
        Design values of ``w`` (increasing).
    x_star, u_star
        Equilibrium family at the design points: nine steady states and the full control
        vector (``len(w) x 9``, ``len(w) x nu``).
    Kx, Ki
        LQI gains (``len(w) x m x 8``, ``len(w) x m x r``); for NDI, ``Kp``/``Ki`` diagonal
        output gains are in ``Kx`` (``len(w) x r x r``, acting on ``z - z*``) and ``Ki``.
    failure
        The impairment designed for.
    params
        Model parameter vector names -> values used at design (altitude, failure).
    weights, antiwindup
        Design weights; anti-windup method (``"back-calculation"``), its time constant and
        ``"saturation"``: ``"rate"`` (back-calculation on the command the actuator can follow
        within its position and rate limits, reset at the actuator's time constant) or
        ``"position"`` (position limits only; also what a stored regulator without the entry
        means).
    points
        Per design point: numbers (gain norm, conditioning of J, closed-loop eigenvalues...).
    excluded
        Schedule values refused, with the reason (no trim, beyond limits, Theorem 2.2 fails,
        with the Theorem 2.3 diagnosis).
    warnings
        Flags for the user.
    """

    model: str
    method: str
    regulated: tuple[str, ...]
    setpoints: dict[str, float]
    free: tuple[str, ...]
    controls: tuple[str, ...]
    u_given: np.ndarray
    schedule_variable: str
    schedule_kind: str
    w: np.ndarray
    x_star: np.ndarray
    u_star: np.ndarray
    Kx: np.ndarray
    Ki: np.ndarray
    failure: Failure = field(default_factory=Failure)
    params: dict[str, float] = field(default_factory=dict)
    altitude: float = 0.0
    heading: float = 0.0
    limits: dict[str, tuple[float, float]] = field(default_factory=dict)
    weights: dict[str, Any] = field(default_factory=dict)
    antiwindup: dict[str, Any] = field(
        default_factory=lambda: {"method": "back-calculation", "time_constant": 1.0}
    )
    points: list[dict[str, Any]] = field(default_factory=list)
    excluded: list[dict[str, Any]] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    design_seconds: float = 0.0

    def __post_init__(self) -> None:
        self.regulated = tuple(self.regulated)
        self.free = tuple(self.free)
        self.controls = tuple(self.controls)
        self.u_given = np.asarray(self.u_given, dtype=float)
        self.w = np.asarray(self.w, dtype=float).ravel()
        self.x_star = np.asarray(self.x_star, dtype=float).reshape(self.w.size, -1)
        self.u_star = np.asarray(self.u_star, dtype=float).reshape(self.w.size, -1)
        self.Kx = np.asarray(self.Kx, dtype=float)
        self.Ki = np.asarray(self.Ki, dtype=float)
        if self.method not in ("lqi", "ndi"):
            raise InputError(f"method: {self.method!r} is not 'lqi' or 'ndi'")
        if len(self.free) != len(self.regulated):
            raise InputError(
                f"regulator: {len(self.free)} effectors for {len(self.regulated)} regulated "
                "variables (the law needs as many of each)"
            )
        if self.w.size < 1:
            raise InputError("regulator: no design point")
        self._sched = {
            "x": ScheduledArray(self.w, self.x_star),
            "u": ScheduledArray(self.w, self.u_star),
            "Kx": ScheduledArray(self.w, self.Kx),
            "Ki": ScheduledArray(self.w, self.Ki),
        }

    # -- sizes and names ---------------------------------------------------------------------
    @property
    def r(self) -> int:
        return len(self.regulated)

    @property
    def success(self) -> bool:
        return self.w.size > 0

    @property
    def status(self) -> int:
        return 0 if not self.excluded else 1

    @property
    def message(self) -> str:
        n = self.w.size
        msg = (f"{self.method.upper()} regulator of {', '.join(self.regulated)} with "
               f"{', '.join(self.free)}, {n} design point(s) in {self.schedule_variable} "
               f"[{self.w[0]:.6g}, {self.w[-1]:.6g}]")  # fmt: skip
        if self.excluded:
            msg += f"; {len(self.excluded)} schedule value(s) refused (see excluded)"
        return msg

    def reference_names(self) -> tuple[str, ...]:
        """Closed-loop input names: the set points, ``<z>_ref``."""
        return tuple(f"{k}_ref" for k in self.regulated)

    def reference_vector(self, overrides: Mapping[str, float] | None = None) -> np.ndarray:
        """Set-point vector (design set points with some replaced by name, ``V`` or ``V_ref``)."""
        vals = dict(self.setpoints)
        for k, v in (overrides or {}).items():
            key = k[: -len("_ref")] if k.endswith("_ref") else k
            if key not in vals:
                raise InputError(
                    f"set point {k!r} is not regulated by this controller "
                    f"(regulated: {', '.join(self.regulated)})"
                )
            vals[key] = float(v)
        return np.array([vals[k] for k in self.regulated], dtype=float)

    # -- schedule ----------------------------------------------------------------------------
    def scheduled(self, w: float) -> dict[str, np.ndarray]:
        """``x*(w)``, ``u*(w)``, ``Kx(w)``, ``Ki(w)`` at one value (clamped to the range)."""
        return {k: s(w) for k, s in self._sched.items()}

    def symbolic_schedule(self, w: ca.SX) -> dict[str, ca.SX]:
        return {
            "x": self._sched["x"].symbolic(w),
            "u": self._sched["u"].symbolic(w),
            "Kx": self._sched["Kx"].symbolic_matrix(w),
            "Ki": self._sched["Ki"].symbolic_matrix(w),
        }

    # -- plain data --------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        """Everything needed to rebuild the regulator (JSON/YAML-safe)."""
        return jsonable({
            "schema": SCHEMA,
            "model": self.model,
            "method": self.method,
            "regulated": list(self.regulated),
            "setpoints": dict(self.setpoints),
            "free": list(self.free),
            "controls": list(self.controls),
            "u_given": self.u_given.tolist(),
            "schedule": {"variable": self.schedule_variable, "kind": self.schedule_kind,
                         "values": self.w.tolist()},
            "x_star": self.x_star.tolist(),
            "u_star": self.u_star.tolist(),
            "Kx": self.Kx.tolist(),
            "Ki": self.Ki.tolist(),
            "failure": self.failure.to_dict(),
            "params": dict(self.params),
            "altitude": self.altitude,
            "heading": self.heading,
            "limits": {k: list(v) for k, v in self.limits.items()},
            "weights": self.weights,
            "antiwindup": self.antiwindup,
            "points": self.points,
            "excluded": self.excluded,
            "warnings": list(self.warnings),
            "design_seconds": self.design_seconds,
            "status": self.status,
            "success": self.success,
            "message": self.message,
        })  # fmt: skip

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> ScheduledRegulator:
        """Rebuild from :meth:`to_dict` data (a YAML file's content)."""
        if not isinstance(d, Mapping):
            raise InputError(f"controller: {type(d).__name__} at the top level (expected a "
                             "mapping, as written by upsetlab control design --out)")  # fmt: skip
        if d.get("schema") != SCHEMA:
            raise InputError(f"controller: schema {d.get('schema')!r} is not {SCHEMA!r}")
        need = ("model", "method", "regulated", "setpoints", "free", "controls", "u_given",
                "schedule", "x_star", "u_star", "Kx", "Ki")  # fmt: skip
        for k in need:
            if k not in d:
                raise InputError(f"controller: field {k!r} is missing")
        sch = d["schedule"]
        try:
            return cls(
                model=str(d["model"]), method=str(d["method"]),
                regulated=tuple(d["regulated"]),
                setpoints={str(k): float(v) for k, v in d["setpoints"].items()},
                free=tuple(d["free"]), controls=tuple(d["controls"]),
                u_given=np.array(d["u_given"], dtype=float),
                schedule_variable=str(sch["variable"]), schedule_kind=str(sch["kind"]),
                w=np.array(sch["values"], dtype=float),
                x_star=np.array(d["x_star"], dtype=float),
                u_star=np.array(d["u_star"], dtype=float),
                Kx=np.array(d["Kx"], dtype=float), Ki=np.array(d["Ki"], dtype=float),
                failure=Failure.from_dict(d.get("failure")),
                params={str(k): float(v) for k, v in (d.get("params") or {}).items()},
                altitude=float(d.get("altitude", 0.0)), heading=float(d.get("heading", 0.0)),
                limits={k: (float(a), float(b)) for k, (a, b) in (d.get("limits") or {}).items()},
                weights=dict(d.get("weights") or {}),
                antiwindup=dict(d.get("antiwindup") or {"method": "back-calculation",
                                                        "time_constant": 1.0}),
                points=list(d.get("points") or []), excluded=list(d.get("excluded") or []),
                warnings=list(d.get("warnings") or []),
                design_seconds=float(d.get("design_seconds", 0.0)),
            )  # fmt: skip
        except (TypeError, ValueError, KeyError) as exc:
            raise InputError(f"controller: malformed field ({exc})") from None

    def save(self, path: str | Path) -> Path:
        """Write the regulator as YAML (:func:`load_regulator` reads it back exactly)."""
        from upsetlab.model.inputs import dump_yaml

        path = Path(path)
        path.write_text(dump_yaml(self.to_dict(), sort_keys=False))
        return path

    def save_mat(self, path: str | Path) -> Path:
        """Gains, schedule and equilibria to a MATLAB ``.mat`` file (``scipy.io.savemat``)."""
        from scipy.io import savemat

        path = Path(path)
        savemat(str(path), {
            "w": self.w, "schedule_variable": self.schedule_variable,
            "x_star": self.x_star, "u_star": self.u_star, "Kx": self.Kx, "Ki": self.Ki,
            "states": np.array(UNKNOWN_STATES, dtype=object),
            "steady_states": np.array(("phi", "theta", "psi", "p", "q", "r", "u", "v", "w"),
                                      dtype=object),
            "controls": np.array(self.controls, dtype=object),
            "free": np.array(self.free, dtype=object),
            "regulated": np.array(self.regulated, dtype=object),
            "method": self.method, "model": self.model,
        })  # fmt: skip
        return path


def load_regulator(path: str | Path) -> ScheduledRegulator:
    """Read a regulator written by :meth:`ScheduledRegulator.save`.

    Raises
    ------
    InputError
        If the file is missing, not YAML, or not a controller file.
    """
    from upsetlab.errors import SpecFileError
    from upsetlab.model.inputs import load_yaml_file

    path = Path(path)
    try:  # the hardened reader: regular file, size limit, safe YAML with budgets
        data = load_yaml_file(path, what="controller file")
    except SpecFileError as exc:
        raise InputError(str(exc)) from None
    return ScheduledRegulator.from_dict(data)


def state_indices(states: Sequence[str]) -> list[int]:
    """Indices of the eight fed-back states in a state-name tuple."""
    return [list(states).index(n) for n in UNKNOWN_STATES]
