"""DAVE-ML (AIAA S-119) import and export.

Import (:func:`read_daveml`) reads variable definitions, breakpoint sets, gridded tables
(inline or referenced), simple 1-D function tables, and MathML-2 calculations (the subset
S-119 models use: ``plus minus times divide power abs sqrt exp ln log sin cos tan arcsin
arccos arctan min max floor``-free arithmetic, ``piecewise`` with ``lt leq gt geq eq neq and
or not``) into a :class:`DaveModel`: a graph of expression-tree nodes (data, never evaluated
from strings; see :mod:`upsetlab.model.aero.expression`). ``DaveModel.check()`` runs the
file's ``checkData`` static shots and raises on the first output outside its tolerance,
naming the case and the variable. :func:`import_aero` turns the model's standard AIAA
coefficient outputs into ``expression`` components of an aircraft spec, binding the AIAA
inputs (``angleOfAttack`` in deg, ``bodyAngularRate_Roll`` in rad/s...) to upsetlab's inputs.

Export (:func:`export_daveml`) writes an aircraft spec's aerodynamic coefficients (every
component kind: each is evaluated over :class:`~upsetlab.model.aero.expression.ExpressionBuilder`,
which writes it as a tree) as DAVE-ML 2.0: inputs, breakpoints, gridded tables, MathML
calculations, the six coefficients as outputs, and ``checkData`` computed by upsetlab so the
file checks itself on re-import. :func:`validate_structure` is a structural check (the
DAVE-ML 2.0 DTD/RELAX NG schema is not available offline here).

Ungridded tables (``ungriddedTableDef``/``ungriddedTableRef``) are imported: a full tensor
grid as a gridded table, scattered points as a Delaunay simplex interpolant written as an
expression tree (see :mod:`upsetlab.exchange.ungridded`). Interpolation other than linear and
extrapolation other than ``neither`` (clamped) or ``both`` (linear) on every axis of a table are
refused with a clear error. B-spline tables have no DAVE-ML form here and are refused on
export.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from lxml import etree

from upsetlab.errors import InputError, ModelDefinitionError, SpecFileError
from upsetlab.model.aero.expression import (
    OPERATIONS,
    ExpressionBuilder,
    ExpressionComponent,
    ExpressionTable,
    Node,
    evaluate_node,
)
from upsetlab.model.backend import NUMPY

DAVE_NS = "http://daveml.org/2010/DAVEML"
MATHML_NS = "http://www.w3.org/1998/Math/MathML"

#: S-119 standard names of the coefficient outputs -> (axes, upsetlab coefficient).
AIAA_COEFFICIENTS: dict[str, tuple[str, str]] = {
    "aeroBodyForceCoefficient_X": ("body", "CX"),
    "aeroBodyForceCoefficient_Y": ("body", "CY"),
    "aeroBodyForceCoefficient_Z": ("body", "CZ"),
    "aeroBodyMomentCoefficient_Roll": ("moment", "Cl"),
    "aeroBodyMomentCoefficient_Pitch": ("moment", "Cm"),
    "aeroBodyMomentCoefficient_Yaw": ("moment", "Cn"),
    "aeroStabilityForceCoefficient_Drag": ("stability", "CD"),
    "aeroStabilityForceCoefficient_Side": ("stability", "CY"),
    "aeroStabilityForceCoefficient_Lift": ("stability", "CL"),
    "aeroWindForceCoefficient_Drag": ("wind", "CD"),
    "aeroWindForceCoefficient_Side": ("wind", "CC"),
    "aeroWindForceCoefficient_Lift": ("wind", "CL"),
    "totalCoefficientOfDrag": ("stability", "CD"),
    "totalCoefficientOfLift": ("stability", "CL"),
}
BODY_OUTPUT_NAMES = {v[1]: k for k, v in list(AIAA_COEFFICIENTS.items())[:6]}
STABILITY_OUTPUT_NAMES = {"CD": "aeroStabilityForceCoefficient_Drag",
                          "CY": "aeroStabilityForceCoefficient_Side",
                          "CL": "aeroStabilityForceCoefficient_Lift"}  # fmt: skip

#: S-119 standard input names -> upsetlab input and how to make the file's units of it.
RAD_TO_DEG = 180.0 / math.pi


def _unit_factor(units: str, dim: str) -> float:
    """File units per internal unit (deg per rad, ...); raises for units we cannot convert."""
    u = (units or "").strip()
    table = {
        "angle": {"deg": RAD_TO_DEG, "rad": 1.0},
        "rate": {"deg_s": RAD_TO_DEG, "rad_s": 1.0, "d_s": RAD_TO_DEG},
        "velocity": {"ft_s": 1.0, "m_s": 0.3048, "kt": 3600.0 / 6076.115},
        "length": {"ft": 1.0, "m": 0.3048},
        "none": {"nd": 1.0, "": 1.0, "ND": 1.0},
    }[dim]
    if u not in table:
        raise InputError(f"units: {u!r} of a {dim} input are not one of {sorted(table)}")
    return table[u]


# -- model read from a file -------------------------------------------------------------------
@dataclass
class Variable:
    var_id: str
    name: str
    units: str
    initial: float | None
    calculation: Any | None  # expression node
    is_input: bool
    is_output: bool
    description: str = ""
    #: S-119 ``minValue``/``maxValue``: the variable's value is limited to this range
    min_value: float | None = None
    max_value: float | None = None

    def limited(self, node: Any) -> Any:
        """``node`` clamped to the variable's ``[minValue, maxValue]`` (unchanged without)."""
        if self.min_value is not None:
            node = {"op": "max", "args": [node, self.min_value]}
        if self.max_value is not None:
            node = {"op": "min", "args": [node, self.max_value]}
        return node


@dataclass
class CheckCase:
    name: str
    inputs: dict[str, float]  # varID -> value
    outputs: dict[str, tuple[float, float]]  # varID -> (value, tol)


@dataclass
class CheckResult:
    """Outcome of a file's check cases."""

    cases: int
    values: int
    worst: float  # largest |error| / tol
    rows: list[dict[str, Any]] = field(default_factory=list)

    @property
    def success(self) -> bool:
        return self.worst <= 1.0

    def to_dict(self) -> dict[str, Any]:
        return {"cases": self.cases, "values": self.values, "worst_ratio": self.worst,
                "success": self.success, "rows": self.rows}  # fmt: skip


