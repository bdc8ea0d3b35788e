"""Command ``upsetlab continue``: the trims of a steady motion followed in one parameter.

It takes the options of ``upsetlab trim`` and prints or plots the branch with its special
points and their diagnosis.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from upsetlab.cli.common import (
    Altitude,
    Bank,
    Coord,
    Damage,
    DbOpt,
    DebugOpt,
    Gamma,
    JsonOpt,
    Regulate,
    SaveOpt,
    SetOpt,
    Sideslip,
    Stuck,
    TagOpt,
    TurnRate,
    build_motion,
    check_motion,
    command_inputs,
    compile_spec,
    echo_json,
    output_path,
    quantity,
    save_results,
    spec_and_params,
    spec_of,
)
from upsetlab.errors import InputError
from upsetlab.viz.report import print_branch

METHODS = ("arclength", "kwatny-chang", "nrs", "natural")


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
    damage="",
):
    """Build the motion from the options and continue it (shared by the CLI commands)."""
    from upsetlab.bifurcation.trim_branch import continue_trim
    from upsetlab.continuation.api import available_methods

    if method not in available_methods():  # built-in and plug-in methods
        known = ", ".join(available_methods())
        raise InputError(f"--method: {method!r} is unknown (expected one of {known})")
    from upsetlab.analysis.variables import canonical
    from upsetlab.model.inputs import check_parameter_range, parameter_dimension

    if not param.strip():
        raise InputError("--param: '' is empty (expected a parameter name such as V, gamma, "
                         "mass or aileron.position)")  # fmt: skip
    if from_ is None or to is None:
        raise InputError("--from and --to: both ends of the parameter range are required")
    spec, params = spec_and_params(model, stuck, set_, damage)
    eu = {e.name: e.unit for e in spec.effectors}
    try:
        key = canonical(param)
    except InputError:
        key = param  # a model parameter (mass, x_cg, ...): continue_trim names what is valid
    dim = parameter_dimension(key, eu)
    a = quantity(from_, "--from", dim)
    b = quantity(to, "--to", dim)
    assert a is not None and b is not None
    if a == b:
        raise InputError(f"--from/--to: the range [{a}, {b}] is empty (expected from != to)")
    check_parameter_range(key, min(a, b), max(a, b), field="--from/--to",
                          atmosphere=spec.atmosphere.model)  # fmt: skip
    if key == "V" and min(a, b) <= 0:
        raise InputError(f"--from/--to: V from {a:.6g} to {b:.6g} ft/s (expected airspeeds > 0)")
    speed = _start_speed(param, a, speed)
    motion = build_motion(speed, altitude, gamma, turn_rate, bank, sideslip, regulate, coordination,
                          spec=spec)  # fmt: skip
    cm = compile_spec(model, spec, stuck, set_, damage)
    lo, hi = min(a, b), max(a, b)
    direction = 1 if b > a else -1
    return continue_trim(
        cm, motion, param, (lo, hi), method=method, direction=direction, start=a, params=params
    )


def register(app: typer.Typer) -> None:
    """Add ``continue`` to the main app."""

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
        damage: Damage = "",
        regulate: Regulate = "",
        set_: SetOpt = "",
        method: Annotated[str, typer.Option("--method", help=", ".join(METHODS))] = "arclength",
        coordination: Coord = "beta",
        plot: Annotated[Path | None, typer.Option("--plot", help="Write a plot (PNG).")] = None,
        variables: Annotated[str, typer.Option("--vars", help="Variables to plot.")] = (
            "alpha,elevator,theta,thrust"
        ),
        save: SaveOpt = False,
        tag: TagOpt = None,
        db: DbOpt = None,
        json_out: JsonOpt = False,
        debug: DebugOpt = False,
    ) -> None:
        """Continue the trims of a steady motion in one parameter (the paper's method or
        pseudo-arclength): folds, Hopf points, actuator limits, control-bifurcation diagnosis."""
        opts = command_inputs(locals())
        from upsetlab.model.inputs import PLOT_SUFFIXES

        check_motion(motion, gamma, turn_rate, bank, sideslip)
        output_path(plot, "--plot", PLOT_SUFFIXES)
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
            damage,
        )
        save_results(
            save, tag, db, [br], model=model, spec=spec_of(model, stuck, set_), inputs=opts
        )
        if plot is not None:
            names = [v.strip() for v in variables.split(",") if v.strip()]
            for n in names:
                br.variable(n)
            br.plot(names, path=str(plot))
        if json_out:
            echo_json(br.to_dict())
            return
        print_branch(br)
        if plot is not None:
            typer.echo(f"plot written to {plot}")
