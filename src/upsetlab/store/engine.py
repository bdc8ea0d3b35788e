"""Where the store lives, how it is opened, and the schema check on open.

* **URL**: ``--db URL`` / ``Store(url)``, else ``UPSETLAB_DB``, else an SQLite file in the
  user's data folder (:func:`platformdirs.user_data_dir`). A plain path means an SQLite file;
  ``postgresql://`` URLs use psycopg 3.
* **SQLite**: WAL journal (readers never block the writer), ``synchronous=FULL``, foreign
  keys on, a 60 s busy timeout, and write transactions started with ``BEGIN IMMEDIATE`` (the
  write lock is taken at the start, so two writers queue on the busy timeout instead of
  failing on a lock upgrade).
* **Schema check** on open: an empty database is initialised to the current schema (in one
  locked transaction, so concurrent first opens are safe); a database of an older schema
  needs ``upsetlab db upgrade`` (or ``Store(url, upgrade=True)``); one of a newer schema or
  one that is not an upsetlab store is refused with one line.
"""

from __future__ import annotations

import os
import random
import sqlite3
import struct
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

import sqlalchemy as sa
from sqlalchemy import event

from upsetlab.errors import UpsetlabError
from upsetlab.store import schema

T = TypeVar("T")
ENV = "UPSETLAB_DB"
BUSY_TIMEOUT_S = 60.0
_MIGRATIONS = Path(__file__).parent / "migrations"


class StoreError(UpsetlabError):
    """The database cannot be used (missing, damaged, foreign, other schema version)."""


def default_path() -> Path:
    """The default SQLite file: ``<user data dir>/upsetlab/store.sqlite``."""
    import platformdirs

    return Path(platformdirs.user_data_dir("upsetlab", appauthor=False)) / "store.sqlite"


def resolve_url(url: str | os.PathLike | None = None) -> str:
    """The SQLAlchemy URL of ``url``, ``UPSETLAB_DB`` or the default file.

    Parameters
    ----------
    url
        ``sqlite:///PATH``, a plain path, ``postgresql[+psycopg]://...``, or None.
    """
    text = str(url) if url is not None else os.environ.get(ENV, "").strip()
    if not text:
        path = default_path()
        path.parent.mkdir(parents=True, exist_ok=True)
        return f"sqlite:///{path}"
    if "://" not in text:
        return f"sqlite:///{Path(text).expanduser().resolve()}"
    if text.startswith(("postgresql://", "postgres://")):
        return "postgresql+psycopg://" + text.split("://", 1)[1]
    if not text.startswith(("sqlite", "postgresql+psycopg")):
        raise StoreError(
            f"database URL {_safe(text)!r}: expected an SQLite path or sqlite:///PATH, or "
            "postgresql+psycopg://USER@HOST:PORT/DB"
        )
    return text


def _safe(url: str) -> str:
    """The URL without its password (for messages)."""
    try:
        return sa.engine.make_url(url).render_as_string(hide_password=True)
    except Exception:  # noqa: BLE001 - a message helper
        return url


def sqlite_path(url: str) -> Path | None:
    u = sa.engine.make_url(url)
    if u.get_backend_name() != "sqlite" or not u.database or u.database == ":memory:":
        return None
    return Path(u.database)