@dataclass
class DaveModel:
    """A DAVE-ML model: variables (definition order), tables and check cases."""

    name: str
    source: str
    variables: dict[str, Variable]
    tables: dict[str, ExpressionTable]
    checks: list[CheckCase]

    def by_name(self, name: str) -> Variable:
        for v in self.variables.values():
            if v.name == name or v.var_id == name:
                return v
        raise InputError(f"{self.source}: no variable named {name!r}")

    @property
    def inputs(self) -> list[Variable]:
        return [v for v in self.variables.values() if v.is_input]

    @property
    def outputs(self) -> list[Variable]:
        return [v for v in self.variables.values() if v.is_output]

    def order(self) -> list[str]:
        """varIDs in an evaluation order (dependencies first)."""
        deps = {k: _refs(v.calculation) for k, v in self.variables.items()}
        seen: dict[str, int] = {}
        out: list[str] = []

        def visit(k: str, chain: tuple[str, ...]) -> None:
            state = seen.get(k)
            if state == 2:
                return
            if state == 1:
                raise ModelDefinitionError(
                    f"{self.source}: circular definition {' -> '.join((*chain, k))}"
                )
            seen[k] = 1
            for d in sorted(deps[k]):
                if d not in self.variables:
                    raise ModelDefinitionError(
                        f"{self.source}: variable {k!r} uses {d!r}, which is not defined"
                    )
                visit(d, (*chain, k))
            seen[k] = 2
            out.append(k)

        for k in self.variables:
            visit(k, ())
        return out

    def evaluate(self, ops, inputs: Mapping[str, Any]) -> dict[str, Any]:
        """Every variable's value over backend ``ops``, the inputs given by varID."""
        grids = {
            k: (
                [np.asarray(b, float) for b in t.breakpoints],
                np.asarray(t.values, float),
                t.extrapolation,
            )
            for k, t in self.tables.items()
        }
        local: dict[str, Any] = {}
        for k in self.order():
            v = self.variables[k]
            if v.is_input or (v.calculation is None and k in inputs):
                if k not in inputs:
                    if v.initial is None:
                        raise InputError(f"{self.source}: input {k!r} has no value")
                    local[k] = ops.const(v.initial)
                else:
                    local[k] = inputs[k]
            elif v.calculation is not None:
                local[k] = evaluate_node(ops, v.calculation, {}, local, grids)
            elif v.initial is not None:
                local[k] = ops.const(v.initial)
            else:
                raise ModelDefinitionError(
                    f"{self.source}: variable {k!r} has no value (no calculation, table or "
                    "initialValue)"
                )
            if v.min_value is not None or v.max_value is not None:
                local[k] = evaluate_node(ops, v.limited({"var": k}), {}, local, grids)
        return local

    def check(self, *, raise_on_failure: bool = True) -> CheckResult:
        """Run the embedded ``checkData`` static shots (NumPy backend, the file's units).

        Raises
        ------
        ModelDefinitionError
            On the first output outside its tolerance (case, variable, values, tolerance).
        """
        worst, n, rows = 0.0, 0, []
        for case in self.checks:
            values = self.evaluate(NUMPY, {k: np.float64(v) for k, v in case.inputs.items()})
            for k, (want, tol) in case.outputs.items():
                got = float(values[k])
                err = abs(got - want)
                tol_eff = tol if tol > 0 else 1e-12 * (1.0 + abs(want))
                ratio = err / tol_eff
                rows.append({"case": case.name, "variable": self.variables[k].name,
                             "expected": want, "computed": got, "tolerance": tol})  # fmt: skip
                worst = max(worst, ratio)
                n += 1
                if ratio > 1.0 and raise_on_failure:
                    raise ModelDefinitionError(
                        f"{self.source}: checkData case {case.name!r}: "
                        f"{self.variables[k].name} ({k}) = {got!r}, expected {want!r} "
                        f"within {tol!r} (error {err:.3g})"
                    )
        return CheckResult(cases=len(self.checks), values=n, worst=worst, rows=rows)

    def component(self, var_id: str, bindings: Mapping[str, Any]) -> ExpressionComponent:
        """An expression component computing variable ``var_id``.

        ``bindings`` gives an expression node (over spec inputs, ``{"in": ...}``) for each
        input variable the output depends on. Only the definitions the output needs are kept.
        """
        needed: list[str] = []
        seen: set[str] = set()

        def visit(k: str) -> None:
            if k in seen:
                return
            seen.add(k)
            v = self.variables[k]
            for d in sorted(_refs(v.calculation)):
                visit(d)
            needed.append(k)

        visit(var_id)
        order = {k: i for i, k in enumerate(self.order())}
        needed.sort(key=order.__getitem__)
        defs: dict[str, Any] = {}
        tables: set[str] = set()
        for k in needed:
            v = self.variables[k]
            if v.is_input:
                if k not in bindings:
                    raise InputError(
                        f"{self.source}: input {v.name!r} ({k}) of {var_id!r} has no binding to "
                        "an upsetlab input"
                    )
                defs[k] = v.limited(bindings[k])
            elif v.calculation is not None:
                defs[k] = v.limited(v.calculation)
                _tables_of(v.calculation, tables)
            elif v.initial is not None:
                defs[k] = v.limited(float(v.initial))
            else:
                raise ModelDefinitionError(f"{self.source}: variable {k!r} has no value")
        return ExpressionComponent(
            name=f"{self.name}:{self.variables[var_id].name}",
            definitions=defs,
            tables={t: self.tables[t] for t in sorted(tables)},
            result={"var": var_id},
        )


def _refs(node: Any) -> set[str]:
    out: set[str] = set()

    def walk(n):
        if isinstance(n, dict):
            if "var" in n:
                out.add(n["var"])
            for a in n.get("args", ()):
                walk(a)

    walk(node)
    return out


def _tables_of(node: Any, out: set[str]) -> None:
    if isinstance(node, dict):
        if "table" in node:
            out.add(node["table"])
        for a in node.get("args", ()):
            _tables_of(a, out)


# -- parsing ----------------------------------------------------------------------------------
def _local(tag: Any) -> str:
    return tag.rsplit("}", 1)[-1] if isinstance(tag, str) else ""


def _children(el, name: str | None = None):
    return [c for c in el if isinstance(c.tag, str) and (name is None or _local(c.tag) == name)]


def _child(el, name: str):
    for c in _children(el, name):
        return c
    return None


def _text(el) -> str:
    """Text of an element without its comments (the F-16 tables carry comments inside)."""
    if el is None:
        return ""
    parts = [el.text or ""]
    for c in el:
        if isinstance(c.tag, str):
            parts.append("".join(c.itertext()))
        parts.append(c.tail or "")
    return " ".join(parts)


def _numbers(text: str | None, where: str) -> list[float]:
    parts = (text or "").replace(",", " ").split()
    try:
        vals = [float(p) for p in parts]
    except ValueError as exc:
        raise SpecFileError(f"{where}: {exc}") from None
    if not all(math.isfinite(v) for v in vals):
        raise SpecFileError(f"{where}: values must be finite")
    return vals


MATHML_OPS = {
    "plus": "plus", "minus": "minus", "times": "times", "divide": "divide", "power": "power",
    "abs": "abs", "root": "sqrt", "exp": "exp", "ln": "ln", "log": "log10", "sin": "sin",
    "cos": "cos", "tan": "tan", "arcsin": "arcsin", "arccos": "arccos", "arctan": "arctan",
    "min": "min", "max": "max", "lt": "lt", "leq": "leq", "gt": "gt", "geq": "geq",
    "eq": "eq", "neq": "neq", "and": "and", "or": "or", "not": "not",
}  # fmt: skip


