"""The app's framework: page registry, job runner (process, progress, cancel), the server stays
responsive while a job runs, and cancel stops the job's process."""

from __future__ import annotations

import os
import time

import pytest
import ui_testjobs
from server import goto

from browser import artifact_dir
from upsetlab.errors import InputError
from upsetlab.ui import registry
from upsetlab.ui.jobs import JobRunner


def _alive(pid: int) -> bool:
    """The process exists and is not a zombie."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split(")")[-1].split()[0] != "Z"
    except FileNotFoundError:
        return False


def _wait(cond, timeout: float = 30.0) -> bool:
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if cond():
            return True
        time.sleep(0.05)
    return False


# -- registry ------------------------------------------------------------------------------------
def test_registry_orders_and_refuses_bad_or_taken_paths():
    @registry.page("/zz-probe", "Probe", order=5)
    def build_a(ctx):
        pass

    try:
        assert registry.get("/zz-probe").title == "Probe"
        orders = [p.order for p in registry.pages()]
        assert orders == sorted(orders)
        with pytest.raises(InputError, match="already registered"):
            registry.page("/zz-probe", "Other")(lambda ctx: None)
        for bad in ("zz", "/../x", "/a b", "/A", ""):
            with pytest.raises(InputError, match="page path"):
                registry.page(bad, "x")
    finally:
        registry.unregister("/zz-probe")


# -- job runner (no server) ----------------------------------------------------------------------
@pytest.fixture(scope="module")
def runner():
    r = JobRunner(max_workers=1, preload=())
    yield r
    r.shutdown()


def test_job_result_progress_and_failure(runner):
    ok = runner.submit(ui_testjobs.add, 2.5, 4.0, title="add")
    bad = runner.submit(ui_testjobs.fail, "too fast")  # queued behind `ok` (one worker)
    assert bad.status == "queued"
    assert ok.wait(60) and bad.wait(60)
    assert (ok.status, ok.result, ok.progress) == ("done", 6.5, 1.0)
    assert bad.status == "failed" and bad.error == "speed: too fast"  # the error's own line
    assert "InputError" in bad.traceback


def test_cancel_terminates_the_process_and_skips_queued_jobs(runner):
    long = runner.submit(ui_testjobs.busy, 120.0)
    queued = runner.submit(ui_testjobs.add, 1.0, 1.0)
    assert _wait(lambda: long.pid is not None and long.progress > 0)  # running, reporting
    pid = long.pid
    assert _alive(pid)
    assert queued.cancel() and queued.status == "cancelled" and queued.pid is None
    assert long.cancel()
    assert long.wait(30) and long.status == "cancelled"
    assert _wait(lambda: not _alive(pid), 10)  # the process is gone, not just forgotten
    assert not long.cancel()  # already final


# -- the server ----------------------------------------------------------------------------------
def test_pages_of_the_registry_are_served_with_navigation(app_server):
    status, body, _ = app_server.get("/")
    assert status == 200
    for path in ("/models", "/jobs"):
        status, page_html, _ = app_server.get(path)
        assert status == 200
        assert f"nav-{path[1:]}" in page_html  # the header lists the registry's pages


def test_responsive_while_a_job_runs_and_cancel_stops_it(app_server, tmp_path, new_page):
    """A CPU-bound job (pure-Python loop, 120 s) runs in its process; meanwhile other requests
    are answered at once. Bound: 1 s per request (the issue's figure; measured 10-60 ms here,
    while a job run on the event loop would hold each request for the job's whole 120 s)."""
    shots = artifact_dir(tmp_path)
    with new_page() as page:
        goto(page, app_server.url + "test-long-job")
        page.get_by_test_id("start").click()
        page.get_by_text("busy loop: running").wait_for(timeout=30000)
        pid = int(page.get_by_test_id("job-pid").inner_text().split()[1])
        assert _alive(pid)
        times = []
        for _ in range(5):
            t0 = time.perf_counter()
            status, body, _ = app_server.get("/jobs", timeout=30)
            times.append(time.perf_counter() - t0)
            assert status == 200
        assert "busy loop" in body and f'"pid":{pid}' in body.replace(" ", "")  # listed
        print(f"\n/jobs while the job runs: {', '.join(f'{1000 * t:.0f}' for t in times)} ms")
        assert max(times) < 1.0
        # the page itself keeps updating: the progress text changes while the job runs
        text0 = page.get_by_test_id("job-status").inner_text()
        assert _wait(lambda: page.get_by_test_id("job-status").inner_text() != text0, 10)
        page.screenshot(path=os.path.join(shots, "ui_long_job.png"))
        page.get_by_test_id("job-cancel").click()
        page.get_by_text("busy loop: cancelled").wait_for(timeout=30000)
        assert _wait(lambda: not _alive(pid), 10)


def test_plugin_pages_join_the_registry_and_a_bad_one_is_one_warning(monkeypatch):
    from dataclasses import dataclass

    from upsetlab import plugins
    from upsetlab.errors import UpsetlabWarning
    from upsetlab.ui import app

    @dataclass(frozen=True)
    class P:
        name: str
        title: str
        build: object
        distribution: str = "test"

    calls = []
    pages = [P("Wind_Tunnel", "Wind tunnel", lambda: calls.append("no-arg")),
             P("ctxpage", "With context", lambda ctx: calls.append(ctx)),
             P("../x", "Bad", lambda: None)]  # fmt: skip
    monkeypatch.setattr(plugins, "ui_page_plugins", lambda: pages, raising=False)
    try:
        with pytest.warns(UpsetlabWarning, match=r"plug-in \.\./x failed to load: page path"):
            names = app._plugin_pages()
        assert names == ["plugin:Wind_Tunnel", "plugin:ctxpage"]
        tunnel, ctxp = registry.get("/plugins/wind_tunnel"), registry.get("/plugins/ctxpage")
        assert (tunnel.title, ctxp.title) == ("Wind tunnel", "With context")
        tunnel.build("CTX")
        ctxp.build("CTX")
        assert calls == ["no-arg", "CTX"]  # build() with no argument, or build(ctx)
    finally:
        for path in ("/plugins/wind_tunnel", "/plugins/ctxpage"):
            registry.unregister(path)
