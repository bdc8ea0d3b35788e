"""Command-line interface: ``upsetlab models|simulate|trim|continue|envelope|demo ...``.

The only part of upsetlab that knows typer and rich tables: one module per command group, each
with a ``register(app)``; the library never imports this package. Every command takes
``--json`` for machine-readable output (angles in radians, names as in the spec) and
``--debug`` for a traceback on error. Bad input prints one line and exits with code 2; every
:class:`~upsetlab.errors.UpsetlabWarning` raised during a command is printed as one
``warning: ...`` line on stderr.
"""

from __future__ import annotations

import importlib
import os
import sys
import warnings

import typer

from upsetlab.errors import UpsetlabError, UpsetlabWarning

app = typer.Typer(
    name="upsetlab",
    help="Nonlinear modeling and analysis of normal and impaired aircraft (loss-of-control).",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

#: Command-group modules, in the order their commands appear in ``--help``.
GROUPS = (
    "models", "simulate", "trim", "continuation", "envelope", "identify", "compare", "scenario",
    "demo", "control", "exchange", "db", "ui",
)  # fmt: skip

for _name in GROUPS:
    importlib.import_module(f"upsetlab.cli.{_name}").register(app)


def _register_plugins() -> None:
    """Command groups of ``upsetlab.cli`` plug-ins; a broken one is one warning line."""
    from upsetlab import plugins

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", UpsetlabWarning)
        plugins.register_cli(app)
    for w in caught:
        typer.echo(f"warning: {w.message}", err=True)


_register_plugins()


def _show_warning(message, category, filename, lineno, file=None, line=None) -> None:
    if issubclass(category, UpsetlabWarning):
        typer.echo(f"warning: {message}", err=True)
    else:
        _default_showwarning(message, category, filename, lineno, file, line)


_default_showwarning = warnings.showwarning


def main(argv: list[str] | None = None) -> None:
    """Entry point: run the app, turning upsetlab errors into one line and exit code 2."""
    args = list(sys.argv[1:] if argv is None else argv)
    debug = "--debug" in args
    db = args[args.index("--db") + 1] if "--db" in args[:-1] else None
    db = next((a.split("=", 1)[1] for a in args if a.startswith("--db=")), db)
    saved_db = os.environ.get("UPSETLAB_DB")
    if db is not None:  # --db URL: the store for this command (model names, --save, db ...)
        os.environ["UPSETLAB_DB"] = db
    try:
        _run(args, debug)
    finally:
        if db is not None:
            if saved_db is None:
                os.environ.pop("UPSETLAB_DB", None)
            else:
                os.environ["UPSETLAB_DB"] = saved_db


def _run(args: list[str], debug: bool) -> None:
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("default", UpsetlabWarning)  # each distinct message once
            warnings.showwarning = _show_warning
            rc = app(args=args, standalone_mode=False)
    except UpsetlabError as exc:
        if debug:
            raise
        typer.echo(f"error: {exc}", err=True)
        raise SystemExit(2) from None
    except (typer.Abort, KeyboardInterrupt):
        typer.echo("aborted", err=True)
        raise SystemExit(130) from None
    except Exception as exc:  # click usage errors and unexpected failures
        if type(exc).__name__ == "Exit" and hasattr(exc, "exit_code"):
            raise SystemExit(exc.exit_code) from None
        if hasattr(exc, "format_message") and hasattr(exc, "exit_code"):  # click usage error
            if debug:
                raise
            typer.echo(f"error: {exc.format_message()}", err=True)
            raise SystemExit(2) from None
        if debug:
            raise
        typer.echo(f"internal error: {type(exc).__name__}: {exc} (run with --debug for details)",
                   err=True)  # fmt: skip
        raise SystemExit(1) from None
    if isinstance(rc, int) and rc:  # typer.Exit(code) is returned, not raised, here
        raise SystemExit(rc)


if __name__ == "__main__":  # pragma: no cover
    main()