def _mathml(el, where: str) -> Any:
    tag = _local(el.tag)
    if tag == "math":
        kids = _children(el)
        if len(kids) != 1:
            raise SpecFileError(f"{where}: <math> must hold one expression")
        return _mathml(kids[0], where)
    if tag == "cn":
        text = "".join(el.itertext()).strip()
        try:
            v = float(text)
        except ValueError:
            raise SpecFileError(f"{where}: <cn>{text}</cn> is not a number") from None
        if not math.isfinite(v):
            raise SpecFileError(f"{where}: <cn>{text}</cn> is not finite")
        return v
    if tag == "ci":
        return {"var": "".join(el.itertext()).strip()}
    if tag == "pi":
        return math.pi
    if tag == "exponentiale":
        return math.e
    if tag == "piecewise":
        args: list[Any] = []
        other = None
        for c in _children(el):
            t = _local(c.tag)
            if t == "piece":
                kids = _children(c)
                if len(kids) != 2:
                    raise SpecFileError(f"{where}: <piece> needs a value and a condition")
                args += [_mathml(kids[0], where), _mathml(kids[1], where)]
            elif t == "otherwise":
                kids = _children(c)
                if len(kids) != 1:
                    raise SpecFileError(f"{where}: <otherwise> needs one value")
                other = _mathml(kids[0], where)
        if other is not None:
            args.append(other)
        return {"op": "piecewise", "args": args}
    if tag == "apply":
        kids = _children(el)
        if not kids:
            raise SpecFileError(f"{where}: empty <apply>")
        head = _local(kids[0].tag)
        rest = kids[1:]
        if head in ("piecewise", "apply", "ci", "cn"):  # <apply><piecewise>...</piecewise></apply>
            if rest:
                raise SpecFileError(f"{where}: <apply> of a {head} with arguments")
            return _mathml(kids[0], where)
        if head == "root":
            degree = [c for c in rest if _local(c.tag) == "degree"]
            rest = [c for c in rest if _local(c.tag) != "degree"]
            if degree:
                d = _mathml(_children(degree[0])[0], where)
                return {"op": "power", "args": [_mathml(rest[0], where), {"op": "divide",
                        "args": [1.0, d]}]}  # fmt: skip
        if head == "log":
            base = [c for c in rest if _local(c.tag) == "logbase"]
            rest = [c for c in rest if _local(c.tag) != "logbase"]
            if base:
                b = _mathml(_children(base[0])[0], where)
                x = _mathml(rest[0], where)
                return {"op": "divide", "args": [{"op": "ln", "args": [x]},
                                                 {"op": "ln", "args": [b]}]}  # fmt: skip
        if head == "csymbol":
            name = "".join(kids[0].itertext()).strip()
            if name == "atan2":
                return {"op": "atan2", "args": [_mathml(c, where) for c in rest]}
            raise SpecFileError(f"{where}: MathML csymbol {name!r} is not supported")
        if head not in MATHML_OPS:
            raise SpecFileError(
                f"{where}: MathML operator <{head}/> is not supported "
                f"(supported: {', '.join(sorted(MATHML_OPS))}, piecewise, csymbol atan2)"
            )
        node = {"op": MATHML_OPS[head], "args": [_mathml(c, where) for c in rest]}
        lo, hi = OPERATIONS[node["op"]]
        n = len(node["args"])
        if n < lo or (hi is not None and n > hi):
            raise SpecFileError(f"{where}: <{head}/> with {n} arguments")
        return node
    raise SpecFileError(f"{where}: MathML element <{tag}> is not supported")


