"""What the command groups share: option types, quantities, steady motions, models, JSON.

The analysis commands build a steady motion from the options: ``--speed`` with ``--gamma`` (climb or
descent), ``--turn-rate`` or ``--bank`` (coordinated turn), ``--sideslip`` (steady-heading
sideslip), or an explicit ``--regulate V,gamma,psi_dot`` (set points from the other options,
or inline as ``name=value``). ``--stuck aileron=5deg`` sticks an effector, ``--set xcg=0.30``
changes a parameter. Values accept units (``5deg``, ``150kt``, ``0.3rad/s``).
"""

from __future__ import annotations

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
Damage = Annotated[
    str, typer.Option("--damage", help="Damage fractions 0..1, e.g. vertical_tail=1.")
]
Regulate = Annotated[
    str,
    typer.Option(
        "--regulate", help="Regulated variables, e.g. V,gamma,psi_dot (or V=502,gamma=0.05)."
    ),
]
SetOpt = Annotated[str, typer.Option("--set", help="Parameters, e.g. xcg=0.30,weight=20500.")]
Method = Annotated[str, typer.Option("--method", help="newton or ipopt.")]
Coord = Annotated[str, typer.Option("--coordination", help="Turns: beta (=0) or n_y (=0).")]


def quantity(text: str | None, field: str) -> float | None:
    """A number with an optional unit, in internal units (``None`` stays ``None``)."""
    from upsetlab.model.units import parse_quantity

    if text is None:
        return None
    return parse_quantity(text, field=field)[0]


def build_motion(speed, altitude, gamma, turn_rate, bank, sideslip, regulate, coordination):
    """The :class:`~upsetlab.analysis.motions.SteadyMotion` of the command-line options."""
    from upsetlab.analysis import motions as mo
    from upsetlab.analysis.variables import canonical

    V = quantity(speed, "--speed")
    h = quantity(altitude, "--altitude") or 0.0
    g = quantity(gamma, "--gamma")
    tr = quantity(turn_rate, "--turn-rate")
    ph = quantity(bank, "--bank")
    sb = quantity(sideslip, "--sideslip")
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
                reg[key] = quantity(val, f"--regulate {name}")  # type: ignore[assignment]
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


def model_and_params(model: str, stuck: str, set_: str, damage: str = ""):
    """The compiled model with ``--stuck``, ``--damage`` and ``--set`` applied, and the
    parameter values."""
    from upsetlab.catalog import load_spec
    from upsetlab.model.compiled import compile_model
    from upsetlab.modifications import apply_modifications, parse_assignments

    store_models()
    spec = load_spec(model)
    for name, pos in parse_assignments(stuck, "--stuck").items():
        e = spec.effector(name)
        if not e.min <= pos <= e.max:
            unit = " rad" if e.unit == "angle" else ""
            raise InputError(
                f"--stuck {name}: position {pos:.6g}{unit} is beyond the effector's limits "
                f"[{e.min:.6g}, {e.max:.6g}]{unit}"
            )
    spec, params = apply_modifications(spec, stuck, set_, damage)
    return compile_model(spec), params


def echo_json(data: Any, indent: int | None = 1) -> None:
    """Print result data as JSON (valid JSON: no NaN; see :func:`upsetlab.results.to_json`)."""
    from upsetlab.results import to_json

    typer.echo(to_json(data, indent=indent))


def check_motion(motion: str, gamma, turn_rate, bank, sideslip) -> None:
    """Refuse a ``--motion`` name without the option that defines it."""
    if motion not in ("level", "climb", "turn", "sideslip"):
        raise InputError(f"--motion: {motion!r} is unknown (expected level, climb, turn, sideslip)")
    if motion == "climb" and gamma is None:
        raise InputError("--motion climb: give --gamma (flight-path angle)")
    if motion == "turn" and turn_rate is None and bank is None:
        raise InputError("--motion turn: give --turn-rate or --bank")
    if motion == "sideslip" and sideslip is None:
        raise InputError("--motion sideslip: give --sideslip")


# -- the store: --save [--tag T] [--db URL] on every analysis command ----------------------------
SaveOpt = Annotated[
    bool, typer.Option("--save", help="Save the result in the store (see `upsetlab db`).")
]
TagOpt = Annotated[
    list[str] | None, typer.Option("--tag", help="Tag of the saved result (repeatable).")
]
DbOpt = Annotated[
    str | None,
    typer.Option("--db", help="Store: SQLite path or URL (default UPSETLAB_DB, or the user's "
                 "data folder)."),
]  # fmt: skip


def spec_of(model: str, stuck: str, set_: str):
    """The aircraft spec a command runs on (``--stuck`` applied; ``--set`` values are
    parameters, recorded with the command's options)."""
    from upsetlab.catalog import load_spec
    from upsetlab.modifications import apply_modifications

    return apply_modifications(load_spec(model), stuck, set_)[0]


def _find_in_store(name: str):
    from upsetlab.store.provider import find_spec

    return find_spec(name)


def store_models(db: str | None = None) -> None:
    """Let model names resolve to the specs saved in the store (``--db`` or the default)."""
    from upsetlab import catalog

    if db is not None:
        from upsetlab.store import provider

        provider.url = db
    catalog.register_spec_provider("store", _find_in_store)


def open_store(db: str | None, **kw: Any):
    """The store of ``--db`` (an older schema: offer the upgrade when run from a terminal)."""
    import sys

    from upsetlab.store import Store, StoreError

    try:
        return Store(db, **kw)
    except StoreError as exc:
        if "older than" not in str(exc) or not sys.stdin.isatty():
            raise
        if not typer.confirm(f"{exc}. Upgrade it now?", default=False, err=True):
            raise
        return Store(db, upgrade=True, **kw)


def save_results(
    save: bool,
    tags: list[str] | None,
    db: str | None,
    results: list[Any],
    *,
    model: str | None = None,
    spec: Any = None,
    inputs: dict[str, Any] | None = None,
    chain: bool = True,
) -> list[str]:
    """With ``--save``, store ``results`` (in order; with ``chain`` each later one records the
    first as its parent) with the command's options as inputs, and print their ids on stderr.

    ``spec`` is the aircraft the command used; when ``--stuck`` changed it, it is stored as a
    derived model (``<model>~<hash>``) whose parent is the named model.
    """
    if not save:
        if tags:
            raise InputError("--tag: give --save too (tags label a saved result)")
        return []
    from upsetlab.catalog import load_spec
    from upsetlab.store import spec_hash

    ids: list[str] = []
    with open_store(db) as st:
        model_name = None
        if spec is not None:
            from pathlib import Path

            base = load_spec(model) if model is not None else spec
            # the name the user gave (built-in or stored), or a spec file's own name
            is_file = model is None or Path(model).suffix in (".yaml", ".yml", ".json")
            base_rec = st.save_model(base, name=base.name if is_file else model)
            model_name = base_rec.name
            h = spec_hash(spec)
            if h != base_rec.content_hash:
                derived = st.save_model(
                    spec, name=f"{base_rec.name}~{h[:8]}", parent=base_rec.name,
                    provenance={"derived_from": base_rec.name, "options": inputs or {}},
                )  # fmt: skip
                model_name = derived.name
        for r in results:
            if r is None:
                continue
            parents = ids[:1] if chain and ids else []
            ids.append(st.save(r, tags=tags or (), model=model_name,
                               inputs={"cli": inputs or {}}, parents=parents))  # fmt: skip
        url = st.stats()["url"]
    for rid in ids:
        typer.echo(f"saved {rid} to {url}", err=True)
    return ids
