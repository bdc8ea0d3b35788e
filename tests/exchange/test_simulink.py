"""The S-function's model functions (against a stub of simstruc.h) and the .mat files.

MATLAB is not available: ``simstruc_stub/simstruc.h`` defines just the SimStruct macros the
generated S-function uses, and a C driver calls mdlInitializeSizes, mdlInitializeConditions,
mdlDerivatives and mdlOutputs; the numbers are checked against the System.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
from scipy.io import loadmat

from upsetlab.exchange.codegen import compile_program
from upsetlab.exchange.simulink import export_mat, export_simulink

STUB = Path(__file__).parent / "simstruc_stub"

DRIVER = r"""
#include <stdio.h>
#include "NAME_sfun.c"
int main(void) {
  static double x[NX], dx[NX], u[NU], y0[NX], y1[NY], p[NP];
  const real_T* uptr[NU];
  mxArray pa, xa;
  SimStruct S = {0};
  int i;
  for (i = 0; i < NU; ++i) { if (scanf("%lf", &u[i]) != 1) return 2; uptr[i] = &u[i]; }
  for (i = 0; i < NP; ++i) if (scanf("%lf", &p[i]) != 1) return 2;
  pa.pr = p; pa.n = NP; xa.pr = NULL; xa.n = 0;  /* x0 = [] -> the exported default */
  S.params[0] = &pa; S.params[1] = &xa; S.nparams_given = 2;
  S.x = x; S.dx = dx; S.uptrs = uptr; S.y[0] = y0; S.y[1] = y1;
  mdlInitializeSizes(&S);
  if (S.error) { printf("error %s\n", S.error); return 1; }
  printf("sizes %d %d %d %d %d\n", S.ncont, S.in_width[0], S.out_width[0], S.out_width[1],
         S.nparams_expected);
  mdlInitializeConditions(&S);
  mdlDerivatives(&S);
  mdlOutputs(&S, 0);
  printf("x"); for (i = 0; i < NX; ++i) printf(" %.17g", x[i]); printf("\n");
  printf("dx"); for (i = 0; i < NX; ++i) printf(" %.17g", dx[i]); printf("\n");
  printf("y"); for (i = 0; i < NY; ++i) printf(" %.17g", y1[i]); printf("\n");
  return 0;
}
"""


def test_sfunction_model_functions_equal_the_system(f16, f16_start, tmp_path):
    s = f16.sim
    x0, u0 = f16_start
    code = export_simulink(s, tmp_path, "f16", x0=x0)
    assert (tmp_path / "setup_f16.m").is_file() and "mex(" in (tmp_path / "setup_f16.m").read_text()
    assert "f16_p = [" in (tmp_path / "f16_params.m").read_text()
    drv = tmp_path / "drv.c"
    drv.write_text(
        f"#define UPSETLAB_SFUN_STUB\n#define NX {s.nx}\n#define NU {s.nu}\n#define NP {s.n_p}\n"
        f"#define NY {len(s.outputs)}\n" + DRIVER.replace("NAME", "f16")
    )
    exe = compile_program([drv, code.source], tmp_path / "drv", include=[STUB, tmp_path], opt="-O0")
    u = s.vector("u", u0)
    p = s.param_vector({"mass": 600.0})  # a dialog parameter that differs from the nominal
    text = " ".join(repr(float(v)) for v in [*u, *p])
    run = subprocess.run([str(exe)], input=text, capture_output=True, text=True, check=True)
    rows = {ln.split()[0]: ln.split()[1:] for ln in run.stdout.splitlines()}
    assert [int(v) for v in rows["sizes"]] == [s.nx, s.nu, s.nx, len(s.outputs), 2]
    x = np.array(rows["x"], dtype=float)
    assert np.array_equal(x, s.vector("x", x0))
    # the generated functions are the System's (1e-12 relative, as for the C code)
    fx = s.f(x, u, p)
    assert np.max(np.abs(np.array(rows["dx"], float) - fx) / (1 + np.abs(fx))) < 1e-12
    y = s.output_vector(x, u, p)
    assert np.max(np.abs(np.array(rows["y"], float) - y) / (1 + np.abs(y))) < 1e-12
    assert abs(fx[s.index_x["u"]] - s.f(x, u)[s.index_x["u"]]) > 1e-6  # p reached the model


def test_mat_file_of_params_trims_linear_and_lpv(f16, tmp_path):
    from upsetlab.analysis.linear import linearize
    from upsetlab.analysis.lpv import lpv_family
    from upsetlab.analysis.motions import level
    from upsetlab.analysis.trim import trim

    trims = [trim(f16, level(V, altitude=10000.0)) for V in (500.0, 600.0)]
    assert all(t.converged for t in trims)
    lin = [linearize(f16, *t.point) for t in trims]
    fam = lpv_family(f16, trims)
    path = export_mat(tmp_path / "f16.mat", system=f16.steady, trims=trims, linear=lin, lpv=fam,
                      gains={"K": np.arange(6.0).reshape(2, 3)})  # fmt: skip
    m = loadmat(path, squeeze_me=True, struct_as_record=False)
    assert np.allclose(m["params"].nominal, f16.steady.nominal, rtol=0, atol=0)
    assert list(m["params"].names) == list(f16.steady.params)
    assert np.array_equal(m["linear"][1].A, lin[1].A)
    assert np.array_equal(m["lpv"].A[:, :, 0], np.asarray(fam.A)[0])
    assert m["trims"][0].x.tolist() == list(trims[0].state.values())
    assert np.array_equal(m["gains"].K, np.arange(6.0).reshape(2, 3))
