"""Hopf detection by eigenvalue counts and the first Lyapunov coefficient (issue 10).

l1 is checked against closed forms (Kuznetsov's normalisation <q, q> = 1, <p, q> = 1):

* the Hopf normal form x' = mu x - w y + a r^2 x - b r^2 y, y' = w x + mu y + b r^2 x + a r^2 y
  (r^2 = x^2 + y^2): with q = (1, -i)/sqrt(2), C(q, q, qbar) = 4 a q, so l1 = 2 a / w
  (Kuznetsov, Elements of Applied Bifurcation Theory, 3rd ed., (3.20));
* the same plane coupled to a stable direction, x' = ... + x z, y' = ... + y z,
  z' = -lam z + r^2: only the A^-1 term of (5.39) contributes, B(q, qbar) = (0, 0, 2),
  A^-1 B = (0, 0, -2/lam), so l1 = 2 / (lam w);
* the Brusselator x' = a - (b + 1) x + x^2 y, y' = b x - x^2 y at b = 1 + a^2 (omega = a):
  l1 = -(a^2 + 2) / (2 a (1 + 2 a^2)), derived independently with the planar formula of
  Guckenheimer & Holmes (3.4.11) in SymPy after the change to coordinates
  xi = 2 (Re z, Im z) with x = z q + conj(z q), which turns GH's coefficient a_GH into
  l1 = 4 a_GH / omega (checked on the normal form: a_GH = a/2 there);
* van der Pol x' = y, y' = -x + (mu - x^2) y at mu = 0: a_GH = -1/8, so l1 = -1/4.

The tolerance 1e-8 relative is the issue's acceptance; exact CasADi derivatives and a Hopf
point located to ~1e-12 give errors near 1e-13.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from upsetlab.continuation import VectorField, continuation, lyapunov_coefficient
from upsetlab.stability import count_unstable

REL = 1e-8  # the acceptance for l1 against closed forms


def normal_form(y, mu, w, a, b):
    r2 = y[0] ** 2 + y[1] ** 2
    return [
        mu * y[0] - w * y[1] + a * r2 * y[0] - b * r2 * y[1],
        w * y[0] + mu * y[1] + b * r2 * y[0] + a * r2 * y[1],
    ]


def coupled(y, mu, w, lam):
    r2 = y[0] ** 2 + y[1] ** 2
    return [
        mu * y[0] - w * y[1] + y[0] * y[2],
        w * y[0] + mu * y[1] + y[1] * y[2],
        -lam * y[2] + r2,
    ]


def brusselator(y, b, a):
    return [a - (b + 1) * y[0] + y[0] ** 2 * y[1], b * y[0] - y[0] ** 2 * y[1]]


def vdp(y, mu):
    return [y[1], -y[0] + (mu - y[0] ** 2) * y[1]]


def _hopf(br):
    hb = br.points("hopf")
    assert len(hb) == 1, br.special_points
    return hb[0]


@pytest.mark.parametrize(("w", "a", "b"), [(1.3, -0.7, 0.4), (0.5, 0.25, -2.0)])
def test_normal_form_l1(w, a, b):
    # the trivial branch y = 0 is degenerate for arclength only at mu where F_y is singular:
    # never here (eigenvalues mu +- i w)
    br = continuation(normal_form, [0.0, 0.0], -1.0, (-1.0, 1.0), args=(w, a, b))
    h = _hopf(br)
    assert abs(h.mu) < 1e-12
    assert abs(h.data["omega"] - w) <= 1e-12 * w
    l1_exact = 2 * a / w
    assert abs(h.data["l1"] - l1_exact) <= REL * abs(l1_exact)
    assert h.data["criticality"] == ("supercritical" if a < 0 else "subcritical")
    assert h.converged and h.data["located"]


def test_coupled_centre_manifold_term():
    w, lam = 0.8, 2.5
    br = continuation(coupled, [0.0, 0.0, 0.0], -0.5, (-0.5, 0.5), args=(w, lam))
    h = _hopf(br)
    l1_exact = 2.0 / (lam * w)
    assert abs(h.data["l1"] - l1_exact) <= REL * l1_exact
    assert h.data["criticality"] == "subcritical"


@pytest.mark.parametrize("a", [1.0, 1.5, 2.0])
def test_brusselator_l1(a):
    # equilibrium (a, b/a) for every b; Hopf at b = 1 + a^2 with omega = a
    b0 = 1.0
    br = continuation(brusselator, [a, b0 / a], b0, (b0, 1 + a**2 + 1.0), args=(a,))
    h = _hopf(br)
    assert abs(h.mu - (1 + a**2)) <= 1e-10 * (1 + a**2)
    assert abs(h.data["omega"] - a) <= 1e-10 * a
    l1_exact = -(a**2 + 2) / (2 * a * (1 + 2 * a**2))
    assert abs(h.data["l1"] - l1_exact) <= REL * abs(l1_exact)


def test_van_der_pol_l1():
    br = continuation(vdp, [0.0, 0.0], -0.5, (-0.5, 0.5))
    h = _hopf(br)
    assert abs(h.data["l1"] + 0.25) <= REL * 0.25
    assert h.data["criticality"] == "supercritical"


def test_vector_field_l1_uses_f_not_the_scaled_equations():
    """With stability=VectorField, A and l1 come from f (not from F, here rows rescaled)."""
    a = 1.5

    def F(y, b):
        f = brusselator(y, b, a)
        return [10.0 * f[0], 0.1 * f[1]]  # same equilibria, other Jacobian

    vf = VectorField(lambda x, y, b: brusselator(x, b, a), lambda y, b: [y[0], y[1]], 2)
    br = continuation(F, [a, 1.0 / a], 1.0, (1.0, 4.25), stability=vf)
    h = _hopf(br)
    l1_exact = -(a**2 + 2) / (2 * a * (1 + 2 * a**2))
    assert abs(h.data["omega"] - a) <= 1e-10 * a
    assert abs(h.data["l1"] - l1_exact) <= REL * abs(l1_exact)
    # with the default stability (dF/dy of the rescaled F) the Hopf point moves away
    br2 = continuation(F, [a, 1.0 / a], 1.0, (1.0, 4.25))
    assert all(abs(p.mu - (1 + a**2)) > 1e-3 for p in br2.points("hopf"))


def test_lyapunov_coefficient_pure_function():
    """The bare formula on the normal form's multilinear forms (no continuation)."""
    w, a = 2.0, -0.3
    A = np.array([[0.0, -w], [w, 0.0]])

    def B(u, v):
        return np.zeros(2, dtype=complex)

    def C(u, v, x):
        # third derivative of a |x|^2 x (rotation part omitted: it does not enter l1)
        return a * 2 * ((u @ v) * x + (u @ x) * v + (v @ x) * u)

    assert abs(lyapunov_coefficient(A, B, C, w) - 2 * a / w) <= 1e-14


