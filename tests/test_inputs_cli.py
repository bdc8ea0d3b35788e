"""Bad input through the command line: one line naming the option and the value, exit code 2.

A representative subset of ``scripts/bad_inputs.py`` (which runs a few hundred cases, forked
with a timeout and a memory limit): every class of bad input the campaign found once gave a
traceback, a hang, a silently wrong result or a misleading message.
"""

from __future__ import annotations

import json
import os

import pytest

from upsetlab.cli import main


def run(capsys, *args):
    code = 0
    try:
        main(list(args))
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else 1
    out = capsys.readouterr()
    return code, out.out, out.err


def refused(capsys, *args, match: tuple[str, ...]):
    code, _, err = run(capsys, *args)
    lines = [ln for ln in err.splitlines() if ln.strip() and not ln.startswith("warning:")]
    assert code == 2, err
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    for m in match:
        assert m in lines[0], lines[0]
    return lines[0]


TRIM = ("trim", "gtm")
SIM = ("simulate", "gtm", "--initial", "V=100,alpha=0.05,theta=0.05,h=1000", "--duration", "1")


@pytest.mark.parametrize("args, match", [
    # quantities of the wrong dimension (once taken as a number of internal units)
    ((*TRIM, "--speed", "5deg"), ("--speed", "'5deg'", "an angle", "expected a speed")),
    ((*TRIM, "--speed", "100", "--altitude", "3rad"), ("--altitude", "'3rad'", "a length")),
    ((*TRIM, "--speed", "100", "--turn-rate", "5deg"), ("--turn-rate", "an angular rate")),
    ((*TRIM, "--speed", "100", "--gamma", "100ft"), ("--gamma", "'100ft'", "an angle")),
    # physically impossible values (once accepted, trimmed at 9x sea-level density, ...)
    ((*TRIM, "--speed", "100", "--altitude", "-1e5"), ("--altitude", "-100000", "atmosphere")),
    ((*TRIM, "--speed", "-100"), ("--speed", "-100", "expected")),
    ((*TRIM, "--speed", "100", "--gamma", "2"), ("--gamma", "2", "90 deg")),
    ((*TRIM, "--speed", "100", "--set", "mass=-1"), ("--set mass", "-1", "a mass > 0")),
    ((*TRIM, "--speed", "100", "--set", "Ixx=-5"), ("--set Ixx", "-5", "inertia > 0")),
    ((*TRIM, "--speed", "100", "--set", "weight=0"), ("--set weight", "0", "a weight > 0")),
    ((*TRIM, "--speed", "100", "--set", "Izz=20"), ("--set inertia", "triangle")),
    ((*TRIM, "--speed", "100", "--set", "g=0"), ("g", "> 0", "steady")),
    # duplicates and unknown names (once: the last one won / a KeyError)
    ((*TRIM, "--speed", "100", "--set", "mass=1,mass=2"), ("--set", "'mass' is given twice")),
    ((*TRIM, "--speed", "100", "--set", "foo=1"), ("--set", "'foo' is unknown", "mass, Ixx")),
    ((*TRIM, "--speed", "100", "--stuck", "aileron=1deg,aileron=2deg"), ("'aileron'", "twice")),
    ((*TRIM, "--regulate", "V=100,V=200"), ("--regulate", "'V' is given twice")),
    (("simulate", "gtm", "--initial", "V=100,V=200"), ("--initial", "'V' is given twice")),
    (("simulate", "gtm", "--initial", "V=5deg"), ("--initial V", "'5deg'", "a speed")),
    (("simulate", "gtm", "--initial", "foo=1"), ("--initial", "'foo' is unknown", "alpha")),
    ((*SIM, "--controls", "elevator=5ft"), ("--controls elevator", "'5ft'", "an angle")),
    # a simulation without a velocity (once: V = 0, non-finite, exit 0)
    (("simulate", "gtm", "--duration", "1"), ("initial: no velocity given", "V=0 explicitly")),
    # resource requests (once: ran for ever or asked for 74 GiB)
    ((*SIM[:-2], "--duration", "1e9"), ("duration/dt", "samples", "at most")),
    ((*SIM[:-2], "--duration", "10", "--dt", "1e-9"), ("duration/dt", "at most")),
    (("envelope", "gtm", "--grid", "1000000x1000000"), ("--grid", "NX*NY <= 40000")),
    # continuation ranges outside the physical domain (once: mass through zero)
    (("continue", "gtm", "--param", "mass", "--from", "1", "--to", "-1", "--speed", "100"),
     ("mass from -1 to 1", "physical domain", "a mass > 0")),
    (("continue", "gtm", "--param", "V", "--from", "5deg", "--to", "60"),
     ("--from", "'5deg'", "a speed")),
])  # fmt: skip
def test_bad_option_is_one_line_naming_option_value_and_expectation(capsys, args, match):
    refused(capsys, *args, match=match)


