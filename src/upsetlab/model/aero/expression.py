"""Expression components: a safe expression tree stored as data, evaluated over ``ops``.

The kind that carries models whose build-up is arithmetic rather than a sum of polynomials and
tables, such as DAVE-ML (AIAA S-119) models with MathML calculations. A tree node is one of

* a number;
* ``{"in": NAME}`` - an aerodynamic input of the spec (``alpha``, ``p_hat``, an effector...);
* ``{"var": NAME}`` - a local definition of the component (evaluated before, in order);
* ``{"op": OP, "args": [node, ...]}`` - an operation of :data:`OPERATIONS`;
* ``{"table": NAME, "args": [node, ...]}`` - multilinear lookup in a gridded table of the
  component (one argument per axis), clamped at its edges or, with the table's
  ``extrapolation: linear``, continued linearly beyond them.

Nothing is parsed from strings: the tree is data, checked on load (known operations, their
arity, defined names) and evaluated by a small interpreter over the backend operations, so it
compiles (CasADi), vectorizes (NumPy) and prints (SymPy) like every other kind.
:class:`ExpressionBuilder` is a backend whose scalars are tree nodes: evaluating any component
with it writes that component as a tree (what DAVE-ML export uses).
"""

from __future__ import annotations

import math
from functools import cached_property
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import Field, model_validator

from upsetlab.model.aero.components import FiniteFloat, _check_numeric_array, _Strict

#: operation -> (least, most) number of arguments (None: any number).
OPERATIONS: dict[str, tuple[int, int | None]] = {
    "plus": (1, None), "minus": (1, 2), "times": (1, None), "divide": (2, 2),
    "power": (2, 2), "neg": (1, 1), "abs": (1, 1), "sqrt": (1, 1), "exp": (1, 1),
    "ln": (1, 1), "log10": (1, 1), "sin": (1, 1), "cos": (1, 1), "tan": (1, 1),
    "arcsin": (1, 1), "arccos": (1, 1), "arctan": (1, 1), "atan2": (2, 2),
    "min": (1, None), "max": (1, None), "piecewise": (1, None),
    "lt": (2, 2), "leq": (2, 2), "gt": (2, 2), "geq": (2, 2), "eq": (2, 2), "neq": (2, 2),
    "and": (1, None), "or": (1, None), "not": (1, 1),
}  # fmt: skip

MAX_DEPTH = 200


def _check_node(node: Any, path: str, defined: set[str], tables: dict[str, int], depth=0) -> None:
    if depth > MAX_DEPTH:
        raise ValueError(f"{path}: expression nested deeper than {MAX_DEPTH}")
    if isinstance(node, bool):
        raise ValueError(f"{path}: {node!r} is not a number or an expression node")
    if isinstance(node, int | float):
        if not math.isfinite(node):
            raise ValueError(f"{path}: {node!r} is not finite")
        return
    if not isinstance(node, dict):
        raise ValueError(f"{path}: {node!r} is not a number or an expression node")
    keys = set(node)
    if keys == {"in"} or keys == {"var"}:
        (key,) = keys
        name = node[key]
        if not isinstance(name, str) or not name:
            raise ValueError(f"{path}.{key}: {name!r} is not a name")
        if key == "var" and name not in defined:
            raise ValueError(f"{path}.var: {name!r} is not defined before this use")
        return
    if keys == {"op", "args"}:
        op, args = node["op"], node["args"]
        if op not in OPERATIONS:
            raise ValueError(f"{path}.op: {op!r} is unknown (expected one of {sorted(OPERATIONS)})")
        if not isinstance(args, list):
            raise ValueError(f"{path}.args: expected a list")
        lo, hi = OPERATIONS[op]
        if len(args) < lo or (hi is not None and len(args) > hi):
            want = f"{lo}" if lo == hi else f"{lo}..{hi if hi is not None else 'n'}"
            raise ValueError(f"{path}: {op} takes {want} arguments, got {len(args)}")
        for i, a in enumerate(args):
            _check_node(a, f"{path}.args[{i}]", defined, tables, depth + 1)
        return
    if keys == {"table", "args"}:
        name, args = node["table"], node["args"]
        if name not in tables:
            raise ValueError(f"{path}.table: {name!r} is not a table of this component")
        if not isinstance(args, list) or len(args) != tables[name]:
            raise ValueError(f"{path}.args: table {name!r} takes {tables[name]} arguments")
        for i, a in enumerate(args):
            _check_node(a, f"{path}.args[{i}]", defined, tables, depth + 1)
        return
    raise ValueError(
        f"{path}: keys {sorted(keys)} are not an expression node "
        "(expected in, var, op+args or table+args)"
    )


