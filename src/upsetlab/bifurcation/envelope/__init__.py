"""Maneuverability envelopes: where trims exist, lie within limits and are stable.

:func:`envelope` maps a plane of two set points by a grid sweep (:mod:`.grid`) and by
two-parameter continuation of its boundaries (:mod:`.curves`: folds, actuator limits,
stability curves); :class:`Envelope` is the result.
"""

from upsetlab.bifurcation.envelope.api import Envelope, default_motion, envelope, start_value

__all__ = ["Envelope", "default_motion", "envelope", "start_value"]
