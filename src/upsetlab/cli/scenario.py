"""Commands ``upsetlab scenario run FILE`` and ``upsetlab sweep FILE --vary ...``."""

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
    echo_json,
    output_path,
    save_results,
    store_models,
)
from upsetlab.errors import InputError


def register(app: typer.Typer) -> None:
    """Add ``scenario`` and ``sweep`` to the main app."""
    scenario_app = typer.Typer(help="Upset and recovery scenarios.", no_args_is_help=True)
    app.add_typer(scenario_app, name="scenario")

    @scenario_app.command("run")
    def run_cmd(
        file: Annotated[Path, typer.Argument(help="Scenario file (YAML, upsetlab.scenario/1).")],
        plot: Annotated[Path | None, typer.Option("--plot", help="Time histories (PNG).")] = None,
        html: Annotated[
            Path | None, typer.Option("--html", help="Animated 3D view (self-contained HTML).")
        ] = None,
        save: SaveOpt = False,
        tag: TagOpt = None,
        db: DbOpt = None,
        json_out: JsonOpt = False,
        debug: DebugOpt = False,
    ) -> None:
        """Run a scenario: trim, upset, failures and pilot inputs on a timeline; metrics."""
        from upsetlab.scenario.runner import run_scenario
        from upsetlab.scenario.spec import Scenario

        output_path(plot, "--plot", (".png", ".pdf", ".svg"))
        output_path(html, "--html", (".html", ".htm"))
        sc = Scenario.load(file)
        store_models(db)
        res = run_scenario(sc, controllers=stored_controllers(sc, db))
        save_results(save, tag, db, [res], inputs={"file": str(file), "scenario": sc.to_dict()})
        if plot is not None:
            import matplotlib

            matplotlib.use("Agg")
            res.plot(path=plot)
        if html is not None:
            res.html(html)
        if json_out:
            d = res.to_dict()
            d.pop("channels")
            d.pop("time")
            echo_json(d)
            return
        _print(res, plot, html)
        if not res.success:
            raise SystemExit(1)

    @app.command("sweep")
    def sweep_cmd(
        file: Annotated[Path, typer.Argument(help="Scenario file.")],
        vary: Annotated[
            list[str],
            typer.Option(
                "--vary",
                help="NAME=lo:hi:n, NAME=a,b,c, NAME=uniform(lo,hi), "
                "NAME=normal(m,s); NAME a field path or failure.time/position.",
            ),
        ],  # fmt: skip
        samples: Annotated[int, typer.Option("--samples", help="Random draws.")] = 0,
        seed: Annotated[int, typer.Option("--seed", help="Seed of the sweep.")] = 0,
        scheduler: Annotated[
            str | None,
            typer.Option("--scheduler", help="'local' (a LocalCluster) or a Dask address."),
        ] = None,
        workers: Annotated[int | None, typer.Option("--workers", help="Local workers.")] = None,
        out: Annotated[Path | None, typer.Option("--out", help="Results (.parquet).")] = None,
        save: SaveOpt = False,
        tag: TagOpt = None,
        db: DbOpt = None,
        json_out: JsonOpt = False,
        debug: DebugOpt = False,
    ) -> None:
        """Run a scenario over a grid or a Monte Carlo sample of its fields; a tidy table."""
        from rich.console import Console
        from rich.progress import Progress

        from upsetlab.scenario.cases import ScenarioCase
        from upsetlab.scenario.spec import Scenario
        from upsetlab.scenario.sweep import Sweep, parse_vary, run_sweep

        output_path(out, "--out", (".parquet",))
        if workers is not None and workers < 1:
            raise InputError(f"--workers: {workers} is not a positive whole number")
        from upsetlab.model.inputs import check_count
        from upsetlab.scenario.sweep import MAX_CASES

        check_count(samples, "--samples", low=0, high=MAX_CASES)
        grid, sample = {}, {}
        for item in vary:
            try:
                kind, part = parse_vary(item)
            except InputError as exc:  # name the option and the item
                msg = str(exc)
                raise InputError(msg if msg.startswith("--vary") else f"--vary {item!r}: {msg}"
                                 ) from None  # fmt: skip
            target = grid if kind == "grid" else sample
            dup = set(part) & (set(grid) | set(sample))
            if dup:
                raise InputError(f"--vary: {sorted(dup)[0]!r} is given twice")
            target.update(part)
        sw = Sweep(grid=grid, sample=sample, samples=samples, seed=seed)
        sc = Scenario.load(file)
        store_models(db)
        case = ScenarioCase(sc, list(grid) + list(sample), stored_controllers(sc, db))
        err = Console(stderr=True)
        with Progress(console=err, transient=True, disable=json_out) as bar:
            task = bar.add_task(f"{sw.size} cases", total=1.0)
            res = run_sweep(case, sw, scheduler=scheduler, n_workers=workers,
                            progress=lambda f: bar.update(task, completed=f),
                            extra_hash=sc.to_dict())  # fmt: skip
        save_results(save, tag, db, [res], inputs={"file": str(file), "vary": list(vary),
                                                   "scenario": sc.to_dict()})  # fmt: skip
        if out is not None:
            res.to_parquet(out)
        if json_out:
            echo_json(res.to_dict())
            return
        t = res.table
        ok = t[t["status"] == 0]
        typer.echo(f"{len(t)} cases ({res.scheduler}, {res.n_workers} worker(s)) in "
                   f"{res.wall_seconds:.1f} s; ran {len(ok)}, passed "
                   f"{int(ok['success'].sum()) if len(ok) else 0}")  # fmt: skip
        if len(ok):
            typer.echo(f"altitude lost: median {ok['altitude_lost'].median():.4g} ft, max "
                       f"{ok['altitude_lost'].max():.4g} ft; ground contact in "
                       f"{int(ok['ground_contact'].sum())} cases")  # fmt: skip
        for msg in t.loc[t["status"] != 0, "message"].unique()[:3]:
            typer.echo(f"failed case: {msg}")
        if out is not None:
            typer.echo(f"table written to {out}")


