"""Benchmark: MOF identification on 1e5 points with >= 200 candidates, against scikit-learn.

Run ``python benchmarks/identification.py`` (``--n`` and ``--seed`` to change the data). It
prints one table row per method: N, candidates, wall time, true terms found (of the true
count), false terms. scikit-learn (OrthogonalMatchingPursuit with a PSE stopping rule and
LassoLarsIC) is optional: without it those rows are skipped with a note.

MOF times are the best of ``--repeat`` runs (default 3) and include building the candidate
matrix; scikit-learn times are single runs including the same matrix construction.

The data: five inputs alpha, beta, de, da, dr (degrees) uniform in their boxes, a known
polynomial of 20 terms among the 233 candidates of max orders (5, 4, 3, 3, 3) and total order
5, plus Gaussian noise of 2 % of the rms response.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

from upsetlab.ident import candidate_terms, mof
from upsetlab.ident.mof import _monomial_matrix

INPUTS = ["alpha", "beta", "de", "da", "dr"]
MAX_ORDER = {"alpha": 5, "beta": 4, "de": 3, "da": 3, "dr": 3}
MAX_TOTAL = 5
BOX = {"alpha": (-10, 40), "beta": (-20, 20), "de": (-25, 25), "da": (-20, 20), "dr": (-30, 30)}
# coefficients in the inputs normalized by their max |x|
TRUE_NORMALIZED = {
    (): -0.3,
    (("alpha", 1),): 2.0,
    (("alpha", 2),): -1.5,
    (("alpha", 3),): 0.8,
    (("alpha", 4),): -0.6,
    (("beta", 1),): 0.4,
    (("beta", 2),): -0.5,
    (("de", 1),): -0.9,
    (("de", 2),): 0.3,
    (("da", 1),): 0.5,
    (("dr", 1),): -0.4,
    (("alpha", 1), ("de", 1)): 0.6,
    (("alpha", 2), ("de", 1)): -0.5,
    (("beta", 1), ("de", 1)): 0.35,
    (("alpha", 1), ("beta", 2)): 0.5,
    (("alpha", 2), ("beta", 2)): -0.4,
    (("alpha", 1), ("da", 1)): 0.45,
    (("beta", 1), ("dr", 1)): 0.3,
    (("alpha", 3), ("de", 1)): 0.4,
    (("da", 1), ("dr", 1)): 0.35,
}


def make_data(n: int, seed: int):
    rng = np.random.default_rng(seed)
    x = {k: rng.uniform(lo, hi, n) for k, (lo, hi) in BOX.items()}
    scale = {k: max(abs(lo), abs(hi)) for k, (lo, hi) in BOX.items()}
    true = {t: c / math.prod(scale[k] ** e for k, e in t) for t, c in TRUE_NORMALIZED.items()}
    y = np.zeros(n)
    for t, c in true.items():
        col = np.full(n, c)
        for k, e in t:
            col *= x[k] ** e
        y += col
    rms = math.sqrt(float(np.mean(y**2)))
    z = y + 0.02 * rms * rng.standard_normal(n)
    return x, z, true, (0.02 * rms) ** 2


def score(terms, true) -> tuple[int, int]:
    found = {tuple(sorted(t.items())) for t in terms}
    return len(found & set(true)), len(found - set(true))


REPEAT = 3


def run_mof(x, z, true, **kw):
    """Best of REPEAT wall times (the machine may be shared), and the model's score."""
    best = math.inf
    for _ in range(REPEAT):
        t0 = time.perf_counter()
        res = mof(x, z, INPUTS, MAX_ORDER, MAX_TOTAL, keep_basis=False, **kw)
        best = min(best, time.perf_counter() - t0)
    return best, *score(res.terms, true)


