"""Failures of the aircraft as the regulator sees them: stuck, weakened or lost effectors,
engines out, damage cases.

Every failure is a parameter of the compiled model (``<effector>.stuck``/``.position``,
``<effector>.effectiveness``, ``<engine>.factor``, and any other parameter such as the
``damage.<name>`` fractions of damage cases), so a regulator designed for a failure, and the
closed loop built from it, change nothing structural when the failure's size changes: the size
can be a continuation or scheduling parameter.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from upsetlab.errors import InputError


@dataclass(frozen=True)
class Failure:
    """An impairment of the aircraft.

    Parameters
    ----------
    stuck
        Effectors stuck at positions (internal units: rad, throttle fraction, lbf).
    weakened
        Effectiveness factors of effectors (0 < k < 1 weakened; 0 lost).
    lost
        Effectors lost (effectiveness 0, not used by the regulator).
    engines_out
        Engines that produce no thrust (``<engine>.factor = 0``).
    params
        Any other model parameter (``damage.<name>``, ``x_cg``, ``mass``, ...).
    """

    stuck: Mapping[str, float] = field(default_factory=dict)
    weakened: Mapping[str, float] = field(default_factory=dict)
    lost: Sequence[str] = ()
    engines_out: Sequence[str] = ()
    params: Mapping[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for what in ("lost", "engines_out"):  # a bare name would be taken letter by letter
            names = getattr(self, what)
            if isinstance(names, str) or not isinstance(names, Sequence | set | frozenset):
                raise InputError(f"failure.{what}: {names!r} is not a list of names (expected "
                                 f"e.g. [{names!r}])")  # fmt: skip
        for what, mapping in (("stuck", self.stuck), ("weakened", self.weakened),
                              ("params", self.params)):  # fmt: skip
            for k, v in mapping.items():
                if not isinstance(v, int | float) or not math.isfinite(float(v)):
                    raise InputError(f"failure.{what}.{k}: {v!r} is not a finite number")
        for k, v in self.weakened.items():
            if not 0.0 <= float(v) <= 1.0:
                raise InputError(f"failure.weakened.{k}: {v!r} is not an effectiveness in [0, 1]")
        object.__setattr__(self, "stuck", {str(k): float(v) for k, v in self.stuck.items()})
        object.__setattr__(self, "weakened", {str(k): float(v) for k, v in self.weakened.items()})
        object.__setattr__(self, "params", {str(k): float(v) for k, v in self.params.items()})
        object.__setattr__(self, "lost", tuple(str(n) for n in self.lost))
        object.__setattr__(self, "engines_out", tuple(str(n) for n in self.engines_out))

    def model_params(self) -> dict[str, float]:
        """Parameter overrides for the model (stuck positions excluded: see :attr:`stuck`)."""
        out = dict(self.params)
        for k, v in self.weakened.items():
            out[f"{k}.effectiveness"] = v
        for k in self.lost:
            out[f"{k}.effectiveness"] = 0.0
        for k in self.engines_out:
            out[f"{k}.factor"] = 0.0
        return out

    def unavailable(self) -> tuple[str, ...]:
        """Effectors the regulator cannot use (stuck or lost)."""
        return tuple(dict.fromkeys([*self.stuck, *self.lost]))

    @property
    def nominal(self) -> bool:
        return not (self.stuck or self.weakened or self.lost or self.engines_out or self.params)

    def to_dict(self) -> dict[str, Any]:
        return {
            "stuck": dict(self.stuck),
            "weakened": dict(self.weakened),
            "lost": list(self.lost),
            "engines_out": list(self.engines_out),
            "params": dict(self.params),
        }

    @classmethod
    def from_dict(cls, d: Mapping[str, Any] | None) -> Failure:
        d = dict(d or {})
        unknown = set(d) - {"stuck", "weakened", "lost", "engines_out", "params"}
        if unknown:
            raise InputError(
                f"failure: unknown field {sorted(unknown)[0]!r} "
                "(expected stuck, weakened, lost, engines_out, params)"
            )
        return cls(
            stuck=d.get("stuck") or {},
            weakened=d.get("weakened") or {},
            lost=d.get("lost") or (),
            engines_out=d.get("engines_out") or (),
            params=d.get("params") or {},
        )

    def describe(self) -> str:
        parts = [f"{k} stuck at {v:.4g}" for k, v in self.stuck.items()]
        parts += [f"{k} at {100 * v:.0f} % effectiveness" for k, v in self.weakened.items()]
        parts += [f"{k} lost" for k in self.lost]
        parts += [f"{k} out" for k in self.engines_out]
        parts += [f"{k} = {v:.4g}" for k, v in self.params.items()]
        return ", ".join(parts) or "none (normal aircraft)"