def test_neutral_saddle_is_not_a_hopf_point():
    """lambda = 1 and mu - 1: at mu = 0 a neutral saddle (lambda_1 + lambda_2 = 0), where the
    bialternate test function vanishes; the unstable count stays 1: no Hopf, no bracket."""

    def f(y, mu):
        return [y[0] + y[1] ** 2, (mu - 1.0) * y[1] + y[0] ** 2]

    br = continuation(f, [0.0, 0.0], -1.0, (-1.0, 0.9))
    counts = {count_unstable(e) for e in br.eigenvalues}
    assert counts == {(1, 0)}
    assert not br.points("hopf") and not br.points("stability-change")


def test_failed_location_is_not_a_hopf_point(monkeypatch):
    """A bracket whose Hopf Newton solve fails (forced here) is reported as a
    stability-change (converged False, counts either side), never as a hopf."""
    import upsetlab.continuation.core as core

    monkeypatch.setattr(core, "locate_hopf", lambda *a, **k: None)
    a = 1.0
    br = continuation(brusselator, [a, 1.0], 1.0, (1.0, 3.0), args=(a,))
    assert not br.points("hopf")
    (sc,) = br.points("stability-change")
    assert not sc.converged and sc.data["located"] is False
    assert sc.data["n_unstable"] == [0, 2] and sc.data["n_unstable_complex"] == [0, 2]
    assert 1.0 < sc.mu < 3.0
    assert "no Hopf point was located" in sc.data["message"]


def test_every_hopf_changes_the_unstable_count_by_two():
    """ab p2=17 (two Hopf points; one followed by a collision in the same step): every
    reported Hopf point has omega > 0, a converged location, l1, and the counts of unstable
    eigenvalues on either side differ by two."""
    from upsetlab.continuation import examples as ex

    br = continuation(ex.ab, [0, 0], 0.0, (0, 0.25), args=(17.0, 3.0))
    hb = br.points("hopf")
    assert len(hb) == 2
    for h in hb:
        assert h.converged and h.data["omega"] > 0 and h.data["l1"] is not None
        assert math.isfinite(h.data["l1"])
        nu = h.data["n_unstable"]
        assert abs(nu[1] - nu[0]) == 2, nu


def two_pairs(y, mu):
    """Two planar Hopf normal forms side by side (Kuznetsov's l1 = 2 a / w, a = -1 for both):
    a pair 0.2 (mu - 0.75) +- 1i, crossing at mu = 0.75 (l1 = -2), and a pair
    3 (mu - 1) +- 2i, crossing at mu = 1 (l1 = -1)."""
    r1 = y[0] ** 2 + y[1] ** 2
    r2 = y[2] ** 2 + y[3] ** 2
    a1, a2 = 0.2 * (mu - 0.75), 3 * (mu - 1)
    return [
        a1 * y[0] - y[1] - r1 * y[0],
        y[0] + a1 * y[1] - r1 * y[1],
        a2 * y[2] - 2 * y[3] - r2 * y[2],
        2 * y[2] + a2 * y[3] - r2 * y[3],
    ]


def test_hopf_of_a_pair_that_is_not_the_nearest_the_axis():
    """In the step that brackets the second crossing (mu 0.9 -> 1.1, real parts -0.3 -> 0.3)
    the other pair (0.03 -> 0.07) is nearest the axis at both ends; the Hopf Newton from it
    converges to its own crossing at 0.75, outside the step. The crossing pair, matched by
    frequency across the step, is located (it used to be reported as an unlocated
    "stability-change")."""
    b = continuation(two_pairs, [0, 0, 0, 0], 0.0, (0.0, 2.0))
    i = int(np.searchsorted(b.mu, 1.0))
    assert b.mu[i - 1] == pytest.approx(0.9) and b.mu[i] == pytest.approx(1.1)  # the case
    assert [p.mu for p in b.special_points if p.kind == "stability-change"] == []
    hopf = sorted(b.points("hopf"), key=lambda p: p.mu)
    assert len(hopf) == 2 and all(p.converged for p in hopf)
    # exact: the real parts vanish at mu = 0.75 and 1 with omega = 1 and 2
    for p, mu, om, l1 in zip(hopf, (0.75, 1.0), (1.0, 2.0), (-2.0, -1.0), strict=True):
        assert p.mu == pytest.approx(mu, abs=1e-12)
        assert p.data["omega"] == pytest.approx(om, rel=1e-12)
        assert p.data["l1"] == pytest.approx(l1, rel=REL)
