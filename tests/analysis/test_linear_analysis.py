"""Linearization: exact Jacobians vs central differences, named modes, zeros, PBH, LPV."""

from __future__ import annotations

import numpy as np
import pytest

from upsetlab.analysis import (
    LPVFamily,
    equilibrium_function,
    level,
    linearize,
    lpv_family,
    sideslip,
    transmission_zeros,
    trim,
    trim_sequence,
)


def _central(fun, z0, h):
    cols = []
    for j in range(z0.size):
        e = np.zeros_like(z0)
        e[j] = h[j]
        cols.append((fun(z0 + e) - fun(z0 - e)) / (2 * h[j]))
    return np.column_stack(cols)


@pytest.mark.parametrize("name, motion", [("f16-tables", level(502.0)),
                                          ("gtm-tables", sideslip(100.0, 0.03))])  # fmt: skip
def test_A_B_match_central_differences(name, motion):
    from upsetlab.catalog import load_model
    from upsetlab.reference import require_refdata

    require_refdata()
    m = load_model(name)
    res = trim(m, motion)
    sysm = m.steady
    x, u, p = res.point
    if name == "gtm-tables":
        # the DesignSim damping tables have breakpoints at p_hat = q_hat = r_hat = 0, where
        # the (one-sided) derivative jumps and no central difference can agree; move the
        # rates into the table cells (A and B are exact at any point, trimmed or not)
        for k, dv in (("p", 0.013), ("q", 0.011), ("r", 0.017)):
            x[sysm.index_x[k]] += dv
    lin = linearize(m, x, u, p)
    # steps ~1e-5 of each variable's size: central-difference truncation ~h^2 * f''' and
    # rounding ~eps/h both stay far below 1e-6 relative (table cells are ~1e-2 rad wide, so
    # the stencil stays inside one cell)
    hx = 1e-5 * np.maximum(np.abs(x), 1.0)
    hu = 1e-6 * np.maximum(np.abs(u), 1.0)
    Afd = _central(lambda z: sysm.f(z, u, p), x, hx)
    Bfd = _central(lambda z: sysm.f(x, z, p), u, hu)
    for M, Mfd in ((lin.A, Afd), (lin.B, Bfd)):
        # "1e-6 relative": each column against its own norm (columns differ by 1e4 in size)
        for j in range(M.shape[1]):
            ref = max(np.linalg.norm(M[:, j]), 1e-12)
            assert np.linalg.norm(M[:, j] - Mfd[:, j]) <= 1e-6 * ref, (name, j)


def test_f16_modes_named(f16_tables):
    lin = trim(f16_tables, level(502.0)).linearize()
    modes = {m.name: m for m in lin.modes()}
    # lateral modes of the F-16 at 502 ft/s: a fast roll subsidence, a slow spiral and a
    # lightly damped Dutch roll (Stevens & Lewis, sec. 4.4: roll ~ -3.6, DR ~ 3 rad/s)
    assert {"roll", "spiral", "Dutch roll", "heading"} <= set(modes)
    assert 2.0 < modes["roll"].frequency < 6.0 and modes["roll"].stable
    assert 2.0 < modes["Dutch roll"].frequency < 4.5 and 0.05 < modes["Dutch roll"].damping < 0.4
    assert modes["spiral"].frequency < 0.1
    assert modes["heading"].frequency < 1e-9
    # longitudinal (xcg = 0.35, relaxed stability): the short period has split into real roots
    lon = [m for m in lin.modes() if m.longitudinal_fraction > 0.5]
    assert len(lon) == 3 and any(m.name.startswith("short period") for m in lon)
    for m in lin.modes():
        d = m.to_dict()
        assert set(d["shape"]) == set(lin.states)
        assert max(v[0] for v in d["shape"].values()) == pytest.approx(1.0)  # normalized


