"""Aircraft specification: round trips, JSON Schema, unit conversion, malformed files."""

from __future__ import annotations

import copy
import json
import math

import jsonschema
import pytest
import yaml

from upsetlab.errors import ModelDefinitionError, SpecFileError
from upsetlab.model.spec import SCHEMA_NAME, AircraftSpec

BASE = {
    "schema": SCHEMA_NAME,
    "name": "testjet",
    "description": "small test aircraft",
    "units": {"system": "US", "angles": "deg"},
    "mass": {
        "mass": 636.94,
        "inertia": {"Ixx": 9496.0, "Iyy": 55814.0, "Izz": 63100.0, "Ixz": 982.0},
        "cg": [-3.962, 0.0, 0.0],
    },
    "geometry": {
        "S": 300.0, "b": 30.0, "cbar": 11.32,
        "moment_reference": [-3.962, 0.0, 0.0], "mac_leading_edge_x": 0.0,
    },
    "effectors": [
        {"name": "elevator", "min": -25.0, "max": 25.0, "rate_limit": 60.0, "time_constant": 0.05},
        {"name": "aileron", "min": -21.5, "max": 21.5, "state": {"mode": "stuck", "position": 5.0}},
        {"name": "throttle", "unit": "none", "min": 0.0, "max": 1.0},
        {"name": "thrust", "unit": "force", "min": 0.0, "max": 30.0},
    ],
    "engines": [
        {"name": "left", "position": [-4.3, -1.18, -0.64], "orientation": [0, 1.98, 2.22],
         "thrust": {"kind": "direct", "control": "thrust", "fraction": 0.5}},
        {"name": "main", "thrust": {
            "kind": "table", "control": "throttle", "power_map": [[0, 0.77, 1], [0, 50, 100]],
            "power": [0, 50, 100], "altitude": [0, 10000], "mach": [0, 1],
            "thrust": [[[1, 2], [3, 4]], [[5, 6], [7, 8]], [[9, 10], [11, 12]]],
            "lag": {"kind": "stevens-lewis"}}},
    ],
    "aerodynamics": {
        "axes": "body",
        "coefficients": {
            "CZ": [
                {"kind": "polynomial", "terms": [
                    {"coefficient": -0.1, "powers": {"alpha": 1}},
                    {"coefficient": 0.002, "powers": {"alpha": 2, "elevator": 1}},
                ], "validity": {"alpha": [-10, 45]}},
                {"kind": "table", "inputs": ["alpha"], "breakpoints": [[-10, 0, 10]],
                 "values": [1.0, 2.0, 3.0],
                 "multiplier": [{"coefficient": 1.0, "powers": {"q_hat": 1}}]},
            ],
            "Cm": [{"kind": "table", "inputs": ["alpha", "elevator"],
                    "breakpoints": [[-10, 0, 10], [-25, 0, 25]],
                    "values": [[0.1, 0.0, -0.1], [0.05, 0.0, -0.05], [0.0, -0.01, -0.2]]}],
        },
    },
}  # fmt: skip


def base():
    return copy.deepcopy(BASE)


def test_units_converted_on_load():
    s = AircraftSpec.from_dict(base())
    el = s.effector("elevator")
    assert el.max == pytest.approx(math.radians(25.0), rel=1e-15)
    assert el.rate_limit == pytest.approx(math.radians(60.0), rel=1e-15)
    assert s.effector("aileron").state.position == pytest.approx(math.radians(5.0), rel=1e-15)
    # c * alpha_deg = c * (180/pi) * alpha_rad: -0.1 per deg is -5.7296 per rad
    terms = s.aerodynamics.coefficients["CZ"][0].terms
    assert terms[0].coefficient == pytest.approx(-0.1 * 180 / math.pi, rel=1e-14)
    assert terms[1].coefficient == pytest.approx(0.002 * (180 / math.pi) ** 3, rel=1e-14)
    tab = s.aerodynamics.coefficients["Cm"][0]
    assert tab.breakpoints[0][0] == pytest.approx(math.radians(-10.0), rel=1e-15)
    assert s.engines[0].orientation[1] == pytest.approx(math.radians(1.98), rel=1e-15)
    assert s.units.angles == "rad"


