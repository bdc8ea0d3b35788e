"""The continuation method of the paper (section II.B, steps 1-5 and Remark 2.4).

Step 1: at (mu_i, x_i) build the cubic parametric approximation
``z(s) = z_i + s t + s^2/2 z_2 + s^3/6 z_3`` of the curve, z = (x, mu): t is the unit null
vector of DF = [F_x F_mu] (oriented along the previous tangent), and z_2, z_3 solve the
bordered systems ``[DF; t^T] z_2 = [-D^2F(t,t); 0]`` and
``[DF; t^T] z_3 = [-3 D^2F(t,z_2) - D^3F(t,t,t); 0]`` with exact CasADi derivatives.
Step 2: solve ``mu(s) = mu_i + d dmu`` (a cubic) and take its smallest real root s > 0;
set ``mu_{i+1} = mu_i + d dmu`` and correct x by Newton at fixed mu from ``x(s)``; if there is
no such root (or the correction fails) halve dmu, down to dmu_min, then go to step 3.
Step 3: solve ``dmu/ds = 0`` for s* > 0; (a) if ``|mu(s*) - mu_i| < dmu_min`` go to step 4;
(b) else take s_hat with ``mu(s_hat) = mu_i + d dmu_min``, the eigenvalue of least magnitude
lambda_0 of F_x at z(s_hat) and its eigenvector, solve the NRS system (7)
``F = 0, F_x v = lambda_0 v, |v| = 1``, accept the point, rebuild the cubic, repeat step 3.
Step 4: solve (7) with lambda_0 = 0 from the last (x, mu, v): the fold, to full accuracy.
Step 5: reverse d; with the cubic from before the fold solve ``mu(s) = mu_i + d dmu_min``
(root beyond s*), take lambda_0, v_0 at z(s_hat), solve (7): a point on the other side of
the fold; return to step 1.

Choices where the paper is not explicit (documented in docs/continuation.md):

* orthogonality ``t^T z_k = 0`` and ``|t| = 1`` are taken in the scaled variables, so s is
  (to second order) the scaled arclength;
* the sign of s: t is oriented like the previous tangent, so "the same sign as the previous
  step" is s > 0;
* the Newton correction of step 2 starts from the cubic's ``x(s_min)`` (the paper only says
  "apply NR to f(x_{i+1}, mu_{i+1}) = 0"); a correction that fails, or lands farther than
  ``0.2 s`` from the prediction, counts like "no root" (halve dmu);
* a root s larger than ``ds_max`` is treated as "no root" (the cubic is only local);
* the increments. A ``dmu`` given by the user is the paper's Delta mu_max: the starting
  increment and the largest; after a successful step dmu doubles, up to dmu_max (the paper
  only halves), and after a fold it starts again from 2 dmu_min. Without a ``dmu``
  (``options.dmu_adapt``, default: adaptive when dmu is not given) the paper fixes no value,
  and ours is adaptive: it starts at width/50, each step first tries the cubic's reach
  ``d (mu(ds_max) - mu_i)`` when mu(s) is monotone on (0, ds_max] (the largest increment
  whose root is within ds_max: the halving's limit, found without halving), and after a
  step whose Newton correction took <= 2 iterations the increment doubles (x1.4 after 3,
  x0.7 after >= 5: arclength's rule for ds), so the steps are bounded like arclength's, by
  s <= ds_max and the corrector's effort; after a fold it starts again from width/50;
* (7) in step 3(b) and 5 starts from ``z(s_hat)`` (where lambda_0 was computed) instead of
  the paper's ``x_i, mu_i``, falling back to ``x_i, mu_i``; lambda_0 is the *real* eigenvalue
  of least magnitude of the scaled ``Fs = diag(dr) F_x diag(wc)`` (unknowns by their scales,
  rows equilibrated: eigenvalues comparable whatever the units; a complex one cannot satisfy
  (7) with real v); when Fs has no real eigenvalue there, the point is corrected by Newton at
  fixed mu(s_hat) from x(s_hat);
* every solution of (7) in steps 3(b) and 5 is guarded like a step: within 0.2 s_hat (0.5
  s_hat in step 5, where the cubic is used beyond its extremum) of z(s_hat), ahead of the
  last point along its tangent and on the side of the parameter step; otherwise the run
  stops with that reason (the paper warns that (7) can land on another branch);
* if step 5 finds no root with the cubic from before the fold, the cubic built at the fold
  itself is used;
* if in step 3 the cubic has no extremum (Remark 2.4 then fails because the Newton
  corrections, not the roots, failed), one pseudo-arclength step is taken instead;
* step 3 is repeated at most 60 times, then step 4 is tried anyway.
"""

