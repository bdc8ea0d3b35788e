"""Command ``upsetlab envelope``: the maneuverability envelope from the command line.

``upsetlab envelope MODEL --x V --y gamma --x-range 60,110 --y-range -0.1,0.1
[--stuck aileron=5deg] [--set ...] [--grid 21x15] [--stability open-loop] [--plot env.png]
[--json]`` prints where
the boundaries lie and how the continuation boundary agrees with the grid sweep (a progress bar
on stderr while it runs).
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Any

import typer

from upsetlab.cli.common import (
    Damage,
    DbOpt,
    DebugOpt,
    JsonOpt,
    SaveOpt,
    SetOpt,
    Stuck,
    TagOpt,
    build_motion,
    command_inputs,
    compile_spec,
    echo_json,
    output_path,
    quantity,
    save_results,
    spec_and_params,
)
from upsetlab.errors import InputError


def register(app: typer.Typer) -> None:
    """Add ``upsetlab envelope`` to the command-line app."""

    @app.command("envelope")
    def envelope_cmd(
        model: Annotated[str, typer.Argument(help="Model name or spec file (smooth model).")],
        x: Annotated[str, typer.Option("--x", help="Set point on the x axis (V, gamma, ...).")] = (
            "V"
        ),
        y: Annotated[str, typer.Option("--y", help="Set point on the y axis.")] = "gamma",
        x_range: Annotated[str, typer.Option("--x-range", help="low,high (units allowed).")] = (
            "60,110"
        ),
        y_range: Annotated[str, typer.Option("--y-range", help="low,high.")] = "-0.1,0.1",
        stuck: Stuck = "",
        damage: Damage = "",
        set_: SetOpt = "",
        speed: Annotated[
            str | None, typer.Option("--speed", help="V when it is not an axis.")
        ] = None,
        regulate: Annotated[
            str, typer.Option("--regulate", help="Regulated set, e.g. V,gamma,psi_dot.")
        ] = "",
        grid: Annotated[str, typer.Option("--grid", help="Nodes, NXxNY.")] = "21x15",
        method: Annotated[str, typer.Option("--method", help="both, grid, continuation.")] = (
            "both"
        ),
        stability: Annotated[
            str,
            typer.Option(
                "--stability",
                help="stabilizable (unstable modes controllable), open-loop (every mode "
                "stable; Hopf and real-eigenvalue curves traced), ignore.",
            ),
        ] = "stabilizable",
        plot: Annotated[Path | None, typer.Option("--plot", help="Write a plot (PNG).")] = None,
        save: SaveOpt = False,
        tag: TagOpt = None,
        db: DbOpt = None,
        json_out: JsonOpt = False,
        debug: DebugOpt = False,
    ) -> None:
        """Maneuverability envelope in a plane of two set points: where trims exist, lie within
        effector limits and are stabilizable (or, with --stability open-loop, open-loop
        stable); boundaries by two-parameter continuation."""
        opts = command_inputs(locals())
        from upsetlab.analysis.variables import canonical
        from upsetlab.bifurcation.envelope import envelope, start_value
        from upsetlab.model.inputs import MAX_AIRSPEED, PLOT_SUFFIXES, parameter_dimension

        output_path(plot, "--plot", PLOT_SUFFIXES)
        nxg, nyg = parse_grid(grid)
        axes = []
        for opt, name in (("--x", x), ("--y", y)):
            try:
                axes.append(canonical(name))
            except InputError:
                raise InputError(
                    f"{opt}: {name!r} is not a set point (expected a regulated "
                    "variable: V, gamma, psi_dot, beta, phi, ...)"
                ) from None
        spec, params = spec_and_params(model, stuck, set_, damage)
        eu = {e.name: e.unit for e in spec.effectors}
        xr = _pair(x_range, "--x-range", quantity, parameter_dimension(axes[0], eu))
        yr = _pair(y_range, "--y-range", quantity, parameter_dimension(axes[1], eu))
        for name, (lo, hi), opt in ((x, xr, "--x-range"), (y, yr, "--y-range")):
            if canonical(name) == "V" and not 0.0 < lo < hi <= MAX_AIRSPEED:
                raise InputError(f"{opt}: V from {lo:.6g} to {hi:.6g} ft/s (expected airspeeds "
                                 f"0 < low < high <= {MAX_AIRSPEED:g})")  # fmt: skip
        motion = None
        if regulate.strip() or speed is not None:
            motion = build_motion(
                speed or repr(start_value("V", xr)), "0", None, None, None, None,
                regulate, "beta", spec=spec,
            )  # fmt: skip
        cm = compile_spec(model, spec, stuck, set_, damage)
        from rich.console import Console
        from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

        err = Console(stderr=True)
        with Progress(
            TextColumn("[progress.description]{task.description}"),
            BarColumn(),
            TimeElapsedColumn(),
            console=err,
            transient=True,
            disable=json_out and not err.is_terminal,
        ) as bar:
            task = bar.add_task("envelope", total=1.0)
            env = envelope(
                cm, x, y, xr, yr, motion=motion, params=params, grid=(nxg, nyg),
                method=method, stability=stability,
                progress=lambda f, s: bar.update(task, completed=f, description=s),
            )  # fmt: skip
        save_results(save, tag, db, [env], model=model, spec=cm.spec, inputs=opts)
        if plot is not None:
            import matplotlib.pyplot as plt

            fig = env.plot(path=str(plot))
            plt.close(fig)
        if json_out:
            echo_json(env.to_dict(), indent=None)
            return
        _print(env, plot)


def parse_grid(text: str) -> tuple[int, int]:
    """``"21x15"`` -> (21, 15); at least 3x3 and at most 40000 nodes."""
    parts = text.strip().lower().split("x")
    if len(parts) != 2 or not all(p.strip().isdigit() and p.strip().isascii() for p in parts):
        raise InputError(f"--grid: {text!r} is not NXxNY (expected e.g. 21x15)")
    nx, ny = (int(p) for p in parts)
    if nx < 3 or ny < 3 or nx * ny > 40000:
        raise InputError(f"--grid: {text!r} (expected NXxNY with NX, NY >= 3 and NX*NY <= 40000)")
    return nx, ny


def _pair(
    text: str, field_: str, q: Callable[..., float | None], dim: str | None = None
) -> tuple[float, float]:
    parts = [p.strip() for p in text.split(",")]
    if len(parts) != 2 or not all(parts):
        raise InputError(f"{field_}: {text!r} is not low,high (expected e.g. 60,110)")
    lo, hi = (q(p, field_, dim) for p in parts)
    assert lo is not None and hi is not None
    return lo, hi


def _print(env: Any, plot: Any) -> None:
    from rich.console import Console
    from rich.table import Table

    con = Console()
    t = Table(title=f"{env.model}: envelope in ({env.x}, {env.y}), free {', '.join(env.free)}")
    for col in ("boundary", f"{env.x} range", f"{env.y} range", "active points"):
        t.add_column(col)
    for row in env.summary():
        xr = row.get(f"{env.x}_range")
        yr = row.get(f"{env.y}_range")
        t.add_row(
            row["label"],
            "-" if xr is None else f"{xr[0]:.4g} .. {xr[1]:.4g}",
            "-" if yr is None else f"{yr[0]:.4g} .. {yr[1]:.4g}",
            str(row["active_points"]),
        )
    con.print(t)
    reasons: dict[str, int] = {}
    for r in env.grid["reason"]:
        reasons[r] = reasons.get(r, 0) + 1
    con.print("grid: " + ", ".join(f"{k} {v}" for k, v in sorted(reasons.items())))
    if env.agreement:
        a = env.agreement
        con.print(
            f"agreement: {a['nodes_far_agree']}/{a['nodes_far']} nodes away from the curves "
            f"classified alike; {a['curve_points_between']}/{a['curve_points']} active curve "
            f"points between feasible and infeasible nodes; {a['edges_covered']}/"
            f"{a['edges_changed']} boundary edges near a curve"
        )
    if plot is not None:
        con.print(f"plot written to {plot}")
    con.print(f"done in {env.time:.1f} s")
