"""Impossible requests give a clear error or a 'not converged' result, never a traceback."""

from __future__ import annotations

import json
import math

import pytest

from upsetlab.analysis import SteadyMotion, level, trim, turn
from upsetlab.errors import InputError


def test_speed_the_f16_cannot_fly(f16_tables):
    res = trim(f16_tables, level(3000.0))
    assert not res.converged
    assert "local minimum" in res.message or "stalled" in res.message
    assert res.residual > 1e-3  # the best point found is reported, with its residual
    assert set(res.state) == set(f16_tables.steady.states)


def test_too_slow(f16_tables):
    res = trim(f16_tables, level(50.0))
    assert not res.converged
    assert "best scaled residual" in res.message


def test_converged_beyond_limits_is_flagged(gtm_tables):
    """A mathematical trim that needs more than full thrust is not silently 'fine'."""
    res = trim(gtm_tables, level(450.0))
    assert res.converged  # the equations hold (thrust is linear in its command) ...
    assert not res.within_limits  # ... but not within the limits, and it says so
    assert "not flyable" in res.message
    assert any(d["effector"] == "thrust" and d["status"] == "beyond max" for d in res.limits)
    # with the limits imposed (IPOPT) the equations cannot be met: not converged, best point
    lim = trim(gtm_tables, level(450.0), method="ipopt")
    assert not lim.converged and lim.within_limits
    assert "not met" in lim.message


def test_non_square_names_what_to_drop(gtm_tables):
    with pytest.raises(InputError, match=r"drop 1 regulated.*beta.*ipopt"):
        trim(gtm_tables, level(100.0), stuck={"aileron": 0.05})
    with pytest.raises(InputError, match=r"add 1 regulated"):
        trim(gtm_tables, SteadyMotion(100.0, {"gamma": 0.0, "psi_dot": 0.0}))


def test_unknown_names(gtm_tables):
    with pytest.raises(InputError, match="not a regulated variable"):
        SteadyMotion(100.0, {"warp": 1.0})
    with pytest.raises(InputError, match="heading"):
        SteadyMotion(100.0, {"psi": 1.0})
    with pytest.raises(InputError, match="not an effector"):
        trim(gtm_tables, level(100.0), stuck={"flap": 0.1})
    with pytest.raises(InputError, match="not a parameter"):
        trim(gtm_tables, level(100.0), params={"weight_lb": 1.0})
    with pytest.raises(InputError, match="method"):
        trim(gtm_tables, level(100.0), method="simplex")
    with pytest.raises(InputError, match="options"):
        trim(gtm_tables, level(100.0), options={"tolerance": 1})
    with pytest.raises(InputError, match="exactly one"):
        turn(100.0)
    with pytest.raises(InputError, match="positive airspeed"):
        level(-5.0)


def test_stuck_beyond_limit(gtm_tables):
    with pytest.raises(InputError, match="beyond the effector's limits"):
        trim(gtm_tables, SteadyMotion(100.0, {"gamma": 0.0, "psi_dot": 0.0}),
             stuck={"aileron": math.radians(50.0)})  # fmt: skip


def _cli(capsys, args):
    from upsetlab.cli import main

    with pytest.raises(SystemExit) as exc:
        main(args)
    return exc.value.code, capsys.readouterr()


def _cli_ok(capsys, args):
    from upsetlab.cli import main

    try:
        main(args)
        code = 0
    except SystemExit as exc:
        code = exc.code
    return code, capsys.readouterr()


@pytest.mark.parametrize(
    "args, needle",
    [
        (["trim", "gtm-tables", "--speed", "100", "--stuck", "aileron=50deg"], "beyond"),
        (["trim", "gtm-tables", "--speed", "100", "--stuck", "aileron=5deg"], "drop 1"),
        (["trim", "gtm-tables", "--speed", "100", "--regulate", "V,gamma,foo"], "foo"),
        (["trim", "gtm-tables", "--speed", "100", "--set", "bogus=1"], "bogus"),
        (["trim", "no-such-model", "--speed", "100"], "no-such-model"),
        (["trim", "gtm-tables"], "--speed"),
        (["trim", "gtm-tables", "--speed", "fast"], "fast"),
    ],
)
def test_cli_bad_input_exit_2_one_line(refdata, capsys, args, needle):
    code, out = _cli(capsys, args)
    assert code == 2
    lines = out.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error:") and needle in lines[0]
    assert "Traceback" not in out.err


def test_cli_trim_json(refdata, capsys):
    code, out = _cli_ok(capsys, ["trim", "f16-tables", "--speed", "502", "--altitude", "0",
                                 "--set", "xcg=0.30", "--json"])  # fmt: skip
    assert code == 0
    data = json.loads(out.out)
    assert data["converged"] is True
    # Table 3.6-3 at xcg = 0.30 (tolerances as in test_trim_f16_published)
    assert data["outputs"]["alpha"] == pytest.approx(0.03936, abs=5e-4)
    assert data["controls"]["throttle"] == pytest.approx(0.1485, abs=2e-3)
    assert set(data) >= {"state", "controls", "outputs", "eigenvalues", "residual"}


def test_cli_stuck_aileron_json(refdata, capsys):
    code, out = _cli_ok(
        capsys,
        [
            "trim",
            "gtm-tables",
            "--speed",
            "100",
            "--stuck",
            "aileron=5deg",
            "--regulate",
            "V,gamma,psi_dot",
            "--json",
        ],
    )
    assert code == 0
    data = json.loads(out.out)
    assert data["converged"] and data["stuck"] == ["aileron"]
    assert data["state"]["phi"] < 0 and data["outputs"]["beta"] < 0


def test_cli_turn_and_not_converged(refdata, capsys):
    code, out = _cli_ok(capsys, ["trim", "gtm-tables", "--speed", "100", "--turn-rate",
                                 "0.2", "--json"])  # fmt: skip
    assert code == 0 and json.loads(out.out)["motion"]["kind"] == "turn"
    code, out = _cli_ok(capsys, ["trim", "f16-tables", "--speed", "3000", "--json"])
    assert code == 1  # printed a result, but it did not converge
    data = json.loads(out.out)
    assert data["converged"] is False and data["message"]


def test_cli_linearize(refdata, capsys, tmp_path):
    path = tmp_path / "f16.mat"
    code, out = _cli_ok(
        capsys,
        [
            "linearize",
            "f16-tables",
            "--speed",
            "502",
            "--outputs",
            "V,gamma,psi_dot,beta",
            "--write",
            str(path),
            "--json",
        ],
    )
    assert code == 0 and path.exists()
    data = json.loads(out.out)
    names = {m["name"] for m in data["linear"]["modes"]}
    assert {"roll", "spiral", "Dutch roll"} <= names
    code, out = _cli_ok(capsys, ["linearize", "f16-tables", "--speed", "502"])
    assert code == 0 and "Dutch roll" in out.out
