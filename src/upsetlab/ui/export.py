"""Stored results as files, made in memory: JSON, CSV, MATLAB .mat, PNG; and comparisons.

No NiceGUI here (the results page calls these; tests check them on their own). Nothing is
written on the server's disk.
"""

from __future__ import annotations

import io
import json
import math
import re
from typing import Any

import numpy as np

from upsetlab.results import jsonable

#: Scalar leaves shown when comparing two results (more are summarised).
MAX_LEAVES = 2000


def result_data(obj: Any) -> Any:
    """The result's plain data (``to_dict()``, a DataFrame's records, or the object)."""
    import pandas as pd

    if isinstance(obj, pd.DataFrame):
        return {"columns": list(map(str, obj.columns)), "data": obj.to_dict(orient="list")}
    if hasattr(obj, "to_dict"):
        return obj.to_dict()
    return obj


def to_json_bytes(obj: Any, record: Any) -> bytes:
    """``{"record": provenance, "result": data}`` as JSON (NaN as null)."""
    doc = {"record": record.to_dict() if record is not None else None, "result": result_data(obj)}
    return json.dumps(jsonable(doc, default=str), indent=1, allow_nan=False).encode()


def table_of(obj: Any) -> Any:
    """A DataFrame for the CSV: the result's own table, else its scalar leaves (name, value)."""
    import pandas as pd

    if isinstance(obj, pd.DataFrame):
        return obj
    if hasattr(obj, "to_dataframe"):
        try:
            df = obj.to_dataframe()
            if isinstance(df, pd.DataFrame):
                return df
        except Exception:  # noqa: BLE001 - fall back to the scalar leaves
            pass
    leaves = flat_scalars(result_data(obj))
    return pd.DataFrame({"name": list(leaves), "value": list(leaves.values())})


def to_csv_bytes(obj: Any) -> bytes:
    return table_of(obj).to_csv(index=False).encode()


def flat_scalars(data: Any, prefix: str = "", out: dict | None = None) -> dict[str, Any]:
    """Every scalar leaf (number, string, bool, None) of plain data by dotted path; lists of
    more than 16 items are summarised by their length."""
    out = {} if out is None else out
    if len(out) >= MAX_LEAVES:
        return out
    data = jsonable(data, default=str)
    if isinstance(data, dict):
        for k, v in data.items():
            flat_scalars(v, f"{prefix}.{k}" if prefix else str(k), out)
    elif isinstance(data, list) and _keyed(data):
        # records with a unique label or name (terms, special points): keyed by it, so two
        # results with the same items in another order compare item by item
        key = "label" if all("label" in v for v in data) else "name"
        for v in data:
            flat_scalars({k: x for k, x in v.items() if k != key}, f"{prefix}[{v[key]}]", out)
    elif isinstance(data, list):
        if len(data) > 16:
            out[f"{prefix}.length"] = len(data)
        else:
            for i, v in enumerate(data):
                flat_scalars(v, f"{prefix}[{i}]", out)
    else:
        out[prefix or "value"] = data
    return out


def _keyed(items: list) -> bool:
    if not items or len(items) > 200 or not all(isinstance(v, dict) for v in items):
        return False
    for key in ("label", "name"):
        labels = [v.get(key) for v in items]
        if all(isinstance(x, str) and x for x in labels) and len(set(labels)) == len(labels):
            return True
    return False


def compare(a: tuple[Any, Any], b: tuple[Any, Any]) -> list[dict[str, Any]]:
    """Rows ``{name, a, b, difference}`` over the inputs, options and scalar results of two
    (record, object) pairs: every name present in either, differing ones first."""
    fa = _flat_all(*a)
    fb = _flat_all(*b)
    rows = []
    for name in list(dict.fromkeys([*fa, *fb])):
        va, vb = fa.get(name), fb.get(name)
        diff = ""
        if _num(va) and _num(vb):
            d = float(vb) - float(va)
            diff = f"{d:.6g}"
        same = va == vb
        rows.append({"name": name, "a": _show(va), "b": _show(vb), "difference": diff,
                     "same": same})  # fmt: skip
    rows.sort(key=lambda r: r["same"])
    return rows


