"""Trim: any steady motion of a normal or impaired aircraft, Newton or IPOPT, saved on request."""

from __future__ import annotations

from nicegui import ui

from upsetlab.ui import figures
from upsetlab.ui.context import UiContext
from upsetlab.ui.forms import ImpairmentForm, MotionForm, failed, run_controls, table
from upsetlab.ui.registry import page
from upsetlab.ui.tasks.analysis import trim_job
from upsetlab.ui.widgets import job_panel, model_select, note, testid


@page("/trim", "Trim", order=30)
def build(ctx: UiContext) -> None:
    note(
        "A steady motion (level, climb or descent, coordinated turn, steady sideslip, or any "
        "regulated set) of a built-in or stored model; impairments are parameters of the "
        "model. Newton solves the square system (limits reported); IPOPT imposes the limits "
        "and minimises control effort or the deviation from the reference controls."
    )
    with ui.row().classes("items-end gap-2"):
        model = model_select(ctx, value=ctx.param("model", "gtm", kind="name"))
        method = testid(ui.select({"newton": "Newton (square)", "ipopt": "IPOPT (limits)"},
                                  value="newton", label="mode").props("dense outlined")
                        .classes("w-44"), "trim-method")  # fmt: skip
        objective = testid(
            ui.select(
                {"effort": "min effort", "deviation": "min deviation"},
                value="effort",
                label="IPOPT objective",
            )
            .props("dense outlined")
            .classes("w-40"),
            "trim-objective",
        )
    motion = MotionForm("trim-")
    imp = ImpairmentForm("trim-")
    save, run, jobbox, out = run_controls("trim", "Trim")

    def show(job) -> None:
        out.clear()
        with out:
            if failed(job, "trim"):
                return
            r = job.result
            t = r["trim"]
            testid(
                ui.label(figures.trim_summary(t)).classes(
                    "text-positive" if t["converged"] else "text-negative"
                ),
                "trim-summary",
            )
            for n in r.get("notes", []):
                note(n)
            if r.get("saved"):
                testid(ui.label(f"saved as {r['saved']}"), "trim-saved")
            table(figures.trim_rows(t, r.get("units")), name="trim-table")
            if r.get("modes"):
                ui.label("modes of the linearization").classes("text-subtitle1")
                table(figures.mode_rows(r["modes"]), name="trim-modes")

    def start() -> None:
        req = {"model": model.value, "method": method.value, "objective": objective.value,
               **motion.values(), **imp.values(), "save": bool(save.value)}  # fmt: skip
        out.clear()
        jobbox.clear()
        with jobbox:
            job = ctx.jobs.submit(trim_job, req, ctx.db_url, title=f"trim {model.value}")
            job_panel(job, show, testname="trim-job")

    run.on_click(start)
