"""The sparse path of the continuation engine (SuperLU, LU determinant signs, ARPACK
stability), the run context and method registry, the options shape and the problem cache."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp

from upsetlab.continuation import METHODS, RunContext, continuation, switch_branch
from upsetlab.continuation import examples as ex
from upsetlab.continuation.linalg import border, dense_solve, factor
from upsetlab.errors import InputError

# Bratu u'' + lam e^u = 0 on [0, 1], u(0) = u(1) = 0: the fold of the continuous problem
# (Bratu 1914; e.g. Boyd 1986, lam* = 3.51383071912516...)
LAM_STAR = 3.513830719125162


def bratu(N: int, **options: object):
    """The Bratu branch from lam = 0.5 through the fold, unknowns scaled by sqrt(N - 2) (the
    scaled norm is the discrete L2 norm)."""
    opts = {"scale": float(np.sqrt(N - 2)), "ds": 0.05, "ds_max": 0.5, "max_steps": 400}
    opts.update(options)
    return continuation(ex.bratu_fd, np.zeros(N - 2), 0.5, (0.5, 4.0), args=(N,), options=opts)


def fold_of(b) -> float:
    folds = [p for p in b.points("fold") if p.converged]
    assert len(folds) == 1
    return folds[0].mu


def test_bratu_fold_sparse_richardson():
    """The FD fold converges as O(h^2) to lam*: Richardson's (4 lam(h/2) - lam(h)) / 3 from
    h = 1/200 and 1/400 matches the continuous value."""
    lam_h = fold_of(bratu(201, linear_solver="sparse", stop_at=("fold",)))
    lam_h2 = fold_of(bratu(401, linear_solver="sparse", stop_at=("fold",)))
    # the O(h^2) error itself: about 4.6e-5 at h = 1/200 (so the test sees the FD value)
    assert 1e-5 < LAM_STAR - lam_h < 1e-4
    # the extrapolation leaves the O(h^4) term: about 2e-10 measured; 1e-9 allows 5x that
    assert abs((4 * lam_h2 - lam_h) / 3 - LAM_STAR) < 1e-9


def test_bratu51_sparse_matches_reference():
    """N = 51 forced onto the sparse path: the recomputed reference of the benchmark set."""
    b = continuation(
        ex.bratu_fd,
        np.zeros(49),
        0.0,
        (0, 4.0),
        options={"max_steps": 120, "linear_solver": "sparse"},
    )
    assert b.extra["linear_solver"] == "sparse"
    # Newton on the fold system converges to ~1e-13; the reference has 12 digits
    assert fold_of(b) == pytest.approx(ex.REFERENCE["bratu51"]["fold"], rel=1e-11)


def test_sparse_and_dense_paths_agree():
    """N = 201: the same branch point by point, the same fold and stability counts."""
    bs = bratu(201, linear_solver="sparse")
    bd = bratu(201, linear_solver="dense")
    assert (bs.extra["linear_solver"], bd.extra["linear_solver"]) == ("sparse", "dense")
    assert bs.extra["n_eigs"] == 6 and bs.eigenvalues.shape[1] == 6
    assert bd.eigenvalues.shape[1] == 199
    assert len(bs) == len(bd)
    # both solve the same equations to tol = 1e-10 (scaled): the points agree far below it
    np.testing.assert_allclose(bs.mu, bd.mu, rtol=0, atol=1e-9)
    np.testing.assert_allclose(bs.y, bd.y, rtol=0, atol=1e-8)
    assert fold_of(bs) == pytest.approx(fold_of(bd), rel=1e-12)
    np.testing.assert_array_equal(bs.n_unstable, bd.n_unstable)
    # one eigenvalue crosses zero at the fold: stable lower branch, one unstable above
    assert set(bs.n_unstable) == {0, 1}
    # the 6 eigenvalues nearest 0 are the 6 rightmost here (all real, negative but one)
    np.testing.assert_allclose(
        np.sort(bs.eigenvalues[-1].real), np.sort(bd.eigenvalues[-1].real[:6]), rtol=1e-8
    )


def test_automatic_choice():
    """Dense for 48 unknowns, sparse for 198 (tridiagonal Jacobian)."""
    assert bratu(50, max_steps=3).extra["linear_solver"] == "dense"
    assert bratu(200, max_steps=3).extra["linear_solver"] == "sparse"


def test_sparse_hopf_brusselator_chain():
    """A Hopf point on the sparse path: the FD Brusselator's first mode loses stability at
    B = 1 + A^2 + 2 d k_1 with omega^2 = det of that mode's 2 x 2 block (exact)."""
    m = 100
    B_h, om_h = ex.brusselator_chain_hopf(m)
    y0 = np.tile([1.0, 1.5], m)
    res = {}
    for solver in ("sparse", "dense"):
        b = continuation(
            ex.brusselator_chain,
            y0,
            1.5,
            (1.5, 2.6),
            args=(m,),
            options={"linear_solver": solver, "scale": float(np.sqrt(2 * m))},
        )
        assert b.extra["linear_solver"] == solver
        (h,) = b.points("hopf")
        # located by Newton on the Hopf system (tol 1e-10): 1e-10 relative
        assert h.mu == pytest.approx(B_h, rel=1e-10)
        assert h.data["omega"] == pytest.approx(om_h, rel=1e-9)
        res[solver] = (b, h)
    (bs, hs), (bd, hd) = res["sparse"], res["dense"]
    np.testing.assert_array_equal(bs.n_unstable, bd.n_unstable)
    assert max(bs.n_unstable) == 2
    # l1 from the sparse shift-invert eigenvectors and SuperLU solves against dense LAPACK
    assert hs.data["l1"] == pytest.approx(hd.data["l1"], rel=1e-7)
    assert hs.data["criticality"] == hd.data["criticality"] == "supercritical"