def _flat_all(record: Any, obj: Any) -> dict[str, Any]:
    out: dict[str, Any] = {}
    if record is not None:
        out["kind"] = record.kind
        out["model"] = record.model_name
        flat_scalars(record.inputs, "inputs", out)
        flat_scalars(record.options, "options", out)
    flat_scalars(result_data(obj), "result", out)
    return out


def _num(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)


def _show(v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, float):
        return f"{v:.10g}"
    return str(v)


# -- MATLAB --------------------------------------------------------------------------------------
def _mat_name(path: str, taken: set[str]) -> str:
    name = re.sub(r"[^A-Za-z0-9_]", "_", path).strip("_") or "value"
    if not name[0].isalpha():
        name = "v_" + name
    name = name[:60]
    base, i = name, 2
    while name in taken:
        name = f"{base[:56]}_{i}"
        i += 1
    taken.add(name)
    return name


def mat_arrays(data: Any) -> dict[str, Any]:
    """Numeric arrays and scalars of plain data, by MATLAB-safe names (paths with ``_``)."""
    out: dict[str, Any] = {}
    taken: set[str] = set()

    def walk(x: Any, path: str) -> None:
        if isinstance(x, dict):
            for k, v in x.items():
                walk(v, f"{path}_{k}" if path else str(k))
            return
        if isinstance(x, np.ndarray) and x.dtype.kind in "biufc":
            out[_mat_name(path, taken)] = x
            return
        if isinstance(x, list | tuple) and x and all(isinstance(v, dict) for v in x):
            # a list of records (terms, points): one column per key, e.g. terms_coefficient
            keys = list(dict.fromkeys(k for v in x for k in v))
            for k in keys:
                col = [v.get(k) for v in x]
                if all(isinstance(c, int | float) and not isinstance(c, bool) or c is None
                       for c in col):  # fmt: skip
                    out[_mat_name(f"{path}_{k}", taken)] = np.array(
                        [math.nan if c is None else float(c) for c in col]
                    )
                elif all(isinstance(c, str) for c in col):
                    out[_mat_name(f"{path}_{k}", taken)] = np.array(col, dtype=object)
                else:
                    for i, c in enumerate(col[:200]):
                        walk(c, f"{path}_{k}_{i}")
            return
        if isinstance(x, list | tuple) and x:
            try:
                arr = np.asarray(x, dtype=float)
            except (TypeError, ValueError):
                arr = None
            if arr is not None and arr.dtype.kind == "f":
                out[_mat_name(path, taken)] = arr
                return
            for i, v in enumerate(x[:200]):
                walk(v, f"{path}_{i}")
            return
        if isinstance(x, bool):
            out[_mat_name(path, taken)] = np.array(float(x))
        elif isinstance(x, int | float):
            out[_mat_name(path, taken)] = np.array(float(x))
        elif isinstance(x, str):
            out[_mat_name(path, taken)] = x

    walk(data, "")
    return out


def to_mat_bytes(obj: Any) -> bytes:
    """The result's numbers as a MATLAB v5 ``.mat`` (``scipy.io.savemat``; None/NaN as NaN)."""
    import pandas as pd
    from scipy.io import savemat

    if isinstance(obj, pd.DataFrame) or hasattr(obj, "to_dataframe"):
        try:
            df = obj if isinstance(obj, pd.DataFrame) else obj.to_dataframe()
            data = {str(c): df[c].to_numpy() for c in df.columns if df[c].dtype.kind in "biuf"}
        except Exception:  # noqa: BLE001
            data = None
    else:
        data = None
    if not data:
        data = jsonable(result_data(obj), default=str)
        data = _none_to_nan(data)
    arrays = mat_arrays(data)
    buf = io.BytesIO()
    savemat(buf, arrays or {"empty": np.zeros(0)}, long_field_names=True, do_compression=True,
            oned_as="column")  # fmt: skip
    return buf.getvalue()


