"""3D views of a flight: a static matplotlib figure and an animated, self-contained HTML file.

Both take a simulation result (``time`` and ``channels`` with ``x_N y_E h phi theta psi``).
The HTML view (:func:`trajectory_html`) is one file with no external resources: the data as
JSON and a small canvas renderer in plain JavaScript (perspective camera, flat-shaded aircraft
shape at the current position and attitude, the trajectory with the part flown highlighted,
the ground grid and the shadow), a time slider, play/pause and a readout of time, altitude,
airspeed, angle of attack, sideslip and bank. Drag to orbit, wheel to zoom; ``F`` toggles
following the aircraft. Later front ends embed it as it is (an ``iframe``). The page exposes
``window.upsetlabView`` (``nFrames``, ``frame``, ``setFrame(k)``, ``drawn``) for scripts and
tests.

Axes: NED for the data (``x_N`` north, ``y_E`` east, ``h`` up), body axes x forward, y right,
z down, Euler 3-2-1.
"""

from __future__ import annotations

import html
import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from upsetlab.errors import InputError

_NEEDED = ("x_N", "y_E", "h", "phi", "theta", "psi")
_READOUT = ("V", "alpha", "beta", "phi", "theta", "h")


def _frames(result: Any, max_frames: int) -> dict[str, list[float]]:
    t = np.asarray(result.time, dtype=float)
    ch = result.channels
    missing = [k for k in _NEEDED if k not in ch]
    if missing:
        raise InputError(f"result: channels {', '.join(missing)} are missing (need a 6-DOF run)")
    if t.size == 0:
        raise InputError("result: the run has no samples")
    if not (isinstance(max_frames, int) and max_frames >= 2):
        raise InputError(f"max_frames: {max_frames!r} is not a whole number >= 2")
    idx = np.unique(np.linspace(0, t.size - 1, min(t.size, max_frames)).round().astype(int))
    out = {"t": t[idx]}
    for k in dict.fromkeys(_NEEDED + _READOUT):
        if k in ch:
            out[k] = np.asarray(ch[k], dtype=float)[idx]
    for k, v in out.items():
        if not np.all(np.isfinite(v)):
            raise InputError(f"result: channel {k!r} has non-finite values (cannot draw them)")
    return {k: [round(float(x), 6) for x in v] for k, v in out.items()}


def _shape(wingspan: float) -> dict[str, Any]:
    """A generic transport shape in body axes (ft), scaled to the span: vertices, triangles."""
    b = wingspan
    L = 0.9 * b  # fuselage length
    r = 0.06 * b  # fuselage half-width
    v = [
        # fuselage: nose, a square section, tail point
        [0.5 * L, 0, 0], [0.25 * L, -r, -r], [0.25 * L, r, -r], [0.25 * L, r, r],
        [0.25 * L, -r, r], [-0.5 * L, 0, -0.3 * r],
        # wing: root leading/trailing edges, tips
        [0.1 * L, 0, 0], [-0.12 * L, 0, 0], [-0.2 * L, 0.5 * b, -0.02 * b],
        [-0.28 * L, 0.5 * b, -0.02 * b], [-0.2 * L, -0.5 * b, -0.02 * b],
        [-0.28 * L, -0.5 * b, -0.02 * b],
        # horizontal tail
        [-0.36 * L, 0, 0], [-0.48 * L, 0, 0], [-0.47 * L, 0.18 * b, 0], [-0.5 * L, 0.18 * b, 0],
        [-0.47 * L, -0.18 * b, 0], [-0.5 * L, -0.18 * b, 0],
        # vertical tail (up is -z)
        [-0.34 * L, 0, -0.5 * r], [-0.5 * L, 0, -0.5 * r], [-0.5 * L, 0, -0.2 * b],
        [-0.45 * L, 0, -0.2 * b],
    ]  # fmt: skip
    faces = [
        # fuselage (nose cone, sides to the tail), colour index 0
        [0, 1, 2, 0], [0, 2, 3, 0], [0, 3, 4, 0], [0, 4, 1, 0],
        [1, 2, 5, 0], [2, 3, 5, 0], [3, 4, 5, 0], [4, 1, 5, 0],
        # wings (1 right, 2 left: the colours tell bank at a glance)
        [6, 7, 9, 1], [6, 9, 8, 1], [6, 7, 11, 2], [6, 11, 10, 2],
        # horizontal and vertical tail
        [12, 13, 15, 3], [12, 15, 14, 3], [12, 13, 17, 3], [12, 17, 16, 3],
        [18, 19, 20, 4], [18, 20, 21, 4],
    ]  # fmt: skip
    return {"vertices": v, "faces": faces}


