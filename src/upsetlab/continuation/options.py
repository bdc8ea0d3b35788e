"""Options of the continuation methods, with documented defaults."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import InputError

__all__ = ["ContinuationOptions"]


@dataclass
class ContinuationOptions:
    """Step sizes, tolerances and limits of a continuation run.

    Lengths are measured in *scaled* variables: each unknown ``y_i`` is divided by
    ``scale[i]`` and the parameter by ``mu_scale``, so that the default step sizes suit
    problems whose unknowns have very different magnitudes (ft/s ~ 100 beside rad ~ 0.1).

    Attributes
    ----------
    ds : float
        Initial pseudo-arclength step ("arclength"), in scaled units.  Default 0.02.
    ds_min : float
        Smallest arclength step; when the corrector fails at this step the run stops.
        Default 1e-6.
    ds_max : float
        Largest arclength step; also the largest value of the cubic's parameter s
        ("kwatny-chang").  Default 0.2.
    dmu : float or None
        Parameter increment of "natural", "nrs" and "kwatny-chang" (their largest; for
        "kwatny-chang" the paper's Delta mu_max, the starting increment, unless
        ``dmu_adapt``).  ``None``: 1/50 of the width of ``mu_range``.
    dmu_adapt : bool or None
        "kwatny-chang" only. ``False``: ``dmu`` is the paper's Delta mu_max, the starting and
        largest increment (it is halved on failure and doubles back up to ``dmu`` after a
        success). ``True``: ``dmu`` is only the starting increment; each step first tries the
        increment that the cubic approximation reaches at s = ``ds_max`` (when mu(s) is
        monotone up to there), and after a step whose Newton correction took at most 2
        iterations the increment doubles (x1.4 after 3, x0.7 after 5 or more, as the
        arclength step ``ds``). ``None`` (default): ``True`` when ``dmu`` is not given,
        ``False`` when it is (docs/continuation.md, "Parameter increments").
    dmu_min : float or None
        Smallest parameter increment (the paper's Delta mu_min).  ``None``: ``dmu * 1e-3``.
    tol : float
        Newton convergence: scaled step infinity norm below ``tol``.  Default 1e-10.
    ftol : float
        Newton convergence also needs the residual, divided by the row scale of the
        Jacobian (sum_j |J_ij| scale_j), below ``ftol``.  Default 1e-8.
    max_newton_iter : int
        Corrector iterations per step.  Default 8.
    max_newton_iter_locate : int
        Iterations of the Newton solves locating special points and the start.  Default 40.
    max_steps : int
        Maximum number of continuation steps (points after the first).  Default 2000.
    detect_folds, detect_hopf, detect_bp : bool
        Detect and locate folds, Hopf points, branch points.  Default True.
    events : sequence or mapping
        User events: callables ``g(y, mu)`` (or a mapping name -> callable); a sign change of
        g along the branch is located (F = 0, g = 0) and reported as kind ``"event"``.
    stop_at : sequence of str
        Kinds of special point at which the run stops (e.g. ``("hopf",)``), or
        ``"event:<name>"`` for one user event.  Default none.
    stop_check : callable or None
        ``stop_check(y, mu, t) -> str | None`` called at every accepted point with the unit
        tangent ``t`` (unscaled, length n + 1); a returned string stops the run with that
        reason (e.g. the branch runs along a direction the model does not depend on).
    scale : None, "auto" or array
        Scales of the unknowns.  ``"auto"`` (default): ``max(|y_start_i|, 1)``.
    mu_scale : float or None
        Scale of the parameter.  ``None``: ``max(|mu_start|, 1)``.
    theta : float
        Extra weight of the parameter in the arclength norm (AUTO's THETA).  Default 1.
    compute_stability : bool
        Eigenvalues of the stability matrix at every point.  Default True.
    locate_tol : float
        Tolerance of the secant location of events, cusps and Bogdanov-Takens points
        (relative, in arclength).  Default 1e-12.
    linear_solver : {"auto", "dense", "sparse"}
        Linear algebra of the run. ``"dense"``: NumPy/LAPACK solves, determinants and all
        eigenvalues. ``"sparse"``: the Jacobian stays a scipy.sparse matrix (CasADi's
        pattern), SuperLU factorizations for the corrector and the bordered systems (the
        determinant sign of the branch-point test from the LU factors), and stability from
        the ``n_eigs`` eigenvalues nearest the origin (ARPACK shift-invert). ``"auto"``
        (default): sparse when there are at least 150 unknowns and at most 5 % of the
        Jacobian is structurally nonzero.
    n_eigs : int
        Eigenvalues computed per point on the sparse path (the stability counts are exact
        for the eigenvalues nearer the origin than the farthest one computed).  Default 6.
    """

    ds: float = 0.02
    ds_min: float = 1e-6
    ds_max: float = 0.2
    dmu: float | None = None
    dmu_min: float | None = None
    dmu_adapt: bool | None = None
    tol: float = 1e-10
    ftol: float = 1e-8
    max_newton_iter: int = 8
    max_newton_iter_locate: int = 40
    max_steps: int = 2000
    detect_folds: bool = True
    detect_hopf: bool = True
    detect_bp: bool = True
    events: Sequence[Callable[..., Any]] | Mapping[str, Callable[..., Any]] = ()
    stop_at: Sequence[str] = ()
    stop_check: Callable[..., Any] | None = None
    scale: Any = "auto"
    mu_scale: float | None = None
    theta: float = 1.0
    compute_stability: bool = True
    locate_tol: float = 1e-12
    linear_solver: str = "auto"
    n_eigs: int = 6
    extra: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def from_any(
        cls, options: ContinuationOptions | Mapping[str, Any] | None
    ) -> ContinuationOptions:
        """Build options from ``None``, a mapping of field names, or an options object."""
        if options is None:
            return cls()
        if isinstance(options, ContinuationOptions):
            return dataclasses.replace(options)
        if isinstance(options, Mapping):
            names = [f.name for f in dataclasses.fields(cls)]
            for key in options:
                if key not in names:
                    raise InputError(
                        f"options.{key}: unknown option (a dict of options is converted to "
                        f"ContinuationOptions; expected one of {sorted(names)})"
                    )
            return cls(**dict(options))
        raise InputError(f"options={options!r}: expected None, a dict or ContinuationOptions")

    def validate(self) -> None:
        """Raise InputError on non-positive or inconsistent step sizes and limits.

        Counts must be whole numbers within bounds (``max_steps`` <= 1,000,000, Newton
        iterations <= 1000): a request that cannot finish is refused before it starts.
        """
        from upsetlab.model.inputs import check_count, check_real

        for name in ("ds", "ds_min", "ds_max", "tol", "ftol", "theta", "locate_tol"):
            check_real(getattr(self, name), f"options.{name}", positive=True)
        for name in ("dmu", "dmu_min", "mu_scale"):
            if getattr(self, name) is not None:
                check_real(getattr(self, name), f"options.{name}", positive=True)
        for name, high in (("max_steps", 1_000_000), ("max_newton_iter", 1000),
                           ("max_newton_iter_locate", 1000)):  # fmt: skip
            setattr(self, name, check_count(getattr(self, name), f"options.{name}", high=high))
        if self.linear_solver not in ("auto", "dense", "sparse"):
            raise InputError(f"options.linear_solver={self.linear_solver!r}: expected 'auto', "
                             "'dense' or 'sparse'")  # fmt: skip
        self.n_eigs = check_count(self.n_eigs, "options.n_eigs", high=1000)
        if self.dmu_adapt is not None and not isinstance(self.dmu_adapt, bool | np.bool_):
            raise InputError(f"options.dmu_adapt={self.dmu_adapt!r}: expected True, False or "
                             "None")  # fmt: skip
        for name in ("detect_folds", "detect_hopf", "detect_bp", "compute_stability"):
            if not isinstance(getattr(self, name), bool | np.bool_):
                raise InputError(f"options.{name}={getattr(self, name)!r}: expected True or False")
        if isinstance(self.stop_at, str) or not all(isinstance(k, str) for k in self.stop_at):
            raise InputError(f"options.stop_at={self.stop_at!r}: expected a list of kinds, "
                             "e.g. ['hopf']")  # fmt: skip
        ev = self.events
        evs = ev.values() if isinstance(ev, Mapping) else ([ev] if callable(ev) else ev)
        if isinstance(ev, str) or not isinstance(evs, Iterable) or not all(map(callable, evs)):
            raise InputError(f"options.events={ev!r}: expected functions g(y, mu) (a list or "
                             "a mapping name -> function)")  # fmt: skip
        if not self.ds_min <= self.ds <= self.ds_max:
            raise InputError(
                f"options.ds={self.ds!r}: expected ds_min ({self.ds_min}) <= ds <= ds_max "
                f"({self.ds_max})"
            )
        for name in ("dmu", "dmu_min"):
            val = getattr(self, name)
            if val is not None and not (np.isfinite(val) and val > 0):
                raise InputError(f"options.{name}={val!r}: expected a positive number or None")
        for name in ("max_newton_iter", "max_newton_iter_locate", "max_steps"):
            val = getattr(self, name)
            if (
                isinstance(val, bool)
                or not isinstance(val, (int, np.integer, float, np.floating))
                or not np.isfinite(val)
                or val != int(val)
                or int(val) < 1
            ):
                raise InputError(f"options.{name}={val!r}: expected a positive integer")
        for name in ("ds", "ds_min", "ds_max", "tol", "ftol", "theta", "locate_tol"):
            if isinstance(getattr(self, name), bool):
                raise InputError(f"options.{name}={getattr(self, name)!r}: expected a number")

    def event_list(self) -> list[tuple[str, Callable[..., Any]]]:
        """Events as (name, function) pairs."""
        if isinstance(self.events, Mapping):
            return [(str(k), v) for k, v in self.events.items()]
        if callable(self.events):
            return [("event0", self.events)]
        return [(f"event{i}", g) for i, g in enumerate(self.events)]
