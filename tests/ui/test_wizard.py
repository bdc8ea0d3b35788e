"""The model wizard in a real Chromium: a model built from a CSV of data (MOF identifies the
coefficient), the physical checks shown at their fields, saved to the store, downloaded."""

from __future__ import annotations

import math
import os

import numpy as np
import pytest
from server import goto

from browser import artifact_dir
from upsetlab.store import Store

#: The "measured" coefficient: CZ = -0.05 - 0.09 alpha + 0.004 alpha^2 - 0.011 elevator, alpha
#: and elevator in degrees (the wizard's default angle unit), no noise.
TRUE = {(): -0.05, (("alpha", 1),): -0.09, (("alpha", 2),): 0.004, (("elevator", 1),): -0.011}


def _csv(path) -> None:
    rng = np.random.default_rng(7)
    alpha = rng.uniform(-4.0, 14.0, 240)
    elev = rng.uniform(-20.0, 20.0, 240)
    cz = -0.05 - 0.09 * alpha + 0.004 * alpha**2 - 0.011 * elev
    with open(path, "w") as f:
        f.write("alpha,elevator,CZ\n")
        for a, e, c in zip(alpha, elev, cz, strict=True):
            f.write(f"{float(a)!r},{float(e)!r},{float(c)!r}\n")


def _fill(page, testid: str, value) -> None:
    """Type into a field (Quasar puts the test id on the native input itself)."""
    box = page.get_by_test_id(testid)
    box.fill(str(value))
    box.blur()


def _field(page, testid: str):
    """The whole Quasar field (label, input, error line) around a native input."""
    return page.get_by_test_id(testid).locator(
        "xpath=ancestor::label[contains(@class, 'q-field')][1]"
    )


def test_wizard_builds_a_model_from_data_and_saves_it(app_server, tmp_path, new_page):
    shots = artifact_dir(tmp_path)
    data = tmp_path / "cz_data.csv"
    _csv(data)
    with new_page(width=1200, height=900) as page:
        errors = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        goto(page, app_server.url + "wizard")
        _fill(page, "f-name", "wiz_plane")
        _fill(page, "f-description", "built in the browser test")
        page.get_by_test_id("next-general").click()
        # mass: a product of inertia that no rigid body has is refused at its field
        _fill(page, "f-mass.mass", 3.2)
        for n, v in (("Ixx", 1.2), ("Iyy", 2.5), ("Izz", 3.4), ("Ixz", 5.0)):
            _fill(page, f"f-mass.inertia.{n}", v)
        page.get_by_test_id("next-mass").click()
        msg = page.get_by_test_id("g-mass.inertia")
        msg.get_by_text("not positive definite").wait_for(timeout=10000)
        page.screenshot(path=os.path.join(shots, "wizard_mass_error.png"))
        _fill(page, "f-mass.inertia.Ixz", 0.1)
        page.get_by_test_id("next-mass").click()
        page.get_by_test_id("next-geometry").wait_for()
        page.get_by_test_id("next-geometry").click()
        # effectors: add one, then remove it again (4 default effectors)
        page.get_by_test_id("add-effector").click()
        page.get_by_test_id("effector-4").wait_for()
        page.get_by_test_id("remove-effector-4").click()
        page.get_by_test_id("effector-4").wait_for(state="detached")
        page.get_by_test_id("next-effectors").click()
        page.get_by_test_id("next-engines").click()
        # aerodynamics: CZ identified from the uploaded CSV
        page.get_by_test_id("coefficient").click()
        page.get_by_role("option", name="CZ", exact=True).click()
        page.get_by_test_id("tab-identify").click()
        page.get_by_test_id("csv-upload").locator("input[type=file]").set_input_files(str(data))
        page.get_by_test_id("csv-info").get_by_text("240 rows").wait_for(timeout=20000)
        _fill(page, "mof-order", 2)
        page.get_by_test_id("mof-run").click()
        page.get_by_test_id("mof-terms").wait_for(timeout=60000)
        page.get_by_test_id("pse-plot").locator(".main-svg").first.wait_for(timeout=20000)
        rows = page.get_by_test_id("mof-terms").locator("tbody tr").all_inner_texts()
        found = {}
        for row in rows:
            term, coef, std, _ = row.split("\t")
            found[term.strip()] = (float(coef), float(std))
        assert set(found) == {"1", "alpha", "alpha^2", "elevator"}, found
        # noise-free data of the model itself: the refit reproduces it to round-off
        for term, want in (("1", -0.05), ("alpha", -0.09), ("alpha^2", 0.004),
                           ("elevator", -0.011)):  # fmt: skip
            assert found[term][0] == pytest.approx(want, rel=1e-8, abs=1e-12), term
            assert found[term][1] < 1e-8  # standard errors of an exact fit: round-off only
        page.get_by_test_id("step-aerodynamics").screenshot(  # (docs/img/ui_wizard.png)
            path=os.path.join(shots, "wizard_identify.png")
        )
        page.get_by_test_id("mof-add").click()
        page.get_by_test_id("component-CZ-0").get_by_text("CZ_mof").wait_for()
        page.get_by_test_id("mof-save").click()
        page.get_by_test_id("mof-saved").get_by_text("saved as result").wait_for()
        page.get_by_test_id("next-aerodynamics").click()
        page.get_by_test_id("review-check").click()
        page.get_by_test_id("review-ok").wait_for()
        page.get_by_test_id("review-save").click()
        status = page.get_by_test_id("save-status")
        page.wait_for_function("e => e.innerText.trim() !== ''", arg=status.element_handle())
        assert status.inner_text() == "saved wiz_plane version 1 to the store"
        with page.expect_download() as dl:
            page.get_by_test_id("review-yaml").click()
        yaml_path = tmp_path / "wiz_plane.yaml"
        dl.value.save_as(yaml_path)
        page.screenshot(path=os.path.join(shots, "wizard_review.png"), full_page=True)
        # plotly.js rejects a resize of a plot on a step the stepper has hidden: harmless
        assert [e for e in errors if "Resize must be passed a displayed plot" not in e] == []
    with Store(f"sqlite:///{app_server.db}") as st:
        spec = st.load_model("wiz_plane")
    assert spec.mass.mass == 3.2 and spec.mass.inertia.Ixz == 0.1
    assert [e.name for e in spec.effectors] == ["elevator", "aileron", "rudder", "thrust"]
    (comp,) = spec.aerodynamics.coefficients["CZ"]
    got = {tuple(sorted(t.powers.items())): t.coefficient for t in comp.terms}
    d = math.degrees(1.0)  # stored in internal units (rad): c_deg * (180/pi)^exponent
    for key, c in TRUE.items():
        exponent = sum(e for _, e in key)
        assert got[key] == pytest.approx(c * d**exponent, rel=1e-8, abs=1e-12), key
    # validity box from the data, converted to rad
    assert comp.validity["alpha"][0] == pytest.approx(math.radians(-4.0), abs=0.01)
    from upsetlab.model.spec import AircraftSpec

    again = AircraftSpec.load(yaml_path)
    assert again.to_dict() == spec.to_dict()


