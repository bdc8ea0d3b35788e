"""Compiled (C) CasADi functions, built once per content and reused across processes.

:func:`compiled_function` turns a CasADi function into a shared library with the system C
compiler and loads it with :func:`casadi.external`. The library is kept in a per-user cache
folder (``platformdirs.user_cache_dir("upsetlab")/jit``, or ``$UPSETLAB_CACHE_DIR/jit``) under a
name made of the SHA-256 of

* the function's serialization (its whole expression graph: any change of the model, of the
  equations or of the integrator gives another key, so a stale library is never loaded),
* the CasADi version, the compiler command and its flags, and a format number.

The generated C goes through :func:`upsetlab.model.ccode.specialize` (linear table lookups
specialized to their dimension and output count, helpers that can be inlined: the same
operations in the same order, faster).

A second process (or a second call) finds the library and loads it in well under a
millisecond; a cold build takes about 0.2-1 s per model (``-O1``; the simulation kernel
``-O2``, :func:`kernel_flags`). Builds are written to a
temporary file and renamed into place, so concurrent processes never load half a file.

Environment:

* ``UPSETLAB_JIT=0`` (or ``never``/``off``/``false``) turns the compiled path off (the CasADi
  virtual machine runs instead);
* ``CC`` chooses the compiler (default: the first of ``cc``, ``gcc``, ``clang`` on the PATH);
* ``UPSETLAB_CACHE_DIR`` moves the cache.

The folder keeps the :data:`MAX_LIBRARIES` most recent builds; older ones are removed.

When no compiler is found, or the build fails, :func:`compiled_function` returns ``None`` and a
reason (one line, for :class:`~upsetlab.sim.simulate.SimulationResult`), never a warning: the
virtual machine gives the same numbers, only slower.
"""

from __future__ import annotations

import atexit
import hashlib
import os
import platform
import shlex
import shutil
import subprocess
import tempfile
import threading
import time
from dataclasses import dataclass
from pathlib import Path

import casadi as ca

from upsetlab.model.ccode import specialize

FORMAT = 2  # bump when the build recipe changes (2: model/ccode.py rewrites the C)
FLAGS = ("-O1", "-fPIC", "-shared")  # the default (Jacobians: large sources, quick builds)
_OFF = {"0", "never", "off", "false", "no"}
MAX_LIBRARIES = 200  # the cache keeps the most recent builds (each 0.1-0.5 MB)


@dataclass(frozen=True)
class BuildInfo:
    """How a compiled function was obtained.

    Attributes
    ----------
    path
        ``"jit"`` (compiled C) or ``"vm"`` (CasADi virtual machine).
    reason
        One line: ``"cached library <file>"``, ``"compiled in 0.45 s"`` or why the VM runs.
    build_seconds
        Seconds spent compiling in this call (0 when loaded from the cache).
    """

    path: str
    reason: str
    build_seconds: float = 0.0


def cache_dir() -> Path:
    """The folder of the compiled libraries (created on first use)."""
    root = os.environ.get("UPSETLAB_CACHE_DIR")
    if root:
        base = Path(root)
    else:
        from platformdirs import user_cache_dir

        base = Path(user_cache_dir("upsetlab"))
    return base / "jit"


def jit_enabled() -> bool:
    """False when ``UPSETLAB_JIT`` turns the compiled path off."""
    return os.environ.get("UPSETLAB_JIT", "").strip().lower() not in _OFF


def compiler_command() -> list[str] | None:
    """The C compiler command (``$CC`` or the first of cc, gcc, clang), or None."""
    cc = os.environ.get("CC")
    if cc:
        parts = shlex.split(cc)
        return parts if parts and shutil.which(parts[0]) else None
    for name in ("cc", "gcc", "clang"):
        path = shutil.which(name)
        if path:
            return [path]
    return None


def kernel_flags() -> tuple[str, ...]:
    """Compiler flags of the simulation kernel (the RK4 step and its chunks): ``-O2``, and
    ``-mavx`` where the processor has AVX (x86-64 Linux, the ``avx`` flag in
    ``/proc/cpuinfo``): VEX encoding, a tenth smaller code for the same scalar IEEE operations
    (no ``-mfma``, so nothing is contracted; no ``-ffast-math``). About 1.1x on the GTM step
    against ``-O1``; the states are the same bits (``tests/test_sim_kernel.py``)."""
    global _KERNEL_FLAGS
    if _KERNEL_FLAGS is None:
        extra: tuple[str, ...] = ()
        if platform.system() == "Linux" and platform.machine() in ("x86_64", "AMD64"):
            try:
                info = Path("/proc/cpuinfo").read_text()
            except OSError:
                info = ""
            flags = next((ln for ln in info.splitlines() if ln.startswith("flags")), "")
            if " avx " in f" {flags.split(':', 1)[-1]} ":
                extra = ("-mavx",)
        _KERNEL_FLAGS = ("-O2", *extra, "-fPIC", "-shared")
    return _KERNEL_FLAGS


_KERNEL_FLAGS: tuple[str, ...] | None = None


def content_key(fn: ca.Function, cc: list[str], flags: tuple[str, ...] = FLAGS) -> str:
    """SHA-256 of the function's serialization, the CasADi version and the build recipe."""
    h = hashlib.sha256()
    h.update(fn.serialize().encode())
    h.update(f"|casadi {ca.__version__}|{' '.join(cc)}|{' '.join(flags)}|{FORMAT}".encode())
    return h.hexdigest()


_LOADED: dict[str, ca.Function] = {}


