"""Fixtures of the reference-data tests: skip (or fail) when the data are absent."""

from __future__ import annotations

from pathlib import Path

import pytest

from upsetlab.reference import require_refdata


@pytest.fixture
def refdata() -> Path:
    """The reference-data folder; skips the test if absent (fails if UPSETLAB_REQUIRE_REFDATA=1)."""
    return require_refdata()