def test_lu_determinant_sign_and_border():
    """sign(det) from SuperLU's factors (row and column permutations, U's diagonal) equals
    the dense slogdet sign; the bordered CSC matrix equals the dense vstack."""
    rng = np.random.default_rng(7)
    signs = set()
    for n in (3, 8, 40):
        for _ in range(20):
            A = sp.random(n, n + 1, density=0.3, random_state=rng, format="csc")
            A = A + sp.eye(n, n + 1, format="csc") * rng.uniform(0.5, 2)
            A = sp.csc_matrix(A)
            A.sort_indices()
            row = rng.normal(size=n + 1)
            M = border(A, row)
            Md = np.vstack([A.toarray(), row])
            np.testing.assert_array_equal(M.toarray(), Md)
            s_lu = factor(M).sign()
            s_ref = np.linalg.slogdet(Md)[0]
            assert s_lu == s_ref
            assert dense_solve(Md, np.ones(n + 1))[1] == s_ref
            signs.add(s_lu)
    assert signs == {1.0, -1.0}  # both signs were exercised


def test_method_registry_and_context(monkeypatch):
    """Methods are looked up by name in METHODS and called with one RunContext."""
    seen = []

    def recording(ctx):
        seen.append(ctx)
        return METHODS["arclength"](ctx)

    monkeypatch.setitem(METHODS, "recording", recording)
    b = continuation(ex.cusp, [0.0], 0.0, (-1, 1), method="recording", args=(1.0,))
    (ctx,) = seen
    assert isinstance(ctx, RunContext)
    assert ctx.mu_range == (-1.0, 1.0) and ctx.direction == 1 and ctx.n == 1
    assert ctx.tracker.method == "recording"
    assert [p.mu for p in b.points("fold")] == pytest.approx(
        [ex.REFERENCE["cusp"]["fold_mu"]], rel=1e-12
    )
    with pytest.raises(InputError, match="method='nope'"):
        continuation(ex.cusp, [0.0], 0.0, (-1, 1), method="nope", args=(1.0,))


def test_options_one_shape():
    """A dict is converted at the entry; an unknown key is refused by its name."""
    with pytest.raises(InputError, match=r"options\.dss: unknown option"):
        continuation(ex.cusp, [0.0], 0.0, (-1, 1), args=(1.0,), options={"dss": 0.1})
    with pytest.raises(InputError, match="options.linear_solver"):
        continuation(ex.cusp, [0.0], 0.0, (-1, 1), args=(1.0,), options={"linear_solver": "lu"})
    with pytest.raises(InputError, match="options.n_eigs"):
        continuation(ex.cusp, [0.0], 0.0, (-1, 1), args=(1.0,), options={"n_eigs": 0})


K = {"k": 1.0}


def _reads_state(y, mu):
    return [y[0] - K["k"] * mu]


def test_problem_cache_follows_the_function():
    """A second continuation of the same function reuses its compiled problem, unless the
    function now computes something else (it reads mutable state): then it is rebuilt."""
    b1 = continuation(_reads_state, [0.0], 0.0, (0, 1))
    b2 = continuation(_reads_state, [0.0], 0.0, (0, 1))
    assert b2.problem is b1.problem
    np.testing.assert_allclose(b1.y[:, 0], b1.mu, atol=1e-12)  # y = k mu with k = 1
    K["k"] = 3.0
    try:
        b3 = continuation(_reads_state, [0.0], 0.0, (0, 1))
    finally:
        K["k"] = 1.0
    assert b3.problem is not b1.problem
    np.testing.assert_allclose(b3.y[:, 0], 3.0 * b3.mu, atol=1e-12)


def test_sparse_path_on_small_problems():
    """Forced onto the sparse path, the small benchmark problems give their reference points:
    ab p2=17 (two folds, two Hopf points with l1), Lorenz (branch point at rho = 1, switch,
    Hopf at rho = 470/19)."""
    R = ex.REFERENCE
    o = {"linear_solver": "sparse"}
    b = continuation(ex.ab, [0, 0], 0.0, (0, 0.25), args=(17.0, 3.0), options=o)
    assert b.extra["linear_solver"] == "sparse"
    # located by Newton on the extended systems: the 13-digit references to 1e-11
    assert sorted(p.mu for p in b.points("fold")) == pytest.approx(
        sorted(R["ab17"]["fold"]), rel=1e-11
    )
    hopf = b.points("hopf")
    assert [p.mu for p in hopf] == pytest.approx(R["ab17"]["hopf"], rel=1e-11)
    # l1 references to 9 digits
    assert [p.data["l1"] for p in hopf] == pytest.approx(R["ab17"]["hopf_l1"], rel=1e-7)
    b = continuation(ex.lorenz, [0, 0, 0], 0.5, (0, 30), options=o)
    (bp,) = b.points("branch-point")
    assert bp.mu == pytest.approx(1.0, abs=1e-12)
    b2 = switch_branch(b, bp, mu_range=(0, 30), options=o)
    assert [p.mu for p in b2.points("hopf")] == pytest.approx([470 / 19], rel=1e-12)
