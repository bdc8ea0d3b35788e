"""Input hardening in one place: reading files, physical domains, resource bounds, output paths.

Everything a user hands to upsetlab passes one of these checks before any work starts:

* **Files** (:func:`read_text`, :func:`load_yaml_file`): only regular files, at most
  ``max_bytes`` read (a device, a FIFO or a sparse 3 GiB file is refused before it is read),
  UTF-8; YAML through a safe loader that refuses object-building tags (``!!python/...``) and
  unknown tags, duplicate keys, nesting deeper than :data:`MAX_YAML_DEPTH` and alias expansion
  beyond :data:`MAX_ALIAS_NODES` nodes (alias bombs); syntax errors keep their line and column.
  Spec files (:meth:`upsetlab.model.spec.AircraftSpec.load`), the catalog, CSV data
  (:func:`upsetlab.ident.data.load_data`) and scenario files read through here.
* **Physical domains** (:func:`check_parameter`, :func:`check_parameters`,
  :func:`check_parameter_range`): mass, moments of inertia (positive, the tensor positive
  definite and within the triangle inequality), gravity (``g >= 0``: zero gravity is a valid
  rigid-body check), weight, effectiveness and stuck fractions, engine factors, and altitude
  within the atmosphere model's range (:data:`ATMOSPHERE_RANGE_FT`); a continuation range is
  refused when it leaves the domain (mass through zero).
* **Resource requests** (:func:`check_count`): integers of steps, samples, grid nodes and
  candidates, with upper bounds that keep a run within minutes and memory within a few GiB.
* **Output paths** (:func:`check_output_path`): the folder exists, the name is not a folder, the
  extension is one the writer knows; checked before a long computation, not after it.

Every refusal is an :class:`~upsetlab.errors.InputError` (files: a
:class:`~upsetlab.errors.SpecFileError`) whose one-line message names the field, the value and
what was expected.
"""

from __future__ import annotations

import math
import os
import re
import stat
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from upsetlab.errors import InputError, SpecFileError
from upsetlab.model.atmosphere import ALTITUDE_RANGE

#: Largest spec or scenario file read (the shipped models are < 100 kB, gtm-tables 2.2 MB).
MAX_SPEC_BYTES = 32 * 2**20
#: Largest data (CSV) file read.
MAX_DATA_BYTES = 512 * 2**20
#: Deepest nesting of YAML collections (specs nest < 15 levels; N-D tables one per axis).
MAX_YAML_DEPTH = 100
#: Nodes that aliases may add to a document when expanded (an alias bomb adds 10^9).
MAX_ALIAS_NODES = 100_000
#: Values (scalars and collections) of one document; the largest reference table model
#: (gtm-tables, 2.2 MB of YAML) has 113,000.
MAX_YAML_NODES = 1_000_000

#: Altitude range (ft, geometric) of each atmosphere model: the models' own
#: (:data:`upsetlab.model.atmosphere.ALTITUDE_RANGE`: us1976 -5..47 km, Stevens & Lewis up to
#: 100 kft).
ATMOSPHERE_RANGE_FT: dict[str, tuple[float, float]] = dict(ALTITUDE_RANGE)
#: Range accepted when the atmosphere model is not known at the check (the widest).
ALTITUDE_RANGE_FT = (
    min(r[0] for r in ATMOSPHERE_RANGE_FT.values()),
    max(r[1] for r in ATMOSPHERE_RANGE_FT.values()),
)
#: Largest airspeed accepted as an input, ft/s (above orbital speed: no aircraft model).
MAX_AIRSPEED = 30000.0


