"""Structural damage cases in the spec: increments scaled by a ``damage.<name>`` parameter."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from upsetlab.errors import ModelDefinitionError
from upsetlab.model.compiled import compile_model
from upsetlab.model.spec import SCHEMA_NAME, AircraftSpec

RAD = math.pi / 180.0

SPEC = {
    "schema": SCHEMA_NAME,
    "name": "damagejet",
    "units": {"system": "US", "angles": "deg"},
    "mass": {"mass": 2.0, "inertia": {"Ixx": 1.0, "Iyy": 4.0, "Izz": 5.0}},
    "geometry": {"S": 6.0, "b": 7.0, "cbar": 0.9},
    "effectors": [
        {"name": "thrust", "unit": "force", "min": 0.0, "max": 30.0},
        {"name": "elevator", "min": -30.0, "max": 20.0},
        {"name": "rudder", "min": -30.0, "max": 30.0},
    ],
    "engines": [{"name": "e", "thrust": {"kind": "direct", "control": "thrust"}}],
    "aerodynamics": {
        "coefficients": {
            "CZ": [{"kind": "polynomial",
                    "terms": [{"coefficient": -0.08, "powers": {"alpha": 1}}]}],
            "CY": [{"kind": "polynomial",
                    "terms": [{"coefficient": -0.01, "powers": {"beta": 1}}]}],
            "Cn": [{"kind": "polynomial", "terms": [
                {"coefficient": 0.002, "powers": {"beta": 1}},
                {"coefficient": -0.001, "powers": {"rudder": 1}},
            ]}],
        }
    },
    "damage": [
        {
            "name": "vertical_tail",
            "description": "fin off",
            "fraction": 0.0,
            "coefficients": {
                # a table in beta (deg) and a polynomial: the fin's Cn_beta and CY_beta removed
                "Cn": [{"kind": "table", "inputs": ["beta"], "breakpoints": [[-10.0, 0.0, 10.0]],
                        "values": [0.03, 0.0, -0.03]}],
                "CY": [{"kind": "polynomial",
                        "terms": [{"coefficient": 0.006, "powers": {"beta": 1}}]}],
            },
        },
        {"name": "left_tip", "fraction": 0.25, "coefficients": {
            "Cl": [{"kind": "polynomial", "terms": [{"coefficient": 0.01}]}]}},
    ],
}  # fmt: skip


def _spec(**changes) -> AircraftSpec:
    data = copy.deepcopy(SPEC)
    data.update(changes)
    return AircraftSpec.from_dict(data)


def _outputs(model, beta_deg: float, params=None):
    s = model.steady
    V, b = 80.0, beta_deg * RAD
    x = s.vector("x", {"u": V * math.cos(b), "v": V * math.sin(b), "w": 0.0})
    u = s.vector("u", {"thrust": 5.0})
    return s.outputs_of(x, u, s.param_vector(params or {}))


def test_damage_parameter_scales_the_increments():
    model = compile_model(_spec())
    for sysm in (model.steady, model.sim):
        assert "damage.vertical_tail" in sysm.params
        assert sysm.nominal[sysm.index_p["damage.vertical_tail"]] == 0.0
        assert sysm.nominal[sysm.index_p["damage.left_tip"]] == 0.25  # the spec's fraction
    intact = _outputs(model, 5.0, {"damage.vertical_tail": 0.0, "damage.left_tip": 0.0})
    half = _outputs(model, 5.0, {"damage.vertical_tail": 0.5, "damage.left_tip": 0.0})
    full = _outputs(model, 5.0, {"damage.vertical_tail": 1.0, "damage.left_tip": 0.0})
    # beta 5 deg: the table gives -0.015 (half-way between its breakpoints 0 and 10 deg), the
    # polynomial 0.006/deg * 5 deg = 0.03 (rounding only: rel 1e-12)
    assert intact["Cn"] == pytest.approx(0.002 * 5.0, rel=1e-12)
    assert full["Cn"] - intact["Cn"] == pytest.approx(-0.015, rel=1e-12)
    assert half["Cn"] - intact["Cn"] == pytest.approx(-0.0075, rel=1e-12)
    assert full["CY"] - intact["CY"] == pytest.approx(0.006 * 5.0, rel=1e-12)
    tip = _outputs(model, 5.0, {"damage.vertical_tail": 0.0, "damage.left_tip": 1.0})
    assert tip["Cl"] == pytest.approx(0.01, rel=1e-12)


def test_damage_derivative_is_exact_and_numpy_agrees():
    model = compile_model(_spec())
    s = model.steady
    b = 5.0 * RAD
    x = s.vector("x", {"u": 80 * math.cos(b), "v": 80 * math.sin(b)})
    u = s.vector("u", {"thrust": 5.0})
    p = s.param_vector({"damage.vertical_tail": 0.3})
    dfdp = s.dfdp(x, u, p)[:, s.index_p["damage.vertical_tail"]]
    h = 1e-3  # f is linear in the fraction: the central difference is exact up to rounding
    p1, p0 = p.copy(), p.copy()
    p1[s.index_p["damage.vertical_tail"]] += h
    p0[s.index_p["damage.vertical_tail"]] -= h
    fd = (s.f(x, u, p1) - s.f(x, u, p0)) / (2 * h)
    np.testing.assert_allclose(dfdp, fd, rtol=1e-7, atol=1e-10)
    assert abs(dfdp[s.index_x["r"]]) > 0  # the fin's yawing moment reaches r_dot
    # the NumPy backend evaluates the same sum
    F = s.batch_f(x[None, :], u[None, :], p)
    np.testing.assert_allclose(F[0], s.f(x, u, p), rtol=1e-12, atol=1e-12)


def test_with_damage_and_round_trip(tmp_path):
    spec = _spec()
    d = spec.with_damage("vertical-tail", 1.0)  # '-' accepted for '_'
    assert d.damage_case("vertical_tail").fraction == 1.0
    assert spec.damage_case("vertical_tail").fraction == 0.0  # the original is unchanged
    model = compile_model(d)
    assert model.steady.nominal[model.steady.index_p["damage.vertical_tail"]] == 1.0
    path = d.save(tmp_path / "d.yaml")
    back = AircraftSpec.load(path)
    assert back == d  # internal units written, read back identically
    # degrees converted on load: the table's beta breakpoints are in rad internally
    comp = back.damage[0].coefficients["Cn"][0]
    assert comp.breakpoints[0] == pytest.approx([-10 * RAD, 0.0, 10 * RAD])
    # a spec without damage writes no damage field (existing files round-trip unchanged)
    plain = _spec(damage=[])
    assert "damage" not in plain.to_dict()


@pytest.mark.parametrize(
    ("change", "needle"),
    [
        ({"fraction": 1.5}, "damage[0].fraction"),
        ({"name": "Vertical"}, "damage[0].name"),
        ({"coefficients": {"CQ": []}}, "damage[0].coefficients.CQ"),
        ({"coefficients": {"Cn": [{"kind": "polynomial", "terms": [
            {"coefficient": 1.0, "powers": {"flap": 1}}]}]}}, "unknown input 'flap'"),
    ],
)  # fmt: skip
def test_damage_validation_names_the_field(change, needle):
    data = copy.deepcopy(SPEC)
    data["damage"][0].update(change)
    with pytest.raises(ModelDefinitionError) as exc:
        AircraftSpec.from_dict(data)
    assert needle in str(exc.value)


def test_damage_duplicate_and_with_damage_errors():
    data = copy.deepcopy(SPEC)
    data["damage"][1]["name"] = "vertical_tail"
    with pytest.raises(ModelDefinitionError, match=r"damage\[1\].name: 'vertical_tail' is used"):
        AircraftSpec.from_dict(data)
    spec = _spec()
    with pytest.raises(ModelDefinitionError, match="not a damage case.*vertical_tail, left_tip"):
        spec.with_damage("wing", 1.0)
    with pytest.raises(ModelDefinitionError, match=r"vertical_tail: fraction 2.0 is outside"):
        spec.with_damage("vertical_tail", 2.0)


def test_json_file_with_exponent_floats_round_trips(tmp_path):
    # JSON writes 7e-05; a YAML 1.1 reader would take it for a string: .json is read as JSON
    spec = _spec()
    data = spec.to_dict()
    data["damage"][1]["coefficients"]["Cl"][0]["terms"][0]["coefficient"] = 7e-05
    changed = AircraftSpec.from_dict(data)
    path = changed.save(tmp_path / "d.json")
    assert "7e-05" in path.read_text()
    assert AircraftSpec.load(path) == changed


def test_registered_component_kind_in_a_damage_case():
    # a kind added at run time is accepted in damage cases too (the union is rebuilt there)
    from typing import Literal

    from pydantic import BaseModel, ConfigDict

    from upsetlab.model.spec import register_component_kind, unregister_component_kind

    class Offset(BaseModel):
        model_config = ConfigDict(extra="forbid", frozen=True)
        kind: Literal["offset_test"] = "offset_test"
        value: float

        def input_names(self):
            return set()

        def evaluate(self, ops, env):
            return ops.const(self.value)

        def converted(self, k):
            return self

    register_component_kind(Offset)
    try:
        data = copy.deepcopy(SPEC)
        data["damage"][1]["coefficients"] = {"Cl": [{"kind": "offset_test", "value": 0.02}]}
        model = compile_model(AircraftSpec.from_dict(data))
        tip = _outputs(model, 0.0, {"damage.vertical_tail": 0.0, "damage.left_tip": 0.5})
        assert tip["Cl"] == pytest.approx(0.01, rel=1e-12)  # 0.5 * 0.02
    finally:
        unregister_component_kind("offset_test")
