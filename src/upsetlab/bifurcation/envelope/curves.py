"""Boundary curves of a maneuverability envelope, traced by continuation in two set points.

Both set points are normalised to ``[0, 1]`` over the box (:class:`~.grid.Plane`), so
one step length suits both axes.

* **Fold curves** (the end of the trim surface, e.g. the stall): a fold is located on a
  one-parameter branch along a grid line that leaves the solved region
  (:func:`upsetlab.continuation.continuation` with ``stop_at=("fold",)``) and continued in the
  two set points with :func:`upsetlab.continuation.continuation2` (``F = 0, F_y v = 0``).
* **Actuator-limit curves**: the trim equations augmented with ``(u_i - limit) / span = 0``,
  one set point an extra unknown, continued in the other with the generic
  :func:`~upsetlab.continuation.continuation` until the curve leaves the box or the trim
  surface (events on the box and on the sign of the Jacobian determinant).
* **Open-loop stability curves** (``stability="open-loop"``): a Hopf point (a complex pair of
  the eight-state ``A`` on the imaginary axis) or a real eigenvalue of ``A`` at zero is
  located on a grid line by one-parameter continuation with ``A`` as the ``stability=``
  callable, then continued with the trim equations augmented by ``(A^2 + kappa I) v = 0`` or
  ``A v = 0`` (one set point an extra unknown), by the generic
  :func:`~upsetlab.continuation.continuation`. ``A`` is a block of the trim Jacobian, not
  ``dF/dy``, hence this defining system rather than :func:`continuation2`'s. Each point
  carries the gradient of the critical eigenvalue's real part, which says on which side the
  mode is unstable (:func:`signed_crossings` counts the unstable eigenvalues with it).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import casadi as ca
import numpy as np

from upsetlab.bifurcation.envelope.grid import NS, Plane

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


def crossings(
    origin: np.ndarray,
    points: np.ndarray,
    lines: Sequence[np.ndarray],
    merge: float | None = None,
) -> np.ndarray:
    """Number of crossings of each segment ``origin -> point`` with the polylines.

    With ``merge`` (a distance in the units of the points), crossings of *different*
    polylines closer than ``merge`` along the segment count once: two traced pieces of one
    boundary that overlap where one stopped at an event and the other started are crossed
    once by a segment through the overlap, not twice.
    """
    if merge is not None:
        return _merged_crossings(origin, points, lines, merge)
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


def _merged_crossings(
    origin: np.ndarray, points: np.ndarray, lines: Sequence[np.ndarray], merge: float
) -> np.ndarray:
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    o = np.asarray(origin, dtype=float)
    r = pts - o
    length = np.hypot(r[:, 0], r[:, 1])
    hits: list[list[tuple[float, int]]] = [[] for _ in range(len(pts))]
    for li, line in enumerate(lines):
        line = np.asarray(line, dtype=float)
        if len(line) < 2:
            continue
        q0, q1 = line[:-1], line[1:]
        s = q1 - q0
        qp = q0[None] - o
        den = r[:, None, 0] * s[None, :, 1] - r[:, None, 1] * s[None, :, 0]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (qp[..., 0] * s[None, :, 1] - qp[..., 1] * s[None, :, 0]) / den
            u = (qp[..., 0] * r[:, None, 1] - qp[..., 1] * r[:, None, 0]) / den
        hit = (den != 0) & (t >= 0) & (t < 1) & (u >= 0) & (u < 1)
        for k, m in zip(*np.nonzero(hit), strict=True):
            hits[k].append((float(t[k, m] * length[k]), li))
    count = np.zeros(len(pts), dtype=int)
    for k, hk in enumerate(hits):
        last: tuple[float, int] | None = None
        for d, li in sorted(hk):
            if last is not None and li != last[1] and d - last[0] < merge:
                continue  # the same boundary crossed where two traced pieces overlap
            count[k] += 1
            last = (d, li)
    return count


# -- open-loop stability boundaries ---------------------------------------------------------------
#: Crossing kinds of a stability curve and the number of eigenvalues each moves across.
CROSSINGS = {"hopf": 2, "real-eigenvalue": 1}


def _line_stability(plane: Plane, along: str) -> tuple[Any, Any]:
    """``stability(y, mu, arg)`` returning ``A_s`` for the line functions ``G_ab``/``G_ba``."""
    A_fun, _ = plane.stability_functions()
    if along == "b":
        return plane.G_ba, lambda y, mu, arg: A_fun(y, arg, mu).T
    return plane.G_ab, lambda y, mu, arg: A_fun(y, mu, arg).T


def locate_stability(
    plane: Plane,
    y0: np.ndarray,
    ab0: tuple[float, float],
    ab1: tuple[float, float],
    along: str,
    crossing: str,
) -> dict[str, Any] | None:
    """First stability crossing on the grid line from ``ab0`` (solved, ``y0``) to ``ab1``.

    A one-parameter continuation along the line with the open-loop matrix as its
    ``stability=`` callable locates a Hopf point (``crossing="hopf"``, kind ``"hopf"``) or a
    root of ``det(A_s)`` (``"real-eigenvalue"``, an event). Returns ``{"y", "ab", "v",
    "omega"}`` (``v`` the critical eigenvector of ``A_s``) or None when there is none.
    """
    from upsetlab.continuation import continuation

    fun, stab = _line_stability(plane, along)
    k = 1 if along == "b" else 0
    mu0, mu1, arg = float(ab0[k]), float(ab1[k]), float(ab0[1 - k])
    lo, hi = min(mu0, mu1), max(mu0, mu1)
    A_fun, _ = plane.stability_functions()
    if crossing == "hopf":
        opts = _opts(plane, stop_at=("hopf",), detect_hopf=True, compute_stability=True,
                     detect_bp=False, max_steps=200)  # fmt: skip
    else:

        def det_event(y: np.ndarray, mu: float) -> float:
            a, b = (arg, mu) if along == "b" else (mu, arg)
            return float(np.linalg.det(np.asarray(A_fun(y, a, b))))

        opts = _opts(plane, stop_at=("event",), events={"det": det_event}, max_steps=200)
    br = continuation(
        fun,
        y0,
        mu0,
        (lo, hi),
        direction=1 if mu1 > mu0 else -1,
        args=(arg,),
        options=opts,
        stability=stab,
    )
    want = "hopf" if crossing == "hopf" else "event"
    sps = [sp for sp in br.special_points if sp.kind == want and sp.converged]
    if not sps:
        return None
    sp = sps[0]
    ab = (arg, float(sp.mu)) if along == "b" else (float(sp.mu), arg)
    As = plane.stability_matrix(sp.y, *ab)
    if crossing == "hopf":
        omega = float(sp.data["omega"])
        v = np.asarray(sp.data["q"], dtype=complex)
    else:
        omega = 0.0
        v = np.linalg.svd(As)[2][-1].astype(complex)
    return {"y": np.asarray(sp.y, dtype=float), "ab": ab, "v": v, "omega": omega}


def _stability_function(plane: Plane, crossing: str, unknown: str) -> ca.Function:
    """``H(Y, mu)``: trim equations and the eigenvalue condition on ``A_s``.

    ``Y = (y, w, v)`` for a real eigenvalue at zero (``A_s v = 0, v.v = 1``), ``Y = (y, w, v,
    kappa)`` for a Hopf pair ``+-i sqrt(kappa)`` (``(A_s^2 + kappa I) v = 0, v.v = 1,
    v.A_s v = 0``); ``w`` is the set point solved for. The normalisations need no reference
    vector, so they do not degrade as the mode shape turns along the curve: ``v`` is a unit
    vector of the critical invariant plane on which ``A_s`` moves it orthogonally (four such
    directions, isolated unless the mode is exactly circular), regular through
    Bogdanov-Takens points (``kappa`` through zero).
    """
    n = plane.n
    A_fun, _ = plane.stability_functions()
    extra = NS + (1 if crossing == "hopf" else 0)
    Y = ca.SX.sym("Y", n + 1 + extra)
    mu = ca.SX.sym("mu")
    y, w, v = Y[:n], Y[n], Y[n + 1 : n + 1 + NS]
    a, b = (mu, w) if unknown == "b" else (w, mu)
    F = plane.G_ab(y, a, b)
    As = A_fun(y, a, b)
    Av = As @ v
    if crossing == "hopf":
        kappa = Y[n + 1 + NS]
        cond = ca.vertcat(As @ Av + kappa * v, ca.dot(v, v) - 1, ca.dot(v, Av))
    else:
        cond = ca.vertcat(Av, ca.dot(v, v) - 1)
    return ca.Function("H_stab", [Y, mu], [ca.vertcat(F, cond)])


def _plane_vector(As: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Unit ``v`` in the plane of ``Re q, Im q`` with ``v.A_s v = 0`` (start of a Hopf curve)."""
    E, _ = np.linalg.qr(np.column_stack([q.real, q.imag]))
    R = E.T @ As @ E
    lam, U = np.linalg.eigh(0.5 * (R + R.T))
    if lam[0] < 0 < lam[1]:
        x = np.sqrt(lam[1]) * U[:, 0] + np.sqrt(-lam[0]) * U[:, 1]
    else:
        x = U[:, 0]
    v = E @ x
    return v / np.linalg.norm(v)


