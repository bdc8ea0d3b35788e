"""Front functions: :func:`continuation` and :func:`switch_branch`."""

from __future__ import annotations

import math
import threading
from collections import OrderedDict
from collections.abc import Callable, Mapping, Sequence
from types import FunctionType
from typing import Any

import numpy as np

from ..errors import InputError
from ..stability import count_unstable
from .branch import Branch, BranchStatus, SpecialPoint
from .context import RunContext
from .core import Tracker, make_weights, null_tangent, rank_deficient, start_point, tangent
from .linalg import use_sparse
from .methods import run_arclength, run_kwatny_chang, run_natural, run_nrs
from .options import ContinuationOptions
from .problem import ContinuationProblem

__all__ = ["continuation", "switch_branch", "METHODS", "RunContext", "available_methods",
           "clear_problem_cache"]  # fmt: skip

#: The one-parameter methods by name: each is ``method(ctx: RunContext) -> Branch``.
METHODS: dict[str, Callable[[RunContext], Branch]] = {
    "natural": run_natural,
    "nrs": run_nrs,
    "kwatny-chang": run_kwatny_chang,
    "arclength": run_arclength,
}


def _method(name: str) -> Callable[[RunContext], Branch]:
    """The method called ``name``: built in, or an installed plug-in (InputError naming the
    known ones otherwise)."""
    if isinstance(name, str) and name in METHODS:
        return METHODS[name]
    plugin = _plugin_method(name) if isinstance(name, str) else None
    if plugin is None:
        raise InputError(f"method={name!r}: expected one of {available_methods()}")
    return plugin


# --- plug-in methods (entry-point group upsetlab.continuation_methods) ---------------------------
def available_methods() -> tuple[str, ...]:
    """The built-in methods and the installed plug-in methods (names only; none is loaded)."""
    from importlib import metadata

    eps = metadata.entry_points(group="upsetlab.continuation_methods")
    return tuple(METHODS) + tuple(sorted({ep.name for ep in eps} - set(METHODS)))


_PLUGIN_METHODS: dict[str, Any] = {}


def _plugin_method(name: str) -> Any:
    """``run(ctx) -> Branch`` of plug-in method ``name``, or None (one warning if it fails to
    load). ``ctx`` has the attributes ``problem, z0, t0, J0, options, wz, mu_range, tracker,
    direction`` (see docs/exchange.md, "Plug-ins")."""
    import warnings
    from importlib import metadata

    from ..errors import UpsetlabWarning

    if name in _PLUGIN_METHODS:
        return _PLUGIN_METHODS[name]
    fn = None
    for ep in metadata.entry_points(group="upsetlab.continuation_methods"):
        if ep.name == name and name not in METHODS:
            try:
                fn = ep.load()
                if not callable(fn):
                    raise TypeError(f"{ep.value} is not callable")
            except Exception as exc:  # noqa: BLE001 - a broken plug-in is one warning line
                msg = f"{type(exc).__name__}: {exc}".strip().splitlines()[0]
                warnings.warn(f"plug-in {name} failed to load: {msg}", UpsetlabWarning,
                              stacklevel=3)  # fmt: skip
                fn = None
            break
    _PLUGIN_METHODS[name] = fn
    return fn


# --- end plug-in methods ---------------------------------------------------------------------


def _check_range(mu_range: Any) -> tuple[float, float]:
    try:
        lo, hi = (float(v) for v in mu_range)
    except Exception as exc:  # noqa: BLE001
        raise InputError(f"mu_range={mu_range!r}: expected a pair (mu_min, mu_max)") from exc
    if not (math.isfinite(lo) and math.isfinite(hi)) or lo >= hi:
        raise InputError(f"mu_range={mu_range!r}: expected finite mu_min < mu_max")
    return lo, hi


def _prepare_options(
    options: ContinuationOptions | Mapping[str, Any] | None, mu_range: tuple[float, float]
) -> ContinuationOptions:
    opts = ContinuationOptions.from_any(options)
    opts.validate()
    if opts.dmu_adapt is None:
        opts.dmu_adapt = opts.dmu is None
    if opts.dmu is None:
        opts.dmu = (mu_range[1] - mu_range[0]) / 50.0
    if opts.dmu_min is None:
        opts.dmu_min = opts.dmu * 1e-3
    if opts.dmu_min > opts.dmu:
        raise InputError(f"options.dmu_min={opts.dmu_min!r}: expected dmu_min <= dmu ({opts.dmu})")
    return opts


