"""Plotly figures and tables of the analysis pages, from plain result data.

Every function here takes the plain data of a result (its ``to_dict()``, the form a job
returns across the process boundary and the store keeps), so it is testable without a
browser and works alike for a fresh result and a stored one. Display units: degrees for
angles, surface deflections and angular rates (deg/s); ft, ft/s, lbf and g otherwise.

Conventions of the diagrams (as :mod:`upsetlab.viz.plots`): stable trims solid, unstable
ones dashed, points beyond an effector limit faint; the regions beyond effector limits shaded;
special points marked by kind (located points filled, brackets that could not be located
hollow), their diagnosis in the hover text.
"""

from __future__ import annotations

import math
import textwrap
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from upsetlab.errors import InputError

ANGLES = {"alpha", "beta", "gamma", "theta", "phi", "psi"}
RATES = {"p", "q", "r", "psi_dot", "phi_dot", "theta_dot"}
UNITS = {"V": "ft/s", "u": "ft/s", "v": "ft/s", "w": "ft/s", "h": "ft", "altitude": "ft",
         "x_N": "ft", "y_E": "ft", "thrust": "lbf", "n_x": "g", "n_y": "g", "n_z": "g",
         "qbar": "lbf/ft^2", "mass": "slug", "weight": "lbf"}  # fmt: skip

#: Marker symbol and colour per special-point kind.
MARKERS = {
    "fold": ("circle", "#d62728"),
    "branch-point": ("square", "#9467bd"),
    "hopf": ("diamond", "#ff7f0e"),
    "stability-change": ("diamond-open", "#7f7f7f"),
    "actuator-limit": ("triangle-down", "#8c564b"),
    "validity-limit": ("line-ns", "#7f7f7f"),
    "table-range": ("line-ns", "#bcbd22"),
    "event": ("x", "#7f7f7f"),
    "saturation": ("triangle-down", "#8c564b"),
}
LINE = "#1f4e9a"
LIMIT_FILL = "rgba(200, 60, 50, 0.10)"
EVENT_COLOR = "#c83c32"


def is_angle_effector(name: str, limits: Mapping[str, Sequence[float]],
                      units: Mapping[str, str] | None = None) -> bool:  # fmt: skip
    """Whether an effector is an angle (from its unit when known, else from its limits)."""
    if units and name in units:
        return units[name] == "angle"
    lo, hi = limits.get(name, (0.0, 0.0))
    return max(abs(lo), abs(hi)) < 2.0 and name != "throttle"


def scale_and_label(
    name: str, limits: Mapping[str, Sequence[float]] | None = None,
    units: Mapping[str, str] | None = None,
) -> tuple[float, str]:  # fmt: skip
    """Factor from internal to display units, and the axis label, of a variable."""
    limits = limits or {}
    if name.endswith(".position"):  # a stuck effector's position: the effector's unit
        base = name[: -len(".position")]
        k, label = scale_and_label(base, limits, units)
        return k, name + label[len(base) :]
    if name in ANGLES:
        return 180.0 / math.pi, f"{name} (deg)"
    if name in RATES:
        return 180.0 / math.pi, f"{name} (deg/s)"
    if (units and units.get(name) == "angle") or (
        name in limits and is_angle_effector(name, limits, units)
    ):
        return 180.0 / math.pi, f"{name} (deg)"
    unit = UNITS.get(name) or {"force": "lbf"}.get((units or {}).get(name, ""), None)
    if unit in (None, "none", "angle"):
        return 1.0, name
    return 1.0, f"{name} ({unit})"


def _go():
    import plotly.graph_objects as go

    return go


def _subplots(rows: int, titles: Sequence[str] | None = None, shared_x: bool = True):
    from plotly.subplots import make_subplots

    return make_subplots(rows=rows, cols=1, shared_xaxes=shared_x, vertical_spacing=0.04
                         if rows > 3 else 0.08, subplot_titles=titles)  # fmt: skip


def wrap(text: str, width: int = 70) -> str:
    """Hover text: lines of at most ``width`` characters joined by ``<br>``."""
    return "<br>".join(textwrap.wrap(str(text), width)) if text else ""


