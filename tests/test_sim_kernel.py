"""The default simulation kernel: the compiled RK4 step (``f`` called four times, C rewritten by
``model/ccode.py``) gives the numbers of ``jit=False`` (``f`` inlined four times on the CasADi
VM, the step as it was before); the specialized table lookups equal CasADi's generic ones."""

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


@pytest.mark.filterwarnings("ignore::upsetlab.errors.UpsetlabWarning")  # f16 departs (flagged)
@pytest.mark.parametrize("name", list(CASES))
def test_default_60_s_run_equals_the_vm_run(name, jit_cache):
    from upsetlab.sim import simulate

    if "-tables" in name:
        from upsetlab.reference import require_refdata

        require_refdata()
    model = load_model(name)
    init, u0 = CASES[name]
    a = simulate(model, init, u0, 60.0)  # the default: the compiled kernel
    b = simulate(model, init, u0, 60.0, jit=False)  # f inlined four times, on the VM
    assert a.integrator["path"] == "jit" and b.integrator["path"] == "vm"
    assert a.time.size == b.time.size and a.time.size > 5000  # (gtm lands at 54.3 s)
    assert a.stop_reason == b.stop_reason
    X = np.column_stack([a.states[k] for k in model.sim.states])
    Xb = np.column_stack([b.states[k] for k in model.sim.states])
    scale = np.maximum(1.0, np.max(np.abs(Xb), axis=0))
    # the same IEEE operations in the same order (f called four times instead of inlined,
    # tables through the specialized lookups, fmax written out): equal to round-off (here bit
    # for bit); a 1e-15 change of the start grows to ~1e-9 over these 60 s, so any change of
    # the arithmetic would show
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


def test_kernel_flags_keep_ieee_arithmetic():
    from upsetlab.model.native import kernel_flags

    flags = kernel_flags()
    assert "-O2" in flags and "-fPIC" in flags
    # fused multiply-adds or fast-math would change the numbers (no longer the VM's)
    assert not any("fma" in f or "fast-math" in f or f.startswith("-march") for f in flags)
