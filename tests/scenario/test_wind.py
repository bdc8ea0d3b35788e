"""Mean-wind fields: steady wind, MIL-F-8785C shear profile, Oseguera-Bowles microburst."""

from __future__ import annotations

import math

import numpy as np
import pytest

from upsetlab.errors import InputError
from upsetlab.scenario.wind import Microburst, SteadyWind, WindShear


def test_steady_wind_blows_from_its_direction():
    # 20 ft/s from the west (270 deg) blows towards the east: w_E = +20
    wn, we, wd = SteadyWind(20.0, math.radians(270.0)).velocity(0.0, 0.0, 0.0, 1000.0)
    assert (float(wn), float(we), float(wd)) == pytest.approx((0.0, 20.0, 0.0), abs=1e-12)


def test_shear_profile_is_w20_at_20_ft_and_logarithmic():
    s = WindShear(w20=30.0)
    assert float(s.speed(20.0)) == pytest.approx(30.0, rel=1e-14)
    # W(h) = W20 ln(h/z0)/ln(20/z0); at 200 ft with z0 = 0.15: 30 ln(1333.3)/ln(133.33)
    assert float(s.speed(200.0)) == pytest.approx(30 * math.log(200 / 0.15) / math.log(20 / 0.15))
    assert float(s.speed(2.0)) == 0.0
    assert float(s.speed(5000.0)) == pytest.approx(float(s.speed(1000.0)))


def test_microburst_conserves_mass_and_vanishes_at_the_ground():
    mb = Microburst(radius=2000.0, z_m=150.0, lam=0.08)
    # divergence of the NED field in Cartesian coordinates by central differences
    x, y, h = np.meshgrid(
        np.linspace(-5000, 5000, 9), np.linspace(-4000, 4000, 7), np.linspace(20, 1500, 6)
    )
    d = 1e-2

    def comp(i, xx, yy, hh):
        return mb.velocity(0.0, xx, yy, hh)[i]

    div = (
        (comp(0, x + d, y, h) - comp(0, x - d, y, h)) / (2 * d)
        + (comp(1, x, y + d, h) - comp(1, x, y - d, h)) / (2 * d)
        # w_D is positive down and h up: d(w_up)/dz = -d(w_D)/dh
        - (comp(2, x, y, h + d) - comp(2, x, y, h - d)) / (2 * d)
    )
    # each term is of the size of lambda = 0.08 1/s; central differences with d = 0.01 ft have a
    # truncation error ~ d^2 and a round-off ~ 1e-16 |w| / d ~ 1e-12: a non-conserving field
    # (e.g. a wrong c1/c2 pair in w) leaves a divergence of order lambda
    assert np.max(np.abs(div)) < 1e-7 * 0.08
    wn, we, wd = mb.velocity(0.0, np.array([0.0, 1500.0]), np.array([0.0, 700.0]), 0.0)
    assert np.allclose([wn, we, wd], 0.0, atol=1e-14)
    # the centre: downward flow, no horizontal wind
    wn, we, wd = mb.velocity(0.0, 0.0, 0.0, 500.0)
    assert float(wd) > 0.0 and abs(float(wn)) < 1e-12


def test_microburst_scaled_to_a_peak_outflow():
    mb = Microburst(radius=2000.0, z_m=150.0).with_max_outflow(40.0)
    r = np.linspace(100, 8000, 800)
    z = np.linspace(1, 1500, 600)
    R, Z = np.meshgrid(r, z)
    wn, _, _ = mb.velocity(0.0, R, 0.0 * R, Z)
    assert float(np.max(np.abs(wn))) == pytest.approx(40.0, rel=2e-3)  # grid resolution


def test_bad_wind_parameters_are_refused():
    with pytest.raises(InputError, match="radius"):
        Microburst(radius=0.0).velocity(0.0, 0.0, 0.0, 10.0)
    with pytest.raises(InputError, match="speed"):
        SteadyWind(float("nan")).velocity(0.0, 0.0, 0.0, 10.0)
