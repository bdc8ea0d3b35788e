"""Exact serialization of result objects: a JSON tree for the structure, one blob for the arrays.

:func:`encode` walks a value (mappings, lists, tuples, scalars, NumPy arrays and scalars,
complex numbers, pandas DataFrames, and the dataclasses registered in
:mod:`upsetlab.store.registry`) and returns ``(tree, blob)``:

* ``tree`` is plain JSON data. Every float is written with ``repr`` (which reads back to the
  same double), non-finite floats as ``{"$f": "nan" | "inf" | "-inf"}``; tuples, NumPy scalars
  (``{"$n": dtype, "v": value}``: exact for bool, integer, float and complex dtypes up to
  float64/complex128; others go to the blob as ``$np``), complex numbers, dicts with non-string
  keys (or keys starting with ``$``) and registered objects carry a tag (``$t``, ``$n``,
  ``$c``, ``$d``, ``$obj``) so they come back as the same types.
* Lists of at least :data:`PACK_MIN` plain floats, of equal rows of floats, or of 64-bit ints
  (curve points, PSE curves) go into the blob as one array (``{"$l": "a5"}``) and come back as
  the same lists of Python numbers: no JSON list of floats.
* ``blob`` holds every array and table: arrays in NumPy's ``.npy`` format (dtype, byte order,
  shape and memory order exactly as they were; never pickled), DataFrames column by column
  (NumPy-dtype columns as arrays, object columns value by value, extension-dtype columns such
  as strings or categories as one-column Parquet tables checked to read back equal), all in
  one ``.npz`` container, compressed with Zstandard (level 3: a few ms per MB, where the
  deflate of ``np.savez_compressed`` takes ~50x longer for the same size on float data):
  the blob is ``b"ULZ1"``, the container's length (8 bytes, little-endian) and the zstd frame.
  A plain ``.npz`` (starts with ``PK``) is read too. The tree points at them (``{"$a": "a3"}``,
  ``{"$df": {...}}``). No array is ever written as a JSON list of numbers.

:func:`decode` reverses it: arrays come back bit for bit (NaN payloads, signed zeros and
dtypes included).
"""

from __future__ import annotations

import dataclasses
import hashlib
import io
import json
import math
import zipfile
from typing import Any

import numpy as np

from upsetlab.errors import InputError

#: Format tag of a blob (stored with it, so a future format can be read beside this one).
BLOB_FORMAT = "npz+zstd-1"
_MAGIC = b"ULZ1"
_LEVEL = 3


class _Packer:
    def __init__(self) -> None:
        self.arrays: dict[str, np.ndarray] = {}

    def add(self, prefix: str, arr: np.ndarray) -> str:
        key = f"{prefix}{len(self.arrays)}"
        self.arrays[key] = arr
        return key


def _is_object_array(a: np.ndarray) -> bool:
    return a.dtype.hasobject


def _encode(x: Any, pk: _Packer, where: str, types: Any) -> Any:
    if x is None or isinstance(x, bool | str):
        return x
    if isinstance(x, np.ndarray):
        if _is_object_array(x):
            return {"$oa": list(x.shape),
                    "v": [_encode(v, pk, f"{where}[]", types)
                          for v in x.ravel().tolist()]}  # fmt: skip
        return {"$a": pk.add("a", x)}
    if isinstance(x, np.generic):
        if (
            x.dtype.kind in "biufc"
            and x.dtype.itemsize <= 16
            and x.dtype.kind + str(x.dtype.itemsize) not in ("f16", "c32")
        ):  # exact as a Python number (not long double)
            return {"$n": x.dtype.str, "v": _encode(x.item(), pk, where, types)}
        # other NumPy scalars: exact through a 0-d array in the blob (keeps dtype and bits)
        return {"$np": pk.add("a", np.asarray(x))}
    if isinstance(x, int):
        return int(x)
    if isinstance(x, float):
        if math.isfinite(x):
            return float(x)
        return {"$f": "nan" if math.isnan(x) else ("inf" if x > 0 else "-inf")}
    if isinstance(x, complex):
        return {"$c": [_encode(x.real, pk, where, types), _encode(x.imag, pk, where, types)]}
    if isinstance(x, tuple):
        return {"$t": [_encode(v, pk, f"{where}[{i}]", types) for i, v in enumerate(x)]}
    if isinstance(x, list):
        packed = _pack_list(x)
        if packed is not None:  # a long list of floats (or of float rows, or ints): the blob
            return {"$l": pk.add("a", packed)}
        return [_encode(v, pk, f"{where}[{i}]", types) for i, v in enumerate(x)]
    if isinstance(x, dict):
        if all(isinstance(k, str) and not k.startswith("$") for k in x):
            return {k: _encode(v, pk, f"{where}.{k}", types) for k, v in x.items()}
        return {"$d": [[_encode(k, pk, where, types), _encode(v, pk, f"{where}[{k!r}]", types)]
                       for k, v in x.items()]}  # fmt: skip
    if type(x).__name__ == "DataFrame" and type(x).__module__.startswith("pandas"):
        return {"$df": _encode_frame(x, pk, where, types)}
    entry = types.get(type(x))
    if entry is not None:
        fields = entry.encode_fields(x)
        return {"$obj": entry.name,
                "f": {k: _encode(v, pk, f"{where}.{k}", types)
                      for k, v in fields.items()}}  # fmt: skip
    raise InputError(
        f"store: {where or 'value'} is a {type(x).__module__}.{type(x).__qualname__}, which the "
        "store cannot save (register its type in upsetlab.store.registry)"
    )