def read_daveml(path: str | Path, *, ungridded: str = "auto") -> DaveModel:
    """Read a DAVE-ML file into a :class:`DaveModel` (no check cases run; see ``check``).

    ``ungridded``: how ``ungriddedTableDef`` tables are interpolated (see
    :mod:`upsetlab.exchange.ungridded`): ``"auto"`` - points on a full tensor grid become a
    gridded (multilinear) table, other points a Delaunay simplex interpolant; ``"simplex"`` -
    always the simplex interpolant.

    Raises
    ------
    SpecFileError
        For unreadable XML or constructs outside the supported subset (named in the message).
    """
    path = Path(path)
    if ungridded not in ("auto", "simplex"):
        raise InputError(f"ungridded: {ungridded!r} is not 'auto' or 'simplex'")
    parser = etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False)
    try:
        root = etree.parse(str(path), parser).getroot()
    except (etree.XMLSyntaxError, OSError) as exc:
        raise SpecFileError(f"{path}: cannot read DAVE-ML ({exc})") from None
    if _local(root.tag) != "DAVEfunc":
        raise SpecFileError(f"{path}: root element is <{_local(root.tag)}>, expected <DAVEfunc>")
    src = path.name
    header = _child(root, "fileHeader")
    name = (header.get("name") if header is not None else None) or path.stem
    variables: dict[str, Variable] = {}
    for el in _children(root, "variableDef"):
        vid = el.get("varID")
        if not vid:
            raise SpecFileError(f"{src}: variableDef {el.get('name')!r} has no varID")
        calc = None
        c = _child(el, "calculation")
        if c is not None:
            m = _child(c, "math")
            if m is None:
                raise SpecFileError(f"{src}: variableDef {vid!r}: <calculation> without <math>")
            calc = _mathml(m, f"{src}: variableDef {vid!r}")
        init = el.get("initialValue")
        try:
            initial = None if init is None else float(init)
        except ValueError:
            raise SpecFileError(f"{src}: variableDef {vid!r}: initialValue {init!r}") from None
        desc = _child(el, "description")
        lims = {}
        for attr, key in (("minValue", "min_value"), ("maxValue", "max_value")):
            text = el.get(attr)
            if text is not None:
                try:
                    lims[key] = float(text)
                except ValueError:
                    raise SpecFileError(f"{src}: variableDef {vid!r}: {attr} {text!r}") from None
                if not math.isfinite(lims[key]):
                    raise SpecFileError(f"{src}: variableDef {vid!r}: {attr} {text!r}")
        variables[vid] = Variable(
            **lims,
            var_id=vid, name=el.get("name") or vid, units=el.get("units", ""), initial=initial,
            calculation=calc, is_input=_child(el, "isInput") is not None,
            is_output=_child(el, "isOutput") is not None,
            description=" ".join((desc.text or "").split()) if desc is not None else "",
        )  # fmt: skip
    bps: dict[str, list[float]] = {}
    for el in _children(root, "breakpointDef"):
        bid = el.get("bpID")
        bps[bid] = _numbers(_text(_child(el, "bpVals")), f"{src}: breakpointDef {bid!r}")
    gtables: dict[str, Any] = {}
    for el in _children(root, "griddedTableDef"):
        gtables[el.get("gtID")] = el
    utables: dict[str, Any] = {}
    for el in _children(root, "ungriddedTableDef"):
        utables[el.get("utID")] = el
    tables: dict[str, ExpressionTable] = {}
    for fn in _children(root, "function"):
        fname = fn.get("name", "function")
        where = f"{src}: function {fname!r}"
        dep = _child(fn, "dependentVarRef")
        if dep is None:
            raise SpecFileError(f"{where}: no dependentVarRef")
        out_id = dep.get("varID")
        if out_id not in variables:
            raise SpecFileError(f"{where}: dependent variable {out_id!r} is not defined")
        ind = _children(fn, "independentVarRef")
        extrap = {r.get("extrapolate", "neither") for r in ind}
        if extrap not in ({"neither"}, {"both"}):
            raise SpecFileError(
                f"{where}: extrapolate={sorted(extrap)} is not supported (only 'neither' on "
                "every axis: clamped at the table edges, or 'both' on every axis: linear)"
            )
        extrapolation = "linear" if extrap == {"both"} else "clamp"
        for r in ind:
            if r.get("interpolate", "linear") != "linear":
                raise SpecFileError(
                    f"{where}: interpolate={r.get('interpolate')!r} is not supported (only linear)"
                )
        args = [{"var": r.get("varID")} for r in ind]
        defn = _child(fn, "functionDefn")
        tid = "".join(ch if ch.isalnum() or ch == "_" else "_" for ch in f"t_{out_id}")
        ut = None
        if defn is not None:
            ut = _child(defn, "ungriddedTableDef")
            uref = _child(defn, "ungriddedTableRef")
            if ut is None and uref is not None:
                ut = utables.get(uref.get("utID"))
                if ut is None:
                    raise SpecFileError(f"{where}: ungriddedTableRef {uref.get('utID')!r} unknown")
        if ut is not None:
            calc = _ungridded_function(ut, ind, args, tid, extrapolation, ungridded, variables,
                                       tables, f"{where}: ungriddedTableDef "
                                       f"{ut.get('utID') or ut.get('name')!r}")  # fmt: skip
            variables[out_id].calculation = calc
            continue
        if defn is None:  # simple form: independentVarPts / dependentVarPts
            ipts = _children(fn, "independentVarPts")
            dpts = _child(fn, "dependentVarPts")
            if len(ipts) != 1 or dpts is None:
                raise SpecFileError(f"{where}: expected a functionDefn or 1-D Pts tables")
            x = _numbers(_text(ipts[0]), where)
            y = _numbers(_text(dpts), where)
            args = [{"var": ipts[0].get("varID")}]
            table = ExpressionTable(breakpoints=[x], values=y, extrapolation=extrapolation)
        else:
            gt = _child(defn, "griddedTableDef")
            if gt is None:
                ref = _child(defn, "griddedTableRef")
                if ref is not None:
                    gt = gtables.get(ref.get("gtID"))
                    if gt is None:
                        raise SpecFileError(f"{where}: griddedTableRef {ref.get('gtID')!r} unknown")
            if gt is None:
                kinds = [_local(c.tag) for c in _children(defn)]
                raise SpecFileError(f"{where}: table kind {kinds} is not supported (gridded only)")
            refs = [b.get("bpID") for b in _children(_child(gt, "breakpointRefs"), "bpRef")]
            missing = [b for b in refs if b not in bps]
            if missing:
                raise SpecFileError(f"{where}: breakpoint sets {missing} are not defined")
            if len(refs) != len(ind):
                raise SpecFileError(
                    f"{where}: {len(refs)} breakpoint sets for {len(ind)} independent variables"
                )
            data = _numbers(_text(_child(gt, "dataTable")), where)
            shape = [len(bps[b]) for b in refs]
            if len(data) != int(np.prod(shape)):
                raise SpecFileError(
                    f"{where}: dataTable has {len(data)} values, expected {int(np.prod(shape))} "
                    f"for breakpoints {shape}"
                )
            # DAVE-ML: the last breakpoint set changes most rapidly (C order)
            values = np.asarray(data, dtype=float).reshape(shape).tolist()
            table = ExpressionTable(
                breakpoints=[bps[b] for b in refs], values=values, extrapolation=extrapolation
            )
        tables[tid] = table
        variables[out_id].calculation = {"table": tid, "args": args}
    checks: list[CheckCase] = []
    cd = _child(root, "checkData")
    by_name = {v.name: k for k, v in variables.items()}
    for shot in _children(cd, "staticShot") if cd is not None else []:
        cname = shot.get("name", f"case {len(checks) + 1}")
        ins, outs = {}, {}
        for sig in _children(_child(shot, "checkInputs"), "signal"):
            ins[_signal_id(sig, by_name, src, cname)] = _signal_value(sig, src, cname)
        co = _child(shot, "checkOutputs")
        for sig in _children(co, "signal") if co is not None else []:
            tol_el = _child(sig, "tol")
            tol = float(tol_el.text) if tol_el is not None else 0.0
            outs[_signal_id(sig, by_name, src, cname)] = (_signal_value(sig, src, cname), tol)
        checks.append(CheckCase(name=cname, inputs=ins, outputs=outs))
    model = DaveModel(name=name, source=src, variables=variables, tables=tables, checks=checks)
    model.order()  # undefined or circular references fail here
    return model


def _ungridded_function(ut, ind, args, tid: str, extrapolation: str, mode: str,
                        variables: dict[str, Variable], tables: dict[str, ExpressionTable],
                        where: str) -> Any:  # fmt: skip
    """The calculation of a function defined by an ungridded table (gridded if the points are
    a full grid and ``mode == "auto"``, else the simplex interpolant, whose intermediate values
    become variables ``<tid>_...``)."""
    from upsetlab.exchange import ungridded as ug

    n = len(ind)
    pts, vals = ug.parse_points(ut, n, where, _numbers)
    grid = ug.full_grid(pts, vals) if (mode == "auto" or n == 1) else None
    if grid is not None:
        tables[tid] = ExpressionTable(breakpoints=grid[0], values=grid[1].tolist(),
                                      extrapolation=extrapolation)  # fmt: skip
        return {"table": tid, "args": args}
    nodes = list(args)
    if extrapolation == "clamp":  # extrapolate="neither": inputs held in their range
        for k, r in enumerate(ind):
            lo = float(r.get("min")) if r.get("min") is not None else float(pts[:, k].min())
            hi = float(r.get("max")) if r.get("max") is not None else float(pts[:, k].max())
            nodes[k] = ug.clamp_node(nodes[k], lo, hi)
    defs, result = ug.simplex_expression(pts, vals, nodes, tid, where)
    for name, node in defs:
        if name in variables:
            raise SpecFileError(f"{where}: internal name {name!r} is also a varID of the file")
        variables[name] = Variable(var_id=name, name=name, units="", initial=None,
                                   calculation=node, is_input=False, is_output=False)  # fmt: skip
    return result


def _signal_id(sig, by_name, src, case) -> str:
    vid = _child(sig, "varID")
    if vid is not None:
        return vid.text.strip()
    nm = _child(sig, "signalName")
    key = nm.text.strip() if nm is not None else ""
    if key not in by_name:
        raise SpecFileError(f"{src}: checkData case {case!r}: signal {key!r} is not a variable")
    return by_name[key]


