"""The web front end (NiceGUI): model wizard, analysis pages, results browser.

``upsetlab ui`` serves it (:mod:`upsetlab.cli.ui`); see ``docs/ui.md``. The interface for pages:

* :func:`upsetlab.ui.registry.page` - ``@page(path, title, order)`` registers
  ``build(ctx: UiContext) -> None``, which creates the page's content with NiceGUI elements
  inside the shared layout (:func:`upsetlab.ui.app.layout`);
* :class:`upsetlab.ui.context.UiContext` - the store, the job runner, the upload limit, the
  visit's screened query parameters (``ctx.param``), safe model names (``ctx.models()``,
  ``ctx.resolve_spec(name)``, ``ctx.resolve_model(name)``: built-in and stored names only);
* :class:`upsetlab.ui.jobs.JobRunner` - ``ctx.jobs.submit(fn, *args, title=...)`` runs
  ``fn(progress, *args)`` in a child process (``job.status/progress/message/result``,
  ``job.cancel()``); job functions live in modules that do not import NiceGUI
  (``upsetlab.ui.tasks``);
* :mod:`upsetlab.ui.widgets` - ``error_box``, ``model_select``, ``job_panel``,
  ``download_button``, ``plot`` (shared looks and test ids).

This package imports no NiceGUI at import time (only :mod:`app`, :mod:`widgets` and the pages
do), so job processes and the CLI stay light.
"""

from upsetlab.ui.context import UiContext
from upsetlab.ui.registry import page, pages

__all__ = ["UiContext", "page", "pages"]
