"""Recovery metrics of a simulated upset: what a loss-of-control analyst reads off a run.

:func:`recovery_metrics` takes a simulation result (anything with ``time`` and named
``channels``: :class:`~upsetlab.sim.simulate.SimulationResult`) and, optionally, the model (for
effector limits and the aerodynamic model's identified range), and returns
:class:`RecoveryMetrics`: altitude lost, time to recover by a stated criterion, peak angle of
attack, sideslip and bank, load-factor extremes, time in effector saturation, time outside the
identified range and the envelope limits, ground contact, and pass/fail against
:class:`PassCriteria`.

The recovery criterion (:class:`RecoveryCriterion`) is a box the aircraft must enter and stay
in for ``hold`` seconds: wings within ``bank`` of level, body rates under ``rate``, flight-path
angle above ``gamma_min``, angle of attack under ``alpha_max`` (when given). The time to
recover is the first time, after ``t_start``, from which the aircraft stays in the box for
``hold`` seconds; None if it never does.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from upsetlab.errors import InputError

DEG = math.pi / 180.0


@dataclass(frozen=True)
class RecoveryCriterion:
    """The box of a recovered aircraft (angles in rad, rates in rad/s, time in s)."""

    bank: float = 10.0 * DEG
    rate: float = 5.0 * DEG
    gamma_min: float = -5.0 * DEG
    alpha_max: float | None = None
    hold: float = 2.0

    def __post_init__(self) -> None:
        for name in ("bank", "rate", "hold"):
            v = getattr(self, name)
            if not (isinstance(v, int | float) and math.isfinite(v) and v > 0):
                raise InputError(f"recovery criterion {name}: {v!r} is not a positive number")


@dataclass(frozen=True)
class PassCriteria:
    """Limits a run must respect to pass (None: not checked)."""

    max_altitude_loss: float | None = None  # ft
    max_time_to_recover: float | None = None  # s after t_start; a run that never recovers fails
    max_alpha: float | None = None  # rad
    max_beta: float | None = None  # rad (absolute)
    n_z_range: tuple[float, float] | None = None  # g
    no_ground_contact: bool = True


@dataclass
class RecoveryMetrics:
    """Metrics of one run (angles in rad, altitudes in ft, times in s, loads in g)."""

    t_start: float
    duration: float
    altitude_initial: float
    altitude_min: float
    altitude_lost: float
    time_to_recover: float | None
    recovered: bool
    peak_alpha: float
    peak_beta: float
    peak_bank: float  # largest |bank| wrapped to [0, pi]
    n_z_min: float
    n_z_max: float
    airspeed_min: float
    airspeed_max: float
    saturation_time: dict[str, float]
    outside_identified_range: dict[str, float]
    ground_contact: bool
    ground_contact_time: float | None
    passed: bool | None
    failures: list[str] = field(default_factory=list)
    criterion: RecoveryCriterion = field(default_factory=RecoveryCriterion)

    def to_dict(self) -> dict[str, Any]:
        """Plain data (JSON-ready)."""
        from upsetlab.results import jsonable

        d = asdict(self)
        return jsonable(d)

    def to_row(self) -> dict[str, Any]:
        """One flat row (for a sweep table): scalars only, per-effector times as columns."""
        row = {k: v for k, v in asdict(self).items()
               if not isinstance(v, dict | list | RecoveryCriterion)}  # fmt: skip
        row.pop("criterion", None)
        for k, v in self.saturation_time.items():
            row[f"saturation_time.{k}"] = v
        for k, v in self.outside_identified_range.items():
            row[f"outside_range.{k}"] = v
        row["failures"] = "; ".join(self.failures)
        return row


def _dt_weights(t: np.ndarray) -> np.ndarray:
    """Time each sample stands for (trapezoid weights), so sums of masks are durations."""
    if t.size < 2:
        return np.zeros_like(t)
    d = np.diff(t)
    w = np.zeros_like(t)
    w[:-1] += d / 2
    w[1:] += d / 2
    return w


def _time_to_recover(t: np.ndarray, inside: np.ndarray, t0: float, hold: float) -> float | None:
    """First time >= t0 from which ``inside`` holds for ``hold`` s (to the end if shorter)."""
    k0 = int(np.searchsorted(t, t0))
    start = None
    for k in range(k0, t.size):
        if inside[k]:
            if start is None:
                start = k
            if t[k] - t[start] >= hold - 1e-12:
                return float(t[start])
        else:
            start = None
    return None


def recovery_metrics(
    result: Any,
    model: Any = None,
    *,
    t_start: float = 0.0,
    criterion: RecoveryCriterion | None = None,
    criteria: PassCriteria | None = None,
    saturation_tolerance: float = 1e-3,
) -> RecoveryMetrics:
    """Metrics of a simulated upset and recovery.

    Parameters
    ----------
    result
        A simulation result: ``time`` (s) and ``channels`` with at least ``h``, ``alpha``,
        ``beta``, ``phi``, ``p``, ``q``, ``r``, ``gamma``, ``V``; ``n_z`` and effector
        positions (``<effector>_actuator`` states or ``<effector>_cmd``) when present.
    model
        The compiled model the run used: effector limits (saturation times) and the
        aerodynamic model's identified range (time outside it). Optional.
    t_start
        Time the upset begins (s): altitude lost and time to recover count from it.
    criterion
        The recovered box (:class:`RecoveryCriterion`; default: wings within 10 deg, rates
        under 5 deg/s, flight-path angle above -5 deg, held 2 s).
    criteria
        Pass/fail limits (:class:`PassCriteria`); None: ``passed`` is None.
    saturation_tolerance
        An effector counts as saturated within this fraction of its travel from a limit.

    Returns
    -------
    RecoveryMetrics
    """
    t = np.asarray(result.time, dtype=float)
    ch: Mapping[str, np.ndarray] = result.channels
    if t.size == 0:
        raise InputError("result: the run has no samples")
    missing = [k for k in ("h", "alpha", "beta", "phi", "p", "q", "r", "gamma", "V") if k not in ch]
    if missing:
        raise InputError(f"result: channels {', '.join(missing)} are missing (need a 6-DOF run)")
    if not math.isfinite(t_start) or t_start < t[0] - 1e-12 or t_start > t[-1]:
        raise InputError(f"t_start: {t_start!r} is outside the run [{t[0]:.6g}, {t[-1]:.6g}] s")
    crit = criterion or RecoveryCriterion()
    after = t >= t_start - 1e-12
    w = _dt_weights(t) * after
    h = np.asarray(ch["h"], dtype=float)
    k0 = int(np.argmax(after))
    h0 = float(h[k0])
    hmin = float(np.min(h[after]))
    bank = np.abs(np.angle(np.exp(1j * np.asarray(ch["phi"], dtype=float))))  # wrapped to pi
    inside = (
        (bank <= crit.bank)
        & (np.abs(ch["p"]) <= crit.rate)
        & (np.abs(ch["q"]) <= crit.rate)
        & (np.abs(ch["r"]) <= crit.rate)
        & (np.asarray(ch["gamma"]) >= crit.gamma_min)
    )
    if crit.alpha_max is not None:
        inside &= np.asarray(ch["alpha"]) <= crit.alpha_max
    ttr = _time_to_recover(t, inside, t_start, crit.hold)

    saturation: dict[str, float] = {}
    outside: dict[str, float] = {}
    if model is not None:
        for e in model.spec.effectors:
            pos = ch.get(f"{e.name}_actuator", ch.get(f"{e.name}_cmd"))
            if pos is None:
                continue
            pos = np.clip(np.asarray(pos, dtype=float), e.min, e.max)  # commands are clamped
            tol = saturation_tolerance * (e.max - e.min)
            sat = (pos >= e.max - tol) | (pos <= e.min + tol)
            saturation[e.name] = float(np.sum(w * sat))
        from upsetlab.bifurcation.trim_branch import validity_box

        for name, (lo, hi) in validity_box(model).items():
            if name in ch:
                v = np.asarray(ch[name], dtype=float)
                outside[name] = float(np.sum(w * ((v < lo) | (v > hi))))
    reason = str(getattr(result, "stop_reason", ""))
    ground = "ground" in reason.lower() or bool(np.any(h[after] <= 0.0))
    t_ground = float(t[-1]) if ground else None
    nz = np.asarray(ch["n_z"], dtype=float) if "n_z" in ch else np.full(t.shape, np.nan)
    m = RecoveryMetrics(
        t_start=float(t_start), duration=float(t[-1] - t_start),
        altitude_initial=h0, altitude_min=hmin, altitude_lost=max(0.0, h0 - hmin),
        time_to_recover=None if ttr is None else ttr - t_start, recovered=ttr is not None,
        peak_alpha=float(np.max(np.asarray(ch["alpha"])[after])),
        peak_beta=float(np.max(np.abs(ch["beta"])[after])),
        peak_bank=float(np.max(bank[after])),
        n_z_min=float(np.min(nz[after])), n_z_max=float(np.max(nz[after])),
        airspeed_min=float(np.min(np.asarray(ch["V"])[after])),
        airspeed_max=float(np.max(np.asarray(ch["V"])[after])),
        saturation_time=saturation, outside_identified_range=outside,
        ground_contact=ground, ground_contact_time=t_ground, passed=None, criterion=crit,
    )  # fmt: skip
    if criteria is not None:
        m.failures = _failures(m, criteria)
        m.passed = not m.failures
    return m


def _failures(m: RecoveryMetrics, c: PassCriteria) -> list[str]:
    out = []
    if c.no_ground_contact and m.ground_contact:
        out.append(f"ground contact at t = {m.ground_contact_time:.3g} s")
    if c.max_altitude_loss is not None and m.altitude_lost > c.max_altitude_loss:
        out.append(f"altitude lost {m.altitude_lost:.4g} ft > {c.max_altitude_loss:.4g} ft")
    if c.max_time_to_recover is not None:
        if m.time_to_recover is None:
            out.append("not recovered")
        elif m.time_to_recover > c.max_time_to_recover:
            out.append(f"recovered after {m.time_to_recover:.3g} s > {c.max_time_to_recover:.3g} s")
    if c.max_alpha is not None and m.peak_alpha > c.max_alpha:
        out.append(f"peak alpha {m.peak_alpha / DEG:.3g} deg > {c.max_alpha / DEG:.3g} deg")
    if c.max_beta is not None and m.peak_beta > c.max_beta:
        out.append(f"peak sideslip {m.peak_beta / DEG:.3g} deg > {c.max_beta / DEG:.3g} deg")
    if c.n_z_range is not None:
        lo, hi = c.n_z_range
        if m.n_z_min < lo or m.n_z_max > hi:
            out.append(f"load factor {m.n_z_min:.3g}..{m.n_z_max:.3g} g outside [{lo}, {hi}] g")
    return out


__all__ = ["PassCriteria", "RecoveryCriterion", "RecoveryMetrics", "recovery_metrics"]
