"""Commands ``upsetlab export`` and ``upsetlab import`` (DAVE-ML, FMU, C, Simulink, .mat)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from upsetlab.cli.common import DebugOpt, JsonOpt, echo_json

BUILTIN_TARGETS = ("daveml", "fmu", "c", "simulink", "mat")


def _start_point(cm, speed: str | None, altitude: str):
    """Trimmed level flight at ``speed`` (sim-system state and commands), or None."""
    if speed is None:
        return None
    from upsetlab.analysis.motions import level
    from upsetlab.analysis.trim import sim_state_at, trim
    from upsetlab.cli.common import quantity
    from upsetlab.errors import ConvergenceError

    V = quantity(speed, "--speed", "velocity")
    h = quantity(altitude, "--altitude", "length") or 0.0
    t = trim(cm, level(V, altitude=h))
    if not t.converged:
        raise ConvergenceError(f"--speed {speed}: level-flight trim did not converge ({t.message})")
    x, u, p = t.point
    return t, sim_state_at(cm, x, u, p), u


#: Output files of the single-file targets (c and simulink write a folder).
OUT_SUFFIXES = {"daveml": (".dml", ".xml"), "fmu": (".fmu",), "mat": (".mat",)}


def _check_export_options(cm, to: str, out: Path, speed: str | None, altitude: str) -> None:
    """Refuse bad --to/--out/--speed/--altitude before any work (trims, compilers)."""
    from upsetlab import plugins
    from upsetlab.cli.common import quantity
    from upsetlab.errors import InputError
    from upsetlab.model.inputs import (
        MAX_AIRSPEED,
        check_output_folder,
        check_output_path,
        check_parameter,
    )

    exporters = plugins.exporters()
    if to not in (*BUILTIN_TARGETS, *exporters):
        raise InputError(f"--to: {to!r} is not one of {', '.join((*BUILTIN_TARGETS, *exporters))}")
    if to in OUT_SUFFIXES:
        check_output_path(out, "--out", OUT_SUFFIXES[to])
    elif to in ("c", "simulink"):
        check_output_folder(out, "--out")
    h = quantity(altitude, "--altitude", "length") or 0.0
    check_parameter("altitude", h, field="--altitude", atmosphere=cm.spec.atmosphere.model)
    for s in speed.split(",") if speed is not None else []:
        V = quantity(s.strip(), "--speed", "velocity")
        if V is None or not 0 < V <= MAX_AIRSPEED:
            raise InputError(f"--speed: {s.strip()!r} (expected comma-separated airspeeds in "
                             f"(0, {MAX_AIRSPEED:g}] ft/s)")  # fmt: skip


def _closed_loop(cm, path: str):
    """A closed-loop system: a DAVE-ML control law (``.dml``, S-119 autopilot inputs such as
    the NESC F16_control.dml) or a regulator file of ``upsetlab.control`` (``.yaml``)."""
    from upsetlab.errors import InputError

    if path.lower().endswith(".dml"):
        from upsetlab.exchange.daveml import read_daveml
        from upsetlab.exchange.nesc import DaveClosedLoop

        try:
            return DaveClosedLoop(cm, read_daveml(path))
        except KeyError as exc:
            raise InputError(
                f"--closed-loop {path}: the control law and model {cm.name!r} do not fit "
                f"(missing {exc})"
            ) from None

    from upsetlab.control import closed_loop, load_regulator

    return closed_loop(cm, load_regulator(path))


def register(app: typer.Typer) -> None:
    """Add ``export`` and ``import`` to the main app."""

    @app.command("export")
    def export_cmd(
        model: Annotated[str, typer.Argument(help="Model name or spec file.")],
        to: Annotated[
            str, typer.Option("--to", help="daveml, fmu, c, simulink, mat or a plug-in exporter.")
        ],  # fmt: skip
        out: Annotated[
            Path,
            typer.Option("--out", help="Output file (.dml/.fmu/.mat) or directory (c, simulink)."),
        ],  # fmt: skip
        closed_loop: Annotated[
            str | None,
            typer.Option("--closed-loop", help="Controller file: export the closed loop."),
        ] = None,
        speed: Annotated[
            str | None,
            typer.Option(
                "--speed",
                help="Start (fmu, simulink) or "
                "trim speeds (mat, comma-separated) of level flight, ft/s.",
            ),
        ] = None,
        altitude: Annotated[str, typer.Option("--altitude", help="Altitude, ft.")] = "0",
        system: Annotated[
            str,
            typer.Option(
                "--system", help="sim (12 states + lags) or steady (9 states) for c/fmu/simulink."
            ),
        ] = "sim",
        source: Annotated[bool, typer.Option("--source", help="fmu: a source FMU.")] = False,
        opt: Annotated[
            str, typer.Option("--opt", help="fmu: C optimization flag (-O0 compiles fastest).")
        ] = "-O1",
        json_out: JsonOpt = False,
        debug: DebugOpt = False,
    ) -> None:
        """Export a model to another tool: DAVE-ML, FMU (FMI 2.0 ME+CS), C, Simulink, .mat."""
        from upsetlab.catalog import load_model
        from upsetlab.errors import InputError

        cm = load_model(model)
        _check_export_options(cm, to, out, speed, altitude)
        if system not in ("sim", "steady"):
            raise InputError(f"--system: {system!r} is not 'sim' or 'steady'")
        sysm = cm.sim if system == "sim" else cm.steady
        if closed_loop is not None:
            if to in ("daveml", "mat"):
                raise InputError(f"--closed-loop: not available with --to {to}")
            loop = _closed_loop(cm, closed_loop)
            # a regulator's closed loop has .sim/.steady Systems; a DAVE-ML loop is one
            sysm = getattr(loop, system, loop) if hasattr(loop, "sim") else loop
        info: dict = {"model": cm.name, "to": to}
        if to == "daveml":
            from upsetlab.exchange.daveml import export_daveml, validate_structure

            path = export_daveml(cm.spec, out)
            info.update(path=str(path), problems=validate_structure(path))
        elif to in ("fmu", "simulink", "c"):
            x0 = u0 = None
            start = _start_point(cm, speed.split(",")[0] if speed else None, altitude)
            if start is not None and closed_loop is None:
                t, xs, u = start
                x0 = xs if system == "sim" else t.point[0]
                u0 = u
            if to == "fmu":
                from upsetlab.exchange.fmu import export_fmu

                if opt not in ("-O0", "-O1", "-O2", "-O3", "-Os"):
                    raise InputError(f"--opt: {opt!r} is not one of -O0, -O1, -O2, -O3, -Os")
                kind = "source" if source else "binary"
                res = export_fmu(sysm, out, x0=x0, u0=u0, kind=kind, opt=opt)
                info.update(res.to_dict())
            elif to == "simulink":
                from upsetlab.exchange.simulink import export_simulink

                code = export_simulink(sysm, out, cm.name, x0=x0)
                info.update(code.to_dict())
            else:
                from upsetlab.exchange.codegen import generate_c

                info.update(generate_c(sysm, out, cm.name).to_dict())
        elif to == "mat":
            from upsetlab.analysis.linear import linearize
            from upsetlab.analysis.lpv import lpv_family
            from upsetlab.exchange.simulink import export_mat

            trims = []
            for s in speed.split(",") if speed else []:
                trims.append(_start_point(cm, s.strip(), altitude)[0])
            lin = [linearize(cm, *t.point) for t in trims]
            fam = lpv_family(cm, trims) if len(trims) > 1 else None
            path = export_mat(out, system=cm.steady, trims=trims, linear=lin, lpv=fam)
            info.update(path=str(path), trims=len(trims), lpv_points=len(trims) if fam else 0)
        else:
            from upsetlab import plugins

            exporters = plugins.exporters()
            if to not in exporters:
                raise InputError(
                    f"--to: {to!r} is not one of {', '.join((*BUILTIN_TARGETS, *exporters))}"
                )
            info.update(path=str(exporters[to](cm, out)))
        if json_out:
            echo_json(info)
        else:
            where = info.get("path") or info.get("directory")
            typer.echo(f"{cm.name}: wrote {to} to {where}")

    @app.command("import")
    def import_cmd(
        file: Annotated[Path, typer.Argument(help="DAVE-ML aerodynamic model (.dml).")],
        out: Annotated[Path, typer.Option("--out", help="Spec file to write (.yaml).")],
        inertia: Annotated[
            Path | None, typer.Option("--inertia", help="DAVE-ML mass properties (.dml).")
        ] = None,  # fmt: skip
        name: Annotated[str | None, typer.Option("--name", help="Model name.")] = None,
        check: Annotated[
            bool,
            typer.Option("--check/--no-check", help="Run the file's checkData cases (default on)."),
        ] = True,  # fmt: skip
        json_out: JsonOpt = False,
        debug: DebugOpt = False,
    ) -> None:
        """Import a DAVE-ML (AIAA S-119) model into an aircraft spec (checkData run first)."""
        from upsetlab.exchange.daveml import read_daveml, spec_from_daveml
        from upsetlab.model.inputs import check_output_path, read_bytes

        check_output_path(out, "--out", (".yaml", ".yml", ".json"))
        for path, field in ((file, "file"), (inertia, "--inertia")):
            if path is not None:  # a regular file of bounded size (lxml would block on a FIFO)
                read_bytes(path, what=f"DAVE-ML {field}")
        spec = spec_from_daveml(file, inertia=inertia, name=name, check=check)
        spec.save(out, header=f"Imported from DAVE-ML {file.name} by upsetlab import.")
        res = read_daveml(file).check(raise_on_failure=False) if check else None
        info = {"spec": str(out), "name": spec.name,
                "check_cases": res.cases if res else 0, "check_values": res.values if res else 0,
                "worst_error_over_tolerance": res.worst if res else None}  # fmt: skip
        if json_out:
            echo_json(info)
        else:
            msg = f"{spec.name}: wrote {out}"
            if res:
                msg += f" (checkData: {res.cases} cases, {res.values} values passed)"
            typer.echo(msg)
