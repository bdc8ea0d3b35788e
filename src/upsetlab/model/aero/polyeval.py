"""Lean evaluation of multivariate polynomials: recursive (multivariate) Horner form.

A polynomial ``sum_k c_k prod_j x_j^{e_kj}`` evaluated term by term costs, per term, one
power per factor, one product per factor and one sum; the identified aerodynamic models have
hundreds of such terms, and every operation becomes an instruction of the compiled CasADi
function (four times per RK4 step). The Horner form factors out one variable at a time,

.. math::

    P = P_{k_0} x^{k_0} + P_{k_1} x^{k_1} + \\dots
      = x^{k_0} \\left(P_{k_0} + x^{k_1 - k_0} \\left(P_{k_1} + \\dots\\right)\\right),

where each ``P_k`` is a polynomial in the remaining variables, evaluated the same way. The
variable factored first is the one that occurs in the most terms (ties by name, so the form is
deterministic); identical monomials are merged. Each term then costs about one product and one
sum. The value is the same polynomial: it differs from term-by-term evaluation only by
floating-point rounding (a relative ``~1e-16`` of the sum of the absolute terms), and so do
all derivatives (CasADi differentiates the Horner expression exactly).

:func:`eval_polynomial` is generic over the backends of :mod:`upsetlab.model.backend`; for
SymPy it keeps the plain sum of monomials (readable LaTeX). :func:`eval_plain` is the plain
term-by-term evaluation, kept as the reference the tests compare with.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any, Protocol


class _Term(Protocol):
    coefficient: float
    powers: Mapping[str, int]


def eval_plain(ops, env: Mapping[str, Any], terms: Iterable[_Term]):
    """Term-by-term evaluation ``sum c prod x^e`` (powers shared within the call).

    Parameters
    ----------
    ops
        A backend of :mod:`upsetlab.model.backend` (CasADi, NumPy, SymPy).
    env
        Input name -> value over that backend.
    terms
        Monomials: objects with ``coefficient`` and ``powers`` (name -> exponent).

    Returns
    -------
    The polynomial's value (``ops.const(0.0)`` for no terms).
    """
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


def eval_polynomial(ops, env: Mapping[str, Any], terms: Iterable[_Term]):
    """Value of ``sum c prod x^e`` in multivariate Horner form (see the module docstring).

    Parameters
    ----------
    ops
        A backend of :mod:`upsetlab.model.backend` (CasADi, NumPy, SymPy).
    env
        Input name -> value over that backend.
    terms
        Monomials: objects with ``coefficient`` and ``powers`` (name -> exponent).

    Returns
    -------
    The polynomial's value (``ops.const(0.0)`` for no terms); over SymPy the plain sum.
    """
    terms = list(terms)
    if getattr(ops, "name", "") == "sympy":
        return eval_plain(ops, env, terms)
    merged: dict[tuple[tuple[str, int], ...], float] = {}
    for t in terms:
        key = tuple(sorted((n, int(e)) for n, e in t.powers.items() if e))
        merged[key] = merged.get(key, 0.0) + float(t.coefficient)
    if not merged:
        return ops.const(0.0)
    powers: dict[tuple[str, int], Any] = {}

    def power(name: str, e: int):
        key = (name, e)
        if key not in powers:
            powers[key] = env[name] if e == 1 else env[name] ** e
        return powers[key]

    return _horner(ops, power, list(merged.items()))


def _horner(ops, power, terms: list[tuple[tuple[tuple[str, int], ...], float]]):
    """Horner form of ``terms`` = [(((name, exponent), ...), coefficient), ...]."""
    constant = 0.0
    rest = []
    for mono, c in terms:
        if mono:
            rest.append((mono, c))
        else:
            constant += c
    if not rest:
        return ops.const(constant)
    counts: dict[str, int] = {}
    for mono, _ in rest:
        for n, _e in mono:
            counts[n] = counts.get(n, 0) + 1
    var = min(counts, key=lambda n: (-counts[n], n))
    groups: dict[int, list] = {}
    has_constant = any(not mono for mono, _ in terms)
    if has_constant:
        groups[0] = [((), constant)]
    for mono, c in rest:
        e = dict(mono).get(var, 0)
        reduced = tuple((n, k) for n, k in mono if n != var)
        groups.setdefault(e, []).append((reduced, c))
    ks = sorted(groups)
    acc = _horner(ops, power, groups[ks[-1]])
    for k_low, k_high in zip(reversed(ks[:-1]), reversed(ks[1:]), strict=True):
        acc = _horner(ops, power, groups[k_low]) + power(var, k_high - k_low) * acc
    if ks[0] > 0:
        acc = power(var, ks[0]) * acc
    return acc


__all__ = ["eval_plain", "eval_polynomial"]
