"""Model and result store: SQLite by default, PostgreSQL by URL, nothing lost.

``Store(url)`` opens (and if empty creates) a database; :meth:`Store.save` /
:meth:`Store.load` / :meth:`Store.query` keep results with their provenance, arrays bit for
bit; :meth:`Store.save_model` keeps aircraft specs with their version history. The
module-level :func:`save`, :func:`load` and :func:`query` use the default store
(``UPSETLAB_DB`` or the SQLite file in the user's data folder). Importing this package lets
:func:`upsetlab.catalog.load_spec` find models saved in the default store by name. See
``docs/store.md``.
"""

from __future__ import annotations

import sys
from typing import Any

from upsetlab.store.api import ModelRecord, ResultRecord, Store, spec_hash
from upsetlab.store.bundle import export_bundle, import_bundle
from upsetlab.store.engine import StoreError, default_path, resolve_url
from upsetlab.store.provider import install as _install_provider
from upsetlab.store.registry import Description, register_kind, register_type

__all__ = [
    "Description",
    "ModelRecord",
    "ResultRecord",
    "Store",
    "StoreError",
    "default_path",
    "export_bundle",
    "import_bundle",
    "load",
    "query",
    "register_kind",
    "register_type",
    "resolve_url",
    "save",
    "spec_hash",
]


def save(result: Any, *, tags=(), url: str | None = None, **kw: Any) -> str:
    """Save ``result`` in the default store (or ``url``); see :meth:`Store.save`."""
    with Store(url) as st:
        return st.save(result, tags=tags, **kw)


def load(rid: str, *, url: str | None = None) -> Any:
    """Load a result from the default store (or ``url``); see :meth:`Store.load`."""
    with Store(url) as st:
        return st.load(rid)


def query(*, url: str | None = None, **kw: Any) -> list[ResultRecord]:
    """Query the default store (or ``url``); see :meth:`Store.query`."""
    with Store(url) as st:
        return st.query(**kw)


if "upsetlab.catalog" in sys.modules:  # else the entry point or the CLI installs it
    _install_provider()
