"""Design of gain-scheduled regulators for normal and impaired aircraft (paper, section II).

For constant set points ``z*`` and a constant failure the regulator equations reduce to the trim
equations ``F = [f; h - z*] = 0`` (paper eq. 2): the equilibrium family ``x*(w), u*(w)`` over the
scheduling variable ``w`` comes from trims, each warm-started from its neighbour. At each design
point the trim equations' linearization ``(A, B, C, D)`` (eight states without the ignorable
heading, the free effectors, the regulated variables) gives the LQ regulator with integral
action on the augmented system

    [x; xi]' = [[A, 0], [C, 0]] [x; xi] + [[B], [D]] u,      xi' = h(x) - z*,

which is stabilizable exactly when ``(A, B)`` is stabilizable and ``rank [[A, B], [C, D]] =
n + r`` (Theorem 2.2's condition). Where that fails the point is refused with the Theorem 2.3
diagnosis (:func:`upsetlab.bifurcation.classify.diagnose`); near it the gain norm and the
conditioning of ``J`` are recorded per point, the paper's "increasing difficulty to regulate"
as numbers. Values beyond the first fold of the trim family on either side of the design set
point are refused too (located by continuation): past a fold the warm-started trims lie on
another sheet of the branch, and gains interpolated across it would mix the two.
"""

from __future__ import annotations

import math
import time
import warnings
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from upsetlab.analysis.equilibrium import UNKNOWN_STATES, Equilibrium
from upsetlab.analysis.motions import SteadyMotion
from upsetlab.analysis.variables import KINDS, canonical
from upsetlab.bifurcation.classify import diagnose
from upsetlab.bifurcation.trim_branch import validity_box
from upsetlab.control.failure import Failure
from upsetlab.control.regulator import ScheduledRegulator
from upsetlab.errors import ConvergenceError, InputError, UpsetlabWarning
from upsetlab.model.compiled import CompiledModel

#: Default LQ weights (Bryson's rule on these typical sizes; see docs/control.md).
DEFAULT_WEIGHTS: dict[str, Any] = {
    "angle": 0.2,  # rad, phi and theta
    "rate": 0.3,  # rad/s, p q r
    "speed": 0.1,  # fraction of V, u v w
    "error": {"speed": 0.01, "angle": 0.01, "rate": 0.01, "other": 0.01},  # V fraction / rad
    "integral_time": 2.0,  # s: integrator weight = error scale x this time
    "control": 0.5,  # fraction of the effector range
}


def parse_schedule(schedule: Any) -> tuple[str, np.ndarray]:
    """``(name, values)`` from a tuple ``(name, values)`` or a one-entry mapping."""
    if isinstance(schedule, Mapping):
        if len(schedule) != 1:
            raise InputError(f"schedule: {dict(schedule)!r} must name exactly one variable")
        schedule = next(iter(schedule.items()))
    try:
        name, values = schedule
    except (TypeError, ValueError):
        raise InputError(f"schedule: {schedule!r} is not (variable, values)") from None
    vals = np.unique(np.asarray(values, dtype=float).ravel())
    if vals.size < 1 or not np.all(np.isfinite(vals)):
        raise InputError(f"schedule {name}: {values!r} (expected one or more finite values)")
    return str(name), vals


def _weights(weights: Mapping[str, Any] | None) -> dict[str, Any]:
    w = {k: (dict(v) if isinstance(v, dict) else v) for k, v in DEFAULT_WEIGHTS.items()}
    for k, v in (weights or {}).items():
        if k not in w:
            raise InputError(f"weights: unknown entry {k!r} (known: {', '.join(w)})")
        if isinstance(w[k], dict):
            w[k].update(v)
        else:
            w[k] = float(v)
    return w


def lqi_weights(
    eq: Equilibrium, V: float, weights: Mapping[str, Any]
) -> tuple[np.ndarray, np.ndarray]:
    """Bryson weights ``Q`` (8 states + r integrators) and ``R`` (free effectors)."""
    xs = []
    for n in UNKNOWN_STATES:
        if n in ("phi", "theta"):
            xs.append(weights["angle"])
        elif n in ("p", "q", "r"):
            xs.append(weights["rate"])
        else:
            xs.append(weights["speed"] * V)
    es = []
    err = weights["error"]
    for k in eq.regulated:
        kind = KINDS[k]
        if kind == "speed":
            es.append(err["speed"] * V)
        elif kind in ("angle", "rate"):
            es.append(err[kind])
        else:
            es.append(err["other"])
    es = np.array(es) * weights["integral_time"]
    q = np.concatenate([1.0 / np.square(xs), 1.0 / np.square(es)])
    eff = {e.name: e for e in eq.model.spec.effectors}
    us = np.array([weights["control"] * (eff[n].max - eff[n].min) for n in eq.free])
    return np.diag(q), np.diag(1.0 / np.square(us))


