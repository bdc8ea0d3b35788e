"""Modes of a linearized aircraft: eigenvalues named from their mode shapes.

Each eigenvector is measured in comparable units (angles and rates in rad and rad/s, the
velocity components divided by the airspeed, so ``u/V ~ dV/V``, ``w/V ~ dalpha``, ``v/V ~
dbeta``) and split into a longitudinal part (``theta, q, u, w``) and a lateral part
(``phi, psi, p, r, v``). Modes are then named within each group by magnitude ``|lambda|``:

* longitudinal: the two fastest roots are the **short period**, the two slowest the
  **phugoid** (a pair or, when it splits, two real roots);
* lateral: the zero root carried by ``psi`` is the **heading** mode; a complex pair is the
  **Dutch roll**; of the real roots, the fastest is the **roll** subsidence and the slowest
  the **spiral**; a second complex pair (roll and spiral coalesced) is the **lateral phugoid**.

In strongly coupled motions (steep turns) the split by group is only approximate; each mode
reports its longitudinal fraction so the naming can be judged.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from upsetlab.stability import unstable_mask

LONGITUDINAL = ("theta", "q", "u", "w", "V", "alpha", "h", "x_N")
LATERAL = ("phi", "psi", "p", "r", "v", "beta", "y_E")


@dataclass
class Mode:
    """One mode (a real root or a complex pair).

    Attributes
    ----------
    name
        ``"short period"``, ``"phugoid"``, ``"roll"``, ``"spiral"``, ``"Dutch roll"``,
        ``"heading"``, ``"lateral phugoid"``, ``"longitudinal"``/``"lateral"`` (unnamed), or
        the same with ``" (real)"`` when an oscillatory mode has split into real roots.
    eigenvalue
        The root (for a pair, the one with positive imaginary part).
    frequency
        Natural frequency ``|lambda|``, rad/s.
    damping
        Damping ratio ``-Re(lambda) / |lambda|`` (1 or -1 for real roots).
    time_constant
        ``-1 / Re(lambda)``, s (negative: unstable; inf for a zero root).
    period
        ``2 pi / Im(lambda)``, s, for oscillatory modes (None for real roots).
    time_to_half
        Time to half amplitude (``ln 2 / -Re``) for stable modes, time to double for unstable.
    shape
        Normalized eigenvector: state -> (magnitude, phase rad), largest scaled component 1.
    longitudinal_fraction
        Share of the scaled eigenvector in the longitudinal states.
    controllable, observable
        PBH measures (smallest singular value, relative); near 0 means not.
    """

    name: str
    eigenvalue: complex
    frequency: float
    damping: float
    time_constant: float
    period: float | None
    time_to_half: float
    stable: bool
    oscillatory: bool
    shape: dict[str, tuple[float, float]]
    longitudinal_fraction: float
    controllable: float | None = None
    observable: float | None = None

    def to_dict(self) -> dict[str, Any]:
        def fin(v):
            return None if v is None or not math.isfinite(v) else float(v)

        return {
            "name": self.name,
            "eigenvalue": [float(self.eigenvalue.real), float(self.eigenvalue.imag)],
            "frequency": fin(self.frequency),
            "damping": fin(self.damping),
            "time_constant": fin(self.time_constant),
            "period": fin(self.period),
            "time_to_half_or_double": fin(self.time_to_half),
            "stable": bool(self.stable),
            "oscillatory": bool(self.oscillatory),
            "shape": {k: [float(a), float(b)] for k, (a, b) in self.shape.items()},
            "longitudinal_fraction": float(self.longitudinal_fraction),
            "controllable": fin(self.controllable),
            "observable": fin(self.observable),
        }


def state_scales(states, V: float) -> np.ndarray:
    """Divisors that make the state components comparable (velocities by ``V``)."""
    return np.array([V if s in ("u", "v", "w", "V") else 1.0 for s in states])


def compute_modes(A, states, V: float, *, zero_tol: float = 1e-9) -> list[Mode]:
    """Eigen-decomposition of ``A`` with named modes (see the module docstring)."""
    A = np.asarray(A, dtype=float)
    lam, vec = np.linalg.eig(A)
    sc = state_scales(states, V)
    is_lon = np.array([s in LONGITUDINAL for s in states])
    items = []
    used = np.zeros(lam.size, dtype=bool)
    scale_A = max(1.0, np.linalg.norm(A, 1))
    for i in np.argsort(-lam.imag):  # positive imaginary parts first
        if used[i]:
            continue
        li = lam[i]
        used[i] = True
        if abs(li.imag) > zero_tol * scale_A:
            # mark the conjugate
            j = np.argmin(np.abs(lam - np.conj(li)) + used * 1e300)
            used[j] = True
        vi = vec[:, i] / sc
        k = int(np.argmax(np.abs(vi)))
        vi = vi / vi[k] if abs(vi[k]) > 0 else vi
        energy = np.abs(vi) ** 2
        lon = float(energy[is_lon].sum() / max(energy.sum(), 1e-300))
        items.append((li, vi, lon))
    unstable = {complex(li): bool(u) for li, u in zip(lam, unstable_mask(lam), strict=True)}
    modes = [
        _mode(li, vi, lon, states, zero_tol * scale_A, unstable[complex(li)])
        for li, vi, lon in items
    ]
    _name(modes, states)
    order = {
        "short period": 0,
        "third oscillatory": 1,
        "phugoid": 2,
        "roll": 3,
        "spiral": 4,
        "Dutch roll": 5,
    }
    modes.sort(key=lambda m: (order.get(m.name.replace(" (real)", ""), 9), -m.frequency))
    return modes


def _mode(li, vi, lon, states, ztol, unstable: bool) -> Mode:
    re, im = float(li.real), float(li.imag)
    wn = abs(li)
    osc = abs(im) > ztol
    damping = -re / wn if wn > 0 else 0.0
    if not osc:
        damping = 1.0 if re < 0 else -1.0
    tc = -1.0 / re if re != 0 else math.inf
    t2 = math.log(2.0) / abs(re) if re != 0 else math.inf
    shape = {s: (float(abs(c)), float(np.angle(c))) for s, c in zip(states, vi, strict=True)}
    return Mode(
        name="", eigenvalue=complex(re, abs(im) if osc else 0.0), frequency=float(wn),
        damping=float(damping), time_constant=float(tc),
        period=(2 * math.pi / abs(im)) if osc else None, time_to_half=float(t2),
        stable=not unstable, oscillatory=osc, shape=shape, longitudinal_fraction=lon,
    )  # fmt: skip


def _name(modes: list[Mode], states) -> None:
    lon = [m for m in modes if m.longitudinal_fraction >= 0.5]
    lat = [m for m in modes if m.longitudinal_fraction < 0.5]
    # heading: zero root dominated by psi
    for m in lat:
        if m.frequency < 1e-7 and m.shape.get("psi", (0.0, 0.0))[0] > 0.99:
            m.name = "heading"
    for m in lon:
        if m.frequency < 1e-7 and any(m.shape.get(k, (0, 0))[0] > 0.99 for k in ("h", "x_N")):
            m.name = "position"
    lat_rest = [m for m in lat if not m.name]
    lon_rest = [m for m in lon if not m.name]
    # longitudinal: short period fast, phugoid slow; a pair between two real roots is the
    # "third oscillatory" mode of a relaxed-stability airframe (short period split, one real
    # root coalesced with a phugoid root)
    lon_rest.sort(key=lambda m: -m.frequency)
    lpairs = [m for m in lon_rest if m.oscillatory]
    lreals = [m for m in lon_rest if not m.oscillatory]
    if len(lpairs) >= 2:
        lpairs[0].name, lpairs[-1].name = "short period", "phugoid"
        for m in lpairs[1:-1]:
            m.name = "longitudinal"
        for m in lreals:
            m.name = "longitudinal"
    elif len(lpairs) == 1 and lreals:
        pair = lpairs[0]
        faster = [m for m in lreals if m.frequency > pair.frequency]
        slower = [m for m in lreals if m.frequency <= pair.frequency]
        if not faster:
            pair.name = "short period"
            for m in slower:
                m.name = "phugoid (real)"
        elif not slower:
            pair.name = "phugoid"
            for m in faster:
                m.name = "short period (real)"
        else:
            pair.name = "third oscillatory"
            for m in faster:
                m.name = "short period (real)"
            for m in slower:
                m.name = "phugoid (real)"
    elif lpairs:
        lpairs[0].name = "short period" if lpairs[0].frequency > 0.5 else "phugoid"
    else:
        count = 0
        for m in lreals:
            m.name = "short period (real)" if count < 2 else "phugoid (real)"
            count += 1
    # lateral
    pairs = sorted([m for m in lat_rest if m.oscillatory], key=lambda m: -m.frequency)
    reals = sorted([m for m in lat_rest if not m.oscillatory], key=lambda m: -m.frequency)
    if pairs:
        # the Dutch roll: the pair with most sideslip/yaw content
        def dr_score(m):
            return (
                m.shape.get("v", (0, 0))[0]
                + m.shape.get("beta", (0, 0))[0]
                + m.shape.get("r", (0, 0))[0]
            )

        dr = max(pairs, key=dr_score)
        dr.name = "Dutch roll"
        for m in pairs:
            if m is not dr:
                m.name = "lateral phugoid"
    if reals:
        if not pairs and len(reals) >= 4:
            reals[0].name, reals[-1].name = "roll", "spiral"
            for m in reals[1:-1]:
                m.name = "Dutch roll (real)"
        elif len(reals) >= 2:
            reals[0].name, reals[-1].name = "roll", "spiral"
            for m in reals[1:-1]:
                m.name = "lateral"
        else:
            reals[0].name = "roll" if reals[0].frequency > 0.5 else "spiral"


def mode_table(modes: list[Mode]) -> str:
    """A plain-text table of modes."""
    rows = [f"{'mode':<20}{'eigenvalue':>24}{'wn rad/s':>10}{'zeta':>9}{'tau s':>10}"
            f"{'period s':>10}"]  # fmt: skip
    for m in modes:
        ev = m.eigenvalue
        sev = f"{ev.real:.5g}" + (f" +/- {ev.imag:.5g}j" if m.oscillatory else "")
        per = f"{m.period:.4g}" if m.period else "-"
        tc = f"{m.time_constant:.4g}" if math.isfinite(m.time_constant) else "inf"
        rows.append(f"{m.name:<20}{sev:>24}{m.frequency:>10.4g}{m.damping:>9.4g}{tc:>10}"
                    f"{per:>10}")  # fmt: skip
    return "\n".join(rows)
