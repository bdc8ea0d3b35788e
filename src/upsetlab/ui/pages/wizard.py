"""The model wizard: a new aircraft model step by step, as the paper's front end does.

General information; mass, inertia and cg (with the spec's physical checks); geometry;
effectors (add and remove control inputs, limits, rates); engines; aerodynamics, for each
coefficient entered as a polynomial, built from generated candidate terms of chosen variables
and orders, or identified by MOF from an uploaded CSV (the PSE curve drawn, the terms listed
with their errors); review with every validation error at its field; save to the store,
download as YAML. ``/wizard?from=NAME`` starts from a copy of a built-in or stored model.
"""

from __future__ import annotations

import math
from typing import Any

import plotly.graph_objects as go
from nicegui import events, ui

from upsetlab.errors import UpsetlabError
from upsetlab.ui.context import UiContext
from upsetlab.ui.draft import STEPS, FieldError, ModelDraft, parse_terms
from upsetlab.ui.registry import page
from upsetlab.ui.tasks.ident import METHODS, identify, parse_csv
from upsetlab.ui.widgets import download_button, error_box, job_panel, note, plot, testid

STEP_TITLES = {"general": "General", "mass": "Mass and inertia", "geometry": "Geometry",
               "effectors": "Effectors", "engines": "Engines",
               "aerodynamics": "Aerodynamics", "review": "Review and save"}  # fmt: skip

UNIT_TEXT = {
    "US": {"mass": "slug", "inertia": "slug ft^2", "length": "ft", "area": "ft^2",
           "force": "lbf"},
    "SI": {"mass": "kg", "inertia": "kg m^2", "length": "m", "area": "m^2", "force": "N"},
}  # fmt: skip


class Wizard:
    """One visit's wizard: the draft, its field elements, the identification state."""

    def __init__(self, ctx: UiContext, draft: ModelDraft) -> None:
        self.ctx = ctx
        self.draft = draft
        self.fields: dict[str, Any] = {}  # spec path -> input element
        self.groups: dict[str, Any] = {}  # spec path of a group -> its error label
        self.table = None  # the uploaded data (DataFrame)
        self.mof = None  # the last identification result
        self.coefficient = "CX"

    # -- fields -------------------------------------------------------------------------------
    def _bind(self, element: Any, path: str, convert=None) -> Any:
        element.value = self.draft.get(path)

        def changed(e: Any) -> None:
            value = e.value
            if convert is not None:
                value = convert(value)
            self.draft.set(path, value)
            if getattr(element, "error", None):
                element.error = None

        element.on_value_change(changed)
        self.fields[path] = element
        testid(element, f"f-{path}")
        return element

    def text(self, label: str, path: str, **kw: Any) -> Any:
        return self._bind(ui.input(label, **kw).classes("w-64"), path, _text_or_none(path))

    def number(self, label: str, path: str, *, optional: bool = False, width: str = "w-36") -> Any:
        el = ui.number(label).classes(width)
        return self._bind(el, path, (lambda v: None if v is None else float(v)))

    def choice(self, label: str, path: str, options: Any, width: str = "w-40") -> Any:
        return self._bind(ui.select(options, label=label).classes(width), path)

    def vec3(self, label: str, path: str, unit: str) -> None:
        with ui.row().classes("items-center gap-2"):
            ui.label(f"{label} ({unit})").classes("w-48")
            for i, axis in enumerate("xyz"):
                self.number(axis, f"{path}[{i}]", width="w-28")

    def group_error(self, path: str) -> None:
        self.groups[path] = testid(ui.label("").classes("text-negative"), f"g-{path}")

    def units(self) -> dict[str, str]:
        u = self.draft.get("units") or {}
        table = UNIT_TEXT.get(u.get("system", "US"), UNIT_TEXT["US"])
        return {**table, "angle": u.get("angles", "rad")}

    # -- errors -------------------------------------------------------------------------------
    def show_errors(self, errors: list[FieldError]) -> None:
        """Each error at its field (or its group's line); previous errors cleared."""
        for el in self.fields.values():
            if hasattr(el, "error"):
                el.error = None
        for lab in self.groups.values():
            lab.text = ""
        for err in errors:
            target = self._target(err.path, err.message)
            if target is None:
                continue
            if target in self.groups.values():
                target.text = (target.text + " " if target.text else "") + err.message
            elif hasattr(target, "error"):
                target.error = err.message

    def _target(self, path: str, message: str = "") -> Any:
        if path in self.groups:
            return self.groups[path]
        if path in self.fields:
            return self.fields[path]
        if "limits" in message and f"{path}.min" in self.fields:  # min >= max: at min
            return self.fields[f"{path}.min"]
        for p, el in self.fields.items():  # a part's check: its first field
            if p.startswith(path + ".") or p.startswith(path + "["):
                return el
        return None


