"""The analysis pages' work without a browser: form values -> results -> plotly figures, tables.

Numbers are checked against the library called directly and against values measured on the
shipped gtm (stop 22; the stuck-aileron GTM folds at 92.0609 ft/s).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from upsetlab.errors import InputError, UpsetlabError
from upsetlab.ui import figures
from upsetlab.ui.tasks import analysis as A

STUCK = {"model": "gtm", "motion": "level", "V": "100", "altitude": "0", "stuck": "aileron=5deg"}


@pytest.fixture(scope="module")
def stuck_branch():
    """The stuck-aileron GTM continued in V from 100 down to 90 ft/s, as the page asks."""
    seen: list[float] = []
    out = A.run_continuation({**STUCK, "parameter": "V", "from": "100", "to": "90"},
                             lambda f, s: seen.append(f))  # fmt: skip
    return out, seen


def test_trim_from_form_values_equals_the_library_trim():
    from upsetlab.analysis.motions import turn
    from upsetlab.analysis.trim import trim
    from upsetlab.catalog import load_model

    out = A.run_trim({"model": "gtm", "motion": "turn", "V": "110ft/s", "bank": "20deg",
                      "altitude": "1000", "damage": "vertical_tail=0.5"})  # fmt: skip
    t = out["trim"]
    direct = trim(load_model("gtm"), turn(110.0, bank=math.radians(20.0), altitude=1000.0),
                  params={"damage.vertical_tail": 0.5})  # fmt: skip
    assert t["converged"] and direct.converged
    # same equations, same Newton: the same point to round-off of the solver (tol 1e-10 scaled)
    for k, v in direct.controls.items():
        assert t["controls"][k] == pytest.approx(v, abs=1e-9)
    assert t["state"]["phi"] == pytest.approx(math.radians(20.0), abs=1e-12)
    rows = {(r["group"], r["name"]): r for r in figures.trim_rows(t, out["units"])}
    # display units: angles and surfaces in degrees, thrust in lbf
    assert float(rows[("state", "phi")]["value"]) == pytest.approx(20.0, rel=1e-5)
    assert rows[("effector", "elevator")]["unit"] == "deg"
    assert float(rows[("effector", "elevator")]["value"]) == pytest.approx(
        math.degrees(direct.controls["elevator"]), rel=1e-5)  # fmt: skip
    assert rows[("effector", "thrust")]["unit"] == "lbf"
    assert rows[("regulated", "phi")]["note"] == "set point 20"
    # the modes table: each oscillatory mode's damping and frequency are those of its eigenvalue
    modes = {r["mode"]: r for r in figures.mode_rows(out["modes"])}
    sp = next(m for m in out["modes"] if m["name"] == "short period")
    re, im = sp["eigenvalue"]
    assert float(modes["short period"]["damping"]) == pytest.approx(-re / math.hypot(re, im),
                                                                   rel=1e-5)  # fmt: skip
    assert float(modes["short period"]["frequency (rad/s)"]) == pytest.approx(
        math.hypot(re, im), rel=1e-5
    )
    assert {"short period", "phugoid", "Dutch roll"} <= set(modes)


def test_stuck_effector_drops_beta_and_ipopt_mode_imposes_limits():
    out = A.run_trim(STUCK)
    t = out["trim"]
    assert t["converged"] and t["stuck"] == ["aileron"]
    assert "beta dropped" in out["notes"][0]
    from upsetlab.analysis.motions import SteadyMotion
    from upsetlab.analysis.trim import trim
    from upsetlab.catalog import load_model

    direct = trim(load_model("gtm"), SteadyMotion(100.0, {"gamma": 0.0, "psi_dot": 0.0}),
                  stuck={"aileron": math.radians(5.0)})  # fmt: skip
    # the form's "5deg" is the library's radians(5): the same trim to the solver's round-off
    assert t["state"]["phi"] == pytest.approx(direct.state["phi"], abs=1e-10)
    assert t["outputs"]["beta"] == pytest.approx(direct.outputs["beta"], abs=1e-10)
    assert t["state"]["phi"] < 0 and t["outputs"]["beta"] < 0  # banks and slips left
    # IPOPT mode keeps all four regulated variables with three free effectors: it meets the
    # equations f = 0 and minimises the regulated errors, and says so
    ip = A.run_trim({**STUCK, "method": "ipopt"})["trim"]
    assert ip["method"] == "ipopt" and ip["regulated_met"] is False and out["notes"]
    # on a square motion IPOPT (polished by Newton) finds Newton's trim
    nt = A.run_trim({"model": "gtm", "V": "100"})["trim"]
    ip = A.run_trim({"model": "gtm", "V": "100", "method": "ipopt"})["trim"]
    assert ip["converged"] and ip["regulated_met"]
    for k, v in nt["controls"].items():
        assert ip["controls"][k] == pytest.approx(v, abs=1e-8)  # both converged to 1e-10 scaled


def test_held_effector_trim_is_a_level_trim_of_another_speed():
    # hold the thrust of the 100 ft/s level trim (5.7015 lbf) and regulate gamma = psi_dot =
    # beta = 0 only: Newton lands on the other level equilibrium with that thrust (the front
    # side of the thrust curve); the level trim at that speed must need the same thrust
    t100 = A.run_trim({"model": "gtm", "V": "100"})["trim"]["controls"]["thrust"]
    held = A.run_trim({"model": "gtm", "motion": "general", "held": f"thrust={t100!r}",
                       "regulate": "gamma=0,psi_dot=0,beta=0"})["trim"]  # fmt: skip
    assert held["converged"] and held["held"] == ["thrust"]
    V = held["outputs"]["V"]
    # not the 100 ft/s trim: measured 133.8617 ft/s on the shipped gtm (stop 22; 106.6902 on
    # b8e2279's: level thrust is flat in V near its minimum, so the other speed of the same
    # thrust moves far with small changes of drag); 1e-3: Newton converges to 1e-10 scaled,
    # the tolerance only absorbs platform round-off
    assert V == pytest.approx(133.8617, abs=1e-3)
    again = A.run_trim({"model": "gtm", "V": repr(V)})["trim"]
    assert again["controls"]["thrust"] == pytest.approx(t100, rel=1e-8)  # both to 1e-10 scaled
    assert again["controls"]["elevator"] == pytest.approx(held["controls"]["elevator"], abs=1e-8)
    # the held thrust as the continuation parameter
    out = A.run_continuation({"model": "gtm", "motion": "general", "held": f"thrust={t100!r}",
                              "regulate": "gamma=0,psi_dot=0,beta=0", "parameter": "thrust",
                              "from": repr(t100), "to": "6.5lbf", "max_steps": "40"})  # fmt: skip
    # the level thrust of the source tables is not monotone in V above 100 ft/s (gtm-tables:
    # 5.78 lbf at 100, 5.98 at 102, 5.64 at 110, 6.10 at 122 ft/s), nor is the polynomial's:
    # the held thrust folds at 6.0919 (V 121 ft/s), 5.6700 (108.8) and 6.0318 (102.8) lbf
    # and the branch comes back to the held value on the 100 ft/s trim, the other
    # equilibrium of that thrust (1e-3: folds located by Newton to 1e-8)
    br = out["branch"]
    pts = br["points"]
    folds = [sp["mu"] for sp in br["special_points"] if sp["kind"] == "fold"]
    assert folds == pytest.approx([6.0919, 5.6700, 6.0318], abs=1e-3)
    assert pts[0]["mu"] == t100 and pts[-1]["mu"] == pytest.approx(t100, abs=1e-9)
    assert pts[-1]["outputs"]["V"] == pytest.approx(100.0, abs=1e-6)
    with pytest.raises(InputError, match="not held"):
        A.run_continuation({"model": "gtm", "V": "100", "parameter": "thrust", "from": "5",
                            "to": "6"})  # fmt: skip


def test_bad_form_values_are_refused_naming_the_field():
    with pytest.raises(InputError, match="model: '../etc/passwd'"):
        A.run_trim({"model": "../etc/passwd", "V": "100"})
    with pytest.raises(InputError, match="file name"):
        A.run_trim({"model": "spec.yaml", "V": "100"})
    with pytest.raises(InputError, match="V"):
        A.run_trim({"model": "gtm", "V": "5deg"})
    with pytest.raises(InputError, match="damage: 'wing'"):
        A.run_trim({"model": "gtm", "V": "100", "damage": "wing=1"})
    with pytest.raises(InputError, match="stuck aileron: position"):
        A.run_trim({"model": "gtm", "V": "100", "stuck": "aileron=40deg"})
    with pytest.raises(InputError, match="engines_out"):
        A.run_trim({"model": "gtm", "V": "100", "engines_out": "engine_3"})
    with pytest.raises(InputError, match="bank"):
        A.run_trim({"model": "gtm", "V": "100", "motion": "turn"})
    with pytest.raises(InputError, match="max_steps: 1.5 is not a whole number"):
        A.run_continuation({**STUCK, "parameter": "V", "from": "100", "to": "99",
                            "max_steps": "1.5"})  # fmt: skip
    with pytest.raises(InputError, match="schedule n"):
        A.run_control({**STUCK, "schedule": "V=95:105:2.5"})
    with pytest.raises(InputError, match="aileron.position"):
        A.run_continuation({**STUCK, "stuck": "", "parameter": "aileron.position",
                            "from": "0", "to": "5deg"})  # fmt: skip


def test_continuation_finds_the_folds_with_their_diagnosis(stuck_branch):
    out, seen = stuck_branch
    rows = figures.special_point_rows(out["branch"])
    folds = [r for r in rows if r["kind"] == "fold"]
    # measured on the shipped gtm (stop 22): the narrow S of two folds at 92.0609 and 92.3736
    # (located by Newton to 1e-8, so 4 decimals are exact; gtm-tables 92.30, 92.55)
    assert [round(r["mu"], 4) for r in folds] == [92.0609, 92.3736]
    assert all(r["label"] == "fold (transmission-zero-at-origin)" for r in folds)
    assert folds[0]["diagnosis"].startswith("a transmission zero at the origin")
    # Hopf points (measured, in the order of the branch): a pair crosses at 97.3431 and
    # 92.2224 ft/s above the S (where the table model gtm-tables changes stability too, at
    # 98.38 and 93.37, at table kinks), at 92.0502 on its middle sheet, and at 90.7595
    # below it; every crossing is located (no "stability change" row).
    # 1e-3: each Hopf point is located by Newton to 1e-8, this only absorbs round-off
    hopf = [r for r in rows if r["kind"] == "hopf"]
    assert [r["mu"] for r in hopf] == pytest.approx([97.3431, 92.2224, 92.0502, 90.7595],
                                                    abs=1e-3)  # fmt: skip
    assert [r["label"] for r in hopf] == ["Hopf (subcritical)"] * 2 + [
        "Hopf (supercritical)", "Hopf (subcritical)"]  # fmt: skip
    assert [r for r in rows if r["kind"] == "stability-change"] == []
    # progress is reported along the run, increasing, ending near 1
    assert len(seen) > 5 and seen == sorted(seen) and seen[-1] > 0.9


def test_branch_figure_styles_follow_stability_and_limits(stuck_branch):
    out, _ = stuck_branch
    br = out["branch"]
    fig = figures.branch_figure(br, ["alpha", "rudder"], units=out["units"])
    arr = figures.branch_arrays(br)
    lines = [t for t in fig.data if t.mode == "lines"]
    # every line trace has one style; its points are all stable (solid) or all unstable (dashed)
    mu = arr["mu"]
    for t in lines:
        idx = [int(np.argmin(np.abs(mu - x))) for x in t.x]
        inner = idx[:-1] if len(idx) > 1 else idx  # the last point is shared with the next run
        assert all(arr["stable"][i] == (t.line.dash == "solid") for i in inner)
    # the alpha panel is in degrees: the first point's alpha (rad) times 180/pi
    alpha0 = next(t for t in lines if t.yaxis == "y")
    assert alpha0.y[0] == pytest.approx(math.degrees(arr["vars"]["alpha"][0]), rel=1e-12)
    # one marker per special point and panel where the variable is recorded (no endpoints)
    markers = [t for t in fig.data if t.mode == "markers"]
    n_special = sum(sp["kind"] != "endpoint" for sp in br["special_points"])
    assert len(markers) == 2 * n_special
    fold = next(t for t in markers if t.meta["special_point"] == "fold")
    assert "transmission zero at the origin" in fold.hovertext[0]
    # the rudder's limits shade its panel (two bands beyond +-30 deg)
    bands = [s for s in fig.layout.shapes if s.yref == "y2"]
    assert sorted(round(v, 6) for s in bands for v in (s.y0, s.y1) if abs(abs(v) - 30) < 1e-6) \
        == [-30.0, 30.0]  # fmt: skip
    with pytest.raises(InputError, match="not recorded"):
        figures.branch_figure(br, ["nonsense"])


def test_weight_is_continued_as_mass_and_damage_fractions():
    out = A.run_continuation({"model": "gtm", "motion": "level", "V": "100",
                              "parameter": "weight", "from": "57.75lbf", "to": "60lbf",
                              "max_steps": "60"})  # fmt: skip
    br = out["branch"]
    assert br["parameter"] == "mass"
    g = 32.174  # the GTM's constant gravity (ft/s^2)
    assert br["points"][0]["mu"] == pytest.approx(57.75 / g, rel=1e-12)
    out = A.run_continuation({"model": "gtm", "motion": "level", "V": "100",
                              "parameter": "damage.vertical_tail", "from": "0", "to": "0.3",
                              "max_steps": "40"})  # fmt: skip
    assert out["branch"]["parameter"] == "damage.vertical_tail"
    assert out["branch"]["points"][0]["mu"] == 0.0


def test_control_design_refuses_beyond_the_fold_and_gives_margins():
    from upsetlab.errors import UpsetlabWarning

    with pytest.warns(UpsetlabWarning, match="refused"):
        out = A.run_control({"model": "gtm", "motion": "level", "V": "100", "stuck": "aileron=5deg",
                             "regulate_names": "V,gamma,psi_dot", "schedule": "V=90:110:5",
                             "cl_from": "100", "cl_to": "96"})  # fmt: skip
    reg = out["regulator"]
    rows = figures.regulator_rows(reg, out["margins"])
    refused = [r for r in rows if r["status"] == "refused"]
    assert [r["w"] for r in refused] == ["90"]
    assert "beyond the fold" in refused[0]["reason"] and "92.0609" in refused[0]["reason"]
    # measured on the shipped gtm (stop 22): gain margin 24.01 dB, phase margin 67.96 deg at
    # 95 ft/s, the worst of the schedule (>= 40.7 dB, >= 68.0 deg at 100-110); 0.05: the
    # crossovers are roots found numerically by python-control, this absorbs their round-off
    m95 = next(m for m in out["margins"] if m["w"] == 95.0)
    assert m95["min_gain_margin_db"] == pytest.approx(24.01, abs=0.05)
    assert m95["min_phase_margin_deg"] == pytest.approx(67.96, abs=0.05)
    assert all(m["min_gain_margin_db"] > 40.0 and m["min_phase_margin_deg"] > 67.5
               for m in out["margins"] if m["w"] >= 100.0)  # fmt: skip
    fig = figures.schedule_figure(reg, out["margins"])
    assert any(t.name == "refused" for t in fig.data)
    cl = out["closed_loop"]
    # the closed loop's equilibria are the trims: det A_cl / (det J det Ki) = 1 (docs/control.md)
    assert np.allclose(cl["det_ratio"], 1.0, atol=1e-8)
    assert len(figures.closed_loop_figure(cl).data) >= 4


def test_scenario_text_runs_with_events_and_view():
    text = A.example_scenarios()["gtm_aileron_stuck"]
    out = A.run_scenario_text({"text": text, "duration": "4", "max_frames": "200"})
    run = out["run"]
    assert run["time"][-1] == pytest.approx(4.0, abs=1e-9)
    assert [e["kind"] for e in run["events"]] == ["stuck"]
    # the stuck position of the file (5 deg) reaches the run's event record in radians
    assert run["events"][0]["detail"]["aileron"] == pytest.approx(math.radians(5.0), abs=1e-12)
    fig = figures.time_history_figure(run, ["phi", "aileron_actuator"], limits=out["limits"],
                                      units=out["units"])  # fmt: skip
    vlines = [s for s in fig.layout.shapes if s.type == "line"]
    assert len(vlines) == 2 and {s.x0 for s in vlines} == {2.0}  # the event, in both panels
    phi, act = fig.data[0], fig.data[1]
    assert np.allclose(phi.y, np.degrees(run["channels"]["phi"]), rtol=1e-12)
    assert np.allclose(act.y, np.degrees(run["channels"]["aileron_actuator"]), rtol=1e-12)
    # the aileron's limits (+-20 deg) shade its panel; the event's hover says what happened
    bands = {round(v, 9) for sh in fig.layout.shapes if sh.type == "rect" for v in (sh.y0, sh.y1)}
    assert {-20.0, 20.0} <= bands
    ev = next(t for t in fig.data if t.name == "events")
    assert "stuck" in ev.hovertext[0] and "aileron" in ev.hovertext[0]
    assert "window.upsetlabView" in out["view"] and "http" not in out["view"].split("<script>")[1]


def test_scenario_text_is_data_only():
    good = A.example_scenarios()["gtm_aileron_stuck"]
    with pytest.raises(UpsetlabError, match="tag .* is refused"):
        A.parse_scenario("!!python/object/apply:os.system ['true']")
    with pytest.raises(InputError, match="bytes"):
        A.parse_scenario(good + "#" * A.MAX_SCENARIO_BYTES)
    with pytest.raises(UpsetlabError, match="aircraft.model"):
        A.parse_scenario(good.replace("model: gtm", "model: /etc/passwd"))
    with pytest.raises(InputError, match="duration"):
        A.parse_scenario(good, duration=-1.0)


def test_envelope_figure_from_a_small_envelope():
    out = A.run_envelope({"model": "gtm", "x": "V", "y": "gamma", "x_from": "65", "x_to": "85",
                          "y_from": "-0.05", "y_to": "0.05", "nx": "5", "ny": "3"})  # fmt: skip
    env = out["envelope"]
    rows = figures.envelope_rows(env)
    thrust = [c for c in env["curves"] if c["kind"] == "actuator-limit"
              and c.get("effector") == "thrust" and c.get("bound") == "max"]  # fmt: skip
    assert thrust and rows
    # thrust max at V = 73.1092 ft/s at gamma = 0: the level branch's limit (continue_trim,
    # measured on the shipped gtm, stop 22). 1e-3: the curve is a polyline of converged limit
    # points 0.002 rad apart in gamma; its chord at gamma = 0 is off by 3e-5 ft/s (measured)
    pts = np.asarray(thrust[0]["points"])
    v0 = np.interp(0.0, pts[:, 1], pts[:, 0]) if pts[0, 1] < pts[-1, 1] else \
        np.interp(0.0, pts[::-1, 1], pts[::-1, 0])  # fmt: skip
    assert v0 == pytest.approx(73.1092, abs=1e-3)
    fig = figures.envelope_figure(env)
    grid = [t for t in fig.data if t.name and t.name.startswith("grid")]
    assert sum(len(t.x) for t in grid) == 5 * 3


def test_branch_figure_on_a_made_up_branch():
    # seven points: stable for mu < 3, the elevator beyond its limit for 2 <= mu <= 4
    pts = [{"mu": float(m), "stable": m < 3, "within_limits": not 2 <= m <= 4,
            "state": {"phi": 0.0}, "controls": {"elevator": 0.1 * m},
            "outputs": {"alpha": 0.01 * m}} for m in range(7)]  # fmt: skip
    sp = {"kind": "fold", "mu": 5.0, "state": {}, "controls": {"elevator": 0.5}, "outputs": {},
          "stable": False, "info": {}, "converged": True,
          "diagnosis": {"primary": "transmission-zero-at-origin", "summary": "a zero"}}  # fmt: skip
    branch = {"points": pts, "special_points": [sp], "parameter": "V",
              "limits": {"elevator": [-0.3, 0.35]}}  # fmt: skip
    fig = figures.branch_figure(branch, ["elevator"])
    runs = [(t.name, [float(x) for x in t.x], t.line.dash, t.opacity)
            for t in fig.data if t.mode == "lines"]  # fmt: skip
    assert runs == [
        ("stable", [0.0, 1.0, 2.0], "solid", 1.0),
        ("stable, beyond a limit", [2.0, 3.0], "solid", 0.35),
        ("unstable, beyond a limit", [3.0, 4.0, 5.0], "dash", 0.35),
        ("unstable", [5.0, 6.0], "dash", 1.0),
    ]
    # the elevator in degrees; bands beyond -0.3 and 0.35 rad; the interval beyond shaded
    assert fig.data[0].y[-1] == pytest.approx(math.degrees(0.2), rel=1e-12)
    rects = [s for s in fig.layout.shapes if s.type == "rect"]
    assert [(s.x0, s.x1) for s in rects if s.yref == "paper" or "domain" in str(s.yref)] == [
        (2.0, 4.0)]  # fmt: skip
    ys = sorted(round(v, 9) for s in rects if s.yref == "y" for v in (s.y0, s.y1))
    assert round(math.degrees(-0.3), 9) in ys and round(math.degrees(0.35), 9) in ys
    mark = next(t for t in fig.data if t.mode == "markers")
    assert (mark.x[0], mark.y[0]) == (5.0, pytest.approx(math.degrees(0.5)))
    assert mark.text[0] == "fold (transmission-zero-at-origin)" and "a zero" in mark.hovertext[0]


def test_a_stored_model_runs_a_scenario_and_unknown_names_are_refused(tmp_path):
    from upsetlab.catalog import load_spec
    from upsetlab.store import Store

    db = f"sqlite:///{tmp_path / 'store.sqlite'}"
    with Store(db) as st:
        st.save_model(load_spec("gtm"), name="stored_gtm")
    text = A.example_scenarios()["gtm_aileron_stuck"].replace("model: gtm", "model: stored_gtm")
    out = A.run_scenario_text({"text": text, "duration": "2.5", "save": True}, db=db)
    ref = A.run_scenario_text({"text": A.example_scenarios()["gtm_aileron_stuck"],
                               "duration": "2.5"})  # fmt: skip
    # the same spec under another name: the same run to the last bit (same compiled equations)
    assert out["model"] == "stored_gtm"
    assert out["run"]["channels"]["phi"] == ref["run"]["channels"]["phi"]
    with Store(db) as st:
        assert st.record(out["saved"]).model_name == "stored_gtm"
    with pytest.raises(InputError, match="neither a built-in model"):
        A.run_trim({"model": "no_such_model", "V": "100"}, db=db)
