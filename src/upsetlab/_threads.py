"""BLAS threads limited around small dense work.

Trims, continuation branches, envelopes and the MOF identification do many solves, SVDs
and eigenvalue problems of matrices of order 10-100. Threads gain nothing there, and on a
loaded machine OpenBLAS's spinning threads make each small call 10-40x slower (MOF took 7.5 s
instead of 1.0 s on a busy 2-core machine). :func:`single_blas_thread` limits every BLAS
library loaded in the process (through threadpoolctl) to one thread for the duration of a
call and restores the previous setting afterwards; nested uses cost nothing (only the
outermost one acts), and when BLAS already runs one thread nothing is changed.

Use it as a context manager (``with single_blas_thread(): ...``) or as a decorator
(``@single_blas_thread()``). ``UPSETLAB_BLAS_THREADS=<n>`` sets another limit (``0``: leave
BLAS alone).
"""

from __future__ import annotations

import functools
import os
import sys
import threading
from collections.abc import Callable
from typing import Any, TypeVar

F = TypeVar("F", bound=Callable[..., Any])

_state = threading.local()
_controller: list[Any] = []  # [ThreadpoolController, scipy loaded when made]


def _get_controller():
    scipy_now = "scipy.linalg" in sys.modules
    if not _controller or (scipy_now and not _controller[1]):
        from threadpoolctl import ThreadpoolController

        _controller[:] = [ThreadpoolController(), scipy_now]
    return _controller[0]


def _limit() -> int:
    raw = os.environ.get("UPSETLAB_BLAS_THREADS", "1").strip()
    try:
        return max(0, int(raw))
    except ValueError:
        return 1


class single_blas_thread:  # noqa: N801 - used like a function
    """Context manager and decorator: BLAS limited to one thread (see the module docstring).

    Parameters
    ----------
    limit
        Thread limit (default: ``$UPSETLAB_BLAS_THREADS`` or 1; ``0`` leaves BLAS alone).
    """

    def __init__(self, limit: int | None = None) -> None:
        self.limit = limit  # None: read $UPSETLAB_BLAS_THREADS on each entry
        self._restore: Any = None

    def __enter__(self) -> single_blas_thread:
        depth = getattr(_state, "depth", 0)
        _state.depth = depth + 1
        limit = _limit() if self.limit is None else int(self.limit)
        if depth == 0 and limit > 0:
            ctl = _get_controller()
            blas = [lib for lib in ctl.lib_controllers if lib.user_api == "blas"]
            if any(lib.num_threads > limit for lib in blas):
                self._restore = ctl.select(user_api="blas").limit(limits=limit)
        return self

    def __exit__(self, *exc: object) -> None:
        _state.depth = getattr(_state, "depth", 1) - 1
        if self._restore is not None:
            self._restore.restore_original_limits()
            self._restore = None

    def __call__(self, fn: F) -> F:
        limit = self.limit

        @functools.wraps(fn)
        def wrapper(*args: Any, **kwargs: Any) -> Any:
            with single_blas_thread(limit):
                return fn(*args, **kwargs)

        return wrapper  # type: ignore[return-value]


def blas_threads() -> dict[str, int]:
    """Current thread count of each BLAS library loaded (``internal_api`` -> threads)."""
    ctl = _get_controller()
    return {lib.internal_api: lib.num_threads for lib in ctl.lib_controllers
            if lib.user_api == "blas"}  # fmt: skip


__all__ = ["blas_threads", "single_blas_thread"]
