"""What the command groups share: option types, quantities, steady motions, models, JSON.

The analysis commands build a steady motion from the options: ``--speed`` with ``--gamma`` (climb or
descent), ``--turn-rate`` or ``--bank`` (coordinated turn), ``--sideslip`` (steady-heading
sideslip), or an explicit ``--regulate V,gamma,psi_dot`` (set points from the other options,
or inline as ``name=value``). ``--stuck aileron=5deg`` sticks an effector, ``--set xcg=0.30``
changes a parameter. Values accept units (``5deg``, ``150kt``, ``0.3rad/s``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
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


def quantity(text: str | None, field: str, expected: str | None = None) -> float | None:
    """A number with an optional unit of dimension ``expected``, in internal units."""
    from upsetlab.model.units import parse_quantity

    if text is None:
        return None
    return parse_quantity(text, field=field, expected=expected)[0]


def _bounded(value: float | None, field: str, low: float, high: float, what: str) -> None:
    if value is not None and not low <= value <= high:
        raise InputError(f"{field}: {value:.6g} is outside [{low:.6g}, {high:.6g}] "
                         f"(expected {what})")  # fmt: skip


def build_motion(speed, altitude, gamma, turn_rate, bank, sideslip, regulate, coordination,
                 spec=None):  # fmt: skip
    """The :class:`~upsetlab.analysis.motions.SteadyMotion` of the command-line options.

    Each option is parsed with its dimension (``--speed 5deg`` is refused) and checked for
    its physical range (airspeed from the model's ``aerodynamics.min_airspeed`` to 30000 ft/s,
    altitude within the atmosphere model's range, |gamma| <= 90 deg, |bank| and |sideslip| <
    90 deg); ``spec`` is the model's spec (its atmosphere and minimum airspeed).
    """
    from upsetlab.analysis import motions as mo
    from upsetlab.analysis.variables import canonical
    from upsetlab.model.inputs import FLIGHT_DIMENSIONS, MAX_AIRSPEED, check_parameter

    half = math.pi / 2
    atmosphere = None if spec is None else spec.atmosphere.model
    v_min = 0.0 if spec is None else spec.aerodynamics.min_airspeed
    V = quantity(speed, "--speed", "velocity")
    if V is not None and not (0.0 < V and v_min <= V <= MAX_AIRSPEED):
        raise InputError(f"--speed: {V:.6g} ft/s is not an airspeed of this model (expected "
                         f"{v_min:g} <= V <= {MAX_AIRSPEED:g} ft/s)")  # fmt: skip
    h = quantity(altitude, "--altitude", "length") or 0.0
    check_parameter("altitude", h, field="--altitude", atmosphere=atmosphere)
    g = quantity(gamma, "--gamma", "angle")
    _bounded(g, "--gamma", -half, half, "a flight-path angle within +-90 deg, in rad")
    tr = quantity(turn_rate, "--turn-rate", "angular_rate")
    ph = quantity(bank, "--bank", "angle")
    _bounded(ph, "--bank", -half * 0.999, half * 0.999, "a bank angle within +-90 deg, in rad")
    sb = quantity(sideslip, "--sideslip", "angle")
    _bounded(sb, "--sideslip", -half * 0.999, half * 0.999, "a sideslip within +-90 deg, in rad")
    if coordination not in ("beta", "n_y"):
        raise InputError(f"--coordination: {coordination!r} is unknown (expected beta or n_y)")
    if regulate.strip() and not regulate.replace(",", "").strip():
        raise InputError(f"--regulate: {regulate!r} names nothing (expected e.g. V,gamma,psi_dot)")
    if regulate.strip():
        given = {"V": V, "gamma": g, "psi_dot": tr, "phi": ph, "beta": sb}
        reg: dict[str, float] = {}
        for item in regulate.split(","):
            item = item.strip()
            if not item:
                continue
            name = item.split("=", 1)[0].strip()
            try:
                key = canonical(name)
            except InputError:
                raise InputError(
                    f"--regulate: {name!r} is not a variable (expected e.g. V, gamma, psi_dot, "
                    "beta, phi, p, q, r, n_y, climb_rate, alpha, theta)"
                ) from None
            if key in reg:
                raise InputError(f"--regulate: {name!r} is given twice (expected each once)")
            if "=" in item:
                val = item.split("=", 1)[1].strip()
                reg[key] = quantity(  # type: ignore[assignment]
                    val, f"--regulate {name}", FLIGHT_DIMENSIONS.get(key)
                )
                continue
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
    spec, params = spec_and_params(model, stuck, set_, damage)
    return compile_spec(model, spec, stuck, set_, damage), params


def compile_spec(model: str, spec, stuck: str, set_: str, damage: str = ""):
    """The compiled model of ``spec`` (an unmodified named model comes from the catalog's
    cache, compiled once per process)."""
    from upsetlab.catalog import entries, load_model
    from upsetlab.model.compiled import compile_model

    unmodified = not stuck.strip() and not set_.strip() and not (damage or "").strip()
    if unmodified and model in {e.name for e in entries()}:
        return load_model(model)
    return compile_model(spec)


def spec_and_params(model: str, stuck: str, set_: str, damage: str = ""):
    """The spec with ``--stuck`` and ``--set`` applied, and the parameter values (validated,
    not compiled: check the other options before the expensive step).

    ``--stuck`` positions are parsed in the effector's unit and must lie within its limits;
    ``--set`` names must be parameters of the model (or ``xcg``, ``weight``), in their
    dimension and physical domain (see :func:`upsetlab.modifications.apply_modifications`).
    """
    from upsetlab.catalog import load_spec
    from upsetlab.modifications import apply_modifications, parse_assignments

    store_models()
    spec = load_spec(model)
    dims = {e.name: {"angle": "angle", "force": "force"}.get(e.unit, "none")
            for e in spec.effectors}  # fmt: skip
    for name, pos in parse_assignments(stuck, "--stuck", dims).items():
        e = spec.effector(name)
        if not e.min <= pos <= e.max:
            unit = " rad" if e.unit == "angle" else ""
            raise InputError(
                f"--stuck {name}: position {pos:.6g}{unit} is beyond the effector's limits "
                f"[{e.min:.6g}, {e.max:.6g}]{unit}"
            )
    return apply_modifications(spec, stuck, set_, damage)


def name_list(text: str | None, field: str) -> list[str] | None:
    """Comma-separated names: ``None`` for no text, refused when the text names nothing
    (``",,"``) or repeats a name."""
    if text is None or not text.strip():
        return None
    names = [s.strip() for s in text.split(",") if s.strip()]
    if not names:
        raise InputError(f"{field}: {text!r} names nothing (expected comma-separated names)")
    for i, n in enumerate(names):
        if n in names[:i]:
            raise InputError(f"{field}: {n!r} is given twice (expected each name once)")
    return names


def output_path(path, field: str, suffixes) -> None:
    """Refuse an output path before the work starts (missing folder, unknown extension)."""
    from upsetlab.model.inputs import check_output_path

    if path is not None:
        check_output_path(path, field, suffixes)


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
    """Let model names resolve to the specs saved in the store (``--db`` or the default).

    ``--db`` reaches the lookup through ``UPSETLAB_DB``, which :func:`upsetlab.cli.main` sets
    for the command's duration only; nothing here is left set for a later command run in the
    same process. ``db`` is accepted for the callers' symmetry with :func:`open_store`.
    """
    from upsetlab import catalog

    del db  # (main() has put it in UPSETLAB_DB for this command)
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


#: Options of every analysis command that are not inputs of its result.
_STORE_OPTIONS = ("save", "tag", "db", "debug")


def command_inputs(values: Mapping[str, Any]) -> dict[str, Any]:
    """A command's options as the inputs recorded with its saved results: ``locals()`` taken
    as the command's first statement (its parameters only), without the store and debug
    options, paths as text."""
    return {k: str(v) if isinstance(v, Path) else v for k, v in values.items()
            if k not in _STORE_OPTIONS}  # fmt: skip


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