def test_output_paths_are_checked_before_the_work(capsys, tmp_path):
    refused(capsys, *SIM, "--csv", str(tmp_path / "no" / "x.csv"),
            match=("--csv", "does not exist"))  # fmt: skip
    refused(capsys, *SIM, "--csv", str(tmp_path / "x.xlsx"), match=("--csv", "'.xlsx'", ".csv"))
    refused(capsys, "linearize", "gtm", "--speed", "100", "--write", str(tmp_path / "a.txt"),
            match=("--write", ".npz"))  # fmt: skip
    refused(capsys, "continue", "gtm", "--param", "V", "--from", "100", "--to", "60", "--plot",
            str(tmp_path / "p.docx"), match=("--plot", ".png"))  # fmt: skip
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize("kind", ["fifo", "dev_zero", "directory", "alias_bomb", "deep"])
def test_spec_files_that_used_to_hang_or_blow_up(capsys, tmp_path, kind):
    if kind == "fifo":
        path = tmp_path / "m.yaml"
        os.mkfifo(path)
        want = "FIFO"
    elif kind == "dev_zero":
        path, want = "/dev/zero", "device"
    elif kind == "directory":
        path, want = tmp_path, "directory"
    elif kind == "alias_bomb":
        path = tmp_path / "m.yaml"
        lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
        lines += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]" for i in range(1, 10)]
        path.write_text("\n".join(lines))
        want = "aliases expand"
    else:
        path = tmp_path / "m.yaml"
        path.write_text("schema: upsetlab.aircraft/1\nname: x\nmass: " + "[" * 5000 + "]" * 5000)
        want = "nesting"  # our depth limit or libyaml's own (newer PyYAML), both one line
    refused(capsys, "models", "show", str(path), match=(str(path), want))


def test_commands_beyond_limits_are_flagged_in_text_and_json(capsys):
    code, out, err = run(capsys, *SIM[:-1], "0.1", "--controls", "elevator=25deg", "--json")
    assert code == 0
    assert "warning: controls.elevator: command 25 deg is beyond the effector limits" in err
    data = json.loads(out)
    assert any("controls.elevator" in w for w in data["warnings"])


def test_a_run_that_goes_non_finite_does_not_exit_0(capsys):
    # RK4 with a 5 s step on an aircraft: unstable integration, the state overflows
    code, _, err = run(capsys, "simulate", "gtm", "--initial", "V=100,h=1000", "--dt", "5",
                       "--duration", "50")  # fmt: skip
    assert code == 1
    assert "warning: simulation: non-finite state" in err


# -- the second campaign: commands the first did not try ------------------------------------------
def _scenario(tmp_path, **change):
    import yaml

    data = {"schema": "upsetlab.scenario/1", "name": "s", "aircraft": {"model": "gtm"},
            "initial": {"trim": {"V": 100, "altitude": 1000}},
            "timeline": [{"at": 0.5, "stuck": {"aileron": "5deg"}}],
            "end": {"duration": 1.0, "dt": 0.01}}  # fmt: skip
    data.update(change)
    p = tmp_path / "s.yaml"
    p.write_text(yaml.safe_dump(data))
    return p


def test_option_checks_come_before_the_work(capsys, tmp_path):
    # each of these once ran (a trim, a compiler, a store) before failing, or did not fail
    dml = tmp_path / "m.dml"
    dml.write_text("<DAVEfunc/>")
    for args, match in [
        (("linearize", "gtm", "--speed", "100", "--outputs", ",,"), ("--outputs", "names nothing")),
        (("continue", "gtm", "--param", "", "--from", "1", "--to", "2"), ("--param", "empty")),
        (("compare", "gtm", "gtm", "--points", str(10**12)), ("--points", "outside 100..")),
        (("compare", "gtm", "gtm", "--plot", str(dml)), ("--plot", "is a file")),
        (("export", "gtm", "--to", "daveml", "--out", str(tmp_path / "no" / "x.dml")),
         ("--out", "does not exist")),
        (("export", "gtm", "--to", "daveml", "--out", str(tmp_path / "x.fmu")),
         ("--out", "'.fmu'", ".dml")),
        (("export", "gtm", "--to", "mat", "--out", str(tmp_path / "x.mat"), "--speed", "-100"),
         ("--speed", "'-100'", "expected comma-separated airspeeds")),
        (("export", "gtm", "--to", "mat", "--out", str(tmp_path / "x.mat"), "--speed", "fast"),
         ("--speed", "'fast'")),
        (("export", "gtm", "--to", "mat", "--out", str(tmp_path / "x.mat"), "--speed", "100",
          "--altitude", "1e7"), ("--altitude", "atmosphere")),
        (("import", str(dml), "--out", str(tmp_path / "m.txt")), ("--out", "'.txt'")),
        (("import", str(tmp_path / "none.dml"), "--out", str(tmp_path / "m.yaml")),
         ("none.dml", "does not exist")),
        (("db", "list", "--db", str(tmp_path)), ("database", "is a folder", "expected")),
        (("db", "list", "--db", str(tmp_path / "s.sqlite"), "--limit", "-1"),
         ("--limit", "-1", "outside 1..")),
        (("control", "design", "gtm", "--schedule", "V=80:120:0"),
         ("--schedule count", "outside 1..200")),
        (("control", "design", "gtm", "--method", "pid"), ("--method", "'pid'", "lqi or ndi")),
        (("control", "design", "gtm", "--out", str(tmp_path / "c.txt")), ("--out", "'.txt'")),
        (("control", "design", "gtm", "--regulate", "V,gamma,psi_dot,beta", "--schedule",
          "bogus=1:2:3"), ("--schedule", "'bogus'", "neither a regulated variable")),
    ]:  # fmt: skip
        refused(capsys, *args, match=match)


