"""Two-parameter continuation of folds and Hopf points, with cusp and Bogdanov-Takens points.

* fold curve: pseudo-arclength on (F, F_y v, c.v - 1) = 0 in Z = (y, mu, mu2, v);
  cusp where ``<p, F_yy(q, q)>`` (p, q unit left/right null vectors of F_y) changes sign,
  Bogdanov-Takens where ``<p, q>`` changes sign (double zero eigenvalue);
* Hopf curve: pseudo-arclength on (F, (A^2 + kappa I) v, c1.v - 1, c2.v) = 0 in
  Z = (y, mu, mu2, v, kappa) (kappa = omega^2), which stays regular through a
  Bogdanov-Takens point, where kappa changes sign (beyond it the curve is one of neutral
  saddles, kappa < 0).

Each codimension-two point is located by the Illinois secant method on its test function,
each trial point being a converged corrector solve of the extended system.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ..errors import InputError
from ..stability import count_unstable
from .branch import Branch, BranchStatus, SpecialPoint
from .core import make_weights
from .methods.arclength import arclength_core
from .newton import newton
from .options import ContinuationOptions
from .problem import ContinuationProblem
from .special import locate_on_curve, orient_complex

__all__ = ["continuation2"]


def continuation2(
    fun: Any,
    point: SpecialPoint,
    mu_range: tuple[float, float],
    mu2_range: tuple[float, float],
    *,
    args: Sequence[Any],
    mu2_index: int = 0,
    direction: int = 1,
    options: ContinuationOptions | Mapping[str, Any] | None = None,
    stability: Any = None,
) -> Branch:
    """Continue a fold or Hopf point in (mu, mu2), where mu2 is ``args[mu2_index]``.

    Parameters
    ----------
    fun : callable
        ``fun(y, mu, *args)`` as for :func:`continuation`.
    point : SpecialPoint
        A located ``"fold"`` or ``"hopf"`` point of a one-parameter branch computed with
        ``args`` (so that ``args[mu2_index]`` is its second parameter value).
    mu_range, mu2_range : (float, float)
        The run stops when the curve leaves the box.
    args : sequence
        Extra arguments of ``fun``; ``args[mu2_index]`` is the starting value of mu2.
    mu2_index : int
        Which of ``args`` is the second parameter.
    direction : {1, -1}
        Initial direction (sign of the mu2 component of the tangent).
    options : optional
        ContinuationOptions (ds, ds_max, tolerances, max_steps...).
    stability : None, int, callable or VectorField, optional
        The stability matrix, as for :func:`~upsetlab.continuation.continuation` (a Hopf
        curve continues the Hopf points of this matrix).

    Returns
    -------
    Branch
        With ``mu2`` set; ``extra["omega"]`` (Hopf curves: sqrt(kappa), NaN where kappa < 0),
        ``extra["kappa"]``; special points ``"cusp"`` and ``"bogdanov-takens"`` located on
        the curve.
    """
    import time

    t_start = time.perf_counter()
    if point.kind not in ("fold", "hopf"):
        raise InputError(f"point.kind={point.kind!r}: expected 'fold' or 'hopf'")
    opts = ContinuationOptions.from_any(options)
    opts.validate()
    lo, hi = (float(v) for v in mu_range)
    lo2, hi2 = (float(v) for v in mu2_range)
    problem = ContinuationProblem(
        fun, len(point.y), args=args, mu2_index=mu2_index, stability=stability
    )
    n, ns = problem.n, problem.ns
    mu2_0 = float(args[mu2_index])
    z0 = np.concatenate([point.y, [point.mu, mu2_0]])
    wz = make_weights(problem, z0, opts)
    kind = point.kind
    if kind == "fold":
        q = np.asarray(point.data.get("q"), dtype=float)
        q = q / np.linalg.norm(q)
        c = (q.copy(),)
        Z0 = np.concatenate([z0, q])
        wZ = np.concatenate([wz, np.ones(n)])
        name = "fold"
    else:
        qc = orient_complex(np.asarray(point.data["q"], dtype=complex))
        v = qc.real / np.linalg.norm(qc.real)
        w2 = qc.imag - (qc.imag @ v) * v
        w2 = w2 / np.linalg.norm(w2)
        c = (v / float(v @ v), w2)
        om = float(point.data["omega"])
        Z0 = np.concatenate([z0, v, [om * om]])
        wZ = np.concatenate([wz, np.ones(ns), [max(om * om, 1.0)]])
        name = "hopf2"

    def G(Z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return problem.sys_eval(name, Z, *c)

    res = newton(
        lambda Z: _square(G, Z, Z0, n + 1),
        Z0,
        scale=wZ,
        tol=opts.tol,
        ftol=opts.ftol,
        maxiter=opts.max_newton_iter_locate,
    )
    special: list[SpecialPoint] = []
    pts: list[np.ndarray] = []
    tests: list[np.ndarray] = []
    pprev: list[np.ndarray] = []

    def result(reason: str, status: int) -> Branch:
        Zs = np.array(pts) if pts else np.zeros((0, Z0.size))
        extra: dict[str, Any] = {"curve": kind}
        if kind == "hopf" and pts:
            kap = Zs[:, -1]
            extra["kappa"] = kap
            extra["omega"] = np.where(kap > 0, np.sqrt(np.abs(kap)), np.nan)
        eig = np.array([_eigs(problem, Zi[: n + 2]) for Zi in Zs]) if pts else np.zeros((0, ns))
        return Branch(
            mu=Zs[:, n].copy() if pts else np.zeros(0),
            y=Zs[:, :n].copy() if pts else np.zeros((0, n)),
            eigenvalues=eig,
            n_unstable=np.array([count_unstable(e)[0] if e.size else 0 for e in eig], dtype=int),
            ds=np.zeros(len(pts)),
            newton_iters=np.zeros(len(pts), dtype=int),
            special_points=special,
            stop_reason=reason,
            method=f"arclength ({kind} curve)",
            counts=problem.counts(),
            time=time.perf_counter() - t_start,
            status=int(status),
            mu2=Zs[:, n + 1].copy() if pts else None,
            extra=extra,
            problem=problem,
            options=opts,
        )

    if not res.converged:
        return result(
            f"singular start: {kind} system did not converge ({res.message})",
            BranchStatus.START_FAILED,
        )
    Z0 = res.x
    _, dG = G(Z0)
    _, _, Vt = np.linalg.svd(dG * wZ[None, :])
    t0 = Vt[-1] * wZ
    t0 = t0 / np.linalg.norm(t0 / wZ)
    if t0[n + 1] * direction < 0:
        t0 = -t0

    def test_values(Z: np.ndarray, dG: np.ndarray) -> np.ndarray:
        z = Z[: n + 2]
        if kind == "hopf":
            return np.array([Z[-1]])
        _, J = problem.FJ(z)
        Fy = J[:, :n]
        U, _, _ = np.linalg.svd(Fy)
        p = U[:, -1]
        if pprev and float(p @ pprev[-1]) < 0:
            p = -p
        pprev.append(p)
        qv = Z[n + 2 :] / np.linalg.norm(Z[n + 2 :])
        return np.array([float(p @ problem.B(z, qv, qv)), float(p @ qv)])

    labels = ["bogdanov-takens"] if kind == "hopf" else ["cusp", "bogdanov-takens"]

    def accept(Z, dG, t, det, ds, nit, Zp, tp):  # noqa: ANN001, ANN202
        tv = test_values(Z, dG)
        pts.append(Z.copy())
        tests.append(tv)
        if len(tests) >= 2:
            for k, lab in enumerate(labels):
                a, b = tests[-2][k], tests[-1][k]
                if a * b < 0:
                    saved = list(pprev)

                    def tf(X: np.ndarray, dg: np.ndarray, k: int = k, saved: list = saved) -> float:
                        pprev[:] = saved[:-1]
                        return float(test_values(X, dg)[k])

                    Zs, ok = locate_on_curve(G, Zp, tp, Z, a, b, tf, wZ, opts)
                    pprev[:] = saved
                    data: dict[str, Any] = {"test": tf(Zs, None)}
                    if kind == "hopf":
                        data["kappa"] = float(Zs[-1])
                    special.append(
                        SpecialPoint(
                            lab,
                            float(Zs[n]),
                            Zs[:n].copy(),
                            len(pts) - 2,
                            float(Zs[n + 1]),
                            ok,
                            data,
                        )
                    )
        return None

    def out_of_range(Zp, tp, Z):  # noqa: ANN001, ANN202
        if lo <= Z[n] <= hi and lo2 <= Z[n + 1] <= hi2:
            return None
        return (
            f"reached the parameter box boundary (mu={Z[n]:.10g}, mu2={Z[n + 1]:.10g})",
            BranchStatus.REACHED_END,
        )

    accept(Z0, dG, t0, 1.0, 0.0, res.nit, Z0, t0)
    reason, status = arclength_core(G, Z0, t0, dG, opts, wZ, accept, out_of_range)
    return result(reason, status)


def _square(G: Any, Z: np.ndarray, Zref: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
    """Extended system with Z[k] (the second parameter) fixed, to correct the start."""
    g, dg = G(Z)
    e = np.zeros(Z.size)
    e[k] = 1.0
    return np.concatenate([g, [Z[k] - Zref[k]]]), np.vstack([dg, e[None, :]])


def _eigs(problem: ContinuationProblem, z: np.ndarray) -> np.ndarray:
    _, J = problem.FJ(z)
    w = np.linalg.eigvals(problem.A(z, J))
    return w[np.argsort(-w.real, kind="stable")]
