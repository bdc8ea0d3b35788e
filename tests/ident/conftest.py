"""Fixtures of the identification tests."""

from __future__ import annotations

import numpy as np
import pytest
from ident_synth import make_data


@pytest.fixture(scope="session")
def synth() -> dict[str, np.ndarray]:
    """The acceptance data set: N = 20,000, 2 % noise, RNG seed 0."""
    return make_data()
