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
    terms = terms if isinstance(terms, list) else list(terms)
    if getattr(ops, "name", "") == "sympy":
        return eval_plain(ops, env, terms)
    plan = _plan_of(terms)
    if plan is None:
        return ops.const(0.0)
    powers: dict[tuple[str, int], Any] = {}

    def power(name: str, e: int):
        key = (name, e)
        if key not in powers:
            powers[key] = env[name] if e == 1 else env[name] ** e
        return powers[key]

    return _evaluate(ops, power, plan)


_PLANS: dict[int, tuple[list, Any]] = {}


def _plan_of(terms: list):
    """The Horner plan of a list of monomials, built once per list object."""
    hit = _PLANS.get(id(terms))
    if hit is not None and hit[0] is terms:
        return hit[1]
    merged: dict[tuple[tuple[str, int], ...], float] = {}
    for t in terms:
        key = tuple(sorted((n, int(e)) for n, e in t.powers.items() if e))
        merged[key] = merged.get(key, 0.0) + float(t.coefficient)
    plan = _plan(list(merged.items())) if merged else None
    if len(_PLANS) > 100_000:
        _PLANS.clear()
    _PLANS[id(terms)] = (terms, plan)  # the list kept alive: its id stays unique
    return plan


def _plan(terms: list[tuple[tuple[tuple[str, int], ...], float]]):
    """Horner plan of ``[(((name, exponent), ...), coefficient), ...]``.

    A plan is a float (a constant) or ``(var, k0, groups, gaps)``: the polynomial is
    ``var^k0 (G_0 + var^gaps[0] (G_1 + var^gaps[1] (... G_last)))`` with ``G_i`` plans in
    the other variables.
    """
    constant = 0.0
    rest = []
    for mono, c in terms:
        if mono:
            rest.append((mono, c))
        else:
            constant += c
    if not rest:
        return constant
    counts: dict[str, int] = {}
    for mono, _ in rest:
        for n, _e in mono:
            counts[n] = counts.get(n, 0) + 1
    var = min(counts, key=lambda n: (-counts[n], n))
    groups: dict[int, list] = {}
    if any(not mono for mono, _ in terms):
        groups[0] = [((), constant)]
    for mono, c in rest:
        e = dict(mono).get(var, 0)
        reduced = tuple((n, k) for n, k in mono if n != var)
        groups.setdefault(e, []).append((reduced, c))
    ks = sorted(groups)
    gaps = [b - a for a, b in zip(ks[:-1], ks[1:], strict=True)]
    return (var, ks[0], [_plan(groups[k]) for k in ks], gaps)


def _evaluate(ops, power, plan):
    if isinstance(plan, float):
        return ops.const(plan)
    var, k0, groups, gaps = plan
    acc = _evaluate(ops, power, groups[-1])
    for i in range(len(gaps) - 1, -1, -1):
        acc = _evaluate(ops, power, groups[i]) + power(var, gaps[i]) * acc
    if k0 > 0:
        acc = power(var, k0) * acc
    return acc


__all__ = ["eval_plain", "eval_polynomial"]