def trace_stability(
    plane: Plane,
    seed: dict[str, Any],
    crossing: str,
    unknown: str,
    sheet_sign: float,
) -> dict[str, Any]:
    """The stability curve through ``seed`` (from :func:`locate_stability`), both directions.

    ``unknown`` is the set point solved for (``"b"``: continued in ``a``). The run stops at the
    box, where the curve leaves the trim surface of the grid (a fold) and, for a Hopf curve,
    at a Bogdanov-Takens point (``kappa = omega^2`` through zero: beyond it the curve is one of
    neutral saddles, no stability change).
    """
    from upsetlab.continuation import ContinuationProblem, continuation

    n = plane.n
    q = np.asarray(seed["v"], dtype=complex)
    a0, b0 = seed["ab"]
    if crossing == "hopf":
        v0 = _plane_vector(plane.stability_matrix(seed["y"], a0, b0), q)
        om = float(seed["omega"])
        tail = np.concatenate([v0, [om * om]])
        tail_scale = np.concatenate([np.ones(NS), [max(om * om, 1e-2)]])
    else:
        v0 = q.real / np.linalg.norm(q.real)
        tail, tail_scale = v0, np.ones(NS)
    H = _stability_function(plane, crossing, unknown)
    problem = ContinuationProblem(H, n + 1 + len(tail))
    mu0, w0 = (a0, b0) if unknown == "b" else (b0, a0)
    eps = 1e-6

    def ab_of(Y: np.ndarray, mu: float) -> tuple[float, float]:
        return (mu, float(Y[n])) if unknown == "b" else (float(Y[n]), mu)

    def sheet(Y: np.ndarray, mu: float) -> float:
        return sheet_sign * plane.det_value(Y[:n], *ab_of(Y, mu))

    events: dict[str, Any] = {
        "box:lo": lambda Y, mu: float(Y[n]) + eps,
        "box:hi": lambda Y, mu: 1.0 + eps - float(Y[n]),
        "sheet": sheet,
    }
    if crossing == "hopf":
        events["bogdanov-takens"] = lambda Y, mu: float(Y[-1])
    # a closed curve: back within 0.005 of the start after having left to 0.02 (the event is
    # positive until then)
    away = [False]

    def closed(Y: np.ndarray, mu: float) -> float:
        r = float(np.hypot(*(np.subtract(ab_of(Y, mu), (a0, b0)))))
        away[0] = away[0] or r > 0.02
        return r - 0.005 if away[0] else 1.0

    events["closed"] = closed
    scale = np.concatenate([plane.y_scale, [1.0], tail_scale])
    Y0 = np.concatenate([seed["y"], [w0], tail])
    parts, reasons = [], []
    for d in (-1, 1):
        away[0] = False
        if d == 1 and reasons[-1].endswith("(closed curve)"):
            parts.append((None, None))
            reasons.append("closed curve")
            break
        br = continuation(
            problem,
            Y0,
            float(mu0),
            (0.0, 1.0),
            direction=d,
            options=_opts(plane, scale=scale, events=events, stop_at=("event",),
                          detect_folds=False, max_steps=1000),
        )  # fmt: skip
        names = [str(sp.data.get("name", "")) for sp in br.special_points if sp.kind == "event"]
        reasons.append(br.stop_reason + (" (closed curve)" if "closed" in names else ""))
        if len(br.mu):
            ab = np.array([ab_of(Y, m) for Y, m in zip(br.y, br.mu, strict=True)])
            parts.append((ab, np.asarray(br.y)[:, :n]))
        else:
            parts.append((None, None))
    curve = _merge(parts, reasons, kind="stability", crossing=crossing)
    grads, omegas = [], []
    for (a, b), yy in zip(curve["ab"], curve["y"], strict=True):
        g, lam = growth_gradient(plane, yy, float(a), float(b), crossing)
        grads.append(g)
        omegas.append(abs(lam.imag))
    curve["grad"] = np.array(grads).reshape(-1, 2)
    curve["omega"] = omegas
    return curve


