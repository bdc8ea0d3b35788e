"""The whole chain of the front end in a real Chromium, as an engineer who does not script
would do it (issue 15's acceptance): a new model built in the wizard from a copy of ``gtm``
whose elevator increment of Cm is identified by MOF from an uploaded CSV of data, saved to
the store, trimmed in level flight on the trim page, continued in V on the continuation page
with the bifurcation diagram drawn and a Hopf point's diagnosis read from the page.

gtm's elevator increment of Cm is five parts since 0b67737 (ramps between the table's
deflection breakpoints, ``Cm_elevator-30`` .. ``Cm_elevator+20``): the wizard removes all five
and adds the identified polynomial in their place. The "measured" data are a known
polynomial: the beta-free terms of the former gtm's (plan ``gtm_gauss`` of
scripts/build_models.py, shipped until 0b67737) ``Cm_elevator`` piece centred at
alpha = 5 deg (``-2.315 de - 1.513 de^2 - 1.743 alpha de``, radians), on a grid over gtm's
data box. The identified model therefore differs from gtm (its pitch control is that one
polynomial everywhere): the trim and the special points are checked against the library run
on the spec the store holds, and the Hopf point is found with the library first.
"""

from __future__ import annotations

import math
import os

import numpy as np
import pytest
from server import displayed, goto

from browser import artifact_dir

TIMEOUT = 90_000  # ms: each job compiles the model in its own process on a loaded machine
NAME = "e2e_gtm_fit"  # the new model's name (not a built-in one)
V_FROM, V_TO = 100.0, 85.0  # ft/s: the continuation's range (the library finds a Hopf point in it)


# The polynomial the data come from (internal units, rad): the former gtm's Cm_elevator piece
# at alpha = 5 deg, its terms without beta, as that gtm.yaml (0b67737^) held them
KNOWN = {
    (("elevator", 1),): -2.315064116995563,
    (("elevator", 2),): -1.5129765098415238,
    (("alpha", 1), ("elevator", 1)): -1.7428681980372247,
}


def _elevator_parts(spec) -> list[str]:
    """The names of gtm's elevator increment of Cm: the components right after Cm_static."""
    names = [c.name for c in spec.aerodynamics.coefficients["Cm"]]
    parts = [n for n in names if n.startswith("Cm_elevator")]
    assert parts and names[1 : 1 + len(parts)] == parts, names
    return parts


def _write_csv(path, known: dict[tuple, float]) -> int:
    """The data on a 13 x 11 grid over gtm's box (alpha -5..85 deg, elevator over its limits),
    angles in rad (the copy's units); returns the number of rows."""
    alpha = np.linspace(math.radians(-5.0), math.radians(85.0), 13)
    elevator = np.linspace(math.radians(-30.0), math.radians(20.0), 11)
    a, e = (g.ravel() for g in np.meshgrid(alpha, elevator))
    values = {"alpha": a, "elevator": e}
    cm = sum(c * np.prod([values[n] ** k for n, k in key], axis=0) for key, c in known.items())
    with open(path, "w") as f:
        f.write("alpha,elevator,Cm_elevator\n")
        for row in zip(a, e, cm, strict=True):
            f.write(",".join(repr(float(v)) for v in row) + "\n")
    return len(a)


def _field(page, testid: str):
    """The native input of a text field (Quasar puts the test id on it or on its wrapper)."""
    el = page.get_by_test_id(testid)
    if el.evaluate("e => e.tagName") in ("INPUT", "TEXTAREA"):
        return el
    return el.locator("input, textarea").first


def _fill(page, testid: str, value) -> None:
    box = _field(page, testid)
    box.fill(str(value))
    box.blur()


def _table(page, testid: str) -> list[list[str]]:
    return (
        page.get_by_test_id(testid)
        .locator("tbody tr")
        .evaluate_all(
            "rows => rows.map(r => Array.from(r.querySelectorAll('td')).map(td => td.innerText))"
        )
    )


def _url(app_server, path: str) -> str:
    return app_server.url.split("?")[0].rstrip("/") + path


