"""The grid part of a maneuverability envelope: one plane of two set points, solved node by node.

:class:`Plane` holds the trim equations ``F(y; a, b) = 0`` of one steady motion with two of its
set points free (``a`` on the horizontal axis, ``b`` on the vertical one, both *normalised* to
``[0, 1]`` over the box so that continuation steps treat them alike), a fast damped Newton
solver, and the classification of a solved node (effector limits, open-loop stability,
stabilizability by the PBH test at every unstable eigenvalue with the free effectors' columns
of ``B``).

:func:`sweep` fills the grid by natural continuation from node to node (a flood fill from the
start trim, each node solved from an already solved neighbour, with sub-steps when Newton
fails) and keeps only the *primary sheet*: solutions reached continuously whose Jacobian
determinant has the sign of the start trim's. A node beyond the first fold (where that
determinant changes sign) has no trim on this sheet ("no trim").
"""

from __future__ import annotations

import heapq
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from upsetlab.analysis.equilibrium import UNKNOWN_STATES, Equilibrium
from upsetlab.analysis.zeros import pbh_controllability
from upsetlab.stability import STABILITY_TOL as _STABILITY_TOL
from upsetlab.stability import unstable_mask

#: The one stability convention (:mod:`upsetlab.stability`): re-exported for callers.
STABILITY_TOL = _STABILITY_TOL
#: Relative PBH measure below which a mode counts as uncontrollable.
PBH_TOL = 1e-6

NS = len(UNKNOWN_STATES)


@dataclass
class NodeInfo:
    """What is known at one solved point of the plane."""

    y: np.ndarray
    det_sign: float
    margins: dict[str, float]  # "<effector>:max" / ":min" -> signed margin / span (>= 0 ok)
    eigenvalues: np.ndarray
    stable: bool
    stabilizable: bool
    pbh: float  # smallest PBH measure over the unstable modes (1.0 when stable)

    @property
    def within_limits(self) -> bool:
        return all(m >= -1e-9 for m in self.margins.values())

    def worst_limit(self) -> str | None:
        """Effector most beyond its limits (None when all are within)."""
        bad = {k: m for k, m in self.margins.items() if m < -1e-9}
        if not bad:
            return None
        return min(bad, key=bad.get).split(":")[0]


