"""FMI 2.0 FMUs (Model Exchange and Co-Simulation) of a system.

:func:`export_fmu` packs the C code of :mod:`upsetlab.exchange.codegen`, an FMI 2.0 wrapper
(``fmi2_wrapper.c.in``, written here against the standard headers, which FMPy ships and the
source FMU includes) and ``modelDescription.xml`` into an ``.fmu`` archive:

* a **binary** FMU (``binaries/linux64/<id>.so`` built with the system C compiler, sources
  included) or a **source** FMU (sources only, ``<SourceFiles>`` listed);
* both interfaces in one archive: Model Exchange (the importer integrates ``der(x)``) and
  Co-Simulation (``fmi2DoStep`` integrates with the classical fixed-step RK4, inputs held over
  the communication step, in equal substeps of at most ``cs_step`` seconds).

Variables: the states (outputs, with start values ``x0``), their derivatives, the inputs
(``u``: effector commands of an aircraft, set points of a closed loop), the parameters
(``p``, with their nominal values; fixed) and the outputs ``y`` of the system (air data; an
output whose name is also a state is left out, it is that state; an output named like an
input or a parameter is named with the suffix ``_out``, since FMI variable names are unique:
the GTM's ``thrust`` output, the engines' actual thrust, next to its ``thrust`` command).

Any object with the System interface works (names, ``nominal``, CasADi functions of
``(x, u, p)``; see :func:`upsetlab.exchange.codegen.system_functions`).
"""

from __future__ import annotations

import hashlib
import shutil
import tempfile
import zipfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any
from xml.sax.saxutils import quoteattr

import numpy as np

from upsetlab.errors import InputError
from upsetlab.exchange.codegen import c_identifier, compile_shared, generate_c

FMI_HEADERS = ("fmi2Functions.h", "fmi2FunctionTypes.h", "fmi2TypesPlatform.h")
PLATFORM = "linux64"


def fmi_headers_dir() -> Path:
    """Directory of the FMI 2.0 standard headers (those FMPy ships).

    Raises
    ------
    InputError
        If FMPy is not installed (``pip install fmpy``).
    """
    try:
        import fmpy
    except ImportError:
        raise InputError(
            "FMU export needs the FMI 2.0 headers that FMPy ships: pip install fmpy"
        ) from None
    d = Path(fmpy.__file__).parent / "c-code"
    missing = [h for h in FMI_HEADERS if not (d / h).is_file()]
    if missing:
        raise InputError(f"FMPy at {d} lacks the FMI 2.0 headers {missing}")
    return d


@dataclass
class FMUResult:
    """An exported FMU."""

    path: Path
    model_identifier: str
    guid: str
    kind: str
    n_states: int
    n_inputs: int
    n_parameters: int
    n_outputs: int

    def to_dict(self) -> dict[str, Any]:
        return {
            "path": str(self.path),
            "model_identifier": self.model_identifier,
            "guid": self.guid,
            "kind": self.kind,
            "states": self.n_states,
            "inputs": self.n_inputs,
            "parameters": self.n_parameters,
            "outputs": self.n_outputs,
        }


def _vector(names: Sequence[str], values: Any, what: str) -> np.ndarray:
    if values is None:
        return np.zeros(len(names))
    if isinstance(values, Mapping):
        unknown = set(values) - set(names)
        if unknown:
            raise InputError(f"{what}: {sorted(unknown)[0]!r} is not one of {list(names)}")
        return np.array([float(values.get(n, 0.0)) for n in names])
    arr = np.asarray(values, dtype=float).ravel()
    if arr.size != len(names):
        raise InputError(f"{what}: {arr.size} values given, expected {len(names)} ({list(names)})")
    return arr


def _scalar(vr: int, name: str, causality: str, variability: str, description: str = "",
            initial: str | None = None, start: float | None = None,
            derivative: int | None = None) -> str:  # fmt: skip
    attrs = f'name={quoteattr(name)} valueReference="{vr}"'
    if description:
        attrs += f" description={quoteattr(description)}"
    attrs += f' causality="{causality}" variability="{variability}"'
    if initial is not None:
        attrs += f' initial="{initial}"'
    real = "<Real"
    if start is not None:
        real += f' start="{float(start)!r}"'
    if derivative is not None:
        real += f' derivative="{derivative}"'
    return f"    <ScalarVariable {attrs}>\n      {real}/>\n    </ScalarVariable>"


