"""Compiled (C) ``f + A + B`` of a system where it pays, cached by content across processes.

:meth:`upsetlab.model.compiled.System.jacobians` is the innermost call of trims, linearization
and continuation. On the CasADi virtual machine it costs about 0.04-0.05 us per polynomial term
(the shipped ``gtm``'s whole function 390 us); the same function compiled to C
(:mod:`upsetlab.model.native`: the system C compiler, a library per content hash in the user
cache) costs about a seventh, and one alpha cell of it (below) compiled about a fiftieth.

A compiled build of a large model takes seconds, so it is made only where it pays:

* the first :data:`LOOKUP_AFTER` calls of a system run on the VM (a one-off trim never pays for
  hashing the function);
* at call :data:`LOOKUP_AFTER` the cache is looked up (the key hashes the function's whole
  serialization: another model, equation or CasADi version is another library) and a library
  found there is used from then on;
* otherwise, once this process has spent :data:`BUILD_AFTER_SECONDS` of VM time in the
  system's Jacobians (a continuation, a sweep, a long trim series: work that is likely to go
  on, and to recur in later processes), the library is built in a background thread while the
  VM keeps answering; calls after the build use it, and so do all later processes. A large
  model's build takes one core for 10 s to 2 min (``-O1``), so short runs never start one.

Both paths run the same IEEE operations (no fast-math): their results agree to round-off.
``UPSETLAB_JIT=0`` keeps everything on the VM (:func:`upsetlab.model.native.jit_enabled`);
:func:`native_status` says which path a system's Jacobians use.

**Alpha cells.** A steady system whose compact blends share one blend input (alpha) carries a
:class:`~upsetlab.model.compiled.CellSplit`: between consecutive centers of all its blends
every blend has at most two nonzero pieces, and a cell's own ``f, A, B``
(:meth:`~upsetlab.model.compiled.CompiledModel.cell_jacobians`, built in 0.1-0.2 s) leaves
the others out; its results equal the whole function's (the left-out weights are exactly 0
there, or 2e-217). On the shipped gtm a cell has 16-31 k instructions against 114 k. Once a
system has spent :data:`CELLS_AFTER_SECONDS` of VM time in its whole Jacobians (the price
of building about one cell), every later call goes to the cell of its alpha, built on first
use; each cell then follows the policy above on its own (VM, cache lookup, background
build), and the whole function is never compiled. ``UPSETLAB_BLEND_CELLS=0`` keeps the
whole function.
"""

from __future__ import annotations

import bisect
import os
import threading
import time
from typing import Any

LOOKUP_AFTER = 20  # calls on the VM before the cache is looked up
BUILD_AFTER_SECONDS = 2.0  # VM time in one system's Jacobians before a background build
CELLS_AFTER_SECONDS = 0.2  # VM time in the whole Jacobians before the alpha cells take over


class NativeJacobians:
    """The ``fjac`` (f, A, B) calls of one system: VM first, compiled C when available."""

    def __init__(self, system: Any, key: str = "fjac") -> None:
        self.system = system
        self.key = key
        self.calls = 0
        self.vm_seconds = 0.0
        self.path = "vm"
        self.reason = "VM (compiled path not looked up yet)"
        self._cache_key: str | None = None
        self._looked_up = False
        self._building = False
        self._lock = threading.Lock()
        self.thread: threading.Thread | None = None  # the background build, if one started
        self.cellwise: CellJacobians | None = None  # the alpha cells, once they take over
        self._cells = _cells_enabled(system)  # (read once: not on every call)

    def call(self):
        """The callable to use now (a :class:`~upsetlab.model.compiled.FastCall`)."""
        fast = self.system._fast
        if self.path == "jit":
            return fast[f"{self.key}@c"]
        if self.path == "cells":
            return self.cellwise
        self.calls += 1
        if self._cells and self.vm_seconds >= CELLS_AFTER_SECONDS:
            self.cellwise = CellJacobians(self.system)
            self.path = "cells"
            self.reason = "alpha cells (each: VM, then its compiled library)"
            return self.cellwise
        if self._cells:
            return self._vm_call  # the cells take over before a whole build would pay
        if self.calls >= LOOKUP_AFTER and not self._looked_up:
            self._lookup()
        elif (self.vm_seconds >= BUILD_AFTER_SECONDS and self._cache_key
              and not self._building):  # fmt: skip
            self._start_build()
        if self.path == "jit":
            return fast[f"{self.key}@c"]
        return self._vm_call

    def _vm_call(self, *args):
        t0 = time.perf_counter()
        try:
            return self.system._fast[self.key](*args)
        finally:
            self.vm_seconds += time.perf_counter() - t0

    def _use(self, fn, reason: str) -> None:
        # the same low-overhead caller as the VM function's (model.compiled.FastCall; taken
        # from it so that this module does not import model.compiled, which imports it)
        fast_call = type(self.system._fast[self.key])
        self.system._fast[f"{self.key}@c"] = fast_call(fn)
        self.reason = reason
        self.path = "jit"

    def _lookup(self) -> None:
        from upsetlab.model.native import cached_function

        self._looked_up = True
        fn, key = cached_function(self.system._fun[self.key])
        self._cache_key = key
        if fn is not None:
            self._use(fn, "cached library")
        elif key is None:
            self.reason = "VM (compiled path off or no C compiler)"

    def _start_build(self) -> None:
        from upsetlab.model.native import build_in_background

        self._building = True
        self.reason = "VM (C library being built in the background)"

        def done(fn, info) -> None:
            with self._lock:
                if fn is not None:
                    self._use(fn, info.reason)
                else:
                    self.reason = info.reason

        self.thread = build_in_background(self.system._fun[self.key], self._cache_key or "", done)


