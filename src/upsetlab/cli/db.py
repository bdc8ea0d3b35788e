"""Command group ``upsetlab db``: the model and result store.

``init`` creates (or checks) a store, ``list`` shows results (or ``--models``), ``show`` one
result's provenance, ``export``/``import`` move results and models as a bundle file (``import``
also takes an aircraft spec file, stored as a model usable by name everywhere), ``rm`` deletes
results or a model, ``gc`` removes the blobs nothing points at, ``upgrade`` migrates an older
store. Every command takes ``--db URL`` (default ``UPSETLAB_DB`` or the user's data folder).
"""

from __future__ import annotations

from datetime import datetime
from pathlib import Path
from typing import Annotated, Any

import typer

from upsetlab.cli.common import DbOpt, DebugOpt, JsonOpt, echo_json
from upsetlab.errors import InputError

db_app = typer.Typer(help="The model and result store (SQLite by default, PostgreSQL by URL).",
                     no_args_is_help=True)  # fmt: skip


def register(app: typer.Typer) -> None:
    """Add ``db`` to the main app."""
    app.add_typer(db_app, name="db")


def _open(db: str | None, **kw: Any):
    from upsetlab.cli.common import open_store

    return open_store(db, **kw)


def _time(text: str | None, field: str) -> datetime | None:
    if text is None:
        return None
    try:
        return datetime.fromisoformat(text)
    except ValueError:
        raise InputError(
            f"{field}: {text!r} is not an ISO date/time (e.g. 2026-05-01T12:00)"
        ) from None


def _params(items: list[str] | None) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for item in items or []:
        if "=" not in item:
            raise InputError(f"--param: {item!r} is not NAME=VALUE or NAME=LOW..HIGH")
        name, value = (s.strip() for s in item.split("=", 1))
        if ".." in value:
            lo, hi = value.split("..", 1)
            out[name] = (_num(lo, name) if lo else None, _num(hi, name) if hi else None)
        else:
            try:
                out[name] = float(value)
            except ValueError:
                out[name] = value
    return out


