"""Shared page pieces (NiceGUI): errors, model choice, job progress, downloads, plots.

Pages use these so that every page shows errors, jobs and files the same way (and the browser
tests find them by the same ``data-testid`` attributes).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from nicegui import ui

from upsetlab.ui.jobs import Job

if TYPE_CHECKING:
    from upsetlab.ui.context import UiContext


def testid(element: Any, name: str) -> Any:
    """Give ``element`` the attribute ``data-testid=name`` (for tests; returns the element)."""
    element.props(f'data-testid="{name}"')
    return element


def error_box(message: str, *, testname: str = "error") -> ui.label:
    """One line of error text (red), as every page shows a refused input."""
    return testid(ui.label(f"error: {message}").classes("text-negative"), testname)


def note(message: str) -> ui.label:
    """A grey explanatory line."""
    return ui.label(message).classes("text-caption text-grey-8")


def model_select(
    ctx: UiContext,
    *,
    label: str = "model",
    value: str | None = None,
    on_change: Callable | None = None,
    testname: str = "model",
) -> ui.select:
    """A choice among the built-in and stored models (names only: never a path)."""
    choices = {m.name: f"{m.name} ({m.source})" for m in ctx.models()}
    if value not in choices:
        value = next(iter(choices), None)
    sel = ui.select(choices, label=label, value=value, on_change=on_change).classes("w-64")
    return testid(sel, testname)


def job_panel(job: Job, on_done: Callable[[Job], Any] | None = None, *,
              testname: str = "job") -> ui.column:  # fmt: skip
    """Progress bar, status line and a cancel button for ``job``; ``on_done(job)`` is called once
    when it ends (any final status), inside the panel, so it may add elements there."""
    with ui.column().classes("w-full gap-1") as panel:
        testid(panel, testname)
        bar = ui.linear_progress(value=0.0, show_value=False).classes("w-96")
        status = testid(ui.label(f"{job.title}: {job.status}"), f"{testname}-status")
        cancel = testid(ui.button("Cancel", on_click=lambda: job.cancel()).props("flat dense"),
                        f"{testname}-cancel")  # fmt: skip

    called = False

    def refresh() -> None:
        nonlocal called
        bar.value = job.progress if job.progress is not None else 0.0
        text = f"{job.title}: {job.status}"
        if job.message:
            text += f" - {job.message}"
        if job.status == "running":
            text += f" ({job.elapsed:.1f} s)"
        status.text = text
        if job.is_final and not called:
            called = True
            timer.deactivate()
            cancel.set_visibility(False)
            if job.status == "failed":
                status.classes("text-negative")
            if on_done is not None:
                with panel:
                    on_done(job)

    timer = ui.timer(0.25, refresh)
    return panel


def download_button(label: str, make: Callable[[], tuple[bytes, str, str]], *,
                    testname: str | None = None) -> ui.button:  # fmt: skip
    """A button that downloads ``make() -> (bytes, filename, media_type)`` (made on click,
    in memory: no file is written on the server)."""

    def click() -> None:
        try:
            data, filename, media = make()
        except Exception as exc:  # noqa: BLE001 - shown to the user as one line
            ui.notify(f"error: {exc}", type="negative")
            return
        ui.download.content(data, filename, media)

    btn = ui.button(label, on_click=click).props("outline dense")
    return testid(btn, testname) if testname else btn


def plot(fig: Any, *, testname: str = "plot") -> Any:
    """A plotly figure, full width."""
    return testid(ui.plotly(fig).classes("w-full"), testname)


__all__ = ["download_button", "error_box", "job_panel", "model_select", "note", "plot", "testid"]
