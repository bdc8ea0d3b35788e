"""Boundary curves of a maneuverability envelope, traced by continuation in two set points.

Both set points are normalised to ``[0, 1]`` over the box (:class:`~.envelope_grid.Plane`), so
one step length suits both axes.

* **Fold curves** (the end of the trim surface, e.g. the stall): a fold is located on a
  one-parameter branch along a grid line that leaves the solved region
  (:func:`upsetlab.continuation.continuation` with ``stop_at=("fold",)``) and continued in the
  two set points with :func:`upsetlab.continuation.continuation2` (``F = 0, F_y v = 0``).
* **Actuator-limit curves**: the trim equations augmented with ``(u_i - limit) / span = 0``,
  one set point an extra unknown, continued in the other with the generic
  :func:`~upsetlab.continuation.continuation` until the curve leaves the box or the trim
  surface (events on the box and on the sign of the Jacobian determinant).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import casadi as ca
import numpy as np

from upsetlab.bifurcation.envelope_grid import NS, Plane

_CURVE_OPTIONS: dict[str, Any] = {
    "ds": 0.004,
    "ds_min": 1e-7,
    "ds_max": 0.02,
    "mu_scale": 1.0,
    "detect_hopf": False,
    "detect_bp": False,
    "compute_stability": False,
    "max_steps": 400,
}


def _opts(plane: Plane, **kw: Any) -> dict[str, Any]:
    o = dict(_CURVE_OPTIONS)
    o["scale"] = plane.y_scale.copy()
    o.update(kw)
    return o


def locate_fold(
    plane: Plane, y0: np.ndarray, ab0: tuple[float, float], along: str, direction: int
) -> Any:
    """First fold on the line through ``ab0`` along ``a`` or ``b`` (a SpecialPoint or None)."""
    from upsetlab.continuation import continuation

    if along == "b":
        fun, mu0, arg = plane.G_ba, ab0[1], ab0[0]
    else:
        fun, mu0, arg = plane.G_ab, ab0[0], ab0[1]
    br = continuation(
        fun,
        y0,
        float(mu0),
        (0.0, 1.0),
        direction=int(direction),
        args=(float(arg),),
        options=_opts(plane, stop_at=("fold",), max_steps=300),
    )
    folds = [sp for sp in br.special_points if sp.kind == "fold" and sp.converged]
    return (folds[0], fun, float(arg)) if folds else None


def trace_fold(plane: Plane, seed: Any, along: str) -> dict[str, Any]:
    """The fold curve through ``seed`` (from :func:`locate_fold`) in both directions."""
    from upsetlab.continuation import continuation2

    sp, fun, arg = seed
    parts = []
    reasons = []
    for d in (-1, 1):
        br = continuation2(
            fun,
            sp,
            (0.0, 1.0),
            (0.0, 1.0),
            args=(arg,),
            mu2_index=0,
            direction=d,
            options=_opts(plane),
        )
        reasons.append(br.stop_reason)
        mu, mu2 = np.asarray(br.mu), np.asarray(br.mu2 if br.mu2 is not None else [])
        ab = np.column_stack([mu2, mu] if along == "b" else [mu, mu2]) if mu.size else None
        ys = np.asarray(br.y)
        parts.append((ab, ys))
        cusps = [q for q in br.special_points if q.kind in ("cusp", "bogdanov-takens")]
        if cusps:
            reasons[-1] += "; " + ", ".join(q.kind for q in cusps)
    return _merge(parts, reasons, kind="fold")


def _merge(parts, reasons, **meta: Any) -> dict[str, Any]:
    (ab_m, y_m), (ab_p, y_p) = parts
    abs_, ys = [], []
    if ab_m is not None and len(ab_m):
        abs_.append(ab_m[::-1])
        ys.append(y_m[::-1])
    if ab_p is not None and len(ab_p):
        k = 1 if abs_ else 0
        abs_.append(ab_p[k:])
        ys.append(y_p[k:])
    ab = np.vstack(abs_) if abs_ else np.zeros((0, 2))
    yy = np.vstack(ys) if ys else np.zeros((0, 0))
    return {"ab": ab, "y": yy, "stop_reasons": list(reasons), **meta}


def _limit_function(plane: Plane, j: int, bound: float, unknown: str) -> ca.Function:
    """``H(Y, mu) = [F; (u_j - bound) / span]`` with ``Y = (y, b)`` (or ``(y, a)``)."""
    n = plane.n
    Y = ca.SX.sym("Y", n + 1)
    mu = ca.SX.sym("mu")
    lo, hi = plane.limits[plane.free[j]]
    y = Y[:n]
    F = plane.G_ab(y, mu, Y[n]) if unknown == "b" else plane.G_ab(y, Y[n], mu)
    H = ca.vertcat(F, (Y[NS + j] - bound) / (hi - lo))
    return ca.Function("H", [Y, mu], [H])


def trace_limit(
    plane: Plane,
    j: int,
    which: str,
    y0: np.ndarray,
    ab0: tuple[float, float],
    unknown: str,
    sheet_sign: float,
) -> dict[str, Any]:
    """The curve where free effector ``j`` sits at its ``which`` (``"min"``/``"max"``) limit.

    ``unknown`` is the set point solved for (``"b"``: the curve is continued in ``a``).
    The run stops at the box and where the curve leaves the trim surface of the grid (the
    Jacobian determinant of ``F`` changes sign: a fold).
    """
    from upsetlab.continuation import continuation

    lo, hi = plane.limits[plane.free[j]]
    bound = hi if which == "max" else lo
    H = _limit_function(plane, j, bound, unknown)
    n = plane.n
    a0, b0 = ab0
    mu0, w0 = (a0, b0) if unknown == "b" else (b0, a0)
    eps = 1e-6

    def ab_of(Y: np.ndarray, mu: float) -> tuple[float, float]:
        return (mu, float(Y[n])) if unknown == "b" else (float(Y[n]), mu)

    def sheet(Y: np.ndarray, mu: float) -> float:
        a, b = ab_of(Y, mu)
        return sheet_sign * plane.det_value(Y[:n], a, b)

    events = {
        "box:lo": lambda Y, mu: float(Y[n]) + eps,
        "box:hi": lambda Y, mu: 1.0 + eps - float(Y[n]),
        "sheet": sheet,
    }
    scale = np.concatenate([plane.y_scale, [1.0]])
    Y0 = np.concatenate([y0, [w0]])
    parts, reasons = [], []
    for d in (-1, 1):
        br = continuation(
            H,
            Y0,
            float(mu0),
            (0.0, 1.0),
            direction=d,
            options=_opts(plane, scale=scale, events=events, stop_at=("event",),
                          detect_folds=False),
        )  # fmt: skip
        reasons.append(br.stop_reason)
        if len(br.mu):
            ab = np.array([ab_of(Y, m) for Y, m in zip(br.y, br.mu, strict=True)])
            parts.append((ab, np.asarray(br.y)[:, :n]))
        else:
            parts.append((None, None))
    return _merge(
        parts, reasons, kind="actuator-limit", effector=plane.free[j], bound=which,
        limit=float(bound),
    )  # fmt: skip


def clip_to_box(ab: np.ndarray, ys: np.ndarray, tol: float = 1e-9) -> list[slice]:
    """Index ranges of a polyline inside the unit box."""
    inside = np.all((ab >= -tol) & (ab <= 1 + tol), axis=1)
    out, start = [], None
    for k, ok in enumerate(inside):
        if ok and start is None:
            start = k
        if not ok and start is not None:
            out.append(slice(start, k))
            start = None
    if start is not None:
        out.append(slice(start, len(inside)))
    _ = ys
    return out


def distance_to_polylines(points: np.ndarray, lines: Sequence[np.ndarray]) -> np.ndarray:
    """Euclidean distance of each point (N x 2) to the nearest segment of any polyline."""
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    best = np.full(len(pts), np.inf)
    for line in lines:
        line = np.asarray(line, dtype=float)
        if len(line) == 0:
            continue
        if len(line) == 1:
            best = np.minimum(best, np.linalg.norm(pts - line[0], axis=1))
            continue
        p0, p1 = line[:-1], line[1:]
        d = p1 - p0
        L2 = np.maximum(np.sum(d * d, axis=1), 1e-300)
        for c in range(0, len(pts), 2048):
            P = pts[c : c + 2048, None, :]
            t = np.clip(np.sum((P - p0[None]) * d[None], axis=2) / L2[None], 0.0, 1.0)
            proj = p0[None] + t[..., None] * d[None]
            dist = np.min(np.linalg.norm(P - proj, axis=2), axis=1)
            best[c : c + 2048] = np.minimum(best[c : c + 2048], dist)
    return best


def crossings(origin: np.ndarray, points: np.ndarray, lines: Sequence[np.ndarray]) -> np.ndarray:
    """Number of crossings of each segment ``origin -> point`` with the polylines."""
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    o = np.asarray(origin, dtype=float)
    count = np.zeros(len(pts), dtype=int)
    for line in lines:
        line = np.asarray(line, dtype=float)
        if len(line) < 2:
            continue
        q0, q1 = line[:-1], line[1:]
        r = pts - o  # (N, 2)
        s = q1 - q0  # (M, 2)
        for c in range(0, len(pts), 2048):
            R = r[c : c + 2048, None, :]
            den = R[..., 0] * s[None, :, 1] - R[..., 1] * s[None, :, 0]
            qp = q0[None] - o
            with np.errstate(divide="ignore", invalid="ignore"):
                t = (qp[..., 0] * s[None, :, 1] - qp[..., 1] * s[None, :, 0]) / den
                u = (qp[..., 0] * R[..., 1] - qp[..., 1] * R[..., 0]) / den
            hit = (den != 0) & (t >= 0) & (t < 1) & (u >= 0) & (u < 1)
            count[c : c + 2048] += np.sum(hit, axis=1)
    return count
