"""Correctness of the speed paths: lean polynomials, compiled RK4 cache, batches, trim caches."""

from __future__ import annotations

import numpy as np
import pytest

from upsetlab.catalog import load_model, load_spec
from upsetlab.model.aero.polyeval import eval_plain, eval_polynomial
from upsetlab.model.backend import CASADI, NUMPY, SYMPY

SHIPPED = ("gtm", "f16")


def _polynomials(spec):
    """(label, monomial list) of every polynomial of the spec (pieces of blends included)."""
    out = []
    for coef, comps in spec.aerodynamics.coefficients.items():
        for i, c in enumerate(comps):
            if c.kind == "polynomial":
                out.append((f"{coef}[{i}]", c.terms))
            elif c.kind == "blended":
                out += [(f"{coef}[{i}].{j}", piece) for j, piece in enumerate(c.pieces)]
            elif getattr(c, "multiplier", None):
                out.append((f"{coef}[{i}].multiplier", c.multiplier))
    return out


class _Abs:
    def __init__(self, t):
        self.coefficient = abs(t.coefficient)
        self.powers = t.powers


def _points(spec, terms, n, rng):
    names = sorted({k for t in terms for k in t.powers})
    box = {}
    for comps in spec.aerodynamics.coefficients.values():
        for c in comps:
            box.update(getattr(c, "validity", None) or {})
    env = {}
    for k in names:
        lo, hi = box.get(k, (-1.0, 1.0))
        pad = 0.25 * (hi - lo)  # beyond the fitted box too: polynomials extrapolate there
        env[k] = rng.uniform(lo - pad, hi + pad, n)
    return names, env


@pytest.mark.parametrize("name", SHIPPED)
def test_horner_equals_plain_sum_on_random_points(name):
    spec = load_spec(name)
    rng = np.random.default_rng(11)
    polys = _polynomials(spec)
    assert len(polys) > 20  # the shipped models are made of many polynomials
    worst = 0.0
    for _label, terms in polys:
        _names, env = _points(spec, terms, 2000, rng)
        lean = np.asarray(eval_polynomial(NUMPY, env, terms), dtype=float)
        plain = np.asarray(eval_plain(NUMPY, env, terms), dtype=float)
        # the natural scale of round-off in a sum of terms is the sum of their magnitudes
        absenv = {k: np.abs(v) for k, v in env.items()}
        scale = np.asarray(eval_plain(NUMPY, absenv, [_Abs(t) for t in terms]), dtype=float)
        err = np.abs(lean - plain) / np.maximum(scale, 1e-300)
        worst = max(worst, float(err.max(initial=0.0)))
    # both are the same polynomial; a few roundings of 1.1e-16 each separate them
    assert worst <= 1e-13, worst


@pytest.mark.parametrize("name", SHIPPED)
def test_horner_derivatives_equal_plain_derivatives(name):
    import casadi as ca

    spec = load_spec(name)
    rng = np.random.default_rng(12)
    worst = 0.0
    for _label, terms in _polynomials(spec):
        names, env = _points(spec, terms, 20, rng)
        if not names:
            continue  # a constant (a blend piece can be one): no derivative to compare
        xs = ca.SX.sym("x", len(names))
        sym = {k: xs[i] for i, k in enumerate(names)}
        lean, plain = eval_polynomial(CASADI, sym, terms), eval_plain(CASADI, sym, terms)
        absterms = [_Abs(t) for t in terms]
        scale = eval_plain(CASADI, sym, absterms)
        grads = ca.Function("g", [xs], [ca.jacobian(lean, xs), ca.jacobian(plain, xs),
                                        ca.jacobian(scale, xs)])  # fmt: skip
        hess = ca.Function("h", [xs], [ca.hessian(lean, xs)[0], ca.hessian(plain, xs)[0]])
        hscale = ca.Function("hs", [xs], [ca.hessian(scale, xs)[0]])
        for j in range(20):
            x = np.array([env[k][j] for k in names])
            gl, gp, _ = (np.asarray(v).ravel() for v in grads(x))
            # derivative scale: d/dx of sum |c| x^e at |x| (sum of the magnitudes of d terms)
            gs = np.abs(np.asarray(grads(np.abs(x))[2]).ravel())
            worst = max(worst, float(np.max(np.abs(gl - gp) / np.maximum(gs, 1e-300))))
            hl, hp = (np.asarray(v) for v in hess(x))
            hs = np.abs(np.asarray(hscale(np.abs(x))))
            ok = hs > 0
            if ok.any():
                worst = max(worst, float(np.max(np.abs(hl - hp)[ok] / hs[ok])))
    # exact derivatives of the same polynomial: again only round-off apart
    assert worst <= 1e-13, worst