def stabilizable(A: np.ndarray, B: np.ndarray, tol: float = 1e-8) -> tuple[bool, list[complex]]:
    """PBH: every eigenvalue with ``Re >= 0`` has ``rank [A - lam I, B] = n``."""
    n = A.shape[0]
    bad = []
    norm = max(np.linalg.norm(np.hstack([A, B]), 2), 1e-300)
    for lam in np.linalg.eigvals(A):
        if lam.real >= -1e-9:
            s = np.linalg.svd(np.hstack([A - lam * np.eye(n), B]), compute_uv=False)[-1]
            if s <= tol * norm:
                bad.append(complex(lam))
    return not bad, bad


def regulability(A, B, C, D=None, *, tol: float = 1e-6, **names_scales):
    """Whether LQ regulation with integral action is possible at a point (Theorem 2.2).

    The augmented pair ``([[A, 0], [C, 0]], [[B], [D]])`` is stabilizable exactly when
    ``(A, B)`` is stabilizable and ``J = [[A, B], [C, D]]`` has full rank ``n + r``.

    Returns
    -------
    (ok, reason, diagnosis)
        ``reason`` names the failing condition with the Theorem 2.3 diagnosis
        (:func:`upsetlab.bifurcation.classify.diagnose`) when ``J`` is singular.
    """
    A = np.atleast_2d(np.asarray(A, dtype=float))
    B = np.asarray(B, dtype=float).reshape(A.shape[0], -1)
    d = diagnose(A, B, C, D, tol=tol, **names_scales)
    if d.singular:
        return False, f"Theorem 2.2 fails (rank [A B; C D] < n + r): {d.summary()}", d
    okb, bad = stabilizable(A, B)
    if not okb:
        return False, f"(A, B) is not stabilizable: uncontrollable modes {bad}", d
    return True, "", d


def lqi_gains(A, B, C, D, Q, R) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """LQR on the augmented system: ``(Kx, Ki, closed-loop eigenvalues)``, ``u = Kx x + Ki xi``."""
    import control

    n, m = B.shape
    r = C.shape[0]
    Aa = np.block([[A, np.zeros((n, r))], [C, np.zeros((r, r))]])
    Ba = np.vstack([B, D])
    K, _, E = control.lqr(Aa, Ba, Q, R)
    K = np.asarray(K)
    return -K[:, :n], -K[:, n:], np.asarray(E)


