"""The reference specs evaluate identically with the CasADi and NumPy backends."""

from __future__ import annotations

import numpy as np
import pytest

from upsetlab.model.backend import CASADI, NUMPY
from upsetlab.model.spec import FLIGHT_INPUTS
from upsetlab.reference import f16_stevens_lewis, gtm_designsim, nesc_brick


@pytest.mark.parametrize("build", [f16_stevens_lewis, gtm_designsim, lambda: nesc_brick(True)])
def test_casadi_matches_numpy(refdata, build):
    import casadi as ca

    spec = build()
    names = list(FLIGHT_INPUTS) + [e.name for e in spec.effectors]
    rng = np.random.default_rng(1)
    for _ in range(3):
        point = {n: float(rng.uniform(-0.3, 0.6)) for n in names}
        point.update(p_hat=0.01, q_hat=0.002, r_hat=-0.01, airspeed=100.0)
        env = {k: np.asarray(v) for k, v in point.items()}
        for c, comps in spec.aerodynamics.coefficients.items():
            a = sum(float(comp.evaluate(NUMPY, env)) for comp in comps)
            b = sum(float(ca.DM(comp.evaluate(CASADI, dict(point)))) for comp in comps)
            assert a == pytest.approx(b, abs=1e-10), c
