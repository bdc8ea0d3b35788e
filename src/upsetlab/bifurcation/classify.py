"""Diagnosis of static (control) bifurcations of regulators: the paper's Theorems 2.2 and 2.3.

At an equilibrium of ``xdot = f(x, u, mu)``, ``z = h(x, mu)`` with as many controls as
regulated variables, the equilibrium is a static bifurcation point only if the Jacobian

    J = [[A, B], [C, 0]]

is singular (Theorem 2.2). Theorem 2.3 names the ways it can be: (1) a transmission zero at the
origin, (2) an uncontrollable mode with zero eigenvalue, (3) an unobservable mode with zero
eigenvalue, (4) insufficient independent controls, (5) redundant regulated variables.

The null vectors of ``J`` tell them apart. A right null vector ``[x; u]`` has ``A x + B u = 0``
and ``C x = 0``; a left null vector ``[v; w]`` has ``v' A + w' C = 0`` and ``v' B = 0``:

* ``x = 0`` (so ``B u = 0``): the controls are not independent (4);
* ``v = 0`` (so ``w' C = 0``): the regulated variables are redundant (5);
* ``u = 0`` (so ``A x = 0``, ``C x = 0``): a zero-eigenvalue mode the outputs do not see (3);
* ``w = 0`` (so ``v' A = 0``, ``v' B = 0``): a zero-eigenvalue mode the controls cannot move (2);
* otherwise: a transmission zero at the origin (1) - the set points cannot be followed
  smoothly through this point in the direction ``x, u`` although every piece is controllable
  and observable. This label is given only when it is proved: every rank test (``B``, ``C``,
  PBH controllability and observability at 0) passes by a clear margin (``PROOF_MARGIN`` times
  the tolerance) and the transfer matrix has full normal rank (checked at a generic complex
  ``s``), so that 0 is an invariant zero that is neither an input- nor an output-decoupling
  zero, i.e. a transmission zero. When a test falls in between, the diagnosis is
  ``"unclassified"`` with the numbers.

Each condition is also checked by its own rank test (PBH at ``lambda = 0``, ranks of ``B`` and
``C``), on a scaled system so that feet per second and radians compare fairly.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from upsetlab.errors import InputError

KINDS = (
    "transmission-zero-at-origin",
    "uncontrollable-zero-mode",
    "unobservable-zero-mode",
    "insufficient-independent-controls",
    "redundant-regulated-variables",
    "unclassified",
)

#: A rank test counts as clearly passed (full rank) above ``PROOF_MARGIN * tol``; between
#: ``tol`` and that the diagnosis does not name a cause ("unclassified").
PROOF_MARGIN = 100.0

_WORDS = {
    "transmission-zero-at-origin": (
        "a transmission zero at the origin: the remaining controls can no longer move the "
        "regulated variables independently in one direction, although every mode is "
        "controllable and observable; past this point the set points cannot be followed "
        "with smooth control (change the regulated set or the parameter direction)"
    ),
    "uncontrollable-zero-mode": (
        "an uncontrollable mode with zero eigenvalue: a steady drift of the states that no "
        "combination of the free controls can influence"
    ),
    "unobservable-zero-mode": (
        "an unobservable mode with zero eigenvalue: a steady drift of the states that none of "
        "the regulated variables sees, so the equilibrium is not fixed by the set points"
    ),
    "insufficient-independent-controls": (
        "insufficient independent controls: a combination of the free controls has no effect "
        "on the state derivatives (free another effector or fix one of these)"
    ),
    "redundant-regulated-variables": (
        "redundant regulated variables: a combination of the regulated variables is fixed by "
        "the others (regulate a different variable instead)"
    ),
    "unclassified": (
        "unclassified: J is singular but no rank test names the cause with a clear margin, "
        "so none of Theorem 2.3's cases is proved"
    ),
}


def _named(vector: np.ndarray, names: Sequence[str], k: int = 4, floor: float = 0.05):
    """The largest components of a unit vector, by name (those above ``floor`` of the max)."""
    if vector.size == 0:
        return {}
    mag = np.abs(vector)
    top = float(mag.max())
    if top == 0.0:
        return {}
    order = np.argsort(-mag)[:k]
    return {names[i]: float(vector[i]) for i in order if mag[i] >= floor * top}


def _sv(m: np.ndarray) -> np.ndarray:
    if m.size == 0:
        return np.zeros(0)
    return np.linalg.svd(m, compute_uv=False)


@dataclass
class ControlBifurcationDiagnosis:
    """Which of Theorem 2.3's degeneracies hold at a point, and the numbers that show it.

    Attributes
    ----------
    singular
        Whether ``J`` is (numerically) singular: smallest singular value of the scaled ``J``
        at most ``tol`` times its largest.
    kinds
        The degeneracies that hold (names from :data:`KINDS`), the most specific first.
    sigma_J
        Singular values of the scaled ``J`` (descending).
    tests
        Per test, the smallest relevant singular value relative to the matrix norm:
        ``rank_B``, ``rank_C``, ``pbh_controllability`` (``[A B]``), ``pbh_observability``
        (``[A; C]``), ``A`` (a zero eigenvalue).
    right_null, left_null
        Null vectors of ``J`` split into named parts (states, controls; states, outputs),
        in unscaled coordinates, each normalised to unit length.
    """

    singular: bool
    kinds: list[str]
    sigma_J: np.ndarray
    tests: dict[str, float]
    right_null: dict[str, dict[str, float]]
    left_null: dict[str, dict[str, float]]
    tol: float
    explanation: list[str] = field(default_factory=list)

    @property
    def primary(self) -> str | None:
        return self.kinds[0] if self.kinds else None

    def summary(self) -> str:
        """One paragraph in words an engineer can act on."""
        if not self.singular:
            return (
                f"J is regular (smallest relative singular value "
                f"{self.sigma_J[-1] / self.sigma_J[0]:.2e}): not a static bifurcation point"
            )
        return "; ".join(self.explanation)

    def to_dict(self) -> dict[str, Any]:
        return {
            "singular": self.singular,
            "kinds": list(self.kinds),
            "primary": self.primary,
            "sigma_J": self.sigma_J.tolist(),
            "tests": dict(self.tests),
            "right_null": self.right_null,
            "left_null": self.left_null,
            "tol": self.tol,
            "summary": self.summary(),
        }


def diagnose(
    A,
    B,
    C,
    D=None,
    *,
    state_names: Sequence[str] | None = None,
    control_names: Sequence[str] | None = None,
    output_names: Sequence[str] | None = None,
    state_scale=None,
    control_scale=None,
    output_scale=None,
    tol: float = 1e-7,
) -> ControlBifurcationDiagnosis:
    """Diagnose the static bifurcation of ``J = [[A, B], [C, 0]]`` (paper, Theorem 2.3).

    Parameters
    ----------
    A, B, C, D
        Linearization at the point (``n x n``, ``n x p``, ``r x n``, ``r x p``; ``p = r``).
        ``D`` (default 0) enters ``J = [[A, B], [C, D]]`` when regulated variables depend on
        the controls directly; the control and output rank tests then use ``[B; D]`` and
        ``[C, D]``.
    state_names, control_names, output_names
        Names used in the null vectors and the explanation.
    state_scale, control_scale, output_scale
        Typical magnitudes (e.g. 100 ft/s for speeds, 0.1 rad for angles, 10 lbf for thrust):
        ranks are decided on ``diag(1/sz) [[A, B], [C, 0]] diag(sx, su)`` scaled rows/columns
        so unit choices do not decide them. Default 1.
    tol
        Relative singular-value threshold for rank decisions.

    Returns
    -------
    ControlBifurcationDiagnosis
    """
    A = np.atleast_2d(np.asarray(A, dtype=float))
    B = np.asarray(B, dtype=float).reshape(A.shape[0], -1)
    C = np.asarray(C, dtype=float).reshape(-1, A.shape[0])
    n, p, r = A.shape[0], B.shape[1], C.shape[0]
    D = np.zeros((r, p)) if D is None else np.asarray(D, dtype=float).reshape(r, p)
    if A.shape != (n, n):
        raise InputError(f"A: shape {A.shape} is not square")
    if p != r:
        raise InputError(
            f"controls and regulated variables: {p} free controls but {r} regulated variables "
            "(Theorem 2.3 assumes as many of each)"
        )
    sn = list(state_names or [f"x{i}" for i in range(n)])
    cn = list(control_names or [f"u{i}" for i in range(p)])
    on = list(output_names or [f"z{i}" for i in range(r)])
    sx = np.ones(n) if state_scale is None else np.asarray(state_scale, dtype=float)
    su = np.ones(p) if control_scale is None else np.asarray(control_scale, dtype=float)
    sz = np.ones(r) if output_scale is None else np.asarray(output_scale, dtype=float)
    # rows of f scale like x / time: scale them by the state scales too
    As = A * sx[None, :] / sx[:, None]
    Bs = B * su[None, :] / sx[:, None]
    Cs = C * sx[None, :] / sz[:, None]
    Ds = D * su[None, :] / sz[:, None]
    J = np.block([[As, Bs], [Cs, Ds]])
    U, s, Vt = np.linalg.svd(J)
    norm = max(float(s[0]), 1e-300)
    singular = bool(s[-1] <= tol * norm)

    def rel_min(m: np.ndarray, need: int) -> float:
        sv = _sv(m)
        if need == 0:
            return 1.0
        if sv.size < need:
            return 0.0
        return float(sv[need - 1] / max(float(np.linalg.norm(m, 2)), 1e-300))

    tests = {
        "J": float(s[-1] / norm),
        "rank_B": rel_min(np.vstack([Bs, Ds]), p),
        "rank_C": rel_min(np.hstack([Cs, Ds]), r),
        "pbh_controllability": rel_min(np.hstack([As, Bs]), n),
        "pbh_observability": rel_min(np.vstack([As, Cs]), n),
        "A": rel_min(As, n),
    }
    kinds: list[str] = []
    right: dict[str, dict[str, float]] = {}
    left: dict[str, dict[str, float]] = {}
    explanation: list[str] = []
    if singular:
        if tests["rank_B"] <= tol:
            kinds.append("insufficient-independent-controls")
        if tests["rank_C"] <= tol:
            kinds.append("redundant-regulated-variables")
        if tests["A"] <= tol and tests["pbh_controllability"] <= tol:
            kinds.append("uncontrollable-zero-mode")
        if tests["A"] <= tol and tests["pbh_observability"] <= tol:
            kinds.append("unobservable-zero-mode")
        if not kinds:
            clear = all(
                tests[k] > PROOF_MARGIN * tol
                for k in ("rank_B", "rank_C", "pbh_controllability", "pbh_observability")
            )
            # normal rank: the transfer matrix G(s) = C (sI - A)^-1 B + D at a generic complex s
            # of the size of the spectrum (full rank there unless it is rank deficient for all s)
            rho = max(1.0, float(np.max(np.abs(np.linalg.eigvals(As)))))
            s_gen = (0.3719 + 0.9283j) * rho
            G = Cs @ np.linalg.solve(s_gen * np.eye(n) - As, Bs.astype(complex)) + Ds
            sv_g = np.linalg.svd(G, compute_uv=False)
            tests["normal_rank"] = float(sv_g[-1] / max(float(sv_g[0]), 1e-300))
            if clear and tests["normal_rank"] > PROOF_MARGIN * tol:
                kinds.append("transmission-zero-at-origin")
            else:
                kinds.append("unclassified")
        # null vectors back in physical units
        rv = Vt[-1] * np.r_[sx, su]
        lv = U[:, -1] / np.r_[sx, sz]
        rv = rv / max(np.linalg.norm(rv), 1e-300)
        lv = lv / max(np.linalg.norm(lv), 1e-300)
        right = {"states": _named(rv[:n], sn), "controls": _named(rv[n:], cn)}
        left = {"states": _named(lv[:n], sn), "outputs": _named(lv[n:], on)}
        for kind in kinds:
            text = _WORDS[kind]
            if kind == "insufficient-independent-controls":
                _, _, vb = np.linalg.svd(np.vstack([Bs, Ds]))
                text += f" [controls involved: {_fmt(_named(vb[-1] * su, cn))}]"
            elif kind == "redundant-regulated-variables":
                ub, _, _ = np.linalg.svd(np.hstack([Cs, Ds]))
                text += f" [regulated variables involved: {_fmt(_named(ub[:, -1] / sz, on))}]"
            elif kind == "uncontrollable-zero-mode":
                text += f" [mode (left vector): {_fmt(left['states'])}]"
            elif kind == "unobservable-zero-mode":
                text += f" [mode: {_fmt(right['states'])}]"
            elif kind == "unclassified":
                text += " [tests (relative smallest singular values): " + ", ".join(
                    f"{k} {v:.2e}" for k, v in tests.items()
                )
                text += f"; tol {tol:g}, margin {PROOF_MARGIN:g}]"
            else:
                text += (
                    f" [zero direction: states {_fmt(right['states'])}; controls "
                    f"{_fmt(right['controls'])}; outputs that lose independence "
                    f"{_fmt(left['outputs'])}]"
                )
            explanation.append(text)
    return ControlBifurcationDiagnosis(
        singular=singular,
        kinds=kinds,
        sigma_J=s,
        tests=tests,
        right_null=right,
        left_null=left,
        tol=tol,
        explanation=explanation,
    )


def _fmt(d: dict[str, float]) -> str:
    return ", ".join(f"{k} {v:+.3g}" for k, v in d.items()) or "-"