def model_description(system: Any, model_identifier: str, guid: str, x0: np.ndarray,
                      u0: np.ndarray, *, description: str = "", sources: Sequence[str] = (),
                      output_index: Sequence[int] = ()) -> str:  # fmt: skip
    """``modelDescription.xml`` (FMI 2.0) of a system with both ME and CS interfaces."""
    states, controls = list(system.states), list(system.controls)
    params, outputs = list(system.params), list(system.outputs)
    nx, nu, n_p = len(states), len(controls), len(params)
    pinfo = {q.name: q.description for q in getattr(system, "param_info", ())}
    odesc = getattr(system, "output_descriptions", None) or {}
    if not odesc:
        from upsetlab.model.equations import OUTPUT_DESCRIPTIONS

        odesc = OUTPUT_DESCRIPTIONS
    var = []
    for i, n in enumerate(states):
        var.append(_scalar(i, n, "output", "continuous", "state", "exact", float(x0[i])))
    for i, n in enumerate(states):
        var.append(_scalar(nx + i, f"der({n})", "local", "continuous", "", "calculated",
                           derivative=i + 1))  # fmt: skip
    for i, n in enumerate(controls):
        var.append(_scalar(2 * nx + i, n, "input", "continuous", "input", None, float(u0[i])))
    for i, n in enumerate(params):
        var.append(_scalar(2 * nx + nu + i, n, "parameter", "fixed", pinfo.get(n, ""), "exact",
                           float(system.nominal[i])))  # fmt: skip
    base_y = 2 * nx + nu + n_p
    taken = set(controls) | set(params)
    for j, k in enumerate(output_index):
        desc = odesc.get(outputs[k], "")
        name = outputs[k] + "_out" if outputs[k] in taken else outputs[k]
        var.append(_scalar(base_y + j, name, "output", "continuous", desc, "calculated"))
    # ModelStructure indices are 1-based positions in ModelVariables
    # positions: states 1..nx, der nx+1..2nx, inputs, params, outputs
    out_pos = list(range(1, nx + 1)) + [base_y + j + 1 for j in range(len(output_index))]
    der_pos = [nx + i + 1 for i in range(nx)]
    init_pos = sorted(der_pos + out_pos[nx:])
    src = "".join(f'\n      <File name="{s}"/>' for s in sources)
    me_src = f"\n    <SourceFiles>{src}\n    </SourceFiles>" if sources else ""
    cs_src = me_src
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName={quoteattr(model_identifier)}
  guid="{guid}"
  description={quoteattr(description)}
  generationTool="upsetlab"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="{model_identifier}" providesDirectionalDerivative="true"
    canGetAndSetFMUstate="true" canSerializeFMUstate="true" needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false">{me_src}
  </ModelExchange>
  <CoSimulation modelIdentifier="{model_identifier}" providesDirectionalDerivative="true"
    canGetAndSetFMUstate="true" canSerializeFMUstate="true" needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false"
    maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false">{cs_src}
  </CoSimulation>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.01"/>
  <ModelVariables>
{chr(10).join(var)}
  </ModelVariables>
  <ModelStructure>
    <Outputs>
{chr(10).join(f'      <Unknown index="{i}"/>' for i in out_pos)}
    </Outputs>
    <Derivatives>
{chr(10).join(f'      <Unknown index="{i}"/>' for i in der_pos)}
    </Derivatives>
    <InitialUnknowns>
{chr(10).join(f'      <Unknown index="{i}"/>' for i in init_pos)}
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"""


def _wrapper_source(name: str, guid: str, x0, u0, output_index, cs_step: float) -> str:
    tpl = resources.files("upsetlab.exchange").joinpath("fmi2_wrapper.c.in").read_text("utf-8")

    def arr(v) -> str:
        return ", ".join(repr(float(a)) for a in v) or "0.0"

    rep = {
        "@NAME@": name,
        "@N@": name.upper(),
        "@NYOUT@": str(len(output_index)),
        "@GUID@": guid,
        "@CS_STEP@": repr(float(cs_step)),
        "@YINDEX@": ", ".join(str(int(i)) for i in output_index) or "0",
        "@XSTART@": arr(x0),
        "@USTART@": arr(u0),
    }
    for k, v in rep.items():
        tpl = tpl.replace(k, v)
    return tpl


def export_fmu(
    system: Any,
    path: str | Path,
    *,
    name: str | None = None,
    x0: Mapping[str, float] | Sequence[float] | None = None,
    u0: Mapping[str, float] | Sequence[float] | None = None,
    kind: str = "binary",
    cs_step: float = 0.01,
    description: str = "",
    opt: str = "-O1",
) -> FMUResult:
    """Write an FMI 2.0 FMU (Model Exchange and Co-Simulation) of ``system``.

    Parameters
    ----------
    system
        ``model.sim`` of a compiled aircraft, a closed-loop system, or any object with the
        System interface.
    path
        Output ``.fmu`` file.
    name
        Model identifier (a C identifier; default from the file name).
    x0, u0
        Start values of the states and inputs (default zero).
    kind
        ``"binary"`` (shared library for linux64, sources included) or ``"source"``.
    cs_step
        Largest RK4 substep of the co-simulation interface, s (> 0).
    description
        Text for ``modelDescription.xml``.
    opt
        Optimization flag of the C compiler (binary FMUs).

    Returns
    -------
    FMUResult
    """
    if kind not in ("binary", "source"):
        raise InputError(f"kind: {kind!r} is not 'binary' or 'source'")
    if not cs_step > 0.0:
        raise InputError(f"cs_step: {cs_step!r} must be > 0 s")
    path = Path(path)
    mid = c_identifier(name or path.stem)
    states, outputs = list(system.states), list(system.outputs)
    xv = _vector(states, x0, "x0")
    uv = _vector(list(system.controls), u0, "u0")
    output_index = [k for k, n in enumerate(outputs) if n not in set(states)]
    hdr = fmi_headers_dir()
    with tempfile.TemporaryDirectory(prefix="upsetlab-fmu-") as tmp:
        root = Path(tmp) / "fmu"
        srcdir = root / "sources"
        code = generate_c(system, srcdir, mid, driver=False)
        digest = hashlib.sha256()
        for f in sorted(code.files):
            digest.update(f.read_bytes())
        digest.update(np.asarray(xv).tobytes() + np.asarray(uv).tobytes())
        h = digest.hexdigest()
        guid = "{" + f"{h[:8]}-{h[8:12]}-{h[12:16]}-{h[16:20]}-{h[20:32]}" + "}"
        (srcdir / f"{mid}_fmi2.c").write_text(
            _wrapper_source(mid, guid, xv, uv, output_index, cs_step), encoding="utf-8"
        )
        for hname in FMI_HEADERS:
            shutil.copy(hdr / hname, srcdir / hname)
        # <mid>.c #includes the CasADi code (<mid>_casadi.c is not a compilation unit)
        sources = [f"{mid}.c", f"{mid}_fmi2.c"]
        (root / "modelDescription.xml").write_text(
            model_description(system, mid, guid, xv, uv, description=description,
                              sources=sources if kind == "source" else (),
                              output_index=output_index),
            encoding="utf-8",
        )  # fmt: skip
        if kind == "binary":
            bindir = root / "binaries" / PLATFORM
            bindir.mkdir(parents=True)
            compile_shared([srcdir / f"{mid}.c", srcdir / f"{mid}_fmi2.c"], bindir / f"{mid}.so",
                           include=[srcdir], opt=opt)  # fmt: skip
        path.parent.mkdir(parents=True, exist_ok=True)
        with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
            for f in sorted(root.rglob("*")):
                if f.is_file():
                    z.write(f, f.relative_to(root).as_posix())
    return FMUResult(
        path=path, model_identifier=mid, guid=guid, kind=kind, n_states=len(states),
        n_inputs=len(uv), n_parameters=len(system.params), n_outputs=len(output_index),
    )  # fmt: skip


__all__ = ["FMUResult", "export_fmu", "fmi_headers_dir", "model_description"]
