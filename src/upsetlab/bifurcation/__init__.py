"""Bifurcation analysis of aircraft: trims continued, control bifurcations diagnosed, envelopes.

* :func:`continue_trim` - the continuation engine on the paper's ``F = [f; h - z*]`` of a
  steady motion, with stability, Hopf points, effector limits and the model's identified
  range as located events, and the Theorem 2.3 diagnosis at every fold and branch point;
* :func:`diagnose` - which of the five degeneracies makes ``J = [A B; C 0]`` singular;
* :func:`envelope` - maneuverability envelopes (:mod:`upsetlab.bifurcation.envelope`).
"""

from upsetlab.bifurcation.classify import diagnose
from upsetlab.bifurcation.envelope import Envelope, envelope
from upsetlab.bifurcation.trim_branch import TrimBranch, TrimSpecialPoint, continue_trim

__all__ = ["Envelope", "TrimBranch", "TrimSpecialPoint", "continue_trim", "diagnose", "envelope"]
