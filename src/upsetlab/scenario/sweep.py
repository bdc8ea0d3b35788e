"""Batches and Monte Carlo sweeps of runs, in-process or on a Dask cluster.

A :class:`Sweep` says what varies: full-factorial ``grid`` axes and/or random ``sample``
distributions (``N`` draws), with one ``seed``. Its :meth:`Sweep.cases` table gives every case
its values and its own seed (spawned from the sweep's seed by :class:`numpy.random.SeedSequence`,
so a case's random inputs, e.g. its turbulence, do not depend on where or in which order it
runs). :func:`run_sweep` calls a case function ``fn(values, seed) -> {metric: value}`` on every
case, in this process or on Dask workers (``scheduler="local"`` starts a
``distributed.LocalCluster``; an address uses an existing cluster), and returns a
:class:`SweepResult`: one tidy row per case with the sweep's hash, the values, the seed, the
metrics, ``status`` and ``message`` (a case that raises is recorded, not fatal), written to
Parquet by :meth:`SweepResult.to_parquet`.

The case function must be picklable for Dask (a module-level function or an instance of a
module-level class); models it needs are best compiled once per worker process (e.g.
``functools.lru_cache`` on a loader).
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from upsetlab.errors import InputError

#: Random distributions a sweep can draw from, with their parameters.
DISTRIBUTIONS = {"uniform": ("low", "high"), "normal": ("mean", "std"), "choice": ("values",)}
MAX_CASES = 10_000_000


def _name(name: Any) -> str:
    if not (isinstance(name, str) and name and name.replace(".", "").replace("_", "").isalnum()):
        raise InputError(f"sweep variable {name!r} is not a name like failure.time or V")
    return name


@dataclass(frozen=True)
class Sweep:
    """What a sweep varies.

    Parameters
    ----------
    grid
        ``{name: values}``: every combination of the values (full factorial).
    sample
        ``{name: (distribution, *parameters)}`` with ``("uniform", low, high)``,
        ``("normal", mean, std)`` or ``("choice", [values...])``: drawn ``samples`` times.
    samples
        Number of random draws (with a grid: draws per grid node).
    seed
        Seed of the whole sweep.
    """

    grid: Mapping[str, Sequence[float]] = field(default_factory=dict)
    sample: Mapping[str, tuple] = field(default_factory=dict)
    samples: int = 0
    seed: int = 0

    def __post_init__(self) -> None:
        for k, vals in self.grid.items():
            _name(k)
            if isinstance(vals, str) or len(vals) == 0:
                raise InputError(f"grid {k}: {vals!r} is not a non-empty list of values")
        for k, d in self.sample.items():
            _name(k)
            if not (isinstance(d, tuple | list) and d and d[0] in DISTRIBUTIONS):
                raise InputError(f"sample {k}: {d!r} is not (distribution, parameters...) with a "
                                 f"distribution in {', '.join(DISTRIBUTIONS)}")  # fmt: skip
            if len(d) - 1 != len(DISTRIBUTIONS[d[0]]):
                raise InputError(f"sample {k}: {d[0]} takes {', '.join(DISTRIBUTIONS[d[0]])}")
            if d[0] == "uniform" and not d[1] < d[2]:
                raise InputError(f"sample {k}: uniform({d[1]}, {d[2]}) is empty (low < high)")
            if d[0] == "normal" and not d[2] > 0:
                raise InputError(f"sample {k}: normal std {d[2]!r} is not positive")
        if not (isinstance(self.samples, int) and self.samples >= 0):
            raise InputError(f"samples: {self.samples!r} is not a whole number >= 0")
        if self.sample and self.samples == 0:
            raise InputError("samples: give the number of random draws for the sampled variables")
        if set(self.grid) & set(self.sample):
            raise InputError(f"sweep: {sorted(set(self.grid) & set(self.sample))[0]!r} is both "
                             "a grid axis and a sampled variable")  # fmt: skip
        if self.size > MAX_CASES:
            raise InputError(f"sweep: {self.size} cases is more than {MAX_CASES}")

    @property
    def size(self) -> int:
        """Number of cases."""
        n = math.prod(len(v) for v in self.grid.values()) if self.grid else 1
        return n * (self.samples if self.sample else 1) if (self.grid or self.sample) else 0

    def to_dict(self) -> dict[str, Any]:
        """Plain data (what the sweep's hash is computed from)."""
        return {
            "grid": {k: [float(x) for x in v] for k, v in self.grid.items()},
            "sample": {k: [d[0], *(list(d[1]) if d[0] == "choice" else d[1:])]
                       for k, d in self.sample.items()},
            "samples": self.samples, "seed": self.seed,
        }  # fmt: skip

    def hash(self, extra: Mapping[str, Any] | None = None) -> str:
        """Content hash of the sweep (and of ``extra``, e.g. the scenario), 16 hex digits."""
        text = json.dumps({"sweep": self.to_dict(), "extra": extra or {}}, sort_keys=True,
                          default=str)  # fmt: skip
        return hashlib.sha256(text.encode()).hexdigest()[:16]

    def cases(self):
        """The cases as a DataFrame: ``case``, one column per variable, ``seed``."""
        import pandas as pd

        names = list(self.grid)
        nodes = list(itertools.product(*(self.grid[k] for k in names))) if names else [()]
        draws = self.samples if self.sample else 1
        # one stream draws the sampled values, another spawns the cases' own seeds
        values_ss, cases_ss = np.random.SeedSequence(self.seed).spawn(2)
        children = cases_ss.spawn(len(nodes) * draws)
        rng = np.random.default_rng(values_ss)
        cols: dict[str, list] = {k: [] for k in names + list(self.sample)}
        for node in nodes:
            for _ in range(draws):
                for k, v in zip(names, node, strict=True):
                    cols[k].append(v)
                for k, d in self.sample.items():
                    if d[0] == "uniform":
                        cols[k].append(float(rng.uniform(d[1], d[2])))
                    elif d[0] == "normal":
                        cols[k].append(float(rng.normal(d[1], d[2])))
                    else:
                        vals = list(d[1])
                        cols[k].append(vals[int(rng.integers(len(vals)))])
        seeds = [int(c.generate_state(1, dtype=np.uint32)[0]) for c in children]
        df = pd.DataFrame({"case": np.arange(len(seeds)), **cols, "seed": seeds})
        return df


def parse_vary(text: str) -> tuple[str, dict[str, Any]]:
    """Parse one ``--vary`` item into ``(kind, {name: ...})``.

    ``name=lo:hi:n`` (n evenly spaced values), ``name=a,b,c`` (listed values),
    ``name=uniform(lo,hi)`` and ``name=normal(mean,std)`` (sampled). Numbers only; nothing is
    evaluated.
    """
    if "=" not in text:
        raise InputError(f"--vary: {text!r} is not NAME=SPEC (e.g. failure.time=1:5:9)")
    name, spec = (s.strip() for s in text.split("=", 1))
    _name(name)

    def num(s: str) -> float:
        try:
            v = float(s)
        except ValueError:
            raise InputError(f"--vary {name}: {s!r} is not a number") from None
        if not math.isfinite(v):
            raise InputError(f"--vary {name}: {s!r} is not a finite number")
        return v

    for dist in ("uniform", "normal"):
        if spec.startswith(dist + "(") and spec.endswith(")"):
            args = [num(a) for a in spec[len(dist) + 1 : -1].split(",")]
            if len(args) != 2:
                raise InputError(f"--vary {name}: {dist}() takes two numbers")
            return "sample", {name: (dist, *args)}
    if ":" in spec:
        parts = spec.split(":")
        if len(parts) != 3:
            raise InputError(f"--vary {name}: {spec!r} is not lo:hi:n")
        lo, hi = num(parts[0]), num(parts[1])
        try:
            n = int(parts[2])
        except ValueError:
            raise InputError(f"--vary {name}: {parts[2]!r} is not a whole number") from None
        if not 1 <= n <= 100_000:
            raise InputError(f"--vary {name}: {n} values (expected 1 to 100000)")
        return "grid", {name: np.linspace(lo, hi, n).tolist()}
    return "grid", {name: [num(s) for s in spec.split(",")]}


@dataclass
class SweepResult:
    """One row per case: ``sweep``, ``case``, the varied values, ``seed``, the metrics,
    ``status`` (0 ran, 1 raised) and ``message``."""

    table: Any
    sweep: Sweep
    sweep_hash: str
    scheduler: str
    n_workers: int
    wall_seconds: float

    @property
    def success_rate(self) -> float:
        """Fraction of the cases that ran (status 0)."""
        return float((self.table["status"] == 0).mean()) if len(self.table) else 0.0

    def to_dataframe(self):
        """The table (a pandas DataFrame)."""
        return self.table

    def to_parquet(self, path) -> None:
        """Write the table to a Parquet file (pyarrow), with the sweep in its metadata."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        t = pa.Table.from_pandas(self.table, preserve_index=False)
        meta = dict(t.schema.metadata or {})
        meta[b"upsetlab.sweep"] = json.dumps(
            {"sweep": self.sweep.to_dict(), "hash": self.sweep_hash}).encode()  # fmt: skip
        pq.write_table(t.replace_schema_metadata(meta), path)

    def to_dict(self) -> dict[str, Any]:
        """Plain data."""
        from upsetlab.results import jsonable

        return jsonable({
            "sweep": self.sweep.to_dict(), "sweep_hash": self.sweep_hash,
            "scheduler": self.scheduler, "n_workers": self.n_workers,
            "wall_seconds": self.wall_seconds, "success_rate": self.success_rate,
            "rows": self.table.to_dict(orient="records"),
        })  # fmt: skip


def _run_cases(fn: Callable, rows: list[dict[str, Any]], names: list[str]) -> list[dict]:
    """Run a batch of cases (in a worker): each row gets its metrics, status and message."""
    out = []
    for row in rows:
        values = {k: row[k] for k in names}
        rec = dict(row)
        try:
            metrics = fn(values, int(row["seed"]))
            if not isinstance(metrics, Mapping):
                raise TypeError(f"the case function returned {type(metrics).__name__}, not a dict")
            rec.update(metrics)
            rec["status"], rec["message"] = 0, ""
        except Exception as exc:  # noqa: BLE001 - a failed case is a result of the sweep
            rec["status"], rec["message"] = 1, f"{type(exc).__name__}: {exc}"
        out.append(rec)
    return out


def run_sweep(
    fn: Callable[[dict[str, Any], int], Mapping[str, Any]],
    sweep: Sweep,
    *,
    scheduler: str | None = None,
    n_workers: int | None = None,
    batch_size: int | None = None,
    progress: Callable[[float], None] | None = None,
    extra_hash: Mapping[str, Any] | None = None,
    connect_timeout: float = 10.0,
) -> SweepResult:
    """Run ``fn(values, seed)`` on every case of ``sweep``.

    Parameters
    ----------
    fn
        Case function: the case's values by name and its seed -> metrics by name.
    sweep
        The cases.
    scheduler
        None or ``"serial"``: in this process; ``"local"``: a new ``distributed.LocalCluster``
        of ``n_workers`` single-threaded worker processes (closed at the end); any other
        string: the address of an existing Dask scheduler (``tcp://host:8786``).
    n_workers
        Workers of a local cluster (default: the CPU count).
    batch_size
        Cases per task (default: about four tasks per worker, so that each task amortizes
        its scheduling overhead and the load still balances).
    progress
        Called with the fraction of cases done.
    extra_hash
        Data that identifies what runs (e.g. the scenario): part of the sweep hash.
    connect_timeout
        Seconds to wait for an existing scheduler.

    Returns
    -------
    SweepResult
    """
    import os

    import pandas as pd

    if not callable(fn):
        raise InputError(f"fn: {fn!r} is not callable")
    cases = sweep.cases()
    names = [c for c in cases.columns if c not in ("case", "seed")]
    rows = cases.to_dict(orient="records")
    h = sweep.hash(extra_hash)
    t0 = time.perf_counter()
    mode = scheduler or "serial"
    if mode == "serial":
        workers = 1
        records: list[dict] = []
        step = max(1, len(rows) // 100)
        for i in range(0, len(rows), step):
            records += _run_cases(fn, rows[i : i + step], names)
            if progress:
                progress(len(records) / max(len(rows), 1))
    else:
        from distributed import Client, LocalCluster, as_completed

        cluster = None
        if mode == "local":
            workers = int(n_workers or os.cpu_count() or 1)
            if workers < 1:
                raise InputError(f"n_workers: {n_workers!r} is not a positive whole number")
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                   dashboard_address=None)  # fmt: skip
            client = Client(cluster)
        else:
            try:
                client = Client(mode, timeout=connect_timeout)
            except (OSError, ValueError, TypeError) as exc:  # unreachable, or not an address
                raise InputError(f"scheduler: cannot reach {mode!r} ({exc}; expected 'local' or "
                                 "a Dask address such as tcp://host:8786)") from None  # fmt: skip
            workers = max(1, len(client.scheduler_info().get("workers", {})))
        try:
            size = batch_size or max(1, math.ceil(len(rows) / (4 * workers)))
            batches = [rows[i : i + size] for i in range(0, len(rows), size)]
            futures = client.map(_run_cases, [fn] * len(batches), batches,
                                 [names] * len(batches), pure=False)  # fmt: skip
            records, done = [], 0
            for fut in as_completed(futures):
                part = fut.result()
                records += part
                done += len(part)
                if progress:
                    progress(done / max(len(rows), 1))
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    table = pd.DataFrame(records).sort_values("case", kind="stable").reset_index(drop=True)
    table.insert(0, "sweep", h)
    return SweepResult(table=table, sweep=sweep, sweep_hash=h, scheduler=mode,
                       n_workers=workers, wall_seconds=time.perf_counter() - t0)  # fmt: skip


__all__ = ["DISTRIBUTIONS", "Sweep", "SweepResult", "parse_vary", "run_sweep"]
