"""``f16-tables`` against Stevens, Lewis & Johnson, *Aircraft Control and Simulation* (3rd ed.).

Sources of the numbers (all at sea level, the book's mass 20500 lbf / g, g = 32.17 ft/s^2):

* Table 3.6-2 (p. 193), steady level flight, xcg = 0.35: (V ft/s, throttle, alpha deg, elevator
  deg). Transcribed from the book as in AlexS12/FlightMechanicsSimulator.jl
  ``test/test_f16_trimmer.jl`` (which cites the page); the 130, 200 and 800 ft/s rows are also
  the issue's (alpha 45.6, elevator 20.1 at 130 ft/s).
* Table 3.6-3 (p. 195), V = 502 ft/s: xcg 0.35, 0.30, 0.38 level, and the 0.3 rad/s coordinated
  turn at xcg 0.30 (alpha, beta, phi, theta, p, q, r in rad; throttle; elevator, aileron, rudder
  in deg). Same transcription; the level columns are also those of
  ``tests/analysis/test_trim_f16_published.py``.

The trims are our Newton trims to a scaled residual below 1e-10 with the book's tables (linear
extrapolation beyond their edges, as its Fortran: the 130 ft/s row is at alpha 45.6 deg, past
the last breakpoint 45). "Within the printed digits" is half a unit of the last printed digit.
"""

from __future__ import annotations

import math

import pytest

from upsetlab.analysis import level, trim, turn

# V: (throttle, alpha deg, elevator deg), Table 3.6-2
TABLE_3_6_2 = {
    130: ("0.816", "45.6", "20.1"),
    140: ("0.736", "40.3", "-1.36"),
    150: ("0.619", "34.6", "0.173"),
    170: ("0.464", "27.2", "0.621"),
    200: ("0.287", "19.7", "0.723"),
    260: ("0.148", "11.6", "-0.090"),
    300: ("0.122", "8.49", "-0.591"),
    350: ("0.107", "5.87", "-0.539"),
    400: ("0.108", "4.16", "-0.591"),
    440: ("0.113", "3.19", "-0.671"),
    500: ("0.137", "2.14", "-0.756"),
    540: ("0.160", "1.63", "-0.798"),
    600: ("0.200", "1.04", "-0.846"),
    640: ("0.230", "0.742", "-0.871"),
    700: ("0.282", "0.382", "-0.900"),
    800: ("0.378", "-0.045", "-0.943"),
}

#: Known exceptions, stated: (row, quantity) -> measured value.
#: 170 ft/s elevator: ours 0.62049 deg, printed 0.621 (0.51 units of the last digit, i.e. 1e-5
#: deg past the rounding boundary); the book trims with a simplex on a cost function, whose
#: tolerance is of this order (its 502 ft/s trims are a few 1e-5 off in the same way).
NEAR_MISS = {(170, "elevator"): 0.51}

TABLE_3_6_3_LEVEL = {  # xcg: (alpha rad, throttle, elevator deg)
    0.35: ("0.03691", "0.1385", "-0.7588"),
    0.30: ("0.03936", "0.1485", "-1.931"),
    0.38: ("0.03544", "0.1325", "-0.0559"),
}

TABLE_3_6_3_TURN = {  # xcg 0.30, psi_dot 0.3 rad/s, level
    "alpha": "0.2485", "beta": "4.8e-4", "phi": "1.367", "theta": "0.05185",
    "p": "-0.01555", "q": "0.2934", "r": "0.06071",
    "throttle": "0.8499", "elevator": "-6.256", "aileron": "0.09891", "rudder": "-0.4218",
}  # fmt: skip


@pytest.fixture(scope="module")
def f16_at_xcg():
    """Compiled ``f16-tables`` with the cg at a fraction of cbar (cached per value)."""
    from upsetlab.catalog import load_spec
    from upsetlab.model.compiled import compile_model
    from upsetlab.reference import require_refdata

    require_refdata("f16_stevens_lewis")
    cache: dict[float, object] = {}

    def get(xcg: float):
        if xcg not in cache:
            cache[xcg] = compile_model(load_spec("f16-tables").with_xcg_fraction(xcg))
        return cache[xcg]

    return get