def _check_stability_shape(stability: Any, y0: np.ndarray, mu0: float, args, n: int) -> None:
    """A stability callable returns a square k x k matrix, k <= n (checked numerically at the
    start guess; a callable that only takes CasADi symbols is checked by its traced size)."""
    try:
        A0 = np.asarray(stability(y0, mu0, *args), dtype=float)
    except Exception:  # noqa: BLE001 - symbolic-only callables: the traced size is checked
        return
    if A0.ndim != 2 or A0.shape[0] != A0.shape[1] or not 1 <= A0.shape[0] <= n:
        raise InputError(
            f"stability: the callable returns shape {list(A0.shape)} (expected a square k x k "
            f"matrix with 1 <= k <= n = {n})"
        )


def _extra_pars(problem: ContinuationProblem) -> list[float]:
    """Values of the extra free parameters (two-parameter problems)."""
    return [] if problem.m == 1 else [float(problem.args[problem.mu2_index])]


#: Problems built from plain functions, by (fun, n, args, stability, thread): a second
#: continuation of the same function reuses the traced and compiled problem (LRU, a few
#: entries).
_PROBLEMS: OrderedDict[Any, ContinuationProblem] = OrderedDict()
_PROBLEMS_MAX = 8


def clear_problem_cache() -> None:
    """Forget the problems kept for repeated continuations of the same function."""
    _PROBLEMS.clear()


def _problem(
    fun: Any, n: int, args: Sequence[Any], stability: Any, y0: np.ndarray, pars: np.ndarray
) -> ContinuationProblem:
    """The problem of ``fun``: built and checked against ``fun`` at the start (a cached one is
    reused only if its trace still agrees with ``fun`` there; else it is rebuilt)."""
    if isinstance(fun, ContinuationProblem):
        if fun.n == y0.size:
            fun.check_trace(y0, np.concatenate([pars, _extra_pars(fun)]))
        return fun
    key = None
    # only module-level functions: a closure or lambda made per call would never be hit
    # again and would keep its captured objects alive in the cache
    if isinstance(fun, FunctionType) and fun.__closure__ is None and fun.__name__ != "<lambda>":
        try:
            # per thread: a problem's compiled functions evaluate into shared buffers
            key = (fun, int(n), tuple(args), stability, threading.get_ident())
            hash(key)
        except TypeError:  # unhashable args (arrays) or stability: not cached
            key = None
    if key is not None and key in _PROBLEMS:
        problem = _PROBLEMS[key]
        if problem.traced and not problem.trace_differs(y0, pars):
            _PROBLEMS.move_to_end(key)
            return problem
        del _PROBLEMS[key]  # fun changed (it reads mutable state): build it again
    problem = ContinuationProblem(fun, n, args=args, stability=stability)
    if problem.n == y0.size:
        problem.check_trace(y0, pars)
    if key is not None and problem.traced:
        _PROBLEMS[key] = problem
        while len(_PROBLEMS) > _PROBLEMS_MAX:
            _PROBLEMS.popitem(last=False)
    return problem


