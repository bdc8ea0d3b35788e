"""Aerodynamic components: the terms a coefficient is the sum of.

A coefficient (CX, CY, CZ, Cl, Cm, Cn in body axes, or CD, CY/CC, CL in stability/wind axes) is
a list of components over named inputs (``alpha``, ``beta``, ``p_hat``, ``q_hat``, ``r_hat``,
``mach``, ``altitude``, ``airspeed`` and the effector names). Each kind of component is a
pydantic model with

* ``input_names()`` - the input names it reads;
* ``evaluate(ops, env)`` - its value over any backend of :mod:`upsetlab.model.backend`;
* ``converted(k)`` - the same component with inputs in internal units, where ``k[name]`` takes a
  file value of the input to internal units.

The set of kinds is open: a new kind is a class with these three methods added to
:data:`upsetlab.model.aero.Component` and ``COMPONENT_KINDS``.
"""

from __future__ import annotations

import math
from functools import cached_property
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from upsetlab.model.aero.polyeval import eval_polynomial

MAX_EXPONENT = 12
FiniteFloat = Annotated[float, Field(allow_inf_nan=False)]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)


class Monomial(_Strict):
    """One term ``coefficient * prod(input ** exponent)`` of a polynomial."""

    coefficient: FiniteFloat
    powers: dict[str, Annotated[int, Field(ge=0, le=MAX_EXPONENT)]] = Field(default_factory=dict)

    @field_validator("powers")
    @classmethod
    def _drop_zero(cls, v: dict[str, int]) -> dict[str, int]:
        return {k: e for k, e in v.items() if e != 0}

    def degree(self) -> int:
        return sum(self.powers.values())


def _eval_monomials(ops, env: dict[str, Any], terms: list[Monomial]):
    cache: dict[tuple[str, int], Any] = {}

    def power(name: str, e: int):
        key = (name, e)
        if key not in cache:
            cache[key] = env[name] if e == 1 else env[name] ** e
        return cache[key]

    total = None
    for t in terms:
        term = ops.const(t.coefficient)
        for name, e in sorted(t.powers.items()):
            term = term * power(name, e)
        total = term if total is None else total + term
    return ops.const(0.0) if total is None else total


def _convert_terms(terms: list[Monomial], k: dict[str, float]) -> list[Monomial]:
    out = []
    for t in terms:
        c = t.coefficient
        for name, e in t.powers.items():
            c /= k.get(name, 1.0) ** e
        out.append(Monomial(coefficient=c, powers=dict(t.powers)))
    return out


class PolynomialComponent(_Strict):
    """Multivariate polynomial: a sum of structured monomials.

    ``validity`` is an optional box ``{input: [low, high]}`` inside which the polynomial was
    fitted; it is information for analyses (they flag points outside it), never a clamp.
    """

    kind: Literal["polynomial"] = "polynomial"
    name: str = ""
    terms: list[Monomial]
    validity: dict[str, Annotated[list[FiniteFloat], Field(min_length=2, max_length=2)]] | None = (
        None
    )
    scale: FiniteFloat = 1.0

    @model_validator(mode="after")
    def _check(self) -> PolynomialComponent:
        for name, (lo, hi) in (self.validity or {}).items():
            if not lo < hi:
                raise ValueError(f"validity.{name}: [{lo}, {hi}] is empty (expected low < high)")
        return self

    def input_names(self) -> set[str]:
        names = {n for t in self.terms for n in t.powers}
        return names | set(self.validity or {})

    def evaluate(self, ops, env: dict[str, Any]):
        value = eval_polynomial(ops, env, self.terms)
        return value if self.scale == 1.0 else self.scale * value

    def converted(self, k: dict[str, float]) -> PolynomialComponent:
        validity = None
        if self.validity is not None:
            validity = {n: [b * k.get(n, 1.0) for b in box] for n, box in self.validity.items()}
        return PolynomialComponent(
            name=self.name, terms=_convert_terms(self.terms, k), validity=validity, scale=self.scale
        )


def _check_numeric_array(values: Any, path: str = "values") -> None:
    if isinstance(values, bool) or isinstance(values, str):
        raise ValueError(f"{path}: {values!r} is not a number")
    if isinstance(values, list):
        for i, v in enumerate(values):
            _check_numeric_array(v, f"{path}[{i}]")
        return
    if not isinstance(values, int | float):
        raise ValueError(f"{path}: {values!r} is not a number")
    if not math.isfinite(values):
        raise ValueError(f"{path}: {values!r} is not finite")