def check_sqlite_file(path: Path) -> None:
    """Refuse a file that is not an SQLite database, or one cut short (header page count)."""
    if not path.exists():
        if not path.parent.is_dir():
            raise StoreError(f"database {str(path)!r}: folder {str(path.parent)!r} does not exist")
        return
    if not path.is_file():  # a folder, a device, a FIFO (open() would fail or block)
        kind = "a folder" if path.is_dir() else "not a regular file"
        raise StoreError(f"database {str(path)!r} is {kind} (expected an SQLite file)")
    size = path.stat().st_size
    if size == 0:
        return
    with open(path, "rb") as f:
        head = f.read(100)
    if len(head) < 100 or not head.startswith(b"SQLite format 3\x00"):
        raise StoreError(f"database {str(path)!r} is not an SQLite database (wrong header)")
    page_size = struct.unpack(">H", head[16:18])[0]
    page_size = 65536 if page_size == 1 else page_size
    n_pages, counter, valid_for = (struct.unpack(">I", head[o : o + 4])[0] for o in (28, 24, 92))
    wal = path.with_name(path.name + "-wal")
    quiet = not wal.exists() or wal.stat().st_size == 0  # no checkpoint can be extending it
    if quiet and n_pages and counter == valid_for and size < n_pages * page_size:
        raise StoreError(
            f"database {str(path)!r} is truncated ({size} bytes, its header says "
            f"{n_pages * page_size}): restore it from a copy"
        )


def make_engine(url: str) -> sa.Engine:
    """An engine with the store's connection settings (see the module docstring)."""
    backend = sa.engine.make_url(url).get_backend_name()
    if backend == "sqlite":
        eng = sa.create_engine(url, connect_args={"timeout": BUSY_TIMEOUT_S})

        @event.listens_for(eng, "connect")
        def _connect(dbapi_conn, _record):
            dbapi_conn.isolation_level = None  # the driver's own BEGIN off: we emit ours
            cur = dbapi_conn.cursor()
            cur.execute(f"PRAGMA busy_timeout = {int(BUSY_TIMEOUT_S * 1000)}")
            cur.execute("PRAGMA journal_mode = WAL")
            cur.execute("PRAGMA synchronous = FULL")
            cur.execute("PRAGMA foreign_keys = ON")
            cur.close()

        @event.listens_for(eng, "begin")
        def _begin(conn):
            write = conn.get_execution_options().get("upsetlab_write", False)
            conn.exec_driver_sql("BEGIN IMMEDIATE" if write else "BEGIN")

        return eng
    if backend == "postgresql":
        return sa.create_engine(url, pool_pre_ping=True, connect_args={"connect_timeout": 10})
    raise StoreError(f"database URL {_safe(url)!r}: backend {backend!r} is not supported")


def _retryable(exc: BaseException) -> bool:
    msg = str(getattr(exc, "orig", exc)).lower()
    return any(
        s in msg
        for s in ("database is locked", "busy", "deadlock", "could not serialize",
                  "duplicate key", "unique constraint", "foreign key")
    )  # fmt: skip


def with_retry(fn: Callable[[], T], attempts: int = 20) -> T:
    """Run ``fn`` (one transaction), again after a lock/serialization/uniqueness conflict."""
    for i in range(attempts):
        try:
            return fn()
        except (sa.exc.OperationalError, sa.exc.IntegrityError) as exc:
            if i == attempts - 1 or not _retryable(exc):
                raise
            time.sleep(min(2.0, 0.01 * 2**i) * (0.5 + random.random()))
    raise AssertionError("unreachable")


def translate(exc: BaseException, url: str) -> StoreError:
    """A one-line :class:`StoreError` for a driver error."""
    orig = getattr(exc, "orig", exc)
    msg = str(orig).strip().splitlines()[0] if str(orig).strip() else type(orig).__name__
    where = _safe(url)
    if isinstance(orig, sqlite3.DatabaseError) and (
        "not a database" in msg or "malformed" in msg or "disk image" in msg
    ):
        return StoreError(f"database {where}: damaged or not an SQLite database ({msg})")
    if "connection" in msg.lower() or "connect" in msg.lower():
        return StoreError(f"database {where}: cannot connect ({msg})")
    return StoreError(f"database {where}: {msg}")


# -- schema ------------------------------------------------------------------------------------
def _alembic_config(conn: sa.Connection):
    from alembic.config import Config

    cfg = Config()
    cfg.set_main_option("script_location", str(_MIGRATIONS))
    cfg.attributes["connection"] = conn
    return cfg


