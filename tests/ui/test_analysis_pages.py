"""The analysis pages in a real browser (Debian's Chromium through Playwright; skipped with the
reason when either is missing, failed under UPSETLAB_REQUIRE_BROWSER=1).

On the shipped ``gtm``: a trim saved to the store; the stuck-aileron continuation in V with the
diagram drawn and the fold's diagnosis read from the page; a scenario run with its time
histories and the 3D view drawn (canvas pixels) and played back with its slider. Each test
starts from its own page visit; screenshots go to the test's tmp dir (or
``$UPSETLAB_TEST_ARTIFACTS``). Numbers are checked against the library and values measured on
the shipped gtm (stop 22: stuck-aileron folds at 92.0609 and 92.3736 ft/s).
"""

from __future__ import annotations

import base64
import hashlib
import math
import os

import numpy as np
import pytest
from server import displayed, goto

from browser import artifact_dir, browser_page

TIMEOUT = 90_000  # ms: a job compiles the model in its own process on a loaded machine


def _url(app_server, path: str) -> str:
    return app_server.url.split("?")[0].rstrip("/") + path


def _field(page, testid: str):
    """The native input of a text field (Quasar puts the test id on it or on its wrapper)."""
    el = page.get_by_test_id(testid)
    if el.evaluate("e => e.tagName") in ("INPUT", "TEXTAREA"):
        return el
    return el.locator("input, textarea").first


def _fill(page, testid: str, value: str) -> None:
    _field(page, testid).fill(value)


def _table(page, testid: str) -> list[list[str]]:
    """The body cells of a table, row by row."""
    return (
        page.get_by_test_id(testid)
        .locator("tbody tr")
        .evaluate_all(
            "rows => rows.map(r => Array.from(r.querySelectorAll('td')).map(td => td.innerText))"
        )
    )


@pytest.fixture(scope="module")
def browser():
    """One Chromium page for this module's tests (each test starts with its own visit)."""
    with browser_page(1200, 1000) as page:
        errors: list[str] = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.errors = errors
        yield page


@pytest.fixture
def page(browser):
    browser.errors.clear()
    yield browser
    assert browser.errors == []  # no script error on the page


def test_trim_page_trims_a_stored_model_and_saves(app_server, page, tmp_path):
    from upsetlab.catalog import load_spec
    from upsetlab.store import Store

    shots = artifact_dir(tmp_path)
    # a model of the store (as the wizard leaves one): the page offers it and the job finds it
    with Store(f"sqlite:///{app_server.db}") as st:
        st.save_model(load_spec("gtm"), name="ui_stored_gtm")
    goto(page, _url(app_server, "/trim?model=ui_stored_gtm"))
    assert "ui_stored_gtm (store)" in displayed(page, "model")
    page.get_by_test_id("trim-motion").click()
    page.get_by_role("option", name="coordinated turn").click()
    _fill(page, "trim-V", "105")
    _fill(page, "trim-bank", "15deg")
    page.get_by_test_id("trim-save").click()
    page.get_by_test_id("trim-run").click()
    page.get_by_test_id("trim-summary").wait_for(timeout=TIMEOUT)
    assert page.get_by_test_id("trim-summary").inner_text().startswith("converged")
    rows = {(r[0], r[1]): r for r in _table(page, "trim-table")}
    modes = [r[0] for r in _table(page, "trim-modes")]
    assert "short period" in modes and "Dutch roll" in modes
    saved = page.get_by_test_id("trim-saved").inner_text().split()[-1]
    page.screenshot(path=os.path.join(shots, "ui_trim.png"), full_page=True)
    with Store(f"sqlite:///{app_server.db}") as st:
        stored = st.load(saved)
        assert st.record(saved).model_name == "ui_stored_gtm"
    # the stored trim is the one the page shows (tests/ui/test_analysis_tasks.py checks that
    # the form's trim is the library's), in degrees to the 6 digits the table prints
    assert stored.converged and stored.motion.kind == "turn"
    assert stored.state["phi"] == pytest.approx(math.radians(15.0), abs=1e-12)
    assert float(rows[("state", "phi")][2]) == pytest.approx(15.0, rel=1e-6)
    for name in ("elevator", "aileron", "rudder"):
        shown = float(rows[("effector", name)][2])
        assert shown == pytest.approx(math.degrees(stored.controls[name]), rel=1e-5, abs=1e-9)
        assert rows[("effector", name)][3] == "deg"
    assert float(rows[("effector", "thrust")][2]) == pytest.approx(stored.controls["thrust"],
                                                                   rel=1e-5)  # fmt: skip


