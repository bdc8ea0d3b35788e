"""Plug-ins: Python entry points that add to upsetlab.

Groups (``[project.entry-points."<group>"]`` in a plug-in's ``pyproject.toml``):

* ``upsetlab.aero_components`` - name: the component ``kind``; value: the component class (a
  pydantic model with ``kind``, ``input_names``, ``evaluate``, ``converted``), loaded when a
  spec first uses that kind;
* ``upsetlab.continuation_methods`` - name: a ``method=`` of :func:`upsetlab.continuation`
  and ``--method`` of ``upsetlab continue``; value: ``run(ctx) -> Branch`` (``ctx``: the
  run context, see docs/exchange.md), loaded when a run asks for that name;
* ``upsetlab.exporters`` - name: a ``--to`` value of ``upsetlab export``; value:
  ``export(model, out, **options) -> path``;
* ``upsetlab.cli`` - value: ``register(app)`` adding typer commands (loaded at CLI start-up, so
  ``upsetlab --help`` lists them);
* ``upsetlab.ui_pages`` - name: the page's route name; value: an object with ``title`` (str)
  and ``build()`` (a callable that builds the page's elements into the current NiceGUI
  container), or such a callable itself (``title`` then from its attribute or the name);
  listed by :func:`ui_page_plugins`, which the UI calls;
* ``upsetlab.spec_providers`` - value: ``find(name) -> AircraftSpec | None``, a source of model
  names for :func:`upsetlab.catalog.load_spec` after the built-in names and files (the store
  declares one), loaded by the catalog on its first unknown name.

Aerodynamic kinds need no activation: :mod:`upsetlab.model.spec` looks a kind it does not know
up in ``upsetlab.aero_components`` when a spec uses it. Discovery reads entry-point metadata
only (no plug-in module is imported). A plug-in that fails to load gives one
:class:`~upsetlab.errors.UpsetlabWarning` ``plug-in NAME failed to load: ...`` and is
skipped; the rest keeps working.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from importlib import metadata
from typing import Any

from upsetlab.errors import UpsetlabWarning

GROUPS = {
    "aero_components": "upsetlab.aero_components",
    "continuation_methods": "upsetlab.continuation_methods",
    "exporters": "upsetlab.exporters",
    "cli": "upsetlab.cli",
    "ui_pages": "upsetlab.ui_pages",
    "spec_providers": "upsetlab.spec_providers",
}

_loaded: dict[tuple[str, str], Any] = {}
_failed: dict[tuple[str, str], str] = {}


@dataclass(frozen=True)
class PluginInfo:
    """One discovered entry point (not loaded)."""

    group: str
    name: str
    value: str
    distribution: str

    def to_dict(self) -> dict[str, str]:
        return {"group": self.group, "name": self.name, "value": self.value,
                "distribution": self.distribution}  # fmt: skip


def _group(group: str) -> str:
    return GROUPS.get(group, group)


def entry_points(group: str) -> list[metadata.EntryPoint]:
    """Entry points of ``group`` (short name such as ``"cli"`` or the full group name)."""
    return sorted(metadata.entry_points(group=_group(group)), key=lambda e: e.name)


def discover() -> list[PluginInfo]:
    """Every upsetlab plug-in entry point installed, without importing any."""
    out = []
    for g in GROUPS.values():
        for ep in entry_points(g):
            dist = getattr(ep, "dist", None)
            out.append(PluginInfo(g, ep.name, ep.value, dist.name if dist is not None else "?"))
    return out


def load(group: str, name: str) -> Any | None:
    """The object of entry point ``name`` in ``group``, or ``None`` (after one warning).

    Loaded once per process; a failure is remembered and warned about once.
    """
    g = _group(group)
    key = (g, name)
    if key in _loaded:
        return _loaded[key]
    if key in _failed:
        return None
    eps = [ep for ep in entry_points(g) if ep.name == name]
    if not eps:
        return None
    try:
        obj = eps[0].load()
    except Exception as exc:  # noqa: BLE001 - any plug-in error becomes one warning line
        msg = f"{type(exc).__name__}: {exc}".strip().splitlines()[0]
        _failed[key] = msg
        warnings.warn(f"plug-in {name} failed to load: {msg}", UpsetlabWarning, stacklevel=2)
        return None
    _loaded[key] = obj
    return obj


def load_group(group: str) -> dict[str, Any]:
    """Every loadable plug-in of ``group`` by name (failures warned and skipped)."""
    out = {}
    for ep in entry_points(group):
        obj = load(group, ep.name)
        if obj is not None:
            out[ep.name] = obj
    return out


def aero_component(kind: str) -> type | None:
    """The component class of aero plug-in ``kind`` (registered into the specs), or None."""
    from upsetlab.model import spec
    from upsetlab.model.aero import COMPONENT_KINDS

    if kind not in COMPONENT_KINDS:
        spec._resolve_component_kinds({"aerodynamics": {"coefficients": {"_": [{"kind": kind}]}}})
    return COMPONENT_KINDS.get(kind)


def register_cli(app: Any) -> list[str]:
    """Add the command groups of ``upsetlab.cli`` plug-ins to a typer app; names added."""
    added = []
    for name, obj in load_group("cli").items():
        register = getattr(obj, "register", obj)
        try:
            register(app)
        except Exception as exc:  # noqa: BLE001 - a broken plug-in must not stop the CLI
            warnings.warn(f"plug-in {name} failed to load: {type(exc).__name__}: {exc}",
                          UpsetlabWarning, stacklevel=2)  # fmt: skip
            continue
        added.append(name)
    return added


def exporters() -> dict[str, Any]:
    """Exporters of plug-ins by ``--to`` name."""
    return load_group("exporters")


def continuation_methods() -> dict[str, Any]:
    """Continuation methods of plug-ins by name."""
    return load_group("continuation_methods")


def ui_pages() -> dict[str, Any]:
    """UI page factories of plug-ins by name."""
    return load_group("ui_pages")


@dataclass(frozen=True)
class UIPage:
    """A UI page contributed by a plug-in (see :func:`ui_page_plugins`)."""

    name: str  # entry-point name: letters, digits, '-' and '_' (a route segment)
    title: str  # what the navigation shows
    build: Any  # build() -> None: adds the page's elements to the current NiceGUI container
    distribution: str

    def to_dict(self) -> dict[str, str]:
        return {"name": self.name, "title": self.title, "distribution": self.distribution}


def ui_page_plugins() -> list[UIPage]:
    """The UI pages of the ``upsetlab.ui_pages`` plug-ins, in name order.

    Each entry point's object is either a callable ``build()`` (title: its ``title``
    attribute, else the name) or an object with a ``title`` string and a callable ``build``.
    A plug-in that fails to load or breaks this contract gives one warning
    ``plug-in NAME failed to load: ...`` and is left out; the others are returned. ``build``
    is not called here: the UI calls it, with no arguments, inside the page it serves at a
    route of its choosing (e.g. ``/plugins/NAME``), and shows an error in that page if it
    raises.
    """
    import re

    out = []
    for ep in entry_points("ui_pages"):
        obj = load("ui_pages", ep.name)
        if obj is None:
            continue
        build = getattr(obj, "build", None)
        if build is None and callable(obj) and not isinstance(obj, type):
            build = obj
        title = getattr(obj, "title", None)
        title = ep.name if title is None and build is obj else title
        problem = None
        if not re.fullmatch(r"[A-Za-z0-9_-]{1,64}", ep.name):
            problem = "the name is not a route segment (letters, digits, '-', '_')"
        elif not callable(build):
            problem = "no callable build()"
        elif not isinstance(title, str) or not title.strip():
            problem = "no title (a non-empty string)"
        if problem is not None:
            _loaded.pop((GROUPS["ui_pages"], ep.name), None)  # warned once: remembered as failed
            _failed[(GROUPS["ui_pages"], ep.name)] = problem
            warnings.warn(f"plug-in {ep.name} failed to load: {problem}", UpsetlabWarning,
                          stacklevel=2)  # fmt: skip
            continue
        dist = getattr(ep, "dist", None)
        out.append(UIPage(ep.name, title.strip(), build, dist.name if dist is not None else "?"))
    return out


def _reset() -> None:
    """Forget loaded and failed plug-ins (tests)."""
    _loaded.clear()
    _failed.clear()


__all__ = [
    "GROUPS", "PluginInfo", "UIPage", "aero_component", "continuation_methods", "discover",
    "entry_points", "exporters", "load", "load_group", "register_cli", "ui_page_plugins",
    "ui_pages",
]  # fmt: skip
