"""Commands ``upsetlab trim`` and ``upsetlab linearize``.

Both build a steady motion from the options (see :mod:`upsetlab.cli.common`): ``--speed`` with
``--gamma`` (climb or descent), ``--turn-rate`` or ``--bank`` (coordinated turn), ``--sideslip``
(steady-heading sideslip), or an explicit ``--regulate V,gamma,psi_dot``.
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
    Method,
    Regulate,
    SaveOpt,
    SetOpt,
    Sideslip,
    Speed,
    Stuck,
    TagOpt,
    TurnRate,
    build_motion,
    command_inputs,
    compile_spec,
    echo_json,
    name_list,
    output_path,
    save_results,
    spec_and_params,
)
from upsetlab.errors import InputError


def _run_trim(model, speed, altitude, gamma, turn_rate, bank, sideslip, stuck, regulate, set_,
              method, coordination, damage=""):  # fmt: skip
    from upsetlab.analysis.trim import trim

    if method not in ("newton", "ipopt"):
        raise InputError(f"--method: {method!r} is unknown (expected newton or ipopt)")
    spec, params = spec_and_params(model, stuck, set_, damage)
    motion = build_motion(speed, altitude, gamma, turn_rate, bank, sideslip, regulate,
                          coordination, spec=spec)  # fmt: skip
    cm = compile_spec(model, spec, stuck, set_, damage)
    return trim(cm, motion, method=method, params=params)


def register(app: typer.Typer) -> None:
    """Add ``trim`` and ``linearize`` to the main app."""

    @app.command("trim")
    def trim_cmd(
        model: Annotated[str, typer.Argument(help="Model name or spec file.")],
        speed: Speed = "",
        altitude: Altitude = "0",
        gamma: Gamma = None,
        turn_rate: TurnRate = None,
        bank: Bank = None,
        sideslip: Sideslip = None,
        stuck: Stuck = "",
        damage: Damage = "",
        regulate: Regulate = "",
        set_: SetOpt = "",
        method: Method = "newton",
        coordination: Coord = "beta",
        save: SaveOpt = False,
        tag: TagOpt = None,
        db: DbOpt = None,
        json_out: JsonOpt = False,
        debug: DebugOpt = False,
    ) -> None:
        """Trim a model to a steady motion (level, climb, turn, sideslip or general)."""
        opts = command_inputs(locals())
        res = _run_trim(model, speed or None, altitude, gamma, turn_rate, bank, sideslip, stuck,
                        regulate, set_, method, coordination, damage)  # fmt: skip
        save_results(save, tag, db, [res], model=model, spec=res.model.spec, inputs=opts)
        if json_out:
            echo_json(res.to_dict())
        else:
            typer.echo(res.summary())
            if res.limits:
                for d in res.limits:
                    typer.echo(f"  limit: {d['effector']} {d['status']}")
        if not res.converged:
            # exit status 1: the result (best point, reason) is printed above
            raise SystemExit(1)

    @app.command("linearize")
    def linearize_cmd(
        model: Annotated[str, typer.Argument(help="Model name or spec file.")],
        speed: Speed = "",
        altitude: Altitude = "0",
        gamma: Gamma = None,
        turn_rate: TurnRate = None,
        bank: Bank = None,
        sideslip: Sideslip = None,
        stuck: Stuck = "",
        damage: Damage = "",
        regulate: Regulate = "",
        set_: SetOpt = "",
        method: Method = "newton",
        coordination: Coord = "beta",
        outputs: Annotated[
            str,
            typer.Option(
                "--outputs",
                help="Outputs, e.g. V,alpha,beta,q (default V,alpha,beta,p,q,r,phi,theta,psi).",
            ),
        ] = "",
        write: Annotated[
            Path | None, typer.Option("--write", help="Write A, B, C, D to .npz or .mat.")
        ] = None,
        save: SaveOpt = False,
        tag: TagOpt = None,
        db: DbOpt = None,
        json_out: JsonOpt = False,
        debug: DebugOpt = False,
    ) -> None:
        """Trim, then linearize: A, B, C, D, named modes, transmission zeros."""
        opts = command_inputs(locals())
        from upsetlab.analysis.lpv import lpv_family

        output_path(write, "--write", (".npz", ".mat"))
        outs = name_list(outputs, "--outputs")

        res = _run_trim(model, speed or None, altitude, gamma, turn_rate, bank, sideslip, stuck,
                        regulate, set_, method, coordination, damage)  # fmt: skip
        if not res.converged:
            raise InputError(f"linearize: the trim did not converge ({res.message})")
        lin = res.linearize(outputs=outs)
        if write is not None:
            lpv_family(res.model, [res], outputs=outs).save(write)
        save_results(
            save,
            tag,
            db,
            [res, lin],
            model=model,
            spec=res.model.spec,
            inputs={k: str(v) if isinstance(v, Path) else v for k, v in opts.items()},
        )
        if json_out:
            echo_json({"trim": res.to_dict(), "linear": lin.to_dict()})
            return
        typer.echo(res.summary())
        typer.echo(lin.mode_table())
        if "psi" not in lin.outputs:
            lin = lin.without_states(["psi"])  # the ignorable heading (a zero at the origin)
        z = lin.zeros()
        typer.echo("transmission zeros: " + (", ".join(f"{c:.5g}" for c in z) or "none")
                   + f" (outputs {', '.join(lin.outputs)})")  # fmt: skip
