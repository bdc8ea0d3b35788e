"""DAVE-ML ungridded tables (S-119 ``ungriddedTableDef``): full grids become gridded tables,
scattered points a Delaunay simplex interpolant that runs on every backend.

The independent reference for the scattered case is SciPy's ``LinearNDInterpolator`` (its own
barycentric evaluation on a Delaunay triangulation) on the same unit-box scaled coordinates the
importer triangulates; the NESC files have no ungridded table (checked below).
"""

from __future__ import annotations

import numpy as np
import pytest

from upsetlab.errors import SpecFileError


def dml(points, values, *, extrapolate="neither", ref=False, check=None, ranges=None,
        names=("angleOfAttack", "angleOfSideslip", "mach"), out="aeroBodyMomentCoefficient_Yaw",
        units="deg"):  # fmt: skip
    """A DAVE-ML file with one function of an ungridded table (``check``: static shots)."""
    n = np.asarray(points).shape[1]
    ids = [f"x{k}" for k in range(n)]
    var = "".join(
        f'<variableDef name="{names[k]}" varID="{ids[k]}" units="{units if k < 2 else "nd"}">'
        "<isInput/></variableDef>"
        for k in range(n)
    )
    var += f'<variableDef name="{out}" varID="y" units="nd"><isOutput/></variableDef>'
    var += ('<variableDef name="referenceWingSpan" varID="b" units="ft" initialValue="30">'
            '<isOutput/></variableDef>'
            '<variableDef name="referenceWingChord" varID="c" units="ft" initialValue="11">'
            '<isOutput/></variableDef>'
            '<variableDef name="referenceWingArea" varID="S" units="ft2" initialValue="300">'
            '<isOutput/></variableDef>')  # fmt: skip
    pts = "".join(
        "<dataPoint>" + ", ".join(repr(float(v)) for v in (*p, y)) + "</dataPoint>"
        for p, y in zip(points, values, strict=True)
    )
    table = f'<ungriddedTableDef name="tab" utID="UT1">{pts}</ungriddedTableDef>'
    refs = "".join(
        f'<independentVarRef varID="{i}" extrapolate="{extrapolate}"'
        + (f' min="{ranges[k][0]}" max="{ranges[k][1]}"' if ranges else "")
        + "/>"
        for k, i in enumerate(ids)
    )
    body = '<ungriddedTableRef utID="UT1"/>' if ref else table
    fn = (f'<function name="f">{refs}<dependentVarRef varID="y"/>'
          f"<functionDefn>{body}</functionDefn></function>")  # fmt: skip
    cd = ""
    if check:
        shots = ""
        for j, (x, y, tol) in enumerate(check):
            ins = "".join(f"<signal><signalName>{names[k]}</signalName><signalUnits>u"
                          f"</signalUnits><signalValue>{x[k]!r}</signalValue></signal>"
                          for k in range(n))  # fmt: skip
            shots += (f'<staticShot name="s{j}"><checkInputs>{ins}</checkInputs><checkOutputs>'
                      f"<signal><signalName>{out}</signalName><signalUnits>nd</signalUnits>"
                      f"<signalValue>{y!r}</signalValue><tol>{tol!r}</tol></signal>"
                      "</checkOutputs></staticShot>")  # fmt: skip
        cd = f"<checkData>{shots}</checkData>"
    return ('<?xml version="1.0"?><DAVEfunc xmlns="http://daveml.org/2010/DAVEML">'
            '<fileHeader name="ut"><author name="t"/></fileHeader>'
            f"{var}{table if ref else ''}{fn}{cd}</DAVEfunc>")  # fmt: skip


