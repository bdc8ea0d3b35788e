"""Foundation benchmark: compiled expressions, simulation speed (default path), batches, BLAS.

Run: ``python benchmarks/foundation.py [--models gtm,f16,...] [--runs 1000]``. Prints, for each
of the shipped (``gtm``, ``f16``) and reference (``gtm-tables``, ``f16-tables``) models:

* CasADi instructions of ``f`` and of one RK4 step: plain term-by-term polynomials without
  shared subexpressions (the code before the lean evaluator, rebuilt in this run) against the
  Horner form with shared subexpressions;
* the default ``simulate`` (no flags) of 60 s at 100 Hz in x real time, measured in fresh
  processes: a first process with an empty cache (the C build of the RK4 step is timed), then
  a second process that finds it in the cache (the steady state of every later process), and
  the CasADi VM path (``jit=False``) and the plain expression on the VM as peers;
* 1000 five-second runs, batched (:func:`upsetlab.sim.simulate_batch`) against a loop of
  :func:`upsetlab.sim.simulate`, with the speed-up;
* per-call costs of ``f`` and ``f, A, B`` against CasADi's ordinary call (``f, A, B`` on the
  default path: for the gtm the compiled alpha cell of the trim, :mod:`upsetlab.model.fastpath`;
  the VM peer is the whole function).

A table of table lookups compares, in one process, ``f, A, B`` of ``f16-tables`` (linear
extrapolation beyond the edges, the book's Fortran) with the same tables clamped, and of
``gtm-tables-smooth`` (cubic B-splines) with ``gtm-tables`` (linear).

A wind table (per model) compares, in one process, the calm 60 s run (``model.sim``) with the
same run in a steady wind and in Dryden gusts (the disturbed system, compiled chunks), and
through a microburst (the wind evaluated at every step's position), and times the one-off
build of the disturbed system. The zero wind vector flies the calm run's trajectory on the
disturbed system (its cost over the calm run is the disturbed path's own); the other runs fly
other trajectories (the start is not a trim), which changes the cost of table lookups a little.

``--step`` prints only the kernel of the default simulation: the compiled RK4 step of every
model in one process (instructions, size of the generated C, cold build, CPU time per step),
against the kernel as it was built before (``f`` inlined four times, CasADi's C unmodified).

A last table times MOF identification (``benchmarks/identification.py``'s problem) and a
series of trims with BLAS at its default threads and limited to one (:mod:`upsetlab._threads`)
in one process; run it without ``OPENBLAS_NUM_THREADS`` set to see the difference.
Targets (issue 11): >= 2000x real time by default on every model.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

CASES = {
    "gtm": ({"V": 100.0, "alpha": 0.169, "h": 3000.0}, {"thrust": 5.9, "elevator": -0.036}),
    "gtm-tables": ({"V": 100.0, "alpha": 0.169, "h": 3000.0}, {"thrust": 5.9, "elevator": -0.036}),
    "f16": ({"V": 502.0, "alpha": 0.03691, "h": 3000.0},
            {"throttle": 0.1385, "elevator": math.radians(-0.7588)}),
    "f16-tables": ({"V": 502.0, "alpha": 0.03691, "h": 3000.0},
                   {"throttle": 0.1385, "elevator": math.radians(-0.7588)}),
    "gtm-tables-smooth": ({"V": 100.0, "alpha": 0.169, "h": 3000.0},
                          {"thrust": 5.9, "elevator": -0.036}),
}  # fmt: skip

_CHILD = r"""
import json, sys, time
name, x0, u0 = sys.argv[1], json.loads(sys.argv[2]), json.loads(sys.argv[3])
from upsetlab.catalog import load_model
from upsetlab.sim import simulate
model = load_model(name)
from upsetlab.analysis import level, trim
tr = trim(model, level(x0["V"], x0["h"]))  # the run flies its 60 s from the level trim
init, u0 = tr.sim_state(), dict(tr.controls)
t = time.perf_counter(); first = simulate(model, init, u0, 1.0); t_first = time.perf_counter() - t
best = cpu = 1e9
for _ in range(5):
    t, c = time.perf_counter(), time.process_time()
    res = simulate(model, init, u0, 60.0)
    best = min(best, time.perf_counter() - t)
    cpu = min(cpu, time.process_time() - c)
print(json.dumps({"first": t_first, "run60": best, "cpu60": cpu, "integrator": first.integrator,
                  "t_end": float(res.time[-1]), "message": res.message}))
