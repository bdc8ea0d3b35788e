"""Command ``upsetlab ui``: serve the web front end (NiceGUI) on 127.0.0.1 by default.

A non-local ``--host`` needs an access token: ``--token T`` (or ``UPSETLAB_UI_TOKEN``); without
one a random token is generated and printed (a warning line), and every request must carry it
(the printed address does, once; a cookie afterwards).
"""

from __future__ import annotations

import os
import secrets
import socket
from typing import Annotated

import typer

from upsetlab.cli.common import DbOpt
from upsetlab.errors import InputError

INSTALL_HINT = "the web UI needs NiceGUI and plotly: pip install 'upsetlab[ui]'"


def free_port(host: str = "127.0.0.1") -> int:
    """A TCP port free on ``host`` right now."""
    fam = socket.AF_INET6 if ":" in host else socket.AF_INET
    with socket.socket(fam, socket.SOCK_STREAM) as s:
        s.bind((host.strip("[]"), 0))
        return int(s.getsockname()[1])


def register(app: typer.Typer) -> None:
    """Add ``ui`` to the main app."""

    @app.command("ui")
    def ui_cmd(
        port: Annotated[int, typer.Option("--port", help="TCP port (0: any free port).")] = 8080,
        host: Annotated[
            str, typer.Option("--host", help="Address to bind (default local only).")
        ] = "127.0.0.1",
        db: DbOpt = None,
        token: Annotated[
            str | None,
            typer.Option(
                "--token",
                envvar="UPSETLAB_UI_TOKEN",
                help="Access token every client must give (required for a non-local --host).",
            ),
        ] = None,
        upload_limit: Annotated[
            float, typer.Option("--upload-limit-mb", help="Largest upload accepted, MiB.")
        ] = 5.0,
    ) -> None:
        """Serve the web front end: model wizard, analyses, results browser."""
        import importlib.util

        from upsetlab.ui.security import is_local

        if (
            importlib.util.find_spec("nicegui") is None
            or importlib.util.find_spec("plotly") is None
        ):
            raise InputError(INSTALL_HINT)
        if not 0 <= port <= 65535:
            raise InputError(f"--port: {port} is not a TCP port (0..65535)")
        if not upload_limit > 0:
            raise InputError(f"--upload-limit-mb: {upload_limit} is not a positive size")
        if token is not None and len(token) < 16:
            raise InputError(
                "--token: give at least 16 characters (e.g. from "
                "`python -c 'import secrets; print(secrets.token_urlsafe())'`)"
            )
        if token is not None and not all(c.isalnum() or c in "-_." for c in token):
            raise InputError("--token: use letters, digits, - _ . only (it goes in an address)")
        if not is_local(host) and token is None:
            token = secrets.token_urlsafe(24)
            typer.echo(f"warning: --host {host} is reachable from other machines; generated an "
                       "access token (give --token to choose one): use the address below",
                       err=True)  # fmt: skip
        if port == 0:
            port = free_port(host if is_local(host) else "0.0.0.0")
        if db is not None:
            os.environ["UPSETLAB_DB"] = db
        from upsetlab.ui.app import run

        run(host=host, port=port, db_url=db, token=token,
            upload_limit=int(upload_limit * 1024 * 1024))  # fmt: skip