def _text_or_none(path: str):
    required = path in ("name",)

    def convert(v: Any) -> Any:
        v = "" if v is None else str(v)
        return v if (v or required) else None

    return convert


@page("/wizard", "Model wizard", order=20)
def build(ctx: UiContext) -> None:
    source = ctx.param("from", kind="name")
    if source:
        draft = ModelDraft.from_spec(ctx.resolve_spec(source), name=f"{source}_copy")
        note(f"Editing a copy of {source} (values in internal units: US, rad).")
    else:
        draft = ModelDraft()
    wiz = Wizard(ctx, draft)
    with ui.stepper().props("vertical header-nav").classes("w-full") as stepper:
        testid(stepper, "wizard")
        for step in STEPS:
            with ui.step(step, title=STEP_TITLES[step]):
                with testid(ui.column().classes("w-full gap-2"), f"step-{step}"):
                    STEP_BUILDERS[step](wiz)
                with ui.stepper_navigation():
                    if step != "review":
                        testid(ui.button("Next", on_click=lambda s=step: _next(wiz, stepper, s)),
                               f"next-{step}")  # fmt: skip
                    if step != "general":
                        ui.button("Back", on_click=stepper.previous).props("flat")


def _next(wiz: Wizard, stepper: Any, step: str) -> None:
    errors = wiz.draft.errors(step)
    wiz.show_errors(errors)
    if errors:
        ui.notify(f"{len(errors)} error(s) on this step: see the marked fields", type="warning")
        return
    stepper.next()


# -- steps ---------------------------------------------------------------------------------------
def _step_general(wiz: Wizard) -> None:
    wiz.text("model name", "name")
    wiz._bind(ui.textarea("description").classes("w-full"), "description", _text_or_none("d"))
    wiz.text("provenance", "provenance")
    with ui.row():
        wiz.choice("unit system", "units.system", {"US": "US (ft, slug, lbf)",
                                                   "SI": "SI (m, kg, N)"})  # fmt: skip
        wiz.choice("angles", "units.angles", {"deg": "degrees", "rad": "radians"})
    note("Every number of the model is entered in these units; the spec declares them and "
         "upsetlab converts once, on load. Data for identification must use them too.")  # fmt: skip
    with ui.row().classes("items-center"):
        names = [m.name for m in wiz.ctx.models()]
        start = ui.select(names, label="or start from a copy of").classes("w-64")
        ui.button("Copy", on_click=lambda: start.value and ui.navigate.to(
            f"/wizard?from={start.value}")).props("flat")  # fmt: skip


def _step_mass(wiz: Wizard) -> None:
    u = wiz.units()
    wiz.number(f"mass ({u['mass']})", "mass.mass")
    ui.label(f"inertia about the cg, body axes ({u['inertia']})")
    with ui.row():
        for n in ("Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"):
            wiz.number(n, f"mass.inertia.{n}", width="w-28")
    wiz.group_error("mass.inertia")
    note("Checked: the tensor is positive definite and its principal moments satisfy the "
         "triangle inequality (A + B >= C), as for any rigid body.")  # fmt: skip
    wiz.vec3("cg position", "mass.cg", u["length"])
    wiz.group_error("mass")


def _step_geometry(wiz: Wizard) -> None:
    u = wiz.units()
    with ui.row():
        wiz.number(f"wing area S ({u['area']})", "geometry.S")
        wiz.number(f"span b ({u['length']})", "geometry.b")
        wiz.number(f"chord cbar ({u['length']})", "geometry.cbar")
    wiz.vec3("moment reference", "geometry.moment_reference", u["length"])
    wiz.number(f"MAC leading edge x ({u['length']}, optional)", "geometry.mac_leading_edge_x",
               width="w-72")  # fmt: skip
    wiz.group_error("geometry")