def _inputs_of(node: Any, out: set[str]) -> None:
    if isinstance(node, dict):
        if "in" in node:
            out.add(node["in"])
        for a in node.get("args", ()):
            _inputs_of(a, out)


def _truth(ops, c):
    """A condition as 0/1 (the backends' comparisons give booleans or 0/1 expressions)."""
    return ops.if_else(c, ops.const(1.0), ops.const(0.0))


def evaluate_node(ops, node: Any, env: dict[str, Any], local: dict[str, Any], tables) -> Any:
    """Value of a tree node over backend ``ops``."""
    if isinstance(node, int | float):
        return ops.const(float(node))
    if "in" in node:
        return env[node["in"]]
    if "var" in node:
        return local[node["var"]]
    if "table" in node:
        bps, vals, extrapolation = tables[node["table"]]
        xs = [evaluate_node(ops, a, env, local, tables) for a in node["args"]]
        return ops.table(node["table"], bps, vals, xs, "linear", extrapolation)
    op = node["op"]
    if op == "piecewise":  # [value1, cond1, value2, cond2, ..., otherwise?]
        args = node["args"]
        pairs = args if len(args) % 2 == 0 else args[:-1]
        out = (
            ops.const(0.0)
            if len(args) % 2 == 0
            else evaluate_node(ops, args[-1], env, local, tables)
        )
        for i in range(len(pairs) - 2, -1, -2):
            val = evaluate_node(ops, pairs[i], env, local, tables)
            cond = evaluate_node(ops, pairs[i + 1], env, local, tables)
            out = ops.if_else(cond, val, out)
        return out
    a = [evaluate_node(ops, x, env, local, tables) for x in node["args"]]
    if op == "plus":
        out = a[0]
        for x in a[1:]:
            out = out + x
        return out
    if op == "times":
        out = a[0]
        for x in a[1:]:
            out = out * x
        return out
    if op == "minus":
        return -a[0] if len(a) == 1 else a[0] - a[1]
    if op == "neg":
        return -a[0]
    if op == "divide":
        return a[0] / a[1]
    if op == "power":
        e = node["args"][1]
        if isinstance(e, int | float) and float(e).is_integer() and 0 <= e <= 12:
            out = ops.const(1.0)
            for _ in range(int(e)):
                out = out * a[0]
            return out
        return ops.exp(a[1] * ops.log(a[0]))
    simple = {"abs": "fabs", "sqrt": "sqrt", "exp": "exp", "ln": "log", "sin": "sin",
              "cos": "cos", "tan": "tan", "arcsin": "asin"}  # fmt: skip
    if op in simple:
        return getattr(ops, simple[op])(a[0])
    if op == "log10":
        return ops.log(a[0]) / math.log(10.0)
    if op == "arctan":
        return ops.atan2(a[0], ops.const(1.0))
    if op == "arccos":
        return ops.atan2(ops.sqrt(1.0 - a[0] * a[0]), a[0])
    if op == "atan2":
        return ops.atan2(a[0], a[1])
    if op in ("min", "max"):
        f = ops.fmin if op == "min" else ops.fmax
        out = a[0]
        for x in a[1:]:
            out = f(out, x)
        return out
    if op == "lt":
        return _truth(ops, ops.lt(a[0], a[1]))
    if op == "gt":
        return _truth(ops, ops.lt(a[1], a[0]))
    if op == "leq":
        return 1.0 - _truth(ops, ops.lt(a[1], a[0]))
    if op == "geq":
        return 1.0 - _truth(ops, ops.lt(a[0], a[1]))
    if op == "eq":
        return (1.0 - _truth(ops, ops.lt(a[0], a[1]))) * (1.0 - _truth(ops, ops.lt(a[1], a[0])))
    if op == "neq":
        return 1.0 - (1.0 - _truth(ops, ops.lt(a[0], a[1]))) * (
            1.0 - _truth(ops, ops.lt(a[1], a[0]))
        )
    if op == "and":
        out = _truth(ops, a[0])
        for x in a[1:]:
            out = out * _truth(ops, x)
        return out
    if op == "or":
        out = 1.0 - _truth(ops, a[0])
        for x in a[1:]:
            out = out * (1.0 - _truth(ops, x))
        return 1.0 - out
    if op == "not":
        return 1.0 - _truth(ops, a[0])
    raise AssertionError(op)  # pragma: no cover - validated on load


