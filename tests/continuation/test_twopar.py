"""Two-parameter continuation: cusp fold curve, ab cusp and Bogdanov-Takens points."""

from __future__ import annotations

import numpy as np

from upsetlab.continuation import continuation, continuation2
from upsetlab.continuation import examples as ex

R = ex.REFERENCE


def test_cusp_fold_curve():
    b = continuation(ex.cusp, [0.0], 0.0, (-1, 1), args=(1.0,))
    f = b.points("fold")[0]
    c = continuation2(ex.cusp, f, (-3, 3), (-1, 3), args=(1.0,), mu2_index=0, direction=-1)
    # every point on 27 mu^2 = 4 lambda^3 to round-off (Newton-converged points)
    assert np.max(np.abs(27 * c.mu**2 - 4 * c.mu2**3)) < 1e-10
    cp = c.points("cusp")
    assert len(cp) == 1 and cp[0].converged
    assert abs(cp[0].mu) < 1e-12 and abs(cp[0].mu2) < 1e-12  # exact cusp at the origin


def test_ab_fold_and_hopf_curves_reach_cusp_and_bt():
    b = continuation(ex.ab, [0, 0], 0.0, (0, 0.25), args=(17.0, 3.0))
    lp = max(b.points("fold"), key=lambda p: p.mu)
    hb = min(b.points("hopf"), key=lambda p: p.mu)
    down = continuation2(ex.ab, lp, (0, 0.3), (10, 25), args=(17.0, 3.0), mu2_index=0, direction=-1)
    up = continuation2(ex.ab, lp, (0, 0.3), (10, 25), args=(17.0, 3.0), mu2_index=0, direction=1)
    cp = down.points("cusp")[0]
    p2c, p1c = R["ab_cusp"]
    assert abs(cp.mu2 - p2c) <= 1e-9 * p2c and abs(cp.mu - p1c) <= 1e-9 * p1c
    bt = up.points("bogdanov-takens")[0]
    p2b, p1b = R["ab_bt"]
    assert abs(bt.mu2 - p2b) <= 1e-9 * p2b and abs(bt.mu - p1b) <= 1e-9 * p1b
    hcurve = continuation2(
        ex.ab, hb, (0, 0.3), (10, 25), args=(17.0, 3.0), mu2_index=0, direction=1
    )
    bt2 = hcurve.points("bogdanov-takens")[0]
    assert abs(bt2.mu2 - p2b) <= 1e-9 * p2b and abs(bt2.mu - p1b) <= 1e-9 * p1b
    assert abs(bt2.data["kappa"]) < 1e-10  # omega^2 -> 0 at BT
