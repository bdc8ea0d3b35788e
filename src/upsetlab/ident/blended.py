"""Blended subspace models: MOF polynomials on overlapping intervals of one input.

The original GTM aerodynamic model was described as polynomials identified on overlapping
angle-of-attack subspaces and blended with Gaussian weighting across the breakpoints.
:func:`mof_blended` reproduces that construction:

1. for each breakpoint ``c_i`` a subspace ``[c_{i-1} - overlap (c_i - c_{i-1}),
   c_{i+1} + overlap (c_{i+1} - c_i)]`` of the blend input (unbounded at the two ends);
2. a model structure on each subspace by :func:`upsetlab.ident.mof`;
3. the pieces joined by normalized Gaussian weights of width ``width``
   (:class:`~upsetlab.model.aero.blended.BlendedPolynomialComponent`), and - with
   ``joint_refit`` (default) - all piece coefficients re-estimated together by least squares
   of the *blended* model on all the data, so that the blend itself is what is fitted.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import scipy.linalg as sla

from upsetlab._threads import single_blas_thread
from upsetlab.errors import InputError
from upsetlab.ident.data import DataLike, prepare_data
from upsetlab.ident.mof import MOFResult, _monomial_matrix, format_term, mof
from upsetlab.model.aero.blended import BlendedPolynomialComponent
from upsetlab.model.aero.components import Monomial


@dataclass
class BlendedMOFResult:
    """A blended model: one polynomial per breakpoint of ``blend_input``."""

    target: str
    inputs: list[str]
    blend_input: str
    centers: list[float]
    width: float
    subspaces: list[tuple[float, float]]
    piece_terms: list[list[dict[str, int]]]
    piece_coefficients: list[np.ndarray]
    piece_standard_errors: list[np.ndarray]
    pieces: list[MOFResult] = field(repr=False)
    r2: float = float("nan")
    fit_error_percent: float = float("nan")
    rms_error: float = float("nan")
    n_points: int = 0
    input_ranges: dict[str, tuple[float, float]] = field(default_factory=dict)
    joint_refit: bool = True
    blend: str = "gaussian"

    def to_component(
        self, name: str = "", validity: Mapping[str, Sequence[float]] | str | None = "data"
    ) -> BlendedPolynomialComponent:
        """The model as a :class:`BlendedPolynomialComponent` (validity box: data range)."""
        if isinstance(validity, str):
            if validity != "data":
                raise InputError(f"validity: {validity!r} (expected 'data', a dict or None)")
            box = {n: [float(lo), float(hi)] for n, (lo, hi) in self.input_ranges.items()}
        elif validity is None:
            box = None
        else:
            box = {n: [float(v) for v in b] for n, b in validity.items()}
        return BlendedPolynomialComponent(
            name=name,
            blend_input=self.blend_input,
            centers=[float(c) for c in self.centers],
            **_weight_fields(self.blend, self.width),
            pieces=[
                [
                    Monomial(coefficient=float(c), powers={k: int(e) for k, e in t.items()})
                    for t, c in zip(terms, coefs, strict=True)
                ]
                for terms, coefs in zip(self.piece_terms, self.piece_coefficients, strict=True)
            ],
            validity=box,
        )

    def predict(self, data: DataLike) -> np.ndarray:
        """Blended model output at the points of ``data``."""
        from upsetlab.model.backend import NUMPY

        comp = self.to_component(validity=None)
        cols = list(data.columns) if hasattr(data, "columns") else list(data)
        env = {}
        for n in comp.input_names():
            if n not in cols:
                raise InputError(
                    f"data: no column {n!r} (available columns: {', '.join(map(str, cols))})"
                )
            env[n] = np.asarray(data[n], dtype=float)
        shape = np.broadcast_shapes(*[v.shape for v in env.values()])
        return np.broadcast_to(comp.evaluate(NUMPY, env), shape).astype(float)

    def to_dict(self) -> dict[str, Any]:
        """JSON-serialisable summary."""
        return {
            "target": self.target,
            "inputs": list(self.inputs),
            "blend_input": self.blend_input,
            "centers": [float(c) for c in self.centers],
            "width": float(self.width),
            "subspaces": [[float(a), float(b)] for a, b in self.subspaces],
            "joint_refit": self.joint_refit,
            "blend": self.blend,
            "pieces": [
                [
                    {
                        "powers": {k: int(e) for k, e in t.items()},
                        "label": format_term(t),
                        "coefficient": float(c),
                        "standard_error": float(s),
                    }
                    for t, c, s in zip(terms, coefs, ses, strict=True)
                ]
                for terms, coefs, ses in zip(
                    self.piece_terms,
                    self.piece_coefficients,
                    self.piece_standard_errors,
                    strict=True,
                )
            ],
            "r2": float(self.r2),
            "fit_error_percent": float(self.fit_error_percent),
            "rms_error": float(self.rms_error),
            "n_points": int(self.n_points),
        }

    def summary(self) -> str:
        """Text table of the pieces."""
        lines = [
            f"Blended MOF model of {self.target!r}: {len(self.centers)} pieces in "
            f"{self.blend_input} ("
            + ("compact weights" if self.blend == "compact" else f"width {self.width:g}")
            + f"), R^2 = {self.r2:.6f}, fit error = "
            f"{self.fit_error_percent:.3f} % of rms"
        ]
        for c, (lo, hi), terms, coefs in zip(
            self.centers, self.subspaces, self.piece_terms, self.piece_coefficients, strict=True
        ):
            lines.append(f"  piece at {self.blend_input} = {c:g} (fitted on [{lo:g}, {hi:g}]):")
            for t, v in zip(terms, coefs, strict=True):
                lines.append(f"    {format_term(t):<28s} {v:>14.6g}")
        return "\n".join(lines)


def _weight_fields(blend: str, width: float) -> dict[str, Any]:
    """The component fields of the weights: compact ones have no width."""
    return {"blend": "compact"} if blend == "compact" else {"width": float(width)}


def _blend_weights(
    a: np.ndarray, centers: Sequence[float], width: float, blend: str = "gaussian"
) -> np.ndarray:
    from upsetlab.model.backend import NUMPY

    comp = BlendedPolynomialComponent(
        blend_input="a",
        centers=[float(c) for c in centers],
        pieces=[[] for _ in centers],
        **_weight_fields(blend, width),
    )
    ws = comp.weights(NUMPY, np.asarray(a, dtype=float))
    return np.column_stack([np.broadcast_to(w, a.shape) for w in ws])


@single_blas_thread()  # small dense work: BLAS threads only slow it down
def mof_blended(
    data: DataLike,
    target: str | Sequence[float] | np.ndarray,
    inputs: Sequence[str],
    max_order: Mapping[str, int] | int,
    breakpoints: Sequence[float],
    blend_input: str = "alpha",
    overlap: float = 0.25,
    width: float | None = None,
    *,
    joint_refit: bool = True,
    blend: str = "gaussian",
    weights: str | Sequence[float] | np.ndarray | None = None,
    min_points: int | None = None,
    **mof_kwargs: Any,
) -> BlendedMOFResult:
    """Identify polynomials on overlapping subspaces of ``blend_input`` and blend them.

    Parameters
    ----------
    data, target, inputs, max_order
        As for :func:`upsetlab.ident.mof`; ``blend_input`` must be a column of ``data``
        (usually also one of ``inputs``).
    breakpoints
        Strictly increasing centers ``c_i`` of the pieces (values of ``blend_input``).
    blend_input
        The input along which the pieces are blended.
    overlap
        Each subspace reaches ``overlap`` of the neighboring interval beyond the neighboring
        centers (``0``: from ``c_{i-1}`` to ``c_{i+1}``).
    width
        Standard deviation of the Gaussian weights (default: half the mean breakpoint spacing).
    joint_refit
        Re-estimate all piece coefficients together by least squares of the blended model.
    blend
        ``"gaussian"`` (the paper's normalized Gaussian weights) or ``"compact"`` (C-infinity
        weights of compact support, two pieces at a time, no ``width``; see
        :class:`~upsetlab.model.aero.blended.BlendedPolynomialComponent`).
    weights
        Optional point weights (as for :func:`mof`).
    min_points
        Minimum points in a subspace (default 20; each piece also needs more points than
        candidates).
    **mof_kwargs
        Passed to :func:`mof` for each piece (``max_total_order``, ``seed``, ``method``, ...).
    """
    bps = [float(b) for b in breakpoints]
    if not bps:
        raise InputError("breakpoints: empty (expected at least one center)")
    if any(b2 <= b1 for b1, b2 in zip(bps, bps[1:], strict=False)):
        raise InputError(f"breakpoints: {bps} is not strictly increasing")
    if not overlap >= 0:
        raise InputError(f"overlap: {overlap!r} (expected >= 0)")
    if blend not in ("gaussian", "compact"):
        raise InputError(f"blend: {blend!r} (expected 'gaussian' or 'compact')")
    inputs = [inputs] if isinstance(inputs, str) else list(inputs)
    all_inputs = inputs + ([blend_input] if blend_input not in inputs else [])
    clean = prepare_data(data, target, all_inputs, weights)
    a = clean.x[blend_input]
    z = clean.z
    n = len(z)
    if width is None:
        width = 0.5 * (bps[-1] - bps[0]) / (len(bps) - 1) if len(bps) > 1 else float(np.ptp(a))
    width = float(width)
    if not width > 0 or not math.isfinite(width):
        raise InputError(f"width: {width!r} (expected a positive number)")
    cols = {nm: clean.x[nm] for nm in inputs}
    frame = dict(cols)
    tname = "__z__"
    frame[tname] = z
    w = clean.weights
    pieces: list[MOFResult] = []
    subspaces = []
    for i, c in enumerate(bps):
        lo = -math.inf if i == 0 else bps[i - 1] - overlap * (c - bps[i - 1])
        hi = math.inf if i == len(bps) - 1 else bps[i + 1] + overlap * (bps[i + 1] - c)
        sel = (a >= lo) & (a <= hi)
        subspaces.append((max(lo, float(a.min())), min(hi, float(a.max()))))
        need = min_points if min_points is not None else 20
        if sel.sum() < need:
            raise InputError(
                f"breakpoints[{i}] = {c:g}: only {int(sel.sum())} points in its subspace "
                f"[{lo:g}, {hi:g}] of {blend_input} (expected at least {need})"
            )
        sub = {k: v[sel] for k, v in frame.items()}
        try:
            res = mof(
                sub, tname, inputs, max_order, weights=None if w is None else w[sel], **mof_kwargs
            )
        except InputError as exc:
            raise InputError(
                f"breakpoints[{i}] = {c:g} (subspace [{lo:g}, {hi:g}] of {blend_input}): {exc}"
            ) from None
        res.target = clean.target_name
        pieces.append(res)
    piece_terms = [list(p.terms) for p in pieces]
    piece_coefs = [np.asarray(p.coefficients, dtype=float) for p in pieces]
    piece_ses = [np.asarray(p.standard_errors, dtype=float) for p in pieces]
    wts = _blend_weights(a, bps, width, blend)
    sw = None if w is None else np.sqrt(w)
    if joint_refit:
        blocks = []
        for i, terms in enumerate(piece_terms):
            if terms:
                blocks.append(_monomial_matrix(cols, terms, n) * wts[:, i : i + 1])
        if blocks:
            mat = np.hstack(blocks)
            zw = z.copy()
            if sw is not None:
                mat *= sw[:, None]
                zw = z * sw
            scale = np.linalg.norm(mat, axis=0)
            scale[scale == 0] = 1.0
            mat /= scale
            q, r = sla.qr(mat, mode="economic", overwrite_a=True, check_finite=False)
            qz = q.T @ zw
            res = zw - q @ qz
            p = mat.shape[1]
            s2 = float(res @ res) / max(n - p, 1)
            rinv = np.linalg.pinv(r)
            coef = (rinv @ qz) / scale
            se = np.sqrt(np.maximum(np.diag(rinv @ rinv.T) * s2, 0.0)) / scale
            k0 = 0
            for i, terms in enumerate(piece_terms):
                piece_coefs[i] = coef[k0 : k0 + len(terms)]
                piece_ses[i] = se[k0 : k0 + len(terms)]
                k0 += len(terms)
    result = BlendedMOFResult(
        target=clean.target_name,
        inputs=inputs,
        blend_input=blend_input,
        centers=bps,
        width=width,
        subspaces=subspaces,
        piece_terms=piece_terms,
        piece_coefficients=piece_coefs,
        piece_standard_errors=piece_ses,
        pieces=pieces,
        n_points=n,
        input_ranges={nm: (float(v.min()), float(v.max())) for nm, v in clean.x.items()},
        joint_refit=joint_refit,
        blend=blend,
    )
    yhat = result.predict(clean.x)
    resid = z - yhat
    if sw is not None:
        resid = resid * sw
    zmean = float(np.mean(z) if w is None else np.sum(w * z) / np.sum(w))
    dev = (z - zmean) if sw is None else (z - zmean) * sw
    sse = float(resid @ resid)
    result.r2 = 1.0 - sse / float(dev @ dev)
    zr = math.sqrt(float(np.mean(z**2 if w is None else w * z**2)))
    result.rms_error = math.sqrt(sse / n)
    result.fit_error_percent = 100.0 * result.rms_error / zr if zr > 0 else float("nan")
    return result


__all__ = ["BlendedMOFResult", "mof_blended"]
