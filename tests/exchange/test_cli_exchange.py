"""``upsetlab export`` and ``upsetlab import``."""

from __future__ import annotations

import json

from scipy.io import loadmat

from upsetlab.cli import main


def cli(args, capsys):
    try:
        main(args)
        code = 0
    except SystemExit as exc:
        code = exc.code
    out, err = capsys.readouterr()
    return code, out, err


def test_import_nesc_f16_then_export_it_again(refdata, tmp_path, capsys):
    d = refdata / "nesc" / "All_models" / "F16_package" / "F16_S119_source"
    spec = tmp_path / "f16.yaml"
    args = ["import", str(d / "F16_aero.dml"), "--inertia", str(d / "F16_inertia.dml")]
    code, out, err = cli([*args, "--out", str(spec), "--json"], capsys)
    assert code == 0, err
    info = json.loads(out)
    assert info["check_cases"] == 16 and info["check_values"] == 144
    assert info["worst_error_over_tolerance"] <= 1.0
    from upsetlab.model.spec import AircraftSpec

    assert AircraftSpec.load(spec).aerodynamics.coefficients["CX"][0].kind == "expression"
    code, out, err = cli(["export", str(spec), "--to", "daveml", "--out",
                          str(tmp_path / "again.dml"), "--json"], capsys)  # fmt: skip
    assert code == 0, err
    assert json.loads(out)["problems"] == []


def test_export_mat_with_trims_and_lpv(tmp_path, capsys):
    out_file = tmp_path / "f16.mat"
    code, out, err = cli(["export", "f16", "--to", "mat", "--speed", "500,600,700",
                          "--altitude", "10000", "--out", str(out_file)], capsys)  # fmt: skip
    assert code == 0, err
    m = loadmat(out_file, squeeze_me=True, struct_as_record=False)
    assert len(m["trims"]) == 3 and m["lpv"].A.shape == (9, 9, 3)


def test_export_unknown_target_is_one_line(tmp_path, capsys):
    code, out, err = cli(["export", "f16", "--to", "zip", "--out", str(tmp_path / "x")], capsys)
    assert code == 2
    assert err.strip().splitlines() == [
        "error: --to: 'zip' is not one of daveml, fmu, c, simulink, mat"
    ]


def test_closed_loop_with_a_missing_regulator_file_is_one_line(tmp_path, capsys):
    code, _, err = cli(["export", "f16", "--to", "fmu", "--closed-loop",
                        str(tmp_path / "ctrl.yaml"), "--out", str(tmp_path / "x.fmu")],
                       capsys)  # fmt: skip
    assert code == 2 and len(err.strip().splitlines()) == 1 and "ctrl.yaml" in err


def test_export_closed_loop_with_a_daveml_control_law(refdata, tmp_path, capsys):
    d = refdata / "nesc" / "All_models" / "F16_package" / "F16_S119_source"
    code, out, err = cli(["export", "f16", "--to", "c", "--closed-loop",
                          str(d / "F16_control.dml"), "--out", str(tmp_path), "--json"],
                         capsys)  # fmt: skip
    assert code == 0, err
    info = json.loads(out)
    assert info["nu"] == 4  # the autopilot set points are the inputs
    header = (tmp_path / "f16.h").read_text()
    assert '"keasCmd"' in (tmp_path / "f16.c").read_text() and "F16_NU 4" in header
