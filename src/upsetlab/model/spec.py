"""The aircraft specification: validated data, a human-readable file.

An :class:`AircraftSpec` says what an aircraft is: identity, mass and inertia, geometry,
control effectors and their state (nominal, stuck, degraded), engines, aerodynamics,
atmosphere and gravity. It is pure data: nothing in a spec file is ever evaluated as code.

Files are YAML (a superset of JSON) with the schema name ``upsetlab.aircraft/1``. A file may
declare SI units and angles in degrees (``units: {system: SI, angles: deg}``); values are
converted to the internal units (ft, slug, lbf, s, rad) on load, and :meth:`AircraftSpec.save`
writes the internal units, so a saved file loads back to an identical spec.

Conventions: body axes x forward, y right wing, z down; positions are body-axis coordinates
from any fixed origin of the aircraft (the same origin for cg, moment reference and engines);
products of inertia are ``Ixz = integral(x z dm)`` so that the inertia tensor is
``[[Ixx, -Ixy, -Ixz], [-Ixy, Iyy, -Iyz], [-Ixz, -Iyz, Izz]]``.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from upsetlab.errors import ModelDefinitionError, SpecFileError
from upsetlab.model.aero import COMPONENT_KINDS, Component, TableComponent
from upsetlab.model.units import factor

SCHEMA_NAME = "upsetlab.aircraft/1"

FiniteFloat = Annotated[float, Field(allow_inf_nan=False)]
Positive = Annotated[float, Field(gt=0, allow_inf_nan=False)]
NonNegative = Annotated[float, Field(ge=0, allow_inf_nan=False)]
Vec3 = Annotated[list[FiniteFloat], Field(min_length=3, max_length=3)]
Identifier = Annotated[str, Field(pattern=r"^[A-Za-z][A-Za-z0-9_]{0,39}$")]

#: Aerodynamic inputs every model provides (effector names are inputs too).
FLIGHT_INPUTS: dict[str, str] = {
    "alpha": "angle",
    "beta": "angle",
    "p_hat": "none",
    "q_hat": "none",
    "r_hat": "none",
    "mach": "none",
    "altitude": "length",
    "airspeed": "velocity",
}

COEFFICIENTS: dict[str, tuple[str, ...]] = {
    "body": ("CX", "CY", "CZ", "Cl", "Cm", "Cn"),
    "stability": ("CD", "CY", "CL", "Cl", "Cm", "Cn"),
    "wind": ("CD", "CC", "CL", "Cl", "Cm", "Cn"),
}

RESERVED_NAMES = set(FLIGHT_INPUTS) | {
    "V",
    "gamma",
    "phi",
    "theta",
    "psi",
    "p",
    "q",
    "r",
    "u",
    "v",
    "w",
    "h",
    "x_N",
    "y_E",
    "latitude",
    "longitude",
    "thrust_total",
    "mass",
    "g",
}


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True)


class Units(_Strict):
    """Units the numbers of the file are written in."""

    system: Literal["US", "SI"] = "US"
    angles: Literal["rad", "deg"] = "rad"


class Inertia(_Strict):
    """Inertia tensor about the centre of gravity, body axes (slug ft^2)."""

    Ixx: Positive
    Iyy: Positive
    Izz: Positive
    Ixy: FiniteFloat = 0.0
    Ixz: FiniteFloat = 0.0
    Iyz: FiniteFloat = 0.0

    def tensor(self) -> np.ndarray:
        return np.array(
            [
                [self.Ixx, -self.Ixy, -self.Ixz],
                [-self.Ixy, self.Iyy, -self.Iyz],
                [-self.Ixz, -self.Iyz, self.Izz],
            ]
        )

    @model_validator(mode="after")
    def _physical(self) -> Inertia:
        eig = np.linalg.eigvalsh(self.tensor())
        shown = eig.round(6).tolist()
        if eig[0] <= 0:
            raise ValueError(
                f"inertia: tensor is not positive definite (principal moments {shown}); "
                "check the signs of the products of inertia"
            )
        a, b, c = eig
        if a + b < c * (1 - 1e-9):
            raise ValueError(
                f"inertia: principal moments {shown} violate the triangle inequality "
                f"({a:.6g} + {b:.6g} < {c:.6g}); no rigid body has them"
            )
        return self


class MassProperties(_Strict):
    """Mass (slug), inertia about the cg, and cg position (ft, body axes)."""

    mass: Positive
    inertia: Inertia
    cg: Vec3 = Field(default_factory=lambda: [0.0, 0.0, 0.0])


class Geometry(_Strict):
    """Reference geometry and the aerodynamic moment reference point."""

    S: Positive = Field(description="reference wing area, ft^2")
    b: Positive = Field(description="reference span, ft")
    cbar: Positive = Field(description="mean aerodynamic chord, ft")
    moment_reference: Vec3 = Field(default_factory=lambda: [0.0, 0.0, 0.0])
    mac_leading_edge_x: FiniteFloat | None = Field(
        default=None,
        description="x of the leading edge of the MAC (for cg given as a fraction of cbar)",
    )


class Nominal(_Strict):
    mode: Literal["nominal"] = "nominal"


class Stuck(_Strict):
    mode: Literal["stuck"] = "stuck"
    position: FiniteFloat


class Degraded(_Strict):
    mode: Literal["degraded"] = "degraded"
    effectiveness: Annotated[float, Field(ge=0.0, le=1.0, allow_inf_nan=False)]


EffectorState = Annotated[Nominal | Stuck | Degraded, Field(discriminator="mode")]


class Effector(_Strict):
    """A control effector: a surface (angle), a throttle (none) or a direct thrust (force).

    ``state`` says whether it works (``nominal``), is stuck at a position, or produces only a
    fraction of its effect (``degraded``: the aerodynamics see ``effectiveness * deflection``).
    """

    name: Identifier
    unit: Literal["angle", "none", "force"] = "angle"
    min: FiniteFloat
    max: FiniteFloat
    rate_limit: Positive | None = None
    time_constant: Positive | None = Field(
        default=None, description="first-order actuator lag in simulation, s"
    )
    natural_frequency: Positive | None = Field(
        default=None,
        description="second-order actuator natural frequency in simulation, rad/s (a "
        "frequency: not converted by units.angles)",
    )
    damping: Positive | None = Field(
        default=None, description="second-order actuator damping ratio (with natural_frequency)"
    )
    sign_convention: str = ""
    state: EffectorState = Field(default_factory=Nominal)

    @model_validator(mode="after")
    def _limits(self) -> Effector:
        if not self.min < self.max:
            raise ValueError(f"limits [{self.min}, {self.max}] are empty (expected min < max)")
        if self.natural_frequency is not None and self.time_constant is not None:
            raise ValueError(
                f"natural_frequency: {self.natural_frequency} is given with time_constant "
                f"{self.time_constant}: an actuator is first order (time_constant) or second "
                "order (natural_frequency and damping), not both"
            )
        if self.natural_frequency is not None and self.damping is None:
            raise ValueError(
                f"damping: missing for the second-order actuator (natural_frequency "
                f"{self.natural_frequency} rad/s): give the damping ratio, e.g. 0.7"
            )
        if self.damping is not None and self.natural_frequency is None:
            raise ValueError(
                f"damping: {self.damping} is given without natural_frequency (expected both, "
                "for a second-order actuator, or neither)"
            )
        if (
            self.rate_limit is not None
            and self.time_constant is None
            and (self.natural_frequency is None)
        ):
            raise ValueError(
                f"rate_limit: {self.rate_limit} is given without time_constant or "
                "natural_frequency: the rate limit acts on the actuator state, which exists "
                "only with actuator dynamics (give time_constant in s, or natural_frequency in "
                "rad/s with damping, or drop rate_limit)"
            )
        if isinstance(self.state, Stuck) and not self.min <= self.state.position <= self.max:
            raise ValueError(
                f"state.position: stuck at {self.state.position} outside the limits "
                f"[{self.min}, {self.max}]"
            )
        return self


class DirectThrust(_Strict):
    """Thrust commanded directly: ``thrust = fraction * control`` (control in lbf)."""

    kind: Literal["direct"] = "direct"
    control: Identifier
    fraction: Annotated[float, Field(gt=0, le=1, allow_inf_nan=False)] = 1.0


class FirstOrderLag(_Strict):
    kind: Literal["first-order"] = "first-order"
    time_constant: Positive


class StevensLewisLag(_Strict):
    """The F-16 power-level dynamics of Stevens & Lewis (afterburner logic, variable rate)."""

    kind: Literal["stevens-lewis"] = "stevens-lewis"


class TableThrust(_Strict):
    """Throttle -> power -> thrust(power, altitude, Mach) by tables.

    ``power_map`` is piecewise linear ``throttle -> power``; ``thrust`` is a 3-D table with
    axes (power, altitude, mach), interpolated linearly and clamped at its edges
    (``extrapolation: clamp``, the default) or continued linearly beyond them (``linear``, as
    the Stevens & Lewis Fortran does in altitude and Mach). With a ``lag``, power
    follows the commanded power dynamically in simulation; steady analyses take it at its
    commanded value.
    """

    kind: Literal["table"] = "table"
    control: Identifier
    power_map: Annotated[list[list[FiniteFloat]], Field(min_length=2, max_length=2)] | None = None
    power: Annotated[list[FiniteFloat], Field(min_length=2)]
    altitude: Annotated[list[FiniteFloat], Field(min_length=2)]
    mach: Annotated[list[FiniteFloat], Field(min_length=2)]
    thrust: Any
    lag: Annotated[FirstOrderLag | StevensLewisLag, Field(discriminator="kind")] | None = None
    extrapolation: Literal["clamp", "linear"] = "clamp"

    @model_validator(mode="after")
    def _check(self) -> TableThrust:
        for name in ("power", "altitude", "mach"):
            b = getattr(self, name)
            if any(y <= x for x, y in zip(b, b[1:], strict=False)):
                raise ValueError(f"{name}: breakpoints {b} are not strictly increasing")
        if self.power_map is not None:
            t, pw = self.power_map
            if len(t) != len(pw) or len(t) < 2:
                raise ValueError(
                    "power_map: expected [[throttle...], [power...]] of equal length >= 2"
                )
            if any(y <= x for x, y in zip(t, t[1:], strict=False)):
                raise ValueError(f"power_map: throttle breakpoints {t} are not strictly increasing")
        TableComponent(
            inputs=["power", "altitude", "mach"],
            breakpoints=[self.power, self.altitude, self.mach],
            values=self.thrust,
            extrapolation=self.extrapolation,
        )
        return self

    def thrust_table(self) -> TableComponent:
        return TableComponent(
            name="thrust",
            inputs=["power", "altitude", "mach"],
            breakpoints=[self.power, self.altitude, self.mach],
            values=self.thrust,
            extrapolation=self.extrapolation,
        )


class Engine(_Strict):
    """An engine: position, thrust-line orientation, thrust model, angular momentum.

    ``orientation`` is [roll, pitch, yaw] of the thrust line relative to body axes (thrust acts
    along ``[cos(pitch) cos(yaw), cos(pitch) sin(yaw), -sin(pitch)]``); ``angular_momentum`` is
    that of the rotor about the thrust line (slug ft^2/s). ``state: out`` removes its thrust.
    """

    name: Identifier
    position: Vec3 = Field(default_factory=lambda: [0.0, 0.0, 0.0])
    orientation: Vec3 = Field(default_factory=lambda: [0.0, 0.0, 0.0])
    thrust: Annotated[DirectThrust | TableThrust, Field(discriminator="kind")]
    angular_momentum: FiniteFloat = 0.0
    time_constant: Positive | None = Field(
        default=None, description="first-order thrust lag of a direct-thrust engine, s"
    )
    state: Literal["nominal", "out"] = "nominal"


class Aerodynamics(_Strict):
    """Six coefficients, each a sum of components.

    ``axes`` names the force coefficients: ``body`` (CX, CY, CZ), ``stability`` (CD, CY, CL)
    or ``wind`` (CD, CC, CL); moments (Cl, Cm, Cn) are about the moment reference point in
    ``moment_axes``. ``min_airspeed`` bounds the airspeed below which the non-dimensional rates
    ``p_hat = p b / (2 V)`` are computed with ``V = min_airspeed`` (V -> 0 at a drop start).
    """

    axes: Literal["body", "stability", "wind"] = "body"
    moment_axes: Literal["body", "stability"] = "body"
    coefficients: dict[str, list[Component]] = Field(default_factory=dict)
    min_airspeed: Positive = 1.0

    @model_validator(mode="after")
    def _names(self) -> Aerodynamics:
        allowed = COEFFICIENTS[self.axes]
        for name in self.coefficients:
            if name not in allowed:
                raise ValueError(
                    f"coefficients.{name}: unknown coefficient for axes={self.axes!r} "
                    f"(expected one of {', '.join(allowed)})"
                )
        return self


DamageName = Annotated[str, Field(pattern=r"^[a-z][a-z0-9_]{0,39}$")]
DamageFraction = Annotated[float, Field(ge=0.0, le=1.0, allow_inf_nan=False)]


class DamageCase(_Strict):
    """A structural damage case: aerodynamic increments scaled by a damage fraction.

    The total of coefficient ``C`` is ``base + sum_k fraction_k * (sum of case k's components
    of C)``: ``fraction`` 0 is the intact aircraft, 1 the fully damaged one (e.g. the DesignSim
    ``dC6_damage`` increment of "vertical tail off"). The fraction of each case is the parameter
    ``damage.<name>`` of the compiled systems (nominal value: ``fraction``), so analyses vary it
    without rebuilding the model. Coefficient names and axes are those of ``aerodynamics``.
    """

    name: DamageName
    description: str = ""
    fraction: DamageFraction = 0.0
    coefficients: dict[str, list[Component]] = Field(default_factory=dict)


class ConstantGravity(_Strict):
    model: Literal["constant"] = "constant"
    g: Positive = 32.174


class EquatorialGravity(_Strict):
    """Effective gravity at the equator of a rotating Earth with J2.

    ``g(h) = mu/r^2 (1 + 1.5 J2 (R/r)^2) - omega^2 r`` with ``r = R + h``: the radial gravity of
    an oblate Earth at zero latitude less the centrifugal term, which is what a flat-Earth model
    needs to follow a body co-rotating with the Earth (NESC check cases 1-3).
    """

    model: Literal["equatorial-j2"] = "equatorial-j2"
    mu: Positive = 1.4076441757205108e16  # ft^3/s^2 (WGS-84 3.986004418e14 m^3/s^2)
    radius: Positive = 20925646.325459316  # ft (WGS-84 6378137 m)
    j2: FiniteFloat = 1.082626684e-3
    omega: NonNegative = 7.292115e-5  # rad/s


class J2Gravity(_Strict):
    """J2 gravitation of the WGS-84 Earth at the aircraft's position, less the centrifugal term.

    Only with ``earth: {model: wgs84}`` (it needs the position on the ellipsoid); see
    :mod:`upsetlab.model.earth`. The NESC check cases' gravity (their ``localGravity`` is this
    gravitation's magnitude).
    """

    model: Literal["j2"] = "j2"
    mu: Positive = 1.4076441757205108e16  # ft^3/s^2 (WGS-84 3.986004418e14 m^3/s^2)
    j2: FiniteFloat = 1.082626684e-3


class WGS84Earth(_Strict):
    """The rotating ellipsoidal Earth (WGS-84): geodetic navigation states (see
    :mod:`upsetlab.model.earth`).

    The simulation states ``x_N, y_E`` become ``latitude, longitude`` (geodetic, rad); ``h`` is
    the height above the ellipsoid. ``latitude`` here is the latitude of the steady-motion
    system (which has no navigation states); gravity is ``j2`` or ``constant`` (along the local
    geodetic down).
    """

    model: Literal["wgs84"] = "wgs84"
    a: Positive = 20925646.325459316  # ft, semi-major axis (6378137 m)
    f: Annotated[float, Field(ge=0.0, lt=0.1, allow_inf_nan=False)] = 1.0 / 298.257223563
    omega: NonNegative = 7.292115e-5  # rad/s
    latitude: Annotated[float, Field(ge=-math.pi / 2, le=math.pi / 2, allow_inf_nan=False)] = 0.0


class Atmosphere(_Strict):
    """``us1976``: US Standard Atmosphere 1976 (0-47 km); ``stevens-lewis``: the book's model."""

    model: Literal["us1976", "stevens-lewis"] = "us1976"


