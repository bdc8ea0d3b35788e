"""Shared machinery of the one-parameter methods: start, tangents, point bookkeeping, and the
detection and location of special points between consecutive points."""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from scipy.sparse import diags

from ..errors import InputError
from ..stability import STABILITY_TOL, count_unstable
from .branch import Branch, BranchStatus, SpecialPoint
from .linalg import (
    all_finite,
    border,
    dense_eigvals,
    dense_solve,
    eig_near,
    eigs_near_zero,
    factor,
    issparse,
    null_vector,
    spectral_radius_bound,
)
from .newton import newton
from .options import ContinuationOptions
from .problem import ContinuationProblem
from .special import locate_bp, locate_fold, locate_hopf, locate_on_curve

__all__ = ["Tracker", "tangent", "null_tangent", "rank_deficient", "start_point", "make_weights"]


def make_weights(
    problem: ContinuationProblem, z0: np.ndarray, opts: ContinuationOptions
) -> np.ndarray:
    """Scales of z = (y, p): y scale from options (auto: max(|y0|, 1)), p scale / theta."""
    n = problem.n
    if isinstance(opts.scale, str) or opts.scale is None:
        sy = np.maximum(np.abs(z0[:n]), 1.0)
    else:
        try:
            sy = np.broadcast_to(np.asarray(opts.scale, dtype=float), (n,)).copy()
        except (TypeError, ValueError):
            from ..errors import InputError

            raise InputError(f"options.scale={opts.scale!r}: expected 'auto', one positive "
                             f"scale or {n} (one per unknown)") from None  # fmt: skip
        if np.any(~np.isfinite(sy)) or np.any(sy <= 0):
            from ..errors import InputError

            raise InputError(f"options.scale={opts.scale!r}: expected positive scales")
    mus = opts.mu_scale
    ps = np.maximum(np.abs(z0[n:]), 1.0) if mus is None else np.full(problem.m, float(mus))
    return np.concatenate([sy, ps / opts.theta])


def tangent(J: Any, t_prev: np.ndarray, wz: np.ndarray) -> tuple[np.ndarray, float]:
    """Tangent of the curve, oriented like t_prev; returns (t, sign of the bordered det).

    ``[J; (t_prev/wz^2)^T] t = e_last``; dense: LAPACK solve and slogdet; sparse: one
    SuperLU factorization gives both the solve and the sign of the determinant.
    """
    M = border(J, t_prev / wz**2)
    rhs = np.zeros(M.shape[0])
    rhs[-1] = 1.0
    if issparse(M):
        F = factor(M)
        t = F.solve(rhs)
        sign = F.sign()
    else:
        t, sign = dense_solve(M, rhs)
    t = t / np.linalg.norm(t / wz)
    return t, float(sign)


def null_tangent(J: Any, wz: np.ndarray) -> np.ndarray:
    """Null vector of J (scaled SVD; sparse: a bordered solve), unit in the scaled norm."""
    return null_vector(J, wz)


def rank_deficient(J: Any, wz: np.ndarray, rtol: float = 1e-12) -> bool:
    """Whether [F_y F_mu] is (numerically) rank deficient.

    Dense: smallest singular value of ``J diag(wz)`` below ``rtol`` times the largest.
    Sparse: the bordered matrix ``[J; r^T]`` (r a fixed pseudo-random row) is exactly singular
    for SuperLU or its pivot ratio min |U_ii| / max |U_ii| is below ``rtol`` (a cheaper and
    rougher test than the singular values).
    """
    if not issparse(J):
        sv = np.linalg.svd(J * wz[None, :], compute_uv=False)
        return bool(not np.all(np.isfinite(sv)) or sv[-1] <= rtol * max(sv[0], 1e-300))
    if not all_finite(J):
        return True
    rng = np.random.default_rng(2024)
    r = rng.uniform(0.5, 1.5, J.shape[1]) / wz
    try:
        F = factor(border(J @ diags(wz), r * wz))
    except np.linalg.LinAlgError:
        return True
    return F.pivot_ratio() <= rtol


