"""Long work off the event loop: each job runs in its own process, so ``cancel()`` stops it.

:class:`JobRunner` starts every job in a child process (``multiprocessing``, ``forkserver``
start method on POSIX: a clean process forked from a server that has imported upsetlab's
numerical stack once, so a job starts in milliseconds and never inherits the web server's
threads or sockets; ``spawn`` elsewhere). At most ``max_workers`` jobs run at once; the others
wait in order. The UI's event loop only reads the job's fields, which one monitor thread per
job updates from the child's queue: pages stay responsive whatever the job computes.

A job function is a module-level (picklable) function called in the child as
``fn(progress, *args, **kwargs)``; ``progress(fraction, message="")`` reports a fraction in
[0, 1] (or None: unknown) and a short text. Its return value must pickle (plain data, result
objects, specs); an exception fails the job with its one-line message. Example::

    def long_sum(progress, n):
        total = 0.0
        for i in range(n):
            total += i
            if i % 1000 == 0:
                progress(i / n, f"{i} of {n}")
        return total

    job = ctx.jobs.submit(long_sum, 10**7, title="sum")
    job.status, job.progress, job.message   # "running", 0.42, "4200000 of 10000000"
    job.cancel()                            # terminates the process; status "cancelled"
"""

from __future__ import annotations

import itertools
import multiprocessing as mp
import os
import queue
import sys
import threading
import time
import traceback
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Any

#: Job states; ``done``, ``failed`` and ``cancelled`` are final.
STATUSES = ("queued", "running", "done", "failed", "cancelled")
FINAL = frozenset({"done", "failed", "cancelled"})

#: Modules the forkserver imports once, so each job's process starts with them loaded.
DEFAULT_PRELOAD = ("numpy", "scipy.linalg", "casadi", "upsetlab.catalog", "upsetlab.ui.jobs")


class Progress:
    """The ``progress(fraction, message)`` callable a job function receives (child side)."""

    def __init__(self, q: Any) -> None:
        self._q = q
        self._last = 0.0

    def __call__(self, fraction: float | None = None, message: str = "") -> None:
        now = time.monotonic()
        final = fraction is not None and fraction >= 1.0
        if now - self._last < 0.05 and not final:  # at most ~20 messages a second
            return
        self._last = now
        f = None if fraction is None else min(max(float(fraction), 0.0), 1.0)
        self._q.put(("progress", f, str(message)[:200]))


def _child(q: Any, fn: Callable, args: tuple, kwargs: dict) -> None:
    """Body of a job's process: run ``fn`` and send its result or its error."""
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    try:
        value = fn(Progress(q), *args, **kwargs)
    except BaseException as exc:  # noqa: BLE001 - any failure is reported, never hidden
        msg = f"{type(exc).__name__}: {exc}".strip().splitlines()[0]
        from upsetlab.errors import UpsetlabError

        if isinstance(exc, UpsetlabError):
            msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        q.put(("error", msg, traceback.format_exc(limit=20)))
        return
    try:
        q.put(("result", value))
    except Exception as exc:  # noqa: BLE001 - an unpicklable result is the job's error
        q.put(("error", f"the job's result cannot be sent back: {exc}", ""))


