"""Scenario runs: an example or uploaded scenario file (read as data), run as a job; the time
histories with the events, the recovery metrics, and the 3D view played back with its slider."""

from __future__ import annotations

from nicegui import ui

from upsetlab.ui import figures
from upsetlab.ui.context import UiContext
from upsetlab.ui.forms import failed, field, run_controls, table
from upsetlab.ui.registry import page
from upsetlab.ui.tasks.analysis import MAX_SCENARIO_BYTES, example_scenarios, scenario_job
from upsetlab.ui.widgets import job_panel, note, plot, testid
from upsetlab.viz.timehistory import DEFAULT


def viewer(html_text: str, *, height: int = 560):
    """The self-contained 3D page of :mod:`upsetlab.viz.trajectory3d` in a sandboxed frame
    (scripts only: no access to this page, no network)."""
    frame = ui.element("iframe").classes("w-full").style(f"height: {height}px; border: 0")
    frame._props["srcdoc"] = html_text
    frame._props["sandbox"] = "allow-scripts"
    frame._props["title"] = "3D view"
    return testid(frame, "scn-viewer")


@page("/scenario", "Scenario", order=60)
def build(ctx: UiContext) -> None:
    note(
        "A scenario file (upsetlab.scenario/1: aircraft, initial trim and upset, timeline of "
        "failures and pilot inputs, end, metrics), from the examples or uploaded; the text is "
        "read as data and may be edited before the run. Models are named (built-in or "
        "stored), never paths."
    )
    examples = example_scenarios()
    limit = min(ctx.upload_limit, MAX_SCENARIO_BYTES)
    with ui.row().classes("items-end gap-2"):
        pick = testid(ui.select(list(examples), label="example", value=next(iter(examples), None),
                                on_change=lambda e: load_example(e.value))
                      .props("dense outlined").classes("w-64"), "scn-example")  # fmt: skip
        upload = testid(ui.upload(label=f"upload a scenario (YAML/JSON, <= {limit // 1024} kB)",
                                  max_file_size=limit, auto_upload=True,
                                  on_upload=lambda e: take(e),
                                  on_rejected=lambda: ui.notify(
                                      f"refused: a scenario file is at most {limit} bytes",
                                      type="negative")).props("dense accept=.yaml,.yml,.json")
                        .classes("w-80"), "scn-upload")  # fmt: skip
        duration = field(
            "duration override (s)",
            "",
            name="scn-duration",
            width="w-40",
            hint="shorten or lengthen the run (end.duration)",
        )
    text = testid(
        ui.textarea("scenario", value=examples.get(pick.value or "", ""))
        .props("outlined autogrow")
        .classes("w-full font-mono"),
        "scn-text",
    )
    save, run, jobbox, out = run_controls("scn", "Run")

    def load_example(name) -> None:
        if name in examples:
            text.value = examples[name]

    async def take(e) -> None:
        data = await e.file.read()
        if len(data) > limit:
            ui.notify(f"refused: {len(data)} bytes is more than {limit}", type="negative")
            return
        try:
            text.value = data.decode("utf-8")
        except UnicodeDecodeError as exc:
            ui.notify(f"refused: the file is not UTF-8 text ({exc.reason} at byte {exc.start})",
                      type="negative")  # fmt: skip
            return
        pick.value = None
        upload.reset()

    def show(job) -> None:
        out.clear()
        with out:
            if failed(job, "scn"):
                return
            r = job.result
            run_data = r["run"]
            testid(
                ui.label(
                    f"{run_data['name']}: {run_data['message']} "
                    f"({'passed' if run_data['success'] else 'failed'})"
                ),
                "scn-summary",
            )
            for w in run_data.get("warnings", []):
                note(w)
            if r.get("saved"):
                testid(ui.label(f"saved as {r['saved']}"), "scn-saved")
            ui.label("time histories").classes("text-subtitle1")
            chans = sorted(run_data["channels"])
            pick_ch = testid(
                ui.select(chans, multiple=True, label="channels",
                          value=[c for c in DEFAULT if c in chans])
                .props("dense outlined use-chips").classes("w-full"),
                "scn-channels",
            )  # fmt: skip
            holder = ui.column().classes("w-full")

            def draw() -> None:
                holder.clear()
                with holder:
                    fig = figures.time_history_figure(
                        run_data, pick_ch.value or None, limits=r["limits"], units=r["units"]
                    )
                    plot(fig, testname="scn-plot")

            pick_ch.on_value_change(lambda _: draw())
            draw()
            ui.label("3D view (drag to orbit, wheel to zoom, the slider plays the run back)") \
                .classes("text-subtitle1")  # fmt: skip
            viewer(r["view"])
            with testid(ui.expansion("events and recovery metrics").classes("w-full"),
                        "scn-details"):  # fmt: skip
                table([{"t": e["t"], "event": figures.event_text(e)}
                       for e in run_data["events"]], name="scn-events")  # fmt: skip
                table(figures.metrics_rows(run_data), name="scn-metrics")

    def start() -> None:
        req = {"text": text.value, "name": pick.value or "uploaded scenario",
               "duration": duration.value, "save": bool(save.value)}  # fmt: skip
        out.clear()
        jobbox.clear()
        with jobbox:
            job = ctx.jobs.submit(scenario_job, req, ctx.db_url, title=f"scenario {req['name']}")
            job_panel(job, show, testname="scn-job")

    run.on_click(start)