def _none_to_nan(x: Any) -> Any:
    if isinstance(x, dict):
        return {k: _none_to_nan(v) for k, v in x.items()}
    if isinstance(x, list):
        return [_none_to_nan(v) for v in x]
    return math.nan if x is None else x


# -- PNG -----------------------------------------------------------------------------------------
def to_png_bytes(obj: Any, record: Any = None) -> bytes:
    """A figure of the result (matplotlib, Agg): time histories, a branch's diagram, an
    envelope, a table's numeric columns, or its scalar values."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    kind = getattr(record, "kind", "") if record is not None else ""
    fig = None
    try:
        if kind in ("simulation", "scenario_run") or (hasattr(obj, "time")
                                                       and hasattr(obj, "channels")):  # fmt: skip
            from upsetlab.viz.timehistory import plot_time_histories

            fig = plot_time_histories(obj)
        elif kind == "trim_branch":
            from upsetlab.viz.plots import plot_branch

            fig = plot_branch(obj)
        elif kind in ("mof", "mof_blended") and hasattr(obj, "pse_curve"):
            fig = _pse_figure(obj, plt)
        elif kind == "envelope":
            from upsetlab.viz.plots import plot_envelope

            fig = plot_envelope(obj)
        elif kind == "fidelity":
            fig = obj.coefficients.plot()  # an Axes: its figure is taken below
    except Exception:  # noqa: BLE001 - a generic figure instead
        fig = None
    if isinstance(fig, tuple):
        fig = fig[0]
    if fig is not None and not hasattr(fig, "savefig"):
        fig = getattr(fig, "figure", None)
    if fig is None:
        fig = _generic_figure(obj, kind, plt)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    plt.close(fig)
    return buf.getvalue()


def _pse_figure(res: Any, plt: Any) -> Any:
    """PSE and MSE against the number of orthogonal functions, the selected one marked."""
    pse, mse = np.asarray(res.pse_curve, float), np.asarray(res.mse_curve, float)
    k = np.arange(1, len(pse) + 1)
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.semilogy(k, pse, "o-", label="PSE")
    ax.semilogy(k, np.maximum(mse, 1e-300), ":", label="MSE")
    if res.n_functions:
        ax.semilogy([res.n_functions], [pse[res.n_functions - 1]], "*", ms=14, label="selected")
    ax.set_xlabel("orthogonal functions")
    ax.set_ylabel("error")
    ax.set_title(getattr(res, "message", "MOF"))
    ax.legend()
    fig.tight_layout()
    return fig


def _generic_figure(obj: Any, kind: str, plt: Any) -> Any:
    df = table_of(obj)
    numeric = [c for c in df.columns if df[c].dtype.kind in "biuf"]
    if len(df) > 1 and numeric and list(df.columns) != ["name", "value"]:
        fig, ax = plt.subplots(figsize=(8, 4.5))
        for c in numeric[:8]:
            ax.plot(df.index, df[c], label=str(c))
        ax.set_xlabel("row")
        ax.legend(fontsize=8)
        ax.set_title(kind or type(obj).__name__)
        fig.tight_layout()
        return fig
    leaves = [(k, v) for k, v in flat_scalars(result_data(obj)).items() if _num(v)][:30]
    fig, ax = plt.subplots(figsize=(8, max(2.0, 0.28 * len(leaves) + 1)))
    ax.axis("off")
    ax.set_title(kind or type(obj).__name__)
    if leaves:
        ax.table(cellText=[[k, f"{v:.6g}"] for k, v in leaves], colLabels=["value", ""],
                 loc="upper center", cellLoc="left")  # fmt: skip
    fig.tight_layout()
    return fig


__all__ = ["compare", "flat_scalars", "mat_arrays", "to_csv_bytes", "to_json_bytes",
           "to_mat_bytes", "to_png_bytes"]  # fmt: skip
