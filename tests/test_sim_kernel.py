"""The default simulation kernel: the compiled RK4 step gives the numbers of the reference
evaluation (four inlined copies of ``f`` on the CasADi VM, the step before the speed work) and
of ``jit=False``; the specialized table lookups equal CasADi's generic ones bit for bit."""

from __future__ import annotations

import math

import casadi as ca
import numpy as np
import pytest

from upsetlab.catalog import load_model

# trims of benchmarks/foundation.py (the 60 s default runs of the speed target)
CASES = {
    "gtm": ({"V": 100.0, "alpha": 0.169, "theta": 0.169, "h": 3000.0},
            {"thrust": 5.9, "elevator": -0.036}),
    "f16": ({"V": 502.0, "alpha": 0.03691, "theta": 0.03691, "h": 3000.0},
            {"throttle": 0.1385, "elevator": math.radians(-0.7588)}),
}  # fmt: skip
CASES["gtm-tables"] = CASES["gtm"]
CASES["f16-tables"] = CASES["f16"]


@pytest.fixture(scope="module")
def jit_cache(tmp_path_factory):
    from upsetlab.sim.jit import compiler_command

    if compiler_command() is None:
        pytest.skip("no C compiler: the compiled path is not available here")
    mp = pytest.MonkeyPatch()
    mp.setenv("UPSETLAB_CACHE_DIR", str(tmp_path_factory.mktemp("jitcache")))
    mp.delenv("UPSETLAB_JIT", raising=False)
    import upsetlab.model.native as native

    mp.setattr(native, "_LOADED", {})
    yield
    mp.undo()


def _inlined_step(sysm) -> ca.Function:
    """The RK4 step as it was built before: one SX expression with four inlined copies of f."""
    x, p = sysm.x_sym, sysm.p_sym
    u0, uh, u1 = (ca.SX.sym(n, sysm.nu) for n in ("u0", "uh", "u1"))
    h = ca.SX.sym("h")
    f = ca.Function("f", [sysm.x_sym, sysm.u_sym, sysm.p_sym], [sysm.f_expr])
    k1 = f(x, u0, p)
    k2 = f(x + 0.5 * h * k1, uh, p)
    k3 = f(x + 0.5 * h * k2, uh, p)
    k4 = f(x + h * k3, u1, p)
    return ca.Function(
        "rk4_ref", [x, u0, uh, u1, p, h], [x + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)]
    )


@pytest.mark.filterwarnings("ignore::upsetlab.errors.UpsetlabWarning")  # f16 departs (flagged)
@pytest.mark.parametrize("name", list(CASES))
def test_default_60_s_run_equals_the_reference_step_and_the_vm(name, jit_cache):
    from upsetlab.sim import simulate

    if "-tables" in name:
        from upsetlab.reference import require_refdata

        require_refdata()
    model = load_model(name)
    init, u0 = CASES[name]
    a = simulate(model, init, u0, 60.0)  # the default: compiled C
    assert a.integrator["path"] == "jit", a.integrator
    # the full steps (a run that reaches the ground ends with the located contact point)
    n = a.time.size - 1 if a.status == 0 else a.time.size - 2
    assert n > 4000 and np.allclose(a.time[1 : n + 1], 0.01 * np.arange(1, n + 1))
    s = model.sim
    x0 = np.array([a.states[k][0] for k in s.states])
    U = np.array([[u0.get(k, 0.0)] for k in s.controls]).repeat(n, axis=1)
    P = np.repeat(s.param_vector()[:, None], n, axis=1)
    ref = np.array(_inlined_step(s).mapaccum("ref", n)(x0, U, U, U, P, 0.01)).T
    X = np.column_stack([a.states[k][1 : n + 1] for k in s.states])
    scale = np.maximum(1.0, np.max(np.abs(ref), axis=0))
    # the same IEEE operations in the same order (f called four times instead of inlined,
    # tables through the specialized lookups): equal to round-off; a 1e-15 change of the
    # start grows to ~1e-9 over these 60 s, so a larger difference would show a real change
    assert np.max(np.abs(X - ref) / scale) <= 1e-12
    if name in ("gtm-tables", "f16-tables"):  # cheap on the VM: the jit=False path too
        b = simulate(model, init, u0, 60.0, jit=False)
        assert b.integrator["path"] == "vm"
        Xb = np.column_stack([b.states[k][1 : n + 1] for k in s.states])
        assert np.max(np.abs(X - Xb) / scale) <= 1e-12


