"""The web application: pages from the registry in one layout, the guard, the server.

:func:`create_app` loads the pages (the built-in modules of ``upsetlab.ui.pages``, the
``upsetlab.ui_pages`` plug-ins, and any extra modules named), registers each with NiceGUI inside
the shared layout and installs :class:`~upsetlab.ui.security.Guard`; :func:`run` serves it.
NiceGUI keeps one application per process, so both are called once per process.
"""

import importlib
import importlib.util
import inspect
import logging
import os
import re
import warnings
from collections.abc import Iterable
from contextlib import contextmanager

from starlette.requests import Request

from upsetlab.errors import UpsetlabError, UpsetlabWarning
from upsetlab.ui import registry
from upsetlab.ui.context import DEFAULT_UPLOAD_LIMIT, UiContext
from upsetlab.ui.jobs import JobRunner

#: Page modules of ``upsetlab.ui.pages`` imported by the app (those present).
BUILTIN_PAGES = ("home", "models", "wizard", "trim", "continuation", "envelope", "control",
                 "scenario", "results", "jobs")  # fmt: skip

log = logging.getLogger("upsetlab.ui")
_created: dict = {}


def load_pages(extra: Iterable[str] = ()) -> list[str]:
    """Import the page modules (their ``@page`` decorators register them); names imported.

    Built-in modules that are not there are skipped; the ``upsetlab.ui_pages`` plug-ins are
    registered by :func:`_plugin_pages` (a failing one is one
    :class:`~upsetlab.errors.UpsetlabWarning` and is skipped).
    """
    loaded = []
    for name in BUILTIN_PAGES:
        mod = f"upsetlab.ui.pages.{name}"
        if importlib.util.find_spec(mod) is not None:
            importlib.import_module(mod)
            loaded.append(mod)
    loaded += _plugin_pages()
    for mod in extra:
        importlib.import_module(mod)
        loaded.append(mod)
    return loaded


def _plugin_pages() -> list[str]:
    """Register the ``upsetlab.ui_pages`` plug-ins' pages; their names.

    With :func:`upsetlab.plugins.ui_page_plugins` (name, title, ``build()``): each is served at
    ``/plugins/<name>`` in the shared layout, ``build()`` called with no argument (or with
    the visit's :class:`UiContext` if it takes one). Without it (older plug-in API): an entry
    point that is a module registers its own ``@page`` s on import, a callable
    ``register()`` is called once. A failing plug-in is one warning and is left out.
    """
    from upsetlab import plugins

    names = []
    listed = getattr(plugins, "ui_page_plugins", None)
    if listed is not None:
        for p in listed():
            path = "/plugins/" + re.sub(r"[^a-z0-9_-]", "-", p.name.lower())
            try:
                registry.page(path, p.title, order=200, nav=True)(_plugin_builder(p.build))
            except UpsetlabError as exc:
                warnings.warn(f"plug-in {p.name} failed to load: {exc}", UpsetlabWarning,
                              stacklevel=2)  # fmt: skip
                continue
            names.append(f"plugin:{p.name}")
        return names
    for name, obj in plugins.ui_pages().items():
        try:
            if callable(obj) and not inspect.ismodule(obj):
                obj()
        except Exception as exc:  # noqa: BLE001 - a broken plug-in must not stop the app
            warnings.warn(f"plug-in {name} failed to load: {type(exc).__name__}: {exc}",
                          UpsetlabWarning, stacklevel=2)  # fmt: skip
            continue
        names.append(f"plugin:{name}")
    return names


def _plugin_builder(build):
    """``build(ctx)`` for the registry from a plug-in's ``build()`` (or ``build(ctx)``)."""
    try:
        params = [
            q for q in inspect.signature(build).parameters.values()
            if q.default is q.empty and q.kind in (q.POSITIONAL_ONLY, q.POSITIONAL_OR_KEYWORD)
        ]  # fmt: skip
    except (TypeError, ValueError):
        params = []

    def page_build(ctx: UiContext) -> None:
        build(ctx) if params else build()

    page_build.__qualname__ = f"plugin:{getattr(build, '__qualname__', repr(build))}"
    page_build.__module__ = getattr(build, "__module__", "plugin")
    return page_build


@contextmanager
def layout(info: registry.PageInfo):
    """The frame of every page: header with the navigation, heading, content column."""
    from nicegui import ui

    ui.query("body").classes("bg-grey-1")
    with ui.header().classes("items-center gap-4 bg-blue-grey-9 q-px-md q-py-sm"):
        ui.link("upsetlab", "/").classes("text-h6 text-white no-underline")
        for p in registry.pages():
            if p.nav and p.path != "/":
                link = ui.link(p.title, p.path).classes("text-white no-underline")
                link.props(f'data-testid="nav-{p.path.strip("/") or "home"}"')
                if p.path == info.path:
                    link.classes("text-weight-bold underline")
    with ui.column().classes("w-full max-w-screen-xl mx-auto q-pa-md gap-3") as body:
        if info.path != "/":
            ui.label(info.title).classes("text-h5")
        yield body


