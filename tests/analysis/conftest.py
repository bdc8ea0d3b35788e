"""Fixtures of the trim and linear-analysis tests (reference-data models)."""

from __future__ import annotations

import pytest

from upsetlab.reference import require_refdata


@pytest.fixture(scope="session")
def f16_at_xcg():
    """Compiled ``f16-tables`` with the cg at a given fraction of cbar (cached per value)."""
    require_refdata()
    from upsetlab.catalog import load_spec
    from upsetlab.model.compiled import compile_model

    cache = {}

    def get(xcg: float):
        if xcg not in cache:
            cache[xcg] = compile_model(load_spec("f16-tables").with_xcg_fraction(xcg))
        return cache[xcg]

    return get