def test_si_units_converted():
    d = base()
    d["units"] = {"system": "SI", "angles": "deg"}
    d["mass"]["mass"] = 22.5
    d["geometry"]["S"] = 0.5483
    s = AircraftSpec.from_dict(d)
    assert s.mass.mass == pytest.approx(22.5 / 14.59390293720636, rel=1e-12)
    assert s.geometry.S == pytest.approx(0.5483 / 0.3048**2, rel=1e-12)
    # thrust (force) effector limit 30 N in lbf
    assert s.effector("thrust").max == pytest.approx(30.0 / 4.4482216152605, rel=1e-12)


def test_round_trip_exact(tmp_path):
    s = AircraftSpec.from_dict(base())
    for name in ("a.yaml", "a.json"):
        path = s.save(tmp_path / name)
        s2 = AircraftSpec.load(path)
        assert s2 == s
        # saving again gives identical text: floats are written exactly (repr)
        assert s2.save(tmp_path / ("b" + name)).read_text() == path.read_text()
    header = AircraftSpec.load(s.save(tmp_path / "h.yaml", header="made by a test\nline 2"))
    assert header == s


def test_json_schema_validates_saved_file(tmp_path):
    s = AircraftSpec.from_dict(base())
    data = yaml.safe_load(s.to_yaml())
    jsonschema.validate(data, AircraftSpec.json_schema())
    # the file with declared degrees validates too (same schema)
    jsonschema.validate(base(), AircraftSpec.json_schema())


def test_committed_schema_is_current():
    from importlib import resources

    path = resources.files("upsetlab") / "model" / "schema" / "aircraft-1.json"
    committed = json.loads(path.read_text())
    assert committed == AircraftSpec.json_schema(), "run scripts/export_schema.py"


def _set(d, path, value):
    keys = path.split(".")
    for k in keys[:-1]:
        d = d[int(k)] if isinstance(d, list) else d[k]
    last = keys[-1]
    if value is _DELETE:
        if isinstance(d, list):
            del d[int(last)]
        else:
            del d[last]
    elif isinstance(d, list):
        d[int(last)] = value
    else:
        d[last] = value


_DELETE = object()