def test_sympy_keeps_the_plain_sum():
    import sympy as sp

    spec = load_spec("gtm")
    _label, terms = _polynomials(spec)[0]
    env = {k: sp.Symbol(k) for t in terms for k in t.powers}
    lean = eval_polynomial(SYMPY, env, terms)
    assert sp.simplify(lean - eval_plain(SYMPY, env, terms)) == 0
    # and the compiled expression really is leaner
    import casadi as ca

    xs = ca.SX.sym("x", len(env))
    sym = {k: xs[i] for i, k in enumerate(sorted(env))}
    n_lean = ca.Function("a", [xs], [eval_polynomial(CASADI, sym, terms)]).n_instructions()
    n_plain = ca.Function("b", [xs], [eval_plain(CASADI, sym, terms)]).n_instructions()
    assert n_lean <= n_plain


# -- compiled RK4 step, cache -----------------------------------------------------------------
@pytest.fixture(scope="module")
def jit_cache(tmp_path_factory):
    from upsetlab.sim.jit import compiler_command

    if compiler_command() is None:
        pytest.skip("no C compiler: the compiled path is not available here")
    mp = pytest.MonkeyPatch()
    folder = tmp_path_factory.mktemp("jitcache")
    mp.setenv("UPSETLAB_CACHE_DIR", str(folder))
    mp.delenv("UPSETLAB_JIT", raising=False)
    # a library another test loaded in this process must not stand in for this cache folder
    import upsetlab.model.native as native

    mp.setattr(native, "_LOADED", {})
    yield folder
    mp.undo()


GTM_INIT = {"V": 100.0, "alpha": 0.169, "theta": 0.169, "h": 3000.0}
GTM_U = {"thrust": 5.9, "elevator": (np.array([0.0, 2.0, 4.0, 10.0]),
                                     np.array([-0.036, -0.036, -0.08, -0.08]))}  # fmt: skip


def test_compiled_and_vm_paths_agree_on_a_10_s_run(jit_cache):
    from upsetlab.model.compiled import compile_model
    from upsetlab.sim import simulate

    model = compile_model(load_spec("gtm"))  # its own stepper: not one another test warmed
    a = simulate(model, GTM_INIT, GTM_U, 10.0, jit=True)
    b = simulate(model, GTM_INIT, GTM_U, 10.0, jit=False)
    assert a.integrator["path"] == "jit" and b.integrator["path"] == "vm"
    assert a.time.size == b.time.size == 1001
    for k in model.sim.states:
        scale = max(1.0, float(np.max(np.abs(b[k]))))
        # same IEEE operations in C and in the VM (no fast-math): agreement to round-off
        assert np.max(np.abs(a[k] - b[k])) <= 1e-12 * scale, k
    assert abs(a["V"][-1] - a["V"][0]) > 1.0  # the run really manoeuvres (elevator step)
    libs = list((jit_cache / "jit").glob("rk4_*.so"))
    assert len(libs) == 1


def test_a_new_process_loads_the_cached_library(jit_cache):
    import os
    import subprocess
    import sys
    from pathlib import Path

    from upsetlab.model.compiled import compile_model
    from upsetlab.sim import simulate

    # built into this cache folder here if not yet (a model of its own: the catalog's may hold
    # a step loaded from another folder; the 10 s run above built the 500-step chunk only)
    simulate(compile_model(load_spec("gtm")), GTM_INIT, {"thrust": 5.9}, 0.1)
    code = (
        "from upsetlab.catalog import load_model; from upsetlab.sim import simulate; "
        "r = simulate(load_model('gtm'), {'V': 100.0, 'alpha': 0.169, 'h': 3000.0}, "
        "{'thrust': 5.9}, 0.1); print(r.integrator['path'], r.integrator['reason'])"
    )
    src = str(Path(__file__).resolve().parents[1] / "src")
    env = {**os.environ, "UPSETLAB_CACHE_DIR": str(jit_cache)}
    env["PYTHONPATH"] = src + os.pathsep + env.get("PYTHONPATH", "")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                         text=True, check=True).stdout  # fmt: skip
    assert out.startswith("jit cached library rk4_"), out


