"""Continuation: trims continued in one parameter, the bifurcation diagram and its special
points (folds with the Theorem 2.3 diagnosis, Hopf points with their criticality, limits)."""

from __future__ import annotations

from nicegui import ui

from upsetlab.ui import figures
from upsetlab.ui.context import UiContext
from upsetlab.ui.forms import ImpairmentForm, MotionForm, failed, field, run_controls, table
from upsetlab.ui.registry import page
from upsetlab.ui.tasks.analysis import CONTINUATION_METHODS, continuation_job, parameter_choices
from upsetlab.ui.widgets import job_panel, model_select, note, plot, testid

DEFAULT_VARIABLES = ("alpha", "elevator", "thrust")


@page("/continuation", "Continuation", order=40)
def build(ctx: UiContext) -> None:
    note(
        "Trims of a steady motion continued in a set point, a physical parameter (weight, "
        "cg, altitude), the position of a stuck effector or a damage fraction. Stable trims "
        "solid, unstable dashed, beyond an effector limit faint over a shaded band; hover a "
        "special point for its diagnosis."
    )
    with ui.row().classes("items-end gap-2"):
        model = model_select(ctx, value=ctx.param("model", "gtm", kind="name"),
                             on_change=lambda _: refresh_choices())  # fmt: skip
        group = testid(ui.select([], label="parameter kind", on_change=lambda _: refresh_names())
                       .props("dense outlined").classes("w-44"), "cont-group")  # fmt: skip
        param = testid(ui.select([], label="parameter").props("dense outlined").classes("w-52"),
                       "cont-parameter")  # fmt: skip
        lo = field("from", "100", name="cont-from", hint="start of the branch (trimmed here)")
        hi = field("to", "80", name="cont-to")
        method = testid(
            ui.select(list(CONTINUATION_METHODS), value="arclength", label="method")
            .props("dense outlined")
            .classes("w-36"),
            "cont-method",
        )
        steps = field("max steps", "400", name="cont-steps", width="w-24")
    motion = MotionForm("cont-")
    imp = ImpairmentForm("cont-")
    save, run, jobbox, out = run_controls("cont", "Continue")
    choices: dict[str, list[str]] = {}

    def refresh_choices() -> None:
        try:
            spec = ctx.resolve_spec(model.value)
        except Exception as exc:  # noqa: BLE001 - shown as one line
            ui.notify(f"error: {exc}", type="negative")
            return
        choices.clear()
        choices.update({k: v for k, v in parameter_choices(spec).items() if v})
        group.set_options(list(choices), value="set point")
        refresh_names()

    def refresh_names() -> None:
        names = choices.get(group.value or "", [])
        param.set_options(names, value=names[0] if names else None)

    refresh_choices()

    def show(job) -> None:
        out.clear()
        with out:
            if failed(job, "cont"):
                return
            r = job.result
            br = r["branch"]
            testid(ui.label(f"{len(br['points'])} points; {br['stop_reason']}"), "cont-summary")
            for n in r.get("notes", []) + br.get("warnings", []):
                note(n)
            if r.get("saved"):
                testid(ui.label(f"saved as {r['saved']}"), "cont-saved")
            known = figures.branch_variables(br)
            chosen = [v for v in DEFAULT_VARIABLES if v in known] or known[:2]
            pick = testid(
                ui.select(known, value=chosen, multiple=True, label="variables")
                .props("dense outlined use-chips")
                .classes("w-full"),
                "cont-variables",
            )
            holder = ui.column().classes("w-full")

            def draw() -> None:
                holder.clear()
                with holder:
                    fig = figures.branch_figure(br, pick.value or chosen, units=r.get("units"))
                    plot(fig, testname="cont-plot")

            pick.on_value_change(lambda _: draw())
            draw()
            ui.label("special points").classes("text-subtitle1")
            rows = figures.special_point_rows(br)
            table(
                rows,
                name="cont-special-points",
                columns=["kind", "mu", "label", "stable", "located", "diagnosis"],
            )

    def start() -> None:
        req = {"model": model.value, "parameter": param.value, "from": lo.value, "to": hi.value,
               "method": method.value, "max_steps": steps.value, **motion.values(),
               **imp.values(), "save": bool(save.value)}  # fmt: skip
        out.clear()
        jobbox.clear()
        with jobbox:
            job = ctx.jobs.submit(
                continuation_job,
                req,
                ctx.db_url,
                title=f"continuation of {model.value} in {param.value}",
            )
            job_panel(job, show, testname="cont-job")

    run.on_click(start)
