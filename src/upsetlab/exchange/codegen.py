"""Standalone C code of a system: ``f``, outputs and their Jacobians (CasADi code generation).

:func:`generate_c` writes, for any object with the System interface (names ``states``,
``controls``, ``params``, ``outputs``, a ``nominal`` parameter vector and the CasADi functions
of ``(x, u, p)``, see :func:`system_functions`):

* ``<name>.c`` / ``<name>.h`` - CasADi's generated functions ``<name>_f``, ``<name>_y``,
  ``<name>_fjac`` (f, A, B) and ``<name>_yjac`` (y, C, D), plus plain wrappers
  ``<name>_eval_f(x, u, p, xdot)`` etc. that take dense arrays (Jacobians column-major) and keep
  their work arrays on the stack (re-entrant);
* ``<name>_driver.c`` - a small program that reads ``x u p`` from standard input and prints
  ``f``, ``y``, ``A``, ``B``, ``C``, ``D``;
* the dimensions, names and nominal parameters as macros and ``static const`` arrays.

The C is C99 with only ``<math.h>`` (and ``<string.h>``); compile with e.g.
``cc -O2 -fPIC -shared <name>.c -o lib<name>.so -lm``.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np

from upsetlab.errors import InputError

#: The functions every generated model provides, and their outputs.
FUNCTIONS = {"f": ("xdot",), "y": ("y",), "fjac": ("f", "A", "B"), "yjac": ("y", "C", "D")}


def c_identifier(name: str) -> str:
    """``name`` as a C identifier (letters, digits, ``_``; not starting with a digit)."""
    s = re.sub(r"[^0-9A-Za-z_]", "_", name)
    if not s or s[0].isdigit():
        s = "m_" + s
    return s


def system_functions(system: Any) -> dict[str, ca.Function]:
    """CasADi functions ``f, y, fjac, yjac`` of ``(x, u, p)`` of a system.

    Accepts an object with ``casadi_functions()`` (returning at least ``f`` and ``y``) or one
    with the symbols ``x_sym, u_sym, p_sym`` and expressions ``f_expr, y_expr``
    (:class:`upsetlab.model.compiled.System`, closed loops built the same way).

    Raises
    ------
    InputError
        If the object offers neither.
    """
    if hasattr(system, "casadi_functions"):
        base = dict(system.casadi_functions())
        x, u, p = (ca.SX.sym(n, base["f"].size1_in(i)) for i, n in enumerate("xup"))
        f = base["f"](x, u, p)
        y = base["y"](x, u, p)
    elif all(hasattr(system, a) for a in ("x_sym", "u_sym", "p_sym", "f_expr", "y_expr")):
        x, u, p, f, y = system.x_sym, system.u_sym, system.p_sym, system.f_expr, system.y_expr
    else:
        raise InputError(
            f"system: {type(system).__name__} has neither casadi_functions() nor "
            "x_sym/u_sym/p_sym/f_expr/y_expr (expected an object with the System interface)"
        )
    d = ca.densify
    return {
        "f": ca.Function("f", [x, u, p], [f], ["x", "u", "p"], ["xdot"]),
        "y": ca.Function("y", [x, u, p], [y], ["x", "u", "p"], ["y"]),
        "fjac": ca.Function(
            "fjac", [x, u, p], [f, d(ca.jacobian(f, x)), d(ca.jacobian(f, u))],
            ["x", "u", "p"], ["f", "A", "B"],
        ),
        "yjac": ca.Function(
            "yjac", [x, u, p], [y, d(ca.jacobian(y, x)), d(ca.jacobian(y, u))],
            ["x", "u", "p"], ["y", "C", "D"],
        ),
    }  # fmt: skip


@dataclass
class CCode:
    """Files of a generated C model.

    Attributes
    ----------
    name
        C prefix of every symbol.
    directory
        Where the files are.
    source, header, driver
        Paths of ``<name>.c``, ``<name>.h`` and ``<name>_driver.c``.
    states, controls, params, outputs
        Names in vector order.
    nominal
        Nominal parameters.
    work
        ``{function: (n_iw, n_w, n_arg, n_res)}`` work-array sizes.
    """

    name: str
    directory: Path
    source: Path
    header: Path
    driver: Path | None
    states: tuple[str, ...]
    controls: tuple[str, ...]
    params: tuple[str, ...]
    outputs: tuple[str, ...]
    nominal: np.ndarray
    work: dict[str, tuple[int, int, int, int]] = field(default_factory=dict)

    @property
    def files(self) -> list[Path]:
        return [p for p in (self.source, self.header, self.driver) if p is not None]

    def to_dict(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "directory": str(self.directory),
            "files": [str(p) for p in self.files],
            "nx": len(self.states),
            "nu": len(self.controls),
            "np": len(self.params),
            "ny": len(self.outputs),
        }


def _c_strings(names: Sequence[str]) -> str:
    return ", ".join('"' + n.replace("\\", "\\\\").replace('"', '\\"') + '"' for n in names)


def _c_doubles(values: Sequence[float]) -> str:
    return ", ".join(repr(float(v)) for v in values) or "0.0"


def generate_c(
    system: Any,
    out_dir: str | Path,
    name: str = "model",
    *,
    driver: bool = True,
) -> CCode:
    """Write the C code of ``system`` into ``out_dir``.

    Parameters
    ----------
    system
        A :class:`~upsetlab.model.compiled.System` (``model.sim`` or ``model.steady``) or any
        object with the same interface (see :func:`system_functions`).
    out_dir
        Directory (created).
    name
        Prefix of the C symbols and file names (made a C identifier).
    driver
        Also write ``<name>_driver.c``.

    Returns
    -------
    CCode
    """
    name = c_identifier(name)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    funs = system_functions(system)
    states, controls = tuple(system.states), tuple(system.controls)
    params, outputs = tuple(system.params), tuple(system.outputs)
    nominal = np.asarray(system.nominal, dtype=float)
    cg = ca.CodeGenerator(f"{name}_casadi.c", {"with_header": True, "casadi_real": "double"})
    renamed = {}
    for key, fn in funs.items():
        ins = fn.sx_in()
        g = ca.Function(f"{name}_{key}", ins, fn.call(ins), fn.name_in(), fn.name_out())
        renamed[key] = g
        cg.add(g)
    # CodeGenerator writes into the working directory of the given prefix
    cg.generate(str(out) + "/")
    work = {}
    for key, g in renamed.items():
        work[key] = (int(g.sz_iw()), int(g.sz_w()), int(g.sz_arg()), int(g.sz_res()))
    nx, nu, n_p, ny = len(states), len(controls), len(params), len(outputs)
    N = name.upper()
    header = [
        f"/* {name}.h - generated by upsetlab.exchange.codegen: model functions of (x, u, p). */",
        f"#ifndef {N}_H",
        f"#define {N}_H",
        "#ifdef __cplusplus",
        'extern "C" {',
        "#endif",
        f"#define {N}_NX {nx}",
        f"#define {N}_NU {nu}",
        f"#define {N}_NP {n_p}",
        f"#define {N}_NY {ny}",
        f"extern const char* const {name}_state_names[{max(nx, 1)}];",
        f"extern const char* const {name}_control_names[{max(nu, 1)}];",
        f"extern const char* const {name}_param_names[{max(n_p, 1)}];",
        f"extern const char* const {name}_output_names[{max(ny, 1)}];",
        f"extern const double {name}_param_nominal[{max(n_p, 1)}];",
        "/* Each returns 0 on success. Matrices are dense, column-major (Fortran order). */",
        f"int {name}_eval_f(const double* x, const double* u, const double* p, double* xdot);",
        f"int {name}_eval_y(const double* x, const double* u, const double* p, double* y);",
        f"int {name}_eval_fjac(const double* x, const double* u, const double* p,",
        "                      double* f, double* A, double* B);",
        f"int {name}_eval_yjac(const double* x, const double* u, const double* p,",
        "                      double* y, double* C, double* D);",
        "#ifdef __cplusplus",
        "}",
        "#endif",
        f"#endif /* {N}_H */",
        "",
    ]
    (out / f"{name}.h").write_text("\n".join(header), encoding="utf-8")
    body = [
        f"/* {name}.c - generated by upsetlab.exchange.codegen. */",
        f'#include "{name}.h"',
        f'#include "{name}_casadi.c"',
        "",
        f"const char* const {name}_state_names[{max(nx, 1)}] = {{{_c_strings(states) or '0'}}};",
        f"const char* const {name}_control_names[{max(nu, 1)}] = "
        f"{{{_c_strings(controls) or '0'}}};",
        f"const char* const {name}_param_names[{max(n_p, 1)}] = {{{_c_strings(params) or '0'}}};",
        f"const char* const {name}_output_names[{max(ny, 1)}] = {{{_c_strings(outputs) or '0'}}};",
        f"const double {name}_param_nominal[{max(n_p, 1)}] = {{{_c_doubles(nominal)}}};",
        "",
    ]
    sigs = {
        "f": ("double* xdot", ["xdot"]),
        "y": ("double* y", ["y"]),
        "fjac": ("double* f, double* A, double* B", ["f", "A", "B"]),
        "yjac": ("double* y, double* C, double* D", ["y", "C", "D"]),
    }
    for key, (sig, res) in sigs.items():
        niw, nw, narg, nres = work[key]
        body += [
            f"int {name}_eval_{key}(const double* x, const double* u, const double* p, {sig}) {{",
            f"  const casadi_real* arg[{max(narg, 3)}];",
            f"  casadi_real* res[{max(nres, len(res))}];",
            f"  casadi_int iw[{max(niw, 1)}];",
            f"  casadi_real w[{max(nw, 1)}];",
            "  arg[0] = x; arg[1] = u; arg[2] = p;",
            *[f"  res[{i}] = {r};" for i, r in enumerate(res)],
            f"  return {name}_{key}(arg, res, iw, w, 0);",
            "}",
            "",
        ]
    (out / f"{name}.c").write_text("\n".join(body), encoding="utf-8")
    drv = None
    if driver:
        drv = out / f"{name}_driver.c"
        drv.write_text(_driver_source(name), encoding="utf-8")
    return CCode(
        name=name, directory=out, source=out / f"{name}.c", header=out / f"{name}.h",
        driver=drv, states=states, controls=controls, params=params, outputs=outputs,
        nominal=nominal, work=work,
    )  # fmt: skip


def _driver_source(name: str) -> str:
    N = name.upper()
    return f"""/* {name}_driver.c - reads x (NX), u (NU), p (NP) numbers from stdin (p optional:
   nominal if absent) and prints f, y, A, B, C, D, one vector or column-major matrix a line. */
