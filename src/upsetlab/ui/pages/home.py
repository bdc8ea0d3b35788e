"""Home: what the app does, where the store is, links to every page."""

from __future__ import annotations

from nicegui import ui

from upsetlab.ui.context import UiContext
from upsetlab.ui.registry import page, pages
from upsetlab.ui.widgets import testid


@page("/", "Home", order=0)
def build(ctx: UiContext) -> None:
    ui.label("upsetlab").classes("text-h4")
    ui.label("Nonlinear modeling and analysis of normal and impaired aircraft: define a model "
             "step by step, trim it, continue its equilibria, map its envelope, design a "
             "control law, run scenarios, and browse every stored result.")  # fmt: skip
    st = ctx.store()
    stats = st.stats()
    testid(ui.label(f"store: {st.url} - {stats.get('models', 0)} model versions, "
                    f"{stats.get('results', 0)} results"), "store-info")  # fmt: skip
    with ui.column().classes("gap-1"):
        for p in pages():
            if p.nav and p.path != "/":
                ui.link(p.title, p.path)