# -- files ------------------------------------------------------------------------------------
def _describe_mode(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a directory"
    if stat.S_ISFIFO(mode):
        return "a FIFO (named pipe)"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def read_bytes(path: str | Path, *, what: str = "file", max_bytes: int = MAX_SPEC_BYTES) -> bytes:
    """The bytes of a regular file of at most ``max_bytes``.

    The file is opened without blocking (a FIFO cannot hang the call), checked to be a regular
    file on the open descriptor, and read up to ``max_bytes + 1`` bytes (files whose size the
    system does not report, as under ``/proc``, are bounded too).

    Raises
    ------
    SpecFileError
        Missing, not a regular file, unreadable, or larger than ``max_bytes``.
    """
    p = str(path)
    try:
        fd = os.open(p, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0))
    except FileNotFoundError:
        raise SpecFileError(f"{what}: {p!r} does not exist") from None
    except IsADirectoryError:
        raise SpecFileError(f"{what}: {p!r} is a directory (expected a regular file)") from None
    except OSError as exc:
        raise SpecFileError(f"{what}: {p!r} cannot be opened ({exc.strerror or exc})") from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise SpecFileError(
                f"{what}: {p!r} is {_describe_mode(st.st_mode)} (expected a regular file)"
            )
        if st.st_size > max_bytes:
            raise SpecFileError(
                f"{what}: {p!r} has {st.st_size} bytes (expected at most {max_bytes})"
            )
        chunks, total = [], 0
        while total <= max_bytes:
            b = os.read(fd, min(1 << 20, max_bytes + 1 - total))
            if not b:
                break
            chunks.append(b)
            total += len(b)
        if total > max_bytes:
            raise SpecFileError(f"{what}: {p!r} has more than {max_bytes} bytes (expected fewer)")
        return b"".join(chunks)
    except OSError as exc:
        raise SpecFileError(f"{what}: {p!r} cannot be read ({exc.strerror or exc})") from None
    finally:
        os.close(fd)


def read_text(path: str | Path, *, what: str = "file", max_bytes: int = MAX_SPEC_BYTES) -> str:
    """The UTF-8 text of a regular file of at most ``max_bytes`` (see :func:`read_bytes`).

    Raises
    ------
    SpecFileError
        As :func:`read_bytes`, and for text that is not UTF-8 (with its line) or has NUL bytes.
    """
    data = read_bytes(path, what=what, max_bytes=max_bytes)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise SpecFileError(
            f"{what}: {str(path)!r} line {line}: byte 0x{data[exc.start]:02x} is not UTF-8 "
            "(expected a UTF-8 text file)"
        ) from None
    if text.startswith("\ufeff"):
        text = text[1:]
    nul = text.find("\x00")
    if nul >= 0:
        line = text[:nul].count("\n") + 1
        raise SpecFileError(
            f"{what}: {str(path)!r} line {line}: NUL byte (expected a text file, not binary data)"
        )
    return text