#: Lists at least this long of plain floats, of equal float rows or of ints go into the blob.
PACK_MIN = 8


def _pack_list(x: list) -> np.ndarray | None:
    """``x`` as an array whose ``tolist()`` is ``x`` again (exactly), or None."""
    if len(x) < PACK_MIN:
        return None
    t0 = type(x[0])
    if t0 is float and all(type(v) is float for v in x):
        return np.array(x, dtype=np.float64)
    if t0 is int and all(type(v) is int for v in x):
        if all(-(2**63) <= v < 2**63 for v in x):
            return np.array(x, dtype=np.int64)
        return None
    if t0 is list and x[0]:
        n = len(x[0])
        if all(type(r) is list and len(r) == n and all(type(v) is float for v in r) for r in x):
            return np.array(x, dtype=np.float64)
    return None


def _decode(t: Any, arrays: Any, types: dict[str, Any]) -> Any:
    if t is None or isinstance(t, bool | str | int | float):
        return t
    if isinstance(t, list):
        return [_decode(v, arrays, types) for v in t]
    if len(t) == 1 or "$obj" in t or "$oa" in t or "$n" in t:
        if "$n" in t and len(t) == 2:
            return np.dtype(t["$n"]).type(_decode(t["v"], arrays, types))
        if "$a" in t:
            return arrays[t["$a"]]
        if "$np" in t:
            return arrays[t["$np"]][()]
        if "$l" in t:
            return arrays[t["$l"]].tolist()
        if "$f" in t:
            return float(t["$f"])
        if "$c" in t:
            re, im = (_decode(v, arrays, types) for v in t["$c"])
            return complex(re, im)
        if "$t" in t:
            return tuple(_decode(v, arrays, types) for v in t["$t"])
        if "$d" in t:
            return {_decode(k, arrays, types): _decode(v, arrays, types) for k, v in t["$d"]}
        if "$df" in t:
            return _decode_frame(t["$df"], arrays, types)
        if "$oa" in t:
            out = np.empty(len(t["v"]), dtype=object)
            out[:] = [_decode(v, arrays, types) for v in t["v"]]
            return out.reshape(t["$oa"])
        if "$obj" in t:
            entry = types.get(t["$obj"])
            if entry is None:
                raise InputError(f"store: object type {t['$obj']!r} is not registered here")
            return entry.decode_fields({k: _decode(v, arrays, types) for k, v in t["f"].items()})
    return {k: _decode(v, arrays, types) for k, v in t.items()}


def _encode_column(col: Any, pk: _Packer, where: str, types: Any) -> dict[str, Any]:
    """One column (or an index) exactly: NumPy dtypes as arrays, object columns value by value,
    extension dtypes (strings, categories, nullable integers) as a one-column Parquet table,
    checked to read back equal (else value by value with the dtype's name)."""
    import pandas as pd

    name = _encode(col.name, pk, where, types)
    if isinstance(col.dtype, np.dtype) and col.dtype != object:
        return {"name": name, "a": pk.add("a", col.to_numpy())}
    if col.dtype == object:
        return {"name": name, "v": _encode(col.tolist(), pk, where, types)}
    raw = _parquet(pd.DataFrame({"c": col.reset_index(drop=True)}), where)
    back = _from_parquet(raw)["c"]
    if back.dtype == col.dtype and back.equals(col.reset_index(drop=True)):
        return {"name": name, "pq": pk.add("t", raw)}
    return {"name": name, "dtype": str(col.dtype), "v": _encode(col.tolist(), pk, where, types)}


def _decode_column(c: dict[str, Any], arrays: Any, types: Any) -> Any:
    import pandas as pd

    name = _decode(c["name"], arrays, types)
    if "a" in c:
        return pd.Series(arrays[c["a"]], name=name, copy=False)
    if "pq" in c:
        return _from_parquet(arrays[c["pq"]])["c"].rename(name)
    values = _decode(c["v"], arrays, types)
    if "dtype" in c:
        return pd.Series(values, dtype=c["dtype"], name=name)
    out = pd.Series(np.empty(len(values), dtype=object), name=name)
    out[:] = values
    return out


