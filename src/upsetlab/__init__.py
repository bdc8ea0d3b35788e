"""upsetlab: nonlinear modeling and analysis of normal and impaired aircraft.

The pipeline runs one way: an :class:`~upsetlab.model.spec.AircraftSpec` (validated data) is
assembled into equations written once over CasADi, SymPy or NumPy, compiled into a
:class:`~upsetlab.model.compiled.CompiledModel`, and analysed (simulation, trim, continuation,
bifurcation). Every analysis returns a plain result object with ``to_dict()``.

The main entry points are available from the top level (imported on first use, so that
``import upsetlab`` stays light)::

    import upsetlab as ul

    gtm = ul.load_model("gtm")
    tr = ul.trim(gtm, ul.level(100.0))
    branch = ul.continue_trim(gtm, ul.level(100.0), "V", (40.0, 100.0), direction=-1)
"""

from importlib import import_module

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

#: Public name -> module it lives in (loaded on first attribute access, PEP 562).
_LAZY = {
    "AircraftSpec": "upsetlab.model.spec",
    "CompiledModel": "upsetlab.model.compiled",
    "compile_model": "upsetlab.model.compiled",
    "load_model": "upsetlab.catalog",
    "load_spec": "upsetlab.catalog",
    "simulate": "upsetlab.sim.simulate",
    "SimulationResult": "upsetlab.sim.simulate",
    "SteadyMotion": "upsetlab.analysis.motions",
    "level": "upsetlab.analysis.motions",
    "climb": "upsetlab.analysis.motions",
    "turn": "upsetlab.analysis.motions",
    "sideslip": "upsetlab.analysis.motions",
    "trim": "upsetlab.analysis.trim",
    "TrimResult": "upsetlab.analysis.trim",
    "linearize": "upsetlab.analysis.linear",
    "LinearModel": "upsetlab.analysis.linear",
    "lpv_family": "upsetlab.analysis.lpv",
    "continuation": "upsetlab.continuation.api",
    "continuation2": "upsetlab.continuation.twopar",
    "ContinuationProblem": "upsetlab.continuation.problem",
    "ContinuationOptions": "upsetlab.continuation.options",
    "Branch": "upsetlab.continuation.branch",
    "continue_trim": "upsetlab.bifurcation.trim_branch",
    "TrimBranch": "upsetlab.bifurcation.trim_branch",
    "diagnose": "upsetlab.bifurcation.classify",
    "envelope": "upsetlab.bifurcation.envelope.api",
    "Envelope": "upsetlab.bifurcation.envelope.api",
    "mof": "upsetlab.ident.mof",
    "mof_blended": "upsetlab.ident.blended",
    "MOFResult": "upsetlab.ident.mof",
    "design_regulator": "upsetlab.control.design",
    "closed_loop": "upsetlab.control.closed_loop",
    "Failure": "upsetlab.control.failure",
}


def __getattr__(name: str):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'upsetlab' has no attribute {name!r}")
    value = getattr(import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))


__all__ = [
    "ConvergenceError",
    "InputError",
    "ModelDefinitionError",
    "ReferenceDataError",
    "SpecFileError",
    "UpsetlabError",
    "UpsetlabWarning",
    "__version__",
    *sorted(_LAZY),
]
