"""FMUs of the F-16: FMPy validates them and simulates them as upsetlab does."""

from __future__ import annotations

import zipfile

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")

from fmpy import read_model_description, simulate_fmu  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

from upsetlab.exchange.fmu import export_fmu  # noqa: E402
from upsetlab.sim import simulate  # noqa: E402


@pytest.fixture(scope="module")
def fmus(f16, f16_start, tmp_path_factory):
    d = tmp_path_factory.mktemp("fmu")
    x0, u0 = f16_start
    binary = export_fmu(f16.sim, d / "f16.fmu", x0=x0, u0=u0, cs_step=0.01, opt="-O0")
    source = export_fmu(f16.sim, d / "f16_source.fmu", x0=x0, u0=u0, kind="source")
    return binary, source


def test_both_fmus_pass_fmpy_validation(fmus):
    binary, source = fmus
    assert validate_fmu(str(binary.path)) == []
    assert validate_fmu(str(source.path)) == []
    names = zipfile.ZipFile(source.path).namelist()
    assert not any(n.startswith("binaries/") for n in names)
    assert "binaries/linux64/f16.so" in zipfile.ZipFile(binary.path).namelist()
    md = read_model_description(str(binary.path))
    assert md.modelExchange is not None and md.coSimulation is not None
    causal = {v.name: v.causality for v in md.modelVariables}
    assert causal["elevator"] == "input" and causal["mass"] == "parameter"
    assert causal["alpha"] == "output" and causal["theta"] == "output"


def test_cosimulation_rk4_equals_upsetlab_rk4(f16, f16_start, fmus):
    """Co-simulation (RK4 inside the FMU, one substep per 0.01 s) vs upsetlab's RK4, dt 0.01."""
    binary, _ = fmus
    x0, u0 = f16_start
    s = f16.sim
    controls = {**u0, "elevator": -0.05}  # a step at t = 0: the aircraft pitches
    res = simulate_fmu(str(binary.path), fmi_type="CoSimulation", stop_time=3.0,
                       output_interval=0.01, step_size=0.01, start_values={"elevator": -0.05},
                       output=list(s.states))  # fmt: skip
    ours = simulate(f16, x0, controls, 3.0, dt=0.01, stop_at_ground=False)
    assert np.allclose(res["time"], ours.time[: len(res)], atol=1e-12)
    err = max(np.max(np.abs(res[n] - ours.channels[n][: len(res)])) for n in s.states)
    moved = abs(ours.channels["theta"][-1] - x0["theta"])
    assert moved > 0.01  # a real motion was compared
    # acceptance 1e-9 (states up to ~1e4 ft: the same RK4 in C and in CasADi)
    assert err < 1e-9, err


def test_model_exchange_euler_equals_explicit_euler(f16, f16_start, fmus):
    """Model Exchange with FMPy's fixed-step Euler vs explicit Euler over System.f."""
    binary, _ = fmus
    x0, u0 = f16_start
    s = f16.sim
    h, n = 0.005, 200
    res = simulate_fmu(str(binary.path), fmi_type="ModelExchange", solver="Euler",
                       step_size=h, output_interval=h, stop_time=h * n,
                       output=list(s.states))  # fmt: skip
    x = s.vector("x", x0)
    u = s.vector("u", u0)
    traj = [x.copy()]
    for _ in range(n):
        x = x + h * s.f(x, u)
        traj.append(x.copy())
    traj = np.array(traj)
    k = min(len(res), len(traj))
    err = max(np.max(np.abs(res[name][:k] - traj[:k, i])) for i, name in enumerate(s.states))
    assert k == n + 1
    assert err < 1e-9, err


def test_fmu_outputs_are_the_air_data(f16, f16_start, fmus):
    binary, _ = fmus
    x0, u0 = f16_start
    res = simulate_fmu(str(binary.path), fmi_type="CoSimulation", stop_time=0.0,
                       output_interval=0.01, output=["alpha", "V", "qbar", "mach"])  # fmt: skip
    y = f16.sim.outputs_of(f16.sim.vector("x", x0), f16.sim.vector("u", u0))
    for n in ("alpha", "V", "qbar", "mach"):
        assert abs(res[n][0] - y[n]) <= 1e-12 * (1.0 + abs(y[n])), n


def test_bad_kind_and_wrong_start_vector(f16, tmp_path):
    from upsetlab.errors import InputError

    with pytest.raises(InputError, match="kind"):
        export_fmu(f16.sim, tmp_path / "a.fmu", kind="zip")
    with pytest.raises(InputError, match="x0"):
        export_fmu(f16.sim, tmp_path / "a.fmu", x0=[1.0, 2.0])


