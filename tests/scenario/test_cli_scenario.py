"""``upsetlab scenario run`` and ``upsetlab sweep`` from the command line."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from upsetlab.cli import main

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "scenarios"


def _run(capsys, *args):
    code = 0
    try:
        main(list(args))
    except SystemExit as exc:
        code = exc.code or 0
    out = capsys.readouterr()
    return code, out.out, out.err


def test_scenario_run_json_plot_html(tmp_path, capsys):
    f = tmp_path / "s.yaml"
    shutil.copy(EXAMPLES / "gtm_aileron_stuck.yaml", f)
    png, html = str(tmp_path / "th.png"), str(tmp_path / "v.html")
    code, out, err = _run(
        capsys, "scenario", "run", str(f), "--json", "--plot", png, "--html", html
    )
    d = json.loads(out)
    assert code == 0 and err == ""
    assert d["stop_reason"].startswith("ground contact") and d["success"] is False
    assert d["metrics"]["altitude_lost"] == pytest.approx(1000.0, abs=1.0)
    assert (tmp_path / "th.png").exists() and (tmp_path / "v.html").exists()
    # text output: a failed run exits 1 after printing its metrics
    code, out, _ = _run(capsys, "scenario", "run", str(f))
    assert code == 1 and "altitude lost" in out and "failed: ground contact" in out


def test_scenario_errors_are_one_line(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("schema: upsetlab.scenario/1\naircraft: {model: gtm}\n"
                   "initial: {trim: {V: 5deg}}\nend: {duration: 1}\n")  # fmt: skip
    code, out, err = _run(capsys, "scenario", "run", str(bad))
    assert code == 2 and err.count("\n") == 1 and "expected a velocity" in err
    code, _, err = _run(capsys, "scenario", "run", str(EXAMPLES / "gtm_aileron_stuck.yaml"),
                        "--plot", str(tmp_path / "missing" / "a.png"))  # fmt: skip
    assert code == 2 and "does not exist" in err
    code, _, err = _run(capsys, "sweep", str(EXAMPLES / "gtm_aileron_stuck.yaml"),
                        "--vary", "failure.time=1:2:2", "--vary", "failure.time=3,4")  # fmt: skip
    assert code == 2 and "twice" in err


def test_sweep_over_failure_time_and_position(tmp_path, capsys):
    import pandas as pd

    f = tmp_path / "s.yaml"
    f.write_text(
        (EXAMPLES / "gtm_aileron_stuck.yaml").read_text().replace("duration: 60", "duration: 6")
    )
    out_file = tmp_path / "r.parquet"
    code, out, err = _run(capsys, "sweep", str(f), "--vary", "failure.time=1:3:3",
                          "--vary", "failure.position=uniform(0,0.1)", "--samples", "2",
                          "--seed", "4", "--out", str(out_file))  # fmt: skip
    assert code == 0, err
    t = pd.read_parquet(out_file)
    assert len(t) == 6 and (t["status"] == 0).all()
    assert sorted(t["failure.time"].unique()) == [1.0, 2.0, 3.0]
    assert t["failure.position"].between(0, 0.1).all()
    # a later failure leaves less time to lose height in a 6 s run
    by_time = t.groupby("failure.time")["altitude_lost"].mean()
    assert by_time[1.0] > by_time[3.0]
    assert "6 cases" in out
