"""Upset and recovery scenarios: disturbances (wind, shear, microburst, Dryden turbulence).

* :mod:`.wind` - mean-wind fields in NED: :class:`SteadyWind`, :class:`WindShear`
  (MIL-F-8785C profile), :class:`Microburst` (Oseguera-Bowles);
* :mod:`.turbulence` - :class:`DrydenTurbulence` (MIL-F-8785C forms, exact sampling, seeded).

:data:`EXAMPLES_DIR` holds the example scenario files shipped with the package.
"""

from pathlib import Path

from upsetlab.scenario.turbulence import DrydenTurbulence, Gusts, dryden_parameters
from upsetlab.scenario.wind import Microburst, SteadyWind, WindShear

#: The example scenario files (``*.yaml``) shipped with the package; ``examples/scenarios/``
#: in the sources is a link to this folder.
EXAMPLES_DIR = Path(__file__).resolve().parent / "examples"

__all__ = [
    "EXAMPLES_DIR",
    "DrydenTurbulence",
    "Gusts",
    "Microburst",
    "SteadyWind",
    "WindShear",
    "dryden_parameters",
]
