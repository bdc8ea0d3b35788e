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


@contextmanager
def browser_page(width: int = 1000, height: int = 700):
    """A Playwright page in headless Chromium; skips (or fails) when either is missing."""
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        _missing("playwright is not installed (pip install '.[test]')")
    exe = chromium_path()
    if exe is None:
        _missing("no Chromium: install the Debian package 'chromium' (apt-get install chromium)")
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=exe, args=CHROMIUM_ARGS)
        try:
            page = browser.new_page(viewport={"width": width, "height": height})
            yield page
        finally:
            browser.close()


def artifact_dir(tmp_path) -> str:
    """Where screenshots go: ``$UPSETLAB_TEST_ARTIFACTS`` (kept by CI) or the test's tmp dir."""
    d = os.environ.get("UPSETLAB_TEST_ARTIFACTS")
    if d:
        os.makedirs(d, exist_ok=True)
        return d
    return str(tmp_path)
