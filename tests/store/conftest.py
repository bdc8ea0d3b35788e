"""Fixtures of the store tests: a fresh database per test on SQLite and on PostgreSQL.

PostgreSQL: the server named by ``UPSETLAB_TEST_POSTGRES_URL`` (``.ci/postgres.sh`` starts
one). Without it, or when it cannot be reached, the PostgreSQL tests skip with the reason,
unless ``UPSETLAB_REQUIRE_POSTGRES`` is set: then they fail.
"""

from __future__ import annotations

import os

import pytest

PG_ENV = "UPSETLAB_TEST_POSTGRES_URL"


def _pg_unavailable(reason: str):
    if os.environ.get("UPSETLAB_REQUIRE_POSTGRES"):
        pytest.fail(f"PostgreSQL required (UPSETLAB_REQUIRE_POSTGRES is set) but {reason}")
    pytest.skip(reason)


def postgres_url() -> str:
    """A clean PostgreSQL database for one test (every table dropped), or skip/fail."""
    url = os.environ.get(PG_ENV)
    if not url:
        _pg_unavailable(f"no PostgreSQL server: {PG_ENV} is not set (.ci/postgres.sh sets it)")
    import sqlalchemy as sa

    try:
        eng = sa.create_engine(url, connect_args={"connect_timeout": 5})
        with eng.begin() as conn:
            conn.exec_driver_sql("DROP SCHEMA public CASCADE")
            conn.exec_driver_sql("CREATE SCHEMA public")
        eng.dispose()
    except sa.exc.OperationalError as exc:
        _pg_unavailable(
            f"PostgreSQL at {PG_ENV} is not reachable ({str(exc.orig).strip().splitlines()[0]})"
        )
    return url


@pytest.fixture(params=["sqlite", "postgresql"])
def db_url(request, tmp_path) -> str:
    """URL of an empty database of each backend."""
    if request.param == "sqlite":
        return f"sqlite:///{tmp_path / 'store.sqlite'}"
    return postgres_url()


@pytest.fixture
def sqlite_url(tmp_path) -> str:
    return f"sqlite:///{tmp_path / 'store.sqlite'}"


@pytest.fixture(autouse=True)
def _no_user_store(monkeypatch, tmp_path):
    """Never touch the user's own store: the default database is a file in tmp_path."""
    monkeypatch.setenv("UPSETLAB_DB", str(tmp_path / "default.sqlite"))
