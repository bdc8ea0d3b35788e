"""Commands ``upsetlab control design|analyze``: recovery regulators and their closed loops."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from upsetlab.cli.common import (
    Altitude,
    DbOpt,
    DebugOpt,
    JsonOpt,
    SaveOpt,
    Stuck,
    TagOpt,
    command_inputs,
    echo_json,
    output_path,
    quantity,
    save_results,
    store_models,
)
from upsetlab.errors import InputError

#: Largest number of design points of a schedule (as in scenario files' ``lo:hi:n``).
MAX_SCHEDULE_POINTS = 200


def _schedule(text: str) -> tuple[str, list[float]]:
    """``V=60:120:13`` (start:stop:count) or ``V=90,100,110``."""
    import numpy as np

    if "=" not in text:
        raise InputError(f"--schedule: {text!r} is not NAME=START:STOP:COUNT or NAME=V1,V2,...")
    name, rest = (s.strip() for s in text.split("=", 1))
    if ":" in rest:
        parts = rest.split(":")
        if len(parts) != 3:
            raise InputError(f"--schedule: {rest!r} is not START:STOP:COUNT")
        a = quantity(parts[0], "--schedule start")
        b = quantity(parts[1], "--schedule stop")
        from upsetlab.model.inputs import check_count

        try:
            n = int(parts[2])
        except ValueError:
            raise InputError(f"--schedule: count {parts[2]!r} is not an integer") from None
        check_count(n, "--schedule count", low=1, high=MAX_SCHEDULE_POINTS)
        return name, np.linspace(a, b, n).tolist()
    return name, [quantity(v, "--schedule value") for v in rest.split(";") if v.strip()]


def register(app: typer.Typer) -> None:
    """Add the ``control`` group to the main app."""
    group = typer.Typer(help="Recovery regulators (LQI, NDI) and closed-loop analysis.",
                        no_args_is_help=True)  # fmt: skip
    app.add_typer(group, name="control")

    @group.command("design")
    def design_cmd(
        model: Annotated[str, typer.Argument(help="Model name or spec file.")],
        regulate: Annotated[
            str,
            typer.Option(
                "--regulate",
                help="Regulated variables, e.g. V,gamma,psi_dot (set points inline: "
                "gamma=0.05); default V,gamma,psi_dot, and beta when four effectors are free",
            ),  # fmt: skip
        ] = "",
        schedule: Annotated[
            str, typer.Option("--schedule", help="Scheduling variable and values: V=60:120:13")
        ] = "V=80:120:9",
        stuck: Stuck = "",
        damage: Annotated[
            str, typer.Option("--damage", help="Damage fractions: NAME=0.3 (damage.NAME)")
        ] = "",
        weaken: Annotated[str, typer.Option("--weaken", help="elevator=0.5 (effectiveness)")] = "",
        lost: Annotated[str, typer.Option("--lost", help="Lost effectors: rudder,...")] = "",
        engine_out: Annotated[str, typer.Option("--engine-out", help="engine_left,...")] = "",
        set_: Annotated[str, typer.Option("--set", help="Other parameters: x_cg=0.3")] = "",
        altitude: Altitude = "0",
        method: Annotated[str, typer.Option("--method", help="lqi or ndi")] = "lqi",
        out: Annotated[Path | None, typer.Option("--out", help="Controller file (YAML).")] = None,
        mat: Annotated[Path | None, typer.Option("--mat", help="Also write a .mat file.")] = None,
        save: SaveOpt = False,
        tag: TagOpt = None,
        db: DbOpt = None,
        json_out: JsonOpt = False,
        debug: DebugOpt = False,
    ) -> None:
        """Design a gain-scheduled regulator for a normal or impaired aircraft."""
        opts = command_inputs(locals())
        from upsetlab.catalog import load_model
        from upsetlab.control import Failure, design_regulator
        from upsetlab.modifications import parse_assignments

        if method not in ("lqi", "ndi"):
            raise InputError(f"--method: {method!r} is not lqi or ndi (expected one of them)")
        output_path(out, "--out", (".yaml", ".yml"))
        output_path(mat, "--mat", (".mat",))
        store_models(db)
        name, values = _schedule(schedule)
        lost_names = [s.strip() for s in lost.split(",") if s.strip()]
        if not regulate.strip():  # as many regulated variables as free effectors (p = r)
            n_free = len(load_model(model).spec.effectors) - len(
                set(parse_assignments(stuck, "--stuck")) | set(lost_names)
            )
            regulate = "V,gamma,psi_dot,beta" if n_free >= 4 else "V,gamma,psi_dot"
        reg: dict[str, float] = {}
        for item in (s.strip() for s in regulate.split(",")):
            if not item:
                continue
            if "=" in item:
                reg.update(parse_assignments(item, "--regulate"))
            else:
                reg[item] = 0.0
        if not reg:
            raise InputError("--regulate: give the regulated variables, e.g. V,gamma,psi_dot")
        if name in reg and "=" not in regulate.split(name, 1)[1][:1]:
            reg[name] = values[len(values) // 2]
        params = parse_assignments(set_, "--set")
        params.update({f"damage.{k}": v for k, v in parse_assignments(damage, "--damage").items()})
        failure = Failure(
            stuck=parse_assignments(stuck, "--stuck"),
            weakened=parse_assignments(weaken, "--weaken"),
            lost=lost_names,
            engines_out=[s.strip() for s in engine_out.split(",") if s.strip()],
            params=params,
        )
        cm = load_model(model)
        from upsetlab.analysis.variables import canonical
        from upsetlab.model.inputs import check_parameter

        def key(n: str) -> str:
            try:
                return canonical(n)
            except InputError:
                return n

        if key(name) not in {key(k) for k in reg} and name not in cm.steady.params:
            raise InputError(f"--schedule: {name!r} is neither a regulated variable "
                             f"({', '.join(reg)}) nor a parameter of {cm.name!r} (expected one "
                             "of them, e.g. V or aileron.position)")  # fmt: skip

        h = check_parameter("altitude", quantity(altitude, "--altitude", "length") or 0.0,
                            field="--altitude", atmosphere=cm.spec.atmosphere.model)  # fmt: skip
        ctrl = design_regulator(cm, reg, (name, values), failure=failure, method=method,
                                altitude=h)  # fmt: skip
        save_results(save, tag, db, [ctrl], model=model, spec=cm.spec, inputs=opts)
        if out is not None:
            ctrl.save(out)
        if mat is not None:
            ctrl.save_mat(mat)
        if json_out:
            d = ctrl.to_dict()
            echo_json({k: d[k] for k in ("model", "method", "regulated", "free", "schedule",
                                         "failure", "points", "excluded", "warnings",
                                         "status", "success", "message")})  # fmt: skip
            return
        typer.echo(ctrl.message)
        typer.echo(f"failure: {failure.describe()}")
        key = "gain_norm_scaled" if method == "lqi" else "decoupling_condition"
        typer.echo(f"{name:>10} {key:>18} {'cond J':>10} {'slowest':>10}")
        for p in ctrl.points:
            slow = p.get("slowest", float("nan"))
            typer.echo(f"{p['w']:10.4g} {p.get(key, float('nan')):18.4g} {p['cond_J']:10.4g} "
                       f"{slow:10.4g}")  # fmt: skip
        for e in ctrl.excluded:
            typer.echo(f"refused {name}={e['w']:.6g}: {e['reason']}")
        if out is not None:
            typer.echo(f"wrote {out}")

    @group.command("analyze")
    def analyze_cmd(
        controller: Annotated[Path, typer.Argument(help="Controller file from control design.")],
        param: Annotated[
            str | None, typer.Option("--param", help="Continuation parameter (default: w).")
        ] = None,
        from_: Annotated[str | None, typer.Option("--from", help="Branch start.")] = None,
        to: Annotated[str | None, typer.Option("--to", help="Branch end.")] = None,
        envelope: Annotated[
            str | None,
            typer.Option(
                "--envelope", help="Second axis of a closed-loop envelope: gamma=-0.1:0.1:5"
            ),  # fmt: skip
        ] = None,
        plot: Annotated[
            Path | None, typer.Option("--plot", help="PNG prefix: PREFIX_schedule.png, ...")
        ] = None,
        save: SaveOpt = False,
        tag: TagOpt = None,
        db: DbOpt = None,
        json_out: JsonOpt = False,
        debug: DebugOpt = False,
    ) -> None:
        """Closed-loop stability along the schedule, closed-loop branch, envelope, plots."""
        import numpy as np

        from upsetlab.catalog import load_model
        from upsetlab.control import (
            closed_loop,
            closed_loop_envelope,
            continue_closed_loop,
            load_regulator,
            schedule_report,
        )

        store_models(db)
        ctrl = load_regulator(controller)
        cm = load_model(ctrl.model)
        cl = closed_loop(cm, ctrl)
        rep = schedule_report(cl)
        par = param or ctrl.schedule_variable
        w = ctrl.w
        span = max(w[-1] - w[0], 1e-6)
        if par != ctrl.schedule_variable and not (from_ and to):
            raise InputError(
                f"--param {par}: give --from and --to (the defaults follow the schedule of "
                f"{ctrl.schedule_variable})"
            )
        a = quantity(from_, "--from") if from_ else float(w[len(w) // 2])
        b = quantity(to, "--to") if to else float(w[0] - 0.5 * span)
        lo, hi = min(a, b), max(a, b)
        br = continue_closed_loop(cl, par, (lo, hi), start=a, direction=1 if b > a else -1)
        env = None
        if envelope:
            yname, yvals = _schedule(envelope)
            xv = np.linspace(w[0] - 0.2 * span, w[-1], 9)
            env = closed_loop_envelope(cl, ctrl.schedule_variable, xv, yname, yvals)
        save_results(save, tag, db, [ctrl, rep, br, env], model=ctrl.model, spec=cm.spec,
                     inputs={"controller": str(controller), "param": par, "from": a, "to": b,
                             "envelope": envelope})  # fmt: skip
        if plot is not None:
            from upsetlab.control.plots import plot_closed_loop_branch, plot_schedule

            plot_schedule(ctrl, rep, path=f"{plot}_schedule.png")
            plot_closed_loop_branch(br, path=f"{plot}_branch.png")
        if json_out:
            echo_json({"schedule": rep.to_dict(), "branch": br.to_dict(),
                       "envelope": env.to_dict() if env else None})  # fmt: skip
            return
        typer.echo(ctrl.message)
        typer.echo(f"{ctrl.schedule_variable:>10} {'stable':>7} {'max Re':>10} {'|K|':>10}")
        for v, s, m, g in zip(rep.values, rep.stable, rep.max_real, rep.gain_norm, strict=True):
            typer.echo(f"{v:10.4g} {str(bool(s)):>7} {m:10.4g} {g:10.4g}")
        typer.echo(f"closed-loop branch in {par}: {len(br.mu)} points, {br.stop_reason}")
        for sp in br.special_points:
            inf = sp["info"]
            extra = f" {inf['effector']} {inf['bound']}" if "effector" in inf else ""
            typer.echo(f"  {sp['kind']:<11} {par} = {sp['mu']:.8g}{extra}, slowest eigenvalue "
                       f"{complex(*sp['slowest']):.3g}")  # fmt: skip
        ratio = br.det_ratio
        typer.echo(
            f"  det A_cl / (det J det Ki): {np.nanmin(ratio):.12g} .. {np.nanmax(ratio):.12g}"
        )
        if env is not None:
            typer.echo(
                f"closed-loop envelope: {100 * env.usable_fraction:.0f} % of the grid usable"
            )