def test_cache_key_follows_the_model_content(jit_cache):
    from upsetlab.model.compiled import compile_model
    from upsetlab.sim.jit import compiled_function, compiler_command, content_key
    from upsetlab.sim.simulate import rk4_step_function

    cc = compiler_command()
    spec = load_spec("gtm")
    step_a = rk4_step_function(compile_model(spec), jit=False)[0]
    step_b = rk4_step_function(compile_model(spec), jit=False)[0]
    assert content_key(step_a, cc) == content_key(step_b, cc)  # same content, same key
    # one coefficient changed: another key, so the stale library is never loaded
    data = spec.model_dump()
    comp = data["aerodynamics"]["coefficients"]["Cm"][0]  # a plain or a blended polynomial
    terms = comp["terms"] if "terms" in comp else comp["pieces"][0]
    terms[0]["coefficient"] *= 1.0 + 1e-9
    changed = type(spec).model_validate(data)
    step_c = rk4_step_function(compile_model(changed), jit=False)[0]
    assert content_key(step_c, cc) != content_key(step_a, cc)
    # the unchanged model is found in the cache (built by the previous test or now)
    compiled_function(step_a)
    fn, info = compiled_function(step_b, build=False)
    assert fn is not None and info.path == "jit"
    fn_c, info_c = compiled_function(step_c, build=False)
    assert fn_c is None and info_c.path == "vm"  # not built: not in the cache


def test_jit_off_by_environment(monkeypatch):
    from upsetlab.sim import simulate

    monkeypatch.setenv("UPSETLAB_JIT", "0")
    model = load_model("gtm")
    model.sim.__dict__.pop("_rk4_stepper", None)
    r = simulate(model, GTM_INIT, {"thrust": 5.9}, 0.5)
    assert r.integrator["path"] == "vm" and "UPSETLAB_JIT" in r.integrator["reason"]
    model.sim.__dict__.pop("_rk4_stepper", None)


# -- batches ------------------------------------------------------------------------------------
def test_batch_equals_single_runs_bit_for_bit():
    from upsetlab.sim import simulate, simulate_batch

    model = load_model("gtm")
    rng = np.random.default_rng(5)
    n = 6
    inits = [{**GTM_INIT, "h": 400.0, "V": 100.0 + 5 * rng.standard_normal(),
              "alpha": 0.12 + 0.05 * rng.standard_normal()} for _ in range(n)]  # fmt: skip
    mass = model.sim.nominal[model.sim.index_p["mass"]]
    params = [{"mass": mass * (1 + 0.05 * rng.standard_normal())} for _ in range(n)]
    controls = [{"thrust": 5.9, "elevator": -0.036 + 0.02 * rng.standard_normal()}
                for _ in range(n - 1)]  # fmt: skip
    controls.append({"thrust": lambda t: 5.0 + 0.1 * np.sin(t), "elevator": GTM_U["elevator"]})
    b = simulate_batch(model, inits, controls, 12.0, params=params, jit=False)
    assert len(b) == n
    assert any(r.startswith("ground contact") for r in b.stop_reasons)  # the ground path too
    for j in range(n):
        r = simulate(model, inits[j], controls[j], 12.0, params=params[j], jit=False)
        rb = b.run(j)
        assert r.stop_reason == rb.stop_reason
        assert np.array_equal(r.time, rb.time)
        for k in model.sim.states:
            assert np.array_equal(r[k], rb[k]), k  # the same compiled step: identical bits
        for k in ("elevator_cmd", "thrust_cmd"):
            assert np.array_equal(r[k], rb[k]), k
        for k in ("V", "alpha", "gamma"):
            # outputs by the NumPy backend on different batch sizes: round-off only
            assert np.allclose(r[k], rb[k], rtol=1e-13, atol=1e-13), k
    threaded = simulate_batch(model, inits, controls, 12.0, params=params, jit=False, threads=2)
    assert np.array_equal(np.nan_to_num(threaded.states), np.nan_to_num(b.states))
    df = b.to_dataframe(["h", "V"])
    assert len(df) == int(b.lengths.sum()) and set(df.columns) == {"run", "time", "h", "V"}


