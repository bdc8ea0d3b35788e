"""The wizard's model under construction: plain data, every validation error at its field.

A :class:`ModelDraft` holds a spec as plain data in the units it declares (``units``), edited
field by field by the wizard (paths such as ``mass.inertia.Ixx`` or ``effectors[1].min``), and
validates it with :class:`~upsetlab.model.spec.AircraftSpec`'s own checks, reporting *every*
error with the path of its field (not only the first, as a file load does). It imports no
NiceGUI, so it is tested on its own.

Polynomials are typed as text, one term a line: a number, then optionally ``*`` and a
monomial of input names with integer exponents (``-0.8 alpha``, ``0.12 alpha^2*elevator``,
``1.5``). The text is parsed, never evaluated.
"""

from __future__ import annotations

import copy
import math
import re
from dataclasses import dataclass
from typing import Any

from upsetlab.errors import InputError, UpsetlabError

STEPS = ("general", "mass", "geometry", "effectors", "engines", "aerodynamics", "review")

#: Which part of the spec each step edits (a validation error is shown on its step).
STEP_OF = {"name": "general", "description": "general", "provenance": "general",
           "units": "general", "mass": "mass", "geometry": "geometry",
           "effectors": "effectors", "engines": "engines", "aerodynamics": "aerodynamics",
           "damage": "aerodynamics", "gravity": "general", "atmosphere": "general"}  # fmt: skip

_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_FACTOR = r"[A-Za-z][A-Za-z0-9_]*(?:\^\d+)?"
_TERM_RE = re.compile(rf"^\s*({_NUM})\s*(?:\*?\s*({_FACTOR}(?:\s*\*\s*{_FACTOR})*))?\s*$")


@dataclass(frozen=True)
class FieldError:
    """One validation error: the field's path (``effectors[0].min``), its step, the text."""

    path: str
    step: str
    message: str

    def to_dict(self) -> dict[str, str]:
        return {"path": self.path, "step": self.step, "message": self.message}


def new_spec_data(name: str = "my_aircraft") -> dict[str, Any]:
    """A starting draft: a small aircraft's numbers to edit (US units, angles in degrees)."""
    return {
        "schema": "upsetlab.aircraft/1",
        "name": name,
        "description": "",
        "provenance": "entered with the upsetlab wizard",
        "units": {"system": "US", "angles": "deg"},
        "mass": {"mass": 1.0, "inertia": {"Ixx": 1.0, "Iyy": 1.0, "Izz": 1.5, "Ixy": 0.0,
                                          "Ixz": 0.0, "Iyz": 0.0}, "cg": [0.0, 0.0, 0.0]},
        "geometry": {"S": 1.0, "b": 1.0, "cbar": 1.0, "moment_reference": [0.0, 0.0, 0.0]},
        "effectors": [
            {"name": "elevator", "unit": "angle", "min": -30.0, "max": 30.0},
            {"name": "aileron", "unit": "angle", "min": -25.0, "max": 25.0},
            {"name": "rudder", "unit": "angle", "min": -30.0, "max": 30.0},
            {"name": "thrust", "unit": "force", "min": 0.0, "max": 100.0},
        ],
        "engines": [{"name": "engine", "position": [0.0, 0.0, 0.0],
                     "orientation": [0.0, 0.0, 0.0],
                     "thrust": {"kind": "direct", "control": "thrust", "fraction": 1.0}}],
        "aerodynamics": {"axes": "body", "moment_axes": "body", "coefficients": {}},
    }  # fmt: skip


# -- paths ---------------------------------------------------------------------------------------
_PART = re.compile(r"([^.\[\]]+)|\[(\d+)\]")


def split_path(path: str) -> list[str | int]:
    """``"effectors[1].min"`` -> ``["effectors", 1, "min"]``."""
    out: list[str | int] = []
    for name, index in _PART.findall(path):
        out.append(int(index) if index else name)
    return out


def join_path(parts: list[Any] | tuple[Any, ...]) -> str:
    text = ""
    for p in parts:
        if isinstance(p, int):
            text += f"[{p}]"
        else:
            text += ("." if text else "") + str(p)
    return text


def get_path(data: Any, path: str, default: Any = None) -> Any:
    cur = data
    for p in split_path(path):
        try:
            cur = cur[p]
        except (KeyError, IndexError, TypeError):
            return default
    return cur


def set_path(data: dict, path: str, value: Any) -> None:
    """Set a leaf, creating mappings on the way (``None`` removes an optional key)."""
    parts = split_path(path)
    cur: Any = data
    for p, nxt in zip(parts[:-1], parts[1:], strict=True):
        if isinstance(p, int):
            cur = cur[p]
        else:
            if p not in cur or cur[p] is None:
                cur[p] = [] if isinstance(nxt, int) else {}
            cur = cur[p]
    last = parts[-1]
    if value is None and isinstance(cur, dict):
        cur.pop(last, None)
    else:
        cur[last] = value


