"""The identified range of an aerodynamic model and excursions of a trajectory from it.

Identified (polynomial, blended) components carry a ``validity`` box; table components do not
(they are clamped or extrapolated by their own rule). A run or a branch that leaves the box is
still computed - the identified models hold their inputs smoothly to the box, so they stay
bounded - but its results there are not validated against the source data, so it is flagged.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

RATE_INPUTS = ("p_hat", "q_hat", "r_hat")


def validity_box(spec) -> dict[str, tuple[float, float]]:
    """Intersection of the validity boxes of the aerodynamic components of ``spec``.

    Inputs that no component bounds are absent; a model made only of tables gives ``{}``.
    """
    box: dict[str, tuple[float, float]] = {}
    for comps in spec.aerodynamics.coefficients.values():
        for comp in comps:
            for name, (a, b) in (getattr(comp, "validity", None) or {}).items():
                lo, hi = box.get(name, (-math.inf, math.inf))
                box[name] = (max(lo, a), min(hi, b))
    return box


def range_excursions(
    box: Mapping[str, tuple[float, float]],
    time: np.ndarray,
    values: Mapping[str, np.ndarray],
    tol: float = 1e-9,
) -> list[dict[str, Any]]:
    """Where the inputs ``values`` (name -> samples at ``time``) leave ``box``.

    Returns one event per input and side that is crossed: ``{"event": "validity:alpha:max",
    "time": first sample outside, "limit": the edge, "extreme": the farthest value}``, in the
    order of their times.
    """
    out: list[dict[str, Any]] = []
    for name, (lo, hi) in box.items():
        if name not in values:
            continue
        v = np.asarray(values[name], dtype=float)
        span = (hi - lo) if math.isfinite(hi - lo) else 1.0
        for side, bad, edge in (("max", v > hi + tol * span, hi), ("min", v < lo - tol * span, lo)):
            if bad.any():
                k = int(np.argmax(bad))
                ext = float(np.max(v) if side == "max" else np.min(v))
                out.append({"event": f"validity:{name}:{side}", "time": float(time[k]),
                            "limit": float(edge), "extreme": ext})  # fmt: skip
    out.sort(key=lambda e: e["time"])
    return out


def describe_excursions(model_name: str, events: list[dict[str, Any]]) -> str:
    """One line naming the inputs that left the identified range, for a warning."""
    parts = []
    for e in events:
        _, name, side = e["event"].split(":")
        angle = name not in RATE_INPUTS  # alpha, beta and surface deflections, rad
        scale, unit = (180.0 / math.pi, " deg") if angle else (1.0, "")
        parts.append(
            f"{name} {'above' if side == 'max' else 'below'} {e['limit'] * scale:.4g}"
            f"{unit} from t={e['time']:.3g} s (reaching {e['extreme'] * scale:.4g}{unit})"
        )
    return (
        f"{model_name}: the run leaves the identified range of the aerodynamic model ("
        + "; ".join(parts)
        + "); the model holds its inputs there, results are not "
        "validated against its source data"
    )


__all__ = ["describe_excursions", "range_excursions", "validity_box"]