class ExpressionTable(_Strict):
    """A gridded table of an expression component (first index along the first axis)."""

    breakpoints: list[Annotated[list[FiniteFloat], Field(min_length=2)]] = Field(min_length=1)
    values: Any
    extrapolation: Literal["clamp", "linear"] = "clamp"

    @model_validator(mode="after")
    def _check(self) -> ExpressionTable:
        for i, b in enumerate(self.breakpoints):
            if any(b2 <= b1 for b1, b2 in zip(b, b[1:], strict=False)):
                raise ValueError(f"breakpoints[{i}]: {b} is not strictly increasing")
        _check_numeric_array(self.values)
        shape = tuple(len(b) for b in self.breakpoints)
        try:
            arr = np.asarray(self.values, dtype=float)
        except ValueError:
            raise ValueError(
                f"values: ragged nested lists (expected shape {list(shape)})"
            ) from None
        if arr.shape != shape:
            raise ValueError(f"values: shape {list(arr.shape)} (expected {list(shape)})")
        return self


class ExpressionComponent(_Strict):
    """A value computed by an expression tree (see the module docstring).

    ``definitions`` are evaluated in order (each may use the inputs, the tables and the
    definitions before it); ``result`` is the component's value, times ``scale``.
    """

    kind: Literal["expression"] = "expression"
    name: str = ""
    definitions: dict[str, Any] = Field(default_factory=dict)
    tables: dict[str, ExpressionTable] = Field(default_factory=dict)
    result: Any
    scale: FiniteFloat = 1.0

    @model_validator(mode="after")
    def _check(self) -> ExpressionComponent:
        arity = {k: len(t.breakpoints) for k, t in self.tables.items()}
        defined: set[str] = set()
        for name, node in self.definitions.items():
            _check_node(node, f"definitions.{name}", defined, arity)
            defined.add(name)
        _check_node(self.result, "result", defined, arity)
        return self

    @cached_property
    def _grids(self) -> dict[str, tuple[list[np.ndarray], np.ndarray, str]]:
        return {
            k: (
                [np.asarray(b, dtype=float) for b in t.breakpoints],
                np.asarray(t.values, float),
                t.extrapolation,
            )
            for k, t in self.tables.items()
        }

    def input_names(self) -> set[str]:
        out: set[str] = set()
        for node in self.definitions.values():
            _inputs_of(node, out)
        _inputs_of(self.result, out)
        return out

    def evaluate(self, ops, env: dict[str, Any]):
        local: dict[str, Any] = {}
        grids = self._grids
        for name, node in self.definitions.items():
            local[name] = evaluate_node(ops, node, env, local, grids)
        value = evaluate_node(ops, self.result, env, local, grids)
        return value if self.scale == 1.0 else self.scale * value

    def converted(self, k: dict[str, float]) -> ExpressionComponent:
        def conv(node):
            if isinstance(node, dict):
                if "in" in node:
                    f = k.get(node["in"], 1.0)
                    return node if f == 1.0 else {"op": "times", "args": [1.0 / f, node]}
                if "args" in node:
                    return {**node, "args": [conv(a) for a in node["args"]]}
            return node

        return ExpressionComponent(
            name=self.name,
            definitions={n: conv(v) for n, v in self.definitions.items()},
            tables=self.tables,
            result=conv(self.result),
            scale=self.scale,
        )


