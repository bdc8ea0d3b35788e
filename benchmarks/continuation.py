"""Continuation benchmark: special points, location error, evaluations and time per method.

Run: ``python benchmarks/continuation.py``.

Peers, run in the same process on the same problems (cusp, ab p2=17/18, lorenz, enz, pp2):

* AUTO-07p (Debian package ``auto-07p`` + gfortran).  The model files (``<name>.f90`` and
  ``c.<name>``) are our own transcriptions of the public AUTO demo problems; they are written
  into a temporary directory at run time.  Measured per branch: the end-to-end time through
  AUTO's Python CLUI (``auto-07p run.auto``) in a fresh directory (includes the Fortran compile
  and link), the same with the executable already built, the executable alone as a subprocess
  (constants on stdin), and AUTO's own "Total Time" (compute only).  Special points come from
  fort.7 (11 significant digits).
* xpplab (pip package; XPPAUT's AUTO as a shared library).  Used from this interpreter if
  importable, else from the interpreter in ``$XPPLAB_PYTHON`` or ``/tmp/xppvenv/bin/python``,
  through a small driver in a subprocess.

A missing peer (or one that fails) is reported as skipped with a note; it never fails the
benchmark.  Nothing here is a dependency of the package.
"""

from __future__ import annotations

import glob
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

from upsetlab.continuation import continuation, switch_branch
from upsetlab.continuation import examples as ex

R = ex.REFERENCE
Y3 = [1.446, 2.744, 3.11, 2.54, 1.446, 2.744]

# name, fun, y0, mu0, range, args, direction, options, {kind: reference values}
PROBLEMS = [
    ("cusp", ex.cusp, [0.0], 0.0, (-1, 1), (1.0,), 1, None, {"fold": [R["cusp"]["fold_mu"]]}),
    (
        "ab p2=17",
        ex.ab,
        [0, 0],
        0.0,
        (0, 0.25),
        (17.0, 3.0),
        1,
        None,
        {"fold": R["ab17"]["fold"], "hopf": R["ab17"]["hopf"]},
    ),
    (
        "ab p2=18",
        ex.ab,
        [0, 0],
        0.0,
        (0, 0.25),
        (18.0, 3.0),
        1,
        None,
        {"fold": R["ab18"]["fold"], "hopf": R["ab18"]["hopf"]},
    ),
    ("lorenz", ex.lorenz, [0, 0, 0], 0.5, (0, 30), (), 1, None, {"branch-point": [1.0]}),
    (
        "bratu N=51",
        ex.bratu_fd,
        np.zeros(49),
        0.0,
        (0, 4),
        (),
        1,
        {"max_steps": 120},
        {"fold": [R["bratu51"]["fold"]]},
    ),
    (
        "enz",
        ex.enz,
        [0, 0],
        0.0,
        (0, 40),
        (),
        1,
        {"ds_max": 1.0},
        {"fold": R["enz"]["fold_sym"], "branch-point": R["enz"]["bp_sym"]},
    ),
    ("pp2", ex.pp2, [0, 0], 0.0, (0, 1), (), 1, None, {"branch-point": [0.6]}),
    (
        "brusselator3",
        ex.brusselator3,
        Y3,
        1.435,
        (0, 2),
        (),
        -1,
        {"max_steps": 400},
        {"fold": R["brusselator3"]["fold"]},
    ),
]


def err(found: list[float], ref: list[float], tol: float = 1e-6) -> tuple[int, float]:
    n, worst = 0, 0.0
    for r in ref:
        d = min((abs(f - r) / abs(r) for f in found), default=np.inf)
        if d < tol:
            n += 1
            worst = max(worst, d)
    return n, worst


# --------------------------------------------------------------------------------------------
# Peers: AUTO-07p and xpplab on the same problems
# --------------------------------------------------------------------------------------------

PEER_TOL = 1e-4  # peers locate special points to about EPSS=1e-5, so match more loosely
PEER_REPS = 5  # best of this many runs of the executable / of the in-process xpplab call
CLUI_REPS = 3  # best of this many warm runs through AUTO's Python CLUI