def test_f16_forward_cg_has_classical_modes(f16_at_xcg):
    lin = trim(f16_at_xcg(0.30), level(502.0)).linearize()
    names = [m.name for m in lin.modes()]
    # at xcg = 0.30 the F-16 is statically stable: an oscillatory short period and phugoid
    assert "short period" in names and "phugoid" in names
    sp = next(m for m in lin.modes() if m.name == "short period")
    ph = next(m for m in lin.modes() if m.name == "phugoid")
    assert sp.frequency > 10 * ph.frequency


def test_zeros_textbook_and_python_control():
    import control

    # G(s) = (s+2)(s+3) / ((s+1)(s+4)(s+5)): zeros -2, -3 exactly
    sys = control.ss(control.tf([1, 5, 6], [1, 10, 29, 20]))
    z = transmission_zeros(sys.A, sys.B, sys.C, sys.D)
    np.testing.assert_allclose(np.sort(z.real), [-3.0, -2.0], atol=1e-9)  # eig rounding
    rng = np.random.default_rng(3)
    for n, m in ((6, 2), (8, 3), (9, 4)):
        A, B = rng.normal(size=(n, n)), rng.normal(size=(n, m))
        C, D = rng.normal(size=(m, n)), rng.normal(size=(m, m)) * (n == 9)
        ours = np.sort_complex(transmission_zeros(A, B, C, D))
        theirs = np.sort_complex(control.ss(A, B, C, D).zeros())
        # the same generalized eigenproblem solved two ways: agree to ~1e-8
        np.testing.assert_allclose(ours, theirs, rtol=1e-7, atol=1e-8)


def test_zeros_non_square():
    # a tall system (3 outputs, 2 inputs) with an unobservable mode at -7 has exactly that
    # invariant (output-decoupling) zero; a wide one (3 inputs, 2 outputs) with an
    # uncontrollable mode at -7 has that input-decoupling zero; generic ones have no others
    rng = np.random.default_rng(5)
    A = np.diag([-7.0, -1.0, -2.0, -3.0])
    A[1:, 1:] += 0.3 * rng.normal(size=(3, 3))
    A[0, 1:] = rng.normal(size=3)  # mode -7 driven by the others, driving none
    B = rng.normal(size=(4, 2))
    C = rng.normal(size=(3, 4))
    C[:, 0] = 0.0
    z = transmission_zeros(A, B, C, np.zeros((3, 2)))
    np.testing.assert_allclose(z, [-7.0], atol=1e-8)  # eigenvalue rounding
    At = A.T.copy()  # dual: mode -7 uncontrollable
    zw = transmission_zeros(At, C.T, B.T, np.zeros((2, 3)))
    np.testing.assert_allclose(zw, [-7.0], atol=1e-8)
    generic = transmission_zeros(rng.normal(size=(5, 5)), rng.normal(size=(5, 2)),
                                 rng.normal(size=(3, 5)), np.zeros((3, 2)))  # fmt: skip
    assert generic.size == 0


def test_f16_zeros_vs_control_and_pbh(f16_tables):
    res = trim(f16_tables, level(502.0))
    reg = res.regulator_system()  # free effectors -> regulated V, gamma, psi_dot, beta
    assert reg.A.shape == (8, 8) and reg.B.shape == (8, 4)
    ours = np.sort_complex(reg.zeros())
    theirs = reg.to_control().zeros()
    # python-control 0.10 (scipy eig of the same pencil) returns the infinite zeros as
    # huge finite numbers (~1e13..1e16) here; compare the finite ones
    theirs = np.sort_complex(theirs[np.abs(theirs) < 1e8])
    np.testing.assert_allclose(ours, theirs, rtol=1e-7, atol=1e-8)
    assert not np.any(np.abs(ours) < 1e-6)  # regular trim: no zero at the origin (Thm 2.3)
    st = reg.structure()
    assert st["B"]["rank"] == 4 and st["C"]["rank"] == 4
    lin = res.linearize(outputs=["V", "alpha", "beta"])
    obs = {round(o["eigenvalue"][0], 9): o["observable"] for o in lin.observability()}
    # the heading mode is invisible in V, alpha, beta: unobservable (PBH), everything else
    # seen; controllability: all modes controllable with four effectors
    assert obs[0.0] is False
    assert all(c["controllable"] for c in lin.controllability())


