"""Identification for the wizard: an uploaded CSV parsed as data, MOF run as a job."""

from __future__ import annotations

import csv
import io
from typing import Any

from upsetlab.errors import InputError

#: MOF selection methods offered by the wizard (see upsetlab.ident.mof).
METHODS = ("classic-refit", "forward", "classic")


def parse_csv(data: bytes, limit: int, what: str = "upload") -> Any:
    """A numeric table from CSV bytes (header row, commas), checked; a pandas DataFrame.

    Parsed as data only: UTF-8 text, unique header names, the same number of fields on every
    row, every column numeric (NaN/inf rows are dropped later by the identification).

    Raises
    ------
    InputError
        Larger than ``limit`` bytes, not UTF-8, not CSV, or a column that is not numeric.
    """
    import numpy as np
    import pandas as pd

    if len(data) > limit:
        raise InputError(f"{what}: {len(data)} bytes is larger than the limit of {limit} bytes")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise InputError(f"{what}: not UTF-8 text (byte {exc.start})") from None
    if not text.strip():
        raise InputError(f"{what}: empty (expected CSV with a header row)")
    rows = csv.reader(io.StringIO(text))
    header = [h.strip() for h in next(rows, [])]
    for i, h in enumerate(header):
        if not h:
            raise InputError(f"{what}: header column {i + 1} has no name")
        if h in header[:i]:
            raise InputError(f"{what}: column {h!r} appears twice in the header")
    for line, row in enumerate(rows, start=2):
        if row and len(row) != len(header):
            raise InputError(f"{what}: line {line} has {len(row)} fields (expected "
                             f"{len(header)}, as in the header)")  # fmt: skip
    try:
        df = pd.read_csv(io.StringIO(text), dtype=str, keep_default_na=False)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, ValueError) as exc:
        raise InputError(f"{what}: cannot be read as CSV ({str(exc).splitlines()[0]})") from None
    df.columns = header
    out = {}
    for name in header:
        try:
            out[name] = np.array([float(v) for v in df[name]], dtype=float)
        except ValueError as exc:
            raise InputError(f"{what}: column {name!r} is not numeric ({exc})") from None
    if not len(df):
        raise InputError(f"{what}: no data rows")
    return pd.DataFrame(out)


def identify(progress, table: Any, target: str, inputs: list[str], max_order: dict[str, int],
             max_total_order: int | None, method: str) -> Any:  # fmt: skip
    """Job: MOF of ``target`` on ``inputs`` (returns the :class:`~upsetlab.ident.mof.MOFResult`)."""
    from upsetlab.ident import mof

    if method not in METHODS:
        raise InputError(f"method: {method!r} (expected one of {', '.join(METHODS)})")
    progress(None, f"identifying {target} from {len(table)} points")
    result = mof(table, target, inputs, max_order, max_total_order=max_total_order,
                 method=method, keep_basis=False)  # fmt: skip
    progress(1.0, result.message)
    return result
