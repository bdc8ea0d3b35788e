"""Faster C from CasADi's code generator, with the same arithmetic (:func:`specialize`).

Two rewrites of the generated source, each leaving every floating-point operation and its
order as it was, so that the compiled functions give the numbers of the CasADi virtual
machine bit for bit (``tests/test_sim_kernel.py``):

* **Linear table lookups.** CasADi generates each one as a call of its generic N-D routine
  ``casadi_interpn(res, ndim, grid, offset, values, x, lookup_mode, m, iw, w)``: a loop over the
  dimensions finds the cells (``casadi_low``) and the weights, then a loop over the ``2^ndim``
  corners (``casadi_flip``) calls ``casadi_interpn_interpolate``, which rebuilds the corner's
  coefficient and offset and adds ``m`` products. With ``ndim`` and ``m`` unknown to the
  compiler these loops run generically and dominate the steps of the table models. Each call
  becomes a call of a routine specialized to its ``(ndim, m)``: the same ``casadi_low``, the
  same weights ``alpha = (x - g[j]) / (g[j+1] - g[j])``, the corners in ``casadi_flip``'s order
  with the coefficient multiplied up in the same order, the outputs accumulated from zero in
  the same order; only the loop bounds are constants, so the compiler unrolls and vectorizes
  them (the routines ask GCC for ``-O3``: elementwise vector code does the same IEEE
  operations, and without ``-mfma`` nothing is contracted). 1.8-1.9x on the RK4 steps of
  ``gtm-tables`` and ``f16-tables``. Applied only when the source holds CasADi's routine as
  reproduced here (:data:`_GENERIC`); another CasADi version's code is left as it is.
* **Helpers that can be inlined.** CasADi's helpers (``casadi_fmax``, ``casadi_sq``, ...) are
  defined with external linkage, so in a shared library every use is a call through the PLT
  (about 80 per ``f`` of the GTM); they are made ``static``. ``casadi_fmax(x, y)`` calls the C
  library's ``fmax``; it becomes ``(x > y || y != y) ? x : y`` (and ``fmin`` the mirror image),
  which is what glibc's x86-64 ``fmax`` computes for every non-signalling input (``maxsd``:
  the second operand on ties, the other operand when one is NaN) and the value C99 requires
  elsewhere (there a tie of ``-0`` and ``+0`` may give the other zero). 1.1x on the GTM step.
"""

from __future__ import annotations

import re

#: Lines of CasADi's generic routine that the specialized one reproduces (checked verbatim).
_GENERIC = (
    "j = index[i] = casadi_low(xi, g, ng, lookup_mode[i]);",
    "alpha[i] = (xi-g[j])/(g[j+1]-g[j]);",
    "c *= alpha[i];",
    "c *= 1-alpha[i];",
    "values += (index[i]+corner[i])*ld*m;",
    "ld *= offset[i+1]-offset[i];",
    "for (i=0;i<m;++i) res[i] += c*values[i];",
    "casadi_clear(res, m);",
)

_CALL = re.compile(
    r"casadi_interpn\(res\[0\], (\d+), (casadi_c\d+), (casadi_s\d+), (casadi_c\d+), "
    r"arg\[0\], (casadi_s\d+), (\d+), iw, w\);"
)

_ROUTINE = """
/* casadi_interpn for ndim = {d}, m = {m} (upsetlab.model.ccode: same operations, same order) */
{attr}static void upsetlab_interpn_{d}_{m}(casadi_real* res, const casadi_real* grid,
    const casadi_int* offset, const casadi_real* values, const casadi_real* x,
    const casadi_int* lookup_mode) {{
  casadi_real alpha[{d}], c, xi;
  casadi_int index[{d}], i, j, k, ld, ng, bit;
  const casadi_real *g, *v;
  for (i=0; i<{d}; ++i) {{
    xi = x ? x[i] : 0;
    g = grid + offset[i];
    ng = offset[i+1]-offset[i];
    j = index[i] = casadi_low(xi, g, ng, lookup_mode[i]);
    alpha[i] = (xi-g[j])/(g[j+1]-g[j]);
  }}
  for (j=0; j<{m}; ++j) res[j] = 0;
  for (k=0; k<{corners}; ++k) {{
    c = 1;
    ld = 1;
    v = values;
    for (i=0; i<{d}; ++i) {{
      bit = (k>>i)&1;
      if (bit) {{
        c *= alpha[i];
      }} else {{
        c *= 1-alpha[i];
      }}
      v += (index[i]+bit)*ld*{m};
      ld *= offset[i+1]-offset[i];
    }}
    for (j=0; j<{m}; ++j) res[j] += c*v[j];
  }}
}}
"""

_ATTR = (
    "#if defined(__GNUC__) && !defined(__clang__)\n"
    '#define UPSETLAB_HOT __attribute__((optimize("O3")))\n'
    "#else\n"
    "#define UPSETLAB_HOT\n"
    "#endif\n"
)


_HELPER = re.compile(r"^(casadi_real|casadi_int|void) (casadi_\w+)\(", re.MULTILINE)
_FMAX = ("  return fmax(x, y);", "  return (x>y || y!=y) ? x : y;")
_FMIN = ("  return fmin(x, y);", "  return (x<y || y!=y) ? x : y;")


def specialize(src: str) -> str:
    """``src`` (C from :class:`casadi.CodeGenerator`) with both rewrites of the module
    docstring: the same arithmetic, faster."""
    src = _HELPER.sub(r"static \1 \2(", src)
    for old, new in (_FMAX, _FMIN):
        src = src.replace(old, new)
    return specialize_interpolants(src)


def specialize_interpolants(src: str) -> str:
    """``src`` (C from :class:`casadi.CodeGenerator`) with its ``casadi_interpn`` calls
    replaced by routines specialized to their dimension and output count (see the module
    docstring); unchanged when there are none or CasADi's routine is not the expected one."""
    kinds = sorted({(int(mt.group(1)), int(mt.group(6))) for mt in _CALL.finditer(src)})
    head = src.find("void casadi_interpn(")  # (static or not)
    if not kinds or head < 0 or not all(line in src for line in _GENERIC):
        return src
    end = src.find("\n}\n", head)
    if end < 0:
        return src
    end += 3
    routines = _ATTR + "".join(
        _ROUTINE.format(d=d, m=m, corners=1 << d, attr="UPSETLAB_HOT ") for d, m in kinds
    )
    body = _CALL.sub(
        lambda mt: (
            f"upsetlab_interpn_{mt.group(1)}_{mt.group(6)}(res[0], {mt.group(2)}, "
            f"{mt.group(3)}, {mt.group(4)}, arg[0], {mt.group(5)});"
        ),
        src[end:],
    )
    return src[:end] + routines + body


__all__ = ["specialize", "specialize_interpolants"]