def test_batch_refuses_mismatched_lists():
    from upsetlab.errors import InputError
    from upsetlab.sim import simulate_batch

    model = load_model("gtm")
    with pytest.raises(InputError, match="params: 1 entries given for 2 runs"):
        simulate_batch(model, [GTM_INIT, GTM_INIT], {"thrust": 5.0}, 1.0, params=[{}])


# -- fixed costs --------------------------------------------------------------------------------
def test_trim_at_a_new_set_point_reuses_the_compiled_functions():
    from upsetlab.analysis import level, trim
    from upsetlab.model.compiled import compile_model

    model = compile_model(load_spec("gtm"))
    trim(model, level(100.0))
    cache = model.__dict__["_equilibrium_cache"]
    before = {k: id(v) for k, v in cache.items()}
    warm = trim(model, level(112.0))
    assert {k: id(v) for k, v in cache.items()} == before  # nothing rebuilt
    fresh = trim(compile_model(load_spec("gtm")), level(112.0))
    assert warm.converged and fresh.converged
    # same equations, same Newton path: equal to round-off of the scaling
    assert np.max(np.abs(warm.y - fresh.y) / fresh.equilibrium.y_scale) <= 1e-12
    assert warm.iterations == fresh.iterations


def test_continue_trim_second_call_reuses_its_problem():
    from upsetlab.analysis import level
    from upsetlab.bifurcation.trim_branch import continue_trim

    model = load_model("gtm")
    opts = {"max_steps": 8}
    a = continue_trim(model, level(100.0), "V", (80.0, 110.0), direction=-1, options=opts)
    cache = model.__dict__["_continuation_problem_cache"]
    problems = {k: id(v[1]) for k, v in cache.items()}
    b = continue_trim(model, level(100.0), "V", (80.0, 110.0), direction=-1, options=opts)
    assert {k: id(v[1]) for k, v in cache.items()} == problems
    assert len(a) == len(b) and np.array_equal(a.mu, b.mu)


def test_single_blas_thread_limits_and_restores():
    from upsetlab._threads import blas_threads, single_blas_thread

    before = blas_threads()
    with single_blas_thread():
        assert all(v <= 1 for v in blas_threads().values())
        with single_blas_thread():
            assert all(v <= 1 for v in blas_threads().values())
        assert all(v <= 1 for v in blas_threads().values())  # inner exit keeps the limit
    assert blas_threads() == before


# -- compiled f + A + B (model.fastpath) -------------------------------------------------------
def _small_spec():
    """f16 with one aerodynamic component per coefficient: a C build of about a second."""
    data = load_spec("f16").model_dump()
    for name, comps in data["aerodynamics"]["coefficients"].items():
        data["aerodynamics"]["coefficients"][name] = comps[:1]
    return type(load_spec("f16")).model_validate(data)


def _state(ss, V=502.0, alpha=0.037):
    return ss.vector("x", {"theta": alpha, "u": V * np.cos(alpha), "w": V * np.sin(alpha)})


def test_compiled_jacobians_agree_with_the_vm(jit_cache):
    from upsetlab.model import fastpath
    from upsetlab.model.compiled import compile_model

    ss = compile_model(_small_spec()).steady
    status = fastpath.prepare(ss, wait=True)
    assert status["path"] == "jit", status
    vm = ss._fast["fjac"]
    rng = np.random.default_rng(3)
    for V, alpha in ((502.0, 0.037), (300.0, 0.2), (150.0, 0.6)):
        x = _state(ss, V, alpha) + rng.normal(0.0, 0.01, ss.nx)
        u = rng.uniform(-0.2, 0.2, ss.nu)
        for a, b in zip(ss.jacobians(x, u), vm(x, u, ss.nominal), strict=True):
            # same IEEE operations in C and in the VM (no fast-math): equal to round-off
            assert np.max(np.abs(a - b)) <= 1e-12 * max(1.0, float(np.max(np.abs(b))))
    assert fastpath.native_status(ss)["path"] == "jit"


