"""Benchmark of the store: save and load of a 2000-point trim branch and of a 1000-case sweep
table, on SQLite and PostgreSQL, against plain files written and read in the same run.

Run ``python benchmarks/store.py [POSTGRES_URL]`` (default ``UPSETLAB_TEST_POSTGRES_URL``;
without one the PostgreSQL rows are left out). Each time is the median of 7 runs. Peers:

* branch: the same arrays with ``np.savez`` (uncompressed) to a file and ``np.load`` of all
  of them (no metadata, no transaction, no provenance);
* table: ``DataFrame.to_parquet`` / ``pd.read_parquet`` of a file.

The store's save includes encoding, compression, hashing and one transaction (fsync on
SQLite); its load the query, the decompression and rebuilding the object.
"""

from __future__ import annotations

import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

N_BRANCH = 2000
N_CASES = 1000
REPEAT = 7


def synthetic_branch(n: int = N_BRANCH, seed: int = 0):
    """A TrimBranch of ``n`` points with the shapes of a real GTM branch (and its Branch)."""
    from upsetlab.bifurcation.trim_branch import BRANCH_OUTPUTS, TrimBranch, TrimSpecialPoint
    from upsetlab.continuation.branch import Branch

    rng = np.random.default_rng(seed)
    mu = np.linspace(100.0, 40.0, n)
    states = {k: rng.standard_normal(n) for k in ("phi", "theta", "psi", "p", "q", "r", "u", "v",
                                                    "w")}  # fmt: skip
    controls = {k: rng.standard_normal(n) for k in ("elevator", "aileron", "rudder", "throttle")}
    outputs = {k: rng.standard_normal(n) for k in BRANCH_OUTPUTS}
    eig = rng.standard_normal((n, 8)) + 1j * rng.standard_normal((n, 8))
    inner = Branch(
        mu=mu, y=rng.standard_normal((n, 12)), eigenvalues=eig, n_unstable=rng.integers(0, 3, n),
        ds=rng.random(n), newton_iters=rng.integers(1, 5, n), special_points=[],
        stop_reason="reached end", status=0, method="arclength", counts={"nfev": 9000},
        time=1.0,
    )  # fmt: skip
    sps = [TrimSpecialPoint("fold", float(mu[k]), {k2: float(v[k]) for k2, v in states.items()},
                            {k2: float(v[k]) for k2, v in controls.items()},
                            {k2: float(v[k]) for k2, v in outputs.items()}, False,
                            {"a": 0.1}, {"primary": "pbh", "kinds": ["pbh"]})
           for k in (500, 1500)]  # fmt: skip
    return TrimBranch(
        model="gtm", parameter="V", motion={"kind": "level"}, method="arclength", mu=mu,
        states=states, controls=controls, outputs=outputs, eigenvalues=eig,
        stable=rng.random(n) > 0.5, within_limits=rng.random(n) > 0.1, special_points=sps,
        stop_reason="reached end", free=("elevator", "aileron", "rudder", "throttle"),
        regulated=("V", "gamma", "psi_dot", "beta"), limits={"elevator": (-0.5, 0.5)},
        branch=inner, within_validity=rng.random(n) > 0.2,
    )  # fmt: skip


def sweep_table(n: int = N_CASES, seed: int = 1) -> pd.DataFrame:
    """A sweep result: one row per case, ids and 20 metric columns."""
    rng = np.random.default_rng(seed)
    cols: dict[str, object] = {
        "case": np.arange(n),
        "scenario": [f"case-{i:04d}" for i in range(n)],
    }
    for k in range(20):
        cols[f"metric_{k:02d}"] = rng.standard_normal(n)
    cols["recovered"] = rng.random(n) > 0.3
    return pd.DataFrame(cols)


def _median(fn) -> float:
    ts = []
    for _ in range(REPEAT):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return statistics.median(ts)


def _branch_arrays(br) -> dict[str, np.ndarray]:
    out = {"mu": br.mu, "eig": br.eigenvalues, "stable": br.stable, "lim": br.within_limits,
           "val": br.within_validity, "by": br.branch.y, "bmu": br.branch.mu,
           "beig": br.branch.eigenvalues, "bn": br.branch.n_unstable, "bds": br.branch.ds,
           "bit": br.branch.newton_iters}  # fmt: skip
    for d in (br.states, br.controls, br.outputs):
        out.update({f"c_{k}": v for k, v in d.items()})
    return out


def main(pg_url: str | None = None) -> list[dict]:
    from upsetlab.store import Store

    br, table = synthetic_branch(), sweep_table()
    tmp = Path(tempfile.mkdtemp(prefix="upsetlab-bench-"))
    rows: list[dict] = []

    # peers: plain files
    arrays = _branch_arrays(br)
    f = tmp / "branch.npz"
    peer_bs = _median(lambda: np.savez(f, **arrays))

    def npz_read():
        with np.load(f) as z:
            return {k: z[k] for k in z.files}

    peer_bl = _median(npz_read)
    p = tmp / "table.parquet"
    peer_ts = _median(lambda: table.to_parquet(p))
    peer_tl = _median(lambda: pd.read_parquet(p))
    rows += [
        {"case": f"branch {N_BRANCH} pts", "backend": "np.savez file (peer)", "save": peer_bs,
         "load": peer_bl, "bytes": f.stat().st_size},
        {"case": f"sweep {N_CASES} x 22", "backend": "Parquet file (peer)", "save": peer_ts,
         "load": peer_tl, "bytes": p.stat().st_size},
    ]  # fmt: skip

    backends = [("SQLite", f"sqlite:///{tmp / 'store.sqlite'}")]
    if pg_url:
        backends.append(("PostgreSQL", pg_url))
    for name, url in backends:
        with Store(url) as st:
            rid = st.save(br)  # warm up (imports, first transaction)
            st.load(rid)
            bs = _median(lambda st=st: st.save(br, tags=["bench"]))
            bl = _median(lambda st=st, rid=rid: st.load(rid))
            bsize = st.record(rid).blob_size
            tid = st.save(table)
            ts = _median(lambda st=st: st.save(table, tags=["bench"]))
            tl = _median(lambda st=st, tid=tid: st.load(tid))
            tsize = st.record(tid).blob_size
        rows += [
            {"case": f"branch {N_BRANCH} pts", "backend": name, "save": bs, "load": bl,
             "bytes": bsize, "peer": (peer_bs, peer_bl)},
            {"case": f"sweep {N_CASES} x 22", "backend": name, "save": ts, "load": tl,
             "bytes": tsize, "peer": (peer_ts, peer_tl)},
        ]  # fmt: skip
    _print(rows)
    return rows


def _print(rows: list[dict]) -> None:
    print(f"{'case':<20} {'backend':<22} {'save ms':>9} {'load ms':>9} {'bytes':>10} "
          f"{'save/peer':>10} {'load/peer':>10}")  # fmt: skip
    for r in rows:
        peer = r.get("peer")
        ratios = (f"{r['save'] / peer[0]:>10.2f} {r['load'] / peer[1]:>10.2f}" if peer
                  else f"{'1':>10} {'1':>10}")  # fmt: skip
        print(f"{r['case']:<20} {r['backend']:<22} {r['save'] * 1e3:>9.2f} "
              f"{r['load'] * 1e3:>9.2f} {r['bytes']:>10} {ratios}")  # fmt: skip


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.environ.get("UPSETLAB_TEST_POSTGRES_URL"))