class Plane:
    """The trim equations of ``motion`` with set points ``x`` and ``y`` as free parameters.

    Parameters
    ----------
    eq
        The equilibrium (:class:`~upsetlab.analysis.equilibrium.Equilibrium`) of a motion that
        regulates both ``x`` and ``y``.
    x, y
        Names of the two set points (canonical).
    x_range, y_range
        The box; parameters are normalised as ``a = (x - x_lo) / (x_hi - x_lo)``.
    """

    def __init__(
        self,
        eq: Equilibrium,
        x: str,
        y: str,
        x_range: tuple[float, float],
        y_range: tuple[float, float],
    ) -> None:
        self.eq = eq
        self.x, self.y = x, y
        self.ix = eq.regulated.index(x)
        self.iy = eq.regulated.index(y)
        self.x_range = (float(x_range[0]), float(x_range[1]))
        self.y_range = (float(y_range[0]), float(y_range[1]))
        self.wx = self.x_range[1] - self.x_range[0]
        self.wy = self.y_range[1] - self.y_range[0]
        self.n = eq.n_y
        self.free = eq.free
        self.y_scale = np.asarray(eq.y_scale, dtype=float)
        self.eq_scale = np.asarray(eq.eq_scale, dtype=float)
        self.limits = {}
        for name in eq.free:
            e = eq.model.spec.effector(name)
            self.limits[name] = (float(e.min), float(e.max))
        # CasADi: F(y, a, b) with normalised a, b
        a = ca.SX.sym("a")
        b = ca.SX.sym("b")
        zs = ca.SX(ca.DM(eq.setpoints))
        zs[self.ix] = self.x_range[0] + self.wx * a
        zs[self.iy] = self.y_range[0] + self.wy * b
        F = eq.fun(eq._y, zs, ca.DM(eq.u_given), ca.DM(eq.p))
        self.F_expr, self.a_sym, self.b_sym = F, a, b
        #: F(y, a, b): continuation in a (args = (b,))
        self.G_ab = ca.Function("G_ab", [eq._y, a, b], [F])
        #: F(y, b, a): continuation in b (args = (a,))
        self.G_ba = ca.Function("G_ba", [eq._y, b, a], [F])
        self._zs = np.asarray(eq.setpoints, dtype=float).copy()
        self._stab_funs: tuple[ca.Function, ca.Function] | None = None

    # -- open-loop stability matrix ---------------------------------------------------------------
    def stability_functions(self) -> tuple[ca.Function, ca.Function]:
        """``(A_s, F_p)``: CasADi functions of ``(y, a, b)`` (built once).

        ``A_s`` is the open-loop matrix of the eight states (heading dropped) in scaled states
        (``S^-1 A S`` with ``S = diag(y_scale[:8])``: the same eigenvalues as ``A``, vectors of
        balanced size); ``F_p = dF/d(a, b)`` (n x 2) of the scaled trim equations.
        """
        if self._stab_funs is None:
            y = self.eq._y
            sx = self.y_scale[:NS]
            Fx = ca.jacobian(self.F_expr[:NS], y)[:, :NS]
            As = ca.diag(ca.DM(self.eq_scale[:NS] / sx)) @ Fx @ ca.diag(ca.DM(sx))
            Fp = ca.jacobian(self.F_expr, ca.vertcat(self.a_sym, self.b_sym))
            self._stab_funs = (
                ca.Function("A_ab", [y, self.a_sym, self.b_sym], [ca.densify(As)]),
                ca.Function("Fp_ab", [y, self.a_sym, self.b_sym], [ca.densify(Fp)]),
            )
        return self._stab_funs

    def stability_matrix(self, y: np.ndarray, a: float, b: float) -> np.ndarray:
        """The scaled open-loop matrix ``A_s`` (8 x 8) at a point."""
        return np.asarray(self.stability_functions()[0](y, a, b))

    # -- parameters ------------------------------------------------------------------------------
    def to_ab(self, xv: float, yv: float) -> tuple[float, float]:
        return (xv - self.x_range[0]) / self.wx, (yv - self.y_range[0]) / self.wy

    def to_xy(self, a: Any, b: Any) -> tuple[Any, Any]:
        return self.x_range[0] + self.wx * np.asarray(a), self.y_range[0] + self.wy * np.asarray(b)

    def zs(self, a: float, b: float) -> np.ndarray:
        z = self._zs.copy()
        z[self.ix], z[self.iy] = self.to_xy(a, b)
        return z

    def fj(self, y: np.ndarray, a: float, b: float) -> tuple[np.ndarray, np.ndarray]:
        """Scaled residual and Jacobian at normalised parameters ``(a, b)``."""
        F, J = self.eq.residual_jacobian(y, zs=self.zs(a, b))
        return np.ravel(F), np.asarray(J)

    def det_sign(self, J: np.ndarray) -> float:
        sign, _ = np.linalg.slogdet(J * self.y_scale[None, :])
        return float(sign)

    def det_value(self, y: np.ndarray, a: float, b: float) -> float:
        """Determinant of the column-scaled Jacobian (continuous; zero at folds)."""
        _, J = self.fj(y, a, b)
        return float(np.linalg.det(J * self.y_scale[None, :]))

    # -- Newton ----------------------------------------------------------------------------------
    def newton(
        self, y0: np.ndarray, a: float, b: float, *, maxit: int = 25, max_step: float = 0.3
    ) -> tuple[np.ndarray, bool, np.ndarray | None]:
        """Damped Newton on the scaled system; returns ``(y, converged, J)``."""
        y = np.array(y0, dtype=float)
        J = None
        for _ in range(maxit):
            F, J = self.fj(y, a, b)
            if not (np.all(np.isfinite(F)) and np.all(np.isfinite(J))):
                return y, False, None
            if float(np.linalg.norm(F)) < 1e-10:
                return y, True, J
            try:
                dy = np.linalg.solve(J, -F)
            except np.linalg.LinAlgError:
                return y, False, None
            s = float(np.max(np.abs(dy / self.y_scale)))
            if not np.isfinite(s):
                return y, False, None
            if s > max_step:
                dy *= max_step / s
            y = y + dy
        F, J = self.fj(y, a, b)
        return y, bool(np.linalg.norm(F) < 1e-9), J

    # -- classification --------------------------------------------------------------------------
    def analyse(self, y: np.ndarray, J: np.ndarray) -> NodeInfo:
        """Limits, stability and stabilizability of a solved point."""
        A = J[:NS, :NS] * self.eq_scale[:NS, None]
        B = J[:NS, NS:] * self.eq_scale[:NS, None]
        ev = np.linalg.eigvals(A)
        ev = ev[np.argsort(-ev.real, kind="stable")]
        unstable = ev[unstable_mask(ev)]
        # PBH on the scaled system (states by their scales, effectors by their ranges)
        sx = self.y_scale[:NS]
        su = self.y_scale[NS:]
        As = A * sx[None, :] / sx[:, None]
        Bs = B * su[None, :] / sx[:, None]
        pbh = 1.0
        for lam in unstable:
            pbh = min(pbh, pbh_controllability(As, Bs, complex(lam)))
        margins = {}
        for j, name in enumerate(self.free):
            lo, hi = self.limits[name]
            span = hi - lo
            u = float(y[NS + j])
            margins[f"{name}:max"] = (hi - u) / span
            margins[f"{name}:min"] = (u - lo) / span
        return NodeInfo(
            y=np.array(y, dtype=float),
            det_sign=self.det_sign(J),
            margins=margins,
            eigenvalues=ev,
            stable=bool(unstable.size == 0),
            stabilizable=bool(pbh > PBH_TOL),
            pbh=float(pbh),
        )

    def advance(
        self,
        y0: np.ndarray,
        ab0: tuple[float, float],
        ab1: tuple[float, float],
        sign: float,
        *,
        max_split: int = 8,
        max_jump: float = 0.25,
    ) -> tuple[np.ndarray, np.ndarray] | None:
        """Natural continuation from a solution at ``ab0`` to ``ab1`` on the same sheet.

        Splits the step (1, 2, 4, ... ``max_split`` sub-steps) until every sub-step converges,
        moves the unknowns by at most ``max_jump`` (scaled) and keeps the determinant sign
        ``sign``. Returns ``(y, J)`` at ``ab1`` or None.
        """
        k = 1
        while k <= max_split:
            y = np.array(y0, dtype=float)
            ok = True
            J = None
            for i in range(1, k + 1):
                t = i / k
                a = ab0[0] + t * (ab1[0] - ab0[0])
                b = ab0[1] + t * (ab1[1] - ab0[1])
                y1, conv, J = self.newton(y, a, b, maxit=15)
                if (
                    not conv
                    or J is None
                    or float(np.max(np.abs((y1 - y) / self.y_scale))) > max_jump
                    or self.det_sign(J) != sign
                ):
                    ok = False
                    break
                y = y1
            if ok and J is not None:
                return y, J
            k *= 2
        return None