def _step_effectors(wiz: Wizard) -> None:
    note("Control inputs: surfaces (angle), throttles (none, 0..1) or direct thrust (force). "
         "Their names are the inputs the aerodynamics and the engines refer to.")  # fmt: skip

    @ui.refreshable
    def rows() -> None:
        wiz.fields = {p: e for p, e in wiz.fields.items() if not p.startswith("effectors[")}
        u = wiz.units()
        for i, eff in enumerate(wiz.draft.data.get("effectors", [])):
            unit = {"angle": u["angle"], "none": "-", "force": u["force"]}.get(eff.get("unit"), "")
            with testid(ui.row().classes("items-center gap-2"), f"effector-{i}"):
                wiz.text("name", f"effectors[{i}].name").classes("w-32")
                wiz.choice(
                    "unit",
                    f"effectors[{i}].unit",
                    {"angle": "angle", "none": "none", "force": "force"},
                    width="w-28",
                )
                wiz.number(f"min ({unit})", f"effectors[{i}].min", width="w-28")
                wiz.number(f"max ({unit})", f"effectors[{i}].max", width="w-28")
                wiz.number(f"rate limit ({unit}/s)", f"effectors[{i}].rate_limit", width="w-36")
                wiz.number("time constant (s)", f"effectors[{i}].time_constant", width="w-36")
                testid(ui.button(icon="delete", on_click=lambda i=i: (
                    wiz.draft.remove_effector(i), rows.refresh())).props("flat dense"),
                    f"remove-effector-{i}")  # fmt: skip
        wiz.group_error("effectors")

    rows()
    testid(ui.button("Add effector", on_click=lambda: (wiz.draft.add_effector(), rows.refresh()))
           .props("outline"), "add-effector")  # fmt: skip


def _step_engines(wiz: Wizard) -> None:
    note("Engines with direct thrust (thrust = fraction x a force effector); engines with a "
         "thrust table come with a copied model and are kept as they are.")  # fmt: skip

    @ui.refreshable
    def rows() -> None:
        wiz.fields = {p: e for p, e in wiz.fields.items() if not p.startswith("engines[")}
        u = wiz.units()
        controls = [str(e.get("name")) for e in wiz.draft.data.get("effectors", [])]
        for i, eng in enumerate(wiz.draft.data.get("engines", [])):
            with testid(ui.column().classes("gap-1"), f"engine-{i}"):
                with ui.row().classes("items-center gap-2"):
                    wiz.text("name", f"engines[{i}].name").classes("w-32")
                    if eng.get("thrust", {}).get("kind") == "direct":
                        wiz.choice("thrust control", f"engines[{i}].thrust.control", controls)
                        wiz.number("fraction", f"engines[{i}].thrust.fraction", width="w-28")
                    else:
                        ui.label(f"thrust table on {eng.get('thrust', {}).get('control')!r} "
                                 "(kept as loaded)")  # fmt: skip
                    wiz.number(f"rotor ang. momentum ({u['inertia']}/s)",
                               f"engines[{i}].angular_momentum", width="w-48")  # fmt: skip
                    ui.button(
                        icon="delete",
                        on_click=lambda i=i: (wiz.draft.remove_engine(i), rows.refresh()),
                    ).props("flat dense")
                wiz.vec3("position", f"engines[{i}].position", u["length"])
                wiz.vec3("orientation (rad)", f"engines[{i}].orientation", "rad")
        wiz.group_error("engines")

    rows()
    ui.button("Add engine", on_click=lambda: (wiz.draft.add_engine(), rows.refresh())).props(
        "outline"
    )


