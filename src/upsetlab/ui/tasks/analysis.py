"""The work behind the analysis pages: form values in, plain result data out.

Each ``run_*`` function takes a request of plain values (text as typed in the page's fields,
numbers with optional units, never evaluated) and returns plain data: picklable, so it can run
in a job process, and the same data the figures (:mod:`upsetlab.ui.figures`) draw and the store
keeps. Models are named (a built-in model or one saved in the store): no path given in a form
is ever opened. Bad input raises :class:`~upsetlab.errors.InputError` naming the field.

Impairments are parameters of the compiled model (the catalog's compiled model is reused):
stuck effectors (``<e>.stuck``, ``<e>.position``), weakened ones (``<e>.effectiveness``), engines
out (``<engine>.factor = 0``), damage cases (``damage.<case>`` fractions). ``xcg`` (a fraction
of the chord) changes the spec, which is compiled then; ``weight`` becomes ``mass``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

from upsetlab.errors import InputError

Progress = Callable[[float, str], None] | None

#: Steady motions a page offers, with the fields each needs.
MOTIONS = {
    "level": ("V", "altitude"),
    "climb": ("V", "gamma", "altitude"),
    "turn": ("V", "turn_rate|bank", "gamma", "altitude"),
    "sideslip": ("V", "sideslip", "gamma", "altitude"),
    "general": ("regulate", "altitude"),
}
TRIM_METHODS = ("newton", "ipopt")
IPOPT_OBJECTIVES = ("effort", "deviation")
CONTINUATION_METHODS = ("arclength", "kwatny-chang", "nrs", "natural")


# -- models -------------------------------------------------------------------------------------
def check_model_name(name: Any, field: str = "model") -> str:
    """A model name as a form may give it: a built-in or stored model, never a path (the
    rules of :func:`upsetlab.ui.context.check_name`; a spec file's name is refused too)."""
    from upsetlab.ui.context import check_name

    name = check_name(name.strip() if isinstance(name, str) else name, field)
    if name.lower().endswith((".yaml", ".yml", ".json")):
        raise InputError(f"{field}: {name!r} is a file name (expected a model name)")
    return name


def resolve_spec(name: str, db: str | None = None):
    """The spec of a built-in model or of a model saved in the store ``db``."""
    from upsetlab import catalog

    name = check_model_name(name)
    builtin = {e.name for e in catalog.entries()}
    if name in builtin:  # the spec of the process's compiled model (compiled once, kept)
        return catalog.load_model(name).spec
    from upsetlab.store import provider

    provider.install()  # the catalog consults the store (the url stays the caller's)
    spec = provider.find_spec(name, db)
    if spec is None:
        known = ", ".join(sorted(builtin))
        raise InputError(f"model: {name!r} is neither a built-in model ({known}) nor a model "
                         "saved in the store")  # fmt: skip
    return spec


def resolve_model(
    name: str, db: str | None = None, spec_changes: Mapping[str, float] | None = None
):
    """(compiled model, spec, parameter values) of a named model with ``xcg``/``weight``
    applied (the catalog's compiled model when nothing changes the spec)."""
    from upsetlab import catalog
    from upsetlab.model.compiled import compile_model
    from upsetlab.modifications import apply_parameters

    spec0 = resolve_spec(name, db)
    spec, params = apply_parameters(spec0, dict(spec_changes or {}), field="parameters")
    if spec is spec0 and name in {e.name for e in catalog.entries()}:
        return catalog.load_model(name), spec, params
    return compile_model(spec), spec, params


def effector_units(spec) -> dict[str, str]:
    """Effector name -> unit (``angle``, ``none``, ``force``)."""
    return {e.name: e.unit for e in spec.effectors}


# -- parsing ------------------------------------------------------------------------------------
def _text(req: Mapping[str, Any], key: str) -> str:
    v = req.get(key)
    if v is None:
        return ""
    if isinstance(v, int | float) and not isinstance(v, bool):
        return repr(float(v))
    if not isinstance(v, str):
        raise InputError(f"{key}: {v!r} is not text (expected e.g. '100' or '5deg')")
    return v.strip()


def quantity(req: Mapping[str, Any], key: str, dim: str | None, default: float | None = None):
    """A field's value in internal units (``None``/``default`` when empty)."""
    from upsetlab.model.units import parse_quantity

    s = _text(req, key)
    if not s:
        return default
    return parse_quantity(s, field=key, expected=dim)[0]


def count(req: Mapping[str, Any], key: str, default: int, low: int, high: int) -> int:
    """A whole number field in ``[low, high]`` (``default`` when empty)."""
    from upsetlab.model.inputs import check_count

    v = quantity(req, key, "none")
    return default if v is None else check_count(v, key, low=low, high=high)


def _assignments(req, key, spec, dims) -> dict[str, float]:
    from upsetlab.modifications import parse_assignments

    return parse_assignments(_text(req, key), key, dims)


def impairments(req: Mapping[str, Any], spec) -> tuple[dict[str, float], dict[str, float],
                                                       dict[str, float]]:  # fmt: skip
    """(stuck, params, spec changes) from the fields ``stuck`` (``aileron=5deg``),
    ``weakened`` (``elevator=0.5``), ``engines_out`` (``engine_left``), ``damage``
    (``vertical_tail=0.5``) and ``set`` (``xcg=0.3,weight=55lbf,x_cg=...``)."""
    from upsetlab.model.equations import parameters_of
    from upsetlab.model.inputs import check_parameter
    from upsetlab.modifications import parse_damage, set_dimensions

    eu = effector_units(spec)
    stuck_dims = {n: {"angle": "angle", "force": "force"}.get(u, "none") for n, u in eu.items()}
    stuck = _assignments(req, "stuck", spec, stuck_dims)
    for name, pos in stuck.items():
        e = spec.effector(name)
        if not e.min <= pos <= e.max:
            raise InputError(f"stuck {name}: position {pos:.6g} is beyond the effector's limits "
                             f"[{e.min:.6g}, {e.max:.6g}]")  # fmt: skip
    params: dict[str, float] = {}
    for name, k in _assignments(req, "weakened", spec, dict.fromkeys(eu, "none")).items():
        if name in stuck:
            raise InputError(f"weakened {name}: the effector is stuck (expected one impairment)")
        params[f"{name}.effectiveness"] = check_parameter(
            f"{name}.effectiveness", k, field=f"weakened {name}")  # fmt: skip
    engines = [e.name for e in spec.engines]
    for name in (s.strip() for s in _text(req, "engines_out").split(",") if s.strip()):
        if name not in engines:
            raise InputError(f"engines_out: {name!r} is not an engine of {spec.name} "
                             f"(engines: {', '.join(engines) or 'none'})")  # fmt: skip
        params[f"{name}.factor"] = 0.0
    cases = [d.name for d in spec.damage]
    for name, fr in parse_damage(_text(req, "damage")).items():
        if name not in cases:
            raise InputError(f"damage: {name!r} is not a damage case of {spec.name} "
                             f"(cases: {', '.join(cases) or 'none'})")  # fmt: skip
        if not 0.0 <= fr <= 1.0:
            raise InputError(f"damage {name}: fraction {fr:.6g} is not in [0, 1]")
        params[f"damage.{name}"] = fr
    known = [q.name for q in parameters_of(spec, steady=True)]
    sets = _assignments(req, "set", spec, set_dimensions(spec, known))
    changes = {k: sets.pop(k) for k in ("xcg", "weight") if k in sets}
    params.update(sets)
    return stuck, params, changes


def motion_of(req: Mapping[str, Any], spec):
    """The steady motion of the form: ``motion`` (level, climb, turn, sideslip, general) and
    its fields ``V``, ``altitude``, ``gamma``, ``turn_rate`` or ``bank``, ``sideslip``,
    ``coordination``, ``regulate`` (``V=100,gamma=0,psi_dot=0``), ``heading``; each parsed
    with its dimension and checked for its physical range."""
    from upsetlab.analysis import motions as mo
    from upsetlab.analysis.variables import canonical
    from upsetlab.model.inputs import FLIGHT_DIMENSIONS, MAX_AIRSPEED, check_parameter

    kind = _text(req, "motion") or "level"
    if kind not in MOTIONS:
        raise InputError(f"motion: {kind!r} is unknown (expected one of {', '.join(MOTIONS)})")
    half = math.pi / 2
    h = quantity(req, "altitude", "length", 0.0)
    check_parameter("altitude", h, field="altitude", atmosphere=spec.atmosphere.model)
    heading = quantity(req, "heading", "angle", 0.0)
    eu = effector_units(spec)
    held = _assignments(req, "held", spec,
                        {n: {"angle": "angle", "force": "force"}.get(u, "none")
                         for n, u in eu.items()})  # fmt: skip
    for name, pos in held.items():
        e = spec.effector(name)
        if not e.min <= pos <= e.max:
            raise InputError(f"held {name}: position {pos:.6g} is beyond the effector's limits "
                             f"[{e.min:.6g}, {e.max:.6g}]")  # fmt: skip
    kw = {"heading": heading, "fixed": held}

    def bounded(key, dim, lim, what):
        v = quantity(req, key, dim)
        if v is not None and not abs(v) <= lim:
            raise InputError(f"{key}: {v:.6g} is outside +-{lim:.6g} (expected {what})")
        return v

    V = quantity(req, "V", "velocity")
    if V is not None and not (0.0 < V and spec.aerodynamics.min_airspeed <= V <= MAX_AIRSPEED):
        raise InputError(
            f"V: {V:.6g} ft/s is not an airspeed of this model (expected "
            f"{spec.aerodynamics.min_airspeed:g} <= V <= {MAX_AIRSPEED:g} ft/s)"
        )
    if kind == "general":
        reg: dict[str, float] = {}
        for item in (s.strip() for s in _text(req, "regulate").split(",") if s.strip()):
            if "=" not in item:
                raise InputError(f"regulate: {item!r} is not NAME=VALUE (e.g. V=100,gamma=0)")
            name, val = (s.strip() for s in item.split("=", 1))
            key = canonical(name)
            if key in reg:
                raise InputError(f"regulate: {name!r} is given twice (expected each once)")
            from upsetlab.model.units import parse_quantity

            reg[key] = parse_quantity(val, field=f"regulate {name}",
                                      expected=FLIGHT_DIMENSIONS.get(key))[0]  # fmt: skip
        if not reg:
            raise InputError("regulate: give the regulated variables (e.g. V=100,gamma=0,"
                             "psi_dot=0)")  # fmt: skip
        return mo.SteadyMotion(regulate=reg, altitude=h, speed_hint=V, **kw)
    if V is None:
        raise InputError("V: the airspeed is required")
    gamma = bounded("gamma", "angle", half, "a flight-path angle within +-90 deg") or 0.0
    if kind == "level":
        return mo.level(V, h, **kw)
    if kind == "climb":
        return mo.climb(V, gamma, h, **kw)
    if kind == "sideslip":
        beta = bounded("sideslip", "angle", 0.999 * half, "a sideslip within +-90 deg")
        if beta is None:
            raise InputError("sideslip: give the sideslip angle of the steady sideslip")
        return mo.sideslip(V, beta, gamma, h, **kw)
    tr = quantity(req, "turn_rate", "angular_rate")
    bank = bounded("bank", "angle", 0.999 * half, "a bank angle within +-90 deg")
    if (tr is None) == (bank is None):
        raise InputError("turn_rate, bank: give exactly one of them (the other follows)")
    coord = _text(req, "coordination") or "beta"
    return mo.turn(V, tr, bank=bank, gamma=gamma, altitude=h, coordination=coord, **kw)


def _regulated_for_free(motion, model, stuck, params):
    """With a stuck (or lost) effector the standard motions regulate one variable too many:
    drop ``beta`` (the lateral balance then settles the sideslip) when the system would not
    be square, as the envelope and control layers do."""
    from upsetlab.analysis.equilibrium import Equilibrium

    eq = Equilibrium(model, motion, params=params, stuck=stuck)
    if eq.square_message() and "beta" in motion.regulate and motion.kind != "sideslip":
        reg = {k: v for k, v in motion.regulate.items() if k != "beta"}
        m2 = motion.replace(regulate=reg)
        if not Equilibrium(model, m2, params=params, stuck=stuck).square_message():
            return m2, "beta dropped from the regulated set (one effector fewer is free)"
    return motion, ""


# -- trim ---------------------------------------------------------------------------------------
def run_trim(req: Mapping[str, Any], progress: Progress = None, *, db: str | None = None):
    """Trim a model: the request's motion, impairments and mode (``method`` newton or ipopt;
    ``objective`` effort or deviation). Returns ``{"trim": TrimResult.to_dict(), "units",
    "model", "notes"}``; with ``save`` true the trim is stored and its id returned too."""
    from upsetlab.analysis.trim import trim

    method = _text(req, "method") or "newton"
    if method not in TRIM_METHODS:
        raise InputError(f"method: {method!r} is unknown (expected {' or '.join(TRIM_METHODS)})")
    name = check_model_name(req.get("model"))
    spec0 = resolve_spec(name, db)
    stuck, params, changes = impairments(req, spec0)
    motion = motion_of(req, spec0)
    model, spec, extra = resolve_model(name, db, changes)
    params.update(extra)
    notes = []
    if method == "newton":
        motion, note = _regulated_for_free(motion, model, stuck, params)
        if note:
            notes.append(note)
    options = {}
    if method == "ipopt":
        obj = _text(req, "objective") or "effort"
        if obj not in IPOPT_OBJECTIVES:
            raise InputError(f"objective: {obj!r} is unknown (expected effort or deviation)")
        options["objective"] = obj
    if progress:
        progress(0.1, "trimming")
    res = trim(model, motion, method=method, params=params, stuck=stuck,
               options=options or None)  # fmt: skip
    out = {"model": name, "trim": res.to_dict(), "units": effector_units(spec), "notes": notes,
           "request": dict(req), "modes": []}  # fmt: skip
    if res.converged:  # the named modes of the linearization at the trim
        out["modes"] = [m.to_dict() for m in res.linearize().modes()]
    if req.get("save"):
        out["saved"] = save_result(res, name, spec, req, db=db, tags=("ui", "trim"))
    return out


def save_result(result, name: str, spec, req: Mapping[str, Any], *, db: str | None,
                tags=()) -> str:  # fmt: skip
    """Store a result with the page's request as its inputs; returns its id. A spec changed
    by ``xcg``/``weight`` is stored as a derived model ``<name>~<hash>``."""
    from upsetlab.store import Store, spec_hash

    with Store(db) as st:
        base = resolve_spec(name, db)
        rec = st.save_model(base, name=name)
        model_name = rec.name
        if spec_hash(spec) != rec.content_hash:
            h = spec_hash(spec)
            model_name = st.save_model(
                spec,
                name=f"{name}~{h[:8]}",
                parent=name,
                provenance={"derived_from": name, "ui": dict(req)},
            ).name
        return st.save(
            result,
            tags=tags,
            model=model_name,
            inputs={"ui": {k: v for k, v in req.items() if k != "save"}},
        )


# -- continuation -------------------------------------------------------------------------------
def parameter_choices(spec) -> dict[str, list[str]]:
    """Continuation parameters a page offers, by group: set points (those the chosen motion
    regulates apply), physical parameters, positions of effectors (to be given as stuck),
    damage fractions of the model's damage cases."""
    return {
        "set point": ["V", "gamma", "psi_dot", "beta", "phi"],
        "physical": ["weight", "mass", "x_cg", "altitude"],
        "stuck position": [f"{e.name}.position" for e in spec.effectors],
        "held effector": [e.name for e in spec.effectors],
        "damage fraction": [f"damage.{d.name}" for d in spec.damage],
    }


def run_continuation(req: Mapping[str, Any], progress: Progress = None, *, db: str | None = None):
    """Continue trims in one parameter (``parameter``; ``from``, ``to`` in its units; optional
    ``start``, ``direction`` +1/-1, ``method``, ``max_steps``). ``weight`` is continued as
    ``mass`` (the range divided by g). Returns ``{"branch": TrimBranch.to_dict(), "units",
    "model", "parameter", "notes"}`` (``saved`` with ``save``)."""
    from upsetlab.bifurcation.trim_branch import continue_trim
    from upsetlab.model.inputs import parameter_dimension

    name = check_model_name(req.get("model"))
    spec = resolve_spec(name, db)
    stuck, params, changes = impairments(req, spec)
    motion = motion_of(req, spec)
    parameter = _text(req, "parameter") or "V"
    method = _text(req, "method") or "arclength"
    if method not in CONTINUATION_METHODS:
        raise InputError(f"method: {method!r} is unknown (expected one of "
                         f"{', '.join(CONTINUATION_METHODS)})")  # fmt: skip
    dim = parameter_dimension(parameter, effector_units(spec))
    if parameter.endswith(".position"):
        eff = parameter[: -len(".position")]
        if eff not in stuck:
            raise InputError(f"parameter: {parameter!r} varies a stuck position, but {eff!r} is "
                             f"not stuck (give stuck {eff}=POSITION)")  # fmt: skip
    if parameter in effector_units(spec) and parameter not in motion.fixed:
        raise InputError(f"parameter: {parameter!r} varies a held effector, but {parameter!r} is "
                         f"not held (give held {parameter}=POSITION)")  # fmt: skip
    lo, hi = quantity(req, "from", dim), quantity(req, "to", dim)
    if lo is None or hi is None:
        raise InputError("from, to: give both ends of the parameter range")
    start = quantity(req, "start", dim)
    if lo == hi:
        raise InputError(f"from, to: the range is empty ({lo:.6g})")
    direction = 1 if hi > lo else -1
    key = parameter
    if parameter == "weight":  # continued as the mass
        g = getattr(spec.gravity, "g", 32.174)
        key, lo, hi = "mass", lo / g, hi / g
        start = None if start is None else start / g
    a, b = sorted((lo, hi))
    start = lo if start is None else start  # trimmed at the 'from' end unless told otherwise
    max_steps = count(req, "max_steps", 400, 1, 5000)
    model, spec, extra = resolve_model(name, db, changes)  # the form is checked: compile now
    params.update(extra)
    motion, note = _regulated_for_free(motion, model, stuck, params)
    notes = [note] if note else []
    if progress:
        progress(0.02, "starting trim")
    br = continue_trim(model, motion, key, (a, b), method=method, direction=direction,
                       start=start, stuck=stuck, params=params,
                       options={"max_steps": max_steps},
                       progress=None if progress is None else
                       (lambda f: progress(0.05 + 0.9 * f, "continuation")))  # fmt: skip
    out = {"model": name, "branch": br.to_dict(), "units": effector_units(spec), "notes": notes,
           "parameter": parameter, "request": dict(req)}  # fmt: skip
    if req.get("save"):
        out["saved"] = save_result(br, name, spec, req, db=db, tags=("ui", "continuation"))
    return out


# -- envelope -----------------------------------------------------------------------------------
def run_envelope(req: Mapping[str, Any], progress: Progress = None, *, db: str | None = None):
    """A maneuverability envelope in the plane ``x``-``y`` of two set points (``x_from``,
    ``x_to``, ``y_from``, ``y_to``, ``nx``, ``ny``, ``stability``: stabilizable, open-loop or
    ignore; ``method``: both, grid, continuation) with the request's impairments."""
    from upsetlab.analysis.variables import canonical
    from upsetlab.bifurcation.envelope import envelope
    from upsetlab.model.inputs import FLIGHT_DIMENSIONS

    name = check_model_name(req.get("model"))
    spec0 = resolve_spec(name, db)
    stuck, params, changes = impairments(req, spec0)
    model, spec, extra = resolve_model(name, db, changes)
    params.update(extra)
    x, y = canonical(_text(req, "x") or "V"), canonical(_text(req, "y") or "gamma")
    xr = (quantity(req, "x_from", FLIGHT_DIMENSIONS.get(x)),
          quantity(req, "x_to", FLIGHT_DIMENSIONS.get(x)))  # fmt: skip
    yr = (quantity(req, "y_from", FLIGHT_DIMENSIONS.get(y)),
          quantity(req, "y_to", FLIGHT_DIMENSIONS.get(y)))  # fmt: skip
    if None in xr or None in yr:
        raise InputError("x_from, x_to, y_from, y_to: give the box of the envelope")
    nx = count(req, "nx", 11, 3, 101)
    ny = count(req, "ny", 9, 3, 101)
    h = quantity(req, "altitude", "length", 0.0)
    from upsetlab.bifurcation.envelope.api import default_motion

    motion = default_motion(model, x, y, tuple(sorted(xr)), tuple(sorted(yr)), stuck,
                            altitude=h, params=params)  # fmt: skip
    env = envelope(
        model,
        x,
        y,
        tuple(sorted(xr)),
        tuple(sorted(yr)),
        motion=motion,
        stuck=stuck,
        params=params,
        grid=(nx, ny),
        method=_text(req, "method") or "both",
        stability=_text(req, "stability") or "stabilizable",
        progress=None if progress is None else (lambda f, s: progress(f, s)),
    )
    out = {"model": name, "envelope": env.to_dict(), "request": dict(req)}
    if req.get("save"):
        out["saved"] = save_result(env, name, spec, req, db=db, tags=("ui", "envelope"))
    return out


# -- control design -----------------------------------------------------------------------------
def run_control(req: Mapping[str, Any], progress: Progress = None, *, db: str | None = None):
    """Design a gain-scheduled regulator (``regulate`` names with the motion's set points,
    ``schedule`` ``V=90:110:5`` (lo:hi:n) or a parameter, ``method`` lqi or ndi) for the
    request's impairments; then its margins (LQI), its schedule report, and optionally a
    closed-loop continuation (``cl_from``, ``cl_to`` in the schedule variable)."""
    import numpy as np

    from upsetlab.analysis.variables import canonical
    from upsetlab.control import (
        Failure,
        closed_loop,
        continue_closed_loop,
        design_regulator,
        regulator_margins,
        schedule_report,
    )
    from upsetlab.model.inputs import check_count, parameter_dimension

    name = check_model_name(req.get("model"))
    spec0 = resolve_spec(name, db)
    stuck, params, changes = impairments(req, spec0)
    model, spec, extra = resolve_model(name, db, changes)
    params.update(extra)
    motion = motion_of(req, spec)
    names = [canonical(s.strip()) for s in _text(req, "regulate_names").split(",") if s.strip()]
    if not names:
        names = [n for n in motion.regulate if not (stuck and n == "beta")]
    missing = [n for n in names if n not in motion.regulate]
    if missing:
        raise InputError(f"regulate_names: {', '.join(missing)} have no set point in the motion "
                         f"(set points: {', '.join(motion.regulate)})")  # fmt: skip
    regulate = {n: motion.regulate[n] for n in names}
    sched = _text(req, "schedule") or "V=90:110:5"
    if "=" not in sched or sched.count(":") != 2:
        raise InputError(f"schedule: {sched!r} is not NAME=LOW:HIGH:N (e.g. V=90:110:5)")
    var, rng = (s.strip() for s in sched.split("=", 1))
    dim = parameter_dimension(var, effector_units(spec))  # flight variables and parameters
    from upsetlab.model.units import parse_quantity

    lo_s, hi_s, n_s = rng.split(":")
    lo = parse_quantity(lo_s, field="schedule low", expected=dim)[0]
    hi = parse_quantity(hi_s, field="schedule high", expected=dim)[0]
    n = check_count(parse_quantity(n_s, field="schedule n", expected="none")[0], "schedule n",
                    low=2, high=200)  # fmt: skip
    method = _text(req, "method") or "lqi"
    failure = Failure(stuck=stuck, params=params)
    if progress:
        progress(0.05, "design")
    reg = design_regulator(model, regulate, (var, np.linspace(lo, hi, int(n))), failure=failure,
                           altitude=motion.altitude, method=method)  # fmt: skip
    out: dict[str, Any] = {"model": name, "regulator": reg.to_dict(), "request": dict(req),
                           "units": effector_units(spec)}  # fmt: skip
    if progress:
        progress(0.4, "margins")
    out["margins"] = regulator_margins(model, reg) if method == "lqi" else []
    cl = closed_loop(model, reg)
    out["schedule_report"] = schedule_report(cl).to_dict()
    a, b = quantity(req, "cl_from", dim), quantity(req, "cl_to", dim)
    if a is not None and b is not None and a != b:
        if progress:
            progress(0.6, "closed-loop continuation")
        br = continue_closed_loop(cl, var, tuple(sorted((a, b))), start=a,
                                  direction=1 if b > a else -1)  # fmt: skip
        out["closed_loop"] = br.to_dict()
    if req.get("save"):
        out["saved"] = save_result(reg, name, spec, req, db=db, tags=("ui", "control"))
    return out


# -- scenarios ----------------------------------------------------------------------------------
def example_scenarios() -> dict[str, str]:
    """The example scenario files shipped with the package (name -> YAML text): the files of
    ``upsetlab/scenario/examples/`` (``examples/scenarios/`` in the sources links to them)."""
    from upsetlab.model.inputs import read_text
    from upsetlab.scenario import EXAMPLES_DIR

    return {p.stem: read_text(p, what="example scenario")
            for p in sorted(EXAMPLES_DIR.glob("*.yaml"))}  # fmt: skip


#: Largest scenario text accepted from a page (a scenario is a few kB).
MAX_SCENARIO_BYTES = 256 * 1024


def parse_scenario(text: str, source: str = "scenario", *, duration: float | None = None):
    """A scenario from YAML or JSON text (as data: tags refused, sizes bounded, strict
    schema); a model given by path is refused (names only). ``duration`` (s) replaces the
    file's ``end.duration``."""
    from upsetlab.model.inputs import load_json, load_yaml
    from upsetlab.scenario.spec import Scenario

    if not isinstance(text, str):
        raise InputError(f"{source}: expected the text of a scenario file")
    if len(text.encode("utf-8", "replace")) > MAX_SCENARIO_BYTES:
        raise InputError(f"{source}: {len(text.encode())} bytes is more than the "
                         f"{MAX_SCENARIO_BYTES} a scenario may have")  # fmt: skip
    data = load_json(text, source=source) if text.lstrip().startswith("{") else load_yaml(
        text, source=source)  # fmt: skip
    if duration is not None:
        if not isinstance(data, dict) or not isinstance(data.get("end", {}), dict):
            raise InputError(f"{source}: expected a mapping with an 'end' mapping")
        if not 0.0 < duration <= 3600.0:
            raise InputError(f"duration: {duration:.6g} s is outside (0, 3600]")
        data = {**data, "end": {**data.get("end", {}), "duration": duration}}
    sc = Scenario.from_dict(data, source=source)
    check_model_name(sc.aircraft.model, field="aircraft.model")
    return sc


def run_scenario_text(req: Mapping[str, Any], progress: Progress = None, *,
                      db: str | None = None):  # fmt: skip
    """Run a scenario given as text (``text``; ``name`` for messages) and return its plain
    data (``ScenarioResult.to_dict()``), the effector limits and units, and the 3D view
    (the self-contained page of :func:`upsetlab.viz.trajectory3d.trajectory_html`)."""
    from upsetlab.scenario.runner import run_scenario

    sc = parse_scenario(req.get("text", ""), source=_text(req, "name") or "scenario",
                        duration=quantity(req, "duration", "time"))  # fmt: skip
    from upsetlab.store import provider

    spec = resolve_spec(sc.aircraft.model, db)
    with provider.using(db):  # the runner finds a stored model through the catalog
        res = run_scenario(sc, progress=None if progress is None else
                           (lambda f: progress(f, "run")))  # fmt: skip
    max_frames = count(req, "max_frames", 600, 2, 5000)
    out = {
        "model": sc.aircraft.model,
        "run": res.to_dict(),
        "limits": {e.name: [e.min, e.max] for e in spec.effectors},
        "units": effector_units(spec),
        "view": res.html(max_frames=max_frames),
        "request": {k: v for k, v in req.items() if k != "text"},
    }
    if req.get("save"):
        out["saved"] = save_result(res, sc.aircraft.model, spec, {"scenario": sc.to_dict()},
                                   db=db, tags=("ui", "scenario"))  # fmt: skip
    return out


# -- job entry points: fn(progress, request, db) for the job runner ---------------------------
def trim_job(progress, req: Mapping[str, Any], db: str | None = None):
    """:func:`run_trim` as a job of :class:`upsetlab.ui.jobs.JobRunner`."""
    return run_trim(req, progress, db=db)


def continuation_job(progress, req: Mapping[str, Any], db: str | None = None):
    """:func:`run_continuation` as a job."""
    return run_continuation(req, progress, db=db)


def envelope_job(progress, req: Mapping[str, Any], db: str | None = None):
    """:func:`run_envelope` as a job."""
    return run_envelope(req, progress, db=db)


def control_job(progress, req: Mapping[str, Any], db: str | None = None):
    """:func:`run_control` as a job."""
    return run_control(req, progress, db=db)


def scenario_job(progress, req: Mapping[str, Any], db: str | None = None):
    """:func:`run_scenario_text` as a job."""
    return run_scenario_text(req, progress, db=db)