# (path, value, text that must appear in the one-line error)
MALFORMED = [
    ("mass.mass", -5.0, "mass.mass"),
    ("mass.mass", 0.0, "mass.mass"),
    ("mass.mass", "5", "mass.mass"),
    ("mass.mass", float("nan"), "mass.mass"),
    ("mass.mass", float("inf"), "mass.mass"),
    ("mass.inertia.Izz", 1.0e6, "triangle inequality"),
    ("mass.inertia.Ixz", 40000.0, "positive definite"),
    ("mass.inertia.Ixx", -1.0, "mass.inertia.Ixx"),
    ("mass.cg", [0.0, 0.0], "mass.cg"),
    ("mass.cg", [0.0, "a", 0.0], "mass.cg"),
    ("geometry.S", -300.0, "geometry.S"),
    ("geometry", _DELETE, "geometry"),
    ("mass", _DELETE, "mass"),
    ("name", "has space", "name"),
    ("name", "__import__('os')", "name"),
    ("units.system", "metric", "units.system"),
    ("units.angles", "grad", "units.angles"),
    ("effectors.0.min", 30.0, "limits"),
    ("effectors.0.name", "alpha", "reserved"),
    ("effectors.1.name", "elevator", "used twice"),
    ("effectors.1.state", {"mode": "stuck", "position": 40.0}, "outside the limits"),
    ("effectors.1.state", {"mode": "degraded", "effectiveness": 1.5}, "effectiveness"),
    ("effectors.1.state", {"mode": "broken"}, "state"),
    ("effectors.0.rate_limit", -1.0, "rate_limit"),
    ("effectors.0.unit", "furlong", "unit"),
    ("engines.0.thrust.control", "flap", "not an effector"),
    ("engines.0.thrust.control", "elevator", "needs unit 'force'"),
    ("engines.0.thrust.fraction", 1.5, "fraction"),
    ("engines.1.thrust.power", [0, 100, 50], "strictly increasing"),
    ("engines.1.thrust.thrust", [[1, 2]], "shape"),
    ("engines.1.name", "left", "used twice"),
    ("aerodynamics.coefficients.CZ.0.terms.0.powers", {"flap": 1}, "unknown input 'flap'"),
    ("aerodynamics.coefficients.CZ.0.terms.0.powers", {"alpha": 99}, "powers"),
    ("aerodynamics.coefficients.CZ.0.terms.0.powers", {"alpha": -1}, "powers"),
    ("aerodynamics.coefficients.CZ.0.terms.0.powers", {"alpha": 1.5}, "powers"),
    ("aerodynamics.coefficients.CZ.0.terms.0.coefficient", "1+1", "coefficient"),
    ("aerodynamics.coefficients.CZ.0.validity", {"alpha": [10, -10]}, "empty"),
    ("aerodynamics.coefficients.CZ.0.kind", "neural-net", "kind"),
    ("aerodynamics.coefficients.CZ.1.breakpoints", [[0, -10, 10]], "strictly increasing"),
    ("aerodynamics.coefficients.CZ.1.values", [1.0, 2.0], "shape"),
    ("aerodynamics.coefficients.CZ.1.values", [1.0, "x", 3.0], "not a number"),
    ("aerodynamics.coefficients.CZ.1.inputs", ["spoiler"], "unknown input 'spoiler'"),
    ("aerodynamics.coefficients.CL", [], "unknown coefficient"),
    ("aerodynamics.axes", "sideways", "aerodynamics.axes"),
    ("gravity", {"model": "constant", "g": 0.0}, "gravity"),
    ("atmosphere", {"model": "mars"}, "atmosphere"),
    ("extra_field", 1, "extra_field"),
]


@pytest.mark.parametrize(("path", "value", "needle"), MALFORMED)
def test_malformed_spec_gives_one_clear_error(path, value, needle):
    d = base()
    _set(d, path, value)
    with pytest.raises(ModelDefinitionError) as info:
        AircraftSpec.from_dict(d)
    msg = str(info.value)
    assert "\n" not in msg
    assert needle in msg, msg


def test_at_least_thirty_malformed_cases():
    assert len(MALFORMED) >= 30


@pytest.mark.parametrize(
    "text",
    [
        "",  # empty
        "- a\n- b\n",  # a list at top level
        "schema: upsetlab.aircraft/2\nname: x\n",  # wrong schema version
        "name: x\n",  # no schema
        "schema: [unclosed\n",  # not YAML
        "!!python/object/apply:os.system ['echo pwned > /tmp/upsetlab_pwned']\n",
        "schema: upsetlab.aircraft/1\nname: !!python/name:os.system\n",
    ],
)
def test_bad_files_are_refused_without_executing(tmp_path, text):
    import os

    path = tmp_path / "bad.yaml"
    path.write_text(text)
    marker = "/tmp/upsetlab_pwned"
    if os.path.exists(marker):
        os.remove(marker)
    with pytest.raises((SpecFileError, ModelDefinitionError)) as info:
        AircraftSpec.load(path)
    assert "\n" not in str(info.value)
    assert not os.path.exists(marker)


def test_modifications_are_validated():
    s = AircraftSpec.from_dict(base())
    s2 = s.with_xcg_fraction(0.30)
    assert s2.xcg_fraction() == pytest.approx(0.30, rel=1e-12)
    from upsetlab.model.spec import Stuck

    with pytest.raises(ModelDefinitionError, match="outside the limits"):
        s.with_effector_state("elevator", Stuck(position=1.0))
    with pytest.raises(ModelDefinitionError, match="not in model"):
        s.effector("flap")