class Node:
    """A tree node with Python arithmetic (the scalars of :class:`ExpressionBuilder`)."""

    __slots__ = ("data",)

    def __init__(self, data: Any) -> None:
        self.data = data

    @staticmethod
    def of(x: Any) -> Any:
        if isinstance(x, Node):
            return x.data
        if isinstance(x, int | float | np.floating | np.integer):
            return float(x)
        raise TypeError(f"cannot make an expression of {type(x).__name__}")

    def _op(self, op, *others, right=False):
        args = [Node.of(o) for o in others]
        args = args + [self.data] if right else [self.data, *args]
        return Node({"op": op, "args": args})

    def __add__(self, o):
        return self._op("plus", o)

    def __radd__(self, o):
        return self._op("plus", o, right=True)

    def __sub__(self, o):
        return self._op("minus", o)

    def __rsub__(self, o):
        return self._op("minus", o, right=True)

    def __mul__(self, o):
        return self._op("times", o)

    def __rmul__(self, o):
        return self._op("times", o, right=True)

    def __truediv__(self, o):
        return self._op("divide", o)

    def __rtruediv__(self, o):
        return self._op("divide", o, right=True)

    def __pow__(self, o):
        return self._op("power", o)

    def __neg__(self):
        return Node({"op": "neg", "args": [self.data]})

    def __pos__(self):
        return self


class ExpressionBuilder:
    """Backend whose scalars are :class:`Node` trees.

    Tables are collected in ``tables``; the results of functions and lookups become local
    definitions in ``definitions`` (named ``<prefix><n>``) referenced by ``{"var": ...}``, so
    a value used many times (the weights of a blended polynomial) is written once.
    """

    name = "expression"

    def __init__(self, prefix: str = "upsetlab_e") -> None:
        self.tables: dict[str, ExpressionTable] = {}
        self.definitions: dict[str, Any] = {}
        self.prefix = prefix
        self._ids: dict[int, str] = {}
        self._keep: list[Any] = []

    def const(self, value: float) -> Node:
        return Node(float(value))

    def bind(self, node: Node) -> Node:
        """``node`` as a new local definition; returns the reference to it."""
        name = f"{self.prefix}{len(self.definitions) + 1}"
        self.definitions[name] = Node.of(node)
        return Node({"var": name})

    def _f(self, op, *xs):
        node = Node({"op": op, "args": [Node.of(x) for x in xs]})
        return node if op == "lt" else self.bind(node)

    def sin(self, x):
        return self._f("sin", x)

    def cos(self, x):
        return self._f("cos", x)

    def tan(self, x):
        return self._f("tan", x)

    def atan2(self, y, x):
        return self._f("atan2", y, x)

    def asin(self, x):
        return self._f("arcsin", x)

    def sqrt(self, x):
        return self._f("sqrt", x)

    def exp(self, x):
        return self._f("exp", x)

    def log(self, x):
        return self._f("ln", x)

    def fabs(self, x):
        return self._f("abs", x)

    def fmax(self, a, b):
        return self._f("max", a, b)

    def fmin(self, a, b):
        return self._f("min", a, b)

    def lt(self, a, b):
        return self._f("lt", a, b)

    def if_else(self, cond, a, b):
        return self._f("piecewise", a, cond, b)

    def clamp(self, x, lo, hi):
        return self._f("min", self._f("max", x, lo), hi)

    def table(self, key, breakpoints, values, xs, interpolation="linear", extrapolation="clamp"):
        if interpolation != "linear":
            from upsetlab.errors import ModelDefinitionError

            raise ModelDefinitionError(
                f"table {key!r}: interpolation {interpolation!r} has no expression form "
                "(expression tables are multilinear)"
            )
        name = self._ids.get((id(values), extrapolation))
        if name is None:
            base = "".join(c if c.isalnum() or c == "_" else "_" for c in key) or "table"
            name, i = base, 1
            while name in self.tables:
                i += 1
                name = f"{base}_{i}"
            self.tables[name] = ExpressionTable(
                breakpoints=[[float(v) for v in b] for b in breakpoints],
                values=np.asarray(values, dtype=float).tolist(),
                extrapolation=extrapolation,
            )
            self._ids[(id(values), extrapolation)] = name
            self._keep.append(values)
        return self.bind(Node({"table": name, "args": [Node.of(x) for x in xs]}))


__all__ = ["OPERATIONS", "ExpressionBuilder", "ExpressionComponent", "ExpressionTable", "Node"]
