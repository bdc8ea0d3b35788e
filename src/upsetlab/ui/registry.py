"""The page registry: ``@page(path, title, order)`` registers a page builder.

A page is a function ``build(ctx: UiContext) -> None`` that creates its content with NiceGUI
elements; the app calls it inside the shared layout (header with the navigation built from this
registry, the page title, a content column), once per visit, with a per-visit context
(:meth:`UiContext.for_request`: the query parameters, already screened). This module imports no
NiceGUI, so registering is cheap and plug-ins can register from any module.

Example::

    from upsetlab.ui.registry import page

    @page("/trim", "Trim", order=30)
    def build(ctx):
        from nicegui import ui
        ui.label(f"models: {[m.name for m in ctx.models()]}")
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

from upsetlab.errors import InputError

if TYPE_CHECKING:
    from upsetlab.ui.context import UiContext

Builder = Callable[["UiContext"], None]

_PATH = re.compile(r"^/([a-z0-9][a-z0-9_-]*(/[a-z0-9][a-z0-9_-]*)*)?$")


@dataclass(frozen=True)
class PageInfo:
    """One registered page.

    Attributes
    ----------
    path
        URL path, ``/`` or ``/name[/sub]`` (lower-case letters, digits, ``-``, ``_``).
    title
        Shown in the navigation and as the page heading.
    order
        Position in the navigation (ascending; ties by path).
    build
        ``build(ctx) -> None``.
    nav
        Listed in the navigation header (default True).
    module
        The module that defined it (for messages).
    """

    path: str
    title: str
    order: int
    build: Builder
    nav: bool = True
    module: str = ""


_PAGES: dict[str, PageInfo] = {}


def page(
    path: str, title: str, order: int = 100, *, nav: bool = True
) -> Callable[[Builder], Builder]:
    """Register ``build(ctx)`` as the page at ``path``.

    Parameters
    ----------
    path
        URL path (``/`` or ``/name``); registering one path twice from two different
        functions is an error (the same function again, e.g. a module re-imported, replaces it).
    title
        Navigation label and heading.
    order
        Navigation position: home 0, models 10, wizard 20, analyses 30-70, results 80, jobs 90.
    nav
        List it in the header (False for pages reached by link only).

    Raises
    ------
    InputError
        A malformed path or a path already taken by another page.
    """
    if not isinstance(path, str) or not _PATH.match(path):
        raise InputError(f"page path: {path!r} is not '/' or '/name' (lower-case, digits, - _)")

    def register(build: Builder) -> Builder:
        module = getattr(build, "__module__", "")
        old = _PAGES.get(path)
        if old is not None and (old.module, old.build.__qualname__) != (
            module,
            getattr(build, "__qualname__", ""),
        ):
            raise InputError(f"page path: {path!r} is already registered by {old.module}")
        _PAGES[path] = PageInfo(path, str(title), int(order), build, nav, module)
        return build

    return register


def pages() -> list[PageInfo]:
    """Every registered page, in navigation order."""
    return sorted(_PAGES.values(), key=lambda p: (p.order, p.path))


def get(path: str) -> PageInfo | None:
    """The page registered at ``path`` or None."""
    return _PAGES.get(path)


def unregister(path: str) -> None:
    """Forget a page (tests)."""
    _PAGES.pop(path, None)


__all__ = ["Builder", "PageInfo", "get", "page", "pages", "unregister"]