def test_model_from_data_saved_trimmed_and_continued(app_server, tmp_path, new_page):
    from upsetlab.analysis.motions import level
    from upsetlab.analysis.trim import trim
    from upsetlab.bifurcation.trim_branch import continue_trim
    from upsetlab.catalog import load_spec
    from upsetlab.model.compiled import compile_model
    from upsetlab.store import Store

    shots = artifact_dir(tmp_path)
    known = KNOWN
    data = tmp_path / "cm_elevator.csv"
    n_rows = _write_csv(data, known)
    gtm = load_spec("gtm")
    parts = _elevator_parts(gtm)
    n_kept = len(gtm.aerodynamics.coefficients["Cm"]) - len(parts)
    with new_page(width=1200, height=1000) as page:
        errors: list[str] = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        # -- the wizard: a copy of gtm, every step checked on Next -------------------------------
        goto(page, _url(app_server, "/wizard?from=gtm"))
        assert _field(page, "f-name").input_value() == "gtm_copy"
        _fill(page, "f-name", NAME)
        for step in ("general", "mass", "geometry", "effectors", "engines"):
            page.get_by_test_id(f"next-{step}").click()
        page.get_by_test_id("next-aerodynamics").wait_for()
        page.get_by_test_id("coefficient").click()
        page.get_by_role("option", name="Cm", exact=True).click()
        # the parts to identify: each removal moves the next one up to row 1
        for name in parts:
            page.get_by_test_id("component-Cm-1").get_by_text(name).wait_for()
            page.get_by_test_id("remove-component-Cm-1").click()
        page.get_by_test_id("component-Cm-1").get_by_text("Cm_aileron").wait_for()
        assert (
            page.get_by_test_id("component-Cm-0").inner_text()
            == "Cm[0]: blended Cm_static, 15 pieces"
        )
        # identified from the uploaded data: measured column and inputs from the CSV header
        page.get_by_test_id("tab-identify").click()
        page.get_by_test_id("csv-upload").locator("input[type=file]").set_input_files(str(data))
        page.get_by_test_id("csv-info").get_by_text(f"{n_rows} rows").wait_for(timeout=20000)
        assert displayed(page, "mof-target").strip().endswith("Cm_elevator")
        _fill(page, "mof-order", 2)
        page.get_by_test_id("mof-run").click()
        page.get_by_test_id("mof-terms").wait_for(timeout=TIMEOUT)
        page.get_by_test_id("pse-plot").locator(".main-svg").first.wait_for(timeout=20000)
        found = {}
        for row in _table(page, "mof-terms"):
            found[row[0].strip()] = float(row[1])
        # MOF picks exactly the three terms of the data's polynomial out of the 9 candidates
        # (alpha^i elevator^j, i, j <= 2) ...
        assert set(found) == {"elevator", "elevator^2", "alpha*elevator"}, found
        labels = {"elevator": (("elevator", 1),), "elevator^2": (("elevator", 2),),
                  "alpha*elevator": (("alpha", 1), ("elevator", 1))}  # fmt: skip
        for label, key in labels.items():
            # ... and, the data being noise free, refits their coefficients to round-off
            # (the table prints 10 significant digits)
            assert found[label] == pytest.approx(known[key], rel=1e-8), label
        page.get_by_test_id("mof-add").click()
        page.get_by_test_id(f"component-Cm-{n_kept}").get_by_text("Cm_mof, 3 terms").wait_for()
        page.get_by_test_id("step-aerodynamics").screenshot(
            path=os.path.join(shots, "e2e_wizard_identify.png")
        )
        page.get_by_test_id("next-aerodynamics").click()
        page.get_by_test_id("review-check").click()
        page.get_by_test_id("review-ok").wait_for()
        page.get_by_test_id("review-save").click()
        status = page.get_by_test_id("save-status")
        status.get_by_text("saved").wait_for()
        assert status.inner_text() == f"saved {NAME} version 1 to the store"

        # -- the stored model: gtm's other coefficients kept, the elevator's parts replaced ------
        with Store(f"sqlite:///{app_server.db}") as st:
            spec = st.load_model(NAME)
        coefs, ref = spec.aerodynamics.coefficients, gtm.aerodynamics.coefficients
        assert set(coefs) == set(ref)
        for name in ref:
            if name != "Cm":
                assert [c.model_dump() for c in coefs[name]] == [c.model_dump()
                                                                 for c in ref[name]]  # fmt: skip
        kept = [c for c in ref["Cm"] if c.name not in parts]
        assert len(kept) == n_kept and len(coefs["Cm"]) == n_kept + 1
        assert [c.model_dump() for c in coefs["Cm"][:-1]] == [c.model_dump() for c in kept]
        new = coefs["Cm"][-1]
        assert new.kind == "polynomial" and new.name == "Cm_mof"
        got = {tuple(sorted(t.powers.items())): t.coefficient for t in new.terms}
        assert set(got) == set(known)
        for key, c in known.items():
            assert got[key] == pytest.approx(c, rel=1e-8)  # exact data, rad in, rad stored
        # validity: the data's box, which is gtm's (so no model-range point in the range)
        assert new.validity["alpha"] == pytest.approx([math.radians(-5.0), math.radians(85.0)])

        # -- the library on the stored spec first: its level trim and a Hopf point in V ----------
        model = compile_model(spec)
        lib = trim(model, level(V_FROM))
        assert lib.converged
        # the identified pitch control is not gtm's: its level trim at 100 ft/s needs
        # -2.141 deg of elevator (computed once with the library on the shipped gtm, b8e2279),
        # this model -1.509 deg
        assert abs(math.degrees(lib.controls["elevator"]) - (-2.141)) > 0.3
        branch = continue_trim(model, level(V_FROM), "V", (V_TO, V_FROM), direction=-1,
                               start=V_FROM, options={"max_steps": 400})  # fmt: skip
        hopfs = [sp for sp in branch.to_dict()["special_points"] if sp["kind"] == "hopf"]
        assert hopfs, "the library finds no Hopf point in the range: pick another range"
        hopf = hopfs[0]
        mu = float(hopf["mu"])
        # independent of the detector: a complex pair of the linearization crosses the
        # imaginary axis between trims 0.5 ft/s either side, at about the Hopf's frequency
        omega = hopf["info"]["omega"]

        def pair_real_part(V: float) -> float:
            lam = trim(model, level(V)).eigenvalues
            near = min((x for x in lam if abs(x.imag) > 1e-6), key=lambda x: abs(x.imag - omega)
                       + abs(x.real))  # fmt: skip
            return near.real

        assert pair_real_part(mu - 0.5) * pair_real_part(mu + 0.5) < 0

        # -- the trim page on the saved model: level flight at 100 ft/s ---------------------------
        goto(page, _url(app_server, f"/trim?model={NAME}"))
        assert f"{NAME} (store)" in displayed(page, "model")
        assert _field(page, "trim-V").input_value() == "100"
        page.get_by_test_id("trim-run").click()
        page.get_by_test_id("trim-summary").wait_for(timeout=TIMEOUT)
        assert page.get_by_test_id("trim-summary").inner_text().startswith("converged")
        rows = {(r[0], r[1]): r for r in _table(page, "trim-table")}
        page.screenshot(path=os.path.join(shots, "e2e_trim.png"), full_page=True)
        # the page prints 6 significant digits (figures._fmt): 1e-5 relative, and the same
        # equations and Newton as the library, so nothing but the printing separates them
        for name in ("elevator", "aileron", "rudder"):
            shown = float(rows[("effector", name)][2])
            assert shown == pytest.approx(math.degrees(lib.controls[name]), rel=1e-5, abs=1e-9)
        assert float(rows[("effector", "thrust")][2]) == pytest.approx(lib.controls["thrust"],
                                                                       rel=1e-5)  # fmt: skip

        # -- the continuation page: V from 100 down to 85 ft/s ------------------------------------
        goto(page, _url(app_server, f"/continuation?model={NAME}"))
        assert displayed(page, "cont-parameter").strip().endswith("V")
        _fill(page, "cont-from", f"{V_FROM:g}")
        _fill(page, "cont-to", f"{V_TO:g}")
        page.get_by_test_id("cont-run").click()
        page.get_by_test_id("cont-plot").locator(".main-svg").first.wait_for(timeout=TIMEOUT)
        plot = page.get_by_test_id("cont-plot")
        assert plot.locator(".scatterlayer path.js-line").count() >= 3  # the branch drawn
        special = [r for r in _table(page, "cont-special-points") if r[0] == "hopf"]
        page.screenshot(path=os.path.join(shots, "e2e_continuation.png"), full_page=True)
        # the page's Hopf points are the library's (same computation on the same stored spec)
        assert len(special) == len(hopfs)
        assert float(special[0][1]) == pytest.approx(mu, rel=1e-9)
        crit = hopf["info"]["criticality"]
        assert special[0][2] == f"Hopf ({crit})"
        assert f"omega {omega:.4g} rad/s" in special[0][5]
        assert f"first Lyapunov coefficient l1 {hopf['info']['l1']:.3g}" in special[0][5]
        # the diagnosis under the mouse: hover the Hopf marker
        hover = ""
        points = plot.locator(".scatterlayer path.point")
        for i in range(points.count()):
            points.nth(i).hover(force=True)
            label = plot.locator(".hoverlayer .hovertext")
            if label.count() and "omega" in label.first.text_content():
                hover = label.first.text_content()
                break
        assert f"omega {omega:.4g} rad/s" in hover, hover
        page.screenshot(path=os.path.join(shots, "e2e_continuation_hover.png"))
        # plotly.js rejects a resize of a plot on a step the stepper has hidden: harmless
        assert [e for e in errors if "Resize must be passed a displayed plot" not in e] == []


