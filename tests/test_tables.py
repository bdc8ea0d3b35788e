"""Table interpolation (linear, bspline) and extrapolation (clamp, linear) on every backend.

The references are independent of the interpolation code: a multilinear function is reproduced
exactly by multilinear interpolation *and* its linear extrapolation; a cubic in each variable is
reproduced exactly by the not-a-knot cubic spline (its end conditions hold for cubics), so the
B-spline of a tabulated cubic must equal the cubic everywhere inside the grid.
"""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from upsetlab.model.aero import TableComponent
from upsetlab.model.backend import NUMPY, CasadiBackend

B1 = np.array([-10.0, -5.0, 0.0, 5.0, 12.0, 20.0])
B2 = np.array([-3.0, -1.0, 0.0, 2.0, 4.0])


def _multilinear(a, b):
    return 0.3 + 0.02 * a - 0.1 * b + 0.004 * a * b


def _cubic(a, b):
    return 1e-4 * a**3 - 2e-3 * a**2 * b + 0.01 * b**3 - 0.05 * a * b + 0.2


def _casadi_table(values, interp, extrap, grouped: bool):
    """CasADi function (x) -> table value and gradient, through one backend path."""
    ops = CasadiBackend()
    bps = [B1, B2]
    if grouped:
        ops.group_tables([(bps, values, interp, extrap)])
    x = ca.SX.sym("x", 2)
    v = ops.table("t", bps, values, [x[0], x[1]], interp, extrap)
    return ca.Function("t", [x], [v, ca.jacobian(v, x)])


def _numpy_table(values, interp, extrap, a, b):
    return NUMPY.table("t", [B1, B2], values, [a, b], interp, extrap)


A_IN = np.array([-9.0, -2.5, 3.3, 11.0, 19.9])
B_IN = np.array([-2.7, -0.4, 0.9, 3.1, 3.9])
#: points beyond one or both edges
A_OUT = np.array([-14.0, 26.0, 23.0, -12.0, 4.0])
B_OUT = np.array([0.5, -1.5, 6.0, -5.0, 7.0])


@pytest.mark.parametrize("grouped", [False, True])
def test_linear_extrapolation_reproduces_multilinear_everywhere(grouped):
    values = _multilinear(B1[:, None], B2[None, :])
    fn = _casadi_table(values, "linear", "linear", grouped)
    for a, b in zip(np.r_[A_IN, A_OUT], np.r_[B_IN, B_OUT], strict=True):
        v, g = fn([a, b])
        # multilinear data: interpolation and its linear continuation are exact (rounding only)
        assert float(v) == pytest.approx(_multilinear(a, b), abs=1e-12)
        np.testing.assert_allclose(
            np.asarray(g).ravel(), [0.02 + 0.004 * b, -0.1 + 0.004 * a], atol=1e-12
        )
    got = _numpy_table(values, "linear", "linear", np.r_[A_IN, A_OUT], np.r_[B_IN, B_OUT])
    want = _multilinear(np.r_[A_IN, A_OUT], np.r_[B_IN, B_OUT])
    np.testing.assert_allclose(got, want, atol=1e-12)


@pytest.mark.parametrize("grouped", [False, True])
def test_clamp_holds_edge_value_and_zero_slope(grouped):
    values = _multilinear(B1[:, None], B2[None, :])
    fn = _casadi_table(values, "linear", "clamp", grouped)
    v, g = fn([26.0, 1.0])
    assert float(v) == pytest.approx(_multilinear(20.0, 1.0), abs=1e-12)
    assert float(np.asarray(g)[0, 0]) == 0.0  # no dependence on alpha beyond the edge
    assert float(np.asarray(g)[0, 1]) == pytest.approx(-0.1 + 0.004 * 20.0, abs=1e-12)
    assert _numpy_table(values, "linear", "clamp", 26.0, 1.0) == pytest.approx(float(v), abs=1e-14)