class _Hardened:
    """Safe loading with a depth limit, a node and alias budget, duplicate keys refused.

    Mixed into a loader whose composer is PyYAML's Python ``Composer`` (the hooks are on
    ``compose_node``), over libyaml's C event parser when it is installed (about 5x faster than
    the pure-Python scanner, so a file at the size limit parses in seconds) or PyYAML's.
    """

    def _init_budget(self) -> None:
        self._depth = 0
        self._nodes = 0
        self._alias_nodes = 0
        self._sizes: dict[int, int] = {}
        self._open: set[str] = set()

    def compose_node(self, parent, index):  # type: ignore[no-untyped-def]
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            if event.anchor in self._open:
                raise yaml.composer.ComposerError(
                    None, None, f"alias *{event.anchor} refers to a collection that contains it "
                    "(expected no recursive aliases)", event.start_mark,
                )  # fmt: skip
            node = super().compose_node(parent, index)
            self._alias_nodes += self._size(node)
            if self._alias_nodes > MAX_ALIAS_NODES:
                raise yaml.constructor.ConstructorError(
                    None, None,
                    f"aliases expand to more than {MAX_ALIAS_NODES} nodes (an alias bomb?); "
                    "expected a document without large repeated aliases",
                    event.start_mark,
                )  # fmt: skip
            return node
        self._depth += 1
        self._nodes += 1
        event = self.peek_event()
        if self._nodes > MAX_YAML_NODES:
            raise yaml.composer.ComposerError(
                None, None, f"more than {MAX_YAML_NODES} values (expected a smaller document)",
                event.start_mark,
            )  # fmt: skip
        if self._depth > MAX_YAML_DEPTH:
            raise yaml.composer.ComposerError(
                None, None, f"nesting deeper than {MAX_YAML_DEPTH} levels (expected a flatter "
                "document)", event.start_mark,
            )  # fmt: skip
        anchor = getattr(event, "anchor", None)
        if anchor is not None:
            self._open.add(anchor)
        try:
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1
            self._open.discard(anchor)

    def _size(self, node: yaml.Node) -> int:
        """Number of nodes of ``node`` expanded (memoized: shared subtrees counted once each)."""
        key = id(node)
        if key in self._sizes:
            if self._sizes[key] < 0:
                raise yaml.constructor.ConstructorError(
                    None, None, "an alias refers to a collection that contains it "
                    "(expected no recursive aliases)", node.start_mark,
                )  # fmt: skip
            return self._sizes[key]
        self._sizes[key] = -1  # in progress
        if isinstance(node, yaml.SequenceNode):
            n = 1 + sum(self._size(c) for c in node.value)
        elif isinstance(node, yaml.MappingNode):
            n = 1 + sum(self._size(k) + self._size(v) for k, v in node.value)
        else:
            n = 1
        self._sizes[key] = n
        return n

    def construct_mapping(self, node, deep=False):  # type: ignore[no-untyped-def]
        if isinstance(node, yaml.MappingNode):
            seen: dict[Any, Any] = {}
            for key_node, _ in node.value:
                if key_node.tag == "tag:yaml.org,2002:merge":
                    continue
                key = self.construct_object(key_node, deep=deep)
                try:
                    dup = key in seen
                except TypeError:
                    continue  # unhashable keys are reported by the base class
                if dup:
                    raise yaml.constructor.ConstructorError(
                        "while constructing a mapping", node.start_mark,
                        f"key {key!r} appears twice (first on line {seen[key].line + 1}; "
                        "expected each key once)", key_node.start_mark,
                    )  # fmt: skip
                seen[key] = key_node.start_mark
        return super().construct_mapping(node, deep=deep)

    def construct_yaml_int(self, node):  # type: ignore[no-untyped-def]
        try:
            return super().construct_yaml_int(node)
        except ValueError:
            raise yaml.constructor.ConstructorError(
                None, None, f"integer {str(node.value)[:20]}... has too many digits "
                "(expected a number of at most 4300 digits)", node.start_mark,
            ) from None  # fmt: skip


def _refuse_tag(loader: Any, node: yaml.Node) -> Any:
    raise yaml.constructor.ConstructorError(
        None, None, f"tag {node.tag!r} is refused (a spec file is data: expected plain YAML "
        "without object-building or custom tags)", node.start_mark,
    )  # fmt: skip


class _PyLoader(_Hardened, yaml.SafeLoader):
    def __init__(self, stream: str) -> None:
        yaml.SafeLoader.__init__(self, stream)
        self._init_budget()


_LOADERS: list[type] = [_PyLoader]
if getattr(yaml, "__with_libyaml__", False):
    from yaml._yaml import CParser

    class _CLoader(_Hardened, yaml.composer.Composer, CParser, yaml.constructor.SafeConstructor,
                   yaml.resolver.Resolver):  # fmt: skip
        def __init__(self, stream: str) -> None:
            CParser.__init__(self, stream)
            yaml.composer.Composer.__init__(self)
            yaml.constructor.SafeConstructor.__init__(self)
            yaml.resolver.Resolver.__init__(self)
            self._init_budget()

    _LOADERS.insert(0, _CLoader)

