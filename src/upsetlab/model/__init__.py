"""Aircraft models: specification, equations, compiled functions, built-in aircraft."""

from upsetlab.model.compiled import CompiledModel, System, compile_model
from upsetlab.model.spec import SCHEMA_NAME, AircraftSpec

__all__ = ["SCHEMA_NAME", "AircraftSpec", "CompiledModel", "System", "compile_model"]
