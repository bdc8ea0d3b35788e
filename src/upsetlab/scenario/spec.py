"""Scenario files (``upsetlab.scenario/1``): an aircraft, an initial condition, a timeline.

A scenario is data, validated like the aircraft spec (strict pydantic models, unknown fields
refused, one-line errors naming the field). Quantities are numbers in internal units (ft, s,
rad, ft/s, rad/s) or strings with a unit (``"5deg"``, ``"100kt"``, ``"30 deg/s"``), parsed
without evaluating anything. Example::

    schema: upsetlab.scenario/1
    name: gtm-aileron-stuck
    aircraft: {model: gtm}
    initial:
      trim: {V: 100, altitude: 1000}
    timeline:
      - {at: 2.0, stuck: {aileron: 5deg}}
      - {at: 8.0, command: {elevator: {step: -2deg}}}
    end: {duration: 30, dt: 0.01}
    metrics:
      pass: {max_altitude_loss: 500, max_time_to_recover: 20}

Initial upsets (``initial.upset``) are named sets of state overrides applied to the trim
(see :data:`UPSETS`); ``initial.state`` overrides any state and wins over the preset.
Timeline events: ``stuck`` (at ``current`` or a position), ``effectiveness`` (loss of
effectiveness, 0..1), ``lost`` (effectors producing nothing), ``engine_out``, ``set`` (any model
parameter, e.g. ``damage.vertical_tail``) and ``command`` (pilot inputs on effectors: ``step``,
``ramp``, ``doublet`` or ``value``).

``disturbances`` (optional): ``wind`` (``{kind: steady, speed, direction, down}``,
``{kind: shear, w20, direction, z0}``, ``{kind: microburst, x_c, y_c, radius, z_m, lam |
max_outflow}``, or a list of them, summed) and ``turbulence`` (Dryden: ``severity`` or
``w20`` and ``probability``, ``seed``): inputs of the equations of the run.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import (
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    ValidationError,
    model_validator,
)

from upsetlab.errors import SpecFileError

SCHEMA_NAME = "upsetlab.scenario/1"
DEG = math.pi / 180.0
MAX_DURATION = 3600.0


def _quantity(dim: str):
    def parse(v: Any) -> Any:
        if isinstance(v, bool):
            raise ValueError(f"{v!r} is not a number")
        if isinstance(v, int | float):
            return float(v)
        if isinstance(v, str):
            from upsetlab.model.units import parse_quantity

            value, got = parse_quantity(v, field="value")
            if got is not None and got != dim:
                raise ValueError(
                    f"{v!r} is a {got.replace('_', ' ')}, expected a {dim.replace('_', ' ')}"
                )
            return value
        raise ValueError(f"{v!r} is not a number or a quantity with a unit")

    return BeforeValidator(parse)


Finite = Annotated[float, Field(allow_inf_nan=False)]
Angle = Annotated[Finite, _quantity("angle")]
Speed = Annotated[Finite, _quantity("velocity")]
Length = Annotated[Finite, _quantity("length")]
Rate = Annotated[Finite, _quantity("angular_rate")]
Seconds = Annotated[float, Field(ge=0.0, le=MAX_DURATION, allow_inf_nan=False)]
Name = Annotated[str, Field(pattern=r"^[A-Za-z_][A-Za-z0-9_.]*$", max_length=80)]

#: State dimensions for ``initial.state`` (names of the simulation state and air data).
STATE_DIMENSIONS = {
    "V": "velocity", "u": "velocity", "v": "velocity", "w": "velocity",
    "alpha": "angle", "beta": "angle", "phi": "angle", "theta": "angle", "psi": "angle",
    "p": "angular_rate", "q": "angular_rate", "r": "angular_rate",
    "h": "length", "x_N": "length", "y_E": "length",
}  # fmt: skip

#: Initial upsets: state overrides applied to the trim (angles in rad, rates in rad/s).
UPSETS: dict[str, dict[str, float]] = {
    "nose-high": {"theta": 40.0 * DEG, "phi": 0.0},
    "nose-low": {"theta": -30.0 * DEG, "phi": 0.0},
    "high-bank": {"phi": 60.0 * DEG},
    "stall": {"alpha": 20.0 * DEG, "q": 0.0},
    "spin-entry": {"alpha": 30.0 * DEG, "beta": 10.0 * DEG, "r": 30.0 * DEG},
}


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=False, frozen=True)


class AircraftRef(_Strict):
    """The aircraft: a model name or spec path, parameters, effectors stuck from the start."""

    model: str = Field(min_length=1, max_length=500)
    set: dict[Name, Finite] = Field(default_factory=dict)
    stuck: dict[Name, Angle] = Field(default_factory=dict)


class TrimSpec(_Strict):
    """A steady motion to start from: level, climb (``gamma``), turn (``turn_rate`` or
    ``bank``) or steady sideslip (``sideslip``)."""

    V: Speed = Field(gt=0.0)
    altitude: Length = 0.0
    gamma: Angle = 0.0
    turn_rate: Rate | None = None
    bank: Angle | None = None
    sideslip: Angle | None = None

    @model_validator(mode="after")
    def _one_kind(self) -> TrimSpec:
        kinds = [k for k in ("turn_rate", "bank", "sideslip") if getattr(self, k) is not None]
        if len(kinds) > 1:
            raise ValueError(f"give one of turn_rate, bank, sideslip (got {', '.join(kinds)})")
        return self


def _state_values(v: Any) -> Any:
    if not isinstance(v, dict):
        raise ValueError(f"{v!r} is not a mapping of state names to values")
    out = {}
    for k, x in v.items():
        if k not in STATE_DIMENSIONS:
            raise ValueError(f"{k!r} is not a state (expected {', '.join(STATE_DIMENSIONS)})")
        out[k] = _quantity(STATE_DIMENSIONS[k]).func(x)
        if not math.isfinite(out[k]):
            raise ValueError(f"{k}: {x!r} is not finite")
    return out


class InitialSpec(_Strict):
    """Where the run starts: a trim, an upset preset on it, state and command overrides."""

    trim: TrimSpec | None = None
    upset: Literal["nose-high", "nose-low", "high-bank", "stall", "spin-entry"] | None = None
    state: Annotated[dict[str, float], BeforeValidator(_state_values)] = Field(default_factory=dict)
    controls: dict[Name, Finite | str] = Field(default_factory=dict)

    @model_validator(mode="after")
    def _enough(self) -> InitialSpec:
        if self.trim is None and "V" not in self.state and "u" not in self.state:
            raise ValueError("give a trim, or an airspeed (state.V or state.u/v/w) to start from")
        if self.upset is not None and self.trim is None:
            raise ValueError(f"upset {self.upset!r} is applied to a trim: give initial.trim")
        return self


class Step(_Strict):
    step: Finite | str


class Ramp(_Strict):
    class Body(_Strict):
        to: Finite | str
        duration: Seconds = Field(gt=0.0)

    ramp: Body


class Doublet(_Strict):
    class Body(_Strict):
        amplitude: Finite | str
        width: Seconds = Field(gt=0.0)

    doublet: Body


class Value(_Strict):
    value: Finite | str


Command = Step | Ramp | Doublet | Value


# -- controllers (upsetlab.control) and sensors ----------------------------------------------


def _schedule_values(v: Any) -> Any:
    """``"lo:hi:n"`` (numbers, internal units) or a list of numbers/quantities."""
    if isinstance(v, str):
        parts = v.split(":")
        if len(parts) != 3:
            raise ValueError(f"{v!r} is not lo:hi:n or a list of values")
        try:
            lo, hi, n = float(parts[0]), float(parts[1]), int(parts[2])
        except ValueError:
            raise ValueError(f"{v!r} is not lo:hi:n with numbers lo, hi and a count n") from None
        if not (math.isfinite(lo) and math.isfinite(hi) and 1 <= n <= 200 and lo <= hi):
            raise ValueError(f"{v!r}: expected finite lo <= hi and 1 <= n <= 200")
        return [lo + (hi - lo) * k / max(n - 1, 1) for k in range(n)]
    if isinstance(v, list | tuple):
        from upsetlab.model.units import parse_quantity

        out = []
        for x in v:
            if isinstance(x, bool) or not isinstance(x, int | float | str):
                raise ValueError(f"{x!r} is not a number or a quantity")
            val = float(x) if not isinstance(x, str) else parse_quantity(x, field="value")[0]
            if not math.isfinite(val):
                raise ValueError(f"{x!r} is not finite")
            out.append(val)
        if not 1 <= len(out) <= 200:
            raise ValueError(f"{len(out)} schedule values (expected 1 to 200)")
        return out
    raise ValueError(f"{v!r} is not lo:hi:n or a list of values")


ScheduleValues = Annotated[list[float], BeforeValidator(_schedule_values)]


class ControllerSpec(_Strict):
    """A controller from :mod:`upsetlab.control`: designed in the run, or loaded.

    Designed in the run (at the event's time, for the model with the failures then in force,
    at ``altitude``, default the current one): ``regulate`` (regulated variables and set
    points: a number or a quantity, ``trim`` for the initial trim's value, ``current`` for
    the value at the event), ``schedule`` (one variable: a set point such as ``V`` or a
    parameter such as ``aileron.position``, with ``lo:hi:n`` or a list of values), optional
    ``free`` effectors, ``method``, LQ ``weights`` (overrides of
    ``upsetlab.control.design.DEFAULT_WEIGHTS``), ``altitude`` and ``antiwindup_time``.
    Loaded: ``file`` (a controller saved by ``upsetlab control design --out``) or ``store``
    (the id of a saved controller result). A regulator scheduled on the position of a stuck
    effector is designed from the middle of its schedule (it does not depend on where the
    surface stuck, so a sweep shares one design).
    ``bumpless``: start the integrators so the first command equals the last one (default:
    integrators at zero).
    """

    regulate: dict[Name, Finite | str] | None = None
    schedule: dict[Name, ScheduleValues] | None = None
    free: list[Name] | None = None
    method: Literal["lqi", "ndi"] = "lqi"
    weights: dict[Name, Finite | dict[Name, Finite]] | None = None
    altitude: Length | None = None
    antiwindup_time: float = Field(default=0.3, gt=0.0, le=100.0)
    file: str | None = Field(default=None, min_length=1, max_length=500)
    store: str | None = Field(default=None, min_length=1, max_length=200)
    bumpless: bool = False

    @model_validator(mode="after")
    def _source(self) -> ControllerSpec:
        loaded = [k for k in ("file", "store") if getattr(self, k) is not None]
        if len(loaded) > 1:
            raise ValueError("give one of file, store")
        if loaded and (self.regulate is not None or self.schedule is not None):
            raise ValueError(f"a controller from {loaded[0]} takes no regulate/schedule")
        if self.schedule is not None and len(self.schedule) != 1:
            raise ValueError(f"schedule names exactly one variable (got {len(self.schedule)})")
        if (self.regulate is None) != (self.schedule is None) and not loaded:
            raise ValueError("a designed controller needs both regulate and schedule")
        for k, v in (self.regulate or {}).items():
            if isinstance(v, str) and v not in ("trim", "current"):
                from upsetlab.model.units import parse_quantity

                try:
                    parse_quantity(v, field=k)
                except Exception:  # noqa: BLE001 - reported as the field's error
                    raise ValueError(f"regulate.{k}: {v!r} is not a number, a quantity, "
                                     "'trim' or 'current'") from None  # fmt: skip
        return self

    @property
    def given(self) -> bool:
        """True when the spec says which controller (design data, a file or a store id)."""
        return self.regulate is not None or self.file is not None or self.store is not None


class SensorSpec(_Strict):
    """What the controller measures: the true states plus seeded Gaussian noise (standard
    deviations by state, sampled every ``sample_time`` s and interpolated linearly between
    samples) and a transport ``delay`` (a whole number of steps)."""

    noise: Annotated[dict[str, float], BeforeValidator(_state_values)] = Field(default_factory=dict)
    delay: Seconds = 0.0
    sample_time: float | None = Field(default=None, gt=0.0, le=1.0, allow_inf_nan=False)

    @model_validator(mode="after")
    def _fed_back(self) -> SensorSpec:
        fed = ("phi", "theta", "p", "q", "r", "u", "v", "w")
        for k, v in self.noise.items():
            if k not in fed:
                raise ValueError(f"noise.{k}: the controller measures {', '.join(fed)}")
            if v < 0:
                raise ValueError(f"noise.{k}: {v} is not a standard deviation (>= 0)")
        return self


class Event(_Strict):
    """One timeline event at time ``at`` (s): exactly one action."""

    at: Seconds
    stuck: dict[Name, Angle | Literal["current"]] | None = None
    effectiveness: dict[Name, Annotated[float, Field(ge=0.0, le=1.0)]] | None = None
    lost: list[Name] | None = None
    engine_out: list[Name] | None = None
    set: dict[Name, Finite] | None = None
    command: dict[Name, Command] | None = None
    engage: ControllerSpec | None = None
    reconfigure: ControllerSpec | None = None
    disengage: dict[str, Any] | None = None

    @model_validator(mode="after")
    def _empty_disengage(self) -> Event:
        if self.disengage:
            raise ValueError("disengage takes no fields (write disengage: {})")
        return self

    @model_validator(mode="after")
    def _one_action(self) -> Event:
        acts = [k for k in ACTIONS if getattr(self, k) is not None]
        if len(acts) != 1:
            got = ", ".join(acts) or "none"
            raise ValueError(f"an event has exactly one of {', '.join(ACTIONS)} (got {got})")
        return self

    @property
    def action(self) -> str:
        return next(k for k in ACTIONS if getattr(self, k) is not None)


ACTIONS = (
    "stuck",
    "effectiveness",
    "lost",
    "engine_out",
    "set",
    "command",
    "engage",
    "reconfigure",
    "disengage",
)
#: Actions that change the aircraft's parameters (the runner starts a segment at each).
FAILURE_ACTIONS = ("stuck", "effectiveness", "lost", "engine_out", "set")
#: Actions that switch the controller (a segment starts at each).
CONTROL_ACTIONS = ("engage", "reconfigure", "disengage")


class EndSpec(_Strict):
    """How long, with which step, and whether ground contact ends the run."""

    duration: Seconds = Field(gt=0.0)
    dt: float = Field(default=0.01, gt=0.0, le=1.0, allow_inf_nan=False)
    stop_at_ground: bool = True

    @model_validator(mode="after")
    def _steps(self) -> EndSpec:
        n = self.duration / self.dt
        if n > 2_000_000:
            raise ValueError(f"duration/dt = {n:.3g} steps is more than 2e6 (use a larger dt)")
        if abs(n - round(n)) > 1e-6 * max(1.0, n):
            raise ValueError(
                f"duration {self.duration} is not a whole number of steps dt = {self.dt}"
            )
        return self


class RecoverySpec(_Strict):
    bank: Angle = 10.0 * DEG
    rate: Rate = 5.0 * DEG
    gamma_min: Angle = -5.0 * DEG
    alpha_max: Angle | None = None
    hold: float = Field(default=2.0, gt=0.0, le=MAX_DURATION)


class PassSpec(_Strict):
    max_altitude_loss: Length | None = None
    max_time_to_recover: float | None = Field(default=None, gt=0.0)
    max_alpha: Angle | None = None
    max_beta: Angle | None = None
    n_z_range: tuple[Finite, Finite] | None = None
    no_ground_contact: bool = True

    @model_validator(mode="after")
    def _nz_interval(self) -> PassSpec:
        if self.n_z_range is not None and not self.n_z_range[0] < self.n_z_range[1]:
            lo, hi = self.n_z_range
            raise ValueError(f"n_z_range: [{lo}, {hi}] is empty (expected low < high)")
        return self


class MetricsSpec(_Strict):
    """When the upset starts (default: the first failure event, else 0) and the criteria."""

    t_start: Seconds | None = None
    recovery: RecoverySpec = Field(default_factory=RecoverySpec)
    pass_: PassSpec | None = Field(default=None, alias="pass")

    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)


class SteadyWindSpec(_Strict):
    """A uniform steady wind from ``direction`` (rad from north; where it blows from)."""

    kind: Literal["steady"]
    speed: Speed = Field(ge=0.0)
    direction: Angle = 0.0
    down: Speed = 0.0


class ShearSpec(_Strict):
    """The MIL-F-8785C logarithmic wind-shear profile (``W20`` at 20 ft, from ``direction``)."""

    kind: Literal["shear"]
    w20: Speed = Field(ge=0.0)
    direction: Angle = 0.0
    z0: Length = Field(default=0.15, gt=0.0)


class MicroburstSpec(_Strict):
    """An Oseguera-Bowles microburst centred at ``(x_c, y_c)``; strength ``lam`` (1/s) or the
    peak horizontal wind ``max_outflow``."""

    kind: Literal["microburst"]
    x_c: Length = 0.0
    y_c: Length = 0.0
    radius: Length = Field(default=2000.0, gt=0.0)
    z_m: Length = Field(default=100.0, gt=0.0)
    lam: Finite | None = None
    max_outflow: Speed | None = None

    @model_validator(mode="after")
    def _strength(self) -> MicroburstSpec:
        if (self.lam is None) == (self.max_outflow is None):
            raise ValueError("give one of lam (1/s) or max_outflow (ft/s)")
        return self


def _wind_list(v: Any) -> Any:
    return [v] if isinstance(v, dict) else v


WindSpec = Annotated[SteadyWindSpec | ShearSpec | MicroburstSpec, Field(discriminator="kind")]


class TurbulenceSpec(_Strict):
    """Dryden turbulence (MIL-F-8785C): a severity or ``w20`` and ``probability``; the filters
    of ``airspeed`` and ``altitude`` (default: the initial condition's), ``seed`` (default:
    the scenario's)."""

    model: Literal["dryden"] = "dryden"
    severity: Literal["light", "moderate", "severe"] | None = "moderate"
    w20: Speed | None = Field(default=None, ge=0.0)
    probability: float | None = Field(default=None, gt=0.0, lt=1.0)
    airspeed: Speed | None = Field(default=None, gt=0.0)
    altitude: Length | None = Field(default=None, ge=0.0)
    seed: int | None = Field(default=None, ge=0, lt=2**63)

    @model_validator(mode="after")
    def _intensity(self) -> TurbulenceSpec:
        if self.severity is None and (self.w20 is None or self.probability is None):
            raise ValueError("give severity, or both w20 and probability")
        return self


class DisturbancesSpec(_Strict):
    """Mean wind (one field or a list, summed) and turbulence: inputs of the equations."""

    wind: Annotated[list[WindSpec], BeforeValidator(_wind_list)] = Field(
        default_factory=list, max_length=20
    )
    turbulence: TurbulenceSpec | None = None


class Scenario(_Strict):
    """A whole scenario (see the module docstring)."""

    schema_: Literal["upsetlab.scenario/1"] = Field(default=SCHEMA_NAME, alias="schema")
    name: str = Field(default="scenario", max_length=200)
    description: str = Field(default="", max_length=10_000)
    aircraft: AircraftRef
    initial: InitialSpec
    timeline: list[Event] = Field(default_factory=list, max_length=10_000)
    end: EndSpec
    disturbances: DisturbancesSpec | None = None
    metrics: MetricsSpec = Field(default_factory=MetricsSpec)
    seed: int = Field(default=0, ge=0, lt=2**63)
    controller: ControllerSpec | None = None
    sensors: SensorSpec | None = None

    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)

    @model_validator(mode="after")
    def _times(self) -> Scenario:
        dt = self.end.dt
        for i, ev in enumerate(self.timeline):
            if ev.at >= self.end.duration:
                raise ValueError(f"timeline.{i}.at: {ev.at} s is not before the end "
                                 f"({self.end.duration} s)")  # fmt: skip
            k = ev.at / dt
            if abs(k - round(k)) > 1e-6:
                raise ValueError(f"timeline.{i}.at: {ev.at} s is not a multiple of end.dt = {dt} s")
        self._check_control_events()
        if self.sensors is not None:
            k = self.sensors.delay / dt
            if abs(k - round(k)) > 1e-6:
                raise ValueError(f"sensors.delay: {self.sensors.delay} s is not a multiple of "
                                 f"end.dt = {dt} s")  # fmt: skip
        return self

    def _check_control_events(self) -> None:
        """Engage/reconfigure/disengage in a sensible order, each with a controller."""
        engaged = False
        for ev in sorted(self.timeline, key=lambda e: e.at):
            where = f"timeline event at {ev.at} s"
            if ev.engage is not None:
                if engaged:
                    raise ValueError(f"{where}: engage while a controller is engaged "
                                     "(use reconfigure, or disengage first)")  # fmt: skip
                if not ev.engage.given and self.controller is None:
                    raise ValueError(f"{where}: engage names no controller and the scenario "
                                     "has no top-level controller")  # fmt: skip
                engaged = True
            elif ev.reconfigure is not None or ev.disengage is not None:
                if not engaged:
                    raise ValueError(f"{where}: {ev.action} without an engaged controller "
                                     "(expected an engage event before it)")  # fmt: skip
                engaged = ev.disengage is None

    def to_dict(self) -> dict[str, Any]:
        """Plain data (as in a file)."""
        return self.model_dump(mode="json", by_alias=True, exclude_none=True)

    @classmethod
    def from_dict(cls, data: Any, *, source: str = "scenario") -> Scenario:
        """Validate plain data; errors are one line naming the field."""
        if not isinstance(data, dict):
            raise SpecFileError(f"{source}: expected a mapping at the top level, got "
                                f"{type(data).__name__}")  # fmt: skip
        if data.get("schema", SCHEMA_NAME) != SCHEMA_NAME:
            raise SpecFileError(f"{source}: schema {data.get('schema')!r} is not {SCHEMA_NAME!r}")
        try:
            return cls.model_validate(data)
        except ValidationError as exc:
            from upsetlab.model.spec import format_validation_error

            raise SpecFileError(f"{source}: {format_validation_error(exc)}") from None

    @classmethod
    def load(cls, path: str | Path) -> Scenario:
        """Read a scenario file (YAML or JSON; data only, no tags that build objects)."""
        p = Path(path)
        data = _read(p)
        sc = cls.from_dict(data, source=str(p))
        model = sc.aircraft.model
        if ("/" in model or model.endswith((".yaml", ".yml", ".json"))) and not Path(
            model
        ).is_absolute():
            sc = sc.model_copy(update={"aircraft": sc.aircraft.model_copy(
                update={"model": str((p.parent / model).resolve())})})  # fmt: skip
        return _resolve_controller_files(sc, p.parent)


