"""``upsetlab control design|analyze`` end to end (in process)."""

from __future__ import annotations

import json

import pytest

from upsetlab.cli import main


def run(capsys, *args):
    code = 0
    try:
        main(list(args))
    except SystemExit as exc:
        code = int(exc.code or 0)
    out = capsys.readouterr()
    return code, out.out, out.err


def test_design_and_analyze(tmp_path, capsys):
    ctrl = tmp_path / "ctrl.yaml"
    code, out, err = run(capsys, "control", "design", "gtm", "--regulate", "V,gamma,psi_dot",
                         "--stuck", "aileron=5deg", "--schedule", "V=90:110:5", "--out",
                         str(ctrl), "--mat", str(tmp_path / "ctrl.mat"), "--json")  # fmt: skip
    assert code == 0, err
    d = json.loads(out)
    assert d["free"] == ["thrust", "elevator", "rudder"]
    assert d["schedule"]["values"] == [95.0, 100.0, 105.0, 110.0]
    assert [e["w"] for e in d["excluded"]] == [90.0]
    assert "warning: 1 schedule value(s) refused" in err
    assert ctrl.is_file() and (tmp_path / "ctrl.mat").is_file()
    code, out, err = run(capsys, "control", "analyze", str(ctrl), "--from", "100", "--to", "90",
                         "--plot", str(tmp_path / "p"), "--json")  # fmt: skip
    assert code == 0, err
    a = json.loads(out)
    assert all(a["schedule"]["stable"])
    folds = [sp for sp in a["branch"]["special_points"] if sp["kind"] == "fold"]
    # the closed loop's fold is the open loop's: measured 92.0609 on the shipped gtm (stop 22);
    # 1e-3: the fold is located by Newton to 1e-8, the tolerance only absorbs platform round-off
    assert folds and folds[0]["mu"] == pytest.approx(92.0609, abs=1e-3)
    assert (tmp_path / "p_schedule.png").is_file() and (tmp_path / "p_branch.png").is_file()


@pytest.mark.parametrize(
    "args",
    [
        ("--schedule", "V=60:120"),
        ("--schedule", "V=60:120:x"),
        ("--regulate", "V,gamma"),
        ("--stuck", "aileron=50deg"),
        ("--method", "pid"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(tmp_path, capsys, args):
    base = {"--regulate": "V,gamma,psi_dot", "--schedule": "V=95:105:3", "--stuck": "aileron=5deg"}
    opts = dict(base)
    opts[args[0]] = args[1]
    flat = [x for kv in opts.items() for x in kv]
    code, _, err = run(capsys, "control", "design", "gtm", *flat)
    assert code == 2
    assert err.startswith("error: ") and err.count("\n") == 1


@pytest.mark.parametrize(
    ("extra", "regulated"),
    [((), ["V", "gamma", "psi_dot", "beta"]),
     (("--stuck", "aileron=5deg"), ["V", "gamma", "psi_dot"])],
)  # fmt: skip
def test_default_regulated_set_matches_the_free_effectors(capsys, extra, regulated):
    """Without --regulate as many variables as free effectors (the paper's p = r): the normal
    GTM's four, three with a stuck surface."""
    code, out, err = run(capsys, "control", "design", "gtm", *extra, "--schedule", "V=95:105:3",
                         "--json")  # fmt: skip
    assert code == 0, err
    assert json.loads(out)["regulated"] == regulated
