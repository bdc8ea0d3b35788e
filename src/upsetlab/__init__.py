"""upsetlab: nonlinear modeling and analysis of normal and impaired aircraft.

The pipeline runs one way: an :class:`~upsetlab.model.spec.AircraftSpec` (validated data) is
assembled into equations written once over CasADi, SymPy or NumPy, compiled into a
:class:`~upsetlab.model.compiled.CompiledModel`, and analysed (simulation, trim, continuation,
bifurcation). Every analysis returns a plain result object with ``to_dict()``.
"""

from upsetlab.errors import (
    ConvergenceError,
    InputError,
    ModelDefinitionError,
    ReferenceDataError,
    SpecFileError,
    UpsetlabError,
    UpsetlabWarning,
)

__version__ = "0.1.0"

__all__ = [
    "ConvergenceError",
    "InputError",
    "ModelDefinitionError",
    "ReferenceDataError",
    "SpecFileError",
    "UpsetlabError",
    "UpsetlabWarning",
    "__version__",
]
