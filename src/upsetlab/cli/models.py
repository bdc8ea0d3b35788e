"""Commands ``upsetlab models list|show`` and ``upsetlab schema``."""

from __future__ import annotations

from typing import Annotated

import typer

from upsetlab.cli.common import DebugOpt, JsonOpt, echo_json


def register(app: typer.Typer) -> None:
    """Add ``models`` and ``schema`` to the main app."""
    models_app = typer.Typer(
        help="List and inspect the built-in aircraft models.", no_args_is_help=True
    )
    app.add_typer(models_app, name="models")

    @models_app.command("list")
    def models_list(json_out: JsonOpt = False, debug: DebugOpt = False) -> None:
        """List the built-in models (reference-data models only when the data is present)."""
        from upsetlab.catalog import entries

        rows = [{"name": e.name, "kind": e.kind, "description": e.description} for e in entries()]
        if json_out:
            echo_json(rows)
            return
        from rich.console import Console
        from rich.table import Table

        table = Table(title="upsetlab models")
        for col in ("name", "kind", "description"):
            table.add_column(col)
        for r in rows:
            table.add_row(r["name"], r["kind"], r["description"])
        Console().print(table)

    @models_app.command("show")
    def models_show(
        name: Annotated[str, typer.Argument(help="Model name or spec file.")],
        json_out: JsonOpt = False,
        latex: Annotated[
            bool, typer.Option("--latex", help="Print the equations as LaTeX.")
        ] = False,
        debug: DebugOpt = False,
    ) -> None:
        """Show a model: mass, geometry, effectors, engines, states, parameters."""
        from upsetlab.catalog import load_model

        model = load_model(name)
        if latex:
            typer.echo(model.equations_latex())
            return
        spec = model.spec
        info = {
            "name": spec.name,
            "description": spec.description,
            "provenance": spec.provenance,
            "mass_slug": spec.mass.mass,
            "inertia": spec.mass.inertia.model_dump(),
            "cg": spec.mass.cg,
            "xcg_fraction": spec.xcg_fraction(),
            "geometry": spec.geometry.model_dump(),
            "effectors": [
                {
                    "name": e.name,
                    "unit": e.unit,
                    "min": e.min,
                    "max": e.max,
                    "state": e.state.model_dump(),
                }
                for e in spec.effectors
            ],
            "engines": [
                {"name": g.name, "thrust_model": g.thrust.kind, "state": g.state}
                for g in spec.engines
            ],
            "aerodynamics": {
                "axes": spec.aerodynamics.axes,
                "components": {
                    k: [c.kind for c in v] for k, v in spec.aerodynamics.coefficients.items()
                },
            },
            **model.describe(),
        }
        if json_out:
            echo_json(info)
            return
        from rich.console import Console
        from rich.pretty import Pretty

        Console().print(Pretty(info))

    @app.command("schema")
    def schema(debug: DebugOpt = False) -> None:
        """Print the JSON Schema of aircraft spec files (upsetlab.aircraft/1)."""
        from upsetlab.model.spec import AircraftSpec

        echo_json(AircraftSpec.json_schema())