def test_to_control_and_wind_states(f16_tables):
    lin = trim(f16_tables, level(502.0)).linearize()
    ss = lin.to_control()
    assert ss.nstates == 9 and ss.ninputs == 4
    w = lin.with_wind_states()
    assert w.states[6:] == ("V", "alpha", "beta")
    # a change of coordinates keeps the spectrum (to rounding)
    np.testing.assert_allclose(np.sort_complex(w.eigenvalues()),
                               np.sort_complex(lin.eigenvalues()), atol=1e-9)  # fmt: skip
    # in wind states, output alpha is state alpha
    i = w.outputs.index("alpha")
    np.testing.assert_allclose(w.C[i], np.eye(9)[7], atol=1e-12)


def test_lpv_family_save(gtm_tables, tmp_path):
    from scipy.io import loadmat

    trims = trim_sequence(gtm_tables, [level(V) for V in (90.0, 100.0, 110.0, 120.0)])
    assert all(t.converged for t in trims)
    fam = lpv_family(gtm_tables, trims, outputs=["V", "alpha", "q"])
    assert fam.A.shape == (4, 9, 9) and fam.C.shape == (4, 3, 9)
    np.testing.assert_array_equal(fam.schedule["V"], [90.0, 100.0, 110.0, 120.0])
    fam.save(tmp_path / "f.npz")
    back = LPVFamily.load_npz(tmp_path / "f.npz")
    np.testing.assert_array_equal(back.A, fam.A)
    assert back.outputs == ("V", "alpha", "q")
    fam.save(tmp_path / "f.mat")
    mat = loadmat(tmp_path / "f.mat")
    np.testing.assert_allclose(mat["A"], fam.A)
    # raw (x, u, p) points work too (e.g. from a continuation branch)
    fam2 = lpv_family(gtm_tables, [t.point for t in trims])
    np.testing.assert_allclose(fam2.A, fam.A)


def test_equilibrium_function_for_continuation(gtm_tables):
    res = trim(gtm_tables, level(100.0))
    F, names, eq = equilibrium_function(gtm_tables, level(100.0), parameter="V")
    assert names[:8] == ("phi", "theta", "p", "q", "r", "u", "v", "w")
    assert float(np.linalg.norm(np.asarray(F(res.y, 100.0)))) < 1e-10  # the trim solves it
    assert float(np.linalg.norm(np.asarray(F(res.y, 101.0)))) > 1e-3  # mu moves the set point
    # a model parameter as mu: the cg position
    Fx, _, _ = equilibrium_function(gtm_tables, level(100.0), parameter="x_cg")
    xcg = gtm_tables.steady.nominal[gtm_tables.steady.index_p["x_cg"]]
    assert float(np.linalg.norm(np.asarray(Fx(res.y, xcg)))) < 1e-10
    # and it feeds the project's continuation problem directly
    from upsetlab.continuation.problem import ContinuationProblem

    prob = ContinuationProblem(F, n=len(names))
    assert prob is not None
    x, u = eq.unpack(res.y)
    np.testing.assert_allclose(x, res.x)
    np.testing.assert_allclose(u, res.u)


def test_linearize_any_point_and_errors(f16_tables):
    from upsetlab.errors import InputError

    sysm = f16_tables.steady
    x = sysm.vector("x", {"u": 500.0, "w": 20.0, "theta": 0.04})
    u = sysm.vector("u", {"throttle": 0.2})
    lin = linearize(f16_tables, x, u, outputs=["V", "nz"])
    assert lin.outputs == ("V", "n_z")
    sim = f16_tables.sim
    xs = sim.vector("x", {"u": 500.0, "w": 20.0, "theta": 0.04, "h": 1000.0})
    assert linearize(f16_tables, xs, u, system="sim").A.shape[0] == sim.nx
    with pytest.raises(InputError, match="not an output"):
        linearize(f16_tables, x, u, outputs=["lift"])
    with pytest.raises(InputError, match="values"):
        linearize(f16_tables, x[:3], u)