from __future__ import annotations

import cmath
from typing import Any

import numpy as np

from ..branch import Branch, BranchStatus
from ..context import RunContext
from ..core import tangent
from ..linalg import border, dense_eigvals, dense_lu, dense_lu_solve, factor, issparse
from ..options import ContinuationOptions
from ..problem import ContinuationProblem
from ..special import locate_fold, locate_nrs, scaled_fy
from ._common import correct_fixed_mu
from .nrs import least_real_eigen, record_fold

__all__ = ["run_kwatny_chang", "cubic_approximation"]


def cubic_approximation(
    problem: ContinuationProblem,
    z: np.ndarray,
    J: np.ndarray,
    t_prev: np.ndarray,
    wz: np.ndarray,
    *,
    is_tangent: bool = False,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """Tangent t and the second and third order terms z2, z3 of the curve at z (step 1).

    ``is_tangent``: t_prev is already the unit tangent at z from this J (the point was just
    added), so it is not solved for again (the returned sign is then NaN: unused).
    """
    if is_tangent:
        t, det = t_prev, float("nan")
    else:
        t, det = tangent(J, t_prev, wz)
    M = border(J, t / wz**2)
    d2, d3 = problem.D2D3(z, t)
    r2 = np.concatenate([-d2, [0.0]])
    if issparse(M):
        F = factor(M)
        z2 = F.solve(r2)
        r3 = np.concatenate([-3.0 * problem.D2(z, t, z2) - d3, [0.0]])
        z3 = F.solve(r3)
    else:
        lu = dense_lu(M)
        z2 = dense_lu_solve(lu, r2)
        r3 = np.concatenate([-3.0 * problem.D2(z, t, z2) - d3, [0.0]])
        z3 = dense_lu_solve(lu, r3)
    return t, z2, z3, det


class _Cubic:
    def __init__(self, z: np.ndarray, t: np.ndarray, z2: np.ndarray, z3: np.ndarray, n: int):
        self.z, self.t, self.z2, self.z3, self.n = z, t, z2, z3, n
        # mu(s) - mu_i = a1 s + a2 s^2 + a3 s^3
        self.a1, self.a2, self.a3 = t[n], z2[n] / 2.0, z3[n] / 6.0

    def at(self, s: float) -> np.ndarray:
        return self.z + s * self.t + (s * s / 2.0) * self.z2 + (s**3 / 6.0) * self.z3

    def dmu(self, s: float) -> float:
        return float(self.a1 * s + self.a2 * s * s + self.a3 * s**3)

    def roots(self, target: float, s_above: float = 0.0) -> list[float]:
        """Real roots s > s_above of mu(s) - mu_i = target, ascending."""
        return _real_positive(_roots([self.a3, self.a2, self.a1, -target]), s_above)

    def extrema(self) -> list[float]:
        """Real roots s > 0 of dmu/ds = 0, ascending."""
        return _real_positive(_roots([3 * self.a3, 2 * self.a2, self.a1]), 0.0)


def _roots(c: list[float]) -> list[complex]:
    """Roots of the polynomial with coefficients c (highest first), like ``np.roots`` for
    degree <= 3 without its overhead: leading exact zeros dropped, a linear or quadratic in
    closed form, a cubic by the eigenvalues of its companion matrix (LAPACK dgeev)."""
    i = 0
    while i < len(c) and c[i] == 0.0:
        i += 1
    c = [float(v) for v in c[i:]]
    if len(c) <= 1:
        return []
    if len(c) == 2:
        return [complex(-c[1] / c[0])]
    if len(c) == 3:
        a, b, cc = c
        d = cmath.sqrt(complex(b * b - 4 * a * cc))
        q = -0.5 * (b + (d if b >= 0 else -d))  # no cancellation
        if q == 0:
            return [0j, 0j]
        return [q / a, cc / q]
    c0 = c[0]
    comp = np.array([[-v / c0 for v in c[1:]], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    return dense_eigvals(comp).tolist()


def _real_positive(r: list[complex], s_above: float) -> list[float]:
    lim = s_above * (1 + 1e-12) + 1e-300
    return sorted(x.real for x in r if abs(x.imag) <= 1e-10 * max(1.0, abs(x)) and x.real > lim)


def _reach(cub: _Cubic, d: int, ds_max: float) -> float | None:
    """The parameter increment ``d (mu(ds_max) - mu_i)`` of the cubic at s = ds_max, when
    mu(s) moves monotonically in the direction d on (0, ds_max] (else None): the largest
    increment whose root s is within ds_max."""
    if any(s <= ds_max for s in cub.extrema()):
        return None
    r = d * cub.dmu(ds_max)
    return r if r > 0 else None


def _arclength_step(
    problem: ContinuationProblem, cub: _Cubic, wz: np.ndarray, opts: ContinuationOptions
) -> np.ndarray | None:
    """One pseudo-arclength step from the cubic's base point (safeguard)."""
    from ..newton import newton

    ds = float(opts.ds)
    tw = cub.t / wz**2
    while ds >= opts.ds_min:
        Zp = cub.at(ds)

        def aug(X: np.ndarray, Zp: np.ndarray = Zp) -> tuple[np.ndarray, np.ndarray]:
            g, dg = problem.FJ(X)
            return np.concatenate([g, [tw @ (X - Zp)]]), border(dg, tw)

        res = newton(
            aug,
            Zp,
            scale=wz,
            tol=opts.tol,
            ftol=opts.ftol,
            maxiter=opts.max_newton_iter,
            max_step=10 * ds,
        )
        if res.converged:
            return res.x
        ds /= 2
    return None


def run_kwatny_chang(ctx: RunContext) -> Branch:
    """Steps 1-5 of the paper."""
    problem, tracker, opts, wz = ctx.problem, ctx.tracker, ctx.options, ctx.wz
    z0, t0, J0, direction = ctx.z0, ctx.t0, ctx.J0, ctx.direction
    n = problem.n
    lo, hi = ctx.mu_range
    dmu_max = float(opts.dmu)
    dmu_min = float(opts.dmu_min)
    # adaptive (the default when dmu is not given): dmu is the starting increment and grows
    # after easy steps, bounded only by the cubic's reach at s = ds_max; else the paper's
    # Delta mu_max, never exceeded
    adapt = bool(opts.dmu_adapt)
    d = 1 if direction >= 0 else -1
    z, J = z0.copy(), J0
    t_prev = t0.copy() if t0[n] * d >= 0 else -t0
    dmu = dmu_max
    npts = 0

    def add(
        zn: np.ndarray, t_ref: np.ndarray, ds: float, nit: int, Jn: Any = None
    ) -> tuple[np.ndarray, np.ndarray]:
        # Jn: the Jacobian of the corrector's last iterate (within tol of zn), when known
        if Jn is None:
            _, Jn = problem.FJ(zn)
        tn, det = tangent(Jn, t_ref, wz)
        tracker.add(zn, Jn, tn, det, ds, nit)
        return Jn, tn

    def nrs_point(
        cub: _Cubic,
        target: float,
        s_above: float,
        z_from: np.ndarray,
        t_ref: np.ndarray,
        max_dev: float,
    ) -> tuple[np.ndarray, np.ndarray] | str:
        """Steps 3(b) and 5: eq. (7) at z(s_hat), guarded; (z, v) or why it was refused.

        lambda_0 and v_0 are the real eigenvalue of least magnitude of the scaled F_y
        (:func:`scaled_fy`) at z(s_hat) and its eigenvector. The solution must lie within
        ``max_dev * s_hat`` (scaled) of z(s_hat), ahead of ``z_from`` along ``t_ref`` and on
        the side ``sign(target)`` of its parameter: otherwise (7) has landed on another
        branch, the paper's own warning.
        """
        roots = cub.roots(target, s_above)
        if not roots:
            return f"no root of mu(s) = mu_i {target:+.3g} beyond s={s_above:.3g}"
        s_hat = roots[0]
        zh = cub.at(s_hat)
        _, Jh = problem.FJ(zh)
        Fs, dr, wc = scaled_fy(Jh, wz, n)
        le = least_real_eigen(Fs)
        if le is None:
            # no real eigenvalue: (7) has no real solution; correct at fixed mu instead
            res = correct_fixed_mu(problem, zh, wz, opts.tol, opts.ftol, opts.max_newton_iter)
            sol = (res.x, np.zeros(n)) if res.converged else None
        else:
            lam0, v0 = le
            sol = locate_nrs(problem, zh, v0, lam0, wz, opts, dr, wc)
            if sol is None:
                sol = locate_nrs(problem, cub.z, v0, lam0, wz, opts, dr, wc)
        if sol is None:
            return f"eq. (7) did not converge at mu={zh[n]:.10g}"
        zn, v = sol
        dev = float(np.max(np.abs((zn - zh) / wz)))
        if dev > max_dev * s_hat + 10 * opts.tol:
            return (
                f"eq. (7) converged {dev:.3g} (scaled) from the cubic's prediction at "
                f"mu={zh[n]:.10g}, more than {max_dev:g} s_hat = {max_dev * s_hat:.3g}: another "
                "branch"
            )
        if float((t_ref / wz**2) @ (zn - z_from)) <= 0 or (zn[n] - z_from[n]) * target <= 0:
            return f"eq. (7) landed behind the last point or on the wrong side (mu={zn[n]:.10g})"
        return zn, v

    while npts < int(opts.max_steps):
        if tracker.stop_requested:
            return tracker.stop()
        # Step 1
        if not (lo - 1e-12 * max(1, abs(lo)) <= z[n] <= hi + 1e-12 * max(1, abs(hi))):
            return tracker.result(
                f"parameter left mu_range (mu={z[n]:.10g})", BranchStatus.REACHED_END
            )
        end = hi if d > 0 else lo
        if abs(end - z[n]) <= 1e-12 * max(1.0, abs(end)):
            return tracker.result(f"reached mu_range end (mu={end:.10g})", BranchStatus.REACHED_END)
        try:
            t, z2, z3, _ = cubic_approximation(problem, z, J, t_prev, wz, is_tangent=True)
        except np.linalg.LinAlgError:
            return tracker.result(
                f"singular bordered Jacobian at mu={z[n]:.10g} (step 1)",
                BranchStatus.NUMERICAL_FAILURE,
            )
        if not (np.all(np.isfinite(z2)) and np.all(np.isfinite(z3))):
            return tracker.result(
                f"NaN in the cubic approximation at mu={z[n]:.10g}", BranchStatus.NUMERICAL_FAILURE
            )
        cub = _Cubic(z, t, z2, z3, n)
        # Step 2
        accepted = False
        reach = _reach(cub, d, opts.ds_max) if adapt else None
        if reach is not None and reach < dmu:
            dmu = max(reach, dmu_min)
        while dmu >= dmu_min:
            step = min(dmu, abs(end - z[n]))
            # the reach's root is s = ds_max (mu(s) is monotone on (0, ds_max])
            roots = [float(opts.ds_max)] if step == reach else cub.roots(d * step)
            if roots and roots[0] <= opts.ds_max * (1 + 1e-9):
                s = roots[0]
                guess = cub.at(s)
                guess[n] = z[n] + d * step
                res = correct_fixed_mu(
                    problem, guess, wz, opts.tol, opts.ftol, opts.max_newton_iter
                )
                if res.converged:
                    dev = float(np.max(np.abs((res.x - guess) / wz)))
                    if dev <= 0.2 * s + 10 * opts.tol:
                        J, t_prev = add(res.x, t, s, res.nit, res.jac)
                        z = res.x
                        npts += 1
                        accepted = True
                        if not adapt:
                            dmu = min(2 * dmu, dmu_max)
                        elif res.nit <= 2:
                            dmu = 2 * step
                        elif res.nit == 3:
                            dmu = 1.4 * step
                        elif res.nit >= 5:
                            dmu = max(0.7 * step, dmu_min)
                        else:
                            dmu = step
                        break
            dmu /= 2
        if accepted:
            continue
        # Step 3
        for _rep in range(60):
            ext = cub.extrema()
            if not ext:
                break
            s_star = ext[0]
            if abs(cub.dmu(s_star)) < dmu_min:
                break
            sol = nrs_point(cub, d * dmu_min, 0.0, z, cub.t, 0.2)
            if isinstance(sol, str):
                return tracker.result(
                    f"kwatny-chang step 3(b) near mu={z[n]:.10g}: {sol}",
                    BranchStatus.METHOD_FAILED,
                )
            zn, _v = sol
            J, t_prev = add(zn, cub.t, float(np.linalg.norm((zn - z) / wz)), 0)
            z = zn
            npts += 1
            try:
                t, z2, z3, _ = cubic_approximation(problem, z, J, t_prev, wz, is_tangent=True)
            except np.linalg.LinAlgError:
                return tracker.result(
                    f"singular bordered Jacobian at mu={z[n]:.10g} (step 3)",
                    BranchStatus.NUMERICAL_FAILURE,
                )
            cub = _Cubic(z, t, z2, z3, n)
        ext = cub.extrema()
        if not ext:
            # safeguard (not in the paper): the local cubic has no extremum although no
            # parameter step succeeded; take one pseudo-arclength step and go on
            zn = _arclength_step(problem, cub, wz, opts)
            if zn is None:
                return tracker.result(
                    f"kwatny-chang: no root of mu(s) = mu_i + dmu and no extremum of mu(s) "
                    f"at mu={z[n]:.10g} (Newton failed with dmu < dmu_min={dmu_min:g})",
                    BranchStatus.METHOD_FAILED,
                )
            J, t_prev = add(zn, cub.t, float(np.linalg.norm((zn - z) / wz)), 0)
            z = zn
            npts += 1
            d = 1 if t_prev[n] > 0 else -1
            dmu = 2 * dmu_min
            continue
        # Step 4: fold by (7) with lambda_0 = 0 from the last (x, mu, v)
        s_star = ext[0]
        zs = cub.at(s_star)
        v_guess = cub.t[:n] + s_star * cub.z2[:n] + 0.5 * s_star**2 * cub.z3[:n]
        fold = None
        _, Js = problem.FJ(zs)
        _, dr, wc = scaled_fy(Js, wz, n)
        sol = locate_nrs(problem, zs, v_guess / wc, 0.0, wz, opts, dr, wc)
        if sol is not None:
            zf, vf = sol
            if float(np.max(np.abs((zf - zs) / wz))) <= max(10 * s_star, 1e-6):
                fold = (zf, wc * vf)
        if fold is None:
            sp = locate_fold(problem, zs, v_guess, wz, opts)
            if sp is not None:
                fold = (np.concatenate([sp.y, [sp.mu]]), sp.data["q"])
        if fold is None:
            return tracker.result(
                f"kwatny-chang: fold location (eq. 7 with lambda_0 = 0) did not converge near "
                f"mu={z[n]:.10g}",
                BranchStatus.METHOD_FAILED,
            )
        zf, vf = fold
        _, Jf = problem.FJ(zf)
        tf, detf = tangent(Jf, cub.t, wz)
        tracker.add(zf, Jf, tf, detf, float(np.linalg.norm((zf - z) / wz)), 0)
        record_fold(problem, tracker, zf, vf, Jf, located_by="kwatny-chang step 4")
        npts += 1
        # Step 5: reverse and jump to the other side with the cubic from before the fold
        d = -d
        sol = nrs_point(cub, d * dmu_min, s_star, zf, tf, 0.5)
        if isinstance(sol, str):
            # the same construction with the cubic built at the fold itself
            first = sol
            try:
                tq, q2, q3, _ = cubic_approximation(problem, zf, Jf, cub.t, wz)
            except np.linalg.LinAlgError:
                sol = "singular bordered system at the fold"
            else:
                cf = _Cubic(zf, tq, q2, q3, n)
                sol = nrs_point(cf, d * dmu_min, 0.0, zf, tf, 0.2)
            if isinstance(sol, str):
                return tracker.result(
                    f"kwatny-chang step 5: could not continue past the fold at mu={zf[n]:.10g} "
                    f"(cubic before the fold: {first}; cubic at the fold: {sol})",
                    BranchStatus.METHOD_FAILED,
                )
        zn, _v = sol
        J, t_prev = add(zn, tf, float(np.linalg.norm((zn - zf) / wz)), 0)
        z = zn
        npts += 1
        # past the fold: the starting increment again (adaptive), else 2 dmu_min doubling
        # back up to dmu_max
        dmu = dmu_max if adapt else 2 * dmu_min
    return tracker.result(f"max_steps reached ({opts.max_steps})", BranchStatus.MAX_STEPS)
