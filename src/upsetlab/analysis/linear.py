"""Linearization at any point: ``A, B, C, D`` from exact (CasADi) derivatives.

:func:`linearize` evaluates the Jacobians of a compiled system (the nine-state steady system
by default, or the simulation system) and of chosen outputs at ``(x, u, p)`` and returns a
:class:`LinearModel` with modes (:mod:`upsetlab.analysis.modes`), transmission zeros and PBH
tests (:mod:`upsetlab.analysis.zeros`), rank and conditioning of ``B`` and ``C``, and
conversion to python-control (:meth:`LinearModel.to_control`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from upsetlab.analysis.modes import Mode, compute_modes, mode_table, state_scales
from upsetlab.analysis.variables import ALIASES
from upsetlab.analysis.zeros import pbh_controllability, pbh_observability, transmission_zeros
from upsetlab.errors import InputError
from upsetlab.model.compiled import CompiledModel

#: Default outputs: airspeed, aerodynamic angles, body rates and attitude.
DEFAULT_OUTPUTS = ("V", "alpha", "beta", "p", "q", "r", "phi", "theta", "psi")


@dataclass
class LinearModel:
    """``dx = A dx + B du``, ``dy = C dx + D du`` about an operating point.

    Attributes
    ----------
    A, B, C, D
        Matrices (states x states, states x inputs, outputs x states, outputs x inputs).
    states, inputs, outputs
        Names.
    x0, u0, p0, y0
        The operating point (and the outputs there).
    model_name
        Name of the model it came from.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    x0: np.ndarray
    u0: np.ndarray
    p0: np.ndarray
    y0: np.ndarray
    model_name: str = ""
    airspeed: float = field(default=0.0)

    # -- structure ---------------------------------------------------------------------------
    def eigenvalues(self) -> np.ndarray:
        """Eigenvalues of ``A``, sorted by real part."""
        ev = np.linalg.eigvals(self.A)
        return ev[np.lexsort((ev.imag, ev.real))]

    def modes(self) -> list[Mode]:
        """Named modes with frequency, damping, time constants, shapes and PBH measures."""
        V = self.airspeed or 1.0
        modes = compute_modes(self.A, self.states, V)
        As, Bs, Cs = self._scaled()
        for m in modes:
            m.controllable = pbh_controllability(As, Bs, m.eigenvalue)
            m.observable = pbh_observability(As, Cs, m.eigenvalue)
        return modes

    def _scaled(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``A, B, C`` with velocity states divided by the airspeed (comparable units)."""
        s = state_scales(self.states, self.airspeed or 1.0)
        return (self.A * s[None, :]) / s[:, None], self.B / s[:, None], self.C * s[None, :]

    def mode_table(self) -> str:
        """Plain-text table of :meth:`modes`."""
        return mode_table(self.modes())

    def zeros(self) -> np.ndarray:
        """Transmission (invariant) zeros from the Rosenbrock pencil."""
        return transmission_zeros(self.A, self.B, self.C, self.D)

    def controllability(self, tol: float = 1e-9) -> list[dict[str, Any]]:
        """PBH controllability of each eigenvalue: ``sigma_min([A - lam I, B]) / |[A B]|``.

        Computed with the velocity states divided by the airspeed, so the measure compares
        quantities of like size.
        """
        As, Bs, _ = self._scaled()
        return [{"eigenvalue": [float(lam.real), float(lam.imag)],
                 "measure": (s := pbh_controllability(As, Bs, lam)),
                 "controllable": bool(s > tol)} for lam in self.eigenvalues()]  # fmt: skip

    def observability(self, tol: float = 1e-9) -> list[dict[str, Any]]:
        """PBH observability of each eigenvalue: ``sigma_min([A - lam I; C]) / |[A; C]|``."""
        As, _, Cs = self._scaled()
        return [{"eigenvalue": [float(lam.real), float(lam.imag)],
                 "measure": (s := pbh_observability(As, Cs, lam)),
                 "observable": bool(s > tol)} for lam in self.eigenvalues()]  # fmt: skip

    def structure(self) -> dict[str, Any]:
        """Rank and condition number of ``B`` and ``C`` (singular values too)."""
        out = {}
        for name, M in (("B", self.B), ("C", self.C)):
            sv = np.linalg.svd(M, compute_uv=False) if M.size else np.zeros(0)
            rank = int(np.sum(sv > 1e-10 * sv[0])) if sv.size and sv[0] > 0 else 0
            cond = float(sv[0] / sv[-1]) if sv.size and sv[-1] > 0 else float("inf")
            out[name] = {"rank": rank, "shape": list(M.shape), "condition": cond,
                         "singular_values": sv.tolist()}  # fmt: skip
        return out

    # -- transformations ---------------------------------------------------------------------
    def select(self, inputs: Sequence[str] | None = None,
               outputs: Sequence[str] | None = None) -> LinearModel:  # fmt: skip
        """The same model with a subset of inputs and outputs."""
        ii = [self._index(self.inputs, n, "input") for n in (inputs or self.inputs)]
        oo = [self._index(self.outputs, n, "output") for n in (outputs or self.outputs)]
        return self._copy(B=self.B[:, ii], C=self.C[oo], D=self.D[np.ix_(oo, ii)],
                          inputs=tuple(self.inputs[i] for i in ii),
                          outputs=tuple(self.outputs[i] for i in oo), u0=self.u0[ii],
                          y0=self.y0[oo])  # fmt: skip

    def without_states(self, names: Sequence[str]) -> LinearModel:
        """Remove states that no other state depends on (e.g. the ignorable heading ``psi``).

        Raises
        ------
        InputError
            If another state derivative or an output depends on a removed state.
        """
        drop = [self._index(self.states, n, "state") for n in names]
        keep = [i for i in range(len(self.states)) if i not in drop]
        coupling = np.abs(self.A[np.ix_(keep, drop)]).max(initial=0.0)
        out_c = np.abs(self.C[:, drop]).max(initial=0.0)
        if coupling > 1e-12 * max(1.0, np.abs(self.A).max()) or out_c > 0.0:
            raise InputError(f"without_states: other states or outputs depend on {list(names)}")
        return self._copy(A=self.A[np.ix_(keep, keep)], B=self.B[keep], C=self.C[:, keep],
                          states=tuple(self.states[i] for i in keep), x0=self.x0[keep])  # fmt: skip

    def with_wind_states(self) -> LinearModel:
        """Change of state coordinates ``(u, v, w) -> (V, alpha, beta)`` (exact at the point)."""
        idx = [self._index(self.states, n, "state") for n in ("u", "v", "w")]
        u, v, w = (float(self.x0[i]) for i in idx)
        V = np.sqrt(u * u + v * v + w * w)
        uw = u * u + w * w
        # Jacobian of (V, alpha, beta) w.r.t. (u, v, w)
        J = np.array([
            [u / V, v / V, w / V],
            [-w / uw, 0.0, u / uw],
            [-u * v / (V * V * np.sqrt(uw)), np.sqrt(uw) / (V * V), -w * v / (V * V * np.sqrt(uw))],
        ])  # fmt: skip
        T = np.eye(len(self.states))
        T[np.ix_(idx, idx)] = J
        Ti = np.linalg.inv(T)
        states = list(self.states)
        for i, n in zip(idx, ("V", "alpha", "beta"), strict=True):
            states[i] = n
        x0 = self.x0.copy()
        x0[idx] = [V, np.arctan2(w, u), np.arctan2(v, np.sqrt(uw))]
        return self._copy(A=T @ self.A @ Ti, B=T @ self.B, C=self.C @ Ti, states=tuple(states),
                          x0=x0)  # fmt: skip

    def to_control(self):
        """A python-control ``StateSpace`` with the signal names."""
        import control

        return control.ss(self.A, self.B, self.C, self.D, inputs=list(self.inputs),
                          outputs=list(self.outputs), states=list(self.states))  # fmt: skip

    def to_dict(self, *, modes: bool = True, zeros: bool = True) -> dict[str, Any]:
        """JSON-serialisable data (matrices as nested lists; complex as ``[re, im]``)."""
        out: dict[str, Any] = {
            "model": self.model_name,
            "states": list(self.states), "inputs": list(self.inputs),
            "outputs": list(self.outputs),
            "A": self.A.tolist(), "B": self.B.tolist(), "C": self.C.tolist(),
            "D": self.D.tolist(),
            "x0": self.x0.tolist(), "u0": self.u0.tolist(), "y0": self.y0.tolist(),
            "eigenvalues": [[float(e.real), float(e.imag)] for e in self.eigenvalues()],
            "structure": self.structure(),
        }  # fmt: skip
        if modes:
            out["modes"] = [m.to_dict() for m in self.modes()]
        if zeros:
            out["zeros"] = [[float(z.real), float(z.imag)] for z in self.zeros()]
        return out

    def _copy(self, **kw) -> LinearModel:
        data = {k: getattr(self, k) for k in self.__dataclass_fields__}
        data.update(kw)
        return LinearModel(**data)

    @staticmethod
    def _index(names, n, what) -> int:
        if n not in names:
            raise InputError(f"{what} {n!r} is not one of {', '.join(names)}")
        return names.index(n)


def linearize(
    model: CompiledModel,
    x,
    u,
    p=None,
    *,
    outputs: Sequence[str] | None = None,
    system: str = "steady",
) -> LinearModel:
    """Linearize ``model`` at ``(x, u, p)`` with exact derivatives.

    Parameters
    ----------
    model
        Compiled model.
    x, u, p
        Point of the chosen system (vectors; ``p`` defaults to the nominal parameters).
        A :class:`~upsetlab.analysis.trim.TrimResult` may be passed as ``x`` (then ``u`` and
        ``p`` are taken from it and must be None).
    outputs
        Output names (``System.outputs`` or aliases such as ``turn_rate``); default
        :data:`DEFAULT_OUTPUTS`.
    system
        ``"steady"`` (nine states, altitude a parameter) or ``"sim"``.

    Returns
    -------
    LinearModel
    """
    if hasattr(x, "point"):  # a TrimResult (or any result that carries its operating point)
        x, u, p = x.point
    if system not in ("steady", "sim"):
        raise InputError(f"system: {system!r} is not 'steady' or 'sim'")
    sysm = model.steady if system == "steady" else model.sim
    if x is None or u is None:
        raise InputError(f"linearize: {'x' if x is None else 'u'} is None (expected the state "
                         "and control vectors of a trim, e.g. TrimResult.x and .u)")  # fmt: skip
    x = np.asarray(x, dtype=float).ravel()
    u = np.asarray(u, dtype=float).ravel()
    p = sysm.nominal if p is None else np.asarray(p, dtype=float).ravel()
    for vec, n, what in ((x, sysm.nx, "x"), (u, sysm.nu, "u"), (p, sysm.n_p, "p")):
        if vec.size != n:
            raise InputError(f"linearize: {what} has {vec.size} values (expected {n}, one per "
                             f"{ {'x': 'state', 'u': 'control', 'p': 'parameter'}[what]} of the "
                             f"{system} system)")  # fmt: skip
    names = []
    for o in outputs or DEFAULT_OUTPUTS:
        key = o if o in sysm.index_y else ALIASES.get(o.lower().replace(" ", "_"), o)
        if key not in sysm.index_y:
            raise InputError(
                f"outputs: {o!r} is not an output of the model (outputs: {', '.join(sysm.outputs)})"
            )
        names.append(key)
    _, A, B = sysm.jacobians(x, u, p)
    y, C, D = sysm.output_jacobians(x, u, p)
    rows = [sysm.index_y[n] for n in names]
    V = float(y[sysm.index_y["V"]])
    return LinearModel(
        A=A, B=B, C=C[rows], D=D[rows], states=sysm.states, inputs=sysm.controls,
        outputs=tuple(names), x0=x, u0=u, p0=p, y0=y[rows], model_name=model.name, airspeed=V,
    )  # fmt: skip
