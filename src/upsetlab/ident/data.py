"""Data handling for identification: tables to scattered points, CSV loading, cleaning.

Every identification routine accepts either a :class:`pandas.DataFrame` or a mapping
``name -> 1-D array``; :func:`prepare_data` turns that into clean float arrays, dropping rows with
missing values (with a warning that says how many) and raising
:class:`~upsetlab.errors.InputError` for anything that would otherwise give a silently wrong
model (unknown names, a target that is entirely missing, ragged columns, negative weights).
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from upsetlab.errors import InputError, UpsetlabWarning

DataLike = pd.DataFrame | Mapping[str, Any]


def table_to_data(
    breakpoints: Mapping[str, Sequence[float] | np.ndarray],
    values: np.ndarray | Sequence,
    name: str = "value",
) -> pd.DataFrame:
    """All points of a gridded table as a DataFrame (one row per grid point).

    Parameters
    ----------
    breakpoints
        ``{input: breakpoints}`` in axis order; ``values`` has shape
        ``tuple(len(b) for b in breakpoints.values())`` (first index along the first input).
    values
        Table values.
    name
        Column name of the values.

    Returns
    -------
    pandas.DataFrame
        Columns ``[*breakpoints, name]``, ``prod(shape)`` rows, C order (last axis fastest).
    """
    names = list(breakpoints)
    if not names:
        raise InputError("breakpoints: no axes given (expected {input: breakpoints, ...})")
    if name in names:
        raise InputError(f"name: {name!r} is also an axis name (choose another column name)")
    axes = [np.asarray(breakpoints[n], dtype=float).ravel() for n in names]
    vals = np.asarray(values, dtype=float)
    shape = tuple(len(a) for a in axes)
    if vals.shape != shape:
        raise InputError(
            f"values: shape {list(vals.shape)} does not match the breakpoints "
            f"(expected {list(shape)} for axes {names})"
        )
    grids = np.meshgrid(*axes, indexing="ij")
    cols = {n: g.ravel() for n, g in zip(names, grids, strict=True)}
    cols[name] = vals.ravel()
    return pd.DataFrame(cols)


def load_data(path: str | Path, **read_csv_kwargs: Any) -> pd.DataFrame:
    """Read scattered data from a CSV file (header row with the column names).

    Parameters
    ----------
    path
        The CSV file, read through :func:`upsetlab.model.inputs.read_text`: a regular UTF-8
        file of at most ``MAX_DATA_BYTES`` (a device, a FIFO or a huge file is refused before
        reading).
    **read_csv_kwargs
        Passed to :func:`pandas.read_csv` (which refuses unknown ones).

    Raises
    ------
    InputError
        The file cannot be read or is not CSV (one line naming the path).
    """
    import io

    from upsetlab.errors import SpecFileError
    from upsetlab.model.inputs import MAX_DATA_BYTES, read_text

    p = Path(path)
    try:
        text = read_text(p, what="data file", max_bytes=MAX_DATA_BYTES)
    except SpecFileError as exc:
        raise InputError(str(exc)) from None
    if not text.strip():
        raise InputError(f"data file: {str(p)!r} is empty (expected a CSV file with a header row)")
    if not read_csv_kwargs:  # the default format: one header row, commas
        _check_csv_shape(text, p)
    try:
        df = pd.read_csv(io.StringIO(text), **read_csv_kwargs)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, ValueError) as exc:
        first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise InputError(f"data file: {str(p)!r} cannot be read as CSV ({first})") from None
    df.columns = [str(c).strip() for c in df.columns]
    return df


def _check_csv_shape(text: str, path: Path) -> None:
    """Unique header names and the same number of fields on every row (pandas would rename a
    repeated column and take extra fields as an index without a word)."""
    import csv
    import io

    rows = csv.reader(io.StringIO(text))
    header = [h.strip() for h in next(rows, [])]
    for i, h in enumerate(header):
        if h in header[:i]:
            raise InputError(f"data file: {str(path)!r} column {h!r} appears twice in the header "
                             "(expected unique column names)")  # fmt: skip
    for line, row in enumerate(rows, start=2):
        if row and len(row) != len(header):
            raise InputError(f"data file: {str(path)!r} line {line} has {len(row)} fields "
                             f"(expected {len(header)}, as in the header)")  # fmt: skip


@dataclass(frozen=True)
class CleanData:
    """Finite float arrays ready for identification."""

    x: dict[str, np.ndarray]
    z: np.ndarray
    weights: np.ndarray | None
    target_name: str
    n_dropped: int


def _column(data: DataLike, name: str, what: str) -> np.ndarray:
    cols = list(data.columns) if isinstance(data, pd.DataFrame) else list(data)
    if name not in cols:
        raise InputError(
            f"{what}: unknown column {name!r} (available columns: {', '.join(map(str, cols))})"
        )
    try:
        col = np.asarray(data[name], dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{what}: column {name!r} is not numeric") from None
    if col.ndim != 1:
        raise InputError(f"{what}: column {name!r} has shape {list(col.shape)} (expected 1-D)")
    return col


def prepare_data(
    data: DataLike,
    target: str | Sequence[float] | np.ndarray,
    inputs: Sequence[str],
    weights: str | Sequence[float] | np.ndarray | None = None,
) -> CleanData:
    """Validate and clean identification data.

    Rows where the target, any input or the weight is NaN or infinite are dropped with an
    :class:`~upsetlab.errors.UpsetlabWarning` (a ``UserWarning``) giving the count.

    Parameters
    ----------
    data
        Columns by name (a mapping of arrays or a DataFrame).
    target
        Column name of the identified quantity, or its values.
    inputs
        Input column names.
    weights
        Column name or values of non-negative weights (default: none).

    Raises
    ------
    InputError
        Unknown input/target name (the message lists the available columns), ragged columns,
        a target with no finite value, negative weights, or no usable row.
    """
    if not isinstance(data, pd.DataFrame | Mapping):
        raise InputError(
            f"data: {type(data).__name__} is not supported (expected a pandas DataFrame or a "
            "mapping name -> 1-D array)"
        )
    if isinstance(inputs, str):
        inputs = [inputs]
    inputs = list(inputs)
    if not inputs:
        raise InputError("inputs: empty (expected at least one input name)")
    if len(set(inputs)) != len(inputs):
        raise InputError(f"inputs: {inputs} repeats a name")
    x = {n: _column(data, n, "inputs") for n in inputs}
    if isinstance(target, str):
        if target in inputs:
            raise InputError(f"target: {target!r} is also an input")
        z = _column(data, target, "target")
        tname = target
    else:
        z = np.asarray(target, dtype=float).ravel()
        tname = "z"
    w = None
    if weights is not None:
        w = (
            _column(data, weights, "weights")
            if isinstance(weights, str)
            else np.asarray(weights, dtype=float).ravel()
        )
    n = len(z)
    for name, col in [*x.items(), ("target", z), *([("weights", w)] if w is not None else [])]:
        if len(col) != n:
            raise InputError(
                f"{name}: {len(col)} values but the target {tname!r} has {n} "
                "(expected equal lengths)"
            )
    if n == 0:
        raise InputError("data: no rows")
    if not np.isfinite(z).any():
        raise InputError(f"target {tname!r}: no finite value (all {n} rows are NaN or infinite)")
    ok = np.isfinite(z)
    for col in x.values():
        ok &= np.isfinite(col)
    if w is not None:
        ok &= np.isfinite(w)
        if (w[np.isfinite(w)] < 0).any():
            raise InputError("weights: negative values (expected weights >= 0)")
    dropped = int(n - ok.sum())
    if dropped:
        bad = [nm for nm, col in [*x.items(), (tname, z)] if not np.isfinite(col).all()]
        warnings.warn(
            f"dropped {dropped} of {n} rows with NaN or infinite values (in {', '.join(bad)})",
            UpsetlabWarning,
            stacklevel=3,
        )
        if not ok.any():
            raise InputError("data: no row has finite values of the target and all inputs")
        x = {k: v[ok] for k, v in x.items()}
        z = z[ok]
        w = None if w is None else w[ok]
    if w is not None:
        if not (w > 0).any():
            raise InputError("weights: all zero (expected some positive weight)")
        w = w / w.mean()
    return CleanData(x=x, z=z, weights=w, target_name=tname, n_dropped=dropped)


__all__ = ["CleanData", "DataLike", "load_data", "prepare_data", "table_to_data"]