def _template() -> str:
    """The page (``trajectory3d.html`` beside this module: HTML, CSS and the renderer)."""
    return (Path(__file__).with_name("trajectory3d.html")).read_text(encoding="utf-8")


def trajectory_html(
    result: Any,
    path: str | Path | None = None,
    *,
    title: str | None = None,
    wingspan: float | None = None,
    max_frames: int = 2000,
) -> str:
    """An animated, self-contained HTML view of a flight (see the module docstring).

    Parameters
    ----------
    result
        A simulation result (``time``, ``channels`` with ``x_N y_E h phi theta psi``; ``V``,
        ``alpha``, ``beta`` shown when present).
    path
        Where to write the file (``.html``); None returns the text only.
    title
        Page title (default: the result's model name).
    wingspan
        Span of the drawn aircraft, ft (default 36 ft, about the GTM's scale x 4 for
        visibility; the drawing is a generic shape, not the model's geometry).
    max_frames
        At most this many samples are embedded (evenly spaced), to bound the file size.

    Returns
    -------
    str
        The HTML text.
    """
    data = _frames(result, max_frames)
    span = 36.0 if wingspan is None else float(wingspan)
    if not (math.isfinite(span) and span > 0):
        raise InputError(f"wingspan: {wingspan!r} is not a positive span in ft")
    name = title or f"upsetlab: {getattr(result, 'model', 'flight')}"
    text = (
        _template()
        .replace("__TITLE__", html.escape(name))
        .replace("__DATA__", json.dumps(data, separators=(",", ":")))
        .replace("__SHAPE__", json.dumps(_shape(span)))
        .replace("__SPAN__", repr(span))
    )
    if path is not None:
        p = Path(path)
        if p.suffix.lower() not in (".html", ".htm"):
            raise InputError(f"path: {str(path)!r} does not end in .html")
        if not p.parent.is_dir():
            raise InputError(f"path: folder {str(p.parent)!r} does not exist")
        p.write_text(text, encoding="utf-8")
    return text


def plot_trajectory_3d(
    result: Any,
    *,
    ax: Any = None,
    path: str | Path | None = None,
    glyphs: int = 8,
    wingspan: float | None = None,
    title: str | None = None,
):
    """Static 3D figure: the trajectory, its ground track, and the aircraft drawn at
    ``glyphs`` evenly spaced times with its attitude (matplotlib).

    Parameters
    ----------
    result
        A simulation result (see :func:`trajectory_html`).
    ax
        A 3D axes to draw in (default: a new figure).
    path
        Save the figure there (PNG, PDF, SVG) when given.
    glyphs
        How many aircraft shapes to draw along the path.
    wingspan
        Span of the drawn shape, ft (default: a twentieth of the path's extent).
    title
        Axes title.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if ax is None:
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(8, 6))
        ax = fig.add_subplot(projection="3d")
    fig = ax.figure
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    d = {k: np.asarray(v) for k, v in _frames(result, 100000).items()}
    E, Nn, U = d["y_E"], d["x_N"], d["h"]
    extent = max(np.ptp(E), np.ptp(Nn), np.ptp(U), 1.0)
    span = wingspan or extent / 20
    ax.plot(E, Nn, U, color="#1e3ca0", lw=1.5)
    ax.plot(E, Nn, np.full_like(U, min(0.0, U.min())), color="0.6", lw=1)
    shape = _shape(span)
    V = np.asarray(shape["vertices"], dtype=float)
    for k in np.linspace(0, len(E) - 1, max(glyphs, 1)).round().astype(int):
        phi, th, psi = d["phi"][k], d["theta"][k], d["psi"][k]
        cf, sf, ct, st = np.cos(phi), np.sin(phi), np.cos(th), np.sin(th)
        cp, sp = np.cos(psi), np.sin(psi)
        R = np.array([
            [ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp],
            [ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp],
            [-st, sf * ct, cf * ct],
        ])  # fmt: skip
        ned = V @ R.T
        world = np.column_stack([E[k] + ned[:, 1], Nn[k] + ned[:, 0], U[k] - ned[:, 2]])
        tris = [world[f[:3]] for f in shape["faces"]]
        cols = ["#7c8591", "#289646", "#c83c32", "#6e7887", "#5a6478"]
        ax.add_collection3d(Poly3DCollection(tris, facecolors=[cols[f[3]] for f in shape["faces"]],
                                             edgecolors="none"))  # fmt: skip
    ax.set_xlabel("east, ft")
    ax.set_ylabel("north, ft")
    ax.set_zlabel("altitude, ft")
    ax.set_title(title or f"{getattr(result, 'model', 'flight')}: trajectory and attitude")
    if path is not None:
        fig.savefig(path, dpi=120)
    return fig


__all__ = ["plot_trajectory_3d", "trajectory_html"]
