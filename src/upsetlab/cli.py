"""Command-line interface: ``upsetlab models|simulate|schema|demo ...``.

Every command takes ``--json`` for machine-readable output (angles in radians, names as in the
spec) and ``--debug`` for a traceback on error. Bad input prints one line and exits with code 2.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path
from typing import Annotated, Any

import typer

from upsetlab.errors import InputError, UpsetlabError
from upsetlab.modifications import apply_modifications, parse_assignments

app = typer.Typer(
    name="upsetlab",
    help="Nonlinear modeling and analysis of normal and impaired aircraft (loss-of-control).",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
models_app = typer.Typer(
    help="List and inspect the built-in aircraft models.", no_args_is_help=True
)
app.add_typer(models_app, name="models")

JsonOpt = Annotated[bool, typer.Option("--json", help="Print JSON (angles in radians).")]
DebugOpt = Annotated[bool, typer.Option("--debug", help="Show a traceback on error.")]


def _echo_json(data: Any) -> None:
    from upsetlab.results import to_json

    typer.echo(to_json(data))


@models_app.command("list")
def models_list(json_out: JsonOpt = False, debug: DebugOpt = False) -> None:
    """List the built-in models (reference-data models only when the data is present)."""
    from upsetlab.catalog import entries

    rows = [{"name": e.name, "kind": e.kind, "description": e.description} for e in entries()]
    if json_out:
        _echo_json(rows)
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
    latex: Annotated[bool, typer.Option("--latex", help="Print the equations as LaTeX.")] = False,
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
        ],  # fmt: skip
        "engines": [
            {"name": g.name, "thrust_model": g.thrust.kind, "state": g.state} for g in spec.engines
        ],  # fmt: skip
        "aerodynamics": {
            "axes": spec.aerodynamics.axes,
            "components": {
                k: [c.kind for c in v] for k, v in spec.aerodynamics.coefficients.items()
            },
        },
        **model.describe(),
    }
    if json_out:
        _echo_json(info)
        return
    from rich.console import Console
    from rich.pretty import Pretty

    Console().print(Pretty(info))


@app.command()
def simulate(
    model: Annotated[str, typer.Argument(help="Model name or spec file.")],
    initial: Annotated[
        str, typer.Option(help="Initial state, e.g. 'V=502,alpha=0.03691,h=0'.")
    ] = "",
    controls: Annotated[
        str, typer.Option(help="Constant commands, e.g. 'elevator=-0.76deg'.")
    ] = "",
    duration: Annotated[float, typer.Option(help="Simulated time, s.")] = 10.0,
    dt: Annotated[float, typer.Option(help="Step (rk4) or output interval, s.")] = 0.01,
    method: Annotated[str, typer.Option(help="rk4, RK45, DOP853, LSODA, Radau, BDF.")] = "rk4",
    stuck: Annotated[str, typer.Option(help="Stuck effectors, e.g. 'aileron=5deg'.")] = "",
    set_: Annotated[str, typer.Option("--set", help="Parameters, e.g. 'xcg=0.30,mass=600'.")] = "",
    csv: Annotated[Path | None, typer.Option(help="Write the channels to a CSV file.")] = None,
    jit: Annotated[bool, typer.Option("--jit", help="Compile the RK4 loop to C (long runs).")] = (
        False
    ),
    json_out: JsonOpt = False,
    debug: DebugOpt = False,
) -> None:
    """Simulate a model open loop from an initial state with constant commands."""
    from upsetlab.catalog import load_spec
    from upsetlab.model.compiled import compile_model
    from upsetlab.sim import simulate as run

    if not (math.isfinite(duration) and duration > 0):
        raise InputError(f"--duration: {duration} is not a positive number of seconds")
    spec, params = apply_modifications(load_spec(model), stuck, set_)
    cm = compile_model(spec)
    x0 = parse_assignments(initial, "--initial")
    u = parse_assignments(controls, "--controls")
    n_steps = duration / dt if dt > 0 else 0
    progress = None
    if n_steps > 20000 and not json_out:
        from rich.progress import Progress

        bar = Progress(transient=True)
        task = bar.add_task("simulating", total=1.0)
        bar.start()

        def progress(frac: float) -> None:
            bar.update(task, completed=frac)

    try:
        res = run(
            cm, x0, u, duration, dt=dt, method=method, params=params, progress=progress, jit=jit
        )
    finally:
        if progress is not None:
            bar.stop()
    if csv is not None:
        res.to_csv(csv)
    if json_out:
        _echo_json({"time": res.time, "channels": res.channels, "stop_reason": res.stop_reason})
        return
    _print_summary(res)


def _print_summary(res) -> None:
    from rich.console import Console
    from rich.table import Table

    s = res.summary()
    table = Table(title=f"{res.model}: {s['duration']:.3g} s, {res.method} ({s['stop_reason']})")
    for col in ("channel", "initial", "final", "min", "max"):
        table.add_column(col, justify="right")
    for k in s["initial"]:
        scale, unit = (
            (180 / math.pi, " deg") if k in ("alpha", "beta", "theta", "phi", "psi") else (1, "")
        )
        if k == "q":
            scale, unit = 180 / math.pi, " deg/s"
        table.add_row(
            k + unit, *(f"{s[w][k] * scale:.5g}" for w in ("initial", "final", "min", "max"))
        )
    Console().print(table)
    typer.echo(f"wall time {res.wall_seconds * 1e3:.1f} ms "
               f"({s['duration'] / max(res.wall_seconds, 1e-9):.0f}x real time)")  # fmt: skip


@app.command()
def schema(debug: DebugOpt = False) -> None:
    """Print the JSON Schema of aircraft spec files (upsetlab.aircraft/1)."""
    from upsetlab.model.spec import AircraftSpec

    _echo_json(AircraftSpec.json_schema())


def _register_optional_commands() -> None:
    """Commands of the analysis layers (each module adds its own to ``app``)."""
    import importlib

    for mod in ("upsetlab.cli_analysis", "upsetlab.cli_ident", "upsetlab.cli_bifurcation"):
        try:
            module = importlib.import_module(mod)
        except ModuleNotFoundError as exc:
            if exc.name != mod:
                raise
            continue
        module.register(app)


_register_optional_commands()


def main(argv: list[str] | None = None) -> None:
    """Entry point: run the app, turning upsetlab errors into one line and exit code 2."""
    args = list(sys.argv[1:] if argv is None else argv)
    debug = "--debug" in args
    try:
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
