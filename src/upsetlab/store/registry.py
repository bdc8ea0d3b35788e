"""What the store can save: result kinds and the object types inside them.

A **kind** (``"trim"``, ``"branch"``, ...) is a top-level result class with an encoder (the
fields to keep), a decoder (the object rebuilt from them) and a describer (model name, inputs
and options recorded as provenance and query parameters). A **type** is any other dataclass
that may appear inside a result (special points, steady motions, the pieces of a blended
model). Live objects a result holds for convenience (the compiled model, the equilibrium
function, the continuation problem) are not data and are dropped; they come back as ``None``.

Other parts plug in the same way (controllers, scenario runs and sweeps register themselves
from their own packages, or from here when they land)::

    from upsetlab.store.registry import register_kind
    register_kind("controller", Controller, drop=("model",),
                  describe=lambda c: Description(c.model_name, {...}, {...}))

The registry is filled lazily (:func:`ensure_builtin`) so that importing the store does not
import every analysis.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, is_dataclass
from typing import Any

from upsetlab.errors import InputError
from upsetlab.store.codec import dataclass_fields, dataclass_from


@dataclass
class Description:
    """Provenance a kind knows about its own results."""

    model: str | None = None
    inputs: dict[str, Any] = field(default_factory=dict)
    options: dict[str, Any] = field(default_factory=dict)


@dataclass
class TypeEntry:
    """How one class becomes fields and back."""

    name: str
    cls: type
    encode_fields: Callable[[Any], dict[str, Any]]
    decode_fields: Callable[[dict[str, Any]], Any]


@dataclass
class KindEntry(TypeEntry):
    """A top-level result kind."""

    describe: Callable[[Any], Description] = field(default=lambda obj: Description())


KINDS: dict[str, KindEntry] = {}
TYPES_BY_CLASS: dict[type, TypeEntry] = {}
TYPES_BY_NAME: dict[str, TypeEntry] = {}
_loaded = False


def _dataclass_codec(cls: type, drop: tuple[str, ...], encode, decode):
    if encode is None:
        if not is_dataclass(cls):
            raise InputError(f"register: {cls.__qualname__} is not a dataclass; give encode")

        def encode(obj, _drop=drop):
            return dataclass_fields(obj, _drop)

    if decode is None:

        def decode(values, _cls=cls):
            return dataclass_from(_cls, values)

    return encode, decode


def register_type(
    name: str,
    cls: type,
    *,
    drop: tuple[str, ...] = (),
    encode: Callable[[Any], dict[str, Any]] | None = None,
    decode: Callable[[dict[str, Any]], Any] | None = None,
) -> TypeEntry:
    """Register a class that may appear inside results (a dataclass by default)."""
    enc, dec = _dataclass_codec(cls, drop, encode, decode)
    entry = TypeEntry(name, cls, enc, dec)
    TYPES_BY_CLASS[cls] = entry
    TYPES_BY_NAME[name] = entry
    return entry


def register_kind(
    name: str,
    cls: type,
    *,
    drop: tuple[str, ...] = (),
    encode: Callable[[Any], dict[str, Any]] | None = None,
    decode: Callable[[dict[str, Any]], Any] | None = None,
    describe: Callable[[Any], Description] | None = None,
) -> KindEntry:
    """Register a result kind (see the module docstring)."""
    enc, dec = _dataclass_codec(cls, drop, encode, decode)
    entry = KindEntry(name, cls, enc, dec, describe or (lambda obj: Description()))
    KINDS[name] = entry
    TYPES_BY_CLASS[cls] = entry
    TYPES_BY_NAME[name] = entry
    return entry


def ensure_builtin() -> None:
    """Register the kinds of upsetlab's own analyses (once)."""
    global _loaded
    if not _loaded:
        _loaded = True
        from upsetlab.store import kinds  # noqa: F401 - registers on import


def kind_of(obj: Any, kind: str | None = None) -> KindEntry:
    """The kind entry for ``obj`` (or the named kind, checked against the object's class)."""
    ensure_builtin()
    if kind is not None:
        if kind not in KINDS:
            raise InputError(f"kind: {kind!r} is unknown (known: {', '.join(sorted(KINDS))})")
        entry = KINDS[kind]
        if not isinstance(obj, entry.cls):
            raise InputError(
                f"kind: {kind!r} stores {entry.cls.__qualname__}, not {type(obj).__qualname__}"
            )
        return entry
    for entry in KINDS.values():
        if type(obj) is entry.cls:
            return entry
    for entry in KINDS.values():
        if isinstance(obj, entry.cls):
            return entry
    raise InputError(
        f"save: a {type(obj).__qualname__} is not a result kind the store knows "
        f"(known: {', '.join(sorted(KINDS))})"
    )
