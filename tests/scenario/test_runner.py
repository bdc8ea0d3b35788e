"""Scenario files and runs: failures on a timeline, pilot commands, upsets, metrics."""

from __future__ import annotations

import math

import numpy as np
import pytest

from upsetlab.errors import InputError, SpecFileError
from upsetlab.scenario.runner import run_scenario
from upsetlab.scenario.spec import Scenario

DEG = math.pi / 180


def _sc(**over):
    base = {
        "name": "test",
        "aircraft": {"model": "gtm"},
        "initial": {"trim": {"V": 100, "altitude": 1000}},
        "timeline": [],
        "end": {"duration": 4.0, "dt": 0.01},
    }
    base.update(over)
    return Scenario.from_dict(base)


def test_stuck_aileron_open_loop_rolls_off_and_reaches_the_ground():
    """The issue's case without control: GTM level at 100 ft/s and 1000 ft, the aileron sticks
    at +5 deg at t = 2 s; nothing holds the aircraft, which rolls off, dives and hits the
    ground (the time is reported in the note)."""
    sc = _sc(timeline=[{"at": 2.0, "stuck": {"aileron": "5deg"}}],
             end={"duration": 120.0, "dt": 0.01},
             metrics={"pass": {"max_altitude_loss": 500}})  # fmt: skip
    res = run_scenario(sc)
    assert res.stop_reason.startswith("ground contact at t=")
    t_ground = float(res.time[-1])
    assert 4.0 < t_ground < 120.0
    m = res.metrics
    assert m.ground_contact and not m.passed and not res.success
    assert m.altitude_lost == pytest.approx(1000.0, abs=1.0)
    assert m.peak_bank > 45 * DEG  # it rolls off
    assert res.events == [
        {"t": 2.0, "kind": "stuck", "detail": {"aileron": pytest.approx(5 * DEG)}}
    ]
    # before the failure the aircraft is in trim: its bank does not move
    before = res.time < 2.0
    assert np.ptp(res["phi"][before]) < 1e-8
    assert m.t_start == 2.0


def test_stuck_at_current_position_and_loss_of_effectiveness():
    sc = _sc(timeline=[{"at": 1.0, "stuck": {"elevator": "current"}},
                       {"at": 2.0, "effectiveness": {"rudder": 0.5}},
                       {"at": 3.0, "lost": ["aileron"]}])  # fmt: skip
    res = run_scenario(sc)
    trim_el = res.trim["controls"]["elevator"]
    ev = {e["kind"]: e for e in res.events}
    # the actuator sat at its trim position: that is where it sticks
    assert ev["stuck"]["detail"]["elevator"] == pytest.approx(trim_el, abs=1e-9)
    assert ev["effectiveness"]["detail"] == {"rudder": 0.5}
    assert ev["lost"]["detail"] == {"aileron": 0.0}
    # sticking the elevator where it is changes nothing: the aircraft stays in trim up to the
    # loss of rudder effectiveness at 2 s (the trim has a small rudder deflection: then it moves)
    assert np.ptp(res["V"][res.time <= 2.0]) < 1e-8
    assert np.ptp(res["V"]) > 1e-3


def test_pilot_commands_step_ramp_doublet_value():
    sc = _sc(timeline=[
        {"at": 0.5, "command": {"elevator": {"step": "-1deg"}}},
        {"at": 1.0, "command": {"aileron": {"doublet": {"amplitude": "2deg", "width": 0.5}}}},
        {"at": 2.0, "command": {"elevator": {"ramp": {"to": "-5deg", "duration": 1.0}}}},
        {"at": 3.5, "command": {"rudder": {"value": "3deg"}}},
    ])  # fmt: skip
    res = run_scenario(sc)
    t, u0 = res.time, res.trim["controls"]
    el, ail, rud = res["elevator_cmd"], res["aileron_cmd"], res["rudder_cmd"]

    def at(x, tt):
        return float(x[int(round(tt / 0.01))])

    assert at(el, 0.4) == pytest.approx(u0["elevator"])
    assert at(el, 0.6) == pytest.approx(u0["elevator"] - DEG)
    assert at(el, 2.5) == pytest.approx(0.5 * (u0["elevator"] - DEG) + 0.5 * (-5 * DEG))
    assert at(el, 3.2) == pytest.approx(-5 * DEG)
    assert at(ail, 1.2) == pytest.approx(u0["aileron"] + 2 * DEG)
    assert at(ail, 1.7) == pytest.approx(u0["aileron"] - 2 * DEG)
    assert at(ail, 2.2) == pytest.approx(u0["aileron"])
    assert at(rud, 3.4) == pytest.approx(u0["rudder"]) and at(rud, 3.6) == pytest.approx(3 * DEG)
    assert t[-1] == pytest.approx(4.0)
    assert [e["kind"] for e in res.events] == ["command"] * 4


