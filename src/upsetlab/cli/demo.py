"""Command ``upsetlab demo``: the README's main job.

The GTM in level flight from 100 ft/s down through the stall and back (the counterpart of the
paper's Figures 2 and 3); the work is :func:`upsetlab.bifurcation.demo.run_demo`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from upsetlab.cli.common import (
    DbOpt,
    DebugOpt,
    JsonOpt,
    SaveOpt,
    TagOpt,
    save_results,
    store_models,
)


def register(app: typer.Typer) -> None:
    """Add ``demo`` to the main app."""

    @app.command("demo")
    def demo_cmd(
        out: Annotated[Path, typer.Option("--out", help="Folder for the plots.")] = Path(
            "upsetlab-demo"
        ),
        model: Annotated[str, typer.Option("--model", help="Model (default: shipped gtm).")] = (
            "gtm"
        ),
        save: SaveOpt = False,
        tag: TagOpt = None,
        db: DbOpt = None,
        json_out: JsonOpt = False,
        debug: DebugOpt = False,
    ) -> None:
        """The main job: the GTM in level flight from 100 ft/s down through stall and back
        (the paper's Figures 2 and 3), with special points, diagnosis and limits reached."""
        from upsetlab.bifurcation.demo import run_demo
        from upsetlab.model.inputs import check_output_folder

        check_output_folder(out, "--out")
        store_models(db)
        results: list = []
        run_demo(model=model, out=out, json_out=json_out, results=results)
        if save or tag:
            from upsetlab.catalog import load_model

            spec = load_model(model).spec
            save_results(save, tag, db, results, model=model, spec=spec,
                         inputs={"command": "demo", "model": model})  # fmt: skip