def test_a_value_typed_while_the_connection_is_down_reaches_the_server(app_server, new_page):
    """A dropped websocket (a missed ping on a loaded machine): NiceGUI's client buffers the
    events and, without the app's hook (``ui/app.py``), flushed them on reconnecting before
    the new handshake, where the server dropped them and the field reverted: the wizard then
    saved the default name ``my_aircraft`` instead of the typed one. With the hook the events
    wait for the handshake."""
    with new_page(width=1200, height=900) as page:
        goto(page, _url(app_server, "/wizard"))
        # the transport dies; socket.io reconnects on its own after 1.5 s (as after a drop)
        page.evaluate("""() => { const m = window.socket.io;
            m.reconnectionDelay(1500); m.reconnectionDelayMax(1500); m.randomizationFactor(0);
            m.engine.close(); }""")
        page.wait_for_function("!window.socket.connected")
        # the deterministic part of the mechanism: no event may go out before the handshake
        assert page.evaluate("window.did_handshake") is False
        _fill(page, "f-name", "typed_offline")
        page.wait_for_function("window.socket.connected && window.did_handshake", timeout=30000)
        assert _field(page, "f-name").input_value() == "typed_offline"
        page.get_by_text("Review and save").first.click()
        page.get_by_test_id("review-save").click()
        status = page.get_by_test_id("save-status")
        status.get_by_text("saved").wait_for()
        assert status.inner_text() == "saved typed_offline version 1 to the store"