def test_csv_rows_dropped_for_non_finite_values_are_reported(capsys, tmp_path):
    f = tmp_path / "d.csv"
    f.write_text("alpha,CZ\n" + "".join(f"{i / 10},{i}\n" for i in range(20)) + "inf,1\n")
    code, _, err = run(capsys, "identify", str(f), "--target", "CZ", "--inputs", "alpha",
                       "--max-order", "1")  # fmt: skip
    assert code == 0
    assert "warning: dropped 1 of 21 rows with NaN or infinite values (in alpha)" in err


def test_scenario_events_are_checked_before_the_run(capsys, tmp_path):
    # a stuck position beyond the limits was applied as given (80 deg of aileron)
    p = _scenario(tmp_path, timeline=[{"at": 0.5, "stuck": {"aileron": "80deg"}}])
    refused(
        capsys,
        "scenario",
        "run",
        str(p),
        match=("timeline stuck at t=0.5 aileron", "position 1.39626", "expected a position"),
    )
    p = _scenario(tmp_path, timeline=[{"at": 0.5, "set": {"wingspan": 3}}])
    line = refused(capsys, "scenario", "run", str(p), match=("'wingspan'", "expected one of"))
    assert len(line) < 500  # the parameters listed compactly
    p = _scenario(tmp_path, timeline=[{"at": 0.2, "command": {"elevator": {"step": "2ft"}}}])
    refused(
        capsys,
        "scenario",
        "run",
        str(p),
        match=("elevator.step", "'2ft' is a length", "expected elevator's unit: angle"),
    )
    p = _scenario(tmp_path, metrics={"pass": {"n_z_range": [3.0, -1.0]}})
    refused(capsys, "scenario", "run", str(p), match=("n_z_range", "expected low < high"))


def test_sweep_options_name_the_option(capsys, tmp_path):
    p = _scenario(tmp_path)
    refused(capsys, "sweep", str(p), "--vary", "=1:2:3", match=("--vary", "'=1:2:3'"))
    refused(capsys, "sweep", str(p), "--vary", "initial.trim.V=uniform(80,100)", "--samples",
            "-3", match=("--samples", "-3", "outside 0.."))  # fmt: skip
    # a path that is no field of a scenario once ran every case with the value ignored
    refused(capsys, "sweep", str(p), "--vary", "bogus.path=1:2:3",
            match=("'bogus'", "unknown field"))  # fmt: skip
    # an address that is not one once gave a ValueError from distributed
    refused(capsys, "sweep", str(p), "--vary", "initial.trim.V=80,90", "--scheduler", "none",
            match=("scheduler", "'none'", "expected 'local' or a Dask address"))  # fmt: skip


def test_regulate_that_names_nothing_and_disengage_first(capsys, tmp_path):
    refused(capsys, "trim", "gtm", "--speed", "100", "--regulate", ",,",
            match=("--regulate", "names nothing"))  # fmt: skip
    p = _scenario(tmp_path, timeline=[{"at": 0.2, "disengage": {}}])
    refused(
        capsys,
        "scenario",
        "run",
        str(p),
        match=("disengage without an engaged controller", "expected an engage event"),
    )


def test_scenario_trim_altitude_outside_the_atmosphere_is_refused(capsys, tmp_path):
    # once only flagged (air data held at the boundary) and run, where `trim` refuses it
    p = _scenario(tmp_path, initial={"trim": {"V": 100, "altitude": -1e6}})
    refused(
        capsys,
        "scenario",
        "run",
        str(p),
        match=("initial.trim.altitude", "-1e+06", "us1976 atmosphere's range"),
    )
