"""Commands ``upsetlab continue``, ``upsetlab envelope`` and ``upsetlab demo``.

``continue`` follows the trims of a steady motion (the options of ``upsetlab trim``) in one
parameter and prints or plots the branch with its special points and their diagnosis;
``envelope`` maps the maneuverability envelope in a plane of two set points; ``demo`` is the
README's main job: the GTM in level flight from 100 ft/s down through the stall and back
(the counterpart of the paper's Figures 2 and 3).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Any

import typer

from upsetlab.cli_analysis import (
    Altitude,
    Bank,
    Coord,
    DebugOpt,
    Gamma,
    JsonOpt,
    Regulate,
    SetOpt,
    Sideslip,
    Stuck,
    TurnRate,
    _model_and_params,
    _q,
    build_motion,
)
from upsetlab.errors import InputError
from upsetlab.results import to_json

METHODS = ("arclength", "kwatny-chang", "nrs", "natural")


def _echo_json(data: Any) -> None:
    typer.echo(to_json(data))


def _start_speed(param: str, start: float, speed: str | None) -> str | None:
    if speed is None and param == "V":
        return repr(start)
    return speed


def run_continuation(
    model,
    param,
    from_,
    to,
    speed,
    altitude,
    gamma,
    turn_rate,
    bank,
    sideslip,
    stuck,
    regulate,
    set_,
    method,
    coordination,
):
    """Build the motion from the options and continue it (shared by the CLI commands)."""
    from upsetlab.bifurcation.trim_branch import continue_trim

    if method not in METHODS:
        raise InputError(f"--method: {method!r} is unknown (expected one of {', '.join(METHODS)})")
    a = _q(from_, "--from")
    b = _q(to, "--to")
    if a is None or b is None:
        raise InputError("--from and --to: both ends of the parameter range are required")
    if a == b:
        raise InputError(f"--from/--to: the range [{a}, {b}] is empty")
    cm, params = _model_and_params(model, stuck, set_)
    speed = _start_speed(param, a, speed)
    motion = build_motion(speed, altitude, gamma, turn_rate, bank, sideslip, regulate, coordination)
    lo, hi = min(a, b), max(a, b)
    direction = 1 if b > a else -1
    return continue_trim(
        cm, motion, param, (lo, hi), method=method, direction=direction, start=a, params=params
    )


def print_branch(branch, console=None) -> None:
    """Special points, limits reached and the stop reason, as tables."""
    from rich.console import Console
    from rich.markup import escape
    from rich.table import Table

    console = console or Console()
    t = Table(title=f"special points ({branch.parameter})")
    for col in ("kind", branch.parameter, "alpha deg", "stable", "details"):
        t.add_column(col)
    for sp in branch.special_points:
        details = ""
        if sp.kind == "actuator-limit":
            details = f"{sp.info['effector']} reaches its {sp.info['bound']} limit"
        elif sp.kind == "validity-limit":
            details = (
                f"{sp.info['variable']} leaves the aerodynamic model's identified range "
                f"({math.degrees(sp.info['limit']):.1f} deg): beyond it the model extrapolates"
            )
        elif sp.kind == "hopf":
            details = f"omega {sp.info.get('omega', float('nan')):.4g} rad/s"
            if not sp.converged:
                details = "a complex pair changes stability here; not located (Newton failed)"
        elif sp.diagnosis:
            details = sp.diagnosis["summary"]
        if sp.info.get("outside_validity") and sp.kind != "validity-limit":
            details = "(outside the model's identified range) " + details
        details = escape(details)  # diagnosis text has [brackets]: not rich markup
        t.add_row(
            sp.kind,
            f"{sp.mu:.6g}",
            f"{math.degrees(sp.outputs['alpha']):.3f}",
            "yes" if sp.stable else "no",
            details,
        )
    console.print(t)
    n = len(branch)
    console.print(
        f"{n} points, {int(branch.stable.sum())} open-loop stable, "
        f"{int(branch.within_limits.sum())} within effector limits; "
        f"stop: {branch.stop_reason}; {branch.time * 1e3:.0f} ms"
    )


def register(app: typer.Typer) -> None:
    """Add ``continue``, ``envelope`` and ``demo`` to the main app."""

    @app.command("continue")
    def continue_cmd(
        model: Annotated[str, typer.Argument(help="Model name or spec file.")],
        param: Annotated[
            str,
            typer.Option(
                "--param", help="V, gamma, phi, psi_dot, beta, x_cg, mass, aileron.position, ..."
            ),
        ] = "V",
        from_: Annotated[str, typer.Option("--from", help="Start value (trimmed first).")] = "",
        to: Annotated[str, typer.Option("--to", help="End value.")] = "",
        motion: Annotated[
            str,
            typer.Option(
                "--motion", help="level, climb, turn, sideslip (or use --gamma/--turn-rate/...)"
            ),
        ] = "level",
        speed: Annotated[str | None, typer.Option("--speed", help="V when not the param.")] = None,
        altitude: Altitude = "0",
        gamma: Gamma = None,
        turn_rate: TurnRate = None,
        bank: Bank = None,
        sideslip: Sideslip = None,
        stuck: Stuck = "",
        regulate: Regulate = "",
        set_: SetOpt = "",
        method: Annotated[str, typer.Option("--method", help=", ".join(METHODS))] = "arclength",
        coordination: Coord = "beta",
        plot: Annotated[Path | None, typer.Option("--plot", help="Write a plot (PNG).")] = None,
        variables: Annotated[str, typer.Option("--vars", help="Variables to plot.")] = (
            "alpha,elevator,theta,thrust"
        ),
        json_out: JsonOpt = False,
        debug: DebugOpt = False,
    ) -> None:
        """Continue the trims of a steady motion in one parameter (the paper's method or
        pseudo-arclength): folds, Hopf points, actuator limits, control-bifurcation diagnosis."""
        _check_motion(motion, gamma, turn_rate, bank, sideslip)
        br = run_continuation(
            model,
            param,
            from_ or None,
            to or None,
            speed,
            altitude,
            gamma,
            turn_rate,
            bank,
            sideslip,
            stuck,
            regulate,
            set_,
            method,
            coordination,
        )
        if plot is not None:
            names = [v.strip() for v in variables.split(",") if v.strip()]
            for n in names:
                br.variable(n)
            br.plot(names, path=str(plot))
        if json_out:
            _echo_json(br.to_dict())
            return
        print_branch(br)
        if plot is not None:
            typer.echo(f"plot written to {plot}")

    @app.command("demo")
    def demo_cmd(
        out: Annotated[Path, typer.Option("--out", help="Folder for the plots.")] = Path(
            "upsetlab-demo"
        ),
        model: Annotated[str, typer.Option("--model", help="Model (default: shipped gtm).")] = (
            "gtm"
        ),
        json_out: JsonOpt = False,
        debug: DebugOpt = False,
    ) -> None:
        """The main job: the GTM in level flight from 100 ft/s down through stall and back
        (the paper's Figures 2 and 3), with special points, diagnosis and limits reached."""
        from upsetlab.bifurcation.demo import run_demo

        run_demo(model=model, out=out, json_out=json_out)

    try:
        from upsetlab.bifurcation.envelope import register_cli
    except ModuleNotFoundError as exc:
        if exc.name != "upsetlab.bifurcation.envelope":
            raise
    else:
        register_cli(app)


def _check_motion(motion: str, gamma, turn_rate, bank, sideslip) -> None:
    if motion not in ("level", "climb", "turn", "sideslip"):
        raise InputError(f"--motion: {motion!r} is unknown (expected level, climb, turn, sideslip)")
    if motion == "climb" and gamma is None:
        raise InputError("--motion climb: give --gamma (flight-path angle)")
    if motion == "turn" and turn_rate is None and bank is None:
        raise InputError("--motion turn: give --turn-rate or --bank")
    if motion == "sideslip" and sideslip is None:
        raise InputError("--motion sideslip: give --sideslip")
