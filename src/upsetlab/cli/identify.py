"""Command ``upsetlab identify``: multivariate orthogonal-function modeling from a CSV file."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from upsetlab.cli.common import (
    DbOpt,
    SaveOpt,
    TagOpt,
    command_inputs,
    echo_json,
    output_path,
    save_results,
)
from upsetlab.errors import InputError


def _orders(text: str) -> dict[str, int] | int:
    """``alpha=4,elevator=2`` (or one integer for every input)."""
    text = text.strip()
    if not text:
        raise InputError(
            "--max-order: give NAME=ORDER pairs (e.g. alpha=4,elevator=2) or one integer"
        )
    if "=" not in text:
        return _int(text, "--max-order")
    out: dict[str, int] = {}
    for item in text.split(","):
        if not item.strip():
            continue
        if "=" not in item:
            raise InputError(f"--max-order: {item!r} is not NAME=ORDER (e.g. alpha=4)")
        name, value = (s.strip() for s in item.split("=", 1))
        if name in out:
            raise InputError(f"--max-order: {name!r} is given twice (expected each input once)")
        out[name] = _int(value, f"--max-order {name}")
    return out


def _int(text: str, field: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise InputError(f"{field}: {text!r} is not a whole number") from None
    if v < 0:
        raise InputError(f"{field}: {v} is negative (expected an order >= 0)")
    return v


def register(app: typer.Typer) -> None:
    """Add ``identify`` to the main app."""

    @app.command("identify")
    def identify_cmd(
        data: Annotated[Path, typer.Argument(help="CSV file with a header row.")],
        target: Annotated[str, typer.Option("--target", help="Column to model, e.g. CZ.")],
        inputs: Annotated[
            str, typer.Option("--inputs", help="Input columns, e.g. alpha,elevator.")
        ],
        max_order: Annotated[str, typer.Option("--max-order", help="e.g. alpha=4,elevator=2.")],
        max_total_order: Annotated[int | None, typer.Option("--max-total-order")] = None,
        seed: Annotated[
            str | None, typer.Option("--seed", help="Input every term contains.")
        ] = None,
        method: Annotated[
            str, typer.Option("--method", help="classic (SIDPAC offit), classic-refit or forward.")
        ] = "classic",
        penalty: Annotated[
            str, typer.Option("--penalty", help="functions or terms.")
        ] = "functions",
        noise_variance: Annotated[float | None, typer.Option("--noise-variance")] = None,
        weights: Annotated[str | None, typer.Option("--weights", help="Weight column.")] = None,
        plot: Annotated[
            Path | None, typer.Option("--plot", help="PSE curve and residuals (PNG).")
        ] = None,
        component: Annotated[
            Path | None, typer.Option("--component", help="Write the polynomial component (YAML).")
        ] = None,
        save: SaveOpt = False,
        tag: TagOpt = None,
        db: DbOpt = None,
        json_out: Annotated[bool, typer.Option("--json", help="Print JSON.")] = False,
        debug: Annotated[bool, typer.Option("--debug", help="Show a traceback on error.")] = False,
    ) -> None:
        """Identify a polynomial model of TARGET from CSV data (Morelli's multivariate orthogonal
        functions, terms chosen by predicted squared error)."""
        opts = command_inputs(locals())
        from upsetlab.ident import identify_from_csv

        if method not in ("classic", "classic-refit", "forward"):
            raise InputError(
                f"--method: {method!r} is unknown (expected classic, classic-refit or forward)"
            )
        if penalty not in ("functions", "terms"):
            raise InputError(f"--penalty: {penalty!r} is unknown (expected functions or terms)")
        from upsetlab.model.inputs import PLOT_SUFFIXES

        output_path(plot, "--plot", PLOT_SUFFIXES)
        output_path(component, "--component", (".yaml", ".yml", ".json"))
        if max_total_order is not None and max_total_order < 0:
            raise InputError(f"--max-total-order: {max_total_order} (expected an order >= 0)")
        if noise_variance is not None and not noise_variance > 0:
            raise InputError(f"--noise-variance: {noise_variance} (expected a positive number)")
        names = [s.strip() for s in inputs.split(",") if s.strip()]
        if not names:
            raise InputError("--inputs: give at least one input column")
        for i, n in enumerate(names):
            if n in names[:i]:
                raise InputError(f"--inputs: {n!r} is given twice (expected each column once)")
        res = identify_from_csv(
            data,
            target,
            names,
            _orders(max_order),
            max_total_order=max_total_order,
            seed=seed,
            method=method,
            penalty=penalty,
            noise_variance=noise_variance,
            weights=weights,
        )
        save_results(save, tag, db, [res], inputs=opts)
        if plot is not None:
            import matplotlib

            matplotlib.use("Agg", force=False)
            axes = res.plot()
            first = axes[0] if hasattr(axes, "__getitem__") else axes
            first.figure.savefig(plot, dpi=120)
        if component is not None:
            import yaml

            comp = res.to_component(name=target)
            component.write_text(
                yaml.safe_dump(comp.model_dump(mode="json", exclude_none=True), sort_keys=False)
            )
        if json_out:
            echo_json(res.to_dict())
            return
        _print(res, target)

    return None


def _print(res, target: str) -> None:
    from rich.console import Console
    from rich.table import Table

    from upsetlab.ident import format_term

    console = Console()
    t = Table(title=f"{target}: {len(res.terms)} terms selected")
    for col in ("term", "coefficient", "std. error"):
        t.add_column(col, justify="right")
    se = getattr(res, "standard_errors", None)
    for i, (term, c) in enumerate(zip(res.terms, res.coefficients, strict=True)):
        t.add_row(format_term(term), f"{c:.6g}", "" if se is None else f"{se[i]:.3g}")
    console.print(t)
    console.print(
        f"R^2 = {res.r2:.6f}, fit error = {res.fit_error_percent:.3f} % of rms, N = {res.n_points}"
    )
    pse = list(res.pse_curve)
    k = min(range(len(pse)), key=lambda i: pse[i]) if pse else 0
    shown = ", ".join(f"{v:.3g}" for v in pse[: min(len(pse), 20)])
    console.print(f"PSE curve (first {min(len(pse), 20)}): {shown}; minimum at {k} functions")
