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

Numerically the weights are the soft-max of ``u_i = ((a - cbar)(c_i - cbar) - (c_i - cbar)^2 /
2) / s^2`` (the common factor ``exp(-(a - cbar)^2 / (2 s^2))`` cancels), shifted by
``max_i u_i`` in the numeric backends so that nothing overflows or underflows far from the
centers. The shift does not change the value (nor, analytically, any derivative).
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Field, model_validator

from upsetlab.model.aero.components import (
    FiniteFloat,
    Monomial,
    _convert_terms,
    _Strict,
)
from upsetlab.model.aero.polyeval import eval_polynomial


class BlendedPolynomialComponent(_Strict):
    """Polynomials ``pieces[i]`` blended in ``blend_input`` around ``centers[i]``.

    ``width`` is the standard deviation ``s`` of the Gaussian weights, in the units of
    ``blend_input``. ``validity`` is an optional information box as for
    :class:`~upsetlab.model.aero.components.PolynomialComponent`.
    """

    kind: Literal["blended"] = "blended"
    name: str = ""
    blend_input: str = Field(min_length=1)
    centers: list[FiniteFloat] = Field(min_length=1)
    width: Annotated[float, Field(gt=0, allow_inf_nan=False)]
    pieces: list[list[Monomial]] = Field(min_length=1)
    validity: dict[str, Annotated[list[FiniteFloat], Field(min_length=2, max_length=2)]] | None = (
        None
    )
    scale: FiniteFloat = 1.0

    @model_validator(mode="after")
    def _check(self) -> BlendedPolynomialComponent:
        if len(self.pieces) != len(self.centers):
            raise ValueError(
                f"pieces: {len(self.pieces)} polynomials for {len(self.centers)} centers "
                "(expected one polynomial per center)"
            )
        c = self.centers
        if any(b <= a for a, b in zip(c, c[1:], strict=False)):
            raise ValueError(f"centers: {c} is not strictly increasing")
        for name, (lo, hi) in (self.validity or {}).items():
            if not lo < hi:
                raise ValueError(f"validity.{name}: [{lo}, {hi}] is empty (expected low < high)")
        return self

    def input_names(self) -> set[str]:
        names = {self.blend_input}
        for piece in self.pieces:
            for t in piece:
                names |= set(t.powers)
        return names | set(self.validity or {})

    def weights(self, ops, a) -> list[Any]:
        """The normalized Gaussian weights ``w_i(a)`` over backend ``ops``."""
        cbar = 0.5 * (self.centers[0] + self.centers[-1])
        inv = 1.0 / self.width**2
        d = a - ops.const(cbar)
        us = []
        for c in self.centers:
            dc = c - cbar
            us.append(d * ops.const(dc * inv) - ops.const(0.5 * dc * dc * inv))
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

    def evaluate(self, ops, env: dict[str, Any]):
        ws = self.weights(ops, env[self.blend_input])
        value = None
        for w, piece in zip(ws, self.pieces, strict=True):
            term = w * eval_polynomial(ops, env, piece)
            value = term if value is None else value + term
        return value if self.scale == 1.0 else self.scale * value

    def converted(self, k: dict[str, float]) -> BlendedPolynomialComponent:
        kb = k.get(self.blend_input, 1.0)
        validity = None
        if self.validity is not None:
            validity = {n: [b * k.get(n, 1.0) for b in box] for n, box in self.validity.items()}
        centers = [c * kb for c in self.centers]
        if kb < 0:  # keep the centers increasing under a sign-reversing conversion
            order = sorted(range(len(centers)), key=lambda i: centers[i])
        else:
            order = list(range(len(centers)))
        return BlendedPolynomialComponent(
            name=self.name,
            blend_input=self.blend_input,
            centers=[centers[i] for i in order],
            width=self.width * abs(kb),
            pieces=[_convert_terms(self.pieces[i], k) for i in order],
            validity=validity,
            scale=self.scale,
        )


__all__ = ["BlendedPolynomialComponent"]
