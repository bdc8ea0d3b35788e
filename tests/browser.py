"""A real headless Chromium (Debian's package) driven by Playwright, for tests of pages.

No browser is downloaded: Playwright launches ``/usr/bin/chromium`` (or ``$UPSETLAB_CHROMIUM``).
Without it the tests skip with the reason, and fail instead under
``UPSETLAB_REQUIRE_BROWSER=1`` (set by ``.ci/run``, which installs the package).
"""

from __future__ import annotations

import os
import shutil
from contextlib import contextmanager

import pytest

#: Flags for a closed network: no background connections, no sandbox as root, no GPU.
CHROMIUM_ARGS = [
    "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
]  # fmt: skip


def chromium_path() -> str | None:
    path = os.environ.get("UPSETLAB_CHROMIUM") or shutil.which("chromium")
    return path if path and os.path.exists(path) else None


def _missing(reason: str):
    if os.environ.get("UPSETLAB_REQUIRE_BROWSER") == "1":
        pytest.fail(f"{reason} (UPSETLAB_REQUIRE_BROWSER=1)")
    pytest.skip(reason)


_SHARED: dict = {}


def shared_chromium():
    """The one headless Chromium of this test process (Playwright's sync API allows one running
    instance per thread); started on first use, closed by :func:`close_shared` at the end of
    the session. Skips (or fails) when Playwright or Chromium is missing."""
    if "browser" in _SHARED:
        return _SHARED["browser"]
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        _missing("playwright is not installed (pip install '.[test]')")
    exe = chromium_path()
    if exe is None:
        _missing("no Chromium: install the Debian package 'chromium' (apt-get install chromium)")
    pw = sync_playwright().start()
    try:
        browser = pw.chromium.launch(executable_path=exe, args=CHROMIUM_ARGS)
    except Exception:
        pw.stop()
        raise
    _SHARED.update(pw=pw, browser=browser)
    return browser


def close_shared() -> None:
    """Close the shared Chromium and Playwright (called once at the end of the session)."""
    browser, pw = _SHARED.pop("browser", None), _SHARED.pop("pw", None)
    if browser is not None:
        browser.close()
    if pw is not None:
        pw.stop()


@contextmanager
def browser_page(width: int = 1000, height: int = 700):
    """A fresh Playwright page (own context) in the shared headless Chromium; skips (or fails)
    when either is missing."""
    context = shared_chromium().new_context(viewport={"width": width, "height": height},
                                            accept_downloads=True)  # fmt: skip
    try:
        yield context.new_page()
    finally:
        context.close()


def artifact_dir(tmp_path) -> str:
    """Where screenshots go: ``$UPSETLAB_TEST_ARTIFACTS`` (kept by CI) or the test's tmp dir."""
    d = os.environ.get("UPSETLAB_TEST_ARTIFACTS")
    if d:
        os.makedirs(d, exist_ok=True)
        return d
    return str(tmp_path)