# -- trim ---------------------------------------------------------------------------------------
def trim_rows(result: Mapping[str, Any], units: Mapping[str, str] | None = None) -> list[dict]:
    """The table of a trim (``TrimResult.to_dict()``): one row per quantity, display units.

    Rows: the regulated set points against their values, the state, the effectors (free,
    held or stuck, with their limit status), the main outputs, and the eigenvalues.
    """
    rows: list[dict[str, Any]] = []
    limits_by = {d.get("effector"): d.get("status", "") for d in result.get("limits", [])}
    stuck, held = set(result.get("stuck", [])), set(result.get("held", []))

    def add(group: str, name: str, value: float, note: str = "", unit_of: str | None = None):
        k, label = scale_and_label(unit_of or name, {}, units)
        unit = label[len(unit_of or name) :].strip(" ()")
        rows.append({"group": group, "name": name, "value": _fmt(value * k), "unit": unit,
                     "note": note})  # fmt: skip

    for name, d in result.get("regulated", {}).items():
        k, _ = scale_and_label(name, {}, units)
        add("regulated", name, d["value"], f"set point {_fmt(d['setpoint'] * k)}")
    for name, v in result.get("state", {}).items():
        add("state", name, v)
    for name, v in result.get("controls", {}).items():
        note = "stuck" if name in stuck else "held" if name in held else "free"
        if limits_by.get(name):
            note += f", {limits_by[name]}"
        add("effector", name, v, note)
    for name in ("V", "alpha", "beta", "gamma", "psi_dot", "n_z", "thrust", "mach", "qbar"):
        if name in result.get("outputs", {}):
            add("output", name, result["outputs"][name])
    for i, (re, im) in enumerate(result.get("eigenvalues", [])):
        ev = f"{re:.5g}" + (f" {'+' if im >= 0 else '-'} {abs(im):.5g}j" if im else "")
        rows.append(
            {
                "group": "eigenvalue",
                "name": f"lambda {i + 1}",
                "value": ev,
                "unit": "1/s",
                "note": "unstable" if re > 1e-9 * max(1.0, abs(complex(re, im))) else "",
            }
        )
    return rows


def mode_rows(modes: Sequence[Mapping[str, Any]]) -> list[dict[str, Any]]:
    """The named modes of a trim's linearization (``Mode.to_dict()``) as table rows."""
    rows = []
    for m in modes:
        re, im = m["eigenvalue"]
        ev = f"{re:.5g}" + (f" +- {abs(im):.5g}j" if im else "")
        rows.append({
            "mode": m["name"], "eigenvalue": ev,
            "frequency (rad/s)": _fmt(m.get("frequency", float("nan"))),
            "damping": _fmt(m["damping"]) if m.get("oscillatory") else "",
            "time constant (s)": _fmt(m.get("time_constant", float("nan"))),
            "period (s)": _fmt(m["period"]) if m.get("period") else "",
            "time to half/double (s)": _fmt(m.get("time_to_half_or_double", float("nan"))),
            "stable": "yes" if m.get("stable") else "no",
        })  # fmt: skip
    return rows


def _fmt(v: float) -> str:
    return f"{v:.6g}" if isinstance(v, int | float) and math.isfinite(v) else str(v)


def trim_summary(result: Mapping[str, Any]) -> str:
    """One line: converged or not, residual, stability, limits."""
    ok = "converged" if result.get("converged") else "NOT converged"
    lim = "within limits" if result.get("within_limits") else "beyond effector limits"
    st = "stable" if result.get("stable") else "unstable"
    return (f"{ok} ({result.get('message', '')}); scaled residual "
            f"{result.get('residual', float('nan')):.2e}, {result.get('iterations')} iterations; "
            f"{st}; {lim}")  # fmt: skip


# -- continuation -------------------------------------------------------------------------------
def branch_arrays(branch: Mapping[str, Any]) -> dict[str, Any]:
    """Arrays of a branch's plain data: ``mu``, ``stable``, ``within``, and every variable."""
    pts = branch.get("points", [])
    out: dict[str, Any] = {
        "mu": np.array([p["mu"] for p in pts], dtype=float),
        "stable": np.array([bool(p["stable"]) for p in pts]),
        "within": np.array([bool(p.get("within_limits", True)) for p in pts]),
        "vars": {},
    }
    if pts:
        for group in ("state", "controls", "outputs"):
            for k in pts[0][group]:
                out["vars"].setdefault(k, np.array([p[group][k] for p in pts], dtype=float))
    return out


def branch_variables(branch: Mapping[str, Any]) -> list[str]:
    """Names a branch's diagram can show (controls first, then states and outputs)."""
    pts = branch.get("points", [])
    if not pts:
        return []
    names = list(pts[0]["controls"]) + list(pts[0]["state"]) + list(pts[0]["outputs"])
    return list(dict.fromkeys(n for n in names if n != branch.get("parameter")))