"""


def best_of(fn, repeat: int = 5, number: int = 1) -> float:
    best = math.inf
    for _ in range(repeat):
        t = time.perf_counter()
        for _ in range(number):
            fn()
        best = min(best, (time.perf_counter() - t) / number)
    return best


def _child(name: str, cache: str) -> dict:
    env = {**os.environ, "UPSETLAB_CACHE_DIR": cache}
    src = str(Path(__file__).resolve().parents[1] / "src")
    env["PYTHONPATH"] = src + os.pathsep + env.get("PYTHONPATH", "")
    x0, u0 = CASES[name]
    out = subprocess.run([sys.executable, "-c", _CHILD, name, json.dumps(x0), json.dumps(u0)],
                         env=env, capture_output=True, text=True, check=True)  # fmt: skip
    return json.loads(out.stdout.strip().splitlines()[-1])


def _plain_model(name: str):
    """The model compiled as before the lean evaluator: term-by-term sums, no shared CSE."""
    from upsetlab.catalog import load_spec
    from upsetlab.model import compiled
    from upsetlab.model.aero import blended, components, polyeval

    saved = (components.eval_polynomial, blended.eval_polynomial, compiled._cse)
    components.eval_polynomial = blended.eval_polynomial = polyeval.eval_plain
    compiled._cse = lambda e: e
    try:
        return compiled.compile_model(load_spec(name))
    finally:
        components.eval_polynomial, blended.eval_polynomial, compiled._cse = saved


def _step_instructions(step) -> int:
    """CasADi instructions one RK4 step executes: its own and those of the functions it calls
    (the step calls ``f`` four times)."""
    if not step.is_a("MXFunction"):
        return step.n_instructions()
    n = step.n_instructions()
    for k in range(step.n_instructions()):
        node = step.instruction_MX(k)
        if node.is_call():
            n += node.which_function().n_instructions() - 1
    return n


def _trimmed(model, name: str) -> tuple[dict, dict, dict]:
    """The case with the level trim at its speed and altitude: (case, controls, initial
    state), so that every timed run flies its whole time (from the rounded values the sea-level
    trims flown at 3000 ft descended to the ground in 54 s, and the F-16 tumbled)."""
    from upsetlab.analysis import level, trim

    x0, _ = CASES[name]
    tr = trim(model, level(x0["V"], x0["h"]))
    a = float(tr.outputs["alpha"])
    x0 = {**x0, "alpha": a}
    return x0, dict(tr.controls), {**x0, "theta": a}


def bench_model(name: str, runs: int) -> list[tuple[str, str, str, str]]:
    import casadi as ca

    from upsetlab.catalog import load_model
    from upsetlab.model import fastpath
    from upsetlab.sim import simulate, simulate_batch
    from upsetlab.sim.simulate import rk4_step_function

    rows = []
    t = time.perf_counter()
    model = load_model(name)
    rows.append(("load + compile (both systems)", f"{time.perf_counter() - t:.2f} s", "", ""))
    plain = _plain_model(name)
    s, sp = model.sim, plain.sim
    n_f = ca.Function("f", [s.x_sym, s.u_sym, s.p_sym], [s.f_expr]).n_instructions()
    n_fp = ca.Function("f", [sp.x_sym, sp.u_sym, sp.p_sym], [sp.f_expr]).n_instructions()
    st_vm = rk4_step_function(model, jit=False)[0]
    st_plain = rk4_step_function(plain, jit=False)[0]
    rows.append(("CasADi instructions of f", f"{n_f}", "", f"plain {n_fp} ({n_fp / n_f:.2f}x)"))
    rows.append(("instructions per RK4 step (VM)", f"{st_vm.n_instructions()}", "",
                 f"plain {st_plain.n_instructions()}"))  # fmt: skip
    x0, u0, init = _trimmed(model, name)
    with tempfile.TemporaryDirectory() as cache:
        cold = _child(name, cache)
        warm = _child(name, cache)
    rows.append(("default simulate, cold cache: first 1 s run", f"{cold['first']:.2f} s", "",
                 f"{cold['integrator']['path']}: {cold['integrator']['reason'][:38]}"))  # fmt: skip
    # x real time = simulated time (the run's own end: 60 s from the trim) / wall time
    t_end = warm["t_end"]
    rows.append(("default simulate 60 s from the trim, warm cache (new process)",
                 f"{warm['run60'] * 1e3:.1f} ms", ">= 2000x",
                 f"{t_end / warm['run60']:.0f}x real time, "
                 f"{t_end / warm['cpu60']:.0f}x per CPU s ({warm['integrator']['path']}; "
                 f"{t_end:.1f} s simulated: {warm['message']})"))  # fmt: skip
    simulate(model, init, u0, 1.0, jit=False)
    t_vm = best_of(lambda: simulate(model, init, u0, 60.0, jit=False), repeat=3)
    rows.append(("simulate 60 s, CasADi VM (jit=False)", f"{t_vm * 1e3:.1f} ms", "",
                 f"{60.0 / t_vm:.0f}x real time"))  # fmt: skip
    simulate(plain, init, u0, 1.0, jit=False)
    t_pl = best_of(lambda: simulate(plain, init, u0, 60.0, jit=False), repeat=3)
    rows.append(("simulate 60 s, VM, plain expression", f"{t_pl * 1e3:.1f} ms", "",
                 f"{60.0 / t_pl:.0f}x real time"))  # fmt: skip
    # batched against a loop
    rng = np.random.default_rng(0)
    dv = 1 + 0.05 * rng.standard_normal(runs)
    da = 0.03 * rng.standard_normal(runs)
    inits = [
        {**init, "V": x0["V"] * a, "alpha": x0["alpha"] + b} for a, b in zip(dv, da, strict=True)
    ]
    simulate(model, inits[0], u0, 5.0)
    t = time.perf_counter()
    batch = simulate_batch(model, inits, u0, 5.0)
    t_batch = time.perf_counter() - t
    t = time.perf_counter()
    for v in inits:
        simulate(model, v, u0, 5.0)
    t_loop = time.perf_counter() - t
    rows.append((f"{runs} x 5 s runs, batched ({batch.integrator['path']})",
                 f"{t_batch:.2f} s", "", f"{runs * 5.0 / t_batch:.0f}x real time"))  # fmt: skip
    rows.append((f"{runs} x 5 s runs, loop of simulate", f"{t_loop:.2f} s", "",
                 f"batch speed-up {t_loop / t_batch:.2f}x"))  # fmt: skip
    # per call
    ss = model.steady
    x = ss.vector("x", {"theta": x0["alpha"], "u": x0["V"] * math.cos(x0["alpha"]),
                        "w": x0["V"] * math.sin(x0["alpha"])})  # fmt: skip
    u = ss.vector("u", u0)
    p = ss.nominal
    t_f = best_of(lambda: ss.f(x, u, p), number=2000)
    t_f_peer = best_of(lambda: ss._fun["f"](x, u, p), number=500)
    rows.append(("f per call", f"{t_f * 1e6:.1f} us", "", f"{t_f_peer / t_f:.1f}x vs ca call"))
    vm = ss._fast["fjac"]
    t_vm = best_of(lambda: vm(x, u, p), number=300)
    t_fj_peer = best_of(lambda: ss._fun["fjac"](x, u, p), number=300)
    with tempfile.TemporaryDirectory() as cache:  # a cold build, timed
        os.environ["UPSETLAB_CACHE_DIR"] = cache
        t = time.perf_counter()
        status = fastpath.prepare(ss, wait=True, at=(x, u, p))  # (gtm: the trim's alpha cell)
        t_build = time.perf_counter() - t
        os.environ.pop("UPSETLAB_CACHE_DIR")
        t_fj = best_of(lambda: ss.jacobians(x, u, p), number=1000)
    cells = f" (one cell of {len(ss.cells.breaks) + 1})" if "cells" in status else ""
    rows.append(("f + A + B per call (default: compiled C)", f"{t_fj * 1e6:.1f} us", "<= 50 us",
                 f"{t_vm / t_fj:.1f}x vs VM ({t_vm * 1e6:.1f} us), {t_fj_peer / t_fj:.1f}x vs "
                 f"ca call; path {status['path']}, cold build {t_build:.1f} s{cells}"))  # fmt: skip
    return rows


def best_cpu(fn, repeat: int = 5) -> float:
    """Least process CPU time of ``fn`` (less sensitive than wall time to a loaded machine)."""
    best = math.inf
    for _ in range(repeat):
        t = time.process_time()
        fn()
        best = min(best, time.process_time() - t)
    return best


def bench_wind(name: str) -> list[tuple[str, str, str, str]]:
    """Calm against disturbed runs of 60 s at 100 Hz, same process, CPU time (see the
    docstring)."""
    from upsetlab.catalog import load_model
    from upsetlab.scenario.turbulence import DrydenTurbulence
    from upsetlab.scenario.wind import Microburst, SteadyWind
    from upsetlab.sim import simulate

    model = load_model(name)
    x0, u0, init = _trimmed(model, name)
    simulate(model, init, u0, 1.0)
    t_calm = best_cpu(lambda: simulate(model, init, u0, 60.0))
    t = time.perf_counter()
    simulate(model, init, u0, 1.0, wind=(1.0, 0.0, 0.0))  # builds sim_disturbed and its step
    t_build = time.perf_counter() - t
    gusts = DrydenTurbulence("moderate", wingspan=model.spec.geometry.b).generate(
        60.0, 0.01, x0["V"], x0["h"], seed=1)  # fmt: skip
    mb = Microburst(x_c=3000.0, radius=1500.0, z_m=300.0).with_max_outflow(20.0)
    rows = [("simulate 60 s calm (model.sim), CPU", f"{t_calm * 1e3:.1f} ms", "",
             f"{60.0 / t_calm:.0f}x real time")]  # fmt: skip
    for label, kw in (("zero wind vector (the disturbed system, same flight)",
                       {"wind": (0.0, 0.0, 0.0)}),
                      ("steady wind", {"wind": SteadyWind(20.0, 1.0)}),
                      ("Dryden gust record", {"gusts": gusts}),
                      ("microburst (wind at each step's state)", {"wind": mb})):  # fmt: skip
        tw = best_cpu(lambda kw=kw: simulate(model, init, u0, 60.0, **kw), repeat=3)
        rows.append((f"simulate 60 s, {label}", f"{tw * 1e3:.1f} ms", "",
                     f"{tw / t_calm:.2f}x the calm run"))  # fmt: skip
    rows.append(("first wind run: build sim_disturbed + its RK4 step", f"{t_build:.2f} s", "",
                 "once per model (C step cached across processes)"))  # fmt: skip
    return rows


def _fab_time(model, name: str) -> float:
    x0, u0 = CASES[name]
    ss = model.steady
    x = ss.vector("x", {"theta": x0["alpha"], "u": x0["V"] * math.cos(x0["alpha"]),
                        "w": x0["V"] * math.sin(x0["alpha"])})  # fmt: skip
    u = ss.vector("u", u0)
    vm = ss._fast["fjac"]  # the VM, as in the peers (the compiled path is timed above)
    return best_of(lambda: vm(x, u, ss.nominal), number=1000)


def bench_tables() -> list[tuple[str, str, str, str]]:
    """f + A + B of the table variants against their linear / clamped peers, same process."""
    from upsetlab.catalog import load_model, load_spec
    from upsetlab.model.compiled import compile_model

    f16 = load_model("f16-tables")
    data = load_spec("f16-tables").to_dict()
    for comps in data["aerodynamics"]["coefficients"].values():
        for c in comps:
            if c["kind"] == "table":
                c["extrapolation"] = "clamp"
    data["engines"][0]["thrust"]["extrapolation"] = "clamp"
    from upsetlab.model.spec import AircraftSpec

    f16_clamped = compile_model(AircraftSpec.from_dict(data))
    t_lin, t_clamp = _fab_time(f16, "f16-tables"), _fab_time(f16_clamped, "f16-tables")
    t_gtm = _fab_time(load_model("gtm-tables"), "gtm-tables")
    t_smooth = _fab_time(load_model("gtm-tables-smooth"), "gtm-tables-smooth")
    return [
        ("f16-tables f + A + B (linear extrapolation)", f"{t_lin * 1e6:.1f} us", "",
         f"{t_lin / t_clamp:.2f}x the clamped tables ({t_clamp * 1e6:.1f} us)"),
        ("gtm-tables-smooth f + A + B (B-splines)", f"{t_smooth * 1e6:.1f} us", "",
         f"{t_smooth / t_gtm:.2f}x gtm-tables ({t_gtm * 1e6:.1f} us, linear)"),
    ]  # fmt: skip


def bench_threads() -> list[tuple[str, str, str, str]]:
    """MOF and trims with BLAS threads at their default and limited to one, same process."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from identification import INPUTS, MAX_ORDER, MAX_TOTAL, make_data

    from upsetlab._threads import blas_threads
    from upsetlab.analysis import level, trim
    from upsetlab.catalog import load_model
    from upsetlab.ident import mof

    x, z, _true, _nv = make_data(4000, 1)
    model = load_model("gtm")
    speeds = np.linspace(80.0, 120.0, 40)
    rows = []
    default = blas_threads()
    times = {}
    for label, value in (("default", "0"), ("limited to 1", "1")):
        os.environ["UPSETLAB_BLAS_THREADS"] = value
        t_mof = best_of(lambda: mof(x, z, INPUTS, MAX_ORDER, MAX_TOTAL, keep_basis=False),
                        repeat=2)  # fmt: skip
        t_trim = best_of(lambda: [trim(model, level(float(v))) for v in speeds], repeat=2)
        times[label] = (t_mof, t_trim)
    os.environ.pop("UPSETLAB_BLAS_THREADS", None)
    (m0, t0), (m1, t1) = times["default"], times["limited to 1"]
    rows.append(("BLAS threads by default", str(default), "", ""))
    rows.append(("MOF classic, 4000 points, default threads", f"{m0:.2f} s", "", ""))
    rows.append(("MOF classic, 4000 points, 1 thread", f"{m1:.2f} s", "",
                 f"{m0 / m1:.2f}x faster limited"))  # fmt: skip
    rows.append(("40 trims (gtm), default threads", f"{t0 * 1e3:.1f} ms", "", ""))
    rows.append(("40 trims (gtm), 1 thread", f"{t1 * 1e3:.1f} ms", "",
                 f"{t0 / t1:.2f}x faster limited"))  # fmt: skip
    return rows