def test_jacobians_use_the_cached_library_after_the_lookup_calls(jit_cache):
    from upsetlab.model import fastpath
    from upsetlab.model.compiled import compile_model

    spec = _small_spec()
    assert fastpath.prepare(compile_model(spec).steady, wait=True)["path"] == "jit"
    ss = compile_model(spec).steady  # another system of the same content
    x, u = _state(ss), np.zeros(ss.nu)
    for _ in range(fastpath.LOOKUP_AFTER - 1):
        ss.jacobians(x, u)
    assert fastpath.native_status(ss)["path"] == "vm"  # a one-off trim never hashes
    ss.jacobians(x, u)
    st = fastpath.native_status(ss)
    assert st["path"] == "jit" and st["reason"] == "cached library", st


def test_jit_off_keeps_the_jacobians_on_the_vm(jit_cache, monkeypatch):
    from upsetlab.model import fastpath
    from upsetlab.model.compiled import compile_model

    monkeypatch.setenv("UPSETLAB_JIT", "0")
    ss = compile_model(_small_spec()).steady
    x, u = _state(ss), np.zeros(ss.nu)
    for _ in range(fastpath.LOOKUP_AFTER + 5):
        ss.jacobians(x, u)
    ss.__dict__["_native_fjac"].vm_seconds = fastpath.BUILD_AFTER_SECONDS  # as if it had
    ss.jacobians(x, u)
    st = fastpath.native_status(ss)
    assert st["path"] == "vm" and "off" in st["reason"], st


def test_jacobians_build_in_the_background_once_the_vm_time_is_spent(jit_cache):
    from upsetlab.model import fastpath
    from upsetlab.model.compiled import compile_model

    data = _small_spec().model_dump()
    comps = [c for cs in data["aerodynamics"]["coefficients"].values() for c in cs]
    comp = next(c for c in comps if "terms" in c)
    comp["terms"][0]["coefficient"] *= 1.0 + 1e-9  # content no other test built: a cold build
    ss = compile_model(type(_small_spec()).model_validate(data)).steady
    x, u = _state(ss), np.zeros(ss.nu)
    for _ in range(fastpath.LOOKUP_AFTER + 1):
        ss.jacobians(x, u)
    nj = ss.__dict__["_native_fjac"]
    assert nj.path == "vm" and nj.thread is None  # looked up, not found, not worth a build
    nj.vm_seconds = fastpath.BUILD_AFTER_SECONDS
    ref = ss.jacobians(x, u)  # starts the build, answered by the VM
    assert nj.thread is not None
    nj.thread.join(timeout=120.0)
    assert fastpath.native_status(ss)["path"] == "jit"
    for a, b in zip(ss.jacobians(x, u), ref, strict=True):
        assert np.max(np.abs(a - b)) <= 1e-12 * max(1.0, float(np.max(np.abs(b))))


# -- alpha cells of the compact blends (model.fastpath.CellJacobians) ---------------------------
def _gtm_point(ss, rng, alpha):
    """A state of the steady gtm at ``alpha`` with random speed, sideslip, rates and bank."""
    V, b = rng.uniform(40.0, 150.0), rng.uniform(-0.6, 0.6)
    x = np.zeros(ss.nx)
    for n, v in (("u", V * np.cos(alpha) * np.cos(b)), ("v", V * np.sin(b)),
                 ("w", V * np.sin(alpha) * np.cos(b)), ("theta", alpha),
                 ("phi", rng.uniform(-1.0, 1.0))):  # fmt: skip
        x[ss.index_x[n]] = v
    for n in ("p", "q", "r"):
        x[ss.index_x[n]] = rng.uniform(-0.5, 0.5)
    u = np.concatenate([[rng.uniform(0.0, 30.0)], rng.uniform(-0.45, 0.3, ss.nu - 1)])
    return x, u