def run_sklearn(x, z, true, n_cand):
    try:
        from sklearn.linear_model import LassoLarsIC, orthogonal_mp
    except ImportError:
        return None
    cands = candidate_terms(INPUTS, MAX_ORDER, MAX_TOTAL)[1:]  # constant -> intercept
    n = len(z)
    t0 = time.perf_counter()
    a = _monomial_matrix(x, cands, n)
    t_build = time.perf_counter() - t0
    rows = []
    # OMP on centered, unit-norm columns with a PSE stopping rule (same sigma_max^2 as MOF)
    t0 = time.perf_counter()
    mean = a.mean(axis=0)
    a -= mean
    nrm = np.linalg.norm(a, axis=0)
    a /= nrm
    zc = z - z.mean()
    kmax = 60
    path = orthogonal_mp(a, zc, n_nonzero_coefs=kmax, return_path=True)
    s2max = float(zc @ zc) / n
    pse = []
    for j in range(path.shape[1]):
        r = zc - a @ path[:, j]
        pse.append(float(r @ r) / n + s2max * (j + 2) / n)  # + 1 for the intercept
    j = int(np.argmin(pse))
    sel = np.flatnonzero(path[:, j])
    dt = time.perf_counter() - t0 + t_build
    rows.append(("sklearn OMP + PSE", dt, *score([{}] + [cands[i] for i in sel], true)))
    # LassoLarsIC (BIC) on the same standardized matrix
    t0 = time.perf_counter()
    model = LassoLarsIC(criterion="bic", fit_intercept=False, max_iter=500).fit(a, zc)
    sel = np.flatnonzero(model.coef_)
    dt = time.perf_counter() - t0 + t_build
    rows.append(("sklearn LassoLarsIC (BIC)", dt, *score([{}] + [cands[i] for i in sel], true)))
    return rows


def main(argv=None) -> list[tuple]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=100_000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--repeat", type=int, default=3, help="MOF timings: best of this many")
    ap.add_argument(
        "--build",
        action="store_true",
        help="also time scripts/build_models.py (both shipped models, minutes)",
    )
    args = ap.parse_args(argv)
    if args.build:
        build_times()
    global REPEAT
    REPEAT = max(1, args.repeat)
    x, z, true, nv = make_data(args.n, args.seed)
    n_cand = len(candidate_terms(INPUTS, MAX_ORDER, MAX_TOTAL))
    rows = [
        (
            "MOF classic = SIDPAC offit (default sigma_max^2)",
            *run_mof(x, z, true, method="classic"),
        ),
        (
            "MOF classic = SIDPAC offit (noise variance given)",
            *run_mof(x, z, true, method="classic", noise_variance=nv),
        ),
        ("MOF classic-refit (default sigma_max^2)", *run_mof(x, z, true, method="classic-refit")),
        (
            "MOF classic-refit (noise variance given)",
            *run_mof(x, z, true, method="classic-refit", noise_variance=nv),
        ),
        ("MOF forward (default sigma_max^2)", *run_mof(x, z, true, method="forward")),
        (
            "MOF forward (noise variance given)",
            *run_mof(x, z, true, method="forward", noise_variance=nv),
        ),
    ]
    sk = run_sklearn(x, z, true, n_cand)
    note = ""
    if sk is None:
        note = "scikit-learn is not installed: OMP and LassoLarsIC rows skipped"
    else:
        rows.extend(sk)
    print(f"| method | N | candidates | time [s] | true terms found (of {len(true)}) | false |")
    print("|---|---|---|---|---|---|")
    for name, dt, found, false in rows:
        print(f"| {name} | {args.n} | {n_cand} | {dt:.2f} | {found} | {false} |")
    if note:
        print(note)
    return rows


def build_times() -> dict[str, float]:
    """Wall time of scripts/build_models.py for each shipped model (into a temporary folder,
    the shipped files are not touched), printed as a table."""
    import subprocess
    import sys
    import tempfile
    from pathlib import Path

    script = Path(__file__).resolve().parents[1] / "scripts" / "build_models.py"
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name in ("gtm", "f16"):
            t = time.perf_counter()
            subprocess.run([sys.executable, str(script), name, "--out", tmp], check=True,
                           capture_output=True)  # fmt: skip
            out[name] = time.perf_counter() - t
    print("| shipped model | build time [s] |")
    print("|---|---|")
    for name, dt in out.items():
        print(f"| {name} | {dt:.0f} |")
    return out


if __name__ == "__main__":
    main()