#: YAML 1.2 floats: YAML 1.1 (PyYAML) reads ``1e-3`` or ``7e-05`` (no dot) as strings.
_FLOAT_12 = re.compile(
    r"^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?|[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)"
    r"|\.[0-9_]+(?:[eE][-+]?[0-9]+)?|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$"
)

for _cls in _LOADERS:
    _cls.add_constructor("tag:yaml.org,2002:int", _Hardened.construct_yaml_int)
    _cls.add_constructor(None, _refuse_tag)
    _cls.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT_12, list("-+0123456789."))
_Loader = _LOADERS[0]


class _Dumper(yaml.SafeDumper):
    """PyYAML's safe dumper that quotes every string the loader above would read as a number
    (``"1e5"``, ``"0E0"``: YAML 1.1 writes them bare, the YAML 1.2 reader takes them as floats)."""


_Dumper.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT_12, list("-+0123456789."))


def dump_yaml(data: Any, **kwargs: Any) -> str:
    """YAML text of plain data that :func:`load_yaml` reads back as the same data.

    Parameters
    ----------
    data
        Mappings, lists, strings, numbers, booleans and None.
    **kwargs
        Passed to :func:`yaml.dump` (``sort_keys``, ``default_flow_style``, ``width``).

    Returns
    -------
    str
    """
    return yaml.dump(data, Dumper=_Dumper, **kwargs)


def _yaml_error_line(exc: yaml.YAMLError) -> str:
    mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
    problem = getattr(exc, "problem", None) or str(exc).splitlines()[0] or type(exc).__name__
    context = getattr(exc, "context", None)
    where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark is not None else ""
    if isinstance(exc, yaml.reader.ReaderError):
        line = exc.name  # not kept by the reader; the character and its offset are
        problem = f"character {exc.character!r} at offset {exc.position} is not allowed in YAML"
        del line
    extra = f" ({context})" if context else ""
    return f"{where}{problem}{extra}"


def load_yaml(text: str, *, source: str = "document") -> Any:
    """Parse YAML (or JSON) text with the hardened safe loader (see the module docstring).

    Raises
    ------
    SpecFileError
        With the line and column of a syntax error, a tag, a duplicate key, too deep nesting or
        an alias bomb.
    """
    loader = None
    try:
        loader = _Loader(text)
        return loader.get_single_data()
    except yaml.YAMLError as exc:
        raise SpecFileError(
            f"{source}: not a valid YAML/JSON document ({_yaml_error_line(exc)})"
        ) from None
    except RecursionError:  # pragma: no cover - the depth limit comes first
        raise SpecFileError(
            f"{source}: nesting too deep (expected at most {MAX_YAML_DEPTH} levels)"
        ) from None
    finally:
        if loader is not None:
            loader.dispose()


def load_json(text: str, *, source: str = "document") -> Any:
    """Parse JSON text: duplicate keys refused, nesting bounded, errors with line and column."""
    import json

    def pairs(items: list[tuple[str, Any]]) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for k, v in items:
            if k in out:
                raise SpecFileError(f"{source}: key {k!r} appears twice (expected each key once)")
            out[k] = v
        return out

    try:
        return json.loads(text, object_pairs_hook=pairs)
    except json.JSONDecodeError as exc:
        raise SpecFileError(
            f"{source}: not valid JSON (line {exc.lineno}, column {exc.colno}: {exc.msg})"
        ) from None
    except RecursionError:
        raise SpecFileError(f"{source}: nesting too deep (expected a flatter document)") from None


def load_yaml_file(path: str | Path, *, what: str = "spec file") -> Any:
    """Read a file with :func:`read_text` and parse it: ``.json`` with :func:`load_json` (YAML
    1.1 would take JSON's ``7e-05`` for a string), anything else with :func:`load_yaml`."""
    text = read_text(path, what=what)
    source = f"{what} {str(path)!r}"
    if Path(path).suffix.lower() == ".json":
        return load_json(text, source=source)
    return load_yaml(text, source=source)