def compiled_function(
    fn: ca.Function, *, build: bool = True, flags: tuple[str, ...] = FLAGS
) -> tuple[ca.Function | None, BuildInfo]:
    """The C-compiled twin of ``fn`` (same inputs and outputs), from the cache or built now.

    Parameters
    ----------
    fn
        A CasADi function that supports code generation (SX functions, interpolants).
    build
        Compile when the cache has no library (default); ``False`` only looks in the cache.
    flags
        Compiler flags (:data:`FLAGS` by default; the simulation kernel uses
        :func:`kernel_flags`); part of the content key.

    Returns
    -------
    (function, info)
        ``function`` is None when the compiled path is off or unavailable; ``info`` says which
        path and why (:class:`BuildInfo`).
    """
    if not jit_enabled():
        return None, BuildInfo("vm", "compiled path turned off by UPSETLAB_JIT")
    cc = compiler_command()
    if cc is None:
        return None, BuildInfo("vm", "no C compiler found ($CC, cc, gcc, clang): CasADi VM")
    key = content_key(fn, cc, flags)
    if key in _LOADED:
        return _LOADED[key], BuildInfo("jit", "library already loaded in this process")
    folder = cache_dir()
    lib = folder / f"{fn.name()}_{key[:32]}.so"
    if lib.exists():
        try:
            out = ca.external(fn.name(), str(lib))
            _LOADED[key] = out
            return out, BuildInfo("jit", f"cached library {lib.name}")
        except RuntimeError:  # unreadable or foreign file: rebuild below
            pass
    if not build:
        return None, BuildInfo("vm", "no cached library (build not requested)")
    return _build(fn, cc, key, folder, lib, flags)


_RUNNING: set[subprocess.Popen] = set()  # compiler processes of builds in progress


def _build(
    fn: ca.Function, cc: list[str], key: str, folder: Path, lib: Path,
    flags: tuple[str, ...] = FLAGS,
):  # fmt: skip
    t0 = time.perf_counter()
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryDirectory(dir=folder) as tmp:
            src = Path(tmp) / f"{fn.name()}.c"
            cg = ca.CodeGenerator(src.name)
            cg.add(fn)
            src.write_text(specialize(cg.dump()))
            obj = Path(tmp) / lib.name
            proc = subprocess.Popen(
                [*cc, *flags, str(src), "-o", str(obj), "-lm"],
                stdout=subprocess.PIPE,
                stderr=subprocess.PIPE,
                text=True,
            )
            _RUNNING.add(proc)
            try:
                _, err = proc.communicate()
            finally:
                _RUNNING.discard(proc)
            if proc.returncode != 0:
                first = (err.strip().splitlines() or ["?"])[0][:200]
                return None, BuildInfo("vm", f"C build failed ({first}): CasADi VM")
            os.replace(obj, lib)
        _prune(folder)
        out = ca.external(fn.name(), str(lib))
    except (OSError, RuntimeError) as exc:
        return None, BuildInfo(
            "vm", f"C build unavailable ({type(exc).__name__}: {exc}"[:200] + ")"
        )
    _LOADED[key] = out
    dt = time.perf_counter() - t0
    return out, BuildInfo("jit", f"compiled in {dt:.2f} s into {lib.name}", dt)


def cached_function(fn: ca.Function) -> tuple[ca.Function | None, str | None]:
    """``(compiled twin or None, content key or None)`` from this process or the cache only.

    The key is None when the compiled path is off or no compiler is found (nothing to build).
    """
    if not jit_enabled():
        return None, None
    cc = compiler_command()
    if cc is None:
        return None, None
    key = content_key(fn, cc)
    if key in _LOADED:
        return _LOADED[key], key
    lib = cache_dir() / f"{fn.name()}_{key[:32]}.so"
    if lib.exists():
        try:
            out = ca.external(fn.name(), str(lib))
        except RuntimeError:
            return None, key
        _LOADED[key] = out
        return out, key
    return None, key


def build_in_background(fn: ca.Function, key: str, done) -> threading.Thread:
    """Compile ``fn`` (content ``key``) into the cache in a daemon thread; ``done(function or
    None, BuildInfo)`` is called from that thread when the build ends. A build still running
    when the interpreter exits is stopped (its compiler process terminated, nothing cached)."""
    cc = compiler_command() or []
    folder = cache_dir()
    lib = folder / f"{fn.name()}_{key[:32]}.so"

    def run() -> None:
        try:
            out, info = _build(fn, cc, key, folder, lib)
        except Exception as exc:  # noqa: BLE001 - a background build never raises
            out, info = None, BuildInfo("vm", f"C build failed ({type(exc).__name__})")
        done(out, info)

    th = threading.Thread(target=run, name=f"upsetlab-cc-{fn.name()}", daemon=True)
    th.start()
    return th


@atexit.register
def _stop_running_builds() -> None:
    for proc in list(_RUNNING):
        try:
            proc.terminate()
            proc.wait(timeout=2.0)
        except (OSError, subprocess.TimeoutExpired):
            pass


def _prune(folder: Path, keep: int = MAX_LIBRARIES) -> None:
    """Remove the least recently built libraries beyond ``keep`` (best effort)."""
    try:
        libs = sorted(folder.glob("*.so"), key=lambda q: q.stat().st_mtime, reverse=True)
        for old in libs[keep:]:
            old.unlink(missing_ok=True)
    except OSError:
        pass


__all__ = [
    "BuildInfo",
    "build_in_background",
    "cache_dir",
    "cached_function",
    "compiled_function",
    "compiler_command",
    "content_key",
    "jit_enabled",
    "kernel_flags",
]