def design_regulator(
    model: CompiledModel,
    regulate: Mapping[str, float],
    schedule: Any,
    *,
    failure: Failure | None = None,
    free: Sequence[str] | None = None,
    altitude: float = 0.0,
    method: str = "lqi",
    weights: Mapping[str, Any] | None = None,
    antiwindup_time: float = 0.3,
    antiwindup_saturation: str = "rate",
    ndi_bandwidth: float | None = None,
) -> ScheduledRegulator:
    """Design a gain-scheduled regulator of ``regulate`` over ``schedule``.

    Parameters
    ----------
    model
        Compiled model.
    regulate
        Regulated variables and their design set points (catalog names: ``V``, ``gamma``,
        ``psi_dot``, ``beta``, ...), rad, rad/s, ft/s.
    schedule
        ``(variable, values)``: a regulated variable (its set point is ``w``) or a model
        parameter (``aileron.position`` of a stuck effector, ``damage.<name>``, ``mass``...).
    failure
        The impairment (:class:`~upsetlab.control.failure.Failure`); the regulator uses the
        remaining effectors.
    free
        Effectors the regulator drives (default: all that are not stuck or lost). Must be as
        many as the regulated variables (``p = r``, as in the paper).
    altitude
        Altitude of the design trims, ft.
    method
        ``"lqi"`` (LQ with integral action) or ``"ndi"`` (nonlinear dynamic inversion,
        :mod:`upsetlab.control.ndi`).
    weights
        Overrides of :data:`DEFAULT_WEIGHTS` (LQI).
    antiwindup_time
        Back-calculation time constant of the integrators, s.
    antiwindup_saturation
        What the back-calculation compares the command with: ``"rate"`` (default) the
        command the effector can follow now, within its position limits and, for an
        effector with a rate-limited actuator, within what the rate limit lets the actuator
        state reach; ``"position"`` the position limits only (see
        :meth:`~upsetlab.control.closed_loop.ClosedLoopModel` and docs/control.md).
    ndi_bandwidth
        NDI: bandwidth of the regulated outputs, rad/s (default 1.0).

    Returns
    -------
    ScheduledRegulator

    Raises
    ------
    InputError
        For a non-square regulated set (the message says what to add or drop), unknown names,
        or when no schedule value admits a regulator (each value's reason, with the Theorem
        2.3 diagnosis where Theorem 2.2 fails).
    """
    from upsetlab.analysis.trim import trim

    t0 = time.perf_counter()
    if method not in ("lqi", "ndi"):
        raise InputError(f"method: {method!r} is not 'lqi' or 'ndi'")
    if antiwindup_saturation not in ("rate", "position"):
        raise InputError(f"antiwindup_saturation: {antiwindup_saturation!r} is not 'rate' or "
                         "'position'")  # fmt: skip
    from upsetlab.model.compiled import check_model
    from upsetlab.model.inputs import check_mapping, check_real

    check_model(model)
    regulate = check_mapping(regulate, "regulate")
    check_real(antiwindup_time, "antiwindup_time", positive=True)
    failure = failure or Failure()
    wts = _weights(weights)
    reg = {canonical(k): float(v) for k, v in regulate.items()}
    name, values = parse_schedule(schedule)
    params = failure.model_params()
    stuck = dict(failure.stuck)
    if free is None:
        unavailable = set(failure.unavailable())
        free = tuple(n for n in model.controls if n not in unavailable)
    motion = SteadyMotion(regulate=reg, free=free, altitude=altitude)
    eq = Equilibrium(model, motion, params=params, stuck=stuck)
    msg = eq.square_message()
    if msg is not None:
        raise InputError(f"regulate: {msg}")
    try:
        key = canonical(name)
    except InputError:
        key = name
    s = model.steady
    if key in eq.regulated:
        kind = "setpoint"
        name = key
    elif name in s.index_p:
        kind = "param"
    else:
        raise InputError(
            f"schedule: {name!r} is neither a regulated variable ({', '.join(eq.regulated)}) "
            f"nor a model parameter ({', '.join(s.params)})"
        )
    # trims along the schedule: from the value nearest the design set point outwards, each
    # warm-started from its converged neighbour (stays on the branch it starts on)
    ref = reg.get(name) if kind == "setpoint" else float(eq.p[s.index_p[name]])
    order = np.argsort(np.abs(values - ref), kind="stable")
    trims: dict[float, Any] = {}
    for i in order:
        wv = float(values[i])
        mot, prm, stk = _at(motion, params, stuck, name, kind, wv)
        done = sorted(trims, key=lambda v: abs(v - wv))
        guess = next((trims[v] for v in done if trims[v].converged), None)
        tr = trim(model, mot, params=prm, stuck=stk, initial_guess=guess)
        if not tr.converged and guess is not None:
            tr = trim(model, mot, params=prm, stuck=stk)
        trims[wv] = tr
    # x*(w) is one smooth family only up to the first fold on either side of the start: past
    # it the warm-started trims lie on another sheet of the branch (e.g. past the stall)
    w0 = float(values[order[0]])
    folds = _family_folds(model, motion, params, stuck, name, values, trims[w0], w0)
    pts, excluded = [], []
    for wv in values:
        tr = trims[float(wv)]
        lo_f, hi_f = folds
        fold = lo_f if lo_f is not None and wv < lo_f[0] else None
        fold = hi_f if hi_f is not None and wv > hi_f[0] else fold
        if fold is not None:
            excluded.append({"w": float(wv), "reason": f"beyond the fold of the trim family at "
                             f"{name} = {fold[0]:.6g} ({fold[1]}): x*(w) turns back there and "
                             "cannot be scheduled across it", "diagnosis": None})  # fmt: skip
            continue
        info = _design_point(model, eq, tr, float(wv), wts, method, ndi_bandwidth)
        if info.get("refused"):
            excluded.append({"w": float(wv), "reason": info["reason"],
                             "diagnosis": info.get("diagnosis")})  # fmt: skip
        else:
            pts.append(info)
    if not pts:
        reasons = "; ".join(f"{name}={e['w']:.6g}: {e['reason']}" for e in excluded[:4])
        raise InputError(f"schedule: no value admits a regulator ({reasons})")
    # the longest run of consecutive admissible values: one smooth schedule
    ok = np.array([not any(e["w"] == float(v) for e in excluded) for v in values])
    runs, cur = [], []
    for v, good in zip(values, ok, strict=True):
        if good:
            cur.append(float(v))
        elif cur:
            runs.append(cur)
            cur = []
    if cur:
        runs.append(cur)
    keep = max(runs, key=len)
    warn = []
    for v in values:
        if float(v) not in keep and not any(e["w"] == float(v) for e in excluded):
            excluded.append({"w": float(v), "reason": "separated from the schedule by a refused "
                             "value (one smooth schedule is kept)", "diagnosis": None})  # fmt: skip
    pts = [p for p in pts if p["w"] in keep]
    excluded.sort(key=lambda e: e["w"])
    if excluded:
        warn.append(
            f"{len(excluded)} schedule value(s) refused: "
            + "; ".join(f"{name}={e['w']:.6g} ({e['reason'].split(':')[0]})" for e in excluded)
        )
    if method == "ndi":
        bad = [p["w"] for p in pts if p.get("zero_dynamics_stable") is False]
        if bad:
            warn.append(
                f"ndi: unstable zero dynamics at {name} = "
                + ", ".join(f"{v:.6g}" for v in bad)
                + " (non-minimum phase outputs): the inverted closed loop is unstable there"
            )
    for w_ in warn:
        warnings.warn(w_, UpsetlabWarning, stacklevel=2)
    sched_w = np.array([p["w"] for p in pts])
    X = np.array([p.pop("_x") for p in pts])
    U = np.array([p.pop("_u") for p in pts])
    Kx = np.array([p.pop("_Kx") for p in pts])
    Ki = np.array([p.pop("_Ki") for p in pts])
    sp = dict(reg)
    limits = {e.name: (float(e.min), float(e.max)) for e in model.spec.effectors}
    prm_used = {k: float(v) for k, v in params.items()}
    for k, v in stuck.items():
        prm_used[f"{k}.stuck"] = 1.0
        prm_used[f"{k}.position"] = float(v)
    out = ScheduledRegulator(
        model=model.name, method=method, regulated=eq.regulated, setpoints=sp, free=eq.free,
        controls=model.controls, u_given=eq.u_given, schedule_variable=name,
        schedule_kind=kind, w=sched_w, x_star=X, u_star=U, Kx=Kx, Ki=Ki, failure=failure,
        params=prm_used, altitude=float(altitude), heading=0.0, limits=limits,
        weights=wts if method == "lqi" else {"bandwidth": ndi_bandwidth or 1.0},
        antiwindup={"method": "back-calculation", "time_constant": float(antiwindup_time),
                    "saturation": antiwindup_saturation},
        points=pts, excluded=excluded, warnings=warn,
    )  # fmt: skip
    out.design_seconds = time.perf_counter() - t0
    return out


