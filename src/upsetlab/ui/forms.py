"""Form pieces the analysis pages share (NiceGUI): the steady motion and the impairments.

Every field is a text input (numbers with optional units, ``100``, ``5deg``, ``150kt``) with a
``data-testid``; :meth:`MotionForm.values` and :meth:`ImpairmentForm.values` give the plain
request the job functions of :mod:`upsetlab.ui.tasks.analysis` parse (nothing is evaluated).
"""

from __future__ import annotations

from typing import Any

from nicegui import ui

from upsetlab.ui.widgets import error_box, testid

MOTION_LABELS = {
    "level": "level flight",
    "climb": "climb / descent",
    "turn": "coordinated turn",
    "sideslip": "steady sideslip",
    "general": "general (regulated set)",
}


def field(label: str, value: str = "", *, name: str, hint: str = "", width: str = "w-36"):
    """A text field with a test id ``name``."""
    inp = ui.input(label, value=value).props("dense outlined").classes(width)
    if hint:
        inp.tooltip(hint)
    return testid(inp, name)


class MotionForm:
    """The steady motion: kind and set points (visible fields follow the kind)."""

    def __init__(self, prefix: str = "", *, kind: str = "level", V: str = "100") -> None:
        p = prefix
        with ui.row().classes("items-end gap-2"):
            self.kind = testid(
                ui.select(MOTION_LABELS, value=kind, label="steady motion",
                          on_change=lambda _: self._show()).props("dense outlined")
                .classes("w-52"), f"{p}motion")  # fmt: skip
            self.V = field("V (ft/s)", V, name=f"{p}V", hint="airspeed, e.g. 100 or 55kt")
            self.altitude = field("altitude (ft)", "0", name=f"{p}altitude")
            self.gamma = field(
                "gamma (rad)",
                "0",
                name=f"{p}gamma",
                hint="flight-path angle, e.g. 3deg (positive up)",
            )
            self.turn_rate = field(
                "turn rate (rad/s)",
                "",
                name=f"{p}turn_rate",
                hint="psi_dot, e.g. 0.1 or 5deg/s; or give the bank",
            )
            self.bank = field("bank (rad)", "", name=f"{p}bank", hint="e.g. 20deg")
            self.sideslip = field("sideslip (rad)", "", name=f"{p}sideslip", hint="e.g. 5deg")
            self.coordination = testid(
                ui.select({"beta": "beta = 0", "n_y": "n_y = 0"}, value="beta",
                          label="coordination").props("dense outlined").classes("w-32"),
                f"{p}coordination")  # fmt: skip
            self.regulate = field("regulated set points", "V=100,gamma=0,psi_dot=0,beta=0",
                                  name=f"{p}regulate", width="w-80",
                                  hint="NAME=VALUE items: V, gamma, psi_dot, phi, beta, p, q, r, "
                                       "n_y, climb_rate, alpha, theta ...")  # fmt: skip
            self.held = field("held effectors", "", name=f"{p}held", width="w-52",
                              hint="effectors held at positions, not solved for (e.g. "
                                   "thrust=6lbf); drop as many regulated variables")  # fmt: skip
        self._show()

    def _show(self) -> None:
        k = self.kind.value
        self.V.set_visibility(k != "general")
        self.gamma.set_visibility(k in ("climb", "turn", "sideslip"))
        self.turn_rate.set_visibility(k == "turn")
        self.bank.set_visibility(k == "turn")
        self.coordination.set_visibility(k == "turn")
        self.sideslip.set_visibility(k == "sideslip")
        self.regulate.set_visibility(k == "general")

    def values(self) -> dict[str, Any]:
        k = self.kind.value
        out: dict[str, Any] = {"motion": k, "altitude": self.altitude.value,
                               "held": self.held.value}  # fmt: skip
        if k == "general":
            out["regulate"] = self.regulate.value
            return out
        out["V"] = self.V.value
        if k in ("climb", "turn", "sideslip"):
            out["gamma"] = self.gamma.value
        if k == "turn":
            out.update(turn_rate=self.turn_rate.value, bank=self.bank.value,
                       coordination=self.coordination.value)  # fmt: skip
        if k == "sideslip":
            out["sideslip"] = self.sideslip.value
        return out


class ImpairmentForm:
    """Stuck and weakened effectors, engines out, damage fractions, parameters."""

    def __init__(self, prefix: str = "", *, opened: bool = False) -> None:
        p = prefix
        with ui.expansion("impairments and parameters", value=opened).classes("w-full") as exp:
            testid(exp, f"{p}impairments")
            with ui.row().classes("items-end gap-2"):
                self.stuck = field(
                    "stuck effectors",
                    "",
                    name=f"{p}stuck",
                    width="w-56",
                    hint="e.g. aileron=5deg,rudder=0",
                )
                self.weakened = field(
                    "weakened (effectiveness)",
                    "",
                    name=f"{p}weakened",
                    width="w-56",
                    hint="e.g. elevator=0.5 (0: lost)",
                )
                self.engines_out = field(
                    "engines out", "", name=f"{p}engines_out", width="w-44", hint="e.g. engine_left"
                )
                self.damage = field(
                    "damage (fraction)",
                    "",
                    name=f"{p}damage",
                    width="w-56",
                    hint="e.g. vertical_tail=0.5,left_wingtip=1",
                )
                self.set = field(
                    "parameters",
                    "",
                    name=f"{p}set",
                    width="w-56",
                    hint="e.g. xcg=0.30 (chord fraction), weight=60lbf, x_cg=0.1",
                )

    def values(self) -> dict[str, Any]:
        return {"stuck": self.stuck.value, "weakened": self.weakened.value,
                "engines_out": self.engines_out.value, "damage": self.damage.value,
                "set": self.set.value}  # fmt: skip


def table(rows: list[dict], *, name: str, columns: list[str] | None = None):
    """A plain table of rows (every column shown, in order) with a test id."""
    cols = columns or (list(rows[0]) if rows else [])
    t = ui.table(
        columns=[{"name": c, "label": c, "field": c, "align": "left"} for c in cols],
        rows=[{**r, "_k": i} for i, r in enumerate(rows)],
        row_key="_k",
    )
    t.props("dense flat bordered wrap-cells").classes("w-full")
    return testid(t, name)


def save_box(name: str):
    """A 'save to the store' checkbox."""
    return testid(ui.checkbox("save to the store", value=False), name)


def run_controls(prefix: str, label: str):
    """The 'save to the store' box and the run button of an analysis page (test ids
    ``<prefix>-save`` and ``<prefix>-run``), then the columns of its job panel and its result.

    Returns
    -------
    (save, run, jobbox, out)
    """
    with ui.row().classes("items-center"):
        save = save_box(f"{prefix}-save")
        run = testid(ui.button(label), f"{prefix}-run")
    return save, run, ui.column().classes("w-full"), ui.column().classes("w-full")


def failed(job, prefix: str) -> bool:
    """Show a job that did not finish as an error box (test id ``<prefix>-error``); True if
    it did not."""
    if job.status == "done":
        return False
    error_box(job.error or job.status, testname=f"{prefix}-error")
    return True
