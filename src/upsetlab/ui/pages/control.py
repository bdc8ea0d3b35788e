"""Control design: a gain-scheduled regulator for the normal or impaired aircraft (LQ with
integral action or NDI), its schedule, margins, refused points with their diagnosis, and the
closed loop continued in the scheduling variable."""

from __future__ import annotations

from nicegui import ui

from upsetlab.ui import figures
from upsetlab.ui.context import UiContext
from upsetlab.ui.forms import ImpairmentForm, MotionForm, failed, field, run_controls, table
from upsetlab.ui.registry import page
from upsetlab.ui.tasks.analysis import control_job
from upsetlab.ui.widgets import (
    download_button,
    job_panel,
    model_select,
    note,
    plot,
    testid,
)


@page("/control", "Control design", order=55)
def build(ctx: UiContext) -> None:
    note(
        "The post-failure regulator of the paper: the working effectors hold the regulated "
        "variables (as many of each). Schedule points beyond a fold of the trim family, "
        "beyond the limits or where Theorem 2.2 fails are refused with the reason."
    )
    with ui.row().classes("items-end gap-2"):
        model = model_select(ctx, value=ctx.param("model", "gtm", kind="name"))
        names = field(
            "regulated",
            "V,gamma,psi_dot",
            name="ctl-regulate",
            width="w-48",
            hint="names among the motion's set points (default: all of them)",
        )
        schedule = field(
            "schedule",
            "V=90:110:5",
            name="ctl-schedule",
            width="w-40",
            hint="NAME=LOW:HIGH:N, a set point or a parameter (aileron.position)",
        )
        method = testid(ui.select({"lqi": "LQ + integral", "ndi": "NDI"}, value="lqi",
                                  label="law").props("dense outlined").classes("w-36"),
                        "ctl-method")  # fmt: skip
        cl_from = field(
            "closed loop from",
            "",
            name="ctl-cl-from",
            width="w-32",
            hint="continue the closed loop from here (optional)",
        )
        cl_to = field("to", "", name="ctl-cl-to", width="w-24")
    motion = MotionForm("ctl-")
    imp = ImpairmentForm("ctl-", opened=True)
    save, run, jobbox, out = run_controls("ctl", "Design")

    def show(job) -> None:
        out.clear()
        with out:
            if failed(job, "ctl"):
                return
            r = job.result
            reg = r["regulator"]
            testid(
                ui.label(
                    f"{reg['message']}: {len(reg['points'])} design points kept, "
                    f"{len(reg['excluded'])} refused"
                ),
                "ctl-summary",
            )
            for w in reg.get("warnings", []):
                note(w)
            if r.get("saved"):
                testid(ui.label(f"saved as {r['saved']}"), "ctl-saved")
            download_button("Download regulator (YAML)", lambda: (_yaml(reg), "regulator.yaml",
                                                                  "application/yaml"),
                            testname="ctl-download")  # fmt: skip
            plot(figures.schedule_figure(reg, r.get("margins")), testname="ctl-plot")
            table(figures.regulator_rows(reg, r.get("margins")), name="ctl-points")
            if r.get("closed_loop"):
                ui.label("closed loop").classes("text-subtitle1")
                plot(figures.closed_loop_figure(r["closed_loop"]), testname="ctl-cl-plot")

    def start() -> None:
        req = {"model": model.value, "regulate_names": names.value, "schedule": schedule.value,
               "method": method.value, "cl_from": cl_from.value, "cl_to": cl_to.value,
               **motion.values(), **imp.values(), "save": bool(save.value)}  # fmt: skip
        out.clear()
        jobbox.clear()
        with jobbox:
            job = ctx.jobs.submit(control_job, req, ctx.db_url, title=f"regulator {model.value}")
            job_panel(job, show, testname="ctl-job")

    run.on_click(start)


def _yaml(reg: dict) -> bytes:
    from upsetlab.model.inputs import dump_yaml

    return dump_yaml(reg).encode()
