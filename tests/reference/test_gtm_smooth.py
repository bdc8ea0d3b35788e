"""``gtm-tables-smooth``: the DesignSim tables through cubic B-splines, for continuation.

References: the DesignSim grid values (the spline interpolates them, so at every breakpoint it
equals the linear tables) and the ``gtm-tables`` branch (its special points, where the two
models must agree to the difference between a spline and a polyline through the same data).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from refdata_helpers import coefficient, deg

from upsetlab.analysis import level
from upsetlab.bifurcation.trim_branch import continue_trim


@pytest.fixture(scope="module")
def smooth():
    from upsetlab.catalog import load_model
    from upsetlab.reference import require_refdata

    require_refdata("gtm_t2")
    return load_model("gtm-tables-smooth")


def test_interpolates_the_grid_and_is_smooth_between(smooth, gtm_tables):
    lin, spl = gtm_tables.spec, smooth.spec
    assert spl.name == "gtm_tables_smooth"
    assert {c.interpolation for cs in spl.aerodynamics.coefficients.values() for c in cs} == {
        "bspline"
    }
    for a, b, el, ail, rud in ((10, 4, -10, 10, -30), (30, -12, 0, -20, 10), (55, 20, -30, 0, 0)):
        x = dict(alpha=deg(a), beta=deg(b), elevator=deg(el), aileron=deg(ail), rudder=deg(rud))
        for c in ("CX", "CY", "CZ", "Cl", "Cm", "Cn"):
            # a grid point of every table: the spline passes through the data (solve rounding)
            assert coefficient(spl, c, **x) == pytest.approx(coefficient(lin, c, **x), abs=1e-10)
    # slope of CZ in alpha on both sides of the 10 deg breakpoint: the linear table jumps,
    # the spline is continuous (its slope changes by O(h) over 2h)
    h = deg(1e-4)

    def slope(spec, a):
        return (coefficient(spec, "CZ", alpha=a + h) - coefficient(spec, "CZ", alpha=a - h)) / (
            2 * h
        )

    left, right = deg(10) - 2 * h, deg(10) + 2 * h
    assert abs(slope(lin, right) - slope(lin, left)) > 0.05  # per rad: a kink
    assert abs(slope(spl, right) - slope(spl, left)) < 1e-3


def test_level_branch_in_v_against_the_tables(smooth, gtm_tables):
    br = continue_trim(smooth, level(100.0), "V", (30.0, 130.0), direction=-1)
    sp = {k: [p for p in br.special_points if p.kind == k] for k in ("fold", "hopf")}
    thrust = [p for p in br.special_points if p.kind == "actuator-limit" and "thrust" in p.label()]
    # the thrust limit: smooth 72.84 ft/s (alpha 31.45 deg), tables 73.08 (31.24)
    assert thrust[0].mu == pytest.approx(72.84, abs=0.02)
    lin = continue_trim(gtm_tables, level(100.0), "V", (30.0, 130.0), direction=-1)
    lin_thrust = [
        p for p in lin.special_points if p.kind == "actuator-limit" and "thrust" in p.label()
    ]
    assert abs(thrust[0].mu - lin_thrust[0].mu) < 0.5  # spline vs polyline of the same data
    # the first Hopf point (a lateral pair): smooth 98.20, tables 98.52 ft/s
    assert sp["hopf"][0].mu == pytest.approx(98.20, abs=0.02)
    # on the linear tables the same crossing is only bracketed (the Jacobian jumps at the
    # breakpoints: stability-change); the smooth model locates it, with its l1
    lin_change = [p for p in lin.special_points if p.kind in ("hopf", "stability-change")]
    assert abs(sp["hopf"][0].mu - lin_change[0].mu) < 0.5
    assert sp["hopf"][0].info["criticality"] == "supercritical"
    # the smooth model folds inside the alpha 50..55 deg breakpoint interval, where the linear
    # tables only have a kink: 55.42 ft/s, alpha 52.57 deg, diagnosed as a transmission zero at
    # the origin (the lateral controls lose independence), then the branch turns and the
    # elevator reaches -30 deg, its limit and the edge of dC3_ele: an honest stop
    assert len(sp["fold"]) == 1
    fold = sp["fold"][0]
    assert fold.mu == pytest.approx(55.42, abs=0.01)
    assert math.degrees(fold.outputs["alpha"]) == pytest.approx(52.57, abs=0.02)
    assert fold.diagnosis["primary"] == "transmission-zero-at-origin"
    assert br.stop_reason.startswith("left the range of the tables in elevator (min -30 deg)")
    # the tables' branch has no fold of its own: it ends where the rudder leaves its table
    assert not [p for p in lin.special_points if p.kind == "fold"]
    assert lin.mu[-1] == pytest.approx(50.94, abs=0.01)

    # fewer stability changes on the smooth model, all of its Hopf points located; the linear
    # tables' eigenvalues jump at breakpoints: every change there is an unlocated bracket
    def changes(b):
        return [p for p in b.special_points if p.kind in ("hopf", "stability-change")]

    assert len(changes(br)) < len(changes(lin))
    assert all(p.kind == "stability-change" for p in changes(lin))
    assert all(p.converged for p in sp["hopf"])


def test_papers_method_passes_where_the_tables_stop(smooth, gtm_tables):
    # Kwatny-Chang (the paper's method) on the tables stops at a table breakpoint (95.35 ft/s
    # with its default adaptive increments; 53.93 ft/s, where the aileron (-20 deg) and rudder
    # (-30 deg) cross breakpoints, with dmu = 2); on the smooth model it reaches and locates
    # the fold
    lin = continue_trim(gtm_tables, level(100.0), "V", (30.0, 130.0), direction=-1,
                        method="kwatny-chang")  # fmt: skip
    assert "did not converge" in lin.stop_reason
    assert not [p for p in lin.special_points if p.kind == "fold"]
    br = continue_trim(smooth, level(100.0), "V", (30.0, 130.0), direction=-1,
                       method="kwatny-chang")  # fmt: skip
    folds = [p for p in br.special_points if p.kind == "fold"]
    assert len(folds) == 1 and folds[0].mu == pytest.approx(55.42, abs=0.01)
    assert folds[0].converged
    # through the alpha = 50 deg breakpoint of every table without trouble
    assert np.max(np.degrees(br.outputs["alpha"])) > 52.0