def test_short_1d_table_closed_form_extrapolates():
    ops = CasadiBackend()
    b = np.array([0.0, 1.0, 3.0])
    y = np.array([1.0, 2.0, 0.0])
    x = ca.SX.sym("x")
    lin = ca.Function("f", [x], [ops.table("s", [b], y, [x], "linear", "linear")])
    clp = ca.Function("f", [x], [ops.table("s", [b], y, [x], "linear", "clamp")])
    # end segments continued: slope 1 below 0, slope -1 beyond 3 (hand values)
    assert float(lin(-2.0)) == pytest.approx(-1.0, abs=1e-14)
    assert float(lin(5.0)) == pytest.approx(-2.0, abs=1e-14)
    assert float(clp(5.0)) == pytest.approx(0.0, abs=1e-14)
    np.testing.assert_allclose(
        NUMPY.table("s", [b], y, [np.array([-2.0, 5.0])], "linear", "linear"), [-1.0, -2.0]
    )


@pytest.mark.parametrize("grouped", [False, True])
def test_bspline_reproduces_a_cubic_inside_and_backends_agree(grouped):
    values = _cubic(B1[:, None], B2[None, :])
    fn = _casadi_table(values, "bspline", "linear", grouped)
    for a, b in zip(A_IN, B_IN, strict=True):
        v, g = fn([a, b])
        # not-a-knot cubic spline of a cubic is the cubic: only rounding of the solve (1e-10)
        assert float(v) == pytest.approx(_cubic(a, b), abs=1e-10)
        ga = 3e-4 * a**2 - 4e-3 * a * b - 0.05 * b
        gb = -2e-3 * a**2 + 0.03 * b**2 - 0.05 * a
        np.testing.assert_allclose(np.asarray(g).ravel(), [ga, gb], atol=1e-9)
    pts_a, pts_b = np.r_[A_IN, A_OUT], np.r_[B_IN, B_OUT]
    cas = np.array([float(fn([a, b])[0]) for a, b in zip(pts_a, pts_b, strict=True)])
    num = _numpy_table(values, "bspline", "linear", pts_a, pts_b)
    # same knots, same interpolation conditions: the two backends agree to rounding
    np.testing.assert_allclose(num, cas, rtol=0, atol=1e-11)


def test_bspline_linear_extrapolation_uses_edge_value_and_gradient():
    values = _cubic(B1[:, None], B2[None, :])
    fn = _casadi_table(values, "bspline", "linear", False)
    a, b = 26.0, 1.0  # beyond the alpha edge 20
    v, g = fn([a, b])
    v_edge, g_edge = fn([20.0, b])
    g_edge = np.asarray(g_edge).ravel()
    assert float(v) == pytest.approx(float(v_edge) + g_edge[0] * 6.0, abs=1e-12)
    # the exact derivative outside: d/da = edge slope, d/db = edge d/db + (a - 20) d2/dadb
    h = 1e-6
    fd_b = (float(fn([a, b + h])[0]) - float(fn([a, b - h])[0])) / (2 * h)
    assert float(np.asarray(g)[0, 1]) == pytest.approx(fd_b, abs=1e-7)  # FD error ~h^2
    assert float(np.asarray(g)[0, 0]) == pytest.approx(g_edge[0], abs=1e-12)
    # CasADi's own bspline returns 0 outside its grid: ours must not
    assert abs(float(v)) > 1e-3
    clamp = _casadi_table(values, "bspline", "clamp", False)
    assert float(clamp([a, b])[0]) == pytest.approx(float(v_edge), abs=1e-12)


def test_bspline_is_c2_across_breakpoints():
    """Second derivative continuous at a breakpoint (the linear table's slope jumps there)."""
    rng = np.random.default_rng(3)
    values = rng.normal(size=(B1.size, B2.size))
    x = ca.SX.sym("x", 2)
    out = {}
    for interp in ("linear", "bspline"):
        ops = CasadiBackend()
        v = ops.table("t", [B1, B2], values, [x[0], x[1]], interp, "clamp")
        g = ca.jacobian(v, x)
        out[interp] = ca.Function("d", [x], [g])
    eps = 1e-7

    def jump(f):
        return float(f([5.0 + eps, 0.5])[0]) - float(f([5.0 - eps, 0.5])[0])

    lin_jump, spl_jump = jump(out["linear"]), jump(out["bspline"])
    assert abs(lin_jump) > 1e-3  # random data: the linear slope jumps at a = 5
    assert abs(spl_jump) < 1e-6  # C1 (indeed C2): the slope changes by O(eps)


