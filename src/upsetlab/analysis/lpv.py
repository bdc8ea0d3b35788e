"""Linear parameter-varying families: linearizations along a sequence of operating points.

:func:`lpv_family` takes any sequence of points — trims on a grid (:func:`trim_sequence`), or
later the points of a continuation branch — and stacks ``A(mu), B(mu), C(mu), D(mu)`` with
the operating points and the scheduling variable(s). :meth:`LPVFamily.save` writes NumPy
``.npz`` or MATLAB ``.mat`` (:func:`scipy.io.savemat`).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from upsetlab.analysis.linear import linearize
from upsetlab.analysis.motions import SteadyMotion
from upsetlab.errors import InputError
from upsetlab.model.compiled import CompiledModel


@dataclass
class LPVFamily:
    """Stacked linearizations: ``A[k]`` is the state matrix at point ``k``.

    Attributes
    ----------
    A, B, C, D
        Arrays of shape ``(N, n, n)``, ``(N, n, m)``, ``(N, p, n)``, ``(N, p, m)``.
    X, U, P, Y
        Operating points: states, controls, parameters, outputs (``N x ...``).
    schedule
        Scheduling variables by name, each an array of length ``N``.
    states, inputs, outputs, params
        Names.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    X: np.ndarray
    U: np.ndarray
    P: np.ndarray
    Y: np.ndarray
    schedule: dict[str, np.ndarray]
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    params: tuple[str, ...]
    model_name: str = ""

    def __len__(self) -> int:
        return self.A.shape[0]

    def arrays(self) -> dict[str, Any]:
        """Everything as arrays (for saving)."""
        out: dict[str, Any] = {
            "A": self.A, "B": self.B, "C": self.C, "D": self.D,
            "X": self.X, "U": self.U, "P": self.P, "Y": self.Y,
            "states": np.array(self.states), "inputs": np.array(self.inputs),
            "outputs": np.array(self.outputs), "params": np.array(self.params),
            "schedule_names": np.array(list(self.schedule)),
            "model": np.array(self.model_name),
        }  # fmt: skip
        for k, v in self.schedule.items():
            out[f"schedule_{k}"] = v
        return out

    def save(self, path: str | Path) -> Path:
        """Write ``.npz`` (NumPy) or ``.mat`` (MATLAB, via :func:`scipy.io.savemat`)."""
        path = Path(path)
        data = self.arrays()
        if path.suffix == ".npz":
            np.savez(path, **data)
        elif path.suffix == ".mat":
            from scipy.io import savemat

            mat = {k.replace(".", "_"): v for k, v in data.items()}
            for k in ("states", "inputs", "outputs", "params", "schedule_names"):
                mat[k] = np.array(list(data[k]), dtype=object)
            savemat(path, mat, do_compression=True)
        else:
            raise InputError(f"save: {str(path)!r} must end in .npz or .mat")
        return path

    @classmethod
    def load_npz(cls, path: str | Path) -> LPVFamily:
        """Read back a family written by :meth:`save` to ``.npz``."""
        d = np.load(Path(path), allow_pickle=False)
        names = [str(s) for s in d["schedule_names"]]
        return cls(
            A=d["A"], B=d["B"], C=d["C"], D=d["D"], X=d["X"], U=d["U"], P=d["P"], Y=d["Y"],
            schedule={n: d[f"schedule_{n}"] for n in names},
            states=tuple(str(s) for s in d["states"]), inputs=tuple(str(s) for s in d["inputs"]),
            outputs=tuple(str(s) for s in d["outputs"]), params=tuple(str(s) for s in d["params"]),
            model_name=str(d["model"]),
        )  # fmt: skip


def lpv_family(
    model: CompiledModel,
    points: Iterable[Any],
    *,
    outputs: Sequence[str] | None = None,
    schedule: Mapping[str, Sequence[float]] | None = None,
) -> LPVFamily:
    """Linearize along a sequence of operating points.

    Parameters
    ----------
    model
        Compiled model.
    points
        ``(x, u, p)`` triples of the steady system, or :class:`TrimResult` objects.
    outputs
        Output names (see :func:`upsetlab.analysis.linear.linearize`).
    schedule
        Scheduling variables by name (arrays of the same length as ``points``). Default: for
        trims, every regulated variable of their motions; otherwise the point index.

    Returns
    -------
    LPVFamily
    """
    from upsetlab.analysis.trim import TrimResult

    pts = list(points)
    if not pts:
        raise InputError("lpv_family: no points given")
    lins = []
    trims = []
    for k, pt in enumerate(pts):
        if isinstance(pt, TrimResult):
            trims.append(pt)
            x, u, p = pt.point
        else:
            try:
                x, u, p = pt
            except (TypeError, ValueError):
                raise InputError(
                    f"lpv_family: point {k} is not (x, u, p) nor a TrimResult"
                ) from None
        lins.append(linearize(model, x, u, p, outputs=outputs))
    if schedule is None:
        if len(trims) == len(pts):
            keys = list(trims[0].motion.regulate)
            schedule = {k: [t.motion.regulate.get(k, np.nan) for t in trims] for k in keys}
            schedule["altitude"] = [t.motion.altitude for t in trims]
        else:
            schedule = {"index": list(range(len(pts)))}
    sched = {}
    for k, v in schedule.items():
        arr = np.asarray(v, dtype=float).ravel()
        if arr.size != len(pts):
            raise InputError(f"schedule {k}: {arr.size} values for {len(pts)} points")
        sched[k] = arr
    sysm = model.steady
    return LPVFamily(
        A=np.stack([m.A for m in lins]), B=np.stack([m.B for m in lins]),
        C=np.stack([m.C for m in lins]), D=np.stack([m.D for m in lins]),
        X=np.stack([m.x0 for m in lins]), U=np.stack([m.u0 for m in lins]),
        P=np.stack([m.p0 for m in lins]), Y=np.stack([m.y0 for m in lins]),
        schedule=sched, states=lins[0].states, inputs=lins[0].inputs,
        outputs=lins[0].outputs, params=sysm.params, model_name=model.name,
    )  # fmt: skip


def trim_sequence(
    model: CompiledModel,
    motions: Iterable[SteadyMotion],
    **trim_kw: Any,
) -> list[Any]:
    """Trim a sequence of motions, each warm-started from the previous converged trim.

    Parameters
    ----------
    model
        The compiled model.
    motions
        Steady motions, trimmed in order.
    **trim_kw
        Keywords of :func:`~upsetlab.analysis.trim.trim` (unknown ones are refused by it).

    Returns
    -------
    list of TrimResult
        One per motion (converged or not).
    """
    from upsetlab.analysis.trim import trim

    out = []
    prev = None
    for mot in motions:
        res = trim(model, mot, initial_guess=prev, **trim_kw)
        out.append(res)
        if res.converged:
            prev = res
    return out
