"""Small helpers around CasADi: tracing a NumPy-style function and fast numeric calls."""

from __future__ import annotations

import warnings
from collections.abc import Callable, Sequence
from typing import Any

import casadi as ca
import numpy as np

__all__ = ["FastFunction", "trace_function", "TraceError"]


class TraceError(Exception):
    """Raised internally when a user function cannot be traced with CasADi symbols."""


def _to_column(out: Any, sym_type: type) -> Any:
    """Collect the output of a traced call (SX/MX, list, tuple, ndarray) into one column."""
    if isinstance(out, (ca.SX, ca.MX, ca.DM)):
        return ca.vec(sym_type(out)) if not isinstance(out, sym_type) else ca.vec(out)
    if isinstance(out, np.ndarray):
        items = out.ravel().tolist()
    elif isinstance(out, (list, tuple)):
        items = []
        for item in out:
            if isinstance(item, np.ndarray):
                items.extend(item.ravel().tolist())
            elif isinstance(item, (ca.SX, ca.MX, ca.DM)):
                items.extend(ca.vertsplit(ca.vec(item)))
            else:
                items.append(item)
    elif isinstance(out, (int, float, np.floating, np.integer)):
        items = [out]
    else:
        raise TraceError(f"function returned {type(out).__name__}, expected an array")
    cols = []
    for item in items:
        if isinstance(item, (ca.SX, ca.MX, ca.DM)):
            cols.append(sym_type(item))
        elif isinstance(item, (int, float, np.floating, np.integer)):
            cols.append(sym_type(float(item)))
        else:
            raise TraceError(f"function output element of type {type(item).__name__}")
    if not cols:
        raise TraceError("function returned an empty array")
    return ca.vertcat(*cols)


def trace_function(
    fun: Callable[..., Any],
    y: Any,
    pars: Sequence[Any],
    sym_type: type,
) -> Any:
    """Call ``fun`` with CasADi symbols and return the output as a column expression.

    ``y`` is a CasADi column symbol; it is first passed as a NumPy object array of scalar
    symbols (so that unpacking, ``len`` and NumPy ufuncs work), then, if that fails, as the
    CasADi column itself.
    """
    n = y.shape[0]
    attempts = [np.array([y[i] for i in range(n)], dtype=object), y]
    last: Exception | None = None
    for yy in attempts:
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                with np.errstate(all="ignore"):
                    out = fun(yy, *pars)
            return _to_column(out, sym_type)
        except Exception as exc:  # noqa: BLE001 - any failure means "not traceable"
            last = exc
    raise TraceError(f"{type(last).__name__}: {last}")


class FastFunction:
    """Low-overhead numeric evaluation of a CasADi Function with dense outputs.

    Parameters
    ----------
    fun : casadi.Function
        Function whose inputs are dense columns; its outputs are densified.
    """

    def __init__(self, fun: ca.Function) -> None:
        ins = [fun.mx_in(i) for i in range(fun.n_in())]
        outs = [ca.densify(o) for o in fun.call(ins)]
        self.fun = ca.Function(fun.name() + "_dense", ins, outs)
        self._in = [np.zeros(self.fun.nnz_in(i)) for i in range(self.fun.n_in())]
        self._out = [np.zeros(self.fun.size_out(i), order="F") for i in range(self.fun.n_out())]
        self._buffer = None
        try:
            buf, ev = self.fun.buffer()
            for i, a in enumerate(self._in):
                buf.set_arg(i, memoryview(a))
            for i, a in enumerate(self._out):
                buf.set_res(i, memoryview(a))
            self._buffer = (buf, ev)
        except Exception:  # noqa: BLE001 - old CasADi without buffers
            self._buffer = None

    def __call__(self, *args: Any) -> list[np.ndarray]:
        """Evaluate and return copies of all outputs as NumPy arrays."""
        if self._buffer is not None:
            for dst, src in zip(self._in, args, strict=True):
                dst[:] = np.ravel(src)
            self._buffer[1]()
            return [o.copy() for o in self._out]
        res = self.fun.call([np.ravel(a) for a in args])
        return [np.array(r.full(), order="F") for r in res]