def start_point(
    problem: ContinuationProblem,
    y0: np.ndarray,
    mu0: float,
    opts: ContinuationOptions,
) -> tuple[np.ndarray | None, str, int]:
    """Correct (y0, mu0) onto the curve: Newton at fixed mu, else minimum-norm Gauss-Newton.

    Returns (z or None, message, iterations).
    """
    n = problem.n
    z = np.concatenate([np.asarray(y0, dtype=float), [float(mu0)], problem_extra(problem)])
    wz = make_weights(problem, z, opts)

    def fixed(y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        zz = z.copy()
        zz[:n] = y
        f, J = problem.FJ(zz)
        return f, J[:, :n]

    res = newton(
        fixed,
        z[:n],
        scale=wz[:n],
        tol=opts.tol,
        ftol=opts.ftol,
        maxiter=opts.max_newton_iter_locate,
    )
    if res.converged:
        z[:n] = res.x
        return z, "converged", res.nit
    if res.message == "NaN in F":
        return None, f"NaN in F at start (mu={mu0:.10g})", res.nit
    first = res.message

    # singular or non-converging: minimum-norm Newton with y and mu free (lands on the curve
    # near the start even at a fold)
    def free(zz: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        full = z.copy()
        full[: n + 1] = zz
        f, J = problem.FJ(full)
        return f, J[:, : n + 1]

    z_start = z.copy()
    z_start[:n] = y0
    res2 = newton(
        free,
        z_start[: n + 1],
        scale=wz[: n + 1],
        tol=opts.tol,
        ftol=opts.ftol,
        maxiter=opts.max_newton_iter_locate,
    )
    if res2.converged:
        z[: n + 1] = res2.x
        _, J = problem.FJ(z)
        if not rank_deficient(J[:, : n + 1], wz[: n + 1], 1e-10):
            return z, f"converged (mu moved: fixed-mu Newton {first})", res.nit + res2.nit
        return (
            None,
            (
                f"singular start: Jacobian [F_y F_mu] rank deficient at mu={z[n]:.10g} "
                f"(fixed-mu Newton: {first})"
            ),
            res.nit + res2.nit,
        )
    if first == "singular Jacobian":
        return None, f"singular start: dF/dy singular at mu={mu0:.10g}", res.nit + res2.nit
    return None, f"start Newton failed to converge at mu={mu0:.10g} ({first})", res.nit + res2.nit


def problem_extra(problem: ContinuationProblem) -> np.ndarray:
    """Default values of the extra free parameters (two-parameter problems)."""
    if problem.m == 1:
        return np.zeros(0)
    return np.array([float(problem.args[problem.mu2_index])])


def hopf_test_sign(w: np.ndarray, tiny: float = 1e-10) -> int:
    """Sign (+1/-1, 0 if undefined) of the bialternate-product test function.

    psi = prod_{i<j} (lambda_i + lambda_j) vanishes at Hopf points (lambda + conj(lambda) = 0)
    and at neutral saddles (real lambda_i + lambda_j = 0); its sign is the product of the
    signs of the real factors only (complex factors come in conjugate pairs), so it is
    computed without overflow for any size.  Because it also changes sign at neutral saddles,
    the continuation does not use it to detect Hopf points (it compares the counts of
    unstable and of unstable complex eigenvalues, :func:`upsetlab.stability.count_unstable`);
    it is kept for callers that want the classical test function.
    """
    if w.size == 0 or not np.all(np.isfinite(w)):
        return 0
    isreal = np.abs(w.imag) <= tiny * np.maximum(1.0, np.abs(w))
    r = w.real[isreal]
    c = w[~isreal]
    c = c[c.imag > 0]
    neg = int(np.sum(c.real < 0))
    if r.size >= 2:
        S = r[:, None] + r[None, :]
        iu = np.triu_indices(r.size, 1)
        neg += int(np.sum(S[iu] < 0))
    return -1 if neg % 2 else 1


_NO_EVENTS = np.zeros(0)


def _crossing_pairs(wa: np.ndarray, wb: np.ndarray) -> list[tuple[complex, complex]]:
    """Complex pairs (upper eigenvalues) at one end of a step matched to the pair of nearest
    frequency at the other end, where the real part changes sign: the candidate Hopf
    crossings, nearest the axis first."""
    ua = wa[wa.imag > 1e-10 * np.maximum(1.0, np.abs(wa))]
    ub = wb[wb.imag > 1e-10 * np.maximum(1.0, np.abs(wb))]
    out = []
    if ua.size and ub.size:
        for a in ua:
            b = ub[int(np.argmin(np.abs(ub.imag - a.imag)))]
            if a.real * b.real < 0:
                out.append((complex(a), complex(b)))
    out.sort(key=lambda ab: min(abs(ab[0].real), abs(ab[1].real)))
    return out


class Tracker:
    """Collects the points of a one-parameter branch and locates special points on the way."""

    def __init__(
        self,
        problem: ContinuationProblem,
        opts: ContinuationOptions,
        wz: np.ndarray,
        method: str,
        *,
        detect_folds: bool | None = None,
    ) -> None:
        self.problem = problem
        self.opts = opts
        self.wz = wz
        self.method = method
        self.detect_folds = opts.detect_folds if detect_folds is None else detect_folds
        self.events = opts.event_list()
        self.Z: list[np.ndarray] = []
        self.T: list[np.ndarray] = []
        self.eig: list[np.ndarray] = []
        self.nunst: list[int] = []
        self.ncplx: list[int] = []
        self.det: list[float] = []
        self.ev: list[np.ndarray] = []
        self.ds: list[float] = []
        self.nit: list[int] = []
        self.special: list[SpecialPoint] = []
        self.t0 = time.perf_counter()
        self.counts0 = dict(problem.counts())
        self.stop_requested: str | None = None
        self.stop_status: int = BranchStatus.STOPPED_AT_POINT
        # sparse stability: eigenvalues computed, ARPACK start vector, threshold scaling
        self.n_eigs = max(1, min(int(opts.n_eigs), problem.ns))
        self._v0: np.ndarray | None = None
        self._tol = STABILITY_TOL
        self.eig_incomplete = False
        self._z0s: tuple[np.ndarray, np.ndarray] | None = None

    # ------------------------------------------------------------------
    def _eigs(self, z: np.ndarray, J: Any) -> np.ndarray:
        """Eigenvalues of the stability matrix at z, by decreasing real part.

        Dense: all of them. Sparse: the ``options.n_eigs`` nearest the origin (ARPACK
        shift-invert, warm-started from the previous point), and ``self._tol`` set so that
        the unstable threshold is ``STABILITY_TOL max(1, rho)`` with rho bounded by the
        matrix norm (the computed eigenvalues do not give the spectral radius).
        """
        self._tol = STABILITY_TOL
        if not (self.opts.compute_stability or self.opts.detect_hopf):
            return np.zeros(0, dtype=complex)
        A = self.problem.A(z, J)
        if issparse(A):
            k = self.n_eigs
            if not all_finite(A):
                return np.full(k, np.nan, dtype=complex)
            w, V = eigs_near_zero(A, k, v0=self._v0)
            self._v0 = np.real(V[:, -1]) + np.real(V[:, 0])
            rho_w = float(np.max(np.abs(w))) if w.size else 0.0
            rho = max(spectral_radius_bound(A), rho_w)
            self._tol = STABILITY_TOL * max(1.0, rho) / max(1.0, rho_w)
            if w.size and w[np.argmax(np.abs(w))].real > self._tol * max(1.0, rho_w):
                # the farthest computed eigenvalue is unstable: more may lie beyond it
                self.eig_incomplete = True
            return w
        if not np.all(np.isfinite(A)):
            return np.full(self.problem.ns, np.nan, dtype=complex)
        w = dense_eigvals(A)
        return w[np.argsort(-w.real, kind="stable")]

    def _event_values(self, z: np.ndarray) -> np.ndarray:
        n = self.problem.n
        out = np.empty(len(self.events))
        for i, (name, g) in enumerate(self.events):
            try:
                with np.errstate(all="ignore"):
                    out[i] = float(g(z[:n], z[n]))
            except Exception as exc:
                raise InputError(
                    f"options.events[{name!r}] raised {type(exc).__name__} at mu={z[n]:.10g}: {exc}"
                ) from exc
        return out

    def add(
        self, z: np.ndarray, J: np.ndarray, t: np.ndarray, det: float, ds: float, nit: int
    ) -> None:
        """Append a point and locate the special points between it and the previous one."""
        if self.Z:  # the start was checked (and possibly rebuilt) by continuation()
            self.problem.check_point(z)
        w = self._eigs(z, J)
        nunst, ncplx = count_unstable(w, self._tol) if w.size else (0, 0)
        self.Z.append(z.copy())
        self.T.append(t.copy())
        self.eig.append(w)
        self.nunst.append(nunst)
        self.ncplx.append(ncplx)
        self.det.append(det)
        self.ev.append(self._event_values(z) if self.events else _NO_EVENTS)
        self.ds.append(ds)
        self.nit.append(nit)
        if len(self.Z) >= 2:
            self._detect(len(self.Z) - 2)
        if self.opts.stop_check is not None and self.stop_requested is None:
            n = self.problem.n
            reason = self.opts.stop_check(z[:n].copy(), float(z[n]), t.copy())
            if reason:
                self.stop_requested = str(reason)
        if len(self.Z) > 10 and self.stop_requested is None:
            # closed branch: the last step passes (almost) through the start point
            if self._z0s is None or self._z0s[0] is not self.Z[0]:
                self._z0s = (self.Z[0], self.Z[0] / self.wz)
            z0, za = self._z0s[1], self.Z[-2] / self.wz
            zb = z / self.wz
            seg = zb - za
            L2 = float(seg @ seg)
            if L2 > 0:
                tt = float(np.clip((z0 - za) @ seg / L2, 0.0, 1.0))
                dist = float(np.linalg.norm(za + tt * seg - z0))
                if dist < 0.05 * np.sqrt(L2) + 1e-9 and tt > 0:
                    self.stop_requested = (
                        f"closed branch: returned to the start point after {len(self.Z)} points"
                    )
                    self.stop_status = BranchStatus.CLOSED

    def add_special(self, sp: SpecialPoint) -> None:
        """Record a special point unless the same kind was already found at the same place.

        A branch that keeps producing distinct folds or branch points at (nearly) the same
        place (three among the last six within 1e-4, scaled) is not making progress: the run
        stops. Whether F is smooth there is then tested (:meth:`smoothness_mismatch`), so the
        reason says either that F is not smooth (a table breakpoint, a clamp) or that the
        method failed on a smooth F.
        """
        n = self.problem.n
        wzn = self.wz[: n + 1]

        def dist(q: SpecialPoint) -> float:
            return float(np.max(np.abs(np.concatenate([q.y - sp.y, [q.mu - sp.mu]]) / wzn)))

        for q in self.special:
            if q.kind == sp.kind and (
                sp.kind != "event" or q.data.get("name") == sp.data.get("name")
            ):
                if dist(q) < 1e-7:
                    return
            if {q.kind, sp.kind} == {"fold", "branch-point"} and dist(q) < 1e-6:
                if not (sp.kind == "branch-point" and not q.converged):
                    return
        if sp.kind in ("fold", "branch-point") and self.stop_requested is None:
            recent = [q for q in self.special[-6:] if q.kind in ("fold", "branch-point")]
            if sum(dist(q) < 1e-4 for q in recent) >= 2:
                mis = self.smoothness_mismatch(np.concatenate([sp.y, [sp.mu]]))
                if mis > 0.1:
                    self.stop_requested = (
                        f"repeated {sp.kind} detections at mu={sp.mu:.10g}: F is not smooth "
                        f"there (its Jacobian jumps: second-derivative mismatch {mis:.2g}; e.g. "
                        "a table breakpoint); a smooth model is needed to continue through it"
                    )
                    self.stop_status = BranchStatus.NOT_SMOOTH
                else:
                    self.stop_requested = (
                        f"repeated {sp.kind} detections at mu={sp.mu:.10g}: the method makes no "
                        f"progress past this point (F is smooth there: second-derivative "
                        f"mismatch {mis:.1e})"
                    )
                    self.stop_status = BranchStatus.METHOD_FAILED
        self.special.append(sp)
        named = sp.kind == "event" and f"event:{sp.data.get('name')}" in self.opts.stop_at
        if sp.kind in self.opts.stop_at or named:
            self.stop_requested = f"stopped at {sp.kind} (mu={sp.mu:.12g})"
            self.stop_status = BranchStatus.STOPPED_AT_POINT

    def smoothness_mismatch(self, z: np.ndarray) -> float:
        """Largest relative mismatch of ``(J(z + h t) - J(z - h t)) t`` against its smooth
        value ``2 h D2F(z)[t, t]`` for h = 1e-2, 1e-3, 1e-4 (scaled), t the last tangent.

        Of order h^2 for a smooth F; of order one when the Jacobian jumps within h of z.
        """
        p = self.problem
        t = self.T[-1] if self.T else np.ones(p.nz) * self.wz
        worst = 0.0
        for h in (1e-2, 1e-3, 1e-4):
            _, Jp = p.FJ(z + h * t)
            _, Jm = p.FJ(z - h * t)
            lhs = (Jp - Jm) @ t
            rhs = 2 * h * p.D2(z, t, t)
            scale = float(np.max(np.abs(lhs)) + np.max(np.abs(rhs)))
            scale += 1e-8 * h * float(np.max(np.abs(Jp @ t)) + 1e-300)
            if not np.all(np.isfinite(lhs)) or not np.all(np.isfinite(rhs)):
                continue
            worst = max(worst, float(np.max(np.abs(lhs - rhs))) / scale)
        return worst

    def _between(self, i: int, z: np.ndarray) -> bool:
        za, zb = self.Z[i], self.Z[i + 1]
        ta = self.T[i] / self.wz**2
        den = float(ta @ (zb - za))
        if den == 0:
            return False
        frac = float(ta @ (z - za)) / den
        return -0.25 <= frac <= 1.25

    def _detect(self, i: int) -> None:
        p = self.problem
        n = p.n
        za, zb = self.Z[i], self.Z[i + 1]
        ta, tb = self.T[i], self.T[i + 1]
        opts = self.opts
        found: list[SpecialPoint] = []
        # folds: the mu component of the tangent changes sign
        if self.detect_folds and ta[n] * tb[n] < 0:
            fr = ta[n] / (ta[n] - tb[n])
            z0 = za + fr * (zb - za)
            v0 = ta[:n] if abs(ta[n]) < abs(tb[n]) else tb[:n]
            sp = locate_fold(p, z0, v0, self.wz, opts, i)
            if sp is None or not self._between(i, np.concatenate([sp.y, [sp.mu]])):
                sp = SpecialPoint(
                    "fold",
                    float(z0[n]),
                    z0[:n].copy(),
                    i,
                    None,
                    False,
                    {"message": "fold bracketed but its Newton solve did not converge"},
                )
            found.append(sp)
        # branch points: sign change of the bordered determinant
        if opts.detect_bp and self.det[i] * self.det[i + 1] < 0:
            z0 = 0.5 * (za + zb)
            sp = locate_bp(p, z0, self.wz, opts, ta, i)
            if sp is None or not self._between(i, np.concatenate([sp.y, [sp.mu]])):
                sp = SpecialPoint(
                    "branch-point",
                    float(z0[n]),
                    z0[:n].copy(),
                    i,
                    None,
                    False,
                    {"message": "branch point bracketed but its Newton solve did not converge"},
                )
            found.append(sp)
        # Hopf (as BifurcationKit): from the counts of unstable and of unstable complex
        # eigenvalues. A Hopf crossing changes both by two; a real crossing changes the first
        # by one, a collision of two real eigenvalues only the second, a neutral saddle
        # neither. A step is a Hopf bracket when both change, or when the unstable count
        # changes by two or more (a Hopf point and a collision in one step); the point is
        # then located and checked, or reported as a "stability-change" it could not locate
        nua, nca, nub, ncb = self.nunst[i], self.ncplx[i], self.nunst[i + 1], self.ncplx[i + 1]
        if opts.detect_hopf and min(nua, nub) >= 0:
            dnu, dnc = nub - nua, ncb - nca
            if (dnu != 0 and dnc != 0) or abs(dnu) >= 2:
                found.append(self._hopf(i, za, zb, self.eig[i], self.eig[i + 1]))
        # events
        for k, (name, _g) in enumerate(self.events):
            ga, gb = self.ev[i][k], self.ev[i + 1][k]
            if np.isfinite(ga) and np.isfinite(gb) and ga * gb < 0:
                g = self.events[k][1]

                def test(Z: np.ndarray, dg: np.ndarray, g: Any = g) -> float:
                    return float(g(Z[:n], Z[n]))

                Zs, ok = locate_on_curve(p.FJ, za, ta, zb, ga, gb, test, self.wz, opts)
                found.append(
                    SpecialPoint(
                        "event",
                        float(Zs[n]),
                        Zs[:n].copy(),
                        i,
                        None,
                        ok,
                        {"name": name, "value": test(Zs, None)},
                    )
                )
        if not found:
            return
        # order by position along the step
        tw = ta / self.wz**2
        found.sort(key=lambda s: float(tw @ (np.concatenate([s.y, [s.mu]]) - za)))
        for sp in found:
            if "eigenvalues" not in sp.data:
                z = np.concatenate([sp.y, [sp.mu]])
                _, J = p.FJ(z)
                sp.data["eigenvalues"] = self._eigs(z, J)
            self.add_special(sp)

    def _on_curve_crossing(
        self, i: int, za: np.ndarray, zb: np.ndarray, wka: complex, wkb: complex
    ) -> np.ndarray | None:
        """The point on the curve between points i and i+1 where the complex pair that goes
        from ``wka`` to ``wkb`` (real parts of opposite signs) has a zero real part: the
        Illinois root of that real part along the curve (each trial point corrected onto
        it), the pair followed by its frequency. None if not found."""
        p = self.problem
        if not (wka.real * wkb.real < 0):
            return None

        def test(Z: np.ndarray, dg: np.ndarray) -> float:
            A = p.A(Z, dg)
            s = float(np.clip((self.T[i] / self.wz**2) @ (Z - za), 0.0, None))
            full = float((self.T[i] / self.wz**2) @ (zb - za)) or 1.0
            om = abs(wka.imag) + min(s / full, 1.0) * (abs(wkb.imag) - abs(wka.imag))
            if issparse(A):
                lam, _ = eig_near(A, 1j * om)
            else:
                w = np.linalg.eigvals(A)
                w = w[w.imag > 0]
                if w.size == 0:
                    return float("nan")
                lam = w[int(np.argmin(np.abs(w - 1j * om)))]
            return float(lam.real)

        Z, ok = locate_on_curve(
            self.problem.FJ, za, self.T[i], zb, wka.real, wkb.real, test, self.wz, self.opts
        )
        return Z if ok else None

    def _hopf(
        self,
        i: int,
        za: np.ndarray,
        zb: np.ndarray,
        wa: np.ndarray,
        wb: np.ndarray,
    ) -> SpecialPoint:
        """Locate the Hopf point bracketed by points i and i+1, or report the bracket.

        Newton on the Hopf system starts from the complex pair nearest the imaginary axis,
        first at the interpolated crossing, then at each end. A located point must have
        converged with omega > 0 inside the step; otherwise the bracket is reported as kind
        ``"stability-change"`` (converged False, the eigenvalue counts either side in data):
        never as a Hopf point.
        """
        p = self.problem
        n = p.n

        def closest(w: np.ndarray) -> int:
            cand = np.where(w.imag > 1e-10 * np.maximum(1.0, np.abs(w)))[0]
            if cand.size == 0:
                return -1
            return int(cand[np.argmin(np.abs(w.real[cand]))])

        ka, kb = closest(wa), closest(wb)
        starts = []
        if ka >= 0 and kb >= 0:
            ra, rb = wa[ka].real, wb[kb].real
            fr = ra / (ra - rb) if ra != rb else 0.5
            starts.append(float(np.clip(fr, 0.0, 1.0)))
        if ka >= 0:
            starts.append(0.0)
        if kb >= 0:
            starts.append(1.0)
        counts = {
            "n_unstable": [self.nunst[i], self.nunst[i + 1]],
            "n_unstable_complex": [self.ncplx[i], self.ncplx[i + 1]],
        }

        def attempt(
            fr: float, target: complex | None, z0: np.ndarray | None = None
        ) -> tuple[Any, str]:
            """Newton on the Hopf system from the point at fraction ``fr`` of the step (or
            from ``z0``) and the eigenpair nearest ``target`` (None: the upper pair nearest
            the axis)."""
            if z0 is None:
                z0 = za + fr * (zb - za)
            _, J = p.FJ(z0)
            A = p.A(z0, J)
            if issparse(A):
                if target is None:  # the pair nearest the axis at the nearer end
                    wk = wa[ka] if (fr <= 0.5 and ka >= 0) or kb < 0 else wb[kb]
                    target = 1j * abs(wk.imag)
                lam, q = eig_near(A, target)  # refined by shift-invert there
                if lam.imag == 0:
                    return None, ""
                om0, q0 = abs(lam.imag), (q if lam.imag > 0 else np.conj(q))
            else:
                w, V = np.linalg.eig(A)
                if target is None:
                    cand = np.where(w.imag > 0)[0]
                    if cand.size == 0:
                        return None, ""
                    k = int(cand[np.argmin(np.abs(w.real[cand]))])
                else:
                    k = int(np.argmin(np.abs(w - target)))
                    if w[k].imag <= 0:
                        return None, ""
                om0, q0 = float(w[k].imag), V[:, k]
            sp = locate_hopf(p, z0, om0, q0, self.wz, self.opts, i)
            if sp is None:
                return None, "the Hopf Newton solve did not converge (or omega went to 0)"
            if not self._between(i, np.concatenate([sp.y, [sp.mu]])):
                return None, f"the Hopf Newton solve converged outside the step (mu={sp.mu:.10g})"
            sp.data.update(counts)
            return sp, ""

        why = "no complex pair at either end of the step"
        for fr in dict.fromkeys(starts):
            sp, reason = attempt(fr, None)
            if sp is not None:
                return sp
            why = reason or why
        # the pair nearest the axis need not be the one that crosses it (another pair may
        # stay near it on one side): try the pairs whose real part changes sign over the
        # step, each matched to the pair of nearest frequency at the other end
        for wka, wkb in _crossing_pairs(wa, wb):
            if (ka >= 0 and wka == wa[ka]) or (kb >= 0 and wkb == wb[kb]):
                continue  # tried above
            fr = float(np.clip(wka.real / (wka.real - wkb.real), 0.0, 1.0))
            for f in dict.fromkeys((fr, 0.0, 1.0)):
                sp, _ = attempt(f, wka + f * (wkb - wka))
                if sp is not None:
                    return sp
        # the starts above lie on the chord of the step, off the curve: far off on a long
        # step where the curve bends (the GTM's level branch at the stall, 0.9 ft/s steps).
        # Find on the curve where the crossing pair's real part vanishes and start there
        for wka, wkb in _crossing_pairs(wa, wb):
            zc = self._on_curve_crossing(i, za, zb, wka, wkb)
            if zc is not None:
                om = 0.5 * (abs(wka.imag) + abs(wkb.imag))
                sp, reason = attempt(0.5, 1j * om, z0=zc)
                if sp is not None:
                    return sp
                why = reason or why
        z0 = 0.5 * (za + zb)
        da, db = np.prod(wa).real, np.prod(wb).real
        if da * db < 0:
            how = (
                "; a real eigenvalue crosses zero (det A changes sign) and two real eigenvalues "
                "collide into a complex pair (or split) in the same step"
            )
        else:
            how = ""
        return SpecialPoint(
            "stability-change",
            float(z0[n]),
            z0[:n].copy(),
            i,
            None if p.m == 1 else float(z0[n + 1]),
            False,
            {
                "located": False,
                "message": (
                    f"the unstable eigenvalues change from {self.nunst[i]} "
                    f"({self.ncplx[i]} complex) to {self.nunst[i + 1]} ({self.ncplx[i + 1]} "
                    f"complex) in this step{how}; no Hopf point was located: {why}"
                ),
                **counts,
            },
        )

    # ------------------------------------------------------------------
    def stop(self) -> Branch:
        """The Branch after a requested stop (closed branch, stop_at, not smooth)."""
        return self.result(self.stop_requested or "stopped", self.stop_status)

    def _extra(self, extra: dict[str, Any] | None) -> dict[str, Any]:
        out = dict(extra or {})
        out["linear_solver"] = "sparse" if self.problem.sparse else "dense"
        if self.problem.sparse and (self.opts.compute_stability or self.opts.detect_hopf):
            out["n_eigs"] = self.n_eigs
            if self.eig_incomplete:
                out["stability_note"] = (
                    f"the farthest of the {self.n_eigs} eigenvalues computed (nearest the "
                    "origin) was unstable at some points: more unstable eigenvalues may lie "
                    "beyond them (raise options.n_eigs)"
                )
        return out

    def result(self, stop_reason: str, status: int, extra: dict[str, Any] | None = None) -> Branch:
        """Build the Branch (adds endpoint special points); ``status`` a BranchStatus."""
        p = self.problem
        n = p.n
        if self.Z:
            for idx in (0, len(self.Z) - 1):
                z = self.Z[idx]
                if idx == 0 or len(self.Z) > 1:
                    self.special.append(
                        SpecialPoint(
                            "endpoint",
                            float(z[n]),
                            z[:n].copy(),
                            idx,
                            None,
                            True,
                            {"eigenvalues": self.eig[idx]},
                        )
                    )
        Z = np.array(self.Z) if self.Z else np.zeros((0, p.nz))
        ns = p.ns
        eig = (
            np.array(self.eig)
            if self.eig and all(e.shape == self.eig[0].shape for e in self.eig)
            else np.zeros((len(self.Z), 0 if not self.eig else ns), dtype=complex)
        )
        c1 = p.counts()
        counts = {k: c1[k] - self.counts0.get(k, 0) for k in c1}
        # order special points along the branch
        self.special.sort(key=lambda s: (s.index, s.kind == "endpoint"))
        return Branch(
            mu=Z[:, n].copy(),
            y=Z[:, :n].copy(),
            eigenvalues=eig,
            n_unstable=np.array(self.nunst, dtype=int),
            ds=np.array(self.ds, dtype=float),
            newton_iters=np.array(self.nit, dtype=int),
            special_points=self.special,
            stop_reason=stop_reason,
            method=self.method,
            counts=counts,
            time=time.perf_counter() - self.t0,
            status=int(status),
            mu2=None if p.m == 1 else Z[:, n + 1].copy(),
            extra=self._extra(extra),
            problem=p,
            options=self.opts,
        )