def _values(v):
    """A trace's coordinates as a list (plotly sends arrays as base64 typed data)."""
    if isinstance(v, dict) and "bdata" in v:
        return np.frombuffer(base64.b64decode(v["bdata"]), dtype=v["dtype"]).tolist()
    return v


def _plot_traces(page, testid: str) -> list[dict]:
    """Plotly's own trace data of a drawn graph (what its hover shows)."""
    traces = page.get_by_test_id(testid).evaluate(
        """el => { const g = el.classList.contains('js-plotly-plot') ? el
                              : el.querySelector('.js-plotly-plot');
                   return g.data.map(t => ({mode: t.mode, name: t.name, x: t.x, y: t.y,
                                            hovertext: t.hovertext || null,
                                            dash: t.line ? t.line.dash : null})); }"""
    )
    return [{**t, "x": _values(t["x"]), "y": _values(t["y"])} for t in traces]


def test_continuation_page_draws_the_diagram_and_diagnoses_the_fold(app_server, page, tmp_path):
    shots = artifact_dir(tmp_path)
    goto(page, _url(app_server, "/continuation?model=gtm"))
    assert displayed(page, "cont-parameter").strip().endswith("V")
    _fill(page, "cont-from", "100")
    _fill(page, "cont-to", "90")
    page.get_by_test_id("cont-impairments").click()
    _fill(page, "cont-stuck", "aileron=5deg")
    page.get_by_test_id("cont-run").click()
    page.get_by_test_id("cont-job").wait_for(timeout=TIMEOUT)
    page.get_by_test_id("cont-plot").locator(".main-svg").first.wait_for(timeout=TIMEOUT)
    # drawn: the SVG has the branch's line paths and the special points' markers
    n_lines = page.get_by_test_id("cont-plot").locator(".scatterlayer path.js-line").count()
    n_marks = page.get_by_test_id("cont-plot").locator(".scatterlayer path.point").count()
    assert n_lines >= 3 and n_marks >= 3
    rows = _table(page, "cont-special-points")
    page.screenshot(path=os.path.join(shots, "ui_continuation.png"), full_page=True)
    traces = _plot_traces(page, "cont-plot")
    # hover the special points' markers with the mouse: one shows the fold's diagnosis
    hover = ""
    points = page.get_by_test_id("cont-plot").locator(".scatterlayer path.point")
    labels = page.get_by_test_id("cont-plot").locator(".hoverlayer .hovertext")
    for attempt in range(3):  # on a loaded machine a hover label can come after the next hover
        for i in range(points.count()):
            points.nth(i).hover(force=True)
            page.wait_for_timeout(100 * (attempt + 1))
            # look at every label shown (the folds are 0.01-0.15 ft/s from Hopf points)
            hit = [t for t in labels.all_text_contents() if "fold" in t]
            if hit:
                hover = hit[0]
                break
        if hover:
            break
    assert "transmission zero at the origin" in hover
    page.screenshot(path=os.path.join(shots, "ui_continuation_hover.png"))
    folds = [r for r in rows if r[0] == "fold"]
    # the narrow S of two folds at 92.0609 and 92.3736 ft/s (measured on the shipped gtm,
    # stop 22; the page prints 6 significant digits, so 3 decimals are exact)
    assert [round(float(r[1]), 3) for r in folds] == [92.061, 92.374]
    assert folds[0][2] == "fold (transmission-zero-at-origin)"
    assert folds[0][5].startswith("a transmission zero at the origin: the remaining controls")
    # the four Hopf points of the branch (tests/ui/test_analysis_tasks.py says which):
    # 1e-3 covers the page's 6 significant digits
    hopf = [r for r in rows if r[0] == "hopf"]
    assert [float(r[1]) for r in hopf] == pytest.approx([97.3431, 92.2224, 92.0502, 90.7595],
                                                        abs=1e-3)  # fmt: skip
    assert [r[2] for r in hopf] == ["Hopf (subcritical)"] * 2 + [
        "Hopf (supercritical)", "Hopf (subcritical)"]  # fmt: skip
    # the fold's hover text carries the diagnosis; unstable stretches are drawn dashed
    fold_marks = [t for t in traces if t["mode"] == "markers" and t["name"] == "fold"]
    assert fold_marks and "transmission zero at the origin" in fold_marks[0]["hovertext"][0]
    assert {t["dash"] for t in traces if t["mode"] == "lines"} <= {"solid", "dash"}
    assert "dash" in {t["dash"] for t in traces if t["mode"] == "lines"}