def _resolve_controller_files(sc: Scenario, base: Path) -> Scenario:
    """Controller ``file:`` paths made absolute (relative to the scenario file)."""
    specs = [sc.controller] + [e.engage or e.reconfigure for e in sc.timeline]
    if not any(c is not None and c.file and not Path(c.file).is_absolute() for c in specs):
        return sc
    data = sc.to_dict()

    def fix(d: Any) -> None:
        if (
            isinstance(d, dict)
            and isinstance(d.get("file"), str)
            and not Path(d["file"]).is_absolute()
        ):
            d["file"] = str((base / d["file"]).resolve())

    fix(data.get("controller"))
    for ev in data.get("timeline", []):
        fix(ev.get("engage"))
        fix(ev.get("reconfigure"))
    return Scenario.from_dict(data, source="scenario")


def _read(path: Path) -> Any:
    """The data of a scenario file, read by the hardened reader of :mod:`upsetlab.model.inputs`
    (regular file, at most 10 MB, UTF-8, safe YAML without alias bombs, deep nesting or
    duplicate keys; syntax errors with line and column)."""
    from upsetlab.model.inputs import load_yaml, read_text

    text = read_text(path, what="scenario file", max_bytes=10_000_000)
    return load_yaml(text, source=f"scenario file {str(path)!r}")


__all__ = [
    "ACTIONS",
    "CONTROL_ACTIONS",
    "FAILURE_ACTIONS",
    "SCHEMA_NAME",
    "STATE_DIMENSIONS",
    "UPSETS",
    "ControllerSpec",
    "Event",
    "Scenario",
    "SensorSpec",
]
