"""Models: the built-in and stored models; one model's spec shown and downloadable."""

from __future__ import annotations

from nicegui import ui

from upsetlab.ui.context import UiContext
from upsetlab.ui.registry import page
from upsetlab.ui.widgets import download_button, note, testid

#: Lines of a spec's YAML shown on the page (the download has all).
SHOWN_LINES = 400


@page("/models", "Models", order=10)
def build(ctx: UiContext) -> None:
    name = ctx.param("model", kind="name")
    rows = [{"name": m.name, "source": m.source, "version": m.version or "",
             "description": m.description} for m in ctx.models()]  # fmt: skip
    table = ui.table(columns=[
        {"name": "name", "label": "model", "field": "name", "sortable": True},
        {"name": "source", "label": "source", "field": "source", "sortable": True},
        {"name": "version", "label": "version", "field": "version"},
        {"name": "description", "label": "description", "field": "description"},
    ], rows=rows, row_key="name", selection="single").classes("w-full")  # fmt: skip
    testid(table, "models-table")
    table.on("rowClick", lambda e: ui.navigate.to(f"/models?model={e.args[1]['name']}"))
    note("Click a model to see its definition; the wizard starts a new one or edits a copy.")
    if name is None:
        return
    spec = ctx.resolve_spec(name)
    from upsetlab.store.api import spec_hash

    key = ("yaml", spec_hash(spec))
    text = ctx._shared.get(key)
    if text is None:  # (a large spec takes about a second to write)
        for k in [k for k in ctx._shared if isinstance(k, tuple) and k[0] == "yaml"][16:]:
            del ctx._shared[k]
        text = ctx._shared[key] = spec.to_yaml(f"{name} (from the upsetlab store or catalog)")
    with ui.row().classes("items-center"):
        testid(ui.label(f"{name}: {len(spec.effectors)} effectors, {len(spec.engines)} engines"),
               "model-summary")  # fmt: skip
        download_button(
            "Download YAML",
            lambda: (text.encode(), f"{name}.yaml", "application/yaml"),
            testname="model-yaml",
        )
        ui.link("Edit a copy in the wizard", f"/wizard?from={name}")
    lines = text.splitlines()
    shown = "\n".join(lines[:SHOWN_LINES])
    if len(lines) > SHOWN_LINES:
        shown += f"\n# ... {len(lines) - SHOWN_LINES} more lines: download the YAML for all"
    testid(ui.label(shown).classes("w-full whitespace-pre font-mono text-caption q-pa-sm "
                                   "bg-grey-2"), "model-spec")  # fmt: skip
