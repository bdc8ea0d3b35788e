"""Jobs: every long computation of this server, its progress, and cancel."""

from __future__ import annotations

from nicegui import ui

from upsetlab.ui.context import UiContext
from upsetlab.ui.registry import page
from upsetlab.ui.widgets import note, testid


@page("/jobs", "Jobs", order=90)
def build(ctx: UiContext) -> None:
    note("Each job runs in its own process; cancel terminates it.")
    table = testid(ui.table(columns=[
        {"name": "id", "label": "id", "field": "id"},
        {"name": "title", "label": "job", "field": "title"},
        {"name": "status", "label": "status", "field": "status"},
        {"name": "progress", "label": "progress", "field": "progress"},
        {"name": "message", "label": "message", "field": "message"},
        {"name": "elapsed", "label": "s", "field": "elapsed"},
    ], rows=[], row_key="id").classes("w-full"), "jobs-table")  # fmt: skip
    with ui.row():
        choice = ui.select([], label="running job").classes("w-48")
        testid(ui.button("Cancel", on_click=lambda: _cancel(ctx, choice.value)), "jobs-cancel")

    def refresh() -> None:
        jobs = ctx.jobs.jobs() if ctx.jobs is not None else []
        table.rows = [
            {**j.to_dict(), "progress": "" if j.progress is None else f"{100 * j.progress:.0f} %"}
            for j in jobs
        ]
        table.update()
        running = [j.id for j in jobs if not j.is_final]
        if choice.options != running:
            choice.set_options(running, value=choice.value if choice.value in running else None)

    refresh()
    ui.timer(0.5, refresh)


def _cancel(ctx: UiContext, job_id: str | None) -> None:
    job = ctx.jobs.get(job_id) if (ctx.jobs is not None and job_id) else None
    if job is not None and job.cancel():
        ui.notify(f"{job.id} cancelled")
