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


def save(
    result: Any,
    *,
    tags=(),
    url: str | None = None,
    kind: str | None = None,
    model: Any = None,
    inputs: dict | None = None,
    options: dict | None = None,
    parents=(),
    label: str = "",
) -> str:
    """Save ``result`` in the default store (or ``url``); returns its id.

    Parameters
    ----------
    result
        A result of a registered kind (or an aircraft spec).
    tags
        Labels to find it by.
    url
        Database (default ``UPSETLAB_DB`` or the default SQLite file).
    kind, model, inputs, options, parents, label
        As in :meth:`Store.save`.
    """
    with Store(url) as st:
        return st.save(result, tags=tags, kind=kind, model=model, inputs=inputs,
                       options=options, parents=parents, label=label)  # fmt: skip


def load(rid: str, *, url: str | None = None) -> Any:
    """Load a result from the default store (or ``url``).

    Parameters
    ----------
    rid
        Result id (or a unique prefix of it).
    url
        Database (default ``UPSETLAB_DB`` or the default SQLite file).
    """
    with Store(url) as st:
        return st.load(rid)


def query(
    *,
    url: str | None = None,
    kind: str | None = None,
    model: str | None = None,
    tag=None,
    since=None,
    until=None,
    params: dict | None = None,
    limit: int | None = None,
) -> list[ResultRecord]:
    """Query the default store (or ``url``).

    Parameters
    ----------
    url
        Database (default ``UPSETLAB_DB`` or the default SQLite file).
    kind, model, tag, since, until, params, limit
        As in :meth:`Store.query`.
    """
    with Store(url) as st:
        return st.query(kind=kind, model=model, tag=tag, since=since, until=until,
                        params=params, limit=limit)  # fmt: skip


if "upsetlab.catalog" in sys.modules:  # else the entry point or the CLI installs it
    _install_provider()