def continuation(
    fun: Any,
    y0: Any,
    mu0: float,
    mu_range: tuple[float, float],
    *,
    method: str = "arclength",
    direction: int = 1,
    options: ContinuationOptions | Mapping[str, Any] | None = None,
    args: Sequence[Any] = (),
    stability: Any = None,
) -> Branch:
    """Continue the solutions of F(y, mu) = 0 in mu and locate its special points.

    Parameters
    ----------
    fun : callable, casadi.Function, (expr, y, mu) triple or ContinuationProblem
        ``fun(y, mu, *args)`` returning the n residuals, written with NumPy-style operations
        (it is traced with CasADi symbols for exact derivatives; if that fails a
        :class:`~upsetlab.continuation.problem.FiniteDifferenceWarning` is issued and finite
        differences are used).
    y0 : array_like, shape (n,)
        Starting guess; it is corrected by Newton at ``mu0`` first.
    mu0 : float
        Starting parameter value (inside ``mu_range``).
    mu_range : (float, float)
        The run stops when the branch leaves this interval.
    method : {"arclength", "kwatny-chang", "nrs", "natural"}
        ``"arclength"``: Keller pseudo-arclength with AUTO-like step control (default).
        ``"kwatny-chang"``: the method of the paper (cubic approximation, NRS near folds).
        ``"nrs"``: natural parameter with Newton-Raphson-Seydel passage of folds.
        ``"natural"``: Newton in mu; stops at the first fold.
    direction : {1, -1}
        Initial direction of the parameter.
    options : ContinuationOptions or dict, optional
        Step sizes, tolerances, limits, detection flags, events (see ContinuationOptions).
    args : tuple
        Extra arguments of ``fun``.
    stability : None, int or callable
        Stability matrix: dF/dy (None), its leading ``k x k`` block, or ``stability(y, mu,
        *args)`` returning A (control systems).

    Returns
    -------
    Branch
        Points, stability, special points (folds, Hopf and branch points, events, endpoints)
        and ``stop_reason``.  Never raises on a failing computation (singular start, NaN,
        Newton failure): the reason is in ``stop_reason`` and the points found are kept.

    Raises
    ------
    InputError
        On malformed arguments (unknown method, bad range, wrong shapes).
    """
    run = _method(method)
    if direction not in (1, -1):
        raise InputError(f"direction={direction!r}: expected 1 or -1")
    lo, hi = _check_range(mu_range)
    y0 = np.atleast_1d(np.asarray(y0, dtype=float)).ravel()
    if not np.all(np.isfinite(y0)):
        raise InputError(f"y0={y0!r}: expected finite values")
    mu0 = float(mu0)
    opts = _prepare_options(options, (lo, hi))
    problem = _problem(fun, y0.size, args, stability, y0, np.array([mu0]))
    if problem.n != y0.size:
        raise InputError(f"y0 has {y0.size} values, the problem has n={problem.n} unknowns")
    problem.set_sparse(use_sparse(problem.n, problem.jac_nnz, opts.linear_solver))
    if callable(stability):
        _check_stability_shape(stability, y0, mu0, args, problem.n)
    z_guess = np.concatenate([y0, [mu0]])
    wz = make_weights(problem, z_guess, opts)
    tracker = Tracker(
        problem,
        opts,
        wz,
        method,
        detect_folds=opts.detect_folds,
    )
    slack = 1e-12 * max(1.0, abs(lo), abs(hi))
    if not lo - slack <= mu0 <= hi + slack:
        return tracker.result(
            f"parameter out of range: mu0={mu0:.10g} not in mu_range [{lo:.10g}, {hi:.10g}]",
            BranchStatus.START_FAILED,
        )
    z0, msg, nit = start_point(problem, y0, mu0, opts)
    if z0 is None:
        return tracker.result(msg, BranchStatus.START_FAILED)
    if not lo - slack <= z0[problem.n] <= hi + slack:
        return tracker.result(
            f"parameter out of range: start corrected to mu={z0[problem.n]:.10g} outside mu_range",
            BranchStatus.START_FAILED,
        )
    wz = make_weights(problem, z0, opts)
    tracker.wz = wz
    _, J0 = problem.FJ(z0)
    n = problem.n
    if problem.stability_kind in ("callable", "vector_field") and not np.all(
        np.isfinite(problem.A(z0, J0))
    ):
        raise InputError(
            f"stability: the stability matrix is not finite at the start point (mu={z0[n]:.10g})"
            " although F is: a stability callable must be traceable with CasADi symbols (NumPy "
            "ufuncs and arithmetic; no float() or numeric model calls)"
        )
    if rank_deficient(J0, wz):
        return tracker.result(
            f"singular start: Jacobian [F_y F_mu] rank deficient at mu={z0[n]:.10g} "
            "(a branch point or a degenerate start)",
            BranchStatus.START_FAILED,
        )
    t0 = null_tangent(J0, wz)
    if t0[n] * direction < 0 or (t0[n] == 0 and direction < 0):
        t0 = -t0
    t0, det0 = tangent(J0, t0, wz)
    tracker.add(z0, J0, t0, det0, 0.0, nit)
    ctx = RunContext(problem, z0, t0, J0, opts, wz, (lo, hi), tracker, direction)
    br = _run(run, ctx)
    br.extra["mu_range"] = (lo, hi)
    return br