def _register(info: registry.PageInfo, ctx: UiContext) -> None:
    from nicegui import ui

    from upsetlab.ui.widgets import error_box

    def show_failure(exc: Exception) -> None:
        if isinstance(exc, UpsetlabError):
            error_box(str(exc).splitlines()[0] if str(exc) else type(exc).__name__,
                      testname="page-error")  # fmt: skip
        else:
            log.exception("page %s failed", info.path)
            error_box(f"internal error: {type(exc).__name__}: {exc}", testname="page-error")

    if inspect.iscoroutinefunction(info.build):

        async def async_page(request: Request) -> None:
            visit = ctx.for_request(request.query_params)
            with layout(info):
                try:
                    await info.build(visit)
                except Exception as exc:  # noqa: BLE001 - shown on the page
                    show_failure(exc)

        ui.page(info.path, title=f"{info.title} - upsetlab")(async_page)
        return

    def sync_page(request: Request) -> None:
        visit = ctx.for_request(request.query_params)
        with layout(info):
            try:
                info.build(visit)
            except Exception as exc:  # noqa: BLE001 - shown on the page
                show_failure(exc)

    ui.page(info.path, title=f"{info.title} - upsetlab")(sync_page)


def create_app(
    ctx: UiContext | None = None,
    *,
    db_url: str | None = None,
    token: str | None = None,
    upload_limit: int = DEFAULT_UPLOAD_LIMIT,
    jobs: JobRunner | None = None,
    extra_pages: Iterable[str] = (),
    local_only: bool = True,
) -> UiContext:
    """Register every page and the guard on NiceGUI's application; the server's context.

    Parameters
    ----------
    ctx
        A ready context (else one is made from the other arguments).
    db_url
        The store (``--db``; default ``UPSETLAB_DB`` or the default file).
    token
        Access token required from every client (None: none).
    upload_limit
        Largest upload in bytes.
    jobs
        The job runner (default: a new :class:`JobRunner`).
    extra_pages
        Further page modules to import (e.g. a test's).
    local_only
        Without a token, answer only requests addressed to localhost / 127.0.0.1 (the
        ``Host`` header; DNS rebinding). ``run`` sets it from the bind address.
    """
    if _created:
        raise RuntimeError("create_app() was already called in this process")
    from nicegui import app

    from upsetlab.ui.security import Guard

    if ctx is None:
        ctx = UiContext(db_url=db_url, jobs=jobs, upload_limit=upload_limit, token=token)
    if ctx.jobs is None:
        ctx.jobs = JobRunner()
    ctx.local_only = local_only
    if ctx.db_url is not None:  # job processes and model lookups see the same store
        os.environ["UPSETLAB_DB"] = ctx.db_url
    load_pages(extra_pages)
    for info in registry.pages():
        _register(info, ctx)
    app.add_middleware(Guard, token=ctx.token, max_body=ctx.upload_limit,
                       local_only=ctx.local_only)  # fmt: skip
    app.on_shutdown(lambda: (ctx.jobs.shutdown(), ctx.close()))
    _created["ctx"] = ctx
    return ctx


def url_of(host: str, port: int, token: str | None = None) -> str:
    """The address to open (``[v6]`` bracketed; the token as ``?token=``)."""
    shown = "127.0.0.1" if host in ("0.0.0.0", "") else host
    if ":" in shown and not shown.startswith("["):
        shown = f"[{shown}]"
    return f"http://{shown}:{port}/" + (f"?token={token}" if token else "")


def _announce_when_listening(host: str, port: int, token: str | None) -> None:
    """Print the address once the port accepts connections (startup hooks run before the bind)."""
    import socket
    import threading
    import time

    def wait_and_print() -> None:
        probe = "127.0.0.1" if host in ("0.0.0.0", "") else ("::1" if host == "::" else host)
        for _ in range(600):
            try:
                with socket.create_connection((probe.strip("[]"), port), timeout=0.5):
                    break
            except OSError:
                time.sleep(0.05)
        print(f"upsetlab ui: serving {url_of(host, port, token)}", flush=True)

    threading.Thread(target=wait_and_print, daemon=True, name="upsetlab-announce").start()


def run(
    host: str = "127.0.0.1",
    port: int = 8080,
    db_url: str | None = None,
    token: str | None = None,
    *,
    upload_limit: int = DEFAULT_UPLOAD_LIMIT,
    extra_pages: Iterable[str] = (),
    announce: bool = True,
) -> None:
    """Serve the app until interrupted; prints ``upsetlab ui: serving URL`` once listening.

    The caller decides whether a bind is allowed (the CLI refuses a non-local host without a
    token); this function serves what it is given.
    """
    from nicegui import app, ui

    from upsetlab.ui.security import is_local

    ctx = create_app(db_url=db_url, token=token, upload_limit=upload_limit,
                     extra_pages=extra_pages, local_only=is_local(host))  # fmt: skip
    if announce:
        app.on_startup(lambda: _announce_when_listening(host, port, ctx.token))
    ui.run(host=host, port=port, title="upsetlab", reload=False, show=False,
           show_welcome_message=False, uvicorn_logging_level="warning", favicon="✈",
           reconnect_timeout=10.0)  # fmt: skip


__all__ = ["BUILTIN_PAGES", "create_app", "layout", "load_pages", "run", "url_of"]
