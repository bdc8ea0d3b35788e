"""NESC check cases 1-3: vehicles from the DAVE-ML files, reference data from the CSVs."""

from __future__ import annotations

import math

import numpy as np
import pytest
from refdata_helpers import coefficient

from upsetlab.errors import ReferenceDataError
from upsetlab.model.spec import AircraftSpec
from upsetlab.reference import (
    body_from_ned,
    nesc_brick,
    nesc_case,
    nesc_initial_state,
    nesc_sphere,
)

OMEGA = 7.292115e-5
AERO = [f"aero_bodyForce_lbf_{a}" for a in "XYZ"] + [f"aero_bodyMoment_ftlbf_{a}" for a in "LMN"]


@pytest.fixture(autouse=True)
def _data():
    from upsetlab.reference import require_refdata

    require_refdata("nesc")


@pytest.mark.parametrize(
    "build",
    [
        lambda: nesc_sphere(),
        lambda: nesc_sphere(drag=True),
        lambda: nesc_brick(False),
        lambda: nesc_brick(True),
        lambda: nesc_brick(True, drag=True),
    ],
)
def test_specs_build_and_round_trip(build, tmp_path):
    spec = build()
    assert spec.gravity.model == "equatorial-j2" and spec.atmosphere.model == "us1976"
    assert spec.effectors == [] and spec.engines == []
    path = spec.save(tmp_path / f"{spec.name}.yaml")
    assert AircraftSpec.load(path) == spec


def test_constants_from_dml():
    s = nesc_sphere()
    assert s.mass.mass == 1.0 and s.mass.inertia.Ixx == 3.6 and s.geometry.S == 0.1963495
    assert s.geometry.b == pytest.approx(0.5, rel=1e-6)
    assert s.aerodynamics.coefficients == {}
    b = nesc_brick(False)
    assert b.mass.mass == 0.155404754
    i = b.mass.inertia
    assert (i.Ixx, i.Iyy, i.Izz) == (0.00189422, 0.006211019, 0.007194665)
    assert (b.geometry.S, b.geometry.b, b.geometry.cbar) == (0.22222, 0.33333, 0.66667)
    assert b.aerodynamics.coefficients == {}
    d = nesc_brick(True)
    assert sorted(d.aerodynamics.coefficients) == ["Cl", "Cm", "Cn"]
    assert coefficient(d, "Cl", p_hat=0.1, r_hat=0.2) == pytest.approx(-0.1)  # Clr = 0
    assert coefficient(d, "Cm", q_hat=0.1) == pytest.approx(-0.1)
    assert coefficient(d, "Cn", p_hat=0.1, r_hat=0.2) == pytest.approx(-0.2)  # Cnp = 0
    assert coefficient(nesc_brick(True, drag=True), "CD") == pytest.approx(0.01)
    assert coefficient(nesc_sphere(drag=True), "CD") == pytest.approx(0.1)


@pytest.mark.parametrize("number", [1, 2, 3])
def test_reference_has_no_aero_force(number):
    df = nesc_case(number)
    assert len(df) == 3001 and df["time"].iloc[-1] == pytest.approx(30.0)
    forces = df[AERO[:3]].abs().to_numpy().max()
    assert forces == 0.0  # so the DML drag (0.01 brick, 0.1 sphere) is not in cases 1-3
    moments = df[AERO[3:]].abs().to_numpy().max()
    assert (moments > 0) == (number == 3)


def test_case3_damping_moments_match_reference():
    """Moments of the spec reproduce the reference, with body rates relative to the Earth."""
    spec = nesc_brick(True)
    geo = spec.geometry
    df = nesc_case(3)
    for i in (1, 10, 50, 150, 300, 1000, 2000, 3000):
        r = df.iloc[i]
        qbar = r["dynamicPressure_lbf_ft2"]
        v = float(np.linalg.norm([r[f"feVelocity_ft_s_{a}"] for a in "XYZ"]))
        v = max(v, spec.aerodynamics.min_airspeed)
        euler = np.radians([r[f"eulerAngle_deg_{a}"] for a in ("Roll", "Pitch", "Yaw")])
        lat = math.radians(r["latitude_deg"])
        w_ei = np.radians([r[f"bodyAngularRateWrtEi_deg_s_{a}"] for a in ("Roll", "Pitch", "Yaw")])
        w = w_ei - body_from_ned(*euler) @ (OMEGA * np.array([math.cos(lat), 0, -math.sin(lat)]))
        hats = dict(p_hat=w[0] * geo.b / (2 * v), q_hat=w[1] * geo.cbar / (2 * v))
        hats["r_hat"] = w[2] * geo.b / (2 * v)
        moments = [
            qbar * geo.S * geo.b * coefficient(spec, "Cl", **hats),
            qbar * geo.S * geo.cbar * coefficient(spec, "Cm", **hats),
            qbar * geo.S * geo.b * coefficient(spec, "Cn", **hats),
        ]
        ref = [r[c] for c in AERO[3:]]
        scale = max(abs(x) for x in ref)
        assert moments == pytest.approx(ref, abs=1e-5 * scale), r["time"]


@pytest.mark.parametrize("number", [1, 2, 3])
def test_initial_state(number):
    s = nesc_initial_state(number)
    assert list(s) == ["x_N", "y_E", "h", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r"]
    assert s["h"] == 30000.0
    assert [s[k] for k in ("x_N", "y_E", "phi", "theta", "psi", "u", "v", "w")] == [0.0] * 8
    want = [0.0, 0.0, 0.0] if number == 1 else list(np.radians([10.0, 20.0, 30.0]))
    assert [s["p"], s["q"], s["r"]] == pytest.approx(want, abs=1e-15)
    e = nesc_initial_state(number, rates="earth")
    assert e["p"] == pytest.approx(s["p"] - OMEGA) and e["q"] == s["q"]


def test_earth_rates_explain_case1_roll_drift():
    df = nesc_case(1)
    s = nesc_initial_state(1, rates="earth")
    # a torque-free sphere keeps its inertial rate 0: relative to NED it rolls at -Omega
    drift = math.degrees(s["p"] * 30.0)
    assert df["eulerAngle_deg_Roll"].iloc[-1] == pytest.approx(drift, rel=1e-3)


def test_body_velocity_rotation():
    c = body_from_ned(0.1, 0.2, 0.3)
    assert c @ c.T == pytest.approx(np.eye(3))
    # level flight heading east: NED velocity (0, V, 0) is body u = V
    assert body_from_ned(0, 0, math.pi / 2) @ np.array([0, 100.0, 0]) == pytest.approx([100, 0, 0])


def test_bad_case_names_the_choices():
    with pytest.raises(ReferenceDataError, match="Atmos_02_sim_03"):
        nesc_case(2, "03")
    with pytest.raises(ReferenceDataError, match="Atmos_99"):
        nesc_case(99)