def test_a_parameter_event_that_changes_nothing_changes_nothing():
    """Segments join exactly: a run split by an event that sets a parameter to its value is
    the run without it (same RK4 steps)."""
    from upsetlab.catalog import load_model

    mass = load_model("gtm").sim.param_vector({})[load_model("gtm").sim.index_p["mass"]]
    cmd = [{"at": 0.5, "command": {"elevator": {"doublet": {"amplitude": "3deg", "width": 0.5}}}}]
    a = run_scenario(_sc(timeline=cmd))
    b = run_scenario(_sc(timeline=[*cmd, {"at": 1.7, "set": {"mass": float(mass)}}]))
    np.testing.assert_allclose(b.time, a.time, rtol=0, atol=1e-12)  # t0 + local vs one sum
    for k in ("V", "alpha", "theta", "q", "h"):
        np.testing.assert_allclose(b[k], a[k], rtol=0, atol=1e-10 * (1 + np.max(np.abs(a[k]))))


@pytest.mark.parametrize(("upset", "check"), [
    ("nose-high", lambda r: r["theta"][0] == pytest.approx(40 * DEG)),
    ("high-bank", lambda r: r["phi"][0] == pytest.approx(60 * DEG)),
    ("spin-entry", lambda r: (r["alpha"][0], r["r"][0]) == pytest.approx((30 * DEG, 30 * DEG))),
])  # fmt: skip
def test_upset_presets_start_where_they_say(upset, check):
    res = run_scenario(_sc(initial={"trim": {"V": 100, "altitude": 3000}, "upset": upset},
                           end={"duration": 1.0}))  # fmt: skip
    assert check(res)
    assert res["V"][0] == pytest.approx(100.0, rel=1e-9)


def test_state_overrides_win_over_the_preset():
    res = run_scenario(_sc(initial={"trim": {"V": 100, "altitude": 3000}, "upset": "high-bank",
                                    "state": {"phi": "30deg", "V": "60kt"}},
                           end={"duration": 0.5}))  # fmt: skip
    assert res["phi"][0] == pytest.approx(30 * DEG)
    assert res["V"][0] == pytest.approx(60 * 1.6878098571, rel=1e-6)


@pytest.mark.parametrize(("data", "word"), [
    ({"initial": {"trim": {"V": "5deg"}}}, "expected a velocity"),
    ({"timeline": [{"at": 1.0, "stuck": {"aileron": 0.1}, "lost": ["rudder"]}]}, "exactly one"),
    ({"timeline": [{"at": 1.005, "lost": ["rudder"]}]}, "multiple of end.dt"),
    ({"timeline": [{"at": 9.0, "lost": ["rudder"]}]}, "before the end"),
    ({"end": {"duration": 1e9}}, "end.duration"),
    ({"surprise": 1}, "surprise"),
    ({"initial": {"upset": "nose-high"}}, "trim"),
    ({"initial": {"trim": {"V": 100}, "state": {"zeta": 1}}}, "not a state"),
])  # fmt: skip
def test_bad_scenarios_are_one_line_errors(data, word):
    with pytest.raises(SpecFileError, match=word) as info:
        _sc(**data)
    assert "\n" not in str(info.value)


def test_unknown_names_are_refused_at_run_time():
    with pytest.raises(InputError, match="'flap' is not an effector"):
        run_scenario(_sc(timeline=[{"at": 1.0, "stuck": {"flap": 0.0}}]))
    with pytest.raises(InputError, match="'no_such' is not a parameter"):
        run_scenario(_sc(timeline=[{"at": 1.0, "set": {"no_such": 1.0}}]))


def test_scenario_file_round_trip_and_outputs(tmp_path):
    import matplotlib
    import yaml

    matplotlib.use("Agg")
    sc = _sc(timeline=[{"at": 1.0, "stuck": {"aileron": "2deg"}}], end={"duration": 3.0})
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(sc.to_dict()))
    back = Scenario.load(path)
    assert back == sc
    res = run_scenario(path)
    d = res.to_dict()
    assert d["scenario_hash"] == res.scenario_hash and len(d["time"]) == res.time.size
    assert res.to_dataframe().shape[0] == res.time.size
    fig = res.plot(path=tmp_path / "th.png", limits={"alpha": (-0.1, 0.3)})
    assert len(fig.axes) == 7 and (tmp_path / "th.png").stat().st_size > 10_000
    assert "upsetlabView" in res.html(tmp_path / "v.html")
