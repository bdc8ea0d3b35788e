"""3D views of a flight: the animated HTML page in a real browser, and the static figure."""

from __future__ import annotations

import hashlib
import os

import numpy as np
import pytest

from browser import artifact_dir, browser_page
from upsetlab.errors import InputError
from upsetlab.viz.trajectory3d import plot_trajectory_3d, trajectory_html


@pytest.fixture(scope="module")
def rolling_run():
    """GTM from its 100 ft/s trim at 1000 ft with the aileron stuck at +5 deg: it rolls off."""
    from upsetlab.analysis import level, trim
    from upsetlab.catalog import load_model
    from upsetlab.sim import simulate

    gtm = load_model("gtm")
    tr = trim(gtm, level(100.0, 1000.0))
    return simulate(gtm, tr.sim_state(), dict(tr.controls), 12.0, dt=0.02,
                    params={"aileron.stuck": 1.0, "aileron.position": np.radians(5.0)})  # fmt: skip


def _canvas_state(page):
    """(non-background pixel count, hash of the pixels) of the canvas."""
    data = page.evaluate(
        """() => { const c = document.getElementById('view');
                   const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
                   let n = 0;  // pixels away from the background colour #dfe9f3
                   for (let i = 0; i < d.length; i += 4) {
                     const e = Math.abs(d[i] - 223) + Math.abs(d[i+1] - 233)
                             + Math.abs(d[i+2] - 243);
                     if (e > 30) n++; }
                   return [n, Array.from(d.filter((_, i) => i % 97 === 0))]; }"""
    )
    return data[0], hashlib.sha256(bytes(data[1])).hexdigest()


def test_html_view_draws_and_its_slider_moves_the_aircraft(rolling_run, tmp_path):
    path = tmp_path / "roll.html"
    text = trajectory_html(rolling_run, path, title="GTM, aileron stuck")
    assert "http" not in text.split("<script>")[1]  # self-contained: no external resource
    shots = artifact_dir(tmp_path)
    with browser_page() as page:
        errors = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.goto(path.as_uri())
        page.wait_for_function("window.upsetlabView && window.upsetlabView.drawn > 0")
        assert errors == []
        n_frames = page.evaluate("window.upsetlabView.nFrames")
        assert n_frames == rolling_run.time.size  # 601 samples, under max_frames
        pixels0, hash0 = _canvas_state(page)
        # the canvas is 1000 x ~626 px: grid, path and aircraft cover well over 1 % of it
        assert pixels0 > 5000
        page.screenshot(path=os.path.join(shots, "trajectory3d_start.png"))
        # move the slider with the mouse to about three quarters of its length
        box = page.locator("#slider").bounding_box()
        page.mouse.click(box["x"] + 0.75 * box["width"], box["y"] + box["height"] / 2)
        frame = page.evaluate("window.upsetlabView.frame")
        assert 0.6 * n_frames < frame < 0.9 * n_frames
        label = page.locator("#tlabel").inner_text()
        assert label == f"t = {rolling_run.time[frame]:.2f} s"
        pixels1, hash1 = _canvas_state(page)
        assert hash1 != hash0 and pixels1 > 5000
        readout = page.locator("#readout").inner_text()
        bank = np.degrees(rolling_run["phi"][frame])
        assert f"bank {bank:.1f} deg" in readout
        page.screenshot(path=os.path.join(shots, "trajectory3d_slider.png"))
        # play advances the frame
        page.locator("#play").click()
        page.wait_for_timeout(400)
        assert page.evaluate("window.upsetlabView.frame") > frame
        assert errors == []


def test_html_view_refuses_what_it_cannot_draw(rolling_run, tmp_path):
    class Partial:
        time = rolling_run.time
        channels = {"h": rolling_run["h"]}

    with pytest.raises(InputError, match="x_N"):
        trajectory_html(Partial())
    with pytest.raises(InputError, match="html"):
        trajectory_html(rolling_run, tmp_path / "view.png")
    with pytest.raises(InputError, match="folder"):
        trajectory_html(rolling_run, tmp_path / "missing" / "view.html")


def test_static_figure(rolling_run, tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    fig = plot_trajectory_3d(rolling_run, path=tmp_path / "traj.png", glyphs=5)
    ax = fig.axes[0]
    assert len(ax.collections) == 5  # one aircraft shape per glyph
    assert (tmp_path / "traj.png").stat().st_size > 10_000