class EarthRotation(_Strict):
    """Rotation of the Earth under a flat-Earth NED frame at a fixed latitude.

    With it, the NED frame turns at ``rate`` about the Earth's axis: body rates ``p, q, r``
    stay inertial, Euler angles and the aerodynamic rates are relative to the (rotating) air
    mass, and the translational equations carry the Coriolis term. Without it (the default)
    the NED frame is inertial, the usual flight-dynamics approximation.
    """

    rate: NonNegative = 7.292115e-5  # rad/s
    latitude: Annotated[float, Field(ge=-math.pi / 2, le=math.pi / 2, allow_inf_nan=False)] = 0.0


class AircraftSpec(_Strict):
    """A complete, validated aircraft definition (see the module docstring)."""

    schema_: Literal["upsetlab.aircraft/1"] = Field(default=SCHEMA_NAME, alias="schema")
    name: Identifier
    description: str = ""
    provenance: str = ""
    units: Units = Field(default_factory=Units)
    mass: MassProperties
    geometry: Geometry
    effectors: list[Effector] = Field(default_factory=list)
    engines: list[Engine] = Field(default_factory=list)
    aerodynamics: Aerodynamics = Field(default_factory=Aerodynamics)
    gravity: Annotated[
        ConstantGravity | EquatorialGravity | J2Gravity, Field(discriminator="model")
    ] = Field(default_factory=ConstantGravity)
    atmosphere: Atmosphere = Field(default_factory=Atmosphere)
    earth_rotation: EarthRotation | None = None
    earth: WGS84Earth | None = None  # None: the flat Earth
    damage: list[DamageCase] = Field(default_factory=list)

    model_config = ConfigDict(extra="forbid", strict=True, populate_by_name=True)

    # -- validation ---------------------------------------------------------------------------
    @field_validator("effectors")
    @classmethod
    def _unique_effectors(cls, v: list[Effector]) -> list[Effector]:
        names = [e.name for e in v]
        for i, n in enumerate(names):
            if n in names[:i]:
                raise ValueError(f"effectors[{i}].name: {n!r} is used twice")
            if n in RESERVED_NAMES:
                raise ValueError(
                    f"effectors[{i}].name: {n!r} is reserved for a flight variable (choose another)"
                )
        return v

    @model_validator(mode="after")
    def _consistency(self) -> AircraftSpec:
        eff = {e.name: e for e in self.effectors}
        seen = set()
        for i, eng in enumerate(self.engines):
            if eng.name in seen:
                raise ValueError(f"engines[{i}].name: {eng.name!r} is used twice")
            seen.add(eng.name)
            c = eng.thrust.control
            if c not in eff:
                raise ValueError(
                    f"engines[{i}].thrust.control: {c!r} is not an effector "
                    f"(effectors: {', '.join(eff) or 'none'})"
                )
            want = "force" if isinstance(eng.thrust, DirectThrust) else "none"
            if eff[c].unit != want:
                raise ValueError(
                    f"engines[{i}].thrust.control: effector {c!r} has unit {eff[c].unit!r}, "
                    f"a {eng.thrust.kind} thrust model needs unit {want!r}"
                )
        if self.earth is not None and self.earth_rotation is not None:
            raise ValueError(
                "earth_rotation: not used with earth: wgs84 (the ellipsoid turns at earth.omega)"
            )
        if self.earth is not None and isinstance(self.gravity, EquatorialGravity):
            raise ValueError(
                "gravity.model: 'equatorial-j2' is a flat-Earth approximation; with earth: wgs84 "
                "use 'j2' or 'constant'"
            )
        if self.earth is None and isinstance(self.gravity, J2Gravity):
            raise ValueError("gravity.model: 'j2' needs earth: {model: wgs84} (a position)")
        known = set(FLIGHT_INPUTS) | set(eff)
        groups = [("aerodynamics.coefficients", self.aerodynamics.coefficients)]
        allowed = COEFFICIENTS[self.aerodynamics.axes]
        names: list[str] = []
        for i, case in enumerate(self.damage):
            where = f"damage[{i}]"
            if case.name in names:
                raise ValueError(f"{where}.name: {case.name!r} is used twice")
            names.append(case.name)
            for coef in case.coefficients:
                if coef not in allowed:
                    raise ValueError(
                        f"{where}.coefficients.{coef}: unknown coefficient for "
                        f"aerodynamics.axes={self.aerodynamics.axes!r} "
                        f"(expected one of {', '.join(allowed)})"
                    )
            groups.append((f"{where}.coefficients", case.coefficients))
        for prefix, coefficients in groups:
            for coef, comps in coefficients.items():
                for j, comp in enumerate(comps):
                    bad = sorted(comp.input_names() - known)
                    if bad:
                        raise ValueError(
                            f"{prefix}.{coef}[{j}]: unknown input {bad[0]!r} "
                            f"(expected a flight input {sorted(FLIGHT_INPUTS)} or an effector "
                            f"{sorted(eff)})"
                        )
        return self

    # -- derived ------------------------------------------------------------------------------
    def effector(self, name: str) -> Effector:
        for e in self.effectors:
            if e.name == name:
                return e
        raise ModelDefinitionError(
            f"effector {name!r} is not in model {self.name!r} "
            f"(effectors: {', '.join(e.name for e in self.effectors)})"
        )

    def input_dimensions(self) -> dict[str, str]:
        """Dimension of every aerodynamic input (flight inputs and effectors)."""
        dims = dict(FLIGHT_INPUTS)
        dims.update({e.name: e.unit for e in self.effectors})
        return dims

    def xcg_fraction(self) -> float | None:
        """cg position as a fraction of cbar aft of the MAC leading edge (None if undefined)."""
        le = self.geometry.mac_leading_edge_x
        if le is None:
            return None
        return (le - self.mass.cg[0]) / self.geometry.cbar

    def with_xcg_fraction(self, fraction: float) -> AircraftSpec:
        """Copy with the cg moved to ``fraction`` of cbar aft of the MAC leading edge."""
        le = self.geometry.mac_leading_edge_x
        if le is None:
            raise ModelDefinitionError(
                f"xcg: model {self.name!r} has no geometry.mac_leading_edge_x, so a cg given as a "
                "fraction of cbar cannot be placed (give mass.cg instead)"
            )
        cg = list(self.mass.cg)
        cg[0] = le - fraction * self.geometry.cbar
        return self.model_copy(update={"mass": self.mass.model_copy(update={"cg": cg})})

    def with_effector_state(self, name: str, state: Nominal | Stuck | Degraded) -> AircraftSpec:
        """Copy with one effector's state replaced (validated)."""
        self.effector(name)
        effs = []
        for e in self.effectors:
            if e.name == name:
                try:
                    e = Effector.model_validate({**e.model_dump(), "state": state.model_dump()})
                except ValidationError as exc:
                    raise ModelDefinitionError(
                        f"effector {name!r}: {format_validation_error(exc)}"
                    ) from None
            effs.append(e)
        return self.model_copy(update={"effectors": effs})

    def damage_case(self, name: str) -> DamageCase:
        """The damage case ``name`` (``-`` accepted for ``_``).

        Raises
        ------
        ModelDefinitionError
            When the model has no such case (the message lists its cases).
        """
        key = name.replace("-", "_")
        for case in self.damage:
            if case.name == key:
                return case
        known = ", ".join(c.name for c in self.damage) or "none"
        raise ModelDefinitionError(
            f"damage: {name!r} is not a damage case of model {self.name!r} (cases: {known})"
        )

    def with_damage(self, name: str, fraction: float) -> AircraftSpec:
        """Copy with the default fraction of damage case ``name`` set (0 intact .. 1 damaged)."""
        case = self.damage_case(name)
        f = float(fraction)
        if not (math.isfinite(f) and 0.0 <= f <= 1.0):
            raise ModelDefinitionError(
                f"damage.{case.name}: fraction {fraction!r} is outside [0, 1] "
                "(0 = intact, 1 = fully damaged)"
            )
        cases = [c.model_copy(update={"fraction": f}) if c is case else c for c in self.damage]
        return self.model_copy(update={"damage": cases})

    # -- files --------------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        """Plain data in internal units (what :meth:`save` writes)."""
        data = self.model_dump(mode="json", by_alias=True, exclude_none=True)
        if not data.get("damage"):
            data.pop("damage", None)  # files without damage stay as they were
        return data

    def to_yaml(self, header: str = "") -> str:
        from upsetlab.model.inputs import dump_yaml

        text = dump_yaml(self.to_dict(), sort_keys=False, default_flow_style=None, width=100)
        if header:
            text = "".join(f"# {line}\n" if line else "#\n" for line in header.splitlines()) + text
        return text

    def save(self, path: str | Path, header: str = "") -> Path:
        """Write the spec as YAML (``.yaml``/``.yml``) or JSON (``.json``)."""
        path = Path(path)
        if path.suffix == ".json":
            path.write_text(json.dumps(self.to_dict(), indent=1))
        else:
            path.write_text(self.to_yaml(header))
        return path

    @classmethod
    def from_dict(cls, data: Any, *, source: str = "spec") -> AircraftSpec:
        """Validate plain data (converting declared units) into a spec.

        Raises
        ------
        ModelDefinitionError
            One line naming the field, the value and what was expected.
        """
        if not isinstance(data, dict):
            raise SpecFileError(
                f"{source}: top level is {type(data).__name__}, expected a mapping with "
                f"'schema: {SCHEMA_NAME}'"
            )
        schema = data.get("schema")
        if schema != SCHEMA_NAME:
            raise SpecFileError(f"{source}: field 'schema' is {schema!r}, expected {SCHEMA_NAME!r}")
        try:
            _resolve_component_kinds(data)
            data = _to_internal_units(data)
            return cls.model_validate(data)
        except ValidationError as exc:
            raise ModelDefinitionError(f"{source}: {format_validation_error(exc)}") from None

    @classmethod
    def load(cls, path: str | Path) -> AircraftSpec:
        """Read a YAML or JSON spec file.

        Through :func:`upsetlab.model.inputs.load_yaml_file`: a regular file of at most
        ``MAX_SPEC_BYTES``, UTF-8; ``.json`` read as JSON (YAML 1.1 would read ``7e-05`` as a
        string), other files as safe YAML (tags that build objects refused) without duplicate
        keys, deep nesting or alias bombs; syntax errors give line and column.

        Raises
        ------
        SpecFileError
            The file cannot be read or parsed.
        ModelDefinitionError
            The data is not a valid spec (one line naming the field).
        """
        from upsetlab.model.inputs import load_yaml_file

        data = load_yaml_file(path, what="spec file")
        return cls.from_dict(data, source=f"spec file {str(path)!r}")

    @classmethod
    def json_schema(cls) -> dict[str, Any]:
        """JSON Schema of the file format (internal or declared units alike)."""
        schema = cls.model_json_schema(by_alias=True)
        schema["$id"] = "https://upsetlab.invalid/schema/upsetlab.aircraft-1.json"
        schema["title"] = "upsetlab aircraft specification (upsetlab.aircraft/1)"
        return schema