def special_point_rows(branch: Mapping[str, Any]) -> list[dict[str, Any]]:
    """The special points of a branch as table rows (endpoints left out).

    Columns: ``kind``, ``mu`` (internal units), ``label`` (fold with its primary diagnosis,
    Hopf with its criticality, the effector and bound of a limit), ``stable``, ``located``
    and ``diagnosis``: the Theorem 2.3 summary at folds and branch points, ``l1``, ``omega``
    and the criticality at Hopf points, the counts of unstable eigenvalues either side at a
    stability change.
    """
    rows = []
    for sp in branch.get("special_points", []):
        kind = sp.get("kind", "")
        if kind == "endpoint":
            continue
        info = sp.get("info") or {}
        diag = sp.get("diagnosis") or {}
        text = diag.get("summary", "")
        label = kind
        if kind in ("fold", "branch-point") and diag.get("primary"):
            label = f"{kind} ({diag['primary']})"
        elif kind == "hopf":
            crit = info.get("criticality")
            label = f"Hopf ({crit})" if crit else "Hopf"
            parts = []
            if info.get("omega") is not None:
                parts.append(f"omega {info['omega']:.4g} rad/s")
            if info.get("l1") is not None:
                parts.append(f"first Lyapunov coefficient l1 {info['l1']:.3g}")
            if crit == "subcritical":
                parts.append("subcritical (hard: an unstable cycle surrounds the trim)")
            elif crit == "supercritical":
                parts.append("supercritical (soft: a small stable cycle grows)")
            text = ", ".join(parts)
        elif kind == "stability-change":
            label = "stability change (not located)"
            text = (f"unstable eigenvalues {info.get('n_unstable')}, complex "
                    f"{info.get('n_unstable_complex')}")  # fmt: skip
        elif kind in ("actuator-limit", "saturation"):
            label = f"{info.get('effector', '')} {info.get('bound', '')}".strip() or kind
            eff, bound = info.get("effector", "an effector"), info.get("bound", "")
            text = f"{eff} reaches its {bound} limit"
        elif kind in ("validity-limit", "table-range"):
            what = "model range" if kind == "validity-limit" else "table range"
            label = f"{what} {info.get('variable', '')} {info.get('bound', '')}".strip()
            text = info.get("reason", label)
        if info.get("outside_validity"):
            text += " (outside the identified range of the model: extrapolated)"
        rows.append({"kind": kind, "mu": float(sp["mu"]), "label": label,
                     "stable": sp.get("stable"), "located": bool(sp.get("converged", True)),
                     "diagnosis": text})  # fmt: skip
    return rows


def _segments(mu, y, stable, within):
    """Consecutive runs of one style: (slice, stable, within); neighbours share a point."""
    n = len(mu)
    start = 0
    for i in range(1, n + 1):
        if i == n or stable[i] != stable[start] or within[i] != within[start]:
            yield slice(start, min(i + 1, n)), bool(stable[start]), bool(within[start])
            start = i


def _special_value(sp: Mapping[str, Any], name: str) -> float | None:
    for group in ("controls", "state", "outputs"):
        d = sp.get(group) or {}
        if name in d:
            return float(d[name])
    return None