def _num(text: str, name: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise InputError(f"--param {name}: {text!r} is not a number") from None


@db_app.command("init")
def init_cmd(db: DbOpt = None, json_out: JsonOpt = False, debug: DebugOpt = False) -> None:
    """Create the store (or check an existing one) and print where it is."""
    with _open(db) as st:
        s = st.stats()
    if json_out:
        echo_json(s)
        return
    typer.echo(f"store {s['url']}: schema version {s['schema_version']}, {s['models']} "
               f"models, {s['results']} results, {s['blobs']} blobs "
               f"({s['blob_bytes']} bytes)")  # fmt: skip


@db_app.command("list")
def list_cmd(
    kind: Annotated[str | None, typer.Option("--kind", help="trim, trim_branch, ...")] = None,
    model: Annotated[str | None, typer.Option("--model", help="Model name.")] = None,
    tag: Annotated[list[str] | None, typer.Option("--tag", help="Tag (repeatable: all).")] = None,
    since: Annotated[str | None, typer.Option("--since", help="ISO time (UTC).")] = None,
    until: Annotated[str | None, typer.Option("--until", help="ISO time (UTC).")] = None,
    param: Annotated[
        list[str] | None, typer.Option("--param", help="NAME=VALUE or NAME=LOW..HIGH.")
    ] = None,
    models: Annotated[bool, typer.Option("--models", help="List models instead.")] = False,
    limit: Annotated[int, typer.Option("--limit", help="At most this many.")] = 100,
    db: DbOpt = None,
    json_out: JsonOpt = False,
    debug: DebugOpt = False,
) -> None:
    """List stored results (newest first) or models."""
    from upsetlab.model.inputs import check_count

    check_count(limit, "--limit", low=1, high=10**6)
    with _open(db, create=False) as st:
        if models:
            recs = st.models(name=model, tag=tag[0] if tag else None)
            if json_out:
                echo_json([r.to_dict() for r in recs])
                return
            for m in recs:
                par = f" (from {m.parent})" if m.parent else ""
                typer.echo(f"{m.name}@{m.version}  {m.content_hash[:12]}  "
                           f"{m.created_at:%Y-%m-%d %H:%M}{par}  {' '.join(m.tags)}")  # fmt: skip
            return
        recs = st.query(kind=kind, model=model, tag=tag, since=_time(since, "--since"),
                        until=_time(until, "--until"), params=_params(param),
                        limit=limit)  # fmt: skip
    if json_out:
        echo_json([r.to_dict() for r in recs])
        return
    for r in recs:
        typer.echo(f"{r.id[:12]}  {r.kind:<12} {r.model_name or '-':<16} "
                   f"{r.created_at:%Y-%m-%d %H:%M:%S}  {' '.join(r.tags)}")  # fmt: skip


@db_app.command("show")
def show_cmd(
    rid: Annotated[str, typer.Argument(help="Result id (a unique prefix will do).")],
    data: Annotated[bool, typer.Option("--data", help="Include the result's data.")] = False,
    db: DbOpt = None,
    json_out: JsonOpt = False,
    debug: DebugOpt = False,
) -> None:
    """One result's provenance (and with --data its content)."""
    with _open(db, create=False) as st:
        rec = st.record(rid)
        out = rec.to_dict()
        if data:
            obj = st.load(rec.id)
            out["data"] = obj.to_dict() if hasattr(obj, "to_dict") else None
    if json_out:
        echo_json(out)
        return
    for k, v in out.items():
        typer.echo(f"{k}: {v}")


@db_app.command("export")
def export_cmd(
    path: Annotated[Path, typer.Argument(help="Bundle file to write (.zip).")],
    ids: Annotated[list[str] | None, typer.Argument(help="Result ids (default: all).")] = None,
    tag: Annotated[str | None, typer.Option("--tag", help="Results with this tag.")] = None,
    db: DbOpt = None,
    debug: DebugOpt = False,
) -> None:
    """Write results and their models to a bundle file for sharing."""
    from upsetlab.store import export_bundle

    with _open(db, create=False) as st:
        sel = list(ids) if ids else None
        if tag is not None:
            sel = (sel or []) + [r.id for r in st.query(tag=tag)]
        n = export_bundle(st, path, sel)
    typer.echo(f"exported {n['results']} results, {n['models']} models to {path}")


@db_app.command("import")
def import_cmd(
    path: Annotated[Path, typer.Argument(help="Bundle (.zip) or aircraft spec (.yaml/.json).")],
    name: Annotated[str | None, typer.Option("--name", help="Model name (spec files).")] = None,
    tag: Annotated[list[str] | None, typer.Option("--tag", help="Model tag (spec files).")] = None,
    parent: Annotated[str | None, typer.Option("--parent", help="Parent model.")] = None,
    db: DbOpt = None,
    debug: DebugOpt = False,
) -> None:
    """Add a bundle's results and models, or an aircraft spec as a model version."""
    from upsetlab.store import import_bundle

    if not path.exists():
        raise InputError(f"import: file {str(path)!r} does not exist")
    with _open(db) as st:
        if path.suffix in (".yaml", ".yml", ".json"):
            from upsetlab.model.spec import AircraftSpec

            rec = st.save_model(AircraftSpec.load(path), name=name, tags=tag or (), parent=parent,
                                provenance={"file": str(path.resolve())})  # fmt: skip
            typer.echo(f"model {rec.name}@{rec.version} ({rec.content_hash[:12]})")
            return
        n = import_bundle(st, path)
    typer.echo(f"imported {n['results']} results ({n['skipped']} already there), "
               f"{n['models']} models")  # fmt: skip


@db_app.command("rm")
def rm_cmd(
    ids: Annotated[list[str] | None, typer.Argument(help="Result ids.")] = None,
    model: Annotated[str | None, typer.Option("--model", help="Remove a model instead.")] = None,
    version: Annotated[int | None, typer.Option("--version", help="Only this version.")] = None,
    db: DbOpt = None,
    debug: DebugOpt = False,
) -> None:
    """Remove results (their blobs go with `db gc`) or a model's versions."""
    with _open(db, create=False) as st:
        if model is not None:
            n = st.remove_model(model, version)
            typer.echo(f"removed {n} model versions")
            return
        if not ids:
            raise InputError("rm: give result ids or --model NAME")
        typer.echo(f"removed {st.remove(ids)} results")


@db_app.command("gc")
def gc_cmd(db: DbOpt = None, json_out: JsonOpt = False, debug: DebugOpt = False) -> None:
    """Delete blobs no result points at, and check the others."""
    with _open(db, create=False) as st:
        out = st.gc()
        out["damaged_blobs"] = st.check()
    if json_out:
        echo_json(out)
        return
    typer.echo(f"removed {out['blobs_removed']} blobs ({out['bytes_removed']} bytes); "
               f"{len(out['damaged_blobs'])} damaged")  # fmt: skip
    if out["damaged_blobs"]:
        raise SystemExit(1)


@db_app.command("upgrade")
def upgrade_cmd(db: DbOpt = None, debug: DebugOpt = False) -> None:
    """Migrate a store of an older schema to this upsetlab's (back it up first)."""
    from upsetlab.store import Store, StoreError

    try:
        Store(db, create=False).close()
        typer.echo("store is up to date")
        return
    except StoreError as exc:
        if "older" not in str(exc):
            raise
    with Store(db, create=False, upgrade=True) as st:
        typer.echo(f"upgraded {st.stats()['url']} to schema version {st.stats()['schema_version']}")
