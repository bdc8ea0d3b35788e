"""scripts/build_models.py's surface ramps: the mirrored corners (``_mirrored_ramp``) and the
held ramp ranges (``_ramp_box``) against the piecewise-linear functions they stand for; its
alpha blends (``_blended``) with centred pieces and per-centre widths."""

from __future__ import annotations

import dataclasses
import importlib.util
import math
import sys
from pathlib import Path

import numpy as np
import pytest

from upsetlab.model.aero import Monomial, PolynomialComponent
from upsetlab.model.aero.components import SATURATION_MARGIN
from upsetlab.model.backend import NUMPY

SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "build_models.py"


@pytest.fixture(scope="module")
def bm():
    spec = importlib.util.spec_from_file_location("build_models_under_test", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod  # dataclasses look their module up while the script runs
    try:
        spec.loader.exec_module(mod)
        yield mod
    finally:
        sys.modules.pop(spec.name, None)


def _held(comp, bm):
    """The component as the model file has it (the ramp's surface held to its range)."""
    box = {"alpha": [-0.1, 1.5], "beta": [-0.8, 0.8], "aileron": [-0.35, 0.35]}
    return PolynomialComponent.model_validate(bm._component_dict(comp, box))


def _g(alpha, beta):
    return 0.3 + 0.5 * alpha - 0.8 * beta + 1.2 * alpha * beta - 0.4 * beta**2 + 0.7 * beta**3


G_TERMS = [(0.3, {}), (0.5, {"alpha": 1}), (-0.8, {"beta": 1}), (1.2, {"alpha": 1, "beta": 1}),
           (-0.4, {"beta": 2}), (0.7, {"beta": 3})]  # fmt: skip


@pytest.mark.parametrize(("coef", "sign"), [("CY", -1.0), ("CZ", 1.0)])
@pytest.mark.parametrize("edge", [False, True])
def test_mirrored_corners_are_the_two_table_ramps(bm, coef, sign, edge):
    """``P sat + Q (r+ - r-)`` equals ``G r+ + G_- r-`` with the exact ramps ``r+ = clamp(e, 0,
    c)``, ``r- = clamp(e, -c, 0)`` and the mirror corner ``G_-(alpha, beta) = -sign G(alpha,
    -beta)``, wherever the held deflections are off their rounded bends (about 0.05 c wide)."""
    c = math.radians(10.0)
    fit = PolynomialComponent(
        name=f"{coef}_aileron+-10",
        terms=[Monomial(coefficient=k * c, powers=p) for k, p in G_TERMS],
    )  # fitted to G * |c|; fmt: skip
    comps = [_held(k, bm) for k in bm._mirrored_ramp(fit, "aileron", c, sign, edge)]
    assert len(comps) == 3  # both beta parities are present
    rng = np.random.default_rng(1)
    n = 400
    a, b = rng.uniform(-0.1, 1.5, n), rng.uniform(-0.8, 0.8, n)
    m = 0.06 * c  # the bends' half-width, with margin
    e = rng.uniform(3 * m, c - 3 * m, n) * np.where(np.arange(n) % 2, 1.0, -1.0)
    if edge:  # the edge corner's outer bend is beyond the range: exact up to the limit
        e[:5], e[5:10] = -c, c
    env = {"alpha": a, "beta": b, "aileron": e}
    model = sum(np.broadcast_to(k.evaluate(NUMPY, env), (n,)) for k in comps)
    exact = _g(a, b) * np.clip(e, 0.0, c) + (-sign) * _g(a, -b) * np.clip(e, -c, 0.0)
    if not edge:
        keep = np.abs(np.abs(e) - c) > 3 * m  # the inner corner is rounded about c itself
        model, exact = model[keep], exact[keep]
    # the held ramp of the other sign is within 2 m exp(-4) of zero here
    assert np.max(np.abs(model - exact)) <= 2e-3 * c * np.max(np.abs(_g(a, b)))


def test_ramp_box_asymptotes(bm):
    """The held ramp runs from 0 to the corner: the hold's asymptotes ``lo - M w`` and
    ``hi + M w`` (``w = hi - lo``, ``M`` the margin) are 0 and the corner (inner corner), and
    for an edge corner the held deflection is the identity up to the corner."""
    c = 0.35
    lo, hi = bm._ramp_box(c)
    w = hi - lo
    assert lo - SATURATION_MARGIN * w == pytest.approx(0.0, abs=1e-15)
    assert hi + SATURATION_MARGIN * w == pytest.approx(c, rel=1e-14)
    lo, hi = bm._ramp_box(-c, edge=True)
    assert lo == -c  # identity down to the limit
    assert hi + SATURATION_MARGIN * (hi - lo) == pytest.approx(0.0, abs=1e-15)


# centres dense at a sharp bend (alpha 0.3 rad), sparse elsewhere, as the GTM's CX/Cm centres
CENTERS = [-0.1, 0.1, 0.2, 0.25, 0.3, 0.35, 0.4, 0.6, 0.9, 1.2, 1.5]


def _bend(alpha, beta):
    return np.tanh(8 * (alpha - 0.3)) * (1 + 0.5 * beta**2) + 0.3 * np.sin(5 * alpha) * beta


def test_local_widths_follow_the_neighbours(bm):
    """``local_widths``: each centre's width is ``blend_width`` times the mean of its gaps to
    its neighbours (the end centres: their one gap); on uniform centres, the uniform width."""
    plan = dataclasses.replace(bm.PLANS["gtm_gauss"], local_widths=True, blend_width=0.5)
    w = bm._blend_widths(CENTERS, plan)
    assert w[0] == pytest.approx(0.5 * 0.2, rel=1e-14)
    assert w[4] == pytest.approx(0.5 * 0.05, rel=1e-14)  # 0.3: gaps 0.05 and 0.05
    assert w[7] == pytest.approx(0.5 * 0.5 * (0.2 + 0.3), rel=1e-14)
    assert w[-1] == pytest.approx(0.5 * 0.3, rel=1e-14)
    uniform = list(np.linspace(0.0, 1.0, 6))
    ref = bm._blend_widths(uniform, dataclasses.replace(plan, local_widths=False))
    assert bm._blend_widths(uniform, plan) == pytest.approx([ref] * 6, rel=1e-12)


@pytest.mark.parametrize(
    ("centered", "local", "blend"),
    [(False, False, "gaussian"), (True, False, "gaussian"), (True, True, "gaussian"),
     (True, False, "compact")],
)  # fmt: skip
def test_blended_fit_meets_its_budget(bm, centered, local, blend):
    """A tanh bend and a beta-odd sine, blended in alpha (cubic pieces): on held-out points the
    fit is within its training budget (0.002, 0.2 % of the function's rms ~1), whether the
    pieces are centred or expanded and the widths uniform or local; centred pieces store
    each selected term once (fewer terms than the raw expansion of the same selection). With
    compact weights (two pieces at a time) the same budget holds."""
    rng = np.random.default_rng(0)
    a, b = rng.uniform(-0.1, 1.5, 4000), rng.uniform(-0.6, 0.6, 4000)
    data = {"alpha": a, "beta": b, "z": _bend(a, b)}
    plans = {
        c: dataclasses.replace(bm.PLANS["gtm_gauss"], blend_centers=CENTERS, centered=c,
                               local_widths=local and c, beta_weight=0.0, part_centers={},
                               blend=blend)
        for c in (False, centered)
    }  # fmt: skip
    orders = {"alpha": 3, "beta": 2}
    comps = {c: bm._blended(data, ["alpha", "beta"], orders, None, 0.002, p, "CZ_static")
             for c, p in plans.items()}  # fmt: skip
    comp = comps[centered]
    assert comp.centered is centered and comp.blend == blend
    assert (comp.widths is not None) is (local and centered)
    at, bt = rng.uniform(-0.1, 1.5, 2000), rng.uniform(-0.6, 0.6, 2000)
    pred = comp.evaluate(NUMPY, {"alpha": at, "beta": bt})
    assert np.sqrt(np.mean((pred - _bend(at, bt)) ** 2)) <= 0.002
    if centered:
        n = {c: sum(len(p) for p in k.pieces) for c, k in comps.items()}
        assert n[True] < n[False]


def test_plan_hold_reaches_the_held_components(bm):
    """``Plan.hold`` is the hold of every component that holds an input (``_component_dict``);
    components that hold nothing keep the default."""
    box = {"alpha": [-0.1, 1.5], "beta": [-0.8, 0.8]}
    cubic = PolynomialComponent(name="CZ_static", terms=[
        Monomial(coefficient=1.0, powers={"alpha": 3})])  # fmt: skip
    linear = PolynomialComponent(name="CZ_q_hat", terms=[
        Monomial(coefficient=1.0, powers={"q_hat": 1})])  # fmt: skip
    held = PolynomialComponent.model_validate(bm._component_dict(cubic, box, "rational"))
    assert held.hold == "rational" and held.saturation == {"alpha": [-0.1, 1.5]}
    free = PolynomialComponent.model_validate(bm._component_dict(linear, box, "rational"))
    assert free.hold == "tanh" and not free.saturation
