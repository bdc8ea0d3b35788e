"""Fixtures of the UI tests: one app server per session on a temporary store."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))  # server.py, ui_testjobs.py

pytest.importorskip("nicegui", reason="the UI needs NiceGUI: pip install '.[ui]'")

from server import start_app  # noqa: E402

#: Upload limit of the test server (bytes): small, so an oversized upload is cheap to make.
UPLOAD_LIMIT = 200_000


@pytest.fixture(scope="session")
def app_server(tmp_path_factory):
    """The app (with the test pages) on a free localhost port and a temporary store."""
    db = tmp_path_factory.mktemp("uistore") / "store.sqlite"
    srv = start_app(db, upload_limit=UPLOAD_LIMIT)
    srv.db = db
    yield srv
    srv.stop()
