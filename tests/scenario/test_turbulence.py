"""Dryden turbulence: specified spectra and variances, MIL-F-8785C parameters, seeds."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.signal import welch

from upsetlab.errors import InputError
from upsetlab.scenario.turbulence import (
    KT,
    POE_SIGMA,
    DrydenTurbulence,
    dryden_parameters,
)


def test_low_altitude_parameters_follow_the_specification_formulas():
    # MIL-F-8785C, h = 500 ft, W20 = 30 kt: sigma_w = 0.1 W20, L_w = h,
    # sigma_u = sigma_w / (0.177 + 0.000823 h)^0.4, L_u = h / (0.177 + 0.000823 h)^1.2
    p = dryden_parameters(500.0, severity="moderate")
    k = 0.177 + 0.000823 * 500.0  # 0.5885
    assert p.sigma_w == pytest.approx(3.0 * KT, rel=1e-12)  # 0.1 * 30 kt
    assert p.sigma_u == pytest.approx(3.0 * KT / k**0.4, rel=1e-12)
    assert p.L_w == 500.0
    assert p.L_u == pytest.approx(500.0 / k**1.2, rel=1e-12)
    assert p.L_u == pytest.approx(944.66, abs=0.01)  # 500 / exp(1.2 ln 0.5885), by hand


def test_high_altitude_parameters_are_the_figure7_curves():
    # 15000 ft: L = 1750 ft; moderate (1e-3, row 4) 8.0 ft/s, severe (1e-5, row 6) 22.1 ft/s
    assert dryden_parameters(15000.0, severity="moderate").sigma_w == pytest.approx(8.0)
    assert dryden_parameters(15000.0, severity="severe").sigma_u == pytest.approx(22.1)
    assert dryden_parameters(15000.0, severity="light").L_w == 1750.0
    assert POE_SIGMA.shape == (7, 12)


def test_transition_region_interpolates_between_1000_and_2000_ft():
    lo = dryden_parameters(1000.0, severity="moderate")
    hi = dryden_parameters(2000.0, severity="moderate")
    mid = dryden_parameters(1500.0, severity="moderate")
    assert mid.sigma_w == pytest.approx(0.5 * (lo.sigma_w + hi.sigma_w), rel=1e-12)
    assert mid.L_u == pytest.approx(0.5 * (lo.L_u + hi.L_u), rel=1e-12)
    assert hi.L_w == 1750.0


@pytest.mark.parametrize("name", ["u_g", "v_g", "w_g", "p_g", "q_g", "r_g"])
def test_specified_spectra_integrate_to_the_variances(name):
    # int_0^inf Phi d omega = sigma^2 for the translational gusts (the definition of Phi)
    turb = DrydenTurbulence("moderate", wingspan=36.0)
    V, h = 150.0, 800.0
    w = np.logspace(-6, 5, 400001)
    total = np.trapezoid(turb.spectrum(name, w, V, h), w)
    p = turb.parameters(h)
    expected = {"u_g": p.sigma_u**2, "v_g": p.sigma_v**2, "w_g": p.sigma_w**2}.get(name)
    if expected is not None:
        assert total == pytest.approx(expected, rel=2e-3)  # quadrature on a finite band
    else:
        assert total > 0.0


@pytest.fixture(scope="module")
def long_record():
    turb = DrydenTurbulence("moderate", wingspan=36.0)
    return turb, turb.generate(12 * 3600.0, 0.1, 150.0, 800.0, seed=7)


@pytest.mark.parametrize("name", ["u_g", "v_g", "w_g", "p_g", "q_g", "r_g"])
def test_generated_gusts_have_the_specified_power_spectra(long_record, name):
    """Welch estimate of a 12 h record against Phi(omega), within 10 % in each of six bands
    from 0.3 to 6 rad/s (V = 150 ft/s, h = 800 ft: the gusts' corner frequencies V/L lie
    in 0.16-0.3 rad/s, the rates' near 4 rad/s).

    Why 10 % is a real test: the lowest band (0.3-0.53 rad/s) holds T dw / 2 pi ~ 1600
    independent spectral estimates, a standard error of 2.5 %, higher bands less; 6 rad/s is
    a fifth of the Nyquist frequency (31 rad/s), where aliasing adds about 1 %. A wrong
    scale length, intensity or filter form moves some band by far more.
    """
    turb, g = long_record
    x = g[name]
    f, pxx = welch(x, fs=10.0, nperseg=len(x) // 64, detrend=False)  # one-sided, per Hz
    omega = 2 * math.pi * f
    phi_est = pxx / (2 * math.pi)  # per rad/s
    phi = turb.spectrum(name, omega, 150.0, 800.0)
    edges = np.geomspace(0.3, 6.0, 7)
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        m = (omega >= a) & (omega < b)
        ratio = phi_est[m].mean() / phi[m].mean()
        assert ratio == pytest.approx(1.0, abs=0.10), (name, a, b, ratio)


def test_variance_does_not_depend_on_the_step():
    # exact discretization: the sampled process has the continuous variance at any dt
    turb = DrydenTurbulence("severe", wingspan=36.0)
    sig = turb.parameters(600.0).sigma_w
    for dt in (0.01, 0.2):
        w = turb.generate(3 * 3600.0, dt, 200.0, 600.0, seed=3)["w_g"]
        # ~ 3 h of a process with correlation time L/V = 3 s: ~3600 independent samples,
        # standard error of the variance ~ sqrt(2/3600) = 2.4 %; 8 % is > 3 sigma
        assert np.var(w) == pytest.approx(sig**2, rel=0.08)


def test_same_seed_same_gusts_other_seed_other_gusts():
    turb = DrydenTurbulence("light", wingspan=36.0)
    a = turb.generate(20.0, 0.01, 100.0, 300.0, seed=42)
    b = turb.generate(20.0, 0.01, 100.0, 300.0, seed=42)
    c = turb.generate(20.0, 0.01, 100.0, 300.0, seed=43)
    for k in a.channels:
        np.testing.assert_array_equal(a[k], b[k])
        assert not np.array_equal(a[k], c[k])
    assert a.to_dataframe().shape == (2001, 6)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"severity": "wild"}, "severity"),
        ({"severity": None}, "w20"),
        ({"severity": None, "w20": -1.0, "probability": 1e-3}, "w20"),
        ({"severity": None, "w20": 10.0, "probability": 2.0}, "probability"),
    ],
)
def test_bad_parameters_are_refused_with_the_field_named(kwargs, match):
    with pytest.raises(InputError, match=match):
        DrydenTurbulence(**kwargs).parameters(500.0)


def test_bad_run_arguments_are_refused():
    turb = DrydenTurbulence()
    with pytest.raises(InputError, match="airspeed"):
        turb.generate(1.0, 0.01, 0.0, 100.0)
    with pytest.raises(InputError, match="dt"):
        turb.generate(1.0, -0.01, 100.0, 100.0)
    with pytest.raises(InputError, match="samples"):
        turb.generate(1e9, 1e-3, 100.0, 100.0)
    with pytest.raises(InputError, match="altitude"):
        turb.generate(1.0, 0.01, 100.0, -5.0)