# -- output paths -----------------------------------------------------------------------------
#: Image formats matplotlib writes.
PLOT_SUFFIXES = (".png", ".pdf", ".svg", ".jpg", ".jpeg", ".eps", ".ps", ".tif", ".tiff", ".webp")


def check_output_path(path: str | Path, field: str, suffixes: Iterable[str]) -> Path:
    """Refuse an output path whose folder is missing, that is a folder, or has an unknown suffix.

    Raises
    ------
    InputError
        Naming the option, the path and what was expected.
    """
    p = Path(path)
    allowed = tuple(s.lower() for s in suffixes)
    if p.is_dir():
        raise InputError(f"{field}: {str(p)!r} is a folder (expected a file name)")
    if p.suffix.lower() not in allowed:
        raise InputError(
            f"{field}: {str(p)!r} has extension {p.suffix or '(none)'!r} "
            f"(expected one of {', '.join(allowed)})"
        )
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise InputError(f"{field}: folder {str(parent)!r} does not exist (create it first)")
    if not os.access(parent, os.W_OK):
        raise InputError(f"{field}: folder {str(parent)!r} is not writable")
    return p


def check_output_folder(path: str | Path, field: str) -> Path:
    """Refuse an output folder that is a file or whose parent folder is missing."""
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise InputError(f"{field}: {str(p)!r} is a file (expected a folder)")
    parent = p.parent if str(p.parent) else Path(".")
    if not p.exists() and not parent.is_dir():
        raise InputError(f"{field}: folder {str(parent)!r} does not exist (create it first)")
    return p


# -- resource requests ------------------------------------------------------------------------
#: Random points of a model comparison's box (each point evaluates both models' coefficients).
MAX_COMPARE_POINTS = 1_000_000


def check_count(value: Any, field: str, *, low: int = 1, high: int) -> int:
    """An integer in ``[low, high]`` (bools, floats with a fraction and strings refused)."""
    ok = isinstance(value, int | np.integer) and not isinstance(value, bool)
    if not ok and isinstance(value, float | np.floating) and float(value).is_integer():
        ok, value = True, int(value)
    if not ok:
        raise InputError(f"{field}: {value!r} is not a whole number (expected {low}..{high})")
    v = int(value)
    if not low <= v <= high:
        raise InputError(f"{field}: {v} is outside {low}..{high} (expected a count in that range)")
    return v


def _shown(value: Any, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def check_number(value: Any, field: str, expected: str = "a real number") -> float:
    """A real number (Python or NumPy scalar, or a 0-d array) as a float; finiteness is the
    caller's check. Bools, strings, ``None``, sequences and arrays of other sizes are refused."""
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, bool | np.bool_) or not isinstance(
        value, int | float | np.integer | np.floating
    ):
        raise InputError(f"{field}: {_shown(value)} is not a number (expected {expected})")
    return float(value)


def check_mapping(value: Any, field: str) -> dict[str, Any]:
    """A mapping of names (``None``: empty) as a dict; anything else refused in one line."""
    if value is None:
        return {}
    if not isinstance(value, Mapping):
        raise InputError(f"{field}: {_shown(value)} is not a mapping (expected {{name: value}})")
    for k in value:
        if not isinstance(k, str):
            raise InputError(f"{field}: key {_shown(k)} is not a name (expected text keys)")
    return dict(value)


def check_interval(value: Any, field: str) -> tuple[float, float]:
    """Two finite real numbers ``(low, high)`` with ``low < high``."""
    if isinstance(value, str | bytes | Mapping) or not isinstance(value, Sequence | np.ndarray):
        raise InputError(f"{field}: {_shown(value)} is not a pair (expected (low, high))")
    if len(value) != 2:
        raise InputError(f"{field}: {_shown(value)} has {len(value)} values "
                         "(expected two: (low, high))")  # fmt: skip
    lo, hi = (check_number(v, field) for v in value)
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise InputError(f"{field}: {_shown(value)} is not an interval (expected finite "
                         "low < high)")  # fmt: skip
    return lo, hi