def test_table_component_fields_round_trip_and_validate():
    comp = TableComponent(
        inputs=["alpha"], breakpoints=[[0.0, 1.0, 2.0, 3.0]], values=[0.0, 1.0, 0.5, 2.0],
        interpolation="bspline", extrapolation="linear",
    )  # fmt: skip
    back = comp.converted({"alpha": 2.0})
    assert (back.interpolation, back.extrapolation) == ("bspline", "linear")
    assert back.breakpoints == [[0.0, 2.0, 4.0, 6.0]]
    default = TableComponent(inputs=["alpha"], breakpoints=[[0.0, 1.0]], values=[0.0, 1.0])
    assert (default.interpolation, default.extrapolation) == ("linear", "clamp")
    with pytest.raises(ValueError, match="extrapolation"):
        TableComponent(inputs=["alpha"], breakpoints=[[0.0, 1.0]], values=[0.0, 1.0],
                       extrapolation="cubic")  # fmt: skip


def test_bspline_short_axis_is_linear_on_both_backends():
    """An axis with fewer than 4 breakpoints is linear (degree 1) in the tensor product."""
    b1 = np.array([0.0, 1.0, 2.5, 4.0, 6.0])
    b2 = np.array([-1.0, 0.0, 2.0])  # 3 points: degree 1
    rng = np.random.default_rng(7)
    values = rng.normal(size=(b1.size, b2.size))
    ops = CasadiBackend()
    x = ca.SX.sym("x", 2)
    fn = ca.Function("f", [x], [ops.table("t", [b1, b2], values, [x[0], x[1]], "bspline")])
    pts = np.array([[0.5, -0.5], [3.3, 1.2], [5.5, 0.4]])
    cas = np.array([float(fn(p)) for p in pts])
    num = NUMPY.table("t", [b1, b2], values, [pts[:, 0], pts[:, 1]], "bspline")
    np.testing.assert_allclose(num, cas, rtol=0, atol=1e-12)  # same coefficients: rounding
    # linear in the short axis: the midpoint of two breakpoints is the mean along that axis
    mid = float(fn([3.3, 1.0]))
    ends = (float(fn([3.3, 0.0])) + float(fn([3.3, 2.0]))) / 2
    assert mid == pytest.approx(ends, abs=1e-12)
    # the grid values are reproduced (interpolation)
    assert float(fn([2.5, 2.0])) == pytest.approx(values[2, 2], abs=1e-12)


def test_expression_form_of_tables():
    """Expression components (DAVE-ML) carry linear tables with their extrapolation; a B-spline
    table has no expression form and says so."""
    from upsetlab.errors import ModelDefinitionError
    from upsetlab.model.aero.expression import ExpressionBuilder, ExpressionComponent, Node

    comp = TableComponent(inputs=["alpha"], breakpoints=[[0.0, 1.0, 2.0]], values=[0.0, 1.0, 3.0],
                          extrapolation="linear")  # fmt: skip
    b = ExpressionBuilder()
    node = comp.evaluate(b, {"alpha": Node({"in": "alpha"})})
    (table,) = b.tables.values()
    assert table.extrapolation == "linear"
    expr = ExpressionComponent(tables=b.tables, result=Node.of(node), definitions=b.definitions)
    # beyond the grid the expression extrapolates like the table: 3 + 2 * (4 - 2) = 7
    assert float(expr.evaluate(NUMPY, {"alpha": np.asarray(4.0)})) == pytest.approx(7.0)
    spline = comp.model_copy(update={"interpolation": "bspline"})
    with pytest.raises(ModelDefinitionError, match="no expression form"):
        spline.evaluate(ExpressionBuilder(), {"alpha": Node({"in": "alpha"})})
