"""``upsetlab example-kinds MODEL``: the component kinds of each coefficient of a model."""

from __future__ import annotations

from typing import Annotated

import typer


def register(app: typer.Typer) -> None:
    @app.command("example-kinds")
    def example_kinds(
        model: Annotated[str, typer.Argument(help="Model name or spec file.")],
    ) -> None:
        """(example plug-in) List the aerodynamic component kinds of a model."""
        from upsetlab.catalog import load_spec

        spec = load_spec(model)
        for coef, comps in spec.aerodynamics.coefficients.items():
            typer.echo(f"{coef}: {', '.join(c.kind for c in comps) or '-'}")