def _step_aerodynamics(wiz: Wizard) -> None:
    from upsetlab.model.spec import COEFFICIENTS

    with ui.row().classes("items-center"):
        axes = wiz.choice("axes of the force coefficients", "aerodynamics.axes",
                          {"body": "body (CX CY CZ)", "stability": "stability (CD CY CL)",
                           "wind": "wind (CD CC CL)"}, width="w-64")  # fmt: skip
        coef = testid(ui.select(list(COEFFICIENTS[axes.value or "body"]), value="CX",
                                label="coefficient").classes("w-32"), "coefficient")  # fmt: skip

    def axes_changed() -> None:
        names = list(COEFFICIENTS[axes.value or "body"])
        coef.set_options(names, value=coef.value if coef.value in names else names[0])

    axes.on_value_change(axes_changed)

    @ui.refreshable
    def components() -> None:
        comps = wiz.draft.components(wiz.coefficient)
        if not comps:
            ui.label(f"{wiz.coefficient}: no component yet (the coefficient is zero)")
        for j, c in enumerate(comps):
            with ui.row().classes("items-center"):
                n = len(c.get("terms", [])) if c.get("kind") == "polynomial" else ""
                testid(ui.label(f"{wiz.coefficient}[{j}]: {c.get('kind')} {c.get('name', '')} "
                                f"{n} terms"), f"component-{wiz.coefficient}-{j}")  # fmt: skip
                ui.button(icon="delete", on_click=lambda j=j: (
                    wiz.draft.remove_component(wiz.coefficient, j), components.refresh())
                ).props("flat dense")  # fmt: skip
        wiz.group_error("aerodynamics")

    def coef_changed() -> None:
        wiz.coefficient = coef.value
        components.refresh()
        auto_target()

    coef.on_value_change(coef_changed)
    components()

    with ui.tabs().classes("w-full") as tabs:
        t_poly = ui.tab("Polynomial")
        t_gen = ui.tab("Generate terms")
        t_data = testid(ui.tab("Identify from data"), "tab-identify")
    with ui.tab_panels(tabs, value=t_poly).classes("w-full"):
        with ui.tab_panel(t_poly):
            poly_name = ui.input("component name", value="").classes("w-64")
            poly = testid(ui.textarea("terms, one a line: coefficient [name^k*name...]",
                                      placeholder="0.02\n-3.1 alpha\n0.5 alpha^2*elevator")
                          .classes("w-full").props("rows=8"), "poly-text")  # fmt: skip
            poly_err = ui.label("").classes("text-negative")

            def add_poly() -> None:
                poly_err.text = ""
                try:
                    terms = parse_terms(poly.value or "", f"{wiz.coefficient} polynomial")
                except UpsetlabError as exc:
                    poly_err.text = str(exc)
                    return
                comp = {"kind": "polynomial", "terms": terms}
                if poly_name.value:
                    comp["name"] = poly_name.value
                wiz.draft.add_component(wiz.coefficient, comp)
                components.refresh()
                ui.notify(f"{len(terms)} terms added to {wiz.coefficient}")

            testid(ui.button("Add to coefficient", on_click=add_poly), "poly-add")
        with ui.tab_panel(t_gen):
            _generate_panel(wiz, poly, tabs, t_poly)
        with ui.tab_panel(t_data):
            auto_target = _identify_panel(wiz, components)


def _generate_panel(wiz: Wizard, poly: Any, tabs: Any, t_poly: Any) -> None:
    from upsetlab.ident.mof import candidate_terms, format_term

    note("Generates every term of the power series in the chosen variables up to the orders "
         "given (the constant first); pick the terms of the model, then enter their "
         "coefficients.")  # fmt: skip
    with ui.row().classes("items-center"):
        variables = ui.select(wiz.draft.input_names(), multiple=True, value=["alpha"],
                              label="variables").classes("w-96")  # fmt: skip
        order = ui.number("max exponent", value=2, min=0, max=12, precision=0).classes("w-32")
        total = ui.number("max total order", value=None, min=0, precision=0).classes("w-36")
    table = ui.table(
        columns=[{"name": "term", "label": "term", "field": "term"}],
        rows=[],
        row_key="term",
        selection="multiple",
        pagination=15,
    ).classes("w-96")
    testid(table, "gen-table")
    err = ui.label("").classes("text-negative")

    def generate() -> None:
        err.text = ""
        try:
            terms = candidate_terms(
                list(variables.value or []),
                int(order.value or 0),
                None if total.value is None else int(total.value),
            )
        except (UpsetlabError, ValueError, TypeError) as exc:
            err.text = str(exc)
            return
        table.rows = [{"term": format_term(t)} for t in terms]
        table.selected = []
        table.update()

    def use() -> None:
        picked = [r["term"] for r in table.selected]
        if not picked:
            err.text = "pick at least one term"
            return
        lines = [f"0.0 {t}" if t != "1" else "0.0" for t in picked]
        poly.value = ((poly.value or "").rstrip("\n") + "\n" if poly.value else "") + "\n".join(
            lines
        )
        tabs.set_value(t_poly)
        ui.notify(f"{len(picked)} terms copied to the polynomial: enter their coefficients")

    with ui.row():
        ui.button("Generate", on_click=generate)
        ui.button("Use the picked terms", on_click=use).props("outline")