def growth_gradient(
    plane: Plane, y: np.ndarray, a: float, b: float, crossing: str
) -> tuple[np.ndarray, complex]:
    """Gradient in ``(a, b)`` of the real part of the critical eigenvalue along the trims.

    The critical eigenvalue is the one of ``A_s`` nearest the imaginary axis (with positive
    imaginary part for a Hopf pair); its derivative is ``u^T A_s' v`` (``u``, ``v`` left and
    right eigenvectors, ``u^T v = 1``), ``A_s'`` by central differences along the trim surface
    (``dy/dp = -F_y^-1 F_p``). Returns ``(gradient, eigenvalue)``: the mode is unstable on the
    side the gradient points to.
    """
    A_fun, Fp_fun = plane.stability_functions()
    _, J = plane.fj(y, a, b)
    dy = np.linalg.lstsq(J, -np.asarray(Fp_fun(y, a, b)), rcond=None)[0]
    As = np.asarray(A_fun(y, a, b))
    lam, V = np.linalg.eig(As)
    if crossing == "hopf":
        score = np.abs(lam.real) + np.where(lam.imag > 0, 0.0, np.inf)
    else:
        score = np.abs(lam) + np.where(np.abs(lam.imag) > 1e-12, 1e3, 0.0)
    i = int(np.argmin(score))
    U = np.linalg.inv(V)
    u, v = U[i], V[:, i]
    h = 1e-5
    grad = np.zeros(2)
    for k in range(2):
        e = np.zeros(2)
        e[k] = h
        Ap = np.asarray(A_fun(y + h * dy[:, k], a + e[0], b + e[1]))
        Am = np.asarray(A_fun(y - h * dy[:, k], a - e[0], b - e[1]))
        grad[k] = float(np.real(u @ ((Ap - Am) / (2 * h)) @ v))
    return grad, complex(lam[i])


