"""Commands ``upsetlab trim`` and ``upsetlab linearize`` (added to the main app by cli.py).

Both build a steady motion from the options: ``--speed`` with ``--gamma`` (climb or
descent), ``--turn-rate`` or ``--bank`` (coordinated turn), ``--sideslip`` (steady-heading
sideslip), or an explicit ``--regulate V,gamma,psi_dot`` (set points from the other options,
or inline as ``name=value``). ``--stuck aileron=5deg`` sticks an effector, ``--set xcg=0.30``
changes a parameter. Values accept units (``5deg``, ``150kt``, ``0.3rad/s``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import typer

from upsetlab.errors import InputError

JsonOpt = Annotated[bool, typer.Option("--json", help="Print JSON (angles in radians).")]
DebugOpt = Annotated[bool, typer.Option("--debug", help="Show a traceback on error.")]
Speed = Annotated[str, typer.Option("--speed", help="Airspeed V, ft/s (or 150kt, 80m/s).")]
Altitude = Annotated[str, typer.Option("--altitude", help="Altitude, ft (or m).")]
Gamma = Annotated[str | None, typer.Option("--gamma", help="Flight-path angle, rad (or deg).")]
TurnRate = Annotated[str | None, typer.Option("--turn-rate", help="Turn rate psi_dot, rad/s.")]
Bank = Annotated[str | None, typer.Option("--bank", help="Bank angle phi, rad (or deg).")]
Sideslip = Annotated[str | None, typer.Option("--sideslip", help="Sideslip beta, rad (or deg).")]
Stuck = Annotated[str, typer.Option("--stuck", help="Stuck effectors, e.g. aileron=5deg.")]
Regulate = Annotated[
    str,
    typer.Option(
        "--regulate", help="Regulated variables, e.g. V,gamma,psi_dot (or V=502,gamma=0.05)."
    ),
]
SetOpt = Annotated[str, typer.Option("--set", help="Parameters, e.g. xcg=0.30,weight=20500.")]
Method = Annotated[str, typer.Option("--method", help="newton or ipopt.")]
Coord = Annotated[str, typer.Option("--coordination", help="Turns: beta (=0) or n_y (=0).")]


def _q(text: str | None, field: str) -> float | None:
    from upsetlab.model.units import parse_quantity

    if text is None:
        return None
    return parse_quantity(text, field=field)[0]


def build_motion(speed, altitude, gamma, turn_rate, bank, sideslip, regulate, coordination):
    """The :class:`~upsetlab.analysis.motions.SteadyMotion` of the command-line options."""
    from upsetlab.analysis import motions as mo
    from upsetlab.analysis.variables import canonical

    V = _q(speed, "--speed")
    h = _q(altitude, "--altitude") or 0.0
    g = _q(gamma, "--gamma")
    tr = _q(turn_rate, "--turn-rate")
    ph = _q(bank, "--bank")
    sb = _q(sideslip, "--sideslip")
    if regulate.strip():
        given = {"V": V, "gamma": g, "psi_dot": tr, "phi": ph, "beta": sb}
        reg: dict[str, float] = {}
        for item in regulate.split(","):
            item = item.strip()
            if not item:
                continue
            if "=" in item:
                name, val = (s.strip() for s in item.split("=", 1))
                key = canonical(name)
                reg[key] = _q(val, f"--regulate {name}")  # type: ignore[assignment]
                continue
            key = canonical(item)
            value = given.get(key)
            if value is None:
                if key in ("gamma", "psi_dot", "beta", "phi", "n_y", "p", "q", "r", "phi_dot",
                           "theta_dot", "climb_rate"):  # fmt: skip
                    value = 0.0
                else:
                    raise InputError(f"--regulate: give a set point for {item!r} "
                                     f"(e.g. --regulate {item}=VALUE)")  # fmt: skip
            reg[key] = value
        return mo.SteadyMotion(regulate=reg, altitude=h, speed_hint=V)
    if V is None:
        raise InputError("--speed: the airspeed is required (or give --regulate with V=...)")
    if tr is not None or ph is not None:
        if tr is not None and ph is not None:
            raise InputError("--turn-rate and --bank: give one (the other follows)")
        return mo.turn(V, tr, bank=ph, gamma=g or 0.0, altitude=h, coordination=coordination)
    if sb is not None:
        return mo.sideslip(V, sb, gamma=g or 0.0, altitude=h)
    if g is not None and g != 0.0:
        return mo.climb(V, g, altitude=h)
    return mo.level(V, h)


def _model_and_params(model: str, stuck: str, set_: str):
    from upsetlab.catalog import load_spec
    from upsetlab.model.compiled import compile_model
    from upsetlab.modifications import apply_modifications, parse_assignments

    spec = load_spec(model)
    for name, pos in parse_assignments(stuck, "--stuck").items():
        e = spec.effector(name)
        if not e.min <= pos <= e.max:
            unit = " rad" if e.unit == "angle" else ""
            raise InputError(
                f"--stuck {name}: position {pos:.6g}{unit} is beyond the effector's limits "
                f"[{e.min:.6g}, {e.max:.6g}]{unit}"
            )
    spec, params = apply_modifications(spec, stuck, set_)
    return compile_model(spec), params


def _run_trim(model, speed, altitude, gamma, turn_rate, bank, sideslip, stuck, regulate, set_,
              method, coordination):  # fmt: skip
    from upsetlab.analysis.trim import trim

    cm, params = _model_and_params(model, stuck, set_)
    motion = build_motion(speed, altitude, gamma, turn_rate, bank, sideslip, regulate,
                          coordination)  # fmt: skip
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
        regulate: Regulate = "",
        set_: SetOpt = "",
        method: Method = "newton",
        coordination: Coord = "beta",
        json_out: JsonOpt = False,
        debug: DebugOpt = False,
    ) -> None:
        """Trim a model to a steady motion (level, climb, turn, sideslip or general)."""
        res = _run_trim(model, speed or None, altitude, gamma, turn_rate, bank, sideslip, stuck,
                        regulate, set_, method, coordination)  # fmt: skip
        if json_out:
            _echo_json(res.to_dict())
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
        save: Annotated[
            Path | None, typer.Option("--save", help="Write A, B, C, D to .npz or .mat.")
        ] = None,
        json_out: JsonOpt = False,
        debug: DebugOpt = False,
    ) -> None:
        """Trim, then linearize: A, B, C, D, named modes, transmission zeros."""
        from upsetlab.analysis.lpv import lpv_family

        res = _run_trim(model, speed or None, altitude, gamma, turn_rate, bank, sideslip, stuck,
                        regulate, set_, method, coordination)  # fmt: skip
        if not res.converged:
            raise InputError(f"linearize: the trim did not converge ({res.message})")
        outs = [s.strip() for s in outputs.split(",") if s.strip()] or None
        lin = res.linearize(outputs=outs)
        if save is not None:
            lpv_family(res.model, [res], outputs=outs).save(save)
        if json_out:
            _echo_json({"trim": res.to_dict(), "linear": lin.to_dict()})
            return
        typer.echo(res.summary())
        typer.echo(lin.mode_table())
        if "psi" not in lin.outputs:
            lin = lin.without_states(["psi"])  # the ignorable heading (a zero at the origin)
        z = lin.zeros()
        typer.echo("transmission zeros: " + (", ".join(f"{c:.5g}" for c in z) or "none")
                   + f" (outputs {', '.join(lin.outputs)})")  # fmt: skip


def _echo_json(data: Any) -> None:
    from upsetlab.results import to_json

    typer.echo(to_json(data))