# AUTO-07p equation file: our transcription of the public demo problems (same equations as
# upsetlab.continuation.examples).  {func} and {stpnt} are filled in per model.
F90 = """\
SUBROUTINE FUNC(NDIM,U,ICP,PAR,IJAC,F,DFDU,DFDP)
  IMPLICIT NONE
  INTEGER, INTENT(IN) :: NDIM, ICP(*), IJAC
  DOUBLE PRECISION, INTENT(IN) :: U(NDIM), PAR(*)
  DOUBLE PRECISION, INTENT(OUT) :: F(NDIM)
  DOUBLE PRECISION, INTENT(INOUT) :: DFDU(NDIM,NDIM), DFDP(NDIM,*)
{func}
END SUBROUTINE FUNC

SUBROUTINE STPNT(NDIM,U,PAR,T)
  IMPLICIT NONE
  INTEGER, INTENT(IN) :: NDIM
  DOUBLE PRECISION, INTENT(INOUT) :: U(NDIM), PAR(*)
  DOUBLE PRECISION, INTENT(IN) :: T
  U(1:NDIM) = 0.0D0
{stpnt}
END SUBROUTINE STPNT

SUBROUTINE BCND
END SUBROUTINE BCND

SUBROUTINE ICND
END SUBROUTINE ICND

SUBROUTINE FOPT
END SUBROUTINE FOPT

SUBROUTINE PVLS
END SUBROUTINE PVLS
"""

# model: (NDIM, FUNC body lines, XPPAUT .ode text)
MODELS = {
    "cusp": (
        1,
        ["F(1) = PAR(2) + PAR(1)*U(1) - U(1)**3"],
        "par lam=1, mu=0\nx'=mu+lam*x-x^3\ninit x=0\ndone\n",
    ),
    "ab": (
        2,
        [
            "F(1) = -U(1) + PAR(1)*(1-U(1))*EXP(U(2))",
            "F(2) = -U(2) + PAR(1)*PAR(2)*(1-U(1))*EXP(U(2)) - PAR(3)*U(2)",
        ],
        "par p1=0, p2=17, p3=3\n"
        "u1'=-u1+p1*(1-u1)*exp(u2)\n"
        "u2'=-u2+p1*p2*(1-u1)*exp(u2)-p3*u2\n"
        "init u1=0, u2=0\ndone\n",
    ),
    "lrz": (
        3,
        [
            "F(1) = PAR(2)*(U(2)-U(1))",
            "F(2) = PAR(1)*U(1) - U(2) - U(1)*U(3)",
            "F(3) = U(1)*U(2) - PAR(3)*U(3)",
        ],
        "par rho=0.5, sigma=10, beta=2.6666666666666665\n"
        "x'=sigma*(y-x)\ny'=rho*x-y-x*z\nz'=x*y-beta*z\n"
        "init x=0, y=0, z=0\ndone\n",
    ),
    "enz": (
        2,
        [
            "F(1) = (PAR(1)-U(1)) + (U(2)-U(1)) - PAR(3)*U(1)/(1+U(1)+PAR(4)*U(1)**2)",
            "F(2) = (PAR(1)+PAR(2)-U(2)) + (U(1)-U(2)) - PAR(3)*U(2)/(1+U(2)+PAR(4)*U(2)**2)",
        ],
        "par s0=0, mu=0, rho=100, kappa=1\n"
        "s1'=(s0-s1)+(s2-s1)-rho*s1/(1+s1+kappa*s1^2)\n"
        "s2'=(s0+mu-s2)+(s1-s2)-rho*s2/(1+s2+kappa*s2^2)\n"
        "init s1=0, s2=0\ndone\n",
    ),
    "pp2": (
        2,
        [
            "F(1) = PAR(2)*U(1)*(1-U(1)) - U(1)*U(2) - PAR(1)*(1-EXP(-PAR(3)*U(1)))",
            "F(2) = -U(2) + PAR(4)*U(1)*U(2)",
        ],
        "par p1=0, p2=3, p3=5, p4=3\n"
        "u1'=p2*u1*(1-u1)-u1*u2-p1*(1-exp(-p3*u1))\n"
        "u2'=-u2+p4*u1*u2\n"
        "init u1=0, u2=0\ndone\n",
    ),
}

# problem (as in PROBLEMS), model, AUTO PAR (ICP=[1] is the free one except for cusp),
# free-parameter index, UZSTOP values, DSMAX, xpplab parameter name and starting values
PEER_RUNS = [
    ("cusp", "cusp", {1: 1.0, 2: 0.0}, 2, [-1.0, 1.0], 0.05, "mu", {"lam": 1.0, "mu": 0.0}),
    ("ab p2=17", "ab", {1: 0.0, 2: 17.0, 3: 3.0}, 1, [0.25], 0.05, "p1", {"p1": 0.0, "p2": 17.0}),
    ("ab p2=18", "ab", {1: 0.0, 2: 18.0, 3: 3.0}, 1, [0.25], 0.05, "p1", {"p1": 0.0, "p2": 18.0}),
    ("lorenz", "lrz", {1: 0.5, 2: 10.0, 3: 8 / 3}, 1, [0.0, 30.0], 0.05, "rho", {"rho": 0.5}),
    ("enz", "enz", {1: 0.0, 2: 0.0, 3: 100.0, 4: 1.0}, 1, [40.0], 1.0, "s0", {"s0": 0.0}),
    ("pp2", "pp2", {1: 0.0, 2: 3.0, 3: 5.0, 4: 3.0}, 1, [1.0], 0.05, "p1", {"p1": 0.0}),
]

