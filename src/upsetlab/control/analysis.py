"""Closed-loop bifurcation analysis: branches of the regulated aircraft and its envelope.

The closed-loop equilibria solve ``f_cl(x_cl, z*, p) = 0`` (heading dropped: ignorable). With
integral action and ``p = r`` they are the open-loop trims (``z = z*`` forces them), so "once we
have obtained the bifurcation curves for the open loop system, the closed loop bifurcation
curves can be obtained using the control law" (paper): the closed loop only adds the integrator
states and changes the stability. For the LQI law, column operations give

    A_cl = [[A + B Kx, B Ki], [C + D Kx, D Ki]] = [[A, B], [C, D]] [[I, 0], [Kx, Ki]]

so ``det A_cl = det J det Ki``: whatever the gains, a closed-loop eigenvalue goes to zero
exactly where the open-loop trim equations are singular (the control bifurcation). Both
determinants and their ratio are recorded along a branch.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from upsetlab.analysis.equilibrium import UNKNOWN_STATES
from upsetlab.control.closed_loop import ClosedLoopModel
from upsetlab.errors import InputError
from upsetlab.results import jsonable


@dataclass
class ClosedLoopBranch:
    """A continued branch of closed-loop equilibria.

    Attributes
    ----------
    parameter
        What varied (a set point ``<z>_ref`` or a model parameter).
    mu
        Parameter values along the branch.
    states
        Closed-loop states by name (arrays).
    commands
        Effector commands by name.
    eigenvalues
        Eigenvalues of ``A_cl`` (heading dropped) at every point, by decreasing real part.
    slowest
        Eigenvalue of smallest modulus at every point.
    det_cl, det_J, det_Ki
        ``det A_cl``, ``det J`` (open-loop trim Jacobian ``[[A, B], [C, D]]`` at the same point)
        and ``det Ki(w)``; ``det_ratio = det_cl / (det_J det_Ki)`` (1 for the LQI law).
    stable, within_limits
        Per point.
    special_points
        Folds, Hopf points, limit crossings of the commands (``saturation``), endpoints.
    """

    parameter: str
    mu: np.ndarray
    states: dict[str, np.ndarray]
    commands: dict[str, np.ndarray]
    eigenvalues: np.ndarray
    slowest: np.ndarray
    det_cl: np.ndarray
    det_J: np.ndarray
    det_Ki: np.ndarray
    stable: np.ndarray
    within_limits: np.ndarray
    special_points: list[dict[str, Any]]
    stop_reason: str
    time: float = 0.0
    warnings: list[str] = field(default_factory=list)

    @property
    def det_ratio(self) -> np.ndarray:
        return self.det_cl / (self.det_J * self.det_Ki)

    @property
    def success(self) -> bool:
        return self.mu.size > 1

    @property
    def status(self) -> int:
        return 0 if self.success else 1

    @property
    def message(self) -> str:
        return self.stop_reason

    def to_dict(self) -> dict[str, Any]:
        return jsonable({
            "parameter": self.parameter, "mu": self.mu, "states": self.states,
            "commands": self.commands,
            "eigenvalues": [[[float(e.real), float(e.imag)] for e in row]
                            for row in self.eigenvalues],
            "slowest": [[float(e.real), float(e.imag)] for e in self.slowest],
            "det_cl": self.det_cl, "det_J": self.det_J, "det_Ki": self.det_Ki,
            "det_ratio": self.det_ratio, "stable": self.stable,
            "within_limits": self.within_limits, "special_points": self.special_points,
            "stop_reason": self.stop_reason, "time": self.time, "warnings": self.warnings,
            "status": self.status, "success": self.success, "message": self.message,
        })  # fmt: skip

    def to_dataframe(self):
        import pandas as pd

        d = {self.parameter: self.mu, **self.states, **{f"{k}_cmd": v for k, v in
             self.commands.items()}, "stable": self.stable, "within_limits": self.within_limits,
             "slowest_re": self.slowest.real, "det_ratio": self.det_ratio}  # fmt: skip
        return pd.DataFrame(d)


def _parameter(cl: ClosedLoopModel, parameter: str) -> tuple[str, int]:
    s = cl.steady
    name = parameter if parameter.endswith("_ref") else f"{parameter}_ref"
    if name in s.controls:
        return "reference", s.controls.index(name)
    if parameter in s.index_p:
        return "param", s.index_p[parameter]
    raise InputError(
        f"parameter: {parameter!r} is neither a set point ({', '.join(s.controls)}) nor a "
        f"model parameter ({', '.join(s.params)})"
    )


def closed_loop_function(cl: ClosedLoopModel, parameter: str, references=None, params=None):
    """``F(y, mu)`` of the closed-loop equilibria (heading dropped) and what it needs."""
    s = cl.steady
    kind, idx = _parameter(cl, parameter)
    zr = ca.DM(cl.regulator.reference_vector(references))
    p = ca.DM(s.param_vector(params))
    keep = cl._reduced()
    ipsi = s.index_x["psi"]
    y = ca.SX.sym("y", len(keep))
    mu = ca.SX.sym("mu")
    xs = [None] * s.nx
    for j, i in enumerate(keep):
        xs[i] = y[j]
    xs[ipsi] = ca.SX(cl.regulator.heading)
    x = ca.vertcat(*xs)
    zs, ps = ca.SX(zr), ca.SX(p)
    if kind == "reference":
        zs[idx] = mu
    else:
        ps[idx] = mu
    f = ca.Function("fcl", [s.x_sym, s.u_sym, s.p_sym], [s.f_expr])(x, zs, ps)
    F = ca.vertcat(*[f[i] for i in keep])
    return ca.Function("F", [y, mu], [F], ["y", "mu"], ["F"]), kind, idx, keep


def continue_closed_loop(
    cl: ClosedLoopModel,
    parameter: str,
    mu_range: tuple[float, float],
    *,
    references: Mapping[str, float] | None = None,
    params: Mapping[str, float] | None = None,
    start: float | None = None,
    direction: int = -1,
    method: str = "arclength",
    options: Mapping[str, Any] | None = None,
) -> ClosedLoopBranch:
    """Continue the closed-loop equilibria in a set point or parameter.

    Parameters
    ----------
    cl
        The closed loop.
    parameter
        A set point (``V`` or ``V_ref``) or a model parameter (``aileron.position``, ...).
    mu_range
        ``(low, high)``.
    references, params
        The other set points and parameters (default: the design's).
    start
        Starting value (default: the design set point or parameter value).
    direction, method, options
        As for :func:`upsetlab.continuation.continuation`.
    """
    from upsetlab.continuation import ContinuationOptions, continuation

    t0 = time.perf_counter()
    s = cl.steady
    reg = cl.regulator
    F, kind, idx, keep = closed_loop_function(cl, parameter, references, params)
    zr = reg.reference_vector(references)
    p = s.param_vector(params)
    if start is None:
        start = float(zr[idx]) if kind == "reference" else float(p[idx])
    zr0, p0 = zr.copy(), p.copy()
    if kind == "reference":
        zr0[idx] = start
    else:
        p0[idx] = start
    ref_names = dict(zip(reg.regulated, zr0.tolist(), strict=True))
    prm = dict(zip(s.params, p0.tolist(), strict=True))
    eq0 = cl.equilibrium(ref_names, prm)
    y0 = eq0.x[keep]
    # limit crossings of the commands as events
    yfun = ca.Function("ycl", [s.x_sym, s.u_sym, s.p_sym], [s.y_expr])
    ycols = [s.index_y[f"{n}_cmd"] for n in reg.free]

    def _full(yv, muv):
        x = np.zeros(s.nx)
        x[keep] = yv
        x[s.index_x["psi"]] = reg.heading
        z, q = zr.copy(), p.copy()
        if kind == "reference":
            z[idx] = muv
        else:
            q[idx] = muv
        return x, z, q

    events = {}
    for j, n in enumerate(reg.free):
        lo, hi = reg.limits[n]
        span = hi - lo

        def ev(yv, muv, j=j, b=hi, s_=span):
            x, z, q = _full(yv, float(muv))
            return (float(np.asarray(yfun(x, z, q)).ravel()[ycols[j]]) - b) / s_

        def ev_lo(yv, muv, j=j, b=lo, s_=span):
            x, z, q = _full(yv, float(muv))
            return (float(np.asarray(yfun(x, z, q)).ravel()[ycols[j]]) - b) / s_

        events[f"{n}:max"] = ev
        events[f"{n}:min"] = ev_lo
    scale = np.array([cl._xscale(s.states[i]) for i in keep])
    lo, hi = (float(v) for v in mu_range)
    opts = {"events": events, "scale": scale, "mu_scale": max(abs(start), 0.1 * (hi - lo)),
            "max_steps": 800, "ds_max": 0.05}  # fmt: skip
    opts.update(options or {})
    br = continuation(F, y0, start, (lo, hi), method=method, direction=direction,
                      options=ContinuationOptions(**opts))  # fmt: skip
    return _assemble(cl, br, parameter, kind, idx, keep, zr, p, time.perf_counter() - t0)


def _assemble(cl, br, parameter, kind, idx, keep, zr, p, elapsed) -> ClosedLoopBranch:
    s = cl.steady
    reg = cl.regulator
    ac = cl.aircraft.steady
    n = len(br.mu)
    nk = len(keep)
    X = np.zeros((n, s.nx))
    eig = np.zeros((n, nk), dtype=complex)
    slow = np.zeros(n, dtype=complex)
    dcl, dJ, dK = np.zeros(n), np.zeros(n), np.zeros(n)
    cmds = {k: np.zeros(n) for k in reg.free}
    free_idx = [ac.index_u[k] for k in reg.free]
    k8 = [ac.index_x[k] for k in UNKNOWN_STATES]
    reg_idx = [ac.index_y[k] for k in reg.regulated]
    for i in range(n):
        x = np.zeros(s.nx)
        x[keep] = br.y[i]
        x[s.index_x["psi"]] = reg.heading
        z, q = zr.copy(), p.copy()
        if kind == "reference":
            z[idx] = br.mu[i]
        else:
            q[idx] = br.mu[i]
        X[i] = x
        Acl = s.jacobians(x, z, q)[1][np.ix_(keep, keep)]
        w = np.linalg.eigvals(Acl)
        eig[i] = w[np.argsort(-w.real, kind="stable")]
        slow[i] = w[np.argmin(np.abs(w))]
        dcl[i] = np.linalg.det(Acl)
        y = s.output_vector(x, z, q)
        u = reg.u_given.copy()
        for j, k in enumerate(reg.free):
            cmds[k][i] = y[s.index_y[f"{k}_cmd"]]
            u[free_idx[j]] = cmds[k][i]
        xa = x[: ac.nx]
        qa = q if s is ac else q
        _, A, B = ac.jacobians(xa, u, qa)
        _, C, D = ac.output_jacobians(xa, u, qa)
        J = np.block([[A[np.ix_(k8, k8)], B[np.ix_(k8, free_idx)]],
                      [C[np.ix_(reg_idx, k8)], D[np.ix_(reg_idx, free_idx)]]])  # fmt: skip
        dJ[i] = np.linalg.det(J)
        wv = (
            float(z[reg.regulated.index(reg.schedule_variable)])
            if (reg.schedule_kind == "setpoint")
            else float(q[s.index_p[reg.schedule_variable]])
        )
        if reg.method == "lqi":
            dK[i] = np.linalg.det(reg.scheduled(wv)["Ki"])
        else:
            dK[i] = np.nan
    within = np.ones(n, dtype=bool)
    for k, (lo, hi) in ((k, reg.limits[k]) for k in reg.free):
        within &= (cmds[k] >= lo - 1e-12) & (cmds[k] <= hi + 1e-12)
    specials = []
    for sp in br.special_points:
        kindp = sp.kind
        info: dict[str, Any] = {}
        if kindp == "event":
            name = str(sp.data.get("name", sp.data.get("event", "")))
            eff, bound = name.split(":", 1)
            kindp = "saturation"
            info = {"effector": eff, "bound": bound, "limit": reg.limits[eff][bound == "max"]}
        elif kindp == "hopf":
            info = {k: sp.data[k] for k in ("omega",) if k in sp.data}
        x = np.zeros(s.nx)
        x[keep] = sp.y
        z, q = zr.copy(), p.copy()
        if kind == "reference":
            z[idx] = sp.mu
        else:
            q[idx] = sp.mu
        Acl = s.jacobians(x, z, q)[1][np.ix_(keep, keep)]
        w = np.linalg.eigvals(Acl)
        specials.append({
            "kind": kindp, "mu": float(sp.mu), "converged": bool(sp.converged),
            "slowest": [float(w[np.argmin(np.abs(w))].real), float(w[np.argmin(np.abs(w))].imag)],
            "max_real": float(np.max(w.real)), "info": info,
            "state": {nm: float(x[j]) for j, nm in enumerate(s.states)},
        })  # fmt: skip
    states = {k: X[:, i] for i, k in enumerate(s.states)}
    return ClosedLoopBranch(
        parameter=parameter, mu=np.asarray(br.mu, dtype=float), states=states, commands=cmds,
        eigenvalues=eig, slowest=slow, det_cl=dcl, det_J=dJ, det_Ki=dK,
        stable=np.all(eig.real < 0, axis=1), within_limits=within, special_points=specials,
        stop_reason=br.stop_reason, time=elapsed,
    )  # fmt: skip


@dataclass
class ScheduleReport:
    """Closed-loop equilibria and eigenvalues at values of the scheduling set point."""

    variable: str
    values: np.ndarray
    eigenvalues: list[np.ndarray]
    stable: np.ndarray
    within_limits: np.ndarray
    converged: np.ndarray
    max_real: np.ndarray
    gain_norm: np.ndarray
    warnings: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return jsonable({
            "variable": self.variable, "values": self.values,
            "eigenvalues": [[[float(e.real), float(e.imag)] for e in ev]
                            for ev in self.eigenvalues],
            "stable": self.stable, "within_limits": self.within_limits,
            "converged": self.converged, "max_real": self.max_real,
            "gain_norm": self.gain_norm, "warnings": self.warnings,
        })  # fmt: skip


def schedule_report(cl: ClosedLoopModel, values: Sequence[float] | None = None) -> ScheduleReport:
    """Closed-loop equilibrium and stability at values of the scheduling variable.

    Default values: the design points and the midpoints between them (where the gains are
    interpolated).
    """
    reg = cl.regulator
    w = reg.w
    if values is None:
        mids = 0.5 * (w[1:] + w[:-1])
        values = np.sort(np.concatenate([w, mids]))
    values = np.asarray(values, dtype=float)
    evs, stable, within, conv, mr, gn = [], [], [], [], [], []
    for v in values:
        try:
            if reg.schedule_kind == "setpoint":
                e = cl.equilibrium({reg.schedule_variable: float(v)})
            else:
                e = cl.equilibrium(params={reg.schedule_variable: float(v)})
        except Exception:  # noqa: BLE001 - reported as not converged
            evs.append(np.zeros(0, dtype=complex))
            stable.append(False)
            within.append(False)
            conv.append(False)
            mr.append(np.nan)
            gn.append(np.nan)
            continue
        evs.append(e.eigenvalues)
        stable.append(e.stable)
        within.append(e.within_limits)
        conv.append(True)
        mr.append(float(np.max(e.eigenvalues.real)))
        sc = reg.scheduled(float(v))
        gn.append(float(np.linalg.norm(np.hstack([sc["Kx"], sc["Ki"]]), 2)))
    return ScheduleReport(
        variable=reg.schedule_variable, values=values, eigenvalues=evs,
        stable=np.array(stable), within_limits=np.array(within), converged=np.array(conv),
        max_real=np.array(mr), gain_norm=np.array(gn),
    )  # fmt: skip


@dataclass
class ClosedLoopEnvelope:
    """Grid classification of the closed loop over two set points / parameters.

    ``status[i, j]``: 0 usable (equilibrium found, stable, commands within limits),
    1 unstable, 2 beyond effector limits, 3 no closed-loop equilibrium found.
    """

    x_name: str
    y_name: str
    x: np.ndarray
    y: np.ndarray
    status: np.ndarray
    max_real: np.ndarray
    time: float = 0.0
    warnings: list[str] = field(default_factory=list)

    LABELS = ("usable", "unstable", "beyond limits", "no equilibrium")

    @property
    def usable_fraction(self) -> float:
        return float(np.mean(self.status == 0))

    def to_dict(self) -> dict[str, Any]:
        return jsonable({
            "x_name": self.x_name, "y_name": self.y_name, "x": self.x, "y": self.y,
            "status": self.status, "labels": list(self.LABELS), "max_real": self.max_real,
            "usable_fraction": self.usable_fraction, "time": self.time,
            "warnings": self.warnings,
        })  # fmt: skip


def closed_loop_envelope(
    cl: ClosedLoopModel,
    x_name: str,
    x_values: Sequence[float],
    y_name: str,
    y_values: Sequence[float],
) -> ClosedLoopEnvelope:
    """Where the regulated aircraft has a stable closed-loop equilibrium within its limits.

    ``x_name``/``y_name`` are set points (``V``, ``gamma``, ``psi_dot``, ...) or model
    parameters. Each row is warm-started from its neighbour in ``x`` (Newton on the closed
    loop, exact Jacobian); a node whose aircraft state lies outside the model's identified
    range counts as "no equilibrium".
    """
    t0 = time.perf_counter()
    s = cl.steady
    xv = np.asarray(x_values, dtype=float)
    yv = np.asarray(y_values, dtype=float)
    status = np.full((yv.size, xv.size), 3, dtype=int)
    mr = np.full((yv.size, xv.size), np.nan)
    reg = cl.regulator
    for name in (x_name, y_name):
        _parameter(cl, name)

    def split(vals):
        refs, prm = {}, {}
        for k, v in vals.items():
            key = k[:-4] if k.endswith("_ref") else k
            (refs if key in reg.regulated else prm)[key] = v
        return refs, prm

    from upsetlab.bifurcation.trim_branch import validity_box

    box = validity_box(cl.aircraft)
    order = np.argsort(np.abs(xv - float(np.median(reg.w))))
    for i, y in enumerate(yv):
        guess = None
        for j in order:
            refs, prm = split({x_name: float(xv[j]), y_name: float(y)})
            e = None
            # the neighbour's equilibrium first, then the scheduled x*(w): the first root
            # inside the model's identified range counts
            for g in ([guess] if guess is not None else []) + [None]:
                try:
                    cand = cl.equilibrium(refs, prm, guess=g)
                except Exception:  # noqa: BLE001 - no equilibrium from this guess
                    continue
                if all(lo - 1e-9 <= cand.outputs[k] <= hi + 1e-9 for k, (lo, hi) in box.items()
                       if k in cand.outputs):  # fmt: skip
                    e = cand
                    break
            if e is None:
                continue
            guess = e.x
            mr[i, j] = float(np.max(e.eigenvalues.real))
            status[i, j] = 2 if not e.within_limits else (0 if e.stable else 1)
    del s
    return ClosedLoopEnvelope(x_name, y_name, xv, yv, status, mr, time.perf_counter() - t0)
