"""What every page gets: the store, the job runner, the limits, safe model names.

One :class:`UiContext` is made per server (:func:`upsetlab.ui.app.create_app`); each visit of
a page gets a copy (:meth:`UiContext.for_request`) carrying that visit's query parameters. The
store, the runner and the caches are shared by every copy.

Models are named, never located: :meth:`UiContext.resolve_spec` accepts the built-in names of
:mod:`upsetlab.catalog` and the names of models saved in the store, and nothing else (a file
path from the client is refused, never opened).
"""

from __future__ import annotations

import dataclasses
import re
import threading
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from upsetlab.errors import InputError

if TYPE_CHECKING:
    from upsetlab.model.compiled import CompiledModel
    from upsetlab.model.spec import AircraftSpec
    from upsetlab.store import Store
    from upsetlab.ui.jobs import JobRunner

#: Default largest upload (bytes): CSV data and YAML specs are far smaller.
DEFAULT_UPLOAD_LIMIT = 5 * 1024 * 1024

#: A model name: what the store and the catalog use (no separators, no "..").
NAME_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.+~@-]{0,127}$")
#: A result id or its unique prefix (hex, at least 4 characters).
RESULT_ID_RE = re.compile(r"^[0-9a-f]{4,64}$")
#: A job id.
JOB_ID_RE = re.compile(r"^j[0-9]{1,9}$")


def looks_like_path(text: str) -> bool:
    """True for anything that could address a file: separators, ``..``, ``~``, NUL, drives."""
    return (
        ".." in text
        or "/" in text
        or "\\" in text
        or "\x00" in text
        or text.startswith("~")
        or re.match(r"^[A-Za-z]:", text) is not None
    )


def check_name(value: Any, field_name: str = "model") -> str:
    """``value`` if it is a plain model name; InputError (one line, naming the field) if not."""
    if not isinstance(value, str) or not NAME_RE.match(value) or looks_like_path(value):
        raise InputError(
            f"{field_name}: {value!r} is not a model name (letters, digits, _ . + ~ @ -; no paths)"
        )
    return value


@dataclass(frozen=True)
class ModelChoice:
    """A model the UI offers: a built-in name or a stored model."""

    name: str
    source: str  # "shipped", "reference" or "store"
    description: str = ""
    version: int | None = None


@dataclass
class UiContext:
    """The server's shared state, as pages see it.

    Attributes
    ----------
    db_url
        The store's URL (``--db``; None: ``UPSETLAB_DB`` or the default SQLite file).
    jobs
        The :class:`~upsetlab.ui.jobs.JobRunner` for long work.
    upload_limit
        Largest accepted upload in bytes (the server refuses larger bodies with 413).
    token
        The access token (None: none required; local binds only).
    params
        This visit's query parameters (screened by the server: no path-like values).
    """

    db_url: str | None = None
    jobs: JobRunner | None = None
    upload_limit: int = DEFAULT_UPLOAD_LIMIT
    token: str | None = None
    params: Mapping[str, str] = field(default_factory=dict)
    local_only: bool = True
    _shared: dict = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        self._shared.setdefault("lock", threading.RLock())
        self._shared.setdefault("compiled", {})
        self._shared.setdefault("builtin_specs", {})

    # -- per visit --------------------------------------------------------------------------
    def for_request(self, params: Mapping[str, str]) -> UiContext:
        """A copy for one visit with its query parameters (shared store, runner, caches)."""
        return dataclasses.replace(self, params=dict(params))

    def param(self, name: str, default: str | None = None, *, kind: str = "text") -> str | None:
        """A query parameter, checked: ``kind`` is ``text``, ``name`` (model name),
        ``result`` (result id) or ``job`` (job id); InputError when it does not fit."""
        value = self.params.get(name)
        if value is None or value == "":
            return default
        if looks_like_path(value):
            raise InputError(f"{name}: {value!r} looks like a file path, which is not accepted")
        if kind == "name":
            return check_name(value, name)
        if kind == "result" and not RESULT_ID_RE.match(value):
            raise InputError(f"{name}: {value!r} is not a result id (hex, 4 to 64 characters)")
        if kind == "job" and not JOB_ID_RE.match(value):
            raise InputError(f"{name}: {value!r} is not a job id (j1, j2, ...)")
        return value

    # -- the store --------------------------------------------------------------------------
    def store(self) -> Store:
        """The server's store (opened once, created when empty)."""
        with self._shared["lock"]:
            st = self._shared.get("store")
            if st is None:
                from upsetlab.store import Store

                st = self._shared["store"] = Store(self.db_url)
            return st

    def close(self) -> None:
        """Close the store (server shut-down)."""
        st = self._shared.pop("store", None)
        if st is not None:
            st.close()

    # -- models -----------------------------------------------------------------------------
    def models(self) -> list[ModelChoice]:
        """Every model a page may offer: built-in names, then stored models (latest version)."""
        from upsetlab import catalog

        out = [ModelChoice(e.name, e.kind, e.description) for e in catalog.entries()]
        seen = {m.name for m in out}
        for rec in self.store().models():
            if rec.name not in seen:
                seen.add(rec.name)
                out.append(ModelChoice(rec.name, "store", rec.description or "", rec.version))
        return out

    def resolve_spec(self, name: Any, version: int | None = None) -> AircraftSpec:
        """The spec of a built-in or stored model; InputError for anything else (paths too)."""
        from upsetlab import catalog

        name = check_name(name, "model")
        if version is None:
            cache = self._shared["builtin_specs"]  # shipped files do not change while serving
            if name in cache:
                return cache[name]
            for e in catalog.entries():
                if e.name == name:
                    spec = e.loader()
                    with self._shared["lock"]:
                        cache[name] = spec
                    return spec
        spec = (
            self.store().find_model(name) if version is None
            else self.store().load_model(name, version)
        )  # fmt: skip
        if spec is None:
            raise InputError(f"model: {name!r} is neither a built-in model nor in the store")
        return spec

    def check_new_model_name(self, name: Any) -> str:
        """``name`` if a model may be saved under it: a plain name that no built-in model has
        (a stored model of that name would be hidden by the built-in one)."""
        from upsetlab import catalog

        name = check_name(name, "name")
        if name in {e.name for e in catalog.entries()}:
            raise InputError(f"name: {name!r} is a built-in model; save under another name")
        return name

    def resolve_model(self, name: Any) -> CompiledModel:
        """The compiled model of a built-in or stored name (compiled once per content)."""
        from upsetlab.model.compiled import compile_model
        from upsetlab.store.api import spec_hash

        spec = self.resolve_spec(name)
        key = spec_hash(spec)
        cache = self._shared["compiled"]
        with self._shared["lock"]:
            if key not in cache:
                if len(cache) >= 8:
                    cache.pop(next(iter(cache)))
                cache[key] = compile_model(spec)
            return cache[key]


__all__ = ["DEFAULT_UPLOAD_LIMIT", "ModelChoice", "UiContext", "check_name", "looks_like_path"]
