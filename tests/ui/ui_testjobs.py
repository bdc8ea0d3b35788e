"""Job functions for the UI tests (imported in the job processes; no NiceGUI here)."""

from __future__ import annotations

import time


def busy(progress, seconds: float) -> int:
    """Burn CPU for ``seconds`` (pure Python: it holds its process's GIL all the time),
    reporting progress; returns the number of loop iterations."""
    t0 = time.monotonic()
    n = 0
    while (t := time.monotonic() - t0) < seconds:
        for _ in range(20000):
            n += 1
        progress(t / seconds, f"{n} iterations")
    return n


def fail(progress, text: str) -> None:
    from upsetlab.errors import InputError

    raise InputError(f"speed: {text}")


def add(progress, a: float, b: float) -> float:
    progress(0.5, "half")
    return a + b