@dataclass(eq=False)
class Job:
    """A job's state as the web server sees it (read its fields; call :meth:`cancel`).

    Attributes
    ----------
    id
        ``j1``, ``j2``, ... (unique per runner).
    title
        What it computes (shown on the jobs page).
    status
        One of :data:`STATUSES`.
    progress
        Last reported fraction in [0, 1], or None (unknown).
    message
        Last progress text, or the error message when failed.
    result
        The function's return value once ``done``.
    error, traceback
        One-line error and the child's traceback when ``failed``.
    pid
        The child process id while it runs (None before, kept after for inspection).
    """

    id: str
    title: str
    fn: Callable = field(repr=False)
    args: tuple = field(default=(), repr=False)
    kwargs: dict = field(default_factory=dict, repr=False)
    status: str = "queued"
    progress: float | None = 0.0
    message: str = ""
    result: Any = field(default=None, repr=False)
    error: str | None = None
    traceback: str = field(default="", repr=False)
    pid: int | None = None
    created: float = field(default_factory=time.time)
    started: float | None = None
    finished: float | None = None
    _process: Any = field(default=None, repr=False)
    _done: threading.Event = field(default_factory=threading.Event, repr=False)
    _runner: Any = field(default=None, repr=False)

    @property
    def finished_ok(self) -> bool:
        return self.status == "done"

    @property
    def is_final(self) -> bool:
        return self.status in FINAL

    @property
    def elapsed(self) -> float:
        if self.started is None:
            return 0.0
        return (self.finished or time.time()) - self.started

    def cancel(self) -> bool:
        """Stop the job: a queued job never starts, a running one's process is terminated
        (SIGTERM, then SIGKILL after 2 s). True if it was not already final."""
        if self._runner is None:
            return False
        return self._runner.cancel(self)

    def wait(self, timeout: float | None = None) -> bool:
        """Block until final (threads only, never on the event loop); True if final."""
        return self._done.wait(timeout)

    async def wait_async(self, poll: float = 0.1) -> Job:
        """Await the end of the job from a page handler (polls; the loop stays free)."""
        import asyncio

        while not self._done.is_set():
            await asyncio.sleep(poll)
        return self

    def to_dict(self) -> dict[str, Any]:
        return {"id": self.id, "title": self.title, "status": self.status,
                "progress": self.progress, "message": self.message, "error": self.error,
                "pid": self.pid, "elapsed": round(self.elapsed, 3)}  # fmt: skip