def write(tmp_path, text, name="t.dml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def evaluate(model, X):
    from upsetlab.model.backend import NUMPY

    ins = {f"x{k}": X[:, k] for k in range(X.shape[1])}
    return np.asarray(model.evaluate(NUMPY, ins)["y"], dtype=float)


def scattered(n, dim, seed):
    rng = np.random.default_rng(seed)
    corners = np.array(np.meshgrid(*[[0.0, 1.0]] * dim, indexing="ij")).reshape(dim, -1).T
    pts = np.vstack([corners, rng.uniform(0.02, 0.98, (n, dim))])
    scale = np.array([20.0, 10.0, 0.8][:dim])
    shift = np.array([-4.0, -5.0, 0.1][:dim])
    return pts * scale + shift, scale, shift


def test_full_grid_becomes_the_gridded_table(tmp_path):
    """Shuffled points of a 4 x 3 grid: node values exact and multilinear between, equal to
    the same data as a gridded table (1e-15: the same interpolation code)."""
    from scipy.interpolate import RegularGridInterpolator

    from upsetlab.exchange.daveml import read_daveml

    a, b = np.array([-4.0, 0.0, 5.0, 16.0]), np.array([-5.0, 0.0, 5.0])
    A, B = np.meshgrid(a, b, indexing="ij")
    Y = np.sin(A / 7.0) + 0.1 * B * A
    pts = np.column_stack([A.ravel(), B.ravel()])
    order = np.random.default_rng(0).permutation(len(pts))
    model = read_daveml(write(tmp_path, dml(pts[order], Y.ravel()[order])))
    assert any(len(t.breakpoints) == 2 for t in model.tables.values())  # a gridded table
    np.testing.assert_allclose(evaluate(model, pts), Y.ravel(), rtol=0, atol=1e-15)
    rng = np.random.default_rng(1)
    X = np.column_stack([rng.uniform(-4, 16, 200), rng.uniform(-5, 5, 200)])
    ref = RegularGridInterpolator((a, b), Y)(X)
    np.testing.assert_allclose(evaluate(model, X), ref, rtol=0, atol=1e-13)
    # "simplex" mode triangulates the same points instead: exact at the nodes, and different
    # inside the cells (by the bilinear twist term) - which one a file means is the importer's
    # documented choice
    simp = read_daveml(write(tmp_path, dml(pts[order], Y.ravel()[order]), "s.dml"),
                       ungridded="simplex")  # fmt: skip
    np.testing.assert_allclose(evaluate(simp, pts), Y.ravel(), rtol=0, atol=1e-12)
    assert np.max(np.abs(evaluate(simp, X) - ref)) > 1e-3


@pytest.mark.parametrize(("dim", "n"), [(2, 40), (3, 30)])
def test_scattered_points_match_scipy_linear_nd(tmp_path, dim, n):
    """Inside the hull the simplex interpolant equals SciPy's LinearNDInterpolator on the same
    (scaled) triangulation to 1e-12 (round-off of two barycentric evaluations)."""
    from scipy.interpolate import LinearNDInterpolator

    from upsetlab.exchange.daveml import read_daveml

    pts, scale, shift = scattered(n, dim, seed=dim)
    vals = np.cos(pts[:, 0] / 5.0) * (1.0 + pts[:, 1] ** 2 / 25.0) + (pts[:, -1] if dim > 2 else 0)
    model = read_daveml(write(tmp_path, dml(pts, vals)))
    rng = np.random.default_rng(10 + dim)
    X = rng.uniform(0.0, 1.0, (300, dim)) * scale + shift  # inside the box = inside the hull
    ref = LinearNDInterpolator((pts - shift) / scale, vals)((X - shift) / scale)
    assert np.all(np.isfinite(ref))
    np.testing.assert_allclose(evaluate(model, X), ref, rtol=0, atol=1e-12)
    np.testing.assert_allclose(evaluate(model, pts), vals, rtol=0, atol=1e-12)  # nodes exact


def test_linear_data_is_reproduced_everywhere_and_extrapolated(tmp_path):
    """Data from an affine function: every simplex carries that function, so the interpolant is
    it inside and, with extrapolate="both", outside the hull (1e-12); with "neither" the
    inputs are clamped to the independentVarRef range."""
    from upsetlab.exchange.daveml import read_daveml

    pts, _, _ = scattered(25, 2, seed=5)
    f = lambda P: 0.3 - 0.02 * P[:, 0] + 0.05 * P[:, 1]  # noqa: E731
    both = read_daveml(write(tmp_path, dml(pts, f(pts), extrapolate="both"), "b.dml"))
    X = np.array([[-10.0, 0.0], [30.0, 7.0], [5.0, -9.0], [2.0, 1.0]])
    np.testing.assert_allclose(evaluate(both, X), f(X), rtol=0, atol=1e-12)
    held = read_daveml(write(tmp_path, dml(pts, f(pts), ranges=[(-4, 16), (-5, 5)]), "n.dml"))
    Xc = np.clip(X, [-4, -5], [16, 5])
    np.testing.assert_allclose(evaluate(held, X), f(Xc), rtol=0, atol=1e-12)


def test_check_data_in_the_file_passes_and_catches_a_wrong_value(tmp_path):
    from scipy.interpolate import LinearNDInterpolator

    from upsetlab.errors import ModelDefinitionError
    from upsetlab.exchange.daveml import read_daveml

    pts, scale, shift = scattered(30, 2, seed=7)
    vals = np.tanh(pts[:, 0] / 8.0) - 0.01 * pts[:, 1] ** 2
    X = np.array([[1.0, 2.0], [10.0, -3.0], [-2.0, 4.5]])
    ref = LinearNDInterpolator((pts - shift) / scale, vals)((X - shift) / scale)
    good = [(x.tolist(), float(y), 1e-10) for x, y in zip(X, ref, strict=True)]
    res = read_daveml(write(tmp_path, dml(pts, vals, ref=True, check=good), "g.dml")).check()
    assert res.success and res.values == 3
    bad = [*good[:2], (good[2][0], good[2][1] + 1e-6, 1e-10)]
    with pytest.raises(ModelDefinitionError, match="checkData case 's2'"):
        read_daveml(write(tmp_path, dml(pts, vals, check=bad), "x.dml")).check()


def test_casadi_backend_and_a_compiled_aircraft(tmp_path):
    """The interpolant as an aerodynamic component: CasADi and NumPy agree on the compiled
    model (1e-12), its Jacobian is finite, and DAVE-ML export re-imports to the same values
    (its own checkData at 1e-12)."""
    from upsetlab.exchange.daveml import export_daveml, read_daveml, spec_from_daveml
    from upsetlab.model.compiled import compile_model

    pts, _, _ = scattered(30, 2, seed=9)
    vals = 0.01 * np.sin(pts[:, 0] / 4.0) * pts[:, 1] / 5.0
    path = write(tmp_path, dml(pts, vals), "aero.dml")
    mass = {"mass": 600.0, "inertia": {"Ixx": 9000.0, "Iyy": 55000.0, "Izz": 63000.0},
            "cg": [0.0, 0.0, 0.0]}  # fmt: skip
    spec = spec_from_daveml(path, mass=mass, name="ut")
    model = compile_model(spec)
    s = model.steady
    rng = np.random.default_rng(2)
    X = np.column_stack([rng.uniform(-0.3, 0.3, (30, 6)), rng.uniform(400, 600, 30),
                         rng.uniform(-30, 30, 30), rng.uniform(-20, 60, 30)])  # fmt: skip
    U = np.zeros((30, len(s.controls)))
    F = s.batch_f(X, U)
    der, _ = model.evaluate_numpy({k: X[:, i] for i, k in enumerate(s.states)},
                                  {k: U[:, i] for i, k in enumerate(s.controls)})  # fmt: skip
    np.testing.assert_allclose(np.column_stack([der[k] for k in s.states]), F, rtol=1e-12,
                               atol=1e-12)  # fmt: skip
    _, A, _ = s.jacobians(X[0], U[0])
    assert np.all(np.isfinite(A))
    out = export_daveml(spec, tmp_path / "out.dml")
    again = read_daveml(out)
    assert again.check().success  # 8 points, 1e-12 relative


def test_bad_ungridded_tables_are_refused(tmp_path):
    from upsetlab.exchange.daveml import read_daveml

    pts = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0], [0.5, 0.4]])
    with pytest.raises(SpecFileError, match=r"the point \[1.0, 0.0\] appears more than once"):
        read_daveml(write(tmp_path, dml(np.vstack([pts, [1.0, 0.0]]), np.arange(6.0)), "d.dml"))
    line = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [3.0, 3.0]])
    with pytest.raises(SpecFileError, match="cannot be triangulated|span no volume"):
        read_daveml(write(tmp_path, dml(line, np.arange(4.0)), "l.dml"))
    text = dml(pts, np.arange(5.0)).replace("<dataPoint>0.5, 0.4, 4.0</dataPoint>",
                                            "<dataPoint>0.5, 4.0</dataPoint>")  # fmt: skip
    with pytest.raises(SpecFileError, match="dataPoint 5 has 2 values, expected 3"):
        read_daveml(write(tmp_path, text, "c.dml"))
    with pytest.raises(SpecFileError, match="ungriddedTableRef 'UT1' unknown"):
        read_daveml(write(tmp_path, dml(pts, np.arange(5.0), ref=True).replace(
            '<ungriddedTableDef name="tab" utID="UT1">', '<ungriddedTableDef name="tab" '
            'utID="UT2">'), "r.dml"))  # fmt: skip


def test_the_nesc_files_have_no_ungridded_table(refdata):
    from upsetlab.reference._paths import refdata_file

    files = sorted(refdata_file("nesc", "All_models").rglob("*.dml"))
    assert len(files) == 9
    assert not [f.name for f in files if "ungriddedTable" in f.read_text()]
