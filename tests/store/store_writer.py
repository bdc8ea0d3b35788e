"""Child process of the reliability tests (run as a script, not collected by pytest).

``python store_writer.py URL PROC N [--size POINTS] [--hang-on-last BYTES MARKER]`` saves N
synthetic branches whose arrays follow from (PROC, i), after waiting for the file named by
``WRITER_GO`` if set.
With ``--hang-on-last``, the last save is a large one that stops just before its commit (the
test kills the process there with SIGKILL).
"""

from __future__ import annotations

import os
import sys
import time

import numpy as np


def branch(proc: int, i: int, n: int = 50):
    from upsetlab.continuation.branch import Branch, SpecialPoint

    rng = np.random.default_rng([proc, i])
    y = rng.standard_normal((n, 3))
    sp = SpecialPoint("fold", float(y[3, 0]), y[3].copy(), 3, data={"a": float(y[4, 1])})
    return Branch(
        mu=rng.standard_normal(n), y=y, eigenvalues=rng.standard_normal((n, 2)) + 1j,
        n_unstable=rng.integers(0, 3, n), ds=rng.random(n), newton_iters=rng.integers(1, 5, n),
        special_points=[sp], stop_reason="reached end", status=0, method="synthetic",
        counts={"proc": proc, "i": i}, time=0.0,
    )  # fmt: skip


def main() -> None:
    from upsetlab.store import Store, api

    url, proc, n = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    go = os.environ.get("WRITER_GO")
    if go:
        while not os.path.exists(go):
            time.sleep(0.01)
    size = int(sys.argv[sys.argv.index("--size") + 1]) if "--size" in sys.argv else 50
    st = Store(url)
    for i in range(n):
        rid = st.save(branch(proc, i, size), tags=[f"p{proc}"], inputs={"proc": proc, "i": i})
        print(rid, flush=True)
    if "--hang-on-last" in sys.argv:
        k = sys.argv.index("--hang-on-last")
        size, marker = int(sys.argv[k + 1]), sys.argv[k + 2]
        big = branch(proc, n, n=size // (8 * 3))  # y alone is `size` bytes of random doubles

        def hang() -> None:
            with open(marker, "w") as f:
                f.write("in transaction")
            time.sleep(600)

        api._before_commit = hang
        st.save(big, tags=["big"])
    st.close()


if __name__ == "__main__":
    main()