def _signal_value(sig, src, case) -> float:
    v = _child(sig, "signalValue")
    try:
        return float(v.text)
    except (AttributeError, TypeError, ValueError):
        raise SpecFileError(f"{src}: checkData case {case!r}: bad signalValue") from None


# -- import into a spec -------------------------------------------------------------------------
#: S-119 input names -> (upsetlab input, dimension) for binding.
AIAA_INPUTS: dict[str, tuple[str, str]] = {
    "trueAirspeed": ("airspeed", "velocity"),
    "angleOfAttack": ("alpha", "angle"),
    "angleOfSideslip": ("beta", "angle"),
    "mach": ("mach", "none"),
    "altitudeMSL": ("altitude", "length"),
    "bodyAngularRate_Roll": ("p", "rate"),
    "bodyAngularRate_Pitch": ("q", "rate"),
    "bodyAngularRate_Yaw": ("r", "rate"),
}


def aiaa_bindings(model: DaveModel, *, span: float, chord: float, min_airspeed: float = 1.0,
                  effectors: Mapping[str, str] | None = None) -> dict[str, Any]:  # fmt: skip
    """Expression nodes of upsetlab inputs for the model's S-119 inputs (in the file's units).

    Body rates come from the non-dimensional rates: ``p = p_hat 2 max(V, min_airspeed) / b``
    (exactly upsetlab's definition of ``p_hat``). ``effectors`` maps input names (or varIDs)
    of control deflections to effector names (default: ``xxxDeflection -> xxx``).
    """
    eff = dict(effectors or {})
    out: dict[str, Any] = {}
    for v in model.inputs:
        if v.name in AIAA_INPUTS:
            target, dim = AIAA_INPUTS[v.name]
            if dim == "rate":
                k = _unit_factor(v.units, "rate")
                ref = span if target in ("p", "r") else chord
                vfloor = {"op": "max", "args": [{"in": "airspeed"}, float(min_airspeed)]}
                node = {"op": "times", "args": [k * 2.0 / ref, {"in": f"{target}_hat"}, vfloor]}
            else:
                k = _unit_factor(v.units, dim)
                node = {"in": target} if k == 1.0 else {"op": "times", "args": [k, {"in": target}]}
            out[v.var_id] = node
            continue
        target = eff.get(v.name) or eff.get(v.var_id)
        if target is None and v.name.endswith("Deflection"):
            target = v.name[: -len("Deflection")]
        if target is None:
            target = v.var_id
        k = _unit_factor(v.units, "angle") if v.units in ("deg", "rad") else 1.0
        out[v.var_id] = {"in": target} if k == 1.0 else {"op": "times", "args": [k, {"in": target}]}
    return out


def import_aero(model: DaveModel, *, span: float | None = None, chord: float | None = None,
                min_airspeed: float = 1.0, effectors: Mapping[str, str] | None = None,
                check: bool = True) -> dict[str, Any]:  # fmt: skip
    """The ``aerodynamics`` and ``geometry`` parts of a spec from a DAVE-ML aero model.

    Runs the check cases first (``check=True``). Reference lengths default to the S-119 outputs
    ``referenceWingSpan``/``referenceWingChord``/``referenceWingArea``.

    Returns
    -------
    dict
        ``{"aerodynamics": ..., "geometry": {"S", "b", "cbar"}, "effectors": [names],
        "check": CheckResult | None}``.
    """
    result = model.check() if check else None
    with np.errstate(divide="ignore", invalid="ignore"):  # inputs at 0: only constants are read
        consts = model.evaluate(NUMPY, {v.var_id: np.float64(1.0) for v in model.inputs})

    def ref(name: str, given: float | None) -> float:
        if given is not None:
            return float(given)
        try:
            return float(consts[model.by_name(name).var_id])
        except InputError:
            raise InputError(f"{model.source}: no {name} (give it as an argument)") from None

    b, c = ref("referenceWingSpan", span), ref("referenceWingChord", chord)
    S = ref("referenceWingArea", None)
    binds = aiaa_bindings(model, span=b, chord=c, min_airspeed=min_airspeed, effectors=effectors)
    coefs: dict[str, list[dict[str, Any]]] = {}
    axes = None
    for v in model.outputs:
        if v.name not in AIAA_COEFFICIENTS:
            continue
        kind, coef = AIAA_COEFFICIENTS[v.name]
        if kind != "moment":
            if axes not in (None, kind):
                raise InputError(f"{model.source}: mixes {axes} and {kind} axis force outputs")
            axes = kind
        comp = model.component(v.var_id, binds)
        coefs[coef] = [comp.model_dump(mode="json")]
    if not coefs:
        raise InputError(
            f"{model.source}: no S-119 coefficient outputs (expected some of "
            f"{', '.join(AIAA_COEFFICIENTS)})"
        )
    eff_names = sorted({
        n["in"] for n in binds.values() for n in _walk_inputs(n)
    } - {"airspeed", "alpha", "beta", "mach", "altitude", "p_hat", "q_hat", "r_hat"})  # fmt: skip
    return {
        "aerodynamics": {"axes": axes or "body", "moment_axes": "body", "coefficients": coefs,
                         "min_airspeed": min_airspeed},
        "geometry": {"S": S, "b": b, "cbar": c},
        "effectors": eff_names,
        "check": result,
    }  # fmt: skip


def _walk_inputs(node):
    if isinstance(node, dict):
        if "in" in node:
            yield node
        for a in node.get("args", ()):
            yield from _walk_inputs(a)


def spec_from_daveml(aero: str | Path, *, inertia: str | Path | None = None,
                     inertia_inputs: Mapping[str, float] | None = None,
                     name: str | None = None, mass: Mapping[str, Any] | None = None,
                     effector_limits: Mapping[str, tuple[float, float]] | None = None,
                     check: bool = True, **kw: Any):  # fmt: skip
    """An :class:`~upsetlab.model.spec.AircraftSpec` from a DAVE-ML aero model.

    Mass properties come from ``inertia`` (an S-119 inertia file: ``XMASS``/``totalMass``...)
    or ``mass`` (spec dict); effectors are the model's control inputs with ``effector_limits``
    (rad, default +-0.5). No engines: add them in the spec (the importer models aerodynamics).
    """
    from upsetlab.model.spec import AircraftSpec

    model = read_daveml(aero)
    part = import_aero(model, check=check, **kw)
    if inertia is not None:
        mass = _inertia_from_daveml(read_daveml(inertia), check=check, inputs=inertia_inputs)
    if mass is None:
        raise InputError("mass: give inertia=FILE.dml or mass={...} (the aero file has none)")
    limits = dict(effector_limits or {})
    data = {
        "schema": "upsetlab.aircraft/1",
        "name": name or _spec_name(Path(aero).stem),
        "description": f"Imported from DAVE-ML {model.source}",
        "provenance": f"{model.source} (checkData: "
        + ("passed" if part["check"] and part["check"].success else "not run")
        + ")",
        "mass": dict(mass),
        "geometry": {**part["geometry"], "moment_reference": [0.0, 0.0, 0.0]},
        "effectors": [
            {"name": e, "min": limits.get(e, (-0.5, 0.5))[0], "max": limits.get(e, (-0.5, 0.5))[1]}
            for e in part["effectors"]
        ],
        "engines": [],
        "aerodynamics": part["aerodynamics"],
    }
    return AircraftSpec.from_dict(data, source=str(aero))


