"""The store as a source of model names for :func:`upsetlab.catalog.load_spec`.

The catalog (layer 4) cannot import the store (layer 9); it keeps a list of *spec providers*,
functions ``name -> AircraftSpec | None`` consulted for a name that is neither built in nor a
file. :func:`install` adds the store's (done on ``import upsetlab.store``; the CLI does it
too). The provider opens the store named by ``url`` or, by default, ``UPSETLAB_DB`` or the
default file, and only when that database exists: looking a name up never creates one.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

#: Database the provider reads (None: ``UPSETLAB_DB`` or the default file); the CLI sets it
#: from ``--db``.
url: str | None = None


def find_spec(name: str, db_url: str | None = None) -> Any | None:
    """The latest stored spec called ``name`` in ``db_url`` (default: :data:`url`, then
    ``UPSETLAB_DB``, then the default file), or None."""
    from upsetlab.store.api import Store
    from upsetlab.store.engine import ENV, StoreError, default_path, resolve_url, sqlite_path

    target = db_url or url or os.environ.get(ENV) or None
    if target is None and not default_path().exists():
        return None
    resolved = resolve_url(target)
    path = sqlite_path(resolved)
    if path is not None and not path.exists():
        return None
    try:
        st = Store(resolved, create=False)
    except StoreError as exc:
        if "is empty" in str(exc):
            return None
        raise
    with st:
        return st.find_model(name)


@contextmanager
def using(db_url: str | None) -> Iterator[None]:
    """Within the block, model names resolve in ``db_url`` (None: no change); the previous
    :data:`url` is restored after it, so one caller's store does not leak into the next."""
    global url
    if db_url is None:
        yield
        return
    saved, url = url, db_url
    try:
        yield
    finally:
        url = saved


def install(db_url: str | None = None) -> None:
    """Make stored models loadable by name (optionally from ``db_url``)."""
    global url
    from upsetlab import catalog

    if db_url is not None:
        url = db_url
    catalog.register_spec_provider("store", find_spec)