def known_revisions() -> list[str]:
    """Revisions this code knows, oldest first."""
    from alembic.script import ScriptDirectory

    script = ScriptDirectory(str(_MIGRATIONS))
    return [s.revision for s in reversed(list(script.walk_revisions()))]


def current_revision(conn: sa.Connection) -> tuple[str | None, bool]:
    """``(alembic revision or None, is_upsetlab)`` of the database on ``conn``."""
    names = set(sa.inspect(conn).get_table_names())
    if not names:
        return None, True
    if "upsetlab_meta" not in names or "alembic_version" not in names:
        return None, False
    app = conn.execute(
        sa.text("SELECT value FROM upsetlab_meta WHERE key = 'application'")
    ).scalar()
    if app != schema.APPLICATION:
        return None, False
    rev = conn.execute(sa.text("SELECT version_num FROM alembic_version")).scalar()
    return rev, True


def upgrade(conn: sa.Connection, target: str = "head") -> None:
    """Run the migrations up to ``target`` on ``conn`` (inside the caller's transaction)."""
    from alembic import command

    lock(conn)
    command.upgrade(_alembic_config(conn), target)


def lock(conn: sa.Connection) -> None:
    """One schema changer at a time across processes (SQLite: ``BEGIN IMMEDIATE`` already)."""
    if conn.dialect.name == "postgresql":
        conn.execute(sa.text("SELECT pg_advisory_xact_lock(739120451)"))


def version_of(rev: str | None) -> str:
    return str(schema.VERSIONS.get(rev or "", rev))


def check_schema(eng: sa.Engine, url: str, *, create: bool, upgrade_ok: bool) -> str:
    """Check (and if allowed initialise or upgrade) the schema; returns the revision."""
    # retried like every transaction: a first open's connection switches a new file to WAL,
    # which needs the file alone and fails at once ("database is locked", without the busy
    # wait) while another process holds it, as concurrent first opens do
    rev, ours = read(eng, current_revision)
    if not ours:
        raise StoreError(
            f"database {_safe(url)} is not an upsetlab store (it has other tables and no "
            "upsetlab_meta); give another --db"
        )
    if rev == schema.HEAD:
        return rev
    known = known_revisions()
    if rev is not None and rev not in known:
        raise StoreError(
            f"database {_safe(url)} has schema revision {rev!r}, newer than this upsetlab "
            f"knows (up to version {version_of(schema.HEAD)}): upgrade upsetlab to use it"
        )
    if rev is None and not create:
        raise StoreError(f"database {_safe(url)} is empty: run `upsetlab db init`")
    if rev is not None and not upgrade_ok:
        raise StoreError(
            f"database {_safe(url)} has schema version {version_of(rev)}, older than this "
            f"upsetlab's {version_of(schema.HEAD)}: run `upsetlab db upgrade` (back it up first)"
        )

    def run() -> str:
        with eng.connect().execution_options(upsetlab_write=True) as conn, conn.begin():
            lock(conn)
            again, ours2 = current_revision(conn)  # another process may have done it
            if not ours2:
                raise StoreError(f"database {_safe(url)} is not an upsetlab store")
            if again != schema.HEAD:
                upgrade(conn)
        return schema.HEAD

    return with_retry(run)


def retry_write(eng: sa.Engine, fn: Callable[[sa.Connection], T]) -> T:
    """``fn(conn)`` in one write transaction, retried on conflicts."""

    def run() -> T:
        with eng.connect().execution_options(upsetlab_write=True) as conn, conn.begin():
            return fn(conn)

    return with_retry(run)


def read(eng: sa.Engine, fn: Callable[[sa.Connection], T]) -> T:
    """``fn(conn)`` in one read transaction (a consistent snapshot)."""

    def run() -> T:
        with eng.connect() as conn, conn.begin():
            return fn(conn)

    return with_retry(run)


def dispose(eng: Any) -> None:
    eng.dispose()
