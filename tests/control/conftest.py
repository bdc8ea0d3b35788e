"""Shared regulators (designed once per session: a design costs about a second)."""

from __future__ import annotations

import numpy as np
import pytest
from control_cases import REG3, STUCK

from upsetlab.catalog import load_model
from upsetlab.control import Failure, closed_loop, design_regulator


@pytest.fixture(scope="session")
def gtm():
    return load_model("gtm")


@pytest.fixture(scope="session")
def stuck_regulator(gtm):
    # the schedule V = 60:120:13; below the fold (92.06 ft/s on the shipped gtm,
    # stop 22) the trims lie on the post-stall sheet of the branch and are refused
    with pytest.warns(UserWarning, match="refused"):
        return design_regulator(gtm, REG3, ("V", np.linspace(60.0, 120.0, 13)),
                                failure=Failure(stuck=STUCK))  # fmt: skip


@pytest.fixture(scope="session")
def stuck_loop(gtm, stuck_regulator):
    return closed_loop(gtm, stuck_regulator)