def test_closed_loop_fmu_equals_its_rk4(refdata, tmp_path):
    """A closed loop (NESC F-16 + F16_control.dml autopilot) plugs into the same exporter:
    inputs are the set points; FMPy co-simulation equals the loop's own RK4 (NESC 13.1)."""
    import math

    from upsetlab.exchange.daveml import read_daveml
    from upsetlab.exchange.nesc import F16_DIR, FT_S_TO_KT, RHO0, DaveClosedLoop, nesc_f16_spec
    from upsetlab.model.compiled import compile_model
    from upsetlab.reference._paths import refdata_file

    model = compile_model(nesc_f16_spec())  # the WGS-84 Earth, J2 gravity
    loop = DaveClosedLoop(model, read_daveml(refdata_file(*F16_DIR, "F16_control.dml")))
    s = model.sim
    x0 = dict.fromkeys(s.states, 0.0)
    x0.update(latitude=0.6286, longitude=-1.3208, h=10013.0, theta=0.0463, u=565.08, w=26.17,
              psi=math.radians(45.0))  # fmt: skip
    x0.update(model.equations.equilibrium_aux(dict.fromkeys(s.controls, 0.0) | {"throttle": 0.139}))
    x = s.vector("x", x0)
    keas = math.sqrt(2.0 * s.outputs_of(x, np.zeros(s.nu))["qbar"] / RHO0) * FT_S_TO_KT
    sp = {"keasCmd": keas, "altCmd": 10113.0, "baseChiCmd": 45.0, "latOffset": 0.0}
    fmu = export_fmu(loop, tmp_path / "f16_cl.fmu", x0=x, u0=sp, opt="-O0")
    assert validate_fmu(str(fmu.path)) == []
    res = simulate_fmu(str(fmu.path), fmi_type="CoSimulation", stop_time=5.0, step_size=0.01,
                       output_interval=0.01, output=list(s.states))  # fmt: skip
    t, xs = loop.simulate_rk4(x, lambda tk, xk: np.array(list(sp.values())), 5.0, 0.01)
    err = max(np.max(np.abs(res[n] - xs[: len(res), i])) for i, n in enumerate(s.states))
    assert xs[-1, s.index_x["h"]] - 10013.0 > 10.0  # climbing to the commanded altitude
    assert err < 1e-9, err


def test_regulator_closed_loop_fmu_from_the_cli(tmp_path, capsys):
    """An upsetlab.control closed loop (GTM + LQI regulator, file from the control package)
    exported by ``upsetlab export --closed-loop``: FMPy validates it, and its co-simulation from
    the closed-loop equilibrium, with a speed step, equals RK4 over the loop's System.f."""
    from upsetlab.catalog import load_model
    from upsetlab.cli import main
    from upsetlab.control import closed_loop, design_regulator

    gtm = load_model("gtm")
    reg = design_regulator(gtm, {"V": 100.0, "gamma": 0.0, "psi_dot": 0.0, "beta": 0.0},
                           ("V", np.linspace(90.0, 110.0, 3)))  # fmt: skip
    reg.save(tmp_path / "reg.yaml")
    out = tmp_path / "gtm_cl.fmu"
    main(["export", "gtm", "--to", "fmu", "--closed-loop", str(tmp_path / "reg.yaml"),
          "--out", str(out), "--opt=-O0"])  # fmt: skip
    capsys.readouterr()
    assert validate_fmu(str(out)) == []
    loop = closed_loop(gtm, reg)
    s = loop.sim
    eq = loop.equilibrium({"V_ref": 100.0})
    x0 = loop.sim_state(eq, altitude=0.0)
    refs = {"V_ref": 105.0, "gamma_ref": 0.0, "psi_dot_ref": 0.0, "beta_ref": 0.0}
    start = {**dict(zip(s.states, x0.tolist(), strict=True)), **refs}
    res = simulate_fmu(str(out), fmi_type="CoSimulation", stop_time=3.0, step_size=0.01,
                       output_interval=0.01, start_values=start, output=list(s.states))  # fmt: skip
    u = s.vector("u", refs)
    x, h, traj = x0.copy(), 0.01, [x0.copy()]
    for _ in range(300):
        k1 = s.f(x, u)
        k2 = s.f(x + 0.5 * h * k1, u)
        k3 = s.f(x + 0.5 * h * k2, u)
        k4 = s.f(x + h * k3, u)
        x = x + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        traj.append(x.copy())
    traj = np.array(traj)
    err = max(np.max(np.abs(res[n] - traj[:, i])) for i, n in enumerate(s.states))
    assert traj[-1, s.index_x["u"]] - traj[0, s.index_x["u"]] > 0.5  # it speeds up
    assert err < 1e-9, err


def test_gtm_fmu_outputs_named_like_inputs_are_renamed(tmp_path):
    """The GTM has an input ``thrust`` (the command) and an output ``thrust`` (the engines'
    actual thrust): the FMU named both ``thrust`` and FMPy refused it. The output is now
    ``thrust_out``, at the output's place in ``y``."""
    from upsetlab.catalog import load_model

    s = load_model("gtm").sim
    fmu = export_fmu(s, tmp_path / "gtm.fmu", x0={"u": 100.0}, u0={"thrust": 6.0},
                     kind="source")  # fmt: skip
    assert validate_fmu(str(fmu.path)) == []
    md = read_model_description(str(fmu.path))  # validates the names (raised before)
    by_name = {v.name: v for v in md.modelVariables}
    assert by_name["thrust"].causality == "input" and by_name["thrust"].start == "6.0"
    assert by_name["thrust_out"].causality == "output"
    outs = [v.name for v in md.modelVariables if v.causality == "output"]
    kept = [n for n in s.outputs if n not in s.states]
    assert outs[len(s.states) :] == [n + "_out" if n in s.controls else n for n in kept]