# -- polynomials as text -------------------------------------------------------------------------
def parse_terms(text: str, field: str = "polynomial") -> list[dict[str, Any]]:
    """Monomials from text, one a line: ``coefficient [*] name[^k]*name[^k]...``.

    Raises
    ------
    InputError
        A line that is not a term (naming the field and the line).
    """
    out = []
    for i, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        m = _TERM_RE.match(line)
        if not m:
            raise InputError(
                f"{field}: line {i} {raw.strip()!r} is not a term (expected "
                "'coefficient' or 'coefficient name^k*name', e.g. '-0.8 alpha')"
            )
        coef = float(m.group(1))
        if not math.isfinite(coef):
            raise InputError(f"{field}: line {i}: coefficient {m.group(1)!r} is not finite")
        powers: dict[str, int] = {}
        if m.group(2):
            for factor in m.group(2).split("*"):
                name, _, exp = factor.strip().partition("^")
                powers[name] = powers.get(name, 0) + (int(exp) if exp else 1)
        out.append({"coefficient": coef, "powers": {k: e for k, e in powers.items() if e}})
    return out


def format_terms(terms: list[dict[str, Any]]) -> str:
    """The text :func:`parse_terms` reads back to the same terms."""
    lines = []
    for t in terms:
        mono = "*".join(n if e == 1 else f"{n}^{e}" for n, e in (t.get("powers") or {}).items())
        lines.append(f"{t['coefficient']!r}" + (f" {mono}" if mono else ""))
    return "\n".join(lines)


# -- the draft -----------------------------------------------------------------------------------
class ModelDraft:
    """A spec being edited, as plain data in its declared units."""

    def __init__(self, data: dict[str, Any] | None = None) -> None:
        self.data = copy.deepcopy(data) if data is not None else new_spec_data()

    @classmethod
    def from_spec(cls, spec: Any, name: str | None = None) -> ModelDraft:
        """Start from an existing spec (its data in internal units: US, rad)."""
        data = spec.to_dict()
        if name:
            data["name"] = name
        return cls(data)

    # editing
    def get(self, path: str, default: Any = None) -> Any:
        return get_path(self.data, path, default)

    def set(self, path: str, value: Any) -> None:
        set_path(self.data, path, value)

    def add_effector(self) -> int:
        effs = self.data.setdefault("effectors", [])
        names = {e.get("name") for e in effs}
        n = next(f"effector{i}" for i in range(1, 1000) if f"effector{i}" not in names)
        effs.append({"name": n, "unit": "angle", "min": -20.0, "max": 20.0})
        return len(effs) - 1

    def remove_effector(self, index: int) -> None:
        self.data["effectors"].pop(index)

    def add_engine(self) -> int:
        engs = self.data.setdefault("engines", [])
        effs = [e["name"] for e in self.data.get("effectors", []) if e.get("unit") == "force"]
        engs.append({"name": f"engine{len(engs) + 1}", "position": [0.0, 0.0, 0.0],
                     "orientation": [0.0, 0.0, 0.0],
                     "thrust": {"kind": "direct", "control": effs[0] if effs else "",
                                "fraction": 1.0}})  # fmt: skip
        return len(engs) - 1

    def remove_engine(self, index: int) -> None:
        self.data["engines"].pop(index)

    def components(self, coefficient: str) -> list[dict[str, Any]]:
        return (
            self.data.setdefault("aerodynamics", {})
            .setdefault("coefficients", {})
            .get(coefficient, [])
        )

    def add_component(self, coefficient: str, component: dict[str, Any]) -> None:
        coefs = self.data.setdefault("aerodynamics", {}).setdefault("coefficients", {})
        coefs.setdefault(coefficient, []).append(copy.deepcopy(component))

    def remove_component(self, coefficient: str, index: int) -> None:
        coefs = self.data["aerodynamics"]["coefficients"]
        coefs[coefficient].pop(index)
        if not coefs[coefficient]:
            del coefs[coefficient]

    def input_names(self) -> list[str]:
        """Names a coefficient may depend on: the flight inputs and the effectors."""
        from upsetlab.model.spec import FLIGHT_INPUTS

        return list(FLIGHT_INPUTS) + [str(e.get("name")) for e in self.data.get("effectors", [])]

    # validation
    def errors(self, step: str | None = None) -> list[FieldError]:
        """Every validation error of the draft (or of one step's part), each at its field."""
        errs = validate_data(self.data)
        return [e for e in errs if step is None or e.step == step]

    def spec(self) -> Any:
        """The validated :class:`AircraftSpec` (internal units).

        Raises
        ------
        UpsetlabError
            One line for the first error (see :meth:`errors` for all).
        """
        from upsetlab.model.spec import AircraftSpec

        return AircraftSpec.from_dict(copy.deepcopy(self.data), source="wizard")