def branch_figure(
    branch: Mapping[str, Any],
    variables: Sequence[str] = ("alpha", "elevator"),
    *,
    units: Mapping[str, str] | None = None,
    title: str | None = None,
):
    """The bifurcation diagram of a trim branch (``TrimBranch.to_dict()``): one panel per
    variable against the parameter, stacked, sharing the parameter axis.

    Stable points solid, unstable dashed, beyond an effector limit faint; beyond each
    effector's limits shaded in its panel; the parameter intervals where an effector is
    beyond its limit shaded in every panel; special points marked, with their diagnosis on
    hover (see :func:`special_point_rows`).

    Raises
    ------
    InputError
        For a variable the branch does not record, or a branch without points.
    """
    go = _go()
    arr = branch_arrays(branch)
    if arr["mu"].size == 0:
        raise InputError("branch: it has no points to draw")
    known = branch_variables(branch)
    variables = list(variables) or known[:2]
    for v in variables:
        if v not in arr["vars"]:
            raise InputError(f"variables: {v!r} is not recorded on this branch "
                             f"(expected one of {', '.join(known)})")  # fmt: skip
    limits = {k: tuple(v) for k, v in (branch.get("limits") or {}).items()}
    param = branch.get("parameter", "mu")
    kx, xlabel = scale_and_label(param, limits, units)
    mu = arr["mu"] * kx
    fig = _subplots(len(variables))
    legend_done: set[str] = set()
    specials = [sp for sp in branch.get("special_points", []) if sp.get("kind") != "endpoint"]
    rows = special_point_rows(branch)  # one per special point that is not an endpoint, in order
    for row, name in enumerate(variables, start=1):
        ky, ylabel = scale_and_label(name, limits, units)
        y = arr["vars"][name] * ky
        for seg, stable, within in _segments(mu, y, arr["stable"], arr["within"]):
            style = ("stable" if stable else "unstable") + ("" if within else ", beyond a limit")
            fig.add_trace(go.Scatter(
                x=mu[seg], y=y[seg], mode="lines", name=style, legendgroup=style,
                showlegend=style not in legend_done,
                line={"color": LINE, "width": 2, "dash": "solid" if stable else "dash"},
                opacity=1.0 if within else 0.35,
                hovertemplate=f"{xlabel} %{{x:.6g}}<br>{ylabel} %{{y:.6g}}<br>{style}"
                              "<extra></extra>",
            ), row=row, col=1)  # fmt: skip
            legend_done.add(style)
        if name in limits:
            lo, hi = (v * ky for v in limits[name])
            top, bottom = max(float(np.max(y)), hi), min(float(np.min(y)), lo)
            pad = 0.15 * (top - bottom or 1.0)
            fig.add_hrect(y0=hi, y1=top + pad, fillcolor=LIMIT_FILL, line_width=0, row=row, col=1)
            fig.add_hrect(y0=bottom - pad, y1=lo, fillcolor=LIMIT_FILL, line_width=0, row=row,
                          col=1)  # fmt: skip
        for sp, r in zip(specials, rows, strict=True):
            kind = sp.get("kind")
            val = _special_value(sp, name)
            if val is None:
                continue
            symbol, color = MARKERS.get(kind, ("x", "black"))
            located = bool(sp.get("converged", True))
            if not located and not symbol.endswith("-open"):
                symbol += "-open"
            label = r.get("label", kind)
            hover = (f"<b>{label}</b><br>{xlabel} {float(sp['mu']) * kx:.6g}<br>{ylabel} "
                     f"{val * ky:.6g}<br>{wrap(r.get('diagnosis', ''))}")  # fmt: skip
            fig.add_trace(go.Scatter(
                x=[float(sp["mu"]) * kx], y=[val * ky], mode="markers", name=kind,
                legendgroup=kind, showlegend=kind not in legend_done,
                marker={"symbol": symbol, "color": color, "size": 11,
                        "line": {"width": 1.5, "color": color}},
                text=[label], hovertext=[hover], hoverinfo="text",
                meta={"special_point": kind},
            ), row=row, col=1)  # fmt: skip
            legend_done.add(kind)
        fig.update_yaxes(title_text=ylabel, row=row, col=1)
    # parameter intervals with an effector beyond its limit: shaded across every panel
    # (from the first to the last point beyond: the located limit lies in the step before)
    beyond = ~arr["within"]
    edges = np.flatnonzero(np.diff(np.concatenate([[0], beyond.astype(int), [0]])))
    for i, j in zip(edges[::2], edges[1::2] - 1, strict=True):
        fig.add_vrect(x0=float(mu[i]), x1=float(mu[j]), fillcolor=LIMIT_FILL, line_width=0)
    fig.update_xaxes(title_text=xlabel, row=len(variables), col=1)
    reg = ", ".join((branch.get("motion") or {}).get("regulate", {}))
    fig.update_layout(
        title=title or f"{branch.get('model', '')}: continuation in {param}"
        + (f" ({reg} regulated)" if reg else ""),
        height=max(320, 260 * len(variables)), hovermode="closest",
        margin={"l": 60, "r": 20, "t": 50, "b": 50}, legend={"orientation": "h", "y": -0.12},
    )  # fmt: skip
    return fig


# -- envelope -----------------------------------------------------------------------------------
ENVELOPE_COLORS = {"fold": "#d62728", "actuator-limit": "#8c564b", "stability": "#ff7f0e",
                   "hopf": "#ff7f0e", "range": "#7f7f7f"}  # fmt: skip