def _encode_frame(df: Any, pk: _Packer, where: str, types: Any) -> dict[str, Any]:
    import pandas as pd

    idx = df.index
    if isinstance(idx, pd.RangeIndex):
        index: dict[str, Any] = {"range": [idx.start, idx.stop, idx.step],
                                 "name": _encode(idx.name, pk, where, types)}  # fmt: skip
    elif isinstance(idx, pd.MultiIndex):
        raise InputError(f"store: table {where or 'value'} has a MultiIndex (reset it first)")
    else:
        index = _encode_column(idx.to_series(), pk, f"{where}.index", types)
    cols = [_encode_column(df.iloc[:, i], pk, f"{where}[{k!r}]", types)
            for i, k in enumerate(df.columns)]  # fmt: skip
    return {"columns": cols, "index": index,
            "attrs": _encode(dict(df.attrs), pk, f"{where}.attrs", types)}  # fmt: skip


def _decode_frame(t: dict[str, Any], arrays: Any, types: Any) -> Any:
    import pandas as pd

    cols = [_decode_column(c, arrays, types) for c in t["columns"]]
    ix = t["index"]
    if "range" in ix:
        index = pd.RangeIndex(*ix["range"], name=_decode(ix["name"], arrays, types))
    else:
        ser = _decode_column(ix, arrays, types)
        index = pd.Index(ser, name=ser.name)
    n = len(index)
    df = pd.DataFrame({i: c.reset_index(drop=True) for i, c in enumerate(cols)},
                      index=pd.RangeIndex(n))  # fmt: skip
    df.columns = pd.Index([c.name for c in cols], tupleize_cols=False)
    df.index = index
    df.attrs.update(_decode(t["attrs"], arrays, types))
    return df


def _parquet(df: Any, where: str) -> np.ndarray:
    import pyarrow as pa
    import pyarrow.parquet as pq

    try:
        table = pa.Table.from_pandas(df, preserve_index=False)
    except (pa.ArrowInvalid, pa.ArrowTypeError, TypeError) as exc:
        raise InputError(
            f"store: table {where or 'value'} cannot be written as Parquet: {exc}"
        ) from None
    buf = io.BytesIO()
    pq.write_table(table, buf, compression="none")  # the blob is compressed as a whole
    return np.frombuffer(buf.getvalue(), dtype=np.uint8)


def _from_parquet(raw: np.ndarray) -> Any:
    import pyarrow.parquet as pq

    return pq.read_table(io.BytesIO(raw.tobytes())).to_pandas()


def encode(value: Any, types: Any) -> tuple[Any, bytes | None]:
    """``(tree, blob)`` of ``value`` (``blob`` is None when there are no arrays)."""
    pk = _Packer()
    tree = _encode(value, pk, "", types)
    if not pk.arrays:
        return tree, None
    buf = io.BytesIO()
    # np.savez never pickles with allow_pickle=False; object arrays are in the tree instead
    np.savez(buf, allow_pickle=False, **pk.arrays)
    raw = buf.getvalue()
    return tree, _MAGIC + len(raw).to_bytes(8, "little") + _zstd().compress(raw, asbytes=True)


def _zstd():
    import pyarrow as pa

    return pa.Codec("zstd", compression_level=_LEVEL)


def container(blob: bytes) -> bytes:
    """The ``.npz`` bytes inside a blob."""
    if blob[:4] == _MAGIC:
        size = int.from_bytes(blob[4:12], "little")
        return _zstd().decompress(blob[12:], decompressed_size=size, asbytes=True)
    return blob


def decode(tree: Any, blob: bytes | None, types: dict[str, Any]) -> Any:
    """The value :func:`encode` wrote."""
    if blob is None:
        return _decode(tree, {}, types)
    with np.load(io.BytesIO(container(blob)), allow_pickle=False) as z:
        arrays = {k: z[k] for k in z.files}
    return _decode(tree, arrays, types)


def blob_ok(blob: bytes) -> bool:
    """Whether ``blob`` is a readable container (zip CRCs checked)."""
    try:
        with zipfile.ZipFile(io.BytesIO(container(blob))) as z:
            return z.testzip() is None
    except (zipfile.BadZipFile, OSError, ValueError):
        return False


def digest(data: bytes) -> str:
    """Content address of a blob: SHA-256, hex."""
    return hashlib.sha256(data).hexdigest()


def canonical_json(data: Any) -> str:
    """JSON with sorted keys and no spaces (stable text for hashing)."""
    return json.dumps(data, sort_keys=True, separators=(",", ":"), allow_nan=False)


def dataclass_fields(obj: Any, drop: tuple[str, ...] = ()) -> dict[str, Any]:
    """The fields of a dataclass instance (without ``drop``)."""
    return {f.name: getattr(obj, f.name) for f in dataclasses.fields(obj) if f.name not in drop}


def dataclass_from(cls: type, values: dict[str, Any]) -> Any:
    """An instance of dataclass ``cls`` with exactly these field values.

    The fields are set directly (no ``__init__``: it may validate or normalise, and the stored
    values are already what the object held); fields not given take their defaults.
    """
    obj = cls.__new__(cls)
    for f in dataclasses.fields(cls):
        if f.name in values:
            v = values[f.name]
        elif f.default is not dataclasses.MISSING:
            v = f.default
        elif f.default_factory is not dataclasses.MISSING:
            v = f.default_factory()
        else:
            v = None
        object.__setattr__(obj, f.name, v)
    return obj
