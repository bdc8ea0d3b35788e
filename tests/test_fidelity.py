"""upsetlab.ident.fidelity: eigenvalue pairing, coefficient errors, trims, special points."""

from __future__ import annotations

import math

import numpy as np
import pytest

from upsetlab.ident.fidelity import (
    coefficient_errors,
    eigenvalue_errors,
    pair_eigenvalues,
    trim_comparison,
)


def test_pairing_by_assignment():
    lb = np.array([-1.0 + 2j, -1.0 - 2j, -0.01, 0.1, -5.0])
    la = np.array([-5.1, 0.11, -1.05 - 2.1j, -0.012, -1.05 + 2.1j])  # shuffled, perturbed
    pa, pb = pair_eigenvalues(la, lb)
    np.testing.assert_allclose(pa, [-1.05 + 2.1j, -1.05 - 2.1j, -0.012, 0.11, -5.1])
    err = eigenvalue_errors(la, lb)
    # |dl| / (|l| + 0.05) by hand for the real root at 0.1: 0.01 / 0.15
    assert err[3] == pytest.approx(0.01 / 0.15)
    with pytest.raises(ValueError, match="cannot be paired"):
        pair_eigenvalues(la[:3], lb)


def test_special_points_pair_one_to_one():
    """Six stability changes of the reference and one of the model (as a ramp GTM against
    gtm-tables): the model's point is the partner of the nearest reference point only; the
    others have none. Endpoints are not paired; kinds and labels never mix."""
    from upsetlab.bifurcation.fidelity import pair_points

    def pt(kind, mu, label=None):
        return {"kind": kind, "label": label or kind, "mu": mu, "alpha": math.radians(mu / 10)}

    b = [pt("endpoint", 100.0), *(pt("stability-change", m) for m in
         (92.13, 76.83, 73.03, 70.74)), pt("actuator-limit", 73.08, "thrust max")]  # fmt: skip
    a = [pt("stability-change", 77.05), pt("actuator-limit", 73.28, "thrust max"),
         pt("actuator-limit", 76.9, "rudder min")]  # fmt: skip
    pairs = pair_points(a, b)
    assert [p["mu_b"] for p in pairs] == [92.13, 76.83, 73.03, 70.74, 73.08]
    assert [p["mu_a"] for p in pairs] == [None, 77.05, None, None, 73.28]
    assert pairs[1]["d_mu"] == pytest.approx(0.22)
    assert pairs[4]["d_alpha_deg"] == pytest.approx(0.02)
    # two and two: the assignment of least total distance, which keeps the order (greedy
    # closest-first would pair 51 with 50.9 and leave 50 with 52.5)
    b2 = [pt("fold", 50.0), pt("fold", 51.0)]
    a2 = [pt("fold", 50.9), pt("fold", 52.5)]
    assert [p["mu_a"] for p in pair_points(a2, b2)] == [50.9, 52.5]


def test_model_against_itself_is_exact():
    ce = coefficient_errors("gtm", "gtm", n_points=500)
    assert all(r["rms_error"] == 0.0 and r["max_error"] == 0.0 for r in ce.rows)
    assert set(ce.to_dataframe().index) == {"CX", "CY", "CZ", "Cl", "Cm", "Cn"}
    tc = trim_comparison("gtm", "gtm", [{"kind": "level", "V": 100.0},
                                        {"kind": "turn", "V": 90.0,
                                         "bank": math.radians(20)}])  # fmt: skip
    s = tc.summary()
    assert s["converged"] == 2 and s["max_d_alpha_deg"] == 0.0 and s["eig_err_max"] == 0.0
    assert tc.to_dict()["summary"]["cases"] == 2


def test_bad_box_and_case():
    from upsetlab.errors import InputError

    with pytest.raises(InputError, match="box.alpha"):
        coefficient_errors("gtm", "gtm", box={"alpha": [0.3, 0.1]}, n_points=100)
    with pytest.raises(InputError, match="kind 'spin'"):
        trim_comparison("gtm", "gtm", [{"kind": "spin", "V": 100.0}])


def test_compare_cli(tmp_path, capsys):
    import json

    from upsetlab.cli import main
    from upsetlab.store import Store

    db = str(tmp_path / "f.sqlite")
    try:
        main(["compare", "gtm", "gtm", "--points", "300", "--no-branch", "--json",
              "--plot", str(tmp_path), "--save", "--tag", "self", "--db", db])  # fmt: skip
    except SystemExit as exc:
        assert exc.code in (0, None)
    out = capsys.readouterr()
    data = json.loads(out.out)
    assert data["model_a"] == data["model_b"] == "gtm"
    assert data["trims"]["summary"]["max_d_alpha_deg"] == 0.0
    assert len(data["plots"]) == 3 and all((tmp_path / p).exists() for p in data["plots"])
    assert "saved " in out.err
    with Store(db) as st:  # the saved report is the printed one
        (rec,) = st.query(kind="fidelity", tag="self")
        back = st.load(rec.id)
        assert rec.model_name == "gtm" and rec.inputs["cli"]["points"] == 300
        assert back.coefficients.rows == data["coefficients"]["rows"]
    with pytest.raises(SystemExit) as exc:
        main(["compare", "gtm", "no-such-model"])
    assert exc.value.code == 2