def _identify_panel(wiz: Wizard, components: Any):
    limit = wiz.ctx.upload_limit
    note(f"Upload a CSV (header row; at most {limit // 1024} KiB): one column per input (alpha, "
         "beta, p_hat, ..., effector names; angles in the units of the first step) and the "
         "measured coefficient. It is read as numbers only.")  # fmt: skip
    upload_slot = ui.row()
    info = testid(ui.label(""), "csv-info")
    upload_err = testid(ui.label("").classes("text-negative"), "upload-error")
    with ui.row().classes("items-center"):
        target = testid(ui.select([], label="measured column").classes("w-48"), "mof-target")
        inputs = testid(ui.select([], multiple=True, label="inputs").classes("w-96"),
                        "mof-inputs")  # fmt: skip
    with ui.row().classes("items-center"):
        order = testid(ui.number("max exponent", value=3, min=0, max=12, precision=0)
                       .classes("w-32"), "mof-order")  # fmt: skip
        total = ui.number("max total order", value=None, min=0, precision=0).classes("w-36")
        method = ui.select(list(METHODS), value=METHODS[0], label="method").classes("w-40")
    out = ui.column().classes("w-full")

    def auto_target() -> None:
        cols = list(wiz.table.columns) if wiz.table is not None else []
        if wiz.coefficient in cols:
            target.value = wiz.coefficient
        known = set(wiz.draft.input_names())
        inputs.set_options(
            [c for c in cols if c in known],
            value=[c for c in cols if c in known and c != target.value],
        )

    async def uploaded(e: events.UploadEventArguments) -> None:
        upload_err.text = ""
        if e.file.size() > limit:
            upload_err.text = f"refused: {e.file.name} is larger than the limit of {limit} bytes"
            return
        try:
            wiz.table = parse_csv(await e.file.read(), limit, what=f"upload {e.file.name!r}")
        except UpsetlabError as exc:
            upload_err.text = str(exc)
            return
        cols = list(wiz.table.columns)
        info.text = f"{e.file.name}: {len(wiz.table)} rows, columns {', '.join(cols)}"
        target.set_options(cols, value=cols[-1])
        auto_target()

    def rejected() -> None:
        upload_err.text = f"refused: the file is larger than the limit of {limit} bytes"

    with upload_slot:
        testid(ui.upload(label="CSV data", auto_upload=True, max_file_size=limit,
                         on_upload=uploaded, on_rejected=rejected)
               .props('accept=".csv,text/csv"').classes("w-96"), "csv-upload")  # fmt: skip

    def run() -> None:
        out.clear()
        if wiz.table is None:
            with out:
                error_box("upload a CSV first")
            return
        cols = list(inputs.value or [])
        try:
            max_order = int(order.value if order.value is not None else 3)
            tot = None if total.value is None else int(total.value)
        except (TypeError, ValueError):
            with out:
                error_box("max exponent: expected an integer")
            return
        job = wiz.ctx.jobs.submit(identify, wiz.table, target.value, cols, max_order, tot,
                                  method.value, title=f"MOF {target.value}")  # fmt: skip
        with out:
            job_panel(job, on_done=lambda j: _show_mof(wiz, j, components), testname="mof-job")

    testid(ui.button("Identify", on_click=run), "mof-run")
    return auto_target


