"""Small helpers shared by the loaders: number parsing, table mirroring, component dicts."""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from upsetlab.errors import ReferenceDataError

NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def numbers(text: str) -> list[float]:
    """Every number in ``text``, in order."""
    return [float(x) for x in re.findall(NUMBER, text)]


def search(pattern: str, text: str, path: Path, what: str, flags: int = 0) -> re.Match[str]:
    """``re.search`` that raises :class:`ReferenceDataError` naming the file and the item."""
    m = re.search(pattern, text, flags)
    if m is None:
        raise ReferenceDataError(f"{path}: cannot find {what} (pattern {pattern!r})")
    return m


def mirror_index(axis: Sequence[float], path: Path, name: str) -> np.ndarray:
    """Index ``j`` with ``axis[j] == -axis[i]`` for every ``i`` (a symmetric grid is required)."""
    a = np.asarray(axis, dtype=float)
    if not np.allclose(a, -a[::-1], atol=1e-12):
        raise ReferenceDataError(f"{path}: {name} grid {a.tolist()} is not symmetric about 0")
    return np.arange(len(a))[::-1]


def odd_extension(
    axis: Sequence[float], values: np.ndarray, path: Path, name: str
) -> tuple[list[float], np.ndarray]:
    """Extend ``f(|x|)``, tabulated on ``axis >= 0`` (first axis), to ``sign(x) f(|x|)``.

    Exact for linear interpolation when ``f(0) = 0``.
    """
    a = [float(x) for x in axis]
    if a[0] != 0.0 or any(x <= 0 for x in a[1:]):
        raise ReferenceDataError(f"{path}: {name} breakpoints {a} do not start at 0")
    if not np.allclose(values[0], 0.0):
        raise ReferenceDataError(f"{path}: {name} is not 0 at 0, the odd extension would jump")
    full_axis = [-x for x in a[:0:-1]] + a
    full = np.concatenate([-values[:0:-1], values], axis=0)
    return full_axis, full


def as_list(x: Any) -> Any:
    """Nested lists of Python floats (what the spec files hold)."""
    return np.asarray(x, dtype=float).tolist()


def table(
    name: str,
    inputs: Sequence[str],
    breakpoints: Sequence[Sequence[float]],
    values: Any,
    multiplier: dict[str, Any] | list[dict[str, Any]] | None = None,
    *,
    interpolation: str = "linear",
    extrapolation: str = "clamp",
    scale: float = 1.0,
) -> dict[str, Any]:
    """A table component as plain data (angles as the file declares them)."""
    comp: dict[str, Any] = {
        "kind": "table",
        "name": name,
        "inputs": list(inputs),
        "breakpoints": [as_list(b) for b in breakpoints],
        "values": as_list(values),
        "interpolation": interpolation,
        "extrapolation": extrapolation,
    }
    if multiplier is not None:
        comp["multiplier"] = [multiplier] if isinstance(multiplier, dict) else list(multiplier)
    if scale != 1.0:
        comp["scale"] = float(scale)
    return comp


def term(coefficient: float, **powers: int) -> dict[str, Any]:
    """A monomial ``coefficient * prod(name ** power)`` as plain data."""
    return {"coefficient": float(coefficient), "powers": dict(powers)}


def polynomial(name: str, terms: list[dict[str, Any]]) -> dict[str, Any]:
    """A polynomial component as plain data."""
    return {"kind": "polynomial", "name": name, "terms": terms}
