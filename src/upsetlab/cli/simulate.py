"""Command ``upsetlab simulate``: open-loop runs from an initial state."""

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
    output_path,
    save_results,
    store_models,
)
from upsetlab.errors import InputError


def register(app: typer.Typer) -> None:
    """Add ``simulate`` to the main app."""
    app.command("simulate")(simulate)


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
    damage: Annotated[
        str, typer.Option("--damage", help="Damage fractions 0..1, e.g. 'vertical_tail=1'.")
    ] = "",
    set_: Annotated[str, typer.Option("--set", help="Parameters, e.g. 'xcg=0.30,mass=600'.")] = "",
    csv: Annotated[Path | None, typer.Option(help="Write the channels to a CSV file.")] = None,
    jit: Annotated[bool, typer.Option("--jit", help="Require the C-compiled RK4 step.")] = (False),
    save: SaveOpt = False,
    tag: TagOpt = None,
    db: DbOpt = None,
    json_out: JsonOpt = False,
    debug: DebugOpt = False,
) -> None:
    """Simulate a model open loop from an initial state with constant commands."""
    opts = command_inputs(locals())
    from upsetlab.catalog import load_spec
    from upsetlab.model.compiled import compile_model
    from upsetlab.model.inputs import FLIGHT_DIMENSIONS, parameter_dimension
    from upsetlab.modifications import apply_modifications, parse_assignments
    from upsetlab.sim import simulate as run

    store_models(db)
    if not (math.isfinite(duration) and duration > 0):
        raise InputError(f"--duration: {duration} is not a positive number of seconds")
    if not (math.isfinite(dt) and 0 < dt <= duration):
        raise InputError(f"--dt: {dt} s (expected a positive step no longer than --duration)")
    output_path(csv, "--csv", (".csv",))
    spec, params = apply_modifications(load_spec(model), stuck, set_, damage)
    cm = compile_model(spec)
    eu = {e.name: e.unit for e in spec.effectors}
    names = ("V", "alpha", "beta", "altitude", *cm.sim.states)
    x0 = parse_assignments(
        initial, "--initial",
        {n: FLIGHT_DIMENSIONS.get(n) or parameter_dimension(n, eu) for n in names},
    )  # fmt: skip
    u = parse_assignments(controls, "--controls", {n: parameter_dimension(n, eu) for n in eu})
    n_steps = duration / dt
    progress = None
    if n_steps > 20000 and not json_out:
        from rich.progress import Progress

        bar = Progress(transient=True)
        task = bar.add_task("simulating", total=1.0)
        bar.start()

        def progress(frac: float) -> None:
            bar.update(task, completed=frac)

    jm = True if jit else None  # default: compiled C when a compiler is present
    try:
        res = run(
            cm, x0, u, duration, dt=dt, method=method, params=params, progress=progress, jit=jm
        )
    finally:
        if progress is not None:
            bar.stop()
    save_results(save, tag, db, [res], model=model, spec=spec, inputs=opts)
    if csv is not None:
        res.to_csv(csv)
    if json_out:
        echo_json({"time": res.time, "channels": res.channels, "stop_reason": res.stop_reason,
                   "warnings": res.warnings})  # fmt: skip
    else:
        _print_summary(res)
    if res.stop_reason.startswith("non-finite"):
        raise SystemExit(1)  # the run failed (a warning line says where); never exit 0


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
