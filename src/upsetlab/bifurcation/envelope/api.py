"""Maneuverability envelopes: where trims exist, are within effector limits and stabilizable.

In a plane of two set points of a steady motion (``V`` and ``gamma``, ``V`` and ``psi_dot``,
...) of a normal or impaired aircraft, :func:`envelope` maps the region where

* the trim exists on the *primary* trim surface (the one through the start trim, up to its
  first fold: the stall, or the loss of lateral balance with a stuck aileron),
* every free effector is within its limits, and
* the trim is stable, or stabilizable: every unstable mode is controllable with the free
  effectors (PBH rank test of ``[A - lambda I, B]`` at each unstable eigenvalue).

Two independent computations give it:

1. a **grid sweep** (:mod:`.grid`): every node solved by natural continuation from
   a solved neighbour and classified (``"ok"``, ``"no trim"``, ``"limit:<effector>"``,
   ``"unstable"``);
2. **boundary curves** by continuation in both set points (:mod:`.curves`): fold
   curves with :func:`upsetlab.continuation.continuation2`, actuator-limit curves with the
   trim equations augmented by ``u_i = limit`` and, with ``stability="open-loop"``, open-loop
   stability curves (Hopf: a complex pair of ``A`` crosses the imaginary axis; real: an
   eigenvalue of ``A`` through zero) with the trim equations augmented by the eigenvalue
   condition on ``A``. Each is seeded where the grid classification of its constraint
   changes, and marked ``active`` where it bounds the usable region.

The usable region is returned as polygons (from the curves, on a fine raster of the
classification implied by the curves) and the two are compared (:attr:`Envelope.agreement`).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

import upsetlab.bifurcation.envelope.curves as ec
from upsetlab._threads import single_blas_thread
from upsetlab.analysis.equilibrium import Equilibrium
from upsetlab.analysis.motions import SteadyMotion
from upsetlab.analysis.variables import canonical
from upsetlab.bifurcation.envelope.grid import (
    NS,
    GridResult,
    NodeInfo,
    Plane,
    sweep,
)
from upsetlab.continuation.core import hopf_test_sign
from upsetlab.errors import InputError
from upsetlab.model.compiled import CompiledModel
from upsetlab.results import jsonable
from upsetlab.stability import count_unstable

METHODS = ("both", "grid", "continuation")
STABILITY = ("stabilizable", "open-loop", "ignore")
_LATERAL_DEFAULTS = ("gamma", "psi_dot", "beta")


@dataclass
class Envelope:
    """A maneuverability envelope in the plane of set points ``x`` and ``y``.

    Attributes
    ----------
    model, x, y
        Model name and the two set points (canonical names).
    x_range, y_range
        The box.
    curves
        Boundary curves: ``{"kind": "fold" | "actuator-limit" | "stability", "points": [[x,
        y], ...], "active": [bool, ...], "effector", "bound", "limit", "stop_reasons"}``; a
        point is active where the curve bounds the usable region (the other constraints hold
        there). Stability curves (``stability="open-loop"`` only) have ``"crossing"``:
        ``"hopf"`` (a complex pair of ``A`` on the imaginary axis; ``"omega"`` per point, rad/s)
        or ``"real-eigenvalue"`` (a real eigenvalue at zero), and ``"growth_gradient"`` per
        point: the gradient of the real part of the critical eigenvalue in ``(x, y)`` (the mode
        is unstable on the side it points to).
    polygons
        The usable region: ``{"kind": "usable", "source": "continuation" | "grid",
        "points": [[x, y], ...], "holes": [...]}``.
    grid
        Per node (flattened, x fastest): ``x``, ``y``, ``feasible``, ``reason`` (``"ok"``,
        ``"no trim"``, ``"limit:<effector>"``, ``"unstable"``), ``stable``, ``stabilizable``,
        ``within_limits``, ``controls``; and the axes ``xs``, ``ys``, ``shape`` (ny, nx).
    agreement
        Continuation boundary against the grid: ``nodes_far`` (nodes farther than one grid
        spacing from every curve), ``nodes_far_agree`` and ``node_agreement`` (their share
        classified alike by the grid and by the side of the curves they lie on),
        ``curve_points`` / ``curve_points_between`` (active curve points within one spacing of
        a cell with feasible and infeasible corners), ``edges_changed`` / ``edges_covered``
        (grid edges whose feasibility changes, and those with a curve within one spacing).
    """

    model: str
    x: str
    y: str
    x_range: tuple[float, float]
    y_range: tuple[float, float]
    motion: dict[str, Any]
    stuck: dict[str, float]
    free: tuple[str, ...]
    stability: str
    method: str
    curves: list[dict[str, Any]]
    polygons: list[dict[str, Any]]
    grid: dict[str, Any]
    agreement: dict[str, Any] | None
    start: dict[str, float]
    grid_polygons: list[dict[str, Any]] = field(default_factory=list)
    time: float = 0.0
    timings: dict[str, float] = field(default_factory=dict)

    @property
    def status(self) -> int:
        """0: the curves and the grid agree at every far node; 1: some far nodes disagree
        (the result is usable but flagged, see ``agreement``); 2: no agreement was measured
        (no curves traced)."""
        a = self.agreement
        if not a:
            return 2
        return 0 if a.get("nodes_far_agree") == a.get("nodes_far") else 1

    @property
    def success(self) -> bool:
        """An envelope was computed (``status >= 0``; disagreements are flagged by status)."""
        return self.status >= 0

    @property
    def message(self) -> str:
        """The status in words."""
        a = self.agreement or {}
        if self.status == 2:
            return "grid only: no boundary curves were traced, so no agreement was measured"
        far, ok = a.get("nodes_far", 0), a.get("nodes_far_agree", 0)
        if self.status == 0:
            return f"curves and grid agree at all {far} far nodes"
        return f"curves and grid disagree at {far - ok} of {far} far nodes (see agreement)"

    def to_dict(self) -> dict[str, Any]:
        """JSON-serialisable (no NaN; angles in radians)."""
        return jsonable(
            {
                "status": self.status,
                "success": self.success,
                "message": self.message,
                "model": self.model,
                "x": self.x,
                "y": self.y,
                "x_range": list(self.x_range),
                "y_range": list(self.y_range),
                "motion": self.motion,
                "stuck": self.stuck,
                "free": list(self.free),
                "stability": self.stability,
                "method": self.method,
                "start": self.start,
                "curves": self.curves,
                "polygons": self.polygons,
                "grid_polygons": self.grid_polygons,
                "grid": self.grid,
                "agreement": self.agreement,
                "summary": self.summary(),
                "time": self.time,
                "timings": self.timings,
            }
        )

    def plot(self, path: str | None = None, ax: Any = None, title: str | None = None) -> Any:
        """The envelope (see :func:`upsetlab.viz.plots.plot_envelope`); returns the figure."""
        from upsetlab.viz.plots import plot_envelope

        return plot_envelope(self, ax=ax, path=path, title=title)

    def summary(self) -> list[dict[str, Any]]:
        """Where each boundary lies: extent of the active part of every curve."""
        out = []
        for c in self.curves:
            pts = np.asarray(c["points"], dtype=float).reshape(-1, 2)
            act = np.asarray(c["active"], dtype=bool)
            row: dict[str, Any] = {"kind": c["kind"], "label": c.get("label", c["kind"])}
            sel = pts[act] if act.any() else np.zeros((0, 2))
            row["active_points"] = int(act.sum())
            if len(sel):
                row[f"{self.x}_range"] = [float(sel[:, 0].min()), float(sel[:, 0].max())]
                row[f"{self.y}_range"] = [float(sel[:, 1].min()), float(sel[:, 1].max())]
            out.append(row)
        return out


# -- motion and start -------------------------------------------------------------------------
def default_motion(
    model: CompiledModel,
    x: str,
    y: str,
    x_range: tuple[float, float],
    y_range: tuple[float, float],
    stuck: Mapping[str, float] | None,
    altitude: float = 0.0,
    params: Mapping[str, float] | None = None,
) -> SteadyMotion:
    """Level/climb/turn motion regulating ``V, gamma, psi_dot`` and ``beta = 0`` plus ``x, y``.

    ``beta`` is dropped when a stuck effector leaves one free effector fewer (the impaired
    aircraft flies with the sideslip it needs).
    """
    reg: dict[str, float] = {}
    for name, rng in ((x, x_range), (y, y_range)):
        reg[name] = start_value(name, rng)
    if "V" not in reg:
        raise InputError(
            "envelope: V is not an axis; pass a motion (e.g. motions.level(V)) that fixes it"
        )
    for name in _LATERAL_DEFAULTS:
        reg.setdefault(name, 0.0)
    probe = Equilibrium(model, SteadyMotion(regulate=reg, altitude=altitude), params=params,
                        stuck=stuck)  # fmt: skip
    n_free = len(probe.free)
    if len(reg) > n_free and "beta" in reg and "beta" not in (x, y):
        del reg["beta"]
    if len(reg) != n_free:
        raise InputError(
            f"envelope: {len(reg)} regulated set points ({', '.join(reg)}) for {n_free} free "
            "effectors; pass a motion with a square regulated set"
        )
    return SteadyMotion(regulate=reg, altitude=altitude, kind="envelope")


def start_value(name: str, rng: tuple[float, float]) -> float:
    """Start of a continuation over ``rng``: 3/4 up a speed range, else 0 or the middle."""
    lo, hi = rng
    if name == "V":
        return lo + 0.75 * (hi - lo)
    if lo <= 0.0 <= hi:
        return 0.0
    return 0.5 * (lo + hi)


def _check_range(name: str, rng: Any) -> tuple[float, float]:
    try:
        lo, hi = (float(v) for v in rng)
    except (TypeError, ValueError):
        raise InputError(f"{name}: {rng!r} is not a (low, high) pair") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise InputError(f"{name}: {rng!r} is not an interval (low < high)")
    return lo, hi


# -- the front function -------------------------------------------------------------------------
@single_blas_thread()  # small dense work: BLAS threads only slow it down
def envelope(
    model: CompiledModel,
    x: str = "V",
    y: str = "gamma",
    x_range: tuple[float, float] = (60.0, 110.0),
    y_range: tuple[float, float] = (-0.1, 0.1),
    *,
    motion: SteadyMotion | None = None,
    stuck: Mapping[str, float] | None = None,
    params: Mapping[str, float] | None = None,
    grid: tuple[int, int] = (21, 15),
    method: str = "both",
    stability: str = "stabilizable",
    start: tuple[float, float] | None = None,
    progress: Callable[[float, str], None] | None = None,
) -> Envelope:
    """Maneuverability envelope of ``model`` in the plane of set points ``x`` and ``y``.

    Parameters
    ----------
    model
        Compiled model (smooth: table models have kinks that spoil continuation).
    x, y
        Two regulated variables of the motion (``V``, ``gamma``, ``psi_dot``, ``beta``, ...).
    x_range, y_range
        The box.
    motion
        Steady motion regulating ``x`` and ``y`` (its set points of the other regulated
        variables are kept). Default: :func:`default_motion` (``V, gamma, psi_dot, beta = 0``;
        ``beta`` dropped when a stuck effector leaves only three free).
    stuck, params
        Impairments and parameter overrides, as for :func:`upsetlab.analysis.trim.trim`.
    grid
        ``(nx, ny)`` nodes of the grid sweep.
    method
        ``"both"`` (grid sweep and continuation, compared), ``"grid"`` or ``"continuation"``
        (the grid is still swept coarsely: it seeds the curves).
    stability
        ``"stabilizable"`` (unstable modes must be controllable by the free effectors),
        ``"open-loop"`` (every mode of the eight-state ``A`` stable: Hopf and real-eigenvalue
        curves are traced and enter the comparison) or ``"ignore"``.
    start
        ``(x, y)`` of the start trim (default: the motion's set points if in the box, else
        ``V`` at 3/4 of its range and the other axes at 0 or mid-range). The primary trim
        surface is the one through this trim.
    progress
        ``progress(fraction, stage)`` callback (0..1).

    Returns
    -------
    Envelope

    Raises
    ------
    InputError
        For unknown names, empty ranges, non-square motions or no trim at the start.
    """
    from upsetlab.analysis.trim import trim

    t0 = time.perf_counter()
    if method not in METHODS:
        raise InputError(f"method: {method!r} is unknown (expected one of {', '.join(METHODS)})")
    if stability not in STABILITY:
        raise InputError(
            f"stability: {stability!r} is unknown (expected one of {', '.join(STABILITY)})"
        )
    x, y = canonical(x), canonical(y)
    if x == y:
        raise InputError(f"envelope: x and y are both {x!r}")
    x_range = _check_range("x_range", x_range)
    y_range = _check_range("y_range", y_range)
    try:
        nx, ny = (int(v) for v in grid)
    except (TypeError, ValueError):
        raise InputError(f"grid: {grid!r} is not (nx, ny)") from None
    if nx < 3 or ny < 3 or nx * ny > 40000:
        raise InputError(f"grid: {nx}x{ny} nodes (need at least 3x3, at most 40000)")
    stuck = dict(stuck or {})
    if motion is None:
        motion = default_motion(model, x, y, x_range, y_range, stuck, params=params)
    for name in (x, y):
        if name not in motion.regulate:
            raise InputError(
                f"motion: {name!r} is not regulated by {motion!r} (regulated: "
                f"{', '.join(motion.regulate)})"
            )
    if start is None:
        sx = motion.regulate[x] if x_range[0] <= motion.regulate[x] <= x_range[1] else None
        sy = motion.regulate[y] if y_range[0] <= motion.regulate[y] <= y_range[1] else None
        start = (
            start_value(x, x_range) if sx is None else sx,
            start_value(y, y_range) if sy is None else sy,
        )
    eq = Equilibrium(model, motion, params=params, stuck=stuck)
    msg = eq.square_message()
    if msg:
        raise InputError(f"envelope: {msg}")
    plane = Plane(eq, x, y, x_range, y_range)
    xs = np.linspace(x_range[0], x_range[1], nx)
    ys = np.linspace(y_range[0], y_range[1], ny)
    i0 = int(np.argmin(np.abs(xs - start[0])))
    j0 = int(np.argmin(np.abs(ys - start[1])))
    m0 = motion.with_setpoint(x, float(xs[i0])).with_setpoint(y, float(ys[j0]))
    tr = trim(model, m0, params=params, stuck=stuck)
    if not tr.converged:
        raise InputError(
            f"start: no trim at {x} = {xs[i0]:.6g}, {y} = {ys[j0]:.6g} ({tr.message}); give "
            "another start=(x, y) or range"
        )
    y_start, ok, _ = plane.newton(eq.pack(tr.x, tr.u), *plane.to_ab(xs[i0], ys[j0]))
    if not ok:
        raise InputError(f"start: the trim at {x} = {xs[i0]:.6g} did not refine")
    timings: dict[str, float] = {}

    def report(frac: float, stage: str) -> None:
        if progress is not None:
            progress(min(max(frac, 0.0), 1.0), stage)

    t1 = time.perf_counter()
    res = sweep(
        plane, xs, ys, (i0, j0), y_start,
        progress=lambda d, tot, s: report(0.5 * d / tot if method != "grid" else d / tot, s),
    )  # fmt: skip
    timings["grid"] = time.perf_counter() - t1
    grid_data = _grid_dict(plane, res, stability)
    feasible = np.asarray(grid_data["feasible"], dtype=bool).reshape(ny, nx)
    grid_polys = _polygons_from_field(xs, ys, feasible.astype(float) - 0.5, "grid")
    curves: list[dict[str, Any]] = []
    agreement = None
    polygons = grid_polys
    if method != "grid":
        t2 = time.perf_counter()
        curves = _trace_all(plane, res, stability, lambda f: report(0.5 + 0.45 * f, "curves"))
        timings["curves"] = time.perf_counter() - t2
        t3 = time.perf_counter()
        agreement, polygons = _compare(plane, res, curves, feasible, stability)
        timings["compare"] = time.perf_counter() - t3
        for c in curves:
            pts = plane.to_xy(c["ab"][:, 0], c["ab"][:, 1]) if len(c["ab"]) else ([], [])
            c["points"] = np.column_stack(pts).tolist() if len(c["ab"]) else []
            c.pop("ab")
            c.pop("y")
            c.pop("seed_key", None)
            if "grad" in c:
                # growth of the critical mode per unit of x and y (unstable side: positive)
                g = np.asarray(c.pop("grad"), dtype=float).reshape(-1, 2)
                c["growth_gradient"] = (g / np.array([plane.wx, plane.wy])).tolist()
    report(1.0, "done")
    return Envelope(
        model=model.name,
        x=x,
        y=y,
        x_range=x_range,
        y_range=y_range,
        motion=motion.to_dict(),
        stuck={k: float(v) for k, v in stuck.items()},
        free=tuple(eq.free),
        stability=stability,
        method=method,
        curves=curves,
        polygons=polygons,
        grid=grid_data,
        agreement=agreement,
        start={x: float(xs[i0]), y: float(ys[j0])},
        grid_polygons=grid_polys,
        time=time.perf_counter() - t0,
        timings=timings,
    )


# -- grid classification ------------------------------------------------------------------------
def _feasible(node: NodeInfo | None, stability: str) -> tuple[bool, str]:
    if node is None:
        return False, "no trim"
    worst = node.worst_limit()
    if worst is not None:
        return False, f"limit:{worst}"
    if stability == "stabilizable" and not node.stabilizable:
        return False, "unstable"
    if stability == "open-loop" and not node.stable:
        return False, "unstable"
    return True, "ok"


def _grid_dict(plane: Plane, res: GridResult, stability: str) -> dict[str, Any]:
    gx, gy, feas, reason, stable, stabz, within, controls = [], [], [], [], [], [], [], []
    for j, yv in enumerate(res.ys):
        for i, xv in enumerate(res.xs):
            node = res.info[j][i]
            ok, why = _feasible(node, stability)
            gx.append(float(xv))
            gy.append(float(yv))
            feas.append(ok)
            reason.append(why)
            stable.append(None if node is None else node.stable)
            stabz.append(None if node is None else node.stabilizable)
            within.append(None if node is None else node.within_limits)
            controls.append(
                None
                if node is None
                else {n: float(node.y[NS + k]) for k, n in enumerate(plane.free)}
            )
    return {
        "x": gx,
        "y": gy,
        "feasible": feas,
        "reason": reason,
        "stable": stable,
        "stabilizable": stabz,
        "within_limits": within,
        "controls": controls,
        "xs": res.xs.tolist(),
        "ys": res.ys.tolist(),
        "shape": [len(res.ys), len(res.xs)],
        "nodes_solved": res.nodes_solved,
    }


# -- curves ---------------------------------------------------------------------------------------
def _edges(nx: int, ny: int):
    for j in range(ny):
        for i in range(nx):
            if i + 1 < nx:
                yield (i, j), (i + 1, j), "a"
            if j + 1 < ny:
                yield (i, j), (i, j + 1), "b"


def _grid_units(plane: Plane, ab: np.ndarray, nx: int, ny: int) -> np.ndarray:
    return np.asarray(ab, dtype=float).reshape(-1, 2) * np.array([nx - 1, ny - 1])


def _trace_all(
    plane: Plane, res: GridResult, stability: str, progress: Callable[[float], None]
) -> list[dict[str, Any]]:
    nx, ny = res.xs.size, res.ys.size
    A = (res.xs - plane.x_range[0]) / plane.wx
    B = (res.ys - plane.y_range[0]) / plane.wy
    info = res.info
    # seeds: edges where a constraint changes on the grid
    seeds: dict[str, list[tuple]] = {}
    for (i, j), (k, m), along in _edges(nx, ny):
        p, q = info[j][i], info[m][k]
        mid = np.array([(i + k) / 2, (j + m) / 2])
        if (p is None) != (q is None):
            src, (si, sj), (ti, tj) = (p, (i, j), (k, m)) if p is not None else (q, (k, m), (i, j))
            d = 1 if (tj - sj if along == "b" else ti - si) > 0 else -1
            seeds.setdefault("fold", []).append((mid, src, (si, sj), along, d))
        elif p is not None and q is not None:
            for key in p.margins:
                m0, m1 = p.margins[key], q.margins[key]
                if (m0 >= 0) != (m1 >= 0):
                    t = m0 / (m0 - m1)
                    yi = p.y + t * (q.y - p.y)
                    ab = (A[i] + t * (A[k] - A[i]), B[j] + t * (B[m] - B[j]))
                    seeds.setdefault(key, []).append((mid, yi, ab, along))
    if stability == "open-loop":
        for key, lst in _stability_seeds(res, A, B).items():
            seeds[key] = lst
    total = sum(len(v) for v in seeds.values()) or 1
    done = 0
    curves: list[dict[str, Any]] = []
    for key, lst in seeds.items():
        covered = np.zeros(len(lst), dtype=bool)
        mids = np.array([s[0] for s in lst])
        tries = 0
        is_stab = key.startswith("stability:")
        for idx, seed in enumerate(lst):
            done += 1
            progress(done / total)
            if covered[idx] or tries >= (_STABILITY_TRIES if is_stab else 8):
                continue
            tries += 1
            if is_stab:
                crossing = key.split(":", 1)[1]
                _, src, ab_p, ab_q, along = seed
                found = ec.locate_stability(plane, src.y, ab_p, ab_q, along, crossing)
                if found is None or _on_traced(plane, curves, key, found["ab"], nx, ny):
                    covered[idx] = True
                    continue
                curve = ec.trace_stability(plane, found, crossing, along, res.sign)
                curve["label"] = "Hopf" if crossing == "hopf" else "real eigenvalue"
                if len(curve["ab"]) < 2:
                    covered[idx] = True
                    continue
                # an edge is covered only when the curve crosses it (curves of stability
                # changes can run closer together than one grid spacing)
                g = _grid_units(plane, curve["ab"], nx, ny)
                ends = np.array([[s[2], s[3]] for s in lst])
                e0 = _grid_units(plane, ends[:, 0], nx, ny)
                e1 = _grid_units(plane, ends[:, 1], nx, ny)
                hit = np.array(
                    [ec.crossings(p0, p1[None], [g])[0] > 0 for p0, p1 in zip(e0, e1, strict=True)]
                )
                covered |= hit
                covered[idx] = True
                curve["constraint"] = "stability"
                curve["seed_key"] = key
                curves.append(curve)
                continue
            if key == "fold":
                _, src, (si, sj), along, d = seed
                found = ec.locate_fold(plane, src.y, (A[si], B[sj]), along, d)
                if found is None:
                    covered[idx] = True
                    continue
                curve = ec.trace_fold(plane, found, along)
                curve["label"] = "fold"
            else:
                _, yi, ab, along = seed
                eff, which = key.split(":")
                jj = plane.free.index(eff)
                unknown = "b" if along == "b" else "a"
                curve = ec.trace_limit(plane, jj, which, yi, ab, unknown, res.sign)
                curve["label"] = f"{eff} {which}"
            if len(curve["ab"]) < 2:
                covered[idx] = True
                continue
            near = ec.distance_to_polylines(mids, [_grid_units(plane, curve["ab"], nx, ny)])
            covered |= near <= 1.0
            covered[idx] = True
            curve["constraint"] = key
            curves.append(curve)
    for c in curves:
        _mark_active(plane, c, stability, res.sign)
    return curves


#: Curves traced at most per kind of stability crossing.
_STABILITY_TRIES = 12


def _on_traced(
    plane: Plane, curves: list[dict[str, Any]], key: str, ab: tuple[float, float], nx: int, ny: int
) -> bool:
    """Whether a located crossing lies on a curve already traced from the same kind of seed."""
    lines = [_grid_units(plane, c["ab"], nx, ny) for c in curves if c.get("seed_key") == key]
    if not lines:
        return False
    d = ec.distance_to_polylines(_grid_units(plane, np.array([ab]), nx, ny), lines)
    return bool(d[0] < 0.02)


def _mode_counts(ev: np.ndarray) -> tuple[int, int, float]:
    """Unstable eigenvalues (all, complex) and the sign of ``det A`` (product of eigenvalues)."""
    nu, nc = count_unstable(ev)
    return nu, nc, float(np.sign(np.prod(ev).real))


def _stability_seeds(res: GridResult, A: np.ndarray, B: np.ndarray) -> dict[str, list[tuple]]:
    """Grid edges where a real eigenvalue (``det A`` changes sign) or a complex pair (the
    unstable complex eigenvalues change, more than a real crossing explains) crosses."""
    nx, ny = res.xs.size, res.ys.size
    out: dict[str, list[tuple]] = {}
    for (i, j), (k, m), along in _edges(nx, ny):
        p, q = res.info[j][i], res.info[m][k]
        if p is None or q is None:
            continue
        (nu0, nc0, d0), (nu1, nc1, d1) = _mode_counts(p.eigenvalues), _mode_counts(q.eigenvalues)
        mid = np.array([(i + k) / 2, (j + m) / 2])
        real = d0 != d1
        seed = (mid, p, (A[i], B[j]), (A[k], B[m]), along)
        if real:
            out.setdefault("stability:real-eigenvalue", []).append(seed)
        flip = hopf_test_sign(p.eigenvalues) != hopf_test_sign(q.eigenvalues)
        if nc0 != nc1 and (abs(nu1 - nu0) - int(real) >= 1 or flip):
            out.setdefault("stability:hopf", []).append(seed)
    return out


def _mark_active(plane: Plane, curve: dict[str, Any], stability: str, sign: float) -> None:
    """Active where the other constraints hold (the curve bounds the usable region there)."""
    ab, ys = curve["ab"], curve["y"]
    act = []
    key = curve["constraint"]
    for (a, b), yy in zip(ab, ys, strict=True):
        inside = -1e-9 <= a <= 1 + 1e-9 and -1e-9 <= b <= 1 + 1e-9
        if not inside:
            act.append(False)
            continue
        _, J = plane.fj(yy, float(a), float(b))
        node = plane.analyse(yy, J)
        ok = all(m >= -1e-7 for k, m in node.margins.items() if k != key)
        if key != "fold":
            ok = ok and node.det_sign == sign
        if key == "stability":
            # on the curve the crossing pair (or eigenvalue) is neutral: active where every
            # other mode is stable
            ok = ok and node.stable
        if stability == "stabilizable":
            ok = ok and node.stabilizable
        elif stability == "open-loop":
            ok = ok and node.stable
        act.append(bool(ok))
    curve["active"] = act


# -- comparison and polygons ---------------------------------------------------------------------
def _predict(
    plane: Plane,
    res: GridResult,
    curves: list[dict[str, Any]],
    pts_ab: np.ndarray,
    stability: str = "stabilizable",
) -> np.ndarray:
    """Feasibility implied by the curves: the start's status flipped at each crossing.

    Effector limits and the fold flip at every crossing of their curves (parity). With
    ``stability="open-loop"`` the number of unstable eigenvalues is the start's changed at each
    crossing of a stability curve by the eigenvalues it moves (2 at a Hopf curve, 1 at a real
    one), with the sign of the side entered (the curves carry which side is unstable): plain
    parity would be wrong where the region of one unstable mode overlaps another's.
    """
    nx, ny = res.xs.size, res.ys.size
    i0, j0 = res.start
    origin = np.array([i0, j0], dtype=float)
    pts = _grid_units(plane, pts_ab, nx, ny)
    start = res.info[j0][i0]
    assert start is not None
    ok = np.ones(len(pts), dtype=bool)
    if stability == "open-loop":
        stab = [c for c in curves if c["constraint"] == "stability"]
        lines = [_grid_units(plane, c["ab"], nx, ny) for c in stab]
        weights = [
            ec.segment_weights(g, np.asarray(c["grad"]) / np.array([nx - 1, ny - 1]),
                               ec.CROSSINGS[c["crossing"]])
            for g, c in zip(lines, stab, strict=True)
        ]  # fmt: skip
        n_unstable = _mode_counts(start.eigenvalues)[0]
        count = n_unstable + ec.signed_crossings(origin, pts, lines, weights)
        ok &= count <= 0.5
    keys = {c["constraint"] for c in curves} - {"stability"}
    for key in keys:
        lines = [_grid_units(plane, c["ab"], nx, ny) for c in curves if c["constraint"] == key]
        # pieces of one boundary traced from different seeds may overlap where one stopped at
        # an event: a crossing of both within 0.05 grid spacings counts once
        flips = ec.crossings(origin, pts, lines, merge=0.05) % 2 == 1
        st0 = True if key == "fold" else start.margins[key] >= 0
        ok &= np.where(flips, not st0, st0)
    for key, m in start.margins.items():
        if key not in keys and m < 0:
            ok[:] = False
    return ok


def _compare(
    plane: Plane,
    res: GridResult,
    curves: list[dict[str, Any]],
    feasible: np.ndarray,
    stability: str,
) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    nx, ny = res.xs.size, res.ys.size
    A = (res.xs - plane.x_range[0]) / plane.wx
    B = (res.ys - plane.y_range[0]) / plane.wy
    aa, bb = np.meshgrid(A, B)
    nodes_ab = np.column_stack([aa.ravel(), bb.ravel()])
    lines_all = [_grid_units(plane, c["ab"], nx, ny) for c in curves]
    dist = ec.distance_to_polylines(_grid_units(plane, nodes_ab, nx, ny), lines_all)
    pred = _predict(plane, res, curves, nodes_ab, stability)
    far = dist > 1.0
    agree = pred == feasible.ravel()
    # active curve points: between feasible and infeasible nodes (within one spacing)
    f = feasible
    mixed = ~(
        (f[:-1, :-1] == f[1:, :-1]) & (f[:-1, :-1] == f[:-1, 1:]) & (f[:-1, :-1] == f[1:, 1:])
    )
    npts = nbetween = 0
    for c in curves:
        act = np.asarray(c["active"], dtype=bool)
        if not act.any():
            continue
        g = _grid_units(plane, c["ab"][act], nx, ny)
        for gx, gy in g:
            npts += 1
            ci = int(min(max(math.floor(gx), 0), nx - 2))
            cj = int(min(max(math.floor(gy), 0), ny - 2))
            blk = mixed[max(cj - 1, 0) : cj + 2, max(ci - 1, 0) : ci + 2]
            nbetween += bool(blk.any())
    # grid edges whose feasibility changes: is a curve within one spacing?
    mids = []
    for (i, j), (k, m), _ in _edges(nx, ny):
        if f[j, i] != f[m, k]:
            mids.append(((i + k) / 2, (j + m) / 2))
    active_lines = []
    for c in curves:
        act = np.asarray(c["active"], dtype=bool)
        g = _grid_units(plane, c["ab"], nx, ny)
        for sl in _runs(act):
            seg = g[max(sl.start - 1, 0) : sl.stop + 1]
            active_lines.append(seg)
    ecov = 0
    if mids:
        d_e = ec.distance_to_polylines(np.array(mids), active_lines)
        ecov = int(np.sum(d_e <= 1.0))
    agreement = {
        "nodes": int(nx * ny),
        "nodes_far": int(far.sum()),
        "nodes_far_agree": int((agree & far).sum()),
        "node_agreement": float((agree & far).sum() / max(int(far.sum()), 1)),
        "nodes_agree_all": int(agree.sum()),
        "curve_points": int(npts),
        "curve_points_between": int(nbetween),
        "edges_changed": len(mids),
        "edges_covered": ecov,
        "disagreeing_far_nodes": [
            [float(res.xs[k % nx]), float(res.ys[k // nx])] for k in np.flatnonzero(far & ~agree)
        ],
    }
    polys = _continuation_polygons(plane, res, curves, active_lines, stability)
    return agreement, polys


def _runs(mask: np.ndarray) -> list[slice]:
    out, start = [], None
    for k, v in enumerate(mask):
        if v and start is None:
            start = k
        if not v and start is not None:
            out.append(slice(start, k))
            start = None
    if start is not None:
        out.append(slice(start, len(mask)))
    return out


def _continuation_polygons(plane, res, curves, active_lines, stability, factor: int = 4):
    """Polygons of the region the curves imply, on a raster ``factor`` times the grid."""
    nx, ny = res.xs.size, res.ys.size
    fa = np.linspace(0.0, 1.0, factor * (nx - 1) + 1)
    fb = np.linspace(0.0, 1.0, factor * (ny - 1) + 1)
    aa, bb = np.meshgrid(fa, fb)
    pts = np.column_stack([aa.ravel(), bb.ravel()])
    ok = _predict(plane, res, curves, pts, stability)
    d = ec.distance_to_polylines(_grid_units(plane, pts, nx, ny), active_lines)
    d = np.where(np.isfinite(d), d, 1.0) + 1e-3
    field_ = np.where(ok, d, -d).reshape(aa.shape)
    xs, ys = plane.to_xy(fa, fb)
    return _polygons_from_field(np.asarray(xs), np.asarray(ys), field_, "continuation")


def _polygons_from_field(xs, ys, field_: np.ndarray, source: str) -> list[dict[str, Any]]:
    """Filled polygons of ``field_ > 0`` (contourpy), outer rings with their holes."""
    import contourpy

    if not np.any(field_ > 0):
        return []
    gen = contourpy.contour_generator(
        x=np.asarray(xs), y=np.asarray(ys), z=np.asarray(field_, dtype=float),
        fill_type=contourpy.FillType.OuterOffset,
    )  # fmt: skip
    points, offsets = gen.filled(0.0, float(np.max(field_)) + 1.0)
    out = []
    for pts, off in zip(points, offsets, strict=True):
        rings = [pts[off[k] : off[k + 1]] for k in range(len(off) - 1)]
        out.append(
            {
                "kind": "usable",
                "source": source,
                "points": rings[0].tolist(),
                "holes": [r.tolist() for r in rings[1:]],
            }
        )
    return out


__all__ = ["Envelope", "default_motion", "envelope", "start_value"]
