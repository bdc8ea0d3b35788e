"""Results browser over the store: filter by model, kind and tag; open one; compare two;
download as JSON, CSV, MATLAB .mat or PNG (made in memory).

``/results?id=ID`` opens a result (a unique prefix of at least 4 hex digits);
``/results?id=A&compare=B`` compares two.
"""

from __future__ import annotations

import base64
from typing import Any

from nicegui import run, ui

from upsetlab.errors import UpsetlabError
from upsetlab.results import to_json
from upsetlab.ui import export
from upsetlab.ui.context import UiContext
from upsetlab.ui.registry import page
from upsetlab.ui.widgets import download_button, note, testid

ANY = "(any)"


def _rows(records: list[Any]) -> list[dict[str, Any]]:
    return [{"id": r.id, "short": r.id[:10], "kind": r.kind, "model": r.model_name or "",
             "created": r.created_at.strftime("%Y-%m-%d %H:%M:%S"), "tags": ", ".join(r.tags),
             "label": r.label} for r in records]  # fmt: skip


@page("/results", "Results", order=80)
async def build(ctx: UiContext) -> None:
    rid = ctx.param("id", kind="result")
    other = ctx.param("compare", kind="result")
    st = ctx.store()
    if rid and other:
        await _compare(ctx, rid, other)
        return
    if rid:
        await _open(ctx, rid)
        return
    everything = st.query(limit=5000)
    models = sorted({r.model_name for r in everything if r.model_name})
    kinds = sorted({r.kind for r in everything})
    with ui.row().classes("items-center"):
        model = testid(ui.select([ANY, *models], value=ctx.param("model", kind="name") or ANY,
                                 label="model").classes("w-56"), "filter-model")  # fmt: skip
        kind = testid(ui.select([ANY, *kinds], value=ANY, label="kind").classes("w-48"),
                      "filter-kind")  # fmt: skip
        tag = testid(ui.input("tag").classes("w-40"), "filter-tag")
        count = testid(ui.label(""), "results-count")
    table = testid(ui.table(columns=[
        {"name": "short", "label": "id", "field": "short"},
        {"name": "kind", "label": "kind", "field": "kind", "sortable": True},
        {"name": "model", "label": "model", "field": "model", "sortable": True},
        {"name": "created", "label": "created (UTC)", "field": "created", "sortable": True},
        {"name": "tags", "label": "tags", "field": "tags"},
        {"name": "label", "label": "label", "field": "label"},
    ], rows=[], row_key="id", selection="multiple", pagination=25).classes("w-full"),
        "results-table")  # fmt: skip

    def refresh() -> None:
        try:
            recs = st.query(kind=None if kind.value == ANY else kind.value,
                            model=None if model.value == ANY else model.value,
                            tag=(tag.value or "").strip() or None, limit=1000)  # fmt: skip
        except UpsetlabError as exc:
            ui.notify(f"error: {exc}", type="negative")
            return
        rows = _rows(recs)
        if rows != table.rows:  # (re-rendering the rows would swallow a click in progress)
            table.rows = rows
            table.selected = []
            table.update()
        count.text = f"{len(recs)} result(s)"

    for el in (model, kind):
        el.on_value_change(refresh)
    tag.on("keydown.enter", refresh)
    refresh()
    table.on("rowClick", lambda e: ui.navigate.to(f"/results?id={e.args[1]['id']}"))

    def open_selected() -> None:
        sel = [r["id"] for r in table.selected]
        if len(sel) == 1:
            ui.navigate.to(f"/results?id={sel[0]}")
        elif len(sel) == 2:
            ui.navigate.to(f"/results?id={sel[0]}&compare={sel[1]}")
        else:
            ui.notify("select one result to open or two to compare")

    with ui.row():
        testid(ui.button("Filter", on_click=refresh).props("outline"), "results-filter")
        testid(ui.button("Open / compare selected", on_click=open_selected), "results-open")
    note("Click a row to open it; select two to compare them.")


async def _load(ctx: UiContext, rid: str) -> tuple[Any, Any]:
    st = ctx.store()
    record = st.record(rid)
    obj = await run.io_bound(st.load, record.id)
    return record, obj


def _downloads(record: Any, obj: Any) -> None:
    base = f"{record.kind}_{record.id[:10]}"
    with ui.row():
        download_button("JSON", lambda: (export.to_json_bytes(obj, record), f"{base}.json",
                                         "application/json"), testname="dl-json")  # fmt: skip
        download_button("CSV", lambda: (export.to_csv_bytes(obj), f"{base}.csv", "text/csv"),
                        testname="dl-csv")  # fmt: skip
        download_button(
            ".mat",
            lambda: (export.to_mat_bytes(obj), f"{base}.mat", "application/x-matlab-data"),
            testname="dl-mat",
        )
        download_button("PNG", lambda: (export.to_png_bytes(obj, record), f"{base}.png",
                                        "image/png"), testname="dl-png")  # fmt: skip


async def _open(ctx: UiContext, rid: str) -> None:
    record, obj = await _load(ctx, rid)
    ui.link("back to the list", "/results")
    testid(ui.label(f"{record.kind} {record.id}").classes("text-h6"), "result-title")
    with ui.row().classes("w-full no-wrap items-start gap-6"):
        with ui.column().classes("w-1/3"):
            ui.label("provenance").classes("text-subtitle1")
            meta = record.to_dict()
            testid(ui.code(to_json(meta, indent=1), language="json").classes("w-full"),
                   "result-record")  # fmt: skip
        with ui.column().classes("w-2/3"):
            _downloads(record, obj)
            png = await run.io_bound(export.to_png_bytes, obj, record)
            testid(ui.image("data:image/png;base64," + base64.b64encode(png).decode())
                   .classes("w-full"), "result-figure")  # fmt: skip
    ui.label("content").classes("text-subtitle1")
    text = to_json(export.result_data(obj), indent=1)
    if len(text) > 60_000:
        text = text[:60_000] + f"\n... ({len(text)} characters; download the JSON for all)"
    testid(ui.code(text, language="json").classes("w-full"), "result-data")


async def _compare(ctx: UiContext, a: str, b: str) -> None:
    ra, oa = await _load(ctx, a)
    rb, ob = await _load(ctx, b)
    ui.link("back to the list", "/results")
    testid(ui.label(f"A: {ra.kind} {ra.id[:10]} ({ra.model_name})  |  "
                    f"B: {rb.kind} {rb.id[:10]} ({rb.model_name})").classes("text-h6"),
           "compare-title")  # fmt: skip
    rows = export.compare((ra, oa), (rb, ob))
    ndiff = sum(not r["same"] for r in rows)
    testid(ui.label(f"{ndiff} of {len(rows)} values differ"), "compare-count")
    show_all = ui.switch("show equal values too", value=False)
    table = testid(ui.table(columns=[
        {"name": "name", "label": "value", "field": "name"},
        {"name": "a", "label": "A", "field": "a"},
        {"name": "b", "label": "B", "field": "b"},
        {"name": "difference", "label": "B - A", "field": "difference"},
    ], rows=[r for r in rows if not r["same"]], row_key="name", pagination=50)
        .classes("w-full"), "compare-table")  # fmt: skip
    show_all.on_value_change(lambda e: (setattr(table, "rows", rows if e.value else
                                                [r for r in rows if not r["same"]]),
                                        table.update()))  # fmt: skip
    with ui.row():
        ui.link("open A", f"/results?id={ra.id}")
        ui.link("open B", f"/results?id={rb.id}")
