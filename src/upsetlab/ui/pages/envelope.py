"""Maneuverability envelopes: the usable region in a plane of two set points, its boundaries
(folds, actuator limits, stability) traced by continuation and checked against a grid."""

from __future__ import annotations

from nicegui import ui

from upsetlab.ui import figures
from upsetlab.ui.context import UiContext
from upsetlab.ui.forms import ImpairmentForm, failed, field, run_controls, table
from upsetlab.ui.registry import page
from upsetlab.ui.tasks.analysis import envelope_job
from upsetlab.ui.widgets import job_panel, model_select, note, plot, testid

AXES = ["V", "gamma", "psi_dot", "beta", "phi"]


@page("/envelope", "Envelope", order=50)
def build(ctx: UiContext) -> None:
    note(
        "Where trims exist on the primary equilibrium surface, lie within the effector "
        "limits and are stabilizable (or open-loop stable): the boundary curves by "
        "continuation, compared with a grid sweep at its far nodes."
    )
    with ui.row().classes("items-end gap-2"):
        model = model_select(ctx, value=ctx.param("model", "gtm", kind="name"))
        x = testid(ui.select(AXES, value="V", label="x").props("dense outlined").classes("w-28"),
                   "env-x")  # fmt: skip
        x_from = field("x from", "60", name="env-x-from", width="w-24")
        x_to = field("x to", "110", name="env-x-to", width="w-24")
        y = testid(ui.select(AXES, value="gamma", label="y").props("dense outlined")
                   .classes("w-28"), "env-y")  # fmt: skip
        y_from = field("y from", "-0.2", name="env-y-from", width="w-24")
        y_to = field("y to", "0.2", name="env-y-to", width="w-24")
        nx = field("nx", "11", name="env-nx", width="w-16")
        ny = field("ny", "9", name="env-ny", width="w-16")
        alt = field("altitude (ft)", "0", name="env-altitude", width="w-28")
        stab = testid(ui.select(["stabilizable", "open-loop", "ignore"], value="stabilizable",
                                label="stability").props("dense outlined").classes("w-36"),
                      "env-stability")  # fmt: skip
        method = testid(
            ui.select(["both", "grid", "continuation"], value="both", label="method")
            .props("dense outlined")
            .classes("w-32"),
            "env-method",
        )
    imp = ImpairmentForm("env-")
    save, run, jobbox, out = run_controls("env", "Compute envelope")

    def show(job) -> None:
        out.clear()
        with out:
            if failed(job, "env"):
                return
            env = job.result["envelope"]
            testid(ui.label(env["message"]), "env-summary")
            if job.result.get("saved"):
                testid(ui.label(f"saved as {job.result['saved']}"), "env-saved")
            plot(figures.envelope_figure(env), testname="env-plot")
            table(figures.envelope_rows(env), name="env-boundaries")

    def start() -> None:
        req = {"model": model.value, "x": x.value, "y": y.value, "x_from": x_from.value,
               "x_to": x_to.value, "y_from": y_from.value, "y_to": y_to.value, "nx": nx.value,
               "ny": ny.value, "altitude": alt.value, "stability": stab.value,
               "method": method.value, **imp.values(), "save": bool(save.value)}  # fmt: skip
        out.clear()
        jobbox.clear()
        with jobbox:
            job = ctx.jobs.submit(envelope_job, req, ctx.db_url, title=f"envelope {model.value}")
            job_panel(job, show, testname="env-job")

    run.on_click(start)