def _family_folds(model, motion, params, stuck, name, values, tr0, w0):
    """``(fold below w0, fold above w0)`` as ``(value, diagnosis)`` or ``None`` each.

    The trims at the schedule values are warm-started from their neighbours, which keeps them
    on one branch only while no fold lies between them; a pseudo-arclength continuation from
    the start trim over the schedule's range, stopped at the first fold each way, finds where
    the family ``x*(w)`` ends.
    """
    from upsetlab.bifurcation.trim_branch import continue_trim

    out: list[Any] = [None, None]
    if values.size < 2 or not tr0.converged:
        return tuple(out)
    lo, hi = float(values[0]), float(values[-1])
    for k, (d, has) in enumerate(((-1, w0 > lo), (1, w0 < hi))):
        if not has:
            continue
        try:
            br = continue_trim(model, motion, name, (lo, hi), direction=d, start=w0,
                               stuck=stuck, params=params, initial_guess=tr0,
                               options={"stop_at": ("fold",), "detect_hopf": False,
                                        "compute_stability": False})  # fmt: skip
        except (InputError, ConvergenceError) as exc:
            # no continuation from the start: the per-value checks still apply
            warnings.warn(f"schedule not checked for folds ({exc})", UpsetlabWarning,
                          stacklevel=3)  # fmt: skip
            continue
        f = next((sp for sp in br.special_points if sp.kind == "fold"), None)
        if f is not None:
            out[k] = (float(f.mu), (f.diagnosis or {}).get("primary", "fold"))
    return tuple(out)