def _show_mof(wiz: Wizard, job: Any, components: Any) -> None:
    if job.status != "done":
        if job.status == "failed":
            error_box(job.error or "failed", testname="mof-error")
        return
    res = wiz.mof = job.result
    d = res.to_dict()
    testid(ui.label(f"{d['message']}; R^2 = {d['r2']:.6g}; rms error {d['rms_error']:.3g}; "
                    f"{d['n_points']} points"), "mof-summary")  # fmt: skip
    pse, mse = d["pse_curve"], d["mse_curve"]
    k = list(range(1, len(pse) + 1))
    fig = go.Figure()
    fig.add_scatter(x=k, y=pse, mode="lines+markers", name="PSE")
    fig.add_scatter(x=k, y=mse, mode="lines", name="MSE", line={"dash": "dot"})
    if res.n_functions:
        fig.add_scatter(
            x=[res.n_functions],
            y=[pse[res.n_functions - 1]],
            mode="markers",
            marker={"size": 14, "symbol": "star"},
            name="selected (PSE min)",
        )
    fig.update_layout(xaxis_title="orthogonal functions", yaxis_title="error", yaxis_type="log"
                      if min(v for v in pse + mse if v == v) > 0 else "linear",
                      height=320, margin={"l": 60, "r": 20, "t": 20, "b": 50})  # fmt: skip
    plot(fig, testname="pse-plot")
    rows = []
    for t in d["terms"]:
        c, s = t["coefficient"], t["standard_error"]
        rel = abs(s / c) * 100 if c else math.inf
        rows.append({"term": t["label"], "coefficient": f"{c:.10g}", "std_error": f"{s:.3g}",
                     "rel": f"{rel:.3g}"})  # fmt: skip
    testid(ui.table(columns=[
        {"name": "term", "label": "term", "field": "term"},
        {"name": "coefficient", "label": "coefficient", "field": "coefficient"},
        {"name": "std_error", "label": "standard error", "field": "std_error"},
        {"name": "rel", "label": "error %", "field": "rel"},
    ], rows=rows, row_key="term").classes("w-full"), "mof-terms")  # fmt: skip

    def add() -> None:
        comp = res.to_component(name=f"{wiz.coefficient}_mof").model_dump(
            mode="json", exclude_none=True
        )
        wiz.draft.add_component(wiz.coefficient, comp)
        components.refresh()
        ui.notify(f"identified polynomial added to {wiz.coefficient}")

    def save_result() -> None:
        try:
            rid = wiz.ctx.store().save(
                res, tags=["wizard"], label=f"{wiz.draft.get('name')} {wiz.coefficient}"
            )
        except UpsetlabError as exc:
            ui.notify(f"error: {exc}", type="negative")
            return
        saved.text = f"identification saved as result {rid[:10]}"

    with ui.row().classes("items-center"):
        testid(ui.button(f"Add to {wiz.coefficient}", on_click=add), "mof-add")
        testid(ui.button("Save the identification to the store", on_click=save_result)
               .props("outline"), "mof-save")  # fmt: skip
        saved = testid(ui.label(""), "mof-saved")


def _step_review(wiz: Wizard) -> None:
    box = ui.column().classes("w-full")
    status = testid(ui.label(""), "save-status")
    with ui.row().classes("items-center"):
        tags = ui.input("tags (comma separated)").classes("w-64")

    def check() -> list[FieldError]:
        errors = wiz.draft.errors()
        wiz.show_errors(errors)
        box.clear()
        with box:
            if not errors:
                testid(ui.label("no errors: the model is valid").classes("text-positive"),
                       "review-ok")  # fmt: skip
            for e in errors:
                testid(
                    ui.label(
                        f"{STEP_TITLES.get(e.step, e.step)} - {e.path or 'model'}: {e.message}"
                    ).classes("text-negative"),
                    "review-error",
                )
        return errors

    def save() -> None:
        status.text = ""
        if check():
            status.text = "not saved: fix the errors above"
            return
        spec = wiz.draft.spec()
        try:
            wiz.ctx.check_new_model_name(spec.name)
        except UpsetlabError as exc:
            status.text = f"not saved: {exc}"
            wiz.show_errors([FieldError("name", "general", str(exc))])
            return
        tag_list = [t.strip() for t in (tags.value or "").split(",") if t.strip()]
        try:
            rec = wiz.ctx.store().save_model(spec, name=spec.name, tags=tag_list,
                                             description=spec.description)  # fmt: skip
        except Exception as exc:  # noqa: BLE001 - one line on the page (store errors included)
            status.text = f"error: {str(exc).splitlines()[0] if str(exc) else type(exc).__name__}"
            return
        status.text = f"saved {rec.name} version {rec.version} to the store"

    def yaml() -> tuple[bytes, str, str]:
        spec = wiz.draft.spec()
        return (
            spec.to_yaml("made with the upsetlab wizard").encode(),
            f"{spec.name}.yaml",
            ("application/yaml"),
        )

    with ui.row():
        testid(ui.button("Check", on_click=check), "review-check")
        testid(ui.button("Save to store", on_click=save), "review-save")
        download_button("Download YAML", yaml, testname="review-yaml")


STEP_BUILDERS = {"general": _step_general, "mass": _step_mass, "geometry": _step_geometry,
                 "effectors": _step_effectors, "engines": _step_engines,
                 "aerodynamics": _step_aerodynamics, "review": _step_review}  # fmt: skip