AUTO_TYPES = {1: "BP", 2: "LP", 3: "HB", -4: "UZ", 9: "EP", -9: "MX"}
KINDS = {"BP": "branch-point", "LP": "fold", "HB": "hopf"}


def auto_sources(model: str, par: dict[int, float]) -> str:
    _, func, _ = MODELS[model]
    stpnt = [f"  PAR({i}) = {float(v)!r}D0" for i, v in sorted(par.items())]
    return F90.format(func="\n".join("  " + line for line in func), stpnt="\n".join(stpnt))


def auto_constants(model: str, par: dict[int, float], icp: int, uz: list[float], dsmax: float):
    """c.<model> in AUTO-07p's keyword format, with the ab demo's numerical constants."""
    ndim = MODELS[model][0]
    return (
        f"NDIM = {ndim}, IPS = 1, IRS = 0, ILP = 1\n"
        f"ICP = [{icp}]\n"
        "NTST = 50, NCOL = 4, IAD = 3, ISP = 1, ISW = 1, IPLT = 0, NBC = 0, NINT = 0\n"
        "NMX = 2000, NPR = 2000, MXBF = 0, IID = 2, ITMX = 8, ITNW = 5, NWTN = 3, JAC = 0\n"
        "EPSL = 1e-07, EPSU = 1e-07, EPSS = 1e-05\n"
        f"DS = 0.01, DSMIN = 0.001, DSMAX = {dsmax!r}, IADS = 1\n"
        f"NPAR = {max(par)}\n"
        f"PAR = {{{', '.join(f'{i}: {float(v)!r}' for i, v in sorted(par.items()))}}}\n"
        f"UZSTOP = {{{icp}: {[float(u) for u in uz]!r}}}\n"
    )


def parse_fort7(path: str) -> tuple[int, list[tuple[str, float]], tuple[str, float] | None]:
    """Points, special points (type, free parameter) and last point of the first branch."""
    npts, special, last, branch = 0, [], None, None
    with open(path) as fh:
        for line in fh:
            tok = line.split()
            if len(tok) < 5 or tok[0] == "0":
                continue
            try:
                br, ity, val = int(tok[0]), int(tok[2]), float(tok[4])
            except ValueError:
                continue
            branch = br if branch is None else branch
            if br != branch:
                break
            npts += 1
            last = (AUTO_TYPES.get(ity, str(ity)), val)
            if AUTO_TYPES.get(ity) in KINDS:
                special.append((AUTO_TYPES[ity], val))
    return npts, special, last


def score(
    special: list[tuple[str, float]], refs: dict[str, list[float]]
) -> tuple[int, int, float, int]:
    """found, number of references, worst relative error, unmatched (extra) points."""
    nf = nr = extra = 0
    worst = 0.0
    for typ, kind in KINDS.items():
        found = [v for t, v in special if t == typ]
        ref = refs.get(kind, [])
        k, w = err(found, ref, PEER_TOL)
        nf, nr, worst = nf + k, nr + len(ref), max(worst, w)
        extra += sum(1 for v in found if not any(abs(v - r) <= PEER_TOL * abs(r) for r in ref))
    return nf, nr, worst, extra


def auto_setup() -> tuple[list[str] | None, dict[str, str], str]:
    """Command that runs an AUTO CLUI script, its environment, and a note."""
    auto_dir = os.environ.get("AUTO_DIR") or "/usr/lib/auto-07p"
    clui = os.path.join(auto_dir, "python", "auto", "interactiveBindings.py")
    if not os.path.isfile(clui) or not glob.glob(os.path.join(auto_dir, "lib", "*.o")):
        return None, {}, "not installed (apt-get install -y auto-07p gfortran); skipped"
    if not shutil.which("gfortran"):
        return None, {}, "installed but gfortran is missing (apt-get install -y gfortran); skipped"
    entry = shutil.which("auto-07p")
    python3 = shutil.which("python3") or sys.executable
    cmd = [entry] if entry else [python3, clui]
    return cmd, dict(os.environ, AUTO_DIR=auto_dir), f"AUTO_DIR={auto_dir}, CLUI: {cmd[0]}"


def write_auto_run(d: str, run: tuple) -> str:
    """Write the Fortran model, its constants file and a CLUI script of one peer run into
    folder ``d``; returns the constants file's path (the executable's standard input)."""
    _, model, par, icp, uz, dsmax = run[:6]
    with open(os.path.join(d, f"{model}.f90"), "w") as fh:
        fh.write(auto_sources(model, par))
    cfile = os.path.join(d, f"c.{model}")
    with open(cfile, "w") as fh:
        fh.write(auto_constants(model, par, icp, uz, dsmax))
    with open(os.path.join(d, "run.auto"), "w") as fh:
        fh.write(f"run(e='{model}', c='{model}')\n")
    return cfile