def check_name(value: Any, field: str) -> str:
    """A non-empty name (text)."""
    if not isinstance(value, str) or not value.strip():
        raise InputError(f"{field}: {_shown(value)} is not a name (expected non-empty text)")
    return value


def check_real(value: Any, field: str, *, positive: bool = False) -> float:
    """A finite real number (bools and strings refused), optionally > 0."""
    v = check_number(value, field, "a finite real number")
    if not math.isfinite(v) or (positive and v <= 0):
        want = "a positive finite number" if positive else "a finite number"
        raise InputError(f"{field}: {value!r} (expected {want})")
    return v


# -- physical domains -------------------------------------------------------------------------
_DOMAINS: dict[str, tuple[float, float, bool, bool, str]] = {
    # name: (low, high, low open, high open, what it is)
    "mass": (0.0, math.inf, True, True, "a mass > 0 slug"),
    "weight": (0.0, math.inf, True, True, "a weight > 0 lbf"),
    "Ixx": (0.0, math.inf, True, True, "a moment of inertia > 0 slug ft^2"),
    "Iyy": (0.0, math.inf, True, True, "a moment of inertia > 0 slug ft^2"),
    "Izz": (0.0, math.inf, True, True, "a moment of inertia > 0 slug ft^2"),
    "g": (0.0, math.inf, False, True, "a gravitational acceleration >= 0 ft/s^2"),
    "effectiveness": (0.0, 1.0, False, False, "an effectiveness in [0, 1]"),
    "stuck": (0.0, 1.0, False, False, "a stuck fraction in [0, 1]"),
    "factor": (0.0, math.inf, False, True, "a thrust factor >= 0"),
}


def _domain(name: str, atmosphere: str | None = None) -> tuple[float, float, bool, bool, str]:
    if name == "altitude":
        lo, hi = ATMOSPHERE_RANGE_FT.get(atmosphere or "", ALTITUDE_RANGE_FT)
        which = (f"the {atmosphere} atmosphere's" if atmosphere in ATMOSPHERE_RANGE_FT
                 else "the atmosphere models'")  # fmt: skip
        return lo, hi, False, False, f"an altitude within {which} range [{lo:.6g}, {hi:.6g}] ft"
    if name.startswith("damage."):  # the spec's DamageFraction: 0 intact .. 1 fully damaged
        return 0.0, 1.0, False, False, "a damage fraction in [0, 1]"
    key = name.rsplit(".", 1)[-1] if "." in name else name
    if "." in name and key in ("effectiveness", "stuck", "factor"):
        return _DOMAINS[key]
    if key in _DOMAINS and "." not in name:
        return _DOMAINS[key]
    return (-math.inf, math.inf, True, True, "a finite number")


def check_parameter(
    name: str,
    value: Any,
    *,
    field: str | None = None,
    atmosphere: str | None = None,
    steady: bool = False,
) -> float:
    """A parameter value inside its physical domain (mass > 0, altitude in the atmosphere, ...).

    Raises
    ------
    InputError
        ``field`` (default ``name``), the value and the domain.
    """
    where = field or name
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise InputError(f"{where}: {value!r} is not a number (expected a finite real number)")
    v = float(value)
    lo, hi, lo_open, hi_open, what = _domain(name, atmosphere)
    if name == "g" and steady:  # a steady flight needs weight to balance
        lo_open, what = True, "a gravitational acceleration > 0 ft/s^2 for a steady motion"
    if not math.isfinite(v):
        raise InputError(f"{where}: {value!r} is not finite (expected {what})")
    below = v <= lo if lo_open else v < lo
    above = v >= hi if hi_open else v > hi
    if below or above:
        raise InputError(f"{where}: {v:.6g} is outside the physical domain (expected {what})")
    return v


