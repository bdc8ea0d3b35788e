"""Trim and linear analysis: steady motions, equilibria, linearization, modes, zeros, LPV.

Main entry points::

    from upsetlab.analysis import level, turn, trim, linearize
    res = trim(model, level(502.0, altitude=0.0))
    lin = res.linearize(outputs=["V", "alpha", "q"])
    lin.modes(), lin.zeros(), lin.to_control()
"""

from upsetlab.analysis.equilibrium import Equilibrium, equilibrium_function
from upsetlab.analysis.linear import LinearModel, linearize
from upsetlab.analysis.lpv import LPVFamily, lpv_family, trim_sequence
from upsetlab.analysis.modes import Mode
from upsetlab.analysis.motions import SteadyMotion, climb, level, sideslip, turn
from upsetlab.analysis.trim import TrimResult, sim_state_at, trim
from upsetlab.analysis.zeros import transmission_zeros

__all__ = [
    "Equilibrium",
    "LPVFamily",
    "LinearModel",
    "Mode",
    "SteadyMotion",
    "TrimResult",
    "climb",
    "equilibrium_function",
    "level",
    "linearize",
    "lpv_family",
    "sideslip",
    "sim_state_at",
    "transmission_zeros",
    "trim",
    "trim_sequence",
    "turn",
]