class TableComponent(_Strict):
    """Gridded N-D table.

    ``values`` is a nested list whose shape is ``[len(b) for b in breakpoints]`` (first index
    along the first input). An optional ``multiplier`` polynomial multiplies the table, which
    writes damping terms (``CXq(alpha) * q_hat``) and factors such as ``(1 - beta^2)``.

    ``interpolation`` is ``linear`` (multilinear, the default) or ``bspline`` (the cubic
    tensor-product B-spline through the grid values, not-a-knot; C2 inside the grid, so
    continuation meets no breakpoint kinks). ``extrapolation`` beyond the grid is ``clamp``
    (inputs held at the edge: constant value, zero derivative; the default) or ``linear`` (the
    edge cells continued linearly, as the Stevens & Lewis Fortran does; a B-spline continues
    with its edge value and gradient). See :mod:`upsetlab.model.backend`.
    """

    kind: Literal["table"] = "table"
    name: str = ""
    inputs: list[str] = Field(min_length=1, max_length=6)
    breakpoints: list[Annotated[list[FiniteFloat], Field(min_length=2)]]
    values: Any
    multiplier: list[Monomial] | None = None
    scale: FiniteFloat = 1.0
    interpolation: Literal["linear", "bspline"] = "linear"
    extrapolation: Literal["clamp", "linear"] = "clamp"

    @model_validator(mode="after")
    def _check(self) -> TableComponent:
        if len(self.breakpoints) != len(self.inputs):
            raise ValueError(
                f"breakpoints: {len(self.breakpoints)} axes given for {len(self.inputs)} inputs "
                f"{self.inputs} (expected one breakpoint list per input)"
            )
        if len(set(self.inputs)) != len(self.inputs):
            raise ValueError(f"inputs: {self.inputs} repeats a name")
        for name, b in zip(self.inputs, self.breakpoints, strict=True):
            if any(b2 <= b1 for b1, b2 in zip(b, b[1:], strict=False)):
                raise ValueError(f"breakpoints of {name!r}: {b} is not strictly increasing")
        _check_numeric_array(self.values)
        shape = tuple(len(b) for b in self.breakpoints)
        try:
            arr = np.asarray(self.values, dtype=float)
        except ValueError:
            raise ValueError(
                f"values: ragged nested lists (expected shape {list(shape)})"
            ) from None
        if arr.shape != shape:
            raise ValueError(
                f"values: shape {list(arr.shape)} does not match the breakpoints "
                f"(expected {list(shape)} for inputs {self.inputs})"
            )
        return self

    @cached_property
    def lookup(self) -> tuple[list[np.ndarray], np.ndarray, str, str]:
        """Breakpoints, values, interpolation and extrapolation (for grouped lookups)."""
        bps, vals = self.grid
        return bps, vals, self.interpolation, self.extrapolation

    @cached_property
    def grid(self) -> tuple[list[np.ndarray], np.ndarray]:
        """Breakpoints and values as arrays."""
        return [np.asarray(b, dtype=float) for b in self.breakpoints], np.asarray(
            self.values, dtype=float
        )

    def input_names(self) -> set[str]:
        names = set(self.inputs)
        for t in self.multiplier or []:
            names |= set(t.powers)
        return names

    def evaluate(self, ops, env: dict[str, Any]):
        bps, vals = self.grid
        value = ops.table(
            self.name or "table_" + "_".join(self.inputs),
            bps,
            vals,
            [env[n] for n in self.inputs],
            self.interpolation,
            self.extrapolation,
        )
        if self.multiplier is not None:
            value = value * _eval_monomials(ops, env, self.multiplier)
        return value if self.scale == 1.0 else self.scale * value

    def converted(self, k: dict[str, float]) -> TableComponent:
        return TableComponent(
            name=self.name,
            inputs=list(self.inputs),
            breakpoints=[
                [v * k.get(n, 1.0) for v in b]
                for n, b in zip(self.inputs, self.breakpoints, strict=True)
            ],
            values=self.values,
            multiplier=None if self.multiplier is None else _convert_terms(self.multiplier, k),
            scale=self.scale,
            interpolation=self.interpolation,
            extrapolation=self.extrapolation,
        )


__all__ = ["Monomial", "PolynomialComponent", "TableComponent"]