def format_validation_error(exc: ValidationError) -> str:
    """One line: the first error's field path, its value and what was expected."""
    errors = exc.errors(include_url=False)
    e = errors[0]
    loc = ".".join(_loc_part(p) for p in e["loc"]).replace(".[", "[")
    msg = e["msg"]
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, ") :]
    if e.get("type") == "extra_forbidden":  # pydantic's "Extra inputs are not permitted"
        msg = "unknown field (expected one of the schema's fields; check the spelling)"
    value = e.get("input")
    shown = "" if isinstance(value, dict | list) else f" (got {_short(value)})"
    more = f" [+{len(errors) - 1} more error(s)]" if len(errors) > 1 else ""
    where = f"field '{loc}': " if loc else ""
    return " ".join(f"{where}{msg}{shown}{more}".splitlines())


def _short(value: Any, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else f"{text[: limit - 15]}... ({len(text)} chars)"


def _loc_part(p: Any) -> str:
    if isinstance(p, int):
        return f"[{p}]"
    text = str(p)
    return text if text.isprintable() and "'" not in text else repr(text)


# -- unit conversion on load --------------------------------------------------------------------
_NUMBER = (int, float)


def _scaled(value: Any, k: float) -> Any:
    if k == 1.0:
        return value
    if isinstance(value, bool):
        return value
    if isinstance(value, _NUMBER):
        return value * k
    if isinstance(value, list):
        return [_scaled(v, k) for v in value]
    return value  # leave wrong types for the validator to report


def _scale_in(section: Any, factors: dict[str, float]) -> None:
    """Scale the given keys of a spec section in place (a section that is not a mapping, or a
    missing key, is left for the validator)."""
    if isinstance(section, dict):
        for key, f in factors.items():
            if key in section:
                section[key] = _scaled(section[key], f)


def _to_internal_units(data: dict[str, Any]) -> dict[str, Any]:
    """Convert a raw spec mapping from its declared units to internal units (US, rad)."""
    units = data.get("units") or {}
    if not isinstance(units, dict):
        return data
    system, angles = units.get("system", "US"), units.get("angles", "rad")
    if system not in ("US", "SI") or angles not in ("rad", "deg"):
        return data  # the validator names the bad field
    if system == "US" and angles == "rad":
        return data

    def k(dim: str) -> float:
        return factor(dim, system, angles)  # type: ignore[arg-type]

    d = json.loads(json.dumps(data)) if _is_plain(data) else dict(data)
    d["units"] = {"system": "US", "angles": "rad"}
    mass = d.get("mass")
    if isinstance(mass, dict):
        mass["mass"] = _scaled(mass.get("mass"), k("mass"))
        if isinstance(mass.get("inertia"), dict):
            mass["inertia"] = {n: _scaled(v, k("inertia")) for n, v in mass["inertia"].items()}
        if "cg" in mass:
            mass["cg"] = _scaled(mass["cg"], k("length"))
    _scale_in(d.get("geometry"), {"S": k("area"), **dict.fromkeys(
        ("b", "cbar", "moment_reference", "mac_leading_edge_x"), k("length"))})  # fmt: skip
    eff_units: dict[str, str] = {}
    for e in d.get("effectors") or []:
        if not isinstance(e, dict):
            continue
        unit = e.get("unit", "angle")
        eff_units[str(e.get("name"))] = unit
        ke = k(unit if unit in ("angle", "force") else "none")
        for n in ("min", "max"):
            if n in e:
                e[n] = _scaled(e[n], ke)
        if e.get("rate_limit") is not None:
            e["rate_limit"] = _scaled(e["rate_limit"], ke)
        st = e.get("state")
        if isinstance(st, dict) and "position" in st:
            st["position"] = _scaled(st["position"], ke)
    for eng in d.get("engines") or []:
        if not isinstance(eng, dict):
            continue
        _scale_in(eng, {"position": k("length"), "orientation": k("angle"),
                        "angular_momentum": k("angular_momentum")})  # fmt: skip
        th = eng.get("thrust")
        if isinstance(th, dict) and th.get("kind") == "table":
            th["altitude"] = _scaled(th.get("altitude"), k("length"))
            th["thrust"] = _scaled(th.get("thrust"), k("force"))
    _scale_in(d.get("earth_rotation"), {"latitude": k("angle")})
    _scale_in(d.get("earth"), {"a": k("length"), "latitude": k("angle")})
    _scale_in(d.get("gravity"), {"g": k("acceleration"), "radius": k("length"),
                                 "mu": k("length") ** 3})  # fmt: skip
    aero = d.get("aerodynamics")
    if isinstance(aero, dict):
        if "min_airspeed" in aero:
            aero["min_airspeed"] = _scaled(aero["min_airspeed"], k("velocity"))
        dims = dict(FLIGHT_INPUTS)
        dims.update(eff_units)
        kin = {n: k(dim) for n, dim in dims.items()}
        _convert_coefficients(aero.get("coefficients"), kin)
    damage = d.get("damage")
    if isinstance(damage, list):
        dims = dict(FLIGHT_INPUTS)
        dims.update(eff_units)
        kin = {n: k(dim) for n, dim in dims.items()}
        for case in damage:
            if isinstance(case, dict):
                _convert_coefficients(case.get("coefficients"), kin)
    return d


def _convert_coefficients(coefs: Any, kin: dict[str, float]) -> None:
    """Convert, in place, every component of a ``{coefficient: [components]}`` mapping."""
    if not isinstance(coefs, dict):
        return
    for name, comps in coefs.items():
        if isinstance(comps, list):
            coefs[name] = [_convert_component(c, kin) for c in comps]


def _convert_component(raw: Any, kin: dict[str, float]) -> Any:
    if not isinstance(raw, dict):
        return raw
    cls = COMPONENT_KINDS.get(raw.get("kind"))
    if cls is None:
        return raw
    try:
        comp = cls.model_validate(raw)
    except ValidationError:
        return raw  # reported with its full path by the outer validation
    return comp.converted(kin).model_dump(mode="json", exclude_none=True)


def _is_plain(data: Any) -> bool:
    try:
        json.dumps(data, allow_nan=True)
        return True
    except (TypeError, ValueError):
        return False


# -- component kinds added at run time (plug-ins) ------------------------------------------------
AERO_COMPONENT_GROUP = "upsetlab.aero_components"


def _entry_point_kind(kind: str) -> type | None:
    """The class of plug-in entry point ``kind`` in ``upsetlab.aero_components`` (stdlib
    metadata only; the plug-in module is imported now, when a spec first uses the kind)."""
    import warnings
    from importlib import metadata

    from upsetlab.errors import UpsetlabWarning

    for ep in metadata.entry_points(group=AERO_COMPONENT_GROUP):
        if ep.name != kind:
            continue
        try:
            return ep.load()
        except Exception as exc:  # noqa: BLE001 - a broken plug-in is one warning line
            msg = f"{type(exc).__name__}: {exc}".strip().splitlines()[0]
            warnings.warn(f"plug-in {kind} failed to load: {msg}", UpsetlabWarning, stacklevel=2)
            return None
    return None


#: Callables ``resolver(kind) -> class | None`` asked, in order, for a component kind a spec
#: uses that is not registered; the first is the ``upsetlab.aero_components`` entry points.
KIND_RESOLVERS: list[Any] = [_entry_point_kind]


def _rebuild_component_union() -> None:
    from typing import Union

    kinds = tuple(COMPONENT_KINDS.values())
    union = Annotated[Union[kinds], Field(discriminator="kind")]  # noqa: UP007 - runtime tuple
    Aerodynamics.model_fields["coefficients"].annotation = dict[str, list[union]]
    Aerodynamics.model_rebuild(force=True)
    DamageCase.model_fields["coefficients"].annotation = dict[str, list[union]]
    DamageCase.model_rebuild(force=True)
    AircraftSpec.model_rebuild(force=True)


def register_component_kind(cls: type) -> None:
    """Add an aerodynamic component kind (a pydantic model with ``kind: Literal[...]``,
    ``input_names()``, ``evaluate(ops, env)`` and ``converted(k)``) to the specs.

    Raises
    ------
    ModelDefinitionError
        If ``cls`` lacks a ``kind`` default or one of the three methods, or the kind exists.
    """
    field = getattr(cls, "model_fields", {}).get("kind")
    kind = getattr(field, "default", None)
    if not isinstance(kind, str) or not kind:
        raise ModelDefinitionError(f"component class {cls!r}: no 'kind' field with a default")
    missing = [
        m for m in ("input_names", "evaluate", "converted") if not callable(getattr(cls, m, None))
    ]
    if missing:
        raise ModelDefinitionError(f"component kind {kind!r}: missing methods {missing}")
    if kind in COMPONENT_KINDS and COMPONENT_KINDS[kind] is not cls:
        raise ModelDefinitionError(f"component kind {kind!r} is already registered")
    COMPONENT_KINDS[kind] = cls
    _rebuild_component_union()


def unregister_component_kind(kind: str) -> None:
    """Remove a kind added by :func:`register_component_kind` (built-in kinds stay)."""
    if kind in ("polynomial", "table", "blended", "expression"):
        raise ModelDefinitionError(f"component kind {kind!r} is built in")
    if COMPONENT_KINDS.pop(kind, None) is not None:
        _rebuild_component_union()


def _resolve_component_kinds(data: dict[str, Any]) -> None:
    aero = data.get("aerodynamics")
    groups = [aero.get("coefficients") if isinstance(aero, dict) else None]
    damage = data.get("damage")
    for case in damage if isinstance(damage, list) else []:
        groups.append(case.get("coefficients") if isinstance(case, dict) else None)
    for coefs in groups:
        if isinstance(coefs, dict):
            _resolve_kinds_of(coefs)


def _resolve_kinds_of(coefs: dict[str, Any]) -> None:
    for comps in coefs.values():
        for c in comps if isinstance(comps, list) else []:
            kind = c.get("kind") if isinstance(c, dict) else None
            if isinstance(kind, str) and kind not in COMPONENT_KINDS:
                for resolve in KIND_RESOLVERS:
                    cls = resolve(kind)
                    if cls is not None:
                        register_component_kind(cls)
                        break