def _spec_name(stem: str) -> str:
    s = "".join(c if c.isalnum() or c == "_" else "_" for c in stem)
    s = s if s[:1].isalpha() else "m_" + s
    return s[:40]


def _inertia_from_daveml(model: DaveModel, *, check: bool,
                         inputs: Mapping[str, float] | None = None) -> dict[str, Any]:  # fmt: skip
    if check:
        model.check()
    given = {}
    for k, val in (inputs or {}).items():
        given[model.by_name(k).var_id] = np.float64(val)
    with np.errstate(divide="ignore", invalid="ignore"):
        # inputs as given, else at their initialValue (the F-16's cg at 35 % MAC), else 0
        base = {v.var_id: np.float64(0.0) for v in model.inputs if v.initial is None}
        vals = model.evaluate(NUMPY, {**base, **given})
    names = {v.name: k for k, v in model.variables.items()} | {k: k for k in model.variables}

    def get(*keys: str) -> float:
        for k in keys:
            if k in names:
                return float(vals[names[k]])
        raise InputError(f"{model.source}: none of {keys} defined")

    slug = 1.0
    mass_var = next((model.variables[names[k]] for k in ("totalMass", "XMASS") if k in names), None)
    if mass_var is not None and mass_var.units in ("lbm",):
        slug = 1.0 / 32.174049
    return {
        "mass": get("totalMass", "XMASS") * slug,
        "inertia": {
            "Ixx": get("bodyMomentOfInertia_Roll", "XIXX"),
            "Iyy": get("bodyMomentOfInertia_Pitch", "XIYY"),
            "Izz": get("bodyMomentOfInertia_Yaw", "XIZZ"),
            "Ixy": get("bodyProductOfInertia_XY", "XIXY"),
            "Ixz": get("bodyProductOfInertia_ZX", "XIZX"),
            "Iyz": get("bodyProductOfInertia_YZ", "XIYZ"),
        },
        "cg": [get("bodyPositionOfCmWrtMrc_X", "DXCG"), get("bodyPositionOfCmWrtMrc_Y", "DYCG"),
               get("bodyPositionOfCmWrtMrc_Z", "DZCG")],
    }  # fmt: skip


def engine_from_daveml(model: DaveModel, *, name: str = "engine", control: str = "throttle",
                       power_breakpoints: Sequence[float] = (0.0, 50.0, 100.0),
                       throttle_to_power: tuple[float, float] = (0.0, 100.0),
                       check: bool = True) -> dict[str, Any]:  # fmt: skip
    """A table-thrust engine (spec dict) from an S-119 propulsion model.

    The model's ``thrustBodyForce_X`` (inputs ``powerLeverAngle``, ``altitudeMSL``, ``mach``)
    is tabulated on ``power_breakpoints`` x the altitude and Mach breakpoints of its tables.
    The tabulation is exact when the thrust is multilinear on that grid (the NESC F-16: linear
    in power between idle, military (50) and maximum (100), bilinear tables in altitude and
    Mach); this is checked at 2000 random points and an error raised otherwise.
    ``throttle_to_power`` maps the effector ``control`` in [0, 1] to power lever angle.
    """
    if check:
        model.check()
    ids = {v.name: v.var_id for v in model.variables.values()}
    need = ("powerLeverAngle", "altitudeMSL", "mach", "thrustBodyForce_X")
    missing = [n for n in need if n not in ids]
    if missing:
        raise InputError(f"{model.source}: propulsion model lacks {missing}")
    pwr, alt, mach, fex = (ids[n] for n in need)
    grids: dict[str, set[float]] = {alt: set(), mach: set()}
    for v in model.variables.values():
        node = v.calculation
        if isinstance(node, dict) and "table" in node:
            t = model.tables[node["table"]]
            for a, b in zip(node["args"], t.breakpoints, strict=True):
                if a.get("var") in grids:
                    grids[a["var"]].update(b)
    if not grids[alt] or not grids[mach]:
        raise InputError(f"{model.source}: no thrust tables in altitude and Mach")
    P = np.asarray(power_breakpoints, dtype=float)
    A = np.array(sorted(grids[alt]))
    M = np.array(sorted(grids[mach]))
    pp, aa, mm = np.meshgrid(P, A, M, indexing="ij")
    table = np.asarray(model.evaluate(NUMPY, {pwr: pp, alt: aa, mach: mm})[fex], dtype=float)
    rng = np.random.default_rng(0)
    pts = {pwr: rng.uniform(P[0], P[-1], 2000), alt: rng.uniform(A[0], A[-1], 2000),
           mach: rng.uniform(M[0], M[-1], 2000)}  # fmt: skip
    direct = np.asarray(model.evaluate(NUMPY, pts)[fex], dtype=float)
    from upsetlab.model.backend import interpolate_grid

    tab = interpolate_grid([P, A, M], table, [pts[pwr], pts[alt], pts[mach]])
    err = float(np.max(np.abs(tab - direct)))
    if err > 1e-9 * max(1.0, float(np.max(np.abs(direct)))):
        raise InputError(
            f"{model.source}: thrust is not multilinear on power {list(P)} x its altitude and "
            f"Mach breakpoints (largest difference {err:.3g} lbf)"
        )
    return {
        "name": name,
        "thrust": {
            "kind": "table", "control": control,
            "power_map": [[0.0, 1.0], [float(throttle_to_power[0]), float(throttle_to_power[1])]],
            "power": P.tolist(), "altitude": A.tolist(), "mach": M.tolist(),
            "thrust": table.tolist(),
        },
    }  # fmt: skip


# -- export -----------------------------------------------------------------------------------
def _mathml_of(node: Any, E) -> Any:
    M = E["m"]
    if isinstance(node, int | float):
        el = M("cn")
        el.text = repr(float(node))
        return el
    if "in" in node or "var" in node:
        el = M("ci")
        el.text = node.get("in") or node.get("var")
        return el
    if "table" in node:
        raise AssertionError("tables are exported as functions")  # pragma: no cover
    op, args = node["op"], node["args"]
    apply = M("apply")
    if op == "piecewise":
        pw = M("piecewise")
        pairs = args if len(args) % 2 == 0 else args[:-1]
        for i in range(0, len(pairs), 2):
            piece = M("piece")
            piece.append(_mathml_of(pairs[i], E))
            piece.append(_mathml_of(pairs[i + 1], E))
            pw.append(piece)
        if len(args) % 2:
            ow = M("otherwise")
            ow.append(_mathml_of(args[-1], E))
            pw.append(ow)
        apply.append(pw)
        return apply
    if op == "neg":
        op = "minus"
    if op == "sqrt":
        op = "root"
    if op == "log10":
        op = "log"
    if op == "atan2":
        cs = M("csymbol")
        cs.text = "atan2"
        apply.append(cs)
    else:
        apply.append(M(op))
    for a in args:
        apply.append(_mathml_of(a, E))
    return apply


