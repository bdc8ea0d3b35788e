"""DAVE-ML ungridded (scattered-data) tables as gridded tables or simplex interpolants.

An S-119 ``ungriddedTableDef`` lists ``dataPoint`` tuples ``x_1, ..., x_n, y`` (independent
values in the order of the function's ``independentVarRef`` elements, then the dependent
value). S-119 does not prescribe the interpolation; the usual one (DST's Janus, the reference
S-119 interpreter) is linear on a Delaunay triangulation of the points. Here:

* points that form a **full tensor grid** (every combination of the distinct values on each
  axis present exactly once) become a gridded table with the same node values - multilinear
  between the nodes, exactly what the same data as a ``griddedTableDef`` means (inside a cell
  this differs from a simplex interpolation by the cell's twist term; a 1-D table is the same
  either way);
* other points are triangulated (``scipy.spatial.Delaunay``, coordinates scaled to the unit
  box first, as Janus does) and the piecewise-linear interpolant is written as an
  **expression tree** of the existing operations (affine barycentric coordinates, ``min``,
  comparisons, ``piecewise``), so it compiles with CasADi, vectorizes with NumPy, prints with
  SymPy and exports to C/FMU/DAVE-ML like any other calculation. Selection rule: the simplex
  whose smallest barycentric coordinate is largest - inside the hull that is the simplex
  containing the point (neighbours sharing a face agree on it), so the interpolant is exact
  and continuous there; outside the hull it extrapolates linearly from the simplex the point
  is least outside of (continuous except where that choice switches).

Inputs are clamped to the ``independentVarRef`` ``min``/``max`` (or the points' bounding box)
when ``extrapolate="neither"``; with ``"both"`` they are not.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from upsetlab.errors import SpecFileError


def full_grid(points: np.ndarray, values: np.ndarray):
    """``(breakpoints, values in C order)`` if the points are a full tensor grid, else None."""
    axes = [np.unique(points[:, k]) for k in range(points.shape[1])]
    if int(np.prod([len(a) for a in axes])) != len(points):
        return None
    idx = np.column_stack([np.searchsorted(a, points[:, k]) for k, a in enumerate(axes)])
    flat = np.ravel_multi_index(idx.T, [len(a) for a in axes])
    if len(np.unique(flat)) != len(points):
        return None
    grid = np.empty(len(points))
    grid[flat] = values
    return [a.tolist() for a in axes], grid.reshape([len(a) for a in axes])


def triangulate(points: np.ndarray, where: str) -> list[np.ndarray]:
    """Delaunay simplices of ``points`` (index arrays), on coordinates scaled to the unit box."""
    from scipy.spatial import Delaunay, QhullError

    lo, hi = points.min(axis=0), points.max(axis=0)
    if np.any(hi <= lo):
        k = int(np.argmax(hi <= lo))
        raise SpecFileError(f"{where}: every point has the same value on axis {k + 1}")
    scaled = (points - lo) / (hi - lo)
    try:
        tri = Delaunay(scaled, qhull_options="Qbb Qc Qz Q12" if points.shape[1] > 4 else "Qbb Qc")
    except QhullError as exc:
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else "degenerate"
        raise SpecFileError(f"{where}: points cannot be triangulated ({first})") from None
    out = []
    for s in tri.simplices:
        m = np.vstack([points[s].T, np.ones(len(s))])
        if abs(np.linalg.det(m)) > 1e-12 * np.prod(hi - lo):
            out.append(np.asarray(s))
    if not out:
        raise SpecFileError(f"{where}: points span no volume (all simplices degenerate)")
    return out


def barycentric_rows(points: np.ndarray, simplex: np.ndarray) -> np.ndarray:
    """Rows ``[a_1..a_n, b]`` of the affine barycentric coordinates of a simplex:
    ``lambda_i(x) = a_i . x + b_i``."""
    m = np.vstack([points[simplex].T, np.ones(len(simplex))])
    inv = np.linalg.inv(m)  # lambda = inv @ [x; 1]
    return inv


def simplex_expression(points: np.ndarray, values: np.ndarray, args: Sequence[Any],
                       prefix: str, where: str) -> tuple[list[tuple[str, Any]], Any]:  # fmt: skip
    """Definitions ``[(name, node), ...]`` and the result node of the simplex interpolant.

    ``args`` are the expression nodes of the independent variables. Each simplex ``j`` gives
    ``m_j = min_i lambda_i`` and ``v_j = sum_i lambda_i y_i`` (both affine in x except the
    min); a running selection keeps the value of the largest ``m`` (one definition per step,
    so the tree stays shallow however many simplices there are).
    """
    n = points.shape[1]
    simplices = triangulate(points, where)
    defs: list[tuple[str, Any]] = []
    for k in range(n):
        defs.append((f"{prefix}_x{k}", args[k]))
    xs = [{"var": f"{prefix}_x{k}"} for k in range(n)]
    best_m = best_v = None
    for j, s in enumerate(simplices):
        inv = barycentric_rows(points, s)
        lams = []
        for i in range(n + 1):
            terms: list[Any] = [float(inv[i, n])]
            terms += [{"op": "times", "args": [float(inv[i, k]), xs[k]]} for k in range(n)]
            lams.append({"op": "plus", "args": terms})
        # value: affine, so collect its coefficients directly
        coef = inv.T @ values[s]  # v(x) = coef[:n] . x + coef[n]
        v = {"op": "plus", "args": [float(coef[n])] + [
            {"op": "times", "args": [float(coef[k]), xs[k]]} for k in range(n)]}  # fmt: skip
        m = {"op": "min", "args": lams}
        mname, vname = f"{prefix}_m{j}", f"{prefix}_v{j}"
        if best_m is None:
            defs += [(mname, m), (vname, v)]
        else:
            defs.append((f"{prefix}_mj{j}", m))
            better = {"op": "gt", "args": [{"var": f"{prefix}_mj{j}"}, best_m]}
            defs.append((vname, {"op": "piecewise", "args": [v, better, best_v]}))
            defs.append((mname, {"op": "max", "args": [{"var": f"{prefix}_mj{j}"}, best_m]}))
        best_m, best_v = {"var": mname}, {"var": vname}
    assert best_v is not None
    return defs, best_v


def parse_points(el, n: int, where: str, numbers) -> tuple[np.ndarray, np.ndarray]:
    """``(points n_pts x n, values)`` of the ``dataPoint`` children of ``el``."""
    rows = []
    for dp in el:
        if not isinstance(dp.tag, str) or dp.tag.rsplit("}", 1)[-1] != "dataPoint":
            continue
        vals = numbers("".join(dp.itertext()), where)
        if len(vals) != n + 1:
            raise SpecFileError(
                f"{where}: dataPoint {len(rows) + 1} has {len(vals)} values, expected {n + 1} "
                f"({n} independent values and the dependent value)"
            )
        rows.append(vals)
    if len(rows) < n + 1:
        raise SpecFileError(f"{where}: {len(rows)} dataPoints, at least {n + 1} are needed")
    arr = np.asarray(rows, dtype=float)
    pts, vals = arr[:, :n], arr[:, n]
    _, first, counts = np.unique(pts, axis=0, return_index=True, return_counts=True)
    if np.any(counts > 1):
        dup = pts[first[np.argmax(counts > 1)]]
        raise SpecFileError(f"{where}: the point {dup.tolist()} appears more than once")
    return pts, vals


def clamp_node(node: Any, lo: float | None, hi: float | None) -> Any:
    if lo is not None and math.isfinite(lo):
        node = {"op": "max", "args": [node, float(lo)]}
    if hi is not None and math.isfinite(hi):
        node = {"op": "min", "args": [node, float(hi)]}
    return node


__all__ = ["barycentric_rows", "full_grid", "parse_points", "simplex_expression", "triangulate"]
