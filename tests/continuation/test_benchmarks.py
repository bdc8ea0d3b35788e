"""Special points of the public benchmark set (../shared/reference/continuation_benchmarks.md).

Tolerances: the reference values are "recomputed/exact" to 12+ digits, and every special
point is located by Newton on its defining system, so 1e-9 relative is the acceptance
requirement (the solves reach ~1e-14; 1e-9 leaves room for the 12-13 digits printed in the
reference).  Values quoted to fewer digits in the reference get a tolerance at their last
digit, stated where used.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from upsetlab.continuation import continuation, switch_branch
from upsetlab.continuation import examples as ex

R = ex.REFERENCE
REL = 1e-9  # acceptance: located to 1e-9 relative of the recomputed values
BOTH = ["arclength", "kwatny-chang"]


def mus(branch, kind):
    return sorted(p.mu for p in branch.points(kind) if p.converged)


def assert_found(found, expected, rel=REL):
    for e in expected:
        assert any(abs(f - e) <= rel * abs(e) for f in found), (e, found)


@pytest.mark.parametrize("method", BOTH)
def test_cusp_folds(method):
    up = continuation(ex.cusp, [0.0], 0.0, (-1, 1), method=method, args=(1.0,))
    down = continuation(ex.cusp, [0.0], 0.0, (-1, 1), method=method, args=(1.0,), direction=-1)
    assert up.stop_reason.startswith("reached")
    assert_found(mus(up, "fold") + mus(down, "fold"), [R["cusp"]["fold_mu"], -R["cusp"]["fold_mu"]])
    f = up.points("fold")[0]
    assert abs(f.y[0] + R["cusp"]["fold_x"]) <= REL * R["cusp"]["fold_x"]


@pytest.mark.parametrize("method", BOTH)
def test_ab_p2_17(method):
    b = continuation(ex.ab, [0, 0], 0.0, (0, 0.25), method=method, args=(17.0, 3.0))
    assert b.stop_reason.startswith("reached mu_range end")
    assert_found(mus(b, "fold"), R["ab17"]["fold"])
    if method == "arclength":
        assert_found(mus(b, "hopf"), R["ab17"]["hopf"])
        hb = sorted(b.points("hopf"), key=lambda p: p.mu)
        # omega quoted to 10 significant digits in the reference
        for p, om in zip(hb, R["ab17"]["hopf_omega"], strict=True):
            assert abs(p.data["omega"] - om) <= 1e-8 * om
        # l1 quoted to 9 significant digits (Kuznetsov normalisation)
        for p, l1 in zip(hb, R["ab17"]["hopf_l1"], strict=True):
            assert abs(p.data["l1"] - l1) <= 1e-7 * abs(l1)


@pytest.mark.parametrize("method", BOTH)
def test_ab_p2_18(method):
    b = continuation(ex.ab, [0, 0], 0.0, (0, 0.25), method=method, args=(18.0, 3.0))
    assert_found(mus(b, "fold"), R["ab18"]["fold"])
    assert_found(mus(b, "hopf"), R["ab18"]["hopf"])


def test_ab_p2_14_lyapunov():
    b = continuation(ex.ab, [0, 0], 0.0, (0, 0.4), args=(14.0, 3.0))
    hb = sorted(b.points("hopf"), key=lambda p: p.mu)
    assert_found([p.mu for p in hb], R["ab14"]["hopf"])
    for p, l1 in zip(hb, R["ab14"]["hopf_l1"], strict=True):
        assert abs(p.data["l1"] - l1) <= 1e-7 * abs(l1)  # 9 digits quoted
    assert hb[0].data["criticality"] == "subcritical"
    assert hb[1].data["criticality"] == "supercritical"


def test_lorenz_bp_and_hopf():
    b = continuation(ex.lorenz, [0, 0, 0], 0.5, (0, 30.0))
    assert_found(mus(b, "branch-point"), [1.0])
    bp = b.points("branch-point")[0]
    b2 = switch_branch(b, bp, direction=1, mu_range=(0, 30))
    hb = b2.points("hopf")
    assert_found([p.mu for p in hb], [470 / 19])
    p = hb[0]
    assert abs(abs(p.y[0]) - 7.95601945787) <= 1e-10 * 7.96  # 12 digits quoted
    assert abs(p.data["omega"] - R["lorenz"]["omega"]) <= REL * R["lorenz"]["omega"]
    # l1 quoted to 9 digits, |q| = 1 normalisation
    assert abs(p.data["l1"] - R["lorenz"]["l1"]) <= 1e-7 * R["lorenz"]["l1"]


@pytest.mark.parametrize("method", BOTH)
def test_bratu_fd_fold(method):
    b = continuation(
        ex.bratu_fd, np.zeros(49), 0.0, (0, 4.0), method=method, options={"max_steps": 120}
    )
    # lambda_c^h = 3.513099390884 quoted to 13 digits
    assert_found(mus(b, "fold"), [R["bratu51"]["fold"]], rel=1e-11)


@pytest.mark.parametrize("method", BOTH)
def test_enz(method):
    b = continuation(
        ex.enz,
        [0, 0],
        0.0,
        (0, 40.0),
        method=method,
        options={"ds_max": 1.0} if method == "arclength" else None,
    )
    assert_found(mus(b, "fold"), R["enz"]["fold_sym"])
    assert_found(mus(b, "branch-point"), R["enz"]["bp_sym"])


def test_enz_asymmetric_branch():
    b = continuation(ex.enz, [0, 0], 0.0, (0, 40.0), options={"ds_max": 1.0})
    bp = [p for p in b.points("branch-point") if abs(p.mu - 22.18) < 0.1][0]
    b2 = switch_branch(b, bp, direction=1, mu_range=(0, 40), options={"ds_max": 0.5})
    assert_found(mus(b2, "fold"), R["enz"]["fold_asym"])


def test_pp2():
    b = continuation(ex.pp2, [0, 0], 0.0, (0, 1.0))
    assert_found(mus(b, "branch-point"), [0.6])
    bp = b.points("branch-point")[0]
    b2 = switch_branch(b, bp, direction=-1, mu_range=(0, 1.0))
    assert_found(mus(b2, "fold"), [R["pp2"]["fold"]])
    assert_found(mus(b2, "branch-point"), [R["pp2"]["bp"][1]])
    bp2 = [p for p in b2.points("branch-point") if abs(p.mu - 0.8219) < 1e-3][0]
    b3 = switch_branch(b2, bp2, direction=-1, mu_range=(0, 1.0))
    assert_found(mus(b3, "hopf"), [R["pp2"]["hopf"]])


@pytest.mark.parametrize("method", BOTH)
def test_brusselator3_turning_points(method):
    y0 = [1.446, 2.744, 3.11, 2.54, 1.446, 2.744]
    b = continuation(
        ex.brusselator3,
        y0,
        1.435,
        (0.0, 2.0),
        method=method,
        direction=-1,
        options={"max_steps": 400},
    )
    assert_found(mus(b, "fold"), R["brusselator3"]["fold"])


@pytest.mark.parametrize("A", [1.0, 2.0])
def test_brusselator_lyapunov(A):
    b = continuation(ex.brusselator, [A, 1.0], 1.0, (0.5, 1.0 + A * A + 1.0), args=(A,))
    hb = b.points("hopf")
    assert len(hb) == 1
    assert abs(hb[0].mu - (1 + A * A)) <= REL * (1 + A * A)
    assert abs(hb[0].data["omega"] - A) <= REL * A
    assert abs(hb[0].data["l1"] - R["brusselator"]["l1"][A]) <= 1e-9


def test_natural_stops_at_first_fold():
    b = continuation(ex.ab, [0, 0], 0.0, (0, 0.25), method="natural", args=(17.0, 3.0))
    assert b.stop_reason.startswith("fold: no solution beyond mu=")
    # stopped within the last increment before the first fold 0.1219011608108
    assert 0.1219011608108 - 1e-3 < b.mu[-1] <= 0.1219011608108
    b = continuation(ex.cusp, [0.0], 0.0, (-1, 1), method="natural", args=(1.0,))
    assert b.stop_reason.startswith("fold")
    assert abs(b.mu[-1] - R["cusp"]["fold_mu"]) < 1e-3


def test_nrs_passes_folds():
    b = continuation(ex.ab, [0, 0], 0.0, (0, 0.25), method="nrs", args=(17.0, 3.0))
    assert b.stop_reason.startswith("reached")
    assert_found(mus(b, "fold"), R["ab17"]["fold"])


def test_fold_coefficient_cusp():
    # x' = mu + x - x^3 at x = -1/sqrt(3): F_xx = -6x = 2 sqrt(3); a = F_xx/2 up to sign of q
    b = continuation(ex.cusp, [0.0], 0.0, (-1, 1), args=(1.0,))
    a = b.points("fold")[0].data["a"]
    assert abs(abs(a) - math.sqrt(3)) <= 1e-12
