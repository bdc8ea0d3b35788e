"""Compiled (C) CasADi functions (the RK4 step): see :mod:`upsetlab.model.native`.

The cache of compiled libraries lives in the model layer (:mod:`upsetlab.model.native`), so that
the model's own Jacobians (:mod:`upsetlab.model.fastpath`) use it too; this module keeps the
names the simulation and its users import.
"""

from __future__ import annotations

from upsetlab.model.native import (
    FLAGS,
    FORMAT,
    MAX_LIBRARIES,
    BuildInfo,
    cache_dir,
    compiled_function,
    compiler_command,
    content_key,
    jit_enabled,
    kernel_flags,
)

__all__ = [
    "FLAGS",
    "FORMAT",
    "MAX_LIBRARIES",
    "BuildInfo",
    "cache_dir",
    "compiled_function",
    "compiler_command",
    "content_key",
    "jit_enabled",
    "kernel_flags",
]
