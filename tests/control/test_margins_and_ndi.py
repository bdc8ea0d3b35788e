"""Normal GTM and F-16 regulators over their envelopes (margins), and the NDI structure."""

from __future__ import annotations

import numpy as np
import pytest
from control_cases import REG4

from upsetlab.bifurcation.classify import diagnose
from upsetlab.catalog import load_model
from upsetlab.control import (
    closed_loop,
    design_regulator,
    linear_structure,
    regulability,
    regulator_margins,
    schedule_report,
)


@pytest.mark.parametrize(
    ("name", "values"),
    [("gtm", np.linspace(80.0, 120.0, 5)), ("f16", np.linspace(200.0, 800.0, 7))],
)
def test_margins_and_stability_over_the_envelope(name, values):
    model = load_model(name)
    reg = design_regulator(model, {**REG4, "V": float(values[2])}, ("V", values))
    assert reg.w.size == values.size and not reg.excluded
    for pt in regulator_margins(model, reg):
        # the acceptance: >= 6 dB and >= 45 deg, each loop broken at the plant input with
        # the others closed (LQ state feedback guarantees 6 dB and 60 deg; measured 15-45 dB,
        # 66-70 deg)
        assert pt["min_gain_margin_db"] >= 6.0, pt
        assert pt["min_phase_margin_deg"] >= 45.0, pt
    rep = schedule_report(closed_loop(model, reg))
    assert rep.converged.all() and rep.stable.all()


CASES = {
    "transmission-zero-at-origin": (
        [[0.0, 1.0], [-2.0, -3.0]],
        [[0.0], [1.0]],
        [[0.0, 1.0]],
    ),
    "uncontrollable-zero-mode": ([[0.0, 0.0], [0.0, -1.0]], [[0.0], [1.0]], [[1.0, 1.0]]),
    "unobservable-zero-mode": ([[0.0, 0.0], [0.0, -1.0]], [[1.0], [1.0]], [[0.0, 1.0]]),
    "insufficient-independent-controls": (
        [[-1.0, 0.0], [0.0, -2.0]],
        [[1.0, 2.0], [0.5, 1.0]],
        [[1.0, 0.0], [0.0, 1.0]],
    ),
    "redundant-regulated-variables": (
        [[-1.0, 0.0], [0.0, -2.0]],
        [[1.0, 0.0], [0.0, 1.0]],
        [[1.0, 0.5], [2.0, 1.0]],
    ),
}  # fmt: skip  (the five systems of tests/bifurcation/test_classify.py)


@pytest.mark.parametrize("kind", list(CASES))
def test_decoupling_matrix_is_singular_where_the_diagnosis_says(kind):
    A, B, C = (np.array(m) for m in CASES[kind])
    st = linear_structure(A, B, C)
    d = diagnose(A, B, C)
    assert d.kinds == [kind]
    # C B != 0 row by row in every case: relative degree one for each output
    assert st.relative_degrees == [1] * C.shape[0]
    # the decoupling matrix of a linear system with relative degree one is C B, exactly
    np.testing.assert_array_equal(st.decoupling, C @ B)
    if kind in ("insufficient-independent-controls", "redundant-regulated-variables"):
        # cases 4 and 5: L = C B is singular (B or C rank deficient)
        assert st.singular
    else:
        # cases 1-3: L is regular and the singularity is in the zero dynamics (eig at 0)
        assert not st.singular
        assert st.zero_dynamics.size == 1 and abs(st.zero_dynamics[0]) < 1e-12
        assert st.zero_dynamics_stable is False
    # and Theorem 2.2 refuses the regulator at every one of them
    ok, why, _ = regulability(A, B, C)
    assert not ok and kind.replace("-", " ").split()[0] in why.replace("-", " ")


def test_regular_systems_have_regular_structure():
    # 1 / ((s + 1)(s + 2)) with z = x1: relative degree 2, no zero dynamics
    st = linear_structure([[0.0, 1.0], [-2.0, -3.0]], [[0.0], [1.0]], [[1.0, 0.0]])
    assert st.relative_degrees == [2] and not st.singular and st.zero_dynamics.size == 0
    # (s + 3) / ((s + 1)(s + 2)): relative degree 1, zero dynamics at -3 (minimum phase)
    st = linear_structure([[0.0, 1.0], [-2.0, -3.0]], [[0.0], [1.0]], [[3.0, 1.0]])
    assert st.relative_degrees == [1]
    assert st.zero_dynamics[0] == pytest.approx(-3.0, abs=1e-10) and st.zero_dynamics_stable


def test_aircraft_inversion_structure(gtm, stuck_regulator):
    from control_cases import STUCK

    from upsetlab.analysis.motions import SteadyMotion
    from upsetlab.analysis.trim import trim
    from upsetlab.control.ndi import aircraft_structure

    tr = trim(gtm, SteadyMotion(100.0, {"gamma": 0.0, "psi_dot": 0.0}), stuck=STUCK)
    st = aircraft_structure(gtm, tr)
    # V, gamma, psi_dot each depend on the controls in their first derivative
    assert st.relative_degrees == [1, 1, 1] and not st.singular
    # zero dynamics (8 - 3 = 5 eigenvalues) = the transmission zeros of (A, B, C)
    from upsetlab.ident.fidelity import pair_eigenvalues

    lin = tr.regulator_system()
    # paired by nearest value (sorting orders a conjugate pair by the round-off of its real
    # parts, which differ in the 14th digit between the two computations)
    zd, z = pair_eigenvalues(st.zero_dynamics, lin.zeros())
    np.testing.assert_allclose(zd, z, rtol=1e-6, atol=1e-9)
    # elevator -> flight path is non-minimum phase: a real zero near +19 1/s; inverting
    # gamma with relative degree one would make it a closed-loop pole (so LQI is the law)
    assert st.zero_dynamics_stable is False
    assert np.max(st.zero_dynamics.real) > 1.0