def test_specialized_lookups_equal_casadis_generic_ones(jit_cache):
    from upsetlab.model.ccode import specialize_interpolants
    from upsetlab.sim.jit import compiled_function

    rng = np.random.default_rng(3)
    grids = [np.sort(rng.uniform(-1.0, 1.0, 7)), np.sort(rng.uniform(0.0, 2.0, 5)),
             np.array([-0.3, 0.1, 0.4])]  # fmt: skip
    m = 5
    values = rng.standard_normal(7 * 5 * 3 * m)
    table3 = ca.interpolant("t3", "linear", [list(g) for g in grids], values)
    table1 = ca.interpolant("t1", "linear", [list(grids[0])], values[: 7 * 2])
    x = ca.SX.sym("x", 3)
    out = ca.vertcat(table3(x), table1(x[0]), ca.sin(x[1]))
    fn = ca.Function("lookups", [x], [out])
    cg = ca.CodeGenerator("lookups.c")
    cg.add(fn)
    src = cg.dump()
    special = specialize_interpolants(src)
    assert "upsetlab_interpn_3_5(" in special and "upsetlab_interpn_1_2(" in special
    assert "casadi_interpn(res[0]" not in special.split("void casadi_interpn(")[1][200:]
    compiled, info = compiled_function(fn)
    assert info.path == "jit", info
    # inside the grid and beyond every edge (linear extrapolation of the edge cells)
    pts = rng.uniform([-1.5, -0.5, -0.6], [1.5, 2.5, 0.7], (2000, 3))
    pts[:3] = [[g[0] for g in grids], [g[-1] for g in grids], [grids[0][3], grids[1][2], 0.1]]
    a = np.array(compiled.map(len(pts))(pts.T))
    b = np.array(fn.map(len(pts))(pts.T))
    # the same operations in the same order as CasADi's routine (and its VM): equal bits
    assert np.array_equal(a, b)


def test_sources_without_lookups_are_left_alone():
    from upsetlab.model.ccode import specialize_interpolants

    x = ca.SX.sym("x", 2)
    cg = ca.CodeGenerator("plain.c")
    cg.add(ca.Function("plain", [x], [ca.sin(x[0]) * x[1]]))
    src = cg.dump()
    assert specialize_interpolants(src) == src


def test_inlined_fmax_fmin_equal_the_vm_on_ties_zeros_and_nans(jit_cache):
    from upsetlab.sim.jit import compiled_function

    a, b = ca.SX.sym("a"), ca.SX.sym("b")
    fn = ca.Function("mm", [a, b], [ca.vertcat(ca.fmax(a, b), ca.fmin(a, b), ca.fmax(a, b) * a)])
    compiled, info = compiled_function(fn)
    assert info.path == "jit", info
    special = [0.0, -0.0, 1.0, -1.0, np.inf, -np.inf, np.nan, 1e-310, -2.5]
    pairs = np.array([(x, y) for x in special for y in special]).T
    got = np.array(compiled.map(pairs.shape[1])(pairs[0], pairs[1]))
    want = np.array(fn.map(pairs.shape[1])(pairs[0], pairs[1]))
    # NaN where the VM gives NaN; elsewhere the same values (a tie of -0 and +0 may give
    # either zero: C99 leaves it open, and the VM and glibc differ there)
    assert np.array_equal(np.isnan(got), np.isnan(want))
    ok = ~np.isnan(want)
    assert np.array_equal(got[ok], want[ok])
    # the sign of zero as the C library's fmax/fmin gives it (what the C code called before)
    import ctypes
    import ctypes.util
    import platform

    libm = ctypes.util.find_library("m")
    if libm is None or platform.machine() != "x86_64":
        return
    lib = ctypes.CDLL(libm)
    for name in ("fmax", "fmin"):
        getattr(lib, name).restype = ctypes.c_double
        getattr(lib, name).argtypes = [ctypes.c_double, ctypes.c_double]
    c_max = np.array([lib.fmax(x, y) for x, y in pairs.T])
    c_min = np.array([lib.fmin(x, y) for x, y in pairs.T])
    for row, ref in ((0, c_max), (1, c_min)):
        keep = ~np.isnan(ref)
        assert np.array_equal(got[row][keep], ref[keep])
        assert np.array_equal(np.signbit(got[row][keep]), np.signbit(ref[keep]))