def segment_weights(line: np.ndarray, grad: np.ndarray, k: int) -> np.ndarray:
    """Per segment of a stability polyline (grid units): ``+k`` if its left side is unstable.

    ``grad`` is the growth gradient at each vertex (grid units); ``k`` the number of
    eigenvalues the crossing moves (2 for a Hopf pair, 1 for a real eigenvalue).
    """
    line = np.asarray(line, dtype=float)
    if len(line) < 2:
        return np.zeros(0)
    d = line[1:] - line[:-1]
    left = np.column_stack([-d[:, 1], d[:, 0]])
    g = 0.5 * (grad[:-1] + grad[1:])
    return k * np.sign(np.sum(g * left, axis=1))


def signed_crossings(
    origin: np.ndarray,
    points: np.ndarray,
    lines: Sequence[np.ndarray],
    weights: Sequence[np.ndarray],
) -> np.ndarray:
    """Sum of the segment weights entered (``+w``) or left (``-w``) on ``origin -> point``.

    A segment's weight counts for its left side: crossing it from right to left adds it.
    """
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    o = np.asarray(origin, dtype=float)
    total = np.zeros(len(pts))
    for line, wts in zip(lines, weights, strict=True):
        line = np.asarray(line, dtype=float)
        if len(line) < 2:
            continue
        q0, q1 = line[:-1], line[1:]
        r = pts - o
        s = q1 - q0
        for c in range(0, len(pts), 2048):
            R = r[c : c + 2048, None, :]
            den = R[..., 0] * s[None, :, 1] - R[..., 1] * s[None, :, 0]
            qp = q0[None] - o
            with np.errstate(divide="ignore", invalid="ignore"):
                t = (qp[..., 0] * s[None, :, 1] - qp[..., 1] * s[None, :, 0]) / den
                u = (qp[..., 0] * R[..., 1] - qp[..., 1] * R[..., 0]) / den
            hit = (den != 0) & (t >= 0) & (t < 1) & (u >= 0) & (u < 1)
            total[c : c + 2048] += np.sum(np.where(hit, -np.sign(den) * wts[None, :], 0), axis=1)
    return total
