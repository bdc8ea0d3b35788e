"""A page for the UI tests: starts a long CPU-bound job and shows it (registered by the app
through ``extra_pages``, like a plug-in's page)."""

from __future__ import annotations

from nicegui import ui
from ui_testjobs import busy

from upsetlab.ui.registry import page
from upsetlab.ui.widgets import job_panel, testid


@page("/test-long-job", "Long job (test)", order=999, nav=False)
def build(ctx) -> None:
    holder = ui.column()

    def start() -> None:
        job = ctx.jobs.submit(busy, 120.0, title="busy loop")
        with holder:
            testid(ui.label(f"pid {job.pid}"), "job-pid")
            job_panel(job)

    testid(ui.button("Start", on_click=start), "start")
