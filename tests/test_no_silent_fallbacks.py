"""Issue 10 point 5: each former silent fallback works as documented or raises a clear error;
every result type has an integer status, a message and success."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from upsetlab.errors import ConvergenceError, InputError, ModelDefinitionError, UpsetlabWarning


@pytest.fixture(scope="module")
def gtm():
    from upsetlab.catalog import load_model

    return load_model("gtm")


@pytest.fixture(scope="module")
def gtm_trim(gtm):
    from upsetlab.analysis.motions import level
    from upsetlab.analysis.trim import trim

    return trim(gtm, level(100.0, 0.0))


def test_rate_limit_needs_time_constant():
    from upsetlab.model.spec import AircraftSpec, Effector

    with pytest.raises(ValueError, match="rate_limit: 2.0 is given without time_constant"):
        Effector(name="e", min=-1.0, max=1.0, rate_limit=2.0)
    e = Effector(name="e", min=-1.0, max=1.0, rate_limit=2.0, time_constant=0.05)
    assert e.rate_limit == 2.0
    _ = AircraftSpec  # the file path goes through the same validator (ModelDefinitionError)
    _ = ModelDefinitionError


@pytest.mark.parametrize("method", ["rk4", "RK45"])
def test_sim_event_that_raises_or_is_nan(gtm, gtm_trim, method):
    from upsetlab.sim.simulate import simulate

    def bad(t, x):
        raise ValueError("boom")

    def nan(t, x):
        return float("nan")

    x0, u = gtm_trim.sim_state(), dict(gtm_trim.controls)
    with pytest.raises(InputError, match=r"events\[0\] raised ValueError at t=0 s: boom"):
        simulate(gtm, x0, u, 1.0, events=[bad], method=method)
    with pytest.raises(InputError, match=r"events\[0\] returned nan"):
        simulate(gtm, x0, u, 1.0, events=[nan], method=method)
    # an event that works still stops the run where it changes sign
    res = simulate(gtm, x0, u, 2.0, events=[lambda t, x: t - 0.5], method=method)
    assert res.status == 1 and res.success and abs(res.time[-1] - 0.5) < 1e-6


def test_sim_status(gtm, gtm_trim):
    from upsetlab.sim.simulate import simulate

    res = simulate(gtm, gtm_trim.sim_state(), dict(gtm_trim.controls), 1.0)
    assert res.status == 0 and res.success and res.message == res.stop_reason
    assert res.to_dict()["status"] == 0
    x0 = gtm_trim.sim_state().copy()
    x0[gtm.sim.index_x["u"]] = 1e200  # leaves the model's domain at once
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = simulate(gtm, x0, dict(gtm_trim.controls), 1.0)
    assert res.status == -1 and not res.success


def test_sim_state_at_checks_convergence(gtm, gtm_trim, monkeypatch):
    from upsetlab.analysis.trim import sim_state_at

    x, u, p = gtm_trim.point
    xs = sim_state_at(gtm, x, u, p)  # converges: the engine/actuator derivatives vanish
    f = gtm.sim.jacobians(xs, u, gtm.sim.param_vector({}))[0]
    aux = [gtm.sim.index_x[k] for k in gtm.equations.aux_states]
    assert np.max(np.abs(f[aux])) < 1e-9
    if not aux:
        pytest.skip("model without auxiliary states")
    real = gtm.sim.jacobians

    def offset(xx, uu, pp):  # an auxiliary equation with no equilibrium
        fv, A, B = real(xx, uu, pp)
        fv = fv.copy()
        fv[aux[0]] = 1.0  # constant: no state makes it vanish
        A = A.copy()
        A[np.ix_(aux, aux)] = np.eye(len(aux))
        return fv, A, B

    monkeypatch.setattr(gtm.sim, "jacobians", offset)
    with pytest.raises(ConvergenceError, match="sim_state_at: the engine/actuator states"):
        sim_state_at(gtm, x, u, p)


def test_atmosphere_range_guard(gtm):
    from upsetlab.analysis.motions import level
    from upsetlab.analysis.trim import trim
    from upsetlab.model.atmosphere import ALTITUDE_RANGE, air_data, check_altitude
    from upsetlab.model.backend import NUMPY

    for model in ("us1976", "stevens-lewis"):
        lo, hi = ALTITUDE_RANGE[model]
        top = [float(v) for v in air_data(NUMPY, np.float64(hi), model)]
        for h in (hi * 1.01, 1e6):
            vals = [float(v) for v in air_data(NUMPY, np.float64(h), model)]
            assert all(np.isfinite(vals)) and vals == top  # held at the boundary
        with pytest.warns(UpsetlabWarning, match="outside the .* atmosphere's range"):
            assert not check_altitude([0.0, 2 * hi], model)
        assert check_altitude([lo, 0.0, hi], model)
    # US 1976 at its 11 km tropopause: 0.36392 kg/m^3 (NASA TM-X-74335 table)
    rho11 = float(air_data(NUMPY, np.float64(11000 / 0.3048 * 6356766 / (6356766 - 11000))).density)
    assert rho11 / (0.3048**3 / 14.59390293720636) == pytest.approx(0.36392, rel=2e-4)
    with pytest.warns(UpsetlabWarning, match="altitude of the trim"):
        trim(gtm, level(300.0, 2.0e5))


def test_unclassified_instead_of_an_unproved_transmission_zero():
    from upsetlab.bifurcation.classify import diagnose

    # clean case: G(s) = C (sI - A)^-1 B + D has a zero at s = 0, every test passes clearly
    eps, dlt = 0.5, 0.5
    A = np.diag([-1.0, -eps])
    B = np.array([[1.0], [dlt]])
    C = np.array([[1.0, 1.0]])
    D = np.array([[-1.0 - dlt / eps]])  # makes det J = 0
    d = diagnose(A, B, C, D)
    assert d.singular and d.kinds == ["transmission-zero-at-origin"]
    # marginal case: the mode at -1e-6 is almost uncontrollable ([A B] relative 1e-6, between
    # tol = 1e-7 and 100 tol): no case of Theorem 2.3 is proved
    eps, dlt = 1e-6, 1e-6
    A = np.diag([-1.0, -eps])
    B = np.array([[1.0], [dlt]])
    D = np.array([[-1.0 - dlt / eps]])
    d = diagnose(A, B, C, D)
    assert d.singular and d.kinds == ["unclassified"]
    assert "pbh_controllability" in d.summary() and "unclassified" in d.summary()


def test_status_fields_everywhere(gtm, gtm_trim):
    assert gtm_trim.status == 0 and gtm_trim.success
    assert gtm_trim.to_dict()["status"] == 0
    from upsetlab.ident.mof import mof

    rng = np.random.default_rng(0)
    x = rng.uniform(-1, 1, 200)
    fit = mof({"x": x}, 1.0 + 2.0 * x + 0.5 * x**2, ["x"], 2)
    assert fit.status == 0 and fit.success and "functions" in fit.message
    assert fit.to_dict()["status"] == 0