def check_parameter_range(
    name: str, low: float, high: float, *, field: str = "mu_range", atmosphere: str | None = None
) -> None:
    """Refuse a continuation range that leaves the parameter's physical domain.

    Continuation follows steady motions, so ``g`` must stay > 0 there.
    """
    lo_d, hi_d, lo_open, hi_open, what = _domain(name, atmosphere)
    if name == "g":
        lo_open, what = True, "a gravitational acceleration > 0 ft/s^2 for a steady motion"
    for end in (low, high):
        below = end <= lo_d if lo_open else end < lo_d
        above = end >= hi_d if hi_open else end > hi_d
        if below or above:
            raise InputError(
                f"{field}: {name} from {low:.6g} to {high:.6g} leaves the physical domain "
                f"(expected {what} over the whole range)"
            )


_INERTIA = ("Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz")


def check_inertia(values: Mapping[str, float], *, field: str = "inertia") -> None:
    """The inertia tensor of six values is positive definite and meets the triangle inequality."""
    ixx, iyy, izz, ixy, ixz, iyz = (float(values[n]) for n in _INERTIA)
    tensor = np.array([[ixx, -ixy, -ixz], [-ixy, iyy, -iyz], [-ixz, -iyz, izz]])
    if not np.all(np.isfinite(tensor)):
        raise InputError(f"{field}: non-finite inertia values (expected finite numbers)")
    eig = np.linalg.eigvalsh(tensor)
    shown = [float(f"{e:.6g}") for e in eig]
    if eig[0] <= 0:
        raise InputError(
            f"{field}: the tensor with Ixx={ixx:.6g}, Iyy={iyy:.6g}, Izz={izz:.6g}, "
            f"Ixy={ixy:.6g}, Ixz={ixz:.6g}, Iyz={iyz:.6g} has principal moments {shown} "
            "(expected a positive definite tensor)"
        )
    a, b, c = eig
    if a + b < c * (1 - 1e-9):
        raise InputError(
            f"{field}: principal moments {shown} violate the triangle inequality "
            f"({a:.6g} + {b:.6g} < {c:.6g}; expected those of a rigid body)"
        )


def check_parameters(
    changed: Mapping[str, Any],
    current: Mapping[str, float] | None = None,
    *,
    field: str = "params",
    atmosphere: str | None = None,
    steady: bool = False,
) -> None:
    """Check changed parameter values against their domains and, when an inertia value changed
    and ``current`` holds all six, the tensor as a whole. ``steady``: the values are for a
    steady motion (trim, continuation), where ``g`` must be > 0."""
    for name, value in changed.items():
        check_parameter(name, value, field=f"{field} {name}", atmosphere=atmosphere,
                        steady=steady)  # fmt: skip
    if current is not None and any(n in changed for n in _INERTIA):
        if all(n in current for n in _INERTIA):
            check_inertia(current, field=f"{field} inertia")


# -- dimensions of named quantities -----------------------------------------------------------
#: Dimension of every flight variable a user can name (states, set points, outputs).
FLIGHT_DIMENSIONS: dict[str, str] = {
    "V": "velocity", "u": "velocity", "v": "velocity", "w": "velocity",
    "climb_rate": "velocity", "h_dot": "velocity",
    "alpha": "angle", "beta": "angle", "gamma": "angle", "phi": "angle", "theta": "angle",
    "psi": "angle", "chi": "angle", "latitude": "angle", "longitude": "angle",
    "p": "angular_rate", "q": "angular_rate", "r": "angular_rate", "psi_dot": "angular_rate",
    "phi_dot": "angular_rate", "theta_dot": "angular_rate",
    "h": "length", "altitude": "length", "x_N": "length", "y_E": "length",
    "n_x": "none", "n_y": "none", "n_z": "none", "mach": "none", "xcg": "none",
    "thrust_total": "force", "weight": "force",
}  # fmt: skip


