"""Continuation on table models stops honestly: at the edge of the tables, or on a direction
the equations no longer depend on (issue 9, point 6)."""

from __future__ import annotations

import math

import pytest

from upsetlab.analysis import level
from upsetlab.bifurcation.trim_branch import continue_trim, table_ranges
from upsetlab.continuation import ContinuationOptions, continuation
from upsetlab.continuation import examples as ex


def test_engine_stop_check_and_named_event_stop():
    # cusp x' = mu + x - x^3 from x = 0, mu decreasing (x grows to the fold at 0.577): the
    # event x = 0.5 stops the run when named in stop_at; a stop_check stops it at the first
    # point with mu > 0.2 (mu increasing)
    opts = ContinuationOptions(events={"half": lambda y, mu: y[0] - 0.5}, stop_at=("event:half",))
    br = continuation(ex.cusp, [0.0], 0.0, (-1, 1), options=opts, direction=-1)
    assert br.stop_reason.startswith("stopped at event")
    assert br.y[-1][0] >= 0.5 - 1e-9  # stopped in the step that crossed the event
    x_half = 0.5
    assert [sp.mu for sp in br.special_points if sp.kind == "event"][0] == pytest.approx(
        x_half**3 - x_half,
        abs=1e-9,  # mu = x^3 - x on the branch
    )
    opts = ContinuationOptions(stop_check=lambda y, mu, t: "enough" if mu > 0.2 else None)
    br = continuation(ex.cusp, [0.0], 0.0, (-1, 1), options=opts)
    assert br.stop_reason == "enough"
    assert br.mu[-1] > 0.2 and all(m <= 0.2 for m in br.mu[:-1])


def test_table_ranges(gtm_tables, f16_tables):
    r = table_ranges(gtm_tables)
    # DesignSim grids: rudder +-45 deg (mirrored dC6_rud), aileron +-30, elevator -30..20,
    # beta +-45 deg; alpha is absent: the damage cases' ddinc tables extrapolate linearly in
    # alpha (DesignSim's intrp1d_lx), so the model never stops depending on it
    assert [math.degrees(v) for v in r["rudder"]] == pytest.approx([-45.0, 45.0])
    assert [math.degrees(v) for v in r["aileron"]] == pytest.approx([-30.0, 30.0])
    assert [math.degrees(v) for v in r["elevator"]] == pytest.approx([-30.0, 20.0])
    assert [math.degrees(v) for v in r["beta"]] == pytest.approx([-45.0, 45.0])
    assert "alpha" not in r
    # the F-16 tables extrapolate linearly (the book's Fortran): nothing goes degenerate
    assert table_ranges(f16_tables) == {}


def test_gtm_level_branch_stops_where_the_rudder_leaves_its_table(gtm_tables):
    br = continue_trim(gtm_tables, level(100.0), "V", (30.0, 130.0), direction=-1)
    # before: ~560 steps at V = 50.94 with only the rudder moving (to -28 rad); now the run
    # stops at the located point where the rudder passes -45 deg, the edge of dC6_rud
    assert len(br) < 120
    assert br.stop_reason.startswith("left the range of the tables in rudder (min -45 deg)")
    edge = [sp for sp in br.special_points if sp.kind == "table-range"]
    assert len(edge) == 1
    sp = edge[0]
    assert math.degrees(sp.controls["rudder"]) == pytest.approx(-45.0, abs=1e-6)  # located
    assert sp.mu == pytest.approx(50.94, abs=0.01)  # measured 50.9396 ft/s
    assert math.degrees(sp.outputs["alpha"]) == pytest.approx(57.59, abs=0.05)
    # the 'fold' that used to be reported here lies past the edge (rudder -48 deg): dropped
    assert not [p for p in br.special_points if p.kind == "fold"]
    # the thrust limit before it stays (measured 73.08 ft/s, alpha 31.2 deg)
    lim = [p for p in br.special_points if p.kind == "actuator-limit" and "thrust" in p.label()]
    assert lim and lim[0].mu == pytest.approx(73.08, abs=0.05)


def test_gtm_degenerate_direction_stops_without_table_events(gtm_tables):
    br = continue_trim(
        gtm_tables, level(100.0), "V", (30.0, 130.0), direction=-1, stop_at_table_edges=False
    )
    assert br.stop_reason.startswith("degenerate direction at V=50.939")
    assert "runs along rudder" in br.stop_reason
    assert len(br) < 120
    # the last point is just past the edge: the rudder moved a step beyond -45 deg, nothing else
    assert math.degrees(br.controls["rudder"][-1]) < -45.0


@pytest.mark.parametrize("method", ["nrs", "natural"])
def test_parameter_stepping_methods_stop_with_the_same_reason(gtm_tables, method):
    """The paper's method (NRS) and natural steps cannot step along the rudder at fixed V:
    their steps fail at the last point before 50.94 ft/s. The reason is the dead direction
    (probed along the tangent just beyond that point), as for the arclength methods, instead
    of a failed corrector or a 'fold'."""
    br = continue_trim(gtm_tables, level(100.0), "V", (30.0, 130.0), direction=-1,
                       stop_at_table_edges=False, method=method)  # fmt: skip
    assert br.stop_reason.startswith("degenerate direction at V=50.9"), br.stop_reason
    assert "runs along rudder" in br.stop_reason
    assert br.mu[-1] == pytest.approx(50.94, abs=0.01)  # the tables' own end (50.9396)
    lim = [p for p in br.special_points if p.kind == "actuator-limit" and "thrust" in p.label()]
    assert lim and lim[0].mu == pytest.approx(73.08, abs=0.05)
