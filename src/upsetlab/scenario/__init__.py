"""Upset and recovery scenarios: disturbances (wind, shear, microburst, Dryden turbulence).

* :mod:`.wind` - mean-wind fields in NED: :class:`SteadyWind`, :class:`WindShear`
  (MIL-F-8785C profile), :class:`Microburst` (Oseguera-Bowles);
* :mod:`.turbulence` - :class:`DrydenTurbulence` (MIL-F-8785C forms, exact sampling, seeded).
"""

from upsetlab.scenario.turbulence import DrydenTurbulence, Gusts, dryden_parameters
from upsetlab.scenario.wind import Microburst, SteadyWind, WindShear

__all__ = [
    "DrydenTurbulence",
    "Gusts",
    "Microburst",
    "SteadyWind",
    "WindShear",
    "dryden_parameters",
]