def _inlined_step(sysm):
    """The RK4 step as built before this kernel: one SX expression, ``f`` inlined four times
    (what the CasADi VM still runs)."""
    from upsetlab.sim.simulate import _rk4_step

    return _rk4_step(sysm, calls=False)


def _build_as_generated(fn, folder: str):
    """``fn`` compiled from CasADi's C as generated (no ``model/ccode.py`` rewrite)."""
    import casadi as ca

    from upsetlab.model.native import FLAGS, compiler_command

    folder = tempfile.mkdtemp(dir=folder)  # one file name per build (dlopen keeps paths)
    src = Path(folder) / f"{fn.name()}.c"
    cg = ca.CodeGenerator(src.name)
    cg.add(fn)
    src.write_text(cg.dump())
    lib = Path(folder) / f"{fn.name()}.so"
    subprocess.run([*compiler_command(), *FLAGS, str(src), "-o", str(lib), "-lm"], check=True)
    return ca.external(fn.name(), str(lib))


def bench_step(names: list[str]) -> list[tuple[str, str, str, str]]:
    """The kernel of the default simulation: one compiled RK4 step, all models in one process.

    Per model: CasADi instructions of ``f`` and of the step (four calls of ``f``), the size of
    the generated C, the cold C build (empty cache) and the CPU time per step of 6000 steps
    (the 60 s at 100 Hz of the simulation table) in the compiled chunks of 500 steps that
    ``simulate`` calls, without anything around them, best of 9 rounds taken in turn over the
    models (a loaded machine slows them alike). The peer is the kernel as it was built before
    (``f`` inlined four times in one SX step, CasADi's C as generated, same flags, CasADi's
    loop over the steps), rebuilt in this run; its states are compared with the kernel's
    after the 6000 steps. ``x real time`` is the
    kernel's bound on the 100 Hz simulation (h = 0.01 s per step).
    """
    import casadi as ca

    from upsetlab.catalog import load_model
    from upsetlab.model.compiled import FastCall
    from upsetlab.sim.simulate import COMPILED_CHUNK, _stepper, initial_state

    n = 6000
    rows, calls = [], {}
    with tempfile.TemporaryDirectory() as cache:
        os.environ["UPSETLAB_CACHE_DIR"] = cache
        try:
            for name in names:
                model = load_model(name)
                s = model.sim
                n_f = ca.Function("f", [s.x_sym, s.u_sym, s.p_sym], [s.f_expr]).n_instructions()
                kernel = _stepper(model).kernel  # what is compiled: f called four times
                src = ca.CodeGenerator("step.c")
                src.add(kernel)
                t = time.perf_counter()
                chunk, path, _reason = _stepper(model).chunk(COMPILED_CHUNK)  # as simulate
                t_build = time.perf_counter() - t
                before = _build_as_generated(_inlined_step(s), cache)
                x0, u0 = CASES.get(name, CASES["gtm"])  # a spec file: the GTM trim
                x = initial_state(model, {**x0, "theta": x0["alpha"]}, u0)
                m = COMPILED_CHUNK
                u = np.array([u0.get(k, 0.0) for k in s.controls])[:, None].repeat(m, axis=1)
                pr = np.asarray(s.nominal, dtype=float)[:, None].repeat(m, axis=1)
                args = (x, u, u, u, pr, 0.01)
                peer = FastCall(before.mapaccum("chunk", m))  # the loop in CasADi, as before
                xa, xb = x, x
                for _ in range(n // m):
                    xa = chunk(xa, *args[1:])[0][:, -1]
                    xb = peer(xb, *args[1:])[0][:, -1]
                same = np.max(np.abs(xa - xb) / np.maximum(1.0, np.abs(xb)))
                calls[name] = (chunk, peer, args)
                size = len(src.dump()) // 1024
                rows.append([name, f"{n_f} / {_step_instructions(kernel)}",
                             f"{size} KB, {t_build:.1f} s ({path})", same])  # fmt: skip
        finally:
            os.environ.pop("UPSETLAB_CACHE_DIR", None)
    best = {k: [math.inf, math.inf] for k in calls}
    for _ in range(9):
        for name, (chunk, peer, args) in calls.items():
            for j, fn in enumerate((chunk, peer)):
                t = time.process_time()
                for _ in range(n // COMPILED_CHUNK):
                    fn(*args)
                best[name][j] = min(best[name][j], (time.process_time() - t) / n)
    return [(f"{name}: instructions f / RK4 step", ins, f"C {c}",
             f"{best[name][0] * 1e6:.2f} us CPU per step = {0.01 / best[name][0]:.0f}x real "
             f"time (kernel); before {best[name][1] * 1e6:.2f} us, "
             f"{best[name][1] / best[name][0]:.2f}x faster; states after 6000 steps differ "
             f"by {same:.1e}")
            for name, ins, c, same in rows]  # fmt: skip


def main(argv: list[str] | None = None) -> int:
    from rich.console import Console
    from rich.table import Table

    from upsetlab import reference as ref

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--models", default="gtm,f16,gtm-tables,f16-tables")
    ap.add_argument("--runs", type=int, default=1000)
    ap.add_argument("--no-threads", action="store_true", help="skip the BLAS threads table")
    ap.add_argument("--tables", action="store_true", help="only the table-lookup comparison")
    ap.add_argument("--no-wind", action="store_true", help="skip the wind tables")
    ap.add_argument("--step", action="store_true", help="only the RK4 step kernel table")
    args = ap.parse_args(argv)
    console = Console(width=130)
    if args.step:
        table = Table(title="RK4 step kernel (compiled C), all models in one process")
        for col in ("measure", "value", "C source, cold build", "CPU per step"):
            table.add_column(col)
        for row in bench_step(args.models.split(",")):
            table.add_row(*row)
        console.print(table)
        return 0
    if ref.refdata_available():
        table = Table(title="Table lookups: interpolation / extrapolation variants, same process")
        for col in ("measure", "value", "target", "ratio / note"):
            table.add_column(col)
        for row in bench_tables():
            table.add_row(*row)
        console.print(table)
    if args.tables:
        return 0
    for name in args.models.split(","):
        if "-tables" in name and not ref.refdata_available():
            console.print(f"{name}: reference data absent (set UPSETLAB_REFDATA)")
            continue
        table = Table(title=name)
        for col in ("measure", "value", "target", "ratio / note"):
            table.add_column(col)
        for row in bench_model(name, args.runs):
            table.add_row(*row)
        console.print(table)
        if not args.no_wind:
            table = Table(title=f"{name}: wind and gusts, same process")
            for col in ("measure", "value", "target", "ratio / note"):
                table.add_column(col)
            for row in bench_wind(name):
                table.add_row(*row)
            console.print(table)
    if not args.no_threads:
        table = Table(title="BLAS threads (threadpoolctl), same process")
        for col in ("measure", "value", "target", "ratio / note"):
            table.add_column(col)
        for row in bench_threads():
            table.add_row(*row)
        console.print(table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
