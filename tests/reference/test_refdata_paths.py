"""Locating the reference data and the skip-or-fail helper."""

from __future__ import annotations

import pytest

from upsetlab.errors import ReferenceDataError
from upsetlab.reference import refdata_available, refdata_dir, require_refdata


def test_env_var_missing_folder_is_named(monkeypatch, tmp_path):
    missing = tmp_path / "nowhere"
    monkeypatch.setenv("UPSETLAB_REFDATA", str(missing))
    with pytest.raises(ReferenceDataError, match="nowhere"):
        refdata_dir()
    assert refdata_available() is False


def test_env_var_points_to_folder(monkeypatch, tmp_path):
    monkeypatch.setenv("UPSETLAB_REFDATA", str(tmp_path))
    assert refdata_dir() == tmp_path
    assert refdata_available() is True


def test_require_refdata_skips_or_fails(monkeypatch, tmp_path):
    monkeypatch.setenv("UPSETLAB_REFDATA", str(tmp_path / "nowhere"))
    monkeypatch.delenv("UPSETLAB_REQUIRE_REFDATA", raising=False)
    with pytest.raises(pytest.skip.Exception, match="nowhere"):
        require_refdata()
    monkeypatch.setenv("UPSETLAB_REQUIRE_REFDATA", "1")
    with pytest.raises(pytest.fail.Exception, match="nowhere"):
        require_refdata()


def test_require_refdata_missing_file(monkeypatch, tmp_path):
    monkeypatch.setenv("UPSETLAB_REFDATA", str(tmp_path))
    monkeypatch.delenv("UPSETLAB_REQUIRE_REFDATA", raising=False)
    with pytest.raises(pytest.skip.Exception, match="gtm_t2"):
        require_refdata("gtm_t2", "T2_polynomial_aerodatabase.mat")


def test_default_location_is_found(refdata):
    assert (refdata / "f16_stevens_lewis").is_dir()
