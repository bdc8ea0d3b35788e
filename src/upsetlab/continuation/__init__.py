"""Generic continuation and bifurcation engine for F(y, mu) = 0.

Front functions
---------------
continuation(fun, y0, mu0, mu_range, *, method="arclength", direction=1, options=None, args=())
    One-parameter branch with folds, Hopf points, branch points and events located.
switch_branch(branch, point, *, direction=1, mu_range=None, options=None)
    The other branch through a located branch point.
continuation2(fun, point, mu_range, mu2_range, *, args, mu2_index, ...)
    Fold or Hopf curve in two parameters, with cusp and Bogdanov-Takens points.

See docs/continuation.md.
"""

from __future__ import annotations

from .api import METHODS, continuation, switch_branch
from .branch import Branch, BranchStatus, SpecialPoint
from .context import RunContext
from .normal_forms import lyapunov_coefficient
from .options import ContinuationOptions
from .problem import ContinuationProblem, FiniteDifferenceWarning, VectorField
from .twopar import continuation2

__all__ = [
    "METHODS",
    "Branch",
    "BranchStatus",
    "ContinuationOptions",
    "ContinuationProblem",
    "FiniteDifferenceWarning",
    "RunContext",
    "SpecialPoint",
    "VectorField",
    "continuation",
    "continuation2",
    "lyapunov_coefficient",
    "switch_branch",
]