def export_daveml(spec: Any, path: str | Path, *, check_points: int = 8, seed: int = 0) -> Path:
    """Write the aerodynamic model of ``spec`` as DAVE-ML 2.0.

    Inputs are upsetlab's aerodynamic inputs in internal units (rad, ft/s, ft, non-dimensional
    rates, effector units); outputs are the coefficients in the spec's axes (body axes:
    ``aeroBodyForceCoefficient_X``...). Each component is written as a MathML calculation
    (tables as gridded-table functions); ``checkData`` holds ``check_points`` random static
    shots computed by upsetlab (tolerance 1e-12 relative), so the file checks itself.
    """
    from upsetlab.model.spec import COEFFICIENTS

    aero = spec.aerodynamics
    builder = ExpressionBuilder()
    used: set[str] = set()
    coef_nodes: dict[str, Any] = {}
    for c in COEFFICIENTS[aero.axes]:
        total = None
        for comp in aero.coefficients.get(c, []):
            names = comp.input_names()
            used |= names
            env = {n: Node({"in": n}) for n in names}
            val = comp.evaluate(builder, env)
            val = val if isinstance(val, Node) else Node(Node.of(val))
            total = val if total is None else total + val
        coef_nodes[c] = total if total is not None else Node(0.0)
    dims = spec.input_dimensions()
    units = {"angle": "rad", "none": "nd", "velocity": "ft_s", "length": "ft", "force": "lbf"}
    D = lambda tag, **a: etree.Element(f"{{{DAVE_NS}}}{tag}", **a)  # noqa: E731
    M = lambda tag: etree.Element(f"{{{MATHML_NS}}}{tag}")  # noqa: E731
    E = {"m": M}
    root = etree.Element(f"{{{DAVE_NS}}}DAVEfunc", nsmap={None: DAVE_NS, "mathml": MATHML_NS})
    hdr = D("fileHeader", name=spec.name)
    au = D("author", name="upsetlab", org="upsetlab")
    hdr.append(au)
    hdr.append(D("fileCreationDate", date="2026-01-01"))
    d = D("description")
    d.text = f"Aerodynamic model of {spec.name} exported by upsetlab ({aero.axes} axes)."
    hdr.append(d)
    root.append(hdr)
    inputs = sorted(used)
    for n in inputs:
        v = D("variableDef", name=n, varID=n, units=units.get(dims.get(n, "none"), "nd"))
        v.append(D("isInput"))
        root.append(v)
    # tables become functions of intermediate variables holding their arguments
    fn_defs: list[Any] = []
    table_vars: dict[int, str] = {}
    aux_defs: list[tuple[str, Any]] = []

    def lower(node: Any) -> Any:
        if isinstance(node, dict):
            if "table" in node:
                args = [lower(a) for a in node["args"]]
                key = id(node)
                vid = f"{node['table']}_v{len(table_vars)}"
                table_vars[key] = vid
                arg_ids = []
                for j, a in enumerate(args):
                    aid = f"{vid}_x{j}"
                    aux_defs.append((aid, a))
                    arg_ids.append(aid)
                fn_defs.append((vid, node["table"], arg_ids))
                return {"var": vid}
            if "args" in node:
                return {**node, "args": [lower(a) for a in node["args"]]}
        return node

    # definitions in order; a table's arguments and its function's output come before the
    # definition that uses it (DAVE-ML evaluates by dependency, the order is for readers)
    body: list[tuple[str, Any]] = []
    for dname, node in builder.definitions.items():
        start = len(aux_defs)
        low = lower(node)
        body += [(aid, e) for aid, e in aux_defs[start:]]
        body.append((dname, low))
    lowered = {c: lower(n.data) for c, n in coef_nodes.items()}
    body += [(aid, e) for aid, e in aux_defs if aid not in dict(body)]
    for aid, expr in body:
        v = D("variableDef", name=aid, varID=aid, units="nd")
        calc = D("calculation")
        m = M("math")
        m.append(_mathml_of(expr, E))
        calc.append(m)
        v.append(calc)
        root.append(v)
    for vid, _, _ in fn_defs:
        root.append(D("variableDef", name=vid, varID=vid, units="nd"))
    geo = spec.geometry
    for vname, vid, value, unit in (("referenceWingSpan", "bspan", geo.b, "ft"),
                                    ("referenceWingChord", "cbar", geo.cbar, "ft"),
                                    ("referenceWingArea", "sref", geo.S, "ft2")):  # fmt: skip
        v = D("variableDef", name=vname, varID=vid, units=unit, initialValue=repr(float(value)))
        v.append(D("isOutput"))
        root.append(v)
    moments = {k: BODY_OUTPUT_NAMES[k] for k in ("Cl", "Cm", "Cn")}
    if aero.axes == "body":
        out_names = BODY_OUTPUT_NAMES
    elif aero.axes == "stability":
        out_names = {**moments, **STABILITY_OUTPUT_NAMES}
    else:
        out_names = {
            **moments,
            "CD": "aeroWindForceCoefficient_Drag",
            "CC": "aeroWindForceCoefficient_Side",
            "CL": "aeroWindForceCoefficient_Lift",
        }
    if aero.moment_axes != "body":
        raise InputError(
            f"export_daveml: moment_axes={aero.moment_axes!r}: S-119 moment outputs are body "
            "axes; convert the model's moments to body axes first"
        )
    for c, expr in lowered.items():
        v = D("variableDef", name=out_names[c], varID=c, units="nd")
        calc = D("calculation")
        m = M("math")
        m.append(_mathml_of(expr, E))
        calc.append(m)
        v.append(calc)
        v.append(D("isOutput"))
        root.append(v)
    bp_ids: dict[tuple[float, ...], str] = {}
    for _, tname, _ in fn_defs:
        for b in builder.tables[tname].breakpoints:
            key = tuple(b)
            if key not in bp_ids:
                bp_ids[key] = f"BP{len(bp_ids) + 1}"
                bd = D("breakpointDef", name=bp_ids[key], bpID=bp_ids[key], units="nd")
                bv = D("bpVals")
                bv.text = ", ".join(repr(x) for x in b)
                bd.append(bv)
                root.append(bd)
    written: set[str] = set()
    for vid, tname, arg_ids in fn_defs:
        t = builder.tables[tname]
        f = D("function", name=f"{vid}_fn")
        for aid, b in zip(arg_ids, t.breakpoints, strict=True):
            ext = "both" if t.extrapolation == "linear" else "neither"
            f.append(D("independentVarRef", varID=aid, min=repr(b[0]), max=repr(b[-1]),
                       extrapolate=ext))  # fmt: skip
        f.append(D("dependentVarRef", varID=vid))
        fd = D("functionDefn", name=f"{vid}_defn")
        if tname in written:
            fd.append(D("griddedTableRef", gtID=tname))
        else:
            gt = D("griddedTableDef", name=tname, gtID=tname)
            br = D("breakpointRefs")
            for b in t.breakpoints:
                br.append(D("bpRef", bpID=bp_ids[tuple(b)]))
            gt.append(br)
            dt = D("dataTable")
            dt.text = ", ".join(repr(float(x)) for x in np.asarray(t.values, float).ravel())
            gt.append(dt)
            fd.append(gt)
            written.add(tname)
        f.append(fd)
        root.append(f)
    # check data computed by upsetlab over the same spec
    if check_points:
        rng = np.random.default_rng(seed)
        ranges = _input_ranges(spec, inputs)
        cdat = D("checkData")
        for k in range(check_points):
            pt = {n: float(rng.uniform(*ranges[n])) for n in inputs}
            env = {n: np.float64(v) for n, v in pt.items()}
            shot = D("staticShot", name=f"upsetlab point {k + 1}")
            ci = D("checkInputs")
            for n in inputs:
                ci.append(_signal(D, n, units.get(dims.get(n, "none"), "nd"), pt[n]))
            shot.append(ci)
            co = D("checkOutputs")
            for c in lowered:
                total = 0.0
                for comp in aero.coefficients.get(c, []):
                    total = total + float(comp.evaluate(NUMPY, env))
                co.append(_signal(D, out_names[c], "nd", total, tol=1e-12 * (1.0 + abs(total))))
            shot.append(co)
            cdat.append(shot)
        root.append(cdat)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tree = etree.ElementTree(root)
    tree.write(str(path), xml_declaration=True, encoding="UTF-8", pretty_print=True)
    return path


