"""Fixtures of the exchange tests: generated and compiled C code of a shipped model, once."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="session")
def f16():
    from upsetlab.catalog import load_model

    return load_model("f16")


@pytest.fixture(scope="session")
def f16_start(f16):
    """A cruise state and commands of the shipped F-16 (engine in equilibrium)."""
    s = f16.sim
    u0 = dict.fromkeys(s.controls, 0.0)
    u0.update(throttle=0.3, elevator=-0.02)
    x0 = dict.fromkeys(s.states, 0.0)
    x0.update(h=10000.0, u=500.0, w=40.0, theta=0.08, q=0.01, p=0.02)
    x0.update(f16.equations.equilibrium_aux(u0))
    return x0, u0