def test_a_value_typed_before_the_page_is_connected_is_kept(app_server, new_page):
    """The page is shown before its websocket is up (seconds under load) and a user may type
    at once. The wizard used to set its fields' values after making them, which queues an
    ``updateValue`` call per text field; delivered after the typing it put the default back
    (and sent it to the server): the model was saved as ``my_aircraft`` (half of the visits
    typed at the first paint, before this fix)."""
    received: list[str] = []
    with new_page(width=1200, height=900) as page:
        page.on("websocket", lambda ws: ws.on("framereceived", lambda p: received.append(str(p))))
        page.goto(_url(app_server, "/wizard"), wait_until="commit")
        box = page.get_by_test_id("f-name")  # the native input: typed as soon as it is there
        box.fill("typed_early")
        box.blur()
        page.wait_for_function("window.did_handshake === true", timeout=30000)
        page.get_by_test_id("next-general").click()  # a round trip: the first messages are in
        page.get_by_test_id("next-mass").wait_for()
        page.get_by_text("General", exact=True).first.click()
        assert page.get_by_test_id("f-name").input_value() == "typed_early"  # not put back
        page.get_by_text("Review and save").first.click()
        page.get_by_test_id("review-save").click()
        status = page.get_by_test_id("save-status")
        status.get_by_text("saved").wait_for()
        assert status.inner_text() == "saved typed_early version 1 to the store"
    # the deterministic part: the page's first messages reset no field
    assert received and not [m for m in received if "updateValue" in m]
