"""Reliability: concurrent writers, a writer killed mid-save, damaged and foreign files,
schema versions."""

from __future__ import annotations

import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from store_same import assert_same
from store_writer import branch

from upsetlab.store import Store, StoreError

WRITER = Path(__file__).with_name("store_writer.py")
SRC = Path(__file__).resolve().parents[2] / "src"


def _env(**extra: str) -> dict[str, str]:
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", **extra)
    env["PYTHONPATH"] = os.pathsep.join([str(SRC), env.get("PYTHONPATH", "")])
    return env


def _integrity(url: str) -> None:
    if url.startswith("sqlite"):
        con = sqlite3.connect(url.split("///", 1)[1])
        assert con.execute("PRAGMA integrity_check").fetchall() == [("ok",)]
        con.close()


def test_four_processes_saving_200_each(db_url, tmp_path):
    go = tmp_path / "go"  # the database is empty: the four first opens race to initialise it
    procs = [subprocess.Popen([sys.executable, str(WRITER), db_url, str(k), "200"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                              env=_env(WRITER_GO=str(go)))
             for k in range(4)]  # fmt: skip
    time.sleep(0.5)
    go.write_text("go")  # all four start saving at the same moment
    outs = [p.communicate(timeout=600) for p in procs]
    for p, (_, err) in zip(procs, outs, strict=True):
        assert p.returncode == 0, err[-2000:]
    ids = {k: out.split() for k, (out, _) in enumerate(outs)}
    assert [len(v) for v in ids.values()] == [200] * 4
    with Store(db_url) as st:
        assert st.stats()["results"] == 800
        for k in range(4):
            recs = st.query(tag=f"p{k}")
            assert {r.id for r in recs} == set(ids[k])
            for rec in recs:  # every one loads back exactly as its writer made it
                assert_same(st.load(rec.id), branch(k, rec.inputs["i"]))
        assert st.check() == []
    _integrity(db_url)


def test_first_open_waits_for_a_process_holding_the_new_file(tmp_path):
    """A first open switches the new file to WAL, which needs the file alone and fails at
    once, without the busy wait, while another connection holds its write lock (as one of
    several processes opening the same new store does): the open retries instead of failing
    (it failed in 0.01 s before; measured now: opens 0.3 s after the other lets go)."""
    import threading

    path = tmp_path / "new.sqlite"
    other = sqlite3.connect(path, isolation_level=None, check_same_thread=False)
    other.execute("BEGIN IMMEDIATE")
    threading.Timer(0.5, lambda: other.execute("COMMIT")).start()
    t0 = time.monotonic()
    with Store(f"sqlite:///{path}") as st:
        assert st.stats()["results"] == 0
    assert time.monotonic() - t0 >= 0.5  # it did wait for the other connection
    other.close()
    _integrity(f"sqlite:///{path}")


def test_writer_killed_mid_save_leaves_nothing(db_url, tmp_path):
    marker = tmp_path / "in-transaction"
    p = subprocess.Popen([sys.executable, str(WRITER), db_url, "7", "5", "--hang-on-last",
                          str(12_000_000), str(marker)],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env=_env())  # fmt: skip
    t0 = time.monotonic()
    while not marker.exists():
        assert p.poll() is None, p.stderr.read()[-2000:]
        assert time.monotonic() - t0 < 300, "the writer never reached its large save"
        time.sleep(0.05)
    os.kill(p.pid, signal.SIGKILL)  # inside the transaction: blob and rows written, no commit
    out, _ = p.communicate()
    earlier = out.split()
    assert len(earlier) == 5 and p.returncode == -signal.SIGKILL
    with Store(db_url) as st:
        recs = st.query()
        assert sorted(r.id for r in recs) == sorted(earlier) and not st.query(tag="big")
        for rec in recs:
            assert_same(st.load(rec.id), branch(7, rec.inputs["i"]))
        s = st.stats()
        assert (
            s["blobs"] == 5 and s["blob_bytes"] < 1_000_000
        )  # the large blob (~30 MB of arrays) is not there
        assert st.gc() == {"blobs_removed": 0, "bytes_removed": 0}
        assert st.check() == []
    _integrity(db_url)


def test_writer_killed_at_a_random_moment(sqlite_url, tmp_path):
    """Kill a writer of large results at some point of its loop: all committed ones intact."""
    p = subprocess.Popen([sys.executable, str(WRITER), sqlite_url, "1", "1000", "--size",
                          "60000"], stdout=subprocess.PIPE, text=True, env=_env())  # fmt: skip
    first = p.stdout.readline()
    assert len(first.strip()) == 32
    p.stdout.readline()
    time.sleep(0.37)  # somewhere inside a later save (each writes ~1.5 MB of arrays)
    os.kill(p.pid, signal.SIGKILL)
    p.communicate()
    with Store(sqlite_url) as st:
        recs = st.query()
        assert len(recs) >= 2
        for rec in recs:
            assert_same(st.load(rec.id), branch(1, rec.inputs["i"], n=60_000))
        assert st.gc()["blobs_removed"] == 0 and st.stats()["blobs"] == len(recs)
    _integrity(sqlite_url)


# -- damaged, foreign and other-version databases ----------------------------------------------
def _one_line(exc: pytest.ExceptionInfo) -> str:
    msg = str(exc.value)
    assert "\n" not in msg and len(msg) < 400, msg
    return msg


def test_not_a_database(tmp_path):
    f = tmp_path / "notes.db"
    f.write_text("these are my notes, not a database\n" * 20)
    with pytest.raises(StoreError) as exc:
        Store(str(f))
    assert "not an SQLite database" in _one_line(exc)


def test_truncated_database(tmp_path):
    f = tmp_path / "cut.sqlite"
    with Store(str(f)) as st:
        for i in range(3):
            st.save(branch(0, i, n=20_000))
    data = f.read_bytes()
    assert len(data) > 100_000 and not Path(str(f) + "-wal").exists()  # checkpointed on close
    f.write_bytes(data[: len(data) // 2])
    with pytest.raises(StoreError) as exc:
        Store(str(f))
    assert "truncated" in _one_line(exc)
    f.write_bytes(data[:60])  # shorter than the header
    with pytest.raises(StoreError) as exc:
        Store(str(f))
    assert "not an SQLite database" in _one_line(exc)


def test_foreign_database(tmp_path):
    f = tmp_path / "other.sqlite"
    con = sqlite3.connect(f)
    con.execute("CREATE TABLE invoices (id INTEGER PRIMARY KEY, amount REAL)")
    con.commit()
    con.close()
    with pytest.raises(StoreError) as exc:
        Store(str(f))
    assert "not an upsetlab store" in _one_line(exc)


def test_newer_schema(db_url):
    import sqlalchemy as sa

    Store(db_url).close()
    eng = sa.create_engine(db_url)
    with eng.begin() as conn:
        conn.execute(sa.text("UPDATE alembic_version SET version_num = '0099'"))
    eng.dispose()
    with pytest.raises(StoreError) as exc:
        Store(db_url)
    msg = _one_line(exc)
    assert "newer than this upsetlab" in msg and "'0099'" in msg


def test_cli_error_is_one_line(tmp_path, capsys):
    from upsetlab.cli import main

    f = tmp_path / "junk.db"
    f.write_bytes(np.random.default_rng(0).bytes(5000))
    with pytest.raises(SystemExit) as exc:
        main(["db", "list", "--db", str(f)])
    err = capsys.readouterr().err
    assert exc.value.code == 2 and err.count("\n") == 1 and "not an SQLite database" in err