def run_auto(cmd: list[str], env: dict[str, str], run: tuple, refs: dict) -> dict:
    model = run[1]
    with tempfile.TemporaryDirectory(prefix=f"upsetlab_auto_{model}_") as d:
        cfile = write_auto_run(d, run)

        def clui() -> float:
            t = time.perf_counter()
            p = subprocess.run(
                cmd + ["run.auto"], cwd=d, env=env, capture_output=True, text=True, timeout=300
            )
            dt = time.perf_counter() - t
            if p.returncode != 0 or "Total Time" not in p.stdout:
                tail = (p.stdout + p.stderr).strip().splitlines()[-3:]
                raise RuntimeError(f"CLUI run failed (rc={p.returncode}): {' | '.join(tail)}")
            return dt

        cold = clui()  # fresh directory: compiles and links <model>.exe, then runs
        warm = min(clui() for _ in range(CLUI_REPS))  # executable up to date: no compile
        exe = os.path.join(d, f"{model}.exe")
        proc, compute = np.inf, np.inf
        for _ in range(PEER_REPS):
            with open(cfile) as stdin:
                t = time.perf_counter()
                p = subprocess.run(
                    [exe], cwd=d, env=env, stdin=stdin, capture_output=True, text=True, timeout=300
                )
                dt = time.perf_counter() - t
            m = re.search(r"Total Time\s+([-+0-9.Ee]+)", p.stdout)
            if p.returncode != 0 or m is None:
                raise RuntimeError(f"{model}.exe failed (rc={p.returncode})")
            proc, compute = min(proc, dt), min(compute, float(m.group(1)))
        npts, special, last = parse_fort7(os.path.join(d, "fort.7"))
    nf, nr, worst, extra = score(special, refs)
    note = f"stop {last[0]} at {last[1]:.6g}" if last else "no points"
    note += f"; compile+link ~{(cold - warm) * 1e3:.0f} ms"
    if extra:
        note += f"; {extra} unmatched special point(s)"
    return dict(
        found=nf,
        nref=nr,
        worst=worst,
        pts=npts,
        compute=compute * 1e3,
        process=proc * 1e3,
        e2e=warm * 1e3,
        cold=cold * 1e3,
        note=note,
    )


XPP_DRIVER = r"""
import json, sys, time
t0 = time.perf_counter()
import xpplab
spec = json.loads(sys.stdin.read())
m = xpplab.Model.from_text(spec["ode"], name=spec["name"] + ".ode")
load = time.perf_counter() - t0
best, d = float("inf"), None
for _ in range(spec["reps"]):
    m.auto.reset()
    m.set(**spec["values"])
    t = time.perf_counter()
    d = m.auto.equilibria(spec["par"], **spec["settings"])
    best = min(best, time.perf_counter() - t)
pts = [p for p in d if p.branch == d[0].branch] if len(d) else []
print("XPPLAB_JSON " + json.dumps({
    "version": getattr(xpplab, "__version__", "?"), "load_ms": load * 1e3,
    "best_ms": best * 1e3, "npts": len(pts),
    "special": [[p.type, float(p.value)] for p in pts if p.type in ("BP", "LP", "HB")],
    "last": [pts[-1].type or "-", float(pts[-1].value)] if pts else None,
}))
"""


def xpplab_python() -> tuple[str | None, str]:
    cands = [sys.executable, os.environ.get("XPPLAB_PYTHON"), "/tmp/xppvenv/bin/python"]
    for c in cands:
        if not c or not os.path.exists(c):
            continue
        try:
            p = subprocess.run(
                [c, "-c", "import xpplab; print(getattr(xpplab, '__version__', '?'))"],
                capture_output=True,
                text=True,
                timeout=120,
            )
        except (OSError, subprocess.SubprocessError):
            continue
        if p.returncode == 0:
            return c, f"xpplab {p.stdout.strip()} via {c}"
    return None, (
        "not installed (pip install xpplab, or set XPPLAB_PYTHON to an interpreter that has "
        "it); skipped"
    )