#include <stdio.h>
#include "{name}.h"

static void print_vec(const char* label, const double* v, int n) {{
  int i;
  printf("%s", label);
  for (i = 0; i < n; ++i) printf(" %.17g", v[i]);
  printf("\\n");
}}

int main(void) {{
  double x[{N}_NX + 1], u[{N}_NU + 1], p[{N}_NP + 1];
  double f[{N}_NX + 1], y[{N}_NY + 1];
  static double A[{N}_NX * {N}_NX + 1], B[{N}_NX * {N}_NU + 1];
  static double C[{N}_NY * {N}_NX + 1], D[{N}_NY * {N}_NU + 1];
  int i;
  for (i = 0; i < {N}_NX; ++i)
    if (scanf("%lf", &x[i]) != 1) {{ fprintf(stderr, "need x\\n"); return 2; }}
  for (i = 0; i < {N}_NU; ++i)
    if (scanf("%lf", &u[i]) != 1) {{ fprintf(stderr, "need u\\n"); return 2; }}
  for (i = 0; i < {N}_NP; ++i) if (scanf("%lf", &p[i]) != 1) p[i] = {name}_param_nominal[i];
  if ({name}_eval_fjac(x, u, p, f, A, B)) return 1;
  if ({name}_eval_yjac(x, u, p, y, C, D)) return 1;
  print_vec("f", f, {N}_NX);
  print_vec("y", y, {N}_NY);
  print_vec("A", A, {N}_NX * {N}_NX);
  print_vec("B", B, {N}_NX * {N}_NU);
  print_vec("C", C, {N}_NY * {N}_NX);
  print_vec("D", D, {N}_NY * {N}_NU);
  return 0;
}}
"""


def compiler() -> str:
    """The system C compiler (``cc``, ``gcc`` or ``clang``).

    Raises
    ------
    InputError
        If none is on ``PATH``.
    """
    for c in ("cc", "gcc", "clang"):
        path = shutil.which(c)
        if path:
            return path
    raise InputError("C compiler: none of cc, gcc, clang is on PATH (needed to build C code)")


def compile_shared(
    sources: Sequence[Path], output: Path, include: Sequence[Path] = (), opt: str = "-O1"
) -> Path:
    """Compile C sources into a shared library with the system compiler (``opt -fPIC``).

    ``opt`` is the optimization flag (``-O0`` compiles the large Jacobian code about 3x faster;
    the numbers are the same: no fast-math at any level).
    """
    cmd = [compiler(), opt, "-fPIC", "-shared", "-std=c99", "-o", str(output)]
    cmd += [f"-I{d}" for d in include] + [str(s) for s in sources] + ["-lm"]
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode != 0:
        raise InputError(f"C compilation failed ({' '.join(cmd)}): {run.stderr.strip()[:2000]}")
    return output


def compile_program(
    sources: Sequence[Path], output: Path, include: Sequence[Path] = (), opt: str = "-O1"
) -> Path:
    """Compile C sources into an executable with the system compiler."""
    cmd = [compiler(), opt, "-std=c99", "-o", str(output)]
    cmd += [f"-I{d}" for d in include] + [str(s) for s in sources] + ["-lm"]
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode != 0:
        raise InputError(f"C compilation failed ({' '.join(cmd)}): {run.stderr.strip()[:2000]}")
    return output


class CModel:
    """A compiled C model loaded with :mod:`ctypes` (for checks against the Python system).

    Parameters
    ----------
    code
        The generated code.
    library
        Path of the shared library built from ``code.source``.
    """

    def __init__(self, code: CCode, library: Path) -> None:
        import ctypes

        self.code = code
        self.lib = ctypes.CDLL(str(library))
        dp = ctypes.POINTER(ctypes.c_double)
        self._dp = dp
        for key, n_res in (("f", 1), ("y", 1), ("fjac", 3), ("yjac", 3)):
            fn = getattr(self.lib, f"{code.name}_eval_{key}")
            fn.argtypes = [dp] * (3 + n_res)
            fn.restype = ctypes.c_int

    def _call(self, key: str, x, u, p, shapes):
        arrs = [np.ascontiguousarray(a, dtype=float) for a in (x, u, p)]
        outs = [np.zeros(int(np.prod(s))) for s in shapes]
        ptr = [a.ctypes.data_as(self._dp) for a in arrs + outs]
        rc = getattr(self.lib, f"{self.code.name}_eval_{key}")(*ptr)
        if rc != 0:
            raise InputError(f"{self.code.name}_eval_{key} returned {rc}")
        return [
            o.reshape(s, order="F") if len(s) == 2 else o for o, s in zip(outs, shapes, strict=True)
        ]

    def f(self, x, u, p):
        return self._call("f", x, u, p, [(len(self.code.states),)])[0]

    def outputs(self, x, u, p):
        return self._call("y", x, u, p, [(len(self.code.outputs),)])[0]

    def jacobians(self, x, u, p):
        nx, nu = len(self.code.states), len(self.code.controls)
        return self._call("fjac", x, u, p, [(nx,), (nx, nx), (nx, nu)])

    def output_jacobians(self, x, u, p):
        nx, nu, ny = len(self.code.states), len(self.code.controls), len(self.code.outputs)
        return self._call("yjac", x, u, p, [(ny,), (ny, nx), (ny, nu)])


__all__ = [
    "CCode", "CModel", "compile_program", "compile_shared", "c_identifier", "compiler",
    "generate_c", "system_functions",
]  # fmt: skip
