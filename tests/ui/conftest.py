"""Fixtures of the UI tests: one app server per session on a temporary store."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))  # server.py, ui_testjobs.py

pytest.importorskip("nicegui", reason="the UI needs NiceGUI: pip install '.[ui]'")

from server import UPLOAD_LIMIT, start_app  # noqa: E402


@pytest.fixture(scope="session")
def chromium():
    """The shared headless Chromium (tests/browser.py; a new context per test)."""
    import browser as b

    return b.shared_chromium()


@pytest.fixture
def new_page(chromium):
    """``with new_page(width, height) as page:`` a fresh page (own cookies) in the shared
    browser; closed at the end."""
    from contextlib import contextmanager

    @contextmanager
    def make(width: int = 1000, height: int = 700):
        context = chromium.new_context(viewport={"width": width, "height": height},
                                       accept_downloads=True)  # fmt: skip
        try:
            yield context.new_page()
        finally:
            context.close()

    return make


@pytest.fixture(scope="session")
def app_server(tmp_path_factory):
    """The app (with the test pages) on a free localhost port and a temporary store."""
    db = tmp_path_factory.mktemp("uistore") / "store.sqlite"
    srv = start_app(db, upload_limit=UPLOAD_LIMIT)
    srv.db = db
    yield srv
    srv.stop()
