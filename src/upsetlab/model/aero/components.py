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
SATURATION_MARGIN = 0.05  # held inputs approach the box edge + 5 % of its width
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
    """Sum of the monomials, evaluated as a nested (multivariate) Horner scheme.

    Terms are grouped by the exponent of the first input (sorted names), the groups combined
    by Horner in that input and each group's polynomial in the remaining inputs treated the
    same way: about one multiplication and one addition per term instead of one
    multiplication per factor (the operation count decides the cost of the compiled model
    and its Jacobians).
    """
    if not terms:
        return ops.const(0.0)
    items = [(tuple(sorted(t.powers.items())), t.coefficient) for t in terms]
    names = sorted({n for key, _ in items for n, _e in key})
    table = [(tuple(dict(key).get(n, 0) for n in names), c) for key, c in items]
    return _horner(ops, [env[n] for n in names], table, 0)


def _horner(ops, xs: list[Any], table: list[tuple[tuple[int, ...], float]], level: int):
    if level == len(xs):
        return ops.const(sum(c for _, c in table))
    groups: dict[int, list] = {}
    for exps, c in table:
        groups.setdefault(exps[level], []).append((exps, c))
    x = xs[level]
    out = None
    prev = None
    for e in sorted(groups, reverse=True):  # highest power first
        part = _horner(ops, xs, groups[e], level + 1)
        if out is None:
            out = part
        else:
            gap = prev - e
            out = out * _power(ops, x, gap) + part
        prev = e
    if prev:
        out = out * _power(ops, x, prev)
    return out


def _power(ops, x, e: int):
    return x if e == 1 else _memo(ops, ("pow", e), x, lambda: x**e)


def _memo(ops, key: tuple, x, make):
    """Reuse an expression of ``x`` built once per compiled model (CasADi only).

    Symbolic backends do not merge equal sub-expressions built separately, so the held
    inputs and the blend weights shared by every component would otherwise be computed (and
    differentiated) once per component. Numeric backends evaluate directly.
    """
    if getattr(ops, "name", "") != "casadi":
        return make()
    memo = ops.__dict__.setdefault("_aero_memo", {})
    full = (id(x), *key)
    if full not in memo:
        memo[full] = (x, make())  # keeps x alive, so its id stays unique
    return memo[full][1]


def _smooth_hold(ops, x, lo: float, hi: float, hold: str = "tanh"):
    key = ("hold-r" if hold == "rational" else "hold", lo, hi)
    return _memo(ops, key, x, lambda: _smooth_hold_expr(ops, x, lo, hi, hold))


def _smooth_hold_expr(ops, x, lo: float, hi: float, hold: str = "tanh"):
    """``x`` held smoothly to ``[lo - m, hi + m]``, ``m = SATURATION_MARGIN * (hi - lo)``.

    The identity on ``[lo, hi]``; beyond an edge ``hi + m g((x - hi) / m)`` (and the mirror
    image below ``lo``), bounded and monotone, with the shape ``g`` of ``hold``:

    * ``"tanh"``: ``g = tanh``, two continuous derivatives at the edge; written with ``exp`` of
      a non-positive argument (no overflow);
    * ``"rational"``: ``g(z) = 1 - 1 / (1 + z + z^2 + z^3 + z^4) = z - z^5 + ...``
      (``1 / Q = (1 - z) / (1 - z^5)``): four continuous derivatives, about as sharp a knee
      (``g(2) = 0.968``, ``tanh(2) = 0.964``), and no ``exp``: a division and a few products.
    """
    m = SATURATION_MARGIN * (hi - lo)
    over = ops.fmax(x - ops.const(hi), ops.const(0.0))
    under = ops.fmin(x - ops.const(lo), ops.const(0.0))
    one = ops.const(1.0)

    def bend(d):
        """``m g(d / m)`` for a distance ``d >= 0`` beyond an edge."""
        if hold == "rational":
            z = d * ops.const(1.0 / m)
            return ops.const(m) * (one - one / (one + z * (one + z * (one + z * (one + z)))))
        e = ops.exp(d * ops.const(-2.0 / m))
        return ops.const(m) * (one - e) / (one + e)

    return x - over - under + bend(over) - bend(-under)


def _held_env(ops, env: dict[str, Any], saturation, hold: str = "tanh") -> dict[str, Any]:
    if not saturation:
        return env
    out = dict(env)
    for name, (lo, hi) in saturation.items():
        if name in out:
            out[name] = _smooth_hold(ops, out[name], lo, hi, hold)
    return out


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

    ``saturation`` is an optional box ``{input: [low, high]}`` to which the inputs are held
    smoothly before the polynomial is evaluated: the identity inside, beyond an edge
    ``high + m tanh((x - high) / m)`` with ``m = 0.05 (high - low)`` (C2, bounded), so the
    polynomial never extrapolates more than 5 % of the width of the box and cannot blow up.
    ``hold="rational"`` uses ``high + m g((x - high) / m)``, ``g(z) = 1 - 1 / (1 + z + z^2 +
    z^3 + z^4)`` instead (C4, the same bound, no ``exp``: cheaper where many boxes are held).
    """

    kind: Literal["polynomial"] = "polynomial"
    name: str = ""
    terms: list[Monomial]
    validity: dict[str, Annotated[list[FiniteFloat], Field(min_length=2, max_length=2)]] | None = (
        None
    )
    saturation: (
        dict[str, Annotated[list[FiniteFloat], Field(min_length=2, max_length=2)]] | None
    ) = None
    scale: FiniteFloat = 1.0
    hold: Literal["tanh", "rational"] = "tanh"

    @model_validator(mode="after")
    def _check(self) -> PolynomialComponent:
        _check_boxes(self.validity, self.saturation)
        return self

    def input_names(self) -> set[str]:
        names = {n for t in self.terms for n in t.powers}
        return names | set(self.validity or {}) | set(self.saturation or {})

    def evaluate(self, ops, env: dict[str, Any]):
        env = _held_env(ops, env, self.saturation, self.hold)
        value = eval_polynomial(ops, env, self.terms)
        return value if self.scale == 1.0 else self.scale * value

    def converted(self, k: dict[str, float]) -> PolynomialComponent:
        return PolynomialComponent(
            name=self.name,
            terms=_convert_terms(self.terms, k),
            validity=_convert_box(self.validity, k),
            saturation=_convert_box(self.saturation, k),
            scale=self.scale,
            hold=self.hold,
        )


def _check_boxes(validity, saturation) -> None:
    for label, box in (("validity", validity), ("saturation", saturation)):
        for name, (lo, hi) in (box or {}).items():
            if not lo < hi:
                raise ValueError(f"{label}.{name}: [{lo}, {hi}] is empty (expected low < high)")


def _convert_box(box, k: dict[str, float]):
    """A box in file units -> internal units (a sign-reversing factor swaps the ends)."""
    if box is None:
        return None
    out = {}
    for n, (lo, hi) in box.items():
        a, b = lo * k.get(n, 1.0), hi * k.get(n, 1.0)
        out[n] = [min(a, b), max(a, b)]
    return out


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
