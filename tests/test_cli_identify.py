"""``upsetlab identify``: terms, fit statistics, PSE curve; bad input gives one line."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from upsetlab.cli import main


@pytest.fixture
def csv(tmp_path):
    rng = np.random.default_rng(3)
    a = rng.uniform(-0.2, 0.6, 4000)
    e = rng.uniform(-0.4, 0.3, 4000)
    cz = -0.1 - 4.5 * a + 2.0 * a**2 - 0.4 * e + 0.3 * a * e + rng.normal(0, 0.002, a.size)
    path = tmp_path / "cz.csv"
    pd.DataFrame({"alpha": a, "elevator": e, "CZ": cz}).to_csv(path, index=False)
    return path


def run(capsys, *args):
    code = 0
    try:
        main(list(args))
    except SystemExit as exc:
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


def test_identify_json_finds_the_terms(csv, capsys, tmp_path):
    code, out, _ = run(capsys, "identify", str(csv), "--target", "CZ", "--inputs",
                       "alpha,elevator", "--max-order", "alpha=4,elevator=2", "--json",
                       "--plot", str(tmp_path / "pse.png"))  # fmt: skip
    assert code == 0
    d = json.loads(out)
    terms = {tuple(sorted(t["powers"].items())) for t in d["terms"]}
    # the five true terms of the generating polynomial (noise 0.1 % of rms: all identifiable)
    assert terms == {(), (("alpha", 1),), (("alpha", 2),), (("elevator", 1),),
                     (("alpha", 1), ("elevator", 1))}  # fmt: skip
    assert "pse_curve" in d and len(d["pse_curve"]) >= 5
    assert (tmp_path / "pse.png").stat().st_size > 1000


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["--inputs", "alpha,flap", "--max-order", "alpha=2,flap=1"], "flap"),
        (["--inputs", "alpha", "--max-order", "alpha=two"], "--max-order alpha"),
        (["--inputs", "alpha", "--max-order", "alpha=2", "--method", "lasso"], "--method"),
    ],
)
def test_identify_bad_input(csv, capsys, args, needle):
    code, _, err = run(capsys, "identify", str(csv), "--target", "CZ", *args)
    assert code == 2 and needle in err and len(err.strip().splitlines()) == 1