def envelope_figure(env: Mapping[str, Any], *, title: str | None = None):
    """A maneuverability envelope (``Envelope.to_dict()``): the usable region filled, the
    boundary curves by kind (their active part solid, the rest dotted), the grid nodes
    (usable or with the reason they are not, on hover)."""
    go = _go()
    x, y = env.get("x", "x"), env.get("y", "y")
    kx, xl = scale_and_label(x)
    ky, yl = scale_and_label(y)
    fig = go.Figure()
    first = True
    for poly in env.get("polygons", []):
        pts = np.asarray(poly.get("points", []), dtype=float).reshape(-1, 2)
        if not len(pts):
            continue
        fig.add_trace(go.Scatter(
            x=np.append(pts[:, 0], pts[0, 0]) * kx, y=np.append(pts[:, 1], pts[0, 1]) * ky,
            fill="toself", mode="lines", line={"width": 0}, fillcolor="rgba(44,160,44,0.18)",
            name="usable region", legendgroup="usable", showlegend=first, hoverinfo="skip",
        ))  # fmt: skip
        first = False
    seen: set[str] = set()
    for c in env.get("curves", []):
        pts = np.asarray(c.get("points", []), dtype=float).reshape(-1, 2)
        if not len(pts):
            continue
        kind = c.get("kind", "curve")
        label = c.get("label") or (
            f"{c.get('effector')} {c.get('bound')}" if kind == "actuator-limit" else kind
        )
        color = ENVELOPE_COLORS.get(c.get("crossing") or kind, "black")
        act = np.asarray(c.get("active", [True] * len(pts)), dtype=bool)
        for part, dash in ((act, "solid"), (~act, "dot")):
            xs = np.where(part, pts[:, 0] * kx, np.nan)
            ys = np.where(part, pts[:, 1] * ky, np.nan)
            if not part.any():
                continue
            name = kind + ("" if dash == "solid" else " (not bounding)")
            fig.add_trace(go.Scatter(
                x=xs, y=ys, mode="lines", line={"color": color, "width": 2, "dash": dash},
                name=name, legendgroup=name, showlegend=name not in seen,
                hovertemplate=f"{wrap(label)}<br>{xl} %{{x:.5g}}<br>{yl} %{{y:.5g}}"
                              "<extra></extra>",
            ))  # fmt: skip
            seen.add(name)
    grid = env.get("grid") or {}
    if grid.get("x"):
        gx, gy = np.asarray(grid["x"], float) * kx, np.asarray(grid["y"], float) * ky
        ok = np.asarray(grid["feasible"], dtype=bool)
        reason = np.asarray(grid.get("reason", [""] * len(gx)), dtype=object)
        for sel, name, color in ((ok, "grid: usable", "#2ca02c"),
                                 (~ok, "grid: not usable", "#b0b0b0")):  # fmt: skip
            fig.add_trace(go.Scatter(
                x=gx[sel], y=gy[sel], mode="markers", marker={"size": 5, "color": color},
                name=name, text=reason[sel],
                hovertemplate=f"{xl} %{{x:.5g}}<br>{yl} %{{y:.5g}}<br>%{{text}}<extra></extra>",
            ))  # fmt: skip
    fig.update_layout(
        title=title
        or f"{env.get('model', '')}: maneuverability envelope ({env.get('message', '')})",
        xaxis_title=xl, yaxis_title=yl, height=520, hovermode="closest",
        margin={"l": 60, "r": 20, "t": 50, "b": 50},
    )  # fmt: skip
    return fig


def envelope_rows(env: Mapping[str, Any]) -> list[dict[str, Any]]:
    """The boundaries of an envelope as table rows (the result's ``summary``) and its
    agreement numbers."""
    x, y = env.get("x", "x"), env.get("y", "y")
    kx, _ = scale_and_label(x)
    ky, _ = scale_and_label(y)
    rows = []
    for s in env.get("summary", []):
        xr, yr = s.get(f"{x}_range"), s.get(f"{y}_range")
        rows.append({
            "kind": s.get("kind"), "label": s.get("label"), "active_points": s.get("active_points"),
            f"{x}": "" if not xr else f"{xr[0] * kx:.5g} .. {xr[1] * kx:.5g}",
            f"{y}": "" if not yr else f"{yr[0] * ky:.5g} .. {yr[1] * ky:.5g}",
        })  # fmt: skip
    return rows


