"""Recovery control: regulators for normal and impaired aircraft, and the closed loop as a model.

* :func:`design_regulator` - gain-scheduled LQ regulator with integral action (or nonlinear
  dynamic inversion) over an equilibrium family from trims, refusing with the Theorem 2.3
  diagnosis where Theorem 2.2's condition fails;
* :class:`ScheduledRegulator` - the controller as data (YAML, .mat);
* :func:`closed_loop` - controller + aircraft as a compiled system (``steady`` and ``sim``);
* :func:`continue_closed_loop`, :func:`schedule_report` - closed-loop bifurcation analysis;
* :func:`regulator_margins` - loop-at-a-time gain and phase margins;
* :mod:`upsetlab.control.ndi` - relative degrees, decoupling matrix, zero dynamics.
"""

from upsetlab.control.analysis import (
    ClosedLoopBranch,
    closed_loop_envelope,
    continue_closed_loop,
    schedule_report,
)
from upsetlab.control.closed_loop import ClosedLoopEquilibrium, ClosedLoopModel, closed_loop
from upsetlab.control.design import design_regulator, regulability
from upsetlab.control.failure import Failure
from upsetlab.control.margins import loop_margins, regulator_margins
from upsetlab.control.ndi import aircraft_structure, lie_structure, linear_structure
from upsetlab.control.regulator import ScheduledRegulator, load_regulator

__all__ = [
    "ClosedLoopBranch",
    "ClosedLoopEquilibrium",
    "ClosedLoopModel",
    "Failure",
    "ScheduledRegulator",
    "aircraft_structure",
    "closed_loop",
    "closed_loop_envelope",
    "continue_closed_loop",
    "design_regulator",
    "lie_structure",
    "linear_structure",
    "load_regulator",
    "loop_margins",
    "regulability",
    "regulator_margins",
    "schedule_report",
]