@dataclass
class GridResult:
    """Nodes of the sweep: ``info[j][i]`` at ``(xs[i], ys[j])`` (None: no trim on the sheet)."""

    xs: np.ndarray
    ys: np.ndarray
    info: list[list[NodeInfo | None]]
    start: tuple[int, int]
    sign: float
    nodes_solved: int = 0
    extra: dict[str, Any] = field(default_factory=dict)


def sweep(
    plane: Plane,
    xs: np.ndarray,
    ys: np.ndarray,
    start: tuple[int, int],
    y_start: np.ndarray,
    progress: Callable[[int, int, str], None] | None = None,
) -> GridResult:
    """Flood-fill the grid from the solved node ``start`` = (i, j) with unknowns ``y_start``.

    Nodes are taken nearest-first (in grid steps) from the start; each is solved from its
    solved neighbours (nearest first) by :meth:`Plane.advance`.
    """
    nx, ny = xs.size, ys.size
    A = (xs - plane.x_range[0]) / plane.wx
    B = (ys - plane.y_range[0]) / plane.wy
    i0, j0 = start
    _, J0 = plane.fj(y_start, A[i0], B[j0])
    sign = plane.det_sign(J0)
    info: list[list[NodeInfo | None]] = [[None] * nx for _ in range(ny)]
    info[j0][i0] = plane.analyse(y_start, J0)
    tried: set[tuple[int, int]] = {(i0, j0)}
    heap: list[tuple[float, int, int]] = []

    def push_neighbours(i: int, j: int) -> None:
        for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            ii, jj = i + di, j + dj
            if 0 <= ii < nx and 0 <= jj < ny and (ii, jj) not in tried:
                tried.add((ii, jj))
                heapq.heappush(heap, (float(np.hypot(ii - i0, jj - j0)), ii, jj))

    push_neighbours(i0, j0)
    done, total = 1, nx * ny
    solved = 1
    attempted: dict[tuple[int, int], set[tuple[int, int]]] = {}

    def attempt(i: int, j: int, limit: int) -> bool:
        nbrs = []
        for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)):
            ii, jj = i + di, j + dj
            if (
                0 <= ii < nx
                and 0 <= jj < ny
                and info[jj][ii] is not None
                and (ii, jj) not in attempted.setdefault((i, j), set())
            ):
                nbrs.append((abs(di) + abs(dj), ii, jj))
        nbrs.sort()
        for _, ii, jj in nbrs[:limit]:
            attempted[(i, j)].add((ii, jj))
            src = info[jj][ii]
            assert src is not None
            res = plane.advance(src.y, (A[ii], B[jj]), (A[i], B[j]), sign)
            if res is not None:
                info[j][i] = plane.analyse(*res)
                return True
        return False

    while heap:
        _, i, j = heapq.heappop(heap)
        done += 1
        if attempt(i, j, 2):
            solved += 1
            push_neighbours(i, j)
        if progress is not None:
            progress(done, total, "grid")
    # a node solved late may reach a neighbour that failed from the others
    for _ in range(3):
        changed = False
        for j in range(ny):
            for i in range(nx):
                if info[j][i] is None and (i, j) in attempted and attempt(i, j, 1):
                    solved += 1
                    changed = True
        if not changed:
            break
    return GridResult(xs=xs, ys=ys, info=info, start=start, sign=sign, nodes_solved=solved)