def _canvas_state(frame) -> tuple[int, str]:
    """(pixels away from the background, hash of a sample of the pixels) of the 3D canvas."""
    n, sample = frame.evaluate(
        """() => { const c = document.getElementById('view');
                   const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
                   let n = 0;  // pixels away from the background colour #dfe9f3
                   for (let i = 0; i < d.length; i += 4) {
                     const e = Math.abs(d[i] - 223) + Math.abs(d[i+1] - 233)
                             + Math.abs(d[i+2] - 243);
                     if (e > 30) n++; }
                   return [n, Array.from(d.filter((_, i) => i % 97 === 0))]; }"""
    )
    return n, hashlib.sha256(bytes(sample)).hexdigest()


def test_scenario_page_runs_and_plays_back_the_3d_view(app_server, page, tmp_path):
    shots = artifact_dir(tmp_path)
    goto(page, _url(app_server, "/scenario"))
    example = _field(page, "scn-text").input_value()
    assert "name: gtm-aileron-stuck-open-loop" in example
    # upload the example, renamed and shortened to 6 s, as a file: the page reads it as text
    upload = tmp_path / "uploaded.yaml"
    upload.write_text(example.replace("name: gtm-aileron-stuck-open-loop", "name: uploaded-run")
                      .replace("duration: 60", "duration: 6"), encoding="utf-8")  # fmt: skip
    page.get_by_test_id("scn-upload").locator("input[type=file]").set_input_files(upload)
    page.wait_for_function(
        "() => document.querySelector('[data-testid=scn-text] textarea, textarea"
        "[data-testid=scn-text]').value.includes('uploaded-run')", timeout=TIMEOUT
    )  # fmt: skip
    page.get_by_test_id("scn-run").click()
    page.get_by_test_id("scn-summary").wait_for(timeout=TIMEOUT)
    assert page.get_by_test_id("scn-summary").inner_text().startswith("uploaded-run: ")
    page.get_by_test_id("scn-plot").locator(".main-svg").first.wait_for(timeout=TIMEOUT)
    traces = _plot_traces(page, "scn-plot")
    page.screenshot(path=os.path.join(shots, "ui_scenario_histories.png"), full_page=True)
    page.get_by_test_id("scn-viewer").scroll_into_view_if_needed(timeout=TIMEOUT)
    frame = page.get_by_test_id("scn-viewer").element_handle().content_frame()
    frame.wait_for_function("window.upsetlabView && window.upsetlabView.drawn > 0")
    n_frames = frame.evaluate("window.upsetlabView.nFrames")
    pixels0, hash0 = _canvas_state(frame)
    page.screenshot(path=os.path.join(shots, "ui_scenario_3d_start.png"))
    box = frame.locator("#slider").bounding_box()  # page coordinates
    page.mouse.click(box["x"] + 0.75 * box["width"], box["y"] + box["height"] / 2)
    k = frame.evaluate("window.upsetlabView.frame")
    label = frame.locator("#tlabel").inner_text()
    pixels1, hash1 = _canvas_state(frame)
    page.screenshot(path=os.path.join(shots, "ui_scenario_3d_slider.png"))
    # 6 s at dt = 0.01: 601 samples, embedded at most 600 frames (evenly spaced)
    assert n_frames == 600
    # the canvas (~1150 x 490 px) shows grid, path and aircraft: well over 1 % of it drawn
    assert pixels0 > 5000 and pixels1 > 5000
    # the slider at three quarters moved the view to about that frame, and the picture changed
    assert 0.6 * n_frames < k < 0.9 * n_frames and hash1 != hash0
    t_k = float(label.split("=")[1].split()[0])
    assert t_k == pytest.approx(6.0 * k / (n_frames - 1), abs=0.011)  # one sample of 0.01 s
    # the time histories: the event at t = 2 s is marked, phi (deg) rolls off after it
    ev = next(t for t in traces if t["name"] == "events")
    assert ev["x"] == [2.0] and "stuck" in ev["hovertext"][0]
    phi = next(t for t in traces if t["name"] == "phi (deg)")
    i2 = min(range(len(phi["x"])), key=lambda i: abs(phi["x"][i] - 2.0))
    assert abs(phi["y"][-1] - phi["y"][i2]) > 10.0  # open loop: it rolls off