def _at(motion, params, stuck, name, kind, wv):
    """Motion, params and stuck positions at schedule value ``wv``."""
    prm, stk = dict(params), dict(stuck)
    mot = motion
    if kind == "setpoint":
        mot = motion.with_setpoint(name, wv)
    elif name.endswith(".position") and name[: -len(".position")] in stk:
        stk[name[: -len(".position")]] = wv
    elif name == "altitude":
        mot = motion.replace(altitude=wv)
    else:
        prm[name] = wv
    return mot, prm, stk


def _design_point(model, eq, tr, wv, wts, method, ndi_bandwidth) -> dict[str, Any]:
    """Gains and numbers at one schedule value, or why it is refused."""
    if not tr.converged:
        return {"refused": True, "reason": f"no trim: {tr.message}"}
    if not tr.within_limits:
        lim = ", ".join(f"{d['effector']} {d['status']}" for d in tr.limits)
        return {"refused": True, "reason": f"trim beyond effector limits: {lim}"}
    for var, (lo, hi) in validity_box(model).items():
        val = tr.outputs.get(var)
        if val is not None and not lo - 1e-9 <= val <= hi + 1e-9:
            return {"refused": True, "reason": f"trim outside the model's identified range: "
                    f"{var} = {val:.4g} not in [{lo:.4g}, {hi:.4g}]"}  # fmt: skip
    lin = tr.regulator_system()
    A, B, C, D = lin.A, lin.B, lin.C, lin.D
    te = tr.equilibrium
    xs = np.asarray(te.y_scale[: len(UNKNOWN_STATES)], dtype=float)
    us = np.asarray(te.y_scale[len(UNKNOWN_STATES) :], dtype=float)
    zs = np.asarray(te.eq_scale[len(UNKNOWN_STATES) :], dtype=float)
    ok, why, d = regulability(A, B, C, D, state_names=UNKNOWN_STATES, control_names=eq.free,
                              output_names=eq.regulated, state_scale=xs, control_scale=us,
                              output_scale=zs)  # fmt: skip
    if not ok:
        return {"refused": True, "reason": why, "diagnosis": d.to_dict()}
    sig = d.sigma_J
    cond = float(sig[0] / sig[-1]) if sig[-1] > 0 else math.inf
    V = float(tr.outputs["V"])
    ev_open = np.linalg.eigvals(A)
    info: dict[str, Any] = {"w": wv, "V": V, "sigma_min_J": float(sig[-1] / sig[0]),
                            "cond_J": cond, "open_loop_eigenvalues": _ev(ev_open),
                            "open_loop_stable": bool(np.all(ev_open.real < 0))}  # fmt: skip
    if method == "lqi":
        Q, R = lqi_weights(eq, V, wts)
        Kx, Ki, E = lqi_gains(A, B, C, D, Q, R)
        Ka = np.hstack([Kx, Ki])
        Ks = Ka * np.concatenate([xs, np.diag(Q)[len(xs) :] ** -0.5])[None, :] / us[:, None]
        info.update({"gain_norm": float(np.linalg.norm(Ka, 2)),
                     "gain_norm_scaled": float(np.linalg.norm(Ks, 2)),
                     "closed_loop_eigenvalues": _ev(E),
                     "slowest": float(np.max(np.asarray(E).real))})  # fmt: skip
    else:
        from upsetlab.control.ndi import ndi_point

        Kx, Ki, nd = ndi_point(model, tr, eq, ndi_bandwidth or 1.0)
        info.update(nd)
    info["_x"], info["_u"], info["_Kx"], info["_Ki"] = tr.x, tr.u, Kx, Ki
    return info


def _ev(E) -> list[list[float]]:
    E = np.asarray(E, dtype=complex)
    E = E[np.lexsort((E.imag, E.real))]
    return [[float(e.real), float(e.imag)] for e in E]