def run_xpplab(py: str, run: tuple, refs: dict) -> dict:
    problem, model, _, _, uz, dsmax, pname, values = run
    lo, hi = next(p[4] for p in PROBLEMS if p[0] == problem)
    spec = {
        "name": model,
        "ode": MODELS[model][2],
        "par": pname,
        "values": values,
        "settings": dict(
            ds=0.01,
            dsmin=0.001,
            dsmax=dsmax,
            parmin=lo,
            parmax=hi,
            nmax=2000,
            npr=2000,
            epsl=1e-7,
            epsu=1e-7,
            epss=1e-5,
            itnw=5,
            ntst=50,
            mxbf=0,  # mxbf=0: one branch
        ),
    }

    def call(reps: int) -> tuple[float, dict]:
        t = time.perf_counter()
        p = subprocess.run(
            [py, "-c", XPP_DRIVER],
            input=json.dumps(dict(spec, reps=reps)),
            capture_output=True,
            text=True,
            timeout=300,
        )
        dt = time.perf_counter() - t
        line = next((s for s in p.stdout.splitlines() if s.startswith("XPPLAB_JSON ")), None)
        if p.returncode != 0 or line is None:
            tail = (p.stdout + p.stderr).strip().splitlines()[-2:]
            raise RuntimeError(f"xpplab driver failed (rc={p.returncode}): {' | '.join(tail)}")
        return dt, json.loads(line[len("XPPLAB_JSON ") :])

    e2e, _ = call(1)  # fresh interpreter: start-up, import, model load, one branch
    _, out = call(PEER_REPS)
    nf, nr, worst, extra = score([tuple(s) for s in out["special"]], refs)
    last = out["last"]
    note = f"stop {last[0]} at {last[1]:.6g}" if last else "no points"
    note += f"; model load {out['load_ms']:.0f} ms"
    if extra:
        note += f"; {extra} unmatched special point(s)"
    return dict(
        found=nf,
        nref=nr,
        worst=worst,
        pts=out["npts"],
        compute=out["best_ms"],
        process=None,
        e2e=e2e * 1e3,
        cold=None,
        note=note,
    )


def peers(ours: dict[str, tuple[int, int, float, int, float]]) -> dict[tuple[str, str], dict]:
    """Run the peers on PEER_RUNS, print their table; returns {(problem, peer): result}."""
    refs = {p[0]: p[-1] for p in PROBLEMS}
    results: dict[tuple[str, str], dict] = {}
    auto_cmd, auto_env, auto_note = auto_setup()
    xpp_py, xpp_note = xpplab_python()
    print(
        f"peers (same problems, same run; a reference point counts as found within "
        f"{PEER_TOL:.0e} relative for peers, 1e-6 for arclength):"
    )
    print(
        f"{'problem':14s} {'method':13s} {'found/ref':>9s} {'max rel err':>11s} {'pts':>5s} "
        f"{'compute':>8s} {'process':>8s} {'e2e':>8s} {'cold e2e':>8s}  notes"
    )

    def fmt(x: float | None) -> str:
        return f"{x:8.1f}" if x is not None else f"{'-':>8s}"

    failures: dict[str, str] = {}
    for run in PEER_RUNS:
        problem = run[0]
        if problem in ours:
            nf, nr, w, n, ms = ours[problem]
            print(
                f"{problem:14s} {'arclength':13s} {nf:>4d}/{nr:<4d} {w:11.1e} {n:5d} {fmt(ms)} "
                f"{fmt(None)} {fmt(None)} {fmt(None)}  in-process (table above)"
            )
        for peer, ok, fn, arg in (
            ("AUTO-07p", auto_cmd is not None, run_auto, (auto_cmd, auto_env)),
            ("xpplab", xpp_py is not None, run_xpplab, (xpp_py,)),
        ):
            if not ok or peer in failures:
                continue
            try:
                r = fn(*arg, run, refs[problem])
            except Exception as e:  # a broken peer is reported, never fatal
                failures[peer] = f"failed on {problem}: {type(e).__name__}: {e}"[:200]
                continue
            results[(problem, peer)] = r
            print(
                f"{problem:14s} {peer:13s} {r['found']:>4d}/{r['nref']:<4d} {r['worst']:11.1e} "
                f"{r['pts']:5d} {fmt(r['compute'])} {fmt(r['process'])} {fmt(r['e2e'])} "
                f"{fmt(r['cold'])}  {r['note']}"
            )
    print(
        "  ms, best of repeats. compute: the solve alone (arclength: the continuation() call;\n"
        "    AUTO: its own 'Total Time'; xpplab: the in-process equilibria() call).\n"
        "  process: AUTO's prebuilt executable as a subprocess (no compile).\n"
        "  e2e: a fresh subprocess through the user entry point (AUTO: 'auto-07p run.auto'\n"
        "    with the executable built; xpplab: python start-up, import, model load, one branch).\n"
        "  cold e2e: AUTO's CLUI in a fresh directory, including the Fortran compile and link."
    )
    for peer, note in (("AUTO-07p", auto_note), ("xpplab", xpp_note)):
        ran = (auto_cmd if peer == "AUTO-07p" else xpp_py) is not None
        if peer in failures:
            print(f"  {peer}: {failures[peer]} (remaining problems skipped)")
        elif ran:
            print(f"  {peer}: ran ({note})")
        else:
            print(f"  {peer}: {note}")
    return results


