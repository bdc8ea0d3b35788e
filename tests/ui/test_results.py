"""The results browser in a real Chromium: filter, open, compare two, download; and the export
helpers (JSON, CSV, .mat, PNG) against the stored objects."""

from __future__ import annotations

import io
import json
import os

import numpy as np
import pandas as pd
import pytest
from server import goto

from browser import artifact_dir
from upsetlab.ident import mof
from upsetlab.store import Store
from upsetlab.ui import export


def _fit(slope: float):
    x = np.linspace(-1.0, 1.0, 60)
    return mof({"alpha": x, "CL": 0.2 + slope * x}, "CL", ["alpha"], 2,
               method="classic-refit")  # fmt: skip


@pytest.fixture(scope="module")
def stored(app_server):
    """Two identifications and a table, tagged 'browse' in the app's store."""
    a, b = _fit(4.0), _fit(5.5)
    table = pd.DataFrame({"V": [90.0, 100.0, 110.0], "alpha": [0.12, 0.09, 0.07]})
    with Store(f"sqlite:///{app_server.db}") as st:
        ids = [st.save(a, tags=["browse"], label="slope 4"),
               st.save(b, tags=["browse"], label="slope 5.5"),
               st.save(table, tags=["browse"], label="a table")]  # fmt: skip
    return ids, a, b, table


def _coefs(res) -> dict[str, float]:
    from upsetlab.ident.mof import format_term

    return {format_term(t): float(c) for t, c in zip(res.terms, res.coefficients, strict=True)}


def test_browse_filter_open_compare_download(app_server, stored, tmp_path, new_page):
    (ida, idb, idt), a, b, _ = stored
    shots = artifact_dir(tmp_path)
    with new_page(width=1300, height=900) as page:
        goto(page, app_server.url + "results")
        tag = page.get_by_test_id("filter-tag")
        tag.fill("browse")
        tag.press("Enter")
        page.get_by_test_id("results-count").get_by_text("3 result(s)").wait_for()
        rows = page.get_by_test_id("results-table").locator("tbody tr")
        assert rows.count() == 3
        page.screenshot(path=os.path.join(shots, "results_list.png"))
        page.get_by_test_id("filter-kind").click()  # and by kind: the one table of the three
        page.get_by_role("option", name="table", exact=True).click()
        page.get_by_test_id("results-count").get_by_text("1 result(s)").wait_for()
        assert "a table" in rows.first.inner_text()
        page.get_by_test_id("filter-kind").click()
        page.get_by_role("option", name="(any)", exact=True).click()
        page.get_by_test_id("results-count").get_by_text("3 result(s)").wait_for()
        # open the first identification by clicking its row
        page.get_by_test_id("results-table").get_by_text("slope 4").click()
        page.get_by_test_id("result-title").get_by_text(f"mof {ida}").wait_for()
        page.get_by_test_id("result-figure").wait_for()
        page.wait_for_function("window.did_handshake === true")  # (a new page after the click)
        record = json.loads(page.get_by_test_id("result-record").locator("code").inner_text())
        assert record["id"] == ida and record["kind"] == "mof" and record["tags"] == ["browse"]
        with page.expect_download() as dl:
            page.get_by_test_id("dl-json").click()
        doc = json.loads(open(dl.value.path()).read())
        terms = {t["label"]: t["coefficient"] for t in doc["result"]["terms"]}
        assert terms == _coefs(a)  # the stored numbers, exactly (JSON repr round-trips)
        assert terms["alpha"] == pytest.approx(4.0, rel=1e-12)  # noise-free data 0.2 + 4 alpha
        with page.expect_download() as dl:
            page.get_by_test_id("dl-mat").click()
        from scipy.io import loadmat

        mat = loadmat(dl.value.path())
        np.testing.assert_array_equal(mat["terms_coefficient"].ravel(), a.coefficients)
        assert [str(v[0]) for v in mat["terms_label"].ravel()] == list(_coefs(a))
        with page.expect_download() as dl:
            page.get_by_test_id("dl-png").click()
        assert open(dl.value.path(), "rb").read(8) == b"\x89PNG\r\n\x1a\n"
        page.screenshot(path=os.path.join(shots, "results_open.png"), full_page=True)
        # compare the two identifications
        goto(page, app_server.url + f"results?id={ida[:8]}&compare={idb[:8]}")
        page.get_by_test_id("compare-count").wait_for()
        table = page.get_by_test_id("compare-table")
        row = table.locator("tbody tr", has_text="result.terms[alpha].coefficient")
        cells = row.locator("td").all_inner_texts()
        assert float(cells[1]) == pytest.approx(4.0, rel=1e-9)
        assert float(cells[2]) == pytest.approx(5.5, rel=1e-9)
        assert float(cells[3]) == pytest.approx(1.5, rel=1e-6)  # B - A
        page.screenshot(path=os.path.join(shots, "results_compare.png"), full_page=True)
        # a bad id is one line on the page, not a crash
        goto(page, app_server.url + "results?id=zzzz")
        assert "is not a result id" in page.get_by_test_id("page-error").inner_text()


def test_export_helpers_carry_the_stored_numbers(stored, app_server):
    (ida, _, idt), a, _, table = stored
    with Store(f"sqlite:///{app_server.db}") as st:
        rec, obj = st.record(idt), st.load(idt)
        rec_a, obj_a = st.record(ida), st.load(ida)
    df = pd.read_csv(io.BytesIO(export.to_csv_bytes(obj)))
    pd.testing.assert_frame_equal(df, table)
    from scipy.io import loadmat

    mat = loadmat(io.BytesIO(export.to_mat_bytes(obj)))
    np.testing.assert_array_equal(mat["V"].ravel(), table["V"].to_numpy())
    assert json.loads(export.to_json_bytes(obj_a, rec_a))["record"]["id"] == ida
    assert export.to_png_bytes(obj, rec)[:4] == b"\x89PNG"
    rows = export.compare((rec_a, obj_a), (rec, obj))
    assert rows[0]["same"] is False and {r["name"] for r in rows} >= {"kind", "model"}