# -- control design -----------------------------------------------------------------------------
def schedule_figure(regulator: Mapping[str, Any], margins: Sequence[Mapping] | None = None):
    """A scheduled regulator (``ScheduledRegulator.to_dict()``) over its schedule: the
    trimmed controls ``u*(w)``, the gain norm (scaled), the smallest relative singular value
    of ``J`` (the distance to a control bifurcation), the slowest closed-loop eigenvalue and,
    with ``margins`` (:func:`upsetlab.control.regulator_margins`), the worst gain and phase
    margins; refused schedule values are marked on the axis with their reason on hover."""
    go = _go()
    sched = regulator.get("schedule", {})
    var = sched.get("variable", "w")
    w = np.asarray(sched.get("values", []), dtype=float)
    kw, wl = scale_and_label(var)
    controls = list(regulator.get("controls", []))
    free = list(regulator.get("free", []))
    limits = {k: tuple(v) for k, v in (regulator.get("limits") or {}).items()}
    points = regulator.get("points", [])
    n_rows = 3 + (1 if margins else 0)
    fig = _subplots(
        n_rows,
        [
            "trimmed controls u*(w)",
            "gain norm (scaled) and sigma_min(J)",
            "slowest closed-loop eigenvalue (1/s)",
            "worst margins",
        ][:n_rows],
    )
    u_star = np.asarray(regulator.get("u_star", []), dtype=float).reshape(len(w), -1)
    for j, name in enumerate(controls):
        if name not in free:
            continue
        k, lab = scale_and_label(name, limits)
        fig.add_trace(go.Scatter(x=w * kw, y=u_star[:, j] * k, mode="lines+markers", name=lab),
                      row=1, col=1)  # fmt: skip
    gn = [p.get("gain_norm_scaled", np.nan) for p in points]
    sj = [p.get("sigma_min_J", np.nan) for p in points]
    fig.add_trace(go.Scatter(x=w * kw, y=gn, mode="lines+markers", name="gain norm (scaled)"),
                  row=2, col=1)  # fmt: skip
    fig.add_trace(go.Scatter(x=w * kw, y=np.asarray(sj) * 1e4, mode="lines+markers",
                             name="sigma_min(J)/sigma_max x 1e4"), row=2, col=1)  # fmt: skip
    fig.add_trace(
        go.Scatter(
            x=w * kw,
            y=[p.get("slowest", np.nan) for p in points],
            mode="lines+markers",
            name="slowest eigenvalue",
        ),
        row=3,
        col=1,
    )
    if margins:
        mw = [m["w"] * kw for m in margins]
        for key, label in (("min_gain_margin_db", "gain margin (dB)"),
                           ("min_phase_margin_deg", "phase margin (deg)")):  # fmt: skip
            fig.add_trace(go.Scatter(x=mw, y=[m[key] for m in margins], mode="lines+markers",
                                     name=label), row=4, col=1)  # fmt: skip
    ex = regulator.get("excluded", [])
    if ex:
        fig.add_trace(go.Scatter(
            x=[e["w"] * kw for e in ex], y=[0.0] * len(ex), mode="markers", name="refused",
            marker={"symbol": "x", "color": EVENT_COLOR, "size": 10},
            hovertext=[wrap(f"{var} = {e['w'] * kw:.5g}: {e['reason']}") for e in ex],
            hoverinfo="text",
        ), row=3, col=1)  # fmt: skip
    fig.update_xaxes(title_text=wl, row=n_rows, col=1)
    fig.update_layout(height=230 * n_rows + 80, title=f"{regulator.get('model', '')}: "
                      f"{regulator.get('method', '').upper()} regulator of "
                      f"{', '.join(regulator.get('regulated', []))} scheduled on {var}",
                      margin={"l": 60, "r": 20, "t": 60, "b": 50})  # fmt: skip
    return fig


def regulator_rows(regulator: Mapping[str, Any], margins: Sequence[Mapping] | None = None):
    """Per schedule value: kept (with its numbers) or refused (with the reason)."""
    var = regulator.get("schedule", {}).get("variable", "w")
    kw, _ = scale_and_label(var)
    by_w = {round(m["w"], 12): m for m in margins or []}
    rows = []
    for p in regulator.get("points", []):
        m = by_w.get(round(p["w"], 12), {})
        rows.append({"w": f"{p['w'] * kw:.6g}", "status": "kept",
                     "gain_norm_scaled": _fmt(p.get("gain_norm_scaled", float("nan"))),
                     "sigma_min_J": f"{p.get('sigma_min_J', float('nan')):.3g}",
                     "slowest": _fmt(p.get("slowest", float("nan"))),
                     "gain_margin_db": _fmt(m.get("min_gain_margin_db", float("nan"))),
                     "phase_margin_deg": _fmt(m.get("min_phase_margin_deg", float("nan"))),
                     "reason": ""})  # fmt: skip
    for e in regulator.get("excluded", []):
        rows.append({"w": f"{e['w'] * kw:.6g}", "status": "refused", "gain_norm_scaled": "",
                     "sigma_min_J": "", "slowest": "", "gain_margin_db": "",
                     "phase_margin_deg": "", "reason": e.get("reason", "")})  # fmt: skip
    rows.sort(key=lambda r: float(r["w"]))
    return rows


