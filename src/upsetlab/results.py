"""Plain data out of result objects: what ``to_dict()`` methods return.

Every analysis result turns into JSON-serialisable data the same way: mappings and sequences
recursively, NumPy arrays as lists, NumPy scalars as Python numbers, complex numbers as
``[real, imag]`` and non-finite floats as ``None`` (JSON has no NaN).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np


def to_json(x: Any, indent: int | None = 1) -> str:
    """JSON text of any result data (:func:`jsonable` first: valid JSON, no NaN)."""
    import json

    return json.dumps(jsonable(x), indent=indent, allow_nan=False)


def jsonable(x: Any, default: Callable[[Any], Any] | None = None) -> Any:
    """``x`` as plain JSON-serialisable data (see the module docstring).

    Parameters
    ----------
    x
        Any nesting of mappings, lists, tuples, arrays and scalars.
    default
        Applied to objects of any other type (``str`` makes everything printable); without
        it they are returned unchanged.
    """
    if isinstance(x, Mapping):
        return {str(k): jsonable(v, default) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [jsonable(v, default) for v in x]
    if isinstance(x, np.ndarray):
        return jsonable(x.tolist(), default)
    if isinstance(x, bool | np.bool_):
        return bool(x)
    if isinstance(x, int | np.integer):
        return int(x)
    if isinstance(x, complex | np.complexfloating):
        return [jsonable(float(x.real)), jsonable(float(x.imag))]
    if isinstance(x, float | np.floating):
        v = float(x)
        return v if math.isfinite(v) else None
    if x is None or isinstance(x, str):
        return x
    return default(x) if default is not None else x
