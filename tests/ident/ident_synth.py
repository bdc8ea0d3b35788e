"""Shared synthetic data for the identification tests (a uniquely named module: several test
directories have a conftest.py, so ``from conftest import ...`` would be ambiguous)."""

from __future__ import annotations

import numpy as np

INPUTS = ["alpha", "beta", "de"]
MAX_ORDER = {"alpha": 6, "beta": 4, "de": 3}
MAX_TOTAL = 6  # 70 candidates
SCALE = {"alpha": 40.0, "beta": 20.0, "de": 25.0}
# 16 true terms, coefficients in the normalized inputs alpha/40, beta/20, de/25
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
    (("alpha", 1), ("de", 1)): 0.6,
    (("alpha", 2), ("de", 1)): -0.5,
    (("beta", 1), ("de", 1)): 0.35,
    (("alpha", 1), ("beta", 2)): 0.5,
    (("alpha", 2), ("beta", 2)): -0.4,
    (("beta", 2), ("de", 1)): 0.3,
    (("alpha", 3), ("de", 1)): 0.4,
}
TRUE = {t: c / np.prod([SCALE[n] ** e for n, e in t]) for t, c in TRUE_NORMALIZED.items()}


def evaluate_true(x: dict[str, np.ndarray]) -> np.ndarray:
    n = len(next(iter(x.values())))
    y = np.zeros(n)
    for t, c in TRUE.items():
        col = np.full(n, c)
        for name, e in t:
            col = col * x[name] ** e
        y += col
    return y


def make_data(n: int = 20_000, noise: float = 0.02, seed: int = 0) -> dict[str, np.ndarray]:
    """Uniform random points in alpha [-10, 40], beta [-20, 20], de [-25, 25] (degrees)."""
    rng = np.random.default_rng(seed)
    x = {
        "alpha": rng.uniform(-10.0, 40.0, n),
        "beta": rng.uniform(-20.0, 20.0, n),
        "de": rng.uniform(-25.0, 25.0, n),
    }
    y = evaluate_true(x)
    rms = float(np.sqrt(np.mean(y**2)))
    x["CZ"] = y + noise * rms * rng.standard_normal(n)
    x["_noise_var"] = np.full(n, (noise * rms) ** 2)
    return x


def key(term: dict[str, int]) -> tuple:
    return tuple(sorted(term.items()))