class JobRunner:
    """Runs :class:`Job` s in child processes, at most ``max_workers`` at a time.

    Parameters
    ----------
    max_workers
        Concurrent jobs (default ``UPSETLAB_UI_WORKERS`` or 2).
    start_method
        ``forkserver`` (default on POSIX) or ``spawn``.
    preload
        Modules the forkserver imports once (default :data:`DEFAULT_PRELOAD`).
    keep
        How many final jobs to remember (oldest forgotten first).
    """

    def __init__(self, max_workers: int | None = None, *, start_method: str | None = None,
                 preload: Iterable[str] | None = None, keep: int = 200) -> None:  # fmt: skip
        if max_workers is None:
            max_workers = int(os.environ.get("UPSETLAB_UI_WORKERS", "2") or 2)
        self.max_workers = max(1, int(max_workers))
        if start_method is None:
            start_method = "forkserver" if sys.platform != "win32" else "spawn"
        self._mp = mp.get_context(start_method)
        if start_method == "forkserver":
            self._mp.set_forkserver_preload(
                list(preload if preload is not None else DEFAULT_PRELOAD)
            )
        self._lock = threading.RLock()
        self._jobs: dict[str, Job] = {}
        self._pending: list[Job] = []
        self._ids = itertools.count(1)
        self._keep = keep
        self._closed = False

    # -- public -----------------------------------------------------------------------------
    def submit(self, fn: Callable, *args: Any, title: str = "", **kwargs: Any) -> Job:
        """Queue ``fn(progress, *args, **kwargs)`` to run in a child process; the Job at once."""
        if self._closed:
            raise RuntimeError("the job runner is closed")
        with self._lock:
            job = Job(f"j{next(self._ids)}", title or getattr(fn, "__name__", "job"), fn,
                      tuple(args), dict(kwargs), _runner=self)  # fmt: skip
            self._jobs[job.id] = job
            self._pending.append(job)
            self._forget_old()
        self._dispatch()
        return job

    def get(self, job_id: str) -> Job | None:
        """The job of that id (or None)."""
        return self._jobs.get(job_id)

    def jobs(self) -> list[Job]:
        """Every remembered job, newest first."""
        with self._lock:
            return sorted(self._jobs.values(), key=lambda j: j.created, reverse=True)

    def running(self) -> list[Job]:
        return [j for j in self.jobs() if j.status == "running"]

    def cancel(self, job: Job) -> bool:
        with self._lock:
            if job.is_final:
                return False
            if job.status == "queued":
                self._pending.remove(job)
                self._finish(job, "cancelled", message="cancelled before it started")
                return True
            proc = job._process
            job.status = "cancelled"  # the monitor sees the process end and keeps this
            job.message = "cancelled"
        _stop(proc)
        return True

    def shutdown(self) -> None:
        """Cancel everything (server shut-down)."""
        self._closed = True
        for job in self.jobs():
            job.cancel()

    # -- internals --------------------------------------------------------------------------
    def _forget_old(self) -> None:
        final = [j for j in self._jobs.values() if j.is_final]
        for j in sorted(final, key=lambda j: j.created)[: max(0, len(final) - self._keep)]:
            del self._jobs[j.id]

    def _dispatch(self) -> None:
        with self._lock:
            while self._pending and len(self.running()) < self.max_workers:
                job = self._pending.pop(0)
                q = self._mp.Queue()
                proc = self._mp.Process(target=_child, args=(q, job.fn, job.args, job.kwargs),
                                        name=f"upsetlab-job-{job.id}", daemon=True)  # fmt: skip
                job.status, job.started, job._process = "running", time.time(), proc
                try:
                    proc.start()
                except Exception as exc:  # noqa: BLE001 - e.g. an unpicklable argument
                    self._finish(job, "failed", error=f"the job could not start: {exc}")
                    continue
                job.pid = proc.pid
                threading.Thread(target=self._monitor, args=(job, proc, q), daemon=True,
                                 name=f"upsetlab-monitor-{job.id}").start()  # fmt: skip

    def _monitor(self, job: Job, proc: Any, q: Any) -> None:
        outcome: tuple | None = None
        while outcome is None:
            try:
                msg = q.get(timeout=0.1)
            except queue.Empty:
                if not proc.is_alive():
                    try:  # a last message may have arrived just before the end
                        msg = q.get(timeout=0.2)
                    except queue.Empty:
                        break
                else:
                    continue
            except (EOFError, OSError):
                break
            if msg[0] == "progress":
                job.progress, job.message = msg[1], msg[2]
            else:
                outcome = msg
        proc.join(timeout=5)
        if proc.is_alive():
            _stop(proc)
        with self._lock:
            if job.status == "cancelled":
                self._finish(job, "cancelled", message="cancelled")
            elif outcome is None:
                code = proc.exitcode
                self._finish(job, "failed", error=f"the job's process ended with code {code}")
            elif outcome[0] == "result":
                job.progress = 1.0
                self._finish(job, "done", result=outcome[1])
            else:
                self._finish(job, "failed", error=outcome[1], tb=outcome[2])
        try:
            q.close()
        except Exception:  # noqa: BLE001
            pass
        self._dispatch()

    def _finish(self, job: Job, status: str, *, result: Any = None, error: str | None = None,
                message: str | None = None, tb: str = "") -> None:  # fmt: skip
        job.status = status
        job.result = result
        job.error = error
        job.traceback = tb
        if error is not None:
            job.message = error
        elif message is not None:
            job.message = message
        job.finished = time.time()
        job._process = None
        job._done.set()


def _stop(proc: Any) -> None:
    if proc is None:
        return
    try:
        proc.terminate()
        proc.join(timeout=2.0)
        if proc.is_alive():
            proc.kill()
            proc.join(timeout=2.0)
    except (OSError, ValueError, AssertionError):
        pass


__all__ = ["DEFAULT_PRELOAD", "FINAL", "STATUSES", "Job", "JobRunner", "Progress"]