def closed_loop_figure(branch: Mapping[str, Any], variables: Sequence[str] = ("theta",)):
    """A closed-loop branch (``ClosedLoopBranch.to_dict()``): the chosen states and the
    commands against the parameter (stable solid, unstable dashed), the real part of the
    slowest closed-loop eigenvalue and ``det A_cl / (det J det Ki)``; special points marked."""
    go = _go()
    mu = np.asarray(branch.get("mu", []), dtype=float)
    if mu.size == 0:
        raise InputError("closed-loop branch: it has no points to draw")
    param = branch.get("parameter", "mu")
    kx, xl = scale_and_label(param.removesuffix("_ref"))
    states, cmds = branch.get("states", {}), branch.get("commands", {})
    stable = np.asarray(branch.get("stable", [True] * mu.size), dtype=bool)
    within = np.asarray(branch.get("within_limits", [True] * mu.size), dtype=bool)
    names = [v for v in variables if v in states] + list(cmds)
    fig = _subplots(len(names) + 2)
    seen: set[str] = set()
    for row, name in enumerate(names, start=1):
        data = states.get(name, cmds.get(name))
        k, lab = scale_and_label(name, {n: (-1, 1) for n in cmds if n != "thrust"})
        y = np.asarray(data, dtype=float) * k
        for seg, st, wi in _segments(mu, y, stable, within):
            style = ("stable" if st else "unstable") + ("" if wi else ", beyond a limit")
            fig.add_trace(go.Scatter(x=mu[seg] * kx, y=y[seg], mode="lines", name=style,
                                     legendgroup=style, showlegend=style not in seen,
                                     line={"color": LINE, "dash": "solid" if st else "dash"},
                                     opacity=1.0 if wi else 0.35), row=row, col=1)  # fmt: skip
            seen.add(style)
        fig.update_yaxes(title_text=lab + ("" if name in states else " cmd"), row=row, col=1)
    slow = np.asarray(branch.get("slowest", [[np.nan, 0]] * mu.size), dtype=float)
    r = len(names) + 1
    fig.add_trace(go.Scatter(x=mu * kx, y=slow[:, 0], mode="lines", name="slowest Re"),
                  row=r, col=1)  # fmt: skip
    fig.update_yaxes(title_text="slowest Re (1/s)", row=r, col=1)
    ratio = np.asarray(branch.get("det_ratio", []), dtype=float) - 1.0  # 0 for the LQI law
    fig.add_trace(go.Scatter(x=mu * kx, y=ratio, mode="lines", name="det ratio - 1"),
                  row=r + 1, col=1)  # fmt: skip
    fig.update_yaxes(title_text="det A_cl/(det J det Ki) - 1", exponentformat="e",
                     row=r + 1, col=1)  # fmt: skip
    for sp in branch.get("special_points", []):
        if sp.get("kind") == "endpoint":
            continue
        symbol, color = MARKERS.get(sp.get("kind"), ("x", "black"))
        fig.add_vline(x=float(sp["mu"]) * kx, line_color=color, line_dash="dot")
        fig.add_trace(go.Scatter(
            x=[float(sp["mu"]) * kx], y=[float(sp.get("max_real", 0.0))], mode="markers",
            marker={"symbol": symbol, "color": color, "size": 10}, name=sp.get("kind"),
            hovertext=[wrap(f"{sp.get('kind')} at {xl} {float(sp['mu']) * kx:.6g} "
                            f"{sp.get('info') or ''}")], hoverinfo="text",
        ), row=r, col=1)  # fmt: skip
    fig.update_xaxes(title_text=xl, row=r + 1, col=1)
    fig.update_layout(height=200 * (len(names) + 2) + 80,
                      title=f"closed loop: continuation in {param} ({branch.get('stop_reason')})",
                      margin={"l": 60, "r": 20, "t": 50, "b": 50})  # fmt: skip
    return fig


