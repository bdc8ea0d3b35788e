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
def chromium():
    """One headless Chromium for the whole UI test session (a new context per test)."""
    import browser as b

    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        b._missing("playwright is not installed (pip install '.[test]')")
    exe = b.chromium_path()
    if exe is None:
        b._missing("no Chromium: install the Debian package 'chromium' (apt-get install chromium)")
    with sync_playwright() as pw:
        br = pw.chromium.launch(executable_path=exe, args=b.CHROMIUM_ARGS)
        yield br
        br.close()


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