def _auto_ab_exe() -> tuple[object, str] | None:
    """AUTO-07p's executable for ab p2=17, built once in a temporary directory: returns a
    function running it once (-> wall seconds, AUTO's 'Total Time') and the directory, or
    None when AUTO is not installed (or fails)."""
    cmd, env, _ = auto_setup()
    if cmd is None:
        return None
    run = next(r for r in PEER_RUNS if r[0] == "ab p2=17")
    model = run[1]
    d = tempfile.mkdtemp(prefix="upsetlab_auto_ab_")
    cfile = write_auto_run(d, run)
    p = subprocess.run(cmd + ["run.auto"], cwd=d, env=env, capture_output=True, text=True,
                       timeout=300)  # fmt: skip
    exe = os.path.join(d, f"{model}.exe")
    if p.returncode != 0 or not os.path.exists(exe):
        shutil.rmtree(d, ignore_errors=True)
        return None

    def once() -> tuple[float, float]:
        with open(cfile) as stdin:
            t = time.perf_counter()
            q = subprocess.run([exe], cwd=d, env=env, stdin=stdin, capture_output=True,
                               text=True, timeout=300)  # fmt: skip
            dt = time.perf_counter() - t
        m = re.search(r"Total Time\s+([-+0-9.Ee]+)", q.stdout)
        return dt, float(m.group(1)) if m else np.nan

    return once, d


def ab_targets(reps: int = 30) -> None:
    """Issue 11's speed targets on ab p2=17: arclength against AUTO-07p's executable (and its
    compute time), kwatny-chang against arclength. The runs are interleaved (one of each per
    round, best of ``reps`` rounds), so a changing machine load affects all alike."""
    from upsetlab.continuation.api import clear_problem_cache

    pts: dict[str, int] = {}

    def ours(method: str, cold: bool) -> float:
        if cold:
            clear_problem_cache()
        t = time.perf_counter()
        b = continuation(ex.ab, [0, 0], 0.0, (0, 0.25), method=method, args=(17.0, 3.0))
        dt = time.perf_counter() - t
        pts[method] = len(b)
        return dt

    auto = _auto_ab_exe()
    best = {k: np.inf for k in ("arc", "kc", "arc_cold", "kc_cold", "exe", "compute")}
    try:
        for _ in range(reps):
            best["arc"] = min(best["arc"], ours("arclength", False))
            best["kc"] = min(best["kc"], ours("kwatny-chang", False))
            if auto is not None:
                exe, comp = auto[0]()  # type: ignore[operator]
                best["exe"], best["compute"] = min(best["exe"], exe), min(best["compute"], comp)
            best["arc_cold"] = min(best["arc_cold"], ours("arclength", True))
            best["kc_cold"] = min(best["kc_cold"], ours("kwatny-chang", True))
            ours("arclength", False)  # rebuild the cached problem for the next warm round
        if auto is not None:
            pts["auto"] = parse_fort7(os.path.join(auto[1], "fort.7"))[0]
    finally:
        if auto is not None:
            shutil.rmtree(auto[1], ignore_errors=True)
    ms = {k: v * 1e3 for k, v in best.items()}
    pa, pk = pts["arclength"], pts["kwatny-chang"]
    print(f"ab p2=17 targets (ms, best of {reps} interleaved rounds; warm: the problem of ex.ab")
    print("cached from a previous call; cold: cache cleared, tracing and compiling F included;")
    print("pts: points of the branch, ms/pt: warm time per point):")
    print(f"  arclength     {ms['arc']:6.2f} warm  {ms['arc_cold']:6.2f} cold  {pa:4d} pts  "
          f"{ms['arc'] / pa:.3f} ms/pt")  # fmt: skip
    print(f"  kwatny-chang  {ms['kc']:6.2f} warm  {ms['kc_cold']:6.2f} cold  {pk:4d} pts  "
          f"{ms['kc'] / pk:.3f} ms/pt   kwatny-chang / arclength = {ms['kc'] / ms['arc']:.2f} "
          f"warm, {ms['kc_cold'] / ms['arc_cold']:.2f} cold (target <= 2); points "
          f"{pk / pa:.2f}, per point {ms['kc'] / pk / (ms['arc'] / pa):.2f}")  # fmt: skip
    if auto is not None:
        print(f"  AUTO-07p executable {ms['exe']:6.2f} (its compute {ms['compute']:6.2f}, "
              f"{pts['auto']} pts): "
              f"arclength / AUTO exe = {ms['arc'] / ms['exe']:.2f} warm, "
              f"{ms['arc_cold'] / ms['exe']:.2f} cold (target <= 1); arclength / AUTO compute "
              f"= {ms['arc'] / ms['compute']:.2f}")  # fmt: skip
    else:
        print("  AUTO-07p: not installed (or it failed); no ratio")