def _cells_enabled(system: Any) -> bool:
    from upsetlab.model.native import _OFF

    return (getattr(system, "cells", None) is not None
            and os.environ.get("UPSETLAB_BLEND_CELLS", "").strip().lower() not in _OFF)  # fmt: skip


class _Cell:
    """One alpha cell's ``fjac`` as a system-like holder for :class:`NativeJacobians`."""

    def __init__(self, fn: Any, fast_call: type) -> None:
        self._fun = {"fjac": fn}
        self._fast = {"fjac": fast_call(fn)}


class CellJacobians:
    """``f, A, B`` of a system with alpha cells: each call goes to the cell of its alpha."""

    def __init__(self, system: Any) -> None:
        # model.compiled's low-overhead caller, taken from the system (model.compiled imports
        # this module)
        self._fast_call = type(system._fast["fjac"])
        self.split = system.cells
        self._alpha = self._fast_call(self.split.blend_input)
        self.cells: dict[int, NativeJacobians] = {}
        self._lock = threading.Lock()

    def cell_of(self, x, u, p) -> int:
        """The index of the cell of (x, u, p) (0 .. len(breaks); NaN: the last)."""
        a = float(self._alpha(x, u, p)[0][0])
        return bisect.bisect_right(self.split.breaks, a)

    def native(self, g: int) -> NativeJacobians:
        """Cell ``g``'s Jacobians (built on first use)."""
        nj = self.cells.get(g)
        if nj is None:
            with self._lock:
                nj = self.cells.get(g)
                if nj is None:
                    split = self.split
                    fn = split.model.cell_jacobians(split.name, split.window(g))
                    holder = _Cell(fn, self._fast_call)
                    nj = holder.__dict__["_native_fjac"] = NativeJacobians(holder)
                    self.cells[g] = nj
        return nj

    def __call__(self, x, u, p):
        return self.native(self.cell_of(x, u, p)).call()(x, u, p)


def native_jacobians(system: Any) -> Any:
    """The callable of ``system``'s ``f, A, B`` (compiled C once it pays; see the module)."""
    nj = system.__dict__.get("_native_fjac")
    if nj is None:
        nj = system.__dict__["_native_fjac"] = NativeJacobians(system)
    return nj.call()


def native_status(system: Any) -> dict[str, Any]:
    """``{"path": "jit" | "vm", "reason", "calls", "vm_seconds"}`` of the Jacobians (calls and
    seconds on the VM so far)."""
    nj = system.__dict__.get("_native_fjac")
    if nj is None:
        return {"path": "vm", "reason": "no Jacobian call yet", "calls": 0, "vm_seconds": 0.0}
    out = {"path": nj.path, "reason": nj.reason, "calls": nj.calls,
           "vm_seconds": nj.vm_seconds}  # fmt: skip
    if nj.path == "cells":
        out["cells"] = {g: c.path for g, c in sorted(nj.cellwise.cells.items())}
    return out


def prepare(
    system: Any, *, build: bool = True, wait: bool = False, at: tuple | None = None
) -> dict[str, Any]:
    """Look up (and with ``build``, start building) the compiled Jacobians of ``system`` now,
    without waiting for :data:`LOOKUP_AFTER` calls / :data:`BUILD_AFTER_SECONDS`; ``wait`` joins the
    build. A system with alpha cells switches to them, and prepares the cell of ``at``
    (``(x, u, p)``) if given. Returns :func:`native_status`."""
    native_jacobians(system)
    nj = system.__dict__["_native_fjac"]
    if _cells_enabled(system):
        if nj.path != "cells":
            nj.vm_seconds = max(nj.vm_seconds, CELLS_AFTER_SECONDS)
            nj.call()
        if at is not None:
            cell = nj.cellwise.native(nj.cellwise.cell_of(*at))
            prepare(cell.system, build=build, wait=wait)
        return native_status(system)
    if not nj._looked_up:
        nj._lookup()
    if build and nj.path != "jit" and nj._cache_key and not nj._building:
        from upsetlab.model.native import _build, cache_dir, compiler_command

        if wait:
            fn = system._fun[nj.key]
            folder = cache_dir()
            lib = folder / f"{fn.name()}_{nj._cache_key[:32]}.so"
            out, info = _build(fn, compiler_command() or [], nj._cache_key, folder, lib)
            if out is not None:
                nj._use(out, info.reason)
            else:
                nj.reason = info.reason
        else:
            nj._start_build()
    return native_status(system)


__all__ = [
    "BUILD_AFTER_SECONDS",
    "CELLS_AFTER_SECONDS",
    "CellJacobians",
    "LOOKUP_AFTER",
    "NativeJacobians",
    "native_jacobians",
    "native_status",
    "prepare",
]