def test_every_alpha_cell_equals_the_whole_jacobians():
    """Each cell's f, A, B (the compact blends' pieces that are not zero there) against the
    whole steady system's, at random points of every cell of the shipped gtm, beyond the
    identified alpha range too (where the held input decides the pieces), and with damage."""
    from upsetlab.catalog import load_model
    from upsetlab.model.compiled import FastCall

    model = load_model("gtm")
    ss = model.steady
    split = ss.cells
    # the union of the blends' centres, -5..85 deg (the identified range) in 2-9 deg cells
    assert split is not None and split.name == "alpha" and len(split.breaks) > 10
    assert np.degrees(split.breaks[0]) == pytest.approx(-5.0)
    assert np.degrees(split.breaks[-1]) == pytest.approx(85.0)
    whole = ss._fast["fjac"]
    rng = np.random.default_rng(7)
    p = ss.nominal.copy()
    p_dmg = ss.param_vector({"damage.left_wingtip": 0.6, "damage.vertical_tail": 0.3})
    n_whole = ss._fun["fjac"].n_instructions()
    for g in range(len(split.breaks) + 1):
        lo, hi = split.window(g)
        fn = model.cell_jacobians(split.name, (lo, hi))
        # measured 16-31 k instructions against 114 k
        assert fn.n_instructions() < 0.35 * n_whole
        cell = FastCall(fn)
        lo, hi = max(lo, -0.6), min(hi, 1.9)  # beyond the range: to -34 and 109 deg
        for k in range(4):
            x, u = _gtm_point(ss, rng, rng.uniform(lo, hi) if k else lo)
            a = float(split.blend_input(x, u, p))  # on a break: either cell, to round-off
            assert split.window(g)[0] - 1e-12 <= a <= split.window(g)[1] + 1e-12
            for pv in (p, p_dmg):
                for a, b in zip(cell(x, u, pv), whole(x, u, pv), strict=True):
                    # the left-out weights are 0 or 2e-217: equal (measured bit for bit);
                    # 1e-13 relative leaves room for a different order of the sums
                    assert np.all(np.abs(a - b) <= 1e-13 * (np.abs(b) + 1e-12)), (g, k)


def test_jacobians_go_to_the_alpha_cells_once_the_vm_time_is_spent(jit_cache, monkeypatch):
    from upsetlab.catalog import load_spec
    from upsetlab.model import fastpath
    from upsetlab.model.compiled import compile_model

    ss = compile_model(load_spec("gtm")).steady  # a fresh system (load_model's is shared)
    rng = np.random.default_rng(11)
    x, u = _gtm_point(ss, rng, 0.17)
    ref = ss._fast["fjac"](x, u, ss.nominal)
    for _ in range(fastpath.LOOKUP_AFTER + 1):  # short runs stay on the whole function
        ss.jacobians(x, u)
    st = fastpath.native_status(ss)
    assert st["path"] == "vm" and "cells" not in st
    nj = ss.__dict__["_native_fjac"]
    assert nj._cache_key is None and nj.thread is None  # the whole one is never hashed or built
    nj.vm_seconds = fastpath.CELLS_AFTER_SECONDS
    for a, b in zip(ss.jacobians(x, u), ref, strict=True):
        np.testing.assert_array_equal(a, b)  # measured: the same bits
    x2, u2 = _gtm_point(ss, rng, 0.9)  # 52 deg: another cell, built on first use
    ss.jacobians(x2, u2)
    st = fastpath.native_status(ss)
    assert st["path"] == "cells" and len(st["cells"]) == 2 and set(st["cells"].values()) == {"vm"}
    # a cell prepared at a point is compiled (the cold build of one cell: seconds)
    st = fastpath.prepare(ss, wait=True, at=(x, u, ss.nominal))
    assert "jit" in st["cells"].values()
    for a, b in zip(ss.jacobians(x, u), ref, strict=True):
        assert np.max(np.abs(a - b)) <= 1e-12 * max(1.0, float(np.max(np.abs(b))))
    # UPSETLAB_BLEND_CELLS=0 keeps the whole function
    monkeypatch.setenv("UPSETLAB_BLEND_CELLS", "0")
    ss2 = compile_model(load_spec("gtm")).steady
    ss2.jacobians(x, u)
    ss2.__dict__["_native_fjac"].vm_seconds = fastpath.CELLS_AFTER_SECONDS
    ss2.jacobians(x, u)
    assert fastpath.native_status(ss2)["path"] == "vm"
