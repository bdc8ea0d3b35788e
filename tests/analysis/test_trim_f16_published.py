"""F-16 level trims against Stevens, Lewis & Johnson, Table 3.6-3 (502 ft/s, sea level)."""

from __future__ import annotations

import math

import pytest

from upsetlab.analysis import level, trim

# xcg: (alpha rad, throttle, elevator deg) as published
PUBLISHED = {
    0.35: (0.03691, 0.1385, -0.7588),
    0.30: (0.03936, 0.1485, -1.931),
    0.38: (0.03544, 0.1325, -0.0559),
}


@pytest.mark.parametrize("xcg", sorted(PUBLISHED))
def test_level_trim_matches_table_3_6_3(f16_at_xcg, xcg):
    model = f16_at_xcg(xcg)
    res = trim(model, level(502.0, altitude=0.0))
    alpha, throttle, elevator_deg = PUBLISHED[xcg]
    assert res.converged, res.message
    # the acceptance criterion is scaled residual < 1e-10
    assert res.residual < 1e-10
    # tolerances of the issue: the book trims with its own iteration (simplex on a cost) to
    # about 4 digits, and the tables are the book's, so 0.0005 rad / 0.002 / 0.05 deg
    assert res.outputs["alpha"] == pytest.approx(alpha, abs=5e-4)
    assert res.state["theta"] == pytest.approx(alpha, abs=5e-4)  # gamma = 0
    assert res.controls["throttle"] == pytest.approx(throttle, abs=2e-3)
    assert math.degrees(res.controls["elevator"]) == pytest.approx(elevator_deg, abs=0.05)
    # a symmetric aircraft in symmetric flight: the lateral controls and states vanish
    # (rounding of the table arithmetic only)
    assert abs(res.controls["aileron"]) < 1e-12
    assert abs(res.controls["rudder"]) < 1e-12
    assert abs(res.state["phi"]) < 1e-12
    assert res.within_limits