def parameter_dimension(name: str, effector_units: Mapping[str, str] | None = None) -> str | None:
    """Dimension of a model parameter or flight variable by name (``None``: not known)."""
    eu = effector_units or {}
    if name in FLIGHT_DIMENSIONS:
        return FLIGHT_DIMENSIONS[name]
    if name == "mass":
        return "mass"
    if name in _INERTIA:
        return "inertia"
    if name in ("x_cg", "y_cg", "z_cg"):
        return "length"
    if name == "g":
        return "acceleration"
    if name.startswith("scale_") or name.startswith("damage."):
        return "none"
    if "." in name:
        base, attr = name.rsplit(".", 1)
        if attr in ("stuck", "effectiveness", "factor"):
            return "none"
        if attr == "position" and base in eu:
            return _effector_dimension(eu[base])
    if name in eu:
        return _effector_dimension(eu[name])
    if name.endswith("_actuator") and name[: -len("_actuator")] in eu:
        return _effector_dimension(eu[name[: -len("_actuator")]])
    if name.endswith("_actuator_rate") and name[: -len("_actuator_rate")] in eu:
        unit = eu[name[: -len("_actuator_rate")]]
        return "angular_rate" if unit == "angle" else None  # (force or throttle per second)
    return None


def _effector_dimension(unit: str) -> str:
    return {"angle": "angle", "force": "force"}.get(unit, "none")


def compact_names(names: Sequence[str] | Mapping[str, object]) -> str:
    """Names listed compactly: ``{aileron,rudder}.{stuck,position}``, ``scale_{CX,CY}``."""
    names = list(names)
    groups: dict[str, list[str]] = {}
    order: list[str] = []
    for n in names:
        if "." in n:
            base, attr = n.rsplit(".", 1)
            key = f".{attr}"
            part = base
        elif n.startswith("scale_"):
            key, part = "scale_", n[len("scale_") :]
        else:
            key, part = "", n
        if key not in groups:
            groups[key] = []
            order.append(key)
        groups[key].append(part)
    # merge attribute groups over the same bases: {a,b}.{x,y}
    merged: dict[tuple[str, ...], list[str]] = {}
    out: list[str] = []
    for key in order:
        parts = groups[key]
        if key == "":
            out.extend(parts)
        elif key == "scale_":
            out.append("scale_{" + ",".join(parts) + "}" if len(parts) > 1 else "scale_" + parts[0])
        else:
            bases = tuple(parts)
            if bases not in merged:
                merged[bases] = []
                out.append(f"<{len(merged) - 1}>")
            merged[bases].append(key[1:])
    text = []
    for item in out:
        if item.startswith("<") and item.endswith(">"):
            bases, attrs = list(merged.items())[int(item[1:-1])]
            b = "{" + ",".join(bases) + "}" if len(bases) > 1 else bases[0]
            a = "{" + ",".join(attrs) + "}" if len(attrs) > 1 else attrs[0]
            text.append(f"{b}.{a}")
        else:
            text.append(item)
    return ", ".join(text)


__all__ = [
    "check_interval",
    "check_name",
    "check_mapping",
    "check_number",
    "ALTITUDE_RANGE_FT",
    "ATMOSPHERE_RANGE_FT",
    "FLIGHT_DIMENSIONS",
    "MAX_AIRSPEED",
    "MAX_ALIAS_NODES",
    "MAX_DATA_BYTES",
    "MAX_SPEC_BYTES",
    "MAX_YAML_DEPTH",
    "MAX_YAML_NODES",
    "PLOT_SUFFIXES",
    "check_count",
    "check_inertia",
    "check_output_folder",
    "check_output_path",
    "check_parameter",
    "check_parameter_range",
    "check_parameters",
    "check_real",
    "compact_names",
    "load_json",
    "load_yaml",
    "load_yaml_file",
    "parameter_dimension",
    "read_bytes",
    "read_text",
]
