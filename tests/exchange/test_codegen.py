"""Generated C code of the model equals the compiled System (f, outputs, Jacobians)."""

from __future__ import annotations

import subprocess

import numpy as np
import pytest

from upsetlab.exchange.codegen import CModel, compile_program, compile_shared, generate_c


@pytest.fixture(scope="module", params=["sim", "steady"])
def c_model(request, f16, tmp_path_factory):
    system = getattr(f16, request.param)
    d = tmp_path_factory.mktemp(f"c_{request.param}")
    code = generate_c(system, d, f"f16_{request.param}")
    lib = compile_shared([code.source], d / "libmodel.so", opt="-O0")  # fast to compile
    return system, code, CModel(code, lib)


def _points(system, n=20, seed=1):
    """Random flight states (speeds 300-900 ft/s, angles of +-0.3 rad) and commands."""
    rng = np.random.default_rng(seed)
    for _ in range(n):
        x = rng.uniform(-0.3, 0.3, system.nx)
        x[system.index_x["u"]] = rng.uniform(300.0, 900.0)
        x[system.index_x["v"]] = rng.uniform(-50.0, 50.0)
        x[system.index_x["w"]] = rng.uniform(-50.0, 150.0)
        if "h" in system.index_x:
            x[system.index_x["h"]] = rng.uniform(0.0, 40000.0)
        if "engine_power" in system.index_x:
            x[system.index_x["engine_power"]] = rng.uniform(0.0, 100.0)
        u = rng.uniform(-0.3, 0.3, system.nu)
        p = system.nominal.copy()
        if "altitude" in system.index_p:
            p[system.index_p["altitude"]] = rng.uniform(0.0, 40000.0)
        yield x, u, p


def _rel(a, b):
    return np.max(np.abs(a - b) / (1.0 + np.abs(b)))


def test_c_functions_equal_the_system(c_model):
    system, _, cm = c_model
    worst = 0.0
    for x, u, p in _points(system):
        f, A, B = system.jacobians(x, u, p)
        y, C, D = system.output_jacobians(x, u, p)
        fc, Ac, Bc = cm.jacobians(x, u, p)
        yc, Cc, Dc = cm.output_jacobians(x, u, p)
        worst = max(worst, _rel(cm.f(x, u, p), system.f(x, u, p)), _rel(fc, f), _rel(Ac, A),
                    _rel(Bc, B), _rel(cm.outputs(x, u, p), y), _rel(yc, y), _rel(Cc, C),
                    _rel(Dc, D))  # fmt: skip
    # the same operations in the same order in C as in CasADi's virtual machine: agreement to
    # rounding (1e-12 relative to 1 + |value| is the acceptance)
    assert worst < 1e-12, worst


def test_driver_prints_the_same_numbers(c_model, tmp_path):
    system, code, _ = c_model
    if system.steady:
        pytest.skip("the driver is the same program for both systems; built once (sim)")
    exe = compile_program([code.source, code.driver], tmp_path / "driver", opt="-O0")
    x, u, p = next(_points(system, 1, seed=7))
    text = " ".join(repr(float(v)) for v in [*x, *u, *p])
    run = subprocess.run([str(exe)], input=text, capture_output=True, text=True, check=True)
    lines = {ln.split()[0]: np.array(ln.split()[1:], dtype=float) for ln in run.stdout.splitlines()}
    f, A, B = system.jacobians(x, u, p)
    assert _rel(lines["f"], f) < 1e-12
    assert _rel(lines["A"], A.ravel(order="F")) < 1e-12
    assert _rel(lines["y"], system.output_vector(x, u, p)) < 1e-12
    # p is optional on input: the driver falls back to the nominal parameters
    run = subprocess.run([str(exe)], input=" ".join(repr(float(v)) for v in [*x, *u]),
                         capture_output=True, text=True, check=True)  # fmt: skip
    f0 = np.array(run.stdout.splitlines()[0].split()[1:], dtype=float)
    assert _rel(f0, system.f(x, u, system.nominal)) < 1e-12


def test_header_declares_dimensions_and_names(c_model):
    system, code, _ = c_model
    h = code.header.read_text()
    n = code.name.upper()
    assert f"#define {n}_NX {system.nx}" in h and f"#define {n}_NU {system.nu}" in h
    src = code.source.read_text()
    assert all(f'"{s}"' in src for s in system.states)
