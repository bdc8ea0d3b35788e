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

``blend="compact"`` replaces the Gaussians with weights of compact support: between two
neighbouring centers ``c_k <= a <= c_{k+1}`` only pieces ``k`` and ``k + 1`` count,

.. math::

    w_k = 1 - \\sigma(t), \\quad w_{k+1} = \\sigma(t), \\quad t = \\frac{a - c_k}{c_{k+1} - c_k},
    \\qquad \\sigma(t) = \\frac{\\phi(t)}{\\phi(t) + \\phi(1 - t)}, \\quad \\phi(t) = e^{-1/t}

(and the end pieces alone beyond the end centers). ``sigma`` is the standard C-infinity step:
all its derivatives vanish at ``t = 0`` and ``t = 1``, so the weights are again a C-infinity
partition of unity. The difference is cost: at any ``a`` two pieces count, not all of them.
The CasADi backend uses that. Written in raw powers of ``a``, the blend is

.. math::

    f = \\sum_j m_j(x) \\sum_p A_{jp}(u') a^p, \\qquad u' = k + \\sigma(t),

with ``m_j`` the monomials in the other inputs, ``A_jp`` the coefficients of the pieces
interpolated linearly between the piece indices, and ``u'`` the warped piece index (in cell
``k`` the linear interpolation at ``k + sigma(t)`` is exactly ``(1 - sigma) A_k + sigma A_{k+1}``;
it is smooth because ``sigma``'s derivatives vanish at the breakpoints, where the
interpolation's slope jumps). All the coefficients of a model that share the centers are one
interpolation lookup. The other backends, and the CasADi backend when its ``blend_lookups`` is
False (the steady system, whose compiled Jacobians the lookups' derivatives make slow), sum
the weighted pieces as written above; the tests check that the two forms agree. In floating
point, ``phi`` is evaluated at ``max(t, 0.002)`` (``phi(0.002) = 7e-218``; below 1/745 it
underflows to 0 and its derivative to 0/0).
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import Field, PrivateAttr, model_validator

from upsetlab.model.aero.components import (
    SATURATION_MARGIN,
    FiniteFloat,
    Monomial,
    _check_boxes,
    _convert_box,
    _convert_terms,
    _held_env,
    _memo,
    _power,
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

    ``blend="compact"`` uses the C-infinity weights of compact support of the module docstring
    instead of Gaussians (then no ``width``, ``widths`` nor ``width_2``): only the two pieces
    around the blend input count, which makes large models much cheaper to evaluate.
    ``hold`` is the shape of the saturation hold (as for ``PolynomialComponent``).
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
    blend: Literal["gaussian", "compact"] = "gaussian"
    hold: Literal["tanh", "rational"] = "tanh"
    _lookup_columns: Any = PrivateAttr(default=None)

    @model_validator(mode="after")
    def _check(self) -> BlendedPolynomialComponent:
        if self.blend == "compact":
            for label in ("width", "widths", "width_2"):
                if getattr(self, label) is not None:
                    raise ValueError(
                        f"{label}: {getattr(self, label)!r} is not used by blend 'compact' (its "
                        "weights follow from the centers; expected no width)"
                    )
            if (self.blend_input_2 is None) != (self.centers_2 is None):
                raise ValueError(
                    "blend_input_2, centers_2: give both (a second blend input) or neither"
                )
        second = (self.blend_input_2, self.centers_2, self.width_2)
        if (
            self.blend == "gaussian"
            and any(v is not None for v in second)
            and any(v is None for v in second)
        ):
            raise ValueError(
                "blend_input_2, centers_2, width_2: give all three (a second blend input) or none"
            )
        if self.blend == "gaussian" and (self.width is None) == (self.widths is None):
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
        """The weights ``w_i(a)`` of the first blend input (normalized Gaussians, or the
        compact ones of ``blend="compact"``)."""
        if self.blend == "compact":
            return compact_weights(ops, a, self.centers)
        return gaussian_weights(ops, a, self.centers, self.widths or self.width)

    def piece_weights(self, ops, env: dict[str, Any]) -> list[Any]:
        """The weight of each piece (products of both inputs' weights if there are two)."""
        ws = self.weights(ops, env[self.blend_input])
        if self.blend_input_2 is None:
            return ws
        if self.blend == "compact":
            vs = compact_weights(ops, env[self.blend_input_2], self.centers_2)
        else:
            vs = gaussian_weights(ops, env[self.blend_input_2], self.centers_2, self.width_2)
        return [w * v for w in ws for v in vs]

    def _lookup_form(self) -> bool:
        return self.blend == "compact" and self.blend_input_2 is None and len(self.centers) > 1

    def lookup_columns(self) -> list[tuple[tuple[tuple[str, int], ...], int, np.ndarray]]:
        """The compact blend in raw powers: ``(other powers, power of the blend input,
        coefficient of each piece)`` for every monomial of any piece (see the module
        docstring). Built once per component (again if ``pieces`` is another list, as after
        ``model_copy(update={"pieces": ...})``); the arrays are the tables of its lookup."""
        cached = self._lookup_columns
        if cached is None or cached[0] is not self.pieces:
            a = self.blend_input
            n = len(self.centers)
            cols: dict[tuple, np.ndarray] = {}
            for i, piece in enumerate(self.pieces):
                shift = self.centers[i] if self.centered else 0.0
                for t in piece:
                    rest = tuple(sorted((k, e) for k, e in t.powers.items() if k != a and e))
                    e = int(t.powers.get(a, 0))
                    for p in range(e + 1):  # (a - c)^e = sum_p C(e, p) a^p (-c)^(e - p)
                        c = t.coefficient * math.comb(e, p) * (-shift) ** (e - p)
                        if c != 0.0 or p == e:
                            cols.setdefault((rest, p), np.zeros(n))[i] += c
            cached = (self.pieces, [(r, p, v) for (r, p), v in sorted(cols.items())])
            self._lookup_columns = cached
        return cached[1]

    def lookup_tables(self) -> list[tuple]:
        """``(breakpoints, values, interpolation, extrapolation, group)`` of the compact
        blend's coefficient tables (none for Gaussian blends), for grouped lookups."""
        if not self._lookup_form():
            return []
        grid, tag = self._index_grid(), ("compact", tuple(self.centers))
        return [(grid, v, "linear", "clamp", tag) for _, _, v in self.lookup_columns()]

    def _index_grid(self) -> list[np.ndarray]:
        """The lookup's breakpoints: the piece indices ``0 .. n - 1``."""
        return [np.arange(len(self.centers), dtype=float)]

    def piece_env(self, ops, env: dict[str, Any], i: int) -> dict[str, Any]:
        """The inputs piece ``i`` is a polynomial in: ``env``, or with ``centered`` the blend
        input minus the piece's own center."""
        if not self.centered:
            return env
        n2 = len(self.centers_2) if self.centers_2 is not None else 1
        a = self.blend_input
        return {**env, a: env[a] - ops.const(self.centers[i // n2])}

    def evaluate(self, ops, env: dict[str, Any]):
        seen = getattr(ops, "blend_inputs_seen", None)
        if seen is not None and self.blend == "compact" and self.blend_input_2 is None:
            seen.append((self.blend_input, env[self.blend_input], tuple(self.centers)))
        env = _held_env(ops, env, self.saturation, self.hold)
        if self._lookup_form() and getattr(ops, "blend_lookups", False):  # duck-typed ops too
            value = self._evaluate_lookup(ops, env)
        else:
            keep = self.window_pieces(getattr(ops, "blend_window", None))
            value = None
            for i, (w, piece) in enumerate(zip(self.piece_weights(ops, env), self.pieces,
                                               strict=True)):  # fmt: skip
                if keep is not None and i not in keep:
                    continue
                term = w * eval_polynomial(ops, self.piece_env(ops, env, i), piece)
                value = term if value is None else value + term
            if value is None:
                value = ops.const(0.0)
        return value if self.scale == 1.0 else self.scale * value

    def window_pieces(self, window: dict[str, tuple[float, float]] | None) -> set[int] | None:
        """The pieces whose compact weight is not zero anywhere in ``window`` (an interval of
        the *unheld* blend input, by name), or None for all pieces.

        Piece ``i`` of a compact blend is nonzero only between the centers ``c_(i-1)`` and
        ``c_(i+1)`` (the end pieces beyond their end center too). Elsewhere its weight is
        exactly 0, or ``s(0) = 2e-217`` for the far side's pieces (``COMPACT_FLOOR``), which
        no sum of the other pieces' terms can see. The interval is widened to what the input
        hold (``saturation``) can make of it, so the result is a superset.
        """
        if (window is None or self.blend != "compact" or self.blend_input_2 is not None
                or self.blend_input not in window):  # fmt: skip
            return None
        a0, a1 = window[self.blend_input]
        box = (self.saturation or {}).get(self.blend_input)
        if box is not None:
            lo, hi = box
            m = SATURATION_MARGIN * (hi - lo)
            a0 = max(a0, lo - m) if a0 < lo else (hi if a0 > hi else a0)
            a1 = min(a1, hi + m) if a1 > hi else (lo if a1 < lo else a1)
        c, n = self.centers, len(self.centers)
        return {i for i in range(n)
                if (i == 0 or c[i - 1] < a1) and (i == n - 1 or c[i + 1] > a0)}  # fmt: skip

    def _evaluate_lookup(self, ops, env: dict[str, Any]):
        """The compact blend as one grouped lookup of its coefficients (CasADi)."""
        a = env[self.blend_input]
        u = compact_index(ops, a, self.centers)
        by_rest: dict[tuple, dict[int, Any]] = {}
        for rest, p, values in self.lookup_columns():
            coef = ops.table(f"{self.name}_compact", self._index_grid(), values, [u])
            by_rest.setdefault(rest, {})[p] = coef
        value = None
        for rest, coefs in by_rest.items():
            g = None  # Horner in the blend input
            for p in range(max(coefs), -1, -1):
                c = coefs.get(p)
                g = c if g is None else (g * a if c is None else g * a + c)
            for name, e in rest:
                g = g * _power(ops, env[name], e)
            value = g if value is None else value + g
        return ops.const(0.0) if value is None else value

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
        if self.blend == "compact":
            extra.pop("width_2", None)
        elif self.widths is not None:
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
            blend=self.blend,
            hold=self.hold,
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


COMPACT_FLOOR = 0.002  # phi(t) evaluated at max(t, COMPACT_FLOOR): see the module docstring


def smooth_step(ops, t):
    """The C-infinity step ``phi(t) / (phi(t) + phi(1 - t))``, ``phi(t) = exp(-1/t)``, for
    ``t`` in [0, 1] (0 at 0, 1 at 1, every derivative 0 at both ends; ``1 - s(t) = s(1 - t)``)."""
    lo = ops.const(COMPACT_FLOOR)
    p = ops.exp(-1.0 / ops.fmax(t, lo))
    q = ops.exp(-1.0 / ops.fmax(1.0 - t, lo))
    return p / (p + q)


def _cells(ops, a, centers: list[float]) -> list[Any]:
    """``t_j = clamp((a - c_j) / (c_{j+1} - c_j), 0, 1)`` for each cell between centers."""
    out = []
    for c0, c1 in zip(centers, centers[1:], strict=False):
        h = c1 - c0
        out.append(ops.clamp(a * ops.const(1.0 / h) - ops.const(c0 / h), 0.0, 1.0))
    return out


def compact_weights(ops, a, centers: list[float]) -> list[Any]:
    """The compact C-infinity partition of unity of ``blend="compact"`` (see the module
    docstring): ``w_i = s(t_{i-1}) (1 - s(t_i))``, the end factors 1."""
    key = ("compact", tuple(centers))
    return _memo(ops, key, a, lambda: _compact_weights(ops, a, centers))


def _compact_weights(ops, a, centers: list[float]) -> list[Any]:
    if len(centers) == 1:
        return [ops.const(1.0)]
    steps = [smooth_step(ops, t) for t in _cells(ops, a, centers)]
    out = []
    for i in range(len(centers)):
        rise = steps[i - 1] if i > 0 else None
        fall = 1.0 - steps[i] if i < len(steps) else None
        out.append(fall if rise is None else (rise if fall is None else rise * fall))
    return out


def compact_index(ops, a, centers: list[float]):
    """The warped piece index ``u' = k + s(t)`` of the lookup form (CasADi; ``floor``)."""
    key = ("compact-index", tuple(centers))

    def make():
        ts = _cells(ops, a, centers)
        u = ts[0]
        for t in ts[1:]:
            u = u + t  # the piecewise-linear index of a, in [0, n - 1]
        k = ops.ca.fmin(ops.ca.floor(u), float(len(centers) - 2))
        return k + smooth_step(ops, u - k)

    return _memo(ops, key, a, make)


__all__ = [
    "BlendedPolynomialComponent",
    "compact_index",
    "compact_weights",
    "gaussian_weights",
    "smooth_step",
]