def validate_data(data: dict[str, Any]) -> list[FieldError]:
    """All errors of a spec's plain data, each with its field path.

    Each part (mass, geometry, every effector, every engine, the aerodynamics) is checked on
    its own first, in the units the draft declares (the checks there do not depend on units,
    and the messages then show the numbers as typed); the whole spec (unit conversion, the
    cross-checks between parts) too, adding the errors of fields the parts did not report.
    """
    from pydantic import ValidationError

    from upsetlab.model import spec as S

    raw = copy.deepcopy(data)
    if raw.get("schema") != S.SCHEMA_NAME:
        return [FieldError("schema", "general", f"expected {S.SCHEMA_NAME!r}")]
    errs: list[FieldError] = []
    parts: list[tuple[tuple, Any, Any]] = [
        (("mass",), S.MassProperties, raw.get("mass")),
        (("geometry",), S.Geometry, raw.get("geometry")),
        (("units",), S.Units, raw.get("units", {})),
    ]
    for i, eff in enumerate(raw.get("effectors") or []):
        parts.append((("effectors", i), S.Effector, eff))
    for i, eng in enumerate(raw.get("engines") or []):
        parts.append((("engines", i), S.Engine, eng))
    try:
        S._resolve_component_kinds(raw)
    except UpsetlabError as exc:
        return [FieldError("aerodynamics", "aerodynamics", str(exc))]
    parts.append((("aerodynamics",), S.Aerodynamics, raw.get("aerodynamics", {})))
    for prefix, model, value in parts:
        if value is None:
            errs.append(FieldError(join_path(prefix), STEP_OF[prefix[0]], "missing"))
            continue
        try:
            model.model_validate(value)
        except ValidationError as exc:
            errs += [_field_error(e, prefix) for e in exc.errors(include_url=False)]
    for group in ("effectors", "engines"):  # names used twice (the spec checks this only
        names: list[Any] = []  # when every item is valid)
        for i, item in enumerate(raw.get(group) or []):
            name = item.get("name") if isinstance(item, dict) else None
            path = f"{group}[{i}].name"
            if name in names and not any(_overlaps(path, e.path) for e in errs):
                errs.append(FieldError(path, group, f"{name!r} is used twice"))
            elif group == "effectors" and name in S.RESERVED_NAMES:
                errs.append(FieldError(path, group, f"{name!r} is reserved for a flight "
                                                    "variable (choose another)"))  # fmt: skip
            names.append(name)
    try:
        S.AircraftSpec.model_validate(S._to_internal_units(raw))
    except ValidationError as exc:
        # the whole spec adds what the parts cannot see (names used twice, engines on
        # effectors, unknown inputs); the parts' own errors are not repeated
        seen = [e.path for e in errs]
        for e in exc.errors(include_url=False):
            fe = _field_error(e)
            if not any(_overlaps(fe.path, p) for p in seen):
                errs.append(fe)
                seen.append(fe.path)
    return errs


def _overlaps(a: str, b: str) -> bool:
    """One path is the other or inside it."""
    if a == b:
        return True
    short, long = sorted((a, b), key=len)
    return long.startswith(short + ".") or long.startswith(short + "[") or not short


_LEAD = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*(?:\[\d+\]|\.[A-Za-z_][A-Za-z0-9_]*)*): (.*)$")


def _field_error(e: dict[str, Any], prefix: tuple = ()) -> FieldError:
    loc = list(prefix) + [p for p in e["loc"] if not (isinstance(p, str) and p in _UNION_TAGS)]
    msg = e["msg"]
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, ") :]
    path = join_path(loc)
    m = _LEAD.match(msg)
    if m and (not path or m.group(1).startswith(path.split(".")[0])):
        # model-level checks name their field first: "engines[0].thrust.control: ..."
        inner = m.group(1)
        if inner.split(".")[0].split("[")[0] in STEP_OF or not path:
            path = inner if not path or inner.startswith(path) else f"{path}.{inner}"
        elif path and not inner.startswith(path):
            path = f"{path}.{inner}"
        msg = m.group(2)
    value = e.get("input")
    if not isinstance(value, dict | list) and e.get("type") != "missing":
        msg += f" (got {value!r})"
    head = split_path(path)[0] if path else ""
    return FieldError(path, STEP_OF.get(str(head), "review"), msg)


#: Tags pydantic puts in the location of a discriminated-union member.
_UNION_TAGS = {
    "nominal", "stuck", "degraded", "direct", "table", "polynomial", "blended", "expression",
    "constant", "equatorial-j2", "first-order", "stevens-lewis",
}  # fmt: skip


__all__ = ["STEPS", "FieldError", "ModelDraft", "format_terms", "new_spec_data", "parse_terms",
           "validate_data"]  # fmt: skip
