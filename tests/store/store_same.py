"""Bit-for-bit comparison of two result objects (a uniquely named helper module)."""

from __future__ import annotations

import dataclasses
import math
import struct
from typing import Any

import numpy as np

#: Fields of live objects (compiled model, problem, callbacks), not data: they load as None.
LIVE = {"TrimResult": ("model", "equilibrium"), "Branch": ("problem", "options"),
        "SimulationResult": ("outputs_fn",)}  # fmt: skip


def assert_same(a: Any, b: Any, where: str = "result") -> None:
    """``a`` and ``b`` are the same data: types, dtypes, shapes, every bit of every number
    (the :data:`LIVE` fields excepted: those are None in ``b``)."""
    assert type(a) is type(b), f"{where}: {type(a).__name__} != {type(b).__name__}"
    if isinstance(a, np.ndarray):
        assert (a.dtype, a.shape) == (b.dtype, b.shape), f"{where}: {a.dtype}{a.shape}"
        if a.dtype.hasobject:
            for i, (x, y) in enumerate(zip(a.ravel(), b.ravel(), strict=True)):
                assert_same(x, y, f"{where}[{i}]")
        else:
            assert np.ascontiguousarray(a).tobytes() == np.ascontiguousarray(b).tobytes(), where
    elif isinstance(a, np.generic):
        assert a.dtype == b.dtype and a.tobytes() == b.tobytes(), where
    elif isinstance(a, float):
        same = struct.pack("<d", a) == struct.pack("<d", b)
        assert same or (math.isnan(a) and math.isnan(b)), f"{where}: {a!r} != {b!r}"
    elif isinstance(a, complex):
        assert_same(a.real, b.real, where)
        assert_same(a.imag, b.imag, where)
    elif isinstance(a, dict):
        assert list(a) == list(b), f"{where}: keys {list(a)} != {list(b)}"
        for k in a:
            assert_same(a[k], b[k], f"{where}[{k!r}]")
    elif isinstance(a, list | tuple):
        assert len(a) == len(b), f"{where}: length {len(a)} != {len(b)}"
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            assert_same(x, y, f"{where}[{i}]")
    elif dataclasses.is_dataclass(a):
        for f in dataclasses.fields(a):
            if f.name in LIVE.get(type(a).__name__, ()):
                assert getattr(b, f.name) is None, f"{where}.{f.name}"
                continue
            assert_same(getattr(a, f.name), getattr(b, f.name), f"{where}.{f.name}")
    elif type(a).__name__ == "DataFrame":
        assert list(a.columns) == list(b.columns) and list(a.dtypes) == list(b.dtypes), where
        assert type(a.index) is type(b.index) and a.index.dtype == b.index.dtype, where
        assert_same(a.index.to_numpy(), b.index.to_numpy(), f"{where}.index")
        for c in a.columns:
            x, y = a[c], b[c]
            if isinstance(x.dtype, np.dtype):
                assert_same(x.to_numpy(), y.to_numpy(), f"{where}[{c!r}]")
            else:  # extension dtypes (categories, nullable ints, strings): equal values, NA
                assert x.dtype == y.dtype and x.equals(y), f"{where}[{c!r}]"
    else:
        assert a == b, f"{where}: {a!r} != {b!r}"
