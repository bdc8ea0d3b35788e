"""Closed-loop recoveries: the regulator of ``upsetlab.control`` engaged in scenario timelines.

The acceptance runs of issue 13 with the regulator, each against an independent reference:
the impaired trim of ``upsetlab trim`` (the CLI, run here), the recovery criterion of the
scenario, and the model's limits. The closed loop is the compiled one of
``upsetlab.control.closed_loop`` (no second simulator). Numbers measured on the shipped ``gtm``
are in docs/scenarios.md.
"""

from __future__ import annotations

import json
import math
import warnings
from pathlib import Path

import numpy as np
import pytest

from upsetlab.cli import main
from upsetlab.errors import SpecFileError
from upsetlab.scenario.runner import run_scenario
from upsetlab.scenario.spec import Scenario

DEG = math.pi / 180.0
EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "scenarios"


def _run(path_or_sc, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # schedule values refused, range excursions: reported
        return run_scenario(path_or_sc, **kw)


def _cli_trim(capsys, altitude: float) -> dict:
    """The impaired trim as ``upsetlab trim`` gives it (the CLI, JSON output)."""
    try:
        main(["trim", "gtm", "--speed", "100", "--altitude", f"{altitude:.10g}", "--stuck",
              "aileron=5deg", "--regulate", "V,gamma,psi_dot", "--json"])  # fmt: skip
    except SystemExit as exc:
        assert not exc.code
    return json.loads(capsys.readouterr().out)


@pytest.fixture(scope="module")
def stuck_regulated():
    return _run(EXAMPLES / "gtm_aileron_stuck_regulated.yaml")


def test_regulator_engaged_at_3s_settles_to_the_impaired_trim(stuck_regulated, capsys):
    """GTM level at 100 ft/s and 1000 ft, aileron stuck at +5 deg at t = 2 s, regulator (V,
    gamma, psi_dot with thrust, elevator, rudder) designed for the failure and engaged at
    t = 3 s: after 30 s of closed loop the aircraft flies the impaired trim."""
    res = stuck_regulated
    assert res.stop_reason == "end time reached"
    eng = [e for e in res.events if e["kind"] == "engage"]
    assert len(eng) == 1 and eng[0]["t"] == 3.0
    assert eng[0]["detail"]["free"] == ["thrust", "elevator", "rudder"]
    assert eng[0]["detail"]["failure"].startswith("aileron stuck at 0.0872")
    ch = res.channels
    # open loop before 3 s (no controller channels), closed loop after
    assert np.all(ch["engaged"][res.time < 3.0 - 1e-9] == 0.0)
    assert np.all(ch["engaged"][res.time > 3.0 + 1e-9] == 1.0)
    assert np.all(np.isnan(ch["xi_V"][res.time < 3.0 - 1e-9]))
    # the roll-off of the second before engagement is real: bank beyond 30 deg (measured
    # -29.1 deg at the engagement, -37.7 deg at worst 0.3 s later)
    assert res.metrics.peak_bank > 30 * DEG
    # reference: `upsetlab trim` at the altitude the run ends at (gamma = 0 is held, so the
    # aircraft flies level where the transient left it: 997.6 ft)
    h_end = float(ch["h"][-1])
    ref = _cli_trim(capsys, h_end)
    assert ref["converged"]
    final = {"phi": ch["phi"][-1], "beta": ch["beta"][-1], "rudder": ch["rudder_actuator"][-1]}
    want = {"phi": ref["state"]["phi"], "beta": ref["outputs"]["beta"],
            "rudder": ref["controls"]["rudder"]}  # fmt: skip
    for k in final:
        # the tolerance: within 2 % after 30 s (the slowest closed-loop modes,
        # -1.18 +- 1.73j 1/s at the impaired trim, rigid body, have decayed by e^-35 in 30 s;
        # the run's deviations from the end values shrink at 1.1-1.3 1/s)
        assert final[k] == pytest.approx(want[k], rel=0.02), k
        assert final[k] == pytest.approx(want[k], rel=1e-8), k  # what it achieves: 6e-13
    # set points held: V 100 ft/s, gamma 0, psi_dot 0 (integral action: no offset)
    assert ch["V"][-1] == pytest.approx(100.0, abs=1e-6)
    assert abs(ch["gamma"][-1]) < 1e-8 and abs(ch["psi_dot"][-1]) < 1e-8
    # against the 1000 ft trim too: density 0.1 % higher, bank/sideslip/rudder move < 0.1 %
    ref0 = _cli_trim(capsys, 1000.0)
    assert final["phi"] == pytest.approx(ref0["state"]["phi"], rel=0.02)
    # reported: altitude lost (measured 6.2 ft, default design) and time in effector
    # saturation: the rudder command leaves the +-30 deg range right after engagement (to
    # -137 deg) while the rate-limited surface follows at 300 deg/s without reaching its
    # limit (at most 25.9 deg; 0 s saturated by the metric: the back-calculation resets the
    # integrators to what the actuator can follow)
    m = res.metrics
    assert 1.0 < m.altitude_lost < 50.0
    assert np.nanmin(ch["rudder_cmd"]) < -30 * DEG
    assert m.saturation_time["rudder"] < 0.1 and m.saturation_time["aileron"] == 0.0
    assert m.recovered and m.passed


def test_position_only_back_calculation_recovers_late_and_fails_the_criterion(
    stuck_regulated, monkeypatch
):
    """The same run with the back-calculation on position saturation only (as before the
    rate-aware anti-windup): the rate-saturated rudder winds the integrators up, and the loop
    recovers far later and lower (measured on the shipped gtm of stop 22: recovered after
    23.1 s against 5.3 s, failing the scenario's 20 s criterion; 61.6 ft lost against 7.1 ft;
    rudder saturated 6.3 s against 0 s, bank 77 deg against 45 deg; on the gtm identified over
    alpha -5..30 deg it fell into a rudder limit cycle and never recovered). Reference: the
    default run above and the scenario's own criterion."""
    import functools

    import upsetlab.control as uc
    from upsetlab.scenario import engage

    monkeypatch.setattr(uc, "design_regulator", functools.partial(
        uc.design_regulator, antiwindup_saturation="position"))  # fmt: skip
    monkeypatch.setattr(engage, "_REGULATORS", {})  # not the default design from the cache
    res = _run(EXAMPLES / "gtm_aileron_stuck_regulated.yaml")
    assert stuck_regulated.metrics.passed and not res.metrics.passed
    assert res.metrics.failures == ["recovered after 23.1 s > 20 s"]
    assert res.metrics.saturation_time["rudder"] > 5.0 > stuck_regulated.metrics.saturation_time[
        "rudder"]  # fmt: skip
    # the wound-up integrators cost over five times the altitude of the rate-aware design
    assert res.metrics.altitude_lost > 5.0 * stuck_regulated.metrics.altitude_lost
    assert res.metrics.altitude_lost == pytest.approx(61.6, abs=1.0)  # measured 61.56 ft
    # and it does settle in the end, to the same impaired trim (integral action)
    last = res.time > res.time[-1] - 5.0
    assert np.ptp(res["psi_dot"][last]) < 1e-3
    assert res["phi"][-1] == pytest.approx(stuck_regulated["phi"][-1], abs=1e-3)


def test_without_control_the_same_failure_reaches_the_ground():
    """The open-loop twin of the run above (examples/scenarios/gtm_aileron_stuck.yaml):
    ground contact at t = 11.27 s (measured 11.2741 s on the gtm identified over alpha -5..85
    deg; the table model gtm-tables flown through the same scenario: 11.32 s; the gtm
    identified over -5..30 deg 11.49 s)."""
    res = _run(EXAMPLES / "gtm_aileron_stuck.yaml")
    assert res.stop_reason.startswith("ground contact at t=")
    # the contact is located within the step and the run is step-converged (dt 0.005 s gives
    # the same time to 1e-7 s); 0.01 s is three times the 3 ms a change of the trim's rounding
    # moves such a contact (test_closed_loop_wind) and under a quarter of the 0.046 s between
    # this model and the tables, so it still tells a change of the aerodynamics from rounding
    assert float(res.time[-1]) == pytest.approx(11.274, abs=0.01)
    assert "engaged" not in res.channels


@pytest.mark.parametrize(
    ("file", "V_end"),
    [("gtm_nose_high_regulated.yaml", 100.0), ("gtm_high_bank_regulated.yaml", 80.0)],
)
def test_upset_recoveries_with_the_regulator(file, V_end):
    """Nose-high 40 deg pitch at 100 ft/s and 60 deg bank at 80 ft/s (3000 ft), regulator of
    the normal aircraft (V, gamma, psi_dot, beta) engaged at 0.5 s: recovered by the stated
    criterion (wings within 10 deg, rates under 5 deg/s, gamma above -5 deg, held 3 s)."""
    res = _run(EXAMPLES / file)
    m = res.metrics
    assert res.stop_reason == "end time reached" and not m.ground_contact
    assert m.recovered and m.passed
    # measured 3.00 s (nose-high) and 2.39 s (high bank); the bound is the pass criterion
    assert m.time_to_recover < 20.0
    # little altitude lost: the nose-high climbs through the upset (58 ft up, 0 lost), the
    # high bank loses 3.1 ft in the roll-out
    assert m.altitude_lost < 50.0
    # the recovery ends on the set points (integral action)
    assert res["V"][-1] == pytest.approx(V_end, abs=1e-3)
    assert abs(res["phi"][-1]) < 1 * DEG and abs(res["gamma"][-1]) < 1e-6
    if "nose_high" in file:
        # the push-over leaves the identified range of the model (alpha below -5 deg, to
        # -7.1 deg, for 0.46 s): the run reports it; its numbers there are extrapolations of
        # the model
        assert m.outside_identified_range["alpha"] > 0.1
        assert m.saturation_time["thrust"] > 0.0
    else:
        # bank beyond 60 deg only at the start; holding gamma = 0 in the bank asks for
        # n = 2 at 80 ft/s: alpha peaks at 36 deg (inside the rebuilt gtm's identified
        # range, -5..85 deg) and thrust saturates (4.0 s)
        assert 60 * DEG <= m.peak_bank < 65 * DEG
        assert m.outside_identified_range.get("alpha", 0.0) == 0.0
        assert m.saturation_time["thrust"] > 0.5


def test_sensor_noise_is_seeded_and_the_loop_still_settles(stuck_regulated):
    """Sensor noise (seeded) on what the regulator measures: the same seed gives the same run,
    another seed another; the noisy loop still recovers to the impaired trim."""
    base = Scenario.load(EXAMPLES / "gtm_aileron_stuck_regulated.yaml").to_dict()
    base["end"] = {"duration": 13.0, "dt": 0.01}
    base["sensors"] = {"noise": {"phi": "0.2deg", "p": "0.5deg/s", "r": "0.5deg/s",
                                 "u": 0.3}}  # fmt: skip
    a = _run(Scenario.from_dict(base))
    b = _run(Scenario.from_dict(base))
    c = _run(Scenario.from_dict({**base, "seed": 7}))
    assert np.array_equal(a["phi"], b["phi"])  # the same seed: bit for bit
    assert not np.array_equal(a["phi"], c["phi"])
    # 10 s after engagement the noiseless loop is at the trim bank (-2.19 deg) to 0.01 deg;
    # the noisy one within a few noise standard deviations (0.2 deg; measured 0.003 deg)
    ref = stuck_regulated
    k = int(np.searchsorted(ref.time, 13.0 - 1e-9))
    assert abs(a["phi"][-1] - ref["phi"][k]) < 1.0 * DEG
    assert a.metrics.recovered


def _near_trim(delay: float, dt: float = 0.01):
    """Regulator engaged at the trim (aileron stuck at 0), a 2 ft/s step of V* at 1 s."""
    data = {
        "aircraft": {"model": "gtm"}, "initial": {"trim": {"V": 100, "altitude": 1000}},
        "controller": {"regulate": {"V": 100, "gamma": 0, "psi_dot": 0},
                       "schedule": {"V": "90:120:7"}, "weights": {"integral_time": 5}},
        "timeline": [{"at": 0.0, "stuck": {"aileron": "0deg"}}, {"at": 0.0, "engage": {}},
                     {"at": 1.0, "command": {"V": {"step": 2}}}],
        "end": {"duration": 8.0, "dt": dt}, "sensors": {"delay": delay},
    }  # fmt: skip
    return _run(Scenario.from_dict(data))


def test_transport_delay_margin_agrees_with_the_linear_margins():
    """A transport delay on the measurements: 0.015 s is tolerated, 0.025 s destabilizes the
    lateral loop. Independent reference: the loop-at-a-time margins of the design at 100 ft/s
    (python-control, rigid body) are 76.3 deg at 36.9 rad/s on the rudder loop and 87.9 deg
    at 38.2 rad/s on the elevator, delay margins of 0.036 and 0.040 s; with the simulated
    0.032 s first-order actuators in the loops (48 deg of lag at 35 rad/s) the linear delay
    margin of a delay on all measurements is 0.0189 s (the rudder loop, at 28.1 rad/s; an
    8th-order Pade delay puts the closed-loop pair across the axis between 0.0175 and
    0.020 s). Simulated at dt 0.001 s: 0.018 s still decays, 0.019 s grows. The cases sit
    0.004 s below and 0.006 s above the margin (dt 0.005 s makes them whole steps), a fifth
    of it or more, well clear of the 1 ms to which the simulation and the linear loop agree.
    (The gtm of 0b67737 had 0.0197 s, the one before it 0.0209 s, so 0.02 s was tolerated
    there; the tables gtm-tables have 0.0180 s and at 0.02 s a 25 deg rudder limit cycle, as
    this gtm now has at 0.02 s: 24 deg at dt 0.001 s.)"""
    ok, bad = _near_trim(0.015, dt=0.005), _near_trim(0.025, dt=0.005)
    assert ok["V"][-1] == pytest.approx(102.0, abs=0.05)  # the step is followed (101.999)
    assert np.max(np.abs(ok["phi"])) < 3 * DEG  # measured 1.68 deg
    # 0.025 s: the linear loop is unstable; the oscillation grows until the rudder's rate
    # limit (300 deg/s) binds and the rate-aware back-calculation holds it there, a rudder
    # limit cycle of 32.3 deg peak to peak that does not decay (with position-only
    # back-calculation the rudder swings over its full +-30 deg and the bank reaches 33 deg by
    # 8 s); at 0.015 s the rudder's swing decays (1.93 deg over 1-3 s, 2e-4 deg over 6.5-8 s)
    late_ok, late_bad = ok.time > 6.5, bad.time > 6.5
    assert np.ptp(ok["rudder_actuator"][late_ok]) < 3 * DEG
    assert np.ptp(bad["rudder_actuator"][late_bad]) > 20 * DEG
    # before engagement nothing differs; the delay acts from the first closed-loop step
    assert ok.time[0] == bad.time[0] == 0.0


def test_setpoint_commands_reconfigure_and_disengage(stuck_regulated):
    """A pilot step in V* reaches the regulator; a reconfiguration after a second failure
    redesigns for it; disengaging holds the last commands."""
    base = Scenario.load(EXAMPLES / "gtm_aileron_stuck_regulated.yaml").to_dict()
    base["end"] = {"duration": 25.0, "dt": 0.01}
    base["timeline"] = [
        {"at": 2.0, "stuck": {"aileron": "5deg"}},
        {"at": 3.0, "engage": {}},
        {"at": 10.0, "command": {"V": {"step": 5}}},
        {"at": 18.0, "effectiveness": {"elevator": 0.7}},
        {"at": 18.0, "reconfigure": {}},
        {"at": 24.0, "disengage": {}},
    ]
    res = _run(Scenario.from_dict(base))
    kinds = [e["kind"] for e in res.events]
    assert kinds == ["stuck", "engage", "command", "effectiveness", "reconfigure", "disengage"]
    rec = res.events[4]["detail"]
    assert "elevator at 70 % effectiveness" in rec["failure"]
    # V* stepped to 105 ft/s at 10 s: V is there within 1 % by 18 s, and stays after the
    # redesign (the set point carries over)
    t = res.time
    assert res["V_ref"][np.searchsorted(t, 12.0)] == pytest.approx(105.0)
    k18, k24 = np.searchsorted(t, 17.99), np.searchsorted(t, 23.99)
    assert res["V"][k18] == pytest.approx(105.0, rel=0.01)
    assert res["V"][k24] == pytest.approx(105.0, rel=0.01)
    # after disengagement the effector commands are held
    after = t > 24.0 + 1e-9
    assert np.ptp(res["rudder_cmd"][after]) == 0.0 and np.all(res["engaged"][after] == 0.0)


def test_controller_from_a_file_and_bad_controller_specs(tmp_path, stuck_regulated):
    """A controller saved by ``upsetlab control design`` engages from its file; bad controller
    specs are one-line errors naming the field."""
    from upsetlab.scenario import engage as eg

    # the regulator the run designed, saved as the CLI saves it, then loaded by a scenario
    reg = next(iter(eg._REGULATORS.values()))
    reg.save(tmp_path / "ctrl.yaml")
    base = Scenario.load(EXAMPLES / "gtm_aileron_stuck_regulated.yaml").to_dict()
    base.pop("controller")
    base["end"] = {"duration": 8.0, "dt": 0.01}
    base["timeline"][1] = {"at": 3.0, "engage": {"file": "ctrl.yaml"}}
    f = tmp_path / "s.yaml"
    from upsetlab.model.inputs import dump_yaml

    f.write_text(dump_yaml(base))
    res = _run(f)
    assert res.events[1]["detail"]["source"] == "file ctrl.yaml"
    k = np.searchsorted(stuck_regulated.time, 8.0 - 1e-9)
    assert res["phi"][-1] == pytest.approx(stuck_regulated["phi"][k], abs=1e-9)
    bad = [
        ({"at": 3.0, "engage": {"regulate": {"V": 100}}}, "both regulate and schedule"),
        ({"at": 3.0, "reconfigure": {}}, "without an engaged controller"),
        ({"at": 3.0, "engage": {"regulate": {"V": "5deg"}, "schedule": {"V": "1:2:3"}}}, None),
    ]
    for ev, word in bad:
        d = {**base, "timeline": [ev]}
        if word is None:  # a set point of the wrong dimension: refused when it is designed
            with pytest.raises(Exception, match="V"):
                _run(Scenario.from_dict(d))
            continue
        with pytest.raises(SpecFileError, match=word):
            Scenario.from_dict(d)


def test_closed_loop_sweep_is_identical_by_seed_on_two_workers(tmp_path, stuck_regulated):
    """A small closed-loop sweep (noisy sensors, the case's seed) gives the same table in this
    process and on a Dask LocalCluster of 2 worker processes."""
    from upsetlab.scenario import engage as eg
    from upsetlab.scenario.cases import ScenarioCase
    from upsetlab.scenario.sweep import Sweep, run_sweep

    reg = next(iter(eg._REGULATORS.values()))
    reg.save(tmp_path / "ctrl.yaml")
    base = Scenario.load(EXAMPLES / "gtm_aileron_stuck_regulated.yaml").to_dict()
    base.pop("controller")
    base["end"] = {"duration": 5.0, "dt": 0.01}
    base["timeline"][1] = {"at": 3.0, "engage": {"file": str(tmp_path / "ctrl.yaml")}}
    base["sensors"] = {"noise": {"phi": "0.2deg", "r": "0.5deg/s"}}
    sweep = Sweep(grid={"failure.time": [1.0, 2.0]}, samples=2, seed=11,
                  sample={"failure.position": ("uniform", 0.0, 0.1)})  # fmt: skip
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fn = ScenarioCase(Scenario.from_dict(base), ["failure.time", "failure.position"])
        serial = run_sweep(fn, sweep)
        dask = run_sweep(fn, sweep, scheduler="local", n_workers=2)
    assert (serial.table["status"] == 0).all()
    assert serial.table.equals(dask.table)
    assert serial.table["seed"].nunique() == 4  # each case its own noise


def test_cli_runs_a_scenario_with_a_stored_controller(tmp_path, capsys, stuck_regulated):
    """``engage: {store: ID}``: the CLI reads the controller from the result store."""
    from upsetlab.scenario import engage as eg
    from upsetlab.store import Store

    db = str(tmp_path / "store.sqlite")
    with Store(db) as st:
        rid = st.save(next(iter(eg._REGULATORS.values())))
    base = Scenario.load(EXAMPLES / "gtm_aileron_stuck_regulated.yaml").to_dict()
    base.pop("controller")
    base["end"] = {"duration": 8.0, "dt": 0.01}
    base["timeline"][1] = {"at": 3.0, "engage": {"store": rid}}
    from upsetlab.model.inputs import dump_yaml

    f = tmp_path / "s.yaml"
    f.write_text(dump_yaml(base))
    code = 0
    try:
        main(["scenario", "run", str(f), "--db", db, "--json"])
    except SystemExit as exc:
        code = exc.code or 0
    d = json.loads(capsys.readouterr().out)
    assert code == 0 and d["events"][1]["detail"]["source"] == f"store {rid}"
    # the peak bank (at 3.3 s) is the one of the in-run design: the same regulator
    assert d["metrics"]["peak_bank"] == pytest.approx(stuck_regulated.metrics.peak_bank,
                                                      rel=1e-9)  # fmt: skip


def test_batched_scenarios_agree_with_single_runs(tmp_path, stuck_regulated):
    """Scenarios run in lockstep (one compiled map per system and segment) give the runs of
    ``run_scenario`` to rounding: different failure times, positions and noise seeds."""
    from upsetlab.scenario import engage as eg
    from upsetlab.scenario.batch import run_scenarios

    reg = next(iter(eg._REGULATORS.values()))
    reg.save(tmp_path / "ctrl.yaml")
    base = Scenario.load(EXAMPLES / "gtm_aileron_stuck_regulated.yaml").to_dict()
    base.pop("controller")
    base["end"] = {"duration": 6.0, "dt": 0.01}
    base["sensors"] = {"noise": {"phi": "0.2deg", "r": "0.5deg/s"}}
    scs = []
    for k, (tf, pos) in enumerate([(1.0, "5deg"), (1.5, "3deg"), (2.0, "6deg")]):
        d = json.loads(json.dumps(base))
        d["timeline"] = [
            {"at": tf, "stuck": {"aileron": pos}},
            {"at": tf + 1.0, "engage": {"file": str(tmp_path / "ctrl.yaml")}},
        ]
        d["seed"] = k  # fmt: skip
        scs.append(Scenario.from_dict(d))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        batch = run_scenarios(scs)
    for sc, b in zip(scs, batch, strict=True):
        a = _run(sc)
        assert a.stop_reason == b.stop_reason and a.time.size == b.time.size
        assert np.allclose(a.time, b.time, rtol=0, atol=1e-12)  # grid times, other sums
        assert [e["kind"] for e in a.events] == [e["kind"] for e in b.events]
        for k in ("phi", "V", "h", "rudder_cmd", "xi_psi_dot", "n_z"):
            # the same compiled steps; only the sample times of the commands and the noise
            # are formed from other segment starts (and the outputs by compiled C): rounding
            assert np.allclose(a[k], b[k], rtol=1e-9, atol=1e-12, equal_nan=True), k
        assert b.metrics.altitude_lost == pytest.approx(a.metrics.altitude_lost, rel=1e-9)


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.yaml")), ids=lambda p: p.stem)
def test_example_scenarios_load_and_run(path):
    """Every example loads; those no other test runs run here, cut to 4 s (the runs above
    cover the regulated examples in full)."""
    sc = Scenario.load(path)
    covered = {"gtm_aileron_stuck", "gtm_aileron_stuck_regulated", "gtm_nose_high_regulated",
               "gtm_high_bank_regulated"}  # fmt: skip
    if path.stem in covered:
        return
    d = sc.to_dict()
    d["end"]["duration"] = 4.0
    d["timeline"] = [e for e in d["timeline"] if e["at"] < 4.0]
    res = _run(Scenario.from_dict(d))
    assert res.stop_reason == "end time reached" and res.time[-1] == pytest.approx(4.0)
    if sc.controller is not None:
        assert any(e["kind"] == "engage" for e in res.events)
        assert np.all(res["engaged"][res.time > 3.0 + 1e-9] == 1.0)
