"""Small helpers around CasADi: tracing a NumPy-style function and fast numeric calls."""

from __future__ import annotations

import warnings
from collections.abc import Callable, Sequence
from typing import Any

import casadi as ca
import numpy as np
from scipy.sparse import csc_matrix as _csc_matrix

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

    The call goes through a CasADi function buffer with preallocated one-dimensional NumPy
    arrays (CasADi >= 3.6; on 3.8 ``set_res`` only accepts one-dimensional buffers, so
    outputs are kept as their nonzeros, column-major, and reshaped or scattered into dense
    arrays on return). There is no slower fallback: a CasADi without function buffers fails
    when the function is built.

    Parameters
    ----------
    fun : casadi.Function
        Function whose inputs are dense columns; outputs may be sparse.
    """

    def __init__(self, fun: ca.Function, sparse: bool = False) -> None:
        self.fun = fun
        self.sparse = sparse
        self._in = [np.zeros(fun.nnz_in(i)) for i in range(fun.n_in())]
        for i, a in enumerate(self._in):
            if a.size != fun.numel_in(i):
                raise ValueError(f"FastFunction: input {i} of {fun.name()} is not dense")
        self._out = [np.zeros(fun.nnz_out(i)) for i in range(fun.n_out())]
        self._shapes = [fun.size_out(i) for i in range(fun.n_out())]
        # sparse outputs are scattered into dense arrays (no re-traced dense wrapper)
        self._scatter: list[tuple[np.ndarray, np.ndarray] | None] = []
        # sparse mode: matrix outputs as scipy CSC matrices on CasADi's own column-compressed
        # pattern (the buffer holds the nonzeros in that order: no conversion, no densify)
        self._csc: list[tuple[np.ndarray, np.ndarray] | None] = []
        for i in range(fun.n_out()):
            sp = fun.sparsity_out(i)
            if sparse and sp.size2() > 1:
                colind, row = sp.get_ccs()
                self._csc.append((np.asarray(row, dtype=np.int32),
                                  np.asarray(colind, dtype=np.int32)))  # fmt: skip
            else:
                self._csc.append(None)
            if sp.is_dense():
                self._scatter.append(None)
            else:
                r, c = sp.get_triplet()
                self._scatter.append((np.asarray(r, dtype=int), np.asarray(c, dtype=int)))
        buf, ev = fun.buffer()
        for i, a in enumerate(self._in):
            buf.set_arg(i, memoryview(a))
        for i, a in enumerate(self._out):
            buf.set_res(i, memoryview(a))
        self._buf, self._ev = buf, ev

    def __call__(self, *args: Any) -> list[np.ndarray]:
        """Evaluate and return copies of all outputs (columns as (n, 1), matrices 2-D)."""
        for dst, src in zip(self._in, args, strict=True):
            dst[:] = src.ravel() if getattr(src, "ndim", 1) > 1 else src
        self._ev()
        res = []
        for o, sh, sc, cs in zip(self._out, self._shapes, self._scatter, self._csc, strict=True):
            if sc is None and cs is None:
                res.append(o.reshape(sh, order="F").copy() if sh[1] > 1 else o.reshape(sh).copy())
            elif cs is not None:
                m = _csc_matrix((o.copy(), cs[0], cs[1]), shape=sh)
                m.indices, m.indptr = cs  # shared pattern arrays (bordering caches on them)
                m.has_sorted_indices = True
                res.append(m)
            elif sc is None:
                res.append(o.reshape(sh, order="F").copy())
            else:
                d = np.zeros(sh)
                d[sc[0], sc[1]] = o
                res.append(d)
        return res
