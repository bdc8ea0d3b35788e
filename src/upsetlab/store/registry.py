"""What the store can save: result kinds and the object types inside them.

A **kind** (``"trim"``, ``"branch"``, ...) is a top-level result class with an encoder (the
fields to keep), a decoder (the object rebuilt from them) and a describer (model name, inputs
and options recorded as provenance and query parameters). A **type** is any other dataclass
that may appear inside a result (special points, steady motions, the pieces of a blended
model). Live objects a result holds for convenience (the compiled model, the equilibrium
function, the continuation problem) are not data and are dropped; they come back as ``None``.

Classes are named by ``"module:QualName"`` so that a kind is imported only when an object of
it is saved or loaded (saving a branch does not import CasADi). Other parts plug in the same
way (a new result class registers itself from its own package)::

    from upsetlab.store.registry import Description, register_kind
    register_kind("my_result", "upsetlab.mypart.results:MyResult", drop=("model",),
                  describe=lambda c: Description(c.model_name, {...}, {...}))

(a class object works as well as its path).
"""

from __future__ import annotations

import importlib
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
    """How one class becomes fields and back (the class is imported on first use)."""

    name: str
    path: str
    drop: tuple[str, ...] = ()
    encode: Callable[[Any], dict[str, Any]] | None = None
    decode: Callable[[dict[str, Any]], Any] | None = None
    describe: Callable[[Any], Description] | None = None
    post_init: bool = False
    is_kind: bool = False
    _cls: type | None = None

    @property
    def cls(self) -> type:
        if self._cls is None:
            module, _, qual = self.path.partition(":")
            obj: Any = importlib.import_module(module)
            for part in qual.split("."):
                obj = getattr(obj, part)
            self._cls = obj
        return self._cls

    def encode_fields(self, obj: Any) -> dict[str, Any]:
        if self.encode is not None:
            return self.encode(obj)
        if not is_dataclass(obj):
            raise InputError(f"store: {self.path} is not a dataclass; register it with encode=")
        return dataclass_fields(obj, self.drop)

    def decode_fields(self, values: dict[str, Any]) -> Any:
        if self.decode is not None:
            return self.decode(values)
        obj = dataclass_from(self.cls, values)
        if self.post_init:  # rebuild what the class derives from its fields (caches, splines)
            obj.__post_init__()
        return obj


#: kind name -> entry; type name -> entry (kinds are types too); class path -> entry.
KINDS: dict[str, TypeEntry] = {}
TYPES_BY_NAME: dict[str, TypeEntry] = {}
_BY_PATH: dict[str, TypeEntry] = {}
_loaded = False


def class_path(cls: type) -> str:
    return f"{cls.__module__}:{cls.__qualname__}"


def _register(name: str, cls: type | str, is_kind: bool, **kw: Any) -> TypeEntry:
    path = cls if isinstance(cls, str) else class_path(cls)
    old = TYPES_BY_NAME.get(name)
    if old is not None and old.path != path:
        raise InputError(f"register: name {name!r} is already {old.path}, not {path}")
    entry = TypeEntry(name, path, is_kind=is_kind, _cls=None if isinstance(cls, str) else cls,
                      **kw)  # fmt: skip
    if is_kind:
        KINDS[name] = entry
    TYPES_BY_NAME[name] = entry
    _BY_PATH[path] = entry
    return entry


def register_type(
    name: str,
    cls: type | str,
    *,
    drop: tuple[str, ...] = (),
    encode: Callable[[Any], dict[str, Any]] | None = None,
    decode: Callable[[dict[str, Any]], Any] | None = None,
    post_init: bool = False,
) -> TypeEntry:
    """Register a class that may appear inside results.

    Parameters
    ----------
    name
        Stable name written into stored data (never change it once data exist).
    cls
        The class or its path ``"module:QualName"`` (imported on first use).
    drop
        Fields not stored (live objects); they load as ``None`` (or their default).
    encode, decode
        ``obj -> fields`` and ``fields -> obj`` for a class that is not a dataclass.
    post_init
        Call the dataclass's ``__post_init__`` after the fields are set (for classes that
        derive non-field attributes from their fields).
    """
    return _register(name, cls, False, drop=drop, encode=encode, decode=decode,
                     post_init=post_init)  # fmt: skip


def register_kind(
    name: str,
    cls: type | str,
    *,
    drop: tuple[str, ...] = (),
    encode: Callable[[Any], dict[str, Any]] | None = None,
    decode: Callable[[dict[str, Any]], Any] | None = None,
    describe: Callable[[Any], Description] | None = None,
    post_init: bool = False,
) -> TypeEntry:
    """Register a result kind (see the module docstring).

    Parameters
    ----------
    name
        Kind name (stored with every result; never change it once data exist).
    cls
        The class or its path ``"module:QualName"`` (imported on first use).
    drop
        Fields not stored (live objects); they load as ``None`` (or their default).
    encode, decode
        ``obj -> fields`` and ``fields -> obj`` for a class that is not a dataclass.
    describe
        ``obj -> Description``: model name, inputs and options recorded with each result.
    post_init
        Call the dataclass's ``__post_init__`` after the fields are set (for classes that
        derive non-field attributes from their fields).
    """
    return _register(name, cls, True, drop=drop, encode=encode, decode=decode,
                     describe=describe, post_init=post_init)  # fmt: skip


def ensure_builtin() -> None:
    """Register the kinds of upsetlab's own analyses (once; no analysis is imported)."""
    global _loaded
    if not _loaded:
        _loaded = True
        from upsetlab.store import kinds  # noqa: F401 - registers on import


class Types:
    """The codec's view of the registry: entries by class (without importing the others)."""

    def get(self, cls: type) -> TypeEntry | None:
        return _BY_PATH.get(class_path(cls))


TYPES = Types()


def kind_of(obj: Any, kind: str | None = None) -> TypeEntry:
    """The kind entry for ``obj`` (or the named kind, checked against the object's class)."""
    ensure_builtin()
    if kind is not None:
        if kind not in KINDS:
            raise InputError(f"kind: {kind!r} is unknown (known: {', '.join(sorted(KINDS))})")
        entry = KINDS[kind]
        if not isinstance(obj, entry.cls):
            raise InputError(f"kind: {kind!r} stores {entry.path}, not {class_path(type(obj))}")
        return entry
    for cls in type(obj).__mro__:  # the class itself, or the nearest registered base
        entry = _BY_PATH.get(class_path(cls))
        if entry is not None and entry.is_kind:
            return entry
    raise InputError(
        f"save: a {type(obj).__qualname__} is not a result kind the store knows "
        f"(known: {', '.join(sorted(KINDS))})"
    )