def _signal(D, name: str, units: str, value: float, tol: float | None = None):
    s = D("signal")
    for tag, text in (("signalName", name), ("signalUnits", units), ("signalValue", repr(value))):
        e = D(tag)
        e.text = text
        s.append(e)
    if tol is not None:
        e = D("tol")
        e.text = repr(tol)
        s.append(e)
    return s


def _input_ranges(spec: Any, names: Sequence[str]) -> dict[str, tuple[float, float]]:
    base = {"alpha": (-0.2, 0.7), "beta": (-0.3, 0.3), "p_hat": (-0.1, 0.1),
            "q_hat": (-0.05, 0.05), "r_hat": (-0.1, 0.1), "mach": (0.1, 0.9),
            "altitude": (0.0, 40000.0), "airspeed": (100.0, 900.0)}  # fmt: skip
    out = {}
    for n in names:
        if n in base:
            out[n] = base[n]
            continue
        try:
            e = spec.effector(n)
            out[n] = (e.min, e.max)
        except Exception:  # noqa: BLE001 - any other input: a unit range
            out[n] = (-1.0, 1.0)
    return out


def validate_structure(path: str | Path) -> list[str]:
    """Structural check of a DAVE-ML file; a list of problems (empty: valid).

    The DAVE-ML 2.0 DTD/RELAX NG grammar is not available offline here, so this checks what
    the grammar and S-119 require of what upsetlab writes: the root ``DAVEfunc`` in the
    DAVE-ML 2.0 namespace with a ``fileHeader``; ``variableDef`` with ``name``, ``varID``,
    ``units``, unique varIDs; every ``ci``, ``independentVarRef``/``dependentVarRef`` naming
    a defined variable; every ``bpRef``/``griddedTableRef`` resolved; each table's size the
    product of its breakpoint counts; MathML in the MathML namespace; elements in S-119 order
    (variables, breakpoints, gridded tables, functions, checkData); and that it re-reads.
    """
    problems: list[str] = []
    try:
        root = etree.parse(str(path)).getroot()
    except (etree.XMLSyntaxError, OSError) as exc:
        return [f"not XML: {exc}"]
    if root.tag != f"{{{DAVE_NS}}}DAVEfunc":
        problems.append(f"root is {root.tag}, expected {{{DAVE_NS}}}DAVEfunc")
    kids = [_local(c.tag) for c in _children(root)]
    if not kids or kids[0] != "fileHeader":
        problems.append("first element must be fileHeader")
    rank = {"fileHeader": 0, "variableDef": 1, "breakpointDef": 2, "griddedTableDef": 3,
            "ungriddedTableDef": 3, "function": 4, "checkData": 5}  # fmt: skip
    ranks = [rank.get(k, -1) for k in kids]
    if any(r < 0 for r in ranks):
        problems.append(f"unknown top-level elements {sorted({k for k in kids if k not in rank})}")
    if ranks != sorted(ranks):
        problems.append("top-level elements out of the DAVE-ML order")
    ids: set[str] = set()
    for v in _children(root, "variableDef"):
        for a in ("name", "varID", "units"):
            if v.get(a) is None:
                problems.append(f"variableDef {v.get('varID')!r} lacks {a}")
        if v.get("varID") in ids:
            problems.append(f"varID {v.get('varID')!r} defined twice")
        ids.add(v.get("varID"))
    for el in root.iter(f"{{{MATHML_NS}}}ci"):
        if (el.text or "").strip() not in ids:
            problems.append(f"<ci>{el.text}</ci> is not a defined variable")
    if any(True for _ in root.iter(f"{{{DAVE_NS}}}math")):
        problems.append("math element outside the MathML namespace")
    bps = {b.get("bpID"): len(_numbers(_text(_child(b, "bpVals")), "bpVals"))
           for b in _children(root, "breakpointDef")}  # fmt: skip
    gts = set()
    for f in _children(root, "function"):
        for r in _children(f, "independentVarRef") + _children(f, "dependentVarRef"):
            if r.get("varID") not in ids:
                problems.append(
                    f"function {f.get('name')!r} refers to undefined {r.get('varID')!r}"
                )
    for gt in root.iter(f"{{{DAVE_NS}}}griddedTableDef"):
        gts.add(gt.get("gtID"))
        refs = [b.get("bpID") for b in gt.iter(f"{{{DAVE_NS}}}bpRef")]
        if any(r not in bps for r in refs):
            problems.append(f"griddedTableDef {gt.get('gtID')!r}: undefined bpRef")
            continue
        n = len(_numbers(_text(_child(gt, "dataTable")), "dataTable"))
        if n != int(np.prod([bps[r] for r in refs])):
            problems.append(f"griddedTableDef {gt.get('gtID')!r}: {n} values for {refs}")
    for r in root.iter(f"{{{DAVE_NS}}}griddedTableRef"):
        if r.get("gtID") not in gts:
            problems.append(f"griddedTableRef {r.get('gtID')!r} unresolved")
    if not problems:
        try:
            read_daveml(path)
        except Exception as exc:  # noqa: BLE001 - reported as a problem
            problems.append(f"does not re-read: {exc}")
    return problems


__all__ = [
    "AIAA_COEFFICIENTS", "AIAA_INPUTS", "CheckResult", "DaveModel", "aiaa_bindings",
    "engine_from_daveml",
    "export_daveml", "import_aero", "read_daveml", "spec_from_daveml", "validate_structure",
]  # fmt: skip
