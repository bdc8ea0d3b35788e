"""The continuation problem: F(y, p) = 0 with exact derivatives from CasADi.

A :class:`ContinuationProblem` wraps the user's function once and compiles every numeric
function the methods need (F, the Jacobian [F_y F_p], second and third directional
derivatives, the stability matrix and the extended systems of the special points) as CasADi
Functions, so the inner loops only make fast numeric calls.

Accepted forms of ``fun``
-------------------------
* a plain Python function ``fun(y, mu, *args)`` written with NumPy-style operations
  (``np.exp``, ``np.sin``, arithmetic, ``y[0]``, unpacking ``a, b = y``), returning an array,
  list or tuple of length ``n``.  It is traced once with CasADi SX symbols; the traced
  expression gives exact first, second and third derivatives.  When the call with symbols
  fails (branching on values, ``scipy`` calls, in-place float arrays...), a
  :class:`FiniteDifferenceWarning` is issued and the function is wrapped in a CasADi callback
  whose derivatives are central finite differences (much less accurate: about 1e-6 for the
  Jacobian, worse for the higher derivatives).
* a ``casadi.Function`` with inputs ``(y, mu, *args)``.
* a triple ``(expr, y_sym, mu_sym)`` of CasADi expressions (SX or MX).
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from ..errors import InputError
from ._casadi_tools import FastFunction, TraceError, trace_function

__all__ = ["ContinuationProblem", "FiniteDifferenceWarning", "VectorField"]


class FiniteDifferenceWarning(UserWarning):
    """The user function could not be traced with CasADi; finite differences are used."""


@dataclass(frozen=True)
class VectorField:
    """The dynamics behind the stability of a branch: ``dx/dt = f(x, y, mu, *args)``.

    For a control system whose equilibrium equations ``F(y, mu) = 0`` contain the states and
    the controls, this is the open-loop vector field at the controls of the point ``y``
    (held fixed), and ``state(y, mu, *args)`` the state ``x`` of the point (``f(state(y),
    y, mu) = 0`` on the branch). The stability matrix is ``df/dx`` there, and the first
    Lyapunov coefficient of a Hopf point is computed from the derivatives of ``f`` in ``x``
    (Kuznetsov's formula), so it describes the open-loop cycles at fixed controls.

    Both callables are traced with CasADi symbols like ``fun`` (``x`` comes as an object
    array of scalar symbols, ``y`` and ``mu`` as CasADi symbols).

    Attributes
    ----------
    f : callable
        ``f(x, y, mu, *args)`` returning ``n_states`` derivatives.
    state : callable
        ``state(y, mu, *args)`` returning the ``n_states`` state values of the point.
    n_states : int
        Number of states.
    """

    f: Callable[..., Any]
    state: Callable[..., Any]
    n_states: int


class _FDCallback(ca.Callback):
    """CasADi callback evaluating a NumPy function of the stacked vector z = (y, p)."""

    def __init__(self, f: Callable[[np.ndarray], np.ndarray], nz: int, n: int) -> None:
        ca.Callback.__init__(self)
        self._f = f
        self._nz = nz
        self._n = n
        self.error: tuple[Exception, np.ndarray] | None = None
        self.construct("user_fd", {"enable_fd": True, "fd_method": "central"})

    def get_n_in(self) -> int:  # noqa: D102
        return 1

    def get_n_out(self) -> int:  # noqa: D102
        return 1

    def get_sparsity_in(self, i: int) -> ca.Sparsity:  # noqa: D102
        return ca.Sparsity.dense(self._nz, 1)

    def get_sparsity_out(self, i: int) -> ca.Sparsity:  # noqa: D102
        return ca.Sparsity.dense(self._n, 1)

    def eval(self, arg: list[Any]) -> list[Any]:  # noqa: D102
        z = np.array(arg[0], dtype=float).ravel()
        try:
            with np.errstate(all="ignore"):
                out = np.asarray(self._f(z), dtype=float).ravel()
        except Exception as exc:  # noqa: BLE001 - kept and re-raised outside CasADi
            # an exception cannot cross CasADi's C++ call cleanly: keep it, return NaN, and
            # let ContinuationProblem raise it with its message right after the call
            self.error = (exc, z.copy())
            out = np.full(self._n, np.nan)
        if out.size != self._n:
            self.error = (
                InputError(f"fun returned {out.size} values at z={z!r}: expected n={self._n}"),
                z.copy(),
            )
            out = np.full(self._n, np.nan)
        return [out]


class ContinuationProblem:
    """F(y, p) = 0 for y in R^n and m free parameters p (m = 1 or 2).

    Parameters
    ----------
    fun : callable, casadi.Function or tuple
        The equations, see the module docstring for the accepted forms.
    n : int
        Number of unknowns y.
    args : sequence, optional
        Extra arguments passed to ``fun`` after ``mu``.
    mu2_index : int, optional
        When given, ``args[mu2_index]`` is a second free parameter (two-parameter
        continuation); its value in ``args`` is only the default.
    stability : None, int, callable or VectorField, optional
        What the stability of a point is measured by.  ``None``: eigenvalues of dF/dy.
        An ``int`` ``k`` (or a 1-tuple ``(k,)``): the leading block dF/dy[:k, :k] (control
        systems whose first k equations are the state equations).  A callable
        ``stability(y, mu, *args)`` returning the state matrix A (traced like ``fun``).
        A :class:`VectorField`: A = df/dx of the given dynamics (and Lyapunov coefficients
        of Hopf points from them).  The first Lyapunov coefficient is computed for ``None``
        and :class:`VectorField` only (a bare matrix callable does not define the
        nonlinear terms).
    """

    def __init__(
        self,
        fun: Any,
        n: int,
        *,
        args: Sequence[Any] = (),
        mu2_index: int | None = None,
        stability: Any = None,
    ) -> None:
        if int(n) < 1:
            raise InputError(f"n={n!r}: expected a positive number of unknowns")
        self.n = int(n)
        self.args = tuple(args)
        self.mu2_index = mu2_index
        if mu2_index is not None and not 0 <= mu2_index < len(self.args):
            raise InputError(
                f"mu2_index={mu2_index!r}: expected an index into args (len {len(self.args)})"
            )
        self.m = 1 if mu2_index is None else 2
        self.nz = self.n + self.m
        self.traced = True
        self.nfev = 0
        self.njev = 0
        self.nd2ev = 0
        self.nd3ev = 0
        self.sparse = False
        self._keep: list[Any] = []
        self._user_fun = fun
        self._stability = stability
        # a plain Python function can be compared with its trace (see check_trace)
        self._numeric_fun = callable(fun) and not isinstance(fun, (ca.Function, tuple))
        self._build(fun, stability)

    # ------------------------------------------------------------------ building
    def _call_args(self, p: Sequence[Any]) -> tuple[Any, list[Any]]:
        """Return (mu, args) with the free parameters substituted from p."""
        args = list(self.args)
        if self.m == 2:
            args[self.mu2_index] = p[1]
        return p[0], args

    def _build(self, fun: Any, stability: Any, force_fd: str | None = None) -> None:
        n, m = self.n, self.m
        sym_type: type = ca.SX
        if isinstance(fun, tuple) and len(fun) == 3:
            expr, ys, mus = fun
            if m != 1 or self.args:
                raise InputError("fun given as (expr, y, mu): args and mu2_index are not supported")
            fun = ca.Function("user", [ys, mus], [expr])
        if isinstance(fun, ca.Function):
            cfun = fun
            if not cfun.is_a("SXFunction"):
                sym_type = ca.MX

            def pyfun(y: Any, mu: Any, *a: Any) -> Any:
                return cfun(y if not isinstance(y, np.ndarray) else sym_type(y.tolist()), mu, *a)

        elif callable(fun):
            pyfun = fun
        else:
            raise InputError(
                f"fun={fun!r}: expected a callable fun(y, mu, *args), a casadi.Function or "
                "a (expr, y_sym, mu_sym) triple"
            )
        y = sym_type.sym("y", n)
        p = sym_type.sym("p", m)
        try:
            if force_fd:
                raise TraceError(force_fd)
            mu, args = self._call_args([p[i] for i in range(m)])
            F = trace_function(pyfun, y, [mu, *args], sym_type)
            if not ca.depends_on(F, y) or "nan" in str(F):
                raise TraceError(
                    "the traced expression is constant in y or contains NaN (float() or math "
                    "functions applied to a symbol)"
                )
            if F.shape[0] != n:
                raise InputError(
                    f"fun returned {F.shape[0]} equations for n={n} unknowns: expected a "
                    "square system"
                )
        except TraceError as exc:
            if force_fd:
                pass  # check_trace has warned
            else:
                warnings.warn(
                    f"upsetlab.continuation: could not trace fun with CasADi symbols ({exc}); "
                    "using finite differences for all derivatives (Jacobian about 1e-6 "
                    "accurate, higher derivatives worse). Write fun with NumPy ufuncs and "
                    "arithmetic only to get exact derivatives.",
                    FiniteDifferenceWarning,
                    stacklevel=4,
                )
            self.traced = False
            sym_type = ca.MX
            y = ca.MX.sym("y", n)
            p = ca.MX.sym("p", m)

            def fz(zv: np.ndarray) -> np.ndarray:
                mu_, a_ = self._call_args(list(zv[n:]))
                return np.asarray(pyfun(zv[:n], mu_, *a_), dtype=float).ravel()

            cb = _FDCallback(fz, n + m, n)
            self._keep.append(cb)
            F = cb(ca.vertcat(y, p))
        self._sym_type = sym_type
        z = ca.vertcat(y, p)
        self._y, self._p, self._z, self._F = y, p, z, F
        J = ca.jacobian(F, z)
        self._J = J
        u = sym_type.sym("u", n + m)
        v = sym_type.sym("v", n + m)
        w = sym_type.sym("w", n + m)
        d2 = ca.jtimes(ca.mtimes(J, u), z, v)
        d3 = ca.jtimes(d2, z, w)
        self._f_F = FastFunction(ca.Function("F", [z], [F]))
        self._fun_FJ = ca.Function("FJ", [z], [F, J])
        self._f_FJ = FastFunction(self._fun_FJ, sparse=self.sparse)
        self._f_D2 = FastFunction(ca.Function("D2", [z, u, v], [d2]))
        self._f_D3 = FastFunction(ca.Function("D3", [z, u, v, w], [d3]))
        # D2(z)[u, u] and D3(z)[u, u, u] in one call (the cubic of the kwatny-chang method)
        d2uu = ca.jtimes(ca.mtimes(J, u), z, u)
        self._f_D23 = FastFunction(ca.Function("D23", [z, u], [d2uu, ca.jtimes(d2uu, z, u)]))
        # stability matrix
        self.stability_kind = "jacobian"
        if stability is None:
            self.ns = n
            A = J[:, :n]
        elif isinstance(stability, (int, np.integer)) or (
            isinstance(stability, tuple) and len(stability) == 1
        ):
            k = int(stability if not isinstance(stability, tuple) else stability[0])
            if not 1 <= k <= n:
                raise InputError(f"stability={stability!r}: expected 1 <= n_states <= {n}")
            self.ns = k
            A = J[:k, :k]
            self.stability_kind = "block"
        elif isinstance(stability, VectorField):
            k = int(stability.n_states)
            if k < 1:
                raise InputError(f"VectorField.n_states={k!r}: expected a positive integer")
            mu, args = self._call_args([p[i] for i in range(m)])
            x = sym_type.sym("x", k)
            try:
                X = trace_function(stability.state, y, [mu, *args], sym_type)
                fx = trace_function(lambda xx, *a: stability.f(xx, *a), x, [y, mu, *args],
                                    sym_type)  # fmt: skip
            except TraceError as exc:
                raise InputError(
                    f"stability VectorField could not be traced with CasADi symbols ({exc}); "
                    "write f and state with NumPy ufuncs, arithmetic or CasADi calls"
                ) from exc
            for name, e in (("state", X), ("f", fx)):
                if e.shape[0] != k:
                    raise InputError(
                        f"stability VectorField.{name} returned {e.shape[0]} values: expected "
                        f"n_states={k}"
                    )
            Ax = ca.jacobian(fx, x)
            self._vf_sym = (x, fx, Ax)  # derivative functions built on first use (l1)
            self._f_state = FastFunction(ca.Function("X", [z], [X]))
            self.ns = k
            A = ca.Function("Ax", [x, z], [Ax])(X, z)
            self.stability_kind = "vector_field"
        elif callable(stability):
            mu, args = self._call_args([p[i] for i in range(m)])
            try:
                Acol = trace_function(stability, y, [mu, *args], sym_type)
            except TraceError as exc:
                raise InputError(
                    f"stability callable could not be traced with CasADi symbols ({exc}); "
                    "write it with NumPy ufuncs and arithmetic"
                ) from exc
            k = int(round(np.sqrt(Acol.shape[0])))
            if k * k != Acol.shape[0]:
                raise InputError(
                    f"stability(y, mu) returned {Acol.shape[0]} values: expected a square "
                    "matrix (k x k entries)"
                )
            self.ns = k
            # trace_function flattens row-major (numpy ravel), rebuild row-major
            A = ca.reshape(Acol, k, k).T
            self.stability_kind = "callable"
        else:
            raise InputError(
                f"stability={stability!r}: expected None, an int n_states, a callable or a "
                "VectorField"
            )
        self._A = A
        self._fun_A = ca.Function("A", [z], [A])
        self._f_A = FastFunction(self._fun_A, sparse=self.sparse)
        self._systems: dict[str, Any] = {}

    # ------------------------------------------------------------------ linear algebra
    @property
    def jac_nnz(self) -> int:
        """Structural nonzeros of the Jacobian [F_y F_p] (CasADi's sparsity)."""
        return int(self._J.nnz())

    def set_sparse(self, sparse: bool) -> None:
        """Switch the matrices returned by :meth:`FJ`, :meth:`A` and :meth:`sys_eval` between
        dense arrays and scipy.sparse CSC matrices (CasADi's pattern, never densified)."""
        sparse = bool(sparse)
        if sparse == self.sparse:
            return
        self.sparse = sparse
        self._f_FJ = FastFunction(self._fun_FJ, sparse=sparse)
        self._f_A = FastFunction(self._fun_A, sparse=sparse)
        self._systems = {}

    # ------------------------------------------------------------------ numeric calls
    def check_trace(self, y: np.ndarray, pars: np.ndarray, *, at_start: bool = True) -> None:
        """Compare the traced F with ``fun`` called on numbers at (y, pars) (and nearby).

        A function that branches on values (``if float(y[0]) > 0: ...``) traces silently to
        one branch (CasADi's ``float`` of a symbol is NaN). At the start (``at_start``), a
        difference rebuilds the problem on finite differences of ``fun`` itself with a
        :class:`FiniteDifferenceWarning`; later on the branch (the continuation checks every
        point) it raises :class:`~upsetlab.errors.InputError`, since the points computed so
        far came from the wrong expression. An exception of ``fun`` is raised as an
        :class:`~upsetlab.errors.InputError` with its message.
        """
        if not self.traced or not self._numeric_fun:
            return
        z0 = np.concatenate([np.asarray(y, dtype=float), np.asarray(pars, dtype=float)])
        pts = [z0]
        if at_start:
            rng = np.random.default_rng(12345)
            pts.append(z0 + 1e-3 * np.maximum(1.0, np.abs(z0)) * rng.uniform(-1, 1, z0.size))
        for z in pts:
            if not self._differs(z):
                continue
            if not at_start:
                raise InputError(
                    f"fun: its CasADi trace differs from fun evaluated on numbers at "
                    f"y={z[: self.n]!r}, mu={z[self.n :]!r} (it branches on values, e.g. "
                    "float() or comparisons of y): write it with np.where or casadi.if_else, "
                    "or start the continuation where the branch it takes holds"
                )
            warnings.warn(
                "upsetlab.continuation: the CasADi trace of fun differs from fun evaluated "
                "on numbers (it branches on values, e.g. float() or comparisons of y); "
                "using finite differences of fun itself (Jacobian about 1e-6 accurate, "
                "higher derivatives worse)",
                FiniteDifferenceWarning,
                stacklevel=3,
            )
            self._build(self._user_fun, self._stability, force_fd="trace differs from fun")
            return

    def check_point(self, z: np.ndarray) -> None:
        """:meth:`check_trace` at a point z = (y, pars) along the branch (InputError when the
        trace and ``fun`` on numbers part)."""
        if self.traced and self._numeric_fun and self._differs(z):
            self.check_trace(z[: self.n], z[self.n :], at_start=False)

    def _differs(self, z: np.ndarray) -> bool:
        """Whether the traced F and ``fun`` on numbers differ at z (InputError if fun raises
        or returns the wrong number of values)."""
        n = self.n
        if self.m == 1:
            mu, args = float(z[n]), self.args
        else:
            mu, args = self._call_args(z[n:].tolist())
        try:
            out = self._user_fun(z[:n].copy(), mu, *args)
            if type(out) is list and len(out) == n:
                try:  # a list of numbers (fast path)
                    direct = np.fromiter(out, float, n)
                except (TypeError, ValueError):
                    direct = np.asarray(out, dtype=float).ravel()
            else:
                direct = np.asarray(out, dtype=float).ravel()
        except Exception as exc:
            raise InputError(
                f"fun raised {type(exc).__name__} at y={z[:n]!r}, mu={z[n:]!r}: {exc}"
            ) from exc
        traced = self._f_F(z)[0].ravel()
        if direct.shape != traced.shape:
            raise InputError(
                f"fun returned {direct.size} values for n={self.n} unknowns: expected a "
                "square system"
            )
        if (np.abs(direct - traced) <= 1e-8 * (1.0 + np.abs(direct))).all():
            return False
        fd, ft = np.isfinite(direct), np.isfinite(traced)
        return not (
            np.array_equal(fd, ft)
            and np.all(np.abs(direct[fd] - traced[fd]) <= 1e-8 * (1.0 + np.abs(direct[fd])))
        )

    def trace_differs(self, y: np.ndarray, pars: np.ndarray) -> bool:
        """Whether the trace disagrees with ``fun`` at (y, pars) or at the nearby point that
        :meth:`check_trace` uses at the start (no rebuild, no warning)."""
        if not self.traced or not self._numeric_fun:
            return False
        z0 = np.concatenate([np.asarray(y, dtype=float), np.asarray(pars, dtype=float)])
        rng = np.random.default_rng(12345)
        z1 = z0 + 1e-3 * np.maximum(1.0, np.abs(z0)) * rng.uniform(-1, 1, z0.size)
        return self._differs(z0) or self._differs(z1)

    def _raise_user_error(self) -> None:
        """Re-raise an exception of the user's function (finite-difference path)."""
        for cb in self._keep:
            err = getattr(cb, "error", None)
            if err is not None:
                cb.error = None
                exc, z = err
                if isinstance(exc, InputError):
                    raise exc
                raise InputError(
                    f"fun raised {type(exc).__name__} at y={z[: self.n]!r}, "
                    f"mu={z[self.n :]!r}: {exc}"
                ) from exc

    def F(self, z: np.ndarray) -> np.ndarray:
        """Residual F at z = (y, p)."""
        self.nfev += 1
        out = self._f_F(z)[0].ravel()
        if not self.traced:
            self._raise_user_error()
        return out

    def FJ(self, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Residual and Jacobian [F_y F_p] (n x (n+m)) at z."""
        self.nfev += 1
        self.njev += 1
        f, j = self._f_FJ(z)
        if not self.traced:
            self._raise_user_error()
        return f.ravel(), j

    def D2(self, z: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Second directional derivative D^2F(z)[u, v] (u, v of length n+m)."""
        self.nd2ev += 1
        return self._f_D2(z, u, v)[0].ravel()

    def D2D3(self, z: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(D^2F(z)[u, u], D^3F(z)[u, u, u]) in one evaluation."""
        self.nd2ev += 1
        self.nd3ev += 1
        d2, d3 = self._f_D23(z, u)
        return d2.ravel(), d3.ravel()

    def D3(self, z: np.ndarray, u: np.ndarray, v: np.ndarray, w: np.ndarray) -> np.ndarray:
        """Third directional derivative D^3F(z)[u, v, w]."""
        self.nd3ev += 1
        return self._f_D3(z, u, v, w)[0].ravel()

    def A(self, z: np.ndarray, J: np.ndarray | None = None) -> np.ndarray:
        """Stability matrix at z (dF/dy, a leading block of it, or the user's A)."""
        if J is not None and self.stability_kind in ("jacobian", "block"):
            if self.stability_kind == "jacobian":
                return J[:, : self.ns]
            return J[: self.ns, : self.ns]
        return self._f_A(z)[0]

    def B(self, z: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """F_yy(u, v) for complex or real u, v of length n (parameter directions zero)."""
        u = np.asarray(u)
        v = np.asarray(v)
        pad = np.zeros(self.m)

        def d(a: np.ndarray, b: np.ndarray) -> np.ndarray:
            return self.D2(z, np.concatenate([a, pad]), np.concatenate([b, pad]))

        if np.iscomplexobj(u) or np.iscomplexobj(v):
            ur, ui = u.real, u.imag
            vr, vi = v.real, v.imag
            return d(ur, vr) - d(ui, vi) + 1j * (d(ur, vi) + d(ui, vr))
        return d(u, v)

    def C(self, z: np.ndarray, u: np.ndarray, v: np.ndarray, w: np.ndarray) -> np.ndarray:
        """F_yyy(u, v, w) for complex or real directions of length n."""
        pad = np.zeros(self.m)

        def d(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
            return self.D3(
                z, np.concatenate([a, pad]), np.concatenate([b, pad]), np.concatenate([c, pad])
            )

        parts = []
        for x in (u, v, w):
            x = np.asarray(x, dtype=complex)
            parts.append((x.real, x.imag))
        out = np.zeros(self.n, dtype=complex)
        # expand the trilinear form over real/imaginary parts
        for a_i, a_f in ((0, 1.0), (1, 1j)):
            for b_i, b_f in ((0, 1.0), (1, 1j)):
                for c_i, c_f in ((0, 1.0), (1, 1j)):
                    a, b, c = parts[0][a_i], parts[1][b_i], parts[2][c_i]
                    if not (np.any(a) and np.any(b) and np.any(c)):
                        continue
                    out = out + a_f * b_f * c_f * d(a, b, c)
        return out

    def _vf_functions(self) -> tuple[FastFunction, FastFunction, FastFunction]:
        """f, f_xx[a1, a2] and f_xxx[a1, a2, a3] of the VectorField (built once, lazily)."""
        if not hasattr(self, "_f_vB"):
            x, fx, Ax = self._vf_sym
            S, k, z = self._sym_type, self.ns, self._z
            a1, a2, a3 = S.sym("a1", k), S.sym("a2", k), S.sym("a3", k)
            d2x = ca.jtimes(ca.mtimes(Ax, a1), x, a2)
            d3x = ca.jtimes(d2x, x, a3)
            self._f_vf = FastFunction(ca.Function("vf", [x, z], [fx]))
            self._f_vB = FastFunction(ca.Function("vB", [x, z, a1, a2], [d2x]))
            self._f_vC = FastFunction(ca.Function("vC", [x, z, a1, a2, a3], [d3x]))
        return self._f_vf, self._f_vB, self._f_vC

    def state_of(self, z: np.ndarray) -> np.ndarray:
        """State x of the point z (VectorField stability only)."""
        return self._f_state(z)[0].ravel()

    def vf_B(self, z: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """f_xx(u, v) of the VectorField at the state of z (complex directions allowed)."""
        x = self.state_of(z)
        self.nd2ev += 1
        fB = self._vf_functions()[1]
        return _bilinear(lambda a, b: fB(x, z, a, b)[0].ravel(), u, v)

    def vf_C(self, z: np.ndarray, u: np.ndarray, v: np.ndarray, w: np.ndarray) -> np.ndarray:
        """f_xxx(u, v, w) of the VectorField at the state of z (complex directions allowed)."""
        x = self.state_of(z)
        self.nd3ev += 1
        fC = self._vf_functions()[2]
        return _trilinear(lambda a, b, c: fC(x, z, a, b, c)[0].ravel(), u, v, w, self.ns)

    def vf_residual(self, z: np.ndarray) -> np.ndarray:
        """f(state(z), z) of the VectorField (zero at an equilibrium)."""
        return self._vf_functions()[0](self.state_of(z), z)[0].ravel()

    # ------------------------------------------------------------------ extended systems
    def system(self, name: str) -> FastFunction:
        """Compiled extended system ``name`` returning (G, dG/dZ).

        Systems (Z is the unknown vector, c the normalisation data):

        * ``"fold"``: Z = (y, p, v); G = (F, F_y v, c.v - 1).
        * ``"nrs"``: Z = (y, p, v), params lam, dr, wc; G = (F, Fs v - lam v, v.v - 1)
          (paper eq. 7) with the scaled ``Fs = diag(dr) F_y diag(wc)`` (see
          :func:`~upsetlab.continuation.special.scaled_fy`); v is the scaled eigenvector.
        * ``"hopf"``: Z = (y, p, q_r, q_i, omega); G = (F, A q_r + omega q_i,
          A q_i - omega q_r, c.q_r - 1, c.q_i) with A the stability matrix.
        * ``"hopf2"``: Z = (y, p, v, kappa); G = (F, (A^2 + kappa I) v, c1.v - 1, c2.v),
          regular through Bogdanov-Takens points (kappa = omega^2 crosses zero).
        * ``"bp"``: Z = (y, p, phi, beta); G = (F + beta phi, J^T phi, c.phi - 1).
        * ``"event"``: Z = (y, p); G = F only (the event is appended numerically).
        """
        if name in self._systems:
            return self._systems[name]
        S = self._sym_type
        n, _m, ns = self.n, self.m, self.ns
        y, p, F, J, A = self._y, self._p, self._F, self._J, self._A
        Fy = J[:, :n]
        if name == "fold":
            v = S.sym("v", n)
            c = S.sym("c", n)
            Z = ca.vertcat(y, p, v)
            G = [F, ca.mtimes(Fy, v), ca.dot(c, v) - 1]
            ins = [Z, c]
        elif name == "nrs":
            v = S.sym("v", n)
            lam = S.sym("lam")
            dr = S.sym("dr", n)
            wc = S.sym("wc", n)
            Z = ca.vertcat(y, p, v)
            Fs_v = dr * ca.mtimes(Fy, wc * v)
            G = [F, Fs_v - lam * v, ca.dot(v, v) - 1]
            ins = [Z, lam, dr, wc]
        elif name == "hopf":
            qr = S.sym("qr", ns)
            qi = S.sym("qi", ns)
            om = S.sym("om")
            c = S.sym("c", ns)
            Z = ca.vertcat(y, p, qr, qi, om)
            G = [
                F,
                ca.mtimes(A, qr) + om * qi,
                ca.mtimes(A, qi) - om * qr,
                ca.dot(c, qr) - 1,
                ca.dot(c, qi),
            ]
            ins = [Z, c]
        elif name == "hopf2":
            v = S.sym("v", ns)
            ka = S.sym("ka")
            c1 = S.sym("c1", ns)
            c2 = S.sym("c2", ns)
            Z = ca.vertcat(y, p, v, ka)
            Av = ca.mtimes(A, v)
            G = [F, ca.mtimes(A, Av) + ka * v, ca.dot(c1, v) - 1, ca.dot(c2, v)]
            ins = [Z, c1, c2]
        elif name == "bp":
            phi = S.sym("phi", n)
            beta = S.sym("beta")
            c = S.sym("c", n)
            Z = ca.vertcat(y, p, phi, beta)
            G = [F + beta * phi, ca.mtimes(J.T, phi), ca.dot(c, phi) - 1]
            ins = [Z, c]
        else:
            raise InputError(f"system={name!r}: unknown extended system")
        # the Jacobian block by block: one jacobian of the whole system, whose normalisation
        # rows are dense, costs CasADi time quadratic in n (35 s for n = 3198)
        dG = ca.vertcat(*[ca.jacobian(g, Z) for g in G])
        fn = FastFunction(ca.Function(name, ins, [ca.vertcat(*G), dG]), sparse=self.sparse)
        self._systems[name] = fn
        return fn

    def sys_eval(self, name: str, Z: np.ndarray, *par: Any) -> tuple[np.ndarray, np.ndarray]:
        """Evaluate extended system ``name`` at Z; returns (G, dG/dZ) and counts one F and J."""
        self.nfev += 1
        self.njev += 1
        g, dg = self.system(name)(Z, *par)
        if not self.traced:
            self._raise_user_error()
        return g.ravel(), dg

    def counts(self) -> dict[str, int]:
        """Evaluation counters (F, Jacobian, second and third directional derivatives)."""
        return {"nfev": self.nfev, "njev": self.njev, "nd2ev": self.nd2ev, "nd3ev": self.nd3ev}


def _bilinear(d: Callable[[np.ndarray, np.ndarray], np.ndarray], u: Any, v: Any) -> np.ndarray:
    """A real symmetric bilinear form d extended to complex arguments."""
    u = np.asarray(u)
    v = np.asarray(v)
    if not (np.iscomplexobj(u) or np.iscomplexobj(v)):
        return d(u.astype(float), v.astype(float))
    ur, ui, vr, vi = u.real, u.imag, v.real, v.imag
    return d(ur, vr) - d(ui, vi) + 1j * (d(ur, vi) + d(ui, vr))


def _trilinear(
    d: Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray], u: Any, v: Any, w: Any, n: int
) -> np.ndarray:
    """A real trilinear form d extended to complex arguments."""
    parts = [(np.asarray(x, dtype=complex).real, np.asarray(x, dtype=complex).imag)
             for x in (u, v, w)]  # fmt: skip
    out = np.zeros(n, dtype=complex)
    for ai, af in ((0, 1.0), (1, 1j)):
        for bi, bf in ((0, 1.0), (1, 1j)):
            for ci, cf in ((0, 1.0), (1, 1j)):
                a, b, c = parts[0][ai], parts[1][bi], parts[2][ci]
                if np.any(a) and np.any(b) and np.any(c):
                    out = out + af * bf * cf * d(a, b, c)
    return out