# --------------------------------------------------------------------------------------------
# Sparse path: 1-D Bratu by finite differences against a plain scipy-sparse pseudo-arclength
# --------------------------------------------------------------------------------------------

BRATU_N = (50, 200, 800, 3200)
BRATU_RANGE = (0.5, 4.0)  # from lam = 0.5 on the lower branch, through the fold, to lam = 0.5


def bratu_options(N: int) -> dict:
    """Options of the Bratu runs: the unknowns scaled by sqrt(N - 2), so the scaled norm is
    the discrete L2 norm of u and the number of steps does not grow with N."""
    return {"scale": float(np.sqrt(N - 2)), "ds": 0.05, "ds_max": 0.5, "max_steps": 400}


def baseline_bratu(N: int, lam0: float, lam_range: tuple[float, float], opts: dict) -> dict:
    """Plain pseudo-arclength on the FD Bratu problem with scipy.sparse and SuperLU.

    Hand-written F and sparse Jacobian; Keller's bordered corrector (Newton, one splu per
    iteration) and tangent (one splu per point) in the same weighted norm and with the same
    step control as upsetlab's arclength; a fold is reported where the tangent's lam
    component changes sign (not located); no stability.
    """
    import scipy.sparse as sps
    from scipy.sparse.linalg import splu

    m = N - 2
    h = 1.0 / (N - 1)
    lap = sps.diags([np.ones(m - 1), -2 * np.ones(m), np.ones(m - 1)], [-1, 0, 1]) / h**2
    lap = sps.csc_matrix(lap)
    w = np.concatenate([np.full(m, opts["scale"]), [max(abs(lam0), 1.0)]])

    def F(z: np.ndarray) -> np.ndarray:
        u, lam = z[:m], z[m]
        return lap @ u + lam * np.exp(u)

    def J(z: np.ndarray) -> sps.csc_matrix:
        u, lam = z[:m], z[m]
        e = np.exp(u)
        return sps.hstack([lap + sps.diags(lam * e), e[:, None]], format="csc")

    def bordered(z: np.ndarray, row: np.ndarray) -> sps.csc_matrix:
        return sps.vstack([J(z), row[None, :]], format="csc")

    def tangent(z: np.ndarray, t_prev: np.ndarray) -> np.ndarray:
        rhs = np.zeros(m + 1)
        rhs[-1] = 1.0
        t = splu(bordered(z, t_prev / w**2)).solve(rhs)
        return t / np.linalg.norm(t / w)

    # start: Newton in u at lam0 from u = 0
    z = np.concatenate([np.zeros(m), [lam0]])
    for _ in range(40):
        du = splu(sps.csc_matrix(J(z)[:, :m])).solve(-F(z))
        z[:m] += du
        if np.max(np.abs(du)) / opts["scale"] < 1e-10:
            break
    t = tangent(z, np.concatenate([np.zeros(m), [1.0]]))
    pts, folds, ds = [z.copy()], [], opts["ds"]
    ds_min, ds_max = 1e-6, opts["ds_max"]
    for _ in range(opts["max_steps"]):
        while True:
            zp = z + ds * t
            tw = t / w**2
            x, ok, nit = zp.copy(), False, 0
            for _ in range(8):
                nit += 1
                g = np.concatenate([F(x), [tw @ (x - zp)]])
                dx = splu(bordered(x, tw)).solve(-g)
                x += dx
                if np.max(np.abs(dx) / w) < 1e-10:
                    ok = True
                    break
            if ok:
                t_new = tangent(x, t)
                if (t_new / w) @ (t / w) >= 0.8 or ds <= 4 * ds_min:
                    break
            if ds <= ds_min:
                return {"points": len(pts), "folds": folds, "stop": "corrector failed"}
            ds = max(ds / 2, ds_min)
        if t[m] * t_new[m] < 0:
            folds.append(0.5 * (z[m] + x[m]))
        z, t = x, t_new
        pts.append(z.copy())
        if not lam_range[0] <= z[m] <= lam_range[1]:
            break
        ds = min(2 * ds, ds_max) if nit <= 2 else (min(1.4 * ds, ds_max) if nit == 3 else ds)
    return {"points": len(pts), "folds": folds, "stop": "left the range"}


