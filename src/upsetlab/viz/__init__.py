"""Pictures and text reports of results: matplotlib figures and rich terminal tables.

Both work on plain result objects (duck-typed), so this layer imports no analysis:
:func:`plot_branch`, :func:`plot_envelope`, :func:`save_all` (:mod:`.plots`, matplotlib loaded
on first use), :func:`print_branch` (:mod:`.report`), and the 3D views of a flight
:func:`plot_trajectory_3d` and :func:`trajectory_html` (:mod:`.trajectory3d`: an animated,
self-contained HTML file).
"""

from importlib import import_module

_LAZY = {
    "plot_branch": "upsetlab.viz.plots",
    "plot_envelope": "upsetlab.viz.plots",
    "save_all": "upsetlab.viz.plots",
    "print_branch": "upsetlab.viz.report",
    "plot_trajectory_3d": "upsetlab.viz.trajectory3d",
    "trajectory_html": "upsetlab.viz.trajectory3d",
}


def __getattr__(name: str):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'upsetlab.viz' has no attribute {name!r}")
    return getattr(import_module(module), name)


__all__ = sorted(_LAZY)
