"""Command line: models, simulate, schema; one-line errors with exit code 2."""

from __future__ import annotations

import json
import math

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


def test_models_list_json(capsys, refdata):
    code, out, _ = run(capsys, "models", "list", "--json")
    assert code == 0
    names = {m["name"] for m in json.loads(out)}
    assert {"f16-tables", "gtm-tables", "nesc-brick"} <= names


def test_models_show_json(capsys, refdata):
    code, out, _ = run(capsys, "models", "show", "f16-tables", "--json")
    assert code == 0
    info = json.loads(out)
    assert info["mass_slug"] == pytest.approx(636.94)
    assert info["xcg_fraction"] == pytest.approx(0.35)
    assert info["steady_states"] == ["phi", "theta", "psi", "p", "q", "r", "u", "v", "w"]
    assert [e["name"] for e in info["effectors"]] == ["throttle", "elevator", "aileron", "rudder"]


def test_models_show_latex(capsys, refdata):
    code, out, _ = run(capsys, "models", "show", "f16-tables", "--latex")
    assert code == 0 and out.startswith("\\begin{aligned}")


def test_simulate_json_matches_the_python_api(capsys, refdata, f16_tables):
    from upsetlab.sim import simulate

    code, out, _ = run(
        capsys, "simulate", "f16-tables", "--initial", "V=502,alpha=0.03691,theta=0.03691,h=0",
        "--controls", "throttle=0.1385,elevator=-0.7588deg", "--duration", "2", "--json",
    )  # fmt: skip
    assert code == 0
    data = json.loads(out)
    assert set(data) >= {"time", "channels"}
    ch = data["channels"]
    assert {"V", "alpha", "theta", "h", "elevator_cmd"} <= set(ch)
    assert len(data["time"]) == 201 and data["time"][-1] == pytest.approx(2.0)
    # angles in radians: the elevator command -0.7588 deg
    assert ch["elevator_cmd"][0] == pytest.approx(math.radians(-0.7588), rel=1e-12)
    ref = simulate(f16_tables, {"V": 502, "alpha": 0.03691, "theta": 0.03691, "h": 0},
                   {"throttle": 0.1385, "elevator": math.radians(-0.7588)}, 2.0)  # fmt: skip
    assert ch["alpha"][-1] == pytest.approx(float(ref["alpha"][-1]), rel=1e-12)


def test_simulate_csv(tmp_path, capsys, refdata):
    path = tmp_path / "run.csv"
    code, _, _ = run(capsys, "simulate", "f16-tables", "--initial", "V=502,alpha=2deg,h=3000",
                     "--duration", "1", "--csv", str(path))  # fmt: skip
    assert code == 0
    header = path.read_text().splitlines()[0].split(",")
    assert header[0] == "time" and "alpha" in header


def test_schema_command(capsys):
    code, out, _ = run(capsys, "schema")
    assert code == 0 and "upsetlab.aircraft/1" in json.loads(out)["title"]


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["simulate", "no-such-model"], "not a built-in model"),
        (["simulate", "f16-tables", "--initial", "V=fast"], "--initial V"),
        (["simulate", "f16-tables", "--initial", "speed=502"], "speed"),
        (["simulate", "f16-tables", "--controls", "flap=1"], "flap"),
        (["simulate", "f16-tables", "--duration", "-1"], "--duration"),
        (["simulate", "f16-tables", "--stuck", "aileron=40deg"], "outside the limits"),
        (["simulate", "f16-tables", "--set", "xcg"], "NAME=VALUE"),
        (["simulate", "f16-tables", "--set", "wingspan=3"], "wingspan"),
        (["simulate", "f16-tables", "--method", "euler"], "method"),
        (["simulate", "f16-tables", "--duration", "abc"], "--duration"),
        (["models", "show", "missing.yaml"], "does not exist"),
    ],
)
def test_bad_input_one_line_exit_2(capsys, refdata, args, needle):
    code, out, err = run(capsys, *args)
    assert code == 2, (code, err)
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and needle in lines[0], err
    assert "Traceback" not in err


def test_bad_spec_file_one_line(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("schema: upsetlab.aircraft/1\nname: x\nmass: {mass: -1}\n")
    code, _, err = run(capsys, "models", "show", str(bad))
    assert code == 2 and "mass" in err and len(err.strip().splitlines()) == 1


def test_debug_shows_traceback(capsys, refdata):
    from upsetlab.errors import InputError

    with pytest.raises(InputError):
        main(["simulate", "no-such-model", "--debug"])
