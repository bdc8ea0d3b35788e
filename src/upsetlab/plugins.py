"""Plug-ins: Python entry points that add to upsetlab.

Groups (``[project.entry-points."<group>"]`` in a plug-in's ``pyproject.toml``):

* ``upsetlab.aero_components`` - name: the component ``kind``; value: the component class (a
  pydantic model with ``kind``, ``input_names``, ``evaluate``, ``converted``), loaded when a
  spec first uses that kind;
* ``upsetlab.continuation_methods`` - name: method name; value: a callable (loaded on request);
* ``upsetlab.exporters`` - name: a ``--to`` value of ``upsetlab export``; value:
  ``export(model, out, **options) -> path``;
* ``upsetlab.cli`` - value: ``register(app)`` adding typer commands (loaded at CLI start-up, so
  ``upsetlab --help`` lists them);
* ``upsetlab.ui_pages`` - value: a page factory (loaded by the UI);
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


def _reset() -> None:
    """Forget loaded and failed plug-ins (tests)."""
    _loaded.clear()
    _failed.clear()


__all__ = [
    "GROUPS", "PluginInfo", "aero_component", "continuation_methods", "discover", "entry_points",
    "exporters", "load", "load_group", "register_cli", "ui_pages",
]  # fmt: skip