def stored_controllers(sc, db: str | None) -> dict:
    """The regulators a scenario names by ``store: <id>``, read from the result store."""
    specs = [sc.controller] + [e.engage or e.reconfigure for e in sc.timeline]
    ids = sorted({c.store for c in specs if c is not None and c.store is not None})
    if not ids:
        return {}
    from upsetlab.cli.common import open_store
    from upsetlab.control import ScheduledRegulator

    out = {}
    with open_store(db) as st:
        for rid in ids:
            obj = st.load(rid)
            if not isinstance(obj, ScheduledRegulator):
                raise InputError(
                    f"controller store: {rid!r} is a {type(obj).__name__}, not a "
                    "controller (save one with `upsetlab control design --save`)"
                )
            out[rid] = obj
    return out


def _print(res, plot, html) -> None:
    from rich.console import Console
    from rich.table import Table

    m = res.metrics
    con = Console()
    t = Table(title=f"{res.name} ({res.model}): {res.stop_reason}")
    t.add_column("metric")
    t.add_column("value", justify="right")
    deg = 180 / math.pi

    def fmt(v, k=1.0, unit=""):
        return "-" if v is None else f"{v * k:.4g}{unit}"

    rows = [
        ("altitude lost", fmt(m.altitude_lost, 1, " ft")),
        ("time to recover", fmt(m.time_to_recover, 1, " s") if m.recovered else "not recovered"),
        ("peak alpha", fmt(m.peak_alpha, deg, " deg")),
        ("peak sideslip", fmt(m.peak_beta, deg, " deg")),
        ("peak bank", fmt(m.peak_bank, deg, " deg")),
        ("load factor", f"{m.n_z_min:.3g} .. {m.n_z_max:.3g} g"),
        ("airspeed", f"{m.airspeed_min:.4g} .. {m.airspeed_max:.4g} ft/s"),
        ("ground contact", fmt(m.ground_contact_time, 1, " s") if m.ground_contact else "no"),
    ]
    rows += [(f"saturated: {k}", f"{v:.3g} s") for k, v in m.saturation_time.items() if v > 0]
    rows += [(f"outside range: {k}", f"{v:.3g} s")
             for k, v in m.outside_identified_range.items() if v > 0]  # fmt: skip
    for r in rows:
        t.add_row(*r)
    con.print(t)
    for e in res.events:
        con.print(f"event t = {e['t']:g} s: {e['kind']} {e['detail']}")
    if m.passed is not None:
        con.print("passed" if m.passed else "failed: " + "; ".join(m.failures))
    for p in (plot, html):
        if p is not None:
            con.print(f"written: {p}")
