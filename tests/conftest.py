"""Shared fixtures: reference data (skip, or fail under UPSETLAB_REQUIRE_REFDATA=1), models."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import settings

from upsetlab.reference import require_refdata

# CI runs the property tests on a fixed example sequence (HYPOTHESIS_PROFILE=ci, set by .ci/run)
# so that a run is reproducible; locally they draw new examples each time to keep finding cases.
settings.register_profile("ci", derandomize=True, database=None, print_blob=True)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "default"))


@pytest.fixture
def refdata() -> Path:
    """The reference-data folder; skips if absent (fails if UPSETLAB_REQUIRE_REFDATA=1)."""
    return require_refdata()


@pytest.fixture(scope="session")
def f16_tables():
    """Compiled Stevens & Lewis F-16 (``f16-tables``)."""
    require_refdata()
    from upsetlab.catalog import load_model

    return load_model("f16-tables")


@pytest.fixture(scope="session")
def gtm_tables():
    """Compiled GTM DesignSim table model (``gtm-tables``)."""
    require_refdata()
    from upsetlab.catalog import load_model

    return load_model("gtm-tables")