def _run(run: Callable[[RunContext], Branch], ctx: RunContext) -> Branch:
    """Run a method; a failure of the linear algebra ends the branch with status -5."""
    tracker, problem = ctx.tracker, ctx.problem
    try:
        return run(ctx)
    except (np.linalg.LinAlgError, FloatingPointError) as exc:
        # numerical failures of the linear algebra only: a programming error or an exception
        # of the user's function propagates with its own message
        n = problem.n
        last = f" after mu={tracker.Z[-1][n]:.10g}" if tracker.Z else ""
        return tracker.result(
            f"numerical failure{last}: {type(exc).__name__}: {exc}",
            BranchStatus.NUMERICAL_FAILURE,
        )


def switch_branch(
    branch: Branch,
    point: SpecialPoint | int,
    *,
    direction: int = 1,
    mu_range: tuple[float, float] | None = None,
    options: ContinuationOptions | Mapping[str, Any] | None = None,
) -> Branch:
    """Continue (by pseudo-arclength) the other branch through a located branch point.

    Parameters
    ----------
    branch : Branch
        The branch on which the branch point was found.
    point : SpecialPoint or int
        The branch point, or its index in ``branch.special_points``.
    direction : {1, -1}
        Which way along the new branch's tangent to go first.
    mu_range : (float, float), optional
        Defaults to the range of the original branch's points widened by its extent.
    options : optional
        Defaults to the original branch's options.
    """
    sp = branch.special_points[point] if isinstance(point, int) else point
    if sp.kind != "branch-point":
        raise InputError(f"point kind={sp.kind!r}: expected a 'branch-point'")
    if "tangent_other" not in sp.data:
        raise InputError("this branch point has no second tangent (branching equation failed)")
    problem: ContinuationProblem = branch.problem
    if mu_range is None:
        if branch.options is not None and "mu_range" in branch.extra:
            mu_range = tuple(branch.extra["mu_range"])  # type: ignore[assignment]
        else:
            w = float(np.ptp(branch.mu)) or 1.0
            mu_range = (float(np.min(branch.mu)) - w, float(np.max(branch.mu)) + w)
    lo, hi = _check_range(mu_range)
    opts = _prepare_options(options if options is not None else branch.options, (lo, hi))
    problem.set_sparse(use_sparse(problem.n, problem.jac_nnz, opts.linear_solver))
    z0 = np.concatenate([sp.y, [sp.mu]])
    wz = make_weights(problem, z0, opts)
    t0 = np.asarray(sp.data["tangent_other"], dtype=float) * direction
    t0 = t0 / np.linalg.norm(t0 / wz)
    tracker = Tracker(problem, opts, wz, "arclength", detect_folds=opts.detect_folds)
    _, J0 = problem.FJ(z0)
    tracker.Z.append(z0.copy())
    tracker.T.append(t0.copy())
    A_eigs = tracker._eigs(z0, J0)
    tracker.eig.append(A_eigs)
    nu, nc = count_unstable(A_eigs, tracker._tol) if A_eigs.size else (0, 0)
    tracker.nunst.append(nu)
    tracker.ncplx.append(nc)
    # the determinant is zero at the branch point itself: take the sign just off it
    zoff = z0 + 1e-6 * t0
    _, Joff = problem.FJ(zoff)
    try:
        _, det = tangent(Joff, t0, wz)
    except np.linalg.LinAlgError:
        det = 1.0
    tracker.det.append(det)
    tracker.ev.append(tracker._event_values(z0))
    tracker.ds.append(0.0)
    tracker.nit.append(0)
    tracker.special.append(
        SpecialPoint("branch-point", sp.mu, sp.y.copy(), 0, None, True, dict(sp.data))
    )
    ctx = RunContext(problem, z0, t0, J0, opts, wz, (lo, hi), tracker, direction)
    return _run(run_arclength, ctx)
