"""Blended polynomial component: local polynomials joined by normalized Gaussian weights.

The original NASA GTM aerodynamic polynomial models were identified on overlapping subspaces
of angle of attack and blended across the breakpoints with Gaussian weighting. This component
evaluates

.. math::

    f(x) = \\sum_i w_i(a) P_i(x), \\qquad
    w_i(a) = \\frac{\\exp(-(a - c_i)^2 / (2 s^2))}{\\sum_j \\exp(-(a - c_j)^2 / (2 s^2))}

with ``a`` the blend input, ``c_i`` the centers (breakpoints), ``s`` the width and ``P_i`` the
polynomial of piece ``i``. The weights are positive, sum to one (partition of unity) and are
C-infinity in ``a``, so ``f`` is C-infinity wherever the polynomials are.

Two options follow a table whose character changes along ``a``:

* ``widths`` - one width ``s_i`` per center instead of one for all, so that densely placed
  centers (a sharp bump of the data) get narrow weights and sparse ones wide weights;
* ``centered`` - piece ``i`` is a polynomial in ``a - c_i`` instead of ``a``. A local fit is
  made in that variable; written in raw powers of ``a`` each of its terms ``(a - c_i)^k``
  would become ``k + 1`` terms with coefficients that cancel (cost, and rounding of order
  ``|c_i|^k`` times the coefficients).

Numerically the weights are the soft-max of ``u_i = ((a - cbar)(c_i - cbar) - (c_i - cbar)^2 /
2) / s^2`` (the common factor ``exp(-(a - cbar)^2 / (2 s^2))`` cancels; with ``widths``,
``u_i = -(a - c_i)^2 / (2 s_i^2)``), shifted by ``max_i u_i`` in the numeric backends so that
nothing overflows or underflows far from the centers. The shift does not change the value
(nor, analytically, any derivative).
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Field, model_validator

from upsetlab.model.aero.components import (
    FiniteFloat,
    Monomial,
    _check_boxes,
    _convert_box,
    _convert_terms,
    _held_env,
    _memo,
    _Strict,
)
from upsetlab.model.aero.polyeval import eval_polynomial


class BlendedPolynomialComponent(_Strict):
    """Polynomials ``pieces[i]`` blended in ``blend_input`` around ``centers[i]``.

    ``width`` is the standard deviation ``s`` of the Gaussian weights, in the units of
    ``blend_input``; or ``widths`` gives one per center (exactly one of the two). With
    ``centered``, piece ``i`` is a polynomial in ``blend_input`` minus its own center (its
    monomials' powers of ``blend_input`` are powers of that difference). ``validity`` is an
    optional information box and ``saturation`` an optional box the inputs are smoothly held
    to (the weights and the pieces both see the held inputs), as for
    :class:`~upsetlab.model.aero.components.PolynomialComponent`.

    Optionally a second blend input (``blend_input_2``, ``centers_2``, ``width_2``): the
    weights are then the products ``w_i(a) v_j(b)`` (again a C-infinity partition of unity)
    and ``pieces`` has ``len(centers) * len(centers_2)`` polynomials, row-major (piece
    ``i * len(centers_2) + j`` belongs to ``(centers[i], centers_2[j])``). This follows a
    table that is piecewise linear in two inputs (a control surface's effectiveness between
    its breakpoints) with local polynomials instead of one global one.
    """

    kind: Literal["blended"] = "blended"
    name: str = ""
    blend_input: str = Field(min_length=1)
    centers: list[FiniteFloat] = Field(min_length=1)
    width: Annotated[float, Field(gt=0, allow_inf_nan=False)] | None = None
    widths: list[Annotated[float, Field(gt=0, allow_inf_nan=False)]] | None = None
    centered: bool = False
    pieces: list[list[Monomial]] = Field(min_length=1)
    validity: dict[str, Annotated[list[FiniteFloat], Field(min_length=2, max_length=2)]] | None = (
        None
    )
    saturation: (
        dict[str, Annotated[list[FiniteFloat], Field(min_length=2, max_length=2)]] | None
    ) = None
    blend_input_2: str | None = None
    centers_2: list[FiniteFloat] | None = None
    width_2: Annotated[float, Field(gt=0, allow_inf_nan=False)] | None = None
    scale: FiniteFloat = 1.0

    @model_validator(mode="after")
    def _check(self) -> BlendedPolynomialComponent:
        second = (self.blend_input_2, self.centers_2, self.width_2)
        if any(v is not None for v in second) and any(v is None for v in second):
            raise ValueError(
                "blend_input_2, centers_2, width_2: give all three (a second blend input) or none"
            )
        if (self.width is None) == (self.widths is None):
            raise ValueError(
                "width, widths: give exactly one (one Gaussian width for all centers, or one "
                "per center)"
            )
        if self.widths is not None and len(self.widths) != len(self.centers):
            raise ValueError(
                f"widths: {len(self.widths)} widths for {len(self.centers)} centers (expected "
                "one per center)"
            )
        n2 = len(self.centers_2) if self.centers_2 is not None else 1
        if self.centers_2 is not None and not self.centers_2:
            raise ValueError("centers_2: empty (expected at least one center)")
        if len(self.pieces) != len(self.centers) * n2:
            raise ValueError(
                f"pieces: {len(self.pieces)} polynomials for {len(self.centers)} x {n2} "
                "centers (expected one polynomial per center)"
            )
        for label, c in (("centers", self.centers), ("centers_2", self.centers_2 or [])):
            if any(b <= a for a, b in zip(c, c[1:], strict=False)):
                raise ValueError(f"{label}: {c} is not strictly increasing")
        if self.blend_input_2 is not None and self.blend_input_2 == self.blend_input:
            raise ValueError(f"blend_input_2: {self.blend_input_2!r} repeats blend_input")
        _check_boxes(self.validity, self.saturation)
        return self

    def input_names(self) -> set[str]:
        names = {self.blend_input} | ({self.blend_input_2} if self.blend_input_2 else set())
        for piece in self.pieces:
            for t in piece:
                names |= set(t.powers)
        return names | set(self.validity or {}) | set(self.saturation or {})

    def weights(self, ops, a) -> list[Any]:
        """The normalized Gaussian weights ``w_i(a)`` of the first blend input."""
        return gaussian_weights(ops, a, self.centers, self.widths or self.width)

    def piece_weights(self, ops, env: dict[str, Any]) -> list[Any]:
        """The weight of each piece (products of both inputs' weights if there are two)."""
        ws = self.weights(ops, env[self.blend_input])
        if self.blend_input_2 is None:
            return ws
        vs = gaussian_weights(ops, env[self.blend_input_2], self.centers_2, self.width_2)
        return [w * v for w in ws for v in vs]

    def piece_env(self, ops, env: dict[str, Any], i: int) -> dict[str, Any]:
        """The inputs piece ``i`` is a polynomial in: ``env``, or with ``centered`` the blend
        input minus the piece's own center."""
        if not self.centered:
            return env
        n2 = len(self.centers_2) if self.centers_2 is not None else 1
        a = self.blend_input
        return {**env, a: env[a] - ops.const(self.centers[i // n2])}

    def evaluate(self, ops, env: dict[str, Any]):
        env = _held_env(ops, env, self.saturation)
        ws = self.piece_weights(ops, env)
        value = None
        for i, (w, piece) in enumerate(zip(ws, self.pieces, strict=True)):
            term = w * eval_polynomial(ops, self.piece_env(ops, env, i), piece)
            value = term if value is None else value + term
        return value if self.scale == 1.0 else self.scale * value

    def converted(self, k: dict[str, float]) -> BlendedPolynomialComponent:
        kb = k.get(self.blend_input, 1.0)
        n2 = len(self.centers_2) if self.centers_2 is not None else 1
        centers = [c * kb for c in self.centers]
        order = sorted(range(len(centers)), key=lambda i: centers[i])  # kb < 0 reverses
        extra: dict[str, Any] = {}
        order2 = list(range(n2))
        if self.blend_input_2 is not None:
            k2 = k.get(self.blend_input_2, 1.0)
            c2 = [c * k2 for c in self.centers_2]
            order2 = sorted(range(n2), key=lambda j: c2[j])
            extra = {"blend_input_2": self.blend_input_2, "centers_2": [c2[j] for j in order2],
                     "width_2": self.width_2 * abs(k2)}  # fmt: skip
        if self.widths is not None:
            extra["widths"] = [self.widths[i] * abs(kb) for i in order]
        else:
            extra["width"] = self.width * abs(kb)
        return BlendedPolynomialComponent(
            name=self.name,
            blend_input=self.blend_input,
            centers=[centers[i] for i in order],
            centered=self.centered,
            pieces=[_convert_terms(self.pieces[i * n2 + j], k) for i in order for j in order2],
            validity=_convert_box(self.validity, k),
            saturation=_convert_box(self.saturation, k),
            scale=self.scale,
            **extra,
        )


def gaussian_weights(ops, a, centers: list[float], width: float | list[float]) -> list[Any]:
    """Normalized Gaussian weights of ``a`` about ``centers`` (shared per CasADi model).

    ``width``: one standard deviation for all centers, or a list of one per center.
    """
    key = ("blend", tuple(centers), tuple(width) if isinstance(width, list) else width)
    return _memo(ops, key, a, lambda: _gaussian_weights(ops, a, centers, width))


def _gaussian_weights(ops, a, centers: list[float], width: float | list[float]) -> list[Any]:
    us = []
    if not isinstance(width, list):
        cbar = 0.5 * (centers[0] + centers[-1])
        inv = 1.0 / width**2
        d = a - ops.const(cbar)
        for c in centers:
            dc = c - cbar
            us.append(d * ops.const(dc * inv) - ops.const(0.5 * dc * dc * inv))
    else:
        for c, s in zip(centers, width, strict=True):
            d = a - ops.const(c)
            us.append(d * d * ops.const(-0.5 / s**2))
    if len(us) == 1:
        return [ops.const(1.0)]
    if getattr(ops, "name", "") != "sympy":  # overflow guard (value unchanged)
        m = us[0]
        for u in us[1:]:
            m = ops.fmax(m, u)
        us = [u - m for u in us]
    es = [ops.exp(u) for u in us]
    total = es[0]
    for e in es[1:]:
        total = total + e
    return [e / total for e in es]


__all__ = ["BlendedPolynomialComponent", "gaussian_weights"]