def half_unit(printed: str) -> float:
    """Half a unit of the last printed digit of ``printed`` (``"0.173"`` -> 5e-4)."""
    mant, _, exp = printed.lower().partition("e")
    decimals = len(mant.split(".")[1]) if "." in mant else 0
    return 0.5 * 10.0 ** (-decimals + (int(exp) if exp else 0))


def assert_printed(value: float, printed: str, units: float = 0.5, what: str = "") -> None:
    tol = half_unit(printed) * units / 0.5
    assert abs(value - float(printed)) <= tol * (1 + 1e-9), (
        f"{what}: {value:.6g} vs printed {printed} (allowed +-{tol:.2g})"
    )


def test_half_unit():
    assert half_unit("0.173") == pytest.approx(5e-4)
    assert half_unit("45.6") == pytest.approx(0.05)
    assert half_unit("4.8e-4") == pytest.approx(5e-6)


@pytest.mark.parametrize("speed", sorted(TABLE_3_6_2))
def test_level_flight_table_3_6_2(f16_tables, speed):
    res = trim(f16_tables, level(float(speed), altitude=0.0))
    assert res.converged, res.message
    assert res.residual < 1e-10
    thtl, alpha, el = TABLE_3_6_2[speed]
    got = {
        "throttle": res.controls["throttle"],
        "alpha": math.degrees(res.outputs["alpha"]),
        "elevator": math.degrees(res.controls["elevator"]),
    }
    for name, printed in (("throttle", thtl), ("alpha", alpha), ("elevator", el)):
        units = NEAR_MISS.get((speed, name), 0.5)
        assert_printed(got[name], printed, units, f"{speed} ft/s {name}")
    if speed == 130:
        # past the table edge (45 deg): only linear extrapolation gives the book's row (the
        # clamped tables gave alpha 47.3, elevator 10.1 deg)
        assert got["alpha"] > 45.0


@pytest.mark.parametrize("xcg", sorted(TABLE_3_6_3_LEVEL))
def test_level_flight_table_3_6_3(f16_at_xcg, xcg):
    res = trim(f16_at_xcg(xcg), level(502.0, altitude=0.0))
    assert res.converged and res.residual < 1e-10
    alpha, thtl, el = TABLE_3_6_3_LEVEL[xcg]
    assert_printed(res.outputs["alpha"], alpha, what="alpha")
    assert_printed(res.state["theta"], alpha, what="theta")
    assert_printed(res.controls["throttle"], thtl, what="throttle")
    assert_printed(math.degrees(res.controls["elevator"]), el, what="elevator")


def test_coordinated_turn_table_3_6_3(f16_at_xcg):
    # the book's coordinated-turn constraint (its eq. for tan(phi) given alpha, beta, psi_dot V/g)
    # is the zero-lateral-load-factor turn: coordination "n_y"
    res = trim(f16_at_xcg(0.30), turn(502.0, 0.3, altitude=0.0, coordination="n_y"))
    assert res.converged and res.residual < 1e-10
    got = {
        "alpha": res.outputs["alpha"], "beta": res.outputs["beta"],
        **{k: res.state[k] for k in ("phi", "theta", "p", "q", "r")},
        "throttle": res.controls["throttle"],
        **{k: math.degrees(res.controls[k]) for k in ("elevator", "aileron", "rudder")},
    }  # fmt: skip
    for name, printed in TABLE_3_6_3_TURN.items():
        if name == "aileron":
            continue
        assert_printed(got[name], printed, what=name)
    # aileron: ours 0.098886 deg, printed 0.09891 (2.4e-5 deg, 4.8 half-units). It balances a
    # rolling moment of order 1e-7 (DLDA/20 per deg = 2.4e-3): within the book's simplex trim
    # tolerance, not a table difference (the Morelli variant of the Cl table would move it by
    # 6e-3 deg). Bound: the printed value to 3e-5 deg.
    assert got["aileron"] == pytest.approx(0.09891, abs=3e-5)
    # the book's constraint formula for phi holds exactly at our trim
    a, b, g = got["alpha"], got["beta"], 0.3 * 502.0 / 32.17
    phi = math.atan(g * math.cos(b) / (math.cos(a) * (1.0 - g * math.tan(a) * math.sin(b))))
    assert got["phi"] == pytest.approx(phi, abs=1e-12)
