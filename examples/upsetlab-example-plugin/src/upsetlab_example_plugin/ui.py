"""An example UI page: the component kinds of the shipped models (``upsetlab.ui_pages``).

A UI-page plug-in is an object with ``title`` and ``build()``; the web app lists it (from
:func:`upsetlab.plugins.ui_page_plugins`) and calls ``build()`` inside the page it serves.
NiceGUI is imported only when the page is built.
"""

from __future__ import annotations


def kinds_table() -> list[dict[str, str]]:
    """Rows ``model, coefficient, kinds`` for the shipped models (what the page shows)."""
    from upsetlab.catalog import load_spec

    rows = []
    for name in ("gtm", "f16"):
        spec = load_spec(name)
        for coef, comps in spec.aerodynamics.coefficients.items():
            rows.append({"model": name, "coefficient": coef,
                         "kinds": ", ".join(c.kind for c in comps) or "-"})  # fmt: skip
    return rows


class KindsPage:
    title = "Component kinds (example plug-in)"

    @staticmethod
    def build() -> None:
        from nicegui import ui

        ui.label("Aerodynamic component kinds of the shipped models").classes("text-h6")
        rows = kinds_table()
        cols = [{"name": k, "label": k, "field": k} for k in ("model", "coefficient", "kinds")]
        ui.table(columns=cols, rows=rows, row_key="coefficient")


page = KindsPage()
