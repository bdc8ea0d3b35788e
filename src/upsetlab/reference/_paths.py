"""Where the reference data live, and the skip-or-fail helper for tests."""

from __future__ import annotations

import os
from pathlib import Path

from upsetlab.errors import ReferenceDataError

ENV_DIR = "UPSETLAB_REFDATA"
ENV_REQUIRE = "UPSETLAB_REQUIRE_REFDATA"


def _candidates() -> list[Path]:
    """Folders looked at, in order, when ``UPSETLAB_REFDATA`` is not set."""
    here = Path(__file__).resolve()
    out: list[Path] = []
    # the repository root is the first parent holding pyproject.toml; data is its sibling
    for parent in here.parents:
        if (parent / "pyproject.toml").is_file():
            out.append(parent.parent / "shared" / "data")
            break
    out.append(Path.cwd().resolve().parent / "shared" / "data")
    return out


def refdata_dir() -> Path:
    """The reference-data folder.

    ``$UPSETLAB_REFDATA`` when set, else ``../shared/data`` next to the repository root
    (found by walking up from this file to the folder holding ``pyproject.toml``), else
    ``../shared/data`` relative to the working directory.

    Returns
    -------
    Path
        An existing directory.

    Raises
    ------
    ReferenceDataError
        Naming every path looked for when none exists.
    """
    env = os.environ.get(ENV_DIR)
    if env:
        path = Path(env).expanduser()
        if not path.is_dir():
            raise ReferenceDataError(
                f"{ENV_DIR}={env!r}: reference-data folder {path} does not exist "
                "(expected the folder holding f16_stevens_lewis/, gtm_t2/, nesc/)"
            )
        return path
    tried = _candidates()
    for path in tried:
        if path.is_dir():
            return path
    raise ReferenceDataError(
        "reference data not found: looked for "
        + ", ".join(str(p) for p in dict.fromkeys(tried))
        + f" (set {ENV_DIR} to the folder holding f16_stevens_lewis/, gtm_t2/, nesc/)"
    )


def refdata_available() -> bool:
    """True when :func:`refdata_dir` finds the reference-data folder."""
    try:
        refdata_dir()
    except ReferenceDataError:
        return False
    return True


def refdata_file(*parts: str) -> Path:
    """A file (or folder) under the reference-data folder.

    Raises
    ------
    ReferenceDataError
        When the folder or the file is missing (the message names the full path).
    """
    path = refdata_dir().joinpath(*parts)
    if not path.exists():
        raise ReferenceDataError(
            f"reference data file {path} does not exist "
            f"(expected under {refdata_dir()}; check the data set is complete)"
        )
    return path


def require_refdata(*parts: str) -> Path:
    """Skip the calling test when reference data is absent (fail if it is required).

    Parameters
    ----------
    *parts
        Optional path under the data folder that must exist too (e.g. ``"gtm_t2"``).

    Returns
    -------
    Path
        The data folder (or the file named by ``parts``).

    Notes
    -----
    With ``UPSETLAB_REQUIRE_REFDATA=1`` a missing folder fails the test instead of skipping
    it, so that CI with the data cannot silently pass by skipping.
    """
    import pytest

    try:
        return refdata_file(*parts) if parts else refdata_dir()
    except ReferenceDataError as exc:
        if os.environ.get(ENV_REQUIRE, "") == "1":
            pytest.fail(f"{exc} ({ENV_REQUIRE}=1)", pytrace=False)
        pytest.skip(str(exc))