def test_every_validation_error_is_shown_at_its_field(app_server, tmp_path, new_page):
    """Several errors on several steps at once: the review lists each, each field is marked."""
    with new_page(width=1200, height=900) as page:
        goto(page, app_server.url + "wizard")
        _fill(page, "f-name", "bad_plane")
        page.get_by_text("Geometry", exact=True).first.click()
        _fill(page, "f-geometry.S", -2)
        page.get_by_text("Effectors", exact=True).first.click()
        _fill(page, "f-effectors[1].min", 40)
        page.get_by_text("Review and save").first.click()
        page.get_by_test_id("review-check").click()
        page.get_by_test_id("review-error").first.wait_for()
        texts = page.get_by_test_id("review-error").all_inner_texts()
        assert any("geometry.S: Input should be greater than 0 (got -2" in t for t in texts)
        assert any("effectors[1]: limits [40.0, 25.0] are empty" in t for t in texts)
        page.get_by_test_id("review-save").click()
        page.get_by_test_id("save-status").get_by_text("not saved").wait_for()
        page.get_by_text("Effectors", exact=True).first.click()
        _field(page, "f-effectors[1].min").get_by_text(
            "are empty"
        ).wait_for()  # the message under the field itself
        page.screenshot(path=os.path.join(artifact_dir(tmp_path), "wizard_errors.png"))
    with Store(f"sqlite:///{app_server.db}") as st:
        assert not [m for m in st.models() if m.name == "bad_plane"]


def test_generated_terms_picked_and_entered_become_a_polynomial(app_server, new_page):
    """Candidate terms of alpha up to order 2 (1, alpha, alpha^2, SIDPAC order), two picked,
    their coefficients typed: the coefficient's component holds exactly those terms."""
    from upsetlab.ui.draft import parse_terms

    with new_page(width=1200, height=900) as page:
        goto(page, app_server.url + "wizard")
        page.get_by_text("Aerodynamics", exact=True).first.click()
        page.get_by_text("Generate terms", exact=True).click()
        page.get_by_role("button", name="Generate").click()
        table = page.get_by_test_id("gen-table")
        table.locator("tbody tr").first.wait_for()
        texts = [t.strip() for t in table.locator("tbody tr").all_inner_texts()]
        assert texts == ["1", "alpha", "alpha^2"]
        for term in ("1", "alpha^2"):
            row = table.locator("tbody tr").filter(has=page.get_by_text(term, exact=True))
            row.locator(".q-checkbox").first.click()
        page.get_by_role("button", name="Use the picked terms").click()
        poly = page.get_by_test_id("poly-text")
        poly.wait_for()
        text = poly.input_value()
        assert parse_terms(text) == [{"coefficient": 0.0, "powers": {}},
                                     {"coefficient": 0.0, "powers": {"alpha": 2}}]  # fmt: skip
        poly.fill(text.replace("0.0\n", "0.021\n").replace("0.0 alpha^2", "-1.5 alpha^2"))
        page.get_by_test_id("poly-add").click()
        page.get_by_test_id("component-CX-0").get_by_text("2 terms").wait_for()
        poly.fill("0.5 alpha^x")
        page.get_by_test_id("poly-add").click()
        page.get_by_text("line 1 '0.5 alpha^x' is not a term").wait_for()


def test_models_page_and_starting_from_a_copy(app_server):
    from upsetlab.catalog import load_spec

    gtm = load_spec("gtm")
    status, body, _ = app_server.get("/models?model=gtm")
    assert status == 200
    assert f"gtm: {len(gtm.effectors)} effectors, {len(gtm.engines)} engines" in body
    assert "name: gtm" in body  # its spec, shown as YAML
    status, body, _ = app_server.get("/wizard?from=gtm")
    assert status == 200 and "Editing a copy of gtm" in body and "gtm_copy" in body
    status, body, _ = app_server.get("/wizard?from=no_such_model")
    assert status == 200 and "neither a built-in model nor in the store" in body
