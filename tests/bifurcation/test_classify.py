"""Control-bifurcation diagnosis on small systems built to have each degeneracy (Thm 2.3)."""

from __future__ import annotations

import numpy as np
import pytest

from upsetlab.bifurcation.classify import diagnose

CASES = {
    # G(s) = s / ((s + 1)(s + 2)): minimal, zero at s = 0
    "transmission-zero-at-origin": (
        [[0.0, 1.0], [-2.0, -3.0]], [[0.0], [1.0]], [[0.0, 1.0]],
    ),
    # mode 1 (eigenvalue 0) is not reached by B; C sees both modes
    "uncontrollable-zero-mode": ([[0.0, 0.0], [0.0, -1.0]], [[0.0], [1.0]], [[1.0, 1.0]]),
    # mode 1 (eigenvalue 0) is reached by B but C does not see it
    "unobservable-zero-mode": ([[0.0, 0.0], [0.0, -1.0]], [[1.0], [1.0]], [[0.0, 1.0]]),
    # two controls with the same effect
    "insufficient-independent-controls": (
        [[-1.0, 0.0], [0.0, -2.0]], [[1.0, 2.0], [0.5, 1.0]], [[1.0, 0.0], [0.0, 1.0]],
    ),
    # two regulated variables that are the same measurement
    "redundant-regulated-variables": (
        [[-1.0, 0.0], [0.0, -2.0]], [[1.0, 0.0], [0.0, 1.0]], [[1.0, 0.5], [2.0, 1.0]],
    ),
}  # fmt: skip


@pytest.mark.parametrize("kind", list(CASES))
def test_each_degeneracy_is_named(kind):
    A, B, C = (np.array(m) for m in CASES[kind])
    d = diagnose(A, B, C)
    assert d.singular
    assert d.kinds == [kind]
    # the smallest singular value of J is zero to rounding
    assert d.tests["J"] < 1e-14
    assert d.summary()
    assert d.to_dict()["primary"] == kind


def test_regular_point_is_not_a_bifurcation():
    A = np.array([[0.0, 1.0], [-2.0, -3.0]])
    d = diagnose(A, [[0.0], [1.0]], [[1.0, 0.0]])  # 1/((s+1)(s+2)): no zero
    assert not d.singular and d.kinds == []
    assert "regular" in d.summary()


def test_null_vectors_name_the_pieces():
    A, B, C = (np.array(m) for m in CASES["insufficient-independent-controls"])
    d = diagnose(A, B, C, state_names=["alpha", "q"], control_names=["elevator", "flap"],
                 output_names=["V", "gamma"])  # fmt: skip
    # right null vector: x = 0, B u = 0 with u ~ [2, -1] / sqrt(5)
    assert set(d.right_null["controls"]) == {"elevator", "flap"}
    ratio = d.right_null["controls"]["elevator"] / d.right_null["controls"]["flap"]
    assert ratio == pytest.approx(-2.0, rel=1e-10)
    assert "elevator" in d.summary() and "flap" in d.summary()


def test_scaling_decides_nothing_for_exact_degeneracies_but_matters_for_near_ones():
    A, B, C = (np.array(m) for m in CASES["transmission-zero-at-origin"])
    d = diagnose(A * 1.0, B * 1e3, C, state_scale=[1.0, 1.0], control_scale=[1e-3])
    assert d.kinds == ["transmission-zero-at-origin"]
    # a nearly singular J in badly scaled units is regular after scaling
    A2 = np.array([[-1.0, 0.0], [0.0, -2.0]])
    B2 = np.array([[1e-9], [0.0]])
    C2 = np.array([[1.0, 0.0]])
    assert diagnose(A2, B2, C2).singular
    assert not diagnose(A2, B2, C2, control_scale=[1e9]).singular


def test_non_square_is_refused():
    from upsetlab.errors import InputError

    with pytest.raises(InputError, match="2 free controls but 1 regulated"):
        diagnose(np.eye(2), np.eye(2), [[1.0, 0.0]])
