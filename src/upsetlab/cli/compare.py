"""Command ``upsetlab compare MODEL_A MODEL_B``: fidelity of one model against another.

Coefficient errors over the identified box of ``MODEL_A``, trims of a family of steady motions
with their eigenvalues, and the special points of the level-flight continuation in airspeed on
both models; ``MODEL_B`` is the reference. The work is :mod:`upsetlab.ident.fidelity` and
:mod:`upsetlab.bifurcation.fidelity`.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated

import typer

from upsetlab.cli.common import (
    DbOpt,
    DebugOpt,
    JsonOpt,
    SaveOpt,
    TagOpt,
    command_inputs,
    echo_json,
    save_results,
)


def _fmt(v, digits: int = 3) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f"{v:.{digits}f}"


def register(app: typer.Typer) -> None:
    """Add ``compare`` to the main app."""

    @app.command("compare")
    def compare_cmd(
        model_a: Annotated[str, typer.Argument(help="Model to assess (e.g. gtm).")],
        model_b: Annotated[str, typer.Argument(help="Reference model (e.g. gtm-tables).")],
        points: Annotated[int, typer.Option("--points", help="Random points of the box.")] = (
            20000
        ),
        no_branch: Annotated[
            bool, typer.Option("--no-branch", help="Skip the level-flight continuation.")
        ] = False,
        plot: Annotated[
            Path | None, typer.Option("--plot", help="Folder for the comparison figures.")
        ] = None,
        save: SaveOpt = False,
        tag: TagOpt = None,
        db: DbOpt = None,
        json_out: JsonOpt = False,
        debug: DebugOpt = False,
    ) -> None:
        """Fidelity of MODEL_A against MODEL_B: coefficients, trims and eigenvalues, and the
        special points of the same continuation."""
        opts = command_inputs(locals())
        from rich.console import Console
        from rich.table import Table

        from upsetlab.bifurcation.fidelity import compare_models
        from upsetlab.errors import InputError
        from upsetlab.model.inputs import MAX_COMPARE_POINTS, check_count, check_output_folder

        check_count(points, "--points", low=100, high=MAX_COMPARE_POINTS)
        if plot is not None:
            check_output_folder(plot, "--plot")
        if tag and not save:
            raise InputError("--tag: give --save too (tags label a saved result)")
        rep = compare_models(model_a, model_b, n_points=points, branch=not no_branch)
        save_results(save, tag, db, [rep], inputs=opts)
        paths = rep.plot(plot) if plot is not None else []
        if json_out:
            data = rep.to_dict()
            data["plots"] = [str(p) for p in paths]
            echo_json(data)
            return
        con = Console()
        t = Table(title=f"{rep.model_a} vs {rep.model_b}: coefficients "
                        f"({rep.coefficients.n_points} points of the box)")  # fmt: skip
        for c in ("coefficient", "rms ref", "rms err %", "max err %"):
            t.add_column(c)
        for r in rep.coefficients.rows:
            t.add_row(r["coefficient"], f"{r['rms_reference']:.4g}", f"{r['rms_percent']:.2f}",
                      f"{r['max_percent']:.1f}")  # fmt: skip
        con.print(t)
        t = Table(title=f"trims (d = {rep.model_a} - {rep.model_b}); power = {rep.trims.power}")
        for c in ("kind", "V ft/s", "alpha deg", "d alpha deg", "d power %", "d elev deg",
                  "eig err med", "eig err max"):  # fmt: skip
            t.add_column(c)
        for r in rep.trims.rows:
            ok = r["converged_a"] and r["converged_b"]
            t.add_row(r["kind"], f"{r['V']:.0f}",
                      _fmt(math.degrees(r["alpha_b"]), 2) if r["converged_b"] else "-",
                      _fmt(r["d_alpha_deg"]) if ok else "no trim",
                      _fmt(r["d_power_percent"], 2), _fmt(r["d_elevator_deg"]),
                      _fmt(r["eig_err_median"]), _fmt(r["eig_err_max"]))  # fmt: skip
        con.print(t)
        s = rep.trims.summary()
        con.print(f"eigenvalue error |dl|/(|l|+0.05): median {_fmt(s['eig_err_median'])}, "
                  f"90th percentile {_fmt(s['eig_err_p90'])}, max {_fmt(s['eig_err_max'])} "
                  f"({s['converged']} of {s['cases']} trims on both)")  # fmt: skip
        if rep.branch is not None:
            t = Table(title=f"special points, level flight in V ({rep.model_b} reference)")
            for c in ("kind", "label", f"V {rep.model_b}", f"V {rep.model_a}", "d V",
                      "d alpha deg"):  # fmt: skip
                t.add_column(c)
            for p in rep.branch.pairs:
                t.add_row(p["kind"], p["label"], _fmt(p["mu_b"], 2), _fmt(p["mu_a"], 2),
                          _fmt(p["d_mu"], 2), _fmt(p["d_alpha_deg"], 2))  # fmt: skip
            con.print(t)
        for p in paths:
            con.print(f"wrote {p}")
