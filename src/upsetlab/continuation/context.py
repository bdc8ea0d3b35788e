"""The context of one continuation run, passed to every one-parameter method.

The methods (``arclength``, ``nrs``, ``kwatny-chang``, ``natural`` and plug-in methods) all
start from the same corrected point with the same problem, options, scales and bookkeeping;
:class:`RunContext` carries them as one object instead of a long shared argument list.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .core import Tracker
from .options import ContinuationOptions
from .problem import ContinuationProblem

__all__ = ["RunContext"]


@dataclass
class RunContext:
    """Everything a one-parameter continuation method needs to run.

    Attributes
    ----------
    problem : ContinuationProblem
        The compiled problem F(y, mu) = 0 (dense or sparse linear algebra, see
        ``problem.sparse``).
    z0 : ndarray, shape (n + 1,)
        Corrected start point (y, mu).
    t0 : ndarray, shape (n + 1,)
        Unit tangent at ``z0`` (scaled norm), oriented along the requested direction.
    J0 : ndarray or scipy.sparse matrix, shape (n, n + 1)
        Jacobian [F_y F_mu] at ``z0``.
    options : ContinuationOptions
        Validated options (``dmu`` and ``dmu_min`` filled in).
    wz : ndarray, shape (n + 1,)
        Scales of the unknowns and of the parameter.
    mu_range : (float, float)
        The run stops when the branch leaves this interval.
    tracker : Tracker
        Collects the points and locates the special points between them.
    direction : {1, -1}
        Initial direction of the parameter.
    """

    problem: ContinuationProblem
    z0: np.ndarray
    t0: np.ndarray
    J0: Any
    options: ContinuationOptions
    wz: np.ndarray
    mu_range: tuple[float, float]
    tracker: Tracker
    direction: int = 1

    @property
    def n(self) -> int:
        """Number of unknowns y."""
        return self.problem.n
