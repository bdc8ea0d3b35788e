"""Steady motions: what a trim holds (regulated variables, free and fixed effectors).

A steady motion of the nine-state system (paper section III) is an equilibrium of
``[phi theta psi p q r u v w]`` with the heading ``psi`` ignorable: its derivative (the turn
rate) need not vanish. A :class:`SteadyMotion` names the regulated variables ``z = h(x, u, p)``
and their set points ``z*``, the altitude, the heading, and which effectors are free (solved
for) or held at given positions. Stuck effectors are a property of the aircraft (parameters
``<effector>.stuck`` / ``.position``), not of the motion: they are left out of the free set
automatically.

The constructors give the standard motions with sensible regulated sets for an aircraft with
four effectors (thrust or throttle, elevator, aileron, rudder):

==========================  ==============================================
motion                      regulated variables
==========================  ==============================================
:func:`level`               ``V``, ``gamma = 0``, ``psi_dot = 0``, ``beta = 0``
:func:`climb`               ``V``, ``gamma``, ``psi_dot = 0``, ``beta = 0``
:func:`turn`                ``V``, ``gamma``, ``psi_dot`` or ``phi``, ``beta`` or ``n_y = 0``
:func:`sideslip`            ``V``, ``gamma``, ``psi_dot = 0``, ``beta``
==========================  ==============================================
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

from upsetlab.analysis.variables import canonical
from upsetlab.errors import InputError


def _finite(name: str, value: Any) -> float:
    if isinstance(value, str | bytes | bool):  # "100" may be knots or ft/s: the API takes numbers
        raise InputError(
            f"{name}: {value!r} is a {type(value).__name__} (expected a number in internal "
            "units: ft/s, rad, rad/s, ft)"
        )
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name}: {value!r} is not a number") from None
    if not math.isfinite(v):
        raise InputError(f"{name}: {value!r} is not a finite number")
    return v


@dataclass(frozen=True, init=False)
class SteadyMotion:
    """A steady motion to trim to.

    Parameters
    ----------
    V
        Airspeed set point, ft/s (shorthand for ``regulate={"V": V}``); optional.
    regulate
        Regulated variables and their set points, by catalog name or alias
        (:mod:`upsetlab.analysis.variables`): angles in rad, rates in rad/s, speeds in ft/s.
    free
        Effectors solved for. ``None`` (default): every effector that is neither stuck nor in
        ``fixed``.
    fixed
        Effectors held at given positions (internal units: rad, throttle fraction, lbf).
    altitude
        Altitude of the motion, ft (a parameter of the steady system).
    heading
        Heading ``psi``, rad (ignorable: it changes nothing but the reported state).
    kind
        A label (``"level"``, ``"climb"``, ``"turn"``, ``"sideslip"``, ``"general"``).

    Notes
    -----
    The paper's equilibrium ``F = [f; h - z*] = 0`` is square when the number of regulated
    variables equals the number of free effectors (8 state equations without ``psi_dot`` plus
    ``r`` regulated, for 8 states without ``psi`` plus ``m`` free controls).
    """

    regulate: dict[str, float]
    free: tuple[str, ...] | None
    fixed: dict[str, float]
    altitude: float
    heading: float
    kind: str
    speed_hint: float | None = field(default=None)

    def __init__(
        self,
        V: float | None = None,
        regulate: Mapping[str, float] | None = None,
        free: Iterable[str] | None = None,
        fixed: Mapping[str, float] | None = None,
        *,
        altitude: float = 0.0,
        heading: float = 0.0,
        kind: str = "general",
        speed_hint: float | None = None,
    ) -> None:
        reg: dict[str, float] = {}
        if V is not None:
            reg["V"] = _finite("V", V)
        for name, value in (regulate or {}).items():
            key = canonical(name)
            if key in reg and name != key and key != "V":
                raise InputError(f"regulate: {name!r} and {key!r} name the same variable")
            reg[key] = _finite(f"regulate {name}", value)
        if "V" in reg and not reg["V"] > 0:
            raise InputError(f"V: {reg['V']} ft/s is not a positive airspeed (expected V > 0)")
        if "phi" in reg and abs(reg["phi"]) > math.pi:  # 1e308 rad is no bank angle
            raise InputError(f"phi (bank): {reg['phi']:.6g} rad is beyond 180 deg "
                             "(expected |phi| <= pi)")  # fmt: skip
        for key, open_ in (("gamma", False), ("beta", True)):  # steady flight, not backwards
            if key in reg and (
                abs(reg[key]) > math.pi / 2 or (open_ and abs(reg[key]) == math.pi / 2)
            ):
                raise InputError(f"{key}: {reg[key]:.6g} rad is beyond 90 deg (expected "
                                 f"|{key}| {'<' if open_ else '<='} pi/2 rad)")  # fmt: skip
        object.__setattr__(self, "regulate", reg)
        object.__setattr__(self, "free", None if free is None else tuple(free))
        fx = {str(k): _finite(f"fixed {k}", v) for k, v in (fixed or {}).items()}
        object.__setattr__(self, "fixed", fx)
        object.__setattr__(self, "altitude", _finite("altitude", altitude))
        object.__setattr__(self, "heading", _finite("heading", heading))
        object.__setattr__(self, "kind", kind)
        hint = reg.get("V", speed_hint)
        object.__setattr__(self, "speed_hint", None if hint is None else float(hint))

    @property
    def V(self) -> float | None:  # noqa: N802 - the aircraft symbol
        """The airspeed set point (None when V is not regulated)."""
        return self.regulate.get("V")

    def replace(self, **changes: Any) -> SteadyMotion:
        """A copy with fields changed (``regulate`` replaces the whole mapping)."""
        args: dict[str, Any] = {
            "regulate": self.regulate,
            "free": self.free,
            "fixed": self.fixed,
            "altitude": self.altitude,
            "heading": self.heading,
            "kind": self.kind,
            "speed_hint": self.speed_hint,
        }
        args.update(changes)
        return SteadyMotion(**args)

    def with_setpoint(self, name: str, value: float) -> SteadyMotion:
        """A copy with one set point changed (or added)."""
        reg = dict(self.regulate)
        reg[canonical(name)] = value
        return self.replace(regulate=reg)

    def to_dict(self) -> dict[str, Any]:
        """Plain data (angles rad)."""
        return {
            "kind": self.kind,
            "regulate": dict(self.regulate),
            "free": None if self.free is None else list(self.free),
            "fixed": dict(self.fixed),
            "altitude": self.altitude,
            "heading": self.heading,
        }

    def __repr__(self) -> str:
        reg = ", ".join(f"{k}={v:g}" for k, v in self.regulate.items())
        return f"SteadyMotion({self.kind}: {reg}, altitude={self.altitude:g})"


def level(V: float, altitude: float = 0.0, **kw: Any) -> SteadyMotion:  # noqa: N803
    """Straight and level flight: ``V``, ``gamma = 0``, ``psi_dot = 0``, ``beta = 0``.

    Parameters
    ----------
    V
        Airspeed, ft/s.
    altitude
        Altitude, ft.
    **kw
        Further :class:`SteadyMotion` arguments (``free``, ``fixed``, ``heading``,
        ``speed_hint``).
    """
    return SteadyMotion(V, {"gamma": 0.0, "psi_dot": 0.0, "beta": 0.0}, altitude=altitude,
                        kind="level", **kw)  # fmt: skip


def climb(V: float, gamma: float, altitude: float = 0.0, **kw: Any) -> SteadyMotion:  # noqa: N803
    """Wings-level climb (``gamma > 0``) or descent: ``V, gamma, psi_dot = 0, beta = 0``.

    Parameters
    ----------
    V
        Airspeed, ft/s.
    gamma
        Flight-path angle, rad (positive up).
    altitude
        Altitude, ft.
    **kw
        Further :class:`SteadyMotion` arguments (``free``, ``fixed``, ``heading``,
        ``speed_hint``).
    """
    return SteadyMotion(V, {"gamma": gamma, "psi_dot": 0.0, "beta": 0.0}, altitude=altitude,
                        kind="climb", **kw)  # fmt: skip


def turn(
    V: float,  # noqa: N803
    turn_rate: float | None = None,
    *,
    bank: float | None = None,
    gamma: float = 0.0,
    altitude: float = 0.0,
    coordination: str = "beta",
    **kw: Any,
) -> SteadyMotion:
    """Coordinated level or climbing turn.

    Parameters
    ----------
    V
        Airspeed, ft/s.
    turn_rate
        Turn rate ``psi_dot``, rad/s (positive to the right). Give this or ``bank``.
    bank
        Bank angle ``phi``, rad (the turn rate follows).
    gamma
        Flight-path angle, rad (0: level turn).
    coordination
        ``"beta"`` (zero sideslip, the default) or ``"n_y"`` (zero lateral acceleration: the
        ball centred).
    altitude
        Altitude, ft.
    **kw
        Further :class:`SteadyMotion` arguments (``free``, ``fixed``, ``heading``,
        ``speed_hint``).
    """
    if (turn_rate is None) == (bank is None):
        raise InputError("turn: give exactly one of turn_rate (psi_dot, rad/s) and bank (phi, rad)")
    if coordination not in ("beta", "n_y"):
        raise InputError(f"turn: coordination {coordination!r} is not 'beta' or 'n_y'")
    reg: dict[str, float] = {"gamma": gamma}
    if turn_rate is not None:
        reg["psi_dot"] = turn_rate
    else:
        reg["phi"] = bank  # type: ignore[assignment]
    reg[coordination] = 0.0
    return SteadyMotion(V, reg, altitude=altitude, kind="turn", **kw)


def sideslip(V: float, beta: float, gamma: float = 0.0, altitude: float = 0.0,  # noqa: N803
             **kw: Any) -> SteadyMotion:  # fmt: skip
    """Steady-heading sideslip: ``V``, ``gamma``, ``psi_dot = 0``, ``beta``.

    Parameters
    ----------
    V
        Airspeed, ft/s.
    beta
        Sideslip angle, rad.
    gamma
        Flight-path angle, rad.
    altitude
        Altitude, ft.
    **kw
        Further :class:`SteadyMotion` arguments (``free``, ``fixed``, ``heading``,
        ``speed_hint``).
    """
    return SteadyMotion(V, {"gamma": gamma, "psi_dot": 0.0, "beta": beta}, altitude=altitude,
                        kind="sideslip", **kw)  # fmt: skip