def sparse_table(reps: int = 3) -> None:
    """Bratu N = 50..3200: upsetlab arclength (auto path, and dense up to N = 800) against the
    plain scipy-sparse baseline, best of ``reps``."""
    from upsetlab.continuation import ContinuationProblem

    print("Bratu FD (lam from 0.5 through the fold back to 0.5): upsetlab arclength vs a plain")
    print("scipy-sparse pseudo-arclength (same steps; no fold location, no stability)")
    print(
        f"{'N':>5s} {'path':7s} {'pts':>4s} {'fold lam':>13s} {'n_unst':>6s} {'build s':>8s} "
        f"{'run s':>8s} {'base pts':>8s} {'base s':>8s} {'run/base':>8s} {'(build+run)/base':>16s}"
    )
    prev = None
    for N in BRATU_N:
        m = N - 2
        best_base = np.inf
        for _ in range(reps):
            t = time.perf_counter()
            base = baseline_bratu(N, BRATU_RANGE[0], BRATU_RANGE, bratu_options(N))
            best_base = min(best_base, time.perf_counter() - t)
        paths = ["auto"] + (["dense"] if N <= 800 and N > 50 else [])
        for path in paths:
            t = time.perf_counter()
            prob = ContinuationProblem(ex.bratu_fd, m, args=(N,))
            build = time.perf_counter() - t
            opts = dict(bratu_options(N), linear_solver=path)
            best = np.inf
            for _ in range(reps if path == "auto" or N <= 200 else 1):
                t = time.perf_counter()
                b = continuation(prob, np.zeros(m), BRATU_RANGE[0], BRATU_RANGE, options=opts)
                best = min(best, time.perf_counter() - t)
            folds = [p.mu for p in b.points("fold")]
            solver = b.extra.get("linear_solver", path)
            print(
                f"{N:5d} {solver:7s} {len(b):4d} {folds[0] if folds else np.nan:13.10f} "
                f"{'/'.join(str(k) for k in sorted(set(b.n_unstable))):>6s} {build:8.3f} "
                f"{best:8.3f} {base['points']:8d} {best_base:8.3f} {best / best_base:8.2f} "
                f"{(build + best) / best_base:16.2f}"
            )
            if path == "auto":
                if prev is not None:
                    slope = np.log(best / prev[1]) / np.log(N / prev[0])
                    print(f"{'':5s} growth of the run time from N={prev[0]}: N^{slope:.2f}")
                prev = (N, best)
    print(
        "  run: the continuation() call on a built ContinuationProblem (start, branch, fold\n"
        "    located by Newton on its extended system, stability at every point: all\n"
        "    eigenvalues dense, the 6 nearest 0 sparse); build: tracing and compiling F once."
    )


def main() -> None:
    print(
        f"{'problem':14s} {'method':13s} {'found/ref':>9s} {'max rel err':>11s} "
        f"{'nfev':>6s} {'njev':>6s} {'nd2':>5s} {'nd3':>5s} {'pts':>5s} {'ms':>8s}  stop"
    )
    ours: dict[str, tuple[int, int, float, int, float]] = {}
    for name, f, y0, mu0, rng, args, d, opts, refs in PROBLEMS:
        for method in ("arclength", "kwatny-chang", "nrs", "natural"):
            best = np.inf
            for _ in range(3):
                t = time.perf_counter()
                b = continuation(
                    f, y0, mu0, rng, method=method, args=args, direction=d, options=opts
                )
                best = min(best, time.perf_counter() - t)
            nf = nr = 0
            worst = 0.0
            for kind, ref in refs.items():
                k, w = err([p.mu for p in b.points(kind) if p.converged], ref)
                nf += k
                nr += len(ref)
                worst = max(worst, w)
            c = b.counts
            if method == "arclength":
                ours[name] = (nf, nr, worst, len(b), best * 1e3)
            print(
                f"{name:14s} {method:13s} {nf:>4d}/{nr:<4d} {worst:11.1e} {c['nfev']:6d} "
                f"{c['njev']:6d} {c['nd2ev']:5d} {c['nd3ev']:5d} {len(b):5d} "
                f"{best * 1e3:8.1f}  {b.stop_reason[:60]}"
            )
    # Lorenz Hopf after branch switching
    b = continuation(ex.lorenz, [0, 0, 0], 0.5, (0, 30))
    t = time.perf_counter()
    b2 = switch_branch(b, b.points("branch-point")[0], mu_range=(0, 30))
    dt = time.perf_counter() - t
    k, w = err([p.mu for p in b2.points("hopf")], [470 / 19])
    print(
        f"{'lorenz (BP sw)':14s} {'arclength':13s} {k:>4d}/1    {w:11.1e} "
        f"{b2.counts['nfev']:6d} {b2.counts['njev']:6d} {'':5s} {'':5s} {len(b2):5d} "
        f"{dt * 1e3:8.1f}  hopf after switch"
    )
    print()
    peers(ours)
    print()
    ab_targets()
    print()
    sparse_table()


if __name__ == "__main__":
    main()