# -- scenario runs ------------------------------------------------------------------------------
def time_history_figure(
    run: Mapping[str, Any],
    channels: Sequence[str] | None = None,
    *,
    limits: Mapping[str, Sequence[float]] | None = None,
    units: Mapping[str, str] | None = None,
):
    """Stacked time histories of a run (``ScenarioResult.to_dict()`` or a simulation's):
    one panel per channel sharing the time axis, the events as vertical lines with what
    happened on hover, the regions beyond ``limits`` (internal units) shaded."""
    go = _go()
    from upsetlab.viz.timehistory import channel_names

    ch = run.get("channels", {})
    names = channel_names(ch, channels, "the run")
    t = np.asarray(run.get("time", []), dtype=float)
    limits = {k: tuple(v) for k, v in (limits or {}).items()}
    fig = _subplots(len(names))
    for row, name in enumerate(names, start=1):
        base = effector_of(name)
        k, lab = scale_and_label(base, limits, units)
        lab = name + lab[len(base) :]
        y = np.asarray(ch[name], dtype=float) * k
        fig.add_trace(go.Scatter(x=t, y=y, mode="lines", name=lab, showlegend=False,
                                 line={"color": LINE, "width": 1.6},
                                 hovertemplate=f"t %{{x:.3f}} s<br>{lab} %{{y:.5g}}"
                                               "<extra></extra>"), row=row, col=1)  # fmt: skip
        if base in limits:
            lo, hi = (v * k for v in limits[base])
            top, bottom = max(float(np.nanmax(y)), hi), min(float(np.nanmin(y)), lo)
            pad = 0.05 * (top - bottom or 1.0)
            fig.add_hrect(y0=hi, y1=top + pad, fillcolor=LIMIT_FILL, line_width=0, row=row, col=1)
            fig.add_hrect(y0=bottom - pad, y1=lo, fillcolor=LIMIT_FILL, line_width=0, row=row,
                          col=1)  # fmt: skip
        fig.update_yaxes(title_text=lab, row=row, col=1)
    events = run.get("events", [])
    for e in events:
        fig.add_vline(x=float(e["t"]), line_color=EVENT_COLOR, line_dash="dash", line_width=1)
    if events:  # hoverable markers of the events in the top panel
        y0 = np.asarray(ch[names[0]], dtype=float) * scale_and_label(
            effector_of(names[0]), limits, units)[0]  # fmt: skip
        top = float(np.nanmax(y0)) if y0.size else 0.0
        fig.add_trace(go.Scatter(
            x=[float(e["t"]) for e in events], y=[top] * len(events), mode="markers",
            marker={"symbol": "triangle-down", "color": EVENT_COLOR, "size": 10},
            name="events", hovertext=[wrap(event_text(e)) for e in events], hoverinfo="text",
        ), row=1, col=1)  # fmt: skip
    fig.update_xaxes(title_text="time (s)", row=len(names), col=1)
    fig.update_layout(height=170 * len(names) + 90, hovermode="closest",
                      title=f"{run.get('name', run.get('model', 'run'))}: {run.get('message', '')}",
                      margin={"l": 60, "r": 20, "t": 50, "b": 50})  # fmt: skip
    return fig


def effector_of(channel: str) -> str:
    """The effector a command or actuator channel belongs to (``aileron_cmd`` -> ``aileron``)."""
    for suffix in ("_cmd", "_actuator"):
        if channel.endswith(suffix):
            return channel[: -len(suffix)]
    return channel


def event_text(e: Mapping[str, Any]) -> str:
    """An event of a run in words: ``t = 2 s: stuck {'aileron': ...}``."""
    detail = e.get("detail")
    return f"t = {float(e['t']):.4g} s: {e.get('kind', '')}" + (f" {detail}" if detail else "")


def metrics_rows(run: Mapping[str, Any]) -> list[dict[str, Any]]:
    """The recovery metrics of a run as name/value rows (nested values flattened)."""
    rows = []

    def walk(prefix: str, v: Any) -> None:
        if isinstance(v, Mapping):
            for k, x in v.items():
                walk(f"{prefix}.{k}" if prefix else str(k), x)
        elif isinstance(v, list) and v and not isinstance(v[0], Mapping | list):
            rows.append({"name": prefix, "value": ", ".join(map(str, v))})
        elif not isinstance(v, list):
            rows.append({"name": prefix, "value": _fmt(v) if isinstance(v, float) else str(v)})

    walk("", run.get("metrics") or {})
    return rows
